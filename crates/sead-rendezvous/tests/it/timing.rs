//! Launch times and a requested time on target.

use std::collections::BTreeMap;

use sead_dubins::Airframe;
use sead_geom::{Point2, Segment, ThreatField};
use sead_rendezvous::{ArrivalMode, Leg, RendezvousError, coordinate, rng_from_seed};

fn leg(id: &str, length_m: f64, launch_s: f64) -> Leg {
    let airframe = Airframe::new(50.0, 70.0, 0.1).unwrap();
    let prims = vec![Segment::new(Point2::new(0.0, 0.0), Point2::new(length_m, 0.0)).into()];
    Leg::new(id, prims, airframe)
        .unwrap()
        .with_launch_s(launch_s)
        .unwrap()
}

#[test]
fn a_late_launch_moves_the_window_and_the_eta() {
    // U1: 7000 m, T_min 100 s. U2: 3500 m launched at 60 s, T_min 110 s: the ETA.
    let legs = [leg("U1", 7000.0, 0.0), leg("U2", 3500.0, 60.0)];
    assert_eq!(legs[1].min_time_s(), 110.0);
    assert_eq!(legs[1].max_time_s(), 130.0);
    let field = ThreatField::new(vec![]);
    let s = coordinate(
        &legs,
        &ArrivalMode::Simultaneous,
        &field,
        &mut rng_from_seed(1),
    )
    .unwrap();
    assert_eq!(s.reference_s, 110.0);
    let u2 = &s.uavs[1];
    assert_eq!(u2.launch_s, 60.0);
    assert_eq!(u2.speed_mps, 70.0);
    assert!((u2.arrival_s - 110.0).abs() < 1e-9);
    // U1 slows to 7000 / 110 m/s.
    assert!((s.uavs[0].speed_mps - 7000.0 / 110.0).abs() < 1e-9);
}

#[test]
fn negative_launch_times_are_rejected() {
    let airframe = Airframe::new(50.0, 70.0, 0.1).unwrap();
    let prims = vec![Segment::new(Point2::new(0.0, 0.0), Point2::new(1000.0, 0.0)).into()];
    let l = Leg::new("U1", prims, airframe).unwrap();
    assert!(matches!(
        l.clone().with_launch_s(-1.0),
        Err(RendezvousError::InvalidParameter {
            name: "launch_s",
            ..
        })
    ));
    assert!(l.with_launch_s(f64::NAN).is_err());
}

#[test]
fn a_time_on_target_is_met_with_offsets() {
    let legs = [leg("U1", 7000.0, 0.0), leg("U2", 3500.0, 20.0)];
    let mode = ArrivalMode::TimeOnTarget {
        at_s: 120.0,
        offsets_s: BTreeMap::from([("U2".to_owned(), 5.0)]),
    };
    let field = ThreatField::new(vec![]);
    let s = coordinate(&legs, &mode, &field, &mut rng_from_seed(1)).unwrap();
    assert_eq!(s.reference_s, 120.0);
    assert!((s.uavs[0].arrival_s - 120.0).abs() < 1e-9);
    assert!((s.uavs[1].arrival_s - 125.0).abs() < 1e-6);
}

#[test]
fn a_time_on_target_too_early_names_every_late_uav_and_the_earliest_time() {
    // U1 needs 100 s, U2 60 + 50 = 110 s (with its 10 s offset: reference >= 100 s), U3 is
    // on time.
    let legs = [
        leg("U1", 7000.0, 0.0),
        leg("U2", 3500.0, 60.0),
        leg("U3", 700.0, 0.0),
    ];
    let mode = ArrivalMode::TimeOnTarget {
        at_s: 50.0,
        offsets_s: BTreeMap::from([("U2".to_owned(), 10.0)]),
    };
    let field = ThreatField::new(vec![]);
    let err = coordinate(&legs, &mode, &field, &mut rng_from_seed(1)).unwrap_err();
    let RendezvousError::TooEarly {
        requested_s,
        earliest_s,
        ref late,
    } = err
    else {
        panic!("{err}");
    };
    assert_eq!(requested_s, 50.0);
    assert_eq!(earliest_s, 100.0);
    let ids: Vec<&str> = late.iter().map(|l| l.0.as_str()).collect();
    assert_eq!(ids, ["U1", "U2"]);
    let text = err.to_string();
    assert!(
        text.contains("U2 (must arrive at 60.000 s, earliest 110.000 s)"),
        "{text}"
    );
    assert!(
        text.contains("the earliest that works is 100.000 s"),
        "{text}"
    );
}
