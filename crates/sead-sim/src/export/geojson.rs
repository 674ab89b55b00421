//! GeoJSON (RFC 7946): one `FeatureCollection` of the whole mission, positions
//! `[longitude, latitude]` in degrees on WGS-84.
//!
//! Features, each with a `kind` property: `threat` (a Polygon, its exterior ring
//! counter-clockwise and closed; circles and ellipses circumscribed within the
//! `chord_error_m` property), `path` (a LineString per UAV within [`PATH_CHORD_ERROR_M`] of the
//! flown path, loops included, with `uav`, `speed_mps`, `arrival_s` and the speed profile),
//! `start`, `target` and `rendezvous` (Points). Altitudes are properties
//! (`altitude_m`, above home), not third coordinates, which RFC 7946 reserves for heights
//! above the ellipsoid.

use serde_json::{Value, json};

use super::shapes::path_polyline;
use super::{Context, HEADING_CONVENTION, compass_deg};
use crate::report::ManeuverReport;

/// The largest distance between an exported path line and the flown path, metres (map
/// lines are finer than the waypoints).
pub const PATH_CHORD_ERROR_M: f64 = 1.0;

fn feature(geometry: Value, properties: Value) -> Value {
    json!({ "type": "Feature", "geometry": geometry, "properties": properties })
}

/// The maneuver's name: `speed_control`, `circling` or `detour`.
pub(super) fn maneuver_name(m: &ManeuverReport) -> &'static str {
    match m {
        ManeuverReport::SpeedControl { .. } => "speed_control",
        ManeuverReport::Circling { .. } => "circling",
        ManeuverReport::Detour { .. } => "detour",
    }
}

/// The mission as GeoJSON text, pretty-printed with a trailing newline.
pub(super) fn geojson_text(cx: &Context<'_>) -> String {
    let lon_lat = |x: f64, y: f64| {
        let g = cx.frame.to_geodetic(x, y);
        json!([g.lon_deg, g.lat_deg])
    };
    let mut features = Vec::new();
    for (i, (spec, outline)) in cx.threat_specs().iter().zip(&cx.outlines).enumerate() {
        let mut ring: Vec<Value> = outline.vertices.iter().map(|v| lon_lat(v.x, v.y)).collect();
        if let Some(first) = ring.first().cloned() {
            ring.push(first);
        }
        features.push(feature(
            json!({ "type": "Polygon", "coordinates": [ring] }),
            json!({
                "kind": "threat",
                "threat_index": i,
                "shape": spec.kind_name(),
                "chord_error_m": outline.chord_error_m,
            }),
        ));
    }
    for u in &cx.report.uavs {
        let prims: Vec<_> = u.path.iter().map(|p| p.primitive()).collect();
        let line: Vec<Value> = path_polyline(&prims, PATH_CHORD_ERROR_M)
            .iter()
            .map(|p| lon_lat(p.x, p.y))
            .collect();
        features.push(feature(
            json!({ "type": "LineString", "coordinates": line }),
            json!({
                "kind": "path",
                "uav": u.uav_id,
                "target": u.target_id,
                "speed_mps": u.speed_profile.first().map(|s| s.speed_mps),
                "speed_profile": u.speed_profile,
                "arrival_s": u.arrival_s,
                "target_arrival_s": u.target_arrival_s,
                "length_m": u.dpl_after_m,
                "maneuver": maneuver_name(&u.maneuver),
                "altitude_m": cx.altitude_m(&u.uav_id),
                "chord_error_m": PATH_CHORD_ERROR_M,
            }),
        ));
        features.push(feature(
            json!({ "type": "Point", "coordinates": lon_lat(u.start.x_m, u.start.y_m) }),
            json!({
                "kind": "start",
                "uav": u.uav_id,
                "heading_compass_deg": compass_deg(u.start.heading_rad),
                "altitude_m": cx.altitude_m(&u.uav_id),
            }),
        ));
        features.push(feature(
            json!({ "type": "Point", "coordinates": lon_lat(u.rendezvous.x_m, u.rendezvous.y_m) }),
            json!({
                "kind": "rendezvous",
                "uav": u.uav_id,
                "target": u.target_id,
                "attack_heading_compass_deg": compass_deg(u.rendezvous.heading_rad),
                "arrival_s": u.arrival_s,
                "altitude_m": cx.altitude_m(&u.uav_id),
            }),
        ));
    }
    for t in &cx.report.scenario.scenario.targets {
        features.push(feature(
            json!({ "type": "Point", "coordinates": lon_lat(t.position_m[0], t.position_m[1]) }),
            json!({
                "kind": "target",
                "target_id": t.target_id,
                "attack_radius_m": t.attack_radius_m,
            }),
        ));
    }
    super::pretty(&json!({
        "type": "FeatureCollection",
        "name": cx.report.scenario.scenario.name,
        "heading_convention": HEADING_CONVENTION,
        "altitude_convention": "altitude_m properties are metres above each UAV's home (its start)",
        "features": features,
    }))
}
