//! How planning cost grows with the number of threats and of UAVs (seeded inputs; the
//! figures are in docs/performance.md).
//!
//! - `scaling_fitness/{polyline,dubins_chain}/N`: one penalty-fitness evaluation (L = 4,
//!   a swarm-like mix of random and feasible vectors) on a random field of N = 20, 200 and
//!   2 000 threats covering the same share of the 40 km square (threat size shrinks like
//!   1 / sqrt(N)). Target: the 2 000-threat cost within 3x of the 20-threat cost (the
//!   fitness's grid broad phase, and the field's BVH for the Dubins pieces).
//! - `scaling_threats/ipso_200x100_l4/N`: one IPSO-PPG run (the paper's budget, one thread)
//!   on those fields.
//! - `scaling_uavs/ipso_200x100_l4/U`: U = 1, 4, 16 and 64 UAVs (each its own start, goal
//!   and seed) planned in parallel on the 20-threat field on the global rayon pool, as the
//!   mission pipeline's planning stage does.
//!
//! Sample sizes are small: the largest cases take a second or more per iteration.

#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rand::Rng;
use rayon::prelude::*;
use sead_geom::{Point2, Pose2, ThreatField, ThreatSpec};
use sead_ppg::{
    PAPER_PENALTY_DELTA, PathObjective, PlanRequest, Planner, SearchBox, SwarmPlannerConfig,
    WaypointCount, WaypointProblem, ipso_ppg,
};
use sead_swarm::{Problem, rng_from_seed};

const SIDE_M: f64 = 40_000.0;

fn start() -> Pose2 {
    Pose2::new(2_000.0, 2_000.0, std::f64::consts::FRAC_PI_4)
}

fn goal() -> Pose2 {
    Pose2::new(38_000.0, 38_000.0, std::f64::consts::FRAC_PI_4)
}

/// `count` random threats of the four shapes over the 40 km square, about 25 % of it
/// covered whatever the count, none within 1.5 km of the start or the goal.
fn random_field(count: usize, seed: u64) -> ThreatField {
    let mut rng = rng_from_seed(seed);
    let scale = (20.0 / count as f64).sqrt();
    let mut specs = Vec::new();
    while specs.len() < count {
        let c = Point2::new(rng.random_range(0.0..SIDE_M), rng.random_range(0.0..SIDE_M));
        let size: f64 = scale * rng.random_range(1_500.0..2_500.0);
        let az: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        if c.distance(start().position) < 1_500.0 + 1.3 * size
            || c.distance(goal().position) < 1_500.0 + 1.3 * size
        {
            continue;
        }
        specs.push(match specs.len() % 4 {
            0 => ThreatSpec::Circle {
                center_m: [c.x, c.y],
                radius_m: size,
            },
            1 => ThreatSpec::Triangle {
                center_m: [c.x, c.y],
                side_m: 1.7 * size,
                azimuth_rad: az,
            },
            2 => ThreatSpec::Ellipse {
                center_m: [c.x, c.y],
                semi_minor_m: 0.6 * size,
                axis_ratio: 1.8,
                azimuth_rad: az,
            },
            _ => ThreatSpec::Polygon {
                vertices_m: (0..5)
                    .map(|k| {
                        let a = az + k as f64 * std::f64::consts::TAU / 5.0;
                        [c.x + size * a.cos(), c.y + size * a.sin()]
                    })
                    .collect(),
            },
        });
    }
    ThreatField::from_specs(&specs, 0.0).unwrap()
}

fn fitness(c: &mut Criterion) {
    let l = 4;
    let region = SearchBox::default().region(start().position, goal().position);
    for (name, objective) in [
        ("polyline", PathObjective::Polyline),
        ("dubins_chain", PathObjective::DubinsChain),
    ] {
        let mut g = c.benchmark_group(format!("scaling_fitness/{name}"));
        for n in [20, 200, 2_000] {
            let field = random_field(n, n as u64);
            let problem = WaypointProblem::new(
                &field,
                start(),
                goal(),
                l,
                region,
                PAPER_PENALTY_DELTA,
                objective,
                800.0,
                32,
            );
            let mut rng = rng_from_seed(4);
            let xs: Vec<Vec<f64>> = (0..256)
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
            g.throughput(Throughput::Elements(xs.len() as u64));
            g.bench_function(BenchmarkId::from_parameter(n), |b| {
                b.iter(|| xs.iter().map(|x| problem.cost(black_box(x))).sum::<f64>())
            });
        }
        g.finish();
    }
}

fn threats(c: &mut Criterion) {
    let config = SwarmPlannerConfig {
        waypoints: WaypointCount::Fixed(4),
        ..SwarmPlannerConfig::default()
    };
    let ipso = ipso_ppg(200, config).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut g = c.benchmark_group("scaling_threats/ipso_200x100_l4");
    g.sample_size(10);
    for n in [20, 200, 2_000] {
        let field = random_field(n, n as u64);
        let req = PlanRequest::new(start(), goal(), &field, 800.0);
        let mut seed = 0;
        g.bench_function(BenchmarkId::from_parameter(n), |b| {
            b.iter(|| {
                seed += 1;
                one.install(|| ipso.plan(&req, &mut rng_from_seed(seed)).unwrap())
            })
        });
    }
    g.finish();
}

fn uavs(c: &mut Criterion) {
    let field = random_field(20, 20);
    let config = SwarmPlannerConfig {
        waypoints: WaypointCount::Fixed(4),
        ..SwarmPlannerConfig::default()
    };
    let ipso = ipso_ppg(200, config).unwrap();
    // Each UAV flies from a point of the south-west corner region to one of the north-east.
    let mut rng = rng_from_seed(64);
    let pairs: Vec<(Pose2, Pose2)> = (0..64)
        .map(|_| {
            let s = Pose2::new(
                rng.random_range(1_000.0..3_000.0),
                rng.random_range(1_000.0..3_000.0),
                std::f64::consts::FRAC_PI_4,
            );
            let e = Pose2::new(
                rng.random_range(37_000.0..39_000.0),
                rng.random_range(37_000.0..39_000.0),
                std::f64::consts::FRAC_PI_4,
            );
            (s, e)
        })
        .collect();
    let mut g = c.benchmark_group("scaling_uavs/ipso_200x100_l4");
    g.sample_size(10);
    for count in [1usize, 4, 16, 64] {
        g.bench_function(BenchmarkId::from_parameter(count), |b| {
            b.iter(|| {
                pairs[..count]
                    .par_iter()
                    .enumerate()
                    .map(|(k, &(s, e))| {
                        let req = PlanRequest::new(s, e, &field, 800.0);
                        ipso.plan(&req, &mut rng_from_seed(k as u64))
                            .unwrap()
                            .stats
                            .length_m
                    })
                    .sum::<f64>()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, fitness, threats, uavs);
criterion_main!(benches);
