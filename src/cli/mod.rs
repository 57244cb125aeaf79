//! The `granular` command line.

mod checks;
mod depth;
mod figures;
mod leidenfrost;
mod quasi2d;
mod run;
mod scaling;
mod stress;
mod theory;

use crate::studies::{
    audit, bench, compare, compare_rough, convergence, heated_strip, hysteresis, lateral_eos, phase_diagram, render,
    reproduce, sweep, width, work_precision,
};
use clap::{Parser, Subcommand};
use figures::Figures;
use granular::config::Scene;
use granular::driver::{Checkpointing, RunError, interrupt};
use std::path::PathBuf;

/// The parsed command line (`granular --help` lists the commands).
#[derive(Parser, Debug)]
#[command(name = "granular", version, about = "Event-driven granular dynamics of inelastic hard discs")]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run a scene file and write summary.json, samples.csv, config.toml and snapshots/ to the output folder.
    /// SIGINT or SIGTERM writes a checkpoint and exits (code 130 or 143); `granular resume` continues.
    Run {
        scene: PathBuf,
        /// Output folder (default: out/<scene file stem>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Override a config value by dotted path, e.g. --set particles.0.count=500 (repeatable).
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
        /// Write OUT/checkpoint.bin (postcard, atomically) every T units of simulated time.
        #[arg(long, value_name = "T")]
        checkpoint_every: Option<f64>,
        /// Write a checkpoint at simulated time T and exit (continue with `granular resume OUT`).
        #[arg(long, value_name = "T")]
        stop_at: Option<f64>,
        /// Audit the live state every N events (overlaps, discs outside walls, non-finite values); a failed audit
        /// stops the run with the event count and time.
        #[arg(long, value_name = "N")]
        audit_every: Option<u64>,
        #[command(flatten)]
        figures: Figures,
    },
    /// Check a snapshot for overlapping discs and (with --scene) discs outside the scene's walls.
    Audit {
        file: PathBuf,
        /// The scene the snapshot belongs to: periodic images and boundaries.
        #[arg(long)]
        scene: Option<PathBuf>,
    },
    /// Continue a run from OUT/checkpoint.bin; the trajectory is bit-identical to the uninterrupted run.
    Resume {
        dir: PathBuf,
        #[command(flatten)]
        figures: Figures,
    },
    /// Run the paper's cases (ε below and above 0.3, thermal and stochastic bases, two widths, flux against N)
    /// and write report.md with one row per claim, and its plots.
    Reproduce {
        /// Short runs that finish in under 3 minutes on 2 cores (not conclusive).
        #[arg(long)]
        quick: bool,
        /// Output folder.
        #[arg(long, default_value = "out/reproduce")]
        out: PathBuf,
        #[command(flatten)]
        figures: Figures,
    },
    /// Draw a snapshot to scale (discs coloured by a value, the scene's walls and base, a caption, a colour bar) as
    /// SVG, PNG or PDF (by --out's extension; text in an embedded DejaVu Sans); a folder of snapshots gives one
    /// frame per snapshot in the --out folder, or a looping movie (--out FILE.gif or FILE.png).
    Render {
        /// An extended-XYZ snapshot, or a folder of them (e.g. OUT/snapshots).
        snapshot: PathBuf,
        /// The scene the snapshot belongs to: its boundaries are drawn and its box sets the horizontal extent.
        #[arg(long)]
        scene: Option<PathBuf>,
        /// The image (FILE.svg, FILE.png or FILE.pdf); for a folder of snapshots the frames' folder, or a looping
        /// movie (FILE.gif, or FILE.png for a full-colour animated PNG).
        #[arg(long)]
        out: PathBuf,
        /// Colour by speed, vx, height or id.
        #[arg(long, default_value = "speed")]
        color: String,
        /// Only x0 ≤ x ≤ x1 (an exploded view), as x0,x1.
        #[arg(long, value_name = "x0,x1")]
        window: Option<String>,
        /// Draw up to this height (default: the highest disc).
        #[arg(long, value_name = "Y")]
        top: Option<f64>,
        /// A GIF movie's frames per second.
        #[arg(long, default_value_t = 2.0)]
        fps: f64,
        /// A GIF movie's width in pixels (of the drawn area; its height follows the view).
        #[arg(long, default_value_t = 800)]
        pixels: u32,
        /// A PNG's width in pixels (instead of --dpi; the height keeps the picture's aspect ratio).
        #[arg(long, value_name = "PX")]
        width: Option<u32>,
        /// Spheres: the two axes drawn, across then up (default xz: a side view seen along y; xy: from above).
        #[arg(long, value_name = "AB")]
        axes: Option<String>,
        /// Spheres: only those whose centre lies in d0 ≤ d ≤ d1 along the axis the picture is seen along.
        #[arg(long, value_name = "d0,d1")]
        slab: Option<String>,
        #[command(flatten)]
        figures: Figures,
    },
    /// Map the paper's bed (W = 624) over ε × Nσ: separated, convecting or uniform per point, the transition line
    /// ε_c(Nσ), phase_diagram.csv, maps and report.md; resumable and shardable like `sweep`.
    PhaseDiagram {
        /// A 3 × 3 subgrid (ε = 0.1, 0.5, 1; Nσ = 1, 2, 3) with short runs (under 3 minutes on 2 cores).
        #[arg(long)]
        quick: bool,
        /// Output folder.
        #[arg(long, default_value = "out/phase_diagram")]
        out: PathBuf,
        /// Reading of the wall velocity U₀: amplitude (aω = U₀) or rms (aω = √2 U₀).
        #[arg(long, default_value = "amplitude")]
        reading: String,
        /// Comma-separated ε values instead of the grid's (a point with e² < 0 is an error).
        #[arg(long, value_delimiter = ',')]
        epsilon: Vec<f64>,
        /// Comma-separated Nσ values instead of the grid's.
        #[arg(long = "n-sigma", value_delimiter = ',')]
        n_sigma: Vec<f64>,
        /// Run only shard i of n (runs with index mod n = i); defaults to the Slurm array variables when set.
        #[arg(long, value_name = "i/n")]
        shard: Option<String>,
        /// Comma-separated `spinodal_line.csv` files of `lateral-eos --spinodal`: transition.svg draws their
        /// ε_s(Nσ) beside the measured ε_c(Nσ).
        #[arg(long, value_delimiter = ',')]
        spinodal: Vec<PathBuf>,
        /// Run nothing: redraw FOLDER/transition.svg from the transition.csv a finished phase diagram left in
        /// FOLDER and the --spinodal files.
        #[arg(long, value_name = "FOLDER", conflicts_with_all = ["quick", "epsilon", "n_sigma", "shard"])]
        redraw: Option<PathBuf>,
        #[command(flatten)]
        figures: Figures,
    },
    /// The lateral equation of state of a `vibrated_box` scene: the side walls' x-impulse per unit time P (the
    /// column's integrated lateral pressure) against discs per unit width N at the scene's own e and drive, in a
    /// box too narrow to separate; lateral_eos.csv, .svg, .md and d ln P / d ln N at the scene's Nσ (dP/dN < 0:
    /// laterally unstable, Argentina, Clerc & Soto 2002). Resumable like `reproduce`.
    LateralEos {
        scene: PathBuf,
        /// Comma-separated Nσ values (default: ten from Nσ/4 to 8 Nσ, three with --quick; the scene's own always).
        #[arg(long = "n-sigma", value_delimiter = ',')]
        n_sigma: Vec<f64>,
        /// Independent replicas per point (default 4, 2 with --quick).
        #[arg(long)]
        replicas: Option<usize>,
        /// Box width (default 52).
        #[arg(long)]
        width: Option<f64>,
        /// Three points, 2 replicas, 3000 time units each (under a minute on 2 cores; not conclusive).
        #[arg(long)]
        quick: bool,
        /// Output folder.
        #[arg(long, default_value = "out/lateral_eos")]
        out: PathBuf,
        /// Override a value of the scene file by dotted path, e.g. --set scenario.base.type=thermal_base.
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
        /// Scan the spinodal instead: at every (Nσ, ε) of --n-sigma (default 1 to 4) and --epsilon (default 0.1 to
        /// 1), the log-slope at the point's own e and drive; ε_s(Nσ) where it turns negative (spinodal.csv,
        /// spinodal_line.csv, spinodal.svg).
        #[arg(long)]
        spinodal: bool,
        /// Comma-separated ε values of the spinodal scan.
        #[arg(long, value_delimiter = ',')]
        epsilon: Vec<f64>,
        /// A phase diagram's transition.csv, drawn beside the spinodal line.
        #[arg(long)]
        transition: Option<PathBuf>,
        #[command(flatten)]
        figures: Figures,
    },
    /// The lateral relaxation length of a `vibrated_box` scene's uniform bed: a strip at W/2 heated steadily (its
    /// discs' kinetic energy multiplied by F at fixed intervals) beside a control bed; the decay length ℓ of the
    /// excess temperature away from the strip: heated_strip.csv, heated_strip_replicas.csv, .svg and .md.
    /// Resumable (each replica is kept).
    HeatedStrip {
        scene: PathBuf,
        /// Box width (default 312; 156 with --quick).
        #[arg(long)]
        width: Option<f64>,
        /// Width of the heated strip (default 32).
        #[arg(long)]
        strip: Option<f64>,
        /// Factor on the strip's kinetic energy at each kick, every 2 time units (default 1.1).
        #[arg(long)]
        factor: Option<f64>,
        /// Averaged time of each bed (default 30000; 2000 with --quick).
        #[arg(long)]
        time: Option<f64>,
        /// Independent replicas (default 4; 2 with --quick).
        #[arg(long)]
        replicas: Option<usize>,
        /// A narrower box and short runs (seconds; a look, not a measurement).
        #[arg(long)]
        quick: bool,
        /// Output folder.
        #[arg(long, default_value = "out/heated_strip")]
        out: PathBuf,
        /// Override a value of the scene file by dotted path.
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
        #[command(flatten)]
        figures: Figures,
    },
    /// The hydrodynamic theory of a `vibrated_box` scene beside its simulation: Navier–Stokes equations of
    /// smooth inelastic discs at the Enskog level from Garzó & Dufty, Phys. Rev. E 59, 5895 (1999), in d = 2.
    Theory {
        #[command(subcommand)]
        what: theory::TheoryCommand,
    },
    /// Quasi-static ramps in ε of a `vibrated_box` scene (down from a separated bed, up from a uniform one, the
    /// bed carried from step to step) and the waiting time until a uniform bed first separates at fixed ε:
    /// hysteresis.csv, waiting.csv, hysteresis.svg and .md. Resumable like `reproduce`.
    Hysteresis {
        scene: PathBuf,
        /// Three steps and one waiting-time point, short runs (a look, not a verdict).
        #[arg(long)]
        quick: bool,
        /// Independent replicas (default 4, 2 with --quick).
        #[arg(long)]
        replicas: Option<usize>,
        /// Output folder.
        #[arg(long, default_value = "out/hysteresis")]
        out: PathBuf,
        /// Override a value of the scene file by dotted path.
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
        #[command(flatten)]
        figures: Figures,
    },
    /// The smallest box width at which a `vibrated_box` scene's bed separates, at several ε, judged against the
    /// uniform bed (ε = 0.1) at every width; with the lateral correlation length of the bed's density
    /// fluctuations: width_threshold.csv, .svg and .md. Resumable like `reproduce`.
    WidthThreshold {
        scene: PathBuf,
        /// ε = 0.75 at W = 156 and 624, short runs (a look, not a verdict).
        #[arg(long)]
        quick: bool,
        /// Comma-separated ε (default 0.5,0.6,0.75,1).
        #[arg(long, value_delimiter = ',')]
        epsilon: Vec<f64>,
        /// Comma-separated widths W in σ (default 156,312,624,1248,2496,4992).
        #[arg(long, value_delimiter = ',')]
        widths: Vec<f64>,
        /// Independent replicas per point (default 2).
        #[arg(long)]
        replicas: Option<usize>,
        /// Output folder.
        #[arg(long, default_value = "out/width_threshold")]
        out: PathBuf,
        /// Override a value of the scene file by dotted path.
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
        #[command(flatten)]
        figures: Figures,
    },
    /// The paper's bed with a depth D (spheres; plates below 3σ, periodic from it): at each D the separation
    /// verdict at width W against the uniform bed and d ln P / d ln N at the scene's Nσ; depth.csv, .svg and .md,
    /// and regions.csv (the dense regions quarter by quarter of the runs). Resumable like `reproduce`.
    Depth(depth::DepthArgs),
    /// A vibrated bed's centre-of-mass rise and energy against the base's velocity amplitude v₀ and the layers N_ℓ,
    /// as discs and as spheres, with the exponents beside Yang & Candela's (α, β) and McNamara & Luding's (δ);
    /// scaling.csv, exponents.csv, scaling.svg and .md. Resumable like `reproduce`.
    Scaling(scaling::ScalingArgs),
    /// A driven quasi-2D layer (spheres between plates vibrating together) against equilibrium hard discs at the
    /// same area fraction: g(r)'s first peak and the bond order ⟨|ψ₆|⟩ (Reis, Ingale & Shattuck); quasi2d.csv,
    /// quasi2d_gr.csv, .md, .svg. Resumable like `reproduce`.
    Quasi2d(quasi2d::Quasi2dArgs),
    /// The granular Leidenfrost state (a dense layer floating on a dilute gas) in the plane of the drive
    /// S = (aω)²/(gσ) and the layers F, in the engine and in the hydrodynamic column, beside Eshuis et al. (2005);
    /// leidenfrost.csv, leidenfrost_boundary.csv, leidenfrost_profiles.csv, .md, .svg. Resumable like `reproduce`.
    Leidenfrost(leidenfrost::LeidenfrostArgs),
    /// Run one scene with each base model (independent replicas in parallel) and tabulate temperature, order
    /// parameter, energy injected per boundary impact, events/s and wall time, with error bars.
    CompareBases {
        scene: PathBuf,
        /// Comma-separated base models (default: all of vibrating_base, vibrating_base_small_amplitude,
        /// stochastic_base, stochastic_base_unweighted, thermal_base, sawtooth_base).
        #[arg(long, value_delimiter = ',')]
        bases: Vec<String>,
        /// Independent replicas per base.
        #[arg(long, default_value_t = 4)]
        replicas: usize,
        /// Output folder.
        #[arg(long, default_value = "out/compare")]
        out: PathBuf,
        /// Override a config value by dotted path, as for `run` (repeatable).
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
    },
    /// A vibrated box with smooth discs against rough ones (paired replicas), with the reproduction's separation
    /// criterion on each: does the separation survive friction? Writes compare_rough.md.
    CompareRough {
        scene: PathBuf,
        /// Comma-separated tangential restitutions β of the rough variants, each in [−1, 1].
        #[arg(long, value_delimiter = ',', default_values_t = [0.0, 0.5])]
        tangential_restitution: Vec<f64>,
        /// Tangential restitution of the base and side walls for the rough variants (default: smooth walls).
        #[arg(long)]
        wall_tangential_restitution: Option<f64>,
        /// Independent replicas per variant.
        #[arg(long, default_value_t = 4)]
        replicas: usize,
        /// Output folder.
        #[arg(long, default_value = "out/compare_rough")]
        out: PathBuf,
        /// Override a config value by dotted path, as for `run` (repeatable).
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
    },
    /// Run a scene and report the standard error of its key observables against simulated and wall time (table,
    /// convergence.csv, convergence.svg), with the wall time a target error needs.
    Convergence {
        scene: PathBuf,
        /// Output folder (default: out/convergence).
        #[arg(long, default_value = "out/convergence")]
        out: PathBuf,
        /// Override a config value by dotted path (repeatable).
        #[arg(long)]
        set: Vec<String>,
        #[command(flatten)]
        figures: Figures,
    },
    /// The approximations (small-amplitude and stochastic bases across wall frequencies, the TC guard across
    /// t_c) against the exact reference on one bed: error of T and of the order parameter against wall time.
    WorkPrecision {
        /// Shorter runs and fewer replicas.
        #[arg(long)]
        quick: bool,
        /// The 3D bed (examples/vibrated_bed_3d.toml) in place of the paper's box: work_precision_spheres.md and
        /// .csv, the mean height beside the temperature.
        #[arg(long)]
        spheres: bool,
        /// Output folder.
        #[arg(long, default_value = "out/work_precision")]
        out: PathBuf,
    },
    /// Expand SWEEP.toml (a grid or list of --set overrides × replicas) into one directory per run and run them
    /// in parallel; completed runs are skipped on re-launch.
    Sweep {
        sweep: PathBuf,
        /// Output folder (default: out/<sweep file stem>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Run only shard i of n (runs with index mod n = i); defaults to the Slurm array variables when set.
        #[arg(long, value_name = "i/n")]
        shard: Option<String>,
        /// Threads (0: all cores).
        #[arg(long, default_value_t = 0)]
        threads: usize,
        /// Print this shard's runs (id, point, replica, seed, overrides) without running them.
        #[arg(long)]
        list: bool,
        /// Create the runs' folders with their signac state points and stop (for signac or row to start them).
        #[arg(long)]
        init: bool,
        /// Run only the runs in these folders (run_NNNNN or signac job ids; paths count by their last part), as row
        /// passes an action its directories.
        #[arg(long, num_args = 1.., value_name = "FOLDER")]
        only: Vec<String>,
    },
    /// Merge the summaries of a sweep's completed runs into DIR/collected.csv and DIR/collected.json.
    Collect { dir: PathBuf },
    /// The stiff and extreme cases (inelastic collapse, a bed at rest, extreme bases, dense packings, long clocks)
    /// at full length: each must run to its end with every invariant holding, or stop with a clear error.
    Stress {
        /// The CI sizes (what `tests/extreme.rs` runs).
        #[arg(long)]
        quick: bool,
        /// Only the cases whose name contains this text.
        #[arg(long)]
        filter: Option<String>,
        /// Also write the outcomes as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Folder of the cases' runs (done markers: an interrupted launch continues).
        #[arg(long, default_value = "out/stress")]
        out: PathBuf,
    },
    /// Time fixed workloads on one thread (elastic discs at φ = 0.3 and 0.5 for N = 10³…10⁶, homogeneous cooling,
    /// the paper's box at Nσ = 1 and 5 with the vibrating, stochastic and thermal bases) and print a table.
    Bench {
        /// Also write the measurements as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// N ≤ 10⁴ and shorter timing.
        #[arg(long)]
        quick: bool,
        /// Only the workloads whose name contains this text.
        #[arg(long)]
        filter: Option<String>,
        /// Timed events of each single-thread workload (default 5 × 10⁵ with --quick, 3 × 10⁶ or 4N without);
        /// `bench/instructions.sh` counts fewer.
        #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
        events: Option<u64>,
        /// Time this scene's state instead of the fixed workloads (discs or spheres): `--warmup-time` time units,
        /// then `--collisions` pair collisions, with the pressure over the timed part (`bench/peers/`).
        #[arg(long, conflicts_with_all = ["quick", "filter", "events"])]
        scene: Option<PathBuf>,
        /// With `--scene`: override a scene key (KEY=VALUE), as `granular run --set`.
        #[arg(long, requires = "scene")]
        set: Vec<String>,
        /// With `--scene`: simulated time run before the timing starts.
        #[arg(long, default_value_t = 20.0, requires = "scene")]
        warmup_time: f64,
        /// With `--scene`: pair collisions timed.
        #[arg(long, default_value_t = 10_000_000, requires = "scene", value_parser = clap::value_parser!(u64).range(1..))]
        collisions: u64,
        /// With `--scene`: blocks the timed collisions are split into (the pressure's error from their spread).
        #[arg(long, default_value_t = 10, requires = "scene", value_parser = clap::value_parser!(u64).range(2..1000))]
        blocks: u64,
    },
    /// Scene-file utilities.
    Config {
        #[command(subcommand)]
        action: ConfigAction,
    },
}

#[derive(Subcommand, Debug)]
enum ConfigAction {
    /// Print the fully resolved scene (defaults filled in, overrides applied); the output is a valid scene file.
    Show {
        scene: PathBuf,
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
    },
}

/// `render`'s options from its flags.
fn render_options(
    colour: &str,
    [window, axes, slab]: [Option<&str>; 3],
    top: Option<f64>,
    fps: f64,
    pixels: u32,
    raster: granular::output::picture::Raster,
) -> Result<render::Options, RunError> {
    Ok(render::Options {
        colour: render::ColourKey::parse(colour)?,
        window: window.map(render::Window::parse).transpose()?,
        top,
        fps,
        pixels,
        raster,
        axes: axes.map(render::Axes::parse).transpose()?,
        slab: slab.map(|s| render::Window::parse_flag("--slab", s)).transpose()?,
    })
}

/// Run the command line; returns the process exit code.
pub fn main() -> i32 {
    let cli = Cli::parse();
    // Every command that runs scenes checkpoints on SIGINT/SIGTERM; the quick ones (and `bench`, whose timing a
    // checkpoint would spoil) end at once.
    let long = !matches!(
        cli.command,
        Command::Audit { .. }
            | Command::Collect { .. }
            | Command::Config { .. }
            | Command::Bench { .. }
            | Command::Sweep { list: true, .. }
            | Command::Sweep { init: true, .. }
    );
    // Both libraries' handlers (each has its own flags; a scene of spheres runs in granular3d's driver).
    if long && let Err(e) = interrupt::install().and_then(|()| granular3d::driver::interrupt::install()) {
        eprintln!("error: cannot install the SIGINT/SIGTERM handlers: {e}");
        return 2;
    }
    let result = match cli.command {
        Command::Run { scene, out, set, checkpoint_every, stop_at, audit_every, figures } => {
            let out = out.unwrap_or_else(|| granular::driver::default_out(&scene, "run"));
            match Scene::dimensions_of(&scene, &set) {
                Ok(3) => return run::run_spheres(&scene, out, &set, checkpoint_every, stop_at, audit_every),
                Ok(_) => {}
                Err(e) => return granular::driver::runner::exit_code(Err(e.into())),
            }
            let checkpointing =
                Checkpointing { every: checkpoint_every, stop_at, audit_every, audit_at_samples: false };
            figures.around(&out.clone(), || run::run_scene(&scene, out, &set, checkpointing))
        }
        Command::Resume { dir, .. } if run::holds_spheres(&dir) => return run::resume_spheres(&dir),
        Command::Resume { dir, figures } => figures.around(&dir, || run::resume(&dir)),
        Command::Audit { file, scene } => audit::audit(&file, scene.as_deref(), &mut |l| println!("{l}")),
        Command::Reproduce { quick, out, figures } => figures.around(&out, || reproduce::reproduce(&out, quick)),
        Command::Render { snapshot, scene, out, color, window, top, fps, pixels, width, axes, slab, figures } => {
            (|| {
                figures.only_for_folders(&out)?;
                let texts = [window.as_deref(), axes.as_deref(), slab.as_deref()];
                let options = render_options(&color, texts, top, fps, pixels, figures.raster(width))?;
                let draw = || render::render(&snapshot, scene.as_deref(), &out, &options, &mut |l| println!("{l}"));
                if out.extension().is_none() { figures.around(&out, draw) } else { draw() }
            })()
        }
        Command::PhaseDiagram { quick, out, reading, epsilon, n_sigma, shard, spinodal, redraw, figures } => {
            phase_diagram::reading(&reading).map_err(RunError::from).and_then(|r| {
                let print = &mut |l: &str| println!("{l}");
                if let Some(folder) = redraw {
                    return figures.around(&folder, || phase_diagram::redraw(&folder, r, &spinodal, print));
                }
                let plan = phase_diagram::Plan::new(quick, epsilon, n_sigma);
                figures.around(&out, || {
                    phase_diagram::phase_diagram(&out, &plan, r, shard.as_deref(), &spinodal, print).map(|_| ())
                })
            })
        }
        Command::Convergence { scene, out, set, figures } => {
            figures.around(&out, || convergence::convergence(&scene, &out, &set, &mut |l| println!("{l}")))
        }
        Command::WorkPrecision { quick, out, spheres: false } => {
            work_precision::work_precision(&out, quick, &mut |l| println!("{l}"))
        }
        Command::WorkPrecision { quick, out, spheres: true } => {
            work_precision::work_precision_spheres(&out, quick, &mut |l| println!("{l}"))
        }
        Command::Sweep { sweep, out, shard, threads, list, init, only } => {
            let options = sweep::Options { shard: shard.as_deref(), threads, list, init, only: &only };
            sweep::sweep(&sweep, out, &options, &mut |l| println!("{l}"))
        }
        Command::Collect { dir } => sweep::collect(&dir).map(|_| ()),
        Command::Stress { quick, filter, json, out } => stress::stress(quick, filter.as_deref(), json.as_deref(), &out),
        Command::Bench { json, scene: Some(scene), set, warmup_time, collisions, blocks, .. } => {
            let options =
                bench::StateOptions { scene: &scene, set: &set, warmup_time, collisions, blocks: blocks as usize };
            bench::bench_state(&options, json.as_deref(), &mut |l| println!("{l}"))
        }
        Command::Bench { json, quick, filter, events, scene: None, .. } => {
            bench::bench(json.as_deref(), quick, filter.as_deref(), events, &mut |l| println!("{l}"))
        }
        Command::CompareBases { scene, bases, replicas, out, set } => {
            compare::compare_bases(&scene, &bases, replicas, &out, &set, &mut |l| println!("{l}")).map(|_| ())
        }
        Command::CompareRough { scene, tangential_restitution, wall_tangential_restitution, replicas, out, set } => {
            compare_rough::compare_roughness(
                &scene,
                &tangential_restitution,
                wall_tangential_restitution,
                replicas,
                &out,
                &set,
                &mut |l| println!("{l}"),
            )
            .map(|_| ())
        }
        Command::LateralEos {
            scene,
            n_sigma,
            replicas,
            width,
            quick,
            out,
            set,
            spinodal,
            epsilon,
            transition,
            figures,
        } => figures.around(&out, || {
            lateral_eos::scenario_of(&scene, &set).map_err(RunError::from).and_then(|reference| {
                checks::check_lateral(&n_sigma, replicas, width)?;
                let print = &mut |l: &str| println!("{l}");
                if spinodal {
                    let plan = lateral_eos::SpinodalPlan::new(quick, n_sigma, epsilon, replicas, width);
                    lateral_eos::spinodal(&scene, &set, &plan, transition.as_deref(), &out, print).map(|_| ())
                } else {
                    let plan = lateral_eos::Plan::new(quick, reference.n_sigma, n_sigma, replicas, width);
                    lateral_eos::lateral_eos(&scene, &set, &plan, &out, print).map(|_| ())
                }
            })
        }),
        Command::Hysteresis { scene, quick, replicas, out, set, figures } => figures.around(&out, || {
            lateral_eos::scenario_of(&scene, &set).map_err(RunError::from).and_then(|base| {
                checks::check_lateral(&[], replicas, None)?;
                let plan = hysteresis::Plan::new(quick, replicas);
                hysteresis::hysteresis(&base, &plan, &out, &mut |l| println!("{l}")).map(|_| ())
            })
        }),
        Command::Depth(args) => args.run(),
        Command::Scaling(args) => args.run(),
        Command::Quasi2d(args) => args.run(),
        Command::Leidenfrost(args) => args.run(),
        Command::WidthThreshold { scene, quick, epsilon, widths, replicas, out, set, figures } => {
            figures.around(&out, || {
                lateral_eos::scenario_of(&scene, &set).map_err(RunError::from).and_then(|base| {
                    checks::check_lateral(&[], replicas, None)?;
                    for w in &widths {
                        granular::types::check_positive("--widths", *w)?;
                    }
                    for e in &epsilon {
                        granular::types::check_range("--epsilon", *e, 0.0, f64::MAX)?;
                    }
                    let plan = width::Plan::new(quick, epsilon, widths, replicas);
                    width::width_threshold(&base, &plan, &out, &mut |l| println!("{l}")).map(|_| ())
                })
            })
        }
        Command::HeatedStrip { scene, width, strip, factor, time, replicas, quick, out, set, figures } => figures
            .around(&out, || {
                lateral_eos::scenario_of(&scene, &set).map_err(RunError::from).and_then(|base| {
                    let mut plan = heated_strip::Plan::new(quick, width, strip, time, replicas);
                    plan.factor = factor.unwrap_or(plan.factor);
                    heated_strip::heated_strip(&base, &plan, &out, &mut |l| println!("{l}")).map(|_| ())
                })
            }),
        Command::Theory { what } => theory::run(what),
        Command::Config { action: ConfigAction::Show { scene, set } } => match Scene::dimensions_of(&scene, &set) {
            Ok(3) => {
                let shown = granular3d::config::Scene::load(&scene, &set).map(|s| print!("{}", s.to_toml()));
                return granular3d::driver::runner::exit_code(shown.map_err(|e| e.into()));
            }
            Ok(_) => Scene::load(&scene, &set).map(|s| print!("{}", s.to_toml())).map_err(|e| e.into()),
            Err(e) => Err(e.into()),
        },
    };
    granular::driver::runner::exit_code(result)
}
