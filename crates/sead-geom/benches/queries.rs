//! Query benchmarks (seeded): one primitive against one threat of each kind (segments and
//! arcs: arcs against triangles and polygons are closed form, target within 2x of a segment
//! against the same shape), against a bare segment-circle loop as the baseline, and
//! whole-field queries with 20, 200 and 2000 threats against a brute-force loop over all
//! threats.
//!
//! Every benchmark runs a batch of `BATCH` primitives: criterion's time is per batch, and
//! its throughput line (`elem/s`) gives the rate per primitive (time / `BATCH` = time per
//! query).

// Bench fixtures are fixed, valid specs.
#![allow(clippy::unwrap_used)]

use core::f64::consts::TAU;
use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use sead_geom::{Arc, Point2, Primitive, Segment, Threat, ThreatField, ThreatSpec};

const BATCH: usize = 1024;
const SEED: u64 = 0x5EAD_6E03;

/// The baseline: a bare segment-vs-disc test of about twenty lines.
#[inline(never)]
fn bare_loop(segs: &[(Point2, Point2)], c: Point2, r2: f64) -> usize {
    let mut hits = 0;
    for &(s, e) in segs {
        let (fx, fy) = (s.x - c.x, s.y - c.y);
        let (dx, dy) = (e.x - s.x, e.y - s.y);
        let a = dx * dx + dy * dy;
        let b = fx * dx + fy * dy;
        let t = if a > 0.0 {
            (-b / a).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (px, py) = (fx + t * dx, fy + t * dy);
        if px * px + py * py < r2 {
            hits += 1;
        }
    }
    hits
}

fn one_of_each() -> Vec<(&'static str, ThreatSpec)> {
    vec![
        (
            "circle",
            ThreatSpec::Circle {
                center_m: [0.0, 0.0],
                radius_m: 1000.0,
            },
        ),
        (
            "triangle",
            ThreatSpec::Triangle {
                center_m: [0.0, 0.0],
                side_m: 1700.0,
                azimuth_rad: 0.3,
            },
        ),
        (
            "ellipse",
            ThreatSpec::Ellipse {
                center_m: [0.0, 0.0],
                semi_minor_m: 600.0,
                axis_ratio: 2.5,
                azimuth_rad: 0.5,
            },
        ),
        (
            "polygon6",
            ThreatSpec::Polygon {
                vertices_m: (0..6)
                    .map(|k| {
                        let a = k as f64 * TAU / 6.0 + 0.1;
                        [1000.0 * a.cos(), 700.0 * a.sin()]
                    })
                    .collect(),
            },
        ),
    ]
}

/// Segments of 200 m to 3 km around the origin (about half of them hit a 1 km threat).
fn segments(rng: &mut Pcg64, n: usize, extent: f64) -> Vec<Segment> {
    (0..n)
        .map(|_| {
            let s = Point2::new(
                rng.random_range(-extent..extent),
                rng.random_range(-extent..extent),
            );
            let len = rng.random_range(200.0..3000.0);
            let dir = rng.random_range(0.0..TAU);
            Segment::new(s, Point2::new(s.x + len * dir.cos(), s.y + len * dir.sin()))
        })
        .collect()
}

fn arcs(rng: &mut Pcg64, n: usize, extent: f64) -> Vec<Arc> {
    (0..n)
        .map(|_| {
            let c = Point2::new(
                rng.random_range(-extent..extent),
                rng.random_range(-extent..extent),
            );
            Arc::new(
                c,
                rng.random_range(300.0..1500.0),
                rng.random_range(0.0..TAU),
                rng.random_range(-4.0..4.0),
            )
        })
        .collect()
}

fn single_threat(c: &mut Criterion) {
    let mut rng = Pcg64::seed_from_u64(SEED);
    let segs = segments(&mut rng, BATCH, 2500.0);
    let pairs: Vec<(Point2, Point2)> = segs.iter().map(|s| (s.start, s.end)).collect();
    let prims: Vec<Primitive> = segs.iter().map(|s| (*s).into()).collect();
    let arc_prims: Vec<Primitive> = arcs(&mut rng, BATCH, 2500.0)
        .into_iter()
        .map(Into::into)
        .collect();

    let mut g = c.benchmark_group("segment");
    g.throughput(Throughput::Elements(BATCH as u64));
    g.bench_function("bare_loop_circle", |b| {
        b.iter(|| bare_loop(black_box(&pairs), Point2::ORIGIN, 1e6))
    });
    for (name, spec) in one_of_each() {
        for margin in [0.0, 50.0] {
            let t = Threat::from_spec_with_margin(&spec, margin).unwrap();
            let id = format!("{name}_m{margin}");
            g.bench_function(BenchmarkId::new("intersects", &id), |b| {
                b.iter(|| black_box(&prims).iter().filter(|p| t.intersects(p)).count())
            });
            g.bench_function(BenchmarkId::new("exposure", &id), |b| {
                b.iter(|| {
                    black_box(&prims)
                        .iter()
                        .map(|p| t.exposure_m(p))
                        .sum::<f64>()
                })
            });
            g.bench_function(BenchmarkId::new("clearance", &id), |b| {
                b.iter(|| {
                    black_box(&prims)
                        .iter()
                        .map(|p| t.primitive_clearance_m(p))
                        .sum::<f64>()
                })
            });
        }
    }
    g.finish();

    let mut g = c.benchmark_group("arc");
    g.throughput(Throughput::Elements(BATCH as u64));
    for (name, spec) in one_of_each() {
        let t = Threat::from_spec(&spec).unwrap();
        g.bench_function(BenchmarkId::new("intersects", name), |b| {
            b.iter(|| {
                black_box(&arc_prims)
                    .iter()
                    .filter(|p| t.intersects(p))
                    .count()
            })
        });
        g.bench_function(BenchmarkId::new("exposure", name), |b| {
            b.iter(|| {
                black_box(&arc_prims)
                    .iter()
                    .map(|p| t.exposure_m(p))
                    .sum::<f64>()
            })
        });
        g.bench_function(BenchmarkId::new("clearance", name), |b| {
            b.iter(|| {
                black_box(&arc_prims)
                    .iter()
                    .map(|p| t.primitive_clearance_m(p))
                    .sum::<f64>()
            })
        });
    }
    // Closed-form arcs against a triangle with a margin (rounded corners).
    let t = Threat::from_spec_with_margin(&one_of_each()[1].1, 50.0).unwrap();
    g.bench_function(BenchmarkId::new("exposure", "triangle_m50"), |b| {
        b.iter(|| {
            black_box(&arc_prims)
                .iter()
                .map(|p| t.exposure_m(p))
                .sum::<f64>()
        })
    });
    g.finish();
}

/// A field of `n` threats of the four kinds at the paper's density (20 threats in a
/// 40 km square), so larger fields cover a larger area.
fn field_specs(rng: &mut Pcg64, n: usize) -> (Vec<ThreatSpec>, f64) {
    let half = 20_000.0 * (n as f64 / 20.0).sqrt();
    let specs = (0..n)
        .map(|i| {
            let c = [rng.random_range(-half..half), rng.random_range(-half..half)];
            let az = rng.random_range(0.0..TAU);
            match i % 4 {
                0 => ThreatSpec::Circle {
                    center_m: c,
                    radius_m: rng.random_range(1000.0..3000.0),
                },
                1 => ThreatSpec::Triangle {
                    center_m: c,
                    side_m: rng.random_range(2000.0..5000.0),
                    azimuth_rad: az,
                },
                2 => ThreatSpec::Ellipse {
                    center_m: c,
                    semi_minor_m: rng.random_range(700.0..1500.0),
                    axis_ratio: rng.random_range(1.2..3.0),
                    azimuth_rad: az,
                },
                _ => ThreatSpec::Polygon {
                    vertices_m: (0..5)
                        .map(|k| {
                            let a = az + k as f64 * TAU / 5.0;
                            [c[0] + 2000.0 * a.cos(), c[1] + 2000.0 * a.sin()]
                        })
                        .collect(),
                },
            }
        })
        .collect();
    (specs, half)
}

fn whole_field(c: &mut Criterion) {
    let mut g = c.benchmark_group("field");
    g.throughput(Throughput::Elements(BATCH as u64));
    for n in [20usize, 200, 2000] {
        let mut rng = Pcg64::seed_from_u64(SEED ^ n as u64);
        let (specs, half) = field_specs(&mut rng, n);
        let field = ThreatField::from_specs(&specs, 0.0).unwrap();
        let prims: Vec<Primitive> = segments(&mut rng, BATCH, half)
            .into_iter()
            .map(Into::into)
            .collect();
        let arc_prims: Vec<Primitive> = arcs(&mut rng, BATCH, half)
            .into_iter()
            .map(Into::into)
            .collect();
        let threats = field.threats();
        g.bench_function(BenchmarkId::new("count_intersecting_segment", n), |b| {
            b.iter(|| {
                black_box(&prims)
                    .iter()
                    .map(|p| field.count_intersecting(p))
                    .sum::<usize>()
            })
        });
        g.bench_function(BenchmarkId::new("brute_force_segment", n), |b| {
            b.iter(|| {
                black_box(&prims)
                    .iter()
                    .map(|p| threats.iter().filter(|t| t.intersects(p)).count())
                    .sum::<usize>()
            })
        });
        g.bench_function(BenchmarkId::new("exposure_segment", n), |b| {
            b.iter(|| {
                black_box(&prims)
                    .iter()
                    .map(|p| field.exposure_m(p))
                    .sum::<f64>()
            })
        });
        g.bench_function(BenchmarkId::new("count_intersecting_arc", n), |b| {
            b.iter(|| {
                black_box(&arc_prims)
                    .iter()
                    .map(|p| field.count_intersecting(p))
                    .sum::<usize>()
            })
        });
        g.bench_function(BenchmarkId::new("brute_force_arc", n), |b| {
            b.iter(|| {
                black_box(&arc_prims)
                    .iter()
                    .map(|p| threats.iter().filter(|t| t.intersects(p)).count())
                    .sum::<usize>()
            })
        });
        let pts: Vec<Point2> = prims.iter().map(|p| p.start_point()).collect();
        g.bench_function(BenchmarkId::new("count_containing_point", n), |b| {
            b.iter(|| {
                black_box(&pts)
                    .iter()
                    .map(|p| field.count_containing(*p))
                    .sum::<usize>()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, single_threat, whole_field);
criterion_main!(benches);
