//! Commands made of many runs (`sweep`, `reproduce`, `compare-bases`, `work-precision`): each run in its own
//! folder with a done marker written last, so the same command launched again skips finished runs, continues
//! checkpointed ones, and after SIGINT or SIGTERM stops every run in progress at a checkpoint.

use super::{Checkpointing, RunError, Summary, interrupt, run_or_resume, write};
use crate::config::Scene;
use std::path::PathBuf;

/// One run of a many-run command.
pub struct Job {
    /// A short name for log lines.
    pub label: String,
    /// The scene to run.
    pub scene: Scene,
    /// The run's folder.
    pub dir: PathBuf,
    /// The scene's file, or a name for it.
    pub scene_path: PathBuf,
    /// What `done.json` holds (written last: its presence means every other file of the run is complete).
    pub marker: serde_json::Value,
    /// Audits (checkpoints come only from signals).
    pub checkpointing: Checkpointing,
}

/// How a job ended.
pub enum JobOutcome {
    /// It ran to its end, now or in an earlier launch.
    Done(Box<Summary>),
    /// This signal stopped it at a checkpoint, or came before it started.
    Interrupted(i32),
}

/// The done marker's file name.
pub const DONE_FILE: &str = "done.json";

impl Job {
    /// The summary of an earlier launch that finished this very scene in this folder (a summary this version
    /// cannot read counts as not finished: the run is made again).
    fn finished(&self) -> Option<Summary> {
        let same = std::fs::read_to_string(self.dir.join("config.toml")).is_ok_and(|t| t == self.scene.to_toml());
        (same && self.dir.join(DONE_FILE).exists()).then(|| Summary::read(&self.dir).ok()).flatten()
    }

    /// Whether an earlier launch finished this very scene in this folder.
    pub fn is_done(&self) -> bool {
        self.finished().is_some()
    }

    /// Run it, or read its summary when an earlier launch finished it.
    pub fn run(&self) -> Result<JobOutcome, RunError> {
        if let Some(summary) = self.finished() {
            return Ok(JobOutcome::Done(Box::new(summary)));
        }
        // After a signal, runs not yet started wait for the re-launch.
        if let Some(signal) = interrupt::requested() {
            return Ok(JobOutcome::Interrupted(signal));
        }
        let outcome = match run_or_resume(&self.scene, &self.dir, &self.scene_path, self.checkpointing) {
            Err(RunError::Interrupted { signal, line }) => {
                eprintln!("{}: {line}", self.label);
                return Ok(JobOutcome::Interrupted(signal));
            }
            other => other?,
        };
        eprintln!("{}: {}", self.label, outcome.line);
        let marker = serde_json::to_string_pretty(&self.marker).expect("a marker serialises");
        write(&self.dir.join(DONE_FILE), marker.as_bytes())?;
        let summary = outcome.summary.ok_or_else(|| RunError::CheckFailed(format!("{}: no summary", self.label)))?;
        Ok(JobOutcome::Done(Box::new(summary)))
    }
}

/// Run every job (in parallel on the current rayon pool) and return their summaries in order; after a signal,
/// the runs in progress are checkpointed and the error says that the same command continues them. The jobs
/// start in the order given, each on the first thread that is free, so listing the longest first keeps every
/// thread busy to the end.
pub fn run_jobs(jobs: &[Job]) -> Result<Vec<Summary>, RunError> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done: Vec<std::sync::OnceLock<Result<JobOutcome, RunError>>> =
        jobs.iter().map(|_| Default::default()).collect();
    let workers = rayon::current_num_threads().min(jobs.len()).max(1);
    rayon::scope(|s| {
        for _ in 0..workers {
            s.spawn(|_| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(job) = jobs.get(k) else { break };
                    let _ = done[k].set(job.run());
                }
            });
        }
    });
    let outcomes: Vec<Result<JobOutcome, RunError>> =
        done.into_iter().map(|d| d.into_inner().expect("every job ran")).collect();
    let mut summaries = Vec::with_capacity(jobs.len());
    let mut interrupted = None;
    for o in outcomes {
        match o? {
            JobOutcome::Done(s) => summaries.push(*s),
            JobOutcome::Interrupted(signal) => interrupted = Some(signal),
        }
    }
    match interrupted {
        Some(signal) => Err(RunError::Interrupted {
            signal,
            line: format!(
                "interrupted by {}: runs in progress are checkpointed; the same command continues them",
                interrupt::name(signal)
            ),
        }),
        None => Ok(summaries),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(dir: &std::path::Path, seed: u64) -> Job {
        let text = format!(
            "seed = {seed}\n[domain]\nsize = [10.0, 10.0]\nperiodic = [\"x\", \"y\"]\n[[particles]]\ncount = 16\n\
             placement = \"lattice\"\n[run]\ntime = 5.0\nequilibrate = 5.0\n"
        );
        Job {
            label: "test".into(),
            scene: Scene::parse(&text, "job test", &[]).unwrap(),
            dir: dir.to_path_buf(),
            scene_path: "job test".into(),
            marker: serde_json::json!({ "seed": seed }),
            checkpointing: Checkpointing::default(),
        }
    }

    fn summary(o: JobOutcome) -> Summary {
        match o {
            JobOutcome::Done(s) => *s,
            JobOutcome::Interrupted(_) => panic!("no signal was sent"),
        }
    }

    #[test]
    fn a_finished_job_is_read_back_and_another_scene_in_its_folder_runs_afresh() {
        let dir = std::env::temp_dir().join(format!("granular-job-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let first = summary(job(&dir, 1).run().unwrap());
        assert!(job(&dir, 1).is_done());
        // Read back, not re-run: the wall time of the first launch comes back bit for bit, and so does every
        // number, the NaN error bars of a one-sample average (null in JSON) included.
        let again = summary(job(&dir, 1).run().unwrap());
        assert!(first.observables.scalars.temperature.stderr.is_nan() && first.to_json().contains("null"));
        assert_eq!(again.to_json(), first.to_json());
        // The same folder with another scene is not done: it runs, and its trajectory differs.
        assert!(!job(&dir, 2).is_done());
        let other = summary(job(&dir, 2).run().unwrap());
        assert_eq!(other.seed, 2);
        assert_ne!(other.kinetic_energy.to_bits(), first.kinetic_energy.to_bits());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
