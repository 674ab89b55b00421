//! RRT, and the single-tree search it shares with SAS-RRT.

use sead_swarm::{StopReason, SwarmRng};

use super::sampling::{StepRule, extend, sample, segment_free};
use super::tree::Tree;
use super::{RrtParams, close_at, open};
use crate::{InfeasibleReason, PlanOutcome, PlanRequest, Planner, PpgError};

/// Single-tree RRT with a fixed or adaptive step; stops at the first path.
pub(super) fn plan_single(
    req: &PlanRequest<'_>,
    rng: &mut SwarmRng,
    params: &RrtParams,
    rule: StepRule,
) -> Result<PlanOutcome, PpgError> {
    let mut o = match open(req, params)? {
        Ok(opening) => opening,
        Err(outcome) => return Ok(outcome),
    };
    let (field, goal) = (o.field, o.goal);
    let mut tree = Tree::new(o.start, o.region, 2.0 * rule.max_m());
    if o.goal_in_reach {
        let path = close_at(vec![o.start], goal);
        return Ok(PlanOutcome::checked(field, path, o.stats(1, 0)));
    }
    let mut iterations = 0;
    let mut stopped_by = StopReason::MaxIterations;
    for it in 1..=params.max_iterations {
        if let Some(reason) = o.budget_spent() {
            stopped_by = reason;
            break;
        }
        iterations = it;
        let q = sample(rng, o.region, goal, params.goal_bias);
        let Some(k) = extend(&mut tree, field, q, rule, &mut o.evaluations) else {
            continue;
        };
        let p = tree.pts[k as usize];
        let d = p.distance(goal);
        o.closest_m = o.closest_m.min(d);
        if d <= params.goal_tolerance_m && segment_free(field, p, goal, &mut o.evaluations) {
            let path = close_at(tree.path_from_root(k), goal);
            return Ok(PlanOutcome::checked(field, path, o.stats(tree.len(), it)));
        }
    }
    let reason = InfeasibleReason::BudgetExhausted {
        iterations,
        closest_m: o.closest_m,
    };
    let mut stats = o.stats(tree.len(), iterations);
    stats.stopped_by = Some(stopped_by);
    Ok(PlanOutcome::infeasible(reason, stats))
}

/// RRT (LaValle): one tree from the start, fixed step, stops at the first path.
#[derive(Clone, Debug, Default)]
pub struct Rrt {
    params: RrtParams,
}

impl Rrt {
    /// An RRT with `params`.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] when `params` fail [`RrtParams::check`].
    pub fn new(params: RrtParams) -> Result<Self, PpgError> {
        params.check()?;
        Ok(Self { params })
    }

    /// The parameters.
    pub fn params(&self) -> &RrtParams {
        &self.params
    }
}

impl Planner for Rrt {
    fn name(&self) -> &str {
        "RRT"
    }

    fn plan(&self, req: &PlanRequest<'_>, rng: &mut SwarmRng) -> Result<PlanOutcome, PpgError> {
        plan_single(req, rng, &self.params, StepRule::Fixed(self.params.step_m))
    }
}
