//! Neighbour lists with shell events (`domain.neighbour_shell`) change how partners are found, never the physics:
//! one body of tests for discs (crates/granular/tests/neighbour_lists.rs) and spheres (the same file compiled
//! against granular3d, crates/granular3d/tests/neighbour_lists.rs).
//!
//! Criteria, written before the runs (the tolerances are cell_rows.rs's, for the same reasons):
//! 1. An elastic gas in a periodic box (round shells, δ = 0.3σ) and one under gravity over an elastic floor between
//!    elastic walls, open top (square shells, δ = 0.3σ), keep their energy (kinetic plus potential) to 1e-10
//!    relatively over 10⁵ pair collisions, with no overlap beyond 1e-10σ at any of 10 audits and no penetration
//!    of a wall beyond 1e-10σ (a missed contact shows as an overlap or a penetration).
//! 2. Started from the same state, lists and cells give the same trajectory, to 1e-6σ in every coordinate (taken
//!    modulo the period along periodic axes), after 1 000 pair collisions: the two differ only in roundoff at shell
//!    exits and cell crossings, which chaos amplifies (cell_rows.rs measured doubling every ~60 collisions), while
//!    one missed or spurious collision moves a disc by order σ. The same number of pair collisions by then.
//! 3. A run saved after 500 pair collisions and restored (lists and shells included) continues bit for bit as the
//!    run never stopped, to 3 000 collisions.
//! 4. A negative shell, and a shell beside graded cell rows, are refused with an error naming
//!    `domain.neighbour_shell`.

use super::lib;
use lib::config::Scene;
use lib::engine::{Ballistic, FreeFlight, Gravity, Simulation};
use lib::scene::{build, plugins};
use lib::types::math::DIM;

const SHELL: f64 = 0.3;

/// A vector as TOML: `x` along every horizontal axis and `up` along the vertical (the last) one.
fn at(x: f64, up: f64) -> String {
    let mut v = [x; DIM];
    v[DIM - 1] = up;
    format!("[{}]", v.iter().map(|c| format!("{c:?}")).collect::<Vec<_>>().join(", "))
}

/// Elastic discs (spheres) at volume fraction 0.45 (discs: area fraction 0.6) in a periodic box, from a random
/// start at T = 1; `shell` adds neighbour lists.
fn periodic_gas(shell: Option<f64>) -> Scene {
    let (n, phi) = if DIM == 3 { (500.0, 0.45) } else { (800.0, 0.6) };
    let unit = if DIM == 3 { std::f64::consts::PI / 6.0 } else { std::f64::consts::PI / 4.0 };
    let side = (n * unit / phi).powf(1.0 / DIM as f64);
    let axes = ["\"x\"", "\"y\"", "\"z\""][..DIM].join(", ");
    let lists = shell.map_or(String::new(), |s| format!("neighbour_shell = {s}\n"));
    let text = format!(
        "seed = 5\n[domain]\nsize = {}\nperiodic = [{axes}]\n{lists}[[particles]]\ncount = {n}\nradius = 0.5\n\
         placement = \"{}\"\ntemperature = 1.0\n[run]\ntime = 1.0\n",
        at(side, side),
        if DIM == 3 { "fcc" } else { "lattice" },
    );
    Scene::parse(&text, "periodic gas", &[]).unwrap()
}

/// An elastic gas under g = 1 over an elastic floor between elastic side walls, open top, from a random start at
/// T = 4 (the cell_rows.rs bed; spheres: 18σ deep, periodic across), as scene text.
fn bed_text(shell: Option<f64>) -> String {
    let (w, h) = if DIM == 3 { (20.0, 40.0) } else { (120.0, 60.0) };
    let (size, top, periodic) = if DIM == 3 {
        (format!("[{w:?}, 18.0, {h:?}]"), format!("[{w:?}, 18.0, {:?}]", h / 2.0), "periodic = [\"y\"]\n")
    } else {
        (at(w, h), at(w, h / 2.0), "")
    };
    let lists = shell.map_or(String::new(), |s| format!("neighbour_shell = {s}\n"));
    let axis = |a: usize, x: f64| {
        let v: Vec<String> = (0..DIM).map(|k| format!("{:?}", if k == a { x } else { 0.0 })).collect();
        format!("[{}]", v.join(", "))
    };
    let wall =
        |point: String, normal: String| format!("[[boundary]]\ntype = \"wall\"\npoint = {point}\nnormal = {normal}\n");
    format!(
        "seed = 3\n[domain]\nsize = {size}\n{periodic}gravity = {}\ncell_size = 6.0\n{lists}[[particles]]\n\
         count = 600\nregion = [{}, {top}]\ntemperature = 4.0\n{}{}{}[run]\ntime = 1.0\n",
        axis(DIM - 1, -1.0),
        at(0.0, 0.0),
        wall(at(0.0, 0.0), axis(DIM - 1, 1.0)),
        wall(at(0.0, 0.0), axis(0, 1.0)),
        wall(axis(0, w), axis(0, -1.0)),
    )
}

fn bed(shell: Option<f64>) -> Scene {
    Scene::parse(&bed_text(shell), "bed", &[]).unwrap()
}

fn energy<F: FreeFlight>(sim: &Simulation<F>) -> f64 {
    let g = sim.domain().gravity;
    sim.kinetic_energy()
        - (0..sim.len()).map(|i| (0..DIM).map(|a| g[a] * sim.state_of(i).pos[a]).sum::<f64>()).sum::<f64>()
}

fn run_to<F: FreeFlight>(sim: &mut Simulation<F>, pairs: u64) {
    while sim.counters().pair < pairs {
        sim.step().expect("a gas always has events");
    }
}

fn keeps_energy<F: FreeFlight>(mut sim: Simulation<F>, what: &str) {
    let e0 = energy(&sim);
    let (mut overlap, mut penetration): (f64, f64) = (0.0, 0.0);
    for k in 1..=10 {
        run_to(&mut sim, k * 10_000);
        let audit = sim.audit();
        assert!(audit.finite, "{what}: a non-finite state");
        overlap = overlap.max(audit.max_overlap);
        penetration = penetration.max(audit.max_penetration);
    }
    let drift = (energy(&sim) - e0).abs() / e0;
    eprintln!(
        "{what} ({DIM}D): drift {drift:.3e}, overlap {overlap:.3e}σ, penetration {penetration:.3e}σ, {} shell exits",
        sim.counters().cell
    );
    assert!(drift < 1e-10, "{what}: relative energy drift {drift:e}");
    assert!(overlap < 1e-10 && penetration < 1e-10, "{what}: overlap {overlap:e}σ, penetration {penetration:e}σ");
}

#[test]
fn lists_keep_energy_and_never_overlap() {
    keeps_energy(build(&periodic_gas(Some(SHELL)), Ballistic).unwrap(), "periodic gas, round shells");
    keeps_energy(build(&bed(Some(SHELL)), Gravity { g: gravity() }).unwrap(), "bed under gravity, square shells");
}

fn gravity() -> [f64; DIM] {
    std::array::from_fn(|a| if a == DIM - 1 { -1.0 } else { 0.0 })
}

/// Criterion 2 for one pair of scenes.
fn same_trajectory<F: FreeFlight>(lists: Scene, cells: Scene, flight: F, what: &str) {
    let (mut a, mut b) = (build(&lists, flight).unwrap(), build(&cells, flight).unwrap());
    run_to(&mut a, 1_000);
    run_to(&mut b, 1_000);
    let (length, periodic) = (a.domain().length, a.domain().periodic);
    let mut worst: f64 = 0.0;
    for i in 0..a.len() {
        let (pa, pb) = (a.state_of(i).pos, b.state_of(i).pos);
        for k in 0..DIM {
            let d = pa[k] - pb[k];
            let d = if periodic[k] { d - length[k] * (d / length[k]).round() } else { d };
            worst = worst.max(d.abs());
        }
    }
    eprintln!("{what} ({DIM}D): largest difference after 1000 collisions {worst:.3e}σ");
    assert!(worst < 1e-6, "{what}: positions differ by {worst:e}σ");
    assert!((a.time() - b.time()).abs() < 1e-9, "{what}: the 1000th collision at t = {} and {}", a.time(), b.time());
}

#[test]
fn lists_and_cells_give_the_same_trajectory() {
    same_trajectory(periodic_gas(Some(SHELL)), periodic_gas(None), Ballistic, "periodic gas");
    same_trajectory(bed(Some(SHELL)), bed(None), Gravity { g: gravity() }, "bed under gravity");
}

#[test]
fn a_restored_run_with_lists_continues_bit_for_bit() {
    let scene = periodic_gas(Some(SHELL));
    let mut whole = build(&scene, Ballistic).unwrap();
    run_to(&mut whole, 500);
    let (rule, boundaries) = plugins(&scene);
    let mut resumed = Simulation::restore(Ballistic, whole.save(), rule, boundaries).unwrap();
    run_to(&mut whole, 3_000);
    run_to(&mut resumed, 3_000);
    assert_eq!(whole.time().to_bits(), resumed.time().to_bits());
    for i in 0..whole.len() {
        let (p, q) = (whole.state_of(i), resumed.state_of(i));
        assert!(p.pos.iter().zip(&q.pos).chain(p.vel.iter().zip(&q.vel)).all(|(x, y)| x.to_bits() == y.to_bits()));
    }
    assert_eq!(whole.counters().cell, resumed.counters().cell);
}

#[test]
fn a_bad_shell_is_refused_by_name() {
    for (set, what) in [
        ("domain.neighbour_shell=-0.1", "a negative shell"),
        ("domain.neighbour_shell=0.0", "a zero shell"),
        ("domain.cell_rows={ base = 1.0, growth = 1.3 }", "graded rows beside a shell"),
    ] {
        let err = Scene::parse(&bed_text(Some(SHELL)), "bed", &[set.to_string()])
            .err()
            .unwrap_or_else(|| panic!("{what} was accepted"))
            .to_string();
        assert!(err.contains("domain.neighbour_shell"), "{what}: {err}");
    }
}
