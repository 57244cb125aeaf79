//! Every file in tests/configs/bad/ states on its first line (`# error: …`) text its error must contain; the CLI
//! must refuse it with that text and a non-zero exit code, without panicking.

use std::path::Path;
use std::process::Command;

/// Every bad scene, by file stem: a file added or lost shows here.
const BAD_SCENES: [&str; 68] = [
    "absurd_count",
    "absurd_domain",
    "ball_negative_radius",
    "base_missing_amplitude",
    "base_zero_normal",
    "cell_rows_absurd",
    "cell_rows_cap_below_base",
    "cell_rows_growth_below_one",
    "cell_rows_periodic_y",
    "compound_unknown_part",
    "disc_outside_container",
    "huge_radius",
    "nan_gravity",
    "negative_amplitude",
    "negative_domain",
    "negative_radius",
    "negative_temperature",
    "negative_time",
    "no_end",
    "pair_distribution_negative_bin",
    "periodic_too_small",
    "polyline_not_points",
    "polyline_one_point",
    "power_law_missing_v0",
    "region_outside",
    "restitution_above_one",
    "restitution_negative",
    "rough_negative_inertia",
    "rough_spin_observer_smooth_discs",
    "rough_spin_smooth_discs",
    "rough_tangential_above_one",
    "rough_wall_smooth_discs",
    "sample_every_too_fine",
    "scenario_bad_epsilon",
    "scenario_base_is_a_wall",
    "scenario_base_misspelt_key",
    "scenario_cell_rows_word",
    "scenario_unknown_base",
    "scenario_unknown_wall_velocity",
    "scenario_zero_cell_size",
    "segment_degenerate",
    "snapshot_format_empty",
    "snapshot_format_unknown",
    "syntax_error",
    "tc_bad_inner",
    "tc_negative",
    "thermal_negative_temperature",
    "too_many_for_lattice",
    "too_many_for_random",
    "unknown_axis",
    "unknown_boundary",
    "unknown_key",
    "unknown_observer",
    "unknown_placement",
    "unknown_rule",
    "unknown_scenario",
    "unknown_weighting",
    "velocity_field_rows_taller_than_grid",
    "velocity_field_zero_bin",
    "wall_zero_normal",
    "wrong_type",
    "xyz_malformed",
    "xyz_missing",
    "xyz_omega_smooth_discs",
    "xyz_overlap",
    "zero_count",
    "zero_mass",
    "zero_omega",
];

#[test]
fn every_bad_scene_is_refused_with_its_stated_error() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/configs/bad");
    let mut checked = vec![];
    let mut entries: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for path in entries.into_iter().filter(|p| p.extension().is_some_and(|e| e == "toml")) {
        let text = std::fs::read_to_string(&path).unwrap();
        let expected = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# error: "))
            .unwrap_or_else(|| panic!("{} lacks a `# error: …` first line", path.display()));
        let out = Command::new(env!("CARGO_BIN_EXE_granular"))
            .args(["run", path.to_str().unwrap(), "--out"])
            .arg(std::env::temp_dir().join("granular-bad-config"))
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: exit {:?}, stderr {stderr}", path.display(), out.status);
        assert!(!stderr.contains("panicked"), "{}: panicked: {stderr}", path.display());
        assert!(stderr.contains(expected), "{}: expected `{expected}` in:\n{stderr}", path.display());
        checked.push(path.file_stem().unwrap().to_string_lossy().into_owned());
    }
    assert_eq!(checked, BAD_SCENES, "the bad scenes in tests/configs/bad/");
}
