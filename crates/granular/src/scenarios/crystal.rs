//! A periodic hexagonal crystal at a given area fraction (`[scenario] type = "crystal"`): the start of a
//! compression towards close packing, φ_cp = π/(2√3). Spheres (`dimensions = 3`): a face-centred cubic crystal
//! of k × k × k unit cells (count = 4k³) in a periodic cube, φ_cp = π/(3√2).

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
    /// Area fraction φ, below close packing (spheres: the volume fraction).
    pub area_fraction: f64,
    /// 2 (discs; the default) or 3 (spheres: an FCC cube, `count` = 4k³, `per_row` left at its default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dimensions: Option<u64>,
}

#[typetag::serde(name = "crystal")]
impl Scenario for Crystal {
    fn scene(&self) -> Result<Scene, ConfigError> {
        super::check_dimensions(self.dimensions)?;
        #[cfg(feature = "dim3")]
        return self.fcc();
        #[cfg(not(feature = "dim3"))]
        self.hexagonal()
    }
}

impl Crystal {
    /// Discs: the triangular lattice of `per_row` discs per row.
    #[cfg(not(feature = "dim3"))]
    fn hexagonal(&self) -> Result<Scene, ConfigError> {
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

    /// Spheres: k × k × k face-centred cubic unit cells of side a = (2π/(3φ))^⅓ (four spheres each, volume
    /// fraction 4 (π/6)/a³ = φ).
    #[cfg(feature = "dim3")]
    fn fcc(&self) -> Result<Scene, ConfigError> {
        let close = std::f64::consts::PI / (3.0 * 2f64.sqrt());
        check_range("scenario.area_fraction", self.area_fraction, 1e-9, close * (1.0 - 1e-9))?;
        if self.per_row != twenty() {
            return Err(ConfigError::invalid(
                "scenario.per_row",
                self.per_row,
                "no per_row for spheres: the crystal is a cube of k × k × k unit cells, count = 4k³",
            ));
        }
        let k = ((self.count / 4) as f64).cbrt().round() as u64;
        if k == 0 || 4 * k * k * k != self.count {
            return Err(ConfigError::invalid(
                "scenario.count",
                self.count,
                "4k³ for spheres (k × k × k face-centred cubic unit cells: 32, 108, 256, 500, 864, 1372, 2048, 4000, …)",
            ));
        }
        let a = (2.0 * std::f64::consts::PI / (3.0 * self.area_fraction)).cbrt();
        let l = k as f64 * a;
        Ok(Scene {
            domain: Domain { size: [l; 3], periodic: vec![Axis::X, Axis::Y, Axis::Z], ..Domain::default() },
            particles: vec![Particles { count: self.count, placement: Placement::Fcc, ..Particles::default() }],
            collision: Box::new(Elastic {}),
            ..Scene::default()
        })
    }
}
