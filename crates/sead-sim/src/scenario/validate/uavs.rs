//! UAV steps: each UAV's id, start pose, speed range, turn rate and safety radius; and,
//! once targets are read, that every UAV is assigned and starts outside every threat.

use std::collections::HashMap;

use sead_dubins::Airframe;
use sead_geom::{Pose2, Threat};

use super::ValidArea;
use super::checker::{Checker, HeadingFields};
use super::limits::{ALTITUDE_M, SAFETY_RADIUS_M, SPEED_MPS, TURN_RATE_RADPS};
use super::threats::check_outside_threats;
use crate::error::ProblemKind;
use crate::scenario::Scenario;

/// The UAV ids of a scenario: where each is first used, and the list shown when an unknown
/// id is named.
pub(super) struct UavIds<'s> {
    /// Index of the first UAV with each id.
    first_index: HashMap<&'s str, usize>,
    /// The distinct ids in file order, comma-separated.
    known: String,
}

impl<'s> UavIds<'s> {
    /// The ids of `s.uavs`.
    pub(super) fn of(s: &'s Scenario) -> Self {
        let mut first_index = HashMap::new();
        let mut known: Vec<&str> = Vec::with_capacity(s.uavs.len());
        for (i, u) in s.uavs.iter().enumerate() {
            if let std::collections::hash_map::Entry::Vacant(e) =
                first_index.entry(u.uav_id.as_str())
            {
                e.insert(i);
                known.push(&u.uav_id);
            }
        }
        UavIds {
            first_index,
            known: known.join(", "),
        }
    }

    /// Index of the first UAV named `uav_id`.
    pub(super) fn index_of(&self, uav_id: &str) -> Option<usize> {
        self.first_index.get(uav_id).copied()
    }

    /// The known ids, comma-separated.
    pub(super) fn known(&self) -> &str {
        &self.known
    }
}

/// The speed range `[v_min, v_max]` of a UAV, checked: `0 < v_min <= v_max`, m/s.
#[derive(Clone, Copy, Debug)]
struct SpeedRange {
    /// v_min, m/s.
    min_speed_mps: f64,
    /// v_max, m/s.
    max_speed_mps: f64,
}

/// Which rendezvous point a UAV is assigned to.
#[derive(Clone, Debug)]
pub(super) struct Assignment {
    /// Index of the target in the file's `targets`.
    pub(super) target_index: usize,
    /// The goal pose (rendezvous point and attack heading), `None` when either has a problem.
    pub(super) goal: Option<Pose2>,
    /// Field path of the rendezvous entry's `uav_id`, named when a second one claims the UAV.
    pub(super) field_path: String,
}

/// One UAV as far as it checked: `None` for every part with a problem.
pub(super) struct UavDraft {
    /// Start pose.
    pub(super) start: Option<Pose2>,
    /// Speed range and turn rate, when both checked.
    pub(super) airframe: Option<Airframe>,
    /// Safety radius, metres (the scenario's default when the UAV gives none).
    pub(super) safety_radius_m: Option<f64>,
    /// Launch time, seconds (0 when the file gives none).
    pub(super) launch_s: Option<f64>,
    /// Its rendezvous point, set by the target step.
    pub(super) assignment: Option<Assignment>,
}

/// Checks every UAV of `s`, in file order.
pub(super) fn check_uavs(
    s: &Scenario,
    cx: &mut Checker<'_>,
    ids: &UavIds<'_>,
    area: Option<ValidArea>,
) -> Vec<UavDraft> {
    if s.uavs.is_empty() {
        cx.push("uavs".into(), ProblemKind::Empty { what: "UAV" });
    }
    let mut drafts = Vec::with_capacity(s.uavs.len());
    for (i, u) in s.uavs.iter().enumerate() {
        let path = format!("uavs[{i}]");
        if let Some(first) = ids.index_of(&u.uav_id)
            && first != i
        {
            cx.push(
                format!("{path}.uav_id"),
                ProblemKind::DuplicateId {
                    what: "UAV",
                    id: u.uav_id.clone(),
                    first_path: format!("uavs[{first}].uav_id"),
                },
            );
        }
        let pos_path = format!("{path}.start.position_m");
        let position = cx.point(&pos_path, u.start.position_m);
        if let Some(p) = position {
            cx.in_area(&pos_path, p, area);
        }
        let heading = cx.heading(
            &format!("{path}.start"),
            "heading",
            HeadingFields {
                deg: u.start.heading_deg,
                rad: u.start.heading_rad,
                compass_deg: u.start.heading_compass_deg,
            },
        );
        if let Some(altitude_m) = u.altitude_m {
            let altitude_path = format!("{path}.altitude_m");
            if cx
                .positive(altitude_path.clone(), altitude_m, "m")
                .is_some()
            {
                cx.within(altitude_path, altitude_m, &ALTITUDE_M);
            }
        }
        let speed = check_speed_range(cx, &path, u.speed_range_mps);
        let turn_rate_path = format!("{path}.turn_rate_radps");
        let turn_rate_radps = cx
            .positive(turn_rate_path.clone(), u.turn_rate_radps, "rad/s")
            .filter(|&w| cx.within(turn_rate_path, w, &TURN_RATE_RADPS));
        let safety_path = format!("{path}.safety_radius_m");
        let safety_radius_m = match u.safety_radius_m {
            Some(r) => cx
                .non_negative(safety_path.clone(), r, "m")
                .filter(|&r| cx.within(safety_path, r, &SAFETY_RADIUS_M)),
            None => Some(super::safety::default_safety_radius_m(s)),
        };
        let launch_s = match u.start.time_s {
            Some(t) => {
                let time_path = format!("{path}.start.time_s");
                cx.non_negative(time_path.clone(), t, "s")
                    .filter(|&t| cx.within(time_path, t, &super::limits::MISSION_TIME_S))
            }
            None => Some(0.0),
        };
        // Both parts checked as Airframe::new checks them, so it cannot fail here.
        let airframe = speed
            .zip(turn_rate_radps)
            .and_then(|(v, omega)| Airframe::new(v.min_speed_mps, v.max_speed_mps, omega).ok());
        drafts.push(UavDraft {
            start: position.zip(heading).map(|(p, h)| Pose2::at(p, h)),
            airframe,
            safety_radius_m,
            launch_s,
            assignment: None,
        });
    }
    drafts
}

/// The speed range of UAV `path`: both speeds positive, `v_min <= v_max`.
fn check_speed_range(cx: &mut Checker<'_>, path: &str, range_mps: [f64; 2]) -> Option<SpeedRange> {
    let speed_path = format!("{path}.speed_range_mps");
    let mut speed = |k: usize| {
        let field = format!("{speed_path}[{k}]");
        cx.positive(field.clone(), range_mps[k], "m/s")
            .filter(|&v| cx.within(field, v, &SPEED_MPS))
    };
    let v_min = speed(0);
    let v_max = speed(1);
    match (v_min, v_max) {
        (Some(lo), Some(hi)) if lo <= hi => Some(SpeedRange {
            min_speed_mps: lo,
            max_speed_mps: hi,
        }),
        (Some(lo), Some(hi)) => {
            cx.push(
                speed_path,
                ProblemKind::SpeedRangeReversed {
                    v_min_mps: lo,
                    v_max_mps: hi,
                },
            );
            None
        }
        _ => None,
    }
}

/// After the target step: every UAV has a rendezvous point, and every start inside the
/// area lies outside every threat (inflated by the UAV's safety radius).
pub(super) fn check_uavs_placed(
    s: &Scenario,
    cx: &mut Checker<'_>,
    ids: &UavIds<'_>,
    placement: (Option<ValidArea>, &[Option<Threat>]),
    drafts: &[UavDraft],
) {
    let (area, threats) = placement;
    for (i, (u, draft)) in s.uavs.iter().zip(drafts).enumerate() {
        // A repeated id is reported as a duplicate; its rendezvous point belongs to the
        // first UAV of that id, so "unassigned" would be a follow-on error.
        let repeated = ids.index_of(&u.uav_id).is_some_and(|first| first < i);
        if draft.assignment.is_none() && !repeated {
            cx.push(
                format!("uavs[{i}].uav_id"),
                ProblemKind::UavUnassigned {
                    uav_id: u.uav_id.clone(),
                },
            );
        }
        if let Some(start) = draft.start
            && area.is_none_or(|a| a.contains(start.position))
        {
            let margin = draft.safety_radius_m.unwrap_or(0.0);
            check_outside_threats(
                cx,
                &format!("uavs[{i}].start.position_m"),
                "start",
                start.position,
                margin,
                threats,
            );
        }
    }
}
