//! Eggers' two vibrated compartments joined by a slit (`[scenario] type = "compartments"`).

use crate::boundary::{Boundary, CompoundWall, Part, Wall};
use crate::collision::Constant;
use crate::config::{Domain, Particles, Scenario, Scene};
use crate::types::{ConfigError, check_positive, check_range};
use serde::{Deserialize, Serialize};

/// Eggers' compartments (Phys. Rev. Lett. 83, 5322, 1999): a vibrated box of two chambers of width
/// `chamber_width` each, separated by a wall with a slit of width `slit_width` at height `slit_height`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Compartments {
    /// Number of discs (σ = 1).
    pub count: u64,
    /// Width of each chamber.
    pub chamber_width: f64,
    /// Height of the slit's lower edge above the base.
    pub slit_height: f64,
    /// Height of the slit.
    pub slit_width: f64,
    /// Top of the dividing wall.
    pub divider_height: f64,
    /// Restitution of disc–disc collisions.
    pub restitution: f64,
    /// The base: a registered base with all its keys (`amplitude`, `omega`, … as the base needs; no drive
    /// derives them here).
    #[serde(deserialize_with = "crate::boundary::deserialize_base")]
    pub base: Box<dyn Boundary>,
}

#[typetag::serde(name = "compartments")]
impl Scenario for Compartments {
    fn scene(&self) -> Result<Scene, ConfigError> {
        check_positive("scenario.chamber_width", self.chamber_width)?;
        check_positive("scenario.slit_width", self.slit_width)?;
        check_range("scenario.slit_height", self.slit_height, 0.0, f64::MAX)?;
        check_range("scenario.restitution", self.restitution, 0.0, 1.0)?;
        if self.divider_height <= self.slit_height + self.slit_width {
            return Err(ConfigError::invalid(
                "scenario.divider_height",
                self.divider_height,
                "a height above the slit's top (slit_height + slit_width)",
            ));
        }
        let (c, n, e) = (self.chamber_width, self.count, self.restitution);
        let (low, high, top) = (self.slit_height, self.slit_height + self.slit_width, self.divider_height);
        let w = 2.0 * c;
        let divider = vec![Part::Segment { a: [c, 0.0], b: [c, low] }, Part::Segment { a: [c, high], b: [c, top] }];
        Ok(Scene {
            domain: Domain { size: [w, 2.0 * top], gravity: [0.0, -1.0], ..Domain::default() },
            particles: vec![Particles { count: n, region: Some([[0.0, 0.6], [w, top]]), ..Particles::default() }],
            collision: Box::new(Constant { restitution: e }),
            boundary: vec![
                self.base.clone(),
                Box::new(Wall { point: [0.0, 0.0], normal: [1.0, 0.0], ..Wall::default() }),
                Box::new(Wall { point: [w, 0.0], normal: [-1.0, 0.0], ..Wall::default() }),
                Box::new(CompoundWall::new(divider, 1.0)),
            ],
            ..Scene::default()
        })
    }

    fn observables(&self) -> Vec<String> {
        vec!["box".into()]
    }
}
