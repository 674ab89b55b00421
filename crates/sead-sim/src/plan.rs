//! The mission plan of a checked scenario: what `sead plan` prints.
//!
//! Until the planning pipeline (sead-ppg, sead-dubins, sead-rendezvous) is wired in, the
//! plan is the straight-line bound: per UAV the straight distance from start to rendezvous
//! point and the flight-time window `[D / v_max, D / v_min]` over it (paper Eq. (19)), and
//! the common arrival time those windows imply. Real paths are never shorter, so these
//! times are lower bounds of the planned ones.

use std::fmt;

use crate::scenario::ValidScenario;
use crate::summary::Summary;

/// One UAV's straight-line leg: distance and flight-time window.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct StraightLeg {
    /// The UAV.
    pub uav_id: String,
    /// Straight distance start -> rendezvous point, metres.
    pub distance_m: f64,
    /// Flight time at v_max, seconds (`T_min`, paper Eq. (19)).
    pub min_time_s: f64,
    /// Flight time at v_min, seconds (`T_max`).
    pub max_time_s: f64,
    /// Required arrival offset after the common time, seconds.
    pub arrival_offset_s: f64,
}

/// The straight-line plan of a scenario.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct StraightLinePlan<'a> {
    /// The checked scenario.
    pub scenario: &'a ValidScenario,
    /// One leg per UAV, in scenario order.
    pub legs: Vec<StraightLeg>,
    /// The common arrival time if every path were straight: the largest
    /// `T_min - offset` (paper Eq. (19)), seconds.
    pub eta_s: f64,
}

impl StraightLinePlan<'_> {
    /// UAVs that could meet `eta_s` by speed control alone on their straight line (the
    /// others would need path control: a detour or circling).
    pub fn speed_controllable(&self) -> impl Iterator<Item = &StraightLeg> {
        self.legs.iter().filter(move |l| {
            let t = self.eta_s + l.arrival_offset_s;
            t >= l.min_time_s - 1e-9 && t <= l.max_time_s + 1e-9
        })
    }
}

/// Plans `scenario`: for now the straight-line bound (see the module docs).
pub fn plan(scenario: &ValidScenario) -> StraightLinePlan<'_> {
    let legs: Vec<StraightLeg> = scenario
        .uavs()
        .iter()
        .map(|u| {
            let d = u.straight_distance_m();
            StraightLeg {
                uav_id: u.uav_id.clone(),
                distance_m: d,
                min_time_s: u.min_flight_time_s(d),
                max_time_s: u.max_flight_time_s(d),
                arrival_offset_s: u.arrival_offset_s,
            }
        })
        .collect();
    let eta_s = legs
        .iter()
        .map(|l| l.min_time_s - l.arrival_offset_s)
        .fold(0.0, f64::max);
    StraightLinePlan {
        scenario,
        legs,
        eta_s,
    }
}

impl fmt::Display for StraightLinePlan<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", Summary(self.scenario))?;
        writeln!(f)?;
        writeln!(
            f,
            "straight-line bound (paths around threats are longer; times are lower bounds):"
        )?;
        writeln!(
            f,
            "  {:<6} {:>12} {:>12} {:>12} {:>10} {:>8}",
            "uav", "distance km", "T_min s", "T_max s", "offset s", "speed ok"
        )?;
        for l in &self.legs {
            let t = self.eta_s + l.arrival_offset_s;
            let ok = t >= l.min_time_s - 1e-9 && t <= l.max_time_s + 1e-9;
            writeln!(
                f,
                "  {:<6} {:>12.3} {:>12.1} {:>12.1} {:>10.1} {:>8}",
                l.uav_id,
                l.distance_m / 1000.0,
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
