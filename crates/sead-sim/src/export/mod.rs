//! Mission files for ground stations and maps, from a report whose scenario has a geodetic
//! `origin` (`sead export`, and `sead plan` for such a scenario).
//!
//! - [`ExportFormat::Plan`]: a QGroundControl `.plan` per UAV ([`plan`](self#plan-files)).
//! - [`ExportFormat::Wpl`]: a `QGC WPL 110` waypoint file per UAV (`<uav>.waypoints`).
//! - [`ExportFormat::GeoJson`]: `mission.geojson`, RFC 7946.
//! - [`ExportFormat::Kml`]: `mission.kml`, KML 2.2.
//!
//! The local frame is east-north metres on the plane tangent to WGS-84 at the origin
//! ([`geodesy`]). Inside sead headings are radians counter-clockwise from east; every export
//! states its headings in compass degrees, clockwise from north ([`HEADING_CONVENTION`]).
//! Altitudes are each UAV's cruise altitude above its home (its start position).
//!
//! # Plan files
//! The waypoints of `.plan` and `.waypoints` files sample the flown Dubins path so that no
//! chord is farther than [`mission::MAX_CHORD_ERROR_M`] from it, half the waypoints'
//! acceptance radius [`mission::ACCEPTANCE_RADIUS_M`]; circling loops are
//! `NAV_LOITER_TURNS`, speed changes `DO_CHANGE_SPEED`, the rendezvous point comes last;
//! threats are geofence exclusion zones.

pub mod geodesy;
mod geojson;
mod kml;
pub mod mission;
mod plan;
pub mod shapes;
mod wpl;

use std::f64::consts::FRAC_PI_2;

use sead_geom::ThreatSpec;
use serde::Serialize;

pub use geojson::PATH_CHORD_ERROR_M;
pub use kml::{escape as xml_escape, uav_colour};
pub use plan::{FIRMWARE_PX4, VEHICLE_FIXED_WING};

use crate::ValidationErrors;
use crate::outputs::OutputFile;
use crate::report::{Report, UavReport};
use crate::scenario::ValidScenario;
use geodesy::LocalFrame;
use shapes::Outline;

/// How the exports give headings.
pub const HEADING_CONVENTION: &str = "compass degrees, clockwise from north (0 north, 90 east)";

/// One export format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ExportFormat {
    /// QGroundControl `.plan`, one per UAV.
    Plan,
    /// `QGC WPL 110` (`.waypoints`), one per UAV.
    Wpl,
    /// GeoJSON, `mission.geojson`.
    GeoJson,
    /// KML, `mission.kml`.
    Kml,
}

impl ExportFormat {
    /// Every format, in the order above.
    pub const ALL: [ExportFormat; 4] = [
        ExportFormat::Plan,
        ExportFormat::Wpl,
        ExportFormat::GeoJson,
        ExportFormat::Kml,
    ];
}

/// Why a report cannot be exported.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExportError {
    /// The report's scenario gives no geodetic origin, so nothing can be placed on Earth.
    #[error(
        "the report's scenario has no `origin` (latitude, longitude of the local point (0, 0)); add one to the scenario and plan again"
    )]
    NoOrigin,
    /// The report's scenario does not validate (a report edited by hand, or from another
    /// version).
    #[error("the scenario in the report is invalid: {0}")]
    Invalid(#[from] ValidationErrors),
}

/// What every writer needs: the report, its checked scenario, the frame and the threat
/// outlines.
pub(crate) struct Context<'r> {
    report: &'r Report,
    scenario: ValidScenario,
    frame: LocalFrame,
    outlines: Vec<Outline>,
}

impl<'r> Context<'r> {
    fn new(report: &'r Report) -> Result<Self, ExportError> {
        let origin = report
            .scenario
            .scenario
            .origin
            .as_ref()
            .ok_or(ExportError::NoOrigin)?;
        let scenario = report.scenario.scenario.validate()?;
        let outlines = scenario
            .threats()
            .iter()
            .map(shapes::threat_outline)
            .collect();
        Ok(Self {
            report,
            frame: LocalFrame::new(origin),
            scenario,
            outlines,
        })
    }

    fn threat_specs(&self) -> &[ThreatSpec] {
        self.scenario.threat_specs()
    }

    fn uav(&self, uav_id: &str) -> Option<&'r UavReport> {
        self.report.uavs.iter().find(|u| u.uav_id == uav_id)
    }

    fn altitude_m(&self, uav_id: &str) -> f64 {
        let s = &self.report.scenario.scenario;
        s.uavs
            .iter()
            .find(|u| u.uav_id == uav_id)
            .map_or(crate::scenario::DEFAULT_ALTITUDE_M, |u| s.altitude_m(u))
    }
}

/// The export files of `report` in `formats` (duplicates ignored), named as
/// [`ExportFormat`] says, in the order of [`ExportFormat::ALL`] then scenario order.
///
/// # Errors
/// [`ExportError::NoOrigin`] when the scenario has no origin, [`ExportError::Invalid`] when
/// it does not validate.
pub fn export_files(
    report: &Report,
    formats: &[ExportFormat],
) -> Result<Vec<OutputFile>, ExportError> {
    let cx = Context::new(report)?;
    let missions: Vec<_> = report
        .uavs
        .iter()
        .map(|u| mission::uav_mission(report, u))
        .collect();
    let mut files = Vec::new();
    for format in ExportFormat::ALL {
        if !formats.contains(&format) {
            continue;
        }
        match format {
            ExportFormat::Plan => files.extend(missions.iter().map(|m| OutputFile {
                name: format!("{}.plan", file_stem(&m.uav_id)),
                contents: plan::plan_json(&cx, m),
            })),
            ExportFormat::Wpl => files.extend(missions.iter().map(|m| OutputFile {
                name: format!("{}.waypoints", file_stem(&m.uav_id)),
                contents: wpl::wpl_text(&cx, m),
            })),
            ExportFormat::GeoJson => files.push(OutputFile {
                name: "mission.geojson".to_owned(),
                contents: geojson::geojson_text(&cx),
            }),
            ExportFormat::Kml => files.push(OutputFile {
                name: "mission.kml".to_owned(),
                contents: kml::kml_text(&cx),
            }),
        }
    }
    Ok(files)
}

/// A UAV id as a file name: ASCII letters, digits, `-` and `_` kept, anything else `_`.
pub fn file_stem(uav_id: &str) -> String {
    uav_id
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// A heading in radians counter-clockwise from east as compass degrees (clockwise from
/// north) in `[0, 360)`.
pub fn compass_deg(heading_rad: f64) -> f64 {
    let deg = (FRAC_PI_2 - heading_rad).to_degrees().rem_euclid(360.0);
    // rem_euclid can round up to exactly 360 for a tiny negative angle.
    if deg >= 360.0 { 0.0 } else { deg }
}

fn pretty<T: Serialize>(value: &T) -> String {
    // A serde_json Value always serialises (non-finite numbers become null).
    let mut text = serde_json::to_string_pretty(value).unwrap_or_default();
    text.push('\n');
    text
}
