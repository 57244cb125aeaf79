//! Presets: physical parameters in, a ready [`Scene`] out. A scene file selects one with a `[scenario]` table
//! (`type = "vibrated_box"`, …), which expands into the scene's domain, particles, collision and boundaries.

mod vibrated_box;

pub use vibrated_box::{Derived, VibratedBox};

use crate::config::ConfigError;
use serde::{Deserialize, Serialize};

/// A scenario selectable from a scene file.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Scenario {
    VibratedBox(VibratedBox),
}

impl Scenario {
    /// The generated tables; the file's own `seed` and `[run]` are kept.
    pub fn tables(&self) -> Result<toml::Table, ConfigError> {
        match self {
            Scenario::VibratedBox(b) => b.tables(),
        }
    }

    /// What the scenario derived, as TOML comments.
    pub fn describe(&self) -> Result<String, ConfigError> {
        match self {
            Scenario::VibratedBox(b) => b.describe(),
        }
    }

    /// Observers the scenario's runs need by default.
    pub fn observables(&self) -> Vec<String> {
        match self {
            Scenario::VibratedBox(_) => vec!["box".into()],
        }
    }
}

use crate::collision::{CollisionRule, Constant, Elastic};
use crate::config::{Axis, Domain, Particles, Placement, Run, Scene};

/// Square periodic box holding `n` discs of diameter 1 at area fraction `phi`: side L = √(n π / (4 φ)).
fn periodic_box(n: u64, phi: f64, rule: Box<dyn CollisionRule>, seed: u64) -> Scene {
    let side = (n as f64 * std::f64::consts::PI / (4.0 * phi)).sqrt();
    Scene {
        seed,
        domain: Domain {
            size: [side, side],
            origin: [0.0; 2],
            periodic: vec![Axis::X, Axis::Y],
            gravity: [0.0; 2],
            cell_size: None,
        },
        particles: vec![Particles {
            count: n,
            radius: 0.5,
            mass: 1.0,
            placement: Placement::Lattice,
            temperature: 1.0,
            region: None,
        }],
        collision: rule,
        boundary: vec![],
        run: Run { time: Some(1.0), ..Run::default() },
        base_dir: Default::default(),
        header: String::new(),
    }
}

/// Elastic hard-disc gas at area fraction `phi`, T = 1, started from a square lattice.
pub fn equilibrium(n: u64, phi: f64, seed: u64) -> Scene {
    periodic_box(n, phi, Box::new(Elastic {}), seed)
}

/// Homogeneous cooling of discs with constant restitution `alpha` at area fraction `phi`, T₀ = 1.
pub fn cooling(n: u64, phi: f64, alpha: f64, seed: u64) -> Scene {
    periodic_box(n, phi, Box::new(Constant { restitution: alpha }), seed)
}
