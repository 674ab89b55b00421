//! RRT*: RRT with choose-parent and rewiring.

use sead_swarm::{StopReason, SwarmRng};
use serde::{Deserialize, Serialize};

use super::sampling::{sample, segment_free, steer};
use super::tree::Tree;
use super::{RrtParams, close_at, open, positive};
use crate::{InfeasibleReason, PlanOutcome, PlanRequest, Planner, PpgError};

/// Rewiring rule and stop rule of RRT*.
///
/// The rewiring radius for a tree of n nodes is `min(gamma * sqrt(ln n / n), rewire_radius_cap_m)`
/// with gamma = 2 sqrt(3/2) sqrt(A / pi) (Karaman and Frazzoli 2011, d = 2), A being the area
/// of the search box (an upper bound of the free area).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RrtStarParams {
    /// Largest rewiring radius, metres (default 3 km, three default steps: rewiring
    /// over a few km is what straightens an RRT* path across a 40 km field; the paper's
    /// setting, [`RrtStarParams::paper`], is 3 of its steps, 0.45 km).
    pub rewire_radius_cap_m: f64,
    /// Stop at the first path instead of spending the whole budget improving it
    /// (default `false`: RRT* as published).
    pub stop_at_first_solution: bool,
}

impl Default for RrtStarParams {
    fn default() -> Self {
        Self {
            rewire_radius_cap_m: 3_000.0,
            stop_at_first_solution: false,
        }
    }
}

impl RrtStarParams {
    /// The setting of the Table 3 reproduction: a 0.45 km cap (3 paper steps), the whole
    /// budget spent.
    pub fn paper() -> Self {
        Self {
            rewire_radius_cap_m: 450.0,
            stop_at_first_solution: false,
        }
    }
}

/// RRT*: RRT with choose-parent and rewiring inside the shrinking radius of
/// [`RrtStarParams`]; runs the whole budget and returns the cheapest path reaching the goal.
#[derive(Clone, Debug, Default)]
pub struct RrtStar {
    params: RrtParams,
    star: RrtStarParams,
}

impl RrtStar {
    /// An RRT*.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] for a bad parameter.
    pub fn new(params: RrtParams, star: RrtStarParams) -> Result<Self, PpgError> {
        params.check()?;
        positive("rewire_radius_cap_m", star.rewire_radius_cap_m)?;
        Ok(Self { params, star })
    }
}

impl Planner for RrtStar {
    fn name(&self) -> &str {
        "RRT*"
    }

    fn plan(&self, req: &PlanRequest<'_>, rng: &mut SwarmRng) -> Result<PlanOutcome, PpgError> {
        let p = &self.params;
        let mut o = match open(req, p)? {
            Ok(opening) => opening,
            Err(outcome) => return Ok(outcome),
        };
        let (field, goal) = (o.field, o.goal);
        let size = o.region.size();
        let gamma_m = 2.0 * 1.5f64.sqrt() * (size.x * size.y / std::f64::consts::PI).sqrt();
        let cap_m = self.star.rewire_radius_cap_m;
        let mut tree = Tree::new(o.start, o.region, cap_m.max(2.0 * p.step_m));
        // Nodes with a free segment to the goal within tolerance.
        let mut goal_nodes: Vec<u32> = Vec::new();
        if o.goal_in_reach {
            goal_nodes.push(0);
        }
        let mut near: Vec<u32> = Vec::new();
        let mut stack: Vec<u32> = Vec::new();
        let mut iterations = 0;
        let mut stopped_by = Some(StopReason::MaxIterations);
        for it in 1..=p.max_iterations {
            if self.star.stop_at_first_solution && !goal_nodes.is_empty() {
                stopped_by = None;
                break;
            }
            if let Some(reason) = o.budget_spent() {
                stopped_by = Some(reason);
                break;
            }
            iterations = it;
            let q = sample(rng, o.region, goal, p.goal_bias);
            let nearest = tree.nearest(q);
            let from = tree.pts[nearest as usize];
            let new = steer(from, q, p.step_m);
            let d = from.distance(new);
            if d < 1e-9 || !segment_free(field, from, new, &mut o.evaluations) {
                continue;
            }
            let n = (tree.len() + 1) as f64;
            let radius_m = (gamma_m * (n.ln() / n).sqrt()).min(cap_m);
            near.clear();
            tree.grid.within(&tree.pts, new, radius_m, &mut near);
            // Choose the parent.
            let mut parent = nearest;
            let mut cost_m = tree.cost_m[nearest as usize] + d;
            for &j in &near {
                if j == nearest {
                    continue;
                }
                let c = tree.cost_m[j as usize] + tree.pts[j as usize].distance(new);
                if c < cost_m && segment_free(field, tree.pts[j as usize], new, &mut o.evaluations)
                {
                    parent = j;
                    cost_m = c;
                }
            }
            let k = tree.add(new, parent, cost_m);
            // Rewire.
            for &j in &near {
                if j == parent {
                    continue;
                }
                let pj = tree.pts[j as usize];
                let c = cost_m + new.distance(pj);
                if c < tree.cost_m[j as usize] - 1e-9
                    && segment_free(field, new, pj, &mut o.evaluations)
                {
                    tree.reparent(j, k, c, &mut stack);
                }
            }
            let dg = new.distance(goal);
            o.closest_m = o.closest_m.min(dg);
            if dg <= p.goal_tolerance_m && segment_free(field, new, goal, &mut o.evaluations) {
                goal_nodes.push(k);
            }
        }
        let best = goal_nodes.iter().copied().min_by(|&a, &b| {
            let ca = tree.cost_m[a as usize] + tree.pts[a as usize].distance(goal);
            let cb = tree.cost_m[b as usize] + tree.pts[b as usize].distance(goal);
            ca.total_cmp(&cb).then(a.cmp(&b))
        });
        let mut stats = o.stats(tree.len(), iterations);
        stats.stopped_by = stopped_by;
        match best {
            Some(k) => Ok(PlanOutcome::checked(
                field,
                close_at(tree.path_from_root(k), goal),
                stats,
            )),
            None => Ok(PlanOutcome::infeasible(
                InfeasibleReason::BudgetExhausted {
                    iterations,
                    closest_m: o.closest_m,
                },
                stats,
            )),
        }
    }
}
