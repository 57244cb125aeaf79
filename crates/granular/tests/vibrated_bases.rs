//! In the small-amplitude, high-frequency limit (a = 10⁻³σ, ω = 10³ × the bed frequency, aω = 1) the exact
//! vibrating base and the flux-weighted stochastic base drive a dilute inelastic bed to the same temperature; the
//! unweighted stochastic base, which injects about half the energy, gives a clearly lower one.

use granular::config::Scene;
use granular::engine::Gravity;
use granular::scene::build;
use granular::stats::{Estimate, block_average, independent};

fn bed(base: &str, seed: u64) -> Scene {
    let text = format!(
        r#"
        seed = {seed}
        [domain]
        size = [40.0, 40.0]
        periodic = ["x"]
        gravity = [0.0, -1.0]
        [[particles]]
        count = 20
        placement = "random"
        region = [[0.0, 1.0], [40.0, 10.0]]
        temperature = 2.0
        [collision]
        type = "constant"
        restitution = 0.9
        [[boundary]]
        {base}
        amplitude = 1e-3
        omega = 1e3
        [run]
        time = 1.0
    "#
    );
    Scene::parse(&text, "bed", &[]).unwrap()
}

/// Bed temperature Σ v²/(2N), averaged over replicas (each block-averaged in time).
fn temperature(base: &str) -> Estimate {
    let means: Vec<f64> = (0..16)
        .map(|r| {
            let mut sim = build(&bed(base, 40 + r), Gravity { g: [0.0, -1.0] }).unwrap();
            sim.run(200.0, u64::MAX);
            let series: Vec<f64> = (1..=8000)
                .map(|k| {
                    sim.run(200.0 + 0.5 * k as f64, u64::MAX);
                    sim.kinetic_energy() / sim.len() as f64
                })
                .collect();
            block_average(&series).mean
        })
        .collect();
    independent(&means)
}

#[test]
fn exact_and_flux_weighted_bases_agree_and_unweighted_gives_less() {
    let exact = temperature(r#"type = "vibrating_base""#);
    let small = temperature(r#"type = "vibrating_base_small_amplitude""#);
    let flux = temperature(r#"type = "stochastic_base""#);
    let none = temperature("type = \"stochastic_base\"\n        weighting = \"none\"");
    for (name, t) in
        [("exact", exact), ("small-amplitude", small), ("stochastic flux", flux), ("stochastic none", none)]
    {
        eprintln!("{name:>16}: T = {:.4} ± {:.4}", t.mean, t.stderr);
    }
    let sigma = |a: Estimate, b: Estimate| (a.stderr.powi(2) + b.stderr.powi(2)).sqrt();
    assert!(sigma(exact, flux) < 0.015 * exact.mean, "error bars too large to decide");
    assert!((exact.mean - flux.mean).abs() < 3.0 * sigma(exact, flux), "exact and flux-weighted differ");
    assert!((exact.mean - small.mean).abs() < 3.0 * sigma(exact, small), "exact and small-amplitude differ");
    assert!(exact.mean - none.mean > 10.0 * sigma(exact, none), "unweighted not clearly lower");
}
