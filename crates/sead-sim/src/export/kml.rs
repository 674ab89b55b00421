//! KML 2.2 (Google Earth and similar viewers): the content of the GeoJSON export with
//! styles: one line colour per UAV, threats translucent red.
//!
//! Folders `Threats` (Polygons, rings counter-clockwise and closed, on the ground), `Paths`
//! (LineStrings at each UAV's altitude relative to the ground), `Starts`, `Rendezvous
//! points` and `Targets` (Points). Coordinates are `longitude,latitude,altitude`. Every text
//! is XML-escaped ([`escape`]); elements follow the order of the OGC KML 2.2 schema (which
//! validating readers such as fastkml check).

use std::fmt::Write as _;

use super::geojson::{PATH_CHORD_ERROR_M, maneuver_name};
use super::shapes::path_polyline;
use super::{Context, HEADING_CONVENTION, compass_deg};

/// Threat fill: red at about 35 % opacity (KML colours are `aabbggrr`).
const THREAT_FILL: &str = "590000ff";
/// Threat outline: opaque dark red.
const THREAT_LINE: &str = "ff0000b0";
/// UAV colours (`rrggbb`), none of them red; after these, hues spaced by the golden angle.
const UAV_PALETTE: [&str; 9] = [
    "1f77b4", "ff7f0e", "2ca02c", "9467bd", "8c564b", "e377c2", "17becf", "bcbd22", "7f7f7f",
];

/// `text` with the five XML special characters escaped, for element text and attributes:
/// the SVG writers' escaping, which KML needs too.
pub use crate::chart::text::escape_attr as escape;

/// The colour of the `index`-th UAV, `rrggbb`.
pub fn uav_colour(index: usize) -> String {
    if let Some(c) = UAV_PALETTE.get(index) {
        return (*c).to_owned();
    }
    // Golden-angle hues from cyan on, saturation 0.65, value 0.85.
    let hue = (0.5 + 0.618_033_988_75 * index as f64).fract() * 6.0;
    let (s, v) = (0.65, 0.85);
    let f = hue.fract();
    let (p, q, t) = (v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f)));
    let (r, g, b) = match hue as u8 {
        0 => (v, t, p),
        1 => (q, v, p),
        2 => (p, v, t),
        3 => (p, q, v),
        4 => (t, p, v),
        _ => (v, p, q),
    };
    let byte = |x: f64| (x * 255.0).round().clamp(0.0, 255.0) as u8;
    format!("{:02x}{:02x}{:02x}", byte(r), byte(g), byte(b))
}

/// `rrggbb` as an opaque KML `aabbggrr`.
fn kml_colour(rrggbb: &str) -> String {
    let (r, rest) = rrggbb.split_at(2);
    let (g, b) = rest.split_at(2);
    format!("ff{b}{g}{r}")
}

fn placemark(out: &mut String, name: &str, description: &str, style: &str, geometry: &str) {
    let _ = writeln!(
        out,
        "<Placemark><name>{}</name><description>{}</description><styleUrl>#{}</styleUrl>{geometry}</Placemark>",
        escape(name),
        escape(description),
        escape(style)
    );
}

fn point(lon_lat: (f64, f64)) -> String {
    format!(
        "<Point><coordinates>{:.9},{:.9},0</coordinates></Point>",
        lon_lat.0, lon_lat.1
    )
}

/// The mission as a KML document.
pub(super) fn kml_text(cx: &Context<'_>) -> String {
    let scenario = &cx.report.scenario.scenario;
    let mut out = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n",
    );
    let _ = writeln!(
        out,
        "<name>{}</name>\n<description>{}</description>",
        escape(&scenario.name),
        escape(&format!(
            "sead mission export. Headings: {HEADING_CONVENTION}. Path altitudes: metres above each UAV's home."
        ))
    );
    push_styles(&mut out, cx.report.uavs.len());
    out.push_str("<Folder><name>Threats</name>\n");
    push_threats(&mut out, cx);
    out.push_str("</Folder>\n<Folder><name>Paths</name>\n");
    push_paths(&mut out, cx);
    out.push_str("</Folder>\n");
    push_points(&mut out, cx);
    out.push_str("</Document>\n</kml>\n");
    out
}

/// The longitude and latitude of the local point `(x, y)`.
fn lon_lat(cx: &Context<'_>, x: f64, y: f64) -> (f64, f64) {
    let g = cx.frame.to_geodetic(x, y);
    (g.lon_deg, g.lat_deg)
}

fn push_styles(out: &mut String, uavs: usize) {
    let _ = writeln!(
        out,
        "<Style id=\"threat\"><LineStyle><color>{THREAT_LINE}</color><width>1.5</width></LineStyle><PolyStyle><color>{THREAT_FILL}</color></PolyStyle></Style>"
    );
    let _ = writeln!(
        out,
        "<Style id=\"target\"><IconStyle><color>ff000000</color></IconStyle></Style>"
    );
    for i in 0..uavs {
        let c = kml_colour(&uav_colour(i));
        let _ = writeln!(
            out,
            "<Style id=\"uav-{i}\"><IconStyle><color>{c}</color></IconStyle><LineStyle><color>{c}</color><width>3</width></LineStyle></Style>"
        );
    }
}

fn push_threats(out: &mut String, cx: &Context<'_>) {
    for (i, (spec, outline)) in cx.threat_specs().iter().zip(&cx.outlines).enumerate() {
        let mut ring = String::new();
        for v in outline.vertices.iter().chain(outline.vertices.first()) {
            let (lon, lat) = lon_lat(cx, v.x, v.y);
            let _ = write!(ring, "{lon:.9},{lat:.9},0 ");
        }
        let geometry = format!(
            "<Polygon><outerBoundaryIs><LinearRing><coordinates>{}</coordinates></LinearRing></outerBoundaryIs></Polygon>",
            ring.trim_end()
        );
        let description = format!(
            "{}; outline within {} m of the true shape",
            spec.kind_name(),
            outline.chord_error_m
        );
        placemark(
            out,
            &format!("Threat {}", i + 1),
            &description,
            "threat",
            &geometry,
        );
    }
}

fn push_paths(out: &mut String, cx: &Context<'_>) {
    for (i, u) in cx.report.uavs.iter().enumerate() {
        let altitude_m = cx.altitude_m(&u.uav_id);
        let prims: Vec<_> = u.path.iter().map(|p| p.primitive()).collect();
        let mut coordinates = String::new();
        for p in path_polyline(&prims, PATH_CHORD_ERROR_M) {
            let (lon, lat) = lon_lat(cx, p.x, p.y);
            let _ = write!(coordinates, "{lon:.9},{lat:.9},{altitude_m} ");
        }
        let geometry = format!(
            "<LineString><altitudeMode>relativeToGround</altitudeMode><coordinates>{}</coordinates></LineString>",
            coordinates.trim_end()
        );
        let description = format!(
            "UAV {} to {}: {}, {:.2} m/s, arrives at {:.3} s, {:.0} m, altitude {altitude_m} m above home; line within {PATH_CHORD_ERROR_M} m of the path",
            u.uav_id,
            u.target_id,
            maneuver_name(&u.maneuver),
            u.speed_profile.first().map_or(0.0, |s| s.speed_mps),
            u.arrival_s,
            u.dpl_after_m,
        );
        placemark(out, &u.uav_id, &description, &format!("uav-{i}"), &geometry);
    }
}

/// The folders of points: starts, rendezvous points, targets.
fn push_points(out: &mut String, cx: &Context<'_>) {
    out.push_str("<Folder><name>Starts</name>\n");
    for (i, u) in cx.report.uavs.iter().enumerate() {
        let description = format!(
            "start of {}, heading {:.1} deg (compass)",
            u.uav_id,
            compass_deg(u.start.heading_rad)
        );
        let geometry = point(lon_lat(cx, u.start.x_m, u.start.y_m));
        let name = format!("{} start", u.uav_id);
        placemark(out, &name, &description, &format!("uav-{i}"), &geometry);
    }
    out.push_str("</Folder>\n<Folder><name>Rendezvous points</name>\n");
    for (i, u) in cx.report.uavs.iter().enumerate() {
        let description = format!(
            "rendezvous of {} at {}, attack heading {:.1} deg (compass), arrival {:.3} s",
            u.uav_id,
            u.target_id,
            compass_deg(u.rendezvous.heading_rad),
            u.arrival_s
        );
        let geometry = point(lon_lat(cx, u.rendezvous.x_m, u.rendezvous.y_m));
        let name = format!("{} rendezvous", u.uav_id);
        placemark(out, &name, &description, &format!("uav-{i}"), &geometry);
    }
    out.push_str("</Folder>\n<Folder><name>Targets</name>\n");
    for t in &cx.report.scenario.scenario.targets {
        let description = format!("attack radius {} m", t.attack_radius_m);
        let geometry = point(lon_lat(cx, t.position_m[0], t.position_m[1]));
        placemark(out, &t.target_id, &description, "target", &geometry);
    }
    out.push_str("</Folder>\n");
}
