//! Visibility culling of the tangents from one disc: an obstacle is skipped for a turning
//! direction when every tangent ray towards it, in that direction, passes through the
//! inside of a nearer obstacle first.
//!
//! A tangent leaving disc `a` (centre `ca`, radius `ra`) in direction `phi`, turning
//! counter-clockwise, starts at `p = ca + ra u(phi - pi/2)` (clockwise: `u(phi + pi/2)`).
//! For a circle of centre `c`, at distance `D` and bearing `psi` from `ca`, the ray's
//! offset from `c` is `D sin(psi - phi) + ra` (clockwise: `- ra`) and the foot of `c`
//! lies `D cos(psi - phi) <= D` along it. So:
//!
//! - every tangent to an obstacle inside the circle `(c, r)` has its direction in the
//!   closed interval where `|offset| <= r`, and length at least `D - r - ra`;
//! - every ray whose direction lies in the open interval where `|offset| < rho`, for a
//!   circle `(c', rho)` inside a threat (an *occluder*), passes through that threat's
//!   inside at the foot of `c'`, at most `D'` along.
//!
//! An obstacle whose interval is covered by the intervals of occluders with
//! `D' < D - r - ra` is hidden in that direction: each of its tangents would fail the
//! exact check. Intervals are widened (targets) and narrowed (occluders) by
//! [`ANGLE_MARGIN_RAD`] and occluder radii shrunk, so rounding never culls a visible
//! tangent.

use core::f64::consts::{PI, TAU};

/// Angular safety margin of the interval tests, radians.
const ANGLE_MARGIN_RAD: f64 = 1e-9;

/// One obstacle as seen from the entered disc.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Seen {
    /// Index of the obstacle.
    pub obstacle: u32,
    /// Turning directions (bits) already known to be hidden.
    pub hidden: u8,
    /// Its centre from the disc's centre, and the distance.
    pub offset: sead_geom::Vec2,
    pub distance_m: f64,
    /// Bearing of `offset` (computed by [`cull`] when needed; NaN before).
    pub bearing_rad: f64,
    /// Bounding radius (node radii included) and occluder radius (inside the threat).
    pub bound_radius_m: f64,
    pub occluder_radius_m: f64,
}

/// `angle` in `[0, TAU)`, for angles within a few turns of it (no division).
#[inline]
fn wrap(angle: f64) -> f64 {
    let mut a = angle;
    while a < 0.0 {
        a += TAU;
    }
    while a >= TAU {
        a -= TAU;
    }
    a
}

/// Disjoint open angular intervals in `[0, TAU)`, sorted.
#[derive(Clone, Debug, Default)]
pub(crate) struct Coverage {
    spans: Vec<(f64, f64)>,
}

impl Coverage {
    fn clear(&mut self) {
        self.spans.clear();
    }

    /// Adds `(lo, hi)`, `lo < hi`, both in `[0, TAU]`; open intervals that only touch
    /// are not merged (their common end is not covered).
    fn add_plain(&mut self, lo: f64, hi: f64) {
        let i = self.spans.partition_point(|s| s.1 <= lo);
        let mut j = i;
        let (mut lo, mut hi) = (lo, hi);
        while j < self.spans.len() && self.spans[j].0 < hi {
            lo = lo.min(self.spans[j].0);
            hi = hi.max(self.spans[j].1);
            j += 1;
        }
        if i == j {
            self.spans.insert(i, (lo, hi));
        } else {
            self.spans[i] = (lo, hi);
            self.spans.drain(i + 1..j);
        }
    }

    /// Every direction is covered.
    fn full(&self) -> bool {
        self.spans.first() == Some(&(0.0, TAU))
    }

    /// Adds the interval of `width` from `start` (any angle), split at `0`.
    fn add(&mut self, start: f64, width: f64) {
        if width >= TAU {
            self.spans.clear();
            self.spans.push((0.0, TAU));
            return;
        }
        let lo = wrap(start);
        let hi = lo + width;
        if hi <= TAU {
            self.add_plain(lo, hi);
        } else {
            self.add_plain(lo, TAU);
            self.add_plain(0.0, hi - TAU);
        }
    }

    /// `[lo, hi]` lies inside one span (strictly inside at its ends, except at `0` and
    /// `TAU`, where split spans meet).
    fn covers_plain(&self, lo: f64, hi: f64) -> bool {
        let i = self.spans.partition_point(|s| s.1 < hi);
        self.spans.get(i).is_some_and(|s| {
            (s.0 < lo || (s.0 == 0.0 && lo == 0.0)) && (hi < s.1 || (s.1 == TAU && hi == TAU))
        })
    }

    /// The closed interval of `width` from `start` is covered.
    fn covers(&self, start: f64, width: f64) -> bool {
        if width >= TAU {
            return self.spans.first().is_some_and(|s| *s == (0.0, TAU));
        }
        let lo = wrap(start);
        let hi = lo + width;
        if hi <= TAU {
            self.covers_plain(lo, hi)
        } else {
            self.covers_plain(lo, TAU) && self.covers_plain(0.0, hi - TAU)
        }
    }
}

/// The directions `phi` with `|D sin(psi - phi) + sign ra| < r`, forward: start and width
/// (`sign` +1 counter-clockwise, -1 clockwise), or `None` when `D <= 0`.
fn interval(seen: &Seen, radius_m: f64, ra: f64, sign: f64) -> Option<(f64, f64)> {
    let d = seen.distance_m;
    if d.is_nan() || d <= 0.0 {
        return None;
    }
    let asin = |x: f64| x.clamp(-1.0, 1.0).asin();
    // delta = psi - phi in (asin((-r - s ra) / D), asin((r - s ra) / D)).
    let lo_delta = asin((-radius_m - sign * ra) / d);
    let hi_delta = asin((radius_m - sign * ra) / d);
    (hi_delta > lo_delta).then_some((seen.bearing_rad - hi_delta, hi_delta - lo_delta))
}

/// The bearing of `seen`, computed once.
fn bearing(seen: &mut Seen) -> f64 {
    if seen.bearing_rad.is_nan() {
        seen.bearing_rad = seen.offset.y.atan2(seen.offset.x);
    }
    seen.bearing_rad
}

/// Culls the obstacles of `seen` (sorted by `distance_m`) for a disc of radius `ra`: bit
/// 1 of `hidden[i]` set when `seen[i]` is hidden counter-clockwise, bit 2 clockwise.
/// Targets are taken in order; the occluders of target `i` are the obstacles closer than
/// the smallest `distance - bound radius - ra` from `i` on (so the occluder set only
/// grows); once every direction is covered both ways, the rest is hidden.
pub(crate) fn cull(
    seen: &mut [Seen],
    ra: f64,
    reach: &mut Vec<f64>,
    coverage: &mut [Coverage; 2],
    hidden: &mut Vec<u8>,
) {
    hidden.clear();
    hidden.resize(seen.len(), 0);
    reach.clear();
    reach.extend(seen.iter().map(|s| s.distance_m - s.bound_radius_m - ra));
    for i in (0..reach.len().saturating_sub(1)).rev() {
        reach[i] = reach[i].min(reach[i + 1]);
    }
    for c in coverage.iter_mut() {
        c.clear();
    }
    let mut next = 0;
    for i in 0..seen.len() {
        let limit = reach[i];
        if limit.is_nan() || limit <= 0.0 {
            continue;
        }
        while next < seen.len() && seen[next].distance_m < limit {
            let occ = &mut seen[next];
            next += 1;
            if occ.occluder_radius_m.is_nan() || occ.occluder_radius_m <= 0.0 {
                continue;
            }
            bearing(occ);
            for (slot, sign) in [(0, 1.0), (1, -1.0)] {
                if let Some((start, width)) = interval(occ, occ.occluder_radius_m, ra, sign)
                    && width > 2.0 * ANGLE_MARGIN_RAD
                {
                    coverage[slot].add(start + ANGLE_MARGIN_RAD, width - 2.0 * ANGLE_MARGIN_RAD);
                }
            }
        }
        if coverage[0].full() && coverage[1].full() {
            hidden[i..].fill(3);
            return;
        }
        let target = &mut seen[i];
        bearing(target);
        for (slot, sign, bit) in [(0, 1.0, 1u8), (1, -1.0, 2u8)] {
            if let Some((start, width)) = interval(target, target.bound_radius_m, ra, sign) {
                let (start, width) = (start - ANGLE_MARGIN_RAD, width + 2.0 * ANGLE_MARGIN_RAD);
                if width < PI && coverage[slot].covers(start, width) {
                    hidden[i] |= bit;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_merges_and_wraps() {
        let mut c = Coverage::default();
        c.add(1.0, 0.5);
        c.add(1.4, 0.5);
        assert!(c.covers(1.1, 0.7));
        assert!(!c.covers(0.9, 0.3));
        c.add(TAU - 0.2, 0.4);
        assert!(c.covers(TAU - 0.1, 0.2));
        assert!(!c.covers(TAU - 0.3, 0.2));
        assert_eq!(c.spans.len(), 3);
    }
}
