//! Spectra of sampled time series: the Welch segment-averaged periodogram (Welch 1967), a smooth red-noise
//! background fitted to it (the Lorentzian S(ω) = A/(1 + (ω/ω_c)²), the spectrum of an AR(1) or
//! Ornstein–Uhlenbeck process), and a test of the highest peak against that background.
//!
//! A Welch average of M segments has, at each frequency, S/S_true distributed as χ²₂ₘ/(2M) (Percival & Walden,
//! "Spectral analysis for physical applications", 1993, §6.17): the peak test uses that law, with a Bonferroni
//! correction for the number of frequencies searched.

use super::normal_cdf;
use rustfft::{FftPlanner, num_complex::Complex};

/// Segment-averaged periodograms of one series.
#[derive(Clone, Debug, PartialEq)]
pub struct Welch {
    /// Radian frequencies of the bins, 0 to the Nyquist frequency: ω_k = 2πk/(L dt).
    pub omega: Vec<f64>,
    /// One periodogram per segment (Hann window, 50 % overlap, each segment's mean removed).
    pub segments: Vec<Vec<f64>>,
}

impl Welch {
    /// The mean periodogram over segments.
    pub fn mean(&self) -> Vec<f64> {
        let m = self.segments.len().max(1) as f64;
        (0..self.omega.len()).map(|k| self.segments.iter().map(|s| s[k]).sum::<f64>() / m).collect()
    }
}

/// The segment length (samples) used for a record of `n` samples: the largest power of two that fits at least
/// four half-overlapping segments (n ≥ 2.5 L), at least 8.
pub fn segment_length(n: usize) -> usize {
    let mut l = 8;
    while 5 * (2 * l) <= 2 * n {
        l *= 2;
    }
    l
}

/// Welch's estimate of the power spectral density of `x`, sampled every `dt`, with segments of `segment`
/// samples. Normalised so that Σ_k S_k Δω/π over the one-sided bins approximates the variance of x.
///
/// ```
/// use granular::stats::spectral::welch;
/// use granular::types::SimRng;
/// use rand::{RngExt, SeedableRng};
///
/// // White noise of variance 1: the density is flat at dt (the one-sided PSD in radian frequency is var·dt/π·π).
/// let mut s = SimRng::seed_from_u64(1);
/// let x: Vec<f64> = (0..4096).map(|_| (s.random::<f64>() - 0.5) * 12f64.sqrt()).collect();
/// let w = welch(&x, 1.0, 256);
/// assert_eq!(w.segments.len(), 31);
/// let mean = w.mean();
/// let level = mean[1..128].iter().sum::<f64>() / 127.0;
/// assert!((level - 1.0).abs() < 0.05, "{level}");
/// ```
pub fn welch(x: &[f64], dt: f64, segment: usize) -> Welch {
    let l = segment.max(2);
    let half = l / 2;
    let omega: Vec<f64> = (0..=half).map(|k| std::f64::consts::TAU * k as f64 / (l as f64 * dt)).collect();
    if x.len() < l {
        return Welch { omega, segments: vec![] };
    }
    let window: Vec<f64> = (0..l).map(|n| 0.5 - 0.5 * (std::f64::consts::TAU * n as f64 / l as f64).cos()).collect();
    let norm: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::<f64>::new().plan_fft_forward(l);
    let mut segments = vec![];
    let mut start = 0;
    while start + l <= x.len() {
        let part = &x[start..start + l];
        let m = part.iter().sum::<f64>() / l as f64;
        let mut buf: Vec<Complex<f64>> =
            part.iter().zip(&window).map(|(v, w)| Complex::new((v - m) * w, 0.0)).collect();
        fft.process(&mut buf);
        segments.push((0..=half).map(|k| buf[k].norm_sqr() * dt / norm).collect());
        start += half;
    }
    Welch { omega, segments }
}

/// A fitted background S(ω) = amplitude / (1 + (ω/corner)²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lorentzian {
    /// Low-frequency level A.
    pub amplitude: f64,
    /// Corner frequency ω_c.
    pub corner: f64,
}

impl Lorentzian {
    /// The background at ω.
    pub fn at(&self, omega: f64) -> f64 {
        self.amplitude / (1.0 + (omega / self.corner).powi(2))
    }
}

/// Fit a Lorentzian to `power` over the bins `bins` (least squares in ln S, the scale on which Welch estimates
/// have equal variance; `dof` = 2M corrects the bias E ln(χ²_ν/ν) ≈ −1/ν). The corner is searched on a
/// logarithmic grid from the lowest to ten times the highest fitted frequency.
pub fn fit_lorentzian(omega: &[f64], power: &[f64], bins: &[usize], dof: f64) -> Lorentzian {
    let used: Vec<usize> = bins.iter().copied().filter(|&k| power[k] > 0.0 && omega[k] > 0.0).collect();
    if used.is_empty() {
        return Lorentzian { amplitude: f64::NAN, corner: f64::NAN };
    }
    let lo = used.iter().map(|&k| omega[k]).fold(f64::INFINITY, f64::min) * 0.1;
    let hi = used.iter().map(|&k| omega[k]).fold(0.0, f64::max) * 10.0;
    let mut best = (f64::INFINITY, Lorentzian { amplitude: f64::NAN, corner: f64::NAN });
    for g in 0..=400 {
        let corner = lo * (hi / lo).powf(g as f64 / 400.0);
        let shape = |k: usize| (1.0 + (omega[k] / corner).powi(2)).ln();
        let ln_a = used.iter().map(|&k| power[k].ln() + shape(k)).sum::<f64>() / used.len() as f64;
        let cost: f64 = used.iter().map(|&k| (power[k].ln() - ln_a + shape(k)).powi(2)).sum();
        if cost < best.0 {
            best = (cost, Lorentzian { amplitude: (ln_a + 1.0 / dof.max(1.0)).exp(), corner });
        }
    }
    best.1
}

/// P(χ²_ν > x), by the Wilson–Hilferty cube-root normal approximation (accurate to a few per cent in the tail
/// probabilities used here for ν ≥ 8).
pub fn chi_square_survival(x: f64, nu: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let c = 2.0 / (9.0 * nu);
    let z = ((x / nu).powf(1.0 / 3.0) - (1.0 - c)) / c.sqrt();
    1.0 - normal_cdf(z)
}

/// The highest peak of a Welch spectrum above its fitted red-noise background.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Bin of the peak (its frequency is `omega`).
    pub bin: usize,
    /// Radian frequency of the peak.
    pub omega: f64,
    /// Bin spacing Δω: the resolution.
    pub resolution: f64,
    /// Power over the fitted background at the peak.
    pub ratio: f64,
    /// The background fitted without the peak's bin and its neighbours.
    pub background: Lorentzian,
    /// Probability that red noise alone puts some searched bin this far above the background (Bonferroni over
    /// the searched bins).
    pub p_value: f64,
    /// Searched bins.
    pub searched: usize,
}

impl Peak {
    /// Significant at the 1 % level after the look-elsewhere correction.
    pub fn significant(&self) -> bool {
        self.p_value < 0.01
    }

    /// Resolved: at least three bins from zero frequency, so that it is not the low-frequency end of a red
    /// spectrum.
    pub fn resolved(&self) -> bool {
        self.bin >= 3
    }
}

/// Find and test the peak of `power` (a Welch mean over `segments` segments) among bins 1..=`last`: the bin with
/// the largest ratio to a Lorentzian fitted to the other bins; its ratio tested against χ²₂ₘ/(2M).
pub fn test_peak(omega: &[f64], power: &[f64], segments: usize, last: usize) -> Option<Peak> {
    let last = last.min(power.len().saturating_sub(1));
    if last < 4 || segments == 0 {
        return None;
    }
    let dof = 2.0 * segments as f64;
    let all: Vec<usize> = (1..=last).collect();
    // First pass: background from every bin; the candidate is the largest excess over it.
    let first = fit_lorentzian(omega, power, &all, dof);
    let candidate =
        (1..=last).max_by(|&a, &b| (power[a] / first.at(omega[a])).total_cmp(&(power[b] / first.at(omega[b]))))?;
    // Second pass: the background without the candidate and its neighbours, so the peak does not lift it.
    let rest: Vec<usize> = all.iter().copied().filter(|&k| k + 1 < candidate || k > candidate + 1).collect();
    let background = fit_lorentzian(omega, power, &rest, dof);
    let ratio = power[candidate] / background.at(omega[candidate]);
    let single = chi_square_survival(dof * ratio, dof);
    Some(Peak {
        bin: candidate,
        omega: omega[candidate],
        resolution: omega.get(1).copied().unwrap_or(f64::NAN),
        ratio,
        background,
        p_value: (single * last as f64).min(1.0),
        searched: last,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};

    /// Uniform in (0, 1).
    fn uniform(s: &mut SimRng) -> f64 {
        (s.random::<f64>() * (1u64 << 53) as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn normal(s: &mut SimRng) -> f64 {
        (-2.0 * uniform(s).ln()).sqrt() * (std::f64::consts::TAU * uniform(s)).cos()
    }

    /// AR(1) red noise x_{n+1} = φ x_n + ξ, and optionally a sinusoid of radian frequency `w` (per sample).
    fn series(n: usize, phi: f64, planted: Option<(f64, f64)>, seed: u64) -> Vec<f64> {
        let mut s = SimRng::seed_from_u64(seed);
        let mut x = 0.0;
        (0..n)
            .map(|k| {
                x = phi * x + normal(&mut s);
                x + planted.map_or(0.0, |(amp, w)| amp * (w * k as f64).sin())
            })
            .collect()
    }

    #[test]
    fn ar1_noise_follows_its_lorentzian_and_has_no_significant_peak() {
        // AR(1) with φ = 0.99: S(ω) ∝ 1/(1 − 2φ cos ω + φ²) ≈ 1/((1−φ)² + ω²) at small ω: corner ≈ 0.01 per sample.
        let mut false_alarms = 0;
        for seed in 1..=20 {
            let x = series(40_000, 0.99, None, seed);
            let w = welch(&x, 1.0, segment_length(x.len()));
            let peak = test_peak(&w.omega, &w.mean(), w.segments.len(), 200).unwrap();
            false_alarms += peak.significant() as usize;
            assert!((peak.background.corner / 0.01 - 1.0).abs() < 0.5, "corner {}", peak.background.corner);
        }
        // At the 1 % level, 20 clean records give no false alarm with probability ≈ 0.82; two or more ≈ 0.02.
        assert!(false_alarms <= 1, "{false_alarms} of 20 pure red-noise records flagged");
    }

    #[test]
    fn a_planted_peak_in_red_noise_is_found_at_its_frequency() {
        // A sinusoid at 0.02 rad/sample (bin 0.02 L/2π ≈ 52 of L = 16384) with variance ½ amp² = 8 on top of
        // AR(1) noise of variance 1/(1 − φ²) ≈ 50.
        let w0 = 0.02;
        let x = series(40_000, 0.99, Some((4.0, w0)), 7);
        let w = welch(&x, 1.0, segment_length(x.len()));
        let peak = test_peak(&w.omega, &w.mean(), w.segments.len(), 400).unwrap();
        assert!(peak.significant() && peak.resolved(), "{peak:?}");
        assert!((peak.omega - w0).abs() <= peak.resolution, "{} vs {w0}", peak.omega);
    }

    #[test]
    fn chi_square_tail_matches_exact_values() {
        // P(χ²₂ > x) = e^{−x/2} exactly; P(χ²₃₂ > 53.49) = 0.01 (tables).
        assert!((chi_square_survival(9.21, 2.0) / (-9.21f64 / 2.0).exp() - 1.0).abs() < 0.25);
        assert!((chi_square_survival(53.49, 32.0) - 0.01).abs() < 0.001);
    }
}
