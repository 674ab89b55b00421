//! The tables and the paper's claims of `reproduce-table3`, from the run records.

use std::fmt::Write as _;
use std::time::Instant;

use serde::Serialize;

use super::{RunRecord, Tables};

/// The reference planner's shortest threat-free path on the planned UAV's (inflated) field:
/// what the "gap to the optimum" columns measure against.
#[derive(Clone, Copy, Debug, Serialize)]
pub(super) struct Optimum {
    /// Length of the reference path, metres (the optimum, or with ellipses an upper bound).
    pub(super) length_m: f64,
    /// Certified lower bound on the optimum, metres (equal without ellipses).
    pub(super) lower_bound_m: f64,
}

impl Optimum {
    /// `length_m` above the reference, percent.
    fn gap_pct(&self, length_m: f64) -> f64 {
        100.0 * (length_m - self.length_m) / self.length_m
    }
}

/// One row of a table (statistics over the exact runs; time and counts over all runs).
#[derive(Clone, Debug, Serialize)]
pub(super) struct Row {
    planner: String,
    budget: String,
    runs: usize,
    successes: usize,
    success_rate: f64,
    length_mean_km: Option<f64>,
    length_std_km: Option<f64>,
    length_best_km: Option<f64>,
    length_worst_km: Option<f64>,
    /// Mean and largest polyline length above the reference path's, percent.
    gap_mean_pct: Option<f64>,
    gap_worst_pct: Option<f64>,
    dubins_mean_km: Option<f64>,
    dubins_of_best_km: Option<f64>,
    dubins_pruned_mean_km: Option<f64>,
    nodes_mean: Option<f64>,
    time_mean_ms: f64,
    evaluations_mean: f64,
}

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

fn std_dev(v: &[f64]) -> Option<f64> {
    let m = mean(v)?;
    Some((v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len() as f64).sqrt())
}

pub(super) fn rows(
    records: &[RunRecord],
    names: &[String],
    budget: &dyn Fn(&str) -> String,
    optimum: Option<Optimum>,
) -> Vec<Row> {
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
            let gaps: Vec<f64> = optimum
                .map(|o| ok.iter().map(|r| o.gap_pct(r.length_m)).collect())
                .unwrap_or_default();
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
                gap_mean_pct: mean(&gaps),
                gap_worst_pct: gaps.iter().copied().reduce(f64::max),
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
        "| Planner | Budget | Length mean (km) | Std (km) | Best (km) | Worst (km) | Gap mean (%) | Gap worst (%) | Dubins mean (km) | Dubins of best (km) | Dubins pruned mean (km) | Nodes | Time (ms) | Success | Evaluations |\n",
    );
    s.push_str("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2} | {}/{} ({:.0} %) | {:.0} |",
            r.planner,
            r.budget,
            f(r.length_mean_km, 3),
            f(r.length_std_km, 3),
            f(r.length_best_km, 3),
            f(r.length_worst_km, 3),
            f(r.gap_mean_pct, 2),
            f(r.gap_worst_pct, 2),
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

/// The paper's three claims and the large-budget success, checked and in words.
pub(super) struct Claims {
    pub(super) shortest: String,
    pub(super) fastest: String,
    pub(super) ibats_faster: String,
    /// Lowest success rate of the large-budget table.
    pub(super) success_large: f64,
}

/// The paper's claims, checked on the swarm rows of table 1 and the RRT rows of table 2.
pub(super) fn check_claims(rows1: &[Row], rows2: &[Row]) -> Claims {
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
    let ibats_faster = match (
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
    Claims {
        shortest,
        fastest,
        ibats_faster,
        success_large: rows2.iter().map(|r| r.success_rate).fold(1.0, f64::min),
    }
}

/// `table3.md`: both tables and the claims.
pub(super) fn report(
    runs: usize,
    tables: &Tables,
    rows1: &[Row],
    rows2: &[Row],
    claims: &Claims,
    optimum: Option<Optimum>,
    t0: Instant,
) -> String {
    let mut md = String::new();
    match optimum {
        Some(o) => {
            let _ = writeln!(
                md,
                "Gap to the optimum: each exact run's polyline length above the reference \
                 planner's shortest threat-free path on the same inflated field, {:.3} km{}.\n",
                o.length_m / 1e3,
                if o.lower_bound_m < o.length_m {
                    format!(
                        " (with ellipses, the optimum lies in [{:.3}, {:.3}] km)",
                        o.lower_bound_m / 1e3,
                        o.length_m / 1e3
                    )
                } else {
                    String::new()
                }
            );
        }
        None => {
            md.push_str("Gap to the optimum: no reference path (start and goal disconnected).\n\n")
        }
    }
    md.push_str(&markdown(
        &format!(
            "Table 3, paper settings ({runs} runs; {:.1} s wall clock)",
            tables.paper_s
        ),
        rows1,
    ));
    md.push('\n');
    md.push_str(&markdown(
        &format!(
            "Table 3b, RRT family with a large budget ({runs} runs; {:.1} s wall clock)",
            tables.large_s
        ),
        rows2,
    ));
    let _ = writeln!(
        md,
        "\nPaper claim \"the swarm planners give the shortest paths\": {}.",
        claims.shortest
    );
    let _ = writeln!(
        md,
        "Paper claim \"BERRT and SAS-RRT are the fastest\": {}.",
        claims.fastest
    );
    let _ = writeln!(
        md,
        "Paper claim \"IBats-PPG is faster than RRT, RRT* and IPSO-PPG\": {}.",
        claims.ibats_faster
    );
    let _ = writeln!(
        md,
        "Large-budget success: lowest {:.0} % ({}).",
        100.0 * claims.success_large,
        if claims.success_large >= 0.95 {
            "meets the 95 % goal"
        } else {
            "BELOW the 95 % goal: raise --large-budget"
        }
    );
    let _ = writeln!(md, "Total wall clock: {:.1} s.", t0.elapsed().as_secs_f64());
    md
}
