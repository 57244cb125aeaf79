//! The analysis floor's theory: what the simulation is compared with and what explains it. The hard-disc
//! equation of state ([`eos`]), the paper's parameter mapping ([`mapping`]), the dilute and hydrostatic profiles
//! of a bed under gravity ([`profiles`]). Every function takes numbers: nothing here knows the engine.

pub mod eos;
pub mod mapping;
pub mod profiles;

pub use eos::{area_fraction, contact_value, density_at_pressure, kolafa_rottner, pressure};
