//! `granular hysteresis --quick`: both ramps and the waiting-time runs write their named files, and the bed is
//! carried from step to step (each later step starts from the previous step's last snapshot), and a finished folder
//! moved elsewhere continues without running again.

use std::path::Path;
use std::process::Command;

#[test]
fn quick_hysteresis_writes_both_ramps_and_the_waiting_times() {
    let out = std::env::temp_dir().join(format!("granular-hysteresis-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let paper = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_granular"))
        .args(["hysteresis", paper.to_str().unwrap(), "--quick", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("hysteresis.csv")).unwrap();
    assert_eq!(csv.lines().next().unwrap().split(',').count(), 6);
    // Three steps per direction.
    assert_eq!(csv.lines().filter(|l| l.starts_with("down,")).count(), 3);
    assert_eq!(csv.lines().filter(|l| l.starts_with("up,")).count(), 3);
    assert_eq!(std::fs::read_to_string(out.join("waiting.csv")).unwrap().lines().count(), 3);
    // A carried step starts from the previous step's discs, lifted above the base.
    let start = std::fs::read_to_string(out.join("down/r0/step_01_eps_0.75/start.xyz")).unwrap();
    assert_eq!(start.lines().next().unwrap().trim(), "624");
    let config = std::fs::read_to_string(out.join("down/r0/step_01_eps_0.75/config.toml")).unwrap();
    assert!(config.contains("start.xyz"), "{config}");
    // At ε = 1 both ramps hold a dense region in most samples (the paper's bed separates there).
    for line in csv.lines().filter(|l| l.contains(",1,")) {
        let fraction: f64 = line.split(',').nth(2).unwrap().parse().unwrap();
        assert!(fraction > 0.5, "{line}");
    }
    // A finished folder moved elsewhere and launched again makes no run: the carried start is named relative to
    // its step's folder, so every step's recorded config still matches.
    let moved = out.with_extension("moved");
    let _ = std::fs::remove_dir_all(&moved);
    std::fs::rename(&out, &moved).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_granular"))
        .args(["hysteresis", paper.to_str().unwrap(), "--quick", "--out", moved.to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && !stderr.contains("summary in"), "the moved folder ran again:\n{stderr}");
    assert_eq!(std::fs::read_to_string(moved.join("hysteresis.csv")).unwrap(), csv);
    std::fs::remove_dir_all(&moved).unwrap();
}
