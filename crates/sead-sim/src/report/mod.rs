//! The mission report: everything `sead plan` computed, in a versioned JSON format.
//!
//! A [`Report`] holds the scenario as it was read (and its SHA-256), the settings and seed
//! used, per UAV the waypoints, the flown path as primitives with their start times, the
//! maneuver, the speed profile, the path length (DPL) before and after the rendezvous, the
//! arrival time and error, the smallest threat clearance and where it occurs, the
//! verification and its status; the UAVs that failed with their causes; then the certified
//! closest approach of every pair of UAVs, the separation conflicts and what resolved them,
//! and the planning statistics. `sead schema --report` prints its JSON schema ([`json_schema`]).
//!
//! The file is deterministic: the same scenario and seed give the same bytes on any number
//! of threads. Fields are written in the order of the structs below, numbers in serde_json's
//! shortest round-trip form, and nothing measured by a clock is included (wall-clock times
//! go to `timings.json`, [`Timings`]).
//!
//! Units are in the field names: metres (`_m`), seconds (`_s`), metres per second (`_mps`),
//! radians (`_rad`) counter-clockwise from +x, radians per second (`_radps`).

mod build;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

pub use build::{ReportInput, report_from_plan};

use crate::scenario::{PlannerSettings, Scenario};

/// The version of the report format written by this crate. It changes when a field is
/// removed or changes meaning; readers reject other versions.
pub const FORMAT_VERSION: u32 = 2;

/// The report of one planned mission (`report.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Report {
    /// The version of this format, [`FORMAT_VERSION`].
    pub format_version: u32,
    /// The program that wrote the report.
    pub generator: Generator,
    /// The scenario planned, as read.
    pub scenario: ScenarioEcho,
    /// The settings used (the scenario's planner settings after command-line overrides).
    pub settings: RunSettings,
    /// The mission's outcome.
    pub outcome: Outcome,
    /// One entry per planned UAV, in scenario order.
    pub uavs: Vec<UavReport>,
    /// The UAVs that could not be planned, in scenario order, each with its cause.
    pub failed_uavs: Vec<FailedUavReport>,
    /// The certified closest approach of every pair of planned UAVs while both fly, in
    /// scenario order of the pairs (U1-U2, U1-U3, ..., U2-U3, ...).
    pub closest_approaches: Vec<ClosestApproach>,
    /// Every pair found closer than the separation, and what was done about it (in the
    /// order handled; unresolved pairs last).
    pub conflicts: Vec<ConflictReport>,
    /// Totals of the planning statistics over the UAVs.
    pub statistics: PlanningStatistics,
}

/// The program that wrote a report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Generator {
    /// The program (`sead`).
    pub name: String,
    /// Its version (the sead-sim crate's).
    pub version: String,
}

impl Generator {
    /// This crate, as the writer of a report.
    pub fn this_crate() -> Self {
        Self {
            name: "sead".to_owned(),
            version: env!("CARGO_PKG_VERSION").to_owned(),
        }
    }
}

/// The scenario as read, and how to recognise it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ScenarioEcho {
    /// The file name the scenario was read from (no directory), or `<embedded>/...`.
    pub source: String,
    /// SHA-256, lowercase hex, of the scenario's canonical text: the compact JSON of
    /// `scenario` (fields in format order, no spaces), as [`scenario_sha256`] computes it.
    pub sha256: String,
    /// The scenario, field by field as in a scenario file (before command-line overrides).
    pub scenario: Scenario,
}

/// SHA-256 (lowercase hex) of the canonical text of `scenario`: its compact JSON.
pub fn scenario_sha256(scenario: &Scenario) -> String {
    let canonical = serde_json::to_string(scenario).unwrap_or_default();
    let digest = Sha256::digest(canonical.as_bytes());
    let mut hex = String::with_capacity(64);
    for byte in digest {
        hex.push_str(&format!("{byte:02x}"));
    }
    hex
}

/// The settings a mission was planned with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct RunSettings {
    /// The planner settings used (the scenario's, after the overrides below); `seed` is the
    /// master seed of every random stream.
    pub planner: PlannerSettings,
    /// The planner's display name (e.g. `IBats-PPG`).
    pub planner_name: String,
    /// What the swarm planners' fitness measured.
    pub swarm_objective: SwarmObjective,
    /// Time step of the flight simulation and of `trajectory.csv`, seconds: the requested
    /// step (`--step-s`), or the coarser one used to keep the samples within their cap
    /// (`sead_sim::trajectory::bounded_step_s`).
    pub simulation_step_s: f64,
    /// The distance every pair of flying UAVs had to keep, metres: the scenario's
    /// `separation_m` (default 100 m), or `--min-separation-m`; a pair of altitude layers of
    /// `separation_layers` keeps its own (each pair's is in `closest_approaches`).
    pub separation_m: f64,
    /// The scenario's separation for pairs of altitude layers (empty: none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub separation_layers: Vec<crate::scenario::SeparationLayer>,
    /// The command-line options that replaced a scenario value, in the order given.
    pub overrides: Vec<Override>,
}

/// What the swarm planners' fitness measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SwarmObjective {
    /// The length of the smoothed Dubins chain and its exact threat intrusion.
    DubinsChain,
    /// The waypoint polyline, as in the paper (Eq. 15).
    Polyline,
}

/// A scenario value replaced on the command line.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub struct Override {
    /// The option, e.g. `--seed`.
    pub option: String,
    /// The value given.
    pub value: String,
}

/// The mission's outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Outcome {
    /// Every UAV was planned, every verification check held, no simulated sample entered a
    /// threat, and every pair kept the separation.
    pub verified: bool,
    /// Every UAV was planned and every pair separated (`false`: the command exits with the
    /// "no feasible plan" code; `failed_uavs` and `conflicts` say why).
    pub complete: bool,
    /// No two planned UAVs came closer than `settings.separation_m` (certified).
    pub separation_held: bool,
    /// The common reference time: the ETA (simultaneous arrival, paper Eq. 19) or the
    /// sequential reference, seconds; later by `arrival_delay.delay_s` when the arrival was
    /// delayed to separate UAVs.
    pub reference_time_s: f64,
    /// Largest absolute ETA error over the UAVs, seconds.
    pub max_eta_error_s: f64,
    /// Smallest clearance of any UAV's flown path to its threats (inflated by its safety
    /// radius), metres, exact (`uavs[].min_clearance`); `null` without threats.
    pub min_clearance_m: Option<f64>,
    /// Simulated samples over every UAV.
    pub samples: usize,
    /// Simulated samples inside a threat (0 for a verified mission).
    pub samples_in_threat: usize,
    /// The common arrival was delayed past the earliest time to separate every pair;
    /// absent when the UAVs arrive at the earliest time.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arrival_delay: Option<ArrivalDelayReport>,
}

/// A common arrival delayed past the earliest time (the ETA) because some pair could not be
/// separated there; `reference_time_s` is the delayed time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ArrivalDelayReport {
    /// How much later than the earliest common time the UAVs arrive, seconds.
    pub delay_s: f64,
    /// The earliest common time, seconds.
    pub earliest_time_s: f64,
    /// The pairs that could not be separated at the earliest time, `[a, b]`.
    pub pairs: Vec<[String; 2]>,
    /// What was done, in words.
    pub action: String,
}

/// A point in the local frame, metres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PointReport {
    /// East, metres.
    pub x_m: f64,
    /// North, metres.
    pub y_m: f64,
}

/// A pose: a point and a heading.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PoseReport {
    /// East, metres.
    pub x_m: f64,
    /// North, metres.
    pub y_m: f64,
    /// Heading, radians counter-clockwise from +x (east).
    pub heading_rad: f64,
}

/// One UAV's plan, flight and checks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct UavReport {
    /// The UAV.
    pub uav_id: String,
    /// The target it attacks.
    pub target_id: String,
    /// Whether its flight passed every check (`failed` UAVs are in `failed_uavs`).
    pub status: UavStatus,
    /// Speed range and turn rate.
    pub airframe: AirframeReport,
    /// The start pose.
    pub start: PoseReport,
    /// The rendezvous point and the terminal attack heading.
    pub rendezvous: PoseReport,
    /// The planner's waypoints after pruning, start and goal included.
    pub waypoints: Vec<PointReport>,
    /// Length of the waypoint polyline, metres.
    pub polyline_length_m: f64,
    /// Dubins path length before the rendezvous (the smoothed path at `r_max`), metres.
    pub dpl_before_m: f64,
    /// Length of the path flown after the rendezvous maneuver, metres.
    pub dpl_after_m: f64,
    /// Arrival window of the path before the maneuver: `launch + [DPL / v_max, DPL / v_min]`.
    pub time_window: TimeWindowReport,
    /// What the UAV does to arrive on time.
    pub maneuver: ManeuverReport,
    /// Speed along the flight: consecutive sections covering `[launch_s, arrival_s]`.
    pub speed_profile: Vec<SpeedSection>,
    /// The flown path: segments and arcs in flight order, each with its start time.
    pub path: Vec<PathPiece>,
    /// Launch time, seconds after the mission's time 0 (the scenario's `start.time_s`): it
    /// waits at its start until then.
    #[serde(default)]
    pub launch_s: f64,
    /// Its own arrival time after the common reference time (`outcome.reference_time_s`),
    /// seconds: its arrival offset (0 for simultaneous arrival).
    #[serde(default)]
    pub arrival_after_reference_s: f64,
    /// When it must arrive, seconds after time 0 (the reference time plus its offset).
    pub target_arrival_s: f64,
    /// When it arrives, seconds.
    pub arrival_s: f64,
    /// |arrival - target arrival|, seconds (paper Fig. 23).
    pub eta_error_s: f64,
    /// The smallest clearance to a threat (inflated by the safety radius) over the
    /// simulated samples, and where; `null` without threats.
    pub min_clearance: Option<ClearanceReport>,
    /// The independent verification of the flown path.
    pub check: CheckReport,
    /// Planning statistics.
    pub statistics: UavStatistics,
}

/// A UAV's status in a report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum UavStatus {
    /// Planned, and its flight passed every check.
    Verified,
    /// Planned, but a check of its flight failed.
    NotVerified,
    /// Not planned (see its cause).
    Failed,
}

/// A UAV that could not be planned.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FailedUavReport {
    /// The UAV.
    pub uav_id: String,
    /// The target it was to attack.
    pub target_id: String,
    /// Always `failed`.
    pub status: UavStatus,
    /// Where it failed: `planning`, `smoothing` or `rendezvous`.
    pub stage: String,
    /// Why, with its causes (the message names the UAV and the numbers).
    pub cause: String,
}

/// Two UAVs found closer than the separation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ConflictReport {
    /// The first UAV (earlier in scenario order).
    pub uav_a: String,
    /// The second UAV.
    pub uav_b: String,
    /// Their certified closest distance when found, metres.
    pub distance_m: f64,
    /// How much closer than the separation, metres.
    pub shortfall_m: f64,
    /// When, seconds after take-off.
    pub time_s: f64,
    /// Where the first UAV is.
    pub a_at: PointReport,
    /// Where the second UAV is.
    pub b_at: PointReport,
    /// The separation this pair had to keep, metres (`separation_m`, or its altitude
    /// layers' value from `separation_layers`).
    #[serde(default)]
    pub separation_m: f64,
    /// The change that resolved it (a speed profile, or a holding loop with its speeds);
    /// `null` when none could.
    pub resolution: Option<SpeedChangeReport>,
}

/// A holding loop flown instead of a UAV's rendezvous maneuver to keep the separation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct HoldingLoopReport {
    /// Full circles flown.
    pub loops: u32,
    /// Arc length of the loop point on the UAV's original path, metres.
    pub at_m: f64,
    /// Loop radius, metres (at least r_max).
    pub radius_m: f64,
    /// Turning sense: counter-clockwise (left) when true.
    pub counter_clockwise: bool,
}

/// A UAV flown at two speeds (keeping its arrival time) to keep the separation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SpeedChangeReport {
    /// The UAV whose speed profile changed.
    pub uav_id: String,
    /// Arc length of its path where the speed changes, metres.
    pub split_m: f64,
    /// Speed before, m/s.
    pub first_mps: f64,
    /// Speed after, m/s.
    pub second_mps: f64,
    /// The holding loop inserted on the UAV's original path (replacing its rendezvous
    /// maneuver) when a speed change alone could not separate the pair; `null` otherwise.
    #[serde(default)]
    pub holding_loop: Option<HoldingLoopReport>,
    /// What was done, in words.
    #[serde(default)]
    pub action: String,
    /// The pair's certified closest distance afterwards, metres.
    pub after_m: f64,
}

/// Speed range and manoeuvrability of a UAV.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct AirframeReport {
    /// Slowest speed, m/s.
    pub speed_min_mps: f64,
    /// Fastest speed, m/s.
    pub speed_max_mps: f64,
    /// Maximum turn rate, rad/s.
    pub turn_rate_radps: f64,
    /// Turn radius at the slowest speed, metres.
    pub r_min_m: f64,
    /// Turn radius at the fastest speed (used for planning), metres.
    pub r_max_m: f64,
    /// Clearance kept from every threat, metres.
    pub safety_radius_m: f64,
}

/// An arrival window, seconds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct TimeWindowReport {
    /// Earliest arrival, seconds.
    pub t_min_s: f64,
    /// Latest arrival by speed control alone, seconds.
    pub t_max_s: f64,
}

/// A rendezvous maneuver (paper Sec. 5.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ManeuverReport {
    /// The original path at a constant speed (paper Eq. 20).
    SpeedControl {
        /// The speed, m/s.
        speed_mps: f64,
    },
    /// Full circles inserted on the path (paper Eqs. 21, 24, 25).
    Circling {
        /// Number of full circles.
        loops: u32,
        /// Where the circles start, arc length along the original path, metres.
        at_m: f64,
        /// Where the circles start.
        at: PointReport,
        /// Radius of the circles, metres.
        radius_m: f64,
        /// `left` (counter-clockwise) or `right` (clockwise).
        direction: TurnDirection,
        /// The speed, m/s.
        speed_mps: f64,
        /// Length added, metres.
        extra_length_m: f64,
    },
    /// A section of the path replaced by a detour through a pose B (paper Eqs. 23, 26).
    Detour {
        /// Start of the replaced section, arc length along the original path, metres.
        b1_m: f64,
        /// End of the replaced section, arc length along the original path, metres.
        b2_m: f64,
        /// The detour pose B.
        pose_b: PoseReport,
        /// Length added, metres.
        extra_length_m: f64,
        /// The speed, m/s.
        speed_mps: f64,
    },
}

/// The sense of a turn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TurnDirection {
    /// Counter-clockwise.
    Left,
    /// Clockwise.
    Right,
}

/// A constant-speed section of a flight.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SpeedSection {
    /// Start, seconds after take-off.
    pub from_s: f64,
    /// End, seconds after take-off.
    pub to_s: f64,
    /// Speed, m/s.
    pub speed_mps: f64,
}

/// One primitive of a flown path.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PathPiece {
    /// A straight segment.
    Segment {
        /// When the UAV enters it, seconds after take-off.
        start_time_s: f64,
        /// Length, metres.
        length_m: f64,
        /// First point.
        start: PointReport,
        /// Last point.
        end: PointReport,
    },
    /// A circular arc: the points `center + radius_m * (cos a, sin a)` for `a` from
    /// `start_angle_rad` to `start_angle_rad + sweep_rad`.
    Arc {
        /// When the UAV enters it, seconds after take-off.
        start_time_s: f64,
        /// Length, metres.
        length_m: f64,
        /// Centre of the circle.
        center: PointReport,
        /// Radius, metres.
        radius_m: f64,
        /// `left` (counter-clockwise, positive sweep) or `right`.
        direction: TurnDirection,
        /// Polar angle of the first point around the centre, radians from +x.
        start_angle_rad: f64,
        /// Signed angle swept, radians (positive counter-clockwise; may exceed 2 pi).
        sweep_rad: f64,
    },
}

/// Where a flight comes closest to a threat.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ClearanceReport {
    /// The smallest distance of the flown path to the threats inflated by the UAV's safety
    /// radius, metres (negative inside), exact: from its segments and arcs, not from samples.
    pub distance_m: f64,
    /// When the UAV is there, seconds (mission time).
    pub time_s: f64,
    /// Where.
    pub at: PointReport,
}

/// The independent verification of a flown path (from its primitives only).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CheckReport {
    /// Every check below holds within the pipeline's tolerances.
    pub passed: bool,
    /// Largest gap between consecutive primitives, metres.
    pub max_gap_m: f64,
    /// Distance of the path's first point from the start, metres.
    pub start_error_m: f64,
    /// Distance of the path's last point from the rendezvous point, metres.
    pub end_error_m: f64,
    /// |final heading - attack heading|, radians.
    pub end_heading_error_rad: f64,
    /// Length inside the threats (inflated by the safety radius), metres.
    pub exposure_m: f64,
    /// The speed lies in the UAV's range.
    pub speed_in_range: bool,
    /// Smallest arc radius minus the turn radius at the speed flown, metres (>= 0 is
    /// flyable); `null` for a path without arcs.
    pub turn_radius_slack_m: Option<f64>,
    /// |speed profile length - path length|, metres.
    pub profile_gap_m: f64,
    /// |time to fly the speed profile - target arrival|, seconds.
    pub arrival_error_s: f64,
    /// Simulated samples of this flight.
    pub samples: usize,
    /// Simulated samples inside a threat.
    pub samples_in_threat: usize,
}

/// One UAV's planning statistics.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct UavStatistics {
    /// The planner's display name.
    pub planner: String,
    /// Waypoints returned by the planner, start and goal included.
    pub nodes: usize,
    /// Vertices of the search tree(s) (RRT family; 0 for the swarm planners).
    pub tree_size: usize,
    /// Objective evaluations (swarm) or exact edge checks (RRT family).
    pub evaluations: u64,
    /// Swarm iterations, or RRT samples drawn.
    pub iterations: usize,
    /// The planning deadline (`planner.deadline_s`, `--deadline-s`) cut this UAV's search
    /// short: its path is the best found by then (absent when it did not).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub deadline_reached: bool,
    /// Best fitness after the initialisation and after each iteration of the winning swarm
    /// run (metres: path length plus threat penalty); empty for the RRT family; `null`
    /// where no finite fitness was found yet.
    pub best_fitness_per_iteration: Vec<Option<f64>>,
}

/// The closest approach of two UAVs while both fly, from their exact paths and speed
/// profiles (certified: the true closest distance lies in `[lower_bound_m, distance_m]`,
/// within 1e-3 m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ClosestApproach {
    /// The first UAV (earlier in scenario order).
    pub uav_a: String,
    /// The second UAV.
    pub uav_b: String,
    /// Their distance, attained at `time_s`, metres.
    pub distance_m: f64,
    /// A certified lower bound of their closest distance, metres.
    pub lower_bound_m: f64,
    /// When, seconds after take-off.
    pub time_s: f64,
    /// Where the first UAV is.
    pub a_at: PointReport,
    /// Where the second UAV is.
    pub b_at: PointReport,
    /// The separation this pair had to keep, metres.
    #[serde(default)]
    pub separation_m: f64,
}

/// Planning statistics summed over the UAVs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PlanningStatistics {
    /// Objective evaluations or exact edge checks.
    pub evaluations: u64,
    /// Swarm iterations or RRT samples.
    pub iterations: usize,
    /// Rendezvous maneuver candidates tried.
    pub maneuver_tries: u64,
}

/// Wall-clock times of a run (`timings.json`), kept apart from the deterministic report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Timings {
    /// The version of this format, [`FORMAT_VERSION`].
    pub format_version: u32,
    /// The whole `plan_mission` call, seconds.
    pub total_s: f64,
    /// Per UAV (scenario order): its planner's time.
    pub uavs: Vec<UavTiming>,
}

/// One UAV's planning time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct UavTiming {
    /// The UAV.
    pub uav_id: String,
    /// Its planner's wall-clock time, seconds.
    pub planning_s: f64,
}

/// Why a report could not be read.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ReportError {
    /// The text is not a report.
    #[error("not a sead report: {0}")]
    Json(#[from] serde_json::Error),
    /// The report was written in another format version.
    #[error(
        "report format version {found} is not supported (this sead reads version {FORMAT_VERSION})"
    )]
    Version {
        /// The version found.
        found: u64,
    },
}

impl Report {
    /// The report as pretty-printed JSON with a trailing newline: the bytes of
    /// `report.json`.
    pub fn to_json(&self) -> String {
        to_pretty_json(self)
    }

    /// Reads a report written by [`Report::to_json`].
    ///
    /// # Errors
    /// [`ReportError::Version`] for another format version, [`ReportError::Json`] for text
    /// that is not a report.
    pub fn from_json(text: &str) -> Result<Self, ReportError> {
        #[derive(Deserialize)]
        struct Versioned {
            format_version: u64,
        }
        let version: Versioned = serde_json::from_str(text)?;
        if version.format_version != u64::from(FORMAT_VERSION) {
            return Err(ReportError::Version {
                found: version.format_version,
            });
        }
        Ok(serde_json::from_str(text)?)
    }
}

impl Timings {
    /// The timings as pretty-printed JSON with a trailing newline.
    pub fn to_json(&self) -> String {
        to_pretty_json(self)
    }
}

fn to_pretty_json<T: Serialize>(value: &T) -> String {
    // These types hold only strings, numbers, booleans and sequences: serialising them
    // cannot fail (non-finite numbers are written as null).
    let mut text = serde_json::to_string_pretty(value).unwrap_or_default();
    text.push('\n');
    text
}

/// The JSON schema of the report format (`sead schema --report`), pretty-printed with a
/// trailing newline.
pub fn json_schema() -> String {
    to_pretty_json(&schemars::schema_for!(Report))
}
