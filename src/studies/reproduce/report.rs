//! The reproduction's report (`report.md`) and its plots, each written beside the CSV of its data.

use super::claims::{self, CRITERIA, Row, Verdict, fmt};
use super::{Done, Kind, Plan, Reading};
use crate::driver::RunError;
use crate::output::svg::{Scale, Series, heat_map, heat_map_csv, line_plot, power_map, series_csv};
use crate::output::write_atomic;
use crate::scenarios::WallVelocity;
use crate::stats::Estimate;
use crate::stats::across;
use crate::studies::width;
use crate::theory::mapping::{PAPER_NU0, PAPER_WIDTH, reference_temperature};
use std::fmt::Write as _;
use std::path::Path;

fn save(path: &Path, text: &str) -> Result<(), RunError> {
    write_atomic(path, text.as_bytes()).map_err(|source| RunError::Write { path: path.to_path_buf(), source })
}

/// The commit the binary runs from, if the working folder is a git checkout (with "+changes" when it differs).
fn commit() -> String {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    match git(&["rev-parse", "--short=12", "HEAD"]) {
        Some(c) => {
            let dirty = git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
            format!("{c}{}", if dirty { "+changes" } else { "" })
        }
        None => "unknown (not a git checkout)".into(),
    }
}

fn reading_title(r: WallVelocity) -> &'static str {
    match r {
        WallVelocity::Amplitude => "amplitude reading (aω = U₀; the default)",
        WallVelocity::Rms => "rms reading (⟨U²⟩ = U₀², aω = √2 U₀)",
        WallVelocity::RmsCorrectedE => "rms drive with e re-derived for T = T_ref",
    }
}

/// Write `report.md` and every plot.
pub fn write(out: &Path, plan: &Plan, readings: &[Reading], corrected: &Done, wall: f64) -> Result<(), RunError> {
    let t_ref = reference_temperature(1.0, PAPER_NU0);
    let tables: Vec<Vec<Row>> = readings.iter().map(|r| claims::rows(r, plan)).collect();
    let runs: usize =
        readings.iter().flat_map(|r| &r.done).map(|d| d.replicas.len()).sum::<usize>() + corrected.replicas.len();
    let mut s = header(plan, runs, wall);
    s.push_str(&readings_section(readings, corrected, plan, t_ref));
    let _ = writeln!(s, "## Criteria\n\n{CRITERIA}\n");
    s.push_str(&tables_section(readings, &tables, plan));
    let _ = writeln!(s, "\n## Findings\n");
    for line in findings(readings, &tables) {
        let _ = writeln!(s, "- {line}");
    }
    let _ = writeln!(s, "\n## Why: the lateral equation of state\n");
    for line in why(readings) {
        let _ = writeln!(s, "- {line}");
    }
    let _ = writeln!(
        s,
        "\nEach replica's folder (`<reading>/<case>/r<k>/`) holds summary.json, samples.csv, series.csv (per sample: order \
         parameter, dense regions, their width, levels, interface, first mode, ⟨v_x²⟩), columns.csv, flux.csv, \
         pair_distribution.csv, velocity_distribution.csv, profiles.csv, spectrum.csv, welch.csv, welch_map.csv and spacetime.csv. \
         The default reading's plots are also in this folder."
    );
    for r in readings {
        plots(&out.join(r.reading.name()), out, r)?;
        if r.reading == WallVelocity::default() {
            plots(out, out, r)?;
        }
    }
    save(&out.join("report.md"), &s)?;
    eprintln!("report in {}", out.join("report.md").display());
    Ok(())
}

/// The report's title and its paragraph on the mode, commit, replicas and run lengths.
fn header(plan: &Plan, runs: usize, wall: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Reproduction: Sunthar & Kumaran, spontaneous phase separation in a vibro-fluidized granular layer\n"
    );
    let _ = writeln!(
        s,
        "Mode: {}; commit {}; {} replicas per case, {runs} vibrated-bed runs in {wall:.0} s on this machine. The reference bed \
         (Nσ = 1, ε = 0.75, W = 624) runs {} time units and averages after {}; every other case runs {} and averages after {}; \
         samples every {} (g = σ = m = 1). Collisions use the paper's constant e inside the TC model with t_c = 10⁻⁴ (a \
         collision within t_c of a disc's previous one is elastic), which guards dense regions against inelastic collapse.\n",
        if plan.quick { "--quick (fewer replicas, short runs: for CI, not for verdicts)" } else { "full" },
        commit(),
        plan.replicas,
        plan.long.0,
        plan.long.1,
        plan.scan.0,
        plan.scan.1,
        plan.sample_every,
    );
    s
}

/// Each reading's bed temperature against T_ref, and the rms drive with the re-derived e.
fn readings_section(readings: &[Reading], corrected: &Done, plan: &Plan, t_ref: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## The two readings of U₀\n");
    for r in readings {
        let reference = r.case(&Kind::Reference).expect("ran");
        let t = across(reference.replicas.iter().map(|x| x.summary.temperature));
        let _ = writeln!(
            s,
            "- **{}**: the bed's temperature T = {} = {:.3} T_ref (T_ref = {t_ref:.3} from the paper's ν° = 0.077), so its own base \
             area fraction πNg/(4T) is {:.3} and its own ε = U₀²/T is {:.3}.",
            reading_title(r.reading),
            fmt(&t),
            t.mean / t_ref,
            std::f64::consts::PI / (4.0 * t.mean),
            0.75 * t_ref / t.mean
        );
    }
    let ct = across(corrected.replicas.iter().map(|x| x.summary.temperature));
    let (cd, ck, cn) = claims::separates(corrected);
    let amplitude_same = readings
        .iter()
        .find(|r| r.reading == WallVelocity::Amplitude)
        .and_then(|r| r.case(&Kind::Epsilon(super::CORRECTED_EPSILON)))
        .map_or(String::new(), |d| {
            let t = across(d.replicas.iter().map(|x| x.summary.temperature));
            format!(
                " (the amplitude reading at the same ε: T = {} = {:.3} T_ref, {})",
                fmt(&t),
                t.mean / t_ref,
                claims::decision_text(d)
            )
        });
    let _ = writeln!(
        s,
        "- **{}**, run at ε = {} only (at ε = 0.75 no e ≥ 0 doubles the loss enough), {} time units: e = {:.4}, T = {} = {:.3} T_ref, \
         order parameter {}; {ck} of {cn} replicas separate ({:?}){amplitude_same}.\n",
        reading_title(WallVelocity::RmsCorrectedE),
        super::CORRECTED_EPSILON,
        plan.scan.0,
        crate::scenarios::VibratedBox {
            wall_velocity: WallVelocity::RmsCorrectedE,
            epsilon: super::CORRECTED_EPSILON,
            ..Default::default()
        }
        .derive()
        .map_or(f64::NAN, |d| d.restitution),
        fmt(&ct),
        ct.mean / t_ref,
        fmt(&across(corrected.replicas.iter().map(|x| x.report.summary.order_parameter.mean))),
        cd
    );
    s
}

/// The verdicts side by side, then each reading's table of what was measured.
fn tables_section(readings: &[Reading], tables: &[Vec<Row>], plan: &Plan) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Verdicts, side by side\n");
    let _ = write!(s, "| # | claim (paper) |");
    for r in readings {
        let _ = write!(s, " {} |", r.reading.name());
    }
    let _ = writeln!(s, "\n|---|---|{}", "---|".repeat(readings.len()));
    for (k, row) in tables[0].iter().enumerate() {
        let _ = write!(s, "| {} | {} |", row.number, row.claim);
        for t in tables {
            let _ = write!(s, " {} |", t[k].verdict.text());
        }
        s.push('\n');
    }
    for (r, rows) in readings.iter().zip(tables) {
        let _ = writeln!(s, "\n## {}: what was measured\n", reading_title(r.reading));
        let _ = writeln!(s, "| # | claim (paper) | measured here | verdict |\n|---|---|---|---|");
        for row in rows {
            let _ = writeln!(s, "| {} | {} | {} | {} |", row.number, row.claim, row.measured, row.verdict.text());
        }
        let _ = writeln!(
            s,
            "\nPlots and their data: `{0}/`; the paper's Fig. 1 (the bed near each side wall after {1} time units, \
             discs coloured by speed): `{0}/fig1_left.svg`, `{0}/fig1_right.svg`.",
            r.reading.name(),
            plan.scan.0
        );
    }
    s
}

/// The sign of d ln P/d ln N at Nσ = 1 (the criterion, stated before the data: negative or positive by more than
/// two standard errors, else undecided) under each reading, on the vibrating and the matched thermal base, and
/// what it says about claims 1, 6 and 8.
fn why(readings: &[Reading]) -> Vec<String> {
    let sign = |e: Option<Estimate>| match e {
        Some(e) if e.mean + 2.0 * e.stderr < 0.0 => format!("{} (negative: laterally unstable)", fmt(&e)),
        Some(e) if e.mean - 2.0 * e.stderr > 0.0 => format!("{} (positive: laterally stable)", fmt(&e)),
        Some(e) => format!("{} (undecided at 2 standard errors)", fmt(&e)),
        None => "— (too few points)".into(),
    };
    let mut lines = vec![];
    for r in readings {
        let name = r.reading.name();
        lines.push(format!(
            "**{name}**: the integrated lateral pressure P (side walls' x-impulse per unit time, W = 52, `{name}/lateral_eos/`) \
             at the paper's e and drive has d ln P/d ln N = {} at Nσ = 1. Claim 1: a uniform bed whose P falls with N \
             separates (the van der Waals-like mechanism), so where the uniform bed still holds, the width or the \
             run length keeps it (see the spinodal, `granular lateral-eos --spinodal`). Claim 8: coexisting columns \
             balance P, not the particle flux N√(T/2π) the paper's argument uses.",
            sign(r.lateral.vibrating.slope)
        ));
        lines.push(width_line(r));
        if let Some((t_w, thermal)) = &r.lateral.thermal {
            let meaning = match thermal.slope {
                Some(e) if e.mean + 2.0 * e.stderr < 0.0 => {
                    "its P falls with N as the vibrating base's does, so it separates for the same mechanical reason: \
                     the claim that a thermal base does not separate fails at the bed's own temperature"
                }
                Some(e) if e.mean - 2.0 * e.stderr > 0.0 => {
                    "its P rises with N, so the uniform bed is mechanically stable and what the region detector counts \
                     under this base is a fluctuation, not a coexisting phase"
                }
                _ => "the slope cannot decide",
            };
            lines.push(format!(
                "**{name}**, claim 6: the thermal base at the matched T_w = {t_w:.3} (`{name}/lateral_eos_thermal/`) has \
                 d ln P/d ln N = {} at Nσ = 1: {meaning}.",
                sign(thermal.slope)
            ));
        }
    }
    lines
}

/// Claims 1 and 2 against the width threshold at the paper's ε (the criterion is [`crate::studies::width`]'s,
/// stated there before its runs).
fn width_line(r: &Reading) -> String {
    let name = r.reading.name();
    let w = &r.lateral.width;
    let cells: Vec<String> = w
        .points
        .iter()
        .map(|p| {
            let base = w.baseline.iter().find(|b| b.width == p.width);
            format!(
                "{} at W = {} ({}{})",
                fmt(&p.dense_fraction),
                p.width,
                base.map_or("—".into(), |b| format!(
                    "{} on the uniform bed at ε = {}",
                    fmt(&b.dense_fraction),
                    b.epsilon
                )),
                if p.correlation_length.mean.is_finite() && !base.is_some_and(|b| p.separates(b)) {
                    format!("; ξ = {}σ", fmt(&p.correlation_length))
                } else {
                    String::new()
                }
            )
        })
        .collect();
    let verdict = match w.threshold.first().and_then(|t| t.1) {
        Some(wc) if wc > w.points[0].width => format!(
            "the bed separates from W_c = {wc} on and narrower boxes stay uniform: the finite width suppresses the \
             instability, so a transition measured at one width depends on that width (claim 1), \
             and a box too narrow for the instability shows no region at all (claim 2)"
        ),
        Some(wc) => format!("every width from W = {wc} separates: the width does not suppress the instability here"),
        None => "no width of the plan meets the criterion".into(),
    };
    format!(
        "**{name}**, width (`{name}/width_threshold/`, criterion: dense fraction of columns ≥ {} and {} combined \
         standard errors above the uniform bed's): at the paper's ε the dense fraction is {}; {verdict}.",
        width::DENSE_FRACTION,
        width::ABOVE_BASELINE,
        cells.join(", ")
    )
}

/// Plain statements of what reproduces under which reading.
fn findings(readings: &[Reading], tables: &[Vec<Row>]) -> Vec<String> {
    let mut lines = vec![];
    let names: Vec<&str> = readings.iter().map(|r| r.reading.name()).collect();
    let mut groups: Vec<(String, Vec<String>)> = vec![];
    for (k, row) in tables[0].iter().enumerate() {
        if row.verdict == Verdict::Shown {
            continue;
        }
        let yes: Vec<&str> =
            tables.iter().zip(&names).filter(|(t, _)| t[k].verdict == Verdict::Reproduced).map(|(_, n)| *n).collect();
        let undecided: Vec<&str> =
            tables.iter().zip(&names).filter(|(t, _)| t[k].verdict == Verdict::Undecided).map(|(_, n)| *n).collect();
        let key = if !undecided.is_empty() {
            format!("undecided under {}", undecided.join(" and "))
        } else if yes.len() == readings.len() {
            "reproduced under both readings".into()
        } else if yes.is_empty() {
            "not reproduced under either reading".into()
        } else {
            format!("reproduced under the {} reading only", yes.join(" and "))
        };
        let item = format!("{} ({})", row.number, row.claim);
        match groups.iter_mut().find(|g| g.0 == key) {
            Some(g) => g.1.push(item),
            None => groups.push((key, vec![item])),
        }
    }
    for (key, items) in groups {
        lines.push(format!("**{}**: {}.", capitalise(&key), items.join("; ")));
    }
    for (r, t) in readings.iter().zip(tables) {
        let row = |n: usize| t.iter().find(|x| x.number == n).map_or(String::new(), |x| x.measured.clone());
        lines.push(format!(
            "Under the {} reading, the transition: {}",
            r.reading.name(),
            row(1).rsplit("; ").next().unwrap_or_default()
        ));
    }
    lines
}

fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    c.next().map_or(String::new(), |f| f.to_uppercase().collect::<String>() + c.as_str())
}

/// Replicas' curves mirrored so that the denser side is on the left (c₁ > 0), then mean ± standard error.
fn mirrored(d: &Done, curve: impl Fn(&super::Replica) -> Vec<f64>) -> (Vec<f64>, Vec<f64>) {
    let modes = claims::first_modes(d);
    let curves: Vec<Vec<f64>> = d
        .replicas
        .iter()
        .zip(modes)
        .map(|(r, c1)| {
            let mut v = curve(r);
            if c1 < 0.0 {
                v.reverse();
            }
            v
        })
        .collect();
    let n = curves.first().map_or(0, Vec::len);
    (0..n).map(|k| across(curves.iter().map(|c| c[k]))).map(|e: Estimate| (e.mean, e.stderr)).unzip()
}

fn per_bin(d: &Done, curve: impl Fn(&super::Replica) -> &Vec<f64>) -> (Vec<f64>, Vec<f64>) {
    let n = curve(&d.replicas[0]).len();
    (0..n)
        .map(|k| across(d.replicas.iter().map(|r| curve(r).get(k).copied().unwrap_or(f64::NAN))))
        .map(|e| (e.mean, e.stderr))
        .unzip()
}

/// One plot: its file stem, the SVG and the CSV of its series.
type Plot = (&'static str, String, String);

/// A line plot and its CSV.
fn line_file(name: &'static str, title: &str, xl: &str, yl: &str, series: &[Series], xs: Scale, ys: Scale) -> Plot {
    (name, line_plot(title, xl, yl, series, xs, ys), series_csv(xl, yl, series))
}

fn plots(dir: &Path, out: &Path, r: &Reading) -> Result<(), RunError> {
    std::fs::create_dir_all(dir).map_err(|source| RunError::Write { path: dir.to_path_buf(), source })?;
    let reference = r.case(&Kind::Reference).expect("ran");
    let mut files = profile_plots(r, reference);
    files.extend(homogeneous_plots(r));
    files.extend(distribution_plots(r, reference));
    files.extend(spectrum_and_flux_plots(r, reference));
    files.extend(width_plots(r, reference));
    files.extend(maps(out, r, reference)?);
    for (name, svg, csv) in files {
        save(&dir.join(format!("{name}.svg")), &svg)?;
        save(&dir.join(format!("{name}.csv")), &csv)?;
    }
    Ok(())
}

/// Ñ(x) at two widths (the paper's Fig. 2), and the order parameter and separated fraction against ε.
fn profile_plots(r: &Reading, reference: &Done) -> Vec<Plot> {
    let mut files = vec![];
    // Ñ(x) for W = 624 and the widest other width, against x/W (the paper's Fig. 2).
    let widths = claims::width_scan(r);
    let other = widths.iter().rev().find(|(w, _)| *w != PAPER_WIDTH).map(|w| w.1);
    let profile = |d: &Done| {
        let (m, e) = mirrored(d, |x| x.report.scaled_density.clone());
        let x: Vec<f64> = d.replicas[0].report.x.iter().map(|x| x / d.case.width).collect();
        (x, m, e)
    };
    let (x0, m0, e0) = profile(reference);
    let second = other.map(profile);
    let n0 = format!("W = {}", reference.case.width);
    let n1 = other.map_or(String::new(), |d| format!("W = {}", d.case.width));
    let mut series = vec![Series::with_err(&n0, &x0, &m0, &e0)];
    if let Some((x, m, e)) = &second {
        series.push(Series::with_err(&n1, x, m, e));
    }
    files.push(line_file(
        "scaled_density",
        "Ñ(x), ε = 0.75 (replicas mirrored: denser side left; band ±1 s.e.)",
        "x / W",
        "Ñ",
        &series,
        Scale::Linear,
        Scale::Linear,
    ));
    // Order parameter and separated fraction against ε.
    let scan = claims::epsilon_scan(r);
    let eps: Vec<f64> = scan.iter().map(|s| s.0).collect();
    let est = |f: &dyn Fn(&super::Replica) -> f64| -> (Vec<f64>, Vec<f64>) {
        scan.iter().map(|(_, d)| across(d.replicas.iter().map(f))).map(|e| (e.mean, e.stderr)).unzip()
    };
    let (om, oe) = est(&|x| x.report.summary.order_parameter.mean);
    let (fm, fe) = est(&|x| x.report.summary.separated_fraction.mean);
    files.push(line_file(
        "order_vs_epsilon",
        "Order parameter and separated fraction against ε (W = 624)",
        "ε",
        "value",
        &[
            Series::with_err("order parameter", &eps, &om, &oe),
            Series::with_err("fraction of samples with a dense region", &eps, &fm, &fe),
        ],
        Scale::Linear,
        Scale::Linear,
    ));
    files
}

/// The uniform bed (ε = 0.2) against the dilute and hydrostatic profiles (row 12).
fn homogeneous_plots(r: &Reading) -> Vec<Plot> {
    let mut files = vec![];
    // The uniform bed against kinetic theory (row 12).
    if let Some(d) = r.case(&Kind::Epsilon(0.2)) {
        let t_ref = reference_temperature(1.0, PAPER_NU0);
        let h = claims::homogeneous(d, t_ref);
        let top = h.z.iter().position(|&z| z > 4.0 * t_ref).unwrap_or(h.z.len());
        let z = &h.z[..top];
        files.push(line_file(
            "homogeneous_profile",
            "Uniform bed (ε = 0.2): area fraction against height",
            "z / σ",
            "area fraction ν",
            &[
                Series::with_err("measured", z, &h.nu.0[..top], &h.nu.1[..top]),
                Series::new("dilute: ν° exp(−gz/T_ref)", z, &h.dilute[..top]),
                Series::new("hydrostatic: n T(z) Z(φ) = weight above", z, &h.hydrostatic[..top]),
            ],
            Scale::Linear,
            Scale::Log,
        ));
        files.push(line_file(
            "homogeneous_temperature",
            "Uniform bed (ε = 0.2): temperature against height",
            "z / σ",
            "T / T_ref",
            &[Series::with_err(
                "measured",
                z,
                &h.temperature.0[..top].iter().map(|t| t / t_ref).collect::<Vec<_>>(),
                &h.temperature.1[..top].iter().map(|t| t / t_ref).collect::<Vec<_>>(),
            )],
            Scale::Linear,
            Scale::Linear,
        ));
    }
    files
}

/// g(r) and f(u) of the dense and dilute regions, with the elastic boxes at their area fractions.
fn distribution_plots(r: &Reading, reference: &Done) -> Vec<Plot> {
    let mut files = vec![];
    // g(r).
    let rr = reference.replicas[0].report.r.clone();
    let (gd, ed) = per_bin(reference, |x| &x.report.g_dense);
    let (gl, el) = per_bin(reference, |x| &x.report.g_dilute);
    let mut gs = vec![Series::with_err("dense", &rr, &gd, &ed), Series::with_err("dilute", &rr, &gl, &el)];
    let labels: Vec<String> = r
        .equilibrium
        .iter()
        .zip(["dense", "dilute"])
        .map(|(e, n)| e.as_ref().map_or(String::new(), |e| format!("elastic, φ = {:.3} ({n})", e.area_fraction)))
        .collect();
    for (e, label) in r.equilibrium.iter().zip(&labels) {
        if let Some(e) = e {
            gs.push(Series::with_err(label, &e.r, &e.g, &e.stderr));
        }
    }
    files.push(line_file(
        "pair_distribution",
        "g(r) within 4σ of the base, 0.05σ bins",
        "r / σ",
        "g(r)",
        &gs,
        Scale::Linear,
        Scale::Linear,
    ));
    // f(u).
    let u = reference.replicas[0].report.u.clone();
    let (fd, fde) = per_bin(reference, |x| &x.report.f_dense);
    let (fl, fle) = per_bin(reference, |x| &x.report.f_dilute);
    let gauss: Vec<f64> = u.iter().map(|u| (-0.5 * u * u).exp() / std::f64::consts::TAU.sqrt()).collect();
    files.push(line_file(
        "velocity_distribution",
        "f(u), u = u_x / √⟨u_x²⟩",
        "u",
        "f(u)",
        &[
            Series::with_err("dense", &u, &fd, &fde),
            Series::with_err("dilute", &u, &fl, &fle),
            Series::new("Gaussian", &u, &gauss),
        ],
        Scale::Linear,
        Scale::Log,
    ));
    files
}

/// The Welch spectrum with its fitted background, and the side-wall flux against Nσ.
fn spectrum_and_flux_plots(r: &Reading, reference: &Done) -> Vec<Plot> {
    let mut files = vec![];
    // The Welch spectrum with its fitted background.
    let spec = claims::spectrum(reference);
    let k0 = 1.min(spec.omega.len());
    let (w, p, pe) = (&spec.omega[k0..], &spec.power[k0..], &spec.stderr[k0..]);
    let background: Vec<f64> =
        spec.peak.map_or(vec![f64::NAN; w.len()], |pk| w.iter().map(|&x| pk.background.at(x)).collect());
    files.push(line_file(
        "spectrum",
        "Welch spectrum of Ñ(x, t) summed over x (band ±1 s.e. over replicas)",
        "radian frequency",
        "power",
        &[Series::with_err("power", w, p, pe), Series::new("fitted red-noise background", w, &background)],
        Scale::Log,
        Scale::Log,
    ));
    // The flux series.
    let fs = claims::flux_series(r);
    let ns: Vec<f64> = fs.iter().map(|f| f.0).collect();
    let est_f = |f: &dyn Fn(f64, &super::Replica) -> f64| -> (Vec<f64>, Vec<f64>) {
        fs.iter().map(|(n, d)| across(d.replicas.iter().map(|x| f(*n, x)))).map(|e| (e.mean, e.stderr)).unzip()
    };
    let (fm, fe) = est_f(&|_, x| x.report.summary.side_wall_flux.map_or(f64::NAN, |e| e.mean));
    let (dm, de) = est_f(&|n, x| n * (x.report.summary.horizontal_temperature.mean / std::f64::consts::TAU).sqrt());
    let (em, ee) = est_f(&|_, x| claims::eos_flux(x));
    files.push(line_file(
        "flux",
        "Side-wall collision rate against Nσ (W = 52, fixed e and drive)",
        "Nσ",
        "collisions per unit time",
        &[
            Series::with_err("measured", &ns, &fm, &fe),
            Series::with_err("dilute theory N√(T_x/2π)", &ns, &dm, &de),
            Series::with_err("hydrostatic + hard-disc EOS", &ns, &em, &ee),
        ],
        Scale::Log,
        Scale::Log,
    ));
    files
}

/// Regions per sample and their width against W, the region count over time, and the interface over time.
fn width_plots(r: &Reading, reference: &Done) -> Vec<Plot> {
    let widths = claims::width_scan(r);
    let mut files = vec![];
    // Regions per sample against W.
    let ws: Vec<f64> = widths.iter().map(|w| w.0).collect();
    let (rm, re): (Vec<f64>, Vec<f64>) = widths
        .iter()
        .map(|(_, d)| across(d.replicas.iter().map(|x| x.report.summary.regions.mean)))
        .map(|e| (e.mean, e.stderr))
        .unzip();
    let (wm, we): (Vec<f64>, Vec<f64>) = widths
        .iter()
        .map(|(_, d)| {
            across(d.replicas.iter().map(|x| x.report.summary.region_width.map_or(f64::NAN, |e| e.mean / 100.0)))
        })
        .map(|e| (e.mean, e.stderr))
        .unzip();
    files.push(line_file(
        "regions_vs_width",
        "Dense regions per sample and their mean width against W (ε = 0.75)",
        "W",
        "value",
        &[
            Series::with_err("regions per sample", &ws, &rm, &re),
            Series::with_err("mean region width / 100σ", &ws, &wm, &we),
        ],
        Scale::Log,
        Scale::Linear,
    ));
    // Dense regions per sample over time, first replica of W = 624 and of the widest box.
    let over_time =
        |d: &Done| -> (Vec<f64>, Vec<f64>) { d.replicas[0].report.series.iter().map(|x| (x[0], x[2])).unzip() };
    let (t0, c0) = over_time(reference);
    let widest = widths.last().map(|w| w.1).filter(|d| d.case.width != PAPER_WIDTH);
    let (t1, c1) = widest.map_or((vec![], vec![]), over_time);
    let widest_name = widest.map_or(String::new(), |d| format!("W = {}", d.case.width));
    let mut counts = vec![Series::new("W = 624", &t0, &c0)];
    if widest.is_some() {
        counts.push(Series::new(&widest_name, &t1, &c1));
    }
    files.push(line_file(
        "regions_over_time",
        "Dense regions per sample, first replica (ε = 0.75)",
        "t",
        "dense regions",
        &counts,
        Scale::Linear,
        Scale::Linear,
    ));
    // The interface of the first replica over time.
    let first = &reference.replicas[0].report;
    let t: Vec<f64> = first.series.iter().map(|x| x[0]).collect();
    let xi: Vec<f64> = first.series.iter().map(|x| x[6]).collect();
    files.push(line_file(
        "interface",
        "Interface position, first replica (ε = 0.75, W = 624)",
        "t",
        "x",
        &[Series::new("interface", &t, &xi)],
        Scale::Linear,
        Scale::Linear,
    ));
    files
}

/// Heat maps: Ñ(x, t) of the first replica, and the Welch power over (x, ω) mirrored and averaged.
fn maps(out: &Path, r: &Reading, reference: &Done) -> Result<Vec<Plot>, RunError> {
    let first = &reference.replicas[0].report;
    let mut files = vec![];
    let rows: Vec<Vec<f64>> = {
        let path = out.join(r.reading.name()).join(&reference.case.name).join("r0").join("spacetime.csv");
        let text = std::fs::read_to_string(&path).map_err(|source| RunError::Write { path: path.clone(), source })?;
        let all: Vec<Vec<f64>> =
            text.lines().skip(1).map(|l| l.split(',').skip(1).filter_map(|v| v.parse().ok()).collect()).collect();
        let step = all.len().div_ceil(200).max(1);
        all.iter()
            .step_by(step)
            .map(|r| r.chunks(3).map(|c| c.iter().sum::<f64>() / c.len() as f64).collect())
            .collect()
    };
    let width = reference.case.width;
    let t_range = (0.0, reference.replicas[0].summary.sim_time);
    let map_title = "Ñ(x, t), ε = 0.75, first replica (red dense, blue dilute)";
    files.push((
        "spacetime",
        heat_map(map_title, "x", "t", (0.0, width), t_range, &rows, "Ñ(x, t)"),
        heat_map_csv("x", "t", (0.0, width), t_range, &rows),
    ));
    let bins = first.welch_map.len().min(64);
    let wmap: Vec<Vec<f64>> = (1..bins)
        .map(|k| {
            let (m, _) = mirrored(reference, |x| x.report.welch_map.get(k).cloned().unwrap_or_default());
            m
        })
        .collect();
    let top = first.welch_omega.get(bins.saturating_sub(1)).copied().unwrap_or(1.0);
    let bottom = first.welch_omega.get(1).copied().unwrap_or(0.0);
    files.push((
        "welch_map",
        power_map(
            "Welch power of Ñ over (x, ω), replicas mirrored (the paper's Fig. 5)",
            "x",
            "radian frequency",
            (0.0, width),
            (bottom, top),
            &wmap,
        ),
        heat_map_csv("x", "radian frequency", (0.0, width), (bottom, top), &wmap),
    ));
    Ok(files)
}
