//! `cargo xtask reproduce-table3`: the paper's Table 3 and Fig. 12 (Sec. 6.1).
//!
//! Six planners (IBats-PPG, IPSO-PPG, RRT, BERRT, SAS-RRT, RRT*) x `--runs` runs on the
//! single-UAV scenario, seeds derived from one master seed (`derive_rng(seed, stream)`,
//! stream = planner index x 1_000_000 + run), runs in parallel with rayon. Two tables: the
//! paper's settings as printed (the RRT family gets 500 samples), and the RRT family again
//! with a budget large enough for at least 95 % success. Writes under
//! `target/reproduce/table3/` (`--quick`: `target/reproduce/table3-quick/`):
//! `runs.jsonl` (one record per run), `table3.md`, `table3.json`, `fig12.svg`.

use std::path::{Path, PathBuf};
use std::time::Instant;

mod report;

use anyhow::{Context, bail};
use rayon::prelude::*;
use sead_geom::{Point2, ThreatField, ThreatSpec};
use sead_ppg::{
    PathObjective, PlanRequest, PlanStatus, Planner, PlannerConfig, PlannerKind, WaypointCount,
    build_planner, path,
};
use serde::Serialize;

use report::{Claims, Optimum, Row, check_claims, report, rows};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Runs per planner (the paper: 30; `--quick`: 3).
    #[arg(long)]
    runs: Option<usize>,
    /// Master seed of every run's generator.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Scenario file (default: fixtures/scenarios/paper-table3.ron if present, else the
    /// reconstruction embedded in sead-sim). The first UAV is planned.
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// A quick smoke variant: 3 runs, population 30, 20 iterations, RRT budget 4000.
    #[arg(long)]
    quick: bool,
    /// Middle waypoints L of the swarm planners (default: the scenario's `waypoints`).
    #[arg(long)]
    waypoints: Option<usize>,
    /// Let the swarm planners choose L in 1..=6 (6 runs each, keep the best).
    #[arg(long)]
    auto_l: bool,
    /// Sample budget of the second RRT-family table (default 30000; `--quick`: 4000).
    #[arg(long)]
    large_budget: Option<usize>,
    /// Rayon threads for the runs (default: all cores). `--threads 1` runs one plan at a time,
    /// so the time column is free of contention between runs.
    #[arg(long)]
    threads: Option<usize>,
    /// Output directory (default target/reproduce/table3[-quick]).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// One run, as written to `runs.jsonl`.
#[derive(Clone, Debug, Serialize)]
struct RunRecord {
    table: &'static str,
    planner: String,
    run: usize,
    seed: u64,
    stream: u64,
    status: String,
    exact: bool,
    exposure_m: f64,
    length_m: f64,
    dubins_length_m: Option<f64>,
    /// Dubins length after line-of-sight pruning of the waypoints (what `sead plan` flies for
    /// the RRT family), metres.
    dubins_pruned_length_m: Option<f64>,
    nodes: usize,
    tree_size: usize,
    evaluations: u64,
    iterations: usize,
    time_ms: f64,
    waypoints_m: Vec<[f64; 2]>,
    /// The swarm planners' best cost after each iteration (empty for the RRT family); not
    /// in `runs.jsonl`, drawn in `convergence.svg`.
    #[serde(skip)]
    best_cost_history: Vec<f64>,
}

struct Setup {
    name: String,
    /// The planned UAV's threats, inflated by its safety radius.
    field: ThreatField,
    specs: Vec<ThreatSpec>,
    area: (Point2, Point2),
    start: sead_geom::Pose2,
    goal: sead_geom::Pose2,
    r_max_m: f64,
    /// The six planners' settings at the paper's budget (the swarm planners' fitness is the
    /// paper's polyline length).
    config: PlannerConfig,
    /// The reference planner's shortest path on `field` (the gap columns' yardstick).
    optimum: Option<Optimum>,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn load(args: &Args) -> anyhow::Result<Setup> {
    let default = workspace_root().join("fixtures/scenarios/paper-table3.ron");
    let scenario = match &args.scenario {
        Some(p) => sead_sim::scenario::load_file(p)?,
        None if default.exists() => sead_sim::scenario::load_file(&default)?,
        None => sead_sim::scenario::paper_table3()?,
    };
    let valid = scenario.validate()?;
    let uav = valid.uavs().first().context("the scenario has no UAV")?;
    let specs = valid.threat_specs().to_vec();
    let field = uav.threat_field().clone();
    let area = valid.area();
    let mut config = sead_sim::pipeline::planner_config(valid.planner(), PathObjective::Polyline);
    if let Some(waypoints) = args.waypoints {
        config.swarm.waypoints = WaypointCount::Fixed(waypoints);
    }
    if args.auto_l {
        config.swarm.waypoints = WaypointCount::Auto { min: 1, max: 6 };
    }
    if args.quick {
        config.population = 30;
        config.swarm.max_iterations = 20;
    }
    // The unconstrained optimum (no area): the planners' search boxes are not clipped to
    // the area here, so no planner can beat it.
    let req = PlanRequest::new(uav.start, uav.goal, &field, uav.r_max_m());
    let optimum = sead_ppg::ReferencePlanner::default()
        .reference(&req)
        .ok()
        .map(|p| Optimum {
            length_m: p.length_m,
            lower_bound_m: p.lower_bound_m,
        });
    Ok(Setup {
        optimum,
        name: valid.name().to_owned(),
        field,
        specs,
        area: (area.min, area.max),
        start: uav.start,
        goal: uav.goal,
        r_max_m: uav.r_max_m(),
        config,
    })
}

/// The six planners in Table 3 order, the RRT family with a budget of `rrt_samples`.
fn planners(config: &PlannerConfig, rrt_samples: usize) -> anyhow::Result<Vec<Box<dyn Planner>>> {
    let mut config = config.clone();
    config.rrt.max_iterations = rrt_samples;
    PlannerKind::ALL
        .iter()
        .map(|&kind| Ok(build_planner(kind, &config)?))
        .collect()
}

/// Runs `planners[k]` for every k in `which`, `runs` times each, in parallel over runs.
fn run_all(
    setup: &Setup,
    table: &'static str,
    planners: &[Box<dyn Planner>],
    which: &[usize],
    runs: usize,
    seed: u64,
) -> anyhow::Result<Vec<RunRecord>> {
    let req = PlanRequest::new(setup.start, setup.goal, &setup.field, setup.r_max_m);
    let jobs: Vec<(usize, usize)> = which
        .iter()
        .flat_map(|&k| (0..runs).map(move |r| (k, r)))
        .collect();
    jobs.par_iter()
        .map(|&(k, run)| {
            let stream = k as u64 * 1_000_000 + run as u64;
            let mut rng = sead_swarm::derive_rng(seed, stream);
            let planner = &planners[k];
            let out = planner.plan(&req, &mut rng)?;
            let exact = out.status.is_exact();
            let (dubins_length_m, dubins_pruned_length_m) = if out.waypoints.len() >= 2 {
                let pruned = path::prune_line_of_sight(&setup.field, &out.waypoints);
                (
                    Some(path::smooth(&req, &out.waypoints)?.length_m()),
                    Some(path::smooth(&req, &pruned)?.length_m()),
                )
            } else {
                (None, None)
            };
            let exposure_m = match out.status {
                PlanStatus::Approximate { exposure_m } => exposure_m,
                _ => 0.0,
            };
            Ok(RunRecord {
                table,
                planner: planner.name().to_owned(),
                run,
                seed,
                stream,
                status: format!("{:?}", out.status),
                exact,
                exposure_m,
                length_m: out.stats.length_m,
                dubins_length_m,
                dubins_pruned_length_m,
                nodes: out.stats.nodes,
                tree_size: out.stats.tree_size,
                evaluations: out.stats.evaluations,
                iterations: out.stats.iterations,
                time_ms: out.stats.elapsed.as_secs_f64() * 1e3,
                waypoints_m: out.waypoints.iter().map(|p| [p.x, p.y]).collect(),
                best_cost_history: out.stats.best_cost_history.clone(),
            })
        })
        .collect()
}

const COLOURS: [&str; 6] = [
    "#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
];

fn fig12(setup: &Setup, best: &[(String, Vec<[f64; 2]>)]) -> svg::Document {
    use sead_sim::draw::{Drawing, Frame, LineStyle, ShapeStyle};
    let (min, max) = setup.area;
    let frame = Frame::fitting(min, max, 800.0);
    // The threats as written, without the UAV's safety radius (the specs were validated
    // when the scenario was loaded).
    let threats: Vec<sead_geom::Threat> = setup
        .specs
        .iter()
        .filter_map(|spec| sead_geom::Threat::from_spec(spec).ok())
        .collect();
    let mut drawing = Drawing::with_side_panel(frame, 190.0)
        .background("#fafafa", Some("#999"))
        .threats(&threats, &ShapeStyle::THREAT);
    for (k, (name, pts)) in best.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let points: Vec<Point2> = pts.iter().map(|&p| Point2::from(p)).collect();
        let dash = if k < 2 { "none" } else { "6 3" };
        drawing = drawing
            .polyline(&points, &LineStyle::dashed(colour, 2.0, dash))
            .legend_entry(k, colour, name);
    }
    let h = frame.height_px();
    drawing
        .point(setup.start.position, "black", "start")
        .point(setup.goal.position, "black", "goal")
        .text(
            10.0,
            h - 10.0,
            &format!(
                "Fig. 12 (reproduced): best path of each planner, {}",
                setup.name
            ),
            13.0,
        )
        .into_document()
}

/// Runs the task.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()?
            .install(|| run_in_pool(args)),
        None => run_in_pool(args),
    }
}

/// The two tables' runs, in Table 3 order of planners.
struct Tables {
    /// The planners' display names, in Table 3 order.
    names: Vec<String>,
    /// Runs at the paper's settings.
    paper: Vec<RunRecord>,
    /// The RRT family's runs at the large budget.
    large: Vec<RunRecord>,
    /// Wall clock of each table, seconds.
    paper_s: f64,
    large_s: f64,
}

fn run_in_pool(args: Args) -> anyhow::Result<()> {
    let t0 = Instant::now();
    let setup = load(&args)?;
    let runs = args.runs.unwrap_or(if args.quick { 3 } else { 30 });
    if runs == 0 {
        bail!("--runs must be at least 1");
    }
    let large_budget = args
        .large_budget
        .unwrap_or(if args.quick { 4_000 } else { 30_000 });
    let out_dir = args.out.clone().unwrap_or_else(|| {
        workspace_root()
            .join("target/reproduce")
            .join(if args.quick { "table3-quick" } else { "table3" })
    });
    std::fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create {}", out_dir.display()))?;

    let tables = run_tables(&setup, runs, large_budget, args.seed)?;
    let (rows1, rows2) = table_rows(&setup, &tables, large_budget);
    let claims = check_claims(&rows1, &rows2);
    let md = report(runs, &tables, &rows1, &rows2, &claims, setup.optimum, t0);
    println!("\n{md}");
    let results = Results {
        runs,
        seed: args.seed,
        large_budget,
        tables,
        rows1,
        rows2,
        claims,
        md,
    };
    write_outputs(&out_dir, &setup, &results, t0)
}

/// Runs both tables: every planner at the paper's settings, then the RRT family at
/// `large_budget` samples.
fn run_tables(
    setup: &Setup,
    runs: usize,
    large_budget: usize,
    seed: u64,
) -> anyhow::Result<Tables> {
    let paper = planners(&setup.config, setup.config.rrt.max_iterations)?;
    let names: Vec<String> = paper.iter().map(|p| p.name().to_owned()).collect();
    println!(
        "reproduce-table3: scenario {}, {} threats, start ({:.1}, {:.1}) km, goal ({:.1}, {:.1}) km, r = {:.0} m, {} runs, seed {}, {} rayon threads",
        setup.name,
        setup.field.len(),
        setup.start.position.x / 1e3,
        setup.start.position.y / 1e3,
        setup.goal.position.x / 1e3,
        setup.goal.position.y / 1e3,
        setup.r_max_m,
        runs,
        seed,
        rayon::current_num_threads()
    );
    let every: Vec<usize> = (0..PlannerKind::ALL.len()).collect();
    let rrt_family: Vec<usize> = PlannerKind::ALL
        .iter()
        .enumerate()
        .filter(|(_, kind)| !kind.is_swarm())
        .map(|(k, _)| k)
        .collect();
    let t_paper = Instant::now();
    let table1 = run_all(setup, "paper", &paper, &every, runs, seed)?;
    let paper_s = t_paper.elapsed().as_secs_f64();
    let large = planners(&setup.config, large_budget)?;
    let t_large = Instant::now();
    let table2 = run_all(setup, "large-budget", &large, &rrt_family, runs, seed)?;
    let large_s = t_large.elapsed().as_secs_f64();
    Ok(Tables {
        names,
        paper: table1,
        large: table2,
        paper_s,
        large_s,
    })
}

/// The rows of both tables, each with its budget in words.
fn table_rows(setup: &Setup, tables: &Tables, large_budget: usize) -> (Vec<Row>, Vec<Row>) {
    let swarm_budget = format!(
        "N_P {} x {} it, L {}",
        setup.config.population,
        setup.config.swarm.max_iterations,
        match setup.config.swarm.waypoints {
            WaypointCount::Auto { min, max } => format!("auto {min}-{max}"),
            WaypointCount::Fixed(l) => l.to_string(),
        }
    );
    let paper_budget = |n: &str| {
        if n.ends_with("PPG") {
            swarm_budget.clone()
        } else {
            format!("{} samples", setup.config.rrt.max_iterations)
        }
    };
    let large_budget_label = |_: &str| format!("{large_budget} samples");
    (
        rows(&tables.paper, &tables.names, &paper_budget, setup.optimum),
        rows(
            &tables.large,
            &tables.names,
            &large_budget_label,
            setup.optimum,
        ),
    )
}

/// The best exact path of each planner for Fig. 12 (the RRT family from table 1 if any run
/// succeeded there, else from the large-budget table).
fn best_paths(tables: &Tables, large_budget: usize) -> Vec<(String, Vec<[f64; 2]>)> {
    let best_of = |records: &[RunRecord], name: &str| {
        records
            .iter()
            .filter(|r| r.planner == name && r.exact)
            .min_by(|a, b| a.length_m.total_cmp(&b.length_m))
            .map(|r| r.waypoints_m.clone())
    };
    tables
        .names
        .iter()
        .filter_map(|n| {
            best_of(&tables.paper, n)
                .map(|w| (n.clone(), w))
                .or_else(|| best_of(&tables.large, n).map(|w| (format!("{n} ({large_budget})"), w)))
        })
        .collect()
}

/// Everything the task writes.
struct Results {
    runs: usize,
    seed: u64,
    large_budget: usize,
    tables: Tables,
    rows1: Vec<Row>,
    rows2: Vec<Row>,
    claims: Claims,
    /// `table3.md`.
    md: String,
}

/// Writes `runs.jsonl`, `table3.md`, `table3.json` and `fig12.svg` under `out_dir`.
fn write_outputs(
    out_dir: &Path,
    setup: &Setup,
    results: &Results,
    t0: Instant,
) -> anyhow::Result<()> {
    let Results {
        runs,
        seed,
        large_budget,
        tables,
        rows1,
        rows2,
        claims,
        md,
    } = results;
    let mut jsonl = String::new();
    for r in tables.paper.iter().chain(&tables.large) {
        jsonl.push_str(&serde_json::to_string(r)?);
        jsonl.push('\n');
    }
    std::fs::write(out_dir.join("runs.jsonl"), jsonl)?;
    std::fs::write(out_dir.join("table3.md"), md)?;
    let json = serde_json::json!({
        "scenario": setup.name,
        "runs": runs,
        "seed": seed,
        "paper_settings": rows1,
        "large_budget": rows2,
        "large_budget_samples": large_budget,
        "reference": setup.optimum,
        "claims": {
            "shortest": claims.shortest,
            "fastest": claims.fastest,
            "ibats_faster": claims.ibats_faster,
        },
        "wall_clock_s": {
            "paper": tables.paper_s,
            "large": tables.large_s,
            "total": t0.elapsed().as_secs_f64(),
        },
    });
    std::fs::write(
        out_dir.join("table3.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    let best = best_paths(tables, *large_budget);
    svg::save(out_dir.join("fig12.svg"), &fig12(setup, &best))?;
    std::fs::write(
        out_dir.join("convergence.svg"),
        convergence(&tables.paper, *runs),
    )?;
    println!(
        "wrote {}/{{runs.jsonl, table3.md, table3.json, fig12.svg, convergence.svg}}",
        out_dir.display()
    );
    Ok(())
}

/// The mean best cost per iteration over the runs of each swarm planner (paper settings),
/// drawn with the mission charts' code. A run that stopped early keeps its last best cost.
fn convergence(records: &[RunRecord], runs: usize) -> String {
    use sead_sim::chart::{ConvergenceChart, ConvergenceSeries, convergence_svg};
    let mut by_planner: Vec<(String, Vec<&[f64]>)> = Vec::new();
    for r in records.iter().filter(|r| !r.best_cost_history.is_empty()) {
        match by_planner.iter_mut().find(|(name, _)| *name == r.planner) {
            Some((_, histories)) => histories.push(&r.best_cost_history),
            None => by_planner.push((r.planner.clone(), vec![&r.best_cost_history])),
        }
    }
    let series = by_planner
        .into_iter()
        .map(|(label, histories)| {
            let len = histories.iter().map(|h| h.len()).max().unwrap_or(0);
            let best_fitness = (0..len)
                .map(|k| {
                    let sum: f64 = histories.iter().filter_map(|h| h.get(k).or(h.last())).sum();
                    sum / histories.len() as f64
                })
                .collect();
            ConvergenceSeries {
                label,
                best_fitness,
            }
        })
        .collect();
    convergence_svg(&ConvergenceChart {
        title: format!("Swarm planners: mean best fitness per iteration over {runs} runs"),
        y_label: "mean best fitness = length + penalty (m)".to_owned(),
        series,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quick_variant_writes_both_tables_and_the_figure() {
        let out = workspace_root().join("target/reproduce/table3-test");
        let args = Args {
            runs: Some(2),
            seed: 3,
            scenario: None,
            quick: true,
            waypoints: None,
            auto_l: false,
            large_budget: Some(3_000),
            threads: Some(2),
            out: Some(out.clone()),
        };
        run(args).unwrap();
        let md = std::fs::read_to_string(out.join("table3.md")).unwrap();
        assert!(md.contains("| IBats-PPG |") && md.contains("| RRT* |"));
        assert!(md.contains("Table 3b"));
        let lines = std::fs::read_to_string(out.join("runs.jsonl")).unwrap();
        assert_eq!(lines.lines().count(), 6 * 2 + 4 * 2);
        let svg = std::fs::read_to_string(out.join("fig12.svg")).unwrap();
        assert!(svg.contains("<polyline"));
    }
}
