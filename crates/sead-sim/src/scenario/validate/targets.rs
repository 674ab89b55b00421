//! Targets step: each target's id, position and attack radius, and its rendezvous points,
//! which assign the UAVs (paper Sec. 2.2, Table 7).

use std::collections::HashMap;

use sead_geom::{Point2, Pose2, Threat};

use super::ValidArea;
use super::checker::{Checker, HeadingFields};
use super::threats::check_outside_threats;
use super::uavs::{Assignment, UavDraft, UavIds};
use crate::error::ProblemKind;
use crate::scenario::{RendezvousSpec, Scenario, TargetSpec};

/// Tolerance for "a rendezvous point lies within the attack radius", metres.
const ATTACK_RADIUS_TOLERANCE_M: f64 = 1e-6;

/// One target as far as it checked: `None` for every part with a problem.
pub(super) struct TargetDraft {
    /// Position, metres.
    pub(super) position: Option<Point2>,
    /// Attack radius, metres.
    pub(super) attack_radius_m: Option<f64>,
    /// Indices of the UAVs its rendezvous points name (known ids only), in file order.
    pub(super) uav_indices: Vec<usize>,
}

/// What the rendezvous points are checked against: the area, the UAVs and the threats.
pub(super) struct TargetContext<'c, 's> {
    /// The mission area, when it checked.
    pub(super) area: Option<ValidArea>,
    /// The UAV ids.
    pub(super) ids: &'c UavIds<'s>,
    /// The threats, `None` where one has a problem.
    pub(super) threats: &'c [Option<Threat>],
}

/// Checks every target of `s` and assigns the UAVs in `drafts` to their rendezvous points.
pub(super) fn check_targets(
    s: &Scenario,
    cx: &mut Checker<'_>,
    context: &TargetContext<'_, '_>,
    drafts: &mut [UavDraft],
) -> Vec<TargetDraft> {
    if s.targets.is_empty() {
        cx.push("targets".into(), ProblemKind::Empty { what: "target" });
    }
    let mut target_by_id: HashMap<&str, usize> = HashMap::new();
    let mut targets = Vec::with_capacity(s.targets.len());
    for (t, target) in s.targets.iter().enumerate() {
        let path = format!("targets[{t}]");
        if let Some(&first) = target_by_id.get(target.target_id.as_str()) {
            cx.push(
                format!("{path}.target_id"),
                ProblemKind::DuplicateId {
                    what: "target",
                    id: target.target_id.clone(),
                    first_path: format!("targets[{first}].target_id"),
                },
            );
        } else {
            target_by_id.insert(&target.target_id, t);
        }
        let pos_path = format!("{path}.position_m");
        let position = cx.point(&pos_path, target.position_m);
        if let Some(p) = position {
            cx.in_area(&pos_path, p, context.area);
        }
        let attack_radius_m = cx.positive(
            format!("{path}.attack_radius_m"),
            target.attack_radius_m,
            "m",
        );
        if target.rendezvous.is_empty() {
            cx.push(
                format!("{path}.rendezvous"),
                ProblemKind::NoRendezvous {
                    target_id: target.target_id.clone(),
                },
            );
        }
        let owner = RendezvousOwner {
            index: t,
            spec: target,
            position,
            attack_radius_m,
        };
        let mut uav_indices = Vec::new();
        for (k, rv) in target.rendezvous.iter().enumerate() {
            if let Some(u) = check_rendezvous(cx, context, &owner, k, rv, drafts) {
                uav_indices.push(u);
            }
        }
        targets.push(TargetDraft {
            position,
            attack_radius_m,
            uav_indices,
        });
    }
    targets
}

/// The target a rendezvous point belongs to, with its checked position and attack radius.
struct RendezvousOwner<'a> {
    /// Index in the file's `targets`.
    index: usize,
    /// The target as written.
    spec: &'a TargetSpec,
    /// Its position, when it checked.
    position: Option<Point2>,
    /// Its attack radius, when it checked.
    attack_radius_m: Option<f64>,
}

/// Checks rendezvous point `k` of `target` and assigns its UAV; returns the UAV's index
/// when the id is known.
fn check_rendezvous(
    cx: &mut Checker<'_>,
    context: &TargetContext<'_, '_>,
    target: &RendezvousOwner<'_>,
    k: usize,
    rv: &RendezvousSpec,
    drafts: &mut [UavDraft],
) -> Option<usize> {
    let rv_path = format!("targets[{}].rendezvous[{k}]", target.index);
    let rv_path = rv_path.as_str();
    let rv_pos_path = format!("{rv_path}.position_m");
    let rv_pos = cx.point(&rv_pos_path, rv.position_m);
    let mut rv_in_area = true;
    if let Some(p) = rv_pos {
        rv_in_area = cx.in_area(&rv_pos_path, p, context.area);
        if let (Some(c), Some(r)) = (target.position, target.attack_radius_m) {
            let d = c.distance(p);
            if d > r + ATTACK_RADIUS_TOLERANCE_M {
                cx.push(
                    rv_pos_path.clone(),
                    ProblemKind::BeyondAttackRadius {
                        target_id: target.spec.target_id.clone(),
                        distance_m: d,
                        attack_radius_m: r,
                    },
                );
            }
        }
    }
    let heading = cx.heading(
        rv_path,
        "attack_heading",
        HeadingFields {
            deg: rv.attack_heading_deg,
            rad: rv.attack_heading_rad,
            compass_deg: rv.attack_heading_compass_deg,
        },
    );
    let goal = rv_pos.zip(heading).map(|(p, h)| Pose2::at(p, h));
    let Some(u) = context.ids.index_of(&rv.uav_id) else {
        cx.push(
            format!("{rv_path}.uav_id"),
            ProblemKind::UnknownUav {
                uav_id: rv.uav_id.clone(),
                known: context.ids.known().to_owned(),
            },
        );
        return None;
    };
    if let Some(draft) = drafts.get_mut(u) {
        if let Some(first) = &draft.assignment {
            let first_path = first.field_path.clone();
            cx.push(
                format!("{rv_path}.uav_id"),
                ProblemKind::UavAssignedTwice {
                    uav_id: rv.uav_id.clone(),
                    first_path,
                },
            );
        } else {
            draft.assignment = Some(Assignment {
                target_index: target.index,
                goal,
                field_path: format!("{rv_path}.uav_id"),
            });
        }
        if let (Some(p), true) = (rv_pos, rv_in_area) {
            let margin = draft.safety_radius_m.unwrap_or(0.0);
            check_outside_threats(
                cx,
                &rv_pos_path,
                "rendezvous point",
                p,
                margin,
                context.threats,
            );
        }
    }
    Some(u)
}
