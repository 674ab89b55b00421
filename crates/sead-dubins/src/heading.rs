//! Heading rules: the heading a chain flies through each middle waypoint.

use sead_geom::{Point2, Pose2, Vec2};

/// Rule for the heading at each middle waypoint of a chain (a strategy: see
/// [`crate::DubinsChain::through`]).
///
/// Implementations return one heading (radians, counter-clockwise from +x) per waypoint, in
/// order. The chain checks the count and that each heading is finite.
pub trait HeadingRule {
    /// Headings at `waypoints`, for a chain from `start` to `goal`.
    fn headings(&self, start: Pose2, waypoints: &[Point2], goal: Pose2) -> Vec<f64>;
}

/// The paper's rule (Paper Sec. 3.1, Fig. 4): the heading at a waypoint points at the next
/// point (the next waypoint, or the goal's position after the last one).
///
/// When the next point coincides with the waypoint, the heading of the previous leg's
/// direction is used (from the previous point, or the start heading when that coincides
/// too).
///
/// ```
/// use sead_dubins::{HeadingRule, PointAtNext};
/// use sead_geom::{Point2, Pose2};
/// let h = PointAtNext.headings(
///     Pose2::new(0.0, 0.0, 0.0),
///     &[Point2::new(1.0, 0.0)],
///     Pose2::new(1.0, 1.0, 0.0),
/// );
/// assert!((h[0] - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct PointAtNext;

/// Headings along the bisector of the incoming and outgoing directions: the direction of
/// `unit(p_i - p_{i-1}) + unit(p_{i+1} - p_i)`, which turns half-way at each waypoint and
/// usually gives shorter chains than [`PointAtNext`] (not the paper's rule).
///
/// Falls back to the outgoing direction when the two cancel (a reversal) or the incoming
/// one is undefined, and to the incoming one (or the start heading) when the outgoing one is.
///
/// ```
/// use sead_dubins::{Bisector, HeadingRule};
/// use sead_geom::{Point2, Pose2};
/// let h = Bisector.headings(
///     Pose2::new(0.0, 0.0, 0.0),
///     &[Point2::new(1.0, 0.0)],
///     Pose2::new(1.0, 1.0, 0.0),
/// );
/// assert!((h[0] - core::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct Bisector;

/// The point after waypoint `i`.
fn next_point(waypoints: &[Point2], goal: Pose2, i: usize) -> Point2 {
    waypoints.get(i + 1).copied().unwrap_or(goal.position)
}

/// The point before waypoint `i`.
fn prev_point(start: Pose2, waypoints: &[Point2], i: usize) -> Point2 {
    if i == 0 {
        start.position
    } else {
        waypoints[i - 1]
    }
}

impl HeadingRule for PointAtNext {
    fn headings(&self, start: Pose2, waypoints: &[Point2], goal: Pose2) -> Vec<f64> {
        let mut out = Vec::with_capacity(waypoints.len());
        let mut previous_heading = start.heading_rad;
        for (i, &p) in waypoints.iter().enumerate() {
            let out_dir = next_point(waypoints, goal, i) - p;
            let in_dir = p - prev_point(start, waypoints, i);
            let heading = if out_dir != Vec2::ZERO {
                out_dir.angle()
            } else if in_dir != Vec2::ZERO {
                in_dir.angle()
            } else {
                previous_heading
            };
            out.push(heading);
            previous_heading = heading;
        }
        out
    }
}

impl HeadingRule for Bisector {
    fn headings(&self, start: Pose2, waypoints: &[Point2], goal: Pose2) -> Vec<f64> {
        let mut out = Vec::with_capacity(waypoints.len());
        let mut previous_heading = start.heading_rad;
        for (i, &p) in waypoints.iter().enumerate() {
            let out_dir = (next_point(waypoints, goal, i) - p).normalized();
            let in_dir = (p - prev_point(start, waypoints, i)).normalized();
            let heading = match (in_dir, out_dir) {
                (Some(a), Some(b)) => (a + b).normalized().map_or(b.angle(), Vec2::angle),
                (None, Some(b)) => b.angle(),
                (Some(a), None) => a.angle(),
                (None, None) => previous_heading,
            };
            out.push(heading);
            previous_heading = heading;
        }
        out
    }
}

impl<R: HeadingRule + ?Sized> HeadingRule for &R {
    fn headings(&self, start: Pose2, waypoints: &[Point2], goal: Pose2) -> Vec<f64> {
        (**self).headings(start, waypoints, goal)
    }
}

#[cfg(test)]
mod tests {
    use core::f64::consts::{FRAC_PI_2, PI};

    use super::*;

    #[test]
    fn point_at_next_uses_goal_after_last_waypoint() {
        let wps = [Point2::new(1.0, 0.0), Point2::new(1.0, 1.0)];
        let h = PointAtNext.headings(Pose2::new(0.0, 0.0, 0.0), &wps, Pose2::new(0.0, 1.0, 0.0));
        assert!((h[0] - FRAC_PI_2).abs() < 1e-15);
        assert!((h[1] - PI).abs() < 1e-15);
    }

    #[test]
    fn coincident_points_fall_back_to_previous_direction() {
        let wps = [Point2::new(1.0, 0.0), Point2::new(1.0, 0.0)];
        let goal = Pose2::new(1.0, 0.0, 0.0);
        for rule in [&PointAtNext as &dyn HeadingRule, &Bisector] {
            let h = rule.headings(Pose2::new(0.0, 0.0, 0.7), &wps, goal);
            assert_eq!(h, vec![0.0, 0.0]);
            let h = rule.headings(Pose2::new(1.0, 0.0, 0.7), &wps, goal);
            assert_eq!(h, vec![0.7, 0.7]);
        }
    }

    #[test]
    fn bisector_reversal_uses_outgoing_direction() {
        let wps = [Point2::new(1.0, 0.0)];
        let h = Bisector.headings(Pose2::new(0.0, 0.0, 0.0), &wps, Pose2::new(0.0, 0.0, 0.0));
        assert!((h[0] - PI).abs() < 1e-15);
    }
}
