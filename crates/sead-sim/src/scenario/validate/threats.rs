//! Threats step: every threat spec checked and built; and the check, used by the UAV and
//! target steps, that a start or rendezvous point lies outside every threat.

use sead_geom::{GeomError, Point2, Threat, ThreatSpec};

use super::checker::Checker;
use crate::error::ProblemKind;
use crate::scenario::Scenario;

/// Checks and builds every threat of `s`, in file order; `None` for a threat with a problem.
pub(super) fn check_threats(s: &Scenario, cx: &mut Checker<'_>) -> Vec<Option<Threat>> {
    s.threats
        .iter()
        .enumerate()
        .map(|(i, spec)| check_threat(cx, i, spec))
        .collect()
}

/// Checks every threat spec's numbers, then builds it; the error names the field at fault.
fn check_threat(cx: &mut Checker<'_>, i: usize, spec: &ThreatSpec) -> Option<Threat> {
    let path = format!("threats[{i}]");
    let finite_ok = match spec {
        ThreatSpec::Circle { center_m, radius_m } => {
            let c = cx.point(&format!("{path}.center_m"), *center_m);
            let r = cx.finite(format!("{path}.radius_m"), *radius_m);
            c.is_some() && r.is_some()
        }
        ThreatSpec::Triangle {
            center_m,
            side_m,
            azimuth_rad,
        } => {
            let c = cx.point(&format!("{path}.center_m"), *center_m);
            let s = cx.finite(format!("{path}.side_m"), *side_m);
            let a = cx.finite(format!("{path}.azimuth_rad"), *azimuth_rad);
            c.is_some() && s.is_some() && a.is_some()
        }
        ThreatSpec::Ellipse {
            center_m,
            semi_minor_m,
            axis_ratio,
            azimuth_rad,
        } => {
            let c = cx.point(&format!("{path}.center_m"), *center_m);
            let s = cx.finite(format!("{path}.semi_minor_m"), *semi_minor_m);
            let r = cx.finite(format!("{path}.axis_ratio"), *axis_ratio);
            let a = cx.finite(format!("{path}.azimuth_rad"), *azimuth_rad);
            c.is_some() && s.is_some() && r.is_some() && a.is_some()
        }
        ThreatSpec::Polygon { vertices_m } => {
            let mut ok = true;
            for (k, v) in vertices_m.iter().enumerate() {
                ok &= cx.point(&format!("{path}.vertices_m[{k}]"), *v).is_some();
            }
            ok
        }
        // A shape this version does not know: let sead-geom judge it.
        #[allow(unreachable_patterns)]
        _ => true,
    };
    if !finite_ok {
        return None;
    }
    match Threat::from_spec(spec) {
        Ok(t) => Some(t),
        Err(source) => {
            let field = match (&source, spec) {
                (GeomError::NotPositive { .. }, ThreatSpec::Circle { .. }) => ".radius_m".into(),
                (GeomError::NotPositive { .. }, ThreatSpec::Triangle { .. }) => ".side_m".into(),
                (GeomError::NotPositive { .. }, ThreatSpec::Ellipse { .. }) => {
                    ".semi_minor_m".into()
                }
                (GeomError::AxisRatioNotAboveOne { .. }, _) => ".axis_ratio".into(),
                (GeomError::NotConvex { vertex_index }, _) => {
                    format!(".vertices_m[{vertex_index}]")
                }
                (GeomError::TooFewVertices { .. } | GeomError::Degenerate, _) => {
                    ".vertices_m".into()
                }
                _ => String::new(),
            };
            cx.push(
                format!("{path}{field}"),
                ProblemKind::InvalidThreat { source },
            );
            None
        }
    }
}

/// A point that must not lie inside any threat (inflated by `margin_m` when positive).
pub(super) fn check_outside_threats(
    cx: &mut Checker<'_>,
    path: &str,
    what: &'static str,
    p: Point2,
    margin_m: f64,
    threats: &[Option<Threat>],
) {
    for (j, threat) in threats.iter().enumerate() {
        let Some(threat) = threat else { continue };
        let inside_base = threat.contains(p);
        let inside_inflated = !inside_base
            && margin_m > 0.0
            && threat.with_margin(margin_m).is_ok_and(|t| t.contains(p));
        if inside_base || inside_inflated {
            let margin_note = if inside_inflated {
                format!(" inflated by the UAV's safety radius {margin_m} m")
            } else {
                String::new()
            };
            cx.push(
                path.to_owned(),
                ProblemKind::InsideThreat {
                    what,
                    x_m: p.x,
                    y_m: p.y,
                    threat_index: j,
                    threat_kind: threat.spec().kind_name(),
                    margin_note,
                },
            );
        }
    }
}
