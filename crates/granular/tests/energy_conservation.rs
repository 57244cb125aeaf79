//! Elastic periodic discs: total energy conserved to 1e-10 relative over 10⁶ collisions, and no overlap beyond
//! 1e-10 σ at any of the audits along the way.

use granular::engine::Ballistic;
use granular::scenarios::equilibrium;
use granular::scene::build;

#[test]
fn elastic_discs_conserve_energy_and_never_overlap() {
    let mut sim = build(&equilibrium(1000, 0.5, 11), Ballistic).unwrap();
    let e0 = sim.kinetic_energy();
    let mut worst_overlap: f64 = 0.0;
    for _ in 0..20 {
        let target = sim.counters().pair + 50_000;
        while sim.counters().pair < target {
            sim.step().expect("elastic gas always has events");
        }
        let audit = sim.audit();
        assert!(audit.finite);
        worst_overlap = worst_overlap.max(audit.max_overlap);
    }
    assert!(sim.counters().pair >= 1_000_000);
    let drift = (sim.kinetic_energy() - e0).abs() / e0;
    eprintln!(
        "relative energy drift {drift:.3e} over {} collisions; worst overlap {worst_overlap:.3e} σ",
        sim.counters().pair
    );
    assert!(drift < 1e-10, "relative energy drift {drift:e}");
    assert!(worst_overlap < 1e-10, "overlap {worst_overlap:e} σ");
}

#[test]
fn momentum_is_conserved_exactly_enough() {
    let mut sim = build(&equilibrium(400, 0.3, 5), Ballistic).unwrap();
    sim.run(f64::INFINITY, 200_000);
    let mut p = [0.0f64; 2];
    for i in 0..sim.len() {
        let v = sim.state_of(i).vel;
        p[0] += v[0];
        p[1] += v[1];
    }
    // Started at zero total momentum; each collision adds roundoff of order 1e-16 per component.
    assert!(p[0].abs() < 1e-9 && p[1].abs() < 1e-9, "{p:?}");
}
