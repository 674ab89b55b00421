//! The mission pipeline: plan every UAV's waypoints in parallel, smooth them into Dubins
//! chains at `r_max`, coordinate the arrival, then verify and simulate the result
//! independently of the planners (paper Secs. 3-5 end to end).
//!
//! Stages, per UAV `i` with the stream `derive_rng(seed, i)` (so a UAV's plan does not depend
//! on the thread count or on the other UAVs):
//!
//! 1. **Waypoints** with the scenario's planner (sead-ppg). The swarm planners use the Dubins
//!    chain objective (beyond the paper: the fitness measures the smoothed path and penalises
//!    its exact intrusions, so smoothing cannot bring back an intrusion the polyline avoided);
//!    RRT paths are first shortened by line-of-sight pruning, since a Dubins chain through
//!    nodes 150 m apart at an 800 m turn radius would loop at every node.
//! 2. **Smoothing** (sead-dubins): the paper's point-at-next headings, the terminal attack
//!    heading, radius `r_max = v_max / omega`. The chain must clear the threats inflated by
//!    the UAV's safety radius, checked exactly; otherwise the plan fails with a clear error.
//! 3. **Rendezvous** (sead-rendezvous): ETA, speed control, circling or detour.
//! 4. **Verification**, from the final primitives only: continuity, end poses, exact exposure,
//!    speeds in range, turn radius >= v / omega at the speed flown, arrival times.
//! 5. **Simulation**: a time-stepped flight of every UAV at its scheduled speed, each sample
//!    tested against the threats with the point test alone (a check that shares no code path
//!    with the exact primitive queries), and the closest approach between UAVs.

use std::fmt;

use rayon::prelude::*;
use sead_dubins::DubinsChain;
use sead_geom::{Point2, Pose2, Primitive, Threat, ThreatField, angle};
use sead_ppg::{
    BiRrt, PathObjective, PlanOutcome, PlanRequest, PlanStats, PlanStatus, Planner, PpgError, Rrt,
    RrtParams, RrtStar, RrtStarParams, SasParams, SasRrt, SwarmPlannerConfig, WaypointCount,
    ibats_ppg, ipso_ppg, path,
};
use sead_rendezvous::{Leg, RendezvousError, Schedule, coordinate};
use sead_swarm::derive_rng;

use crate::scenario::{PlannerMethod, ValidScenario, ValidUav};

/// Positions closer than this are the same point (metres); headings within
/// [`HEADING_TOLERANCE_RAD`] are the same heading.
pub const POSITION_TOLERANCE_M: f64 = 1e-6;
/// See [`POSITION_TOLERANCE_M`].
pub const HEADING_TOLERANCE_RAD: f64 = 1e-6;
/// Largest accepted |arrival - target| in verification, seconds.
pub const ARRIVAL_TOLERANCE_S: f64 = 1e-6;

/// Settings of [`plan_mission`] that are not part of the scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct PipelineOptions {
    /// Time step of the flight simulation, seconds (default 0.5 s).
    pub simulation_step_s: f64,
    /// What the swarm planners' fitness measures (default: the Dubins chain, so that the
    /// smoothed path is the one kept threat-free; the paper's polyline is
    /// [`PathObjective::Polyline`]).
    pub swarm_objective: PathObjective,
}

impl Default for PipelineOptions {
    fn default() -> Self {
        Self {
            simulation_step_s: 0.5,
            swarm_objective: PathObjective::DubinsChain,
        }
    }
}

/// Why a mission could not be planned.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PipelineError {
    /// The planner rejected its configuration or the request.
    #[error("UAV {uav_id}: planner {planner} failed")]
    Planner {
        /// The UAV.
        uav_id: String,
        /// The planner's name.
        planner: String,
        /// The planner's error.
        #[source]
        source: PpgError,
    },
    /// The planner found no threat-free waypoints.
    #[error("UAV {uav_id}: planner {planner} found no threat-free path ({status})")]
    NoPath {
        /// The UAV.
        uav_id: String,
        /// The planner's name.
        planner: String,
        /// The planner's status, in words.
        status: String,
    },
    /// The Dubins chain through the waypoints enters a threat.
    #[error(
        "UAV {uav_id}: the flyable (Dubins, r = {radius_m:.0} m) path through the waypoints \
         enters a threat over {exposure_m:.1} m; try a swarm planner (it optimises the \
         smoothed path) or more iterations"
    )]
    SmoothedPathEntersThreat {
        /// The UAV.
        uav_id: String,
        /// Turn radius of the chain, metres.
        radius_m: f64,
        /// Length of the chain inside threats, metres.
        exposure_m: f64,
    },
    /// Smoothing or a leg could not be built.
    #[error("UAV {uav_id}: {message}")]
    Path {
        /// The UAV.
        uav_id: String,
        /// What went wrong.
        message: String,
    },
    /// The rendezvous could not be coordinated (the error names the UAV and the numbers).
    #[error("rendezvous failed")]
    Rendezvous(#[from] RendezvousError),
    /// A settings value is unusable.
    #[error("invalid pipeline option {name}: {reason}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// Why.
        reason: String,
    },
}

/// One UAV's planning result, before the rendezvous.
#[derive(Clone, Debug)]
pub struct UavPath {
    /// The UAV.
    pub uav_id: String,
    /// The planner's name.
    pub planner: String,
    /// The planner's statistics.
    pub stats: PlanStats,
    /// Waypoints after pruning, start and goal included, metres.
    pub waypoints: Vec<Point2>,
    /// Length of the waypoint polyline, metres.
    pub polyline_length_m: f64,
    /// The flyable path at `r_max` (the paper's DPL is its length).
    pub chain: DubinsChain,
    /// Turn radius of the chain, `v_max / omega`, metres.
    pub r_max_m: f64,
}

/// One UAV's verification, computed from its final primitives only.
#[derive(Clone, Debug, PartialEq)]
pub struct UavCheck {
    /// The UAV.
    pub uav_id: String,
    /// Largest gap between consecutive primitives, metres.
    pub max_gap_m: f64,
    /// Distance of the path's first point from the start, metres.
    pub start_error_m: f64,
    /// Distance of the path's last point from the rendezvous point, metres.
    pub end_error_m: f64,
    /// |final heading - attack heading|, radians.
    pub end_heading_error_rad: f64,
    /// Length inside the threats (inflated by the UAV's safety radius), metres (exact).
    pub exposure_m: f64,
    /// The scheduled speed lies in `[v_min, v_max]`.
    pub speed_in_range: bool,
    /// Smallest arc radius minus `v / omega` at the speed flown, metres (>= 0 is flyable).
    pub turn_radius_slack_m: f64,
    /// |length / speed - target arrival|, seconds.
    pub arrival_error_s: f64,
}

impl UavCheck {
    /// Every check holds within the tolerances of this module.
    pub fn passed(&self) -> bool {
        self.max_gap_m <= POSITION_TOLERANCE_M
            && self.start_error_m <= POSITION_TOLERANCE_M
            && self.end_error_m <= POSITION_TOLERANCE_M
            && self.end_heading_error_rad <= HEADING_TOLERANCE_RAD
            && self.exposure_m == 0.0
            && self.speed_in_range
            && self.turn_radius_slack_m >= -POSITION_TOLERANCE_M
            && self.arrival_error_s <= ARRIVAL_TOLERANCE_S
    }
}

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
    /// Closest distance between two airborne UAVs at the same time, metres, and who
    /// (`None` with fewer than two UAVs).
    pub closest_approach: Option<(f64, String, String)>,
}

/// The planned, coordinated, verified and simulated mission.
#[derive(Clone, Debug)]
pub struct MissionPlan {
    /// The scenario's name.
    pub scenario_name: String,
    /// Per UAV, in scenario order.
    pub paths: Vec<UavPath>,
    /// The rendezvous schedule (same order).
    pub schedule: Schedule,
    /// Independent checks (same order).
    pub checks: Vec<UavCheck>,
    /// The simulated flight.
    pub simulation: Simulation,
}

impl MissionPlan {
    /// Every verification passed and no simulated sample entered a threat.
    pub fn verified(&self) -> bool {
        self.checks.iter().all(UavCheck::passed)
            && self
                .simulation
                .flights
                .iter()
                .all(|f| f.samples_in_threat == 0)
    }
}

/// Plans, coordinates, verifies and simulates `scenario`.
///
/// # Errors
/// [`PipelineError`]: a planner or path failure naming the UAV, or an infeasible rendezvous.
pub fn plan_mission(
    scenario: &ValidScenario,
    options: &PipelineOptions,
) -> Result<MissionPlan, PipelineError> {
    if !(options.simulation_step_s.is_finite() && options.simulation_step_s > 0.0) {
        return Err(PipelineError::InvalidOption {
            name: "simulation_step_s",
            reason: format!(
                "must be positive and finite, got {}",
                options.simulation_step_s
            ),
        });
    }
    let base_field = ThreatField::new(scenario.threats().to_vec());
    let seed = scenario.planner().seed;

    // Collect every outcome first so that the error reported is the first UAV's in scenario
    // order, whatever the thread count (rayon's short-circuit would pick any failing UAV).
    let paths = scenario
        .uavs()
        .par_iter()
        .map(|uav| plan_uav(scenario, options, &base_field, uav, seed))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;

    let legs = scenario
        .uavs()
        .iter()
        .zip(&paths)
        .map(|(uav, p)| Leg::from_chain(uav.uav_id.clone(), &p.chain, uav.airframe))
        .collect::<Result<Vec<_>, _>>()?;

    // Maneuvers are checked against the field inflated by the largest safety radius: one
    // field serves the whole team, and a larger margin is only more conservative.
    let max_margin_m = scenario
        .uavs()
        .iter()
        .map(|u| u.safety_radius_m)
        .fold(0.0, f64::max);
    let rendezvous_field =
        base_field
            .with_margin(max_margin_m)
            .map_err(|e| PipelineError::InvalidOption {
                name: "safety_radius_m",
                reason: e.to_string(),
            })?;
    // The rendezvous stream is the one after every UAV's planning stream.
    let mut rng = derive_rng(seed, scenario.uavs().len() as u64);
    let schedule = coordinate(&legs, scenario.arrival(), &rendezvous_field, &mut rng)?;

    let checks = scenario
        .uavs()
        .iter()
        .zip(&schedule.uavs)
        .map(|(uav, s)| {
            let field = uav_field(scenario, uav);
            verify(uav, &field, s.primitives(), s.speed_mps, s.target_arrival_s)
        })
        .collect();
    let simulation = simulate(scenario, &schedule, options.simulation_step_s);

    Ok(MissionPlan {
        scenario_name: scenario.name().to_owned(),
        paths,
        schedule,
        checks,
        simulation,
    })
}

/// The threats of `uav`, inflated by its safety radius.
fn uav_field(scenario: &ValidScenario, uav: &ValidUav) -> ThreatField {
    let threats: Vec<Threat> = scenario
        .threats_for(uav.index)
        .map(<[Threat]>::to_vec)
        .unwrap_or_else(|| scenario.threats().to_vec());
    ThreatField::new(threats)
}

fn planner_for(
    scenario: &ValidScenario,
    options: &PipelineOptions,
) -> Result<Box<dyn Planner>, PpgError> {
    let settings = scenario.planner();
    let swarm_config = SwarmPlannerConfig {
        waypoints: WaypointCount::Fixed(settings.waypoints as usize),
        objective: options.swarm_objective,
        max_iterations: settings.iterations as usize,
        ..SwarmPlannerConfig::default()
    };
    let rrt = RrtParams {
        step_m: settings.rrt.step_m,
        goal_tolerance_m: settings.rrt.goal_tolerance_m,
        max_iterations: settings.rrt.iterations as usize,
        ..RrtParams::default()
    };
    let population = settings.population as usize;
    Ok(match settings.method {
        PlannerMethod::IbatsPpg => Box::new(ibats_ppg(population, swarm_config)?),
        PlannerMethod::IpsoPpg => Box::new(ipso_ppg(population, swarm_config)?),
        PlannerMethod::Rrt => Box::new(Rrt::new(rrt)?),
        PlannerMethod::Berrt => Box::new(BiRrt::new(rrt)?),
        PlannerMethod::SasRrt => Box::new(SasRrt::new(
            rrt,
            SasParams {
                min_step_m: settings.rrt.step_m,
                max_step_m: settings.rrt.max_step_m,
                ..SasParams::default()
            },
        )?),
        PlannerMethod::RrtStar => Box::new(RrtStar::new(rrt, RrtStarParams::default())?),
    })
}

fn plan_uav(
    scenario: &ValidScenario,
    options: &PipelineOptions,
    base_field: &ThreatField,
    uav: &ValidUav,
    seed: u64,
) -> Result<UavPath, PipelineError> {
    let planner_error = |planner: &str, source| PipelineError::Planner {
        uav_id: uav.uav_id.clone(),
        planner: planner.to_owned(),
        source,
    };
    let planner =
        planner_for(scenario, options).map_err(|e| planner_error("(configuration)", e))?;
    let name = planner.name().to_owned();
    let r_max_m = uav.r_max_m();
    let request = PlanRequest::new(uav.start, uav.goal, base_field, r_max_m)
        .with_safety_radius(uav.safety_radius_m);
    let mut rng = derive_rng(seed, uav.index as u64);
    let outcome: PlanOutcome = planner
        .plan(&request, &mut rng)
        .map_err(|e| planner_error(&name, e))?;
    if !matches!(outcome.status, PlanStatus::Exact) {
        return Err(PipelineError::NoPath {
            uav_id: uav.uav_id.clone(),
            planner: name,
            status: format!("{:?}", outcome.status),
        });
    }
    let field = uav_field(scenario, uav);
    let smooth = |points: &[Point2]| {
        path::smooth(&request, points).map_err(|e| PipelineError::Path {
            uav_id: uav.uav_id.clone(),
            message: e.to_string(),
        })
    };
    // Swarm waypoints are optimised for their chain: keep them. RRT nodes are shortened
    // first; if the shortened chain enters a threat, the full node list is tried too.
    let mut waypoints = outcome.waypoints.clone();
    let mut chain = smooth(&waypoints)?;
    if !scenario.planner().method.is_swarm() {
        let pruned = path::prune_line_of_sight(&field, &outcome.waypoints);
        let pruned_chain = smooth(&pruned)?;
        if !path::chain_intersects(&field, &pruned_chain) || path::chain_intersects(&field, &chain)
        {
            waypoints = pruned;
            chain = pruned_chain;
        }
    }
    if path::chain_intersects(&field, &chain) {
        return Err(PipelineError::SmoothedPathEntersThreat {
            uav_id: uav.uav_id.clone(),
            radius_m: r_max_m,
            exposure_m: path::chain_exposure_m(&field, &chain),
        });
    }
    Ok(UavPath {
        uav_id: uav.uav_id.clone(),
        planner: name,
        stats: outcome.stats,
        polyline_length_m: path::polyline_length_m(&waypoints),
        waypoints,
        chain,
        r_max_m,
    })
}

/// Checks one UAV's final path from its primitives alone.
fn verify(
    uav: &ValidUav,
    field: &ThreatField,
    prims: &[Primitive],
    speed_mps: f64,
    target_arrival_s: f64,
) -> UavCheck {
    let mut max_gap_m: f64 = 0.0;
    for pair in prims.windows(2) {
        max_gap_m = max_gap_m.max(pair[0].end_point().distance(pair[1].start_point()));
    }
    let (start_error_m, end_error_m, end_heading_error_rad) = match (prims.first(), prims.last()) {
        (Some(first), Some(last)) => {
            let end: Pose2 = last.pose_at(last.length_m());
            (
                first.start_point().distance(uav.start.position),
                end.position.distance(uav.goal.position),
                angle::angle_diff(end.heading_rad, uav.goal.heading_rad).abs(),
            )
        }
        _ => (f64::INFINITY, f64::INFINITY, f64::INFINITY),
    };
    let exposure_m: f64 = prims.iter().map(|p| field.exposure_m(p)).sum();
    let min_radius_m = prims
        .iter()
        .filter_map(|p| match p {
            Primitive::Arc(a) if a.length_m() > 0.0 => Some(a.radius_m),
            _ => None,
        })
        .fold(f64::INFINITY, f64::min);
    let length_m: f64 = prims.iter().map(Primitive::length_m).sum();
    UavCheck {
        uav_id: uav.uav_id.clone(),
        max_gap_m,
        start_error_m,
        end_error_m,
        end_heading_error_rad,
        exposure_m,
        speed_in_range: uav.airframe.allows_speed(speed_mps),
        turn_radius_slack_m: min_radius_m - uav.airframe.radius_at(speed_mps),
        arrival_error_s: (length_m / speed_mps - target_arrival_s).abs(),
    }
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

/// Flies every UAV at its scheduled speed with a fixed time step.
fn simulate(scenario: &ValidScenario, schedule: &Schedule, step_s: f64) -> Simulation {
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
                    position_at(prims, &starts_m, &mut cursor, t * s.speed_mps)
                })
                .collect()
        })
        .collect();

    let flights = scenario
        .uavs()
        .iter()
        .zip(&schedule.uavs)
        .zip(&tracks)
        .map(|((uav, s), track)| {
            let field = uav_field(scenario, uav);
            let mut samples_in_threat = 0;
            let mut min_clearance_m = f64::INFINITY;
            for &p in track {
                if field.contains(p) {
                    samples_in_threat += 1;
                }
                min_clearance_m = min_clearance_m.min(field.clearance_m(p));
            }
            UavFlight {
                uav_id: uav.uav_id.clone(),
                samples: track.len(),
                samples_in_threat,
                min_clearance_m,
                arrival_s: s.arrival_s,
            }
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
            writeln!(
                f,
                "| {} | {} | {} | {:.3} | {:.3} | {} | {:.3} | {:.2} | {:.3} | {:.1e} | {} |",
                p.uav_id,
                p.planner,
                p.waypoints.len(),
                p.polyline_length_m / 1000.0,
                p.chain.length_m() / 1000.0,
                maneuver_text(&s.maneuver),
                s.path.length_m() / 1000.0,
                s.speed_mps,
                s.arrival_s,
                s.eta_error_s,
                if c.passed() { "yes" } else { "NO" },
            )?;
        }
        writeln!(f)?;
        let sim = &self.simulation;
        let inside: usize = sim.flights.iter().map(|fl| fl.samples_in_threat).sum();
        let samples: usize = sim.flights.iter().map(|fl| fl.samples).sum();
        let min_clear = sim
            .flights
            .iter()
            .map(|fl| fl.min_clearance_m)
            .fold(f64::INFINITY, f64::min);
        writeln!(
            f,
            "Simulation: {samples} samples at {} s, {inside} inside a threat, smallest clearance {:.1} m",
            sim.step_s, min_clear
        )?;
        if let Some((d, a, b)) = &sim.closest_approach {
            writeln!(f, "Closest approach between UAVs: {d:.1} m ({a} and {b})")?;
        }
        writeln!(
            f,
            "Verification: {}",
            if self.verified() {
                "every path is continuous, threat-free (exact), flyable at its speed, and arrives on time"
            } else {
                "FAILED (see the table)"
            }
        )
    }
}

fn maneuver_text(m: &sead_rendezvous::Maneuver) -> String {
    use sead_rendezvous::Maneuver;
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
