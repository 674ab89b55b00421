//! Property tests (proptest) of single paths.

use core::f64::consts::PI;

use proptest::prelude::*;
use sead_dubins::{DubinsPath, SegmentKind, Word};
use sead_geom::{Pose2, Primitive, Vec2};

use crate::heading_error;

fn pose() -> impl Strategy<Value = Pose2> {
    (-5000.0..5000.0f64, -5000.0..5000.0f64, -PI..PI).prop_map(|(x, y, h)| Pose2::new(x, y, h))
}

fn query() -> impl Strategy<Value = (Pose2, Pose2, f64)> {
    (pose(), pose(), 50.0..1500.0f64)
}

fn near_query() -> impl Strategy<Value = (Pose2, Pose2, f64)> {
    (
        pose(),
        -2000.0..2000.0f64,
        -2000.0..2000.0f64,
        -PI..PI,
        300.0..600.0f64,
    )
        .prop_map(|(a, dx, dy, h, r)| (a, Pose2::new(a.position.x + dx, a.position.y + dy, h), r))
}

fn any_query() -> impl Strategy<Value = (Pose2, Pose2, f64)> {
    prop_oneof![query(), near_query()]
}

fn rigid(p: Pose2, angle: f64, t: Vec2) -> Pose2 {
    Pose2::at(
        p.position.to_vec().rotate(angle).to_point() + t,
        p.heading_rad + angle,
    )
}

trait ToPoint {
    fn to_point(self) -> sead_geom::Point2;
}
impl ToPoint for Vec2 {
    fn to_point(self) -> sead_geom::Point2 {
        sead_geom::Point2::new(self.x, self.y)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn every_word_starts_at_start_and_ends_at_goal((a, b, r) in any_query()) {
        for p in DubinsPath::all_words(a, b, r).unwrap().into_iter().flatten() {
            let s0 = p.pose_at(0.0);
            prop_assert!(s0.position.distance(a.position) < 1e-6);
            prop_assert!(heading_error(s0.heading_rad, a.heading_rad) < 1e-6);
            let e = p.pose_at(p.length_m());
            prop_assert!(e.position.distance(b.position) < 1e-6, "{} ends {:?}, goal {:?}", p.word(), e, b);
            prop_assert!(heading_error(e.heading_rad, b.heading_rad) < 1e-6);
            prop_assert_eq!(e, p.end_pose());
        }
    }

    #[test]
    fn segment_lengths_add_up_and_are_non_negative((a, b, r) in any_query()) {
        for p in DubinsPath::all_words(a, b, r).unwrap().into_iter().flatten() {
            let [l0, l1, l2] = p.segment_lengths_m();
            prop_assert!(l0 >= 0.0 && l1 >= 0.0 && l2 >= 0.0);
            prop_assert!(l0 < 2.0 * PI * r && l2 < 2.0 * PI * r);
            prop_assert!((l0 + l1 + l2 - p.length_m()).abs() <= 1e-12 * p.length_m().max(1.0));
            let prim_sum: f64 = p.primitives().iter().map(Primitive::length_m).sum();
            prop_assert!((prim_sum - p.length_m()).abs() <= 1e-9 * p.length_m().max(1.0));
        }
    }

    #[test]
    fn dense_polyline_matches_length_within_chord_error((a, b, r) in any_query()) {
        let p = DubinsPath::shortest(a, b, r).unwrap();
        let step = r / 8.0;
        let samples = p.sample(step).unwrap();
        let poly: f64 = samples.windows(2).map(|w| w[0].position.distance(w[1].position)).sum();
        // A chord of arc length h on a curve of curvature <= 1/r is >= 2 r sin(h / 2r).
        let chord_error = p.length_m() * (1.0 - (2.0 * r / step) * (step / (2.0 * r)).sin());
        prop_assert!(poly <= p.length_m() * (1.0 + 1e-12) + 1e-9);
        prop_assert!(poly >= p.length_m() - chord_error - 1e-6, "poly {} len {} err {}", poly, p.length_m(), chord_error);
    }

    #[test]
    fn shortest_is_at_most_every_word((a, b, r) in any_query()) {
        let best = DubinsPath::shortest(a, b, r).unwrap();
        for p in DubinsPath::all_words(a, b, r).unwrap().into_iter().flatten() {
            prop_assert!(best.length_m() <= p.length_m());
        }
        let fast = DubinsPath::shortest_length_m(a, b, r).unwrap();
        prop_assert!((fast - best.length_m()).abs() <= 1e-12 * fast.max(r));
    }

    #[test]
    fn shortest_length_invariant_under_rigid_motion(
        (a, b, r) in any_query(), angle in -PI..PI, tx in -3e4..3e4f64, ty in -3e4..3e4f64
    ) {
        let t = Vec2::new(tx, ty);
        let l0 = DubinsPath::shortest_length_m(a, b, r).unwrap();
        let l1 = DubinsPath::shortest_length_m(rigid(a, angle, t), rigid(b, angle, t), r).unwrap();
        prop_assert!((l0 - l1).abs() <= 1e-9 * l0.max(r), "{} vs {}", l0, l1);
        for w in Word::ALL {
            let p0 = DubinsPath::with_word(a, b, r, w).unwrap().map(|p| p.length_m());
            let p1 = DubinsPath::with_word(rigid(a, angle, t), rigid(b, angle, t), r, w).unwrap().map(|p| p.length_m());
            if let (Some(x), Some(y)) = (p0, p1) {
                prop_assert!((x - y).abs() <= 1e-9 * x.max(r), "{}: {} vs {}", w, x, y);
            }
        }
    }

    #[test]
    fn length_is_at_least_euclidean_distance((a, b, r) in any_query()) {
        for p in DubinsPath::all_words(a, b, r).unwrap().into_iter().flatten() {
            prop_assert!(p.length_m() >= a.position.distance(b.position) * (1.0 - 1e-12) - 1e-9);
        }
    }

    #[test]
    fn curvature_never_exceeds_one_over_r((a, b, r) in any_query()) {
        let p = DubinsPath::shortest(a, b, r).unwrap();
        for prim in p.primitives() {
            if let Primitive::Arc(arc) = prim {
                prop_assert!((arc.radius_m - r).abs() <= 1e-12 * r);
            }
        }
        // Heading change between samples never exceeds distance flown / r.
        let step = r / 5.0;
        let samples = p.sample(step).unwrap();
        for w in samples.windows(2) {
            let dh = (w[1].heading_rad - w[0].heading_rad).abs();
            prop_assert!(dh <= step / r * (1.0 + 1e-9) + 1e-12, "turn {} over {}", dh, step);
        }
    }

    #[test]
    fn primitives_iter_gives_the_words_non_empty_pieces((a, b, r) in any_query()) {
        for p in DubinsPath::all_words(a, b, r).unwrap().into_iter().flatten() {
            let expected: Vec<(SegmentKind, f64)> = p
                .word()
                .segments()
                .into_iter()
                .zip(p.segment_lengths_m())
                .filter(|&(_, len)| len > 0.0)
                .collect();
            let iter = p.primitives_iter();
            prop_assert_eq!(iter.len(), expected.len());
            let got: Vec<Primitive> = iter.collect();
            prop_assert_eq!(got.len(), expected.len());
            for (prim, &(kind, len)) in got.iter().zip(&expected) {
                let got_kind = match prim {
                    Primitive::Arc(arc) if arc.sweep_rad > 0.0 => SegmentKind::Left,
                    Primitive::Arc(_) => SegmentKind::Right,
                    Primitive::Segment(_) => SegmentKind::Straight,
                };
                prop_assert_eq!(got_kind, kind);
                prop_assert!((prim.length_m() - len).abs() <= 1e-9 * len.max(1.0));
            }
            prop_assert_eq!(&got, &p.primitives());
            let mut pushed = vec![Primitive::Segment(sead_geom::Segment::new(a.position, b.position))];
            p.push_primitives(&mut pushed);
            prop_assert_eq!(&pushed[1..], &got[..]);
        }
    }

    #[test]
    fn primitives_chain_and_match_pose_at((a, b, r) in any_query()) {
        for p in DubinsPath::all_words(a, b, r).unwrap().into_iter().flatten() {
            let prims = p.primitives();
            let mut s = 0.0;
            let mut prev_end = a.position;
            for prim in &prims {
                prop_assert!(prim.start_point().distance(prev_end) < 1e-9);
                prop_assert!(prim.start_point().distance(p.pose_at(s).position) < 1e-9);
                let mid = prim.point_at(0.5 * prim.length_m());
                prop_assert!(mid.distance(p.pose_at(s + 0.5 * prim.length_m()).position) < 1e-6);
                s += prim.length_m();
                prev_end = prim.end_point();
                prop_assert!(prev_end.distance(p.pose_at(s).position) < 1e-6);
                if let Primitive::Arc(arc) = prim {
                    prop_assert!(arc.sweep_rad != 0.0);
                }
            }
            if !prims.is_empty() {
                prop_assert!(prev_end.distance(b.position) < 1e-6);
            }
        }
    }
}

#[test]
fn left_arcs_have_positive_sweep() {
    let a = Pose2::new(0.0, 0.0, 0.0);
    let b = Pose2::new(0.0, 10.0, PI);
    let p = DubinsPath::with_word(a, b, 5.0, Word::LSL)
        .unwrap()
        .unwrap();
    match p.primitives()[0] {
        Primitive::Arc(arc) => assert!(arc.sweep_rad > 0.0),
        Primitive::Segment(_) => panic!("expected an arc"),
    }
    let p = DubinsPath::with_word(a, Pose2::new(0.0, -10.0, PI), 5.0, Word::RSR)
        .unwrap()
        .unwrap();
    match p.primitives()[0] {
        Primitive::Arc(arc) => assert!(arc.sweep_rad < 0.0),
        Primitive::Segment(_) => panic!("expected an arc"),
    }
}
