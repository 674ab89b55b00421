//! Errors of this crate.

/// A threat shape, a path primitive or a query argument that cannot be turned into exact
/// geometry.
///
/// Every error names the field at fault with [`GeomError::field`], spelled as in the
/// serde spec ([`crate::ThreatSpec`]: `"center_m"`, `"radius_m"`, `"side_m"`,
/// `"semi_minor_m"`, `"axis_ratio"`, `"azimuth_rad"`, `"vertices_m"`; `"margin_m"` for a
/// safety margin; [`crate::Arc`] and [`crate::Segment`] fields for primitives), and a
/// polygon error names the vertex with [`GeomError::vertex_index`] when one is at fault,
/// so that a caller validating a scenario can point at `threats[i].vertices_m[k]`
/// without re-checking the numbers itself.
///
/// ```
/// use sead_geom::{GeomError, Threat, ThreatSpec};
/// let spec = ThreatSpec::Polygon { vertices_m: vec![[0.0, 0.0], [1.0, f64::NAN], [0.0, 1.0]] };
/// let err = Threat::from_spec(&spec).unwrap_err();
/// assert_eq!((err.field(), err.vertex_index()), ("vertices_m", Some(1)));
/// ```
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GeomError {
    /// A coordinate or an angle is NaN or infinite.
    #[error("{field} must be finite, got {value}")]
    NotFinite {
        /// The field at fault (see [`GeomError::field`]).
        field: &'static str,
        /// The polygon vertex at fault, when the field is `vertices_m`.
        index: Option<usize>,
        /// The value given.
        value: f64,
    },
    /// A size (radius, side, semi-axis) is zero or negative.
    #[error("{field} must be positive, got {value_m} m")]
    NotPositive {
        /// The field at fault.
        field: &'static str,
        /// The value given, metres.
        value_m: f64,
    },
    /// A length that may be zero (a safety margin, an arc radius) is negative.
    #[error("{field} must be zero or positive, got {value_m} m")]
    Negative {
        /// The field at fault (`"margin_m"`, `"radius_m"`).
        field: &'static str,
        /// The value given, metres.
        value_m: f64,
    },
    /// An ellipse axis ratio is not greater than one (field `axis_ratio`).
    #[error("ellipse axis ratio sigma must be greater than 1, got {sigma}")]
    AxisRatioNotAboveOne {
        /// The ratio given.
        sigma: f64,
    },
    /// A polygon has fewer than three vertices (field `vertices_m`).
    #[error("a polygon needs at least 3 vertices, got {count}")]
    TooFewVertices {
        /// The number of vertices given.
        count: usize,
    },
    /// A polygon is not strictly convex (or is self-intersecting, or has repeated or
    /// collinear vertices) (field `vertices_m`).
    #[error("polygon is not strictly convex at vertex {vertex_index}")]
    NotConvex {
        /// Index of the first vertex where convexity fails.
        vertex_index: usize,
    },
    /// A polygon has zero area (field `vertices_m`).
    #[error("polygon has zero area")]
    Degenerate,
}

impl GeomError {
    /// The field at fault, spelled as in the serde types: `"center_m"`, `"radius_m"`,
    /// `"side_m"`, `"semi_minor_m"`, `"axis_ratio"`, `"azimuth_rad"`, `"vertices_m"` and
    /// `"margin_m"` for threats; `"center"`, `"radius_m"`, `"start_angle_rad"`,
    /// `"sweep_rad"`, `"start"`, `"end"` for primitives.
    pub fn field(&self) -> &'static str {
        match self {
            GeomError::NotFinite { field, .. }
            | GeomError::NotPositive { field, .. }
            | GeomError::Negative { field, .. } => field,
            GeomError::AxisRatioNotAboveOne { .. } => "axis_ratio",
            GeomError::TooFewVertices { .. }
            | GeomError::NotConvex { .. }
            | GeomError::Degenerate => "vertices_m",
        }
    }

    /// The polygon vertex at fault (`vertices_m[k]`), when one is.
    pub fn vertex_index(&self) -> Option<usize> {
        match self {
            GeomError::NotFinite { index, .. } => *index,
            GeomError::NotConvex { vertex_index } => Some(*vertex_index),
            _ => None,
        }
    }
}
