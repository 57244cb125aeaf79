//! `granular._native`: the library's scenes, simulations and run driver for Python. Nothing is implemented here
//! twice: every call is a call into `granular`; this file converts arguments, results and errors, and releases the
//! GIL while the engine runs. The pure-Python side (`granular/__init__.py`) adds the scenario constructors and the
//! pandas/numpy choice of `read_samples`.

use granular::driver::{self, Checkpointing, Progress, RunError, Summary};
use granular::engine::Halt;
use granular::observe::Scalars;
use granular::scene::AnySimulation;
use granular::types::ConfigError as RustConfigError;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use std::path::{Path, PathBuf};

pyo3::create_exception!(
    granular,
    ConfigError,
    PyValueError,
    "A scene, override or argument that is not allowed; the message is the command line's (key, value, what is \
     allowed), and `key`, `value`, `allowed` are set when the error is about one key."
);
pyo3::create_exception!(
    granular,
    StalledError,
    PyRuntimeError,
    "The run stopped because time stalled (inelastic collapse) or an event gave a non-finite value."
);
pyo3::create_exception!(
    granular,
    AuditError,
    PyRuntimeError,
    "An audit of the live state found overlaps, wall penetrations or non-finite values."
);

/// Events between two checks for Ctrl-C while the engine runs (the run driver's poll interval).
const POLL_EVENTS: u64 = driver::interrupt::POLL_EVENTS;
/// SIGINT's number, the signal a Python KeyboardInterrupt stands for in the driver.
const SIGINT: i32 = 2;

fn config_error(e: &RustConfigError) -> PyErr {
    let err = ConfigError::new_err(e.to_string());
    if let RustConfigError::Invalid { key, value, allowed } = e {
        Python::attach(|py| {
            let v = err.value(py);
            let _ = v.setattr("key", key);
            let _ = v.setattr("value", value);
            let _ = v.setattr("allowed", allowed);
        });
    }
    err
}

fn run_error(e: RunError) -> PyErr {
    match e {
        RunError::Config(c) => config_error(&c),
        RunError::Write { .. } => PyOSError::new_err(e.to_string()),
        RunError::Stalled(m) => StalledError::new_err(m),
        RunError::AuditFailed(m) | RunError::CheckFailed(m) => AuditError::new_err(m),
        RunError::Interrupted { line, .. } => pyo3::exceptions::PyKeyboardInterrupt::new_err(line),
        RunError::Read(_) => PyOSError::new_err(e.to_string()),
        RunError::Restore(_) => ConfigError::new_err(e.to_string()),
        RunError::Theory(_) => PyRuntimeError::new_err(e.to_string()),
        RunError::Picture(_) => PyOSError::new_err(e.to_string()),
    }
}

/// A value serialised by the library (counters, summaries), as the Python objects `json.loads` gives.
fn to_python<'py, T: serde::Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// A Python value as the TOML value a scene key takes (bool, int, float, str, list/tuple, dict).
fn to_toml(key: &str, v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    let bad = |what: &str| {
        let shown = v.repr().map(|r| r.to_string()).unwrap_or_default();
        config_error(&RustConfigError::invalid(key, shown, what))
    };
    // A numpy scalar or array: its Python value (tolist gives a bool, int or float for a scalar, lists otherwise).
    if v.hasattr("dtype")? {
        return to_toml(key, &v.call_method0("tolist")?);
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return v.extract::<i64>().map(toml::Value::Integer).map_err(|_| bad("an integer that fits 64 bits"));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_string()));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, item) in d.iter() {
            let k: String = k.extract().map_err(|_| bad("a table with string keys"))?;
            let value = to_toml(&format!("{key}.{k}"), &item)?;
            t.insert(k, value);
        }
        return Ok(toml::Value::Table(t));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = v.extract()?;
        return items
            .iter()
            .enumerate()
            .map(|(i, x)| to_toml(&format!("{key}[{i}]"), x))
            .collect::<PyResult<_>>()
            .map(toml::Value::Array);
    }
    Err(bad("a bool, number, string, list or dict"))
}

/// `set={"run.time": 20, ...}` as the library's `key.path=value` overrides.
fn overrides(set: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<String>> {
    let Some(set) = set else { return Ok(vec![]) };
    set.iter()
        .map(|(k, v)| {
            let k: String = k.extract().map_err(|_| ConfigError::new_err("`set` takes string keys (key.path)"))?;
            Ok(format!("{k}={}", to_toml(&k, &v)?))
        })
        .collect()
}

/// A validated scene: what a TOML scene file holds, resolved (a `[scenario]` expanded).
#[pyclass(module = "granular", frozen)]
struct Scene {
    inner: granular::config::Scene,
    /// The file it came from (recorded in summaries and checkpoints), or a label.
    path: PathBuf,
}

#[pymethods]
impl Scene {
    /// Read a scene file, apply `set` overrides (`{"run.time": 20, "boundary.0.type": "stochastic_base"}`, as the
    /// command line's `--set`), parse and validate.
    #[staticmethod]
    #[pyo3(signature = (path, set=None))]
    fn from_file(path: PathBuf, set: Option<&Bound<'_, PyDict>>) -> PyResult<Scene> {
        let inner = granular::config::Scene::load(&path, &overrides(set)?).map_err(|e| config_error(&e))?;
        Ok(Scene { inner, path })
    }

    /// Parse and validate a scene from TOML text, with optional `set` overrides.
    #[staticmethod]
    #[pyo3(signature = (text, set=None, name="<string>"))]
    fn from_toml(text: &str, set: Option<&Bound<'_, PyDict>>, name: &str) -> PyResult<Scene> {
        let inner = granular::config::Scene::parse(text, name, &overrides(set)?).map_err(|e| config_error(&e))?;
        Ok(Scene { inner, path: PathBuf::from(name) })
    }

    /// A scene from a table of keys (a dict shaped like the TOML file), e.g. the scenario constructors'
    /// `{"seed": 3, "scenario": {"type": "vibrated_box", "epsilon": 0.5}, "run": {"time": 100}}`.
    #[staticmethod]
    #[pyo3(signature = (table, set=None, name="<dict>"))]
    fn from_dict(table: &Bound<'_, PyDict>, set: Option<&Bound<'_, PyDict>>, name: &str) -> PyResult<Scene> {
        let text = match to_toml("scene", table.as_any())? {
            toml::Value::Table(t) => toml::to_string(&t).map_err(|e| ConfigError::new_err(e.to_string()))?,
            _ => unreachable!("a dict converts to a table"),
        };
        Scene::from_toml(&text, set, name)
    }

    /// The resolved scene as TOML (a valid input to `from_toml` and to the command line).
    fn to_toml(&self) -> String {
        self.inner.to_toml()
    }

    /// The master seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed
    }

    /// The number of discs.
    #[getter]
    fn disc_count(&self) -> u64 {
        self.inner.disc_count()
    }

    /// Where the scene came from.
    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }

    /// Place the discs and build the simulation (the GIL is released meanwhile).
    fn build(&self, py: Python<'_>) -> PyResult<Simulation> {
        let sim = py.detach(|| AnySimulation::build(&self.inner)).map_err(|e| config_error(&e))?;
        Ok(Simulation { sim, scene: copy_scene(&self.inner, &self.path)? })
    }

    fn __repr__(&self) -> String {
        format!(
            "<granular.Scene {} discs, seed {}, from {}>",
            self.inner.disc_count(),
            self.inner.seed,
            self.path.display()
        )
    }
}

/// Another copy of a scene (its plug-ins are trait objects: the copy goes through its TOML).
fn copy_scene(scene: &granular::config::Scene, path: &Path) -> PyResult<Scene> {
    let mut inner = granular::config::Scene::parse(&scene.to_toml(), &path.display().to_string(), &[])
        .map_err(|e| config_error(&e))?;
    inner.base_dir = scene.base_dir.clone();
    Ok(Scene { inner, path: path.to_path_buf() })
}

/// A built simulation: run it, look at it, save it.
#[pyclass(module = "granular")]
struct Simulation {
    sim: AnySimulation,
    scene: Scene,
}

impl Simulation {
    fn columns<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(usize) -> [f64; 2],
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let n = self.sim.view().len();
        let flat: Vec<f64> = (0..n).flat_map(&f).collect();
        PyArray1::from_vec(py, flat).reshape([n, 2])
    }
}

#[pymethods]
impl Simulation {
    /// Run to absolute time `until` and/or for `events` more events (pair + boundary + cell), whichever comes
    /// first; returns why it stopped: "time", "events" or "exhausted" (no disc has a future event). The GIL is
    /// released while the engine runs; Ctrl-C stops it between two events (raising KeyboardInterrupt) and leaves
    /// the simulation usable. A collapse or a non-finite event raises StalledError.
    #[pyo3(signature = (until=None, events=None))]
    fn run(&mut self, py: Python<'_>, until: Option<f64>, events: Option<u64>) -> PyResult<&'static str> {
        let now = self.sim.view().time();
        if until.is_none() && events.is_none() {
            return Err(ConfigError::new_err("run() needs `until` (a time) or `events` (a count), or both"));
        }
        if let Some(t) = until.filter(|t| !(t.is_finite() && *t >= now)) {
            return Err(config_error(&RustConfigError::invalid(
                "until",
                t,
                format!("a finite time ≥ the simulation's time, {now}"),
            )));
        }
        let until = until.unwrap_or(f64::INFINITY);
        let budget = events.unwrap_or(u64::MAX);
        let start = self.sim.view().counters().events();
        loop {
            let done = self.sim.view().counters().events() - start;
            let chunk = (budget - done).min(POLL_EVENTS);
            let sim = &mut self.sim;
            let halt = py.detach(|| sim.run(until, chunk));
            match halt {
                Halt::Time => return Ok("time"),
                Halt::Exhausted => return Ok("exhausted"),
                Halt::Events if self.sim.view().counters().events() - start >= budget => return Ok("events"),
                Halt::Events => py.check_signals()?,
                Halt::Stalled | Halt::Fault => {
                    return Err(StalledError::new_err(self.sim.stop_reason().unwrap_or_default()));
                }
            }
        }
    }

    /// Absolute simulated time.
    #[getter]
    fn time(&self) -> f64 {
        self.sim.view().time()
    }

    /// Running totals: pair, boundary, cell, stale, recheck, virial, dissipated and per-boundary energy, impulse
    /// and hits; `events` is pair + boundary + cell.
    #[getter]
    fn counters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.sim.view().counters();
        let d = to_python(py, c)?;
        d.set_item("events", c.events())?;
        Ok(d)
    }

    /// Positions now, shape (N, 2) (a copy).
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        self.columns(py, |i| self.sim.view().state_of(i).pos)
    }

    /// Velocities now, shape (N, 2) (a copy).
    #[getter]
    fn velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        self.columns(py, |i| self.sim.view().state_of(i).vel)
    }

    /// Angular velocities now, shape (N,), counter-clockwise positive: rough discs' spins (zeros for smooth
    /// discs, which have none; `is_rough` says which).
    #[getter]
    fn angular_velocities<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self.sim.view();
        PyArray1::from_vec(py, (0..v.len()).map(|i| v.angular_velocity(i)).collect())
    }

    /// Whether the discs are rough (the collision rule tracks their spins).
    #[getter]
    fn is_rough(&self) -> bool {
        self.sim.view().is_rough()
    }

    /// Moments of inertia I = q m R², shape (N,) (zeros for smooth discs).
    #[getter]
    fn moments_of_inertia<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self.sim.view();
        PyArray1::from_vec(py, (0..v.len()).map(|i| v.moment_of_inertia(i)).collect())
    }

    /// Radii, shape (N,).
    #[getter]
    fn radii<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self.sim.view();
        PyArray1::from_vec(py, (0..v.len()).map(|i| v.radius_mass(i).0).collect())
    }

    /// Masses, shape (N,).
    #[getter]
    fn masses<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self.sim.view();
        PyArray1::from_vec(py, (0..v.len()).map(|i| v.radius_mass(i).1).collect())
    }

    /// The scene it was built from (a copy).
    #[getter]
    fn scene(&self) -> PyResult<Scene> {
        copy_scene(&self.scene.inner, &self.scene.path)
    }

    /// Total kinetic energy.
    fn kinetic_energy(&self) -> f64 {
        self.sim.view().kinetic_energy()
    }

    /// Total potential energy in the uniform field.
    fn potential_energy(&self) -> f64 {
        self.sim.view().potential_energy()
    }

    /// The geometric audit: largest overlap, largest wall penetration, whether every value is finite.
    fn audit<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let a = self.sim.audit();
        let d = PyDict::new(py);
        d.set_item("max_overlap", a.max_overlap)?;
        d.set_item("max_penetration", a.max_penetration)?;
        d.set_item("finite", a.finite)?;
        Ok(d)
    }

    /// Write a snapshot in the format the extension names: `.xyz` (extended XYZ, exactly as a run's snapshots),
    /// `.vtp` or `.vtu` (VTK), `.gsd` (a GSD file of one frame).
    fn snapshot(&self, path: PathBuf) -> PyResult<()> {
        driver::write_snapshot(&path, self.sim.view()).map_err(run_error)
    }

    /// Save the simulation (scene and engine) to a file that `Simulation.resume` reads.
    fn checkpoint(&self, path: PathBuf) -> PyResult<()> {
        driver::save_simulation(&path, &self.scene.inner, &self.sim).map_err(run_error)
    }

    /// A simulation saved by `checkpoint`, or the engine of a run's checkpoint (a run folder or its
    /// checkpoint.bin), where it stopped.
    #[staticmethod]
    fn resume(path: PathBuf) -> PyResult<Simulation> {
        let (inner, sim) = driver::load_simulation(&path).map_err(run_error)?;
        Ok(Simulation { sim, scene: Scene { inner, path } })
    }

    fn __len__(&self) -> usize {
        self.sim.view().len()
    }

    fn __repr__(&self) -> String {
        let v = self.sim.view();
        format!("<granular.Simulation {} discs at t = {}, {} events>", v.len(), v.time(), v.counters().events())
    }
}

/// The driver's progress for a run from Python: silent, and hears Ctrl-C through Python's own signal handling.
#[derive(Default)]
struct PythonProgress {
    interrupt: Option<PyErr>,
}

impl Progress for PythonProgress {
    fn interrupted(&mut self) -> Option<i32> {
        if self.interrupt.is_none()
            && let Err(e) = Python::attach(|py| py.check_signals())
        {
            self.interrupt = Some(e);
        }
        self.interrupt.as_ref().map(|_| SIGINT)
    }
}

/// Hand a run to the driver with the GIL released; Ctrl-C ends it as the command line's SIGINT does (samples and a
/// checkpoint written, `resume` continues), then raises KeyboardInterrupt.
fn drive(
    py: Python<'_>,
    f: impl FnOnce(&mut PythonProgress) -> Result<driver::Outcome, RunError> + Send,
) -> PyResult<Bound<'_, PyAny>> {
    let mut progress = PythonProgress::default();
    let outcome = py.detach(|| f(&mut progress));
    match outcome {
        Ok(o) => match o.summary {
            Some(s) => to_python(py, &s),
            None => Ok(py.None().into_bound(py)),
        },
        Err(e @ RunError::Interrupted { .. }) => Err(progress.interrupt.take().unwrap_or_else(|| run_error(e))),
        Err(e) => Err(run_error(e)),
    }
}

/// Exactly what the command line's `granular run SCENE --out DIR [--checkpoint-every T] [--stop-at T]
/// [--audit-every N]` does: config.toml, samples.csv, the observers' files, snapshots and summary.json in `out`;
/// returns the summary as a dict (None when the run stopped at `stop_at`, its checkpoint written for `resume`).
#[pyfunction]
#[pyo3(signature = (scene, out, checkpoint_every=None, stop_at=None, audit_every=None))]
fn run<'py>(
    py: Python<'py>,
    scene: &Scene,
    out: PathBuf,
    checkpoint_every: Option<f64>,
    stop_at: Option<f64>,
    audit_every: Option<u64>,
) -> PyResult<Bound<'py, PyAny>> {
    let (inner, path) = (&scene.inner, &scene.path);
    let checkpointing = Checkpointing { every: checkpoint_every, stop_at, audit_every, ..Checkpointing::default() };
    drive(py, |progress| driver::Run { scene: inner, out: &out, scene_path: path, checkpointing }.start(progress))
}

/// `granular resume DIR`: continue the interrupted run in `dir` to its end; returns the summary as a dict.
#[pyfunction]
fn resume(py: Python<'_>, dir: PathBuf) -> PyResult<Bound<'_, PyAny>> {
    drive(py, |progress| driver::resume(&dir, progress))
}

/// `granular compare-bases SCENE`: the scene's bed on each base model (`bases`, default all) at the equivalent
/// drive, `replicas` runs each, in `out` (compare.md and one folder per run, continued after an interruption);
/// returns one dict per base (temperature, order, injected_per_hit, events_per_second, wall_seconds, each
/// {mean, stderr, ...}). The GIL is released while the runs go on.
#[pyfunction]
#[pyo3(signature = (scene, out, bases=None, replicas=4, set=None))]
fn compare_bases_rows<'py>(
    py: Python<'py>,
    scene: PathBuf,
    out: PathBuf,
    bases: Option<Vec<String>>,
    replicas: usize,
    set: Option<&Bound<'_, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let set = overrides(set)?;
    let bases = bases.unwrap_or_default();
    let rows = py
        .detach(|| granular_app::studies::compare::compare_bases(&scene, &bases, replicas, &out, &set, &mut |_| {}))
        .map_err(run_error)?;
    to_python(py, &rows)
}

/// `granular compare-rough`'s rows (the library's comparison, compare_rough.md written in `out`), as a list of dicts.
/// The GIL is released while the runs go on.
#[pyfunction]
#[pyo3(signature = (scene, out, tangential_restitution=None, wall_tangential_restitution=None, replicas=4, set=None))]
fn compare_rough_rows<'py>(
    py: Python<'py>,
    scene: PathBuf,
    out: PathBuf,
    tangential_restitution: Option<Vec<f64>>,
    wall_tangential_restitution: Option<f64>,
    replicas: usize,
    set: Option<&Bound<'_, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let set = overrides(set)?;
    let betas = tangential_restitution.unwrap_or_else(|| vec![0.0, 0.5]);
    let rows = py
        .detach(|| {
            granular_app::studies::compare_rough::compare_roughness(
                &scene,
                &betas,
                wall_tangential_restitution,
                replicas,
                &out,
                &set,
                &mut |_| {},
            )
        })
        .map_err(run_error)?;
    to_python(py, &rows)
}

/// A run folder's summary.json, read through the library's typed summary, as a dict.
#[pyfunction]
fn read_summary(py: Python<'_>, dir: PathBuf) -> PyResult<Bound<'_, PyAny>> {
    let s = Summary::read(&dir).map_err(|e| ConfigError::new_err(e.to_string()))?;
    to_python(py, &s)
}

/// A run folder's samples.csv, read by the library, as {column: numpy array} in the file's column order.
#[pyfunction]
fn read_samples_columns(py: Python<'_>, dir: PathBuf) -> PyResult<Vec<(String, Bound<'_, PyAny>)>> {
    let samples = Scalars::read(&dir.join("samples.csv")).map_err(|e| ConfigError::new_err(e.to_string()))?;
    let rows: Vec<serde_json::Value> =
        samples.iter().map(|s| serde_json::to_value(s).expect("samples serialise")).collect();
    // The columns in samples.csv's order, named by the one header the library writes (a NaN sample, e.g. a₂ of a
    // bed at rest, is JSON's null).
    // The file's own header: rough discs' runs add `rotational_temperature`.
    let text = std::fs::read_to_string(dir.join("samples.csv")).map_err(|e| ConfigError::new_err(e.to_string()))?;
    let header = text.lines().next().unwrap_or_default().to_string();
    header
        .split(',')
        .map(|name| {
            let column = if name == "pair_collisions" {
                PyArray1::from_vec(py, rows.iter().map(|r| r[name].as_u64().expect("a count")).collect()).into_any()
            } else {
                PyArray1::from_vec(py, rows.iter().map(|r| r[name].as_f64().unwrap_or(f64::NAN)).collect()).into_any()
            };
            Ok((name.to_string(), column))
        })
        .collect()
}

/// A GSD trajectory (a `.gsd` file, or a run folder's `snapshots/trajectory.gsd`) read by the library: one dict per
/// frame with `time`, `positions` and `velocities` ((N, 2) arrays, the scene's coordinates), `radii`, `masses` and,
/// for rough discs, `angular_velocities`.
#[pyfunction]
fn read_trajectory(py: Python<'_>, path: PathBuf) -> PyResult<Vec<Bound<'_, pyo3::types::PyDict>>> {
    let file = if path.is_dir() { path.join("snapshots").join(granular::driver::TRAJECTORY) } else { path };
    let frames = granular::output::gsd::read_discs(&file)
        .map_err(|e| ConfigError::new_err(format!("{}: not a readable 2D GSD trajectory ({e})", file.display())))?;
    let pairs =
        |py, v: &[[f64; 2]]| PyArray1::from_vec(py, v.iter().flatten().copied().collect()).reshape([v.len(), 2]);
    frames
        .iter()
        .map(|f| {
            let d = pyo3::types::PyDict::new(py);
            d.set_item("time", f.time)?;
            d.set_item("positions", pairs(py, &f.pos)?)?;
            d.set_item("velocities", pairs(py, &f.vel)?)?;
            d.set_item("radii", PyArray1::from_vec(py, f.radius.clone()))?;
            d.set_item("masses", PyArray1::from_vec(py, f.mass.clone()))?;
            if !f.omega.is_empty() {
                d.set_item("angular_velocities", PyArray1::from_vec(py, f.omega.clone()))?;
            }
            Ok(d)
        })
        .collect()
}

/// `granular sweep SWEEP [--out OUT]` then `granular collect OUT`: the sweep's runs (finished ones skipped,
/// checkpointed ones continued) and its collected table, one dict per completed run. The GIL is released while
/// the runs go on.
#[pyfunction]
#[pyo3(signature = (sweep, out=None, threads=0))]
fn sweep_rows<'py>(
    py: Python<'py>,
    sweep: PathBuf,
    out: Option<PathBuf>,
    threads: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let out = out.unwrap_or_else(|| granular::driver::default_out(&sweep, "sweep"));
    let rows = py
        .detach(|| {
            granular_app::studies::sweep::sweep(
                &sweep,
                Some(out.clone()),
                &granular_app::studies::sweep::Options { threads, ..Default::default() },
                &mut |_| {},
            )?;
            granular_app::studies::sweep::collect(&out)
        })
        .map_err(run_error)?;
    to_python(py, &rows)
}

/// `granular phase-diagram`'s table (phase_diagram.csv's rows, the report and maps written in `out`), one dict per
/// point. The GIL is released while the runs go on.
#[pyfunction]
#[pyo3(signature = (out, quick=false, reading="amplitude", epsilon=None, n_sigma=None))]
fn phase_diagram_rows<'py>(
    py: Python<'py>,
    out: PathBuf,
    quick: bool,
    reading: &str,
    epsilon: Option<Vec<f64>>,
    n_sigma: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyAny>> {
    use granular_app::studies::phase_diagram;
    let reading = phase_diagram::reading(reading).map_err(|e| config_error(&e))?;
    let plan = phase_diagram::Plan::new(quick, epsilon.unwrap_or_default(), n_sigma.unwrap_or_default());
    let rows =
        py.detach(|| phase_diagram::phase_diagram(&out, &plan, reading, None, &[], &mut |_| {})).map_err(run_error)?;
    to_python(py, &rows)
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<Scene>()?;
    m.add_class::<Simulation>()?;
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("StalledError", py.get_type::<StalledError>())?;
    m.add("AuditError", py.get_type::<AuditError>())?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(resume, m)?)?;
    m.add_function(wrap_pyfunction!(read_summary, m)?)?;
    m.add_function(wrap_pyfunction!(read_samples_columns, m)?)?;
    m.add_function(wrap_pyfunction!(read_trajectory, m)?)?;
    m.add_function(wrap_pyfunction!(compare_bases_rows, m)?)?;
    m.add_function(wrap_pyfunction!(compare_rough_rows, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_rows, m)?)?;
    m.add_function(wrap_pyfunction!(phase_diagram_rows, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
