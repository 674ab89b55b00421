//! Clearance of the start pose and of the arrival pose for turns of radius r_max.
//!
//! # Criterion
//!
//! For a pose `P` (the start; for the rendezvous point its attack heading reversed, since a
//! path arriving at `P` flown backwards leaves `P` reversed with the same turn bound), with
//! `r = r_max = v_max / omega` (the radius the pipeline flies: a leg never turns tighter):
//!
//! - **error (boxed in)** when one threat region `T` (convex, inflated by the UAV's safety
//!   radius) meets both the left and the right *quarter* turn at `P`: the arcs of radius `r`
//!   tangent to the heading at `P`, each a quarter circle long (exact arc queries of
//!   sead-geom). `T` is convex, so it holds the chord between the two hit points, which
//!   crosses the heading line within `r` ahead: the two quarter arcs and `T` close a pocket
//!   in front of `P` no wider than `2 r` and no deeper than `r`. Every path with turns no
//!   tighter than `r` starts into the pocket and can leave it only through `T` (turning back
//!   out of a pocket that shallow would need a turn tighter than `r`); the tests check this
//!   against a dense sample of escape manoeuvres (turn, straight, turn).
//! - **warning (tight)** otherwise, when the full left and the full right turn circles at
//!   `P` both meet threats: the two tightest escapes are blocked and the planner has little
//!   room.

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use sead_geom::{Arc, Pose2, Primitive, Threat, Vec2};

use super::{Finding, FindingKind, PoseRole, Severity};
use crate::scenario::ValidUav;

/// The turn of radius `radius_m` at `pose` sweeping `angle_rad`, to the left when `left`.
fn turn(pose: Pose2, radius_m: f64, left: bool, angle_rad: f64) -> Primitive {
    Primitive::Arc(Arc::from_pose(pose, radius_m, left, angle_rad * radius_m))
}

/// `threat` boxes `pose` in for turns of radius `radius_m` (the module's criterion).
pub fn boxes_in(threat: &Threat, pose: Pose2, radius_m: f64) -> bool {
    threat.intersects(&turn(pose, radius_m, true, FRAC_PI_2))
        && threat.intersects(&turn(pose, radius_m, false, FRAC_PI_2))
}

/// Distance straight ahead of `pose` to `threat` (within `max_m`), metres.
fn ahead_m(threat: &Threat, pose: Pose2, max_m: f64) -> f64 {
    let dir = Vec2::from_angle(pose.heading_rad);
    let from = pose.position;
    let meets = |t: f64| {
        t > 0.0
            && sead_geom::Segment::try_new(from, from + dir * t)
                .is_ok_and(|s| threat.segment_intersects(&s))
    };
    if !meets(max_m) {
        return max_m;
    }
    let (mut lo, mut hi) = (0.0, max_m);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if meets(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The findings of one pose.
pub fn check_pose(
    uav_id: &str,
    threats: &[Threat],
    pose: Pose2,
    role: PoseRole,
    radius_m: f64,
) -> Option<Finding> {
    if let Some((threat_index, t)) = threats
        .iter()
        .enumerate()
        .find(|(_, t)| boxes_in(t, pose, radius_m))
    {
        return Some(Finding {
            severity: Severity::Error,
            kind: FindingKind::Trapped {
                uav_id: uav_id.to_owned(),
                role,
                threat_index,
                radius_m,
                ahead_m: ahead_m(t, pose, 2.0 * radius_m),
            },
        });
    }
    let meeting = |left: bool| -> Vec<usize> {
        let circle = turn(pose, radius_m, left, TAU);
        threats
            .iter()
            .enumerate()
            .filter(|(_, t)| t.intersects(&circle))
            .map(|(i, _)| i)
            .collect()
    };
    let left_threats = meeting(true);
    let right_threats = meeting(false);
    (!left_threats.is_empty() && !right_threats.is_empty()).then(|| Finding {
        severity: Severity::Warning,
        kind: FindingKind::TightTurns {
            uav_id: uav_id.to_owned(),
            role,
            left_threats,
            right_threats,
            radius_m,
        },
    })
}

/// The start pose and the reversed arrival pose of `uav`, checked at r_max.
pub fn check_poses(uav: &ValidUav) -> Vec<Finding> {
    let threats = uav.threat_field().threats();
    let radius_m = uav.r_max_m();
    let goal = uav.goal;
    let reversed = Pose2::new(goal.position.x, goal.position.y, goal.heading_rad + PI);
    [
        check_pose(&uav.uav_id, threats, uav.start, PoseRole::Start, radius_m),
        check_pose(
            &uav.uav_id,
            threats,
            reversed,
            PoseRole::Rendezvous,
            radius_m,
        ),
    ]
    .into_iter()
    .flatten()
    .collect()
}
