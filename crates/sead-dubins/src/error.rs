//! The crate's error type.

/// Why a Dubins query could not be answered.
///
/// A word that has no path for a query is not an error: [`crate::DubinsPath::with_word`]
/// returns `Ok(None)` for it. These variants are for inputs that no answer can be given for.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DubinsError {
    /// The turn radius is zero, negative, NaN or infinite.
    #[error("turn radius must be positive and finite, got {radius_m} m")]
    BadRadius {
        /// The radius given, metres.
        radius_m: f64,
    },
    /// A pose has a NaN or infinite coordinate or heading.
    #[error("{what} pose is not finite")]
    NotFinite {
        /// Which pose: `"start"` or `"goal"`.
        what: &'static str,
    },
    /// A waypoint of a chain has a NaN or infinite coordinate.
    #[error("waypoint {index} is not finite")]
    NotFiniteWaypoint {
        /// Index of the waypoint in the slice given.
        index: usize,
    },
    /// A heading rule returned the wrong number of headings.
    #[error("heading rule returned {got} headings for {expected} waypoints")]
    HeadingCount {
        /// Number of waypoints.
        expected: usize,
        /// Number of headings returned.
        got: usize,
    },
    /// A heading rule returned a NaN or infinite heading.
    #[error("heading {index} from the heading rule is not finite: {heading_rad} rad")]
    NotFiniteHeading {
        /// Index of the waypoint.
        index: usize,
        /// The heading returned, radians.
        heading_rad: f64,
    },
    /// A sampling step is zero, negative or not finite.
    #[error("sampling step must be positive and finite, got {step_m} m")]
    BadStep {
        /// The step given, metres.
        step_m: f64,
    },
    /// A pose of a batch query is not finite.
    #[error("batch query {index}: {what} pose is not finite")]
    NotFiniteQuery {
        /// Index of the query in the batch.
        index: usize,
        /// Which pose: `"start"` or `"goal"`.
        what: &'static str,
    },
    /// The query's distances are too large for `f64` arithmetic (their square overflows).
    #[error("distance {distance_m} m with radius {radius_m} m is out of the representable range")]
    OutOfRange {
        /// Distance between start and goal, metres.
        distance_m: f64,
        /// Turn radius, metres.
        radius_m: f64,
    },
    /// Output buffer of a batch call has the wrong length.
    #[error("output buffer has {got} slots for {expected} queries")]
    OutputLength {
        /// Number of queries.
        expected: usize,
        /// Length of the buffer.
        got: usize,
    },
}
