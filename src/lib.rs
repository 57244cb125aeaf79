#![warn(missing_docs)]
//! `granular-app`: the application over the `granular` library — the paper's reproduction, the separation
//! studies, sweeps, benchmarks and the command line (`granular`, in `main.rs`).
//!
//! Everything a scenario or plug-in author builds on is in the library (`granular`, crates/granular); this crate
//! only uses it. The Python module depends on both (it wraps runs from the library and studies from here).

pub mod cli;
pub mod studies;

/// The README's Rust examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeExamples;
