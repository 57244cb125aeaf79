//! docs/results.md quotes files the code wrote: the phase map and its transition line from docs/phase_diagram/
//! (`granular phase-diagram`), the base comparison from docs/results/compare/, and the whole report of the last
//! full `granular reproduce` from docs/results/report.md (copied there by `docs/results/make.sh --report DIR`),
//! whose side-by-side verdicts, commit, run count and wall time README.md quotes. Each is compared here, so neither
//! page can drift from the runs it names. `GRANULAR_BLESS=1` makes the reproduction's test rewrite the page's block
//! from the report instead of comparing (what docs/results/make.sh does after a new full run).

use std::collections::HashMap;
use std::path::Path;

fn path(p: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn read(p: &str) -> String {
    std::fs::read_to_string(path(p)).unwrap_or_else(|e| panic!("{p}: {e}"))
}

/// The cells of the first table after the line that starts with `header` (the rule line skipped).
fn table_after(page: &str, header: &str) -> Vec<Vec<String>> {
    let start = page.find(header).unwrap_or_else(|| panic!("no table {header:?}"));
    page[start..]
        .lines()
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| l.trim_matches('|').split('|').map(|c| c.trim().to_string()).collect())
        .collect()
}

#[test]
fn the_phase_map_is_the_committed_diagram() {
    let page = read("docs/results.md");
    let csv = read("docs/phase_diagram/phase_diagram.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (e, n, f, phase) = (col("epsilon"), col("n_sigma"), col("separated_fraction"), col("phase"));
    let mut cells: HashMap<(String, String), String> = HashMap::new();
    for line in lines {
        let v: Vec<&str> = line.split(',').collect();
        let letter = match v[phase] {
            "uniform" => "U",
            "separated" => "S",
            "convecting" => "C",
            other => panic!("phase {other}"),
        };
        let fraction: f64 = v[f].parse().unwrap();
        cells.insert((v[n].to_string(), v[e].to_string()), format!("{letter} {fraction:.2}"));
    }
    let map_header = "| Nσ \\ ε |";
    let epsilons: Vec<String> = page[page.find(map_header).expect("the map")..]
        .lines()
        .next()
        .unwrap()
        .trim_matches('|')
        .split('|')
        .skip(1)
        .map(|c| c.trim().to_string())
        .collect();
    let rows = table_after(&page, map_header);
    assert_eq!(rows.len(), 7, "one row per Nσ");
    let mut compared = 0;
    for row in &rows {
        for (eps, cell) in epsilons.iter().zip(&row[1..]) {
            let want = cells.get(&(row[0].clone(), eps.clone())).unwrap_or_else(|| panic!("no point {} {eps}", row[0]));
            assert_eq!(cell, want, "Nσ = {}, ε = {eps}", row[0]);
            compared += 1;
        }
    }
    assert_eq!(compared, cells.len(), "every point of the diagram is on the page");
    // The transition line: ε_c (range) per Nσ, as the diagram's own report gives it.
    let report = read("docs/phase_diagram/report.md");
    let line: HashMap<String, String> = table_after(&report, "| Nσ | ε_c | range")
        .into_iter()
        .map(|r| (r[0].clone(), if r[1] == "—" { "none".to_string() } else { format!("{} ({})", r[1], r[2]) }))
        .collect();
    let on_page = table_after(&page, "| Nσ | 1 | 2 | 3 | 4 | 5 | 6 | 8 |");
    let names = ["1", "2", "3", "4", "5", "6", "8"];
    for (n, cell) in names.iter().zip(&on_page[0][1..]) {
        assert_eq!(cell, &line[*n], "ε_c at Nσ = {n}");
    }
}

/// The text between `<!-- NAME:begin -->` and `<!-- NAME:end -->` of the page, trimmed.
fn block<'a>(page: &'a str, name: &str) -> &'a str {
    let (begin, end) = (format!("<!-- {name}:begin -->"), format!("<!-- {name}:end -->"));
    let start = page.find(&begin).unwrap_or_else(|| panic!("no {begin}")) + begin.len();
    let stop = page.find(&end).unwrap_or_else(|| panic!("no {end}"));
    page[start..stop].trim()
}

#[test]
fn the_base_comparison_is_the_committed_run() {
    // docs/results/compare/compare.md is what `granular compare-bases examples/vibrated_bed.toml --out
    // docs/results/compare` wrote (4 replicas per base); the page carries it whole.
    let page = read("docs/results.md");
    let written = read("docs/results/compare/compare.md");
    assert_eq!(block(&page, "compare"), written.trim(), "docs/results.md's base table is not compare.md");
    assert!(written.starts_with("Scene examples/vibrated_bed.toml, 4 replica(s) per base"), "{written}");
}

/// The reproduction's report as the page carries it: its title dropped (the page has its own), every heading one
/// level deeper (they sit under the page's "Reproducing the paper").
fn report_as_block(report: &str) -> String {
    let body = report.split_once('\n').map_or("", |(_, rest)| rest);
    body.lines()
        .map(|l| if l.starts_with('#') { format!("#{l}") } else { l.to_string() })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_reproduction_is_the_last_full_run() {
    // docs/results/report.md is the report.md of the last full `granular reproduce` (copied by
    // `docs/results/make.sh --report DIR`); the page carries all of it, so no number of it is typed by hand.
    let report = read("docs/results/report.md");
    assert!(report.starts_with("# Reproduction: Sunthar & Kumaran"), "not a reproduction report");
    assert!(report.contains("Mode: full;"), "docs/results/report.md is not a full run's report");
    let page = read("docs/results.md");
    let expected = report_as_block(&report);
    if std::env::var_os("GRANULAR_BLESS").is_some() {
        let (begin, end) = ("<!-- reproduce:begin -->", "<!-- reproduce:end -->");
        let (head, rest) = page.split_once(begin).expect("no <!-- reproduce:begin -->");
        let (_, tail) = rest.split_once(end).expect("no <!-- reproduce:end -->");
        std::fs::write(path("docs/results.md"), format!("{head}{begin}\n{}\n{end}{tail}", expected.trim())).unwrap();
        return;
    }
    assert!(
        block(&page, "reproduce") == expected.trim(),
        "docs/results.md's reproduction is not docs/results/report.md"
    );
}

#[test]
fn the_readme_table_is_the_last_full_run() {
    // README.md's "Results in one table" is the report's side-by-side verdicts, and its sentence naming the run
    // gives the report's commit and number of runs; its "about N minutes" for the full run is the report's wall time.
    let report = read("docs/results/report.md");
    let readme = read("README.md");
    let rows = |text: &str| -> Vec<String> {
        let start = text.find("| # | claim (paper) | amplitude | rms |").expect("no side-by-side table");
        text[start..].lines().take_while(|l| l.starts_with('|')).map(str::to_string).collect()
    };
    assert_eq!(rows(&readme), rows(&report), "README.md's table is not docs/results/report.md's");
    let header = report.lines().find(|l| l.starts_with("Mode: ")).expect("no header");
    let commit = header.split("commit ").nth(1).and_then(|s| s.split(';').next()).expect("no commit");
    let runs = header.split(" vibrated-bed runs in ").next().and_then(|s| s.rsplit(' ').next()).expect("no run count");
    let seconds: f64 = header
        .split(" vibrated-bed runs in ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .expect("no wall time");
    let short = &commit[..7.min(commit.len())];
    assert!(
        readme.contains(&format!("(commit {short}, {runs} runs;")),
        "README.md does not name commit {short}, {runs} runs"
    );
    // A launch under a minute found its runs done and only rewrote the report: its wall time is not the run's,
    // and README.md keeps the last measured one-launch figure.
    if seconds >= 60.0 {
        let minutes = format!("about {:.0} minutes on 2 cores", seconds / 60.0);
        assert!(readme.contains(&minutes), "README.md does not say {minutes:?}");
    } else {
        assert!(readme.contains(" minutes on 2 cores, resumable"), "README.md gives no wall time for the full run");
    }
}
