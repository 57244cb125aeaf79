//! A periodic hexagonal crystal at a given area fraction (`[scenario] type = "crystal"`): the start of a
//! compression towards close packing, φ_cp = π/(2√3).

use crate::collision::Elastic;
use crate::config::{Axis, Domain, Particles, Placement, Scenario, Scene};
use crate::types::{ConfigError, check_range};
use serde::{Deserialize, Serialize};

fn twenty() -> u64 {
    20
}

/// `count` elastic discs (σ = 1) on a triangular lattice of `per_row` discs per row, filling a periodic box at
/// area fraction φ: spacing a = √(π/(2√3 φ)), box `per_row` a × rows a√3/2.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Crystal {
    /// Number of discs, a multiple of `per_row` giving an even number of rows.
    pub count: u64,
    /// Discs per row (default 20).
    #[serde(default = "twenty")]
    pub per_row: u64,
    /// Area fraction φ, below close packing.
    pub area_fraction: f64,
}

#[typetag::serde(name = "crystal")]
impl Scenario for Crystal {
    fn scene(&self) -> Result<Scene, ConfigError> {
        let close = std::f64::consts::PI / (2.0 * 3f64.sqrt());
        check_range("scenario.area_fraction", self.area_fraction, 1e-9, close * (1.0 - 1e-9))?;
        let rows = self.count.checked_div(self.per_row).unwrap_or(0);
        if rows == 0 || self.count % self.per_row != 0 || rows % 2 != 0 {
            return Err(ConfigError::invalid(
                "scenario.count",
                self.count,
                format!("a multiple of per_row = {} giving an even number of rows", self.per_row),
            ));
        }
        let a = (std::f64::consts::PI / (2.0 * 3f64.sqrt() * self.area_fraction)).sqrt();
        let (w, h, n) = (self.per_row as f64 * a, rows as f64 * a * 3f64.sqrt() / 2.0, self.count);
        Ok(Scene {
            domain: Domain { size: [w, h], periodic: vec![Axis::X, Axis::Y], ..Domain::default() },
            particles: vec![Particles { count: n, placement: Placement::Hexagonal, ..Particles::default() }],
            collision: Box::new(Elastic {}),
            ..Scene::default()
        })
    }
}
