//! Why a pair of UAVs was not separated: each UAV of every unresolved pair with its slack
//! (time to spare, `(T - launch) v_max - D`, metres), its speeds and turn radius, where the
//! closest approach is along its flight (arc length and time left) and the crossing angle.
//!
//! ```sh
//! cargo run --release -p sead-sim --example separation_diagnosis -- scenario.ron [seed]
//! ```

use std::process::ExitCode;

use sead_sim::pipeline::{PipelineError, PipelineOptions, plan_mission};
use sead_sim::scenario;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let Some(path) = args.next() else {
        eprintln!("usage: separation_diagnosis SCENARIO [SEED]");
        return ExitCode::FAILURE;
    };
    let mut s = match scenario::load_file(&path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    if let Some(seed) = args.next().and_then(|a| a.parse().ok()) {
        s.planner.seed = seed;
    }
    let valid = match s.validate() {
        Ok(v) => v,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    let plan = match plan_mission(&valid, &PipelineOptions::default()) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("planning failed: {e}");
            return ExitCode::FAILURE;
        }
    };
    let sched = &plan.schedule;
    println!(
        "{}: {} UAVs, reference {:.1} s, verified {}",
        plan.scenario_name,
        sched.uavs.len(),
        sched.reference_s,
        plan.verified()
    );
    if let Some(d) = &plan.separation.arrival_delay {
        println!("  {}", d.action());
    }
    for r in &plan.separation.resolved {
        println!("  resolved: {}", r.action());
    }
    for e in &plan.separation.unresolved {
        let PipelineError::NotSeparated {
            uav_a,
            uav_b,
            distance_m,
            time_s,
            ..
        } = e
        else {
            continue;
        };
        println!("unresolved {uav_a}-{uav_b}: {distance_m:.1} m at t = {time_s:.1} s");
        let mut headings = Vec::new();
        for id in [uav_a, uav_b] {
            let (Some(u), Some(v)) = (sched.uavs.iter().find(|u| &u.uav_id == id), valid.uav(id))
            else {
                continue;
            };
            let af = v.airframe;
            let flight_s = u.target_arrival_s - u.launch_s;
            let slack_m = flight_s * af.max_speed_mps() - u.original_length_m;
            let s_m = u.profile.distance_at_m((time_s - u.launch_s).max(0.0));
            let pose = u.path.pose_at(s_m);
            headings.push(pose.heading_rad);
            println!(
                "  {id}: launch {:.1} s, arrival {:.1} s, D {:.0} m, flown {:.0} m ({:?}), \
                 v [{:.1}, {:.1}] m/s, flying {:.2}-{:.2} m/s, r_max {:.0} m, slack {:.0} m \
                 ({:.1} s at v_max); at the closest approach {:.0} m and {:.1} s left",
                u.launch_s,
                u.arrival_s,
                u.original_length_m,
                u.path.length_m(),
                u.maneuver,
                af.min_speed_mps(),
                af.max_speed_mps(),
                u.profile.min_speed_mps(),
                u.profile.max_speed_mps(),
                af.r_max_m(),
                slack_m,
                slack_m / af.max_speed_mps(),
                u.path.length_m() - s_m,
                u.arrival_s - time_s,
            );
        }
        if let [ha, hb] = headings[..] {
            let d = (hb - ha).rem_euclid(std::f64::consts::TAU);
            let d = d.min(std::f64::consts::TAU - d);
            println!("  crossing angle {:.0} deg", d.to_degrees());
        }
    }
    ExitCode::SUCCESS
}
