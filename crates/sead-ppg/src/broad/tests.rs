//! The index against the fields' own counts and brute force.

use super::*;
use rand::Rng;
use sead_geom::{Primitive, ThreatField, ThreatSpec};

/// `count` random threats of the four shapes in a 20 km square, margin 30 m.
fn field(count: usize, seed: u64) -> ThreatField {
    let mut rng = sead_swarm::rng_from_seed(seed);
    let scale = (20.0 / count as f64).sqrt();
    let specs: Vec<ThreatSpec> = (0..count)
        .map(|k| {
            let c = [
                rng.random_range(0.0..20_000.0),
                rng.random_range(0.0..20_000.0),
            ];
            let size = scale * rng.random_range(800.0..2_000.0);
            let az = rng.random_range(0.0..std::f64::consts::TAU);
            match k % 4 {
                0 => ThreatSpec::Circle {
                    center_m: c,
                    radius_m: size,
                },
                1 => ThreatSpec::Triangle {
                    center_m: c,
                    side_m: 1.7 * size,
                    azimuth_rad: az,
                },
                2 => ThreatSpec::Ellipse {
                    center_m: c,
                    semi_minor_m: 0.6 * size,
                    axis_ratio: 1.8,
                    azimuth_rad: az,
                },
                _ => ThreatSpec::Polygon {
                    vertices_m: (0..5)
                        .map(|i| {
                            let a = az + i as f64 * std::f64::consts::TAU / 5.0;
                            [c[0] + size * a.cos(), c[1] + size * a.sin()]
                        })
                        .collect(),
                },
            }
        })
        .collect();
    ThreatField::from_specs(&specs, 30.0).unwrap()
}

#[test]
fn counts_equal_the_fields_counts_with_and_without_grid() {
    for (count, seed) in [
        (1, 5),
        (20, 1),
        (47, 2),
        (64, 6),
        (65, 7),
        (300, 3),
        (2_000, 4),
    ] {
        let field = field(count, seed);
        let index = CircleIndex::new(field.threats());
        assert_eq!(index.grid.is_some(), count > MASK_MAX_THREATS);
        assert_eq!(index.masks.is_some(), count <= MASK_MAX_THREATS);
        let mut rng = sead_swarm::rng_from_seed(seed + 100);
        let mut point = || {
            Point2::new(
                rng.random_range(-2_000.0..22_000.0),
                rng.random_range(-2_000.0..22_000.0),
            )
        };
        for k in 0..3_000 {
            let a = point();
            // Long, short and zero-length segments.
            let b = match k % 3 {
                0 => point(),
                1 => a.lerp(point(), 0.05),
                _ => a,
            };
            assert_eq!(
                index.count_containing(field.threats(), a),
                field.count_containing(a),
                "{count} threats, point {a:?}"
            );
            assert_eq!(
                index.count_segment(field.threats(), a, b),
                field.count_intersecting(&Primitive::Segment(Segment::new(a, b))),
                "{count} threats, segment {a:?} {b:?}"
            );
        }
        let nan = Point2::new(f64::NAN, 1.0);
        assert_eq!(index.count_containing(field.threats(), nan), 0);
        assert_eq!(index.count_segment(field.threats(), nan, Point2::ORIGIN), 0);
    }
}

/// Brute force: every threat's exact test.
fn brute(threats: &[Threat], a: Point2, b: Point2) -> (usize, usize) {
    let seg = Segment::new(a, b);
    (
        threats.iter().filter(|t| t.contains(a)).count(),
        threats
            .iter()
            .filter(|t| t.segment_intersects(&seg))
            .count(),
    )
}

/// A field of whole-metre circles and polygons (margin 0), so that boundary points,
/// tangents and edges are exact.
fn exact_field(seeds: &[(i32, i32, u16, u8)]) -> ThreatField {
    let specs: Vec<ThreatSpec> = seeds
        .iter()
        .map(|&(x, y, size, kind)| {
            let (x, y, r) = (f64::from(x), f64::from(y), f64::from(size) + 1.0);
            if kind % 2 == 0 {
                ThreatSpec::Circle {
                    center_m: [x, y],
                    radius_m: r,
                }
            } else {
                ThreatSpec::Polygon {
                    vertices_m: vec![[x - r, y], [x, y - r], [x + r, y], [x, y + r]],
                }
            }
        })
        .collect();
    ThreatField::from_specs(&specs, 0.0).unwrap()
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    /// The band masks and the grid give the brute-force counts, also for points on a
    /// boundary and segments that touch one (tangents, vertices, edges).
    #[test]
    fn index_counts_equal_brute_force_at_boundaries(
        seeds in proptest::collection::vec(
            (-20_000i32..20_000, -20_000i32..20_000, 10u16..3_000, 0u8..2),
            1..130,
        ),
        picks in proptest::collection::vec((0usize..1_000, 0u8..8, -5_000i32..5_000), 64),
    ) {
        let field = exact_field(&seeds);
        let threats = field.threats();
        let index = CircleIndex::new(threats);
        for &(pick, how, off) in &picks {
            let (x, y, size, _) = seeds[pick % seeds.len()];
            let (x, y, r) = (f64::from(x), f64::from(y), f64::from(size) + 1.0);
            let off = f64::from(off);
            let (a, b) = match how {
                // The rightmost boundary point (a vertex for the squares), as a point
                // and as the end of a segment from outside.
                0 => (Point2::new(x + r, y), Point2::new(x + r + 1.0 + off.abs(), y + off)),
                // The vertical tangent at the right (through a square's vertex).
                1 => (Point2::new(x + r, y - r - off.abs()), Point2::new(x + r, y + r + 1.0)),
                // Along a square's edge, and a chord of a circle.
                2 => (Point2::new(x - r, y), Point2::new(x, y - r)),
                // Through the centre, long.
                3 => (Point2::new(x - 3.0 * r - off, y + off), Point2::new(x + 3.0 * r, y - off)),
                // A zero-length segment on the top boundary point.
                4 => (Point2::new(x, y + r), Point2::new(x, y + r)),
                // Just inside the rightmost point, and a segment ending there.
                5 => (Point2::new(x + r * (1.0 - 1e-9), y), Point2::new(x + 2.0 * r, y + off)),
                // A segment whose closest approach is just inside the top point.
                6 => (
                    Point2::new(x - r - off.abs(), y + r * (1.0 - 1e-9)),
                    Point2::new(x + r + 1.0, y + r * (1.0 - 1e-9)),
                ),
                // A long diagonal.
                _ => (Point2::new(x + off, y - off), Point2::new(x - 4.0 * off, y + 4.0 * off)),
            };
            let (points, segments) = brute(threats, a, b);
            proptest::prop_assert_eq!(index.count_containing(threats, a), points);
            proptest::prop_assert_eq!(index.count_segment(threats, a, b), segments);
            proptest::prop_assert_eq!(index.any_containing(threats, a), points > 0);
            proptest::prop_assert_eq!(index.any_segment(threats, a, b), segments > 0);
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]

    /// Grid fields (more than 64 threats): segments along cell boundaries and cell centre
    /// lines, through cell corners (diagonals, steep and flat), ending on a corner or of
    /// zero length there, and arcs around corners, give the brute-force counts.
    #[test]
    fn grid_counts_equal_brute_force_on_cell_lines(
        seeds in proptest::collection::vec(
            (-8_000i32..8_000, -8_000i32..8_000, 10u16..600, 0u8..2),
            65..220,
        ),
        picks in proptest::collection::vec(
            (0usize..400, 0usize..400, 0usize..400, 0usize..400, 0u8..10),
            48,
        ),
    ) {
        let field = exact_field(&seeds);
        let threats = field.threats();
        let index = CircleIndex::new(threats);
        let grid = index.grid.as_ref().expect("more than 64 threats get a grid");
        let ([nx, ny], origin, cell_m) = grid.layout();
        // Cell k along an axis spans origin + (k -+ 1/2) cell: its boundaries are the
        // half-integer lines, its centre lines the integer ones.
        let at = |k: usize, n: usize, o: f64, half: bool| {
            o + ((k % (n + 1)) as f64 - if half { 0.5 } else { 0.0 }) * cell_m
        };
        for &(i, j, k, l, how) in &picks {
            let (x0, x1) = (at(i, nx, origin.x, true), at(k, nx, origin.x, true));
            let (y0, y1) = (at(j, ny, origin.y, true), at(l, ny, origin.y, true));
            let (a, b) = match how {
                // Along a vertical and a horizontal boundary.
                0 => (Point2::new(x0, y0), Point2::new(x0, y1)),
                1 => (Point2::new(x0, y0), Point2::new(x1, y0)),
                // Corner to corner (any slope, also exactly 45 degrees).
                2 => (Point2::new(x0, y0), Point2::new(x1, y1)),
                3 => (Point2::new(x0, y0), Point2::new(x0 + (y1 - y0), y1)),
                // Along centre lines.
                4 => (
                    Point2::new(at(i, nx, origin.x, false), y0),
                    Point2::new(at(i, nx, origin.x, false), y1),
                ),
                5 => (
                    Point2::new(x0, at(j, ny, origin.y, false)),
                    Point2::new(x1, at(j, ny, origin.y, false)),
                ),
                // From a threat's centre to a corner, and a point on a corner.
                6 => {
                    let (x, y, _, _) = seeds[i % seeds.len()];
                    (Point2::new(f64::from(x), f64::from(y)), Point2::new(x1, y1))
                }
                7 => (Point2::new(x0, y0), Point2::new(x0, y0)),
                // Nearly flat and nearly steep through a corner, from outside the grid.
                8 => (
                    Point2::new(x0 - 3.0 * cell_m * nx as f64, y0 - 1e-7),
                    Point2::new(x1, y0 + 1e-7),
                ),
                _ => (Point2::new(x0 + 1e-9, y0 - 9.0e4), Point2::new(x0 - 1e-9, y1)),
            };
            let (points, segments) = brute(threats, a, b);
            proptest::prop_assert_eq!(index.count_containing(threats, a), points);
            proptest::prop_assert_eq!(index.count_segment(threats, a, b), segments, "{:?} {:?}", a, b);
            proptest::prop_assert_eq!(index.any_segment(threats, a, b), segments > 0);
            // An arc around the corner, its box on the cell lines.
            let radius_m = (x1 - x0).abs().max(1.0);
            let arc = Primitive::Arc(sead_geom::Arc {
                center: a,
                radius_m,
                start_angle_rad: f64::from(how) * 0.7,
                sweep_rad: 4.0 - f64::from(how),
            });
            proptest::prop_assert_eq!(
                index.count_primitive(threats, &arc),
                threats.iter().filter(|t| t.intersects(&arc)).count()
            );
            proptest::prop_assert_eq!(index.count_primitive(threats, &arc), field.count_intersecting(&arc));
        }
    }
}
