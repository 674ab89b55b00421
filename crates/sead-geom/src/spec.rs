//! Serde spec types for threats, as written in scenario files.
//!
//! A spec is plain data; [`crate::Threat::from_spec`] checks it once and builds the runtime
//! shape. Lengths are metres, angles radians counter-clockwise from +x.

use serde::{Deserialize, Serialize};

/// A threat region as written in a scenario file (paper Sec. 2.3, Table 1).
///
/// ```
/// use sead_geom::{Threat, ThreatSpec};
/// let spec: ThreatSpec = ThreatSpec::Circle { center_m: [0.0, 0.0], radius_m: 1000.0 };
/// let threat = Threat::from_spec(&spec).unwrap();
/// assert!(threat.contains([10.0, 0.0].into()));
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub enum ThreatSpec {
    /// A disc (radar or SAM envelope).
    Circle {
        /// Centre, metres.
        center_m: [f64; 2],
        /// Radius, metres (> 0).
        radius_m: f64,
    },
    /// An equilateral triangle given by its centroid, side length and the direction of its
    /// first vertex seen from the centroid.
    Triangle {
        /// Centroid, metres.
        center_m: [f64; 2],
        /// Side length, metres (> 0).
        side_m: f64,
        /// Direction from the centroid to the first vertex, radians counter-clockwise from +x.
        azimuth_rad: f64,
    },
    /// An ellipse with semi-minor axis `r` and semi-major axis `sigma * r` (paper Table 1).
    Ellipse {
        /// Centre, metres.
        center_m: [f64; 2],
        /// Semi-minor axis r, metres (> 0).
        semi_minor_m: f64,
        /// sigma = semi-major / semi-minor (> 1).
        axis_ratio: f64,
        /// Direction of the major axis, radians counter-clockwise from +x.
        azimuth_rad: f64,
    },
    /// A convex polygon (beyond the paper, which asks for arbitrary shapes as future work).
    Polygon {
        /// Vertices in order (either orientation), metres. At least three, strictly convex.
        vertices_m: Vec<[f64; 2]>,
    },
}

impl ThreatSpec {
    /// The shape's name as used in messages: `circle`, `triangle`, `ellipse`, `polygon`.
    pub fn kind_name(&self) -> &'static str {
        match self {
            ThreatSpec::Circle { .. } => "circle",
            ThreatSpec::Triangle { .. } => "triangle",
            ThreatSpec::Ellipse { .. } => "ellipse",
            ThreatSpec::Polygon { .. } => "polygon",
        }
    }
}
