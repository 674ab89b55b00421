//! Building a [`Report`] from a planned mission.

use sead_geom::{Point2, Pose2, Primitive};
use sead_ppg::PathObjective;
use sead_rendezvous::{Maneuver, PathChange, SpeedProfile, UavSchedule};

use super::{
    AirframeReport, ArrivalDelayReport, CheckReport, ClearanceReport, ClosestApproach,
    ConflictReport, FORMAT_VERSION, FailedUavReport, Generator, HoldingLoopReport, ManeuverReport,
    Outcome, Override, PathPiece, PlanningStatistics, PointReport, PoseReport, Report, RunSettings,
    ScenarioEcho, SpeedChangeReport, SpeedSection, SwarmObjective, TimeWindowReport, TurnDirection,
    UavReport, UavStatistics, UavStatus, scenario_sha256,
};
use crate::pipeline::{
    MissionPlan, PipelineError, PipelineOptions, UavCheck, UavFlight, UavPath, error_chain,
};
use crate::scenario::{Scenario, ValidScenario, ValidUav};
use crate::trajectory::{FlightSample, sample_profiled_flight};

/// What a report is built from.
#[derive(Clone, Copy, Debug)]
pub struct ReportInput<'a> {
    /// The scenario as read from its file (echoed in the report).
    pub source: &'a Scenario,
    /// The file name it was read from (no directory).
    pub source_name: &'a str,
    /// The checked scenario that was planned (after command-line overrides).
    pub scenario: &'a ValidScenario,
    /// The pipeline's options.
    pub options: &'a PipelineOptions,
    /// The command-line overrides applied.
    pub overrides: &'a [Override],
    /// The planned mission.
    pub plan: &'a MissionPlan,
}

impl From<Point2> for PointReport {
    fn from(p: Point2) -> Self {
        Self { x_m: p.x, y_m: p.y }
    }
}

impl From<Pose2> for PoseReport {
    fn from(p: Pose2) -> Self {
        Self {
            x_m: p.position.x,
            y_m: p.position.y,
            heading_rad: p.heading_rad,
        }
    }
}

/// The report of `input.plan`, and every UAV's simulated samples (scenario order), from
/// which the clearances and closest approaches are measured and `trajectory.csv` is written.
pub fn report_from_plan(input: &ReportInput<'_>) -> (Report, Vec<Vec<FlightSample>>) {
    let plan = input.plan;
    // The simulation's step: the requested one, coarsened when the samples would exceed
    // their cap.
    let step_s = plan.simulation.step_s;
    let flights: Vec<Vec<FlightSample>> = plan
        .schedule
        .uavs
        .iter()
        .map(|s| {
            sample_profiled_flight(s.primitives(), &s.profile, s.launch_s, s.arrival_s, step_s)
        })
        .collect();
    // UAVs of a pair that could not be separated are not verified.
    let unseparated: Vec<&str> = plan
        .separation
        .unresolved
        .iter()
        .flat_map(|e| match e {
            PipelineError::NotSeparated { uav_a, uav_b, .. } => {
                vec![uav_a.as_str(), uav_b.as_str()]
            }
            _ => Vec::new(),
        })
        .collect();
    let uavs: Vec<UavReport> = plan
        .paths
        .iter()
        .zip(&plan.schedule.uavs)
        .zip(&plan.checks)
        .zip(&plan.simulation.flights)
        .filter_map(|(((path, sched), check), flight)| {
            let uav = input.scenario.uav(&path.uav_id)?;
            let mut report =
                uav_report(uav, path, sched, (check, flight), plan.schedule.reference_s);
            if unseparated.contains(&uav.uav_id.as_str()) {
                report.status = UavStatus::NotVerified;
            }
            Some(report)
        })
        .collect();
    let failed_uavs = plan
        .failures
        .iter()
        .map(|f| FailedUavReport {
            uav_id: f.uav_id.clone(),
            target_id: input
                .scenario
                .uav(&f.uav_id)
                .map(|u| u.target_id.clone())
                .unwrap_or_default(),
            status: UavStatus::Failed,
            stage: f.stage.name().to_owned(),
            cause: error_chain(&f.error),
        })
        .collect();
    let samples: usize = plan.simulation.flights.iter().map(|f| f.samples).sum();
    let samples_in_threat: usize = plan
        .simulation
        .flights
        .iter()
        .map(|f| f.samples_in_threat)
        .sum();
    let min_clearance_m = uavs
        .iter()
        .filter_map(|u| u.min_clearance.map(|c| c.distance_m))
        .reduce(f64::min);
    let statistics = PlanningStatistics {
        evaluations: plan.paths.iter().map(|p| p.stats.evaluations).sum(),
        iterations: plan.paths.iter().map(|p| p.stats.iterations).sum(),
        maneuver_tries: plan.schedule.uavs.iter().map(|s| u64::from(s.tries)).sum(),
    };
    let separation_held = plan.separation.held();
    let report = Report {
        format_version: FORMAT_VERSION,
        generator: Generator::this_crate(),
        scenario: ScenarioEcho {
            source: input.source_name.to_owned(),
            sha256: scenario_sha256(input.source),
            scenario: input.source.clone(),
        },
        settings: RunSettings {
            planner: input.scenario.planner().clone(),
            planner_name: plan
                .paths
                .first()
                .map(|p| p.planner.clone())
                .unwrap_or_default(),
            swarm_objective: match input.options.swarm_objective {
                PathObjective::Polyline => SwarmObjective::Polyline,
                _ => SwarmObjective::DubinsChain,
            },
            simulation_step_s: step_s,
            separation_m: input.scenario.separation_m(),
            separation_layers: input.scenario.separation_layers().to_vec(),
            overrides: input.overrides.to_vec(),
        },
        outcome: Outcome {
            verified: plan.verified(),
            complete: !plan.is_partial(),
            separation_held,
            reference_time_s: plan.schedule.reference_s,
            max_eta_error_s: plan.schedule.max_eta_error_s(),
            min_clearance_m,
            samples,
            samples_in_threat,
            arrival_delay: plan
                .separation
                .arrival_delay
                .as_ref()
                .map(|d| ArrivalDelayReport {
                    delay_s: d.delay_s,
                    earliest_time_s: d.earliest_s,
                    pairs: d
                        .pairs
                        .iter()
                        .map(|(a, b)| [a.clone(), b.clone()])
                        .collect(),
                    action: d.action(),
                }),
        },
        uavs,
        failed_uavs,
        closest_approaches: closest_approaches(plan),
        conflicts: conflicts(plan),
        statistics,
    };
    (report, flights)
}

fn uav_report(
    uav: &ValidUav,
    path: &UavPath,
    sched: &UavSchedule,
    (check, flight): (&UavCheck, &UavFlight),
    reference_s: f64,
) -> UavReport {
    let dpl_before_m = path.chain.length_m();
    let original = path.chain.primitives();
    let passed = check.passed() && flight.samples_in_threat == 0;
    UavReport {
        uav_id: uav.uav_id.clone(),
        target_id: uav.target_id.clone(),
        status: if passed {
            UavStatus::Verified
        } else {
            UavStatus::NotVerified
        },
        airframe: AirframeReport {
            speed_min_mps: uav.airframe.min_speed_mps(),
            speed_max_mps: uav.airframe.max_speed_mps(),
            turn_rate_radps: uav.airframe.turn_rate_radps(),
            r_min_m: uav.airframe.r_min_m(),
            r_max_m: uav.airframe.r_max_m(),
            safety_radius_m: uav.safety_radius_m,
        },
        start: uav.start.into(),
        rendezvous: uav.goal.into(),
        waypoints: path.waypoints.iter().map(|&p| p.into()).collect(),
        polyline_length_m: path.polyline_length_m,
        dpl_before_m,
        dpl_after_m: sched.path.length_m(),
        time_window: TimeWindowReport {
            t_min_s: uav.launch_s + uav.airframe.min_time_s(dpl_before_m),
            t_max_s: uav.launch_s + uav.airframe.max_time_s(dpl_before_m),
        },
        maneuver: maneuver_report(&sched.maneuver, &original, sched.added_length_m()),
        speed_profile: speed_sections(&sched.profile, sched.launch_s),
        path: path_pieces(sched.primitives(), &sched.profile, sched.launch_s),
        launch_s: sched.launch_s,
        arrival_after_reference_s: sched.target_arrival_s - reference_s,
        target_arrival_s: sched.target_arrival_s,
        arrival_s: sched.arrival_s,
        eta_error_s: sched.eta_error_s,
        min_clearance: check.min_clearance.map(|c| ClearanceReport {
            distance_m: c.clearance_m,
            time_s: check.min_clearance_time_s,
            at: c.point.into(),
        }),
        check: CheckReport {
            passed,
            max_gap_m: check.max_gap_m,
            start_error_m: check.start_error_m,
            end_error_m: check.end_error_m,
            end_heading_error_rad: check.end_heading_error_rad,
            exposure_m: check.exposure_m,
            speed_in_range: check.speed_in_range,
            turn_radius_slack_m: check
                .turn_radius_slack_m
                .is_finite()
                .then_some(check.turn_radius_slack_m),
            profile_gap_m: check.profile_gap_m,
            arrival_error_s: check.arrival_error_s,
            samples: flight.samples,
            samples_in_threat: flight.samples_in_threat,
        },
        statistics: UavStatistics {
            planner: path.planner.clone(),
            nodes: path.stats.nodes,
            tree_size: path.stats.tree_size,
            evaluations: path.stats.evaluations,
            iterations: path.stats.iterations,
            deadline_reached: path.stats.deadline_reached(),
            best_fitness_per_iteration: path
                .stats
                .best_cost_history
                .iter()
                .map(|&c| c.is_finite().then_some(c))
                .collect(),
        },
    }
}

fn maneuver_report(m: &Maneuver, original: &[Primitive], added_m: f64) -> ManeuverReport {
    match *m {
        Maneuver::SpeedControl { speed_mps } => ManeuverReport::SpeedControl { speed_mps },
        Maneuver::Circling {
            loops,
            at_m,
            radius_m,
            counter_clockwise,
            speed_mps,
        } => ManeuverReport::Circling {
            loops,
            at_m,
            at: point_along(original, at_m).into(),
            radius_m,
            direction: if counter_clockwise {
                TurnDirection::Left
            } else {
                TurnDirection::Right
            },
            speed_mps,
            extra_length_m: added_m,
        },
        Maneuver::Detour {
            b1_m,
            b2_m,
            pose_b,
            extra_length_m,
            speed_mps,
        } => ManeuverReport::Detour {
            b1_m,
            b2_m,
            pose_b: pose_b.into(),
            extra_length_m,
            speed_mps,
        },
    }
}

/// The point at arc length `s_m` along `prims` (clamped to the ends).
fn point_along(prims: &[Primitive], s_m: f64) -> Point2 {
    let mut start_m = 0.0;
    for p in prims {
        let len = p.length_m();
        if s_m <= start_m + len {
            return p.point_at(s_m - start_m);
        }
        start_m += len;
    }
    prims.last().map(Primitive::end_point).unwrap_or_default()
}

/// The constant-speed sections of `profile` in time, after a launch at `launch_s`.
fn speed_sections(profile: &SpeedProfile, launch_s: f64) -> Vec<SpeedSection> {
    let mut from_s = launch_s;
    profile
        .sections()
        .iter()
        .map(|sec| {
            let to_s = from_s + sec.duration_s();
            let section = SpeedSection {
                from_s,
                to_s,
                speed_mps: sec.speed_mps,
            };
            from_s = to_s;
            section
        })
        .collect()
}

/// The flown primitives with their start times along `profile` after a launch at
/// `launch_s`.
fn path_pieces(prims: &[Primitive], profile: &SpeedProfile, launch_s: f64) -> Vec<PathPiece> {
    let mut start_m = 0.0;
    prims
        .iter()
        .map(|p| {
            let start_time_s = launch_s + profile.time_at_s(start_m);
            let length_m = p.length_m();
            start_m += length_m;
            match *p {
                Primitive::Segment(s) => PathPiece::Segment {
                    start_time_s,
                    length_m,
                    start: s.start.into(),
                    end: s.end.into(),
                },
                Primitive::Arc(a) => PathPiece::Arc {
                    start_time_s,
                    length_m,
                    center: a.center.into(),
                    radius_m: a.radius_m,
                    direction: if a.sweep_rad >= 0.0 {
                        TurnDirection::Left
                    } else {
                        TurnDirection::Right
                    },
                    start_angle_rad: a.start_angle_rad,
                    sweep_rad: a.sweep_rad,
                },
            }
        })
        .collect()
}

/// The certified closest approach of every pair of planned UAVs.
fn closest_approaches(plan: &MissionPlan) -> Vec<ClosestApproach> {
    plan.separation
        .approaches
        .iter()
        .map(|p| ClosestApproach {
            uav_a: p.uav_a.clone(),
            uav_b: p.uav_b.clone(),
            distance_m: p.approach.distance_m,
            lower_bound_m: p.approach.lower_bound_m,
            time_s: p.approach.time_s,
            a_at: p.approach.a_at.into(),
            b_at: p.approach.b_at.into(),
            separation_m: p.separation_m,
        })
        .collect()
}

/// The conflicts resolved, then those left.
fn conflicts(plan: &MissionPlan) -> Vec<ConflictReport> {
    let sep = &plan.separation;
    let resolved = sep.resolved.iter().map(|r| ConflictReport {
        uav_a: r.conflict.uav_a.clone(),
        uav_b: r.conflict.uav_b.clone(),
        distance_m: r.conflict.approach.lower_bound_m,
        shortfall_m: r.conflict.separation_m - r.conflict.approach.lower_bound_m,
        time_s: r.conflict.approach.time_s,
        a_at: r.conflict.approach.a_at.into(),
        b_at: r.conflict.approach.b_at.into(),
        separation_m: r.conflict.separation_m,
        resolution: Some(SpeedChangeReport {
            uav_id: r.changed_uav.clone(),
            split_m: r.split_m,
            first_mps: r.first_mps,
            second_mps: r.second_mps,
            holding_loop: match r.path_change {
                PathChange::Loops {
                    loops,
                    at_m,
                    radius_m,
                    counter_clockwise,
                } => Some(HoldingLoopReport {
                    loops,
                    at_m,
                    radius_m,
                    counter_clockwise,
                }),
                _ => None,
            },
            action: r.action(),
            after_m: r.after_m,
        }),
    });
    let unresolved = sep.unresolved.iter().filter_map(|e| match e {
        PipelineError::NotSeparated {
            uav_a,
            uav_b,
            distance_m,
            shortfall_m,
            time_s,
            a_at_m,
            b_at_m,
            separation_m,
        } => Some(ConflictReport {
            separation_m: *separation_m,
            uav_a: uav_a.clone(),
            uav_b: uav_b.clone(),
            distance_m: *distance_m,
            shortfall_m: *shortfall_m,
            time_s: *time_s,
            a_at: PointReport {
                x_m: a_at_m[0],
                y_m: a_at_m[1],
            },
            b_at: PointReport {
                x_m: b_at_m[0],
                y_m: b_at_m[1],
            },
            resolution: None,
        }),
        _ => None,
    });
    resolved.chain(unresolved).collect()
}

impl PathPiece {
    /// The geometric primitive of this piece.
    pub fn primitive(&self) -> Primitive {
        match *self {
            PathPiece::Segment { start, end, .. } => Primitive::Segment(sead_geom::Segment::new(
                Point2::new(start.x_m, start.y_m),
                Point2::new(end.x_m, end.y_m),
            )),
            PathPiece::Arc {
                center,
                radius_m,
                start_angle_rad,
                sweep_rad,
                ..
            } => Primitive::Arc(sead_geom::Arc {
                center: Point2::new(center.x_m, center.y_m),
                radius_m,
                start_angle_rad,
                sweep_rad,
            }),
        }
    }
}
