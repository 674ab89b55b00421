//! Errors of this crate.

/// A threat shape or a query argument that cannot be turned into exact geometry.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GeomError {
    /// A coordinate or an angle is NaN or infinite.
    #[error("{what} must be finite, got {value}")]
    NotFinite {
        /// Which quantity.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A size (radius, side, semi-axis, margin) is zero or negative.
    #[error("{what} must be positive, got {value_m} m")]
    NotPositive {
        /// Which quantity.
        what: &'static str,
        /// The value given, metres.
        value_m: f64,
    },
    /// A safety margin is negative.
    #[error("safety margin must be zero or positive, got {margin_m} m")]
    NegativeMargin {
        /// The margin given, metres.
        margin_m: f64,
    },
    /// An ellipse axis ratio is not greater than one.
    #[error("ellipse axis ratio sigma must be greater than 1, got {sigma}")]
    AxisRatioNotAboveOne {
        /// The ratio given.
        sigma: f64,
    },
    /// A polygon has fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, got {count}")]
    TooFewVertices {
        /// The number of vertices given.
        count: usize,
    },
    /// A polygon is not strictly convex (or is self-intersecting, or has repeated or
    /// collinear vertices).
    #[error("polygon is not strictly convex at vertex {vertex_index}")]
    NotConvex {
        /// Index of the first vertex where convexity fails.
        vertex_index: usize,
    },
    /// A polygon has zero area.
    #[error("polygon has zero area")]
    Degenerate,
}
