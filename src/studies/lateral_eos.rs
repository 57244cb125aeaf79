//! `granular lateral-eos`: the bed's lateral equation of state P(N) at a fixed drive. For a `vibrated_box` scene,
//! the restitution e and the base's drive (a, ω, or the thermal base's T_w: every key the base model derives)
//! stay those of the scene's own point while the discs per unit width N vary, in a box too narrow to separate
//! (W = 52 unless given). P is the column's integrated lateral pressure ∫ p_xx dy, measured exactly as the side
//! walls' x-impulse per unit time (the `lateral_pressure` observer). A uniform column with dP/dN < 0 is
//! mechanically unstable to lateral exchange — the van der Waals-like mechanism of Argentina, Clerc & Soto
//! (PRL 89, 044301, 2002) — so the sign of d ln P / d ln N decides where the uniform bed can separate.
//!
//! At N' = r N the scenario's dimensionless groups are rescaled so that every engine parameter but the disc
//! count stays the same: ε' = r ε keeps e (ε/Nσ fixed), ν°' = r² ν° puts T_ref' = T_ref / r at the bed's expected
//! temperature (dilute balance at a fixed drive, T ∝ 1/N), and (g/√T)/ω' = √r (g/√T)/ω keeps ω; U₀ = √(ε T_ref)
//! is then unchanged, and the base table carries the reference drive's values explicitly.

use super::{Print, seed_of};
use granular::config::{ObserverSpec, Run, Scene, read_scenario};
use granular::driver::{Job, RunError, Summary, run_jobs, write};
use granular::observe::lateral::LateralSummary;
use granular::output::svg::{self, Scale, Series};
use granular::scenarios::VibratedBox;
use granular::stats::level_crossing;
use granular::stats::{Estimate, across, combine, local_log_slope, pooled};
use granular::types::ConfigError;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The runs: which N, how many replicas, how long.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Discs per unit width (Nσ) of the points, ascending; the scene's own is always among them.
    pub n_sigma: Vec<f64>,
    /// Independent replicas per point.
    pub replicas: usize,
    /// Box width.
    pub width: f64,
    /// Run length, equilibration and sampling interval.
    pub time: (f64, f64, f64),
    /// Half-width in ln N of the window the local log-slope is fitted over.
    pub window: f64,
}

impl Plan {
    /// The full or `--quick` plan around the scene's `own` Nσ; `n_sigma`, `replicas` and `width` replace the
    /// defaults when given.
    pub fn new(quick: bool, own: f64, n_sigma: Vec<f64>, replicas: Option<usize>, width: Option<f64>) -> Plan {
        let factors: &[f64] =
            if quick { &[0.5, 1.0, 2.0] } else { &[0.25, 0.5, 0.71, 1.0, 1.41, 2.0, 2.83, 4.0, 5.66, 8.0] };
        let mut n: Vec<f64> = if n_sigma.is_empty() { factors.iter().map(|f| f * own).collect() } else { n_sigma };
        if !n.contains(&own) {
            n.push(own);
        }
        n.sort_by(f64::total_cmp);
        n.dedup();
        Plan {
            n_sigma: n,
            replicas: replicas.unwrap_or(if quick { 2 } else { 4 }),
            width: width.unwrap_or(52.0),
            time: if quick { (3000.0, 500.0, 2.0) } else { (20_000.0, 2000.0, 2.0) },
            window: if quick { 0.75 } else { 0.4 },
        }
    }
}

/// One point of the curve, over its replicas.
#[derive(Clone, Debug)]
pub struct Point {
    /// Discs per unit width.
    pub n_sigma: f64,
    /// P: mean over replicas ± the larger of the error across them and their combined block errors
    /// ([`pooled`]); this is the error every slope and fit of the curve uses.
    pub pressure: Estimate,
    /// P's error from the replicas' own block errors (√Σσ²/n) alone.
    pub pressure_block: Estimate,
    /// P's error from the spread across replicas alone.
    pub pressure_spread: Estimate,
    /// The kinetic part Σ m v_x²/(W − σ), across replicas.
    pub kinetic: Estimate,
    /// The bed's temperature, across replicas.
    pub temperature: Estimate,
    /// d ln P / d ln N here (local quadratic fit over the plan's window), if enough points are near.
    pub log_slope: Option<Estimate>,
}

/// The curve and the slope at the scene's own point.
#[derive(Clone, Debug)]
pub struct LateralEos {
    /// The points, by N.
    pub points: Vec<Point>,
    /// The scene's own Nσ.
    pub own: f64,
    /// d ln P / d ln N there.
    pub slope: Option<Estimate>,
}

/// The scene's `[scenario]` as a [`VibratedBox`] (after `--set` overrides), or an error naming what is wrong.
pub fn scenario_of(path: &Path, set: &[String]) -> Result<VibratedBox, ConfigError> {
    read_scenario(path, set, "vibrated_box")
}

/// The scenario at `n_sigma` discs per unit width with the reference's e and drive (see the module
/// documentation), in a box of `width`.
pub fn at_fixed_drive(reference: &VibratedBox, n_sigma: f64, width: f64) -> Result<VibratedBox, ConfigError> {
    let base = reference.driven_base()?;
    let r = n_sigma / reference.n_sigma;
    Ok(VibratedBox {
        n_sigma,
        epsilon: reference.epsilon * r,
        nu0: reference.nu0 * r * r,
        frequency_ratio: reference.frequency_ratio * r.sqrt(),
        width,
        base,
        height: None,
        cell_size: None,
        ..reference.clone()
    })
}

/// A curve's run: `time` (length, equilibration, sampling interval) with the `lateral_pressure` observer.
pub(super) fn lateral_run((time, equilibrate, every): (f64, f64, f64)) -> Run {
    Run {
        time: Some(time),
        equilibrate,
        sample_every: Some(every),
        observables: vec![ObserverSpec::Name("lateral_pressure".into())],
        ..Run::default()
    }
}

/// The runs of one curve: every N of the plan (largest first, so the longest runs start first), each replica
/// in `out/<prefix>n_<N>/r<k>`, seeded by that relative name.
fn jobs(reference: &VibratedBox, plan: &Plan, out: &Path, prefix: &str) -> Result<Vec<Job>, RunError> {
    let mut jobs = vec![];
    for &n in plan.n_sigma.iter().rev() {
        let scenario = at_fixed_drive(reference, n, plan.width)?;
        for k in 0..plan.replicas {
            let name = format!("{prefix}n_{n}/r{k}");
            let dir = out.join(&name);
            let run = lateral_run(plan.time);
            jobs.push(Job {
                scene: Scene::from_scenario(seed_of(&name), &scenario, run, &name)?,
                scene_path: PathBuf::from(&name),
                marker: serde_json::json!({ "n_sigma": n, "replica": k }),
                label: dir.display().to_string(),
                dir,
                checkpointing: Default::default(),
            });
        }
    }
    Ok(jobs)
}

/// The curve from its runs' summaries (in the order [`jobs`] lists them), with the log-slope at every point.
pub(super) fn curve(summaries: &[Summary], reference: &VibratedBox, plan: &Plan) -> Result<LateralEos, RunError> {
    let mut points = vec![];
    for (k, &n) in plan.n_sigma.iter().rev().enumerate() {
        let runs = &summaries[k * plan.replicas..(k + 1) * plan.replicas];
        let lateral: Vec<LateralSummary> = runs
            .iter()
            .map(|s| s.entry::<LateralSummary>())
            .collect::<Option<_>>()
            .ok_or_else(|| RunError::CheckFailed(format!("n_{n}: a run has no lateral_pressure entry")))?;
        let pressure: Vec<Estimate> = lateral.iter().map(|l| l.pressure).collect();
        if lateral.iter().any(|l| l.walls != 2) {
            return Err(RunError::CheckFailed(format!("n_{n}: the box needs one wall facing +x and one facing −x")));
        }
        points.push(Point {
            n_sigma: n,
            pressure: pooled(&pressure),
            pressure_block: combine(&pressure),
            pressure_spread: across(pressure.iter().map(|p| p.mean)),
            kinetic: across(lateral.iter().map(|l| l.kinetic.mean)),
            temperature: across(runs.iter().map(|s| s.temperature)),
            log_slope: None,
        });
    }
    points.reverse();
    let x: Vec<f64> = points.iter().map(|p| p.n_sigma).collect();
    let y: Vec<f64> = points.iter().map(|p| p.pressure.mean).collect();
    let e: Vec<f64> = points.iter().map(|p| p.pressure.stderr).collect();
    for p in &mut points {
        p.log_slope = local_log_slope(&x, &y, &e, p.n_sigma, plan.window);
    }
    let own = reference.n_sigma;
    let slope = points.iter().find(|p| p.n_sigma == own).and_then(|p| p.log_slope);
    Ok(LateralEos { points, own, slope })
}

fn describe(reference: &VibratedBox) -> Result<String, ConfigError> {
    let d = reference.derive()?;
    Ok(format!(
        "e = {:.6}, aω = {:.6}, ω = {:.6} ({} reading, {} base)",
        d.restitution,
        d.wall_speed,
        d.omega,
        d.reading.name(),
        reference.base.typetag_name(),
    ))
}

/// Run (or continue) every point of the scene's curve and write `lateral_eos.csv`, `lateral_eos.svg` and
/// `lateral_eos.md` to `out`.
pub fn lateral_eos(
    scene: &Path,
    set: &[String],
    plan: &Plan,
    out: &Path,
    print: Print,
) -> Result<LateralEos, RunError> {
    let reference = scenario_of(scene, set)?;
    print(&format!("lateral EOS of {}:", scene.display()));
    curve_of(&reference, plan, out, print)
}

/// [`lateral_eos`] of a scenario value (as `reproduce` runs it at the paper's point).
pub fn curve_of(reference: &VibratedBox, plan: &Plan, out: &Path, print: Print) -> Result<LateralEos, RunError> {
    let jobs = jobs(reference, plan, out, "")?;
    print(&format!(
        "lateral EOS at {} at Nσ = {}, W = {}; {} runs",
        describe(reference)?,
        plan.n_sigma.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
        plan.width,
        jobs.len()
    ));
    let result = curve(&run_jobs(&jobs)?, reference, plan)?;
    write_files(&result, plan, out)?;
    for line in table(&result).lines() {
        print(line);
    }
    print(&format!("wrote {}/lateral_eos.csv, lateral_eos.svg, lateral_eos.md", out.display()));
    Ok(result)
}

/// The columns of `lateral_eos.csv`, in order.
pub const COLUMNS: &str = "n_sigma,pressure,pressure_stderr,temperature,temperature_stderr,pressure_block_stderr,\
kinetic,kinetic_stderr,collisional,log_slope,log_slope_stderr,replicas,pressure_spread_stderr";

fn csv(r: &LateralEos) -> String {
    let mut s = format!("{COLUMNS}\n");
    for p in &r.points {
        let (ls, le) = p.log_slope.map_or((f64::NAN, f64::NAN), |e| (e.mean, e.stderr));
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{ls},{le},{},{}",
            p.n_sigma,
            p.pressure.mean,
            p.pressure.stderr,
            p.temperature.mean,
            p.temperature.stderr,
            p.pressure_block.stderr,
            p.kinetic.mean,
            p.kinetic.stderr,
            p.pressure.mean - p.kinetic.mean,
            p.pressure.samples,
            p.pressure_spread.stderr,
        );
    }
    s
}

fn table(r: &LateralEos) -> String {
    let mut s = String::from("| Nσ | P | P/(N T) | T | d ln P/d ln N |\n|---|---|---|---|---|\n");
    let pm = |e: &Estimate| format!("{:.4} ± {:.4}", e.mean, e.stderr);
    for p in &r.points {
        let nt = p.n_sigma * p.temperature.mean;
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} | {} | {} |",
            p.n_sigma,
            pm(&p.pressure),
            p.pressure.mean / nt,
            pm(&p.temperature),
            p.log_slope.as_ref().map_or("—".into(), pm)
        );
    }
    let _ = write!(
        s,
        "\nAt the scene's Nσ = {}: d ln P / d ln N = {} ({}).",
        r.own,
        r.slope.as_ref().map_or("— (too few points near it)".into(), pm),
        match r.slope {
            Some(e) if e.mean + 2.0 * e.stderr < 0.0 =>
                "negative by more than 2 standard errors: the uniform bed is laterally unstable",
            Some(e) if e.mean - 2.0 * e.stderr > 0.0 =>
                "positive by more than 2 standard errors: the uniform bed is laterally stable",
            _ => "not distinguishable from zero at 2 standard errors",
        }
    );
    s
}

fn write_files(r: &LateralEos, plan: &Plan, out: &Path) -> Result<(), RunError> {
    write(&out.join("lateral_eos.csv"), csv(r).as_bytes())?;
    let n: Vec<f64> = r.points.iter().map(|p| p.n_sigma).collect();
    let p: Vec<f64> = r.points.iter().map(|p| p.pressure.mean).collect();
    let pe: Vec<f64> = r.points.iter().map(|p| p.pressure.stderr).collect();
    let nt: Vec<f64> = r.points.iter().map(|p| p.n_sigma * p.temperature.mean).collect();
    let plot = svg::line_plot(
        &format!("Lateral equation of state at fixed drive, W = {}", plan.width),
        "N (discs per unit width)",
        "integrated lateral pressure P",
        &[
            Series::with_err("P (side walls' x-impulse per unit time)", &n, &p, &pe),
            Series::new("N T (ideal gas)", &n, &nt),
        ],
        Scale::Log,
        Scale::Log,
    );
    write(&out.join("lateral_eos.svg"), plot.as_bytes())?;
    let (time, equilibrate, every) = plan.time;
    let md = format!(
        "# Lateral equation of state\n\n{} replicas per point, W = {}, {time} time units each, averages after \
         {equilibrate}, samples every {every}; P's error is the larger of the replicas' spread and their combined \
         block errors (`pressure_spread_stderr`, `pressure_block_stderr` in the CSV); the log-slope is a weighted \
         quadratic fit of ln P against ln N over ±{} in ln N.\n\n{}\n",
        plan.replicas,
        plan.width,
        plan.window,
        table(r)
    );
    write(&out.join("lateral_eos.md"), md.as_bytes())?;
    Ok(())
}

/// The spinodal scan: at every (Nσ, ε) of the grid, the log-slope of P(N) at the point itself (its own e and
/// drive, N = Nσ × 0.71, 1, 1.41), and per Nσ the ε_s where the slope first turns negative as ε grows.
#[derive(Clone, Debug)]
pub struct SpinodalPlan {
    /// Nσ of the scan.
    pub n_sigma: Vec<f64>,
    /// ε of the scan, ascending.
    pub epsilon: Vec<f64>,
    /// The curve's plan at each point (its `n_sigma` is replaced by the point's three).
    pub curve: Plan,
}

impl SpinodalPlan {
    /// The default grid (Nσ = 1 … 4, ε = 0.1 … 1.0; with `quick` Nσ = 1, 2 and ε = 0.25, 0.5, 0.75, 1), with
    /// `n_sigma` and `epsilon` replacing it when given.
    pub fn new(quick: bool, n_sigma: Vec<f64>, epsilon: Vec<f64>, replicas: Option<usize>, width: Option<f64>) -> Self {
        let mut curve = Plan::new(quick, 1.0, vec![1.0], replicas, width);
        curve.time = if quick { (3000.0, 500.0, 2.0) } else { (10_000.0, 1000.0, 2.0) };
        curve.window = 0.4;
        let or = |v: Vec<f64>, d: &[f64]| if v.is_empty() { d.to_vec() } else { v };
        let mut epsilon =
            or(epsilon, if quick { &[0.25, 0.5, 0.75, 1.0] } else { &[0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.75, 1.0] });
        epsilon.sort_by(f64::total_cmp);
        SpinodalPlan { n_sigma: or(n_sigma, if quick { &[1.0, 2.0] } else { &[1.0, 2.0, 3.0, 4.0] }), epsilon, curve }
    }
}

/// One Nσ of the spinodal line.
#[derive(Clone, Debug)]
pub struct SpinodalPoint {
    /// Nσ.
    pub n_sigma: f64,
    /// The log-slope at each ε of the plan (None where the point has no e).
    pub slopes: Vec<Option<Estimate>>,
    /// ε_s: where the slope first crosses zero going down, and the range where slope ± one standard error does.
    pub epsilon_s: Option<(f64, f64, f64)>,
}

/// Run (or continue) the scan of `plan` on the scene's reading and base; write `spinodal.csv`,
/// `spinodal_line.csv` and `spinodal.svg` (with a phase diagram's `transition.csv` drawn beside it when given).
pub fn spinodal(
    scene: &Path,
    set: &[String],
    plan: &SpinodalPlan,
    transition: Option<&Path>,
    out: &Path,
    print: Print,
) -> Result<Vec<SpinodalPoint>, RunError> {
    let base = scenario_of(scene, set)?;
    let mut cases = vec![];
    let mut all = vec![];
    for &n in &plan.n_sigma {
        for &eps in &plan.epsilon {
            let reference = VibratedBox { n_sigma: n, epsilon: eps, ..base.clone() };
            if reference.derive().is_err() {
                continue;
            }
            let curve = Plan { n_sigma: vec![0.71 * n, n, 1.41 * n], ..plan.curve.clone() };
            all.extend(jobs(&reference, &curve, out, &format!("eps_{eps}_n_{n}/"))?);
            cases.push((reference, curve));
        }
    }
    print(&format!(
        "spinodal scan of {} ({}): Nσ = {:?}, ε = {:?}; {} runs",
        scene.display(),
        describe(&base)?,
        plan.n_sigma,
        plan.epsilon,
        all.len()
    ));
    let summaries = run_jobs(&all)?;
    let per = 3 * plan.curve.replicas;
    let mut csv =
        String::from("n_sigma,epsilon,restitution,log_slope,log_slope_stderr,pressure,pressure_stderr,temperature\n");
    let mut slope_of = std::collections::BTreeMap::new();
    for (k, (reference, curve)) in cases.iter().enumerate() {
        let (n, eps) = (reference.n_sigma, reference.epsilon);
        let c = self::curve(&summaries[k * per..(k + 1) * per], reference, curve)?;
        let own = c.points.iter().find(|p| p.n_sigma == n).expect("the point's own N is on its curve");
        let (s, se) = c.slope.map_or((f64::NAN, f64::NAN), |e| (e.mean, e.stderr));
        let e = reference.derive()?.restitution;
        let (p, pe, t) = (own.pressure.mean, own.pressure.stderr, own.temperature.mean);
        let _ = writeln!(csv, "{n},{eps},{e},{s},{se},{p},{pe},{t}");
        slope_of.insert((n.to_bits(), eps.to_bits()), c.slope);
    }
    write(&out.join("spinodal.csv"), csv.as_bytes())?;
    let line: Vec<SpinodalPoint> = plan
        .n_sigma
        .iter()
        .map(|&n| {
            let slopes = plan.epsilon.iter().map(|e| slope_of.get(&(n.to_bits(), e.to_bits())).copied().flatten());
            spinodal_point(n, &plan.epsilon, slopes.collect())
        })
        .collect();
    for p in &line {
        print(&describe_point(p, &plan.epsilon));
    }
    let measured = match transition {
        Some(path) => read_transition(path)?,
        None => vec![],
    };
    write_line(&line, &measured, out)?;
    print(&format!("wrote {}/spinodal.csv, spinodal_line.csv, spinodal.svg", out.display()));
    Ok(line)
}

/// ε_s at one Nσ from the slopes at each ε: where the slope first crosses zero going down, and the range where
/// slope ± one standard error does.
fn spinodal_point(n_sigma: f64, epsilon: &[f64], slopes: Vec<Option<Estimate>>) -> SpinodalPoint {
    let epsilon_s = epsilon_s(epsilon, &slopes);
    SpinodalPoint { n_sigma, slopes, epsilon_s }
}

/// ε_s from the slopes at each ε (None where a point has none): where the slope first crosses zero going down,
/// and the range where slope ± one standard error does.
pub(super) fn epsilon_s(epsilon: &[f64], slopes: &[Option<Estimate>]) -> Option<(f64, f64, f64)> {
    let (x, y): (Vec<f64>, Vec<Estimate>) = epsilon.iter().zip(slopes).filter_map(|(e, s)| s.map(|s| (*e, s))).unzip();
    let at = |shift: f64| {
        let v: Vec<f64> = y.iter().map(|s| s.mean + shift * s.stderr).collect();
        level_crossing(&x, &v, 0.0, false)
    };
    at(0.0).map(|mid| {
        let (a, b) = (at(-1.0).unwrap_or(mid), at(1.0).unwrap_or(mid));
        (mid, a.min(b), a.max(b))
    })
}

fn describe_point(p: &SpinodalPoint, epsilon: &[f64]) -> String {
    let slopes: Vec<String> = epsilon
        .iter()
        .zip(&p.slopes)
        .map(|(e, s)| s.map_or(format!("{e}: —"), |s| format!("{e}: {:.3} ± {:.3}", s.mean, s.stderr)))
        .collect();
    let at = p
        .epsilon_s
        .map_or("— (no sign change in the scan)".into(), |(m, lo, hi)| format!("{m:.3} ({lo:.3}–{hi:.3})"));
    format!("Nσ = {}: d ln P/d ln N by ε: {}; ε_s = {at}", p.n_sigma, slopes.join(", "))
}

/// `spinodal_line.csv` and `spinodal.svg`: ε_s(Nσ) with its range, beside the measured (Nσ, ε_c, stderr) points.
fn write_line(line: &[SpinodalPoint], measured: &[(f64, f64, f64)], out: &Path) -> Result<(), RunError> {
    let mut csv = String::from("n_sigma,epsilon_s,epsilon_s_low,epsilon_s_high\n");
    let (mut sx, mut sy, mut se) = (vec![], vec![], vec![]);
    for p in line {
        let (m, lo, hi) = p.epsilon_s.unwrap_or((f64::NAN, f64::NAN, f64::NAN));
        let _ = writeln!(csv, "{},{m},{lo},{hi}", p.n_sigma);
        if p.epsilon_s.is_some() {
            sx.push(p.n_sigma);
            sy.push(m);
            se.push(0.5 * (hi - lo));
        }
    }
    write(&out.join("spinodal_line.csv"), csv.as_bytes())?;
    let mx: Vec<f64> = measured.iter().map(|m| m.0).collect();
    let my: Vec<f64> = measured.iter().map(|m| m.1).collect();
    let me: Vec<f64> = measured.iter().map(|m| m.2).collect();
    let mut series = vec![Series::with_err("ε_s: d ln P/d ln N = 0 (lateral spinodal, W = 52)", &sx, &sy, &se)];
    if !measured.is_empty() {
        series.push(Series::with_err("ε_c: measured transition (phase diagram)", &mx, &my, &me));
    }
    let plot = svg::line_plot(
        "Lateral-pressure spinodal against the measured transition",
        "Nσ",
        "ε",
        &series,
        Scale::Linear,
        Scale::Linear,
    );
    write(&out.join("spinodal.svg"), plot.as_bytes())
}

/// One row of a `spinodal_line.csv`: (Nσ, ε_s, low, high), the range where slope ± one standard error crosses 0.
pub type SpinodalRow = (f64, f64, f64, f64);

/// The points of a `spinodal_line.csv` (`n_sigma,epsilon_s,epsilon_s_low,epsilon_s_high`) that have an ε_s;
/// `key` names the option that gave the file in an error.
pub fn read_spinodal_line(path: &Path, key: &str) -> Result<Vec<SpinodalRow>, RunError> {
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io { path: path.to_path_buf(), source })?;
    let bad = || ConfigError::invalid(key, path.display(), "a spinodal_line.csv of `lateral-eos --spinodal`");
    if text.lines().next() != Some("n_sigma,epsilon_s,epsilon_s_low,epsilon_s_high") {
        return Err(bad().into());
    }
    let mut out = vec![];
    for line in text.lines().skip(1).filter(|l| !l.is_empty()) {
        let v = line.split(',').map(|x| x.parse::<f64>()).collect::<Result<Vec<f64>, _>>().map_err(|_| bad())?;
        if v.len() != 4 {
            return Err(bad().into());
        }
        if v[1].is_finite() {
            out.push((v[0], v[1], v[2], v[3]));
        }
    }
    Ok(out)
}

/// The first series of a phase diagram's `transition.csv` (`series,Nσ,ε_c,stderr`) as (Nσ, ε_c, stderr).
pub fn read_transition(path: &Path) -> Result<Vec<(f64, f64, f64)>, RunError> {
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io { path: path.to_path_buf(), source })?;
    let rows: Vec<Vec<&str>> = text.lines().skip(1).map(|l| l.split(',').collect()).collect();
    let first = rows.first().map(|r| r[0]).unwrap_or_default();
    rows.iter()
        .filter(|r| r.len() == 4 && r[0] == first)
        .map(|r| {
            let num = |v: &str| {
                v.parse::<f64>().map_err(|_| {
                    ConfigError::invalid("--transition", path.display(), "a transition.csv of phase-diagram")
                })
            };
            Ok((num(r[1])?, num(r[2])?, num(r[3])?))
        })
        .collect()
}
