//! The scenario file format: serde types for one SEAD mission written in RON.
//!
//! A [`Scenario`] is what the file says, unchecked. [`Scenario::validate`] turns it into a
//! [`ValidScenario`] (runtime threats, radians, turn radii, goal poses) or reports every
//! problem found, each with its field path and, for parsed files, its line and column.
//!
//! Units follow the file's field names: metres (`_m`), metres per second (`_mps`), radians
//! per second (`_radps`), seconds (`_s`), degrees (`_deg`) or radians (`_rad`). Inside the
//! crate everything is metres, seconds and radians, headings counter-clockwise from +x.
//!
//! Paper Sec. 2 (task model) and Sec. 6.2 (the SEAD scenario). The format is documented
//! field by field in `docs/scenario.md`.

mod spans;
mod validate;

use std::path::Path;
use std::sync::Arc;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub use sead_geom::ThreatSpec;
/// Which planner plans each UAV's waypoints: the scenario's `planner.method`.
pub use sead_ppg::PlannerKind;
/// When the UAVs must arrive: the file's `arrival` field, read straight into the
/// rendezvous crate's type (`Simultaneous`, or `Offsets(offsets_s: {"U2": 30.0})`).
pub use sead_rendezvous::ArrivalMode;
pub use spans::{Location, SpanIndex};
pub use validate::limits;
pub use validate::{ValidArea, ValidScenario, ValidTarget, ValidUav};

use crate::error::{Problem, ScenarioError};

/// The paper's Sec. 6.2 SEAD scenario (a reconstruction), embedded in the binary.
///
/// `sead plan` with no file plans this scenario.
pub const PAPER_SEAD_RON: &str = include_str!("../../scenarios/paper-sead.ron");

/// The origin name used in messages for [`PAPER_SEAD_RON`].
pub const PAPER_SEAD_NAME: &str = "<embedded>/paper-sead.ron";

/// The paper's Sec. 6.1 single-UAV planning problem (a reconstruction), embedded.
pub const PAPER_TABLE3_RON: &str = include_str!("../../scenarios/paper-table3.ron");

/// The origin name used in messages for [`PAPER_TABLE3_RON`].
pub const PAPER_TABLE3_NAME: &str = "<embedded>/paper-table3.ron";

/// The separation of a scenario that gives none, metres: about four wingspans of a
/// tactical UAV plus the position error of a GNSS autopilot, well under a turn radius.
pub const DEFAULT_SEPARATION_M: f64 = 100.0;

/// The safety radius of a UAV when neither it nor the scenario gives one, metres: none,
/// as in the paper (its threat regions already are the danger zones); the smallest
/// clearance of every flight is reported so that a path skimming a threat is visible.
pub const DEFAULT_SAFETY_RADIUS_M: f64 = 0.0;

/// One SEAD mission as written in a scenario file (paper Sec. 2.1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// A short name, used in reports.
    pub name: String,
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The mission area: every start, rendezvous point and target lies inside it.
    pub area: Area,
    /// Geodetic origin of the local frame (the point `(0, 0)`), used only by exports.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub origin: Option<GeoOrigin>,
    /// Cruise altitude of every UAV that gives none, metres above its home (take-off)
    /// position; used only by exports. Default [`DEFAULT_ALTITUDE_M`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub default_altitude_m: Option<f64>,
    /// The UAVs (paper Sec. 2.4).
    pub uavs: Vec<UavSpec>,
    /// The targets with their rendezvous points (paper Sec. 2.2, Table 7).
    pub targets: Vec<TargetSpec>,
    /// The threat regions (paper Sec. 2.3, Table 1).
    #[serde(default)]
    pub threats: Vec<ThreatSpec>,
    /// Path planner settings; every field has a default.
    #[serde(default)]
    pub planner: PlannerSettings,
    /// When the UAVs must arrive; simultaneous by default (the paper).
    #[serde(default)]
    pub arrival: ArrivalMode,
    /// Keep the earliest common arrival (the ETA of Eq. 19) even when two UAVs cannot be
    /// separated there (default `false`: the planner may then delay the common arrival, by
    /// at most half the ETA, and says so; a `TimeOnTarget` arrival is never delayed).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub earliest_arrival: bool,
    /// The distance every pair of UAVs keeps while both fly, metres (>= 0; default
    /// [`DEFAULT_SEPARATION_M`], 100 m). Verification measures every pair's closest approach
    /// with a certified bound; the planner changes speed profiles to keep it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub separation_m: Option<f64>,
    /// Separations for pairs of altitude layers: a pair of UAVs whose altitudes
    /// ([`Scenario::altitude_m`]) are a rule's `altitudes_m` (either order) keeps that rule's
    /// `separation_m` instead of the scenario's (default: none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub separation_layers: Vec<SeparationLayer>,
    /// The safety radius of every UAV that does not give its own `safety_radius_m`, metres
    /// (>= 0; default [`DEFAULT_SAFETY_RADIUS_M`], 0 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub safety_radius_m: Option<f64>,
    /// Where this scenario was read from (not part of the file).
    #[serde(skip)]
    #[schemars(skip)]
    pub source: SourceInfo,
}

/// Where a parsed scenario came from: its name and a span index of its text, used to
/// attach lines and columns to validation problems.
#[derive(Clone, Debug, Default)]
pub struct SourceInfo {
    /// File name or other origin shown in messages (`<memory>` when built in code).
    pub origin_name: Option<String>,
    /// The source text and the location of every value in it, when parsed from text.
    pub spans: Option<Arc<SpanIndex>>,
}

impl PartialEq for SourceInfo {
    /// Source information never makes two scenarios different.
    fn eq(&self, _other: &Self) -> bool {
        true
    }
}

/// The rectangular mission area, metres in the local frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Area {
    /// Lower-left corner `(x, y)`, metres.
    pub min_m: [f64; 2],
    /// Upper-right corner `(x, y)`, metres; strictly greater than `min_m` in both axes.
    pub max_m: [f64; 2],
}

/// The geodetic position of the local frame's origin (WGS-84).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GeoOrigin {
    /// Latitude, degrees north, in [-90, 90].
    pub lat_deg: f64,
    /// Longitude, degrees east, in [-180, 180].
    pub lon_deg: f64,
    /// Altitude above the ellipsoid, metres.
    #[serde(default)]
    pub alt_m: f64,
}

/// One UAV: its start pose and manoeuvrability (paper Sec. 2.4, Eqs. (1)-(2)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct UavSpec {
    /// Unique UAV name, e.g. `"U1"`.
    pub uav_id: String,
    /// Start position and heading.
    pub start: StartSpec,
    /// Speed range `(v_min, v_max)`, metres per second, `0 < v_min <= v_max`.
    pub speed_range_mps: [f64; 2],
    /// Maximum turn rate omega, radians per second (> 0); the turn radius at speed `v` is
    /// `v / omega` (paper Eq. (2)).
    pub turn_rate_radps: f64,
    /// Extra clearance kept from every threat, metres (>= 0; default the scenario's
    /// `safety_radius_m`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub safety_radius_m: Option<f64>,
    /// Cruise altitude, metres above home (> 0); used only by exports. Default: the
    /// scenario's `default_altitude_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude_m: Option<f64>,
}

/// The separation of the UAV pairs of two altitude layers (the same layer twice for the
/// pairs within one layer).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SeparationLayer {
    /// The two layers' altitudes, metres above home, as the UAVs give them (`altitude_m`,
    /// or `default_altitude_m`); each must be some UAV's altitude.
    pub altitudes_m: [f64; 2],
    /// The distance (horizontal, in the plane) a UAV of one layer keeps from a UAV of the
    /// other while both fly, metres (>= 0).
    pub separation_m: f64,
}

/// The cruise altitude of a UAV that gives none when the scenario gives no
/// `default_altitude_m` either, metres above home.
pub const DEFAULT_ALTITUDE_M: f64 = 100.0;

impl Scenario {
    /// The cruise altitude of `uav`, metres above home: its own, else the scenario's
    /// default, else [`DEFAULT_ALTITUDE_M`].
    pub fn altitude_m(&self, uav: &UavSpec) -> f64 {
        uav.altitude_m
            .or(self.default_altitude_m)
            .unwrap_or(DEFAULT_ALTITUDE_M)
    }
}

/// A start pose. Give the heading exactly once: in degrees or in radians counter-clockwise
/// from +x (east), or in compass degrees (clockwise from north).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StartSpec {
    /// Start position `(x, y)`, metres.
    pub position_m: [f64; 2],
    /// Start heading, degrees counter-clockwise from +x.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<f64>,
    /// Start heading, radians counter-clockwise from +x.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_rad: Option<f64>,
    /// Start heading, compass degrees: clockwise from north (90 is east).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_compass_deg: Option<f64>,
    /// Launch time, seconds after the mission's time 0 (>= 0; default 0): the UAV waits at
    /// its start until then, and its arrival time counts from time 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_s: Option<f64>,
}

/// A target and its rendezvous points (paper Sec. 2.2, Table 7).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TargetSpec {
    /// Unique target name, e.g. `"Tar1"`.
    pub target_id: String,
    /// Target position `(x, y)`, metres.
    pub position_m: [f64; 2],
    /// Attack radius, metres (> 0): every rendezvous point lies within it.
    pub attack_radius_m: f64,
    /// The rendezvous points, one per assigned UAV (at least one).
    pub rendezvous: Vec<RendezvousSpec>,
}

/// A rendezvous point: where one UAV must arrive, and its terminal attack heading.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RendezvousSpec {
    /// The UAV assigned to this point (must name a UAV in `uavs`).
    pub uav_id: String,
    /// Rendezvous position `(x, y)`, metres.
    pub position_m: [f64; 2],
    /// Terminal attack heading, degrees counter-clockwise from +x (Table 7's "terminal angle").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attack_heading_deg: Option<f64>,
    /// Terminal attack heading, radians counter-clockwise from +x.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attack_heading_rad: Option<f64>,
    /// Terminal attack heading, compass degrees: clockwise from north.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attack_heading_compass_deg: Option<f64>,
}

/// Path planner settings. The swarm defaults follow the paper's Sec. 6.1 experiment
/// (population 200, 100 iterations); the RRT family's defaults are ones that succeed on
/// fields of the paper's size ([`RrtSettings`]).
///
/// Stop rule: `iterations` (or `rrt.iterations`), `evaluations` and `deadline_s`, the first
/// reached wins. Only `deadline_s` makes a plan depend on the machine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerSettings {
    /// The planner (default `IbatsPpg`).
    pub method: PlannerKind,
    /// Number of intermediate waypoints L of a swarm individual (default 5, >= 1).
    pub waypoints: u32,
    /// Swarm population N_P (default 200, paper Sec. 6.1; >= 2).
    pub population: u32,
    /// Swarm iterations (default 100, paper Sec. 6.1; >= 1).
    pub iterations: u32,
    /// Master seed of every random stream (default 1). Same seed, same result.
    pub seed: u64,
    /// Cost evaluations of one swarm run, or exact edge checks of one RRT search, at most
    /// per UAV (default none; >= 1).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evaluations: Option<u64>,
    /// Planning deadline, seconds of wall time from the start of the planning stage
    /// (default none; finite, >= 0): every planner stops there and returns its best so far,
    /// and the report marks the UAVs it cut short. The one setting that makes a plan depend
    /// on the machine's speed and load.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub deadline_s: Option<f64>,
    /// RRT-family settings (used by `Rrt`, `Berrt`, `SasRrt`, `RrtStar`).
    pub rrt: RrtSettings,
}

impl Default for PlannerSettings {
    fn default() -> Self {
        Self {
            method: PlannerKind::default(),
            waypoints: 5,
            population: 200,
            iterations: 100,
            seed: 1,
            evaluations: None,
            deadline_s: None,
            rrt: RrtSettings::default(),
        }
    }
}

/// RRT-family settings. The defaults succeed on fields of the paper's size (40 km across,
/// threats a few km wide): 1 km steps (SAS-RRT 1-2 km), 3 000 iterations, 1 km goal
/// tolerance, RRT* rewiring up to 3 km. The paper's Sec. 6.1 values (0.15 km steps,
/// SAS-RRT 0.15-0.3 km, 500 iterations, 0.2 km tolerance; rewiring 0.45 km) cannot cross
/// such a field and fail on nearly every run; `paper-table3.ron` writes them out for the
/// reproduction of Table 3.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct RrtSettings {
    /// Extension step, metres (default 1000; SAS-RRT's minimum step).
    pub step_m: f64,
    /// SAS-RRT's maximum step, metres (default 2000, >= `step_m`).
    pub max_step_m: f64,
    /// Maximum number of iterations (default 3000).
    pub iterations: u32,
    /// Goal tolerance ("search accuracy"), metres (default 1000).
    pub goal_tolerance_m: f64,
    /// RRT*'s largest rewiring radius, metres (default 3000).
    pub rewire_radius_m: f64,
}

impl Default for RrtSettings {
    fn default() -> Self {
        Self {
            step_m: 1_000.0,
            max_step_m: 2_000.0,
            iterations: 3_000,
            goal_tolerance_m: 1_000.0,
            rewire_radius_m: 3_000.0,
        }
    }
}

/// The largest scenario text read, bytes (8 MiB: several times the largest file the limits
/// allow, [`limits`]); a longer text is rejected before it is parsed, so that neither the
/// parser nor the span index can take much memory.
pub const MAX_SCENARIO_BYTES: usize = 8 << 20;

/// The problem of a text longer than [`MAX_SCENARIO_BYTES`], if it is.
fn check_size(text_len: usize, origin_name: &str) -> Result<(), ScenarioError> {
    if text_len <= MAX_SCENARIO_BYTES {
        return Ok(());
    }
    Err(ScenarioError::Parse(Box::new(Problem::parse(
        origin_name,
        String::new(),
        Location {
            line: 1,
            col: 1,
            offset: 0,
            len: 0,
        },
        format!(
            "the scenario is {text_len} bytes long, more than the {MAX_SCENARIO_BYTES} bytes (8 MiB) allowed"
        ),
    ))))
}

/// The RON options every scenario is read with: `implicit_some` (write `origin: (..)`,
/// not `origin: Some((..))`).
pub fn ron_options() -> ron::Options {
    ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
}

/// Parses scenario text. `origin_name` names the text in messages (a file name).
///
/// Syntax, unknown or missing fields and wrong types are reported here with the field path
/// and the line and column; call [`Scenario::validate`] for the semantic checks.
///
/// # Errors
/// [`ScenarioError::Parse`] for the first syntax or type error, or a text longer than
/// [`MAX_SCENARIO_BYTES`].
pub fn parse_str(text: &str, origin_name: &str) -> Result<Scenario, ScenarioError> {
    check_size(text.len(), origin_name)?;
    let spans = Arc::new(SpanIndex::new(text));
    let options = ron_options();
    let mut de = ron::Deserializer::from_str_with_options(text, &options)
        .map_err(|e| parse_error(e, String::new(), origin_name, &spans))?;
    let scenario: Result<Scenario, _> = serde_path_to_error::deserialize(&mut de);
    let mut scenario = match scenario {
        Ok(s) => s,
        Err(e) => {
            let field_path = path_string(e.path());
            let spanned = de.span_error(e.into_inner());
            return Err(parse_error(spanned, field_path, origin_name, &spans));
        }
    };
    de.end()
        .map_err(|e| parse_error(de.span_error(e), String::new(), origin_name, &spans))?;
    scenario.source = SourceInfo {
        origin_name: Some(origin_name.to_owned()),
        spans: Some(spans),
    };
    Ok(scenario)
}

/// Parses scenario text written in JSON (the format of `sead schema`), with the same field
/// paths and line/column positions as [`parse_str`].
///
/// # Errors
/// [`ScenarioError::Parse`] for the first syntax or type error.
pub fn parse_json_str(text: &str, origin_name: &str) -> Result<Scenario, ScenarioError> {
    check_size(text.len(), origin_name)?;
    let spans = Arc::new(SpanIndex::new(text));
    let json_error = |e: serde_json::Error, field_path: String| {
        let at = (e.line(), e.column());
        let location = spans.location_at(at, at);
        // serde_json appends " at line L column C"; the location says it already.
        let message = e.to_string();
        let message = message
            .rsplit_once(" at line ")
            .map_or(message.as_str(), |(m, _)| m)
            .to_owned();
        ScenarioError::Parse(Box::new(Problem::parse(
            origin_name,
            field_path,
            location,
            message,
        )))
    };
    let mut de = serde_json::Deserializer::from_str(text);
    let mut scenario: Scenario = match serde_path_to_error::deserialize(&mut de) {
        Ok(s) => s,
        Err(e) => {
            let field_path = path_string(e.path());
            return Err(json_error(e.into_inner(), field_path));
        }
    };
    de.end().map_err(|e| json_error(e, String::new()))?;
    scenario.source = SourceInfo {
        origin_name: Some(origin_name.to_owned()),
        spans: Some(spans.clone()),
    };
    Ok(scenario)
}

/// Parses scenario text by the name it goes by: JSON for a name ending in `.json` (any
/// case), RON otherwise.
///
/// # Errors
/// As [`parse_str`] or [`parse_json_str`].
pub fn parse_named(text: &str, origin_name: &str) -> Result<Scenario, ScenarioError> {
    if origin_name.to_ascii_lowercase().ends_with(".json") {
        parse_json_str(text, origin_name)
    } else {
        parse_str(text, origin_name)
    }
}

/// Reads and parses the scenario file at `path`.
///
/// # Errors
/// [`ScenarioError::Io`] when the file cannot be read, [`ScenarioError::Parse`] as in
/// [`parse_named`] (JSON for a `.json` file, RON otherwise).
pub fn load_file(path: impl AsRef<Path>) -> Result<Scenario, ScenarioError> {
    let path = path.as_ref();
    let io_error = |source| ScenarioError::Io {
        path: path.to_path_buf(),
        source,
    };
    // A huge file is rejected by its size, before it is read.
    let len = std::fs::metadata(path).map_err(io_error)?.len();
    check_size(
        usize::try_from(len).unwrap_or(usize::MAX),
        &path.display().to_string(),
    )?;
    let text = std::fs::read_to_string(path).map_err(io_error)?;
    parse_named(&text, &path.display().to_string())
}

/// The embedded paper SEAD scenario, parsed (not validated).
///
/// # Errors
/// None in practice: the embedded file is checked by the crate's tests.
pub fn paper_sead() -> Result<Scenario, ScenarioError> {
    parse_str(PAPER_SEAD_RON, PAPER_SEAD_NAME)
}

/// The embedded paper Sec. 6.1 scenario, parsed (not validated).
///
/// # Errors
/// None in practice: the embedded file is checked by the crate's tests.
pub fn paper_table3() -> Result<Scenario, ScenarioError> {
    parse_str(PAPER_TABLE3_RON, PAPER_TABLE3_NAME)
}

/// The JSON schema of the scenario format, pretty-printed.
pub fn json_schema() -> String {
    let schema = schemars::schema_for!(Scenario);
    // Serialising a schema (a JSON value) cannot fail.
    serde_json::to_string_pretty(&schema).unwrap_or_default()
}

/// A serde_path_to_error path written the way this crate names fields:
/// `uavs[2].speed_range_mps` (enum variant names are left out).
fn path_string(path: &serde_path_to_error::Path) -> String {
    let mut out = String::new();
    for seg in path {
        match seg {
            serde_path_to_error::Segment::Seq { index } => {
                out.push_str(&format!("[{index}]"));
            }
            serde_path_to_error::Segment::Map { key } => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(key);
            }
            serde_path_to_error::Segment::Enum { .. } | serde_path_to_error::Segment::Unknown => {}
        }
    }
    out
}

fn parse_error(
    e: ron::error::SpannedError,
    field_path: String,
    origin_name: &str,
    spans: &SpanIndex,
) -> ScenarioError {
    let location = spans.location_at(
        (e.span.start.line, e.span.start.col),
        (e.span.end.line, e.span.end.col),
    );
    ScenarioError::Parse(Box::new(Problem::parse(
        origin_name,
        field_path,
        location,
        e.code.to_string(),
    )))
}
