//! The paper's own Dubins examples (Paper Sec. 3.2), as data: the Table 2 query and the
//! Fig. 6 chain. Coordinates are given in km in the paper and returned here in metres.

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use sead_geom::{Point2, Pose2};

/// Metres per kilometre.
const KM: f64 = 1000.0;

/// The turn radius of both examples, metres (0.4 km).
pub const RADIUS_M: f64 = 0.4 * KM;

/// Table 2's lengths as printed in the paper, km, in the paper's row order (RSR, RSL, LSR,
/// LSL, RLR, LRL). The RSR and LSL rows are misprinted: 5.7092 is LSL's length and 5.7902
/// is no word's (RSR is 3.2676); see [`TABLE2_CORRECT_KM`].
pub const TABLE2_PRINTED_KM: [(crate::Word, f64); 6] = [
    (crate::Word::RSR, 5.7092),
    (crate::Word::RSL, 0.75918),
    (crate::Word::LSR, 3.1962),
    (crate::Word::LSL, 5.7902),
    (crate::Word::RLR, 4.8948),
    (crate::Word::LRL, 3.6362),
];

/// Table 2's lengths from standard Dubins geometry, km, in [`crate::Word::ALL`] order
/// (recomputed independently, see docs/paper-notes.md, "Erratum 1: Table 2"; pinned by the
/// tests to 1e-5 km).
pub const TABLE2_CORRECT_KM: [(crate::Word, f64); 6] = [
    (crate::Word::LSL, 5.70925),
    (crate::Word::LSR, 3.19621),
    (crate::Word::RSL, 0.75918),
    (crate::Word::RSR, 3.26758),
    (crate::Word::RLR, 4.89482),
    (crate::Word::LRL, 3.63620),
];

/// Paper Sec. 3.2, Table 2 / Fig. 5: start (0, 1) km heading pi/2, goal (0.5, 1.5) km heading
/// pi/4 (the terminal attack angle). Returns `(start, goal)` in metres.
pub fn table2_query() -> (Pose2, Pose2) {
    (
        Pose2::new(0.0, KM, FRAC_PI_2),
        Pose2::new(0.5 * KM, 1.5 * KM, FRAC_PI_4),
    )
}

/// Paper Sec. 3.2, Fig. 6: start (1, 1) km heading pi/2, waypoints (3, 1), (2, 5), (8, 7),
/// (12, 14) km, goal (15, 15) km heading -pi/2. Returns `(start, waypoints, goal)` in metres.
pub fn sec32_chain() -> (Pose2, [Point2; 4], Pose2) {
    (
        Pose2::new(KM, KM, FRAC_PI_2),
        [
            Point2::new(3.0 * KM, KM),
            Point2::new(2.0 * KM, 5.0 * KM),
            Point2::new(8.0 * KM, 7.0 * KM),
            Point2::new(12.0 * KM, 14.0 * KM),
        ],
        Pose2::new(15.0 * KM, 15.0 * KM, -FRAC_PI_2),
    )
}
