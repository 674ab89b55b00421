//! `sead plan`, `sead render` and `sead schema --report` as a user runs them: every output
//! file, the report against its schema, the same bytes from render, on 1 and 2 threads, and
//! each exit code.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::fixtures_dir;
use crate::raster::assert_renders;

/// A fresh, empty scratch directory for `name`.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("sead-it")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn sead_with(args: &[&str], threads: Option<&str>) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sead"));
    cmd.args(args).env("NO_COLOR", "1");
    if let Some(n) = threads {
        cmd.env("RAYON_NUM_THREADS", n);
    }
    cmd.output().unwrap()
}

fn sead(args: &[&str]) -> Output {
    sead_with(args, None)
}

fn paper() -> String {
    fixtures_dir()
        .join("scenarios/paper-sead.ron")
        .to_string_lossy()
        .into_owned()
}

/// The paper scenario with a small swarm (a fraction of a second to plan).
fn small_plan(out: &Path, extra: &[&str], threads: Option<&str>) -> Output {
    let paper = paper();
    let mut args = vec![
        "plan",
        paper.as_str(),
        "--population",
        "30",
        "--iterations",
        "30",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    sead_with(&args, threads)
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

const FILES: [&str; 11] = [
    "report.json",
    "timings.json",
    "trajectory.csv",
    "summary.md",
    "map.svg",
    "time-windows.svg",
    "speeds.svg",
    "dpl.svg",
    "eta-error.svg",
    "convergence.svg",
    "viewer.html",
];

const PICTURES: [&str; 6] = [
    "map.svg",
    "time-windows.svg",
    "speeds.svg",
    "dpl.svg",
    "eta-error.svg",
    "convergence.svg",
];

fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn plan_writes_every_output_and_render_redraws_the_same_pictures() {
    let dir = scratch("plan-all");
    let out = small_plan(&dir, &[], None);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("Wrote 11 files to"), "{stdout}");
    for name in FILES {
        assert!(dir.join(name).is_file(), "{name} missing");
    }
    let report: serde_json::Value = serde_json::from_str(&read(&dir, "report.json")).unwrap();
    let overrides = &report["settings"]["overrides"];
    assert_eq!(overrides[0]["option"], "--population");
    assert_eq!(report["settings"]["planner"]["iterations"], 30);
    for name in PICTURES {
        assert_renders(&format!("plan-{name}"), &read(&dir, name));
    }
    map_shows_the_mission(&read(&dir, "map.svg"));

    let again = scratch("render");
    let report_path = dir.join("report.json");
    let out = sead(&[
        "render",
        report_path.to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    for name in PICTURES.iter().chain(&["viewer.html"]) {
        assert!(
            read(&dir, name) == read(&again, name),
            "render changed {name}"
        );
    }
}

/// The map holds one flown path per UAV in its colour, one shape per threat, every target,
/// the legend, the axis titles and the scale bar.
fn map_shows_the_mission(map: &str) {
    for (i, colour) in sead_sim::chart::uav_colour_list(8).iter().enumerate() {
        let path = format!("fill=\"none\" stroke=\"{colour}\" stroke-width=\"2.2\"/>");
        assert_eq!(map.matches(&path).count(), 1, "UAV {}", i + 1);
    }
    let threat_shapes = ["<circle ", "<ellipse ", "<polygon "]
        .iter()
        .map(|tag| {
            map.split(tag)
                .skip(1)
                .filter(|rest| {
                    rest.split('>')
                        .next()
                        .is_some_and(|attrs| attrs.contains("fill=\"#f4a6a6\""))
                })
                .count()
        })
        .sum::<usize>();
    assert_eq!(threat_shapes, 20);
    assert_eq!(map.matches("<g class=\"target\"").count(), 4 + 1);
    for label in [
        "x (km, east)",
        "y (km, north)",
        "Legend",
        "10 km",
        "Tar1",
        "U8",
    ] {
        assert!(map.contains(&format!("data-text=\"{label}\"")), "{label}");
    }
    assert!(map.contains("class=\"scale-bar\""));
    assert!(!map.contains("<text"), "the map needs no font");
}

#[test]
fn the_report_validates_against_the_printed_schema() {
    let dir = scratch("schema");
    assert!(small_plan(&dir, &[], None).status.success());
    let out = sead(&["schema", "--report"]);
    assert!(out.status.success());
    let schema: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut schemas = boon::Schemas::new();
    let mut compiler = boon::Compiler::new();
    compiler.add_resource("urn:sead:report", schema).unwrap();
    let index = compiler.compile("urn:sead:report", &mut schemas).unwrap();
    let report: serde_json::Value = serde_json::from_str(&read(&dir, "report.json")).unwrap();
    if let Err(e) = schemas.validate(&report, index) {
        panic!("{e:#}");
    }
}

#[test]
fn the_report_is_byte_identical_on_one_and_two_threads() {
    let one = scratch("threads-1");
    let two = scratch("threads-2");
    assert!(small_plan(&one, &[], Some("1")).status.success());
    assert!(small_plan(&two, &[], Some("2")).status.success());
    assert!(read(&one, "report.json") == read(&two, "report.json"));
    assert!(read(&one, "trajectory.csv") == read(&two, "trajectory.csv"));
    assert!(read(&one, "map.svg") == read(&two, "map.svg"));
}

#[test]
fn format_json_prints_the_report_alone_and_writes_nothing() {
    let dir = scratch("json");
    let out = small_plan(&dir, &["--format", "json"], None);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["format_version"], 2);
    assert!(!dir.exists());
}

#[test]
fn each_exit_code_has_a_case() {
    let dir = scratch("exit-codes");
    // 1: an invalid scenario.
    let invalid = fixtures_dir().join("invalid/duplicate-uav-id.ron");
    let out = sead(&[
        "plan",
        invalid.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    // 2: a file that cannot be read, and a wrong command line.
    let out = sead(&["plan", "/nonexistent/scenario.ron"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("cannot read"));
    assert_eq!(sead(&["plan", "--planner", "astar"]).status.code(), Some(2));
    // 3: no feasible plan: a ring of overlapping discs walls the goal in (an RRT with 3
    // iterations gives up, and the reference fallback finds no way in either).
    let ring: String = (0..16)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 16.0;
            format!(
                "        Circle(center_m: ({:.1}, {:.1}), radius_m: 600.0),\n",
                38_000.0 + 1_500.0 * a.cos(),
                38_000.0 + 1_500.0 * a.sin()
            )
        })
        .collect();
    let walled = std::fs::read_to_string(fixtures_dir().join("scenarios/paper-table3.ron"))
        .unwrap()
        .replacen("    threats: [\n", &format!("    threats: [\n{ring}"), 1);
    std::fs::create_dir_all(&dir).unwrap();
    let table3 = dir.join("walled-goal.ron");
    std::fs::write(&table3, walled).unwrap();
    let out = sead(&[
        "plan",
        table3.to_str().unwrap(),
        "--planner",
        "Rrt",
        "--iterations",
        "3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", text(&out.stderr));
    // The feasibility checks find the walled-in goal before any planner runs.
    assert!(
        text(&out.stderr).contains("cannot be reached from the start"),
        "{}",
        text(&out.stderr)
    );
    // 3 also: two UAVs that no speed profile separates (fixtures/safety, tests/it/safety.rs);
    // and 1: rendezvous points reached at the same time closer than the separation.
    let out = small_plan(&dir, &["--min-separation-m", "5000"], None);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    assert!(text(&out.stderr).contains("closer than the separation 5000 m"));
    // 4 (planned, but a check of the final primitives or of the simulation failed) is the
    // safety net of independent verification: no fixture reaches it.
    // --help lists them.
    let help = text(&sead(&["plan", "--help"]).stdout);
    for code in ["0  ", "1  ", "2  ", "3  ", "4  "] {
        assert!(help.contains(&format!("\n  {code}")), "{help}");
    }
}
