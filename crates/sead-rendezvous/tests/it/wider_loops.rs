//! Loops at a radius above r_max: a fixed-speed UAV (v_min = v_max) cannot slow down, so
//! `ceil(dD / 2 pi r_max)` loops at r_max overshoot; one loop fewer at the radius that adds
//! exactly dD must be flown instead of a detour.

use core::f64::consts::TAU;

use proptest::prelude::*;
use sead_dubins::Airframe;
use sead_geom::{Point2, Segment, ThreatField, ThreatSpec};
use sead_rendezvous::{Leg, Maneuver, RendezvousParams, arrive_at, rng_from_seed};

fn straight_leg(length_m: f64, airframe: Airframe) -> Leg {
    let prims = vec![Segment::new(Point2::new(0.0, 0.0), Point2::new(length_m, 0.0)).into()];
    Leg::new("U1", prims, airframe).unwrap()
}

#[test]
fn a_fixed_speed_uav_circles_at_the_radius_that_fits_exactly() {
    // 50 m/s, 0.1 rad/s: r_max = 500 m, one loop at r_max adds 3141.6 m.
    let airframe = Airframe::new(50.0, 50.0, 0.1).unwrap();
    let leg = straight_leg(10_000.0, airframe);
    // dD = 1.5 loops at r_max: two loops at r_max would need 57.9 m/s.
    let extra_m = 1.5 * TAU * 500.0;
    let arrival_s = (10_000.0 + extra_m) / 50.0;
    let field = ThreatField::new(vec![]);
    let u = arrive_at(
        &leg,
        arrival_s,
        &field,
        &RendezvousParams::default(),
        &mut rng_from_seed(3),
    )
    .unwrap();
    let Maneuver::Circling {
        loops, radius_m, ..
    } = u.maneuver
    else {
        panic!("expected circling, got {:?}", u.maneuver);
    };
    assert_eq!(loops, 1);
    assert!((radius_m - 750.0).abs() < 1e-9, "{radius_m}");
    assert_eq!(u.speed_mps, 50.0);
    assert!(u.eta_error_s < 1e-9, "{}", u.eta_error_s);
    assert!(u.path.min_arc_radius_m() >= 500.0);
}

#[test]
fn a_blocked_wide_loop_falls_back_to_a_detour_or_a_typed_error() {
    // A threat wall along the whole path on both sides: no loop circle of 750 m fits.
    let airframe = Airframe::new(50.0, 50.0, 0.1).unwrap();
    let leg = straight_leg(10_000.0, airframe);
    let field = ThreatField::from_specs(
        &[
            ThreatSpec::Polygon {
                vertices_m: vec![[-2e4, 600.0], [3e4, 600.0], [3e4, 700.0], [-2e4, 700.0]],
            },
            ThreatSpec::Polygon {
                vertices_m: vec![[-2e4, -700.0], [3e4, -700.0], [3e4, -600.0], [-2e4, -600.0]],
            },
        ],
        0.0,
    )
    .unwrap();
    let arrival_s = (10_000.0 + 1.5 * TAU * 500.0) / 50.0;
    let params = RendezvousParams {
        loop_tries: 8,
        ..RendezvousParams::default()
    };
    match arrive_at(&leg, arrival_s, &field, &params, &mut rng_from_seed(3)) {
        Ok(u) => assert!(!matches!(u.maneuver, Maneuver::Circling { .. })),
        Err(e) => assert!(e.to_string().contains("U1"), "{e}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Every fixed-speed UAV with dD >= 2 pi r_max arrives exactly by loops of radius
    /// >= r_max (in an empty field a loop point always exists).
    #[test]
    fn fixed_speed_deficits_of_a_loop_or_more_are_met_by_loops(
        speed in 30.0..90.0f64,
        omega in 0.05..0.3f64,
        length_r in 4.0..40.0f64,
        loops_r in 1.0..6.0f64,
        seed in any::<u64>(),
    ) {
        let airframe = Airframe::new(speed, speed, omega).unwrap();
        let r_max = airframe.r_max_m();
        let length_m = length_r * r_max;
        let leg = straight_leg(length_m, airframe);
        let extra_m = loops_r * TAU * r_max;
        let arrival_s = (length_m + extra_m) / speed;
        let field = ThreatField::new(vec![]);
        let u = arrive_at(&leg, arrival_s, &field, &RendezvousParams::default(), &mut rng_from_seed(seed))
            .unwrap();
        let Maneuver::Circling { loops, radius_m, .. } = u.maneuver else {
            return Err(TestCaseError::fail(format!("no loops: {:?}", u.maneuver)));
        };
        prop_assert!(radius_m >= r_max * (1.0 - 1e-12), "{radius_m} < {r_max}");
        prop_assert!((TAU * radius_m * f64::from(loops) - extra_m).abs() < 1e-6 * extra_m.max(1.0));
        prop_assert_eq!(u.speed_mps, speed);
        prop_assert!(u.eta_error_s < 1e-6, "{}", u.eta_error_s);
        prop_assert!(u.path.min_arc_radius_m() >= airframe.radius_at(speed) * (1.0 - 1e-9));
    }
}
