//! The reference as a [`Planner`].

use std::time::Instant;

use sead_geom::{Aabb, Point2};
use sead_swarm::SwarmRng;

use super::{ReferenceError, ReferenceOptions, ReferencePath, shortest_path};
use crate::plan::{PlanStats, prepare};
use crate::{InfeasibleReason, PlanOutcome, PlanRequest, Planner, PpgError};

/// The reference planner behind the [`Planner`] trait: deterministic, the generator is not
/// used.
///
/// Its waypoints are [`ReferencePath::circumscribed_polyline`] with pieces of at most
/// 22.5 degrees, refined (down to 1/16 of that) until the polyline is threat free, so the
/// outcome is [`crate::PlanStatus::Exact`] whenever the refined polyline clears the
/// field; its length is a little above the reference length.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReferencePlanner {
    /// Options of [`shortest_path`].
    pub options: ReferenceOptions,
    /// The area to stay in; `None`: the box of start, goal and field grown by 1 m, which
    /// holds every shortest path (the unconstrained optimum).
    pub area: Option<Aabb>,
}

impl ReferencePlanner {
    /// A planner with these options, no area.
    pub fn new(options: ReferenceOptions) -> Self {
        Self {
            options,
            area: None,
        }
    }

    /// The area the plan of `req` stays in.
    fn area_for(&self, req: &PlanRequest<'_>) -> Aabb {
        self.area.unwrap_or_else(|| {
            let (s, g) = (req.start.position, req.goal.position);
            let bb = Aabb::from_points(s, g);
            let bb = match req.field.aabb() {
                Some(f) => bb.union(f),
                None => bb,
            };
            bb.inflated(1.0)
        })
    }

    /// The reference path of `req` (ellipse polygons refined up to 16x when only the
    /// inscribed ones let a path through).
    ///
    /// # Errors
    /// As [`shortest_path`].
    pub fn reference(&self, req: &PlanRequest<'_>) -> Result<ReferencePath, ReferenceError> {
        let area = self.area_for(req);
        let (s, g) = (req.start.position, req.goal.position);
        let mut options = self.options;
        loop {
            match shortest_path(req.field, s, g, area, &options) {
                Err(ReferenceError::NoCertifiedPath { .. })
                    if options.ellipse_sides < 16 * self.options.ellipse_sides =>
                {
                    options.ellipse_sides *= 4;
                }
                other => return other,
            }
        }
    }
}

/// The circumscribed polyline of `path`, refined until it clears the field (or the finest).
fn threat_free_polyline(req: &PlanRequest<'_>, path: &ReferencePath) -> Vec<Point2> {
    let mut piece = core::f64::consts::FRAC_PI_8;
    loop {
        let poly = path.circumscribed_polyline(piece);
        if piece < core::f64::consts::FRAC_PI_8 / 10.0
            || !crate::path::polyline_intersects(req.field, &poly)
        {
            return poly;
        }
        piece *= 0.25;
    }
}

impl Planner for ReferencePlanner {
    fn name(&self) -> &str {
        "Reference"
    }

    /// # Errors
    /// [`PpgError::NotFinite`], [`PpgError::BadTurnRadius`] for a malformed request,
    /// [`PpgError::InvalidParameter`] for bad options or a start or goal outside the area.
    fn plan(&self, req: &PlanRequest<'_>, _rng: &mut SwarmRng) -> Result<PlanOutcome, PpgError> {
        let t0 = Instant::now();
        let mut stats = PlanStats::default();
        if let Err(reason) = prepare(req)? {
            stats.elapsed = t0.elapsed();
            return Ok(PlanOutcome::infeasible(reason, stats));
        }
        let outcome = match self.reference(req) {
            Ok(path) => {
                stats.evaluations = path.stats.edges_checked as u64;
                stats.tree_size = path.stats.nodes;
                PlanOutcome::checked(req.field, threat_free_polyline(req, &path), stats)
            }
            Err(ReferenceError::Disconnected | ReferenceError::NoCertifiedPath { .. }) => {
                PlanOutcome::infeasible(InfeasibleReason::Disconnected, stats)
            }
            Err(ReferenceError::StartInThreat) => {
                PlanOutcome::infeasible(InfeasibleReason::StartInThreat, stats)
            }
            Err(ReferenceError::GoalInThreat) => {
                PlanOutcome::infeasible(InfeasibleReason::GoalInThreat, stats)
            }
            Err(e) => {
                return Err(PpgError::InvalidParameter {
                    name: "reference",
                    reason: e.to_string(),
                });
            }
        };
        let mut outcome = outcome;
        outcome.stats.elapsed = t0.elapsed();
        Ok(outcome)
    }
}
