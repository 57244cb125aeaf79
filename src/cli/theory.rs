//! `granular theory …`: the hydrodynamic theory of a `vibrated_box` scene beside its simulation.

use super::figures::Figures;
use crate::studies::{lateral_eos, theory};
use clap::Subcommand;
use granular::driver::RunError;
use std::path::PathBuf;

/// The subcommands of `granular theory` (equations: Garzó & Dufty, Phys. Rev. E 59, 5895 (1999), d = 2).
#[derive(Subcommand, Debug)]
pub enum TheoryCommand {
    /// The steady, laterally uniform base state of the scene's bed: dp/dz = −n g, dq/dz = −ζ n T,
    /// q = −κ ∂T/∂z − μ ∂n/∂z, with GD99's (Phys. Rev. E 59, 5895, 1999; d = 2) Enskog transport and the base
    /// model's own boundary condition; q → 0 at the open top. Writes profile.csv (z, n, phi, T, p, q,
    /// mean_free_path, scale_height) and profile.svg; with --simulate, also a run of the scene (run/),
    /// comparison.csv and the simulated profile on profile.svg; with --grid, the uniform beds Nσ ∈ {1, 2, 4, 8}
    /// × ε ∈ {0.1, 0.2, 0.3, 0.4} and a thermal base at T_ref and 2 T_ref, and agreement.csv/.md.
    Profile {
        scene: PathBuf,
        /// Output folder.
        #[arg(long, default_value = "out/theory/profile")]
        out: PathBuf,
        /// Also run the scene (a uniform bed of width --width) and compare per height.
        #[arg(long)]
        simulate: bool,
        /// Compare on the whole grid of uniform beds (runs 18 simulations).
        #[arg(long)]
        grid: bool,
        /// Short runs in a narrow box (a look, not a verdict).
        #[arg(long)]
        quick: bool,
        /// Width of the simulated box (default 100, 50 with --quick).
        #[arg(long)]
        width: Option<f64>,
        /// Override a value of the scene file by dotted path.
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
        #[command(flatten)]
        figures: Figures,
    },
    /// Linear stability of the scene's base state: perturbations ∝ cos(kx) e^{st}, k = mπ/W for m = 1..=M, of
    /// the full linearised GD99 equations (Phys. Rev. E 59, 5895, 1999; d = 2) on a Chebyshev grid in z, solved
    /// as a generalised eigenproblem (QZ). Writes growth.csv (m, k, rank, growth_rate, frequency, kind,
    /// velocity_share, column_mass_share), eigenfunctions.csv (z, density, u, w, temperature of the fastest
    /// mode), growth.svg and eigenfunctions.svg.
    Stability {
        scene: PathBuf,
        /// Lateral mode numbers m = 1..=M (k = mπ/W).
        #[arg(long, default_value_t = 40)]
        modes: usize,
        /// Output folder.
        #[arg(long, default_value = "out/theory/stability")]
        out: PathBuf,
        /// Override a value of the scene file by dotted path.
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
        #[command(flatten)]
        figures: Figures,
    },
    /// The predicted map over Nσ × ε at the scene's reading and base (GD99, Phys. Rev. E 59, 5895, 1999; d = 2):
    /// the neutral curve of linear instability at the scene's W and as W → ∞, the convection onset where the
    /// fastest mode is a roll, and the base state's lateral-pressure spinodal d ln P/d ln N = 0. Writes map.csv,
    /// neutral.csv and map.svg (with a phase diagram's transition.csv and a lateral-eos spinodal_line.csv
    /// drawn beside when given).
    Map {
        scene: PathBuf,
        /// Comma-separated Nσ values.
        #[arg(long = "n-sigma", value_delimiter = ',', default_values_t = [1.0, 2.0, 4.0, 8.0])]
        n_sigma: Vec<f64>,
        /// Comma-separated ε values (ascending).
        #[arg(long, value_delimiter = ',', default_values_t = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9])]
        epsilon: Vec<f64>,
        /// Lateral mode numbers m = 1..=M per point.
        #[arg(long, default_value_t = 8)]
        modes: usize,
        /// A phase diagram's transition.csv (the measured ε_c(Nσ)).
        #[arg(long)]
        transition: Option<PathBuf>,
        /// A `lateral-eos --spinodal` spinodal_line.csv (the measured lateral-pressure spinodal).
        #[arg(long)]
        spinodal: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "out/theory/map")]
        out: PathBuf,
        /// Override a value of the scene file by dotted path.
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
        #[command(flatten)]
        figures: Figures,
    },
    /// The homogeneous cooling state's critical periodic box sides (GD99 transport, d = 2): L⊥ = 2π/k⊥ of the
    /// shear mode and L∥ = 2π/k∥ of the clustering mode, for every --restitution × --area-fraction, from the 3 × 3
    /// longitudinal modes and from the bed's Chebyshev/QZ operator in its cooling frame. Writes cooling.csv
    /// (restitution, area_fraction, l_shear, l_cluster, l_shear_collocation, l_cluster_collocation; a side is
    /// empty where the mode is stable at every size) and prints a line per point.
    Cooling {
        /// Comma-separated restitution coefficients α ∈ [0, 1].
        #[arg(long, value_delimiter = ',', default_values_t = [0.9, 0.7])]
        restitution: Vec<f64>,
        /// Comma-separated area fractions φ ∈ (0, 0.7].
        #[arg(long = "area-fraction", value_delimiter = ',', default_values_t = [0.1, 0.05])]
        area_fraction: Vec<f64>,
        /// Output folder.
        #[arg(long, default_value = "out/theory/cooling")]
        out: PathBuf,
    },
}

/// `--modes`: at least one lateral mode.
fn check_modes(modes: usize) -> Result<(), RunError> {
    if modes == 0 {
        return Err(granular::types::ConfigError::invalid("--modes", modes, "1 or more lateral mode numbers").into());
    }
    Ok(())
}

/// Run one `granular theory` subcommand.
pub fn run(command: TheoryCommand) -> Result<(), RunError> {
    let print = &mut |l: &str| println!("{l}");
    match command {
        TheoryCommand::Profile { scene, out, simulate, grid, quick, width, set, figures } => {
            figures.around(&out, || {
                let scenario = lateral_eos::scenario_of(&scene, &set)?;
                if let Some(w) = width {
                    granular::types::check_positive("--width", w)?;
                }
                let plan = theory::SimulationPlan::new(quick, width);
                if grid {
                    theory::grid_command(&scenario, plan, &out, print).map(|_| ())
                } else {
                    theory::profile_command(&scenario, &out, simulate.then_some(plan), print).map(|_| ())
                }
            })
        }
        TheoryCommand::Stability { scene, modes, out, set, figures } => figures.around(&out, || {
            check_modes(modes)?;
            let scenario = lateral_eos::scenario_of(&scene, &set)?;
            theory::stability_command(&scenario, modes, &out, print).map(|_| ())
        }),
        TheoryCommand::Cooling { restitution, area_fraction, out } => {
            theory::cooling_command(&restitution, &area_fraction, &out, print).map(|_| ())
        }
        TheoryCommand::Map { scene, n_sigma, epsilon, modes, transition, spinodal, out, set, figures } => {
            figures.around(&out.clone(), || map(scene, (n_sigma, epsilon), modes, (transition, spinodal), out, set))
        }
    }
}

/// `granular theory map`.
fn map(
    scene: PathBuf,
    (n_sigma, epsilon): (Vec<f64>, Vec<f64>),
    modes: usize,
    (transition, spinodal): (Option<PathBuf>, Option<PathBuf>),
    out: PathBuf,
    set: Vec<String>,
) -> Result<(), RunError> {
    let print = &mut |l: &str| println!("{l}");
    check_modes(modes)?;
    for n in &n_sigma {
        granular::types::check_positive("--n-sigma", *n)?;
    }
    for e in &epsilon {
        granular::types::check_positive("--epsilon", *e)?;
    }
    if epsilon.windows(2).any(|w| w[1] <= w[0]) {
        return Err(
            granular::types::ConfigError::invalid("--epsilon", format!("{epsilon:?}"), "ascending values").into()
        );
    }
    let scenario = lateral_eos::scenario_of(&scene, &set)?;
    let mut overlays = vec![];
    if let Some(path) = transition {
        let rows = lateral_eos::read_transition(&path)?;
        overlays
            .push(("ε_c: measured transition (phase diagram)".to_string(), rows.iter().map(|r| (r.0, r.1)).collect()));
    }
    if let Some(path) = spinodal {
        overlays.push(("ε_s: measured lateral-pressure spinodal".to_string(), theory::read_line("--spinodal", &path)?));
    }
    theory::map_command(&scenario, (&n_sigma, &epsilon), modes, &overlays, &out, print).map(|_| ())
}
