//! The hydrodynamic base state of a driven bed: a steady, laterally uniform column of inelastic discs under
//! gravity with the Navier–Stokes transport of [`kinetic`](super::kinetic) (GD99, d = 2),
//!
//! dp/dz = −n g,  dq/dz = −ζ n T,  q = −κ dT/dz − μ dn/dz,
//!
//! with the base's law at z = 0 (a wall temperature, or the energy flux a moving wall gives a Maxwellian gas at
//! the base's density and temperature) and q → 0 at the open top. It is solved in the weight coordinate
//! m(z) = ∫_z^∞ n dz' (p = g m, m = N at the base), where the open top is m → 0 and the mass is fixed exactly:
//! dT/dm = (q/n − μg/p_n)/(κ − μ p_T/p_n), dq/dm = ζT, dz/dm = −1/n, shot from the top (q = 0 at m = 10⁻⁵ N) on
//! the top temperature until the base condition holds.

use super::TheoryError;
use super::eos::area_fraction;
use super::kinetic::{density_at_pressure, pressure_and_slopes, transport};
use crate::types::BaseLaw;

/// A laterally uniform bed: restitution, discs per unit width, gravity, and the base's law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Column {
    /// Restitution α of the disc–disc collisions.
    pub restitution: f64,
    /// Discs per unit width N (Nσ monolayers).
    pub discs_per_width: f64,
    /// Gravity g.
    pub gravity: f64,
    /// The base at z = 0.
    pub base: BaseLaw,
    /// For a thermal base: its kinetic flux law (a temperature jump) rather than T(0) = T_w.
    pub jump: bool,
}

/// The solved profile, from the base up (one row per integration node).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Profile {
    /// Height above the base.
    pub z: Vec<f64>,
    /// Number density.
    pub n: Vec<f64>,
    /// Area fraction φ = πn/4.
    pub phi: Vec<f64>,
    /// Temperature.
    pub t: Vec<f64>,
    /// Pressure p = g m.
    pub p: Vec<f64>,
    /// Upward heat flux.
    pub q: Vec<f64>,
    /// Mean free path λ = 1/(2√2 n χ).
    pub mean_free_path: Vec<f64>,
    /// Density scale height H = |d ln n/dz|⁻¹.
    pub scale_height: Vec<f64>,
}

/// Whether a local Knudsen number λ/H is hydrodynamic: the mean free path below half the scale height.
pub fn hydrodynamic(knudsen: f64) -> bool {
    knudsen < 0.5
}

impl Profile {
    /// Density and temperature at height `z` (linear interpolation; `None` outside the profile).
    pub fn at(&self, z: f64) -> Option<(f64, f64)> {
        let k = self.z.partition_point(|&x| x <= z);
        if k == 0 || k == self.z.len() {
            return None;
        }
        let w = (z - self.z[k - 1]) / (self.z[k] - self.z[k - 1]);
        Some((self.n[k - 1] + w * (self.n[k] - self.n[k - 1]), self.t[k - 1] + w * (self.t[k] - self.t[k - 1])))
    }

    /// The local Knudsen number at height `z`: mean free path over density scale height (+∞ for an empty
    /// profile). The fluxes' first neglected terms (Burnett order) are smaller than Navier–Stokes' by a factor
    /// of order Kn.
    pub fn knudsen(&self, z: f64) -> f64 {
        if self.z.is_empty() {
            return f64::INFINITY;
        }
        let k = self.z.partition_point(|&x| x <= z).min(self.z.len() - 1);
        self.mean_free_path[k] / self.scale_height[k]
    }

    /// The CSV the `theory profile` command writes: `z,n,phi,T,p,q,mean_free_path,scale_height`.
    pub fn csv(&self) -> String {
        let mut s = String::from("z,n,phi,T,p,q,mean_free_path,scale_height\n");
        for k in 0..self.z.len() {
            s += &format!(
                "{},{},{},{},{},{},{},{}\n",
                self.z[k],
                self.n[k],
                self.phi[k],
                self.t[k],
                self.p[k],
                self.q[k],
                self.mean_free_path[k],
                self.scale_height[k]
            );
        }
        s
    }
}

/// Integration nodes, uniform in ln m from the top to the base.
const NODES: usize = 1200;
/// The top of the integration, m_top = TOP · N: above it lies 10⁻⁵ of the mass, in the dilute layer where the
/// μ term makes the Navier–Stokes temperature grow as a power of 1/m (T ∝ m^{−μ*/(κ*−μ*)} in the dilute limit).
const TOP: f64 = 1e-5;

/// The number density of disc centres in contact with a wall under a gas of density `n` and temperature `t`:
/// n_w = p/T, the wall's contact theorem (the momentum the wall receives per unit time and length, n_w T, must
/// carry the gas's normal stress p). It is n in the dilute limit and n(1 + (1 + α)φχ) at finite density: the
/// contact value χ, not the bulk density, sets how often discs meet the wall.
pub fn wall_contact_density(alpha: f64, n: f64, t: f64) -> f64 {
    super::kinetic::inelastic_pressure(alpha, n, t) / t
}

/// The energy per unit time and length a base gives a gas at temperature `t0` whose contact density at the
/// wall is `contact` ([`wall_contact_density`]; negative: the gas loses energy to it). For a moving wall, an
/// incoming disc of normal speed c (flux n_w c g(c) dc, g the Maxwellian of the normal velocity) meets the wall
/// at velocity U and leaves at U + e_w(c + U), gaining ΔE = ½[((1+e_w)U + e_w c)² − c²]; U is a sinusoid's
/// velocity at a phase weighted by the relative speed max(0, c + U) (flux weighting) or drawn plainly among
/// U > −c (midpoint rules: 480 speeds up to 7√T₀ and 256 phases). A thermal wall re-emits each incoming disc
/// (mean energy 3T₀/2 for a Maxwellian in 2D) with mean energy 3T_w/2: Q = (3/2) n_w √(T₀/2π) (T_w − T₀), the
/// kinetic boundary condition that implies a temperature jump T₀ < T_w wherever heat flows into the bed.
pub fn base_energy_flux(base: &BaseLaw, contact: f64, t0: f64) -> f64 {
    let BaseLaw::Moving { speed, sinusoid, flux_weighted, restitution: e } = *base else {
        let BaseLaw::Thermal { temperature } = *base else { unreachable!("two kinds of base law") };
        return 1.5 * contact * (t0 / std::f64::consts::TAU).sqrt() * (temperature - t0);
    };
    let phases: Vec<f64> = if sinusoid {
        (0..256).map(|j| speed * (std::f64::consts::PI * (j as f64 + 0.5) / 256.0).cos()).collect()
    } else {
        vec![speed]
    };
    let (steps, top) = (480, 7.0 * t0.sqrt());
    let dc = top / steps as f64;
    let mut total = 0.0;
    for i in 0..steps {
        let c = (i as f64 + 0.5) * dc;
        let density = (-c * c / (2.0 * t0)).exp() / (std::f64::consts::TAU * t0).sqrt();
        let (mut weight, mut gained) = (0.0, 0.0);
        for &u in &phases {
            let w = if flux_weighted {
                (c + u).max(0.0)
            } else if c + u > 0.0 {
                1.0
            } else {
                0.0
            };
            weight += w;
            gained += w * 0.5 * (((1.0 + e) * u + e * c).powi(2) - c * c);
        }
        if weight > 0.0 {
            total += c * density * gained / weight * dc;
        }
    }
    contact * total
}

/// The energy per unit time and length the base gives the bed whose hydrodynamic fields at the wall are `n0`,
/// `t0`: the two-stream wall law. At the wall the distribution is two half-Maxwellians, the discs coming down at
/// T_in and those the base sends up at T_out, in equal fluxes (n_in √T_in = n_out √T_out, no mass crosses the
/// wall). The base acts on the incoming half alone: each disc gains G(T_in) on average (from
/// [`base_energy_flux`]), so (3/2) T_out = (3/2) T_in + G; a thermal wall re-emits at T_out = T_w. The
/// hydrodynamic temperature at the wall is the mixture's, T₀ = (n_in T_in + n_out T_out)/(n_in + n_out), which
/// equal fluxes make the geometric mean √(T_in T_out), and its density the contact density
/// n_w = (n_in + n_out)/2 ([`wall_contact_density`]). So T_in solves T_in (T_in + 2G(T_in)/3) = T₀²,
/// n_in = 2n_w/(1 + √(T_in/T_out)), and Q = n_in √(T_in/2π) G. Evaluating the base at T₀ instead (the incoming
/// half at the mixture's temperature) overstates T_in wherever heat flows into the bed and understates the input
/// at a given T₀: for a thermal wall it doubles the temperature jump at small jumps. With no heat flow
/// (T_out = T_in) both are the same.
pub fn base_input(base: &BaseLaw, alpha: f64, n0: f64, t0: f64) -> f64 {
    let contact = wall_contact_density(alpha, n0, t0);
    let (t_in, t_out) = match *base {
        BaseLaw::Thermal { temperature } => (t0 * t0 / temperature, temperature),
        BaseLaw::Moving { .. } => {
            let gain = |t: f64| base_energy_flux(base, 1.0, t) / (t / std::f64::consts::TAU).sqrt();
            // T_in = √(G²/9 + T₀²) − G/3 at the current G; G varies slowly with T_in, so this converges fast.
            let mut t_in = t0;
            for _ in 0..100 {
                let g = gain(t_in);
                let next = (g * g / 9.0 + t0 * t0).sqrt() - g / 3.0;
                let done = (next - t_in).abs() <= 1e-13 * t0;
                t_in = next;
                if done {
                    break;
                }
            }
            (t_in, t0 * t0 / t_in)
        }
    };
    base_energy_flux(base, 2.0 * contact / (1.0 + (t_in / t_out).sqrt()), t_in)
}

/// Integrate from the top at temperature `t_top` down to the base; the rows run from the top down.
fn integrate(col: &Column, t_top: f64) -> Option<Vec<[f64; 4]>> {
    let (alpha, g) = (col.restitution, col.gravity);
    let m_base = col.discs_per_width;
    let (s0, s1) = ((TOP * m_base).ln(), m_base.ln());
    let ds = (s1 - s0) / (NODES - 1) as f64;
    // y = (T, q); derivative in s = ln m.
    let rhs = |s: f64, y: [f64; 2]| -> Option<([f64; 2], f64)> {
        let m = s.exp();
        let (t, q) = (y[0], y[1]);
        if !(t.is_finite() && t > 0.0) {
            return None;
        }
        let n = density_at_pressure(alpha, g * m, t);
        if n.is_nan() || n <= 0.0 || area_fraction(n) > 0.78 {
            return None;
        }
        let tr = transport(alpha, n, t);
        let (_, p_n, p_t) = pressure_and_slopes(alpha, n, t);
        let t_m = (q / n - tr.mu * g / p_n) / (tr.conductivity - tr.mu * p_t / p_n);
        Some(([m * t_m, m * tr.cooling * t], n))
    };
    let mut rows = Vec::with_capacity(NODES);
    let mut y = [t_top, 0.0];
    for k in 0..NODES {
        let s = s0 + k as f64 * ds;
        let (k1, n) = rhs(s, y)?;
        rows.push([s.exp(), y[0], y[1], n]);
        if k + 1 == NODES {
            break;
        }
        let step = |y: [f64; 2], d: [f64; 2], h: f64| [y[0] + h * d[0], y[1] + h * d[1]];
        let k2 = rhs(s + 0.5 * ds, step(y, k1, 0.5 * ds))?.0;
        let k3 = rhs(s + 0.5 * ds, step(y, k2, 0.5 * ds))?.0;
        let k4 = rhs(s + ds, step(y, k3, ds))?.0;
        for i in 0..2 {
            y[i] += ds / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    Some(rows)
}

/// The base condition's residual of an integration: q − Q(n_w, T₀), or T₀ − T_w for a thermal wall without
/// a temperature jump.
fn residual(col: &Column, rows: &[[f64; 4]]) -> f64 {
    let [_, t0, q0, n0] = rows[rows.len() - 1];
    match col.base {
        BaseLaw::Thermal { temperature } if !col.jump => t0 - temperature,
        ref law => q0 - base_input(law, col.restitution, n0, t0),
    }
}

/// Solve the column: the Illinois variant of regula falsi on ln A, A the amplitude of the dilute top's
/// asymptote T = A (m/N)^{−β}, β = μ*/(κ* − μ*) at φ → 0, over A ∈ [10⁻³, 10⁵]·gN, to a bracket of 10⁻¹³ in
/// ln A; a failed integration counts as too cold (it fails where the base would be packed) and is bisected
/// past. An error names what could not be solved.
pub fn solve(col: &Column) -> Result<Profile, TheoryError> {
    if !(col.discs_per_width > 0.0 && col.gravity > 0.0 && (0.0..=1.0).contains(&col.restitution)) {
        return Err(TheoryError::Domain(format!("a column needs N > 0, g > 0 and 0 ≤ α ≤ 1 (got {col:?})")));
    }
    let dilute = super::kinetic::reduced(col.restitution, 1e-12);
    if dilute.mu >= dilute.conductivity {
        return Err(TheoryError::Domain(format!(
            "at α = {} the dilute μ* = {:.3} is not below κ* = {:.3}: the Navier–Stokes column has no top where q → 0",
            col.restitution, dilute.mu, dilute.conductivity
        )));
    }
    let top_factor = TOP.powf(-dilute.mu / (dilute.conductivity - dilute.mu));
    let scale = col.gravity * col.discs_per_width;
    // The residual at ln A, and whether the integration got through.
    let f = |x: f64| integrate(col, x.exp() * top_factor).map_or((-1.0, false), |rows| (residual(col, &rows), true));
    let (mut lo, mut hi) = ((1e-3 * scale).ln(), (1e5 * scale).ln());
    let (mut f_lo, mut f_hi) = (f(lo), f(hi));
    if f_lo.0 >= 0.0 || f_hi.0.is_nan() || f_hi.0 <= 0.0 {
        return Err(TheoryError::NoSolution(format!(
            "no top temperature in [{:.3e}, {:.3e}] meets the base condition of {col:?}",
            lo.exp() * top_factor,
            hi.exp() * top_factor
        )));
    }
    let mut side = 0;
    for _ in 0..200 {
        if hi - lo < 1e-13 {
            break;
        }
        let x = if f_lo.1 && f_hi.1 { (lo * f_hi.0 - hi * f_lo.0) / (f_hi.0 - f_lo.0) } else { 0.5 * (lo + hi) };
        let x = if x > lo && x < hi { x } else { 0.5 * (lo + hi) };
        let fx = f(x);
        if fx.0 == 0.0 {
            hi = x;
            break;
        }
        if fx.0 < 0.0 {
            (lo, f_lo) = (x, fx);
            // Illinois: halve the value kept twice on the other side.
            if side == -1 {
                f_hi.0 *= 0.5;
            }
            side = -1;
        } else {
            (hi, f_hi) = (x, fx);
            if side == 1 {
                f_lo.0 *= 0.5;
            }
            side = 1;
        }
    }
    let rows = integrate(col, hi.exp() * top_factor)
        .ok_or_else(|| TheoryError::NoSolution("the converged column failed to integrate".into()))?;
    Ok(profile_of(col, rows))
}

/// Heights, mean free paths and scale heights of the integrated rows, reordered from the base up.
fn profile_of(col: &Column, mut rows: Vec<[f64; 4]>) -> Profile {
    rows.reverse();
    let mut out = Profile::default();
    let mut z = 0.0;
    for (k, r) in rows.iter().enumerate() {
        if k > 0 {
            let prev = rows[k - 1];
            z += 0.5 * (1.0 / prev[3] + 1.0 / r[3]) * (prev[0] - r[0]);
        }
        let [m, t, q, n] = *r;
        let phi = area_fraction(n);
        out.z.push(z);
        out.n.push(n);
        out.phi.push(phi);
        out.t.push(t);
        out.p.push(col.gravity * m);
        out.q.push(q);
        out.mean_free_path.push(1.0 / (2.0 * std::f64::consts::SQRT_2 * n * super::eos::contact_value(phi)));
    }
    let len = out.z.len();
    for k in 0..len {
        let (a, b) = (k.saturating_sub(1), (k + 1).min(len - 1));
        let slope = (out.n[b].ln() - out.n[a].ln()) / (out.z[b] - out.z[a]);
        out.scale_height.push(1.0 / slope.abs());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::theory::profiles::hydrostatic_area_fraction;

    /// An elastic column over a thermal wall is isothermal (ζ = μ = 0, so q = 0 and T = T_w), and its density is
    /// hydrostatic balance with the hard-disc EOS: p(n(z), T_w) = g m(z), checked against
    /// [`hydrostatic_area_fraction`] of the same weight; in the dilute limit it is the barometric
    /// n = (N/T) e^{−z/T}.
    #[test]
    fn elastic_column_is_isothermal_and_hydrostatic() {
        for (big_n, t_w) in [(4.0, 10.0), (0.01, 5.0)] {
            let col = Column {
                restitution: 1.0,
                discs_per_width: big_n,
                gravity: 1.0,
                base: BaseLaw::Thermal { temperature: t_w },
                jump: false,
            };
            let p = solve(&col).unwrap();
            assert!(p.t.iter().all(|t| (t / t_w - 1.0).abs() < 1e-9), "{:?}", &p.t[..3]);
            for k in (0..p.z.len()).step_by(150) {
                let phi = hydrostatic_area_fraction(p.p[k], t_w);
                assert!((p.phi[k] / phi - 1.0).abs() < 1e-6, "z = {}: {} vs {phi}", p.z[k], p.phi[k]);
                if big_n < 0.1 {
                    let barometric = big_n / t_w * (-p.z[k] / t_w).exp();
                    assert!((p.n[k] / barometric - 1.0).abs() < 5e-3, "z = {}: {} vs {barometric}", p.z[k], p.n[k]);
                }
            }
            // The mass in the profile is N (trapezoid over the nodes; the top holds 10⁻⁵ N).
            let mass: f64 = (1..p.z.len()).map(|k| 0.5 * (p.n[k] + p.n[k - 1]) * (p.z[k] - p.z[k - 1])).sum();
            assert!((mass / big_n - 1.0).abs() < 1e-3, "{mass}");
        }
    }

    /// The flux a sinusoidal, elastic, flux-weighted wall gives a Maxwellian gas is 4⟨U²⟩ per collision at
    /// small U/√T: Q = n_w√(T₀/2π) · 2(aω)² (⟨U²⟩ = ½(aω)²), and the plain draw gives half of it; the sawtooth
    /// gives Q = n_w[(1+e)²V²√(T/2π)/2 + e(1+e)V T/2 + (e²−1)T√(T/2π)]. The contact density is n in the dilute
    /// limit and p/T at any density (for elastic discs n(1 + 2φχ), the hard-disc virial pressure).
    #[test]
    fn base_flux_is_the_kinetic_balance() {
        let (n0, t0, aw) = (0.1, 10.0, 0.3);
        let per_collision = n0 * (t0 / std::f64::consts::TAU).sqrt();
        let weighted = BaseLaw::Moving { speed: aw, sinusoid: true, flux_weighted: true, restitution: 1.0 };
        let plain = BaseLaw::Moving { speed: aw, sinusoid: true, flux_weighted: false, restitution: 1.0 };
        let q = base_energy_flux(&weighted, n0, t0);
        assert!((q / (per_collision * 2.0 * aw * aw) - 1.0).abs() < 2e-3, "{q}");
        let q = base_energy_flux(&plain, n0, t0);
        assert!((q / (per_collision * aw * aw) - 1.0).abs() < 2e-3, "{q}");
        let (v, e) = (0.5, 0.8);
        let saw = BaseLaw::Moving { speed: v, sinusoid: false, flux_weighted: false, restitution: e };
        let root = (t0 / std::f64::consts::TAU).sqrt();
        let expected =
            n0 * ((1.0 + e).powi(2) * v * v * root / 2.0 + e * (1.0 + e) * v * t0 / 2.0 + (e * e - 1.0) * t0 * root);
        assert!((base_energy_flux(&saw, n0, t0) / expected - 1.0).abs() < 1e-3);
        // A thermal wall at the gas's own temperature exchanges no energy; a hotter one heats it.
        assert_eq!(base_energy_flux(&BaseLaw::Thermal { temperature: t0 }, n0, t0), 0.0);
        let hot = base_energy_flux(&BaseLaw::Thermal { temperature: 2.0 * t0 }, n0, t0);
        assert!((hot - 1.5 * per_collision * t0).abs() < 1e-12);
        assert!((wall_contact_density(0.7, 1e-9, t0) / 1e-9 - 1.0).abs() < 1e-8);
        let (n, phi) = (0.4, crate::theory::area_fraction(0.4));
        let virial = n * (1.0 + 2.0 * phi * crate::theory::contact_value(phi));
        assert!((wall_contact_density(1.0, n, t0) / virial - 1.0).abs() < 1e-12);
    }

    /// The two-stream wall law against its limits: a thermal wall at the gas's own temperature exchanges nothing;
    /// at a small jump T_w − T₀ = δ it gives twice the one-stream input (T_w − T_in = (T_w² − T₀²)/T_w ≈ 2δ, at
    /// the same flux to first order); the moving base, whose gain per collision hardly depends on the incoming
    /// temperature, differs from the one-stream input only at second order in G/T₀ (the collision rate
    /// 2√x/(1 + x) n_w√(T₀/2π), x = √(T_in/T_out)).
    #[test]
    fn two_stream_wall_law_meets_its_limits() {
        let (alpha, n0, t0) = (0.9, 0.05, 10.0);
        let contact = wall_contact_density(alpha, n0, t0);
        assert!(base_input(&BaseLaw::Thermal { temperature: t0 }, alpha, n0, t0).abs() < 1e-12);
        let warm = BaseLaw::Thermal { temperature: t0 * (1.0 + 1e-5) };
        let ratio = base_input(&warm, alpha, n0, t0) / base_energy_flux(&warm, contact, t0);
        assert!((ratio - 2.0).abs() < 1e-4, "{ratio}");
        let slow = BaseLaw::Moving { speed: 0.3, sinusoid: true, flux_weighted: true, restitution: 1.0 };
        let (two, one) = (base_input(&slow, alpha, n0, t0), base_energy_flux(&slow, contact, t0));
        // G = 4⟨U²⟩ = 0.18 per collision: G/T₀ = 0.018, so the rates differ by about (G/3T₀)²/2 ≈ 2 × 10⁻⁵.
        assert!(two < one && (two / one - 1.0).abs() < 1e-4, "{two} {one}");
    }

    /// A driven inelastic column: the base's flux equals the column's total dissipation ∫ζnT dz (the energy
    /// balance the shooting enforces, checked from the profile itself), heat flows up, and the bed is colder
    /// at the top of its dense part than at the base.
    #[test]
    fn driven_column_balances_input_and_dissipation() {
        let base = BaseLaw::Moving { speed: 2.77, sinusoid: true, flux_weighted: true, restitution: 1.0 };
        let col = Column { restitution: 0.9, discs_per_width: 1.0, gravity: 1.0, base, jump: true };
        let p = solve(&col).unwrap();
        let input = base_input(&base, 0.9, p.n[0], p.t[0]);
        let loss: f64 = (1..p.z.len())
            .map(|k| {
                let f = |i: usize| transport(0.9, p.n[i], p.t[i]).cooling * p.n[i] * p.t[i];
                0.5 * (f(k) + f(k - 1)) * (p.z[k] - p.z[k - 1])
            })
            .sum();
        assert!((loss / input - 1.0).abs() < 2e-3, "loss {loss} input {input}");
        assert!((p.q[0] / input - 1.0).abs() < 1e-6 && p.q.iter().all(|&q| q >= 0.0));
    }
}
