//! Observers: plug-ins that record the simulation at sampling times and report with error bars (a scene without
//! sampling pays nothing, and no observer is called per event).
//!
//! An [`Observer`] is registered with `#[typetag::serde(name = "…")]` and chosen in a scene by name
//! (`run.observables = ["box"]`) or as a table with its keys (`run.observables = [{ type = "…", … }]`). The run
//! driver calls [`Observer::setup`] once, [`Observer::sample`] at every sample, and at the end writes what
//! [`Observer::summarise`] returns into `summary.json`'s `observables` and what [`Observer::files`] returns beside
//! it. The whole-system scalars (temperature, Sonine a₂, Z, cooling and collision rates) are recorded by
//! [`Scalars`] in every run, beside the observers.
use crate::types::ReadError;
use crate::types::math::{DIM, dot, spin_squared};

pub mod bed;
pub mod flow;
pub mod lateral;
pub mod pair;
mod scalars;
pub mod spin;
pub mod wall_clock;

use crate::engine::SimView;
pub use scalars::{ScalarReport, Scalars};
// The analysis floor's modules under their earlier paths (`observe::stats`, `observe::spectral`,
// `observe::theory`), which scripts and plug-ins outside the crate use.

/// Something that records the simulation at sampling times and reports what it found.
#[typetag::serde(tag = "type")]
pub trait Observer: dyn_clone::DynClone + std::fmt::Debug + Send + Sync {
    /// Check the observer's keys; `key` is where it sits in the scene (`run.observables[k]`).
    fn validate(&self, _key: &str) -> Result<(), crate::types::ConfigError> {
        Ok(())
    }

    /// Called once, before the first sample, with the simulation as built.
    fn setup(&mut self, _sim: &dyn SimView) {}

    /// Record the current state.
    fn sample(&mut self, sim: &dyn SimView);

    /// Results over the samples taken at or after time `from`, as `(key, value)` entries of `summary.json`'s
    /// `observables` table.
    fn summarise(&self, from: f64, sim: &dyn SimView) -> Vec<(String, serde_json::Value)>;

    /// Files (name, contents) written beside `summary.json` when the run ends.
    fn files(&self, _from: f64) -> Vec<(String, String)> {
        vec![]
    }

    /// The recorded state, for checkpoints (configuration comes back from the scene).
    fn save_state(&self) -> Vec<u8>;

    /// Restore what [`Observer::save_state`] returned.
    fn load_state(&mut self, state: &[u8]) -> Result<(), ReadError>;
}

dyn_clone::clone_trait_object!(Observer);

/// The side walls among `boundaries`, as each declares itself ([`crate::boundary::Boundary::side`]): the left
/// ones (index 0) and the right ones (index 1).
pub fn side_walls(boundaries: &[Box<dyn crate::boundary::Boundary>]) -> [Vec<usize>; 2] {
    use crate::boundary::BoxSide;
    let on = |side: BoxSide| -> Vec<usize> {
        (0..boundaries.len()).filter(|&b| boundaries[b].side() == Some(side)).collect()
    };
    [on(BoxSide::Left), on(BoxSide::Right)]
}

/// An observer's typed entry in summary.json's `observables`, and the key it is written under (the observer's
/// registered name): `Summary::entry::<BoxSummary>()` reads it back without naming the key.
pub trait SummaryEntry: serde::Serialize + serde::de::DeserializeOwned {
    /// The key in `observables`.
    const KEY: &'static str;

    /// The `(key, value)` pair an observer's `summarise` returns.
    fn entry(&self) -> (String, serde_json::Value) {
        (Self::KEY.into(), serde_json::to_value(self).expect("a summary serialises"))
    }
}

/// Save an observer's state with postcard (the checkpoint format).
pub fn save_postcard<T: serde::Serialize>(state: &T) -> Vec<u8> {
    postcard::to_stdvec(state).expect("observer state serialises")
}

/// Restore an observer's state saved with [`save_postcard`].
pub fn load_postcard<T: serde::de::DeserializeOwned>(state: &[u8]) -> Result<T, ReadError> {
    postcard::from_bytes(state).map_err(|e| ReadError::State(e.to_string()))
}

/// One sample of the whole-system state.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sample {
    /// Simulated time.
    pub time: f64,
    /// Σ m v² / (2N): mean square velocity per component (kinetic energy per disc).
    pub temperature: f64,
    /// Σ ½ m v².
    pub kinetic_energy: f64,
    /// Σ m g·(−y) relative to y = 0 (zero without gravity).
    pub potential_energy: f64,
    /// Sonine coefficient a₂ = d/(d + 2) ⟨v⁴⟩/⟨v²⟩² − 1: ⟨v⁴⟩ / (2⟨v²⟩²) − 1 for discs, 3⟨v⁴⟩ / (5⟨v²⟩²) − 1 for
    /// spheres.
    pub sonine_a2: f64,
    /// Cumulative pair collisions.
    pub pair_collisions: u64,
    /// Cumulative collision virial Σ rᵢⱼ·Δpᵢ.
    pub virial: f64,
    /// Cumulative kinetic energy lost in pair collisions.
    pub dissipated: f64,
    /// Cumulative kinetic energy given by all boundaries.
    pub boundary_energy: f64,
    /// Rough discs: rotational temperature Σ I ω² / N (one rotational degree of freedom per disc; a sphere's
    /// three: Σ I ω² / 3N); NaN for smooth discs, which have none.
    pub rotational_temperature: f64,
}

/// (d + 2)/d, ⟨v⁴⟩/⟨v²⟩² of a Maxwellian: 2 for discs, 5/3 for spheres.
const SONINE: f64 = if DIM == 2 { 2.0 } else { 5.0 / 3.0 };

/// Rotational degrees of freedom: a disc's 1, a sphere's 3 (T_rot = I⟨ω²⟩/3).
pub const ROTATIONS: f64 = if DIM == 2 { 1.0 } else { 3.0 };

/// Measure the current state.
pub fn sample(sim: &dyn SimView) -> Sample {
    let n = sim.len().max(1) as f64;
    let (mut twice_ke, mut v2, mut v4) = (0.0, 0.0, 0.0);
    for i in 0..sim.len() {
        let v = sim.state_of(i).vel;
        let (_, m) = sim.radius_mass(i);
        let s = dot(v, v);
        twice_ke += m * s;
        v2 += s;
        v4 += s * s;
    }
    let c = sim.counters();
    let (v2, v4) = (v2 / n, v4 / n);
    Sample {
        time: sim.time(),
        temperature: twice_ke / (DIM as f64 * n),
        kinetic_energy: 0.5 * twice_ke,
        potential_energy: sim.potential_energy(),
        // a₂ = d/(d + 2) ⟨v⁴⟩/⟨v²⟩² − 1: 2D's v4/(2 v2²) − 1, 3D's 3 v4/(5 v2²) − 1.
        sonine_a2: if v2 > 0.0 { v4 / (SONINE * v2 * v2) - 1.0 } else { f64::NAN },
        pair_collisions: c.pair,
        virial: c.virial,
        dissipated: c.dissipated,
        boundary_energy: c.boundary_energy.iter().fold(0.0, |a, b| a + b),
        rotational_temperature: if sim.is_rough() {
            (0..sim.len()).map(|i| sim.moment_of_inertia(i) * spin_squared(sim.angular_velocity(i))).sum::<f64>()
                / (ROTATIONS * n)
        } else {
            f64::NAN
        },
    }
}

/// Compressibility factor Z = PA/(NT) from the collision virial between consecutive samples,
/// Z = 1 + Σ rᵢⱼ·Δpᵢ / (d N T Δt) (d = 2 for discs, 3 for spheres), one value per interval.
pub fn compressibility_series(samples: &[Sample], n: usize) -> Vec<f64> {
    compressibility_series_in(samples, n, DIM)
}

/// [`compressibility_series`] in `dimensions` (a study that reads a run of the other library's samples.csv).
pub fn compressibility_series_in(samples: &[Sample], n: usize, dimensions: usize) -> Vec<f64> {
    samples
        .windows(2)
        .filter(|w| w[1].time > w[0].time)
        .map(|w| {
            let t = 0.5 * (w[0].temperature + w[1].temperature);
            1.0 + (w[1].virial - w[0].virial) / (dimensions as f64 * n as f64 * t * (w[1].time - w[0].time))
        })
        .collect()
}

/// Cooling rate per collision ζ/ω = −d ln T / dτ, τ = collisions per disc, one value per sampling interval.
pub fn cooling_rate_series(samples: &[Sample], n: usize) -> Vec<f64> {
    samples
        .windows(2)
        .filter(|w| w[1].pair_collisions > w[0].pair_collisions && w[0].temperature > 0.0 && w[1].temperature > 0.0)
        .map(|w| {
            let dtau = 2.0 * (w[1].pair_collisions - w[0].pair_collisions) as f64 / n as f64;
            -(w[1].temperature / w[0].temperature).ln() / dtau
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compressibility_of_a_known_virial_rate() {
        // Virial growing at 2 N T (Z − 1) per unit time with Z = 3.
        let n = 10;
        let s: Vec<Sample> = (0..5)
            .map(|k| Sample {
                time: k as f64,
                temperature: 2.0,
                virial: 2.0 * 10.0 * 2.0 * 2.0 * k as f64,
                ..Sample::default()
            })
            .collect();
        assert_eq!(compressibility_series(&s, n), vec![3.0; 4]);
    }

    #[test]
    fn cooling_rate_of_an_exact_exponential() {
        let s: Vec<Sample> = (0..5)
            .map(|k| Sample { temperature: (-0.1 * k as f64).exp(), pair_collisions: 50 * k, ..Sample::default() })
            .collect();
        // τ advances by 2·50/100 = 1 per sample.
        for r in cooling_rate_series(&s, 100) {
            assert!((r - 0.1).abs() < 1e-12);
        }
        assert!((crate::stats::slope(&[0.0, 1.0, 2.0], &[1.0, 3.0, 5.0]) - 2.0).abs() < 1e-15);
    }
}
