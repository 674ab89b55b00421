//! Bounded work (issue 13): the cases found from outside with extreme but schema-valid
//! files, each rejected with a clear message or run within its bounds.
//!
//! The time limits here detect hangs (a quadratic report took 94 s); they are generous and
//! measure nothing.

use std::time::{Duration, Instant};

use sead_sim::ScenarioError;
use sead_sim::error::MAX_REPORTED_PROBLEMS;
use sead_sim::run::{Overrides, RunError, RunOptions, plan_run};
use sead_sim::scenario::{paper_sead, parse_str};
use sead_sim::trajectory::{MAX_SAMPLES_PER_UAV, MAX_SAMPLES_TEAM};

use crate::fixtures_dir;

/// A hang, not a measurement: far above what any of these takes.
const HANG: Duration = Duration::from_secs(30);

/// A valid two-UAV scenario (from `fixtures/invalid/bad-arrival-offsets.ron` without its
/// arrival line), with `arrival` and `planner` spliced in.
fn small(arrival: &str, planner: &str) -> String {
    let text =
        std::fs::read_to_string(fixtures_dir().join("invalid/bad-arrival-offsets.ron")).unwrap();
    let line = "    arrival: Offsets(offsets_s: {\"U1\": -5.0, \"U7\": 10.0}),\n";
    assert!(text.contains(line));
    text.replace(
        line,
        &format!("    arrival: {arrival},\n    planner: {planner},\n"),
    )
}

fn problems_of(text: &str) -> sead_sim::ValidationErrors {
    match parse_str(text, "t.ron").map(|s| s.validate()) {
        Ok(Err(e)) => e,
        Ok(Ok(_)) => panic!("accepted"),
        Err(e) => panic!("does not parse: {e}"),
    }
}

#[test]
fn an_oversized_text_is_rejected_by_its_size_before_it_is_parsed() {
    // The fuzzer's first crash (fixtures/fuzz/README.md): one compact JSON line repeated
    // until the text was 127 MB; the span index's tokens took gigabytes.
    let line = serde_json::to_string(&paper_sead().unwrap()).unwrap();
    let text = line.repeat(sead_sim::scenario::MAX_SCENARIO_BYTES / line.len() + 1);
    let started = Instant::now();
    let Err(ScenarioError::Parse(problem)) = sead_sim::scenario::parse_json_str(&text, "big.json")
    else {
        panic!("accepted");
    };
    assert!(started.elapsed() < HANG);
    assert!(
        problem
            .to_string()
            .contains("more than the 8388608 bytes (8 MiB) allowed"),
        "{problem}"
    );
    // Just below the limit the text is parsed (and rejected for its trailing content), with
    // the span index's memory bounded.
    let text = line.repeat(sead_sim::scenario::MAX_SCENARIO_BYTES / line.len());
    assert!(matches!(
        sead_sim::scenario::parse_json_str(&text, "big.json"),
        Err(ScenarioError::Parse(_))
    ));
}

#[test]
fn the_small_scenario_is_valid() {
    let text = small("Simultaneous", "(population: 10, iterations: 10)");
    parse_str(&text, "t.ron").unwrap().validate().unwrap();
}

#[test]
fn huge_lists_are_rejected_at_once_with_their_count() {
    let uav = r#"(uav_id: "U", start: (position_m: (1.0, 1.0), heading_deg: 0.0), speed_range_mps: (50.0, 70.0), turn_rate_radps: 0.1),"#;
    let threat = "Circle(center_m: (5.0, 5.0), radius_m: 1.0),\n";
    let vertex = "(1.0, 2.0), ";
    for (list, text) in [
        (
            "uavs",
            format!(
                "(name: \"n\", area: (min_m: (0.0, 0.0), max_m: (9.0, 9.0)), uavs: [{}], targets: [])",
                uav.repeat(20_000)
            ),
        ),
        (
            "threats",
            format!(
                "(name: \"n\", area: (min_m: (0.0, 0.0), max_m: (9.0, 9.0)), uavs: [], targets: [], threats: [{}])",
                threat.repeat(50_000)
            ),
        ),
        (
            "threats[0].vertices_m",
            format!(
                "(name: \"n\", area: (min_m: (0.0, 0.0), max_m: (9.0, 9.0)), uavs: [], targets: [], threats: [Polygon(vertices_m: [{}])])",
                vertex.repeat(300_000)
            ),
        ),
    ] {
        let started = Instant::now();
        let errors = problems_of(&text);
        assert!(started.elapsed() < HANG, "{list}: {:?}", started.elapsed());
        assert!(
            errors.problems.iter().any(|p| p.field_path == list),
            "{list}: {errors}"
        );
        assert!(errors.to_string().contains("must be in ["), "{errors}");
    }
}

/// 1 000 threats with a negative radius, all on one line.
fn thousand_problems_on_one_line() -> String {
    let threats = "Circle(center_m: (5000.0, 5000.0), radius_m: -1.0), ".repeat(1000);
    small("Simultaneous", "()").replace("    threats: [\n", &format!("    threats: [{threats}\n"))
}

#[test]
fn a_thousand_problems_on_one_line_are_capped_in_the_message() {
    let errors = problems_of(&thousand_problems_on_one_line());
    assert_eq!(errors.problems.len(), 1000);
    let message = errors.to_string();
    assert_eq!(message.lines().count(), 1 + MAX_REPORTED_PROBLEMS + 1);
    assert!(message.ends_with("... and 950 more"), "{message}");
}

#[test]
fn out_of_range_messages_name_the_field_and_the_range() {
    let text = small(
        "Offsets(offsets_s: {\"U1\": 1e9})",
        "(population: 4294967295)",
    );
    let message = problems_of(&text).to_string();
    assert!(
        message.contains("t.ron:24:40: arrival.offsets_s.U1: must be in [0, 86400] s, got 1e9 s"),
        "{message}"
    );
    assert!(
        message.contains("planner.population: must be in [2, 10000], got 4294967295"),
        "{message}"
    );
}

#[test]
fn command_line_overrides_go_through_the_same_limits() {
    let scenario = paper_sead().unwrap();
    let mut options = RunOptions {
        overrides: Overrides {
            population: Some(u32::MAX),
            iterations: Some(u32::MAX),
            ..Overrides::default()
        },
        ..RunOptions::default()
    };
    options.pipeline.simulation_step_s = 1e-9;
    let Err(RunError::Invalid(errors)) = plan_run(&scenario, "paper-sead.ron", &options) else {
        panic!("accepted");
    };
    let message = errors.to_string();
    for expected in [
        "command line: --population: must be in [2, 10000], got 4294967295",
        "command line: --iterations: must be in [1, 100000], got 4294967295",
        "command line: --step-s: must be in [0.001, 3600] s, got 1e-9 s",
    ] {
        assert!(message.contains(expected), "{message}");
    }
}

#[test]
fn a_day_long_offset_at_the_finest_step_keeps_the_samples_capped() {
    let text = small(
        "Offsets(offsets_s: {\"U2\": 86400.0})",
        "(population: 10, iterations: 10)",
    );
    let scenario = parse_str(&text, "t.ron").unwrap();
    let mut options = RunOptions::default();
    options.pipeline.simulation_step_s = 1e-3;
    let run = plan_run(&scenario, "t.ron", &options)
        .unwrap_or_else(|e| panic!("{e}: {:?}", std::error::Error::source(&e)));
    let samples: Vec<usize> = run.flights.iter().map(Vec::len).collect();
    assert!(
        samples.iter().all(|&n| n <= MAX_SAMPLES_PER_UAV),
        "{samples:?}"
    );
    assert!(
        samples.iter().sum::<usize>() <= MAX_SAMPLES_TEAM,
        "{samples:?}"
    );
    // U2 flies a day: the step was coarsened, and the report says to what.
    let step_s = run.report.settings.simulation_step_s;
    assert!(step_s > 1e-3 && step_s < 1.0, "{step_s}");
    assert_eq!(run.plan.simulation.step_s, step_s);
    let last = run.flights[1].last().unwrap();
    assert_eq!(last.t_s, run.plan.schedule.uavs[1].arrival_s);
    assert!(run.plan.verified(), "{}", run.plan);
}

#[cfg(feature = "cli")]
mod cli {
    use std::process::{Command, Output};

    use super::*;

    fn sead_on(text: &str, name: &str, args: &[&str]) -> Output {
        let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sead-it/limits");
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join(name);
        std::fs::write(&file, text).unwrap();
        let mut full: Vec<&str> = args.to_vec();
        full.push(file.to_str().unwrap());
        Command::new(env!("CARGO_BIN_EXE_sead"))
            .args(&full)
            .env("NO_COLOR", "1")
            .output()
            .unwrap()
    }

    #[test]
    fn a_problem_beyond_column_65535_is_shown_without_a_panic() {
        let text =
            small("Simultaneous", "()").replace("turn_rate_radps: -0.1", "turn_rate_radps: 0.1");
        let text = text.replacen(
            "turn_rate_radps: 0.1)",
            &format!("{}turn_rate_radps: 1e300)", " ".repeat(70_000)),
            1,
        );
        let out = sead_on(&text, "wide.ron", &["check"]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert!(
            stderr.contains("wide.ron:8:70058: uavs[0].turn_rate_radps: must be in [0.001, 10] rad/s, got 1e300 rad/s"),
            "{stderr}"
        );
        // The snippet shows a window of the line, with its true line number.
        assert!(
            stderr.contains("[") && stderr.contains(" 8 │ …"),
            "{stderr}"
        );
        assert!(stderr.len() < 10_000, "{} bytes", stderr.len());
    }

    #[test]
    fn a_thousand_problems_on_one_line_print_quickly_and_briefly() {
        let started = Instant::now();
        let out = sead_on(&thousand_problems_on_one_line(), "many.ron", &["check"]);
        assert!(started.elapsed() < HANG, "{:?}", started.elapsed());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        assert!(stderr.contains("error: 1000 problems in"), "{stderr}");
        assert!(stderr.contains("... and 950 more problems in"), "{stderr}");
        assert!(stderr.len() < 200_000, "{} bytes", stderr.len());
    }

    #[test]
    fn a_tiny_step_and_huge_counts_on_the_command_line_are_rejected() {
        let text = small("Simultaneous", "()");
        let out = sead_on(
            &text,
            "small.ron",
            &[
                "plan",
                "-q",
                "--step-s",
                "1e-9",
                "--population",
                "4294967295",
            ],
        );
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        assert!(
            stderr.contains("--step-s: must be in [0.001, 3600] s, got 1e-9 s"),
            "{stderr}"
        );
        assert!(
            stderr.contains("--population: must be in [2, 10000], got 4294967295"),
            "{stderr}"
        );
    }
}

/// The edges of the airframe and offset limits: the slowest, tightest-turning UAV and the
/// fastest, widest-turning one, each arriving a day late. Before the limits, a turn rate of
/// 1e300 rad/s or an offset of 1e12 s ended in an internal path-continuity error; inside
/// them every plan verifies (or fails with a typed planning error, never an internal one).
#[test]
fn the_edges_of_the_limits_plan_and_verify() {
    for (speeds, turn_rate) in [
        ("(1.0, 1.0)", "10.0"),
        ("(1000.0, 1000.0)", "0.001"),
        ("(1.0, 1000.0)", "10.0"),
    ] {
        let text = small(
            "Offsets(offsets_s: {\"U2\": 86400.0})",
            "(population: 10, iterations: 10)",
        )
        .replacen(
            "speed_range_mps: (50.0, 70.0), turn_rate_radps: 0.1)",
            &format!("speed_range_mps: {speeds}, turn_rate_radps: {turn_rate})"),
            2,
        );
        let scenario = parse_str(&text, "t.ron").unwrap();
        match plan_run(&scenario, "t.ron", &RunOptions::default()) {
            Ok(run) => assert!(run.plan.verified(), "{speeds} {turn_rate}:\n{}", run.plan),
            Err(RunError::Pipeline(e)) => {
                let mut text = e.to_string();
                let mut source = std::error::Error::source(&e);
                while let Some(s) = source {
                    text.push_str(&format!(": {s}"));
                    source = s.source();
                }
                assert!(!text.contains("continu"), "{speeds} {turn_rate}: {text}");
                eprintln!("{speeds} {turn_rate}: {text}");
            }
            // The feasibility checks may reject an extreme airframe before planning (a turn
            // radius larger than the area boxes the start in): a clear answer, not a failure.
            Err(RunError::Infeasible { errors, .. }) => {
                eprintln!("{speeds} {turn_rate}: infeasible: {}", errors.join("; "));
            }
            Err(e) => panic!("{speeds} {turn_rate}: {e}"),
        }
    }
}
