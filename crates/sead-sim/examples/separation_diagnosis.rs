//! Why a pair of UAVs was not separated: each UAV of every unresolved pair with its slack
//! (time to spare, `(T - launch) v_max - D`, metres), its speeds and turn radius, where the
//! closest approach is along its flight (arc length and time left) and the crossing angle.
//!
//! ```sh
//! cargo run --release -p sead-sim --example separation_diagnosis -- scenario.ron [seed]
//! cargo run --release -p sead-sim --example separation_diagnosis
//! ```
//!
//! Without arguments it diagnoses the workspace's `fixtures/study/separation-arrival-delay.ron`
//! (a pair that only a later common arrival separates) twice: held to the earliest arrival,
//! where the pair is left unseparated, and as the pipeline plans it, 40 s later. Outside the
//! workspace (the crate on its own) it falls back to the embedded paper scenario.

use std::path::Path;
use std::process::ExitCode;

use sead_sim::pipeline::{PipelineError, PipelineOptions, plan_mission};
use sead_sim::scenario::{self, PAPER_SEAD_NAME, PAPER_SEAD_RON, Scenario};

/// The study fixture of a pair inseparable at the ETA, when run from the workspace.
const WORKSPACE_FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../fixtures/study/separation-arrival-delay.ron"
);

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let runs: Vec<Scenario> = match args.next() {
        Some(path) => {
            let mut s = match scenario::load_file(&path) {
                Ok(s) => s,
                Err(e) => {
                    eprintln!("{e}");
                    return ExitCode::FAILURE;
                }
            };
            if let Some(seed) = args.next() {
                match seed.parse() {
                    Ok(seed) => s.planner.seed = seed,
                    Err(e) => {
                        eprintln!("SEED `{seed}`: {e}");
                        return ExitCode::FAILURE;
                    }
                }
            }
            vec![s]
        }
        None if Path::new(WORKSPACE_FIXTURE).is_file() => {
            let s = match scenario::load_file(WORKSPACE_FIXTURE) {
                Ok(s) => s,
                Err(e) => {
                    eprintln!("{e}");
                    return ExitCode::FAILURE;
                }
            };
            let mut held = s.clone();
            held.earliest_arrival = true;
            vec![held, s]
        }
        None => match scenario::parse_str(PAPER_SEAD_RON, PAPER_SEAD_NAME) {
            Ok(s) => vec![s],
            Err(e) => {
                eprintln!("{e}");
                return ExitCode::FAILURE;
            }
        },
    };
    for s in &runs {
        if let Err(message) = diagnose(s) {
            eprintln!("{message}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}

/// Plans `s` and prints its separation outcome, with the slack of each unresolved pair.
fn diagnose(s: &Scenario) -> Result<(), String> {
    let valid = s.validate().map_err(|e| e.to_string())?;
    let plan = plan_mission(&valid, &PipelineOptions::default())
        .map_err(|e| format!("planning failed: {e}"))?;
    if s.earliest_arrival {
        println!("held to the earliest arrival (earliest_arrival: true):");
    }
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
    Ok(())
}
