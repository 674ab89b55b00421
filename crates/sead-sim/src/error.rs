//! Errors of this crate.

use std::fmt;
use std::path::PathBuf;

use sead_geom::GeomError;

pub use crate::scenario::Location;

/// Reading a scenario failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read scenario file {}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The text is not valid RON or does not match the format (unknown or missing field,
    /// wrong type).
    #[error("{0}")]
    Parse(Box<Problem>),
    /// The scenario parsed but is inconsistent.
    #[error(transparent)]
    Invalid(#[from] ValidationErrors),
}

/// One problem found in a scenario, located by field path and, for parsed text, by line
/// and column.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Problem {
    /// The file (or other origin) the scenario came from; `<memory>` when built in code.
    pub origin_name: String,
    /// The field path, e.g. `uavs[2].speed_range_mps` (empty for the whole document).
    pub field_path: String,
    /// Where in the text, when the scenario was parsed from text.
    pub location: Option<Location>,
    /// What is wrong.
    pub kind: ProblemKind,
}

impl Problem {
    /// A syntax or type error reported by the RON parser.
    pub(crate) fn parse(
        origin_name: &str,
        field_path: String,
        location: Location,
        message: String,
    ) -> Self {
        Problem {
            origin_name: origin_name.to_owned(),
            field_path,
            location: Some(location),
            kind: ProblemKind::Syntax { message },
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.origin_name)?;
        if let Some(loc) = self.location {
            write!(f, ":{}:{}", loc.line, loc.col)?;
        }
        if self.field_path.is_empty() {
            write!(f, ": {}", self.kind)
        } else {
            write!(f, ": {}: {}", self.field_path, self.kind)
        }
    }
}

// The message already holds every cause's text (a problem is one line of a report), so no
// problem has a `source()`: an error chain would print the geometry error twice.
impl std::error::Error for Problem {}

/// A number as a message shows it: plainly, or in scientific notation when very large or
/// very small (`1e300`, not three hundred digits).
struct Compact(f64);

impl fmt::Display for Compact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let magnitude = self.0.abs();
        if magnitude != 0.0 && !(1e-4..1e9).contains(&magnitude) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// A unit after a number: ` m`, or nothing for a ratio.
struct Unit<'a>(&'a str);

impl fmt::Display for Unit<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            Ok(())
        } else {
            write!(f, " {}", self.0)
        }
    }
}

/// At most this many problems of one file are shown (by `sead` and by the
/// [`ValidationErrors`] message), followed by the count of the others.
pub const MAX_REPORTED_PROBLEMS: usize = 50;

/// Every problem found while validating one scenario (never empty).
#[derive(Clone, Debug, PartialEq)]
pub struct ValidationErrors {
    /// The file (or other origin) the scenario came from.
    pub origin_name: String,
    /// The problems, in file order (by line and column).
    pub problems: Vec<Problem>,
}

impl fmt::Display for ValidationErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.problems.len();
        write!(
            f,
            "{} problem{} in scenario {}",
            n,
            if n == 1 { "" } else { "s" },
            self.origin_name
        )?;
        for p in self.problems.iter().take(MAX_REPORTED_PROBLEMS) {
            write!(f, "\n  {p}")?;
        }
        if n > MAX_REPORTED_PROBLEMS {
            write!(f, "\n  ... and {} more", n - MAX_REPORTED_PROBLEMS)?;
        }
        Ok(())
    }
}

impl std::error::Error for ValidationErrors {}

/// What is wrong with one field of a scenario.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ProblemKind {
    /// Syntax error, unknown or missing field, or wrong type (from the RON parser).
    #[error("{message}")]
    Syntax {
        /// The parser's message.
        message: String,
    },
    /// A number is NaN or infinite.
    #[error("must be a finite number, got {value}")]
    NotFinite {
        /// The value given.
        value: f64,
    },
    /// A size or speed is zero or negative.
    #[error("must be positive, got {value} {unit}")]
    NotPositive {
        /// The value given.
        value: f64,
        /// Its unit (`m`, `m/s`, `rad/s`).
        unit: &'static str,
    },
    /// A quantity that may be zero is negative.
    #[error("must be zero or positive, got {value} {unit}")]
    Negative {
        /// The value given.
        value: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// A quantity is outside its allowed range.
    #[error(
        "must be in [{}, {}]{}, got {}{}",
        Compact(*min), Compact(*max), Unit(unit), Compact(*value), Unit(unit)
    )]
    OutOfRange {
        /// The value given.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// Unit.
        unit: &'static str,
    },
    /// A count (a setting or the length of a list) is outside its allowed range.
    #[error("must be in [{min}, {max}], got {value}")]
    CountOutOfRange {
        /// The value given.
        value: u64,
        /// Smallest allowed value.
        min: u64,
        /// Largest allowed value.
        max: u64,
    },
    /// A count setting is too small.
    #[error("must be at least {min}, got {value}")]
    TooSmall {
        /// The value given.
        value: u64,
        /// Smallest allowed value.
        min: u64,
    },
    /// The area's maximum corner is not above and to the right of its minimum corner.
    #[error("area max_m {max_m:?} must be greater than min_m {min_m:?} in both axes")]
    EmptyArea {
        /// Lower-left corner, metres.
        min_m: [f64; 2],
        /// Upper-right corner, metres.
        max_m: [f64; 2],
    },
    /// `v_min > v_max`.
    #[error("v_min {v_min_mps} m/s is greater than v_max {v_max_mps} m/s")]
    SpeedRangeReversed {
        /// Lower speed, m/s.
        v_min_mps: f64,
        /// Upper speed, m/s.
        v_max_mps: f64,
    },
    /// A heading is missing: give `<name>_deg`, `<name>_rad` or `<name>_compass_deg`.
    #[error("no heading: give {name}_deg, {name}_rad or {name}_compass_deg")]
    HeadingMissing {
        /// The heading's base name (`heading`, `attack_heading`).
        name: &'static str,
    },
    /// A heading is given more than once (two of degrees, radians, compass degrees).
    #[error("heading given twice: give only one of {name}_deg, {name}_rad and {name}_compass_deg")]
    HeadingTwice {
        /// The heading's base name.
        name: &'static str,
    },
    /// A threat spec cannot be built (non-positive size, sigma <= 1, bad polygon).
    #[error("invalid threat: {error}")]
    InvalidThreat {
        /// The geometry error (its text is part of this message, so it is not a `source`).
        error: GeomError,
    },
    /// Two UAVs or two targets share an id.
    #[error("duplicate {what} id {id:?} (first used at {first_path})")]
    DuplicateId {
        /// `UAV` or `target`.
        what: &'static str,
        /// The id.
        id: String,
        /// Field path of the first use.
        first_path: String,
    },
    /// A `separation_layers` altitude that no UAV flies.
    #[error("no UAV flies at altitude {altitude_m} m (the UAVs' altitudes: {known})")]
    UnknownLayer {
        /// The altitude named, metres.
        altitude_m: f64,
        /// The altitudes the UAVs fly, metres, comma-separated.
        known: String,
    },
    /// A pair of layers given twice in `separation_layers`.
    #[error("this pair of layers is given twice (first at {first_path})")]
    LayersTwice {
        /// Where it is first given.
        first_path: String,
    },
    /// A rendezvous point or an arrival offset names a UAV that does not exist.
    #[error("unknown UAV id {uav_id:?} (known: {known})")]
    UnknownUav {
        /// The id given.
        uav_id: String,
        /// The known ids, comma-separated.
        known: String,
    },
    /// A UAV has no rendezvous point.
    #[error("UAV {uav_id:?} has no rendezvous point assigned in any target")]
    UavUnassigned {
        /// The UAV.
        uav_id: String,
    },
    /// A UAV is assigned to two rendezvous points.
    #[error("UAV {uav_id:?} is assigned twice (first at {first_path})")]
    UavAssignedTwice {
        /// The UAV.
        uav_id: String,
        /// Field path of the first assignment.
        first_path: String,
    },
    /// A target has no rendezvous point.
    #[error("target {target_id:?} has no rendezvous point")]
    NoRendezvous {
        /// The target.
        target_id: String,
    },
    /// The scenario has no UAV (or no target).
    #[error("at least one {what} is needed")]
    Empty {
        /// `UAV` or `target`.
        what: &'static str,
    },
    /// A start or rendezvous point lies inside a threat.
    #[error(
        "{what} ({x_m} m, {y_m} m) lies inside threats[{threat_index}] ({threat_kind}){margin_note}"
    )]
    InsideThreat {
        /// `start` or `rendezvous point`.
        what: &'static str,
        /// x, metres.
        x_m: f64,
        /// y, metres.
        y_m: f64,
        /// Index of the threat in `threats`.
        threat_index: usize,
        /// The threat's shape name.
        threat_kind: &'static str,
        /// Empty, or a note that the UAV's safety radius was included.
        margin_note: String,
    },
    /// A point lies outside the area.
    #[error(
        "point ({x_m} m, {y_m} m) lies outside the area [{min_x_m}, {max_x_m}] x [{min_y_m}, {max_y_m}] m"
    )]
    OutsideArea {
        /// x, metres.
        x_m: f64,
        /// y, metres.
        y_m: f64,
        /// Area lower x, metres.
        min_x_m: f64,
        /// Area upper x, metres.
        max_x_m: f64,
        /// Area lower y, metres.
        min_y_m: f64,
        /// Area upper y, metres.
        max_y_m: f64,
    },
    /// Two UAVs reach rendezvous points closer than the scenario's separation at the same
    /// time.
    #[error(
        "the rendezvous points of UAVs {uav_a:?} and {uav_b:?} are {distance_m:.1} m apart, \
         closer than the separation {separation_m} m (both are reached at the same time; \
         move one, or lower separation_m)"
    )]
    RendezvousTooClose {
        /// The UAV whose point is reported (later in the file).
        uav_a: String,
        /// The other UAV.
        uav_b: String,
        /// Distance between the two points, metres.
        distance_m: f64,
        /// The scenario's separation, metres.
        separation_m: f64,
    },
    /// A rendezvous point is farther from its target than the attack radius.
    #[error(
        "rendezvous point is {distance_m:.1} m from target {target_id:?}, beyond its attack radius {attack_radius_m} m"
    )]
    BeyondAttackRadius {
        /// The target.
        target_id: String,
        /// Distance from the target, metres.
        distance_m: f64,
        /// The target's attack radius, metres.
        attack_radius_m: f64,
    },
    /// `rrt.max_step_m < rrt.step_m`.
    #[error("max_step_m {max_step_m} m is smaller than step_m {step_m} m")]
    StepRangeReversed {
        /// Minimum step, metres.
        step_m: f64,
        /// Maximum step, metres.
        max_step_m: f64,
    },
}
