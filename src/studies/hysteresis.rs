//! `granular hysteresis`: quasi-static ramps in ε of the paper's bed, down from a separated bed and up from a
//! uniform one, the bed carried from step to step (each step starts from the previous step's last snapshot, its
//! discs lifted by 2a so that none starts inside the base at the new phase), and the waiting time until a
//! uniform bed first holds a dense region at fixed ε (censored at the run length). A window of ε where the down
//! ramp stays separated and the up ramp stays uniform is a metastable (hysteresis) window; a waiting time that
//! grows past the run length says ε_c of a fixed-length run is a property of the run length, not of the bed.

use super::{Print, box_run, seed_of};
use granular::config::{Placement, Scene};
use granular::driver::{Job, RunError, Summary, run_jobs, write};
use granular::observe::bed::{BoxReport, SeriesRow};
use granular::output::svg::{self, Scale, Series};
use granular::output::xyz;
use granular::scenarios::VibratedBox;
use granular::stats::{Estimate, across};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The ramps and waiting-time runs.
#[derive(Clone, Debug)]
pub struct Plan {
    /// ε of the down ramp, in order (the up ramp runs them in reverse).
    pub ramp: Vec<f64>,
    /// Length of each ramp step, and the time averages skip at its start.
    pub step: (f64, f64),
    /// ε of the waiting-time runs, and their length.
    pub waiting: (Vec<f64>, f64),
    /// Independent replicas (chains for the ramps).
    pub replicas: usize,
    /// Sampling interval.
    pub sample_every: f64,
}

impl Plan {
    /// The full plan (ε 1.0 → 0.4 in steps of 0.05 near the transition, 2 × 10⁴ per step, 4 replicas; waiting
    /// times at ε = 0.5, 0.55, 0.6, 0.65 over 5 × 10⁴), or the `--quick` one.
    pub fn new(quick: bool, replicas: Option<usize>) -> Plan {
        if quick {
            Plan {
                ramp: vec![1.0, 0.75, 0.5],
                step: (3000.0, 1000.0),
                waiting: (vec![0.6], 4000.0),
                replicas: replicas.unwrap_or(2),
                sample_every: 10.0,
            }
        } else {
            Plan {
                ramp: vec![1.0, 0.85, 0.75, 0.7, 0.65, 0.6, 0.55, 0.5, 0.45, 0.4],
                step: (20_000.0, 5000.0),
                waiting: (vec![0.5, 0.55, 0.6, 0.65], 50_000.0),
                replicas: replicas.unwrap_or(4),
                sample_every: 10.0,
            }
        }
    }
}

/// One ramp step over its replicas.
#[derive(Clone, Debug)]
pub struct Step {
    /// "down" or "up".
    pub direction: &'static str,
    /// ε of the step.
    pub epsilon: f64,
    /// Fraction of samples holding a dense region, across replicas.
    pub separated: Estimate,
    /// Order parameter, across replicas.
    pub order: Estimate,
}

/// The waiting time of one replica at one ε: the first sample holding a dense region, or `None` (censored).
#[derive(Clone, Debug)]
pub struct Waiting {
    /// ε.
    pub epsilon: f64,
    /// Per replica, the time of the first dense region (None: none within the run).
    pub times: Vec<Option<f64>>,
    /// The run length (the censoring time).
    pub length: f64,
}

fn scenario(base: &VibratedBox, epsilon: f64) -> VibratedBox {
    VibratedBox { epsilon, ..base.clone() }
}

fn job(scene: Scene, name: String, out: &Path) -> Job {
    Job {
        scene,
        scene_path: PathBuf::from(&name),
        marker: serde_json::json!({ "run": name }),
        dir: out.join(&name),
        label: name,
        checkpointing: Default::default(),
    }
}

/// The last snapshot of a finished step, written again with every disc lifted by `lift` as the next step's start.
fn carry(from: &Path, to: &Path, lift: f64) -> Result<PathBuf, RunError> {
    let snaps = from.join("snapshots");
    let last = std::fs::read_dir(&snaps)
        .map_err(|e| RunError::CheckFailed(format!("{}: {e}", snaps.display())))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "xyz"))
        .max()
        .ok_or_else(|| RunError::CheckFailed(format!("{}: no snapshot to carry", snaps.display())))?;
    let frame = xyz::read(&last).map_err(|e| RunError::CheckFailed(format!("{}: {e}", last.display())))?;
    let vel = frame.vel.clone().unwrap_or_else(|| vec![[0.0; 2]; frame.pos.len()]);
    let radius = frame.radius.clone().unwrap_or_else(|| vec![0.5; frame.pos.len()]);
    let info =
        xyz::FrameInfo { time: 0.0, pair_collisions: 0, origin: [0.0; 2], length: [0.0; 2], periodic: [false; 2] };
    let text = xyz::format_frame(frame.pos.len(), &info, |i| {
        ([frame.pos[i][0], frame.pos[i][1] + lift], vel[i], radius[i], 1.0)
    });
    let path = to.join("start.xyz");
    write(&path, text.as_bytes())?;
    Ok(path)
}

/// Start `scene` from the last snapshot of the finished step `previous` (see [`carry`]), written into the step's
/// own folder `dir` and named relative to it, so that the step's config.toml (and the done check that compares
/// it) does not depend on where the output folder lives.
fn start_from(scene: &mut Scene, previous: &Path, dir: PathBuf, lift: f64) -> Result<(), RunError> {
    std::fs::create_dir_all(&dir).map_err(|e| RunError::CheckFailed(format!("{}: {e}", dir.display())))?;
    let start = carry(previous, &dir, lift)?;
    scene.particles[0].placement = Placement::Xyz(PathBuf::from(start.file_name().unwrap_or_default()));
    scene.base_dir = dir;
    Ok(())
}

/// The ramps, step by step (all chains of a step in parallel), then the waiting-time runs; writes
/// `hysteresis.csv`, `waiting.csv`, `hysteresis.svg` and `hysteresis.md` to `out`.
pub fn hysteresis(
    base: &VibratedBox,
    plan: &Plan,
    out: &Path,
    print: Print,
) -> Result<(Vec<Step>, Vec<Waiting>), RunError> {
    let lift = 2.0 * base.derive()?.amplitude + 1e-3;
    let up: Vec<f64> = plan.ramp.iter().rev().copied().collect();
    let ramps = [("down", plan.ramp.clone()), ("up", up)];
    let mut steps = vec![];
    for k in 0..plan.ramp.len() {
        let mut jobs = vec![];
        for (direction, eps) in &ramps {
            for r in 0..plan.replicas {
                let name = format!("{direction}/r{r}/step_{k:02}_eps_{}", eps[k]);
                let mut scene = Scene::from_scenario(
                    seed_of(&name),
                    &scenario(base, eps[k]),
                    box_run(plan.step.0, plan.step.1, plan.sample_every),
                    &name,
                )?;
                if k > 0 {
                    let previous = out.join(format!("{direction}/r{r}/step_{:02}_eps_{}", k - 1, eps[k - 1]));
                    start_from(&mut scene, &previous, out.join(&name), lift)?;
                }
                jobs.push(job(scene, name, out));
            }
        }
        print(&format!(
            "ramp step {} of {}: ε = {} (down), {} (up)",
            k + 1,
            plan.ramp.len(),
            ramps[0].1[k],
            ramps[1].1[k]
        ));
        let summaries = run_jobs(&jobs)?;
        for (d, (direction, eps)) in ramps.iter().enumerate() {
            let mine = &summaries[d * plan.replicas..(d + 1) * plan.replicas];
            steps.push(step(direction, eps[k], mine)?);
        }
    }
    let (eps, length) = &plan.waiting;
    let mut jobs = vec![];
    for &e in eps {
        for r in 0..plan.replicas {
            let name = format!("waiting/eps_{e}/r{r}");
            let scene = Scene::from_scenario(
                seed_of(&name),
                &scenario(base, e),
                box_run(*length, 0.0, plan.sample_every),
                &name,
            )?;
            jobs.push(job(scene, name, out));
        }
    }
    print(&format!("waiting times: ε = {eps:?}, {} replicas, {length} time units each", plan.replicas));
    let summaries = run_jobs(&jobs)?;
    let mut waiting = vec![];
    for (k, &e) in eps.iter().enumerate() {
        let mut times = vec![];
        for (r, summary) in summaries[k * plan.replicas..(k + 1) * plan.replicas].iter().enumerate() {
            let dir = out.join(format!("waiting/eps_{e}/r{r}"));
            let no_box = || RunError::CheckFailed(format!("{}: no box entry", dir.display()));
            let report = BoxReport::read(&dir, &summary.box_results().ok_or_else(no_box)?)?;
            times.push(first_separation(&report.series, plan.sample_every));
        }
        waiting.push(Waiting { epsilon: e, times, length: *length });
    }
    write_files(&steps, &waiting, plan, out)?;
    for line in table(&steps, &waiting).lines() {
        print(line);
    }
    Ok((steps, waiting))
}

/// Settling of a random start, skipped before a waiting time is looked for.
const SETTLING: f64 = 1000.0;
/// The window over which a bed counts as separated.
const WINDOW: f64 = 2000.0;

/// The waiting time of one run: the start of the first window of [`WINDOW`] time units after [`SETTLING`] in
/// which at least half the samples hold a dense region (the replica criterion of `reproduce`, applied to a
/// window), or `None` when no such window ends within the run.
fn first_separation(series: &[SeriesRow], every: f64) -> Option<f64> {
    let width = (WINDOW / every).round() as usize;
    let start = series.iter().position(|row| row.time >= SETTLING)?;
    let dense: Vec<bool> = series[start..].iter().map(|row| row.dense_regions >= 1.0).collect();
    (0..dense.len().saturating_sub(width))
        .find(|&i| 2 * dense[i..i + width].iter().filter(|&&d| d).count() >= width)
        .map(|i| series[start + i].time)
}

fn step(direction: &'static str, epsilon: f64, runs: &[Summary]) -> Result<Step, RunError> {
    let boxes: Vec<_> = runs
        .iter()
        .map(|s| s.box_results())
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| RunError::CheckFailed(format!("{direction} ε = {epsilon}: a run has no box entry")))?;
    Ok(Step {
        direction,
        epsilon,
        separated: across(boxes.iter().map(|b| b.separated_fraction.mean)),
        order: across(boxes.iter().map(|b| b.order_parameter.mean)),
    })
}

fn table(steps: &[Step], waiting: &[Waiting]) -> String {
    let mut s = String::from(
        "| ε | down: separated fraction | down: order | up: separated fraction | up: order |\n|---|---|---|---|---|\n",
    );
    let pm = |e: &Estimate| format!("{:.3} ± {:.3}", e.mean, e.stderr);
    let mut eps: Vec<f64> = steps.iter().map(|s| s.epsilon).collect();
    eps.sort_by(|a, b| b.total_cmp(a));
    eps.dedup();
    for e in eps {
        let find = |d: &str| steps.iter().find(|s| s.direction == d && s.epsilon == e);
        let (dn, up) = (find("down"), find("up"));
        let cell = |x: Option<&Step>, f: fn(&Step) -> &Estimate| x.map_or("—".into(), |x| pm(f(x)));
        let _ = writeln!(
            s,
            "| {e} | {} | {} | {} | {} |",
            cell(dn, |x| &x.separated),
            cell(dn, |x| &x.order),
            cell(up, |x| &x.separated),
            cell(up, |x| &x.order)
        );
    }
    s.push_str("\n| ε | waiting time per replica: start of the first 2000-unit window after t = 1000 with a dense region in half its samples (> L: none in the run) |\n|---|---|\n");
    for w in waiting {
        let cells: Vec<String> =
            w.times.iter().map(|t| t.map_or(format!("> {}", w.length), |t| format!("{t}"))).collect();
        let _ = writeln!(s, "| {} | {} |", w.epsilon, cells.join(", "));
    }
    s
}

fn write_files(steps: &[Step], waiting: &[Waiting], plan: &Plan, out: &Path) -> Result<(), RunError> {
    let mut csv = String::from(
        "direction,epsilon,separated_fraction,separated_fraction_stderr,order_parameter,order_parameter_stderr\n",
    );
    for s in steps {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{}",
            s.direction, s.epsilon, s.separated.mean, s.separated.stderr, s.order.mean, s.order.stderr
        );
    }
    write(&out.join("hysteresis.csv"), csv.as_bytes())?;
    let mut csv = String::from("epsilon,replica,first_dense_time,censored,run_length\n");
    for w in waiting {
        for (r, t) in w.times.iter().enumerate() {
            let _ = writeln!(csv, "{},{r},{},{},{}", w.epsilon, t.unwrap_or(w.length), t.is_none(), w.length);
        }
    }
    write(&out.join("waiting.csv"), csv.as_bytes())?;
    let pick = |d: &str| -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let mut v: Vec<&Step> = steps.iter().filter(|s| s.direction == d).collect();
        v.sort_by(|a, b| a.epsilon.total_cmp(&b.epsilon));
        (
            v.iter().map(|s| s.epsilon).collect(),
            v.iter().map(|s| s.separated.mean).collect(),
            v.iter().map(|s| s.separated.stderr).collect(),
        )
    };
    let (dx, dy, de) = pick("down");
    let (ux, uy, ue) = pick("up");
    let plot = svg::line_plot(
        "Quasi-static ramps in ε (the bed carried from step to step)",
        "ε",
        "fraction of samples with a dense region",
        &[
            Series::with_err("down from a separated bed", &dx, &dy, &de),
            Series::with_err("up from a uniform bed", &ux, &uy, &ue),
        ],
        Scale::Linear,
        Scale::Linear,
    );
    write(&out.join("hysteresis.svg"), plot.as_bytes())?;
    let md = format!(
        "# Hysteresis and waiting times\n\n{} replicas; ramp steps of {} time units (averages after {}), samples every {}; \
         waiting-time runs of {} from a uniform (random) start.\n\n{}",
        plan.replicas,
        plan.step.0,
        plan.step.1,
        plan.sample_every,
        plan.waiting.1,
        table(steps, waiting)
    );
    write(&out.join("hysteresis.md"), md.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(dense: impl Fn(f64) -> bool) -> Vec<SeriesRow> {
        (0..1000)
            .map(|k| 10.0 * k as f64)
            .map(|time| SeriesRow {
                time,
                order_parameter: 0.0,
                dense_regions: if dense(time) { 1.0 } else { 0.0 },
                region_width: 0.0,
                dense_level: 0.0,
                dilute_level: 0.0,
                interface: 0.0,
                first_mode: 0.0,
                horizontal_temperature: 0.0,
            })
            .collect()
    }

    #[test]
    fn the_waiting_time_is_the_first_window_mostly_separated_after_settling() {
        // Separated from t = 4000 on: the first window with half its samples dense starts 1000 earlier.
        assert_eq!(first_separation(&series(|t| t >= 4000.0), 10.0), Some(3000.0));
        // A dense flash during settling, and isolated dense samples later, do not count.
        assert_eq!(first_separation(&series(|t| t < 900.0 || (t as u64 / 10) % 5 == 0), 10.0), None);
        // Never separated: censored.
        assert_eq!(first_separation(&series(|_| false), 10.0), None);
    }
}
