//! The large scenario of the browser test: 50 UAVs and 2 000 threats, generated from a seed.
//!
//! 50 UAVs start on the west side of a 60 km x 78 km area, 25 degrees off east (so every
//! path turns), each in its own lane 1.5 km apart; every fifth UAV starts 4 km further east than the one before, so the
//! short ones must lose time (speed control, and circling loops where speed is not enough).
//! 10 targets stand on the east side with five rendezvous points each, one at the end of
//! every lane (attack heading east). 2 000 threats of the four shapes fill the band between
//! x = 28 km and 48 km, each clear of every lane by 300 m, so an RRT path pruned to the
//! straight lane is threat-free and the test plans in seconds. Written as JSON (the scenario
//! format's field names), so `sead plan` reads it exactly as it reads a user's file.

use rand::Rng;
use rand_pcg::Pcg64Mcg;
use serde_json::{Value, json};

/// Number of UAVs.
pub const UAVS: usize = 50;
/// Number of threats.
pub const THREATS: usize = 2000;
const TARGETS: usize = 10;
const LANE_M: f64 = 1_500.0;
const AREA_M: [f64; 2] = [60_000.0, 78_000.0];
/// The band the threats fill, x from..to, metres.
const THREAT_BAND_M: [f64; 2] = [28_000.0, 48_000.0];
/// How far every threat keeps from every lane, metres.
const LANE_CLEARANCE_M: f64 = 300.0;

fn lane_y(i: usize) -> f64 {
    1_500.0 + i as f64 * LANE_M
}

/// The scenario as JSON text, from `seed`.
pub fn scenario_json(seed: u64) -> String {
    let mut rng = Pcg64Mcg::new(u128::from(seed) | 1);
    let uavs: Vec<Value> = (0..UAVS)
        .map(|i| {
            json!({
                "uav_id": format!("U{}", i + 1),
                "start": {"position_m": [1_500.0 + 5_500.0 * (i % 5) as f64, lane_y(i)], "heading_deg": if i % 2 == 0 { 25.0 } else { -25.0 }},
                "speed_range_mps": [50.0, 80.0],
                "turn_rate_radps": 0.1,
            })
        })
        .collect();
    let per_target = UAVS / TARGETS;
    let targets: Vec<Value> = (0..TARGETS)
        .map(|j| {
            let mid = (lane_y(j * per_target) + lane_y(j * per_target + per_target - 1)) / 2.0;
            let rendezvous: Vec<Value> = (0..per_target)
                .map(|k| {
                    let i = j * per_target + k;
                    json!({
                        "uav_id": format!("U{}", i + 1),
                        "position_m": [52_000.0, lane_y(i)],
                        "attack_heading_deg": 0.0,
                    })
                })
                .collect();
            json!({
                "target_id": format!("T{}", j + 1),
                "position_m": [53_000.0, mid],
                "attack_radius_m": 3_500.0,
                "rendezvous": rendezvous,
            })
        })
        .collect();
    let mut threats = Vec::with_capacity(THREATS);
    while threats.len() < THREATS {
        if let Some(t) = threat(&mut rng, threats.len() % 4) {
            threats.push(t);
        }
    }
    let scenario = json!({
        "name": "browser-50x2000",
        "description": "Generated for the viewer's browser test: 50 UAVs, 10 targets, 2000 threats",
        "area": {"min_m": [0.0, 0.0], "max_m": AREA_M},
        "uavs": uavs,
        "targets": targets,
        "threats": threats,
        "planner": {
            "method": "Rrt",
            "seed": seed,
            "rrt": {"step_m": 600.0, "max_step_m": 1_200.0, "iterations": 5_000, "goal_tolerance_m": 500.0},
        },
        "arrival": "Simultaneous",
    });
    serde_json::to_string_pretty(&scenario).unwrap_or_default()
}

/// One threat of the `shape`-th kind (circle, triangle, ellipse, polygon) at a random place,
/// or `None` when it would come within [`LANE_CLEARANCE_M`] of a lane.
fn threat(rng: &mut Pcg64Mcg, shape: usize) -> Option<Value> {
    let c = [
        rng.random_range(THREAT_BAND_M[0]..THREAT_BAND_M[1]),
        rng.random_range(0.0..AREA_M[1]),
    ];
    let azimuth_rad = rng.random_range(0.0..std::f64::consts::TAU);
    let (spec, bounding_radius_m) = match shape {
        0 => {
            let r = rng.random_range(100.0..250.0);
            (json!({"Circle": {"center_m": c, "radius_m": r}}), r)
        }
        1 => {
            let side = rng.random_range(200.0..450.0);
            let spec =
                json!({"Triangle": {"center_m": c, "side_m": side, "azimuth_rad": azimuth_rad}});
            (spec, side / 3f64.sqrt())
        }
        2 => {
            let b = rng.random_range(60.0..120.0);
            let ratio = rng.random_range(1.3..2.2);
            let spec = json!({"Ellipse": {
                "center_m": c, "semi_minor_m": b, "axis_ratio": ratio, "azimuth_rad": azimuth_rad}});
            (spec, b * ratio)
        }
        _ => {
            // A regular pentagon or hexagon: strictly convex, counter-clockwise.
            let n = 5 + rng.random_range(0..2);
            let r = rng.random_range(100.0..250.0);
            let vertices: Vec<[f64; 2]> = (0..n)
                .map(|k| {
                    let a = azimuth_rad + k as f64 * std::f64::consts::TAU / n as f64;
                    [c[0] + r * a.cos(), c[1] + r * a.sin()]
                })
                .collect();
            (json!({"Polygon": {"vertices_m": vertices}}), r)
        }
    };
    let nearest_lane = (0..UAVS)
        .map(|i| (c[1] - lane_y(i)).abs())
        .fold(f64::INFINITY, f64::min);
    (nearest_lane >= bounding_radius_m + LANE_CLEARANCE_M).then_some(spec)
}
