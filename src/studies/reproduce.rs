//! `granular reproduce`: the paper's cases (`docs/model.md`), run in parallel, and a report with one row per claim.

use crate::config::Scene;
use crate::driver::{Job, RunError, Summary, run_jobs};
use crate::observe::bed::BoxReport;
use crate::observe::{Estimate, slope};
use crate::output::svg::{Scale, Series, heat_map, heat_map_csv, line_plot, series_csv};
use crate::output::write_atomic;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One run of the vibrated box.
struct Case {
    name: &'static str,
    n_sigma: f64,
    epsilon: f64,
    width: f64,
    base: &'static str,
}

const VIBRATING: &str = "{ type = \"vibrating_base\" }";

fn cases(quick: bool) -> Vec<Case> {
    let second = if quick { 312.0 } else { 1248.0 };
    let mut v = vec![
        Case { name: "above", n_sigma: 1.0, epsilon: 0.75, width: 624.0, base: VIBRATING },
        Case { name: "below", n_sigma: 1.0, epsilon: 0.2, width: 624.0, base: VIBRATING },
        Case { name: "thermal", n_sigma: 1.0, epsilon: 0.75, width: 624.0, base: "{ type = \"thermal_base\" }" },
        Case { name: "stochastic", n_sigma: 1.0, epsilon: 0.75, width: 624.0, base: "{ type = \"stochastic_base\" }" },
        Case { name: "second_width", n_sigma: 1.0, epsilon: 0.75, width: second, base: VIBRATING },
        Case { name: "narrow", n_sigma: 1.0, epsilon: 0.75, width: 52.0, base: VIBRATING },
    ];
    for (name, n) in [("flux_n1", 1.0), ("flux_n2", 2.0), ("flux_n3", 3.0), ("flux_n4", 4.0)] {
        v.push(Case { name, n_sigma: n, epsilon: 0.75, width: 52.0, base: VIBRATING });
    }
    v
}

/// A finished case: its summary and the box observer's report, both read back from the case's folder (so a
/// case finished by an earlier, interrupted launch counts exactly as one finished now).
struct Done {
    case: Case,
    summary: Summary,
    report: BoxReport,
}

impl Done {
    fn report(&self) -> &BoxReport {
        &self.report
    }
    fn temperature(&self) -> f64 {
        self.summary.temperature
    }
}

fn fmt(e: &Estimate) -> String {
    format!("{:.3} ± {:.3}", e.mean, e.stderr)
}

fn fmt_opt(e: &Option<Estimate>) -> String {
    e.as_ref().map_or("—".into(), fmt)
}

/// Run every case and write `out/report.md` with its plots.
pub fn reproduce(out: &Path, quick: bool) -> Result<(), RunError> {
    // Separation nucleates at a random time, up to ~6000 in the runs tried: average only after that.
    let (time, equilibrate, sample) = if quick { (12_000.0, 6000.0, 2.0) } else { (40_000.0, 10_000.0, 4.0) };
    let started = std::time::Instant::now();
    let cases = cases(quick);
    let mut jobs = vec![];
    for (k, case) in cases.iter().enumerate() {
        let text = format!(
            "seed = {}\n[scenario]\ntype = \"vibrated_box\"\nn_sigma = {:?}\nepsilon = {:?}\nwidth = {:?}\nbase = {}\n\
                 [run]\ntime = {time:?}\nequilibrate = {equilibrate:?}\nsample_every = {sample:?}\n",
            100 + k,
            case.n_sigma,
            case.epsilon,
            case.width,
            case.base
        );
        jobs.push(Job {
            label: case.name.into(),
            scene: Scene::parse(&text, case.name, &[])?,
            dir: out.join(case.name),
            scene_path: PathBuf::from(case.name),
            marker: serde_json::json!({ "case": case.name }),
            checkpointing: Default::default(),
        });
    }
    let summaries = run_jobs(&jobs)?;
    let mut done = vec![];
    for ((case, summary), job) in cases.into_iter().zip(summaries).zip(&jobs) {
        let box_summary = summary
            .box_results()
            .ok_or_else(|| RunError::CheckFailed(format!("{}: no box observer in the summary", case.name)))?;
        let report = BoxReport::read(&job.dir, &box_summary).map_err(RunError::CheckFailed)?;
        done.push(Done { case, summary, report });
    }
    let text = report_text(&done, quick, (time, equilibrate), started.elapsed().as_secs_f64());
    plots(out, by(&done, "above").report(), by(&done, "second_width").report(), by(&done, "above"))?;
    write_atomic(&out.join("report.md"), text.as_bytes())
        .map_err(|source| RunError::Write { path: out.join("report.md"), source })?;
    eprintln!("report in {}", out.join("report.md").display());
    Ok(())
}

/// Whether a bed is separated: its order parameter exceeds the uniform-noise level by 5σ and by a factor 2.
fn separated(r: &BoxReport) -> bool {
    let o = r.summary.order_parameter;
    o.mean > 2.0 * r.summary.order_parameter_uniform && o.mean - r.summary.order_parameter_uniform > 5.0 * o.stderr
}

/// Contiguous dense stretches of the time-averaged Ñ(x) (above the region threshold).
fn dense_regions(r: &BoxReport) -> usize {
    let mut count = 0;
    let mut inside = false;
    for &v in &r.scaled_density {
        let now = v > crate::observe::bed::REGION_THRESHOLD;
        if now && !inside {
            count += 1;
        }
        inside = now;
    }
    count
}

fn verdict(ok: bool) -> &'static str {
    if ok { "reproduced" } else { "**not reproduced**" }
}

/// The finished case called `name` (every case in [`cases`] runs).
fn by<'a>(done: &'a [Done], name: &str) -> &'a Done {
    done.iter().find(|d| d.case.name == name).expect("every case ran")
}

fn report_text(all: &[Done], quick: bool, (time, equilibrate): (f64, f64), wall: f64) -> String {
    let (above, below, thermal) = (by(all, "above"), by(all, "below"), by(all, "thermal"));
    let (stochastic, second, narrow) = (by(all, "stochastic"), by(all, "second_width"), by(all, "narrow"));
    let (a, b) = (above.report(), below.report());
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Reproduction: Sunthar & Kumaran, spontaneous phase separation in a vibro-fluidized granular layer\n"
    );
    let _ = writeln!(
        s,
        "Mode: {}; each case runs {time} time units (g = σ = 1) after the bed is built, averages after the first {}; \
         {} cases in {wall:.0} s on this machine. Order parameter: √(c₁² + c₂² + c₃²) of the cosine modes of Ñ(x); \
         for uniformly random columns it is √(6/N) (the `uniform` value). A bed counts as separated when its order \
         parameter is at least twice that and 5 standard errors above it. Collisions use the paper's constant e inside \
         the TC model with t_c = 10⁻⁴ (a collision within t_c of a disc's previous one is elastic), which guards the \
         dense region against inelastic collapse and leaves ordinary collisions untouched.\n",
        if quick { "--quick" } else { "full" },
        equilibrate,
        all.len()
    );
    let _ = writeln!(s, "| # | claim (paper) | measured here | verdict |\n|---|---|---|---|");
    let row = |s: &mut String, n: usize, claim: &str, measured: String, v: &str| {
        let _ = writeln!(s, "| {n} | {claim} | {measured} | {v} |");
    };
    row(
        &mut s,
        1,
        "uniform below ε ≈ 0.3; above, coexisting dense and dilute regions of fixed density",
        format!(
            "ε = 0.2: order {} (uniform {:.3}); ε = 0.75: order {} (uniform {:.3}), dense Ñ {}, dilute Ñ {}",
            fmt(&b.summary.order_parameter),
            b.summary.order_parameter_uniform,
            fmt(&a.summary.order_parameter),
            a.summary.order_parameter_uniform,
            fmt_opt(&a.summary.dense_level),
            fmt_opt(&a.summary.dilute_level)
        ),
        verdict(!separated(b) && separated(a)),
    );
    let (r2, n2) = (second.report(), narrow.report());
    row(
        &mut s,
        2,
        "changing W changes the number of regions, not their length scale; small widths do not separate",
        format!(
            "W = {}: {} dense region(s), order {}; W = {}: {} dense region(s), order {}; W = {}: order {} (uniform {:.3})",
            above.case.width,
            dense_regions(a),
            fmt(&a.summary.order_parameter),
            second.case.width,
            dense_regions(r2),
            fmt(&r2.summary.order_parameter),
            narrow.case.width,
            fmt(&n2.summary.order_parameter),
            n2.summary.order_parameter_uniform
        ),
        verdict(separated(r2) && !separated(n2) && dense_regions(r2) != dense_regions(a)),
    );
    let peak = a.scaled_density.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let low = a.scaled_density.iter().copied().fold(f64::INFINITY, f64::min);
    row(
        &mut s,
        3,
        "scaled column density Ñ(x) = N_x/N − 1 across the width (time average, space–time map)",
        format!("ε = 0.75: Ñ from {low:.2} to {peak:.2}; plots `scaled_density.svg`, `spacetime.svg`"),
        "shown",
    );
    row(
        &mut s,
        4,
        "g(r): dilute region gas-like, dense region liquid-like",
        format!(
            "g at contact: dense {}, dilute {} (y < 4σ); plot `pair_distribution.svg`",
            fmt(&a.summary.g_contact_dense),
            fmt(&a.summary.g_contact_dilute)
        ),
        verdict(
            a.summary.g_contact_dense.mean > 1.5
                && a.summary.g_contact_dense.mean > a.summary.g_contact_dilute.mean + 0.5,
        ),
    );
    let gauss = a.summary.kurtosis_dilute.is_some_and(|k| (k.mean - 3.0).abs() < 0.1 * 3.0);
    let tails = a.summary.kurtosis_dense.is_some_and(|k| k.mean - 3.0 > 3.0 * k.stderr);
    row(
        &mut s,
        5,
        "f(u_x) Gaussian in the dilute region, non-Gaussian tails in the dense region",
        format!(
            "kurtosis (Gaussian 3): dilute {}, dense {}; plot `velocity_distribution.svg`",
            fmt_opt(&a.summary.kurtosis_dilute),
            fmt_opt(&a.summary.kurtosis_dense)
        ),
        verdict(gauss && tails),
    );
    let (t, st) = (thermal.report(), stochastic.report());
    row(
        &mut s,
        6,
        "a thermal base does not separate; a flux-weighted stochastic base does",
        format!(
            "thermal (T_w = T_ref): order {}, T = {:.2}; stochastic: order {}, T = {:.2}; exact: T = {:.2}",
            fmt(&t.summary.order_parameter),
            thermal.temperature(),
            fmt(&st.summary.order_parameter),
            stochastic.temperature(),
            above.temperature()
        ),
        verdict(!separated(t) && separated(st)),
    );
    let f = a.summary.dominant_frequency;
    row(
        &mut s,
        7,
        "temporal FFT of Ñ has one dominant peak at the interface, radian frequency ≈ 4 × 10⁻⁴",
        format!(
            "dominant radian frequency {f:.2e} at x = {:.0} (resolution {:.1e}); plot `spectrum.svg`",
            a.summary.dominant_x,
            a.frequencies.get(1).copied().unwrap_or(f64::NAN)
        ),
        verdict(f > 2e-4 && f < 8e-4),
    );
    let series: Vec<(f64, f64)> = all
        .iter()
        .filter(|d| d.case.name.starts_with("flux_"))
        .filter_map(|d| d.report().summary.side_wall_flux.map(|e| (d.case.n_sigma, e.mean)))
        .collect();
    let (ln_n, ln_f): (Vec<f64>, Vec<f64>) = series.iter().map(|(n, f)| (n.ln(), f.ln())).unzip();
    let exponent = if series.len() >= 2 { slope(&ln_n, &ln_f) } else { f64::NAN };
    row(
        &mut s,
        8,
        "side-wall flux grows faster than √N (dilute theory: √N)",
        format!(
            "W = 52, Nσ = 1…4: flux {} ; F ∝ N^{exponent:.2}",
            series.iter().map(|(n, f)| format!("{f:.2} at Nσ = {n}")).collect::<Vec<_>>().join(", ")
        ),
        verdict(exponent > 0.5),
    );
    let _ = writeln!(
        s,
        "\nBed temperatures (Σ v²/2N, time average): {}. T_ref from the paper's ν° is {:.2}: the exact base drives the \
         bed to about {:.2} T_ref, the flux-weighted gain 4⟨U²⟩ per base collision (docs/model.md) rather than 2⟨U²⟩.",
        all.iter().map(|d| format!("{} {:.2}", d.case.name, d.temperature())).collect::<Vec<_>>().join(", "),
        std::f64::consts::PI / (4.0 * 0.077),
        above.temperature() / (std::f64::consts::PI / (4.0 * 0.077))
    );
    let _ = writeln!(
        s,
        "\nEach case's folder holds summary.json, columns.csv, pair_distribution.csv, velocity_distribution.csv, profiles.csv, spectrum.csv and spacetime.csv; each plot's data is in the CSV of the same name beside it."
    );
    s
}

fn plots(out: &Path, a: &BoxReport, second: &BoxReport, above: &Done) -> Result<(), RunError> {
    let gauss: Vec<f64> = a.u.iter().map(|u| (-0.5 * u * u).exp() / (2.0 * std::f64::consts::PI).sqrt()).collect();
    let rows: Vec<Vec<f64>> = {
        let text = std::fs::read_to_string(out.join(above.case.name).join("spacetime.csv")).unwrap_or_default();
        let all: Vec<Vec<f64>> =
            text.lines().skip(1).map(|l| l.split(',').skip(1).filter_map(|v| v.parse().ok()).collect()).collect();
        let step = all.len().div_ceil(200).max(1);
        all.iter()
            .step_by(step)
            .map(|r| r.chunks(3).map(|c| c.iter().sum::<f64>() / c.len() as f64).collect())
            .collect()
    };
    let t_range = (0.0, above.summary.sim_time);
    let line = |title: &str, xl: &str, yl: &str, series: &[Series], xs: Scale, ys: Scale| {
        (line_plot(title, xl, yl, series, xs, ys), series_csv(xl, yl, series))
    };
    let map = |title: &str, xl: &str, yl: &str, xr: (f64, f64), yr: (f64, f64), rows: &[Vec<f64>]| {
        (heat_map(title, xl, yl, xr, yr, rows), heat_map_csv(xl, yl, xr, yr, rows))
    };
    let files = [
        (
            "scaled_density",
            line(
                "Scaled column density Ñ(x), ε = 0.75",
                "x / W",
                "Ñ",
                &[
                    Series {
                        name: &format!("W = {}", a.x.len() as f64 * a.bin),
                        x: &a.x.iter().map(|x| x / (a.x.len() as f64 * a.bin)).collect::<Vec<_>>(),
                        y: &a.scaled_density,
                    },
                    Series {
                        name: &format!("W = {}", second.x.len() as f64 * second.bin),
                        x: &second.x.iter().map(|x| x / (second.x.len() as f64 * second.bin)).collect::<Vec<_>>(),
                        y: &second.scaled_density,
                    },
                ],
                Scale::Linear,
                Scale::Linear,
            ),
        ),
        (
            "pair_distribution",
            line(
                "g(r) within 4σ of the base",
                "r / σ",
                "g(r)",
                &[Series { name: "dense", x: &a.r, y: &a.g_dense }, Series { name: "dilute", x: &a.r, y: &a.g_dilute }],
                Scale::Linear,
                Scale::Linear,
            ),
        ),
        (
            "velocity_distribution",
            line(
                "f(u), u = u_x / √⟨u_x²⟩",
                "u",
                "f(u)",
                &[
                    Series { name: "dense", x: &a.u, y: &a.f_dense },
                    Series { name: "dilute", x: &a.u, y: &a.f_dilute },
                    Series { name: "Gaussian", x: &a.u, y: &gauss },
                ],
                Scale::Linear,
                Scale::Log,
            ),
        ),
        (
            "spectrum",
            line(
                "Power of Ñ(x, t) in time, summed over x",
                "radian frequency",
                "power",
                &[Series { name: "power", x: &a.frequencies, y: &a.power }],
                Scale::Log,
                Scale::Log,
            ),
        ),
        (
            "spacetime",
            map(
                "Ñ(x, t), ε = 0.75 (red dense, blue dilute)",
                "x",
                "t",
                (0.0, a.x.len() as f64 * a.bin),
                t_range,
                &rows,
            ),
        ),
    ];
    // Every plot is written with its data beside it.
    for (name, (svg, csv)) in files {
        for (path, text) in [(out.join(format!("{name}.svg")), svg), (out.join(format!("{name}.csv")), csv)] {
            write_atomic(&path, text.as_bytes()).map_err(|source| RunError::Write { path, source })?;
        }
    }
    Ok(())
}
