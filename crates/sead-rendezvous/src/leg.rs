//! A UAV's leg: its path to the rendezvous point and its kinematic limits.

use sead_dubins::{DubinsChain, DubinsPath};
use sead_geom::Primitive;

use crate::{FlightPath, RendezvousError};

/// Relative slack when comparing an arc radius against `r_max = v_max / omega`.
const RADIUS_REL_TOL: f64 = 1e-9;

/// One UAV's path to its rendezvous point, with its speed range and turn rate.
///
/// Invariant (checked by [`Leg::new`]): every arc of the path has a radius of at least
/// `r_max = v_max / omega` (the paper computes Dubins paths at the maximal speed, Sec. 6.2.4),
/// so the path is flyable at every speed of `[v_min, v_max]`.
///
/// ```
/// use sead_geom::{Point2, Primitive, Segment};
/// use sead_rendezvous::Leg;
/// let seg = Segment::new(Point2::new(0.0, 0.0), Point2::new(7000.0, 0.0));
/// let leg = Leg::new("U1", vec![Primitive::Segment(seg)], 50.0, 70.0, 0.0875).unwrap();
/// assert_eq!(leg.min_time_s(), 100.0); // T_min = D / v_max
/// assert_eq!(leg.max_time_s(), 140.0); // T_max = D / v_min
/// assert!((leg.max_turn_radius_m() - 800.0).abs() < 1e-9);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Leg {
    uav_id: String,
    path: FlightPath,
    min_speed_mps: f64,
    max_speed_mps: f64,
    turn_rate_radps: f64,
}

impl Leg {
    /// A leg from a path's primitives, a speed range `[min_speed_mps, max_speed_mps]` (m/s)
    /// and a turn rate `turn_rate_radps` (omega, rad/s).
    ///
    /// # Errors
    /// [`RendezvousError::BadSpeedRange`], [`RendezvousError::BadTurnRate`],
    /// [`RendezvousError::InvalidLegPath`] wrapping the errors of [`FlightPath::new`], and [`RendezvousError::ArcTooTight`] when an arc is tighter than
    /// `v_max / omega`.
    pub fn new(
        uav_id: impl Into<String>,
        primitives: Vec<Primitive>,
        min_speed_mps: f64,
        max_speed_mps: f64,
        turn_rate_radps: f64,
    ) -> Result<Self, RendezvousError> {
        let uav_id = uav_id.into();
        let path = FlightPath::new(primitives).map_err(|e| RendezvousError::InvalidLegPath {
            uav_id: uav_id.clone(),
            source: Box::new(e),
        })?;
        Self::from_path(uav_id, path, min_speed_mps, max_speed_mps, turn_rate_radps)
    }

    /// A leg from an already-built [`FlightPath`].
    ///
    /// # Errors
    /// As [`Leg::new`], without the path-building errors.
    pub fn from_path(
        uav_id: impl Into<String>,
        path: FlightPath,
        min_speed_mps: f64,
        max_speed_mps: f64,
        turn_rate_radps: f64,
    ) -> Result<Self, RendezvousError> {
        let uav_id = uav_id.into();
        let speeds_ok = min_speed_mps.is_finite()
            && max_speed_mps.is_finite()
            && min_speed_mps > 0.0
            && min_speed_mps <= max_speed_mps;
        if !speeds_ok {
            return Err(RendezvousError::BadSpeedRange {
                uav_id,
                min_speed_mps,
                max_speed_mps,
            });
        }
        if !(turn_rate_radps.is_finite() && turn_rate_radps > 0.0) {
            return Err(RendezvousError::BadTurnRate {
                uav_id,
                turn_rate_radps,
            });
        }
        let min_radius_m = max_speed_mps / turn_rate_radps;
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
            min_speed_mps,
            max_speed_mps,
            turn_rate_radps,
        })
    }

    /// A leg along a Dubins chain (typically built at `r_max = v_max / omega`).
    ///
    /// # Errors
    /// As [`Leg::new`].
    pub fn from_chain(
        uav_id: impl Into<String>,
        chain: &DubinsChain,
        min_speed_mps: f64,
        max_speed_mps: f64,
        turn_rate_radps: f64,
    ) -> Result<Self, RendezvousError> {
        Self::new(
            uav_id,
            chain.primitives(),
            min_speed_mps,
            max_speed_mps,
            turn_rate_radps,
        )
    }

    /// A leg along one Dubins path.
    ///
    /// # Errors
    /// As [`Leg::new`].
    pub fn from_dubins(
        uav_id: impl Into<String>,
        path: &DubinsPath,
        min_speed_mps: f64,
        max_speed_mps: f64,
        turn_rate_radps: f64,
    ) -> Result<Self, RendezvousError> {
        Self::new(
            uav_id,
            path.primitives(),
            min_speed_mps,
            max_speed_mps,
            turn_rate_radps,
        )
    }

    /// The UAV's name, as used in error messages.
    pub fn uav_id(&self) -> &str {
        &self.uav_id
    }

    /// The path.
    pub fn path(&self) -> &FlightPath {
        &self.path
    }

    /// Path length D, metres (the paper's DPL).
    pub fn length_m(&self) -> f64 {
        self.path.length_m()
    }

    /// v_min, m/s.
    pub fn min_speed_mps(&self) -> f64 {
        self.min_speed_mps
    }

    /// v_max, m/s.
    pub fn max_speed_mps(&self) -> f64 {
        self.max_speed_mps
    }

    /// omega, rad/s.
    pub fn turn_rate_radps(&self) -> f64 {
        self.turn_rate_radps
    }

    /// r_max = v_max / omega, metres: the radius of the Dubins paths and of every maneuver.
    pub fn max_turn_radius_m(&self) -> f64 {
        self.max_speed_mps / self.turn_rate_radps
    }

    /// r_min = v_min / omega, metres.
    pub fn min_turn_radius_m(&self) -> f64 {
        self.min_speed_mps / self.turn_rate_radps
    }

    /// T_min = D / v_max, seconds (paper Sec. 5.1).
    pub fn min_time_s(&self) -> f64 {
        self.length_m() / self.max_speed_mps
    }

    /// T_max = D / v_min, seconds (paper Sec. 5.1).
    pub fn max_time_s(&self) -> f64 {
        self.length_m() / self.min_speed_mps
    }

    /// The maneuver threshold sigma = 4 pi r_max / 5, metres (paper Sec. 5.2.1).
    pub fn maneuver_threshold_m(&self) -> f64 {
        4.0 * core::f64::consts::PI * self.max_turn_radius_m() / 5.0
    }
}

#[cfg(test)]
mod tests {
    use sead_geom::{Arc, Point2, Pose2, Segment};

    use super::*;

    fn seg() -> Vec<Primitive> {
        vec![Segment::new(Point2::new(0.0, 0.0), Point2::new(1000.0, 0.0)).into()]
    }

    #[test]
    fn bad_speed_range_names_the_uav() {
        let err = Leg::new("U9", seg(), 80.0, 60.0, 0.1).unwrap_err();
        assert_eq!(
            err,
            RendezvousError::BadSpeedRange {
                uav_id: "U9".into(),
                min_speed_mps: 80.0,
                max_speed_mps: 60.0
            }
        );
        assert!(Leg::new("U9", seg(), 0.0, 60.0, 0.1).is_err());
        assert!(Leg::new("U9", seg(), f64::NAN, 60.0, 0.1).is_err());
    }

    #[test]
    fn empty_path_names_the_uav() {
        let err = Leg::new("U5", vec![], 50.0, 60.0, 0.1).unwrap_err();
        assert_eq!(
            err,
            RendezvousError::InvalidLegPath {
                uav_id: "U5".into(),
                source: Box::new(RendezvousError::EmptyPath)
            }
        );
        assert!(err.to_string().starts_with("UAV U5"));
    }

    #[test]
    fn bad_turn_rate_is_rejected() {
        let err = Leg::new("U2", seg(), 50.0, 60.0, 0.0).unwrap_err();
        assert!(matches!(err, RendezvousError::BadTurnRate { .. }));
    }

    #[test]
    fn arc_tighter_than_r_max_is_rejected() {
        let arc = Arc::from_pose(Pose2::new(0.0, 0.0, 0.0), 500.0, true, 100.0);
        let err = Leg::new("U3", vec![arc.into()], 50.0, 80.0, 0.1).unwrap_err();
        assert!(matches!(err, RendezvousError::ArcTooTight { index: 0, .. }));
        let ok = Arc::from_pose(Pose2::new(0.0, 0.0, 0.0), 800.0, true, 100.0);
        assert!(Leg::new("U3", vec![ok.into()], 50.0, 80.0, 0.1).is_ok());
    }

    #[test]
    fn table8_u1_threshold_is_2_01_km() {
        let leg = Leg::new("U1", seg(), 50.0, 70.0, 0.0875).unwrap();
        assert!((leg.maneuver_threshold_m() - 2010.6).abs() < 0.1);
    }
}
