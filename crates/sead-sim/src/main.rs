//! The `sead` command: check, describe, plan and draw SEAD scenarios.

mod cli;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{ArgAction, Parser, Subcommand, ValueEnum};

/// The exit codes, as `--help` lists them.
const EXIT_CODES: &str = "\
Exit codes:
  0  done (for plan: planned and verified)
  1  the scenario is invalid
  2  a file could not be read or written, or the command line is wrong
  3  no feasible plan (the feasibility checks failed, a UAV found no path or cannot arrive
     on time, or two UAVs cannot be separated; the UAVs that were planned are still written)
  4  planned, but a verification check failed";

/// Multi-UAV spatiotemporal cooperative path planning for SEAD missions.
#[derive(Debug, Parser)]
#[command(name = "sead", version, about, after_help = EXIT_CODES)]
struct Cli {
    /// Print errors only (no progress bar, no summary).
    #[arg(short, long, global = true, conflicts_with = "verbose")]
    quiet: bool,
    /// More detail on stderr: -v for each stage and UAV, -vv for debugging.
    #[arg(short, long, global = true, action = ArgAction::Count)]
    verbose: u8,
    #[command(subcommand)]
    command: Command,
}

/// What `sead plan` writes to stdout.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Format {
    /// The mission table and where the output files went.
    Text,
    /// The report (`report.json`) alone, and no file is written.
    Json,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate a scenario file and check its feasibility (reachability, turn clearance,
    /// timing); print its summary, or every problem or feasibility error found.
    Check {
        /// The scenario file (RON, or JSON with a `.json` name).
        file: PathBuf,
    },
    /// Print the JSON schema of the scenario format, or of the report with --report.
    Schema {
        /// The schema of `report.json` instead of the scenario's.
        #[arg(long)]
        report: bool,
    },
    /// Plan, coordinate, verify and simulate a mission (default: the embedded paper
    /// scenario), and write the report, the trajectory, a summary and the pictures.
    #[command(after_help = EXIT_CODES)]
    Plan(PlanArgs),
    /// Redraw every picture of a report (no planning): map, time windows, speeds, DPL, ETA
    /// error, convergence.
    Render {
        /// The report (`report.json` written by `sead plan`).
        report: PathBuf,
        /// Where to write the pictures (default: the report's directory).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Write mission files for ground stations and maps from a report whose scenario has a
    /// geodetic `origin`: QGroundControl `.plan` and `QGC WPL 110` per UAV, GeoJSON, KML.
    #[command(after_help = EXIT_CODES)]
    Export {
        /// The report (`report.json` written by `sead plan`).
        report: PathBuf,
        /// The formats, repeatable (default: all).
        #[arg(long, value_enum)]
        format: Vec<cli::export::ExportFormatArg>,
        /// Where to write the files (default: the report's directory).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Print each UAV's threat-free Dubins bound and flight-time window (no planning).
    Bounds {
        /// The scenario file (RON or JSON); omit for the embedded paper scenario.
        file: Option<PathBuf>,
    },
    /// Write random valid scenarios for a study (mixed shapes and fleets, controllable
    /// crowding).
    Generate(cli::study::GenerateArgs),
    /// Run every (scenario, seed, planner) triple of this process's shard of a study and
    /// append one JSON line per run (resumable; see docs/scaling.md).
    Batch(cli::study::BatchArgs),
    /// Check that every shard of a study is complete and write its tables and box plots.
    Merge(cli::study::MergeArgs),
}

/// The arguments of `sead plan`.
#[derive(Debug, clap::Args)]
struct PlanArgs {
    /// The scenario file (RON, or JSON with a `.json` name); omit to plan the embedded
    /// paper scenario.
    file: Option<PathBuf>,
    /// The output directory (default: sead-out/<scenario name>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// `text`: the mission table on stdout and the files in the output directory; `json`:
    /// the report on stdout and nothing else.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Master seed, replacing the scenario's `planner.seed`.
    #[arg(long)]
    seed: Option<u64>,
    /// Planner, replacing the scenario's `planner.method`: IbatsPpg, IpsoPpg, Rrt, Berrt,
    /// SasRrt or RrtStar (the table names such as IBats-PPG work too).
    #[arg(long, value_parser = parse_planner)]
    planner: Option<sead_ppg::PlannerKind>,
    /// Swarm population, replacing the scenario's `planner.population`.
    #[arg(long)]
    population: Option<u32>,
    /// Iterations, replacing the scenario's `planner.iterations` (swarm planners) or
    /// `planner.rrt.iterations` (RRT family).
    #[arg(long)]
    iterations: Option<u32>,
    /// Planning deadline, seconds of wall time (replacing the scenario's
    /// `planner.deadline_s`): the planners stop there and the best plan found by then is
    /// returned, marked as such in the report and on stdout. The one option that makes the
    /// result depend on the machine.
    #[arg(long)]
    deadline_s: Option<f64>,
    /// Time step of the flight simulation and of trajectory.csv, seconds.
    #[arg(long, default_value_t = 0.5)]
    step_s: f64,
    /// Optimise the waypoint polyline as the paper does (Eq. 15) instead of the smoothed
    /// Dubins path; smoothing may then enter a threat, which is reported as an error.
    #[arg(long)]
    polyline_objective: bool,
    /// The distance every pair of flying UAVs keeps, metres: replaces the scenario's
    /// separation_m (default 100 m). The planner changes speed profiles to keep it; a pair
    /// it cannot separate ends with exit code 3.
    #[arg(long)]
    min_separation_m: Option<f64>,
    /// Keep the earliest common arrival (the ETA) even when two UAVs cannot be separated
    /// there: without it the planner may delay a simultaneous or offset arrival, by at most
    /// half the ETA, to separate them, and says so (the scenario's earliest_arrival).
    #[arg(long)]
    earliest_arrival: bool,
}

fn parse_planner(name: &str) -> Result<sead_ppg::PlannerKind, String> {
    sead_sim::run::planner_by_name(name).ok_or_else(|| {
        let names: Vec<&str> = sead_ppg::PlannerKind::ALL
            .iter()
            .map(|k| k.name())
            .collect();
        format!("unknown planner {name:?}; one of {}", names.join(", "))
    })
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    cli::init_logging(cli.quiet, cli.verbose);
    cli::run(cli.command, cli.quiet)
}
