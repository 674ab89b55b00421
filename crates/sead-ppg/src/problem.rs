//! The penalty objective of SI-PPG as a [`sead_swarm::Problem`] (paper Sec. 4.3).

use rand::Rng;
use sead_dubins::{DirectedPose, DubinsPath};
use sead_geom::{Aabb, Point2, Pose2, ThreatField};
use sead_swarm::{Problem, SwarmRng};
use serde::{Deserialize, Serialize};

use crate::broad::CircleIndex;

/// The penalty factor delta of Eqs. (16)-(17), metres: the paper's 1000 in its length unit,
/// the kilometre (its coordinates, Table 7 and Sec. 3.2, are in km), i.e. 1000 km = 1e6 m.
///
/// The unit matters: with delta = 1000 m a path through a threat costs only 1 km more than
/// its length, so whenever going around costs more than 1 km the optimiser prefers to cross
/// the threat. At 1e6 m every feasible path beats every infeasible one in this 40 km world,
/// which is what the penalty method needs ("delta is a large positive number", Sec. 4.3.2).
pub const PAPER_PENALTY_DELTA: f64 = 1.0e6;

/// Fitness returned when a Dubins leg cannot be built (never for a validated request).
const UNBUILDABLE_COST: f64 = 1e30;

/// Relative slack of [`WaypointProblem`]'s floor of a Dubins chain length.
const CHAIN_FLOOR_SLACK: f64 = 1e-9;

/// Legs of a chain kept between its length and its hit count (longer chains compute the
/// legs beyond again).
const LEG_CACHE: usize = 16;

/// How far a chain evaluation went.
enum Chain {
    /// The length, and the hits when they were asked for.
    Done { length_m: f64, hits: Option<usize> },
    /// Stopped: the fitness with these floors of the length and of J3 reaches the bound.
    AtLeast { length_m: f64, j3: f64 },
    /// A leg could not be built.
    Unbuildable,
}

/// What the length term of the fitness measures.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PathObjective {
    /// The polyline length of Eq. (15) (the paper).
    #[default]
    Polyline,
    /// Beyond the paper: the length of the Dubins chain through the waypoints (point-at-next
    /// headings, the request's turn radius), with a third penalty J3 = delta x (number of
    /// chain pieces x threats that intersect), computed only when J1 = J2 = 0, so that
    /// smoothing cannot bring back an intrusion the polyline avoided.
    DubinsChain,
}

/// The terms of the fitness for one decision vector (paper Eqs. 15-18).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FitnessTerms {
    /// Polyline length d(A_S, A_1) + sum d(A_i, A_i+1) + d(A_L, A_E), metres; in
    /// [`PathObjective::DubinsChain`] mode the chain length.
    pub length_m: f64,
    /// sum_i sum_j p(A_i, Thr_j): (middle waypoint, threat) pairs with the point inside
    /// (Eqs. 10, 16).
    pub waypoint_hits: usize,
    /// sum over the L + 1 segments and threats of q (Eqs. 12, 17); `None` when not computed
    /// because J1 != 0 (Eq. 18).
    pub segment_hits: Option<usize>,
    /// Dubins chain (piece, threat) intersections; `None` when not computed.
    pub chain_hits: Option<usize>,
    /// J1 = delta * waypoint_hits (Eq. 16).
    pub j1: f64,
    /// J2 = delta * segment_hits (Eq. 17), 0 when not computed.
    pub j2: f64,
    /// J3 = delta * chain_hits (Dubins mode only), 0 otherwise.
    pub j3: f64,
    /// length + J1 + I(J1) J2 (+ I(J1) I(J2) J3): Eq. (15) with the indicator of Eq. (18).
    pub fitness: f64,
}

impl FitnessTerms {
    /// Partial terms of an evaluation stopped because `length_floor_m + j` (the fitness
    /// with `j`, a floor of the penalties) reached its bound.
    fn at_least(length_floor_m: f64, waypoint_hits: usize, j: f64) -> Self {
        Self {
            length_m: length_floor_m,
            waypoint_hits,
            segment_hits: None,
            chain_hits: None,
            j1: j,
            j2: 0.0,
            j3: 0.0,
            fitness: length_floor_m + j,
        }
    }

    /// J1 = J2 = 0 (and J3 = 0): the path satisfies the constraints.
    pub fn feasible(&self) -> bool {
        self.waypoint_hits == 0 && self.segment_hits == Some(0) && self.chain_hits.unwrap_or(0) == 0
    }
}

/// L middle waypoints between a fixed start and goal, encoded as the 2L-vector
/// `[x_1, y_1, ..., x_L, y_L]` (metres), with the penalty fitness of Eqs. (15)-(18).
///
/// `cost` allocates nothing. `feasible_individual` implements the initialisation rule of
/// Sec. 4.3.1 (ii) with bounded work: see [`WaypointProblem::feasible_individual`].
#[derive(Clone, Debug)]
pub struct WaypointProblem<'f> {
    field: &'f ThreatField,
    start: Pose2,
    goal: Pose2,
    waypoint_count: usize,
    region: Aabb,
    bounds: Vec<[f64; 2]>,
    penalty_delta: f64,
    objective: PathObjective,
    r_max_m: f64,
    init_attempts: usize,
    /// [`sead_geom::Threat::bounding_circle`] of every threat, with a grid for large
    /// fields: a prefilter that never changes a count.
    circles: CircleIndex,
}

/// Candidate points drawn per waypoint in one constructive attempt.
const POINT_DRAWS: usize = 8;

impl<'f> WaypointProblem<'f> {
    /// The problem of `waypoint_count` (L >= 1) middle waypoints inside `region` (Eqs. 7-8),
    /// from `start` to `goal`, avoiding `field`.
    ///
    /// `r_max_m` is used only in [`PathObjective::DubinsChain`] mode;
    /// `init_attempts` bounds the work of one [`Problem::feasible_individual`] call.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        field: &'f ThreatField,
        start: Pose2,
        goal: Pose2,
        waypoint_count: usize,
        region: Aabb,
        penalty_delta: f64,
        objective: PathObjective,
        r_max_m: f64,
        init_attempts: usize,
    ) -> Self {
        let mut bounds = Vec::with_capacity(2 * waypoint_count);
        for _ in 0..waypoint_count {
            bounds.push([region.min.x, region.max.x]);
            bounds.push([region.min.y, region.max.y]);
        }
        let circles = CircleIndex::new(field.threats());
        Self {
            field,
            start,
            goal,
            waypoint_count,
            region,
            bounds,
            circles,
            penalty_delta,
            objective,
            r_max_m,
            init_attempts,
        }
    }

    /// L, the number of middle waypoints.
    pub fn waypoint_count(&self) -> usize {
        self.waypoint_count
    }

    /// Path point `i` of `x`: 0 is the start, L + 1 the goal.
    #[inline]
    fn point(&self, x: &[f64], i: usize) -> Point2 {
        if i == 0 {
            self.start.position
        } else if i > self.waypoint_count {
            self.goal.position
        } else {
            Point2::new(x[2 * i - 2], x[2 * i - 1])
        }
    }

    /// The full path A_S, A_1, ..., A_L, A_E of decision vector `x`.
    pub fn decode(&self, x: &[f64]) -> Vec<Point2> {
        (0..self.waypoint_count + 2)
            .map(|i| self.point(x, i))
            .collect()
    }

    /// The fitness and its terms (paper Eqs. 15-18). Allocation free.
    ///
    /// `x` must have length 2L.
    pub fn terms(&self, x: &[f64]) -> FitnessTerms {
        self.terms_below(x, f64::INFINITY)
    }

    /// [`WaypointProblem::terms`] computed only as far as needed to tell whether the fitness
    /// is below `bound`: the same terms bit for bit when it is; otherwise, as soon as a
    /// lower bound of the fitness reaches `bound`, terms whose `fitness` is that lower bound
    /// (`>= bound`) and whose other fields are partial. With `bound = +inf` never partial.
    fn terms_below(&self, x: &[f64], bound: f64) -> FitnessTerms {
        let n = self.waypoint_count;
        let delta = self.penalty_delta;
        // The middle waypoints, read once (no per-point branch on the index).
        let waypoints = x[..2 * n].chunks_exact(2).map(|c| Point2::new(c[0], c[1]));
        let (start, goal) = (self.start.position, self.goal.position);
        let mut polyline_m = 0.0;
        let mut prev = start;
        for p in waypoints.clone().chain(core::iter::once(goal)) {
            polyline_m += prev.distance_squared(p).sqrt();
            prev = p;
        }
        // The length term is never below this: the polyline itself, or a floor of the
        // Dubins chain through the same points (see `chain_floor_m`). Each penalty only
        // adds to it, so the evaluation stops once it, plus the penalties counted so far,
        // reaches the bound.
        let length_floor_m = match self.objective {
            PathObjective::Polyline => polyline_m,
            PathObjective::DubinsChain => self.chain_floor_m(polyline_m, polyline_m),
        };
        if length_floor_m >= bound {
            return FitnessTerms::at_least(length_floor_m, 0, 0.0);
        }
        // Eq. (16): middle waypoints only; start and goal are checked by the planner.
        let mut waypoint_hits = 0;
        for p in waypoints.clone() {
            waypoint_hits += self.count_point_hits(p);
            if waypoint_hits > 0 && length_floor_m + delta * waypoint_hits as f64 >= bound {
                return FitnessTerms::at_least(
                    length_floor_m,
                    waypoint_hits,
                    delta * waypoint_hits as f64,
                );
            }
        }
        let j1 = delta * waypoint_hits as f64;
        // Eq. (18): J2 only when J1 = 0.
        let segment_hits = if waypoint_hits == 0 {
            let mut prev = start;
            let mut hits = 0usize;
            for p in waypoints.chain(core::iter::once(goal)) {
                hits += self.count_segment_hits(prev, p);
                prev = p;
                // J1 = 0 here, so the fitness is at least length + delta * hits.
                if hits > 0 && length_floor_m + delta * hits as f64 >= bound {
                    return FitnessTerms::at_least(length_floor_m, 0, delta * hits as f64);
                }
            }
            Some(hits)
        } else {
            None
        };
        let j2 = delta * segment_hits.unwrap_or(0) as f64;
        let (length_m, chain_hits) = match self.objective {
            PathObjective::Polyline => (polyline_m, None),
            PathObjective::DubinsChain => {
                // The fitness, given a length (or a floor of it) and J3 (or a floor of it).
                let fitness_of = |length_m: f64, j3: f64| length_m + j1 + j2 + j3;
                match self.chain_terms(x, segment_hits == Some(0), polyline_m, bound, fitness_of) {
                    Chain::Done { length_m, hits } => (length_m, hits),
                    Chain::AtLeast { length_m, j3 } => {
                        return FitnessTerms {
                            length_m,
                            waypoint_hits,
                            segment_hits,
                            chain_hits: None,
                            j1,
                            j2,
                            j3,
                            fitness: fitness_of(length_m, j3),
                        };
                    }
                    Chain::Unbuildable => {
                        return FitnessTerms {
                            length_m: UNBUILDABLE_COST,
                            waypoint_hits,
                            segment_hits,
                            chain_hits: None,
                            j1,
                            j2,
                            j3: 0.0,
                            fitness: UNBUILDABLE_COST,
                        };
                    }
                }
            }
        };
        let j3 = delta * chain_hits.unwrap_or(0) as f64;
        FitnessTerms {
            length_m,
            waypoint_hits,
            segment_hits,
            chain_hits,
            j1,
            j2,
            j3,
            fitness: length_m + j1 + j2 + j3,
        }
    }

    /// Threats containing `p`: [`ThreatField::count_containing`], with every threat whose
    /// bounding circle misses `p` skipped first (same count).
    #[inline]
    fn count_point_hits(&self, p: Point2) -> usize {
        self.circles.count_containing(self.field.threats(), p)
    }

    /// Threats the segment `a`-`b` enters: [`ThreatField::count_intersecting`], with every
    /// threat whose bounding circle the segment misses skipped first (same count).
    #[inline]
    fn count_segment_hits(&self, a: Point2, b: Point2) -> usize {
        self.circles.count_segment(self.field.threats(), a, b)
    }

    /// A floor of the Dubins chain length through the path points of a polyline of length
    /// `polyline_m`, given `rest_m`, the length of the polyline's legs not yet flown as Dubins
    /// legs (all of it before the first): every Dubins leg is at least as long as its
    /// chord, and the slack covers the rounding of the computed legs (the snapped turns of
    /// at most 1e-12 rad, the tangency and concentric tolerances of 1e-10 r), which is far
    /// below 1e-9 of the polyline plus one turn radius per leg.
    #[inline]
    fn chain_floor_m(&self, polyline_m: f64, rest_m: f64) -> f64 {
        let legs = (self.waypoint_count + 1) as f64;
        rest_m - CHAIN_FLOOR_SLACK * (polyline_m + legs * self.r_max_m)
    }

    /// The Dubins chain length and, when `count_hits`, its (piece, threat) intersections,
    /// stopping as soon as `fitness_of(floor of the length, floor of J3)` reaches `bound`.
    fn chain_terms(
        &self,
        x: &[f64],
        count_hits: bool,
        polyline_m: f64,
        bound: f64,
        fitness_of: impl Fn(f64, f64) -> f64,
    ) -> Chain {
        let n = self.waypoint_count;
        let mut legs = [None; LEG_CACHE];
        // Each pose's unit heading is computed once, for the two legs that share it.
        let mut pose = self.chain_pose(x, 0);
        let mut length_m = 0.0;
        let mut chords_m = 0.0;
        for i in 1..=n + 1 {
            let next = self.chain_pose(x, i);
            let Ok(leg) = DubinsPath::shortest_directed(&pose, &next, self.r_max_m) else {
                return Chain::Unbuildable;
            };
            pose = next;
            length_m += leg.length_m();
            chords_m += self
                .point(x, i - 1)
                .distance_squared(self.point(x, i))
                .sqrt();
            let floor_m = length_m + self.chain_floor_m(polyline_m, polyline_m - chords_m);
            if fitness_of(floor_m, 0.0) >= bound {
                return Chain::AtLeast {
                    length_m: floor_m,
                    j3: 0.0,
                };
            }
            if let Some(slot) = legs.get_mut(i - 1) {
                *slot = Some(leg);
            }
        }
        if !count_hits {
            return Chain::Done {
                length_m,
                hits: None,
            };
        }
        if fitness_of(length_m, 0.0) >= bound {
            return Chain::AtLeast { length_m, j3: 0.0 };
        }
        // The hits, the costly part, once the length is known to leave room for them.
        let mut hits = 0usize;
        for i in 1..=n + 1 {
            let leg = match legs.get(i - 1) {
                Some(&Some(leg)) => leg,
                _ => {
                    let (from, to) = (self.chain_pose(x, i - 1), self.chain_pose(x, i));
                    match DubinsPath::shortest_directed(&from, &to, self.r_max_m) {
                        Ok(leg) => leg,
                        Err(_) => return Chain::Unbuildable,
                    }
                }
            };
            for prim in leg.primitives_iter() {
                hits += self.circles.count_primitive(self.field.threats(), &prim);
            }
            if hits > 0 {
                let j3 = self.penalty_delta * hits as f64;
                if fitness_of(length_m, j3) >= bound {
                    return Chain::AtLeast { length_m, j3 };
                }
            }
        }
        Chain::Done {
            length_m,
            hits: Some(hits),
        }
    }

    /// The pose of the chain at path point `i`: the start, the goal, or a middle waypoint
    /// heading at the next point (the paper's rule, [`sead_dubins::PointAtNext`]).
    #[inline]
    fn chain_pose(&self, x: &[f64], i: usize) -> DirectedPose {
        if i == 0 {
            DirectedPose::new(self.start)
        } else if i > self.waypoint_count {
            DirectedPose::new(self.goal)
        } else {
            let p = self.point(x, i);
            let ahead = self.point(x, i + 1);
            DirectedPose::new(Pose2::at(p, (ahead.y - p.y).atan2(ahead.x - p.x)))
        }
    }

    /// A uniform point of the search box.
    fn uniform_point(&self, rng: &mut SwarmRng) -> Point2 {
        Point2::new(
            self.region.min.x + rng.random::<f64>() * (self.region.max.x - self.region.min.x),
            self.region.min.y + rng.random::<f64>() * (self.region.max.y - self.region.min.y),
        )
    }

    /// No threat contains `p` ([`ThreatField::contains`], through the broad phase).
    fn point_free(&self, p: Point2) -> bool {
        !self.circles.any_containing(self.field.threats(), p)
    }

    /// The segment `a`-`b` enters no threat ([`ThreatField::intersects`] of the segment,
    /// through the broad phase).
    fn segment_free(&self, a: Point2, b: Point2) -> bool {
        !self.circles.any_segment(self.field.threats(), a, b)
    }

    /// One constructive attempt; `spread` in (0, 1] scales the draw window.
    fn construct(&self, rng: &mut SwarmRng, spread: f64, out: &mut [f64]) -> bool {
        let n = self.waypoint_count;
        let size = self.region.size();
        let (half_x, half_y) = (0.5 * spread * size.x, 0.5 * spread * size.y);
        let mut prev = self.start.position;
        for i in 1..=n {
            let anchor = self
                .start
                .position
                .lerp(self.goal.position, i as f64 / (n + 1) as f64);
            let mut found = false;
            for _ in 0..POINT_DRAWS {
                let p = Point2::new(
                    (anchor.x + (2.0 * rng.random::<f64>() - 1.0) * half_x)
                        .clamp(self.region.min.x, self.region.max.x),
                    (anchor.y + (2.0 * rng.random::<f64>() - 1.0) * half_y)
                        .clamp(self.region.min.y, self.region.max.y),
                );
                if !self.point_free(p) || !self.segment_free(prev, p) {
                    continue;
                }
                if i == n && !self.segment_free(p, self.goal.position) {
                    continue;
                }
                out[2 * i - 2] = p.x;
                out[2 * i - 1] = p.y;
                prev = p;
                found = true;
                break;
            }
            if !found {
                return false;
            }
        }
        true
    }
}

impl Problem for WaypointProblem<'_> {
    fn bounds(&self) -> &[[f64; 2]] {
        &self.bounds
    }

    fn cost(&self, x: &[f64]) -> f64 {
        self.terms(x).fitness
    }

    /// Stops as soon as a floor of the fitness reaches `bound`: after the waypoint hits
    /// (the length is at least the polyline's), after any segment hit, after any Dubins
    /// leg (each later leg is at least its chord) or after any chain hit.
    fn cost_below(&self, x: &[f64], bound: f64) -> f64 {
        self.terms_below(x, bound).fitness
    }

    /// The initialisation rule (paper Sec. 4.3.1 (ii)), with bounded work.
    ///
    /// Each of `init_attempts` attempts first draws L threat-free points uniformly in the box,
    /// orders them along the start-goal direction and accepts them when no segment enters a
    /// threat (rejection sampling); when that fails it *repairs* by construction: waypoint i is
    /// drawn (up to 8 times) in a window around the point i / (L + 1) of the start-goal line,
    /// accepted only when it is free and its segment from the previous point is free (the last
    /// one also to the goal). The window grows from a tenth of the box to the whole box over
    /// the attempts. At most `init_attempts * (L + 1 + 24 L)` point or segment queries.
    /// In [`PathObjective::DubinsChain`] mode the polyline constraints are required (J1 = J2 = 0).
    fn feasible_individual(&self, rng: &mut SwarmRng, out: &mut [f64]) -> bool {
        let n = self.waypoint_count;
        if out.len() != 2 * n {
            return false;
        }
        let axis = self.goal.position - self.start.position;
        let mut pts = [Point2::ORIGIN; 16];
        for attempt in 0..self.init_attempts {
            // Rejection sampling (only for small L, to stay allocation free).
            if n <= pts.len() {
                let mut ok = true;
                for p in pts.iter_mut().take(n) {
                    *p = self.uniform_point(rng);
                    if !self.point_free(*p) {
                        ok = false;
                        break;
                    }
                }
                if ok {
                    let slice = &mut pts[..n];
                    slice.sort_by(|a, b| {
                        let ta = (*a - self.start.position).dot(axis);
                        let tb = (*b - self.start.position).dot(axis);
                        ta.total_cmp(&tb)
                    });
                    let mut prev = self.start.position;
                    let mut free = true;
                    for p in slice
                        .iter()
                        .copied()
                        .chain(std::iter::once(self.goal.position))
                    {
                        if !self.segment_free(prev, p) {
                            free = false;
                            break;
                        }
                        prev = p;
                    }
                    if free {
                        for (i, p) in slice.iter().enumerate() {
                            out[2 * i] = p.x;
                            out[2 * i + 1] = p.y;
                        }
                        return true;
                    }
                }
            }
            // Repair by construction.
            let spread = 0.1 + 0.9 * (attempt as f64 + 1.0) / self.init_attempts as f64;
            if self.construct(rng, spread, out) {
                return true;
            }
        }
        false
    }
}
