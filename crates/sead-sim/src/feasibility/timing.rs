//! Can the arrival windows meet?
//!
//! UAV `i` with a path of length `D_i` can arrive at any time in `[T_min,i, T_max,i] =
//! [D_i / v_max, D_i / v_min]` by speed control (paper Eq. 20); later than `T_max,i` the
//! rendezvous stage lengthens the path by circling loops (of any radius >= r_max, so every
//! extra length of at least one loop `2 pi r_max` is met exactly, threats permitting) or by a
//! detour (any shorter extra, when the path leaves room for one). So every window is
//! unbounded above, and with a free common time (`Simultaneous`, `Offsets`) the earliest
//! one, `max_i (T_min,i - offset_i)`, always exists: the only timing error before planning is
//! a requested time on target earlier than some UAV's `T_min,i`.
//!
//! Before planning `D_i` is not known; the reference planner's length is a lower bound on
//! it (every flyable path is a threat-free path), so `L_i / v_max` bounds `T_min,i` from
//! below and a UAV late even at that bound is certainly late. After planning the rendezvous
//! stage checks the real `T_min,i` again (`RendezvousError::TooEarly`).
//!
//! Warning: a fixed-speed UAV (`v_min = v_max`) that must lose less than one loop at the
//! earliest common time can only detour, and a detour needs room.

use core::f64::consts::TAU;

use super::{Finding, FindingKind, LateUav, Severity};
use crate::scenario::{ArrivalMode, ValidScenario};

/// Relative slack on times (rounding only).
const TIME_REL_TOL: f64 = 1e-12;

/// The timing findings, given each UAV's path-length lower bound (metres, scenario order).
pub fn check_timing(scenario: &ValidScenario, lower_bound_m: &[f64]) -> Vec<Finding> {
    let uavs = scenario.uavs();
    // Earliest own arrival of each UAV (lower bound), seconds.
    let earliest: Vec<f64> = uavs
        .iter()
        .zip(lower_bound_m)
        .map(|(u, &l)| u.launch_s + l / u.airframe.max_speed_mps())
        .collect();
    let earliest_common_s = uavs
        .iter()
        .zip(&earliest)
        .map(|(u, e)| e - u.arrival_offset_s)
        .fold(f64::NEG_INFINITY, f64::max);
    let mut findings = Vec::new();
    if let ArrivalMode::TimeOnTarget { at_s, .. } = scenario.arrival() {
        let late: Vec<LateUav> = uavs
            .iter()
            .zip(&earliest)
            .filter_map(|(u, &e)| {
                let required_s = at_s + u.arrival_offset_s;
                (required_s < e * (1.0 - TIME_REL_TOL)).then(|| LateUav {
                    uav_id: u.uav_id.clone(),
                    required_s,
                    earliest_s: e,
                })
            })
            .collect();
        if !late.is_empty() {
            findings.push(Finding {
                severity: Severity::Error,
                kind: FindingKind::TooEarly {
                    requested_s: *at_s,
                    earliest_s: earliest_common_s,
                    late,
                },
            });
            return findings;
        }
    }
    let common_s = scenario
        .arrival()
        .requested_s()
        .unwrap_or(earliest_common_s);
    for ((u, &l), _) in uavs.iter().zip(lower_bound_m).zip(&earliest) {
        let v = u.airframe.max_speed_mps();
        if u.airframe.min_speed_mps() < v {
            continue;
        }
        let flight_s = common_s + u.arrival_offset_s - u.launch_s;
        let extra_m = flight_s * v - l;
        let loop_m = TAU * u.r_max_m();
        if extra_m > 1e-6 && extra_m < loop_m {
            findings.push(Finding {
                severity: Severity::Warning,
                kind: FindingKind::FixedSpeedWait {
                    uav_id: u.uav_id.clone(),
                    extra_m,
                    loop_m,
                },
            });
        }
    }
    findings
}
