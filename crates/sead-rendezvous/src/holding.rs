//! Holding loops for separation: the resolution of [`crate::separate_with_holding`] for
//! conflicts that no speed change resolves.
//!
//! Two UAVs flying one corridor in opposite directions meet somewhere in it whatever their
//! speeds, and two UAVs crossing just before their rendezvous points have too little flight
//! left for a speed change to matter. A UAV with time to spare can instead *wait*: fly a full
//! circle at some point of its path (a holding loop) and the rest of it faster, so that it
//! is elsewhere when the other UAV passes. Its arrival time stays the same.
//!
//! For a UAV of launch `L`, target arrival `T`, original path length `D` and speeds
//! `[v_min, v_max]`, a loop of `n` circles of radius `r` is flyable on time iff the new length
//! `D + 2 pi n r` lies in `[(T - L) v_min, (T - L) v_max]` and `r >= r_max` (so that every
//! speed up to `v_max` turns it). The candidates, in the order tried:
//!
//! - `n = 1, 2` loops, [`RADIUS_STEPS`] radii evenly spread over the radii that fit;
//! - loop points at arc lengths `j D / LOOP_POINTS`, `j = 0..=LOOP_POINTS`, both senses; the
//!   whole circle must clear the UAV's threats (exact) and stay inside the area;
//! - each loop flown at its one constant speed first, then (when no constant speed works for
//!   any loop) at the two-speed profiles of the speed search.
//!
//! The loop is inserted on the UAV's original path and replaces its rendezvous maneuver (a
//! detour or other loops), since the loop alone makes up the time. The first candidate that
//! keeps the UAV separated from every other UAV (exact closest approaches) is taken.

use core::f64::consts::TAU;

use sead_dubins::Airframe;
use sead_geom::{Aabb, Arc, Point2, Primitive, ThreatField};

use crate::separation::{Candidate, Change, SeparationParams, candidates, clear_of_others};
use crate::{FlightPath, Maneuver, PathChange, Schedule, SpeedProfile, TimedFlight, loops_at};

/// Loop points per path: arc lengths `j D / LOOP_POINTS`, `j = 0..=LOOP_POINTS`.
pub const LOOP_POINTS: u32 = 16;

/// Radii tried per number of loops, evenly spread over the radii that keep the arrival time.
pub const RADIUS_STEPS: u32 = 3;

/// The most loops tried at one point.
pub const MAX_HOLDING_LOOPS: u32 = 2;

/// Where one UAV may hold: its original path (before any rendezvous maneuver) and the threats
/// its loop must clear (its own, inflated by its safety radius).
#[derive(Clone, Copy, Debug)]
pub struct HoldingSpace<'a> {
    /// The path before any lengthening (the leg's path).
    pub original: &'a FlightPath,
    /// The threats the loop circle must clear.
    pub field: &'a ThreatField,
    /// The area the loop circle must stay in, if any.
    pub area: Option<Aabb>,
}

/// The circle of `center` and `radius_m` lies inside `area`.
fn circle_inside(area: &Aabb, center: Point2, radius_m: f64) -> bool {
    center.x - radius_m >= area.min.x
        && center.x + radius_m <= area.max.x
        && center.y - radius_m >= area.min.y
        && center.y + radius_m <= area.max.y
}

/// One holding loop: `loops` circles of `radius_m` at `at_m`, turning left when
/// `counter_clockwise`.
#[derive(Clone, Copy, Debug)]
struct LoopGeometry {
    loops: u32,
    radius_m: f64,
    at_m: f64,
    counter_clockwise: bool,
}

/// Time to spare of UAV `k`: how much longer than its original path it could fly at `v_max`
/// by its target time, metres.
fn slack_m(
    schedule: &Schedule,
    airframes: &[Airframe],
    holding: &[HoldingSpace<'_>],
    k: usize,
) -> f64 {
    let u = &schedule.uavs[k];
    (u.target_arrival_s - u.launch_s) * airframes[k].max_speed_mps()
        - holding[k].original.length_m()
}

/// The loop geometries of a UAV, in the order tried, whose circles clear `space.field`.
fn geometries(space: &HoldingSpace<'_>, airframe: &Airframe, flight_s: f64) -> Vec<LoopGeometry> {
    let d = space.original.length_m();
    let added_lo_m = (flight_s * airframe.min_speed_mps() - d).max(0.0);
    let added_hi_m = flight_s * airframe.max_speed_mps() - d;
    let r_max = airframe.r_max_m();
    let mut out = Vec::new();
    for loops in 1..=MAX_HOLDING_LOOPS {
        let per_m = TAU * f64::from(loops);
        // Just inside the range, so that rounding keeps the speed within [v_min, v_max].
        let lo = (added_lo_m / per_m).max(r_max) * (1.0 + 1e-9);
        let hi = added_hi_m / per_m * (1.0 - 1e-9);
        if !(lo.is_finite() && hi.is_finite()) || lo > hi {
            continue;
        }
        let steps = if hi - lo > 1e-6 { RADIUS_STEPS } else { 1 };
        for i in 0..steps {
            let radius_m = if steps == 1 {
                lo
            } else {
                lo + (hi - lo) * f64::from(i) / f64::from(steps - 1)
            };
            for j in 0..=LOOP_POINTS {
                let at_m = d * f64::from(j) / f64::from(LOOP_POINTS);
                let pose = space.original.pose_at(at_m);
                for counter_clockwise in [true, false] {
                    let circle = Arc::from_pose(pose, radius_m, counter_clockwise, TAU * radius_m);
                    let inside = space
                        .area
                        .is_none_or(|a| circle_inside(&a, circle.center, radius_m));
                    if inside && !space.field.intersects(&Primitive::Arc(circle)) {
                        out.push(LoopGeometry {
                            loops,
                            radius_m,
                            at_m,
                            counter_clockwise,
                        });
                    }
                }
            }
        }
    }
    out
}

/// The one constant-speed profile of `path` flown in `flight_s`, when flyable.
fn constant(path: &FlightPath, flight_s: f64, airframe: &Airframe) -> Option<Candidate> {
    let length_m = path.length_m();
    let v = length_m / flight_s;
    let flyable = airframe.allows_speed(v)
        && airframe.radius_at(v) <= path.min_arc_radius_m() * (1.0 + 1e-12);
    flyable.then(|| (length_m, v, v, SpeedProfile::constant(length_m, v)))
}

/// The first holding loop, on the UAV of the pair with more slack first, that keeps it
/// separated from every other UAV; `None` without holding spaces or when none does.
pub(crate) fn resolve(
    schedule: &Schedule,
    airframes: &[Airframe],
    holding: &[HoldingSpace<'_>],
    params: &SeparationParams,
    a: usize,
    b: usize,
) -> Option<Change> {
    if holding.len() != schedule.uavs.len() {
        return None;
    }
    let mut order = [(b, a), (a, b)];
    if slack_m(schedule, airframes, holding, a) > slack_m(schedule, airframes, holding, b) {
        order.swap(0, 1);
    }
    for (k, partner) in order {
        let u = &schedule.uavs[k];
        let flight_s = u.target_arrival_s - u.launch_s;
        let loops: Vec<(LoopGeometry, FlightPath)> =
            geometries(&holding[k], &airframes[k], flight_s)
                .into_iter()
                .filter_map(|g| {
                    let path = loops_at(
                        holding[k].original,
                        g.at_m,
                        g.loops,
                        g.radius_m,
                        g.counter_clockwise,
                    )
                    .ok()?;
                    Some((g, path))
                })
                .collect();
        let accept = |path: &FlightPath, c: &Candidate| {
            let mine = TimedFlight {
                path,
                profile: &c.3,
                start_s: u.launch_s,
            };
            clear_of_others(schedule, params, k, partner, &mine)
        };
        // Every loop at its constant speed first, then every loop at two speeds.
        let constant_speed = loops.iter().find_map(|(g, path)| {
            let c = constant(path, flight_s, &airframes[k])?;
            accept(path, &c).then_some((*g, path, c))
        });
        let found = constant_speed.or_else(|| {
            loops.iter().find_map(|(g, path)| {
                candidates(path, flight_s, &airframes[k], params)
                    .into_iter()
                    .find(|c| accept(path, c))
                    .map(|c| (*g, path, c))
            })
        });
        if let Some((g, path, (split_m, first_mps, second_mps, profile))) = found {
            let speed_mps = path.length_m() / flight_s;
            let maneuver = Maneuver::Circling {
                loops: g.loops,
                at_m: g.at_m,
                radius_m: g.radius_m,
                counter_clockwise: g.counter_clockwise,
                speed_mps,
            };
            return Some(Change {
                uav: k,
                split_m,
                first_mps,
                second_mps,
                profile,
                path_change: PathChange::Loops {
                    loops: g.loops,
                    at_m: g.at_m,
                    radius_m: g.radius_m,
                    counter_clockwise: g.counter_clockwise,
                },
                path: Some((path.clone(), maneuver)),
            });
        }
    }
    None
}
