//! QGroundControl `.plan` files: one JSON document per UAV (`fileType "Plan"`, version 1,
//! mission version 2, geofence version 2, rally points version 2), as QGroundControl's plan
//! file format documents them.
//!
//! The mission holds the planned home position (the UAV's start, at the origin's height),
//! the firmware (PX4) and vehicle type (fixed wing), and the items of
//! [`super::mission::uav_mission`] as `SimpleItem`s with altitudes relative to home. The
//! threats are geofence exclusion zones: circles as circles, every other shape as a
//! polygon (ellipses circumscribed, see [`super::shapes`]).

use serde_json::{Value, json};

use super::geodesy::LocalFrame;
use super::mission::{MissionItem, UavMission};
use super::{Context, HEADING_CONVENTION};

/// `MAV_AUTOPILOT_PX4`, the plan's `firmwareType`.
pub const FIRMWARE_PX4: u8 = 12;
/// `MAV_TYPE_FIXED_WING`, the plan's `vehicleType`.
pub const VEHICLE_FIXED_WING: u8 = 1;
/// QGroundControl's altitude mode "relative to home" (`AltitudeMode`,
/// `globalPlanAltitudeMode`).
const ALTITUDE_MODE_RELATIVE: u8 = 1;

/// The `.plan` document of `mission`, pretty-printed with a trailing newline.
pub(super) fn plan_json(cx: &Context<'_>, mission: &UavMission) -> String {
    let frame = &cx.frame;
    let home = frame.to_geodetic(mission.home.x, mission.home.y);
    let items: Vec<Value> = mission
        .items
        .iter()
        .enumerate()
        .map(|(i, item)| simple_item(frame, item, i + 1))
        .collect();
    let uav = cx.uav(&mission.uav_id);
    let document = json!({
        "fileType": "Plan",
        "version": 1,
        "groundStation": "QGroundControl",
        "mission": {
            "version": 2,
            "firmwareType": FIRMWARE_PX4,
            "vehicleType": VEHICLE_FIXED_WING,
            "cruiseSpeed": mission.cruise_speed_mps,
            "hoverSpeed": mission.cruise_speed_mps,
            "globalPlanAltitudeMode": ALTITUDE_MODE_RELATIVE,
            "plannedHomePosition": [home.lat_deg, home.lon_deg, frame.origin_alt_m()],
            "items": items,
        },
        "geoFence": geofence(cx),
        "rallyPoints": { "version": 2, "points": [] },
        "sead": {
            "uav_id": mission.uav_id,
            "target_id": uav.map(|u| u.target_id.as_str()),
            "heading_convention": HEADING_CONVENTION,
            "attack_heading_compass_deg": uav.map(|u| super::compass_deg(u.rendezvous.heading_rad)),
            "arrival_s": uav.map(|u| u.arrival_s),
            "acceptance_radius_m": super::mission::ACCEPTANCE_RADIUS_M,
            "max_chord_error_m": super::mission::MAX_CHORD_ERROR_M,
        },
    });
    super::pretty(&document)
}

fn simple_item(frame: &LocalFrame, item: &MissionItem, jump_id: usize) -> Value {
    let [p1, p2, p3, p4] = item.params;
    match item.position {
        Some(p) => {
            let g = frame.to_geodetic(p.x, p.y);
            json!({
                "type": "SimpleItem",
                "autoContinue": true,
                "command": item.command,
                "doJumpId": jump_id,
                "frame": item.frame,
                "params": [p1, p2, p3, p4, g.lat_deg, g.lon_deg, item.altitude_m],
                "Altitude": item.altitude_m,
                "AltitudeMode": ALTITUDE_MODE_RELATIVE,
                "AMSLAltAboveTerrain": null,
            })
        }
        None => json!({
            "type": "SimpleItem",
            "autoContinue": true,
            "command": item.command,
            "doJumpId": jump_id,
            "frame": item.frame,
            "params": [p1, p2, p3, p4, 0, 0, 0],
        }),
    }
}

fn geofence(cx: &Context<'_>) -> Value {
    let mut circles = Vec::new();
    let mut polygons = Vec::new();
    for (spec, outline) in cx.threat_specs().iter().zip(&cx.outlines) {
        if let sead_geom::ThreatSpec::Circle { center_m, radius_m } = spec {
            let c = cx.frame.to_geodetic(center_m[0], center_m[1]);
            circles.push(json!({
                "version": 1,
                "inclusion": false,
                "circle": { "center": [c.lat_deg, c.lon_deg], "radius": radius_m },
            }));
        } else {
            let vertices: Vec<Value> = outline
                .vertices
                .iter()
                .map(|v| {
                    let g = cx.frame.to_geodetic(v.x, v.y);
                    json!([g.lat_deg, g.lon_deg])
                })
                .collect();
            polygons.push(json!({ "version": 1, "inclusion": false, "polygon": vertices }));
        }
    }
    json!({ "version": 2, "circles": circles, "polygons": polygons })
}
