//! A human-readable summary of a checked scenario: what `sead check` prints.

use std::fmt::{self, Write as _};

use sead_geom::ThreatKind;

use crate::scenario::{ArrivalMode, ValidScenario};

/// Counts of threats by shape.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ThreatCounts {
    /// Circles.
    pub circles: usize,
    /// Equilateral triangles.
    pub triangles: usize,
    /// Ellipses.
    pub ellipses: usize,
    /// Convex polygons.
    pub polygons: usize,
}

impl ThreatCounts {
    /// Counts the threats of `scenario` by shape.
    pub fn of(scenario: &ValidScenario) -> Self {
        let mut c = ThreatCounts::default();
        for t in scenario.threats() {
            match t.kind() {
                ThreatKind::Circle => c.circles += 1,
                ThreatKind::Triangle => c.triangles += 1,
                ThreatKind::Ellipse => c.ellipses += 1,
                ThreatKind::Polygon => c.polygons += 1,
            }
        }
        c
    }

    /// Total number of threats.
    pub fn total(&self) -> usize {
        self.circles + self.triangles + self.ellipses + self.polygons
    }
}

/// The summary of a checked scenario, displayed as a few lines of text.
///
/// ```
/// use sead_sim::scenario::{parse_str, PAPER_SEAD_RON};
/// use sead_sim::summary::Summary;
/// let valid = parse_str(PAPER_SEAD_RON, "paper-sead.ron").unwrap().validate().unwrap();
/// let text = Summary(&valid).to_string();
/// assert!(text.contains("8 UAVs"));
/// assert!(text.contains("20 threats"));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Summary<'a>(pub &'a ValidScenario);

impl fmt::Display for Summary<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = self.0;
        writeln!(f, "scenario {:?} ({})", s.name(), s.origin_name())?;
        if let Some(d) = s.description() {
            writeln!(f, "  {d}")?;
        }
        let a = s.area();
        writeln!(
            f,
            "area: [{}, {}] x [{}, {}] m ({:.1} km x {:.1} km)",
            a.min.x,
            a.max.x,
            a.min.y,
            a.max.y,
            a.width_m() / 1000.0,
            a.height_m() / 1000.0
        )?;
        if let Some(o) = s.origin() {
            writeln!(
                f,
                "origin: lat {} deg, lon {} deg, alt {} m",
                o.lat_deg, o.lon_deg, o.alt_m
            )?;
        }
        writeln!(f, "{}:", count(s.uavs().len(), "UAV", "UAVs"))?;
        writeln!(
            f,
            "  {:<6} {:>17} {:>11} {:>9} {:>9} {:>8}  {:<21} {:<21} target",
            "uav",
            "speed m/s",
            "omega rad/s",
            "r_min m",
            "r_max m",
            "safety m",
            "start (x, y) m, hdg",
            "goal (x, y) m, hdg"
        )?;
        for u in s.uavs() {
            let start = format!(
                "({:.0}, {:.0}) {:.0}°",
                u.start.position.x,
                u.start.position.y,
                u.start.heading_rad.to_degrees()
            );
            let goal = format!(
                "({:.0}, {:.0}) {:.0}°",
                u.goal.position.x,
                u.goal.position.y,
                u.goal.heading_rad.to_degrees()
            );
            writeln!(
                f,
                "  {:<6} {:>7.1} - {:>7.1} {:>11.5} {:>9.1} {:>9.1} {:>8.1}  {:<21} {:<21} {}",
                u.uav_id,
                u.airframe.min_speed_mps(),
                u.airframe.max_speed_mps(),
                u.airframe.turn_rate_radps(),
                u.airframe.r_min_m(),
                u.airframe.r_max_m(),
                u.safety_radius_m,
                start,
                goal,
                u.target_id
            )?;
            if u.launch_s != 0.0 {
                writeln!(f, "         launched at {} s", u.launch_s)?;
            }
        }
        writeln!(f, "{}:", count(s.targets().len(), "target", "targets"))?;
        for t in s.targets() {
            let uavs: Vec<&str> = t
                .uav_indices
                .iter()
                .filter_map(|&i| s.uavs().get(i).map(|u| u.uav_id.as_str()))
                .collect();
            writeln!(
                f,
                "  {:<6} at ({:.0}, {:.0}) m, attack radius {:.0} m, attacked by {}",
                t.target_id,
                t.position.x,
                t.position.y,
                t.attack_radius_m,
                uavs.join(", ")
            )?;
        }
        let c = ThreatCounts::of(s);
        writeln!(
            f,
            "{}: {}, {}, {}, {}",
            count(c.total(), "threat", "threats"),
            count(c.circles, "circle", "circles"),
            count(c.triangles, "triangle", "triangles"),
            count(c.ellipses, "ellipse", "ellipses"),
            count(c.polygons, "polygon", "polygons"),
        )?;
        write_settings(f, s)
    }
}

/// The planner, separation and arrival lines of [`Summary`].
fn write_settings(f: &mut fmt::Formatter<'_>, s: &ValidScenario) -> fmt::Result {
    let p = s.planner();
    let mut planner = format!("planner: {}", p.method.name());
    if p.method.is_swarm() {
        let _ = write!(
            planner,
            ", {} waypoints, population {}, {} iterations",
            p.waypoints, p.population, p.iterations
        );
    } else {
        let _ = write!(
            planner,
            ", step {} m (max {} m), {} iterations, goal tolerance {} m",
            p.rrt.step_m, p.rrt.max_step_m, p.rrt.iterations, p.rrt.goal_tolerance_m
        );
    }
    let _ = write!(planner, ", seed {}", p.seed);
    writeln!(f, "{planner}")?;
    // Shown only with layer rules, so that other summaries read as before.
    if !s.separation_layers().is_empty() {
        let layers: Vec<String> = s
            .separation_layers()
            .iter()
            .map(|l| {
                format!(
                    "{} m / {} m: {} m",
                    l.altitudes_m[0], l.altitudes_m[1], l.separation_m
                )
            })
            .collect();
        writeln!(
            f,
            "separation: {} m; altitude layers {}",
            s.separation_m(),
            layers.join(", ")
        )?;
    }
    // Shown only when set, so that other summaries read as before.
    if s.earliest_arrival() {
        writeln!(
            f,
            "earliest arrival: the common arrival is never delayed to separate UAVs"
        )?;
    }
    match s.arrival() {
        ArrivalMode::Simultaneous => writeln!(f, "arrival: simultaneous"),
        ArrivalMode::Offsets { .. } => {
            let offsets: Vec<String> = s
                .uavs()
                .iter()
                .map(|u| format!("{} +{} s", u.uav_id, u.arrival_offset_s))
                .collect();
            writeln!(f, "arrival: offsets {}", offsets.join(", "))
        }
        ArrivalMode::TimeOnTarget { at_s, .. } => {
            let offsets: Vec<String> = s
                .uavs()
                .iter()
                .filter(|u| u.arrival_offset_s != 0.0)
                .map(|u| format!("{} +{} s", u.uav_id, u.arrival_offset_s))
                .collect();
            if offsets.is_empty() {
                writeln!(f, "arrival: time on target {at_s} s")
            } else {
                writeln!(
                    f,
                    "arrival: time on target {at_s} s, offsets {}",
                    offsets.join(", ")
                )
            }
        }
    }
}

/// `n` and the noun in the number it takes: `1 UAV`, `0 UAVs`, `8 UAVs`.
pub fn count(n: usize, singular: &str, plural: &str) -> String {
    format!("{n} {}", if n == 1 { singular } else { plural })
}

/// Seconds as a person reads them: `0`, `0.012`, or `1.8e-12` for what is below a
/// millisecond.
pub fn seconds_text(value_s: f64) -> String {
    if value_s == 0.0 {
        "0".to_owned()
    } else if value_s.abs() >= 1e-3 {
        format!("{value_s:.3}")
    } else {
        format!("{value_s:.1e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seconds_read_as_numbers() {
        assert_eq!(seconds_text(0.0), "0");
        assert_eq!(seconds_text(0.0123), "0.012");
        assert_eq!(seconds_text(1.8e-12), "1.8e-12");
    }

    #[test]
    fn counts_take_the_right_number() {
        assert_eq!(count(1, "UAV", "UAVs"), "1 UAV");
        assert_eq!(count(0, "UAV", "UAVs"), "0 UAVs");
        assert_eq!(count(8, "threat", "threats"), "8 threats");
    }
}
