//! `run.observables = ["pair_distribution"]`: the radial distribution function g(r) of a homogeneous periodic
//! box, g(r) = A ⟨pairs in [r, r + dr)⟩ / (½ N (N − 1) · 2π r̄ dr) with r̄ the bin's mean radius
//! (π(r₂² − r₁²) = 2π r̄ dr exactly), error bars from blocks of samples. Spheres: the volume V and the shell's
//! (4π/3)(r₂³ − r₁³) in their place.

use super::{Observer, ReadError, load_postcard, save_postcard};
use crate::engine::SimView;
use crate::stats::independent;
use crate::types::math::Vector;
use crate::types::minimum_image;
use serde::{Deserialize, Serialize};

fn bin() -> f64 {
    0.05
}
fn r_max() -> f64 {
    5.0
}

/// Samples per block: the spread of block means gives the error bars.
const BLOCK: usize = 20;

/// g(r) in a periodic box; `bin` (default 0.05σ) and `r_max` (default 5σ) are its keys.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairDistribution {
    /// Bin width in r.
    #[serde(default = "bin")]
    pub bin: f64,
    /// Largest r (at most half the shorter box side).
    #[serde(default = "r_max")]
    pub r_max: f64,
    /// Per block: (start time, samples, pair counts per bin).
    #[serde(skip)]
    blocks: Vec<(f64, usize, Vec<f64>)>,
    #[serde(skip)]
    norm: f64,
}

impl PairDistribution {
    /// g(r) over the blocks that start at or after `from`: bin centres, mean and standard error.
    pub fn curve(&self, from: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let bins = self.bins();
        let r: Vec<f64> = (0..bins).map(|b| (b as f64 + 0.5) * self.bin).collect();
        let used: Vec<&(f64, usize, Vec<f64>)> = self.blocks.iter().filter(|b| b.0 >= from && b.1 > 0).collect();
        let (mut g, mut e) = (vec![f64::NAN; bins], vec![f64::NAN; bins]);
        for k in 0..bins {
            #[cfg(not(feature = "dim3"))]
            let shell = std::f64::consts::PI * self.bin * self.bin * (2.0 * k as f64 + 1.0);
            #[cfg(feature = "dim3")]
            let shell = 4.0 / 3.0 * std::f64::consts::PI * self.bin.powi(3) * (3.0 * (k * k + k) as f64 + 1.0);
            let per_block: Vec<f64> = used.iter().map(|b| b.2[k] / (b.1 as f64 * self.norm * shell)).collect();
            if !per_block.is_empty() {
                // The mean pools every sample (a last, partial block weighs by its samples, not as a full block);
                // the spread of the block means gives the error bar.
                let (pairs, samples) = used.iter().fold((0.0, 0usize), |(p, n), b| (p + b.2[k], n + b.1));
                g[k] = pairs / (samples as f64 * self.norm * shell);
                e[k] = independent(&per_block).stderr;
            }
        }
        (r, g, e)
    }

    fn bins(&self) -> usize {
        (self.r_max / self.bin).round().max(1.0) as usize
    }
}

#[typetag::serde(name = "pair_distribution")]
impl Observer for PairDistribution {
    fn validate(&self, key: &str) -> Result<(), crate::types::ConfigError> {
        crate::types::check_positive(&format!("{key}.bin"), self.bin)?;
        crate::types::check_range(&format!("{key}.r_max"), self.r_max, self.bin, 1e6)
    }

    fn setup(&mut self, sim: &dyn SimView) {
        let d = sim.domain();
        let n = sim.len() as f64;
        // Pair density ½N(N − 1)/A: a shell of area a then holds a·½N(N − 1)/A pairs on average.
        #[cfg(not(feature = "dim3"))]
        let volume = d.length[0] * d.length[1];
        #[cfg(feature = "dim3")]
        let volume = d.length[0] * d.length[1] * d.length[2];
        self.norm = 0.5 * n * (n - 1.0) / volume;
        self.r_max = self.r_max.min(0.5 * d.length.iter().copied().fold(f64::INFINITY, f64::min));
    }

    fn sample(&mut self, sim: &dyn SimView) {
        let d = *sim.domain();
        if self.blocks.last().is_none_or(|b| b.1 == BLOCK) {
            self.blocks.push((sim.time(), 0, vec![0.0; self.bins()]));
        }
        let bins = self.bins();
        let mut p: Vec<Vector> = (0..sim.len()).map(|i| sim.state_of(i).pos).collect();
        p.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let block = self.blocks.last_mut().expect("a block exists");
        block.1 += 1;
        // Pairs within r_max: sorted by x, each disc scans forward; with periodic x, images shifted by +L of the
        // discs within r_max of x = 0 close the ring (r_max ≤ L/2, so no pair is counted twice).
        let n = p.len();
        if d.periodic[0] {
            let wrap: Vec<Vector> = p
                .iter()
                .take_while(|q| q[0] - d.origin[0] < self.r_max)
                .map(|&q| {
                    let mut q = q;
                    q[0] += d.length[0];
                    q
                })
                .collect();
            p.extend(wrap);
        }
        for i in 0..n {
            for (k, q) in p.iter().enumerate().skip(i + 1) {
                let dx = q[0] - p[i][0];
                if dx >= self.r_max {
                    break;
                }
                if k >= n && k - n == i {
                    continue;
                }
                let dy = minimum_image(q[1] - p[i][1], d.length[1], d.periodic[1]);
                #[cfg(not(feature = "dim3"))]
                let r = dx.hypot(dy);
                #[cfg(feature = "dim3")]
                let r = {
                    let dz = minimum_image(q[2] - p[i][2], d.length[2], d.periodic[2]);
                    (dx * dx + dy * dy + dz * dz).sqrt()
                };
                if r < self.r_max {
                    let b = (r / self.bin) as usize;
                    if b < bins {
                        block.2[b] += 1.0;
                    }
                }
            }
        }
    }

    fn summarise(&self, from: f64, _sim: &dyn SimView) -> Vec<(String, serde_json::Value)> {
        let (r, g, _) = self.curve(from);
        // The contact value: the first bin at or beyond r = σ.
        let contact = r.iter().position(|&r| r >= 1.0).map_or(f64::NAN, |k| g[k]);
        vec![("pair_distribution".into(), serde_json::json!({ "contact": contact, "bin": self.bin }))]
    }

    fn files(&self, from: f64) -> Vec<(String, String)> {
        let (r, g, e) = self.curve(from);
        let mut s = String::from("r,g,stderr\n");
        for k in 0..r.len() {
            s.push_str(&format!("{},{},{}\n", r[k], g[k], e[k]));
        }
        vec![("pair_distribution.csv".into(), s)]
    }

    fn save_state(&self) -> Vec<u8> {
        save_postcard(&(&self.blocks, self.norm, self.r_max))
    }

    fn load_state(&mut self, state: &[u8]) -> Result<(), ReadError> {
        (self.blocks, self.norm, self.r_max) = load_postcard(state)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A last, partial block weighs by its samples: the mean is the pooled count over every sample (it once was the
    /// plain mean of block means, which gave a one-sample block the weight of twenty).
    #[test]
    fn partial_last_block_weighs_by_its_samples() {
        let mut g = PairDistribution { bin: 1.0, r_max: 1.0, blocks: vec![], norm: 1.0 };
        let shell = std::f64::consts::PI; // π (r₂² − r₁²) of the bin [0, 1)
        g.blocks = vec![(0.0, BLOCK, vec![BLOCK as f64 * shell]), (1.0, 1, vec![22.0 * shell])];
        let (_, mean, _) = g.curve(0.0);
        assert!((mean[0] - (BLOCK as f64 + 22.0) / (BLOCK as f64 + 1.0)).abs() < 1e-12, "{}", mean[0]);
    }
}
