//! `granular depth`: the paper's bed with a third dimension (the study is `studies::depth`).

use super::figures::Figures;
use crate::studies::{depth, lateral_eos};
use granular::driver::RunError;
use granular::types::{ConfigError, check_positive};
use std::path::PathBuf;

/// The command's arguments.
#[derive(clap::Args, Debug)]
pub struct DepthArgs {
    /// A `vibrated_box` scene (its point: Nσ, ε, ν°, the base).
    scene: PathBuf,
    /// Comma-separated depths D in σ (default 1.2,2,5,20; at least 1).
    #[arg(long, value_delimiter = ',')]
    depths: Vec<f64>,
    /// Width of the separation runs (default 624; 156 with --quick).
    #[arg(long)]
    width: Option<f64>,
    /// Independent replicas per run (default 2).
    #[arg(long)]
    replicas: Option<usize>,
    /// Plates at y = 0 and D at every depth (default: below 3σ only, periodic from 3σ).
    #[arg(long)]
    plates: bool,
    /// W = 156, 3000 time units, the slope from three N of 2000 (a look, not a verdict).
    #[arg(long)]
    quick: bool,
    /// Output folder.
    #[arg(long, default_value = "out/depth")]
    out: PathBuf,
    /// Override a value of the scene file by dotted path.
    #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
    set: Vec<String>,
    #[command(flatten)]
    figures: Figures,
}

impl DepthArgs {
    /// Check the flags, run (or continue) the study, and draw its figures in the chosen formats.
    pub fn run(self) -> Result<(), RunError> {
        let DepthArgs { scene, depths, width, replicas, plates, quick, out, set, figures } = self;
        figures.around(&out, || {
            let reference = lateral_eos::scenario_of(&scene, &set)?;
            if reference.depth.is_some() {
                let allowed = "a scene of discs (the study gives the depth)";
                return Err(ConfigError::invalid("scenario.depth", format!("{:?}", reference.depth), allowed).into());
            }
            for d in &depths {
                check_positive("--depths", *d)?;
                if *d < 1.0 {
                    return Err(
                        ConfigError::invalid("--depths", d, "at least 1 (σ): a sphere fits between plates").into()
                    );
                }
            }
            if let Some(w) = width {
                check_positive("--width", w)?;
            }
            if let Some(r) = replicas.filter(|&r| r < 2) {
                return Err(
                    ConfigError::invalid("--replicas", r, "2 or more (the error bars are across replicas)").into()
                );
            }
            let mut plan = depth::Plan::new(quick, reference.n_sigma, depths, width, replicas);
            plan.plates = plates;
            depth::depth(&reference, &plan, &out, &mut |l| println!("{l}")).map(|_| ())
        })
    }
}
