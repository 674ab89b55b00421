//! The paper fixtures: Table 7 as printed, the agreed UAV table (inferred from Table 8 in
//! docs/paper-notes.md, Reconstruction 1), and the threat layout rules the fixture header
//! promises (Reconstruction 3 there).

use sead_geom::{Point2, Primitive, Segment, Threat, ThreatKind};
use sead_sim::scenario::{
    PAPER_SEAD_RON, PAPER_TABLE3_RON, ValidScenario, load_file, paper_sead, paper_table3,
};
use sead_sim::summary::ThreatCounts;

use crate::fixtures_dir;

fn sead() -> ValidScenario {
    paper_sead().unwrap().validate().unwrap()
}

/// Table 7: (UAV, target, rendezvous point km, terminal angle deg).
const TABLE7: [(&str, &str, [f64; 2], f64); 8] = [
    ("U1", "Tar1", [26.4, 21.4], 15.0),
    ("U2", "Tar1", [24.3, 22.3], 120.0),
    ("U3", "Tar2", [16.4, 23.0], 120.0),
    ("U4", "Tar2", [16.4, 21.0], -120.0),
    ("U5", "Tar3", [17.4, 17.0], 120.0),
    ("U6", "Tar3", [17.4, 15.0], -120.0),
    ("U7", "Tar3", [19.2, 15.8], -10.0),
    ("U8", "Tar4", [24.2, 15.8], -10.0),
];

/// The agreed UAV table (reconstruction of the lost Table 5): v_min, v_max m/s, omega
/// rad/s, r_max m, and Table 8's DPL km.
const UAV_TABLE: [(&str, f64, f64, f64, f64, f64); 8] = [
    ("U1", 50.0, 70.0, 0.0875, 800.0, 12.615),
    ("U2", 45.0, 75.0, 0.09375, 800.0, 15.591),
    ("U3", 65.0, 85.0, 0.1, 850.0, 15.885),
    ("U4", 60.0, 80.0, 0.1, 800.0, 22.328),
    ("U5", 50.0, 75.0, 0.09375, 800.0, 16.797),
    ("U6", 50.0, 75.0, 0.09375, 800.0, 16.302),
    ("U7", 50.0, 75.0, 0.09375, 800.0, 15.744),
    ("U8", 55.0, 80.0, 0.1, 800.0, 18.855),
];

#[test]
fn paper_sead_has_4_targets_8_uavs_20_threats_of_three_shapes_in_40_km() {
    let s = sead();
    assert_eq!(s.uavs().len(), 8);
    assert_eq!(s.targets().len(), 4);
    let c = ThreatCounts::of(&s);
    assert_eq!(c.total(), 20);
    assert!(c.circles > 0 && c.triangles > 0 && c.ellipses > 0, "{c:?}");
    assert_eq!(c.polygons, 0, "the paper has no polygons");
    assert_eq!(s.area().width_m(), 40_000.0);
    assert_eq!(s.area().height_m(), 40_000.0);
}

#[test]
fn table7_rendezvous_points_and_attack_angles_are_as_printed() {
    let s = sead();
    for (uav_id, target_id, rv_km, angle_deg) in TABLE7 {
        let u = s.uav(uav_id).unwrap();
        assert_eq!(u.target_id, target_id, "{uav_id}");
        assert!(
            (u.goal.position.x - rv_km[0] * 1000.0).abs() < 1e-9,
            "{uav_id}"
        );
        assert!(
            (u.goal.position.y - rv_km[1] * 1000.0).abs() < 1e-9,
            "{uav_id}"
        );
        assert!(
            (u.goal.heading_rad - angle_deg.to_radians()).abs() < 1e-12,
            "{uav_id}"
        );
    }
}

#[test]
fn uav_attributes_are_the_agreed_table() {
    let s = sead();
    for (uav_id, v_min, v_max, omega, r_max, _) in UAV_TABLE {
        let u = s.uav(uav_id).unwrap();
        assert_eq!(u.airframe.min_speed_mps(), v_min, "{uav_id}");
        assert_eq!(u.airframe.max_speed_mps(), v_max, "{uav_id}");
        assert_eq!(u.airframe.turn_rate_radps(), omega, "{uav_id}");
        assert!(
            (u.r_max_m() - r_max).abs() < 1e-9,
            "{uav_id}: {}",
            u.r_max_m()
        );
    }
}

#[test]
fn table8_dpls_with_these_speeds_give_the_papers_control_ways() {
    // docs/paper-notes.md: ETA = max T_min = U4's 22.328 km / 80 m/s = 279.10 s; U1 and U3 cannot
    // stretch their time to it (path control), the others can (speed control).
    let s = sead();
    let t_min: Vec<f64> = UAV_TABLE
        .iter()
        .map(|&(id, ..)| {
            let dpl = UAV_TABLE.iter().find(|r| r.0 == id).unwrap().5 * 1000.0;
            s.uav(id).unwrap().airframe.min_time_s(dpl)
        })
        .collect();
    let eta = t_min.iter().copied().fold(0.0, f64::max);
    assert!((eta - 279.10).abs() < 0.005, "{eta}");
    for &(id, .., dpl_km) in &UAV_TABLE {
        let u = s.uav(id).unwrap();
        let t_max = u.airframe.max_time_s(dpl_km * 1000.0);
        let speed_control = t_max >= eta;
        assert_eq!(
            speed_control,
            !matches!(id, "U1" | "U3"),
            "{id}: T_max {t_max}"
        );
    }
}

#[test]
fn uav_starts_are_about_their_table8_dpl_from_the_rendezvous_point() {
    let s = sead();
    for &(id, .., dpl_km) in &UAV_TABLE {
        let d = s.uav(id).unwrap().straight_distance_m();
        let ratio = d / (dpl_km * 1000.0);
        assert!(
            (0.85..1.0).contains(&ratio),
            "{id}: {d} m vs DPL {dpl_km} km"
        );
    }
}

#[test]
fn every_straight_start_to_goal_line_crosses_a_threat() {
    let s = sead();
    for u in s.uavs() {
        let line = Primitive::from(Segment::new(u.start.position, u.goal.position));
        let crossed = s.threats().iter().filter(|t| t.intersects(&line)).count();
        assert!(crossed >= 1, "{}: straight line is free", u.uav_id);
    }
}

#[test]
fn starts_and_rendezvous_points_keep_r_max_from_every_threat() {
    let s = sead();
    for u in s.uavs() {
        for (j, t) in s.threats().iter().enumerate() {
            for (what, p) in [("start", u.start.position), ("goal", u.goal.position)] {
                let c = t.clearance_m(p);
                assert!(
                    c >= u.r_max_m(),
                    "{} {what}: clearance {c} m from threat {j} < r_max",
                    u.uav_id
                );
            }
        }
    }
}

/// No grid point (every 100 m) lies in two threats.
fn assert_no_overlap(threats: &[Threat], size_m: f64) {
    let n = (size_m / 100.0) as usize;
    for i in 0..=n {
        for k in 0..=n {
            let p = Point2::new(i as f64 * 100.0, k as f64 * 100.0);
            let inside = threats.iter().filter(|t| t.contains(p)).count();
            assert!(inside <= 1, "{p:?} lies in {inside} threats");
        }
    }
}

#[test]
fn paper_sead_threats_do_not_overlap() {
    assert_no_overlap(sead().threats(), 40_000.0);
}

#[test]
fn paper_table3_is_one_uav_corner_to_corner_behind_threats_of_all_shapes() {
    let s = paper_table3().unwrap().validate().unwrap();
    assert_eq!(s.uavs().len(), 1);
    let u = &s.uavs()[0];
    assert_eq!(u.start.position, Point2::new(2000.0, 2000.0));
    assert_eq!(u.goal.position, Point2::new(38000.0, 38000.0));
    let line = Primitive::from(Segment::new(u.start.position, u.goal.position));
    let crossing: Vec<ThreatKind> = s
        .threats()
        .iter()
        .filter(|t| t.intersects(&line))
        .map(Threat::kind)
        .collect();
    for kind in [
        ThreatKind::Circle,
        ThreatKind::Triangle,
        ThreatKind::Ellipse,
    ] {
        assert!(crossing.contains(&kind), "no {kind:?} across the line");
    }
    assert_no_overlap(s.threats(), 40_000.0);
    // Paper Sec. 6.1 settings.
    let p = s.planner();
    assert_eq!((p.population, p.iterations), (200, 100));
    assert_eq!(p.rrt.step_m, 150.0);
    assert_eq!(p.rrt.iterations, 500);
    assert_eq!(p.rrt.goal_tolerance_m, 200.0);
}

#[test]
fn fixture_files_are_the_embedded_scenarios() {
    let dir = fixtures_dir().join("scenarios");
    assert_eq!(
        std::fs::read_to_string(dir.join("paper-sead.ron")).unwrap(),
        PAPER_SEAD_RON
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("paper-table3.ron")).unwrap(),
        PAPER_TABLE3_RON
    );
    for name in ["paper-sead.ron", "paper-table3.ron"] {
        load_file(dir.join(name)).unwrap().validate().unwrap();
    }
}

#[test]
fn fixtures_say_they_are_reconstructions() {
    for text in [PAPER_SEAD_RON, PAPER_TABLE3_RON] {
        assert!(text.lines().take(5).any(|l| l.contains("RECONSTRUCTED")));
    }
}
