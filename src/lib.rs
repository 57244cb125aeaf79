//! `granular`: event-driven dynamics of inelastic hard discs under gravity, with walls and driven bases.
//!
//! Data flows one way: a TOML scene ([`config::Scene`]) is built ([`scene`]) into an [`engine::Simulation`], whose
//! events feed the observables ([`observe`]) and the writers ([`output`]).

pub mod boundary;
pub mod cli;
pub mod collision;
pub mod config;
pub mod engine;
pub mod extreme;
pub mod observe;
pub mod output;
pub mod scenarios;
pub mod scene;
