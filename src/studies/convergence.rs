//! `granular convergence SCENE.toml`: the standard error of the key observables against simulated time and wall
//! time, from one run, so a user can tell how long to run for a target error.
//!
//! The run is sampled on the scene's schedule with the wall clock read at every sample. For prefixes of the
//! production part (after `run.equilibrate`) of length T/2^k, each observable's standard error and τ_int come from
//! block averaging ([`block_average`]); the table, `convergence.csv` and `convergence.svg` (log–log) show them
//! against the prefix's simulated and wall time, and a fit of the last points extrapolates the wall time a target
//! relative error needs (error ∝ 1/√time once the blocks are decorrelated).

use super::Print;
use granular::config::{ObserverSpec, Scene};
use granular::driver::{Job, RunError, run_jobs};
use granular::observe::wall_clock::WallClock;
use granular::observe::{self, Sample, Scalars};
use granular::output::svg::{Scale, Series, line_plot};
use granular::output::write_atomic;
use granular::stats::{Estimate, block_average};
use std::fmt::Write as _;
use std::path::Path;

/// Samples when the scene gives no `run.sample_every`.
const DEFAULT_SAMPLES: f64 = 2000.0;
/// Fewest samples in the shortest prefix.
const MIN_SAMPLES: usize = 64;

/// One observable: its name and its per-sample (or per-interval) series.
type Observable = (&'static str, Vec<f64>);

/// The observables of a run's samples (of discs or spheres: `dimensions`); Z with `pressure`.
fn observables(samples: &[Sample], n: usize, pressure: bool, dimensions: usize) -> Vec<Observable> {
    let n_f = n.max(1) as f64;
    let mut out = vec![
        ("temperature", samples.iter().map(|s| s.temperature).collect()),
        ("potential_energy_per_disc", samples.iter().map(|s| s.potential_energy / n_f).collect()),
        ("sonine_a2", samples.iter().map(|s| s.sonine_a2).collect()),
    ];
    if pressure {
        let mut z = observe::compressibility_series_in(samples, n, dimensions);
        z.insert(0, f64::NAN);
        out.push(("compressibility", z));
    }
    out.retain(|(_, v)| v.iter().any(|x| x.is_finite() && *x != 0.0));
    out
}

/// The run's samples with the wall time at each, read back from its folder, and what the report needs of its scene.
struct Sampled {
    samples: Vec<Sample>,
    /// Wall seconds since the start of the run, at each sample.
    wall: Vec<f64>,
    n: usize,
    /// The scene's `run.equilibrate`.
    equilibrate: f64,
    /// Whether Z from the collision virial is an observable (gravity-free, fully periodic, no boundaries).
    pressure: bool,
    /// 2 (discs) or 3 (spheres).
    dimensions: usize,
}

/// The scene's run sampled on its schedule (default: 2000 samples) with the wall clock read at every sample.
macro_rules! sample_with_wall_clock {
    ($run:expr, $spec:ty) => {{
        let run = &mut $run;
        let Some(t_end) = run.time else {
            return Err(granular::types::ConfigError::invalid(
                "run.time",
                "(none)",
                "a finite run time for `granular convergence` (it samples on a time schedule)",
            )
            .into());
        };
        run.sample_every = Some(run.sample_every.unwrap_or(t_end / DEFAULT_SAMPLES));
        run.observables.push(<$spec>::Name("wall_clock".into()));
    }};
}

/// Run the scene file (with `set`; discs or spheres, as its `domain.size` says) through the driver, into
/// `out/run`, resumable, sampled with the wall clock.
fn record(path: &Path, set: &[String], out: &Path) -> Result<Sampled, RunError> {
    let dir = out.join("run");
    let marker = serde_json::json!({ "convergence": path.display().to_string() });
    let (label, scene_path) = ("convergence".to_string(), path.to_path_buf());
    let (equilibrate, pressure, n, dimensions) = if Scene::dimensions_of(path, set)? == 3 {
        use granular3d::driver as d3;
        let mut scene = granular3d::config::Scene::load(path, set).map_err(|e| super::from_spheres(e.into()))?;
        sample_with_wall_clock!(scene.run, granular3d::config::ObserverSpec);
        let pressure = scene.domain.gravity == [0.0; 3] && scene.boundary.is_empty();
        let pressure = pressure && scene.domain.periodic_axes() == [true; 3];
        let equilibrate = scene.run.equilibrate;
        let job = d3::Job { label, scene, dir: dir.clone(), scene_path, marker, checkpointing: Default::default() };
        let summary = d3::run_jobs(std::slice::from_ref(&job)).map_err(super::from_spheres)?.remove(0);
        (equilibrate, pressure, summary.particles, 3)
    } else {
        let mut scene = Scene::load(path, set)?;
        sample_with_wall_clock!(scene.run, ObserverSpec);
        let pressure = scene.domain.gravity == [0.0, 0.0] && scene.boundary.is_empty();
        let pressure = pressure && scene.domain.periodic_axes() == [true, true];
        let equilibrate = scene.run.equilibrate;
        let job = Job { label, scene, dir: dir.clone(), scene_path, marker, checkpointing: Default::default() };
        let summary = run_jobs(std::slice::from_ref(&job))?.remove(0);
        (equilibrate, pressure, summary.particles, 2)
    };
    let samples = Scalars::read(&dir.join("samples.csv"))?;
    // The scalars sample the start too; the wall clock starts at 0 there.
    let mut wall = vec![0.0];
    wall.extend(WallClock::read(&dir.join("wall_clock.csv"))?.into_iter().map(|r| r.1));
    if wall.len() != samples.len() {
        return Err(RunError::CheckFailed(format!(
            "{}: {} samples but {} wall-clock readings",
            dir.display(),
            samples.len(),
            wall.len()
        )));
    }
    Ok(Sampled { samples, wall, n, equilibrate, pressure, dimensions })
}

/// Run the scene and report its error against run time; `print` gets the table and the advice.
pub fn convergence(path: &Path, out: &Path, set: &[String], print: Print) -> Result<(), RunError> {
    let rec = record(path, set, out)?;
    let first = rec.samples.iter().position(|s| s.time >= rec.equilibrate).unwrap_or(rec.samples.len());
    let samples = &rec.samples[first..];
    let wall0 = rec.wall.get(first).copied().unwrap_or(0.0);
    if samples.len() < 2 * MIN_SAMPLES {
        return Err(granular::types::ConfigError::invalid(
            "run.sample_every",
            format!("{} production samples", samples.len()),
            format!("at least {} samples after run.equilibrate (sample more often or run longer)", 2 * MIN_SAMPLES),
        )
        .into());
    }
    let obs = observables(samples, rec.n, rec.pressure, rec.dimensions);
    // Prefix lengths: the whole production run, halved until MIN_SAMPLES remain.
    let mut lengths = vec![samples.len()];
    while lengths.last().expect("non-empty") / 2 >= MIN_SAMPLES {
        lengths.push(lengths.last().expect("non-empty") / 2);
    }
    lengths.reverse();
    let mut csv =
        String::from("observable,samples,sim_time,wall_seconds,mean,stderr,relative_stderr,tau_int_samples\n");
    let mut table = String::new();
    let _ = writeln!(
        table,
        "{:<28} {:>8} {:>12} {:>10} {:>14} {:>11} {:>9} {:>8}",
        "observable", "samples", "sim time", "wall s", "mean", "stderr", "rel.", "τ_int"
    );
    // Each prefix: its samples, simulated span and production wall time.
    let prefixes: Vec<(usize, f64, f64)> = lengths
        .iter()
        .map(|&len| (len, samples[len - 1].time - samples[0].time, rec.wall[first + len - 1] - wall0))
        .collect();
    let mut plots: Vec<(String, Vec<f64>, Vec<f64>)> = vec![];
    let mut advice = String::new();
    for (name, series) in &obs {
        let (xs, ys) = over_prefixes(name, series, &prefixes, &mut csv, &mut table, &mut advice);
        plots.push((name.to_string(), xs, ys));
    }
    print(table.trim_end());
    if !advice.is_empty() {
        print(advice.trim_end());
    }
    let write = |p: &Path, bytes: &[u8]| {
        write_atomic(p, bytes).map_err(|source| RunError::Write { path: p.to_path_buf(), source })
    };
    write(&out.join("convergence.csv"), csv.as_bytes())?;
    let series: Vec<Series> = plots.iter().map(|(n, x, y)| Series::new(n, x, y)).collect();
    let svg = line_plot(
        "standard error against run time",
        "wall time of the production run (s)",
        "relative standard error",
        &series,
        Scale::Log,
        Scale::Log,
    );
    write(&out.join("convergence.svg"), svg.as_bytes())?;
    eprintln!("wrote {} and {}", out.join("convergence.csv").display(), out.join("convergence.svg").display());
    Ok(())
}

/// One observable's estimate over each prefix: a CSV row and a table row per prefix, a line of advice from the
/// longest, and the (wall time, relative error) points of its curve.
fn over_prefixes(
    name: &str,
    series: &[f64],
    prefixes: &[(usize, f64, f64)],
    csv: &mut String,
    table: &mut String,
    advice: &mut String,
) -> (Vec<f64>, Vec<f64>) {
    let mut xs = vec![];
    let mut ys = vec![];
    let mut last: Option<(f64, Estimate)> = None;
    for &(len, span, wall) in prefixes {
        let part: Vec<f64> = series[..len].iter().copied().filter(|x| x.is_finite()).collect();
        let e = block_average(&part);
        let rel = e.stderr / e.mean.abs();
        let _ = writeln!(csv, "{name},{len},{span},{wall},{},{},{rel},{}", e.mean, e.stderr, e.tau_int);
        let _ = writeln!(
            table,
            "{:<28} {:>8} {:>12.4e} {:>10.3} {:>14.6e} {:>11.3e} {:>9.2e} {:>8.2}",
            name, len, span, wall, e.mean, e.stderr, rel, e.tau_int
        );
        if e.stderr.is_finite() && e.stderr > 0.0 && wall > 0.0 {
            xs.push(wall);
            ys.push(rel);
        }
        last = Some((wall, e));
    }
    if let Some((wall, e)) = last.filter(|(w, e)| *w > 0.0 && e.stderr > 0.0 && e.mean != 0.0) {
        let rel = e.stderr / e.mean.abs();
        let need = |target: f64| wall * (rel / target).powi(2);
        let _ = writeln!(
            advice,
            "{name}: relative error {rel:.2e} after {wall:.2} s of production; 1% needs ≈ {:.3} s, 0.1% ≈ {:.1} s \
             (error ∝ wall^-1/2)",
            need(1e-2),
            need(1e-3)
        );
    }
    (xs, ys)
}
