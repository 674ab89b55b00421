//! The sane range of every number of a scenario, in one table, and the checks that enforce
//! it.
//!
//! Each limit is what a real UAV, mission area or study can have, wide enough for any
//! realistic file and narrow enough that every stage stays bounded: the counts bound the
//! memory of the planners (population x waypoints, RRT trees) and the work of validation;
//! the lengths, speeds and times bound the flight times, so the number of loops of a
//! circling maneuver, the precision of its end point and the simulated samples stay
//! bounded too. A value outside its range is a validation problem naming the field, its
//! line and column, and the range. `docs/scenario.md` ("Limits") lists the same table; a
//! test checks that the two agree.

use super::checker::Checker;
use crate::error::ProblemKind;
use crate::scenario::{Scenario, ThreatSpec};

/// The allowed range of a real-valued field, both ends included.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RealLimit {
    /// The field (or group of fields) the limit applies to, as the docs name it.
    pub field: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Unit of `min` and `max`.
    pub unit: &'static str,
}

/// The allowed range of a count (a setting or the length of a list), both ends included.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CountLimit {
    /// The field (or list) the limit applies to, as the docs name it.
    pub field: &'static str,
    /// Smallest allowed value.
    pub min: u64,
    /// Largest allowed value.
    pub max: u64,
}

/// Every coordinate (area corners, starts, targets, rendezvous points, threat centres and
/// vertices): within 10 000 km of the local origin.
pub const COORDINATE_M: RealLimit = RealLimit {
    field: "every position (`*_m` coordinates)",
    min: -1.0e7,
    max: 1.0e7,
    unit: "m",
};
/// Each side of the mission area (`max_m - min_m`): at most 1 000 km.
pub const AREA_SIDE_M: RealLimit = RealLimit {
    field: "area side (`max_m - min_m`, each axis)",
    min: 0.0,
    max: 1.0e6,
    unit: "m",
};
/// `speed_range_mps`: from a slow quadcopter to Mach 3.
pub const SPEED_MPS: RealLimit = RealLimit {
    field: "uavs[].speed_range_mps",
    min: 1.0,
    max: 1000.0,
    unit: "m/s",
};
/// `turn_rate_radps`: a turn takes between 0.6 s and 100 min.
pub const TURN_RATE_RADPS: RealLimit = RealLimit {
    field: "uavs[].turn_rate_radps",
    min: 1.0e-3,
    max: 10.0,
    unit: "rad/s",
};
/// Safety radii (scenario default and per UAV) and the separation: up to 100 km.
pub const SAFETY_RADIUS_M: RealLimit = RealLimit {
    field: "safety_radius_m, uavs[].safety_radius_m, separation_m, separation_layers[].separation_m",
    min: 0.0,
    max: 1.0e5,
    unit: "m",
};
/// Every size: attack radii, threat radii, sides and semi-minor axes, RRT steps and goal
/// tolerance; at most 1 000 km.
pub const SIZE_M: RealLimit = RealLimit {
    field: "attack_radius_m, threat sizes, planner.rrt.*_m",
    min: 0.0,
    max: 1.0e6,
    unit: "m",
};
/// An ellipse's axis ratio sigma (> 1 is checked by sead-geom).
pub const AXIS_RATIO: RealLimit = RealLimit {
    field: "threats[].axis_ratio",
    min: 1.0,
    max: 1000.0,
    unit: "",
};
/// Headings and azimuths in degrees: two turns either way. Write an equivalent angle
/// instead of a larger one (a heading of 1e16 degrees has no exact meaning in f64 radians).
pub const ANGLE_DEG: RealLimit = RealLimit {
    field: "every `*_deg` heading or azimuth",
    min: -720.0,
    max: 720.0,
    unit: "deg",
};
/// Headings and azimuths in radians: two turns either way.
pub const ANGLE_RAD: RealLimit = RealLimit {
    field: "every `*_rad` heading or azimuth",
    min: -4.0 * std::f64::consts::PI,
    max: 4.0 * std::f64::consts::PI,
    unit: "rad",
};
/// Times of a mission (arrival offsets, a requested time on target, launch times): at most
/// one day. Longer schedules would ask for loops by the thousand and paths whose joins
/// rounding can no longer keep continuous.
pub const MISSION_TIME_S: RealLimit = RealLimit {
    field: "arrival.offsets_s, arrival.at_s, uavs[].start.time_s",
    min: 0.0,
    max: 86_400.0,
    unit: "s",
};
/// The origin's altitude and the UAVs' flight altitudes (which must also be positive).
pub const ALTITUDE_M: RealLimit = RealLimit {
    field: "origin.alt_m, default_altitude_m, uavs[].altitude_m",
    min: -1000.0,
    max: 100_000.0,
    unit: "m",
};
/// `--step-s`, the time step of the simulation and of `trajectory.csv`.
pub const SIMULATION_STEP_S: RealLimit = RealLimit {
    field: "--step-s",
    min: 1.0e-3,
    max: 3600.0,
    unit: "s",
};

/// `uavs`: the number of UAVs.
pub const UAVS: CountLimit = CountLimit {
    field: "uavs",
    min: 1,
    max: 256,
};
/// `targets`: the number of targets.
pub const TARGETS: CountLimit = CountLimit {
    field: "targets",
    min: 1,
    max: 256,
};
/// `threats`: the number of threats.
pub const THREATS: CountLimit = CountLimit {
    field: "threats",
    min: 0,
    max: 4096,
};
/// `targets[].rendezvous`: rendezvous points of one target.
pub const RENDEZVOUS: CountLimit = CountLimit {
    field: "targets[].rendezvous",
    min: 1,
    max: 256,
};
/// `threats[].vertices_m`: vertices of one polygon.
pub const VERTICES: CountLimit = CountLimit {
    field: "threats[].vertices_m",
    min: 3,
    max: 256,
};
/// `arrival.offsets_s`: entries of the offset map.
pub const OFFSETS: CountLimit = CountLimit {
    field: "arrival.offsets_s (entries)",
    min: 0,
    max: 256,
};
/// `planner.waypoints`: intermediate waypoints L of a swarm individual.
pub const WAYPOINTS: CountLimit = CountLimit {
    field: "planner.waypoints",
    min: 1,
    max: 64,
};
/// `planner.population` (and `--population`).
pub const POPULATION: CountLimit = CountLimit {
    field: "planner.population, --population",
    min: 2,
    max: 10_000,
};
/// `planner.iterations` (and `--iterations` for a swarm planner).
pub const ITERATIONS: CountLimit = CountLimit {
    field: "planner.iterations, --iterations",
    min: 1,
    max: 100_000,
};
/// `planner.rrt.iterations` (and `--iterations` for an RRT planner): at most this many
/// tree nodes.
pub const RRT_ITERATIONS: CountLimit = CountLimit {
    field: "planner.rrt.iterations, --iterations",
    min: 1,
    max: 1_000_000,
};

/// `separation_layers`: rules of one scenario (one per pair of the at most 256 layers is
/// more than any real fleet flies; 1 024 keeps validation's pair checks small).
pub const SEPARATION_LAYERS: CountLimit = CountLimit {
    field: "separation_layers",
    min: 0,
    max: 1024,
};

/// Every real-valued limit, in the order of the docs' table.
pub const REAL_LIMITS: [RealLimit; 12] = [
    COORDINATE_M,
    AREA_SIDE_M,
    SPEED_MPS,
    TURN_RATE_RADPS,
    SAFETY_RADIUS_M,
    SIZE_M,
    AXIS_RATIO,
    ANGLE_DEG,
    ANGLE_RAD,
    MISSION_TIME_S,
    ALTITUDE_M,
    SIMULATION_STEP_S,
];

/// Every count limit, in the order of the docs' table.
pub const COUNT_LIMITS: [CountLimit; 11] = [
    UAVS,
    TARGETS,
    THREATS,
    RENDEZVOUS,
    VERTICES,
    OFFSETS,
    WAYPOINTS,
    POPULATION,
    ITERATIONS,
    RRT_ITERATIONS,
    SEPARATION_LAYERS,
];

impl RealLimit {
    /// `value` lies in the range.
    pub fn contains(&self, value: f64) -> bool {
        (self.min..=self.max).contains(&value)
    }

    /// The problem for `value` outside the range.
    pub fn problem(&self, value: f64) -> ProblemKind {
        ProblemKind::OutOfRange {
            value,
            min: self.min,
            max: self.max,
            unit: self.unit,
        }
    }
}

impl CountLimit {
    /// `value` lies in the range.
    pub fn contains(&self, value: u64) -> bool {
        (self.min..=self.max).contains(&value)
    }

    /// The problem for `value` outside the range.
    pub fn problem(&self, value: u64) -> ProblemKind {
        ProblemKind::CountOutOfRange {
            value,
            min: self.min,
            max: self.max,
        }
    }
}

/// The limits as the Markdown table of `docs/scenario.md` ("Limits").
pub fn markdown_table() -> String {
    let mut out = String::from("| field | min | max | unit |\n|---|---|---|---|\n");
    for l in REAL_LIMITS {
        out.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            l.field, l.min, l.max, l.unit
        ));
    }
    for l in COUNT_LIMITS {
        out.push_str(&format!(
            "| {} | {} | {} | count |\n",
            l.field, l.min, l.max
        ));
    }
    out
}

impl Checker<'_> {
    /// Records a problem when finite `value` at `path` lies outside `limit`; returns whether
    /// it lies inside. Non-finite values are left to the finiteness checks.
    pub(super) fn within(&mut self, path: String, value: f64, limit: &RealLimit) -> bool {
        if !value.is_finite() || limit.contains(value) {
            return true;
        }
        self.push(path, limit.problem(value));
        false
    }

    /// [`Checker::within`] for both coordinates of a point at `path`.
    pub(super) fn coordinates_within(&mut self, path: &str, xy: [f64; 2]) -> bool {
        let x = self.within(format!("{path}[0]"), xy[0], &COORDINATE_M);
        let y = self.within(format!("{path}[1]"), xy[1], &COORDINATE_M);
        x && y
    }
}

/// The list lengths, checked before anything else so that no later step works through a
/// huge list; false when one is too long (validation then stops).
pub(super) fn check_list_lengths(s: &Scenario, cx: &mut Checker<'_>) -> bool {
    // Empty UAV and target lists are reported by their steps (with their own message).
    let too_long = |len: usize, limit: &CountLimit| len as u64 > limit.max;
    let mut ok = true;
    for (path, len, limit) in [
        ("uavs", s.uavs.len(), &UAVS),
        ("targets", s.targets.len(), &TARGETS),
        ("threats", s.threats.len(), &THREATS),
    ] {
        if too_long(len, limit) {
            cx.push(path.to_owned(), limit.problem(len as u64));
            ok = false;
        }
    }
    if let crate::scenario::ArrivalMode::Offsets { offsets_s }
    | crate::scenario::ArrivalMode::TimeOnTarget { offsets_s, .. } = &s.arrival
        && too_long(offsets_s.len(), &OFFSETS)
    {
        cx.push(
            "arrival.offsets_s".to_owned(),
            OFFSETS.problem(offsets_s.len() as u64),
        );
        ok = false;
    }
    if !ok {
        return false;
    }
    for (t, target) in s.targets.iter().enumerate() {
        if too_long(target.rendezvous.len(), &RENDEZVOUS) {
            cx.push(
                format!("targets[{t}].rendezvous"),
                RENDEZVOUS.problem(target.rendezvous.len() as u64),
            );
            ok = false;
        }
    }
    for (i, threat) in s.threats.iter().enumerate() {
        if let ThreatSpec::Polygon { vertices_m } = threat
            && too_long(vertices_m.len(), &VERTICES)
        {
            cx.push(
                format!("threats[{i}].vertices_m"),
                VERTICES.problem(vertices_m.len() as u64),
            );
            ok = false;
        }
    }
    ok
}

/// The numbers of one threat spec: coordinates, sizes, axis ratio and azimuth in range
/// (their sign, finiteness and shape are checked by sead-geom); false when one is out.
pub(super) fn check_threat_numbers(cx: &mut Checker<'_>, i: usize, spec: &ThreatSpec) -> bool {
    let path = format!("threats[{i}]");
    match spec {
        ThreatSpec::Circle { center_m, radius_m } => {
            let c = cx.coordinates_within(&format!("{path}.center_m"), *center_m);
            c & cx.within(format!("{path}.radius_m"), *radius_m, &SIZE_M)
        }
        ThreatSpec::Triangle {
            center_m,
            side_m,
            azimuth_rad,
        } => {
            let c = cx.coordinates_within(&format!("{path}.center_m"), *center_m);
            let s = cx.within(format!("{path}.side_m"), *side_m, &SIZE_M);
            c & s & azimuth_within(cx, &path, *azimuth_rad)
        }
        ThreatSpec::Ellipse {
            center_m,
            semi_minor_m,
            axis_ratio,
            azimuth_rad,
        } => {
            let c = cx.coordinates_within(&format!("{path}.center_m"), *center_m);
            let r = cx.within(format!("{path}.semi_minor_m"), *semi_minor_m, &SIZE_M);
            // sigma <= 1 has sead-geom's own message.
            let ratio = *axis_ratio <= 1.0
                || cx.within(format!("{path}.axis_ratio"), *axis_ratio, &AXIS_RATIO);
            c & r & ratio & azimuth_within(cx, &path, *azimuth_rad)
        }
        ThreatSpec::Polygon { vertices_m } => {
            let mut ok = true;
            for (k, v) in vertices_m.iter().enumerate() {
                ok &= cx.coordinates_within(&format!("{path}.vertices_m[{k}]"), *v);
            }
            ok
        }
    }
}

/// A threat's azimuth (read as radians) within two turns; reported in the unit the file
/// wrote it in (`azimuth_deg` is converted to radians when read).
fn azimuth_within(cx: &mut Checker<'_>, threat_path: &str, azimuth_rad: f64) -> bool {
    let deg_path = format!("{threat_path}.azimuth_deg");
    let written_in_degrees = cx.spans.is_some_and(|s| s.get(&deg_path).is_some());
    // A relative tolerance: 720 degrees converted to radians may round just past 4 pi.
    let bound = ANGLE_RAD.max * (1.0 + 1e-12);
    if !azimuth_rad.is_finite() || azimuth_rad.abs() <= bound {
        return true;
    }
    if written_in_degrees {
        cx.push(deg_path, ANGLE_DEG.problem(azimuth_rad.to_degrees()));
    } else {
        cx.push(
            format!("{threat_path}.azimuth_rad"),
            ANGLE_RAD.problem(azimuth_rad),
        );
    }
    false
}

/// The planner settings in range (after the minimum checks of the planner step).
pub(super) fn check_planner_limits(s: &Scenario, cx: &mut Checker<'_>) {
    let p = &s.planner;
    for (path, value, limit) in [
        ("planner.waypoints", p.waypoints, &WAYPOINTS),
        ("planner.population", p.population, &POPULATION),
        ("planner.iterations", p.iterations, &ITERATIONS),
        ("planner.rrt.iterations", p.rrt.iterations, &RRT_ITERATIONS),
    ] {
        // Values below the minimum are reported by the planner step.
        if u64::from(value) > limit.max {
            cx.push(path.to_owned(), limit.problem(value.into()));
        }
    }
    for (path, value) in [
        ("planner.rrt.step_m", p.rrt.step_m),
        ("planner.rrt.max_step_m", p.rrt.max_step_m),
        ("planner.rrt.goal_tolerance_m", p.rrt.goal_tolerance_m),
    ] {
        cx.within(path.to_owned(), value, &SIZE_M);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_limit_is_a_non_empty_range() {
        for l in REAL_LIMITS {
            assert!(l.min < l.max, "{l:?}");
        }
        for l in COUNT_LIMITS {
            assert!(l.min < l.max, "{l:?}");
        }
    }

    #[test]
    fn the_docs_list_the_same_table() {
        let docs = include_str!("../../../../../docs/scenario.md");
        let table = markdown_table();
        assert!(
            docs.contains(&table),
            "docs/scenario.md (Limits) must contain this table:\n{table}"
        );
    }
}
