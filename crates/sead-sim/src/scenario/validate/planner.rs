//! Planner step: the planner settings and the arrival offsets.

use super::checker::Checker;
use super::limits::{MISSION_TIME_S, check_planner_limits};
use super::uavs::UavIds;
use crate::error::ProblemKind;
use crate::scenario::{ArrivalMode, Scenario};

/// Checks the planner settings: counts at least their minimum, steps positive and ordered.
pub(super) fn check_planner(s: &Scenario, cx: &mut Checker<'_>) {
    let p = &s.planner;
    cx.at_least("planner.waypoints", p.waypoints.into(), 1);
    cx.at_least("planner.population", p.population.into(), 2);
    cx.at_least("planner.iterations", p.iterations.into(), 1);
    cx.at_least("planner.rrt.iterations", p.rrt.iterations.into(), 1);
    let step = cx.positive("planner.rrt.step_m".into(), p.rrt.step_m, "m");
    let max_step = cx.positive("planner.rrt.max_step_m".into(), p.rrt.max_step_m, "m");
    if let (Some(step_m), Some(max_step_m)) = (step, max_step)
        && max_step_m < step_m
    {
        cx.push(
            "planner.rrt.max_step_m".into(),
            ProblemKind::StepRangeReversed { step_m, max_step_m },
        );
    }
    cx.positive(
        "planner.rrt.goal_tolerance_m".into(),
        p.rrt.goal_tolerance_m,
        "m",
    );
    cx.positive(
        "planner.rrt.rewire_radius_m".into(),
        p.rrt.rewire_radius_m,
        "m",
    );
    if let Some(e) = p.evaluations {
        cx.at_least("planner.evaluations", e, 1);
    }
    if let Some(d) = p.deadline_s {
        cx.non_negative("planner.deadline_s".into(), d, "s");
    }
    check_planner_limits(s, cx);
}

/// Checks the arrival offsets (finite, >= 0, known UAVs) and returns each UAV's offset,
/// seconds, in UAV order (0 where none is given).
pub(super) fn check_arrival(s: &Scenario, cx: &mut Checker<'_>, ids: &UavIds<'_>) -> Vec<f64> {
    let mut offsets = vec![0.0; s.uavs.len()];
    if let ArrivalMode::TimeOnTarget { at_s, .. } = &s.arrival {
        cx.non_negative("arrival.at_s".into(), *at_s, "s")
            .filter(|&t| cx.within("arrival.at_s".into(), t, &MISSION_TIME_S));
    }
    if let ArrivalMode::Offsets { offsets_s } | ArrivalMode::TimeOnTarget { offsets_s, .. } =
        &s.arrival
    {
        for (uav_id, &value) in offsets_s {
            let path = format!("arrival.offsets_s.{uav_id}");
            let v = cx
                .non_negative(path.clone(), value, "s")
                .filter(|&v| cx.within(path.clone(), v, &MISSION_TIME_S));
            match ids.index_of(uav_id) {
                None => cx.push(
                    path,
                    ProblemKind::UnknownUav {
                        uav_id: uav_id.clone(),
                        known: ids.known().to_owned(),
                    },
                ),
                Some(u) => {
                    if let (Some(v), Some(slot)) = (v, offsets.get_mut(u)) {
                        *slot = v;
                    }
                }
            }
        }
    }
    offsets
}
