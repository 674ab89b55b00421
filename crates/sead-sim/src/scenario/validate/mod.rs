//! Validation: a parsed [`Scenario`] becomes a checked [`ValidScenario`], or every problem
//! is reported with its field path and location.
//!
//! The checks run in steps, each in its own module and in this order (the order problems
//! are found in; they are reported sorted by line and column): [`area`] (the rectangle and
//! the geodetic origin), [`uavs`] (ids, start poses, speeds, turn rates, safety radii),
//! [`threats`] (every spec built), [`targets`] (targets and rendezvous points, which assign
//! the UAVs; then every UAV assigned and outside the threats), [`planner`] (planner settings
//! and arrival offsets), [`safety`] (the scenario's separation and default safety radius,
//! checked first; rendezvous points reached at the same time kept apart, checked last),
//! and, when nothing was wrong, [`assemble`] (the [`ValidScenario`],
//! with each UAV's threat field inflated by its safety radius).

mod area;
mod assemble;
mod checker;
pub mod limits;
mod planner;
mod safety;
mod targets;
mod threats;
mod uavs;
mod valid;

pub use valid::{ValidArea, ValidScenario, ValidTarget, ValidUav};

use super::Scenario;
use crate::error::ValidationErrors;
use assemble::Checked;
use checker::Checker;
use targets::TargetContext;
use uavs::UavIds;

impl Scenario {
    /// Checks the scenario and builds the runtime data (paper Sec. 2: UAVs, targets,
    /// threats).
    ///
    /// # Errors
    /// [`ValidationErrors`] listing every problem found, each with its field path and,
    /// when the scenario was parsed from text, its line and column.
    pub fn validate(&self) -> Result<ValidScenario, ValidationErrors> {
        let origin_name = self
            .source
            .origin_name
            .clone()
            .unwrap_or_else(|| "<memory>".to_owned());
        let mut cx = Checker {
            origin_name: origin_name.clone(),
            spans: self.source.spans.as_deref(),
            problems: Vec::new(),
        };
        let built = build(self, &mut cx);
        match built {
            Some(valid) if cx.problems.is_empty() => Ok(valid),
            _ => {
                let mut problems = cx.problems;
                // File order; problems without a location keep their order, last.
                problems.sort_by_key(|p| {
                    p.location
                        .map_or((usize::MAX, usize::MAX), |l| (l.line, l.col))
                });
                Err(ValidationErrors {
                    origin_name,
                    problems,
                })
            }
        }
    }
}

/// Runs every step; `None` when a problem was found.
fn build(s: &Scenario, cx: &mut Checker<'_>) -> Option<ValidScenario> {
    if !limits::check_list_lengths(s, cx) {
        return None;
    }
    let area = area::check_area(s, cx);
    area::check_origin(s, cx);
    area::check_default_altitude(s, cx);
    let separation_m = safety::check_margins(s, cx);
    safety::check_layers(s, cx);
    let ids = UavIds::of(s);
    let mut uavs = uavs::check_uavs(s, cx, &ids, area);
    let threats = threats::check_threats(s, cx);
    let context = TargetContext {
        area,
        ids: &ids,
        threats: &threats,
    };
    let targets = targets::check_targets(s, cx, &context, &mut uavs);
    uavs::check_uavs_placed(s, cx, &ids, (area, &threats), &uavs);
    planner::check_planner(s, cx);
    let arrival_offsets_s = planner::check_arrival(s, cx, &ids);
    safety::check_rendezvous_spacing(s, cx, &uavs, &arrival_offsets_s, separation_m);
    if !cx.problems.is_empty() {
        return None;
    }
    let checked = Checked {
        area,
        uavs,
        threats,
        targets,
        arrival_offsets_s,
        separation_m: separation_m?,
    };
    assemble::assemble(s, &cx.origin_name, checked)
}

#[cfg(test)]
mod tests {
    use sead_geom::Point2;

    use crate::error::{Problem, ProblemKind};
    use crate::scenario::parse_str;

    const SMALL: &str = r#"(
    name: "small",
    area: (min_m: (0.0, 0.0), max_m: (10000.0, 10000.0)),
    uavs: [
        (uav_id: "U1", start: (position_m: (1000.0, 1000.0), heading_deg: 45.0),
         speed_range_mps: (50.0, 70.0), turn_rate_radps: 0.1),
    ],
    targets: [
        (target_id: "T1", position_m: (8000.0, 8000.0), attack_radius_m: 1000.0, rendezvous: [
            (uav_id: "U1", position_m: (8000.0, 7500.0), attack_heading_rad: 1.0),
        ]),
    ],
    threats: [
        Circle(center_m: (5000.0, 5000.0), radius_m: 1000.0),
        Polygon(vertices_m: [(4000.0, 8500.0), (5000.0, 8500.0), (5000.0, 9500.0)]),
    ],
)"#;

    fn problems(text: &str) -> Vec<Problem> {
        parse_str(text, "t.ron")
            .unwrap()
            .validate()
            .unwrap_err()
            .problems
    }

    #[test]
    fn small_scenario_is_valid_and_converted_to_radians() {
        let v = parse_str(SMALL, "t.ron").unwrap().validate().unwrap();
        let u = &v.uavs()[0];
        assert!((u.start.heading_rad - 45f64.to_radians()).abs() < 1e-15);
        assert_eq!(u.goal.heading_rad, 1.0);
        assert_eq!(u.goal.position, Point2::new(8000.0, 7500.0));
        assert_eq!(u.target_id, "T1");
        assert_eq!(u.safety_radius_m, 0.0);
        assert_eq!(v.targets()[0].uav_indices, vec![0]);
        assert_eq!(v.threats().len(), 2);
        assert_eq!(v.threats_for(0).unwrap().len(), 2);
    }

    #[test]
    fn each_uav_has_its_threats_inflated_by_its_safety_radius() {
        let text = SMALL.replace(
            "turn_rate_radps: 0.1)",
            "turn_rate_radps: 0.1, safety_radius_m: 250.0)",
        );
        let v = parse_str(&text, "t.ron").unwrap().validate().unwrap();
        let field = v.uavs()[0].threat_field();
        assert_eq!(field.len(), 2);
        for (inflated, base) in field.threats().iter().zip(v.threats()) {
            assert_eq!(inflated, &base.with_margin(250.0).unwrap());
        }
        assert_eq!(v.threats_for(0), Some(field.threats()));
        // 100 m outside the circle of radius 1000 m: inside its 250 m margin only.
        let near = Point2::new(6100.0, 5000.0);
        assert!(field.contains(near));
        assert!(!v.threat_field().contains(near));
        // Without a safety radius the field is the threats themselves.
        let plain = parse_str(SMALL, "t.ron").unwrap().validate().unwrap();
        assert_eq!(plain.uavs()[0].threat_field().threats(), plain.threats());
    }

    #[test]
    fn empty_uav_and_target_lists_are_problems() {
        let text = SMALL
            .replace(
                r#"        (uav_id: "U1", start: (position_m: (1000.0, 1000.0), heading_deg: 45.0),
         speed_range_mps: (50.0, 70.0), turn_rate_radps: 0.1),
"#,
                "",
            )
            .replace(
                r#"        (target_id: "T1", position_m: (8000.0, 8000.0), attack_radius_m: 1000.0, rendezvous: [
            (uav_id: "U1", position_m: (8000.0, 7500.0), attack_heading_rad: 1.0),
        ]),
"#,
                "",
            );
        let p = problems(&text);
        let kinds: Vec<&ProblemKind> = p.iter().map(|p| &p.kind).collect();
        assert!(
            kinds.contains(&&ProblemKind::Empty { what: "UAV" }),
            "{p:?}"
        );
        assert!(
            kinds.contains(&&ProblemKind::Empty { what: "target" }),
            "{p:?}"
        );
    }

    #[test]
    fn negative_safety_radius_is_a_problem() {
        let text = SMALL.replace(
            "turn_rate_radps: 0.1)",
            "turn_rate_radps: 0.1, safety_radius_m: -1.0)",
        );
        let p = problems(&text);
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].field_path, "uavs[0].safety_radius_m");
        assert_eq!(
            p[0].kind,
            ProblemKind::Negative {
                value: -1.0,
                unit: "m"
            }
        );
    }

    #[test]
    fn a_point_on_a_threat_boundary_is_outside() {
        // Threat regions are open (sead-geom): a start exactly on the circle is allowed.
        let text = SMALL.replace("(1000.0, 1000.0)", "(4000.0, 5000.0)");
        parse_str(&text, "t.ron").unwrap().validate().unwrap();
    }

    #[test]
    fn problems_name_the_threat_and_carry_its_error() {
        let text = SMALL
            .replace("(8000.0, 7500.0)", "(5100.0, 5100.0)")
            .replace("attack_radius_m: 1000.0", "attack_radius_m: 5000.0");
        let p = problems(&text);
        assert_eq!(p.len(), 1, "{p:?}");
        assert!(matches!(
            p[0].kind,
            ProblemKind::InsideThreat {
                threat_index: 0,
                threat_kind: "circle",
                ..
            }
        ));
        assert!(p[0].to_string().contains("threats[0] (circle)"));
    }

    #[test]
    fn every_number_of_a_threat_is_checked_for_finiteness() {
        let text = SMALL.replace("(5000.0, 9500.0)]", "(5000.0, inf)]");
        let p = problems(&text);
        assert_eq!(p.len(), 1, "{p:?}");
        // sead-geom names the field and the vertex; its message gives the value.
        assert_eq!(p[0].field_path, "threats[1].vertices_m[2]");
        assert_eq!(p[0].location.map(|l| l.line), Some(15));
        assert!(p[0].to_string().contains("got inf"), "{}", p[0]);
    }

    #[test]
    fn area_min_equal_to_max_is_empty() {
        let text = SMALL.replace("max_m: (10000.0, 10000.0)", "max_m: (0.0, 10000.0)");
        let p = problems(&text);
        assert!(matches!(p[0].kind, ProblemKind::EmptyArea { .. }), "{p:?}");
    }
}
