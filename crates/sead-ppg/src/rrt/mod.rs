//! The RRT family of Table 3: RRT, bidirectional RRT (BERRT), self-adaptive-step RRT
//! (SAS-RRT) and RRT*. Every edge is checked exactly with [`sead_geom::ThreatField::intersects`] on a
//! [`sead_geom::Segment`], never by sampling.
//!
//! Common rules: samples are uniform in the search box of Eqs. (7)-(8), clipped to the
//! request's area ([`PlanRequest::region`]), except that with probability `goal_bias`
//! (default 0.05) the sample is the goal (for BERRT: the other tree's root); the nearest
//! node is steered towards the sample by at most one step; the goal is reached when a new
//! node lies within `goal_tolerance_m` of it and the segment to the goal is free, and the
//! goal position is then appended, so every path ends exactly at the goal.
//!
//! Stop rule: the sample budget `max_iterations`, the edge-check budget `max_evaluations`
//! and the request's wall-clock deadline, whichever comes first; the outcome's
//! [`PlanStats::stopped_by`] names it. RRT, BERRT and SAS-RRT stop at their first path, so
//! a budget that ends them first leaves no path ([`crate::InfeasibleReason::BudgetExhausted`]);
//! RRT* returns the cheapest path found by then.
//!
//! Layout: [`tree`] holds the search tree and its grid, [`sampling`] the sampling, steering
//! and exact edge check, this module the shared parameters and the opening steps every
//! planner takes ([`open`]); one file per planner.

mod berrt;
mod rrt_star;
mod sampling;
mod sas;
mod single;
mod tree;

use std::time::Instant;

use sead_geom::{Aabb, Point2, ThreatField};
use sead_swarm::{Deadline, StopReason};
use serde::{Deserialize, Serialize};

use crate::plan::prepare;
use crate::{PlanOutcome, PlanRequest, PlanStats, PpgError, SearchBox};

pub use berrt::BiRrt;
pub use rrt_star::{RrtStar, RrtStarParams};
pub use sas::{SasParams, SasRrt};
pub use single::Rrt;

use sampling::segment_free;

/// Parameters shared by the RRT family.
///
/// `Default` is a setting that succeeds on fields the size of the paper's (40 km across,
/// threats a few km wide): 1 km steps, a 1 km goal tolerance, 3 000 samples. The paper's
/// Sec. 6.1 setting ([`RrtParams::paper`]: 0.15 km steps, 500 samples) cannot cross such a
/// field (500 steps of 0.15 km reach at most 75 km of tree, spread over the whole box) and
/// fails on nearly every run; it is kept for the reproduction of Table 3.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RrtParams {
    /// Steering step, metres (default 1 km; paper: 0.15 km). SAS-RRT uses its own range
    /// instead.
    pub step_m: f64,
    /// Goal tolerance ("search accuracy"), metres (default 1 km; paper: 0.2 km).
    pub goal_tolerance_m: f64,
    /// Samples drawn at most (default 3 000; paper: 500).
    pub max_iterations: usize,
    /// Exact edge checks at most (`None`: no such bound). With `max_iterations` and the
    /// request's deadline it makes the stop rule: the first reached ends the search.
    #[serde(default)]
    pub max_evaluations: Option<u64>,
    /// Probability that a sample is the goal (not given by the paper; default 0.05).
    pub goal_bias: f64,
    /// Sampling region, Eqs. (7)-(8) as for the swarm planners.
    pub search_box: SearchBox,
}

impl Default for RrtParams {
    fn default() -> Self {
        Self {
            step_m: 1_000.0,
            goal_tolerance_m: 1_000.0,
            max_iterations: 3_000,
            ..Self::paper()
        }
    }
}

impl RrtParams {
    /// The paper's Sec. 6.1 setting: 0.15 km steps, 0.2 km goal tolerance, 500 samples,
    /// goal bias 0.05, the 5 km search box.
    pub fn paper() -> Self {
        Self {
            step_m: 150.0,
            goal_tolerance_m: 200.0,
            max_iterations: 500,
            max_evaluations: None,
            goal_bias: 0.05,
            search_box: SearchBox::default(),
        }
    }
}

pub(super) fn bad(name: &'static str, reason: String) -> PpgError {
    PpgError::InvalidParameter { name, reason }
}

pub(super) fn positive(name: &'static str, v: f64) -> Result<(), PpgError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(bad(name, format!("must be finite and > 0, got {v} m")))
    }
}

impl RrtParams {
    /// Checks every rule.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] naming the broken field.
    pub fn check(&self) -> Result<(), PpgError> {
        positive("step_m", self.step_m)?;
        positive("goal_tolerance_m", self.goal_tolerance_m)?;
        if self.max_evaluations == Some(0) {
            return Err(bad("max_evaluations", "must be at least 1".into()));
        }
        if !(0.0..=1.0).contains(&self.goal_bias) {
            return Err(bad(
                "goal_bias",
                format!("must be in [0, 1], got {}", self.goal_bias),
            ));
        }
        self.search_box.check()
    }

    /// The same parameters with `max_iterations` samples.
    pub fn with_max_iterations(mut self, max_iterations: usize) -> Self {
        self.max_iterations = max_iterations;
        self
    }
}

/// What every planner of the family knows after its opening steps.
pub(super) struct Opening<'a> {
    /// When planning began.
    pub t0: Instant,
    /// The field to avoid (the request's).
    pub field: &'a ThreatField,
    /// Start position.
    pub start: Point2,
    /// Goal position.
    pub goal: Point2,
    /// The sampling region (the search box of Eqs. 7-8).
    pub region: Aabb,
    /// Exact edge checks so far.
    pub evaluations: u64,
    /// Distance from the goal of the closest node so far, metres (the start's at first).
    pub closest_m: f64,
    /// The start is within the goal tolerance and the segment to the goal is free.
    pub goal_in_reach: bool,
    /// The request's deadline.
    pub deadline: Option<Deadline>,
    /// Edge-check budget.
    pub max_evaluations: Option<u64>,
}

impl Opening<'_> {
    /// The evaluation or wall-time rule that ends the search now, if any (checked before
    /// every sample; the sample budget is the loop's own bound).
    pub fn budget_spent(&self) -> Option<StopReason> {
        if self.max_evaluations.is_some_and(|m| self.evaluations >= m) {
            Some(StopReason::MaxEvaluations)
        } else if self.deadline.is_some_and(|d| d.reached()) {
            Some(StopReason::Deadline)
        } else {
            None
        }
    }

    /// Statistics with the edge checks so far and the time since `t0`.
    pub fn stats(&self, tree_size: usize, iterations: usize) -> PlanStats {
        PlanStats {
            tree_size,
            evaluations: self.evaluations,
            iterations,
            elapsed: self.t0.elapsed(),
            ..PlanStats::default()
        }
    }
}

/// The opening steps of every planner of the family: validate the request, check that start
/// and goal lie outside the field, set up the region and try the goal from the start.
///
/// `Ok(Err(outcome))` is the infeasible outcome to return as it is.
///
/// # Errors
/// A malformed request ([`PlanRequest::validate`]).
pub(super) fn open<'a>(
    req: &PlanRequest<'a>,
    params: &RrtParams,
) -> Result<Result<Opening<'a>, PlanOutcome>, PpgError> {
    let t0 = Instant::now();
    let field = match prepare(req)? {
        Ok(f) => f,
        Err(reason) => {
            let stats = PlanStats {
                elapsed: t0.elapsed(),
                ..PlanStats::default()
            };
            return Ok(Err(PlanOutcome::infeasible(reason, stats)));
        }
    };
    let (start, goal) = (req.start.position, req.goal.position);
    let mut opening = Opening {
        t0,
        field,
        start,
        goal,
        region: req.region(&params.search_box),
        evaluations: 0,
        closest_m: start.distance(goal),
        goal_in_reach: false,
        deadline: req.deadline,
        max_evaluations: params.max_evaluations,
    };
    opening.goal_in_reach = opening.closest_m <= params.goal_tolerance_m
        && segment_free(field, start, goal, &mut opening.evaluations);
    Ok(Ok(opening))
}

/// Appends `goal` unless the path already ends there.
pub(super) fn close_at(mut path: Vec<Point2>, goal: Point2) -> Vec<Point2> {
    if path.last().is_none_or(|p| p.distance(goal) > 1e-9) {
        path.push(goal);
    }
    path
}
