//! `[grow]`: a fluid start at any density — the particles placed at a fraction of their radii, melted, then grown
//! to them in steps (what [`crate::scene::build`] does with it).

use crate::types::{ConfigError, check_positive, check_range};
use serde::{Deserialize, Serialize};

/// Grow the particles to their radii from a shrunken placement: each is placed at `from` × its radius, the scene
/// runs for `melt`, then every `settle` each particle grows by half the room its neighbours and the boundaries
/// leave it (never past its radius), until all have their radii; the run starts at t = 0 from that state. Growth
/// changes no velocity, so an elastic scene keeps its energy. A compression at fixed box: a lattice placed at
/// a volume fraction from³ × φ that melts there (below freezing) is a fluid at φ once grown.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Grow {
    /// The fraction of its radius each particle is placed at, in (0, 1].
    pub from: f64,
    /// Time run at the placed radii before the first growth step (default 10).
    #[serde(default = "ten")]
    pub melt: f64,
    /// Time run between growth steps (default 1).
    #[serde(default = "crate::types::one")]
    pub settle: f64,
    /// Most growth steps before the build gives up, naming this key (default 1000).
    #[serde(default = "thousand")]
    pub steps: u64,
}

fn ten() -> f64 {
    10.0
}

fn thousand() -> u64 {
    1000
}

impl Grow {
    /// Check every value, naming the key.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if !(self.from > 0.0 && self.from <= 1.0) {
            return Err(ConfigError::invalid("grow.from", self.from, "a number in (0, 1]"));
        }
        check_range("grow.melt", self.melt, 0.0, f64::MAX)?;
        check_positive("grow.settle", self.settle)?;
        if self.steps == 0 {
            return Err(ConfigError::invalid("grow.steps", self.steps, "an integer ≥ 1"));
        }
        Ok(())
    }
}
