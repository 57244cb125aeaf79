//! Face crossings in parabolic flight: the earliest time a signed clearance quadratic turns negative.

/// Earliest t ≥ 0 at which f(t) = f0 + f1 t + ½ f2 t² crosses from non-negative to negative, or ∞.
///
/// f is a signed clearance (distance to a face, minus a radius): f < 0 means "beyond the face". Roundoff can leave
/// f0 slightly negative; then the crossing happens now if the disc moves outward (f1 < 0), and otherwise at the
/// outward root, or at the apex when the parabola never comes back to 0 (Bannerman et al. 2014, applied to faces).
/// Roots use the cancellation-free pair q/a, c/q.
#[inline]
pub fn outward_crossing(f0: f64, f1: f64, f2: f64) -> f64 {
    if f2 == 0.0 {
        return if f1 >= 0.0 {
            f64::INFINITY
        } else if f0 <= 0.0 {
            0.0
        } else {
            -f0 / f1
        };
    }
    if f0 <= 0.0 {
        if f1 < 0.0 {
            return 0.0;
        }
        if f2 > 0.0 {
            return f64::INFINITY;
        }
        // f2 < 0, f1 ≥ 0: moving inward now, pulled outward later.
        let a = 0.5 * f2;
        let disc = f1 * f1 - 4.0 * a * f0;
        if disc <= 0.0 {
            return -f1 / f2;
        }
        let q = -0.5 * (f1 + disc.sqrt());
        return if q == 0.0 { 0.0 } else { q / a };
    }
    let a = 0.5 * f2;
    let disc = f1 * f1 - 4.0 * a * f0;
    if f2 > 0.0 {
        // Convex: only an approaching disc with real roots crosses, at the smaller root.
        if f1 >= 0.0 || disc < 0.0 {
            return f64::INFINITY;
        }
        let q = 0.5 * (-f1 + disc.sqrt());
        return f0 / q;
    }
    // Concave with f0 > 0: exactly one positive root.
    let sq = disc.sqrt();
    if f1 >= 0.0 {
        let q = -0.5 * (f1 + sq);
        q / a
    } else {
        let q = 0.5 * (-f1 + sq);
        f0 / q
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(f0: f64, f1: f64, f2: f64, t: f64) -> f64 {
        f0 + f1 * t + 0.5 * f2 * t * t
    }

    #[test]
    fn straight_approach_and_recession() {
        assert_eq!(outward_crossing(2.0, -1.0, 0.0), 2.0);
        assert_eq!(outward_crossing(2.0, 1.0, 0.0), f64::INFINITY);
        assert_eq!(outward_crossing(2.0, 0.0, 0.0), f64::INFINITY);
        assert_eq!(outward_crossing(-1e-15, -1.0, 0.0), 0.0);
        assert_eq!(outward_crossing(-1e-15, 1.0, 0.0), f64::INFINITY);
    }

    #[test]
    fn falling_disc_hits_floor_at_the_exact_time() {
        // Height 2 above a floor, at rest, g = −1: t = 2.
        let t = outward_crossing(2.0, 0.0, -1.0);
        assert!((t - 2.0).abs() < 1e-15);
        // Thrown upwards at 3: apex at 3, back at t = 3 + √(9 + 4) .
        let t = outward_crossing(2.0, 3.0, -1.0);
        assert!((t - (3.0 + 13f64.sqrt())).abs() < 1e-14);
        assert!(f(2.0, 3.0, -1.0, t).abs() < 1e-13);
    }

    #[test]
    fn upper_face_under_gravity_may_never_be_reached() {
        // Rising at 1 towards a face 1 above, g = −1: apex at height 0.5, no crossing.
        assert_eq!(outward_crossing(1.0, -1.0, 1.0), f64::INFINITY);
        // Rising at 2: crossing at the smaller root of 1 − 2t + t²/2 = 0.
        let t = outward_crossing(1.0, -2.0, 1.0);
        assert!((t - (2.0 - 2f64.sqrt())).abs() < 1e-15);
    }

    #[test]
    fn roundoff_beyond_the_face() {
        // Slightly beyond, moving inward, pulled back out: leaves at the far root.
        let t = outward_crossing(-1e-14, 1.0, -1.0);
        assert!((t - 2.0).abs() < 1e-12, "{t}");
        // Slightly beyond, moving inward too slowly to come back to f = 0: leaves at the apex.
        let t = outward_crossing(-1e-6, 1e-4, -1.0);
        assert!((t - 1e-4).abs() < 1e-18, "{t}");
        // Beyond and moving outward: now.
        assert_eq!(outward_crossing(-1e-14, -1.0, -1.0), 0.0);
        // Beyond, moving inward, pushed inward: never.
        assert_eq!(outward_crossing(-1e-14, 1.0, 1.0), f64::INFINITY);
    }

    #[test]
    fn crossing_is_earliest_against_fine_sampling() {
        let mut s = 0x2545F4914F6CDD1Du64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..2000 {
            let (f0, f1, f2) = (next().abs() * 3.0, next() * 3.0, next() * 3.0);
            let t = outward_crossing(f0, f1, f2);
            let horizon = 10.0;
            let steps = 20000;
            let mut first = f64::INFINITY;
            for k in 1..=steps {
                let tk = horizon * k as f64 / steps as f64;
                if f(f0, f1, f2, tk) < 0.0 {
                    first = tk;
                    break;
                }
            }
            if first.is_finite() {
                let dt = horizon / steps as f64;
                assert!(t <= first + 1e-12 && t >= first - dt - 1e-12, "{f0} {f1} {f2}: {t} vs {first}");
            } else if t.is_finite() && t < horizon - 1e-3 {
                // A tangent touch between samples is the only allowed miss.
                assert!(f(f0, f1, f2, t).abs() < 1e-9, "{f0} {f1} {f2}: spurious root {t}");
            }
        }
    }
}
