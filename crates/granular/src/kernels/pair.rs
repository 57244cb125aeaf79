//! Pair kernels: contact prediction and impulse resolution for two discs in relative linear motion.
//!
//! Under uniform gravity both discs accelerate alike, so relative motion is linear and the contact time is the
//! root of a quadratic (Bannerman, Strobl, Formella & Pöschel 2014 for the stable form). Written once over
//! [`Vector`] (`types::math`); the rough contact below is the 2D one (a disc's spin is a scalar).

use crate::types::math::{DIM, Spin, Vector, cross_squared, dot, sub};

/// Time until two discs at relative position `r` = rᵢ − rⱼ with relative velocity `v` = vᵢ − vⱼ come to the
/// contact distance `s` = Rᵢ + Rⱼ, or ∞ if they never do.
///
/// Receding pairs (r·v ≥ 0) never collide; overlapping approaching pairs collide now (t = 0), overlapping
/// receding ones not at all, so roundoff overlaps never stop a run. t = c / (−b + √D), c = r² − s², and
/// D = b² − v²c evaluated as v²s² − (r × v)² (Lagrange's identity), which does not cancel for fast distant pairs.
///
/// ```
/// use granular::kernels::pair_contact_time;
///
/// // Centres 3 apart, closing at speed 2, contact at distance 1: t = 1.
/// assert_eq!(pair_contact_time([-3.0, 0.0], [2.0, 0.0], 1.0), 1.0);
/// // Receding: never.
/// assert_eq!(pair_contact_time([3.0, 0.0], [2.0, 0.0], 1.0), f64::INFINITY);
/// ```
#[inline(always)]
pub fn pair_contact_time(r: Vector, v: Vector, s: f64) -> f64 {
    contact_time::<false>(r, v, s, f64::INFINITY)
}

/// [`pair_contact_time`] when only a contact before `horizon` matters (a prediction's earliest event so far): the
/// same time whenever it is earlier than `horizon`, and ∞ without the square root for a pair that cannot touch by
/// then. Over [0, h] the gap obeys |r + vt|² − s² ≥ c + 2bt ≥ c + 2bh (b = r·v < 0), so c + 2bh > 0 rules a contact
/// out (Smallenburg, Eur. Phys. J. E 45, 22 (2022)).
///
/// ```
/// use granular::kernels::{pair_contact_time, pair_contact_time_before};
///
/// // Contact at t = 1: found before a horizon of 2 (the plain time), passed over (∞) before one of 0.5.
/// let (r, v) = ([-3.0, 0.0], [2.0, 0.0]);
/// assert_eq!(pair_contact_time_before(r, v, 1.0, 2.0), pair_contact_time(r, v, 1.0));
/// assert_eq!(pair_contact_time_before(r, v, 1.0, 0.5), f64::INFINITY);
/// ```
#[inline(always)]
pub fn pair_contact_time_before(r: Vector, v: Vector, s: f64, horizon: f64) -> f64 {
    contact_time::<false>(r, v, s, horizon)
}

/// [`pair_contact_time`] for a pair known to be near, |r| within a few contact distances (a neighbour list's
/// partner): the discriminant as b² − v²c, which cancels only by a relative ε r²/s² of v²s², a few ulps here, for
/// about ten fewer operations in three dimensions than Lagrange's identity.
///
/// ```
/// use granular::kernels::{pair_contact_time, pair_contact_time_near};
///
/// let (r, v) = ([-1.5, 0.3], [2.0, -0.1]);
/// assert!((pair_contact_time_near(r, v, 1.0) - pair_contact_time(r, v, 1.0)).abs() < 1e-15);
/// ```
#[inline(always)]
pub fn pair_contact_time_near(r: Vector, v: Vector, s: f64) -> f64 {
    contact_time::<true>(r, v, s, f64::INFINITY)
}

/// [`pair_contact_time_near`] before a horizon, as [`pair_contact_time_before`].
#[inline(always)]
pub fn pair_contact_time_near_before(r: Vector, v: Vector, s: f64, horizon: f64) -> f64 {
    contact_time::<true>(r, v, s, horizon)
}

/// The contact times above: the discriminant by Lagrange's identity or, `NEAR`, as b² − v²c; ∞ without the root
/// where c + 2bh > 0 rules out a contact before the horizon h (never for h = ∞: 2bh = −∞).
#[inline(always)]
fn contact_time<const NEAR: bool>(r: Vector, v: Vector, s: f64, horizon: f64) -> f64 {
    let b = dot(r, v);
    if b >= 0.0 {
        return f64::INFINITY;
    }
    let c = dot(r, r) - s * s;
    if c <= 0.0 {
        return 0.0;
    }
    if c + 2.0 * b * horizon > 0.0 {
        return f64::INFINITY;
    }
    let disc = if NEAR { b * b - dot(v, v) * c } else { dot(v, v) * s * s - cross_squared(r, v) };
    if disc < 0.0 {
        return f64::INFINITY;
    }
    c / (disc.sqrt() - b)
}

/// Outcome of a resolved pair collision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairImpulse {
    /// Impulse on disc i along n̂ = r/|r| (≥ 0 for an approaching pair); disc j receives the opposite.
    pub impulse: f64,
    /// Normal impact speed −v·n̂ (≥ 0 when approaching).
    pub normal_speed: f64,
    /// Collision virial rᵢⱼ·Δpᵢ = |r| × impulse.
    pub virial: f64,
    /// Kinetic energy lost, ½ μ (1 − e²) v_n².
    pub dissipated: f64,
}

/// Normal unit vector, normal impact speed and reduced mass of a touching pair.
#[inline(always)]
pub fn impact_geometry(r: Vector, v: Vector) -> (Vector, f64, f64) {
    let d = dot(r, r).sqrt();
    let n: Vector = std::array::from_fn(|k| r[k] / d);
    (n, -dot(v, n), d)
}

/// Resolve a collision with normal restitution `e`: Δvᵢ = −(1 + e) μ v_n n̂ / mᵢ, Δvⱼ = +(1 + e) μ v_n n̂ / mⱼ.
///
/// Uses the actual separation |r| (not Rᵢ + Rⱼ) for n̂, so roundoff overlaps stay harmless. A pair found
/// receding (v_n ≤ 0) is left unchanged.
///
/// ```
/// use granular::kernels::resolve_pair;
///
/// // Equal masses head on at e = 0.5: the relative speed 2 becomes 1, momentum is kept, ½μ(1 − e²)v_n² is lost.
/// let (mut vi, mut vj) = ([1.0, 0.0], [-1.0, 0.0]);
/// let hit = resolve_pair([-1.0, 0.0], &mut vi, &mut vj, 1.0, 1.0, 0.5);
/// assert_eq!((vi, vj), ([-0.5, 0.0], [0.5, 0.0]));
/// assert_eq!(hit.dissipated, 0.5 * 0.5 * (1.0 - 0.25) * 4.0);
/// ```
#[inline(always)]
pub fn resolve_pair(r: Vector, vi: &mut Vector, vj: &mut Vector, mi: f64, mj: f64, e: f64) -> PairImpulse {
    let (n, vn, d) = impact_geometry(r, sub(*vi, *vj));
    resolve_pair_at(n, vn, d, [vi, vj], [mi, mj], e)
}

/// [`resolve_pair`] from the pair's [`impact_geometry`] already in hand (unit normal n̂, normal impact speed v_n,
/// separation |r|), so a caller that gave the collision rule v_n computes it once.
#[inline(always)]
pub fn resolve_pair_at(
    n: Vector,
    vn: f64,
    d: f64,
    [vi, vj]: [&mut Vector; 2],
    [mi, mj]: [f64; 2],
    e: f64,
) -> PairImpulse {
    if vn <= 0.0 {
        return PairImpulse { impulse: 0.0, normal_speed: vn, virial: 0.0, dissipated: 0.0 };
    }
    let mu = mi * mj / (mi + mj);
    let j = (1.0 + e) * mu * vn;
    for k in 0..DIM {
        vi[k] += j / mi * n[k];
        vj[k] -= j / mj * n[k];
    }
    PairImpulse { impulse: j, normal_speed: vn, virial: d * j, dissipated: 0.5 * mu * (1.0 - e * e) * vn * vn }
}

/// Where two rough discs touch: the contact's unit tangent t̂ (n̂ from j to i), each disc's radius (its lever arm)
/// and mass, and the rule's inertia factor q (I = q m R²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoughContact {
    /// Discs: t̂ = ẑ × n̂ = (−n̂_y, n̂_x). Spheres: the direction of the contact points' slip across n̂ (any unit
    /// vector normal to n̂ when they do not slip), so that g_t is its length.
    pub tangent: Vector,
    /// Spheres: the unit normal n̂ from j to i, about which the tangential impulse turns the spins.
    #[cfg(feature = "dim3")]
    pub normal: Vector,
    /// Radii Rᵢ, Rⱼ.
    pub radius: [f64; 2],
    /// Masses mᵢ, mⱼ.
    pub mass: [f64; 2],
    /// q, the same for both discs.
    pub inertia: f64,
}

impl RoughContact {
    /// The contact of two rough particles at unit normal `n` (from j to i) moving at `vi`, `vj` with spins `omega`.
    #[inline]
    pub fn new(n: Vector, [vi, vj]: [Vector; 2], omega: [Spin; 2], radius: [f64; 2], mass: [f64; 2], q: f64) -> Self {
        #[cfg(not(feature = "dim3"))]
        {
            let _ = (vi, vj, omega);
            RoughContact { tangent: [-n[1], n[0]], radius, mass, inertia: q }
        }
        #[cfg(feature = "dim3")]
        {
            // g = vᵢⱼ − (Rᵢωᵢ + Rⱼωⱼ) × n̂, less its part along n̂.
            let w: Vector = std::array::from_fn(|a| radius[0] * omega[0][a] + radius[1] * omega[1][a]);
            let wn = crate::types::math::cross(w, n);
            let v = sub(vi, vj);
            let vn = dot(v, n);
            let g: Vector = std::array::from_fn(|a| v[a] - vn * n[a] - wn[a]);
            let len = dot(g, g).sqrt();
            let tangent = if len > 0.0 {
                std::array::from_fn(|a| g[a] / len)
            } else {
                // No slip: any tangent gives g_t = 0 and no impulse.
                let e = if n[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
                let t = crate::types::math::cross(n, e);
                let l = dot(t, t).sqrt();
                std::array::from_fn(|a| t[a] / l)
            };
            RoughContact { tangent, normal: n, radius, mass, inertia: q }
        }
    }

    /// Tangential velocity of the contact points along t̂: discs g_t = (vᵢ − vⱼ)·t̂ − (Rᵢωᵢ + Rⱼωⱼ); spheres
    /// g_t = [(vᵢ − vⱼ) − (Rᵢωᵢ + Rⱼωⱼ) × n̂]·t̂.
    #[inline]
    pub fn tangential_speed(&self, vi: Vector, vj: Vector, omega: [Spin; 2]) -> f64 {
        let t = self.tangent;
        #[cfg(not(feature = "dim3"))]
        {
            (vi[0] - vj[0]) * t[0] + (vi[1] - vj[1]) * t[1] - (self.radius[0] * omega[0] + self.radius[1] * omega[1])
        }
        #[cfg(feature = "dim3")]
        {
            let w: Vector = std::array::from_fn(|a| self.radius[0] * omega[0][a] + self.radius[1] * omega[1][a]);
            dot(sub(vi, vj), t) - dot(crate::types::math::cross(w, self.normal), t)
        }
    }
}

/// Give a colliding rough pair the tangential impulse of a tangential restitution β: g_t becomes −β g_t through
/// the impulse P t̂ on disc i (−P t̂ on j), P = −(1 + β) g_t / K with K = (1/mᵢ + 1/mⱼ)(1 + 1/q), which turns
/// each disc's spin by −P Rₖ/Iₖ. The normal impulse ([`resolve_pair`]) is independent of it (discs: the contact
/// is along the line of centres). `g_t` is the pre-collision [`RoughContact::tangential_speed`]. Returns the kinetic
/// energy lost, ½ (1 − β²) g_t² / K (translation and rotation together).
///
/// ```
/// use granular::kernels::{RoughContact, rough_pair};
///
/// // Perfectly rough (β = 1) uniform discs (q = ½) grazing along t̂ = (0, 1) without spin, g_t = 2:
/// // K = 2 · 3 = 6, P = −4/6, so each velocity turns by 2/3 and each spin by −P/(q m R) = 8/3 at R = ½.
/// let c = RoughContact { tangent: [0.0, 1.0], radius: [0.5; 2], mass: [1.0; 2], inertia: 0.5 };
/// let (mut vi, mut vj, mut w) = ([0.0, 1.0], [0.0, -1.0], [0.0; 2]);
/// let g = c.tangential_speed(vi, vj, w);
/// let lost = rough_pair(&c, g, 1.0, &mut vi, &mut vj, &mut w);
/// assert!((vi[1] - 1.0 / 3.0).abs() < 1e-15 && (w[0] - 8.0 / 3.0).abs() < 1e-15 && lost == 0.0);
/// assert!((c.tangential_speed(vi, vj, w) + g).abs() < 1e-14);
/// ```
#[inline]
pub fn rough_pair(
    contact: &RoughContact,
    g_t: f64,
    beta: f64,
    vi: &mut Vector,
    vj: &mut Vector,
    omega: &mut [Spin; 2],
) -> f64 {
    let t = contact.tangent;
    let (radius, [mi, mj], q) = (contact.radius, contact.mass, contact.inertia);
    let k = (1.0 / mi + 1.0 / mj) * (1.0 + 1.0 / q);
    let p = -(1.0 + beta) * g_t / k;
    for a in 0..DIM {
        vi[a] += p / mi * t[a];
    }
    for a in 0..DIM {
        vj[a] -= p / mj * t[a];
    }
    #[cfg(not(feature = "dim3"))]
    {
        omega[0] -= p / (q * mi * radius[0]);
        omega[1] -= p / (q * mj * radius[1]);
    }
    // Spheres: each spin turns by −P Rₖ (n̂ × t̂)/Iₖ.
    #[cfg(feature = "dim3")]
    {
        let axis = crate::types::math::cross(contact.normal, t);
        for a in 0..3 {
            omega[0][a] -= p / (q * mi * radius[0]) * axis[a];
            omega[1][a] -= p / (q * mj * radius[1]) * axis[a];
        }
    }
    0.5 * (1.0 - beta * beta) * g_t * g_t / k
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn head_on_pair_meets_at_the_contact_distance() {
        // Centres 3 apart closing at 2: contact distance 1 reached after 1.
        let t = pair_contact_time([3.0, 0.0], [-2.0, 0.0], 1.0);
        assert!((t - 1.0).abs() < 1e-15);
    }

    #[test]
    fn oblique_pair_matches_the_geometric_solution() {
        // Offset b = 0.6 perpendicular, closing at 1 from 5 apart: contact when x² + 0.36 = 1 → x = 0.8.
        let t = pair_contact_time([5.0, 0.6], [-1.0, 0.0], 1.0);
        assert!((t - 4.2).abs() < 1e-14);
    }

    #[test]
    fn grazing_pair_misses_and_touching_pair_meets() {
        // Impact parameter just over 1: miss. Just under: hit near the closest approach.
        assert_eq!(pair_contact_time([5.0, 1.0 + 1e-12], [-1.0, 0.0], 1.0), f64::INFINITY);
        let t = pair_contact_time([5.0, 1.0 - 1e-12], [-1.0, 0.0], 1.0);
        assert!((t - 5.0).abs() < 1e-5, "{t}");
    }

    #[test]
    fn touching_pairs() {
        // Touching and approaching: now. Touching and receding or sliding: never.
        assert_eq!(pair_contact_time([1.0, 0.0], [-1.0, 0.0], 1.0), 0.0);
        assert_eq!(pair_contact_time([1.0, 0.0], [1.0, 0.0], 1.0), f64::INFINITY);
        assert_eq!(pair_contact_time([1.0, 0.0], [0.0, 1.0], 1.0), f64::INFINITY);
    }

    #[test]
    fn overlapping_pairs_collide_now_only_when_approaching() {
        assert_eq!(pair_contact_time([0.999, 0.0], [-1.0, 0.1], 1.0), 0.0);
        assert_eq!(pair_contact_time([0.999, 0.0], [1.0, 0.1], 1.0), f64::INFINITY);
    }

    /// The horizon only passes over pairs that would not have come first: for every pair, the time before a
    /// horizon is the plain time when that is earlier, and else either the plain time or ∞.
    #[test]
    fn a_horizon_passes_over_only_contacts_after_it() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = move |lo: f64, hi: f64| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            lo + (hi - lo) * (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut passed_over = 0;
        for _ in 0..100_000 {
            let r = [uniform(-3.0, 3.0), uniform(-3.0, 3.0)];
            let v = [uniform(-2.0, 2.0), uniform(-2.0, 2.0)];
            let h = uniform(0.0, 2.0);
            for (plain, before) in [
                (pair_contact_time(r, v, 1.0), pair_contact_time_before(r, v, 1.0, h)),
                (pair_contact_time_near(r, v, 1.0), pair_contact_time_near_before(r, v, 1.0, h)),
            ] {
                if plain < h {
                    assert_eq!(before, plain, "r = {r:?}, v = {v:?}, h = {h}");
                } else {
                    assert!(before == plain || before == f64::INFINITY, "r = {r:?}, v = {v:?}, h = {h}");
                    passed_over += usize::from(before != plain);
                }
            }
        }
        // The test is not empty: many approaching pairs are passed over before the root.
        assert!(passed_over > 1000, "{passed_over}");
    }

    #[test]
    fn no_cancellation_for_fast_distant_pairs() {
        // Far apart and fast: t ≈ (d − s)/v with full relative precision.
        let t = pair_contact_time([1e6 + 1.0, 0.0], [-1e6, 0.0], 1.0);
        assert!((t - 1.0).abs() < 1e-15, "{t}");
    }

    #[test]
    fn elastic_resolution_conserves_momentum_and_energy() {
        let (mi, mj) = (1.0, 3.0);
        let mut vi = [1.3, -0.4];
        let mut vj = [-0.2, 0.7];
        let r = [-0.6, 0.8];
        let p0 = [mi * vi[0] + mj * vj[0], mi * vi[1] + mj * vj[1]];
        let e0 = 0.5 * mi * (vi[0] * vi[0] + vi[1] * vi[1]) + 0.5 * mj * (vj[0] * vj[0] + vj[1] * vj[1]);
        let out = resolve_pair(r, &mut vi, &mut vj, mi, mj, 1.0);
        let p1 = [mi * vi[0] + mj * vj[0], mi * vi[1] + mj * vj[1]];
        let e1 = 0.5 * mi * (vi[0] * vi[0] + vi[1] * vi[1]) + 0.5 * mj * (vj[0] * vj[0] + vj[1] * vj[1]);
        assert!((p0[0] - p1[0]).abs() < 1e-15 && (p0[1] - p1[1]).abs() < 1e-15);
        assert!((e0 - e1).abs() < 1e-14);
        assert!(out.normal_speed > 0.0);
        assert_eq!(out.dissipated, 0.0);
        // Normal relative velocity reversed.
        let vn_after = (vi[0] - vj[0]) * -0.6 + (vi[1] - vj[1]) * 0.8;
        assert!((vn_after - out.normal_speed).abs() < 1e-14);
    }

    #[test]
    fn inelastic_resolution_loses_the_predicted_energy() {
        let e = 0.57;
        let mut vi = [1.0, 0.5];
        let mut vj = [-1.0, 0.2];
        let e0 = 0.5 * (vi[0] * vi[0] + vi[1] * vi[1] + vj[0] * vj[0] + vj[1] * vj[1]);
        let out = resolve_pair([-1.0, 0.0], &mut vi, &mut vj, 1.0, 1.0, e);
        let e1 = 0.5 * (vi[0] * vi[0] + vi[1] * vi[1] + vj[0] * vj[0] + vj[1] * vj[1]);
        // v_n = 2, μ = ½: ΔE = ¼ (1 − e²) 4.
        assert!((out.dissipated - (1.0 - e * e)).abs() < 1e-14);
        assert!((e0 - e1 - out.dissipated).abs() < 1e-14);
        assert!((vi[0] - vj[0] + e * 2.0).abs() < 1e-15);
        // Tangential components untouched.
        assert_eq!((vi[1], vj[1]), (0.5, 0.2));
    }

    #[test]
    fn receding_pair_is_left_alone() {
        let mut vi = [1.0, 0.0];
        let mut vj = [-1.0, 0.0];
        let out = resolve_pair([1.0, 0.0], &mut vi, &mut vj, 1.0, 1.0, 1.0);
        assert_eq!(out.impulse, 0.0);
        assert_eq!((vi, vj), ([1.0, 0.0], [-1.0, 0.0]));
    }
}
