//! Path utilities shared by the planners and their callers: polyline length and exact
//! exposure, the search box of Eqs. (7)-(8), Dubins smoothing and its exposure, and a sound
//! free-space disconnection test.

use std::collections::VecDeque;

use sead_dubins::{DubinsChain, DubinsError, DubinsPath, PointAtNext};
use sead_geom::{Aabb, Point2, Primitive, Segment, ThreatField};
use serde::{Deserialize, Serialize};

use crate::{PlanRequest, PpgError};

/// Length of the polyline through `points`, metres.
pub fn polyline_length_m(points: &[Point2]) -> f64 {
    points.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// Some segment of the polyline through `points` enters a threat (exact, per segment).
pub fn polyline_intersects(field: &ThreatField, points: &[Point2]) -> bool {
    points
        .windows(2)
        .any(|w| field.intersects(&Primitive::Segment(Segment::new(w[0], w[1]))))
}

/// Length of the polyline through `points` inside threats, metres (summed over threats).
pub fn polyline_exposure_m(field: &ThreatField, points: &[Point2]) -> f64 {
    points
        .windows(2)
        .map(|w| field.exposure_m(&Primitive::Segment(Segment::new(w[0], w[1]))))
        .sum()
}

/// The search region of the swarm planners and the sampling region of the RRT family: the
/// bounding box of start and goal grown by `alpha_m` in x and `beta_m` in y.
///
/// Paper Sec. 4.3.1 (i), Eqs. (7)-(8). The paper leaves alpha and beta open; the default is
/// 5 km each, enough to bend around threats a few kilometres wide.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SearchBox {
    /// Growth in x (alpha in Eq. 7), metres, >= 0.
    pub alpha_m: f64,
    /// Growth in y (beta in Eq. 8), metres, >= 0.
    pub beta_m: f64,
}

impl Default for SearchBox {
    fn default() -> Self {
        Self {
            alpha_m: 5_000.0,
            beta_m: 5_000.0,
        }
    }
}

impl SearchBox {
    /// Checks alpha and beta.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] for a negative or non-finite growth.
    pub fn check(&self) -> Result<(), PpgError> {
        for (name, v) in [("alpha_m", self.alpha_m), ("beta_m", self.beta_m)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(PpgError::InvalidParameter {
                    name,
                    reason: format!("must be finite and >= 0, got {v} m"),
                });
            }
        }
        Ok(())
    }

    /// The box of Eqs. (7)-(8) for `start` and `goal`.
    ///
    /// ```
    /// use sead_geom::Point2;
    /// use sead_ppg::SearchBox;
    /// let b = SearchBox { alpha_m: 1.0, beta_m: 2.0 }.region(Point2::new(0.0, 5.0), Point2::new(3.0, 1.0));
    /// assert_eq!((b.min.x, b.min.y, b.max.x, b.max.y), (-1.0, -1.0, 4.0, 7.0));
    /// ```
    pub fn region(&self, start: Point2, goal: Point2) -> Aabb {
        Aabb {
            min: Point2::new(
                start.x.min(goal.x) - self.alpha_m,
                start.y.min(goal.y) - self.beta_m,
            ),
            max: Point2::new(
                start.x.max(goal.x) + self.alpha_m,
                start.y.max(goal.y) + self.beta_m,
            ),
        }
    }
}

/// The Dubins chain flown through `waypoints` (start and goal positions included, as in
/// [`crate::PlanOutcome::waypoints`]): start pose, the paper's point-at-next headings at the
/// middle waypoints, the request's terminal heading, radius `req.r_max_m` (Sec. 3).
///
/// # Errors
/// [`PpgError::Dubins`] for a bad radius or a non-finite pose.
pub fn smooth(req: &PlanRequest<'_>, waypoints: &[Point2]) -> Result<DubinsChain, PpgError> {
    Ok(chain_through(req, waypoints)?)
}

/// [`smooth`] with the Dubins error as it is.
pub(crate) fn chain_through(
    req: &PlanRequest<'_>,
    waypoints: &[Point2],
) -> Result<DubinsChain, DubinsError> {
    let middle = if waypoints.len() >= 2 {
        &waypoints[1..waypoints.len() - 1]
    } else {
        &[]
    };
    DubinsChain::through(req.start, middle, req.goal, req.r_max_m, &PointAtNext)
}

/// Some primitive of `chain` enters a threat (exact).
pub fn chain_intersects(field: &ThreatField, chain: &DubinsChain) -> bool {
    chain
        .legs()
        .iter()
        .flat_map(DubinsPath::primitives_iter)
        .any(|p| field.intersects(&p))
}

/// Length of `chain` inside threats, metres (exact, summed over threats).
pub fn chain_exposure_m(field: &ThreatField, chain: &DubinsChain) -> f64 {
    chain
        .legs()
        .iter()
        .flat_map(DubinsPath::primitives_iter)
        .map(|p| field.exposure_m(&p))
        .sum()
}

/// `false` only when there is provably no threat-free path from `a` to `b` inside `domain`.
///
/// The domain is cut into at most `cells_per_side` x `cells_per_side` square cells. A cell is
/// *blocked* when the signed clearance at its centre is below minus half its diagonal, so the
/// whole closed cell lies inside one (open) threat region. Any free path inside the domain
/// visits a chain of unblocked cells in which consecutive cells share an edge or a corner, so
/// when an 8-connected flood fill from `a`'s cell does not reach `b`'s cell, no free path
/// exists. The converse does not hold (the test is conservative): `true` proves nothing.
pub fn free_space_connected(
    field: &ThreatField,
    a: Point2,
    b: Point2,
    domain: Aabb,
    cells_per_side: usize,
) -> bool {
    let size = domain.size();
    let n = cells_per_side.max(2);
    let cell_m = size.x.max(size.y) / n as f64;
    if !(cell_m.is_finite() && cell_m > 0.0) {
        return true;
    }
    let nx = ((size.x / cell_m).ceil() as usize).max(1);
    let ny = ((size.y / cell_m).ceil() as usize).max(1);
    let half_diag_m = cell_m * std::f64::consts::FRAC_1_SQRT_2 * (1.0 + 1e-9);
    let cell_of = |p: Point2| -> (usize, usize) {
        let i = ((p.x - domain.min.x) / cell_m).floor();
        let j = ((p.y - domain.min.y) / cell_m).floor();
        (
            (i.max(0.0) as usize).min(nx - 1),
            (j.max(0.0) as usize).min(ny - 1),
        )
    };
    let blocked = |i: usize, j: usize| -> bool {
        let c = Point2::new(
            domain.min.x + (i as f64 + 0.5) * cell_m,
            domain.min.y + (j as f64 + 0.5) * cell_m,
        );
        field.clearance_m(c) < -half_diag_m
    };
    let (ai, aj) = cell_of(a);
    let (bi, bj) = cell_of(b);
    // 0 unknown, 1 visited, 2 blocked.
    let mut state = vec![0u8; nx * ny];
    let mut queue = VecDeque::new();
    state[aj * nx + ai] = 1;
    queue.push_back((ai, aj));
    while let Some((i, j)) = queue.pop_front() {
        if (i, j) == (bi, bj) {
            return true;
        }
        for dj in -1i64..=1 {
            for di in -1i64..=1 {
                let (ni, nj) = (i as i64 + di, j as i64 + dj);
                if ni < 0 || nj < 0 || ni >= nx as i64 || nj >= ny as i64 {
                    continue;
                }
                let (ni, nj) = (ni as usize, nj as usize);
                let k = nj * nx + ni;
                if state[k] != 0 {
                    continue;
                }
                if blocked(ni, nj) {
                    state[k] = 2;
                } else {
                    state[k] = 1;
                    queue.push_back((ni, nj));
                }
            }
        }
    }
    false
}

/// Greedy line-of-sight shortening of a waypoint path: from each kept point, jump to the farthest later point
/// the straight segment to which clears `field` (exact). Start and goal are kept; a path
/// that was threat-free stays threat-free.
///
/// RRT paths have a node every step (0.15 km); a Dubins chain through them at a turn radius
/// of several hundred metres loops at almost every node. Pruning first keeps the path
/// threat-free and makes it flyable at a realistic length.
///
/// ```
/// use sead_geom::{Point2, ThreatField, ThreatSpec};
/// use sead_ppg::path::{polyline_intersects, prune_line_of_sight};
/// let field = ThreatField::from_specs(
///     &[ThreatSpec::Circle { center_m: [500.0, 0.0], radius_m: 200.0 }],
///     0.0,
/// )
/// .unwrap();
/// let path: Vec<Point2> = [(0.0, 0.0), (0.0, 300.0), (250.0, 300.0), (500.0, 300.0),
///     (750.0, 300.0), (1000.0, 0.0)].into_iter().map(Point2::from).collect();
/// let pruned = prune_line_of_sight(&field, &path);
/// assert!(pruned.len() < path.len());
/// assert_eq!((pruned.first(), pruned.last()), (path.first(), path.last()));
/// assert!(!polyline_intersects(&field, &pruned));
/// ```
pub fn prune_line_of_sight(field: &ThreatField, points: &[Point2]) -> Vec<Point2> {
    let Some(&first) = points.first() else {
        return Vec::new();
    };
    let mut kept = vec![first];
    let mut i = 0;
    while i + 1 < points.len() {
        let mut next = i + 1;
        for j in (i + 2..points.len()).rev() {
            let seg = Primitive::Segment(Segment::new(points[i], points[j]));
            if !field.intersects(&seg) {
                next = j;
                break;
            }
        }
        kept.push(points[next]);
        i = next;
    }
    kept
}
