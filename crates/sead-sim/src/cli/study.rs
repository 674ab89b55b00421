//! `sead generate`, `sead batch` and `sead merge`: Monte-Carlo studies (see
//! `sead_sim::study` and docs/scaling.md).

use std::path::PathBuf;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use sead_sim::scenario::PlannerSettings;
use sead_sim::study::runs::load_scenarios;
use sead_sim::study::{
    BatchProgress, GenerateOptions, RunList, RunSettings, RunStatus, Shard, StudyError,
    generate_scenario, merge_dir, parse_range, run_shard, scenario_ron, write_study,
};

use super::{Failure, error, stderr_is_terminal};

/// The arguments of `sead generate`.
#[derive(Debug, clap::Args)]
pub struct GenerateArgs {
    /// How many scenarios.
    #[arg(long)]
    count: usize,
    /// Master seed: scenario k is drawn from stream k of it.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The directory to write `<name>.ron` files into.
    #[arg(long)]
    out: PathBuf,
    /// UAVs per scenario: `A..B` (B excluded), `A..=B` or `A`.
    #[arg(long, default_value = "2..=4")]
    uavs: String,
    /// Threats per scenario: `A..B` (B excluded), `A..=B` or `A`.
    #[arg(long, default_value = "6..=12")]
    threats: String,
    /// Crowding: total threat area as a fraction of the mission area, 0 to 0.4.
    #[arg(long, default_value_t = 0.1)]
    density: f64,
    /// Side of the square mission area, metres.
    #[arg(long, default_value_t = 30_000.0)]
    area_m: f64,
    /// The planner written into the files (`planner.method`).
    #[arg(long, value_parser = crate::parse_planner)]
    planner: Option<sead_ppg::PlannerKind>,
    /// Swarm population written into the files (default 200).
    #[arg(long)]
    population: Option<u32>,
    /// Swarm iterations written into the files (default 100).
    #[arg(long)]
    iterations: Option<u32>,
}

/// The arguments of `sead batch`.
#[derive(Debug, clap::Args)]
pub struct BatchArgs {
    /// Scenario files, or directories of them (their `.ron` and `.json` files, by name).
    #[arg(required = true)]
    inputs: Vec<PathBuf>,
    /// Study seeds: `A..B` (B excluded), `A..=B` or `A`.
    #[arg(long)]
    seeds: String,
    /// A planner to run (repeat for several; default: each scenario's `planner.method`).
    #[arg(long = "planner", value_parser = crate::parse_planner)]
    planners: Vec<sead_ppg::PlannerKind>,
    /// This process's shard `I/N` (0-based); default: from SLURM_ARRAY_TASK_ID and
    /// SLURM_ARRAY_TASK_COUNT, or JOB_COMPLETION_INDEX with --shards, or the whole study.
    #[arg(long)]
    shard: Option<String>,
    /// The number of shards, for a Kubernetes indexed Job (its completions).
    #[arg(long)]
    shards: Option<usize>,
    /// The study directory (shard files are written here).
    #[arg(long)]
    out: PathBuf,
    /// Swarm population replacing the scenarios'.
    #[arg(long)]
    population: Option<u32>,
    /// Iterations replacing the scenarios' (swarm, or the RRT family's samples).
    #[arg(long)]
    iterations: Option<u32>,
    /// Time step of the flight simulation, seconds.
    #[arg(long, default_value_t = 0.5)]
    step_s: f64,
    /// Rayon threads (default: every core, or RAYON_NUM_THREADS).
    #[arg(long)]
    threads: Option<usize>,
}

/// The arguments of `sead merge`.
#[derive(Debug, clap::Args)]
pub struct MergeArgs {
    /// The study directory.
    dir: PathBuf,
    /// The number of shards the study must have (default: as its files say).
    #[arg(long)]
    expect: Option<usize>,
    /// Where to write the tables (default: the study directory).
    #[arg(long)]
    out: Option<PathBuf>,
}

fn failed(e: &StudyError) -> Failure {
    error(&e.to_string());
    match e {
        StudyError::Scenario { .. } | StudyError::Generate { .. } => Failure::Invalid,
        _ => Failure::Io,
    }
}

fn count_range(option: &'static str, text: &str) -> Result<(usize, usize), Failure> {
    let (a, b) = parse_range(option, text).map_err(|e| failed(&e))?;
    let a = usize::try_from(a).map_err(|_| Failure::Io)?;
    let b = usize::try_from(b).map_err(|_| Failure::Io)?;
    Ok((a, b))
}

/// `sead generate`.
pub fn generate(args: &GenerateArgs, quiet: bool) -> Result<(), Failure> {
    let mut planner = PlannerSettings::default();
    if let Some(kind) = args.planner {
        planner.method = kind;
    }
    planner.population = args.population.unwrap_or(planner.population);
    planner.iterations = args.iterations.unwrap_or(planner.iterations);
    let options = GenerateOptions {
        seed: args.seed,
        uavs: count_range("--uavs", &args.uavs)?,
        threats: count_range("--threats", &args.threats)?,
        density: args.density,
        area_side_m: args.area_m,
        planner,
    };
    options.check().map_err(|e| failed(&e))?;
    std::fs::create_dir_all(&args.out).map_err(|e| {
        error(&format!("cannot create {}: {e}", args.out.display()));
        Failure::Io
    })?;
    (0..args.count).into_par_iter().try_for_each(|k| {
        let scenario = generate_scenario(&options, k).map_err(|e| failed(&e))?;
        let text = scenario_ron(&scenario).map_err(|e| failed(&e))?;
        let path = args.out.join(format!("{}.ron", scenario.name));
        std::fs::write(&path, text).map_err(|e| {
            error(&format!("cannot write {}: {e}", path.display()));
            Failure::Io
        })
    })?;
    if !quiet {
        println!("Wrote {} scenarios to {}", args.count, args.out.display());
    }
    Ok(())
}

/// `sead batch`.
pub fn batch(args: &BatchArgs, quiet: bool) -> Result<(), Failure> {
    let explicit = args
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(|e| failed(&e))?;
    let shard = Shard::resolve(explicit, args.shards, &|name| std::env::var(name).ok())
        .map_err(|e| failed(&e))?;
    let scenarios = load_scenarios(&args.inputs).map_err(|e| failed(&e))?;
    let settings = RunSettings {
        seeds: parse_range("--seeds", &args.seeds).map_err(|e| failed(&e))?,
        planners: args.planners.iter().map(|k| k.name().to_owned()).collect(),
        population: args.population,
        iterations: args.iterations,
        simulation_step_s: args.step_s,
    };
    let list = RunList::new(scenarios, settings).map_err(|e| failed(&e))?;
    let bar = (!quiet && stderr_is_terminal()).then(|| {
        let bar = ProgressBar::new(0);
        let style = ProgressStyle::with_template(
            "shard {msg} [{bar:30}] {pos}/{len} runs {elapsed} (eta {eta})",
        )
        .map(|s| s.progress_chars("=> "))
        .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style);
        bar.set_message(shard.to_string());
        bar.enable_steady_tick(Duration::from_millis(200));
        bar
    });
    let observe = |p: BatchProgress<'_>| match p {
        BatchProgress::Started {
            shard_runs,
            resumed,
        } => {
            if resumed > 0 {
                tracing::info!("shard {shard}: resuming, {resumed} of {shard_runs} runs done");
            }
            if let Some(bar) = &bar {
                bar.set_length(shard_runs as u64);
                bar.set_position(resumed as u64);
            }
        }
        BatchProgress::RunDone(r) => {
            tracing::debug!(
                "run {}: {} seed {} {}: {}",
                r.run,
                r.scenario_id,
                r.seed,
                r.planner,
                r.status.name()
            );
            if let Some(bar) = &bar {
                bar.inc(1);
            }
        }
        _ => {}
    };
    let run = || run_shard(&list, shard, &args.out, &observe);
    let outcome = match args.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
            .map_err(|e| {
                error(&format!("cannot start {n} threads: {e}"));
                Failure::Io
            })?
            .install(run),
        None => run(),
    };
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let outcome = outcome.map_err(|e| failed(&e))?;
    if !quiet {
        if outcome.already_complete {
            println!(
                "shard {shard}: already complete ({} runs) in {}",
                outcome.shard_runs,
                outcome.records.display()
            );
        } else {
            println!(
                "shard {shard}: {} runs ({} resumed, {} run now) of {} in the study; wrote {}",
                outcome.shard_runs,
                outcome.resumed_runs,
                outcome.executed_runs,
                list.runs.len(),
                outcome.records.display()
            );
        }
    }
    Ok(())
}

/// `sead merge`.
pub fn merge(args: &MergeArgs, quiet: bool) -> Result<(), Failure> {
    let study = merge_dir(&args.dir, args.expect).map_err(|e| failed(&e))?;
    let out = args.out.clone().unwrap_or_else(|| args.dir.clone());
    let written = write_study(&study, &out).map_err(|e| failed(&e))?;
    if !quiet {
        let planned = study
            .records
            .iter()
            .filter(|r| r.status == RunStatus::Planned)
            .count();
        println!(
            "merged {} shards: {} runs, {planned} planned; wrote {}",
            study.manifests.len(),
            study.records.len(),
            written
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(())
}
