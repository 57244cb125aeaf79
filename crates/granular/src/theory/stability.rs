//! Linear stability of the hydrodynamic base state ([`column`](super::column)), with the transport of
//! [`kinetic`](super::kinetic) (GD99, d = 2).
//!
//! Perturbations n₁ = N(z) cos kx, T₁ = Θ(z) cos kx, w₁ = W(z) cos kx, u₁ = U(z) sin kx of the full linearised
//! equations (mass, both momentum components with the Navier–Stokes stress, energy with q = −κ∇T − μ∇n and the
//! local cooling rate) about the z-dependent base state; elastic side walls at x = 0, W select k = mπ/W.
//! Chebyshev collocation on z ∈ [0, L] gives A x = s B x, solved by QZ (faer's generalised eigen-solver, through
//! [`eigen`](super::eigen)); boundary rows have B = 0, so their eigenvalues are infinite and are dropped.
//! Conditions: at the base W = 0, no shear stress (U′ − kW = 0) and the base law perturbed (δq_z = ∂Q/∂n N +
//! ∂Q/∂T Θ, or Θ = 0); at the top z = L a free surface: no shear stress, no normal stress (δP_zz = 0), no heat
//! flux (δq_z = 0). The first-order cooling rate ζ_U ∇·u of GD99 is not included (it vanishes as φ → 0).
//! The same operator in the cooling frame ([`Frame::Cooling`]) carries the homogeneous cooling state's modes,
//! which [`cooling`](super::cooling) checks against their closed forms.

use super::TheoryError;
use super::column::{Column, Profile, base_input};
use super::eigen::{Complex64, Dense, generalized};
use super::kinetic::{pressure_and_slopes, transport};
use crate::types::BaseLaw;

/// The condition at the top of the domain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Top {
    /// A free surface: no shear stress, no normal stress, no heat flux (the bed's open top).
    Free,
    /// A smooth insulating wall: W = 0, no shear stress, no heat flux (the exact uniform-gas check).
    Wall,
}

/// The frame the base state is steady in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// A steady base state (the driven bed): ∂ₜ of the base is zero.
    Steady,
    /// A uniform base cooling by Haff's law, ∂ₜT₀ = −ζT₀, at the instant T₀ = 1 (velocities over √T₀, time
    /// dτ = √T₀ dt, θ = T₁/T₀): the velocity rows gain +ζ/2, and the energy row gains +ζT₀N (the n₁∂ₜT₀ of
    /// ∂ₜ(nT)) and +ζnΘ (θ's own scaling), as derived in [`cooling`](super::cooling).
    Cooling,
}

/// One mode of the column: growth rate s (real part > 0: unstable) and its eigenfunctions on the nodes.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// Growth rate (real, imaginary) per unit time (σ = m = g = 1).
    pub s: (f64, f64),
    /// Collocation heights, base first.
    pub z: Vec<f64>,
    /// Density amplitude N (∝ cos kx). The four amplitudes are the real parts of the eigenvector rotated so
    /// that N's largest entry is real, scaled so that the largest entry of the four is 1.
    pub density: Vec<f64>,
    /// Horizontal velocity amplitude (∝ sin kx).
    pub u: Vec<f64>,
    /// Vertical velocity amplitude (∝ cos kx).
    pub w: Vec<f64>,
    /// Temperature amplitude (∝ cos kx).
    pub temperature: Vec<f64>,
    /// Share of the mode's energy norm ∫[n(|U|² + |W|²)/2 + T|N|²/(2n) + n|Θ|²/(2T)] dz in the velocities.
    pub velocity_share: f64,
    /// |∫N dz| / ∫|N| dz: how much of the density perturbation moves mass between columns.
    pub column_mass_share: f64,
}

impl Mode {
    /// What the mode is: `"wave"` (oscillatory, Im s ≠ 0), and among stationary modes `"convection"` (a roll:
    /// half or more of its energy norm in the velocities), `"separation"` (a lateral density mode: less than half
    /// in the velocities and the density perturbation moving mass between columns, column_mass_share > ½), or
    /// `"other"`.
    pub fn kind(&self) -> &'static str {
        if self.s.1.abs() > 1e-9 * self.s.0.abs().max(1e-12) {
            "wave"
        } else if self.velocity_share >= 0.5 {
            "convection"
        } else if self.column_mass_share > 0.5 {
            "separation"
        } else {
            "other"
        }
    }
}

/// Chebyshev–Gauss–Lobatto nodes x_j = cos(πj/M) and the differentiation matrix (Trefethen, Spectral Methods
/// in MATLAB, 2000, `cheb`), mapped to z = L(1 − x)/2 on [0, L] (base first).
pub fn chebyshev(m: usize, length: f64) -> (Vec<f64>, Vec<Vec<f64>>) {
    let x: Vec<f64> = (0..=m).map(|j| (std::f64::consts::PI * j as f64 / m as f64).cos()).collect();
    let c = |j: usize| if j == 0 || j == m { 2.0 } else { 1.0 } * if j % 2 == 0 { 1.0 } else { -1.0 };
    let mut d = vec![vec![0.0; m + 1]; m + 1];
    for i in 0..=m {
        for j in 0..=m {
            if i != j {
                d[i][j] = c(i) / c(j) / (x[i] - x[j]);
            }
        }
        d[i][i] = -(0..=m).filter(|&j| j != i).map(|j| d[i][j]).sum::<f64>();
    }
    // dz = −(L/2) dx.
    let scale = -2.0 / length;
    let z = x.iter().map(|x| 0.5 * length * (1.0 - x)).collect();
    for row in &mut d {
        for v in row.iter_mut() {
            *v *= scale;
        }
    }
    (z, d)
}

fn matmul(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = a.len();
    (0..n).map(|i| (0..n).map(|j| (0..n).map(|k| a[i][k] * b[k][j]).sum()).collect()).collect()
}

fn apply(d: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    d.iter().map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum()).collect()
}

/// The base state on the nodes: every coefficient the linearised equations need.
struct Base {
    n: Vec<f64>,
    t: Vec<f64>,
    coefficient: Vec<[f64; COEFFICIENTS]>,
}

/// Indices into [`Base::coefficient`].
const P: usize = 0;
const PN: usize = 1;
const PT: usize = 2;
const ETA: usize = 3;
const LAMBDA: usize = 4;
const KAPPA: usize = 5;
const MU: usize = 6;
const LOSS_N: usize = 7;
const LOSS_T: usize = 8;
const C_N: usize = 9;
const C_T: usize = 10;
const NZ: usize = 11;
const TZ: usize = 12;
const COEFFICIENTS: usize = 13;

/// The base coefficients at (n, T) and their slopes: (ζnT)_n, (ζnT)_T, and the coefficients of N and Θ in
/// δq_z other than their gradients, c = κ_n T′ + μ_n n′ and d = κ_T T′ + μ_T n′.
fn coefficients(alpha: f64, n: f64, t: f64, nz: f64, tz: f64) -> [f64; COEFFICIENTS] {
    let tr = transport(alpha, n, t);
    let (p, pn, pt) = pressure_and_slopes(alpha, n, t);
    let (hn, ht) = (1e-6 * n, 1e-6 * t);
    let loss = |n: f64, t: f64| transport(alpha, n, t).cooling * n * t;
    let d_n = |f: &dyn Fn(f64, f64) -> f64| (f(n + hn, t) - f(n - hn, t)) / (2.0 * hn);
    let d_t = |f: &dyn Fn(f64, f64) -> f64| (f(n, t + ht) - f(n, t - ht)) / (2.0 * ht);
    let kappa = |n: f64, t: f64| transport(alpha, n, t).conductivity;
    let mu = |n: f64, t: f64| transport(alpha, n, t).mu;
    let mut c = [0.0; COEFFICIENTS];
    c[P] = p;
    c[PN] = pn;
    c[PT] = pt;
    c[ETA] = tr.shear;
    c[LAMBDA] = tr.bulk;
    c[KAPPA] = tr.conductivity;
    c[MU] = tr.mu;
    c[LOSS_N] = d_n(&loss);
    c[LOSS_T] = d_t(&loss);
    c[C_N] = d_n(&kappa) * tz + d_n(&mu) * nz;
    c[C_T] = d_t(&kappa) * tz + d_t(&mu) * nz;
    c[NZ] = nz;
    c[TZ] = tz;
    c
}

fn base_on(col: &Column, profile: &Profile, z: &[f64]) -> Base {
    let at = |z: f64| {
        profile.at(z.clamp(0.0, *profile.z.last().unwrap_or(&0.0) - 1e-9)).unwrap_or((profile.n[0], profile.t[0]))
    };
    let (mut n, mut t, mut coefficient) = (vec![], vec![], vec![]);
    for &zj in z {
        let (nj, tj) = at(zj);
        // Gradients from the profile's nodes (a centred difference over ±0.1 σ).
        let h = 0.1;
        let (lo, hi) = (at((zj - h).max(0.0)), at(zj + h));
        let span = zj + h - (zj - h).max(0.0);
        n.push(nj);
        t.push(tj);
        coefficient.push(coefficients(col.restitution, nj, tj, (hi.0 - lo.0) / span, (hi.1 - lo.1) / span));
    }
    Base { n, t, coefficient }
}

/// The column's linear modes at wavenumber `k` on `m + 1` Chebyshev nodes over [0, `length`], all finite ones,
/// largest growth rate first, with the base state steady or cooling (`frame`).
pub fn column_modes(
    col: &Column,
    profile: &Profile,
    k: f64,
    (m, length): (usize, f64),
    top: Top,
    frame: Frame,
) -> Result<Vec<Mode>, TheoryError> {
    let (z, d) = chebyshev(m, length);
    let d2 = matmul(&d, &d);
    let b = base_on(col, profile, &z);
    let size = m + 1;
    let (a, bm) = assemble(col, &b, (&d, &d2), k, top, frame);
    let mut modes: Vec<Mode> =
        generalized(&a, &bm)?.into_iter().map(|p| mode_of(p.value, &z, &b, &p.vector, size)).collect();
    modes.sort_by(|p, q| q.s.0.total_cmp(&p.s.0));
    Ok(modes)
}

/// The height the stability problem is solved up to: where 99.9% of the mass lies below (so that the free
/// surface carries a negligible mass flux), or lower where the Navier–Stokes temperature has grown to 4× its
/// base value (the dilute top's T ∝ m^{−μ*/(κ*−μ*)}, a Knudsen-layer artefact). The part of the mass where
/// λ > H/2 is reported beside it ([`knudsen_mass`]), not cut off.
pub fn domain_height(profile: &Profile) -> f64 {
    let total = profile.p[0];
    let mass =
        profile.p.iter().position(|&p| p < 1e-3 * total).map_or(*profile.z.last().unwrap_or(&0.0), |k| profile.z[k]);
    let hot = profile.t.iter().position(|&t| t > 4.0 * profile.t[0]).map_or(f64::INFINITY, |k| profile.z[k]);
    mass.min(hot)
}

/// The fraction of the column's mass above its first height where the mean free path exceeds half the
/// density scale height (the Knudsen layer, where the Navier–Stokes description does not hold).
pub fn knudsen_mass(profile: &Profile) -> f64 {
    profile
        .mean_free_path
        .iter()
        .zip(&profile.scale_height)
        .position(|(l, h)| *l >= 0.5 * h)
        .map_or(0.0, |k| profile.p[k] / profile.p[0])
}

/// The modes of [`column_modes`] at `m` nodes that the solve at ⌈1.5m⌉ nodes reproduces (|Δs| ≤ 2·10⁻²|s| +
/// 10⁻⁶; the bed's physical modes change by < 2% from 32 to 48 nodes, measured): collocation of the mass
/// equation, which has no boundary condition, also gives node-to-node density oscillations whose growth rates
/// drift with the resolution; they are dropped.
pub fn converged_modes(
    col: &Column,
    profile: &Profile,
    k: f64,
    m: usize,
    length: f64,
    top: Top,
) -> Result<Vec<Mode>, TheoryError> {
    let fine = column_modes(col, profile, k, (m + m.div_ceil(2), length), top, Frame::Steady)?;
    let coarse = column_modes(col, profile, k, (m, length), top, Frame::Steady)?;
    Ok(coarse
        .into_iter()
        .filter(|c| {
            let size = (c.s.0 * c.s.0 + c.s.1 * c.s.1).sqrt();
            fine.iter().any(|f| ((f.s.0 - c.s.0).powi(2) + (f.s.1 - c.s.1).powi(2)).sqrt() <= 2e-2 * size + 1e-6)
        })
        .collect())
}

/// A x = s B x with unknowns (N, U, W, Θ) stacked node by node in blocks.
fn assemble(
    col: &Column,
    b: &Base,
    (d, d2): (&[Vec<f64>], &[Vec<f64>]),
    k: f64,
    top: Top,
    frame: Frame,
) -> (Dense, Dense) {
    let g = col.gravity;
    let size = d.len();
    let mut a = Dense::zeros(4 * size, 4 * size);
    let mut bm = Dense::zeros(4 * size, 4 * size);
    let (nn, uu, ww, tt) = (0, size, 2 * size, 3 * size);
    let column = |i: usize| b.coefficient.iter().map(|c| c[i]).collect::<Vec<f64>>();
    let (eta_z, lambda_z, kappa_z, mu_z) =
        (apply(d, &column(ETA)), apply(d, &column(LAMBDA)), apply(d, &column(KAPPA)), apply(d, &column(MU)));
    let (pn_z, pt_z, cn_z, ct_z) =
        (apply(d, &column(PN)), apply(d, &column(PT)), apply(d, &column(C_N)), apply(d, &column(C_T)));
    for i in 0..size {
        let c = &b.coefficient[i];
        let n = b.n[i];
        // Mass: sN = −n k U − n W′ − n′ W.
        bm[(nn + i, nn + i)] = 1.0;
        a[(nn + i, uu + i)] -= k * n;
        a[(nn + i, ww + i)] -= c[NZ];
        // x-momentum: s n U = k p_n N + k p_T Θ − k²(η+λ)U + ηU″ + η′U′ − kλW′ − kη′W.
        bm[(uu + i, uu + i)] = n;
        a[(uu + i, nn + i)] += k * c[PN];
        a[(uu + i, tt + i)] += k * c[PT];
        a[(uu + i, uu + i)] -= k * k * (c[ETA] + c[LAMBDA]);
        a[(uu + i, ww + i)] -= k * eta_z[i];
        // z-momentum: s n W = −(p_n′ + g)N − p_n N′ − p_T′Θ − p_TΘ′ + kλU′ + k(λ′ − η′)U − ηk²W + (η′+λ′)W′ + (η+λ)W″.
        bm[(ww + i, ww + i)] = n;
        a[(ww + i, nn + i)] -= pn_z[i] + g;
        a[(ww + i, tt + i)] -= pt_z[i];
        a[(ww + i, uu + i)] += k * (lambda_z[i] - eta_z[i]);
        a[(ww + i, ww + i)] -= c[ETA] * k * k;
        // Energy: s n Θ = [−k²μ + μD² + (μ′ + c)D + c′ − (ζnT)_n]N − pkU − [nT′ + pD]W
        //                 + [−k²κ + κD² + (κ′ + d)D + d′ − (ζnT)_T]Θ.
        bm[(tt + i, tt + i)] = n;
        a[(tt + i, nn + i)] += -k * k * c[MU] + cn_z[i] - c[LOSS_N];
        a[(tt + i, uu + i)] -= c[P] * k;
        a[(tt + i, ww + i)] -= n * c[TZ];
        a[(tt + i, tt + i)] += -k * k * c[KAPPA] + ct_z[i] - c[LOSS_T];
        if frame == Frame::Cooling {
            let zeta = transport(col.restitution, n, b.t[i]).cooling;
            a[(uu + i, uu + i)] += 0.5 * zeta * n;
            a[(ww + i, ww + i)] += 0.5 * zeta * n;
            a[(tt + i, nn + i)] += zeta * b.t[i];
            a[(tt + i, tt + i)] += zeta * n;
        }
        for j in 0..size {
            let (dij, d2ij) = (d[i][j], d2[i][j]);
            a[(nn + i, ww + j)] -= n * dij;
            a[(uu + i, uu + j)] += c[ETA] * d2ij + eta_z[i] * dij;
            a[(uu + i, ww + j)] -= k * c[LAMBDA] * dij;
            a[(ww + i, nn + j)] -= c[PN] * dij;
            a[(ww + i, tt + j)] -= c[PT] * dij;
            a[(ww + i, uu + j)] += k * c[LAMBDA] * dij;
            a[(ww + i, ww + j)] += (eta_z[i] + lambda_z[i]) * dij + (c[ETA] + c[LAMBDA]) * d2ij;
            a[(tt + i, nn + j)] += c[MU] * d2ij + (mu_z[i] + c[C_N]) * dij;
            a[(tt + i, ww + j)] -= c[P] * dij;
            a[(tt + i, tt + j)] += c[KAPPA] * d2ij + (kappa_z[i] + c[C_T]) * dij;
        }
    }
    boundary_rows(col, b, d, k, size, top, &mut a, &mut bm);
    (a, bm)
}

/// Replace the U, W, Θ rows at the base (node 0) and the top (node `size − 1`) by the boundary conditions.
#[allow(clippy::too_many_arguments)]
fn boundary_rows(col: &Column, b: &Base, d: &[Vec<f64>], k: f64, size: usize, top: Top, a: &mut Dense, bm: &mut Dense) {
    let (nn, uu, ww, tt) = (0, size, 2 * size, 3 * size);
    for i in [0, size - 1] {
        for row in [uu + i, ww + i, tt + i] {
            for j in 0..4 * size {
                a[(row, j)] = 0.0;
                bm[(row, j)] = 0.0;
            }
        }
        let c = &b.coefficient[i];
        // No shear stress: U′ − kW = 0.
        for j in 0..size {
            a[(uu + i, uu + j)] = d[i][j];
        }
        a[(uu + i, ww + i)] -= k;
        // δq_z = −κΘ′ − μN′ − cN − dΘ.
        let flux_row = |a: &mut Dense| {
            for j in 0..size {
                a[(tt + i, tt + j)] -= c[KAPPA] * d[i][j];
                a[(tt + i, nn + j)] -= c[MU] * d[i][j];
            }
            a[(tt + i, nn + i)] -= c[C_N];
            a[(tt + i, tt + i)] -= c[C_T];
        };
        if i == 0 {
            a[(ww + i, ww + i)] = 1.0;
            match col.base {
                BaseLaw::Thermal { .. } if !col.jump => a[(tt + i, tt + i)] = 1.0,
                ref law => {
                    flux_row(a);
                    // The base state's own wall law Q(n₀, T₀) (column::base_input), differentiated centrally.
                    let (n, t, h) = (b.n[0], b.t[0], 1e-6);
                    let q = |n: f64, t: f64| base_input(law, col.restitution, n, t);
                    let q_n = (q(n * (1.0 + h), t) - q(n * (1.0 - h), t)) / (2.0 * h * n);
                    let q_t = (q(n, t * (1.0 + h)) - q(n, t * (1.0 - h))) / (2.0 * h * t);
                    a[(tt + i, nn + i)] -= q_n;
                    a[(tt + i, tt + i)] -= q_t;
                }
            }
        } else if top == Top::Wall {
            a[(ww + i, ww + i)] = 1.0;
            flux_row(a);
        } else {
            // No normal stress: p_n N + p_T Θ − η(W′ − kU) − λ(kU + W′) = 0.
            a[(ww + i, nn + i)] = c[PN];
            a[(ww + i, tt + i)] = c[PT];
            a[(ww + i, uu + i)] = k * (c[ETA] - c[LAMBDA]);
            for j in 0..size {
                a[(ww + i, ww + j)] -= (c[ETA] + c[LAMBDA]) * d[i][j];
            }
            flux_row(a);
        }
    }
}

fn mode_of(s: (f64, f64), z: &[f64], b: &Base, v: &[Complex64], size: usize) -> Mode {
    // Rotate so that N's largest entry is real.
    let (imax, _) = (0..size).map(|i| (i, v[i].norm())).fold((0, 0.0), |acc, x| if x.1 > acc.1 { x } else { acc });
    let phase = if v[imax].norm() > 0.0 { v[imax].conj() / v[imax].norm() } else { Complex64::new(1.0, 0.0) };
    let part = |o: usize| (0..size).map(|i| (v[o + i] * phase).re).collect::<Vec<f64>>();
    let (dn, du, dw, dt) = (part(0), part(size), part(2 * size), part(3 * size));
    let abs = |o: usize, i: usize| v[o + i].norm_sqr();
    // Trapezoid weights on the (non-uniform) nodes.
    let weight = |i: usize| {
        let lo = if i > 0 { z[i] - z[i - 1] } else { 0.0 };
        let hi = if i + 1 < size { z[i + 1] - z[i] } else { 0.0 };
        0.5 * (lo + hi)
    };
    let (mut kinetic, mut rest, mut net, mut total) = (0.0, 0.0, 0.0, 0.0);
    for (i, &dni) in dn.iter().enumerate() {
        let (n, t, w) = (b.n[i], b.t[i], weight(i));
        kinetic += w * 0.5 * n * (abs(size, i) + abs(2 * size, i));
        rest += w * 0.5 * (t * abs(0, i) / n + n * abs(3 * size, i) / t);
        net += w * dni;
        total += w * dni.abs();
    }
    let scale = [&dn, &du, &dw, &dt].iter().flat_map(|x| x.iter()).fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
    let norm = |x: Vec<f64>| x.into_iter().map(|x| x / scale).collect();
    Mode {
        s,
        z: z.to_vec(),
        density: norm(dn),
        u: norm(du),
        w: norm(dw),
        temperature: norm(dt),
        velocity_share: kinetic / (kinetic + rest).max(1e-300),
        column_mass_share: if total > 0.0 { net.abs() / total } else { 0.0 },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::theory::column::solve;

    /// The Chebyshev matrix differentiates a polynomial of degree M exactly.
    #[test]
    fn chebyshev_differentiates_polynomials() {
        let (z, d) = chebyshev(12, 3.0);
        let f: Vec<f64> = z.iter().map(|z| z.powi(5) - 2.0 * z).collect();
        let df = apply(&d, &f);
        for (z, df) in z.iter().zip(df) {
            assert!((df - (5.0 * z.powi(4) - 2.0)).abs() < 1e-9 * (1.0 + z.powi(4)), "{z}: {df}");
        }
        assert_eq!(z[0], 0.0);
    }

    /// An elastic isothermal column at rest is stable: every converged mode decays, and the spurious
    /// near-neutral density oscillation of the coarse solve (its rate halves from M = 24 to 36) is dropped.
    #[test]
    fn elastic_column_is_stable_and_converged() {
        let col = Column {
            restitution: 1.0,
            discs_per_width: 2.0,
            gravity: 1.0,
            base: BaseLaw::Thermal { temperature: 10.0 },
            jump: false,
        };
        let p = solve(&col).unwrap();
        let k = std::f64::consts::PI / 50.0;
        let raw = column_modes(&col, &p, k, (24, 30.0), Top::Free, Frame::Steady).unwrap();
        let modes = converged_modes(&col, &p, k, 24, 30.0, Top::Free).unwrap();
        assert!(modes.len() >= 10 && modes.len() < raw.len(), "{} of {}", modes.len(), raw.len());
        assert!(modes.iter().all(|m| m.s.0 < 0.0), "{:?}", modes[0].s);
        assert!(!modes.iter().any(|m| m.s == raw[0].s), "{:?}", raw[0].s);
    }
}
