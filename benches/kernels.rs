//! Pair kernels: contact prediction and impulse resolution.

use criterion::{Criterion, criterion_group, criterion_main};
use granular::collision::kernels::{pair_contact_time, resolve_pair};
use granular::engine::outward_crossing;
use std::hint::black_box;

fn pairs(n: usize) -> Vec<([f64; 2], [f64; 2])> {
    let mut s = 0x9E3779B97F4A7C15u64;
    let mut u = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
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
    c.bench_function("outward_crossing under gravity (1024 faces)", |b| {
        b.iter(|| {
            let mut best = f64::INFINITY;
            for &(r, v) in &data {
                best = best.min(outward_crossing(black_box(r[0].abs()), black_box(v[0]), -1.0));
            }
            best
        })
    });
}

criterion_group!(benches, kernels);
criterion_main!(benches);
