//! Thermal walls: an elastic gas between two thermal walls at the same T_w has the uniform temperature T_w;
//! an elastic dilute gas over a thermal base under gravity has the barometric profile with scale height T_w/g.

use granular::config::Scene;
use granular::engine::{Ballistic, Gravity};
use granular::scene::build;
use granular::stats::block_average;
use granular::types::DiscState;

#[test]
fn gas_between_two_thermal_walls_has_the_wall_temperature_everywhere() {
    let scene =
        Scene::load(std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/thermal_walls.toml")), &[])
            .unwrap();
    let t_wall = 2.0;
    let mut sim = build(&scene, Ballistic).unwrap();
    sim.run(20.0, u64::MAX);
    // Temperature in 5 horizontal slabs, sampled every 0.25 over 8000 time units.
    let slabs = 5;
    let height = 30.0;
    let mut series = vec![vec![]; slabs];
    for k in 1..=32_000 {
        sim.run(20.0 + 0.25 * k as f64, u64::MAX);
        let mut sum = vec![(0.0, 0usize); slabs];
        for i in 0..sim.len() {
            let DiscState { pos: p, vel: v, .. } = sim.state_of(i);
            let s = ((p[1] / height * slabs as f64) as usize).min(slabs - 1);
            sum[s].0 += 0.5 * (v[0] * v[0] + v[1] * v[1]);
            sum[s].1 += 1;
        }
        for (s, (e, n)) in sum.into_iter().enumerate() {
            if n > 0 {
                series[s].push(e / n as f64);
            }
        }
    }
    for (s, x) in series.iter().enumerate() {
        let est = block_average(x);
        eprintln!("slab {s}: T = {:.4} ± {:.4}", est.mean, est.stderr);
        assert!(est.stderr < 0.01 * t_wall, "slab {s}: error bar too large to decide");
        assert!((est.mean - t_wall).abs() < 3.0 * est.stderr + 1e-3, "slab {s}: T = {} ± {}", est.mean, est.stderr);
    }
}

#[test]
fn dilute_gas_over_a_thermal_base_is_barometric() {
    // 10 discs over 500σ (ν at the base ≈ 0.016): ⟨h⟩ = T_w/g, ⟨h²⟩ = 2 (T_w/g)², ⟨v_x²⟩ = ⟨v_y²⟩ = T_w.
    let text = r#"
        seed = 11
        [domain]
        size = [500.0, 40.0]
        periodic = ["x"]
        gravity = [0.0, -1.0]
        [[particles]]
        count = 10
        placement = "random"
        region = [[0.0, 0.0], [500.0, 5.0]]
        temperature = 1.5
        [[boundary]]
        type = "thermal_base"
        temperature = 1.5
        [run]
        time = 1.0
    "#;
    let scene = Scene::parse(text, "barometric", &[]).unwrap();
    let (t_wall, g) = (1.5, 1.0);
    let mut sim = build(&scene, Gravity { g: [0.0, -1.0] }).unwrap();
    sim.run(50.0, u64::MAX);
    let (mut h1, mut h2, mut vx, mut vy) = (vec![], vec![], vec![], vec![]);
    for k in 1..=40_000 {
        sim.run(50.0 + 0.5 * k as f64, u64::MAX);
        let (mut a, mut b, mut c, mut d) = (0.0, 0.0, 0.0, 0.0);
        for i in 0..sim.len() {
            let DiscState { pos: p, vel: v, .. } = sim.state_of(i);
            let h = p[1] - 0.5;
            a += h;
            b += h * h;
            c += v[0] * v[0];
            d += v[1] * v[1];
        }
        let n = sim.len() as f64;
        h1.push(a / n);
        h2.push(b / n);
        vx.push(c / n);
        vy.push(d / n);
    }
    let scale = t_wall / g;
    for (name, x, want) in
        [("⟨h⟩", &h1, scale), ("⟨h²⟩", &h2, 2.0 * scale * scale), ("⟨v_x²⟩", &vx, t_wall), ("⟨v_y²⟩", &vy, t_wall)]
    {
        let est = block_average(x);
        eprintln!("{name} = {:.4} ± {:.4} (barometric {want:.4})", est.mean, est.stderr);
        assert!(est.stderr < 0.02 * want, "{name}: error bar too large");
        assert!((est.mean - want).abs() < 3.0 * est.stderr, "{name} = {} ± {}, want {want}", est.mean, est.stderr);
    }
}
