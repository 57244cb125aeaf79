//! How a driven base describes its drive, and what each base model takes from such a description: a scenario
//! (the paper's box) and `granular compare-bases` swap base models at an equivalent drive without knowing them.
//!
//! Every base model registers a [`BaseModel`] under its own `type` name beside its [`Boundary`](super::Boundary) implementation,
//! so a new base is one file: `base_model("my_base")` finds it, and `fill` says which of its keys a drive sets.

use crate::types::{BaseLaw, ConfigError};
use serde::Deserialize;

/// A drive, in the terms every base model can take its parameters from.
///
/// The "equivalent" drive of each model is defined once, by that model's [`BaseModel::fill`]: a vibrating or
/// stochastic base takes `amplitude` and `omega`, a sawtooth base the wall speed aω, a thermal base
/// `temperature`. `temperature` is the scenario's reference temperature when a scenario describes the drive
/// (the paper's T_ref), and the wall's mean-square velocity ½(aω)² when only a vibration is known
/// ([`Drive::of_vibration`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    /// Amplitude a of the base's vibration.
    pub amplitude: f64,
    /// Radian frequency ω of the vibration.
    pub omega: f64,
    /// The temperature a thermal base is given at this drive.
    pub temperature: f64,
}

impl Drive {
    /// A vibration of amplitude a and frequency ω; its thermal equivalent is the wall's ⟨U²⟩ = ½(aω)².
    pub fn of_vibration(amplitude: f64, omega: f64) -> Drive {
        Drive { amplitude, omega, temperature: 0.5 * (amplitude * omega).powi(2) }
    }

    /// Peak wall speed aω.
    pub fn wall_speed(&self) -> f64 {
        self.amplitude * self.omega
    }
}

/// What one base model takes from a [`Drive`]; registered with `#[typetag::serde(name = "<the base's type>")]`
/// on an empty struct, beside the base's [`Boundary`](super::Boundary) implementation.
#[typetag::serde(tag = "type")]
pub trait BaseModel: std::fmt::Debug {
    /// Insert the keys this base derives from `drive` into its table `base`, keeping any the user gave.
    fn fill(&self, drive: &Drive, base: &mut toml::Table);

    /// Whether the base has a `restitution` key (kept from the base it replaces in `compare-bases`).
    fn has_restitution(&self) -> bool {
        true
    }

    /// The base's law for a continuum theory, read from its filled table `base` (`None`: the base has none).
    fn law(&self, _base: &toml::Table) -> Option<BaseLaw> {
        None
    }

    /// Lowest position of the base surface relative to its mean plane at this drive (−a for a moving base).
    fn lowest(&self, _drive: &Drive) -> f64 {
        0.0
    }

    /// Its filled table `base` for a simulation whose clock starts `elapsed` time units into this one's (a bed
    /// rebuilt mid-run from its discs): a base that moves in time advances its phase so that its surface stays
    /// where it was; a time-independent base (the default) keeps the table.
    fn shift_clock(&self, _base: &mut toml::Table, _elapsed: f64) {}
}

/// Advance a sinusoidal base's `phase` (default 0) by ω·`elapsed`, modulo 2π: [`BaseModel::shift_clock`] of the
/// bases that move as a sin(ωt + φ).
pub fn advance_phase(base: &mut toml::Table, elapsed: f64) {
    let get = |k: &str| base.get(k).and_then(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)));
    let (omega, phase) = (get("omega").unwrap_or(0.0), get("phase").unwrap_or(0.0));
    base.insert("phase".into(), toml::Value::Float((phase + omega * elapsed).rem_euclid(std::f64::consts::TAU)));
}

/// The registered base model called `kind`; an unknown name is an error that lists the registered ones.
pub fn base_model(key: &str, kind: &str) -> Result<Box<dyn BaseModel>, ConfigError> {
    let mut t = toml::Table::new();
    t.insert("type".into(), toml::Value::String(kind.into()));
    Box::<dyn BaseModel>::deserialize(toml::Value::Table(t)).map_err(|e| {
        ConfigError::invalid(key, format!("\"{kind}\""), format!("a registered base model ({})", first_line(&e)))
    })
}

/// The first line of a deserializer's message (toml appends where in the table it was).
fn first_line(e: &impl std::fmt::Display) -> String {
    e.to_string().lines().next().unwrap_or_default().to_string()
}

/// Insert `key = value` into `table` unless the user gave it.
pub fn fill_key(table: &mut toml::Table, key: &str, value: f64) {
    table.entry(key.to_string()).or_insert(toml::Value::Float(value));
}

/// The number under `key` of a base's table (integers read as floats), or `default`.
pub fn number_or(base: &toml::Table, key: &str, default: f64) -> f64 {
    match base.get(key) {
        Some(toml::Value::Float(x)) => *x,
        Some(toml::Value::Integer(i)) => *i as f64,
        _ => default,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::Boundary;
    use crate::types::{DiscState, DomainInfo, SimRng};
    use rand::SeedableRng;

    /// A base rebuilt on a clock started `elapsed` later, its table passed through `shift_clock`, is the same base:
    /// the wall velocity an impact sees at absolute time t equals the original's, for both sinusoidal bases; a
    /// time-independent base keeps its table.
    #[test]
    fn a_shifted_clock_keeps_the_base_where_it_was() {
        let domain = DomainInfo {
            origin: [0.0; 2],
            length: [10.0, 10.0],
            periodic: [true, false],
            gravity: [0.0, -1.0],
            ..Default::default()
        };
        for kind in ["vibrating_base", "vibrating_base_small_amplitude"] {
            let table: toml::Table =
                toml::from_str(&format!("type = \"{kind}\"\namplitude = 0.01\nomega = 37.0\nphase = 0.4")).unwrap();
            let elapsed = 12_345.678;
            let mut shifted = table.clone();
            base_model("type", kind).unwrap().shift_clock(&mut shifted, elapsed);
            let build = |t: &toml::Table| {
                let mut b = Box::<dyn Boundary>::deserialize(toml::Value::Table(t.clone())).unwrap();
                b.prepare(&domain);
                b
            };
            let (mut original, mut later) = (build(&table), build(&shifted));
            let mut rng = SimRng::seed_from_u64(1);
            for t in [12_345.678, 12_400.0, 13_001.25] {
                let disc = DiscState::smooth([5.0, 0.5], [0.3, -2.0], 0.5, 1.0);
                let (mut a, mut b) = (disc, disc);
                original.collide(&mut a, t, &mut rng);
                later.collide(&mut b, t - elapsed, &mut rng);
                assert!((a.vel[1] - b.vel[1]).abs() < 1e-9, "{kind} at t = {t}: {} against {}", a.vel[1], b.vel[1]);
                assert!(a.vel[1] > 0.0);
            }
        }
        let thermal: toml::Table = toml::from_str("type = \"thermal_base\"\ntemperature = 2.0").unwrap();
        let mut same = thermal.clone();
        base_model("type", "thermal_base").unwrap().shift_clock(&mut same, 99.0);
        assert_eq!(same, thermal);
    }
}
