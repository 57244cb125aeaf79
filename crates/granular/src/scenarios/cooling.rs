//! Homogeneous cooling at constant restitution (`[scenario] type = "cooling"`).

use super::{periodic_box, unit};
use crate::collision::Constant;
use crate::config::{Scenario, Scene};
use crate::types::{ConfigError, check_range};
use serde::{Deserialize, Serialize};

/// Homogeneous cooling of discs with constant restitution in a periodic square box.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cooling {
    /// Number of discs (σ = 1).
    pub count: u64,
    /// Area fraction φ of the discs in the box.
    pub area_fraction: f64,
    /// Constant restitution e in [0, 1].
    pub restitution: f64,
    /// Initial temperature (default 1).
    #[serde(default = "unit")]
    pub temperature: f64,
    /// 2 (discs in a square; the default) or 3 (spheres in a cube, `area_fraction` then the volume fraction):
    /// the `granular` binary runs a scene with `dimensions = 3` with the sphere library.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dimensions: Option<u64>,
}

#[typetag::serde(name = "cooling")]
impl Scenario for Cooling {
    fn scene(&self) -> Result<Scene, ConfigError> {
        check_range("scenario.restitution", self.restitution, 0.0, 1.0)?;
        let rule = Box::new(Constant { restitution: self.restitution });
        super::check_dimensions(self.dimensions)?;
        periodic_box(self.count, self.area_fraction, self.temperature, rule)
    }
}
