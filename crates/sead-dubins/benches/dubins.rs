//! Benchmarks of sead-dubins against the `dubins_paths` crate (same run, seeded inputs).
//!
//! - `shortest_length`: shortest length over random queries (40 km box, r in [0.3, 0.6] km),
//!   per query; target <= 0.45x `dubins_paths` (issue 15).
//! - `sample_50m`: sampling the shortest path every 50 m, per point; target no slower than
//!   `dubins_paths`.
//! - `batch`: 100 000 shortest lengths on explicit rayon pools of 1 and 2 threads; target
//!   >= 1.7x with 2 threads.
//!
//! Quick run: `cargo bench -p sead-dubins --bench dubins -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use dubins_paths::f64::{DubinsPath as Oracle, PosRot};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use sead_dubins::{DubinsPath, batch};
use sead_geom::Pose2;

const BOX_M: f64 = 40_000.0;

fn queries(n: usize, seed: u64) -> Vec<(Pose2, Pose2, f64)> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let pose = |rng: &mut Pcg64Mcg| {
        Pose2::new(
            rng.random_range(0.0..BOX_M),
            rng.random_range(0.0..BOX_M),
            rng.random_range(-core::f64::consts::PI..core::f64::consts::PI),
        )
    };
    (0..n)
        .map(|_| {
            let a = pose(&mut rng);
            let b = pose(&mut rng);
            (a, b, rng.random_range(300.0..600.0))
        })
        .collect()
}

fn posrot(p: Pose2) -> PosRot {
    PosRot::from_floats(p.position.x, p.position.y, p.heading_rad)
}

fn shortest_length(c: &mut Criterion) {
    let qs = queries(1024, 1);
    let oracle_qs: Vec<_> = qs
        .iter()
        .map(|&(a, b, r)| (posrot(a), posrot(b), r))
        .collect();
    let mut g = c.benchmark_group("shortest_length");
    g.throughput(Throughput::Elements(qs.len() as u64));
    g.bench_function("sead_dubins", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &(a, g, r) in &qs {
                sum += DubinsPath::shortest_length_m(black_box(a), black_box(g), r).unwrap_or(0.0);
            }
            sum
        });
    });
    g.bench_function("sead_dubins_full_path", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &(a, g, r) in &qs {
                sum += DubinsPath::shortest(black_box(a), black_box(g), r)
                    .map_or(0.0, |p| p.length_m());
            }
            sum
        });
    });
    g.bench_function("dubins_paths", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &(a, g, r) in &oracle_qs {
                sum += Oracle::shortest_from(black_box(a), black_box(g), r)
                    .map_or(0.0, |p| p.length());
            }
            sum
        });
    });
    g.finish();
}

fn sample_50m(c: &mut Criterion) {
    let qs = queries(64, 2);
    let ours: Vec<DubinsPath> = qs
        .iter()
        .filter_map(|&(a, b, r)| DubinsPath::shortest(a, b, r).ok())
        .collect();
    let theirs: Vec<Oracle> = qs
        .iter()
        .filter_map(|&(a, b, r)| Oracle::shortest_from(posrot(a), posrot(b), r).ok())
        .collect();
    let step = 50.0;
    let our_points: usize = ours
        .iter()
        .map(|p| p.sample(step).map_or(0, |s| s.len()))
        .sum();
    let their_points: usize = theirs.iter().map(|p| p.sample_many(step).len()).sum();
    let mut g = c.benchmark_group("sample_50m");
    g.throughput(Throughput::Elements(our_points as u64));
    g.bench_function("sead_dubins", |b| {
        b.iter(|| {
            let mut n = 0;
            for p in &ours {
                n += black_box(p).sample(step).map_or(0, |s| s.len());
            }
            n
        });
    });
    let mut buf = Vec::with_capacity(4096);
    g.bench_function("sead_dubins_into", |b| {
        b.iter(|| {
            let mut n = 0;
            for p in &ours {
                buf.clear();
                let _ = black_box(p).sample_into(step, &mut buf);
                n += buf.len();
            }
            n
        });
    });
    g.throughput(Throughput::Elements(their_points as u64));
    g.bench_function("dubins_paths", |b| {
        b.iter(|| {
            let mut n = 0;
            for p in &theirs {
                n += black_box(p).sample_many(step).len();
            }
            n
        });
    });
    g.finish();
}

fn batch_threads(c: &mut Criterion) {
    let qs = queries(100_000, 3);
    let r = 450.0;
    let pairs: Vec<(Pose2, Pose2)> = qs.iter().map(|&(a, b, _)| (a, b)).collect();
    let mut out = vec![0.0; pairs.len()];
    let mut g = c.benchmark_group("batch");
    g.throughput(Throughput::Elements(pairs.len() as u64));
    g.sample_size(20);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap_or_else(|e| panic!("thread pool: {e}"));
        g.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| {
                pool.install(|| batch::shortest_lengths_into(black_box(&pairs), r, &mut out))
            });
        });
    }
    g.finish();
}

criterion_group!(benches, shortest_length, sample_50m, batch_threads);
criterion_main!(benches);
