//! Whole runs of elastic periodic discs at φ = 0.5, N = 10⁴: collisions per second.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use granular::engine::{FreeFlight, Simulation};
use granular::scenarios::equilibrium;
use granular::scene::{WithSimulation, build_and};

/// Hands back the built simulation, equilibrated.
struct Take;
impl WithSimulation for Take {
    type Output = Box<dyn FnMut(u64)>;
    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Self::Output {
        sim.run(f64::INFINITY, 2_000_000);
        Box::new(move |collisions| {
            let target = sim.counters().pair + collisions;
            while sim.counters().pair < target {
                sim.step();
            }
        })
    }
}

fn elastic(c: &mut Criterion) {
    let scene = equilibrium(10_000, 0.5, 3);
    let mut advance = build_and(&scene, Take).expect("preset scene builds");
    let per_iter = 100_000u64;
    let mut group = c.benchmark_group("elastic discs phi=0.5");
    group.throughput(Throughput::Elements(per_iter));
    group.sample_size(20);
    group.bench_function("N=1e4, 1e5 collisions", |b| b.iter(|| advance(per_iter)));
    group.finish();
}

criterion_group!(benches, elastic);
criterion_main!(benches);
