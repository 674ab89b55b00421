//! A flown path: a continuous sequence of segments and arcs, with arc-length look-ups,
//! cutting and re-joining.

use sead_geom::angle::angle_diff;
use sead_geom::{Arc, Pose2, Primitive, ThreatField};

use crate::RendezvousError;

/// Primitives shorter than this are dropped when a path is built, metres.
pub const MIN_PIECE_M: f64 = 1e-9;
/// Largest accepted position gap between consecutive primitives, metres.
pub const JOIN_TOLERANCE_M: f64 = 1e-6;
/// Largest accepted heading jump between consecutive primitives, radians.
pub const JOIN_TOLERANCE_RAD: f64 = 1e-6;

/// A G1-continuous path made of [`Primitive`]s, with cumulative arc lengths.
///
/// Built once, validated (finite numbers, consecutive pieces join in position and heading,
/// zero-length pieces dropped); then queried by arc length `s_m` from its start.
///
/// ```
/// use sead_geom::{Point2, Primitive, Segment};
/// use sead_rendezvous::FlightPath;
/// let seg = Segment::new(Point2::new(0.0, 0.0), Point2::new(100.0, 0.0));
/// let path = FlightPath::new(vec![Primitive::Segment(seg)]).unwrap();
/// assert_eq!(path.length_m(), 100.0);
/// assert_eq!(path.pose_at(25.0).position, Point2::new(25.0, 0.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct FlightPath {
    primitives: Vec<Primitive>,
    /// `cumulative_m[i]` is the arc length at the start of primitive `i`; one more entry
    /// than primitives, the last being the total length.
    cumulative_m: Vec<f64>,
}

fn primitive_is_finite(p: &Primitive) -> bool {
    match p {
        Primitive::Segment(s) => s.start.is_finite() && s.end.is_finite(),
        Primitive::Arc(a) => {
            a.center.is_finite()
                && a.radius_m.is_finite()
                && a.radius_m > 0.0
                && a.start_angle_rad.is_finite()
                && a.sweep_rad.is_finite()
        }
    }
}

/// Heading of travel at the start (`at_end = false`) or end of `p`.
fn heading_of(p: &Primitive, at_end: bool) -> f64 {
    let s = if at_end { p.length_m() } else { 0.0 };
    p.pose_at(s).heading_rad
}

impl FlightPath {
    /// A path from its primitives, in flight order.
    ///
    /// # Errors
    /// [`RendezvousError::NonFinitePrimitive`], [`RendezvousError::Discontinuous`] (a gap over
    /// [`JOIN_TOLERANCE_M`] or a heading jump over [`JOIN_TOLERANCE_RAD`]) or
    /// [`RendezvousError::EmptyPath`].
    pub fn new(primitives: Vec<Primitive>) -> Result<Self, RendezvousError> {
        let mut kept: Vec<Primitive> = Vec::with_capacity(primitives.len());
        for p in primitives {
            if !primitive_is_finite(&p) {
                return Err(RendezvousError::NonFinitePrimitive { index: kept.len() });
            }
            if p.length_m() < MIN_PIECE_M {
                continue;
            }
            if let Some(prev) = kept.last() {
                let gap_m = prev.end_point().distance(p.start_point());
                let heading_jump_rad =
                    angle_diff(heading_of(prev, true), heading_of(&p, false)).abs();
                if gap_m > JOIN_TOLERANCE_M || heading_jump_rad > JOIN_TOLERANCE_RAD {
                    return Err(RendezvousError::Discontinuous {
                        index: kept.len(),
                        gap_m,
                        heading_jump_rad,
                    });
                }
            }
            kept.push(p);
        }
        if kept.is_empty() {
            return Err(RendezvousError::EmptyPath);
        }
        let mut cumulative_m = Vec::with_capacity(kept.len() + 1);
        let mut acc = 0.0;
        cumulative_m.push(acc);
        for p in &kept {
            acc += p.length_m();
            cumulative_m.push(acc);
        }
        Ok(Self {
            primitives: kept,
            cumulative_m,
        })
    }

    /// The primitives, in flight order (none of zero length).
    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// Total length, metres.
    pub fn length_m(&self) -> f64 {
        self.cumulative_m.last().copied().unwrap_or(0.0)
    }

    /// Start pose.
    pub fn start_pose(&self) -> Pose2 {
        self.pose_at(0.0)
    }

    /// End pose.
    pub fn end_pose(&self) -> Pose2 {
        self.pose_at(self.length_m())
    }

    /// Index of the primitive holding arc length `s_m` (clamped to the path).
    fn index_at(&self, s_m: f64) -> usize {
        let n = self.primitives.len();
        // First i with cumulative[i + 1] > s, i.e. the piece [c_i, c_{i+1}) holding s.
        let i = self.cumulative_m[1..].partition_point(|&c| c <= s_m);
        i.min(n - 1)
    }

    /// The pose at arc length `s_m` from the start (clamped to `[0, length]`).
    pub fn pose_at(&self, s_m: f64) -> Pose2 {
        let s = s_m.clamp(0.0, self.length_m());
        let i = self.index_at(s);
        self.primitives[i].pose_at(s - self.cumulative_m[i])
    }

    /// The primitive under arc length `s_m` (clamped), e.g. to read the turning sense there.
    pub fn primitive_at(&self, s_m: f64) -> &Primitive {
        &self.primitives[self.index_at(s_m.clamp(0.0, self.length_m()))]
    }

    /// The pieces of the path between arc lengths `from_m` and `to_m` (clamped; empty when
    /// `to_m <= from_m`), cut exactly at both ends.
    pub fn slice(&self, from_m: f64, to_m: f64) -> Vec<Primitive> {
        let total = self.length_m();
        let a = from_m.clamp(0.0, total);
        let b = to_m.clamp(0.0, total);
        let mut out = Vec::new();
        if b <= a {
            return out;
        }
        for (i, p) in self.primitives.iter().enumerate() {
            let c0 = self.cumulative_m[i];
            let c1 = self.cumulative_m[i + 1];
            let lo = a.max(c0);
            let hi = b.min(c1);
            if hi - lo < MIN_PIECE_M {
                continue;
            }
            let piece = if lo <= c0 && hi >= c1 {
                *p
            } else {
                let (_, tail) = p.split_at(lo - c0);
                let (head, _) = tail.split_at(hi - lo);
                head
            };
            out.push(piece);
        }
        out
    }

    /// Sum over primitives of their exposure to `field`, metres.
    pub fn exposure_m(&self, field: &ThreatField) -> f64 {
        self.primitives.iter().map(|p| field.exposure_m(p)).sum()
    }

    /// Smallest arc radius of the path, metres (`f64::INFINITY` without arcs).
    pub fn min_arc_radius_m(&self) -> f64 {
        self.primitives
            .iter()
            .filter_map(|p| match p {
                Primitive::Arc(Arc { radius_m, .. }) => Some(*radius_m),
                Primitive::Segment(_) => None,
            })
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use sead_geom::{Point2, Segment};

    use super::*;

    fn s_bend() -> FlightPath {
        let a = Arc::from_pose(Pose2::new(0.0, 0.0, 0.0), 100.0, true, 50.0);
        let end = Primitive::Arc(a).pose_at(50.0);
        let seg = Segment::new(end.position, end.position + end.direction() * 200.0);
        let b = Arc::from_pose(Pose2::at(seg.end, end.heading_rad), 100.0, false, 50.0);
        FlightPath::new(vec![a.into(), seg.into(), b.into()]).unwrap()
    }

    #[test]
    fn length_adds_up_and_end_pose_matches_last_piece() {
        let p = s_bend();
        assert!((p.length_m() - 300.0).abs() < 1e-9);
        let last = p.primitives()[2];
        assert!(p.end_pose().position.distance(last.end_point()) < 1e-9);
        assert!(p.end_pose().heading_rad.abs() < 1e-12);
    }

    #[test]
    fn slice_lengths_add_up_and_join() {
        let p = s_bend();
        for (a, b) in [
            (0.0, 300.0),
            (10.0, 60.0),
            (49.0, 251.0),
            (120.0, 130.0),
            (260.0, 300.0),
        ] {
            let pieces = p.slice(a, b);
            let len: f64 = pieces.iter().map(Primitive::length_m).sum();
            assert!((len - (b - a)).abs() < 1e-9, "{a}..{b}: {len}");
            assert!(pieces[0].start_point().distance(p.pose_at(a).position) < 1e-9);
            let last = pieces.last().unwrap();
            assert!(last.end_point().distance(p.pose_at(b).position) < 1e-9);
            FlightPath::new(pieces).unwrap();
        }
        assert!(p.slice(100.0, 100.0).is_empty());
    }

    #[test]
    fn gap_is_rejected() {
        let a = Segment::new(Point2::new(0.0, 0.0), Point2::new(1.0, 0.0));
        let b = Segment::new(Point2::new(1.1, 0.0), Point2::new(2.0, 0.0));
        let err = FlightPath::new(vec![a.into(), b.into()]).unwrap_err();
        assert!(matches!(
            err,
            RendezvousError::Discontinuous { index: 1, .. }
        ));
    }

    #[test]
    fn heading_jump_is_rejected() {
        let a = Segment::new(Point2::new(0.0, 0.0), Point2::new(1.0, 0.0));
        let b = Segment::new(Point2::new(1.0, 0.0), Point2::new(1.0, 1.0));
        let err = FlightPath::new(vec![a.into(), b.into()]).unwrap_err();
        assert!(matches!(err, RendezvousError::Discontinuous { .. }));
    }

    #[test]
    fn empty_and_zero_length_paths_are_rejected() {
        assert_eq!(
            FlightPath::new(vec![]).unwrap_err(),
            RendezvousError::EmptyPath
        );
        let z = Segment::new(Point2::new(1.0, 1.0), Point2::new(1.0, 1.0));
        assert_eq!(
            FlightPath::new(vec![z.into()]).unwrap_err(),
            RendezvousError::EmptyPath
        );
    }
}
