//! One function per claim: its measurement over replicas, the numbers the report prints, and its verdict by
//! the criterion stated in [`super::criteria`], with the thresholds of [`super::THRESHOLDS`] (`T` here).

use super::THRESHOLDS as T;
use super::*;

/// Every row of one reading's table.
pub fn rows(r: &Reading, plan: &Plan) -> Vec<Row> {
    let reference = r.case(&Kind::Reference).expect("the reference case ran");
    let mut rows = vec![
        claim_1(r, reference),
        claim_2(r, reference),
        claim_3(reference),
        claim_4(r, reference),
        claim_5(reference),
        claim_6(r, reference),
        claim_7(reference, plan),
        claim_8(r),
        claim_9(reference),
        claim_10(reference),
        claim_11(r),
    ];
    rows.extend(claim_12(r));
    rows
}

/// Claim 1: the transition.
fn claim_1(r: &Reading, reference: &Done) -> Row {
    let scan = epsilon_scan(r);
    let located = transition(r);
    let lowest = scan.first().map(|s| separates(s.1).0);
    let ok1 = lowest == Some(Decision::No)
        && separates(reference).0 == Decision::Yes
        && located.is_some_and(|(m, _, _)| (T.transition_band[0]..=T.transition_band[1]).contains(&m));
    Row {
        number: 1,
        claim: "uniform below ε ≈ 0.3; above, coexisting dense and dilute regions",
        measured: format!(
            "{}; separated fraction crosses ½ at ε = {}",
            scan.iter()
                .map(|(e, d)| format!("ε = {e}: {}, order {}", decision_text(d), fmt(&order(d))))
                .collect::<Vec<_>>()
                .join("; "),
            located.map_or("— (no crossing)".into(), |(m, lo, hi)| format!("{m:.3} ({lo:.3}–{hi:.3})"))
        ),
        verdict: Verdict::of(ok1),
    }
}

/// Claim 2: widths.
fn claim_2(r: &Reading, reference: &Done) -> Row {
    let widths = width_scan(r);
    let smallest_separating = widths
        .iter()
        .filter(|(_, d)| separates(d).0 == Decision::Yes)
        .map(|w| w.0)
        .find(|&w| widths.iter().filter(|(x, _)| *x >= w).all(|(_, d)| separates(d).0 == Decision::Yes));
    let (small, large) = (widths.first(), widths.last());
    let ok2 = match (small, large) {
        (Some((_, s)), Some((wl, l))) if *wl > PAPER_WIDTH => {
            let (rl, r0) = (regions(l), regions(reference));
            let (wl_, w0) = (region_width(l), region_width(reference));
            separates(s).0 == Decision::No
                && separates(l).0 == Decision::Yes
                && rl.mean - r0.mean > T.width_regions_sigmas * rl.stderr.hypot(r0.stderr)
                && (1.0 / T.width_factor..=T.width_factor).contains(&(wl_.mean / w0.mean))
        }
        _ => false,
    };
    Row {
        number: 2,
        claim: "changing W changes the number of regions, not their length scale; small widths do not separate",
        measured: format!(
            "{}; smallest width that separates (and every wider one): {}",
            widths
                .iter()
                .map(|(w, d)| format!(
                    "W = {w}: {}, regions per sample {}, width {}σ{}",
                    decision_text(d),
                    fmt(&regions(d)),
                    fmt(&region_width(d)),
                    if *w >= PAPER_WIDTH {
                        format!(", change first→last quarter {}", fmt(&coarsening(d)))
                    } else {
                        String::new()
                    }
                ))
                .collect::<Vec<_>>()
                .join("; "),
            smallest_separating.map_or("none".into(), |w| format!("W = {w}"))
        ),
        verdict: if large.is_some_and(|l| l.0 > PAPER_WIDTH) { Verdict::of(ok2) } else { Verdict::Undecided },
    }
}

/// Claim 3: the profile.
fn claim_3(reference: &Done) -> Row {
    let dense = across(reference.replicas.iter().map(|x| x.report.summary.dense_level.map_or(f64::NAN, |e| e.mean)));
    let dilute = across(reference.replicas.iter().map(|x| x.report.summary.dilute_level.map_or(f64::NAN, |e| e.mean)));
    Row {
        number: 3,
        claim: "scaled column density Ñ(x) = N_x/N − 1 across the width (time average, space–time map)",
        measured: format!(
            "ε = 0.75, W = 624: dense level Ñ {}, dilute level Ñ {}; plots `scaled_density.svg` (two widths), `spacetime.svg`",
            fmt(&dense),
            fmt(&dilute)
        ),
        verdict: Verdict::Shown,
    }
}

/// Claim 4: g(r).
fn claim_4(r: &Reading, reference: &Done) -> Row {
    let (rr, gd, ed) = strip_pair(reference, true);
    let (_, gl, el) = strip_pair(reference, false);
    let sd = structure(&rr, &gd, &ed);
    let sl = structure(&rr, &gl, &el);
    let describe = |s: &Option<Structure>| {
        s.as_ref().map_or("—".into(), |s| {
            format!(
                "min {:.3} ± {:.3} at r = {:.3}, 2nd peak {:.3} ± {:.3} at {:.3}",
                s.minimum.1, s.minimum.2, s.minimum.0, s.second.1, s.second.2, s.second.0
            )
        })
    };
    let contact = |g: &[f64], e: &[f64]| {
        let k = rr.iter().position(|&x| x >= 1.0).unwrap_or(0);
        format!("{:.2} ± {:.2}", g.get(k).copied().unwrap_or(f64::NAN), e.get(k).copied().unwrap_or(f64::NAN))
    };
    let eq_text = r
        .equilibrium
        .iter()
        .zip(["dense", "dilute"])
        .filter_map(|(e, name)| {
            e.as_ref().map(|e| {
                let s = structure(&e.r, &e.g, &e.stderr);
                format!(
                    "elastic box at the {name} φ = {:.3}: contact {}, {}",
                    e.area_fraction,
                    contact(&e.g, &e.stderr),
                    describe(&s)
                )
            })
        })
        .collect::<Vec<_>>()
        .join("; ");
    let liquid = |s: &Option<Structure>| s.as_ref().is_some_and(Structure::liquid_like);
    Row {
        number: 4,
        claim: "g(r): dilute region gas-like, dense region liquid-like",
        measured: format!(
            "dense (strip φ = {:.3}): contact {}, {} → {}; dilute (φ = {:.3}): contact {}, {} → {}; {eq_text}; plot `pair_distribution.svg`",
            mean(reference.replicas.iter().map(|x| x.report.summary.strip_area_fraction_dense)),
            contact(&gd, &ed),
            describe(&sd),
            if liquid(&sd) { "liquid-like" } else { "not liquid-like" },
            mean(reference.replicas.iter().map(|x| x.report.summary.strip_area_fraction_dilute)),
            contact(&gl, &el),
            describe(&sl),
            if liquid(&sl) { "liquid-like" } else { "not liquid-like" },
        ),
        verdict: Verdict::of(liquid(&sd) && !liquid(&sl)),
    }
}

/// Claim 5: kurtosis.
fn claim_5(reference: &Done) -> Row {
    let kd = across(reference.replicas.iter().map(|x| x.report.summary.kurtosis_dense.map_or(f64::NAN, |e| e.mean)));
    let kl = across(reference.replicas.iter().map(|x| x.report.summary.kurtosis_dilute.map_or(f64::NAN, |e| e.mean)));
    let td = across(reference.replicas.iter().map(|x| tail(&x.report.velocity.u, &x.report.velocity.f_dense)));
    let tl = across(reference.replicas.iter().map(|x| tail(&x.report.velocity.u, &x.report.velocity.f_dilute)));
    let ok5 = (kl.mean - 3.0).abs() < T.kurtosis_margin
        && kd.mean - 3.0 > T.kurtosis_margin
        && kd.mean - 3.0 > T.kurtosis_sigmas * kd.stderr;
    Row {
        number: 5,
        claim: "f(u_x) Gaussian in the dilute region, non-Gaussian tails in the dense region",
        measured: format!(
            "kurtosis (Gaussian 3): dilute {}, dense {}; P(|u| > 3) (Gaussian 2.7e-3): dilute {}, dense {}; plot `velocity_distribution.svg`",
            fmt(&kl),
            fmt(&kd),
            fmt(&tl),
            fmt(&td)
        ),
        verdict: Verdict::of(ok5),
    }
}

/// Claim 6: bases.
fn claim_6(r: &Reading, reference: &Done) -> Row {
    let matched = r.case(&Kind::Matched);
    let stochastic = r.case(&Kind::Stochastic).expect("the stochastic case ran");
    let thermal_scan = family(r, |k| if let Kind::Thermal(f) = k { Some(*f) } else { None });
    let temp = |d: &Done| across(d.replicas.iter().map(|x| x.summary.temperature));
    let [g_ref, g_matched] = thermal_growth(r);
    let verdict = match (g_ref.grows, g_matched.grows, separates(stochastic).0) {
        (Some(false), Some(false), Decision::Yes) => Verdict::Reproduced,
        (Some(true), _, _) | (_, Some(true), _) | (_, _, Decision::No) => Verdict::NotReproduced,
        _ => Verdict::Undecided,
    };
    Row {
        number: 6,
        claim: "a thermal base does not separate; a flux-weighted stochastic base does",
        measured: format!(
            "vibrating: T = {}; thermal at the matched T_w = {}: {}, T = {} (calibration {}); {}; stochastic: {}, T = {}; \
             correlation length against W (the criterion) at T_w = T_ref: {}; at the matched T_w: {}",
            fmt(&temp(reference)),
            matched.and_then(|m| m.case.wall_temperature).map_or("—".into(), |t| format!("{t:.3}")),
            matched.map_or("—".into(), decision_text),
            matched.map_or("—".into(), |m| fmt(&temp(m))),
            r.calibration.steps.iter().map(|(a, b)| format!("T_w {a:.3} → T {b:.3}")).collect::<Vec<_>>().join(", "),
            thermal_scan
                .iter()
                .map(|(f, d)| format!(
                    "T_w = {f} T_ref: {}, T = {}, order {}",
                    decision_text(d),
                    fmt(&temp(d)),
                    fmt(&order(d))
                ))
                .collect::<Vec<_>>()
                .join("; "),
            decision_text(stochastic),
            fmt(&temp(stochastic)),
            correlation::describe(&g_ref),
            correlation::describe(&g_matched),
        ),
        verdict,
    }
}

/// Claim 6's criterion ([`correlation`]) for the thermal base at T_ref and at the matched T_w: ξ at W = 624 and
/// at the plan's other thermal widths.
pub fn thermal_growth(r: &Reading) -> [correlation::Growth; 2] {
    let series = |at_624: Kind, other: fn(&Kind) -> Option<f64>| {
        let mut v: Vec<(f64, Vec<f64>)> =
            r.done.iter().filter_map(|d| other(&d.case.kind).map(|w| (w, correlation::lengths(d)))).collect();
        v.extend(r.case(&at_624).map(|d| (PAPER_WIDTH, correlation::lengths(d))));
        correlation::growth(&v)
    };
    [
        series(Kind::Thermal(1.0), |k| if let Kind::ThermalWidth(w) = k { Some(*w) } else { None }),
        series(Kind::Matched, |k| if let Kind::MatchedWidth(w) = k { Some(*w) } else { None }),
    ]
}

/// Claim 7: the interface spectrum.
fn claim_7(reference: &Done, plan: &Plan) -> Row {
    let spec = spectrum(reference);
    let tau = interface_time(reference, plan);
    let (measured7, verdict7) = match &spec.peak {
        None => ("record too short for a Welch spectrum with a background fit".to_string(), Verdict::Undecided),
        Some(p) => {
            let pos = peak_positions(reference, p.bin);
            let near = |sd: f64| (T.interface_sds * sd).max(T.interface_floor);
            let agree = pos.iter().filter(|(xp, xi, sd)| (xp - xi).abs() <= near(*sd)).count();
            let ok = p.p_value < T.spectrum_p
                && p.bin >= T.spectrum_bins
                && T.spectrum_band().contains(&p.omega)
                && 2 * agree > pos.len();
            (
                format!(
                    "Welch, {} segments of {:.3e} time units: peak at ω = {:.2e} (bin {}, resolution {:.2e}), {:.2} × the background (corner {:.2e}), p = {:.2e}; \
                     its power largest at the interface in {agree} of {} replicas (peak x vs interface: {}); interface autocorrelation time {}; plots `spectrum.svg`, `welch_map.svg`, `interface.svg`",
                    spec.segments,
                    std::f64::consts::TAU / p.resolution,
                    p.omega,
                    p.bin,
                    p.resolution,
                    p.ratio,
                    p.background.corner,
                    p.p_value,
                    pos.len(),
                    pos.iter().map(|(a, b, s)| format!("{a:.0}/{b:.0}±{s:.0}")).collect::<Vec<_>>().join(", "),
                    fmt(&tau),
                ),
                if spec.omega.len() < 8 { Verdict::Undecided } else { Verdict::of(ok) },
            )
        }
    };
    Row {
        number: 7,
        claim: "temporal FFT of Ñ has one dominant peak at the interface, radian frequency ≈ 4 × 10⁻⁴",
        measured: measured7,
        verdict: verdict7,
    }
}

/// Claim 8: side-wall flux against N.
fn claim_8(r: &Reading) -> Row {
    let pts = flux_points(r);
    let eos = flux_series(r).into_iter().map(|(_, d)| across(d.replicas.iter().map(eos_flux)));
    let text8: Vec<String> = pts
        .iter()
        .zip(eos)
        .map(|(p, eos)| {
            format!(
                "Nσ = {}: F = {}, T_x = {}, dilute N√(T_x/2π) = {}, hydrostatic + EOS = {}",
                p.n_sigma,
                fmt(&p.flux),
                fmt(&p.horizontal_temperature),
                fmt(&p.dilute),
                fmt(&eos)
            )
        })
        .collect();
    let fit = |sel: &dyn Fn(&FluxPoint) -> Estimate| {
        let ok: Vec<&FluxPoint> = pts.iter().filter(|p| sel(p).mean > 0.0 && sel(p).stderr > 0.0).collect();
        if ok.len() < 2 {
            return (f64::NAN, f64::NAN, f64::NAN);
        }
        let x: Vec<f64> = ok.iter().map(|p| p.n_sigma.ln()).collect();
        let y: Vec<f64> = ok.iter().map(|p| sel(p).mean.ln()).collect();
        let e: Vec<f64> = ok.iter().map(|p| sel(p).stderr / sel(p).mean).collect();
        let line = weighted_line(&x, &y, &e);
        (line.slope, line.slope_stderr, line.chi2_per_dof)
    };
    let (b, be, chi2) = fit(&|p| p.flux);
    let (bt, bte, _) = fit(&|p| p.horizontal_temperature);
    let local = local_exponents(&pts.iter().map(|p| (p.n_sigma, p.flux)).collect::<Vec<_>>());
    let steps: Vec<String> = local.iter().map(|(a, z, e)| format!("{a} → {z}: {}", fmt(e))).collect();
    let verdict = flux_verdict(&local);
    Row {
        number: 8,
        claim: "side-wall flux grows faster than √N at fixed e and wall drive (dilute theory: √N, as T ∝ 1/N)",
        measured: format!(
            "W = 52: {}; local exponent d ln F/d ln N between successive Nσ: {}; one power law F ∝ N^({b:.3} ± \
             {be:.3}) has χ²/dof = {chi2:.1}{}; T_x ∝ N^({bt:.3} ± {bte:.3}); plot `flux.svg`",
            text8.join("; "),
            steps.join(", "),
            if chi2 > 3.0 { " (not a power law)" } else { "" }
        ),
        verdict,
    }
}

/// Claim 9: the levels stay fixed.
fn claim_9(reference: &Done) -> Row {
    let [dw, lw] = levels_in_windows(reference);
    let (c1, n1, p1) = constant_fit(&dw);
    let (c2, n2, p2) = constant_fit(&lw);
    Row {
        number: 9,
        claim: "after formation the dense and dilute levels stay fixed",
        measured: format!(
            "dense level by quarter: {} (χ² = {c1:.2}/{n1}, p = {p1:.3}); dilute: {} (χ² = {c2:.2}/{n2}, p = {p2:.3})",
            dw.iter().map(fmt).collect::<Vec<_>>().join(", "),
            lw.iter().map(fmt).collect::<Vec<_>>().join(", ")
        ),
        verdict: if separates(reference).0 != Decision::Yes || !(p1.is_finite() && p2.is_finite()) {
            Verdict::Undecided
        } else {
            Verdict::of(p1 >= T.consistent_p && p2 >= T.consistent_p)
        },
    }
}

/// Claim 10: zero net flux across vertical lines (the whole column), and its split by height.
fn claim_10(reference: &Done) -> Row {
    let flux = net_flux(reference);
    let chi = |values: &[Estimate]| {
        let chi2: f64 = values.iter().map(|e| (e.mean / e.stderr).powi(2)).sum();
        (chi2, values.len(), chi_square_survival(chi2, values.len() as f64))
    };
    let totals: Vec<Estimate> = flux
        .iter()
        .map(|(_, a, b)| Estimate {
            mean: a.mean + b.mean,
            stderr: a.stderr.hypot(b.stderr),
            tau_int: f64::NAN,
            samples: 0,
        })
        .collect();
    let split: Vec<Estimate> = flux.iter().flat_map(|(_, a, b)| [*a, *b]).collect();
    let (chi_t, n_t, p_t) = chi(&totals);
    let (chi_s, n_s, p_s) = chi(&split);
    Row {
        number: 10,
        claim: "in the separated state the net particle flux across any vertical line is zero",
        measured: format!(
            "ε = 0.75, W = 624, discs per unit time across x (whole column): {}; χ² = {chi_t:.1}/{n_t}, p = {p_t:.3}.              Split at y = 4σ (below / above): {}; χ² = {chi_s:.1}/{n_s}, p = {p_s:.3}{}",
            flux.iter()
                .zip(&totals)
                .map(|((x, _, _), t)| format!("x = {x:.0}: {}", fmt(t)))
                .collect::<Vec<_>>()
                .join("; "),
            flux.iter().map(|(x, a, b)| format!("x = {x:.0}: {} / {}", fmt(a), fmt(b))).collect::<Vec<_>>().join("; "),
            if p_s < 0.01 { " — opposite fluxes below and above: a circulation" } else { "" }
        ),
        verdict: if separates(reference).0 == Decision::Yes {
            Verdict::of(p_t >= T.consistent_p)
        } else {
            Verdict::Undecided
        },
    }
}

/// Claim 11: left–right symmetry.
fn claim_11(r: &Reading) -> Row {
    let mut signs = vec![];
    for d in r.done.iter().filter(|d| d.case.width == PAPER_WIDTH && d.case.n_sigma == 1.0) {
        for (rep, c1) in d.replicas.iter().zip(first_modes(d)) {
            if replica_separates(rep) {
                signs.push(c1 > 0.0);
            }
        }
    }
    let left = signs.iter().filter(|s| **s).count();
    let p11 = binomial_two_sided(left, signs.len());
    Row {
        number: 11,
        claim: "left–right symmetry: the dense region forms on either side without bias",
        measured: format!(
            "of {} separating replicas at W = 624 (every base and ε), {left} denser on the left; two-sided binomial p = {p11:.3}",
            signs.len()
        ),
        verdict: if signs.len() < 4 { Verdict::Undecided } else { Verdict::of(p11 >= T.consistent_p) },
    }
}

/// Claim 12: the homogeneous state against kinetic theory.
fn claim_12(r: &Reading) -> Option<Row> {
    let t_ref = reference_temperature(1.0, PAPER_NU0);
    let d = r.case(&Kind::Epsilon(0.2))?;
    let h = homogeneous(d, t_ref);
    let within = |e: &Estimate, target: f64| (e.mean / target - 1.0).abs() <= T.homogeneous_tolerance;
    let precise = |e: &Estimate| e.stderr < T.homogeneous_decided * e.mean;
    let decided = precise(&h.nu0) && precise(&h.scale_height);
    Some(Row {
        number: 12,
        claim: "the homogeneous bed is the dilute isothermal gas ν° e^{−gz/T} of the parameter mapping",
        measured: format!(
            "ε = 0.2: fitted base area fraction ν₀ = {} against ν° = {PAPER_NU0} ({:+.0}%), scale height {}σ against T_ref/g = {t_ref:.2}σ ({:+.0}%); hydrostatic balance with the hard-disc EOS holds to |p/W − 1| ≤ {:.3} over 1 ≤ z ≤ {:.0}σ; {}; plot `homogeneous_profile.svg`",
            fmt(&h.nu0),
            100.0 * (h.nu0.mean / PAPER_NU0 - 1.0),
            fmt(&h.scale_height),
            100.0 * (h.scale_height.mean / t_ref - 1.0),
            h.balance,
            3.0 * t_ref,
            navier_stokes_row12(&d.case, &h, t_ref)
        ),
        verdict: if decided {
            Verdict::of(within(&h.nu0, PAPER_NU0) && within(&h.scale_height, t_ref))
        } else {
            Verdict::Undecided
        },
    })
}
