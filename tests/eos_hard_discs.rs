//! Hard-disc equation of state: Z = PA/(NT) from the collision virial against Kolafa & Rottner (Mol. Phys. 104,
//! 3435, 2006), within 3 standard errors and within 1 %.

use granular::engine::Ballistic;
use granular::observe::{Sample, block_average, compressibility_series, sample};
use granular::scenarios::equilibrium;
use granular::scene::build;

/// Kolafa–Rottner fit Z(x) = Σ Cᵢ xⁱ, x = φ/(1 − φ).
fn kolafa_rottner(phi: f64) -> f64 {
    let c = [
        (0, 1.0),
        (1, 2.0),
        (2, 1.12801775),
        (3, 0.00181895291),
        (4, -0.0526134737),
        (5, 0.0504960168),
        (6, -0.0325537792),
        (7, 0.0134578632),
        (8, 0.00140888182),
        (9, -0.00834273601),
        (10, 0.00694127367),
        (11, -0.00262254723),
        (12, 0.000355746352),
        (22, -5.24672938e-9),
        (57, 5.88054639e-23),
    ];
    let x = phi / (1.0 - phi);
    c.iter().map(|&(i, ci)| ci * x.powi(i)).sum()
}

fn measure(phi: f64, seed: u64) -> (f64, f64) {
    let n = 1024;
    let mut sim = build(&equilibrium(n, phi, seed), Ballistic).unwrap();
    // Melt the lattice: 100 collisions per disc.
    let target = 50 * n;
    while sim.counters().pair < target {
        sim.step();
    }
    // One sample every ~2 collisions per disc, 1.5 × 10⁶ collisions in all.
    let t0 = sim.time();
    let mut samples: Vec<Sample> = vec![sample(&sim)];
    let rate = 2.0 * target as f64 / (n as f64 * t0);
    let dt = 2.0 / rate;
    let mut k = 1;
    while sim.counters().pair < target + 1_500_000 {
        sim.run(t0 + k as f64 * dt, u64::MAX);
        samples.push(sample(&sim));
        k += 1;
    }
    let z = block_average(&compressibility_series(&samples, n as usize));
    (z.mean, z.stderr)
}

#[test]
fn published_fit_values() {
    assert!((kolafa_rottner(0.3) - 2.06326).abs() < 5e-6);
    assert!((kolafa_rottner(0.5) - 4.10636).abs() < 5e-6);
}

#[test]
fn compressibility_matches_kolafa_rottner() {
    for (phi, seed) in [(0.3, 21), (0.5, 22)] {
        let (z, err) = measure(phi, seed);
        let reference = kolafa_rottner(phi);
        eprintln!("φ = {phi}: Z = {z:.5} ± {err:.5} (Kolafa–Rottner {reference:.5})");
        // Decisive: the error bar is well under the 1 % tolerance.
        assert!(err < 0.003 * reference, "error bar {err} too large to decide");
        assert!((z - reference).abs() < 3.0 * err, "φ = {phi}: Z = {z} ± {err}, reference {reference}");
        assert!((z - reference).abs() < 0.01 * reference);
    }
}
