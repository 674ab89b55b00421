//! The flyable-path stage: a planner's waypoints into a Dubins chain checked against the
//! threats (paper Sec. 3: the path a UAV at `r_max` can fly through the path points).

use sead_dubins::{DubinsChain, DubinsError};
use sead_geom::Point2;

use crate::path::{chain_exposure_m, chain_intersects, chain_through, prune_line_of_sight};
use crate::{PlanOutcome, PlanRequest, PlanStatus, PlannerKind};

/// What the flyable-path stage does to the waypoints before smoothing them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WaypointPruning {
    /// Keep the waypoints as planned (the swarm planners: their waypoints are optimised for
    /// their chain).
    Keep,
    /// Shorten them by line of sight first ([`prune_line_of_sight`]): RRT nodes are a step
    /// (0.15 km) apart, and a chain through every node at a turn radius of several hundred
    /// metres would loop at each. The full node list is kept instead when its chain is
    /// threat free and the pruned one's is not.
    LineOfSight,
}

impl PlannerKind {
    /// The pruning the kind's waypoints need before smoothing: [`WaypointPruning::Keep`] for
    /// the swarm planners, [`WaypointPruning::LineOfSight`] for the RRT family.
    pub fn waypoint_pruning(self) -> WaypointPruning {
        if self.is_swarm() {
            WaypointPruning::Keep
        } else {
            WaypointPruning::LineOfSight
        }
    }
}

/// A path a UAV can fly: waypoints and the Dubins chain through them, threat free.
#[derive(Clone, Debug, PartialEq)]
pub struct FlyablePath {
    /// The waypoints the chain passes, start and goal included (after any pruning), metres.
    pub waypoints: Vec<Point2>,
    /// The chain at the request's turn radius (point-at-next headings, the goal's terminal
    /// heading); checked exactly: it enters no threat of the request's field.
    pub chain: DubinsChain,
}

/// Why a planner outcome gives no flyable path.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FlyableError {
    /// The planner returned no threat-free waypoints.
    #[error("the planner found no threat-free path ({status})")]
    NoPath {
        /// The planner's status (approximate or infeasible).
        status: PlanStatus,
    },
    /// The Dubins chain through the waypoints cannot be built (a bad radius or pose).
    #[error("the Dubins chain through the waypoints cannot be built")]
    Dubins(#[source] DubinsError),
    /// The chain through the waypoints enters a threat.
    #[error(
        "the flyable (Dubins, r = {radius_m:.0} m) path through the waypoints enters a threat \
         over {exposure_m:.1} m"
    )]
    EntersThreat {
        /// Turn radius of the chain, metres.
        radius_m: f64,
        /// Length of the chain inside threats, metres (exact, summed over threats).
        exposure_m: f64,
    },
}

/// Turns a planner's `outcome` for `req` into the path the UAV flies: prunes the waypoints
/// as `pruning` says, smooths them into a Dubins chain at `req.r_max_m` and checks the
/// chain exactly against `req.field`.
///
/// ```
/// use sead_geom::{Pose2, ThreatField, ThreatSpec};
/// use sead_ppg::{PlanRequest, Planner, PlannerConfig, PlannerKind, build_planner, flyable_path};
/// let field = ThreatField::from_specs(
///     &[ThreatSpec::Circle { center_m: [5_000.0, 0.0], radius_m: 1_000.0 }],
///     0.0,
/// ).unwrap();
/// let req = PlanRequest::new(Pose2::new(0.0, 0.0, 0.0), Pose2::new(10_000.0, 0.0, 0.0), &field, 300.0);
/// let kind = PlannerKind::Berrt;
/// let mut config = PlannerConfig::default();
/// config.rrt.max_iterations = 5_000;
/// let outcome = build_planner(kind, &config).unwrap().plan(&req, &mut sead_swarm::rng_from_seed(3)).unwrap();
/// let flyable = flyable_path(&req, &outcome, kind.waypoint_pruning()).unwrap();
/// assert!(flyable.waypoints.len() <= outcome.waypoints.len());
/// assert!(!sead_ppg::path::chain_intersects(&field, &flyable.chain));
/// ```
///
/// # Errors
/// [`FlyableError::NoPath`] when the outcome is not [`PlanStatus::Exact`],
/// [`FlyableError::Dubins`] when the chain cannot be built, [`FlyableError::EntersThreat`]
/// with the chain's exact exposure when it enters a threat.
pub fn flyable_path(
    req: &PlanRequest<'_>,
    outcome: &PlanOutcome,
    pruning: WaypointPruning,
) -> Result<FlyablePath, FlyableError> {
    if !outcome.status.is_exact() {
        return Err(FlyableError::NoPath {
            status: outcome.status.clone(),
        });
    }
    let field = req.field;
    let mut waypoints = outcome.waypoints.clone();
    let mut chain = chain_through(req, &waypoints).map_err(FlyableError::Dubins)?;
    if pruning == WaypointPruning::LineOfSight {
        let pruned = prune_line_of_sight(field, &outcome.waypoints);
        let pruned_chain = chain_through(req, &pruned).map_err(FlyableError::Dubins)?;
        if !chain_intersects(field, &pruned_chain) || chain_intersects(field, &chain) {
            waypoints = pruned;
            chain = pruned_chain;
        }
    }
    if chain_intersects(field, &chain) {
        return Err(FlyableError::EntersThreat {
            radius_m: req.r_max_m,
            exposure_m: chain_exposure_m(field, &chain),
        });
    }
    Ok(FlyablePath { waypoints, chain })
}
