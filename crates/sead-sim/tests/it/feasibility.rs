//! Feasibility before planning: every fixture in `fixtures/feasibility/` is valid but
//! infeasible; `sead check` and `sead plan` reject it with exit code 3 and the messages of
//! its `.expected` sibling, and `sead plan` stops before any planning. A requested time on
//! target with launch times plans, and both the reference and the own arrival times are
//! printed and reported.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use sead_sim::feasibility::{FindingKind, PoseRole, Severity, check_feasibility};
use sead_sim::report::{PathPiece, Report};
use sead_sim::scenario::load_file;

use crate::fixtures_dir;

fn sead(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sead"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .unwrap()
}

fn infeasible_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(fixtures_dir().join("feasibility"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    files.sort();
    files
}

fn expected_lines(ron: &Path) -> Vec<String> {
    std::fs::read_to_string(ron.with_extension("expected"))
        .unwrap()
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(str::to_owned)
        .collect()
}

#[test]
fn the_three_infeasible_fixtures_are_there() {
    let names: Vec<String> = infeasible_files()
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for name in ["walled-in", "start-into-threat", "time-on-target-too-early"] {
        assert!(names.iter().any(|n| n == name), "{names:?}");
    }
}

#[test]
fn check_and_plan_reject_every_infeasible_fixture_with_its_messages() {
    for file in infeasible_files() {
        let path = file.to_str().unwrap();
        let valid = load_file(&file).unwrap().validate();
        assert!(valid.is_ok(), "{path} must be valid: {valid:?}");
        let out = sead(&["check", path]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(3), "{path}: {stderr}");
        for line in expected_lines(&file) {
            assert!(
                stderr.contains(&line),
                "{path}: missing {line:?} in\n{stderr}"
            );
        }
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sead-it/infeasible");
        let out = sead(&["plan", path, "--out", dir.to_str().unwrap()]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(3), "{path}: {stderr}");
        // A finding about the fleet plans nothing; one about a UAV leaves that UAV out.
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            stderr.contains("nothing was planned") || stdout.contains("FAILED (feasibility)"),
            "{stderr}\n{stdout}"
        );
        // The first expected line is the error itself (a UAV left out is reported with its
        // cause, which `plan` prints without the `error: ` prefix, wrapped by miette).
        let first = &expected_lines(&file)[0];
        let cause = first.strip_prefix("error: ").unwrap_or(first);
        let words = |t: &str| {
            t.split_whitespace()
                .filter(|w| *w != "│")
                .collect::<Vec<_>>()
                .join(" ")
        };
        assert!(words(&stderr).contains(&words(cause)), "{path}: {stderr}");
    }
}

#[test]
fn the_walled_in_point_is_named_with_its_wall() {
    let s = load_file(fixtures_dir().join("feasibility/walled-in.ron"))
        .unwrap()
        .validate()
        .unwrap();
    let f = check_feasibility(&s);
    let errors: Vec<&FindingKind> = f.errors().map(|e| &e.kind).collect();
    assert_eq!(errors.len(), 1, "{errors:?}");
    let FindingKind::Unreachable {
        uav_id,
        wall_threats,
        area_boundary,
    } = errors[0]
    else {
        panic!("{errors:?}");
    };
    assert_eq!(uav_id, "U2");
    assert_eq!(wall_threats, &[1, 2, 3, 4]);
    assert!(!area_boundary);
}

#[test]
fn a_start_pointing_into_a_near_wall_is_boxed_in() {
    let s = load_file(fixtures_dir().join("feasibility/start-into-threat.ron"))
        .unwrap()
        .validate()
        .unwrap();
    let f = check_feasibility(&s);
    let first = &f.findings[0];
    assert_eq!(first.severity, Severity::Error);
    let FindingKind::Trapped {
        role,
        threat_index,
        radius_m,
        ahead_m,
        ..
    } = &first.kind
    else {
        panic!("{:?}", f.findings);
    };
    assert_eq!(*role, PoseRole::Start);
    assert_eq!(*threat_index, 0);
    assert!((radius_m - 700.0).abs() < 1e-9);
    assert!((ahead_m - 300.0).abs() < 1e-6, "{ahead_m}");
}

#[test]
fn too_early_names_every_late_uav_and_the_earliest_time() {
    let s = load_file(fixtures_dir().join("feasibility/time-on-target-too-early.ron"))
        .unwrap()
        .validate()
        .unwrap();
    let f = check_feasibility(&s);
    let Some(FindingKind::TooEarly {
        requested_s,
        earliest_s,
        late,
    }) = f.errors().map(|e| &e.kind).next()
    else {
        panic!("{:?}", f.findings);
    };
    assert_eq!(*requested_s, 60.0);
    // U1: 7000 m at 70 m/s; U3: launched at 30 s, 3500 m at 70 m/s.
    assert!((earliest_s - 100.0).abs() < 1e-9, "{earliest_s}");
    let ids: Vec<&str> = late.iter().map(|l| l.uav_id.as_str()).collect();
    assert_eq!(ids, ["U1", "U3"]);
    assert!((late[1].earliest_s - 80.0).abs() < 1e-9);
}

#[test]
fn the_paper_scenarios_are_feasible() {
    for name in ["paper-sead.ron", "paper-table3.ron", "time-on-target.ron"] {
        let s = load_file(fixtures_dir().join("scenarios").join(name))
            .unwrap()
            .validate()
            .unwrap();
        let f = check_feasibility(&s);
        assert!(f.is_feasible(), "{name}: {:?}", f.findings);
        for (u, bound) in s.uavs().iter().zip(&f.lower_bound_m) {
            assert!(*bound >= u.straight_distance_m() - 1e-9);
        }
    }
}

#[test]
fn a_time_on_target_with_launch_times_plans_and_reports_both_times() {
    let file = fixtures_dir().join("scenarios/time-on-target.ron");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sead-it/time-on-target");
    let out = sead(&[
        "plan",
        file.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("ETA (common reference time): 250.000 s"),
        "{stdout}"
    );
    assert!(
        stdout.contains("| U2 | 40.000 | 270.000 | +20.000 | 230.000 |"),
        "{stdout}"
    );
    let report =
        Report::from_json(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
    assert_eq!(report.outcome.reference_time_s, 250.0);
    let u2 = &report.uavs[1];
    assert_eq!(u2.launch_s, 40.0);
    assert_eq!(u2.arrival_after_reference_s, 20.0);
    assert!((u2.arrival_s - 270.0).abs() < 1e-6);
    assert_eq!(u2.speed_profile[0].from_s, 40.0);
    let first_piece_s = match &u2.path[0] {
        PathPiece::Segment { start_time_s, .. } | PathPiece::Arc { start_time_s, .. } => {
            *start_time_s
        }
    };
    assert_eq!(first_piece_s, 40.0);
    assert!(report.outcome.verified);
    let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(summary.contains("## Timing"), "{summary}");
    assert!(
        summary.contains("Common reference time: 250.000 s"),
        "{summary}"
    );
}

mod boxed_in {
    //! The boxed-in criterion against brute force: for walls in front of a pose, whenever
    //! the criterion says boxed in, no escape manoeuvre of a dense family (turn, straight,
    //! turn, straight, every turn no tighter than r) leaves the pocket without meeting the
    //! wall; and when a quarter turn is free, the criterion does not fire.

    use core::f64::consts::{FRAC_PI_2, PI};

    use proptest::prelude::*;
    use sead_geom::{Arc, Point2, Pose2, Primitive, Segment, Threat, ThreatSpec, Vec2};
    use sead_sim::feasibility::pose::boxes_in;

    const R: f64 = 700.0;

    fn piece_turn(pose: Pose2, radius_m: f64, left: bool, angle_rad: f64) -> Primitive {
        Primitive::Arc(Arc::from_pose(pose, radius_m, left, angle_rad * radius_m))
    }

    fn piece_straight(pose: Pose2, length_m: f64) -> Primitive {
        let end = pose.position + Vec2::from_angle(pose.heading_rad) * length_m;
        Primitive::Segment(Segment::new(pose.position, end))
    }

    fn end_pose(p: &Primitive) -> Pose2 {
        p.pose_at(p.length_m())
    }

    /// An escape: the pieces meet no threat and the end lies beyond the pocket.
    fn escapes(threat: &Threat, start: Pose2, pieces: &[(Option<(f64, bool)>, f64)]) -> bool {
        let mut pose = start;
        for &(turn, amount) in pieces {
            if amount <= 0.0 {
                continue;
            }
            let prim = match turn {
                Some((radius_m, left)) => piece_turn(pose, radius_m, left, amount),
                None => piece_straight(pose, amount),
            };
            if threat.intersects(&prim) {
                return false;
            }
            pose = end_pose(&prim);
        }
        pose.position.distance(start.position) > 2.0 * R
    }

    /// Some manoeuvre of the dense family escapes.
    fn some_escape(threat: &Threat, start: Pose2) -> bool {
        let radii = [R, 1.5 * R, 3.0 * R];
        let angles: Vec<f64> = (0..=12).map(|k| PI * f64::from(k) / 12.0).collect();
        let straights = [0.0, 0.25 * R, 0.5 * R, R, 2.0 * R];
        for left in [true, false] {
            for &radius in &radii {
                for &a1 in &angles {
                    for &s1 in &straights {
                        for left2 in [true, false] {
                            for &a2 in angles.iter().step_by(2) {
                                let pieces = [
                                    (Some((radius, left)), a1),
                                    (None, s1),
                                    (Some((R, left2)), a2),
                                    (None, 4.0 * R),
                                ];
                                if escapes(threat, start, &pieces) {
                                    return true;
                                }
                            }
                        }
                    }
                }
            }
        }
        false
    }

    fn wall(ahead_m: f64, thickness_m: f64, half_height_m: f64, offset_m: f64) -> Threat {
        let (x0, x1) = (ahead_m, ahead_m + thickness_m);
        let (y0, y1) = (offset_m - half_height_m, offset_m + half_height_m);
        Threat::from_spec(&ThreatSpec::Polygon {
            vertices_m: vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]],
        })
        .unwrap()
    }

    #[test]
    fn the_fixture_wall_leaves_no_escape_and_a_far_wall_does() {
        let start = Pose2::at(Point2::new(0.0, 0.0), 0.0);
        let near = wall(300.0, 200.0, 1500.0, 0.0);
        assert!(boxes_in(&near, start, R));
        assert!(!some_escape(&near, start));
        // 1.2 r ahead: the quarter turns pass in front of it, and a turn escapes.
        let far = wall(1.2 * R, 200.0, 1500.0, 0.0);
        assert!(!boxes_in(&far, start, R));
        assert!(some_escape(&far, start));
        // A wall with one side open: the quarter turn to that side is free.
        let half = wall(300.0, 200.0, 400.0, 500.0);
        assert!(!boxes_in(&half, start, R));
        assert!(some_escape(&half, start));
        let _ = FRAC_PI_2;
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]

        #[test]
        fn boxed_in_means_no_escape(
            ahead in 10.0..1.2 * R,
            thickness in 50.0..600.0f64,
            half_height in 200.0..3.0 * R,
            offset in -R..R,
            heading in -0.4..0.4f64,
        ) {
            let start = Pose2::at(Point2::new(0.0, 0.0), heading);
            let w = wall(ahead, thickness, half_height, offset);
            prop_assume!(!w.contains(start.position));
            if boxes_in(&w, start, R) {
                prop_assert!(!some_escape(&w, start));
            }
        }
    }
}

mod timing_fields {
    use sead_sim::feasibility::{FindingKind, Severity, check_feasibility};
    use sead_sim::scenario::parse_str;

    fn scenario(speeds: &str, time_s: &str, arrival: &str) -> String {
        format!(
            r#"(
    name: "t",
    area: (min_m: (0.0, 0.0), max_m: (10000.0, 10000.0)),
    uavs: [
        (uav_id: "U1", start: (position_m: (1000.0, 5000.0), heading_deg: 0.0{time_s}),
         speed_range_mps: {speeds}, turn_rate_radps: 0.1),
    ],
    targets: [
        (target_id: "T1", position_m: (8500.0, 5000.0), attack_radius_m: 1000.0, rendezvous: [
            (uav_id: "U1", position_m: (8000.0, 5000.0), attack_heading_deg: 0.0),
        ]),
    ],
    arrival: {arrival},
)"#
        )
    }

    #[test]
    fn negative_launch_and_target_times_are_validation_problems() {
        let text = scenario("(50.0, 70.0)", ", time_s: -1.0", "TimeOnTarget(at_s: -5.0)");
        let errors = parse_str(&text, "t.ron").unwrap().validate().unwrap_err();
        let paths: Vec<&str> = errors
            .problems
            .iter()
            .map(|p| p.field_path.as_str())
            .collect();
        assert_eq!(paths, ["uavs[0].start.time_s", "arrival.at_s"]);
    }

    #[test]
    fn a_launch_time_delays_the_earliest_arrival() {
        // 7000 m at 70 m/s after a 50 s launch: earliest 150 s.
        let text = scenario(
            "(50.0, 70.0)",
            ", time_s: 50.0",
            "TimeOnTarget(at_s: 149.0)",
        );
        let s = parse_str(&text, "t.ron").unwrap().validate().unwrap();
        assert_eq!(s.uavs()[0].launch_s, 50.0);
        let f = check_feasibility(&s);
        let Some(FindingKind::TooEarly { earliest_s, .. }) = f.errors().map(|e| &e.kind).next()
        else {
            panic!("{:?}", f.findings);
        };
        assert!((earliest_s - 150.0).abs() < 1e-9);
        let ok = scenario(
            "(50.0, 70.0)",
            ", time_s: 50.0",
            "TimeOnTarget(at_s: 150.0)",
        );
        let s = parse_str(&ok, "t.ron").unwrap().validate().unwrap();
        assert!(check_feasibility(&s).is_feasible());
    }

    #[test]
    fn a_fixed_speed_uav_with_less_than_a_loop_to_lose_is_warned_about() {
        // 60 m/s fixed, r_max 600 m, one loop 3770 m; at 150 s it must lose 2000 m.
        let text = scenario("(60.0, 60.0)", "", "TimeOnTarget(at_s: 150.0)");
        let s = parse_str(&text, "t.ron").unwrap().validate().unwrap();
        let f = check_feasibility(&s);
        assert!(f.is_feasible());
        let warning = f.warnings().next().unwrap();
        assert_eq!(warning.severity, Severity::Warning);
        let FindingKind::FixedSpeedWait {
            extra_m, loop_m, ..
        } = &warning.kind
        else {
            panic!("{:?}", f.findings);
        };
        assert!((extra_m - 2000.0).abs() < 1e-6, "{extra_m}");
        assert!((loop_m - 1200.0 * core::f64::consts::PI).abs() < 1e-9);
        // Two loops and more to lose: no warning (loops of a radius >= r_max fit exactly).
        let text = scenario("(60.0, 60.0)", "", "TimeOnTarget(at_s: 300.0)");
        let s = parse_str(&text, "t.ron").unwrap().validate().unwrap();
        assert_eq!(check_feasibility(&s).warnings().count(), 0);
    }
}

#[test]
fn a_time_on_target_the_planned_paths_miss_fails_after_planning_with_every_late_uav() {
    // Straight distance 7000 m (100 s at 70 m/s) passes the check at 110 s, but U1 starts
    // heading away from its goal: its flyable path is over 1 km longer.
    let text = r#"(
    name: "late-after-planning",
    area: (min_m: (0.0, 0.0), max_m: (12000.0, 12000.0)),
    uavs: [
        (uav_id: "U1", start: (position_m: (3000.0, 6000.0), heading_deg: 180.0),
         speed_range_mps: (50.0, 70.0), turn_rate_radps: 0.1),
    ],
    targets: [
        (target_id: "T1", position_m: (10500.0, 6000.0), attack_radius_m: 1000.0, rendezvous: [
            (uav_id: "U1", position_m: (10000.0, 6000.0), attack_heading_deg: 0.0),
        ]),
    ],
    planner: (population: 20, iterations: 10),
    arrival: TimeOnTarget(at_s: 110.0),
)"#;
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sead-it/late-after-planning");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("late.ron");
    std::fs::write(&file, text).unwrap();
    let out = sead(&["check", file.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = sead(&[
        "plan",
        file.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.contains("the time on target 110.000 s is too early for U1"),
        "{stderr}"
    );
    assert!(stderr.contains("the earliest that works is"), "{stderr}");
}
