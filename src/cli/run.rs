//! `granular run` and `granular resume`: load, pick how progress shows (a bar on a terminal, log lines
//! otherwise), hand the scene to the library's run driver, print its closing line.

use granular::config::Scene;
use granular::driver::{self, Checkpointing, LogLines, Progress, RunError};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// A progress bar on stderr, for a run whose end time is known.
struct Bar(indicatif::ProgressBar);

impl Bar {
    fn new() -> Bar {
        let b = indicatif::ProgressBar::new(1000);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {percent:>3}% t = {msg} [{elapsed} < {eta}]")
                .expect("valid template"),
        );
        Bar(b)
    }
}

impl Progress for Bar {
    fn tick(&mut self, time: f64, t_end: f64) {
        self.0.set_position((1000.0 * time / t_end) as u64);
        self.0.set_message(format!("{time:.4e}"));
    }
    fn finish(&mut self) {
        self.0.finish_and_clear();
    }
}

/// The same bar for a run of spheres (the sphere library's own trait).
impl granular3d::driver::Progress for Bar {
    fn tick(&mut self, time: f64, t_end: f64) {
        Progress::tick(self, time, t_end);
    }
    fn finish(&mut self) {
        Progress::finish(self);
    }
}

/// A bar on a terminal when the run has an end time, log lines labelled with the folder otherwise.
fn progress(scene: &Scene, out: &Path) -> Box<dyn Progress> {
    if std::io::stderr().is_terminal() && scene.run.time.is_some() {
        Box::new(Bar::new())
    } else {
        Box::new(LogLines(out.display().to_string()))
    }
}

/// `granular run SCENE [--out DIR] [--set K=V]… [--checkpoint-every T] [--stop-at T] [--audit-every N]`.
pub fn run_scene(path: &Path, out: PathBuf, set: &[String], checkpointing: Checkpointing) -> Result<(), RunError> {
    let scene = Scene::load(path, set)?;
    let run = driver::Run { scene: &scene, out: &out, scene_path: path, checkpointing };
    let outcome = run.start(progress(&scene, &out).as_mut())?;
    eprintln!("{}", outcome.line);
    Ok(())
}

/// `granular run` of a scene of spheres (three-component `domain.size`, or a scenario's `dimensions = 3`): the
/// same driver compiled for three dimensions. Its errors are the sphere library's; the exit code is mapped alike.
pub fn run_spheres(
    path: &Path,
    out: PathBuf,
    set: &[String],
    every: Option<f64>,
    stop_at: Option<f64>,
    audit_every: Option<u64>,
) -> i32 {
    let result = (|| {
        let scene = granular3d::config::Scene::load(path, set)?;
        let checkpointing = granular3d::driver::Checkpointing { every, stop_at, audit_every, audit_at_samples: false };
        let run = granular3d::driver::Run { scene: &scene, out: &out, scene_path: path, checkpointing };
        let mut progress: Box<dyn granular3d::driver::Progress> =
            if std::io::stderr().is_terminal() && scene.run.time.is_some() {
                Box::new(Bar::new())
            } else {
                Box::new(granular3d::driver::LogLines(out.display().to_string()))
            };
        let outcome = run.start(progress.as_mut())?;
        eprintln!("{}", outcome.line);
        Ok(())
    })();
    granular3d::driver::runner::exit_code(result)
}

/// Whether the run folder `dir` holds a run of spheres (its `config.toml`'s `domain.size` has three components).
pub fn holds_spheres(dir: &Path) -> bool {
    Scene::dimensions_of(&dir.join("config.toml"), &[]).is_ok_and(|d| d == 3)
}

/// `granular resume DIR` of a run of spheres.
pub fn resume_spheres(dir: &Path) -> i32 {
    let mut progress: Box<dyn granular3d::driver::Progress> = if std::io::stderr().is_terminal() {
        Box::new(Bar::new())
    } else {
        Box::new(granular3d::driver::LogLines(dir.display().to_string()))
    };
    let result = granular3d::driver::resume(dir, progress.as_mut()).map(|outcome| eprintln!("{}", outcome.line));
    granular3d::driver::runner::exit_code(result)
}

/// `granular resume DIR`.
pub fn resume(dir: &Path) -> Result<(), RunError> {
    let mut progress: Box<dyn Progress> = if std::io::stderr().is_terminal() {
        Box::new(Bar::new())
    } else {
        Box::new(LogLines(dir.display().to_string()))
    };
    let outcome = driver::resume(dir, progress.as_mut())?;
    eprintln!("{}", outcome.line);
    Ok(())
}
