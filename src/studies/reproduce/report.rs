//! The reproduction's report (`report.md`) and its plots, each written beside the CSV of its data.

use super::claims::{self, Row, Verdict, criteria, fmt};
use super::{Done, Kind, Plan, Reading};
use crate::studies::width;
use granular::driver::RunError;
use granular::scenarios::WallVelocity;
use granular::stats::Estimate;
use granular::stats::across;
use granular::theory::mapping::{PAPER_NU0, reference_temperature};
use std::fmt::Write as _;
use std::path::Path;

/// The commit the binary was built from (with "+changes" when its tracked files differed from it), stamped by
/// build.rs.
fn commit() -> String {
    env!("GRANULAR_COMMIT").to_string()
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
    let _ = writeln!(s, "## Criteria\n\n{}\n", criteria());
    s.push_str(&tables_section(readings, &tables, plan));
    let _ = writeln!(s, "\n## Findings\n");
    for line in findings(readings, &tables) {
        let _ = writeln!(s, "- {line}");
    }
    let _ = writeln!(s, "\n## Why: the lateral equation of state\n");
    for line in why(readings, &tables, plan) {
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
        super::plots::plots(&out.join(r.reading.name()), out, r)?;
        if r.reading == WallVelocity::default() {
            super::plots::plots(out, out, r)?;
        }
    }
    granular::driver::write(&out.join("report.md"), s.as_bytes())?;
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
            "- **{}**: the bed's temperature T = {} = {:.3} T_ref (T_ref = {t_ref:.3} from the paper's ν° = {PAPER_NU0}), so its own base \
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
        granular::scenarios::VibratedBox {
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
             discs coloured by speed): `{0}/fig1_left.svg`, `{0}/fig1_right.svg`; the bed near the left wall over that \
             time as a movie: `{0}/bed_movie.gif`.",
            r.reading.name(),
            plan.scan.0
        );
    }
    s
}

/// The sign of d ln P/d ln N at Nσ = 1 (the criterion, stated before the data: negative or positive by more than
/// two standard errors, else undecided) under each reading, on the vibrating and the matched thermal base, and
/// what it says about claims 1, 6 and 8.
fn why(readings: &[Reading], tables: &[Vec<Row>], plan: &Plan) -> Vec<String> {
    let sign = |e: Option<Estimate>| match e {
        Some(e) if e.mean + 2.0 * e.stderr < 0.0 => format!("{} (negative: laterally unstable)", fmt(&e)),
        Some(e) if e.mean - 2.0 * e.stderr > 0.0 => format!("{} (positive: laterally stable)", fmt(&e)),
        Some(e) => format!("{} (undecided at 2 standard errors)", fmt(&e)),
        None => "— (too few points)".into(),
    };
    let mut lines = vec![];
    for (r, rows) in readings.iter().zip(tables) {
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
        if let Some(line) = lever_line(r) {
            lines.push(line);
        }
        lines.push(run_length_line(r));
        if let Some(line) = fluctuation_line(r) {
            lines.push(line);
        }
        if let Some(line) = interface_line(r, plan) {
            lines.push(line);
        }
        if let Some(line) = homogeneous_line(r) {
            lines.push(line);
        }
        lines.extend(super::why::lines(r, rows));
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

/// Claim 7: how far and how slowly the reference bed's interface moves. A position that wanders with correlation
/// time τ has a red-noise spectrum, flat below ω ≈ 1/τ; a peak at the paper's ω needs a motion on the scale 2π/ω.
/// The meaning: where the spectrum's highest peak is not significant (the row's p), the Welch power is its
/// Lorentzian background alone, a relaxation with corner ω_c, and the line says so with ω_c beside 1/τ; where it is
/// significant, where it sits against the paper's band.
fn interface_line(r: &Reading, plan: &Plan) -> Option<String> {
    let d = r.case(&Kind::Reference)?;
    let spread = across(claims::interface_positions(d).into_iter().map(|p| p.1));
    let tau = claims::interface_time(d, plan);
    let paper = 4e-4;
    let meaning = match claims::spectrum(d).peak {
        Some(p) if p.p_value >= claims::THRESHOLDS.spectrum_p => format!(
            " The highest peak is not significant (p = {:.2}): the spectrum is its red-noise background, corner \
             ω_c = {:.2e} against 1/τ = {:.2e} from the interface itself, a position that relaxes rather than \
             oscillates; no frequency of its own is there to find.",
            p.p_value,
            p.background.corner,
            1.0 / tau.mean
        ),
        Some(p) => format!(
            " The highest peak is significant (p = {:.1e}) at ω = {:.2e}, {} the paper's band [{:.0e}, {:.0e}].",
            p.p_value,
            p.omega,
            if claims::THRESHOLDS.spectrum_band().contains(&p.omega) { "inside" } else { "outside" },
            claims::THRESHOLDS.spectrum_band().start(),
            claims::THRESHOLDS.spectrum_band().end()
        ),
        None => String::new(),
    };
    Some(format!(
        "**{}**, claim 7, the interface: in the reference bed (W = {:.0}) the dense region's edge moves by ± {}σ \
         (its standard deviation over the run) = {:.1}% of W, and its position decorrelates in τ = {} time units. A \
         position that wanders with correlation time τ has a spectrum flat below ω ≈ 1/τ = {:.2e}; the paper's peak \
         at ω ≈ {paper:.0e} (period {:.2e}) asks for an interface motion over {:.0} τ.{meaning}",
        r.reading.name(),
        d.case.width,
        fmt(&spread),
        100.0 * spread.mean / d.case.width,
        fmt(&tau),
        1.0 / tau.mean,
        std::f64::consts::TAU / paper,
        std::f64::consts::TAU / paper / tau.mean,
    ))
}

/// Claim 12: the uniform bed at ε = 0.2 against the isothermal gas at its own temperature, which separates the
/// profile's form from the parameter mapping's T_ref. Criterion (row 12's tolerance): the form holds when the fitted
/// scale height is within that tolerance of T/g with T the bed's measured temperature.
fn homogeneous_line(r: &Reading) -> Option<String> {
    let t_ref = reference_temperature(1.0, PAPER_NU0);
    let d = r.case(&Kind::Epsilon(0.2))?;
    let h = claims::homogeneous(d, t_ref);
    let t = across(d.replicas.iter().map(|x| x.summary.temperature));
    let ratio = h.scale_height.mean / t.mean;
    let tolerance = claims::THRESHOLDS.homogeneous_tolerance;
    // T(z) over the barometric fit's range, 1 ≤ z ≤ 2 T_ref (numbers beside the criterion, not part of it).
    let fitted: Vec<f64> = (0..h.z.len())
        .filter(|&k| h.z[k] >= 1.0 && h.z[k] <= 2.0 * t_ref && h.temperature.0[k].is_finite())
        .map(|k| h.temperature.0[k])
        .collect();
    let (first, last) = (fitted.first().copied().unwrap_or(f64::NAN), fitted.last().copied().unwrap_or(f64::NAN));
    let range_mean = fitted.iter().sum::<f64>() / fitted.len().max(1) as f64;
    // The vertical kinetic temperature, which sets the dilute scale height: T_yy = 2T − T_xx.
    let vertical =
        across(d.replicas.iter().map(|x| 2.0 * x.summary.temperature - x.report.summary.horizontal_temperature.mean));
    let meaning = if (ratio - 1.0).abs() <= tolerance {
        format!(
            "the profile has the isothermal form at the bed's own temperature, so what fails is the mapping's \
             temperature: its e is chosen to hold the bed at T_ref, and the bed at ε = 0.2 sits at {:.2} T_ref",
            t.mean / t_ref
        )
    } else {
        "the profile is not the isothermal gas at the bed's own temperature either: its form fails, not only the \
         mapping's temperature"
            .to_string()
    };
    Some(format!(
        "**{}**, claim 12: the uniform bed at ε = 0.2 has T = {} = {:.2} T_ref; the isothermal gas at that T has \
         scale height T/g = {:.2}σ against the fitted {}σ (ratio {ratio:.3}, tolerance {:.0}%): {meaning}. Over \
         the fit's range 1 ≤ z ≤ {:.1}σ the local T(z) goes from {first:.2} to {last:.2} (mean over its bins \
         {range_mean:.2}; plot `homogeneous_temperature.svg`), and the bed is anisotropic: its vertical temperature \
         T_yy = 2T − T_xx = {} sets the dilute scale height (fitted h / T_yy = {:.3}); with the excluded area \
         as well, hydrostatic balance with the hard-disc EOS and the measured T(z) holds to |p/W − 1| ≤ {:.3}.",
        r.reading.name(),
        fmt(&t),
        t.mean / t_ref,
        t.mean,
        fmt(&h.scale_height),
        100.0 * tolerance,
        2.0 * t_ref,
        fmt(&vertical),
        h.scale_height.mean / vertical.mean,
        h.balance,
    ))
}

/// Claim 1 against the run length: the ramps' fraction of samples with a dense region, down minus up, at each ε,
/// and the waiting times of a uniform bed. A metastable window is an ε where the ramp from the separated start
/// stays the more separated by more than 3 combined standard errors (the threshold of docs/separation.md's full
/// ramps); the opposite sign beyond 3 (the uniform start the more separated) is no metastability but a down ramp
/// that lags its step, and is said as such.
fn run_length_line(r: &Reading) -> String {
    let name = r.reading.name();
    let (steps, waiting) = &r.lateral.hysteresis;
    let (mut cells, mut window, mut lagging) = (vec![], vec![], vec![]);
    for down in steps.iter().filter(|s| s.direction == "down") {
        let Some(up) = steps.iter().find(|s| s.direction == "up" && s.epsilon == down.epsilon) else { continue };
        let (diff, se) = (down.separated.mean - up.separated.mean, down.separated.stderr.hypot(up.separated.stderr));
        let beyond = |sign: f64| sign * diff > 3.0 * se;
        if beyond(1.0) {
            window.push(format!("{}", down.epsilon));
        } else if beyond(-1.0) {
            lagging.push(format!("{}", down.epsilon));
        }
        cells.push(format!("ε = {}: {diff:+.3} ± {se:.3}", down.epsilon));
    }
    let mut verdict = if window.is_empty() {
        "the ramp from the separated start is nowhere more separated than the one from the uniform start by more \
         than 3 combined standard errors: no metastable window"
            .to_string()
    } else {
        format!(
            "the ramp from the separated start stays the more separated by more than 3 combined standard errors at \
             ε = {}: a metastable window there, so where the bed is found depends on its history and on the run \
             length",
            window.join(", ")
        )
    };
    if !lagging.is_empty() {
        verdict.push_str(&format!(
            "; at ε = {} the ramp from the uniform start is the more separated (beyond 3 standard errors), the \
             opposite of metastability: the bed carried down had not settled within its step",
            lagging.join(", ")
        ));
    }
    let waits: Vec<String> = waiting
        .iter()
        .map(|w| {
            let times: Vec<String> =
                w.times.iter().map(|t| t.map_or(format!("> {}", w.length), |t| format!("{t:.0}"))).collect();
            format!("ε = {}: {}", w.epsilon, times.join(", "))
        })
        .collect();
    format!(
        "**{name}**, claim 1, run length (`{name}/hysteresis/`, ε ramps with the bed carried from step to step): down \
         minus up, fraction of samples with a dense region: {}; {verdict}. Waiting time of a uniform bed for its \
         first dense region: {}.",
        cells.join(", "),
        waits.join("; ")
    )
}

/// Claim 6, what the region detector counts under the thermal base: the low-q structure factor S of the column
/// counts (1 for independent columns; finite for a stable bed, growing with W for coexisting phases) of the thermal
/// cases, beside the separated reference bed's and the uniform ε-scan bed's (the lowest ε) of the same reading.
/// Numbers only: one width cannot tell a soft stable bed from coexistence; the sign of d ln P/d ln N (the line
/// before) does.
fn fluctuation_line(r: &Reading) -> Option<String> {
    let s_low =
        |d: &Done| across(d.replicas.iter().filter_map(|x| x.report.summary.structure_factor_low.map(|s| s.mean)));
    let separated = s_low(r.case(&Kind::Reference)?);
    let uniform_case = r
        .done
        .iter()
        .filter(|d| matches!(d.case.kind, Kind::Epsilon(_)))
        .min_by(|a, b| a.case.epsilon.total_cmp(&b.case.epsilon))?;
    let uniform = s_low(uniform_case);
    let thermal: Vec<(String, Estimate)> = r
        .done
        .iter()
        .filter_map(|d| match d.case.kind {
            Kind::Thermal(f) => Some((format!("T_w = {f} T_ref"), s_low(d))),
            Kind::Matched => Some(("the matched T_w".to_string(), s_low(d))),
            _ => None,
        })
        .collect();
    let flows: Vec<String> = r
        .done
        .iter()
        .filter(|d| matches!(d.case.kind, Kind::Thermal(_) | Kind::Matched | Kind::Reference))
        .filter_map(|d| mean_flow(d).map(|f| format!("{f} in `{}`", d.case.name)))
        .collect();
    let ratios: Vec<f64> = thermal.iter().map(|(_, s)| s.mean / uniform.mean).collect();
    let (lo, hi) = ratios.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let cells: Vec<String> = thermal.iter().map(|(label, s)| format!("{} at {label}", fmt(s))).collect();
    (!cells.is_empty()).then(|| {
        format!(
            "**{}**, claim 6, what the detector counts: the low-q structure factor of the column counts (1 for \
             independent columns) is {} under the thermal base, against {} for the uniform vibrated bed at ε = {} and \
             {} for the separated reference bed: the thermal base's bed carries long-wavelength density fluctuations \
             {lo:.1}–{hi:.1} times the uniform bed's, which a fixed-threshold region detector can count as dense \
             regions. The mean flow (`velocity_field`; a replica rolls by the phase diagram's criterion, χ²/column of \
             the circulation ≥ {}, about 1 without mean flow): {}.",
            r.reading.name(),
            cells.join(", "),
            fmt(&uniform),
            uniform_case.case.epsilon,
            fmt(&separated),
            super::super::phase_diagram::ROLL_CHI2,
            if flows.is_empty() { "not measured in these runs".to_string() } else { flows.join("; ") },
        )
    })
}

/// A case's mean flow over its replicas: the circulation's χ²/column and how many replicas roll.
fn mean_flow(d: &Done) -> Option<String> {
    use granular::observe::flow::FlowSummary;
    let flows: Vec<FlowSummary> = d.replicas.iter().filter_map(|x| x.summary.entry::<FlowSummary>()).collect();
    if flows.is_empty() {
        return None;
    }
    let chi2 = across(flows.iter().map(|f| f.circulation_chi2));
    let rolling = flows.iter().filter(|f| super::super::phase_diagram::rolls(f)).count();
    Some(format!("circulation χ²/column {}, {rolling} of {} replicas roll", fmt(&chi2), flows.len()))
}

/// Claims 1 and 2 against the width threshold at the paper's ε (the criterion is [`crate::studies::width`]'s,
/// stated there before its runs).
/// Claim 2's why: the separated beds of the W scan at ε = 0.75 beside the lever rule of two coexisting phases.
/// Ñ averages to zero over the columns, so phases at the levels Ñ_d and Ñ_g fill the fraction
/// f = −Ñ_g/(Ñ_d − Ñ_g) of the width with the dense one, whatever W; the measured fraction of dense columns and
/// the mean width covered by dense regions per unit W stand beside it (numbers only: no verdict rule).
fn lever_line(r: &Reading) -> Option<String> {
    let mut cases: Vec<&Done> = r
        .done
        .iter()
        .filter(|d| matches!(d.case.kind, Kind::Reference | Kind::Width(_)))
        .filter(|d| claims::separates(d).0 == claims::Decision::Yes)
        .collect();
    cases.sort_by(|a, b| a.case.width.total_cmp(&b.case.width));
    if cases.is_empty() {
        return None;
    }
    let cells: Vec<String> = cases
        .iter()
        .map(|d| {
            let lever = across(d.replicas.iter().map(|x| {
                let s = &x.report.summary;
                match (s.dense_level, s.dilute_level) {
                    (Some(dense), Some(dilute)) => -dilute.mean / (dense.mean - dilute.mean),
                    _ => f64::NAN,
                }
            }));
            let fraction = across(d.replicas.iter().map(|x| x.report.summary.dense_fraction.mean));
            let covered = across(d.replicas.iter().map(|x| {
                let s = &x.report.summary;
                s.regions.mean * s.region_width.map_or(f64::NAN, |w| w.mean) / d.case.width
            }));
            format!(
                "W = {}: two-level bound {}, dense columns {}, dense regions' width × number / W {}",
                d.case.width,
                fmt(&lever),
                fmt(&fraction),
                fmt(&covered)
            )
        })
        .collect();
    Some(format!(
        "**{}**, claim 2 (lever rule): two coexisting phases at fixed levels Ñ_d and Ñ_g fill a fixed fraction of \
         the width with the dense one at any W, so a wider box holds a wider region, not more of them; the fraction \
         is −Ñ_g/(Ñ_d − Ñ_g) if every column sat at one of the two levels, an upper bound, since the interface's \
         columns (neither dense nor dilute) hold part of the excess. What decides claim 2 is whether the measured \
         fraction stays fixed as W grows. Separated beds at ε = 0.75: {}.",
        r.reading.name(),
        cells.join("; ")
    ))
}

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
