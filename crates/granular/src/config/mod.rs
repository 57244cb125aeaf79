//! Scene files: TOML → [`Scene`] (plain data), with `--set` overrides and validation.
//!
//! A resolved scene serialises back to TOML that is itself a valid input (`granular config show`).
use crate::types::math::{AXES, DIM, UP, Vector, fmt_vector};
use crate::types::{ConfigError, check_finite_vector, check_positive, check_range};

use crate::boundary::Boundary;
use crate::collision::{CollisionRule, Elastic};
use crate::observe::Observer;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

mod file;
mod grow;

pub use file::{
    ObserverSpec, SceneTable, SetValue, apply_override, from_text, overrides_as_json, read_scenario, word_or_table,
};
pub use grow::Grow;

/// Most samples and snapshots a run may ask for, and the finest interval between them.
const MAX_SAMPLES: f64 = 1e7;
const MAX_SNAPSHOTS: f64 = 1e5;
const MIN_INTERVAL: f64 = 1e-9;
/// Most cells a domain's grid may have (4 bytes each).
const MAX_CELLS: f64 = 1e9;
/// Largest disc count a scene may ask for; larger sizes are refused before anything is allocated.
pub const MAX_DISCS: u64 = 100_000_000;

/// A preset: physical parameters in, a [`Scene`] out, built as Rust values. A scene file selects one with a
/// `[scenario]` table (`type = "vibrated_box"`, …); registered with `#[typetag::serde(name = "…")]`, so a crate
/// outside granular adds its own in one file.
#[typetag::serde(tag = "type")]
pub trait Scenario: dyn_clone::DynClone + std::fmt::Debug + Send + Sync {
    /// The generated scene: its `domain`, `particles`, `collision` and `boundary` are the scenario's; its `seed`
    /// and `run` are replaced by the file's (or by [`Scene::from_scenario`]'s arguments).
    fn scene(&self) -> Result<Scene, ConfigError>;

    /// What the scenario derived, as TOML comment lines for `granular config show`; by default its parameters.
    fn describe(&self) -> Result<Option<String>, ConfigError> {
        Ok(None)
    }

    /// Observers the scenario's runs need unless `run.observables` says otherwise.
    fn observables(&self) -> Vec<String> {
        vec![]
    }
}

dyn_clone::clone_trait_object!(Scenario);

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// The horizontal axis.
    X,
    /// The vertical axis of discs (gravity usually points along −y), the second horizontal axis of spheres.
    Y,
    /// Spheres: the vertical axis (gravity usually points along −z).
    #[cfg(feature = "dim3")]
    Z,
}

/// The axes in order.
#[cfg(not(feature = "dim3"))]
const ALL_AXES: [Axis; DIM] = [Axis::X, Axis::Y];
/// The axes in order.
#[cfg(feature = "dim3")]
const ALL_AXES: [Axis; DIM] = [Axis::X, Axis::Y, Axis::Z];

/// The simulation box. `Default`: no size (set it), origin at 0, no periodic axis, no gravity, default cells.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    /// Width and height [L_x, L_y]. Along a non-periodic axis this is the extent of the cell grid; discs beyond
    /// it are still simulated (an open top).
    pub size: Vector,
    /// Lower-left corner.
    #[serde(default)]
    pub origin: Vector,
    /// Periodic axes, e.g. `["x", "y"]`.
    #[serde(default)]
    pub periodic: Vec<Axis>,
    /// Uniform acceleration; `[0, 0]` (the default) compiles to gravity-free flight.
    #[serde(default)]
    pub gravity: Vector,
    /// Smallest cell width of the neighbour grid; default (and minimum) the largest disc diameter. Wider cells
    /// trade cell crossings for neighbour tests, which pays in dilute, fast beds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cell_size: Option<f64>,
    /// Rows of the neighbour grid that grow with height, `{ base = 1.2, growth = 1.25 }`: the lowest row `base`
    /// high, each next `growth` times the one below, up to the cell width. Under gravity a dense layer at the
    /// floor then tests few neighbours while a disc aloft crosses few rows. Needs a non-periodic y.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cell_rows: Option<crate::types::CellRows>,
    /// Neighbour lists with shell events instead of cell crossings: the half-width δ of each disc's square (a
    /// sphere's: cubic) shell, in length units; absent: cells. A prediction then tests the listed neighbours
    /// instead of the 3ᵈ cells around a disc, which pays for dense spheres; the cells widen to a diameter + 2δ.
    /// Not with `cell_rows`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub neighbour_shell: Option<f64>,
}

impl Domain {
    /// Periodicity per axis.
    pub fn periodic_axes(&self) -> [bool; DIM] {
        ALL_AXES.map(|a| self.periodic.contains(&a))
    }
}

/// How a group's initial positions are chosen.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Placement {
    /// A square lattice filling the region.
    Lattice,
    /// A triangular (hexagonal close-packed) lattice filling the region, an even number of rows so that it tiles
    /// a periodic box; reaches area fractions up to π/(2√3) ≈ 0.9069. Spheres: the face-centred cubic lattice,
    /// whose (111) planes are that triangular lattice (volume fractions up to π/(3√2) ≈ 0.7405).
    Hexagonal,
    /// Uniformly random, non-overlapping (random sequential addition).
    Random,
    /// Spheres: the face-centred cubic lattice (what `hexagonal` places for spheres, by its own name).
    #[cfg(feature = "dim3")]
    Fcc,
    /// Positions (and velocities and radii, when present) from an extended-XYZ file.
    Xyz(PathBuf),
}

/// A group of identical discs. `Default`: no discs (set `count`), the file's defaults for every other key.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Particles {
    /// Number of discs (for `xyz`, must equal the file's count).
    pub count: u64,
    /// Disc radius (σ = 1 is a diameter of 1, radius 0.5).
    #[serde(default = "half")]
    pub radius: f64,
    /// Disc mass (default 1).
    #[serde(default = "crate::types::one")]
    pub mass: f64,
    /// `random` (default), `lattice`, `hexagonal`, or `{ xyz = "file.xyz" }`.
    #[serde(default = "random")]
    pub placement: Placement,
    /// Initial temperature T = ⟨v_x²⟩ = ⟨v_y²⟩ (per component, m = 1): velocities are Gaussian, then the group's
    /// mean velocity is removed and the spread rescaled so T is exact (groups of two or more discs).
    #[serde(default = "crate::types::one")]
    pub temperature: f64,
    /// Rough discs: initial rotational temperature T_rot = I⟨ω²⟩ (Gaussian spins; default 0, no spin). Refused for
    /// smooth discs. An `omega` column of an XYZ placement takes its place.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotational_temperature: Option<f64>,
    /// Rectangle [[x0, y0], [x1, y1]] to place the discs in; the whole domain if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub region: Option<[Vector; 2]>,
    /// A drift velocity added to every disc of the group after the thermal draw (a launched disc, a moving
    /// slab); none by default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<Vector>,
}

fn half() -> f64 {
    0.5
}
fn random() -> Placement {
    Placement::Random
}

impl Default for Particles {
    fn default() -> Self {
        Particles {
            count: 0,
            radius: half(),
            mass: crate::types::one(),
            placement: random(),
            temperature: crate::types::one(),
            rotational_temperature: None,
            region: None,
            velocity: None,
        }
    }
}

/// When the run ends and what it records.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Run {
    /// Simulated time to run for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
    /// Events (pair + boundary + cell) to run for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub events: Option<u64>,
    /// Interval of simulated time between observable samples.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sample_every: Option<f64>,
    /// Interval of simulated time between snapshots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub snapshot_every: Option<f64>,
    /// What each snapshot writes (`run.snapshot_format`, a word or a list): `"xyz"` (extended XYZ files),
    /// `"vtk"` (VTP and VTU files and the PVD collection), `"gsd"` (frames appended to one
    /// `snapshots/trajectory.gsd`). Not given: xyz and vtk.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub snapshot_format: Option<SnapshotFormats>,
    /// Simulated time discarded from averages at the start.
    #[serde(default)]
    pub equilibrate: f64,
    /// Observers besides the whole-system scalars, by registered name (`"box"`: column density, phase
    /// separation, g(r), f(u_x), spectra, wall flux, profiles) or as a table `{ type = "…", … }` with keys.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub observables: Vec<ObserverSpec>,
}

/// One kind of snapshot file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SnapshotFormat {
    /// Extended XYZ, one file per snapshot.
    Xyz,
    /// VTK polydata and unstructured grid per snapshot, and their collection.
    Vtk,
    /// One GSD trajectory (HOOMD's format) of every snapshot.
    Gsd,
}

/// `run.snapshot_format`: one format (`"gsd"`) or a list (`["xyz", "gsd"]`); written as a list.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SnapshotFormats(pub Vec<SnapshotFormat>);

impl<'de> Deserialize<'de> for SnapshotFormats {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Formats;
        impl<'de> serde::de::Visitor<'de> for Formats {
            type Value = SnapshotFormats;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("\"xyz\", \"vtk\" or \"gsd\", or a list of them")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<SnapshotFormats, E> {
                let one = SnapshotFormat::deserialize(serde::de::value::StrDeserializer::<E>::new(v))?;
                Ok(SnapshotFormats(vec![one]))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<SnapshotFormats, A::Error> {
                let mut all = vec![];
                while let Some(f) = seq.next_element()? {
                    all.push(f);
                }
                Ok(SnapshotFormats(all))
            }
        }
        d.deserialize_any(Formats)
    }
}

impl Run {
    /// Whether snapshots write `format` (`run.snapshot_format`, by default xyz and vtk).
    pub fn snapshots_in(&self, format: SnapshotFormat) -> bool {
        self.snapshot_format.as_ref().map_or(format != SnapshotFormat::Gsd, |f| f.0.contains(&format))
    }

    /// Fresh observers of `run.observables`, in order.
    pub fn observers(&self) -> Result<Vec<Box<dyn Observer>>, ConfigError> {
        self.observables.iter().enumerate().map(|(k, o)| o.build(&format!("run.observables[{k}]"))).collect()
    }
}

/// A whole scene: everything a run needs. `Default`: seed 1, the default domain (give it a size), no discs, the
/// elastic rule, no boundaries, the default run; build the rest with struct-update syntax.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Master seed of the run's random generator.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// The simulation box: size, periodic axes, gravity.
    pub domain: Domain,
    /// Groups of identical discs (`[[particles]]`, at least one).
    pub particles: Vec<Particles>,
    /// The pair collision rule (default `elastic`).
    #[serde(default = "default_rule")]
    pub collision: Box<dyn CollisionRule>,
    /// Walls and bases (`[[boundary]]`, any number).
    #[serde(default)]
    pub boundary: Vec<Box<dyn Boundary>>,
    /// Duration, sampling, snapshots and observers.
    #[serde(default)]
    pub run: Run,
    /// A fluid start at any density: the particles placed shrunk, melted and grown to their radii (`[grow]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grow: Option<Grow>,
    /// Folder that relative file paths in this scene are resolved against (not a key of the file).
    #[serde(skip)]
    pub base_dir: PathBuf,
    /// What a `[scenario]` derived, as TOML comments (not a key of the file).
    #[serde(skip)]
    pub header: String,
}

fn default_seed() -> u64 {
    1
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            seed: default_seed(),
            domain: Domain::default(),
            particles: vec![],
            collision: default_rule(),
            boundary: vec![],
            run: Run::default(),
            grow: None,
            base_dir: PathBuf::new(),
            header: String::new(),
        }
    }
}
fn default_rule() -> Box<dyn CollisionRule> {
    Box::new(Elastic {})
}

impl Scene {
    /// Check every value against what the engine allows, naming the key.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let d = &self.domain;
        for (a, &l) in d.size.iter().enumerate() {
            check_positive(&format!("domain.size[{a}]"), l)?;
        }
        check_finite_vector("domain.origin", d.origin)?;
        check_finite_vector("domain.gravity", d.gravity)?;
        if let Some(c) = d.cell_size {
            check_positive("domain.cell_size", c)?;
        }
        if let Some(shell) = d.neighbour_shell {
            check_positive("domain.neighbour_shell", shell)?;
            if d.cell_rows.is_some() {
                return Err(ConfigError::invalid(
                    "domain.neighbour_shell",
                    shell,
                    "either neighbour lists or graded cell rows (domain.cell_rows), not both",
                ));
            }
        }
        if let Some(rows) = d.cell_rows {
            check_positive("domain.cell_rows.base", rows.base)?;
            check_range("domain.cell_rows.growth", rows.growth, 1.0, 10.0)?;
            if let Some(cap) = rows.cap {
                check_range("domain.cell_rows.cap", cap, rows.base, f64::MAX)?;
            }
            if d.periodic_axes()[UP] {
                let up = AXES[UP];
                return Err(ConfigError::invalid(
                    "domain.cell_rows",
                    format!("{{ base = {}, growth = {} }}", rows.base, rows.growth),
                    format!(
                        "graded rows only along a non-periodic {up}: drop \"{up}\" from domain.periodic or drop cell_rows"
                    ),
                ));
            }
        }
        if self.particles.is_empty() {
            return Err(ConfigError::invalid("particles", "[]", "at least one [[particles]] group"));
        }
        let mut total = 0u64;
        for (k, p) in self.particles.iter().enumerate() {
            let key = |f: &str| format!("particles[{k}].{f}");
            if p.count == 0 || p.count > MAX_DISCS {
                return Err(ConfigError::invalid(key("count"), p.count, format!("an integer in [1, {MAX_DISCS}]")));
            }
            total = total.saturating_add(p.count);
            check_positive(&key("radius"), p.radius)?;
            check_positive(&key("mass"), p.mass)?;
            check_range(&key("temperature"), p.temperature, 0.0, f64::MAX)?;
            if let Some(t) = p.rotational_temperature {
                check_range(&key("rotational_temperature"), t, 0.0, f64::MAX)?;
                if self.collision.inertia().is_none() {
                    return Err(ConfigError::invalid(
                        key("rotational_temperature"),
                        t,
                        "no rotational temperature while the discs are smooth: choose a rough collision rule \
                         (`type = \"rough\"` or `\"walton\"`, or either as `tc`'s inner)",
                    ));
                }
            }
            if let Some(v) = p.velocity {
                check_finite_vector(&key("velocity"), v)?;
            }
            if let Some([lo, hi]) = p.region {
                check_finite_vector(&key("region[0]"), lo)?;
                check_finite_vector(&key("region[1]"), hi)?;
                if !(0..DIM).all(|a| hi[a] > lo[a]) {
                    return Err(ConfigError::invalid(
                        key("region"),
                        format!("[{}, {}]", fmt_vector(lo), fmt_vector(hi)),
                        if DIM == 2 {
                            "[[x0, y0], [x1, y1]] with x1 > x0 and y1 > y0"
                        } else {
                            "[[x0, y0, z0], [x1, y1, z1]] with x1 > x0, y1 > y0 and z1 > z0"
                        },
                    ));
                }
            }
        }
        if total > MAX_DISCS {
            return Err(ConfigError::invalid("particles[*].count (sum)", total, format!("at most {MAX_DISCS}")));
        }
        // The cell grid is allocated from the domain: refuse absurd sizes before any allocation.
        let diameter = self.particles.iter().map(|p| 2.0 * p.radius).fold(0.0, f64::max);
        let listed = d.neighbour_shell.map_or(diameter, |s| crate::types::listed_cell_width(s, diameter));
        let width = listed.max(d.cell_size.unwrap_or(0.0));
        // Graded rows are no thinner than their base (at least a diameter): at most that many more rows.
        let row = d.cell_rows.map_or(width, |r| r.base.max(diameter).min(width));
        let cells: f64 = (0..DIM).map(|a| (d.size[a] / if a == UP { row } else { width }).floor().max(1.0)).product();
        if cells > MAX_CELLS {
            return Err(ConfigError::invalid(
                "domain.size",
                format!("{:?}", d.size),
                format!(
                    "a domain of at most {MAX_CELLS:e} cells of width {width}{} (this one needs {cells:.3e}); \
                     shrink it or set a larger domain.cell_size",
                    if row < width { format!(" and rows from {row} high (domain.cell_rows)") } else { String::new() }
                ),
            ));
        }
        for (k, p) in self.particles.iter().enumerate() {
            if let Some([lo, hi]) = p.region {
                let inside = (0..DIM).all(|a| lo[a] >= d.origin[a] - 1e-9 && hi[a] <= d.origin[a] + d.size[a] + 1e-9);
                if !inside {
                    let top = crate::types::math::add(d.origin, d.size);
                    return Err(ConfigError::invalid(
                        format!("particles[{k}].region"),
                        format!("[{}, {}]", fmt_vector(lo), fmt_vector(hi)),
                        format!(
                            "a {} inside the domain [{}, {}]",
                            if DIM == 2 { "rectangle" } else { "box" },
                            fmt_vector(d.origin),
                            fmt_vector(top)
                        ),
                    ));
                }
            }
        }
        if let Some(g) = &self.grow {
            g.validate()?;
        }
        self.collision.validate("collision")?;
        let info = self.domain_info();
        for (k, b) in self.boundary.iter().enumerate() {
            b.validate(&format!("boundary[{k}]"), &info)?;
            if b.is_rough() && self.collision.inertia().is_none() {
                return Err(ConfigError::invalid(
                    format!("boundary[{k}].tangential_restitution"),
                    "(set)",
                    "no tangential restitution while the discs are smooth: a boundary can only spin rough discs, so \
                     choose a rough collision rule (`type = \"rough\"` or `\"walton\"`, or either as `tc`'s inner)",
                ));
            }
        }
        for (k, o) in self.run.observables.iter().enumerate() {
            if o.name() == "spin_distribution" && self.collision.inertia().is_none() {
                return Err(ConfigError::invalid(
                    format!("run.observables[{k}]"),
                    "spin_distribution",
                    "an observer of these discs: smooth discs have no spin (choose a rough collision rule)",
                ));
            }
        }
        let r = &self.run;
        if r.time.is_none() && r.events.is_none() {
            return Err(ConfigError::invalid("run", "{}", "`run.time` and/or `run.events` to say when the run ends"));
        }
        if let Some(t) = r.time {
            check_positive("run.time", t)?;
        }
        if r.events == Some(0) {
            return Err(ConfigError::invalid("run.events", 0, "an integer ≥ 1"));
        }
        // Intervals so fine that the run would be all sampling (or never end) are refused.
        for (key, every, most) in
            [("run.sample_every", r.sample_every, MAX_SAMPLES), ("run.snapshot_every", r.snapshot_every, MAX_SNAPSHOTS)]
        {
            let Some(every) = every else { continue };
            check_positive(key, every)?;
            let count = r.time.map_or(0.0, |t| t / every);
            if every < MIN_INTERVAL || count > most {
                return Err(ConfigError::invalid(
                    key,
                    format!("{every:?}"),
                    format!("an interval ≥ {MIN_INTERVAL:e} giving at most {most:e} per run (run.time / {key})"),
                ));
            }
        }
        check_range("run.equilibrate", r.equilibrate, 0.0, f64::MAX)?;
        if r.snapshot_format.as_ref().is_some_and(|f| f.0.is_empty()) {
            return Err(ConfigError::invalid(
                "run.snapshot_format",
                "[]",
                "\"xyz\", \"vtk\" or \"gsd\", or a list of them",
            ));
        }
        r.observers()?;
        Ok(())
    }

    /// Geometry of the domain as the engine sees it.
    pub fn domain_info(&self) -> crate::types::DomainInfo {
        crate::types::DomainInfo {
            origin: self.domain.origin,
            length: self.domain.size,
            periodic: self.domain.periodic_axes(),
            gravity: self.domain.gravity,
            cell_size: self.domain.cell_size.unwrap_or(0.0),
            cell_rows: self.domain.cell_rows,
            neighbour_shell: self.domain.neighbour_shell.unwrap_or(0.0),
        }
    }

    /// Total number of discs.
    pub fn disc_count(&self) -> u64 {
        self.particles.iter().map(|p| p.count).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = r#"
        [domain]
        size = [10.0, 10.0]
        periodic = ["x", "y"]
        [[particles]]
        count = 20
        placement = "lattice"
        [run]
        time = 1.0
    "#;

    /// The `Default`s a Rust caller builds from are the file's defaults: a scene written as values with only the
    /// required keys set serialises to exactly what the same keys in a file parse to, every part included (walls
    /// and each base with its drive-derived keys given).
    #[test]
    fn rust_defaults_are_the_file_defaults() {
        use crate::boundary::{SawtoothBase, StochasticBase, ThermalBase, VibratingBase, Wall};
        let text = r#"
            [domain]
            size = [10.0, 10.0]
            [[particles]]
            count = 20
            [[boundary]]
            type = "wall"
            point = [0.0, 0.0]
            normal = [0.0, 1.0]
            [[boundary]]
            type = "vibrating_base"
            amplitude = 0.1
            omega = 3.0
            [[boundary]]
            type = "stochastic_base"
            amplitude = 0.1
            omega = 3.0
            [[boundary]]
            type = "thermal_base"
            temperature = 2.0
            [[boundary]]
            type = "sawtooth_base"
            speed = 0.3
            [run]
            time = 1.0
        "#;
        let values = Scene {
            domain: Domain { size: [10.0, 10.0], ..Domain::default() },
            particles: vec![Particles { count: 20, ..Particles::default() }],
            boundary: vec![
                Box::new(Wall::default()),
                Box::new(VibratingBase { amplitude: 0.1, omega: 3.0, ..VibratingBase::default() }),
                Box::new(StochasticBase { amplitude: 0.1, omega: 3.0, ..StochasticBase::default() }),
                Box::new(ThermalBase { temperature: 2.0, ..ThermalBase::default() }),
                Box::new(SawtoothBase { speed: 0.3, ..SawtoothBase::default() }),
            ],
            run: Run { time: Some(1.0), ..Run::default() },
            ..Scene::default()
        };
        values.validate().unwrap();
        assert_eq!(values.to_toml(), Scene::parse(text, "file", &[]).unwrap().to_toml());
    }

    #[test]
    fn overrides_reach_tables_and_array_entries() {
        let s = Scene::parse(
            SCENE,
            "t",
            &[
                "particles.0.count=30".into(),
                "collision.type=constant".into(),
                "collision.restitution=0.8".into(),
                "run.sample_every=0.5".into(),
            ],
        )
        .unwrap();
        assert_eq!(s.particles[0].count, 30);
        assert_eq!(s.run.sample_every, Some(0.5));
        assert!(!s.collision.is_elastic());
        let err = Scene::parse(SCENE, "t", &["particles.3.count=1".into()]).unwrap_err().to_string();
        assert!(err.contains("out of range"), "{err}");
    }

    #[test]
    fn resolved_scene_round_trips() {
        let s = Scene::parse(SCENE, "t", &[]).unwrap();
        let shown = s.to_toml();
        let again = Scene::parse(&shown, "shown", &[]).unwrap();
        assert_eq!(again.to_toml(), shown);
        assert!(shown.contains("radius = 0.5") && shown.contains("type = \"elastic\""), "{shown}");
    }

    #[test]
    fn bad_values_name_their_key() {
        let cases = [
            ("particles.0.radius=-1", "particles[0].radius"),
            ("collision.type=constant", "restitution"),
            ("collision.type=bogus", "bogus"),
            ("domain.colour=1", "colour"),
            ("particles.0.placement=\"hexagon\"", "hexagon"),
        ];
        for (set, needle) in cases {
            let err = Scene::parse(SCENE, "t", &[set.to_string()]).unwrap_err().to_string();
            assert!(err.contains(needle), "{set}: {err}");
        }
        let err = Scene::parse(SCENE, "t", &["collision.type=constant".into(), "collision.restitution=1.5".into()])
            .unwrap_err()
            .to_string();
        assert!(err.contains("collision.restitution") && err.contains("[0, 1]"), "{err}");
    }
}
