//! Claim 6's criterion for a base: does the bed's lateral correlation length grow with the box?
//!
//! A mechanically stable bed fluctuates with a correlation length ξ of its own, the same in every box wider than
//! it; a bed that separates, or is about to, is correlated over the box, so ξ grows with W. One width cannot tell
//! the two apart (a soft stable bed can hold dense-looking patches that a fixed-threshold region detector counts);
//! the dependence on W does. **The criterion** (stated before the runs that decide it): with ξ the
//! Ornstein–Zernike length of [`granular::stats::structure::ornstein_zernike`], averaged over the replicas whose fit
//! gave one, at the smallest and the largest width W₁ < W₂ of the base's series, ξ *grows* when
//! ξ(W₂)/ξ(W₁) ≥ √(W₂/W₁) — halfway, in logarithm, between a fixed length (ratio 1) and one proportional to the
//! box (ratio W₂/W₁) — and ξ(W₂) − ξ(W₁) exceeds [`SIGMAS`] combined standard errors. It does not grow otherwise.
//! Undecided when at either width at most half the replicas give a finite ξ (no resolved low-q rise, or one
//! beyond the box).

use super::Done;
use granular::stats::{Estimate, across};

/// Combined standard errors by which ξ must grow.
pub const SIGMAS: f64 = 3.0;

/// ξ at each width of a base's series, and the verdict.
#[derive(Clone, Debug)]
pub struct Growth {
    /// (W, ξ over the replicas that gave one, how many did, how many replicas).
    pub widths: Vec<(f64, Estimate, usize, usize)>,
    /// ξ(W₂)/ξ(W₁) and the threshold √(W₂/W₁).
    pub ratio: (f64, f64),
    /// Some(true): grows; Some(false): does not; None: undecided.
    pub grows: Option<bool>,
}

/// Each replica's ξ (NaN where its fit gave none), for [`growth`].
pub fn lengths(d: &Done) -> Vec<f64> {
    d.replicas.iter().map(|r| r.report.summary.ornstein_zernike.map_or(f64::NAN, |o| o.xi.mean)).collect()
}

/// The criterion of the module documentation over a series of (W, each replica's ξ or NaN), any order.
pub fn growth(series: &[(f64, Vec<f64>)]) -> Growth {
    let mut widths: Vec<(f64, Estimate, usize, usize)> = series
        .iter()
        .map(|(w, xi)| {
            let finite: Vec<f64> = xi.iter().copied().filter(|x| x.is_finite()).collect();
            (*w, across(finite.iter().copied()), finite.len(), xi.len())
        })
        .collect();
    widths.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (Some(first), Some(last)) = (widths.first(), widths.last()) else {
        return Growth { widths, ratio: (f64::NAN, f64::NAN), grows: None };
    };
    let resolved = |p: &(f64, Estimate, usize, usize)| 2 * p.2 > p.3;
    let ratio = (last.1.mean / first.1.mean, (last.0 / first.0).sqrt());
    let grows = if widths.len() < 2 || !resolved(first) || !resolved(last) {
        None
    } else {
        let se = first.1.stderr.hypot(last.1.stderr);
        let se = if se.is_finite() { se } else { 0.0 };
        Some(ratio.0 >= ratio.1 && last.1.mean - first.1.mean > SIGMAS * se)
    };
    Growth { widths, ratio, grows }
}

/// The series in words: "ξ = a ± b σ at W = …, …; ratio r against √(W₂/W₁) = t: grows / does not grow".
pub fn describe(g: &Growth) -> String {
    let cells: Vec<String> = g
        .widths
        .iter()
        .map(|(w, xi, k, n)| {
            if *k == 0 {
                format!("W = {w}: no length ({n} replicas)")
            } else {
                format!("W = {w}: ξ = {:.1} ± {:.1}σ ({k} of {n})", xi.mean, xi.stderr)
            }
        })
        .collect();
    let verdict = match g.grows {
        Some(true) => "grows with W",
        Some(false) => "does not grow with W",
        None => "undecided (too few replicas with a length)",
    };
    format!("{}; ξ(W₂)/ξ(W₁) = {:.2} against √(W₂/W₁) = {:.2}: {verdict}", cells.join(", "), g.ratio.0, g.ratio.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fixed length (20σ at every width) does not grow; one proportional to the box does; one that grows by less
    /// than √4 = 2 over W = 312 → 1248 does not, however significant; too few resolved replicas is undecided.
    #[test]
    fn only_a_length_that_follows_the_box_grows() {
        let series = |xi: [[f64; 3]; 3]| -> Vec<(f64, Vec<f64>)> {
            [1248.0, 312.0, 624.0].into_iter().zip(xi).map(|(w, x)| (w, x.to_vec())).collect()
        };
        let fixed = growth(&series([[20.0, 21.0, 19.0], [19.0, 20.0, 21.0], [20.5, 19.5, 20.0]]));
        assert_eq!(fixed.grows, Some(false), "{fixed:?}");
        assert_eq!(fixed.widths.iter().map(|w| w.0).collect::<Vec<_>>(), vec![312.0, 624.0, 1248.0]);
        assert!((fixed.ratio.1 - 2.0).abs() < 1e-12);
        let follows = growth(&series([[400.0, 420.0, 380.0], [100.0, 105.0, 95.0], [200.0, 210.0, 190.0]]));
        assert_eq!(follows.grows, Some(true), "{follows:?}");
        assert!((follows.ratio.0 - 4.0).abs() < 1e-12);
        let slow = growth(&series([[30.0, 30.1, 29.9], [20.0, 20.1, 19.9], [25.0, 25.1, 24.9]]));
        assert_eq!(slow.grows, Some(false), "{slow:?}");
        let unresolved = growth(&series([[f64::NAN, f64::NAN, 400.0], [100.0, 105.0, 95.0], [200.0; 3]]));
        assert_eq!(unresolved.grows, None, "{unresolved:?}");
        assert!(describe(&unresolved).contains("undecided"));
    }
}
