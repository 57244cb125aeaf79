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

/// The page from `heading` to the next `## ` heading.
fn section<'a>(page: &'a str, heading: &str) -> &'a str {
    let start = page.find(heading).unwrap_or_else(|| panic!("the page has {heading:?}"));
    let rest = &page[start + heading.len()..];
    &rest[..rest.find("\n## ").unwrap_or(rest.len())]
}

fn pm(row: &HashMap<String, String>, key: &str) -> String {
    format!("{:.4} ± {:.4}", num(&row[key]), num(&row[&format!("{key}_stderr")]))
}

#[test]
fn the_page_tables_are_the_generated_ones_and_those_are_their_csv() {
    let page = read("docs/depth.md");
    let page_rows = table_rows(section(&page, "## Separation and lateral slope per depth"));
    let mut at = 0;
    for dir in ["docs/depth", "docs/depth/w624", "docs/depth/full", "docs/depth/full/w2496"] {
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
    assert_eq!(read("docs/depth/full/plan.txt").trim(), "full", "the page says the full plan ran at every depth");
    assert_eq!(
        read("docs/depth/full/w2496/plan.txt").trim(),
        "full --depths 1.2,2",
        "W = 2496 at D = 1.2 and 2 so far"
    );
}

/// The full plan's sentences: its verdicts, its slopes against the discs' and its dense fractions against the quick
/// runs', each figure recomputed from the files.
#[test]
fn what_the_page_says_of_the_full_plan_holds_in_its_files() {
    let full = csv("docs/depth/full/depth.csv");
    let quick = csv("docs/depth/w624/depth.csv");
    let page = read("docs/depth.md");
    let discs_w = csv("docs/separation/width_threshold/width_threshold.csv");
    let d624 = discs_w.iter().find(|r| r["epsilon"] == "0.75" && r["width"] == "624").unwrap();
    let eos = csv("docs/separation/amplitude/lateral_eos.csv");
    let one = eos.iter().find(|r| r["n_sigma"] == "1").unwrap();
    let z = |a: f64, sa: f64, b: f64, sb: f64| (a - b).abs() / sa.hypot(sb);
    let regions = csv("docs/depth/full/regions.csv");
    let (mut weakest, mut gap, mut agree) = ((f64::INFINITY, String::new()), 0.0f64, 0.0f64);
    let mut shallow_first = vec![];
    for r in &full {
        let d = &r["depth"];
        assert_eq!(r["separates"], "true", "full plan, D = {d}");
        assert!(num(&r["dense_fraction"]) > num(&d624["dense_fraction"]), "full plan, D = {d}");
        let (slope, se) = (num(&r["log_slope"]), num(&r["log_slope_stderr"]));
        assert!(slope + 2.0 * se < 0.0, "full plan, D = {d}");
        if -slope / se < weakest.0 {
            weakest = (-slope / se, d.clone());
        }
        let q = quick.iter().find(|q| q["depth"] == *d).unwrap();
        let (df, dse) = (num(&r["dense_fraction"]), num(&r["dense_fraction_stderr"]));
        let (qf, qse) = (num(&q["dense_fraction"]), num(&q["dense_fraction_stderr"]));
        let quarters: Vec<_> = regions.iter().filter(|g| g["depth"] == *d).collect();
        assert_eq!(quarters.len(), 4, "D = {d}: regions.csv has the runs' four quarters");
        let first = &quarters[0];
        let (n0, se0) = (num(&first["dense_regions"]), num(&first["dense_regions_stderr"]));
        let differs = z(df, dse, qf, qse);
        if differs <= 3.0 {
            gap = gap.max(differs);
            shallow_first.push(n0);
        } else {
            // Where the quick and full plans differ the page gives the gap and the measured reason: the runs'
            // first quarter holds more than one dense region, and the last two hold one.
            let quoted = format!(
                "{df:.3} ±\n  {dse:.3}, is {differs:.1} combined standard errors above the quick runs' {qf:.3} ± {qse:.3}"
            );
            assert!(page.contains(&quoted), "D = {d}: {quoted}");
            assert!(n0 - 2.0 * se0 > 1.0, "D = {d}: the first quarter holds more than one region: {n0} ± {se0}");
            assert!(page.contains(&format!("holds {n0:.2} ± {se0:.2} dense regions")), "D = {d}: {n0}");
            for g in &quarters[2..] {
                let (n, se) = (num(&g["dense_regions"]), num(&g["dense_regions_stderr"]));
                assert!(format!("{n:.2} ± {se:.2}") == "1.00 ± 0.00", "D = {d}, from t = {}: {n} ± {se}", g["from"]);
            }
            assert!(page.contains("from t = 10⁴ it holds one (1.00 ± 0.00)"));
        }
        let against = z(slope, se, num(&one["log_slope"]), num(&one["log_slope_stderr"]));
        if num(d) < 5.0 {
            agree = agree.max(against);
        } else {
            assert!(page.contains(&format!("is steeper by {against:.1} of them")), "D = {d}: {against}");
        }
    }
    // W = 2496: the monolayer and the 2σ bed separate, each above its W = 624 fraction; the monolayer's dense
    // regions merge into one by t = 10⁴, the 2σ bed's stay two to the runs' end.
    let wide = csv("docs/depth/full/w2496/depth.csv");
    assert_eq!(wide.iter().map(|w| w["depth"].as_str()).collect::<Vec<_>>(), ["1.2", "2"], "the plan's depths");
    let quarters = csv("docs/depth/full/w2496/regions.csv");
    let flat = page.split_whitespace().collect::<Vec<_>>().join(" ");
    let regions = |d: &str| -> Vec<String> {
        let rows = quarters.iter().filter(|g| g["depth"] == d);
        rows.map(|g| format!("{:.2} ± {:.2}", num(&g["dense_regions"]), num(&g["dense_regions_stderr"]))).collect()
    };
    let mut first = Vec::new();
    for (w, name, late) in [(&wide[0], "monolayer", 1.0), (&wide[1], "2σ bed", 2.0)] {
        let narrow = full.iter().find(|r| r["depth"] == w["depth"]).unwrap();
        assert_eq!(w["separates"], "true", "D = {} separates at W = 2496", w["depth"]);
        assert!(
            num(&w["dense_fraction"]) > num(&narrow["dense_fraction"]),
            "D = {}: W = 2496 above W = 624",
            w["depth"]
        );
        let quoted = format!(
            "{name}'s dense fraction, {:.4} ± {:.4}, is above the {:.4} ± {:.4} at W = 624",
            num(&w["dense_fraction"]),
            num(&w["dense_fraction_stderr"]),
            num(&narrow["dense_fraction"]),
            num(&narrow["dense_fraction_stderr"])
        );
        assert!(flat.contains(&quoted), "{quoted}");
        let held = regions(&w["depth"]);
        assert_eq!(held.len(), 4, "D = {}: four quarters", w["depth"]);
        for late_quarter in &held[2..] {
            let n: f64 = late_quarter.split(' ').next().unwrap().parse().unwrap();
            assert!((n - late).abs() < 0.05, "D = {}: {late} regions from t = 10⁴, not {late_quarter}", w["depth"]);
        }
        first.push(held[0].clone());
        let count = if late == 1.0 { "the monolayer holds one" } else { "the 2σ bed two" };
        assert!(flat.contains(&format!("{count} ({} and {})", held[2], held[3])), "{held:?}");
    }
    let quoted =
        format!("monolayer's runs hold {} dense regions and the 2σ bed's {} ([regions.csv]", first[0], first[1]);
    assert!(flat.contains(&quoted), "{quoted}");
    // The quick runs' own record: two dense regions at 20σ over their second half, about one at every other depth.
    let quick_regions = csv("docs/depth/w624/regions.csv");
    let (mut shallow_lo, mut shallow_hi) = (f64::INFINITY, 0.0f64);
    for g in quick_regions.iter().filter(|g| num(&g["from"]) >= 1500.0) {
        let (n, se) = (num(&g["dense_regions"]), num(&g["dense_regions_stderr"]));
        if g["depth"] == "20" {
            assert!(page.contains(&format!("the 20σ bed holds {n:.2} ± {se:.2} dense regions, the shallower")), "{n}");
            assert!(n - 2.0 * se > 1.0, "20σ holds more than one region at t ≥ {}", g["from"]);
        } else {
            (shallow_lo, shallow_hi) = (shallow_lo.min(n), shallow_hi.max(n));
        }
    }
    assert!(page.contains(&format!("the shallower beds {shallow_lo:.2}–{shallow_hi:.2}")), "{shallow_lo}–{shallow_hi}");
    let (lo, hi) = shallow_first.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &n| (l.min(n), h.max(n)));
    assert!(page.contains(&format!("hold {lo:.2}–{hi:.2} regions over the first quarter")), "{lo}–{hi}");
    let (weakest, at) = weakest;
    assert!(page.contains(&format!("at D = {at} is the weakest, {weakest:.1} of them")), "weakest {weakest} at {at}");
    assert!(page.contains(&format!("within {:.1} combined\n  standard errors (", (gap * 10.0).ceil() / 10.0)), "{gap}");
    assert!(page.contains(&format!("within {:.1} combined\n  standard errors; the 5σ", (agree * 10.0).ceil() / 10.0)));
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

/// The exponents' table of "Against experiments" is the generated one (docs/depth/scaling/scaling.md), which is
/// exponents.csv; each verdict is the criterion (two combined standard errors) recomputed here; and each sentence
/// of "what the runs show" holds in the files.
#[test]
fn the_scaling_section_quotes_its_files_and_its_sentences_hold_in_them() {
    let page = read("docs/depth.md");
    let text = section(&page, "## Against experiments: the bed's rise and energy against the drive");
    let generated = read("docs/depth/scaling/scaling.md");
    let exponents = csv("docs/depth/scaling/exponents.csv");
    let table: Vec<&str> = generated.lines().skip_while(|l| !l.starts_with("| dim | exponent")).skip(2).collect();
    assert_eq!(table.len(), exponents.len(), "a table line per exponent");
    for (line, x) in table.iter().zip(&exponents) {
        assert!(text.contains(line), "the page quotes {line}");
        let value = |k: &str| num(&x[k]);
        let published = if x["agrees"] == "NA" {
            "—".to_string()
        } else {
            format!("{} ± {}", x["published"], x["published_error"])
        };
        assert!(line.contains(&format!("| {:.3} ± {:.3} |", value("value"), value("stderr"))), "{line}");
        assert!(line.contains(&format!("| {published} |")), "{line}");
        if x["agrees"] != "NA" {
            let agrees =
                (value("value") - value("published")).abs() <= 2.0 * value("stderr").hypot(value("published_error"));
            assert_eq!(x["agrees"], agrees.to_string(), "{line}");
            assert!(line.ends_with(if agrees { "| agrees |" } else { "| differs |" }), "{line}");
        }
    }
    assert_eq!(read("docs/depth/scaling/plan.txt").trim(), "full", "the page says the full plan ran");
    let find = |dim: &str, name: &str, at: &str| {
        exponents
            .iter()
            .find(|x| x["dim"] == dim && x["name"] == name && (at.is_empty() || x["layers"] == at || x["speed"] == at))
            .unwrap_or_else(|| panic!("{dim} {name} {at}"))
            .clone()
    };
    let quoted = |x: &HashMap<String, String>| format!("{:.3} ± {:.3}", num(&x["value"]), num(&x["stderr"]));
    // No single power law: χ²/dof over 100 in both dimensions, quoted.
    for dim in ["2", "3"] {
        let chi2 = num(&find(dim, "alpha", "")["chi2_per_dof"]);
        assert!(chi2 > 100.0, "dim {dim}: χ²/dof {chi2}");
        assert!(text.contains(&format!("{chi2:.2}")), "the page quotes χ²/dof {chi2:.2}");
        // The local α falls as the bed deepens, each step by more than two combined standard errors.
        let local: Vec<(f64, f64)> = exponents
            .iter()
            .filter(|x| x["dim"] == dim && x["name"] == "alpha_local")
            .map(|x| (num(&x["value"]), num(&x["stderr"])))
            .collect();
        assert_eq!(local.len(), 3);
        for w in local.windows(2) {
            assert!(w[0].0 - w[1].0 > 2.0 * w[0].1.hypot(w[1].1), "dim {dim}: local α falls: {local:?}");
        }
        for x in exponents.iter().filter(|x| x["dim"] == dim && x["name"] == "alpha_local") {
            assert!(text.contains(&quoted(x)), "the page quotes the local α {}", quoted(x));
        }
    }
    // The spheres' local β grows with the drive, end to end.
    let (b2, b675) = (find("3", "beta_local", "2"), find("3", "beta_local", "6.75"));
    assert!(num(&b675["value"]) - num(&b2["value"]) > 2.0 * num(&b2["stderr"]).hypot(num(&b675["stderr"])));
    // The verdicts the bullets state.
    for (dim, name, at, verdict) in [
        ("3", "alpha", "", "true"),
        ("3", "beta", "", "false"),
        ("3", "beta_local", "2", "true"),
        ("2", "alpha", "", "true"),
        ("2", "delta_dilute", "1.5", "true"),
        ("3", "delta_dilute", "1.5", "true"),
        ("2", "delta_dense", "6", "true"),
        ("3", "delta_dense", "6", "false"),
    ] {
        let x = find(dim, name, at);
        assert_eq!(x["agrees"], verdict, "{dim} {name} {at}");
        assert!(text.contains(&quoted(&x)), "the page quotes {dim} {name} {at}: {}", quoted(&x));
    }
    // δ's factors: the dilute beds within 12% of the dilute theory's p = 1, q = ½; the dense input the same in
    // both dimensions to 1%, the dense loss differing by more than two combined standard errors, and the
    // logarithms quoted.
    for dim in ["2", "3"] {
        let (p, q) = (num(&find(dim, "input_dilute", "1.5")["value"]), num(&find(dim, "loss_dilute", "1.5")["value"]));
        assert!((p - 1.0).abs() < 0.12 && (q / 0.5 - 1.0).abs() < 0.12, "dim {dim}: p = {p}, q = {q}");
        for name in ["input_dilute", "loss_dilute", "input_dense", "loss_dense"] {
            let at = if name.ends_with("dilute") { "1.5" } else { "6" };
            assert!(text.contains(&quoted(&find(dim, name, at))), "the page quotes {dim} {name}");
        }
    }
    let v = |dim: &str, name: &str| num(&find(dim, name, "6")["value"]);
    let se = |dim: &str, name: &str| num(&find(dim, name, "6")["stderr"]);
    assert!((v("2", "input_dense") / v("3", "input_dense") - 1.0).abs() < 0.01);
    assert!(
        (v("3", "loss_dense") - v("2", "loss_dense")).abs() > 2.0 * se("2", "loss_dense").hypot(se("3", "loss_dense"))
    );
    for (ratio, label) in [
        ((v("2", "delta_dense") / v("3", "delta_dense")).ln(), "ln(δ₂/δ₃) = "),
        ((v("3", "loss_dense") / v("2", "loss_dense")).ln(), "ln(q₃/q₂) = "),
        ((v("2", "input_dense") / v("3", "input_dense")).ln(), "ln(p₂/p₃) = "),
    ] {
        assert!(text.contains(&format!("{label}{ratio:.3}")), "the page quotes {label}{ratio:.3}");
    }
    let transient = csv("docs/depth/scaling/scaling.csv").iter().map(|r| num(&r["transient"])).fold(0.0, f64::max);
    assert!(transient <= 0.017 && text.contains("at most 1.7% of what is injected"), "{transient}");
    // The restitution table: each row the e-runs' exponents; the dense δ rises with e, p rises, q falls, and
    // β's values lie within 1.5 combined standard errors of one another.
    assert!(text.contains("  | e | β, every point | local β at v₀ = 2 | δ dense | p dense | q dense |"));
    let mut seen = vec![];
    for (e, dir) in [("0.8", "scaling_e0.8"), ("0.9", "scaling"), ("0.95", "scaling_e0.95")] {
        let ex = csv(&format!("docs/depth/{dir}/exponents.csv"));
        let get = |name: &str, at: &str| {
            ex.iter()
                .find(|x| x["dim"] == "3" && x["name"] == name && (at.is_empty() || x["speed"] == at))
                .unwrap()
                .clone()
        };
        let cells = [
            get("beta", ""),
            get("beta_local", "2"),
            get("delta_dense", ""),
            get("input_dense", ""),
            get("loss_dense", ""),
        ];
        let want = format!("  | {e} | {} |", cells.iter().map(&quoted).collect::<Vec<_>>().join(" | "));
        assert!(text.contains(&format!("\n{want}\n")), "the page has {want}");
        assert_eq!(cells[1]["agrees"], "true", "e = {e}: the local β at v₀ = 2 agrees");
        if dir != "scaling" {
            assert_eq!(read(&format!("docs/depth/{dir}/plan.txt")).trim(), "full");
        }
        seen.push(cells.map(|x| (num(&x["value"]), num(&x["stderr"]))));
    }
    for w in seen.windows(2) {
        assert!(w[1][2].0 > w[0][2].0 && w[1][3].0 > w[0][3].0 && w[1][4].0 < w[0][4].0, "{seen:?}");
    }
    for a in &seen {
        for b in &seen {
            assert!((a[0].0 - b[0].0).abs() <= 1.55 * a[0].1.hypot(b[0].1), "β: {seen:?}");
        }
    }
    // With z_rest 10% taller the global exponents move by at most the quoted shift, and no verdict changes.
    let mut most: f64 = 0.0;
    for dim in ["2", "3"] {
        for name in ["alpha", "beta"] {
            let (a, b) = (find(dim, name, ""), find(dim, &format!("{name}_taller_rest"), ""));
            most = most.max((num(&a["value"]) - num(&b["value"])).abs());
            assert_eq!(a["agrees"], b["agrees"], "dim {dim} {name}: the verdict stays");
        }
    }
    assert!(text.contains(&format!("by at most {most:.3}")), "the page quotes the shift {most:.3}");
}

/// A markdown table's body lines (after its header and rule) starting at the line that begins with `header`.
fn table_after<'a>(text: &'a str, header: &str) -> Vec<&'a str> {
    text.lines().skip_while(|l| !l.starts_with(header)).skip(2).take_while(|l| l.starts_with('|')).collect()
}

/// "The monolayer against the disc bed" quotes docs/depth/monolayer/, whose table is its CSV with the criterion
/// (two combined standard errors) recomputed here, and its sentences hold in the CSV.
#[test]
fn the_monolayer_section_quotes_its_files_and_its_sentences_hold_in_them() {
    let page = read("docs/depth.md");
    let text = section(&page, "## The monolayer against the disc bed");
    let generated = read("docs/depth/monolayer/monolayer.md");
    let rows = csv("docs/depth/monolayer/monolayer.csv");
    let lines = table_after(&generated, "| observable");
    let shown = |r: &HashMap<String, String>, k: &str| {
        let v = num(&r[k]);
        if v.is_finite() { pm(r, k) } else { "—".into() }
    };
    let mut matched = vec![];
    for (line, r) in lines.iter().zip(&rows) {
        assert!(text.contains(line), "the page quotes {line}");
        let d = num(&r["difference_in_stderr"]);
        let recomputed =
            (num(&r["discs"]) - num(&r["spheres"])).abs() / num(&r["discs_stderr"]).hypot(num(&r["spheres_stderr"]));
        let verdict = if d.is_finite() {
            assert!((d - recomputed).abs() < 1e-9, "{line}");
            assert_eq!(r["matches"], (d <= 2.0).to_string(), "{line}");
            if d <= 2.0 { "yes" } else { "no" }
        } else {
            "—"
        };
        let want = format!(
            "| {} | {} | {} | {} | {verdict} |",
            r["observable"].replace('|', "\\|"),
            shown(r, "discs"),
            shown(r, "spheres"),
            if d.is_finite() { format!("{d:.1}") } else { "—".into() }
        );
        assert_eq!(*line, want);
        matched.push((r["observable"].clone(), r["matches"].clone()));
    }
    assert_eq!(lines.len(), 10, "every observable has its line");
    // Every in-plane observable matches but the uniform bed's false-alarm level; both beds separate; the profile.
    for (name, m) in &matched {
        let want = match name.as_str() {
            "uniform bed's dense fraction" => "false",
            "T_y (across the gap)" => "NA",
            _ => "true",
        };
        assert_eq!(m, want, "{name}");
    }
    let get = |k: &str| rows.iter().find(|r| r["observable"] == k).unwrap().clone();
    assert_eq!((get("separates")["discs"].as_str(), get("separates")["spheres"].as_str()), ("true", "true"));
    let worst = num(&get("profile_worst_bin")["difference_in_stderr"]);
    assert!(text.contains(&format!("to {worst:.1} combined standard errors")), "the profile's {worst:.1}");
    let uniform = get("uniform bed's dense fraction");
    assert!(text.contains(&format!("{:.1} combined\n  standard errors apart", num(&uniform["difference_in_stderr"]))));
    let (gap, x) = (get("T_y (across the gap)"), get("T_x (horizontal)"));
    assert!(
        num(&gap["spheres"]) - num(&x["spheres"]) > 2.0 * num(&gap["spheres_stderr"]).hypot(num(&x["spheres_stderr"]))
    );
    for r in [&gap, &get("dense fraction")] {
        assert!(text.contains(&pm(r, "spheres")), "the page quotes {}", pm(r, "spheres"));
    }
}

/// "A driven quasi-2D layer against equilibrium discs" quotes docs/depth/quasi2d/, whose table is its CSV with the
/// criterion recomputed, and its sentences hold in the CSV.
/// A quasi-2D row's first-peak and bond-order differences between layer and discs in combined standard errors,
/// recomputed from its values, and the study's verdict from them (the same structure: both within 2), which must be
/// the file's `same_structure`.
fn differences(r: &HashMap<String, String>) -> (f64, f64, bool) {
    let diff = |a: &str, b: &str| {
        (num(&r[a]) - num(&r[b])).abs() / num(&r[&format!("{a}_stderr")]).hypot(num(&r[&format!("{b}_stderr")]))
    };
    let (dp, dq) = (diff("layer_peak", "disc_peak"), diff("layer_bond_order", "disc_bond_order"));
    let same = dp <= 2.0 && dq <= 2.0;
    assert_eq!(r["same_structure"], same.to_string(), "φ = {}: the file's verdict is the criterion's", r["fraction"]);
    for (key, want) in [("peak_difference", dp), ("bond_order_difference", dq)] {
        assert!(
            (num(&r[key]) - want).abs() < 1e-9 * want.max(1.0),
            "φ = {}: {key} {} against {want}",
            r["fraction"],
            r[key]
        );
    }
    (dp, dq, same)
}

#[test]
fn the_quasi2d_section_quotes_its_files_and_its_sentences_hold_in_them() {
    let page = read("docs/depth.md");
    let text = section(&page, "## A driven quasi-2D layer against equilibrium discs (Reis, Ingale & Shattuck)");
    let generated = read("docs/depth/quasi2d/quasi2d.md");
    let rows = csv("docs/depth/quasi2d/quasi2d.csv");
    let lines = table_after(&generated, "| φ |");
    assert_eq!(lines.len(), rows.len());
    let two =
        |r: &HashMap<String, String>, k: &str| format!("{:.4} ± {:.4}", num(&r[k]), num(&r[&format!("{k}_stderr")]));
    let mut close = vec![];
    for (line, r) in lines.iter().zip(&rows) {
        assert!(text.contains(line), "the page quotes {line}");
        let (dp, dq, same) = differences(r);
        let want = format!(
            "| {} | {} | {} | {} | {dp:.1} | {} | {} | {dq:.1} | {} | {} |",
            r["fraction"],
            r["particles"],
            two(r, "layer_peak"),
            two(r, "disc_peak"),
            two(r, "layer_bond_order"),
            two(r, "disc_bond_order"),
            if same { "yes" } else { "no" },
            two(r, "layer_close")
        );
        assert_eq!(*line, want);
        // Not the same at any φ; the layer's peak lower at every one.
        assert!(!same && num(&r["layer_peak"]) < num(&r["disc_peak"]), "{line}");
        close.push(num(&r["layer_close"]));
    }
    assert!(close.windows(2).all(|w| w[1] > w[0]), "grains closer than σ in projection grow with φ: {close:?}");
    for r in &rows {
        let ratio = num(&r["layer_bond_order"]) / num(&r["disc_bond_order"]);
        let fraction = num(&r["fraction"]);
        if fraction <= 0.55 {
            assert!((1.0 - ratio).abs() < 0.014, "φ = {fraction}: within 1.4% ({ratio})");
        }
    }
    let (first, last) = (&rows[0], &rows[rows.len() - 1]);
    for quoted in
        [two(first, "layer_peak"), two(last, "disc_peak"), two(last, "layer_bond_order"), two(last, "layer_close")]
    {
        assert!(text.contains(&quoted), "the page quotes {quoted}");
    }
    assert_eq!(read("docs/depth/quasi2d/plan.txt").trim(), "full");
}

/// The quasi-2D cell at narrower gaps: the page's table is the generated ones with h in front, and the criterion
/// written before the runs (as h narrows, the overlap in projection and the first peak's difference both fall at
/// every φ) and the verdicts it quotes are recomputed from the three gaps' files.
#[test]
fn the_quasi2d_gaps_quote_their_files_and_the_criterion_holds_in_them() {
    let page = read("docs/depth.md");
    let text = section(&page, "## A driven quasi-2D layer against equilibrium discs (Reis, Ingale & Shattuck)");
    let gaps =
        [("1.6", "docs/depth/quasi2d"), ("1.4", "docs/depth/quasi2d_gap1.4"), ("1.2", "docs/depth/quasi2d_gap1.2")];
    let runs: Vec<Vec<HashMap<String, String>>> = gaps.iter().map(|(_, d)| csv(&format!("{d}/quasi2d.csv"))).collect();
    for ((h, dir), rows) in gaps.iter().zip(&runs).skip(1) {
        assert_eq!(read(&format!("{dir}/plan.txt")).trim(), "full");
        let generated = read(&format!("{dir}/quasi2d.md"));
        assert!(generated.contains(&format!("plates {h}σ apart")), "{dir} ran at h = {h}");
        let lines = table_after(&generated, "| φ |");
        assert_eq!(lines.len(), rows.len());
        for line in lines {
            assert!(text.contains(&format!("| {h} {line}")), "the page quotes h = {h}: {line}");
        }
    }
    let recomputed: Vec<Vec<(f64, f64, bool)>> =
        runs.iter().map(|rows| rows.iter().map(differences).collect()).collect();
    let at = |g: usize, k: usize, key: &str| num(&runs[g][k][key]);
    for k in 0..runs[0].len() {
        assert!(runs.iter().all(|r| r[k]["fraction"] == runs[0][k]["fraction"]), "the same φ at every gap");
        for g in 1..gaps.len() {
            assert!(at(g, k, "layer_close") < at(g - 1, k, "layer_close"), "(1) at φ = {}", runs[0][k]["fraction"]);
            assert!(recomputed[g][k].0 < recomputed[g - 1][k].0, "(2) φ = {}", runs[0][k]["fraction"]);
        }
    }
    let last = runs[0].len() - 1;
    let fmt = |g: usize, key: &str, digits: usize| format!("{:.*}", digits, at(g, last, key));
    let quoted = format!(
        "falls from {} (h = 1.6) to {}\n  (1.4) to {} (1.2) at φ = {}, and the first peak's difference from {} to {} to {} standard errors",
        fmt(0, "layer_close", 2),
        fmt(1, "layer_close", 2),
        fmt(2, "layer_close", 3),
        runs[0][last]["fraction"],
        fmt(0, "peak_difference", 1),
        fmt(1, "peak_difference", 1),
        fmt(2, "peak_difference", 1)
    );
    assert!(text.contains(&quoted), "{quoted}");
    let same = |g: usize| -> Vec<String> {
        let verdicts = runs[g].iter().zip(&recomputed[g]);
        verdicts.filter(|(_, d)| d.2).map(|(r, _)| r["fraction"].clone()).collect()
    };
    assert_eq!(same(2), ["0.4", "0.55"], "the page: at h = 1.2 the same at φ = 0.4 and 0.55");
    assert!(text.contains("At h = 1.2σ the layer's structure is that of equilibrium discs at φ = 0.4 and 0.55"));
    assert_eq!(same(1), ["0.4"], "the page: at h = 1.4 at φ = 0.4 only");
    assert!(text.contains("At h = 1.4σ it is at φ = 0.4 only"));
    let r = &runs[2][last];
    assert!(text.contains(&format!("the peaks agree ({:.1})", num(&r["peak_difference"]))));
    assert!(text.contains(&format!(
        "discs order more (⟨|ψ₆|⟩ {:.4} against\n  {:.4}, {:.1} standard errors)",
        num(&r["disc_bond_order"]),
        num(&r["layer_bond_order"]),
        num(&r["bond_order_difference"])
    )));
}

/// ε_s by the disc spinodal's rule, recomputed: the first downward zero crossing of the slope against ε (linear
/// interpolation), and the range of the crossings of slope ± one standard error (each falling back to the middle).
fn first_crossing(eps: &[f64], slope: &[f64]) -> Option<f64> {
    (1..eps.len())
        .find(|&k| slope[k - 1] > 0.0 && slope[k] <= 0.0)
        .map(|k| eps[k - 1] + (eps[k] - eps[k - 1]) * slope[k - 1] / (slope[k - 1] - slope[k]))
}

/// "The spinodal and a row of the phase diagram per depth" quotes docs/depth/spinodal/, spinodal_quick/ and
/// phase/; ε_s and the verdicts are the rules recomputed from the CSV; the sentences hold in them.
#[test]
fn the_spinodal_and_phase_section_quotes_its_files_and_its_sentences_hold_in_them() {
    let page = read("docs/depth.md");
    let text = section(&page, "## The spinodal and a row of the phase diagram per depth");
    let mut eps_s = HashMap::new();
    for dir in ["spinodal", "spinodal_quick"] {
        let generated = read(&format!("docs/depth/{dir}/spinodal.md"));
        let lines = table_after(&generated, "| D |");
        let slopes = csv(&format!("docs/depth/{dir}/spinodal.csv"));
        let line = csv(&format!("docs/depth/{dir}/spinodal_line.csv"));
        assert_eq!(lines.len(), line.len(), "{dir}: a table line per depth");
        for (l, row) in lines.iter().zip(&line) {
            assert!(text.contains(l), "the page quotes {l}");
            let at: Vec<&HashMap<String, String>> = slopes.iter().filter(|s| s["depth"] == row["depth"]).collect();
            let eps: Vec<f64> = at.iter().map(|s| num(&s["epsilon"])).collect();
            let value = |shift: f64| -> Vec<f64> {
                at.iter().map(|s| num(&s["log_slope"]) + shift * num(&s["log_slope_stderr"])).collect()
            };
            let mid = first_crossing(&eps, &value(0.0)).expect("a crossing");
            let (a, b) =
                (first_crossing(&eps, &value(-1.0)).unwrap_or(mid), first_crossing(&eps, &value(1.0)).unwrap_or(mid));
            for (got, want) in [("epsilon_s", mid), ("epsilon_s_low", a.min(b)), ("epsilon_s_high", a.max(b))] {
                assert!((num(&row[got]) - want).abs() < 1e-9, "{dir} D = {}: {got}", row["depth"]);
            }
            let cells: Vec<String> = at.iter().map(|s| pm(s, "log_slope")).collect();
            assert!(l.contains(&cells.join(" | ")), "{l}");
            assert!(l.ends_with(&format!("{mid:.3} ({:.3}–{:.3}) |", a.min(b), a.max(b))), "{l}");
            eps_s.insert(format!("{dir} {}", row["depth"]), (mid, a.min(b), a.max(b)));
        }
    }
    assert_eq!(read("docs/depth/spinodal/plan.txt").trim(), "full");
    assert_eq!(read("docs/depth/spinodal_quick/plan.txt").trim(), "quick");
    // The discs' ε_s at Nσ = 1, and the sentences.
    let discs = csv("docs/separation/spinodal_amplitude/spinodal_line.csv");
    let one = discs.iter().find(|r| r["n_sigma"] == "1").unwrap();
    let (lo, hi) = (num(&one["epsilon_s_low"]), num(&one["epsilon_s_high"]));
    assert!(text.contains(&format!("{:.3} ({lo:.3}–{hi:.3})", num(&one["epsilon_s"]))));
    for d in ["1.2", "5"] {
        let (_, a, b) = eps_s[&format!("spinodal {d}")];
        assert!(a <= hi && b >= lo, "D = {d}: its range overlaps the discs'");
    }
    assert!(eps_s["spinodal 2"].1 > hi, "D = 2: a range above the discs'");
    for d in ["1.2", "2", "5", "20"] {
        let m = eps_s[&format!("spinodal_quick {d}")].0;
        assert!((0.435..0.525).contains(&m), "quick D = {d}: {m}");
    }
    let full = csv("docs/depth/spinodal/spinodal.csv");
    for d in ["1.2", "5"] {
        let r = full.iter().find(|r| r["depth"] == d && r["epsilon"] == "0.6").unwrap();
        assert!(num(&r["log_slope"]) + 2.0 * num(&r["log_slope_stderr"]) < 0.0, "D = {d} at 0.6");
        assert!(text.contains(&pm(r, "log_slope").replace('-', "−")), "the page quotes D = {d}'s slope at 0.6");
    }
    // The phase row: the table is the CSV with the disc criterion recomputed.
    let generated = read("docs/depth/phase/phase.md");
    let phase = csv("docs/depth/phase/phase.csv");
    let lines = table_after(&generated, "| D |");
    for l in &lines {
        assert!(text.contains(l), "the page quotes {l}");
    }
    for r in &phase {
        let (f, u) = (num(&r["dense_fraction"]), num(&r["uniform_dense_fraction"]));
        let separates =
            f >= 0.05 && f - u > 3.0 * num(&r["dense_fraction_stderr"]).hypot(num(&r["uniform_dense_fraction_stderr"]));
        assert_eq!(r["separates"], separates.to_string(), "D = {}, ε = {}", r["depth"], r["epsilon"]);
        let line = lines.iter().find(|l| l.starts_with(&format!("| {} |", r["depth"]))).unwrap();
        assert!(line.contains(&format!("{} {}", pm(r, "dense_fraction"), if separates { "yes" } else { "no" })));
        // 2σ deep it separates exactly at ε ≥ 0.7, deeper at ε ≥ 0.75; the monolayer nowhere.
        let (d, e) = (num(&r["depth"]), num(&r["epsilon"]));
        let want = (d == 2.0 && e >= 0.7) || (d >= 5.0 && e >= 0.75);
        assert_eq!(separates, want, "D = {}, ε = {}", r["depth"], r["epsilon"]);
    }
    let discs_w = csv("docs/separation/width_threshold/width_threshold.csv");
    let quoted: Vec<String> = ["0.5", "0.6", "0.75", "1"]
        .iter()
        .map(|e| {
            let r = discs_w.iter().find(|r| r["epsilon"] == *e && r["width"] == "156").unwrap();
            assert_eq!(r["separates"], "false", "discs at W = 156, ε = {e}");
            format!("{:.4}", num(&r["dense_fraction"]))
        })
        .collect();
    assert!(text.contains(&quoted.join(", ")), "the page quotes the discs' {quoted:?}");
}

/// "The granular Leidenfrost state" quotes docs/depth/leidenfrost/: its two tables are the generated ones, every
/// state is the criterion recomputed from the CSV (the replicas' majority; the theory's numbers by the rule), the
/// boundaries are the states' first crossings, and the sentences' numbers are in the files.
#[test]
fn the_leidenfrost_section_quotes_its_files_and_its_states_are_the_criterion() {
    let page = read("docs/depth.md");
    let text = section(&page, "## The granular Leidenfrost state (Eshuis et al.)");
    let generated = read("docs/depth/leidenfrost/leidenfrost.md");
    let rows = csv("docs/depth/leidenfrost/leidenfrost.csv");
    assert_eq!(read("docs/depth/leidenfrost/plan.txt").trim(), "full", "the page says the full plan ran");
    let letter = |s: &str| match s {
        "dense" => "D",
        "leidenfrost" => "L",
        "gas" => "G",
        "mixed" => "M",
        _ => "–",
    };
    let words = ["dense", "leidenfrost", "gas"];
    for r in &rows {
        let counts = [num(&r["dense"]), num(&r["leidenfrost"]), num(&r["gas"])];
        let total: f64 = counts.iter().sum();
        let majority = counts.iter().position(|&c| 2.0 * c > total).map_or("mixed", |k| words[k]);
        assert_eq!(r["state"], majority, "F = {}, S = {}", r["layers"], r["strength"]);
        let (m, under) = (num(&r["theory_phi_max"]), num(&r["theory_phi_under"]));
        let theory = if m.is_nan() {
            "unsolved"
        } else if m < 0.5 {
            "gas"
        } else if under <= 0.5 * m {
            "leidenfrost"
        } else {
            "dense"
        };
        assert_eq!(r["theory_state"], theory, "F = {}, S = {}", r["layers"], r["strength"]);
    }
    // The theory against the engine: the counts and the numbers the bullets quote.
    let solved: Vec<&HashMap<String, String>> = rows.iter().filter(|r| r["theory_state"] != "unsolved").collect();
    let agree = solved.iter().filter(|r| r["theory_state"] == r["state"]).count();
    let counts = format!("{agree} of the {} points it solves", solved.len());
    assert!(text.contains(&counts), "the page says {counts}");
    assert!(text.contains(&format!("({} points, –)", rows.len() - solved.len())));
    let at = |f: &str, s: &str| rows.iter().find(|r| r["layers"] == f && r["strength"] == s).unwrap();
    for (f, s) in [("24", "49"), ("12", "25")] {
        let r = at(f, s);
        assert_eq!(r["state"], "leidenfrost");
        for k in ["phi_max", "z_max"] {
            assert!(text.contains(&pm(r, k)), "F = {f}, S = {s}: the page quotes {}", pm(r, k));
        }
        assert!(text.contains(&format!("{:.4}", num(&r["phi_under"]))));
    }
    let r = at("4", "1");
    assert!(text.contains(&format!("theory φ_max {:.4}", num(&r["theory_phi_max"]))));
    assert!(text.contains(&format!("engine {:.4})", num(&r["phi_max"]))));
    let r = at("12", "49");
    assert!(text.contains(&format!(
        "φ_under {:.4} against the theory's {:.4}",
        num(&r["phi_under"]),
        num(&r["theory_phi_under"])
    )));
    let wrong: Vec<&&HashMap<String, String>> = solved.iter().filter(|r| r["theory_state"] != r["state"]).collect();
    let rise: Vec<f64> =
        wrong.iter().filter(|r| r["state"] == "gas").map(|r| num(&r["theory_z_max"]) - num(&r["z_max"])).collect();
    let (lo, hi) = (rise.iter().copied().fold(f64::MAX, f64::min), rise.iter().copied().fold(0.0, f64::max));
    assert!(text.contains(&format!("{lo:.1}–{hi:.1}σ higher")), "the page quotes {lo:.1}–{hi:.1}σ");
    // The grid: one line per F, its cells engine/theory letters in S's order.
    let grid = table_after(&generated, "| F \\ S |");
    let strengths: Vec<String> = {
        let mut s: Vec<String> = rows.iter().map(|r| r["strength"].clone()).collect();
        s.sort_by(|a, b| num(a).total_cmp(&num(b)));
        s.dedup();
        s
    };
    for line in &grid {
        assert!(text.contains(line), "the page quotes {line}");
        let f = line.trim_start_matches("| ").split(' ').next().unwrap();
        let cells: Vec<String> = strengths
            .iter()
            .map(|s| {
                let r = rows.iter().find(|r| r["layers"] == f && &r["strength"] == s).unwrap();
                format!("{}/{}", letter(&r["state"]), letter(&r["theory_state"]))
            })
            .collect();
        assert_eq!(*line, format!("| {f} | {} |", cells.join(" | ")));
    }
    // The boundaries: the first Leidenfrost S and the first gas S after it, bracketed by the S below.
    let bounds = csv("docs/depth/leidenfrost/leidenfrost_boundary.csv");
    let lines = table_after(&generated, "| F | Leidenfrost from");
    assert_eq!(lines.len(), bounds.len());
    for (line, b) in lines.iter().zip(&bounds) {
        assert!(text.contains(line), "the page quotes {line}");
        for (key, state) in [("", "state"), ("theory_", "theory_state")] {
            let at: Vec<&HashMap<String, String>> = rows.iter().filter(|r| r["layers"] == b["layers"]).collect();
            let first = |target: &str, from: usize| (from..at.len()).find(|&k| at[k][state] == target);
            let onset = first("leidenfrost", 0);
            let gas = first("gas", onset.unwrap_or(0));
            for (name, k) in [("leidenfrost", onset), ("gas", gas)] {
                let (lo, hi) = (num(&b[&format!("{key}{name}_low")]), num(&b[&format!("{key}{name}_high")]));
                match k {
                    Some(k) => {
                        assert_eq!(hi, num(&at[k]["strength"]), "F = {} {key}{name}", b["layers"]);
                        assert!(if k == 0 { lo.is_nan() } else { lo == num(&at[k - 1]["strength"]) });
                    }
                    None => assert!(lo.is_nan() && hi.is_nan(), "F = {} {key}{name}", b["layers"]),
                }
            }
        }
    }
}
