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
use crate::boundary::base_model;
use crate::config::{ConfigError, ObserverSpec, Run, Scene, apply_override};
use crate::driver::{Job, RunError, run_jobs, write};
use crate::observe::lateral::LateralSummary;
use crate::output::svg::{self, Scale, Series};
use crate::scenarios::VibratedBox;
use crate::stats::{Estimate, across, combine, local_log_slope};
use serde::Deserialize;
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
    /// P: mean over replicas ± the standard error across them.
    pub pressure: Estimate,
    /// P's error from the replicas' own block errors (√Σσ²/n), beside the one across replicas.
    pub pressure_block: Estimate,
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
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io { path: path.to_path_buf(), source })?;
    let mut table: toml::Table = toml::from_str(&text)
        .map_err(|e| ConfigError::Parse { path: path.display().to_string(), message: e.to_string() })?;
    for item in set {
        apply_override(&mut table, item)?;
    }
    let Some(toml::Value::Table(mut spec)) = table.remove("scenario") else {
        return Err(ConfigError::invalid("scenario", "(none)", "a scene with a [scenario] of type \"vibrated_box\""));
    };
    let kind = spec.remove("type").and_then(|v| v.as_str().map(str::to_string)).unwrap_or_default();
    if kind != "vibrated_box" {
        return Err(ConfigError::invalid("scenario.type", format!("\"{kind}\""), "\"vibrated_box\""));
    }
    VibratedBox::deserialize(toml::Value::Table(spec))
        .map_err(|e| ConfigError::Parse { path: path.display().to_string(), message: format!("{e}\nin `scenario`") })
}

/// The scenario at `n_sigma` discs per unit width with the reference's e and drive (see the module
/// documentation), in a box of `width`.
pub fn at_fixed_drive(reference: &VibratedBox, n_sigma: f64, width: f64) -> Result<VibratedBox, ConfigError> {
    let d = reference.derive()?;
    let mut base = reference.base.clone();
    let kind = base.get("type").and_then(|v| v.as_str()).unwrap_or("").to_string();
    base_model("scenario.base.type", &kind)?.fill(&d.drive(), &mut base);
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

fn jobs(reference: &VibratedBox, plan: &Plan, out: &Path) -> Result<Vec<Job>, RunError> {
    let (time, equilibrate, every) = plan.time;
    let mut jobs = vec![];
    // The largest N first: the longest runs start first.
    for &n in plan.n_sigma.iter().rev() {
        let scenario = at_fixed_drive(reference, n, plan.width)?;
        for k in 0..plan.replicas {
            let name = format!("n_{n}/r{k}");
            let run = Run {
                time: Some(time),
                equilibrate,
                sample_every: Some(every),
                observables: vec![ObserverSpec::Name("lateral_pressure".into())],
                ..Run::default()
            };
            jobs.push(Job {
                scene: Scene::from_scenario(seed_of(&name), &scenario, run, &name)?,
                scene_path: PathBuf::from(&name),
                marker: serde_json::json!({ "n_sigma": n, "replica": k }),
                dir: out.join(&name),
                label: name,
                checkpointing: Default::default(),
            });
        }
    }
    Ok(jobs)
}

/// Run (or continue) every point and write `lateral_eos.csv`, `lateral_eos.svg` and `lateral_eos.md` to `out`.
pub fn lateral_eos(
    scene: &Path,
    set: &[String],
    plan: &Plan,
    out: &Path,
    print: Print,
) -> Result<LateralEos, RunError> {
    let reference = scenario_of(scene, set)?;
    let d = reference.derive()?;
    let jobs = jobs(&reference, plan, out)?;
    print(&format!(
        "lateral EOS of {}: e = {:.6}, aω = {:.6}, ω = {:.6} ({} reading, {} base) at Nσ = {}, W = {}; {} runs",
        scene.display(),
        d.restitution,
        d.wall_speed,
        d.omega,
        d.reading.name(),
        reference.base.get("type").and_then(|v| v.as_str()).unwrap_or("?"),
        plan.n_sigma.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
        plan.width,
        jobs.len()
    ));
    let summaries = run_jobs(&jobs)?;
    let mut points = vec![];
    for (k, &n) in plan.n_sigma.iter().rev().enumerate() {
        let runs = &summaries[k * plan.replicas..(k + 1) * plan.replicas];
        let lateral: Vec<LateralSummary> =
            runs.iter()
                .map(|s| s.observer("lateral_pressure"))
                .collect::<Option<_>>()
                .ok_or_else(|| RunError::CheckFailed(format!("n_{n}: a run has no lateral_pressure entry")))?;
        if lateral.iter().any(|l| l.walls != 2) {
            return Err(RunError::CheckFailed(format!("n_{n}: the box needs one wall facing +x and one facing −x")));
        }
        points.push(Point {
            n_sigma: n,
            pressure: across(lateral.iter().map(|l| l.pressure.mean)),
            pressure_block: combine(&lateral.iter().map(|l| l.pressure).collect::<Vec<_>>()),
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
    let result = LateralEos { points, own, slope };
    write_files(&result, plan, out)?;
    for line in table(&result).lines() {
        print(line);
    }
    print(&format!("wrote {}/lateral_eos.csv, lateral_eos.svg, lateral_eos.md", out.display()));
    Ok(result)
}

/// The columns of `lateral_eos.csv`, in order.
pub const COLUMNS: &str = "n_sigma,pressure,pressure_stderr,temperature,temperature_stderr,pressure_block_stderr,\
kinetic,kinetic_stderr,collisional,log_slope,log_slope_stderr,replicas";

fn csv(r: &LateralEos) -> String {
    let mut s = format!("{COLUMNS}\n");
    for p in &r.points {
        let (ls, le) = p.log_slope.map_or((f64::NAN, f64::NAN), |e| (e.mean, e.stderr));
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{ls},{le},{}",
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
         {equilibrate}, samples every {every}; errors are standard errors across replicas; the log-slope is a \
         weighted quadratic fit of ln P against ln N over ±{} in ln N.\n\n{}\n",
        plan.replicas,
        plan.width,
        plan.window,
        table(r)
    );
    write(&out.join("lateral_eos.md"), md.as_bytes())?;
    Ok(())
}
