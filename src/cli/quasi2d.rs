//! `granular quasi2d`: a driven quasi-2D layer against equilibrium hard discs (the study is `studies::quasi2d`).

use super::figures::Figures;
use crate::studies::quasi2d;
use granular::driver::RunError;
use granular::types::ConfigError;
use std::path::PathBuf;

/// The command's arguments.
#[derive(clap::Args, Debug)]
pub struct Quasi2dArgs {
    /// Comma-separated in-plane area fractions φ, each in (0, 0.75] (default 0.4,0.55,0.65,0.7; 0.55,0.7 with
    /// --quick).
    #[arg(long, value_delimiter = ',')]
    fractions: Vec<f64>,
    /// Independent replicas per φ and kind (default 2).
    #[arg(long)]
    replicas: Option<usize>,
    /// L = 20 and short runs (a look, not a verdict).
    #[arg(long)]
    quick: bool,
    /// The plates' gap h in σ, in (1, 2]: one sphere fits, two stacked do not (default 1.6).
    #[arg(long)]
    gap: Option<f64>,
    /// Output folder.
    #[arg(long, default_value = "out/quasi2d")]
    out: PathBuf,
    #[command(flatten)]
    figures: Figures,
}

impl Quasi2dArgs {
    /// Check the flags, run (or continue) the study, and draw its figure in the chosen formats.
    pub fn run(self) -> Result<(), RunError> {
        let Quasi2dArgs { fractions, replicas, quick, gap, out, figures } = self;
        figures.around(&out, || {
            if let Some(f) = fractions.iter().find(|f| !(**f > 0.0 && **f <= 0.75)) {
                return Err(ConfigError::invalid("--fractions", f, "area fractions in (0, 0.75]").into());
            }
            super::checks::check_replicas(replicas)?;
            if let Some(h) = gap.filter(|h| !(*h > 1.0 && *h <= 2.0)) {
                return Err(ConfigError::invalid(
                    "--gap",
                    h,
                    "a gap in σ in (1, 2]: one sphere fits, two stacked do not",
                )
                .into());
            }
            let mut plan = quasi2d::Plan::new(quick, fractions, replicas);
            plan.gap = gap.unwrap_or(plan.gap);
            quasi2d::quasi2d(&plan, &out, &mut |l| println!("{l}")).map(|_| ())
        })
    }
}
