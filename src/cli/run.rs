//! `granular run`: drive a scene to its end, sampling and snapshotting on schedule, then write the summary.

use crate::config::{ConfigError, Scene};
use crate::engine::{FreeFlight, Halt, Simulation};
use crate::observe::{self, Estimate, Sample, block_average};
use crate::output::{write_atomic, xyz};
use crate::scene::{WithSimulation, build_and};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Errors of a run: bad configuration or a file that could not be written.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error("cannot write {path}: {source}")]
    Write { path: PathBuf, source: std::io::Error },
}

/// Samples per run when `run.sample_every` is not given.
const DEFAULT_SAMPLES: u64 = 200;

pub fn run_scene(path: &Path, out: Option<PathBuf>, set: &[String]) -> Result<(), RunError> {
    let scene = Scene::load(path, set)?;
    let out = out.unwrap_or_else(|| {
        PathBuf::from("out").join(path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or("run".into()))
    });
    write(&out.join("config.toml"), scene.to_toml().as_bytes())?;
    let summary = build_and(&scene, Driver { scene: &scene, out: &out, scene_path: path })??;
    eprintln!("{summary}");
    Ok(())
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    write_atomic(path, bytes).map_err(|source| RunError::Write { path: path.to_path_buf(), source })
}

struct Driver<'a> {
    scene: &'a Scene,
    out: &'a Path,
    scene_path: &'a Path,
}

impl WithSimulation for Driver<'_> {
    type Output = Result<String, RunError>;

    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Self::Output {
        let run = &self.scene.run;
        let t_end = run.time.unwrap_or(f64::INFINITY);
        let max_events = run.events.unwrap_or(u64::MAX);
        // Sampling by time, or by event chunks when only an event budget is known.
        let sample_dt = run.sample_every.or(run.time.map(|t| t / DEFAULT_SAMPLES as f64));
        let chunk = if sample_dt.is_none() { (max_events / DEFAULT_SAMPLES).max(1) } else { u64::MAX };
        let initial_energy = sim.kinetic_energy() + sim.potential_energy();
        let mut samples = vec![observe::sample(&sim)];
        let (mut next_sample, mut next_snap) = (1u64, 0u64);
        let snap_at = |k: u64| run.snapshot_every.map_or(f64::INFINITY, |s| k as f64 * s);
        let sample_at = |k: u64| sample_dt.map_or(f64::INFINITY, |s| k as f64 * s);
        let started = Instant::now();
        loop {
            if snap_at(next_snap) <= sim.time() {
                self.snapshot(&sim, next_snap)?;
                next_snap += 1;
            }
            let target = sample_at(next_sample).min(snap_at(next_snap)).min(t_end);
            let budget = (max_events - sim.counters().events()).min(chunk);
            let halt = sim.run(target, budget);
            let done = sim.time() >= t_end || sim.counters().events() >= max_events || halt == Halt::Exhausted;
            if sample_at(next_sample) <= sim.time() || (halt == Halt::Events && chunk != u64::MAX) || done {
                samples.push(observe::sample(&sim));
                while sample_at(next_sample) <= sim.time() {
                    next_sample += 1;
                }
            }
            if done {
                break;
            }
        }
        let wall = started.elapsed().as_secs_f64();
        if run.snapshot_every.is_some() {
            self.snapshot(&sim, next_snap)?;
        }
        self.write_samples(&samples)?;
        let summary = summarise(&sim, self.scene, self.scene_path, &samples, initial_energy, wall);
        let text = serde_json::to_string_pretty(&summary).expect("summary serialises");
        write(&self.out.join("summary.json"), text.as_bytes())?;
        Ok(format!(
            "{} discs, t = {:.6}, {} events in {:.3} s ({:.3e} events/s); summary in {}",
            sim.len(),
            sim.time(),
            sim.counters().events(),
            wall,
            sim.counters().events() as f64 / wall.max(1e-12),
            self.out.join("summary.json").display()
        ))
    }
}

impl Driver<'_> {
    fn snapshot<F: FreeFlight>(&self, sim: &Simulation<F>, k: u64) -> Result<(), RunError> {
        let d = sim.domain();
        let info = xyz::FrameInfo {
            time: sim.time(),
            pair_collisions: sim.counters().pair,
            origin: d.origin,
            length: d.length,
            periodic: d.periodic,
        };
        let text = xyz::format_frame(sim.len(), &info, |i| {
            let (p, v) = sim.state_of(i);
            let (r, m) = sim.radius_mass(i);
            (p, v, r, m)
        });
        write(&self.out.join("snapshots").join(format!("snap_{k:06}.xyz")), text.as_bytes())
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
    let span = kept.last().zip(kept.first()).map_or(0.0, |(l, f)| l.time - f.time);
    let collision_rate = kept
        .last()
        .zip(kept.first())
        .map_or(f64::NAN, |(l, f)| 2.0 * (l.pair_collisions - f.pair_collisions) as f64 / (n as f64 * span));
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
