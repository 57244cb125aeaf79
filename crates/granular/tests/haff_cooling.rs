//! Homogeneous cooling at α = 0.9: T decays as exp(−(ζ/ω) τ) with τ the collisions per disc, and ζ/ω and the
//! Sonine coefficient a₂ match van Noije & Ernst (1998) in 2D. The box (L ≈ 56σ at φ = 0.1) is below the
//! shear-instability size 6.5σ/φ = 65σ.

use granular::engine::Ballistic;
use granular::observe::sample;
use granular::scenarios::cooling;
use granular::scene::build;
use granular::stats::independent;
use granular::stats::slope;

const ALPHA: f64 = 0.9;

/// a₂ = 16(1−α)(1−2α²) / (9 + 24d − α(41 − 8d) + 30(1−α)α²), d = 2.
fn sonine_a2(alpha: f64) -> f64 {
    let d = 2.0;
    16.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha)
        / (9.0 + 24.0 * d - alpha * (41.0 - 8.0 * d) + 30.0 * (1.0 - alpha) * alpha * alpha)
}

/// ζ/ω = (1 − α²)(1 + 3a₂/16) / (2(1 − a₂/16)).
fn cooling_per_collision(alpha: f64) -> f64 {
    let a2 = sonine_a2(alpha);
    (1.0 - alpha * alpha) * (1.0 + 3.0 * a2 / 16.0) / (2.0 * (1.0 - a2 / 16.0))
}

#[test]
fn kinetic_theory_values() {
    assert!((cooling_per_collision(0.9) - 0.0944).abs() < 5e-5);
    assert!(sonine_a2(0.9) < 0.0);
}

#[test]
fn haff_decay_rate_and_sonine_coefficient() {
    let n = 400u64;
    let (mut rates, mut a2s) = (vec![], vec![]);
    for seed in 0..16 {
        let mut sim = build(&cooling(n, 0.1, ALPHA, 100 + seed), Ballistic).unwrap();
        let (mut tau, mut log_t, mut a2) = (vec![], vec![], vec![]);
        // One sample per collision per disc, from τ = 20 (past the transient) to τ = 100.
        for k in 0..=100u64 {
            let target = k * n / 2;
            while sim.counters().pair < target {
                sim.step();
            }
            if k >= 20 {
                let s = sample(&sim);
                tau.push(2.0 * s.pair_collisions as f64 / n as f64);
                log_t.push(s.temperature.ln());
                a2.push(s.sonine_a2);
            }
        }
        rates.push(-slope(&tau, &log_t));
        a2s.push(a2.iter().sum::<f64>() / a2.len() as f64);
    }
    let rate = independent(&rates);
    let a2 = independent(&a2s);
    let (rate_ref, a2_ref) = (cooling_per_collision(ALPHA), sonine_a2(ALPHA));
    eprintln!(
        "ζ/ω = {:.5} ± {:.5} (theory {rate_ref:.5}); a₂ = {:.4} ± {:.4} (theory {a2_ref:.4})",
        rate.mean, rate.stderr, a2.mean, a2.stderr
    );
    assert!(rate.stderr < 0.01 * rate_ref, "error bar too large to decide");
    assert!((rate.mean - rate_ref).abs() < 0.03 * rate_ref, "ζ/ω off by more than 3 %");
    // a₂: negative beyond 3σ; within 3σ plus the first-Sonine approximation's own ~15 % of the prediction.
    assert!(a2.mean + 3.0 * a2.stderr < 0.0, "a₂ not negative");
    assert!((a2.mean - a2_ref).abs() < 3.0 * a2.stderr + 0.15 * a2_ref.abs(), "a₂ size");
}
