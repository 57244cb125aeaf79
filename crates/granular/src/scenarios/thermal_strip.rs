//! A strip between a thermal wall and an elastic wall (`[scenario] type = "thermal_strip"`).

use super::unit;
use crate::boundary::{ThermalBase, Wall};
use crate::collision::Constant;
use crate::config::{Axis, Domain, Particles, Scenario, Scene};
use crate::types::{ConfigError, check_positive, check_range};
use serde::{Deserialize, Serialize};

/// Discs between a thermal wall (bottom, T_w) and an elastic wall (top), periodic along x, no gravity.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThermalStrip {
    /// Number of discs (σ = 1).
    pub count: u64,
    /// Width of the strip (periodic along x).
    pub width: f64,
    /// Height: the elastic wall's y.
    pub height: f64,
    /// Temperature T_w of the thermal wall at y = 0.
    pub wall_temperature: f64,
    /// Restitution of disc–disc collisions.
    #[serde(default = "unit")]
    pub restitution: f64,
}

#[typetag::serde(name = "thermal_strip")]
impl Scenario for ThermalStrip {
    fn scene(&self) -> Result<Scene, ConfigError> {
        check_positive("scenario.width", self.width)?;
        check_positive("scenario.height", self.height)?;
        check_range("scenario.wall_temperature", self.wall_temperature, 0.0, f64::MAX)?;
        check_range("scenario.restitution", self.restitution, 0.0, 1.0)?;
        let (w, h, t, e, n) = (self.width, self.height, self.wall_temperature, self.restitution, self.count);
        Ok(Scene {
            domain: Domain { size: [w, h], periodic: vec![Axis::X], ..Domain::default() },
            particles: vec![Particles { count: n, temperature: t, ..Particles::default() }],
            collision: Box::new(Constant { restitution: e }),
            boundary: vec![
                Box::new(ThermalBase { temperature: t, ..ThermalBase::default() }),
                Box::new(Wall { point: [0.0, h], normal: [0.0, -1.0], ..Wall::default() }),
            ],
            ..Scene::default()
        })
    }
}
