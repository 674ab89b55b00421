//! A UAV's airframe: its speed range and turn rate, and the turn radii they imply.
//!
//! A fixed-wing UAV flies at a speed `v` in `[v_min, v_max]` and turns at most at rate
//! omega, so its smallest turn radius at speed `v` is `r = v / omega` (paper Sec. 2.4,
//! Eqs. (1)-(2)). Dubins paths are planned at `r_max = v_max / omega` (paper Sec. 6.2.4),
//! which is flyable at every speed of the range. [`Airframe`] is the one place that
//! computes these radii.

use serde::{Deserialize, Serialize};

/// Speed range `[min_speed_mps, max_speed_mps]` and maximum turn rate `turn_rate_radps` of
/// one UAV (paper Sec. 2.4).
///
/// Invariant (checked by [`Airframe::new`], also when deserialising): every number is
/// finite, `0 < min_speed_mps <= max_speed_mps` and `turn_rate_radps > 0`.
///
/// ```
/// use sead_dubins::Airframe;
/// // Table 8's U4: 60-80 m/s, omega 0.1 rad/s.
/// let u4 = Airframe::new(60.0, 80.0, 0.1)?;
/// assert!((u4.r_max_m() - 800.0).abs() < 1e-9); // v_max / omega
/// assert!((u4.r_min_m() - 600.0).abs() < 1e-9); // v_min / omega
/// assert!((u4.radius_at(70.0) - 700.0).abs() < 1e-9);
/// assert_eq!(u4.min_time_s(8000.0), 100.0); // D / v_max
/// # Ok::<(), sead_dubins::AirframeError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "AirframeFields", into = "AirframeFields")]
pub struct Airframe {
    min_speed_mps: f64,
    max_speed_mps: f64,
    turn_rate_radps: f64,
}

/// Why an [`Airframe`] cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum AirframeError {
    /// The speed range is not `0 < v_min <= v_max`, both finite.
    #[error(
        "speed range must satisfy 0 < v_min <= v_max, got [{min_speed_mps}, {max_speed_mps}] m/s"
    )]
    BadSpeedRange {
        /// Minimum speed given, m/s.
        min_speed_mps: f64,
        /// Maximum speed given, m/s.
        max_speed_mps: f64,
    },
    /// The turn rate is not positive and finite.
    #[error("turn rate must be positive and finite, got {turn_rate_radps} rad/s")]
    BadTurnRate {
        /// Turn rate given, rad/s.
        turn_rate_radps: f64,
    },
}

impl Airframe {
    /// An airframe flying between `min_speed_mps` and `max_speed_mps` (m/s) and turning at
    /// most at `turn_rate_radps` (omega, rad/s).
    ///
    /// # Errors
    /// [`AirframeError::BadSpeedRange`] unless `0 < min_speed_mps <= max_speed_mps`, both
    /// finite; [`AirframeError::BadTurnRate`] unless `turn_rate_radps` is positive and finite.
    pub const fn new(
        min_speed_mps: f64,
        max_speed_mps: f64,
        turn_rate_radps: f64,
    ) -> Result<Self, AirframeError> {
        let speeds_ok = min_speed_mps.is_finite()
            && max_speed_mps.is_finite()
            && min_speed_mps > 0.0
            && min_speed_mps <= max_speed_mps;
        if !speeds_ok {
            return Err(AirframeError::BadSpeedRange {
                min_speed_mps,
                max_speed_mps,
            });
        }
        if !(turn_rate_radps.is_finite() && turn_rate_radps > 0.0) {
            return Err(AirframeError::BadTurnRate { turn_rate_radps });
        }
        Ok(Self {
            min_speed_mps,
            max_speed_mps,
            turn_rate_radps,
        })
    }

    /// v_min, m/s.
    pub const fn min_speed_mps(&self) -> f64 {
        self.min_speed_mps
    }

    /// v_max, m/s.
    pub const fn max_speed_mps(&self) -> f64 {
        self.max_speed_mps
    }

    /// omega, the maximum turn rate, rad/s.
    pub const fn turn_rate_radps(&self) -> f64 {
        self.turn_rate_radps
    }

    /// The smallest turn radius at `speed_mps`: `v / omega`, metres (paper Eq. (2)).
    pub fn radius_at(&self, speed_mps: f64) -> f64 {
        speed_mps / self.turn_rate_radps
    }

    /// `r_max = v_max / omega`, metres: the radius Dubins paths are planned with (paper
    /// Sec. 6.2.4, "DPL is computed at the maximal flight speed"); an arc of at least this
    /// radius is flyable at every speed of the range.
    pub fn r_max_m(&self) -> f64 {
        self.radius_at(self.max_speed_mps)
    }

    /// `r_min = v_min / omega`, metres: the tightest turn, flown at v_min.
    pub fn r_min_m(&self) -> f64 {
        self.radius_at(self.min_speed_mps)
    }

    /// `speed_mps` lies in `[v_min, v_max]`.
    pub fn allows_speed(&self, speed_mps: f64) -> bool {
        (self.min_speed_mps..=self.max_speed_mps).contains(&speed_mps)
    }

    /// The shortest flight time over `distance_m`: `D / v_max`, seconds (paper Eq. (19)'s
    /// `T_min`).
    pub fn min_time_s(&self, distance_m: f64) -> f64 {
        distance_m / self.max_speed_mps
    }

    /// The longest flight time over `distance_m` at constant speed: `D / v_min`, seconds
    /// (`T_max`).
    pub fn max_time_s(&self, distance_m: f64) -> f64 {
        distance_m / self.min_speed_mps
    }
}

/// The serialised form of an [`Airframe`], checked by [`Airframe::new`] when read.
#[derive(Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct AirframeFields {
    min_speed_mps: f64,
    max_speed_mps: f64,
    turn_rate_radps: f64,
}

impl TryFrom<AirframeFields> for Airframe {
    type Error = AirframeError;

    fn try_from(f: AirframeFields) -> Result<Self, Self::Error> {
        Airframe::new(f.min_speed_mps, f.max_speed_mps, f.turn_rate_radps)
    }
}

impl From<Airframe> for AirframeFields {
    fn from(a: Airframe) -> Self {
        AirframeFields {
            min_speed_mps: a.min_speed_mps,
            max_speed_mps: a.max_speed_mps,
            turn_rate_radps: a.turn_rate_radps,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_speed_ranges_are_rejected() {
        for (lo, hi) in [
            (80.0, 60.0),
            (0.0, 60.0),
            (-1.0, 60.0),
            (f64::NAN, 60.0),
            (50.0, f64::NAN),
            (50.0, f64::INFINITY),
        ] {
            let err = Airframe::new(lo, hi, 0.1).unwrap_err();
            assert!(
                matches!(err, AirframeError::BadSpeedRange { .. }),
                "[{lo}, {hi}]: {err:?}"
            );
        }
        assert_eq!(
            Airframe::new(80.0, 60.0, 0.1).unwrap_err().to_string(),
            "speed range must satisfy 0 < v_min <= v_max, got [80, 60] m/s"
        );
        // A single speed is a valid range.
        assert!(Airframe::new(60.0, 60.0, 0.1).is_ok());
    }

    #[test]
    fn bad_turn_rates_are_rejected() {
        for omega in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            let err = Airframe::new(50.0, 60.0, omega).unwrap_err();
            assert!(
                matches!(err, AirframeError::BadTurnRate { turn_rate_radps } if turn_rate_radps.to_bits() == omega.to_bits()),
                "{omega}: {err:?}"
            );
        }
    }

    #[test]
    fn radii_and_times_are_speed_over_rate() {
        // Table 8's U1: 50-70 m/s at 0.0875 rad/s, r_max = 800 m.
        let a = Airframe::new(50.0, 70.0, 0.0875).unwrap();
        assert_eq!(a.r_max_m(), 70.0 / 0.0875);
        assert_eq!(a.r_min_m(), 50.0 / 0.0875);
        assert_eq!(a.radius_at(60.0), 60.0 / 0.0875);
        assert_eq!(a.min_time_s(7000.0), 100.0);
        assert_eq!(a.max_time_s(7000.0), 140.0);
        assert!(a.allows_speed(50.0) && a.allows_speed(70.0) && a.allows_speed(61.5));
        assert!(!a.allows_speed(49.999) && !a.allows_speed(70.001) && !a.allows_speed(f64::NAN));
    }

    #[test]
    fn serde_round_trips_and_checks_on_read() {
        let a = Airframe::new(45.0, 75.0, 0.09375).unwrap();
        let json = serde_json::to_string(&a).unwrap();
        assert_eq!(
            json,
            r#"{"min_speed_mps":45.0,"max_speed_mps":75.0,"turn_rate_radps":0.09375}"#
        );
        assert_eq!(serde_json::from_str::<Airframe>(&json).unwrap(), a);
        let reversed = r#"{"min_speed_mps":75.0,"max_speed_mps":45.0,"turn_rate_radps":0.1}"#;
        let err = serde_json::from_str::<Airframe>(reversed).unwrap_err();
        assert!(err.to_string().contains("speed range"), "{err}");
        let unknown = r#"{"min_speed_mps":45.0,"max_speed_mps":75.0,"turn_rate_radps":0.1,"x":1}"#;
        assert!(serde_json::from_str::<Airframe>(unknown).is_err());
    }
}
