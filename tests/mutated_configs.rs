//! Valid scene files mutated at random (values replaced by extreme or wrong-typed ones, lines dropped or
//! duplicated, keys renamed): every outcome must be a clean error (exit code 2 with a message) or a valid run with
//! finite results — never a panic, a hang or a NaN.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const SCENES: [&str; 6] = [
    "examples/equilibrium.toml",
    "examples/cooling.toml",
    "examples/thermal_walls.toml",
    "examples/hopper.toml",
    "examples/vibrated_bed.toml",
    "scenes/paper.toml",
];
const REPLACEMENTS: [&str; 14] =
    ["-1", "0", "1e300", "-1e300", "nan", "inf", "\"x\"", "[]", "{}", "1e-300", "3", "true", "[1e9, 1e9]", "0.5"];
const MUTANTS_PER_SCENE: usize = 60;
const TIME_LIMIT: Duration = Duration::from_secs(30);

fn mutate(text: &str, rng: &mut granular::types::SimRng) -> String {
    let mut next = move || rand::RngExt::random::<u64>(rng);
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for _ in 0..1 + next() % 3 {
        let k = (next() % lines.len() as u64) as usize;
        match next() % 4 {
            // A value replaced.
            0 | 1 => {
                if let Some((key, _)) = lines[k].split_once('=') {
                    let v = REPLACEMENTS[(next() % REPLACEMENTS.len() as u64) as usize];
                    lines[k] = format!("{key}= {v}");
                }
            }
            // A line dropped or duplicated.
            2 => {
                if next() % 2 == 0 {
                    lines.remove(k);
                } else {
                    let l = lines[k].clone();
                    lines.insert(k, l);
                }
            }
            // A key renamed.
            _ => {
                if let Some((key, v)) = lines[k].split_once('=') {
                    lines[k] = format!("{}x ={v}", key.trim_end());
                }
            }
        }
        if lines.is_empty() {
            break;
        }
    }
    lines.join("\n") + "\n"
}

#[test]
fn mutated_scenes_end_in_a_clean_error_or_a_finite_run() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("granular-mutants-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng: granular::types::SimRng = rand::SeedableRng::seed_from_u64(0x2545_F491_4F6C_DD1D);
    let (mut errors, mut runs) = (0, 0);
    for scene in SCENES {
        let text = std::fs::read_to_string(root.join(scene)).unwrap();
        for m in 0..MUTANTS_PER_SCENE {
            let mutant = mutate(&text, &mut rng);
            // Beside the original, so relative paths (xyz placements) resolve the same way.
            let path = root.join(scene).with_file_name(format!(".mutant_{}_{m}.toml", std::process::id()));
            std::fs::write(&path, &mutant).unwrap();
            let out = dir.join(format!("{m}"));
            let mut child = Command::new(env!("CARGO_BIN_EXE_granular"))
                .args(["run", path.to_str().unwrap(), "--out", out.to_str().unwrap()])
                .args(["--set", "run.events=20000", "--set", "run.snapshot_every=1e300"])
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            let start = Instant::now();
            let status = loop {
                if let Some(s) = child.try_wait().unwrap() {
                    break Some(s);
                }
                if start.elapsed() > TIME_LIMIT {
                    child.kill().unwrap();
                    break None;
                }
                std::thread::sleep(Duration::from_millis(5));
            };
            let stderr = std::io::read_to_string(child.stderr.take().unwrap()).unwrap();
            std::fs::remove_file(&path).unwrap();
            let status = status.unwrap_or_else(|| panic!("hang (over {TIME_LIMIT:?}) on mutant of {scene}:\n{mutant}"));
            assert!(!stderr.contains("panicked"), "panic on mutant of {scene}:\n{mutant}\n{stderr}");
            match status.code() {
                Some(0) => {
                    runs += 1;
                    let s: serde_json::Value =
                        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
                    assert_eq!(s["finite"], true, "non-finite state on mutant of {scene}:\n{mutant}");
                    assert!(s["kinetic_energy"].as_f64().is_some_and(f64::is_finite), "{mutant}");
                }
                Some(2) => {
                    errors += 1;
                    assert!(stderr.starts_with("error: "), "unclear error on mutant of {scene}:\n{mutant}\n{stderr}");
                }
                other => panic!("exit {other:?} on mutant of {scene}:\n{mutant}\n{stderr}"),
            }
        }
    }
    eprintln!("{} mutants: {runs} ran, {errors} refused with a clean error", runs + errors);
    assert!(runs > 0 && errors > 0, "the mutations should produce both outcomes");
}
