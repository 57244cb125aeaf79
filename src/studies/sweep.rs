//! `granular sweep SWEEP.toml` and `granular collect DIR`: a grid or list of `--set` overrides × replicas, one
//! directory per run, in parallel, resumable, and shardable across a cluster's job array.
//!
//! ```toml
//! scene = "../scenes/paper.toml"   # relative to the sweep file
//! seed = 7                         # master seed: each run's seed derives from it, the point and the replica
//! replicas = 4
//! set = ["run.time=2000.0"]        # overrides for every run
//! [grid]                           # the Cartesian product of these values (keys in sorted order) ...
//! "scenario.epsilon" = [0.2, 0.75]
//! "scenario.base" = [{ type = "vibrating_base" }, { type = "thermal_base" }]   # any TOML values
//! # ... or instead an explicit list of points:
//! # points = [["scenario.epsilon=0.2"], ["scenario.epsilon=0.75", "run.time=4000.0"]]
//! ```
//!
//! Run k (points in order, replicas innermost) writes `DIR/run_NNNNN/` with the usual run files, its signac state
//! point `signac_statepoint.json` first and `done.json` last; a re-launch skips runs whose `done.json` exists. With
//! `layout = "signac"` in the sweep file the folders are a signac workspace instead, `DIR/workspace/<job id>/`
//! beside `DIR/.signac/config`, so `signac.get_project(DIR)` lists every run by its parameters. `--shard i/n` runs the runs with k mod n = i; without it,
//! the Slurm array variables pick the shard when set.

use super::Print;
use granular::config::{Scene, SetValue, from_text};
use granular::driver::{Job, RunError, Summary, interrupt, run_jobs};
use granular::output::write_atomic;
use granular::types::ConfigError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    scene: PathBuf,
    #[serde(default = "one")]
    seed: u64,
    #[serde(default = "one")]
    replicas: u64,
    #[serde(default)]
    set: Vec<String>,
    #[serde(default)]
    grid: BTreeMap<String, Vec<SetValue>>,
    #[serde(default)]
    points: Vec<Vec<String>>,
    #[serde(default)]
    layout: Layout,
}

/// Where a sweep's runs go.
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(rename_all = "lowercase")]
enum Layout {
    /// `DIR/run_NNNNN/`.
    #[default]
    Runs,
    /// `DIR/workspace/<signac job id>/` and `DIR/.signac/config`.
    Signac,
}

fn one() -> u64 {
    1
}

/// One run of a sweep.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PlannedRun {
    /// The run's index (its folder is `run_NNNNN`).
    pub run: usize,
    /// The grid or list point.
    pub point: usize,
    /// The replica at that point.
    pub replica: u64,
    /// The run's seed, derived from the master seed, the point and the replica.
    pub seed: u64,
    /// The point's overrides (the sweep-wide ones come first when the run is loaded).
    pub overrides: Vec<String>,
}

fn invalid(key: &str, value: impl std::fmt::Display, allowed: &str) -> RunError {
    ConfigError::invalid(key, value, allowed).into()
}

fn load(path: &Path) -> Result<(SweepFile, PathBuf), RunError> {
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io { path: path.to_path_buf(), source })?;
    let sweep: SweepFile = from_text(&text, &path.display().to_string())?;
    if sweep.replicas == 0 || sweep.replicas > 1_000_000 {
        return Err(invalid("replicas", sweep.replicas, "1 to 10⁶ replicas"));
    }
    if !sweep.grid.is_empty() && !sweep.points.is_empty() {
        return Err(invalid("grid", "(with points)", "either [grid] or points, not both"));
    }
    if let Some((k, _)) = sweep.grid.iter().find(|(_, v)| v.is_empty()) {
        return Err(invalid(&format!("grid.\"{k}\""), "[]", "at least one value"));
    }
    let scene = path.parent().unwrap_or(Path::new(".")).join(&sweep.scene);
    Ok((sweep, scene))
}

/// Expand the sweep into its runs, in order.
fn plan(sweep: &SweepFile) -> Vec<PlannedRun> {
    let points: Vec<Vec<String>> = if !sweep.points.is_empty() {
        sweep.points.clone()
    } else {
        let mut acc: Vec<Vec<String>> = vec![vec![]];
        for (key, values) in &sweep.grid {
            acc = acc
                .into_iter()
                .flat_map(|p| {
                    values.iter().map(move |v| {
                        let mut q = p.clone();
                        q.push(format!("{key}={v}"));
                        q
                    })
                })
                .collect();
        }
        acc
    };
    let mut runs = vec![];
    for (point, overrides) in points.into_iter().enumerate() {
        for replica in 0..sweep.replicas {
            runs.push(PlannedRun {
                run: runs.len(),
                point,
                replica,
                seed: super::derive_seed(sweep.seed, point, replica),
                overrides: overrides.clone(),
            });
        }
    }
    runs
}

/// Shard `i/n` from the flag, else from Slurm's array variables, else the whole sweep (0/1).
pub(crate) fn shard(flag: Option<&str>) -> Result<(usize, usize), RunError> {
    let parse = |text: &str, key: &str| -> Result<(usize, usize), RunError> {
        let bad = || invalid(key, text, "i/n with 0 ≤ i < n");
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (i, n): (usize, usize) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if n == 0 || i >= n {
            return Err(bad());
        }
        Ok((i, n))
    };
    if let Some(f) = flag {
        return parse(f, "--shard");
    }
    let var = |k: &str| std::env::var(k).ok().and_then(|v| v.trim().parse::<usize>().ok());
    match (var("SLURM_ARRAY_TASK_ID"), var("SLURM_ARRAY_TASK_COUNT")) {
        (Some(id), Some(count)) => {
            let min = var("SLURM_ARRAY_TASK_MIN").unwrap_or(0);
            parse(&format!("{}/{count}", id.saturating_sub(min)), "SLURM_ARRAY_TASK_ID")
        }
        _ => Ok((0, 1)),
    }
}

/// A run's folder and its state point, by the sweep's layout.
fn run_dir(out: &Path, sweep: &SweepFile, r: &PlannedRun) -> Result<(PathBuf, serde_json::Value), RunError> {
    let set: Vec<String> = sweep.set.iter().chain(&r.overrides).cloned().collect();
    let sp = super::signac::statepoint(&set, sweep.seed, r.replica)?;
    let dir = match sweep.layout {
        Layout::Runs => out.join(format!("run_{:05}", r.run)),
        Layout::Signac => out.join("workspace").join(super::signac::job_id(&sp)),
    };
    Ok((dir, sp))
}

/// The runs among `runs` whose folders `only` names (a path by its last part); a name that is no run's is refused.
fn only(runs: Vec<PlannedRun>, only: &[String], out: &Path, sweep: &SweepFile) -> Result<Vec<PlannedRun>, RunError> {
    let named = |d: &Path| d.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
    let folders: Vec<String> =
        runs.iter().map(|r| run_dir(out, sweep, r).map(|(d, _)| named(&d))).collect::<Result<_, _>>()?;
    let wanted: Vec<String> = only.iter().map(|w| named(Path::new(w))).collect();
    if let Some(k) = wanted.iter().position(|w| !folders.contains(w)) {
        return Err(invalid("--only", &only[k], "the folder of one of this shard's runs (run_NNNNN or a job id)"));
    }
    Ok(runs.into_iter().zip(folders).filter_map(|(r, f)| wanted.contains(&f).then_some(r)).collect())
}

/// The runs' jobs in their folders, each folder's state point written first (and a signac layout's config).
fn jobs(
    runs: &[PlannedRun],
    scenes: Vec<Scene>,
    out: &Path,
    sweep: &SweepFile,
    scene_path: &Path,
) -> Result<Vec<Job>, RunError> {
    let write =
        |p: PathBuf, bytes: &[u8]| write_atomic(&p, bytes).map_err(|source| RunError::Write { path: p, source });
    if sweep.layout == Layout::Signac {
        write(out.join(".signac/config"), b"schema_version = 2\n")?;
    }
    let mut jobs = vec![];
    for (r, scene) in runs.iter().zip(scenes) {
        let (dir, sp) = run_dir(out, sweep, r)?;
        write(dir.join("signac_statepoint.json"), super::signac::python_json(&sp).as_bytes())?;
        jobs.push(Job {
            label: format!("run_{:05}", r.run),
            scene,
            dir,
            scene_path: scene_path.to_path_buf(),
            marker: serde_json::to_value(r).expect("a planned run serialises"),
            checkpointing: Default::default(),
        });
    }
    Ok(jobs)
}

/// Which of a sweep's runs to do, and how.
#[derive(Clone, Debug, Default)]
pub struct Options<'a> {
    /// `--shard i/n` (default: the Slurm array variables, else all runs).
    pub shard: Option<&'a str>,
    /// Threads (0: all cores).
    pub threads: usize,
    /// Print the runs instead of running them.
    pub list: bool,
    /// Create the runs' folders with their state points (and a signac layout's `.signac/config`) and stop: for a
    /// workflow tool (signac, row) that starts the runs itself.
    pub init: bool,
    /// Only the runs whose folders are named here (`run_00003` or a signac job id; a path's last part counts):
    /// what row passes an action as `{directories}`.
    pub only: &'a [String],
}

/// Run (or, with `list`, print; with `init`, only create the folders of) this shard's runs of the sweep into `out`.
pub fn sweep(path: &Path, out: Option<PathBuf>, options: &Options, print: Print) -> Result<(), RunError> {
    let (sweep, scene_path) = load(path)?;
    let out = out.unwrap_or_else(|| granular::driver::default_out(path, "sweep"));
    let (i, n) = shard(options.shard)?;
    let mut runs: Vec<PlannedRun> = plan(&sweep).into_iter().filter(|r| r.run % n == i).collect();
    if !options.only.is_empty() {
        runs = only(runs, options.only, &out, &sweep)?;
    }
    // Every run's scene must load before any starts.
    let mut scenes = vec![];
    for r in &runs {
        let mut set = sweep.set.clone();
        set.extend(r.overrides.iter().cloned());
        set.push(format!("seed={}", r.seed));
        scenes.push(Scene::load(&scene_path, &set)?);
    }
    if options.list {
        for r in &runs {
            print(&format!(
                "run_{:05} point {} replica {} seed {} {}",
                r.run,
                r.point,
                r.replica,
                r.seed,
                r.overrides.join(" ")
            ));
        }
        return Ok(());
    }
    let jobs = jobs(&runs, scenes, &out, &sweep, &scene_path)?;
    if options.init {
        eprintln!(
            "sweep {}: {} run folder(s) with their state points in {}",
            path.display(),
            jobs.len(),
            out.display()
        );
        return Ok(());
    }
    let done = jobs.iter().filter(|j| j.is_done()).count();
    eprintln!(
        "sweep {}: shard {i}/{n}, {} run(s), {done} already done, {} to run",
        path.display(),
        runs.len(),
        runs.len() - done
    );
    let pool = rayon::ThreadPoolBuilder::new().num_threads(options.threads).build().expect("a thread pool starts");
    pool.install(|| run_jobs(&jobs)).map(|_| ()).map_err(|e| match e {
        RunError::Interrupted { signal, .. } => RunError::Interrupted {
            signal,
            line: format!(
                "sweep interrupted by {}: runs in progress are checkpointed; the same command continues them",
                interrupt::name(signal)
            ),
        },
        other => other,
    })
}

/// Scalars taken from each run's summary.json (through the typed [`Summary`]) into the collected table.
type Column = (&'static str, fn(&Summary) -> Option<f64>);
const COLUMNS: [Column; 9] = [
    ("temperature", |s| Some(s.observables.scalars.temperature.mean)),
    ("temperature_stderr", |s| Some(s.observables.scalars.temperature.stderr)),
    ("temperature_tau_int", |s| Some(s.observables.scalars.temperature.tau_int)),
    ("order_parameter", |s| s.box_results().map(|b| b.order_parameter.mean)),
    ("order_parameter_stderr", |s| s.box_results().map(|b| b.order_parameter.stderr)),
    ("compressibility", |s| s.observables.scalars.compressibility.map(|z| z.mean)),
    ("compressibility_stderr", |s| s.observables.scalars.compressibility.map(|z| z.stderr)),
    ("events", |s| Some(s.events.total as f64)),
    ("sim_time", |s| Some(s.sim_time)),
];

/// `granular collect DIR`: every completed run's marker and summary in one CSV and one JSON table; returns the
/// table (one JSON object per run, as collected.json holds them).
pub fn collect(dir: &Path) -> Result<Vec<serde_json::Value>, RunError> {
    let mut rows: Vec<(PlannedRun, Summary)> = vec![];
    let mut entries: Vec<std::fs::DirEntry> = std::fs::read_dir(dir)
        .map_err(|source| ConfigError::Io { path: dir.to_path_buf(), source })?
        .flatten()
        .collect();
    // A sweep laid out as a signac workspace keeps its runs in `workspace/`.
    entries.extend(std::fs::read_dir(dir.join("workspace")).into_iter().flatten().flatten());
    for e in entries {
        let run = e.path();
        let Ok(marker) = std::fs::read_to_string(run.join("done.json")) else {
            continue;
        };
        let marker: PlannedRun = serde_json::from_str(&marker)
            .map_err(|e| invalid("done.json", run.display(), &format!("valid JSON ({e})")))?;
        let summary = Summary::read(&run).map_err(|e| invalid("summary.json", run.display(), &e.to_string()))?;
        rows.push((marker, summary));
    }
    rows.sort_by_key(|(m, _)| m.run);
    let mut csv = String::from("run,point,replica,seed,overrides,wall_seconds");
    for (name, _) in COLUMNS {
        let _ = write!(csv, ",{name}");
    }
    csv.push('\n');
    let mut table = vec![];
    for (m, s) in &rows {
        let _ = write!(
            csv,
            "{},{},{},{},\"{}\",{}",
            m.run,
            m.point,
            m.replica,
            m.seed,
            m.overrides.join(" ").replace('"', "\"\""),
            s.wall_seconds
        );
        let mut obj = serde_json::json!({ "run": m.run, "point": m.point, "replica": m.replica, "seed": m.seed,
            "overrides": m.overrides, "wall_seconds": s.wall_seconds });
        for (name, pick) in COLUMNS {
            let v = pick(s).filter(|x| x.is_finite());
            let _ = write!(csv, ",{}", v.map_or(String::new(), |x| x.to_string()));
            obj[name] = v.map_or(serde_json::Value::Null, |x| serde_json::json!(x));
        }
        csv.push('\n');
        table.push(obj);
    }
    let write = |p: PathBuf, bytes: &[u8]| {
        write_atomic(&p, bytes).map_err(|source| RunError::Write { path: p.clone(), source })
    };
    write(dir.join("collected.csv"), csv.as_bytes())?;
    write(dir.join("collected.json"), serde_json::to_string_pretty(&table).expect("table serialises").as_bytes())?;
    eprintln!("{} completed run(s) collected into {}", rows.len(), dir.join("collected.csv").display());
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sweep(text: &str) -> SweepFile {
        from_text(text, "sweep").unwrap()
    }

    #[test]
    fn grid_expands_to_the_product_times_replicas_with_distinct_seeds() {
        let s = sweep("scene = \"x.toml\"\nreplicas = 3\n[grid]\n\"a.b\" = [1, 2]\n\"c\" = [\"p\", \"q\", \"r\"]\n");
        let runs = plan(&s);
        assert_eq!(runs.len(), 2 * 3 * 3);
        assert_eq!(runs[0].overrides, vec!["a.b=1".to_string(), "c=\"p\"".to_string()]);
        let mut seeds: Vec<u64> = runs.iter().map(|r| r.seed).collect();
        seeds.sort();
        seeds.dedup();
        assert_eq!(seeds.len(), runs.len());
        assert!(runs.iter().enumerate().all(|(k, r)| r.run == k));
    }

    #[test]
    fn shard_flag_is_checked() {
        assert_eq!(shard(Some("1/4")).unwrap(), (1, 4));
        assert!(shard(Some("4/4")).is_err());
        assert!(shard(Some("x")).is_err());
    }
}
