//! Hard-disc equation of state: Z = PA/(NT) from the collision virial against Kolafa & Rottner (Mol. Phys. 104,
//! 3435, 2006), within 3 standard errors and within 1 %.

use granular::engine::Ballistic;
use granular::observe::{Sample, compressibility_series, sample};
use granular::scenarios::equilibrium;
use granular::scene::build;
use granular::stats::block_average;
use granular::theory::kolafa_rottner;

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
