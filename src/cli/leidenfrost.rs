//! `granular leidenfrost`: the Leidenfrost state's boundaries in the (S, F) plane (the study is
//! `studies::leidenfrost`).

use super::figures::Figures;
use crate::studies::leidenfrost;
use granular::driver::RunError;
use granular::types::check_positive;
use std::path::PathBuf;

/// The command's arguments.
#[derive(clap::Args, Debug)]
pub struct LeidenfrostArgs {
    /// Comma-separated layers F, discs per σ of base (default 2,4,6,8,12,16,24; 4,8,16 with --quick).
    #[arg(long, value_delimiter = ',')]
    layers: Vec<f64>,
    /// Comma-separated drives S = (aω)²/(gσ) (default 1,4,9,16,25,36,49,64,81; 4,16,36,64 with --quick).
    #[arg(long, value_delimiter = ',')]
    strengths: Vec<f64>,
    /// The base's radian frequency ω in √(g/σ) (default 20).
    #[arg(long)]
    omega: Option<f64>,
    /// Disc–disc restitution e, in (0, 1) (default 0.9).
    #[arg(long)]
    restitution: Option<f64>,
    /// Box width W in σ (default 100; 50 with --quick).
    #[arg(long)]
    width: Option<f64>,
    /// Independent replicas per point (default 3; 2 with --quick).
    #[arg(long)]
    replicas: Option<usize>,
    /// A coarser grid, W = 50 and 2 replicas of 600 time units: a look, not a verdict.
    #[arg(long)]
    quick: bool,
    /// Output folder.
    #[arg(long, default_value = "out/leidenfrost")]
    out: PathBuf,
    #[command(flatten)]
    figures: Figures,
}

impl LeidenfrostArgs {
    /// Check the flags, run (or continue) the study, and draw its figure in the chosen formats.
    pub fn run(self) -> Result<(), RunError> {
        let LeidenfrostArgs { layers, strengths, omega, restitution, width, replicas, quick, out, figures } = self;
        figures.around(&out, || {
            for f in &layers {
                check_positive("--layers", *f)?;
            }
            for s in &strengths {
                check_positive("--strengths", *s)?;
            }
            super::checks::check_replicas(replicas)?;
            let mut plan = leidenfrost::Plan::new(quick, layers, strengths, replicas);
            if let Some(w) = omega {
                check_positive("--omega", w)?;
                plan.omega = w;
            }
            super::checks::check_restitution(restitution)?;
            if let Some(e) = restitution {
                plan.restitution = e;
            }
            if let Some(w) = width {
                check_positive("--width", w)?;
                plan.width = w;
            }
            leidenfrost::leidenfrost(&plan, &out, &mut |l| println!("{l}")).map(|_| ())
        })
    }
}
