//! Errors of this crate.

use sead_dubins::DubinsError;
use sead_swarm::SwarmError;

/// Why a leg, a maneuver or a rendezvous could not be built.
///
/// Every variant that concerns one UAV names it (`uav_id`) and carries the numbers, with
/// their units, that made the request infeasible.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RendezvousError {
    /// A path has no primitive of positive length.
    #[error("the path is empty (no primitive of positive length)")]
    EmptyPath,
    /// A number of a path primitive is NaN or infinite.
    #[error("primitive {index} of the path has a non-finite coordinate, radius or angle")]
    NonFinitePrimitive {
        /// Index of the offending primitive (after zero-length pieces are dropped).
        index: usize,
    },
    /// Two consecutive primitives do not join (position or heading jump).
    #[error(
        "primitive {index} does not start where the previous one ends: gap {gap_m:.3} m, heading jump {heading_jump_rad:.4} rad"
    )]
    Discontinuous {
        /// Index of the primitive that does not join its predecessor.
        index: usize,
        /// Distance between the previous end point and this start point, metres.
        gap_m: f64,
        /// Absolute heading difference at the joint, radians.
        heading_jump_rad: f64,
    },
    /// A leg's path is invalid (empty, non-finite or discontinuous); `source` says how (the
    /// message leaves it to the source chain, so that it is printed once).
    #[error("UAV {uav_id}: invalid path")]
    InvalidLegPath {
        /// The UAV.
        uav_id: String,
        /// The path error.
        #[source]
        source: Box<RendezvousError>,
    },
    /// An arc of the leg's path is tighter than the UAV can fly at its maximum speed.
    #[error(
        "UAV {uav_id}: arc {index} has radius {radius_m:.1} m, below r_max = v_max / omega = {min_radius_m:.1} m"
    )]
    ArcTooTight {
        /// The UAV.
        uav_id: String,
        /// Index of the arc in the path.
        index: usize,
        /// Its radius, metres.
        radius_m: f64,
        /// The smallest radius accepted, metres.
        min_radius_m: f64,
    },
    /// `coordinate` was given no legs.
    #[error("no legs to coordinate")]
    NoLegs,
    /// An arrival offset is negative or not finite.
    #[error("UAV {uav_id}: arrival offset must be finite and >= 0, got {offset_s} s")]
    BadOffset {
        /// The UAV the offset is for.
        uav_id: String,
        /// The offset given, seconds.
        offset_s: f64,
    },
    /// An arrival offset names a UAV that has no leg.
    #[error("arrival offset for UAV {uav_id}, which has no leg")]
    UnknownOffsetUav {
        /// The id given.
        uav_id: String,
    },
    /// A requested time (reference or arrival) is NaN or infinite.
    #[error("{what} must be finite, got {value_s} s")]
    NonFiniteTime {
        /// Which time.
        what: &'static str,
        /// The value given, seconds.
        value_s: f64,
    },
    /// The UAV cannot arrive as early as required even at full speed.
    #[error(
        "UAV {uav_id} is too slow: its minimum flight time is {min_time_s:.1} s (D = {length_m:.1} m at {max_speed_mps:.1} m/s), but it must arrive at {required_s:.1} s"
    )]
    TooSlow {
        /// The UAV.
        uav_id: String,
        /// `D / v_max`, seconds.
        min_time_s: f64,
        /// The arrival time asked for, seconds.
        required_s: f64,
        /// Path length D, metres.
        length_m: f64,
        /// v_max, m/s.
        max_speed_mps: f64,
    },
    /// A requested time on target is earlier than some UAVs can arrive.
    #[error(
        "the time on target {requested_s:.3} s is too early for {}; the earliest that works is {earliest_s:.3} s",
        late_text(late)
    )]
    TooEarly {
        /// The requested common time, seconds.
        requested_s: f64,
        /// The earliest common time every UAV can make, seconds.
        earliest_s: f64,
        /// Every late UAV: its id, the time it must arrive at and its minimum flight time,
        /// seconds.
        late: Vec<(String, f64, f64)>,
    },
    /// No loop point whose whole loop circle clears every threat was found.
    #[error(
        "UAV {uav_id}: no loop point found after {tries} tries ({loops} {} of radius {radius_m:.1} m); every candidate circle enters a threat",
        plural(u64::from(*.loops), "loop", "loops")
    )]
    NoLoopPoint {
        /// The UAV (empty for a bare path).
        uav_id: String,
        /// Loops wanted.
        loops: u32,
        /// Loop radius, metres.
        radius_m: f64,
        /// Loop points tried.
        tries: u32,
    },
    /// No threat-free detour adding exactly the wanted length was found.
    #[error(
        "UAV {uav_id}: no detour adding {extra_m:.1} m found after {tries} tries (best |residual| {best_residual_m:.3} m; {blocked} {} blocked by threats)",
        plural(u64::from(*.blocked), "candidate", "candidates")
    )]
    NoDetour {
        /// The UAV (empty for a bare path).
        uav_id: String,
        /// Extra length wanted, metres.
        extra_m: f64,
        /// Candidates (B1, B2, start of the simplex) tried.
        tries: u32,
        /// Candidates whose exact-length path entered a threat.
        blocked: u32,
        /// Smallest |added length - extra| seen among candidates, metres.
        best_residual_m: f64,
    },
    /// Loops at r_max would need more than v_max, and the paper's Eq. (22) radius at v_min
    /// is below the minimum turn radius, and no detour works either.
    #[error("UAV {uav_id}: extra length {extra_m:.1} m cannot be flown: {reason}")]
    NoManeuver {
        /// The UAV.
        uav_id: String,
        /// Extra length needed, metres.
        extra_m: f64,
        /// What failed.
        reason: String,
    },
    /// An extra length or a path length asked for is negative, NaN or infinite.
    #[error("{what} must be finite and non-negative, got {value_m} m")]
    BadLength {
        /// Which length.
        what: &'static str,
        /// The value given, metres.
        value_m: f64,
    },
    /// A fixed-length Dubins path was asked shorter than the shortest path.
    #[error(
        "a Dubins path of {required_m:.1} m was asked for, but the shortest is {shortest_m:.1} m"
    )]
    ShorterThanShortest {
        /// Length asked for, metres.
        required_m: f64,
        /// Shortest Dubins length, metres.
        shortest_m: f64,
    },
    /// A point on the path was asked outside `[0, length]`.
    #[error("arc length {s_m:.1} m lies outside the path [0, {length_m:.1}] m")]
    OutsidePath {
        /// Arc length asked for, metres.
        s_m: f64,
        /// Path length, metres.
        length_m: f64,
    },
    /// A loop count of zero, or a radius that is not positive and finite.
    #[error("bad loop request: {loops} {} of radius {radius_m} m", plural(u64::from(*.loops), "loop", "loops"))]
    BadLoop {
        /// Loops asked for.
        loops: u32,
        /// Radius asked for, metres.
        radius_m: f64,
    },
    /// A retry budget or tolerance of [`crate::RendezvousParams`] is invalid.
    #[error("invalid rendezvous parameter {name}: {reason}")]
    InvalidParameter {
        /// Which parameter.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// A Dubins computation failed.
    #[error(transparent)]
    Dubins(#[from] DubinsError),
    /// The simplex search failed to start.
    #[error(transparent)]
    Swarm(#[from] SwarmError),
}

/// `singular` for one, `plural` otherwise.
fn plural(n: u64, singular: &'static str, plural: &'static str) -> &'static str {
    if n == 1 { singular } else { plural }
}

fn late_text(late: &[(String, f64, f64)]) -> String {
    late.iter()
        .map(|(uav, required_s, min_s)| {
            format!("{uav} (must arrive at {required_s:.3} s, earliest {min_s:.3} s)")
        })
        .collect::<Vec<_>>()
        .join(", ")
}
