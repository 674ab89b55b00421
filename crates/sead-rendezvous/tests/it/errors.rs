//! Infeasible requests are typed errors naming the UAV and the numbers.

use std::collections::BTreeMap;

use sead_dubins::Airframe;
use sead_geom::{ThreatField, ThreatSpec};
use sead_rendezvous::{
    ArrivalMode, Leg, RendezvousError, RendezvousParams, arrive_at, coordinate, coordinate_with,
    paper, rng_from_seed, target_times_s,
};

fn leg(id: &str, length_m: f64, vmin: f64, vmax: f64, omega: f64) -> Leg {
    let airframe = Airframe::new(vmin, vmax, omega).unwrap();
    let prims = paper::synthetic_path(length_m, airframe.r_max_m(), 0.0).unwrap();
    Leg::new(id, prims, airframe).unwrap()
}

fn offsets(pairs: &[(&str, f64)]) -> ArrivalMode {
    ArrivalMode::Offsets {
        offsets_s: pairs
            .iter()
            .map(|&(id, o)| (id.to_owned(), o))
            .collect::<BTreeMap<_, _>>(),
    }
}

fn empty() -> ThreatField {
    ThreatField::new(vec![])
}

#[test]
fn sequential_with_fixed_reference_reports_the_too_slow_uav() {
    let legs = [
        leg("A", 10_000.0, 50.0, 80.0, 0.1),
        leg("B", 20_000.0, 50.0, 80.0, 0.1),
    ];
    let mode = offsets(&[("B", 30.0)]);
    let params = RendezvousParams {
        reference_s: Some(200.0),
        ..RendezvousParams::default()
    };
    let err = coordinate_with(&legs, &mode, &empty(), &params, &mut rng_from_seed(1)).unwrap_err();
    match &err {
        RendezvousError::TooSlow {
            uav_id,
            min_time_s,
            required_s,
            ..
        } => {
            assert_eq!(uav_id, "B");
            assert!((*min_time_s - 250.0).abs() < 1e-9);
            assert!((*required_s - 230.0).abs() < 1e-9);
        }
        other => panic!("unexpected {other:?}"),
    }
    assert!(err.to_string().contains("UAV B"), "{err}");
}

#[test]
fn a_fixed_reference_also_applies_to_simultaneous_arrival() {
    let legs = [
        leg("A", 10_000.0, 50.0, 80.0, 0.1),
        leg("B", 20_000.0, 50.0, 80.0, 0.1),
    ];
    let (reference, targets) =
        target_times_s(&legs, &ArrivalMode::Simultaneous, Some(300.0)).unwrap();
    assert_eq!(reference, 300.0);
    assert_eq!(targets, vec![300.0, 300.0]);
    let (eta, _) = target_times_s(&legs, &ArrivalMode::Simultaneous, None).unwrap();
    assert_eq!(eta, 250.0); // B: 20 km at 80 m/s
}

#[test]
fn sequential_free_reference_is_earliest_feasible() {
    let legs = [
        leg("A", 10_000.0, 50.0, 80.0, 0.1),
        leg("B", 20_000.0, 60.0, 80.0, 0.1),
    ];
    let mode = offsets(&[("A", 0.0), ("B", 30.0)]);
    let (reference, targets) = target_times_s(&legs, &mode, None).unwrap();
    assert!((reference - 220.0).abs() < 1e-9); // B: 250 s - 30 s
    assert_eq!(targets, vec![reference, reference + 30.0]);
    let s = coordinate(&legs, &mode, &empty(), &mut rng_from_seed(1)).unwrap();
    for (u, t) in s.uavs.iter().zip(targets) {
        assert!((u.arrival_s - t).abs() < 1e-6);
    }
}

#[test]
fn mode_errors_are_typed() {
    let legs = [leg("A", 10_000.0, 50.0, 80.0, 0.1)];
    let mode = offsets(&[("A", 0.0), ("Z", 1.0)]);
    assert_eq!(
        target_times_s(&legs, &mode, None).unwrap_err(),
        RendezvousError::UnknownOffsetUav { uav_id: "Z".into() }
    );
    assert_eq!(
        coordinate(
            &[],
            &ArrivalMode::Simultaneous,
            &empty(),
            &mut rng_from_seed(1)
        )
        .unwrap_err(),
        RendezvousError::NoLegs
    );
    for bad in [f64::NAN, f64::INFINITY, -1.0] {
        assert!(matches!(
            target_times_s(&legs, &offsets(&[("A", bad)]), None),
            Err(RendezvousError::BadOffset { ref uav_id, .. }) if uav_id == "A"
        ));
    }
    assert!(matches!(
        target_times_s(&legs, &ArrivalMode::Simultaneous, Some(f64::NAN)),
        Err(RendezvousError::NonFiniteTime { .. })
    ));
}

/// A disc holding the whole neighbourhood of the path: every loop and detour is blocked.
fn smothering_field() -> ThreatField {
    ThreatField::from_specs(
        &[ThreatSpec::Circle {
            center_m: [5_000.0, 0.0],
            radius_m: 50_000.0,
        }],
        0.0,
    )
    .unwrap()
}

#[test]
fn no_loop_point_names_the_uav_and_the_budget() {
    let l = leg("U3", 15_885.0, 65.0, 85.0, 0.1);
    let params = RendezvousParams {
        loop_tries: 5,
        ..RendezvousParams::default()
    };
    let err = arrive_at(
        &l,
        279.1,
        &smothering_field(),
        &params,
        &mut rng_from_seed(1),
    )
    .unwrap_err();
    assert_eq!(
        err,
        RendezvousError::NoLoopPoint {
            uav_id: "U3".into(),
            loops: 1,
            radius_m: 850.0,
            tries: 5
        }
    );
}

#[test]
fn no_detour_names_the_uav_and_counts_blocked_candidates() {
    // v_max 60 m/s: one loop at r_max would need 60.6 m/s, so no loop fallback either.
    let l = leg("U1", 12_615.0, 50.0, 60.0, 0.0875);
    let mut params = RendezvousParams::default();
    params.detour.max_tries = 4;
    let err = arrive_at(
        &l,
        279.1,
        &smothering_field(),
        &params,
        &mut rng_from_seed(1),
    )
    .unwrap_err();
    match err {
        RendezvousError::NoDetour {
            uav_id,
            extra_m,
            tries,
            blocked,
            ..
        } => {
            assert_eq!(uav_id, "U1");
            assert!((extra_m - 1340.0).abs() < 1e-6);
            // 4 bumps of the paper's size, then 4 low bumps or weaves.
            assert_eq!(tries, 8);
            assert!((4..=8).contains(&blocked), "{blocked}");
        }
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn arrival_earlier_than_t_min_is_too_slow() {
    let l = leg("U4", 22_328.0, 60.0, 80.0, 0.1);
    let err = arrive_at(
        &l,
        279.0,
        &empty(),
        &RendezvousParams::default(),
        &mut rng_from_seed(1),
    )
    .unwrap_err();
    assert!(matches!(err, RendezvousError::TooSlow { ref uav_id, .. } if uav_id == "U4"));
    assert!(err.to_string().contains("279.1"));
}

#[test]
fn bad_params_are_rejected() {
    let l = leg("U4", 22_328.0, 60.0, 80.0, 0.1);
    let params = RendezvousParams {
        loop_tries: 0,
        ..RendezvousParams::default()
    };
    let err = arrive_at(&l, 300.0, &empty(), &params, &mut rng_from_seed(1)).unwrap_err();
    assert!(matches!(
        err,
        RendezvousError::InvalidParameter {
            name: "loop_tries",
            ..
        }
    ));
}
