//! Benchmarks of sead-ppg (seeded inputs).
//!
//! - `si_ppg/ipso_200x100_l4_20threats`: one IPSO-PPG run (population 200, 100 iterations,
//!   L = 4) on a 20-threat 40 km field, on a one-thread rayon pool. Target <= 6 ms (issue 15;
//!   11.5 ms before its work, idle machine).
//! - `fitness/*`: the penalty fitness against the bare cost of its geometric tests (every
//!   waypoint test and every segment test, no short cut). Target: fitness within 2x.
//! - `rrt/*`: one run of each RRT-family planner with a budget that succeeds.
//!
//! The full Table 3 (6 x 30 runs) is timed by `cargo xtask reproduce-table3` (target < 30 s).

#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rand::Rng;
use sead_geom::{Point2, Pose2, Primitive, Segment, ThreatField, ThreatSpec};
use sead_ppg::{
    BiRrt, PAPER_PENALTY_DELTA, PathObjective, PlanRequest, Planner, Rrt, RrtParams, RrtStar,
    RrtStarParams, SasParams, SasRrt, SearchBox, SwarmPlannerConfig, WaypointCount,
    WaypointProblem, ibats_ppg, ipso_ppg,
};
use sead_swarm::{Problem, rng_from_seed};

/// Twenty threats of the three shapes on a jittered 5 x 4 lattice over 40 km x 40 km.
fn field20() -> ThreatField {
    let mut rng = rng_from_seed(20);
    let mut specs = Vec::new();
    for i in 0..5 {
        for j in 0..4 {
            let cx = 6_000.0 + 7_000.0 * i as f64 + rng.random_range(-1_000.0..1_000.0);
            let cy = 7_000.0 + 8_500.0 * j as f64 + rng.random_range(-1_000.0..1_000.0);
            let size = rng.random_range(1_500.0..2_500.0);
            let az = rng.random_range(0.0..std::f64::consts::PI);
            specs.push(match (i + j) % 3 {
                0 => ThreatSpec::Circle {
                    center_m: [cx, cy],
                    radius_m: size,
                },
                1 => ThreatSpec::Triangle {
                    center_m: [cx, cy],
                    side_m: 2.0 * size,
                    azimuth_rad: az,
                },
                _ => ThreatSpec::Ellipse {
                    center_m: [cx, cy],
                    semi_minor_m: 0.7 * size,
                    axis_ratio: 1.8,
                    azimuth_rad: az,
                },
            });
        }
    }
    ThreatField::from_specs(&specs, 0.0).unwrap()
}

fn start() -> Pose2 {
    Pose2::new(2_000.0, 2_000.0, std::f64::consts::FRAC_PI_4)
}

fn goal() -> Pose2 {
    Pose2::new(38_000.0, 38_000.0, std::f64::consts::FRAC_PI_4)
}

fn si_ppg(c: &mut Criterion) {
    let field = field20();
    let req = PlanRequest::new(start(), goal(), &field, 800.0);
    let config = SwarmPlannerConfig {
        waypoints: WaypointCount::Fixed(4),
        ..SwarmPlannerConfig::default()
    };
    let ipso = ipso_ppg(200, config.clone()).unwrap();
    let ibats = ibats_ppg(200, config).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut g = c.benchmark_group("si_ppg");
    g.sample_size(20);
    let mut seed = 0;
    g.bench_function("ipso_200x100_l4_20threats", |b| {
        b.iter(|| {
            seed += 1;
            one.install(|| ipso.plan(&req, &mut rng_from_seed(seed)).unwrap())
        })
    });
    g.bench_function("ibats_200x100_l4_20threats", |b| {
        b.iter(|| {
            seed += 1;
            one.install(|| ibats.plan(&req, &mut rng_from_seed(seed)).unwrap())
        })
    });
    g.finish();
}

fn fitness(c: &mut Criterion) {
    let field = field20();
    let l = 4;
    let region = SearchBox::default().region(start().position, goal().position);
    let problem = WaypointProblem::new(
        &field,
        start(),
        goal(),
        l,
        region,
        PAPER_PENALTY_DELTA,
        PathObjective::Polyline,
        800.0,
        32,
    );
    // A mix like a swarm's: half random vectors, half feasible individuals.
    let mut rng = rng_from_seed(4);
    let xs: Vec<Vec<f64>> = (0..1_000)
        .map(|k| {
            let mut x = vec![0.0; 2 * l];
            if k % 2 == 1 && problem.feasible_individual(&mut rng, &mut x) {
                return x;
            }
            for (d, b) in x.iter_mut().zip(problem.bounds()) {
                *d = rng.random_range(b[0]..b[1]);
            }
            x
        })
        .collect();
    let mut g = c.benchmark_group("fitness");
    g.throughput(criterion::Throughput::Elements(xs.len() as u64));
    g.bench_function("penalty_fitness_l4_20threats", |b| {
        b.iter(|| xs.iter().map(|x| problem.cost(black_box(x))).sum::<f64>())
    });
    g.bench_function("bare_geometric_tests_l4_20threats", |b| {
        b.iter(|| {
            let mut hits = 0usize;
            for x in &xs {
                let pt = |i: usize| match i {
                    0 => start().position,
                    i if i > l => goal().position,
                    i => Point2::new(x[2 * i - 2], x[2 * i - 1]),
                };
                for i in 1..=l {
                    hits += field.count_containing(black_box(pt(i)));
                }
                for i in 0..=l {
                    hits += field
                        .count_intersecting(&Primitive::Segment(Segment::new(pt(i), pt(i + 1))));
                }
            }
            hits
        })
    });
    g.finish();
}

fn rrt(c: &mut Criterion) {
    let field = field20();
    let req = PlanRequest::new(start(), goal(), &field, 800.0);
    let params = RrtParams::default().with_max_iterations(30_000);
    let planners: Vec<Box<dyn Planner>> = vec![
        Box::new(Rrt::new(params).unwrap()),
        Box::new(BiRrt::new(params).unwrap()),
        Box::new(SasRrt::new(params, SasParams::default()).unwrap()),
        Box::new(RrtStar::new(params, RrtStarParams::default()).unwrap()),
    ];
    let mut g = c.benchmark_group("rrt");
    g.sample_size(10);
    for p in &planners {
        let mut seed = 0;
        g.bench_function(format!("{}_30000", p.name()), |b| {
            b.iter(|| {
                seed += 1;
                p.plan(&req, &mut rng_from_seed(seed)).unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, si_ppg, fitness, rrt);
criterion_main!(benches);
