//! The mission pipeline: plan every UAV's waypoints in parallel, make them flyable (Dubins
//! chains at `r_max`), coordinate the arrival, then verify and simulate the result
//! independently of the planners (paper Secs. 3-5 end to end).
//!
//! Each UAV's threats, inflated by its safety radius, are built once and used by every
//! stage. Stages, per UAV `i` with the stream `derive_rng(seed, i)` (so a UAV's plan does not
//! depend on the thread count or on the other UAVs):
//!
//! 1. **Waypoints** with the scenario's planner, built once by
//!    [`sead_ppg::build_planner`]. The swarm planners use the Dubins chain objective (beyond
//!    the paper: the fitness measures the smoothed path and penalises its exact intrusions, so
//!    smoothing cannot bring back an intrusion the polyline avoided).
//! 2. **Flyable chain** ([`sead_ppg::flyable_path`]): RRT paths are first shortened by
//!    line-of-sight pruning, since a Dubins chain through nodes 150 m apart at an 800 m turn
//!    radius would loop at every node; then the paper's point-at-next headings, the terminal
//!    attack heading, radius `r_max = v_max / omega`. The chain must clear the UAV's threats,
//!    checked exactly; otherwise the plan fails with a clear error. Stages 1-2 give each
//!    UAV's [`UavPath`] (module `plan`).
//! 3. **Rendezvous** (sead-rendezvous): ETA, speed control, circling or detour.
//! 4. **Verification** ([`UavCheck`], module `verify`), from the final primitives only: continuity, end poses,
//!    exact exposure, speeds in range, turn radius >= v / omega at the speed flown, arrival
//!    times.
//! 5. **Simulation** ([`Simulation`], module `simulate`): a time-stepped flight of every UAV at its scheduled
//!    speed, each sample tested against the threats with the point test alone (a check that
//!    shares no code path with the exact primitive queries), and the closest approach between
//!    UAVs.

mod plan;
mod rescue;
mod simulate;
mod verify;

use std::fmt;

use sead_geom::ThreatField;
use sead_ppg::{FlyableError, PathObjective, PlanStatus, PlannerKind, PpgError};
use sead_rendezvous::{Leg, RendezvousError, Schedule, coordinate};
use sead_swarm::derive_rng;

use crate::scenario::{ValidScenario, ValidUav};

pub use plan::{UavPath, planner_config};
pub use simulate::{Simulation, UavFlight};
pub use verify::UavCheck;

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
    /// The scenario's planner settings are rejected by the planner.
    #[error("planner {} rejects its settings", kind.display_name())]
    PlannerConfig {
        /// The planner.
        kind: PlannerKind,
        /// The planner's error.
        #[source]
        source: PpgError,
    },
    /// The planner rejected the request.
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
        /// The planner's status (approximate or infeasible).
        status: PlanStatus,
    },
    /// The Dubins chain through the waypoints enters a threat.
    #[error(
        "UAV {uav_id}: the flyable (Dubins, r = {radius_m:.0} m) path through the waypoints \
         enters a threat over {exposure_m:.1} m; {hint}"
    )]
    SmoothedPathEntersThreat {
        /// The UAV.
        uav_id: String,
        /// Turn radius of the chain, metres.
        radius_m: f64,
        /// Length of the chain inside threats, metres.
        exposure_m: f64,
        /// What to try instead, for the planner and objective used.
        hint: &'static str,
    },
    /// The flyable path through the waypoints could not be built.
    #[error("UAV {uav_id}: no flyable path through the waypoints")]
    Path {
        /// The UAV.
        uav_id: String,
        /// Why.
        #[source]
        source: FlyableError,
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

/// What [`plan_mission_observed`] reports as it goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Progress<'a> {
    /// The planning stage starts for this many UAVs.
    PlanningStarted {
        /// Number of UAVs.
        uavs: usize,
    },
    /// One UAV's flyable path is done (in any order: UAVs are planned in parallel).
    UavPlanned {
        /// The UAV.
        uav_id: &'a str,
        /// It has a flyable path (otherwise the mission fails with its error).
        ok: bool,
    },
    /// A later stage starts.
    Stage(Stage),
}

/// The stages after planning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Stage {
    /// The cooperative rendezvous.
    Rendezvous,
    /// The independent verification.
    Verification,
    /// The flight simulation.
    Simulation,
}

impl Stage {
    /// The stage in words.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Rendezvous => "rendezvous",
            Stage::Verification => "verification",
            Stage::Simulation => "simulation",
        }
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
    plan_mission_observed(scenario, options, &|_| {})
}

/// [`plan_mission`], telling `observer` about each UAV planned and each stage started (for
/// a progress bar); the result is the same.
///
/// # Errors
/// As [`plan_mission`].
pub fn plan_mission_observed(
    scenario: &ValidScenario,
    options: &PipelineOptions,
    observer: &(dyn Fn(Progress<'_>) + Sync),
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
    // Each stage tests a UAV against ValidUav::threat_field: its threats inflated by its
    // safety radius, built once, during validation.
    observer(Progress::PlanningStarted {
        uavs: scenario.uavs().len(),
    });
    let paths = plan::plan_paths(scenario, options.swarm_objective, observer)?;
    observer(Progress::Stage(Stage::Rendezvous));
    let schedule = coordinate_arrival(scenario, &paths)?;
    observer(Progress::Stage(Stage::Verification));
    let checks = verify::verify_all(scenario, &schedule);
    observer(Progress::Stage(Stage::Simulation));
    let simulation = simulate::simulate(scenario, &schedule, options.simulation_step_s);
    Ok(MissionPlan {
        scenario_name: scenario.name().to_owned(),
        paths,
        schedule,
        checks,
        simulation,
    })
}

/// The rendezvous stage: every UAV's leg from its flyable chain, coordinated in the arrival
/// mode of the scenario with the stream after every UAV's planning stream.
fn coordinate_arrival(
    scenario: &ValidScenario,
    paths: &[UavPath],
) -> Result<Schedule, PipelineError> {
    let legs = scenario
        .uavs()
        .iter()
        .zip(paths)
        .map(|(uav, p)| Leg::from_chain(uav.uav_id.clone(), &p.chain, uav.airframe))
        .collect::<Result<Vec<_>, _>>()?;
    // Maneuvers are checked against the field of the UAV with the largest safety radius: one
    // field serves the whole team, and a larger margin is only more conservative.
    let widest = scenario
        .uavs()
        .iter()
        .reduce(|a, b| {
            if b.safety_radius_m > a.safety_radius_m {
                b
            } else {
                a
            }
        })
        .map(ValidUav::threat_field);
    let no_threats = ThreatField::new(Vec::new());
    let rendezvous_field = widest.unwrap_or(&no_threats);
    let mut rng = derive_rng(scenario.planner().seed, scenario.uavs().len() as u64);
    Ok(coordinate(
        &legs,
        scenario.arrival(),
        rendezvous_field,
        &mut rng,
    )?)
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
                "| {} | {} | {} | {:.3} | {:.3} | {} | {:.3} | {:.2} | {:.3} | {} | {} |",
                p.uav_id,
                p.planner,
                p.waypoints.len(),
                p.polyline_length_m / 1000.0,
                p.chain.length_m() / 1000.0,
                maneuver_text(&s.maneuver),
                s.path.length_m() / 1000.0,
                s.speed_mps,
                s.arrival_s,
                crate::summary::seconds_text(s.eta_error_s),
                if c.passed() { "yes" } else { "NO" },
            )?;
        }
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
