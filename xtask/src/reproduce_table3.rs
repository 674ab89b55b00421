//! `cargo xtask reproduce-table3`: the paper's Table 3 and Fig. 12 (Sec. 6.1).
//!
//! Six planners (IBats-PPG, IPSO-PPG, RRT, BERRT, SAS-RRT, RRT*) x `--runs` runs on the
//! single-UAV scenario, seeds derived from one master seed (`derive_rng(seed, stream)`,
//! stream = planner index x 1_000_000 + run), runs in parallel with rayon. Two tables: the
//! paper's settings as printed (the RRT family gets 500 samples), and the RRT family again
//! with a budget large enough for at least 95 % success. Writes under
//! `target/reproduce/table3/` (`--quick`: `target/reproduce/table3-quick/`):
//! `runs.jsonl` (one record per run), `table3.md`, `table3.json`, `fig12.svg`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, bail};
use rayon::prelude::*;
use sead_geom::{Point2, ThreatField, ThreatSpec};
use sead_ppg::{
    BiRrt, PlanRequest, PlanStatus, Planner, Rrt, RrtParams, RrtStar, RrtStarParams, SasParams,
    SasRrt, SwarmPlannerConfig, WaypointCount, ibats_ppg, ipso_ppg, path,
};
use serde::Serialize;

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
}

/// One row of a table (statistics over the exact runs; time and counts over all runs).
#[derive(Clone, Debug, Serialize)]
struct Row {
    planner: String,
    budget: String,
    runs: usize,
    successes: usize,
    success_rate: f64,
    length_mean_km: Option<f64>,
    length_std_km: Option<f64>,
    length_best_km: Option<f64>,
    length_worst_km: Option<f64>,
    dubins_mean_km: Option<f64>,
    dubins_of_best_km: Option<f64>,
    dubins_pruned_mean_km: Option<f64>,
    nodes_mean: Option<f64>,
    time_mean_ms: f64,
    evaluations_mean: f64,
}

struct Setup {
    name: String,
    field: ThreatField,
    specs: Vec<ThreatSpec>,
    area: (Point2, Point2),
    start: sead_geom::Pose2,
    goal: sead_geom::Pose2,
    turn_radius_m: f64,
    safety_radius_m: f64,
    waypoints: usize,
    population: usize,
    iterations: usize,
    rrt: RrtParams,
    sas: SasParams,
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
    let field = ThreatField::new(
        valid
            .threats_for(uav.index)
            .unwrap_or(valid.threats())
            .to_vec(),
    );
    let planner = valid.planner();
    let area = valid.area();
    let rrt = RrtParams {
        step_m: planner.rrt.step_m,
        goal_tolerance_m: planner.rrt.goal_tolerance_m,
        max_iterations: planner.rrt.iterations as usize,
        ..RrtParams::default()
    };
    let sas = SasParams {
        min_step_m: planner.rrt.step_m,
        max_step_m: planner.rrt.max_step_m,
        ..SasParams::default()
    };
    let (population, iterations) = if args.quick {
        (30, 20)
    } else {
        (planner.population as usize, planner.iterations as usize)
    };
    Ok(Setup {
        name: valid.name().to_owned(),
        field,
        specs,
        area: (area.min, area.max),
        start: uav.start,
        goal: uav.goal,
        turn_radius_m: uav.r_max_m(),
        safety_radius_m: uav.safety_radius_m,
        waypoints: args.waypoints.unwrap_or(planner.waypoints as usize),
        population,
        iterations,
        rrt,
        sas,
    })
}

fn planners(setup: &Setup, auto_l: bool, rrt: RrtParams) -> anyhow::Result<Vec<Box<dyn Planner>>> {
    let config = SwarmPlannerConfig {
        waypoints: if auto_l {
            WaypointCount::Auto { min: 1, max: 6 }
        } else {
            WaypointCount::Fixed(setup.waypoints)
        },
        max_iterations: setup.iterations,
        ..SwarmPlannerConfig::default()
    };
    Ok(vec![
        Box::new(ibats_ppg(setup.population, config.clone())?),
        Box::new(ipso_ppg(setup.population, config)?),
        Box::new(Rrt::new(rrt)?),
        Box::new(BiRrt::new(rrt)?),
        Box::new(SasRrt::new(rrt, setup.sas)?),
        Box::new(RrtStar::new(rrt, RrtStarParams::default())?),
    ])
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
    let req = PlanRequest::new(setup.start, setup.goal, &setup.field, setup.turn_radius_m)
        .with_safety_radius(setup.safety_radius_m);
    let planning_field = req.planning_field()?;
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
                let pruned = path::prune_line_of_sight(&planning_field, &out.waypoints);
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
            })
        })
        .collect()
}

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

fn std_dev(v: &[f64]) -> Option<f64> {
    let m = mean(v)?;
    Some((v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len() as f64).sqrt())
}

fn rows(records: &[RunRecord], names: &[String], budget: &dyn Fn(&str) -> String) -> Vec<Row> {
    names
        .iter()
        .filter_map(|name| {
            let all: Vec<&RunRecord> = records.iter().filter(|r| &r.planner == name).collect();
            if all.is_empty() {
                return None;
            }
            let ok: Vec<&RunRecord> = all.iter().copied().filter(|r| r.exact).collect();
            let km: Vec<f64> = ok.iter().map(|r| r.length_m / 1e3).collect();
            let dubins: Vec<f64> = ok
                .iter()
                .filter_map(|r| r.dubins_length_m)
                .map(|d| d / 1e3)
                .collect();
            let best = ok.iter().min_by(|a, b| a.length_m.total_cmp(&b.length_m));
            Some(Row {
                planner: name.clone(),
                budget: budget(name),
                runs: all.len(),
                successes: ok.len(),
                success_rate: ok.len() as f64 / all.len() as f64,
                length_mean_km: mean(&km),
                length_std_km: std_dev(&km),
                length_best_km: km.iter().copied().reduce(f64::min),
                length_worst_km: km.iter().copied().reduce(f64::max),
                dubins_mean_km: mean(&dubins),
                dubins_of_best_km: best.and_then(|b| b.dubins_length_m).map(|d| d / 1e3),
                dubins_pruned_mean_km: mean(
                    &ok.iter()
                        .filter_map(|r| r.dubins_pruned_length_m)
                        .map(|d| d / 1e3)
                        .collect::<Vec<_>>(),
                ),
                nodes_mean: mean(&ok.iter().map(|r| r.nodes as f64).collect::<Vec<_>>()),
                time_mean_ms: mean(&all.iter().map(|r| r.time_ms).collect::<Vec<_>>())
                    .unwrap_or(0.0),
                evaluations_mean: mean(
                    &all.iter().map(|r| r.evaluations as f64).collect::<Vec<_>>(),
                )
                .unwrap_or(0.0),
            })
        })
        .collect()
}

fn markdown(title: &str, rows: &[Row]) -> String {
    let f = |v: Option<f64>, d: usize| v.map_or("-".to_owned(), |x| format!("{x:.d$}"));
    let mut s = format!("### {title}\n\n");
    s.push_str(
        "| Planner | Budget | Length mean (km) | Std (km) | Best (km) | Worst (km) | Dubins mean (km) | Dubins of best (km) | Dubins pruned mean (km) | Nodes | Time (ms) | Success | Evaluations |\n",
    );
    s.push_str("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2} | {}/{} ({:.0} %) | {:.0} |",
            r.planner,
            r.budget,
            f(r.length_mean_km, 3),
            f(r.length_std_km, 3),
            f(r.length_best_km, 3),
            f(r.length_worst_km, 3),
            f(r.dubins_mean_km, 3),
            f(r.dubins_of_best_km, 3),
            f(r.dubins_pruned_mean_km, 3),
            f(r.nodes_mean, 1),
            r.time_mean_ms,
            r.successes,
            r.runs,
            100.0 * r.success_rate,
            r.evaluations_mean,
        );
    }
    s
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

    let paper = planners(&setup, args.auto_l, setup.rrt)?;
    let names: Vec<String> = paper.iter().map(|p| p.name().to_owned()).collect();
    println!(
        "reproduce-table3: scenario {}, {} threats, start ({:.1}, {:.1}) km, goal ({:.1}, {:.1}) km, r = {:.0} m, {} runs, seed {}, {} rayon threads",
        setup.name,
        setup.field.len(),
        setup.start.position.x / 1e3,
        setup.start.position.y / 1e3,
        setup.goal.position.x / 1e3,
        setup.goal.position.y / 1e3,
        setup.turn_radius_m,
        runs,
        args.seed,
        rayon::current_num_threads()
    );
    let t_paper = Instant::now();
    let table1 = run_all(
        &setup,
        "paper",
        &paper,
        &[0, 1, 2, 3, 4, 5],
        runs,
        args.seed,
    )?;
    let paper_s = t_paper.elapsed().as_secs_f64();
    let large = planners(
        &setup,
        args.auto_l,
        setup.rrt.with_max_iterations(large_budget),
    )?;
    let t_large = Instant::now();
    let table2 = run_all(
        &setup,
        "large-budget",
        &large,
        &[2, 3, 4, 5],
        runs,
        args.seed,
    )?;
    let large_s = t_large.elapsed().as_secs_f64();

    let swarm_budget = format!(
        "N_P {} x {} it, L {}",
        setup.population,
        setup.iterations,
        if args.auto_l {
            "auto 1-6".to_owned()
        } else {
            setup.waypoints.to_string()
        }
    );
    let paper_budget = |n: &str| {
        if n.ends_with("PPG") {
            swarm_budget.clone()
        } else {
            format!("{} samples", setup.rrt.max_iterations)
        }
    };
    let large_budget_label = |_: &str| format!("{large_budget} samples");
    let rows1 = rows(&table1, &names, &paper_budget);
    let rows2 = rows(&table2, &names, &large_budget_label);

    let mut md = String::new();
    md.push_str(&markdown(
        &format!("Table 3, paper settings ({runs} runs; {paper_s:.1} s wall clock)"),
        &rows1,
    ));
    md.push('\n');
    md.push_str(&markdown(
        &format!(
            "Table 3b, RRT family with a large budget ({runs} runs; {large_s:.1} s wall clock)"
        ),
        &rows2,
    ));

    // The paper's claims, checked on the swarm rows of table 1 and the RRT rows of table 2.
    let swarm_rows: Vec<&Row> = rows1
        .iter()
        .filter(|r| r.planner.ends_with("PPG"))
        .collect();
    let rrt_rows: Vec<&Row> = rows2.iter().collect();
    let swarm_worst_mean = swarm_rows
        .iter()
        .filter_map(|r| r.length_mean_km)
        .reduce(f64::max);
    let rrt_best_mean = rrt_rows
        .iter()
        .filter_map(|r| r.length_mean_km)
        .reduce(f64::min);
    let shortest = match (swarm_worst_mean, rrt_best_mean) {
        (Some(s), Some(r)) => format!(
            "{}: both swarm planners' mean length <= {s:.3} km, best RRT-family mean {r:.3} km",
            if s < r { "HOLDS" } else { "DOES NOT HOLD" }
        ),
        _ => "cannot be checked (no successful runs)".to_owned(),
    };
    let all_rows: Vec<&Row> = swarm_rows
        .iter()
        .copied()
        .chain(rrt_rows.iter().copied())
        .collect();
    let time_of = |n: &str| {
        all_rows
            .iter()
            .find(|r| r.planner == n)
            .map(|r| r.time_mean_ms)
    };
    let fastest_two = {
        let mut t: Vec<(&str, f64)> = all_rows
            .iter()
            .map(|r| (r.planner.as_str(), r.time_mean_ms))
            .collect();
        t.sort_by(|a, b| a.1.total_cmp(&b.1));
        t.iter().take(2).map(|x| x.0.to_owned()).collect::<Vec<_>>()
    };
    let fastest = format!(
        "{}: the two fastest are {} (BERRT {:.2} ms, SAS-RRT {:.2} ms at the large budget; IBats-PPG {:.2} ms, IPSO-PPG {:.2} ms)",
        if fastest_two.iter().all(|n| n == "BERRT" || n == "SAS-RRT") {
            "HOLDS"
        } else {
            "DOES NOT HOLD"
        },
        fastest_two.join(" and "),
        time_of("BERRT").unwrap_or(f64::NAN),
        time_of("SAS-RRT").unwrap_or(f64::NAN),
        time_of("IBats-PPG").unwrap_or(f64::NAN),
        time_of("IPSO-PPG").unwrap_or(f64::NAN),
    );
    let ibats_vs = match (
        time_of("IBats-PPG"),
        time_of("IPSO-PPG"),
        time_of("RRT"),
        time_of("RRT*"),
    ) {
        (Some(b), Some(p), Some(r), Some(s)) => format!(
            "{}: IBats-PPG ({b:.2} ms) faster than RRT ({r:.2} ms), RRT* ({s:.2} ms) and IPSO-PPG ({p:.2} ms)",
            if b < r && b < s && b < p {
                "HOLDS"
            } else {
                "DOES NOT HOLD"
            }
        ),
        _ => "cannot be checked".to_owned(),
    };
    let success_large = rows2.iter().map(|r| r.success_rate).fold(1.0, f64::min);
    let _ = writeln!(
        md,
        "\nPaper claim \"the swarm planners give the shortest paths\": {shortest}."
    );
    let _ = writeln!(
        md,
        "Paper claim \"BERRT and SAS-RRT are the fastest\": {fastest}."
    );
    let _ = writeln!(
        md,
        "Paper claim \"IBats-PPG is faster than RRT, RRT* and IPSO-PPG\": {ibats_vs}."
    );
    let _ = writeln!(
        md,
        "Large-budget success: lowest {:.0} % ({}).",
        100.0 * success_large,
        if success_large >= 0.95 {
            "meets the 95 % goal"
        } else {
            "BELOW the 95 % goal: raise --large-budget"
        }
    );
    let _ = writeln!(md, "Total wall clock: {:.1} s.", t0.elapsed().as_secs_f64());
    println!("\n{md}");

    // Files.
    let mut jsonl = String::new();
    for r in table1.iter().chain(&table2) {
        jsonl.push_str(&serde_json::to_string(r)?);
        jsonl.push('\n');
    }
    std::fs::write(out_dir.join("runs.jsonl"), jsonl)?;
    std::fs::write(out_dir.join("table3.md"), &md)?;
    let json = serde_json::json!({
        "scenario": setup.name,
        "runs": runs,
        "seed": args.seed,
        "paper_settings": rows1,
        "large_budget": rows2,
        "large_budget_samples": large_budget,
        "claims": { "shortest": shortest, "fastest": fastest, "ibats_faster": ibats_vs },
        "wall_clock_s": { "paper": paper_s, "large": large_s, "total": t0.elapsed().as_secs_f64() },
    });
    std::fs::write(
        out_dir.join("table3.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    // Fig. 12: the best exact path of each planner (the RRT family from table 1 if any run
    // succeeded there, else from the large-budget table).
    let best_of = |records: &[RunRecord], name: &str| {
        records
            .iter()
            .filter(|r| r.planner == name && r.exact)
            .min_by(|a, b| a.length_m.total_cmp(&b.length_m))
            .map(|r| r.waypoints_m.clone())
    };
    let best: Vec<(String, Vec<[f64; 2]>)> = names
        .iter()
        .filter_map(|n| {
            best_of(&table1, n)
                .map(|w| (n.clone(), w))
                .or_else(|| best_of(&table2, n).map(|w| (format!("{n} ({large_budget})"), w)))
        })
        .collect();
    svg::save(out_dir.join("fig12.svg"), &fig12(&setup, &best))?;
    println!(
        "wrote {}/{{runs.jsonl, table3.md, table3.json, fig12.svg}}",
        out_dir.display()
    );
    Ok(())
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
