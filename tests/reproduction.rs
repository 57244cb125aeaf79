//! `granular reproduce --quick` end to end, from one reference launch that both tests read: the report has a row
//! per claim with its plots and data, and a second launch interrupted by SIGTERM mid-way and run again continues
//! its cases from their checkpoints and reports the same numbers, file for file. (One reference run instead of one
//! per test: the quick reproduction is the suite's costliest command.)
#![cfg(unix)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("granular-reproduction-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn granular() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_granular"));
    c.stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

/// The reference launch, `reproduce --quick --format png`, run once by whichever test asks first.
fn reference() -> &'static Path {
    static OUT: OnceLock<PathBuf> = OnceLock::new();
    OUT.get_or_init(|| {
        let out = scratch("reference");
        let o = granular()
            .args(["reproduce", "--quick", "--format", "png", "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out
    })
}

/// Each test calls this when done with the reference; the last one removes it (a failed test leaves it to look at).
fn release(out: &Path) {
    static USERS: AtomicUsize = AtomicUsize::new(2);
    if USERS.fetch_sub(1, Ordering::SeqCst) == 1 {
        std::fs::remove_dir_all(out).unwrap();
    }
}

#[test]
fn quick_reproduction_writes_a_row_per_claim_and_its_plots() {
    let out = reference();
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    // A row per claim in the side-by-side table and in each reading's table, every verdict one of four words.
    for claim in 1..=12 {
        let rows: Vec<&str> = report.lines().filter(|l| l.starts_with(&format!("| {claim} |"))).collect();
        assert_eq!(rows.len(), 3, "claim {claim}: {rows:?}");
        for row in rows {
            let cells: Vec<&str> = row.trim_matches('|').split(" | ").map(str::trim).collect();
            for v in &cells[cells.len() - 1..] {
                assert!(
                    ["reproduced", "**not reproduced**", "undecided", "shown"].contains(v),
                    "claim {claim}: verdict {v:?}"
                );
            }
        }
    }
    assert!(report.contains("## Criteria") && report.find("## Criteria") < report.find("## Verdicts"));
    // Claim 6's why, per reading: the thermal base's low-q structure factor beside the uniform and separated beds'.
    assert_eq!(report.matches("claim 6, what the detector counts").count(), 2, "{report}");
    // Claim 1's run-length why, per reading: the ramps down and up at each ε and the waiting times.
    assert_eq!(report.matches("claim 1, run length").count(), 2, "{report}");
    // Claims 7 and 12's why, per reading: how far and how slowly the interface moves; the uniform bed against the
    // isothermal gas at its own temperature.
    assert_eq!(report.matches("claim 7, the interface").count(), 2, "{report}");
    assert_eq!(report.matches("claim 12: the uniform bed at ε = 0.2 has T =").count(), 2, "{report}");
    assert!(
        out.join("amplitude/hysteresis/hysteresis.csv").exists() && out.join("rms/hysteresis/waiting.csv").exists()
    );
    // Claims 6 and 8's why lines, per reading: the correlation length against W, the flux's local exponents.
    assert_eq!(report.matches("claim 6, the correlation length against W").count(), 2, "{report}");
    assert_eq!(report.matches("claim 8 (W = 52, e and drive of Nσ = 1): local exponents").count(), 2, "{report}");
    // Every row that is not reproduced has a why line naming its claim under its reading.
    let why = &report[report.find("## Why").expect("a why section")..];
    let names = |line: &str, n: usize| {
        let lower = line.to_lowercase();
        lower.match_indices("claim").any(|(i, _)| {
            let rest = lower[i + 5..].trim_start_matches('s').trim_start();
            let list: String = rest.chars().take_while(|c| c.is_ascii_digit() || *c == ',' || *c == ' ').collect();
            list.split(',').any(|x| x.trim() == n.to_string())
        })
    };
    let side_by_side = &report[report.find("Verdicts, side by side").unwrap()..];
    for claim in 1..=12 {
        let row = side_by_side.lines().find(|l| l.starts_with(&format!("| {claim} |"))).unwrap();
        let cells: Vec<&str> = row.trim_matches('|').split(" | ").map(str::trim).collect();
        for (reading, verdict) in ["amplitude", "rms"].iter().zip(&cells[cells.len() - 2..]) {
            if *verdict == "**not reproduced**" || *verdict == "undecided" {
                let head = format!("- **{reading}**");
                assert!(
                    why.lines().any(|l| l.starts_with(&head) && names(l, claim)),
                    "claim {claim} is {verdict} under {reading} without a why line:\n{why}"
                );
            }
        }
    }
    // The paper's Fig. 1: the bed near each wall, discs drawn.
    for reading in ["amplitude", "rms"] {
        for side in ["left", "right"] {
            let svg = std::fs::read_to_string(out.join(reading).join(format!("fig1_{side}.svg"))).unwrap();
            assert!(svg.matches("<circle").count() > 10, "{reading} {side}");
            // --format png: the same picture as a PNG beside it (decoded in tests/render.rs).
            let png = std::fs::read(out.join(reading).join(format!("fig1_{side}.png"))).unwrap();
            assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"), "{reading} {side}");
        }
        // The bed over the reference run as a looping GIF, decoded frame by frame: nine snapshots.
        let file = std::fs::File::open(out.join(reading).join("bed_movie.gif")).unwrap();
        let mut decoder = gif::DecodeOptions::new().read_info(file).unwrap();
        let mut frames = 0;
        while let Some(frame) = decoder.read_next_frame().unwrap() {
            assert_eq!(frame.delay, 50, "2 frames per second");
            frames += 1;
        }
        assert_eq!(frames, 9, "{reading}: one frame per snapshot, t = 0 … the run's end in eighths");
    }
    // Every plot comes with its data: a CSV of the same name with a header and a row per plotted value, for
    // each reading (and the default reading's at the top).
    for dir in [out.to_path_buf(), out.join("amplitude"), out.join("rms")] {
        for plot in [
            "scaled_density",
            "order_vs_epsilon",
            "pair_distribution",
            "velocity_distribution",
            "spacetime",
            "spectrum",
            "welch_map",
            "interface",
            "flux",
            "regions_vs_width",
            "regions_over_time",
            "homogeneous_profile",
            "homogeneous_temperature",
        ] {
            let svg = std::fs::read_to_string(dir.join(format!("{plot}.svg"))).unwrap();
            assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{plot}");
            let csv = std::fs::read_to_string(dir.join(format!("{plot}.csv"))).unwrap();
            let mut lines = csv.lines();
            let columns = lines.next().unwrap().split(',').count();
            assert!(columns == 3 || columns == 4, "{plot}.csv header");
            let rows: Vec<&str> = lines.collect();
            assert!(rows.len() >= 2, "{plot}.csv has {} rows", rows.len());
            for row in rows {
                let value = row.split(',').nth(2).unwrap();
                assert!(value.parse::<f64>().is_ok(), "{plot}.csv: {row}");
            }
        }
    }
    // Every case has its replicas, each with the box observer's error bars.
    for reading in ["amplitude", "rms"] {
        for r in 0..2 {
            let path = out.join(format!("{reading}/above/r{r}/summary.json"));
            let summary: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
            assert!(summary["observables"]["box"]["order_parameter"]["stderr"].as_f64().unwrap() > 0.0);
        }
    }
    release(out);
}

#[test]
fn an_interrupted_reproduction_continues_its_cases_and_reports_the_same_numbers() {
    let (a, b) = (reference(), scratch("reproduce_killed"));
    let reproduce = |out: &Path| {
        let mut c = granular();
        c.args(["reproduce", "--quick", "--format", "png", "--out", out.to_str().unwrap()]);
        c
    };

    let child = reproduce(&b).spawn().unwrap();
    let start = Instant::now();
    while !b.join("amplitude/above/r0/config.toml").exists() && start.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    // Part-way: the short cases are done, the long ones are running.
    std::thread::sleep(Duration::from_millis(4000));
    Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap();
    let o = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(143), "the reproduction ended before SIGTERM: {stderr}");
    assert!(stderr.contains("interrupted by SIGTERM"), "{stderr}");
    assert!(!b.join("report.md").exists());
    // Every run's folder (reading/case/replica, and the elastic boxes), relative to the output folder.
    fn runs(root: &Path, dir: &Path, found: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                if p.join("done.json").exists() {
                    found.push(p.strip_prefix(root).unwrap().to_path_buf());
                } else {
                    runs(root, &p, found);
                }
            }
        }
    }
    let mut cases = vec![];
    runs(a, a, &mut cases);
    assert!(cases.len() > 40, "{} runs", cases.len());
    let checkpointed = cases.iter().filter(|c| b.join(c).join("checkpoint.bin").exists()).count();
    assert!(checkpointed > 0, "no case was caught mid-run: {stderr}");

    let o = reproduce(&b).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("continuing from its checkpoint"), "{stderr}");
    // The report's numbers, and every file of every case, equal the uninterrupted run's; only the wall time of
    // the launch differs.
    let report = |dir: &Path| {
        let text = std::fs::read_to_string(dir.join("report.md")).unwrap();
        let wall = text.find(" runs in ").unwrap();
        let end = wall + text[wall..].find(" s on this machine").unwrap();
        format!("{}{}", &text[..wall], &text[end..])
    };
    assert_eq!(report(a), report(&b));
    for case in &cases {
        for f in [
            "samples.csv",
            "series.csv",
            "columns.csv",
            "flux.csv",
            "welch.csv",
            "spacetime.csv",
            "pair_distribution.csv",
            "done.json",
            "summary.json",
        ] {
            let path = case.join(f);
            if !a.join(&path).exists() {
                continue;
            }
            if f == "summary.json" {
                // Wall-clock fields and the heap held differ between launches; the physics must not.
                let strip = |d: &Path| {
                    let mut v: serde_json::Value =
                        serde_json::from_str(&std::fs::read_to_string(d.join(&path)).unwrap()).unwrap();
                    for k in ["wall_seconds", "events_per_second", "collisions_per_second", "bytes_per_particle"] {
                        v.as_object_mut().unwrap().remove(k);
                    }
                    v
                };
                assert_eq!(strip(a), strip(&b), "{path:?} differs");
                continue;
            }
            assert!(std::fs::read(a.join(&path)).unwrap() == std::fs::read(b.join(&path)).unwrap(), "{path:?} differs");
        }
    }
    std::fs::remove_dir_all(b).unwrap();
    release(a);
}
