//! The criteria as data: one table of the thresholds that the verdicts apply ([`THRESHOLDS`]) and the text the
//! report prints before its tables ([`criteria`]), written from that table so the two cannot disagree.

use granular::observe::bed::{COLUMN_BIN, DENSE_THRESHOLD, DILUTE_THRESHOLD, MIN_REGION_BINS, SMOOTH_BINS};
use granular::theory::mapping::PAPER_NU0;

/// Every number a verdict compares against.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thresholds {
    /// A replica separates when at least this fraction of its samples hold a dense region.
    pub replica_fraction: f64,
    /// A case separates when at least this fraction of its replicas do …
    pub case_separates: f64,
    /// … and is uniform when at most this fraction do.
    pub case_uniform: f64,
    /// Claim 1: the interval of ε in which the transition must lie.
    pub transition_band: [f64; 2],
    /// Claim 2: regions per sample at the largest width above W = 624's by more than this many combined
    /// standard errors …
    pub width_regions_sigmas: f64,
    /// … and the region width within this factor of W = 624's.
    pub width_factor: f64,
    /// Claim 4: the range (r ∈ (lo, hi]) searched for g's first minimum.
    pub g_minimum_range: [f64; 2],
    /// Claim 4: the first minimum below 1 and the second peak above 1 by more than this many standard errors.
    pub g_sigmas: f64,
    /// Claim 5: the dilute kurtosis within this of 3, the dense one above 3 by more than this …
    pub kurtosis_margin: f64,
    /// … and by more than this many standard errors.
    pub kurtosis_sigmas: f64,
    /// Claim 7: the bins searched for a peak, ω ≤ this.
    pub spectrum_search: f64,
    /// Claim 7: significant below this p.
    pub spectrum_p: f64,
    /// Claim 7: resolved at this many bins from zero or more.
    pub spectrum_bins: usize,
    /// Claim 7: the radian frequency's interval, in units of 10⁻⁴.
    pub spectrum_band_e4: [f64; 2],
    /// Claim 7: the power's largest column within max(this × the interface's s.d., [`Thresholds::interface_floor`])
    /// of the interface …
    pub interface_sds: f64,
    /// … in σ.
    pub interface_floor: f64,
    /// Claim 8: every local exponent above ½ by more than this many standard errors (below ½: not reproduced).
    pub flux_sigmas: f64,
    /// Claims 9, 10, 11: consistent (constant, zero, unbiased) when p is at least this.
    pub consistent_p: f64,
    /// Claim 12: ν₀ and h within this relative distance of ν° and T_ref/g …
    pub homogeneous_tolerance: f64,
    /// … decided only when both relative standard errors are below this.
    pub homogeneous_decided: f64,
}

/// The thresholds of every verdict.
pub const THRESHOLDS: Thresholds = Thresholds {
    replica_fraction: 0.5,
    case_separates: 0.75,
    case_uniform: 0.25,
    transition_band: [0.2, 0.4],
    width_regions_sigmas: 2.0,
    width_factor: 2.0,
    g_minimum_range: [1.05, 1.9],
    g_sigmas: 3.0,
    kurtosis_margin: 0.3,
    kurtosis_sigmas: 3.0,
    spectrum_search: 0.01,
    spectrum_p: 0.01,
    spectrum_bins: 3,
    spectrum_band_e4: [2.0, 8.0],
    interface_sds: 2.0,
    interface_floor: 20.0,
    flux_sigmas: 3.0,
    consistent_p: 0.01,
    homogeneous_tolerance: 0.15,
    homogeneous_decided: 0.05,
};

impl Thresholds {
    /// Claim 7's frequency interval in radians per unit time.
    pub fn spectrum_band(&self) -> std::ops::RangeInclusive<f64> {
        self.spectrum_band_e4[0] * 1e-4..=self.spectrum_band_e4[1] * 1e-4
    }
}

/// ½, ¼ and ¾ as the report writes them; other fractions as decimals.
fn fraction(x: f64) -> String {
    match x {
        0.5 => "½".into(),
        0.25 => "¼".into(),
        0.75 => "¾".into(),
        _ => x.to_string(),
    }
}

/// The criteria as the report states them, every threshold from [`THRESHOLDS`]: the definitions, then one line
/// per claim.
pub fn criteria() -> String {
    definitions() + "\n" + &claims()
}

/// What a dense region is, when a replica and a case separate, and what the numbers are.
fn definitions() -> String {
    let t = THRESHOLDS;
    let replica = if t.replica_fraction == 0.5 { "half".to_string() } else { fraction(t.replica_fraction) };
    format!(
        "\
- **Dense region** (one definition throughout): Ñ(x) = N_x/N − 1 in {col}σ columns, smoothed by a ±{smooth}σ \
boxcar; a column is dense where the smoothed Ñ exceeds +{dense} (dilute below −{dilute}), and a dense region is a run \
of at least {run} dense columns ({run_width}σ). For uniformly random discs at N = 1 the smoothed Ñ has a standard \
deviation of ≈ 0.15.
- **A replica separates** when at least {replica} of its samples after equilibration hold a dense region. **A case \
separates** (\"yes\") when at least {yes} of its replicas do, does not (\"no\") when at most {no} do, and is \"mixed\" \
otherwise.
- Every number is the mean over replicas ± the standard error across replicas, unless the row says otherwise.",
        col = COLUMN_BIN,
        smooth = SMOOTH_BINS as f64 * COLUMN_BIN,
        dense = DENSE_THRESHOLD,
        dilute = DILUTE_THRESHOLD,
        run = MIN_REGION_BINS,
        run_width = MIN_REGION_BINS as f64 * COLUMN_BIN,
        yes = fraction(t.case_separates),
        no = fraction(t.case_uniform),
    )
}

/// Each claim's criterion.
fn claims() -> String {
    let t = THRESHOLDS;
    let percent = |x: f64| format!("{}%", (100.0 * x).round());
    format!(
        "\
- **1 (transition):** reproduced when the lowest ε does not separate, ε = 0.75 does, and the ε at which the \
replica-mean fraction of separated samples crosses ½ (linear interpolation; the range from the mean ± one \
standard error) lies in [{t1a}, {t1b}].
- **2 (widths):** reproduced when the smallest width does not separate, the largest does, the number of dense \
regions per sample at the largest width exceeds that at W = 624 by more than {w_sig} combined standard errors, and \
the mean region width at the largest W is within a factor {w_fac} of that at W = 624.
- **4 (g(r), 0.05σ bins, y < 4σ):** liquid-like when g has a first minimum in r ∈ ({g_lo}, {g_hi}] below 1 and a \
second peak in the next σ above 1, each by more than {g_sig} standard errors; reproduced when the dense g(r) is \
liquid-like and the dilute one is not.
- **5 (f(u_x)):** reproduced when the dilute kurtosis is within {k_m} of the Gaussian 3 and the dense kurtosis \
exceeds 3 by more than {k_m} and by more than {k_sig} standard errors.
- **6 (bases):** a thermal base (at T_w = T_ref and at the matched temperature) is judged by whether its bed's \
lateral correlation length grows with the box, not by the region detector (which counts dense-looking patches of \
a stable bed too): ξ, the Ornstein–Zernike length of the column counts' structure factor averaged over the \
replicas that give one, at W = 624 and the plan's other thermal widths; ξ grows when ξ(W₂)/ξ(W₁) ≥ √(W₂/W₁) \
between the smallest and largest width (halfway, in logarithm, between a fixed length and one proportional to the \
box) and by more than {c_sig} combined standard errors, undecided when at either width at most half the replicas \
give a length. Reproduced when neither thermal bed's ξ grows and the flux-weighted stochastic base separates (the \
region detector: it is the paper's own observation); not reproduced when either grows or the stochastic base does \
not separate.
- **7 (interface spectrum):** the Welch spectra of Ñ(x, t) (Hann window, half-overlapping segments, summed over \
x) averaged over replicas; the highest peak against a Lorentzian (red-noise) background fitted without it, \
tested with χ²₂ₘ/(2M) for M segments in all and a Bonferroni factor for the bins searched (ω ≤ {s_search}). \
Reproduced when the peak is significant (p < {s_p}), resolved (at least {s_bins} bins from zero), at a radian \
frequency in [{s_lo}, {s_hi}] × 10⁻⁴, and in more than half of the replicas its power is largest within \
max({i_sd} s.d., {i_floor}σ) of the interface's mean position.
- **8 (side-wall flux):** N varied at the e and wall drive of Nσ = 1; the local exponent d ln F/d ln N between \
successive Nσ (error from the two points' relative errors); reproduced when every local exponent exceeds ½ by more \
than {f_sig} standard errors, not reproduced when any lies below ½ by more than {f_sig}, undecided otherwise. (The \
claim is local, faster than √N; one power law fitted over Nσ = 1…4 is reported beside it with its χ²/dof. Earlier \
reports judged b − ½ of that fit against {f_sig} of its errors, which a rejected fit cannot decide.)
- **9 (levels fixed):** the dense and dilute levels in four successive windows after equilibration (each window \
the replica mean, error from the replicas' block errors) agree with a constant: χ² p ≥ {p} for both.
- **10 (zero net flux):** the net horizontal particle flux across vertical lines at x = W/8 … 7W/8 (the \
time average of Σ v_x over the discs in a ±5σ band, replicas combined with their block errors) is consistent \
with zero: χ² p ≥ {p} over the 7 lines. Over a long record continuity forces this (the flux is the change of \
the discs to one side, over the time); the same flux split below and above y = 4σ is reported beside it, where \
opposite signs reveal a circulation that the whole-column flux hides.
- **11 (left–right symmetry):** over every separating replica at W = 624, the sign of the first cosine mode of \
the time-averaged Ñ (positive: denser on the left); no bias when the two-sided binomial p ≥ {p}.
- **12 (homogeneous state):** the uniform bed at ε = 0.2 against the dilute isothermal profile that defines the \
paper's parameters, ν(z) = ν° e^{{−gz/T_ref}}: a least-squares fit of ln ν over 1 ≤ z ≤ 2 T_ref/g per replica gives \
the base area fraction ν₀ and the scale height h; reproduced when ν₀ is within {h_tol} of ν° = {nu0} and h within \
{h_tol} of T_ref/g (the mapping's own approximation: the bed's temperature is T_ref only to the extent kinetic \
theory says), decided when both relative standard errors are below {h_dec}. Hydrostatic balance with the \
hard-disc equation of state, p = n T Z(φ) (Kolafa–Rottner Z) against the weight W(z) = g ∫_z^∞ n above, is \
reported beside it as the largest |p/W − 1| over 1 ≤ z ≤ 3 T_ref/g.",
        t1a = t.transition_band[0],
        t1b = t.transition_band[1],
        w_sig = t.width_regions_sigmas,
        w_fac = t.width_factor,
        g_lo = t.g_minimum_range[0],
        g_hi = t.g_minimum_range[1],
        g_sig = t.g_sigmas,
        k_m = t.kurtosis_margin,
        k_sig = t.kurtosis_sigmas,
        s_search = t.spectrum_search,
        s_p = t.spectrum_p,
        s_bins = t.spectrum_bins,
        s_lo = t.spectrum_band_e4[0],
        s_hi = t.spectrum_band_e4[1],
        i_sd = t.interface_sds,
        i_floor = t.interface_floor,
        f_sig = t.flux_sigmas,
        c_sig = super::correlation::SIGMAS,
        p = t.consistent_p,
        nu0 = PAPER_NU0,
        h_tol = percent(t.homogeneous_tolerance),
        h_dec = percent(t.homogeneous_decided),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_criteria_carry_every_threshold() {
        let text = criteria();
        for needle in [
            "in 2σ columns, smoothed by a ±20σ boxcar",
            "exceeds +0.4 (dilute below −0.25)",
            "at least 10 dense columns (20σ)",
            "at least half of its samples",
            "at least ¾ of its replicas do, does not (\"no\") when at most ¼ do",
            "lies in [0.2, 0.4]",
            "by more than 2 combined standard errors",
            "within a factor 2 of that",
            "r ∈ (1.05, 1.9] below 1",
            "each by more than 3 standard errors",
            "within 0.3 of the Gaussian 3",
            "(ω ≤ 0.01)",
            "(p < 0.01), resolved (at least 3 bins from zero), at a radian frequency in [2, 8] × 10⁻⁴",
            "max(2 s.d., 20σ)",
            "every local exponent exceeds ½ by more than 3 standard errors",
            "any lies below ½ by more than 3",
            "χ² p ≥ 0.01 for both",
            "binomial p ≥ 0.01",
            "ν° e^{−gz/T_ref}",
            "within 15% of ν° = 0.077",
            "below 5%",
        ] {
            assert!(text.contains(needle), "the criteria lack {needle:?}:\n{text}");
        }
        assert_eq!(THRESHOLDS.spectrum_band(), 2e-4..=8e-4);
    }
}
