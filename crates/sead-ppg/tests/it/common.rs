//! Shared fixtures.

use sead_geom::{Point2, Pose2, ThreatField, ThreatSpec};
use sead_ppg::{
    PathObjective, Planner, PlannerConfig, PlannerKind, RrtParams, RrtStarParams,
    SwarmPlannerConfig, WaypointCount, build_planner,
};

/// A 12 km crossing with four threats of the three shapes across the direct line.
pub fn crossing_field() -> ThreatField {
    ThreatField::from_specs(
        &[
            ThreatSpec::Circle {
                center_m: [3_000.0, 3_200.0],
                radius_m: 1_200.0,
            },
            ThreatSpec::Triangle {
                center_m: [6_000.0, 5_800.0],
                side_m: 2_500.0,
                azimuth_rad: 0.3,
            },
            ThreatSpec::Ellipse {
                center_m: [8_800.0, 9_000.0],
                semi_minor_m: 800.0,
                axis_ratio: 2.0,
                azimuth_rad: -0.785,
            },
            ThreatSpec::Circle {
                center_m: [4_000.0, 8_500.0],
                radius_m: 1_000.0,
            },
        ],
        0.0,
    )
    .unwrap()
}

pub fn crossing_start() -> Pose2 {
    Pose2::new(500.0, 500.0, 0.0)
}

pub fn crossing_goal() -> Pose2 {
    Pose2::new(11_500.0, 11_500.0, std::f64::consts::FRAC_PI_2)
}

/// Small-budget instances of the six planners (fast in the test profile), in Table 3 order.
pub fn six_planners(objective: PathObjective) -> Vec<Box<dyn Planner>> {
    let config = PlannerConfig {
        population: 40,
        swarm: SwarmPlannerConfig {
            waypoints: WaypointCount::Auto { min: 2, max: 3 },
            max_iterations: 40,
            objective,
            ..SwarmPlannerConfig::default()
        },
        rrt: RrtParams::paper().with_max_iterations(6_000),
        rrt_star: RrtStarParams {
            stop_at_first_solution: true,
            ..RrtStarParams::paper()
        },
        ..PlannerConfig::paper()
    };
    PlannerKind::ALL
        .iter()
        .map(|&kind| build_planner(kind, &config).unwrap())
        .collect()
}

/// Dense sampling of the polyline: no sample (every `step_m`) inside the field.
pub fn polyline_samples_free(field: &ThreatField, pts: &[Point2], step_m: f64) -> bool {
    pts.windows(2).all(|w| {
        let n = (w[0].distance(w[1]) / step_m).ceil().max(1.0) as usize;
        (0..=n).all(|k| !field.contains(w[0].lerp(w[1], k as f64 / n as f64)))
    })
}
