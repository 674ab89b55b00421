//! `cargo xtask swarm-report`: the four population methods of sead-swarm (PSO, IPSO, Bat,
//! IBat) on the standard test functions at dimensions 8 and 30: mean / std / best / worst
//! final cost over independent seeded runs at a fixed budget, and evaluations per second.
//!
//! Runs are independent (`derive_rng(seed, run)`) and run in parallel over seeds.
//! Writes `target/reproduce/swarm-report/report.md` and `runs.csv`.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;
use rayon::prelude::*;
use sead_swarm::functions::TestFunction;
use sead_swarm::{
    BatParams, ImprovedBatParams, ImprovedPsoParams, Problem, PsoParams, RunResult, StopRules,
    SwarmError, derive_rng, minimize,
};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Independent runs per method, function and dimension.
    #[arg(long, default_value_t = 30)]
    runs: usize,
    /// Master seed; run `k` uses the stream `derive_rng(seed, k)`.
    #[arg(long, default_value_t = 2024)]
    seed: u64,
    /// Population of every method (the paper's Table 3 setting: 200).
    #[arg(long, default_value_t = 200)]
    population: usize,
    /// Iterations per run (the paper's Table 3 setting: 100).
    #[arg(long, default_value_t = 100)]
    iterations: usize,
    /// Quick variant: 5 runs, population 40, 50 iterations (overrides the three above).
    #[arg(long)]
    quick: bool,
    /// Do not write files, only print.
    #[arg(long)]
    no_write: bool,
}

/// The budget of one report.
#[derive(Clone, Copy, Debug)]
struct Budget {
    runs: usize,
    seed: u64,
    population: usize,
    iterations: usize,
}

const DIMS: [usize; 2] = [8, 30];
const METHODS: [&str; 4] = ["PSO", "IPSO", "Bat", "IBat"];

/// One cell of the table.
#[derive(Clone, Debug)]
struct Cell {
    function: TestFunction,
    dim: usize,
    method: &'static str,
    costs: Vec<f64>,
    evaluations: u64,
    seconds: f64,
}

impl Cell {
    fn mean(&self) -> f64 {
        self.costs.iter().sum::<f64>() / self.costs.len() as f64
    }
    fn std(&self) -> f64 {
        let m = self.mean();
        let n = self.costs.len();
        if n < 2 {
            return 0.0;
        }
        (self.costs.iter().map(|c| (c - m).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    }
    fn best(&self) -> f64 {
        self.costs.iter().copied().fold(f64::INFINITY, f64::min)
    }
    fn worst(&self) -> f64 {
        self.costs.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    }
    fn evals_per_s(&self) -> f64 {
        self.evaluations as f64 / self.seconds.max(1e-12)
    }
}

fn run_method<P: Problem>(
    method: &str,
    problem: &P,
    budget: Budget,
    stream: u64,
) -> Result<RunResult, SwarmError> {
    let stop = StopRules::iterations(budget.iterations);
    let mut rng = derive_rng(budget.seed, stream);
    let population = budget.population;
    match method {
        "PSO" => minimize(
            problem,
            &PsoParams {
                population,
                ..Default::default()
            }
            .check()?,
            &stop,
            &mut rng,
        ),
        "IPSO" => minimize(
            problem,
            &ImprovedPsoParams {
                population,
                ..Default::default()
            }
            .check()?,
            &stop,
            &mut rng,
        ),
        "Bat" => minimize(
            problem,
            &BatParams {
                population,
                ..Default::default()
            }
            .check()?,
            &stop,
            &mut rng,
        ),
        _ => minimize(
            problem,
            &ImprovedBatParams {
                population,
                ..Default::default()
            }
            .check()?,
            &stop,
            &mut rng,
        ),
    }
}

/// Runs every cell; runs of a cell in parallel.
fn compute(budget: Budget) -> anyhow::Result<Vec<Cell>> {
    let mut cells = Vec::new();
    for function in TestFunction::ALL {
        for dim in DIMS {
            let problem = function.problem(dim)?;
            for method in METHODS {
                let runs: Vec<(f64, u64, f64)> = (0..budget.runs)
                    .into_par_iter()
                    .map(|k| -> Result<(f64, u64, f64), SwarmError> {
                        // The same streams for every method: run k of each method starts
                        // from its own draws of the same stream.
                        let t0 = Instant::now();
                        let r = run_method(method, &problem, budget, k as u64)?;
                        Ok((r.best_cost, r.evaluations, t0.elapsed().as_secs_f64()))
                    })
                    .collect::<Result<_, _>>()
                    .with_context(|| format!("{method} on {} d{dim}", function.name()))?;
                cells.push(Cell {
                    function,
                    dim,
                    method,
                    costs: runs.iter().map(|r| r.0).collect(),
                    evaluations: runs.iter().map(|r| r.1).sum(),
                    seconds: runs.iter().map(|r| r.2).sum(),
                });
            }
        }
    }
    Ok(cells)
}

fn fmt_cost(c: f64) -> String {
    if c == 0.0 {
        "0".into()
    } else if (1e-2..1e4).contains(&c.abs()) {
        format!("{c:.3}")
    } else {
        format!("{c:.3e}")
    }
}

/// The Markdown report.
fn render(budget: Budget, cells: &[Cell]) -> String {
    let mut s = String::new();
    let evals_per_run = budget.population * (budget.iterations + 1);
    let _ = writeln!(s, "# sead-swarm report\n");
    let _ = writeln!(
        s,
        "{} runs per cell (master seed {}, run k uses `derive_rng(seed, k)`), population {}, \
         {} iterations (about {} evaluations per run; IPSO adds the evaluations of its \
         mutations). Final best cost; every optimum is 0. Evaluations per second are per \
         run (single thread per run; runs in parallel over seeds).\n",
        budget.runs, budget.seed, budget.population, budget.iterations, evals_per_run
    );
    let _ = writeln!(
        s,
        "| function | dim | method | mean | std | best | worst | evals/run | evals/s |"
    );
    let _ = writeln!(s, "|---|---:|---|---:|---:|---:|---:|---:|---:|");
    for c in cells {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {:.0} | {:.3e} |",
            c.function.name(),
            c.dim,
            c.method,
            fmt_cost(c.mean()),
            fmt_cost(c.std()),
            fmt_cost(c.best()),
            fmt_cost(c.worst()),
            c.evaluations as f64 / c.costs.len() as f64,
            c.evals_per_s()
        );
    }
    let _ = writeln!(
        s,
        "\n## Improved vs basic (ratio of mean final cost, < 1: the improved variant is better)\n"
    );
    let _ = writeln!(s, "| function | dim | IPSO / PSO | IBat / Bat |");
    let _ = writeln!(s, "|---|---:|---:|---:|");
    let mean_of = |f: TestFunction, d: usize, m: &str| {
        cells
            .iter()
            .find(|c| c.function == f && c.dim == d && c.method == m)
            .map_or(f64::NAN, Cell::mean)
    };
    let mut multimodal = [0usize; 2];
    let mut multimodal_total = 0;
    for f in TestFunction::ALL {
        for d in DIMS {
            let ipso = mean_of(f, d, "IPSO") / mean_of(f, d, "PSO");
            let ibat = mean_of(f, d, "IBat") / mean_of(f, d, "Bat");
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                f.name(),
                d,
                ratio(ipso),
                ratio(ibat)
            );
            if matches!(
                f,
                TestFunction::Rastrigin | TestFunction::Ackley | TestFunction::Griewank
            ) {
                multimodal_total += 1;
                multimodal[0] += usize::from(mean_of(f, d, "IPSO") < mean_of(f, d, "PSO"));
                multimodal[1] += usize::from(mean_of(f, d, "IBat") < mean_of(f, d, "Bat"));
            }
        }
    }
    let _ = writeln!(
        s,
        "\nOn the multimodal functions (Rastrigin, Ackley, Griewank at dims 8 and 30) the \
         improved variant has the lower mean in {}/{} cases for IPSO and {}/{} for IBat.",
        multimodal[0], multimodal_total, multimodal[1], multimodal_total
    );
    s
}

fn ratio(r: f64) -> String {
    if r.is_nan() {
        "n/a (0/0)".into()
    } else if r != 0.0 && r.abs() < 1e-2 {
        format!("{r:.2e}")
    } else {
        format!("{r:.3}")
    }
}

fn csv(cells: &[Cell]) -> String {
    let mut s = String::from("function,dim,method,run,best_cost\n");
    for c in cells {
        for (k, cost) in c.costs.iter().enumerate() {
            let _ = writeln!(
                s,
                "{},{},{},{},{:e}",
                c.function.name(),
                c.dim,
                c.method,
                k,
                cost
            );
        }
    }
    s
}

/// Runs the task.
pub fn run(args: Args) -> anyhow::Result<()> {
    let budget = if args.quick {
        Budget {
            runs: 5,
            seed: args.seed,
            population: 40,
            iterations: 50,
        }
    } else {
        Budget {
            runs: args.runs,
            seed: args.seed,
            population: args.population,
            iterations: args.iterations,
        }
    };
    anyhow::ensure!(budget.runs > 0, "--runs must be at least 1");
    let t0 = Instant::now();
    let cells = compute(budget)?;
    let report = render(budget, &cells);
    println!("{report}");
    println!("(computed in {:.1} s)", t0.elapsed().as_secs_f64());
    if !args.no_write {
        let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
            .join("target/reproduce/swarm-report");
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let md = dir.join("report.md");
        std::fs::write(&md, &report).with_context(|| format!("writing {}", md.display()))?;
        let runs = dir.join("runs.csv");
        std::fs::write(&runs, csv(&cells))
            .with_context(|| format!("writing {}", runs.display()))?;
        println!("wrote {} and {}", md.display(), runs.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quick_report_has_every_cell_and_is_reproducible() {
        let budget = Budget {
            runs: 2,
            seed: 7,
            population: 10,
            iterations: 10,
        };
        let cells = compute(budget).unwrap();
        assert_eq!(
            cells.len(),
            TestFunction::ALL.len() * DIMS.len() * METHODS.len()
        );
        for c in &cells {
            assert_eq!(c.costs.len(), 2);
            assert!(c.costs.iter().all(|x| x.is_finite() && *x >= 0.0));
            assert!(c.evaluations >= 2 * 10 * 11);
        }
        let again = compute(budget).unwrap();
        for (a, b) in cells.iter().zip(&again) {
            assert_eq!(a.costs, b.costs);
        }
        let md = render(budget, &cells);
        assert!(md.contains("| rastrigin | 30 | IBat |"));
        assert!(md.contains("IPSO / PSO"));
    }
}
