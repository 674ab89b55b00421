//! `sead plan`: plan a mission and write its outputs, with a progress bar on a terminal.

use std::sync::Mutex;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};
use sead_ppg::PathObjective;
use sead_sim::pipeline::{PipelineError, PipelineOptions, Progress};
use sead_sim::run::{Overrides, RunError, RunOptions, default_output_dir, plan_run_observed};

use super::{Failure, error, read_source, stderr_is_terminal, write_outputs, wrote_line};
use crate::{Format, PlanArgs};

/// The progress bar: one step per UAV planned, then the later stages as its message.
struct Bar {
    bar: Option<ProgressBar>,
    started: Mutex<Instant>,
}

impl Bar {
    fn new(show: bool) -> Self {
        let bar = show.then(|| {
            let bar = ProgressBar::new(0);
            let style =
                ProgressStyle::with_template("{msg:24} [{bar:30}] {pos}/{len} UAVs {elapsed}")
                    .map(|s| s.progress_chars("=> "))
                    .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar.enable_steady_tick(Duration::from_millis(200));
            super::set_active_bar(Some(bar.clone()));
            bar
        });
        Self {
            bar,
            started: Mutex::new(Instant::now()),
        }
    }

    fn observe(&self, progress: Progress<'_>) {
        match progress {
            Progress::PlanningStarted { uavs } => {
                tracing::info!("planning {uavs} UAV{}", if uavs == 1 { "" } else { "s" });
                if let Some(bar) = &self.bar {
                    bar.set_length(uavs as u64);
                    bar.set_message("planning paths");
                }
            }
            Progress::UavPlanned { uav_id, ok } => {
                if ok {
                    tracing::info!("{uav_id}: flyable path planned");
                } else {
                    tracing::info!("{uav_id}: no flyable path");
                }
                if let Some(bar) = &self.bar {
                    bar.inc(1);
                }
            }
            Progress::Stage(stage) => {
                if let Ok(mut started) = self.started.lock() {
                    tracing::debug!(
                        "previous stage took {:.2} s",
                        started.elapsed().as_secs_f64()
                    );
                    *started = Instant::now();
                }
                tracing::info!("stage: {}", stage.name());
                if let Some(bar) = &self.bar {
                    bar.set_message(stage.name());
                }
            }
            _ => {}
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            super::set_active_bar(None);
            bar.finish_and_clear();
        }
    }
}

/// Plans the scenario of `args` and writes or prints its outputs.
pub fn plan(args: &PlanArgs, quiet: bool) -> Result<(), Failure> {
    let source = read_source(args.file.as_deref())?;
    let scenario = source.parse()?;
    let options = RunOptions {
        pipeline: PipelineOptions {
            simulation_step_s: args.step_s,
            swarm_objective: if args.polyline_objective {
                PathObjective::Polyline
            } else {
                PathObjective::DubinsChain
            },
        },
        overrides: Overrides {
            seed: args.seed,
            planner: args.planner,
            population: args.population,
            iterations: args.iterations,
            deadline_s: args.deadline_s,
        },
        min_separation_m: args.min_separation_m,
        earliest_arrival: args.earliest_arrival,
    };
    if let Ok(valid) = scenario.validate() {
        for warning in valid.unit_warnings() {
            tracing::warn!("{warning}");
        }
    }
    let bar = Bar::new(!quiet && stderr_is_terminal());
    let started = Instant::now();
    let run = plan_run_observed(&scenario, &source.file_name, &options, &|p| bar.observe(p));
    bar.finish();
    let run = match run {
        Ok(run) => run,
        Err(RunError::Invalid(errors)) => return Err(source.invalid(&errors)),
        Err(RunError::Pipeline(PipelineError::NoUavPlanned { failures })) => {
            for f in &failures {
                error(&failure_text(&f.error));
            }
            error(&format!(
                "planning failed: none of the {} UAVs could be planned",
                failures.len()
            ));
            return Err(Failure::Infeasible);
        }
        Err(RunError::Infeasible { errors, warnings }) => {
            for line in warnings.iter().chain(&errors) {
                eprintln!("{line}");
            }
            eprintln!(
                "error: {}: the mission is infeasible ({} error{}); nothing was planned",
                source.name,
                errors.len(),
                if errors.len() == 1 { "" } else { "s" }
            );
            return Err(Failure::Infeasible);
        }
        Err(RunError::Pipeline(e)) => {
            error(&failure_text(&e));
            return Err(Failure::Infeasible);
        }
        Err(e) => {
            error(&e.to_string());
            return Err(Failure::Infeasible);
        }
    };
    for warning in &run.warnings {
        eprintln!("{warning}");
    }
    let verified = run.report.outcome.verified;
    if args.format == Format::Json {
        print!("{}", run.report.to_json());
    } else {
        let files = run.output_files().map_err(|e| {
            error(&format!("the scenario cannot be drawn: {e}"));
            Failure::Invalid
        })?;
        let dir = args
            .out
            .clone()
            .unwrap_or_else(|| default_output_dir(&run.report.scenario.scenario.name));
        write_outputs(&dir, &files)?;
        if !quiet {
            print!("{}", run.plan);
            println!("Planned in {:.2} s", started.elapsed().as_secs_f64());
            println!("{}", wrote_line(&dir, &files));
        }
    }
    if run.plan.is_partial() {
        // The others are planned and written; every reason is named.
        for problem in run.plan.problems() {
            error(&cause_text(problem));
        }
        error(
            "no complete plan: the outputs hold the UAVs that were planned (report.json: failed_uavs, conflicts)",
        );
        return Err(Failure::Infeasible);
    }
    if verified {
        Ok(())
    } else {
        error("verification failed: see summary.md (or the report's checks)");
        Err(Failure::Verification)
    }
}

/// A planning error with its causes, one per line.
fn failure_text(e: &(dyn std::error::Error + 'static)) -> String {
    format!("planning failed: {}", cause_text(e))
}

/// An error with its causes, one per line.
fn cause_text(e: &(dyn std::error::Error + 'static)) -> String {
    let mut message = e.to_string();
    let mut source = e.source();
    while let Some(cause) = source {
        message.push_str(&format!("\n  caused by: {cause}"));
        source = cause.source();
    }
    message
}
