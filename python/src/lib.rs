//! `granular._native`: the library's scenes, simulations and run driver for Python. Nothing is implemented here
//! twice: every call is a call into `granular`; this file converts arguments, results and errors, and releases the
//! GIL while the engine runs. The pure-Python side (`granular/__init__.py`) adds the scenario constructors and the
//! pandas/numpy choice of `read_samples`.

use granular::driver::{self, RunError, Summary};
use granular::engine::Halt;
use granular::observe::Scalars;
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

/// Either library's value: discs (`granular`, two dimensions) or spheres (`granular3d`, three). One source compiles
/// to both, so every call below is written once and compiled for each ([`each!`]).
enum Dim<D, S> {
    Discs(D),
    Spheres(S),
}

/// `each!(value, x => body)`: `body` with `x` bound to the discs' or the spheres' value, compiled for each.
macro_rules! each {
    ($value:expr, $x:ident => $body:expr) => {
        match $value {
            Dim::Discs($x) => $body,
            Dim::Spheres($x) => $body,
        }
    };
}

/// A library error as the Python exception for it.
trait IntoPyErr {
    fn py(self) -> PyErr;
}

/// The conversions for one library (the disc and the sphere library have the same error types, each its own).
macro_rules! errors_of {
    ($lib:ident) => {
        impl IntoPyErr for &$lib::types::ConfigError {
            fn py(self) -> PyErr {
                let err = ConfigError::new_err(self.to_string());
                if let $lib::types::ConfigError::Invalid { key, value, allowed } = self {
                    Python::attach(|py| {
                        let v = err.value(py);
                        let _ = v.setattr("key", key);
                        let _ = v.setattr("value", value);
                        let _ = v.setattr("allowed", allowed);
                    });
                }
                err
            }
        }

        impl IntoPyErr for $lib::driver::RunError {
            fn py(self) -> PyErr {
                use $lib::driver::RunError as E;
                #[allow(unreachable_patterns)]
                match self {
                    E::Config(c) => (&c).py(),
                    E::Write { .. } | E::Read(_) | E::Picture(_) => PyOSError::new_err(self.to_string()),
                    E::Stalled(m) => StalledError::new_err(m),
                    E::AuditFailed(m) | E::CheckFailed(m) => AuditError::new_err(m),
                    E::Interrupted { line, .. } => pyo3::exceptions::PyKeyboardInterrupt::new_err(line),
                    E::Restore(_) => ConfigError::new_err(self.to_string()),
                    // The disc library's theory errors.
                    _ => PyRuntimeError::new_err(self.to_string()),
                }
            }
        }
    };
}

errors_of!(granular);
errors_of!(granular3d);

fn config_error(e: &RustConfigError) -> PyErr {
    e.py()
}

fn run_error(e: RunError) -> PyErr {
    e.py()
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

/// A scene of discs or of spheres.
type AnyScene = Dim<granular::config::Scene, granular3d::config::Scene>;
/// A built simulation of discs or of spheres.
type AnySim = Dim<granular::scene::AnySimulation, granular3d::scene::AnySimulation>;

/// Parse scene text with overrides in the library of its dimension ([`granular::config::Scene::dimensions_of_text`]:
/// a three-component `domain.size`, or a scenario's `dimensions = 3`, is a scene of spheres).
fn parse_scene(text: &str, origin: &str, set: &[String]) -> PyResult<AnyScene> {
    Ok(match granular::config::Scene::dimensions_of_text(text, origin, set).map_err(|e| e.py())? {
        3 => Dim::Spheres(granular3d::config::Scene::parse(text, origin, set).map_err(|e| e.py())?),
        _ => Dim::Discs(granular::config::Scene::parse(text, origin, set).map_err(|e| e.py())?),
    })
}

/// A validated scene: what a TOML scene file holds, resolved (a `[scenario]` expanded); discs, or spheres when
/// `domain.size` has three components.
#[pyclass(module = "granular", frozen)]
struct Scene {
    inner: AnyScene,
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
        let set = overrides(set)?;
        let inner = match granular::config::Scene::dimensions_of(&path, &set).map_err(|e| e.py())? {
            3 => Dim::Spheres(granular3d::config::Scene::load(&path, &set).map_err(|e| e.py())?),
            _ => Dim::Discs(granular::config::Scene::load(&path, &set).map_err(|e| e.py())?),
        };
        Ok(Scene { inner, path })
    }

    /// Parse and validate a scene from TOML text, with optional `set` overrides.
    #[staticmethod]
    #[pyo3(signature = (text, set=None, name="<string>"))]
    fn from_toml(text: &str, set: Option<&Bound<'_, PyDict>>, name: &str) -> PyResult<Scene> {
        Ok(Scene { inner: parse_scene(text, name, &overrides(set)?)?, path: PathBuf::from(name) })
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
        each!(&self.inner, s => s.to_toml())
    }

    /// The master seed.
    #[getter]
    fn seed(&self) -> u64 {
        each!(&self.inner, s => s.seed)
    }

    /// The number of discs (spheres).
    #[getter]
    fn disc_count(&self) -> u64 {
        each!(&self.inner, s => s.disc_count())
    }

    /// 2 for discs, 3 for spheres: the second axis of `Simulation.positions`.
    #[getter]
    fn dimensions(&self) -> usize {
        each!(&self.inner, s => s.domain.size.len())
    }

    /// Where the scene came from.
    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }

    /// Place the discs and build the simulation (the GIL is released meanwhile).
    fn build(&self, py: Python<'_>) -> PyResult<Simulation> {
        let sim = match &self.inner {
            Dim::Discs(s) => Dim::Discs(py.detach(|| granular::scene::AnySimulation::build(s)).map_err(|e| e.py())?),
            Dim::Spheres(s) => {
                Dim::Spheres(py.detach(|| granular3d::scene::AnySimulation::build(s)).map_err(|e| e.py())?)
            }
        };
        Ok(Simulation { sim, scene: copy_scene(&self.inner, &self.path)? })
    }

    fn __repr__(&self) -> String {
        let what = if self.dimensions() == 3 { "spheres" } else { "discs" };
        format!("<granular.Scene {} {what}, seed {}, from {}>", self.disc_count(), self.seed(), self.path.display())
    }
}

/// Another copy of a scene (its plug-ins are trait objects: the copy goes through its TOML).
fn copy_scene(scene: &AnyScene, path: &Path) -> PyResult<Scene> {
    let origin = path.display().to_string();
    let inner = match scene {
        Dim::Discs(s) => {
            let mut copy = granular::config::Scene::parse(&s.to_toml(), &origin, &[]).map_err(|e| e.py())?;
            copy.base_dir = s.base_dir.clone();
            Dim::Discs(copy)
        }
        Dim::Spheres(s) => {
            let mut copy = granular3d::config::Scene::parse(&s.to_toml(), &origin, &[]).map_err(|e| e.py())?;
            copy.base_dir = s.base_dir.clone();
            Dim::Spheres(copy)
        }
    };
    Ok(Scene { inner, path: path.to_path_buf() })
}

/// A built simulation: run it, look at it, save it.
#[pyclass(module = "granular")]
struct Simulation {
    sim: AnySim,
    scene: Scene,
}

/// `values` (one fixed-size array per disc, or a number) as an (N, d) array, or (N,) for numbers.
fn table<'py, const D: usize>(py: Python<'py>, values: Vec<[f64; D]>) -> PyResult<Bound<'py, PyAny>> {
    let n = values.len();
    let flat = PyArray1::from_vec(py, values.into_iter().flatten().collect());
    Ok(flat.reshape([n, D])?.into_any())
}

/// A sphere's or a disc's spin as a row: a disc's one number, a sphere's three components.
trait SpinRow {
    fn array<'py>(py: Python<'py>, values: Vec<Self>) -> PyResult<Bound<'py, PyAny>>
    where
        Self: Sized;
}

impl SpinRow for f64 {
    fn array<'py>(py: Python<'py>, values: Vec<f64>) -> PyResult<Bound<'py, PyAny>> {
        Ok(PyArray1::from_vec(py, values).into_any())
    }
}

impl SpinRow for [f64; 3] {
    fn array<'py>(py: Python<'py>, values: Vec<[f64; 3]>) -> PyResult<Bound<'py, PyAny>> {
        table(py, values)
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
        let now = self.time();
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
        let events = |sim: &AnySim| each!(sim, s => s.view().counters().events());
        let start = events(&self.sim);
        loop {
            let done = events(&self.sim) - start;
            let chunk = (budget - done).min(POLL_EVENTS);
            let sim = &mut self.sim;
            // The two libraries' Halt, as the disc library's.
            let halt = py.detach(|| match sim {
                Dim::Discs(s) => s.run(until, chunk),
                Dim::Spheres(s) => match s.run(until, chunk) {
                    granular3d::engine::Halt::Time => Halt::Time,
                    granular3d::engine::Halt::Events => Halt::Events,
                    granular3d::engine::Halt::Exhausted => Halt::Exhausted,
                    granular3d::engine::Halt::Stalled => Halt::Stalled,
                    granular3d::engine::Halt::Fault => Halt::Fault,
                },
            });
            match halt {
                Halt::Time => return Ok("time"),
                Halt::Exhausted => return Ok("exhausted"),
                Halt::Events if events(&self.sim) - start >= budget => return Ok("events"),
                Halt::Events => py.check_signals()?,
                Halt::Stalled | Halt::Fault => {
                    let why = each!(&self.sim, s => s.stop_reason());
                    return Err(StalledError::new_err(why.unwrap_or_default()));
                }
            }
        }
    }

    /// Absolute simulated time.
    #[getter]
    fn time(&self) -> f64 {
        each!(&self.sim, s => s.view().time())
    }

    /// 2 for discs, 3 for spheres: the second axis of `positions` and `velocities`.
    #[getter]
    fn dimensions(&self) -> usize {
        self.scene.dimensions()
    }

    /// Running totals: pair, boundary, cell, stale, recheck, virial, dissipated and per-boundary energy, impulse
    /// and hits; `events` is pair + boundary + cell.
    #[getter]
    fn counters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        each!(&self.sim, s => {
            let c = s.view().counters();
            let d = to_python(py, c)?;
            d.set_item("events", c.events())?;
            Ok(d)
        })
    }

    /// Positions now, shape (N, 2) for discs, (N, 3) for spheres (a copy).
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        each!(&self.sim, s => table(py, (0..s.view().len()).map(|i| s.view().state_of(i).pos).collect()))
    }

    /// Velocities now, shape (N, 2) for discs, (N, 3) for spheres (a copy).
    #[getter]
    fn velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        each!(&self.sim, s => table(py, (0..s.view().len()).map(|i| s.view().state_of(i).vel).collect()))
    }

    /// Angular velocities now: rough discs' spins, shape (N,), counter-clockwise positive; rough spheres' angular
    /// velocity vectors, shape (N, 3) (zeros for smooth particles, which have none; `is_rough` says which).
    #[getter]
    fn angular_velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        each!(&self.sim, s => {
            let v = s.view();
            SpinRow::array(py, (0..v.len()).map(|i| v.angular_velocity(i)).collect())
        })
    }

    /// Whether the discs are rough (the collision rule tracks their spins).
    #[getter]
    fn is_rough(&self) -> bool {
        each!(&self.sim, s => s.view().is_rough())
    }

    /// Moments of inertia I = q m R², shape (N,) (zeros for smooth discs).
    #[getter]
    fn moments_of_inertia<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let values = each!(&self.sim, s => (0..s.view().len()).map(|i| s.view().moment_of_inertia(i)).collect());
        PyArray1::from_vec(py, values)
    }

    /// Radii, shape (N,).
    #[getter]
    fn radii<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, each!(&self.sim, s => (0..s.view().len()).map(|i| s.view().radius_mass(i).0).collect()))
    }

    /// Masses, shape (N,).
    #[getter]
    fn masses<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, each!(&self.sim, s => (0..s.view().len()).map(|i| s.view().radius_mass(i).1).collect()))
    }

    /// The scene it was built from (a copy).
    #[getter]
    fn scene(&self) -> PyResult<Scene> {
        copy_scene(&self.scene.inner, &self.scene.path)
    }

    /// Total kinetic energy.
    fn kinetic_energy(&self) -> f64 {
        each!(&self.sim, s => s.view().kinetic_energy())
    }

    /// Total potential energy in the uniform field.
    fn potential_energy(&self) -> f64 {
        each!(&self.sim, s => s.view().potential_energy())
    }

    /// The geometric audit: largest overlap, largest wall penetration, whether every value is finite.
    fn audit<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let (overlap, penetration, finite) = each!(&self.sim, s => {
            let a = s.audit();
            (a.max_overlap, a.max_penetration, a.finite)
        });
        let d = PyDict::new(py);
        d.set_item("max_overlap", overlap)?;
        d.set_item("max_penetration", penetration)?;
        d.set_item("finite", finite)?;
        Ok(d)
    }

    /// Write a snapshot in the format the extension names: `.xyz` (extended XYZ, exactly as a run's snapshots),
    /// `.vtp` or `.vtu` (VTK), `.gsd` (a GSD file of one frame).
    fn snapshot(&self, path: PathBuf) -> PyResult<()> {
        match &self.sim {
            Dim::Discs(s) => driver::write_snapshot(&path, s.view()).map_err(|e| e.py()),
            Dim::Spheres(s) => granular3d::driver::write_snapshot(&path, s.view()).map_err(|e| e.py()),
        }
    }

    /// Save the simulation (scene and engine) to a file that `Simulation.resume` reads.
    fn checkpoint(&self, path: PathBuf) -> PyResult<()> {
        match (&self.scene.inner, &self.sim) {
            (Dim::Discs(scene), Dim::Discs(s)) => driver::save_simulation(&path, scene, s).map_err(|e| e.py()),
            (Dim::Spheres(scene), Dim::Spheres(s)) => {
                granular3d::driver::save_simulation(&path, scene, s).map_err(|e| e.py())
            }
            _ => unreachable!("a simulation is built from a scene of its own dimension"),
        }
    }

    /// A simulation saved by `checkpoint`, or the engine of a run's checkpoint (a run folder or its
    /// checkpoint.bin), where it stopped; of discs or of spheres, as it was saved.
    #[staticmethod]
    fn resume(path: PathBuf) -> PyResult<Simulation> {
        let (inner, sim) = match driver::load_simulation(&path) {
            Ok((scene, sim)) => (Dim::Discs(scene), Dim::Discs(sim)),
            // Not a simulation of discs: one of spheres, or the disc library's error.
            Err(discs) => match granular3d::driver::load_simulation(&path) {
                Ok((scene, sim)) => (Dim::Spheres(scene), Dim::Spheres(sim)),
                Err(_) => return Err(discs.py()),
            },
        };
        Ok(Simulation { sim, scene: Scene { inner, path } })
    }

    fn __len__(&self) -> usize {
        each!(&self.sim, s => s.view().len())
    }

    fn __repr__(&self) -> String {
        let what = if self.dimensions() == 3 { "spheres" } else { "discs" };
        let events = each!(&self.sim, s => s.view().counters().events());
        format!("<granular.Simulation {} {what} at t = {}, {events} events>", self.__len__(), self.time())
    }
}

/// The driver's progress for a run from Python: silent, and hears Ctrl-C through Python's own signal handling.
#[derive(Default)]
struct PythonProgress {
    interrupt: Option<PyErr>,
}

/// Both libraries' progress trait (the same trait, one per library).
macro_rules! progress_of {
    ($lib:ident) => {
        impl $lib::driver::Progress for PythonProgress {
            fn interrupted(&mut self) -> Option<i32> {
                if self.interrupt.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    self.interrupt = Some(e);
                }
                self.interrupt.as_ref().map(|_| SIGINT)
            }
        }
    };
}

progress_of!(granular);
progress_of!(granular3d);

/// How a run in either library ended, converted while the GIL is released: its summary as JSON (None when it
/// stopped at `stop_at`), or its error and whether that was an interruption.
type Ended = Result<Option<serde_json::Value>, (bool, PyErr)>;

/// A driver's result (`$lib`'s `Outcome` or `RunError`) as [`Ended`].
macro_rules! ended {
    ($lib:ident, $result:expr) => {
        match $result {
            Ok(o) => Ok(o.summary.map(|s| serde_json::to_value(&s).expect("summaries serialise"))),
            Err(e) => Err((matches!(e, $lib::driver::RunError::Interrupted { .. }), e.py())),
        }
    };
}

/// Hand a run to the driver with the GIL released; Ctrl-C ends it as the command line's SIGINT does (samples and a
/// checkpoint written, `resume` continues), then raises KeyboardInterrupt.
fn drive(py: Python<'_>, f: impl FnOnce(&mut PythonProgress) -> Ended + Send) -> PyResult<Bound<'_, PyAny>> {
    let mut progress = PythonProgress::default();
    match py.detach(|| f(&mut progress)) {
        Ok(Some(summary)) => to_python(py, &summary),
        Ok(None) => Ok(py.None().into_bound(py)),
        Err((true, e)) => Err(progress.interrupt.take().unwrap_or(e)),
        Err((false, e)) => Err(e),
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
    let (out, path) = (&out, &scene.path);
    match &scene.inner {
        Dim::Discs(scene) => drive(py, |progress| {
            let checkpointing =
                driver::Checkpointing { every: checkpoint_every, stop_at, audit_every, ..Default::default() };
            ended!(granular, driver::Run { scene, out, scene_path: path, checkpointing }.start(progress))
        }),
        Dim::Spheres(scene) => drive(py, |progress| {
            use granular3d::driver::{Checkpointing, Run};
            let checkpointing = Checkpointing { every: checkpoint_every, stop_at, audit_every, ..Default::default() };
            ended!(granular3d, Run { scene, out, scene_path: path, checkpointing }.start(progress))
        }),
    }
}

/// `granular resume DIR`: continue the interrupted run in `dir` (of discs or of spheres, as its config.toml says)
/// to its end; returns the summary as a dict.
#[pyfunction]
fn resume(py: Python<'_>, dir: PathBuf) -> PyResult<Bound<'_, PyAny>> {
    let spheres = granular::config::Scene::dimensions_of(&dir.join("config.toml"), &[]).is_ok_and(|d| d == 3);
    if spheres {
        drive(py, |progress| ended!(granular3d, granular3d::driver::resume(&dir, progress)))
    } else {
        drive(py, |progress| ended!(granular, driver::resume(&dir, progress)))
    }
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

/// One dict per frame of a trajectory read by either library's `gsd::read_discs`.
macro_rules! frames_as_dicts {
    ($py:expr, $frames:expr) => {
        $frames
            .into_iter()
            .map(|f| {
                let d = PyDict::new($py);
                d.set_item("time", f.time)?;
                d.set_item("positions", table($py, f.pos)?)?;
                d.set_item("velocities", table($py, f.vel)?)?;
                d.set_item("radii", PyArray1::from_vec($py, f.radius))?;
                d.set_item("masses", PyArray1::from_vec($py, f.mass))?;
                if !f.omega.is_empty() {
                    d.set_item("angular_velocities", SpinRow::array($py, f.omega)?)?;
                }
                Ok(d)
            })
            .collect()
    };
}

/// A GSD trajectory (a `.gsd` file, or a run folder's `snapshots/trajectory.gsd`) read by the library: one dict per
/// frame with `time`, `positions` and `velocities` ((N, 2) arrays for discs, (N, 3) for spheres, the scene's
/// coordinates), `radii`, `masses` and, for rough particles, `angular_velocities` ((N,) for discs, (N, 3) for
/// spheres).
#[pyfunction]
fn read_trajectory(py: Python<'_>, path: PathBuf) -> PyResult<Vec<Bound<'_, PyDict>>> {
    let file = if path.is_dir() { path.join("snapshots").join(granular::driver::TRAJECTORY) } else { path };
    match granular::output::gsd::read_discs(&file) {
        Ok(frames) => frames_as_dicts!(py, frames),
        // Not one of discs: of spheres, or the disc library's reason.
        Err(discs) => match granular3d::output::gsd::read_discs(&file) {
            Ok(frames) => frames_as_dicts!(py, frames),
            Err(_) => Err(ConfigError::new_err(format!("{}: not a readable GSD trajectory ({discs})", file.display()))),
        },
    }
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
