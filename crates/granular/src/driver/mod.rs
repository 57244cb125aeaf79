//! The run driver: one loop for every command that runs a scene (`run`, `resume`, `sweep`, `reproduce`,
//! `compare-bases`, `convergence`, `work-precision`, `stress`).
//!
//! It keeps the schedule of samples, snapshots and checkpoints, runs the audits, polls the signal flag, reports
//! progress through a [`Progress`] the caller chooses, feeds the observers, and writes `samples.csv`, the
//! observers' files and the typed [`Summary`]. A stall (inelastic collapse) or a fault stops it with what was
//! sampled so far on disk. [`Job`] adds done markers, so a command made of many runs continues where an
//! interrupted launch stopped.

mod checkpoint;
pub mod interrupt;
mod job;
mod run_loop;
pub mod runner;
mod snapshot;
mod summary;

pub use checkpoint::{CHECKPOINT_FILE, load_simulation, save_simulation};
pub use job::{Job, JobOutcome, run_jobs};
pub use snapshot::{TRAJECTORY, write_snapshot};

use checkpoint::{continue_from, load_checkpoint};
use run_loop::Loop;
pub use summary::{AuditRecord, EnergyBalance, EventTotals, Observables, Summary};

use crate::config::Scene;
use crate::engine::{EngineState, FreeFlight, Halt, SimView, Simulation};
use crate::observe::{Observer, Scalars};
use crate::output::{vtk, write_atomic, xyz};
use crate::scene::{AnySimulation, WithSimulation, build_and};
use crate::types::ConfigError;
use crate::types::OVERLAP_TOLERANCE;
use crate::types::{ReadError, RestoreError};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Errors of a run: bad configuration, a file that could not be written, or a run that could not go on.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// A scene or command-line value that is not allowed.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A result file or saved state that could not be read back.
    #[error(transparent)]
    Read(#[from] ReadError),
    /// A checkpoint's engine state that does not fit its scene.
    #[error(transparent)]
    Restore(#[from] RestoreError),
    /// A theory with no answer for the parameters given.
    #[error(transparent)]
    #[cfg(not(feature = "dim3"))]
    Theory(#[from] crate::theory::TheoryError),
    /// A picture (PNG, PDF, GIF frame) that could not be made or written.
    #[error(transparent)]
    Picture(#[from] crate::output::picture::PictureError),
    /// An output file that could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The run stopped because time stalled or an event gave a non-finite value; what was sampled so far is
    /// written.
    #[error("{0}")]
    Stalled(String),
    /// An audit of the live state found overlaps, wall penetrations or non-finite values.
    #[error("{0}")]
    AuditFailed(String),
    /// A check over several runs failed (stress cases that did not end as they must, a snapshot audit).
    #[error("{0}")]
    CheckFailed(String),
    /// SIGINT or SIGTERM arrived: samples and a checkpoint are written, and `granular resume` continues the run.
    #[error("{line}")]
    Interrupted {
        /// The signal's number.
        signal: i32,
        /// What the run says about where it stopped.
        line: String,
    },
}

/// The output folder of a run or sweep file when none is given: `out/<file stem>` (`out/<fallback>` without one).
pub fn default_out(path: &Path, fallback: &str) -> PathBuf {
    PathBuf::from("out").join(path.file_stem().map_or(fallback.into(), |s| s.to_string_lossy().into_owned()))
}

/// Write `bytes` to `path` atomically, as a [`RunError`] on failure.
pub fn write(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    write_atomic(path, bytes).map_err(|source| RunError::Write { path: path.to_path_buf(), source })
}

/// Samples per run when `run.sample_every` is not given.
const DEFAULT_SAMPLES: u64 = 200;

/// How a run checkpoints: every `every` units of simulated time, and/or once at `stop_at` (then it exits).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Checkpointing {
    /// Checkpoint every this much simulated time.
    pub every: Option<f64>,
    /// Checkpoint at this simulated time and stop.
    pub stop_at: Option<f64>,
    /// Audit the live state (overlaps, walls, finiteness) every this many events.
    pub audit_every: Option<u64>,
    /// Also audit at every sample, recording the largest overlap and penetration found in the summary
    /// (`audits`): the stress cases' invariant watch.
    #[serde(default)]
    pub audit_at_samples: bool,
}

impl Checkpointing {
    /// Refuse values no run can use, naming the flag.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (key, v) in [("--checkpoint-every", self.every), ("--stop-at", self.stop_at)] {
            if let Some(v) = v.filter(|v| !(v.is_finite() && *v > 0.0)) {
                return Err(ConfigError::invalid(key, v, "a finite simulated time > 0"));
            }
        }
        if self.audit_every == Some(0) {
            return Err(ConfigError::invalid("--audit-every", 0, "a number of events ≥ 1"));
        }
        Ok(())
    }
}

/// How a run tells the world how far it is, and hears that it should stop; the command line draws a bar or prints
/// lines.
pub trait Progress {
    /// Called after every segment of the run (often: keep it cheap).
    fn tick(&mut self, _time: f64, _t_end: f64) {}
    /// Asked after every segment (at most [`interrupt::POLL_EVENTS`] events apart): the number of a signal that
    /// asks the run to checkpoint and stop, if one arrived. By default the process's SIGINT/SIGTERM flag
    /// ([`interrupt::requested`]); a host with its own signal handling (the Python module) answers from that.
    fn interrupted(&mut self) -> Option<i32> {
        interrupt::requested()
    }
    /// Called at every tenth of the run's time.
    fn milestone(&mut self, _time: f64, _t_end: f64, _events: u64, _wall: f64) {}
    /// The run has ended (or stopped).
    fn finish(&mut self) {}
}

/// A log line at every tenth of the run, labelled with the run's folder: for runs side by side.
pub struct LogLines(pub String);
impl Progress for LogLines {
    fn milestone(&mut self, time: f64, t_end: f64, events: u64, wall: f64) {
        eprintln!("[{}] t = {time:.4e} ({:.0} %), {events} events, {wall:.1} s", self.0, 100.0 * time / t_end);
    }
}

/// What a finished run hands back to its caller.
pub struct Outcome {
    /// One line for the log.
    pub line: String,
    /// summary.json's contents (`None` when the run stopped at `--stop-at`).
    pub summary: Option<Summary>,
}

/// A run of one scene into one folder.
pub struct Run<'a> {
    /// The scene.
    pub scene: &'a Scene,
    /// The output folder.
    pub out: &'a Path,
    /// The scene's file (recorded in the summary and the checkpoint).
    pub scene_path: &'a Path,
    /// Checkpoints and audits.
    pub checkpointing: Checkpointing,
}

impl Run<'_> {
    /// Run the scene from its start, writing `config.toml` first.
    pub fn start(&self, progress: &mut dyn Progress) -> Result<Outcome, RunError> {
        self.checkpointing.validate()?;
        write(&self.out.join("config.toml"), self.scene.to_toml().as_bytes())?;
        build_and(self.scene, Loop { run: self, progress, resume: None })?
    }
}

/// Run `scene` into `out`, continuing from `out`'s checkpoint when one of this very scene is there (an
/// interrupted earlier launch); a checkpoint of another scene is replaced by a fresh run.
pub fn run_or_resume(
    scene: &Scene,
    out: &Path,
    scene_path: &Path,
    checkpointing: Checkpointing,
) -> Result<Outcome, RunError> {
    if out.join(CHECKPOINT_FILE).exists() {
        let (cp, saved) = load_checkpoint(out)?;
        if cp.scene_toml == scene.to_toml() {
            eprintln!("[{}] continuing from its checkpoint at t = {:.6}", out.display(), cp.engine.time());
            return continue_from(out, cp, &saved, &mut LogLines(out.display().to_string()));
        }
        eprintln!("[{}] the checkpoint there is of another scene: starting afresh", out.display());
    }
    Run { scene, out, scene_path, checkpointing }.start(&mut LogLines(out.display().to_string()))
}

/// `granular resume DIR`: continue the run whose checkpoint is in DIR, writing to DIR.
pub fn resume(dir: &Path, progress: &mut dyn Progress) -> Result<Outcome, RunError> {
    let (cp, scene) = load_checkpoint(dir)?;
    continue_from(dir, cp, &scene, progress)
}
