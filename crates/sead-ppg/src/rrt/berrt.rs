//! BERRT, the bidirectional RRT.

use sead_swarm::{StopReason, SwarmRng};

use super::sampling::{StepRule, extend, sample, segment_free, steer};
use super::tree::Tree;
use super::{RrtParams, close_at, open};
use crate::{InfeasibleReason, PlanOutcome, PlanRequest, Planner, PpgError};

/// BERRT, the bidirectional RRT: a tree from the start and one from the goal; each sample
/// extends one tree by a step, then the other tree greedily steps towards the new node
/// (RRT-Connect) until it is blocked or within the goal tolerance with a free joining segment.
/// The trees swap roles every sample; the goal bias samples the other tree's root.
#[derive(Clone, Debug, Default)]
pub struct BiRrt {
    params: RrtParams,
}

impl BiRrt {
    /// A bidirectional RRT.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] when `params` fail [`RrtParams::check`].
    pub fn new(params: RrtParams) -> Result<Self, PpgError> {
        params.check()?;
        Ok(Self { params })
    }
}

impl Planner for BiRrt {
    fn name(&self) -> &str {
        "BERRT"
    }

    fn plan(&self, req: &PlanRequest<'_>, rng: &mut SwarmRng) -> Result<PlanOutcome, PpgError> {
        let p = &self.params;
        let mut o = match open(req, p)? {
            Ok(opening) => opening,
            Err(outcome) => return Ok(outcome),
        };
        let field = o.field;
        let mut trees = [
            Tree::new(o.start, o.region, 2.0 * p.step_m),
            Tree::new(o.goal, o.region, 2.0 * p.step_m),
        ];
        if o.goal_in_reach {
            let path = close_at(vec![o.start], o.goal);
            return Ok(PlanOutcome::checked(field, path, o.stats(2, 0)));
        }
        let rule = StepRule::Fixed(p.step_m);
        let mut iterations = 0;
        let mut stopped_by = StopReason::MaxIterations;
        for it in 1..=p.max_iterations {
            if let Some(reason) = o.budget_spent() {
                stopped_by = reason;
                break;
            }
            iterations = it;
            // Tree `a` grows towards the sample, tree `b` connects.
            let a = (it - 1) % 2;
            let b = 1 - a;
            let target = trees[b].pts[0];
            let q = sample(rng, o.region, target, p.goal_bias);
            let Some(ka) = extend(&mut trees[a], field, q, rule, &mut o.evaluations) else {
                continue;
            };
            let pa = trees[a].pts[ka as usize];
            let mut kb = trees[b].nearest(pa);
            let joined = loop {
                let pb = trees[b].pts[kb as usize];
                let d = pb.distance(pa);
                o.closest_m = o.closest_m.min(d);
                if d <= p.goal_tolerance_m && segment_free(field, pb, pa, &mut o.evaluations) {
                    break Some(kb);
                }
                let next = steer(pb, pa, p.step_m);
                let step = pb.distance(next);
                if step < 1e-9 || !segment_free(field, pb, next, &mut o.evaluations) {
                    break None;
                }
                let cost = trees[b].cost_m[kb as usize] + step;
                kb = trees[b].add(next, kb, cost);
            };
            if let Some(kb) = joined {
                let (ks, kg) = if a == 0 { (ka, kb) } else { (kb, ka) };
                let mut path = trees[0].path_from_root(ks);
                let mut back = trees[1].path_from_root(kg);
                back.reverse();
                for q in back {
                    if path.last().is_none_or(|l| l.distance(q) > 1e-9) {
                        path.push(q);
                    }
                }
                let size = trees[0].len() + trees[1].len();
                return Ok(PlanOutcome::checked(field, path, o.stats(size, it)));
            }
        }
        let reason = InfeasibleReason::BudgetExhausted {
            iterations,
            closest_m: o.closest_m,
        };
        let size = trees[0].len() + trees[1].len();
        let mut stats = o.stats(size, iterations);
        stats.stopped_by = Some(stopped_by);
        Ok(PlanOutcome::infeasible(reason, stats))
    }
}
