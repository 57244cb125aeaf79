//! `granular depth`: does the paper's separation survive a third dimension? The `vibrated_box` scene's point as a
//! bed of spheres of depth D (between plates below D = 3σ, where a periodic depth cannot be; periodic from 3σ, or
//! plates at every depth with `--plates`), at each D of the plan: the separation verdict at width W against the
//! uniform bed at the same W and D, and the lateral slope d ln P / d ln N at the scene's Nσ in a narrow box.
//!
//! **The criteria** are the disc studies', unchanged (fixed before any run of them): a bed *separates* when the
//! dense fraction of columns exceeds 0.05 and the uniform bed's (ε = 0.1, same W and D) by more than three combined
//! standard errors ([`width::Point::separates`]); it is *laterally unstable* where d ln P / d ln N < 0 by more than
//! two standard errors ([`lateral_eos`]'s curve, at the scene's e and drive, N = Nσ × the plan's factors).
//! The drive is the 2D mapping's for every D (`vibrated_box`'s `depth`: N = Nσ W D spheres, the same U₀, ω, a, e),
//! so D is the only thing that changes along a row.

use super::{Print, box_run, from_spheres, lateral_eos, seed_of, width};
use granular::config::Run;
use granular::driver::{RunError, Summary, write};
use granular::observe::bed::SeriesRow;
use granular::output::svg::{self, Scale, Series};
use granular::scenarios::VibratedBox;
use granular::stats::{Estimate, across};
use granular::types::{ConfigError, check_positive};
use granular3d::driver as d3;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Below this depth the bed is held between plates (a periodic axis must be three diameters long).
pub const PERIODIC_FROM: f64 = 3.0;

/// The runs: which depths, how wide, how many replicas, how long.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Depths D (σ), ascending.
    pub depths: Vec<f64>,
    /// Plates at every depth (default: plates below [`PERIODIC_FROM`], periodic from it).
    pub plates: bool,
    /// The separation runs' width W and the uniform bed's ε.
    pub width: f64,
    /// ε of the uniform bed run beside every depth.
    pub baseline: f64,
    /// Independent replicas per run.
    pub replicas: usize,
    /// The separation runs' length, equilibration and sampling interval.
    pub time: (f64, f64, f64),
    /// The lateral equation of state's plan (its width, N factors, times and replicas).
    pub lateral: lateral_eos::Plan,
}

impl Plan {
    /// The full plan (D = 1.2, 2, 5, 20; W = 624; 2 replicas of 2 × 10⁴ after 5000; the lateral slope from five N
    /// in W = 52) or the `--quick` one (W = 156, 3000 after 1000, three N of 2000): `depths`, `width` and
    /// `replicas` replace the defaults when given.
    pub fn new(quick: bool, own: f64, depths: Vec<f64>, width: Option<f64>, replicas: Option<usize>) -> Plan {
        let mut depths = if depths.is_empty() { vec![1.2, 2.0, 5.0, 20.0] } else { depths };
        depths.sort_by(f64::total_cmp);
        depths.dedup();
        let factors: &[f64] = if quick { &[0.71, 1.0, 1.41] } else { &[0.5, 0.71, 1.0, 1.41, 2.0] };
        let mut lateral = lateral_eos::Plan::new(quick, own, factors.iter().map(|f| f * own).collect(), replicas, None);
        lateral.time = if quick { (2000.0, 500.0, 2.0) } else { (10_000.0, 2000.0, 2.0) };
        Plan {
            depths,
            plates: false,
            width: width.unwrap_or(if quick { 156.0 } else { 624.0 }),
            baseline: 0.1,
            replicas: replicas.unwrap_or(2),
            time: if quick { (3000.0, 1000.0, 2.0) } else { (20_000.0, 5000.0, 2.0) },
            lateral,
        }
    }

    /// Whether depth `d` is held between plates.
    pub fn plates_at(&self, d: f64) -> bool {
        self.plates || d < PERIODIC_FROM
    }
}

/// One depth's row.
#[derive(Clone, Debug)]
pub struct Row {
    /// D (σ).
    pub depth: f64,
    /// Between plates (else periodic).
    pub plates: bool,
    /// Spheres in the separation box.
    pub particles: usize,
    /// The scene's point at this depth.
    pub point: width::Point,
    /// The uniform bed (ε = baseline) at the same W and D.
    pub uniform: width::Point,
    /// The bed's temperature (the mean over its three axes), across replicas.
    pub temperature: Estimate,
    /// The verdict of the criterion.
    pub separates: bool,
    /// d ln P / d ln N at the scene's Nσ.
    pub log_slope: Option<Estimate>,
    /// The separation runs' course, quarter by quarter (`regions.csv`).
    pub stages: Vec<Stage>,
}

/// Quarters of the separation runs in `regions.csv`.
pub const STAGES: usize = 4;

/// One stretch of the separation runs (the samples with `from` < t ≤ `to`), across replicas: how many dense
/// regions the bed holds and its order parameter, so that the file says whether the bed has coarsened to one region
/// within the averaging window.
#[derive(Clone, Copy, Debug)]
pub struct Stage {
    /// Start of the stretch (time).
    pub from: f64,
    /// Its end.
    pub to: f64,
    /// The region detector's number of dense regions, its mean over the stretch.
    pub regions: Estimate,
    /// The order parameter's mean over the stretch.
    pub order: Estimate,
}

/// A value of the disc library's type as the sphere library's (the same serde shape: one source).
pub(super) fn in_spheres<T: serde::de::DeserializeOwned>(value: serde_json::Value) -> Result<T, RunError> {
    serde_json::from_value(value).map_err(|e| RunError::CheckFailed(e.to_string()))
}

pub(super) fn as_value(value: &impl serde::Serialize) -> Result<serde_json::Value, RunError> {
    serde_json::to_value(value).map_err(|e| RunError::CheckFailed(e.to_string()))
}

/// The scenario with depth `d` (plates or periodic per the plan).
fn with_depth(scenario: &VibratedBox, d: f64, plan: &Plan) -> VibratedBox {
    VibratedBox { depth: Some(d), depth_walls: plan.plates_at(d), ..scenario.clone() }
}

/// The job of `scenario` (a bed of spheres) with `run`, in `out/name`, seeded by its name. The base's plane is the
/// box's floor, which the scenario of spheres places itself (z = 0, facing +z): the disc base's is left out.
pub(super) fn job(scenario: &VibratedBox, run: &Run, out: &Path, name: &str) -> Result<d3::Job, RunError> {
    let mut json = as_value(scenario)?;
    if let Some(base) = json.get_mut("base").and_then(serde_json::Value::as_object_mut) {
        base.remove("point");
        base.remove("normal");
    }
    let scenario: granular3d::scenarios::VibratedBox = in_spheres(json)?;
    let run: granular3d::config::Run = in_spheres(as_value(run)?)?;
    let scene = granular3d::config::Scene::from_scenario(seed_of(name), &scenario, run, name)
        .map_err(|e| from_spheres(e.into()))?;
    Ok(d3::Job {
        scene,
        scene_path: PathBuf::from(name),
        marker: serde_json::json!({ "run": name }),
        dir: out.join(name),
        label: name.to_string(),
        checkpointing: Default::default(),
    })
}

/// Every run of one depth: the point's and the uniform bed's replicas at W, then the lateral curve's.
fn jobs_at(reference: &VibratedBox, d: f64, plan: &Plan, out: &Path) -> Result<Vec<d3::Job>, RunError> {
    let (time, equilibrate, every) = plan.time;
    let separation = box_run(time, equilibrate, every);
    let mut jobs = vec![];
    for (kind, e) in [("point", reference.epsilon), ("uniform", plan.baseline)] {
        let scenario =
            VibratedBox { epsilon: e, width: plan.width, height: None, cell_size: None, ..reference.clone() };
        for k in 0..plan.replicas {
            jobs.push(job(&with_depth(&scenario, d, plan), &separation, out, &format!("d_{d}/{kind}/r{k}"))?);
        }
    }
    jobs.extend(lateral_jobs(reference, d, plan, out, "lateral")?);
    Ok(jobs)
}

/// The lateral curve's runs at depth `d` on `reference`'s point, in `out/d_<d>/<folder>/n_<N>/r<k>`.
fn lateral_jobs(
    reference: &VibratedBox,
    d: f64,
    plan: &Plan,
    out: &Path,
    folder: &str,
) -> Result<Vec<d3::Job>, RunError> {
    let lateral = lateral_eos::lateral_run(plan.lateral.time);
    let mut jobs = vec![];
    for &n in plan.lateral.n_sigma.iter().rev() {
        let scenario = lateral_eos::at_fixed_drive(reference, n, plan.lateral.width)?;
        for k in 0..plan.lateral.replicas {
            jobs.push(job(&with_depth(&scenario, d, plan), &lateral, out, &format!("d_{d}/{folder}/n_{n}/r{k}"))?);
        }
    }
    Ok(jobs)
}

/// Runs of spheres' summaries as the disc library's.
pub(super) fn disc_summaries(runs: &[d3::Summary]) -> Result<Vec<Summary>, RunError> {
    runs.iter().map(|s| super::disc_summary(as_value(s)?).map_err(|e| RunError::CheckFailed(e.to_string()))).collect()
}

/// One depth's row from its runs (in the order [`jobs_at`] lists them).
fn row(reference: &VibratedBox, d: f64, plan: &Plan, jobs: &[d3::Job], runs: &[d3::Summary]) -> Result<Row, RunError> {
    let summaries = disc_summaries(runs)?;
    let dirs: Vec<PathBuf> = jobs.iter().map(|j| j.dir.clone()).collect();
    let r = plan.replicas;
    let (point, series) = width::point_and_series(reference.epsilon, plan.width, &summaries[..r], &dirs[..r])?;
    let uniform = width::point(plan.baseline, plan.width, &summaries[r..2 * r], &dirs[r..2 * r])?;
    let curve = lateral_eos::curve(&summaries[2 * r..], reference, &plan.lateral)?;
    Ok(Row {
        depth: d,
        plates: plan.plates_at(d),
        particles: runs[0].particles,
        separates: point.separates(&uniform),
        point,
        uniform,
        temperature: across(runs[..r].iter().map(|s| s.temperature)),
        log_slope: curve.slope,
        stages: stages_of(&series, plan.time.0),
    })
}

/// [`STAGES`] equal stretches of `time` over each run's series (NaN entries skipped), across the runs.
fn stages_of(series: &[Vec<SeriesRow>], time: f64) -> Vec<Stage> {
    let stage = |k: usize| {
        let (from, to) = (time * k as f64 / STAGES as f64, time * (k + 1) as f64 / STAGES as f64);
        let mean = |f: fn(&SeriesRow) -> f64| {
            across(series.iter().map(|rows| {
                let v: Vec<f64> =
                    rows.iter().filter(|r| r.time > from && r.time <= to).map(f).filter(|x| x.is_finite()).collect();
                v.iter().sum::<f64>() / v.len() as f64
            }))
        };
        Stage { from, to, regions: mean(|r| r.dense_regions), order: mean(|r| r.order_parameter) }
    };
    (0..STAGES).map(stage).collect()
}

/// Run (or continue: finished runs are read back) every depth of the plan and write `depth.csv`, `depth.svg` and
/// `depth.md` to `out`.
pub fn depth(reference: &VibratedBox, plan: &Plan, out: &Path, print: Print) -> Result<Vec<Row>, RunError> {
    let mut rows = vec![];
    for &d in &plan.depths {
        let jobs = jobs_at(reference, d, plan, out)?;
        print(&format!("D = {d} ({}): {} runs", if plan.plates_at(d) { "plates" } else { "periodic" }, jobs.len()));
        let runs = d3::run_jobs(&jobs).map_err(from_spheres)?;
        let row = row(reference, d, plan, &jobs, &runs)?;
        print(&describe(&row));
        rows.push(row);
    }
    write_files(&rows, plan, out)?;
    print(&format!("wrote {}/depth.csv, regions.csv, depth.svg, depth.md", out.display()));
    Ok(rows)
}

fn pm(e: &Estimate) -> String {
    format!("{:.4} ± {:.4}", e.mean, e.stderr)
}

fn describe(r: &Row) -> String {
    format!(
        "  D = {}: {} spheres, T = {}, dense fraction {} (uniform {}): {}; d ln P/d ln N = {}",
        r.depth,
        r.particles,
        pm(&r.temperature),
        pm(&r.point.dense_fraction),
        pm(&r.uniform.dense_fraction),
        if r.separates { "separates" } else { "does not separate" },
        r.log_slope.map_or("—".into(), |s| pm(&s)),
    )
}

/// The columns of `depth.csv`, in order.
pub const COLUMNS: &str = "depth,plates,particles,temperature,temperature_stderr,dense_fraction,dense_fraction_stderr,\
uniform_dense_fraction,uniform_dense_fraction_stderr,order_parameter,order_parameter_stderr,separates,log_slope,\
log_slope_stderr";

fn csv(rows: &[Row]) -> String {
    let mut s = format!("{COLUMNS}\n");
    for r in rows {
        let slope = r.log_slope.unwrap_or(Estimate { mean: f64::NAN, stderr: f64::NAN, ..Default::default() });
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.depth,
            r.plates,
            r.particles,
            r.temperature.mean,
            r.temperature.stderr,
            r.point.dense_fraction.mean,
            r.point.dense_fraction.stderr,
            r.uniform.dense_fraction.mean,
            r.uniform.dense_fraction.stderr,
            r.point.order.mean,
            r.point.order.stderr,
            r.separates,
            slope.mean,
            slope.stderr
        );
    }
    s
}

/// The columns of `regions.csv`, in order: a row per depth and stretch of the separation runs.
pub const REGION_COLUMNS: &str =
    "depth,from,to,dense_regions,dense_regions_stderr,order_parameter,order_parameter_stderr";

fn regions_csv(rows: &[Row]) -> String {
    let mut s = format!("{REGION_COLUMNS}\n");
    for r in rows {
        for g in &r.stages {
            let (n, o) = (g.regions, g.order);
            let _ = writeln!(s, "{},{},{},{},{},{},{}", r.depth, g.from, g.to, n.mean, n.stderr, o.mean, o.stderr);
        }
    }
    s
}

fn write_files(rows: &[Row], plan: &Plan, out: &Path) -> Result<(), RunError> {
    write(&out.join("depth.csv"), csv(rows).as_bytes())?;
    write(&out.join("regions.csv"), regions_csv(rows).as_bytes())?;
    let with_slope: Vec<&Row> = rows.iter().filter(|r| r.log_slope.is_some()).collect();
    let d: Vec<f64> = with_slope.iter().map(|r| r.depth).collect();
    let s: Vec<f64> = with_slope.iter().map(|r| r.log_slope.map_or(f64::NAN, |e| e.mean)).collect();
    let se: Vec<f64> = with_slope.iter().map(|r| r.log_slope.map_or(f64::NAN, |e| e.stderr)).collect();
    let zero = vec![0.0; d.len()];
    let plot = svg::line_plot(
        "Lateral slope of the bed against its depth",
        "depth D (σ)",
        "d ln P / d ln N at the scene's Nσ",
        &[Series::with_err("d ln P / d ln N", &d, &s, &se), Series::new("0 (below: laterally unstable)", &d, &zero)],
        Scale::Log,
        Scale::Linear,
    );
    write(&out.join("depth.svg"), plot.as_bytes())?;
    let (time, equilibrate, every) = plan.time;
    let mut md = format!(
        "# The bed with a depth\n\nW = {}, {} replicas of {time} time units (averages after {equilibrate}, samples \
         every {every}); the uniform bed at ε = {}; the lateral slope from N = {} in W = {}. Plates below D = {}{}.\n\n\
         | D | walls | spheres | T | dense fraction | uniform | separates | d ln P / d ln N |\n|---|---|---|---|---|---|---|---|\n",
        plan.width,
        plan.replicas,
        plan.baseline,
        plan.lateral.n_sigma.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
        plan.lateral.width,
        PERIODIC_FROM,
        if plan.plates { " (plates at every depth: --plates)" } else { ", periodic from it" },
    );
    for r in rows {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            r.depth,
            if r.plates { "plates" } else { "periodic" },
            r.particles,
            pm(&r.temperature),
            pm(&r.point.dense_fraction),
            pm(&r.uniform.dense_fraction),
            if r.separates { "yes" } else { "no" },
            r.log_slope.map_or("—".into(), |s| pm(&s)),
        );
    }
    write(&out.join("depth.md"), md.as_bytes())
}

/// One depth's spinodal: the lateral slope at each ε of the scan and ε_s where it turns negative.
#[derive(Clone, Debug)]
pub struct SpinodalRow {
    /// D (σ).
    pub depth: f64,
    /// Between plates (else periodic).
    pub plates: bool,
    /// d ln P / d ln N at each ε of the scan (None where the curve gave no slope).
    pub slopes: Vec<Option<Estimate>>,
    /// ε_s and the range where slope ± one standard error crosses zero (None: no sign change in the scan).
    pub epsilon_s: Option<(f64, f64, f64)>,
}

/// ε_s(D): at each depth of the plan, the lateral curve (the plan's N, width and times) at each ε of `epsilon`
/// on the scene's Nσ and drive reading, and the ε where d ln P / d ln N first turns negative, by the disc
/// spinodal's rule ([`lateral_eos`]'s, unchanged: linear interpolation, the range where slope ± one standard error
/// crosses). The scene's own ε shares the depth study's runs. Writes `spinodal.csv`, `spinodal_line.csv`,
/// `spinodal.md` and `spinodal.svg` to `out`.
pub fn spinodal(
    reference: &VibratedBox,
    plan: &Plan,
    epsilon: &[f64],
    out: &Path,
    print: Print,
) -> Result<Vec<SpinodalRow>, RunError> {
    let mut rows = vec![];
    let mut csv = String::from("depth,plates,epsilon,log_slope,log_slope_stderr\n");
    for &d in &plan.depths {
        let mut jobs = vec![];
        let mut cases = vec![];
        for &eps in epsilon {
            let point = VibratedBox { epsilon: eps, ..reference.clone() };
            if point.derive().is_err() {
                continue;
            }
            let folder = if eps == reference.epsilon { "lateral".to_string() } else { format!("lateral_eps_{eps}") };
            jobs.extend(lateral_jobs(&point, d, plan, out, &folder)?);
            cases.push((eps, point));
        }
        print(&format!("D = {d}: the lateral slope at ε = {epsilon:?}, {} runs", jobs.len()));
        let runs = disc_summaries(&d3::run_jobs(&jobs).map_err(from_spheres)?)?;
        let per = plan.lateral.n_sigma.len() * plan.lateral.replicas;
        let mut slopes = vec![None; epsilon.len()];
        for (k, (eps, point)) in cases.iter().enumerate() {
            let slope = lateral_eos::curve(&runs[k * per..(k + 1) * per], point, &plan.lateral)?.slope;
            let (m, se) = slope.map_or((f64::NAN, f64::NAN), |e| (e.mean, e.stderr));
            let _ = writeln!(csv, "{d},{},{eps},{m},{se}", plan.plates_at(d));
            slopes[epsilon.iter().position(|e| e == eps).unwrap_or(0)] = slope;
        }
        let row = SpinodalRow {
            depth: d,
            plates: plan.plates_at(d),
            epsilon_s: lateral_eos::epsilon_s(epsilon, &slopes),
            slopes,
        };
        print(&format!("  D = {d}: ε_s = {}", epsilon_s_text(&row)));
        rows.push(row);
    }
    write(&out.join("spinodal.csv"), csv.as_bytes())?;
    write_spinodal(&rows, plan, epsilon, out)?;
    print(&format!("wrote {}/spinodal.csv, spinodal_line.csv, spinodal.md, spinodal.svg", out.display()));
    Ok(rows)
}

fn epsilon_s_text(r: &SpinodalRow) -> String {
    r.epsilon_s.map_or("— (no sign change in the scan)".into(), |(m, lo, hi)| format!("{m:.3} ({lo:.3}–{hi:.3})"))
}

fn write_spinodal(rows: &[SpinodalRow], plan: &Plan, epsilon: &[f64], out: &Path) -> Result<(), RunError> {
    let mut line = String::from("depth,plates,epsilon_s,epsilon_s_low,epsilon_s_high\n");
    let mut md = format!(
        "# The lateral spinodal against the depth\n\nd ln P / d ln N from N = {} in W = {}, {} replicas of {} time \
         units (averages after {}); ε_s where it first turns negative as ε grows (the range: slope ± one standard \
         error).\n\n| D | walls | {} | ε_s |\n|---|---|{}---|\n",
        plan.lateral.n_sigma.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
        plan.lateral.width,
        plan.lateral.replicas,
        plan.lateral.time.0,
        plan.lateral.time.1,
        epsilon.iter().map(|e| format!("ε = {e}")).collect::<Vec<_>>().join(" | "),
        "---|".repeat(epsilon.len()),
    );
    let mut series = vec![];
    for r in rows {
        let (m, lo, hi) = r.epsilon_s.unwrap_or((f64::NAN, f64::NAN, f64::NAN));
        let _ = writeln!(line, "{},{},{m},{lo},{hi}", r.depth, r.plates);
        let cells: Vec<String> = r.slopes.iter().map(|s| s.map_or("—".into(), |s| pm(&s))).collect();
        let walls = if r.plates { "plates" } else { "periodic" };
        let _ = writeln!(md, "| {} | {walls} | {} | {} |", r.depth, cells.join(" | "), epsilon_s_text(r));
        let (x, y): (Vec<f64>, Vec<Estimate>) =
            epsilon.iter().zip(&r.slopes).filter_map(|(e, s)| s.map(|s| (*e, s))).unzip();
        series.push((format!("D = {}", r.depth), x, y));
    }
    write(&out.join("spinodal_line.csv"), line.as_bytes())?;
    write(&out.join("spinodal.md"), md.as_bytes())?;
    let data: Vec<(String, Vec<f64>, [Vec<f64>; 2])> = series
        .into_iter()
        .map(|(n, x, y)| (n, x, [y.iter().map(|e| e.mean).collect(), y.iter().map(|e| e.stderr).collect()]))
        .collect();
    let plot: Vec<Series> = data.iter().map(|(n, x, [y, e])| Series::with_err(n, x, y, e)).collect();
    let svg = svg::line_plot(
        "Lateral slope against ε at each depth",
        "ε",
        "d ln P / d ln N",
        &plot,
        Scale::Linear,
        Scale::Linear,
    );
    write(&out.join("spinodal.svg"), svg.as_bytes())
}

/// One depth's row of the phase diagram: the separation verdict at each ε of the scan against the uniform bed.
#[derive(Clone, Debug)]
pub struct PhaseRow {
    /// D (σ).
    pub depth: f64,
    /// Between plates (else periodic).
    pub plates: bool,
    /// The uniform bed (ε = the plan's baseline) at the same W and D.
    pub uniform: width::Point,
    /// The point at each ε of the scan.
    pub points: Vec<width::Point>,
}

/// The phase diagram's row per depth: at each depth of the plan and each ε of `epsilon`, the separation runs at
/// the plan's W (the scene's own ε and the uniform bed share the depth study's runs) and the disc studies'
/// verdict, unchanged ([`width::Point::separates`]). Writes `phase.csv` and `phase.md` to `out`.
pub fn phase(
    reference: &VibratedBox,
    plan: &Plan,
    epsilon: &[f64],
    out: &Path,
    print: Print,
) -> Result<Vec<PhaseRow>, RunError> {
    let (time, equilibrate, every) = plan.time;
    let separation = box_run(time, equilibrate, every);
    let r = plan.replicas;
    let mut rows = vec![];
    for &d in &plan.depths {
        let mut jobs = vec![];
        let cases = std::iter::once((plan.baseline, "uniform".to_string())).chain(
            epsilon
                .iter()
                .map(|&e| (e, if e == reference.epsilon { "point".to_string() } else { format!("point_eps_{e}") })),
        );
        for (e, folder) in cases {
            let scenario =
                VibratedBox { epsilon: e, width: plan.width, height: None, cell_size: None, ..reference.clone() };
            for k in 0..r {
                jobs.push(job(&with_depth(&scenario, d, plan), &separation, out, &format!("d_{d}/{folder}/r{k}"))?);
            }
        }
        print(&format!("D = {d}: the separation runs at ε = {epsilon:?}, W = {}: {} runs", plan.width, jobs.len()));
        let runs = disc_summaries(&d3::run_jobs(&jobs).map_err(from_spheres)?)?;
        let dirs: Vec<PathBuf> = jobs.iter().map(|j| j.dir.clone()).collect();
        let uniform = width::point(plan.baseline, plan.width, &runs[..r], &dirs[..r])?;
        let points = epsilon
            .iter()
            .enumerate()
            .map(|(i, &e)| {
                width::point(e, plan.width, &runs[(i + 1) * r..(i + 2) * r], &dirs[(i + 1) * r..(i + 2) * r])
            })
            .collect::<Result<Vec<_>, _>>()?;
        let row = PhaseRow { depth: d, plates: plan.plates_at(d), uniform, points };
        let verdicts: Vec<String> = row
            .points
            .iter()
            .map(|p| format!("ε = {}: {}", p.epsilon, if p.separates(&row.uniform) { "yes" } else { "no" }))
            .collect();
        print(&format!("  D = {d}: separates at {}", verdicts.join(", ")));
        rows.push(row);
    }
    write_phase(&rows, plan, epsilon, out)?;
    print(&format!("wrote {}/phase.csv, phase.md", out.display()));
    Ok(rows)
}

fn write_phase(rows: &[PhaseRow], plan: &Plan, epsilon: &[f64], out: &Path) -> Result<(), RunError> {
    let mut csv = String::from(
        "depth,plates,epsilon,dense_fraction,dense_fraction_stderr,uniform_dense_fraction,\
         uniform_dense_fraction_stderr,separates\n",
    );
    let (time, equilibrate, _) = plan.time;
    let mut md = format!(
        "# The separation verdict against ε and the depth\n\nW = {}, {} replicas of {time} time units (averages \
         after {equilibrate}); per cell the dense fraction and the verdict against the uniform bed (ε = {}).\n\n\
         | D | walls | uniform | {} |\n|---|---|---|{}\n",
        plan.width,
        plan.replicas,
        plan.baseline,
        epsilon.iter().map(|e| format!("ε = {e}")).collect::<Vec<_>>().join(" | "),
        "---|".repeat(epsilon.len()),
    );
    for row in rows {
        let mut cells = vec![];
        for p in &row.points {
            let s = p.separates(&row.uniform);
            let (u, f) = (&row.uniform.dense_fraction, &p.dense_fraction);
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{s}",
                row.depth, row.plates, p.epsilon, f.mean, f.stderr, u.mean, u.stderr
            );
            cells.push(format!("{} {}", pm(f), if s { "yes" } else { "no" }));
        }
        let walls = if row.plates { "plates" } else { "periodic" };
        let _ =
            writeln!(md, "| {} | {walls} | {} | {} |", row.depth, pm(&row.uniform.dense_fraction), cells.join(" | "));
    }
    write(&out.join("phase.csv"), csv.as_bytes())?;
    write(&out.join("phase.md"), md.as_bytes())
}

/// A scan's ε: each a point the scene's mapping can drive (refused naming `flag` otherwise), sorted, at least
/// `least` of them.
pub fn epsilon_scan(
    reference: &VibratedBox,
    flag: &str,
    mut epsilon: Vec<f64>,
    least: usize,
) -> Result<Vec<f64>, RunError> {
    for e in &epsilon {
        check_positive(flag, *e)?;
        let mut point = reference.clone();
        point.epsilon = *e;
        if let Err(ConfigError::Invalid { allowed, .. }) = point.derive() {
            return Err(ConfigError::invalid(flag, e, allowed).into());
        }
    }
    epsilon.sort_by(f64::total_cmp);
    epsilon.dedup();
    if epsilon.len() < least {
        return Err(ConfigError::invalid(flag, epsilon.len(), format!("at least {least} values of ε")).into());
    }
    Ok(epsilon)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(time: f64, regions: f64, order: f64) -> SeriesRow {
        let nan = f64::NAN;
        SeriesRow {
            time,
            order_parameter: order,
            dense_regions: regions,
            region_width: nan,
            dense_level: nan,
            dilute_level: nan,
            interface: nan,
            first_mode: nan,
            horizontal_temperature: nan,
        }
    }

    #[test]
    fn the_stages_are_quarters_of_the_run_averaged_per_run_then_across_runs() {
        // Two runs sampled at t = 0, 1, …, 8: the first holds two regions until t = 2, the second three until
        // t = 4 (a NaN order parameter at t = 3 is skipped), both one after.
        let run = |until: f64, n: f64| -> Vec<SeriesRow> {
            (0..=8)
                .map(|t| t as f64)
                .map(|t| sample(t, if t <= until { n } else { 1.0 }, if t == 3.0 { f64::NAN } else { t }))
                .collect()
        };
        let stages = stages_of(&[run(2.0, 2.0), run(4.0, 3.0)], 8.0);
        let bounds: Vec<(f64, f64)> = stages.iter().map(|g| (g.from, g.to)).collect();
        assert_eq!(bounds, [(0.0, 2.0), (2.0, 4.0), (4.0, 6.0), (6.0, 8.0)]);
        // (0, 2]: t = 1, 2: run 1 holds 2, run 2 holds 3; the mean across runs is 2.5, its standard error 0.5.
        assert_eq!((stages[0].regions.mean, stages[0].regions.stderr), (2.5, 0.5));
        // (2, 4]: run 1 holds 1, run 2 holds 3.
        assert_eq!(stages[1].regions.mean, 2.0);
        assert_eq!((stages[2].regions.mean, stages[3].regions.mean), (1.0, 1.0));
        // The order parameter over (2, 4] is t = 4 alone in both runs (t = 3 is NaN); over (0, 2] the mean of 1, 2.
        assert_eq!((stages[0].order.mean, stages[1].order.mean), (1.5, 4.0));
    }
}
