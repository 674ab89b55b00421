//! Property tests of the fast shortest length (`DubinsPath::shortest_length_m`, the planners'
//! fitness) against the `dubins_paths` crate and against the full path construction, on
//! random poses weighted towards the degenerate ones: coincident points, equal and opposite
//! headings, distances near 0, and circle centres near the tangency distances 2r and 4r
//! (where the inner tangents and the CCC words appear or vanish).

use core::f64::consts::PI;

use dubins_paths::f64::{DubinsPath as Oracle, PosRot};
use proptest::prelude::*;
use sead_dubins::DubinsPath;
use sead_geom::{Pose2, Vec2};

use crate::heading_error;

fn posrot(p: Pose2) -> PosRot {
    PosRot::from_floats(p.position.x, p.position.y, p.heading_rad)
}

/// A start pose, a turn radius (metres) and a goal heading drawn from the degenerate
/// choices: random, equal to the start's, opposite, or off by a hair.
fn start_radius_heading() -> impl Strategy<Value = (Pose2, f64, f64)> {
    (
        -3000.0..3000.0f64,
        -3000.0..3000.0f64,
        -PI..PI,
        prop_oneof![Just(1.0), 1.0..800.0f64],
        0..5u8,
        -PI..PI,
        -1e-9..1e-9f64,
    )
        .prop_map(|(x, y, h0, r, kind, h, hair)| {
            let h1 = match kind {
                0 => h,
                1 => h0,
                2 => h0 + PI,
                3 => h0 - PI + hair,
                _ => h0 + hair,
            };
            (Pose2::new(x, y, h0), r, h1)
        })
}

/// A goal position relative to the start: coincident, within a hair, at a multiple of `r`
/// near 2 and 4 (between the start's and the goal's turning circles or between the points),
/// or anywhere near.
fn degenerate_query() -> impl Strategy<Value = (Pose2, Pose2, f64)> {
    (
        start_radius_heading(),
        0..6u8,
        -PI..PI,
        -1e-9..1e-9f64,
        0.0..6.0f64,
        prop_oneof![Just(-1.0), Just(1.0)],
        prop_oneof![Just(-1.0), Just(1.0)],
    )
        .prop_map(|((a, r, h1), kind, dir, eps, k, s0, s1)| {
            let u = Vec2::new(dir.cos(), dir.sin());
            let n0 = a.direction().perp() * (s0 * r);
            let n1 = Vec2::new(h1.cos(), h1.sin()).perp() * (s1 * r);
            let offset = match kind {
                0 => Vec2::ZERO,
                1 => u * (eps.abs() * r),
                // Circle centres 4r (1 + eps) apart: the CCC limit (same-sense circles).
                2 => n0 + u * (4.0 * r * (1.0 + eps)) - n1,
                // Centres 2r (1 + eps) apart: the inner tangents' limit.
                3 => n0 + u * (2.0 * r * (1.0 + eps)) - n1,
                4 => u * (4.0 * r * (1.0 + eps)),
                _ => u * (k * r),
            };
            (a, Pose2::at(a.position + offset, h1), r)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2048))]

    /// The fast length is `dubins_paths`' minimum to 1e-9 (relative to the length plus r),
    /// except where `dubins_paths` misses a shorter path at a tangency limit: then ours must
    /// be shorter and fly to the goal.
    #[test]
    fn fast_length_matches_dubins_paths((a, b, r) in degenerate_query()) {
        let ours = DubinsPath::shortest_length_m(a, b, r).unwrap();
        let theirs = Oracle::shortest_from(posrot(a), posrot(b), r).unwrap().length();
        let tol = 1e-9 * (ours.max(theirs) + r);
        prop_assert!(ours <= theirs + tol, "{a:?} {b:?} r {r}: ours {ours} > theirs {theirs}");
        if ours < theirs - tol {
            let end = DubinsPath::shortest(a, b, r).unwrap().end_pose();
            prop_assert!(end.position.distance(b.position) <= 1e-6 * (r + ours));
            prop_assert!(heading_error(end.heading_rad, b.heading_rad) <= 1e-6);
        }
    }

    /// The fast length equals the full path's to 1e-12 relative, with the same word unless
    /// two words tie to rounding.
    #[test]
    fn fast_length_matches_the_built_path((a, b, r) in degenerate_query()) {
        let (word, fast) = DubinsPath::shortest_word_and_length(a, b, r).unwrap();
        let built = DubinsPath::shortest(a, b, r).unwrap();
        let tol = 1e-12 * fast.max(r);
        prop_assert!((fast - built.length_m()).abs() <= tol, "{fast} vs {}", built.length_m());
        if word != built.word() {
            let other = DubinsPath::with_word(a, b, r, word).unwrap().unwrap();
            prop_assert!((other.length_m() - built.length_m()).abs() <= tol);
        }
    }
}
