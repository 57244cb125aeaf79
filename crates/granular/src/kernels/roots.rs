//! Root finders for contacts in parabolic flight: polynomials (vertices and arcs give quartics) and the
//! parabola–sinusoid contact of a vibrating base.
//!
//! Both return the earliest time at which a clearance h(t) crosses from ≥ 0 to < 0, never a later root.

use super::crossing::outward_crossing;
use crate::types::Hit;

/// Coefficients from t⁰ up, at most a quartic.
type Poly = [f64; 5];

/// p(t) = Σ cᵢ tⁱ by Horner's rule.
#[inline]
pub fn eval(c: &[f64], t: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ci| acc * t + ci)
}

fn degree(c: &Poly) -> usize {
    (0..5).rev().find(|&k| c[k] != 0.0).unwrap_or(0)
}

fn derivative(c: &Poly) -> Poly {
    [c[1], 2.0 * c[2], 3.0 * c[3], 4.0 * c[4], 0.0]
}

/// Up to four sorted values.
#[derive(Clone, Copy, Default)]
struct Roots {
    len: usize,
    v: [f64; 4],
}

impl Roots {
    fn push(&mut self, x: f64) {
        if self.len < 4 && (self.len == 0 || self.v[self.len - 1] < x) {
            self.v[self.len] = x;
            self.len += 1;
        }
    }
    fn as_slice(&self) -> &[f64] {
        &self.v[..self.len]
    }
}

/// Real roots of `c` (a polynomial of degree ≤ 4) in the open interval (lo, hi), sorted. Degree ≤ 2 is solved in
/// closed form (cancellation-free); higher degrees split (lo, hi) at the derivative's roots into monotone pieces
/// and refine each sign change by safeguarded Newton–bisection.
fn roots_between(c: &Poly, lo: f64, hi: f64) -> Roots {
    let mut out = Roots::default();
    match degree(c) {
        0 => {}
        1 => {
            let x = -c[0] / c[1];
            if x > lo && x < hi {
                out.push(x);
            }
        }
        2 => {
            let (a, b, k) = (c[2], c[1], c[0]);
            let disc = b * b - 4.0 * a * k;
            if disc >= 0.0 {
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                let (mut x1, mut x2) = (q / a, if q != 0.0 { k / q } else { q / a });
                if x1 > x2 {
                    std::mem::swap(&mut x1, &mut x2);
                }
                for x in [x1, x2] {
                    if x > lo && x < hi {
                        out.push(x);
                    }
                }
            }
        }
        _ => {
            let crit = roots_between(&derivative(c), lo, hi);
            let mut a = lo;
            for &b in crit.as_slice().iter().chain(std::iter::once(&hi)) {
                let (fa, fb) = (eval(c, a), eval(c, b));
                if fa == 0.0 && a > lo {
                    out.push(a);
                } else if (fa < 0.0) != (fb < 0.0) && fb != 0.0 {
                    out.push(refine(c, a, b, fa).1);
                }
                a = b;
            }
        }
    }
    out
}

/// Shrink a bracket [a, b] of a sign change (f(a) = fa) to adjacent floats: Newton steps while they stay inside
/// the bracket, bisection otherwise. Returns (last point with the sign of fa, first with the other sign).
fn refine(c: &Poly, mut a: f64, mut b: f64, fa: f64) -> (f64, f64) {
    let positive_at_a = fa > 0.0;
    let d = derivative(c);
    let mut x = 0.5 * (a + b);
    for _ in 0..200 {
        let fx = eval(c, x);
        if fx == 0.0 {
            return (x, x);
        }
        if (fx > 0.0) == positive_at_a {
            a = x;
        } else {
            b = x;
        }
        let newton = x - fx / eval(&d, x);
        let mid = 0.5 * (a + b);
        if mid <= a || mid >= b {
            break;
        }
        x = if newton > a && newton < b { newton } else { mid };
        // Converged: the Newton step landed next to a bracket end; finish by bisection.
        if (x - a).abs() <= f64::EPSILON * a.abs() || (b - x).abs() <= f64::EPSILON * b.abs() {
            x = mid;
        }
    }
    (a, b)
}

/// Earliest t in [0, horizon] at which the polynomial clearance h (coefficients from t⁰ up, degree ≤ 4) goes from
/// ≥ 0 to < 0.
///
/// h(0) ≤ 0 and h'(0) < 0 (roundoff overlap, approaching) gives 0. Where h is negative and turns further
/// negative (a disc grazing inside by roundoff), the turning point is returned, as for flat faces. The search
/// interval is closed by the Cauchy bound on the roots.
///
/// ```
/// use granular::kernels::earliest_descending_root;
/// use granular::types::Hit;
///
/// // A disc 2 above a floor, at rest, g = 1: h(t) = 2 − t²/2 reaches 0 at t = 2.
/// match earliest_descending_root(&[2.0, 0.0, -0.5], 10.0) {
///     Hit::At(t) => assert!((t - 2.0).abs() < 1e-14),
///     other => panic!("{other:?}"),
/// }
/// // Not within the horizon.
/// assert_eq!(earliest_descending_root(&[2.0, 0.0, -0.5], 1.0), Hit::Never);
/// ```
pub fn earliest_descending_root(h: &[f64], horizon: f64) -> Hit {
    let mut p = [0.0; 5];
    p[..h.len().min(5)].copy_from_slice(&h[..h.len().min(5)]);
    let n = degree(&p);
    if n == 0 {
        return Hit::Never;
    }
    if p[0] <= 0.0 && p[1] < 0.0 {
        return Hit::At(0.0);
    }
    let lead = p[n].abs();
    let cauchy = 1.0 + p[..n].iter().map(|c| (c / lead).abs()).fold(0.0, f64::max);
    let hi = cauchy.min(horizon);
    if hi.is_nan() || hi <= 0.0 {
        return Hit::Never;
    }
    let dp = derivative(&p);
    let crit = roots_between(&dp, 0.0, hi);
    let mut a = 0.0;
    for &b in crit.as_slice().iter().chain(std::iter::once(&hi)) {
        if eval(&dp, 0.5 * (a + b)) < 0.0 {
            let (fa, fb) = (eval(&p, a), eval(&p, b));
            if fa <= 0.0 {
                return Hit::At(a);
            }
            if fb < 0.0 {
                return Hit::At(refine(&p, a, b, fa).0);
            }
        }
        a = b;
    }
    Hit::Never
}

/// Clearance of a disc above a sinusoidally moving flat base, for the root search.
///
/// c(t) = c0 + c1 t + ½ c2 t² is the clearance from the base's mean plane; the base surface sits at
/// a sin(ω (t₀ + t) + φ) along the normal, so the contact function is f(t) = c(t) − a sin(ω(t₀ + t) + φ).
#[derive(Clone, Copy, Debug)]
pub struct SinusoidContact {
    /// Clearance at t = 0.
    pub c0: f64,
    /// Normal velocity at t = 0.
    pub c1: f64,
    /// Normal acceleration (gravity along the normal).
    pub c2: f64,
    /// Base amplitude a.
    pub amplitude: f64,
    /// Base angular frequency ω.
    pub omega: f64,
    /// Phase ω t₀ + φ at t = 0.
    pub phase: f64,
}

/// Steps a search may take before it returns a [`Hit::Recheck`].
const MAX_STEPS: usize = 10_000;

impl SinusoidContact {
    fn f(&self, t: f64) -> (f64, f64) {
        let th = self.omega * t + self.phase;
        let (s, c) = th.sin_cos();
        (
            self.c0 + t * (self.c1 + 0.5 * self.c2 * t) - self.amplitude * s,
            self.c1 + self.c2 * t - self.amplitude * self.omega * c,
        )
    }

    /// Earliest contact within `horizon` (DynamO's Frenkel-style search, DESIGN.md).
    ///
    /// Start where the disc enters the band c ≤ a (a quadratic); from a time with f > 0, no root lies within δ,
    /// the positive root of f + f′δ − ½Mδ² = 0 with M = aω² + |c2| ≥ |f″|. The steps shrink quadratically onto
    /// the earliest root and stop when f is below roundoff while approaching.
    pub fn earliest(&self, horizon: f64, tolerance: f64) -> Hit {
        let a = self.amplitude;
        let m = a * self.omega * self.omega + self.c2.abs();
        // Above the band f ≥ c − a > 0: the band entry (a quadratic) bounds the contact from below with no
        // trigonometry, and most discs are above the band.
        let mut t = 0.0;
        if self.c0 - a > 0.0 {
            t = outward_crossing(self.c0 - a, self.c1, self.c2);
        } else {
            let (f0, d0) = self.f(0.0);
            if f0 <= 0.0 && d0 < 0.0 {
                return Hit::At(0.0);
            }
        }
        for _ in 0..MAX_STEPS {
            if t.is_nan() || t > horizon {
                return Hit::Never;
            }
            let (f, d) = self.f(t);
            if f <= tolerance && d < 0.0 {
                return Hit::At(t);
            }
            // Above the band and leaving it: jump to where the disc comes back into it.
            let c = self.c0 + t * (self.c1 + 0.5 * self.c2 * t);
            let dc = self.c1 + self.c2 * t;
            if c > a && dc >= 0.0 {
                let back = outward_crossing(c - a, dc, self.c2);
                if !back.is_finite() {
                    return Hit::Never;
                }
                t += back.max(f64::EPSILON * t.abs());
                continue;
            }
            let f = f.max(0.0);
            let root = (d * d + 2.0 * m * f).sqrt();
            let delta = if d >= 0.0 { (d + root) / m } else { 2.0 * f / (root - d) };
            // Touching while separating gives δ = 2f′/M; never stall on a zero step.
            t += delta.max(4.0 * f64::EPSILON * (t.abs() + 1.0 / self.omega));
        }
        Hit::Recheck(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};

    fn rng(seed: &mut SimRng) -> f64 {
        seed.random()
    }

    #[test]
    fn quadratic_and_quartic_roots() {
        // (t − 1)(t − 2)(t − 3)(t − 4) = t⁴ − 10t³ + 35t² − 50t + 24.
        let found = roots_between(&[24.0, -50.0, 35.0, -10.0, 1.0], 0.0, 10.0);
        let r = found.as_slice();
        assert_eq!(r.len(), 4);
        for (k, x) in r.iter().enumerate() {
            assert!((x - (k + 1) as f64).abs() < 1e-12, "{r:?}");
        }
        // Descending crossings of that quartic are at 1 and 3.
        assert!(
            matches!(earliest_descending_root(&[24.0, -50.0, 35.0, -10.0, 1.0], 10.0), Hit::At(t) if (t - 1.0).abs() < 1e-12)
        );
        assert_eq!(earliest_descending_root(&[24.0, -50.0, 35.0, -10.0, 1.0], 0.5), Hit::Never);
    }

    #[test]
    fn disc_falling_onto_a_vertex() {
        // Vertex at the origin, disc centre at height 3 falling from rest, g = 1, contact at distance 1:
        // |d|² − 1 = (3 − t²/2)² − 1 → t = 2.
        let h = [8.0, 0.0, -3.0, 0.0, 0.25];
        assert!(matches!(earliest_descending_root(&h, f64::INFINITY), Hit::At(t) if (t - 2.0).abs() < 1e-12));
    }

    #[test]
    fn descending_root_is_earliest_against_fine_sampling() {
        let mut s = SimRng::seed_from_u64(99);
        for _ in 0..3000 {
            let h: Vec<f64> = (0..5).map(|k| (rng(&mut s) - 0.5) * 4.0 / (1 + k) as f64).collect();
            let h0 = h[0].abs();
            let h = [h0, h[1], h[2], h[3], h[4].abs() + 0.01];
            let hit = earliest_descending_root(&h, 8.0);
            let steps = 40_000;
            let first = (1..=steps).map(|k| 8.0 * k as f64 / steps as f64).find(|&t| eval(&h, t) < 0.0);
            match (hit, first) {
                (Hit::At(t), Some(f)) => {
                    assert!(t <= f + 1e-12 && t >= f - 8.0 / steps as f64 - 1e-9, "{h:?}: {t} vs {f}")
                }
                (Hit::At(t), None) => assert!(eval(&h, t).abs() < 1e-9, "{h:?}: spurious root {t}"),
                (Hit::Never, Some(f)) => panic!("{h:?}: missed the root near {f}"),
                _ => {}
            }
        }
    }

    #[test]
    fn sinusoid_search_finds_the_earliest_contact_against_fine_sampling() {
        let mut s = SimRng::seed_from_u64(7);
        let mut hits = 0;
        for case in 0..3000 {
            // Amplitudes from 1e-6 to 1, wall frequencies up to 10⁴, discs falling, rising, grazing, resting.
            let amplitude = 10f64.powf(-6.0 * rng(&mut s));
            let omega = 10f64.powf(4.0 * rng(&mut s));
            let phase = rng(&mut s) * std::f64::consts::TAU;
            // Clearance above the wall surface now: up to a few amplitudes, or resting a hair above it.
            let gap = if case % 5 == 0 { 1e-12 * amplitude } else { 3.0 * amplitude * rng(&mut s) };
            let contact = SinusoidContact {
                c0: amplitude * phase.sin() + gap,
                c1: (rng(&mut s) - 0.6) * amplitude * omega * 3.0,
                c2: -rng(&mut s) * if case % 7 == 0 { 0.0 } else { 1.0 },
                amplitude,
                omega,
                phase,
            };
            let horizon = 6.0 * std::f64::consts::TAU / omega;
            let tol = 1e-13 * amplitude;
            let hit = contact.earliest(horizon, tol);
            // Fine sampling: 4000 samples per wall period.
            let steps = 24_000;
            let dt = horizon / steps as f64;
            let first = (1..=steps).map(|k| k as f64 * dt).find(|&t| contact.f(t).0 < 0.0);
            match (hit, first) {
                (Hit::At(t), Some(f)) => {
                    hits += 1;
                    assert!(t <= f + 1e-12 * horizon && t >= f - dt, "case {case}: {t} vs sampled {f} ({contact:?})")
                }
                (Hit::At(t), None) => {
                    assert!(contact.f(t).0 <= 1e-6 * amplitude, "case {case}: spurious contact at {t} ({contact:?})")
                }
                (Hit::Never, Some(f)) => panic!("case {case}: missed the contact near {f} ({contact:?})"),
                (Hit::Recheck(t), Some(f)) => assert!(t <= f, "case {case}: recheck after the contact"),
                _ => {}
            }
        }
        assert!(hits > 1000, "only {hits} cases with a contact");
    }

    #[test]
    fn repeated_hit_within_one_wall_period_is_found() {
        // Just hit near the bottom of the stroke, leaving at 0.2 while the wall accelerates up to aω = 1.
        let (a, w) = (1e-2, 100.0);
        let phase = -std::f64::consts::FRAC_PI_2 + 0.1;
        let contact = SinusoidContact { c0: a * phase.sin(), c1: 0.2, c2: -1.0, amplitude: a, omega: w, phase };
        assert!(contact.f(0.0).1 > 0.0, "separating now");
        match contact.earliest(1.0, 1e-15) {
            Hit::At(t) => assert!(t > 0.0 && t < std::f64::consts::TAU / w, "{t}"),
            other => panic!("{other:?}"),
        }
    }
}
