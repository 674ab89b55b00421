//! The whole mission pipeline on the paper scenarios.

use sead_geom::Primitive;
use sead_ppg::{InfeasibleReason, PathObjective, PlanStatus};
use sead_sim::pipeline::{FailedStage, MissionPlan, PipelineError, PipelineOptions, plan_mission};
use sead_sim::scenario::{self, PlannerKind, ValidScenario};

fn paper() -> ValidScenario {
    scenario::paper_sead().unwrap().validate().unwrap()
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

/// Every number of a plan that a result depends on, bit for bit.
fn fingerprint(plan: &MissionPlan) -> Vec<u64> {
    let mut bits = vec![plan.schedule.reference_s.to_bits()];
    for (p, s) in plan.paths.iter().zip(&plan.schedule.uavs) {
        bits.extend(
            p.waypoints
                .iter()
                .flat_map(|w| [w.x.to_bits(), w.y.to_bits()]),
        );
        bits.push(s.speed_mps.to_bits());
        bits.push(s.path.length_m().to_bits());
        bits.extend(s.primitives().iter().map(|prim| match prim {
            Primitive::Segment(seg) => seg.end.x.to_bits() ^ seg.end.y.to_bits(),
            Primitive::Arc(a) => a.center.x.to_bits() ^ a.sweep_rad.to_bits(),
        }));
    }
    bits
}

#[test]
fn paper_mission_is_planned_verified_and_simulated() {
    let plan = plan_mission(&paper(), &PipelineOptions::default()).unwrap();
    assert_eq!(plan.paths.len(), 8);
    assert!(plan.verified(), "{plan}");
    // Everyone arrives at the ETA, which is the largest minimum flight time (Eq. 19).
    let eta = plan.schedule.reference_s;
    let largest_t_min = plan
        .schedule
        .uavs
        .iter()
        .zip(paper().uavs())
        .map(|(s, u)| u.airframe.min_time_s(s.original_length_m))
        .fold(0.0, f64::max);
    assert!((eta - largest_t_min).abs() < 1e-9);
    for (s, f) in plan.schedule.uavs.iter().zip(&plan.simulation.flights) {
        assert!((s.arrival_s - eta).abs() < 1e-6);
        assert_eq!(f.samples_in_threat, 0);
        assert!(f.min_clearance_m >= 0.0);
    }
    for c in &plan.checks {
        assert!(c.passed(), "{c:?}");
        assert_eq!(c.exposure_m, 0.0);
    }
}

#[test]
fn same_seed_gives_bit_identical_missions_on_one_and_two_threads() {
    let valid = paper();
    let one = in_pool(1, || {
        plan_mission(&valid, &PipelineOptions::default()).unwrap()
    });
    let two = in_pool(2, || {
        plan_mission(&valid, &PipelineOptions::default()).unwrap()
    });
    assert_eq!(fingerprint(&one), fingerprint(&two));
}

#[test]
fn another_seed_gives_another_mission() {
    let mut s = scenario::paper_sead().unwrap();
    s.planner.seed = 99;
    let other = plan_mission(&s.validate().unwrap(), &PipelineOptions::default()).unwrap();
    let base = plan_mission(&paper(), &PipelineOptions::default()).unwrap();
    // Every path checks out; whether every pair keeps 100 m depends on the paths (with seed
    // 99, U3 on a detour at its v_min and U4 at its v_max, which sets the ETA, fly side by
    // side 87 m apart: neither speed can change, so the plan names the pair).
    assert!(other.paths_verified(), "{other}");
    assert!(base.verified(), "{base}");
    assert_ne!(fingerprint(&other), fingerprint(&base));
}

#[test]
fn ipso_planner_also_gives_a_verified_mission() {
    let mut s = scenario::paper_sead().unwrap();
    s.planner.method = PlannerKind::IpsoPpg;
    let plan = plan_mission(&s.validate().unwrap(), &PipelineOptions::default()).unwrap();
    assert!(plan.paths_verified(), "{plan}");
    assert!(plan.paths.iter().all(|p| p.planner == "IPSO-PPG"));
    // IPSO's U3 and U6 pass each other head-on in the same gap, 22.6 m apart: no speed
    // profile moves a head-on encounter, so the pair is named, with where, when and how much.
    for e in &plan.separation.unresolved {
        let PipelineError::NotSeparated {
            uav_a, shortfall_m, ..
        } = e
        else {
            panic!("{e}");
        };
        assert!(!uav_a.is_empty() && *shortfall_m > 0.0);
    }
    assert_eq!(plan.verified(), plan.separation.held());
}

#[test]
fn the_paper_polyline_objective_is_reported_when_smoothing_enters_a_threat() {
    // With the paper's polyline fitness the smoothed path of U1 (seed 1) enters a threat in
    // this scenario; the pipeline must say so, naming the UAV, rather than fly it.
    let options = PipelineOptions {
        swarm_objective: PathObjective::Polyline,
        ..PipelineOptions::default()
    };
    let two_threads = in_pool(2, || plan_mission(&paper(), &options));
    // The UAV fails alone: the others are planned and the plan is partial.
    let plan = plan_mission(&paper(), &options).unwrap();
    let failure = plan
        .failures
        .first()
        .unwrap_or_else(|| panic!("expected the smoothed path to enter a threat:\n{plan}"));
    assert_eq!(
        failure.uav_id, "U1",
        "the first failing UAV in scenario order"
    );
    assert_eq!(failure.stage, FailedStage::Smoothing);
    let PipelineError::SmoothedPathEntersThreat { exposure_m, .. } = &failure.error else {
        panic!("unexpected error {}", failure.error);
    };
    // The hint fits the case: a swarm planner already, so drop the polyline objective.
    let text = failure.error.to_string();
    assert!(text.contains("drop --polyline-objective"), "{text}");
    assert!(!text.contains("try a swarm planner"), "{text}");
    assert!(*exposure_m > 0.0);
    assert!(plan.is_partial() && !plan.verified());
    assert!(plan.paths.iter().all(|p| p.uav_id != "U1"));
    assert_eq!(plan.paths.len() + plan.failures.len(), 8);
    let ids = |p: &MissionPlan| {
        p.failures
            .iter()
            .map(|f| f.uav_id.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(
        ids(&two_threads.unwrap()),
        ids(&plan),
        "same failures on two threads"
    );
}

#[test]
fn bad_simulation_step_is_a_typed_error() {
    let options = PipelineOptions {
        simulation_step_s: 0.0,
        ..PipelineOptions::default()
    };
    assert!(matches!(
        plan_mission(&paper(), &options),
        Err(PipelineError::InvalidOption {
            name: "simulation_step_s",
            ..
        })
    ));
}

#[test]
fn an_rrt_out_of_budget_reports_its_typed_status() {
    let mut s = scenario::paper_sead().unwrap();
    s.planner.method = PlannerKind::Rrt;
    s.planner.rrt.iterations = 1;
    // Every UAV fails: no mission, and every failure is named.
    match plan_mission(&s.validate().unwrap(), &PipelineOptions::default()) {
        Err(PipelineError::NoUavPlanned { failures }) => {
            assert_eq!(failures.len(), 8);
            assert!(failures.iter().all(|f| f.stage == FailedStage::Planning));
            let PipelineError::NoPath {
                uav_id,
                planner,
                status:
                    PlanStatus::Infeasible {
                        reason: InfeasibleReason::BudgetExhausted { iterations, .. },
                    },
            } = &failures[0].error
            else {
                panic!("unexpected error {}", failures[0].error);
            };
            assert_eq!(uav_id, "U1");
            assert_eq!(planner, "RRT");
            assert_eq!(*iterations, 1);
        }
        Ok(plan) => panic!("one sample cannot reach the goal:\n{plan}"),
        Err(e) => panic!("unexpected error {e}"),
    }
}
