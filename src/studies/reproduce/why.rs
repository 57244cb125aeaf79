//! The report's measured why lines for the claims whose reason is not the lateral equation of state: g(r) of the
//! dense strip against hard discs at the same area fraction (claim 4), the thermal base's correlation length
//! against the box (claim 6), the side-wall flux's local exponents against the temperature's (claim 8), and what
//! the reference bed holds where claims 5, 9, 10 and 11 are not reproduced. Each line is written for a row that is
//! not reproduced (and for claims 6 and 8 always, their criteria being new); its meaning follows from the numbers
//! it prints by the rule stated in each function's documentation.

use super::claims::{
    Decision, FluxPoint, Row, Verdict, correlation, decision_text, flux_points, flux_verdict, fmt, levels_in_windows,
    local_exponents, separates, strip_pair, structure, thermal_growth, width_scan,
};
use super::{Kind, Reading};
use granular::stats::{Estimate, across, mean};

/// Every line for one reading, given its rows.
pub fn lines(r: &Reading, rows: &[Row]) -> Vec<String> {
    let failed = |n: usize| rows.iter().any(|row| row.number == n && row.verdict != Verdict::Reproduced);
    let mut v = vec![];
    if failed(4) {
        v.extend(pair_line(r));
    }
    v.push(correlation_line(r));
    v.extend(flux_line(r));
    let state: Vec<usize> = [5, 9, 10, 11].into_iter().filter(|&n| failed(n)).collect();
    if !state.is_empty() {
        v.extend(separated_state_line(r, &state));
    }
    v
}

/// Claim 4: is the strip that fails liquid-like (or gas-like) at an area fraction where elastic hard discs are?
/// Where the dense strip is not liquid-like and the elastic box at its φ is not either, the strip is too dilute
/// for liquid order; where the box is liquid-like and the strip is not, the bed lacks an order hard discs have at
/// that density. The same for a dilute strip that is liquid-like.
fn pair_line(r: &Reading) -> Option<String> {
    let d = r.case(&Kind::Reference)?;
    let liquid = |rr: &[f64], g: &[f64], e: &[f64]| structure(rr, g, e).is_some_and(|s| s.liquid_like());
    let strip = |dense: bool| {
        let (rr, g, e) = strip_pair(d, dense);
        liquid(&rr, &g, &e)
    };
    let phi = |dense: bool| {
        mean(d.replicas.iter().map(|x| {
            if dense { x.report.summary.strip_area_fraction_dense } else { x.report.summary.strip_area_fraction_dilute }
        }))
    };
    let elastic = |k: usize| r.equilibrium[k].as_ref().map(|e| (e.area_fraction, liquid(&e.r, &e.g, &e.stderr)));
    let (dense, dilute) = (strip(true), strip(false));
    let (_, k, n) = separates(d);
    let mut parts = vec![];
    if !dense {
        parts.push(match elastic(0) {
            Some((p, false)) => format!(
                "the dense strip (φ = {:.3}) is not liquid-like, nor is the elastic hard-disc box at φ = {p:.3}: the \
                 strip is too dilute for liquid order, so the claim fails on the strip's density, not on the \
                 inelastic bed's structure",
                phi(true)
            ),
            Some((p, true)) => format!(
                "the dense strip (φ = {:.3}) is not liquid-like while the elastic hard-disc box at φ = {p:.3} is: \
                 the bed lacks an order hard discs have at that density",
                phi(true)
            ),
            None => format!("the dense strip (φ = {:.3}) is not liquid-like; no elastic box ran beside it", phi(true)),
        });
    }
    if dilute {
        parts.push(match elastic(1) {
            Some((p, liquid)) => format!(
                "the dilute strip (φ = {:.3}) is liquid-like, and the elastic box at φ = {p:.3} {}",
                phi(false),
                if liquid { "is too" } else { "is not: the bed's dilute strip is more ordered than hard discs there" }
            ),
            None => format!("the dilute strip (φ = {:.3}) is liquid-like", phi(false)),
        });
    }
    Some(format!(
        "**{}**, claim 4: {}. The reference bed separates in {k} of {n} replicas.",
        r.reading.name(),
        parts.join("; ")
    ))
}

/// Claim 6: the criterion's correlation lengths for the two thermal beds, beside the same criterion on the
/// vibrating base's uniform widths at ε = 0.75 (the W scan's cases that do not separate), the bed the paper calls
/// unstable.
fn correlation_line(r: &Reading) -> String {
    let [at_ref, matched] = thermal_growth(r);
    let uniform: Vec<(f64, Vec<f64>)> = width_scan(r)
        .into_iter()
        .filter(|(_, d)| separates(d).0 == Decision::No)
        .map(|(w, d)| (w, correlation::lengths(d)))
        .filter(|(_, xi)| xi.iter().any(|x| x.is_finite()))
        .collect();
    let vibrating = correlation::growth(&uniform);
    let meaning = match (at_ref.grows, matched.grows) {
        (Some(false), Some(false)) => {
            "neither thermal bed's correlation length follows the box: each is a stable bed fluctuating on a length \
             of its own, whatever the region detector counts in it"
        }
        (Some(true), _) | (_, Some(true)) => {
            "a thermal bed's correlation length follows the box: it is correlated over the width, as a bed that \
             separates is"
        }
        _ => "the criterion cannot decide for at least one thermal bed",
    };
    format!(
        "**{}**, claim 6, the correlation length against W (the row's criterion): thermal base at T_w = T_ref: {}; \
         at the matched T_w: {}; {meaning}. The vibrating base's uniform beds at ε = 0.75 (the W scan's widths that do \
         not separate): {}.",
        r.reading.name(),
        correlation::describe(&at_ref),
        correlation::describe(&matched),
        if uniform.is_empty() { "no width with a length".to_string() } else { correlation::describe(&vibrating) },
    )
}

/// Claim 8: the flux's local exponents beside the horizontal temperature's and the dilute estimate N√(T_x/2π)'s,
/// and the ratio F/(N√(T_x/2π)) at each Nσ. The paper's √N is the dilute estimate with T ∝ 1/N: where T_x falls
/// faster than 1/N the dilute exponent 1 + ½ d ln T_x/d ln N is below ½, and F's exponent exceeds the dilute one
/// by the growth of F/F_dilute, the density's enhancement of the wall collision rate.
fn flux_line(r: &Reading) -> Option<String> {
    let points = flux_points(r);
    if points.len() < 2 {
        return None;
    }
    let of = |f: fn(&FluxPoint) -> Estimate| points.iter().map(|p| (p.n_sigma, f(p))).collect::<Vec<_>>();
    let (flux, tx, dilute) = (of(|p| p.flux), of(|p| p.horizontal_temperature), of(|p| p.dilute));
    let steps = |v: &[(f64, Estimate)]| {
        local_exponents(v).iter().map(|(a, b, e)| format!("{a}→{b}: {}", fmt(e))).collect::<Vec<_>>().join(", ")
    };
    let fast_cooling = local_exponents(&tx).iter().any(|(_, _, e)| e.mean < -1.0);
    let meaning = match (flux_verdict(&local_exponents(&flux)), fast_cooling) {
        (Verdict::NotReproduced, true) => {
            "where F grows slower than √N, T_x falls faster than 1/N, so the dilute estimate itself grows slower \
             than √N: the premise T ∝ 1/N fails, not the wall's collision rate"
        }
        (Verdict::NotReproduced, false) => "F grows slower than √N somewhere although T_x falls no faster than 1/N",
        (Verdict::Reproduced, _) => {
            "F grows faster than √N at every step, and faster than the dilute estimate: the excess is the growth \
             of F/F_dilute, the denser bed's enhancement of the wall collision rate"
        }
        _ => {
            "at some step F's exponent is within 3 standard errors of ½, where the rise of F/F_dilute (the denser \
             bed's enhancement of the wall collision rate) just offsets the dilute estimate's shortfall"
        }
    };
    Some(format!(
        "**{}**, claim 8 (W = 52, e and drive of Nσ = 1): local exponents d ln/d ln N of F: {}; of T_x: {}; of the \
         dilute N√(T_x/2π): {}; F/(N√(T_x/2π)) = {}; {meaning}.",
        r.reading.name(),
        steps(&flux),
        steps(&tx),
        steps(&dilute),
        points.iter().map(|p| format!("{} at Nσ = {}", fmt(&p.enhancement), p.n_sigma)).collect::<Vec<_>>().join(", "),
    ))
}

/// Claims 5, 9, 10 and 11 where they are not reproduced: each is a statement about the separated state (its
/// regions' velocities, levels, fluxes, side), so the line says whether the reference bed holds one, with its order
/// parameter and the fraction of samples with a dense region. Where it does not, the claims have nothing to be
/// tested on; where it does, the rows' own numbers are the measurement.
fn separated_state_line(r: &Reading, claims: &[usize]) -> Option<String> {
    let d = r.case(&Kind::Reference)?;
    let decision = separates(d).0;
    let order = across(d.replicas.iter().map(|x| x.report.summary.order_parameter.mean));
    let held = across(d.replicas.iter().map(|x| x.report.summary.separated_fraction.mean));
    let meaning = if decision == Decision::Yes {
        let [dense, dilute] = levels_in_windows(d);
        let drift = |w: &[Estimate]| match (w.first(), w.last()) {
            (Some(a), Some(b)) => {
                let se = a.stderr.hypot(b.stderr);
                format!("{:+.3} ± {se:.3} ({:.1} s.e.)", b.mean - a.mean, (b.mean - a.mean).abs() / se)
            }
            _ => "—".into(),
        };
        format!(
            "the bed is separated, so the rows' own numbers are the measurement; first to last quarter the dense \
             level moves by {}, the dilute level by {}",
            drift(&dense),
            drift(&dilute)
        )
    } else {
        "the reference bed does not hold a separated state in enough replicas, so these claims, statements about \
         that state, have nothing to be tested on under this reading"
            .to_string()
    };
    let list: Vec<String> = claims.iter().map(|n| n.to_string()).collect();
    Some(format!(
        "**{}**, {} {} (the separated state): the reference bed (ε = 0.75, W = 624): {}, order parameter {}, \
         fraction of samples with a dense region {}; {meaning}.",
        r.reading.name(),
        if list.len() == 1 { "claim" } else { "claims" },
        list.join(", "),
        decision_text(d),
        fmt(&order),
        fmt(&held),
    ))
}
