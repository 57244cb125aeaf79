#![warn(missing_docs)]
//! `granular3d`: event-driven dynamics of inelastic hard spheres under gravity, with walls and driven bases — the
//! `granular` library's one source (crates/granular/src) compiled for three dimensions (`types::math::DIM` = 3).
//!
//! Every module below is the file of the same name in crates/granular; what differs by dimension is written there
//! once, with its dimension-specific part beside it (docs/ARCHITECTURE.md, "One source for discs and spheres").

#[path = "../../granular/src/boundary/mod.rs"]
pub mod boundary;
#[path = "../../granular/src/collision/mod.rs"]
pub mod collision;
#[path = "../../granular/src/config/mod.rs"]
pub mod config;
#[path = "../../granular/src/driver/mod.rs"]
pub mod driver;
#[path = "../../granular/src/engine/mod.rs"]
pub mod engine;
#[path = "../../granular/src/kernels/mod.rs"]
pub mod kernels;
#[path = "../../granular/src/observe/mod.rs"]
pub mod observe;
#[path = "../../granular/src/output/mod.rs"]
pub mod output;
#[path = "../../granular/src/prelude.rs"]
pub mod prelude;
#[path = "../../granular/src/scenarios/mod.rs"]
pub mod scenarios;
#[path = "../../granular/src/scene.rs"]
pub mod scene;
#[path = "../../granular/src/stats/mod.rs"]
pub mod stats;
#[path = "../../granular/src/types/mod.rs"]
pub mod types;

/// The theory's parameter mapping of the paper's box (`theory::mapping`), which the vibrated box derives its drive
/// from in three dimensions too; the rest of the theory is two-dimensional.
pub mod theory {
    pub use super::mapping;
}
#[path = "../../granular/src/theory/mapping.rs"]
#[doc(hidden)]
pub mod mapping;
