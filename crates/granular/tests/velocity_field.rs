//! The velocity-field observer on a bed in equilibrium: elastic discs over a thermal base between elastic side
//! walls have no mean flow (no rolls, χ² of the column circulation ≈ 1 per column) and the base's temperature
//! in every cell they fill.

use granular::config::Scene;
use granular::engine::Gravity;
use granular::observe::Observer;
use granular::observe::flow::VelocityField;
use granular::scene::build;

#[test]
fn an_equilibrium_bed_over_a_thermal_base_has_no_mean_flow() {
    let text = r#"
        seed = 5
        [domain]
        size = [96.0, 40.0]
        gravity = [0.0, -1.0]
        [[particles]]
        count = 288
        placement = "random"
        region = [[0.0, 0.0], [96.0, 12.0]]
        temperature = 1.0
        [[boundary]]
        type = "thermal_base"
        temperature = 1.0
        [[boundary]]
        type = "wall"
        point = [0.0, 0.0]
        normal = [1.0, 0.0]
        [[boundary]]
        type = "wall"
        point = [96.0, 0.0]
        normal = [-1.0, 0.0]
        [run]
        time = 1.0
    "#;
    let scene = Scene::parse(text, "velocity_field test", &[]).unwrap();
    let mut sim = build(&scene, Gravity { g: [0.0, -1.0] }).unwrap();
    sim.run(200.0, u64::MAX);
    let mut obs = VelocityField::new(8.0, 1.0, 6.0);
    obs.setup(&sim);
    for k in 1..=6000 {
        sim.run(200.0 + k as f64, u64::MAX);
        obs.sample(&sim);
    }
    let r = obs.report(0.0);
    let s = r.summary;
    eprintln!("{s:?}");
    assert!(s.blocks >= 16 && s.columns == 12, "{s:?}");
    // χ²/column over 12 columns has mean 1 and standard deviation √(2/12) = 0.41: 2.6 is 4 of them.
    assert!(s.circulation_chi2 < 2.6, "χ²/column {}", s.circulation_chi2);
    assert!(s.circulation.mean < 4.0 * s.circulation.stderr, "{:?}", s.circulation);
    assert_eq!(s.rolls, 0);
    // Equilibrium: T = T_w = 1 in every well-filled cell (the deepest rows hold ~0.3 discs per σ²).
    let mut checked = 0;
    for (c, (&t, &e)) in r.temperature.0.iter().zip(&r.temperature.1).enumerate() {
        if r.density.0[c] > 0.05 {
            assert!(e < 0.05, "cell {c}: error bar {e} too large to decide");
            assert!((t - 1.0).abs() < 4.0 * e + 0.01, "cell {c}: T = {t} ± {e}");
            checked += 1;
        }
    }
    assert!(checked >= 48, "{checked} cells checked");
}
