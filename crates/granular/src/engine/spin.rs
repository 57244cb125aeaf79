//! Rough discs' spins: each disc's angular velocity, kept beside the hot disc records only when the collision rule
//! is rough (a smooth scene's spin array is empty), and what reads it.

use super::{FreeFlight, Simulation};
use crate::boundary::Boundary;
use crate::collision::CollisionRule;
use crate::kernels::{RoughContact, impact_geometry, resolve_pair_at, rough_pair};
use crate::types::math::{Spin, Vector, spin_is_finite, spin_squared, sub};
use crate::types::{BuildError, Impact};

impl<F: FreeFlight> Simulation<F> {
    /// A rough pair's collision (what `collide_pair` does for smooth discs, plus the tangential impulse and the
    /// spins): normal impulse, then g_t → −β g_t.
    #[inline(never)]
    pub(super) fn collide_rough_pair(&mut self, i: usize, j: usize, q: f64) {
        self.touch(i);
        self.touch(j);
        let d = &mut self.core.discs;
        let r: Vector = std::array::from_fn(|a| self.core.grid.minimum_image(a, d[i].pos[a] - d[j].pos[a]));
        let (mut vi, mut vj) = (d[i].vel, d[j].vel);
        let (n, vn, dist) = impact_geometry(r, sub(vi, vj));
        let since_last = [self.core.now - d[i].last_collision, self.core.now - d[j].last_collision];
        let (mi, mj) = (self.core.mass[i], self.core.mass[j]);
        // The contact's tangent (n̂ = r/|r|, from j to i) and the contact points' tangential velocity.
        let mut omega = [self.core.spin[i], self.core.spin[j]];
        let contact = RoughContact::new(n, [vi, vj], omega, [d[i].radius, d[j].radius], [mi, mj], q);
        let tangential_speed = contact.tangential_speed(vi, vj, omega);
        let impact = Impact { normal_speed: vn, since_last, tangential_speed };
        let e = self.rule.restitution(&impact);
        let out = resolve_pair_at(n, vn, dist, [&mut vi, &mut vj], [mi, mj], e);
        let mut dissipated = out.dissipated;
        let mut beta = -1.0;
        // A pair found receding (roundoff) gets no impulse at all.
        if out.normal_speed > 0.0 {
            beta = self.rule.tangential_restitution(&impact);
            dissipated += rough_pair(&contact, tangential_speed, beta, &mut vi, &mut vj, &mut omega);
            (self.core.spin[i], self.core.spin[j]) = (omega[0], omega[1]);
        }
        if !(vi.iter().chain(&vj).all(|v| v.is_finite()) && omega.iter().all(|&w| spin_is_finite(w)))
            && self.fault.is_none()
        {
            self.fault = Some(format!(
                "the pair collision of discs {i} and {j} at t = {:.9e} gave non-finite velocities {vi:?}, {vj:?} or \
                 spins {omega:?} (restitution {e}, tangential restitution {beta} from the collision rule)",
                self.core.epoch + self.core.now
            ));
        }
        self.record_pair([i, j], [vi, vj], out.virial, dissipated);
    }

    /// Total rotational kinetic energy Σ ½ I ω², 0 for smooth discs.
    pub fn rotational_energy(&self) -> f64 {
        (0..self.core.spin.len()).map(|i| 0.5 * self.moment_of_inertia(i) * spin_squared(self.core.spin[i])).sum()
    }

    /// Whether the discs are rough (the collision rule tracks spin).
    pub fn is_rough(&self) -> bool {
        self.inertia.is_some()
    }

    /// Angular velocity of disc `i` (a disc's counter-clockwise positive; a sphere's a vector), 0 for smooth discs.
    pub fn angular_velocity(&self, i: usize) -> Spin {
        self.core.spin.get(i).copied().unwrap_or_default()
    }

    /// Set disc `i`'s angular velocity (rough discs only; a smooth scene has no spin to set and ignores it).
    pub fn set_angular_velocity(&mut self, i: usize, omega: Spin) {
        if let Some(w) = self.core.spin.get_mut(i) {
            *w = omega;
        }
    }

    /// Moment of inertia I = q m R² of disc `i` (0 for smooth discs).
    #[inline]
    pub fn moment_of_inertia(&self, i: usize) -> f64 {
        let r = self.core.discs[i].radius;
        self.inertia.map_or(0.0, |q| q * self.core.mass[i] * r * r)
    }
}

/// The rule's inertia factor q when its discs are rough, after checking it is one (0 < q ≤ 1) and that no boundary
/// changes spin in a smooth scene.
pub(super) fn rough_inertia(
    rule: &dyn CollisionRule,
    boundaries: &[Box<dyn Boundary>],
) -> Result<Option<f64>, BuildError> {
    let q = rule.inertia();
    if let Some(q) = q
        && !(q > 0.0 && q <= 1.0)
    {
        return Err(BuildError::BadInertia { q });
    }
    if q.is_none()
        && let Some(b) = boundaries.iter().find(|b| b.is_rough())
    {
        return Err(BuildError::SmoothDiscs { boundary: b.label() });
    }
    Ok(q)
}
