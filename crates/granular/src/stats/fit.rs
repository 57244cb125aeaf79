//! Fits and tests on estimates: means across replicas, combined block errors, weighted least squares, χ² against
//! a constant, an exact binomial test, and the local log-slope of a curve sampled with errors.

use super::spectral::chi_square_survival;
use super::{Estimate, independent};

/// Mean of the finite values (NaN if none).
pub fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = values.filter(|x| x.is_finite()).collect();
    if v.is_empty() { f64::NAN } else { v.iter().sum::<f64>() / v.len() as f64 }
}

/// Mean ± standard error across the finite values (replicas).
pub fn across(values: impl Iterator<Item = f64>) -> Estimate {
    let v: Vec<f64> = values.filter(|x| x.is_finite()).collect();
    independent(&v)
}

/// Mean of estimates with the error of the mean from their own errors (√Σσ²/n): replicas' block errors.
pub fn combine(estimates: &[Estimate]) -> Estimate {
    let e: Vec<&Estimate> = estimates.iter().filter(|e| e.mean.is_finite() && e.stderr.is_finite()).collect();
    let n = e.len() as f64;
    Estimate {
        mean: e.iter().map(|e| e.mean).sum::<f64>() / n,
        stderr: e.iter().map(|e| e.stderr * e.stderr).sum::<f64>().sqrt() / n,
        tau_int: f64::NAN,
        samples: e.len(),
    }
}

/// Mean across replicas with the larger of two standard errors: the replicas' spread ([`across`]) and their own
/// block errors combined ([`combine`]). Both estimate the same error when the replicas are independent, but with a
/// handful of replicas the spread's own relative error is large (≈ 1/√(2(n − 1)), 41% at n = 4), so either can come
/// out small by chance; the larger is the error a reader can rely on.
pub fn pooled(estimates: &[Estimate]) -> Estimate {
    let (spread, block) = (across(estimates.iter().map(|e| e.mean)), combine(estimates));
    Estimate { stderr: spread.stderr.max(block.stderr), ..spread }
}

/// Where `y(x)` first crosses ½ going up (linear interpolation), if it does.
pub fn crossing(x: &[f64], y: &[f64]) -> Option<f64> {
    level_crossing(x, y, 0.5, true)
}

/// Where `y(x)` first crosses `level` going up (`upward`) or down (linear interpolation), if it does.
///
/// ```
/// use granular::stats::level_crossing;
/// let (x, y) = ([0.0, 1.0, 2.0, 3.0], [1.0, 0.5, -0.5, 1.0]);
/// assert_eq!(level_crossing(&x, &y, 0.0, false), Some(1.5));
/// assert_eq!(level_crossing(&x, &y, 0.0, true), Some(2.0 + 1.0 / 3.0));
/// ```
pub fn level_crossing(x: &[f64], y: &[f64], level: f64, upward: bool) -> Option<f64> {
    let sign = if upward { 1.0 } else { -1.0 };
    (1..x.len().min(y.len())).find_map(|k| {
        let (a, b) = (sign * (y[k - 1] - level), sign * (y[k] - level));
        (a < 0.0 && b >= 0.0).then(|| x[k - 1] + (level - y[k - 1]) / (y[k] - y[k - 1]) * (x[k] - x[k - 1]))
    })
}

/// Exact two-sided binomial p-value of k successes in n fair trials (the total probability of outcomes no
/// likelier than k).
pub fn binomial_two_sided(k: usize, n: usize) -> f64 {
    let pmf = |j: usize| -> f64 {
        let mut c = 1.0;
        for i in 0..j {
            c *= (n - i) as f64 / (i + 1) as f64;
        }
        c * 0.5f64.powi(n as i32)
    };
    let pk = pmf(k);
    ((0..=n).map(pmf).filter(|&p| p <= pk * (1.0 + 1e-9)).sum::<f64>()).min(1.0)
}

/// Least-squares slope of y against x.
pub fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}

/// The amplitude a and decay length h of a least-squares fit ln y = ln a − x/h over the points with
/// lo ≤ x ≤ hi and y > 0 (a barometric profile's base value and scale height).
///
/// ```
/// use granular::stats::exponential_fit;
/// let x: Vec<f64> = (0..50).map(|k| k as f64).collect();
/// let y: Vec<f64> = x.iter().map(|x| 0.08 * (-x / 12.0).exp()).collect();
/// let (a, h) = exponential_fit(&x, &y, 1.0, 40.0);
/// assert!((a - 0.08).abs() < 1e-12 && (h - 12.0).abs() < 1e-9);
/// ```
pub fn exponential_fit(x: &[f64], y: &[f64], lo: f64, hi: f64) -> (f64, f64) {
    let (px, py): (Vec<f64>, Vec<f64>) =
        x.iter().zip(y).filter(|(x, y)| **x >= lo && **x <= hi && **y > 0.0).map(|(&x, &y)| (x, y.ln())).unzip();
    let b = slope(&px, &py);
    let a = py.iter().sum::<f64>() / py.len() as f64 - b * px.iter().sum::<f64>() / px.len() as f64;
    (a.exp(), -1.0 / b)
}

/// A weighted straight-line fit y = intercept + slope·x, with the parameters' standard errors and covariance
/// (scaled up by χ²/dof when the points scatter more than their errors say).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// The value at x = 0.
    pub intercept: f64,
    /// dy/dx.
    pub slope: f64,
    /// The intercept's standard error.
    pub intercept_stderr: f64,
    /// The slope's standard error.
    pub slope_stderr: f64,
    /// cov(intercept, slope).
    pub covariance: f64,
    /// χ²/dof of the points about the line.
    pub chi2_per_dof: f64,
}

/// Weighted least-squares line through (x, y) with standard errors `e` of y.
///
/// ```
/// use granular::stats::weighted_line;
/// let x = [0.0, 1.0, 2.0, 3.0];
/// let y = [1.0, 3.0, 5.0, 7.0];
/// let l = weighted_line(&x, &y, &[0.1; 4]);
/// assert!((l.intercept - 1.0).abs() < 1e-12 && (l.slope - 2.0).abs() < 1e-12);
/// // Unscaled errors for a perfect fit: var(b) = 1/Σw(x − x̄)² = 0.01/5.
/// assert!((l.slope_stderr - (0.01f64 / 5.0).sqrt()).abs() < 1e-12);
/// ```
pub fn weighted_line(x: &[f64], y: &[f64], e: &[f64]) -> Line {
    let w: Vec<f64> = e.iter().map(|e| 1.0 / (e * e).max(1e-300)).collect();
    let sw: f64 = w.iter().sum();
    let mx = x.iter().zip(&w).map(|(x, w)| x * w).sum::<f64>() / sw;
    let my = y.iter().zip(&w).map(|(y, w)| y * w).sum::<f64>() / sw;
    let sxx: f64 = x.iter().zip(&w).map(|(x, w)| w * (x - mx).powi(2)).sum();
    let sxy: f64 = x.iter().zip(y).zip(&w).map(|((x, y), w)| w * (x - mx) * (y - my)).sum();
    let b = sxy / sxx;
    let chi2: f64 = x.iter().zip(y).zip(&w).map(|((x, y), w)| w * (y - my - b * (x - mx)).powi(2)).sum();
    let dof = (x.len() as f64 - 2.0).max(1.0);
    let scale = (chi2 / dof).max(1.0);
    // a = ȳ − b x̄ with var(ȳ) = 1/Σw, var(b) = 1/Sxx, cov(ȳ, b) = 0.
    let var_b = scale / sxx;
    Line {
        intercept: my - b * mx,
        slope: b,
        intercept_stderr: (scale / sw + mx * mx * var_b).sqrt(),
        slope_stderr: var_b.sqrt(),
        covariance: -mx * var_b,
        chi2_per_dof: chi2 / dof,
    }
}

/// Weighted least-squares slope of y against x with standard errors `e` of y, and the slope's standard error
/// (scaled up by √(χ²/dof) when the points scatter more than their errors say).
pub fn weighted_slope(x: &[f64], y: &[f64], e: &[f64]) -> (f64, f64) {
    let l = weighted_line(x, y, e);
    (l.slope, l.slope_stderr)
}

/// χ² of estimates against their weighted mean, its degrees of freedom and p-value.
pub fn constant_fit(values: &[Estimate]) -> (f64, usize, f64) {
    let v: Vec<&Estimate> = values.iter().filter(|e| e.mean.is_finite() && e.stderr > 0.0).collect();
    if v.len() < 2 {
        return (f64::NAN, 0, f64::NAN);
    }
    let w: Vec<f64> = v.iter().map(|e| 1.0 / (e.stderr * e.stderr)).collect();
    let m = v.iter().zip(&w).map(|(e, w)| e.mean * w).sum::<f64>() / w.iter().sum::<f64>();
    let chi2: f64 = v.iter().zip(&w).map(|(e, w)| w * (e.mean - m).powi(2)).sum();
    let dof = v.len() - 1;
    (chi2, dof, chi_square_survival(chi2, dof as f64))
}

/// The local log-slope d ln y / d ln x at `at` of a curve sampled with standard errors: a weighted least-squares
/// quadratic in u = ln(x/at) through the points with |u| ≤ `window` (a straight line when fewer than four are there),
/// whose linear coefficient is the slope; its standard error from the fit's covariance, scaled up by √(χ²/dof)
/// when the points scatter more than their errors say. The errors of ln y are e/y.
///
/// ```
/// use granular::stats::local_log_slope;
///
/// // y = x / (1 + x²): d ln y / d ln x = (1 − x²)/(1 + x²), zero at x = 1 and −0.6 at x = 2.
/// let x: Vec<f64> = (1..=40).map(|k| 0.1 * k as f64).collect();
/// let y: Vec<f64> = x.iter().map(|x| x / (1.0 + x * x)).collect();
/// let e: Vec<f64> = y.iter().map(|y| 1e-3 * y).collect();
/// let s = local_log_slope(&x, &y, &e, 2.0, 0.1).unwrap();
/// assert!((s.mean + 0.6).abs() < 0.01, "{s:?}");
/// ```
pub fn local_log_slope(x: &[f64], y: &[f64], e: &[f64], at: f64, window: f64) -> Option<Estimate> {
    let pts: Vec<(f64, f64, f64)> = x
        .iter()
        .zip(y)
        .zip(e)
        .filter(|((x, y), e)| **x > 0.0 && **y > 0.0 && **e > 0.0 && e.is_finite())
        .map(|((&x, &y), &e)| ((x / at).ln(), y.ln(), (y / e).powi(2)))
        .filter(|(u, _, _)| u.abs() <= window)
        .collect();
    let terms = if pts.len() >= 4 { 3 } else { 2 };
    if pts.len() < terms {
        return None;
    }
    // Normal equations of the weighted fit ln y = Σ c_j u^j.
    let mut a = nalgebra::DMatrix::<f64>::zeros(terms, terms);
    let mut b = nalgebra::DVector::<f64>::zeros(terms);
    for &(u, v, w) in &pts {
        for i in 0..terms {
            b[i] += w * v * u.powi(i as i32);
            for j in 0..terms {
                a[(i, j)] += w * u.powi((i + j) as i32);
            }
        }
    }
    let cov = a.try_inverse()?;
    let c = &cov * b;
    let chi2: f64 =
        pts.iter().map(|&(u, v, w)| w * (v - (0..terms).map(|j| c[j] * u.powi(j as i32)).sum::<f64>()).powi(2)).sum();
    let dof = pts.len() - terms;
    let scale = if dof > 0 { (chi2 / dof as f64).sqrt().max(1.0) } else { 1.0 };
    Some(Estimate { mean: c[1], stderr: cov[(1, 1)].sqrt() * scale, tau_int: f64::NAN, samples: pts.len() })
}

/// The decay rate Γ of a mean curve a(t) ≈ A e^{−Γt} given with standard errors: a weighted straight-line fit of
/// ln a over the points from the first at t ≥ `start` up to (not including) the first after it at which a falls below
/// a(start) e^{−2} or below twice its own standard error (the curve has sunk into its noise). The error is the fit's
/// (points taken as independent), with the fit's χ²/dof, which says whether the curve is an exponential at all;
/// `None` with fewer than three points.
///
/// ```
/// use granular::stats::{Estimate, decay_rate};
/// let t: Vec<f64> = (0..100).map(|k| k as f64).collect();
/// let a: Vec<Estimate> =
///     t.iter().map(|t| Estimate { mean: 5.0 * (-0.045 * t).exp(), stderr: 1e-3, ..Default::default() }).collect();
/// let (g, chi2) = decay_rate(&t, &a, 3.0).unwrap();
/// assert!((g.mean - 0.045).abs() < 1e-12 && chi2 < 1e-12);
/// assert_eq!(g.samples, 45); // t = 3 … 47: a falls below a(3) e^{−2} at t = 47.4
/// ```
pub fn decay_rate(t: &[f64], a: &[Estimate], start: f64) -> Option<(Estimate, f64)> {
    let j0 = t.iter().position(|&t| t >= start)?;
    let a0 = a[j0].mean;
    if a0.is_nan() || a0 <= 0.0 {
        return None;
    }
    let (mut x, mut y, mut e) = (vec![], vec![], vec![]);
    for (t, a) in t[j0..].iter().zip(&a[j0..]) {
        if a.mean < a0 * (-2.0f64).exp() || a.mean < 2.0 * a.stderr {
            break;
        }
        x.push(*t);
        y.push(a.mean.ln());
        e.push((a.stderr / a.mean).max(1e-300));
    }
    if x.len() < 3 {
        return None;
    }
    let line = weighted_line(&x, &y, &e);
    Some((
        Estimate { mean: -line.slope, stderr: line.slope_stderr, tau_int: f64::NAN, samples: x.len() },
        line.chi2_per_dof,
    ))
}

/// ln y = c + a ln x₁ + b ln x₂, weighted by y's relative errors: (a, se a), (b, se b), χ²/dof (errors scaled up by
/// √(χ²/dof) when it exceeds 1). Points with y ≤ 0 are left out.
pub fn power_law(x1: &[f64], x2: &[f64], y: &[Estimate]) -> ((f64, f64), (f64, f64), f64) {
    /// One point in logs with its weight.
    struct Row {
        x1: f64,
        x2: f64,
        y: f64,
        w: f64,
    }
    let rows: Vec<Row> = (0..y.len())
        .filter(|&i| y[i].mean > 0.0 && y[i].stderr > 0.0)
        .map(|i| Row { x1: x1[i].ln(), x2: x2[i].ln(), y: y[i].mean.ln(), w: (y[i].mean / y[i].stderr).powi(2) })
        .collect();
    let s = |f: &dyn Fn(&Row) -> f64| rows.iter().map(|r| r.w * f(r)).sum::<f64>();
    let sw = s(&|_| 1.0);
    let (m1, m2, my) = (s(&|r| r.x1) / sw, s(&|r| r.x2) / sw, s(&|r| r.y) / sw);
    let s11 = s(&|r| (r.x1 - m1).powi(2));
    let s22 = s(&|r| (r.x2 - m2).powi(2));
    let s12 = s(&|r| (r.x1 - m1) * (r.x2 - m2));
    let s1y = s(&|r| (r.x1 - m1) * (r.y - my));
    let s2y = s(&|r| (r.x2 - m2) * (r.y - my));
    let det = s11 * s22 - s12 * s12;
    let a = (s22 * s1y - s12 * s2y) / det;
    let b = (s11 * s2y - s12 * s1y) / det;
    let chi2 = s(&|r| (r.y - my - a * (r.x1 - m1) - b * (r.x2 - m2)).powi(2));
    let dof = (rows.len() as f64 - 3.0).max(1.0);
    let scale = (chi2 / dof).max(1.0);
    ((a, (scale * s22 / det).sqrt()), (b, (scale * s11 / det).sqrt()), chi2 / dof)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};
    use rand_distr::Distribution;

    #[test]
    fn the_power_law_fit_recovers_exact_exponents() {
        // y = 2 v^1.3 / N^0.7 on a grid: the fit returns the exponents to rounding and χ² = 0.
        let (mut v, mut n, mut y) = (vec![], vec![], vec![]);
        for &a in &[2.0, 3.0, 4.5] {
            for &b in &[1.5, 3.0, 6.0] {
                v.push(a);
                n.push(b);
                let m = 2.0 * f64::powf(a, 1.3) / f64::powf(b, 0.7);
                y.push(Estimate { mean: m, stderr: 0.01 * m, tau_int: f64::NAN, samples: 10 });
            }
        }
        let ((alpha, _), (minus_beta, _), chi2) = power_law(&v, &n, &y);
        assert!((alpha - 1.3).abs() < 1e-12 && (minus_beta + 0.7).abs() < 1e-12, "{alpha} {minus_beta}");
        assert!(chi2 < 1e-20);
    }

    /// The pooled error is the larger of the two: replicas that agree closely but carry large block errors keep
    /// the block error (√(0.1² · 4)/4 = 0.05 against a spread of 0.0065), and replicas that scatter widely keep
    /// the spread.
    #[test]
    fn the_pooled_error_is_the_larger_of_spread_and_block_errors() {
        let est = |mean: f64, stderr: f64| Estimate { mean, stderr, tau_int: f64::NAN, samples: 100 };
        let tight: Vec<Estimate> = [1.0, 1.01, 0.99, 1.0].iter().map(|&m| est(m, 0.1)).collect();
        let p = pooled(&tight);
        assert!((p.mean - 1.0).abs() < 1e-12 && (p.stderr - 0.05).abs() < 1e-12, "{p:?}");
        let loose: Vec<Estimate> = [1.0, 2.0, 3.0, 4.0].iter().map(|&m| est(m, 0.01)).collect();
        let (p, spread) = (pooled(&loose), across([1.0, 2.0, 3.0, 4.0].into_iter()));
        assert!((p.mean - 2.5).abs() < 1e-12 && p.stderr == spread.stderr && p.stderr > 0.6, "{p:?}");
    }

    /// A planted van der Waals-like curve with 2% Gaussian noise: the slope estimate at five points lies within
    /// 3 of its own standard errors of the exact slope, and the error is of the size the noise implies.
    #[test]
    fn the_log_slope_recovers_a_planted_curve_within_its_error() {
        let mut s = SimRng::seed_from_u64(11);
        let mut gauss = || {
            let mut u = || s.random::<f64>();
            (-2.0 * u().max(1e-300).ln()).sqrt() * (std::f64::consts::TAU * u()).cos()
        };
        // P(N) = N e^{−N/2} + 0.1 N²: d ln P/d ln N changes sign twice between N = 1 and N = 8.
        let p = |n: f64| n * (-n / 2.0).exp() + 0.1 * n * n;
        let slope = |n: f64| n * ((1.0 - n / 2.0) * (-n / 2.0).exp() + 0.2 * n) / p(n);
        let x: Vec<f64> = (0..60).map(|k| 0.5 * 1.05f64.powi(k)).collect();
        let y: Vec<f64> = x.iter().map(|&n| p(n) * (1.0 + 0.02 * gauss())).collect();
        let e: Vec<f64> = x.iter().map(|&n| 0.02 * p(n)).collect();
        let mut errors = vec![];
        for at in [1.0, 2.0, 3.0, 5.0, 8.0] {
            let est = local_log_slope(&x, &y, &e, at, 0.25).unwrap();
            assert!((est.mean - slope(at)).abs() < 3.0 * est.stderr, "at {at}: {est:?} against {}", slope(at));
            errors.push(est.stderr);
        }
        // Eleven points of 2% spread over ±0.25 in ln N: the slope's error is about 0.02/(0.25 · √(11/3)) ≈ 0.04.
        assert!(errors.iter().all(|&s| s > 0.01 && s < 0.15), "{errors:?}");
        // Too few points give no estimate.
        assert!(local_log_slope(&x[..1], &y[..1], &e[..1], 0.5, 0.1).is_none());
    }

    #[test]
    fn weighted_slope_of_a_line_is_exact() {
        let x = [1.0, 2.0, 3.0, 4.0];
        let y = [3.0, 5.0, 7.0, 9.0];
        let (b, e) = weighted_slope(&x, &y, &[0.1; 4]);
        assert!((b - 2.0).abs() < 1e-12);
        // No scatter: the error is the errors' own, 0.1/√Σ(x − x̄)² = 0.1/√5.
        assert!((e - 0.1 / 5f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn binomial_two_sided_matches_exact_values() {
        // n = 10, k = 0: 2 × 2⁻¹⁰; k = 5 is the likeliest outcome: p = 1.
        assert!((binomial_two_sided(0, 10) - 2.0 / 1024.0).abs() < 1e-15);
        assert!((binomial_two_sided(5, 10) - 1.0).abs() < 1e-12);
    }

    /// A planted decay with 5% Gaussian noise: the rate lies within 3 of its standard errors, and the fit stops
    /// where the curve sinks into its noise.
    #[test]
    fn the_decay_rate_recovers_a_planted_exponential_within_its_error() {
        let mut s = SimRng::seed_from_u64(5);
        let mut gauss = || -> f64 { rand_distr::StandardNormal.sample(&mut s) };
        let t: Vec<f64> = (0..400).map(|k| 2.0 * k as f64).collect();
        let noise = 0.05;
        let a: Vec<Estimate> = t
            .iter()
            .map(|&t| {
                let exact = 3.0 * (-0.01 * t).exp();
                Estimate { mean: exact + noise * gauss(), stderr: noise, ..Default::default() }
            })
            .collect();
        let (g, chi2) = decay_rate(&t, &a, 10.0).unwrap();
        assert!((g.mean - 0.01).abs() < 3.0 * g.stderr, "{g:?}");
        assert!(chi2 < 2.0, "an exponential with its own noise: χ²/dof = {chi2}");
        // A straight line is no exponential: its χ² says so.
        let line: Vec<Estimate> = t
            .iter()
            .map(|&t| Estimate { mean: (3.0 - 0.01 * t).max(0.0), stderr: 0.01, ..Default::default() })
            .collect();
        let (_, chi2) = decay_rate(&t, &line, 10.0).unwrap();
        assert!(chi2 > 10.0, "{chi2}");
        assert!(g.stderr < 0.002, "{g:?}");
        // a(10) e^{−2} ≈ 0.37 is reached near t = 210, long before 2 × noise = 0.1 (t ≈ 340).
        assert!((80..=125).contains(&g.samples), "{g:?}");
        // A curve that never rises above its noise gives no rate.
        let flat: Vec<Estimate> =
            t.iter().map(|_| Estimate { mean: 0.01, stderr: 0.05, ..Default::default() }).collect();
        assert!(decay_rate(&t, &flat, 10.0).is_none());
    }
}
