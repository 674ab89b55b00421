//! Angle helpers. All angles are radians, counter-clockwise from +x.

use core::f64::consts::{PI, TAU};

/// `angle_rad` wrapped into `[0, 2 pi)`.
///
/// ```
/// use sead_geom::angle::wrap_to_2pi;
/// assert!((wrap_to_2pi(-core::f64::consts::FRAC_PI_2) - 1.5 * core::f64::consts::PI).abs() < 1e-15);
/// ```
#[inline]
pub fn wrap_to_2pi(angle_rad: f64) -> f64 {
    let a = angle_rad.rem_euclid(TAU);
    // rem_euclid can return TAU itself for tiny negative inputs.
    if a >= TAU { 0.0 } else { a }
}

/// `angle_rad` wrapped into `(-pi, pi]`.
///
/// ```
/// use sead_geom::angle::wrap_to_pi;
/// assert_eq!(wrap_to_pi(core::f64::consts::PI), core::f64::consts::PI);
/// assert!((wrap_to_pi(3.0 * core::f64::consts::PI) - core::f64::consts::PI).abs() < 1e-12);
/// ```
#[inline]
pub fn wrap_to_pi(angle_rad: f64) -> f64 {
    let a = wrap_to_2pi(angle_rad);
    if a > PI { a - TAU } else { a }
}

/// Signed smallest rotation from `from_rad` to `to_rad`, in `(-pi, pi]`.
#[inline]
pub fn angle_diff(from_rad: f64, to_rad: f64) -> f64 {
    wrap_to_pi(to_rad - from_rad)
}

/// Degrees to radians.
#[inline]
pub fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Radians to degrees.
#[inline]
pub fn rad_to_deg(rad: f64) -> f64 {
    rad.to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_to_2pi_stays_in_range() {
        for k in -50..50 {
            let a = k as f64 * 0.37 - 1e-17;
            let w = wrap_to_2pi(a);
            assert!((0.0..TAU).contains(&w), "{a} -> {w}");
        }
        assert!(wrap_to_2pi(-1e-300) < TAU);
    }

    #[test]
    fn angle_diff_is_shortest() {
        assert!((angle_diff(0.1, TAU - 0.1) + 0.2).abs() < 1e-12);
        assert!((angle_diff(-3.0, 3.0) - (6.0 - TAU)).abs() < 1e-12);
    }
}
