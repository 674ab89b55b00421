//! Chains through waypoints: Paper Sec. 3.2, Fig. 6 example, and chain invariants.

use core::f64::consts::FRAC_PI_2;

use sead_dubins::{Bisector, DubinsChain, DubinsError, DubinsPath, HeadingRule, PointAtNext, Word};
use sead_geom::{Point2, Pose2};

use crate::heading_error;

/// Paper Sec. 3.2: (1, 1, pi/2) through (3, 1), (2, 5), (8, 7), (12, 14) to (15, 15, -pi/2),
/// r = 0.4 km; km -> m.
fn sec32() -> (Pose2, Vec<Point2>, Pose2, f64) {
    let km = 1000.0;
    (
        Pose2::new(1.0 * km, 1.0 * km, FRAC_PI_2),
        vec![
            Point2::new(3.0 * km, 1.0 * km),
            Point2::new(2.0 * km, 5.0 * km),
            Point2::new(8.0 * km, 7.0 * km),
            Point2::new(12.0 * km, 14.0 * km),
        ],
        Pose2::new(15.0 * km, 15.0 * km, -FRAC_PI_2),
        0.4 * km,
    )
}

#[test]
fn sec32_chain_reaches_every_waypoint_with_rule_headings() {
    let (start, wps, goal, r) = sec32();
    let chain = DubinsChain::through(start, &wps, goal, r, &PointAtNext).unwrap();
    assert_eq!(chain.legs().len(), 5);
    let headings = PointAtNext.headings(start, &wps, goal);
    for (i, leg) in chain.legs().iter().enumerate() {
        let end = leg.end_pose();
        let (target, heading) = if i < wps.len() {
            (wps[i], headings[i])
        } else {
            (goal.position, goal.heading_rad)
        };
        assert!(end.position.distance(target) < 1e-6, "leg {i}");
        assert!(heading_error(end.heading_rad, heading) < 1e-6, "leg {i}");
    }
    let sum: f64 = chain.legs().iter().map(DubinsPath::length_m).sum();
    assert!((chain.length_m() - sum).abs() < 1e-9);
}

#[test]
fn sec32_legs_match_dubins_paths_crate() {
    use dubins_paths::f64::{DubinsPath as Oracle, PosRot};
    let (start, wps, goal, r) = sec32();
    let chain = DubinsChain::through(start, &wps, goal, r, &PointAtNext).unwrap();
    for leg in chain.legs() {
        let a = leg.start();
        let b = leg.end_pose();
        let theirs = Oracle::shortest_from(
            PosRot::from_floats(a.position.x, a.position.y, a.heading_rad),
            PosRot::from_floats(b.position.x, b.position.y, b.heading_rad),
            r,
        )
        .unwrap();
        assert!((leg.length_m() - theirs.length()).abs() < 1e-6);
    }
}

#[test]
fn chain_pose_at_is_continuous_and_hits_waypoints() {
    let (start, wps, goal, r) = sec32();
    let chain = DubinsChain::through(start, &wps, goal, r, &PointAtNext).unwrap();
    let mut s = 0.0;
    for (i, leg) in chain.legs().iter().enumerate() {
        s += leg.length_m();
        let p = chain.pose_at(s);
        let target = wps.get(i).copied().unwrap_or(goal.position);
        assert!(p.position.distance(target) < 1e-6, "after leg {i}: {p:?}");
    }
    let step = 10.0;
    let mut prev = chain.pose_at(0.0);
    let mut t = step;
    while t <= chain.length_m() {
        let p = chain.pose_at(t);
        assert!(p.position.distance(prev.position) <= step * (1.0 + 1e-9));
        prev = p;
        t += step;
    }
    assert_eq!(chain.pose_at(-1.0).position, start.position);
    assert!(chain.pose_at(1e12).position.distance(goal.position) < 1e-6);
}

#[test]
fn chain_sample_and_primitives_cover_the_chain() {
    let (start, wps, goal, r) = sec32();
    let chain = DubinsChain::through(start, &wps, goal, r, &PointAtNext).unwrap();
    let samples = chain.sample(50.0).unwrap();
    assert_eq!(samples.first().unwrap().position, start.position);
    assert!(samples.last().unwrap().position.distance(goal.position) < 1e-6);
    let poly: f64 = samples
        .windows(2)
        .map(|w| w[0].position.distance(w[1].position))
        .sum();
    assert!(poly <= chain.length_m() + 1e-6);
    assert!(poly > chain.length_m() * (1.0 - 1e-3));
    let prims = chain.primitives();
    let total: f64 = prims.iter().map(sead_geom::Primitive::length_m).sum();
    assert!((total - chain.length_m()).abs() < 1e-6);
    for w in prims.windows(2) {
        assert!(w[0].end_point().distance(w[1].start_point()) < 1e-6);
    }
}

#[test]
fn bisector_rule_gives_a_valid_chain_no_longer_here() {
    let (start, wps, goal, r) = sec32();
    let paper = DubinsChain::through(start, &wps, goal, r, &PointAtNext).unwrap();
    let bis = DubinsChain::through(start, &wps, goal, r, &Bisector).unwrap();
    assert!(bis.end_pose().position.distance(goal.position) < 1e-6);
    assert!(
        bis.length_m() <= paper.length_m(),
        "{} vs {}",
        bis.length_m(),
        paper.length_m()
    );
}

#[test]
fn chain_without_waypoints_is_one_shortest_leg() {
    let a = Pose2::new(0.0, 0.0, 0.0);
    let b = Pose2::new(500.0, 300.0, 1.0);
    let chain = DubinsChain::through(a, &[], b, 100.0, &PointAtNext).unwrap();
    assert_eq!(chain.legs(), &[DubinsPath::shortest(a, b, 100.0).unwrap()]);
}

/// A faulty rule, to check the chain's validation.
struct Broken(Vec<f64>);
impl HeadingRule for Broken {
    fn headings(&self, _: Pose2, _: &[Point2], _: Pose2) -> Vec<f64> {
        self.0.clone()
    }
}

#[test]
fn chain_errors_are_typed() {
    let (start, wps, goal, r) = sec32();
    assert_eq!(
        DubinsChain::through(start, &wps, goal, r, &Broken(vec![0.0])),
        Err(DubinsError::HeadingCount {
            expected: 4,
            got: 1
        })
    );
    assert!(matches!(
        DubinsChain::through(start, &wps, goal, r, &Broken(vec![0.0, f64::NAN, 0.0, 0.0])),
        Err(DubinsError::NotFiniteHeading { index: 1, .. })
    ));
    let mut bad = wps.clone();
    bad[2] = Point2::new(f64::INFINITY, 0.0);
    assert_eq!(
        DubinsChain::through(start, &bad, goal, r, &PointAtNext),
        Err(DubinsError::NotFiniteWaypoint { index: 2 })
    );
    assert!(matches!(
        DubinsChain::through(start, &wps, goal, 0.0, &PointAtNext),
        Err(DubinsError::BadRadius { .. })
    ));
    assert!(DubinsChain::through_poses(&[start], r).is_err());
}

#[test]
fn repeated_waypoint_gives_zero_length_leg() {
    let a = Pose2::new(0.0, 0.0, 0.0);
    let w = Point2::new(1000.0, 0.0);
    let chain = DubinsChain::through(
        a,
        &[w, w],
        Pose2::new(2000.0, 0.0, 0.0),
        100.0,
        &PointAtNext,
    )
    .unwrap();
    assert_eq!(chain.legs()[1].length_m(), 0.0);
    assert!((chain.length_m() - 2000.0).abs() < 1e-9);
    assert_eq!(
        chain
            .legs()
            .iter()
            .map(DubinsPath::word)
            .filter(|w| *w == Word::LSL)
            .count(),
        3
    );
}

/// Sec. 3.2 chain, per leg (word, km) and total km, from this crate (the paper prints no
/// numbers for it; every leg is cross-checked against `dubins_paths` above).
const SEC32_LEGS_KM: [(Word, f64); 5] = [
    (Word::RSL, 2.908593),
    (Word::LSR, 4.340292),
    (Word::RSL, 6.350655),
    (Word::LSR, 8.088166),
    (Word::LSR, 3.590096),
];
const SEC32_TOTAL_KM: f64 = 25.277802;

#[test]
fn sec32_chain_words_and_lengths_are_pinned() {
    let (start, wps, goal) = sead_dubins::paper::sec32_chain();
    assert_eq!(sec32().0, start);
    let chain = DubinsChain::through(
        start,
        &wps,
        goal,
        sead_dubins::paper::RADIUS_M,
        &PointAtNext,
    )
    .unwrap();
    for (leg, (word, km)) in chain.legs().iter().zip(SEC32_LEGS_KM) {
        assert_eq!(leg.word(), word);
        assert!(
            (leg.length_m() / 1000.0 - km).abs() < 1e-6,
            "{word}: {}",
            leg.length_m()
        );
    }
    assert!((chain.length_m() / 1000.0 - SEC32_TOTAL_KM).abs() < 1e-6);
}
