//! docs/depth.md quotes the files docs/depth/make.sh writes (`granular depth` on the paper's point) and the disc
//! studies' files of docs/separation/: its tables are the generated ones, the generated ones are their CSV, and each
//! sentence of "what the runs show" holds in those files.

use std::collections::HashMap;
use std::path::Path;

fn read(p: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(p)).unwrap_or_else(|e| panic!("{p}: {e}"))
}

fn csv(p: &str) -> Vec<HashMap<String, String>> {
    let text = read(p);
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(str::to_string).collect();
    lines.map(|l| header.iter().cloned().zip(l.split(',').map(str::to_string)).collect()).collect()
}

fn num(s: &str) -> f64 {
    s.trim().parse().unwrap_or_else(|e| panic!("{s:?}: {e}"))
}

/// The table lines (from `| 1` on) of a markdown text, in order.
fn table_rows(text: &str) -> Vec<&str> {
    text.lines().filter(|l| l.starts_with("| ") && l[2..].starts_with(|c: char| c.is_ascii_digit())).collect()
}

fn pm(row: &HashMap<String, String>, key: &str) -> String {
    format!("{:.4} ± {:.4}", num(&row[key]), num(&row[&format!("{key}_stderr")]))
}

#[test]
fn the_page_tables_are_the_generated_ones_and_those_are_their_csv() {
    let page = read("docs/depth.md");
    let page_rows = table_rows(&page);
    let mut at = 0;
    for dir in ["docs/depth", "docs/depth/w624"] {
        let generated = read(&format!("{dir}/depth.md"));
        let rows = csv(&format!("{dir}/depth.csv"));
        let lines = table_rows(&generated);
        assert_eq!(lines.len(), rows.len(), "{dir}: a table line per CSV row");
        for (line, row) in lines.iter().zip(&rows) {
            let slope = if row["log_slope"] == "NaN" { "—".to_string() } else { pm(row, "log_slope") };
            let want = format!(
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                row["depth"],
                if row["plates"] == "true" { "plates" } else { "periodic" },
                row["particles"],
                pm(row, "temperature"),
                pm(row, "dense_fraction"),
                pm(row, "uniform_dense_fraction"),
                if row["separates"] == "true" { "yes" } else { "no" },
                slope,
            );
            assert_eq!(*line, want, "{dir}/depth.md");
            assert_eq!(page_rows.get(at), Some(line), "docs/depth.md quotes {dir}/depth.md");
            at += 1;
        }
    }
    assert_eq!(at, page_rows.len(), "every table row of the page is a generated one");
    assert_eq!(read("docs/depth/plan.txt").trim(), "--quick", "the page says its runs are --quick ones");
}

#[test]
fn what_the_page_says_the_runs_show_holds_in_their_files() {
    let narrow = csv("docs/depth/depth.csv");
    let wide = csv("docs/depth/w624/depth.csv");
    let depths: Vec<f64> = narrow.iter().map(|r| num(&r["depth"])).collect();
    assert_eq!(depths, [1.2, 2.0, 5.0, 20.0]);
    // Negative at every depth by more than two standard errors.
    for r in &narrow {
        assert!(num(&r["log_slope"]) + 2.0 * num(&r["log_slope_stderr"]) < 0.0, "D = {}", r["depth"]);
    }
    // Every depth separates at W = 624, with a dense fraction above the discs' (read below).
    let discs_w = csv("docs/separation/width_threshold/width_threshold.csv");
    let disc = |w: &str| discs_w.iter().find(|r| r["epsilon"] == "0.75" && r["width"] == w).unwrap().clone();
    let (d156, d624) = (disc("156"), disc("624"));
    assert_eq!((d156["separates"].as_str(), d624["separates"].as_str()), ("false", "true"));
    let page = read("docs/depth.md");
    for (value, shown) in
        [(&d156["dense_fraction"], "0.0071 at W = 156"), (&d624["dense_fraction"], "0.159 at W = 624")]
    {
        let digits = shown.split(' ').next().unwrap();
        assert!((num(value) - num(digits)).abs() <= 0.5 * 10f64.powi(-(digits.len() as i32 - 2)), "{shown}: {value}");
        assert!(page.contains(shown), "the page quotes {shown}");
    }
    for r in &wide {
        assert_eq!(r["separates"], "true", "W = 624, D = {}", r["depth"]);
        assert!(num(&r["dense_fraction"]) > num(&d624["dense_fraction"]), "W = 624, D = {}", r["depth"]);
    }
    // At W = 156 the monolayer does not separate and every deeper bed does.
    for r in &narrow {
        assert_eq!(r["separates"] == "true", num(&r["depth"]) >= 2.0, "W = 156, D = {}", r["depth"]);
    }
    // The discs' slope at Nσ = 1, and the deep beds' temperature against the discs'.
    let eos = csv("docs/separation/amplitude/lateral_eos.csv");
    let one = eos.iter().find(|r| r["n_sigma"] == "1").unwrap();
    let quoted = format!("{:.3} ± {:.3}", num(&one["log_slope"]), num(&one["log_slope_stderr"]));
    assert!(page.contains(&quoted.replace('-', "−")), "the page quotes the discs' slope {quoted}");
    let t_discs = format!("{:.2}", num(&one["temperature"]));
    let t_deep = format!("{:.2}", num(&narrow[3]["temperature"]));
    assert!(page.contains(&format!("{t_deep} against {t_discs}")), "T {t_deep} against {t_discs}");
}
