//! `granular bench`: fixed workloads, each warmed up and then timed on one thread; a table and JSON.

use super::Print;
use granular::boundary::base_named;
use granular::config::{Run, Scene};
use granular::driver::RunError;
use granular::output::write_atomic;
use granular::scenarios::{VibratedBox, WallVelocity, cooling, equilibrium};
use granular::scene::build_and;
use granular::types::ConfigError;
use rayon::prelude::*;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// One workload's measurement.
#[derive(Clone, Debug, Serialize)]
pub struct Measurement {
    /// The workload's name.
    pub workload: String,
    /// Number of discs.
    pub particles: usize,
    /// Pair collisions per wall second.
    pub collisions_per_second: f64,
    /// Pair + boundary + cell events per second.
    pub events_per_second: f64,
    /// Pair + boundary events per second (cell crossings excluded).
    pub pair_and_boundary_per_second: f64,
    /// Simulated time per wall second.
    pub sim_time_per_second: f64,
    /// Cell crossings per pair collision (what cells cost a dilute gas).
    pub cell_crossings_per_collision: f64,
    /// Wall nanoseconds per event (pair + boundary + cell), 10⁹ / `events_per_second`.
    pub ns_per_event: f64,
    /// Heap bytes per disc held by the engine.
    pub bytes_per_particle: f64,
    /// Events in the timed part.
    pub events_timed: u64,
    /// Wall seconds of the timed part (for an ensemble: of the whole ensemble).
    pub wall_seconds: f64,
    /// Threads the workload ran on (replicas run side by side for more than one).
    pub threads: usize,
}

/// Warm up for `warmup` events, then time `events` events.
struct Timed {
    name: String,
    warmup: u64,
    events: u64,
}

/// The timed job for either library's engine (discs: `granular`; spheres: `granular3d`).
macro_rules! timed_job {
    ($lib:ident) => {
        impl $lib::scene::WithSimulation for Timed {
            type Output = Measurement;
            fn run<F: $lib::engine::FreeFlight>(self, mut sim: $lib::engine::Simulation<F>) -> Measurement {
                sim.run(f64::INFINITY, self.warmup);
                let (c0, t0) = (sim.counters().clone(), sim.time());
                let start = Instant::now();
                measured_events(&mut sim, self.events);
                let wall = start.elapsed().as_secs_f64().max(1e-9);
                let c = sim.counters();
                let pairs = (c.pair - c0.pair) as f64;
                let boundary = (c.boundary - c0.boundary) as f64;
                let crossings = (c.cell - c0.cell) as f64;
                let events = (c.events() - c0.events()) as f64;
                Measurement {
                    workload: self.name,
                    particles: sim.len(),
                    collisions_per_second: pairs / wall,
                    events_per_second: events / wall,
                    pair_and_boundary_per_second: (pairs + boundary) / wall,
                    sim_time_per_second: (sim.time() - t0) / wall,
                    cell_crossings_per_collision: crossings / pairs,
                    ns_per_event: 1e9 * wall / events,
                    bytes_per_particle: sim.bytes_per_disc(),
                    events_timed: events as u64,
                    wall_seconds: wall,
                    threads: 1,
                }
            }
        }

        impl $lib::scene::WithSimulation for StateTimed {
            type Output = StateMeasurement;
            fn run<F: $lib::engine::FreeFlight>(self, mut sim: $lib::engine::Simulation<F>) -> StateMeasurement {
                sim.run(self.warmup_time, u64::MAX);
                let (c0, t0) = (sim.counters().clone(), sim.time());
                let n = sim.len();
                let kinetic = |sim: &$lib::engine::Simulation<F>| {
                    (0..n)
                        .map(|i| {
                            let s = sim.state_of(i);
                            s.mass * s.vel.iter().map(|v| v * v).sum::<f64>()
                        })
                        .sum::<f64>()
                };
                let dims = sim.domain().length.len() as f64;
                let volume: f64 = sim.domain().length.iter().product();
                let mut z = Vec::with_capacity(self.blocks);
                let mut wall = 0.0;
                for b in 0..self.blocks {
                    let target = c0.pair + self.collisions * (b as u64 + 1) / self.blocks as u64;
                    let (virial, time) = (sim.counters().virial, sim.time());
                    let start = Instant::now();
                    while sim.counters().pair < target {
                        let left = target - sim.counters().pair;
                        measured_events(&mut sim, left);
                    }
                    wall += start.elapsed().as_secs_f64();
                    // Z = PV/(NT) = 1 + Σ r·Δp / (d N T Δt), T from the kinetic energy (constant when elastic).
                    let temperature = kinetic(&sim) / (dims * n as f64);
                    let dt = sim.time() - time;
                    z.push(1.0 + (sim.counters().virial - virial) / (dims * n as f64 * temperature * dt));
                }
                let wall = wall.max(1e-9);
                let c = sim.counters();
                let pairs = (c.pair - c0.pair) as f64;
                let boundary = (c.boundary - c0.boundary) as f64;
                let events = (c.events() - c0.events()) as f64;
                let temperature = kinetic(&sim) / (dims * n as f64);
                let (mean, stderr) = mean_stderr(&z);
                let density = n as f64 / volume;
                StateMeasurement {
                    timing: Measurement {
                        workload: self.name,
                        particles: n,
                        collisions_per_second: pairs / wall,
                        events_per_second: events / wall,
                        pair_and_boundary_per_second: (pairs + boundary) / wall,
                        sim_time_per_second: (sim.time() - t0) / wall,
                        cell_crossings_per_collision: (c.cell - c0.cell) as f64 / pairs,
                        ns_per_event: 1e9 * wall / events,
                        bytes_per_particle: sim.bytes_per_disc(),
                        events_timed: events as u64,
                        wall_seconds: wall,
                        threads: 1,
                    },
                    collisions_timed: pairs as u64,
                    stale_per_collision: (c.stale - c0.stale) as f64 / pairs,
                    sim_time_timed: sim.time() - t0,
                    temperature,
                    compressibility: mean,
                    compressibility_stderr: stderr,
                    reduced_pressure: density * temperature * mean,
                    reduced_pressure_stderr: density * temperature * stderr,
                    blocks: self.blocks,
                }
            }
        }

        impl<F: $lib::engine::FreeFlight> Events for $lib::engine::Simulation<F> {
            #[inline(always)]
            fn run_events(&mut self, events: u64) {
                self.run(f64::INFINITY, events);
            }
        }
    };
}

/// `granular bench --scene`: one scene's state, run for a simulated warm-up time and then timed over a fixed
/// number of pair collisions in blocks, with the pressure over each block (two codes timed on one state must agree
/// on it, or they did not time the same state).
#[derive(Clone, Debug, Serialize)]
pub struct StateMeasurement {
    /// The timing, as the fixed workloads report it.
    #[serde(flatten)]
    pub timing: Measurement,
    /// Pair collisions in the timed part (exactly the number asked).
    pub collisions_timed: u64,
    /// Stale predictions popped (a partner collided since) per pair collision in the timed part.
    pub stale_per_collision: f64,
    /// Simulated time of the timed part.
    pub sim_time_timed: f64,
    /// Kinetic temperature Σ m v² / (d N) at the end.
    pub temperature: f64,
    /// Z = PV/(NT) from the collision virial, the mean over the blocks.
    pub compressibility: f64,
    /// Standard error of `compressibility` from the spread of the blocks.
    pub compressibility_stderr: f64,
    /// P σᵈ / (k_B T) × T = ρ T Z with σ = 1 (the reduced pressure P* = βPσ³ when T = 1).
    pub reduced_pressure: f64,
    /// Standard error of `reduced_pressure`.
    pub reduced_pressure_stderr: f64,
    /// Blocks the timed collisions were split into.
    pub blocks: usize,
}

/// Warm up for `warmup_time` time units, then time `collisions` pair collisions in `blocks` blocks.
struct StateTimed {
    name: String,
    warmup_time: f64,
    collisions: u64,
    blocks: usize,
}

fn mean_stderr(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    (mean, (var / n).sqrt())
}

/// What the timed part runs: `events` more events of either library's engine.
pub trait Events {
    /// Run `events` events.
    fn run_events(&mut self, events: u64);
}

timed_job!(granular);
timed_job!(granular3d);

/// The timed part of a workload, a function of its own so that an instruction counter can count it alone
/// (`bench/instructions.sh` runs callgrind with `--toggle-collect` on this name). Never inlined, or its name is gone.
#[inline(never)]
pub fn measured_events<S: Events>(sim: &mut S, events: u64) {
    sim.run_events(events);
}

/// The 3D bed workload's scene, the example's text.
const VIBRATED_BED_3D: &str = include_str!("../../examples/vibrated_bed_3d.toml");

fn vibrated(n_sigma: f64, base: &str) -> Result<Scene, ConfigError> {
    vibrated_seed(n_sigma, base, 1)
}

/// The paper's box as a benchmark workload. Its drive is pinned to `wall_velocity = "rms"`, the drive every
/// earlier measurement of this workload used, so that figures compare across versions whatever the scenario's
/// default reading.
fn vibrated_seed(n_sigma: f64, base: &str, seed: u64) -> Result<Scene, ConfigError> {
    let scenario = VibratedBox {
        n_sigma,
        wall_velocity: WallVelocity::Rms,
        base: base_named("bench base", base)?,
        ..VibratedBox::default()
    };
    Scene::from_scenario(seed, &scenario, Run { time: Some(1.0), ..Run::default() }, "bench")
}

/// `replicas` independent copies of `scene` (seeds 1, 2, …), each warmed up and timed, side by side on
/// `threads` threads: throughput of the whole ensemble.
fn ensemble(
    name: &str,
    scene: impl Fn(u64) -> Result<Scene, ConfigError>,
    replicas: usize,
    threads: usize,
    warmup: u64,
    events: u64,
) -> Result<Measurement, RunError> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a thread pool starts");
    let scenes = (0..replicas as u64).map(|r| scene(r + 1)).collect::<Result<Vec<Scene>, _>>()?;
    let start = Instant::now();
    let parts: Vec<Result<Measurement, ConfigError>> = pool.install(|| {
        scenes.par_iter().map(|s| build_and(s, Timed { name: name.to_string(), warmup, events })).collect()
    });
    let wall = start.elapsed().as_secs_f64().max(1e-9);
    let parts = parts.into_iter().collect::<Result<Vec<_>, _>>()?;
    // Throughput over the timed parts (warm-up excluded): on one thread the parts ran one after the other, so
    // their counts add over their summed wall time; on several they ran side by side, so their rates add.
    let busy: f64 = parts.iter().map(|m| m.wall_seconds).sum();
    let sum = |f: fn(&Measurement) -> f64| {
        let rates = parts.iter().map(f);
        if threads == 1 { parts.iter().map(|m| f(m) * m.wall_seconds).sum::<f64>() / busy } else { rates.sum() }
    };
    Ok(Measurement {
        workload: format!("{name} x{replicas} on {threads} thread(s)"),
        particles: parts[0].particles,
        collisions_per_second: sum(|m| m.collisions_per_second),
        events_per_second: sum(|m| m.events_per_second),
        pair_and_boundary_per_second: sum(|m| m.pair_and_boundary_per_second),
        sim_time_per_second: sum(|m| m.sim_time_per_second),
        cell_crossings_per_collision: {
            let pairs: f64 = parts.iter().map(|m| m.collisions_per_second * m.wall_seconds).sum();
            parts.iter().map(|m| m.cell_crossings_per_collision * m.collisions_per_second * m.wall_seconds).sum::<f64>()
                / pairs
        },
        ns_per_event: 1e9 / sum(|m| m.events_per_second),
        bytes_per_particle: parts[0].bytes_per_particle,
        events_timed: parts.iter().map(|m| m.events_timed).sum(),
        wall_seconds: wall,
        threads,
    })
}

/// Spheres (the same engine compiled for three dimensions): elastic spheres in a periodic cube from a cubic
/// lattice, and the 3D vibrated bed of examples/vibrated_bed_3d.toml; (name, scene, warm-up, timed events).
fn sphere_workloads(quick: bool, timed: &dyn Fn(u64) -> u64) -> Vec<(String, granular3d::config::Scene, u64, u64)> {
    let sizes: &[u64] = if quick { &[4_000] } else { &[4_000, 1_000_000] };
    let mut spheres = vec![];
    for &phi in &[0.3, 0.45] {
        for &n in sizes {
            let scene = granular3d::scenarios::equilibrium(n, phi, 1);
            spheres.push((format!("spheres phi={phi} N={n}"), scene, 2 * n.max(50_000), timed(n)));
        }
    }
    // The embedded example is tested to parse and run (tests/spheres_cli.rs); a failure here is a broken build.
    let bed = granular3d::config::Scene::parse(VIBRATED_BED_3D, "examples/vibrated_bed_3d.toml", &[])
        .expect("examples/vibrated_bed_3d.toml is a valid scene");
    let warm = 50 * bed.disc_count();
    spheres.push(("vibrated bed 3d (examples/vibrated_bed_3d.toml)".into(), bed, warm, timed(10_000)));
    spheres
}

fn row(m: &Measurement) -> String {
    format!(
        "{:<52} {:>9} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3e} {:>8.0} {:>10.2} {:>8.0}",
        m.workload,
        m.particles,
        m.collisions_per_second,
        m.events_per_second,
        m.pair_and_boundary_per_second,
        m.sim_time_per_second,
        m.bytes_per_particle,
        m.cell_crossings_per_collision,
        m.ns_per_event
    )
}

/// Run every workload whose name contains `filter` (`quick`: N ≤ 10⁴ and shorter timing), print the table and
/// write JSON to `json`. `events` replaces the timed events of every single-thread workload (an instruction count
/// needs fewer than a wall time).
pub fn bench(
    json: Option<&Path>,
    quick: bool,
    filter: Option<&str>,
    events: Option<u64>,
    print: Print,
) -> Result<(), RunError> {
    let sizes: &[u64] = if quick { &[1_000, 10_000] } else { &[1_000, 10_000, 100_000, 1_000_000] };
    let timed = |n: u64| events.unwrap_or(if quick { 500_000u64.max(n) } else { 3_000_000u64.max(4 * n) });
    let mut jobs: Vec<(String, Scene, u64, u64)> = vec![];
    for &phi in &[0.3, 0.5] {
        for &n in sizes {
            jobs.push((format!("elastic phi={phi} N={n}"), equilibrium(n, phi, 1), 2 * n.max(50_000), timed(n)));
        }
    }
    // DynamO's comparison system: number density ρσ² = 0.5, so φ = πρσ²/4.
    let phi = std::f64::consts::FRAC_PI_8;
    jobs.push((
        "elastic rho=0.5 N=10000 (DynamO's system)".into(),
        equilibrium(10_000, phi, 1),
        100_000,
        timed(10_000),
    ));
    jobs.push(("cooling alpha=0.9 N=10000".into(), cooling(10_000, 0.1, 0.9, 1), 100_000, timed(10_000)));
    for (n_sigma, label) in [(1.0, "1"), (5.0, "5")] {
        for (base, name) in
            [("vibrating_base", "vibrating"), ("stochastic_base", "stochastic"), ("thermal_base", "thermal")]
        {
            let scene = vibrated(n_sigma, base)?;
            let warm = 50 * scene.disc_count();
            jobs.push((format!("vibrated box n_sigma={label} {name} base"), scene, warm, timed(10_000)));
        }
    }
    let keep = |name: &str| filter.is_none_or(|f| name.contains(f));
    let mut results = vec![];
    print(&format!(
        "{:<52} {:>9} {:>12} {:>12} {:>12} {:>12} {:>8} {:>10} {:>8}",
        "workload", "N", "coll/s", "events/s", "pair+bnd/s", "simtime/s", "B/disc", "cross/coll", "ns/event"
    ));
    for (name, scene, warmup, events) in jobs {
        if !keep(&name) {
            continue;
        }
        let m = build_and(&scene, Timed { name, warmup, events })?;
        print(&row(&m));
        results.push(m);
    }
    for (name, scene, warmup, events) in sphere_workloads(quick, &timed) {
        if !keep(&name) {
            continue;
        }
        let m = granular3d::scene::build_and(&scene, Timed { name, warmup, events })
            .expect("the sphere workloads' scenes build (tests/spheres.rs runs them)");
        print(&row(&m));
        results.push(m);
    }
    // Independent replicas of the paper's box: one thread against two.
    let name = "ensemble vibrated box n_sigma=1 vibrating base";
    if keep(name) {
        let scene = |seed| vibrated_seed(1.0, "vibrating_base", seed);
        let warm = 50 * scene(1)?.disc_count();
        let events = if quick { 1_000_000 } else { 5_000_000 };
        let one = ensemble(name, scene, 2, 1, warm, events)?;
        print(&row(&one));
        let two = ensemble(name, scene, 2, 2, warm, events)?;
        print(&row(&two));
        print(&format!(
            "ensemble speedup on 2 threads: {:.2}x events/s ({:.2}x in wall time, warm-up and set-up included)",
            two.events_per_second / one.events_per_second,
            one.wall_seconds / two.wall_seconds
        ));
        results.push(one);
        results.push(two);
    }
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&results).expect("measurements serialise");
        write_atomic(path, text.as_bytes()).map_err(|source| RunError::Write { path: path.to_path_buf(), source })?;
    }
    Ok(())
}

/// What `granular bench --scene` times.
pub struct StateOptions<'a> {
    /// The scene file (discs or spheres, by its domain).
    pub scene: &'a Path,
    /// `--set` overrides.
    pub set: &'a [String],
    /// Simulated time run before the timing starts.
    pub warmup_time: f64,
    /// Pair collisions timed.
    pub collisions: u64,
    /// Blocks the timed collisions are split into for the pressure's error.
    pub blocks: usize,
}

/// Time one scene's state (`granular bench --scene`): print the row, the pressure with its error, and write JSON.
pub fn bench_state(options: &StateOptions, json: Option<&Path>, print: Print) -> Result<(), RunError> {
    if !(options.warmup_time.is_finite() && options.warmup_time >= 0.0) {
        return Err(ConfigError::invalid("--warmup-time", options.warmup_time, "a finite simulated time ≥ 0").into());
    }
    let name = options.scene.display().to_string();
    let job =
        StateTimed { name, warmup_time: options.warmup_time, collisions: options.collisions, blocks: options.blocks };
    let m = if granular::config::Scene::dimensions_of(options.scene, options.set)? == 3 {
        let scene =
            granular3d::config::Scene::load(options.scene, options.set).map_err(|e| super::from_spheres(e.into()))?;
        granular3d::scene::build_and(&scene, job).map_err(|e| super::from_spheres(e.into()))?
    } else {
        build_and(&Scene::load(options.scene, options.set)?, job)?
    };
    print(&format!(
        "{:<52} {:>9} {:>12} {:>12} {:>12} {:>12} {:>8} {:>10} {:>8}",
        "workload", "N", "coll/s", "events/s", "pair+bnd/s", "simtime/s", "B/disc", "cross/coll", "ns/event"
    ));
    print(&row(&m.timing));
    print(&format!(
        "{} collisions ({:.3} stale events per collision) in {:.6} time units and {:.3} s; T = {:.12}; \
         Z = {:.5} ± {:.5}; P* = {:.5} ± {:.5} ({} blocks)",
        m.collisions_timed,
        m.stale_per_collision,
        m.sim_time_timed,
        m.timing.wall_seconds,
        m.temperature,
        m.compressibility,
        m.compressibility_stderr,
        m.reduced_pressure,
        m.reduced_pressure_stderr,
        m.blocks
    ));
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&m).expect("a measurement serialises");
        write_atomic(path, text.as_bytes()).map_err(|source| RunError::Write { path: path.to_path_buf(), source })?;
    }
    Ok(())
}
