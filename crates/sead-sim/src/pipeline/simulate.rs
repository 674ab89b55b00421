//! The simulation stage: a time-stepped flight of the team, checked with the point test alone.

use rayon::prelude::*;
use sead_geom::{Point2, Primitive};
use sead_rendezvous::Schedule;

use crate::scenario::ValidScenario;

/// One UAV's simulated flight.
#[derive(Clone, Debug, PartialEq)]
pub struct UavFlight {
    /// The UAV.
    pub uav_id: String,
    /// Time steps simulated.
    pub samples: usize,
    /// Samples found inside a threat (inflated by the safety radius) by the point test.
    pub samples_in_threat: usize,
    /// Smallest point clearance to any threat over the samples, metres.
    pub min_clearance_m: f64,
    /// Where the smallest clearance occurs (the first such sample).
    pub min_clearance_at: Point2,
    /// When, seconds after take-off.
    pub min_clearance_time_s: f64,
    /// Simulated arrival time, seconds.
    pub arrival_s: f64,
}

/// The simulated flight of the whole team.
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    /// Time step, seconds.
    pub step_s: f64,
    /// One flight per UAV, in scenario order.
    pub flights: Vec<UavFlight>,
    /// Closest sampled distance between two airborne UAVs at the same time, metres, and who
    /// (`None` with fewer than two UAVs): an independent cross-check of the certified
    /// closest approaches of [`super::SeparationStage`].
    pub closest_approach: Option<(f64, String, String)>,
}

/// The position along `prims` at arc length `s_m` (clamped), walking from piece `*cursor`
/// (arc lengths only grow during a simulation, so the walk is amortised O(1)).
fn position_at(prims: &[Primitive], starts_m: &[f64], cursor: &mut usize, s_m: f64) -> Point2 {
    while *cursor + 1 < prims.len() && starts_m[*cursor + 1] <= s_m {
        *cursor += 1;
    }
    prims
        .get(*cursor)
        .map(|p| p.point_at(s_m - starts_m[*cursor]))
        .unwrap_or_default()
}

/// Flies every UAV along its speed profile with a fixed time step.
pub(super) fn simulate(scenario: &ValidScenario, schedule: &Schedule, step_s: f64) -> Simulation {
    let tracks: Vec<Vec<Point2>> = schedule
        .uavs
        .par_iter()
        .map(|s| {
            let prims = s.primitives();
            let mut starts_m = Vec::with_capacity(prims.len());
            let mut total = 0.0;
            for p in prims {
                starts_m.push(total);
                total += p.length_m();
            }
            let steps = (s.arrival_s / step_s).ceil() as usize;
            let mut cursor = 0;
            (0..=steps)
                .map(|k| {
                    let t = (k as f64 * step_s).min(s.arrival_s);
                    position_at(prims, &starts_m, &mut cursor, s.profile.distance_at_m(t))
                })
                .collect()
        })
        .collect();

    let flights = schedule
        .uavs
        .iter()
        .zip(&tracks)
        .filter_map(|(s, track)| {
            let field = scenario.uav(&s.uav_id)?.threat_field();
            let mut samples_in_threat = 0;
            let mut min_clearance_m = f64::INFINITY;
            let mut min_clearance_at = Point2::default();
            let mut min_clearance_time_s = 0.0;
            for (k, &p) in track.iter().enumerate() {
                if field.contains(p) {
                    samples_in_threat += 1;
                }
                let d = field.clearance_m(p);
                if d < min_clearance_m {
                    min_clearance_m = d;
                    min_clearance_at = p;
                    min_clearance_time_s = (k as f64 * step_s).min(s.arrival_s);
                }
            }
            Some(UavFlight {
                uav_id: s.uav_id.clone(),
                samples: track.len(),
                samples_in_threat,
                min_clearance_m,
                min_clearance_at,
                min_clearance_time_s,
                arrival_s: s.arrival_s,
            })
        })
        .collect();

    let mut closest_approach: Option<(f64, String, String)> = None;
    for i in 0..tracks.len() {
        for j in i + 1..tracks.len() {
            // Compare only while both are airborne (before either arrives).
            for (a, b) in tracks[i].iter().zip(&tracks[j]) {
                let d = a.distance(*b);
                if closest_approach.as_ref().is_none_or(|c| d < c.0) {
                    closest_approach = Some((
                        d,
                        schedule.uavs[i].uav_id.clone(),
                        schedule.uavs[j].uav_id.clone(),
                    ));
                }
            }
        }
    }
    Simulation {
        step_s,
        flights,
        closest_approach,
    }
}
