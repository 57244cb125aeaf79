//! Studies: the commands made of runs and analysis — the paper's reproduction, base-model comparisons, error
//! against run time, work–precision, sweeps and their collection, benchmarks, snapshot audits. Each runs scenes
//! through the [run driver](crate::driver) and hands the lines it reports to a [`Print`] the caller chooses (the
//! command line prints them); files are written to the output folder.

pub mod audit;
pub mod bench;
pub mod compare;
pub mod convergence;
pub mod phase_diagram;
pub mod render;
pub mod reproduce;
pub mod sweep;
pub mod work_precision;

/// Where a study's report lines go (one line or block per call, without the final newline).
pub type Print<'a> = &'a mut dyn FnMut(&str);
