//! The paper's box under both readings of the wall velocity: well below the transition (ε = 0.2) the bed stays
//! uniform; well above (ε = 0.75) it separates, judged by the order parameter against its value for uniformly
//! random columns, √(6/N), with error bars, and by the dense-region criterion of `observe::bed` (the fraction
//! of samples holding a dense region), over t = 6000–12000. The readings' drives set the bed's temperature:
//! T ≈ T_ref under `amplitude` (aω = U₀) and ≈ 2 T_ref under `rms` (aω = √2 U₀), `docs/model.md`.

use granular::config::Scene;
use granular::engine::Gravity;
use granular::observe::bed::{BoxObserver, BoxSummary};
use granular::scene::build;

/// The bed's summary over t = 6000–12000 and its mean temperature Σ v²/2N there.
fn run(epsilon: f64, reading: &str) -> (BoxSummary, f64) {
    let text = format!(
        "seed = 5\n[scenario]\ntype = \"vibrated_box\"\nepsilon = {epsilon:?}\nwall_velocity = \"{reading}\"\n[run]\ntime = 1.0\n"
    );
    let scene = Scene::parse(&text, "box", &[]).unwrap();
    let mut sim = build(&scene, Gravity { g: [0.0, -1.0] }).unwrap();
    let side = vec![1, 2];
    let mut obs = BoxObserver::new(624.0, sim.len(), 0.0, side);
    let mut temperature = vec![];
    for k in 1..=6000 {
        sim.run(2.0 * k as f64, u64::MAX);
        obs.sample(&sim);
        if k > 3000 {
            temperature.push(sim.kinetic_energy() / sim.len() as f64);
        }
    }
    let r = obs.report(6000.0).summary;
    eprintln!(
        "{reading}, ε = {epsilon}: order {:.4} ± {:.4} (uniform {:.4}), separated fraction {:.3}",
        r.order_parameter.mean, r.order_parameter.stderr, r.order_parameter_uniform, r.separated_fraction.mean
    );
    (r, temperature.iter().sum::<f64>() / temperature.len() as f64)
}

fn check(reading: &str, t_over_ref: f64) {
    let t_ref = std::f64::consts::PI / (4.0 * 0.077);
    let (low, _) = run(0.2, reading);
    let (o, e, uniform) = (low.order_parameter.mean, low.order_parameter.stderr, low.order_parameter_uniform);
    assert!(e < 0.1 * uniform, "error bar too large to decide");
    assert!((o - uniform).abs() < 3.0 * e + 0.1 * uniform, "{reading}, ε = 0.2 is not uniform: {o} ± {e}");
    assert!(low.separated_fraction.mean < 0.25, "{reading}, ε = 0.2: {:?}", low.separated_fraction);
    let (high, t) = run(0.75, reading);
    let (o, e) = (high.order_parameter.mean, high.order_parameter.stderr);
    // Separation nucleates at a random time: by t = 6000 every seed tried had separated. Require twice the
    // uniform value and 4σ above it, and a dense region in most samples.
    assert!(o > 2.0 * uniform && o - uniform > 4.0 * e, "{reading}, ε = 0.75 did not separate: {o} ± {e}");
    assert!(high.separated_fraction.mean > 0.5, "{reading}, ε = 0.75: {:?}", high.separated_fraction);
    // The bed's temperature (fluctuating by a few per cent between runs): within 15 % of the reading's.
    assert!((t / (t_over_ref * t_ref) - 1.0).abs() < 0.15, "{reading}: T = {t}, expected ≈ {t_over_ref} T_ref");
}

#[test]
fn amplitude_reading_uniform_below_the_transition_and_separated_above() {
    check("amplitude", 1.0);
}

#[test]
fn rms_reading_uniform_below_the_transition_and_separated_above() {
    check("rms", 2.0);
}
