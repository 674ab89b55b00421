//! Threat clearance of a flown path, exact, with where it is smallest.
//!
//! **Value.** The smallest clearance over the path is the minimum over its primitives of
//! sead-geom's exact primitive clearance ([`ThreatField::primitive_clearance_m`]: closed
//! forms for segments, certified minimisations for arcs), signed: negative exactly when the
//! path enters a threat.
//!
//! **Where.** On the primitive that attains it, the point is found by a best-first branch and
//! bound on the point clearance `f(s)` along the primitive ([`ThreatField::clearance_m`]),
//! which is 1-Lipschitz in the arc length `s` (a point clearance is 1-Lipschitz in the point,
//! and the point moves at unit speed along `s`): on an interval of half-width `h` around `m`,
//! `f >= max(exact, f(m) - h)`. Intervals are split, lowest bound first, until a point within
//! [`CLEARANCE_TOLERANCE_M`] of the exact value is found (or [`MAX_CLEARANCE_EVALUATIONS`]
//! point evaluations were made: then the best point found is given, and the value stays the
//! exact one).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use sead_geom::{Point2, Primitive, ThreatField};

use crate::FlightPath;

/// How close to the exact smallest clearance the point given as "where" is, metres.
pub const CLEARANCE_TOLERANCE_M: f64 = 1e-3;

/// Largest number of point-clearance evaluations spent locating the smallest clearance.
pub const MAX_CLEARANCE_EVALUATIONS: usize = 1 << 16;

/// The smallest clearance of a path to the threats of a field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathClearance {
    /// The exact smallest signed clearance over the path, metres (negative inside a threat).
    pub clearance_m: f64,
    /// Arc length along the path where it is attained (within [`CLEARANCE_TOLERANCE_M`]),
    /// metres.
    pub at_m: f64,
    /// The point there.
    pub point: Point2,
    /// The point clearance at `point`, metres (`>= clearance_m`, within the tolerance unless
    /// the evaluation budget ran out).
    pub point_clearance_m: f64,
}

/// An interval of one primitive, ordered by its lower bound (lowest first in the heap).
#[derive(Clone, Copy, Debug)]
struct Interval {
    lower_m: f64,
    lo_m: f64,
    hi_m: f64,
}

impl PartialEq for Interval {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Interval {}
impl PartialOrd for Interval {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Interval {
    fn cmp(&self, other: &Self) -> Ordering {
        // BinaryHeap is a max-heap: the lowest bound is the greatest; ties by position.
        other
            .lower_m
            .total_cmp(&self.lower_m)
            .then(other.lo_m.total_cmp(&self.lo_m))
    }
}

/// Where on `prim` the clearance comes within the tolerance of `exact_m`: (arc length
/// within the primitive, point clearance there).
fn locate(prim: &Primitive, field: &ThreatField, exact_m: f64) -> (f64, f64) {
    let f = |s: f64| field.clearance_m(prim.point_at(s));
    let len = prim.length_m();
    let mut best = (0.0, f(0.0));
    let end = f(len);
    if end < best.1 {
        best = (len, end);
    }
    let mut heap = BinaryHeap::new();
    heap.push(Interval {
        lower_m: exact_m,
        lo_m: 0.0,
        hi_m: len,
    });
    let mut evaluations = 2;
    while best.1 > exact_m + CLEARANCE_TOLERANCE_M && evaluations < MAX_CLEARANCE_EVALUATIONS {
        let Some(iv) = heap.pop() else { break };
        let m = 0.5 * (iv.lo_m + iv.hi_m);
        let h = 0.5 * (iv.hi_m - iv.lo_m);
        let fm = f(m);
        evaluations += 1;
        if fm < best.1 {
            best = (m, fm);
        }
        let lower_m = (fm - h).max(exact_m);
        if h > 0.0 && lower_m < best.1 - CLEARANCE_TOLERANCE_M {
            heap.push(Interval {
                lower_m,
                lo_m: iv.lo_m,
                hi_m: m,
            });
            heap.push(Interval {
                lower_m,
                lo_m: m,
                hi_m: iv.hi_m,
            });
        }
    }
    best
}

/// The smallest clearance of `path` to the threats of `field`, exact, and where; `None`
/// without threats.
///
/// ```
/// use sead_geom::{Point2, Primitive, Segment, ThreatField, ThreatSpec};
/// use sead_rendezvous::{FlightPath, path_clearance};
/// let seg = Segment::new(Point2::new(-1000.0, 500.0), Point2::new(1000.0, 500.0));
/// let path = FlightPath::new(vec![Primitive::Segment(seg)]).unwrap();
/// let circle = ThreatSpec::Circle { center_m: [0.0, 0.0], radius_m: 300.0 };
/// let field = ThreatField::from_specs(&[circle], 0.0).unwrap();
/// let c = path_clearance(&path, &field).unwrap();
/// assert!((c.clearance_m - 200.0).abs() < 1e-9);
/// assert!((c.at_m - 1000.0).abs() < 1.0);
/// ```
pub fn path_clearance(path: &FlightPath, field: &ThreatField) -> Option<PathClearance> {
    if field.is_empty() {
        return None;
    }
    let mut best: Option<(usize, f64)> = None;
    for (i, prim) in path.primitives().iter().enumerate() {
        let c = field.primitive_clearance_m(prim);
        if best.is_none_or(|(_, b)| c < b) {
            best = Some((i, c));
        }
    }
    let (i, clearance_m) = best?;
    let prims = path.primitives();
    let start_m: f64 = prims[..i].iter().map(Primitive::length_m).sum();
    let (s, point_clearance_m) = locate(&prims[i], field, clearance_m);
    Some(PathClearance {
        clearance_m,
        at_m: start_m + s,
        point: prims[i].point_at(s),
        point_clearance_m,
    })
}
