//! The paper's vibrated box (Sunthar & Kumaran): inelastic discs under gravity in a box of width W with elastic
//! side walls, an open top and a vibrating base. Parameters map to the engine's as `docs/model.md` derives
//! from the paper's definitions:
//! N_discs = Nσ W, T_ref = π Nσ / (4ν°), e = √(1 − 2√2 ε/(π Nσ)), U₀ = √(ε T_ref), ω = (g/√T_ref)/ratio,
//! a = √2 U₀/ω (σ = m = g = 1).

use crate::boundary::{Drive, base_model};
use crate::config::{ConfigError, Scenario, check_positive, check_range};
use serde::{Deserialize, Serialize};

fn one() -> f64 {
    1.0
}
fn epsilon() -> f64 {
    0.75
}
fn nu0() -> f64 {
    0.077
}
fn ratio() -> f64 {
    0.01
}
fn width() -> f64 {
    624.0
}
fn tc_default() -> f64 {
    1e-4
}
fn base() -> toml::Table {
    let mut t = toml::Table::new();
    t.insert("type".into(), toml::Value::String("vibrating_base".into()));
    t
}

/// The paper's control parameters.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VibratedBox {
    /// Monolayers at rest, Nσ (N discs per unit width).
    #[serde(default = "one")]
    pub n_sigma: f64,
    /// ε = U₀²/T_ref.
    #[serde(default = "epsilon")]
    pub epsilon: f64,
    /// Area fraction at the base, ν° = π N g σ²/(4T).
    #[serde(default = "nu0")]
    pub nu0: f64,
    /// (g/√T_ref)/ω: bed frequency over wall frequency.
    #[serde(default = "ratio")]
    pub frequency_ratio: f64,
    /// Box width W.
    #[serde(default = "width")]
    pub width: f64,
    /// The base model: `type` and any of its keys; `amplitude` and `omega` (vibrating and stochastic bases),
    /// `temperature` (thermal, default T_ref) and `speed` (sawtooth, default aω) are derived unless given.
    #[serde(default = "base")]
    pub base: toml::Table,
    /// Restitution of the side walls.
    #[serde(default = "one")]
    pub wall_restitution: f64,
    /// TC-model contact time (Luding & McNamara 1998): a collision within t_c of a disc's previous one is elastic.
    /// Guards the dense region against inelastic collapse at e ≈ 0.57; 0 switches the guard off.
    #[serde(default = "tc_default")]
    pub t_c: f64,
    /// Height of the cell grid (discs may fly above it); default 8 T_ref/g + 4Nσ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
}

impl Default for VibratedBox {
    fn default() -> Self {
        VibratedBox {
            n_sigma: one(),
            epsilon: epsilon(),
            nu0: nu0(),
            frequency_ratio: ratio(),
            width: width(),
            base: base(),
            wall_restitution: one(),
            t_c: tc_default(),
            height: None,
        }
    }
}

/// Engine parameters derived from the paper's.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Derived {
    /// Number of discs, N = Nσ W.
    pub discs: u64,
    /// Restitution e = √(1 − 2√2 ε / (π Nσ)).
    pub restitution: f64,
    /// Reference temperature T_ref = π Nσ / (4 ν°).
    pub t_ref: f64,
    /// U₀ = √(ε T_ref): the base's rms velocity.
    pub u0: f64,
    /// Base angular frequency ω = 1 / (√T_ref × frequency_ratio).
    pub omega: f64,
    /// Base amplitude a = aω / ω.
    pub amplitude: f64,
    /// aω = √2 U₀.
    pub wall_speed: f64,
}

impl Derived {
    /// The drive every base model takes its parameters from: the vibration (a, ω), with T_ref as its thermal
    /// equivalent.
    pub fn drive(&self) -> Drive {
        Drive { amplitude: self.amplitude, omega: self.omega, temperature: self.t_ref }
    }
}

impl VibratedBox {
    /// The paper's mapping (Sunthar & Kumaran, section 2; see the module documentation).
    ///
    /// ```
    /// use granular::config::Scene;
    /// use granular::scenarios::VibratedBox;
    ///
    /// // The paper's reference point, Nσ = 1 and ε = 0.75 (`granular config show scenes/paper.toml`).
    /// let d = VibratedBox { epsilon: 0.75, ..VibratedBox::default() }.derive()?;
    /// assert!((d.restitution - 0.569880).abs() < 1e-6);
    /// assert!((d.t_ref - 10.199976).abs() < 1e-6);
    /// # Ok::<(), granular::config::ConfigError>(())
    /// ```
    pub fn derive(&self) -> Result<Derived, ConfigError> {
        check_positive("scenario.n_sigma", self.n_sigma)?;
        check_positive("scenario.nu0", self.nu0)?;
        check_positive("scenario.frequency_ratio", self.frequency_ratio)?;
        check_positive("scenario.width", self.width)?;
        check_range("scenario.wall_restitution", self.wall_restitution, 0.0, 1.0)?;
        check_range("scenario.t_c", self.t_c, 0.0, f64::MAX)?;
        let most = std::f64::consts::PI * self.n_sigma / (2.0 * std::f64::consts::SQRT_2);
        check_range("scenario.epsilon", self.epsilon, 0.0, most)?;
        let t_ref = std::f64::consts::PI * self.n_sigma / (4.0 * self.nu0);
        let restitution =
            (1.0 - 2.0 * std::f64::consts::SQRT_2 * self.epsilon / (std::f64::consts::PI * self.n_sigma)).sqrt();
        let u0 = (self.epsilon * t_ref).sqrt();
        let omega = 1.0 / (t_ref.sqrt() * self.frequency_ratio);
        let wall_speed = std::f64::consts::SQRT_2 * u0;
        let discs = (self.n_sigma * self.width).round();
        if discs < 1.0 || discs > crate::config::MAX_DISCS as f64 {
            return Err(ConfigError::invalid(
                "scenario.width",
                self.width,
                "a width holding 1 to 10⁸ discs at this n_sigma",
            ));
        }
        Ok(Derived { discs: discs as u64, restitution, t_ref, u0, omega, amplitude: wall_speed / omega, wall_speed })
    }
}

#[typetag::serde(name = "vibrated_box")]
impl Scenario for VibratedBox {
    /// The scene's generated tables (domain, particles, collision, boundary) as TOML.
    fn tables(&self) -> Result<toml::Table, ConfigError> {
        let d = self.derive()?;
        let height = self.height.unwrap_or(8.0 * d.t_ref + 4.0 * self.n_sigma);
        check_positive("scenario.height", height)?;
        let mut base = self.base.clone();
        let kind = base.get("type").and_then(|v| v.as_str()).unwrap_or("").to_string();
        // The base model takes what it needs from the drive; the paper's reference temperature is its thermal
        // equivalent.
        let model = base_model("scenario.base.type", &kind)?;
        let drive = d.drive();
        model.fill(&drive, &mut base);
        // Lowest base position: the grid starts there.
        let floor = model.lowest(&drive);
        let layer = (self.n_sigma * std::f64::consts::PI / (4.0 * 0.25)).max(2.0);
        let w = self.width;
        let text = format!(
            r#"
            [domain]
            size = [{w:?}, {height:?}]
            origin = [0.0, {floor:?}]
            gravity = [0.0, -1.0]
            cell_size = 4.0
            [[particles]]
            count = {discs}
            placement = "random"
            region = [[0.0, {y0:?}], [{w:?}, {y1:?}]]
            temperature = {t:?}
            [collision]
            type = "tc"
            t_c = {tc:?}
            inner = {{ type = "constant", restitution = {e:?} }}
            [[boundary]]
            type = "wall"
            point = [0.0, 0.0]
            normal = [1.0, 0.0]
            restitution = {ew:?}
            [[boundary]]
            type = "wall"
            point = [{w:?}, 0.0]
            normal = [-1.0, 0.0]
            restitution = {ew:?}
            "#,
            discs = d.discs,
            y0 = d.amplitude + 0.01,
            y1 = d.amplitude + 0.01 + layer,
            t = d.t_ref,
            e = d.restitution,
            ew = self.wall_restitution,
            tc = self.t_c,
        );
        let mut table: toml::Table = toml::from_str(&text).expect("generated scene parses");
        if let Some(toml::Value::Array(b)) = table.get_mut("boundary") {
            b.insert(0, toml::Value::Table(base));
        }
        Ok(table)
    }

    /// Derived values as TOML comment lines, for `granular config show`.
    fn describe(&self) -> Result<Option<String>, ConfigError> {
        let d = self.derive()?;
        Ok(Some(format!(
            "# vibrated_box: Nσ = {}, ε = {}, ν° = {}, (g/√T)/ω = {}, W = {}\n\
             # derived: discs = {}, e = {:.6}, T_ref = {:.6}, U₀ = {:.6}, aω = {:.6}, ω = {:.6}, a = {:.6}; TC guard t_c = {}\n",
            self.n_sigma,
            self.epsilon,
            self.nu0,
            self.frequency_ratio,
            self.width,
            d.discs,
            d.restitution,
            d.t_ref,
            d.u0,
            d.wall_speed,
            d.omega,
            d.amplitude,
            self.t_c
        )))
    }

    fn observables(&self) -> Vec<String> {
        vec!["box".into()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn papers_values_map_as_physics_md_states() {
        let d = VibratedBox::default().derive().unwrap();
        // The paper's values (docs/model.md): e ≈ 0.570, T_ref ≈ 10.2, aω ≈ 3.91, ω ≈ 31.3, a ≈ 0.125, N = 624.
        assert_eq!(d.discs, 624);
        assert!((d.restitution - 0.570).abs() < 5e-4, "{}", d.restitution);
        assert!((d.t_ref - 10.2).abs() < 0.05, "{}", d.t_ref);
        assert!((d.wall_speed - 3.91).abs() < 5e-3, "{}", d.wall_speed);
        assert!((d.omega - 31.3).abs() < 0.05, "{}", d.omega);
        assert!((d.amplitude - 0.125).abs() < 5e-4, "{}", d.amplitude);
        // Exact identities behind those numbers.
        let pi = std::f64::consts::PI;
        assert!((d.t_ref - pi / (4.0 * 0.077)).abs() < 1e-12);
        assert!((d.restitution.powi(2) - (1.0 - 2.0 * 2f64.sqrt() * 0.75 / pi)).abs() < 1e-12);
        assert!((d.u0 * d.u0 - 0.75 * d.t_ref).abs() < 1e-12);
        assert!((d.omega * d.t_ref.sqrt() - 100.0).abs() < 1e-9);
        assert!((d.amplitude * d.omega - 2f64.sqrt() * d.u0).abs() < 1e-12);
    }

    #[test]
    fn epsilon_beyond_total_inelasticity_is_refused() {
        let b = VibratedBox { epsilon: 2.0, ..VibratedBox::default() };
        let err = b.derive().unwrap_err().to_string();
        assert!(err.contains("scenario.epsilon"), "{err}");
    }
}
