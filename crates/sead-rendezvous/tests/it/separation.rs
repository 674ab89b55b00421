//! Separation: the certified closest approach against dense brute-force sampling, and the
//! conflict resolution's invariants (arrival kept, speeds in range, pairs separated); the
//! exact threat clearance of a path against dense sampling.

use proptest::prelude::*;
use sead_dubins::Airframe;
use sead_geom::{Arc, Point2, Pose2, Primitive, Segment};
use sead_geom::{ThreatField, ThreatSpec};
use sead_rendezvous::{
    ArrivalMode, CLOSEST_APPROACH_TOLERANCE_M, FlightPath, HoldingSpace, Leg, Maneuver, PathChange,
    SeparationParams, SpeedProfile, TimedFlight, closest_approach, coordinate, pair_approaches,
    path_clearance, rng_from_seed, separate, separate_with_holding,
};

/// A random G1 path of segments and arcs from a random pose.
fn path() -> impl Strategy<Value = FlightPath> {
    (
        (-2000.0..2000.0f64, -2000.0..2000.0f64, -3.2..3.2f64),
        prop::collection::vec(
            (
                any::<bool>(),
                50.0..1500.0f64,
                100.0..900.0f64,
                any::<bool>(),
            ),
            1..5,
        ),
    )
        .prop_map(|((x, y, h), pieces)| {
            let mut pose = Pose2::new(x, y, h);
            let mut prims = Vec::new();
            for (is_arc, len, radius, left) in pieces {
                let p: Primitive = if is_arc {
                    Arc::from_pose(pose, radius, left, len).into()
                } else {
                    Segment::new(pose.position, pose.position + pose.direction() * len).into()
                };
                pose = p.pose_at(p.length_m());
                prims.push(p);
            }
            FlightPath::new(prims).unwrap()
        })
}

/// A one- or two-speed profile over `length_m`.
fn profile(length_m: f64, split: f64, v1: f64, v2: f64) -> SpeedProfile {
    SpeedProfile::two_speeds(length_m, split * length_m, v1, v2)
}

/// The smallest sampled distance while both fly, every `step_s` seconds.
fn sampled_min_m(a: &TimedFlight<'_>, b: &TimedFlight<'_>, step_s: f64) -> Option<f64> {
    let lo = a.start_s.max(b.start_s);
    let hi = a.arrival_s().min(b.arrival_s());
    if hi < lo {
        return None;
    }
    let n = ((hi - lo) / step_s).ceil() as usize;
    (0..=n)
        .map(|k| (lo + k as f64 * step_s).min(hi))
        .map(|t| a.position_at(t).distance(b.position_at(t)))
        .reduce(f64::min)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// The certified bound never exceeds any sampled distance, and the distance found is
    /// attained and within the sampling error of the sampled minimum.
    /// The exact smallest clearance is never above any dense sample's clearance and within
    /// half the sample spacing of the smallest (clearance is 1-Lipschitz along the path), and
    /// the point given is on the path and attains it within the tolerance.
    #[test]
    fn path_clearance_brackets_dense_sampling(
        p in path(),
        threats in prop::collection::vec(
            (0u8..3, -2500.0..2500.0f64, -2500.0..2500.0f64, 50.0..900.0f64, 1.1..3.0f64, -3.2..3.2f64),
            1..4,
        ),
    ) {
        let specs: Vec<ThreatSpec> = threats
            .iter()
            .map(|&(kind, x, y, size, ratio, az)| match kind {
                0 => ThreatSpec::Circle { center_m: [x, y], radius_m: size },
                1 => ThreatSpec::Triangle { center_m: [x, y], side_m: 2.0 * size, azimuth_rad: az },
                _ => ThreatSpec::Ellipse { center_m: [x, y], semi_minor_m: size, axis_ratio: ratio, azimuth_rad: az },
            })
            .collect();
        let field = ThreatField::from_specs(&specs, 0.0).unwrap();
        let c = path_clearance(&p, &field).unwrap();
        let step_m = 0.25;
        let n = (p.length_m() / step_m).ceil() as usize;
        let sampled = (0..=n)
            .map(|k| (k as f64 * step_m).min(p.length_m()))
            .map(|s| field.clearance_m(p.pose_at(s).position))
            .fold(f64::INFINITY, f64::min);
        prop_assert!(c.clearance_m <= sampled + 1e-6, "{c:?} vs {sampled}");
        prop_assert!(c.clearance_m >= sampled - step_m / 2.0 - 1e-6, "{c:?} vs {sampled}");
        prop_assert!(c.point.distance(p.pose_at(c.at_m).position) < 1e-6);
        prop_assert!((field.clearance_m(c.point) - c.point_clearance_m).abs() < 1e-9);
        prop_assert!(c.point_clearance_m <= c.clearance_m + 2e-3, "{c:?}");
    }

    #[test]
    fn closest_approach_brackets_dense_sampling(
        pa in path(), pb in path(),
        (sa, va1, va2) in (0.1..0.9f64, 20.0..80.0f64, 20.0..80.0f64),
        (sb, vb1, vb2) in (0.1..0.9f64, 20.0..80.0f64, 20.0..80.0f64),
        start_b in 0.0..30.0f64,
    ) {
        let (qa, qb) = (profile(pa.length_m(), sa, va1, va2), profile(pb.length_m(), sb, vb1, vb2));
        let fa = TimedFlight { path: &pa, profile: &qa, start_s: 0.0 };
        let fb = TimedFlight { path: &pb, profile: &qb, start_s: start_b };
        let step_s = 0.01;
        let sampled = sampled_min_m(&fa, &fb, step_s);
        let exact = closest_approach(&fa, &fb);
        prop_assert_eq!(sampled.is_some(), exact.is_some());
        if let (Some(sampled), Some(c)) = (sampled, exact) {
            // Relative speed is at most 160 m/s: the sampled minimum is within 160 * step / 2
            // of the true one.
            let sampling_m = 160.0 * step_s / 2.0;
            prop_assert!(c.lower_bound_m <= sampled + 1e-9, "{c:?} vs {sampled}");
            // The distance found is within the tolerance of the true minimum, which no
            // sample can undercut.
            prop_assert!(
                c.distance_m <= sampled + CLOSEST_APPROACH_TOLERANCE_M + 1e-9,
                "{c:?} vs {sampled}"
            );
            prop_assert!(c.distance_m - c.lower_bound_m <= CLOSEST_APPROACH_TOLERANCE_M + 1e-9);
            prop_assert!(c.distance_m >= sampled - sampling_m - 1e-9, "{c:?} vs {sampled}");
            let d = fa.position_at(c.time_s).distance(fb.position_at(c.time_s));
            prop_assert!((d - c.distance_m).abs() < 1e-6, "{d} vs {c:?}");
            prop_assert!(c.a_at.distance(fa.position_at(c.time_s)) < 1e-6);
        }
    }

    /// After `separate`, every arrival is kept within 1e-6 s, every speed lies in its range,
    /// and every pair either keeps the separation or is reported unresolved.
    #[test]
    fn separation_keeps_arrivals_and_reports_every_conflict(
        seed in 0u64..1000,
        ys in prop::collection::vec(-600.0..600.0f64, 2..4),
        vmin in 40.0..60.0f64,
    ) {
        let airframe = Airframe::new(vmin, vmin + 25.0, 0.1).unwrap();
        // Straight legs of equal length crossing near the origin at about the same time.
        let legs: Vec<Leg> = ys
            .iter()
            .enumerate()
            .map(|(i, &y)| {
                let h = 0.7 * i as f64;
                let d = Pose2::new(0.0, 0.0, h).direction();
                let from = Point2::new(0.0, y) - d * 5000.0;
                let seg = Segment::new(from, from + d * 10_000.0);
                Leg::new(format!("U{}", i + 1), vec![seg.into()], airframe).unwrap()
            })
            .collect();
        let mut rng = rng_from_seed(seed);
        let field = ThreatField::new(vec![]);
        let mut schedule = coordinate(&legs, &ArrivalMode::Simultaneous, &field, &mut rng).unwrap();
        let airframes = vec![airframe; legs.len()];
        let out = separate(&mut schedule, &airframes, &SeparationParams::new(100.0)).unwrap();
        for u in &schedule.uavs {
            prop_assert!((u.arrival_s - u.target_arrival_s).abs() < 1e-6);
            prop_assert!(u.profile.within(&airframe));
            prop_assert!((u.profile.length_m() - u.path.length_m()).abs() < 1e-6);
        }
        let after = pair_approaches(&schedule);
        for (a, b, c) in after {
            let c = c.unwrap();
            let flagged = out.unresolved.iter().any(|x| (x.a, x.b) == (a, b));
            prop_assert_eq!(c.lower_bound_m < 100.0, flagged, "{} {} {:?}", a, b, c);
        }
    }
}

#[test]
fn crossing_at_the_same_time_is_resolved_by_a_speed_change() {
    let airframe = Airframe::new(50.0, 70.0, 0.1).unwrap();
    let fixed = Airframe::new(60.0, 60.0, 0.1).unwrap();
    let a = Segment::new(Point2::new(0.0, 0.0), Point2::new(6000.0, 6000.0));
    let b = Segment::new(Point2::new(6000.0, 0.0), Point2::new(0.0, 6000.0));
    let legs = vec![
        Leg::new("A", vec![a.into()], airframe).unwrap(),
        Leg::new("B", vec![b.into()], fixed).unwrap(),
    ];
    let mut rng = rng_from_seed(1);
    let field = ThreatField::new(vec![]);
    let mut schedule = coordinate(&legs, &ArrivalMode::Simultaneous, &field, &mut rng).unwrap();
    let before = pair_approaches(&schedule)[0].2.unwrap();
    assert!(before.distance_m < 1e-6, "{before:?}");
    let out = separate(
        &mut schedule,
        &[airframe, fixed],
        &SeparationParams::new(100.0),
    )
    .unwrap();
    assert!(out.unresolved.is_empty(), "{out:?}");
    assert_eq!(out.resolutions.len(), 1);
    // B flies one speed: only A can change.
    assert_eq!(out.resolutions[0].changed, 0);
    assert!(out.resolutions[0].after_m >= 100.0);
    assert_eq!(schedule.uavs[0].profile.sections().len(), 2);
    assert!((schedule.uavs[0].arrival_s - schedule.uavs[0].target_arrival_s).abs() < 1e-6);
}

#[test]
fn fixed_speeds_cannot_be_separated() {
    let fixed = Airframe::new(60.0, 60.0, 0.1).unwrap();
    let a = Segment::new(Point2::new(0.0, 0.0), Point2::new(6000.0, 6000.0));
    let b = Segment::new(Point2::new(6000.0, 0.0), Point2::new(0.0, 6000.0));
    let legs = vec![
        Leg::new("A", vec![a.into()], fixed).unwrap(),
        Leg::new("B", vec![b.into()], fixed).unwrap(),
    ];
    let mut rng = rng_from_seed(1);
    let field = ThreatField::new(vec![]);
    let mut schedule = coordinate(&legs, &ArrivalMode::Simultaneous, &field, &mut rng).unwrap();
    let out = separate(
        &mut schedule,
        &[fixed, fixed],
        &SeparationParams::new(100.0),
    )
    .unwrap();
    assert!(out.resolutions.is_empty());
    assert_eq!(out.unresolved.len(), 1);
    let c = &out.unresolved[0];
    assert!((c.shortfall_m() - 100.0).abs() < 1e-2, "{c:?}");
    assert!((c.approach.time_s - 6000.0 * 2f64.sqrt() / 2.0 / 60.0).abs() < 1e-6);
}

/// Head-on in one corridor (40 m apart): no speed profile separates them (they meet
/// somewhere in the corridor whatever the speeds), a holding loop on A's path does, with
/// every arrival kept; checked against dense sampling.
#[test]
fn a_head_on_pair_is_separated_by_a_holding_loop() {
    let quick = Airframe::new(40.0, 80.0, 0.5).unwrap();
    let fixed = Airframe::new(60.0, 60.0, 0.5).unwrap();
    let a = Segment::new(Point2::new(0.0, 0.0), Point2::new(10_000.0, 0.0));
    let b = Segment::new(Point2::new(10_000.0, 40.0), Point2::new(0.0, 40.0));
    let legs = vec![
        Leg::new("A", vec![a.into()], quick).unwrap(),
        Leg::new("B", vec![b.into()], fixed).unwrap(),
    ];
    let field = ThreatField::new(vec![]);
    let airframes = [quick, fixed];
    let params = SeparationParams::new(100.0);
    let plan = || {
        coordinate(
            &legs,
            &ArrivalMode::Simultaneous,
            &field,
            &mut rng_from_seed(1),
        )
    };
    let mut speeds_only = plan().unwrap();
    let out = separate(&mut speeds_only, &airframes, &params).unwrap();
    assert_eq!(out.unresolved.len(), 1, "{out:?}");
    let mut schedule = plan().unwrap();
    let holding: Vec<HoldingSpace<'_>> = legs
        .iter()
        .map(|l| HoldingSpace {
            original: l.path(),
            field: &field,
            area: None,
        })
        .collect();
    let out = separate_with_holding(&mut schedule, &airframes, &holding, &params).unwrap();
    assert!(out.unresolved.is_empty(), "{out:?}");
    assert_eq!(out.resolutions.len(), 1);
    let r = &out.resolutions[0];
    assert_eq!(r.changed, 0);
    let PathChange::Loops { radius_m, .. } = r.path_change else {
        panic!("{r:?}");
    };
    assert!(radius_m >= quick.r_max_m());
    let u = &schedule.uavs[0];
    assert!(matches!(u.maneuver, Maneuver::Circling { loops: 1, .. }));
    assert!((u.arrival_s - u.target_arrival_s).abs() < 1e-6);
    assert!(u.profile.within(&quick));
    assert!((u.profile.length_m() - u.path.length_m()).abs() < 1e-6);
    let sampled = sampled_min_m(
        &schedule.uavs[0].timed_flight(),
        &schedule.uavs[1].timed_flight(),
        0.01,
    )
    .unwrap();
    assert!(sampled >= 100.0, "{sampled}");
}

/// A per-pair separation applies to that pair only.
#[test]
fn a_pair_separation_overrides_the_default() {
    let mut params = SeparationParams::new(100.0);
    params.pair_separation_m.insert((0, 2), 30.0);
    assert_eq!(params.required_m(2, 0), 30.0);
    assert_eq!(params.required_m(0, 1), 100.0);
    params.pair_separation_m.insert((1, 1), 30.0);
    let mut schedule = sead_rendezvous::Schedule {
        reference_s: 0.0,
        uavs: Vec::new(),
    };
    assert!(separate(&mut schedule, &[], &params).is_err());
}
