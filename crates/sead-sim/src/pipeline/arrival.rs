//! The rendezvous stage (every planned UAV's leg coordinated in the scenario's arrival mode)
//! and its fallback for separation: a later common arrival.
//!
//! **Why a delay separates.** The earliest common arrival is the ETA of Eq. (19),
//! `max_i (launch_i + D_i / v_max,i)`: the UAV that defines it has no time to spare and flies
//! its whole path at `v_max`, so the separation stage cannot change its speed, and a UAV
//! with less slack than one holding circle (`2 pi r_max`, 5.0 km at `r_max` = 800 m) cannot
//! hold. In the 1 000-run success-rate study (docs/scaling.md) every one of the 26 pairs
//! left unseparated is of that kind: crossing angles of 140-180 degrees in 22 of them, 20-134
//! s of flight left, one UAV of the pair setting the ETA in 13, and no UAV of any pair with
//! the 5.0-5.3 km of slack a holding loop needs. Arriving `delta` later gives every UAV
//! `delta v_max` more slack: the critical UAV can change speed, and the partner can hold
//! (all 26 are separated 5-60 s later, 20 of them with a holding loop).
//!
//! **The fallback** ([`delay_arrival`]) runs only when the separation stage left a pair
//! unseparated at the earliest time, every leg was scheduled, and the arrival mode has no
//! requested time on target, unless the scenario sets `earliest_arrival`. It re-runs the
//! arrival coordination (the same random streams) and the separation stage for the
//! reference `ETA + delta`, `delta` in [`ARRIVAL_DELAYS_S`] up to
//! [`MAX_ARRIVAL_DELAY_FRACTION`] of the ETA, and keeps the first delay at which every pair
//! is separated; the plan, and everything reported, is then the delayed one, with the delay
//! and the pairs that needed it stated. When no delay separates every pair the plan at the
//! earliest time is kept, with its conflicts.

use sead_rendezvous::{
    ArrivalMode, Leg, RendezvousError, RendezvousParams, Schedule, SwarmRng, UavSchedule,
    arrive_at, check_time_on_target, target_times_s,
};
use sead_swarm::{derive_rng, fork_rng};

use super::separate::{ArrivalDelay, SeparationStage, separate_uavs};
use super::{PipelineError, UavFailure, UavPath};
use crate::scenario::{ValidScenario, ValidUav};

/// The delays of the common arrival tried, in order, seconds past the earliest (the ETA):
/// short ones first, since they change the plan least; the longer ones give a UAV of the
/// pair the slack of a holding circle (5.0 km at 800 m is 63 s at 80 m/s).
pub const ARRIVAL_DELAYS_S: [f64; 12] = [
    5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 50.0, 60.0, 75.0, 90.0, 105.0, 120.0,
];

/// The longest delay tried, as a fraction of the ETA: a mission is not made to last more
/// than half as long again to separate two UAVs.
pub const MAX_ARRIVAL_DELAY_FRACTION: f64 = 0.5;

/// The UAVs' legs, and the schedule of the rendezvous stage at the earliest common time.
pub(super) struct Coordinated {
    /// The schedule of the UAVs whose maneuver was found, in scenario order.
    pub(super) schedule: Schedule,
    /// Their paths, in the same order.
    pub(super) paths: Vec<UavPath>,
    /// Every leg built (the scheduled UAVs and those whose maneuver failed), in order.
    legs: Vec<Leg>,
    /// Every leg got a maneuver.
    complete: bool,
}

/// The rendezvous stage: every planned UAV's leg from its flyable chain, coordinated in the
/// arrival mode of the scenario with the stream after every UAV's planning stream (one
/// stream forked per leg, in order, as [`sead_rendezvous::coordinate`] does). A UAV whose
/// leg or maneuver fails joins `failures`; the schedule and the paths returned hold the
/// others.
pub(super) fn coordinate_arrival(
    scenario: &ValidScenario,
    paths: Vec<UavPath>,
    failures: &mut Vec<UavFailure>,
) -> Result<Coordinated, PipelineError> {
    let mut legs = Vec::with_capacity(paths.len());
    let mut kept = Vec::with_capacity(paths.len());
    for p in paths {
        let Some(uav) = scenario.uav(&p.uav_id) else {
            continue;
        };
        match Leg::from_chain(uav.uav_id.clone(), &p.chain, uav.airframe)
            .and_then(|leg| leg.with_launch_s(uav.launch_s))
        {
            Ok(leg) => {
                legs.push(leg);
                kept.push(p);
            }
            Err(e) => failures.push(UavFailure::new(&uav.uav_id, e.into())),
        }
    }
    let empty = Schedule {
        reference_s: 0.0,
        uavs: Vec::new(),
    };
    if legs.is_empty() {
        return Ok(Coordinated {
            schedule: empty,
            paths: kept,
            legs,
            complete: true,
        });
    }
    let (reference_s, outcomes) = schedule_legs(scenario, &legs, None)?;
    let mut uavs = Vec::with_capacity(legs.len());
    let mut paths = Vec::with_capacity(legs.len());
    let mut complete = true;
    for ((leg, outcome), path) in legs.iter().zip(outcomes).zip(kept) {
        match outcome {
            Ok(s) => {
                uavs.push(s);
                paths.push(path);
            }
            Err(e) => {
                complete = false;
                failures.push(UavFailure::new(leg.uav_id(), e.into()));
            }
        }
    }
    Ok(Coordinated {
        schedule: Schedule { reference_s, uavs },
        paths,
        legs,
        complete,
    })
}

/// Every leg's maneuver for the common time `reference_s` (`None`: the earliest feasible
/// one), with the same random streams whatever the reference: the reference, and each leg's
/// schedule or error, in leg order.
fn schedule_legs(
    scenario: &ValidScenario,
    legs: &[Leg],
    reference_s: Option<f64>,
) -> Result<ScheduledLegs, PipelineError> {
    let mut rng = derive_rng(scenario.planner().seed, scenario.uavs().len() as u64);
    let params = RendezvousParams {
        reference_s,
        ..RendezvousParams::default()
    };
    let mode = arrival_of_planned(scenario.arrival(), legs);
    let (reference_s, targets) = target_times_s(legs, &mode, params.reference_s)?;
    if let Some(requested_s) = mode.requested_s() {
        check_time_on_target(legs, &targets, reference_s, requested_s)?;
    }
    let streams: Vec<SwarmRng> = legs.iter().map(|_| fork_rng(&mut rng)).collect();
    let outcomes = legs
        .iter()
        .zip(&targets)
        .zip(streams)
        .map(|((leg, &t), mut uav_rng)| {
            // A UAV's maneuvers are checked against its own field (its threats inflated by
            // its own safety radius), as its path was planned and is verified: checking them
            // against the widest margin of the team blocked every loop and detour near a
            // threat the UAV's path skims (a study scenario failed with 64 of 64 detours
            // "blocked").
            let field = scenario
                .uav(leg.uav_id())
                .map(ValidUav::threat_field)
                .ok_or(RendezvousError::InvalidParameter {
                    name: "legs",
                    reason: format!("UAV {} is not in the scenario", leg.uav_id()),
                })?;
            arrive_at(leg, t, field, &params, &mut uav_rng)
        })
        .collect();
    Ok((reference_s, outcomes))
}

/// The reference time and every leg's schedule or error.
type ScheduledLegs = (f64, Vec<Result<UavSchedule, RendezvousError>>);

/// The separation fallback (see the module docs): the first delayed schedule, and its
/// separation stage, at which every pair keeps its separation; `None` when the fallback does
/// not apply or no delay separates every pair.
///
/// # Errors
/// As the separation stage.
pub(super) fn delay_arrival(
    scenario: &ValidScenario,
    coordinated: &Coordinated,
    earliest: &SeparationStage,
) -> Result<Option<(Schedule, SeparationStage)>, PipelineError> {
    let applies = !earliest.held()
        && coordinated.complete
        && !coordinated.legs.is_empty()
        && scenario.arrival().requested_s().is_none()
        && !scenario.earliest_arrival();
    if !applies {
        return Ok(None);
    }
    let eta_s = coordinated.schedule.reference_s;
    let pairs: Vec<(String, String)> = earliest
        .unresolved
        .iter()
        .filter_map(|e| match e {
            PipelineError::NotSeparated { uav_a, uav_b, .. } => {
                Some((uav_a.clone(), uav_b.clone()))
            }
            _ => None,
        })
        .collect();
    let longest_s = MAX_ARRIVAL_DELAY_FRACTION * eta_s.abs();
    for &delay_s in ARRIVAL_DELAYS_S.iter().filter(|&&d| d <= longest_s) {
        // A reference the arrival modes reject, or a UAV without a maneuver at it, only
        // rules this delay out: the plan at the earliest time stands.
        let Ok((reference_s, outcomes)) =
            schedule_legs(scenario, &coordinated.legs, Some(eta_s + delay_s))
        else {
            continue;
        };
        let Ok(uavs) = outcomes.into_iter().collect::<Result<Vec<_>, _>>() else {
            continue;
        };
        let mut schedule = Schedule { reference_s, uavs };
        let mut stage = separate_uavs(scenario, &coordinated.paths, &mut schedule)?;
        if stage.held() {
            stage.arrival_delay = Some(ArrivalDelay {
                delay_s,
                earliest_s: eta_s,
                pairs,
            });
            return Ok(Some((schedule, stage)));
        }
    }
    Ok(None)
}

/// The arrival mode restricted to the UAVs that have a leg (offsets of failed UAVs
/// dropped).
fn arrival_of_planned(mode: &ArrivalMode, legs: &[Leg]) -> ArrivalMode {
    match mode {
        ArrivalMode::Offsets { offsets_s } => ArrivalMode::Offsets {
            offsets_s: offsets_of_planned(offsets_s, legs),
        },
        ArrivalMode::TimeOnTarget { at_s, offsets_s } => ArrivalMode::TimeOnTarget {
            at_s: *at_s,
            offsets_s: offsets_of_planned(offsets_s, legs),
        },
        other => other.clone(),
    }
}

/// `offsets_s` without the UAVs that have no leg.
fn offsets_of_planned(
    offsets_s: &std::collections::BTreeMap<String, f64>,
    legs: &[Leg],
) -> std::collections::BTreeMap<String, f64> {
    offsets_s
        .iter()
        .filter(|(id, _)| legs.iter().any(|l| l.uav_id() == id.as_str()))
        .map(|(id, &o)| (id.clone(), o))
        .collect()
}
