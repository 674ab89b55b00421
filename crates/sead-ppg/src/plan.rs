//! The planner interface: request, status, outcome, statistics (OMPL's problem definition,
//! planner and planner status, without the stateful `setup()` / `clear()`).

use std::borrow::Cow;
use std::time::Duration;

use sead_geom::{Point2, Pose2, ThreatField};
use sead_swarm::SwarmRng;
use serde::Serialize;

use crate::PpgError;
use crate::path::{polyline_exposure_m, polyline_intersects, polyline_length_m};

/// One single-UAV planning query: from a start pose to a goal pose through a threat field.
///
/// Metres and radians, world frame, headings counter-clockwise from +x. The planners plan
/// against [`PlanRequest::planning_field`]: the field inflated by `safety_radius_m` when that
/// is positive (every threat's margin is *replaced* by it), the field as given otherwise.
#[derive(Clone, Copy, Debug)]
pub struct PlanRequest<'a> {
    /// Start position and heading (the heading matters only to Dubins smoothing).
    pub start: Pose2,
    /// Goal position and terminal heading (the terminal attack angle).
    pub goal: Pose2,
    /// The threats to avoid.
    pub field: &'a ThreatField,
    /// Minimum turn radius at the maximal speed, `v_max / omega` (paper Eq. 2), metres.
    pub turn_radius_m: f64,
    /// Distance to keep from every threat, metres (0: plan against the field as given).
    pub safety_radius_m: f64,
}

impl<'a> PlanRequest<'a> {
    /// A request with no safety radius.
    pub fn new(start: Pose2, goal: Pose2, field: &'a ThreatField, turn_radius_m: f64) -> Self {
        Self {
            start,
            goal,
            field,
            turn_radius_m,
            safety_radius_m: 0.0,
        }
    }

    /// The same request keeping `safety_radius_m` metres from every threat.
    pub fn with_safety_radius(mut self, safety_radius_m: f64) -> Self {
        self.safety_radius_m = safety_radius_m;
        self
    }

    /// Checks that every number is finite and the radii are in range.
    ///
    /// # Errors
    /// [`PpgError::NotFinite`], [`PpgError::BadTurnRadius`], [`PpgError::BadSafetyRadius`].
    pub fn validate(&self) -> Result<(), PpgError> {
        let numbers = [
            ("start.x", self.start.position.x),
            ("start.y", self.start.position.y),
            ("start.heading_rad", self.start.heading_rad),
            ("goal.x", self.goal.position.x),
            ("goal.y", self.goal.position.y),
            ("goal.heading_rad", self.goal.heading_rad),
            ("turn_radius_m", self.turn_radius_m),
            ("safety_radius_m", self.safety_radius_m),
        ];
        for (what, value) in numbers {
            if !value.is_finite() {
                return Err(PpgError::NotFinite { what, value });
            }
        }
        if self.turn_radius_m <= 0.0 {
            return Err(PpgError::BadTurnRadius {
                radius_m: self.turn_radius_m,
            });
        }
        if self.safety_radius_m < 0.0 {
            return Err(PpgError::BadSafetyRadius {
                radius_m: self.safety_radius_m,
            });
        }
        Ok(())
    }

    /// The field the planners avoid: inflated by the safety radius when it is positive.
    ///
    /// # Errors
    /// The request fails [`PlanRequest::validate`], or inflating a threat fails.
    pub fn planning_field(&self) -> Result<Cow<'a, ThreatField>, PpgError> {
        self.validate()?;
        if self.safety_radius_m > 0.0 {
            Ok(Cow::Owned(self.field.with_margin(self.safety_radius_m)?))
        } else {
            Ok(Cow::Borrowed(self.field))
        }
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

/// Statistics of one plan (the columns of the paper's Table 3).
#[derive(Clone, Debug, PartialEq, Serialize)]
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

/// The checks every planner makes first: the request, the planning field, start and goal free.
pub(crate) fn prepare<'a>(
    req: &PlanRequest<'a>,
) -> Result<Result<Cow<'a, ThreatField>, InfeasibleReason>, PpgError> {
    let field = req.planning_field()?;
    if field.contains(req.start.position) {
        return Ok(Err(InfeasibleReason::StartInThreat));
    }
    if field.contains(req.goal.position) {
        return Ok(Err(InfeasibleReason::GoalInThreat));
    }
    Ok(Ok(field))
}

/// Statistics with everything zero.
pub(crate) fn empty_stats() -> PlanStats {
    PlanStats {
        length_m: 0.0,
        nodes: 0,
        tree_size: 0,
        evaluations: 0,
        iterations: 0,
        elapsed: Duration::ZERO,
    }
}
