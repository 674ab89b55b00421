//! Plans one UAV across a 40 km field with IPSO-PPG and BERRT and prints both paths.
//!
//! `cargo run --release -p sead-ppg --example plan_one`

use sead_geom::{Pose2, ThreatField, ThreatSpec};
use sead_ppg::{
    BiRrt, PlanRequest, Planner, RrtParams, SwarmPlannerConfig, WaypointCount, ipso_ppg, path,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let c = |x: f64, y: f64, r: f64| ThreatSpec::Circle {
        center_m: [x, y],
        radius_m: r,
    };
    let field = ThreatField::from_specs(
        &[
            c(8_000.0, 8_500.0, 2_500.0),
            ThreatSpec::Triangle {
                center_m: [14_500.0, 13_500.0],
                side_m: 5_000.0,
                azimuth_rad: 0.785,
            },
            ThreatSpec::Ellipse {
                center_m: [20_000.0, 20_000.0],
                semi_minor_m: 2_000.0,
                axis_ratio: 2.0,
                azimuth_rad: -0.785,
            },
            c(26_500.0, 27_000.0, 3_000.0),
            ThreatSpec::Triangle {
                center_m: [33_000.0, 32_500.0],
                side_m: 4_500.0,
                azimuth_rad: -1.571,
            },
        ],
        0.0,
    )?;
    let start = Pose2::new(2_000.0, 2_000.0, std::f64::consts::FRAC_PI_4);
    let goal = Pose2::new(38_000.0, 38_000.0, std::f64::consts::FRAC_PI_4);
    // Turn radius 800 m (80 m/s at 0.1 rad/s), 200 m safety radius.
    let field = field.with_margin(200.0)?;
    let req = PlanRequest::new(start, goal, &field, 800.0);

    let config = SwarmPlannerConfig {
        waypoints: WaypointCount::Fixed(4),
        ..Default::default()
    };
    let planners: Vec<Box<dyn Planner>> = vec![
        Box::new(ipso_ppg(200, config)?),
        Box::new(BiRrt::new(
            RrtParams::default().with_max_iterations(20_000),
        )?),
    ];
    for planner in &planners {
        let mut rng = sead_swarm::derive_rng(2024, 0);
        let out = planner.plan(&req, &mut rng)?;
        let chain = path::smooth(&req, &out.waypoints)?;
        println!(
            "{:>9}: {:?}, {:.2} km polyline, {:.2} km Dubins, {} nodes, {} evaluations, {:.1} ms",
            planner.name(),
            out.status,
            out.stats.length_m / 1e3,
            chain.length_m() / 1e3,
            out.stats.nodes,
            out.stats.evaluations,
            out.stats.elapsed.as_secs_f64() * 1e3,
        );
        assert!(out.status.is_exact());
        assert!(!path::polyline_intersects(&field, &out.waypoints));
    }
    Ok(())
}
