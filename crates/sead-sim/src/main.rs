//! The `sead` command: check, describe and plan SEAD scenarios.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Multi-UAV spatiotemporal cooperative path planning for SEAD missions.
#[derive(Debug, Parser)]
#[command(name = "sead", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate a scenario file and print its summary, or every problem found.
    Check {
        /// The scenario file (RON).
        file: PathBuf,
    },
    /// Print the JSON schema of the scenario format.
    Schema,
    /// Plan, coordinate, verify and simulate a mission (default: the embedded paper scenario).
    Plan {
        /// The scenario file (RON); omit to plan the embedded paper scenario.
        file: Option<PathBuf>,
        /// Time step of the flight simulation, seconds.
        #[arg(long, default_value_t = 0.5)]
        step_s: f64,
        /// Optimise the waypoint polyline as the paper does (Eq. 15) instead of the smoothed
        /// Dubins path; smoothing may then enter a threat, which is reported as an error.
        #[arg(long)]
        polyline_objective: bool,
    },
    /// Print each UAV's threat-free Dubins bound and flight-time window (no planning).
    Bounds {
        /// The scenario file (RON); omit for the embedded paper scenario.
        file: Option<PathBuf>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match sead_sim_cli::run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}

mod sead_sim_cli {
    use std::path::Path;
    use std::process::ExitCode;

    use std::time::Instant;

    use miette::{LabeledSpan, NamedSource, Report};
    use sead_ppg::PathObjective;
    use sead_sim::bounds::dubins_bounds;
    use sead_sim::pipeline::{PipelineOptions, plan_mission};
    use sead_sim::scenario::{self, PAPER_SEAD_NAME, PAPER_SEAD_RON, ValidScenario};
    use sead_sim::summary::Summary;
    use sead_sim::{Problem, ScenarioError};

    use super::Command;

    pub(super) fn run(command: Command) -> Result<(), ExitCode> {
        match command {
            Command::Check { file } => {
                let valid = load(&file)?;
                print!("{}", Summary(&valid));
                println!("ok: {} is valid", valid.origin_name());
                Ok(())
            }
            Command::Schema => {
                println!("{}", scenario::json_schema());
                Ok(())
            }
            Command::Plan {
                file,
                step_s,
                polyline_objective,
            } => {
                let valid = load_or_default(file.as_deref())?;
                let options = PipelineOptions {
                    simulation_step_s: step_s,
                    swarm_objective: if polyline_objective {
                        PathObjective::Polyline
                    } else {
                        PathObjective::DubinsChain
                    },
                };
                let started = Instant::now();
                match plan_mission(&valid, &options) {
                    Ok(mission) => {
                        print!("{mission}");
                        println!("Planned in {:.2} s", started.elapsed().as_secs_f64());
                        if mission.verified() {
                            Ok(())
                        } else {
                            Err(ExitCode::FAILURE)
                        }
                    }
                    Err(e) => {
                        let mut message = format!("planning failed: {e}");
                        let mut source = std::error::Error::source(&e);
                        while let Some(cause) = source {
                            message.push_str(&format!("\n  caused by: {cause}"));
                            source = cause.source();
                        }
                        eprintln!("{:?}", Report::msg(message));
                        Err(ExitCode::FAILURE)
                    }
                }
            }
            Command::Bounds { file } => {
                let valid = load_or_default(file.as_deref())?;
                match dubins_bounds(&valid) {
                    Ok(p) => {
                        print!("{p}");
                        Ok(())
                    }
                    Err(e) => {
                        eprintln!("{:?}", Report::msg(format!("planning failed: {e}")));
                        Err(ExitCode::FAILURE)
                    }
                }
            }
        }
    }

    fn load_or_default(file: Option<&Path>) -> Result<ValidScenario, ExitCode> {
        match file {
            Some(file) => load(file),
            None => validate_text(PAPER_SEAD_RON, PAPER_SEAD_NAME),
        }
    }

    fn load(file: &Path) -> Result<ValidScenario, ExitCode> {
        let name = file.display().to_string();
        match std::fs::read_to_string(file) {
            Ok(text) => validate_text(&text, &name),
            Err(e) => {
                let report = Report::msg(format!("cannot read scenario file {name}: {e}"));
                eprintln!("{report:?}");
                Err(ExitCode::from(2))
            }
        }
    }

    fn validate_text(text: &str, name: &str) -> Result<ValidScenario, ExitCode> {
        let result =
            scenario::parse_str(text, name).and_then(|s| s.validate().map_err(ScenarioError::from));
        match result {
            Ok(v) => Ok(v),
            Err(ScenarioError::Parse(problem)) => {
                render(text, name, &[&problem]);
                Err(ExitCode::FAILURE)
            }
            Err(ScenarioError::Invalid(errors)) => {
                eprintln!(
                    "error: {} problem{} in {}",
                    errors.problems.len(),
                    if errors.problems.len() == 1 { "" } else { "s" },
                    name
                );
                render(text, name, &errors.problems.iter().collect::<Vec<_>>());
                Err(ExitCode::FAILURE)
            }
            Err(e) => {
                eprintln!("{:?}", Report::msg(e.to_string()));
                Err(ExitCode::FAILURE)
            }
        }
    }

    /// Prints each problem once: a plain `file:line:col: path: message` line (easy to grep)
    /// and a miette snippet of the source around it.
    fn render(text: &str, name: &str, problems: &[&Problem]) {
        for &p in problems {
            eprintln!("{p}");
            let Some(loc) = p.location else { continue };
            let label = if p.field_path.is_empty() {
                "here".to_owned()
            } else {
                p.field_path.clone()
            };
            let start = floor_char_boundary(text, loc.offset);
            let mut end = (start + loc.len.max(1)).min(text.len());
            while !text.is_char_boundary(end) {
                end += 1;
            }
            let report = miette::miette!(
                labels = vec![LabeledSpan::at(start..end, label)],
                "{}",
                p.kind
            )
            .with_source_code(NamedSource::new(name, text.to_owned()));
            eprintln!("{report:?}");
        }
    }

    /// The largest char boundary of `text` at or before `offset`.
    fn floor_char_boundary(text: &str, offset: usize) -> usize {
        let mut i = offset.min(text.len());
        while !text.is_char_boundary(i) {
            i -= 1;
        }
        i
    }
}
