//! Paper Sec. 6.2.4, Table 8 on the reconstructed UAV attributes (the reconstructed Table 5, as in paper-sead.ron).

use core::f64::consts::TAU;

use sead_geom::ThreatField;
use sead_rendezvous::{ArrivalMode, Maneuver, coordinate, eta_s, paper, rng_from_seed};

fn empty() -> ThreatField {
    ThreatField::new(vec![])
}

#[test]
fn table8_eta_is_u4_at_v_max() {
    let legs = paper::table8_legs().unwrap();
    let eta = eta_s(&legs).unwrap();
    assert!((eta - 22_328.0 / 80.0).abs() < 1e-9);
    assert!((eta - 279.10).abs() < 0.005);
    // U4 is the slowest, and every T_min is below the ETA.
    let slowest = legs
        .iter()
        .max_by(|a, b| a.min_time_s().total_cmp(&b.min_time_s()))
        .unwrap();
    assert_eq!(slowest.uav_id(), "U4");
}

#[test]
fn table8_synthetic_paths_have_the_paper_dpls() {
    let legs = paper::table8_legs().unwrap();
    for (leg, row) in legs.iter().zip(paper::TABLE8) {
        assert!((leg.length_m() - row.dpl_m).abs() < 1e-9, "{}", row.uav_id);
    }
}

#[test]
fn table8_strategies_match_the_paper() {
    let legs = paper::table8_legs().unwrap();
    for seed in [1, 2, 3] {
        let s = coordinate(
            &legs,
            &ArrivalMode::Simultaneous,
            &empty(),
            &mut rng_from_seed(seed),
        )
        .unwrap();
        assert!((s.reference_s - 279.1).abs() < 1e-9);
        let names: Vec<&str> = s.uavs.iter().map(|u| u.maneuver.name()).collect();
        assert_eq!(
            names,
            [
                "detour", "speed", "circling", "speed", "speed", "speed", "speed", "speed"
            ]
        );
        // U1: detour of dD = 279.1 * 50 - 12615 = 1340 m at v_min.
        let u1 = &s.uavs[0];
        assert!(
            (u1.added_length_m() - 1340.0).abs() < 1e-6,
            "{}",
            u1.added_length_m()
        );
        assert!((u1.speed_mps - 50.0).abs() < 1e-6);
        // U3: one loop at r_max = 850 m adding 5.341 km, speed 76.05 m/s (Eq. 24).
        let u3 = &s.uavs[2];
        let Maneuver::Circling {
            loops, radius_m, ..
        } = u3.maneuver
        else {
            panic!("U3 should circle");
        };
        assert_eq!(loops, 1);
        assert!((radius_m - 850.0).abs() < 1e-9);
        assert!((u3.added_length_m() - TAU * 850.0).abs() < 1e-6);
        assert!((u3.added_length_m() / 1000.0 - 5.341).abs() < 0.0005);
        assert!((u3.speed_mps - 76.05).abs() < 0.005, "{}", u3.speed_mps);
        // U4 at 80 m/s; the others at D / ETA (docs/paper-notes.md, Reconstruction 1).
        let expect = [
            (1, 55.86),
            (3, 80.0),
            (4, 60.18),
            (5, 58.41),
            (6, 56.41),
            (7, 67.56),
        ];
        for (i, v) in expect {
            assert!(
                (s.uavs[i].speed_mps - v).abs() < 0.005,
                "{} {}",
                s.uavs[i].uav_id,
                s.uavs[i].speed_mps
            );
        }
        // The paper's largest ETA error is 0.0025 s; ours is rounding only.
        assert!(s.max_eta_error_s() < 1e-9, "{}", s.max_eta_error_s());
    }
}

#[test]
fn table8_same_seed_same_schedule() {
    let legs = paper::table8_legs().unwrap();
    let a = coordinate(
        &legs,
        &ArrivalMode::Simultaneous,
        &empty(),
        &mut rng_from_seed(9),
    )
    .unwrap();
    let b = coordinate(
        &legs,
        &ArrivalMode::Simultaneous,
        &empty(),
        &mut rng_from_seed(9),
    )
    .unwrap();
    assert_eq!(a, b);
}
