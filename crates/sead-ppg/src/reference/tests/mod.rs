//! The bounded, turn-aware search against the previous full search (the oracle), on
//! random fields of 0 to 60 mixed threats, on both sides of the ellipse bracket.

#![allow(clippy::unwrap_used)]

mod oracle;

use core::f64::consts::PI;

use proptest::prelude::*;
use sead_geom::{Aabb, Point2, Primitive, ThreatField, ThreatSpec};

use super::search;
use super::surrogate::{Side, Surrogate};

fn spec(kind: u8, x: f64, y: f64, size: f64, az: f64) -> ThreatSpec {
    match kind % 4 {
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
                    let a = az + k as f64 * 2.0 * PI / 5.0 + 0.2 * (k % 2) as f64;
                    [x + size * a.cos(), y + size * a.sin()]
                })
                .collect(),
        },
    }
}

fn fields() -> impl Strategy<Value = (Vec<ThreatSpec>, f64)> {
    (
        prop::collection::vec(
            (
                0u8..4,
                0.0..10_000.0f64,
                0.0..10_000.0f64,
                100.0..800.0f64,
                0.0..PI,
            ),
            0..=60,
        ),
        prop_oneof![Just(0.0), 20.0..200.0f64],
    )
        .prop_map(|(v, m)| {
            (
                v.into_iter()
                    .map(|(k, x, y, s, a)| spec(k, x, y, s, a))
                    .collect(),
                m,
            )
        })
}

fn length(p: &[Primitive]) -> f64 {
    p.iter().map(Primitive::length_m).sum()
}

fn same(new: Option<f64>, old: Option<f64>, what: &str) -> Result<(), TestCaseError> {
    match (new, old) {
        (Some(a), Some(b)) => prop_assert!(
            (a - b).abs() <= 1e-9 * b.max(1.0),
            "{what}: {a} against the oracle's {b}"
        ),
        (a, b) => prop_assert_eq!(a.is_some(), b.is_some(), "{}: {:?} / {:?}", what, a, b),
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The same length as the oracle (1e-9 relative), or no path for both: unbounded, from
    /// the default first bound, and from the straight line (every bounded try fails
    /// until the bound passes the optimum).
    #[test]
    fn bounded_search_matches_the_full_search(
        (specs, margin) in fields(),
        ends in (0.0..10_000.0f64, 0.0..10_000.0f64, 0.0..10_000.0f64, 0.0..10_000.0f64),
    ) {
        let field = ThreatField::from_specs(&specs, margin).unwrap();
        let (s, g) = (Point2::new(ends.0, ends.1), Point2::new(ends.2, ends.3));
        prop_assume!(!field.contains(s) && !field.contains(g) && s.distance(g) > 1.0);
        let area = Aabb::from_points(Point2::new(-500.0, -500.0), Point2::new(10_500.0, 10_500.0));
        let sides = if specs.iter().any(|t| matches!(t, ThreatSpec::Ellipse { .. })) {
            vec![Side::Outer, Side::Inner]
        } else {
            vec![Side::Outer]
        };
        for side in sides {
            let sur = Surrogate::build(field.threats(), side, 32, 1e-6).unwrap();
            let checks = ThreatField::new(sur.threats.clone());
            let old = oracle::Search::new(&sur, &checks, area, s, g)
                .run()
                .map(|f| length(&f.primitives));
            for first in [f64::INFINITY, super::first_upper_bound_m(s, g), s.distance(g)] {
                let new = search::shortest(&sur, &checks, area, s, g, first)
                    .primitives
                    .map(|p| length(&p));
                same(new, old, &format!("{side:?}, first bound {first}"))?;
            }
        }
    }
}
