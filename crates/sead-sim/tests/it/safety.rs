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
    run_file(&format!("safety/{fixture}.ron"), &[])
}

/// `sead plan` on the fixture `name` (a path under `fixtures/`) with `extra` options.
fn run_file(name: &str, extra: &[&str]) -> (Output, PathBuf) {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("sead-it-safety")
        .join(name.replace(['/', '.'], "-"))
        .join(extra.join(""));
    let _ = std::fs::remove_dir_all(&dir);
    let file = fixtures_dir().join(name);
    let out = Command::new(env!("CARGO_BIN_EXE_sead"))
        .args([
            "plan",
            file.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ])
        .args(extra)
        .env("NO_COLOR", "1")
        .output()
        .unwrap();
    (out, dir)
}

/// The stdout of a run that exited with 0 (both streams shown when it did not).
fn succeeded(out: &Output) -> String {
    let stdout = text(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}\n{}",
        text(&out.stderr)
    );
    stdout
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
    let stdout = succeeded(&out);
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
fn a_delayed_arrival_is_stated_in_stdout_summary_and_report_and_can_be_forbidden() {
    let (out, dir) = run_file("study/separation-arrival-delay.ron", &[]);
    let stdout = succeeded(&out);
    let said = "arrival delayed by 40 s (reference 351.2 s instead of the earliest 311.2 s) to \
                separate U5/U7";
    assert!(stdout.contains(&format!("Separation: {said}")), "{stdout}");
    let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(
        summary.contains(&format!("Separation: {said}.")),
        "{summary}"
    );
    let r = report(&dir);
    let delay = &r["outcome"]["arrival_delay"];
    assert_eq!(delay["delay_s"], 40.0);
    assert_eq!(delay["pairs"][0][0], "U5");
    assert_eq!(delay["pairs"][0][1], "U7");
    assert_eq!(delay["action"], said);
    let reference = r["outcome"]["reference_time_s"].as_f64().unwrap();
    let earliest = delay["earliest_time_s"].as_f64().unwrap();
    assert!((reference - earliest - 40.0).abs() < 1e-9);
    let (out, dir) = run_file(
        "study/separation-arrival-delay.ron",
        &["--earliest-arrival"],
    );
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("UAVs U5 and U7"), "{stderr}");
    let r = report(&dir);
    assert!(
        r["outcome"].get("arrival_delay").is_none(),
        "{}",
        r["outcome"]
    );
    let overrides = r["settings"]["overrides"].as_array().unwrap();
    assert!(
        overrides
            .iter()
            .any(|o| o["option"] == "--earliest-arrival"),
        "{overrides:?}"
    );
}

#[test]
fn one_unreachable_uav_leaves_the_others_planned_and_reported() {
    let (out, dir) = run("one-unreachable");
    let stderr = text(&out.stderr);
    let stdout = text(&out.stdout);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    // The feasibility checks find C walled in: no planner runs for it.
    assert!(
        stderr.contains("C: the rendezvous point cannot be reached from the start"),
        "{stderr}"
    );
    assert!(stdout.contains("| C | FAILED (feasibility)"), "{stdout}");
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
    assert_eq!(failed["stage"], "feasibility");
    assert!(
        failed["cause"]
            .as_str()
            .unwrap()
            .contains("walled in by threats[0] (circle)")
    );
    let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(summary.contains("## UAVs not planned"), "{summary}");
    // The picture of the others is drawn.
    assert!(dir.join("map.svg").exists());
}

#[test]
fn a_head_on_pair_is_resolved_by_a_holding_loop_and_reported() {
    let (out, dir) = run("head-on");
    let stdout = succeeded(&out);
    assert!(stdout.contains("resolved: A holds: 1"), "{stdout}");
    let r = report(&dir);
    assert_eq!(r["outcome"]["verified"], true);
    let conflicts = r["conflicts"].as_array().unwrap();
    assert_eq!(conflicts.len(), 1);
    let fix = &conflicts[0]["resolution"];
    assert_eq!(fix["uav_id"], "A");
    let held = &fix["holding_loop"];
    assert_eq!(held["loops"], 1);
    // r_max = v_max / omega = 80 / 0.5.
    assert!(held["radius_m"].as_f64().unwrap() >= 160.0, "{held}");
    assert!(fix["action"].as_str().unwrap().contains("holds"), "{fix}");
    assert!(fix["after_m"].as_f64().unwrap() >= 100.0);
    let a = &r["uavs"][0];
    let arrival = a["arrival_s"].as_f64().unwrap();
    let target = a["target_arrival_s"].as_f64().unwrap();
    assert!((arrival - target).abs() < 1e-6);
    let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(summary.contains("A holds: 1"), "{summary}");
}

#[test]
fn a_layer_separation_applies_to_its_pair() {
    let (out, dir) = run("layers");
    let stdout = succeeded(&out);
    assert!(stdout.contains("separation 30 m kept"), "{stdout}");
    let r = report(&dir);
    assert_eq!(r["outcome"]["verified"], true);
    let c = &r["closest_approaches"][0];
    assert_eq!(c["separation_m"], 30.0);
    let d = c["lower_bound_m"].as_f64().unwrap();
    assert!((30.0..100.0).contains(&d), "{d}");
    assert_eq!(r["settings"]["separation_layers"][0]["separation_m"], 30.0);
}

#[test]
fn without_its_layer_rule_the_layered_pair_cannot_be_separated() {
    let file = fixtures_dir().join("safety/layers.ron");
    let mut s = sead_sim::scenario::load_file(&file).unwrap();
    s.separation_layers.clear();
    // At their earliest arrival: 5 s later both fixed-speed UAVs detour and are separated.
    s.earliest_arrival = true;
    let valid = s.validate().unwrap();
    let plan = sead_sim::pipeline::plan_mission(&valid, &Default::default()).unwrap();
    assert!(!plan.separation.held());
}

#[test]
fn bad_layer_rules_are_rejected_with_their_field() {
    let file = fixtures_dir().join("safety/layers.ron");
    let mut s = sead_sim::scenario::load_file(&file).unwrap();
    let rule = s.separation_layers[0].clone();
    let mut unknown = rule.clone();
    unknown.altitudes_m = [120.0, 150.0];
    let mut negative = rule.clone();
    negative.altitudes_m = [120.0, 120.0];
    negative.separation_m = -1.0;
    let mut twice = rule.clone();
    twice.altitudes_m = [180.0, 120.0];
    s.separation_layers = vec![rule, unknown, negative, twice];
    let e = s.validate().unwrap_err().to_string();
    for part in [
        "separation_layers[1].altitudes_m[1]: no UAV flies at altitude 150 m (the UAVs' altitudes: 120, 180)",
        "separation_layers[2].separation_m: must be zero or positive, got -1 m",
        "separation_layers[3].altitudes_m: this pair of layers is given twice (first at separation_layers[0])",
    ] {
        assert!(e.contains(part), "{part}\n{e}");
    }
}
