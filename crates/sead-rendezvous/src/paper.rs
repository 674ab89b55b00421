//! The paper's worked examples as data: the Sec. 5.4 maneuver case and the Table 8 legs.
//!
//! Table 8 gives only Dubins path lengths (DPL); the UAV attributes (the lost Table 5) are
//! the team's reconstruction (the reconstructed Table 5 of `sead-sim`'s paper-sead.ron,
//! derived in docs/paper-notes.md, "Reconstruction 1: the UAV table (lost Table 5)"), and the
//! paths are synthetic: see [`synthetic_path`].

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use sead_dubins::Airframe;
use sead_geom::{Arc, Point2, Pose2, Primitive, Segment};

use crate::{Leg, RendezvousError};

/// Sec. 5.4: turn radius, metres (0.3 km).
pub const SEC54_RADIUS_M: f64 = 300.0;
/// Sec. 5.4: start pose (1 km, 1 km, pi/2), metres.
pub const SEC54_START: Pose2 = Pose2::new(1000.0, 1000.0, FRAC_PI_2);
/// Sec. 5.4: goal pose (3 km, 3 km, -pi/4), metres.
pub const SEC54_GOAL: Pose2 = Pose2::new(3000.0, 3000.0, -FRAC_PI_4);
/// Sec. 5.4: the pre-designated detour distance, metres (0.8 km).
pub const SEC54_DETOUR_M: f64 = 800.0;

/// One row of the reconstructed UAV table used for Table 8.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Table8Uav {
    /// Name, `U1` .. `U8`.
    pub uav_id: &'static str,
    /// Speed range and turn rate.
    pub airframe: Airframe,
    /// The DPL of Table 8, metres.
    pub dpl_m: f64,
}

/// The eight UAVs of Table 8: the paper's DPLs with the agreed attributes.
pub const TABLE8: [Table8Uav; 8] = [
    row("U1", 50.0, 70.0, 0.0875, 12_615.0),
    row("U2", 45.0, 75.0, 0.09375, 15_591.0),
    row("U3", 65.0, 85.0, 0.1, 15_885.0),
    row("U4", 60.0, 80.0, 0.1, 22_328.0),
    row("U5", 50.0, 75.0, 0.09375, 16_797.0),
    row("U6", 50.0, 75.0, 0.09375, 16_302.0),
    row("U7", 50.0, 75.0, 0.09375, 15_744.0),
    row("U8", 55.0, 80.0, 0.1, 18_855.0),
];

/// One row of [`TABLE8`], its airframe checked when the constant is compiled (a bad row is
/// a compile error, never a run-time panic).
const fn row(uav_id: &'static str, vmin: f64, vmax: f64, omega: f64, dpl_m: f64) -> Table8Uav {
    let airframe = match Airframe::new(vmin, vmax, omega) {
        Ok(a) => a,
        Err(_) => panic!("a Table 8 row has an invalid airframe"),
    };
    Table8Uav {
        uav_id,
        airframe,
        dpl_m,
    }
}

/// Bend of each arc of the synthetic path, radians.
pub const SYNTHETIC_BEND_RAD: f64 = 0.25;

/// A straight-ish path of exactly `length_m` (Table 8 has lengths but no geometry): from
/// `(0, y_m)` heading east, a left arc of [`SYNTHETIC_BEND_RAD`] at `radius_m`, a straight
/// segment, a right arc of the same bend back to heading east. Its length is
/// `2 * bend * radius + straight = length_m`, so loops and detours act on real arcs and
/// segments.
///
/// # Errors
/// [`RendezvousError::BadLength`] when `length_m` cannot hold both arcs.
pub fn synthetic_path(
    length_m: f64,
    radius_m: f64,
    y_m: f64,
) -> Result<Vec<Primitive>, RendezvousError> {
    let arc_m = SYNTHETIC_BEND_RAD * radius_m;
    let straight_m = length_m - 2.0 * arc_m;
    if !(straight_m.is_finite() && straight_m > 0.0 && radius_m > 0.0) {
        return Err(RendezvousError::BadLength {
            what: "synthetic path length",
            value_m: length_m,
        });
    }
    let first = Arc::from_pose(Pose2::at(Point2::new(0.0, y_m), 0.0), radius_m, true, arc_m);
    let p1 = Primitive::Arc(first).pose_at(arc_m);
    let seg = Segment::new(p1.position, p1.position + p1.direction() * straight_m);
    let last = Arc::from_pose(Pose2::at(seg.end, p1.heading_rad), radius_m, false, arc_m);
    Ok(vec![first.into(), seg.into(), last.into()])
}

/// The Table 8 legs: each UAV on a [`synthetic_path`] of its DPL at its r_max, 3 km apart.
///
/// # Errors
/// None for the built-in data (the `Result` is that of [`Leg::new`]).
pub fn table8_legs() -> Result<Vec<Leg>, RendezvousError> {
    TABLE8
        .iter()
        .enumerate()
        .map(|(i, u)| {
            let prims = synthetic_path(u.dpl_m, u.airframe.r_max_m(), 3000.0 * i as f64)?;
            Leg::new(u.uav_id, prims, u.airframe)
        })
        .collect()
}

/// Fig. 11: an ellipse threat of azimuth pi/6 (axis ratio 2) centred on the detour pose B of
/// a first detour `first` of `original`, small enough to miss `original` (its semi-major
/// axis is 0.6 of B's distance to the original path, measured on 4000 samples), so that
/// the same seeded search finds its first candidate blocked and must retry.
///
/// # Errors
/// [`RendezvousError::BadLength`] when `first` is not a detour or B lies on the path.
pub fn sec54_blocking_ellipse(
    original: &crate::FlightPath,
    first: &crate::Lengthened,
) -> Result<sead_geom::ThreatSpec, RendezvousError> {
    let crate::PathChange::Detour { pose_b, .. } = first.change else {
        return Err(RendezvousError::BadLength {
            what: "detour (none given)",
            value_m: 0.0,
        });
    };
    let n = 4000;
    let total = original.length_m();
    let d = (0..=n)
        .map(|i| {
            original
                .pose_at(total * f64::from(i) / f64::from(n))
                .position
                .distance(pose_b.position)
        })
        .fold(f64::INFINITY, f64::min);
    if !(d.is_finite() && d > 1.0) {
        return Err(RendezvousError::BadLength {
            what: "distance of B to the path",
            value_m: d,
        });
    }
    Ok(sead_geom::ThreatSpec::Ellipse {
        center_m: pose_b.position.to_array(),
        semi_minor_m: 0.3 * d,
        axis_ratio: 2.0,
        azimuth_rad: core::f64::consts::FRAC_PI_6,
    })
}
