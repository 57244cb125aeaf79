//! Ñ(x) per column, its cosine modes, the smoothing and the dense regions with their interface: the one
//! definition of a dense region in the module's doc, applied to each sample.

use super::*;

impl BoxObserver {
    /// Ñ per bin from disc x positions.
    pub fn scaled_columns(&self, xs: impl Iterator<Item = f64>) -> Vec<f64> {
        let mut counts = vec![0.0; self.bins];
        for x in xs {
            counts[self.bin_of(x)] += 1.0;
        }
        let bw = self.width / self.bins as f64;
        counts.into_iter().map(|c| c / (bw * self.per_width) - 1.0).collect()
    }

    /// Order parameter √(Σ c_k²), c_k = (2/n) Σ_j Ñ_j cos(πk(j + ½)/n): cosine modes fit walls at both ends.
    pub fn order_of(n_tilde: &[f64]) -> f64 {
        let n = n_tilde.len() as f64;
        (1..=MODES)
            .map(|k| {
                let c: f64 = n_tilde
                    .iter()
                    .enumerate()
                    .map(|(j, v)| v * (std::f64::consts::PI * k as f64 * (j as f64 + 0.5) / n).cos())
                    .sum::<f64>()
                    * 2.0
                    / n;
                c * c
            })
            .sum::<f64>()
            .sqrt()
    }

    /// The first cosine mode c₁ = (2/n) Σ_j Ñ_j cos(π(j + ½)/n): positive when the left half is denser.
    pub fn first_mode(n_tilde: &[f64]) -> f64 {
        let n = n_tilde.len() as f64;
        n_tilde.iter().enumerate().map(|(j, v)| v * (std::f64::consts::PI * (j as f64 + 0.5) / n).cos()).sum::<f64>()
            * 2.0
            / n
    }

    /// Ñ smoothed by the ±[`SMOOTH_BINS`] boxcar, clipped at the walls.
    pub fn smoothed(n_tilde: &[f64]) -> Vec<f64> {
        let n = n_tilde.len();
        (0..n)
            .map(|j| {
                let (lo, hi) = (j.saturating_sub(SMOOTH_BINS), (j + SMOOTH_BINS).min(n - 1));
                n_tilde[lo..=hi].iter().sum::<f64>() / (hi - lo + 1) as f64
            })
            .collect()
    }

    pub(super) fn regions(&self, n_tilde: &[f64]) -> Vec<Region> {
        Self::smoothed(n_tilde)
            .into_iter()
            .map(|s| {
                if s > DENSE_THRESHOLD {
                    Region::Dense
                } else if s < -DILUTE_THRESHOLD {
                    Region::Dilute
                } else {
                    Region::Neither
                }
            })
            .collect()
    }

    /// The dense regions of one Ñ profile, as (first, last) column: maximal runs of at least [`MIN_REGION_BINS`]
    /// columns whose smoothed Ñ exceeds [`DENSE_THRESHOLD`].
    pub fn dense_regions(n_tilde: &[f64]) -> Vec<(usize, usize)> {
        let smooth = Self::smoothed(n_tilde);
        let mut out = vec![];
        let mut start = None;
        for (j, &v) in smooth.iter().chain(std::iter::once(&f64::NEG_INFINITY)).enumerate() {
            match (v > DENSE_THRESHOLD, start) {
                (true, None) => start = Some(j),
                (false, Some(a)) => {
                    if j - a >= MIN_REGION_BINS {
                        out.push((a, j - 1));
                    }
                    start = None;
                }
                _ => {}
            }
        }
        out
    }

    /// The interface: the edge of the largest dense region nearest the box's centre, skipping an edge that lies
    /// on a wall (x in σ; NaN without a region or when the region fills the box).
    pub fn interface_of(regions: &[(usize, usize)], bins: usize, bin: f64) -> f64 {
        let Some(&(a, b)) = regions.iter().max_by_key(|(a, b)| b - a) else {
            return f64::NAN;
        };
        let mut edges = vec![];
        if a > 0 {
            edges.push(a as f64 * bin);
        }
        if b + 1 < bins {
            edges.push((b + 1) as f64 * bin);
        }
        let centre = 0.5 * bins as f64 * bin;
        edges.into_iter().min_by(|x, y| (x - centre).abs().total_cmp(&(y - centre).abs())).unwrap_or(f64::NAN)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn uniform_columns_have_zero_fluctuation_and_order() {
        let obs = BoxObserver::new(100.0, 200, 0.0, vec![]);
        // Two discs per unit width, evenly spread: 4 per 2σ bin.
        let xs = (0..200).map(|i| (i as f64 + 0.5) * 0.5);
        let n = obs.scaled_columns(xs);
        assert!(n.iter().all(|v| v.abs() < 1e-12), "{n:?}");
        assert!(BoxObserver::order_of(&n) < 1e-12);
    }

    #[test]
    fn a_step_profile_has_the_first_mode_amplitude() {
        // Ñ = +½ on the left half, −½ on the right: c₁ = (2/n) Σ ½ sign · cos(π(j+½)/n) → 2/π.
        let n = 1000;
        let step: Vec<f64> = (0..n).map(|j| if j < n / 2 { 0.5 } else { -0.5 }).collect();
        let order = BoxObserver::order_of(&step);
        // Even modes vanish, c₃ = −2/(3π): order = (2/π)√(1 + 1/9).
        let expect = 2.0 / std::f64::consts::PI * (1.0f64 + 1.0 / 9.0).sqrt();
        assert!((order - expect).abs() < 1e-5, "{order} vs {expect}");
    }

    #[test]
    fn random_columns_match_the_uniform_baseline() {
        // Uniformly random x: E[order²] = 2·MODES/N.
        let (w, n) = (600.0, 600);
        let obs = BoxObserver::new(w, n, 0.0, vec![]);
        let mut s = SimRng::seed_from_u64(12345);
        let mut sum = 0.0;
        let trials = 2000;
        for _ in 0..trials {
            let xs: Vec<f64> = (0..n).map(|_| s.random::<f64>() * w).collect();
            sum += BoxObserver::order_of(&obs.scaled_columns(xs.into_iter())).powi(2);
        }
        let mean = sum / trials as f64;
        let expect = 2.0 * MODES as f64 / n as f64;
        // Each c_k² is ~χ²₁-distributed: relative error of the mean ≈ √(2/(3·2000)) ≈ 2 %.
        assert!((mean / expect - 1.0).abs() < 0.08, "{mean} vs {expect}");
    }
}
