//! The `sead` binary.

use std::process::{Command, Output};

use crate::fixtures_dir;

fn sead(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sead"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .unwrap()
}

#[test]
fn check_accepts_both_paper_fixtures_and_prints_a_summary() {
    for (name, uavs) in [("paper-sead.ron", "8 UAVs"), ("paper-table3.ron", "1 UAV:")] {
        let path = fixtures_dir().join("scenarios").join(name);
        let out = sead(&["check", path.to_str().unwrap()]);
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(stdout.contains(uavs), "{stdout}");
        assert!(stdout.contains("r_max m"), "{stdout}");
        assert!(stdout.contains("threats:"), "{stdout}");
        assert!(stdout.contains("planner: IbatsPpg"), "{stdout}");
    }
}

#[test]
fn check_of_a_missing_file_fails() {
    let out = sead(&["check", "/nonexistent/scenario.ron"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read"));
}

#[test]
fn check_shows_a_source_snippet() {
    let path = fixtures_dir().join("invalid/speed-range-reversed.ron");
    let out = sead(&["check", path.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("speed_range_mps: (80.0, 60.0)"), "{stderr}");
}

#[test]
fn schema_prints_json() {
    let out = sead(&["schema"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v.get("properties").is_some());
}

#[test]
fn plan_without_a_file_plans_the_embedded_paper_scenario() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sead-it/embedded");
    let out = sead(&["plan", "--out", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("paper-sead"), "{stdout}");
    assert!(stdout.contains("U8"), "{stdout}");
    assert!(
        stdout.contains("Verification: every path is continuous, threat-free"),
        "{stdout}"
    );
}

#[test]
fn bounds_prints_the_threat_free_dubins_windows() {
    let out = sead(&["bounds"]);
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("common arrival time"), "{stdout}");
}

#[test]
fn plan_with_a_file_plans_that_file() {
    let path = fixtures_dir().join("scenarios/paper-table3.ron");
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sead-it/table3");
    let out = sead(&[
        "plan",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("paper-table3"));
}

#[test]
fn check_renders_errors_at_non_ascii_text_without_panicking() {
    let path = std::env::temp_dir().join(format!("sead-non-ascii-{}.ron", std::process::id()));
    std::fs::write(
        &path,
        "(\n    name: \"é\",\n    ärea: (min_m: (0.0, 0.0)),\n)\n",
    )
    .unwrap();
    let out = sead(&["check", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains(".ron:3:5:"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn plan_of_a_geodetic_scenario_writes_the_exports_and_export_rewrites_them() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sead-it/geo");
    let _ = std::fs::remove_dir_all(&dir);
    let scenario = fixtures_dir().join("scenarios/paper-sead-geo.ron");
    let out = sead(&[
        "plan",
        scenario.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in [
        "U1.plan",
        "U8.plan",
        "U1.waypoints",
        "U8.waypoints",
        "mission.geojson",
        "mission.kml",
    ] {
        assert!(dir.join(name).is_file(), "{name} missing");
    }
    let again = dir.join("again");
    let report = dir.join("report.json");
    let out = sead(&[
        "export",
        report.to_str().unwrap(),
        "--format",
        "plan",
        "--format",
        "kml",
        "--out",
        again.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("Wrote 9 files"), "{stdout}");
    for name in ["U3.plan", "mission.kml"] {
        assert_eq!(
            std::fs::read(again.join(name)).unwrap(),
            std::fs::read(dir.join(name)).unwrap(),
            "{name}: sead export writes what sead plan wrote"
        );
    }
    assert!(!again.join("U3.waypoints").exists());
}

#[test]
fn export_of_a_report_without_an_origin_fails_and_says_why() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sead-it/no-origin");
    let table3 = fixtures_dir().join("scenarios/paper-table3.ron");
    let out = sead(&[
        "plan",
        table3.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "-q",
    ]);
    assert!(out.status.code().is_some_and(|c| c == 0 || c == 4));
    assert!(!dir.join("mission.kml").exists(), "no origin, no exports");
    let out = sead(&["export", dir.join("report.json").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("no `origin`"), "{stderr}");
    let out = sead(&["export", "/nonexistent/report.json"]);
    assert_eq!(out.status.code(), Some(2));
}
