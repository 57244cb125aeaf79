//! Spheres between thermal walls and under gravity: equilibrium statistical mechanics, which the event-driven
//! dynamics with these boundaries must reach.
//!
//! Criteria, written before the runs:
//! - Elastic spheres between two thermal walls at T_w = 2 (z = 0 and z = 20, periodic in x and y; 1000 spheres in a
//!   10 × 10 × 20 box, φ ≈ 0.26), started at T = 1: over t = 40…240 the temperature of each axis, m⟨v_a²⟩, is
//!   T_w within 1% + 3 s.e. (blocks of 20 time units): walls at one temperature give the canonical state.
//! - Elastic spheres on a thermal floor at T_w = 10 under g = 1 (500 spheres on 10 × 10, open top): the measured
//!   density profile n(z) meets the hydrostatic balance with the hard-sphere equation of state, n T_w Z(φ) = m g
//!   N(above z)/A with φ = πn/6 and Z Carnahan–Starling's, within 2% + 3 s.e. at every height from 3σ to 20σ
//!   (layering at the floor is not a local equation of state; 2%: Carnahan–Starling's own error is below 0.6%,
//!   and a local-density approximation at a density scale height ≈ 10σ is good to about 1%).

use granular3d::config::Scene;
use granular3d::engine::SimView;
use granular3d::scene::AnySimulation;
use granular3d::stats::{Estimate, independent};

/// 1000 spheres (T = 1 at the start, and `particles` more keys) between thermal walls at T_w = 2 at z = 0 and
/// z = 20, periodic in x and y, with `collision` (default elastic), run to t = 40.
fn between_thermal_walls(seed: u64, particles: &str, collision: &str) -> AnySimulation {
    let text = format!(
        "seed = {seed}\n[domain]\nsize = [10.0, 10.0, 20.0]\nperiodic = [\"x\", \"y\"]\n\
         [[particles]]\ncount = 1000\nplacement = \"lattice\"\ntemperature = 1.0\n{particles}{collision}\
         [[boundary]]\ntype = \"thermal_base\"\nnormal = [0.0, 0.0, 1.0]\ntemperature = 2.0\n\
         [[boundary]]\ntype = \"thermal_base\"\npoint = [0.0, 0.0, 20.0]\nnormal = [0.0, 0.0, -1.0]\n\
         temperature = 2.0\n[run]\ntime = 1.0\n"
    );
    let mut sim = AnySimulation::build(&Scene::parse(&text, "thermal walls", &[]).unwrap()).unwrap();
    sim.run(40.0, u64::MAX);
    sim
}

/// Ten blocks of 20 time units after t = 40, a sample every 0.5: per block, each of `quantity`'s values averaged
/// over the spheres and samples.
fn block_means<const K: usize>(
    sim: &mut AnySimulation,
    quantity: impl Fn(&dyn SimView, usize) -> [f64; K],
) -> [Vec<f64>; K] {
    let mut blocks: [Vec<f64>; K] = std::array::from_fn(|_| vec![]);
    for block in 0..10 {
        let (mut sums, mut samples) = ([0.0; K], 0.0);
        for k in 1..=40 {
            sim.run(40.0 + 20.0 * block as f64 + 0.5 * k as f64, u64::MAX);
            let v = sim.view();
            for i in 0..v.len() {
                for (sum, x) in sums.iter_mut().zip(quantity(v, i)) {
                    *sum += x;
                }
            }
            samples += v.len() as f64;
        }
        for (series, sum) in blocks.iter_mut().zip(sums) {
            series.push(sum / samples);
        }
    }
    blocks
}

#[test]
fn spheres_between_thermal_walls_take_the_walls_temperature() {
    let mut sim = between_thermal_walls(4, "", "");
    let per_axis = block_means(&mut sim, |v, i| {
        let s = v.state_of(i);
        s.vel.map(|c| s.mass * c * c)
    });
    for (a, t) in per_axis.iter().enumerate() {
        let Estimate { mean: m, stderr: se, .. } = independent(t);
        println!("axis {a}: T = {m:.4} ± {se:.4} (walls 2)");
        assert!((m - 2.0).abs() <= 0.02 + 3.0 * se, "axis {a}: T = {m} ± {se}");
    }
    let audit = sim.audit();
    assert!(audit.max_overlap <= granular3d::types::OVERLAP_TOLERANCE && audit.max_penetration <= 1e-9);
}

#[test]
fn a_sphere_atmosphere_on_a_thermal_floor_is_in_hydrostatic_balance() {
    let (t_w, area, n) = (10.0, 100.0, 500usize);
    let text = format!(
        "seed = 8\n[domain]\nsize = [10.0, 10.0, 80.0]\nperiodic = [\"x\", \"y\"]\ngravity = [0.0, 0.0, -1.0]\n\
         [[particles]]\ncount = {n}\nplacement = \"lattice\"\ntemperature = {t_w}\n\
         [[boundary]]\ntype = \"thermal_base\"\nnormal = [0.0, 0.0, 1.0]\ntemperature = {t_w}\n[run]\ntime = 1.0\n"
    );
    let scene = Scene::parse(&text, "atmosphere", &[]).unwrap();
    let mut sim = AnySimulation::build(&scene).unwrap();
    sim.run(100.0, u64::MAX);
    // Counts per bin of 0.5σ in height, per block of 50 time units (100 samples each).
    let (bin, bins, blocks) = (0.5, 120usize, 8usize);
    let mut counts = vec![vec![0.0; bins]; blocks];
    for (b, block) in counts.iter_mut().enumerate() {
        for k in 1..=100 {
            sim.run(100.0 + 50.0 * b as f64 + 0.5 * k as f64, u64::MAX);
            let v = sim.view();
            for i in 0..v.len() {
                let z = v.state_of(i).pos[2];
                let j = (z / bin).floor();
                if j >= 0.0 && (j as usize) < bins {
                    block[j as usize] += 1.0 / 100.0;
                }
            }
        }
    }
    let z_cs = |phi: f64| (1.0 + phi + phi * phi - phi.powi(3)) / (1.0 - phi).powi(3);
    let mut worst = 0.0f64;
    for j in (3.0 / bin) as usize..(20.0 / bin) as usize {
        // Per block: the pressure from the local equation of state over the weight above the bin's centre (half
        // the bin's own spheres above it).
        let ratios: Vec<f64> = counts
            .iter()
            .map(|c| {
                let density = c[j] / (area * bin);
                let above = c[j + 1..].iter().sum::<f64>() + 0.5 * c[j];
                let pressure = density * t_w * z_cs(density * std::f64::consts::PI / 6.0);
                pressure / (above / area)
            })
            .collect();
        let Estimate { mean: m, stderr: se, .. } = independent(&ratios);
        let z = (j as f64 + 0.5) * bin;
        if j % 6 == 0 {
            println!("z = {z:5.2}: n T Z / weight = {m:.4} ± {se:.4}");
        }
        worst = worst.max((m - 1.0).abs() - 3.0 * se);
        assert!((m - 1.0).abs() <= 0.02 + 3.0 * se, "z = {z}: n T Z(φ) / weight = {m} ± {se}");
    }
    println!("largest miss beyond 3 s.e.: {worst:.4}");
}

#[test]
fn rough_spheres_between_thermal_walls_take_the_walls_temperature_in_rotation_too() {
    // Criterion (before the run): as the smooth case, with perfectly rough elastic spheres (e = β = 1, q = 2/5)
    // started with T_rot = 0.5: over t = 40…240 both m⟨|v|²⟩/3 and I⟨|ω|²⟩/3 are T_w = 2 within 1% + 3 s.e. (the
    // walls draw the three spin components of a departing sphere at variance T_w/I).
    let mut sim = between_thermal_walls(
        6,
        "rotational_temperature = 0.5\n",
        "[collision]\ntype = \"rough\"\nrestitution = 1.0\ntangential_restitution = 1.0\n",
    );
    let [trans, rot] = block_means(&mut sim, |v, i| {
        let (s, omega) = (v.state_of(i), v.angular_velocity(i));
        let square = |x: [f64; 3]| x.iter().map(|c| c * c).sum::<f64>() / 3.0;
        [s.mass * square(s.vel), v.moment_of_inertia(i) * square(omega)]
    });
    for (what, series) in [("T", &trans), ("T_rot", &rot)] {
        let Estimate { mean: m, stderr: se, .. } = independent(series);
        println!("{what} = {m:.4} ± {se:.4} (walls 2)");
        assert!((m - 2.0).abs() <= 0.02 + 3.0 * se, "{what} = {m} ± {se}");
    }
}
