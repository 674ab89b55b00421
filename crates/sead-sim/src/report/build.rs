//! Building a [`Report`] from a planned mission.

use sead_geom::{Point2, Pose2, Primitive, ThreatField};
use sead_ppg::PathObjective;
use sead_rendezvous::{Maneuver, UavSchedule};

use super::{
    AirframeReport, CheckReport, ClearanceReport, ClosestApproach, FORMAT_VERSION, Generator,
    ManeuverReport, Outcome, Override, PathPiece, PlanningStatistics, PointReport, PoseReport,
    Report, RunSettings, ScenarioEcho, SpeedSection, SwarmObjective, TimeWindowReport,
    TurnDirection, UavReport, UavStatistics, scenario_sha256,
};
use crate::pipeline::{MissionPlan, PipelineOptions, UavCheck, UavFlight, UavPath};
use crate::scenario::{Scenario, ValidScenario, ValidUav};
use crate::trajectory::{FlightSample, sample_flight};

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
    /// The separation required between two flying UAVs, metres.
    pub min_separation_m: Option<f64>,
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
    let step_s = input.options.simulation_step_s;
    let flights: Vec<Vec<FlightSample>> = plan
        .schedule
        .uavs
        .iter()
        .map(|s| sample_flight(s.primitives(), s.speed_mps, s.arrival_s, step_s))
        .collect();
    let uavs: Vec<UavReport> = input
        .scenario
        .uavs()
        .iter()
        .zip(&plan.paths)
        .zip(&plan.schedule.uavs)
        .zip(&plan.checks)
        .zip(&plan.simulation.flights)
        .zip(&flights)
        .map(|(((((uav, path), sched), check), flight), samples)| {
            uav_report(
                uav,
                path,
                sched,
                (check, flight),
                samples,
                uav.threat_field(),
            )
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
    let ids: Vec<&str> = plan
        .schedule
        .uavs
        .iter()
        .map(|s| s.uav_id.as_str())
        .collect();
    let approaches = closest_approaches(&ids, &flights);
    let separation_held = input
        .min_separation_m
        .is_none_or(|d| approaches.iter().all(|c| c.distance_m >= d));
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
            min_separation_m: input.min_separation_m,
            overrides: input.overrides.to_vec(),
        },
        outcome: Outcome {
            verified: plan.verified() && separation_held,
            separation_held,
            reference_time_s: plan.schedule.reference_s,
            max_eta_error_s: plan.schedule.max_eta_error_s(),
            min_clearance_m,
            samples,
            samples_in_threat,
        },
        uavs,
        closest_approaches: approaches,
        statistics,
    };
    (report, flights)
}

fn uav_report(
    uav: &ValidUav,
    path: &UavPath,
    sched: &UavSchedule,
    (check, flight): (&UavCheck, &UavFlight),
    samples: &[FlightSample],
    field: &ThreatField,
) -> UavReport {
    let dpl_before_m = path.chain.length_m();
    let original = path.chain.primitives();
    UavReport {
        uav_id: uav.uav_id.clone(),
        target_id: uav.target_id.clone(),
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
            t_min_s: uav.airframe.min_time_s(dpl_before_m),
            t_max_s: uav.airframe.max_time_s(dpl_before_m),
        },
        maneuver: maneuver_report(&sched.maneuver, &original, sched.added_length_m()),
        speed_profile: vec![SpeedSection {
            from_s: 0.0,
            to_s: sched.arrival_s,
            speed_mps: sched.speed_mps,
        }],
        path: path_pieces(sched.primitives(), sched.speed_mps),
        target_arrival_s: sched.target_arrival_s,
        arrival_s: sched.arrival_s,
        eta_error_s: sched.eta_error_s,
        min_clearance: min_clearance(samples, field),
        check: CheckReport {
            passed: check.passed() && flight.samples_in_threat == 0,
            max_gap_m: check.max_gap_m,
            start_error_m: check.start_error_m,
            end_error_m: check.end_error_m,
            end_heading_error_rad: check.end_heading_error_rad,
            exposure_m: check.exposure_m,
            speed_in_range: check.speed_in_range,
            turn_radius_slack_m: check.turn_radius_slack_m,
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

/// The smallest clearance over `samples` (the first sample where it is smallest).
fn min_clearance(samples: &[FlightSample], field: &ThreatField) -> Option<ClearanceReport> {
    let mut clearance: Option<ClearanceReport> = None;
    for s in samples {
        let d = field.clearance_m(s.position);
        if d.is_finite() && clearance.is_none_or(|c| d < c.distance_m) {
            clearance = Some(ClearanceReport {
                distance_m: d,
                time_s: s.t_s,
                at: s.position.into(),
            });
        }
    }
    clearance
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

/// The flown primitives with their start times at `speed_mps`.
fn path_pieces(prims: &[Primitive], speed_mps: f64) -> Vec<PathPiece> {
    let mut start_m = 0.0;
    prims
        .iter()
        .map(|p| {
            let start_time_s = start_m / speed_mps;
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

/// The closest approach of every pair, over the samples where both fly.
fn closest_approaches(ids: &[&str], flights: &[Vec<FlightSample>]) -> Vec<ClosestApproach> {
    let mut out = Vec::new();
    for i in 0..flights.len() {
        for j in i + 1..flights.len() {
            let mut best: Option<ClosestApproach> = None;
            for (a, b) in flights[i].iter().zip(&flights[j]) {
                let d = a.position.distance(b.position);
                if best.as_ref().is_none_or(|c| d < c.distance_m) {
                    best = Some(ClosestApproach {
                        uav_a: ids[i].to_owned(),
                        uav_b: ids[j].to_owned(),
                        distance_m: d,
                        time_s: a.t_s,
                        a_at: a.position.into(),
                        b_at: b.position.into(),
                    });
                }
            }
            out.extend(best);
        }
    }
    out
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
