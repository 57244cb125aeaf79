//! docs/performance.md's tables quote the outputs kept beside it — `bench/instructions.sh`'s two
//! (docs/performance/instructions_before.txt and instructions.txt), `bench/cell_rows.sh`'s, `bench/wall_pairs.sh`'s
//! (docs/performance/wall.txt) and the LAMMPS script's bench/out/lammps_comparison.json — so it cannot drift from
//! them.

use std::collections::HashMap;
use std::path::Path;

fn read(p: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(p)).unwrap_or_else(|e| panic!("{p}: {e}"))
}

/// Workload → (instructions per event, per pair or boundary event), from the script's summary lines.
fn counts(p: &str) -> HashMap<String, (u64, u64)> {
    read(p)
        .lines()
        .filter_map(|l| {
            let (name, rest) = l.split_once(": ")?;
            let event = rest.split(" instructions per event").next()?.parse().ok()?;
            let pair_bnd = rest.split(" per pair collision, ").nth(1)?.split(' ').next()?.parse().ok()?;
            Some((name.to_string(), (event, pair_bnd)))
        })
        .collect()
}

#[test]
fn the_instruction_table_quotes_the_script_outputs() {
    let (before, now) =
        (counts("docs/performance/instructions_before.txt"), counts("docs/performance/instructions.txt"));
    assert!(before.len() >= 12 && before.len() == now.len(), "every single-thread workload in both files");
    let page = read("docs/performance.md");
    for (name, (b, bb)) in &before {
        let (n, nb) = now[name];
        let row = format!("| {name} | {b} → {n} | {bb} → {nb} | {:.3} |", n as f64 / *b as f64);
        assert!(page.contains(&row), "docs/performance.md lacks the row {row}");
    }
}

#[test]
fn the_cell_rows_table_quotes_its_script_output() {
    let page = read("docs/performance.md");
    let lines: Vec<String> = read("docs/performance/cell_rows.txt").lines().map(str::to_string).collect();
    assert!(lines.len() >= 32, "four beds × eight grids");
    for line in lines {
        let (bed, rest) = line.split_once(" | ").expect("bed | grid: …");
        let (grid, rest) = rest.split_once(": ").expect("grid: count");
        let count = rest.split(' ').next().unwrap();
        let events: f64 = rest.split('(').nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
        let crossings: f64 = rest.split(", ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
        let row = format!("| {bed} | `{grid}` | {count} | {:.2} |", crossings / events);
        assert!(page.contains(&row), "docs/performance.md lacks the row {row}");
    }
}

#[test]
fn the_wall_time_table_quotes_its_script_output() {
    let page = read("docs/performance.md");
    let table = read("docs/performance/wall.txt");
    assert!(table.lines().count() >= 17, "a header, a rule and every workload");
    for line in table.lines() {
        assert!(page.contains(line), "docs/performance.md lacks the line {line}");
    }
}

#[test]
fn the_lammps_table_quotes_the_comparison_file() {
    let page = read("docs/performance.md");
    let run: serde_json::Value = serde_json::from_str(&read("bench/out/lammps_comparison.json")).unwrap();
    let f = |code: &str, key: &str| run[code][key].as_f64().unwrap_or_else(|| panic!("{code}.{key}"));
    let granular = format!(
        "| granular | {:.2} | {:.0} | {:.3} ± {:.3} |",
        f("granular", "cpu_seconds"),
        f("granular", "sim_time_per_cpu_second"),
        f("granular", "temperature"),
        f("granular", "temperature_stderr")
    );
    let lammps = format!(
        "| LAMMPS | {:.2} | {:.3} | {:.3} ± {:.3} |",
        f("lammps", "cpu_seconds"),
        f("lammps", "sim_time_per_cpu_second"),
        f("lammps", "temperature"),
        f("lammps", "temperature_stderr")
    );
    let ratio = format!(
        "granular is {:.0}× faster on this bed",
        f("granular", "sim_time_per_cpu_second") / f("lammps", "sim_time_per_cpu_second")
    );
    for row in [granular, lammps, ratio] {
        assert!(page.contains(&row), "docs/performance.md lacks {row}");
    }
}

/// The bed of spheres against LAMMPS: the table quotes the script's 3D file, the sentences its ratio, its gap in
/// standard errors and its share of cell crossings.
#[test]
fn the_lammps_spheres_table_quotes_the_3d_comparison_file() {
    let page = read("docs/performance.md");
    let run: serde_json::Value = serde_json::from_str(&read("bench/out/lammps_comparison_3d.json")).unwrap();
    assert_eq!(run["dimensions"].as_u64(), Some(3), "a run of spheres");
    let f = |code: &str, key: &str| run[code][key].as_f64().unwrap_or_else(|| panic!("{code}.{key}"));
    let rows = [
        format!(
            "| granular, spheres | {:.2} | {:.0} | {:.3} ± {:.3} |",
            f("granular", "cpu_seconds"),
            f("granular", "sim_time_per_cpu_second"),
            f("granular", "temperature"),
            f("granular", "temperature_stderr")
        ),
        format!(
            "| LAMMPS, spheres | {:.2} | {:.3} | {:.3} ± {:.3} |",
            f("lammps", "cpu_seconds"),
            f("lammps", "sim_time_per_cpu_second"),
            f("lammps", "temperature"),
            f("lammps", "temperature_stderr")
        ),
        format!("granular is {:.0}× faster on this bed of spheres", run["speed_ratio"].as_f64().unwrap()),
        format!(
            "The temperatures differ by {:.3}, {:.1} combined standard errors",
            run["temperature_difference"].as_f64().unwrap(),
            run["temperature_difference_sigma"].as_f64().unwrap().abs()
        )
        .replace('-', "−"),
    ];
    for row in rows {
        assert!(page.contains(&row), "docs/performance.md lacks {row}");
    }
    let events = &run["granular"]["events"];
    let n = |k: &str| events[k].as_f64().unwrap();
    let crossings = format!("{:.0} cell crossings per pair collision", n("cell") / n("pair"));
    assert!(page.contains(&crossings), "docs/performance.md lacks {crossings}");
    let sim_l = run["simulated_time"].as_f64().unwrap();
    assert!(page.contains(&format!("steps for {sim_l} time units")), "LAMMPS's {sim_l} time units");
}

#[test]
fn the_spheres_table_quotes_the_bench_output() {
    let rows: Vec<serde_json::Value> = serde_json::from_str(&read("docs/performance/spheres.json")).unwrap();
    assert!(rows.len() >= 5, "the sphere workloads and the 3D bed");
    let page = read("docs/performance.md");
    for m in &rows {
        let f = |k: &str| m[k].as_f64().unwrap();
        let row = format!(
            "| {} | {} | {:.3} | {:.3} | {:.2} | {:.0} | {:.0} |",
            m["workload"].as_str().unwrap(),
            m["particles"],
            f("collisions_per_second") / 1e6,
            f("pair_and_boundary_per_second") / 1e6,
            f("cell_crossings_per_collision"),
            f("ns_per_event"),
            f("bytes_per_particle")
        );
        assert!(page.contains(&row), "docs/performance.md lacks the row {row}");
    }
    let counts = counts("docs/performance/instructions_spheres.txt");
    let (dense, dilute) = (counts["spheres phi=0.45 N=4000"].1, counts["spheres phi=0.3 N=4000"].1);
    let sentence = format!("{dense} per collision at φ = 0.45 and {dilute} at φ = 0.3");
    assert!(page.contains(&sentence), "docs/performance.md lacks the instruction counts: {sentence}");
}

/// One row of the head-to-head table in 3D from a line of bench/peers/smallenburg.sh's output (its columns named in
/// its header line).
fn peers_row(header: &[&str], line: &str) -> String {
    let cols: HashMap<&str, &str> = header.iter().copied().zip(line.split('\t')).collect();
    let f = |k: &str| cols[k].parse::<f64>().unwrap_or_else(|_| panic!("column {k}: {}", cols[k]));
    let rate = |c: &str| if f(c).is_nan() { "—".to_string() } else { format!("{:.3}", f(c) / 1e6) };
    let pressure = |c: &str| {
        let key = format!("p_{c}");
        if f(&key).is_nan() { "—".to_string() } else { format!("{:.3} ± {:.3}", f(&key), f(&format!("{key}_se"))) }
    };
    let ratio = |c: &str| {
        if f(c).is_nan() {
            "—".to_string()
        } else {
            format!("{:.2} ({:.2}–{:.2})", f(c), f(&format!("{c}_min")), f(&format!("{c}_max")))
        }
    };
    format!(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {}; {}; {}; {}; {} | {} |",
        cols["phi"],
        cols["N"],
        rate("single"),
        rate("cell"),
        rate("dynamo"),
        rate("cells"),
        rate("lists"),
        ratio("ratio_single"),
        ratio("ratio_dynamo"),
        pressure("single"),
        pressure("cell"),
        pressure("dynamo"),
        pressure("cells"),
        pressure("lists"),
        cols["pressures"]
    )
}

#[test]
fn the_head_to_head_table_in_3d_quotes_the_script_output() {
    let page = read("docs/performance.md");
    // The first full run (with DynamO) and the rerun with a later build (without it), each a table of the page.
    let files = [
        ("docs/performance/peers_3d.tsv", 6),
        ("docs/performance/peers_3d_rerun.tsv", 6),
        ("docs/performance/peers_3d_million.tsv", 1),
    ];
    for (file, least) in files {
        let text = read(file);
        let mut lines = text.lines().filter(|l| !l.starts_with('#'));
        let header: Vec<&str> = lines.next().expect("a header line").split('\t').collect();
        let mut states = 0;
        for line in lines {
            let row = peers_row(&header, line);
            assert!(page.contains(&row), "docs/performance.md lacks the row {row} ({file})");
            states += 1;
        }
        assert!(states >= least, "{file}: {states} states, fewer than {least}");
    }
    // The page: every pressure of the rerun is the first run's (same seeds, same trajectories) at three decimals.
    let table = |file: &str| -> Vec<HashMap<String, String>> {
        let text = read(file);
        let mut lines = text.lines().filter(|l| !l.starts_with('#'));
        let header: Vec<String> = lines.next().unwrap().split('\t').map(String::from).collect();
        lines.map(|l| header.iter().cloned().zip(l.split('\t').map(String::from)).collect()).collect()
    };
    let (first, rerun) = (table("docs/performance/peers_3d.tsv"), table("docs/performance/peers_3d_rerun.tsv"));
    for row in &rerun {
        let old =
            first.iter().find(|r| r["phi"] == row["phi"] && r["N"] == row["N"]).expect("the state in the first run");
        for code in ["p_single", "p_cell", "p_cells", "p_lists"] {
            let three = |r: &HashMap<String, String>| format!("{:.3}", r[code].parse::<f64>().unwrap());
            assert_eq!(three(row), three(old), "φ = {}, N = {}: {code}", row["phi"], row["N"]);
        }
    }
    assert!(page.contains("**Every pressure is the first run's to the last digit**"));
    // N = 10⁶ against N = 4000 at φ = 0.45: the cost per collision of each, as the page quotes it.
    let million = &table("docs/performance/peers_3d_million.tsv")[0];
    let small = rerun.iter().find(|r| r["phi"] == "0.45" && r["N"] == "4000").unwrap();
    let times = |code: &str| small[code].parse::<f64>().unwrap() / million[code].parse::<f64>().unwrap();
    let quoted = format!(
        "the cells {:.1} times (0.145 against 0.484 × 10⁶ collisions/s) and the lists {:.1} times (0.182 against 0.869), where the peer's Single pays {:.1} times",
        times("cells"),
        times("lists"),
        times("single")
    );
    let flat = page.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(flat.contains(&quoted), "{quoted}");
    assert!(times("cells").min(times("lists")) > 2.0, "the page: more than the 2× asked");
    let counts = read("docs/performance/peers_3d_instructions.tsv");
    let quoted: Vec<&str> = counts.lines().filter_map(|l| l.strip_prefix("# instruction")).collect();
    assert_eq!(quoted.len(), 2, "the counts and the profile");
    for line in quoted {
        assert!(page.contains(&format!("instruction{line}")), "docs/performance.md lacks: instruction{line}");
    }
}
