//! Rough discs against independent numbers: a two-disc collision obeys the conservation laws and restitution
//! conditions that define the model, for every β; perfectly rough elastic discs keep their energy to roundoff and
//! reach equipartition between translation (per degree of freedom) and rotation; the homogeneous cooling state
//! has the temperature ratio and cooling rate of the Maxwellian theory (`theory::rough`).
//!
//! Criteria, written before the runs: (1) the collision's momentum, each disc's angular momentum about the contact
//! point, −e g_n and −β g_t hold to 1e-13 (roundoff of O(1) numbers); (2) over 10⁶ events at e = 1, β = 1 the
//! energy drifts by < 1e-10 relatively, and T_rot/T = 1 within 3 standard errors (block averages over the second
//! half); (3) at (e, β) = (0.9, −0.5), (0.9, 0.5), (0.7, 0.9), q = ½, T_rot/T and −d ln T/dτ over 30 collisions
//! per disc τ (12 replicas of 256 discs at φ = 0.1, a box of 45σ, below the smooth gas's shear-instability size
//! 6.5σ/φ at e = 0.9 divided by the square root of the larger cooling rate) agree with the theory within 5% plus 3
//! standard errors: 5% is our allowance for the Maxwellian closure, which drops the cumulants of the velocity and
//! spin distributions and their correlation (the Sonine theory of Santos, Kremer & dos Santos 2011 changes the
//! ratio little); a miss is reported, not hidden. The window starts after five relaxation times of the ratio from
//! its equipartition start (the linearised theory's rate; a first version started at τ = 10 from no spin, within
//! the transient, and read a ratio 20% low at β = −0.5, where the relaxation takes 8 collisions per disc).

use granular::collision::{Rough, Walton};
use granular::config::Scene;
use granular::engine::{Ballistic, Simulation};
use granular::scenarios::cooling;
use granular::scene::{build, build_with};
use granular::stats::slope;
use granular::stats::{block_average, independent};
use granular::theory::rough::RoughCooling;
use granular::types::DiscInit;

fn rough(e: f64, beta: f64) -> Box<Rough> {
    Box::new(Rough { restitution: e, tangential_restitution: beta, inertia: 0.5 })
}

/// Translational temperature per degree of freedom and rotational temperature I⟨ω²⟩.
fn temperatures(sim: &Simulation<Ballistic>) -> (f64, f64) {
    let n = sim.len() as f64;
    let (mut t, mut t_rot) = (0.0, 0.0);
    for i in 0..sim.len() {
        let v = sim.state_of(i).vel;
        let (_, m) = sim.radius_mass(i);
        t += m * (v[0] * v[0] + v[1] * v[1]) / 2.0;
        t_rot += sim.moment_of_inertia(i) * sim.angular_velocity(i).powi(2);
    }
    (t / n, t_rot / n)
}

/// Two discs of masses 1 and 3 (radii ½ and 0.8) meeting obliquely with spins, in a large periodic box.
fn pair_collision(e: f64, beta: f64) {
    let text = format!(
        "[domain]\nsize = [40.0, 40.0]\nperiodic = [\"x\", \"y\"]\n[run]\ntime = 1.0\n[[particles]]\ncount = 2\n\
         [collision]\ntype = \"rough\"\nrestitution = {e}\ntangential_restitution = {beta}\n"
    );
    let scene = Scene::parse(&text, "pair", &[]).unwrap();
    let discs = [
        DiscInit { pos: [10.0, 10.3], vel: [1.0, 0.35], radius: 0.5, mass: 1.0 },
        DiscInit { pos: [13.0, 10.0], vel: [-0.4, 0.1], radius: 0.8, mass: 3.0 },
    ];
    let mut sim = build_with(&scene, Ballistic, &discs).unwrap();
    sim.set_angular_velocity(0, 0.7);
    sim.set_angular_velocity(1, -1.3);
    let (m, r, q) = ([1.0, 3.0], [0.5, 0.8], 0.5);
    let inertia = [q * m[0] * r[0] * r[0], q * m[1] * r[1] * r[1]];
    while sim.counters().pair == 0 {
        sim.step().expect("the discs meet");
    }
    // Free flight changes neither velocities nor spins: the state just after the collision against the start.
    let after: Vec<_> = (0..2).map(|i| (sim.state_of(i), sim.angular_velocity(i))).collect();
    let before_v = [[1.0, 0.35], [-0.4, 0.1]];
    let before_w = [0.7, -1.3];
    let (xi, xj) = (after[0].0.pos, after[1].0.pos);
    let rij = [xi[0] - xj[0], xi[1] - xj[1]];
    let dist = rij[0].hypot(rij[1]);
    assert!((dist - 1.3).abs() < 1e-9, "they touch: {dist}");
    let n = [rij[0] / dist, rij[1] / dist];
    let t = [-n[1], n[0]];
    let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    let (vi, vj) = (after[0].0.vel, after[1].0.vel);
    let (wi, wj) = (after[0].1, after[1].1);
    // Linear momentum.
    for a in 0..2 {
        let p_before = m[0] * before_v[0][a] + m[1] * before_v[1][a];
        let p_after = m[0] * vi[a] + m[1] * vj[a];
        assert!((p_before - p_after).abs() < 1e-13, "e = {e}, β = {beta}: momentum {a}");
    }
    // Angular momentum of each disc about the contact point (the impulse acts there): I ω + m (x − c) × v.
    let c = [xj[0] + r[1] * n[0], xj[1] + r[1] * n[1]];
    for (k, (x, v0, v1, w0, w1)) in
        [(xi, before_v[0], vi, before_w[0], wi), (xj, before_v[1], vj, before_w[1], wj)].into_iter().enumerate()
    {
        let arm = [x[0] - c[0], x[1] - c[1]];
        let l0 = inertia[k] * w0 + m[k] * cross(arm, v0);
        let l1 = inertia[k] * w1 + m[k] * cross(arm, v1);
        assert!((l0 - l1).abs() < 1e-13, "e = {e}, β = {beta}: disc {k}'s angular momentum {l0} → {l1}");
    }
    // Restitution: g_n → −e g_n and g_t → −β g_t at the contact points.
    let g = |v: [[f64; 2]; 2], w: [f64; 2]| {
        let rel = [v[0][0] - v[1][0], v[0][1] - v[1][1]];
        (dot(rel, n), dot(rel, t) - (r[0] * w[0] + r[1] * w[1]))
    };
    let (gn0, gt0) = g(before_v, before_w);
    let (gn1, gt1) = g([vi, vj], [wi, wj]);
    assert!(gn0 < 0.0, "approaching");
    assert!((gn1 + e * gn0).abs() < 1e-13, "e = {e}, β = {beta}: g_n {gn0} → {gn1}");
    assert!((gt1 + beta * gt0).abs() < 1e-13, "e = {e}, β = {beta}: g_t {gt0} → {gt1}");
    // The energy lost is what the engine books.
    let energy = |v: [[f64; 2]; 2], w: [f64; 2]| {
        (0..2).map(|k| 0.5 * m[k] * dot(v[k], v[k]) + 0.5 * inertia[k] * w[k] * w[k]).sum::<f64>()
    };
    let lost = energy(before_v, before_w) - energy([vi, vj], [wi, wj]);
    assert!((lost - sim.counters().dissipated).abs() < 1e-13, "{lost} vs {}", sim.counters().dissipated);
    if e == 1.0 && beta.abs() == 1.0 {
        assert!(lost.abs() < 1e-13);
    }
}

#[test]
fn a_pair_collision_obeys_the_model_for_every_tangential_restitution() {
    for e in [1.0, 0.7] {
        for beta in [-1.0, -0.5, 0.0, 0.5, 1.0] {
            pair_collision(e, beta);
        }
    }
}

#[test]
fn perfectly_rough_elastic_discs_keep_energy_and_reach_equipartition() {
    let mut scene = cooling(1000, 0.2, 1.0, 7);
    scene.collision = rough(1.0, 1.0);
    let mut sim = build(&scene, Ballistic).unwrap();
    // No spin at the start: equipartition has to be reached, not kept.
    assert_eq!(temperatures(&sim).1, 0.0);
    let e0 = sim.kinetic_energy();
    let (mut ratios, mut events) = (vec![], 0u64);
    while events < 1_000_000 {
        sim.run(f64::INFINITY, 10_000);
        events = sim.counters().events();
        if events > 500_000 {
            let (t, t_rot) = temperatures(&sim);
            ratios.push(t_rot / t);
        }
    }
    let drift = (sim.kinetic_energy() - e0) / e0;
    assert!(drift.abs() < 1e-10, "energy drift {drift:e} over {events} events");
    assert!(sim.counters().dissipated.abs() < 1e-9 * e0, "{}", sim.counters().dissipated);
    let r = block_average(&ratios);
    eprintln!(
        "e = 1, β = 1: T_rot/T = {:.4} ± {:.4} over {} samples; drift {drift:.2e}",
        r.mean,
        r.stderr,
        ratios.len()
    );
    assert!((r.mean - 1.0).abs() < 3.0 * r.stderr.max(1e-3), "T_rot/T = {} ± {}", r.mean, r.stderr);
}

/// Relaxation rate of T_rot/T towards the cooling state's ratio, per collision per disc: −∂(dR/dτ)/∂R at the fixed
/// point, with dR/dτ = (dT_rot/dτ − R dT/dτ)/T.
fn ratio_relaxation(theory: &RoughCooling) -> f64 {
    let r = theory.ratio();
    let drift = |x: f64| {
        let (dt, dr) = theory.rates(1.0, x);
        dr - x * dt
    };
    let h = 1e-6;
    -(drift(r + h) - drift(r - h)) / (2.0 * h)
}

#[test]
fn the_cooling_state_has_the_maxwellian_ratio_and_rate() {
    let n = 256u64;
    for (e, beta) in [(0.9, -0.5), (0.9, 0.5), (0.7, 0.9)] {
        let theory = RoughCooling { restitution: e, tangential_restitution: beta, inertia: 0.5 };
        let start = (5.0 / ratio_relaxation(&theory)).ceil() as u64;
        let (mut rates, mut ratios) = (vec![], vec![]);
        for seed in 0..12 {
            let mut scene = cooling(n, 0.1, e, 300 + seed);
            scene.collision = rough(e, beta);
            scene.particles[0].rotational_temperature = Some(1.0);
            let mut sim = build(&scene, Ballistic).unwrap();
            let (mut tau, mut log_t, mut ratio) = (vec![], vec![], vec![]);
            for k in 0..=start + 30 {
                while sim.counters().pair < k * n / 2 {
                    sim.step();
                }
                if k >= start {
                    let (t, t_rot) = temperatures(&sim);
                    tau.push(2.0 * sim.counters().pair as f64 / n as f64);
                    log_t.push(t.ln());
                    ratio.push(t_rot / t);
                }
            }
            rates.push(-slope(&tau, &log_t));
            ratios.push(ratio.iter().sum::<f64>() / ratio.len() as f64);
        }
        let (rate, ratio) = (independent(&rates), independent(&ratios));
        let (rate_th, ratio_th) = (theory.cooling_per_collision(), theory.ratio());
        eprintln!(
            "e = {e}, β = {beta}: from τ = {start}, T_rot/T = {:.4} ± {:.4} (theory {ratio_th:.4}); −dlnT/dτ = \
             {:.4} ± {:.4} (theory {rate_th:.4})",
            ratio.mean, ratio.stderr, rate.mean, rate.stderr
        );
        assert!((ratio.mean - ratio_th).abs() < 0.05 * ratio_th + 3.0 * ratio.stderr, "e = {e}, β = {beta}: ratio");
        assert!((rate.mean - rate_th).abs() < 0.05 * rate_th + 3.0 * rate.stderr, "e = {e}, β = {beta}: rate");
    }
}

#[test]
fn walton_discs_slide_on_grazing_impacts_and_stick_on_head_on_ones() {
    // Coulomb's law, independent of how the rule writes β: a sliding contact's tangential impulse is exactly μ times
    // the normal one, a sticking contact's is below it and restitutes β₀. Unequal discs (masses 1 and 3, radii ½
    // and 0.8), so the rule's factor (1 + e)(1 + 1/q) must hold for any masses.
    use granular::collision::CollisionRule;
    use granular::kernels::{RoughContact, resolve_pair, rough_pair};
    use granular::types::Impact;
    let (mu, beta0, e) = (0.2, 0.6, 0.8);
    let rule = Walton { restitution: e, tangential_restitution: beta0, friction: mu, inertia: 0.5 };
    let r = [-1.3, 0.0];
    let contact = RoughContact { tangent: [0.0, -1.0], radius: [0.5, 0.8], mass: [1.0, 3.0], inertia: 0.5 };
    for (tangential, slides) in [(3.0, true), (0.05, false)] {
        let (mut vi, mut vj, mut w) = ([1.0, tangential], [0.0, 0.0], [0.0; 2]);
        let g_t = contact.tangential_speed(vi, vj, w);
        let impact = Impact { normal_speed: 1.0, since_last: [f64::INFINITY; 2], tangential_speed: g_t };
        let normal = resolve_pair(r, &mut vi, &mut vj, 1.0, 3.0, rule.restitution(&impact)).impulse;
        let beta = rule.tangential_restitution(&impact);
        let before = vi;
        rough_pair(&contact, g_t, beta, &mut vi, &mut vj, &mut w);
        let tangential_impulse = (1.0 * (vi[1] - before[1])).abs();
        if slides {
            assert!(
                (tangential_impulse - mu * normal).abs() < 1e-14,
                "{tangential_impulse} vs μ J_n = {}",
                mu * normal
            );
        } else {
            assert!(tangential_impulse < mu * normal, "{tangential_impulse} vs μ J_n = {}", mu * normal);
            assert!((contact.tangential_speed(vi, vj, w) + beta0 * g_t).abs() < 1e-15);
        }
    }
    // In a cooling gas, inside the TC guard, the energy identity closes (booked dissipation = lost kinetic energy,
    // rotation included) and the discs spin up from none.
    let mut scene = cooling(300, 0.1, 0.8, 11);
    scene.collision = Box::new(granular::collision::Tc { t_c: 1e-4, inner: Box::new(rule) });
    let mut sim = build(&scene, Ballistic).unwrap();
    let e0 = sim.kinetic_energy();
    sim.run(f64::INFINITY, 200_000);
    let (_, t_rot) = temperatures(&sim);
    assert!(t_rot > 0.0);
    let residual = e0 - sim.kinetic_energy() - sim.counters().dissipated;
    assert!(residual.abs() < 1e-10 * e0, "{residual:e}");
}

#[test]
fn perfectly_rough_elastic_spins_are_gaussian_by_the_spin_distribution_observer() {
    // At e = 1, β = 1 the equilibrium spins are Gaussian: the observer's flatness ⟨s⁴⟩/⟨s²⟩² is 3. Each sample
    // scales by its own T_rot, so the estimator is the sample kurtosis of N = 256 values, biased low by 6/(N + 2)
    // ≈ 0.023; allowed: that bias plus 4 standard errors.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("granular-rough-flatness-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let example = root.join("examples/rough_cooling.toml");
    let sets =
        ["collision.restitution=1", "collision.tangential_restitution=1", "run.time=1000", "run.equilibrate=100"];
    let mut args = vec!["run", example.to_str().unwrap(), "--out", dir.to_str().unwrap()];
    for s in &sets {
        args.extend(["--set", s]);
    }
    let out = granular(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let f = &summary["observables"]["spin_distribution"];
    let (flatness, stderr) = (f["flatness"].as_f64().unwrap(), f["flatness_stderr"].as_f64().unwrap());
    eprintln!("flatness {flatness:.4} ± {stderr:.4}");
    assert!((flatness - 3.0).abs() < 6.0 / 258.0 + 4.0 * stderr, "{flatness} ± {stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

fn granular(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_granular")).args(args).output().unwrap()
}

#[test]
fn the_rough_example_writes_spins_and_a_checkpoint_continues_it_bit_for_bit() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("granular-rough-example-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let example = root.join("examples/rough_cooling.toml");
    let whole = dir.join("whole");
    let out = granular(&["run", example.to_str().unwrap(), "--out", whole.to_str().unwrap(), "--set", "run.time=60"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let samples = std::fs::read_to_string(whole.join("samples.csv")).unwrap();
    assert!(samples.lines().next().unwrap().ends_with(",rotational_temperature"));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(whole.join("summary.json")).unwrap()).unwrap();
    assert!(summary["observables"]["rotation_ratio"]["mean"].as_f64().unwrap() > 0.0);
    assert!(summary["energy_balance"]["relative_residual"].as_f64().unwrap().abs() < 1e-12);
    // The spin distribution: a density of unit variance (its second moment from the file's bins).
    let flatness = summary["observables"]["spin_distribution"]["flatness"].as_f64().unwrap();
    assert!(flatness > 1.0 && flatness < 10.0, "{flatness}");
    let f = std::fs::read_to_string(whole.join("spin_distribution.csv")).unwrap();
    let rows: Vec<Vec<f64>> = f.lines().skip(1).map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    let (norm, second) = rows.iter().fold((0.0, 0.0), |(a, b), r| (a + r[1] * 0.1, b + r[0] * r[0] * r[1] * 0.1));
    assert!((norm - 1.0).abs() < 1e-9 && (second - 1.0).abs() < 0.05, "∫f = {norm}, ∫s²f = {second}");
    // The box observer is not in this scene; its spin profiles are checked by the rough paper box below.
    // The snapshot's spins read back as an XYZ placement give the same spins.
    let frame = granular::output::xyz::read(&whole.join("snapshots/snap_000001.xyz")).unwrap();
    let omega = frame.omega.expect("an omega column");
    assert_eq!(omega.len(), 256);
    // Stopped at t = 30 and resumed: the same run.
    let cut = dir.join("cut");
    let out = granular(&[
        "run",
        example.to_str().unwrap(),
        "--out",
        cut.to_str().unwrap(),
        "--set",
        "run.time=60",
        "--stop-at",
        "30",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let out = granular(&["resume", cut.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(std::fs::read_to_string(cut.join("samples.csv")).unwrap(), samples);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn compare_rough_runs_paired_variants_and_applies_the_separation_criterion() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("granular-compare-rough-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let args: [String; 16] = [
        "compare-rough".into(),
        root.join("scenes/paper.toml").to_str().unwrap().to_string(),
        "--tangential-restitution".into(),
        "0.5".into(),
        "--wall-tangential-restitution".into(),
        "0.5".into(),
        "--replicas".into(),
        "1".into(),
        "--out".into(),
        dir.to_str().unwrap().to_string(),
        "--set".into(),
        "scenario.width=40".into(),
        "--set".into(),
        "run.time=1000".into(),
        "--set".into(),
        "run.equilibrate=10".into(),
    ];
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = granular(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = std::fs::read_to_string(dir.join("compare_rough.md")).unwrap();
    let rows: Vec<&str> = table.lines().filter(|l| l.starts_with("| smooth") || l.starts_with("| rough")).collect();
    assert_eq!(rows.len(), 2, "{table}");
    assert!(rows[0].contains("| — |") && rows[1].contains("rough β = 0.5, walls β_w = 0.5"), "{table}");
    assert!(rows.iter().all(|r| ["separates", "uniform", "mixed"].iter().any(|v| r.ends_with(&format!("{v} |")))));
    // The box observer profiles both temperatures for rough discs, and only then.
    let spin = std::fs::read_to_string(dir.join("beta_0.5/replica_0/spin_profiles.csv")).unwrap();
    assert!(spin.starts_with("height,rotational_temperature,rotational_temperature_stderr,ratio,ratio_stderr\n"));
    let near_base: Vec<f64> = spin.lines().nth(2).unwrap().split(',').map(|x| x.parse().unwrap()).collect();
    assert!(near_base[1] > 0.0 && near_base[3] > 0.0, "{spin}");
    assert!(!dir.join("smooth/replica_0/spin_profiles.csv").exists());
    // Run again: every replica is reused, the table is the same.
    let again = granular(&args);
    assert!(again.status.success());
    assert_eq!(std::fs::read_to_string(dir.join("compare_rough.md")).unwrap(), table);
    let bad = granular(&[args[0], args[1], "--tangential-restitution", "1.5"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--tangential-restitution"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn rough_walls_spin_discs_and_the_energy_identity_still_closes() {
    // Rough discs in a round rough container over a rough vibrating base, under gravity: every wall's tangential
    // impulse and its rotational energy are booked, so ΔE = injected − dissipated to roundoff.
    let text = "[domain]\nsize = [20.0, 20.0]\ngravity = [0.0, -1.0]\n[run]\ntime = 1.0\n\
                [[particles]]\ncount = 60\nregion = [[2.0, 2.0], [18.0, 12.0]]\ntemperature = 4.0\n\
                [collision]\ntype = \"tc\"\nt_c = 1e-4\ninner = { type = \"rough\", restitution = 0.9, tangential_restitution = 0.3 }\n\
                [[boundary]]\ntype = \"vibrating_base\"\namplitude = 0.05\nomega = 40.0\ntangential_restitution = 0.5\n\
                [[boundary]]\ntype = \"wall\"\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\ntangential_restitution = 0.2\n\
                [[boundary]]\ntype = \"segment\"\na = [20.0, -1.0]\nb = [20.0, 30.0]\ntangential_restitution = -0.4\n";
    let scene = Scene::parse(text, "rough walls", &[]).unwrap();
    let mut sim = build(&scene, granular::engine::Gravity { g: [0.0, -1.0] }).unwrap();
    let e0 = sim.kinetic_energy() + sim.potential_energy();
    sim.run(200.0, u64::MAX);
    let id = sim.energy_identity(e0);
    assert!(id.relative_residual.abs() < 1e-12, "{id:?}");
    assert!(sim.counters().boundary_hits.iter().all(|&h| h > 0), "{:?}", sim.counters().boundary_hits);
    assert!(sim.rotational_energy() > 0.0);
    let audit = sim.audit();
    assert!(audit.finite && audit.max_overlap < 1e-9 && audit.max_penetration < 1e-9, "{audit:?}");
}
