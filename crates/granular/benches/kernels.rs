//! Kernels one by one: pair prediction and resolution, each base model's prediction, cell crossing, and the
//! event queue's operations.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use granular::config::Scene;
use granular::engine::{CellGrid, EventQueue, NIL};
use granular::kernels::{outward_crossing, pair_contact_time, resolve_pair};
use granular::types::{DiscState, DomainInfo, Hit, SimRng};
use std::hint::black_box;

fn pairs(n: usize) -> Vec<([f64; 2], [f64; 2])> {
    let mut s = <SimRng as rand::SeedableRng>::seed_from_u64(0x9E3779B97F4A7C15);
    let mut u = move || rand::RngExt::random::<f64>(&mut s) - 0.5;
    (0..n).map(|_| ([3.0 * u(), 3.0 * u()], [2.0 * u(), 2.0 * u()])).collect()
}

fn kernels(c: &mut Criterion) {
    let data = pairs(1024);
    c.bench_function("pair_contact_time (1024 pairs)", |b| {
        b.iter(|| {
            let mut best = f64::INFINITY;
            for &(r, v) in &data {
                best = best.min(pair_contact_time(black_box(r), black_box(v), 1.0));
            }
            best
        })
    });
    c.bench_function("resolve_pair (1024 pairs)", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for &(r, v) in &data {
                let (mut vi, mut vj) = (v, [0.0, 0.0]);
                acc += resolve_pair(black_box(r), &mut vi, &mut vj, 1.0, 1.0, 0.9).virial;
            }
            acc
        })
    });
}

/// Discs above a base at y = 0: heights 0.6 to 3.6, velocities in (−2, 2)².
fn discs_above_base(n: usize) -> Vec<DiscState> {
    pairs(n).into_iter().map(|(r, v)| DiscState::smooth([r[0] + 10.0, r[1].abs() * 2.0 + 0.6], v, 0.5, 1.0)).collect()
}

const BASES: [(&str, &str); 6] = [
    ("vibrating_base", "type = \"vibrating_base\"\namplitude = 0.05\nomega = 40.0"),
    ("vibrating_base_small_amplitude", "type = \"vibrating_base_small_amplitude\"\namplitude = 0.05\nomega = 40.0"),
    ("stochastic_base", "type = \"stochastic_base\"\namplitude = 0.05\nomega = 40.0"),
    ("thermal_base", "type = \"thermal_base\"\ntemperature = 2.0"),
    ("sawtooth_base", "type = \"sawtooth_base\"\nspeed = 1.5"),
    ("wall", "type = \"wall\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]"),
];

fn base_predictions(c: &mut Criterion) {
    let discs = discs_above_base(1024);
    let domain = DomainInfo {
        origin: [0.0, 0.0],
        length: [20.0, 30.0],
        periodic: [true, false],
        gravity: [0.0, -1.0],
        ..Default::default()
    };
    let mut group = c.benchmark_group("base prediction (1024 discs, horizon 2)");
    group.throughput(Throughput::Elements(discs.len() as u64));
    for (name, table) in BASES {
        let text = format!(
            "[domain]\nsize = [20.0, 30.0]\nperiodic = [\"x\"]\ngravity = [0.0, -1.0]\n[[particles]]\ncount = 1\n[run]\ntime = 1.0\n[[boundary]]\n{table}\n"
        );
        let mut scene = Scene::parse(&text, "bench", &[]).expect("bench scene parses");
        let mut base = scene.boundary.remove(0);
        base.prepare(&domain);
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut best = f64::INFINITY;
                for (k, d) in discs.iter().enumerate() {
                    if let Hit::At(t) = base.predict(black_box(d), [0.0, -1.0], 0.01 * k as f64, 2.0) {
                        best = best.min(t);
                    }
                }
                best
            })
        });
    }
    group.finish();
}

fn cell_crossing(c: &mut Criterion) {
    // 10⁴ discs on a 100 × 100 periodic grid; each crossing moves one disc to the next cell and lists the cells
    // that entered its stencil, as the engine does.
    let n = 10_000;
    let mut grid = CellGrid::new([0.0, 0.0], [100.0, 100.0], [true, true], 1.0, n);
    let mut recs = vec![NIL; n];
    for i in 0..n {
        let cell = grid.locate([(i % 100) as f64 + 0.5, (i / 100) as f64 + 0.5]);
        grid.insert(&mut recs, i, cell);
    }
    let mut k = 0usize;
    let mut group = c.benchmark_group("cell crossing");
    group.throughput(Throughput::Elements(1));
    group.bench_function("cross + entering stencil", |b| {
        b.iter(|| {
            k = (k + 7919) % n;
            let (axis, up) = (k % 2, k % 3 == 0);
            let shift = grid.cross(&mut recs, k, axis, up);
            let mut cells = 0;
            grid.entering(grid.cell_of(k), axis, up).for_each(|c, _| cells += grid.head(c) as usize);
            shift + cells as f64
        })
    });
    group.bench_function("outward_crossing under gravity (1024 faces)", |b| {
        let data = pairs(1024);
        b.iter(|| {
            let mut best = f64::INFINITY;
            for &(r, v) in &data {
                best = best.min(outward_crossing(black_box(r[0].abs()), black_box(v[0]), -1.0));
            }
            best
        })
    });
    group.finish();
}

fn queue_operations(c: &mut Criterion) {
    // A simulation's pattern: the earliest entry is taken and re-scheduled later, and so is a random partner.
    let mut group = c.benchmark_group("event queue");
    group.throughput(Throughput::Elements(1));
    for n in [1_000usize, 10_000, 1_000_000] {
        let mut q = EventQueue::new(n);
        let mut s = <SimRng as rand::SeedableRng>::seed_from_u64(0x2545F4914F6CDD1D);
        let mut u = move || rand::RngExt::random::<f64>(&mut s);
        for i in 0..n {
            q.update(i, u());
        }
        q.rebuild(2.0 / n as f64);
        group.bench_function(format!("pop + 2 re-schedules, N={n}"), |b| {
            b.iter(|| {
                let i = q.min();
                let now = q.time(i);
                q.update(i, now - u().ln());
                let j = (u() * n as f64) as usize % n;
                q.update(j, now - u().ln());
                now
            })
        });
    }
    group.finish();
}

criterion_group!(benches, kernels, base_predictions, cell_crossing, queue_operations);
criterion_main!(benches);
