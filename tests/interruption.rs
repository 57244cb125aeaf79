//! Interruption: a run stopped by SIGTERM, SIGINT or SIGKILL at a random moment and resumed writes exactly the files
//! of the uninterrupted run, and at every stop what is on disk is a complete prefix of them (issue 8).
#![cfg(unix)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("granular-interrupt-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn granular() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_granular"));
    c.stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

/// The paper's box, small and long enough (a few seconds) for kills to land mid-run, with every kind of output.
fn run_args(out: &Path) -> Vec<String> {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml");
    let mut args: Vec<String> =
        vec!["run".into(), scene.display().to_string(), "--out".into(), out.display().to_string()];
    for set in [
        "scenario.width=104",
        "run.time=12000",
        "run.equilibrate=50",
        "run.snapshot_every=200",
        "run.sample_every=1",
        r#"run.snapshot_format=["xyz", "vtk", "gsd"]"#,
    ] {
        args.extend(["--set".into(), set.into()]);
    }
    args.extend(["--checkpoint-every".into(), "200".into()]);
    args
}

/// Every file under `dir` (relative path → bytes).
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut all = BTreeMap::new();
    for sub in ["", "snapshots"] {
        let Ok(entries) = std::fs::read_dir(dir.join(sub)) else { continue };
        for e in entries.map(Result::unwrap).filter(|e| e.file_type().unwrap().is_file()) {
            let rel = Path::new(sub).join(e.file_name()).display().to_string();
            all.insert(rel, std::fs::read(e.path()).unwrap());
        }
    }
    all
}

/// The kill moments, from the crate's seeded generator.
struct Moments(granular::types::SimRng);
impl Moments {
    fn next_fraction(&mut self) -> f64 {
        rand::RngExt::random(&mut self.0)
    }
}

/// Wait until `dir` holds a checkpoint (or the child ends), then a random part of `window`; then signal the child.
fn kill_later(child: &mut Child, dir: &Path, window: Duration, moments: &mut Moments, signal: &str) -> bool {
    let start = Instant::now();
    while !dir.join("checkpoint.bin").exists() {
        if child.try_wait().unwrap().is_some() || start.elapsed() > Duration::from_secs(60) {
            return false;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    std::thread::sleep(window.mul_f64(moments.next_fraction()));
    if child.try_wait().unwrap().is_some() {
        return false;
    }
    let ok = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap().success();
    assert!(ok, "kill {signal} failed");
    true
}

/// What must hold whenever the run has stopped: every file on disk is complete and agrees with the reference.
fn check_prefix(dir: &Path, reference_dir: &Path, reference: &BTreeMap<String, Vec<u8>>, stopped_at: Option<f64>) {
    let now = files(dir);
    let text = |bytes: &[u8]| String::from_utf8(bytes.to_vec()).unwrap();
    let samples = text(&now["samples.csv"]);
    let full = text(&reference["samples.csv"]);
    assert!(samples.ends_with('\n'), "samples.csv ends mid-line");
    assert!(full.starts_with(&samples), "samples.csv is not a prefix of the uninterrupted run's");
    if let Some(t) = stopped_at {
        // Nothing sampled before the stop is lost: the rows are exactly those with time ≤ t.
        let expected =
            full.lines().skip(1).filter(|l| l.split(',').next().unwrap().parse::<f64>().unwrap() <= t).count();
        assert_eq!(samples.lines().count() - 1, expected, "samples.csv rows at a stop at t = {t}");
    }
    for (name, bytes) in &now {
        if name.starts_with("snapshots/snap_") {
            assert_eq!(Some(bytes), reference.get(name), "{name} differs from the uninterrupted run's");
        }
    }
    // The GSD trajectory opens at every stop, SIGKILL included, and holds at least the frames of the XYZ files on
    // disk (its frame is appended first), each the uninterrupted run's.
    let xyz = now.keys().filter(|n| n.starts_with("snapshots/snap_") && n.ends_with(".xyz")).count();
    if xyz > 0 {
        let read = |d: &Path| granular::output::gsd::read(&d.join("snapshots/trajectory.gsd")).unwrap();
        let (gsd, full) = (read(dir), read(reference_dir));
        assert!(gsd.len() >= xyz && gsd.len() <= full.len(), "{} GSD frames, {xyz} XYZ files", gsd.len());
        assert!(gsd[..] == full[..gsd.len()], "the GSD frames differ from the uninterrupted run's");
    }
    if let Some(pvd) = now.get("snapshots/snapshots.pvd") {
        for listed in text(pvd).split("file=\"").skip(1).map(|s| s.split('"').next().unwrap()) {
            assert!(now.contains_key(&format!("snapshots/{listed}")), "snapshots.pvd lists missing {listed}");
        }
    }
}

#[test]
fn a_run_killed_at_random_moments_and_resumed_writes_the_uninterrupted_files() {
    let seed = std::env::var("GRANULAR_KILL_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| SystemTime::now().duration_since(UNIX_EPOCH).unwrap().as_nanos() as u64);
    eprintln!("kill moments from GRANULAR_KILL_SEED={seed}");
    let mut moments = Moments(rand::SeedableRng::seed_from_u64(seed));

    let (a, b) = (scratch("reference"), scratch("killed"));
    let started = Instant::now();
    let o = granular().args(run_args(&a)).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let window = started.elapsed() / 4;
    let reference = files(&a);

    // SIGTERM and SIGINT checkpoint and exit with 128 + signal; SIGKILL leaves the last periodic checkpoint.
    let mut child = Some(granular().args(run_args(&b)).spawn().unwrap());
    let mut landed = 0;
    for (signal, code) in [("-TERM", Some(143)), ("-INT", Some(130)), ("-KILL", None)] {
        let mut c = child.take().unwrap();
        if !kill_later(&mut c, &b, window, &mut moments, signal) {
            child = Some(c);
            break;
        }
        let o = c.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
        let stopped_at = match code {
            Some(_) if o.status.success() => {
                // The signal arrived as the run finished: nothing left to interrupt.
                assert!(b.join("summary.json").exists(), "{signal}: {stderr}");
                break;
            }
            Some(code) => {
                assert_eq!(o.status.code(), Some(code), "{signal}: {stderr}");
                let line = stderr.lines().find(|l| l.contains("interrupted by SIG")).expect(&stderr);
                let t = line.split("t = ").nth(1).unwrap().split(' ').next().unwrap();
                Some(t.parse::<f64>().unwrap())
            }
            None => None,
        };
        assert!(!b.join("summary.json").exists(), "{signal}: an interrupted run has no summary");
        check_prefix(&b, &a, &reference, stopped_at);
        landed += 1;
        child = Some(granular().args(["resume", b.to_str().unwrap()]).spawn().unwrap());
    }
    if let Some(c) = child {
        let o = c.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    eprintln!("{landed} of 3 signals landed mid-run");
    assert!(landed >= 1, "no signal landed mid-run (window {window:?})");

    let resumed = files(&b);
    let names = |m: &BTreeMap<String, Vec<u8>>| m.keys().cloned().collect::<Vec<_>>();
    assert_eq!(names(&resumed), names(&reference), "the file sets differ (temporaries left behind?)");
    for (name, bytes) in &reference {
        // The checkpoint and summary record wall time, which differs.
        if name != "checkpoint.bin" && name != "summary.json" {
            assert!(resumed[name] == *bytes, "{name} differs from the uninterrupted run's");
        }
    }
    let summary =
        |m: &BTreeMap<String, Vec<u8>>| -> serde_json::Value { serde_json::from_slice(&m["summary.json"]).unwrap() };
    let (sa, sb) = (summary(&reference), summary(&resumed));
    for key in ["events", "sim_time", "kinetic_energy", "potential_energy", "energy_balance", "observables"] {
        assert_eq!(sa[key], sb[key], "summary.json {key}");
    }
    std::fs::remove_dir_all(a).unwrap();
    std::fs::remove_dir_all(b).unwrap();
}

#[test]
fn an_interrupted_sweep_continues_its_runs_from_their_checkpoints() {
    // Two replicas of the paper's box, each a few seconds long, so that the signal lands mid-run.
    let (a, b) = (scratch("sweep_reference"), scratch("sweep_killed"));
    let file = scratch("sweep_file").with_extension("toml");
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml");
    let text = format!(
        "scene = {:?}\nseed = 7\nreplicas = 2\nset = [\"scenario.width=104\", \"run.time=8000\", \
         \"run.equilibrate=100\", \"run.snapshot_every=2000\"]\n",
        scene.display().to_string()
    );
    std::fs::write(&file, text).unwrap();
    let sweep_cmd = |out: &Path| {
        let mut c = granular();
        c.args(["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--threads", "2"]);
        c
    };
    let o = sweep_cmd(&a).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));

    let child = sweep_cmd(&b).spawn().unwrap();
    let start = Instant::now();
    while !b.join("run_00000/config.toml").exists() && start.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    std::thread::sleep(Duration::from_millis(300));
    Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap();
    let o = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    if o.status.code() == Some(143) {
        assert!(stderr.contains("sweep interrupted by SIGTERM"), "{stderr}");
        // A run the signal caught has its checkpoint and no completion marker.
        for k in 0..2 {
            let run = b.join(format!("run_{k:05}"));
            assert!(run.join("done.json").exists() || run.join("checkpoint.bin").exists(), "run {k}: {stderr}");
        }
        let o = sweep_cmd(&b).output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{stderr}");
        assert!(stderr.contains("continuing from its checkpoint"), "{stderr}");
    } else {
        assert!(o.status.success(), "{:?}: {stderr}", o.status);
        eprintln!("the sweep finished before SIGTERM; only the completed results are compared");
    }
    for k in 0..2 {
        for f in ["samples.csv", "columns.csv", "spacetime.csv", "done.json"] {
            let path = format!("run_{k:05}/{f}");
            assert!(std::fs::read(a.join(&path)).unwrap() == std::fs::read(b.join(&path)).unwrap(), "{path} differs");
        }
    }
    std::fs::remove_dir_all(a).unwrap();
    std::fs::remove_dir_all(b).unwrap();
    std::fs::remove_file(file).unwrap();
}

#[test]
fn a_stop_at_time_outlives_a_signal_that_came_before_it() {
    let dir = scratch("stop_at");
    let mut args = run_args(&dir);
    args.extend(["--stop-at".into(), "6000".into()]);
    let mut child = granular().args(&args).spawn().unwrap();
    let mut moments = Moments(rand::SeedableRng::seed_from_u64(1));
    assert!(kill_later(&mut child, &dir, Duration::from_millis(200), &mut moments, "-TERM"), "the run ended first");
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(143), "{}", String::from_utf8_lossy(&o.stderr));
    // The resumed run still stops at 6000, then a second resume runs to the end.
    let o = granular().args(["resume", dir.to_str().unwrap()]).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && stderr.contains("stopped at t = 6000.000000"), "{stderr}");
    assert!(!dir.join("summary.json").exists());
    let o = granular().args(["resume", dir.to_str().unwrap()]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(dir.join("summary.json").exists());
    std::fs::remove_dir_all(dir).unwrap();
}

/// A progress that asks the run to stop at its `after`-th segment, as a host with its own signal handling does
/// (the Python module answers `interrupted` from Python's Ctrl-C).
struct StopAfter {
    after: usize,
    asked: usize,
}
impl granular::driver::Progress for StopAfter {
    fn interrupted(&mut self) -> Option<i32> {
        self.asked += 1;
        (self.asked >= self.after).then_some(2)
    }
}

#[test]
fn a_progress_that_asks_to_stop_interrupts_like_sigint_and_resume_finishes_the_same_run() {
    use granular::config::Scene;
    use granular::driver::{self, Checkpointing, LogLines, RunError};
    let scene_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/vibrated_bed.toml");
    let scene = Scene::load(&scene_path, &["run.time=600".into()]).unwrap();
    let (cut, whole) = (scratch("progress_cut"), scratch("progress_whole"));
    let run = |out: &Path, progress: &mut dyn driver::Progress| {
        driver::Run { scene: &scene, out, scene_path: &scene_path, checkpointing: Checkpointing::default() }
            .start(progress)
    };
    let stopped = run(&cut, &mut StopAfter { after: 50, asked: 0 });
    assert!(matches!(&stopped, Err(RunError::Interrupted { signal: 2, line }) if line.contains("SIGINT")));
    assert!(cut.join("checkpoint.bin").exists() && !cut.join("summary.json").exists());
    let resumed = driver::resume(&cut, &mut LogLines("cut".into())).unwrap().summary.unwrap();
    let straight = run(&whole, &mut LogLines("whole".into())).unwrap().summary.unwrap();
    assert_eq!(resumed.events, straight.events);
    assert_eq!(resumed.kinetic_energy.to_bits(), straight.kinetic_energy.to_bits());
    assert_eq!(std::fs::read(cut.join("samples.csv")).unwrap(), std::fs::read(whole.join("samples.csv")).unwrap());
}

#[test]
fn a_saved_simulation_and_a_runs_checkpoint_load_back_as_simulations() {
    use granular::config::Scene;
    use granular::driver::{self, Checkpointing};
    use granular::scene::AnySimulation;
    let scene_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/vibrated_bed.toml");
    let scene = Scene::load(&scene_path, &[]).unwrap();
    let dir = scratch("simulation_file");
    std::fs::create_dir_all(&dir).unwrap();
    let state = |s: &AnySimulation| (0..s.view().len()).map(|i| s.view().state_of(i)).collect::<Vec<_>>();

    let mut straight = AnySimulation::build(&scene).unwrap();
    straight.run(50.0, u64::MAX);
    let mut sim = AnySimulation::build(&scene).unwrap();
    sim.run(20.0, u64::MAX);
    driver::save_simulation(&dir.join("sim.bin"), &scene, &sim).unwrap();
    let (again, mut loaded) = driver::load_simulation(&dir.join("sim.bin")).unwrap();
    assert_eq!(
        again.to_toml().lines().filter(|l| !l.starts_with('#')).collect::<Vec<_>>().join("\n").trim(),
        scene.to_toml().lines().filter(|l| !l.starts_with('#')).collect::<Vec<_>>().join("\n").trim()
    );
    assert_eq!(loaded.view().time(), 20.0);
    loaded.run(50.0, u64::MAX);
    assert_eq!(state(&loaded), state(&straight), "continued bit for bit");

    // A run stopped at t = 20 hands its engine over too (the folder or its checkpoint.bin).
    let out = dir.join("run");
    let checkpointing = Checkpointing { stop_at: Some(20.0), ..Checkpointing::default() };
    driver::Run { scene: &scene, out: &out, scene_path: &scene_path, checkpointing }
        .start(&mut driver::LogLines("run".into()))
        .unwrap();
    for path in [out.clone(), out.join("checkpoint.bin")] {
        let (_, mut from_run) = driver::load_simulation(&path).unwrap();
        assert_eq!(from_run.view().time(), 20.0);
        from_run.run(50.0, u64::MAX);
        assert_eq!(state(&from_run), state(&straight));
    }

    // Snapshots in the format the extension names; anything else is refused naming the path.
    for ext in ["xyz", "vtp", "vtu", "gsd"] {
        driver::write_snapshot(&dir.join(format!("s.{ext}")), straight.view()).unwrap();
    }
    let gsd = granular::output::gsd::read(&dir.join("s.gsd")).unwrap();
    assert_eq!(gsd.len(), 1);
    let n = gsd[0].iter().find(|c| c.name == "particles/N").unwrap().values();
    assert_eq!(n, [40.0]);
    let xyz = std::fs::read_to_string(dir.join("s.xyz")).unwrap();
    assert!(xyz.starts_with("40\n") && xyz.contains("Time=5.00000000000000000e1"));
    assert!(std::fs::read_to_string(dir.join("s.vtp")).unwrap().contains("<VTKFile"));
    let err = driver::write_snapshot(&dir.join("s.png"), straight.view()).unwrap_err().to_string();
    assert!(err.contains("s.png") && err.contains(".xyz, .vtp, .vtu or .gsd"), "{err}");
    // Garbage is a clear error, not a panic.
    std::fs::write(dir.join("junk.bin"), b"not a checkpoint").unwrap();
    let err = driver::load_simulation(&dir.join("junk.bin")).unwrap_err().to_string();
    assert!(err.contains("checkpoint"), "{err}");
}
