//! The `granular` binary on scenes of spheres: a three-component `domain.size` (or a scenario's `dimensions = 3`)
//! runs with the sphere library, `config show` prints the expanded 3D scene, a run of spheres resumes, and a scene
//! that mixes dimensions is refused with exit code 2 and a message naming the key.

use std::path::{Path, PathBuf};
use std::process::Command;

fn granular(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_granular")).args(args).output().unwrap()
}

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples").join(name).display().to_string()
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("granular-spheres-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_scene_of_spheres_runs_shows_and_resumes() {
    let dir = scratch("run");
    let out = dir.join("run");
    let o = granular(&[
        "run",
        &example("hard_spheres.toml"),
        "--out",
        out.to_str().unwrap(),
        "--set",
        "run.time=6",
        "--set",
        "run.equilibrate=2",
        "--stop-at",
        "3",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let o = granular(&["resume", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && err.contains("4000 spheres"), "{err}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let z = summary["observables"]["compressibility"]["mean"].as_f64().unwrap();
    // Criterion (before the run): a short run at φ = 0.45 from the FCC start; Carnahan–Starling's 9.385 within 3%.
    assert!((z / 9.3847 - 1.0).abs() < 0.03, "Z = {z}");
    let snapshot = std::fs::read_to_string(out.join("snapshots").join("snap_000000.xyz")).unwrap();
    assert!(snapshot.lines().nth(1).unwrap().contains("pbc=\"T T T\""), "{snapshot:.300}");

    let o = granular(&["config", "show", &example("vibrated_bed_3d.toml")]);
    let shown = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success() && shown.contains("size = [40.0, 5.0, 60.0]"), "{shown}");
    assert!(shown.contains("normal = [0.0, 0.0, 1.0]"), "{shown}");
}

#[test]
fn a_cooling_scenario_in_three_dimensions_is_a_cube_of_spheres() {
    let dir = scratch("scenario");
    let scene = dir.join("cube.toml");
    std::fs::write(
        &scene,
        "[scenario]\ntype = \"cooling\"\ncount = 500\narea_fraction = 0.1\nrestitution = 0.9\ndimensions = 3\n\
         [run]\ntime = 1.0\n",
    )
    .unwrap();
    let o = granular(&["config", "show", scene.to_str().unwrap()]);
    let shown = String::from_utf8_lossy(&o.stdout);
    let side = (500.0 * std::f64::consts::PI / 0.6f64).cbrt();
    assert!(o.status.success() && shown.contains(&format!("size = [{side}, {side}, {side}]")), "{shown}");
    assert!(shown.contains("periodic = [\"x\", \"y\", \"z\"]"), "{shown}");
}

#[test]
fn a_scene_that_mixes_dimensions_is_refused_naming_the_key() {
    let dir = scratch("bad");
    let cases = [
        // A two-component vector in a scene of spheres.
        ("[domain]\nsize = [10.0, 10.0, 10.0]\ngravity = [0.0, -1.0]\n", "domain.gravity"),
        // A three-component vector in a scene of discs.
        ("[domain]\nsize = [10.0, 10.0]\ngravity = [0.0, 0.0, -1.0]\n", "domain.gravity"),
        // A disc wall shape in a scene of spheres.
        (
            "[domain]\nsize = [10.0, 10.0, 10.0]\n[[boundary]]\ntype = \"segment\"\na = [0.0, 0.0]\nb = [1.0, 0.0]\n",
            "boundary",
        ),
        // Neither two nor three components.
        ("[domain]\nsize = [10.0, 10.0, 10.0, 3.0]\n", "domain.size"),
        // A z axis for discs.
        ("[domain]\nsize = [10.0, 10.0]\nperiodic = [\"x\", \"z\"]\n", "domain.periodic"),
        // A region of the other dimension.
        (
            "[domain]\nsize = [10.0, 10.0, 10.0]\n[[particles]]\ncount = 2\nregion = [[0.0, 0.0], [1.0, 1.0]]\n",
            "particles",
        ),
    ];
    for (k, (text, key)) in cases.iter().enumerate() {
        let file = dir.join(format!("bad{k}.toml"));
        let particles = if text.contains("[[particles]]") { "" } else { "[[particles]]\ncount = 2\n" };
        std::fs::write(&file, format!("{text}{particles}[run]\ntime = 1.0\n")).unwrap();
        for command in [&["config", "show"][..], &["run"][..]] {
            let mut args: Vec<&str> = command.to_vec();
            args.push(file.to_str().unwrap());
            let out = dir.join(format!("out{k}"));
            if command[0] == "run" {
                args.extend(["--out", out.to_str().unwrap()]);
            }
            let o = granular(&args);
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "case {k} ({command:?}): {err}");
            assert!(err.contains(key) && !err.contains("panicked"), "case {k} ({command:?}) names {key}: {err}");
        }
    }
}

#[test]
fn a_grown_start_compresses_to_the_set_radius_and_refuses_bad_keys() {
    let dir = scratch("grow");
    // Discs and spheres: a lattice placed at 0.9 of the radius, melted, grown; the run's snapshot has the set radius.
    let scenes = [
        "[domain]\nsize = [12.0, 12.0]\nperiodic = [\"x\", \"y\"]\n[[particles]]\ncount = 100\nplacement = \"hexagonal\"\n",
        "[domain]\nsize = [6.0, 6.0, 6.0]\nperiodic = [\"x\", \"y\", \"z\"]\n[[particles]]\ncount = 108\nplacement = \"fcc\"\n",
    ];
    for (k, text) in scenes.iter().enumerate() {
        let file = dir.join(format!("grow{k}.toml"));
        std::fs::write(
            &file,
            format!("{text}[grow]\nfrom = 0.9\nmelt = 2.0\nsettle = 0.2\n[run]\ntime = 1.0\nsnapshot_every = 1.0\n"),
        )
        .unwrap();
        let out = dir.join(format!("out{k}"));
        let o = granular(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let snapshot = std::fs::read_to_string(out.join("snapshots").join("snap_000000.xyz")).unwrap();
        let radii: Vec<f64> =
            snapshot.lines().skip(2).map(|l| l.split_whitespace().nth(7).unwrap().parse().unwrap()).collect();
        assert!(!radii.is_empty() && radii.iter().all(|&r| r == 0.5), "scene {k}: radii {:?}", &radii[..3]);
        let o = granular(&["config", "show", file.to_str().unwrap()]);
        assert!(String::from_utf8_lossy(&o.stdout).contains("[grow]\nfrom = 0.9"), "scene {k} shows its [grow]");
        // Bad values, and a growth that cannot finish in its steps.
        let cases: [(&[&str], &str); 4] = [
            (&["grow.from=1.5"], "grow.from"),
            (&["grow.settle=0"], "grow.settle"),
            (&["grow.steps=0"], "grow.steps"),
            // From half the radius, one short step cannot reach it.
            (&["grow.from=0.5", "grow.steps=1", "grow.settle=0.01"], "grow.steps"),
        ];
        for (sets, key) in cases {
            let mut args = vec!["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()];
            for s in sets {
                args.extend(["--set", s]);
            }
            let o = granular(&args);
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "scene {k}, {sets:?}: {err}");
            assert!(err.contains(key) && !err.contains("panicked"), "scene {k}, {sets:?} names {key}: {err}");
        }
    }
}

#[test]
fn a_run_of_spheres_stopped_by_sigint_resumes_to_the_uninterrupted_run() {
    let dir = scratch("sigint");
    let (cut, whole) = (dir.join("cut"), dir.join("whole"));
    let args = |out: &Path| {
        let out = out.to_str().unwrap().to_string();
        vec!["run".to_string(), example("hard_spheres.toml"), "--out".into(), out, "--set".into(), "run.time=60".into()]
    };
    let mut child = Command::new(env!("CARGO_BIN_EXE_granular")).args(args(&cut)).spawn().unwrap();
    // SIGINT a second after the run has written its config (the whole run takes about 5 s here).
    while !cut.join("config.toml").exists() {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_secs(1));
    let killed = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    assert!(!status.success() && cut.join("checkpoint.bin").exists(), "stopped at a checkpoint: {status:?}");
    let o = granular(&["resume", cut.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = Command::new(env!("CARGO_BIN_EXE_granular")).args(args(&whole)).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let read = |d: &Path| std::fs::read_to_string(d.join("samples.csv")).unwrap();
    assert_eq!(read(&cut), read(&whole), "the resumed run's samples are the uninterrupted run's");
}

#[test]
fn convergence_of_a_scene_of_spheres_reports_z_against_run_time() {
    // Criteria (before the run): the 4000 elastic spheres of examples/hard_spheres.toml (FCC at φ = 0.45, melting in
    // the first time units), 12 time units after 2: compressibility among the observables, its standard error
    // shrinking from the shortest prefix to the longest, and the longest prefix's Z within 1% + 3 s.e. of
    // Hansen-Goos's 9.4044 (the virial over 3 N T t: over 2, as for discs, it would read 13.6).
    let dir = scratch("convergence");
    let o = granular(&[
        "convergence",
        &example("hard_spheres.toml"),
        "--out",
        dir.to_str().unwrap(),
        "--set",
        "run.time=14",
        "--set",
        "run.equilibrate=2",
        "--set",
        "run.sample_every=0.05",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("convergence.csv")).unwrap();
    let z: Vec<Vec<f64>> = csv
        .lines()
        .filter(|l| l.starts_with("compressibility,"))
        .map(|l| l.split(',').skip(1).map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(z.len() >= 2, "{csv}");
    let (first, last) = (&z[0], &z[z.len() - 1]);
    assert!(last[4] < first[4], "standard error {} (longest) against {} (shortest)", last[4], first[4]);
    assert!((last[3] - 9.4044).abs() <= 0.01 * 9.4044 + 3.0 * last[4], "Z = {} ± {}", last[3], last[4]);
}

#[test]
fn work_precision_of_spheres_compares_every_approximation_with_its_reference() {
    let dir = scratch("work_precision");
    let o = granular(&["work-precision", "--spheres", "--quick", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("work_precision_spheres.csv")).unwrap();
    assert!(csv.starts_with("group,configuration,reference,temperature,temperature_stderr,height,height_stderr,"));
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 14, "{csv}");
    for row in rows {
        let f: Vec<&str> = row.split(',').collect();
        let (t, h): (f64, f64) = (f[3].parse().unwrap(), f[5].parse().unwrap());
        // The bed is fluidised (T of order (aω)² ≈ 15) and lifted well off its base.
        assert!(t > 2.0 && t < 50.0 && h > 2.0 && h < 60.0, "T = {t}, mean height {h} in {row}");
        assert!(f[11].parse::<f64>().unwrap() > 0.0, "cost in {row}");
    }
    assert!(std::fs::read_to_string(dir.join("work_precision_spheres.md")).unwrap().contains("| exact at ω = 31.3 |"));
}

#[test]
fn the_depth_study_writes_a_row_per_depth_resumes_and_refuses_bad_flags() {
    // Criteria (before the run): on the paper's point in W = 26 (--quick times), one depth D = 1.2: depth.csv has
    // the study's columns and one row, plates (below 3σ), round(Nσ W D) = 31 spheres, a finite temperature and
    // dense fractions in [0, 1]; a second identical command reads its runs back and writes the same file; a depth
    // below 1, one replica, and a scene that already has a depth exit 2 naming the flag or key.
    let dir = scratch("depth");
    let paper = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml").display().to_string();
    let out = dir.join("depth");
    let args = ["depth", &paper, "--quick", "--depths", "1.2", "--width", "26", "--out", out.to_str().unwrap()];
    let o = granular(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("depth.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("depth,plates,particles,temperature,"), "{csv}");
    assert_eq!(lines.len(), 2, "{csv}");
    let row: Vec<&str> = lines[1].split(',').collect();
    assert_eq!((row[0], row[1], row[2]), ("1.2", "true", "31"), "{csv}");
    let value = |k: usize| row[k].parse::<f64>().unwrap();
    assert!(value(3).is_finite() && value(3) > 0.0, "{csv}");
    assert!((0.0..=1.0).contains(&value(5)) && (0.0..=1.0).contains(&value(7)), "{csv}");
    assert!(out.join("depth.svg").exists() && out.join("depth.md").exists());
    let again = granular(&args);
    assert!(again.status.success());
    assert_eq!(std::fs::read_to_string(out.join("depth.csv")).unwrap(), csv, "the runs are read back");
    let deep = dir.join("deep.toml");
    std::fs::write(
        &deep,
        "[scenario]\ntype = \"vibrated_box\"\nn_sigma = 1.0\nepsilon = 0.75\nwidth = 52\ndepth = 5.0\n[run]\ntime = 1.0\n",
    )
    .unwrap();
    let bad_out = dir.join("bad");
    for (flags, key) in [
        (vec!["depth", &paper, "--depths", "0.5"], "--depths"),
        (vec!["depth", &paper, "--replicas", "1"], "--replicas"),
        (vec!["depth", deep.to_str().unwrap()], "scenario.depth"),
    ] {
        let mut flags = flags.clone();
        flags.extend(["--out", bad_out.to_str().unwrap()]);
        let o = granular(&flags);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flags:?}: {err}");
        assert!(err.contains(key), "{flags:?} names {key}: {err}");
    }
}

/// `granular bench --scene` (the head-to-head scripts' timing of one state): exactly the collisions asked, a
/// pressure with its error from the blocks, the same for spheres with neighbour lists (Z within 4 combined
/// standard errors of the cells' run: the same state, independent trajectories), and bad values refused by name.
#[test]
fn bench_times_one_scene_state() {
    let dir = scratch("bench");
    let scene = example("hard_spheres.toml");
    let run = |extra: &[&str], json: &Path| {
        let mut args = vec!["bench", "--scene", &scene];
        let json = json.display().to_string();
        args.extend_from_slice(&["--warmup-time", "2", "--collisions", "60000", "--json", &json]);
        args.extend_from_slice(extra);
        let o = granular(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        assert_eq!(m["collisions_timed"], 60_000);
        assert_eq!(m["particles"], 4000);
        assert!((m["temperature"].as_f64().unwrap() - 1.0).abs() < 1e-9, "elastic: T stays 1");
        (m["compressibility"].as_f64().unwrap(), m["compressibility_stderr"].as_f64().unwrap())
    };
    let (z, e) = run(&[], &dir.join("cells.json"));
    let (zl, el) = run(&["--set", "domain.neighbour_shell=0.3"], &dir.join("lists.json"));
    eprintln!("Z = {z:.4} ± {e:.4} (cells), {zl:.4} ± {el:.4} (lists)");
    assert!(e > 0.0 && (z - zl).abs() < 4.0 * e.hypot(el), "cells {z} ± {e}, lists {zl} ± {el}");
    let bad = granular(&["bench", "--scene", &example("hard_spheres.toml"), "--warmup-time=-1"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--warmup-time"));
    let bad = granular(&["bench", "--scene", &example("hard_spheres.toml"), "--set", "domain.neighbour_shell=-1"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("domain.neighbour_shell"));
    let bad = granular(&["bench", "--quick", "--scene", &example("hard_spheres.toml")]);
    assert_eq!(bad.status.code(), Some(2), "--scene times one state: not with --quick");
}

/// `granular scaling`: discs and spheres on the same plan, the exponents beside the published ones.
#[test]
fn the_scaling_study_writes_both_beds_resumes_and_refuses_bad_flags() {
    // Criteria (before the run): --quick, N_ℓ = 1 and 2, v₀ = 2 and 3, both dimensions: scaling.csv has the study's
    // columns and 8 rows, 60 N_ℓ discs (W = 60) and 100 N_ℓ spheres (a 10 × 10 base); at every dimension and N_ℓ
    // the bed rises with the drive (Δz at v₀ = 3 above v₀ = 2 by more than 3 combined standard errors: the
    // dilute balance doubles it); exponents.csv holds α and β over all points per dimension, the verdict column
    // being the criterion recomputed here, and δ = p/q exactly (two speeds); a second identical command reads its
    // runs back and writes the same files; bad flags exit 2 naming the flag.
    let dir = scratch("scaling");
    let out = dir.join("scaling");
    let args = ["scaling", "--quick", "--layers", "1,2", "--speeds", "2,3", "--out", out.to_str().unwrap()];
    let o = granular(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("scaling.csv")).unwrap();
    let rows: Vec<Vec<f64>> =
        csv.lines().skip(1).map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect()).collect();
    assert!(csv.starts_with("dim,layers,speed,gamma,particles,z_cm,z_cm_stderr,rise,rise_stderr,"), "{csv}");
    assert_eq!(rows.len(), 8, "{csv}");
    for r in &rows {
        let per_layer = if r[0] == 2.0 { 60.0 } else { 100.0 };
        assert_eq!(r[4], per_layer * r[1], "{csv}");
    }
    for pair in rows.chunks(2) {
        let (slow, fast) = (&pair[0], &pair[1]);
        assert_eq!((slow[2], fast[2]), (2.0, 3.0), "{csv}");
        assert!(fast[7] - slow[7] > 3.0 * slow[8].hypot(fast[8]), "the bed rises with the drive: {csv}");
    }
    let exponents = std::fs::read_to_string(out.join("exponents.csv")).unwrap();
    let mut global = 0;
    for line in exponents.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let num = |k: usize| f[k].parse::<f64>().unwrap();
        if f[9] != "NA" {
            let agrees = (num(4) - num(7)).abs() <= 2.0 * num(5).hypot(num(8));
            assert_eq!(f[9], agrees.to_string(), "{line}");
        }
        global += usize::from(f[1] == "alpha" || f[1] == "beta");
    }
    assert_eq!(global, 4, "{exponents}");
    // δ's factors: through two speeds each slope is exact, so δ = p/q (P ∝ v₀^p, P ∝ E^q) to rounding.
    let value = |dim: &str, name: &str| {
        exponents
            .lines()
            .map(|l| l.split(',').collect::<Vec<_>>())
            .find(|f| f[0] == dim && f[1] == name)
            .unwrap_or_else(|| panic!("{dim} {name}: {exponents}"))[4]
            .parse::<f64>()
            .unwrap()
    };
    for dim in ["2", "3"] {
        for end in ["dilute", "dense"] {
            let (d, p, q) = (
                value(dim, &format!("delta_{end}")),
                value(dim, &format!("input_{end}")),
                value(dim, &format!("loss_{end}")),
            );
            assert!((d * q / p - 1.0).abs() < 1e-9, "dim {dim} {end}: δ = {d}, p = {p}, q = {q}");
        }
    }
    let again = granular(&args);
    assert!(again.status.success());
    assert_eq!(std::fs::read_to_string(out.join("scaling.csv")).unwrap(), csv, "the runs are read back");
    let bad_out = dir.join("bad");
    for (flag, value) in
        [("--dims", "4"), ("--speeds", "0"), ("--layers", "-1"), ("--restitution", "1"), ("--replicas", "1")]
    {
        let o = granular(&["scaling", &format!("{flag}={value}"), "--out", bad_out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag}={value}: {err}");
        assert!(err.contains(flag), "{flag} named: {err}");
    }
}

/// `granular depth --monolayer`, `--spinodal` and `granular quasi2d` on small plans.
#[test]
fn the_monolayer_spinodal_and_quasi2d_studies_write_their_files_and_refuse_bad_flags() {
    // Criteria (before the runs): the monolayer in W = 26 (--quick) holds 26 discs and 26 spheres, its CSV has the
    // study's columns, ten observables and the verdict rows, each "matches" the two-standard-error criterion
    // recomputed here; the spinodal at D = 1.2 between ε = 0.3 and 0.75 has a slope that falls with ε by more
    // than two combined standard errors and an ε_s between them; the equilibrium discs of the quasi-2D study at
    // φ = 0.4 have a first-bin g within 5% of Henderson's g(σ) = (1 − 7φ/16)/(1 − φ)² = 2.292 (his formula good to
    // about 1% there, the 0.02σ bin's average below contact by about 2%, the quick run's error about 1.5%); bad
    // flags exit 2 naming the flag.
    let dir = scratch("more-depth");
    let paper = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml").display().to_string();
    let out = |n: &str| dir.join(n).display().to_string();
    let ok = |args: &[&str]| {
        let o = granular(args);
        assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    };
    let rows = |path: PathBuf| -> Vec<Vec<String>> {
        let text = std::fs::read_to_string(&path).unwrap();
        text.lines().skip(1).map(|l| l.split(',').map(str::to_string).collect()).collect()
    };
    ok(&["depth", &paper, "--monolayer", "--quick", "--width", "26", "--out", &out("mono")]);
    let md = std::fs::read_to_string(dir.join("mono/monolayer.md")).unwrap();
    assert!(md.contains("26 discs and 26 spheres"), "{md}");
    let csv = std::fs::read_to_string(dir.join("mono/monolayer.csv")).unwrap();
    assert!(csv.starts_with("observable,discs,discs_stderr,spheres,spheres_stderr,difference_in_stderr,matches\n"));
    let mono = rows(dir.join("mono/monolayer.csv"));
    assert_eq!(mono.len(), 12, "{csv}");
    for r in &mono[..10] {
        let v: Vec<f64> = r[1..6].iter().map(|x| x.parse().unwrap()).collect();
        if v[4].is_finite() {
            assert!(((v[0] - v[2]).abs() / v[1].hypot(v[3]) - v[4]).abs() < 1e-9, "{r:?}");
            assert_eq!(r[6], (v[4] <= 2.0).to_string(), "{r:?}");
        }
    }
    assert_eq!((mono[10][0].as_str(), mono[11][0].as_str()), ("separates", "profile_worst_bin"));
    ok(&["depth", &paper, "--quick", "--depths", "1.2", "--spinodal", "0.3,0.75", "--out", &out("sp")]);
    let sp = rows(dir.join("sp/spinodal.csv"));
    let slope = |k: usize| (sp[k][3].parse::<f64>().unwrap(), sp[k][4].parse::<f64>().unwrap());
    assert_eq!(sp.len(), 2);
    let ((low, low_se), (high, high_se)) = (slope(0), slope(1));
    assert!(low - high > 2.0 * low_se.hypot(high_se), "the slope falls with ε: {sp:?}");
    let line = rows(dir.join("sp/spinodal_line.csv"));
    let eps_s: f64 = line[0][2].parse().unwrap();
    assert!(eps_s > 0.3 && eps_s < 0.75, "{line:?}");
    ok(&["quasi2d", "--quick", "--fractions", "0.4", "--out", &out("q2d")]);
    let q = rows(dir.join("q2d/quasi2d.csv"));
    let disc_peak: f64 = q[0][4].parse().unwrap();
    let henderson = (1.0 - 7.0 * 0.4 / 16.0) / (0.6f64 * 0.6);
    assert!((disc_peak / henderson - 1.0).abs() < 0.05, "discs' first bin {disc_peak} against {henderson}");
    let bad = out("bad");
    for (args, flag) in [
        (vec!["depth", &paper, "--monolayer", "--gap", "0.5"], "--gap"),
        (vec!["depth", &paper, "--spinodal", "0.3"], "--spinodal"),
        (vec!["depth", &paper, "--spinodal=0.3,-1"], "--spinodal"),
        (vec!["depth", &paper, "--phase", "0.5", "--monolayer"], "--monolayer"),
        (vec!["depth", &paper, "--phase", "9"], "--phase"),
        (vec!["quasi2d", "--fractions", "0.8"], "--fractions"),
        (vec!["quasi2d", "--replicas", "1"], "--replicas"),
        (vec!["quasi2d", "--gap", "1"], "--gap"),
        (vec!["quasi2d", "--gap", "2.5"], "--gap"),
    ] {
        let mut args = args.clone();
        args.extend(["--out", &bad]);
        let o = granular(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?} names {flag}: {err}");
    }
}

/// `granular leidenfrost`: a small (S, F) grid of disc beds classified by the study's criterion.
#[test]
fn the_leidenfrost_study_classifies_keeps_every_disc_resumes_and_refuses_bad_flags() {
    // Criteria (before the run): F = 4, 16 × S = 4, 36 in W = 30, 2 replicas of the --quick length:
    // leidenfrost.csv has the study's columns and 4 rows of F·W discs; each row's replica counts add up to 2 and its
    // state is the majority's; at S = 4 the profile holds the bed (Σ n Δz = F to 2%: the observer's 80σ keep
    // every disc of a bed a few σ tall) and so does the theory's where it is solved (to 5%: the midpoint rule on
    // 0.5σ bins), while at S = 36 the gas reaches above 80σ and the sum is below F (found when this test first
    // ran: it had asked for F at every S, and a 36-times hotter gas is not held by 80σ); the deep bed driven
    // gently (F = 16, S = 4) rests on the base (dense) and the shallow bed driven hard (F = 4, S = 36) is a gas;
    // a second identical command reads its runs back and writes the same file; bad flags exit 2 naming the flag.
    let dir = scratch("leidenfrost");
    let out = dir.join("leidenfrost");
    let args = [
        "leidenfrost",
        "--quick",
        "--layers",
        "4,16",
        "--strengths",
        "4,36",
        "--width",
        "30",
        "--out",
        out.to_str().unwrap(),
    ];
    let o = granular(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("leidenfrost.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(
        header[..10],
        ["layers", "strength", "speed", "amplitude", "gamma", "particles", "dense", "leidenfrost", "gas", "state"]
    );
    let rows: Vec<Vec<&str>> = csv.lines().skip(1).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 4, "{csv}");
    let num = |s: &str| s.parse::<f64>().unwrap();
    for r in &rows {
        assert_eq!(num(r[5]), 30.0 * num(r[0]), "{csv}");
        let counts = [num(r[6]), num(r[7]), num(r[8])];
        assert_eq!(counts.iter().sum::<f64>(), 2.0, "{csv}");
        let words = ["dense", "leidenfrost", "gas"];
        let majority = counts.iter().position(|&c| c == 2.0).map_or("mixed", |k| words[k]);
        assert_eq!(r[9], majority, "{csv}");
    }
    let state = |f: &str, s: &str| rows.iter().find(|r| r[0] == f && r[1] == s).unwrap()[9];
    assert_eq!(state("16", "4"), "dense", "{csv}");
    assert_eq!(state("4", "36"), "gas", "{csv}");
    let profiles = std::fs::read_to_string(out.join("leidenfrost_profiles.csv")).unwrap();
    assert!(profiles.starts_with("layers,strength,height,phi,phi_stderr,theory_phi\n"));
    let mut mass: std::collections::BTreeMap<(String, String), (f64, f64, f64)> = Default::default();
    for line in profiles.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let m = mass.entry((f[0].into(), f[1].into())).or_insert((num(f[0]), 0.0, 0.0));
        let per_phi = 4.0 / std::f64::consts::PI * 0.5;
        m.1 += num(f[3]) * per_phi;
        m.2 += num(f[5]) * per_phi;
    }
    assert_eq!(mass.len(), 4);
    for ((f, s), (layers, engine, theory)) in &mass {
        if s == "4" {
            assert!((engine / layers - 1.0).abs() < 0.02, "F = {f}, S = {s}: the profile holds {engine} layers");
            assert!(theory.is_nan() || (theory / layers - 1.0).abs() < 0.05, "F = {f}, S = {s}: theory {theory}");
        } else {
            assert!(*engine < *layers, "F = {f}, S = {s}: {engine} layers below 80σ");
        }
    }
    let again = granular(&args);
    assert!(again.status.success());
    assert_eq!(std::fs::read_to_string(out.join("leidenfrost.csv")).unwrap(), csv, "the runs are read back");
    let bad_out = dir.join("bad");
    for (flag, value) in [
        ("--layers", "0"),
        ("--strengths", "-1"),
        ("--omega", "0"),
        ("--restitution", "1"),
        ("--width", "-5"),
        ("--replicas", "1"),
    ] {
        let o = granular(&["leidenfrost", &format!("{flag}={value}"), "--out", bad_out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag}={value}: {err}");
        assert!(err.contains(flag), "{flag} named: {err}");
    }
}
