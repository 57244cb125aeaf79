//! `granular run`: drive a scene to its end, sampling and snapshotting on schedule, then write the summary.

use super::interrupt;
use crate::config::{ConfigError, Scene};
use crate::engine::{Ballistic, EngineState, FreeFlight, Gravity, Halt, Simulation};
use crate::observe::columns::{BoxObserver, BoxReport};
use crate::observe::{self, Estimate, Sample, block_average};
use crate::output::{vtk, write_atomic, xyz};
use crate::scene::{WithSimulation, build_and};
use crate::types::OVERLAP_TOLERANCE;
use serde::{Deserialize, Serialize};
use serde_json::json;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Errors of a run: bad configuration or a file that could not be written.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error("cannot write {path}: {source}")]
    Write { path: PathBuf, source: std::io::Error },
    /// The run stopped because time stalled; what was sampled so far is written.
    #[error("{0}")]
    Stalled(String),
    /// SIGINT or SIGTERM arrived: samples and a checkpoint are written, and `granular resume` continues the run.
    #[error("{line}")]
    Interrupted { signal: i32, line: String },
}

/// Samples per run when `run.sample_every` is not given.
const DEFAULT_SAMPLES: u64 = 200;

/// How a `run` checkpoints: every `every` units of simulated time, and/or once at `stop_at` (then it exits).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct Checkpointing {
    pub every: Option<f64>,
    pub stop_at: Option<f64>,
    /// Audit the live state (overlaps, walls, finiteness) every this many events.
    pub audit_every: Option<u64>,
}

pub fn run_scene(
    path: &Path,
    out: Option<PathBuf>,
    set: &[String],
    checkpointing: Checkpointing,
) -> Result<(), RunError> {
    let scene = Scene::load(path, set)?;
    for (key, v) in [("--checkpoint-every", checkpointing.every), ("--stop-at", checkpointing.stop_at)] {
        if let Some(v) = v.filter(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(ConfigError::invalid(key, v, "a finite simulated time > 0").into());
        }
    }
    if checkpointing.audit_every == Some(0) {
        return Err(ConfigError::invalid("--audit-every", 0, "a number of events ≥ 1").into());
    }
    let out = out.unwrap_or_else(|| {
        PathBuf::from("out").join(path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or("run".into()))
    });
    write(&out.join("config.toml"), scene.to_toml().as_bytes())?;
    let bar = std::io::stderr().is_terminal();
    let driver = Driver { scene: &scene, out: &out, scene_path: path, bar, checkpointing, resume: None };
    let outcome = build_and(&scene, driver)??;
    eprintln!("{}", outcome.line);
    Ok(())
}

/// Bumped whenever the checkpoint layout changes.
const CHECKPOINT_VERSION: u32 = 1;
const CHECKPOINT_FILE: &str = "checkpoint.bin";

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
    samples: Vec<Sample>,
    columns: Option<BoxObserver>,
    next_sample: u64,
    next_snap: u64,
    next_progress: u64,
    next_checkpoint: u64,
    initial_energy: f64,
    /// Wall seconds spent before this process (earlier segments of a resumed run).
    wall_before: f64,
}

/// `granular resume DIR`: continue the run whose checkpoint is in DIR, writing to DIR.
pub fn resume(dir: &Path) -> Result<(), RunError> {
    let (cp, scene) = load_checkpoint(dir)?;
    let outcome = continue_from(dir, cp, &scene, std::io::stderr().is_terminal())?;
    eprintln!("{}", outcome.line);
    Ok(())
}

/// Run a sweep's scene into `out`, continuing from `out`'s checkpoint when one of this very scene is there (an
/// interrupted earlier launch); a checkpoint of another scene is replaced by a fresh run.
pub fn run_or_resume(scene: &Scene, out: &Path, scene_path: &Path) -> Result<Outcome, RunError> {
    if out.join(CHECKPOINT_FILE).exists() {
        let (cp, saved) = load_checkpoint(out)?;
        if cp.scene_toml == scene.to_toml() {
            eprintln!("[{}] continuing from its checkpoint at t = {:.6}", out.display(), cp.engine.time());
            return continue_from(out, cp, &saved, false);
        }
        eprintln!("[{}] the checkpoint there is of another scene: starting afresh", out.display());
    }
    run_loaded(scene, out, scene_path)
}

fn load_checkpoint(dir: &Path) -> Result<(Checkpoint, Scene), RunError> {
    let path = dir.join(CHECKPOINT_FILE);
    let bad = |what: String| ConfigError::invalid("checkpoint", path.display(), what);
    let bytes = std::fs::read(&path).map_err(|e| bad(format!("a readable checkpoint file ({e})")))?;
    let cp: Checkpoint =
        postcard::from_bytes(&bytes).map_err(|e| bad(format!("a checkpoint written by this version ({e})")))?;
    if cp.version != CHECKPOINT_VERSION {
        return Err(bad(format!("checkpoint format {CHECKPOINT_VERSION}, found {}", cp.version)).into());
    }
    let mut scene = Scene::parse(&cp.scene_toml, &cp.scene_path.display().to_string(), &[])?;
    scene.base_dir = cp.base_dir.clone();
    Ok((cp, scene))
}

fn continue_from(dir: &Path, cp: Checkpoint, scene: &Scene, bar: bool) -> Result<Outcome, RunError> {
    let bad = |what: String| ConfigError::invalid("checkpoint", dir.join(CHECKPOINT_FILE).display(), what);
    let (rule, boundaries) = crate::scene::plugins(scene)?;
    // A killed process may have left half-written temporaries; the files they were for are intact.
    for d in [dir.to_path_buf(), dir.join("snapshots")] {
        crate::output::remove_stale_temporaries(&d).map_err(|source| RunError::Write { path: d.clone(), source })?;
    }
    // A resumed run goes on to the end, or to a --stop-at that a signal came before.
    let stop_at = cp.checkpointing.stop_at.filter(|&t| t > cp.engine.time());
    let checkpointing = Checkpointing { stop_at, ..cp.checkpointing };
    let driver = Driver { scene, out: dir, scene_path: &cp.scene_path, bar, checkpointing, resume: Some(cp.driver) };
    let g = scene.domain.gravity;
    if g == [0.0, 0.0] {
        let sim = Simulation::restore(Ballistic, cp.engine, rule, boundaries).map_err(bad)?;
        driver.run(sim)
    } else {
        let sim = Simulation::restore(Gravity { g }, cp.engine, rule, boundaries).map_err(bad)?;
        driver.run(sim)
    }
}

/// What a finished run hands back to its caller.
pub struct Outcome {
    /// One line for the log.
    pub line: String,
    /// summary.json's contents.
    pub summary: serde_json::Value,
    /// The box observer's results, when it ran.
    pub columns: Option<(BoxObserver, BoxReport)>,
}

/// Run a loaded scene, writing its files to `out`, with plain progress lines (for runs side by side).
pub fn run_loaded(scene: &Scene, out: &Path, scene_path: &Path) -> Result<Outcome, RunError> {
    write(&out.join("config.toml"), scene.to_toml().as_bytes())?;
    build_and(
        scene,
        Driver { scene, out, scene_path, bar: false, checkpointing: Checkpointing::default(), resume: None },
    )?
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    write_atomic(path, bytes).map_err(|source| RunError::Write { path: path.to_path_buf(), source })
}

struct Driver<'a> {
    scene: &'a Scene,
    out: &'a Path,
    scene_path: &'a Path,
    /// Draw a progress bar (stderr is a terminal) instead of a log line every 10 %.
    bar: bool,
    checkpointing: Checkpointing,
    /// The loop's state from a checkpoint.
    resume: Option<DriverState>,
}

impl WithSimulation for Driver<'_> {
    type Output = Result<Outcome, RunError>;

    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Self::Output {
        let run = &self.scene.run;
        let t_end = run.time.unwrap_or(f64::INFINITY);
        let max_events = run.events.unwrap_or(u64::MAX);
        // Sampling by time, or by event chunks when only an event budget is known.
        let sample_dt = run.sample_every.or(run.time.map(|t| t / DEFAULT_SAMPLES as f64));
        let chunk = sample_dt.is_none().then(|| (max_events / DEFAULT_SAMPLES).max(1));
        // In event-chunk mode, sample k is due after k chunks.
        let chunk_due = |k: u64| chunk.map_or(u64::MAX, |c| k.saturating_mul(c));
        let state = match self.resume.clone() {
            Some(s) => s,
            None => DriverState {
                samples: vec![observe::sample(&sim)],
                columns: run.observables.iter().any(|o| o == "box").then(|| {
                    let side: Vec<usize> = (0..sim.boundaries().len())
                        .filter(|&b| sim.boundaries()[b].wall_normal().is_some_and(|n| n[0].abs() > 0.999))
                        .collect();
                    BoxObserver::new(sim.domain().length[0], sim.len(), 0.0, side)
                }),
                next_sample: 1,
                next_snap: 0,
                next_progress: 1,
                next_checkpoint: 1,
                initial_energy: sim.kinetic_energy() + sim.potential_energy(),
                wall_before: 0.0,
            },
        };
        let DriverState {
            mut samples,
            mut columns,
            mut next_sample,
            mut next_snap,
            mut next_progress,
            mut next_checkpoint,
            initial_energy,
            wall_before,
        } = state;
        let progress_every = t_end.is_finite().then(|| t_end / 10.0);
        let checkpoint_at = |k: u64| self.checkpointing.every.map_or(f64::INFINITY, |c| k as f64 * c);
        let stop_at = self.checkpointing.stop_at.unwrap_or(f64::INFINITY);
        let bar = (self.bar && t_end.is_finite()).then(|| {
            let b = indicatif::ProgressBar::new(1000);
            b.set_style(
                indicatif::ProgressStyle::with_template("{bar:40} {percent:>3}% t = {msg} [{elapsed} < {eta}]")
                    .expect("valid template"),
            );
            b
        });
        let snap_at = |k: u64| run.snapshot_every.map_or(f64::INFINITY, |s| k as f64 * s);
        let sample_at = |k: u64| sample_dt.map_or(f64::INFINITY, |s| k as f64 * s);
        let started = Instant::now();
        loop {
            if snap_at(next_snap) <= sim.time() {
                self.snapshot(&sim, next_snap)?;
                next_snap += 1;
            }
            let target = sample_at(next_sample)
                .min(snap_at(next_snap))
                .min(checkpoint_at(next_checkpoint))
                .min(stop_at)
                .min(t_end);
            let audit_due = self.checkpointing.audit_every.map_or(u64::MAX, |a| {
                let e = sim.counters().events();
                a - e % a
            });
            let budget = (max_events.min(chunk_due(next_sample)) - sim.counters().events())
                .min(audit_due)
                .min(interrupt::POLL_EVENTS);
            let halt = sim.run(target, budget);
            if self.checkpointing.audit_every.is_some_and(|a| sim.counters().events() % a == 0) {
                let audit = sim.audit();
                if !audit.finite || audit.max_overlap > OVERLAP_TOLERANCE || audit.max_penetration > OVERLAP_TOLERANCE {
                    self.write_samples(&samples)?;
                    return Err(RunError::Stalled(format!(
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
                if let Some(b) = &bar {
                    b.finish_and_clear();
                }
                samples.push(observe::sample(&sim));
                self.write_samples(&samples)?;
                let why = sim.stop_reason().unwrap_or_default();
                return Err(RunError::Stalled(format!(
                    "{why} (samples up to this point are in {})",
                    self.out.join("samples.csv").display()
                )));
            }
            let done = sim.time() >= t_end || sim.counters().events() >= max_events || halt == Halt::Exhausted;
            let events = sim.counters().events();
            if sample_at(next_sample) <= sim.time() || chunk_due(next_sample) <= events || done {
                samples.push(observe::sample(&sim));
                if let Some(c) = columns.as_mut() {
                    c.sample(&sim);
                }
                while sample_at(next_sample) <= sim.time() || chunk_due(next_sample) <= events {
                    next_sample += 1;
                }
            }
            if let Some(b) = &bar {
                b.set_position((1000.0 * sim.time() / t_end) as u64);
                b.set_message(format!("{:.4e}", sim.time()));
            } else if let Some(p) = progress_every.filter(|&p| sim.time() >= next_progress as f64 * p && !done) {
                next_progress = (sim.time() / p) as u64 + 1;
                eprintln!(
                    "[{}] t = {:.4e} ({:.0} %), {} events, {:.1} s",
                    self.out.display(),
                    sim.time(),
                    100.0 * sim.time() / t_end,
                    sim.counters().events(),
                    started.elapsed().as_secs_f64()
                );
            }
            if done {
                break;
            }
            let signal = interrupt::requested();
            let stopping = sim.time() >= stop_at || signal.is_some();
            if checkpoint_at(next_checkpoint) <= sim.time() || stopping {
                while checkpoint_at(next_checkpoint) <= sim.time() {
                    next_checkpoint += 1;
                }
                // Samples so far are on disk at every checkpoint, so an interruption loses none of them.
                self.write_samples(&samples)?;
                let driver = DriverState {
                    samples: samples.clone(),
                    columns: columns.clone(),
                    next_sample,
                    next_snap,
                    next_progress,
                    next_checkpoint,
                    initial_energy,
                    wall_before: wall_before + started.elapsed().as_secs_f64(),
                };
                self.checkpoint(&sim, driver)?;
                if stopping {
                    if let Some(b) = &bar {
                        b.finish_and_clear();
                    }
                    let line = format!(
                        "{} at t = {:.6} after {} events; checkpoint in {} (continue with `granular resume {}`)",
                        signal.map_or("stopped".into(), |s| format!("interrupted by {}", interrupt::name(s))),
                        sim.time(),
                        sim.counters().events(),
                        self.out.join(CHECKPOINT_FILE).display(),
                        self.out.display()
                    );
                    return match signal {
                        Some(signal) => Err(RunError::Interrupted { signal, line }),
                        None => Ok(Outcome { line, summary: json!(null), columns: None }),
                    };
                }
            }
        }
        if let Some(b) = &bar {
            b.finish_and_clear();
        }
        let wall = wall_before + started.elapsed().as_secs_f64();
        if run.snapshot_every.is_some() {
            self.snapshot(&sim, next_snap)?;
        }
        self.write_samples(&samples)?;
        let mut summary = summarise(&sim, self.scene, self.scene_path, &samples, initial_energy, wall);
        let columns = match columns {
            Some(c) => {
                let report = c.report(run.equilibrate);
                write_box_files(self.out, &c, &report)?;
                summary["observables"]["box"] = box_summary(&report);
                Some((c, report))
            }
            None => None,
        };
        let text = serde_json::to_string_pretty(&summary).expect("summary serialises");
        write(&self.out.join("summary.json"), text.as_bytes())?;
        let line = format!(
            "{} discs, t = {:.6}, {} events in {:.3} s ({:.3e} events/s); summary in {}",
            sim.len(),
            sim.time(),
            sim.counters().events(),
            wall,
            sim.counters().events() as f64 / wall.max(1e-12),
            self.out.join("summary.json").display()
        );
        Ok(Outcome { line, summary, columns })
    }
}

impl Driver<'_> {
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
        let d = sim.domain();
        let info = xyz::FrameInfo {
            time: sim.time(),
            pair_collisions: sim.counters().pair,
            origin: d.origin,
            length: d.length,
            periodic: d.periodic,
        };
        let rows: Vec<vtk::DiscRow> = (0..sim.len())
            .map(|i| {
                let (p, v) = sim.state_of(i);
                let (r, m) = sim.radius_mass(i);
                (p, v, r, m)
            })
            .collect();
        let text = xyz::format_frame(sim.len(), &info, |i| rows[i]);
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

    fn write_samples(&self, samples: &[Sample]) -> Result<(), RunError> {
        let mut csv = String::from(
            "time,temperature,kinetic_energy,potential_energy,sonine_a2,pair_collisions,virial,dissipated,boundary_energy\n",
        );
        for s in samples {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{},{}",
                s.time,
                s.temperature,
                s.kinetic_energy,
                s.potential_energy,
                s.sonine_a2,
                s.pair_collisions,
                s.virial,
                s.dissipated,
                s.boundary_energy
            );
        }
        write(&self.out.join("samples.csv"), csv.as_bytes())
    }
}

fn summarise<F: FreeFlight>(
    sim: &Simulation<F>,
    scene: &Scene,
    scene_path: &Path,
    samples: &[Sample],
    initial_energy: f64,
    wall: f64,
) -> serde_json::Value {
    let n = sim.len();
    let c = sim.counters();
    let kept: Vec<Sample> = samples.iter().copied().filter(|s| s.time >= scene.run.equilibrate).collect();
    let series = |f: fn(&Sample) -> f64| block_average(&kept.iter().map(f).collect::<Vec<_>>());
    let temperature = series(|s| s.temperature);
    let a2 = series(|s| s.sonine_a2);
    let d = sim.domain();
    let free = d.gravity == [0.0, 0.0] && sim.boundaries().is_empty();
    let compressibility: Option<Estimate> = (free && d.periodic == [true, true] && sim.rule().is_elastic())
        .then(|| block_average(&observe::compressibility_series(&kept, n)));
    let cooling: Option<Estimate> =
        (free && !sim.rule().is_elastic()).then(|| block_average(&observe::cooling_rate_series(&kept, n)));
    let audit = sim.audit();
    let final_energy = sim.kinetic_energy() + sim.potential_energy();
    let injected: f64 = c.boundary_energy.iter().fold(0.0, |a, b| a + b);
    let residual = (final_energy - initial_energy) - (injected - c.dissipated);
    let scale = initial_energy.abs().max(final_energy.abs()).max(c.dissipated).max(f64::MIN_POSITIVE);
    let collision_rate = block_average(
        &kept
            .windows(2)
            .filter(|w| w[1].time > w[0].time)
            .map(|w| 2.0 * (w[1].pair_collisions - w[0].pair_collisions) as f64 / (n as f64 * (w[1].time - w[0].time)))
            .collect::<Vec<_>>(),
    );
    let total = c.events();
    json!({
        "scene": scene_path.display().to_string(),
        "seed": scene.seed,
        "particles": n,
        "sim_time": sim.time(),
        "events": { "total": total, "pair": c.pair, "boundary": c.boundary, "cell": c.cell, "stale": c.stale },
        "wall_seconds": wall,
        "events_per_second": total as f64 / wall.max(1e-12),
        "collisions_per_second": c.pair as f64 / wall.max(1e-12),
        "kinetic_energy": sim.kinetic_energy(),
        "potential_energy": sim.potential_energy(),
        "temperature": temperature.mean,
        "temperature_stderr": temperature.stderr,
        "temperature_tau_int": temperature.tau_int,
        "compressibility": compressibility.map(|z| z.mean),
        "max_overlap": audit.max_overlap.max(0.0),
        "max_penetration": audit.max_penetration.max(0.0),
        "finite": audit.finite,
        "bytes_per_particle": sim.bytes_per_disc(),
        "energy_balance": {
            "initial": initial_energy,
            "final": final_energy,
            "injected_by_boundaries": c.boundary_energy,
            "dissipated_in_collisions": c.dissipated,
            "residual": residual,
            "relative_residual": residual / scale,
        },
        "impulse_by_boundaries": c.boundary_impulse,
        "hits_by_boundaries": c.boundary_hits,
        "observables": {
            "averaged_from_time": scene.run.equilibrate,
            "temperature": temperature,
            "sonine_a2": a2,
            "compressibility": compressibility,
            "cooling_rate_per_collision": cooling,
            "collision_rate_per_disc": collision_rate,
        },
    })
}

/// The scalar results of the box observer, for summary.json.
pub fn box_summary(r: &BoxReport) -> serde_json::Value {
    json!({
        "samples": r.samples,
        "order_parameter": r.order_parameter,
        "order_parameter_uniform": r.order_parameter_uniform,
        "dense_level": r.dense_level,
        "dilute_level": r.dilute_level,
        "dense_fraction": r.dense_fraction,
        "kurtosis_dense": r.kurtosis_dense,
        "kurtosis_dilute": r.kurtosis_dilute,
        "g_contact_dense": r.g_contact_dense,
        "g_contact_dilute": r.g_contact_dilute,
        "side_wall_flux": r.side_wall_flux,
        "dominant_frequency": r.dominant_frequency,
        "dominant_x": r.dominant_x,
    })
}

/// Profiles, distributions and spectra of the box observer as CSV files beside summary.json.
pub fn write_box_files(out: &Path, c: &BoxObserver, r: &BoxReport) -> Result<(), RunError> {
    let table = |header: &str, cols: &[&[f64]]| {
        let mut s = format!("{header}\n");
        // Columns without data (no samples after `run.equilibrate`) are NaN, not missing.
        for k in 0..cols.iter().map(|c| c.len()).max().unwrap_or(0) {
            let row: Vec<String> = cols.iter().map(|c| c.get(k).copied().unwrap_or(f64::NAN).to_string()).collect();
            s.push_str(&row.join(","));
            s.push('\n');
        }
        s
    };
    let files = [
        ("columns.csv", table("x,scaled_density,stderr", &[&r.x, &r.scaled_density, &r.scaled_density_stderr])),
        (
            "pair_distribution.csv",
            table(
                "r,g_dense,g_dense_stderr,g_dilute,g_dilute_stderr",
                &[&r.r, &r.g_dense, &r.g_dense_stderr, &r.g_dilute, &r.g_dilute_stderr],
            ),
        ),
        (
            "velocity_distribution.csv",
            table(
                "u,f_dense,f_dense_stderr,f_dilute,f_dilute_stderr",
                &[&r.u, &r.f_dense, &r.f_dense_stderr, &r.f_dilute, &r.f_dilute_stderr],
            ),
        ),
        (
            "profiles.csv",
            table(
                "height,density,density_stderr,temperature,temperature_stderr",
                &[
                    &r.height,
                    &r.density_profile,
                    &r.density_profile_stderr,
                    &r.temperature_profile,
                    &r.temperature_profile_stderr,
                ],
            ),
        ),
        ("spectrum.csv", table("omega,power", &[&r.frequencies, &r.power])),
        ("spacetime.csv", c.spacetime_csv(2000)),
    ];
    for (name, text) in files {
        write(&out.join(name), text.as_bytes())?;
    }
    Ok(())
}
