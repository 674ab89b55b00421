//! Discs (with the margin folded into the radius: inflating a disc is exact).
//!
//! Every query is closed form: segments by the quadratic of the line in the disc, arcs by
//! the intersection of two circles.

use core::f64::consts::TAU;

use super::{
    clipped_unit_length, fix_sign, line_disc_chord, point_segment_dist2, segment_hits_disc,
};
use crate::angle::wrap_to_2pi;
use crate::{Arc, Point2, Segment};

/// An open disc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Circle {
    pub center: Point2,
    /// Radius including the margin, metres.
    pub radius_m: f64,
    /// `radius_m^2`.
    pub radius2: f64,
}

impl Circle {
    pub(crate) fn new(center: Point2, radius_m: f64) -> Self {
        Self {
            center,
            radius_m,
            radius2: radius_m * radius_m,
        }
    }

    #[inline(always)]
    pub(crate) fn contains(&self, p: Point2) -> bool {
        p.distance_squared(self.center) < self.radius2
    }

    #[inline]
    pub(crate) fn clearance(&self, p: Point2) -> f64 {
        let d2 = p.distance_squared(self.center);
        fix_sign(d2.sqrt() - self.radius_m, d2 < self.radius2)
    }

    #[inline(always)]
    pub(crate) fn segment_intersects(&self, seg: &Segment) -> bool {
        segment_hits_disc(seg.start, seg.end, self.center, self.radius2)
    }

    #[inline]
    pub(crate) fn segment_exposure(&self, seg: &Segment) -> f64 {
        match line_disc_chord(seg.start, seg.delta(), self.center, self.radius2) {
            Some((lo, hi)) => clipped_unit_length(lo, hi) * seg.length_m(),
            None => 0.0,
        }
    }

    #[inline]
    pub(crate) fn segment_clearance(&self, seg: &Segment) -> f64 {
        let d2 = point_segment_dist2(self.center, seg.start, seg.end);
        fix_sign(d2.sqrt() - self.radius_m, self.segment_intersects(seg))
    }

    /// Half-width `alpha` of the window of polar angles (around the arc's centre, centred on
    /// the direction `phi` to the disc centre) whose circle points are inside the disc:
    /// `Full`, `Empty` or `Window(phi, alpha)`.
    fn arc_window(&self, arc: &Arc) -> ArcWindow {
        let to_c = self.center - arc.center;
        let dist = to_c.length();
        let big_r = arc.radius_m;
        if dist == 0.0 || big_r == 0.0 {
            // Every point of the arc is at distance `big_r` from the disc centre.
            return if big_r * big_r < self.radius2 {
                ArcWindow::Full
            } else {
                ArcWindow::Empty
            };
        }
        // |p - c|^2 = R^2 + D^2 - 2 R D cos(theta - phi) < r^2
        let kappa = (big_r * big_r + dist * dist - self.radius2) / (2.0 * big_r * dist);
        if kappa >= 1.0 || kappa.is_nan() {
            ArcWindow::Empty
        } else if kappa < -1.0 {
            ArcWindow::Full
        } else {
            ArcWindow::Window(to_c.angle(), kappa.acos())
        }
    }

    pub(crate) fn arc_exposure(&self, arc: &Arc) -> f64 {
        let width = arc.sweep_rad.abs();
        if !(width > 0.0) {
            return 0.0;
        }
        let angle = match self.arc_window(arc) {
            ArcWindow::Empty => 0.0,
            ArcWindow::Full => width,
            ArcWindow::Window(phi, alpha) => {
                let lo = arc.start_angle_rad.min(arc.start_angle_rad + arc.sweep_rad);
                let turns = (width / TAU).floor();
                let rem = width - turns * TAU;
                // Window [delta, delta + 2 alpha] relative to lo, delta in [0, 2 pi).
                let delta = wrap_to_2pi(phi - alpha - lo);
                let w2 = 2.0 * alpha;
                let overlap = |a: f64, b: f64| (b.min(rem) - a.max(0.0)).max(0.0);
                turns * w2 + overlap(delta, delta + w2) + overlap(delta - TAU, delta - TAU + w2)
            }
        };
        angle * arc.radius_m
    }

    pub(crate) fn arc_intersects(&self, arc: &Arc) -> bool {
        if arc.length_m() > 0.0 {
            self.arc_exposure(arc) > 0.0
        } else {
            self.contains(arc.start_point())
        }
    }

    pub(crate) fn arc_clearance(&self, arc: &Arc) -> f64 {
        let to_c = self.center - arc.center;
        let dist = to_c.length();
        let width = arc.sweep_rad.abs();
        let lo = arc.start_angle_rad.min(arc.start_angle_rad + arc.sweep_rad);
        // The arc point nearest the disc centre is in the direction of the centre, when the
        // arc passes that direction; otherwise an end point.
        let passes = dist == 0.0 || width >= TAU || wrap_to_2pi(to_c.angle() - lo) <= width;
        let nearest = if passes {
            (dist - arc.radius_m).abs()
        } else {
            let a = arc.start_point().distance(self.center);
            let b = arc.end_point().distance(self.center);
            a.min(b)
        };
        fix_sign(nearest - self.radius_m, self.arc_intersects(arc))
    }
}

enum ArcWindow {
    Empty,
    Full,
    Window(f64, f64),
}
