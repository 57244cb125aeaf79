//! `[scenario] type = "kicked_bed"`: discs under gravity over this crate's kicking base, with this crate's
//! speed-capped collision rule, periodic along x; the physical parameters in, the scene's tables out.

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
    fn tables(&self) -> Result<toml::Table, ConfigError> {
        check_positive("scenario.width", self.width)?;
        check_positive("scenario.kick", self.kick)?;
        check_range("scenario.restitution", self.restitution, 0.0, 1.0)?;
        check_positive("scenario.v_max", self.v_max)?;
        // The grid reaches twice the height a kicked disc flies to, v²/2g.
        let (w, n, e, v) = (self.width, self.count, self.restitution, self.v_max);
        let height = (self.kick * self.kick).max(4.0) + 10.0;
        let text = format!(
            "[domain]\nsize = [{w:?}, {height:?}]\nperiodic = [\"x\"]\ngravity = [0.0, -1.0]\n\
             [[particles]]\ncount = {n}\nregion = [[0.0, 1.0], [{w:?}, 10.0]]\ntemperature = 2.0\n\
             [collision]\ntype = \"speed_capped\"\nrestitution = {e:?}\nv_max = {v:?}\n\
             [[boundary]]\ntype = \"kicking_base\"\nheight = 0.0\nspeed = {:?}\n",
            self.kick
        );
        toml::from_str(&text).map_err(|e| ConfigError::invalid("scenario", "(kicked_bed)", e.to_string()))
    }

    fn observables(&self) -> Vec<String> {
        vec!["mean_height".into()]
    }
}
