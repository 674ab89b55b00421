//! The RRT family of Table 3: RRT, bidirectional RRT (BERRT), self-adaptive-step RRT
//! (SAS-RRT) and RRT*. Every edge is checked exactly with [`ThreatField::intersects`] on a
//! [`Segment`], never by sampling.
//!
//! Common rules (paper Sec. 6.1 settings as defaults, [`RrtParams::default`]): samples are
//! uniform in the search box of Eqs. (7)-(8) except that with probability `goal_bias`
//! (default 0.05) the sample is the goal (for BERRT: the other tree's root); the nearest
//! node is steered towards the sample by at most one step; the goal is reached when a new
//! node lies within `goal_tolerance_m` of it and the segment to the goal is free, and the
//! goal position is then appended, so every path ends exactly at the goal.

use std::time::Instant;

use rand::Rng;
use sead_geom::{Aabb, Point2, Primitive, Segment, ThreatField};
use sead_swarm::SwarmRng;
use serde::{Deserialize, Serialize};

use crate::plan::{empty_stats, prepare};
use crate::{InfeasibleReason, PlanOutcome, PlanRequest, PlanStats, Planner, PpgError, SearchBox};

/// Parameters shared by the RRT family; `Default` is the paper's Sec. 6.1 setting.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RrtParams {
    /// Steering step, metres (paper: 0.15 km). SAS-RRT uses its own range instead.
    pub step_m: f64,
    /// Goal tolerance ("search accuracy"), metres (paper: 0.2 km).
    pub goal_tolerance_m: f64,
    /// Samples drawn at most (paper: 500).
    pub max_iterations: usize,
    /// Probability that a sample is the goal (not given by the paper; default 0.05).
    pub goal_bias: f64,
    /// Sampling region, Eqs. (7)-(8) as for the swarm planners.
    pub search_box: SearchBox,
}

impl Default for RrtParams {
    fn default() -> Self {
        Self {
            step_m: 150.0,
            goal_tolerance_m: 200.0,
            max_iterations: 500,
            goal_bias: 0.05,
            search_box: SearchBox::default(),
        }
    }
}

fn bad(name: &'static str, reason: String) -> PpgError {
    PpgError::InvalidParameter { name, reason }
}

fn positive(name: &'static str, v: f64) -> Result<(), PpgError> {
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

const NONE: u32 = u32::MAX;
/// Below this many nodes a linear scan beats the grid.
const LINEAR_SCAN_MAX: usize = 256;

/// A uniform grid of singly linked node lists: O(1) insertion, ring-search nearest
/// neighbour, box-scan radius queries; queries allocate nothing.
#[derive(Clone, Debug)]
struct Grid {
    min: Point2,
    cell_m: f64,
    nx: usize,
    ny: usize,
    head: Vec<u32>,
    next: Vec<u32>,
}

impl Grid {
    fn new(region: Aabb, min_cell_m: f64) -> Self {
        let size = region.size();
        let cell_m = (size.x.max(size.y) / 128.0).max(min_cell_m).max(1e-6);
        let nx = ((size.x / cell_m).ceil() as usize).clamp(1, 4096);
        let ny = ((size.y / cell_m).ceil() as usize).clamp(1, 4096);
        Self {
            min: region.min,
            cell_m,
            nx,
            ny,
            head: vec![NONE; nx * ny],
            next: Vec::new(),
        }
    }

    #[inline]
    fn cell_of(&self, p: Point2) -> (usize, usize) {
        let i = ((p.x - self.min.x) / self.cell_m).floor().max(0.0) as usize;
        let j = ((p.y - self.min.y) / self.cell_m).floor().max(0.0) as usize;
        (i.min(self.nx - 1), j.min(self.ny - 1))
    }

    fn insert(&mut self, index: u32, p: Point2) {
        let (i, j) = self.cell_of(p);
        let c = j * self.nx + i;
        self.next.push(self.head[c]);
        self.head[c] = index;
    }

    #[inline]
    fn scan_cell(&self, pts: &[Point2], i: usize, j: usize, q: Point2, best: &mut (f64, u32)) {
        let mut k = self.head[j * self.nx + i];
        while k != NONE {
            let d2 = pts[k as usize].distance_squared(q);
            if d2 < best.0 || (d2 == best.0 && k < best.1) {
                *best = (d2, k);
            }
            k = self.next[k as usize];
        }
    }

    /// Index of the node nearest to `q` (ties to the lower index); `pts` non-empty.
    fn nearest(&self, pts: &[Point2], q: Point2) -> u32 {
        let linear = |pts: &[Point2]| {
            let mut best = (f64::INFINITY, 0u32);
            for (k, p) in pts.iter().enumerate() {
                let d2 = p.distance_squared(q);
                if d2 < best.0 {
                    best = (d2, k as u32);
                }
            }
            best.1
        };
        if pts.len() <= LINEAR_SCAN_MAX {
            return linear(pts);
        }
        let (ci, cj) = self.cell_of(q);
        let (ci, cj) = (ci as i64, cj as i64);
        let (nx, ny) = (self.nx as i64, self.ny as i64);
        let mut best = (f64::INFINITY, NONE);
        let mut scanned = 0usize;
        for r in 0i64.. {
            if r > nx.max(ny) {
                break;
            }
            let mut visit = |i: i64, j: i64, best: &mut (f64, u32)| {
                if i >= 0 && j >= 0 && i < nx && j < ny {
                    scanned += 1;
                    self.scan_cell(pts, i as usize, j as usize, q, best);
                }
            };
            if r == 0 {
                visit(ci, cj, &mut best);
            } else {
                for i in ci - r..=ci + r {
                    visit(i, cj - r, &mut best);
                    visit(i, cj + r, &mut best);
                }
                for j in cj - r + 1..=cj + r - 1 {
                    visit(ci - r, j, &mut best);
                    visit(ci + r, j, &mut best);
                }
            }
            // Nodes in rings beyond r are at least r cells away.
            let bound = r as f64 * self.cell_m;
            if best.1 != NONE && best.0 <= bound * bound {
                return best.1;
            }
            if scanned > pts.len() {
                return linear(pts);
            }
        }
        if best.1 == NONE { linear(pts) } else { best.1 }
    }

    /// Appends to `out` every node within `radius_m` of `q`.
    fn within(&self, pts: &[Point2], q: Point2, radius_m: f64, out: &mut Vec<u32>) {
        let (i0, j0) = self.cell_of(Point2::new(q.x - radius_m, q.y - radius_m));
        let (i1, j1) = self.cell_of(Point2::new(q.x + radius_m, q.y + radius_m));
        let r2 = radius_m * radius_m;
        for j in j0..=j1 {
            for i in i0..=i1 {
                let mut k = self.head[j * self.nx + i];
                while k != NONE {
                    if pts[k as usize].distance_squared(q) <= r2 {
                        out.push(k);
                    }
                    k = self.next[k as usize];
                }
            }
        }
    }
}

/// A search tree: points, parents, path costs and child lists (for RRT* rewiring).
#[derive(Clone, Debug)]
struct Tree {
    pts: Vec<Point2>,
    parent: Vec<u32>,
    cost_m: Vec<f64>,
    first_child: Vec<u32>,
    next_sibling: Vec<u32>,
    grid: Grid,
}

impl Tree {
    fn new(root: Point2, region: Aabb, min_cell_m: f64) -> Self {
        let mut t = Self {
            pts: Vec::new(),
            parent: Vec::new(),
            cost_m: Vec::new(),
            first_child: Vec::new(),
            next_sibling: Vec::new(),
            grid: Grid::new(region, min_cell_m),
        };
        t.add(root, NONE, 0.0);
        t
    }

    fn len(&self) -> usize {
        self.pts.len()
    }

    fn add(&mut self, p: Point2, parent: u32, cost_m: f64) -> u32 {
        let k = self.pts.len() as u32;
        self.pts.push(p);
        self.parent.push(parent);
        self.cost_m.push(cost_m);
        self.first_child.push(NONE);
        self.next_sibling.push(NONE);
        if parent != NONE {
            self.next_sibling[k as usize] = self.first_child[parent as usize];
            self.first_child[parent as usize] = k;
        }
        self.grid.insert(k, p);
        k
    }

    fn nearest(&self, q: Point2) -> u32 {
        self.grid.nearest(&self.pts, q)
    }

    /// Moves `node` under `new_parent` with path cost `new_cost_m`, updating its subtree.
    fn reparent(&mut self, node: u32, new_parent: u32, new_cost_m: f64, stack: &mut Vec<u32>) {
        let old = self.parent[node as usize];
        if old != NONE {
            // Unlink from the old parent's child list.
            let mut k = self.first_child[old as usize];
            if k == node {
                self.first_child[old as usize] = self.next_sibling[node as usize];
            } else {
                while k != NONE {
                    let nk = self.next_sibling[k as usize];
                    if nk == node {
                        self.next_sibling[k as usize] = self.next_sibling[node as usize];
                        break;
                    }
                    k = nk;
                }
            }
        }
        self.parent[node as usize] = new_parent;
        self.next_sibling[node as usize] = self.first_child[new_parent as usize];
        self.first_child[new_parent as usize] = node;
        let delta = new_cost_m - self.cost_m[node as usize];
        stack.clear();
        stack.push(node);
        while let Some(k) = stack.pop() {
            self.cost_m[k as usize] += delta;
            let mut c = self.first_child[k as usize];
            while c != NONE {
                stack.push(c);
                c = self.next_sibling[c as usize];
            }
        }
    }

    /// Points from the root to `node`.
    fn path_from_root(&self, node: u32) -> Vec<Point2> {
        let mut out = Vec::new();
        let mut k = node;
        while k != NONE {
            out.push(self.pts[k as usize]);
            k = self.parent[k as usize];
        }
        out.reverse();
        out
    }
}

#[inline]
fn segment_free(field: &ThreatField, a: Point2, b: Point2, evaluations: &mut u64) -> bool {
    *evaluations += 1;
    !field.intersects(&Primitive::Segment(Segment::new(a, b)))
}

#[inline]
fn sample(rng: &mut SwarmRng, region: Aabb, target: Point2, bias: f64) -> Point2 {
    let biased = rng.random::<f64>() < bias;
    if biased {
        target
    } else {
        Point2::new(
            region.min.x + rng.random::<f64>() * (region.max.x - region.min.x),
            region.min.y + rng.random::<f64>() * (region.max.y - region.min.y),
        )
    }
}

#[inline]
fn steer(from: Point2, to: Point2, step_m: f64) -> Point2 {
    let d = from.distance(to);
    if d <= step_m {
        to
    } else {
        from.lerp(to, step_m / d)
    }
}

/// How far one extension goes.
#[derive(Clone, Copy, Debug)]
enum StepRule {
    Fixed(f64),
    /// clamp(gain * clearance(nearest), min, max).
    Adaptive {
        min_m: f64,
        max_m: f64,
        gain: f64,
    },
}

impl StepRule {
    #[inline]
    fn step_m(&self, field: &ThreatField, from: Point2) -> f64 {
        match *self {
            StepRule::Fixed(s) => s,
            StepRule::Adaptive { min_m, max_m, gain } => {
                let c = field.clearance_m(from);
                if c.is_finite() {
                    (gain * c).clamp(min_m, max_m)
                } else {
                    max_m
                }
            }
        }
    }

    fn max_m(&self) -> f64 {
        match *self {
            StepRule::Fixed(s) => s,
            StepRule::Adaptive { max_m, .. } => max_m,
        }
    }
}

/// Extends `tree` one step towards `q`; the new node, or `None` when blocked or degenerate.
fn extend(
    tree: &mut Tree,
    field: &ThreatField,
    q: Point2,
    rule: StepRule,
    evaluations: &mut u64,
) -> Option<u32> {
    let near = tree.nearest(q);
    let from = tree.pts[near as usize];
    let new = steer(from, q, rule.step_m(field, from));
    let d = from.distance(new);
    if d < 1e-9 || !segment_free(field, from, new, evaluations) {
        return None;
    }
    let cost = tree.cost_m[near as usize] + d;
    Some(tree.add(new, near, cost))
}

/// Appends `goal` unless the path already ends there.
fn close_at(mut path: Vec<Point2>, goal: Point2) -> Vec<Point2> {
    if path.last().is_none_or(|p| p.distance(goal) > 1e-9) {
        path.push(goal);
    }
    path
}

fn stats_with(tree_size: usize, evaluations: u64, iterations: usize, t0: Instant) -> PlanStats {
    let mut s = empty_stats();
    s.tree_size = tree_size;
    s.evaluations = evaluations;
    s.iterations = iterations;
    s.elapsed = t0.elapsed();
    s
}

/// Single-tree RRT with a fixed or adaptive step; stops at the first path.
fn plan_single(
    req: &PlanRequest<'_>,
    rng: &mut SwarmRng,
    params: &RrtParams,
    rule: StepRule,
) -> Result<PlanOutcome, PpgError> {
    let t0 = Instant::now();
    let field = match prepare(req)? {
        Ok(f) => f,
        Err(reason) => return Ok(PlanOutcome::infeasible(reason, stats_with(0, 0, 0, t0))),
    };
    let (start, goal) = (req.start.position, req.goal.position);
    let region = params.search_box.region(start, goal);
    let mut tree = Tree::new(start, region, 2.0 * rule.max_m());
    let mut evaluations = 0u64;
    let mut closest_m = start.distance(goal);
    if closest_m <= params.goal_tolerance_m && segment_free(field, start, goal, &mut evaluations) {
        let path = close_at(vec![start], goal);
        return Ok(PlanOutcome::checked(
            field,
            path,
            stats_with(1, evaluations, 0, t0),
        ));
    }
    for it in 1..=params.max_iterations {
        let q = sample(rng, region, goal, params.goal_bias);
        let Some(k) = extend(&mut tree, field, q, rule, &mut evaluations) else {
            continue;
        };
        let p = tree.pts[k as usize];
        let d = p.distance(goal);
        closest_m = closest_m.min(d);
        if d <= params.goal_tolerance_m && segment_free(field, p, goal, &mut evaluations) {
            let path = close_at(tree.path_from_root(k), goal);
            let stats = stats_with(tree.len(), evaluations, it, t0);
            return Ok(PlanOutcome::checked(field, path, stats));
        }
    }
    let reason = InfeasibleReason::BudgetExhausted {
        iterations: params.max_iterations,
        closest_m,
    };
    let stats = stats_with(tree.len(), evaluations, params.max_iterations, t0);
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

/// Step range and rule of SAS-RRT.
///
/// The source of SAS-RRT (the paper's reference [38]) is not available; the rule chosen here:
/// the step from the nearest node `n` is `clamp(clearance_gain * clearance(n), min_step_m,
/// max_step_m)`, where `clearance(n)` is the distance from `n` to the nearest threat. With the
/// defaults (0.15 km, 0.3 km, gain 0.5) the tree takes 0.3 km steps when at least 0.6 km from
/// every threat and shrinks to 0.15 km near threats.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SasParams {
    /// Smallest step, metres (paper: 0.15 km).
    pub min_step_m: f64,
    /// Largest step, metres (paper: 0.3 km).
    pub max_step_m: f64,
    /// Step per metre of clearance (default 0.5).
    pub clearance_gain: f64,
}

impl Default for SasParams {
    fn default() -> Self {
        Self {
            min_step_m: 150.0,
            max_step_m: 300.0,
            clearance_gain: 0.5,
        }
    }
}

/// SAS-RRT: RRT with the self-adaptive step of [`SasParams`]; `params.step_m` is unused.
#[derive(Clone, Debug, Default)]
pub struct SasRrt {
    params: RrtParams,
    sas: SasParams,
}

impl SasRrt {
    /// A SAS-RRT.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] for a bad parameter or `min_step_m > max_step_m`.
    pub fn new(params: RrtParams, sas: SasParams) -> Result<Self, PpgError> {
        params.check()?;
        positive("min_step_m", sas.min_step_m)?;
        positive("max_step_m", sas.max_step_m)?;
        positive("clearance_gain", sas.clearance_gain)?;
        if sas.min_step_m > sas.max_step_m {
            return Err(bad(
                "min_step_m",
                format!(
                    "{} m exceeds max_step_m {} m",
                    sas.min_step_m, sas.max_step_m
                ),
            ));
        }
        Ok(Self { params, sas })
    }
}

impl Planner for SasRrt {
    fn name(&self) -> &str {
        "SAS-RRT"
    }

    fn plan(&self, req: &PlanRequest<'_>, rng: &mut SwarmRng) -> Result<PlanOutcome, PpgError> {
        let rule = StepRule::Adaptive {
            min_m: self.sas.min_step_m,
            max_m: self.sas.max_step_m,
            gain: self.sas.clearance_gain,
        };
        plan_single(req, rng, &self.params, rule)
    }
}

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
        let t0 = Instant::now();
        let p = &self.params;
        let field = match prepare(req)? {
            Ok(f) => f,
            Err(reason) => return Ok(PlanOutcome::infeasible(reason, stats_with(0, 0, 0, t0))),
        };
        let (start, goal) = (req.start.position, req.goal.position);
        let region = p.search_box.region(start, goal);
        let mut trees = [
            Tree::new(start, region, 2.0 * p.step_m),
            Tree::new(goal, region, 2.0 * p.step_m),
        ];
        let mut evaluations = 0u64;
        let mut closest_m = start.distance(goal);
        if closest_m <= p.goal_tolerance_m && segment_free(field, start, goal, &mut evaluations) {
            let path = close_at(vec![start], goal);
            return Ok(PlanOutcome::checked(
                field,
                path,
                stats_with(2, evaluations, 0, t0),
            ));
        }
        let rule = StepRule::Fixed(p.step_m);
        for it in 1..=p.max_iterations {
            // Tree `a` grows towards the sample, tree `b` connects.
            let a = (it - 1) % 2;
            let b = 1 - a;
            let target = trees[b].pts[0];
            let q = sample(rng, region, target, p.goal_bias);
            let Some(ka) = extend(&mut trees[a], field, q, rule, &mut evaluations) else {
                continue;
            };
            let pa = trees[a].pts[ka as usize];
            let mut kb = trees[b].nearest(pa);
            let joined = loop {
                let pb = trees[b].pts[kb as usize];
                let d = pb.distance(pa);
                closest_m = closest_m.min(d);
                if d <= p.goal_tolerance_m && segment_free(field, pb, pa, &mut evaluations) {
                    break Some(kb);
                }
                let next = steer(pb, pa, p.step_m);
                let step = pb.distance(next);
                if step < 1e-9 || !segment_free(field, pb, next, &mut evaluations) {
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
                return Ok(PlanOutcome::checked(
                    field,
                    path,
                    stats_with(size, evaluations, it, t0),
                ));
            }
        }
        let reason = InfeasibleReason::BudgetExhausted {
            iterations: p.max_iterations,
            closest_m,
        };
        let size = trees[0].len() + trees[1].len();
        Ok(PlanOutcome::infeasible(
            reason,
            stats_with(size, evaluations, p.max_iterations, t0),
        ))
    }
}

/// Rewiring rule and stop rule of RRT*.
///
/// The rewiring radius for a tree of n nodes is `min(gamma * sqrt(ln n / n), rewire_radius_cap_m)`
/// with gamma = 2 sqrt(3/2) sqrt(A / pi) (Karaman and Frazzoli 2011, d = 2), A being the area
/// of the search box (an upper bound of the free area).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RrtStarParams {
    /// Largest rewiring radius, metres (default 3 steps, 0.45 km).
    pub rewire_radius_cap_m: f64,
    /// Stop at the first path instead of spending the whole budget improving it
    /// (default `false`: RRT* as published).
    pub stop_at_first_solution: bool,
}

impl Default for RrtStarParams {
    fn default() -> Self {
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
        let t0 = Instant::now();
        let p = &self.params;
        let field = match prepare(req)? {
            Ok(f) => f,
            Err(reason) => return Ok(PlanOutcome::infeasible(reason, stats_with(0, 0, 0, t0))),
        };
        let (start, goal) = (req.start.position, req.goal.position);
        let region = p.search_box.region(start, goal);
        let size = region.size();
        let gamma_m = 2.0 * 1.5f64.sqrt() * (size.x * size.y / std::f64::consts::PI).sqrt();
        let cap_m = self.star.rewire_radius_cap_m;
        let mut tree = Tree::new(start, region, cap_m.max(2.0 * p.step_m));
        let mut evaluations = 0u64;
        let mut closest_m = start.distance(goal);
        // Nodes with a free segment to the goal within tolerance.
        let mut goal_nodes: Vec<u32> = Vec::new();
        if closest_m <= p.goal_tolerance_m && segment_free(field, start, goal, &mut evaluations) {
            goal_nodes.push(0);
        }
        let mut near: Vec<u32> = Vec::new();
        let mut stack: Vec<u32> = Vec::new();
        let mut iterations = 0;
        for it in 1..=p.max_iterations {
            iterations = it;
            if self.star.stop_at_first_solution && !goal_nodes.is_empty() {
                break;
            }
            let q = sample(rng, region, goal, p.goal_bias);
            let nearest = tree.nearest(q);
            let from = tree.pts[nearest as usize];
            let new = steer(from, q, p.step_m);
            let d = from.distance(new);
            if d < 1e-9 || !segment_free(field, from, new, &mut evaluations) {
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
                if c < cost_m && segment_free(field, tree.pts[j as usize], new, &mut evaluations) {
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
                    && segment_free(field, new, pj, &mut evaluations)
                {
                    tree.reparent(j, k, c, &mut stack);
                }
            }
            let dg = new.distance(goal);
            closest_m = closest_m.min(dg);
            if dg <= p.goal_tolerance_m && segment_free(field, new, goal, &mut evaluations) {
                goal_nodes.push(k);
            }
        }
        let best = goal_nodes.iter().copied().min_by(|&a, &b| {
            let ca = tree.cost_m[a as usize] + tree.pts[a as usize].distance(goal);
            let cb = tree.cost_m[b as usize] + tree.pts[b as usize].distance(goal);
            ca.total_cmp(&cb).then(a.cmp(&b))
        });
        let stats = stats_with(tree.len(), evaluations, iterations, t0);
        match best {
            Some(k) => Ok(PlanOutcome::checked(
                field,
                close_at(tree.path_from_root(k), goal),
                stats,
            )),
            None => Ok(PlanOutcome::infeasible(
                InfeasibleReason::BudgetExhausted {
                    iterations,
                    closest_m,
                },
                stats,
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn grid_nearest_matches_brute_force() {
        let region = Aabb {
            min: Point2::new(-1_000.0, 0.0),
            max: Point2::new(20_000.0, 9_000.0),
        };
        let grid_cell = 300.0;
        let mut rng = SwarmRng::seed_from_u64(3);
        let mut tree = Tree::new(Point2::new(0.0, 0.0), region, grid_cell);
        for _ in 0..2_000 {
            let p = sample(&mut rng, region, Point2::ORIGIN, 0.0);
            // Clustered points too, so that some cells are crowded and most empty.
            let p = if rng.random::<f64>() < 0.5 {
                p.lerp(Point2::ORIGIN, 0.9)
            } else {
                p
            };
            tree.add(p, 0, 0.0);
        }
        for _ in 0..500 {
            let q = sample(&mut rng, region, Point2::ORIGIN, 0.0);
            let k = tree.nearest(q) as usize;
            let brute = tree
                .pts
                .iter()
                .map(|p| p.distance_squared(q))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(tree.pts[k].distance_squared(q), brute);
            let mut near = Vec::new();
            tree.grid.within(&tree.pts, q, 700.0, &mut near);
            let count = tree.pts.iter().filter(|p| p.distance(q) <= 700.0).count();
            assert_eq!(near.len(), count);
        }
    }

    #[test]
    fn reparent_updates_subtree_costs() {
        let region = Aabb {
            min: Point2::new(0.0, 0.0),
            max: Point2::new(10.0, 10.0),
        };
        let mut t = Tree::new(Point2::new(0.0, 0.0), region, 1.0);
        let a = t.add(Point2::new(5.0, 0.0), 0, 5.0);
        let b = t.add(Point2::new(5.0, 5.0), a, 10.0);
        let c = t.add(Point2::new(6.0, 5.0), b, 11.0);
        let d = t.add(Point2::new(1.0, 1.0), 0, 2f64.sqrt());
        let mut stack = Vec::new();
        let new_cost = t.cost_m[d as usize] + Point2::new(1.0, 1.0).distance(Point2::new(5.0, 5.0));
        t.reparent(b, d, new_cost, &mut stack);
        assert_eq!(t.parent[b as usize], d);
        assert!((t.cost_m[c as usize] - (new_cost + 1.0)).abs() < 1e-12);
        assert_eq!(t.first_child[a as usize], NONE);
        assert_eq!(
            t.path_from_root(c),
            vec![
                Point2::new(0.0, 0.0),
                Point2::new(1.0, 1.0),
                Point2::new(5.0, 5.0),
                Point2::new(6.0, 5.0)
            ]
        );
    }
}
