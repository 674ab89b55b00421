//! The mission plan as text: what `sead plan` prints.

use std::fmt;

use sead_rendezvous::{CLOSEST_APPROACH_TOLERANCE_M, Maneuver, Schedule};

use super::MissionPlan;
use crate::summary::seconds_text;

impl fmt::Display for MissionPlan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "Mission plan: {}", self.scenario_name)?;
        writeln!(
            f,
            "ETA (common reference time): {:.3} s",
            self.schedule.reference_s
        )?;
        writeln!(f)?;
        writeln!(
            f,
            "| UAV | planner | nodes | polyline km | DPL km | maneuver | flown km | speed m/s | arrival s | ETA error s | verified |"
        )?;
        writeln!(f, "|---|---|---|---|---|---|---|---|---|---|---|")?;
        for ((p, s), c) in self.paths.iter().zip(&self.schedule.uavs).zip(&self.checks) {
            let speed = if s.profile.sections().len() > 1 {
                format!(
                    "{:.2}-{:.2}",
                    s.profile.min_speed_mps(),
                    s.profile.max_speed_mps()
                )
            } else {
                format!("{:.2}", s.speed_mps)
            };
            writeln!(
                f,
                "| {} | {} | {} | {:.3} | {:.3} | {} | {:.3} | {speed} | {:.3} | {} | {} |",
                p.uav_id,
                p.planner,
                p.waypoints.len(),
                p.polyline_length_m / 1000.0,
                p.chain.length_m() / 1000.0,
                maneuver_text(&s.maneuver),
                s.path.length_m() / 1000.0,
                s.arrival_s,
                seconds_text(s.eta_error_s),
                if c.passed() { "yes" } else { "NO" },
            )?;
        }
        for failure in &self.failures {
            writeln!(
                f,
                "| {} | FAILED ({}) | - | - | - | - | - | - | - | - | NO |",
                failure.uav_id,
                failure.stage.name()
            )?;
        }
        timing_table(f, &self.schedule)?;
        writeln!(f)?;
        let cut: Vec<&str> = self
            .paths
            .iter()
            .filter(|p| p.stats.deadline_reached())
            .map(|p| p.uav_id.as_str())
            .collect();
        if !cut.is_empty() {
            writeln!(
                f,
                "Planning deadline reached: the paths of {} are the best found by then.",
                cut.join(", ")
            )?;
            writeln!(f)?;
        }
        self.fmt_simulation(f)?;
        self.fmt_separation(f)?;
        for failure in &self.failures {
            writeln!(
                f,
                "UAV {} not planned ({}): {}",
                failure.uav_id,
                failure.stage.name(),
                error_chain(&failure.error)
            )?;
        }
        writeln!(
            f,
            "Verification: {}",
            if self.verified() {
                "every path is continuous, threat-free (exact), flyable at its speeds, arrives \
                 on time, and keeps the separation"
            } else if self.is_partial() {
                "INCOMPLETE (see above)"
            } else {
                "FAILED (see the table)"
            }
        )
    }
}

impl MissionPlan {
    fn fmt_simulation(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let sim = &self.simulation;
        let inside: usize = sim.flights.iter().map(|fl| fl.samples_in_threat).sum();
        let samples: usize = sim.flights.iter().map(|fl| fl.samples).sum();
        let min_clear = sim
            .flights
            .iter()
            .map(|fl| fl.min_clearance_m)
            .fold(f64::INFINITY, f64::min);
        let clearance = if min_clear.is_finite() {
            format!("smallest clearance {min_clear:.1} m")
        } else {
            "no threats".to_owned()
        };
        writeln!(
            f,
            "Simulation: {samples} samples at {} s, {inside} inside a threat, {clearance}",
            sim.step_s
        )?;
        let mut header = false;
        for check in &self.checks {
            let Some(c) = check.min_clearance else {
                continue;
            };
            if !header {
                writeln!(
                    f,
                    "Smallest clearance to a threat (inflated by the safety radius; exact, from the flown segments and arcs):"
                )?;
                header = true;
            }
            writeln!(
                f,
                "  {}: {:.1} m at ({:.0}, {:.0}) m, t = {:.1} s",
                check.uav_id, c.clearance_m, c.point.x, c.point.y, check.min_clearance_time_s
            )?;
        }
        Ok(())
    }

    fn fmt_separation(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let sep = &self.separation;
        if let Some(c) = sep.closest() {
            writeln!(
                f,
                "Closest approach between UAVs: {:.1} m ({} and {} at t = {:.1} s; exact within {} m), separation {} m {}",
                c.approach.distance_m,
                c.uav_a,
                c.uav_b,
                c.approach.time_s,
                CLOSEST_APPROACH_TOLERANCE_M,
                c.separation_m,
                if sep.held() { "kept" } else { "NOT kept" }
            )?;
        }
        if let Some(d) = &sep.arrival_delay {
            writeln!(f, "Separation: {}", d.action())?;
        }
        for r in &sep.resolved {
            writeln!(
                f,
                "Conflict {} and {}: {:.1} m at t = {:.1} s (separation {} m), resolved: {}: now {:.1} m apart",
                r.conflict.uav_a,
                r.conflict.uav_b,
                r.conflict.approach.distance_m,
                r.conflict.approach.time_s,
                r.conflict.separation_m,
                r.action(),
                r.after_m
            )?;
        }
        for e in &sep.unresolved {
            writeln!(f, "Conflict NOT resolved: {e}")?;
        }
        Ok(())
    }
}

/// An error and its causes on one line.
pub(crate) fn error_chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(cause) = source {
        text.push_str(&format!(": {cause}"));
        source = cause.source();
    }
    text
}

/// Launch and own arrival times against the reference, when some UAV launches late or
/// arrives at an offset (nothing otherwise, so the paper's table stays as it is).
fn timing_table(f: &mut fmt::Formatter<'_>, schedule: &Schedule) -> fmt::Result {
    let reference_s = schedule.reference_s;
    if schedule
        .uavs
        .iter()
        .all(|u| u.launch_s == 0.0 && u.target_arrival_s == reference_s)
    {
        return Ok(());
    }
    writeln!(f)?;
    writeln!(
        f,
        "| UAV | launch s | own arrival s | after reference s | flight time s |"
    )?;
    writeln!(f, "|---|---|---|---|---|")?;
    for u in &schedule.uavs {
        writeln!(
            f,
            "| {} | {:.3} | {:.3} | {:+.3} | {:.3} |",
            u.uav_id,
            u.launch_s,
            u.arrival_s,
            u.target_arrival_s - reference_s,
            u.arrival_s - u.launch_s
        )?;
    }
    Ok(())
}

fn maneuver_text(m: &Maneuver) -> String {
    match m {
        Maneuver::SpeedControl { .. } => "speed".to_owned(),
        Maneuver::Circling {
            loops, radius_m, ..
        } => {
            format!("circling x{loops} (r {:.0} m)", radius_m)
        }
        Maneuver::Detour { extra_length_m, .. } => {
            format!("detour +{:.3} km", extra_length_m / 1000.0)
        }
    }
}
