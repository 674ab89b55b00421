//! The mission report: built from a planned mission, deterministic, valid against its own
//! JSON schema, and enough to redraw every chart.

use std::sync::OnceLock;

use sead_sim::outputs::{charts, data_files, summary_markdown};
use sead_sim::pipeline::{PipelineOptions, plan_mission};
use sead_sim::report::{
    FORMAT_VERSION, ManeuverReport, Override, PathPiece, Report, ReportInput, Timings, UavTiming,
    json_schema, report_from_plan, scenario_sha256,
};
use sead_sim::scenario::{self, Scenario};
use sead_sim::trajectory::FlightSample;

use crate::raster::assert_renders;

/// The paper scenario with a small swarm, so that planning it takes a moment.
fn small_paper() -> Scenario {
    let mut s = scenario::paper_sead().unwrap();
    s.planner.population = 40;
    s.planner.iterations = 40;
    s
}

fn build(threads: usize) -> (Report, Vec<Vec<FlightSample>>) {
    let source = small_paper();
    let valid = source.validate().unwrap();
    let options = PipelineOptions::default();
    let plan = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| plan_mission(&valid, &options))
        .unwrap();
    let overrides = [Override {
        option: "--population".into(),
        value: "40".into(),
    }];
    report_from_plan(&ReportInput {
        source: &source,
        source_name: "paper-sead.ron",
        scenario: &valid,
        options: &options,
        overrides: &overrides,
        plan: &plan,
    })
}

fn planned() -> &'static (Report, Vec<Vec<FlightSample>>) {
    static PLANNED: OnceLock<(Report, Vec<Vec<FlightSample>>)> = OnceLock::new();
    PLANNED.get_or_init(|| build(2))
}

#[test]
fn the_report_describes_every_uav_and_pair() {
    let (report, flights) = planned();
    assert_eq!(report.format_version, FORMAT_VERSION);
    assert_eq!(report.uavs.len(), 8);
    assert_eq!(report.closest_approaches.len(), 8 * 7 / 2);
    assert_eq!(report.scenario.sha256, scenario_sha256(&small_paper()));
    assert_eq!(report.scenario.sha256.len(), 64);
    assert_eq!(report.settings.planner.population, 40);
    assert_eq!(report.settings.overrides[0].option, "--population");
    for (u, samples) in report.uavs.iter().zip(flights) {
        assert_eq!(u.check.samples, samples.len(), "{}", u.uav_id);
        // The pieces are continuous in time: each starts when the previous one ends.
        let mut t = 0.0;
        let speed = u.speed_profile[0].speed_mps;
        for piece in &u.path {
            let (start, length) = match *piece {
                PathPiece::Segment {
                    start_time_s,
                    length_m,
                    ..
                }
                | PathPiece::Arc {
                    start_time_s,
                    length_m,
                    ..
                } => (start_time_s, length_m),
            };
            assert!((start - t).abs() < 1e-6, "{}: {start} vs {t}", u.uav_id);
            t = start + length / speed;
        }
        assert!((t - u.arrival_s).abs() < 1e-6);
        let extra = match u.maneuver {
            ManeuverReport::SpeedControl { .. } => 0.0,
            ManeuverReport::Circling { extra_length_m, .. }
            | ManeuverReport::Detour { extra_length_m, .. } => extra_length_m,
        };
        assert!((u.dpl_after_m - u.dpl_before_m - extra).abs() < 1e-3);
        assert!(u.time_window.t_min_s <= u.time_window.t_max_s);
        // 40 iterations: the initial best and one value per iteration, never increasing.
        let history = &u.statistics.best_fitness_per_iteration;
        assert_eq!(history.len(), 41, "{}", u.uav_id);
        assert!(history.windows(2).all(|w| w[1] <= w[0]));
        let clearance = u.min_clearance.unwrap();
        assert!(clearance.time_s <= u.arrival_s);
    }
}

#[test]
fn the_report_round_trips_and_is_the_same_on_one_and_two_threads() {
    let (report, _) = planned();
    let text = report.to_json();
    assert!(text.ends_with("}\n"));
    let read = Report::from_json(&text).unwrap();
    assert!(&read == report, "the report read back differs");
    assert!(read.to_json() == text);
    assert!(
        build(1).0.to_json() == text,
        "1 thread gives another report"
    );
    let other_version = text.replacen(
        &format!("\"format_version\": {FORMAT_VERSION}"),
        "\"format_version\": 999",
        1,
    );
    let e = Report::from_json(&other_version).unwrap_err();
    assert!(e.to_string().contains("999"), "{e}");
}

#[test]
fn the_report_validates_against_its_schema() {
    let (report, _) = planned();
    let schema: serde_json::Value = serde_json::from_str(&json_schema()).unwrap();
    let mut schemas = boon::Schemas::new();
    let mut compiler = boon::Compiler::new();
    compiler
        .add_resource("urn:sead:report.schema.json", schema)
        .unwrap();
    let index = compiler
        .compile("urn:sead:report.schema.json", &mut schemas)
        .unwrap();
    let instance: serde_json::Value = serde_json::from_str(&report.to_json()).unwrap();
    if let Err(e) = schemas.validate(&instance, index) {
        panic!("{e:#}");
    }
    // And the schema is not vacuous: a report without its UAVs is rejected.
    let mut broken = instance.clone();
    broken.as_object_mut().unwrap().remove("uavs");
    assert!(schemas.validate(&broken, index).is_err());
}

#[test]
fn every_chart_of_the_report_renders_and_shows_each_uav() {
    let (report, _) = planned();
    let files = charts(report);
    let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "time-windows.svg",
            "speeds.svg",
            "dpl.svg",
            "eta-error.svg",
            "convergence.svg"
        ]
    );
    for f in &files {
        assert_renders(&format!("report-{}", f.name), &f.contents);
        for u in &report.uavs {
            let attribute = if f.name == "convergence.svg" {
                "data-series"
            } else {
                "data-uav"
            };
            let needle = format!("{attribute}=\"{}\"", u.uav_id);
            assert!(f.contents.contains(&needle), "{}: no {}", f.name, u.uav_id);
        }
        assert!(f.contents.contains("class=\"legend\""), "{}", f.name);
        if f.name != "convergence.svg" {
            assert!(f.contents.contains("data-text=\"UAV\""), "{}", f.name);
        }
    }
    // The same report gives the same bytes.
    assert!(charts(report) == files);
}

#[test]
fn the_data_files_hold_the_table_and_the_samples() {
    let (report, flights) = planned();
    let timings = Timings {
        format_version: FORMAT_VERSION,
        total_s: 1.0,
        uavs: vec![UavTiming {
            uav_id: "U1".into(),
            planning_s: 0.5,
        }],
    };
    let files = data_files(report, &timings, flights);
    let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "report.json",
            "timings.json",
            "trajectory.csv",
            "summary.md"
        ]
    );
    let csv = &files[2].contents;
    let samples: usize = flights.iter().map(Vec::len).sum();
    assert_eq!(csv.lines().count(), samples + 1);
    assert!(csv.starts_with("uav_id,t_s,x_m,y_m,heading_rad,speed_mps\nU1,0.000,"));
    let summary = summary_markdown(report);
    assert!(summary.contains("| UAV | DPL km | control way | maneuver distance km |"));
    for u in &report.uavs {
        assert!(summary.contains(&format!("| {} | ", u.uav_id)));
    }
    assert!(summary.contains("Closest approach between two UAVs"));
    assert!(!summary.contains("e0"), "{summary}");
}
