//! Threat queries in a few lines: build threats from scenario specs, ask a point, a
//! segment and an arc, then a whole field. Run with
//! `cargo run -p sead-geom --example threat_queries`.

use core::f64::consts::PI;

use sead_geom::{
    Arc, GeomError, Point2, Pose2, Primitive, Segment, Threat, ThreatField, ThreatSpec,
};

fn main() -> Result<(), GeomError> {
    // Paper Table 1: a circle (radius), an equilateral triangle (side) and an ellipse
    // (semi-minor r, semi-major sigma r), each with a centre and an azimuth.
    let specs = vec![
        ThreatSpec::Circle {
            center_m: [5_000.0, 5_000.0],
            radius_m: 1_500.0,
        },
        ThreatSpec::Triangle {
            center_m: [12_000.0, 4_000.0],
            side_m: 3_000.0,
            azimuth_rad: PI / 2.0,
        },
        ThreatSpec::Ellipse {
            center_m: [9_000.0, 10_000.0],
            semi_minor_m: 1_000.0,
            axis_ratio: 2.0,
            azimuth_rad: PI / 6.0,
        },
    ];
    // Checked once; a 200 m safety margin inflates every threat exactly.
    let field = ThreatField::from_specs(&specs, 200.0)?;

    // ATPP (paper Sec. 4.1): is a waypoint inside a threat?
    let waypoint = Point2::new(5_800.0, 5_800.0);
    println!(
        "waypoint {waypoint:?}: inside {} threat(s), clearance {:.1} m",
        field.count_containing(waypoint),
        field.clearance_m(waypoint)
    );
    assert_eq!(field.count_containing(waypoint), 1);

    // ATPS (paper Sec. 4.2): does a leg enter a threat, how far, how deep?
    let leg: Primitive =
        Segment::new(Point2::new(0.0, 5_000.0), Point2::new(16_000.0, 5_000.0)).into();
    for hit in field.hits(&leg) {
        println!(
            "leg enters threat {} for {:.1} m, depth {:.1} m",
            hit.threat_index, hit.exposure_m, -hit.clearance_m
        );
    }
    // Through the circle's centre: 2 * (1500 + 200) m inside it.
    let circle_hit = field.hits(&leg)[0];
    assert!((circle_hit.exposure_m - 3_400.0).abs() < 1e-9);

    // A loiter circle (a full-turn arc) must stay clear of every threat.
    let loiter: Primitive = Arc::from_pose(
        Pose2::new(2_000.0, 12_000.0, 0.0),
        800.0,
        true,
        2.0 * PI * 800.0,
    )
    .into();
    println!(
        "loiter circle: intersects {}, clearance {:.1} m",
        field.intersects(&loiter),
        field.primitive_clearance_m(&loiter)
    );
    assert!(!field.intersects(&loiter));

    // Bad input is a typed error, not a panic.
    let bad = ThreatSpec::Ellipse {
        center_m: [0.0, 0.0],
        semi_minor_m: 1.0,
        axis_ratio: 1.0,
        azimuth_rad: 0.0,
    };
    let err = Threat::from_spec(&bad).err();
    println!("rejected: {err:?}");
    assert_eq!(err, Some(GeomError::AxisRatioNotAboveOne { sigma: 1.0 }));
    Ok(())
}
