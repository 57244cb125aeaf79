//! The `crystal` scenario for spheres: a face-centred cubic cube of k³ unit cells in a periodic box.
//!
//! Criteria, written before the runs: every sphere of `count = 4k³` at volume fraction φ has exactly 12 nearest
//! neighbours at a/√2, a = (2π/(3φ))^⅓ (minimum-image distances, to 10⁻¹²), and the box is k a on each side; a
//! count that is not 4k³, a `per_row`, or φ at close packing π/(3√2) is refused naming its key.

use granular3d::config::Scene;
use granular3d::scene::initial_discs;

fn crystal(extra: &str) -> Result<Scene, granular3d::types::ConfigError> {
    let text = format!("[scenario]\ntype = \"crystal\"\ndimensions = 3\n{extra}\n[run]\ntime = 1.0\n");
    Scene::parse(&text, "crystal", &[])
}

#[test]
fn an_fcc_crystal_has_twelve_neighbours_at_the_lattice_spacing() {
    let (k, phi) = (5.0, 0.6);
    let scene = crystal("count = 500\narea_fraction = 0.6").unwrap();
    let a = (2.0 * std::f64::consts::PI / (3.0 * phi)).cbrt();
    let l = scene.domain.size[0];
    assert!((l - k * a).abs() < 1e-12 && scene.domain.size == [l; 3], "{:?}", scene.domain.size);
    let discs = initial_discs(&scene).unwrap();
    let nearest = a / 2f64.sqrt();
    for (i, p) in discs.iter().enumerate() {
        let mut close = 0;
        let mut least = f64::INFINITY;
        for (j, q) in discs.iter().enumerate() {
            if i == j {
                continue;
            }
            let d: f64 = (0..3)
                .map(|c| {
                    let x = p.pos[c] - q.pos[c];
                    (x - l * (x / l).round()).powi(2)
                })
                .sum::<f64>()
                .sqrt();
            least = least.min(d);
            close += usize::from(d < nearest * (1.0 + 1e-9));
        }
        assert!((least - nearest).abs() < 1e-12 && close == 12, "sphere {i}: {close} at {least} (a/√2 = {nearest})");
    }
    let volume: f64 = discs.len() as f64 * std::f64::consts::PI / 6.0 / l.powi(3);
    assert!((volume - phi).abs() < 1e-12, "φ = {volume}");
}

#[test]
fn a_crystal_the_lattice_cannot_make_is_refused_naming_the_key() {
    for (extra, key) in [
        ("count = 501\narea_fraction = 0.6", "scenario.count"),
        ("count = 500\narea_fraction = 0.6\nper_row = 10", "scenario.per_row"),
        ("count = 500\narea_fraction = 0.7405", "scenario.area_fraction"),
    ] {
        let err = crystal(extra).unwrap_err().to_string();
        assert!(err.contains(key), "{extra}: {err}");
    }
}
