//! One `sead plan` run as a library call: command-line overrides applied to a scenario, the
//! mission planned, and every output file built.
//!
//! ```no_run
//! use sead_sim::run::{Overrides, RunOptions, plan_run};
//! use sead_sim::scenario::paper_sead;
//!
//! let scenario = paper_sead()?;
//! let options = RunOptions {
//!     overrides: Overrides { seed: Some(7), ..Overrides::default() },
//!     ..RunOptions::default()
//! };
//! let run = plan_run(&scenario, "paper-sead.ron", &options)?;
//! assert_eq!(run.report.settings.planner.seed, 7);
//! for file in run.output_files()? {
//!     println!("{}: {} bytes", file.name, file.contents.len());
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use sead_ppg::PlannerKind;

use crate::ValidationErrors;
use crate::error::{Problem, ProblemKind};
use crate::feasibility::check_feasibility;
use crate::map::map_svg;
use crate::outputs::{OutputFile, charts, data_files, geodetic_exports};
use crate::pipeline::{
    MissionPlan, PipelineError, PipelineOptions, Progress, plan_mission_excluding,
};
use crate::report::{
    FORMAT_VERSION, Override, Report, ReportInput, Timings, UavTiming, report_from_plan,
};
use crate::scenario::limits;
use crate::scenario::{PlannerSettings, Scenario};
use crate::trajectory::FlightSample;

/// Planner settings given on the command line, replacing the scenario's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Overrides {
    /// `--seed`: the master seed.
    pub seed: Option<u64>,
    /// `--planner`: the planner.
    pub planner: Option<PlannerKind>,
    /// `--population`: the swarm population.
    pub population: Option<u32>,
    /// `--iterations`: the swarm iterations, or the RRT family's iterations.
    pub iterations: Option<u32>,
    /// `--deadline-s`: the planning deadline, seconds (`planner.deadline_s`).
    pub deadline_s: Option<f64>,
}

impl Overrides {
    /// Applies the overrides to `settings` and lists them as the report records them.
    /// `--iterations` sets the swarm iterations for a swarm planner and the RRT iterations
    /// otherwise (the planner after `--planner`).
    pub fn apply(&self, settings: &mut PlannerSettings) -> Vec<Override> {
        let mut applied = Vec::new();
        let mut record = |option: &str, value: String| {
            applied.push(Override {
                option: option.to_owned(),
                value,
            });
        };
        if let Some(kind) = self.planner {
            settings.method = kind;
            record("--planner", kind.name().to_owned());
        }
        if let Some(seed) = self.seed {
            settings.seed = seed;
            record("--seed", seed.to_string());
        }
        if let Some(population) = self.population {
            settings.population = population;
            record("--population", population.to_string());
        }
        if let Some(iterations) = self.iterations {
            if settings.method.is_swarm() {
                settings.iterations = iterations;
            } else {
                settings.rrt.iterations = iterations;
            }
            record("--iterations", iterations.to_string());
        }
        if let Some(deadline_s) = self.deadline_s {
            settings.deadline_s = Some(deadline_s);
            record("--deadline-s", deadline_s.to_string());
        }
        applied
    }
}

/// The planner named `name`: its scenario name (`IbatsPpg`) or its display name
/// (`IBats-PPG`), any case.
pub fn planner_by_name(name: &str) -> Option<PlannerKind> {
    PlannerKind::ALL.into_iter().find(|k| {
        k.name().eq_ignore_ascii_case(name) || k.display_name().eq_ignore_ascii_case(name)
    })
}

/// How to run: the pipeline's options, the overrides and the extra checks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunOptions {
    /// The pipeline's options.
    pub pipeline: PipelineOptions,
    /// Planner settings replacing the scenario's.
    pub overrides: Overrides,
    /// `--min-separation-m`: replaces the scenario's `separation_m`, the distance every pair
    /// of flying UAVs keeps, metres (recorded as an override).
    pub min_separation_m: Option<f64>,
    /// `--earliest-arrival`: keep the earliest common arrival (sets the scenario's
    /// `earliest_arrival`; recorded as an override).
    pub earliest_arrival: bool,
}

/// Why a run did not produce a mission.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RunError {
    /// The scenario, after the overrides, is invalid.
    #[error("the scenario is invalid")]
    Invalid(#[source] ValidationErrors),
    /// No mission was found (a UAV's failure alone leaves a partial [`PlanRun`] instead).
    #[error("planning failed")]
    Pipeline(#[source] PipelineError),
    /// The feasibility checks before planning failed ([`check_feasibility`]): no swarm ran.
    #[error("the mission is infeasible:\n{}", errors.join("\n"))]
    Infeasible {
        /// Every error found, in words (`error: U1: ...`).
        errors: Vec<String>,
        /// Every warning found, in words.
        warnings: Vec<String>,
    },
}

/// A planned mission and its report.
#[derive(Clone, Debug)]
pub struct PlanRun {
    /// The mission as the pipeline returned it.
    pub plan: MissionPlan,
    /// Its report (`report.json`).
    pub report: Report,
    /// Wall-clock times (`timings.json`).
    pub timings: Timings,
    /// Every UAV's simulated samples, scenario order (`trajectory.csv`).
    pub flights: Vec<Vec<FlightSample>>,
    /// The warnings of the feasibility checks before planning, in words.
    pub warnings: Vec<String>,
}

impl PlanRun {
    /// Every file of the output directory: the data files, then the pictures.
    ///
    /// # Errors
    /// As [`pictures`].
    pub fn output_files(&self) -> Result<Vec<OutputFile>, ValidationErrors> {
        let mut files = data_files(&self.report, &self.timings, &self.flights);
        files.extend(pictures(&self.report)?);
        files.extend(geodetic_exports(&self.report)?);
        Ok(files)
    }
}

/// Every picture of a report (what `sead render` draws: `map.svg`, the charts and
/// `viewer.html`), from the report alone.
///
/// # Errors
/// The report's scenario is invalid (a report edited by hand, or from another version).
pub fn pictures(report: &Report) -> Result<Vec<OutputFile>, ValidationErrors> {
    let scenario = report.scenario.scenario.validate()?;
    let mut files = vec![OutputFile {
        name: "map.svg".to_owned(),
        contents: map_svg(report, &scenario),
    }];
    files.extend(charts(report));
    files.push(crate::viewer::viewer_file(report));
    Ok(files)
}

/// The name command-line problems go by (they have no line and column).
pub const COMMAND_LINE: &str = "command line";

/// Checks the command-line settings against the scenario limits
/// ([`crate::scenario::limits`]): `--population`, `--iterations` (the swarm's or the RRT
/// family's, for the planner in `settings`) and `--step-s`.
///
/// # Errors
/// [`ValidationErrors`] naming each option out of range, with the allowed range.
pub fn check_command_line(
    options: &RunOptions,
    settings: &PlannerSettings,
) -> Result<(), ValidationErrors> {
    let mut problems = Vec::new();
    let mut push = |option: &str, kind: ProblemKind| {
        problems.push(Problem {
            origin_name: COMMAND_LINE.to_owned(),
            field_path: option.to_owned(),
            location: None,
            kind,
        });
    };
    let o = &options.overrides;
    if let Some(population) = o.population
        && !limits::POPULATION.contains(population.into())
    {
        push(
            "--population",
            limits::POPULATION.problem(population.into()),
        );
    }
    if let Some(iterations) = o.iterations {
        let limit = if settings.method.is_swarm() {
            limits::ITERATIONS
        } else {
            limits::RRT_ITERATIONS
        };
        if !limit.contains(iterations.into()) {
            push("--iterations", limit.problem(iterations.into()));
        }
    }
    let step_s = options.pipeline.simulation_step_s;
    if !limits::SIMULATION_STEP_S.contains(step_s) {
        push("--step-s", limits::SIMULATION_STEP_S.problem(step_s));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(ValidationErrors {
            origin_name: COMMAND_LINE.to_owned(),
            problems,
        })
    }
}

/// Plans `source` (read from `source_name`) with `overrides` applied.
///
/// # Errors
/// [`RunError::Invalid`] when the scenario with its overrides is invalid or a command-line
/// setting is out of range ([`check_command_line`]),
/// [`RunError::Pipeline`] when no mission could be planned.
pub fn plan_run(
    source: &Scenario,
    source_name: &str,
    options: &RunOptions,
) -> Result<PlanRun, RunError> {
    plan_run_observed(source, source_name, options, &|_| {})
}

/// [`plan_run`], telling `observer` how the pipeline progresses.
///
/// # Errors
/// As [`plan_run`].
pub fn plan_run_observed(
    source: &Scenario,
    source_name: &str,
    options: &RunOptions,
    observer: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<PlanRun, RunError> {
    let mut planned = source.clone();
    let mut applied = options.overrides.apply(&mut planned.planner);
    if let Some(separation_m) = options.min_separation_m {
        planned.separation_m = Some(separation_m);
        applied.push(Override {
            option: "--min-separation-m".to_owned(),
            value: separation_m.to_string(),
        });
    }
    if options.earliest_arrival {
        planned.earliest_arrival = true;
        applied.push(Override {
            option: "--earliest-arrival".to_owned(),
            value: "true".to_owned(),
        });
    }
    check_command_line(options, &planned.planner).map_err(RunError::Invalid)?;
    let valid = planned.validate().map_err(RunError::Invalid)?;
    let started = Instant::now();
    let feasibility = check_feasibility(&valid);
    let text = |f: &crate::feasibility::Finding| f.text(&valid);
    let warnings: Vec<String> = feasibility.warnings().map(text).collect();
    // A finding about one UAV excludes that UAV (the others are planned and reported); a
    // finding about the fleet, or UAVs none of which could be planned, stop here.
    let mut excluded: BTreeMap<String, String> = BTreeMap::new();
    let mut fleet_wide = false;
    for finding in feasibility.errors() {
        match finding.uav_id() {
            Some(uav_id) => {
                let entry = excluded.entry(uav_id.to_owned()).or_default();
                if !entry.is_empty() {
                    entry.push_str("; ");
                }
                let words = text(finding);
                entry.push_str(words.strip_prefix("error: ").unwrap_or(&words));
            }
            None => fleet_wide = true,
        }
    }
    if fleet_wide || excluded.len() == valid.uavs().len() {
        return Err(RunError::Infeasible {
            errors: feasibility.errors().map(text).collect(),
            warnings,
        });
    }
    let plan = plan_mission_excluding(&valid, &options.pipeline, &excluded, observer)
        .map_err(RunError::Pipeline)?;
    let total_s = started.elapsed().as_secs_f64();
    let (report, flights) = report_from_plan(&ReportInput {
        source,
        source_name,
        scenario: &valid,
        options: &options.pipeline,
        overrides: &applied,
        plan: &plan,
    });
    let timings = Timings {
        format_version: FORMAT_VERSION,
        total_s,
        uavs: plan
            .paths
            .iter()
            .map(|p| UavTiming {
                uav_id: p.uav_id.clone(),
                planning_s: p.stats.elapsed.as_secs_f64(),
            })
            .collect(),
    };
    Ok(PlanRun {
        plan,
        report,
        timings,
        flights,
        warnings,
    })
}

/// The default output directory of a scenario: `sead-out/<name>`, the name reduced to
/// letters, digits, `-`, `_` and `.` (anything else becomes `_`).
pub fn default_output_dir(scenario_name: &str) -> PathBuf {
    let safe: String = scenario_name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    let safe = if safe.is_empty() || safe.chars().all(|c| c == '.') {
        "scenario".to_owned()
    } else {
        safe
    };
    PathBuf::from("sead-out").join(safe)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_replace_the_settings_and_are_recorded_in_order() {
        let mut settings = PlannerSettings::default();
        let applied = Overrides {
            seed: Some(9),
            planner: Some(PlannerKind::Rrt),
            population: None,
            iterations: Some(77),
            deadline_s: Some(0.25),
        }
        .apply(&mut settings);
        assert_eq!(settings.seed, 9);
        assert_eq!(settings.deadline_s, Some(0.25));
        assert_eq!(settings.method, PlannerKind::Rrt);
        assert_eq!(settings.rrt.iterations, 77);
        assert_eq!(settings.iterations, PlannerSettings::default().iterations);
        let options: Vec<&str> = applied.iter().map(|o| o.option.as_str()).collect();
        assert_eq!(
            options,
            ["--planner", "--seed", "--iterations", "--deadline-s"]
        );
        assert_eq!(applied[0].value, "Rrt");
    }

    #[test]
    fn planners_are_found_by_either_name() {
        assert_eq!(planner_by_name("ibats-ppg"), Some(PlannerKind::IbatsPpg));
        assert_eq!(planner_by_name("RrtStar"), Some(PlannerKind::RrtStar));
        assert_eq!(planner_by_name("astar"), None);
    }

    #[test]
    fn output_directories_are_safe_names() {
        assert_eq!(
            default_output_dir("paper-sead"),
            PathBuf::from("sead-out/paper-sead")
        );
        assert_eq!(default_output_dir("a/b c"), PathBuf::from("sead-out/a_b_c"));
        assert_eq!(default_output_dir(".."), PathBuf::from("sead-out/scenario"));
    }
}
