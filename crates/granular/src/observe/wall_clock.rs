//! `run.observables = ["wall_clock"]`: the wall-clock seconds since the run started at every sample (earlier
//! segments of a resumed run included), for error-against-run-time studies (`granular convergence`).
//! Wall time is the one thing in a run that is not reproducible; nothing else reads it.

use super::{Observer, ReadError, load_postcard, save_postcard};
use crate::engine::SimView;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::time::Instant;

/// Records (simulated time, wall seconds) at every sample.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallClock {
    #[serde(skip)]
    rows: Vec<(f64, f64)>,
    /// When this process took over, and the wall seconds spent before it.
    #[serde(skip)]
    since: Option<(Instant, f64)>,
}

impl WallClock {
    /// Read `wall_clock.csv` back: (simulated time, wall seconds) per sample.
    pub fn read(path: &std::path::Path) -> Result<Vec<(f64, f64)>, ReadError> {
        let text = ReadError::read_to_string(path)?;
        text.lines()
            .skip(1)
            .map(|l| {
                let (t, w) = l.split_once(',').ok_or_else(|| ReadError::format(path, format!("bad row {l}")))?;
                let num = |v: &str| v.parse::<f64>().map_err(|e| ReadError::format(path, format!("{v}: {e}")));
                Ok((num(t)?, num(w)?))
            })
            .collect()
    }
}

#[typetag::serde(name = "wall_clock")]
impl Observer for WallClock {
    fn setup(&mut self, _sim: &dyn SimView) {
        self.since = Some((Instant::now(), 0.0));
    }

    fn sample(&mut self, sim: &dyn SimView) {
        let (start, before) = self.since.unwrap_or((Instant::now(), 0.0));
        self.rows.push((sim.time(), before + start.elapsed().as_secs_f64()));
    }

    fn summarise(&self, _from: f64, _sim: &dyn SimView) -> Vec<(String, serde_json::Value)> {
        vec![]
    }

    fn files(&self, _from: f64) -> Vec<(String, String)> {
        let mut csv = String::from("time,wall_seconds\n");
        for (t, w) in &self.rows {
            let _ = writeln!(csv, "{t},{w}");
        }
        vec![("wall_clock.csv".into(), csv)]
    }

    fn save_state(&self) -> Vec<u8> {
        save_postcard(&self.rows)
    }

    fn load_state(&mut self, state: &[u8]) -> Result<(), ReadError> {
        self.rows = load_postcard(state)?;
        let before = self.rows.last().map_or(0.0, |r| r.1);
        self.since = Some((Instant::now(), before));
        Ok(())
    }
}
