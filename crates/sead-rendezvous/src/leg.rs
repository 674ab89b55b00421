//! A UAV's leg: its path to the rendezvous point and its kinematic limits.

use sead_dubins::{Airframe, DubinsChain, DubinsPath};
use sead_geom::Primitive;

use crate::{FlightPath, RendezvousError};

/// Relative slack when comparing an arc radius against `r_max = v_max / omega`.
const RADIUS_REL_TOL: f64 = 1e-9;

/// One UAV's path to its rendezvous point, with its airframe (speed range and turn rate).
///
/// Invariant (checked by [`Leg::new`]): every arc of the path has a radius of at least
/// `r_max = v_max / omega` (the paper computes Dubins paths at the maximal speed, Sec. 6.2.4),
/// so the path is flyable at every speed of `[v_min, v_max]`.
///
/// ```
/// use sead_dubins::Airframe;
/// use sead_geom::{Point2, Primitive, Segment};
/// use sead_rendezvous::Leg;
/// let seg = Segment::new(Point2::new(0.0, 0.0), Point2::new(7000.0, 0.0));
/// let airframe = Airframe::new(50.0, 70.0, 0.0875).unwrap();
/// let leg = Leg::new("U1", vec![Primitive::Segment(seg)], airframe).unwrap();
/// assert_eq!(leg.min_time_s(), 100.0); // T_min = D / v_max
/// assert_eq!(leg.max_time_s(), 140.0); // T_max = D / v_min
/// assert!((leg.airframe().r_max_m() - 800.0).abs() < 1e-9);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Leg {
    uav_id: String,
    path: FlightPath,
    airframe: Airframe,
    launch_s: f64,
}

impl Leg {
    /// A leg from a path's primitives, flown by `airframe`.
    ///
    /// # Errors
    /// [`RendezvousError::InvalidLegPath`] wrapping the errors of [`FlightPath::new`], and
    /// [`RendezvousError::ArcTooTight`] when an arc is tighter than `r_max = v_max / omega`.
    pub fn new(
        uav_id: impl Into<String>,
        primitives: Vec<Primitive>,
        airframe: Airframe,
    ) -> Result<Self, RendezvousError> {
        let uav_id = uav_id.into();
        let path = FlightPath::new(primitives).map_err(|e| RendezvousError::InvalidLegPath {
            uav_id: uav_id.clone(),
            source: Box::new(e),
        })?;
        Self::from_path(uav_id, path, airframe)
    }

    /// A leg from an already-built [`FlightPath`].
    ///
    /// # Errors
    /// As [`Leg::new`], without the path-building errors.
    pub fn from_path(
        uav_id: impl Into<String>,
        path: FlightPath,
        airframe: Airframe,
    ) -> Result<Self, RendezvousError> {
        let uav_id = uav_id.into();
        let min_radius_m = airframe.r_max_m();
        for (index, p) in path.primitives().iter().enumerate() {
            if let Primitive::Arc(a) = p
                && a.radius_m < min_radius_m * (1.0 - RADIUS_REL_TOL)
            {
                return Err(RendezvousError::ArcTooTight {
                    uav_id,
                    index,
                    radius_m: a.radius_m,
                    min_radius_m,
                });
            }
        }
        Ok(Self {
            uav_id,
            path,
            airframe,
            launch_s: 0.0,
        })
    }

    /// A leg along a Dubins chain (typically built at `r_max = v_max / omega`).
    ///
    /// # Errors
    /// As [`Leg::new`].
    pub fn from_chain(
        uav_id: impl Into<String>,
        chain: &DubinsChain,
        airframe: Airframe,
    ) -> Result<Self, RendezvousError> {
        Self::new(uav_id, chain.primitives(), airframe)
    }

    /// A leg along one Dubins path.
    ///
    /// # Errors
    /// As [`Leg::new`].
    pub fn from_dubins(
        uav_id: impl Into<String>,
        path: &DubinsPath,
        airframe: Airframe,
    ) -> Result<Self, RendezvousError> {
        Self::new(uav_id, path.primitives(), airframe)
    }

    /// The same leg launched at `launch_s` seconds (default 0): the UAV leaves its start
    /// then, so every time of the leg (T_min, T_max, the arrival) counts from time 0.
    ///
    /// # Errors
    /// [`RendezvousError::InvalidParameter`] for a launch time that is negative or not
    /// finite.
    pub fn with_launch_s(mut self, launch_s: f64) -> Result<Self, RendezvousError> {
        if !(launch_s.is_finite() && launch_s >= 0.0) {
            return Err(RendezvousError::InvalidParameter {
                name: "launch_s",
                reason: format!("must be finite and >= 0, got {launch_s} s"),
            });
        }
        self.launch_s = launch_s;
        Ok(self)
    }

    /// Launch time, seconds (0 unless [`Leg::with_launch_s`] set it).
    pub fn launch_s(&self) -> f64 {
        self.launch_s
    }

    /// The UAV's name, as used in error messages.
    pub fn uav_id(&self) -> &str {
        &self.uav_id
    }

    /// The path.
    pub fn path(&self) -> &FlightPath {
        &self.path
    }

    /// The UAV's speed range and turn rate (and so its turn radii).
    pub fn airframe(&self) -> &Airframe {
        &self.airframe
    }

    /// Path length D, metres (the paper's DPL).
    pub fn length_m(&self) -> f64 {
        self.path.length_m()
    }

    /// Earliest arrival, T_min = launch + D / v_max, seconds (paper Sec. 5.1, launch 0).
    pub fn min_time_s(&self) -> f64 {
        self.launch_s + self.airframe.min_time_s(self.length_m())
    }

    /// Latest arrival by speed control, T_max = launch + D / v_min, seconds (paper Sec. 5.1,
    /// launch 0).
    pub fn max_time_s(&self) -> f64 {
        self.launch_s + self.airframe.max_time_s(self.length_m())
    }

    /// The maneuver threshold sigma = 4 pi r_max / 5, metres (paper Sec. 5.2.1).
    pub fn maneuver_threshold_m(&self) -> f64 {
        4.0 * core::f64::consts::PI * self.airframe.r_max_m() / 5.0
    }
}

#[cfg(test)]
mod tests {
    use sead_geom::{Arc, Point2, Pose2, Segment};

    use super::*;

    fn seg() -> Vec<Primitive> {
        vec![Segment::new(Point2::new(0.0, 0.0), Point2::new(1000.0, 0.0)).into()]
    }

    fn airframe(vmin: f64, vmax: f64, omega: f64) -> Airframe {
        Airframe::new(vmin, vmax, omega).unwrap()
    }

    #[test]
    fn empty_path_names_the_uav_and_says_why_once() {
        let err = Leg::new("U5", vec![], airframe(50.0, 60.0, 0.1)).unwrap_err();
        assert_eq!(
            err,
            RendezvousError::InvalidLegPath {
                uav_id: "U5".into(),
                source: Box::new(RendezvousError::EmptyPath)
            }
        );
        // The cause is the error's source, not part of its message: a chain of causes
        // prints it once.
        assert_eq!(err.to_string(), "UAV U5: invalid path");
        let source = std::error::Error::source(&err).map(ToString::to_string);
        assert_eq!(source, Some(RendezvousError::EmptyPath.to_string()));
    }

    #[test]
    fn arc_tighter_than_r_max_is_rejected() {
        let arc = Arc::from_pose(Pose2::new(0.0, 0.0, 0.0), 500.0, true, 100.0);
        let err = Leg::new("U3", vec![arc.into()], airframe(50.0, 80.0, 0.1)).unwrap_err();
        assert!(matches!(err, RendezvousError::ArcTooTight { index: 0, .. }));
        let ok = Arc::from_pose(Pose2::new(0.0, 0.0, 0.0), 800.0, true, 100.0);
        assert!(Leg::new("U3", vec![ok.into()], airframe(50.0, 80.0, 0.1)).is_ok());
    }

    #[test]
    fn times_are_the_length_over_the_speed_limits() {
        let leg = Leg::new("U1", seg(), airframe(50.0, 80.0, 0.1)).unwrap();
        assert_eq!(leg.min_time_s(), 1000.0 / 80.0);
        assert_eq!(leg.max_time_s(), 1000.0 / 50.0);
    }

    #[test]
    fn table8_u1_threshold_is_2_01_km() {
        let leg = Leg::new("U1", seg(), airframe(50.0, 70.0, 0.0875)).unwrap();
        assert!((leg.maneuver_threshold_m() - 2010.6).abs() < 0.1);
    }
}
