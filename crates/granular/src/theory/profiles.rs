//! Laterally uniform beds under gravity (g = m = σ = 1): the dilute isothermal profile that defines the paper's
//! parameters, hydrostatic balance with the hard-disc equation of state, and the side-wall collision rate it
//! implies.

use super::eos::{area_fraction, density_at_pressure, pressure};

/// The dilute isothermal (barometric) area fraction ν(z) = ν₀ e^{−z/T} at height `z` above the base.
pub fn dilute_area_fraction(z: f64, nu0: f64, t: f64) -> f64 {
    nu0 * (-z / t).exp()
}

/// The weight above the middle of each of a profile's bins of height `dz`: W_k = Σ_{j>k} n_j dz + ½ n_k dz
/// (non-finite densities count as empty bins).
///
/// ```
/// use granular::theory::profiles::weight_above;
/// assert_eq!(weight_above(&[2.0, 1.0, f64::NAN], 0.5), vec![1.0, 0.25, 0.0]);
/// ```
pub fn weight_above(n: &[f64], dz: f64) -> Vec<f64> {
    let mut above = vec![0.0; n.len()];
    let mut acc = 0.0;
    for k in (0..n.len()).rev() {
        let nk = if n[k].is_finite() { n[k] } else { 0.0 };
        above[k] = acc + 0.5 * nk * dz;
        acc += nk * dz;
    }
    above
}

/// The area fraction that hydrostatic balance p(n, T) = W gives at temperature `t` under a weight `weight`
/// (NaN where `t` or the weight is not positive).
pub fn hydrostatic_area_fraction(weight: f64, t: f64) -> f64 {
    if !(t.is_finite() && t > 0.0 && weight > 0.0) {
        return f64::NAN;
    }
    area_fraction(density_at_pressure(weight, t))
}

/// The collisions per unit time with one side wall of a column with density `n` and temperature `t` per bin of
/// height `dy`: a wall's collision rate per unit length is p/√(2π m T) with p = n Z(φ) T, so
/// F = Σ n Z(φ) √(T/2π) dy over the bins with a positive density.
pub fn side_wall_rate(n: &[f64], t: &[f64], dy: f64) -> f64 {
    n.iter()
        .zip(t)
        .filter(|(n, t)| n.is_finite() && t.is_finite() && **n > 0.0)
        .map(|(&n, &t)| pressure(n, 1.0) * (t / std::f64::consts::TAU).sqrt() * dy)
        .sum()
}

/// The integrated pressure P = ∫ p dz of a laterally uniform isothermal column of `n_per_width` discs per unit
/// width at temperature `t` under gravity g = 1, with the hard-disc equation of state locally (hydrostatic balance
/// dp/dz = −n, so dz = −dp/n and P = ∫₀^N p / n(p) dp; midpoint rule in 4000 steps). In an elastic column in
/// equilibrium p_xx = p_yy, so this is also the side walls' force: N T for an ideal gas, N T + (π/4) N² to the
/// second virial order.
///
/// ```
/// use granular::theory::profiles::isothermal_column_pressure;
/// let (n, t) = (1e-3, 10.0);
/// let second = n * t + std::f64::consts::FRAC_PI_4 * n * n;
/// assert!((isothermal_column_pressure(n, t) / second - 1.0).abs() < 1e-6);
/// ```
pub fn isothermal_column_pressure(n_per_width: f64, t: f64) -> f64 {
    const STEPS: usize = 4000;
    let dp = n_per_width / STEPS as f64;
    (0..STEPS)
        .map(|k| {
            let p = (k as f64 + 0.5) * dp;
            p / density_at_pressure(p, t) * dp
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An isothermal barometric column n(z) = (N/T) e^{−z/T} (unit weight per disc): its weight above z is
    /// N e^{−z/T} = n T, so hydrostatic balance with the hard-disc EOS returns the column less the excluded-area
    /// correction, n_h/n = 1/Z(φ_h): with Z = 1 + 2φ + (2 + C₂)φ² + O(φ³) (Kolafa–Rottner's C₂ = 1.128) and
    /// φ_h = φ(1 − 2φ + …), n_h/n = 1 − 2φ + (6 − C₂)φ² + O(φ³).
    #[test]
    fn hydrostatic_balance_returns_the_barometric_column_in_the_dilute_limit() {
        let (big_n, t, dz) = (0.05, 10.0, 0.01);
        let z: Vec<f64> = (0..20_000).map(|k| (k as f64 + 0.5) * dz).collect();
        let n: Vec<f64> = z.iter().map(|z| big_n / t * (-z / t).exp()).collect();
        let w = weight_above(&n, dz);
        for k in [0, 500, 2000] {
            let (phi, ideal) = (hydrostatic_area_fraction(w[k], t), area_fraction(n[k]));
            let second = 1.0 - 2.0 * ideal + (6.0 - 1.12801775) * ideal * ideal;
            assert!((phi / ideal - second).abs() < ideal * ideal, "z = {}: {phi} vs {ideal}", z[k]);
            assert!(
                (dilute_area_fraction(z[k], area_fraction(big_n / t), t) / area_fraction(n[k]) - 1.0).abs() < 1e-12
            );
        }
        // At p = 1, T = 1 the ideal gas would hold n = 1 (φ = 0.785); the hard-disc EOS gives far less.
        let phi = hydrostatic_area_fraction(1.0, 1.0);
        assert!(phi < 0.5 && phi > 0.2, "{phi}");
        assert!((pressure(phi / std::f64::consts::FRAC_PI_4, 1.0) - 1.0).abs() < 1e-9);
        assert!(hydrostatic_area_fraction(0.0, 1.0).is_nan() && hydrostatic_area_fraction(1.0, -1.0).is_nan());
    }
}
