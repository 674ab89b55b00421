//! The mission pipeline: plan every UAV's waypoints in parallel, make them flyable (Dubins
//! chains at `r_max`), coordinate the arrival, then verify and simulate the result
//! independently of the planners (paper Secs. 3-5 end to end).
//!
//! Each UAV's threats, inflated by its safety radius, are built once and used by every
//! stage. Stages, per UAV `i` with the stream `derive_rng(seed, i)` (so a UAV's plan does not
//! depend on the thread count or on the other UAVs):
//!
//! 1. **Waypoints** with the scenario's planner, built once by
//!    [`sead_ppg::build_planner`]. The swarm planners use the Dubins chain objective (beyond
//!    the paper: the fitness measures the smoothed path and penalises its exact intrusions, so
//!    smoothing cannot bring back an intrusion the polyline avoided).
//! 2. **Flyable chain** ([`sead_ppg::flyable_path`]): RRT paths are first shortened by
//!    line-of-sight pruning, since a Dubins chain through nodes 150 m apart at an 800 m turn
//!    radius would loop at every node; then the paper's point-at-next headings, the terminal
//!    attack heading, radius `r_max = v_max / omega`. The chain must clear the UAV's threats,
//!    checked exactly; otherwise the plan fails with a clear error. Stages 1-2 give each
//!    UAV's [`UavPath`] (module `plan`).
//! 3. **Rendezvous** (sead-rendezvous): ETA, speed control, circling or detour.
//!    **Separation** (modules `separate` and `arrival`): every pair kept its separation
//!    apart by speed profiles or holding loops that keep each arrival time; a pair left
//!    unseparated at the earliest common arrival (the ETA) has stages 3 and 4 run again at
//!    a later one (`ETA +` [`ARRIVAL_DELAYS_S`]), unless the arrival is a time on target
//!    or the scenario sets `earliest_arrival`.
//! 4. **Verification** ([`UavCheck`], module `verify`), from the final primitives only: continuity, end poses,
//!    exact exposure, speeds in range, turn radius >= v / omega at the speed flown, arrival
//!    times.
//! 5. **Simulation** ([`Simulation`], module `simulate`): a time-stepped flight of every UAV at its scheduled
//!    speed, each sample tested against the threats with the point test alone (a check that
//!    shares no code path with the exact primitive queries), and the closest approach between
//!    UAVs.

mod arrival;
mod display;
mod plan;
mod rescue;
mod separate;
mod simulate;
mod verify;

use std::collections::BTreeMap;

use sead_ppg::{FlyableError, PathObjective, PlanStatus, PlannerKind, PpgError};
use sead_rendezvous::{RendezvousError, Schedule};

use crate::scenario::ValidScenario;

pub use arrival::{ARRIVAL_DELAYS_S, MAX_ARRIVAL_DELAY_FRACTION};
pub(crate) use display::error_chain;
pub use plan::{UavPath, planner_config};
pub use separate::{ArrivalDelay, PairApproach, ResolvedConflict, SeparationStage};
pub use simulate::{Simulation, UavFlight};
pub use verify::UavCheck;

/// Positions closer than this are the same point (metres); headings within
/// [`HEADING_TOLERANCE_RAD`] are the same heading.
pub const POSITION_TOLERANCE_M: f64 = 1e-6;
/// See [`POSITION_TOLERANCE_M`].
pub const HEADING_TOLERANCE_RAD: f64 = 1e-6;
/// Largest accepted |arrival - target| in verification, seconds.
pub const ARRIVAL_TOLERANCE_S: f64 = 1e-6;

/// Settings of [`plan_mission`] that are not part of the scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct PipelineOptions {
    /// Time step of the flight simulation, seconds (default 0.5 s).
    pub simulation_step_s: f64,
    /// What the swarm planners' fitness measures (default: the Dubins chain, so that the
    /// smoothed path is the one kept threat-free; the paper's polyline is
    /// [`PathObjective::Polyline`]).
    pub swarm_objective: PathObjective,
}

impl Default for PipelineOptions {
    fn default() -> Self {
        Self {
            simulation_step_s: 0.5,
            swarm_objective: PathObjective::DubinsChain,
        }
    }
}

/// Why a mission, or one UAV of it, could not be planned.
#[derive(Clone, Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PipelineError {
    /// The feasibility checks before planning showed that this UAV cannot be planned
    /// (its rendezvous point is unreachable, or a pose is boxed in): it was not planned.
    #[error("{reason}")]
    Infeasible {
        /// The UAV.
        uav_id: String,
        /// The check's finding, in words.
        reason: String,
    },
    /// The scenario's planner settings are rejected by the planner.
    #[error("planner {} rejects its settings", kind.display_name())]
    PlannerConfig {
        /// The planner.
        kind: PlannerKind,
        /// The planner's error.
        #[source]
        source: PpgError,
    },
    /// The planner rejected the request.
    #[error("UAV {uav_id}: planner {planner} failed")]
    Planner {
        /// The UAV.
        uav_id: String,
        /// The planner's name.
        planner: String,
        /// The planner's error.
        #[source]
        source: PpgError,
    },
    /// The planner found no threat-free waypoints.
    #[error("UAV {uav_id}: planner {planner} found no threat-free path ({status})")]
    NoPath {
        /// The UAV.
        uav_id: String,
        /// The planner's name.
        planner: String,
        /// The planner's status (approximate or infeasible).
        status: PlanStatus,
    },
    /// The Dubins chain through the waypoints enters a threat.
    #[error(
        "UAV {uav_id}: the flyable (Dubins, r = {radius_m:.0} m) path through the waypoints \
         enters a threat over {exposure_m:.1} m; {hint}"
    )]
    SmoothedPathEntersThreat {
        /// The UAV.
        uav_id: String,
        /// Turn radius of the chain, metres.
        radius_m: f64,
        /// Length of the chain inside threats, metres.
        exposure_m: f64,
        /// What to try instead, for the planner and objective used.
        hint: &'static str,
    },
    /// The flyable path through the waypoints could not be built.
    #[error("UAV {uav_id}: no flyable path through the waypoints")]
    Path {
        /// The UAV.
        uav_id: String,
        /// Why.
        #[source]
        source: FlyableError,
    },
    /// The rendezvous could not be coordinated (the error names the UAV and the numbers).
    #[error("rendezvous failed")]
    Rendezvous(#[from] RendezvousError),
    /// Two UAVs come closer than the separation and neither a speed profile nor a holding
    /// loop keeping every arrival time separates them.
    #[error(
        "UAVs {uav_a} and {uav_b} come within {distance_m:.1} m of each other at t = {time_s:.1} s \
         ({uav_a} at ({:.0}, {:.0}) m, {uav_b} at ({:.0}, {:.0}) m), {shortfall_m:.1} m short of \
         the separation {separation_m} m; no speed profile or holding loop within their speed ranges \
         keeps both arrival times and separates them (move a start or a rendezvous point, widen a speed \
         range, or lower separation_m)",
        a_at_m[0], a_at_m[1], b_at_m[0], b_at_m[1]
    )]
    NotSeparated {
        /// The first UAV (earlier in scenario order).
        uav_a: String,
        /// The second UAV.
        uav_b: String,
        /// Their certified closest distance, metres.
        distance_m: f64,
        /// The separation required, metres.
        separation_m: f64,
        /// `separation_m - distance_m`, metres.
        shortfall_m: f64,
        /// When they are closest, seconds.
        time_s: f64,
        /// Where the first UAV is then, metres.
        a_at_m: [f64; 2],
        /// Where the second UAV is then, metres.
        b_at_m: [f64; 2],
    },
    /// Every UAV failed: there is no mission to report (each failure names its UAV).
    #[error("no UAV could be planned: {}", failures.iter().map(|f| f.uav_id.as_str()).collect::<Vec<_>>().join(", "))]
    NoUavPlanned {
        /// Every UAV's failure, in scenario order.
        failures: Vec<UavFailure>,
    },
    /// A settings value is unusable.
    #[error("invalid pipeline option {name}: {reason}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// Why.
        reason: String,
    },
}

/// The stage at which a UAV failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum FailedStage {
    /// The feasibility checks before planning rejected the UAV; no planner ran for it.
    Feasibility,
    /// The planner found no threat-free waypoints (or rejected the request).
    Planning,
    /// The flyable (Dubins) path through the waypoints could not be built or enters a threat.
    Smoothing,
    /// The UAV cannot arrive at its time (no loop, detour or speed fits).
    Rendezvous,
}

impl FailedStage {
    /// The stage in words (`planning`, `smoothing`, `rendezvous`).
    pub fn name(self) -> &'static str {
        match self {
            FailedStage::Feasibility => "feasibility",
            FailedStage::Planning => "planning",
            FailedStage::Smoothing => "smoothing",
            FailedStage::Rendezvous => "rendezvous",
        }
    }
}

/// One UAV that could not be planned, and why; the other UAVs are planned without it.
#[derive(Clone, Debug)]
pub struct UavFailure {
    /// The UAV.
    pub uav_id: String,
    /// Where it failed.
    pub stage: FailedStage,
    /// Why (the error names the UAV and the numbers).
    pub error: PipelineError,
}

impl UavFailure {
    fn new(uav_id: &str, error: PipelineError) -> Self {
        let stage = match error {
            PipelineError::Infeasible { .. } => FailedStage::Feasibility,
            PipelineError::Planner { .. } | PipelineError::NoPath { .. } => FailedStage::Planning,
            PipelineError::SmoothedPathEntersThreat { .. } | PipelineError::Path { .. } => {
                FailedStage::Smoothing
            }
            _ => FailedStage::Rendezvous,
        };
        Self {
            uav_id: uav_id.to_owned(),
            stage,
            error,
        }
    }
}

/// The planned, coordinated, separated, verified and simulated mission.
///
/// `paths`, `schedule.uavs`, `checks` and `simulation.flights` hold the UAVs that were
/// planned, in scenario order; the others are in `failures`.
#[derive(Clone, Debug)]
pub struct MissionPlan {
    /// The scenario's name.
    pub scenario_name: String,
    /// Per planned UAV, in scenario order.
    pub paths: Vec<UavPath>,
    /// The rendezvous schedule (same order), speed profiles after the separation stage.
    pub schedule: Schedule,
    /// The separation stage: every pair's closest approach and the conflicts.
    pub separation: SeparationStage,
    /// Independent checks (same order).
    pub checks: Vec<UavCheck>,
    /// The simulated flight.
    pub simulation: Simulation,
    /// The UAVs that could not be planned, in scenario order.
    pub failures: Vec<UavFailure>,
}

impl MissionPlan {
    /// Every UAV was planned, every verification passed, no simulated sample entered a
    /// threat, and every pair keeps the separation.
    pub fn verified(&self) -> bool {
        self.failures.is_empty() && self.separation.held() && self.paths_verified()
    }

    /// Every planned UAV's checks passed and no simulated sample entered a threat.
    pub fn paths_verified(&self) -> bool {
        self.checks.iter().all(UavCheck::passed)
            && self
                .simulation
                .flights
                .iter()
                .all(|f| f.samples_in_threat == 0)
    }

    /// The plan is incomplete: a UAV failed or a pair could not be separated (the command
    /// exits with the "no feasible plan" code).
    pub fn is_partial(&self) -> bool {
        !(self.failures.is_empty() && self.separation.held())
    }

    /// Every reason the plan is incomplete: each failed UAV's error, then each pair that
    /// could not be separated ([`PipelineError::NotSeparated`]).
    pub fn problems(&self) -> impl Iterator<Item = &PipelineError> {
        self.failures
            .iter()
            .map(|f| &f.error)
            .chain(&self.separation.unresolved)
    }
}

/// What [`plan_mission_observed`] reports as it goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Progress<'a> {
    /// The planning stage starts for this many UAVs.
    PlanningStarted {
        /// Number of UAVs.
        uavs: usize,
    },
    /// One UAV's flyable path is done (in any order: UAVs are planned in parallel).
    UavPlanned {
        /// The UAV.
        uav_id: &'a str,
        /// It has a flyable path (otherwise the mission fails with its error).
        ok: bool,
    },
    /// A later stage starts.
    Stage(Stage),
}

/// The stages after planning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Stage {
    /// The cooperative rendezvous.
    Rendezvous,
    /// The separation between UAVs (speed profiles).
    Separation,
    /// The independent verification.
    Verification,
    /// The flight simulation.
    Simulation,
}

impl Stage {
    /// The stage in words.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Rendezvous => "rendezvous",
            Stage::Separation => "separation",
            Stage::Verification => "verification",
            Stage::Simulation => "simulation",
        }
    }
}

/// Plans, coordinates, separates, verifies and simulates `scenario`.
///
/// A UAV that fails (planning, smoothing, rendezvous) is left out and listed in
/// [`MissionPlan::failures`] with its typed cause; the others are planned without it.
///
/// # Errors
/// [`PipelineError`]: planner settings or options rejected, arrival times that cannot be
/// computed, or [`PipelineError::NoUavPlanned`] when every UAV failed.
pub fn plan_mission(
    scenario: &ValidScenario,
    options: &PipelineOptions,
) -> Result<MissionPlan, PipelineError> {
    plan_mission_observed(scenario, options, &|_| {})
}

/// [`plan_mission`], telling `observer` about each UAV planned and each stage started (for
/// a progress bar); the result is the same.
///
/// # Errors
/// As [`plan_mission`].
pub fn plan_mission_observed(
    scenario: &ValidScenario,
    options: &PipelineOptions,
    observer: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<MissionPlan, PipelineError> {
    plan_mission_excluding(scenario, options, &BTreeMap::new(), observer)
}

/// [`plan_mission_observed`] without planning the UAVs of `excluded` (UAV id -> the reason,
/// e.g. a feasibility finding): each is reported as failed at the
/// [`FailedStage::Feasibility`] stage, and the others are planned as usual.
///
/// # Errors
/// As [`plan_mission_observed`].
pub fn plan_mission_excluding(
    scenario: &ValidScenario,
    options: &PipelineOptions,
    excluded: &BTreeMap<String, String>,
    observer: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<MissionPlan, PipelineError> {
    let step_limit = crate::scenario::limits::SIMULATION_STEP_S;
    if !step_limit.contains(options.simulation_step_s) {
        return Err(PipelineError::InvalidOption {
            name: "simulation_step_s",
            reason: step_limit.problem(options.simulation_step_s).to_string(),
        });
    }
    // Each stage tests a UAV against ValidUav::threat_field: its threats inflated by its
    // safety radius, built once, during validation.
    observer(Progress::PlanningStarted {
        uavs: scenario.uavs().len(),
    });
    let planned = plan::plan_paths(scenario, options.swarm_objective, excluded, observer)?;
    let mut failures = Vec::new();
    let mut paths = Vec::with_capacity(planned.len());
    for (uav, result) in scenario.uavs().iter().zip(planned) {
        match result {
            Ok(path) => paths.push(path),
            Err(e) => failures.push(UavFailure::new(&uav.uav_id, e)),
        }
    }
    observer(Progress::Stage(Stage::Rendezvous));
    let mut coordinated = arrival::coordinate_arrival(scenario, paths, &mut failures)?;
    if coordinated.paths.is_empty() {
        return Err(PipelineError::NoUavPlanned { failures });
    }
    // Scenario order, whatever the stage each UAV failed at.
    failures.sort_by_key(|f| scenario.uav(&f.uav_id).map_or(usize::MAX, |u| u.index));
    observer(Progress::Stage(Stage::Separation));
    let mut separation =
        separate::separate_uavs(scenario, &coordinated.paths, &mut coordinated.schedule)?;
    // Only a plan left unseparated at the earliest arrival is re-planned later, so every
    // plan that separates at the ETA is unchanged.
    if let Some((delayed, stage)) = arrival::delay_arrival(scenario, &coordinated, &separation)? {
        coordinated.schedule = delayed;
        separation = stage;
    }
    let (schedule, paths) = (coordinated.schedule, coordinated.paths);
    observer(Progress::Stage(Stage::Verification));
    let checks = verify::verify_all(scenario, &schedule);
    observer(Progress::Stage(Stage::Simulation));
    let simulation = simulate::simulate(scenario, &schedule, options.simulation_step_s);
    Ok(MissionPlan {
        scenario_name: scenario.name().to_owned(),
        paths,
        schedule,
        separation,
        checks,
        simulation,
        failures,
    })
}
