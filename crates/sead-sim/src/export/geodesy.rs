//! The local frame and WGS-84: east-north metres on the plane tangent to the ellipsoid at
//! the scenario's `origin`, and latitude/longitude.
//!
//! A local point `(east, north)` is the point of the tangent plane at the origin (the plane
//! `up = 0` of the origin's east-north-up frame); its geodetic position is where the
//! ellipsoid normal through it meets the ellipsoid, i.e. the latitude and longitude of its
//! ECEF position (its ellipsoidal height, which grows as distance^2 / 2R, is dropped). The
//! way back intersects the normal at `(lat, lon)` with the tangent plane, so the two are
//! inverse to each other to rounding (well under 1 mm at 100 km). The conversions
//! themselves are map_3d's (`enu2geodetic`, `geodetic2enu`, WGS-84).

use map_3d::{Ellipsoid, enu2geodetic, geodetic2enu};

use crate::scenario::GeoOrigin;

/// A geodetic position on WGS-84, degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatLon {
    /// Latitude, degrees north.
    pub lat_deg: f64,
    /// Longitude, degrees east.
    pub lon_deg: f64,
}

/// The local east-north frame of a scenario, tied to WGS-84 at its origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalFrame {
    /// Origin latitude, radians.
    lat0_rad: f64,
    /// Origin longitude, radians.
    lon0_rad: f64,
    /// Origin height above the ellipsoid, metres.
    alt0_m: f64,
}

impl LocalFrame {
    /// The frame whose point `(0, 0)` is `origin`.
    pub fn new(origin: &GeoOrigin) -> Self {
        Self {
            lat0_rad: origin.lat_deg.to_radians(),
            lon0_rad: origin.lon_deg.to_radians(),
            alt0_m: origin.alt_m,
        }
    }

    /// The origin's height above the ellipsoid, metres.
    pub fn origin_alt_m(&self) -> f64 {
        self.alt0_m
    }

    /// The latitude and longitude of the local point `(east_m, north_m)`.
    pub fn to_geodetic(&self, east_m: f64, north_m: f64) -> LatLon {
        let (lat, lon, _height) = enu2geodetic(
            east_m,
            north_m,
            0.0,
            self.lat0_rad,
            self.lon0_rad,
            self.alt0_m,
            Ellipsoid::WGS84,
        );
        LatLon {
            lat_deg: lat.to_degrees(),
            lon_deg: lon.to_degrees(),
        }
    }

    /// The local point `(east_m, north_m)` whose geodetic position is `p`: the tangent plane
    /// meets the ellipsoid normal at `p`.
    pub fn to_local(&self, p: LatLon) -> (f64, f64) {
        let (lat, lon) = (p.lat_deg.to_radians(), p.lon_deg.to_radians());
        let enu_at = |height_m: f64| {
            geodetic2enu(
                lat,
                lon,
                height_m,
                self.lat0_rad,
                self.lon0_rad,
                self.alt0_m,
                Ellipsoid::WGS84,
            )
        };
        // The ENU position is affine in the height along the normal: p(h) = p(0) + h d.
        let (e0, n0, u0) = enu_at(self.alt0_m);
        let (e1, n1, u1) = enu_at(self.alt0_m + 1.0);
        let (de, dn, du) = (e1 - e0, n1 - n0, u1 - u0);
        // du is about cos(distance / R) > 0 anywhere on the origin's hemisphere.
        let h = if du.abs() > f64::EPSILON {
            -u0 / du
        } else {
            0.0
        };
        (e0 + h * de, n0 + h * dn)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(lat_deg: f64, lon_deg: f64, alt_m: f64) -> LocalFrame {
        LocalFrame::new(&GeoOrigin {
            lat_deg,
            lon_deg,
            alt_m,
        })
    }

    #[test]
    fn round_trip_is_exact_to_a_millimetre_over_100_km() {
        let origins = [
            frame(0.0, 0.0, 0.0),
            frame(39.9, 32.8, 938.0),
            frame(-33.9, 151.2, 40.0),
            frame(64.1, -21.9, 10.0),
            frame(78.2, 15.6, 0.0),
            frame(47.3, -179.9, 500.0),
        ];
        let mut worst = 0.0f64;
        for f in &origins {
            for i in 0..=40 {
                for j in 0..=40 {
                    let e = -100_000.0 + 5_000.0 * f64::from(i);
                    let n = -100_000.0 + 5_000.0 * f64::from(j);
                    let (e2, n2) = f.to_local(f.to_geodetic(e, n));
                    worst = worst.max((e2 - e).hypot(n2 - n));
                }
            }
        }
        assert!(worst < 1e-3, "worst round-trip error {worst} m");
    }

    #[test]
    fn the_origin_maps_to_itself_and_north_is_north() {
        let f = frame(39.9, 32.8, 938.0);
        let o = f.to_geodetic(0.0, 0.0);
        assert!((o.lat_deg - 39.9).abs() < 1e-12 && (o.lon_deg - 32.8).abs() < 1e-12);
        let north = f.to_geodetic(0.0, 1000.0);
        let east = f.to_geodetic(1000.0, 0.0);
        assert!(north.lat_deg > 39.9 && (north.lon_deg - 32.8).abs() < 1e-9);
        assert!(east.lon_deg > 32.8 && (east.lat_deg - 39.9).abs() < 1e-6);
        // 1 km north is about 1/111 degree of latitude.
        assert!((north.lat_deg - 39.9 - 1000.0 / 111_030.0).abs() < 1e-4);
    }

    #[test]
    fn geodetic_to_local_and_back_is_exact_too() {
        let f = frame(52.5, 13.4, 34.0);
        for (lat, lon) in [(52.9, 13.4), (52.5, 14.6), (51.8, 12.5), (52.5, 13.4)] {
            let (e, n) = f.to_local(LatLon {
                lat_deg: lat,
                lon_deg: lon,
            });
            let back = f.to_geodetic(e, n);
            // 1e-8 degree is about 1 mm.
            assert!(
                (back.lat_deg - lat).abs() < 1e-8,
                "{lat} -> {}",
                back.lat_deg
            );
            assert!(
                (back.lon_deg - lon).abs() < 1e-8,
                "{lon} -> {}",
                back.lon_deg
            );
        }
    }
}
