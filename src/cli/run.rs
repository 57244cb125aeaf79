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
