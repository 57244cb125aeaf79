//! `run.observables = ["mean_height"]`: the bed's mean height ⟨y⟩ at every sample, averaged with a block error
//! bar into summary.json's `observables.mean_height`, and the series in `mean_height.csv`.

use granular::observe::{load_postcard, save_postcard};
use granular::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeanHeight {
    /// (time, ⟨y⟩) per sample.
    #[serde(skip)]
    series: Vec<(f64, f64)>,
}

#[typetag::serde(name = "mean_height")]
impl Observer for MeanHeight {
    fn sample(&mut self, sim: &dyn SimView) {
        let n = sim.len().max(1) as f64;
        let sum: f64 = (0..sim.len()).map(|i| sim.state_of(i).pos[1]).sum();
        self.series.push((sim.time(), sum / n));
    }

    fn summarise(&self, from: f64, _sim: &dyn SimView) -> Vec<(String, serde_json::Value)> {
        let kept: Vec<f64> = self.series.iter().filter(|(t, _)| *t >= from).map(|s| s.1).collect();
        vec![("mean_height".into(), serde_json::to_value(block_average(&kept)).expect("an estimate serialises"))]
    }

    fn files(&self, _from: f64) -> Vec<(String, String)> {
        let rows: String = self.series.iter().map(|(t, y)| format!("{t},{y}\n")).collect();
        vec![("mean_height.csv".into(), format!("time,mean_height\n{rows}"))]
    }

    fn save_state(&self) -> Vec<u8> {
        save_postcard(&self.series)
    }

    fn load_state(&mut self, state: &[u8]) -> Result<(), ReadError> {
        self.series = load_postcard(state)?;
        Ok(())
    }
}
