//! `granular depth`: the paper's bed with a third dimension (the study is `studies::depth`).

use super::figures::Figures;
use crate::studies::{depth, lateral_eos, monolayer};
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
    /// Comma-separated ε: instead of the separation rows, the lateral slope at each ε and each depth and the
    /// spinodal ε_s(D) where it turns negative (spinodal.csv, spinodal_line.csv, .md, .svg).
    #[arg(long, value_delimiter = ',')]
    spinodal: Vec<f64>,
    /// Comma-separated ε: instead of the separation rows, the separation verdict at each ε and each depth at the
    /// width (phase.csv, phase.md: the phase diagram's row per depth).
    #[arg(long, value_delimiter = ',')]
    phase: Vec<f64>,
    /// Instead of the separation rows: the disc bed against a monolayer of spheres between plates `--gap` apart at
    /// the same drive and grains per unit width, observable by observable (monolayer.csv, .md, .svg; W = 624 or
    /// --width; 4 replicas of 2 × 10⁴, or 2 of 3000 with --quick).
    #[arg(long)]
    monolayer: bool,
    /// The monolayer's plate gap in σ, at least 1 (default 1.2).
    #[arg(long)]
    gap: Option<f64>,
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
        let DepthArgs {
            scene,
            depths,
            width,
            replicas,
            plates,
            quick,
            spinodal,
            phase,
            monolayer,
            gap,
            out,
            set,
            figures,
        } = self;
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
            super::checks::check_replicas(replicas)?;
            if let Some(g) = gap.filter(|g| !(*g >= 1.0 && g.is_finite())) {
                return Err(ConfigError::invalid("--gap", g, "at least 1 (σ): a sphere fits between plates").into());
            }
            let modes =
                [(!phase.is_empty(), "--phase"), (!spinodal.is_empty(), "--spinodal"), (monolayer, "--monolayer")];
            let chosen: Vec<&str> = modes.iter().filter(|m| m.0).map(|m| m.1).collect();
            if chosen.len() > 1 {
                let allowed = "one of --phase, --spinodal and --monolayer at a time";
                return Err(ConfigError::invalid(chosen[1], chosen.join(" with "), allowed).into());
            }
            if monolayer {
                let mut plan = monolayer::Plan::new(quick, width, replicas);
                plan.gap = gap.unwrap_or(plan.gap);
                return monolayer::monolayer(&reference, &plan, &out, &mut |l| println!("{l}")).map(|_| ());
            }
            let mut plan = depth::Plan::new(quick, reference.n_sigma, depths, width, replicas);
            plan.plates = plates;
            let print = &mut |l: &str| println!("{l}");
            if !phase.is_empty() {
                return depth::phase(
                    &reference,
                    &plan,
                    &depth::epsilon_scan(&reference, "--phase", phase, 1)?,
                    &out,
                    print,
                )
                .map(|_| ());
            }
            if spinodal.is_empty() {
                return depth::depth(&reference, &plan, &out, print).map(|_| ());
            }
            depth::spinodal(
                &reference,
                &plan,
                &depth::epsilon_scan(&reference, "--spinodal", spinodal, 2)?,
                &out,
                print,
            )
            .map(|_| ())
        })
    }
}
