//! Checkpoints: what `checkpoint.bin` holds, writing and reading it, continuing a run from it, and bare
//! simulations saved outside a run.

use super::run_loop::{DriverState, Loop};
use super::*;

/// Bumped whenever the checkpoint layout changes.
const CHECKPOINT_VERSION: u32 = 5;
/// The checkpoint's file name in a run's folder.
pub const CHECKPOINT_FILE: &str = "checkpoint.bin";

/// What `checkpoint.bin` holds: the resolved scene, the engine and the driver.
#[derive(Serialize, Deserialize)]
pub(super) struct Checkpoint {
    pub(super) version: u32,
    pub(super) scene_toml: String,
    pub(super) scene_path: PathBuf,
    pub(super) base_dir: PathBuf,
    pub(super) checkpointing: Checkpointing,
    pub(super) engine: EngineState,
    pub(super) driver: DriverState,
}

pub(super) fn load_checkpoint(dir: &Path) -> Result<(Checkpoint, Scene), RunError> {
    load_checkpoint_file(&dir.join(CHECKPOINT_FILE))
}

fn load_checkpoint_file(path: &Path) -> Result<(Checkpoint, Scene), RunError> {
    let bad = |what: String| ConfigError::invalid("checkpoint", path.display(), what);
    let bytes = std::fs::read(path).map_err(|e| bad(format!("a readable checkpoint file ({e})")))?;
    let cp: Checkpoint =
        postcard::from_bytes(&bytes).map_err(|e| bad(format!("a checkpoint written by this version ({e})")))?;
    if cp.version != CHECKPOINT_VERSION {
        return Err(bad(format!("checkpoint format {CHECKPOINT_VERSION}, found {}", cp.version)).into());
    }
    let mut scene = Scene::parse(&cp.scene_toml, &cp.scene_path.display().to_string(), &[])?;
    scene.base_dir = cp.base_dir.clone();
    Ok((cp, scene))
}

pub(super) fn continue_from(
    dir: &Path,
    cp: Checkpoint,
    scene: &Scene,
    progress: &mut dyn Progress,
) -> Result<Outcome, RunError> {
    let bad = |what: String| ConfigError::invalid("checkpoint", dir.join(CHECKPOINT_FILE).display(), what);
    // A killed process may have left half-written temporaries; the files they were for are intact.
    for d in [dir.to_path_buf(), dir.join("snapshots")] {
        crate::output::remove_stale_temporaries(&d).map_err(|source| RunError::Write { path: d.clone(), source })?;
    }
    // A resumed run goes on to the end, or to a --stop-at that a signal came before.
    let stop_at = cp.checkpointing.stop_at.filter(|&t| t > cp.engine.time());
    let checkpointing = Checkpointing { stop_at, ..cp.checkpointing };
    let run = Run { scene, out: dir, scene_path: &cp.scene_path, checkpointing };
    let sim = AnySimulation::restore(scene, cp.engine).map_err(|e| bad(e.to_string()))?;
    sim.drive(Loop { run: &run, progress, resume: Some(cp.driver) })
}

/// Leading field of a bare simulation's file (see [`save_simulation`]), distinct from [`Checkpoint`]'s version.
const SIMULATION_MAGIC: u32 = 0x4752_5331;

/// A simulation saved outside a run: the resolved scene and the engine, no driver.
#[derive(Serialize, Deserialize)]
struct SimulationFile {
    magic: u32,
    version: u32,
    scene_toml: String,
    base_dir: PathBuf,
    engine: EngineState,
}

/// Save a simulation built from `scene` to `path` (atomically), for [`load_simulation`].
pub fn save_simulation(path: &Path, scene: &Scene, sim: &AnySimulation) -> Result<(), RunError> {
    let file = SimulationFile {
        magic: SIMULATION_MAGIC,
        version: CHECKPOINT_VERSION,
        scene_toml: scene.to_toml(),
        base_dir: scene.base_dir.clone(),
        engine: sim.save(),
    };
    write(path, &postcard::to_stdvec(&file).expect("simulations serialise"))
}

/// Load a simulation saved by [`save_simulation`], or the engine of a run's checkpoint (a run folder or its
/// `checkpoint.bin`: the simulation where the run stopped, without its observers), with its scene.
pub fn load_simulation(path: &Path) -> Result<(Scene, AnySimulation), RunError> {
    let file = if path.is_dir() { path.join(CHECKPOINT_FILE) } else { path.to_path_buf() };
    let bad = |what: String| ConfigError::invalid("checkpoint", file.display(), what);
    let bytes = std::fs::read(&file).map_err(|e| bad(format!("a readable checkpoint file ({e})")))?;
    let (scene, engine) = match postcard::from_bytes::<SimulationFile>(&bytes) {
        Ok(f) if f.magic == SIMULATION_MAGIC => {
            if f.version != CHECKPOINT_VERSION {
                return Err(bad(format!("checkpoint format {CHECKPOINT_VERSION}, found {}", f.version)).into());
            }
            let mut scene = Scene::parse(&f.scene_toml, &file.display().to_string(), &[])?;
            scene.base_dir = f.base_dir;
            (scene, f.engine)
        }
        _ => {
            let (cp, scene) = load_checkpoint_file(&file)?;
            (scene, cp.engine)
        }
    };
    let sim = AnySimulation::restore(&scene, engine).map_err(|e| bad(e.to_string()))?;
    Ok((scene, sim))
}

impl Run<'_> {
    /// Write `checkpoint.bin`: the resolved scene, the engine and the loop's state `driver`.
    pub(super) fn checkpoint<F: FreeFlight>(&self, sim: &Simulation<F>, driver: DriverState) -> Result<(), RunError> {
        let cp = Checkpoint {
            version: CHECKPOINT_VERSION,
            scene_toml: self.scene.to_toml(),
            scene_path: self.scene_path.to_path_buf(),
            base_dir: self.scene.base_dir.clone(),
            checkpointing: self.checkpointing,
            engine: sim.save(),
            driver,
        };
        let bytes = postcard::to_stdvec(&cp).expect("checkpoints serialise");
        write(&self.out.join(CHECKPOINT_FILE), &bytes)
    }
}
