//! The paper's box: well below the transition (ε = 0.2) the bed stays uniform; well above (ε = 0.75) it separates,
//! judged by the order parameter against its value for uniformly random columns, √(6/N), with error bars,
//! over t = 6000–12000.

use granular::config::Scene;
use granular::engine::Gravity;
use granular::observe::bed::BoxObserver;
use granular::scene::build;

fn order(epsilon: f64) -> (f64, f64, f64) {
    let text = format!("seed = 5\n[scenario]\ntype = \"vibrated_box\"\nepsilon = {epsilon:?}\n[run]\ntime = 1.0\n");
    let scene = Scene::parse(&text, "box", &[]).unwrap();
    let mut sim = build(&scene, Gravity { g: [0.0, -1.0] }).unwrap();
    let side = vec![1, 2];
    let mut obs = BoxObserver::new(624.0, sim.len(), 0.0, side);
    for k in 1..=6000 {
        sim.run(2.0 * k as f64, u64::MAX);
        obs.sample(&sim);
    }
    let r = obs.report(6000.0);
    eprintln!(
        "ε = {epsilon}: order {:.4} ± {:.4} (uniform {:.4})",
        r.summary.order_parameter.mean, r.summary.order_parameter.stderr, r.summary.order_parameter_uniform
    );
    (r.summary.order_parameter.mean, r.summary.order_parameter.stderr, r.summary.order_parameter_uniform)
}

#[test]
fn uniform_below_the_transition_and_separated_above() {
    let (low, low_err, uniform) = order(0.2);
    assert!(low_err < 0.1 * uniform, "error bar too large to decide");
    assert!((low - uniform).abs() < 3.0 * low_err + 0.1 * uniform, "ε = 0.2 is not uniform: {low} ± {low_err}");
    let (high, high_err, _) = order(0.75);
    // Separation nucleates at a random time: by t = 6000 every seed tried (5–8) had separated, with order
    // 0.23–0.34 over t = 6000–12000; require twice the uniform value and 4σ above it.
    assert!(high > 2.0 * uniform && high - uniform > 4.0 * high_err, "ε = 0.75 did not separate: {high} ± {high_err}");
}
