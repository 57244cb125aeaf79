#![warn(missing_docs)]
//! `granular`: event-driven dynamics of inelastic hard discs under gravity, with walls and driven bases.
//!
//! Data flows one way: a TOML scene ([`config::Scene`]) is built ([`scene`]) into an [`engine::Simulation`], whose
//! events feed the observables ([`observe`]) and the writers ([`output`]).
//!
//! A scene from TOML, built and run; elastic discs keep their energy to roundoff:
//!
//! ```
//! use granular::config::Scene;
//! use granular::engine::{FreeFlight, Simulation};
//! use granular::scene::{WithSimulation, build_and};
//!
//! let scene = Scene::parse(
//!     r#"
//!     seed = 7
//!     [domain]
//!     size = [20.0, 20.0]
//!     periodic = ["x", "y"]
//!     [[particles]]
//!     count = 100
//!     placement = "lattice"
//!     [run]
//!     time = 20.0
//!     "#,
//!     "example",
//!     &[],
//! )?;
//!
//! /// What to do with the built simulation, whichever free flight the scene compiled to.
//! struct Energies;
//! impl WithSimulation for Energies {
//!     type Output = (f64, f64, u64);
//!     fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Self::Output {
//!         let before = sim.kinetic_energy();
//!         sim.run(20.0, u64::MAX);
//!         (before, sim.kinetic_energy(), sim.counters().pair)
//!     }
//! }
//! let (before, after, collisions) = build_and(&scene, Energies)?;
//! assert!(collisions > 1000);
//! assert!(((after - before) / before).abs() < 1e-12);
//! # Ok::<(), granular::types::ConfigError>(())
//! ```

pub mod boundary;
pub mod collision;
pub mod config;
pub mod driver;
pub mod engine;
pub mod kernels;
pub mod observe;
pub mod output;
pub mod prelude;
pub mod scenarios;
pub mod scene;
pub mod stats;
pub mod theory;
pub mod types;

/// `docs/extending.md`'s examples (a scenario and plug-ins written in Rust), compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../../../docs/extending.md")]
pub struct ExtendingExamples;
