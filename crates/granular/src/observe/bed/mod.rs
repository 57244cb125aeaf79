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

use super::{Observer, ReadError, SummaryEntry, load_postcard, save_postcard};
use crate::engine::SimView;
use crate::stats::structure::{OrnsteinZernike, StructureFactor, cosine_structure_factor, ornstein_zernike};
use crate::stats::{Estimate, block_average, nan_if_null};
use crate::types::math::{DIM, UP, Vector, dot, norm, spin_squared, sub};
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
/// Width of a g(r) bin.
const GR_BIN: f64 = GR_MAX / GR_BINS as f64;
const VEL_BINS: usize = 60;
const VEL_RANGE: f64 = 6.0;
/// Width of an f(u) bin.
const VEL_BIN: f64 = 2.0 * VEL_RANGE / VEL_BINS as f64;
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
#[serde(from = "SavedObserver", into = "SavedObserver")]
pub struct BoxObserver {
    width: f64,
    /// Discs per unit width N.
    per_width: f64,
    floor: f64,
    bins: usize,
    side_walls: Vec<usize>,
    /// Every sample's scalars.
    samples: Vec<BedSample>,
    spacetime: Vec<Vec<f32>>,
    kurtosis: [Vec<f64>; 2],
    /// Histograms, one set per block of [`BLOCK`] samples: their spread gives the error bars.
    blocks: Vec<Histograms>,
    /// The strip at the previous g(r) sample, sorted by x: the uncorrelated reference.
    gr_previous: Vec<Vector>,
    wall_hits: Vec<(f64, u64)>,
    /// Spheres: the period of a periodic depth (y), across which g(r) takes the nearest image; `None` for discs
    /// and between plates. Not saved: set up from the domain before a checkpoint's state is loaded.
    depth_period: Option<f64>,
}

/// One sample's scalars: its row of `series.csv` and the fraction of columns that are dense.
#[derive(Clone, Copy, Debug, PartialEq)]
struct BedSample {
    row: SeriesRow,
    dense_fraction: f64,
}

/// The box observer as checkpoints hold it: one series per scalar, in the field order every version has written
/// (postcard is positional), so a checkpoint of an earlier version resumes.
#[derive(serde::Serialize, serde::Deserialize)]
struct SavedObserver {
    width: f64,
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
    regions: Vec<f64>,
    region_width: Vec<f64>,
    interface: Vec<f64>,
    first_mode: Vec<f64>,
    horizontal_temperature: Vec<f64>,
    blocks: Vec<Histograms>,
    gr_previous: Vec<Vector>,
    wall_hits: Vec<(f64, u64)>,
}

impl From<SavedObserver> for BoxObserver {
    fn from(s: SavedObserver) -> BoxObserver {
        let at = |v: &[f64], k: usize| v.get(k).copied().unwrap_or(f64::NAN);
        let samples = (0..s.times.len())
            .map(|k| BedSample {
                row: SeriesRow {
                    time: s.times[k],
                    order_parameter: at(&s.order, k),
                    dense_regions: at(&s.regions, k),
                    region_width: at(&s.region_width, k),
                    dense_level: at(&s.dense_level, k),
                    dilute_level: at(&s.dilute_level, k),
                    interface: at(&s.interface, k),
                    first_mode: at(&s.first_mode, k),
                    horizontal_temperature: at(&s.horizontal_temperature, k),
                },
                dense_fraction: at(&s.dense_fraction, k),
            })
            .collect();
        BoxObserver {
            width: s.width,
            per_width: s.per_width,
            floor: s.floor,
            bins: s.bins,
            side_walls: s.side_walls,
            samples,
            spacetime: s.spacetime,
            kurtosis: s.kurtosis,
            blocks: s.blocks,
            gr_previous: s.gr_previous,
            wall_hits: s.wall_hits,
            depth_period: None,
        }
    }
}

impl From<BoxObserver> for SavedObserver {
    fn from(o: BoxObserver) -> SavedObserver {
        let series = |f: fn(&BedSample) -> f64| o.samples.iter().map(f).collect::<Vec<f64>>();
        SavedObserver {
            times: series(|s| s.row.time),
            order: series(|s| s.row.order_parameter),
            dense_level: series(|s| s.row.dense_level),
            dilute_level: series(|s| s.row.dilute_level),
            dense_fraction: series(|s| s.dense_fraction),
            regions: series(|s| s.row.dense_regions),
            region_width: series(|s| s.row.region_width),
            interface: series(|s| s.row.interface),
            first_mode: series(|s| s.row.first_mode),
            horizontal_temperature: series(|s| s.row.horizontal_temperature),
            width: o.width,
            per_width: o.per_width,
            floor: o.floor,
            bins: o.bins,
            side_walls: o.side_walls,
            spacetime: o.spacetime,
            kurtosis: o.kurtosis,
            blocks: o.blocks,
            gr_previous: o.gr_previous,
            wall_hits: o.wall_hits,
        }
    }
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
    /// Σ v_x² per height bin, and for spheres after it Σ v_z² (the vertical component; for discs the vertical one
    /// is 2 Σ|v|²/2 − Σ v_x², exact to rounding). Not in the positional record (checkpoints append it after the
    /// observer, so earlier ones still load); empty in a block resumed from such an earlier checkpoint, which is
    /// then left out (a sphere's block from a checkpoint that has only the first half leaves its T_yy out).
    #[serde(skip)]
    height_vx2: Vec<f64>,
    /// Rough discs: Σ I ω² per height bin (empty for smooth discs).
    #[serde(default)]
    height_spin: Vec<f64>,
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
            height_vx2: vec![0.0; HEIGHT_BINS * (DIM - 1)],
            height_spin: vec![],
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

mod regions;
// Before `report`, which uses its `csv_row!`.
#[macro_use]
mod tables;
mod report;
mod spectra;

pub use report::{BoxReport, BoxSummary, SeriesRow};
pub use tables::{
    ColumnTable, ComponentProfileTable, FluxTable, PairTable, ProfileTable, SpectrumTable, SpinProfileTable,
    VelocityTable, WelchTable,
};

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
            samples: vec![],
            spacetime: vec![],
            kurtosis: [vec![], vec![]],
            blocks: vec![],
            gr_previous: vec![],
            wall_hits: vec![],
            depth_period: None,
        }
    }

    /// g(r) of spheres across a periodic depth of `period`: pairs at their nearest image in y.
    pub fn with_periodic_depth(mut self, period: Option<f64>) -> Self {
        self.depth_period = period;
        self
    }

    /// The pair's separation: along a periodic depth the nearest image (spheres), else the plain difference.
    fn separation(&self, p: Vector, q: Vector) -> f64 {
        let mut d = sub(q, p);
        if let Some(period) = self.depth_period {
            for c in &mut d[1..UP] {
                *c -= period * (*c / period).round();
            }
        }
        norm(d)
    }

    /// The column bin of a grain at `x` (clamped to the box).
    pub fn bin_of(&self, x: f64) -> usize {
        ((x / self.width * self.bins as f64).floor().max(0.0) as usize).min(self.bins - 1)
    }

    /// Record the current state.
    pub fn sample(&mut self, sim: &dyn SimView) {
        let states: Vec<(Vector, Vector)> = (0..sim.len()).map(|i| sim.state_of(i)).map(|d| (d.pos, d.vel)).collect();
        let hits: u64 = self.side_walls.iter().map(|&b| sim.counters().boundary_hits[b]).sum();
        self.record(sim.time(), &states, hits);
        if sim.is_rough() {
            let block = self.blocks.last_mut().expect("a block exists");
            block.height_spin.resize(HEIGHT_BINS, 0.0);
            for (i, (p, _)) in states.iter().enumerate() {
                let b = ((p[UP] - self.floor) / HEIGHT_BIN).floor();
                if b >= 0.0 && (b as usize) < HEIGHT_BINS {
                    block.height_spin[b as usize] +=
                        sim.moment_of_inertia(i) * spin_squared(sim.angular_velocity(i)) / super::ROTATIONS;
                }
            }
        }
    }

    /// Record one sample given directly: the time, every disc's (position, velocity), and the side walls'
    /// running total of impacts.
    pub fn record(&mut self, time: f64, states: &[(Vector, Vector)], hits: u64) {
        let n_tilde = self.scaled_columns(states.iter().map(|s| s.0[0]));
        let regions = self.regions(&n_tilde);
        let level = |r: Region| {
            let v: Vec<f64> = n_tilde.iter().zip(&regions).filter(|(_, g)| **g == r).map(|(x, _)| *x).collect();
            if v.is_empty() { f64::NAN } else { v.iter().sum::<f64>() / v.len() as f64 }
        };
        let dense = Self::dense_regions(&n_tilde);
        let bw = self.width / self.bins as f64;
        self.samples.push(BedSample {
            row: SeriesRow {
                time,
                order_parameter: Self::order_of(&n_tilde),
                dense_regions: dense.len() as f64,
                region_width: if dense.is_empty() {
                    f64::NAN
                } else {
                    dense.iter().map(|(a, b)| (b + 1 - a) as f64 * bw).sum::<f64>() / dense.len() as f64
                },
                dense_level: level(Region::Dense),
                dilute_level: level(Region::Dilute),
                interface: Self::interface_of(&dense, self.bins, bw),
                first_mode: Self::first_mode(&n_tilde),
                horizontal_temperature: states.iter().map(|s| s.1[0] * s.1[0]).sum::<f64>()
                    / states.len().max(1) as f64,
            },
            dense_fraction: regions.iter().filter(|r| **r == Region::Dense).count() as f64 / self.bins as f64,
        });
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
            let band = usize::from(p[UP] - self.floor >= FLUX_SPLIT);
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
            let b = ((p[UP] - self.floor) / HEIGHT_BIN).floor();
            if b >= 0.0 && (b as usize) < HEIGHT_BINS {
                block.height_count[b as usize] += 1.0;
                // The temperature |v|²/d (an exact halving for discs).
                block.height_v2[b as usize] += dot(*v, *v) / DIM as f64;
                if let Some(e) = block.height_vx2.get_mut(b as usize) {
                    *e += v[0] * v[0];
                }
                if DIM == 3
                    && let Some(e) = block.height_vx2.get_mut(HEIGHT_BINS + b as usize)
                {
                    *e += v[UP] * v[UP];
                }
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
    fn accumulate_gr(&mut self, states: &[(Vector, Vector)], regions: &[Region]) {
        let dr = GR_MAX / GR_BINS as f64;
        let mut strip: Vec<Vector> = states.iter().map(|s| s.0).filter(|p| p[UP] - self.floor < GR_STRIP).collect();
        strip.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let before = std::mem::replace(&mut self.gr_previous, strip.clone());
        if self.blocks.is_empty() {
            self.blocks.push(Histograms::new(0.0));
        }
        let block_index = self.blocks.len() - 1;
        for (k, region) in [Region::Dense, Region::Dilute].into_iter().enumerate() {
            // Both sets selected with the current region map.
            let members: Vec<Vector> = strip.iter().copied().filter(|p| regions[self.bin_of(p[0])] == region).collect();
            let previous: Vec<Vector> =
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
                        let r = self.separation(*p, *q);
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
                        let r = self.separation(*p, *q);
                        if r < GR_MAX {
                            self.blocks[block_index].gr_norm[k][(r / dr) as usize] += 1.0 / cross;
                        }
                    }
                }
            }
        }
    }
}

/// `run.observables = ["box"]`: the vibrated-bed observer ([`BoxObserver`]) over the domain's width, with the
/// side walls (static flat walls facing ±x) for the wall flux.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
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
        let domain = sim.domain();
        let depth = (DIM == 3 && domain.periodic[1]).then(|| domain.length[1]);
        self.live = Some(BoxObserver::new(domain.length[0], sim.len(), 0.0, side).with_periodic_depth(depth));
    }

    fn sample(&mut self, sim: &dyn SimView) {
        self.report = std::sync::OnceLock::new();
        self.live.as_mut().expect("the driver sets observers up before use").sample(sim);
    }

    fn summarise(&self, from: f64, sim: &dyn SimView) -> Vec<(String, serde_json::Value)> {
        #[cfg_attr(not(feature = "dim3"), allow(unused_mut))]
        let mut summary = self.report(from).summary;
        // Spheres: the strip near the base spans the depth, and a sphere fills π/6 of its σ³ (the report counts a
        // disc's π/4 of σ² per unit area).
        #[cfg(feature = "dim3")]
        {
            let per_volume = (1.0 / 6.0) / (1.0 / 4.0) / sim.domain().length[1];
            summary.strip_area_fraction_dense *= per_volume;
            summary.strip_area_fraction_dilute *= per_volume;
        }
        #[cfg(not(feature = "dim3"))]
        let _ = sim;
        vec![summary.entry()]
    }

    fn files(&self, from: f64) -> Vec<(String, String)> {
        let mut files = self.report(from).files();
        files.push(("spacetime.csv".into(), self.live().spacetime_csv(2000)));
        files
    }

    fn save_state(&self) -> Vec<u8> {
        // The positional observer, then each block's Σ v_x² (appended: a checkpoint that ends after the
        // observer is an earlier version's, and loads with those sums empty).
        let mut state = save_postcard(&self.live);
        let components: Vec<&Vec<f64>> =
            self.live.iter().flat_map(|o| o.blocks.iter().map(|b| &b.height_vx2)).collect();
        state.extend(save_postcard(&components));
        state
    }

    fn load_state(&mut self, state: &[u8]) -> Result<(), ReadError> {
        let (live, rest): (Option<BoxObserver>, &[u8]) =
            postcard::take_from_bytes(state).map_err(|e| ReadError::State(e.to_string()))?;
        let depth = self.live.as_ref().and_then(|o| o.depth_period);
        self.live = live.map(|o| o.with_periodic_depth(depth));
        if !rest.is_empty() {
            let components: Vec<Vec<f64>> = load_postcard(rest)?;
            for (block, sums) in self.live.iter_mut().flat_map(|o| o.blocks.iter_mut()).zip(components) {
                block.height_vx2 = sums;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod pair_tests {
    use super::*;
    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn ideal_gas_with_a_height_gradient_has_g_equal_to_one() {
        // Uncorrelated points with a barometric-like density in the strip, all in one "dense" region: g(r) = 1.
        let mut obs = BoxObserver::new(200.0, 400, 0.0, vec![]);
        let regions = vec![Region::Dense; obs.bins];
        let mut s = SimRng::seed_from_u64(99);
        let mut u = || s.random::<f64>();
        for _ in 0..200 {
            let states: Vec<(Vector, Vector)> =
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
    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn gaussian_velocities_have_kurtosis_three_and_the_normal_density() {
        let mut h = Histograms::new(0.0);
        let mut s = SimRng::seed_from_u64(2024);
        let mut u = || s.random::<f64>().max(1e-300);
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
