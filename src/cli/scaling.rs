//! `granular scaling`: a vibrated bed's rise and energy against v₀ and N_ℓ (the study is `studies::scaling`).

use super::figures::Figures;
use crate::studies::scaling;
use granular::driver::RunError;
use granular::types::{ConfigError, check_positive};
use std::path::PathBuf;

/// The command's arguments.
#[derive(clap::Args, Debug)]
pub struct ScalingArgs {
    /// Comma-separated dimensions: 2 (discs), 3 (spheres) or both (default 2,3).
    #[arg(long, value_delimiter = ',')]
    dims: Vec<usize>,
    /// Comma-separated layers N_ℓ, grains per σ (per σ²) of base (default 1.5,3,6).
    #[arg(long, value_delimiter = ',')]
    layers: Vec<f64>,
    /// Comma-separated base velocity amplitudes v₀ = aω in √(gσ) (default 2,3,4.5,6.75).
    #[arg(long, value_delimiter = ',')]
    speeds: Vec<f64>,
    /// The base's radian frequency ω in √(g/σ) (default 4.25).
    #[arg(long)]
    omega: Option<f64>,
    /// Grain–grain restitution e, in (0, 1) (default 0.9).
    #[arg(long)]
    restitution: Option<f64>,
    /// Independent replicas per point (default 4; 2 with --quick).
    #[arg(long)]
    replicas: Option<usize>,
    /// 2 replicas of 1000 time units (averages after 250): a look, not a verdict.
    #[arg(long)]
    quick: bool,
    /// Output folder.
    #[arg(long, default_value = "out/scaling")]
    out: PathBuf,
    #[command(flatten)]
    figures: Figures,
}

impl ScalingArgs {
    /// Check the flags, run (or continue) the study, and draw its figure in the chosen formats.
    pub fn run(self) -> Result<(), RunError> {
        let ScalingArgs { dims, layers, speeds, omega, restitution, replicas, quick, out, figures } = self;
        figures.around(&out, || {
            if let Some(d) = dims.iter().find(|&&d| d != 2 && d != 3) {
                return Err(ConfigError::invalid("--dims", d, "2 (discs) or 3 (spheres)").into());
            }
            for n in &layers {
                check_positive("--layers", *n)?;
            }
            for v in &speeds {
                check_positive("--speeds", *v)?;
            }
            super::checks::check_replicas(replicas)?;
            let mut plan = scaling::Plan::new(quick, dims, layers, speeds, replicas);
            if plan.speeds.len() < 2 {
                return Err(ConfigError::invalid("--speeds", plan.speeds.len(), "at least 2 values (a slope)").into());
            }
            if let Some(w) = omega {
                check_positive("--omega", w)?;
                plan.omega = w;
            }
            super::checks::check_restitution(restitution)?;
            if let Some(e) = restitution {
                plan.restitution = e;
            }
            scaling::scaling(&plan, &out, &mut |l| println!("{l}")).map(|_| ())
        })
    }
}
