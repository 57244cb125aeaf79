//! The static structure factor of a row of column counts between two walls, and the Ornstein–Zernike fit that
//! turns its low-q part into a correlation length.
//!
//! Between walls the modes are cosines: for the scaled fluctuation Ñ_j = N_j/N̄ − 1 of n columns (N̄ the mean
//! count, N_tot = n N̄ discs), c_m = (2/n) Σ_j Ñ_j cos(πm(j + ½)/n) at q_m = πm/W, and S(q_m) = N_tot⟨c_m²⟩/2.
//! Independent (Poisson) columns give S = 1 at every q; an equilibrium fluid gives S(q → 0) = T ∂n/∂p, its
//! compressibility, which diverges at a spinodal. The Ornstein–Zernike form S₀/(1 + ξ²q²) fits a fluid's low-q
//! peak with the correlation length ξ of its density fluctuations (Hansen & McDonald, "Theory of simple liquids",
//! §10.4); here above a flat background, the short-range structure. Unlike any count of dense regions, S at a fixed q does not
//! depend on the width W of a uniform bed, which is what a width threshold must be judged with.

use super::{Estimate, block_average};
use rustfft::{FftPlanner, num_complex::Complex};

/// S(q) at the cosine modes of a row of columns, with standard errors.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StructureFactor {
    /// q_m = πm/W, m = 1, 2, …
    pub q: Vec<f64>,
    /// S(q_m) = N_tot⟨c_m²⟩/2.
    pub s: Vec<f64>,
    /// Its standard error (block averaging over the samples in time order).
    pub stderr: Vec<f64>,
}

/// Samples averaged into one value before block averaging (bounds the memory to modes × samples/`GROUP`).
const GROUP: usize = 16;

/// S(q) of `profiles` (one Ñ row of n columns per sample, in time order) of `discs` discs over a `width`, at every
/// cosine mode m ≥ 1 with q_m ≤ `q_max` (and m < n). One DCT-II per sample (an FFT of the mirrored row).
///
/// ```
/// use granular::stats::structure::cosine_structure_factor;
/// use granular::types::SimRng;
/// use rand::{RngExt, SeedableRng};
///
/// // Independent Poisson-like columns (2 discs per column on average, 256 columns): S = 1 at every q.
/// let mut s = SimRng::seed_from_u64(7);
/// let mut next = || s.random::<f64>();
/// let rows: Vec<Vec<f32>> = (0..2000)
///     .map(|_| {
///         let mut counts = vec![0.0f32; 256];
///         for _ in 0..512 { counts[(next() * 256.0) as usize] += 1.0; }
///         counts.iter().map(|c| c / 2.0 - 1.0).collect()
///     })
///     .collect();
/// let rows: Vec<&[f32]> = rows.iter().map(|r| r.as_slice()).collect();
/// let sf = cosine_structure_factor(&rows, 512.0, 512.0, 1.0);
/// let mean = sf.s.iter().sum::<f64>() / sf.s.len() as f64;
/// assert!((mean - 1.0).abs() < 0.01, "{mean}");
/// ```
pub fn cosine_structure_factor(profiles: &[&[f32]], discs: f64, width: f64, q_max: f64) -> StructureFactor {
    let n = profiles.first().map_or(0, |p| p.len());
    let modes = ((q_max * width / std::f64::consts::PI).floor() as usize).min(n.saturating_sub(1));
    if modes == 0 || profiles.is_empty() {
        return StructureFactor { q: vec![], s: vec![], stderr: vec![] };
    }
    let fft = FftPlanner::<f64>::new().plan_fft_forward(2 * n);
    let mut buffer = vec![Complex::new(0.0, 0.0); 2 * n];
    // Group means of c_m² per mode.
    let mut grouped: Vec<Vec<f64>> = vec![vec![]; modes];
    let mut sum = vec![0.0; modes];
    let mut in_group = 0;
    for row in profiles {
        for (j, &v) in row.iter().enumerate() {
            buffer[j] = Complex::new(f64::from(v), 0.0);
            buffer[2 * n - 1 - j] = Complex::new(f64::from(v), 0.0);
        }
        fft.process(&mut buffer);
        for m in 1..=modes {
            // Y_m = 2 e^{iπm/2n} Σ_j Ñ_j cos(πm(j + ½)/n).
            let phase = Complex::from_polar(1.0, -std::f64::consts::PI * m as f64 / (2 * n) as f64);
            let c = (buffer[m] * phase).re / n as f64;
            sum[m - 1] += c * c;
        }
        in_group += 1;
        if in_group == GROUP {
            for (g, s) in grouped.iter_mut().zip(sum.iter_mut()) {
                g.push(*s / GROUP as f64);
                *s = 0.0;
            }
            in_group = 0;
        }
    }
    let scale = 0.5 * discs;
    // With two or more full groups the mean is theirs (a last, partial group is left out, as block averaging
    // leaves out a partial block); with fewer, every sample counts and no error is given.
    let (s, stderr): (Vec<f64>, Vec<f64>) = grouped
        .iter()
        .zip(&sum)
        .map(|(g, rest)| {
            if g.len() >= 2 {
                let e = block_average(g);
                (scale * e.mean, scale * e.stderr)
            } else {
                let total = g.iter().sum::<f64>() * GROUP as f64 + rest;
                (scale * total / profiles.len() as f64, f64::NAN)
            }
        })
        .unzip();
    StructureFactor { q: (1..=modes).map(|m| std::f64::consts::PI * m as f64 / width).collect(), s, stderr }
}

/// The Ornstein–Zernike fit of S(q) at low q, above a flat background.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OrnsteinZernike {
    /// S(q → 0) = B + A.
    pub s0: Estimate,
    /// The correlation length ξ (σ); NaN when the amplitude A is not above twice its standard error (no length
    /// resolved).
    pub xi: Estimate,
    /// The flat background B (the short-range structure: excluded area below 1, independent columns 1).
    #[serde(deserialize_with = "super::nan_if_null")]
    pub background: f64,
    /// χ²/dof of the fit.
    #[serde(deserialize_with = "super::nan_if_null")]
    pub chi2_per_dof: f64,
    /// The modes fitted.
    pub points: usize,
}

/// One trial ξ of the scan: the linear parameters B, A, their (co)variances, and χ².
struct Trial {
    xi: f64,
    b: f64,
    a: f64,
    var_b: f64,
    var_a: f64,
    cov: f64,
    chi2: f64,
}

/// Trial correlation lengths per decade in [`ornstein_zernike`]'s scan.
const PER_DECADE: usize = 1000;

/// Fit S(q) = B + A/(1 + ξ²q²) by weighted least squares over the modes with q ≤ `q_fit` (at least four, each with
/// a finite error): for each ξ of a logarithmic scan from 0.1σ to 10/q_min, B and A are linear; the ξ of least χ²
/// wins, and its standard error is the half-width of the range where χ² stays within max(1, χ²_min/dof) of the
/// minimum (the profile-likelihood interval, widened when the points scatter more than their errors say). A
/// plain OZ law fitted to all of q ≤ 0.5 would follow the short-range plateau instead of the low-q rise that
/// carries the long-range correlation. ξ is NaN unless A exceeds twice its standard error and the minimum lies
/// inside the scan. None when fewer than four modes are there.
///
/// ```
/// use granular::stats::structure::{StructureFactor, ornstein_zernike};
///
/// let q: Vec<f64> = (1..=100).map(|m| 0.005 * m as f64).collect();
/// let s: Vec<f64> = q.iter().map(|q| 0.9 + 3.0 / (1.0 + 400.0 * q * q)).collect();
/// let stderr = s.iter().map(|s| 0.01 * s).collect();
/// let oz = ornstein_zernike(&StructureFactor { q, s, stderr }, 0.5).unwrap();
/// assert!((oz.xi.mean - 20.0).abs() < 0.3 && (oz.s0.mean - 3.9).abs() < 0.02, "{oz:?}");
/// assert!((oz.background - 0.9).abs() < 0.01);
/// ```
pub fn ornstein_zernike(sf: &StructureFactor, q_fit: f64) -> Option<OrnsteinZernike> {
    let (mut q, mut y, mut w) = (vec![], vec![], vec![]);
    for ((&qm, &s), &se) in sf.q.iter().zip(&sf.s).zip(&sf.stderr) {
        if qm <= q_fit && se.is_finite() && se > 0.0 {
            q.push(qm);
            y.push(s);
            w.push(1.0 / (se * se));
        }
    }
    if q.len() < 4 {
        return None;
    }
    // Weighted linear least squares of y = B + A f(q) at one trial ξ, f = 1/(1 + ξ²q²).
    let solve = |xi: f64| {
        let (mut sw, mut sf, mut sff, mut sy, mut sfy) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for ((qi, yi), wi) in q.iter().zip(&y).zip(&w) {
            let fi = 1.0 / (1.0 + xi * xi * qi * qi);
            sw += wi;
            sf += wi * fi;
            sff += wi * fi * fi;
            sy += wi * yi;
            sfy += wi * fi * yi;
        }
        let det = sw * sff - sf * sf;
        let a = (sw * sfy - sf * sy) / det;
        let b = (sy - a * sf) / sw;
        let chi2: f64 =
            q.iter().zip(&y).zip(&w).map(|((qi, yi), wi)| wi * (yi - b - a / (1.0 + xi * xi * qi * qi)).powi(2)).sum();
        Trial { xi, b, a, var_b: sff / det, var_a: sw / det, cov: -sf / det, chi2 }
    };
    let q_min = q.iter().copied().fold(f64::INFINITY, f64::min);
    let (lo, hi) = (0.1f64.log10(), (10.0 / q_min).log10());
    let steps = ((hi - lo) * PER_DECADE as f64).ceil() as usize;
    let scan: Vec<Trial> = (0..=steps).map(|k| solve(10f64.powf(lo + (hi - lo) * k as f64 / steps as f64))).collect();
    let (best, t) = scan.iter().enumerate().min_by(|x, y| x.1.chi2.total_cmp(&y.1.chi2))?;
    let dof = (q.len() - 3) as f64;
    let scale = (t.chi2 / dof).max(1.0);
    let estimate = |mean: f64, stderr: f64| Estimate { mean, stderr, tau_int: f64::NAN, samples: q.len() };
    let s0 = estimate(t.b + t.a, ((t.var_b + t.var_a + 2.0 * t.cov) * scale).max(0.0).sqrt());
    // A minimum on the scan's edge (ξ beyond 10/q_min, a rise the box cannot resolve) gives no length either.
    let interior = best > 0 && best < scan.len() - 1;
    let xi = if interior && t.a > 2.0 * (t.var_a * scale).sqrt() {
        let inside: Vec<f64> = scan.iter().filter(|s| s.chi2 <= t.chi2 + scale).map(|s| s.xi).collect();
        let (first, last) = (inside.iter().copied().fold(t.xi, f64::min), inside.iter().copied().fold(t.xi, f64::max));
        estimate(t.xi, 0.5 * (last - first))
    } else {
        estimate(f64::NAN, f64::NAN)
    };
    let (b, chi2) = (t.b, t.chi2);
    Some(OrnsteinZernike { s0, xi, background: b, chi2_per_dof: chi2 / dof, points: q.len() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_single_cosine_mode_is_found_at_its_wavenumber_with_its_amplitude() {
        // Ñ_j = A cos(π·3(j + ½)/n) exactly: c₃ = A, every other c_m = 0.
        let n = 100;
        let a = 0.3f32;
        let row: Vec<f32> =
            (0..n).map(|j| a * (std::f32::consts::PI * 3.0 * (j as f32 + 0.5) / n as f32).cos()).collect();
        let rows: Vec<&[f32]> = vec![row.as_slice(); 40];
        let sf = cosine_structure_factor(&rows, 200.0, 200.0, 10.0);
        assert_eq!(sf.q.len(), n - 1);
        assert!((sf.q[2] - 3.0 * std::f64::consts::PI / 200.0).abs() < 1e-15);
        let expect = 0.5 * 200.0 * f64::from(a).powi(2);
        assert!((sf.s[2] - expect).abs() < 1e-4 * expect, "{} vs {expect}", sf.s[2]);
        assert!(sf.s.iter().enumerate().filter(|(m, _)| *m != 2).all(|(_, s)| *s < 1e-9), "{:?}", &sf.s[..6]);
    }

    #[test]
    fn the_fit_gives_no_length_for_a_flat_structure_factor_and_none_for_too_few_modes() {
        let q: Vec<f64> = (1..=20).map(|m| 0.02 * m as f64).collect();
        let s = vec![1.0; 20];
        let stderr = vec![0.01; 20];
        let oz =
            ornstein_zernike(&StructureFactor { q: q.clone(), s: s.clone(), stderr: stderr.clone() }, 1.0).unwrap();
        assert!((oz.s0.mean - 1.0).abs() < 1e-9, "{oz:?}");
        // No rise at low q: the amplitude is zero, and whatever ξ the scan lands on carries no weight.
        assert!(oz.xi.mean.is_nan() || (oz.s0.mean - oz.background).abs() < 1e-9, "{oz:?}");
        assert!(ornstein_zernike(&StructureFactor { q, s, stderr }, 0.07).is_none());
    }
}
