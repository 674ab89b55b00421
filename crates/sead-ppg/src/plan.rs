//! The planner interface: request, status, outcome, statistics (OMPL's problem definition,
//! planner and planner status, without the stateful `setup()` / `clear()`).

use std::fmt;
use std::time::Duration;

use sead_geom::{Aabb, Point2, Pose2, ThreatField};
use sead_swarm::{Deadline, StopReason, SwarmRng};
use serde::Serialize;

use crate::PpgError;
use crate::path::SearchBox;
use crate::path::{polyline_exposure_m, polyline_intersects, polyline_length_m};

/// One single-UAV planning query: from a start pose to a goal pose through a threat field.
///
/// Metres and radians, world frame, headings counter-clockwise from +x. `field` is the field
/// the UAV must avoid *as it is*: a safety radius is applied before, once, by inflating the
/// threats ([`ThreatField::with_margin`], [`sead_geom::Threat::with_margin`]); the planners
/// and [`crate::flyable_path`] check against `field` and never re-inflate it.
#[derive(Clone, Copy, Debug)]
pub struct PlanRequest<'a> {
    /// Start position and heading (the heading matters only to Dubins smoothing).
    pub start: Pose2,
    /// Goal position and terminal heading (the terminal attack angle).
    pub goal: Pose2,
    /// The threats to avoid, already inflated by any safety radius.
    pub field: &'a ThreatField,
    /// Minimum turn radius at the maximal speed, `v_max / omega` (paper Eq. 2), metres.
    pub r_max_m: f64,
    /// The mission area: every planner searches only inside it (its search box of
    /// Eqs. (7)-(8) is clipped to it, [`PlanRequest::region`]) and the disconnection proof
    /// covers all of it. `None`: no bound beyond the search box (the paper's Sec. 6.1).
    pub area: Option<Aabb>,
    /// A wall-clock deadline: the planner stops at the first check after it and returns
    /// the best result so far ([`PlanStats::stopped_by`] says so). The only source of
    /// non-determinism ([`Deadline`]); `None` by default.
    pub deadline: Option<Deadline>,
}

impl<'a> PlanRequest<'a> {
    /// A request from `start` to `goal` avoiding `field` (inflated already), turning at
    /// `r_max_m`, with no area and no deadline.
    pub fn new(start: Pose2, goal: Pose2, field: &'a ThreatField, r_max_m: f64) -> Self {
        Self {
            start,
            goal,
            field,
            r_max_m,
            area: None,
            deadline: None,
        }
    }

    /// The same request searching inside `area` only.
    pub fn with_area(mut self, area: Aabb) -> Self {
        self.area = Some(area);
        self
    }

    /// The same request with a wall-clock deadline (`None`: none).
    pub fn with_deadline(mut self, deadline: Option<Deadline>) -> Self {
        self.deadline = deadline;
        self
    }

    /// Where a planner with `search_box` searches: the box of Eqs. (7)-(8) around start and
    /// goal, clipped to [`PlanRequest::area`] (start and goal always inside).
    ///
    /// ```
    /// use sead_geom::{Aabb, Point2, Pose2, ThreatField};
    /// use sead_ppg::{PlanRequest, SearchBox};
    /// let field = ThreatField::new(Vec::new());
    /// let req = PlanRequest::new(Pose2::new(1_000.0, 1_000.0, 0.0), Pose2::new(9_000.0, 2_000.0, 0.0), &field, 500.0)
    ///     .with_area(Aabb::from_points(Point2::new(0.0, 0.0), Point2::new(10_000.0, 10_000.0)));
    /// let r = req.region(&SearchBox::default());
    /// assert_eq!((r.min.x, r.min.y, r.max.x, r.max.y), (0.0, 0.0, 10_000.0, 7_000.0));
    /// ```
    pub fn region(&self, search_box: &SearchBox) -> Aabb {
        let (s, g) = (self.start.position, self.goal.position);
        let grown = search_box.region(s, g);
        let Some(area) = self.area else {
            return grown;
        };
        let clipped = Aabb {
            min: Point2::new(grown.min.x.max(area.min.x), grown.min.y.max(area.min.y)),
            max: Point2::new(grown.max.x.min(area.max.x), grown.max.y.min(area.max.y)),
        };
        let ends = Aabb::from_points(s, g);
        if clipped.min.x > clipped.max.x || clipped.min.y > clipped.max.y {
            ends
        } else {
            clipped.union(ends)
        }
    }

    /// The domain of the disconnection proof: the area when there is one, else the box of
    /// start, goal and every threat grown by `margin_m`, so that a path leaving it could go
    /// round the outside of every threat (the proof then covers the whole plane).
    pub fn proof_domain(&self, margin_m: f64) -> Aabb {
        if let Some(area) = self.area {
            return area.union(Aabb::from_points(self.start.position, self.goal.position));
        }
        let ends = Aabb::from_points(self.start.position, self.goal.position);
        let all = match self.field.aabb() {
            Some(f) => ends.union(f),
            None => ends,
        };
        all.inflated(margin_m)
    }

    /// Checks that every number is finite and the turn radius positive.
    ///
    /// # Errors
    /// [`PpgError::NotFinite`], [`PpgError::BadTurnRadius`].
    pub fn validate(&self) -> Result<(), PpgError> {
        let numbers = [
            ("start.x", self.start.position.x),
            ("start.y", self.start.position.y),
            ("start.heading_rad", self.start.heading_rad),
            ("goal.x", self.goal.position.x),
            ("goal.y", self.goal.position.y),
            ("goal.heading_rad", self.goal.heading_rad),
            ("r_max_m", self.r_max_m),
        ];
        for (what, value) in numbers {
            if !value.is_finite() {
                return Err(PpgError::NotFinite { what, value });
            }
        }
        if self.r_max_m <= 0.0 {
            return Err(PpgError::BadTurnRadius {
                radius_m: self.r_max_m,
            });
        }
        Ok(())
    }
}

/// Why no threat-free path was returned.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[non_exhaustive]
pub enum InfeasibleReason {
    /// The start position lies inside a (possibly inflated) threat.
    StartInThreat,
    /// The goal position lies inside a (possibly inflated) threat.
    GoalInThreat,
    /// The start and the goal lie in different connected parts of the free space inside the
    /// search box: proved by a conservative grid flood fill ([`crate::path::free_space_connected`]).
    Disconnected,
    /// The search ran out of budget without a threat-free path (the RRT family).
    BudgetExhausted {
        /// Iterations run.
        iterations: usize,
        /// Distance from the goal of the closest node reached, metres.
        closest_m: f64,
    },
}

/// How a plan ended (OMPL's `PlannerStatus`).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[non_exhaustive]
pub enum PlanStatus {
    /// The waypoint polyline (and, when the planner optimises the Dubins chain, the chain too)
    /// enters no threat of the planning field: checked exactly, segment by segment.
    Exact,
    /// A path from start to goal was found but it enters threats; it is returned as the best
    /// effort (the swarm planners' penalised optimum).
    Approximate {
        /// Total length inside threats, metres (the sum over threats, exact).
        exposure_m: f64,
    },
    /// No path is returned.
    Infeasible {
        /// Why.
        reason: InfeasibleReason,
    },
}

impl PlanStatus {
    /// The path is threat free.
    pub fn is_exact(&self) -> bool {
        matches!(self, PlanStatus::Exact)
    }
}

impl fmt::Display for PlanStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanStatus::Exact => f.write_str("threat free"),
            PlanStatus::Approximate { exposure_m } => {
                write!(f, "the best path enters threats over {exposure_m:.1} m")
            }
            PlanStatus::Infeasible { reason } => write!(f, "infeasible: {reason}"),
        }
    }
}

impl fmt::Display for InfeasibleReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InfeasibleReason::StartInThreat => f.write_str("the start lies inside a threat"),
            InfeasibleReason::GoalInThreat => f.write_str("the goal lies inside a threat"),
            InfeasibleReason::Disconnected => {
                f.write_str("no threat-free path joins start and goal in the search box")
            }
            InfeasibleReason::BudgetExhausted {
                iterations,
                closest_m,
            } => write!(
                f,
                "no path after {iterations} iterations, closest {closest_m:.0} m from the goal"
            ),
        }
    }
}

/// Statistics of one plan (the columns of the paper's Table 3). The default is every
/// count zero: no search ran.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct PlanStats {
    /// Length of the waypoint polyline, metres (0 when no path is returned).
    pub length_m: f64,
    /// Number of waypoints of the returned path, start and goal included (paper's "number of
    /// nodes"; 0 when no path is returned).
    pub nodes: usize,
    /// Vertices of the search tree(s) (the RRT family; 0 for the swarm planners).
    pub tree_size: usize,
    /// Objective evaluations (swarm planners) or exact edge checks (the RRT family).
    pub evaluations: u64,
    /// Swarm iterations summed over the runs (every tried `L`), or RRT samples drawn.
    pub iterations: usize,
    /// Wall-clock time of the plan. Measured only; it never influences the result.
    pub elapsed: Duration,
    /// The swarm planners' convergence: the best cost of the winning run after the
    /// initialisation (`[0]`) and after each iteration (never increases); empty for the RRT
    /// family. Not serialised (one number per iteration).
    #[serde(skip)]
    pub best_cost_history: Vec<f64>,
    /// The budget rule that ended the search before the planner finished on its own:
    /// [`StopReason::MaxIterations`] or [`StopReason::MaxEvaluations`] (deterministic) or
    /// [`StopReason::Deadline`] (wall clock: the result is the best found by then).
    /// `None` when the planner ended on its own (an RRT reached the goal). For the swarm
    /// planners, the rule that stopped the winning run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped_by: Option<StopReason>,
}

impl PlanStats {
    /// A wall-clock deadline ended the search: the result is the best found by then.
    pub fn deadline_reached(&self) -> bool {
        self.stopped_by == Some(StopReason::Deadline)
    }
}

/// What a planner returns.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanOutcome {
    /// Exact, approximate or infeasible.
    pub status: PlanStatus,
    /// The path, start and goal positions included (empty when infeasible).
    pub waypoints: Vec<Point2>,
    /// Statistics.
    pub stats: PlanStats,
}

impl PlanOutcome {
    /// The middle waypoints, without start and goal (what [`sead_dubins::DubinsChain::through`]
    /// takes); empty when there is no path.
    pub fn middle_waypoints(&self) -> &[Point2] {
        if self.waypoints.len() < 2 {
            &[]
        } else {
            &self.waypoints[1..self.waypoints.len() - 1]
        }
    }

    /// An infeasible outcome with no path.
    pub(crate) fn infeasible(reason: InfeasibleReason, mut stats: PlanStats) -> Self {
        stats.length_m = 0.0;
        stats.nodes = 0;
        Self {
            status: PlanStatus::Infeasible { reason },
            waypoints: Vec::new(),
            stats,
        }
    }

    /// An outcome for the polyline `waypoints`, its status checked exactly against `field`.
    pub(crate) fn checked(
        field: &ThreatField,
        waypoints: Vec<Point2>,
        mut stats: PlanStats,
    ) -> Self {
        stats.length_m = polyline_length_m(&waypoints);
        stats.nodes = waypoints.len();
        let status = if polyline_intersects(field, &waypoints) {
            PlanStatus::Approximate {
                exposure_m: polyline_exposure_m(field, &waypoints),
            }
        } else {
            PlanStatus::Exact
        };
        Self {
            status,
            waypoints,
            stats,
        }
    }
}

/// A single-UAV path planner.
///
/// Planners are immutable configurations: `plan` may be called concurrently from several
/// threads with different generators. Every random choice comes from `rng`; the same request
/// and the same generator state give the same outcome (time statistics aside).
pub trait Planner: Send + Sync {
    /// The name used in tables, e.g. `IPSO-PPG`, `BERRT`.
    fn name(&self) -> &str;

    /// Plans one path.
    ///
    /// # Errors
    /// A malformed request ([`PlanRequest::validate`]) or an invalid configuration. A request
    /// without a threat-free answer is not an error: see [`PlanStatus::Infeasible`].
    fn plan(&self, req: &PlanRequest<'_>, rng: &mut SwarmRng) -> Result<PlanOutcome, PpgError>;
}

/// The checks every planner makes first: the request, start and goal outside the field.
pub(crate) fn prepare<'a>(
    req: &PlanRequest<'a>,
) -> Result<Result<&'a ThreatField, InfeasibleReason>, PpgError> {
    req.validate()?;
    let field = req.field;
    if field.contains(req.start.position) {
        return Ok(Err(InfeasibleReason::StartInThreat));
    }
    if field.contains(req.goal.position) {
        return Ok(Err(InfeasibleReason::GoalInThreat));
    }
    Ok(Ok(field))
}
