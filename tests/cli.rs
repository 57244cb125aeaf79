//! The command line end to end: `run` writes the promised files and fields, `config show` round-trips, `--set`
//! overrides reach the run.

use std::path::{Path, PathBuf};
use std::process::Command;

fn granular(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_granular")).args(args).output().unwrap()
}

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples").join(name).display().to_string()
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("granular-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn run_writes_summary_and_ovito_readable_snapshots() {
    let out = scratch("run");
    let o = granular(&[
        "run",
        &example("equilibrium.toml"),
        "--out",
        out.to_str().unwrap(),
        "--set",
        "run.time=20",
        "--set",
        "run.snapshot_every=10",
        "--set",
        "run.equilibrate=5",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "particles",
        "sim_time",
        "wall_seconds",
        "events_per_second",
        "kinetic_energy",
        "temperature",
        "compressibility",
        "max_overlap",
        "observables",
    ] {
        assert!(s.get(key).is_some(), "summary lacks {key}");
    }
    for key in ["total", "pair", "boundary", "cell"] {
        assert!(s["events"][key].as_u64().is_some(), "events.{key}");
    }
    assert_eq!(s["particles"], 1024);
    assert!((s["sim_time"].as_f64().unwrap() - 20.0).abs() < 1e-9);
    // Elastic: the temperature stays at its initial value 1 (kinetic energy exactly conserved).
    assert!((s["temperature"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    assert!(s["max_overlap"].as_f64().unwrap() < 1e-10);
    assert!(s["observables"]["compressibility"]["stderr"].as_f64().unwrap() > 0.0);
    let mut snaps: Vec<String> = std::fs::read_dir(out.join("snapshots"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    snaps.sort();
    // Snapshots at t = 0, 10, 20: extended XYZ, VTK PolyData and UnstructuredGrid, and the ParaView collection.
    let mut expected: Vec<String> = (0..3)
        .flat_map(|k| ["vtp", "vtu", "xyz"].map(|ext| format!("snap_{k:06}.{ext}")))
        .chain(["snapshots.pvd".to_string()])
        .collect();
    expected.sort();
    assert_eq!(snaps, expected);
    let pvd = std::fs::read_to_string(out.join("snapshots/snapshots.pvd")).unwrap();
    assert_eq!(pvd.matches("<DataSet ").count(), 3, "{pvd}");
    let frame = std::fs::read_to_string(out.join("snapshots/snap_000001.xyz")).unwrap();
    let header = frame.lines().nth(1).unwrap();
    for field in ["Time=1.0", "PairCollisions=", "Properties=id:I:1:pos:R:3:velo:R:3:radius:R:1", "Lattice="] {
        assert!(header.contains(field), "header lacks {field}: {header}");
    }
    assert_eq!(frame.lines().count(), 2 + 1024);
    // The resolved config written beside the results is itself a valid scene.
    let again = granular(&["config", "show", out.join("config.toml").to_str().unwrap()]);
    assert!(again.status.success());
}

#[test]
fn config_show_is_a_valid_input_and_a_fixed_point() {
    let first = granular(&["config", "show", &example("cooling.toml"), "--set", "particles.0.count=100"]);
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let text = String::from_utf8(first.stdout).unwrap();
    assert!(text.contains("count = 100") && text.contains("restitution = 0.9"), "{text}");
    let dir = scratch("show");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("shown.toml");
    std::fs::write(&path, &text).unwrap();
    let second = granular(&["config", "show", path.to_str().unwrap()]);
    assert_eq!(String::from_utf8(second.stdout).unwrap(), text);
}

#[test]
fn same_seed_same_trajectory() {
    let run = |name: &str| {
        let out = scratch(name);
        let o = granular(&[
            "run",
            &example("cooling.toml"),
            "--out",
            out.to_str().unwrap(),
            "--set",
            "run.time=50",
            "--set",
            "particles.0.placement=\"random\"",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(out.join("snapshots/snap_000001.xyz")).unwrap()
    };
    let (a, b) = (run("seed-a"), run("seed-b"));
    assert!(a == b, "same seed gave different snapshots");
}

#[test]
fn config_show_prints_the_vibrated_box_derivation() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml");
    let show = |set: &[&str]| {
        let mut args = vec!["config", "show", scene.to_str().unwrap()];
        args.extend(set);
        let o = granular(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    // The default reading: aω = U₀ = √(0.75 T_ref), a = U₀/ω.
    let text = show(&[]);
    for needle in [
        "wall_velocity = \"amplitude\"",
        "discs = 624",
        "e = 0.569880",
        "T_ref = 10.199976",
        "U₀ = 2.765860",
        "aω = 2.765860",
        "ω = 31.311251",
        "a = 0.088334",
    ] {
        assert!(text.contains(needle), "missing {needle} in:\n{text}");
    }
    assert!(text.contains("type = \"vibrating_base\"") && text.contains("restitution = 0.5698"));
    assert!(text.contains("amplitude = 0.08833"), "the base table carries a:\n{text}");
    // The rms reading: aω = √2 U₀, the same e.
    let text = show(&["--set", "scenario.wall_velocity=\"rms\""]);
    for needle in ["wall_velocity = \"rms\"", "e = 0.569880", "aω = 3.911517", "a = 0.124924"] {
        assert!(text.contains(needle), "missing {needle} in:\n{text}");
    }
    // The rms drive with the loss doubled, ε = πNσ(1 − e²)/(4√2): only for ε ≤ 0.555, so not at the paper's 0.75.
    let text = show(&["--set", "scenario.wall_velocity=\"rms_corrected_e\"", "--set", "scenario.epsilon=0.5"]);
    for needle in ["wall_velocity = \"rms_corrected_e\"", "e = 0.315727", "U₀ = 2.258315", "aω = 3.193740"] {
        assert!(text.contains(needle), "missing {needle} in:\n{text}");
    }
    let o =
        granular(&["config", "show", scene.to_str().unwrap(), "--set", "scenario.wall_velocity=\"rms_corrected_e\""]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.code() == Some(2) && err.contains("scenario.epsilon") && err.contains("0.555"), "{err}");
}

#[test]
fn bench_quick_writes_the_promised_json_fields() {
    let dir = scratch("bench");
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("bench.json");
    let o = granular(&["bench", "--quick", "--json", json.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows: Vec<serde_json::Value> = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(rows.len() >= 11, "{} workloads", rows.len());
    for row in &rows {
        for key in [
            "workload",
            "particles",
            "collisions_per_second",
            "events_per_second",
            "sim_time_per_second",
            "bytes_per_particle",
            "cell_crossings_per_collision",
            "ns_per_event",
        ] {
            assert!(row.get(key).is_some(), "{key} missing in {row}");
        }
        let rate = row["events_per_second"].as_f64().unwrap();
        assert!(rate > 0.0);
        // ns_per_event is the same throughput, inverted.
        let ns = row["ns_per_event"].as_f64().unwrap();
        assert!((ns * rate / 1e9 - 1.0).abs() < 1e-9, "{ns} ns per event at {rate} events/s");
        assert!(row["cell_crossings_per_collision"].as_f64().unwrap() >= 0.0);
    }
}

#[test]
fn convergence_reports_error_against_run_time() {
    let dir = scratch("convergence");
    let o = granular(&[
        "convergence",
        &example("vibrated_bed.toml"),
        "--out",
        dir.to_str().unwrap(),
        "--set",
        "run.time=600",
        "--set",
        "run.equilibrate=50",
        "--set",
        "run.sample_every=0.25",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("convergence.csv")).unwrap();
    assert!(csv.starts_with("observable,samples,sim_time,wall_seconds,mean,stderr,relative_stderr,tau_int_samples"));
    let temperature: Vec<Vec<f64>> = csv
        .lines()
        .filter(|l| l.starts_with("temperature,"))
        .map(|l| l.split(',').skip(1).map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(temperature.len() >= 4, "{csv}");
    // Longer prefixes cover more simulated and wall time, and every error bar and τ_int is finite.
    for w in temperature.windows(2) {
        assert!(w[1][1] > w[0][1] && w[1][2] >= w[0][2]);
    }
    assert!(temperature.iter().all(|r| r[4].is_finite() && r[4] > 0.0 && r[6].is_finite()));
    assert!(std::fs::read_to_string(dir.join("convergence.svg")).unwrap().contains("<svg"));
    assert!(String::from_utf8_lossy(&o.stdout).contains("1% needs"));
}

#[test]
fn work_precision_quick_compares_every_approximation_with_its_reference() {
    let dir = scratch("work_precision");
    let o = granular(&["work-precision", "--quick", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("work_precision.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 14, "{csv}");
    for row in rows {
        let f: Vec<&str> = row.split(',').collect();
        let t: f64 = f[3].parse().unwrap();
        assert!(t > 5.0 && t < 50.0, "bed temperature {t} in {row}");
        assert!(f[11].parse::<f64>().unwrap() > 0.0, "cost in {row}");
    }
}

#[test]
fn stress_reports_each_case_and_fails_on_a_failed_one() {
    let out = scratch("stress");
    let out = out.to_str().unwrap();
    let o = granular(&["stress", "--quick", "--filter", "single disc", "--out", out]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("a single disc, periodic"));
    // A filter that selects the unguarded collapse: it must stop with the collapse error, which is its expectation.
    let o = granular(&["stress", "--quick", "--filter", "no guard", "--out", out]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("inelastic collapse at t ="));
}

/// The paper's box (vibrating base with its clock phase, TC rule, box observer) stopped half-way and resumed
/// gives the same files, bit for bit, as the uninterrupted run.
#[test]
fn stop_and_resume_is_bit_identical_to_an_uninterrupted_run() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml");
    let common = [
        "--set",
        "scenario.width=104",
        "--set",
        "run.time=400",
        "--set",
        "run.equilibrate=50",
        "--set",
        "run.snapshot_every=100",
        "--set",
        "run.sample_every=1",
    ];
    let (a, b) = (scratch("resume_a"), scratch("resume_b"));
    let run = |dir: &Path, extra: &[&str]| {
        let mut args = vec!["run", scene.to_str().unwrap(), "--out", dir.to_str().unwrap()];
        args.extend_from_slice(&common);
        args.extend_from_slice(extra);
        let o = granular(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    run(&a, &["--checkpoint-every", "60"]);
    run(&b, &["--stop-at", "173.5"]);
    assert!(!b.join("summary.json").exists(), "a stopped run has no summary yet");
    assert!(b.join("checkpoint.bin").exists());
    let o = granular(&["resume", b.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["samples.csv", "columns.csv", "spacetime.csv", "snapshots/snap_000002.xyz", "snapshots/snap_000004.xyz"] {
        assert_eq!(std::fs::read(a.join(f)).unwrap(), std::fs::read(b.join(f)).unwrap(), "{f} differs");
    }
    let load = |d: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap()
    };
    let (sa, sb) = (load(&a), load(&b));
    for key in ["events", "sim_time", "kinetic_energy", "potential_energy", "energy_balance", "observables"] {
        assert_eq!(sa[key], sb[key], "{key}");
    }
}

#[test]
fn sweep_shards_cover_every_run_once_and_results_do_not_depend_on_threads() {
    let sweep = example("sweep.toml");
    let list = |extra: &[&str]| -> Vec<String> {
        let mut args = vec!["sweep", sweep.as_str(), "--list"];
        args.extend_from_slice(extra);
        let o = granular(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).lines().map(|l| l.to_string()).collect()
    };
    let all = list(&[]);
    assert_eq!(all.len(), 8, "2 ε × 2 bases × 2 replicas");
    let mut union: Vec<String> = (0..3).flat_map(|i| list(&["--shard", &format!("{i}/3")])).collect();
    union.sort();
    let mut expected = all.clone();
    expected.sort();
    assert_eq!(union, expected, "the shards partition the sweep");
    // Slurm's array variables pick the shard when no flag is given.
    let o = Command::new(env!("CARGO_BIN_EXE_granular"))
        .args(["sweep", sweep.as_str(), "--list"])
        .env("SLURM_ARRAY_TASK_ID", "2")
        .env("SLURM_ARRAY_TASK_COUNT", "3")
        .output()
        .unwrap();
    assert_eq!(String::from_utf8_lossy(&o.stdout).lines().collect::<Vec<_>>(), list(&["--shard", "2/3"]));

    let (one, two) = (scratch("sweep_1thread"), scratch("sweep_2threads"));
    for (dir, threads) in [(&one, "1"), (&two, "2")] {
        let o = granular(&["sweep", sweep.as_str(), "--out", dir.to_str().unwrap(), "--threads", threads]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let o = granular(&["collect", dir.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    for k in 0..8 {
        let f = format!("run_{k:05}/samples.csv");
        assert_eq!(std::fs::read(one.join(&f)).unwrap(), std::fs::read(two.join(&f)).unwrap(), "{f}");
        assert!(one.join(format!("run_{k:05}/done.json")).exists());
    }
    // The collected tables agree in every column but the wall time.
    let table = |d: &PathBuf| -> Vec<serde_json::Value> {
        let mut t: Vec<serde_json::Value> =
            serde_json::from_str(&std::fs::read_to_string(d.join("collected.json")).unwrap()).unwrap();
        for row in &mut t {
            row.as_object_mut().unwrap().remove("wall_seconds");
        }
        t
    };
    assert_eq!(table(&one), table(&two));
    assert_eq!(table(&one).len(), 8);
    // A re-launch finds every run done.
    let o = granular(&["sweep", sweep.as_str(), "--out", one.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("8 already done, 0 to run"));
    // Each run's folder has its signac state point: replicas innermost.
    let sp: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(one.join("run_00003/signac_statepoint.json")).unwrap()).unwrap();
    assert_eq!((sp["replica"].as_u64(), sp["master_seed"].as_u64()), (Some(1), Some(2026)), "{sp}");
}

/// `layout = "signac"`: the runs are a signac workspace, each folder its state point's job id (the id's formula is
/// checked against signac's own in studies::signac; CI opens the project with signac itself), and collect reads it.
#[test]
fn a_sweep_laid_out_as_a_signac_workspace_names_its_folders_by_job_id_and_collects() {
    let dir = scratch("sweep_signac");
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(example("sweep.toml")).unwrap();
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml");
    let text = text
        .replace(
            "scene = \"../scenes/paper.toml\"",
            &format!("scene = {:?}\nlayout = \"signac\"", scene.display().to_string()),
        )
        .replace("run.time=20000.0", "run.time=2000.0");
    let file = dir.join("sweep.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.join("out");
    let (file, out_dir) = (file.to_str().unwrap(), out.to_str().unwrap());
    // `--init` makes the folders with their state points and runs nothing; `--only` runs the folders named (as row
    // passes them), and the plain sweep the rest.
    let o = granular(&["sweep", file, "--out", out_dir, "--init"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut ids: Vec<String> = std::fs::read_dir(out.join("workspace"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    ids.sort();
    assert_eq!(ids.len(), 8);
    assert!(!out.join("workspace").join(&ids[0]).join("summary.json").exists(), "--init ran a run");
    let two = out.join("workspace").join(&ids[1]).display().to_string();
    let o = granular(&["sweep", file, "--out", out_dir, "--only", &ids[0], &two]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("2 run(s), 0 already done, 2 to run"));
    let o = granular(&["sweep", file, "--out", out_dir, "--only", "run_00000"]);
    assert_eq!(o.status.code(), Some(2), "a folder not of this layout is refused");
    assert!(String::from_utf8_lossy(&o.stderr).contains("`--only` = run_00000"));
    let o = granular(&["sweep", file, "--out", out_dir, "--threads", "2"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("8 run(s), 2 already done, 6 to run"));
    assert_eq!(std::fs::read_to_string(out.join(".signac/config")).unwrap(), "schema_version = 2\n");
    let mut points = vec![];
    for e in std::fs::read_dir(out.join("workspace")).unwrap().map(Result::unwrap) {
        let sp: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(e.path().join("signac_statepoint.json")).unwrap()).unwrap();
        assert_eq!(e.file_name().to_string_lossy(), granular_app::studies::signac::job_id(&sp));
        assert!(e.path().join("done.json").exists() && e.path().join("summary.json").exists());
        points.push((
            sp["scenario"]["epsilon"].to_string(),
            sp["scenario"]["base"]["type"].to_string(),
            sp["replica"].clone(),
        ));
    }
    points.sort_by_key(|p| format!("{p:?}"));
    points.dedup();
    assert_eq!(points.len(), 8, "2 ε × 2 bases × 2 replicas, each its own job: {points:?}");
    let o = granular(&["collect", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(out.join("collected.json")).unwrap()).unwrap();
    assert_eq!(table.iter().map(|r| r["run"].as_u64().unwrap()).collect::<Vec<_>>(), (0..8).collect::<Vec<_>>());
}

#[test]
fn audit_finds_overlaps_and_discs_outside_walls_and_passes_clean_runs() {
    let dir = scratch("audit");
    // A clean run audited live every 500 events, then its snapshot audited against its scene.
    let o = granular(&[
        "run",
        &example("vibrated_bed.toml"),
        "--out",
        dir.to_str().unwrap(),
        "--set",
        "run.time=100",
        "--set",
        "run.snapshot_every=50",
        "--audit-every",
        "500",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let snap = dir.join("snapshots/snap_000001.xyz");
    let o = granular(&["audit", snap.to_str().unwrap(), "--scene", &example("vibrated_bed.toml")]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("overlapping pairs beyond 1e-9 σ: 0"));
    // Move disc 0 onto disc 1 and below the base: both findings, exit code 2.
    let text = std::fs::read_to_string(&snap).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let second: Vec<String> = lines[3].split_whitespace().map(String::from).collect();
    let mut first: Vec<String> = lines[2].split_whitespace().map(String::from).collect();
    first[1] = second[1].clone();
    first[2] = second[2].clone();
    lines[2] = first.join(" ");
    let mut third: Vec<String> = lines[4].split_whitespace().map(String::from).collect();
    third[2] = "-3.0".into();
    lines[4] = third.join(" ");
    let bad = dir.join("bad.xyz");
    std::fs::write(&bad, lines.join("\n") + "\n").unwrap();
    let o = granular(&["audit", bad.to_str().unwrap(), "--scene", &example("vibrated_bed.toml")]);
    assert_eq!(o.status.code(), Some(2));
    let report = String::from_utf8_lossy(&o.stdout);
    assert!(report.contains("discs 0 and 1 overlap by 1.000e0 σ"), "{report}");
    assert!(report.contains("disc 2 is") && report.contains("beyond vibrating_base"), "{report}");
}
