//! # sead-rendezvous
//!
//! Cooperative arrival of several UAVs (paper Sec. 5, Algorithm 3 CRSG): each UAV has a
//! [`Leg`] (its path, typically a Dubins chain at `r_max = v_max / omega`, and its
//! [`Airframe`](sead_dubins::Airframe): speed range and turn rate); [`coordinate`] computes
//! the ETA (Eq. 19, or per-UAV offsets by UAV id, [`ArrivalMode::Offsets`]: the scenario
//! file's `arrival`) and gives every UAV a [`Maneuver`]: speed control (Eq. 20), or path
//! control with the extra distance `dD = ETA * v_min - D`, threshold `sigma = 4 pi r_max / 5`,
//! and either `k_c` circling loops (Eqs. 21, 24, 25) or one Nelder-Mead detour (Eqs. 23, 26-33).
//! The result is a [`Schedule`]: per UAV the maneuver, the final path as primitives, the
//! (constant) speed, the arrival time and the absolute ETA error.
//!
//! Beyond the paper: [`arrive_at`] (one UAV at a given time), [`fixed_length_dubins`] and
//! [`lengthen`] (a path of exactly a given length), exact threat checks of the loop circle
//! and of the detour pieces, and a 1-D polish after the simplex so a detour adds `dD` to
//! about 1e-9 m.
//!
//! ## Choices (documented deviations)
//!
//! - **Loop radius r_max.** Eqs. (21)-(22) literally say loops at r_min and radius
//!   `dD / (2 pi k_c)`, but Table 8 adds `2 pi r_max` (U3: 5.341 km = 2 pi 0.85 km); a loop at
//!   r_max is flyable at every speed up to v_max, so loops are flown at r_max and the speed
//!   is re-solved with Eq. (24). If that speed would exceed v_max no radius works for those
//!   `k_c` loops (flyability, `r (omega T - 2 pi k) >= D`, only gets harder below r_max), so
//!   `k_c - 1` loops are flown at the larger radius `dD / (2 pi (k_c - 1)) >= r_max` that adds
//!   exactly dD at v_min (any radius of at least `v / omega` is flyable; this is what lets a
//!   fixed-speed UAV, `v_min = v_max`, circle); only when that is impossible (`dD < 2 pi
//!   r_max`) or no loop point clears the threats is a detour used. If a detour of
//!   `dD < sigma` cannot be found (a path short compared with r_max leaves no room), one loop
//!   at r_max is used when its speed fits. A loop of any radius >= r_max adds at least
//!   `2 pi r_max`, so a fixed-speed UAV with `dD < 2 pi r_max` can only detour.
//! - **Loop geometry.** The loop circle is tangent to the path at the loop point (the loop
//!   starts and ends at the path's pose there), in the path's turning sense on an arc, a
//!   random sense on a segment; the whole circle is checked with
//!   [`sead_geom::ThreatField::intersects`].
//! - **Detour.** Flown at v_min (Eq. 24, "otherwise") with Dubins pieces at r_max, so
//!   `r >= v / omega` holds; Eq. (26) uses the original path's section length between B1
//!   and B2, so the whole path grows by exactly dD.
//! - **Speed profile.** Every maneuver flies one constant speed over its whole path; the
//!   separation stage ([`separate`], beyond the paper, which ignores collisions between
//!   UAVs) may give a UAV two speeds within its range that keep its arrival time, so that
//!   every pair keeps a minimum distance, or, where no speed change can (head-on, one
//!   corridor), a holding loop ([`separate_with_holding`]); [`closest_approach`] measures
//!   it with a certified bound. [`path_clearance`] gives a path's exact smallest threat
//!   clearance and where.
//!
//! This crate depends on sead-geom, sead-dubins and sead-swarm (for the simplex) only; it
//! must not depend on sead-ppg or sead-sim. It knows nothing about how paths were found.
//! Every random choice comes from the `&mut` generator passed in.
//!
//! ```
//! use sead_geom::ThreatField;
//! use sead_rendezvous::{coordinate, paper, ArrivalMode, Maneuver};
//!
//! let legs = paper::table8_legs().unwrap();
//! let field = ThreatField::new(vec![]);
//! let mut rng = sead_rendezvous::rng_from_seed(2024);
//! let schedule = coordinate(&legs, &ArrivalMode::Simultaneous, &field, &mut rng).unwrap();
//! assert!((schedule.reference_s - 279.1).abs() < 1e-9); // U4: 22.328 km at 80 m/s
//! let u1 = &schedule.uavs[0];
//! assert!(matches!(u1.maneuver, Maneuver::Detour { .. }));
//! assert!((u1.added_length_m() - 1340.0).abs() < 1e-6);
//! let u3 = &schedule.uavs[2];
//! assert!((u3.speed_mps - 76.05).abs() < 0.01);
//! for u in &schedule.uavs {
//!     assert!(u.eta_error_s < 1e-6);
//! }
//! ```

mod clearance;
mod error;
mod holding;
mod leg;
mod maneuver;
pub mod paper;
mod path;
mod profile;
mod schedule;
mod separation;

pub use clearance::{
    CLEARANCE_TOLERANCE_M, MAX_CLEARANCE_EVALUATIONS, PathClearance, path_clearance,
};
pub use error::RendezvousError;
pub use holding::{HoldingSpace, LOOP_POINTS, MAX_HOLDING_LOOPS, RADIUS_STEPS};
pub use leg::Leg;
pub use maneuver::{
    DetourParams, Lengthened, PathChange, fixed_length_dubins, insert_detour, insert_loops,
    lengthen, loops_at,
};
pub use path::{FlightPath, JOIN_TOLERANCE_M, JOIN_TOLERANCE_RAD, MIN_PIECE_M};
pub use profile::{SpeedProfile, SpeedSection};
pub use schedule::{
    ArrivalMode, Maneuver, RendezvousParams, Schedule, UavSchedule, arrive_at,
    check_time_on_target, coordinate, coordinate_with, eta_s, target_times_s,
};
pub use sead_swarm::{SwarmRng, rng_from_seed};
pub use separation::{
    Approach, CLOSEST_APPROACH_TOLERANCE_M, Conflict, MAX_REFINEMENTS, Resolution,
    SeparationOutcome, SeparationParams, TimedFlight, closest_approach, pair_approaches, separate,
    separate_with_holding,
};
