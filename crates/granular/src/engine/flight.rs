//! Free flight between events: ballistic or under uniform gravity.
//!
//! The engine is generic over [`FreeFlight`], so a gravity-free scene compiles to code with no gravity terms
//! (the zero vector is a constant of [`Ballistic`]).

use crate::types::math::{Vector, ZERO};
use serde::{Deserialize, Serialize};

/// Trajectory model between events: r(t) = r + v t + ½ g t², v(t) = v + g t.
pub trait FreeFlight: Copy + Send + Sync + std::fmt::Debug + 'static {
    /// Acceleration applied to every disc.
    fn gravity(&self) -> Vector;

    /// Position and velocity after a flight of `dt`.
    #[inline(always)]
    fn advance(&self, pos: Vector, vel: Vector, dt: f64) -> (Vector, Vector) {
        let g = self.gravity();
        (std::array::from_fn(|a| pos[a] + dt * (vel[a] + 0.5 * g[a] * dt)), std::array::from_fn(|a| vel[a] + g[a] * dt))
    }
}

/// Straight-line flight (no external field).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Ballistic;

impl FreeFlight for Ballistic {
    #[inline(always)]
    fn gravity(&self) -> Vector {
        ZERO
    }

    /// r + v t, v: the trait's parabola with g = 0 gives the same numbers (v + 0·t is v, bar a zero's sign), but a
    /// compiler may not drop the zero terms (0·t is not a constant in floating point), and they cost six operations
    /// per disc in three dimensions on every neighbour test.
    #[inline(always)]
    fn advance(&self, pos: Vector, vel: Vector, dt: f64) -> (Vector, Vector) {
        (std::array::from_fn(|a| pos[a] + dt * vel[a]), vel)
    }
}

/// Parabolic flight under a uniform acceleration `g`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Gravity {
    /// Acceleration vector (σ = m = 1 units; the paper's scenes use [0, −1], spheres' beds [0, 0, −1]).
    pub g: Vector,
}

impl FreeFlight for Gravity {
    #[inline(always)]
    fn gravity(&self) -> Vector {
        self.g
    }
}
