//! `granular lateral-eos`: the curve P(N) of an elastic column over a thermal base (exact equilibrium at T_w)
//! against the hydrostatic column with the hard-disc equation of state, and the command's files and columns.

use granular::theory::profiles::isothermal_column_pressure;
use granular_app::studies::lateral_eos::{Plan, lateral_eos};
use std::path::{Path, PathBuf};
use std::process::Command;

fn paper() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("granular-leos-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The paper's box with e = 1 (ε = 0) on a thermal base at T_w = T_ref = 10.2, W = 52, N = 0.5 … 2: the column is
/// in equilibrium, so P(N) is the local-EOS hydrostatic column's ∫p dz at N_eff = N W/(W − σ) (the discs' centres
/// spread over W − σ). The local EOS misses the structure of the first σ above the floor, where a disc has no
/// partners below: measured (16 replicas at N = 0.5, 1, 2), 5–9% of the collisional part, which is at most 13% of
/// P here; so P must lie within 1.5% + 3 standard errors of the theory, and the log-slope at N = 1 within 3
/// standard errors + 0.01 of the theory's (1.070; 1 for an ideal gas).
#[test]
fn an_elastic_column_over_a_thermal_base_follows_the_hydrostatic_equation_of_state() {
    let out = scratch("thermal");
    let plan = Plan {
        n_sigma: vec![0.5, 0.71, 1.0, 1.41, 2.0],
        replicas: 4,
        width: 52.0,
        time: (20_000.0, 2000.0, 2.0),
        window: 0.4,
    };
    let set = ["scenario.epsilon=0".to_string(), "scenario.base.type=\"thermal_base\"".to_string()];
    let r = lateral_eos(&paper(), &set, &plan, &out, &mut |_| {}).unwrap();
    let t_w = std::f64::consts::PI / (4.0 * 0.077);
    let eff = 52.0 / 51.0;
    let theory = |n: f64| isothermal_column_pressure(n * eff, t_w);
    for p in &r.points {
        let th = theory(p.n_sigma);
        eprintln!(
            "N = {}: P = {} ± {} against {th}; T = {:?}",
            p.n_sigma, p.pressure.mean, p.pressure.stderr, p.temperature
        );
        assert!(
            (p.pressure.mean - th).abs() < 0.01 * th + 3.0 * p.pressure.stderr,
            "N = {}: {:?} vs {th}",
            p.n_sigma,
            p.pressure
        );
        // The kinetic part is the ideal gas at T_w exactly.
        let ideal = p.n_sigma * eff * t_w;
        assert!(
            (p.kinetic.mean - ideal).abs() < 3.0 * p.kinetic.stderr + 2e-3 * ideal,
            "N = {}: {:?} vs {ideal}",
            p.n_sigma,
            p.kinetic
        );
    }
    let slope = r.slope.expect("five points give a slope at N = 1");
    let h = 1e-3;
    let th = (theory(1.0 + h).ln() - theory(1.0 - h).ln()) / ((1.0 + h).ln() - (1.0 - h).ln());
    eprintln!("slope {slope:?} against {th}");
    assert!((slope.mean - th).abs() < 3.0 * slope.stderr + 0.01, "{slope:?} vs {th}");
    assert!(slope.stderr < 0.05, "{slope:?}");
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn quick_lateral_eos_writes_the_named_columns_and_continues_from_its_runs() {
    let out = scratch("quick");
    let run = || {
        Command::new(env!("CARGO_BIN_EXE_granular"))
            .args(["lateral-eos", paper().to_str().unwrap(), "--quick", "--out", out.to_str().unwrap()])
            .output()
            .unwrap()
    };
    let o = run();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("lateral_eos.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for column in ["n_sigma", "pressure", "pressure_stderr", "temperature"] {
        assert!(header.contains(&column), "{header:?}");
    }
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(out.join("lateral_eos.svg").exists() && out.join("lateral_eos.md").exists());
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("d ln P / d ln N ="), "{stdout}");
    // A second launch reads every finished run back: the same numbers.
    let again = run();
    assert!(again.status.success());
    assert_eq!(std::fs::read_to_string(out.join("lateral_eos.csv")).unwrap(), csv);
    // Bad input names the key.
    let bad = Command::new(env!("CARGO_BIN_EXE_granular"))
        .args(["lateral-eos", paper().to_str().unwrap(), "--quick", "--replicas", "1", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--replicas"));
    let not_a_box = Command::new(env!("CARGO_BIN_EXE_granular"))
        .args(["lateral-eos", concat!(env!("CARGO_MANIFEST_DIR"), "/examples/equilibrium.toml"), "--quick"])
        .output()
        .unwrap();
    assert!(
        String::from_utf8_lossy(&not_a_box.stderr).contains("scenario"),
        "{}",
        String::from_utf8_lossy(&not_a_box.stderr)
    );
    std::fs::remove_dir_all(&out).unwrap();
}
