//! The homogeneous cooling state of rough discs in the Maxwellian approximation (Huthmann & Zippelius, PRE 56,
//! R6275, 1997; Luding, Huthmann, McNamara & Zippelius, PRE 58, 3416, 1998), derived here for discs in 2D.
//!
//! Equal discs of mass m, radius R and moment of inertia I = q m R² collide with normal restitution e and
//! tangential restitution β (the contact points' tangential velocity g_t → −β g_t). With T = m⟨v_x²⟩ the
//! translational temperature per degree of freedom and T_rot = I⟨ω²⟩, and velocities and spins independent and
//! Gaussian (molecular chaos, no cumulants), averaging one collision's energy changes over the collision flux
//! (⟨g_n²⟩ = 4T/m on the collision set, ⟨(g·t̂)²⟩ = 2T/m, ⟨(R(ωᵢ + ωⱼ))²⟩ = 2T_rot/(q m)) gives, per collision
//! per disc τ (τ grows by 2 with every pair collision of N discs, divided by N):
//!
//! dT/dτ = −2A T + 2B T_rot,  dT_rot/dτ = 4B T − 4C T_rot,
//!
//! A = (1 − e²)/4 + η(1 − η)/2,  B = η²/(2q),  C = (η/(2q))(1 − η/q),  η = q(1 + β)/(2(1 + q)),
//!
//! the forms of Luding et al. (1998) for discs. Measured in collisions rather than time, neither the density nor
//! the pair correlation at contact enters. The state reached after a few collisions per disc has a fixed ratio
//! R = T_rot/T, the positive root of B R² + (2C − A) R − 2B = 0, and cools as d ln T/dτ = −2(A − B R).

/// Rough discs' collision parameters: normal restitution e, tangential restitution β, inertia factor q.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoughCooling {
    /// Normal restitution e ∈ [0, 1].
    pub restitution: f64,
    /// Tangential restitution β ∈ [−1, 1].
    pub tangential_restitution: f64,
    /// Moment-of-inertia factor q ∈ (0, 1] (½ for a uniform disc).
    pub inertia: f64,
}

impl RoughCooling {
    /// η = q(1 + β)/(2(1 + q)): the tangential impulse is −η m g_t.
    pub fn eta(&self) -> f64 {
        let q = self.inertia;
        q * (1.0 + self.tangential_restitution) / (2.0 * (1.0 + q))
    }

    /// The coefficients (A, B, C) of the cooling equations.
    pub fn coefficients(&self) -> (f64, f64, f64) {
        let (e, q, eta) = (self.restitution, self.inertia, self.eta());
        let a = (1.0 - e * e) / 4.0 + eta * (1.0 - eta) / 2.0;
        let b = eta * eta / (2.0 * q);
        let c = eta / (2.0 * q) * (1.0 - eta / q);
        (a, b, c)
    }

    /// (dT/dτ, dT_rot/dτ) at temperatures (T, T_rot), per collision per disc.
    pub fn rates(&self, t: f64, t_rot: f64) -> (f64, f64) {
        let (a, b, c) = self.coefficients();
        (-2.0 * a * t + 2.0 * b * t_rot, 4.0 * b * t - 4.0 * c * t_rot)
    }

    /// The cooling state's T_rot/T: the positive root of B R² + (2C − A) R − 2B = 0 (0 for smooth discs, β = −1).
    ///
    /// ```
    /// use granular::theory::rough::RoughCooling;
    ///
    /// // Perfectly rough elastic discs reach equipartition, T_rot = T, for any q.
    /// for q in [0.25, 0.5, 1.0] {
    ///     let r = RoughCooling { restitution: 1.0, tangential_restitution: 1.0, inertia: q }.ratio();
    ///     assert!((r - 1.0).abs() < 1e-12, "q = {q}: {r}");
    /// }
    /// ```
    pub fn ratio(&self) -> f64 {
        let (a, b, c) = self.coefficients();
        if b == 0.0 {
            return 0.0;
        }
        let h = a - 2.0 * c;
        // The positive root, written without cancellation for either sign of h.
        let s = (h * h + 8.0 * b * b).sqrt();
        if h >= 0.0 { (h + s) / (2.0 * b) } else { 4.0 * b / (s - h) }
    }

    /// The cooling state's −d ln T/dτ = 2(A − B R), per collision per disc (the same for T_rot).
    pub fn cooling_per_collision(&self) -> f64 {
        let (a, b, _) = self.coefficients();
        2.0 * (a - b * self.ratio())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smooth_discs_cool_as_smooth_discs_and_keep_no_spin() {
        // β = −1: η = 0, so B = C = 0, R = 0 and −d ln T/dτ = (1 − e²)/2, the smooth discs' loss per collision
        // per disc (½ μ (1 − e²)⟨g_n²⟩ = (1 − e²) T per collision, shared by two discs of energy T each).
        let smooth = RoughCooling { restitution: 0.8, tangential_restitution: -1.0, inertia: 0.5 };
        assert_eq!(smooth.ratio(), 0.0);
        assert!((smooth.cooling_per_collision() - (1.0 - 0.64) / 2.0).abs() < 1e-15);
    }

    #[test]
    fn the_ratio_is_a_fixed_point_of_the_rates() {
        for (e, beta) in [(0.9, -0.5), (0.7, 0.0), (0.95, 0.9), (0.5, 1.0)] {
            let h = RoughCooling { restitution: e, tangential_restitution: beta, inertia: 0.5 };
            let r = h.ratio();
            let (dt, dr) = h.rates(1.0, r);
            // d(T_rot/T)/dτ = (dT_rot − R dT)/T = 0, and both decay at the cooling rate.
            assert!((dr - r * dt).abs() < 1e-14, "e = {e}, β = {beta}");
            assert!((dt + h.cooling_per_collision()).abs() < 1e-14);
        }
    }

    #[test]
    fn elastic_discs_keep_energy_only_when_smooth_or_perfectly_rough() {
        // e = 1: the energy per disc T + T_rot/2 (two translational degrees, one rotational) is kept for β = ±1,
        // at any temperatures, and lost at the rate ½(1 − β²)⟨g_t²⟩/K otherwise.
        for beta in [-1.0, -0.3, 0.4, 1.0] {
            let h = RoughCooling { restitution: 1.0, tangential_restitution: beta, inertia: 0.5 };
            let (dt, dr) = h.rates(1.3, 0.4);
            let energy_rate = dt + dr / 2.0;
            if beta.abs() == 1.0 {
                assert!(energy_rate.abs() < 1e-15, "β = {beta}: {energy_rate}");
            } else {
                assert!(energy_rate < -1e-3, "β = {beta}: {energy_rate}");
            }
        }
    }
}
