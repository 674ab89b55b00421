//! Certified subdivision of circular arcs against a shape's signed clearance (ellipses:
//! an arc against an ellipse has no closed form).
//!
//! A shape supplies, for a point at arc length `s` and a half-width `w`, the signed
//! clearance `f(s)` (negative inside, sign agreeing with `contains`) and a lower and an
//! upper bound of `f` valid on all of `[s - w, s + w]`. The bounds are first order (the
//! clearance is 1-Lipschitz in arc length) and, where the shape's clearance is smooth,
//! second order (`|f''| <= curvature bound`), which keeps the work per level constant
//! near tangencies. An interval whose bounds have one sign is decided; the others are
//! split until they are [`ARC_TOL_M`] long, and such a leaf is classified by the sign at
//! its midpoint. Exposure is thus exact to within `ARC_TOL_M` per boundary crossing, and an
//! arc that enters a region by less than about `ARC_TOL_M` may be reported as not entering.
//!
//! When the sample budget or the depth cap runs out on an interval that is still
//! undecided (pathological input only: thousands of crossings), the answer for that
//! interval is the conservative one, never a guess from one sample: it counts as inside
//! for `intersects` and `exposure`, and its lower bound is taken for the clearance.

use crate::{Arc, Point2, Vec2};

/// Length of the sub-arcs below which subdivision stops, metres.
pub(crate) const ARC_TOL_M: f64 = 1e-9;

/// Recursion depth cap (2^-64 of any arc is far below `ARC_TOL_M` for every real length).
const MAX_DEPTH: u32 = 64;

/// Most samples one query may take. Regular input needs a few hundred per boundary
/// crossing; the budget only bounds the time of pathological input, whose undecided
/// intervals then get the conservative answer (see the module docs).
const MAX_SAMPLES: u32 = 1 << 16;

/// An arc parametrised by arc length.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ArcGeom {
    pub center: Point2,
    pub radius_m: f64,
    pub start_rad: f64,
    pub sweep_rad: f64,
    pub length_m: f64,
    /// +1 counter-clockwise, -1 clockwise.
    pub turn: f64,
}

impl ArcGeom {
    #[inline]
    pub(crate) fn new(arc: &Arc) -> Self {
        Self {
            center: arc.center,
            radius_m: arc.radius_m,
            start_rad: arc.start_angle_rad,
            sweep_rad: arc.sweep_rad,
            length_m: arc.length_m(),
            turn: if arc.sweep_rad >= 0.0 { 1.0 } else { -1.0 },
        }
    }

    /// Point and unit tangent (direction of travel) at arc length `s`.
    #[inline]
    pub(crate) fn point_tangent(&self, s: f64) -> (Point2, Vec2) {
        let frac = if self.length_m > 0.0 {
            s / self.length_m
        } else {
            0.0
        };
        let u = Vec2::from_angle(self.start_rad + self.sweep_rad * frac);
        (self.center + u * self.radius_m, u.perp() * self.turn)
    }

    /// Curvature of the arc, 1/m.
    #[inline]
    pub(crate) fn curvature(&self) -> f64 {
        1.0 / self.radius_m
    }
}

/// Value of a shape's clearance at a point and bounds over a neighbourhood.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ArcSample {
    /// Signed clearance at the sample point, metres (sign agrees with `contains`).
    pub value: f64,
    /// Lower bound over the interval.
    pub lower: f64,
    /// Upper bound over the interval.
    pub upper: f64,
}

impl ArcSample {
    /// First-order bounds only (1-Lipschitz clearance).
    #[inline]
    pub(crate) fn lipschitz(value: f64, w: f64) -> Self {
        Self {
            value,
            lower: value - w,
            upper: value + w,
        }
    }

    /// Tightens the lower bound of a convex function of the plane (a signed distance to a
    /// convex set) sampled along the arc: with `slope` the derivative along the arc of its
    /// supporting plane at the sample, the gradient inequality and the arc's deviation from
    /// its tangent (at most `kappa w^2 / 2`) give `f >= value - |slope| w - kappa w^2 / 2`.
    #[inline]
    pub(crate) fn with_convex_lower(mut self, slope: f64, kappa: f64, w: f64) -> Self {
        self.lower = self
            .lower
            .max(self.value - slope.abs() * w - 0.5 * kappa * w * w);
        self
    }

    /// Tightens the bounds with a second-order Taylor bound: `slope` is the derivative at
    /// the sample, `m2` a bound of `|f''|` valid on the whole interval.
    #[inline]
    pub(crate) fn with_second_order(mut self, slope: f64, m2: f64, w: f64) -> Self {
        let spread = slope.abs() * w + 0.5 * m2 * w * w;
        self.lower = self.lower.max(self.value - spread);
        self.upper = self.upper.min(self.value + spread);
        self
    }
}

/// A shape's clearance along an arc.
pub(crate) trait ArcClearance {
    /// Signed clearance at arc length `s` with bounds valid on `[s - w, s + w]`.
    fn sample(&self, arc: &ArcGeom, s: f64, w: f64) -> ArcSample;
}

/// Length of `arc` inside the shape, metres.
pub(crate) fn exposure(shape: &impl ArcClearance, arc: &ArcGeom) -> f64 {
    if !(arc.length_m > 0.0) {
        return 0.0;
    }
    let mut budget = MAX_SAMPLES;
    exposure_rec(shape, arc, 0.0, arc.length_m, 0, &mut budget)
}

fn exposure_rec(
    shape: &impl ArcClearance,
    arc: &ArcGeom,
    s0: f64,
    s1: f64,
    depth: u32,
    budget: &mut u32,
) -> f64 {
    let w = 0.5 * (s1 - s0);
    let mid = s0 + w;
    let smp = shape.sample(arc, mid, w);
    *budget = budget.saturating_sub(1);
    if smp.lower >= 0.0 || smp.value.is_nan() {
        return 0.0;
    }
    if smp.upper < 0.0 {
        return s1 - s0;
    }
    if depth >= MAX_DEPTH || *budget == 0 {
        // Out of budget and undecided: conservatively inside.
        return s1 - s0;
    }
    if !(2.0 * w > ARC_TOL_M) {
        return if smp.value < 0.0 { s1 - s0 } else { 0.0 };
    }
    exposure_rec(shape, arc, s0, mid, depth + 1, budget)
        + exposure_rec(shape, arc, mid, s1, depth + 1, budget)
}

/// Some point of `arc` lies inside the shape.
pub(crate) fn intersects(shape: &impl ArcClearance, arc: &ArcGeom) -> bool {
    if !(arc.length_m > 0.0) {
        return shape.sample(arc, 0.0, 0.0).value < 0.0;
    }
    let mut budget = MAX_SAMPLES;
    intersects_rec(shape, arc, 0.0, arc.length_m, 0, &mut budget)
}

fn intersects_rec(
    shape: &impl ArcClearance,
    arc: &ArcGeom,
    s0: f64,
    s1: f64,
    depth: u32,
    budget: &mut u32,
) -> bool {
    let w = 0.5 * (s1 - s0);
    let mid = s0 + w;
    let smp = shape.sample(arc, mid, w);
    *budget = budget.saturating_sub(1);
    if smp.value < 0.0 || smp.upper < 0.0 {
        return true;
    }
    if smp.lower >= 0.0 || !(2.0 * w > ARC_TOL_M) || smp.value.is_nan() {
        return false;
    }
    if depth >= MAX_DEPTH || *budget == 0 {
        // Out of budget and undecided: conservatively inside.
        return true;
    }
    intersects_rec(shape, arc, s0, mid, depth + 1, budget)
        || intersects_rec(shape, arc, mid, s1, depth + 1, budget)
}

/// Minimum of the signed clearance along `arc`, to within [`ARC_TOL_M`] (branch and bound).
pub(crate) fn min_clearance(shape: &impl ArcClearance, arc: &ArcGeom) -> f64 {
    let mut best = shape.sample(arc, 0.0, 0.0).value;
    if !(arc.length_m > 0.0) || best.is_nan() {
        return best;
    }
    // A coarse pass first, so that pruning starts from a good incumbent.
    for k in 1..=32 {
        let v = shape.sample(arc, arc.length_m * k as f64 / 32.0, 0.0).value;
        best = best.min(v);
    }
    let mut budget = MAX_SAMPLES;
    min_rec(shape, arc, 0.0, arc.length_m, 0, &mut best, &mut budget);
    best
}

fn min_rec(
    shape: &impl ArcClearance,
    arc: &ArcGeom,
    s0: f64,
    s1: f64,
    depth: u32,
    best: &mut f64,
    budget: &mut u32,
) {
    let w = 0.5 * (s1 - s0);
    let mid = s0 + w;
    let smp = shape.sample(arc, mid, w);
    *budget = budget.saturating_sub(1);
    if smp.value < *best {
        *best = smp.value;
    }
    if smp.lower >= *best - ARC_TOL_M || !(2.0 * w > ARC_TOL_M) || smp.value.is_nan() {
        return;
    }
    if depth >= MAX_DEPTH || *budget == 0 {
        // Out of budget: the interval's lower bound, conservatively.
        *best = best.min(smp.lower);
        return;
    }
    min_rec(shape, arc, s0, mid, depth + 1, best, budget);
    min_rec(shape, arc, mid, s1, depth + 1, best, budget);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::ellipse::Ellipse;

    /// Every sample's bounds hold on dense points of its interval.
    fn bounds_hold(shape: &impl ArcClearance, exact: impl Fn(Point2) -> f64, arc: &Arc) {
        let g = ArcGeom::new(arc);
        let len = g.length_m;
        for k in 0..200 {
            let mid = len * (k as f64 + 0.5) / 200.0;
            for w in [len / 3.0, len / 17.0, len / 200.0, 1e-3, 1e-6] {
                let smp = shape.sample(&g, mid, w);
                for j in 0..=100 {
                    let s = (mid - w + 2.0 * w * j as f64 / 100.0).clamp(0.0, len);
                    let v = exact(g.point_tangent(s).0);
                    assert!(
                        v >= smp.lower - 1e-9 && v <= smp.upper + 1e-9,
                        "mid {mid} w {w} s {s}: {v} not in [{}, {}] (value {})",
                        smp.lower,
                        smp.upper,
                        smp.value
                    );
                }
            }
        }
    }

    #[test]
    fn ellipse_arc_bounds_hold() {
        let e = Ellipse::new(
            Point2::new(-7.296972718760156, 11.230703056343485),
            0.8997364671873135,
            9.686981873445648 * 7.458280567802039,
            9.686981873445648,
            0.0,
        );
        let arc = Arc::new(
            Point2::new(-4.93269827572872, -34.65897597118091),
            47.68272836033671,
            0.0,
            -5.6673583525125935,
        );
        bounds_hold(&e, |p| e.clearance(p), &arc);
        let e = Ellipse::new(Point2::new(1.0, 2.0), 0.3, 6.0, 1.0, 0.7);
        bounds_hold(
            &e,
            |p| e.clearance(p),
            &Arc::new(Point2::new(0.0, -3.0), 4.5, 0.2, 5.0),
        );
    }
}
