//! The verification stage: every UAV's final path checked from its primitives alone.

use sead_geom::{Pose2, Primitive, ThreatField, angle};
use sead_rendezvous::{PathClearance, Schedule, SpeedProfile, path_clearance};

use super::{ARRIVAL_TOLERANCE_S, HEADING_TOLERANCE_RAD, POSITION_TOLERANCE_M};
use crate::scenario::{ValidScenario, ValidUav};

/// One UAV's verification, computed from its final primitives only.
#[derive(Clone, Debug, PartialEq)]
pub struct UavCheck {
    /// The UAV.
    pub uav_id: String,
    /// Largest gap between consecutive primitives, metres.
    pub max_gap_m: f64,
    /// Distance of the path's first point from the start, metres.
    pub start_error_m: f64,
    /// Distance of the path's last point from the rendezvous point, metres.
    pub end_error_m: f64,
    /// |final heading - attack heading|, radians.
    pub end_heading_error_rad: f64,
    /// Length inside the threats (inflated by the UAV's safety radius), metres (exact).
    pub exposure_m: f64,
    /// The smallest clearance of the path to those threats, exact, and where
    /// ([`sead_rendezvous::path_clearance`]); `None` without threats.
    pub min_clearance: Option<PathClearance>,
    /// When the UAV is at the smallest clearance, seconds (from its launch time and speed
    /// profile).
    pub min_clearance_time_s: f64,
    /// Every speed of the profile lies in `[v_min, v_max]`.
    pub speed_in_range: bool,
    /// Smallest over the arcs of radius minus `v / omega` at the fastest speed flown on the
    /// arc, metres (>= 0 is flyable).
    pub turn_radius_slack_m: f64,
    /// |profile length - path length|, metres (the profile covers the path).
    pub profile_gap_m: f64,
    /// |time to fly the profile - target arrival|, seconds.
    pub arrival_error_s: f64,
}

impl UavCheck {
    /// Every check holds within the tolerances of this module.
    pub fn passed(&self) -> bool {
        self.max_gap_m <= POSITION_TOLERANCE_M
            && self.start_error_m <= POSITION_TOLERANCE_M
            && self.end_error_m <= POSITION_TOLERANCE_M
            && self.end_heading_error_rad <= HEADING_TOLERANCE_RAD
            && self.exposure_m == 0.0
            && self
                .min_clearance
                .is_none_or(|c| c.clearance_m >= -POSITION_TOLERANCE_M)
            && self.speed_in_range
            && self.turn_radius_slack_m >= -POSITION_TOLERANCE_M
            && self.profile_gap_m <= POSITION_TOLERANCE_M
            && self.arrival_error_s <= ARRIVAL_TOLERANCE_S
    }
}

/// Checks every UAV's scheduled path against its threat field ([`ValidUav::threat_field`]).
pub(super) fn verify_all(scenario: &ValidScenario, schedule: &Schedule) -> Vec<UavCheck> {
    schedule
        .uavs
        .iter()
        .filter_map(|s| {
            let uav = scenario.uav(&s.uav_id)?;
            let field = uav.threat_field();
            let mut check = verify(
                uav,
                field,
                s.primitives(),
                &s.profile,
                s.target_arrival_s - s.launch_s,
            );
            check.min_clearance = path_clearance(&s.path, field);
            check.min_clearance_time_s = check
                .min_clearance
                .map_or(s.launch_s, |c| s.launch_s + s.profile.time_at_s(c.at_m));
            Some(check)
        })
        .collect()
}

/// Checks one UAV's final path from its primitives alone.
fn verify(
    uav: &ValidUav,
    field: &ThreatField,
    prims: &[Primitive],
    profile: &SpeedProfile,
    target_arrival_s: f64,
) -> UavCheck {
    let mut max_gap_m: f64 = 0.0;
    for pair in prims.windows(2) {
        max_gap_m = max_gap_m.max(pair[0].end_point().distance(pair[1].start_point()));
    }
    let (start_error_m, end_error_m, end_heading_error_rad) = match (prims.first(), prims.last()) {
        (Some(first), Some(last)) => {
            let end: Pose2 = last.pose_at(last.length_m());
            (
                first.start_point().distance(uav.start.position),
                end.position.distance(uav.goal.position),
                angle::angle_diff(end.heading_rad, uav.goal.heading_rad).abs(),
            )
        }
        _ => (f64::INFINITY, f64::INFINITY, f64::INFINITY),
    };
    let exposure_m: f64 = prims.iter().map(|p| field.exposure_m(p)).sum();
    let turn_radius_slack_m = turn_radius_slack_m(uav, prims, profile);
    let length_m: f64 = prims.iter().map(Primitive::length_m).sum();
    UavCheck {
        uav_id: uav.uav_id.clone(),
        max_gap_m,
        start_error_m,
        end_error_m,
        end_heading_error_rad,
        exposure_m,
        min_clearance: None,
        min_clearance_time_s: 0.0,
        speed_in_range: !profile.sections().is_empty() && profile.within(&uav.airframe),
        turn_radius_slack_m,
        profile_gap_m: (profile.length_m() - length_m).abs(),
        arrival_error_s: (profile.duration_s() - target_arrival_s).abs(),
    }
}

/// Smallest `radius - v / omega` over the arcs, `v` the fastest speed of any profile section
/// that overlaps the arc (infinite without arcs).
fn turn_radius_slack_m(uav: &ValidUav, prims: &[Primitive], profile: &SpeedProfile) -> f64 {
    let mut slack = f64::INFINITY;
    let mut arc_start_m = 0.0;
    for p in prims {
        let len = p.length_m();
        if let Primitive::Arc(a) = p
            && len > 0.0
        {
            let mut section_start_m = 0.0;
            let mut fastest: f64 = 0.0;
            for sec in profile.sections() {
                let section_end_m = section_start_m + sec.length_m;
                if section_end_m > arc_start_m && section_start_m < arc_start_m + len {
                    fastest = fastest.max(sec.speed_mps);
                }
                section_start_m = section_end_m;
            }
            slack = slack.min(a.radius_m - uav.airframe.radius_at(fastest));
        }
        arc_start_m += len;
    }
    slack
}
