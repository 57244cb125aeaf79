//! Kernels: small pure functions that the engine and the boundaries call per event, each with its unit tests.
//!
//! - pair: contact time and impulse resolution of two discs in relative linear motion;
//! - crossing: the earliest outward crossing of a face (a cell face, a flat wall) in parabolic flight;
//! - roots: polynomial roots for segment ends and arcs, and the parabola–sinusoid contact of a vibrating base.

mod crossing;
mod pair;
mod roots;

pub use crossing::outward_crossing;
pub use pair::{
    PairImpulse, RoughContact, impact_geometry, pair_contact_time, pair_contact_time_before, pair_contact_time_near,
    pair_contact_time_near_before, resolve_pair, resolve_pair_at, rough_pair,
};
pub use roots::{SinusoidContact, earliest_descending_root, eval};
