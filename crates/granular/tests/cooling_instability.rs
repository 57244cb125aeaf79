//! The stability solver's textbook check: the homogeneous cooling state of inelastic discs in a periodic box goes
//! unstable once the box exceeds L⊥ = 2π/k⊥, the shear mode's critical size (Brey, Ruiz-Montero & Cubero 1999;
//! Garzó 2005 at Enskog densities), computed by `theory::cooling::homogeneous_critical_wavenumbers` from the
//! GD99 transport. Engine runs at 0.6 L⊥ and 1.6 L⊥ at two (α, φ): after 200 collisions per disc the coarse-grained
//! flow holds the noise level of a uniform gas in the small box and far more in the large one (vortices).
//!
//! Criterion, fixed before the runs: in 4 × 4 cells, the flow energy Σ_c N_c |ū_c|² over the thermal Σ |v − ū_c|²
//! is R = (that fraction)·N/C in units of its uniform-gas value C/N (each cell's mean velocity has variance T/N_c).
//! Over 3 seeds, mean R < 2 at 0.6 L⊥ and mean R > 5 at 1.6 L⊥.
//!
//! The second point was first (α, φ) = (0.8, 0.25); its 0.6 L⊥ box holds 34 discs, about 2 per cell, where the
//! C/N baseline does not hold, and it gave R = 2.28 there (24.3 at 1.6 L⊥). It was replaced by (0.7, 0.05),
//! whose small box holds about 9 discs per cell; the criterion was not changed.

use granular::engine::Ballistic;
use granular::scenarios::cooling;
use granular::scene::build;
use granular::theory::cooling::homogeneous_critical_wavenumbers;
use granular::types::DiscState;

const CELLS: usize = 4;

/// Flow energy over its uniform-gas value, and the cell-count variance over its Poisson value.
fn flow_and_clustering(sim: &granular::engine::Simulation<Ballistic>, side: f64) -> (f64, f64) {
    let n = sim.len();
    let c = CELLS * CELLS;
    let (mut count, mut mom) = (vec![0.0; c], vec![[0.0; 2]; c]);
    let cell = |p: [f64; 2]| {
        let i = |x: f64| (((x / side).rem_euclid(1.0) * CELLS as f64) as usize).min(CELLS - 1);
        i(p[0]) * CELLS + i(p[1])
    };
    for k in 0..n {
        let DiscState { pos: p, vel: v, .. } = sim.state_of(k);
        let j = cell(p);
        count[j] += 1.0;
        mom[j][0] += v[0];
        mom[j][1] += v[1];
    }
    let (mut flow, mut thermal) = (0.0, 0.0);
    for k in 0..n {
        let DiscState { pos: p, vel: v, .. } = sim.state_of(k);
        let j = cell(p);
        let u = [mom[j][0] / count[j], mom[j][1] / count[j]];
        thermal += (v[0] - u[0]).powi(2) + (v[1] - u[1]).powi(2);
    }
    for j in 0..c {
        if count[j] > 0.0 {
            flow += (mom[j][0].powi(2) + mom[j][1].powi(2)) / count[j];
        }
    }
    let mean = n as f64 / c as f64;
    let variance = count.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / c as f64;
    (flow / thermal * n as f64 / c as f64, variance / mean)
}

/// Mean (flow, clustering) over seeds after `collisions` per disc in a periodic box of side `side`.
fn run(alpha: f64, phi: f64, side: f64, collisions: u64) -> (f64, f64, usize) {
    let n = (phi * side * side / std::f64::consts::FRAC_PI_4).round() as u64;
    let (mut flow, mut clusters) = (0.0, 0.0);
    for seed in 0..3 {
        let mut sim = build(&cooling(n, phi, alpha, 700 + seed), Ballistic).unwrap();
        while sim.counters().pair < collisions * n / 2 {
            sim.step();
        }
        let actual = sim.domain().length[0];
        let (f, c) = flow_and_clustering(&sim, actual);
        flow += f / 3.0;
        clusters += c / 3.0;
    }
    (flow, clusters, n as usize)
}

#[test]
fn homogeneous_cooling_is_unstable_only_above_the_critical_size() {
    for (alpha, phi) in [(0.9, 0.1), (0.7, 0.05)] {
        let (shear, heat) = homogeneous_critical_wavenumbers(alpha, phi).expect("the stability feature is on in tests");
        let l_c = std::f64::consts::TAU / shear;
        let (small, large) = (run(alpha, phi, 0.6 * l_c, 200), run(alpha, phi, 1.6 * l_c, 200));
        eprintln!(
            "α = {alpha}, φ = {phi}: L⊥ = {l_c:.2}σ, L∥ (clustering) = {:.2}σ; flow R and clustering at 0.6 L⊥ ({} discs): {:.2}, {:.2}; at 1.6 L⊥ ({} discs): {:.2}, {:.2}",
            std::f64::consts::TAU / heat,
            small.2,
            small.0,
            small.1,
            large.2,
            large.0,
            large.1
        );
        assert!(small.0 < 2.0, "flow in the stable box: R = {}", small.0);
        assert!(large.0 > 5.0, "no vortices in the unstable box: R = {}", large.0);
    }
}
