//! Collision rules: what restitution a pair gets at impact. Selected in a scene file by `[collision] type = "…"`.

pub mod kernels;

use crate::config::ConfigError;
use serde::{Deserialize, Serialize};

/// What a rule may look at when a pair collides.
#[derive(Clone, Copy, Debug)]
pub struct Impact {
    /// Normal impact speed (≥ 0).
    pub normal_speed: f64,
}

/// Normal restitution of a pair collision, registered by name with typetag.
#[typetag::serde(tag = "type")]
pub trait CollisionRule: std::fmt::Debug + Send + Sync {
    /// Coefficient of normal restitution for this impact, in [0, 1].
    fn restitution(&self, impact: &Impact) -> f64;

    /// Whether every collision conserves energy (enables the elastic-only observables).
    fn is_elastic(&self) -> bool {
        false
    }

    /// Reject out-of-range parameters, naming the key (`collision.…`).
    fn validate(&self) -> Result<(), ConfigError> {
        Ok(())
    }
}

/// Elastic collisions, e = 1.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Elastic {}

#[typetag::serde(name = "elastic")]
impl CollisionRule for Elastic {
    fn restitution(&self, _: &Impact) -> f64 {
        1.0
    }
    fn is_elastic(&self) -> bool {
        true
    }
}

/// Constant normal restitution e.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Constant {
    /// Coefficient of normal restitution, 0 ≤ e ≤ 1.
    pub restitution: f64,
}

#[typetag::serde(name = "constant")]
impl CollisionRule for Constant {
    fn restitution(&self, _: &Impact) -> f64 {
        self.restitution
    }
    fn is_elastic(&self) -> bool {
        self.restitution == 1.0
    }
    fn validate(&self) -> Result<(), ConfigError> {
        crate::config::check_range("collision.restitution", self.restitution, 0.0, 1.0)
    }
}
