//! What the planning stage does besides running the scenario's planner: the direct Dubins
//! path when it is already threat free (no search at all), and the exact reference path
//! (sead-ppg's [`sead_ppg::reference`]) made flyable when the planner's result is not.

use sead_geom::{Threat, ThreatField};
use sead_ppg::{
    FlyablePath, PlanOutcome, PlanRequest, PlanStats, PlanStatus, ReferencePlanner,
    WaypointPruning, flyable_path, path,
};

/// The grown margins, in turn radii `r_max`, tried for the reference fallback.
///
/// A Dubins chain through the reference's tangent points swings off the polyline by up to
/// about a turn radius where the path bends (at a bend of angle `theta` a turn of radius
/// `r` cuts the corner by `r (1 / cos(theta / 2) - 1)` and overshoots on the outside by as
/// much); planning the reference around threats grown by a fraction of `r_max` leaves that
/// room. The ladder starts at no growth (the shortest route) and stops at the first chain
/// that clears the real threats, checked exactly.
const TURN_MARGINS_R: [f64; 6] = [0.0, 0.25, 0.5, 0.75, 1.0, 1.5];

/// The direct Dubins path from start to goal (no middle waypoint), when it enters no
/// threat (exact check).
pub(super) fn direct(req: &PlanRequest<'_>) -> Option<FlyablePath> {
    let waypoints = vec![req.start.position, req.goal.position];
    let chain = path::smooth(req, &waypoints).ok()?;
    if path::chain_intersects(req.field, &chain) {
        return None;
    }
    Some(FlyablePath { waypoints, chain })
}

/// `field` with every threat's margin grown by `extra_m`.
fn grown(field: &ThreatField, extra_m: f64) -> Option<ThreatField> {
    let threats: Option<Vec<Threat>> = field
        .threats()
        .iter()
        .map(|t| t.with_margin(t.margin_m() + extra_m).ok())
        .collect();
    threats.map(ThreatField::new)
}

/// An outcome that hands `waypoints` to [`flyable_path`].
fn outcome_through(waypoints: Vec<sead_geom::Point2>) -> PlanOutcome {
    PlanOutcome {
        status: PlanStatus::Exact,
        stats: PlanStats {
            length_m: path::polyline_length_m(&waypoints),
            nodes: waypoints.len(),
            ..PlanStats::default()
        },
        waypoints,
    }
}

/// How far ahead of the start (along its heading) and behind the goal (against its
/// heading) the lead-in and lead-out waypoints are tried, in turn radii `r_max`.
const LEAD_R: [f64; 3] = [0.0, 2.0, 3.5];

/// The reference path, made flyable with turn-aware waypoints: for every growth of
/// [`TURN_MARGINS_R`] and lead of [`LEAD_R`], the reference path from the lead-in point
/// (the start moved `lead * r_max` along its heading) to the lead-out point (the goal moved
/// back along its terminal heading) around the threats grown by `margin * r_max`, through
/// its tangent points and arc midpoints, pruned by line of sight against the grown threats
/// (fewer turns, the clearance kept), as it is, or pruned against the real threats; smoothed
/// at `r_max`. The first chain that clears the request's (real) threats, checked exactly,
/// or `None`. Deterministic, no generator.
pub(super) fn reference_fallback(req: &PlanRequest<'_>) -> Option<FlyablePath> {
    let planner = ReferencePlanner {
        area: req.area,
        ..ReferencePlanner::default()
    };
    let r = req.r_max_m;
    for k in TURN_MARGINS_R {
        let field = if k == 0.0 {
            req.field.clone()
        } else {
            grown(req.field, k * r)?
        };
        for lead in LEAD_R {
            let lead_in = req.start.position
                + sead_geom::Vec2::from_angle(req.start.heading_rad) * (lead * r);
            let lead_out =
                req.goal.position - sead_geom::Vec2::from_angle(req.goal.heading_rad) * (lead * r);
            if lead > 0.0
                && (req
                    .area
                    .is_some_and(|a| !a.contains(lead_in) || !a.contains(lead_out))
                    || path::polyline_intersects(req.field, &[req.start.position, lead_in])
                    || path::polyline_intersects(req.field, &[lead_out, req.goal.position]))
            {
                continue;
            }
            let mut inner = *req;
            inner.field = &field;
            inner.start.position = lead_in;
            inner.goal.position = lead_out;
            let Ok(reference) = planner.reference(&inner) else {
                continue;
            };
            let mut waypoints = reference.waypoints();
            if lead > 0.0 {
                waypoints.insert(0, req.start.position);
                waypoints.push(req.goal.position);
            }
            let candidates = [
                path::prune_line_of_sight(&field, &waypoints),
                waypoints.clone(),
                path::prune_line_of_sight(req.field, &waypoints),
            ];
            for candidate in candidates {
                let outcome = outcome_through(candidate);
                if let Ok(flyable) = flyable_path(req, &outcome, WaypointPruning::Keep) {
                    return Some(flyable);
                }
            }
        }
    }
    None
}
