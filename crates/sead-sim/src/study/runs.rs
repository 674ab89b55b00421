//! The run list of a study and one run.
//!
//! A study is every (scenario, seed, planner) triple, scenarios in the order given (files of
//! a directory sorted by name), then seeds, then planners. Each triple's index in that list
//! identifies it; the list's SHA-256 ([`RunList::sha256`]) ties every shard's records to the
//! same study.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use sead_ppg::{PathObjective, PlannerKind};
use serde::{Deserialize, Serialize};

use super::{StudyError, family_of, sha256_hex};
use crate::feasibility::check_feasibility;
use crate::pipeline::{MissionPlan, PipelineError, PipelineOptions, plan_mission_excluding};
use crate::report::scenario_sha256;
use crate::run::Overrides;
use crate::scenario::{Scenario, ValidScenario, load_file};

/// One scenario of a study.
#[derive(Clone, Debug)]
pub struct StudyScenario {
    /// Its id in the records: the scenario's name.
    pub id: String,
    /// SHA-256 of its content ([`scenario_sha256`]).
    pub sha256: String,
    /// Its family in the tables ([`family_of`] its name).
    pub family: String,
    /// The scenario as read.
    pub scenario: Scenario,
}

impl StudyScenario {
    /// A scenario of the study, identified by its name and content.
    pub fn new(scenario: Scenario) -> Self {
        Self {
            id: scenario.name.clone(),
            sha256: scenario_sha256(&scenario),
            family: family_of(&scenario.name),
            scenario,
        }
    }
}

/// The settings every run of a study shares (part of the run list's hash).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunSettings {
    /// First and last seed (inclusive).
    pub seeds: (u64, u64),
    /// The planners by name, in order; empty: each scenario's own `planner.method`.
    pub planners: Vec<String>,
    /// Swarm population replacing the scenarios' (`--population`).
    pub population: Option<u32>,
    /// Iterations replacing the scenarios' (`--iterations`).
    pub iterations: Option<u32>,
    /// Time step of the flight simulation, seconds.
    pub simulation_step_s: f64,
}

impl Default for RunSettings {
    fn default() -> Self {
        Self {
            seeds: (0, 0),
            planners: Vec::new(),
            population: None,
            iterations: None,
            simulation_step_s: PipelineOptions::default().simulation_step_s,
        }
    }
}

/// One run of the list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunSpec {
    /// Index in the run list.
    pub index: usize,
    /// Index of its scenario in [`RunList::scenarios`].
    pub scenario: usize,
    /// The study seed.
    pub seed: u64,
    /// The planner.
    pub planner: PlannerKind,
}

/// Every run of a study.
#[derive(Clone, Debug)]
pub struct RunList {
    /// The scenarios.
    pub scenarios: Vec<StudyScenario>,
    /// The shared settings.
    pub settings: RunSettings,
    /// The runs, index order.
    pub runs: Vec<RunSpec>,
    /// SHA-256 of the list ([`run_list_sha256`]).
    pub sha256: String,
}

/// The planner of `settings.planners`' name, or a typed error.
fn planner_named(name: &str) -> Result<PlannerKind, StudyError> {
    crate::run::planner_by_name(name).ok_or_else(|| StudyError::InvalidOption {
        name: "--planner",
        reason: format!("unknown planner {name:?}"),
    })
}

/// The text hashed for one run: `index scenario sha seed planner`.
fn run_line(index: usize, id: &str, sha256: &str, seed: u64, planner: &str) -> String {
    format!("{index}\t{id}\t{sha256}\t{seed}\t{planner}\n")
}

/// SHA-256 of a run list: its settings as JSON, then one line per run (`index`, scenario id,
/// scenario hash, seed, planner name). [`merge`](super::merge) recomputes it from the records.
pub fn run_list_sha256<'a>(
    settings: &RunSettings,
    runs: impl Iterator<Item = (usize, &'a str, &'a str, u64, &'a str)>,
) -> String {
    let mut text = serde_json::to_string(settings).unwrap_or_default();
    text.push('\n');
    for (index, id, sha256, seed, planner) in runs {
        text.push_str(&run_line(index, id, sha256, seed, planner));
    }
    sha256_hex(text.as_bytes())
}

impl RunList {
    /// The run list of `scenarios` under `settings`.
    ///
    /// # Errors
    /// An unknown planner name, or [`StudyError::DuplicateRun`] when two scenarios have the
    /// same name and content.
    pub fn new(scenarios: Vec<StudyScenario>, settings: RunSettings) -> Result<Self, StudyError> {
        let planners = settings
            .planners
            .iter()
            .map(|n| planner_named(n))
            .collect::<Result<Vec<_>, _>>()?;
        let mut seen = std::collections::BTreeSet::new();
        for s in &scenarios {
            if !seen.insert((s.id.as_str(), s.sha256.as_str())) {
                return Err(StudyError::DuplicateRun(s.id.clone()));
            }
        }
        let mut runs = Vec::new();
        for (k, s) in scenarios.iter().enumerate() {
            let own = [s.scenario.planner.method];
            let kinds: &[PlannerKind] = if planners.is_empty() { &own } else { &planners };
            for seed in settings.seeds.0..=settings.seeds.1 {
                for &planner in kinds {
                    runs.push(RunSpec {
                        index: runs.len(),
                        scenario: k,
                        seed,
                        planner,
                    });
                }
            }
        }
        let sha256 = run_list_sha256(
            &settings,
            runs.iter().map(|r| {
                let s = &scenarios[r.scenario];
                (
                    r.index,
                    s.id.as_str(),
                    s.sha256.as_str(),
                    r.seed,
                    r.planner.name(),
                )
            }),
        );
        Ok(Self {
            scenarios,
            settings,
            runs,
            sha256,
        })
    }
}

/// The scenario files of `inputs`: each file as given, each directory's `.ron` and `.json`
/// files sorted by name (not recursive).
///
/// # Errors
/// [`StudyError::Io`] for an unreadable directory; [`StudyError::Scenario`] when a file
/// does not parse or is invalid, or a directory holds no scenario.
pub fn load_scenarios(inputs: &[PathBuf]) -> Result<Vec<StudyScenario>, StudyError> {
    let mut files = Vec::new();
    for input in inputs {
        if input.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(input)
                .map_err(StudyError::io(input))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_file() && is_scenario_file(p))
                .collect();
            if found.is_empty() {
                return Err(StudyError::Scenario {
                    path: input.clone(),
                    reason: "the directory holds no .ron or .json scenario".to_owned(),
                });
            }
            found.sort();
            files.extend(found);
        } else {
            files.push(input.clone());
        }
    }
    files
        .iter()
        .map(|path| {
            let scenario = load_file(path).map_err(|e| StudyError::Scenario {
                path: path.clone(),
                reason: e.to_string(),
            })?;
            scenario.validate().map_err(|e| StudyError::Scenario {
                path: path.clone(),
                reason: e.to_string(),
            })?;
            Ok(StudyScenario::new(scenario))
        })
        .collect()
}

fn is_scenario_file(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("ron") || e.eq_ignore_ascii_case("json"))
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    /// Planned, coordinated and verified.
    Planned,
    /// The feasibility checks before planning proved a UAV cannot be planned (an unreachable
    /// rendezvous point, a boxed-in pose): a correct answer, not a failure. A run with
    /// another failure besides has that failure's status.
    Infeasible,
    /// A planner found no threat-free flyable path for some UAV.
    NoPath,
    /// The paths were planned but the rendezvous could not be coordinated.
    RendezvousFailed,
    /// Planned, coordinated and every path verified, but two UAVs come closer than the
    /// separation and no speed profile separates them.
    NotSeparated,
    /// Planned and coordinated, but an independent check of a path failed.
    VerificationFailed,
    /// Anything else (planner settings rejected, ...); the record's message says what.
    Error,
}

impl RunStatus {
    /// Every status, in table order.
    pub const ALL: [RunStatus; 7] = [
        RunStatus::Planned,
        RunStatus::Infeasible,
        RunStatus::NoPath,
        RunStatus::RendezvousFailed,
        RunStatus::NotSeparated,
        RunStatus::VerificationFailed,
        RunStatus::Error,
    ];

    /// The status as written in the records.
    pub fn name(self) -> &'static str {
        match self {
            RunStatus::Planned => "planned",
            RunStatus::Infeasible => "infeasible",
            RunStatus::NoPath => "no_path",
            RunStatus::RendezvousFailed => "rendezvous_failed",
            RunStatus::NotSeparated => "not_separated",
            RunStatus::VerificationFailed => "verification_failed",
            RunStatus::Error => "error",
        }
    }
}

/// One run, one line of a shard file. Every field but `wall_time_s` depends on the run alone.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// Index in the run list.
    pub run: usize,
    /// The scenario's id (its name).
    pub scenario_id: String,
    /// SHA-256 of the scenario's content.
    pub scenario_sha256: String,
    /// The scenario's family.
    pub family: String,
    /// The study seed.
    pub seed: u64,
    /// The planner (scenario name, e.g. `IbatsPpg`).
    pub planner: String,
    /// The master seed the run was planned with, from (scenario hash, seed, planner).
    pub run_seed: u64,
    /// How it ended.
    pub status: RunStatus,
    /// The error, for every status but `planned`.
    pub message: Option<String>,
    /// Every UAV's flown length (scenario order), metres; empty without a schedule.
    pub uav_lengths_m: Vec<f64>,
    /// Their sum, metres.
    pub total_length_m: Option<f64>,
    /// The common reference arrival time (ETA), seconds.
    pub eta_s: Option<f64>,
    /// Latest minus earliest arrival, seconds.
    pub arrival_spread_s: Option<f64>,
    /// Smallest clearance from any threat in the flight simulation, metres (none without
    /// threats).
    pub min_threat_clearance_m: Option<f64>,
    /// Closest approach between two UAVs while both fly, metres (none for one UAV).
    pub closest_approach_m: Option<f64>,
    /// Fitness evaluations (swarm) or samples (RRT family), summed over the UAVs.
    pub evaluations: u64,
    /// Wall-clock time of the run, seconds (the only field that varies between executions).
    pub wall_time_s: f64,
}

impl RunRecord {
    /// The record with its wall time zeroed: what two executions of the run share.
    pub fn without_time(&self) -> RunRecord {
        RunRecord {
            wall_time_s: 0.0,
            ..self.clone()
        }
    }
}

/// The master seed of a run: the first 8 bytes (little-endian) of the SHA-256 of the
/// scenario hash, the seed and the planner name, one per line.
pub fn run_seed(scenario_sha256: &str, seed: u64, planner: PlannerKind) -> u64 {
    use sha2::{Digest, Sha256};
    let digest = Sha256::digest(format!("{scenario_sha256}\n{seed}\n{}", planner.name()));
    let mut bytes = [0u8; 8];
    bytes.copy_from_slice(&digest[..8]);
    u64::from_le_bytes(bytes)
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// Runs `spec` of `list` through the feasibility checks and the mission pipeline, as `sead
/// plan` does, and records it.
pub fn execute_run(list: &RunList, spec: RunSpec) -> RunRecord {
    let started = Instant::now();
    let study = &list.scenarios[spec.scenario];
    let seed = run_seed(&study.sha256, spec.seed, spec.planner);
    let mut record = RunRecord {
        run: spec.index,
        scenario_id: study.id.clone(),
        scenario_sha256: study.sha256.clone(),
        family: study.family.clone(),
        seed: spec.seed,
        planner: spec.planner.name().to_owned(),
        run_seed: seed,
        status: RunStatus::Error,
        message: None,
        uav_lengths_m: Vec::new(),
        total_length_m: None,
        eta_s: None,
        arrival_spread_s: None,
        min_threat_clearance_m: None,
        closest_approach_m: None,
        evaluations: 0,
        wall_time_s: 0.0,
    };
    let mut scenario = study.scenario.clone();
    Overrides {
        seed: Some(seed),
        planner: Some(spec.planner),
        population: list.settings.population,
        iterations: list.settings.iterations,
        deadline_s: None,
    }
    .apply(&mut scenario.planner);
    let options = PipelineOptions {
        simulation_step_s: list.settings.simulation_step_s,
        swarm_objective: PathObjective::DubinsChain,
    };
    match scenario.validate() {
        Err(e) => {
            record.message = Some(format!(
                "the scenario with the study's settings is invalid: {e}"
            ))
        }
        Ok(valid) => match feasibility_exclusions(&valid) {
            Err(findings) => {
                record.status = RunStatus::Infeasible;
                record.message = Some(findings);
            }
            Ok(excluded) => match plan_mission_excluding(&valid, &options, &excluded, &|_| {}) {
                Ok(plan) => fill_planned(&mut record, &plan),
                Err(e) => {
                    record.status = status_of(&e);
                    record.message = Some(error_chain(&e));
                }
            },
        },
    }
    record.wall_time_s = started.elapsed().as_secs_f64();
    record
}

/// The feasibility checks before planning, as `sead plan` runs them: the UAVs a finding
/// excludes (UAV id -> the findings in words), or `Err` with every error finding when one is
/// about the whole fleet or every UAV is excluded (nothing is planned).
fn feasibility_exclusions(valid: &ValidScenario) -> Result<BTreeMap<String, String>, String> {
    let feasibility = check_feasibility(valid);
    let mut excluded: BTreeMap<String, String> = BTreeMap::new();
    let mut fleet_wide = false;
    for finding in feasibility.errors() {
        let words = finding.text(valid);
        let words = words.strip_prefix("error: ").unwrap_or(&words).to_owned();
        match finding.uav_id() {
            Some(uav_id) => {
                let entry = excluded.entry(uav_id.to_owned()).or_default();
                if !entry.is_empty() {
                    entry.push_str("; ");
                }
                entry.push_str(&words);
            }
            None => fleet_wide = true,
        }
    }
    if fleet_wide || excluded.len() == valid.uavs().len() {
        let errors: Vec<String> = feasibility.errors().map(|f| f.text(valid)).collect();
        return Err(errors.join("; "));
    }
    Ok(excluded)
}

fn fill_planned(record: &mut RunRecord, plan: &MissionPlan) {
    let uavs = &plan.schedule.uavs;
    record.uav_lengths_m = uavs.iter().map(|u| u.path.length_m()).collect();
    record.total_length_m = Some(record.uav_lengths_m.iter().sum());
    record.eta_s = Some(plan.schedule.reference_s);
    let earliest = uavs
        .iter()
        .map(|u| u.arrival_s)
        .fold(f64::INFINITY, f64::min);
    let latest = uavs
        .iter()
        .map(|u| u.arrival_s)
        .fold(f64::NEG_INFINITY, f64::max);
    record.arrival_spread_s = finite(latest - earliest);
    let clearance = plan
        .simulation
        .flights
        .iter()
        .map(|f| f.min_clearance_m)
        .fold(f64::INFINITY, f64::min);
    record.min_threat_clearance_m = finite(clearance);
    record.closest_approach_m = plan
        .simulation
        .closest_approach
        .as_ref()
        .and_then(|c| finite(c.0));
    record.evaluations = plan.paths.iter().map(|p| p.stats.evaluations).sum();
    if !plan.failures.is_empty() {
        // Partial result: the other UAVs were planned. The run fails with its first failure
        // that is not a feasibility finding; with only those it is infeasible.
        record.status = plan
            .failures
            .iter()
            .map(|f| status_of(&f.error))
            .find(|&s| s != RunStatus::Infeasible)
            .unwrap_or(RunStatus::Infeasible);
        let failed: Vec<String> = plan
            .failures
            .iter()
            .map(|f| format!("{}: {}", f.uav_id, error_chain(&f.error)))
            .collect();
        record.message = Some(failed.join("; "));
    } else if plan.verified() {
        record.status = RunStatus::Planned;
    } else if plan.paths_verified() {
        record.status = RunStatus::NotSeparated;
        let pairs: Vec<String> = plan
            .separation
            .unresolved
            .iter()
            .map(|e| error_chain(e))
            .collect();
        record.message = Some(pairs.join("; "));
    } else {
        record.status = RunStatus::VerificationFailed;
        let failed: Vec<&str> = plan
            .checks
            .iter()
            .zip(&plan.paths)
            .filter(|(c, _)| !c.passed())
            .map(|(_, p)| p.uav_id.as_str())
            .collect();
        let inside: usize = plan
            .simulation
            .flights
            .iter()
            .map(|f| f.samples_in_threat)
            .sum();
        record.message = Some(format!(
            "verification failed for UAVs [{}]; {inside} simulated samples inside a threat; \
             separation {}",
            failed.join(", "),
            if plan.separation.held() {
                "held"
            } else {
                "not held"
            }
        ));
    }
}

/// The status of a run that failed with `e`.
fn status_of(e: &PipelineError) -> RunStatus {
    match e {
        PipelineError::NoPath { .. }
        | PipelineError::SmoothedPathEntersThreat { .. }
        | PipelineError::Path { .. } => RunStatus::NoPath,
        PipelineError::Rendezvous(_) => RunStatus::RendezvousFailed,
        PipelineError::Infeasible { .. } => RunStatus::Infeasible,
        PipelineError::NotSeparated { .. } => RunStatus::NotSeparated,
        // Every UAV failed: the run's status is the first UAV's that is not a feasibility
        // finding, or infeasible.
        PipelineError::NoUavPlanned { failures } => failures
            .iter()
            .map(|f| status_of(&f.error))
            .find(|&s| s != RunStatus::Infeasible)
            .unwrap_or(if failures.is_empty() {
                RunStatus::Error
            } else {
                RunStatus::Infeasible
            }),
        _ => RunStatus::Error,
    }
}

/// An error and its causes, `: `-separated.
fn error_chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(cause) = source {
        text.push_str(": ");
        text.push_str(&cause.to_string());
        source = cause.source();
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::paper_table3;

    #[test]
    fn the_run_list_is_scenarios_then_seeds_then_planners() {
        let s = StudyScenario::new(paper_table3().unwrap());
        let settings = RunSettings {
            seeds: (3, 4),
            planners: vec!["Rrt".into(), "IbatsPpg".into()],
            ..RunSettings::default()
        };
        let list = RunList::new(vec![s.clone()], settings.clone()).unwrap();
        let got: Vec<(u64, PlannerKind)> = list.runs.iter().map(|r| (r.seed, r.planner)).collect();
        assert_eq!(
            got,
            [
                (3, PlannerKind::Rrt),
                (3, PlannerKind::IbatsPpg),
                (4, PlannerKind::Rrt),
                (4, PlannerKind::IbatsPpg)
            ]
        );
        let other = RunList::new(
            vec![s.clone()],
            RunSettings {
                seeds: (3, 5),
                ..settings
            },
        )
        .unwrap();
        assert_ne!(list.sha256, other.sha256);
        assert!(matches!(
            RunList::new(vec![s.clone(), s], RunSettings::default()),
            Err(StudyError::DuplicateRun(_))
        ));
    }

    #[test]
    fn run_seeds_depend_on_scenario_seed_and_planner() {
        let a = run_seed("ab", 1, PlannerKind::Rrt);
        assert_eq!(a, run_seed("ab", 1, PlannerKind::Rrt));
        assert_ne!(a, run_seed("ac", 1, PlannerKind::Rrt));
        assert_ne!(a, run_seed("ab", 2, PlannerKind::Rrt));
        assert_ne!(a, run_seed("ab", 1, PlannerKind::Berrt));
    }
}
