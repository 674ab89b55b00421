//! The safety fixtures (`fixtures/safety/`), run through the `sead` binary: a crossing
//! resolved by a speed profile, a pair that cannot be separated, and a mission with one
//! unreachable UAV whose others are planned and reported. Each report validates against
//! `sead schema --report`.

use std::path::PathBuf;
use std::process::{Command, Output};

use sead_sim::report::json_schema;
use serde_json::Value;

use crate::fixtures_dir;

fn run(fixture: &str) -> (Output, PathBuf) {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("sead-it-safety")
        .join(fixture);
    let _ = std::fs::remove_dir_all(&dir);
    let file = fixtures_dir().join(format!("safety/{fixture}.ron"));
    let out = Command::new(env!("CARGO_BIN_EXE_sead"))
        .args([
            "plan",
            file.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ])
        .env("NO_COLOR", "1")
        .output()
        .unwrap();
    (out, dir)
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// The report of `dir`, checked against the report schema.
fn report(dir: &std::path::Path) -> Value {
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
    let schema: Value = serde_json::from_str(&json_schema()).unwrap();
    let mut schemas = boon::Schemas::new();
    let mut compiler = boon::Compiler::new();
    compiler
        .add_resource("urn:sead:report.schema.json", schema)
        .unwrap();
    let index = compiler
        .compile("urn:sead:report.schema.json", &mut schemas)
        .unwrap();
    if let Err(e) = schemas.validate(&report, index) {
        panic!("{e:#}");
    }
    report
}

#[test]
fn a_crossing_at_the_same_time_is_resolved_and_reported() {
    let (out, dir) = run("crossing");
    let stdout = text(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}\n{}",
        text(&out.stderr)
    );
    assert!(stdout.contains("Conflict A and B: 0.0 m"), "{stdout}");
    assert!(stdout.contains("resolved: A flies"), "{stdout}");
    let r = report(&dir);
    assert_eq!(r["outcome"]["verified"], true);
    assert_eq!(r["settings"]["separation_m"], 100.0);
    let conflicts = r["conflicts"].as_array().unwrap();
    assert_eq!(conflicts.len(), 1);
    let c = &conflicts[0];
    assert!(c["distance_m"].as_f64().unwrap() < 1e-3, "{c}");
    // B flies one speed (its v_max sets the ETA): only A can change, and it keeps its time.
    let fix = &c["resolution"];
    assert_eq!(fix["uav_id"], "A");
    assert!(fix["after_m"].as_f64().unwrap() >= 100.0);
    let a = &r["uavs"][0];
    assert_eq!(a["status"], "verified");
    assert_eq!(a["speed_profile"].as_array().unwrap().len(), 2);
    let arrival = a["arrival_s"].as_f64().unwrap();
    let target = a["target_arrival_s"].as_f64().unwrap();
    assert!((arrival - target).abs() < 1e-6);
    let closest = r["closest_approaches"][0]["lower_bound_m"]
        .as_f64()
        .unwrap();
    assert!(closest >= 100.0, "{closest}");
    let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(summary.contains("## Separation conflicts"), "{summary}");
    assert!(summary.contains("A flies"), "{summary}");
}

#[test]
fn a_pair_that_cannot_be_separated_is_named_with_where_when_and_how_much() {
    let (out, dir) = run("inseparable");
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    for part in [
        "UAVs A and B",
        "within 0.0 m",
        "117.9",
        "(7000, 7000)",
        "100.0 m short",
    ] {
        assert!(stderr.contains(part), "{part}: {stderr}");
    }
    let r = report(&dir);
    assert_eq!(r["outcome"]["verified"], false);
    assert_eq!(r["outcome"]["complete"], false);
    assert_eq!(r["outcome"]["separation_held"], false);
    let c = &r["conflicts"][0];
    assert!(c["resolution"].is_null());
    assert!((c["shortfall_m"].as_f64().unwrap() - 100.0).abs() < 1e-2);
    for u in r["uavs"].as_array().unwrap() {
        assert_eq!(u["status"], "not_verified");
    }
}

#[test]
fn one_unreachable_uav_leaves_the_others_planned_and_reported() {
    let (out, dir) = run("one-unreachable");
    let stderr = text(&out.stderr);
    let stdout = text(&out.stdout);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.contains("UAV C: planner RRT found no threat-free path"),
        "{stderr}"
    );
    assert!(stdout.contains("| C | FAILED (planning)"), "{stdout}");
    let r = report(&dir);
    assert_eq!(r["outcome"]["complete"], false);
    let planned: Vec<&str> = r["uavs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|u| u["uav_id"].as_str().unwrap())
        .collect();
    assert_eq!(planned, ["A", "B"]);
    for u in r["uavs"].as_array().unwrap() {
        assert_eq!(u["status"], "verified");
    }
    let failed = &r["failed_uavs"][0];
    assert_eq!(failed["uav_id"], "C");
    assert_eq!(failed["target_id"], "TC");
    assert_eq!(failed["status"], "failed");
    assert_eq!(failed["stage"], "planning");
    assert!(
        failed["cause"]
            .as_str()
            .unwrap()
            .contains("no threat-free path")
    );
    let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(summary.contains("## UAVs not planned"), "{summary}");
    // The picture of the others is drawn.
    assert!(dir.join("map.svg").exists());
}
