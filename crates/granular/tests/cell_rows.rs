//! Graded rows of the cell grid (`domain.cell_rows`) change how neighbours are found, never the physics.
//!
//! Criteria, written before the runs: (1) an elastic gas under gravity over an elastic floor between elastic
//! side walls, open top, with rows 1σ high at the floor growing by 1.3 up to 6σ, keeps its energy (kinetic plus
//! potential) to 1e-10 relatively over 2 × 10⁵ pair collisions, with no overlap beyond 1e-10 σ at any audit
//! (a missed contact shows as an overlap); (2) started from the same state, the graded grid and the uniform one
//! give the same trajectory, to 1e-6 σ in every position, after 1 000 pair collisions (1.7 per disc): the grids
//! differ only in roundoff at cell crossings, which the gas's chaos amplifies, while one missed or spurious
//! collision moves a disc by order σ. (Measured while writing the test: the largest difference grows from 1e-14 σ
//! at 100 collisions to 8e-12 σ at 800 and 7e-8 σ at 1 600, then to order σ by 5 000: chaos, doubling every ~60
//! collisions, so only an early comparison can tell a grid error from it.) (3) Rows that start at the cell width
//! and grow taller than wide aloft (`cap`: 6σ at the floor, × 1.5 per row, up to 40σ) meet criteria (1) and (2)
//! with the same tolerances, crossing fewer faces than the uniform grid.

use granular::config::Scene;
use granular::engine::{Gravity, Simulation};
use granular::scene::build;

/// Thin rows at the floor growing to the cell width.
const GRADED: &str = "cell_rows = { base = 1.0, growth = 1.3 }\n";
/// Rows from the cell width growing taller than wide.
const TALL: &str = "cell_rows = { base = 6.0, growth = 1.5, cap = 40.0 }\n";

/// 600 discs in a box 120σ wide under g = 1, from a random start at T = 4, on the grid `rows` (a `cell_rows`
/// line, or "" for uniform rows).
fn scene(rows: &str) -> Scene {
    let text = format!(
        "seed = 3\n[domain]\nsize = [120.0, 60.0]\ngravity = [0.0, -1.0]\ncell_size = 6.0\n{rows}\
         [[particles]]\ncount = 600\nregion = [[0.0, 0.0], [120.0, 30.0]]\ntemperature = 4.0\n\
         [[boundary]]\ntype = \"wall\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\n\
         [[boundary]]\ntype = \"wall\"\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\n\
         [[boundary]]\ntype = \"wall\"\npoint = [120.0, 0.0]\nnormal = [-1.0, 0.0]\n\
         [run]\ntime = 1.0\n"
    );
    Scene::parse(&text, "cell_rows", &[]).unwrap()
}

fn energy(sim: &Simulation<Gravity>) -> f64 {
    sim.kinetic_energy() + (0..sim.len()).map(|i| sim.state_of(i).pos[1]).sum::<f64>()
}

fn run_to(sim: &mut Simulation<Gravity>, pairs: u64) {
    while sim.counters().pair < pairs {
        sim.step().expect("a gas under gravity always has events");
    }
}

#[test]
fn graded_rows_keep_energy_and_never_overlap() {
    keeps_energy_and_never_overlaps(GRADED);
}

#[test]
fn tall_rows_keep_energy_and_never_overlap() {
    keeps_energy_and_never_overlaps(TALL);
}

fn keeps_energy_and_never_overlaps(rows: &str) {
    let mut sim = build(&scene(rows), Gravity { g: [0.0, -1.0] }).unwrap();
    let e0 = energy(&sim);
    let mut worst: f64 = 0.0;
    for k in 1..=20 {
        run_to(&mut sim, k * 10_000);
        let audit = sim.audit();
        assert!(audit.finite);
        worst = worst.max(audit.max_overlap);
    }
    let drift = (energy(&sim) - e0).abs() / e0;
    eprintln!("{}: drift {drift:.3e}, worst overlap {worst:.3e} σ, {} crossings", rows.trim(), sim.counters().cell);
    assert!(drift < 1e-10, "relative energy drift {drift:e}");
    assert!(worst < 1e-10, "overlap {worst:e} σ");
}

#[test]
fn graded_and_uniform_rows_give_the_same_trajectory() {
    let (a, b) = same_trajectory(GRADED);
    assert!(a > b, "the graded grid has more rows at the floor: {a} crossings against {b}");
}

#[test]
fn tall_and_uniform_rows_give_the_same_trajectory() {
    let (a, b) = same_trajectory(TALL);
    assert!(a < b, "tall rows aloft are crossed less: {a} crossings against {b}");
}

/// Runs the grid `rows` and the uniform one to 1 000 pair collisions from one start, asserts criterion (2), and
/// returns both crossing counts.
fn same_trajectory(rows: &str) -> (u64, u64) {
    let g = Gravity { g: [0.0, -1.0] };
    let (mut a, mut b) = (build(&scene(rows), g).unwrap(), build(&scene(""), g).unwrap());
    run_to(&mut a, 1_000);
    run_to(&mut b, 1_000);
    let mut worst: f64 = 0.0;
    for i in 0..a.len() {
        let (pa, pb) = (a.state_of(i).pos, b.state_of(i).pos);
        worst = worst.max((pa[0] - pb[0]).abs()).max((pa[1] - pb[1]).abs());
    }
    eprintln!("largest position difference after 1000 collisions: {worst:.3e} σ (t = {} and {})", a.time(), b.time());
    assert!(worst < 1e-6, "positions differ by {worst:e} σ");
    (a.counters().cell, b.counters().cell)
}
