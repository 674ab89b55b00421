//! Threats step: every threat spec checked and built; and the check, used by the UAV and
//! target steps, that a start or rendezvous point lies outside every threat.

use sead_geom::{Point2, Threat, ThreatSpec};

use super::checker::Checker;
use super::limits::check_threat_numbers;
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

/// Builds one threat spec; sead-geom checks every number (finite, positive, sigma > 1, a
/// convex polygon) and names the field at fault, which becomes the problem's path.
fn check_threat(cx: &mut Checker<'_>, i: usize, spec: &ThreatSpec) -> Option<Threat> {
    if !check_threat_numbers(cx, i, spec) {
        return None;
    }
    match Threat::from_spec(spec) {
        Ok(t) => Some(t),
        Err(error) => {
            let vertex = error
                .vertex_index()
                .map(|k| format!("[{k}]"))
                .unwrap_or_default();
            cx.push(
                format!("threats[{i}].{}{vertex}", error.field()),
                ProblemKind::InvalidThreat { error },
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
