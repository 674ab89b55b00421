//! The planning stage: every UAV's waypoints with the scenario's planner, then the flyable
//! chain through them.

use rayon::prelude::*;
use sead_dubins::DubinsChain;
use sead_geom::Point2;
use sead_ppg::{
    FlyableError, PathObjective, PlanRequest, PlanStats, Planner, PlannerConfig, PlannerKind,
    RrtParams, RrtStarParams, SasParams, SwarmPlannerConfig, WaypointCount, build_planner,
    flyable_path, path,
};
use sead_swarm::derive_rng;

use super::{PipelineError, Progress};
use crate::scenario::{PlannerSettings, ValidScenario, ValidUav};

/// One UAV's planning result, before the rendezvous.
#[derive(Clone, Debug)]
pub struct UavPath {
    /// The UAV.
    pub uav_id: String,
    /// The planner's name.
    pub planner: String,
    /// The planner's statistics.
    pub stats: PlanStats,
    /// Waypoints after pruning, start and goal included, metres.
    pub waypoints: Vec<Point2>,
    /// Length of the waypoint polyline, metres.
    pub polyline_length_m: f64,
    /// The flyable path at `r_max` (the paper's DPL is its length).
    pub chain: DubinsChain,
    /// Turn radius of the chain, `v_max / omega`, metres.
    pub r_max_m: f64,
}

/// The planner settings of a scenario as sead-ppg's [`PlannerConfig`]: the scenario's counts,
/// steps and budgets, SAS-RRT's step range from `rrt.step_m` to `rrt.max_step_m`, the swarm
/// planners' fitness measuring `swarm_objective`, every other setting at sead-ppg's default.
pub fn planner_config(settings: &PlannerSettings, swarm_objective: PathObjective) -> PlannerConfig {
    PlannerConfig {
        population: settings.population as usize,
        swarm: SwarmPlannerConfig {
            waypoints: WaypointCount::Fixed(settings.waypoints as usize),
            objective: swarm_objective,
            max_iterations: settings.iterations as usize,
            ..SwarmPlannerConfig::default()
        },
        rrt: RrtParams {
            step_m: settings.rrt.step_m,
            goal_tolerance_m: settings.rrt.goal_tolerance_m,
            max_iterations: settings.rrt.iterations as usize,
            ..RrtParams::default()
        },
        sas: SasParams {
            min_step_m: settings.rrt.step_m,
            max_step_m: settings.rrt.max_step_m,
            ..SasParams::default()
        },
        rrt_star: RrtStarParams::default(),
    }
}

/// Plans every UAV in parallel against its threat field ([`ValidUav::threat_field`]): one
/// result per UAV, in scenario order (a UAV's failure does not stop the others).
///
/// # Errors
/// [`PipelineError::PlannerConfig`] when the planner rejects its settings.
pub(super) fn plan_paths(
    scenario: &ValidScenario,
    swarm_objective: PathObjective,
    observer: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<Vec<Result<UavPath, PipelineError>>, PipelineError> {
    let settings = scenario.planner();
    // Planners are immutable and Sync: one serves every UAV.
    let planner = build_planner(settings.method, &planner_config(settings, swarm_objective))
        .map_err(|source| PipelineError::PlannerConfig {
            kind: settings.method,
            source,
        })?;
    let hint = rescue_hint(settings.method, swarm_objective);
    // Every outcome, in scenario order whatever the thread count.
    Ok(scenario
        .uavs()
        .par_iter()
        .map(|uav| {
            let planned = plan_uav(scenario, planner.as_ref(), uav, hint);
            observer(Progress::UavPlanned {
                uav_id: &uav.uav_id,
                ok: planned.is_ok(),
            });
            planned
        })
        .collect())
}

/// What to try when the smoothed path through a planner's waypoints enters a threat.
fn rescue_hint(kind: PlannerKind, objective: PathObjective) -> &'static str {
    match (kind.is_swarm(), objective) {
        (true, PathObjective::Polyline) => {
            "drop --polyline-objective (the default objective scores the smoothed path, so it \
             stays threat-free)"
        }
        (true, _) => "try more iterations, a larger population or another seed",
        (false, _) => "try a swarm planner (it optimises the smoothed path) or more iterations",
    }
}

/// Plans one UAV: waypoints with the planner, then the flyable chain through them.
fn plan_uav(
    scenario: &ValidScenario,
    planner: &dyn Planner,
    uav: &ValidUav,
    hint: &'static str,
) -> Result<UavPath, PipelineError> {
    let name = planner.name().to_owned();
    let r_max_m = uav.r_max_m();
    let request = PlanRequest::new(uav.start, uav.goal, uav.threat_field(), r_max_m);
    let mut rng = derive_rng(scenario.planner().seed, uav.index as u64);
    let outcome = planner
        .plan(&request, &mut rng)
        .map_err(|source| PipelineError::Planner {
            uav_id: uav.uav_id.clone(),
            planner: name.clone(),
            source,
        })?;
    let pruning = scenario.planner().method.waypoint_pruning();
    let flyable = flyable_path(&request, &outcome, pruning).map_err(|e| match e {
        FlyableError::NoPath { status } => PipelineError::NoPath {
            uav_id: uav.uav_id.clone(),
            planner: name.clone(),
            status,
        },
        FlyableError::EntersThreat {
            radius_m,
            exposure_m,
        } => PipelineError::SmoothedPathEntersThreat {
            uav_id: uav.uav_id.clone(),
            radius_m,
            exposure_m,
            hint,
        },
        source => PipelineError::Path {
            uav_id: uav.uav_id.clone(),
            source,
        },
    })?;
    Ok(UavPath {
        uav_id: uav.uav_id.clone(),
        planner: name,
        stats: outcome.stats,
        polyline_length_m: path::polyline_length_m(&flyable.waypoints),
        waypoints: flyable.waypoints,
        chain: flyable.chain,
        r_max_m,
    })
}
