//! `examples/custom_plugin/` is a separate crate that depends on granular and adds a base model, a collision
//! rule, a scenario and an observer, each in one file: it builds, its binary runs scenes with all four, and
//! granular's own binary does not know them.

use std::path::Path;
use std::process::Command;

#[test]
fn a_crate_outside_granular_adds_plugins_and_runs_them_from_a_scene() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let krate = root.join("examples/custom_plugin");
    // Its own target directory: the outer cargo holds the lock on ours while tests run.
    let target = root.join("target/custom_plugin");
    let built = Command::new(env!("CARGO"))
        .args(["build", "--release", "--quiet", "--manifest-path"])
        .arg(krate.join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", &target)
        .status()
        .unwrap();
    assert!(built.success(), "examples/custom_plugin does not build");
    let out = std::env::temp_dir().join(format!("granular-plugin-{}", std::process::id()));
    let o = Command::new(target.join("release/granular-custom-plugin"))
        .args(["run"])
        .arg(krate.join("scene.toml"))
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(
        s["hits_by_boundaries"][0].as_u64().unwrap() > 100,
        "the kicking base was hit: {}",
        s["hits_by_boundaries"]
    );
    assert!(s["events"]["pair"].as_u64().unwrap() > 100);
    assert!(s["energy_balance"]["relative_residual"].as_f64().unwrap().abs() < 1e-9);
    // A base that returns every disc at speed 4 holds the bed near T ~ 4² / 2 per vertical component.
    let t = s["temperature"].as_f64().unwrap();
    assert!(t > 0.5 && t < 20.0, "bed temperature {t}");
    let config = std::fs::read_to_string(out.join("config.toml")).unwrap();
    assert!(config.contains("kicking_base") && config.contains("speed_capped"), "{config}");
    // granular itself does not know these plug-ins: the same scene is refused, naming the unknown type.
    let o = Command::new(env!("CARGO_BIN_EXE_granular")).args(["run"]).arg(krate.join("scene.toml")).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("speed_capped") || err.contains("kicking_base"), "{err}");

    // The crate's scenario expands into its base and rule, and asks for its observer.
    let out = std::env::temp_dir().join(format!("granular-plugin-scenario-{}", std::process::id()));
    let o = Command::new(target.join("release/granular-custom-plugin"))
        .args(["run"])
        .arg(krate.join("scenario.toml"))
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let config = std::fs::read_to_string(out.join("config.toml")).unwrap();
    assert!(config.contains("kicking_base") && config.contains("mean_height"), "{config}");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let h = &s["observables"]["mean_height"];
    let (mean, stderr) = (h["mean"].as_f64().unwrap(), h["stderr"].as_f64().unwrap());
    // Exact identity: with m = g = 1 the potential energy per disc is the mean height, sample by sample.
    let samples = std::fs::read_to_string(out.join("samples.csv")).unwrap();
    let n = s["particles"].as_f64().unwrap();
    let pe: Vec<f64> = samples
        .lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (v[0] >= 50.0).then_some(v[3] / n)
        })
        .collect();
    let from_pe = pe.iter().sum::<f64>() / pe.len() as f64;
    assert_eq!(h["samples"].as_u64().unwrap() as usize, pe.len());
    assert!((mean - from_pe).abs() < 1e-12 * from_pe, "⟨y⟩ = {mean} against PE/N = {from_pe}");
    // Centres sit at least a radius above the base, and 300 samples pin the mean to a few per cent.
    assert!(mean > 0.5 && stderr > 0.0 && stderr < 0.05 * mean, "⟨y⟩ = {mean} ± {stderr}");
    assert!(out.join("mean_height.csv").exists());
    let o =
        Command::new(env!("CARGO_BIN_EXE_granular")).args(["run"]).arg(krate.join("scenario.toml")).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("kicked_bed"));
}
