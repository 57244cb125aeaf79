//! Same seed ⇒ same trajectory, bit for bit: a golden hash of the paper's box (vibrating base, TC rule, gravity,
//! side walls) after 10⁵ events, under each reading of the wall velocity. A golden value changes only when the
//! physics or the event order changes on purpose; update it then, and say why in the commit.
//!
//! History: until the `wall_velocity` key, the paper's box drove its base at aω = √2 U₀ and its hash was
//! 0x807552fc27b0637d. That drive is now `wall_velocity = "rms"` and keeps that hash bit for bit (nothing else
//! moved); the default became `"amplitude"` (aω = U₀), pinned as a new value (0xa16ddd4c9b9d7d12).
//!
//! Re-pinned by the second performance issue, with the physics unchanged: the box's cells became √(2T/Nσ) wide
//! (5.5σ at the paper's point, 4σ before), and a disc that crosses a cell keeps its predicted boundary contact
//! instead of predicting it again. Both move event times by roundoff only: with the old 4σ cells the new code's
//! positions after 982 pair collisions differ from the old code's by at most 8 × 10⁻¹¹.

use granular::config::Scene;
use granular::engine::{FreeFlight, Simulation};
use granular::scene::{WithSimulation, build_and};
use granular::types::DiscState;

/// FNV-1a over the bits of every position and velocity, the time and the event counts.
struct Hash;
impl WithSimulation for Hash {
    type Output = u64;
    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> u64 {
        sim.run(f64::INFINITY, 100_000);
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |x: u64| {
            for b in x.to_le_bytes() {
                h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
            }
        };
        for i in 0..sim.len() {
            let DiscState { pos: p, vel: v, .. } = sim.state_of(i);
            for x in p.into_iter().chain(v) {
                eat(x.to_bits());
            }
        }
        eat(sim.time().to_bits());
        let c = sim.counters();
        for x in [c.pair, c.boundary, c.cell] {
            eat(x);
        }
        h
    }
}

/// The paper's box; `reading` is a `wall_velocity` line, or empty for the default.
fn paper_box(seed: u64, reading: &str) -> Scene {
    let text = format!(
        "seed = {seed}\n[scenario]\ntype = \"vibrated_box\"\nn_sigma = 1.0\nepsilon = 0.75\nwidth = 104.0\n{reading}\n\
         [run]\ntime = 1000.0\n"
    );
    Scene::parse(&text, "determinism", &[]).unwrap()
}

/// The default reading, `wall_velocity = "amplitude"`.
const GOLDEN: u64 = 0xcc42e970214a9158;
/// `wall_velocity = "rms"`: the drive pinned before the key existed (0x807552fc27b0637d until the re-pinning).
const GOLDEN_RMS: u64 = 0xb591f2c4cdfad94c;

#[test]
fn same_seed_gives_the_golden_trajectory_hash() {
    let a = build_and(&paper_box(42, ""), Hash).unwrap();
    let b = build_and(&paper_box(42, ""), Hash).unwrap();
    assert_eq!(a, b, "two runs of the same scene differ");
    let other = build_and(&paper_box(43, ""), Hash).unwrap();
    assert_ne!(a, other, "the seed does not reach the trajectory");
    let explicit = build_and(&paper_box(42, "wall_velocity = \"amplitude\""), Hash).unwrap();
    assert_eq!(a, explicit, "the default reading is not the amplitude reading");
    assert_eq!(a, GOLDEN, "trajectory hash {a:#018x} differs from the golden value");
}

#[test]
fn the_rms_reading_has_its_own_golden_hash() {
    let a = build_and(&paper_box(42, "wall_velocity = \"rms\""), Hash).unwrap();
    assert_eq!(a, GOLDEN_RMS, "trajectory hash {a:#018x} differs from the golden value");
}
