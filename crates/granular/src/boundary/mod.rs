//! Boundaries: walls and bases that discs hit. Selected in a scene file by `[[boundary]] type = "…"`.
//!
//! Periodic sides are not a boundary object: they are a property of the domain (`[domain] periodic`), because the
//! neighbour search must know them to form minimum images.
use crate::kernels::SinusoidContact;
use crate::types::math::Vector;
use crate::types::{DiscState, DomainInfo, Hit};

mod bases;
mod drive;
// parry's shapes (the half-space is `wall`).
mod shapes;
mod wall;

pub use bases::{SawtoothBase, StochasticBase, ThermalBase, VibratingBase, VibratingBaseSmallAmplitude, Weighting};
pub use drive::{Base, Drive, advance_phase, base_named, check_given, deserialize_base, fill, is_unset, unset};
pub use shapes::{BallWall, CuboidWall, Rotation, Side};
#[cfg(feature = "dim3")]
pub use shapes::{CapsuleWall, CylinderWall, MeshWall};
#[cfg(not(feature = "dim3"))]
pub use shapes::{CompoundWall, Part, PolylineWall, SegmentWall};
pub use wall::{SideKey, Wall};

use crate::types::{ConfigError, SimRng};

/// A wall or base. Hooks are called once per prediction of a disc and once per hit, never per neighbour test.
///
/// A floor of one's own at y = 0 that sends every disc back up at a fixed speed, selectable from a scene file as
/// `[[boundary]] type = "kick_floor"`; a disc dropped on it bounces to the same height forever:
///
/// ```
/// use granular::kernels::earliest_descending_root;
/// use granular::prelude::*;
/// use serde::{Deserialize, Serialize};
///
/// #[derive(Clone, Debug, Serialize, Deserialize)]
/// struct KickFloor {
///     speed: f64,
/// }
///
/// #[typetag::serde(name = "kick_floor")]
/// impl Boundary for KickFloor {
///     fn predict(&self, d: &DiscState, g: Vector, _now: f64, horizon: f64) -> Hit {
///         // Clearance h(t) = y − r + v_y t + ½ g_y t², a quadratic.
///         earliest_descending_root(&[d.pos[1] - d.radius, d.vel[1], 0.5 * g[1]], horizon)
///     }
///     fn collide(&mut self, d: &mut DiscState, _now: f64, _rng: &mut SimRng) {
///         d.vel[1] = self.speed;
///     }
///     fn clearance(&self, pos: Vector, radius: f64, _now: f64) -> f64 {
///         pos[1] - radius
///     }
///     fn validate(&self, key: &str, _domain: &DomainInfo) -> Result<(), ConfigError> {
///         check_positive(&format!("{key}.speed"), self.speed)
///     }
///     fn label(&self) -> String {
///         format!("kick floor (v = {})", self.speed)
///     }
/// }
///
/// let scene = Scene::parse(
///     r#"
///     [domain]
///     size = [4.0, 4.0]
///     periodic = ["x"]
///     gravity = [0.0, -1.0]
///     [[particles]]
///     count = 1
///     temperature = 0.0
///     region = [[1.0, 0.5], [3.0, 1.5]]
///     [[boundary]]
///     type = "kick_floor"
///     speed = 2.0
///     [run]
///     time = 100.0
///     "#,
///     "inline",
///     &[],
/// )?;
/// struct Bounces;
/// impl WithSimulation for Bounces {
///     type Output = u64;
///     fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> u64 {
///         sim.run(100.0, u64::MAX);
///         sim.counters().boundary
///     }
/// }
/// let hits = build_and(&scene, Bounces)?;
/// // Flights of 2v/g = 4 time units after the first fall: about 25 hits in 100.
/// assert!((24..=26).contains(&hits), "{hits}");
/// # Ok::<(), ConfigError>(())
/// ```
#[typetag::serde(tag = "type")]
pub trait Boundary: dyn_clone::DynClone + std::fmt::Debug + Send + Sync {
    /// When the disc (in free flight under `gravity`, at local time `now`) next hits this boundary. Nothing beyond
    /// `horizon` (the disc's earliest other event) is needed: the disc is re-predicted by then.
    fn predict(&self, disc: &DiscState, gravity: Vector, now: f64, horizon: f64) -> Hit;

    /// Whether [`Boundary::predict`] never looks at `horizon` (it gives the exact contact, or `Never`, however far
    /// away): a disc that only crossed a cell then keeps its prediction, and the engine does not ask again.
    fn ignores_horizon(&self) -> bool {
        false
    }

    /// Change the disc's velocity at impact (the engine books the energy and impulse it gives).
    fn collide(&mut self, disc: &mut DiscState, now: f64, rng: &mut SimRng);

    /// Signed clearance of a disc at `pos`: ≥ 0 on the allowed side, the penetration depth (< 0) otherwise.
    fn clearance(&self, pos: Vector, radius: f64, now: f64) -> f64;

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

    /// Whether impacts change a rough disc's spin (a tangential restitution): such a boundary needs a rough
    /// collision rule, which the engine checks when it builds.
    fn is_rough(&self) -> bool {
        false
    }

    /// The drive of a vibrating or stochastic base (`None` for anything else): lets `compare-bases` give another
    /// base model the equivalent drive.
    fn drive(&self) -> Option<Drive> {
        None
    }

    /// A driven base's [`Base`]: what it takes from a drive, its continuum law, its clock shift. `None` (the
    /// default) for a wall.
    fn as_base(&self) -> Option<&dyn Base> {
        None
    }

    /// [`Boundary::as_base`], to change the base.
    fn as_base_mut(&mut self) -> Option<&mut dyn Base> {
        None
    }

    /// The inward normal of a static flat wall (`None` for anything else).
    fn wall_normal(&self) -> Option<Vector> {
        None
    }

    /// The side of the box this boundary closes, if it is a side wall: what observers of the side walls (the
    /// box's side-wall flux, `lateral_pressure`) count. `None` (the default) for anything else.
    fn side(&self) -> Option<BoxSide> {
        None
    }
}

dyn_clone::clone_trait_object!(Boundary);

/// A side of the box: the wall at its left (x = 0, facing +x) or at its right (facing −x).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoxSide {
    /// The wall facing +x.
    Left,
    /// The wall facing −x.
    Right,
}
