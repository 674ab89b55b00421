//! The planning stage: every UAV's waypoints with the scenario's planner, then the flyable
//! chain through them.

use rayon::prelude::*;
use sead_dubins::DubinsChain;
use sead_geom::{Aabb, Point2};
use sead_ppg::{
    FlyableError, FlyablePath, InfeasibleReason, PathObjective, PlanRequest, PlanStats, PlanStatus,
    Planner, PlannerConfig, PlannerKind, RrtParams, RrtStarParams, SasParams, SwarmPlannerConfig,
    WaypointCount, WaypointPruning, build_planner, flyable_path, path,
};
use sead_swarm::{Deadline, derive_rng};

use super::rescue;
use super::{PipelineError, Progress};
use crate::scenario::{PlannerSettings, ValidScenario, ValidUav};

/// One UAV's planning result, before the rendezvous.
#[derive(Clone, Debug)]
pub struct UavPath {
    /// The UAV.
    pub uav_id: String,
    /// Who made the path: the planner's name; `Direct` when the direct Dubins path from
    /// start to goal was already threat free (no search); a swarm planner's name (the
    /// scenario's, or IBats-PPG for the RRT family) with `+ reference seed` when the
    /// planner's result was not flyable and a swarm run seeded with the exact reference
    /// path was; `Reference` when the reference path was the fallback.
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
    let evaluations = settings.evaluations;
    PlannerConfig {
        population: settings.population as usize,
        swarm: SwarmPlannerConfig {
            waypoints: WaypointCount::Fixed(settings.waypoints as usize),
            objective: swarm_objective,
            max_iterations: settings.iterations as usize,
            max_evaluations: evaluations,
            ..SwarmPlannerConfig::default()
        },
        rrt: RrtParams {
            step_m: settings.rrt.step_m,
            goal_tolerance_m: settings.rrt.goal_tolerance_m,
            max_iterations: settings.rrt.iterations as usize,
            max_evaluations: evaluations,
            ..RrtParams::paper()
        },
        sas: SasParams {
            min_step_m: settings.rrt.step_m,
            max_step_m: settings.rrt.max_step_m,
            ..SasParams::paper()
        },
        rrt_star: RrtStarParams {
            rewire_radius_cap_m: settings.rrt.rewire_radius_m,
            ..RrtStarParams::paper()
        },
    }
}

/// The planners of the planning stage: the scenario's, and the swarm planner seeding one
/// individual with the reference path (the first rescue).
struct Planners {
    main: Box<dyn Planner>,
    seeded: Box<dyn Planner>,
    hint: &'static str,
    area: Aabb,
    deadline: Option<Deadline>,
}

/// Plans every UAV in parallel against its threat field ([`ValidUav::threat_field`]): one
/// result per UAV, in scenario order (a UAV's failure does not stop the others).
///
/// # Errors
/// [`PipelineError::PlannerConfig`] when the planner rejects its settings.
pub(super) fn plan_paths(
    scenario: &ValidScenario,
    swarm_objective: PathObjective,
    excluded: &std::collections::BTreeMap<String, String>,
    observer: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<Vec<Result<UavPath, PipelineError>>, PipelineError> {
    let settings = scenario.planner();
    // The deadline counts from the start of the planning stage.
    let deadline = settings
        .deadline_s
        .map(|s| Deadline::after(std::time::Duration::from_secs_f64(s.max(0.0))));
    // Planners are immutable and Sync: one serves every UAV.
    let config = planner_config(settings, swarm_objective);
    let config_error = |source| PipelineError::PlannerConfig {
        kind: settings.method,
        source,
    };
    let main = build_planner(settings.method, &config).map_err(config_error)?;
    // The first rescue: the scenario's swarm planner, or IBats-PPG for the RRT family (it
    // optimises the smoothed path), seeding one individual with the reference path.
    let seeded_kind = if settings.method.is_swarm() {
        settings.method
    } else {
        PlannerKind::IbatsPpg
    };
    let mut seeded_config = config.clone();
    seeded_config.swarm.reference_seed = true;
    let seeded = build_planner(seeded_kind, &seeded_config).map_err(config_error)?;
    let area = scenario.area();
    let planners = Planners {
        main,
        seeded,
        hint: rescue_hint(settings.method, swarm_objective),
        area: Aabb::from_points(area.min, area.max),
        deadline,
    };
    // Every outcome, in scenario order whatever the thread count.
    Ok(scenario
        .uavs()
        .par_iter()
        .map(|uav| {
            let planned = match excluded.get(&uav.uav_id) {
                Some(reason) => Err(PipelineError::Infeasible {
                    uav_id: uav.uav_id.clone(),
                    reason: reason.clone(),
                }),
                None => plan_uav(scenario, &planners, uav),
            };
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

/// Plans one UAV: the direct Dubins path when it is threat free; otherwise waypoints with
/// the planner and the flyable chain through them; when that chain is not threat free (an
/// approximate result, an exhausted RRT budget, a smoothed path entering a threat), a
/// swarm run seeded with the reference path, then the reference path itself.
fn plan_uav(
    scenario: &ValidScenario,
    planners: &Planners,
    uav: &ValidUav,
) -> Result<UavPath, PipelineError> {
    let r_max_m = uav.r_max_m();
    let request = PlanRequest::new(uav.start, uav.goal, uav.threat_field(), r_max_m)
        .with_area(planners.area)
        .with_deadline(planners.deadline);
    let finish = |planner: String, stats: PlanStats, flyable: FlyablePath| UavPath {
        uav_id: uav.uav_id.clone(),
        planner,
        stats,
        polyline_length_m: path::polyline_length_m(&flyable.waypoints),
        waypoints: flyable.waypoints,
        chain: flyable.chain,
        r_max_m,
    };
    if let Some(flyable) = rescue::direct(&request) {
        let stats = PlanStats {
            length_m: flyable.waypoints[0].distance(flyable.waypoints[1]),
            nodes: 2,
            ..PlanStats::default()
        };
        return Ok(finish("Direct".to_owned(), stats, flyable));
    }
    let planner = planners.main.as_ref();
    let name = planner.name().to_owned();
    let seed = scenario.planner().seed;
    let outcome = planner
        .plan(&request, &mut derive_rng(seed, uav.index as u64))
        .map_err(|source| PipelineError::Planner {
            uav_id: uav.uav_id.clone(),
            planner: name.clone(),
            source,
        })?;
    let pruning = scenario.planner().method.waypoint_pruning();
    let error = match flyable_path(&request, &outcome, pruning) {
        Ok(flyable) => return Ok(finish(name, outcome.stats, flyable)),
        Err(e) => e,
    };
    if rescuable(&error) {
        let seeded = planners.seeded.as_ref();
        if let Ok(again) = seeded.plan(&request, &mut derive_rng(seed, uav.index as u64))
            && let Ok(flyable) = flyable_path(&request, &again, WaypointPruning::Keep)
        {
            let seeded_name = format!("{} + reference seed", seeded.name());
            return Ok(finish(seeded_name, again.stats, flyable));
        }
        if let Some(flyable) = rescue::reference_fallback(&request) {
            let mut stats = outcome.stats.clone();
            stats.length_m = path::polyline_length_m(&flyable.waypoints);
            stats.nodes = flyable.waypoints.len();
            return Ok(finish("Reference".to_owned(), stats, flyable));
        }
    }
    Err(match error {
        FlyableError::NoPath { status } => PipelineError::NoPath {
            uav_id: uav.uav_id.clone(),
            planner: name,
            status,
        },
        FlyableError::EntersThreat {
            radius_m,
            exposure_m,
        } => PipelineError::SmoothedPathEntersThreat {
            uav_id: uav.uav_id.clone(),
            radius_m,
            exposure_m,
            hint: planners.hint,
        },
        source => PipelineError::Path {
            uav_id: uav.uav_id.clone(),
            source,
        },
    })
}

/// The planner's result is not flyable but a threat-free route may still exist: an
/// approximate result, an exhausted budget or a smoothed path entering a threat (not a
/// start or goal inside a threat, nor a proved disconnection).
fn rescuable(error: &FlyableError) -> bool {
    match error {
        FlyableError::NoPath { status } => matches!(
            status,
            PlanStatus::Approximate { .. }
                | PlanStatus::Infeasible {
                    reason: InfeasibleReason::BudgetExhausted { .. }
                }
        ),
        FlyableError::EntersThreat { .. } => true,
        _ => false,
    }
}
