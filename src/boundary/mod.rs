//! Boundaries: walls and bases that discs hit. Selected in a scene file by `[[boundary]] type = "…"`.
//!
//! Periodic sides are not a boundary object: they are a property of the domain (`[domain] periodic`), because the
//! neighbour search must know them to form minimum images.

mod bases;
mod roots;
mod shapes;
mod wall;

pub use bases::{SawtoothBase, StochasticBase, ThermalBase, VibratingBase, VibratingBaseSmallAmplitude, Weighting};
pub use roots::{Hit, SinusoidContact, earliest_descending_root, eval};
pub use shapes::{BallWall, CompoundWall, CuboidWall, Part, PolylineWall, SegmentWall, Side};
pub use wall::Wall;

use crate::config::ConfigError;
use crate::engine::SimRng;

/// Kinematic state of one disc at the current time, as a boundary sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscState {
    pub pos: [f64; 2],
    pub vel: [f64; 2],
    pub radius: f64,
    pub mass: f64,
    /// At an impact: the collision rule's guard applies (the TC model: the disc collided less than t_c ago), so a
    /// dissipative boundary must reflect elastically. Always false in predictions.
    pub guarded: bool,
}

impl DiscState {
    /// The restitution a boundary with restitution `e` applies to this impact: 1 when guarded.
    #[inline]
    pub fn restitution(&self, e: f64) -> f64 {
        if self.guarded { 1.0 } else { e }
    }
}

/// Geometry of the domain, for boundaries that check where they sit.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
pub struct DomainInfo {
    pub origin: [f64; 2],
    pub length: [f64; 2],
    pub periodic: [bool; 2],
    pub gravity: [f64; 2],
    /// Requested smallest cell width (0: the largest disc diameter).
    pub cell_size: f64,
}

/// A wall or base. Hooks are called once per prediction of a disc and once per hit, never per neighbour test.
#[typetag::serde(tag = "type")]
pub trait Boundary: std::fmt::Debug + Send + Sync {
    /// When the disc (in free flight under `gravity`, at local time `now`) next hits this boundary. Nothing beyond
    /// `horizon` (the disc's earliest other event) is needed: the disc is re-predicted by then.
    fn predict(&self, disc: &DiscState, gravity: [f64; 2], now: f64, horizon: f64) -> Hit;

    /// Change the disc's velocity at impact (the engine books the energy and impulse it gives).
    fn collide(&mut self, disc: &mut DiscState, now: f64, rng: &mut SimRng);

    /// Signed clearance of a disc at `pos`: ≥ 0 on the allowed side, the penetration depth (< 0) otherwise.
    fn clearance(&self, pos: [f64; 2], radius: f64, now: f64) -> f64;

    /// Reject bad parameters, naming the key; `key` is this boundary's path (`boundary[2]`).
    fn validate(&self, key: &str, domain: &DomainInfo) -> Result<(), ConfigError>;

    /// Called before the run starts, with the domain (normalise vectors, precompute).
    fn prepare(&mut self, _domain: &DomainInfo) {}

    /// The clock moved back by `dt` (time re-basing): shift any stored phase.
    fn rebase(&mut self, _dt: f64) {}

    /// Run-time state that is not configuration (a clock phase, say), for checkpoints; empty for most.
    fn save_state(&self) -> Vec<f64> {
        vec![]
    }

    /// Restore what [`Boundary::save_state`] returned (after [`Boundary::prepare`]).
    fn load_state(&mut self, _state: &[f64]) {}

    /// Short name for reports.
    fn label(&self) -> String;

    /// The inward normal of a static flat wall (`None` for anything else): lets observers find side walls.
    fn wall_normal(&self) -> Option<[f64; 2]> {
        None
    }
}
