//! The homogeneous cooling state's critical sizes against their closed forms, through both solvers: the 3 × 3
//! longitudinal matrix of `theory::cooling::homogeneous_modes` and the bed's own Chebyshev/QZ operator in its
//! cooling frame (`theory::cooling::collocation_critical_wavenumbers`, the solver that decides `theory map`).
//!
//! Criteria, written before the runs:
//! 1. Dilute limit (φ = 10⁻⁷, where the Enskog corrections are O(φ) < 10⁻⁶), α ∈ {0.5, 0.7, 0.9, 0.99}:
//!    k⊥ = n√(2πζ*/η*) and k∥ = n√(πζ*/(2(κ* − μ*))), i.e. k∥/k⊥ = √[(d − 1)η*/((d + 2)(κ* − μ*))] at d = 2
//!    (Brey, Ruiz-Montero & Cubero, Phys. Rev. E 60, 3150 (1999)), with the Boltzmann coefficients of Brey, Dufty,
//!    Kim & Santos (Phys. Rev. E 58, 4638 (1998)) in the first Sonine approximation (`reduced` at φ → 0, which
//!    kinetic.rs tests against their closed forms), within 10⁻⁵ relative (the solver's bisection is exact to
//!    10⁻¹⁵; its slopes are central differences of step 10⁻⁶). And k∥ < k⊥ at each α: the shear mode goes
//!    unstable first (the clustering box is the larger), as BRC99 find for the dilute gas.
//! 2. Enskog densities φ ∈ {0.1, 0.2, 0.3}, α ∈ {0.5, 0.7, 0.9}: k⊥² = ζn/(2η) and the singular-matrix condition
//!    k∥² = [(p/n) n∂ζ/∂n − p_n T∂ζ/∂T]/[p_n κ/n − (p/n) μ/T] (Garzó, Phys. Rev. E 72, 021106 (2005), written in
//!    this crate's variables: ζ ∝ n√T χ, so T∂ζ/∂T = ζ/2 and n∂ζ/∂n = ζ(1 + φ ∂_φ ln χ)), evaluated from GD99's
//!    reduced coefficients, within 10⁻⁵ relative. Garzó's published curves were not at hand: the check is the
//!    closed form, not his figures' numbers.
//! 3. The collocation path gives the same k⊥ and k∥ within 10⁻⁶ relative at every point of 2 and at the α of 1
//!    with φ = 10⁻⁴ (16 Chebyshev nodes resolve cos(πz/H) to 10⁻¹⁰; the root search, which never evaluates at
//!    the root's degeneracy, to about 10⁻⁸). At φ = 10⁻⁷ the critical column is 10⁷σ tall and the operator's
//!    entries span 10⁻¹⁵ to 1: it is not asked there.

use granular::theory::cooling::{collocation_critical_wavenumbers, homogeneous_critical_wavenumbers};
use granular::theory::kinetic::reduced;
use granular::theory::{area_fraction, contact_value};
use std::f64::consts::PI;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a / b - 1.0).abs() < tol
}

#[test]
fn dilute_critical_sizes_are_the_boltzmann_closed_forms() {
    let phi = 1e-7;
    let n = phi / area_fraction(1.0);
    for alpha in [0.5, 0.7, 0.9, 0.99] {
        // BDKS's coefficients: `reduced` at φ → 0 is pinned to their closed forms by kinetic.rs's own test.
        let r = reduced(alpha, phi);
        let (zeta, eta, kappa, mu) = (r.cooling, r.shear, r.conductivity, r.mu);
        let shear = n * (2.0 * PI * zeta / eta).sqrt();
        let cluster = n * (PI * zeta / (2.0 * (kappa - mu))).sqrt();
        let (k_perp, k_par) = homogeneous_critical_wavenumbers(alpha, phi).unwrap();
        let (c_perp, c_par) = collocation_critical_wavenumbers(alpha, 1e-4).unwrap();
        let (h_perp, h_par) = homogeneous_critical_wavenumbers(alpha, 1e-4).unwrap();
        eprintln!(
            "dilute α = {alpha}: k⊥/n = {:.6} (closed form {:.6}), k∥/n = {:.6} ({:.6}); L∥/L⊥ = {:.4}",
            k_perp / n,
            shear / n,
            k_par / n,
            cluster / n,
            k_perp / k_par
        );
        assert!(close(k_perp, shear, 1e-5) && close(k_par, cluster, 1e-5), "α = {alpha}");
        assert!(k_par < k_perp, "α = {alpha}: the clustering mode must need the larger box");
        assert!(close(c_perp, h_perp, 1e-6) && close(c_par, h_par, 1e-6), "α = {alpha}: {c_perp} {c_par}");
    }
}

#[test]
fn enskog_critical_sizes_are_the_singular_matrix_condition() {
    for phi in [0.1, 0.2, 0.3] {
        for alpha in [0.5, 0.7, 0.9] {
            let n = phi / area_fraction(1.0);
            let r = reduced(alpha, phi);
            let h = 1e-6;
            let slope = |f: &dyn Fn(f64) -> f64| (f(phi + h) - f(phi - h)) / (2.0 * h);
            // p* = p/(nT) and φ ∂_φ p*, the density slope of ζ* (∝ χ), and the closed forms with T = 1,
            // η₀ = 1/(2√π), κ₀ = 4η₀, ζ = 2√π n ζ*.
            let p_slope = phi * slope(&|f| reduced(alpha, f).pressure);
            let chi_slope = phi * slope(&|f| contact_value(f).ln());
            let shear = n * (2.0 * PI * r.cooling / r.shear).sqrt();
            let numerator = r.pressure * (1.0 + chi_slope) - 0.5 * (r.pressure + p_slope);
            let denominator = (r.pressure + p_slope) * r.conductivity - r.pressure * r.mu;
            let cluster = n * (PI * r.cooling * numerator / denominator).sqrt();
            let (k_perp, k_par) = homogeneous_critical_wavenumbers(alpha, phi).unwrap();
            let (c_perp, c_par) = collocation_critical_wavenumbers(alpha, phi).unwrap();
            eprintln!(
                "Enskog φ = {phi}, α = {alpha}: L⊥ = {:.3}σ ({:.3}), L∥ = {:.3}σ ({:.3}); collocation {:.3}σ, {:.3}σ",
                2.0 * PI / k_perp,
                2.0 * PI / shear,
                2.0 * PI / k_par,
                2.0 * PI / cluster,
                2.0 * PI / c_perp,
                2.0 * PI / c_par
            );
            assert!(close(k_perp, shear, 1e-5) && close(k_par, cluster, 1e-5), "φ = {phi}, α = {alpha}");
            assert!(close(c_perp, k_perp, 1e-6) && close(c_par, k_par, 1e-6), "φ = {phi}, α = {alpha}");
        }
    }
}

/// Elastic discs have no critical size: both are reported as NaN (stable at every size).
#[test]
fn elastic_gas_is_stable_at_every_size() {
    let (a, b) = homogeneous_critical_wavenumbers(1.0, 0.2).unwrap();
    let (c, d) = collocation_critical_wavenumbers(1.0, 0.2).unwrap();
    assert!(a.is_nan() && b.is_nan() && c.is_nan() && d.is_nan());
}
