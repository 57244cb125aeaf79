//! Observables of a vibrated bed in a box (Sunthar & Kumaran): column density and its scaled fluctuation
//! Ñ(x) = N_x/N − 1, a phase-separation order parameter, dense and dilute regions with their pair distribution
//! and horizontal velocity distribution, height profiles, the temporal spectrum of Ñ(x, t) (raw and Welch-averaged
//! per column), the net horizontal particle flux across vertical lines, and the side-wall flux.
//!
//! **Dense region** (one definition for every use): Ñ(x) smoothed by a boxcar of ±20σ (clipped at the walls);
//! a column is dense where the smoothed Ñ exceeds +0.4 and dilute where it is below −0.25. A dense region is a
//! maximal run of at least 10 dense columns (20σ). For uniformly random discs at N = 1 per unit width the
//! smoothed Ñ has a standard deviation of about 1/√42 ≈ 0.15, so +0.4 is 2.6 of them: a uniform bed shows a
//! spurious region in a few per cent of its samples, a separated bed in nearly all.

use super::{Observer, load_postcard, save_postcard};
use crate::engine::SimView;
use crate::stats::structure::{OrnsteinZernike, StructureFactor, cosine_structure_factor, ornstein_zernike};
use crate::stats::{Estimate, block_average, nan_if_null};
use rustfft::{FftPlanner, num_complex::Complex};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;

/// Width of a column bin (σ).
pub const COLUMN_BIN: f64 = 2.0;
/// Half-width, in bins, of the boxcar that smooths Ñ before regions are assigned (±20σ).
pub const SMOOTH_BINS: usize = 10;
/// Smoothed Ñ above this is dense.
pub const DENSE_THRESHOLD: f64 = 0.4;
/// Smoothed Ñ below minus this is dilute.
pub const DILUTE_THRESHOLD: f64 = 0.25;
/// The fewest contiguous dense columns that make a dense region (20σ).
pub const MIN_REGION_BINS: usize = 10;
/// Frequency bins of the per-column Welch spectrum kept in `welch_map.csv`.
const MAP_BINS: usize = 128;
/// Height below which the net horizontal flux counts as "low" (the g(r) strip), above as "high".
const FLUX_SPLIT: f64 = GR_STRIP;
/// Cosine modes in the order parameter.
const MODES: usize = 3;
/// The structure factor S(q) of the columns is kept up to this q (σ⁻¹; wavelengths ≥ 2π σ, four column bins).
pub const STRUCTURE_Q_MAX: f64 = 1.0;
/// Its Ornstein–Zernike fit uses q ≤ this (wavelengths ≥ 4π σ).
pub const STRUCTURE_Q_FIT: f64 = 0.5;
/// "Low q": the modes with q ≤ this (wavelengths ≥ 40π ≈ 126σ), whose mean S is `structure_factor_low`.
pub const STRUCTURE_Q_LOW: f64 = 0.05;
/// Strip above the base in which g(r) is measured (σ), and its range.
const GR_STRIP: f64 = 4.0;
const GR_MAX: f64 = 5.0;
/// 0.05σ bins: the structure near contact (first minimum, second peak) is resolved.
const GR_BINS: usize = 100;
const VEL_BINS: usize = 60;
const VEL_RANGE: f64 = 6.0;
const HEIGHT_BIN: f64 = 0.5;
const HEIGHT_BINS: usize = 160;

/// Region of a column.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Region {
    Dense = 0,
    Dilute = 1,
    Neither = 2,
}

/// Records the bed at every sample.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct BoxObserver {
    width: f64,
    /// Discs per unit width N.
    per_width: f64,
    floor: f64,
    bins: usize,
    side_walls: Vec<usize>,
    times: Vec<f64>,
    spacetime: Vec<Vec<f32>>,
    order: Vec<f64>,
    dense_level: Vec<f64>,
    dilute_level: Vec<f64>,
    dense_fraction: Vec<f64>,
    kurtosis: [Vec<f64>; 2],
    /// Per sample: dense regions, their mean width, the interface position, the first cosine mode, ⟨v_x²⟩.
    regions: Vec<f64>,
    region_width: Vec<f64>,
    interface: Vec<f64>,
    first_mode: Vec<f64>,
    horizontal_temperature: Vec<f64>,
    /// Histograms, one set per block of [`BLOCK`] samples: their spread gives the error bars.
    blocks: Vec<Histograms>,
    /// The strip at the previous g(r) sample, sorted by x: the uncorrelated reference.
    gr_previous: Vec<[f64; 2]>,
    wall_hits: Vec<(f64, u64)>,
}

/// Samples per block of histograms.
const BLOCK: usize = 200;

/// Histograms of one block of samples.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
struct Histograms {
    start: f64,
    samples: usize,
    velocity: [Vec<f64>; 2],
    gr_counts: [Vec<f64>; 2],
    gr_norm: [Vec<f64>; 2],
    height_count: Vec<f64>,
    height_v2: Vec<f64>,
    /// Σ v_x / bin width per column, below and above [`FLUX_SPLIT`]: the net particle flux across the column.
    flux: [Vec<f64>; 2],
    /// Discs in the g(r) strip and the strip's area, per region (their ratio is its number density).
    strip_count: [f64; 2],
    strip_area: [f64; 2],
}

impl Histograms {
    fn new(start: f64) -> Self {
        Histograms {
            start,
            samples: 0,
            velocity: [vec![0.0; VEL_BINS], vec![0.0; VEL_BINS]],
            gr_counts: [vec![0.0; GR_BINS], vec![0.0; GR_BINS]],
            gr_norm: [vec![0.0; GR_BINS], vec![0.0; GR_BINS]],
            height_count: vec![0.0; HEIGHT_BINS],
            height_v2: vec![0.0; HEIGHT_BINS],
            flux: [vec![], vec![]],
            strip_count: [0.0; 2],
            strip_area: [0.0; 2],
        }
    }

    /// Add horizontal velocities of one region (k = 0 dense, 1 dilute), scaled by their r.m.s.; returns the
    /// kurtosis ⟨u⁴⟩/⟨u²⟩² of the sample.
    fn add_velocities(&mut self, k: usize, u: &[f64]) -> Option<f64> {
        let m2 = u.iter().map(|x| x * x).sum::<f64>() / u.len() as f64;
        let m4 = u.iter().map(|x| x.powi(4)).sum::<f64>() / u.len() as f64;
        if u.is_empty() || m2 <= 0.0 {
            return None;
        }
        for x in u {
            let b = ((x / m2.sqrt() + VEL_RANGE) / (2.0 * VEL_RANGE) * VEL_BINS as f64).floor();
            if b >= 0.0 && (b as usize) < VEL_BINS {
                self.velocity[k][b as usize] += 1.0;
            }
        }
        Some(m4 / (m2 * m2))
    }
}

/// Per-bin mean and standard error over blocks of a per-block curve (NaN entries skipped).
fn over_blocks(curves: &[Vec<f64>]) -> (Vec<f64>, Vec<f64>) {
    let bins = curves.first().map_or(0, Vec::len);
    (0..bins)
        .map(|b| {
            let v: Vec<f64> = curves.iter().map(|c| c[b]).filter(|x| x.is_finite()).collect();
            if v.is_empty() {
                (f64::NAN, f64::NAN)
            } else {
                let e = crate::stats::independent(&v);
                (e.mean, e.stderr)
            }
        })
        .unzip()
}

/// What the observer found, with error bars.
#[derive(Clone, Debug, Serialize)]
pub struct BoxReport {
    /// The scalar results (summary.json's `observables.box`).
    pub summary: BoxSummary,
    /// Column bin width and the x of each bin centre.
    pub bin: f64,
    /// Bin centres.
    pub x: Vec<f64>,
    /// Time-averaged Ñ(x) and its standard error per bin.
    pub scaled_density: Vec<f64>,
    /// Standard error of `scaled_density` per bin (block averages).
    pub scaled_density_stderr: Vec<f64>,
    /// g(r) in the strip y < 4σ above the base, per region (reference: the same strip at the previous g(r)
    /// sample); peak value near contact.
    pub r: Vec<f64>,
    /// g(r) in the dense columns.
    pub g_dense: Vec<f64>,
    /// Its standard error.
    pub g_dense_stderr: Vec<f64>,
    /// g(r) in the dilute columns.
    pub g_dilute: Vec<f64>,
    /// Its standard error.
    pub g_dilute_stderr: Vec<f64>,
    /// f(u) of u = u_x/√⟨u_x²⟩ per region.
    pub u: Vec<f64>,
    /// f(u) in the dense columns.
    pub f_dense: Vec<f64>,
    /// Its standard error.
    pub f_dense_stderr: Vec<f64>,
    /// f(u) in the dilute columns.
    pub f_dilute: Vec<f64>,
    /// Its standard error.
    pub f_dilute_stderr: Vec<f64>,
    /// Number density and temperature against height. Every curve's error bar is the standard error over
    /// blocks of 200 samples.
    pub height: Vec<f64>,
    /// Number density per height bin.
    pub density_profile: Vec<f64>,
    /// Its standard error.
    pub density_profile_stderr: Vec<f64>,
    /// Temperature per height bin.
    pub temperature_profile: Vec<f64>,
    /// Its standard error.
    pub temperature_profile_stderr: Vec<f64>,
    /// Temporal spectrum of Ñ(x, t): radian frequencies, power summed over x, the dominant frequency and where
    /// (the column) its power is largest.
    pub frequencies: Vec<f64>,
    /// Power at each frequency, summed over x.
    pub power: Vec<f64>,
    /// Net horizontal particle flux across the vertical line at each column centre (discs per unit time), below
    /// and above the height split, with standard errors over blocks.
    pub flux_low: Vec<f64>,
    /// Its standard error.
    pub flux_low_stderr: Vec<f64>,
    /// Above the split.
    pub flux_high: Vec<f64>,
    /// Its standard error.
    pub flux_high_stderr: Vec<f64>,
    /// Welch spectrum of Ñ(x, t) summed over x: radian frequencies, mean power over segments, its standard error,
    /// and the number of segments (the same in every row).
    pub welch_omega: Vec<f64>,
    /// Mean power.
    pub welch_power: Vec<f64>,
    /// Its standard error over segments.
    pub welch_stderr: Vec<f64>,
    /// Segments averaged.
    pub welch_segments: usize,
    /// Welch power per frequency (the first 128 bins, rows) and column (entries): the paper's Fig. 5.
    pub welch_map: Vec<Vec<f64>>,
    /// The per-sample record: time, order parameter, dense regions, their mean width, dense and dilute levels,
    /// interface position, first cosine mode c₁ (positive: denser on the left), ⟨v_x²⟩.
    pub series: Vec<[f64; 9]>,
    /// The static structure factor of the column counts, q ≤ [`STRUCTURE_Q_MAX`] ([`cosine_structure_factor`]).
    pub structure_factor: StructureFactor,
}

impl BoxObserver {
    /// An observer for a bed of `discs` over `width`, base mean plane at `floor`; `side_walls` are the indices of
    /// the side-wall boundaries (for the flux).
    pub fn new(width: f64, discs: usize, floor: f64, side_walls: Vec<usize>) -> Self {
        let bins = ((width / COLUMN_BIN).round() as usize).max(1);
        BoxObserver {
            width,
            per_width: discs as f64 / width,
            floor,
            bins,
            side_walls,
            times: vec![],
            spacetime: vec![],
            order: vec![],
            dense_level: vec![],
            dilute_level: vec![],
            dense_fraction: vec![],
            kurtosis: [vec![], vec![]],
            regions: vec![],
            region_width: vec![],
            interface: vec![],
            first_mode: vec![],
            horizontal_temperature: vec![],
            blocks: vec![],
            gr_previous: vec![],
            wall_hits: vec![],
        }
    }

    fn bin_of(&self, x: f64) -> usize {
        ((x / self.width * self.bins as f64).floor().max(0.0) as usize).min(self.bins - 1)
    }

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

    fn regions(&self, n_tilde: &[f64]) -> Vec<Region> {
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

    /// Record the current state.
    pub fn sample(&mut self, sim: &dyn SimView) {
        let states: Vec<([f64; 2], [f64; 2])> = (0..sim.len()).map(|i| sim.state_of(i)).collect();
        let hits: u64 = self.side_walls.iter().map(|&b| sim.counters().boundary_hits[b]).sum();
        self.record(sim.time(), &states, hits);
    }

    /// Record one sample given directly: the time, every disc's (position, velocity), and the side walls'
    /// running total of impacts.
    pub fn record(&mut self, time: f64, states: &[([f64; 2], [f64; 2])], hits: u64) {
        let n_tilde = self.scaled_columns(states.iter().map(|s| s.0[0]));
        let regions = self.regions(&n_tilde);
        self.times.push(time);
        self.order.push(Self::order_of(&n_tilde));
        let level = |r: Region| {
            let v: Vec<f64> = n_tilde.iter().zip(&regions).filter(|(_, g)| **g == r).map(|(x, _)| *x).collect();
            if v.is_empty() { f64::NAN } else { v.iter().sum::<f64>() / v.len() as f64 }
        };
        self.dense_level.push(level(Region::Dense));
        self.dilute_level.push(level(Region::Dilute));
        self.dense_fraction.push(regions.iter().filter(|r| **r == Region::Dense).count() as f64 / self.bins as f64);
        let dense = Self::dense_regions(&n_tilde);
        let bw = self.width / self.bins as f64;
        self.regions.push(dense.len() as f64);
        self.region_width.push(if dense.is_empty() {
            f64::NAN
        } else {
            dense.iter().map(|(a, b)| (b + 1 - a) as f64 * bw).sum::<f64>() / dense.len() as f64
        });
        self.interface.push(Self::interface_of(&dense, self.bins, bw));
        self.first_mode.push(Self::first_mode(&n_tilde));
        self.horizontal_temperature
            .push(states.iter().map(|s| s.1[0] * s.1[0]).sum::<f64>() / states.len().max(1) as f64);
        if self.blocks.last().is_none_or(|b| b.samples == BLOCK) {
            self.blocks.push(Histograms::new(time));
        }
        let block = self.blocks.last_mut().expect("a block exists");
        block.samples += 1;
        // Net flux across the line through each column: Σ v_x δ(x − x_i), integrated over the column's width.
        if block.flux[0].is_empty() {
            block.flux = [vec![0.0; self.bins], vec![0.0; self.bins]];
        }
        for (p, v) in states {
            let band = usize::from(p[1] - self.floor >= FLUX_SPLIT);
            let j = ((p[0] / self.width * self.bins as f64).floor().max(0.0) as usize).min(self.bins - 1);
            block.flux[band][j] += v[0] / bw;
        }
        // Horizontal velocity per region.
        for (k, region) in [Region::Dense, Region::Dilute].into_iter().enumerate() {
            let u: Vec<f64> =
                states.iter().filter(|s| regions[self.bin_of(s.0[0])] == region).map(|s| s.1[0]).collect();
            if u.len() >= 10 {
                if let Some(kurt) = self.blocks.last_mut().expect("a block exists").add_velocities(k, &u) {
                    self.kurtosis[k].push(kurt);
                }
            }
        }
        // Height profiles.
        let block = self.blocks.last_mut().expect("a block exists");
        for (p, v) in states {
            let b = ((p[1] - self.floor) / HEIGHT_BIN).floor();
            if b >= 0.0 && (b as usize) < HEIGHT_BINS {
                block.height_count[b as usize] += 1.0;
                block.height_v2[b as usize] += 0.5 * (v[0] * v[0] + v[1] * v[1]);
            }
        }
        // Samples are far enough apart that the previous strip is an uncorrelated reference.
        self.accumulate_gr(states, &regions);
        self.wall_hits.push((time, hits));
        self.spacetime.push(n_tilde.iter().map(|&v| v as f32).collect());
    }

    /// Pair distances in the strip near the base, per region, against a reference with the same (strongly
    /// height-dependent) density but no correlations: pairs between this sample's strip and the previous one's.
    /// g(r) = [pairs(r) / (n(n−1)/2)] / [cross pairs(r) / (n n′)].
    fn accumulate_gr(&mut self, states: &[([f64; 2], [f64; 2])], regions: &[Region]) {
        let dr = GR_MAX / GR_BINS as f64;
        let mut strip: Vec<[f64; 2]> = states.iter().map(|s| s.0).filter(|p| p[1] - self.floor < GR_STRIP).collect();
        strip.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let before = std::mem::replace(&mut self.gr_previous, strip.clone());
        if self.blocks.is_empty() {
            self.blocks.push(Histograms::new(0.0));
        }
        let block_index = self.blocks.len() - 1;
        for (k, region) in [Region::Dense, Region::Dilute].into_iter().enumerate() {
            // Both sets selected with the current region map.
            let members: Vec<[f64; 2]> =
                strip.iter().copied().filter(|p| regions[self.bin_of(p[0])] == region).collect();
            let previous: Vec<[f64; 2]> =
                before.iter().copied().filter(|p| regions[self.bin_of(p[0])] == region).collect();
            let n = members.len() as f64;
            let columns = regions.iter().filter(|r| **r == region).count() as f64;
            self.blocks[block_index].strip_count[k] += n;
            self.blocks[block_index].strip_area[k] += columns * (self.width / self.bins as f64) * GR_STRIP;
            if members.len() >= 2 && !previous.is_empty() {
                let pairs = 0.5 * n * (n - 1.0);
                for (a, p) in members.iter().enumerate() {
                    for q in &members[a + 1..] {
                        if q[0] - p[0] >= GR_MAX {
                            break;
                        }
                        let r = (q[0] - p[0]).hypot(q[1] - p[1]);
                        if r < GR_MAX {
                            self.blocks[block_index].gr_counts[k][(r / dr) as usize] += 1.0 / pairs;
                        }
                    }
                }
                let cross = n * previous.len() as f64;
                let start = |x: f64| previous.partition_point(|q| q[0] <= x - GR_MAX);
                for p in &members {
                    for q in &previous[start(p[0])..] {
                        if q[0] - p[0] >= GR_MAX {
                            break;
                        }
                        let r = (q[0] - p[0]).hypot(q[1] - p[1]);
                        if r < GR_MAX {
                            self.blocks[block_index].gr_norm[k][(r / dr) as usize] += 1.0 / cross;
                        }
                    }
                }
            }
        }
    }

    /// Averages from samples at or after `from` (time).
    pub fn report(&self, from: f64) -> BoxReport {
        let keep: Vec<usize> = (0..self.times.len()).filter(|&k| self.times[k] >= from).collect();
        let pick = |v: &[f64]| keep.iter().filter_map(|&k| v.get(k).copied()).collect::<Vec<f64>>();
        let finite = |v: Vec<f64>| {
            let f: Vec<f64> = v.into_iter().filter(|x| x.is_finite()).collect();
            (f.len() >= 2).then(|| block_average(&f))
        };
        let bw = self.width / self.bins as f64;
        let mut mean = vec![0.0; self.bins];
        let mut err = vec![0.0; self.bins];
        for j in 0..self.bins {
            let series: Vec<f64> = keep.iter().map(|&k| self.spacetime[k][j] as f64).collect();
            let e = block_average(&series);
            mean[j] = e.mean;
            err[j] = e.stderr;
        }
        let dr = GR_MAX / GR_BINS as f64;
        let du = 2.0 * VEL_RANGE / VEL_BINS as f64;
        let blocks: Vec<&Histograms> = self.blocks.iter().filter(|b| b.start >= from && b.samples > 0).collect();
        let curves =
            |f: &dyn Fn(&Histograms) -> Vec<f64>| over_blocks(&blocks.iter().map(|b| f(b)).collect::<Vec<_>>());
        let g = |k: usize| {
            curves(&|b: &Histograms| {
                b.gr_counts[k].iter().zip(&b.gr_norm[k]).map(|(c, n)| if *n > 0.0 { c / n } else { f64::NAN }).collect()
            })
        };
        let ((g_dense, g_dense_stderr), (g_dilute, g_dilute_stderr)) = (g(0), g(1));
        // First bin at or beyond contact, r ∈ [1, 1.2).
        let contact_bin = (1.0 / dr).round() as usize;
        let contact = |g: &[f64], e: &[f64]| Estimate {
            mean: g.get(contact_bin).copied().unwrap_or(f64::NAN),
            stderr: e.get(contact_bin).copied().unwrap_or(f64::NAN),
            tau_int: 0.5 * BLOCK as f64,
            samples: self.blocks.len(),
        };
        let f = |k: usize| {
            curves(&|b: &Histograms| {
                let total: f64 = b.velocity[k].iter().sum();
                b.velocity[k].iter().map(|c| if total > 0.0 { c / (total * du) } else { f64::NAN }).collect()
            })
        };
        let ((f_dense, f_dense_stderr), (f_dilute, f_dilute_stderr)) = (f(0), f(1));
        let width = self.width;
        let (density_profile, density_profile_stderr) = curves(&|b: &Histograms| {
            b.height_count.iter().map(|c| c / (b.samples as f64 * width * HEIGHT_BIN)).collect()
        });
        let (temperature_profile, temperature_profile_stderr) = curves(&|b: &Histograms| {
            b.height_count.iter().zip(&b.height_v2).map(|(c, e)| if *c > 0.0 { e / c } else { f64::NAN }).collect()
        });
        let flux = {
            let rates: Vec<f64> = keep
                .windows(2)
                .map(|w| {
                    let (a, b) = (self.wall_hits[w[0]], self.wall_hits[w[1]]);
                    (b.1 - a.1) as f64 / ((b.0 - a.0) * self.side_walls.len().max(1) as f64)
                })
                .collect();
            (!self.side_walls.is_empty() && rates.len() >= 2).then(|| block_average(&rates))
        };
        let (frequencies, power, dominant_frequency, dominant_x) = self.spectrum(&keep);
        let contact_dense = contact(&g_dense, &g_dense_stderr);
        let contact_dilute = contact(&g_dilute, &g_dilute_stderr);
        let flux_curve = |band: usize| {
            curves(&|b: &Histograms| {
                if b.flux[band].is_empty() {
                    vec![f64::NAN; self.bins]
                } else {
                    b.flux[band].iter().map(|f| f / b.samples as f64).collect()
                }
            })
        };
        let ((flux_low, flux_low_stderr), (flux_high, flux_high_stderr)) = (flux_curve(0), flux_curve(1));
        let strip_fraction = |k: usize| {
            let (count, area) = blocks.iter().fold((0.0, 0.0), |(c, a), b| (c + b.strip_count[k], a + b.strip_area[k]));
            if area > 0.0 { std::f64::consts::FRAC_PI_4 * count / area } else { f64::NAN }
        };
        let (welch_omega, welch_power, welch_stderr, welch_segments, welch_map) = self.welch(&keep);
        let with_region: Vec<f64> = pick(&self.regions).iter().map(|&r| f64::from(r >= 1.0)).collect();
        let profiles: Vec<&[f32]> = keep.iter().filter_map(|&k| self.spacetime.get(k).map(Vec::as_slice)).collect();
        let structure_factor =
            cosine_structure_factor(&profiles, self.per_width * self.width, self.width, STRUCTURE_Q_MAX);
        let low: Vec<(f64, f64)> = structure_factor
            .q
            .iter()
            .zip(structure_factor.s.iter().zip(&structure_factor.stderr))
            .filter(|(q, _)| **q <= STRUCTURE_Q_LOW)
            .map(|(_, (s, e))| (*s, *e))
            .collect();
        let structure_factor_low = (!low.is_empty()).then(|| Estimate {
            mean: low.iter().map(|l| l.0).sum::<f64>() / low.len() as f64,
            stderr: low.iter().map(|l| l.1 * l.1).sum::<f64>().sqrt() / low.len() as f64,
            tau_int: f64::NAN,
            samples: low.len(),
        });
        let series: Vec<[f64; 9]> = (0..self.times.len())
            .map(|k| {
                let at = |v: &[f64]| v.get(k).copied().unwrap_or(f64::NAN);
                [
                    self.times[k],
                    at(&self.order),
                    at(&self.regions),
                    at(&self.region_width),
                    at(&self.dense_level),
                    at(&self.dilute_level),
                    at(&self.interface),
                    at(&self.first_mode),
                    at(&self.horizontal_temperature),
                ]
            })
            .collect();
        BoxReport {
            summary: BoxSummary {
                samples: keep.len(),
                order_parameter: block_average(&pick(&self.order)),
                order_parameter_uniform: (2.0 * MODES as f64 / (self.per_width * self.width)).sqrt(),
                dense_level: finite(pick(&self.dense_level)),
                dilute_level: finite(pick(&self.dilute_level)),
                dense_fraction: block_average(&pick(&self.dense_fraction)),
                kurtosis_dense: (self.kurtosis[0].len() >= 2).then(|| block_average(&self.kurtosis[0])),
                kurtosis_dilute: (self.kurtosis[1].len() >= 2).then(|| block_average(&self.kurtosis[1])),
                g_contact_dense: contact_dense,
                g_contact_dilute: contact_dilute,
                side_wall_flux: flux,
                dominant_frequency,
                dominant_x,
                separated_fraction: block_average(&with_region),
                regions: block_average(&pick(&self.regions)),
                region_width: finite(pick(&self.region_width)),
                interface: finite(pick(&self.interface)),
                horizontal_temperature: block_average(&pick(&self.horizontal_temperature)),
                strip_area_fraction_dense: strip_fraction(0),
                strip_area_fraction_dilute: strip_fraction(1),
                structure_factor_low,
                ornstein_zernike: ornstein_zernike(&structure_factor, STRUCTURE_Q_FIT),
            },
            bin: bw,
            x: (0..self.bins).map(|j| (j as f64 + 0.5) * bw).collect(),
            scaled_density: mean,
            scaled_density_stderr: err,
            r: (0..GR_BINS).map(|b| (b as f64 + 0.5) * dr).collect(),
            g_dense,
            g_dense_stderr,
            g_dilute,
            g_dilute_stderr,
            u: (0..VEL_BINS).map(|b| -VEL_RANGE + (b as f64 + 0.5) * du).collect(),
            f_dense,
            f_dense_stderr,
            f_dilute,
            f_dilute_stderr,
            height: (0..HEIGHT_BINS).map(|b| (b as f64 + 0.5) * HEIGHT_BIN).collect(),
            density_profile,
            density_profile_stderr,
            temperature_profile,
            temperature_profile_stderr,
            frequencies,
            power,
            flux_low,
            flux_low_stderr,
            flux_high,
            flux_high_stderr,
            welch_omega,
            welch_power,
            welch_stderr,
            welch_segments,
            welch_map,
            series,
            structure_factor,
        }
    }

    /// Welch spectra of Ñ(x, t) per column over the kept samples ([`crate::stats::spectral::segment_length`] segments):
    /// the power summed over columns with its standard error over segments, and the first [`MAP_BINS`] bins per
    /// column.
    #[allow(clippy::type_complexity)]
    fn welch(&self, keep: &[usize]) -> (Vec<f64>, Vec<f64>, Vec<f64>, usize, Vec<Vec<f64>>) {
        let n = keep.len();
        if n < 20 {
            return (vec![], vec![], vec![], 0, vec![]);
        }
        let dt = (self.times[keep[n - 1]] - self.times[keep[0]]) / (n - 1) as f64;
        let l = crate::stats::spectral::segment_length(n);
        let mut omega = vec![];
        let mut totals: Vec<Vec<f64>> = vec![];
        let mut map: Vec<Vec<f64>> = vec![];
        for j in 0..self.bins {
            let series: Vec<f64> = keep.iter().map(|&k| self.spacetime[k][j] as f64).collect();
            let w = crate::stats::spectral::welch(&series, dt, l);
            if totals.is_empty() {
                totals = vec![vec![0.0; w.omega.len()]; w.segments.len()];
                map = vec![vec![0.0; self.bins]; w.omega.len().min(MAP_BINS)];
                omega = w.omega.clone();
            }
            for (t, seg) in totals.iter_mut().zip(&w.segments) {
                for (a, b) in t.iter_mut().zip(seg) {
                    *a += b;
                }
            }
            let mean = w.mean();
            for (row, m) in map.iter_mut().zip(&mean) {
                row[j] = *m;
            }
        }
        let (power, stderr): (Vec<f64>, Vec<f64>) = (0..omega.len())
            .map(|k| {
                let e = crate::stats::independent(&totals.iter().map(|t| t[k]).collect::<Vec<_>>());
                (e.mean, e.stderr)
            })
            .unzip();
        (omega, power, stderr, totals.len(), map)
    }

    /// Power spectrum in time of Ñ at each column (mean removed), summed over columns; the dominant non-zero
    /// radian frequency, and the column where its power peaks.
    fn spectrum(&self, keep: &[usize]) -> (Vec<f64>, Vec<f64>, f64, f64) {
        let n = keep.len();
        if n < 8 {
            return (vec![], vec![], f64::NAN, f64::NAN);
        }
        let dt = (self.times[keep[n - 1]] - self.times[keep[0]]) / (n - 1) as f64;
        let fft = FftPlanner::<f64>::new().plan_fft_forward(n);
        let half = n / 2;
        let mut total = vec![0.0; half];
        let mut per_column = vec![vec![0.0; half]; self.bins];
        for (j, column) in per_column.iter_mut().enumerate() {
            let series: Vec<f64> = keep.iter().map(|&k| self.spacetime[k][j] as f64).collect();
            let m = series.iter().sum::<f64>() / n as f64;
            let mut buf: Vec<Complex<f64>> = series.iter().map(|v| Complex::new(v - m, 0.0)).collect();
            fft.process(&mut buf);
            for f in 1..half {
                let p = buf[f].norm_sqr() / n as f64;
                total[f] += p;
                column[f] = p;
            }
        }
        let best = (1..half).max_by(|&a, &b| total[a].total_cmp(&total[b])).unwrap_or(1);
        let column = (0..self.bins).max_by(|&a, &b| per_column[a][best].total_cmp(&per_column[b][best])).unwrap_or(0);
        let omega = |f: usize| std::f64::consts::TAU * f as f64 / (n as f64 * dt);
        ((0..half).map(omega).collect(), total, omega(best), (column as f64 + 0.5) * self.width / self.bins as f64)
    }

    /// The space–time record Ñ(x, t) as CSV, at most `rows` rows (evenly thinned).
    pub fn spacetime_csv(&self, rows: usize) -> String {
        let step = self.times.len().div_ceil(rows.max(1)).max(1);
        let mut s = String::from("time");
        for j in 0..self.bins {
            let _ = write!(s, ",x{:.1}", (j as f64 + 0.5) * self.width / self.bins as f64);
        }
        s.push('\n');
        for k in (0..self.times.len()).step_by(step) {
            let _ = write!(s, "{}", self.times[k]);
            for v in &self.spacetime[k] {
                let _ = write!(s, ",{v:.4}");
            }
            s.push('\n');
        }
        s
    }
}

/// The scalar results of the box observer: summary.json's `observables.box`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoxSummary {
    /// Samples after equilibration that the averages use.
    pub samples: usize,
    /// Order parameter of the cosine modes of Ñ(x).
    pub order_parameter: Estimate,
    /// √(6/N): its value for uniformly random columns.
    #[serde(deserialize_with = "nan_if_null")]
    pub order_parameter_uniform: f64,
    /// Mean Ñ of the dense columns.
    pub dense_level: Option<Estimate>,
    /// Mean Ñ of the dilute columns.
    pub dilute_level: Option<Estimate>,
    /// Fraction of columns that are dense.
    pub dense_fraction: Estimate,
    /// Kurtosis of u_x in the dense columns.
    pub kurtosis_dense: Option<Estimate>,
    /// Kurtosis of u_x in the dilute columns.
    pub kurtosis_dilute: Option<Estimate>,
    /// g at contact in the dense columns.
    pub g_contact_dense: Estimate,
    /// g at contact in the dilute columns.
    pub g_contact_dilute: Estimate,
    /// Collisions per unit time with each side wall.
    pub side_wall_flux: Option<Estimate>,
    /// Radian frequency of the largest power of Ñ(x, t).
    #[serde(deserialize_with = "nan_if_null")]
    pub dominant_frequency: f64,
    /// Column where that frequency's power peaks.
    #[serde(deserialize_with = "nan_if_null")]
    pub dominant_x: f64,
    /// Fraction of samples with at least one dense region (the module's definition).
    pub separated_fraction: Estimate,
    /// Dense regions per sample.
    pub regions: Estimate,
    /// Mean width (σ) of the dense regions, over samples that have one.
    pub region_width: Option<Estimate>,
    /// Interface position (σ) over samples that have one; its `tau_int` (in samples) is the autocorrelation time.
    pub interface: Option<Estimate>,
    /// ⟨v_x²⟩ over all discs.
    pub horizontal_temperature: Estimate,
    /// Area fraction of the g(r) strip (y < 4σ above the base) in the dense columns.
    #[serde(deserialize_with = "nan_if_null")]
    pub strip_area_fraction_dense: f64,
    /// The same in the dilute columns.
    #[serde(deserialize_with = "nan_if_null")]
    pub strip_area_fraction_dilute: f64,
    /// Mean S(q) of the column counts over the modes with q ≤ [`STRUCTURE_Q_LOW`] (1 for independent columns; it
    /// does not depend on W for a uniform bed and grows with W for a separated one); its error from the modes'.
    #[serde(default)]
    pub structure_factor_low: Option<Estimate>,
    /// The Ornstein–Zernike fit B + A/(1 + ξ²q²) of S(q) over q ≤ [`STRUCTURE_Q_FIT`]: the lateral correlation length
    /// ξ of the bed's density fluctuations.
    #[serde(default)]
    pub ornstein_zernike: Option<OrnsteinZernike>,
}

impl BoxReport {
    /// Profiles, distributions and spectra as CSV files (name, contents) beside summary.json.
    pub fn files(&self) -> Vec<(String, String)> {
        let table = |header: &str, cols: &[&[f64]]| {
            let mut s = format!("{header}\n");
            // Columns without data (no samples after `run.equilibrate`) are NaN, not missing.
            for k in 0..cols.iter().map(|c| c.len()).max().unwrap_or(0) {
                let row: Vec<String> = cols.iter().map(|c| c.get(k).copied().unwrap_or(f64::NAN).to_string()).collect();
                s.push_str(&row.join(","));
                s.push('\n');
            }
            s
        };
        vec![
            (
                "columns.csv".into(),
                table(COLUMNS_HEADER, &[&self.x, &self.scaled_density, &self.scaled_density_stderr]),
            ),
            (
                "pair_distribution.csv".into(),
                table(
                    PAIR_HEADER,
                    &[&self.r, &self.g_dense, &self.g_dense_stderr, &self.g_dilute, &self.g_dilute_stderr],
                ),
            ),
            (
                "velocity_distribution.csv".into(),
                table(
                    VELOCITY_HEADER,
                    &[&self.u, &self.f_dense, &self.f_dense_stderr, &self.f_dilute, &self.f_dilute_stderr],
                ),
            ),
            (
                "profiles.csv".into(),
                table(
                    PROFILES_HEADER,
                    &[
                        &self.height,
                        &self.density_profile,
                        &self.density_profile_stderr,
                        &self.temperature_profile,
                        &self.temperature_profile_stderr,
                    ],
                ),
            ),
            ("spectrum.csv".into(), table(SPECTRUM_HEADER, &[&self.frequencies, &self.power])),
            (
                "flux.csv".into(),
                table(
                    FLUX_HEADER,
                    &[&self.x, &self.flux_low, &self.flux_low_stderr, &self.flux_high, &self.flux_high_stderr],
                ),
            ),
            (
                "welch.csv".into(),
                table(
                    WELCH_HEADER,
                    &[
                        &self.welch_omega,
                        &self.welch_power,
                        &self.welch_stderr,
                        &vec![self.welch_segments as f64; self.welch_omega.len()],
                    ],
                ),
            ),
            ("welch_map.csv".into(), {
                let mut cols: Vec<Vec<f64>> =
                    vec![self.welch_omega.iter().take(self.welch_map.len()).copied().collect()];
                for j in 0..self.x.len() {
                    cols.push(self.welch_map.iter().map(|row| row.get(j).copied().unwrap_or(f64::NAN)).collect());
                }
                let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
                table(&map_header(&self.x), &refs)
            }),
            (
                "structure_factor.csv".into(),
                table(
                    STRUCTURE_HEADER,
                    &[&self.structure_factor.q, &self.structure_factor.s, &self.structure_factor.stderr],
                ),
            ),
            ("series.csv".into(), {
                let cols: Vec<Vec<f64>> = (0..9).map(|c| self.series.iter().map(|r| r[c]).collect()).collect();
                let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
                table(SERIES_HEADER, &refs)
            }),
        ]
    }

    /// Read a finished run's report back from its folder: the scalars from `summary.json` (through the typed
    /// summary) and the curves from the CSV files [`BoxReport::files`] wrote. Every number comes back bit for bit
    /// (the files hold shortest round-trip decimals).
    pub fn read(dir: &Path, summary: &BoxSummary) -> Result<BoxReport, String> {
        let columns = |name: &str, header: &str| -> Result<Vec<Vec<f64>>, String> {
            let path = dir.join(name);
            let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            let mut lines = text.lines();
            if lines.next() != Some(header) {
                return Err(format!("{}: expected the header {header}", path.display()));
            }
            let width = header.split(',').count();
            let mut cols = vec![vec![]; width];
            for line in lines {
                for (c, v) in cols.iter_mut().zip(line.split(',')) {
                    c.push(v.parse::<f64>().map_err(|e| format!("{}: {v}: {e}", path.display()))?);
                }
            }
            Ok(cols)
        };
        let mut c = columns("columns.csv", COLUMNS_HEADER)?.into_iter();
        let mut g = columns("pair_distribution.csv", PAIR_HEADER)?.into_iter();
        let mut f = columns("velocity_distribution.csv", VELOCITY_HEADER)?.into_iter();
        let mut p = columns("profiles.csv", PROFILES_HEADER)?.into_iter();
        let mut s = columns("spectrum.csv", SPECTRUM_HEADER)?.into_iter();
        let mut fl = columns("flux.csv", FLUX_HEADER)?.into_iter();
        let mut we = columns("welch.csv", WELCH_HEADER)?.into_iter();
        let series_cols = columns("series.csv", SERIES_HEADER)?;
        // Runs written before the structure factor was kept have no file for it.
        let mut sq = if dir.join("structure_factor.csv").exists() {
            columns("structure_factor.csv", STRUCTURE_HEADER)?.into_iter()
        } else {
            Vec::new().into_iter()
        };
        let next = |it: &mut std::vec::IntoIter<Vec<f64>>| it.next().unwrap_or_default();
        let x = next(&mut c);
        let map_cols = columns("welch_map.csv", &map_header(&x))?;
        let welch_map: Vec<Vec<f64>> =
            (0..map_cols[0].len()).map(|k| map_cols[1..].iter().map(|c| c[k]).collect()).collect();
        let series: Vec<[f64; 9]> =
            (0..series_cols[0].len()).map(|k| std::array::from_fn(|c| series_cols[c][k])).collect();
        let flux_x = next(&mut fl);
        debug_assert_eq!(flux_x.len(), x.len());
        let welch_omega = next(&mut we);
        let welch_power = next(&mut we);
        let welch_stderr = next(&mut we);
        let welch_segments = next(&mut we).first().map_or(0, |&m| m as usize);
        Ok(BoxReport {
            summary: *summary,
            // Bin centres are (j + ½) × bin.
            bin: x.first().map_or(f64::NAN, |x0| 2.0 * x0),
            x,
            scaled_density: next(&mut c),
            scaled_density_stderr: next(&mut c),
            r: next(&mut g),
            g_dense: next(&mut g),
            g_dense_stderr: next(&mut g),
            g_dilute: next(&mut g),
            g_dilute_stderr: next(&mut g),
            u: next(&mut f),
            f_dense: next(&mut f),
            f_dense_stderr: next(&mut f),
            f_dilute: next(&mut f),
            f_dilute_stderr: next(&mut f),
            height: next(&mut p),
            density_profile: next(&mut p),
            density_profile_stderr: next(&mut p),
            temperature_profile: next(&mut p),
            temperature_profile_stderr: next(&mut p),
            frequencies: next(&mut s),
            power: next(&mut s),
            flux_low: next(&mut fl),
            flux_low_stderr: next(&mut fl),
            flux_high: next(&mut fl),
            flux_high_stderr: next(&mut fl),
            welch_omega,
            welch_power,
            welch_stderr,
            welch_segments,
            welch_map,
            series,
            structure_factor: StructureFactor { q: next(&mut sq), s: next(&mut sq), stderr: next(&mut sq) },
        })
    }
}

const COLUMNS_HEADER: &str = "x,scaled_density,stderr";
const PAIR_HEADER: &str = "r,g_dense,g_dense_stderr,g_dilute,g_dilute_stderr";
const VELOCITY_HEADER: &str = "u,f_dense,f_dense_stderr,f_dilute,f_dilute_stderr";
const PROFILES_HEADER: &str = "height,density,density_stderr,temperature,temperature_stderr";
const SPECTRUM_HEADER: &str = "omega,power";

/// Header of `welch_map.csv`: the frequency, then one column per column centre x.
fn map_header(x: &[f64]) -> String {
    let mut h = String::from("omega");
    for x in x {
        let _ = write!(h, ",x{x}");
    }
    h
}
const FLUX_HEADER: &str = "x,flux_low,flux_low_stderr,flux_high,flux_high_stderr";
const WELCH_HEADER: &str = "omega,power,stderr,segments";
const STRUCTURE_HEADER: &str = "q,structure_factor,stderr";
const SERIES_HEADER: &str = "time,order_parameter,dense_regions,region_width,dense_level,dilute_level,interface,first_mode,horizontal_temperature";

/// `run.observables = ["box"]`: the vibrated-bed observer ([`BoxObserver`]) over the domain's width, with the
/// side walls (static flat walls facing ±x) for the wall flux.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxObservable {
    #[serde(skip)]
    live: Option<BoxObserver>,
    /// The report at the end (summary and files share it).
    #[serde(skip)]
    report: std::sync::OnceLock<BoxReport>,
}

impl BoxObservable {
    fn live(&self) -> &BoxObserver {
        self.live.as_ref().expect("the driver sets observers up before use")
    }

    fn report(&self, from: f64) -> &BoxReport {
        self.report.get_or_init(|| self.live().report(from))
    }
}

#[typetag::serde(name = "box")]
impl Observer for BoxObservable {
    fn setup(&mut self, sim: &dyn SimView) {
        let side = super::side_walls(sim.boundaries()).concat();
        self.live = Some(BoxObserver::new(sim.domain().length[0], sim.len(), 0.0, side));
    }

    fn sample(&mut self, sim: &dyn SimView) {
        self.report = std::sync::OnceLock::new();
        self.live.as_mut().expect("the driver sets observers up before use").sample(sim);
    }

    fn summarise(&self, from: f64, _sim: &dyn SimView) -> Vec<(String, serde_json::Value)> {
        let summary = self.report(from).summary;
        vec![("box".into(), serde_json::to_value(summary).expect("a summary serialises"))]
    }

    fn files(&self, from: f64) -> Vec<(String, String)> {
        let mut files = self.report(from).files();
        files.push(("spacetime.csv".into(), self.live().spacetime_csv(2000)));
        files
    }

    fn save_state(&self) -> Vec<u8> {
        save_postcard(&self.live)
    }

    fn load_state(&mut self, state: &[u8]) -> Result<(), String> {
        self.live = load_postcard(state)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let mut s = 12345u64;
        let mut sum = 0.0;
        let trials = 2000;
        for _ in 0..trials {
            let xs: Vec<f64> = (0..n)
                .map(|_| {
                    s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    (s >> 11) as f64 / (1u64 << 53) as f64 * w
                })
                .collect();
            sum += BoxObserver::order_of(&obs.scaled_columns(xs.into_iter())).powi(2);
        }
        let mean = sum / trials as f64;
        let expect = 2.0 * MODES as f64 / n as f64;
        // Each c_k² is ~χ²₁-distributed: relative error of the mean ≈ √(2/(3·2000)) ≈ 2 %.
        assert!((mean / expect - 1.0).abs() < 0.08, "{mean} vs {expect}");
    }
}

#[cfg(test)]
mod pair_tests {
    use super::*;

    #[test]
    fn ideal_gas_with_a_height_gradient_has_g_equal_to_one() {
        // Uncorrelated points with a barometric-like density in the strip, all in one "dense" region: g(r) = 1.
        let mut obs = BoxObserver::new(200.0, 400, 0.0, vec![]);
        let regions = vec![Region::Dense; obs.bins];
        let mut s = 99u64;
        let mut u = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..200 {
            let states: Vec<([f64; 2], [f64; 2])> =
                (0..400).map(|_| ([200.0 * u(), -(1.0 - u()).ln().min(3.99)], [0.0, 0.0])).collect();
            obs.accumulate_gr(&states, &regions);
        }
        let b = &obs.blocks[0];
        let g: Vec<f64> = b.gr_counts[0].iter().zip(&b.gr_norm[0]).map(|(c, n)| c / n).collect();
        // Bins between r = 1 and 4: each holds thousands of pairs; within 5 %.
        for (b, v) in g.iter().enumerate().skip(5).take(15) {
            assert!((v - 1.0).abs() < 0.05, "bin {b}: g = {v}");
        }
    }
}

#[cfg(test)]
mod velocity_tests {
    use super::*;

    #[test]
    fn gaussian_velocities_have_kurtosis_three_and_the_normal_density() {
        let mut h = Histograms::new(0.0);
        let mut s = 2024u64;
        let mut u = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64).max(1e-300)
        };
        let mut kurt = vec![];
        for _ in 0..100 {
            let v: Vec<f64> =
                (0..2000).map(|_| 3.0 * (-2.0 * u().ln()).sqrt() * (std::f64::consts::TAU * u()).cos()).collect();
            kurt.push(h.add_velocities(1, &v).unwrap());
        }
        let k = crate::stats::independent(&kurt);
        // Sampling error of the kurtosis of 2000 normals ≈ √(24/2000) ≈ 0.11 per sample, 0.011 for 100.
        assert!((k.mean - 3.0).abs() < 4.0 * k.stderr && k.stderr < 0.02, "kurtosis {} ± {}", k.mean, k.stderr);
        let du = 2.0 * VEL_RANGE / VEL_BINS as f64;
        let total: f64 = h.velocity[1].iter().sum();
        for b in 25..35 {
            let x = -VEL_RANGE + (b as f64 + 0.5) * du;
            let f = h.velocity[1][b] / (total * du);
            let normal = (-0.5 * x * x).exp() / (2.0 * std::f64::consts::PI).sqrt();
            assert!((f - normal).abs() < 0.02, "bin {b}: {f} vs {normal}");
        }
    }
}

#[cfg(test)]
mod read_back_tests {
    use super::*;

    #[test]
    fn a_report_read_back_from_its_files_equals_the_one_in_memory() {
        // A synthetic bed: columns filled with a dense left half and a dilute right half, drifting velocities.
        let mut obs = BoxObserver::new(100.0, 400, 0.0, vec![]);
        let mut s = 7u64;
        let mut u = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let regions = vec![Region::Dense; obs.bins];
        for k in 0..300 {
            let states: Vec<([f64; 2], [f64; 2])> = (0..400)
                .map(|i| {
                    let x = if i < 300 { 50.0 * u() } else { 50.0 + 50.0 * u() };
                    ([x, 3.0 * u()], [u() - 0.5, u() - 0.5])
                })
                .collect();
            obs.times.push(k as f64);
            let n_tilde = obs.scaled_columns(states.iter().map(|s| s.0[0]));
            obs.order.push(BoxObserver::order_of(&n_tilde));
            obs.spacetime.push(n_tilde.iter().map(|&v| v as f32).collect());
            obs.dense_level.push(n_tilde[..obs.bins / 2].iter().sum::<f64>() / (obs.bins / 2) as f64);
            obs.dilute_level.push(n_tilde[obs.bins / 2..].iter().sum::<f64>() / (obs.bins / 2) as f64);
            obs.dense_fraction.push(0.5);
            obs.wall_hits.push((k as f64, 3 * k));
            obs.side_walls = vec![0];
            obs.accumulate_gr(&states, &regions);
            let u: Vec<f64> = states.iter().map(|s| s.1[0]).collect();
            let block = obs.blocks.last_mut().expect("accumulate_gr opens a block");
            block.samples += 1;
            for k in 0..2 {
                if let Some(kurt) = block.add_velocities(k, &u) {
                    obs.kurtosis[k].push(kurt);
                }
            }
        }
        let report = obs.report(0.0);
        // Every kind of curve has data.
        for curve in [&report.scaled_density, &report.g_dense, &report.f_dense, &report.density_profile, &report.power]
        {
            assert!(curve.iter().filter(|v| v.is_finite()).count() > 3, "{curve:?}");
        }
        assert!(report.summary.side_wall_flux.is_some() && report.summary.order_parameter.mean > 0.1);
        let dir = std::env::temp_dir().join(format!("granular-bed-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for (name, text) in report.files() {
            std::fs::write(dir.join(name), text).unwrap();
        }
        // Through JSON, as summary.json holds it.
        let json = serde_json::to_string(&report.summary).unwrap();
        let summary: BoxSummary = serde_json::from_str(&json).unwrap();
        let back = BoxReport::read(&dir, &summary).unwrap();
        assert_eq!(back.files(), report.files());
        assert_eq!(serde_json::to_string(&back.summary).unwrap(), json);
        assert_eq!(back.bin.to_bits(), report.bin.to_bits());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
