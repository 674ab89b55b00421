//! Benchmarks of the reference planner (seeded inputs, default options: 32-gon ellipse
//! bracket, both runs when the field has ellipses).
//!
//! - `reference/field20`: the 20-threat 40 km field of the `ppg` bench (circles,
//!   triangles, ellipses), start (2, 2) km to goal (38, 38) km. Target well under 1 ms.
//! - `reference/field20_no_ellipses`: the same field with ellipses replaced by circles of
//!   their semi-major axis: the exact case, one run.
//! - `reference/random2000`: 2 000 random threats (the four shapes, 150-450 m) over the
//!   same 40 km square, 50 m margin. Target under 100 ms.

#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rand::Rng;
use sead_geom::{Aabb, Point2, ThreatField, ThreatSpec};
use sead_ppg::{ReferenceOptions, shortest_path};
use sead_swarm::rng_from_seed;

/// The `ppg` bench's field: twenty threats of the three shapes on a jittered 5 x 4 lattice.
fn field20(ellipses: bool) -> ThreatField {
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
                _ if !ellipses => ThreatSpec::Circle {
                    center_m: [cx, cy],
                    radius_m: 1.26 * size,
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

/// `count` random threats of the four shapes over 40 km x 40 km, none covering the start
/// or the goal.
fn random_field(count: usize, seed: u64) -> ThreatField {
    let mut rng = rng_from_seed(seed);
    let mut specs = Vec::new();
    while specs.len() < count {
        let (x, y) = (
            rng.random_range(0.0..40_000.0),
            rng.random_range(0.0..40_000.0),
        );
        let size: f64 = rng.random_range(150.0..450.0);
        let az: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        if Point2::new(x, y).distance(start()) < 1_000.0
            || Point2::new(x, y).distance(goal()) < 1_000.0
        {
            continue;
        }
        specs.push(match specs.len() % 4 {
            0 => ThreatSpec::Circle {
                center_m: [x, y],
                radius_m: size,
            },
            1 => ThreatSpec::Triangle {
                center_m: [x, y],
                side_m: 1.7 * size,
                azimuth_rad: az,
            },
            2 => ThreatSpec::Ellipse {
                center_m: [x, y],
                semi_minor_m: 0.6 * size,
                axis_ratio: 1.8,
                azimuth_rad: az,
            },
            _ => ThreatSpec::Polygon {
                vertices_m: (0..5)
                    .map(|k| {
                        let a = az + k as f64 * std::f64::consts::TAU / 5.0;
                        [x + size * a.cos(), y + size * a.sin()]
                    })
                    .collect(),
            },
        });
    }
    ThreatField::from_specs(&specs, 50.0).unwrap()
}

fn start() -> Point2 {
    Point2::new(2_000.0, 2_000.0)
}

fn goal() -> Point2 {
    Point2::new(38_000.0, 38_000.0)
}

fn area() -> Aabb {
    Aabb::from_points(Point2::new(0.0, 0.0), Point2::new(40_000.0, 40_000.0))
}

fn reference(c: &mut Criterion) {
    let opts = ReferenceOptions::default();
    let mut g = c.benchmark_group("reference");
    for (name, field) in [
        ("field20", field20(true)),
        ("field20_no_ellipses", field20(false)),
    ] {
        let p = shortest_path(&field, start(), goal(), area(), &opts).unwrap();
        eprintln!(
            "{name}: length {:.1} m, lower bound {:.1} m, {:?}",
            p.length_m, p.lower_bound_m, p.stats
        );
        g.bench_function(name, |b| {
            b.iter(|| shortest_path(black_box(&field), start(), goal(), area(), &opts).unwrap())
        });
    }
    let field = random_field(2_000, 2_000);
    let p = shortest_path(&field, start(), goal(), area(), &opts).unwrap();
    eprintln!(
        "random2000: length {:.1} m, lower bound {:.1} m, {:?}",
        p.length_m, p.lower_bound_m, p.stats
    );
    g.sample_size(10);
    g.bench_function("random2000", |b| {
        b.iter(|| shortest_path(black_box(&field), start(), goal(), area(), &opts).unwrap())
    });
    g.finish();
}

criterion_group!(benches, reference);
criterion_main!(benches);
