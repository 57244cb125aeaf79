//! docs/performance.md's instruction table quotes the two outputs of `bench/instructions.sh` kept beside it
//! (docs/performance/instructions_before.txt and instructions.txt), so it cannot drift from them.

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
