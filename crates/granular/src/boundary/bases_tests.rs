//! Unit tests of the base models (a file of their own: `bases.rs` holds the models).

use super::*;
use rand::SeedableRng;

fn falling(vn: f64) -> DiscState {
    DiscState::smooth([0.0, 0.5], [0.3, vn], 0.5, 1.0)
}

#[test]
fn flux_weighted_draw_has_the_weighted_arcsine_mean() {
    // For incoming speed w, ⟨U⟩ = ∫U(w+U)P(U)dU / ∫(w+U)P(U)dU = (aω)²/(2w) for w ≥ aω.
    let base = StochasticBase {
        point: [0.0; 2],
        normal: up(),
        amplitude: 1.0,
        omega: 1.0,
        weighting: Weighting::Flux,
        restitution: 1.0,
        tangential_restitution: None,
    };
    let mut rng = SimRng::seed_from_u64(1);
    let n = 400_000;
    let mean = (0..n).map(|_| base.draw(-2.0, &mut rng)).sum::<f64>() / n as f64;
    // Standard error of the mean ≈ 0.7/√n ≈ 1.1e-3.
    assert!((mean - 0.25).abs() < 5e-3, "{mean}");
    let plain = StochasticBase { weighting: Weighting::None, ..base };
    let mean = (0..n).map(|_| plain.draw(-2.0, &mut rng)).sum::<f64>() / n as f64;
    assert!(mean.abs() < 5e-3, "{mean}");
}

#[test]
fn thermal_base_emits_the_flux_weighted_maxwellian() {
    // ⟨v_n⟩ = √(π T / 2), ⟨v_n²⟩ = 2T, ⟨v_t²⟩ = T for the Rayleigh law.
    let mut base = ThermalBase { point: [0.0; 2], normal: up(), temperature: 2.0 };
    let mut rng = SimRng::seed_from_u64(2);
    let n = 200_000;
    let (mut m1, mut m2, mut t2) = (0.0, 0.0, 0.0);
    for _ in 0..n {
        let mut d = falling(-1.0);
        base.collide(&mut d, 0.0, &mut rng);
        m1 += d.vel[1];
        m2 += d.vel[1] * d.vel[1];
        t2 += d.vel[0] * d.vel[0];
    }
    let (m1, m2, t2) = (m1 / n as f64, m2 / n as f64, t2 / n as f64);
    assert!((m1 - (std::f64::consts::PI).sqrt()).abs() < 0.01, "{m1}");
    assert!((m2 - 4.0).abs() < 0.04 && (t2 - 2.0).abs() < 0.03, "{m2} {t2}");
}

#[test]
fn sawtooth_and_vibrating_impacts_in_the_wall_frame() {
    let mut saw =
        SawtoothBase { point: [0.0; 2], normal: up(), speed: 1.0, restitution: 0.5, tangential_restitution: None };
    let mut d = falling(-2.0);
    saw.collide(&mut d, 0.0, &mut SimRng::seed_from_u64(0));
    // v' = V − e (v − V) = 1 + 0.5 × 3.
    assert_eq!(d.vel, [0.3, 2.5]);
    let mut vib = VibratingBase {
        point: [0.0; 2],
        normal: up(),
        amplitude: 0.1,
        omega: 10.0,
        phase: 0.0,
        restitution: 1.0,
        tangential_restitution: None,
        clock_phase: 0.0,
    };
    vib.prepare(&DomainInfo {
        origin: [0.0; 2],
        length: [1.0; 2],
        periodic: [false; 2],
        gravity: [0.0; 2],
        ..Default::default()
    });
    let mut d = falling(-1.0);
    vib.collide(&mut d, 0.0, &mut SimRng::seed_from_u64(0));
    // Wall at V = aω = 1: v' = 1 + (1 + 1).
    assert!((d.vel[1] - 3.0).abs() < 1e-15);
}

#[test]
fn small_amplitude_base_always_returns_the_disc() {
    let mut base = VibratingBaseSmallAmplitude(VibratingBase {
        point: [0.0; 2],
        normal: up(),
        amplitude: 1e-3,
        omega: 1e3,
        phase: 0.0,
        restitution: 0.3,
        tangential_restitution: None,
        clock_phase: 0.0,
    });
    let mut rng = SimRng::seed_from_u64(0);
    for k in 0..1000 {
        let mut d = falling(-0.01 - 3.0 * (k as f64 / 1000.0));
        base.collide(&mut d, k as f64 * 0.0137, &mut rng);
        assert!(d.vel[1] > 0.0, "{k}: {:?}", d.vel);
    }
}

#[test]
fn a_base_that_ignores_the_horizon_predicts_the_same_contact_with_any_horizon() {
    let bases = [
        "type = \"wall\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]",
        "type = \"vibrating_base\"\namplitude = 0.0\nomega = 3.0",
        "type = \"vibrating_base_small_amplitude\"\namplitude = 0.1\nomega = 3.0",
        "type = \"stochastic_base\"\namplitude = 0.1\nomega = 3.0",
        "type = \"thermal_base\"\ntemperature = 2.0",
        "type = \"sawtooth_base\"\nspeed = 1.0",
    ];
    let domain = DomainInfo {
        origin: [0.0; 2],
        length: [10.0; 2],
        periodic: [false; 2],
        gravity: [0.0, -1.0],
        ..Default::default()
    };
    for text in bases {
        let mut base: Box<dyn Boundary> = toml::from_str(text).unwrap();
        base.prepare(&domain);
        assert!(base.ignores_horizon(), "{text}");
        for k in 0..200 {
            let x = k as f64 * 0.618_034 % 1.0;
            let disc = DiscState { pos: [5.0, 0.5 + 4.0 * x], vel: [0.2, 3.0 - 6.0 * x], ..falling(0.0) };
            let far = base.predict(&disc, domain.gravity, 0.1 * k as f64, f64::INFINITY);
            let near = base.predict(&disc, domain.gravity, 0.1 * k as f64, 1e-3);
            assert_eq!(far, near, "{text}: disc {k}");
        }
    }
    let exact: Box<dyn Boundary> = toml::from_str("type = \"vibrating_base\"\namplitude = 0.1\nomega = 3.0").unwrap();
    assert!(!exact.ignores_horizon(), "the exact base's search stops at the horizon");
}

#[test]
fn a_thermal_base_thermalises_a_rough_discs_spin_and_leaves_a_smooth_one_alone() {
    let mut base = ThermalBase { point: [0.0; 2], normal: up(), temperature: 2.0 };
    let mut rng = SimRng::seed_from_u64(5);
    let n = 200_000;
    let mut sum = 0.0;
    for _ in 0..n {
        let mut d = DiscState { inertia: 0.125, omega: 3.0, ..falling(-1.0) };
        base.collide(&mut d, 0.0, &mut rng);
        sum += d.inertia * d.omega * d.omega;
    }
    // ⟨I ω²⟩ = T_w; the standard error of the mean of I ω² (a χ² of one degree) is T_w √(2/n) ≈ 0.0063.
    let mean = sum / n as f64;
    assert!((mean - 2.0).abs() < 4.0 * 2.0 * (2.0 / n as f64).sqrt(), "{mean}");
    let mut smooth = falling(-1.0);
    base.collide(&mut smooth, 0.0, &mut rng);
    assert_eq!(smooth.omega, 0.0);
}
