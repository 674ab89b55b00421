//! Integration tests of sead-dubins (one binary).

mod batch;
mod chain;
mod edge_cases;
mod fast_length;
mod oracle;
mod properties;
mod table2;

use sead_geom::Pose2;

/// Paper Table 2 query, metres.
pub fn table2_query() -> (Pose2, Pose2, f64) {
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};
    (
        Pose2::new(0.0, 1000.0, FRAC_PI_2),
        Pose2::new(500.0, 1500.0, FRAC_PI_4),
        400.0,
    )
}

/// Smallest difference of two headings modulo 2 pi, radians.
pub fn heading_error(a: f64, b: f64) -> f64 {
    sead_geom::angle::angle_diff(a, b).abs()
}
