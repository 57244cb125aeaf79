//! The linear modes of the homogeneous cooling state of smooth inelastic discs (d = 2, GD99 transport of
//! [`kinetic`](super::kinetic)), the stability solver's textbook check.
//!
//! **Derivation.** With m = 1 and d/2 = 1, the energy balance is n ∂ₜT = −∇·q − p∇·u − ζ(n, T) n T, with
//! q = −κ∇T − μ∇n. The base is uniform and at rest, cooling by Haff's law ∂ₜT₀ = −ζ₀T₀. Write n = n₀(1 + ñ),
//! T = T₀(1 + θ), u = √T₀ v (a Fourier mode e^{ikx}, u∥ = i v), and measure time by dτ = √T₀ dt; at the instant
//! T₀ = 1 the linearised equations are
//!
//! ∂τ ñ = k v,
//! ∂τ v = −k p_n ñ − k (p_T T/n) θ − (η + λ)k² v/n + ζ v/2,
//! ∂τ θ = −(μk²/T + n ∂ζ/∂n) ñ + (p/nT) k v − (κk²/n + T ∂ζ/∂T) θ,
//!
//! and the shear mode is s⊥ = ζ/2 − ηk²/n. The ζv/2 is v's own scaling (√T₀ falls as ζ/2). In the θ row,
//! linearising the loss gives −∂(ζnT)/∂n n₁ = −(ζT₀ + nT₀∂ζ/∂n) n₁, and the left side's n₁∂ₜT₀ = −ζ₀T₀n₁
//! cancels its ζT₀n₁: only n ∂ζ/∂n ñ is left (the derivative of the cooling *rate*, not of the energy loss);
//! likewise θ's scaling (+ζθ) leaves T ∂ζ/∂T θ of the loss's temperature derivative. In the dilute limit
//! n ∂ζ/∂n = ζ and T ∂ζ/∂T = ζ/2.
//!
//! **Critical sizes.** The shear mode crosses zero at k⊥² = ζn/(2η). A real longitudinal root crosses zero where
//! the matrix is singular, det = k²[p_n b_T − (p_T T/n) b_n] = 0 with b_n, b_T the θ row's ñ and θ entries:
//! k∥² = [(p/n) n∂ζ/∂n − p_n T∂ζ/∂T] / [p_n κ/n − (p/n) μ/T] (Garzó, Phys. Rev. E 72, 021106 (2005), in this
//! notation; in the dilute limit k∥/k⊥ = √[(d − 1)η*/((d + 2)(κ* − μ*))], Brey, Ruiz-Montero & Cubero, Phys.
//! Rev. E 60, 3150 (1999)). A periodic box of side L is unstable once 2π/L < k.
//!
//! **The collocation path.** The same modes come out of the bed's Chebyshev/QZ operator
//! ([`stability::column_modes`](super::stability::column_modes)) in its cooling frame: a uniform column
//! between two smooth insulating walls at z = 0, H, with no gravity and k = 0, has the modes of the uniform gas at
//! K = lπ/H (U ∝ cos for shear, N, Θ ∝ cos and W ∝ sin for the longitudinal triple), so its l = 1 modes cross zero
//! where the periodic box 2H does.

use super::TheoryError;
use super::column::{Column, Profile};
use super::eigen::{Dense, eigenvalues};
use super::eos::area_fraction;
use super::kinetic::{pressure_and_slopes, transport};
use super::stability::{Frame, Top, column_modes};
use crate::types::BaseLaw;

/// The slopes of the cooling rate, (n ∂ζ/∂n, T ∂ζ/∂T), by central differences of step 10⁻⁶.
fn cooling_slopes(alpha: f64, n: f64, t: f64) -> (f64, f64) {
    let zeta = |n: f64, t: f64| transport(alpha, n, t).cooling;
    let (hn, ht) = (1e-6 * n, 1e-6 * t);
    ((zeta(n + hn, t) - zeta(n - hn, t)) / 2e-6, (zeta(n, t + ht) - zeta(n, t - ht)) / 2e-6)
}

/// The linear modes of a uniform gas of restitution `alpha` at number density `n` in the cooling frame (the
/// module's equations at T₀ = 1; for α = 1 plain time at T = 1): the shear mode s⊥ and the three longitudinal
/// (density, velocity, temperature) modes as (real, imaginary) growth rates, largest real part first.
pub fn homogeneous_modes(alpha: f64, n: f64, wavenumber: f64) -> Result<(f64, [(f64, f64); 3]), TheoryError> {
    let t = 1.0;
    let tr = transport(alpha, n, t);
    let (p, pn, pt) = pressure_and_slopes(alpha, n, t);
    let (zeta_n, zeta_t) = cooling_slopes(alpha, n, t);
    let k = wavenumber;
    let zeta = tr.cooling;
    let shear = 0.5 * zeta - tr.shear * k * k / n;
    let m = [
        [0.0, k, 0.0],
        [-k * pn, -(tr.shear + tr.bulk) * k * k / n + 0.5 * zeta, -k * pt * t / n],
        [-tr.mu * k * k / t - zeta_n, p * k / (n * t), -tr.conductivity * k * k / n - zeta_t],
    ];
    let mut s = eigenvalues(&Dense::from_fn(3, 3, |i, j| m[i][j]))?;
    s.sort_by(|p, q| q.0.total_cmp(&p.0));
    Ok((shear, [s[0], s[1], s[2]]))
}

/// The critical wavenumbers (k⊥, k∥) of the homogeneous cooling state at restitution α and area fraction φ from
/// [`homogeneous_modes`]: k⊥ = √(ζn/2η), and k∥ where the largest real longitudinal growth rate crosses zero
/// (bisection, the bracket grown from k⊥ until the growth is negative). NaN where a mode is stable at every k
/// (elastic discs).
pub fn homogeneous_critical_wavenumbers(alpha: f64, phi: f64) -> Result<(f64, f64), TheoryError> {
    let n = phi / area_fraction(1.0);
    let tr = transport(alpha, n, 1.0);
    if tr.cooling <= 0.0 {
        return Ok((f64::NAN, f64::NAN));
    }
    let shear = (tr.cooling * n / (2.0 * tr.shear)).sqrt();
    let growth = |k: f64| homogeneous_modes(alpha, n, k).map(|m| m.1[0].0);
    Ok((shear, crossing(&growth, 1e-6 * shear, shear)?))
}

/// Where `growth` falls through zero: from `lo` (which must grow), the upper end doubled from `start` until it
/// decays, then 100 bisections. NaN if `lo` does not grow or no decaying end is found in 60 doublings.
fn crossing(growth: &dyn Fn(f64) -> Result<f64, TheoryError>, lo: f64, start: f64) -> Result<f64, TheoryError> {
    if growth(lo)? <= 0.0 {
        return Ok(f64::NAN);
    }
    let (mut lo, mut hi) = (lo, start);
    let mut doublings = 0;
    while growth(hi)? > 0.0 {
        (lo, hi) = (hi, 2.0 * hi);
        doublings += 1;
        if doublings > 60 {
            return Ok(f64::NAN);
        }
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if growth(mid)? > 0.0 { lo = mid } else { hi = mid }
    }
    Ok(0.5 * (lo + hi))
}

/// A uniform column (no gravity) of density `n` at T = 1 between insulating smooth walls 0 and `height`.
fn uniform_column(alpha: f64, n: f64, height: f64) -> (Column, Profile) {
    let still = BaseLaw::Moving { speed: 0.0, sinusoid: false, flux_weighted: false, restitution: 1.0 };
    let col = Column { restitution: alpha, discs_per_width: n * height, gravity: 0.0, base: still, jump: true };
    let rows = 401;
    let z: Vec<f64> = (0..rows).map(|j| j as f64 * 1.01 * height / (rows - 1) as f64).collect();
    let tr = transport(alpha, n, 1.0);
    let profile = Profile {
        n: vec![n; rows],
        phi: vec![area_fraction(n); rows],
        t: vec![1.0; rows],
        p: vec![tr.pressure; rows],
        q: vec![0.0; rows],
        mean_free_path: vec![1.0; rows],
        scale_height: vec![f64::INFINITY; rows],
        z,
    };
    (col, profile)
}

/// How closely `f` on the nodes `z` follows `g(πz/H)` (|⟨f − f̄, g⟩| / ‖f − f̄‖‖g‖ with trapezoid weights; 1:
/// exactly), its mean f̄ removed if `centred`: the l = 0 neutral mode (a uniform density change) is degenerate with
/// an l = 1 longitudinal mode at its crossing, and the eigensolver may return any mix of the two.
fn likeness(z: &[f64], f: &[f64], g: fn(f64) -> f64, height: f64, centred: bool) -> f64 {
    let weight = |i: usize| {
        let lo = if i > 0 { z[i] - z[i - 1] } else { 0.0 };
        let hi = if i + 1 < z.len() { z[i + 1] - z[i] } else { 0.0 };
        0.5 * (lo + hi)
    };
    let mean = if centred {
        (0..z.len()).map(|i| weight(i) * f[i]).sum::<f64>() / (0..z.len()).map(weight).sum::<f64>()
    } else {
        0.0
    };
    let (mut fg, mut ff, mut gg) = (0.0, 0.0, 0.0);
    for i in 0..z.len() {
        let (w, fi, gi) = (weight(i), f[i] - mean, g(std::f64::consts::PI * z[i] / height));
        fg += w * fi * gi;
        ff += w * fi * fi;
        gg += w * gi * gi;
    }
    if ff > 0.0 { fg.abs() / (ff * gg).sqrt() } else { 0.0 }
}

/// The l = 1 modes of a walled uniform column (no gravity, density `n`, T = 1, insulating smooth walls) at k = 0,
/// from the Chebyshev/QZ operator in its cooling frame on `nodes + 1` nodes: (the shear mode's growth rate, the
/// largest real growth rate of the longitudinal triple), both at K = π/`height`.
pub fn collocation_modes(alpha: f64, n: f64, height: f64, nodes: usize) -> Result<(f64, f64), TheoryError> {
    let (col, profile) = uniform_column(alpha, n, height);
    let modes = column_modes(&col, &profile, 0.0, (nodes, height), Top::Wall, Frame::Cooling)?;
    let cos = f64::cos;
    let largest = |v: &[f64]| v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    // The shear mode is the l = 1 U shape that carries the most U: near its crossing it is degenerate with the
    // neutral modes, which then carry a trace of it (any of them has s ≈ 0 there).
    let shear = modes
        .iter()
        .filter(|m| likeness(&m.z, &m.u, cos, height, false) > 0.999)
        .max_by(|a, b| largest(&a.u).total_cmp(&largest(&b.u)))
        .map_or(f64::NEG_INFINITY, |m| m.s.0);
    // The longitudinal triple: no U, and N or Θ of the l = 1 shape.
    let longitudinal = modes
        .iter()
        .filter(|m| {
            largest(&m.u) < 1e-6
                && (likeness(&m.z, &m.density, cos, height, true) > 0.999
                    || likeness(&m.z, &m.temperature, cos, height, true) > 0.999)
        })
        .map(|m| m.s.0)
        .fold(f64::NEG_INFINITY, f64::max);
    if !(shear.is_finite() && longitudinal.is_finite()) {
        return Err(TheoryError::NoSolution(format!(
            "the walled column of height {height} at α = {alpha}, n = {n} shows no l = 1 shear and longitudinal mode"
        )));
    }
    Ok((shear, longitudinal))
}

/// [`homogeneous_critical_wavenumbers`] through the bed's Chebyshev/QZ solver ([`collocation_modes`] on 16
/// nodes, which resolve cos(πz/H) to 10⁻¹⁰): the column heights H at which its l = 1 shear and longitudinal modes cross zero, as k = π/H, each
/// searched in [k/2, 2k] about the 3 × 3 answer k (regula falsi, Illinois variant, to about 10⁻⁸ relative; a bracket
/// without a sign change is an error, not a silent answer).
pub fn collocation_critical_wavenumbers(alpha: f64, phi: f64) -> Result<(f64, f64), TheoryError> {
    let n = phi / area_fraction(1.0);
    if transport(alpha, n, 1.0).cooling <= 0.0 {
        return Ok((f64::NAN, f64::NAN));
    }
    let at = |k: f64| collocation_modes(alpha, n, std::f64::consts::PI / k, 16);
    let (k_shear, k_cluster) = homogeneous_critical_wavenumbers(alpha, phi)?;
    let shear = root(&|k| at(k).map(|m| m.0), 0.5 * k_shear, 2.0 * k_shear)?;
    let cluster = root(&|k| at(k).map(|m| m.1), 0.5 * k_cluster, 2.0 * k_cluster)?;
    Ok((shear, cluster))
}

/// The root of `f` in [`lo`, `hi`] by regula falsi (Illinois variant), finished by a secant through two points
/// on either side of the root where |f| is 10⁻⁴ of its size at the ends (the root then to about 10⁻⁸ of k): at
/// the root itself an l = 1 mode is degenerate with the neutral l = 0 ones and its eigenvector cannot be told
/// from theirs, so the solver is never asked there.
fn root(f: &dyn Fn(f64) -> Result<f64, TheoryError>, lo: f64, hi: f64) -> Result<f64, TheoryError> {
    let (mut a, mut b) = (lo, hi);
    let (mut fa, mut fb) = (f(a)?, f(b)?);
    if fa * fb >= 0.0 || (fa * fb).is_nan() {
        return Err(TheoryError::NoSolution(format!(
            "no sign change of the growth rate between k = {lo:.6e} ({fa:.3e}) and {hi:.6e} ({fb:.3e})"
        )));
    }
    let scale = fa.abs().max(fb.abs());
    let (mut true_a, mut true_b) = (fa, fb);
    let mut side = 0;
    for _ in 0..100 {
        let c = (a * fb - b * fa) / (fb - fa);
        let c = if c > a && c < b { c } else { 0.5 * (a + b) };
        let fc = f(c)?;
        if fc.abs() < 1e-4 * scale {
            let d = c - 2.0 * fc * (b - a) / (true_b - true_a);
            let fd = f(d)?;
            return Ok(c - fc * (d - c) / (fd - fc));
        }
        if (fc < 0.0) == (fa < 0.0) {
            (a, fa, true_a) = (c, fc, fc);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            (b, fb, true_b) = (c, fc, fc);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Err(TheoryError::NoSolution(format!("no root of the growth rate found in [{lo:.6e}, {hi:.6e}]")))
}

/// A periodic box side from a critical wavenumber: 2π/k (NaN stays NaN: stable at every size).
pub fn critical_side(k: f64) -> f64 {
    std::f64::consts::TAU / k
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The uniform elastic gas: at small K the modes are s = ±icK − ΓK² (sound), −D_T K² (heat),
    /// −νK² (shear), with c² = p_n + p p_T/n² (= 2T for the ideal gas), ν = η/n, D_T = κ/(n c_p), c_p = 2 and
    /// Γ = ½[(η + λ)/n + (γ − 1) D_T], γ = 2 in the dilute limit (Landau & Lifshitz, Fluid Mechanics §79–80).
    #[test]
    fn uniform_elastic_gas_has_sound_heat_and_shear_modes() {
        let n = 1e-3;
        let k = 1e-5;
        let tr = transport(1.0, n, 1.0);
        let (shear, longitudinal) = homogeneous_modes(1.0, n, k).unwrap();
        assert!((shear / (-tr.shear / n * k * k) - 1.0).abs() < 1e-9);
        let d_t = tr.conductivity / (2.0 * n);
        let gamma = 0.5 * ((tr.shear + tr.bulk) / n + d_t);
        let c = 2.0f64.sqrt() * (1.0 + std::f64::consts::FRAC_PI_4 * n).sqrt();
        let sound = longitudinal.iter().find(|s| s.1 > 0.0).unwrap();
        let heat = longitudinal.iter().find(|s| s.1 == 0.0).unwrap();
        assert!((sound.1 / (c * k) - 1.0).abs() < 2e-3, "{sound:?} vs c = {c}");
        assert!((sound.0 / (-gamma * k * k) - 1.0).abs() < 2e-2, "{sound:?} vs Γ = {gamma}");
        assert!((heat.0 / (-d_t * k * k) - 1.0).abs() < 2e-2, "{heat:?} vs D_T = {d_t}");
    }

    /// At k = 0 a uniform perturbation evolves by the cooling law alone: the scaled velocity grows as ζ/2, a
    /// density change is neutral, a temperature change decays as −T∂ζ/∂T = −ζ/2 (ζ ∝ √T) — exact for any
    /// transport, so the θ row must carry n∂ζ/∂n and T∂ζ/∂T, not the energy loss's slopes.
    #[test]
    fn uniform_perturbations_follow_haffs_law() {
        for (alpha, n) in [(0.9, 1e-4), (0.7, 0.3)] {
            let zeta = transport(alpha, n, 1.0).cooling;
            let (_, s) = homogeneous_modes(alpha, n, 0.0).unwrap();
            for (got, expected) in s.iter().zip([0.5 * zeta, 0.0, -0.5 * zeta]) {
                assert!((got.0 - expected).abs() < 1e-6 * zeta && got.1 == 0.0, "α = {alpha}: {s:?}");
            }
        }
    }

    /// The assembled column operator on a uniform gas (g = 0, n = 0.3, T = 1) between two smooth insulating
    /// walls z = 0, L, elastic (steady frame) and inelastic (cooling frame): its modes are exactly N, U, Θ ∝
    /// cos(lπz/L), W ∝ sin(lπz/L), so every eigenvalue must be a mode of the uniform gas at K² = k² + (lπ/L)²
    /// — the shear mode and the roots of the longitudinal system, computed independently by
    /// [`homogeneous_modes`].
    #[test]
    fn uniform_gas_between_walls_has_the_homogeneous_modes() {
        let (n, length, k) = (0.3, 10.0, 0.7);
        for (alpha, frame) in [(1.0, Frame::Steady), (0.8, Frame::Cooling)] {
            let (col, profile) = uniform_column(alpha, n, length);
            let modes = column_modes(&col, &profile, k, (40, length), Top::Wall, frame).unwrap();
            for l in 0..4 {
                let big_k = (k * k + (l as f64 * std::f64::consts::PI / length).powi(2)).sqrt();
                let (shear, longitudinal) = homogeneous_modes(alpha, n, big_k).unwrap();
                let mut expected = longitudinal.to_vec();
                if l > 0 {
                    expected.push((shear, 0.0));
                }
                for e in expected {
                    let found = modes
                        .iter()
                        .any(|m| (m.s.0 - e.0).abs() + (m.s.1.abs() - e.1.abs()).abs() < 1e-6 * (1.0 + e.0.abs()));
                    let first: Vec<_> = modes.iter().take(12).map(|m| m.s).collect();
                    assert!(found, "α = {alpha}, l = {l}: {e:?} not among {first:?}");
                }
            }
        }
    }
}
