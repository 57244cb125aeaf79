//! The elastic hard-disc gas in a periodic square box (`[scenario] type = "equilibrium"`).

use super::{periodic_box, unit};
use crate::collision::Elastic;
use crate::config::{Scenario, Scene};
use crate::types::ConfigError;
use serde::{Deserialize, Serialize};

/// Elastic hard-disc gas in a periodic square box, from a square lattice.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Equilibrium {
    /// Number of discs (σ = 1).
    pub count: u64,
    /// Area fraction φ of the discs in the box.
    pub area_fraction: f64,
    /// Initial temperature (default 1).
    #[serde(default = "unit")]
    pub temperature: f64,
    /// 2 (discs in a square; the default) or 3 (spheres in a cube, `area_fraction` then the volume fraction):
    /// the `granular` binary runs a scene with `dimensions = 3` with the sphere library.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dimensions: Option<u64>,
}

#[typetag::serde(name = "equilibrium")]
impl Scenario for Equilibrium {
    fn scene(&self) -> Result<Scene, ConfigError> {
        super::check_dimensions(self.dimensions)?;
        periodic_box(self.count, self.area_fraction, self.temperature, Box::new(Elastic {}))
    }
}
