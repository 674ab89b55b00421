//! Degenerate input and the edge cases of other libraries' bug reports.

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use sead_dubins::{DubinsError, DubinsPath, Word};
use sead_geom::{Point2, Pose2, Primitive};

use crate::heading_error;

#[test]
fn u_turn_r3_shortest_is_lrl_not_rlr() {
    // (0, 0, pi/2) -> (4, 0, -pi/2), r = 3: a known wrong answer is RLR.
    let a = Pose2::new(0.0, 0.0, FRAC_PI_2);
    let b = Pose2::new(4.0, 0.0, -FRAC_PI_2);
    let best = DubinsPath::shortest(a, b, 3.0).unwrap();
    assert_eq!(best.word(), Word::LRL);
    let rlr = DubinsPath::with_word(a, b, 3.0, Word::RLR)
        .unwrap()
        .unwrap();
    assert!(best.length_m() < rlr.length_m());
    assert!(best.end_pose().position.distance(b.position) < 1e-9);
}

#[test]
fn u_turn_r1_is_lrl_with_long_middle_arc() {
    // OMPL issue 123: (0, 0, pi/2) -> (1, 0, -pi/2), r = 1 must be LRL.
    let a = Pose2::new(0.0, 0.0, FRAC_PI_2);
    let b = Pose2::new(1.0, 0.0, -FRAC_PI_2);
    let best = DubinsPath::shortest(a, b, 1.0).unwrap();
    assert_eq!(best.word(), Word::LRL);
    let [_, middle, _] = best.segment_lengths_m();
    assert!(middle >= PI, "middle arc {middle} must be at least pi r");
    let end = best.end_pose();
    assert!(end.position.distance(b.position) < 1e-9);
    assert!(heading_error(end.heading_rad, b.heading_rad) < 1e-9);
    // Every other word is at least as long.
    for p in DubinsPath::all_words(a, b, 1.0)
        .unwrap()
        .into_iter()
        .flatten()
    {
        assert!(p.length_m() >= best.length_m());
    }
}

#[test]
fn goal_on_turning_circle_is_one_arc() {
    // pydubins PR 11: a goal on the start's turning circle, heading along it.
    let r = 1.0;
    let a = Pose2::new(0.0, 0.0, 0.0);
    for (goal, turn) in [
        (Pose2::new(1.0, 1.0, FRAC_PI_2), FRAC_PI_2),
        (Pose2::new(0.0, 2.0, PI), PI),
        (Pose2::new(1.0, -1.0, -FRAC_PI_2), FRAC_PI_2),
    ] {
        let best = DubinsPath::shortest(a, goal, r).unwrap();
        assert!(
            (best.length_m() - turn * r).abs() < 1e-9,
            "{goal:?}: {}",
            best.length_m()
        );
        let prims = best.primitives();
        assert_eq!(prims.len(), 1, "{prims:?}");
        assert!(matches!(prims[0], Primitive::Arc(_)));
        assert!(best.end_pose().position.distance(goal.position) < 1e-9);
    }
    // Three quarters round the left circle: LSL is exactly that arc, no extra loop.
    let goal = Pose2::new(-1.0, 1.0, -FRAC_PI_2);
    let lsl = DubinsPath::with_word(a, goal, r, Word::LSL)
        .unwrap()
        .unwrap();
    assert!((lsl.length_m() - 1.5 * PI).abs() < 1e-9);
    assert!(DubinsPath::shortest(a, goal, r).unwrap().length_m() <= lsl.length_m());
}

#[test]
fn goal_on_circle_with_other_heading_reaches_goal() {
    let a = Pose2::new(0.0, 0.0, 0.0);
    let goal = Pose2::new(1.0, 1.0, 0.3);
    for p in DubinsPath::all_words(a, goal, 1.0)
        .unwrap()
        .into_iter()
        .flatten()
    {
        let end = p.end_pose();
        assert!(end.position.distance(goal.position) < 1e-9, "{}", p.word());
        assert!(heading_error(end.heading_rad, goal.heading_rad) < 1e-9);
    }
}

#[test]
fn dx_of_1e_12_gives_no_spurious_loop() {
    let a = Pose2::new(0.0, 0.0, 0.0);
    let b = Pose2::new(1e-12, 0.0, 0.0);
    let p = DubinsPath::shortest(a, b, 1.0).unwrap();
    assert!(p.length_m() < 1e-11, "{}", p.length_m());
    // Along many headings and positions, a goal 1e-12 m straight ahead.
    for k in 0..64 {
        let th = f64::from(k) * TAU / 64.0 + 0.01;
        let a = Pose2::new(1234.5, -987.25, th);
        let b = Pose2::at(a.position + a.direction() * 1e-12, th);
        for r in [0.3, 1.0, 400.0] {
            let len = DubinsPath::shortest_length_m(a, b, r).unwrap();
            assert!(len < 1e-9, "th {th} r {r}: {len}");
        }
    }
    // Pure dx with a vertical heading: the start's x changes by 1e-12 only.
    let a = Pose2::new(0.0, 0.0, FRAC_PI_2);
    let b = Pose2::new(1e-12, 100.0, FRAC_PI_2);
    let len = DubinsPath::shortest_length_m(a, b, 10.0).unwrap();
    assert!((len - 100.0).abs() < 1e-9, "{len}");
}

#[test]
fn coincident_start_and_goal_is_zero_length_path() {
    let a = Pose2::new(5.0, -3.0, 1.0);
    let p = DubinsPath::shortest(a, a, 2.0).unwrap();
    assert_eq!(p.length_m(), 0.0);
    assert!(p.primitives().is_empty());
    assert_eq!(p.sample(1.0).unwrap().len(), 1);
    assert_eq!(p.pose_at(3.0).position, a.position);
    // Same heading modulo 2 pi.
    let b = Pose2::new(5.0, -3.0, 1.0 + TAU);
    assert_eq!(DubinsPath::shortest_length_m(a, b, 2.0).unwrap(), 0.0);
}

#[test]
fn coincident_positions_other_heading_turn_on_the_spot_circle() {
    let a = Pose2::new(0.0, 0.0, 0.0);
    let b = Pose2::new(0.0, 0.0, PI);
    let p = DubinsPath::shortest(a, b, 1.0).unwrap();
    assert!(p.end_pose().position.distance(b.position) < 1e-9);
    assert!(heading_error(p.end_pose().heading_rad, PI) < 1e-9);
    assert!(p.length_m() > PI);
}

#[test]
fn bad_radius_is_a_typed_error() {
    let a = Pose2::new(0.0, 0.0, 0.0);
    let b = Pose2::new(1.0, 0.0, 0.0);
    for r in [0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let err = DubinsPath::shortest(a, b, r).unwrap_err();
        assert!(matches!(err, DubinsError::BadRadius { .. }), "{r}: {err}");
        assert!(DubinsPath::with_word(a, b, r, Word::LSL).is_err());
        assert!(DubinsPath::shortest_length_m(a, b, r).is_err());
    }
    assert_eq!(
        DubinsPath::shortest(a, b, -2.0).unwrap_err().to_string(),
        "turn radius must be positive and finite, got -2 m"
    );
}

#[test]
fn non_finite_poses_are_typed_errors() {
    let ok = Pose2::new(0.0, 0.0, 0.0);
    for bad in [
        Pose2::new(f64::NAN, 0.0, 0.0),
        Pose2::new(0.0, f64::INFINITY, 0.0),
        Pose2::new(0.0, 0.0, f64::NAN),
    ] {
        assert_eq!(
            DubinsPath::shortest(bad, ok, 1.0),
            Err(DubinsError::NotFinite { what: "start" })
        );
        assert_eq!(
            DubinsPath::with_word(ok, bad, 1.0, Word::RLR),
            Err(DubinsError::NotFinite { what: "goal" })
        );
    }
}

#[test]
fn overflowing_distances_are_out_of_range() {
    let a = Pose2::new(-1e300, 0.0, 0.0);
    let b = Pose2::new(1e300, 0.0, 0.0);
    assert!(matches!(
        DubinsPath::shortest(a, b, 1.0),
        Err(DubinsError::OutOfRange { .. })
    ));
}

#[test]
fn word_without_path_is_none_not_error() {
    // Goal far away: no CCC word.
    let a = Pose2::new(0.0, 0.0, 0.0);
    let b = Pose2::new(100.0, 0.0, 0.0);
    assert_eq!(DubinsPath::with_word(a, b, 1.0, Word::LRL), Ok(None));
    assert_eq!(DubinsPath::with_word(a, b, 1.0, Word::RLR), Ok(None));
    assert_eq!(DubinsPath::shortest_among(a, b, 1.0, &Word::CCC), Ok(None));
    assert_eq!(DubinsPath::shortest_among(a, b, 1.0, &[]), Ok(None));
    let csc = DubinsPath::shortest_among(a, b, 1.0, &Word::CSC)
        .unwrap()
        .unwrap();
    assert_eq!(csc.word(), Word::LSL);
}

#[test]
fn inner_tangent_at_touching_circles_exists() {
    // LSR with circles exactly 2 r apart: the straight has length 0.
    let a = Pose2::new(0.0, 0.0, 0.0);
    // Start left circle centre (0, 1); the goal (2, 2) heading 0 has its right circle
    // centred at (2, 1); the circles touch at (1, 1).
    let b = Pose2::new(2.0, 2.0, 0.0);
    let p = DubinsPath::with_word(a, b, 1.0, Word::LSR)
        .unwrap()
        .unwrap();
    assert!(p.segment_lengths_m()[1] < 1e-6);
    assert!(p.end_pose().position.distance(b.position) < 1e-6);
    assert!((p.length_m() - PI).abs() < 1e-6);
}

#[test]
fn from_segments_rejects_bad_parts() {
    let a = Pose2::new(0.0, 0.0, 0.0);
    assert!(DubinsPath::from_segments(a, 1.0, Word::LSL, [1.0, -1.0, 0.0]).is_err());
    assert!(DubinsPath::from_segments(a, 0.0, Word::LSL, [1.0, 1.0, 0.0]).is_err());
    let p = DubinsPath::from_segments(a, 1.0, Word::LSL, [FRAC_PI_2, 1.0, 0.0]).unwrap();
    assert!(p.end_pose().position.distance(Point2::new(1.0, 2.0)) < 1e-12);
}
