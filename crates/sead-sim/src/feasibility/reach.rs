//! Reachability of the rendezvous point: exact connectivity of the free space by the
//! tangent-visibility reference planner (sead-ppg), on fields of every size the scenario
//! allows (tens of milliseconds on 2 000 threats; docs/performance.md), and the wall
//! around a walled-in point.

use sead_geom::{Aabb, Point2, Segment, Threat, Vec2};
use sead_ppg::{ReferenceError, ReferenceOptions, shortest_path};

use super::{Finding, FindingKind, Severity};
use crate::scenario::{ValidScenario, ValidUav};

/// Rays cast from a walled-in rendezvous point to name its wall.
const WALL_RAYS: usize = 72;

/// Bisection steps locating where a ray first meets a threat (resolution: ray length / 2^40).
const HIT_STEPS: u32 = 40;

/// The area as a box.
pub fn area_box(scenario: &ValidScenario) -> Aabb {
    let area = scenario.area();
    Aabb::from_points(area.min, area.max)
}

/// A lower bound on the length of every threat-free path of `uav` (metres), and the finding
/// when its rendezvous point is unreachable or reachable only uncertified.
pub fn check_reach(scenario: &ValidScenario, uav: &ValidUav) -> (f64, Option<Finding>) {
    let field = uav.threat_field();
    let start = uav.start.position;
    let goal = uav.goal.position;
    let straight = start.distance(goal);
    let uav_id = uav.uav_id.clone();
    match shortest_path(
        field,
        start,
        goal,
        area_box(scenario),
        &ReferenceOptions::default(),
    ) {
        Ok(path) => (path.lower_bound_m.max(straight), None),
        Err(ReferenceError::Disconnected) => {
            let (wall_threats, area_boundary) =
                wall_around(field.threats(), goal, area_box(scenario));
            let finding = Finding {
                severity: Severity::Error,
                kind: FindingKind::Unreachable {
                    uav_id,
                    wall_threats,
                    area_boundary,
                },
            };
            (straight, Some(finding))
        }
        Err(ReferenceError::NoCertifiedPath { lower_bound_m }) => {
            let finding = Finding {
                severity: Severity::Warning,
                kind: FindingKind::Uncertified {
                    uav_id,
                    lower_bound_m,
                },
            };
            (lower_bound_m.max(straight), Some(finding))
        }
        Err(e) => {
            let finding = Finding {
                severity: Severity::Warning,
                kind: FindingKind::ReachUnknown {
                    uav_id,
                    reason: e.to_string(),
                },
            };
            (straight, Some(finding))
        }
    }
}

/// Where the ray from `from` in direction `dir` (unit) leaves `area`, as a length.
fn exit_length_m(from: Point2, dir: Vec2, area: Aabb) -> f64 {
    let axis = |p: f64, d: f64, lo: f64, hi: f64| {
        if d > 0.0 {
            (hi - p) / d
        } else if d < 0.0 {
            (lo - p) / d
        } else {
            f64::INFINITY
        }
    };
    axis(from.x, dir.x, area.min.x, area.max.x)
        .min(axis(from.y, dir.y, area.min.y, area.max.y))
        .max(0.0)
}

/// Length along the segment `from + t dir, t in [0, length]` where `threat` is first met,
/// or `None`. Meeting a prefix is monotone in its length, so bisection finds the first hit.
fn first_hit_m(threat: &Threat, from: Point2, dir: Vec2, length_m: f64) -> Option<f64> {
    let meets = |t: f64| {
        t > 0.0
            && Segment::try_new(from, from + dir * t).is_ok_and(|s| threat.segment_intersects(&s))
    };
    if !meets(length_m) {
        return None;
    }
    let (mut lo, mut hi) = (0.0, length_m);
    for _ in 0..HIT_STEPS {
        let mid = 0.5 * (lo + hi);
        if meets(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(hi)
}

/// The threats met first by rays from `point` in [`WALL_RAYS`] directions (sorted, unique),
/// and whether some ray reaches the area boundary instead.
pub fn wall_around(threats: &[Threat], point: Point2, area: Aabb) -> (Vec<usize>, bool) {
    let mut wall = Vec::new();
    let mut boundary = false;
    for k in 0..WALL_RAYS {
        let angle = core::f64::consts::TAU * k as f64 / WALL_RAYS as f64;
        let dir = Vec2::from_angle(angle);
        let length = exit_length_m(point, dir, area);
        let nearest = threats
            .iter()
            .enumerate()
            .filter_map(|(i, t)| first_hit_m(t, point, dir, length).map(|d| (d, i)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        match nearest {
            Some((_, i)) => wall.push(i),
            None => boundary = true,
        }
    }
    wall.sort_unstable();
    wall.dedup();
    (wall, boundary)
}
