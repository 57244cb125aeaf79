//! The run driver: one loop for every command that runs a scene (`run`, `resume`, `sweep`, `reproduce`,
//! `compare-bases`, `convergence`, `work-precision`, `stress`).
//!
//! It keeps the schedule of samples, snapshots and checkpoints, runs the audits, polls the signal flag, reports
//! progress through a [`Progress`] the caller chooses, feeds the observers, and writes `samples.csv`, the
//! observers' files and the typed [`Summary`]. A stall (inelastic collapse) or a fault stops it with what was
//! sampled so far on disk. [`Job`] adds done markers, so a command made of many runs continues where an
//! interrupted launch stopped.

pub mod interrupt;
mod job;
pub mod summary;

pub use job::{Job, JobOutcome, run_jobs};
pub use summary::{AuditRecord, EnergyBalance, EventTotals, Observables, Summary};

use crate::config::{ConfigError, Scene};
use crate::engine::{EngineState, FreeFlight, Halt, SimView, Simulation};
use crate::observe::{Observer, Scalars};
use crate::output::{vtk, write_atomic, xyz};
use crate::scene::{AnySimulation, WithSimulation, build_and};
use crate::types::OVERLAP_TOLERANCE;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Errors of a run: bad configuration, a file that could not be written, or a run that could not go on.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// A scene or command-line value that is not allowed.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// An output file that could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The run stopped because time stalled or an event gave a non-finite value; what was sampled so far is
    /// written.
    #[error("{0}")]
    Stalled(String),
    /// An audit of the live state found overlaps, wall penetrations or non-finite values.
    #[error("{0}")]
    AuditFailed(String),
    /// A check over several runs failed (stress cases that did not end as they must, a snapshot audit).
    #[error("{0}")]
    CheckFailed(String),
    /// SIGINT or SIGTERM arrived: samples and a checkpoint are written, and `granular resume` continues the run.
    #[error("{line}")]
    Interrupted {
        /// The signal's number.
        signal: i32,
        /// What the run says about where it stopped.
        line: String,
    },
}

/// Write `bytes` to `path` atomically, as a [`RunError`] on failure.
pub fn write(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    write_atomic(path, bytes).map_err(|source| RunError::Write { path: path.to_path_buf(), source })
}

/// Samples per run when `run.sample_every` is not given.
const DEFAULT_SAMPLES: u64 = 200;

/// How a run checkpoints: every `every` units of simulated time, and/or once at `stop_at` (then it exits).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct Checkpointing {
    /// Checkpoint every this much simulated time.
    pub every: Option<f64>,
    /// Checkpoint at this simulated time and stop.
    pub stop_at: Option<f64>,
    /// Audit the live state (overlaps, walls, finiteness) every this many events.
    pub audit_every: Option<u64>,
    /// Also audit at every sample, recording the largest overlap and penetration found in the summary
    /// (`audits`): the stress cases' invariant watch.
    #[serde(default)]
    pub audit_at_samples: bool,
}

impl Checkpointing {
    /// Refuse values no run can use, naming the flag.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (key, v) in [("--checkpoint-every", self.every), ("--stop-at", self.stop_at)] {
            if let Some(v) = v.filter(|v| !(v.is_finite() && *v > 0.0)) {
                return Err(ConfigError::invalid(key, v, "a finite simulated time > 0"));
            }
        }
        if self.audit_every == Some(0) {
            return Err(ConfigError::invalid("--audit-every", 0, "a number of events ≥ 1"));
        }
        Ok(())
    }
}

/// How a run tells the world how far it is, and hears that it should stop; the command line draws a bar or prints
/// lines.
pub trait Progress {
    /// Called after every segment of the run (often: keep it cheap).
    fn tick(&mut self, _time: f64, _t_end: f64) {}
    /// Asked after every segment (at most [`interrupt::POLL_EVENTS`] events apart): the number of a signal that
    /// asks the run to checkpoint and stop, if one arrived. By default the process's SIGINT/SIGTERM flag
    /// ([`interrupt::requested`]); a host with its own signal handling (the Python module) answers from that.
    fn interrupted(&mut self) -> Option<i32> {
        interrupt::requested()
    }
    /// Called at every tenth of the run's time.
    fn milestone(&mut self, _time: f64, _t_end: f64, _events: u64, _wall: f64) {}
    /// The run has ended (or stopped).
    fn finish(&mut self) {}
}

/// A log line at every tenth of the run, labelled with the run's folder: for runs side by side.
pub struct LogLines(pub String);
impl Progress for LogLines {
    fn milestone(&mut self, time: f64, t_end: f64, events: u64, wall: f64) {
        eprintln!("[{}] t = {time:.4e} ({:.0} %), {events} events, {wall:.1} s", self.0, 100.0 * time / t_end);
    }
}

/// Bumped whenever the checkpoint layout changes.
const CHECKPOINT_VERSION: u32 = 2;
/// The checkpoint's file name in a run's folder.
pub const CHECKPOINT_FILE: &str = "checkpoint.bin";

/// What `checkpoint.bin` holds: the resolved scene, the engine and the driver.
#[derive(Serialize, Deserialize)]
struct Checkpoint {
    version: u32,
    scene_toml: String,
    scene_path: PathBuf,
    base_dir: PathBuf,
    checkpointing: Checkpointing,
    engine: EngineState,
    driver: DriverState,
}

/// The run loop's own state.
#[derive(Clone, Serialize, Deserialize)]
struct DriverState {
    /// The state of the scalars, then of each observer in scene order.
    observers: Vec<Vec<u8>>,
    next_sample: u64,
    next_snap: u64,
    next_progress: u64,
    next_checkpoint: u64,
    initial_energy: f64,
    /// Wall seconds spent before this process (earlier segments of a resumed run).
    wall_before: f64,
    /// The audits so far, when the run audits at its samples.
    audits: Option<AuditRecord>,
}

/// What a finished run hands back to its caller.
pub struct Outcome {
    /// One line for the log.
    pub line: String,
    /// summary.json's contents (`None` when the run stopped at `--stop-at`).
    pub summary: Option<Summary>,
}

/// A run of one scene into one folder.
pub struct Run<'a> {
    /// The scene.
    pub scene: &'a Scene,
    /// The output folder.
    pub out: &'a Path,
    /// The scene's file (recorded in the summary and the checkpoint).
    pub scene_path: &'a Path,
    /// Checkpoints and audits.
    pub checkpointing: Checkpointing,
}

impl Run<'_> {
    /// Run the scene from its start, writing `config.toml` first.
    pub fn start(&self, progress: &mut dyn Progress) -> Result<Outcome, RunError> {
        self.checkpointing.validate()?;
        write(&self.out.join("config.toml"), self.scene.to_toml().as_bytes())?;
        build_and(self.scene, Loop { run: self, progress, resume: None })?
    }
}

/// Run `scene` into `out`, continuing from `out`'s checkpoint when one of this very scene is there (an
/// interrupted earlier launch); a checkpoint of another scene is replaced by a fresh run.
pub fn run_or_resume(
    scene: &Scene,
    out: &Path,
    scene_path: &Path,
    checkpointing: Checkpointing,
) -> Result<Outcome, RunError> {
    if out.join(CHECKPOINT_FILE).exists() {
        let (cp, saved) = load_checkpoint(out)?;
        if cp.scene_toml == scene.to_toml() {
            eprintln!("[{}] continuing from its checkpoint at t = {:.6}", out.display(), cp.engine.time());
            return continue_from(out, cp, &saved, &mut LogLines(out.display().to_string()));
        }
        eprintln!("[{}] the checkpoint there is of another scene: starting afresh", out.display());
    }
    Run { scene, out, scene_path, checkpointing }.start(&mut LogLines(out.display().to_string()))
}

/// `granular resume DIR`: continue the run whose checkpoint is in DIR, writing to DIR.
pub fn resume(dir: &Path, progress: &mut dyn Progress) -> Result<Outcome, RunError> {
    let (cp, scene) = load_checkpoint(dir)?;
    continue_from(dir, cp, &scene, progress)
}

fn load_checkpoint(dir: &Path) -> Result<(Checkpoint, Scene), RunError> {
    load_checkpoint_file(&dir.join(CHECKPOINT_FILE))
}

fn load_checkpoint_file(path: &Path) -> Result<(Checkpoint, Scene), RunError> {
    let bad = |what: String| ConfigError::invalid("checkpoint", path.display(), what);
    let bytes = std::fs::read(path).map_err(|e| bad(format!("a readable checkpoint file ({e})")))?;
    let cp: Checkpoint =
        postcard::from_bytes(&bytes).map_err(|e| bad(format!("a checkpoint written by this version ({e})")))?;
    if cp.version != CHECKPOINT_VERSION {
        return Err(bad(format!("checkpoint format {CHECKPOINT_VERSION}, found {}", cp.version)).into());
    }
    let mut scene = Scene::parse(&cp.scene_toml, &cp.scene_path.display().to_string(), &[])?;
    scene.base_dir = cp.base_dir.clone();
    Ok((cp, scene))
}

fn continue_from(dir: &Path, cp: Checkpoint, scene: &Scene, progress: &mut dyn Progress) -> Result<Outcome, RunError> {
    let bad = |what: String| ConfigError::invalid("checkpoint", dir.join(CHECKPOINT_FILE).display(), what);
    // A killed process may have left half-written temporaries; the files they were for are intact.
    for d in [dir.to_path_buf(), dir.join("snapshots")] {
        crate::output::remove_stale_temporaries(&d).map_err(|source| RunError::Write { path: d.clone(), source })?;
    }
    // A resumed run goes on to the end, or to a --stop-at that a signal came before.
    let stop_at = cp.checkpointing.stop_at.filter(|&t| t > cp.engine.time());
    let checkpointing = Checkpointing { stop_at, ..cp.checkpointing };
    let run = Run { scene, out: dir, scene_path: &cp.scene_path, checkpointing };
    let sim = AnySimulation::restore(scene, cp.engine).map_err(bad)?;
    sim.drive(Loop { run: &run, progress, resume: Some(cp.driver) })
}

/// What a snapshot holds: the frame's header and each disc's position, velocity, radius and mass now.
fn snapshot_rows(sim: &dyn SimView) -> (xyz::FrameInfo, Vec<vtk::DiscRow>) {
    let d = sim.domain();
    let info = xyz::FrameInfo {
        time: sim.time(),
        pair_collisions: sim.counters().pair,
        origin: d.origin,
        length: d.length,
        periodic: d.periodic,
    };
    let rows = (0..sim.len())
        .map(|i| {
            let (p, v) = sim.state_of(i);
            let (r, m) = sim.radius_mass(i);
            (p, v, r, m)
        })
        .collect();
    (info, rows)
}

/// Write one snapshot of `sim` to `path`, in the format its extension names: `.xyz` (extended XYZ, as in a run's
/// `snapshots/`), `.vtp` (VTK polydata) or `.vtu` (VTK unstructured grid).
pub fn write_snapshot(path: &Path, sim: &dyn SimView) -> Result<(), RunError> {
    let (info, rows) = snapshot_rows(sim);
    let text = match path.extension().and_then(|e| e.to_str()) {
        Some("xyz") => xyz::format_frame(rows.len(), &info, |i| rows[i]),
        Some("vtp") => vtk::polydata(sim.time(), &rows),
        Some("vtu") => vtk::unstructured(sim.time(), &rows),
        _ => {
            return Err(ConfigError::invalid(
                "snapshot path",
                path.display(),
                "a file name ending in .xyz, .vtp or .vtu",
            )
            .into());
        }
    };
    write(path, text.as_bytes())
}

/// Leading field of a bare simulation's file (see [`save_simulation`]), distinct from [`Checkpoint`]'s version.
const SIMULATION_MAGIC: u32 = 0x4752_5331;

/// A simulation saved outside a run: the resolved scene and the engine, no driver.
#[derive(Serialize, Deserialize)]
struct SimulationFile {
    magic: u32,
    version: u32,
    scene_toml: String,
    base_dir: PathBuf,
    engine: EngineState,
}

/// Save a simulation built from `scene` to `path` (atomically), for [`load_simulation`].
pub fn save_simulation(path: &Path, scene: &Scene, sim: &AnySimulation) -> Result<(), RunError> {
    let file = SimulationFile {
        magic: SIMULATION_MAGIC,
        version: CHECKPOINT_VERSION,
        scene_toml: scene.to_toml(),
        base_dir: scene.base_dir.clone(),
        engine: sim.save(),
    };
    write(path, &postcard::to_stdvec(&file).expect("simulations serialise"))
}

/// Load a simulation saved by [`save_simulation`], or the engine of a run's checkpoint (a run folder or its
/// `checkpoint.bin`: the simulation where the run stopped, without its observers), with its scene.
pub fn load_simulation(path: &Path) -> Result<(Scene, AnySimulation), RunError> {
    let file = if path.is_dir() { path.join(CHECKPOINT_FILE) } else { path.to_path_buf() };
    let bad = |what: String| ConfigError::invalid("checkpoint", file.display(), what);
    let bytes = std::fs::read(&file).map_err(|e| bad(format!("a readable checkpoint file ({e})")))?;
    let (scene, engine) = match postcard::from_bytes::<SimulationFile>(&bytes) {
        Ok(f) if f.magic == SIMULATION_MAGIC => {
            if f.version != CHECKPOINT_VERSION {
                return Err(bad(format!("checkpoint format {CHECKPOINT_VERSION}, found {}", f.version)).into());
            }
            let mut scene = Scene::parse(&f.scene_toml, &file.display().to_string(), &[])?;
            scene.base_dir = f.base_dir;
            (scene, f.engine)
        }
        _ => {
            let (cp, scene) = load_checkpoint_file(&file)?;
            (scene, cp.engine)
        }
    };
    let sim = AnySimulation::restore(&scene, engine).map_err(bad)?;
    Ok((scene, sim))
}

/// The loop over one simulation.
struct Loop<'a, 'p> {
    run: &'a Run<'a>,
    progress: &'p mut dyn Progress,
    /// The loop's state from a checkpoint.
    resume: Option<DriverState>,
}

/// The scalars and the scene's observers, set up for `sim` (and restored from `saved` states).
fn observers(
    scene: &Scene,
    sim: &dyn crate::engine::SimView,
    saved: Option<&[Vec<u8>]>,
) -> Result<(Scalars, Vec<Box<dyn Observer>>), RunError> {
    let mut scalars = Scalars::default();
    let mut list = scene.run.observers()?;
    for o in &mut list {
        o.setup(sim);
    }
    if let Some(states) = saved {
        let bad = |what: String| ConfigError::invalid("checkpoint", "(observer states)", what);
        if states.len() != list.len() + 1 {
            return Err(bad(format!("{} observer states, found {}", list.len() + 1, states.len())).into());
        }
        scalars.load_state(&states[0]).map_err(bad)?;
        for (o, s) in list.iter_mut().zip(&states[1..]) {
            o.load_state(s).map_err(bad)?;
        }
    }
    Ok((scalars, list))
}

impl WithSimulation for Loop<'_, '_> {
    type Output = Result<Outcome, RunError>;

    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Self::Output {
        let Loop { run: this, progress, resume } = self;
        let run = &this.scene.run;
        let t_end = run.time.unwrap_or(f64::INFINITY);
        let max_events = run.events.unwrap_or(u64::MAX);
        // Sampling by time, or by event chunks when only an event budget is known.
        let sample_dt = run.sample_every.or(run.time.map(|t| t / DEFAULT_SAMPLES as f64));
        let chunk = sample_dt.is_none().then(|| (max_events / DEFAULT_SAMPLES).max(1));
        // In event-chunk mode, sample k is due after k chunks.
        let chunk_due = |k: u64| chunk.map_or(u64::MAX, |c| k.saturating_mul(c));
        let (mut scalars, mut observers) = observers(this.scene, &sim, resume.as_ref().map(|s| &s.observers[..]))?;
        let state = match resume {
            Some(s) => s,
            None => {
                // The start is a sample of the scalars; the observers see their first at the first sampling time.
                scalars.sample(&sim);
                DriverState {
                    observers: vec![],
                    next_sample: 1,
                    next_snap: 0,
                    next_progress: 1,
                    next_checkpoint: 1,
                    initial_energy: sim.kinetic_energy() + sim.potential_energy(),
                    wall_before: 0.0,
                    audits: this.checkpointing.audit_at_samples.then(AuditRecord::default),
                }
            }
        };
        let DriverState {
            mut next_sample,
            mut next_snap,
            mut next_progress,
            mut next_checkpoint,
            initial_energy,
            wall_before,
            mut audits,
            ..
        } = state;
        let progress_every = t_end.is_finite().then(|| t_end / 10.0);
        let checkpoint_at = |k: u64| this.checkpointing.every.map_or(f64::INFINITY, |c| k as f64 * c);
        let stop_at = this.checkpointing.stop_at.unwrap_or(f64::INFINITY);
        let snap_at = |k: u64| run.snapshot_every.map_or(f64::INFINITY, |s| k as f64 * s);
        let sample_at = |k: u64| sample_dt.map_or(f64::INFINITY, |s| k as f64 * s);
        let started = Instant::now();
        loop {
            if snap_at(next_snap) <= sim.time() {
                this.snapshot(&sim, next_snap)?;
                next_snap += 1;
            }
            let target = sample_at(next_sample)
                .min(snap_at(next_snap))
                .min(checkpoint_at(next_checkpoint))
                .min(stop_at)
                .min(t_end);
            let audit_due = this.checkpointing.audit_every.map_or(u64::MAX, |a| {
                let e = sim.counters().events();
                a - e % a
            });
            let budget = (max_events.min(chunk_due(next_sample)) - sim.counters().events())
                .min(audit_due)
                .min(interrupt::POLL_EVENTS);
            let halt = sim.run(target, budget);
            if this.checkpointing.audit_every.is_some_and(|a| sim.counters().events() % a == 0) {
                let audit = sim.audit();
                if !audit.finite || audit.max_overlap > OVERLAP_TOLERANCE || audit.max_penetration > OVERLAP_TOLERANCE {
                    this.write_series(&scalars)?;
                    return Err(RunError::AuditFailed(format!(
                        "audit after event {} (t = {:.9e}) failed: largest overlap {:.3e} σ, largest wall \
                         penetration {:.3e} σ, {}",
                        sim.counters().events(),
                        sim.time(),
                        audit.max_overlap,
                        audit.max_penetration,
                        if audit.finite { "all values finite" } else { "non-finite values" }
                    )));
                }
            }
            if matches!(halt, Halt::Stalled | Halt::Fault) {
                progress.finish();
                scalars.sample(&sim);
                this.write_series(&scalars)?;
                let why = sim.stop_reason().unwrap_or_default();
                if let Some(a) = &audits {
                    this.write_audits(a)?;
                }
                return Err(RunError::Stalled(format!(
                    "{why} (samples up to this point are in {})",
                    this.out.join("samples.csv").display()
                )));
            }
            let done = sim.time() >= t_end || sim.counters().events() >= max_events || halt == Halt::Exhausted;
            let events = sim.counters().events();
            if sample_at(next_sample) <= sim.time() || chunk_due(next_sample) <= events || done {
                scalars.sample(&sim);
                for o in &mut observers {
                    o.sample(&sim);
                }
                if let Some(a) = audits.as_mut() {
                    a.add(&sim.audit(), sim.time());
                }
                while sample_at(next_sample) <= sim.time() || chunk_due(next_sample) <= events {
                    next_sample += 1;
                }
            }
            progress.tick(sim.time(), t_end);
            if let Some(p) = progress_every.filter(|&p| sim.time() >= next_progress as f64 * p && !done) {
                next_progress = (sim.time() / p) as u64 + 1;
                progress.milestone(sim.time(), t_end, sim.counters().events(), started.elapsed().as_secs_f64());
            }
            if done {
                break;
            }
            let signal = progress.interrupted();
            let stopping = sim.time() >= stop_at || signal.is_some();
            if checkpoint_at(next_checkpoint) <= sim.time() || stopping {
                while checkpoint_at(next_checkpoint) <= sim.time() {
                    next_checkpoint += 1;
                }
                // Samples so far are on disk at every checkpoint, so an interruption loses none of them.
                this.write_series(&scalars)?;
                let mut states = vec![scalars.save_state()];
                states.extend(observers.iter().map(|o| o.save_state()));
                let driver = DriverState {
                    observers: states,
                    next_sample,
                    next_snap,
                    next_progress,
                    next_checkpoint,
                    initial_energy,
                    wall_before: wall_before + started.elapsed().as_secs_f64(),
                    audits,
                };
                this.checkpoint(&sim, driver)?;
                if stopping {
                    progress.finish();
                    let line = format!(
                        "{} at t = {:.6} after {} events; checkpoint in {} (continue with `granular resume {}`)",
                        signal.map_or("stopped".into(), |s| format!("interrupted by {}", interrupt::name(s))),
                        sim.time(),
                        sim.counters().events(),
                        this.out.join(CHECKPOINT_FILE).display(),
                        this.out.display()
                    );
                    return match signal {
                        Some(signal) => Err(RunError::Interrupted { signal, line }),
                        None => Ok(Outcome { line, summary: None }),
                    };
                }
            }
        }
        progress.finish();
        let wall = wall_before + started.elapsed().as_secs_f64();
        if run.snapshot_every.is_some() {
            this.snapshot(&sim, next_snap)?;
        }
        this.write_series(&scalars)?;
        let mut summary = summarise(&sim, this.scene, this.scene_path, &scalars, initial_energy, wall);
        summary.audits = audits;
        for o in &observers {
            summary.observables.observers.extend(o.summarise(run.equilibrate, &sim));
            for (name, text) in o.files(run.equilibrate) {
                write(&this.out.join(name), text.as_bytes())?;
            }
        }
        write(&this.out.join("summary.json"), summary.to_json().as_bytes())?;
        let line = format!(
            "{} discs, t = {:.6}, {} events in {:.3} s ({:.3e} events/s); summary in {}",
            sim.len(),
            sim.time(),
            sim.counters().events(),
            wall,
            sim.counters().events() as f64 / wall.max(1e-12),
            this.out.join("summary.json").display()
        );
        Ok(Outcome { line, summary: Some(summary) })
    }
}

impl Run<'_> {
    fn checkpoint<F: FreeFlight>(&self, sim: &Simulation<F>, driver: DriverState) -> Result<(), RunError> {
        let cp = Checkpoint {
            version: CHECKPOINT_VERSION,
            scene_toml: self.scene.to_toml(),
            scene_path: self.scene_path.to_path_buf(),
            base_dir: self.scene.base_dir.clone(),
            checkpointing: self.checkpointing,
            engine: sim.save(),
            driver,
        };
        let bytes = postcard::to_stdvec(&cp).expect("checkpoints serialise");
        write(&self.out.join(CHECKPOINT_FILE), &bytes)
    }

    fn snapshot<F: FreeFlight>(&self, sim: &Simulation<F>, k: u64) -> Result<(), RunError> {
        let (info, rows) = snapshot_rows(sim);
        let text = xyz::format_frame(rows.len(), &info, |i| rows[i]);
        let dir = self.out.join("snapshots");
        write(&dir.join(format!("snap_{k:06}.xyz")), text.as_bytes())?;
        write(&dir.join(format!("snap_{k:06}.vtp")), vtk::polydata(sim.time(), &rows).as_bytes())?;
        write(&dir.join(format!("snap_{k:06}.vtu")), vtk::unstructured(sim.time(), &rows).as_bytes())?;
        // The collection lists every snapshot so far (snapshot k is at k × snapshot_every).
        let every = self.scene.run.snapshot_every.unwrap_or(0.0);
        let entries: Vec<(f64, String)> =
            (0..=k).map(|j| (if j == k { sim.time() } else { j as f64 * every }, format!("snap_{j:06}.vtp"))).collect();
        write(&dir.join("snapshots.pvd"), vtk::collection(&entries).as_bytes())
    }

    /// The audit record of a run that stopped (`audits.json`; a finished run has it in its summary).
    fn write_audits(&self, audits: &AuditRecord) -> Result<(), RunError> {
        write(&self.out.join("audits.json"), serde_json::to_string_pretty(audits).expect("serialises").as_bytes())
    }

    /// The series so far (`samples.csv`), written at every checkpoint, stall and end.
    fn write_series(&self, scalars: &Scalars) -> Result<(), RunError> {
        write(&self.out.join("samples.csv"), scalars.csv().as_bytes())
    }
}

fn summarise<F: FreeFlight>(
    sim: &Simulation<F>,
    scene: &Scene,
    scene_path: &Path,
    scalars: &Scalars,
    initial_energy: f64,
    wall: f64,
) -> Summary {
    let c = sim.counters();
    let report = scalars.report(scene.run.equilibrate, sim);
    let audit = sim.audit();
    let energy = sim.energy_identity(initial_energy);
    let total = c.events();
    Summary {
        scene: scene_path.display().to_string(),
        seed: scene.seed,
        particles: sim.len(),
        sim_time: sim.time(),
        events: EventTotals { total, pair: c.pair, boundary: c.boundary, cell: c.cell, stale: c.stale },
        wall_seconds: wall,
        events_per_second: total as f64 / wall.max(1e-12),
        collisions_per_second: c.pair as f64 / wall.max(1e-12),
        kinetic_energy: sim.kinetic_energy(),
        potential_energy: sim.potential_energy(),
        temperature: report.temperature.mean,
        temperature_stderr: report.temperature.stderr,
        temperature_tau_int: report.temperature.tau_int,
        compressibility: report.compressibility.map(|z| z.mean),
        max_overlap: audit.max_overlap.max(0.0),
        max_penetration: audit.max_penetration.max(0.0),
        finite: audit.finite,
        bytes_per_particle: sim.bytes_per_disc(),
        energy_balance: EnergyBalance {
            initial: initial_energy,
            final_energy: energy.final_energy,
            injected_by_boundaries: c.boundary_energy.clone(),
            dissipated_in_collisions: c.dissipated,
            residual: energy.residual,
            relative_residual: energy.relative_residual,
        },
        impulse_by_boundaries: c.boundary_impulse.clone(),
        hits_by_boundaries: c.boundary_hits.clone(),
        observables: Observables {
            averaged_from_time: scene.run.equilibrate,
            scalars: report,
            observers: Default::default(),
        },
        audits: None,
    }
}
