//! The paper's parameter mapping (Sunthar & Kumaran, section 2; `docs/model.md`), σ = m = g = 1:
//! T_ref = π Nσ / (4ν°) from the base area fraction ν° of the dilute profile, and ε = π Nσ (1 − e²)/(2√2) from
//! the balance of the base's gain 2U₀² against the collisional loss.

/// The paper's base area fraction ν° = π N g σ² / (4T).
pub const PAPER_NU0: f64 = 0.077;

/// The paper's box width W (in σ).
pub const PAPER_WIDTH: f64 = 624.0;

/// The reference temperature T_ref = π Nσ / (4ν°) of a bed of `n_sigma` monolayers whose dilute profile has
/// base area fraction `nu0`.
///
/// ```
/// use granular::theory::mapping::{PAPER_NU0, reference_temperature};
/// assert!((reference_temperature(1.0, PAPER_NU0) - 10.199976).abs() < 1e-6);
/// ```
pub fn reference_temperature(n_sigma: f64, nu0: f64) -> f64 {
    std::f64::consts::PI * n_sigma / (4.0 * nu0)
}
