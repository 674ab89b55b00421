//! The Proof of "verified means safe": over generated small scenarios (seeded), every plan
//! reported verified has every pair at least `separation_m` apart at all times (checked by
//! an independent dense sampling of the flights), zero threat exposure with the safety
//! radius (exact, and no dense sample inside), every speed and turn radius in range, and
//! every arrival within 1e-6 s of its target.

use proptest::prelude::*;
use sead_geom::{Primitive, ThreatSpec};
use sead_rendezvous::PathChange;
use sead_sim::pipeline::{PipelineOptions, plan_mission};
use sead_sim::scenario::{PlannerKind, Scenario, parse_str};
use sead_sim::trajectory::sample_profiled_flight;

const BASE: &str = r#"(
    name: "prop-safety",
    area: (min_m: (0.0, 0.0), max_m: (12000.0, 12000.0)),
    uavs: [
        (uav_id: "U0", start: (position_m: (1000.0, 1000.0), heading_deg: 90.0),
         speed_range_mps: (50.0, 70.0), turn_rate_radps: 0.12),
    ],
    targets: [
        (target_id: "T", position_m: (6000.0, 11000.0), attack_radius_m: 6000.0, rendezvous: [
            (uav_id: "U0", position_m: (6000.0, 10500.0), attack_heading_deg: 90.0),
        ]),
    ],
    planner: (method: Rrt, rrt: (step_m: 400.0, max_step_m: 800.0, iterations: 3000)),
)"#;

/// One generated UAV: start x, goal slot, speed range, planner seed part.
type UavGen = (f64, usize, (f64, f64));

/// A scenario whose UAVs start along the bottom and reach goals along the top in shuffled
/// order (so paths cross), with a few circles between and a scenario-level safety radius.
fn scenario(uavs: &[UavGen], threats: &[(f64, f64, f64)], safety_m: f64, seed: u64) -> Scenario {
    let mut s = parse_str(BASE, "prop-safety.ron").unwrap();
    let uav = s.uavs[0].clone();
    let rv = s.targets[0].rendezvous[0].clone();
    s.uavs.clear();
    s.targets[0].rendezvous.clear();
    let mut used = Vec::new();
    for (i, &(x, slot, (lo, dv))) in uavs.iter().enumerate() {
        // Goal slots 1.2 km apart, each used once: rendezvous points keep the separation.
        let mut slot = slot % 8;
        while used.contains(&slot) {
            slot = (slot + 1) % 8;
        }
        used.push(slot);
        let mut u = uav.clone();
        u.uav_id = format!("U{i}");
        u.start.position_m = [1500.0 + x, 1000.0];
        u.speed_range_mps = [lo, lo + dv];
        s.uavs.push(u);
        let mut r = rv.clone();
        r.uav_id = format!("U{i}");
        r.position_m = [1800.0 + 1200.0 * slot as f64, 10500.0];
        s.targets[0].rendezvous.push(r);
    }
    s.threats = threats
        .iter()
        .map(|&(x, y, r)| ThreatSpec::Circle {
            center_m: [x, y],
            radius_m: r,
        })
        .collect();
    s.safety_radius_m = Some(safety_m);
    s.separation_m = Some(100.0);
    s.planner.method = PlannerKind::Rrt;
    s.planner.seed = seed;
    s
}

fn uav_gen() -> impl Strategy<Value = UavGen> {
    (0.0..9000.0f64, 0usize..8, (40.0..60.0f64, 0.0..30.0f64))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn every_verified_plan_is_safe(
        uavs in prop::collection::vec(uav_gen(), 2..5),
        threats in prop::collection::vec((2000.0..10000.0f64, 4000.0..8000.0f64, 200.0..700.0f64), 0..3),
        safety_m in 0.0..150.0f64,
        seed in 0u64..1000,
    ) {
        let s = scenario(&uavs, &threats, safety_m, seed);
        // A generated start may fall inside a threat: that scenario is rejected, not planned.
        let Ok(valid) = s.validate() else { return Ok(()) };
        let Ok(plan) = plan_mission(&valid, &PipelineOptions::default()) else { return Ok(()) };
        // SEAD_PROP_COUNTS=1 (with --nocapture) prints each case's outcome, for counting.
        if std::env::var_os("SEAD_PROP_COUNTS").is_some() {
            let loops = plan.separation.resolved.iter().filter(|r| r.path_change != PathChange::None).count();
            eprintln!(
                "prop-safety: verified {} resolutions {} holding {}",
                plan.verified(),
                plan.separation.resolved.len(),
                loops
            );
        }
        if !plan.verified() {
            return Ok(());
        }
        let step_s = 0.05;
        let mut tracks = Vec::new();
        for u in &plan.schedule.uavs {
            let uav = valid.uav(&u.uav_id).unwrap();
            let field = uav.threat_field();
            // Zero exposure with the safety radius, exactly and at every dense sample.
            let exposure: f64 = u.primitives().iter().map(|p| field.exposure_m(p)).sum();
            prop_assert_eq!(exposure, 0.0);
            let samples = sample_profiled_flight(u.primitives(), &u.profile, u.launch_s, u.arrival_s, step_s);
            for smp in &samples {
                prop_assert!(!field.contains(smp.position), "{} inside at {}", u.uav_id, smp.t_s);
            }
            // Speeds and turn radii in range.
            let airframe = uav.airframe;
            for sec in u.profile.sections() {
                prop_assert!(airframe.allows_speed(sec.speed_mps), "{} {}", u.uav_id, sec.speed_mps);
            }
            let fastest = u.profile.max_speed_mps();
            for p in u.primitives() {
                if let Primitive::Arc(a) = p {
                    prop_assert!(a.radius_m >= airframe.radius_at(fastest) - 1e-6);
                }
            }
            // On time.
            prop_assert!((u.profile.duration_s() - u.target_arrival_s).abs() <= 1e-6);
            prop_assert!((u.arrival_s - u.target_arrival_s).abs() <= 1e-6);
            tracks.push(samples);
        }
        // Every pair at least the separation apart at every common sample.
        for a in 0..tracks.len() {
            for b in a + 1..tracks.len() {
                for (pa, pb) in tracks[a].iter().zip(&tracks[b]) {
                    let d = pa.position.distance(pb.position);
                    prop_assert!(d >= 100.0 - 1e-6, "U{a} U{b} {d} m at {} s", pa.t_s);
                }
            }
        }
    }
}
