//! The geometry of the six words (Shkel and Lumelsky), in the world frame.
//!
//! Everything is computed relative to the start position (so that results are invariant
//! under translation up to rounding) with unit heading vectors, and the turn of each arc
//! from the signed angle between two unit vectors (`atan2(cross, dot)`), which is accurate
//! for tiny and for nearly full turns. Turns within [`ANGLE_EPS_RAD`] of 0 or 2 pi are
//! snapped to 0, so rounding noise never adds a spurious full loop.

use core::f64::consts::{PI, TAU};

use sead_geom::{Pose2, Vec2};

use crate::{DubinsError, Word};

/// Turns closer than this to 0 or to 2 pi are taken as 0 (radians).
pub(crate) const ANGLE_EPS_RAD: f64 = 1e-12;
/// Two turning circles whose centres are closer than this times the radius are the same
/// circle: the path is one arc (the end position then is within this distance of the goal).
pub(crate) const CONCENTRIC_EPS: f64 = 1e-10;
/// Relative tolerance on the tangency conditions (inner tangents of CSC, the middle circle
/// of CCC): a query this close to the boundary gets the limiting path instead of none.
pub(crate) const TANGENCY_EPS: f64 = 1e-12;

/// `x` wrapped into `[0, 2 pi)`; fast for the small multiples of 2 pi seen here.
#[inline]
pub(crate) fn wrap_2pi(x: f64) -> f64 {
    if (0.0..TAU).contains(&x) {
        x
    } else if (-TAU..0.0).contains(&x) {
        let y = x + TAU;
        if y >= TAU { 0.0 } else { y }
    } else if (TAU..2.0 * TAU).contains(&x) {
        x - TAU
    } else {
        sead_geom::angle::wrap_to_2pi(x)
    }
}

/// A turn in `[0, 2 pi)` with rounding noise at both ends snapped to 0.
#[inline]
fn snap(turn_rad: f64) -> f64 {
    if !(ANGLE_EPS_RAD..=TAU - ANGLE_EPS_RAD).contains(&turn_rad) {
        0.0
    } else {
        turn_rad
    }
}

/// Euclidean length by `sqrt(x^2 + y^2)`: faster than `hypot`, and safe here because
/// [`Query::new`] rejects distances whose square overflows.
#[inline]
fn norm(v: Vec2) -> f64 {
    v.length_squared().sqrt()
}

/// `v` scaled to unit length, `None` for the zero vector.
#[inline]
fn unit(v: Vec2) -> Option<Vec2> {
    let n = norm(v);
    (n > 0.0).then(|| v / n)
}

/// Signed angle from unit vector `a` to unit vector `b`, in `(-pi, pi]`.
#[inline]
fn signed_angle(a: Vec2, b: Vec2) -> f64 {
    a.cross(b).atan2(a.dot(b))
}

/// The signed angle from unit vector `a` to vector `b` (non-zero, of any length) for the
/// fast length: `atan2` of the `libm` crate (musl's, within an ulp of the platform's), pure
/// Rust without the rounding-mode save and restore of glibc's `atan2`, which made that call
/// a quarter of the fast length's time. It may differ from [`signed_angle`] in the last bit,
/// so lengths computed with it agree with the built paths' to rounding (1e-12 relative).
#[inline]
fn signed_angle_fast(a: Vec2, b: Vec2) -> f64 {
    libm::atan2(a.cross(b), a.dot(b))
}

/// A validated query, with everything the six words share.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Query {
    /// Turn radius, metres.
    pub r: f64,
    /// Unit heading at the start.
    h0: Vec2,
    /// Unit heading at the goal.
    h1: Vec2,
    /// Goal position relative to the start, metres.
    d: Vec2,
    /// Left-circle centres of start and goal, relative to the start position.
    cl0: Vec2,
    cl1: Vec2,
    /// Right-circle centres.
    cr0: Vec2,
    cr1: Vec2,
    /// `wrap_2pi(th1 - th0)`: the counter-clockwise heading change.
    w_ccw: f64,
    /// `wrap_2pi(th0 - th1)`: the clockwise heading change.
    w_cw: f64,
}

/// The solution of one word: first turn (rad), straight (m) or middle turn (rad), last turn
/// (rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Params {
    pub first_rad: f64,
    /// Metres for CSC words, radians for CCC words.
    pub middle: f64,
    pub last_rad: f64,
}

impl Params {
    /// Segment lengths, metres.
    #[inline]
    pub fn lengths_m(self, word: Word, r: f64) -> [f64; 3] {
        let middle_m = if word.is_ccc() {
            r * self.middle
        } else {
            self.middle
        };
        [r * self.first_rad, middle_m, r * self.last_rad]
    }
}

/// Total of three segment lengths, always summed in the same order.
#[inline]
pub(crate) fn total_m(lengths_m: [f64; 3]) -> f64 {
    lengths_m[0] + lengths_m[1] + lengths_m[2]
}

/// Checks the radius.
#[inline]
pub(crate) fn check_radius(radius_m: f64) -> Result<(), DubinsError> {
    if radius_m.is_finite() && radius_m > 0.0 {
        Ok(())
    } else {
        Err(DubinsError::BadRadius { radius_m })
    }
}

impl Query {
    /// Validates the inputs and precomputes what the words share.
    ///
    /// # Errors
    /// [`DubinsError::BadRadius`], [`DubinsError::NotFinite`], [`DubinsError::OutOfRange`].
    #[inline]
    pub fn new(start: Pose2, goal: Pose2, radius_m: f64) -> Result<Self, DubinsError> {
        check_radius(radius_m)?;
        if !start.is_finite() {
            return Err(DubinsError::NotFinite { what: "start" });
        }
        if !goal.is_finite() {
            return Err(DubinsError::NotFinite { what: "goal" });
        }
        Self::new_unchecked_finite(start, goal, radius_m)
    }

    /// As [`Query::new`] for inputs already known finite with a valid radius.
    #[inline]
    pub fn new_unchecked_finite(
        start: Pose2,
        goal: Pose2,
        radius_m: f64,
    ) -> Result<Self, DubinsError> {
        Self::with_directions(start, start.direction(), goal, goal.direction(), radius_m)
    }

    /// As [`Query::new_unchecked_finite`] with the unit headings given: `h0` must be
    /// `start.direction()` and `h1` `goal.direction()` (bit for bit), which lets a chain
    /// compute each pose's direction once.
    #[inline]
    pub fn with_directions(
        start: Pose2,
        h0: Vec2,
        goal: Pose2,
        h1: Vec2,
        radius_m: f64,
    ) -> Result<Self, DubinsError> {
        let r = radius_m;
        let d = goal.position - start.position;
        let scale = d.x.abs() + d.y.abs() + 4.0 * r;
        if !(scale * scale).is_finite() {
            return Err(DubinsError::OutOfRange {
                distance_m: d.length(),
                radius_m,
            });
        }
        let n0 = h0.perp() * r;
        let n1 = h1.perp() * r;
        let dth = goal.heading_rad - start.heading_rad;
        let w_ccw = wrap_2pi(dth);
        let w_cw = if w_ccw == 0.0 { 0.0 } else { TAU - w_ccw };
        Ok(Self {
            r,
            h0,
            h1,
            d,
            cl0: n0,
            cl1: d + n1,
            cr0: -n0,
            cr1: d - n1,
            w_ccw,
            w_cw,
        })
    }

    /// The heading change in the turning sense `s` (+1 left, -1 right), in `[0, 2 pi)`.
    #[inline]
    fn w(&self, s: f64) -> f64 {
        if s > 0.0 { self.w_ccw } else { self.w_cw }
    }

    /// Solves one word, `None` when the word has no path.
    #[inline]
    pub fn solve(&self, word: Word) -> Option<Params> {
        match word {
            Word::LSL => Some(self.outer(1.0, self.cl0, self.cl1)),
            Word::RSR => Some(self.outer(-1.0, self.cr0, self.cr1)),
            Word::LSR => self.inner(1.0, self.cl0, self.cr1),
            Word::RSL => self.inner(-1.0, self.cr0, self.cl1),
            Word::LRL => self.ccc(1.0, self.cl0, self.cl1),
            Word::RLR => self.ccc(-1.0, self.cr0, self.cr1),
        }
    }

    /// LSL (`s = 1`) or RSR (`s = -1`): the outer tangent of two circles turned the same way.
    #[inline]
    fn outer(&self, s: f64, c0: Vec2, c1: Vec2) -> Params {
        let v = c1 - c0;
        let dist = norm(v);
        let w = self.w(s);
        if dist <= CONCENTRIC_EPS * self.r {
            // Goal on the start's turning circle, heading along it: one arc.
            return Params {
                first_rad: snap(w),
                middle: 0.0,
                last_rad: 0.0,
            };
        }
        let u = v / dist;
        let first = snap(wrap_2pi(s * signed_angle(self.h0, u)));
        let last = snap(wrap_2pi(w - first));
        Params {
            first_rad: first,
            middle: dist,
            last_rad: last,
        }
    }

    /// LSR (`s0 = 1`) or RSL (`s0 = -1`): the inner tangent of two opposite circles.
    #[inline]
    fn inner(&self, s0: f64, c0: Vec2, c1: Vec2) -> Option<Params> {
        self.inner_with::<false>(s0, c0, c1)
    }

    /// [`Query::inner`]; with `FAST` the turn angle comes from [`signed_angle_fast`] on the
    /// unnormalised tangent direction (atan2 is scale-invariant; that saves a square root
    /// and two divisions), equal to `inner`'s to rounding.
    #[inline]
    fn inner_with<const FAST: bool>(&self, s0: f64, c0: Vec2, c1: Vec2) -> Option<Params> {
        let v = c1 - c0;
        let dist_sq = v.length_squared();
        let four_r_sq = 4.0 * self.r * self.r;
        let straight_sq = dist_sq - four_r_sq;
        if straight_sq < -TANGENCY_EPS * four_r_sq {
            return None;
        }
        let straight = straight_sq.max(0.0).sqrt();
        // Direction of the tangent: v = l u - s0 2 r perp(u), solved for u (times |v|^2).
        let dir = v * straight + v.perp() * (s0 * 2.0 * self.r);
        let angle = if FAST {
            if dir == Vec2::ZERO {
                return None;
            }
            signed_angle_fast(self.h0, dir)
        } else {
            signed_angle(self.h0, unit(dir)?)
        };
        let first = snap(wrap_2pi(s0 * angle));
        // The last turn is the other way: s1 = -s0, so s1 (th1 - psi) = w(-s0) + first.
        let last = snap(wrap_2pi(self.w(-s0) + first));
        Some(Params {
            first_rad: first,
            middle: straight,
            last_rad: last,
        })
    }

    /// LRL (`s = 1`) or RLR (`s = -1`): a middle circle tangent to both, turned the other way,
    /// with the middle turn of at least pi (the only CCC that can be optimal).
    #[inline]
    fn ccc(&self, s: f64, c0: Vec2, c1: Vec2) -> Option<Params> {
        let v = c1 - c0;
        let dist_sq = v.length_squared();
        let r = self.r;
        let sixteen_r_sq = 16.0 * r * r;
        if dist_sq > sixteen_r_sq * (1.0 + TANGENCY_EPS) {
            return None;
        }
        let dist = dist_sq.sqrt();
        if dist <= CONCENTRIC_EPS * r {
            // Same circle: a CCC would need a full middle loop; the CSC arc is shorter.
            return None;
        }
        let v_unit = v / dist;
        let half_chord = (4.0 * r * r - 0.25 * dist_sq).max(0.0).sqrt();
        // The middle circle lies to the left of c0 -> c1 for LRL, to the right for RLR.
        let cm = c0 + v * 0.5 + v_unit.perp() * (s * half_chord);
        let to_mid = unit(cm - c0)?;
        let h_t1 = to_mid.perp() * s;
        let first = snap(wrap_2pi(s * signed_angle(self.h0, h_t1)));
        let middle = TAU - 2.0 * (dist / (4.0 * r)).min(1.0).asin();
        let last = snap(wrap_2pi(self.w(s) - first + middle));
        Some(Params {
            first_rad: first,
            middle,
            last_rad: last,
        })
    }

    /// The shortest of `words` (the first of equal lengths), with its parameters.
    pub fn shortest_among(&self, words: &[Word]) -> Option<(Word, Params, f64)> {
        let mut best: Option<(Word, Params, f64)> = None;
        for &word in words {
            if let Some(p) = self.solve(word) {
                let len = total_m(p.lengths_m(word, self.r));
                if best.is_none_or(|(_, _, b)| len < b) {
                    best = Some((word, p, len));
                }
            }
        }
        best
    }

    /// Lower bounds of the six words' lengths (`INFINITY` when a word surely has no path),
    /// cheap: square roots only.
    #[inline]
    fn lower_bounds(&self) -> [f64; 6] {
        let r = self.r;
        let margin = 1e-9 * (r + self.d.x.abs() + self.d.y.abs());
        let lsl = norm(self.cl1 - self.cl0);
        let rsr = norm(self.cr1 - self.cr0);
        let lsr_sq = (self.cr1 - self.cl0).length_squared();
        let rsl_sq = (self.cl1 - self.cr0).length_squared();
        let four_r_sq = 4.0 * r * r;
        // Turns of LSL add to w_ccw or w_ccw + 2 pi (w_cw for RSR); of LSR / RSL to at least
        // the smaller of the two; a CCC middle turn is at least pi.
        let lb_same = |w: f64| if w > TAU - 1e-6 { 0.0 } else { w };
        let w_min = self.w_ccw.min(self.w_cw);
        let inner = |dsq: f64| {
            if dsq < four_r_sq * (1.0 - 1e-9) {
                f64::INFINITY
            } else {
                (dsq - four_r_sq).max(0.0).sqrt() + r * w_min - margin
            }
        };
        let ccc = |dsq: f64| {
            if dsq > 16.0 * r * r * (1.0 + 1e-9) {
                f64::INFINITY
            } else {
                r * PI - margin
            }
        };
        [
            lsl + r * lb_same(self.w_ccw) - margin,
            inner(lsr_sq),
            inner(rsl_sq),
            rsr + r * lb_same(self.w_cw) - margin,
            ccc(rsr * rsr),
            ccc(lsl * lsl),
        ]
    }

    /// Length of LSL (`s = 1`) or RSR (`s = -1`) in metres without any inverse
    /// trigonometry: the two turns add up to `w` or `w + 2 pi`, decided by whether the
    /// tangent direction lies in the turning sector from the start heading to the goal's.
    /// Equal to `length_m` to rounding (the same snapping of near-zero turns is applied).
    #[inline]
    fn outer_length_fast(&self, s: f64, c0: Vec2, c1: Vec2, h1: Vec2) -> f64 {
        let r = self.r;
        let v = c1 - c0;
        let dist = norm(v);
        let w = self.w(s);
        if dist <= CONCENTRIC_EPS * r {
            return r * snap(w);
        }
        let u = v / dist;
        let (cos_u, sin_u) = (self.h0.dot(u), s * self.h0.cross(u));
        if cos_u > 0.0 && sin_u.abs() <= ANGLE_EPS_RAD {
            // First turn snapped to 0.
            return dist + r * snap(w);
        }
        // Pseudo-angle: monotone in the turn angle on [0, 2 pi), values in [0, 4).
        let pseudo = |c: f64, sn: f64| if sn >= 0.0 { 1.0 - c } else { 3.0 + c };
        let limit = if w >= TAU - 2.0 * ANGLE_EPS_RAD {
            4.0
        } else {
            // The goal heading turned a further ANGLE_EPS_RAD: a last turn of nearly 2 pi
            // is snapped to 0, so a tangent just past the goal heading is still inside.
            let h1e = h1 + h1.perp() * (s * ANGLE_EPS_RAD);
            pseudo(self.h0.dot(h1e), s * self.h0.cross(h1e))
        };
        let turns = if pseudo(cos_u, sin_u) <= limit {
            w
        } else {
            w + TAU
        };
        dist + r * turns
    }

    /// The shortest word and its length, for the fitness: [`Query::shortest_fast_params`]
    /// with the inner words' turns from [`signed_angle_fast`], so the length agrees with the
    /// built path's to rounding (1e-12 relative; the same word unless two words tie to
    /// rounding).
    #[inline]
    pub fn shortest_fast(&self) -> (Word, f64) {
        let (word, len, _) = self.shortest_search::<true>();
        (word, len)
    }

    /// The shortest word, its length and the winner's parameters when they were computed on
    /// the way (LSR, RSL and the CCC words; `None` for LSL and RSR, whose fast length needs
    /// no parameters): `solve(word)` would return the same values. LSL and RSR are
    /// evaluated without inverse trigonometry; LSR, RSL and the CCC words only when a lower
    /// bound of their length is below the best so far. Agrees with
    /// `shortest_among(&Word::ALL)` to rounding (the same word unless two words tie to
    /// rounding).
    #[inline]
    pub fn shortest_fast_params(&self) -> (Word, f64, Option<Params>) {
        self.shortest_search::<false>()
    }

    /// The search of [`Query::shortest_fast_params`]; with `FAST` the inner words are
    /// solved by `inner_with::<true>` (their parameters then differ from `solve`'s in the
    /// last bit).
    #[inline]
    fn shortest_search<const FAST: bool>(&self) -> (Word, f64, Option<Params>) {
        let lsl = self.outer_length_fast(1.0, self.cl0, self.cl1, self.h1);
        let rsr = self.outer_length_fast(-1.0, self.cr0, self.cr1, self.h1);
        let mut best = if rsr < lsl {
            (Word::RSR, rsr, None)
        } else {
            (Word::LSL, lsl, None)
        };
        let lb = self.lower_bounds();
        for word in [Word::LSR, Word::RSL, Word::RLR, Word::LRL] {
            if lb[word.index()] > best.1 {
                continue;
            }
            let solved = match word {
                Word::LSR if FAST => self.inner_with::<true>(1.0, self.cl0, self.cr1),
                Word::RSL if FAST => self.inner_with::<true>(-1.0, self.cr0, self.cl1),
                _ => self.solve(word),
            };
            if let Some(p) = solved {
                let len = total_m(p.lengths_m(word, self.r));
                if len < best.1 || (len == best.1 && word.index() < best.0.index()) {
                    best = (word, len, Some(p));
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_2pi_matches_geom_helper() {
        for k in -400..400 {
            let x = f64::from(k) * 0.0731 - 1e-17;
            let a = wrap_2pi(x);
            assert!((0.0..TAU).contains(&a), "{x} -> {a}");
            let b = sead_geom::angle::wrap_to_2pi(x);
            assert!(
                (a - b).abs() < 1e-12 || (a - b).abs() > TAU - 1e-12,
                "{x}: {a} vs {b}"
            );
        }
        assert!(wrap_2pi(-1e-300) < TAU);
    }

    #[test]
    fn snap_removes_noise_only() {
        assert_eq!(snap(1e-15), 0.0);
        assert_eq!(snap(TAU - 1e-15), 0.0);
        assert_eq!(snap(1e-6), 1e-6);
    }
}
