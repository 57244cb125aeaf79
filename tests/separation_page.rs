//! docs/separation.md quotes the files that docs/separation/make.sh writes: every number this test can find a
//! source for is compared with that file, so the page cannot drift from the runs of the current code.

use std::path::Path;

fn read(p: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(p)).unwrap_or_else(|e| panic!("{p}: {e}"))
}

fn csv(p: &str) -> Vec<std::collections::HashMap<String, String>> {
    let text = read(p);
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(str::to_string).collect();
    lines.map(|l| header.iter().cloned().zip(l.split(',').map(str::to_string)).collect()).collect()
}

fn num(s: &str) -> f64 {
    s.trim().replace('−', "-").parse().unwrap_or_else(|e| panic!("{s:?}: {e}"))
}

/// The page's table rows (cells trimmed, headers left out) in the section whose heading starts with `heading`.
fn rows(page: &str, heading: &str) -> Vec<Vec<String>> {
    let start = page.find(&format!("## {heading}")).unwrap_or_else(|| panic!("no section {heading}"));
    let section = &page[start + 3..];
    let section = &section[..section.find("\n## ").unwrap_or(section.len())];
    let lines: Vec<&str> = section.lines().collect();
    // Table rows, without each table's header (the line above its |---| rule).
    (0..lines.len())
        .filter(|&k| lines[k].starts_with("| ") && !lines.get(k + 1).is_some_and(|n| n.starts_with("|---")))
        .map(|k| lines[k].trim_matches('|').split('|').map(|c| c.trim().to_string()).collect())
        .collect()
}

#[test]
fn the_spinodal_table_quotes_the_spinodal_line() {
    let page = read("docs/separation.md");
    let mut line = csv("docs/separation/spinodal_amplitude/spinodal_line.csv");
    line.extend(csv("docs/separation/spinodal_amplitude_dense/spinodal_line.csv"));
    let table = rows(&page, "The spinodal against the measured transition");
    let transition = csv("docs/phase_diagram/transition.csv");
    assert!(line.len() >= 6, "Nσ = 1 … 4, 6 and 8");
    for l in &line {
        let row = table.iter().find(|r| r[0] == l["n_sigma"]).unwrap_or_else(|| panic!("no row Nσ = {}", l["n_sigma"]));
        let want =
            format!("{:.3} ({:.3}–{:.3})", num(&l["epsilon_s"]), num(&l["epsilon_s_low"]), num(&l["epsilon_s_high"]));
        assert_eq!(row[1], want, "Nσ = {}", l["n_sigma"]);
        // The measured ε_c beside it is the phase diagram's, where it measured one.
        let Some(t) = transition.iter().find(|t| num(&t["Nσ"]) == num(&l["n_sigma"])) else {
            assert_eq!(row[2], "—", "Nσ = {}: the phase diagram has no transition there", l["n_sigma"]);
            continue;
        };
        let (mean, err) = row[2].split_once(" ± ").unwrap();
        let (m, e) = (num(&t["ε_c"]), num(&t["stderr"]));
        assert_eq!((mean, err), (format!("{m:.3}").as_str(), format!("{e:.3}").as_str()), "Nσ = {}", l["n_sigma"]);
    }
}

/// docs/phase_diagram/transition.svg is what `phase-diagram --redraw` draws from its transition.csv and the
/// spinodal lines of docs/separation/ (the spinodal beside the measured transition), byte for byte.
#[test]
fn the_transition_plot_is_redrawn_from_its_files() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("granular_redraw_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(root.join("docs/phase_diagram/transition.csv"), dir.join("transition.csv")).unwrap();
    let lines = ["spinodal_amplitude", "spinodal_amplitude_dense"]
        .map(|d| root.join(format!("docs/separation/{d}/spinodal_line.csv")).display().to_string());
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_granular"))
        .args(["phase-diagram", "--redraw"])
        .arg(&dir)
        .args(["--spinodal", &lines.join(",")])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let drawn = std::fs::read_to_string(dir.join("transition.svg")).unwrap();
    assert!(drawn.contains("lateral-pressure spinodal"), "the spinodal is drawn");
    assert_eq!(drawn, read("docs/phase_diagram/transition.svg"), "docs/separation/make.sh redraws it");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_base_table_quotes_each_curve_slope() {
    let page = read("docs/separation.md");
    let table = rows(&page, "Every base and reading at the paper's point");
    for (row, dir) in table.iter().zip(["amplitude", "rms", "stochastic", "thermal_t_ref", "thermal_matched"]) {
        let md = read(&format!("docs/separation/{dir}/lateral_eos.md"));
        let at = md.find("d ln P / d ln N = ").unwrap_or_else(|| panic!("{dir}: no slope line")) + 18;
        let (mean, rest) = md[at..].split_once(" ± ").unwrap();
        let err: String = rest.chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
        // The page rounds to 3 decimals what the file gives to 4: within half a unit of the page's last digit and
        // of the file's.
        let (page_mean, page_err) = row[1].split_once(" ± ").unwrap();
        for (shown, exact) in [(page_mean, mean), (page_err, err.as_str())] {
            assert!((num(shown) - num(exact)).abs() <= 0.0005 + 0.00005 + 1e-12, "{dir}: {} against {exact}", row[1]);
        }
    }
}

#[test]
fn the_hysteresis_table_quotes_the_ramps() {
    let page = read("docs/separation.md");
    let table = rows(&page, "Hysteresis and waiting times");
    let ramps = csv("docs/separation/hysteresis/hysteresis.csv");
    let mut checked = 0;
    for row in table.iter().filter(|r| r.len() == 4 && r[0].parse::<f64>().is_ok()) {
        for (cell, direction) in [(&row[1], "down"), (&row[2], "up")] {
            let r = ramps.iter().find(|r| r["direction"] == direction && num(&r["epsilon"]) == num(&row[0])).unwrap();
            let want = format!("{:.3} ± {:.3}", num(&r["separated_fraction"]), num(&r["separated_fraction_stderr"]));
            assert_eq!(cell, &want, "ε = {} {direction}", row[0]);
            checked += 1;
        }
    }
    assert!(checked >= 10, "{checked} cells checked");
}

#[test]
fn the_width_threshold_tables_are_the_generated_ones() {
    let page = read("docs/separation.md");
    for (file, least) in [("width_threshold", 10), ("width_threshold_045", 3)] {
        let generated = read(&format!("docs/separation/{file}/width_threshold.md"));
        let lines: Vec<&str> =
            generated.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| ε | W |")).collect();
        assert!(lines.len() > least, "{file}: {} rows", lines.len());
        for line in lines {
            assert!(page.contains(line), "docs/separation.md lacks the generated row {line} of {file}");
        }
    }
}

#[test]
fn the_separated_bed_pressure_is_the_replicas_mean() {
    let page = read("docs/separation.md");
    let runs = csv("docs/separation/separated/separated.csv");
    let p: Vec<f64> = runs.iter().map(|r| num(&r["pressure"])).collect();
    let n = p.len() as f64;
    let mean = p.iter().sum::<f64>() / n;
    let err = (p.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0) / n).sqrt();
    let want = format!("P* = {mean:.3} ± {err:.3}");
    assert!(page.contains(&want), "docs/separation.md lacks {want}");
}

#[test]
fn the_heated_strip_table_quotes_each_run() {
    let page = read("docs/separation.md");
    let table = rows(&page, "A heated strip");
    let mut checked = 0;
    for row in table.iter().filter(|r| r.len() == 6 && r[1].parse::<f64>().is_ok()) {
        let dir = if row[0] == "1.1" { format!("w_{}", row[1]) } else { format!("w_{}_f{}", row[1], row[0]) };
        let md = read(&format!("docs/separation/heated_strip/{dir}/heated_strip.md"));
        let length = md.split("**ℓ = ").nth(1).and_then(|s| s.split("σ**").next()).expect("ℓ in the report");
        assert_eq!(row[2], length, "{dir}: ℓ");
        let profile = csv(&format!("docs/separation/heated_strip/{dir}/heated_strip.csv"));
        let wall = profile.last().unwrap();
        let want = format!("{:.3} ± {:.3}", num(&wall["excess_temperature"]), num(&wall["excess_temperature_stderr"]));
        assert_eq!(row[4], want, "{dir}: δT next to the wall");
        let want = format!("{:.3} ± {:.3}", num(&wall["excess_density"]), num(&wall["excess_density_stderr"]));
        assert_eq!(row[5], want, "{dir}: δn next to the wall");
        checked += 1;
    }
    assert_eq!(checked, 4, "one row per run");
}

#[test]
fn the_friction_table_is_the_generated_one() {
    let page = read("docs/separation.md");
    let generated = read("docs/separation/compare_rough/compare_rough.md");
    let want: Vec<Vec<String>> = rows(&format!("## generated\n{generated}"), "generated");
    let table = rows(&page, "Does the separation survive friction");
    assert_eq!(table, want, "the page's table is compare_rough.md's");
    assert_eq!(table.len(), 3, "smooth and two tangential restitutions");
}

#[test]
fn the_coarsening_table_quotes_its_windows() {
    let page = read("docs/separation.md");
    let windows = csv("docs/separation/coarsening/coarsening.csv");
    assert_eq!(windows.len(), 8, "two runs × four windows");
    for w in windows {
        let row = format!(
            "| {} | {} | {}–{} | {} ± {} | {} ± {} |",
            w["run"],
            w["window"],
            w["t_start"],
            w["t_end"],
            w["regions"],
            w["regions_stderr"],
            w["width"],
            w["width_stderr"]
        );
        assert!(page.contains(&row), "docs/separation.md lacks the row {row}");
    }
}
