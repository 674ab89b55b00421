//! One UAV's mission as MAVLink mission items, shared by the `.plan` and `QGC WPL 110`
//! writers: take-off, the speed, waypoints sampling the flown Dubins path, circling loops as
//! loiter items, and the rendezvous point last.
//!
//! Waypoints sample each arc with equal chords no farther than [`MAX_CHORD_ERROR_M`] from
//! the arc (see [`super::shapes::arc_chord_count`]); segments need only their ends. The bound is
//! half the waypoints' acceptance radius [`ACCEPTANCE_RADIUS_M`], so the polyline the
//! autopilot flies never leaves the planned path by more than the radius it accepts a
//! waypoint within.

use std::f64::consts::TAU;

use sead_geom::{Point2, Primitive};

use super::shapes::push_primitive_points;
use crate::report::{ManeuverReport, Report, UavReport};

/// `MAV_CMD_NAV_WAYPOINT`.
pub const NAV_WAYPOINT: u16 = 16;
/// `MAV_CMD_NAV_LOITER_TURNS`.
pub const NAV_LOITER_TURNS: u16 = 18;
/// `MAV_CMD_NAV_TAKEOFF`.
pub const NAV_TAKEOFF: u16 = 22;
/// `MAV_CMD_DO_CHANGE_SPEED`.
pub const DO_CHANGE_SPEED: u16 = 178;
/// `MAV_FRAME_GLOBAL`: altitude above mean sea level (home rows).
pub const FRAME_GLOBAL: u8 = 0;
/// `MAV_FRAME_MISSION`: no position (DO commands).
pub const FRAME_MISSION: u8 = 2;
/// `MAV_FRAME_GLOBAL_RELATIVE_ALT`: altitude above home.
pub const FRAME_GLOBAL_RELATIVE_ALT: u8 = 3;

/// The acceptance radius of every exported waypoint (`NAV_WAYPOINT` param 2), metres.
pub const ACCEPTANCE_RADIUS_M: f64 = 30.0;
/// The largest distance between a chord joining two exported waypoints and the planned
/// path, metres: half of [`ACCEPTANCE_RADIUS_M`].
pub const MAX_CHORD_ERROR_M: f64 = ACCEPTANCE_RADIUS_M / 2.0;
/// Minimum take-off pitch (`NAV_TAKEOFF` param 1), degrees.
pub const TAKEOFF_PITCH_DEG: f64 = 15.0;
/// `DO_CHANGE_SPEED` param 1: the speed is a ground speed (the plan's speeds are over
/// ground; there is no wind in the model).
pub const SPEED_TYPE_GROUND: f64 = 1.0;

/// A sub-piece shorter than this is not sampled (a split at a piece's end), metres.
const MIN_PIECE_M: f64 = 1e-6;

/// One mission item, positioned in the local frame.
#[derive(Clone, Debug, PartialEq)]
pub struct MissionItem {
    /// The MAVLink command (`MAV_CMD`).
    pub command: u16,
    /// The MAVLink frame (`MAV_FRAME`).
    pub frame: u8,
    /// Params 1 to 4, as MAVLink defines them for `command`.
    pub params: [f64; 4],
    /// Where (params 5 and 6), local metres; `None` for commands without a position.
    pub position: Option<Point2>,
    /// Param 7: altitude above home, metres (0 without a position).
    pub altitude_m: f64,
}

/// One UAV's mission: home, items, and what the files state about it.
#[derive(Clone, Debug, PartialEq)]
pub struct UavMission {
    /// The UAV.
    pub uav_id: String,
    /// Home: the start position, local metres.
    pub home: Point2,
    /// Cruise altitude above home, metres.
    pub altitude_m: f64,
    /// The first scheduled speed, m/s (the plan's cruise speed).
    pub cruise_speed_mps: f64,
    /// The items in flight order; the last is the rendezvous waypoint.
    pub items: Vec<MissionItem>,
}

/// The mission of `uav` (one of `report.uavs`).
pub fn uav_mission(report: &Report, uav: &UavReport) -> UavMission {
    let scenario = &report.scenario.scenario;
    let altitude_m = scenario
        .uavs
        .iter()
        .find(|u| u.uav_id == uav.uav_id)
        .map_or_else(
            || {
                scenario
                    .default_altitude_m
                    .unwrap_or(crate::scenario::DEFAULT_ALTITUDE_M)
            },
            |u| scenario.altitude_m(u),
        );
    let home = Point2::new(uav.start.x_m, uav.start.y_m);
    let cruise_speed_mps = uav.speed_profile.first().map_or(0.0, |s| s.speed_mps);
    let mut items = vec![
        MissionItem {
            command: NAV_TAKEOFF,
            frame: FRAME_GLOBAL_RELATIVE_ALT,
            params: [TAKEOFF_PITCH_DEG, 0.0, 0.0, 0.0],
            position: Some(home),
            altitude_m,
        },
        change_speed(cruise_speed_mps),
    ];
    let loops = match uav.maneuver {
        ManeuverReport::Circling { loops, .. } => loops,
        _ => 0,
    };
    let prims: Vec<Primitive> = uav.path.iter().map(|p| p.primitive()).collect();
    let breaks = speed_breaks(uav);
    push_path_items(&mut items, &prims, &breaks, loops, altitude_m);
    // The rendezvous point exactly, whatever the rounding of the path's end.
    let rendezvous = Point2::new(uav.rendezvous.x_m, uav.rendezvous.y_m);
    match items.last_mut() {
        Some(last) if last.command == NAV_WAYPOINT => last.position = Some(rendezvous),
        _ => items.push(waypoint(rendezvous, altitude_m)),
    }
    UavMission {
        uav_id: uav.uav_id.clone(),
        home,
        altitude_m,
        cruise_speed_mps,
        items,
    }
}

fn waypoint(at: Point2, altitude_m: f64) -> MissionItem {
    MissionItem {
        command: NAV_WAYPOINT,
        frame: FRAME_GLOBAL_RELATIVE_ALT,
        params: [0.0, ACCEPTANCE_RADIUS_M, 0.0, 0.0],
        position: Some(at),
        altitude_m,
    }
}

fn change_speed(speed_mps: f64) -> MissionItem {
    MissionItem {
        command: DO_CHANGE_SPEED,
        frame: FRAME_MISSION,
        // Param 3: throttle -1 = no change; param 4: 0 = absolute speed.
        params: [SPEED_TYPE_GROUND, speed_mps, -1.0, 0.0],
        position: None,
        altitude_m: 0.0,
    }
}

/// Where along the path the scheduled speed changes: (arc length, metres; new speed, m/s).
fn speed_breaks(uav: &UavReport) -> Vec<(f64, f64)> {
    let mut s_m = 0.0;
    let mut breaks = Vec::new();
    for pair in uav.speed_profile.windows(2) {
        s_m += pair[0].speed_mps * (pair[0].to_s - pair[0].from_s);
        if pair[1].speed_mps != pair[0].speed_mps {
            breaks.push((s_m, pair[1].speed_mps));
        }
    }
    breaks
}

/// A circling loop of the flown path: an arc of `loops` full turns (a Dubins arc turns
/// less than once).
fn is_loop(prim: &Primitive, loops: u32) -> bool {
    match prim {
        Primitive::Arc(a) => loops > 0 && a.sweep_rad.abs() >= TAU * f64::from(loops) - 1e-6,
        Primitive::Segment(_) => false,
    }
}

/// Appends the items flying `prims`: waypoints, a loiter for each circling loop, and a
/// waypoint then `DO_CHANGE_SPEED` wherever the speed changes (`breaks`).
fn push_path_items(
    items: &mut Vec<MissionItem>,
    prims: &[Primitive],
    breaks: &[(f64, f64)],
    loops: u32,
    altitude_m: f64,
) {
    let mut next_break = breaks.iter().peekable();
    let mut start_m = 0.0;
    for prim in prims {
        let length_m = prim.length_m();
        if let (true, Primitive::Arc(a)) = (is_loop(prim, loops), prim) {
            // MAVLink: a positive loiter radius circles clockwise.
            let radius_m = if a.sweep_rad < 0.0 {
                a.radius_m
            } else {
                -a.radius_m
            };
            items.push(MissionItem {
                command: NAV_LOITER_TURNS,
                frame: FRAME_GLOBAL_RELATIVE_ALT,
                // Param 2: no heading required; param 4: leave on the tangent (1).
                params: [f64::from(loops), 0.0, radius_m, 1.0],
                position: Some(a.center),
                altitude_m,
            });
            // A speed change inside the loop takes effect when the loop is left.
            while let Some(&(_, speed)) = next_break.next_if(|b| b.0 <= start_m + length_m) {
                items.push(change_speed(speed));
            }
            start_m += length_m;
            continue;
        }
        let mut rest = *prim;
        let mut rest_start_m = start_m;
        while let Some(&(at_m, speed)) = next_break.next_if(|b| b.0 <= start_m + length_m) {
            let (before, after) = rest.split_at(at_m - rest_start_m);
            push_sampled(items, &before, altitude_m);
            items.push(change_speed(speed));
            rest_start_m += before.length_m();
            rest = after;
        }
        push_sampled(items, &rest, altitude_m);
        start_m += length_m;
    }
}

fn push_sampled(items: &mut Vec<MissionItem>, prim: &Primitive, altitude_m: f64) {
    if prim.length_m() < MIN_PIECE_M {
        return;
    }
    let mut points = Vec::new();
    push_primitive_points(&mut points, prim, MAX_CHORD_ERROR_M);
    items.extend(points.into_iter().map(|p| waypoint(p, altitude_m)));
}

/// The polyline the waypoints of `mission` trace (home first, loiters and commands
/// without a position left out): what an autopilot flies between loops.
pub fn waypoint_polyline(mission: &UavMission) -> Vec<Point2> {
    std::iter::once(mission.home)
        .chain(
            mission
                .items
                .iter()
                .filter(|i| i.command == NAV_WAYPOINT)
                .filter_map(|i| i.position),
        )
        .collect()
}
