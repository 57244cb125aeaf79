//! Presets: physical parameters in, a ready [`Scene`] out. A scene file selects one with a `[scenario]` table
//! (`type = "vibrated_box"`, …), which expands into the scene's domain, particles, collision and boundaries.

mod presets;
mod vibrated_box;

pub use presets::{Compartments, Cooling, Equilibrium, ThermalStrip};
pub use vibrated_box::{Derived, VibratedBox};

use crate::config::ConfigError;
use serde::{Deserialize, Serialize};

/// A scenario selectable from a scene file.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Scenario {
    /// The paper's vibrated box (Sunthar & Kumaran).
    VibratedBox(VibratedBox),
    /// Elastic hard discs in a periodic square box.
    Equilibrium(Equilibrium),
    /// Homogeneous cooling at constant restitution.
    Cooling(Cooling),
    /// A strip between a thermal wall and an elastic wall.
    ThermalStrip(ThermalStrip),
    /// Eggers' two vibrated compartments.
    Compartments(Compartments),
}

impl Scenario {
    /// The generated tables; the file's own `seed` and `[run]` are kept.
    pub fn tables(&self) -> Result<toml::Table, ConfigError> {
        match self {
            Scenario::VibratedBox(b) => b.tables(),
            Scenario::Equilibrium(s) => s.tables(),
            Scenario::Cooling(s) => s.tables(),
            Scenario::ThermalStrip(s) => s.tables(),
            Scenario::Compartments(s) => s.tables(),
        }
    }

    /// What the scenario derived, as TOML comments.
    pub fn describe(&self) -> Result<String, ConfigError> {
        match self {
            Scenario::VibratedBox(b) => b.describe(),
            other => Ok(format!("# scenario: {}\n", toml::to_string(other).unwrap_or_default().replace('\n', "; "))),
        }
    }

    /// Observers the scenario's runs need by default.
    pub fn observables(&self) -> Vec<String> {
        match self {
            Scenario::VibratedBox(_) | Scenario::Compartments(_) => vec!["box".into()],
            _ => vec![],
        }
    }
}

use crate::config::Scene;

/// A scenario with a seed and a one-unit run, as a scene (the presets below are always valid).
fn preset(scenario: Scenario, seed: u64) -> Scene {
    let mut table = toml::Table::new();
    table.insert("seed".into(), toml::Value::Integer(seed as i64));
    table.insert("scenario".into(), toml::Value::try_from(&scenario).expect("scenario serialises"));
    let text = format!("{}\n[run]\ntime = 1.0\n", toml::to_string(&table).expect("table serialises"));
    Scene::parse(&text, "preset", &[]).expect("presets are valid scenes")
}

/// Elastic hard-disc gas of `n` discs at area fraction `phi`, T = 1, started from a square lattice.
pub fn equilibrium(n: u64, phi: f64, seed: u64) -> Scene {
    preset(Scenario::Equilibrium(Equilibrium { count: n, area_fraction: phi, temperature: 1.0 }), seed)
}

/// Homogeneous cooling of `n` discs with constant restitution `alpha` at area fraction `phi`, T₀ = 1.
pub fn cooling(n: u64, phi: f64, alpha: f64, seed: u64) -> Scene {
    preset(Scenario::Cooling(Cooling { count: n, area_fraction: phi, restitution: alpha, temperature: 1.0 }), seed)
}

#[cfg(test)]
mod tests {
    use crate::config::Scene;

    fn scene(body: &str) -> Scene {
        Scene::parse(&format!("[scenario]\n{body}\n[run]\ntime = 1.0\n"), "scenario", &[]).unwrap()
    }

    #[test]
    fn every_scenario_expands_to_a_valid_scene() {
        let s = scene("type = \"equilibrium\"\ncount = 100\narea_fraction = 0.5");
        assert!((s.domain.size[0] - (100.0 * std::f64::consts::PI / 2.0f64).sqrt()).abs() < 1e-12);
        assert!(s.collision.is_elastic());
        let s = scene("type = \"cooling\"\ncount = 100\narea_fraction = 0.1\nrestitution = 0.9");
        assert!(!s.collision.is_elastic() && s.boundary.is_empty());
        let s = scene("type = \"thermal_strip\"\ncount = 50\nwidth = 20.0\nheight = 20.0\nwall_temperature = 2.0");
        assert_eq!(s.boundary.len(), 2);
        let s = scene(
            "type = \"compartments\"\ncount = 100\nchamber_width = 20.0\nslit_height = 5.0\nslit_width = 2.0\n\
             divider_height = 30.0\nrestitution = 0.9\nbase = { type = \"vibrating_base\", amplitude = 0.1, omega = 30.0 }",
        );
        assert_eq!(s.boundary.len(), 4);
        assert_eq!(s.run.observables, vec!["box".to_string()]);
        let shown = s.to_toml();
        assert!(Scene::parse(&shown, "shown", &[]).is_ok(), "{shown}");
    }

    #[test]
    fn scenario_errors_name_their_key() {
        let e = Scene::parse(
            "[scenario]\ntype = \"cooling\"\ncount = 10\narea_fraction = 0.1\nrestitution = 3.0\n[run]\ntime = 1.0",
            "s",
            &[],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("scenario.restitution"), "{e}");
        let e = Scene::parse(
            "[scenario]\ntype = \"vibrated_box\"\n[domain]\nsize = [1.0, 1.0]\n[run]\ntime = 1.0",
            "s",
            &[],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("`domain`") && e.contains("[scenario] generates it"), "{e}");
    }
}
