//! Development tasks for the sead workspace. Run `cargo xtask --help`.
//!
//! One module per task; each exposes `Args` (clap) and `run`.
#![allow(clippy::print_stdout)]

mod ci;
mod golden;
mod loaders;
#[cfg(test)]
mod repo_checks;
mod reproduce_maneuvers;
mod reproduce_table2;
mod reproduce_table3;
mod reproduce_table8;
#[cfg(test)]
mod size_checks;
mod slurm;
mod swarm_report;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "cargo xtask",
    about = "Development tasks for the sead workspace"
)]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Run what CI runs: fmt check, clippy, all tests (doc and property tests included), examples.
    Ci(ci::Args),
    /// Compare `sead plan` and the paper reproductions with fixtures/golden/ (`--bless` rewrites them).
    Golden(golden::Args),
    /// Load sead's exports (.plan, QGC WPL, GeoJSON, KML) with pymavlink, MAVSDK, geojson, fastkml.
    Loaders(loaders::Args),
    /// Print the paper's Table 2 (six Dubins words, corrected) and the Sec. 3.2 chain example.
    ReproduceTable2(reproduce_table2::Args),
    /// Run the six planners of Table 3 on the Sec. 6.1 scenario; print tables, write JSON and SVG.
    ReproduceTable3(reproduce_table3::Args),
    /// Print and draw the Sec. 5.4 circling and detour example (Figs. 10-11).
    ReproduceManeuvers(reproduce_maneuvers::Args),
    /// Apply the rendezvous strategy to the paper's Table 8 Dubins lengths.
    ReproduceTable8(reproduce_table8::Args),
    /// Compare the swarm methods on the standard test functions.
    SwarmReport(swarm_report::Args),
    /// Run the study of docs/scaling.md plainly, under GNU parallel, as a Kubernetes indexed
    /// Job and as a Slurm array on a one-node cluster; check they give the same tables.
    Slurm(slurm::Args),
}

fn main() -> anyhow::Result<()> {
    match Cli::parse().task {
        Task::Ci(args) => ci::run(args),
        Task::Golden(args) => golden::run(args),
        Task::Loaders(args) => loaders::run_task(args),
        Task::ReproduceTable2(args) => reproduce_table2::run(args),
        Task::ReproduceTable3(args) => reproduce_table3::run(args),
        Task::ReproduceManeuvers(args) => reproduce_maneuvers::run(args),
        Task::ReproduceTable8(args) => reproduce_table8::run(args),
        Task::SwarmReport(args) => swarm_report::run(args),
        Task::Slurm(args) => slurm::run(args),
    }
}
