//! `granular reproduce`: the paper's claims (`docs/model.md`), each measured over independent replicas under
//! both readings of the wall velocity U₀, and a report (`report.md`) whose verdicts follow criteria it states
//! before its tables.
//!
//! The cases, per reading: the reference bed (ε = 0.75, W = 624) run long enough for ten periods of the
//! interface motion; an ε scan and a W scan at W = 624 and ε = 0.75; the thermal base at several wall
//! temperatures and at the wall temperature that matches the vibrated bed's temperature (found by a short
//! calibration loop); the flux-weighted stochastic base; the side-wall flux against N at fixed e and wall drive;
//! and elastic hard-disc boxes at the dense and dilute regions' area fractions for g(r). Every case runs
//! [`Plan::replicas`] seeds. Cases are [`Job`]s: a launch that is interrupted continues where it stopped.

pub(crate) mod claims;
mod plots;
mod report;
mod why;

use super::hysteresis;
use super::lateral_eos::{self, LateralEos};
use super::render::{Options, Window, render};
use super::seed_of;
use super::width::{self, WidthThreshold};
use granular::boundary::{Boundary, StochasticBase, ThermalBase, VibratingBase};
use granular::config::{ObserverSpec, Run, Scene};
use granular::driver::{Job, RunError, Summary, run_jobs};
use granular::observe::bed::BoxReport;
use granular::scenarios::{VibratedBox, WallVelocity};
use granular::theory::mapping::PAPER_WIDTH;
use std::path::{Path, PathBuf};

/// What the reproduction runs: the same plan for every reading.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Full or `--quick`.
    pub quick: bool,
    /// Independent seeds per case.
    pub replicas: usize,
    /// Sampling interval (time units).
    pub sample_every: f64,
    /// Length and equilibration of the reference bed (ε = 0.75, W = 624).
    pub long: (f64, f64),
    /// Length and equilibration of every other case.
    pub scan: (f64, f64),
    /// The ε scan at W = 624 (besides the reference's 0.75).
    pub epsilons: Vec<f64>,
    /// The W scan at ε = 0.75 (besides the reference's 624).
    pub widths: Vec<f64>,
    /// Thermal-base wall temperatures, as multiples of T_ref.
    pub thermal: Vec<f64>,
    /// Claim 6's widths for the thermal base at T_ref and at the matched T_w (besides 624): does the correlation
    /// length grow with W?
    pub thermal_widths: Vec<f64>,
    /// Nσ of the side-wall flux series (W = 52, e and wall drive of Nσ = 1).
    pub flux_n: Vec<f64>,
    /// Elastic boxes for g(r): discs, time, equilibration.
    pub equilibrium: (u64, f64, f64),
}

impl Plan {
    /// The plan of a full or a `--quick` reproduction.
    pub fn new(quick: bool) -> Plan {
        if quick {
            Plan {
                quick,
                replicas: 2,
                sample_every: 2.0,
                long: (8000.0, 3000.0),
                scan: (6000.0, 3000.0),
                epsilons: vec![0.2],
                widths: vec![52.0, 312.0],
                thermal: vec![1.0],
                thermal_widths: vec![312.0],
                flux_n: vec![1.0, 2.0],
                equilibrium: (256, 40.0, 10.0),
            }
        } else {
            Plan {
                quick,
                replicas: 4,
                sample_every: 4.0,
                // 1.9 × 10⁵ after equilibration: twelve periods of the paper's 1.6 × 10⁴.
                long: (200_000.0, 10_000.0),
                // Separation nucleates at a random time, up to ~6000 in the runs tried: average after 10⁴.
                scan: (40_000.0, 10_000.0),
                epsilons: vec![0.1, 0.2, 0.3, 0.4, 0.5, 1.0],
                widths: vec![52.0, 104.0, 156.0, 312.0, 1248.0, 2496.0],
                // The rms reading's bed needs T_w ≈ 3.7 T_ref to reach its own temperature: the scan brackets it.
                thermal: vec![0.5, 1.0, 2.0, 4.0],
                thermal_widths: vec![312.0, 1248.0],
                flux_n: vec![1.0, 2.0, 3.0, 4.0],
                equilibrium: (1024, 400.0, 50.0),
            }
        }
    }
}

/// The readings the report has a table for.
pub const READINGS: [WallVelocity; 2] = [WallVelocity::Amplitude, WallVelocity::Rms];

/// The ε of the one case run under `rms_corrected_e` (which exists only for ε ≤ 0.555 at Nσ = 1).
pub const CORRECTED_EPSILON: f64 = 0.5;

/// What a case is, for the analysis.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// ε = 0.75, W = 624, the long runs.
    Reference,
    /// The ε scan.
    Epsilon(f64),
    /// The W scan.
    Width(f64),
    /// The thermal base at T_w = factor × T_ref.
    Thermal(f64),
    /// The thermal base at the calibrated T_w.
    Matched,
    /// The thermal base at T_w = T_ref at another width.
    ThermalWidth(f64),
    /// The thermal base at the calibrated T_w at another width.
    MatchedWidth(f64),
    /// The flux-weighted stochastic base.
    Stochastic,
    /// The side-wall flux at Nσ.
    Flux(f64),
    /// The bed at ε = [`CORRECTED_EPSILON`] under `rms_corrected_e`, scan length.
    Corrected,
}

/// One case: its replicas' scenes.
#[derive(Clone, Debug)]
pub struct Case {
    /// The reading of U₀.
    pub reading: WallVelocity,
    /// Folder name under the reading's folder.
    pub name: String,
    /// What it is.
    pub kind: Kind,
    /// Nσ, ε, W.
    pub n_sigma: f64,
    /// ε.
    pub epsilon: f64,
    /// W.
    pub width: f64,
    /// The scenario's base (drive-derived keys unset unless the case gives them).
    pub base: Box<dyn Boundary>,
    /// Length and equilibration.
    pub time: (f64, f64),
    /// Wall temperature for thermal cases.
    pub wall_temperature: Option<f64>,
}

/// One finished replica, read back from its folder.
pub struct Replica {
    /// Its summary.
    pub summary: Summary,
    /// The box observer's report.
    pub report: BoxReport,
}

/// A finished case.
pub struct Done {
    /// The case.
    pub case: Case,
    /// Its replicas, in seed order.
    pub replicas: Vec<Replica>,
}

/// The derived parameters (T_ref, a, ω, …) of the paper's bed at Nσ = 1, ε = 0.75 under a reading.
fn derived(reading: WallVelocity) -> Result<granular::scenarios::Derived, RunError> {
    Ok(VibratedBox { wall_velocity: reading, ..VibratedBox::default() }.derive()?)
}

fn vibrated(reading: WallVelocity, name: String, kind: Kind, time: (f64, f64)) -> Case {
    Case {
        reading,
        name,
        kind,
        n_sigma: 1.0,
        epsilon: 0.75,
        width: PAPER_WIDTH,
        base: Box::new(VibratingBase::default()),
        time,
        wall_temperature: None,
    }
}

fn thermal(reading: WallVelocity, name: String, kind: Kind, t_w: f64, time: (f64, f64)) -> Case {
    Case {
        base: Box::new(ThermalBase { temperature: t_w, ..ThermalBase::default() }),
        wall_temperature: Some(t_w),
        ..vibrated(reading, name, kind, time)
    }
}

/// The first phase's cases for one reading (everything but the calibrated thermal base).
fn cases(plan: &Plan, reading: WallVelocity) -> Result<Vec<Case>, RunError> {
    let d = derived(reading)?;
    let mut v = vec![vibrated(reading, "above".into(), Kind::Reference, plan.long)];
    for &e in &plan.epsilons {
        v.push(Case { epsilon: e, ..vibrated(reading, format!("epsilon_{e}"), Kind::Epsilon(e), plan.scan) });
    }
    for &w in &plan.widths {
        v.push(Case { width: w, ..vibrated(reading, format!("width_{w}"), Kind::Width(w), plan.scan) });
    }
    for &f in &plan.thermal {
        v.push(thermal(reading, format!("thermal_{f}"), Kind::Thermal(f), f * d.t_ref, plan.scan));
    }
    for &w in &plan.thermal_widths {
        let case = thermal(reading, format!("thermal_1_width_{w}"), Kind::ThermalWidth(w), d.t_ref, plan.scan);
        v.push(Case { width: w, ..case });
    }
    v.push(Case {
        base: Box::new(StochasticBase::default()),
        ..vibrated(reading, "stochastic".into(), Kind::Stochastic, plan.scan)
    });
    // The paper's protocol: N grows, e and the wall drive stay those of Nσ = 1 (ε ∝ Nσ keeps e; a and ω given).
    for &n in &plan.flux_n {
        v.push(Case {
            n_sigma: n,
            epsilon: 0.75 * n,
            width: 52.0,
            base: Box::new(VibratingBase { amplitude: d.amplitude, omega: d.omega, ..VibratingBase::default() }),
            ..vibrated(reading, format!("flux_n{n}"), Kind::Flux(n), plan.scan)
        });
    }
    Ok(v)
}

/// Folder of replica `k` of a case.
fn replica_dir(out: &Path, case: &Case, k: usize) -> PathBuf {
    out.join(case.reading.name()).join(&case.name).join(format!("r{k}"))
}

/// Version of the case folders' contents: a folder written by another version runs again.
const LAYOUT: u32 = 3;

fn job(out: &Path, case: &Case, k: usize, sample_every: f64) -> Result<Job, RunError> {
    let dir = replica_dir(out, case, k);
    let label = format!("{}/{}/r{k}", case.reading.name(), case.name);
    let scenario = VibratedBox {
        wall_velocity: case.reading,
        n_sigma: case.n_sigma,
        epsilon: case.epsilon,
        width: case.width,
        base: case.base.clone(),
        ..VibratedBox::default()
    };
    // The mean flow where claim 6 needs it (is what the detector counts under the thermal base a flow structure?):
    // the thermal cases and the separated reference bed.
    let observables = if matches!(case.kind, Kind::Reference | Kind::Thermal(_) | Kind::Matched) {
        vec![ObserverSpec::Name("box".into()), super::phase_diagram::flow_observer(scenario.derive()?.t_ref)]
    } else {
        Run::default().observables
    };
    let run = Run {
        time: Some(case.time.0),
        equilibrate: case.time.1,
        sample_every: Some(sample_every),
        observables,
        ..Run::default()
    };
    Ok(Job {
        scene: Scene::from_scenario(seed_of(&label), &scenario, run, &label)?,
        scene_path: PathBuf::from(&label),
        marker: serde_json::json!({ "case": label, "layout": LAYOUT }),
        label,
        dir,
        checkpointing: Default::default(),
    })
}

/// Run the cases' replicas (longest first, so that the two cores finish together) and read them back.
fn run_cases(out: &Path, cases: Vec<Case>, plan: &Plan) -> Result<Vec<Done>, RunError> {
    let mut index = vec![];
    for c in 0..cases.len() {
        for k in 0..plan.replicas {
            index.push((c, k));
        }
    }
    let cost = |c: &Case| c.time.0 * c.width * c.n_sigma.powf(1.5);
    index.sort_by(|a, b| cost(&cases[b.0]).total_cmp(&cost(&cases[a.0])));
    let jobs: Vec<Job> =
        index.iter().map(|&(c, k)| job(out, &cases[c], k, plan.sample_every)).collect::<Result<_, _>>()?;
    let summaries = run_jobs(&jobs)?;
    let mut done: Vec<Done> = cases.into_iter().map(|case| Done { case, replicas: vec![] }).collect();
    let mut order: Vec<(usize, usize, Summary, PathBuf)> =
        index.into_iter().zip(summaries).zip(jobs).map(|(((c, k), s), j)| (c, k, s, j.dir)).collect();
    order.sort_by_key(|o| (o.0, o.1));
    for (c, _, summary, dir) in order {
        let box_summary = summary
            .box_results()
            .ok_or_else(|| RunError::CheckFailed(format!("{}: no box observer in the summary", dir.display())))?;
        let report = BoxReport::read(&dir, &box_summary)?;
        done[c].replicas.push(Replica { summary, report });
    }
    Ok(done)
}

/// The elastic hard-disc g(r) at an area fraction: one periodic box (`pair_distribution` observer).
pub struct Equilibrium {
    /// Area fraction run (the measured one, capped at 0.72 below the square lattice's packing).
    pub area_fraction: f64,
    /// Bin centres, g(r) and its standard error.
    pub r: Vec<f64>,
    /// g(r).
    pub g: Vec<f64>,
    /// Its standard error over blocks.
    pub stderr: Vec<f64>,
}

fn equilibrium_job(out: &Path, reading: WallVelocity, name: &str, phi: f64, plan: &Plan) -> Result<Job, RunError> {
    let (count, time, equilibrate) = plan.equilibrium;
    let label = format!("{}/{name}", reading.name());
    let scenario = granular::scenarios::Equilibrium { count, area_fraction: phi, temperature: 1.0, dimensions: None };
    let run = Run {
        time: Some(time),
        equilibrate,
        sample_every: Some(0.5),
        observables: vec![ObserverSpec::Name("pair_distribution".into())],
        ..Run::default()
    };
    Ok(Job {
        scene: Scene::from_scenario(seed_of(&label), &scenario, run, &label)?,
        scene_path: PathBuf::from(&label),
        marker: serde_json::json!({ "case": label, "layout": LAYOUT }),
        label,
        dir: out.join(reading.name()).join(name),
        checkpointing: Default::default(),
    })
}

fn read_equilibrium(dir: &Path, phi: f64) -> Result<Equilibrium, RunError> {
    let path = dir.join("pair_distribution.csv");
    let text = std::fs::read_to_string(&path).map_err(|e| RunError::CheckFailed(format!("{}: {e}", path.display())))?;
    let mut eq = Equilibrium { area_fraction: phi, r: vec![], g: vec![], stderr: vec![] };
    for line in text.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap_or(f64::NAN)).collect();
        if v.len() == 3 {
            eq.r.push(v[0]);
            eq.g.push(v[1]);
            eq.stderr.push(v[2]);
        }
    }
    Ok(eq)
}

/// The thermal base's calibration for one reading: the wall temperatures tried and the bed temperature each
/// gave (one replica each), ending at the one within 2 % of the vibrated bed's.
pub struct Calibration {
    /// The vibrated bed's temperature (reference case, mean over replicas).
    pub target: f64,
    /// (T_w, bed T) per step.
    pub steps: Vec<(f64, f64)>,
}

/// Everything one reading ran.
pub struct Reading {
    /// Which.
    pub reading: WallVelocity,
    /// The cases.
    pub done: Vec<Done>,
    /// g(r) of elastic boxes at the dense and the dilute strip's area fraction.
    pub equilibrium: [Option<Equilibrium>; 2],
    /// The thermal base's calibration.
    pub calibration: Calibration,
    /// The lateral equation of state at the paper's point on the vibrating base and on the thermal base at the
    /// calibrated wall temperature (W = 52): the measured reason behind claims 1, 6 and 8.
    pub lateral: Lateral,
}

/// The lateral equation of state of one reading ([`lateral_eos`]).
pub struct Lateral {
    /// The vibrating base at the paper's point.
    pub vibrating: LateralEos,
    /// The thermal base at the wall temperature that gives the vibrated bed's own temperature, and that T_w.
    pub thermal: Option<(f64, LateralEos)>,
    /// The width threshold at the paper's ε ([`width`]: W = 156 … 624, each width's uniform bed beside it).
    pub width: WidthThreshold,
    /// The ε ramps down and up and the waiting times ([`hysteresis`], a cut of its plan).
    pub hysteresis: (Vec<hysteresis::Step>, Vec<hysteresis::Waiting>),
}

impl Reading {
    /// The case of this kind.
    pub fn case(&self, kind: &Kind) -> Option<&Done> {
        self.done.iter().find(|d| &d.case.kind == kind)
    }
}

/// Run every case of every reading and write `out/report.md` with its plots (per reading in `out/<reading>/`,
/// the default reading's also in `out/`).
pub fn reproduce(out: &Path, quick: bool) -> Result<(), RunError> {
    let plan = Plan::new(quick);
    let started = std::time::Instant::now();
    // Phase 1: every case that needs nothing from another.
    let mut first = vec![];
    for reading in READINGS {
        first.extend(cases(&plan, reading)?);
    }
    // The rms drive with the loss doubled holds T = T_ref only for ε ≤ 0.555 (`WallVelocity::RmsCorrectedE`).
    let corrected = Case {
        epsilon: CORRECTED_EPSILON,
        ..vibrated(WallVelocity::RmsCorrectedE, format!("epsilon_{CORRECTED_EPSILON}"), Kind::Corrected, plan.scan)
    };
    first.push(corrected);
    let mut done = run_cases(out, first, &plan)?;
    let corrected = done.pop().expect("the corrected reading's case was pushed last");
    // Phase 2: the thermal base calibrated to each reading's bed temperature, a step per launch of both readings
    // together; and elastic boxes at the measured area fractions.
    let (eq_jobs, eq_phis) = equilibrium_jobs(out, &plan, &done)?;
    let calibrations = calibrate(out, &plan, &done, eq_jobs)?;
    let equilibrium = read_equilibria(out, eq_phis)?;
    // Phase 3: the thermal base at the calibrated temperature, all replicas.
    let matched: Vec<Case> = READINGS
        .iter()
        .zip(&calibrations)
        .filter_map(|(r, c)| {
            c.steps.last().map(|&(t_w, _)| {
                let at = |w: f64| {
                    let name = format!("thermal_matched_width_{w}");
                    Case { width: w, ..thermal(*r, name, Kind::MatchedWidth(w), t_w, plan.scan) }
                };
                let mut v = vec![thermal(*r, "thermal_matched".into(), Kind::Matched, t_w, plan.scan)];
                v.extend(plan.thermal_widths.iter().map(|&w| at(w)));
                v
            })
        })
        .flatten()
        .collect();
    done.extend(run_cases(out, matched, &plan)?);
    let mut readings = vec![];
    for ((reading, calibration), equilibrium) in READINGS.into_iter().zip(calibrations).zip(equilibrium) {
        let (mine, rest): (Vec<Done>, Vec<Done>) = done.into_iter().partition(|d| d.case.reading == reading);
        done = rest;
        let lateral = lateral(out, &plan, reading, &calibration)?;
        readings.push(Reading { reading, done: mine, equilibrium, calibration, lateral });
    }
    figure(out, &plan)?;
    report::write(out, &plan, &readings, &corrected, started.elapsed().as_secs_f64())
}

/// The elastic boxes at each reading's measured dense and dilute strip area fractions (for g(r)): their jobs, and
/// (reading, name, φ) of every box, run or not (φ not finite: no box).
#[allow(clippy::type_complexity)]
fn equilibrium_jobs(
    out: &Path,
    plan: &Plan,
    done: &[Done],
) -> Result<(Vec<Job>, Vec<(WallVelocity, &'static str, f64)>), RunError> {
    let mut eq_jobs = vec![];
    let mut eq_phis = vec![];
    for reading in READINGS {
        let reference = done.iter().find(|d| d.case.reading == reading && d.case.kind == Kind::Reference).expect("ran");
        let phi = |f: fn(&Replica) -> f64| granular::stats::mean(reference.replicas.iter().map(f)).clamp(0.01, 0.72);
        for (name, p) in [
            ("equilibrium_dense", phi(|r| r.report.summary.strip_area_fraction_dense)),
            ("equilibrium_dilute", phi(|r| r.report.summary.strip_area_fraction_dilute)),
        ] {
            if p.is_finite() {
                eq_jobs.push(equilibrium_job(out, reading, name, p, plan)?);
            }
            eq_phis.push((reading, name, p));
        }
    }
    Ok((eq_jobs, eq_phis))
}

/// Phase 2's calibration: up to four steps, both readings side by side, of a thermal base whose T_w is rescaled
/// until the bed's temperature is within 2% of the reading's own (the elastic boxes `eq_jobs` run with the first).
fn calibrate(out: &Path, plan: &Plan, done: &[Done], mut eq_jobs: Vec<Job>) -> Result<Vec<Calibration>, RunError> {
    let mut calibrations: Vec<Calibration> = vec![];
    for reading in READINGS {
        let target = granular::stats::mean(
            done.iter()
                .filter(|d| d.case.reading == reading && d.case.kind == Kind::Reference)
                .flat_map(|d| d.replicas.iter().map(|r| r.summary.temperature)),
        );
        calibrations.push(Calibration { target, steps: vec![] });
    }
    let scan_points = |reading: WallVelocity| -> Vec<(f64, f64)> {
        done.iter()
            .filter(|d| d.case.reading == reading && matches!(d.case.kind, Kind::Thermal(_)))
            .map(|d| {
                (
                    d.case.wall_temperature.unwrap_or(f64::NAN),
                    granular::stats::mean(d.replicas.iter().map(|r| r.summary.temperature)),
                )
            })
            .collect()
    };
    let mut guesses: Vec<f64> = READINGS
        .iter()
        .zip(&calibrations)
        .map(|(r, c)| claims::interpolate_wall_temperature(&scan_points(*r), c.target))
        .collect();
    let calibration_time = (plan.scan.0 * 0.5, plan.scan.1 * 0.5);
    for step in 0..4 {
        let mut jobs = vec![];
        let mut pending = vec![];
        for (i, reading) in READINGS.into_iter().enumerate() {
            let settled =
                calibrations[i].steps.last().is_some_and(|&(_, t)| (t / calibrations[i].target - 1.0).abs() < 0.02);
            if settled || !guesses[i].is_finite() {
                continue;
            }
            let case = thermal(reading, format!("calibrate_{step}"), Kind::Matched, guesses[i], calibration_time);
            jobs.push(job(out, &case, 0, plan.sample_every)?);
            pending.push(i);
        }
        if step == 0 {
            jobs.extend(std::mem::take(&mut eq_jobs));
        }
        if pending.is_empty() && step > 0 {
            break;
        }
        let summaries = run_jobs(&jobs)?;
        for (i, s) in pending.iter().zip(&summaries) {
            calibrations[*i].steps.push((guesses[*i], s.temperature));
            // T_bed grows with T_w about in proportion: rescale.
            guesses[*i] *= calibrations[*i].target / s.temperature;
        }
    }
    Ok(calibrations)
}

/// The elastic boxes' g(r) read back, per reading: [dense, dilute].
fn read_equilibria(
    out: &Path,
    eq_phis: Vec<(WallVelocity, &'static str, f64)>,
) -> Result<Vec<[Option<Equilibrium>; 2]>, RunError> {
    let mut equilibrium: Vec<[Option<Equilibrium>; 2]> = READINGS.iter().map(|_| [None, None]).collect();
    for (reading, name, p) in eq_phis {
        let i = READINGS.iter().position(|r| *r == reading).expect("a reading");
        let k = usize::from(name.ends_with("dilute"));
        if p.is_finite() {
            equilibrium[i][k] = Some(read_equilibrium(&out.join(reading.name()).join(name), p)?);
        }
    }
    Ok(equilibrium)
}

/// Phase 4: the lateral equation of state of `reading` at the paper's point (`<reading>/lateral_eos/`) and on the
/// thermal base at the calibrated wall temperature (`<reading>/lateral_eos_thermal/`), and the width threshold at
/// the paper's ε (`<reading>/width_threshold/`).
fn lateral(out: &Path, plan: &Plan, reading: WallVelocity, calibration: &Calibration) -> Result<Lateral, RunError> {
    let paper = VibratedBox { wall_velocity: reading, ..VibratedBox::default() };
    let curve = lateral_eos::Plan::new(plan.quick, paper.n_sigma, vec![], None, None);
    let dir = out.join(reading.name());
    let vibrating = lateral_eos::curve_of(&paper, &curve, &dir.join("lateral_eos"), &mut |_| {})?;
    let thermal = match calibration.steps.last() {
        Some(&(t_w, _)) => {
            let base = Box::new(ThermalBase { temperature: t_w, ..ThermalBase::default() });
            let thermal = VibratedBox { base, ..paper };
            Some((t_w, lateral_eos::curve_of(&thermal, &curve, &dir.join("lateral_eos_thermal"), &mut |_| {})?))
        }
        None => None,
    };
    let widths = width::Plan {
        epsilon: vec![paper.epsilon],
        widths: if plan.quick { vec![156.0, PAPER_WIDTH] } else { vec![156.0, 312.0, PAPER_WIDTH] },
        baseline: 0.1,
        replicas: 2,
        time: if plan.quick { (2000.0, 500.0, 2.0) } else { (20_000.0, 5000.0, 2.0) },
    };
    let width = width::width_threshold(&paper, &widths, &dir.join("width_threshold"), &mut |_| {})?;
    // Claim 1's run-length question: ε ramps down from a separated bed and up from a uniform one, the bed carried
    // from step to step, and a uniform bed's waiting time. A cut of `granular hysteresis`'s full plan (ten steps, four
    // chains, 2 × 10⁴ per step: about 25 minutes per reading on 2 cores), which the two-hour budget cannot take.
    let ramps = if plan.quick {
        hysteresis::Plan::new(true, None)
    } else {
        hysteresis::Plan {
            ramp: vec![0.75, 0.65, 0.6, 0.55, 0.5],
            step: (10_000.0, 2500.0),
            waiting: (vec![0.55, 0.6], 20_000.0),
            replicas: 2,
            sample_every: 10.0,
        }
    };
    let hysteresis = hysteresis::hysteresis(&paper, &ramps, &dir.join("hysteresis"), &mut |_| {})?;
    Ok(Lateral { vibrating, thermal, width, hysteresis })
}

/// The paper's Fig. 1, per reading: the reference bed (ε = 0.75, W = 624) after a scan's length, drawn near the
/// left and the right wall (`fig1_left.svg`, `fig1_right.svg`), up to 25σ above the base, discs coloured by speed;
/// and the bed near the left wall over that time as a looping GIF (`bed_movie.gif`, nine frames, where the build
/// has pictures).
fn figure(out: &Path, plan: &Plan) -> Result<(), RunError> {
    let time = plan.scan.0;
    let mut jobs = vec![];
    for reading in READINGS {
        let label = format!("{}/figure", reading.name());
        let scenario = VibratedBox { wall_velocity: reading, width: PAPER_WIDTH, ..VibratedBox::default() };
        let run = Run {
            time: Some(time),
            equilibrate: 0.0,
            sample_every: Some(time),
            snapshot_every: Some(time / 8.0),
            ..Run::default()
        };
        jobs.push(Job {
            scene: Scene::from_scenario(seed_of(&label), &scenario, run, &label)?,
            scene_path: PathBuf::from(&label),
            marker: serde_json::json!({ "case": label, "layout": LAYOUT }),
            dir: out.join(&label),
            label,
            checkpointing: Default::default(),
        });
    }
    run_jobs(&jobs)?;
    for (reading, j) in READINGS.iter().zip(&jobs) {
        let mut snaps: Vec<PathBuf> = std::fs::read_dir(j.dir.join("snapshots"))
            .map_err(|source| RunError::Write { path: j.dir.clone(), source })?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "xyz"))
            .collect();
        snaps.sort();
        let last = snaps.last().ok_or_else(|| RunError::CheckFailed(format!("{}: no snapshot", j.label)))?;
        let scene = j.dir.join("config.toml");
        for (name, x0, x1) in [("fig1_left.svg", 0.0, 100.0), ("fig1_right.svg", PAPER_WIDTH - 100.0, PAPER_WIDTH)] {
            let target = out.join(reading.name()).join(name);
            let options = Options { window: Some(Window { x0, x1 }), top: Some(25.0), ..Options::default() };
            render(last, Some(&scene), &target, &options, &mut |_| {})?;
        }
        if granular::output::picture::AVAILABLE {
            let target = out.join(reading.name()).join("bed_movie.gif");
            let options = Options {
                window: Some(Window { x0: 0.0, x1: 150.0 }),
                top: Some(25.0),
                fps: 2.0,
                ..Options::default()
            };
            render(&j.dir.join("snapshots"), Some(&scene), &target, &options, &mut |_| {})?;
        }
    }
    Ok(())
}
