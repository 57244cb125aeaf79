//! The `lateral_pressure` observer against two exact identities of an elastic bed in equilibrium over a thermal
//! base, between flat side walls (W = 52, N = 3 discs per unit width, T_w = 10: base area fraction ≈ 0.24, so
//! the collisional part is a third of the total):
//! - the virial theorem in x: P (W − σ) = Σ m v_x² + ½ Σ_pairs r_ij·Δp / t (the pair virial's xx part is half of
//!   its trace in an isotropic equilibrium gas);
//! - hydrostatic balance with p_xx = p_yy: P = g Σ m (y − r) / (W − σ).
//!   The ideal-gas part alone is N_tot T_w / (W − σ).

use granular::config::Scene;
use granular::engine::{FreeFlight, Simulation};
use granular::observe::Observer;
use granular::observe::lateral::LateralPressure;
use granular::scene::{WithSimulation, build_and};

const SCENE: &str = r#"
    seed = 5
    [domain]
    size = [52.0, 120.0]
    gravity = [0.0, -1.0]
    [[particles]]
    count = 156
    placement = "random"
    region = [[0.0, 0.0], [52.0, 30.0]]
    temperature = 10.0
    [[boundary]]
    type = "thermal_base"
    temperature = 10.0
    [[boundary]]
    type = "wall"
    point = [0.0, 0.0]
    normal = [1.0, 0.0]
    [[boundary]]
    type = "wall"
    point = [52.0, 0.0]
    normal = [-1.0, 0.0]
    [run]
    time = 1.0
"#;

struct Measure;
impl WithSimulation for Measure {
    type Output = (granular::observe::lateral::LateralSummary, f64);
    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Self::Output {
        let mut obs = LateralPressure::default();
        obs.setup(&sim);
        sim.run(200.0, u64::MAX);
        let (t0, v0) = (sim.time(), sim.counters().virial);
        for k in 0..=20_000 {
            sim.run(t0 + 0.5 * k as f64, u64::MAX);
            obs.sample(&sim);
        }
        let virial_rate = (sim.counters().virial - v0) / (sim.time() - t0);
        (obs.summary(t0), virial_rate)
    }
}

#[test]
fn wall_impulse_equals_the_x_virial_and_the_weight_moment_of_an_elastic_bed() {
    let scene = Scene::parse(SCENE, "lateral", &[]).unwrap();
    let (s, virial_rate) = build_and(&scene, Measure).unwrap();
    let span = 51.0;
    let p = s.pressure;
    eprintln!(
        "P = {} ± {}, per wall {:?}, kinetic {:?}, weight moment {:?}",
        p.mean, p.stderr, s.per_wall, s.kinetic, s.weight_moment
    );
    assert_eq!(s.walls, 2);
    assert!(p.stderr < 0.01 * p.mean, "error too large to decide: {p:?}");
    // Virial theorem in x (the kinetic part's error and the pressure's, combined).
    let virial = s.kinetic.mean + 0.5 * virial_rate / span;
    let err = p.stderr.hypot(s.kinetic.stderr);
    assert!((p.mean - virial).abs() < 3.0 * err, "P = {} against kinetic + virial {virial} (± {err})", p.mean);
    // Hydrostatic balance.
    let err = p.stderr.hypot(s.weight_moment.stderr);
    assert!(
        (p.mean - s.weight_moment.mean).abs() < 3.0 * err,
        "P = {} against g Σ(y − r)/(W − σ) = {:?}",
        p.mean,
        s.weight_moment
    );
    // The kinetic part is the ideal gas at T_w; the collisional part is positive and substantial.
    let ideal = 156.0 * 10.0 / span;
    assert!((s.kinetic.mean - ideal).abs() < 3.0 * s.kinetic.stderr + 1e-3 * ideal, "{:?} vs {ideal}", s.kinetic);
    assert!(p.mean > 1.2 * ideal && p.mean < 2.0 * ideal, "P = {} against N T = {ideal}", p.mean);
    // Left and right walls agree.
    let [l, r] = s.per_wall;
    assert!((l.mean - r.mean).abs() < 3.0 * l.stderr.hypot(r.stderr), "{l:?} {r:?}");
}
