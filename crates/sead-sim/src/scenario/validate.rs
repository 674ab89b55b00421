//! Validation: a parsed [`Scenario`] becomes a checked [`ValidScenario`], or every problem
//! is reported with its field path and location.

use std::collections::HashMap;

use sead_geom::{GeomError, Point2, Pose2, Threat, ThreatSpec};

use super::spans::join_field;
use super::{ArrivalMode, GeoOrigin, PlannerSettings, Scenario, SpanIndex};
use crate::error::{Problem, ProblemKind, ValidationErrors};

/// Tolerance for "a rendezvous point lies within the attack radius", metres.
const ATTACK_RADIUS_TOLERANCE_M: f64 = 1e-6;

/// The checked mission area, metres.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct ValidArea {
    /// Lower-left corner, metres.
    pub min: Point2,
    /// Upper-right corner, metres.
    pub max: Point2,
}

impl ValidArea {
    /// Width (x extent), metres.
    pub fn width_m(&self) -> f64 {
        self.max.x - self.min.x
    }

    /// Height (y extent), metres.
    pub fn height_m(&self) -> f64 {
        self.max.y - self.min.y
    }

    /// `p` lies inside the area or on its boundary.
    pub fn contains(&self, p: Point2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }
}

/// A checked UAV with its assignment: start and goal poses in radians, speed window and
/// turn radii (paper Sec. 2.4).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ValidUav {
    /// The UAV's id.
    pub uav_id: String,
    /// Position in [`ValidScenario::uavs`] (and in the file's `uavs` list).
    pub index: usize,
    /// Start pose: metres, heading radians counter-clockwise from +x.
    pub start: Pose2,
    /// Goal pose: the assigned rendezvous point and terminal attack heading (radians).
    pub goal: Pose2,
    /// The target this UAV attacks.
    pub target_id: String,
    /// Minimum speed v_min, m/s (> 0).
    pub speed_min_mps: f64,
    /// Maximum speed v_max, m/s (>= v_min).
    pub speed_max_mps: f64,
    /// Maximum turn rate omega, rad/s (> 0).
    pub turn_rate_radps: f64,
    /// Clearance kept from every threat, metres (0 when the file gives none).
    pub safety_radius_m: f64,
    /// Arrival offset after the common arrival time, seconds (0 for simultaneous arrival).
    pub arrival_offset_s: f64,
}

impl ValidUav {
    /// Turn radius at `speed_mps`: `v / omega`, metres (paper Eq. (2)).
    pub fn turn_radius_m(&self, speed_mps: f64) -> f64 {
        speed_mps / self.turn_rate_radps
    }

    /// Turn radius at v_max, metres: the radius Dubins paths are planned with (paper
    /// Sec. 6.2.4, "DPL is computed at the maximal flight speed").
    pub fn r_max_m(&self) -> f64 {
        self.turn_radius_m(self.speed_max_mps)
    }

    /// Turn radius at v_min, metres.
    pub fn r_min_m(&self) -> f64 {
        self.turn_radius_m(self.speed_min_mps)
    }

    /// Straight-line distance from start to goal, metres (a lower bound of any path).
    pub fn straight_distance_m(&self) -> f64 {
        self.start.position.distance(self.goal.position)
    }

    /// Shortest flight time over `distance_m`: `D / v_max`, seconds (paper Eq. (19)).
    pub fn min_flight_time_s(&self, distance_m: f64) -> f64 {
        distance_m / self.speed_max_mps
    }

    /// Longest flight time over `distance_m` without path control: `D / v_min`, seconds.
    pub fn max_flight_time_s(&self, distance_m: f64) -> f64 {
        distance_m / self.speed_min_mps
    }
}

/// A checked target.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ValidTarget {
    /// The target's id.
    pub target_id: String,
    /// Position, metres.
    pub position: Point2,
    /// Attack radius, metres (> 0).
    pub attack_radius_m: f64,
    /// Indices into [`ValidScenario::uavs`] of the UAVs attacking it, in file order.
    pub uav_indices: Vec<usize>,
}

/// A scenario that passed every check: the runtime data the planning pipeline needs.
///
/// Only [`Scenario::validate`] builds one, so downstream code may rely on: at least one UAV
/// and one target; ids unique; every UAV assigned to exactly one rendezvous point; all
/// numbers finite; sizes, speeds and turn rates positive; `v_min <= v_max`; every threat a
/// valid [`Threat`]; no start or goal inside any threat (inflated by the UAV's safety
/// radius); every start, goal and target inside the area.
#[derive(Clone, Debug)]
pub struct ValidScenario {
    name: String,
    description: Option<String>,
    origin_name: String,
    area: ValidArea,
    origin: Option<GeoOrigin>,
    uavs: Vec<ValidUav>,
    targets: Vec<ValidTarget>,
    threat_specs: Vec<ThreatSpec>,
    threats: Vec<Threat>,
    uav_threats: Vec<Vec<Threat>>,
    planner: PlannerSettings,
    arrival: ArrivalMode,
}

impl ValidScenario {
    /// The scenario's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The scenario's description, if any.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// Where the scenario came from (file name, or `<memory>`).
    pub fn origin_name(&self) -> &str {
        &self.origin_name
    }

    /// The mission area.
    pub fn area(&self) -> ValidArea {
        self.area
    }

    /// The geodetic origin, if given.
    pub fn origin(&self) -> Option<&GeoOrigin> {
        self.origin.as_ref()
    }

    /// The UAVs, in file order.
    pub fn uavs(&self) -> &[ValidUav] {
        &self.uavs
    }

    /// The UAV with id `uav_id`.
    pub fn uav(&self, uav_id: &str) -> Option<&ValidUav> {
        self.uavs.iter().find(|u| u.uav_id == uav_id)
    }

    /// The targets, in file order.
    pub fn targets(&self) -> &[ValidTarget] {
        &self.targets
    }

    /// The threats as written (in file order).
    pub fn threat_specs(&self) -> &[ThreatSpec] {
        &self.threat_specs
    }

    /// The threats as runtime shapes, without margin (same order as the specs).
    pub fn threats(&self) -> &[Threat] {
        &self.threats
    }

    /// The threats inflated by UAV `uav_index`'s safety radius (the base threats when it
    /// has none), or `None` for an index out of range.
    pub fn threats_for(&self, uav_index: usize) -> Option<&[Threat]> {
        self.uav_threats.get(uav_index).map(Vec::as_slice)
    }

    /// The planner settings (checked: counts and steps positive).
    pub fn planner(&self) -> &PlannerSettings {
        &self.planner
    }

    /// The arrival mode (checked: offsets name known UAVs, finite and >= 0).
    pub fn arrival(&self) -> &ArrivalMode {
        &self.arrival
    }
}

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

struct Checker<'a> {
    origin_name: String,
    spans: Option<&'a SpanIndex>,
    problems: Vec<Problem>,
}

impl Checker<'_> {
    fn push(&mut self, field_path: String, kind: ProblemKind) {
        let location = self.spans.and_then(|s| s.nearest(&field_path));
        self.problems.push(Problem {
            origin_name: self.origin_name.clone(),
            field_path,
            location,
            kind,
        });
    }

    fn finite(&mut self, path: String, value: f64) -> Option<f64> {
        if value.is_finite() {
            Some(value)
        } else {
            self.push(path, ProblemKind::NotFinite { value });
            None
        }
    }

    fn positive(&mut self, path: String, value: f64, unit: &'static str) -> Option<f64> {
        let value = self.finite(path.clone(), value)?;
        if value > 0.0 {
            Some(value)
        } else {
            self.push(path, ProblemKind::NotPositive { value, unit });
            None
        }
    }

    fn non_negative(&mut self, path: String, value: f64, unit: &'static str) -> Option<f64> {
        let value = self.finite(path.clone(), value)?;
        if value >= 0.0 {
            Some(value)
        } else {
            self.push(path, ProblemKind::Negative { value, unit });
            None
        }
    }

    fn point(&mut self, path: &str, xy: [f64; 2]) -> Option<Point2> {
        let x = self.finite(format!("{path}[0]"), xy[0]);
        let y = self.finite(format!("{path}[1]"), xy[1]);
        Some(Point2::new(x?, y?))
    }

    fn in_area(&mut self, path: &str, p: Point2, area: Option<ValidArea>) -> bool {
        match area {
            Some(a) if !a.contains(p) => {
                self.push(
                    path.to_owned(),
                    ProblemKind::OutsideArea {
                        x_m: p.x,
                        y_m: p.y,
                        min_x_m: a.min.x,
                        max_x_m: a.max.x,
                        min_y_m: a.min.y,
                        max_y_m: a.max.y,
                    },
                );
                false
            }
            _ => true,
        }
    }

    /// A heading given as `<name>_deg` or `<name>_rad` (exactly one), in radians.
    fn heading(
        &mut self,
        path: &str,
        name: &'static str,
        deg: Option<f64>,
        rad: Option<f64>,
    ) -> Option<f64> {
        match (deg, rad) {
            (Some(d), None) => self
                .finite(join_field(path, &format!("{name}_deg")), d)
                .map(f64::to_radians),
            (None, Some(r)) => self.finite(join_field(path, &format!("{name}_rad")), r),
            (None, None) => {
                self.push(path.to_owned(), ProblemKind::HeadingMissing { name });
                None
            }
            (Some(_), Some(_)) => {
                self.push(
                    join_field(path, &format!("{name}_rad")),
                    ProblemKind::HeadingTwice { name },
                );
                None
            }
        }
    }

    fn at_least(&mut self, path: &str, value: u64, min: u64) {
        if value < min {
            self.push(path.to_owned(), ProblemKind::TooSmall { value, min });
        }
    }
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
fn check_outside_threats(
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

struct UavDraft {
    start: Option<Pose2>,
    speed: Option<(f64, f64)>,
    turn_rate_radps: Option<f64>,
    safety_radius_m: Option<f64>,
    /// (target index, goal pose, field path of the rendezvous entry)
    assignment: Option<(usize, Option<Pose2>, String)>,
}

#[allow(clippy::too_many_lines)]
fn build(s: &Scenario, cx: &mut Checker<'_>) -> Option<ValidScenario> {
    // Area.
    let area = {
        let min = cx.point("area.min_m", s.area.min_m);
        let max = cx.point("area.max_m", s.area.max_m);
        match (min, max) {
            (Some(min), Some(max)) if max.x > min.x && max.y > min.y => {
                Some(ValidArea { min, max })
            }
            (Some(_), Some(_)) => {
                cx.push(
                    "area.max_m".into(),
                    ProblemKind::EmptyArea {
                        min_m: s.area.min_m,
                        max_m: s.area.max_m,
                    },
                );
                None
            }
            _ => None,
        }
    };

    // Geodetic origin.
    if let Some(o) = &s.origin {
        for (path, value, min, max) in [
            ("origin.lat_deg", o.lat_deg, -90.0, 90.0),
            ("origin.lon_deg", o.lon_deg, -180.0, 180.0),
        ] {
            if let Some(v) = cx.finite(path.into(), value)
                && !(min..=max).contains(&v)
            {
                cx.push(
                    path.into(),
                    ProblemKind::OutOfRange {
                        value: v,
                        min,
                        max,
                        unit: "deg",
                    },
                );
            }
        }
        cx.finite("origin.alt_m".into(), o.alt_m);
    }

    // UAVs.
    if s.uavs.is_empty() {
        cx.push("uavs".into(), ProblemKind::Empty { what: "UAV" });
    }
    let mut uav_by_id: HashMap<&str, usize> = HashMap::new();
    let mut drafts = Vec::with_capacity(s.uavs.len());
    for (i, u) in s.uavs.iter().enumerate() {
        let path = format!("uavs[{i}]");
        if let Some(&first) = uav_by_id.get(u.uav_id.as_str()) {
            cx.push(
                format!("{path}.uav_id"),
                ProblemKind::DuplicateId {
                    what: "UAV",
                    id: u.uav_id.clone(),
                    first_path: format!("uavs[{first}].uav_id"),
                },
            );
        } else {
            uav_by_id.insert(&u.uav_id, i);
        }
        let pos_path = format!("{path}.start.position_m");
        let position = cx.point(&pos_path, u.start.position_m);
        if let Some(p) = position {
            cx.in_area(&pos_path, p, area);
        }
        let heading = cx.heading(
            &format!("{path}.start"),
            "heading",
            u.start.heading_deg,
            u.start.heading_rad,
        );
        let speed_path = format!("{path}.speed_range_mps");
        let v_min = cx.positive(format!("{speed_path}[0]"), u.speed_range_mps[0], "m/s");
        let v_max = cx.positive(format!("{speed_path}[1]"), u.speed_range_mps[1], "m/s");
        let speed = match (v_min, v_max) {
            (Some(lo), Some(hi)) if lo <= hi => Some((lo, hi)),
            (Some(lo), Some(hi)) => {
                cx.push(
                    speed_path,
                    ProblemKind::SpeedRangeReversed {
                        v_min_mps: lo,
                        v_max_mps: hi,
                    },
                );
                None
            }
            _ => None,
        };
        let turn_rate_radps = cx.positive(
            format!("{path}.turn_rate_radps"),
            u.turn_rate_radps,
            "rad/s",
        );
        let safety_radius_m = match u.safety_radius_m {
            Some(r) => cx.non_negative(format!("{path}.safety_radius_m"), r, "m"),
            None => Some(0.0),
        };
        drafts.push(UavDraft {
            start: position.zip(heading).map(|(p, h)| Pose2::at(p, h)),
            speed,
            turn_rate_radps,
            safety_radius_m,
            assignment: None,
        });
    }

    // Threats.
    let threats: Vec<Option<Threat>> = s
        .threats
        .iter()
        .enumerate()
        .map(|(i, spec)| check_threat(cx, i, spec))
        .collect();

    // Targets and rendezvous points.
    if s.targets.is_empty() {
        cx.push("targets".into(), ProblemKind::Empty { what: "target" });
    }
    let mut known: Vec<&str> = Vec::with_capacity(s.uavs.len());
    for u in &s.uavs {
        if !known.contains(&u.uav_id.as_str()) {
            known.push(&u.uav_id);
        }
    }
    let known_uavs = known.join(", ");
    let mut target_by_id: HashMap<&str, usize> = HashMap::new();
    let mut targets = Vec::with_capacity(s.targets.len());
    for (t, target) in s.targets.iter().enumerate() {
        let path = format!("targets[{t}]");
        if let Some(&first) = target_by_id.get(target.target_id.as_str()) {
            cx.push(
                format!("{path}.target_id"),
                ProblemKind::DuplicateId {
                    what: "target",
                    id: target.target_id.clone(),
                    first_path: format!("targets[{first}].target_id"),
                },
            );
        } else {
            target_by_id.insert(&target.target_id, t);
        }
        let pos_path = format!("{path}.position_m");
        let position = cx.point(&pos_path, target.position_m);
        if let Some(p) = position {
            cx.in_area(&pos_path, p, area);
        }
        let attack_radius_m = cx.positive(
            format!("{path}.attack_radius_m"),
            target.attack_radius_m,
            "m",
        );
        if target.rendezvous.is_empty() {
            cx.push(
                format!("{path}.rendezvous"),
                ProblemKind::NoRendezvous {
                    target_id: target.target_id.clone(),
                },
            );
        }
        let mut uav_indices = Vec::new();
        for (k, rv) in target.rendezvous.iter().enumerate() {
            let rv_path = format!("{path}.rendezvous[{k}]");
            let rv_pos_path = format!("{rv_path}.position_m");
            let rv_pos = cx.point(&rv_pos_path, rv.position_m);
            let mut rv_in_area = true;
            if let Some(p) = rv_pos {
                rv_in_area = cx.in_area(&rv_pos_path, p, area);
                if let (Some(c), Some(r)) = (position, attack_radius_m) {
                    let d = c.distance(p);
                    if d > r + ATTACK_RADIUS_TOLERANCE_M {
                        cx.push(
                            rv_pos_path.clone(),
                            ProblemKind::BeyondAttackRadius {
                                target_id: target.target_id.clone(),
                                distance_m: d,
                                attack_radius_m: r,
                            },
                        );
                    }
                }
            }
            let heading = cx.heading(
                &rv_path,
                "attack_heading",
                rv.attack_heading_deg,
                rv.attack_heading_rad,
            );
            let goal = rv_pos.zip(heading).map(|(p, h)| Pose2::at(p, h));
            match uav_by_id.get(rv.uav_id.as_str()) {
                None => cx.push(
                    format!("{rv_path}.uav_id"),
                    ProblemKind::UnknownUav {
                        uav_id: rv.uav_id.clone(),
                        known: known_uavs.clone(),
                    },
                ),
                Some(&u) => {
                    uav_indices.push(u);
                    if let Some(draft) = drafts.get_mut(u) {
                        if let Some((_, _, first_path)) = &draft.assignment {
                            let first_path = first_path.clone();
                            cx.push(
                                format!("{rv_path}.uav_id"),
                                ProblemKind::UavAssignedTwice {
                                    uav_id: rv.uav_id.clone(),
                                    first_path,
                                },
                            );
                        } else {
                            draft.assignment = Some((t, goal, format!("{rv_path}.uav_id")));
                        }
                        if let (Some(p), true) = (rv_pos, rv_in_area) {
                            let margin = draft.safety_radius_m.unwrap_or(0.0);
                            check_outside_threats(
                                cx,
                                &rv_pos_path,
                                "rendezvous point",
                                p,
                                margin,
                                &threats,
                            );
                        }
                    }
                }
            }
        }
        targets.push((position, attack_radius_m, uav_indices));
    }

    // Every UAV assigned; starts outside threats.
    for (i, (u, draft)) in s.uavs.iter().zip(&drafts).enumerate() {
        if draft.assignment.is_none() {
            cx.push(
                format!("uavs[{i}].uav_id"),
                ProblemKind::UavUnassigned {
                    uav_id: u.uav_id.clone(),
                },
            );
        }
        if let Some(start) = draft.start
            && area.is_none_or(|a| a.contains(start.position))
        {
            let margin = draft.safety_radius_m.unwrap_or(0.0);
            check_outside_threats(
                cx,
                &format!("uavs[{i}].start.position_m"),
                "start",
                start.position,
                margin,
                &threats,
            );
        }
    }

    // Planner settings.
    let p = &s.planner;
    cx.at_least("planner.waypoints", p.waypoints.into(), 1);
    cx.at_least("planner.population", p.population.into(), 2);
    cx.at_least("planner.iterations", p.iterations.into(), 1);
    cx.at_least("planner.rrt.iterations", p.rrt.iterations.into(), 1);
    let step = cx.positive("planner.rrt.step_m".into(), p.rrt.step_m, "m");
    let max_step = cx.positive("planner.rrt.max_step_m".into(), p.rrt.max_step_m, "m");
    if let (Some(step_m), Some(max_step_m)) = (step, max_step)
        && max_step_m < step_m
    {
        cx.push(
            "planner.rrt.max_step_m".into(),
            ProblemKind::StepRangeReversed { step_m, max_step_m },
        );
    }
    cx.positive(
        "planner.rrt.goal_tolerance_m".into(),
        p.rrt.goal_tolerance_m,
        "m",
    );

    // Arrival offsets.
    let mut offsets = vec![0.0; s.uavs.len()];
    if let ArrivalMode::Offsets { offsets_s } = &s.arrival {
        for (uav_id, &value) in offsets_s {
            let path = format!("arrival.offsets_s.{uav_id}");
            let v = cx.non_negative(path.clone(), value, "s");
            match uav_by_id.get(uav_id.as_str()) {
                None => cx.push(
                    path,
                    ProblemKind::UnknownUav {
                        uav_id: uav_id.clone(),
                        known: known_uavs.clone(),
                    },
                ),
                Some(&u) => {
                    if let (Some(v), Some(slot)) = (v, offsets.get_mut(u)) {
                        *slot = v;
                    }
                }
            }
        }
    }

    if !cx.problems.is_empty() {
        return None;
    }

    // Everything checked: assemble. Any `None` left here would be a bug in the checks
    // above, reported as no result rather than a panic.
    let area = area?;
    let threats: Vec<Threat> = threats.into_iter().collect::<Option<_>>()?;
    let mut uavs = Vec::with_capacity(drafts.len());
    let mut uav_threats = Vec::with_capacity(drafts.len());
    for (i, (u, d)) in s.uavs.iter().zip(drafts).enumerate() {
        let (target_index, goal, _) = d.assignment?;
        let (speed_min_mps, speed_max_mps) = d.speed?;
        let safety_radius_m = d.safety_radius_m?;
        let inflated = if safety_radius_m > 0.0 {
            threats
                .iter()
                .map(|t| t.with_margin(safety_radius_m).ok())
                .collect::<Option<Vec<_>>>()?
        } else {
            threats.clone()
        };
        uav_threats.push(inflated);
        uavs.push(ValidUav {
            uav_id: u.uav_id.clone(),
            index: i,
            start: d.start?,
            goal: goal?,
            target_id: s.targets.get(target_index)?.target_id.clone(),
            speed_min_mps,
            speed_max_mps,
            turn_rate_radps: d.turn_rate_radps?,
            safety_radius_m,
            arrival_offset_s: offsets.get(i).copied().unwrap_or(0.0),
        });
    }
    let targets = s
        .targets
        .iter()
        .zip(targets)
        .map(|(t, (position, attack_radius_m, uav_indices))| {
            Some(ValidTarget {
                target_id: t.target_id.clone(),
                position: position?,
                attack_radius_m: attack_radius_m?,
                uav_indices,
            })
        })
        .collect::<Option<Vec<_>>>()?;
    Some(ValidScenario {
        name: s.name.clone(),
        description: s.description.clone(),
        origin_name: cx.origin_name.clone(),
        area,
        origin: s.origin.clone(),
        uavs,
        targets,
        threat_specs: s.threats.clone(),
        threats,
        uav_threats,
        planner: s.planner.clone(),
        arrival: s.arrival.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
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
        assert_eq!(p[0].field_path, "threats[1].vertices_m[2][1]");
        assert_eq!(p[0].location.map(|l| l.line), Some(15));
    }

    #[test]
    fn area_min_equal_to_max_is_empty() {
        let text = SMALL.replace("max_m: (10000.0, 10000.0)", "max_m: (0.0, 10000.0)");
        let p = problems(&text);
        assert!(matches!(p[0].kind, ProblemKind::EmptyArea { .. }), "{p:?}");
    }
}
