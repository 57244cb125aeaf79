//! Plain types at the bottom of the crate: they import nothing from it, and everything else builds on them.
//!
//! The seeded generator, the domain's geometry and the one minimum-image rule, the disc and impact records that
//! the engine hands to its plug-ins, what a boundary predicts ([`Hit`]), and parameter and build errors with the
//! `check_*` helpers that name the offending key.

mod error;
pub mod math;

use math::{DIM, Spin, Vector};

pub use error::{BuildError, ConfigError, ReadError, RestoreError, check_finite_vector, check_positive, check_range};

/// The engine's random generator: xoshiro256++, the same stream on every platform for a given seed.
pub type SimRng = rand_xoshiro::Xoshiro256PlusPlus;

/// Largest overlap of two discs or penetration of a disc into a wall (σ) that counts as roundoff: audits, stress
/// cases and `granular audit` all judge against it.
pub const OVERLAP_TOLERANCE: f64 = 1e-9;

/// 1, the serde default of every restitution and scale factor that defaults to one.
pub fn one() -> f64 {
    1.0
}

/// Minimum-image separation `d` along an axis of length `length`: the nearest periodic image when `periodic`.
///
/// ```
/// use granular::types::minimum_image;
///
/// assert_eq!(minimum_image(2.9, 3.0, true), 2.9 - 3.0);
/// assert_eq!(minimum_image(2.9, 3.0, false), 2.9);
/// ```
#[inline(always)]
pub fn minimum_image(d: f64, length: f64, periodic: bool) -> f64 {
    if !periodic {
        return d;
    }
    // d − L·round(d/L) with the rounding done by comparisons where it gives 0 or ±1 (every separation of two
    // positions inside the domain): the same bits, without the library call `round` is on x86-64.
    let x = d / length;
    let k = if x.abs() < 0.5 {
        0.0f64.copysign(x)
    } else if x.abs() < 1.5 {
        1.0f64.copysign(x)
    } else {
        x.round()
    };
    d - length * k
}

/// What a base does to the discs that hit it, in the terms a continuum theory takes as its boundary condition:
/// a base model describes itself by it (`boundary::Base::law`) and `theory::column` reads it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BaseLaw {
    /// Every disc leaves from a Maxwellian flux at this temperature.
    Thermal {
        /// The wall temperature T_w.
        temperature: f64,
    },
    /// A wall whose velocity at impact is U = `speed` cos θ with θ uniform (`sinusoid`), or always `speed`,
    /// with restitution e_w in its own frame.
    Moving {
        /// Peak wall speed (aω), or the constant speed when not `sinusoid`.
        speed: f64,
        /// Whether U is a sinusoid's velocity at a uniformly random phase.
        sinusoid: bool,
        /// Whether the phases are weighted by the relative impact speed |v_n| + U (a vibrating wall's own
        /// statistics) rather than drawn plainly.
        flux_weighted: bool,
        /// Restitution e_w of the impact in the wall's frame.
        restitution: f64,
    },
}

/// Initial state of one disc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscInit {
    /// Position.
    pub pos: Vector,
    /// Velocity.
    pub vel: Vector,
    /// Radius (> 0).
    pub radius: f64,
    /// Mass (> 0).
    pub mass: f64,
}

/// Kinematic state of one disc at the current time, as a boundary sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscState {
    /// Position at the current time.
    pub pos: Vector,
    /// Velocity at the current time.
    pub vel: Vector,
    /// Radius.
    pub radius: f64,
    /// Mass.
    pub mass: f64,
    /// At an impact: the collision rule's guard applies (the TC model: the disc collided less than t_c ago), so a
    /// dissipative boundary must reflect elastically. Always false in predictions.
    pub guarded: bool,
    /// At an impact of a rough disc: its angular velocity ω (a disc's counter-clockwise positive; a sphere's a
    /// vector), which a boundary with tangential restitution may change. 0 in predictions and in smooth scenes.
    pub omega: Spin,
    /// At an impact of a rough disc: its moment of inertia I = q m R²; 0 in predictions and in smooth scenes (no
    /// spin is tracked, and [`DiscState::rough_contact`] leaves the disc alone).
    pub inertia: f64,
}

impl DiscState {
    /// The restitution a boundary with restitution `e` applies to this impact: 1 when guarded.
    #[inline]
    pub fn restitution(&self, e: f64) -> f64 {
        if self.guarded { 1.0 } else { e }
    }

    /// A smooth disc's state (no spin, no guard), as predictions see it.
    pub fn smooth(pos: Vector, vel: Vector, radius: f64, mass: f64) -> DiscState {
        DiscState { pos, vel, radius, mass, guarded: false, omega: Spin::default(), inertia: 0.0 }
    }

    /// Give a rough disc touching a wall the tangential impulse of a tangential restitution `beta` ∈ [−1, 1]: the
    /// contact point's velocity along the wall, g_t = v·t − ωR with t = ẑ × n̂, becomes −β g_t (the wall does not
    /// move along itself). `normal` is the wall's unit normal towards the disc. Returns the kinetic energy lost,
    /// ½ (1 − β²) g_t² / (1/m + R²/I). Leaves a smooth disc (`inertia` = 0) or a guarded impact (elastic and
    /// smooth, as the TC model's pair collisions) alone and returns 0.
    ///
    /// ```
    /// use granular::types::DiscState;
    ///
    /// // A uniform disc (m = 1, R = ½, I = ½ m R² = 1/8) sliding right along a floor without spin, perfectly
    /// // rough (β = 1): t̂ = (−1, 0), g_t = −1, Jt = −(1 + β) g_t / (1/m + R²/I) = 2/3 along t̂, so v_x = 1/3
    /// // and ω = −R Jt / I = −8/3 (rolling clockwise); the contact point's velocity v_x + ωR = −1 is reversed and
    /// // the energy ½ is kept (1/18 + 8/18).
    /// let mut d = DiscState { omega: 0.0, inertia: 0.125, ..DiscState::smooth([0.0, 0.5], [1.0, -1.0], 0.5, 1.0) };
    /// let lost = d.rough_contact([0.0, 1.0], 1.0);
    /// assert!((d.vel[0] - 1.0 / 3.0).abs() < 1e-15 && (d.omega + 8.0 / 3.0).abs() < 1e-15);
    /// assert!(lost.abs() < 1e-15);
    /// ```
    pub fn rough_contact(&mut self, normal: Vector, beta: f64) -> f64 {
        if self.inertia <= 0.0 || self.guarded {
            return 0.0;
        }
        let k = 1.0 / self.mass + self.radius * self.radius / self.inertia;
        #[cfg(not(feature = "dim3"))]
        {
            let t = [-normal[1], normal[0]];
            let g = self.vel[0] * t[0] + self.vel[1] * t[1] - self.omega * self.radius;
            let jt = -(1.0 + beta) * g / k;
            self.vel[0] += jt * t[0] / self.mass;
            self.vel[1] += jt * t[1] / self.mass;
            self.omega -= self.radius * jt / self.inertia;
            0.5 * (1.0 - beta * beta) * g * g / k
        }
        // A sphere: the contact point −R n̂ moves at v − R ω × n̂; its part along the wall, g, becomes −β g through
        // the impulse J = −(1 + β) g / k, which turns ω by −R n̂ × J / I.
        #[cfg(feature = "dim3")]
        {
            let wn = math::cross(self.omega, normal);
            let vn = math::dot(self.vel, normal);
            let g: Vector = std::array::from_fn(|a| self.vel[a] - vn * normal[a] - self.radius * wn[a]);
            let jt = math::scale(-(1.0 + beta) / k, g);
            let nj = math::cross(normal, jt);
            for a in 0..DIM {
                self.vel[a] += jt[a] / self.mass;
                self.omega[a] -= self.radius * nj[a] / self.inertia;
            }
            0.5 * (1.0 - beta * beta) * math::dot(g, g) / k
        }
    }
}

/// Neighbour lists are built for shells this much (relative) wider than the shells whose exits are events, so that
/// a disc found a roundoff beyond its shell at its exit event is still covered.
pub const LIST_MARGIN: f64 = 1e-6;

/// Smallest cell width for which the stencil of a shell centre's cell holds every possible neighbour, with neighbour
/// lists of shell half-width `shell` for discs of largest diameter `max_diameter`.
pub fn listed_cell_width(shell: f64, max_diameter: f64) -> f64 {
    max_diameter + 2.0 * shell * (1.0 + LIST_MARGIN)
}

/// Geometry of the domain, for boundaries that check where they sit. `Default` is an empty domain at the origin
/// with no gravity, cells of one diameter and uniform rows: give `length` (and what else differs) beside it.
#[derive(Clone, Copy, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct DomainInfo {
    /// Lower-left corner of the domain.
    pub origin: Vector,
    /// Width and height of the domain.
    pub length: Vector,
    /// Whether each axis (x, y; x, y, z for spheres) is periodic.
    pub periodic: [bool; DIM],
    /// Uniform acceleration.
    pub gravity: Vector,
    /// Requested smallest cell width (0: the largest disc diameter).
    pub cell_size: f64,
    /// Graded rows of the cell grid along a non-periodic y (`None`: uniform rows).
    pub cell_rows: Option<CellRows>,
    /// Half-width of the neighbour-list shells; 0 for cell-crossing events instead of lists.
    pub neighbour_shell: f64,
}

/// Rows of the cell grid that grow with height: the lowest `base` high, each next `growth` times the one below,
/// up to `cap` (default: the cell width) and uniform above (`domain.cell_rows`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CellRows {
    /// Height of the lowest row (raised to the largest disc diameter if below it).
    pub base: f64,
    /// Ratio of each row's height to the one below (≥ 1).
    pub growth: f64,
    /// Tallest row (absent: the cell width). Above the width, rows aloft grow taller than they are wide, so that
    /// a disc in the dilute gas far above the base crosses fewer rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cap: Option<f64>,
}

/// What a boundary predicts for one disc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Hit {
    /// Contact after this delay.
    At(f64),
    /// No contact before this delay is guaranteed; look again then (a search that was cut short).
    Recheck(f64),
    /// No contact ever (moving away for good).
    Never,
}

impl Hit {
    /// Delay of the event (∞ for `Never`).
    pub fn delay(self) -> f64 {
        match self {
            Hit::At(t) | Hit::Recheck(t) => t,
            Hit::Never => f64::INFINITY,
        }
    }
}

/// What a rule may look at when a pair collides.
#[derive(Clone, Copy, Debug)]
pub struct Impact {
    /// Normal impact speed (≥ 0).
    pub normal_speed: f64,
    /// Time since each disc's previous pair collision; ∞ before its first.
    pub since_last: [f64; 2],
    /// Rough discs: the tangential speed of the contact points, g_t = (vᵢ − vⱼ)·t̂ − (Rᵢωᵢ + Rⱼωⱼ) with t̂ = ẑ × n̂
    /// and n̂ from j to i (signed); 0 in a smooth scene.
    pub tangential_speed: f64,
}

#[cfg(test)]
mod tests {
    use super::minimum_image;

    #[test]
    fn minimum_image_has_the_bits_of_the_rounding_rule() {
        let length = 7.3;
        let mut cases =
            vec![0.0, -0.0, 0.5 * length, -0.5 * length, 1.5 * length, -1.5 * length, 3.2 * length, -9.9 * length];
        for k in -400..=400 {
            let d = k as f64 * 0.025 * length;
            cases.extend([d, d.next_up(), d.next_down()]);
        }
        for d in cases {
            let rule = d - length * (d / length).round();
            assert_eq!(minimum_image(d, length, true).to_bits(), rule.to_bits(), "d = {d:e}");
            assert_eq!(minimum_image(d, length, false).to_bits(), d.to_bits());
        }
    }
}
