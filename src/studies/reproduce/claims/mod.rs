//! The claims' measurements over replicas and the criteria that decide them. Every threshold is in
//! [`criteria::THRESHOLDS`], which the verdicts apply and [`criteria::criteria`] prints before the report's tables.

use super::{Done, Kind, Plan, Reading, Replica};
use granular::observe::bed::SeriesRow;
use granular::stats::spectral::{Peak, chi_square_survival, test_peak};
use granular::stats::weighted_line;
use granular::stats::{Estimate, across, binomial_two_sided, combine, constant_fit, crossing, mean};
use granular::theory::mapping::{PAPER_NU0, PAPER_WIDTH, reference_temperature};
use granular::theory::{pressure, profiles};

pub mod correlation;
mod criteria;
mod rows;

pub use criteria::{THRESHOLDS, criteria};
pub use rows::{rows, thermal_growth};

/// A row's verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The criterion holds.
    Reproduced,
    /// It does not.
    NotReproduced,
    /// The replicas disagree or the data cannot decide.
    Undecided,
    /// A figure, not a test.
    Shown,
}

impl Verdict {
    /// The table's text.
    pub fn text(self) -> &'static str {
        match self {
            Verdict::Reproduced => "reproduced",
            Verdict::NotReproduced => "**not reproduced**",
            Verdict::Undecided => "undecided",
            Verdict::Shown => "shown",
        }
    }

    fn of(ok: bool) -> Verdict {
        if ok { Verdict::Reproduced } else { Verdict::NotReproduced }
    }
}

/// One row of a reading's table.
pub struct Row {
    /// The claim's number.
    pub number: usize,
    /// The paper's claim.
    pub claim: &'static str,
    /// What was measured.
    pub measured: String,
    /// The verdict.
    pub verdict: Verdict,
}

/// "a ± b" with three decimals (or significant digits for small numbers).
pub fn fmt(e: &Estimate) -> String {
    if e.mean.abs() < 0.01 && e.mean != 0.0 {
        format!("{:.2e} ± {:.1e}", e.mean, e.stderr)
    } else {
        format!("{:.3} ± {:.3}", e.mean, e.stderr)
    }
}

/// Whether a case separates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Decision {
    /// At least ¾ of the replicas separate.
    Yes,
    /// At most ¼ do.
    No,
    /// In between.
    Mixed,
}

/// A replica separates when at least half its samples hold a dense region.
pub fn replica_separates(r: &Replica) -> bool {
    r.report.summary.separated_fraction.mean >= THRESHOLDS.replica_fraction
}

/// The case's decision and how many of its replicas separate.
pub fn separates(d: &Done) -> (Decision, usize, usize) {
    let n = d.replicas.len();
    let k = d.replicas.iter().filter(|r| replica_separates(r)).count();
    let decision = if k as f64 >= THRESHOLDS.case_separates * n as f64 {
        Decision::Yes
    } else if k as f64 <= THRESHOLDS.case_uniform * n as f64 {
        Decision::No
    } else {
        Decision::Mixed
    };
    (decision, k, n)
}

/// "separates (k of n)", "uniform (…)" or "mixed (…)".
pub fn decision_text(d: &Done) -> String {
    let (dec, k, n) = separates(d);
    // Where the separating replicas put their dense side (sign of the first cosine mode).
    let left = d.replicas.iter().zip(first_modes(d)).filter(|(r, c1)| replica_separates(r) && *c1 > 0.0).count();
    format!(
        "{} ({k} of {n}{})",
        match dec {
            Decision::Yes => "separates",
            Decision::No => "uniform",
            Decision::Mixed => "mixed",
        },
        if k > 0 { format!("; denser on the left in {left}, on the right in {}", k - left) } else { String::new() }
    )
}

/// The wall temperature at which the thermal base gives a bed temperature `target`: log–log interpolation in
/// the (T_w, T_bed) points, or proportional scaling from a single point.
pub fn interpolate_wall_temperature(points: &[(f64, f64)], target: f64) -> f64 {
    let mut p: Vec<(f64, f64)> = points.iter().copied().filter(|(a, b)| *a > 0.0 && *b > 0.0).collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    match p.len() {
        0 => f64::NAN,
        1 => p[0].0 * target / p[0].1,
        _ => {
            // The bracketing pair, or the nearest end pair.
            let k = (1..p.len()).find(|&k| p[k].1 >= target).unwrap_or(p.len() - 1);
            let ((x0, y0), (x1, y1)) = (p[k - 1], p[k]);
            let s = (x1.ln() - x0.ln()) / (y1.ln() - y0.ln());
            (x0.ln() + s * (target.ln() - y0.ln())).exp()
        }
    }
}

/// First minimum and second peak of a g(r) with errors.
pub struct Structure {
    /// r, g and standard error at the first minimum.
    pub minimum: (f64, f64, f64),
    /// r, g and standard error at the second peak.
    pub second: (f64, f64, f64),
}

impl Structure {
    /// A first minimum below 1 and a second peak above 1, each by more than [`criteria::Thresholds::g_sigmas`] standard
    /// errors.
    pub fn liquid_like(&self) -> bool {
        let k = THRESHOLDS.g_sigmas;
        1.0 - self.minimum.1 > k * self.minimum.2 && self.second.1 - 1.0 > k * self.second.2
    }
}

/// The reference bed's g(r) in its dense (or dilute) strip: bin centres, the mean over replicas and its standard
/// error across them.
pub fn strip_pair(d: &Done, dense: bool) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let first = &d.replicas[0].report.pair;
    let at = |x: &Replica, b: usize| if dense { x.report.pair.g_dense[b] } else { x.report.pair.g_dilute[b] };
    let (g, e) = (0..first.r.len())
        .map(|b| across(d.replicas.iter().map(|x| at(x, b))))
        .map(|est| (est.mean, est.stderr))
        .unzip();
    (first.r.clone(), g, e)
}

/// The structure of g(r): the minimum over r ∈ [`criteria::Thresholds::g_minimum_range`], then the maximum over the σ beyond it.
pub fn structure(r: &[f64], g: &[f64], e: &[f64]) -> Option<Structure> {
    let pick = |lo: f64, hi: f64, better: &dyn Fn(f64, f64) -> bool| {
        (0..r.len())
            .filter(|&k| r[k] > lo && r[k] <= hi && g[k].is_finite())
            .reduce(|a, b| if better(g[b], g[a]) { b } else { a })
    };
    let [lo, hi] = THRESHOLDS.g_minimum_range;
    let m = pick(lo, hi, &|a, b| a < b)?;
    let p = pick(r[m], r[m] + 1.0, &|a, b| a > b)?;
    Some(Structure { minimum: (r[m], g[m], e[m]), second: (r[p], g[p], e[p]) })
}

/// Rows of the per-sample series at or after `from`.
fn after(r: &Replica, from: f64) -> Vec<SeriesRow> {
    r.report.series.iter().copied().filter(|row| row.time >= from).collect()
}

/// One replica's mean of a series column over a window (block-averaged, NaNs dropped).
fn window(rows: &[SeriesRow], col: fn(&SeriesRow) -> f64) -> Estimate {
    let v: Vec<f64> = rows.iter().map(col).filter(|x| x.is_finite()).collect();
    if v.len() < 2 {
        Estimate { mean: f64::NAN, stderr: f64::NAN, tau_int: f64::NAN, samples: v.len() }
    } else {
        granular::stats::block_average(&v)
    }
}

/// The dense and dilute levels in four successive windows after equilibration.
pub fn levels_in_windows(d: &Done) -> [Vec<Estimate>; 2] {
    let from = d.case.time.1;
    let span = (d.case.time.0 - from) / 4.0;
    let mut out = [vec![], vec![]];
    for w in 0..4 {
        let (lo, hi) = (from + w as f64 * span, from + (w + 1) as f64 * span);
        for (k, col) in [|r: &SeriesRow| r.dense_level, |r: &SeriesRow| r.dilute_level].into_iter().enumerate() {
            let per: Vec<Estimate> = d
                .replicas
                .iter()
                .map(|r| {
                    window(
                        &r.report.series.iter().copied().filter(|x| x.time >= lo && x.time < hi).collect::<Vec<_>>(),
                        col,
                    )
                })
                .collect();
            out[k].push(combine(&per));
        }
    }
    out
}

/// Net flux across the lines x = kW/8 (k = 1…7), below and above the split: each the mean over ±2 columns,
/// replicas combined with their block errors.
pub fn net_flux(d: &Done) -> Vec<(f64, Estimate, Estimate)> {
    let first = &d.replicas[0].report;
    let bins = first.columns.x.len();
    (1..8)
        .map(|k| {
            let j = (k * bins / 8).min(bins.saturating_sub(1));
            let band = |r: &Replica, low: bool| {
                let (v, e) = if low {
                    (&r.report.flux.flux_low, &r.report.flux.flux_low_stderr)
                } else {
                    (&r.report.flux.flux_high, &r.report.flux.flux_high_stderr)
                };
                let cols: Vec<usize> = (j.saturating_sub(2)..=(j + 2).min(bins - 1)).collect();
                let n = cols.len() as f64;
                // Neighbouring columns' fluxes are nearly equal (continuity): their errors add, not in quadrature.
                Estimate {
                    mean: cols.iter().map(|&c| v[c]).sum::<f64>() / n,
                    stderr: cols.iter().map(|&c| e[c]).sum::<f64>() / n,
                    tau_int: f64::NAN,
                    samples: 0,
                }
            };
            let low: Vec<Estimate> = d.replicas.iter().map(|r| band(r, true)).collect();
            let high: Vec<Estimate> = d.replicas.iter().map(|r| band(r, false)).collect();
            (first.columns.x[j], combine(&low), combine(&high))
        })
        .collect()
}

/// One Nσ of the side-wall flux series, each across replicas: the flux F, the horizontal temperature T_x, the
/// dilute estimate N√(T_x/2π) and F over it.
pub struct FluxPoint {
    /// Discs per unit width.
    pub n_sigma: f64,
    /// F, side-wall collisions per unit time and length.
    pub flux: Estimate,
    /// T_x.
    pub horizontal_temperature: Estimate,
    /// N√(T_x/2π).
    pub dilute: Estimate,
    /// F/(N√(T_x/2π)).
    pub enhancement: Estimate,
}

/// The flux series' points, in Nσ order.
pub fn flux_points(r: &Reading) -> Vec<FluxPoint> {
    flux_series(r)
        .into_iter()
        .map(|(n, d)| {
            let of = |f: &dyn Fn(&Replica) -> f64| across(d.replicas.iter().map(f));
            let flux = |x: &Replica| x.report.summary.side_wall_flux.map_or(f64::NAN, |e| e.mean);
            let dilute =
                |x: &Replica| n * (x.report.summary.horizontal_temperature.mean / std::f64::consts::TAU).sqrt();
            FluxPoint {
                n_sigma: n,
                flux: of(&flux),
                horizontal_temperature: of(&|x| x.report.summary.horizontal_temperature.mean),
                dilute: of(&dilute),
                enhancement: of(&|x| flux(x) / dilute(x)),
            }
        })
        .collect()
}

/// The exponent of F ∝ N^b between successive points (Nσ, F): ln(F₂/F₁)/ln(N₂/N₁), its error from the two
/// relative errors in quadrature (the points are independent runs).
pub fn local_exponents(points: &[(f64, Estimate)]) -> Vec<(f64, f64, Estimate)> {
    let mut sorted: Vec<&(f64, Estimate)> = points.iter().filter(|p| p.1.mean > 0.0 && p.1.stderr >= 0.0).collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    sorted
        .windows(2)
        .map(|w| {
            let ((n1, f1), (n2, f2)) = (w[0], w[1]);
            let span = (n2 / n1).ln();
            let stderr = (f1.stderr / f1.mean).hypot(f2.stderr / f2.mean) / span;
            let exponent = Estimate { mean: (f2.mean / f1.mean).ln() / span, stderr, tau_int: f64::NAN, samples: 2 };
            (*n1, *n2, exponent)
        })
        .collect()
}

/// Claim 8's criterion on the flux's local exponents: reproduced when every one exceeds ½ by more than
/// [`criteria::Thresholds::flux_sigmas`] standard errors, not reproduced when any lies below ½ by as much,
/// undecided otherwise (and with no step).
pub fn flux_verdict(local: &[(f64, f64, Estimate)]) -> Verdict {
    let k = THRESHOLDS.flux_sigmas;
    if local.is_empty() {
        Verdict::Undecided
    } else if local.iter().all(|(_, _, e)| e.mean - 0.5 > k * e.stderr) {
        Verdict::Reproduced
    } else if local.iter().any(|(_, _, e)| 0.5 - e.mean > k * e.stderr) {
        Verdict::NotReproduced
    } else {
        Verdict::Undecided
    }
}

/// The side-wall flux predicted by hydrostatic balance with the hard-disc equation of state, from a replica's
/// measured profiles: the wall's collision rate per unit length is p/√(2πmT) with p = n Z(φ) T, so
/// F = ∫ n(y) Z(φ(y)) √(T(y)/2π) dy.
pub fn eos_flux(r: &Replica) -> f64 {
    let rep = &r.report;
    let dy = rep.profiles.height.get(1).zip(rep.profiles.height.first()).map_or(f64::NAN, |(a, b)| a - b);
    profiles::side_wall_rate(&rep.profiles.density, &rep.profiles.temperature, dy)
}

/// The uniform bed against kinetic theory (criterion 12): replica-mean profiles, the dilute and hydrostatic
/// predictions, and the fitted base area fraction and scale height.
pub struct Homogeneous {
    /// Bin centres above the base.
    pub z: Vec<f64>,
    /// Measured area fraction ν(z) = π n/4 and its error across replicas.
    pub nu: (Vec<f64>, Vec<f64>),
    /// Measured temperature T(z) and its error.
    pub temperature: (Vec<f64>, Vec<f64>),
    /// ν° e^{−z/T_ref}.
    pub dilute: Vec<f64>,
    /// ν solving n T(z) Z(πn/4) = W(z): hydrostatic balance with the measured T(z) and weight above.
    pub hydrostatic: Vec<f64>,
    /// Fitted base area fraction and scale height, across replicas.
    pub nu0: Estimate,
    /// The scale height h.
    pub scale_height: Estimate,
    /// Largest |p/W − 1| over 1 ≤ z ≤ 3 T_ref.
    pub balance: f64,
}

/// Criterion 12 on the case `d` (the ε = 0.2 bed) with the paper's T_ref.
pub fn homogeneous(d: &Done, t_ref: f64) -> Homogeneous {
    let first = &d.replicas[0].report;
    let z = first.profiles.height.clone();
    let dz = z.get(1).map_or(0.5, |z1| z1 - z[0]);
    let quarter = std::f64::consts::FRAC_PI_4;
    let bin = |pick: &dyn Fn(&Replica) -> &Vec<f64>| -> (Vec<f64>, Vec<f64>) {
        (0..z.len())
            .map(|k| across(d.replicas.iter().map(|r| pick(r).get(k).copied().unwrap_or(f64::NAN))))
            .map(|e| (e.mean, e.stderr))
            .unzip()
    };
    let (n, n_err) = bin(&|r| &r.report.profiles.density);
    let temperature = bin(&|r| &r.report.profiles.temperature);
    let nu = (n.iter().map(|x| quarter * x).collect(), n_err.iter().map(|x| quarter * x).collect());
    let dilute = z.iter().map(|&z| profiles::dilute_area_fraction(z, PAPER_NU0, t_ref)).collect();
    let above = profiles::weight_above(&n, dz);
    let hydrostatic = (0..z.len()).map(|k| profiles::hydrostatic_area_fraction(above[k], temperature.0[k])).collect();
    let balance = (0..z.len())
        .filter(|&k| z[k] >= 1.0 && z[k] <= 3.0 * t_ref && n[k] > 0.0 && temperature.0[k].is_finite())
        .map(|k| (pressure(n[k], temperature.0[k]) / above[k] - 1.0).abs())
        .fold(0.0, f64::max);
    let fits: Vec<(f64, f64)> = d
        .replicas
        .iter()
        .map(|r| {
            let nu: Vec<f64> = r.report.profiles.density.iter().map(|n| quarter * n).collect();
            granular::stats::exponential_fit(&r.report.profiles.height, &nu, 1.0, 2.0 * t_ref)
        })
        .collect();
    Homogeneous {
        z,
        nu,
        temperature,
        dilute,
        hydrostatic,
        nu0: across(fits.iter().map(|f| f.0)),
        scale_height: across(fits.iter().map(|f| f.1)),
        balance,
    }
}

/// Criterion 12's bed beside the Navier–Stokes base state (`granular theory profile`, GD99): the same
/// barometric fit of the theory's profile (disc-centre heights, 0.5σ above the wall), and which of the two
/// predictions the measured scale height is within 15% of (the criterion's own tolerance).
fn navier_stokes_row12(case: &super::Case, h: &Homogeneous, t_ref: f64) -> String {
    let scenario = granular::scenarios::VibratedBox {
        wall_velocity: case.reading,
        n_sigma: case.n_sigma,
        epsilon: case.epsilon,
        width: case.width,
        base: case.base.clone(),
        ..Default::default()
    };
    let profile =
        crate::studies::theory::column_of(&scenario).ok().and_then(|c| granular::theory::column::solve(&c).ok());
    let Some(p) = profile else {
        return "the Navier–Stokes base state has no solution here".into();
    };
    let z: Vec<f64> = p.z.iter().map(|z| z + 0.5).collect();
    let (nu0, scale) = crate::studies::theory::barometric_fit(&z, &p.n, 2.0 * t_ref);
    let measured = h.scale_height.mean;
    let within = |x: f64| (measured / x - 1.0).abs() <= 0.15;
    let holds = match (within(t_ref), within(scale)) {
        (true, true) => "both hold",
        (true, false) => "the leading order holds, Navier–Stokes does not",
        (false, true) => "Navier–Stokes holds, the leading order does not",
        (false, false) => "neither holds",
    };
    format!(
        "the Navier–Stokes base state (GD99, `granular theory profile`) gives ν₀ = {nu0:.4}, h = {scale:.2}σ: for the measured h within 15%, {holds}"
    )
}

/// The pooled Welch spectrum of a case (replica means averaged, error across replicas) and its peak test.
pub struct Spectrum {
    /// Radian frequencies.
    pub omega: Vec<f64>,
    /// Power.
    pub power: Vec<f64>,
    /// Standard error across replicas.
    pub stderr: Vec<f64>,
    /// Segments in all.
    pub segments: usize,
    /// The peak test.
    pub peak: Option<Peak>,
}

/// Pool the replicas' Welch spectra and test the peak among ω ≤ [`criteria::Thresholds::spectrum_search`] (at least 16 bins).
pub fn spectrum(d: &Done) -> Spectrum {
    let first = &d.replicas[0].report;
    let omega = first.welch.omega.clone();
    let (power, stderr): (Vec<f64>, Vec<f64>) = (0..omega.len())
        .map(|k| {
            let e = across(d.replicas.iter().map(|r| r.report.welch.power.get(k).copied().unwrap_or(f64::NAN)));
            (e.mean, e.stderr)
        })
        .unzip();
    let segments: usize = d.replicas.iter().map(|r| r.report.welch.segment_count()).sum();
    let last = omega.iter().rposition(|&w| w <= THRESHOLDS.spectrum_search).unwrap_or(0).max(16);
    let peak = test_peak(&omega, &power, segments, last);
    Spectrum { omega, power, stderr, segments, peak }
}

/// Per replica: the column where the peak frequency's power is largest, the interface's mean position and its
/// spread over time.
pub fn peak_positions(d: &Done, bin: usize) -> Vec<(f64, f64, f64)> {
    d.replicas
        .iter()
        .zip(interface_positions(d))
        .map(|(r, (m, sd))| {
            let rep = &r.report;
            let x_peak = rep
                .welch_map
                .get(bin)
                .and_then(|row| (0..row.len()).max_by(|&a, &b| row[a].total_cmp(&row[b])).map(|j| rep.columns.x[j]));
            (x_peak.unwrap_or(f64::NAN), m, sd)
        })
        .collect()
}

/// The interface position's integrated autocorrelation time in time units, across replicas.
pub fn interface_time(d: &Done, plan: &Plan) -> Estimate {
    across(d.replicas.iter().map(|x| x.report.summary.interface.map_or(f64::NAN, |e| e.tau_int * plan.sample_every)))
}

/// Per replica, the interface's mean position and its standard deviation over the samples after equilibration.
pub fn interface_positions(d: &Done) -> Vec<(f64, f64)> {
    d.replicas
        .iter()
        .map(|r| {
            let xs: Vec<f64> = after(r, d.case.time.1).iter().map(|s| s.interface).filter(|x| x.is_finite()).collect();
            let m = mean(xs.iter().copied());
            (m, (xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / xs.len().max(1) as f64).sqrt())
        })
        .collect()
}

/// Time-averaged first cosine mode per replica (positive: denser on the left).
pub fn first_modes(d: &Done) -> Vec<f64> {
    d.replicas
        .iter()
        .map(|r| granular::observe::bed::BoxObserver::first_mode(&r.report.columns.scaled_density))
        .collect()
}

/// P(|u| > 3) from a histogram f(u) over bin centres u.
fn tail(u: &[f64], f: &[f64]) -> f64 {
    let du = u.get(1).zip(u.first()).map_or(f64::NAN, |(a, b)| a - b);
    u.iter().zip(f).filter(|(u, f)| u.abs() > 3.0 && f.is_finite()).map(|(_, f)| f * du).sum()
}

/// Sorted (x, case) pairs of the cases of one family.
fn family(r: &Reading, key: impl Fn(&Kind) -> Option<f64>) -> Vec<(f64, &Done)> {
    let mut v: Vec<(f64, &Done)> = r.done.iter().filter_map(|d| key(&d.case.kind).map(|x| (x, d))).collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// The ε scan including the reference (ε = 0.75).
pub fn epsilon_scan(r: &Reading) -> Vec<(f64, &Done)> {
    family(r, |k| match k {
        Kind::Epsilon(e) => Some(*e),
        Kind::Reference => Some(0.75),
        _ => None,
    })
}

/// The W scan including the reference (W = 624).
pub fn width_scan(r: &Reading) -> Vec<(f64, &Done)> {
    family(r, |k| match k {
        Kind::Width(w) => Some(*w),
        Kind::Reference => Some(PAPER_WIDTH),
        _ => None,
    })
}

/// The flux series.
pub fn flux_series(r: &Reading) -> Vec<(f64, &Done)> {
    family(r, |k| if let Kind::Flux(n) = k { Some(*n) } else { None })
}

/// Quarter-to-quarter change of the dense-region count per sample (coarsening shows as a decrease).
fn coarsening(d: &Done) -> Estimate {
    let from = d.case.time.1;
    let span = (d.case.time.0 - from) / 4.0;
    across(d.replicas.iter().map(|r| {
        let rows = after(r, from);
        let q = |lo: f64, hi: f64| mean(rows.iter().filter(|x| x.time >= lo && x.time < hi).map(|x| x.dense_regions));
        q(from + 3.0 * span, from + 4.0 * span + 1.0) - q(from, from + span)
    }))
}

fn order(d: &Done) -> Estimate {
    across(d.replicas.iter().map(|r| r.report.summary.order_parameter.mean))
}

fn fraction(d: &Done) -> Estimate {
    across(d.replicas.iter().map(|r| r.report.summary.separated_fraction.mean))
}

fn regions(d: &Done) -> Estimate {
    across(d.replicas.iter().map(|r| r.report.summary.regions.mean))
}

fn region_width(d: &Done) -> Estimate {
    across(d.replicas.iter().map(|r| r.report.summary.region_width.map_or(f64::NAN, |e| e.mean)))
}

/// The ε at which the separated fraction crosses ½, with the range from ± one standard error.
pub fn transition(r: &Reading) -> Option<(f64, f64, f64)> {
    let scan = epsilon_scan(r);
    let x: Vec<f64> = scan.iter().map(|s| s.0).collect();
    let f: Vec<Estimate> = scan.iter().map(|s| fraction(s.1)).collect();
    let at = |shift: f64| crossing(&x, &f.iter().map(|e| e.mean + shift * e.stderr.max(0.0)).collect::<Vec<_>>());
    let mid = at(0.0)?;
    Some((mid, at(1.0).unwrap_or(mid).min(mid), at(-1.0).unwrap_or(mid).max(mid)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use granular::stats::weighted_slope;

    /// F = N^b piecewise (b = 0.5 from 1 to 2, 1.5 from 2 to 4), 1% errors: the local exponents are those b, with
    /// errors √2 · 0.01/ln(N₂/N₁), in the order of N whatever the input's order.
    #[test]
    fn local_exponents_follow_the_steps_of_the_curve() {
        let est = |mean: f64| Estimate { mean, stderr: 0.01 * mean, tau_int: f64::NAN, samples: 4 };
        let f2 = 2f64.sqrt();
        let points = [(4.0, est(f2 * 2f64.powf(1.5))), (1.0, est(1.0)), (2.0, est(f2))];
        let local = local_exponents(&points);
        assert_eq!(local.iter().map(|l| (l.0, l.1)).collect::<Vec<_>>(), vec![(1.0, 2.0), (2.0, 4.0)]);
        for ((_, _, e), b) in local.iter().zip([0.5, 1.5]) {
            assert!((e.mean - b).abs() < 1e-12, "{e:?}");
            assert!((e.stderr - 2f64.sqrt() * 0.01 / 2f64.ln()).abs() < 1e-12, "{e:?}");
        }
    }

    #[test]
    fn binomial_p_values_are_exact() {
        // n = 4: P(k) = 1, 4, 6, 4, 1 over 16.
        assert_eq!(binomial_two_sided(2, 4), 1.0);
        assert!((binomial_two_sided(0, 4) - 2.0 / 16.0).abs() < 1e-15);
        assert!((binomial_two_sided(1, 4) - 10.0 / 16.0).abs() < 1e-15);
        // 20 of 20 on one side: 2 × 2⁻²⁰.
        assert!((binomial_two_sided(20, 20) - 2.0f64.powi(-19)).abs() < 1e-18);
    }

    #[test]
    fn crossing_interpolates_the_first_rise_through_a_half() {
        assert_eq!(crossing(&[0.1, 0.3, 0.5], &[0.0, 0.25, 0.75]), Some(0.4));
        assert_eq!(crossing(&[0.1, 0.3], &[0.6, 0.9]), None);
    }

    #[test]
    fn weighted_slope_recovers_a_power_law_and_inflates_for_scatter() {
        let x: Vec<f64> = [1.0f64, 2.0, 3.0, 4.0].iter().map(|n| n.ln()).collect();
        let y: Vec<f64> = x.iter().map(|l| 0.3 + 1.5 * l).collect();
        let (b, e) = weighted_slope(&x, &y, &[0.01; 4]);
        assert!((b - 1.5).abs() < 1e-12 && e > 0.0);
        // Points off the line by 10 error bars: the slope's error grows by √(χ²/dof).
        let bent = [y[0], y[1] + 0.1, y[2] - 0.1, y[3]];
        assert!(weighted_slope(&x, &bent, &[0.01; 4]).1 > 5.0 * e);
    }

    #[test]
    fn wall_temperature_interpolates_in_log_log() {
        // T_bed = T_w^0.9: the target 10 needs T_w = 10^(1/0.9).
        let points: Vec<(f64, f64)> = [5.0f64, 10.0, 20.0, 40.0].iter().map(|&t| (t, t.powf(0.9))).collect();
        let t = interpolate_wall_temperature(&points, 10.0);
        assert!((t - 10f64.powf(1.0 / 0.9)).abs() < 1e-9, "{t}");
        assert!((interpolate_wall_temperature(&[(2.0, 1.0)], 3.0) - 6.0).abs() < 1e-12);
    }

    #[test]
    fn a_liquid_g_has_a_minimum_below_and_a_second_peak_above_one() {
        let r: Vec<f64> = (0..100).map(|k| (k as f64 + 0.5) * 0.05).collect();
        let liquid: Vec<f64> = r
            .iter()
            .map(|&r| if r < 1.0 { 0.0 } else { 1.0 + 0.5 * (-(r - 1.0)).exp() * (6.0 * (r - 1.0)).cos() })
            .collect();
        let gas: Vec<f64> = r.iter().map(|&r| if r < 1.0 { 0.0 } else { 1.0 }).collect();
        let err = vec![0.01; 100];
        let s = structure(&r, &liquid, &err).unwrap();
        assert!(s.liquid_like() && (s.minimum.0 - 1.525).abs() < 0.06, "{:?} {:?}", s.minimum, s.second);
        assert!(!structure(&r, &gas, &err).unwrap().liquid_like());
    }
}
