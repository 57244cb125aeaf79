//! The structure factor of the column counts against the compressibility sum rule, and `granular width-threshold
//! --quick`'s files, its uniform-bed baselines and its bad-input errors.

use granular::theory::profiles::isothermal_column_pressure;
use std::path::{Path, PathBuf};
use std::process::Command;

fn paper() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/paper.toml")
}

fn granular(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_granular")).args(args).output().unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("granular-width-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// An elastic bed (ε = 0) over a thermal base at T_w = T_ref is in equilibrium: the number fluctuations of a
/// long stretch of columns obey the compressibility sum rule S(q → 0) = T ∂N/∂P, with P(N) the hydrostatic
/// column's integrated pressure (`isothermal_column_pressure`, checked against the side walls' impulse in
/// tests/lateral_eos.rs to 1.5%). The mean S over q ≤ 0.05 (wavelengths ≥ 126σ, far beyond the fluid's σ-scale
/// correlations) must match it within 3 standard errors + 3% (the local EOS's 1.5% error in P, doubled for a
/// derivative). An ideal gas would give 1; the excluded area brings it to about 0.85.
#[test]
fn the_column_structure_factor_obeys_the_compressibility_sum_rule_in_equilibrium() {
    let out = scratch("sum-rule");
    let o = granular(&[
        "run",
        paper().to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--set",
        "scenario.epsilon=0",
        "--set",
        "scenario.base.type=\"thermal_base\"",
        "--set",
        "run.time=16000",
        "--set",
        "run.equilibrate=1000",
        "--set",
        "run.snapshot_every=16000",
        "--set",
        "run.observables=[\"box\"]",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let low = &s["observables"]["box"]["structure_factor_low"];
    let (measured, err) = (low["mean"].as_f64().unwrap(), low["stderr"].as_f64().unwrap());
    let t_w = std::f64::consts::PI / (4.0 * 0.077);
    // Centres spread over W − σ; N = 1.
    let eff = 624.0 / 623.0;
    let h = 1e-4;
    let slope = (isothermal_column_pressure((1.0 + h) * eff, t_w) - isothermal_column_pressure((1.0 - h) * eff, t_w))
        / (2.0 * h * eff);
    let theory = t_w / slope;
    eprintln!("S(q ≤ 0.05) = {measured:.4} ± {err:.4}; T ∂N/∂P = {theory:.4}");
    assert!(theory > 0.8 && theory < 0.95, "the sum rule's value {theory}");
    assert!(
        (measured - theory).abs() < 3.0 * err + 0.03 * theory,
        "S(q ≤ 0.05) = {measured} ± {err} against T ∂N/∂P = {theory}"
    );
    // The file holds the curve the mean is taken from, and it is flat near 1 − (excluded area) at larger q too.
    let csv = std::fs::read_to_string(out.join("structure_factor.csv")).unwrap();
    assert_eq!(csv.lines().next(), Some("q,structure_factor,stderr"));
    assert!(csv.lines().count() > 100);
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn quick_width_threshold_writes_its_files_and_judges_against_each_width_uniform_bed() {
    let out = scratch("quick");
    let run = || granular(&["width-threshold", paper().to_str().unwrap(), "--quick", "--out", out.to_str().unwrap()]);
    let o = run();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("width_threshold.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for column in ["epsilon", "width", "separates", "dense_fraction", "separated_fraction", "correlation_length"] {
        assert!(header.contains(&column), "{header:?}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    // Two widths, each with its uniform bed (ε = 0.1) and the point (ε = 0.75).
    assert_eq!(rows.len(), 4, "{csv}");
    let at = |eps: &str, w: &str, c: &str| -> f64 {
        rows.iter().find(|r| r[col("epsilon")] == eps && r[col("width")] == w).unwrap()[col(c)].parse().unwrap()
    };
    // The uniform bed's region detector fires more often in the wider box, while its low-q structure factor, a
    // mean over modes, stays where it is: why the criterion is a mean over columns.
    assert!(at("0.1", "624", "separated_fraction") > 3.0 * at("0.1", "156", "separated_fraction") + 0.005);
    let (s1, s2) = (at("0.1", "156", "structure_factor_low"), at("0.1", "624", "structure_factor_low"));
    let e = at("0.1", "156", "structure_factor_low_stderr").hypot(at("0.1", "624", "structure_factor_low_stderr"));
    assert!((s1 - s2).abs() < 4.0 * e, "{s1} and {s2} ± {e}");
    assert!(out.join("width_threshold.svg").exists() && out.join("width_threshold.md").exists());
    // A second launch reads every finished run back: the same numbers.
    assert!(run().status.success());
    assert_eq!(std::fs::read_to_string(out.join("width_threshold.csv")).unwrap(), csv);
    // Bad input names the key.
    for (flag, value) in [("--widths", "-5"), ("--epsilon", "-1"), ("--replicas", "1")] {
        let arg = format!("{flag}={value}");
        let bad = granular(&["width-threshold", paper().to_str().unwrap(), "--quick", &arg]);
        let err = String::from_utf8_lossy(&bad.stderr);
        assert!(bad.status.code() == Some(2) && err.contains(flag), "{flag} {value}: {err}");
    }
    std::fs::remove_dir_all(&out).unwrap();
}
