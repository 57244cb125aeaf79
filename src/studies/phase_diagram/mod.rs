//! `granular phase-diagram`: the paper's bed (W = 624, exact vibrating base) over ε × Nσ, independent replicas per
//! point, each classified as separated, convecting or uniform; `phase_diagram.csv`, a map, the transition line
//! ε_c(Nσ) with error bars and `report.md`.
//!
//! A point is **separated** when the replica-mean fraction of samples holding a dense region (the box observer's
//! definition) is at least ½; otherwise **convecting** when most replicas show closed rolls: a column circulation
//! with χ²/column ≥ [`ROLL_CHI2`] against 0 (the velocity-field observer), at least one column beyond
//! [`granular::observe::flow::SIGNIFICANT`] standard errors, and a net sideways flux whose χ²/column is at most half of
//! that (closed streamlines rather than a dense region on the move); otherwise **uniform**. ε_c(Nσ) is where the
//! separated fraction first rises through ½ along ε (linear interpolation; the range from the fractions ± one
//! standard error). Runs are [`Job`]s: a launch skips finished runs, continues checkpointed ones, and `--shard i/n`
//! (or the Slurm array variables) runs every n-th of them.

mod table;

pub use table::PhaseRow;
use table::table;

use super::Print;
use super::lateral_eos::SpinodalRow;
use super::seed_of;
use super::sweep::shard;
use granular::boundary::VibratingBase;
use granular::config::{ObserverSpec, Run, Scene};
use granular::driver::{Job, RunError, Summary, run_jobs, write};
use granular::observe::bed::BoxSummary;
use granular::observe::flow::FlowSummary;
use granular::output::svg;
use granular::scenarios::{VibratedBox, WallVelocity};
use granular::stats::{Estimate, across, crossing};
use granular::theory::mapping::{PAPER_NU0, PAPER_WIDTH};
use granular::types::ConfigError;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// χ²/column of the column circulation above which a replica counts as rolling (≈ 1 without mean flow).
pub const ROLL_CHI2: f64 = 4.0;

/// What the phase diagram runs.
#[derive(Clone, Debug)]
pub struct Plan {
    /// ε values.
    pub epsilons: Vec<f64>,
    /// Nσ values.
    pub n_sigmas: Vec<f64>,
    /// Replicas per point.
    pub replicas: usize,
    /// Length, equilibration and sampling interval of every run.
    pub time: (f64, f64, f64),
    /// Whether the points were asked for explicitly (then a point with e² < 0 is an error, not skipped).
    pub explicit: bool,
}

impl Plan {
    /// The full map, or the `--quick` 3 × 3 subgrid with short runs; `epsilons` and `n_sigmas` replace the grid's
    /// axes when not empty.
    pub fn new(quick: bool, epsilons: Vec<f64>, n_sigmas: Vec<f64>) -> Plan {
        let explicit = !epsilons.is_empty() || !n_sigmas.is_empty();
        let (default_e, default_n, time): (Vec<f64>, Vec<f64>, _) = if quick {
            (vec![0.1, 0.5, 1.0], vec![1.0, 2.0, 3.0], (1500.0, 500.0, 2.0))
        } else {
            (
                (1..=10).map(|k| k as f64 / 10.0).collect(),
                vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0],
                (16_000.0, 4000.0, 4.0),
            )
        };
        Plan {
            epsilons: if epsilons.is_empty() { default_e } else { epsilons },
            n_sigmas: if n_sigmas.is_empty() { default_n } else { n_sigmas },
            replicas: 2,
            time,
            explicit,
        }
    }
}

/// One point's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// ε.
    pub epsilon: f64,
    /// Nσ.
    pub n_sigma: f64,
}

/// A point's replicas, read back.
#[derive(Clone, Debug)]
pub struct PointResult {
    /// The point.
    pub point: Point,
    /// Its restitution.
    pub restitution: f64,
    /// Per replica: the box and velocity-field summaries.
    pub replicas: Vec<(BoxSummary, FlowSummary)>,
}

/// How a point behaves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Coexisting dense and dilute regions.
    Separated,
    /// No separation, closed convection rolls.
    Convecting,
    /// Neither.
    Uniform,
}

impl Phase {
    /// Its name in the table.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Separated => "separated",
            Phase::Convecting => "convecting",
            Phase::Uniform => "uniform",
        }
    }
    /// Its letter on the map.
    fn letter(self) -> &'static str {
        match self {
            Phase::Separated => "S",
            Phase::Convecting => "C",
            Phase::Uniform => "U",
        }
    }
}

/// Whether one replica's mean flow is closed rolls.
pub fn rolls(f: &FlowSummary) -> bool {
    f.circulation_chi2 >= ROLL_CHI2 && f.significant_columns > 0 && f.net_flux_chi2 <= 0.5 * f.circulation_chi2
}

impl PointResult {
    /// Replica-mean separated fraction.
    pub fn separated(&self) -> Estimate {
        across(self.replicas.iter().map(|r| r.0.separated_fraction.mean))
    }
    /// Replica-mean dense regions per sample.
    pub fn regions(&self) -> Estimate {
        across(self.replicas.iter().map(|r| r.0.regions.mean))
    }
    /// Replica-mean order parameter.
    pub fn order(&self) -> Estimate {
        across(self.replicas.iter().map(|r| r.0.order_parameter.mean))
    }
    /// Replica-mean roll count.
    pub fn roll_count(&self) -> Estimate {
        across(self.replicas.iter().map(|r| r.1.rolls as f64))
    }
    /// Replica-mean circulation χ²/column.
    pub fn circulation_chi2(&self) -> Estimate {
        across(self.replicas.iter().map(|r| r.1.circulation_chi2))
    }
    /// Replica-mean net-flux χ²/column.
    pub fn net_flux_chi2(&self) -> Estimate {
        across(self.replicas.iter().map(|r| r.1.net_flux_chi2))
    }
    /// The point's phase.
    pub fn phase(&self) -> Phase {
        if self.separated().mean >= 0.5 {
            Phase::Separated
        } else if 2 * self.replicas.iter().filter(|r| rolls(&r.1)).count() > self.replicas.len() {
            Phase::Convecting
        } else {
            Phase::Uniform
        }
    }
}

/// The scenario of one point under `reading` (its derived e, or the error that says why it has none).
fn scenario(reading: WallVelocity, p: Point) -> Result<(VibratedBox, f64, f64), ConfigError> {
    let vb = VibratedBox { n_sigma: p.n_sigma, epsilon: p.epsilon, wall_velocity: reading, ..VibratedBox::default() };
    let d = vb.derive()?;
    Ok((vb, d.restitution, d.t_ref))
}

fn label(reading: WallVelocity, p: Point) -> String {
    format!("{}/eps_{}_n_{}", reading.name(), p.epsilon, p.n_sigma)
}

/// The `velocity_field` observer of a bed whose scale height is `t_ref` (T_ref/g with g = 1): its grid reaches 4
/// scale heights, in 20 rows.
pub fn flow_observer(t_ref: f64) -> ObserverSpec {
    ObserverSpec::with_keys("velocity_field", &[("height", 4.0 * t_ref), ("height_bin", 0.2 * t_ref)])
}

fn job(out: &Path, reading: WallVelocity, p: Point, k: usize, plan: &Plan) -> Result<Job, RunError> {
    let (_, _, t_ref) = scenario(reading, p)?;
    let name = format!("{}/r{k}", label(reading, p));
    let (time, equilibrate, every) = plan.time;
    let scenario = VibratedBox {
        wall_velocity: reading,
        n_sigma: p.n_sigma,
        epsilon: p.epsilon,
        width: PAPER_WIDTH,
        base: Box::new(VibratingBase::default()),
        ..VibratedBox::default()
    };
    let run = Run {
        time: Some(time),
        equilibrate,
        sample_every: Some(every),
        observables: vec![ObserverSpec::Name("box".into()), flow_observer(t_ref)],
        ..Run::default()
    };
    Ok(Job {
        scene: Scene::from_scenario(seed_of(&name), &scenario, run, &name)?,
        scene_path: PathBuf::from(&name),
        marker: serde_json::json!({ "point": name }),
        dir: out.join(&name),
        label: name,
        checkpointing: Default::default(),
    })
}

/// Points left out of the grid, with the reason.
type Skipped = Vec<(Point, String)>;

/// Check the requested axes, and split the grid into points that have an e and points that do not.
fn points(plan: &Plan, reading: WallVelocity) -> Result<(Vec<Point>, Skipped), RunError> {
    for &e in &plan.epsilons {
        granular::types::check_range("--epsilon", e, 0.0, f64::MAX)?;
    }
    for &n in &plan.n_sigmas {
        granular::types::check_positive("--n-sigma", n)?;
    }
    let (mut run, mut skipped) = (vec![], vec![]);
    for &n_sigma in &plan.n_sigmas {
        for &epsilon in &plan.epsilons {
            let p = Point { epsilon, n_sigma };
            match scenario(reading, p) {
                Ok(_) => run.push(p),
                Err(e) if plan.explicit => {
                    return Err(ConfigError::invalid(
                        "--epsilon",
                        epsilon,
                        format!("a point with e² ≥ 0 at Nσ = {n_sigma} ({e})"),
                    )
                    .into());
                }
                Err(e) => skipped.push((p, e.to_string())),
            }
        }
    }
    Ok((run, skipped))
}

/// The reading of U₀ named by `--reading`: amplitude or rms.
pub fn reading(text: &str) -> Result<WallVelocity, ConfigError> {
    [WallVelocity::Amplitude, WallVelocity::Rms]
        .into_iter()
        .find(|w| w.name() == text)
        .ok_or_else(|| ConfigError::invalid("--reading", format!("\"{text}\""), "amplitude or rms"))
}

/// Run the map (this shard of it) into `out` and, when every point has finished, write its report and return its
/// table's rows (none while other shards' runs are still to finish).
pub fn phase_diagram(
    out: &Path,
    plan: &Plan,
    reading: WallVelocity,
    shard_flag: Option<&str>,
    spinodal: &[PathBuf],
    print: Print,
) -> Result<Vec<PhaseRow>, RunError> {
    let spinodal_lines = read_spinodals(spinodal)?;
    let (run, skipped) = points(plan, reading)?;
    let (i, n) = shard(shard_flag)?;
    let mut all: Vec<(Point, usize)> = run.iter().flat_map(|&p| (0..plan.replicas).map(move |k| (p, k))).collect();
    // Largest beds first, so that the threads finish together.
    all.sort_by(|a, b| (b.0.n_sigma, b.0.epsilon).partial_cmp(&(a.0.n_sigma, a.0.epsilon)).expect("finite"));
    let jobs: Vec<Job> = all.iter().map(|&(p, k)| job(out, reading, p, k, plan)).collect::<Result<_, _>>()?;
    let mine: Vec<Job> = jobs.into_iter().enumerate().filter(|(k, _)| k % n == i).map(|(_, j)| j).collect();
    let done = mine.iter().filter(|j| j.is_done()).count();
    print(&format!(
        "phase diagram ({}): {} points × {} replicas; shard {i}/{n}: {} runs, {done} already done",
        reading.name(),
        run.len(),
        plan.replicas,
        mine.len()
    ));
    run_jobs(&mine)?;
    let mut results = vec![];
    let mut missing = 0;
    for &p in &run {
        let (_, restitution, _) = scenario(reading, p)?;
        let mut replicas = vec![];
        for k in 0..plan.replicas {
            let j = job(out, reading, p, k, plan)?;
            if !j.is_done() {
                missing += 1;
                continue;
            }
            let s = Summary::read(&j.dir)?;
            let b = s.box_results().ok_or_else(|| RunError::CheckFailed(format!("{}: no box results", j.label)))?;
            let f = s
                .entry::<FlowSummary>()
                .ok_or_else(|| RunError::CheckFailed(format!("{}: no velocity_field results", j.label)))?;
            replicas.push((b, f));
        }
        results.push(PointResult { point: p, restitution, replicas });
    }
    if missing > 0 {
        print(&format!("{missing} run(s) of other shards still to finish; the report is written once all have"));
        return Ok(vec![]);
    }
    let dir = out.join(reading.name());
    let rows: Vec<PhaseRow> = results.iter().map(PointResult::row).collect();
    write(&dir.join("phase_diagram.csv"), table(&rows).as_bytes())?;
    write(&dir.join("phase_diagram.svg"), map(plan, &results, reading).as_bytes())?;
    let line = transition_line(plan, &results);
    let x: Vec<f64> = line.iter().map(|l| l.0).collect();
    let y: Vec<f64> = line.iter().map(|l| l.1).collect();
    let e: Vec<f64> = line.iter().map(|l| 0.5 * (l.3 - l.2)).collect();
    let series = [svg::Series::with_err(MEASURED, &x, &y, &e)];
    write(&dir.join("transition.csv"), svg::series_csv("Nσ", "ε_c", &series).as_bytes())?;
    let measured: Vec<(f64, f64, f64)> = (0..x.len()).map(|k| (x[k], y[k], e[k])).collect();
    write(&dir.join("transition.svg"), transition_plot(reading, &measured, &spinodal_lines).as_bytes())?;
    let text = report(plan, &results, &skipped, &line, reading);
    write(&dir.join("report.md"), text.as_bytes())?;
    print(&text);
    print(&format!("wrote {}", dir.join("report.md").display()));
    Ok(rows)
}

/// Name of the measured transition's series in `transition.csv`.
const MEASURED: &str = "ε_c (separated fraction = ½)";

fn read_spinodals(paths: &[PathBuf]) -> Result<Vec<Vec<SpinodalRow>>, RunError> {
    paths.iter().map(|p| super::lateral_eos::read_spinodal_line(p, "--spinodal")).collect()
}

/// `transition.svg`: the measured ε_c(Nσ) with its error, and beside it the lateral-pressure spinodal ε_s(Nσ) of
/// each `spinodal_line.csv` given (one line through all of their points, its bars the ±1σ range of the zero).
fn transition_plot(reading: WallVelocity, measured: &[(f64, f64, f64)], spinodal: &[Vec<SpinodalRow>]) -> String {
    let column = |f: fn(&(f64, f64, f64)) -> f64| measured.iter().map(f).collect::<Vec<f64>>();
    let (x, y, e) = (column(|m| m.0), column(|m| m.1), column(|m| m.2));
    let mut series = vec![svg::Series::with_err(MEASURED, &x, &y, &e)];
    let mut points: Vec<SpinodalRow> = spinodal.iter().flatten().copied().collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let sx: Vec<f64> = points.iter().map(|p| p.0).collect();
    let sy: Vec<f64> = points.iter().map(|p| p.1).collect();
    let se: Vec<f64> = points.iter().map(|p| 0.5 * (p.3 - p.2)).collect();
    if !points.is_empty() {
        series.push(svg::Series::with_err("ε_s: lateral-pressure spinodal (d ln P/d ln N = 0)", &sx, &sy, &se));
    }
    let title = format!("transition line ({} reading)", reading.name());
    let y_label = if points.is_empty() { "ε_c" } else { "ε" };
    svg::line_plot(&title, "Nσ", y_label, &series, svg::Scale::Linear, svg::Scale::Linear)
}

/// Redraw `folder/transition.svg` from the `transition.csv` a finished phase diagram left there and the
/// `spinodal` files, without running anything.
pub fn redraw(folder: &Path, reading: WallVelocity, spinodal: &[PathBuf], print: Print) -> Result<(), RunError> {
    let measured = super::lateral_eos::read_transition(&folder.join("transition.csv"))?;
    let lines = read_spinodals(spinodal)?;
    write(&folder.join("transition.svg"), transition_plot(reading, &measured, &lines).as_bytes())?;
    print(&format!(
        "wrote {} ({} measured points, {} spinodal points)",
        folder.join("transition.svg").display(),
        measured.len(),
        lines.iter().map(Vec::len).sum::<usize>()
    ));
    Ok(())
}

fn map(plan: &Plan, results: &[PointResult], reading: WallVelocity) -> String {
    let at = |e: f64, n: f64| results.iter().find(|r| r.point.epsilon == e && r.point.n_sigma == n);
    let values: Vec<Vec<f64>> = plan
        .n_sigmas
        .iter()
        .map(|&n| plan.epsilons.iter().map(|&e| at(e, n).map_or(f64::NAN, |r| r.separated().mean)).collect())
        .collect();
    let marks: Vec<Vec<String>> = plan
        .n_sigmas
        .iter()
        .map(|&n| plan.epsilons.iter().map(|&e| at(e, n).map_or("–".into(), |r| r.phase().letter().into())).collect())
        .collect();
    let labels = |v: &[f64]| v.iter().map(|x| format!("{x}")).collect::<Vec<_>>();
    svg::category_grid(
        &format!("phase diagram, W = 624 ({} reading): S separated, C convecting, U uniform", reading.name()),
        "ε",
        "Nσ",
        &labels(&plan.epsilons),
        &labels(&plan.n_sigmas),
        &values,
        &marks,
        (0.0, 1.0),
        "separated fraction",
    )
}

/// Per Nσ: ε_c and its range (Nσ, ε_c, low, high), where the separated fraction rises through ½.
pub fn transition_line(plan: &Plan, results: &[PointResult]) -> Vec<(f64, f64, f64, f64)> {
    let mut line = vec![];
    for &n in &plan.n_sigmas {
        let row: Vec<&PointResult> = results.iter().filter(|r| r.point.n_sigma == n).collect();
        let x: Vec<f64> = row.iter().map(|r| r.point.epsilon).collect();
        let f: Vec<Estimate> = row.iter().map(|r| r.separated()).collect();
        let at = |shift: f64| crossing(&x, &f.iter().map(|e| e.mean + shift * e.stderr.max(0.0)).collect::<Vec<_>>());
        if let Some(mid) = at(0.0) {
            line.push((n, mid, at(1.0).unwrap_or(mid).min(mid), at(-1.0).unwrap_or(mid).max(mid)));
        }
    }
    line
}

fn report(
    plan: &Plan,
    results: &[PointResult],
    skipped: &[(Point, String)],
    line: &[(f64, f64, f64, f64)],
    reading: WallVelocity,
) -> String {
    let mut s = format!(
        "# Phase diagram of the vibrated bed ({} reading)\n\n\
         W = {PAPER_WIDTH}, exact vibrating base, ν° = {PAPER_NU0}, (g/√T)/ω = 0.01; {} replicas per point, {} time units each \
         ({} of equilibration), sampled every {}.\n\n\
         **Criteria.** Separated: replica-mean fraction of samples with a dense region ≥ ½. Convecting (when not \
         separated): in most replicas the column circulation C(x) of the mean flow has χ²/column ≥ {ROLL_CHI2} \
         against 0, a column beyond 3 standard errors, and a net sideways flux with at most half that χ². \
         Uniform: neither. ε_c: where the separated fraction rises through ½ along ε.\n\n",
        reading.name(),
        plan.replicas,
        plan.time.0,
        plan.time.1,
        plan.time.2
    );
    s.push_str("| ε | Nσ | e | separated fraction | regions/sample | rolls | χ² C | χ² Q | phase |\n|---|---|---|---|---|---|---|---|---|\n");
    for r in results {
        let (f, g, k) = (r.separated(), r.regions(), r.roll_count());
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} | {:.2} ± {:.2} | {:.2} ± {:.2} | {:.1} ± {:.1} | {:.1} | {:.1} | {} |",
            r.point.epsilon,
            r.point.n_sigma,
            r.restitution,
            f.mean,
            f.stderr,
            g.mean,
            g.stderr,
            k.mean,
            k.stderr,
            r.circulation_chi2().mean,
            r.net_flux_chi2().mean,
            r.phase().name()
        );
    }
    for (p, why) in skipped {
        let _ = writeln!(s, "| {} | {} | — | not run: {why} | | | | | |", p.epsilon, p.n_sigma);
    }
    s.push_str(&transition_table(plan, results, line));
    s.push_str(&paper_statement(plan, results, line));
    s.push_str(&convection(plan, results));
    s
}

/// The report's table of ε_c per Nσ, and why a row has none.
fn transition_table(plan: &Plan, results: &[PointResult], line: &[(f64, f64, f64, f64)]) -> String {
    let mut s = String::from("\n## Transition line\n\n| Nσ | ε_c | range (± 1 s.e.) |\n|---|---|---|\n");
    for &n in &plan.n_sigmas {
        match line.iter().find(|l| l.0 == n) {
            Some(l) => {
                let _ = writeln!(s, "| {n} | {:.2} | {:.2}–{:.2} |", l.1, l.2, l.3);
            }
            None => {
                let row: Vec<&PointResult> = results.iter().filter(|r| r.point.n_sigma == n).collect();
                let all = row.iter().all(|r| r.separated().mean >= 0.5);
                let none = row.iter().all(|r| r.separated().mean < 0.5);
                let what = if row.is_empty() {
                    "not run"
                } else if none {
                    "no crossing: uniform or convecting at every ε"
                } else if all {
                    "no crossing: separated at every ε"
                } else {
                    "no rise through ½ (separated only below another ε)"
                };
                let _ = writeln!(s, "| {n} | — | {what} |");
            }
        }
    }
    s
}

/// The report's verdict on the paper's statement: separation above ε ≈ 0.3 for Nσ ≤ 5.
fn paper_statement(plan: &Plan, results: &[PointResult], line: &[(f64, f64, f64, f64)]) -> String {
    let mut s = String::new();
    let low: Vec<&(f64, f64, f64, f64)> = line.iter().filter(|l| l.0 <= 5.0).collect();
    let asked: Vec<f64> = plan.n_sigmas.iter().copied().filter(|&n| n <= 5.0).collect();
    let near = low.iter().filter(|l| l.2 <= 0.4 && l.3 >= 0.2).count();
    let separating: Vec<f64> = plan
        .n_sigmas
        .iter()
        .copied()
        .filter(|&n| results.iter().any(|r| r.point.n_sigma == n && r.phase() == Phase::Separated))
        .collect();
    let _ = writeln!(
        s,
        "\n## \"Separation above ε ≈ 0.3 for Nσ ≤ 5\"\n\n\
         Of the {} values Nσ ≤ 5 mapped, {} have a transition whose range meets [0.2, 0.4], {} have a transition \
         elsewhere and {} have none. **{}**. Separated points occur at Nσ ∈ {{{}}}{}.",
        asked.len(),
        near,
        low.len() - near,
        asked.len() - low.len(),
        if !asked.is_empty() && near == asked.len() { "Holds" } else { "Does not hold as stated" },
        separating.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
        match separating.iter().copied().fold(None, |m: Option<f64>, n| Some(m.map_or(n, |m| m.max(n)))) {
            Some(top) => format!("; the largest Nσ that separates is {top}"),
            None => String::new(),
        }
    );
    s
}

/// The convection rows: Nσ = 6 and 8 against Nσ = 3 at the smallest ε where Nσ = 3 separates.
fn convection(plan: &Plan, results: &[PointResult]) -> String {
    let mut s = String::from("\n## Convection above Nσ = 5\n\n");
    let three =
        results.iter().filter(|r| r.point.n_sigma == 3.0 && r.phase() == Phase::Separated).map(|r| r.point.epsilon);
    let Some(eps) = three.fold(None, |m: Option<f64>, e| Some(m.map_or(e, |m| m.min(e)))) else {
        s.push_str("Nσ = 3 separates at no ε mapped: no reference ε for the comparison.\n");
        return s;
    };
    let _ = writeln!(
        s,
        "At ε = {eps} (the smallest ε where Nσ = 3 separates). Rolls: 1 + sign changes of C(x) between significant \
         columns, per replica; roll width W/rolls.\n\n| Nσ | phase | rolls | roll width (σ) | χ² C | χ² Q | rolling replicas |\n\
         |---|---|---|---|---|---|---|"
    );
    for n in [3.0, 6.0, 8.0] {
        if !plan.n_sigmas.contains(&n) {
            continue;
        }
        let Some(r) = results.iter().find(|r| r.point.n_sigma == n && r.point.epsilon == eps) else { continue };
        let k = r.roll_count();
        let width = if k.mean > 0.0 { format!("{:.0}", PAPER_WIDTH / k.mean) } else { "—".into() };
        let _ = writeln!(
            s,
            "| {n} | {} | {:.1} ± {:.1} | {width} | {:.1} ± {:.1} | {:.1} ± {:.1} | {}/{} |",
            r.phase().name(),
            k.mean,
            k.stderr,
            r.circulation_chi2().mean,
            r.circulation_chi2().stderr,
            r.net_flux_chi2().mean,
            r.net_flux_chi2().stderr,
            r.replicas.iter().filter(|x| rolls(&x.1)).count(),
            r.replicas.len()
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_without_a_restitution_is_refused_when_asked_for_and_skipped_in_the_grid() {
        // e² = 1 − 2√2 ε/(π Nσ): ε = 2 at Nσ = 1 has none.
        let asked = Plan::new(true, vec![2.0], vec![1.0]);
        let err = points(&asked, WallVelocity::Amplitude).unwrap_err().to_string();
        assert!(err.contains("--epsilon") && err.contains('2') && err.contains("e²"), "{err}");
        let mut grid = Plan::new(true, vec![], vec![]);
        grid.epsilons.push(2.0);
        grid.explicit = false;
        // ε = 2 is possible from Nσ = 2 on (ε ≤ π Nσ/(2√2) = 2.22 Nσ/2).
        let (run, skipped) = points(&grid, WallVelocity::Amplitude).unwrap();
        assert_eq!(run.len(), 11);
        assert_eq!(skipped.len(), 1);
        assert_eq!(skipped[0].0, Point { epsilon: 2.0, n_sigma: 1.0 });
        assert!(points(&Plan::new(true, vec![-0.1], vec![]), WallVelocity::Amplitude).is_err());
        assert!(points(&Plan::new(true, vec![], vec![0.0]), WallVelocity::Amplitude).is_err());
    }

    #[test]
    fn rolls_need_closed_streamlines() {
        let flow = |c: f64, q: f64, sig: usize| FlowSummary {
            blocks: 16,
            rolls: 2,
            significant_columns: sig,
            circulation: Estimate::default(),
            circulation_chi2: c,
            columns: 78,
            net_flux_chi2: q,
            roll_width: 312.0,
        };
        assert!(rolls(&flow(10.0, 1.0, 5)));
        assert!(!rolls(&flow(10.0, 8.0, 5)), "a drifting dense region is not a roll");
        assert!(!rolls(&flow(2.0, 1.0, 1)), "noise");
        assert!(!rolls(&flow(10.0, 1.0, 0)));
    }
}
