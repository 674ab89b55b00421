//! The whole mission pipeline on the paper scenarios.

use sead_geom::Primitive;
use sead_ppg::PathObjective;
use sead_sim::pipeline::{MissionPlan, PipelineError, PipelineOptions, plan_mission};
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
fn a_smoothed_path_entering_a_threat_is_rescued_by_the_reference() {
    // With the paper's polyline fitness the smoothed path of U1 (seed 1) enters a threat in
    // this scenario; the pipeline then reruns the swarm seeded with the reference path, or
    // flies the reference path, and the mission is verified, the same on two threads.
    let options = PipelineOptions {
        swarm_objective: PathObjective::Polyline,
        ..PipelineOptions::default()
    };
    let plan = plan_mission(&paper(), &options).unwrap();
    assert!(plan.verified(), "{plan}");
    let u1 = &plan.paths[0];
    assert!(
        u1.planner == "IBats-PPG + reference seed" || u1.planner == "Reference",
        "{}",
        u1.planner
    );
    let two_threads = in_pool(2, || plan_mission(&paper(), &options)).unwrap();
    assert_eq!(fingerprint(&plan), fingerprint(&two_threads));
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
fn an_rrt_out_of_budget_is_rescued_by_the_reference() {
    let mut s = scenario::paper_sead().unwrap();
    s.planner.method = PlannerKind::Rrt;
    s.planner.rrt.iterations = 1;
    let plan = plan_mission(&s.validate().unwrap(), &PipelineOptions::default()).unwrap();
    // Every UAV gets a flyable path (the separation stage may still find two of the
    // rescued paths too close: that is its verdict, not the planning stage's).
    assert!(plan.failures.is_empty(), "{plan}");
    assert_eq!(plan.paths.len(), 8);
    assert!(plan.checks.iter().all(|c| c.exposure_m == 0.0), "{plan}");
    for p in &plan.paths {
        assert!(
            ["Reference", "Direct", "IBats-PPG + reference seed"].contains(&p.planner.as_str()),
            "{}: {}",
            p.uav_id,
            p.planner
        );
    }
}

#[test]
fn a_passed_deadline_still_gives_a_verified_plan_marked_as_cut_short() {
    let mut s = scenario::paper_sead().unwrap();
    s.planner.deadline_s = Some(0.0);
    let plan = plan_mission(&s.validate().unwrap(), &PipelineOptions::default()).unwrap();
    assert!(plan.verified(), "{plan}");
    assert!(plan.paths.iter().any(|p| p.stats.deadline_reached()));
    let text = plan.to_string();
    assert!(text.contains("Planning deadline reached"), "{text}");
}

#[test]
fn a_threat_free_direct_path_is_flown_without_a_search() {
    let mut s = scenario::paper_sead().unwrap();
    s.threats.clear();
    let plan = plan_mission(&s.validate().unwrap(), &PipelineOptions::default()).unwrap();
    assert!(plan.verified(), "{plan}");
    for p in &plan.paths {
        assert_eq!(p.planner, "Direct", "{}", p.uav_id);
        assert_eq!(p.waypoints.len(), 2);
        assert_eq!(p.stats.evaluations, 0);
    }
}

#[test]
fn kilometre_coordinates_in_metre_fields_draw_a_warning() {
    assert!(paper().unit_warnings().is_empty());
    let mut s = scenario::paper_sead().unwrap();
    s.area.max_m = [40.0, 40.0];
    for u in &mut s.uavs {
        u.start.position_m = [u.start.position_m[0] / 1e3, u.start.position_m[1] / 1e3];
    }
    for t in &mut s.targets {
        t.position_m = [t.position_m[0] / 1e3, t.position_m[1] / 1e3];
        t.attack_radius_m /= 1e3;
        for r in &mut t.rendezvous {
            r.position_m = [r.position_m[0] / 1e3, r.position_m[1] / 1e3];
        }
    }
    s.threats.clear();
    s.separation_m = Some(0.1);
    let warnings = s.validate().unwrap().unit_warnings();
    assert_eq!(warnings.len(), 1);
    assert!(warnings[0].contains("kilometres"), "{}", warnings[0]);
}
