//! The whole-system scalars of every run: one [`Sample`] per sampling time (the rows of `samples.csv`), and their
//! averages with error bars — temperature, Sonine a₂, compressibility factor Z (elastic discs in a periodic box
//! without walls or field), cooling rate per collision (inelastic, free), and collision rate per disc.

use super::{ReadError, Sample, compressibility_series, cooling_rate_series, load_postcard, sample, save_postcard};
use crate::engine::SimView;
use crate::stats::{Estimate, block_average};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// Records a [`Sample`] at every sampling time, the start included; present in every run (the run driver owns
/// it, so it is not one of the `run.observables`).
#[derive(Clone, Debug, Default)]
pub struct Scalars {
    /// Every sample so far.
    pub samples: Vec<Sample>,
}

/// The averages of [`Scalars`] over the production part of a run (summary.json's `observables`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScalarReport {
    /// Temperature Σ m v² / (2N).
    pub temperature: Estimate,
    /// Sonine coefficient a₂.
    pub sonine_a2: Estimate,
    /// Z = PA/(NT) from the collision virial: elastic discs, periodic along both axes, no walls or field.
    pub compressibility: Option<Estimate>,
    /// −d ln T / dτ per collision: inelastic discs without walls or field.
    pub cooling_rate_per_collision: Option<Estimate>,
    /// Pair collisions per disc per unit time.
    pub collision_rate_per_disc: Estimate,
    /// Rough discs: rotational temperature I⟨ω²⟩.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotational_temperature: Option<Estimate>,
    /// Rough discs: T_rot/T, sample by sample.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation_ratio: Option<Estimate>,
}

impl Scalars {
    /// The averages over samples at or after `from`; which apply depends on the scene (`sim`).
    pub fn report(&self, from: f64, sim: &dyn SimView) -> ScalarReport {
        let n = sim.len();
        let kept: Vec<Sample> = self.samples.iter().copied().filter(|s| s.time >= from).collect();
        let series = |f: fn(&Sample) -> f64| block_average(&kept.iter().map(f).collect::<Vec<_>>());
        let d = sim.domain();
        let free = d.gravity == crate::types::math::ZERO && sim.boundaries().is_empty();
        let elastic = sim.rule().is_elastic();
        ScalarReport {
            temperature: series(|s| s.temperature),
            sonine_a2: series(|s| s.sonine_a2),
            compressibility: (free && d.periodic.iter().all(|&p| p) && elastic)
                .then(|| block_average(&compressibility_series(&kept, n))),
            cooling_rate_per_collision: (free && !elastic).then(|| block_average(&cooling_rate_series(&kept, n))),
            collision_rate_per_disc: block_average(
                &kept
                    .windows(2)
                    .filter(|w| w[1].time > w[0].time)
                    .map(|w| {
                        2.0 * (w[1].pair_collisions - w[0].pair_collisions) as f64
                            / (n as f64 * (w[1].time - w[0].time))
                    })
                    .collect::<Vec<_>>(),
            ),
            rotational_temperature: sim.is_rough().then(|| series(|s| s.rotational_temperature)),
            rotation_ratio: sim.is_rough().then(|| series(|s| s.rotational_temperature / s.temperature)),
        }
    }

    /// Read `samples.csv` back (every number bit for bit: the file holds shortest round-trip decimals).
    pub fn read(path: &std::path::Path) -> Result<Vec<Sample>, ReadError> {
        let text = ReadError::read_to_string(path)?;
        let bad = |what: &str| ReadError::format(path, what);
        text.lines()
            .skip(1)
            .map(|line| {
                let v: Vec<&str> = line.split(',').collect();
                if v.len() != 9 && v.len() != 10 {
                    return Err(bad(&format!("a row of 9 columns (10 for rough discs), found {line}")));
                }
                let f = |k: usize| v[k].parse::<f64>().map_err(|e| bad(&format!("{}: {e}", v[k])));
                Ok(Sample {
                    time: f(0)?,
                    temperature: f(1)?,
                    kinetic_energy: f(2)?,
                    potential_energy: f(3)?,
                    sonine_a2: f(4)?,
                    pair_collisions: v[5].parse().map_err(|e| bad(&format!("{}: {e}", v[5])))?,
                    virial: f(6)?,
                    dissipated: f(7)?,
                    boundary_energy: f(8)?,
                    rotational_temperature: if v.len() == 10 { f(9)? } else { f64::NAN },
                })
            })
            .collect()
    }

    /// Record the current state.
    pub fn sample(&mut self, sim: &dyn SimView) {
        self.samples.push(sample(sim));
    }

    /// The samples so far, for checkpoints.
    pub fn save_state(&self) -> Vec<u8> {
        save_postcard(&self.samples)
    }

    /// Restore what [`Scalars::save_state`] returned.
    pub fn load_state(&mut self, state: &[u8]) -> Result<(), ReadError> {
        self.samples = load_postcard(state)?;
        Ok(())
    }

    /// `samples.csv`: one row per sample; rough discs add a last column, `rotational_temperature`.
    pub fn csv(&self) -> String {
        let rough = self.samples.first().is_some_and(|s| !s.rotational_temperature.is_nan());
        let mut csv = String::from(
            "time,temperature,kinetic_energy,potential_energy,sonine_a2,pair_collisions,virial,dissipated,boundary_energy",
        );
        csv.push_str(if rough { ",rotational_temperature\n" } else { "\n" });
        for s in &self.samples {
            let _ = write!(
                csv,
                "{},{},{},{},{},{},{},{},{}",
                s.time,
                s.temperature,
                s.kinetic_energy,
                s.potential_energy,
                s.sonine_a2,
                s.pair_collisions,
                s.virial,
                s.dissipated,
                s.boundary_energy
            );
            let _ = if rough { writeln!(csv, ",{}", s.rotational_temperature) } else { writeln!(csv) };
        }
        csv
    }
}
