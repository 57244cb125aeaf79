//! The analysis floor's statistics: error bars by block averaging (Flyvbjerg & Petersen 1989), means across
//! replicas, fits and tests (`fit.rs`, re-exported here), Welch spectra with a red-noise peak test ([`spectral`]), the static
//! structure factor of a row of columns with its Ornstein–Zernike fit ([`structure`]) and a Kolmogorov–Smirnov
//! goodness-of-fit test. Nothing here knows the engine: every function takes numbers.

mod fit;
pub mod spectral;
pub mod structure;

pub use fit::{
    Line, across, binomial_two_sided, combine, constant_fit, crossing, decay_rate, exponential_fit, level_crossing,
    local_log_slope, mean, pooled, power_law, slope, weighted_line, weighted_slope,
};
use serde::{Deserialize, Deserializer, Serialize};

/// Read a number that JSON may hold as `null` (how a NaN is written) back as NaN.
pub fn nan_if_null<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// A mean with its standard error and the integrated autocorrelation time the error implies.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// The mean.
    #[serde(deserialize_with = "nan_if_null")]
    pub mean: f64,
    /// Its standard error.
    #[serde(deserialize_with = "nan_if_null")]
    pub stderr: f64,
    /// τ_int in samples: stderr² = (2 τ_int) σ² / n.
    #[serde(deserialize_with = "nan_if_null")]
    pub tau_int: f64,
    /// Samples the mean is over.
    pub samples: usize,
}

/// Block-average a correlated series: pairwise blocking until the standard error stops growing (within its own
/// statistical error), with at least 16 blocks left.
///
/// ```
/// use granular::stats::block_average;
///
/// // A series correlated over runs of 8: the naive error would be √8 too small.
/// let x: Vec<f64> = (0..4096).map(|k| if (k / 8) % 2 == 0 { 1.0 } else { -1.0 }).collect();
/// let e = block_average(&x);
/// assert_eq!(e.mean, 0.0);
/// assert!(e.tau_int > 2.0, "τ_int = {}", e.tau_int);
/// ```
pub fn block_average(x: &[f64]) -> Estimate {
    let n = x.len();
    if n == 0 {
        return Estimate { mean: f64::NAN, stderr: f64::NAN, tau_int: f64::NAN, samples: 0 };
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    if n < 2 {
        return Estimate { mean, stderr: f64::NAN, tau_int: f64::NAN, samples: n };
    }
    let naive = stderr_of(x, mean);
    let mut level: Vec<f64> = x.to_vec();
    let mut errors = vec![naive];
    while level.len() >= 32 {
        level = level.chunks_exact(2).map(|p| 0.5 * (p[0] + p[1])).collect();
        errors.push(stderr_of(&level, level.iter().sum::<f64>() / level.len() as f64));
    }
    // First level whose successor agrees within the successor's own relative error 1/√(2(m − 1)).
    let mut chosen = *errors.last().expect("non-empty");
    for k in 0..errors.len().saturating_sub(1) {
        let m = (n >> (k + 1)).max(2) as f64;
        if errors[k + 1] <= errors[k] * (1.0 + 1.0 / (2.0 * (m - 1.0)).sqrt()) {
            chosen = errors[k].max(errors[k + 1]);
            break;
        }
    }
    let tau = if naive > 0.0 { 0.5 * (chosen / naive).powi(2) } else { 0.5 };
    Estimate { mean, stderr: chosen, tau_int: tau, samples: n }
}

fn stderr_of(x: &[f64], mean: f64) -> f64 {
    let m = x.len() as f64;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (m - 1.0);
    (var / m).sqrt()
}

/// Mean and standard error of independent values (replicas).
///
/// ```
/// let e = granular::stats::independent(&[1.0, 2.0, 3.0, 4.0]);
/// assert_eq!(e.mean, 2.5);
/// assert!((e.stderr - (5.0f64 / 12.0).sqrt()).abs() < 1e-15); // s/√n, s² = 5/3
/// ```
pub fn independent(x: &[f64]) -> Estimate {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let stderr = if n > 1 { stderr_of(x, mean) } else { f64::NAN };
    Estimate { mean, stderr, tau_int: 0.5, samples: n }
}

/// Kolmogorov–Smirnov statistic D and asymptotic p-value of `samples` against the CDF `cdf`.
///
/// ```
/// use granular::stats::{ks_test, normal_cdf};
///
/// // Evenly spread quantiles of the uniform distribution fit it; the same points do not fit a Gaussian.
/// let mut u: Vec<f64> = (0..1000).map(|k| (k as f64 + 0.5) / 1000.0).collect();
/// let (d, p) = ks_test(&mut u.clone(), |x| x.clamp(0.0, 1.0));
/// assert!(d <= 5e-4 + 1e-12 && p > 0.99);
/// assert!(ks_test(&mut u, normal_cdf).1 < 1e-6);
/// ```
pub fn ks_test(samples: &mut [f64], cdf: impl Fn(f64) -> f64) -> (f64, f64) {
    samples.sort_by(f64::total_cmp);
    let n = samples.len() as f64;
    let mut d: f64 = 0.0;
    for (k, &x) in samples.iter().enumerate() {
        let f = cdf(x);
        d = d.max((k as f64 + 1.0) / n - f).max(f - k as f64 / n);
    }
    let lambda = (n.sqrt() + 0.12 + 0.11 / n.sqrt()) * d;
    let mut p = 0.0;
    for j in 1..=100 {
        let j = j as f64;
        p += 2.0 * (-1f64).powf(j - 1.0) * (-2.0 * j * j * lambda * lambda).exp();
    }
    (d, p.clamp(0.0, 1.0))
}

/// Standard normal CDF Φ(x) = ½ erfc(−x/√2).
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// Complementary error function (Numerical Recipes' Chebyshev fit, |relative error| < 1.2e-7).
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.26551223
        + t * (1.00002368
            + t * (0.37409196
                + t * (0.09678418
                    + t * (-0.18628806
                        + t * (0.27886807
                            + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277))))))));
    let r = t * poly.exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};

    fn lcg(rng: &mut SimRng) -> f64 {
        rng.random()
    }

    #[test]
    fn blocking_recovers_the_error_of_an_ar1_series() {
        // AR(1) with ρ = 0.9: τ_int = ½ (1 + ρ)/(1 − ρ) = 9.5; var of x = 1/(1 − ρ²) for unit noise variance.
        let rho: f64 = 0.9;
        let n = 1 << 17;
        let mut s = SimRng::seed_from_u64(7);
        let mut x = Vec::with_capacity(n);
        let mut v = 0.0;
        for _ in 0..n {
            let u = (0..12).map(|_| lcg(&mut s)).sum::<f64>() - 6.0;
            v = rho * v + u;
            x.push(v);
        }
        let est = block_average(&x);
        let exact = ((1.0 / (1.0 - rho * rho)) * (1.0 + rho) / (1.0 - rho) / n as f64).sqrt();
        assert!((est.stderr / exact - 1.0).abs() < 0.2, "{} vs {exact}", est.stderr);
        assert!((est.tau_int - 9.5).abs() < 3.0, "tau {}", est.tau_int);
    }

    #[test]
    fn ks_accepts_normal_and_rejects_uniform() {
        let mut s = SimRng::seed_from_u64(3);
        let mut normal: Vec<f64> = (0..5000)
            .map(|_| {
                let (u1, u2) = (lcg(&mut s).max(1e-300), lcg(&mut s));
                (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
            })
            .collect();
        let (_, p) = ks_test(&mut normal, normal_cdf);
        assert!(p > 0.01, "{p}");
        let mut uniform: Vec<f64> = (0..5000).map(|_| 3.4 * (lcg(&mut s) - 0.5)).collect();
        let (_, p) = ks_test(&mut uniform, normal_cdf);
        assert!(p < 1e-6, "{p}");
    }

    #[test]
    fn erfc_matches_known_values() {
        assert!((erfc(0.0) - 1.0).abs() < 1e-7);
        assert!((erfc(1.0) - 0.157_299_207_050_285_13).abs() < 2e-8);
        assert!((normal_cdf(1.959963984540054) - 0.975).abs() < 1e-7);
    }
}
