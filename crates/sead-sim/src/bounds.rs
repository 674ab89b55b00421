//! The threat-free bound of a checked scenario: what `sead bounds` prints (`sead plan` runs
//! the real pipeline, [`crate::pipeline`]).
//!
//! The bound is: per UAV the straight distance from start to rendezvous
//! point, the shortest Dubins path between the start pose and the goal pose (terminal attack
//! heading) at `r_max = v_max / omega` ignoring threats, the flight-time window
//! `[D / v_max, D / v_min]` over that Dubins length (paper Eq. (19)), and the common arrival
//! time those windows imply. A planned path around the threats is never shorter than the
//! threat-free Dubins path, so these lengths and times are lower bounds of the planned ones.

use std::fmt;

use sead_dubins::{DubinsError, DubinsPath};

use crate::scenario::ValidScenario;
use crate::summary::Summary;

/// One UAV's threat-free leg: distances and flight-time window.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ThreatFreeLeg {
    /// The UAV.
    pub uav_id: String,
    /// Straight distance start -> rendezvous point, metres.
    pub distance_m: f64,
    /// Length of the shortest Dubins path start pose -> goal pose at `r_max`, ignoring
    /// threats, metres (paper Sec. 3; >= `distance_m`).
    pub dubins_m: f64,
    /// Flight time over `dubins_m` at v_max, seconds (`T_min`, paper Eq. (19)).
    pub min_time_s: f64,
    /// Flight time over `dubins_m` at v_min, seconds (`T_max`).
    pub max_time_s: f64,
    /// Required arrival offset after the common time, seconds.
    pub arrival_offset_s: f64,
}

/// The threat-free bounds of a scenario (what `sead bounds` prints).
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct ThreatFreeBounds<'a> {
    /// The checked scenario.
    pub scenario: &'a ValidScenario,
    /// One leg per UAV, in scenario order.
    pub legs: Vec<ThreatFreeLeg>,
    /// The common arrival time if every path were its threat-free Dubins path: the largest
    /// `T_min - offset` (paper Eq. (19)), seconds.
    pub eta_s: f64,
}

impl ThreatFreeBounds<'_> {
    /// UAVs that could meet `eta_s` by speed control alone on their threat-free Dubins path
    /// (the others would need path control: a detour or circling).
    pub fn speed_controllable(&self) -> impl Iterator<Item = &ThreatFreeLeg> {
        self.legs.iter().filter(move |l| {
            let t = self.eta_s + l.arrival_offset_s;
            t >= l.min_time_s - 1e-9 && t <= l.max_time_s + 1e-9
        })
    }
}

/// The threat-free Dubins bound of every UAV of `scenario` (see the module docs).
///
/// # Errors
/// A Dubins query error; none can occur for a validated scenario (finite poses, positive
/// radii), but the error is passed on rather than hidden.
pub fn dubins_bounds(scenario: &ValidScenario) -> Result<ThreatFreeBounds<'_>, DubinsError> {
    let legs = scenario
        .uavs()
        .iter()
        .map(|u| {
            let d = u.straight_distance_m();
            let dubins_m = DubinsPath::shortest(u.start, u.goal, u.r_max_m())?.length_m();
            Ok(ThreatFreeLeg {
                uav_id: u.uav_id.clone(),
                distance_m: d,
                dubins_m,
                min_time_s: u.airframe.min_time_s(dubins_m),
                max_time_s: u.airframe.max_time_s(dubins_m),
                arrival_offset_s: u.arrival_offset_s,
            })
        })
        .collect::<Result<Vec<_>, DubinsError>>()?;
    let eta_s = legs
        .iter()
        .map(|l| l.min_time_s - l.arrival_offset_s)
        .fold(0.0, f64::max);
    Ok(ThreatFreeBounds {
        scenario,
        legs,
        eta_s,
    })
}

impl fmt::Display for ThreatFreeBounds<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", Summary(self.scenario))?;
        writeln!(f)?;
        writeln!(
            f,
            "threat-free bound (Dubins at r_max ignoring threats; planned paths are at least as long, times are lower bounds):"
        )?;
        writeln!(
            f,
            "  {:<6} {:>12} {:>10} {:>10} {:>10} {:>10} {:>9}",
            "uav", "straight km", "dubins km", "T_min s", "T_max s", "offset s", "speed ok"
        )?;
        for l in &self.legs {
            let t = self.eta_s + l.arrival_offset_s;
            let ok = t >= l.min_time_s - 1e-9 && t <= l.max_time_s + 1e-9;
            writeln!(
                f,
                "  {:<6} {:>12.3} {:>10.3} {:>10.1} {:>10.1} {:>10.1} {:>9}",
                l.uav_id,
                l.distance_m / 1000.0,
                l.dubins_m / 1000.0,
                l.min_time_s,
                l.max_time_s,
                l.arrival_offset_s,
                if ok { "yes" } else { "no" }
            )?;
        }
        writeln!(
            f,
            "common arrival time (max T_min - offset): {:.2} s; {} of {} UAVs can meet it by speed control alone",
            self.eta_s,
            self.speed_controllable().count(),
            self.legs.len()
        )
    }
}
