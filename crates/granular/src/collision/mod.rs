//! Collision rules: what restitution a pair gets at impact. Selected in a scene file by `[collision] type = "…"`.

use crate::types::{ConfigError, Impact, check_positive, check_range};
use serde::{Deserialize, Serialize};

/// Normal restitution of a pair collision, registered by name with typetag.
///
/// A rule of one's own, selectable from a scene file as `[collision] type = "capped"`:
///
/// ```
/// use granular::prelude::*;
/// use serde::{Deserialize, Serialize};
///
/// /// Restitution `e` for impacts slower than `v_max`, elastic above.
/// #[derive(Clone, Debug, Serialize, Deserialize)]
/// struct Capped {
///     e: f64,
///     v_max: f64,
/// }
///
/// #[typetag::serde(name = "capped")]
/// impl CollisionRule for Capped {
///     fn restitution(&self, impact: &Impact) -> f64 {
///         if impact.normal_speed < self.v_max { self.e } else { 1.0 }
///     }
///     fn validate(&self, key: &str) -> Result<(), ConfigError> {
///         check_range(&format!("{key}.e"), self.e, 0.0, 1.0)
///     }
/// }
///
/// let base = "[domain]\nsize = [10.0, 10.0]\n[run]\ntime = 1.0\n[[particles]]\ncount = 4\n\
///             [collision]\ntype = \"capped\"\n";
/// let scene = Scene::parse(&format!("{base}e = 0.8\nv_max = 2.0\n"), "inline", &[])?;
/// let slow = Impact { normal_speed: 1.0, since_last: [f64::INFINITY; 2], tangential_speed: 0.0 };
/// assert_eq!(scene.collision.restitution(&slow), 0.8);
/// assert!(Scene::parse(&format!("{base}e = 1.8\nv_max = 2.0\n"), "inline", &[]).is_err());
/// # Ok::<(), ConfigError>(())
/// ```
#[typetag::serde(tag = "type")]
pub trait CollisionRule: dyn_clone::DynClone + std::fmt::Debug + Send + Sync {
    /// Coefficient of normal restitution for this impact, in [0, 1].
    fn restitution(&self, impact: &Impact) -> f64;

    /// Whether every collision conserves energy (enables the elastic-only observables).
    fn is_elastic(&self) -> bool {
        false
    }

    /// Time window of a collapse guard (the TC model's t_c): a boundary impact of a disc that collided less than
    /// this long ago is elastic. 0 for rules without a guard.
    fn guard_window(&self) -> f64 {
        0.0
    }

    /// Reject out-of-range parameters, naming the key; `key` is this rule's path (`collision`, or
    /// `collision.inner` for the rule a guard wraps).
    fn validate(&self, _key: &str) -> Result<(), ConfigError> {
        Ok(())
    }

    /// Rough discs: the factor q of the moment of inertia I = q m R² (½ for a uniform disc) when this rule gives
    /// pair collisions a tangential impulse, so the engine tracks each disc's angular velocity. `None` (the
    /// default): smooth discs, no spin kept and nothing paid for it.
    fn inertia(&self) -> Option<f64> {
        None
    }

    /// Rough discs: the tangential restitution β ∈ [−1, 1] of this impact: the contact points' tangential
    /// velocity g_t becomes −β g_t (−1 smooth, +1 perfectly rough). Read only when [`CollisionRule::inertia`] is
    /// `Some`; −1 by default.
    fn tangential_restitution(&self, _impact: &Impact) -> f64 {
        -1.0
    }
}

dyn_clone::clone_trait_object!(CollisionRule);

/// q = ½, the moment-of-inertia factor of a uniform disc (serde default of `inertia`); a solid sphere's 2/5.
pub(crate) fn uniform_disc() -> f64 {
    if crate::types::math::DIM == 2 { 0.5 } else { 0.4 }
}

/// Check a rough rule's shared keys: restitution in [0, 1], tangential restitution in [−1, 1], inertia in (0, 1]
/// (all mass at the rim gives 1).
fn check_rough(key: &str, restitution: f64, tangential: f64, inertia: f64) -> Result<(), ConfigError> {
    check_range(&format!("{key}.restitution"), restitution, 0.0, 1.0)?;
    check_range(&format!("{key}.tangential_restitution"), tangential, -1.0, 1.0)?;
    if !(inertia > 0.0 && inertia <= 1.0) {
        return Err(ConfigError::invalid(
            format!("{key}.inertia"),
            inertia,
            "a moment-of-inertia factor q in (0, 1] (I = q m R²; ½ for a uniform disc, 1 for a ring)",
        ));
    }
    Ok(())
}

/// Rough discs with constant normal and tangential restitution (the standard event-driven model of frictional
/// grains: Huthmann & Zippelius 1997; Luding, Huthmann, McNamara & Zippelius, PRE 58, 3416, 1998).
///
/// ```
/// use granular::collision::{CollisionRule, Rough};
/// use granular::types::Impact;
///
/// let rule = Rough { restitution: 0.9, tangential_restitution: 0.4, inertia: 0.5 };
/// let hit = Impact { normal_speed: 1.0, since_last: [f64::INFINITY; 2], tangential_speed: 0.3 };
/// assert_eq!((rule.restitution(&hit), rule.tangential_restitution(&hit)), (0.9, 0.4));
/// assert_eq!(rule.inertia(), Some(0.5));
/// ```
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rough {
    /// Coefficient of normal restitution e, 0 ≤ e ≤ 1.
    pub restitution: f64,
    /// Coefficient of tangential restitution β, −1 ≤ β ≤ 1.
    pub tangential_restitution: f64,
    /// Moment-of-inertia factor q, I = q m R², 0 < q ≤ 1 (default ½, a uniform disc; 2/5, a solid sphere).
    #[serde(default = "uniform_disc")]
    pub inertia: f64,
}

#[typetag::serde(name = "rough")]
impl CollisionRule for Rough {
    fn restitution(&self, _: &Impact) -> f64 {
        self.restitution
    }
    fn is_elastic(&self) -> bool {
        self.restitution == 1.0 && self.tangential_restitution.abs() == 1.0
    }
    fn validate(&self, key: &str) -> Result<(), ConfigError> {
        check_rough(key, self.restitution, self.tangential_restitution, self.inertia)
    }
    fn inertia(&self) -> Option<f64> {
        Some(self.inertia)
    }
    fn tangential_restitution(&self, _: &Impact) -> f64 {
        self.tangential_restitution
    }
}

/// Rough discs with Coulomb sliding (Walton & Braun 1986; Walton 1993): a contact sticks with tangential
/// restitution β₀ unless that needs a tangential impulse above μ times the normal one; then the discs slide and
/// |J_t| = μ J_n, which is the tangential restitution β = −1 + μ (1 + e) (1 + 1/q) |v_n| / |g_t|. So
/// β = min(β₀, −1 + μ (1 + e)(1 + 1/q) v_n / |g_t|): grazing impacts slide, head-on ones stick.
///
/// ```
/// use granular::collision::{CollisionRule, Walton};
/// use granular::types::Impact;
///
/// let rule = Walton { restitution: 0.8, tangential_restitution: 0.4, friction: 0.1, inertia: 0.5 };
/// let hit = |vt: f64| Impact { normal_speed: 1.0, since_last: [f64::INFINITY; 2], tangential_speed: vt };
/// // Sticking: β₀. Sliding at |g_t| = 2: −1 + 0.1 · 1.8 · 3 / 2 = −0.73.
/// assert_eq!(rule.tangential_restitution(&hit(0.1)), 0.4);
/// assert!((rule.tangential_restitution(&hit(-2.0)) + 0.73).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Walton {
    /// Coefficient of normal restitution e, 0 ≤ e ≤ 1.
    pub restitution: f64,
    /// Tangential restitution β₀ of a sticking contact, −1 ≤ β₀ ≤ 1.
    pub tangential_restitution: f64,
    /// Coulomb friction coefficient μ ≥ 0.
    pub friction: f64,
    /// Moment-of-inertia factor q, I = q m R², 0 < q ≤ 1 (default ½, a uniform disc).
    #[serde(default = "uniform_disc")]
    pub inertia: f64,
}

#[typetag::serde(name = "walton")]
impl CollisionRule for Walton {
    fn restitution(&self, _: &Impact) -> f64 {
        self.restitution
    }
    fn validate(&self, key: &str) -> Result<(), ConfigError> {
        check_rough(key, self.restitution, self.tangential_restitution, self.inertia)?;
        check_range(&format!("{key}.friction"), self.friction, 0.0, f64::MAX)
    }
    fn inertia(&self) -> Option<f64> {
        Some(self.inertia)
    }
    fn tangential_restitution(&self, impact: &Impact) -> f64 {
        let g = impact.tangential_speed.abs();
        let sliding =
            -1.0 + self.friction * (1.0 + self.restitution) * (1.0 + 1.0 / self.inertia) * impact.normal_speed / g;
        // g = 0: nothing to restitute; β₀ (the sliding bound is +∞ there).
        if g > 0.0 { self.tangential_restitution.min(sliding) } else { self.tangential_restitution }
    }
}

/// Elastic collisions, e = 1.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Elastic {}

#[typetag::serde(name = "elastic")]
impl CollisionRule for Elastic {
    fn restitution(&self, _: &Impact) -> f64 {
        1.0
    }
    fn is_elastic(&self) -> bool {
        true
    }
}

/// Constant normal restitution e.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Constant {
    /// Coefficient of normal restitution, 0 ≤ e ≤ 1.
    pub restitution: f64,
}

#[typetag::serde(name = "constant")]
impl CollisionRule for Constant {
    fn restitution(&self, _: &Impact) -> f64 {
        self.restitution
    }
    fn is_elastic(&self) -> bool {
        self.restitution == 1.0
    }
    fn validate(&self, key: &str) -> Result<(), ConfigError> {
        check_range(&format!("{key}.restitution"), self.restitution, 0.0, 1.0)
    }
}

/// Which velocity dependence a [`VelocityDependent`] rule follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dependence {
    /// e(v) = 1 − B v^{3/4} below v₀, e₀ above, B = (1 − e₀) v₀^{−3/4} (Bizon et al. 1998; McNamara & Falcon 2005).
    PowerLaw,
    /// e(v) = 1 − C₁ A κ^{2/5} v^{1/5} + C₂ A² κ^{4/5} v^{2/5} (Schwager & Pöschel 1998; Ramírez et al. 1999),
    /// truncated at second order and clamped to [0, 1].
    Viscoelastic,
}

/// C₁ and C₂ of the viscoelastic series (Ramírez, Pöschel, Brilliantov & Schwager, PRE 60, 4465, 1999).
const VISCOELASTIC_C1: f64 = 1.15344;
const VISCOELASTIC_C2: f64 = 0.79826;

/// Restitution that depends on the normal impact speed.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VelocityDependent {
    /// `power_law` or `viscoelastic`, with its parameters below.
    pub model: Dependence,
    /// power_law: restitution e₀ at and above v₀.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub e0: Option<f64>,
    /// power_law: crossover impact speed v₀ > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v0: Option<f64>,
    /// viscoelastic: dissipative constant A ≥ 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dissipation: Option<f64>,
    /// viscoelastic: elastic constant κ > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kappa: Option<f64>,
}

#[typetag::serde(name = "velocity_dependent")]
impl CollisionRule for VelocityDependent {
    fn restitution(&self, impact: &Impact) -> f64 {
        let v = impact.normal_speed.max(0.0);
        match self.model {
            Dependence::PowerLaw => {
                let (e0, v0) = (self.e0.unwrap_or(1.0), self.v0.unwrap_or(1.0));
                if v >= v0 { e0 } else { 1.0 - (1.0 - e0) * (v / v0).powf(0.75) }
            }
            Dependence::Viscoelastic => {
                let (a, k) = (self.dissipation.unwrap_or(0.0), self.kappa.unwrap_or(1.0));
                let g1 = VISCOELASTIC_C1 * a * k.powf(0.4);
                let g2 = VISCOELASTIC_C2 * a * a * k.powf(0.8);
                (1.0 - g1 * v.powf(0.2) + g2 * v.powf(0.4)).clamp(0.0, 1.0)
            }
        }
    }

    fn validate(&self, key: &str) -> Result<(), ConfigError> {
        let need = |name: &str, v: Option<f64>| {
            v.ok_or_else(|| {
                ConfigError::invalid(
                    format!("{key}.{name}"),
                    "(missing)",
                    format!("a value: `{name}` is required by model = \"{}\"", self.model_name()),
                )
            })
        };
        let forbid = |name: &str, v: Option<f64>| match v {
            Some(x) => Err(ConfigError::invalid(
                format!("{key}.{name}"),
                x,
                format!("no `{name}`: it does not belong to model = \"{}\"", self.model_name()),
            )),
            None => Ok(()),
        };
        match self.model {
            Dependence::PowerLaw => {
                check_range(&format!("{key}.e0"), need("e0", self.e0)?, 0.0, 1.0)?;
                check_positive(&format!("{key}.v0"), need("v0", self.v0)?)?;
                forbid("dissipation", self.dissipation)?;
                forbid("kappa", self.kappa)
            }
            Dependence::Viscoelastic => {
                check_range(&format!("{key}.dissipation"), need("dissipation", self.dissipation)?, 0.0, f64::MAX)?;
                check_positive(&format!("{key}.kappa"), need("kappa", self.kappa)?)?;
                forbid("e0", self.e0)?;
                forbid("v0", self.v0)
            }
        }
    }
}

impl VelocityDependent {
    fn model_name(&self) -> &'static str {
        match self.model {
            Dependence::PowerLaw => "power_law",
            Dependence::Viscoelastic => "viscoelastic",
        }
    }
}

/// The TC model (Luding & McNamara 1998): collisions are elastic when either disc collided less than t_c ago,
/// otherwise the wrapped rule applies. Guards against inelastic collapse. Around a rough rule a guarded collision
/// is also smooth (β = −1): it conserves energy and gives no spin.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tc {
    /// Contact duration t_c ≥ 0.
    pub t_c: f64,
    /// The rule used for collisions not within t_c of a previous one.
    pub inner: Box<dyn CollisionRule>,
}

#[typetag::serde(name = "tc")]
impl CollisionRule for Tc {
    fn restitution(&self, impact: &Impact) -> f64 {
        if impact.since_last[0] < self.t_c || impact.since_last[1] < self.t_c {
            1.0
        } else {
            self.inner.restitution(impact)
        }
    }

    fn is_elastic(&self) -> bool {
        self.inner.is_elastic()
    }

    fn guard_window(&self) -> f64 {
        self.t_c
    }

    fn inertia(&self) -> Option<f64> {
        self.inner.inertia()
    }

    fn tangential_restitution(&self, impact: &Impact) -> f64 {
        if impact.since_last[0] < self.t_c || impact.since_last[1] < self.t_c {
            -1.0
        } else {
            self.inner.tangential_restitution(impact)
        }
    }

    fn validate(&self, key: &str) -> Result<(), ConfigError> {
        check_range(&format!("{key}.t_c"), self.t_c, 0.0, f64::MAX)?;
        self.inner.validate(&format!("{key}.inner"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn impact(v: f64, since: f64) -> Impact {
        Impact { normal_speed: v, since_last: [since, f64::INFINITY], tangential_speed: 0.0 }
    }

    #[test]
    fn power_law_is_continuous_and_saturates() {
        let r = VelocityDependent {
            model: Dependence::PowerLaw,
            e0: Some(0.7),
            v0: Some(2.0),
            dissipation: None,
            kappa: None,
        };
        r.validate("collision").unwrap();
        assert_eq!(r.restitution(&impact(0.0, 1.0)), 1.0);
        assert!((r.restitution(&impact(2.0 - 1e-12, 1.0)) - 0.7).abs() < 1e-11);
        assert_eq!(r.restitution(&impact(5.0, 1.0)), 0.7);
        // Halfway in v^{3/4}: e = 1 − 0.3 × 2^{−3/4}.
        assert!((r.restitution(&impact(1.0, 1.0)) - (1.0 - 0.3 * 0.5f64.powf(0.75))).abs() < 1e-15);
    }

    #[test]
    fn viscoelastic_series_and_its_keys() {
        let r = VelocityDependent {
            model: Dependence::Viscoelastic,
            e0: None,
            v0: None,
            dissipation: Some(0.1),
            kappa: Some(1.0),
        };
        r.validate("collision").unwrap();
        let v: f64 = 1.0;
        let expect = 1.0 - 1.15344 * 0.1 + 0.79826 * 0.01;
        assert!((r.restitution(&impact(v, 1.0)) - expect).abs() < 1e-12);
        assert_eq!(r.restitution(&impact(0.0, 1.0)), 1.0);
        let wrong = VelocityDependent { e0: Some(0.5), ..r };
        let err = wrong.validate("collision").unwrap_err().to_string();
        assert!(err.contains("collision.e0") && err.contains("viscoelastic"), "{err}");
        let missing = VelocityDependent { kappa: None, ..r };
        assert!(missing.validate("collision").unwrap_err().to_string().contains("collision.kappa"));
    }

    #[test]
    fn tc_model_is_elastic_within_t_c() {
        let r = Tc { t_c: 1e-3, inner: Box::new(Constant { restitution: 0.3 }) };
        assert_eq!(r.restitution(&impact(1.0, 5e-4)), 1.0);
        assert_eq!(r.restitution(&impact(1.0, 2e-3)), 0.3);
        let bad = Tc { t_c: 1e-3, inner: Box::new(Constant { restitution: 3.0 }) };
        assert!(bad.validate("collision").unwrap_err().to_string().contains("collision.inner.restitution"));
    }
}
