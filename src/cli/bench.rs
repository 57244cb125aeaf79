//! `granular bench`: fixed workloads, each warmed up and then timed on one thread; a table and JSON.

use super::run::RunError;
use crate::config::{ConfigError, Scene};
use crate::engine::{FreeFlight, Simulation};
use crate::output::write_atomic;
use crate::scenarios::{cooling, equilibrium};
use crate::scene::{WithSimulation, build_and};
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// One workload's measurement.
#[derive(Clone, Debug, Serialize)]
pub struct Measurement {
    pub workload: String,
    pub particles: usize,
    pub collisions_per_second: f64,
    /// Pair + boundary + cell events per second.
    pub events_per_second: f64,
    /// Pair + boundary events per second (cell crossings excluded).
    pub pair_and_boundary_per_second: f64,
    pub sim_time_per_second: f64,
    pub bytes_per_particle: f64,
    pub events_timed: u64,
    pub wall_seconds: f64,
}

/// Warm up for `warmup` events, then time `events` events.
struct Timed {
    name: String,
    warmup: u64,
    events: u64,
}

impl WithSimulation for Timed {
    type Output = Measurement;
    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Measurement {
        sim.run(f64::INFINITY, self.warmup);
        let (c0, t0) = (sim.counters().clone(), sim.time());
        let start = Instant::now();
        sim.run(f64::INFINITY, self.events);
        let wall = start.elapsed().as_secs_f64().max(1e-9);
        let c = sim.counters();
        let pairs = (c.pair - c0.pair) as f64;
        let boundary = (c.boundary - c0.boundary) as f64;
        let events = (c.events() - c0.events()) as f64;
        Measurement {
            workload: self.name,
            particles: sim.len(),
            collisions_per_second: pairs / wall,
            events_per_second: events / wall,
            pair_and_boundary_per_second: (pairs + boundary) / wall,
            sim_time_per_second: (sim.time() - t0) / wall,
            bytes_per_particle: sim.bytes_per_disc(),
            events_timed: events as u64,
            wall_seconds: wall,
        }
    }
}

fn vibrated(n_sigma: f64, base: &str) -> Result<Scene, ConfigError> {
    Scene::parse(
        &format!(
            "seed = 1\n[scenario]\ntype = \"vibrated_box\"\nn_sigma = {n_sigma:?}\nbase = {base}\n[run]\ntime = 1.0\n"
        ),
        "bench",
        &[],
    )
}

/// Run every workload (`quick`: N ≤ 10⁴ and shorter timing) and print the table; write JSON to `json`.
pub fn bench(json: Option<&Path>, quick: bool) -> Result<(), RunError> {
    let sizes: &[u64] = if quick { &[1_000, 10_000] } else { &[1_000, 10_000, 100_000, 1_000_000] };
    let timed = |n: u64| if quick { 500_000u64.max(n) } else { 3_000_000u64.max(4 * n) };
    let mut jobs: Vec<(String, Scene, u64, u64)> = vec![];
    for &phi in &[0.3, 0.5] {
        for &n in sizes {
            jobs.push((format!("elastic phi={phi} N={n}"), equilibrium(n, phi, 1), 2 * n.max(50_000), timed(n)));
        }
    }
    jobs.push(("cooling alpha=0.9 N=10000".into(), cooling(10_000, 0.1, 0.9, 1), 100_000, timed(10_000)));
    for (n_sigma, label) in [(1.0, "1"), (5.0, "5")] {
        for (base, name) in [
            ("{ type = \"vibrating_base\" }", "vibrating"),
            ("{ type = \"stochastic_base\" }", "stochastic"),
            ("{ type = \"thermal_base\" }", "thermal"),
        ] {
            let scene = vibrated(n_sigma, base)?;
            let warm = 50 * scene.disc_count();
            jobs.push((format!("vibrated box n_sigma={label} {name} base"), scene, warm, timed(10_000)));
        }
    }
    let mut results = vec![];
    println!(
        "{:<44} {:>9} {:>12} {:>12} {:>12} {:>12} {:>8}",
        "workload", "N", "coll/s", "events/s", "pair+bnd/s", "simtime/s", "B/disc"
    );
    for (name, scene, warmup, events) in jobs {
        let m = build_and(&scene, Timed { name, warmup, events })?;
        println!(
            "{:<44} {:>9} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3e} {:>8.0}",
            m.workload,
            m.particles,
            m.collisions_per_second,
            m.events_per_second,
            m.pair_and_boundary_per_second,
            m.sim_time_per_second,
            m.bytes_per_particle
        );
        results.push(m);
    }
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&results).expect("measurements serialise");
        write_atomic(path, text.as_bytes()).map_err(|source| RunError::Write { path: path.to_path_buf(), source })?;
    }
    Ok(())
}
