//! Serde spec types for threats, as written in scenario files.
//!
//! A spec is plain data; [`crate::Threat::from_spec`] checks it once and builds the runtime
//! shape. Lengths are metres, angles radians counter-clockwise from +x.
//!
//! In a file, a triangle's or an ellipse's azimuth may be written in degrees as well:
//! `azimuth_deg` or `azimuth_rad`, exactly one. Reading converts degrees to radians, and
//! writing always gives `azimuth_rad`, so a spec read and written again keeps its value.

use serde::{Deserialize, Serialize};

/// A threat region as written in a scenario file (paper Sec. 2.3, Table 1).
///
/// ```
/// use sead_geom::{Threat, ThreatSpec};
/// let spec: ThreatSpec = ThreatSpec::Circle { center_m: [0.0, 0.0], radius_m: 1000.0 };
/// let threat = Threat::from_spec(&spec).unwrap();
/// assert!(threat.contains([10.0, 0.0].into()));
///
/// // In a file the azimuth may be given in degrees; it is read as radians.
/// let read: ThreatSpec = serde_json::from_str(
///     r#"{"Triangle": {"center_m": [0.0, 0.0], "side_m": 500.0, "azimuth_deg": 90.0}}"#,
/// ).unwrap();
/// let ThreatSpec::Triangle { azimuth_rad, .. } = read else { unreachable!() };
/// assert_eq!(azimuth_rad, 90f64.to_radians());
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(try_from = "ThreatSpecInput", into = "ThreatSpecOutput")]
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

/// Why a threat as written in a file could not be read (its azimuth unit).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum AzimuthUnitError {
    /// Both `azimuth_deg` and `azimuth_rad` were given.
    #[error("{shape} azimuth given twice: give only one of azimuth_deg and azimuth_rad")]
    Twice {
        /// The shape's name (`triangle`, `ellipse`).
        shape: &'static str,
    },
    /// Neither was given.
    #[error("{shape} has no azimuth: give azimuth_deg or azimuth_rad")]
    Missing {
        /// The shape's name (`triangle`, `ellipse`).
        shape: &'static str,
    },
}

/// The one azimuth of `shape`, in radians, from the two optional spellings.
fn azimuth_rad_of(
    shape: &'static str,
    deg: Option<f64>,
    rad: Option<f64>,
) -> Result<f64, AzimuthUnitError> {
    match (deg, rad) {
        (Some(_), Some(_)) => Err(AzimuthUnitError::Twice { shape }),
        (None, None) => Err(AzimuthUnitError::Missing { shape }),
        (Some(deg), None) => Ok(deg.to_radians()),
        (None, Some(rad)) => Ok(rad),
    }
}

/// [`ThreatSpec`] as a file may spell it: the azimuth in degrees or radians. Only serde
/// and the JSON schema see this type; the scenario schema shows both spellings.
#[derive(Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields, rename = "ThreatSpec")]
enum ThreatSpecInput {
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
        /// Direction from the centroid to the first vertex, degrees counter-clockwise from
        /// +x (or give `azimuth_rad`).
        #[serde(default)]
        azimuth_deg: Option<f64>,
        /// Direction from the centroid to the first vertex, radians counter-clockwise from
        /// +x (or give `azimuth_deg`).
        #[serde(default)]
        azimuth_rad: Option<f64>,
    },
    /// An ellipse with semi-minor axis `r` and semi-major axis `sigma * r` (paper Table 1).
    Ellipse {
        /// Centre, metres.
        center_m: [f64; 2],
        /// Semi-minor axis r, metres (> 0).
        semi_minor_m: f64,
        /// sigma = semi-major / semi-minor (> 1).
        axis_ratio: f64,
        /// Direction of the major axis, degrees counter-clockwise from +x (or give
        /// `azimuth_rad`).
        #[serde(default)]
        azimuth_deg: Option<f64>,
        /// Direction of the major axis, radians counter-clockwise from +x (or give
        /// `azimuth_deg`).
        #[serde(default)]
        azimuth_rad: Option<f64>,
    },
    /// A convex polygon (beyond the paper, which asks for arbitrary shapes as future work).
    Polygon {
        /// Vertices in order (either orientation), metres. At least three, strictly convex.
        vertices_m: Vec<[f64; 2]>,
    },
}

impl TryFrom<ThreatSpecInput> for ThreatSpec {
    type Error = AzimuthUnitError;

    fn try_from(input: ThreatSpecInput) -> Result<Self, Self::Error> {
        Ok(match input {
            ThreatSpecInput::Circle { center_m, radius_m } => {
                ThreatSpec::Circle { center_m, radius_m }
            }
            ThreatSpecInput::Triangle {
                center_m,
                side_m,
                azimuth_deg,
                azimuth_rad,
            } => ThreatSpec::Triangle {
                center_m,
                side_m,
                azimuth_rad: azimuth_rad_of("triangle", azimuth_deg, azimuth_rad)?,
            },
            ThreatSpecInput::Ellipse {
                center_m,
                semi_minor_m,
                axis_ratio,
                azimuth_deg,
                azimuth_rad,
            } => ThreatSpec::Ellipse {
                center_m,
                semi_minor_m,
                axis_ratio,
                azimuth_rad: azimuth_rad_of("ellipse", azimuth_deg, azimuth_rad)?,
            },
            ThreatSpecInput::Polygon { vertices_m } => ThreatSpec::Polygon { vertices_m },
        })
    }
}

/// [`ThreatSpec`] as it is written: the azimuth always in radians, so that writing a spec
/// gives the same bytes as before degrees were accepted.
#[derive(Serialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(rename = "ThreatSpec")]
enum ThreatSpecOutput {
    /// A disc (radar or SAM envelope).
    Circle {
        /// Centre, metres.
        center_m: [f64; 2],
        /// Radius, metres (> 0).
        radius_m: f64,
    },
    /// An equilateral triangle.
    Triangle {
        /// Centroid, metres.
        center_m: [f64; 2],
        /// Side length, metres (> 0).
        side_m: f64,
        /// Direction from the centroid to the first vertex, radians counter-clockwise from +x.
        azimuth_rad: f64,
    },
    /// An ellipse with semi-minor axis `r` and semi-major axis `sigma * r`.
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
    /// A convex polygon.
    Polygon {
        /// Vertices in order (either orientation), metres.
        vertices_m: Vec<[f64; 2]>,
    },
}

impl From<ThreatSpec> for ThreatSpecOutput {
    fn from(spec: ThreatSpec) -> Self {
        match spec {
            ThreatSpec::Circle { center_m, radius_m } => {
                ThreatSpecOutput::Circle { center_m, radius_m }
            }
            ThreatSpec::Triangle {
                center_m,
                side_m,
                azimuth_rad,
            } => ThreatSpecOutput::Triangle {
                center_m,
                side_m,
                azimuth_rad,
            },
            ThreatSpec::Ellipse {
                center_m,
                semi_minor_m,
                axis_ratio,
                azimuth_rad,
            } => ThreatSpecOutput::Ellipse {
                center_m,
                semi_minor_m,
                axis_ratio,
                azimuth_rad,
            },
            ThreatSpec::Polygon { vertices_m } => ThreatSpecOutput::Polygon { vertices_m },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(json: &str) -> Result<ThreatSpec, String> {
        serde_json::from_str(json).map_err(|e| e.to_string())
    }

    #[test]
    fn azimuth_in_degrees_or_radians_reads_the_same_radians() {
        let deg = read(r#"{"Ellipse": {"center_m": [1.0, 2.0], "semi_minor_m": 3.0, "axis_ratio": 2.0, "azimuth_deg": 30.0}}"#).unwrap();
        let rad = read(&format!(
            r#"{{"Ellipse": {{"center_m": [1.0, 2.0], "semi_minor_m": 3.0, "axis_ratio": 2.0, "azimuth_rad": {}}}}}"#,
            30f64.to_radians()
        ))
        .unwrap();
        assert_eq!(deg, rad);
    }

    #[test]
    fn azimuth_twice_or_missing_is_an_error_that_names_both_spellings() {
        let twice = read(r#"{"Triangle": {"center_m": [0.0, 0.0], "side_m": 1.0, "azimuth_deg": 1.0, "azimuth_rad": 1.0}}"#)
            .unwrap_err();
        assert!(twice.contains("triangle azimuth given twice"), "{twice}");
        let missing = read(
            r#"{"Ellipse": {"center_m": [0.0, 0.0], "semi_minor_m": 1.0, "axis_ratio": 2.0}}"#,
        )
        .unwrap_err();
        assert!(
            missing.contains("give azimuth_deg or azimuth_rad"),
            "{missing}"
        );
    }

    #[test]
    fn writing_gives_radians_and_round_trips() {
        let spec = ThreatSpec::Triangle {
            center_m: [5.0, -5.0],
            side_m: 10.0,
            azimuth_rad: 0.25,
        };
        let json = serde_json::to_string(&spec).unwrap();
        assert_eq!(
            json,
            r#"{"Triangle":{"center_m":[5.0,-5.0],"side_m":10.0,"azimuth_rad":0.25}}"#
        );
        assert_eq!(read(&json).unwrap(), spec);
    }

    #[test]
    fn unknown_fields_are_still_rejected() {
        let err = read(r#"{"Circle": {"center_m": [0.0, 0.0], "radius_m": 1.0, "colour": 3}}"#)
            .unwrap_err();
        assert!(err.contains("unknown field `colour`"), "{err}");
    }
}
