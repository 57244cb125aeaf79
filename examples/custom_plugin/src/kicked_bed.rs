//! `[scenario] type = "kicked_bed"`: discs under gravity over this crate's kicking base, with this crate's
//! speed-capped collision rule, periodic along x; the physical parameters in, the scene's tables out.

use super::{KickingBase, SpeedCapped};
use granular::config::{Axis, Domain, Particles};
use granular::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KickedBed {
    /// Number of discs (σ = 1).
    count: u64,
    /// Width of the periodic box.
    width: f64,
    /// Normal speed every disc leaves the base with.
    kick: f64,
    /// Restitution of collisions slower than `v_max`.
    restitution: f64,
    /// Impact speed above which collisions are elastic.
    v_max: f64,
}

#[typetag::serde(name = "kicked_bed")]
impl Scenario for KickedBed {
    fn scene(&self) -> Result<Scene, ConfigError> {
        check_positive("scenario.width", self.width)?;
        check_positive("scenario.kick", self.kick)?;
        check_range("scenario.restitution", self.restitution, 0.0, 1.0)?;
        check_positive("scenario.v_max", self.v_max)?;
        // The grid reaches twice the height a kicked disc flies to, v²/2g.
        let (w, height) = (self.width, (self.kick * self.kick).max(4.0) + 10.0);
        Ok(Scene {
            domain: Domain { size: [w, height], periodic: vec![Axis::X], gravity: [0.0, -1.0], ..Domain::default() },
            particles: vec![Particles {
                count: self.count,
                region: Some([[0.0, 1.0], [w, 10.0]]),
                temperature: 2.0,
                ..Particles::default()
            }],
            collision: Box::new(SpeedCapped { restitution: self.restitution, v_max: self.v_max }),
            boundary: vec![Box::new(KickingBase { height: 0.0, speed: self.kick })],
            ..Scene::default()
        })
    }

    fn observables(&self) -> Vec<String> {
        vec!["mean_height".into()]
    }
}
