//! `run.observables = ["lateral_pressure"]`: the column's integrated lateral pressure P = ∫ p_xx dy, measured
//! exactly as the side walls' x-impulse per unit time (kinetic and collisional parts together: every momentum
//! that crosses the column reaches a wall), with its block-averaged standard error; beside it the kinetic part
//! Σ m v_x² / (W − σ) from the sampled velocities, the walls' own rates, and the discs' mean height.
//!
//! By the virial theorem in x for discs between two flat walls a distance W apart, P (W − σ) = Σ m v_x² +
//! Σ_pairs x_ij Δp_x / t, so the collisional part is P less the kinetic one. The mechanical argument for
//! separation (Argentina, Clerc & Soto, PRL 89, 044301, 2002) is the sign of dP/dN at fixed drive.

use super::{Observer, ReadError, SummaryEntry, load_postcard, save_postcard, side_walls};
use crate::engine::SimView;
use crate::stats::{Estimate, block_average};
use crate::types::DiscState;
use crate::types::math::UP;
use serde::{Deserialize, Serialize};

/// One sample: the time, the side walls' cumulative x-impulse (magnitudes, left and right), Σ m v_x² and
/// Σ m (y − r).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LateralSample {
    /// Simulated time.
    pub time: f64,
    /// Cumulative x-impulse the walls facing +x and −x gave the discs, each as a positive number.
    pub impulse: [f64; 2],
    /// Σ m v_x² over the discs.
    pub kinetic_xx: f64,
    /// Σ m (y − r) over the discs: their height above contact with a floor at y = 0, weighted by mass.
    pub height_moment: f64,
}

/// What `summary.json`'s `lateral_pressure` entry holds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LateralSummary {
    /// P: the mean of the two walls' x-impulse per unit time, over the sampling intervals after equilibration.
    pub pressure: Estimate,
    /// The wall facing +x (left) and the wall facing −x (right), each on its own.
    pub per_wall: [Estimate; 2],
    /// The kinetic part Σ m v_x² / (W − σ).
    pub kinetic: Estimate,
    /// g Σ m (y − r) / (W − σ): equal to P in an elastic bed in equilibrium (hydrostatic balance with p_xx = p_yy).
    pub weight_moment: Estimate,
    /// Number of side walls found (0: no pressure).
    pub walls: usize,
}

impl SummaryEntry for LateralSummary {
    const KEY: &'static str = "lateral_pressure";
}

/// The lateral-pressure observer.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralPressure {
    #[serde(skip)]
    samples: Vec<LateralSample>,
    /// Side walls facing +x and −x (boundary indices), found at setup.
    #[serde(skip)]
    walls: [Vec<usize>; 2],
    /// Distance between the walls' contact planes, W − σ for unit discs (the domain's width less a diameter).
    #[serde(skip)]
    span: f64,
    #[serde(skip)]
    gravity: f64,
}

impl LateralPressure {
    /// The summary over the samples at or after `from` (NaN estimates when there are too few).
    pub fn summary(&self, from: f64) -> LateralSummary {
        let kept: Vec<&LateralSample> = self.samples.iter().filter(|s| s.time >= from).collect();
        let rate = |side: usize| -> Vec<f64> {
            kept.windows(2)
                .filter(|w| w[1].time > w[0].time)
                .map(|w| (w[1].impulse[side] - w[0].impulse[side]) / (w[1].time - w[0].time))
                .collect()
        };
        let (left, right) = (rate(0), rate(1));
        let both: Vec<f64> = left.iter().zip(&right).map(|(a, b)| 0.5 * (a + b)).collect();
        let per = |v: Vec<f64>| block_average(&v);
        LateralSummary {
            pressure: per(both),
            per_wall: [per(left), per(right)],
            kinetic: per(kept.iter().map(|s| s.kinetic_xx / self.span).collect()),
            weight_moment: per(kept.iter().map(|s| self.gravity * s.height_moment / self.span).collect()),
            walls: self.walls[0].len() + self.walls[1].len(),
        }
    }
}

#[typetag::serde(name = "lateral_pressure")]
impl Observer for LateralPressure {
    fn setup(&mut self, sim: &dyn SimView) {
        self.walls = side_walls(sim.boundaries());
        let d = sim.domain();
        let diameter = (0..sim.len()).map(|i| 2.0 * sim.radius_mass(i).0).fold(0.0, f64::max);
        self.span = d.length[0] - diameter;
        self.gravity = -d.gravity[UP];
    }

    fn sample(&mut self, sim: &dyn SimView) {
        let imp = &sim.counters().boundary_impulse;
        let side = |k: usize| self.walls[k].iter().map(|&b| imp[b][0].abs()).sum::<f64>();
        let (mut kinetic_xx, mut height_moment) = (0.0, 0.0);
        for i in 0..sim.len() {
            let DiscState { pos, vel, .. } = sim.state_of(i);
            let (r, m) = sim.radius_mass(i);
            kinetic_xx += m * vel[0] * vel[0];
            height_moment += m * (pos[UP] - r);
        }
        self.samples.push(LateralSample { time: sim.time(), impulse: [side(0), side(1)], kinetic_xx, height_moment });
    }

    fn summarise(&self, from: f64, _sim: &dyn SimView) -> Vec<(String, serde_json::Value)> {
        vec![self.summary(from).entry()]
    }

    fn save_state(&self) -> Vec<u8> {
        save_postcard(&self.samples)
    }

    fn load_state(&mut self, state: &[u8]) -> Result<(), ReadError> {
        self.samples = load_postcard(state)?;
        Ok(())
    }
}
