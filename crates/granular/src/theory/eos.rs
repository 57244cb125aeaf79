//! The hard-disc equation of state (σ = m = 1): the compressibility factor, the contact value of the pair
//! distribution it implies, the pressure of a local density and temperature, and its inverse.

/// The hard-disc compressibility factor Z = PA/(NT) at area fraction φ: the Kolafa & Rottner fit
/// Z = Σ Cᵢ xⁱ, x = φ/(1 − φ) (Mol. Phys. 104, 3435, 2006).
///
/// ```
/// use granular::theory::kolafa_rottner;
/// assert!((kolafa_rottner(0.3) - 2.06326).abs() < 1e-5);
/// assert!((kolafa_rottner(0.5) - 4.10636).abs() < 1e-5);
/// ```
pub fn kolafa_rottner(phi: f64) -> f64 {
    1.0 + phi / (1.0 - phi) * excess_over_x(phi)
}

/// (Z − 1)/x of the Kolafa–Rottner fit, Σ_{i≥1} Cᵢ x^{i−1}: the contact value without the cancellation of
/// Z − 1 at small φ.
fn excess_over_x(phi: f64) -> f64 {
    const C: [(i32, f64); 14] = [
        (1, 2.0),
        (2, 1.12801775),
        (3, 0.00181895291),
        (4, -0.0526134737),
        (5, 0.0504960168),
        (6, -0.0325537792),
        (7, 0.0134578632),
        (8, 0.00140888182),
        (9, -0.00834273601),
        (10, 0.00694127367),
        (11, -0.00262254723),
        (12, 0.000355746352),
        (22, -5.24672938e-9),
        (57, 5.88054639e-23),
    ];
    let x = phi / (1.0 - phi);
    C.iter().map(|&(i, c)| c * x.powi(i - 1)).sum()
}

/// The largest area fraction the pressure is evaluated at: the fit diverges at φ = 1, and a measured profile may
/// hold a bin above close packing (≈ 0.907) by noise; pressures there are capped at this φ.
pub const PHI_CAP: f64 = 0.9;

/// Area fraction of number density `n` (discs of unit diameter): φ = π n / 4.
pub fn area_fraction(n: f64) -> f64 {
    std::f64::consts::FRAC_PI_4 * n
}

/// The contact value of the pair distribution χ(φ) = g(σ⁺), from Z = 1 + 2φχ (2D, the virial route).
///
/// ```
/// use granular::theory::contact_value;
/// // The dilute limit is 1; Henderson's χ = (1 − 7φ/16)/(1 − φ)² is within 1% of the fit at φ = 0.3.
/// assert!((contact_value(1e-9) - 1.0).abs() < 1e-6);
/// let henderson = (1.0 - 7.0 * 0.3 / 16.0) / 0.49;
/// assert!((contact_value(0.3) / henderson - 1.0).abs() < 0.01);
/// ```
pub fn contact_value(phi: f64) -> f64 {
    excess_over_x(phi) / (2.0 * (1.0 - phi))
}

/// The pressure p = n T Z(φ) of discs at number density `n` and temperature `t` (φ capped at [`PHI_CAP`]).
pub fn pressure(n: f64, t: f64) -> f64 {
    n * t * kolafa_rottner(area_fraction(n).min(PHI_CAP))
}

/// The number density whose pressure at temperature `t` is `p` (bisection of [`pressure`] on n ∈ [0, 1.14],
/// the density of φ = 0.9, to 60 halvings).
///
/// ```
/// use granular::theory::{density_at_pressure, pressure};
/// let n = density_at_pressure(pressure(0.4, 3.0), 3.0);
/// assert!((n - 0.4).abs() < 1e-12);
/// ```
pub fn density_at_pressure(p: f64, t: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.14);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if pressure(mid, t) < p { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}
