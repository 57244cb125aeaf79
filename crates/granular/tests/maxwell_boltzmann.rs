//! Elastic discs in equilibrium have Gaussian velocity components of variance T: a Kolmogorov–Smirnov test on
//! v/√T, pooled over well-separated snapshots, must not reject at p = 0.001.

use granular::engine::Ballistic;
use granular::scenarios::equilibrium;
use granular::scene::build;
use granular::stats::{ks_test, normal_cdf};

#[test]
fn velocity_components_are_gaussian() {
    let n = 1024u64;
    let mut sim = build(&equilibrium(n, 0.3, 7), Ballistic).unwrap();
    let mut values = vec![];
    for k in 1..=30u64 {
        // 10 collisions per disc between snapshots (the first 50 melt the lattice).
        let target = (50 + 10 * k) * n / 2;
        while sim.counters().pair < target {
            sim.step();
        }
        if k < 6 {
            continue;
        }
        let t = sim.kinetic_energy() / n as f64;
        for i in 0..sim.len() {
            let v = sim.state_of(i).vel;
            values.push(v[0] / t.sqrt());
            values.push(v[1] / t.sqrt());
        }
    }
    let (d, p) = ks_test(&mut values, normal_cdf);
    eprintln!("KS over {} values: D = {d:.5}, p = {p:.3}", values.len());
    assert!(p > 1e-3, "Maxwell–Boltzmann rejected: D = {d}, p = {p}");
}
