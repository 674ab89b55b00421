//! Property tests: arrival, speed range, loop and detour lengths, exposure, turn radius.

use core::f64::consts::TAU;

use proptest::prelude::*;
use sead_dubins::Airframe;
use sead_geom::{Pose2, Primitive, ThreatField, ThreatSpec};
use sead_rendezvous::{
    ArrivalMode, DetourParams, Leg, Maneuver, RendezvousError, RendezvousParams, Schedule,
    arrive_at, coordinate, fixed_length_dubins, paper, rng_from_seed,
};

/// (length, airframe) of a random UAV.
///
/// Paths are at least 6 r_max long: on a path short compared with its turn radius a Dubins
/// detour of a given length may not exist (the length added by B1 -> B -> B2 jumps from
/// tens of metres to about 2 pi r), and `NoDetour` is then the right answer.
fn uav() -> impl Strategy<Value = (f64, Airframe)> {
    (
        3_000.0..30_000.0f64,
        30.0..60.0f64,
        5.0..40.0f64,
        0.05..0.2f64,
    )
        .prop_map(|(len, vmin, dv, omega)| {
            let airframe = Airframe::new(vmin, vmin + dv, omega).unwrap();
            (len.max(6.0 * airframe.r_max_m()), airframe)
        })
}

fn legs_of(uavs: &[(f64, Airframe)]) -> Vec<Leg> {
    uavs.iter()
        .enumerate()
        .map(|(i, &(len, airframe))| {
            let prims = paper::synthetic_path(len, airframe.r_max_m(), 8_000.0 * i as f64).unwrap();
            Leg::new(format!("U{}", i + 1), prims, airframe).unwrap()
        })
        .collect()
}

/// Every invariant a schedule must satisfy, for legs `legs` and field `field`.
fn check_schedule(legs: &[Leg], s: &Schedule, field: &ThreatField) -> Result<(), TestCaseError> {
    for (leg, u) in legs.iter().zip(&s.uavs) {
        let v = u.speed_mps;
        // Arrival within 1e-6 s of the target.
        prop_assert!(
            (u.arrival_s - u.target_arrival_s).abs() < 1e-6,
            "{} {} {}",
            u.uav_id,
            u.arrival_s,
            u.target_arrival_s
        );
        prop_assert!((u.path.length_m() / v - u.target_arrival_s).abs() < 1e-6);
        // Speed inside the range.
        prop_assert!(leg.airframe().allows_speed(v), "{} {v}", u.uav_id);
        // Turn radius never below v / omega at the speed flown.
        let need = leg.airframe().radius_at(v);
        prop_assert!(
            u.path.min_arc_radius_m() >= need * (1.0 - 1e-9),
            "{} {} < {need}",
            u.uav_id,
            u.path.min_arc_radius_m()
        );
        let extra = u.target_arrival_s * leg.airframe().min_speed_mps() - leg.length_m();
        match u.maneuver {
            Maneuver::SpeedControl { .. } => {
                prop_assert!((u.added_length_m()).abs() < 1e-9);
            }
            Maneuver::Circling {
                loops, radius_m, ..
            } => {
                // Each loop adds exactly 2 pi r.
                prop_assert!((u.added_length_m() - TAU * radius_m * f64::from(loops)).abs() < 1e-6);
                prop_assert!(TAU * radius_m * f64::from(loops) >= extra - 1e-6);
            }
            Maneuver::Detour { extra_length_m, .. } => {
                // A detour adds dD within 1e-6 km (we guarantee 1e-6 m).
                prop_assert!(
                    (u.added_length_m() - extra).abs() < 1e-6,
                    "{} {}",
                    u.added_length_m(),
                    extra
                );
                prop_assert!((extra_length_m - extra).abs() < 1e-6);
            }
        }
        // Maneuvered paths keep zero exposure.
        prop_assert_eq!(u.path.exposure_m(field), 0.0);
        // The path still ends where the leg ends.
        prop_assert!(
            u.path
                .end_pose()
                .position
                .distance(leg.path().end_pose().position)
                < 1e-6
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn schedules_arrive_on_time_in_range_and_flyable(
        uavs in prop::collection::vec(uav(), 1..5),
        pacer_m in 10_000.0..60_000.0f64,
        seed in any::<u64>(),
    ) {
        // A long, fast pacer UAV first sets a late ETA, so the others need loops or detours.
        let mut all = vec![(pacer_m, Airframe::new(60.0, 80.0, 0.1).unwrap())];
        all.extend(uavs);
        let legs = legs_of(&all);
        let field = ThreatField::new(vec![]);
        let s = coordinate(&legs, &ArrivalMode::Simultaneous, &field, &mut rng_from_seed(seed)).unwrap();
        let eta = legs.iter().map(Leg::min_time_s).fold(0.0, f64::max);
        prop_assert!((s.reference_s - eta).abs() < 1e-9);
        check_schedule(&legs, &s, &field)?;
    }

    #[test]
    fn every_uav_in_path_control_still_arrives_exactly(uav in uav(), late_s in 1.0..400.0f64, seed in any::<u64>()) {
        // Arrival later than T_max: a loop or a detour is required.
        let legs = legs_of(&[uav]);
        let t = legs[0].max_time_s() + late_s;
        let field = ThreatField::new(vec![]);
        let u = arrive_at(&legs[0], t, &field, &RendezvousParams::default(), &mut rng_from_seed(seed)).unwrap();
        let path_control = !matches!(u.maneuver, Maneuver::SpeedControl { .. });
        prop_assert!(path_control, "{}", u.maneuver.name());
        let s = Schedule { reference_s: t, uavs: vec![u] };
        check_schedule(&legs, &s, &field)?;
    }

    #[test]
    fn maneuvers_avoid_threats_near_the_path(
        uavs in prop::collection::vec(uav(), 2..4),
        discs in prop::collection::vec((0.0..1.0f64, 500.0..3_000.0f64, 300.0..1_500.0f64, any::<bool>()), 1..6),
        seed in any::<u64>(),
    ) {
        let legs = legs_of(&uavs);
        // Discs beside the paths: at a fraction of a leg, offset sideways, clear of the leg.
        let mut specs = Vec::new();
        for (i, &(frac, off, r, up)) in discs.iter().enumerate() {
            let leg = &legs[i % legs.len()];
            let p = leg.path().pose_at(frac * leg.length_m());
            let side = if up { 1.0 } else { -1.0 };
            let c = p.position + p.direction().perp() * (side * (off + r));
            specs.push(ThreatSpec::Circle { center_m: c.to_array(), radius_m: r });
        }
        let field = ThreatField::from_specs(&specs, 0.0).unwrap();
        let clear = legs.iter().all(|l| l.path().primitives().iter().all(|p: &Primitive| !field.intersects(p)));
        prop_assume!(clear);
        let s = match coordinate(&legs, &ArrivalMode::Simultaneous, &field, &mut rng_from_seed(seed)) {
            Ok(s) => s,
            // Every candidate blocked by the discs is a typed answer, not a safety failure:
            // this property is about what is flown. (Among crowded discs a detour is not
            // guaranteed to exist; CI once drew such a case, with all 64 candidates blocked.)
            Err(RendezvousError::NoDetour { blocked, .. }) if blocked > 0 => return Ok(()),
            Err(RendezvousError::NoLoopPoint { .. }) => return Ok(()),
            Err(e) => return Err(TestCaseError::fail(e.to_string())),
        };
        check_schedule(&legs, &s, &field)?;
        for u in &s.uavs {
            prop_assert!(u.path.primitives().iter().all(|p| !field.intersects(p)));
        }
    }

    #[test]
    fn fixed_length_dubins_has_the_length_and_the_end_poses(
        far in 4.0..12.0f64, bearing in -3.2..3.2f64, h0 in -3.2..3.2f64, h1 in -3.2..3.2f64,
        radius in 100.0..800.0f64, extra_turns in 0.0..3.0f64, seed in any::<u64>(),
    ) {
        // Goals at least 4 r away: closer configurations can have unattainable lengths
        // (bounded-curvature paths between close poses), documented on fixed_length_dubins.
        let start = Pose2::new(0.0, 0.0, h0);
        let goal = Pose2::new(far * radius * bearing.cos(), far * radius * bearing.sin(), h1);
        let shortest = sead_dubins::DubinsPath::shortest(start, goal, radius).unwrap().length_m();
        let want = shortest + extra_turns * TAU * radius;
        let field = ThreatField::new(vec![]);
        let p = fixed_length_dubins(start, goal, radius, want, &field, &DetourParams::default(), &mut rng_from_seed(seed)).unwrap();
        prop_assert!((p.path.length_m() - want).abs() < 1e-6, "{} vs {}", p.path.length_m(), want);
        prop_assert!(p.path.start_pose().position.distance(start.position) < 1e-6);
        prop_assert!(p.path.end_pose().position.distance(goal.position) < 1e-6);
        prop_assert!(sead_geom::angle::angle_diff(p.path.end_pose().heading_rad, h1).abs() < 1e-6);
        prop_assert!(p.path.min_arc_radius_m() >= radius * (1.0 - 1e-9));
    }
}

#[test]
fn sequential_offsets_are_met_exactly() {
    let legs = paper::table8_legs().unwrap();
    let offsets: Vec<f64> = (0..legs.len()).map(|i| 5.0 * i as f64).collect();
    let mode = ArrivalMode::Offsets {
        offsets_s: legs
            .iter()
            .zip(&offsets)
            .map(|(l, &o)| (l.uav_id().to_owned(), o))
            .collect(),
    };
    let field = ThreatField::new(vec![]);
    let s = coordinate(&legs, &mode, &field, &mut rng_from_seed(11)).unwrap();
    for (u, o) in s.uavs.iter().zip(offsets) {
        assert!((u.arrival_s - (s.reference_s + o)).abs() < 1e-6);
    }
}
