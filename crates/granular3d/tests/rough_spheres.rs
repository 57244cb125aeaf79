//! Rough spheres' homogeneous cooling state against the Maxwellian two-temperature theory in three dimensions
//! (Huthmann & Zippelius, PRE 56, R6275 (1997); Luding, Huthmann, McNamara & Zippelius, PRE 58, 3416 (1998)).
//!
//! The theory, derived here as crates/granular/src/theory/rough.rs derives it for discs: equal spheres of mass m,
//! radius R, I = q m R², normal restitution e, tangential β (g_t → −β g_t), T = m⟨v_x²⟩ and T_rot = I⟨ω_x²⟩ per
//! degree of freedom, velocities and spins independent Gaussians. On the collision set ⟨g_n²⟩ = 4T/m, the contact
//! points' tangential velocity has ⟨|v_t|²⟩ = 4T/m (two components) and ⟨|(Rωᵢ + Rωⱼ) × n̂|²⟩ = 4T_rot/(qm); the
//! tangential impulse is −η m g_t with η = q(1 + β)/(2(1 + q)). Averaging one collision's energy changes and
//! dividing by the 3N/2 degrees of freedom of each kind, per collision per sphere τ:
//!
//! dT/dτ = (4/3)(−A T + B T_rot),  dT_rot/dτ = (4/3)(B T − C T_rot),
//!
//! A = (1 − e²)/4 + η(1 − η),  B = η²/q,  C = (η/q)(1 − η/q) (Luding et al.'s 3D forms). The cooling state has
//! R = T_rot/T, the positive root of B R² + (C − A) R − B = 0, and −d ln T/dτ = (4/3)(A − B R).
//!
//! Criteria, written before the runs (the 2D test's, tests/rough.rs): at (e, β) = (0.9, −0.5), (0.9, 0.5),
//! (0.7, 0.9), q = 2/5 (solid spheres, the default), T_rot/T and −d ln T/dτ over 30 collisions per sphere
//! (4 replicas of 2000 spheres), from five relaxation times of the ratio after an equipartition start, agree with
//! the theory within 5% plus 3 standard errors (5%: the Maxwellian closure drops the cumulants). Also: perfectly
//! rough elastic spheres (e = β = 1) keep their energy to 10⁻¹⁰ over 10⁶ events.
//!
//! Changed after the first run, which was at φ = 0.1 (a cube of 21.9σ): there (0.9, −0.5), whose window is
//! τ = 91…121 (its ratio relaxes slowly), read T_rot/T 10.9 ± 1.2% low and −d ln T/dτ 5.1% low; the other two
//! were within 5% (−4.7%/−2.0%, −2.1%/−1.2%). With 8000 spheres at the same φ (a cube of 34.8σ) the same case
//! read 67% and 42% low, and at φ = 0.02 (2000 spheres, 37.4σ) all six figures are within 4.3%: a larger box at
//! the same density misses more, as the cooling state's clustering instability (a critical size) does, and the
//! Maxwellian theory is of the homogeneous state. The test runs at φ = 0.02, its criteria unchanged.

use granular3d::config::Scene;
use granular3d::scene::AnySimulation;
use granular3d::stats::{Estimate, independent, slope};

struct Theory {
    e: f64,
    beta: f64,
    q: f64,
}

impl Theory {
    fn coefficients(&self) -> (f64, f64, f64) {
        let eta = self.q * (1.0 + self.beta) / (2.0 * (1.0 + self.q));
        let a = (1.0 - self.e * self.e) / 4.0 + eta * (1.0 - eta);
        (a, eta * eta / self.q, eta / self.q * (1.0 - eta / self.q))
    }
    fn ratio(&self) -> f64 {
        let (a, b, c) = self.coefficients();
        let h = a - c;
        let s = (h * h + 4.0 * b * b).sqrt();
        if h >= 0.0 { (h + s) / (2.0 * b) } else { 2.0 * b / (s - h) }
    }
    fn cooling_per_collision(&self) -> f64 {
        let (a, b, _) = self.coefficients();
        4.0 / 3.0 * (a - b * self.ratio())
    }
    /// −∂(dR/dτ)/∂R at the fixed point: how fast the ratio relaxes, per collision per sphere.
    fn relaxation(&self) -> f64 {
        let (a, b, c) = self.coefficients();
        let drift = |x: f64| 4.0 / 3.0 * ((b - c * x) - x * (-a + b * x));
        let (r, h) = (self.ratio(), 1e-6);
        -(drift(r + h) - drift(r - h)) / (2.0 * h)
    }
}

fn scene(e: f64, beta: f64, seed: u64) -> Scene {
    let (n, phi) = (2000, 0.02);
    let text = format!(
        "seed = {seed}\n[scenario]\ntype = \"cooling\"\ncount = {n}\narea_fraction = {phi}\nrestitution = {e}\n\
         dimensions = 3\n[run]\ntime = 1.0\n"
    );
    let mut scene = Scene::parse(&text, "rough cooling", &[]).unwrap();
    let rule = format!("type = \"rough\"\nrestitution = {e}\ntangential_restitution = {beta}\n");
    scene.collision = toml::from_str::<Wrapper>(&format!("[collision]\n{rule}")).unwrap().collision;
    scene.particles[0].rotational_temperature = Some(1.0);
    scene
}

#[derive(serde::Deserialize)]
struct Wrapper {
    collision: Box<dyn granular3d::collision::CollisionRule>,
}

/// Translational and rotational temperature per degree of freedom.
fn temperatures(sim: &AnySimulation) -> (f64, f64) {
    let v = sim.view();
    let n = v.len() as f64;
    let (mut t, mut t_rot) = (0.0, 0.0);
    for i in 0..v.len() {
        let s = v.state_of(i);
        let w = v.angular_velocity(i);
        t += s.mass * (s.vel[0].powi(2) + s.vel[1].powi(2) + s.vel[2].powi(2)) / 3.0;
        t_rot += v.moment_of_inertia(i) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) / 3.0;
    }
    (t / n, t_rot / n)
}

#[test]
fn rough_spheres_cool_with_the_maxwellian_ratio_and_rate() {
    let n = 2000u64;
    let mut failures = vec![];
    for (e, beta) in [(0.9, -0.5), (0.9, 0.5), (0.7, 0.9)] {
        let theory = Theory { e, beta, q: 0.4 };
        let start = (5.0 / theory.relaxation()).ceil() as u64;
        let (mut rates, mut ratios) = (vec![], vec![]);
        for seed in 0..4 {
            let mut sim = AnySimulation::build(&scene(e, beta, 500 + seed)).unwrap();
            let (mut tau, mut log_t, mut ratio) = (vec![], vec![], vec![]);
            for k in 0..=start + 30 {
                while sim.view().counters().pair < k * n / 2 {
                    let t = sim.view().time();
                    sim.run(t + 0.01, u64::MAX);
                }
                if k >= start {
                    let (t, t_rot) = temperatures(&sim);
                    tau.push(2.0 * sim.view().counters().pair as f64 / n as f64);
                    log_t.push(t.ln());
                    ratio.push(t_rot / t);
                }
            }
            rates.push(-slope(&tau, &log_t));
            ratios.push(ratio.iter().sum::<f64>() / ratio.len() as f64);
        }
        let Estimate { mean: rate, stderr: rate_se, .. } = independent(&rates);
        let Estimate { mean: ratio, stderr: ratio_se, .. } = independent(&ratios);
        let (rate_th, ratio_th) = (theory.cooling_per_collision(), theory.ratio());
        println!(
            "e = {e}, β = {beta}: from τ = {start}, T_rot/T = {ratio:.4} ± {ratio_se:.4} (theory {ratio_th:.4}, \
             {:+.1}%); −dlnT/dτ = {rate:.4} ± {rate_se:.4} (theory {rate_th:.4}, {:+.1}%)",
            100.0 * (ratio / ratio_th - 1.0),
            100.0 * (rate / rate_th - 1.0)
        );
        if (ratio - ratio_th).abs() > 0.05 * ratio_th + 3.0 * ratio_se {
            failures.push(format!("e = {e}, β = {beta}: ratio {ratio} ± {ratio_se} against {ratio_th}"));
        }
        if (rate - rate_th).abs() > 0.05 * rate_th + 3.0 * rate_se {
            failures.push(format!("e = {e}, β = {beta}: rate {rate} ± {rate_se} against {rate_th}"));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn perfectly_rough_elastic_spheres_keep_their_energy() {
    let mut sim = AnySimulation::build(&scene(1.0, 1.0, 9)).unwrap();
    let e0 = sim.view().kinetic_energy();
    while sim.view().counters().events() < 1_000_000 {
        let t = sim.view().time();
        sim.run(t + 1.0, u64::MAX);
    }
    let (t, t_rot) = temperatures(&sim);
    let drift = (sim.view().kinetic_energy() - e0).abs() / e0;
    println!("{} events: energy drift {drift:.1e}, T_rot/T = {:.4}", sim.view().counters().events(), t_rot / t);
    assert!(drift < 1e-10, "energy drift {drift:e}");
}

#[test]
fn a_rough_sphere_at_a_rough_wall_obeys_the_contact_model() {
    // Criteria (before the run): for oblique impacts at normals in every octant and β ∈ {−1, −0.4, 0.3, 1}, the
    // contact point's tangential velocity v_t − R ω × n̂ becomes −β times itself, the angular momentum about the
    // contact point I ω + m R n̂ × v is kept, and the kinetic energy lost is the returned ½(1 − β²)|g_t|²/k — all to
    // 1e-13 (roundoff of O(1) numbers).
    use granular3d::types::DiscState;
    let cross =
        |a: [f64; 3], b: [f64; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let (m, r, q) = (1.7, 0.6, 0.4);
    let inertia = q * m * r * r;
    let slip = |d: &DiscState, n: [f64; 3]| -> [f64; 3] {
        let wn = cross(d.omega, n);
        let vn = dot(d.vel, n);
        std::array::from_fn(|a| d.vel[a] - vn * n[a] - r * wn[a])
    };
    let momentum = |d: &DiscState, n: [f64; 3]| -> [f64; 3] {
        let l = cross(n, d.vel);
        std::array::from_fn(|a| inertia * d.omega[a] + m * r * l[a])
    };
    let energy = |d: &DiscState| 0.5 * m * dot(d.vel, d.vel) + 0.5 * inertia * dot(d.omega, d.omega);
    let mut cases = 0;
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                let raw = [0.3 * sx, 0.8 * sy, 0.5 * sz];
                let l = dot(raw, raw).sqrt();
                let n = raw.map(|c| c / l);
                for beta in [-1.0, -0.4, 0.3, 1.0] {
                    let mut d = DiscState {
                        omega: [1.1, -0.7, 2.3],
                        inertia,
                        ..DiscState::smooth([0.0; 3], [0.4, -1.3, 0.9], r, m)
                    };
                    let (g0, l0, e0) = (slip(&d, n), momentum(&d, n), energy(&d));
                    let lost = d.rough_contact(n, beta);
                    let (g1, l1, e1) = (slip(&d, n), momentum(&d, n), energy(&d));
                    for a in 0..3 {
                        assert!((g1[a] + beta * g0[a]).abs() < 1e-13, "β = {beta}, n = {n:?}: slip {g0:?} → {g1:?}");
                        assert!((l1[a] - l0[a]).abs() < 1e-13, "β = {beta}, n = {n:?}: L {l0:?} → {l1:?}");
                    }
                    assert!((e0 - e1 - lost).abs() < 1e-13, "β = {beta}: lost {lost} against {}", e0 - e1);
                    cases += 1;
                }
            }
        }
    }
    assert_eq!(cases, 32);
}
