//! The format itself: defaults, units, round trips, schema, locations.

use sead_sim::scenario::{
    ArrivalMode, PlannerKind, PlannerSettings, RrtSettings, Scenario, paper_sead, parse_str,
};
use sead_sim::{ProblemKind, ScenarioError};

/// A minimal valid scenario: no threats, planner or arrival given.
const MINIMAL: &str = r#"(
    name: "minimal",
    area: (min_m: (0.0, 0.0), max_m: (1000.0, 1000.0)),
    uavs: [
        (uav_id: "A", start: (position_m: (100.0, 100.0), heading_rad: 0.5),
         speed_range_mps: (20.0, 30.0), turn_rate_radps: 0.2),
    ],
    targets: [
        (target_id: "T", position_m: (900.0, 900.0), attack_radius_m: 50.0, rendezvous: [
            (uav_id: "A", position_m: (900.0, 850.0), attack_heading_deg: 90.0),
        ]),
    ],
)"#;

#[test]
fn omitted_sections_take_their_documented_defaults() {
    let s = parse_str(MINIMAL, "minimal.ron").unwrap();
    assert!(s.threats.is_empty());
    assert_eq!(s.arrival, ArrivalMode::Simultaneous);
    assert_eq!(s.origin, None);
    let p = &s.planner;
    assert_eq!(p.method, PlannerKind::IbatsPpg);
    assert_eq!(
        (p.waypoints, p.population, p.iterations, p.seed),
        (5, 200, 100, 1)
    );
    assert_eq!(
        p.rrt,
        RrtSettings {
            step_m: 1_000.0,
            max_step_m: 2_000.0,
            iterations: 3_000,
            goal_tolerance_m: 1_000.0,
            rewire_radius_m: 3_000.0,
        }
    );
    assert_eq!((p.evaluations, p.deadline_s), (None, None));
    assert_eq!(*p, PlannerSettings::default());
}

#[test]
fn degrees_become_radians_and_radians_stay() {
    let v = parse_str(MINIMAL, "minimal.ron")
        .unwrap()
        .validate()
        .unwrap();
    let u = &v.uavs()[0];
    assert_eq!(u.start.heading_rad, 0.5);
    assert!((u.goal.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    // r = v / omega (paper Eq. (2)).
    assert_eq!(u.r_max_m(), 150.0);
    assert_eq!(u.airframe.r_min_m(), 100.0);
}

#[test]
fn partial_planner_settings_keep_the_other_defaults() {
    let text = MINIMAL.replace(
        "    targets:",
        "    planner: (method: SasRrt, rrt: (max_step_m: 400.0)),\n    targets:",
    );
    let s = parse_str(&text, "p.ron").unwrap();
    assert_eq!(s.planner.method, PlannerKind::SasRrt);
    assert_eq!(s.planner.population, 200);
    assert_eq!(s.planner.rrt.max_step_m, 400.0);
    assert_eq!(s.planner.rrt.step_m, 1_000.0);
}

#[test]
fn every_planner_method_parses_by_name() {
    for m in PlannerKind::ALL {
        let text = MINIMAL.replace(
            "    targets:",
            &format!("    planner: (method: {}),\n    targets:", m.name()),
        );
        assert_eq!(parse_str(&text, "m.ron").unwrap().planner.method, m);
    }
}

#[test]
fn origin_is_optional_and_written_without_some() {
    let text = MINIMAL.replace(
        "    uavs:",
        "    origin: (lat_deg: 48.1, lon_deg: 11.6, alt_m: 520.0),\n    uavs:",
    );
    let s = parse_str(&text, "o.ron").unwrap();
    let o = s.origin.as_ref().unwrap();
    assert_eq!((o.lat_deg, o.lon_deg, o.alt_m), (48.1, 11.6, 520.0));
    s.validate().unwrap();
    let bad = text.replace("lat_deg: 48.1", "lat_deg: 98.1");
    let err = parse_str(&bad, "o.ron").unwrap().validate().unwrap_err();
    assert_eq!(err.problems[0].field_path, "origin.lat_deg");
    assert!(matches!(
        err.problems[0].kind,
        ProblemKind::OutOfRange { value: 98.1, .. }
    ));
}

#[test]
fn arrival_offsets_reach_the_checked_uavs() {
    let text = MINIMAL.replace(
        "    ],\n)",
        "    ],\n    arrival: Offsets(offsets_s: {\"A\": 12.5}),\n)",
    );
    let v = parse_str(&text, "a.ron").unwrap().validate().unwrap();
    assert_eq!(v.uavs()[0].arrival_offset_s, 12.5);
}

#[test]
fn safety_radius_inflates_the_threats_of_that_uav_only() {
    let text = MINIMAL
        .replace(
            "turn_rate_radps: 0.2)",
            "turn_rate_radps: 0.2, safety_radius_m: 40.0)",
        )
        .replace(
            "    targets:",
            "    threats: [Circle(center_m: (500.0, 500.0), radius_m: 100.0)],\n    targets:",
        );
    let v = parse_str(&text, "s.ron").unwrap().validate().unwrap();
    let p = sead_geom::Point2::new(630.0, 500.0);
    assert!(!v.threats()[0].contains(p));
    assert!(v.threats_for(0).unwrap()[0].contains(p));
    assert_eq!(v.threats_for(0).unwrap()[0].margin_m(), 40.0);
    assert!(v.threats_for(1).is_none());
}

#[test]
fn paper_scenario_round_trips_through_ron() {
    let s = paper_sead().unwrap();
    let text = ron::ser::to_string_pretty(&s, ron::ser::PrettyConfig::default()).unwrap();
    let back = parse_str(&text, "round-trip.ron").unwrap();
    assert_eq!(back, s);
}

#[test]
fn json_schema_describes_every_section() {
    let schema: serde_json::Value =
        serde_json::from_str(&sead_sim::scenario::json_schema()).unwrap();
    let text = schema.to_string();
    for key in [
        "speed_range_mps",
        "turn_rate_radps",
        "attack_heading_deg",
        "axis_ratio",
        "Circle",
        "Triangle",
        "Ellipse",
        "Polygon",
        "IbatsPpg",
        "offsets_s",
    ] {
        assert!(text.contains(key), "schema lacks {key}");
    }
    assert!(
        !text.contains("\"source\""),
        "the source info is not part of the format"
    );
}

#[test]
fn problem_locations_point_at_the_offending_value() {
    let text = MINIMAL.replace("(20.0, 30.0)", "(40.0, 30.0)");
    let err = parse_str(&text, "x.ron").unwrap().validate().unwrap_err();
    let p = &err.problems[0];
    assert_eq!(p.field_path, "uavs[0].speed_range_mps");
    let loc = p.location.unwrap();
    assert_eq!(&text[loc.offset..loc.offset + loc.len], "(40.0, 30.0)");
    assert_eq!(loc.line, 6);
    assert_eq!(loc.col, 27);
    assert_eq!(
        p.to_string(),
        "x.ron:6:27: uavs[0].speed_range_mps: v_min 40 m/s is greater than v_max 30 m/s"
    );
}

#[test]
fn parse_errors_carry_path_line_and_column() {
    let text = MINIMAL.replace("attack_radius_m: 50.0", "attack_radius_m: true");
    let Err(ScenarioError::Parse(p)) = parse_str(&text, "x.ron") else {
        panic!("accepted")
    };
    assert_eq!(p.field_path, "targets[0].attack_radius_m");
    let loc = p.location.unwrap();
    assert_eq!(loc.line, 9);
    assert!(matches!(p.kind, ProblemKind::Syntax { .. }));
}

#[test]
fn scenarios_built_in_code_validate_without_locations() {
    let mut s: Scenario = parse_str(MINIMAL, "minimal.ron").unwrap();
    s.source = Default::default();
    s.uavs[0].turn_rate_radps = 0.0;
    let err = s.validate().unwrap_err();
    assert_eq!(err.origin_name, "<memory>");
    assert_eq!(err.problems.len(), 1);
    assert_eq!(err.problems[0].location, None);
    assert_eq!(err.problems[0].field_path, "uavs[0].turn_rate_radps");
}

#[test]
fn missing_file_is_an_io_error() {
    let err = sead_sim::scenario::load_file("/nonexistent/x.ron").unwrap_err();
    assert!(matches!(err, ScenarioError::Io { .. }), "{err}");
}

#[test]
fn json_scenarios_read_like_ron_with_lines_and_columns() {
    use sead_sim::ScenarioError;
    use sead_sim::scenario::{load_file, parse_named};

    let dir = crate::fixtures_dir().join("scenarios");
    let from_json = load_file(dir.join("paper-table3.json")).unwrap();
    let from_ron = load_file(dir.join("paper-table3.ron")).unwrap();
    assert!(from_json == from_ron, "the JSON fixture is the RON one");

    // A validation problem points at the value in the JSON text.
    let text = std::fs::read_to_string(dir.join("paper-table3.json"))
        .unwrap()
        .replacen("60.0,\n        80.0", "90.0,\n        80.0", 1);
    let errors = parse_named(&text, "t.json")
        .unwrap()
        .validate()
        .unwrap_err();
    let message = errors.to_string();
    assert!(
        message.contains("t.json:24:26: uavs[0].speed_range_mps"),
        "{message}"
    );

    // A syntax error has its line and column too.
    let broken = "{\n  \"name\": \"x\",\n  \"area\": nope\n}\n";
    match parse_named(broken, "b.json") {
        Err(ScenarioError::Parse(p)) => {
            let text = p.to_string();
            assert!(text.starts_with("b.json:3:"), "{text}");
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}
