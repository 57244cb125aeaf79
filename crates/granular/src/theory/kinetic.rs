//! Navier–Stokes transport of smooth inelastic hard discs at the Enskog level: Garzó & Dufty, Phys. Rev. E 59,
//! 5895 (1999) ("GD99"), Sec. IV, taken in d = 2 in the first Sonine approximation, with the contact value χ(φ)
//! of the project's Kolafa–Rottner equation of state ([`contact_value`]). Units σ = m = k_B = 1.
//!
//! The reduced coefficients (starred) are in units of the dilute elastic ones: η₀ = (1/2σ)√(mT/π), κ₀ = 4η₀/m
//! (d(d+2)/(2(d−1)) η₀/m in d = 2), ν₀ = nT/η₀; heat flux q = −κ∇T − μ∇n with μ = (T/n) κ₀ μ*.
//! The equation numbers of GD99 are not quoted: the paper was not at hand when this was written. Every
//! expression is instead checked in both limits GD99 must reduce to — e → 1: the elastic Enskog values of hard
//! discs (Gass, J. Chem. Phys. 54, 1898, 1971); φ → 0: the Boltzmann values of Brey, Dufty, Kim & Santos, Phys.
//! Rev. E 58, 4638 (1998), whose μ* is re-derived in this module's tests from the Sonine moments. One term is
//! simplified and says so: the collisional-transfer source of μ_k (∝ φχ(1+α)α(1−α)) is kept without its
//! a₂ correction.

use super::eos::contact_value;
use std::f64::consts::PI;

/// The fourth cumulant of the homogeneous cooling state, a₂ = 16(1−α)(1−2α²)/(9 + 24d − α(41 − 8d) + 30α²(1−α))
/// at d = 2 (van Noije & Ernst, Granular Matter 1, 57, 1998).
///
/// ```
/// use granular::theory::kinetic::sonine_a2;
/// assert_eq!(sonine_a2(1.0), 0.0);
/// assert!((sonine_a2(0.9) + 0.02686).abs() < 1e-5);
/// ```
pub fn sonine_a2(alpha: f64) -> f64 {
    16.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha) / (57.0 - 25.0 * alpha + 30.0 * alpha * alpha * (1.0 - alpha))
}

/// The reduced Navier–Stokes coefficients of GD99 at d = 2 for restitution α and area fraction φ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reduced {
    /// p* = p/(nT) = 1 + (1+α)φχ.
    pub pressure: f64,
    /// ζ* = ζ/ν₀ = ½χ(1−α²)(1 + 3a₂/16).
    pub cooling: f64,
    /// η* = η/η₀ = η_k*[1 + ½(1+α)φχ] + ½γ*.
    pub shear: f64,
    /// γ* = λ/η₀ (bulk viscosity) = (8/π)φ²χ(1+α)(1 − a₂/16).
    pub bulk: f64,
    /// κ* = κ/κ₀ = κ_k*[1 + ¾(1+α)φχ] + (2/π)φ²χ(1+α)(1 + 7a₂/16).
    pub conductivity: f64,
    /// μ* = nμ/(Tκ₀) = μ_k*[1 + ¾(1+α)φχ].
    pub mu: f64,
}

/// GD99's reduced coefficients at d = 2, with the kinetic parts
/// η_k* = [1 − ¼(1+α)(1−3α)φχ]/(ν_η* − ζ*/2), ν_η* = (3/8)χ(7/3 − α)(1+α)(1 + 7a₂/16),
/// κ_k* = ½[1 + 2a₂ + (3/8)φχ(1+α)²(2α − 1 + a₂(1+α))]/(ν_κ* − 2ζ*),
/// ν_κ* = ½(1+α)χ[½ + (15/8)(1−α) + (14 − 6α)a₂/512],
/// μ_k* = 2[(1 + φ∂_φ ln χ)ζ*κ_k* + ½a₂ − (3/8)φχ(1+α)(1 + ½φ∂_φ ln χ)α(1−α)]/(2ν_κ* − 3ζ*).
///
/// ```
/// use granular::theory::kinetic::reduced;
/// // Elastic discs at φ = 0.3: Gass's η/η₀ = 1/χ + 2φ + (1 + 8/π)φ²χ.
/// let (phi, chi) = (0.3, granular::theory::contact_value(0.3));
/// let r = reduced(1.0, phi);
/// assert!((r.shear - (1.0 / chi + 2.0 * phi + (1.0 + 8.0 / std::f64::consts::PI) * phi * phi * chi)).abs() < 1e-12);
/// assert_eq!(r.cooling, 0.0);
/// ```
pub fn reduced(alpha: f64, phi: f64) -> Reduced {
    let chi = contact_value(phi);
    let c = phi * chi;
    let a2 = sonine_a2(alpha);
    let dlnchi = phi * log_derivative_of_contact_value(phi);
    let cooling = 0.5 * chi * (1.0 - alpha * alpha) * (1.0 + 3.0 * a2 / 16.0);
    let nu_eta = 0.375 * chi * (7.0 / 3.0 - alpha) * (1.0 + alpha) * (1.0 + 7.0 * a2 / 16.0);
    let eta_k = (1.0 - 0.25 * (1.0 + alpha) * (1.0 - 3.0 * alpha) * c) / (nu_eta - 0.5 * cooling);
    let bulk = 8.0 / PI * phi * c * (1.0 + alpha) * (1.0 - a2 / 16.0);
    let nu_kappa = 0.5 * (1.0 + alpha) * chi * (0.5 + 15.0 / 8.0 * (1.0 - alpha) + (14.0 - 6.0 * alpha) * a2 / 512.0);
    let kappa_k = 0.5 * (1.0 + 2.0 * a2 + 0.375 * c * (1.0 + alpha).powi(2) * (2.0 * alpha - 1.0 + a2 * (1.0 + alpha)))
        / (nu_kappa - 2.0 * cooling);
    let mu_k = 2.0
        * ((1.0 + dlnchi) * cooling * kappa_k + 0.5 * a2
            - 0.375 * c * (1.0 + alpha) * (1.0 + 0.5 * dlnchi) * alpha * (1.0 - alpha))
        / (2.0 * nu_kappa - 3.0 * cooling);
    let transfer = 1.0 + 0.75 * (1.0 + alpha) * c;
    Reduced {
        pressure: 1.0 + (1.0 + alpha) * c,
        cooling,
        shear: eta_k * (1.0 + 0.5 * (1.0 + alpha) * c) + 0.5 * bulk,
        bulk,
        conductivity: kappa_k * transfer + 2.0 / PI * phi * c * (1.0 + alpha) * (1.0 + 7.0 * a2 / 16.0),
        mu: mu_k * transfer,
    }
}

/// ∂ ln χ/∂φ of [`contact_value`], by a central difference of step 10⁻⁶ (one-sided near φ = 0).
pub fn log_derivative_of_contact_value(phi: f64) -> f64 {
    let h = 1e-6;
    let lo = (phi - h).max(1e-12);
    (contact_value(phi + h).ln() - contact_value(lo).ln()) / (phi + h - lo)
}

/// The dimensional transport of discs at number density `n` and temperature `t` (σ = m = 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transport {
    /// Pressure p = nT p*.
    pub pressure: f64,
    /// Cooling rate ζ (dT/dt = −ζT in a homogeneous state).
    pub cooling: f64,
    /// Shear viscosity η.
    pub shear: f64,
    /// Bulk viscosity λ.
    pub bulk: f64,
    /// Thermal conductivity κ.
    pub conductivity: f64,
    /// Density-gradient heat coefficient μ.
    pub mu: f64,
}

/// [`reduced`] made dimensional: η₀ = ½√(T/π), ν₀ = nT/η₀, κ₀ = 4η₀, μ = (T/n)κ₀μ*.
///
/// ```
/// use granular::theory::kinetic::transport;
/// // The dilute cooling rate is √π (1−α²)(1 + 3a₂/16) n √T (χ → 1).
/// let tr = transport(0.9, 1e-7, 4.0);
/// let a2 = granular::theory::kinetic::sonine_a2(0.9);
/// let expected = std::f64::consts::PI.sqrt() * 0.19 * (1.0 + 3.0 * a2 / 16.0) * 1e-7 * 2.0;
/// assert!((tr.cooling / expected - 1.0).abs() < 1e-6);
/// ```
pub fn transport(alpha: f64, n: f64, t: f64) -> Transport {
    let r = reduced(alpha, super::eos::area_fraction(n));
    let eta0 = 0.5 * (t / PI).sqrt();
    let nu0 = n * t / eta0;
    let kappa0 = 4.0 * eta0;
    Transport {
        pressure: n * t * r.pressure,
        cooling: nu0 * r.cooling,
        shear: eta0 * r.shear,
        bulk: eta0 * r.bulk,
        conductivity: kappa0 * r.conductivity,
        mu: t / n * kappa0 * r.mu,
    }
}

/// The pressure p = nT[1 + (1+α)φχ] of inelastic discs (GD99's p*; the elastic limit is Kolafa–Rottner's Z).
pub fn inelastic_pressure(alpha: f64, n: f64, t: f64) -> f64 {
    let phi = super::eos::area_fraction(n);
    n * t * (1.0 + (1.0 + alpha) * phi * contact_value(phi))
}

/// [`inelastic_pressure`] and its derivatives (∂p/∂n at fixed T by a central difference of step 10⁻⁷ n,
/// ∂p/∂T = p/T at fixed n).
pub fn pressure_and_slopes(alpha: f64, n: f64, t: f64) -> (f64, f64, f64) {
    let h = 1e-7 * n.max(1e-12);
    let value = inelastic_pressure(alpha, n, t);
    let below = (n - h).max(0.0);
    (value, (inelastic_pressure(alpha, n + h, t) - inelastic_pressure(alpha, below, t)) / (n + h - below), value / t)
}

/// The number density at which inelastic discs of restitution `alpha` at temperature `t` have pressure `p`:
/// Newton's method from the ideal gas n = p/T, kept inside a bisection bracket on n ∈ [0, 1.0] (φ ≤ 0.785,
/// below the fit's freezing region) and stopped at a relative change of 10⁻¹³.
pub fn density_at_pressure(alpha: f64, p: f64, t: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    let mut n = (p / t).min(0.5);
    for _ in 0..100 {
        let (value, slope, _) = pressure_and_slopes(alpha, n, t);
        if value < p {
            lo = n
        } else {
            hi = n
        }
        let mut next = n - (value - p) / slope;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - n).abs() <= 1e-13 * n {
            return next;
        }
        n = next;
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Elastic limit at several densities: Gass's Enskog values for hard discs (first Sonine),
    /// η/η₀ = 1/χ + 2φ + (1 + 8/π)φ²χ, λ/η₀ = (16/π)φ²χ, κ/κ₀ = 1/χ + 3φ + (9/4 + 4/π)φ²χ, ζ = μ = 0, and
    /// p* = Z of Kolafa–Rottner.
    #[test]
    fn elastic_limit_is_the_enskog_hard_disc_fluid() {
        for phi in [1e-4, 0.1, 0.3, 0.5, 0.65] {
            let chi = contact_value(phi);
            let r = reduced(1.0, phi);
            let eta = 1.0 / chi + 2.0 * phi + (1.0 + 8.0 / PI) * phi * phi * chi;
            let kappa = 1.0 / chi + 3.0 * phi + (2.25 + 4.0 / PI) * phi * phi * chi;
            assert!((r.shear / eta - 1.0).abs() < 1e-12, "φ = {phi}: η* {} vs {eta}", r.shear);
            assert!((r.conductivity / kappa - 1.0).abs() < 1e-12, "φ = {phi}: κ* {} vs {kappa}", r.conductivity);
            assert!((r.bulk - 16.0 / PI * phi * phi * chi).abs() < 1e-12);
            assert!((r.pressure - super::super::eos::kolafa_rottner(phi)).abs() < 1e-12);
            assert_eq!((r.cooling, r.mu), (0.0, 0.0));
        }
    }

    /// Dilute limit (φ → 0) against the Boltzmann values of the first Sonine approximation (Brey, Dufty, Kim &
    /// Santos 1998, d = 2): η* = 1/(ν_η* − ζ*/2), κ* = ½(1 + 2a₂)/(ν_κ* − 2ζ*), and μ* from the moment
    /// equations of the Chapman–Enskog solution. Projecting [−ζT∂_T + L]B − ζA = −Vf − T∂_V f on ½V²V gives
    /// (ν_κ − 3ζ/2) n μ = ζTκ + ½ n(d+2)T² a₂, i.e. μ* = (ζ*κ* + ½a₂)/(ν_κ* − 3ζ*/2) (the a₂ term is the fourth
    /// moment ⟨V⁴⟩ = d(d+2)T²(1 + a₂) of the cooling state, the only source a density gradient has).
    #[test]
    fn dilute_limit_is_the_boltzmann_granular_gas() {
        for alpha in [0.5, 0.7, 0.9, 0.99] {
            let r = reduced(alpha, 1e-9);
            let a2 = sonine_a2(alpha);
            let zeta = 0.5 * (1.0 - alpha * alpha) * (1.0 + 3.0 * a2 / 16.0);
            let nu_eta = 0.375 * (7.0 / 3.0 - alpha) * (1.0 + alpha) * (1.0 + 7.0 * a2 / 16.0);
            let nu_kappa = 0.5 * (1.0 + alpha) * (0.5 + 15.0 / 8.0 * (1.0 - alpha) + (14.0 - 6.0 * alpha) * a2 / 512.0);
            let kappa = 0.5 * (1.0 + 2.0 * a2) / (nu_kappa - 2.0 * zeta);
            let mu = (zeta * kappa + 0.5 * a2) / (nu_kappa - 1.5 * zeta);
            let close = |a: f64, b: f64| (a - b).abs() < 1e-6 * b.abs().max(1e-3);
            assert!(close(r.cooling, zeta) && close(r.shear, 1.0 / (nu_eta - 0.5 * zeta)), "α = {alpha}");
            assert!(close(r.conductivity, kappa) && close(r.mu, mu), "α = {alpha}: {r:?}");
            assert!(r.pressure - 1.0 < 1e-8);
        }
        // The cooling rate grows as 1 − α², and the heat flux coefficients with dissipation (BDKS's Fig. 2).
        let (a, b) = (reduced(0.9, 1e-9), reduced(0.7, 1e-9));
        assert!(b.conductivity > a.conductivity && b.mu > a.mu && a.mu > 0.0);
    }

    #[test]
    fn density_at_pressure_inverts_the_inelastic_pressure() {
        for (alpha, n, t) in [(0.57, 0.6, 3.0), (0.9, 0.01, 20.0), (1.0, 0.8, 1.0), (0.8, 1e-9, 30.0)] {
            let (p, pn, pt) = pressure_and_slopes(alpha, n, t);
            assert!((density_at_pressure(alpha, p, t) / n - 1.0).abs() < 1e-10);
            assert!(pn > 0.0 && (pt - p / t).abs() < 1e-12);
        }
    }
}
