//! `granular width-threshold`: the smallest box width W_c(ε) at which the bed of a `vibrated_box` scene
//! separates, at several ε, judged against the same widths' uniform bed, with the lateral correlation length of
//! the bed's density fluctuations at every point.
//!
//! **The criterion** (fixed before any run of this study): a point (ε, W) *separates* when the dense fraction —
//! the fraction of columns whose ±20σ-smoothed Ñ exceeds +0.4, averaged over the run after equilibration and over
//! replicas — is at least [`DENSE_FRACTION`] and exceeds the uniform bed's (ε = [`Plan::baseline`], same W) by
//! more than three combined standard errors. A local fraction of columns, not a count of regions: on a uniform
//! bed its expectation does not depend on W (a mean over columns, where "any dense region" is a maximum over
//! them and fires more often in a wider box), and it counts several dense regions as well as one. 0.05 is a
//! third of the paper's separated point (one region of 98.7σ in 624σ, 0.16) and ten times what independent
//! columns give (the smoothed Ñ of a uniform N = 1 bed has a standard deviation of about 0.15, so +0.4 is 2.6 of
//! them, 0.5%). W_c(ε) is the smallest width of the plan from which every wider one separates; ε_c(W) the smallest
//! ε of the plan from which every larger one separates at W.
//!
//! Beside the criterion, every point reports the region detector's fraction of samples with a dense region (with
//! the uniform bed's false-alarm level at the same W), the order parameter, the mean structure factor of the
//! column counts at q ≤ 0.05 and the Ornstein–Zernike correlation length ξ
//! ([`granular::stats::structure`]): the lateral scale over which a density (and with it temperature) perturbation
//! of the uniform bed relaxes, the scale a box must exceed before the instability fits in it.

use super::{Print, box_run, seed_of};
use granular::config::Scene;
use granular::driver::{Job, RunError, Summary, run_jobs, write};
use granular::observe::bed::{BoxReport, BoxSummary, STRUCTURE_Q_FIT, SeriesRow};
use granular::output::svg::{self, Scale, Series};
use granular::scenarios::VibratedBox;
use granular::stats::structure::ornstein_zernike;
use granular::stats::{Estimate, across};
use granular::theory::mapping::PAPER_WIDTH;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The criterion's dense fraction (see the module documentation).
pub const DENSE_FRACTION: f64 = 0.05;
/// Combined standard errors by which a point's dense fraction must exceed the uniform bed's.
pub const ABOVE_BASELINE: f64 = 3.0;

/// The runs: which ε and W, how many replicas, how long.
#[derive(Clone, Debug)]
pub struct Plan {
    /// ε of the points, ascending.
    pub epsilon: Vec<f64>,
    /// Widths W (σ), ascending.
    pub widths: Vec<f64>,
    /// ε of the uniform bed run at every width for the false-alarm levels.
    pub baseline: f64,
    /// Independent replicas per point.
    pub replicas: usize,
    /// Run length, equilibration (averages skip it) and sampling interval.
    pub time: (f64, f64, f64),
}

impl Plan {
    /// The full plan (ε = 0.5, 0.6, 0.75, 1.0; W = 156 … 4992 by doublings; 2 replicas of 4 × 10⁴, averages after
    /// 10⁴), or the `--quick` one (ε = 0.75, W = 156 and 624, 2 replicas of 4000); `epsilon`, `widths` and
    /// `replicas` replace the defaults when given.
    pub fn new(quick: bool, epsilon: Vec<f64>, widths: Vec<f64>, replicas: Option<usize>) -> Plan {
        let sorted = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v.dedup();
            v
        };
        let (eps, w): (&[f64], &[f64]) = if quick {
            (&[0.75], &[156.0, PAPER_WIDTH])
        } else {
            (
                &[0.5, 0.6, 0.75, 1.0],
                &[156.0, 312.0, PAPER_WIDTH, 2.0 * PAPER_WIDTH, 4.0 * PAPER_WIDTH, 8.0 * PAPER_WIDTH],
            )
        };
        Plan {
            epsilon: sorted(if epsilon.is_empty() { eps.to_vec() } else { epsilon }),
            widths: sorted(if widths.is_empty() { w.to_vec() } else { widths }),
            baseline: 0.1,
            replicas: replicas.unwrap_or(2),
            time: if quick { (4000.0, 1000.0, 2.0) } else { (40_000.0, 10_000.0, 2.0) },
        }
    }
}

/// One (ε, W) over its replicas: means across replicas ± their standard error.
#[derive(Clone, Debug)]
pub struct Point {
    /// ε.
    pub epsilon: f64,
    /// W.
    pub width: f64,
    /// The criterion's dense fraction of columns.
    pub dense_fraction: Estimate,
    /// Fraction of samples with a dense region (the region detector).
    pub separated_fraction: Estimate,
    /// The order parameter (first three cosine modes of Ñ).
    pub order: Estimate,
    /// Mean S(q) of the column counts at q ≤ 0.05.
    pub structure_low: Estimate,
    /// The Ornstein–Zernike correlation length ξ (σ), over the replicas whose fit gave one.
    pub correlation_length: Estimate,
    /// Its S(q → 0).
    pub s0: Estimate,
}

/// The study's result: the points, the uniform beds, and the verdicts.
#[derive(Clone, Debug)]
pub struct WidthThreshold {
    /// Every (ε, W), ε-major.
    pub points: Vec<Point>,
    /// The uniform bed at every W.
    pub baseline: Vec<Point>,
    /// W_c per ε of the plan (None: no width of the plan from which every wider one separates).
    pub threshold: Vec<(f64, Option<f64>)>,
    /// ε_c per W of the plan (None: no ε of the plan from which every larger one separates).
    pub transition: Vec<(f64, Option<f64>)>,
}

impl Point {
    /// Does this point separate, against the uniform bed `baseline` at the same W?
    pub fn separates(&self, baseline: &Point) -> bool {
        let combined = self.dense_fraction.stderr.hypot(baseline.dense_fraction.stderr);
        self.dense_fraction.mean >= DENSE_FRACTION
            && self.dense_fraction.mean - baseline.dense_fraction.mean > ABOVE_BASELINE * combined
    }
}

fn name(epsilon: f64, width: f64, replica: usize) -> String {
    format!("eps_{epsilon}/w_{width}/r{replica}")
}

/// Every run of the plan, the uniform beds' first, widest first within each ε (the longest runs start first).
fn jobs(reference: &VibratedBox, plan: &Plan, out: &Path) -> Result<Vec<Job>, RunError> {
    let (time, equilibrate, every) = plan.time;
    let mut jobs = vec![];
    for &e in std::iter::once(&plan.baseline).chain(&plan.epsilon) {
        for &w in plan.widths.iter().rev() {
            let scenario = VibratedBox { epsilon: e, width: w, height: None, cell_size: None, ..reference.clone() };
            for k in 0..plan.replicas {
                let name = name(e, w, k);
                jobs.push(Job {
                    scene: Scene::from_scenario(seed_of(&name), &scenario, box_run(time, equilibrate, every), &name)?,
                    scene_path: PathBuf::from(&name),
                    marker: serde_json::json!({ "epsilon": e, "width": w, "replica": k }),
                    dir: out.join(&name),
                    label: name,
                    checkpointing: Default::default(),
                });
            }
        }
    }
    Ok(jobs)
}

/// One point from its runs; the Ornstein–Zernike fit is redone from each run's `structure_factor.csv`, so a
/// continued study applies the current fit to runs written before it.
pub(super) fn point(epsilon: f64, width: f64, runs: &[Summary], dirs: &[PathBuf]) -> Result<Point, RunError> {
    point_and_series(epsilon, width, runs, dirs).map(|(point, _)| point)
}

/// [`point`], and each run's `series.csv` rows, read in the same pass over the runs' reports.
pub(super) fn point_and_series(
    epsilon: f64,
    width: f64,
    runs: &[Summary],
    dirs: &[PathBuf],
) -> Result<(Point, Vec<Vec<SeriesRow>>), RunError> {
    let mut series = Vec::with_capacity(runs.len());
    let mut boxes: Vec<BoxSummary> = runs
        .iter()
        .map(|s| s.box_results())
        .collect::<Option<_>>()
        .ok_or_else(|| RunError::CheckFailed(format!("ε = {epsilon}, W = {width}: a run has no box entry")))?;
    for (b, dir) in boxes.iter_mut().zip(dirs) {
        let report = BoxReport::read(dir, b)?;
        b.ornstein_zernike = ornstein_zernike(&report.structure_factor, STRUCTURE_Q_FIT);
        series.push(report.series);
    }
    let of = |f: &dyn Fn(&BoxSummary) -> Option<f64>| across(boxes.iter().filter_map(f).filter(|x| x.is_finite()));
    let point = Point {
        epsilon,
        width,
        dense_fraction: of(&|b| Some(b.dense_fraction.mean)),
        separated_fraction: of(&|b| Some(b.separated_fraction.mean)),
        order: of(&|b| Some(b.order_parameter.mean)),
        structure_low: of(&|b| b.structure_factor_low.map(|s| s.mean)),
        correlation_length: of(&|b| b.ornstein_zernike.map(|o| o.xi.mean)),
        s0: of(&|b| b.ornstein_zernike.map(|o| o.s0.mean)),
    };
    Ok((point, series))
}

/// The smallest `x` from which every larger one passes (None when the largest does not).
fn first_of_tail(passes: &[(f64, bool)]) -> Option<f64> {
    let tail = passes.iter().rev().take_while(|(_, p)| *p).count();
    (tail > 0).then(|| passes[passes.len() - tail].0)
}

/// Run (or continue) every point of the plan and write `width_threshold.csv`, `.svg` and `.md` to `out`.
pub fn width_threshold(
    reference: &VibratedBox,
    plan: &Plan,
    out: &Path,
    print: Print,
) -> Result<WidthThreshold, RunError> {
    let jobs = jobs(reference, plan, out)?;
    print(&format!(
        "width threshold: ε = {:?} (uniform bed at ε = {}), W = {:?}, {} replicas of {} time units",
        plan.epsilon, plan.baseline, plan.widths, plan.replicas, plan.time.0
    ));
    let summaries = run_jobs(&jobs)?;
    let mut all = vec![];
    let mut k = 0;
    for &e in std::iter::once(&plan.baseline).chain(&plan.epsilon) {
        for &w in plan.widths.iter().rev() {
            let dirs: Vec<PathBuf> = jobs[k..k + plan.replicas].iter().map(|j| j.dir.clone()).collect();
            all.push(point(e, w, &summaries[k..k + plan.replicas], &dirs)?);
            k += plan.replicas;
        }
    }
    let by = |e: f64| {
        let mut v: Vec<Point> = all.iter().filter(|p| p.epsilon == e).cloned().collect();
        v.sort_by(|a, b| a.width.total_cmp(&b.width));
        v
    };
    let baseline = by(plan.baseline);
    let points: Vec<Point> = plan.epsilon.iter().flat_map(|&e| by(e)).collect();
    let base_at = |w: f64| baseline.iter().find(|b| b.width == w).expect("a uniform bed at every width");
    let threshold = plan
        .epsilon
        .iter()
        .map(|&e| {
            let passes: Vec<(f64, bool)> =
                points.iter().filter(|p| p.epsilon == e).map(|p| (p.width, p.separates(base_at(p.width)))).collect();
            (e, first_of_tail(&passes))
        })
        .collect();
    let transition = plan
        .widths
        .iter()
        .map(|&w| {
            let passes: Vec<(f64, bool)> =
                points.iter().filter(|p| p.width == w).map(|p| (p.epsilon, p.separates(base_at(w)))).collect();
            (w, first_of_tail(&passes))
        })
        .collect();
    let result = WidthThreshold { points, baseline, threshold, transition };
    write_files(&result, plan, out)?;
    for line in table(&result).lines() {
        print(line);
    }
    Ok(result)
}

fn pm(e: &Estimate, digits: usize) -> String {
    match (e.mean.is_finite(), e.stderr.is_finite()) {
        (true, true) => format!("{:.*} ± {:.*}", digits, e.mean, digits, e.stderr),
        (true, false) => format!("{:.*} (one replica)", digits, e.mean),
        _ => "—".into(),
    }
}

fn table(r: &WidthThreshold) -> String {
    let base_at = |w: f64| r.baseline.iter().find(|b| b.width == w);
    let mut s = String::from(
        "| ε | W | dense fraction | separates | with a dense region | order | S(q ≤ 0.05) | ξ (σ) |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for p in r.baseline.iter().chain(&r.points) {
        let verdict = match base_at(p.width) {
            Some(b) if b.epsilon != p.epsilon => {
                if p.separates(b) {
                    "yes"
                } else {
                    "no"
                }
            }
            _ => "uniform bed",
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {verdict} | {} | {} | {} | {} |",
            p.epsilon,
            p.width,
            pm(&p.dense_fraction, 4),
            pm(&p.separated_fraction, 3),
            pm(&p.order, 3),
            pm(&p.structure_low, 2),
            if verdict == "yes" { "—".into() } else { pm(&p.correlation_length, 1) },
        );
    }
    let show = |x: Option<f64>| x.map_or("none in the plan".to_string(), |x| x.to_string());
    s.push_str("\n| ε | W_c (smallest W from which every wider box separates) |\n|---|---|\n");
    for (e, w) in &r.threshold {
        let _ = writeln!(s, "| {e} | {} |", show(*w));
    }
    s.push_str("\n| W | ε_c (smallest ε from which every larger one separates) |\n|---|---|\n");
    for (w, e) in &r.transition {
        let _ = writeln!(s, "| {w} | {} |", show(*e));
    }
    s
}

fn write_files(r: &WidthThreshold, plan: &Plan, out: &Path) -> Result<(), RunError> {
    let mut csv = String::from(
        "epsilon,width,replicas,uniform_baseline,separates,dense_fraction,dense_fraction_stderr,separated_fraction,\
         separated_fraction_stderr,order_parameter,order_parameter_stderr,structure_factor_low,\
         structure_factor_low_stderr,correlation_length,correlation_length_stderr,s0,s0_stderr\n",
    );
    let base_at = |w: f64| r.baseline.iter().find(|b| b.width == w);
    for p in r.baseline.iter().chain(&r.points) {
        let is_base = p.epsilon == plan.baseline;
        let separates =
            if is_base { String::new() } else { base_at(p.width).is_some_and(|b| p.separates(b)).to_string() };
        let _ = write!(csv, "{},{},{},{is_base},{separates}", p.epsilon, p.width, plan.replicas);
        for e in [&p.dense_fraction, &p.separated_fraction, &p.order, &p.structure_low, &p.correlation_length, &p.s0] {
            let _ = write!(csv, ",{},{}", e.mean, e.stderr);
        }
        csv.push('\n');
    }
    write(&out.join("width_threshold.csv"), csv.as_bytes())?;
    // (label, W, dense fraction, its error) per ε.
    type Curve = (String, Vec<f64>, Vec<f64>, Vec<f64>);
    let curves: Vec<Curve> = std::iter::once(plan.baseline)
        .chain(plan.epsilon.iter().copied())
        .map(|e| {
            let v: Vec<&Point> = r.baseline.iter().chain(&r.points).filter(|p| p.epsilon == e).collect();
            let label = if e == plan.baseline { format!("ε = {e} (uniform bed)") } else { format!("ε = {e}") };
            (
                label,
                v.iter().map(|p| p.width).collect(),
                v.iter().map(|p| p.dense_fraction.mean).collect(),
                v.iter().map(|p| p.dense_fraction.stderr).collect(),
            )
        })
        .collect();
    let (lo, hi) = (plan.widths[0], plan.widths[plan.widths.len() - 1]);
    let mut series: Vec<Series> = curves.iter().map(|(l, x, y, e)| Series::with_err(l, x, y, e)).collect();
    let level = [DENSE_FRACTION, DENSE_FRACTION];
    let ends = [lo, hi];
    series.push(Series::new("criterion: dense fraction 0.05", &ends, &level));
    let plot = svg::line_plot(
        "Dense fraction of columns against the box width",
        "W (σ)",
        "fraction of columns with smoothed Ñ > 0.4",
        &series,
        Scale::Log,
        Scale::Linear,
    );
    write(&out.join("width_threshold.svg"), plot.as_bytes())?;
    let md = format!(
        "# Width threshold\n\n{} replicas per point; runs of {} time units, averages after {}, samples every {}. \
         A point separates when its dense fraction is at least {DENSE_FRACTION} and exceeds the uniform bed's \
         (ε = {}, same W) by more than {ABOVE_BASELINE} combined standard errors (criterion fixed before the runs; \
         `granular_app::studies::width`). \"with a dense region\" is the region detector's fraction of samples, whose \
         uniform-bed value is its false-alarm level at that W; ξ is the Ornstein–Zernike correlation length of the \
         column counts (fit over q ≤ 0.5; — where the bed separates or no length is resolved).\n\n{}",
        plan.replicas,
        plan.time.0,
        plan.time.1,
        plan.time.2,
        plan.baseline,
        table(r)
    );
    write(&out.join("width_threshold.md"), md.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(mean: f64, stderr: f64) -> Estimate {
        Estimate { mean, stderr, tau_int: 0.5, samples: 2 }
    }

    fn p(epsilon: f64, dense: Estimate) -> Point {
        let nan = at(f64::NAN, f64::NAN);
        Point {
            epsilon,
            width: 624.0,
            dense_fraction: dense,
            separated_fraction: nan,
            order: nan,
            structure_low: nan,
            correlation_length: nan,
            s0: nan,
        }
    }

    #[test]
    fn a_point_separates_above_the_level_and_clear_of_the_uniform_bed() {
        let base = p(0.1, at(0.005, 0.001));
        assert!(p(0.75, at(0.16, 0.01)).separates(&base));
        // Below the level, however clear of the baseline.
        assert!(!p(0.5, at(0.04, 0.001)).separates(&base));
        // Above the level but within three combined errors of a noisy uniform bed.
        assert!(!p(0.5, at(0.06, 0.01)).separates(&p(0.1, at(0.04, 0.01))));
    }

    #[test]
    fn the_threshold_is_where_every_larger_value_passes() {
        assert_eq!(first_of_tail(&[(156.0, false), (312.0, true), (624.0, true)]), Some(312.0));
        // A pass below a failure does not count.
        assert_eq!(first_of_tail(&[(156.0, true), (312.0, false), (624.0, true)]), Some(624.0));
        assert_eq!(first_of_tail(&[(156.0, true), (312.0, false)]), None);
    }
}
