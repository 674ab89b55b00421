//! Chains of shortest Dubins paths through waypoints.

use sead_geom::{Point2, Pose2, Primitive};

use crate::solve::check_radius;
use crate::{DubinsError, DubinsPath, HeadingRule};

/// Shortest Dubins legs from a start pose through waypoints to a goal pose (Paper Sec. 3.1,
/// Fig. 4; Sec. 3.2, Fig. 6): the smoothing of a polyline into a flyable path.
///
/// The heading at each middle waypoint comes from a [`HeadingRule`] (the paper uses
/// [`crate::PointAtNext`]); the goal heading is the terminal attack heading. Each leg is
/// [`DubinsPath::shortest`] at the one radius.
///
/// ```
/// use core::f64::consts::FRAC_PI_2;
/// use sead_dubins::{DubinsChain, PointAtNext};
/// use sead_geom::{Point2, Pose2};
/// let chain = DubinsChain::through(
///     Pose2::new(0.0, 0.0, FRAC_PI_2),
///     &[Point2::new(0.0, 1000.0), Point2::new(1000.0, 1000.0)],
///     Pose2::new(1000.0, 0.0, -FRAC_PI_2),
///     100.0,
///     &PointAtNext,
/// )?;
/// assert_eq!(chain.legs().len(), 3);
/// let sum: f64 = chain.legs().iter().map(|l| l.length_m()).sum();
/// assert!((chain.length_m() - sum).abs() < 1e-9);
/// assert!(chain.end_pose().position.distance(Point2::new(1000.0, 0.0)) < 1e-6);
/// # Ok::<(), sead_dubins::DubinsError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DubinsChain {
    legs: Vec<DubinsPath>,
    /// Arc length at the start of each leg, metres (`starts_m[0] = 0`).
    starts_m: Vec<f64>,
    length_m: f64,
}

impl DubinsChain {
    /// The chain from `start` through `waypoints` to `goal` at turn radius `radius_m`
    /// (metres), with the middle headings from `rule`. No waypoints gives one leg.
    ///
    /// # Errors
    /// [`DubinsError::BadRadius`], [`DubinsError::NotFinite`] (start or goal),
    /// [`DubinsError::NotFiniteWaypoint`], [`DubinsError::HeadingCount`] and
    /// [`DubinsError::NotFiniteHeading`] for a faulty rule, [`DubinsError::OutOfRange`].
    pub fn through(
        start: Pose2,
        waypoints: &[Point2],
        goal: Pose2,
        radius_m: f64,
        rule: &dyn HeadingRule,
    ) -> Result<Self, DubinsError> {
        check_radius(radius_m)?;
        if !start.is_finite() {
            return Err(DubinsError::NotFinite { what: "start" });
        }
        if !goal.is_finite() {
            return Err(DubinsError::NotFinite { what: "goal" });
        }
        if let Some(index) = waypoints.iter().position(|p| !p.is_finite()) {
            return Err(DubinsError::NotFiniteWaypoint { index });
        }
        let headings = rule.headings(start, waypoints, goal);
        if headings.len() != waypoints.len() {
            return Err(DubinsError::HeadingCount {
                expected: waypoints.len(),
                got: headings.len(),
            });
        }
        if let Some(index) = headings.iter().position(|h| !h.is_finite()) {
            return Err(DubinsError::NotFiniteHeading {
                index,
                heading_rad: headings[index],
            });
        }
        let mut poses = Vec::with_capacity(waypoints.len() + 2);
        poses.push(start);
        poses.extend(
            waypoints
                .iter()
                .zip(&headings)
                .map(|(&p, &h)| Pose2::at(p, h)),
        );
        poses.push(goal);
        Self::through_poses(&poses, radius_m)
    }

    /// The chain of shortest legs between consecutive `poses` (at least two) at turn radius
    /// `radius_m`.
    ///
    /// # Errors
    /// [`DubinsError::BadRadius`]; [`DubinsError::NotFinite`] for fewer than two poses
    /// (`what = "pose list"`) or a non-finite pose; [`DubinsError::OutOfRange`].
    pub fn through_poses(poses: &[Pose2], radius_m: f64) -> Result<Self, DubinsError> {
        check_radius(radius_m)?;
        if poses.len() < 2 {
            return Err(DubinsError::NotFinite { what: "pose list" });
        }
        let mut legs = Vec::with_capacity(poses.len() - 1);
        let mut starts_m = Vec::with_capacity(poses.len() - 1);
        let mut length_m = 0.0;
        for pair in poses.windows(2) {
            let leg = DubinsPath::shortest(pair[0], pair[1], radius_m)?;
            starts_m.push(length_m);
            length_m += leg.length_m();
            legs.push(leg);
        }
        Ok(Self {
            legs,
            starts_m,
            length_m,
        })
    }

    /// The legs in flight order (at least one).
    #[inline]
    pub fn legs(&self) -> &[DubinsPath] {
        &self.legs
    }

    /// Total length, metres (the sum of the legs' lengths).
    #[inline]
    pub fn length_m(&self) -> f64 {
        self.length_m
    }

    /// The start pose.
    pub fn start(&self) -> Pose2 {
        self.legs
            .first()
            .map_or(Pose2::default(), DubinsPath::start)
    }

    /// The pose at the end of the last leg (the goal, to rounding).
    pub fn end_pose(&self) -> Pose2 {
        self.legs
            .last()
            .map_or(Pose2::default(), DubinsPath::end_pose)
    }

    /// Pose at arc length `s_m` (metres) along the whole chain, clamped to `[0, length]`.
    /// The heading is continuous within a leg, not across legs (each leg starts from its
    /// waypoint's heading as given).
    pub fn pose_at(&self, s_m: f64) -> Pose2 {
        let s = if s_m.is_nan() {
            0.0
        } else {
            s_m.clamp(0.0, self.length_m)
        };
        let i = self.starts_m.partition_point(|&a| a <= s).saturating_sub(1);
        match self.legs.get(i) {
            Some(leg) => leg.pose_at(s - self.starts_m[i]),
            None => Pose2::default(),
        }
    }

    /// Poses every `step_m` metres along each leg (each leg sampled from its own start, the
    /// shared waypoint pose appearing once), plus the final pose.
    ///
    /// # Errors
    /// [`DubinsError::BadStep`] when `step_m` is not positive and finite.
    pub fn sample(&self, step_m: f64) -> Result<Vec<Pose2>, DubinsError> {
        let mut out = Vec::new();
        let n = self.legs.len();
        for (i, leg) in self.legs.iter().enumerate() {
            let mut first = true;
            leg.for_each_sample(step_m, |s, pose| {
                // Skip the end of every leg but the last (the next leg starts there).
                let is_end = s >= leg.length_m() && !first;
                first = false;
                if !(is_end && i + 1 < n) {
                    out.push(pose);
                }
            })?;
        }
        Ok(out)
    }

    /// All legs' primitives in flight order (zero-length pieces skipped).
    pub fn primitives(&self) -> Vec<Primitive> {
        let mut out = Vec::with_capacity(3 * self.legs.len());
        for leg in &self.legs {
            leg.push_primitives(&mut out);
        }
        out
    }
}
