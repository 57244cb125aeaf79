//! Presets: physical parameters in, a ready [`Scene`] out. A scene file selects one with a `[scenario]` table
//! (`type = "vibrated_box"`, …), which expands into the scene's domain, particles, collision and boundaries;
//! each is a [`Scenario`] plug-in in its own file.

// Scenarios written for discs only so far (walls and lattices of the plane); spheres have `equilibrium` and
// `cooling`.
#[cfg(not(feature = "dim3"))]
mod compartments;
mod cooling;
mod crystal;
mod equilibrium;
#[cfg(not(feature = "dim3"))]
mod thermal_strip;
mod vibrated_box;

#[cfg(not(feature = "dim3"))]
pub use compartments::Compartments;
pub use cooling::Cooling;
pub use crystal::Crystal;
pub use equilibrium::Equilibrium;
#[cfg(not(feature = "dim3"))]
pub use thermal_strip::ThermalStrip;
pub use vibrated_box::{BoxRows, Derived, RoughBox, VibratedBox, WallVelocity};

use crate::collision::CollisionRule;
use crate::config::{Axis, Domain, Particles, Placement, Run, Scenario, Scene};
use crate::types::math::DIM;
use crate::types::{ConfigError, check_range};

/// A scenario's `dimensions` key: absent, or this library's dimension.
fn check_dimensions(dimensions: Option<u64>) -> Result<(), ConfigError> {
    match dimensions {
        None => Ok(()),
        Some(d) if d == DIM as u64 => Ok(()),
        Some(d) => Err(ConfigError::invalid(
            "scenario.dimensions",
            d,
            if DIM == 2 {
                "2: this is the disc library (spheres are granular3d's; the granular binary dispatches on the key)"
            } else {
                "3: this is the sphere library (discs are granular's; the granular binary dispatches on the key)"
            },
        )),
    }
}

/// Every axis, for a periodic box.
fn all_axes() -> Vec<Axis> {
    #[cfg(not(feature = "dim3"))]
    {
        vec![Axis::X, Axis::Y]
    }
    #[cfg(feature = "dim3")]
    {
        vec![Axis::X, Axis::Y, Axis::Z]
    }
}

/// Side of the square periodic box holding `n` discs of diameter 1 at area fraction φ: L = √(nπ/(4φ)); spheres:
/// the cube's at volume fraction φ, L = ∛(nπ/(6φ)).
fn periodic_side(key: &str, n: u64, phi: f64) -> Result<f64, ConfigError> {
    #[cfg(not(feature = "dim3"))]
    check_range(&format!("scenario.{key}"), phi, 1e-9, 0.78)?;
    // Below close packing, π/(3√2) ≈ 0.7405.
    #[cfg(feature = "dim3")]
    check_range(&format!("scenario.{key}"), phi, 1e-9, 0.74)?;
    if n == 0 {
        return Err(ConfigError::invalid("scenario.count", 0, "an integer ≥ 1"));
    }
    #[cfg(not(feature = "dim3"))]
    {
        Ok((n as f64 * std::f64::consts::PI / (4.0 * phi)).sqrt())
    }
    #[cfg(feature = "dim3")]
    {
        Ok((n as f64 * std::f64::consts::PI / (6.0 * phi)).cbrt())
    }
}

fn periodic_box(n: u64, phi: f64, temperature: f64, rule: Box<dyn CollisionRule>) -> Result<Scene, ConfigError> {
    let l = periodic_side("area_fraction", n, phi)?;
    check_range("scenario.temperature", temperature, 0.0, f64::MAX)?;
    Ok(Scene {
        domain: Domain { size: [l; DIM], periodic: all_axes(), ..Domain::default() },
        particles: vec![Particles { count: n, placement: Placement::Lattice, temperature, ..Particles::default() }],
        collision: rule,
        ..Scene::default()
    })
}

fn unit() -> f64 {
    1.0
}

/// A scenario with a seed and a one-unit run, as a scene (the presets below are always valid).
fn preset(scenario: &dyn Scenario, seed: u64) -> Scene {
    let run = Run { time: Some(1.0), ..Run::default() };
    Scene::from_scenario(seed, scenario, run, "preset").expect("presets are valid scenes")
}

/// Elastic hard-disc gas of `n` discs at area fraction `phi`, T = 1, started from a square lattice.
pub fn equilibrium(n: u64, phi: f64, seed: u64) -> Scene {
    preset(&Equilibrium { count: n, area_fraction: phi, temperature: 1.0, dimensions: None }, seed)
}

/// Homogeneous cooling of `n` discs with constant restitution `alpha` at area fraction `phi`, T₀ = 1.
pub fn cooling(n: u64, phi: f64, alpha: f64, seed: u64) -> Scene {
    preset(&Cooling { count: n, area_fraction: phi, restitution: alpha, temperature: 1.0, dimensions: None }, seed)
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
        assert_eq!(s.run.observables, vec![crate::config::ObserverSpec::Name("box".into())]);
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
