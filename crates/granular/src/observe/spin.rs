//! `run.observables = ["spin_distribution"]`: rough discs' distribution of scaled spins s = ω √(I/T_rot), each
//! sample scaled by its own rotational temperature (so a cooling gas's samples pool), against the unit Gaussian a
//! Maxwellian gives; summary.json gets its flatness ⟨s⁴⟩/⟨s²⟩² (3 for a Gaussian) with an error bar from blocks.

use super::ROTATIONS;
use super::{Observer, ReadError, load_postcard, save_postcard};
use crate::engine::SimView;
use crate::stats::{block_average, independent};
use crate::types::math::{spin_components, spin_squared};
use serde::{Deserialize, Serialize};

fn bin() -> f64 {
    0.1
}
fn range() -> f64 {
    5.0
}

/// Samples per block of the histogram: the spread of block means gives the error bars.
const BLOCK: usize = 20;

/// f(s) of the scaled spins; `bin` (default 0.1) and `range` (|s| ≤ range, default 5) are its keys.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpinDistribution {
    /// Bin width in s.
    #[serde(default = "bin")]
    pub bin: f64,
    /// Largest |s| histogrammed.
    #[serde(default = "range")]
    pub range: f64,
    /// Per block: (start time, samples, counts per bin).
    #[serde(skip)]
    blocks: Vec<(f64, usize, Vec<f64>)>,
    /// (time, flatness) per sample.
    #[serde(skip)]
    flatness: Vec<(f64, f64)>,
}

impl SpinDistribution {
    fn bins(&self) -> usize {
        (2.0 * self.range / self.bin).round().max(1.0) as usize
    }

    /// f(s) over the blocks that start at or after `from`: bin centres, density, standard error.
    pub fn curve(&self, from: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let bins = self.bins();
        let s: Vec<f64> = (0..bins).map(|b| -self.range + (b as f64 + 0.5) * self.bin).collect();
        let used: Vec<&(f64, usize, Vec<f64>)> = self.blocks.iter().filter(|b| b.0 >= from && b.1 > 0).collect();
        let density = |counts: &[f64], k: usize| {
            let total: f64 = counts.iter().sum();
            if total > 0.0 { counts[k] / (total * self.bin) } else { f64::NAN }
        };
        let (mut f, mut e) = (vec![f64::NAN; bins], vec![f64::NAN; bins]);
        if !used.is_empty() {
            let pooled: Vec<f64> = (0..bins).map(|k| used.iter().map(|b| b.2[k]).sum()).collect();
            for k in 0..bins {
                f[k] = density(&pooled, k);
                e[k] = independent(&used.iter().map(|b| density(&b.2, k)).collect::<Vec<_>>()).stderr;
            }
        }
        (s, f, e)
    }
}

#[typetag::serde(name = "spin_distribution")]
impl Observer for SpinDistribution {
    fn validate(&self, key: &str) -> Result<(), crate::types::ConfigError> {
        crate::types::check_positive(&format!("{key}.bin"), self.bin)?;
        crate::types::check_range(&format!("{key}.range"), self.range, self.bin, 1e3)
    }

    fn sample(&mut self, sim: &dyn SimView) {
        let n = sim.len();
        let t_rot = (0..n).map(|i| sim.moment_of_inertia(i) * spin_squared(sim.angular_velocity(i))).sum::<f64>()
            / (ROTATIONS * n.max(1) as f64);
        if t_rot.is_nan() || t_rot <= 0.0 {
            return;
        }
        if self.blocks.last().is_none_or(|b| b.1 == BLOCK) {
            self.blocks.push((sim.time(), 0, vec![0.0; self.bins()]));
        }
        let bins = self.bins();
        let (bin, range) = (self.bin, self.range);
        let block = self.blocks.last_mut().expect("a block exists");
        block.1 += 1;
        let (mut s2, mut s4) = (0.0, 0.0);
        // Spheres: each of the three components is a sample.
        for i in 0..n {
            let w = sim.angular_velocity(i);
            for &c in spin_components(&w) {
                let s = c * (sim.moment_of_inertia(i) / t_rot).sqrt();
                s2 += s * s;
                s4 += s * s * s * s;
                let b = ((s + range) / bin).floor();
                if b >= 0.0 && (b as usize) < bins {
                    block.2[b as usize] += 1.0;
                }
            }
        }
        self.flatness.push((sim.time(), s4 * (n as f64 * ROTATIONS) / (s2 * s2)));
    }

    fn summarise(&self, from: f64, _sim: &dyn SimView) -> Vec<(String, serde_json::Value)> {
        let kept: Vec<f64> = self.flatness.iter().filter(|f| f.0 >= from).map(|f| f.1).collect();
        let flatness = block_average(&kept);
        vec![(
            "spin_distribution".into(),
            serde_json::json!({ "flatness": flatness.mean, "flatness_stderr": flatness.stderr, "gaussian": 3.0 }),
        )]
    }

    fn files(&self, from: f64) -> Vec<(String, String)> {
        let (s, f, e) = self.curve(from);
        let mut text = String::from("s,f,stderr,gaussian\n");
        for k in 0..s.len() {
            let gauss = (-0.5 * s[k] * s[k]).exp() / (2.0 * std::f64::consts::PI).sqrt();
            text.push_str(&format!("{},{},{},{}\n", s[k], f[k], e[k], gauss));
        }
        vec![("spin_distribution.csv".into(), text)]
    }

    fn save_state(&self) -> Vec<u8> {
        save_postcard(&(&self.blocks, &self.flatness))
    }

    fn load_state(&mut self, state: &[u8]) -> Result<(), ReadError> {
        (self.blocks, self.flatness) = load_postcard(state)?;
        Ok(())
    }
}
