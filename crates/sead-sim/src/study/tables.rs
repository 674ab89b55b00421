//! The study's tables: success rate with a Wilson interval, length and arrival-spread
//! statistics per scenario family and planner, and the time per run.
//!
//! [`StudyTables`] depend on the records' run results only (never their wall times), in run
//! order, so a study gives the same tables, byte for byte, whatever its sharding, thread
//! count or machine. Times are in [`TimingTable`].

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde::Serialize;

use super::batch::Manifest;
use super::runs::{RunRecord, RunStatus};

/// The normal quantile of a two-sided 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

/// The Wilson score interval of `successes` in `n` trials at 95 % (`[0, 1]` for `n = 0`).
pub fn wilson_interval(successes: usize, n: usize) -> [f64; 2] {
    if n == 0 {
        return [0.0, 1.0];
    }
    let n = n as f64;
    let p = successes as f64 / n;
    let z2 = Z95 * Z95;
    let denominator = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denominator;
    let half = Z95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denominator;
    [(centre - half).max(0.0), (centre + half).min(1.0)]
}

/// Summary statistics of a sample.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Stats {
    /// Sample size.
    pub n: usize,
    /// Mean.
    pub mean: f64,
    /// Standard deviation (divided by n - 1; 0 for one value).
    pub std: f64,
    /// Smallest value.
    pub min: f64,
    /// First quartile.
    pub q1: f64,
    /// Median.
    pub median: f64,
    /// Third quartile.
    pub q3: f64,
    /// Largest value.
    pub max: f64,
}

impl Stats {
    /// The statistics of `values` (none when empty); quantiles interpolate linearly between
    /// order statistics.
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() {
            return None;
        }
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len();
        let mean = sorted.iter().sum::<f64>() / n as f64;
        let var = if n > 1 {
            sorted.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1) as f64
        } else {
            0.0
        };
        let quantile = |q: f64| {
            let h = q * (n - 1) as f64;
            let lo = h.floor() as usize;
            let hi = (lo + 1).min(n - 1);
            sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
        };
        Some(Self {
            n,
            mean,
            std: var.sqrt(),
            min: sorted[0],
            q1: quantile(0.25),
            median: quantile(0.5),
            q3: quantile(0.75),
            max: sorted[n - 1],
        })
    }
}

/// One row: the runs of one planner on one family (or on every family: `*`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// The scenario family, `*` for all.
    pub family: String,
    /// The planner.
    pub planner: String,
    /// Runs.
    pub runs: usize,
    /// Runs per status name.
    pub statuses: BTreeMap<String, usize>,
    /// Planned runs / runs.
    pub success_rate: f64,
    /// The 95 % Wilson interval of the success rate.
    pub success_ci95: [f64; 2],
    /// Runs whose scenario the feasibility checks did not reject (every status but
    /// `infeasible`, a correct answer rather than a failure).
    pub feasible_runs: usize,
    /// Planned runs / feasible runs (0 without feasible runs).
    pub feasible_success_rate: f64,
    /// Total flown length of the planned runs, kilometres.
    pub total_length_km: Option<Stats>,
    /// Arrival spread of the planned runs, seconds.
    pub arrival_spread_s: Option<Stats>,
    /// Smallest threat clearance over the planned runs, metres.
    pub min_threat_clearance_m: Option<f64>,
}

impl Row {
    fn new(family: &str, planner: &str, records: &[&RunRecord]) -> Self {
        let mut statuses: BTreeMap<String, usize> = RunStatus::ALL
            .iter()
            .map(|s| (s.name().to_owned(), 0))
            .collect();
        for r in records {
            *statuses.entry(r.status.name().to_owned()).or_insert(0) += 1;
        }
        let planned: Vec<&RunRecord> = records
            .iter()
            .copied()
            .filter(|r| r.status == RunStatus::Planned)
            .collect();
        let lengths: Vec<f64> = planned
            .iter()
            .filter_map(|r| r.total_length_m)
            .map(|m| m / 1e3)
            .collect();
        let spreads: Vec<f64> = planned.iter().filter_map(|r| r.arrival_spread_s).collect();
        let feasible_runs = records
            .iter()
            .filter(|r| r.status != RunStatus::Infeasible)
            .count();
        Self {
            family: family.to_owned(),
            planner: planner.to_owned(),
            runs: records.len(),
            statuses,
            success_rate: if records.is_empty() {
                0.0
            } else {
                planned.len() as f64 / records.len() as f64
            },
            success_ci95: wilson_interval(planned.len(), records.len()),
            feasible_runs,
            feasible_success_rate: if feasible_runs == 0 {
                0.0
            } else {
                planned.len() as f64 / feasible_runs as f64
            },
            total_length_km: Stats::of(&lengths),
            arrival_spread_s: Stats::of(&spreads),
            min_threat_clearance_m: planned
                .iter()
                .filter_map(|r| r.min_threat_clearance_m)
                .reduce(f64::min),
        }
    }
}

/// The study's result tables.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StudyTables {
    /// SHA-256 of the run list.
    pub run_list_sha256: String,
    /// Runs.
    pub runs: usize,
    /// Distinct scenarios.
    pub scenarios: usize,
    /// Per family and planner (sorted).
    pub by_family: Vec<Row>,
    /// Per planner over every family (family `*`).
    pub by_planner: Vec<Row>,
}

impl StudyTables {
    /// The tables of `records` (run order).
    pub fn new(run_list_sha256: &str, records: &[RunRecord]) -> Self {
        let mut groups: BTreeMap<(&str, &str), Vec<&RunRecord>> = BTreeMap::new();
        let mut planners: BTreeMap<&str, Vec<&RunRecord>> = BTreeMap::new();
        for r in records {
            groups.entry((&r.family, &r.planner)).or_default().push(r);
            planners.entry(&r.planner).or_default().push(r);
        }
        let scenarios: std::collections::BTreeSet<(&str, &str)> = records
            .iter()
            .map(|r| (r.scenario_id.as_str(), r.scenario_sha256.as_str()))
            .collect();
        Self {
            run_list_sha256: run_list_sha256.to_owned(),
            runs: records.len(),
            scenarios: scenarios.len(),
            by_family: groups
                .iter()
                .map(|((f, p), rs)| Row::new(f, p, rs))
                .collect(),
            by_planner: planners
                .iter()
                .map(|(p, rs)| Row::new("*", p, rs))
                .collect(),
        }
    }
}

/// Wall time per run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TimingRow {
    /// The planner.
    pub planner: String,
    /// Wall time per run, seconds.
    pub wall_time_s: Option<Stats>,
    /// Summed wall time of its runs, seconds.
    pub total_s: f64,
}

/// One shard's execution.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShardTiming {
    /// The shard index.
    pub shard: usize,
    /// Its runs.
    pub runs: usize,
    /// Runs resumed from an interrupted execution.
    pub resumed_runs: usize,
    /// Rayon threads.
    pub threads: usize,
    /// Wall time of its last execution, seconds.
    pub wall_s: f64,
}

/// The time per run and per shard (differs between executions).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TimingTable {
    /// Per planner.
    pub planners: Vec<TimingRow>,
    /// Per shard.
    pub shards: Vec<ShardTiming>,
}

impl TimingTable {
    /// The times of `records` and `manifests`.
    pub fn new(records: &[RunRecord], manifests: &[Manifest]) -> Self {
        let mut by_planner: BTreeMap<&str, Vec<f64>> = BTreeMap::new();
        for r in records {
            by_planner
                .entry(&r.planner)
                .or_default()
                .push(r.wall_time_s);
        }
        Self {
            planners: by_planner
                .into_iter()
                .map(|(p, times)| TimingRow {
                    planner: p.to_owned(),
                    total_s: times.iter().sum(),
                    wall_time_s: Stats::of(&times),
                })
                .collect(),
            shards: manifests
                .iter()
                .map(|m| ShardTiming {
                    shard: m.shard_index,
                    runs: m.shard_runs,
                    resumed_runs: m.resumed_runs,
                    threads: m.threads,
                    wall_s: m.finished_unix_s - m.started_unix_s,
                })
                .collect(),
        }
    }
}

fn stats_cells(stats: Option<&Stats>, decimals: usize) -> String {
    match stats {
        None => "| 0 | - | - | - | - | - | - | - |".to_owned(),
        Some(s) => {
            let f = |v: f64| format!("{v:.decimals$}");
            format!(
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                s.n,
                f(s.mean),
                f(s.std),
                f(s.min),
                f(s.q1),
                f(s.median),
                f(s.q3),
                f(s.max)
            )
        }
    }
}

/// `study.md`: the tables in Markdown.
pub fn markdown(tables: &StudyTables) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Study results\n");
    let _ = writeln!(
        md,
        "{} runs of {} scenarios; run list SHA-256 `{}`.\n",
        tables.runs, tables.scenarios, tables.run_list_sha256
    );
    let rows: Vec<&Row> = tables.by_family.iter().chain(&tables.by_planner).collect();
    let _ = writeln!(
        md,
        "## Success rate (planned and verified), 95 % Wilson interval\n"
    );
    let statuses: Vec<&str> = RunStatus::ALL.iter().map(|s| s.name()).collect();
    let _ = writeln!(
        md,
        "| family | planner | runs | {} | success | 95 % CI | planned / feasible |",
        statuses.join(" | ")
    );
    let _ = writeln!(
        md,
        "|---|---|---|{}---|---|---|",
        "---|".repeat(statuses.len())
    );
    for r in &rows {
        let counts: Vec<String> = statuses
            .iter()
            .map(|s| r.statuses.get(*s).copied().unwrap_or(0).to_string())
            .collect();
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {:.1} % | {:.1} - {:.1} % | {:.1} % |",
            r.family,
            r.planner,
            r.runs,
            counts.join(" | "),
            100.0 * r.success_rate,
            100.0 * r.success_ci95[0],
            100.0 * r.success_ci95[1],
            100.0 * r.feasible_success_rate
        );
    }
    let header = "| family | planner | n | mean | std | min | q1 | median | q3 | max |\n|---|---|---|---|---|---|---|---|---|---|";
    let _ = writeln!(
        md,
        "\n## Total flown length of the planned runs (km)\n\n{header}"
    );
    for r in &rows {
        let _ = writeln!(
            md,
            "| {} | {} {}",
            r.family,
            r.planner,
            stats_cells(r.total_length_km.as_ref(), 3)
        );
    }
    let _ = writeln!(
        md,
        "\n## Arrival spread of the planned runs (s)\n\n{header}"
    );
    for r in &rows {
        let _ = writeln!(
            md,
            "| {} | {} {}",
            r.family,
            r.planner,
            stats_cells(r.arrival_spread_s.as_ref(), 6)
        );
    }
    md
}

/// `timing.md`: the time per run and per shard.
pub fn timing_markdown(timing: &TimingTable) -> String {
    let mut md = String::from("# Study timing\n\n## Wall time per run (s)\n\n");
    md.push_str("| planner | n | mean | std | min | q1 | median | q3 | max | total s |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for r in &timing.planners {
        let cells = stats_cells(r.wall_time_s.as_ref(), 3);
        let _ = writeln!(md, "| {} {} {:.1} |", r.planner, cells, r.total_s);
    }
    md.push_str(
        "\n## Shards\n\n| shard | runs | resumed | threads | wall s |\n|---|---|---|---|---|\n",
    );
    for s in &timing.shards {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {:.1} |",
            s.shard, s.runs, s.resumed_runs, s.threads, s.wall_s
        );
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_interval_matches_known_values() {
        // 8 of 10: the textbook interval [0.4902, 0.9433].
        let [lo, hi] = wilson_interval(8, 10);
        assert!(
            (lo - 0.4902).abs() < 1e-4 && (hi - 0.9433).abs() < 1e-4,
            "{lo} {hi}"
        );
        let [lo, hi] = wilson_interval(0, 20);
        assert_eq!(lo, 0.0);
        assert!((hi - 0.1611).abs() < 1e-4, "{hi}");
        assert_eq!(wilson_interval(5, 5)[1], 1.0);
        assert_eq!(wilson_interval(0, 0), [0.0, 1.0]);
    }

    #[test]
    fn quantiles_interpolate() {
        let s = Stats::of(&[4.0, 1.0, 3.0, 2.0]).unwrap();
        assert_eq!(
            (s.min, s.q1, s.median, s.q3, s.max),
            (1.0, 1.75, 2.5, 3.25, 4.0)
        );
        assert!((s.std - (5.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert!(Stats::of(&[]).is_none());
    }
}
