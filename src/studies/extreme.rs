//! Stiff and extreme cases, as data: each file in `scenes/stress/` is a scene with its declared expectation —
//! it runs to its end with time advancing, no NaN, no overlap or wall penetration beyond 10⁻⁹ σ at any sample
//! and the energy identity holding, or it stops at once with an error that says what happened and what to
//! change. Every case runs through the one run driver (audits at every sample); `tests/extreme.rs` runs the
//! CI sizes, `granular stress` the long ones (each file's `long` overrides).
//!
//! ```toml
//! name = "bed at rest: inelastic floor under gravity, TC guard"
//! expect = "complete"                                  # or "stop", with stop_with = "text of the error" (and
//!                                                      # change_with = "what it says to change", default "t_c")
//! check = { type = "comes_to_rest", fraction = 1e-4 }  # optional: comes_to_rest, free_volume, bounces
//! stages = [["scenario.area_fraction=0.85"], …]        # optional: one run per stage, overrides of the scene
//! long = ["run.time=2000.0"]                           # overrides of the scene for the long version
//! [scene]
//! …                                                    # any scene
//! ```

use granular::config::{Scene, SceneTable, from_text};
use granular::driver::{Checkpointing, Job, JobOutcome, RunError, Summary};
use granular::observe::{Sample, Scalars, compressibility_series_in};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

pub use granular::types::OVERLAP_TOLERANCE;
/// Largest relative residual of the energy identity accepted.
pub const ENERGY_TOLERANCE: f64 = 1e-9;

/// The case files, embedded so that `granular stress` runs from anywhere.
const FILES: [(&str, &str); 24] = [
    ("collapse_unguarded", include_str!("../../scenes/stress/collapse_unguarded.toml")),
    ("collapse_guarded", include_str!("../../scenes/stress/collapse_guarded.toml")),
    ("bed_at_rest", include_str!("../../scenes/stress/bed_at_rest.toml")),
    ("bed_at_rest_unguarded", include_str!("../../scenes/stress/bed_at_rest_unguarded.toml")),
    ("vibrating_tiny_amplitude", include_str!("../../scenes/stress/vibrating_tiny_amplitude.toml")),
    ("vibrating_huge_acceleration", include_str!("../../scenes/stress/vibrating_huge_acceleration.toml")),
    ("vibrating_fast_base_cold_discs", include_str!("../../scenes/stress/vibrating_fast_base_cold_discs.toml")),
    ("elastic_energy_drift", include_str!("../../scenes/stress/elastic_energy_drift.toml")),
    ("dense_crystal", include_str!("../../scenes/stress/dense_crystal.toml")),
    ("compression", include_str!("../../scenes/stress/compression.toml")),
    ("polydisperse", include_str!("../../scenes/stress/polydisperse.toml")),
    ("single_disc", include_str!("../../scenes/stress/single_disc.toml")),
    ("launched_disc", include_str!("../../scenes/stress/launched_disc.toml")),
    ("long_clock", include_str!("../../scenes/stress/long_clock.toml")),
    ("spheres_collapse_unguarded", include_str!("../../scenes/stress/spheres_collapse_unguarded.toml")),
    ("spheres_collapse_guarded", include_str!("../../scenes/stress/spheres_collapse_guarded.toml")),
    ("spheres_restitution_near_zero", include_str!("../../scenes/stress/spheres_restitution_near_zero.toml")),
    ("spheres_restitution_near_one", include_str!("../../scenes/stress/spheres_restitution_near_one.toml")),
    ("spheres_grazing", include_str!("../../scenes/stress/spheres_grazing.toml")),
    ("spheres_dense_pack", include_str!("../../scenes/stress/spheres_dense_pack.toml")),
    ("spheres_random_close_packing", include_str!("../../scenes/stress/spheres_random_close_packing.toml")),
    ("sphere_resting_unguarded", include_str!("../../scenes/stress/sphere_resting_unguarded.toml")),
    ("sphere_resting_guarded", include_str!("../../scenes/stress/sphere_resting_guarded.toml")),
    ("spheres_fcc_compression", include_str!("../../scenes/stress/spheres_fcc_compression.toml")),
];

/// What a case must do.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Expect {
    /// Run to the end with every invariant holding.
    Complete,
    /// Stop with an error containing the case's `stop_with`.
    Stop,
}

/// A check of the end state beyond the invariants every case has.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Check {
    /// Kinetic energy at the end at most `fraction` of the initial.
    ComesToRest {
        /// The largest fraction accepted.
        fraction: f64,
    },
    /// Over the stages (crystals at rising φ), Z = PA/(NT) must rise, and stay within `tolerance` of the
    /// free-volume value 1 / (1 − √(φ/φ_cp)) from φ = `from` on, where that theory becomes exact (Salsburg &
    /// Wood 1962: Z → 2/(1 − φ/φ_cp) in 2D). Z is measured over the last three quarters of each stage.
    FreeVolume {
        /// Area fraction from which the theory must hold.
        from: f64,
        /// Relative tolerance.
        tolerance: f64,
    },
    /// One disc bouncing elastically on `boundary`, launched at `speed` from `height` with period `period`:
    /// the bounce count and the final height against the exact motion.
    Bounces {
        /// Index of the floor among the boundaries.
        boundary: usize,
        /// Time between bounces, 2 v / g.
        period: f64,
        /// Height of the disc's centre at each bounce.
        height: f64,
        /// Vertical speed after each bounce.
        speed: f64,
    },
}

/// One extreme case, as its file says.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Name, unique among the cases.
    pub name: String,
    /// What counts as success.
    pub expect: Expect,
    /// With `expect = "stop"`: text the error must contain.
    #[serde(default)]
    pub stop_with: Option<String>,
    /// With `expect = "stop"`: text by which the error says what to change (default `t_c`, the collapse's remedy).
    #[serde(default)]
    pub change_with: Option<String>,
    /// A check of the end state.
    #[serde(default)]
    pub check: Option<Check>,
    /// One run per stage (overrides of the scene); one run if empty.
    #[serde(default)]
    pub stages: Vec<Vec<String>>,
    /// Overrides of the scene for the long version.
    #[serde(default)]
    pub long: Vec<String>,
    /// The scene.
    pub scene: SceneTable,
    /// The file's stem (not a key of the file).
    #[serde(skip)]
    pub file: String,
    /// Whether this is the long version (not a key of the file).
    #[serde(skip)]
    pub long_version: bool,
}

/// How a case ended.
#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    /// The case's name.
    pub name: String,
    /// What counted as success.
    pub expect: Expect,
    /// Whether the case met its expectation.
    pub passed: bool,
    /// "completed", or the error that stopped the run.
    pub status: String,
    /// Why the case failed its expectation (empty if it passed).
    pub failure: String,
    /// Events processed (over every stage that ran to its end).
    pub events: u64,
    /// Simulated time reached.
    pub sim_time: f64,
    /// Wall-clock seconds.
    pub wall_seconds: f64,
    /// Largest overlap found by the audits, in σ.
    pub max_overlap: f64,
    /// Largest wall penetration found by the audits, in σ.
    pub max_penetration: f64,
    /// Largest relative residual of the energy identity (summary.json's `energy_balance.relative_residual`).
    pub energy_residual: f64,
    /// Case-specific measurement.
    pub detail: String,
}

impl Outcome {
    /// Header of the table [`Outcome::row`] fills.
    pub fn header() -> String {
        format!(
            "{:<62} {:<7} {:>11} {:>12} {:>8} {:>9} {:>9} {:>10}  detail",
            "case", "result", "events", "sim time", "wall s", "overlap", "penetr.", "energy"
        )
    }

    /// One table row: result, events, time, invariants, detail, and the error that stopped the case if any.
    pub fn row(&self) -> String {
        format!(
            "{:<62} {:<7} {:>11} {:>12.4e} {:>8.2} {:>9.1e} {:>9.1e} {:>+10.1e}  {}{}{}",
            self.name,
            if self.passed { "ok" } else { "FAILED" },
            self.events,
            self.sim_time,
            self.wall_seconds,
            self.max_overlap,
            self.max_penetration,
            self.energy_residual,
            self.detail,
            if self.status == "completed" { String::new() } else { format!(" [stopped: {}]", self.status) },
            if self.passed { String::new() } else { format!("\n    failure: {}", self.failure) }
        )
    }
}

/// The cases; `long` gives the versions of `granular stress` (longer runs, larger systems).
///
/// ```
/// use granular_app::studies::extreme::{cases, run_case};
///
/// let all = cases(false);
/// let single = all.iter().find(|c| c.name.contains("single")).expect("a single-disc case");
/// let out = std::env::temp_dir().join(format!("granular-doc-stress-{}", std::process::id()));
/// let outcome = run_case(single, &out)?;
/// assert!(outcome.passed, "{}", outcome.failure);
/// # std::fs::remove_dir_all(&out).ok();
/// # Ok::<(), granular::driver::RunError>(())
/// ```
pub fn cases(long: bool) -> Vec<Case> {
    FILES
        .iter()
        .map(|(file, text)| {
            let origin = format!("scenes/stress/{file}.toml");
            let mut case: Case = from_text(text, &origin).unwrap_or_else(|e| panic!("{e}"));
            case.file = file.to_string();
            case.long_version = long;
            case
        })
        .collect()
}

/// What the stages of a case found.
#[derive(Default)]
struct Tally {
    /// The error that stopped a stage.
    stopped: Option<String>,
    failure: Vec<String>,
    events: u64,
    sim_time: f64,
    max_overlap: f64,
    max_penetration: f64,
    energy_residual: f64,
    /// (φ, Z) per stage, for the free-volume check.
    pressures: Vec<(f64, f64)>,
    /// 2 (discs) or 3 (spheres).
    dimensions: usize,
    detail: Vec<String>,
}

impl Case {
    /// The overrides of a stage: its own, then the long version's.
    fn overrides(&self, stage: &[String]) -> Vec<String> {
        let mut set = stage.to_vec();
        if self.long_version {
            set.extend(self.long.iter().cloned());
        }
        set
    }

    /// The case file's name, for errors.
    fn origin(&self) -> String {
        format!("scenes/stress/{}.toml", self.file)
    }

    /// The scene of a stage, of discs (a scene of spheres is refused here: [`run_stage`] builds those).
    fn scene(&self, stage: &[String]) -> Result<Scene, RunError> {
        Ok(self.scene.scene(&self.origin(), &self.overrides(stage))?)
    }
}

/// Run one case into `out/<file>/` (stage folders with done markers: an interrupted `granular stress` continues
/// where it stopped) and judge it against its expectation. Errors are interruptions and unwritable files; a
/// case that fails its expectation is an [`Outcome`] that did not pass.
pub fn run_case(case: &Case, out: &Path) -> Result<Outcome, RunError> {
    let started = Instant::now();
    let stages: Vec<Vec<String>> = if case.stages.is_empty() { vec![vec![]] } else { case.stages.clone() };
    let mut t = Tally::default();
    for (k, stage) in stages.iter().enumerate() {
        let dir =
            if stages.len() == 1 { out.join(&case.file) } else { out.join(&case.file).join(format!("stage_{k}")) };
        match run_stage(case, k, stage, dir.clone())? {
            Ended::Done(summary, info) => judge_stage(&info, &summary, case, &mut t)?,
            Ended::Interrupted(signal) => {
                return Err(RunError::Interrupted {
                    signal,
                    line: "stress cases interrupted: the same command continues them".into(),
                });
            }
            Ended::Stopped(e) => {
                if let Ok(samples) = Scalars::read(&dir.join("samples.csv")) {
                    let last = samples.last().copied().unwrap_or_default();
                    t.sim_time = last.time;
                    t.detail.push(format!(
                        "stopped at t = {:.6e} after {} pair collisions",
                        last.time, last.pair_collisions
                    ));
                }
                if let Ok(a) = std::fs::read_to_string(dir.join("audits.json")) {
                    if let Ok(a) = serde_json::from_str::<granular::driver::AuditRecord>(&a) {
                        t.max_overlap = t.max_overlap.max(a.max_overlap);
                        t.max_penetration = t.max_penetration.max(a.max_penetration);
                    }
                }
                t.stopped = Some(e);
                break;
            }
        }
    }
    if let Some(Check::FreeVolume { from, tolerance }) = &case.check {
        free_volume(&mut t, *from, *tolerance);
    }
    Ok(verdict(case, t, started.elapsed().as_secs_f64()))
}

/// How a stage ended.
enum Ended {
    /// It ran to its end: its summary (read from its folder for spheres: the same file) and what judging needs.
    Done(Box<Summary>, Stage),
    /// A signal stopped it.
    Interrupted(i32),
    /// Its scene was refused, it stalled or an audit failed: the error.
    Stopped(String),
}

/// What judging a stage needs of its scene, whichever library ran it.
struct Stage {
    dir: PathBuf,
    time: Option<f64>,
    events: Option<u64>,
    /// Area (volume) fraction of the particles.
    fraction: f64,
    dimensions: usize,
}

impl Stage {
    /// The stage in `dir` of a scene with this run, particles `(count, radius)` and box size.
    fn new(dir: PathBuf, (time, events): (Option<f64>, Option<u64>), particles: &[(u64, f64)], size: &[f64]) -> Stage {
        let pi = std::f64::consts::PI;
        let each = |r: f64| if size.len() == 3 { 4.0 / 3.0 * pi * r.powi(3) } else { pi * r * r };
        let filled: f64 = particles.iter().map(|&(n, r)| n as f64 * each(r)).sum();
        Stage { dir, time, events, fraction: filled / size.iter().product::<f64>(), dimensions: size.len() }
    }
}

/// Run stage `k` of a case through the library of its scene's dimension (discs: `granular`; spheres:
/// `granular3d`), audited at every sample, into `dir`. Errors are unwritable files.
fn run_stage(case: &Case, k: usize, stage: &[String], dir: PathBuf) -> Result<Ended, RunError> {
    let (origin, set) = (case.origin(), case.overrides(stage));
    let label = format!("{} (stage {k})", case.file);
    let marker = serde_json::json!({ "case": case.name, "stage": k, "long": case.long_version });
    let spheres = match case.scene.dimensions(&origin, &set) {
        Ok(d) => d == 3,
        Err(e) => return Ok(Ended::Stopped(e.to_string())),
    };
    if !spheres {
        let scene = match case.scene(stage) {
            Ok(s) => s,
            Err(e) => return Ok(Ended::Stopped(e.to_string())),
        };
        let particles: Vec<(u64, f64)> = scene.particles.iter().map(|p| (p.count, p.radius)).collect();
        let info = Stage::new(dir.clone(), (scene.run.time, scene.run.events), &particles, &scene.domain.size);
        let checkpointing = Checkpointing { audit_at_samples: true, ..Checkpointing::default() };
        let job = Job { label, scene, dir, scene_path: PathBuf::from(&origin), marker, checkpointing };
        return match job.run() {
            Ok(JobOutcome::Done(summary)) => Ok(Ended::Done(summary, info)),
            Ok(JobOutcome::Interrupted(signal)) => Ok(Ended::Interrupted(signal)),
            Err(e @ (RunError::Stalled(_) | RunError::AuditFailed(_) | RunError::Config(_))) => {
                Ok(Ended::Stopped(e.to_string()))
            }
            Err(e) => Err(e),
        };
    }
    use granular3d::driver as d3;
    let scene = match granular3d::config::Scene::parse(&case.scene.text(), &origin, &set) {
        Ok(s) => s,
        Err(e) => return Ok(Ended::Stopped(e.to_string())),
    };
    let particles: Vec<(u64, f64)> = scene.particles.iter().map(|p| (p.count, p.radius)).collect();
    let info = Stage::new(dir.clone(), (scene.run.time, scene.run.events), &particles, &scene.domain.size);
    let checkpointing = d3::Checkpointing { audit_at_samples: true, ..d3::Checkpointing::default() };
    let job = d3::Job { label, scene, dir, scene_path: PathBuf::from(&origin), marker, checkpointing };
    match job.run() {
        Ok(d3::JobOutcome::Done(_)) => Ok(Ended::Done(Box::new(sphere_summary(&info.dir)?), info)),
        Ok(d3::JobOutcome::Interrupted(signal)) => Ok(Ended::Interrupted(signal)),
        Err(e @ (d3::RunError::Stalled(_) | d3::RunError::AuditFailed(_) | d3::RunError::Config(_))) => {
            Ok(Ended::Stopped(e.to_string()))
        }
        Err(e) => Err(RunError::CheckFailed(format!("{origin}: {e}"))),
    }
}

/// A run of spheres' summary.json as the disc library's type ([`super::disc_summary`]).
fn sphere_summary(dir: &Path) -> Result<Summary, RunError> {
    let path = dir.join("summary.json");
    let bad = |e: String| RunError::CheckFailed(format!("{}: {e}", path.display()));
    let text = std::fs::read_to_string(&path).map_err(|e| bad(e.to_string()))?;
    let value: serde_json::Value = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
    super::disc_summary(value).map_err(|e| bad(e.to_string()))
}

/// The invariants of a stage that ran to its end, and the case's check.
fn judge_stage(stage: &Stage, s: &Summary, case: &Case, t: &mut Tally) -> Result<(), RunError> {
    t.events += s.events.total;
    t.sim_time = s.sim_time;
    let audits = s.audits.unwrap_or_default();
    t.max_overlap = t.max_overlap.max(audits.max_overlap).max(s.max_overlap);
    t.max_penetration = t.max_penetration.max(audits.max_penetration).max(s.max_penetration);
    let r = s.energy_balance.relative_residual;
    if r.is_nan() || r.abs() > t.energy_residual.abs() {
        t.energy_residual = r;
    }
    if audits.non_finite > 0 || !s.finite {
        t.failure.push(format!("a non-finite position or velocity by t = {}", s.sim_time));
    }
    if audits.stalled_intervals > 0 {
        t.failure.push(format!("time did not advance over {} sampling interval(s)", audits.stalled_intervals));
    }
    let reached = stage.time.is_some_and(|end| s.sim_time >= end) || stage.events.is_some_and(|n| s.events.total >= n);
    t.dimensions = stage.dimensions;
    if !reached {
        t.failure.push(format!("no events left at t = {}", s.sim_time));
    }
    let samples = Scalars::read(&stage.dir.join("samples.csv"))?;
    t.detail.push(format!("{} pair, {} boundary, {} cell events", s.events.pair, s.events.boundary, s.events.cell));
    match &case.check {
        Some(Check::ComesToRest { fraction }) => {
            let (ke0, ke) = (samples.first().map_or(f64::NAN, |s| s.kinetic_energy), s.kinetic_energy);
            t.detail.push(format!("kinetic energy {ke:.3e} of {ke0:.3e} at the start"));
            if ke.is_nan() || ke > fraction * ke0 {
                t.failure.push(format!("kinetic energy {ke:.3e} is above {fraction:e} of the initial {ke0:.3e}"));
            }
        }
        Some(Check::FreeVolume { .. }) => {
            t.pressures.push((stage.fraction, compressibility(&samples, s.particles, stage.dimensions)));
        }
        Some(Check::Bounces { boundary, period, height, speed }) => {
            let until = s.sim_time;
            let phase = until - period * (until / period).floor();
            // One disc of mass 1 under g = 1: its potential energy is its height.
            let exact = height + speed * phase - 0.5 * phase * phase;
            let y = s.potential_energy;
            let bounces = s.hits_by_boundaries.get(*boundary).copied().unwrap_or(0);
            let expected = (until / period).floor() as u64;
            t.detail = vec![format!("{bounces} bounces (exact {expected}); height {y:.9e} against {exact:.9e}")];
            if bounces != expected {
                t.failure.push(format!("{bounces} bounces, exact {expected}"));
            }
            // Each bounce time carries roundoff of the local clock only (re-basing keeps it at 10⁻¹³ of the period).
            if y.is_nan() || (y - exact).abs() > 1e-3 {
                t.failure.push(format!("height {y} against the exact {exact}"));
            }
        }
        None => {}
    }
    Ok(())
}

/// Z over the last three quarters of the samples ([`compressibility_series_in`] of that one interval).
/// Z in `dimensions` (2: discs, 3: spheres).
fn compressibility(samples: &[Sample], n: usize, dimensions: usize) -> f64 {
    let (Some(first), Some(last)) = (samples.get((samples.len().saturating_sub(1)) / 4), samples.last()) else {
        return f64::NAN;
    };
    compressibility_series_in(&[*first, *last], n, dimensions).first().copied().unwrap_or(f64::NAN)
}

/// Free-volume (cell) theory of the close-packed crystal, Z = 1/(1 − (φ/φ_cp)^{1/d}): triangular discs
/// (φ_cp = π/(2√3)), face-centred cubic spheres (π/(3√2)).
fn free_volume(t: &mut Tally, from: f64, tolerance: f64) {
    let (phi_cp, d) = if t.dimensions == 3 {
        (std::f64::consts::PI / (3.0 * 2f64.sqrt()), 3.0)
    } else {
        (std::f64::consts::PI / (2.0 * 3f64.sqrt()), 2.0)
    };
    let mut parts = vec![];
    for (k, &(phi, z)) in t.pressures.iter().enumerate() {
        let free_volume =
            if d == 2.0 { 1.0 / (1.0 - (phi / phi_cp).sqrt()) } else { 1.0 / (1.0 - (phi / phi_cp).cbrt()) };
        parts.push(format!("φ = {phi:.3}: Z = {z:.2} (free volume {free_volume:.2})"));
        if k > 0 && (z.is_nan() || z <= t.pressures[k - 1].1) {
            t.failure.push(format!("Z fell from {:.2} to {z:.2} at φ = {phi:.3}", t.pressures[k - 1].1));
        }
        if phi >= from - 1e-12 && (z.is_nan() || (z / free_volume - 1.0).abs() > tolerance) {
            t.failure.push(format!("Z = {z:.2} at φ = {phi:.3}, free volume {free_volume:.2}"));
        }
    }
    t.detail = vec![parts.join("; ")];
}

fn verdict(case: &Case, t: Tally, wall: f64) -> Outcome {
    let mut failure = t.failure.clone();
    match (&case.expect, &t.stopped) {
        (Expect::Complete, None) => {
            if t.max_overlap > OVERLAP_TOLERANCE {
                failure.push(format!("overlap {:.3e} σ", t.max_overlap));
            }
            if t.max_penetration > OVERLAP_TOLERANCE {
                failure.push(format!("wall penetration {:.3e} σ", t.max_penetration));
            }
            if t.energy_residual.is_nan() || t.energy_residual.abs() > ENERGY_TOLERANCE {
                failure.push(format!("energy identity residual {:.3e}", t.energy_residual));
            }
        }
        (Expect::Complete, Some(e)) => failure.push(format!("stopped: {e}")),
        (Expect::Stop, None) => failure.push(format!(
            "ran to the end; expected a stop with \"{}\"",
            case.stop_with.as_deref().unwrap_or_default()
        )),
        (Expect::Stop, Some(e)) => {
            let text = case.stop_with.as_deref().unwrap_or_default();
            if !e.contains(text) {
                failure.push(format!("stopped with \"{e}\"; expected \"{text}\""));
            }
            if !e.contains(case.change_with.as_deref().unwrap_or("t_c")) {
                failure.push("the error does not say what to change".into());
            }
        }
    }
    Outcome {
        name: case.name.clone(),
        expect: case.expect.clone(),
        passed: failure.is_empty(),
        status: t.stopped.clone().unwrap_or_else(|| "completed".into()),
        failure: failure.join("; "),
        events: t.events,
        sim_time: t.sim_time,
        wall_seconds: wall,
        max_overlap: t.max_overlap,
        max_penetration: t.max_penetration,
        energy_residual: t.energy_residual,
        detail: t.detail.join("; "),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_case_file_parses_with_a_unique_name_and_a_valid_scene() {
        for long in [false, true] {
            let all = cases(long);
            let mut names: Vec<&str> = all.iter().map(|c| c.name.as_str()).collect();
            names.sort();
            names.dedup();
            assert_eq!(names.len(), all.len());
            for c in &all {
                assert_eq!(c.expect == Expect::Stop, c.stop_with.is_some(), "{}", c.name);
                let stages: Vec<Vec<String>> = if c.stages.is_empty() { vec![vec![]] } else { c.stages.clone() };
                for s in &stages {
                    let (origin, set) = (c.origin(), c.overrides(s));
                    if c.scene.dimensions(&origin, &set).unwrap() == 3 {
                        granular3d::config::Scene::parse(&c.scene.text(), &origin, &set)
                            .unwrap_or_else(|e| panic!("{} (long {long}): {e}", c.name));
                    } else {
                        c.scene(s).unwrap_or_else(|e| panic!("{} (long {long}): {e}", c.name));
                    }
                }
            }
        }
    }
}
