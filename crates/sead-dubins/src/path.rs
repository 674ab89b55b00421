//! A single Dubins path: start pose, radius, word and three segment lengths.

use sead_geom::{Arc, Point2, Pose2, Primitive, Segment, Vec2};

use crate::solve::{Query, check_radius, total_m};
use crate::{DubinsError, SegmentKind, Word};

/// A Dubins path: the shortest-curvature-bounded path of one word (Paper Sec. 2.4, Eq. (1);
/// Sec. 3.1, Eq. (3)).
///
/// It is stored as its start pose, turn radius, word and three segment lengths in metres
/// (the lengths of the first turn, of the straight or middle turn, and of the last turn).
/// Headings returned by [`DubinsPath::pose_at`] are continuous along the path (the start
/// heading plus the signed turn flown so far), not normalised.
///
/// ```
/// use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};
/// use sead_dubins::{DubinsPath, Word};
/// use sead_geom::Pose2;
///
/// // Paper Table 2: r = 0.4 km, (0, 1) heading pi/2 to (0.5, 1.5) heading pi/4, in metres.
/// let start = Pose2::new(0.0, 1000.0, FRAC_PI_2);
/// let goal = Pose2::new(500.0, 1500.0, FRAC_PI_4);
/// let path = DubinsPath::shortest(start, goal, 400.0)?;
/// assert_eq!(path.word(), Word::RSL);
/// assert!((path.length_m() - 759.18).abs() < 0.01);
/// let end = path.end_pose();
/// assert!(end.position.distance(goal.position) < 1e-6);
/// # Ok::<(), sead_dubins::DubinsError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DubinsPath {
    start: Pose2,
    radius_m: f64,
    word: Word,
    lengths_m: [f64; 3],
}

/// A pose with its unit heading `(cos, sin)` computed once, for
/// [`DubinsPath::shortest_directed`] along a chain of poses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectedPose {
    pose: Pose2,
    dir: Vec2,
}

impl DirectedPose {
    /// `pose` and `pose.direction()`.
    #[inline]
    pub fn new(pose: Pose2) -> Self {
        Self {
            pose,
            dir: pose.direction(),
        }
    }

    /// The pose.
    #[inline]
    pub fn pose(&self) -> Pose2 {
        self.pose
    }
}

/// One piece of a path with the pose it starts from.
#[derive(Clone, Copy, Debug)]
struct Piece {
    kind: SegmentKind,
    start: Pose2,
    length_m: f64,
}

impl DubinsPath {
    fn from_parts(start: Pose2, radius_m: f64, word: Word, lengths_m: [f64; 3]) -> Self {
        Self {
            start,
            radius_m,
            word,
            lengths_m,
        }
    }

    /// The path of `word` from `start` to `goal` at turn radius `radius_m` (metres), or
    /// `Ok(None)` when that word has no path (an inner tangent needs the circles apart; a
    /// CCC word needs them close).
    ///
    /// # Errors
    /// [`DubinsError::BadRadius`] for a radius that is not positive and finite,
    /// [`DubinsError::NotFinite`] for a non-finite pose, [`DubinsError::OutOfRange`] when the
    /// distances overflow `f64` arithmetic.
    ///
    /// ```
    /// use core::f64::consts::FRAC_PI_2;
    /// use sead_dubins::{DubinsPath, Word};
    /// use sead_geom::Pose2;
    /// let start = Pose2::new(0.0, 0.0, 0.0);
    /// // The goal is 1 m ahead, turned left: RSL's two circles overlap, so it has no path.
    /// let goal = Pose2::new(1.0, 0.0, FRAC_PI_2);
    /// assert!(DubinsPath::with_word(start, goal, 10.0, Word::RSL)?.is_none());
    /// assert!(DubinsPath::with_word(start, goal, 10.0, Word::LSL)?.is_some());
    /// # Ok::<(), sead_dubins::DubinsError>(())
    /// ```
    pub fn with_word(
        start: Pose2,
        goal: Pose2,
        radius_m: f64,
        word: Word,
    ) -> Result<Option<Self>, DubinsError> {
        let q = Query::new(start, goal, radius_m)?;
        Ok(q.solve(word)
            .map(|p| Self::from_parts(start, radius_m, word, p.lengths_m(word, radius_m))))
    }

    /// The shortest of the six words (Paper Sec. 3.1, Eq. (3)); of equal lengths, the first
    /// in [`Word::ALL`] order.
    ///
    /// # Errors
    /// As [`DubinsPath::with_word`]. LSL and RSR always exist, so a valid query always has a
    /// shortest path.
    pub fn shortest(start: Pose2, goal: Pose2, radius_m: f64) -> Result<Self, DubinsError> {
        let q = Query::new(start, goal, radius_m)?;
        Self::shortest_of_query(&q, start, goal, radius_m)
    }

    /// [`DubinsPath::shortest`] between two [`DirectedPose`]s: the same path bit for bit,
    /// without recomputing the unit headings (a chain through many poses computes each
    /// pose's direction once).
    ///
    /// # Errors
    /// As [`DubinsPath::shortest`].
    ///
    /// ```
    /// use sead_dubins::{DirectedPose, DubinsPath};
    /// use sead_geom::Pose2;
    /// let (a, b) = (Pose2::new(0.0, 0.0, 0.3), Pose2::new(900.0, 200.0, -1.0));
    /// let directed = DubinsPath::shortest_directed(&DirectedPose::new(a), &DirectedPose::new(b), 150.0)?;
    /// assert_eq!(directed, DubinsPath::shortest(a, b, 150.0)?);
    /// # Ok::<(), sead_dubins::DubinsError>(())
    /// ```
    #[inline]
    pub fn shortest_directed(
        start: &DirectedPose,
        goal: &DirectedPose,
        radius_m: f64,
    ) -> Result<Self, DubinsError> {
        check_radius(radius_m)?;
        if !start.pose.is_finite() {
            return Err(DubinsError::NotFinite { what: "start" });
        }
        if !goal.pose.is_finite() {
            return Err(DubinsError::NotFinite { what: "goal" });
        }
        let q = Query::with_directions(start.pose, start.dir, goal.pose, goal.dir, radius_m)?;
        Self::shortest_of_query(&q, start.pose, goal.pose, radius_m)
    }

    /// The shortest path of a validated query (the winner's parameters reused when the
    /// search computed them).
    #[inline]
    fn shortest_of_query(
        q: &Query,
        start: Pose2,
        goal: Pose2,
        radius_m: f64,
    ) -> Result<Self, DubinsError> {
        let out_of_range = || DubinsError::OutOfRange {
            distance_m: start.position.distance(goal.position),
            radius_m,
        };
        let (word, _, known) = q.shortest_fast_params();
        let params = match known {
            Some(p) => p,
            None => q.solve(word).ok_or_else(out_of_range)?,
        };
        Ok(Self::from_parts(
            start,
            radius_m,
            word,
            params.lengths_m(word, radius_m),
        ))
    }

    /// The shortest path among `words` (the first of equal lengths in the slice's order), or
    /// `Ok(None)` when none of them has a path (or `words` is empty).
    ///
    /// # Errors
    /// As [`DubinsPath::with_word`].
    pub fn shortest_among(
        start: Pose2,
        goal: Pose2,
        radius_m: f64,
        words: &[Word],
    ) -> Result<Option<Self>, DubinsError> {
        let q = Query::new(start, goal, radius_m)?;
        Ok(q.shortest_among(words).map(|(word, p, _)| {
            Self::from_parts(start, radius_m, word, p.lengths_m(word, radius_m))
        }))
    }

    /// The paths of all six words, in [`Word::ALL`] order (`None` where a word has none).
    ///
    /// # Errors
    /// As [`DubinsPath::with_word`].
    pub fn all_words(
        start: Pose2,
        goal: Pose2,
        radius_m: f64,
    ) -> Result<[Option<Self>; 6], DubinsError> {
        let q = Query::new(start, goal, radius_m)?;
        Ok(Word::ALL.map(|word| {
            q.solve(word)
                .map(|p| Self::from_parts(start, radius_m, word, p.lengths_m(word, radius_m)))
        }))
    }

    /// Length of the shortest path in metres, without building it: the fast path for
    /// fitness evaluations. Equal to `shortest(..)?.length_m()` to rounding (1e-12
    /// relative); LSL and RSR are evaluated without inverse trigonometry, the other words
    /// only when a lower bound of their length beats the best so far, and the inner words'
    /// turns with the `libm` crate's `atan2` (built paths use the platform's, so the two
    /// lengths may differ in the last bits).
    ///
    /// # Errors
    /// As [`DubinsPath::with_word`].
    ///
    /// ```
    /// use sead_dubins::DubinsPath;
    /// use sead_geom::Pose2;
    /// let a = Pose2::new(0.0, 0.0, 0.0);
    /// let b = Pose2::new(100.0, 0.0, 0.0);
    /// assert_eq!(DubinsPath::shortest_length_m(a, b, 30.0)?, 100.0);
    /// # Ok::<(), sead_dubins::DubinsError>(())
    /// ```
    #[inline]
    pub fn shortest_length_m(start: Pose2, goal: Pose2, radius_m: f64) -> Result<f64, DubinsError> {
        Self::shortest_word_and_length(start, goal, radius_m).map(|(_, len)| len)
    }

    /// The word of the shortest path and its length in metres, without building the path
    /// (see [`DubinsPath::shortest_length_m`]).
    ///
    /// # Errors
    /// As [`DubinsPath::with_word`].
    #[inline]
    pub fn shortest_word_and_length(
        start: Pose2,
        goal: Pose2,
        radius_m: f64,
    ) -> Result<(Word, f64), DubinsError> {
        Ok(Query::new(start, goal, radius_m)?.shortest_fast())
    }

    /// A path from its parts, checked: finite start, valid radius, finite non-negative
    /// lengths (metres). The end pose is whatever these parts fly to.
    ///
    /// # Errors
    /// [`DubinsError::BadRadius`], [`DubinsError::NotFinite`] (`what = "start"`, or
    /// `"segment length"` for a negative or non-finite length).
    pub fn from_segments(
        start: Pose2,
        radius_m: f64,
        word: Word,
        lengths_m: [f64; 3],
    ) -> Result<Self, DubinsError> {
        check_radius(radius_m)?;
        if !start.is_finite() {
            return Err(DubinsError::NotFinite { what: "start" });
        }
        if lengths_m.iter().any(|l| !(l.is_finite() && *l >= 0.0)) {
            return Err(DubinsError::NotFinite {
                what: "segment length",
            });
        }
        Ok(Self::from_parts(start, radius_m, word, lengths_m))
    }

    /// Total length, metres: the sum of [`DubinsPath::segment_lengths_m`].
    #[inline]
    pub fn length_m(&self) -> f64 {
        total_m(self.lengths_m)
    }

    /// The start pose.
    #[inline]
    pub fn start(&self) -> Pose2 {
        self.start
    }

    /// The pose at the end of the path (the goal, to rounding; its heading equals the
    /// goal's modulo 2 pi).
    pub fn end_pose(&self) -> Pose2 {
        let [_, _, last] = self.pieces();
        advance(last.start, last.kind, last.length_m, self.radius_m)
    }

    /// Turn radius, metres.
    #[inline]
    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    /// The word.
    #[inline]
    pub fn word(&self) -> Word {
        self.word
    }

    /// Lengths of the three pieces in flight order, metres (each `>= 0`).
    #[inline]
    pub fn segment_lengths_m(&self) -> [f64; 3] {
        self.lengths_m
    }

    /// The three pieces with their start poses.
    fn pieces(&self) -> [Piece; 3] {
        let kinds = self.word.segments();
        let mut pose = self.start;
        let mut out = [Piece {
            kind: kinds[0],
            start: pose,
            length_m: 0.0,
        }; 3];
        for i in 0..3 {
            out[i] = Piece {
                kind: kinds[i],
                start: pose,
                length_m: self.lengths_m[i],
            };
            if i < 2 {
                pose = advance(pose, kinds[i], self.lengths_m[i], self.radius_m);
            }
        }
        out
    }

    /// Pose at arc length `s_m` from the start, metres, clamped to `[0, length]` (NaN is
    /// taken as 0). The heading is continuous along the path (not normalised).
    pub fn pose_at(&self, s_m: f64) -> Pose2 {
        let total = self.length_m();
        if s_m >= total {
            return self.end_pose();
        }
        let mut s = if s_m.is_nan() { 0.0 } else { s_m.max(0.0) };
        let pieces = self.pieces();
        for (i, piece) in pieces.iter().enumerate() {
            if s <= piece.length_m || i == 2 {
                return advance(
                    piece.start,
                    piece.kind,
                    s.min(piece.length_m),
                    self.radius_m,
                );
            }
            s -= piece.length_m;
        }
        // Unreachable: the loop returns at i == 2.
        self.start
    }

    /// Poses every `step_m` metres from the start, plus the end pose (so a path shorter than
    /// a step gives two samples, and a zero-length path one).
    ///
    /// # Errors
    /// [`DubinsError::BadStep`] when `step_m` is not positive and finite.
    pub fn sample(&self, step_m: f64) -> Result<Vec<Pose2>, DubinsError> {
        let mut out = Vec::new();
        self.sample_into(step_m, &mut out)?;
        Ok(out)
    }

    /// As [`DubinsPath::sample`], appending to `out` (no allocation when it has room).
    ///
    /// # Errors
    /// [`DubinsError::BadStep`] when `step_m` is not positive and finite.
    pub fn sample_into(&self, step_m: f64, out: &mut Vec<Pose2>) -> Result<(), DubinsError> {
        self.for_each_sample(step_m, |_, pose| out.push(pose))
    }

    /// Calls `f(s_m, pose)` at `s = 0, step, 2 step, ...` below the length and at the end.
    ///
    /// # Errors
    /// [`DubinsError::BadStep`] when `step_m` is not positive and finite.
    pub fn for_each_sample(
        &self,
        step_m: f64,
        mut f: impl FnMut(f64, Pose2),
    ) -> Result<(), DubinsError> {
        if !(step_m.is_finite() && step_m > 0.0) {
            return Err(DubinsError::BadStep { step_m });
        }
        let total = self.length_m();
        let r = self.radius_m;
        let mut offset = 0.0;
        let mut k: u64 = 0;
        for piece in self.pieces() {
            let end = offset + piece.length_m;
            let eval = Evaluator::new(piece, r);
            loop {
                #[allow(clippy::cast_precision_loss)]
                let s = k as f64 * step_m;
                if s >= end || s >= total {
                    break;
                }
                f(s, eval.at(s - offset));
                k += 1;
            }
            offset = end;
        }
        f(total, self.end_pose());
        Ok(())
    }

    /// The non-empty pieces as sead-geom primitives, in flight order, without allocating:
    /// a turn is an [`Arc`] (left = positive sweep), the straight a [`Segment`]. Pieces of
    /// zero length are skipped, so a zero-length path gives none and any path at most
    /// three. Each primitive starts where the previous one ends and the points along them
    /// are those of [`DubinsPath::pose_at`].
    ///
    /// ```
    /// use sead_dubins::DubinsPath;
    /// use sead_geom::{Pose2, Primitive};
    /// let path = DubinsPath::shortest(Pose2::new(0.0, 0.0, 0.0), Pose2::new(0.0, 100.0, 3.0), 30.0)?;
    /// let length_m: f64 = path.primitives_iter().map(|p| p.length_m()).sum();
    /// assert!((length_m - path.length_m()).abs() < 1e-9);
    /// assert!(path.primitives_iter().eq(path.primitives()));
    /// # Ok::<(), sead_dubins::DubinsError>(())
    /// ```
    #[inline]
    pub fn primitives_iter(&self) -> Primitives {
        Primitives {
            pieces: self.pieces(),
            next: 0,
            radius_m: self.radius_m,
        }
    }

    /// The primitives of [`DubinsPath::primitives_iter`], collected.
    pub fn primitives(&self) -> Vec<Primitive> {
        let mut out = Vec::with_capacity(3);
        self.push_primitives(&mut out);
        out
    }

    /// The primitives of [`DubinsPath::primitives_iter`], appended to `out`.
    pub fn push_primitives(&self, out: &mut Vec<Primitive>) {
        out.extend(self.primitives_iter());
    }
}

/// The non-empty pieces of a [`DubinsPath`] as primitives, in flight order: the iterator
/// of [`DubinsPath::primitives_iter`]. It holds the three pieces by value (no allocation,
/// no borrow of the path).
#[derive(Clone, Debug)]
pub struct Primitives {
    pieces: [Piece; 3],
    /// Index of the next piece to look at (3 when done).
    next: usize,
    radius_m: f64,
}

impl Iterator for Primitives {
    type Item = Primitive;

    #[inline]
    fn next(&mut self) -> Option<Primitive> {
        while let Some(piece) = self.pieces.get(self.next).copied() {
            self.next += 1;
            if piece.length_m > 0.0 {
                return Some(primitive(piece, self.radius_m));
            }
        }
        None
    }

    #[inline]
    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.pieces.get(self.next..).unwrap_or_default();
        let n = left.iter().filter(|p| p.length_m > 0.0).count();
        (n, Some(n))
    }
}

impl ExactSizeIterator for Primitives {}

impl core::iter::FusedIterator for Primitives {}

/// The primitive of one piece.
fn primitive(piece: Piece, r: f64) -> Primitive {
    match piece.kind {
        SegmentKind::Left => Primitive::Arc(Arc::from_pose(piece.start, r, true, piece.length_m)),
        SegmentKind::Right => Primitive::Arc(Arc::from_pose(piece.start, r, false, piece.length_m)),
        SegmentKind::Straight => Primitive::Segment(Segment::new(
            piece.start.position,
            piece.start.position + piece.start.direction() * piece.length_m,
        )),
    }
}

/// The pose after flying `len_m` of `kind` from `pose` at radius `r`.
#[inline]
fn advance(pose: Pose2, kind: SegmentKind, len_m: f64, r: f64) -> Pose2 {
    Evaluator::new(
        Piece {
            kind,
            start: pose,
            length_m: len_m,
        },
        r,
    )
    .at(len_m)
}

/// Evaluates poses along one piece with the per-piece trigonometry done once.
#[derive(Clone, Copy, Debug)]
struct Evaluator {
    start: Pose2,
    /// Unit direction (straight) or the turn sign (arcs).
    dir: Vec2,
    sign: f64,
    center: Point2,
    r: f64,
    start_angle_rad: f64,
}

impl Evaluator {
    #[inline]
    fn new(piece: Piece, r: f64) -> Self {
        let sign = piece.kind.turn_sign();
        let dir = piece.start.direction();
        if sign == 0.0 {
            return Self {
                start: piece.start,
                dir,
                sign,
                center: piece.start.position,
                r,
                start_angle_rad: 0.0,
            };
        }
        // As sead_geom::Arc::from_pose.
        let arc = Arc::from_pose(piece.start, r, sign > 0.0, piece.length_m);
        Self {
            start: piece.start,
            dir,
            sign,
            center: arc.center,
            r,
            start_angle_rad: arc.start_angle_rad,
        }
    }

    /// Pose at arc length `s_m` along the piece (not clamped).
    #[inline]
    fn at(&self, s_m: f64) -> Pose2 {
        if self.sign == 0.0 {
            return Pose2::at(self.start.position + self.dir * s_m, self.start.heading_rad);
        }
        let turn = self.sign * s_m / self.r;
        let p = self.center + Vec2::from_angle(self.start_angle_rad + turn) * self.r;
        Pose2::at(p, self.start.heading_rad + turn)
    }
}

#[cfg(test)]
mod tests {
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    use super::*;

    #[test]
    fn straight_ahead_is_a_segment() {
        let a = Pose2::new(0.0, 0.0, 0.3);
        let b = Pose2::at(a.position + a.direction() * 50.0, 0.3);
        let p = DubinsPath::shortest(a, b, 10.0).unwrap();
        assert!((p.length_m() - 50.0).abs() < 1e-9);
        assert_eq!(p.primitives().len(), 1);
    }

    /// `primitives()` before it became a wrapper over `primitives_iter`, verbatim.
    fn primitives_before_the_iterator(path: &DubinsPath) -> Vec<Primitive> {
        let mut out = Vec::with_capacity(3);
        for piece in path.pieces() {
            if piece.length_m > 0.0 {
                out.push(primitive(piece, path.radius_m));
            }
        }
        out
    }

    #[test]
    fn primitives_iter_equals_the_collected_primitives_bit_for_bit() {
        let start = Pose2::new(0.0, 0.0, 0.0);
        let goals = [
            start,                                // zero length
            Pose2::new(50.0, 0.0, 0.0),           // straight only
            Pose2::new(40.0, 140.0, FRAC_PI_2),   // at r = 40: quarter turn, then straight
            Pose2::new(500.0, 1500.0, FRAC_PI_4), // three pieces
            Pose2::new(-30.0, 5.0, PI),           // CCC or CSC
            Pose2::new(0.0, 0.0, PI),             // turn on the spot
        ];
        let mut seen = [0usize; 4];
        for goal in goals {
            for radius_m in [7.0, 40.0, 400.0] {
                for path in DubinsPath::all_words(start, goal, radius_m)
                    .unwrap()
                    .into_iter()
                    .flatten()
                {
                    let old = primitives_before_the_iterator(&path);
                    seen[old.len()] += 1;
                    let iter = path.primitives_iter();
                    assert_eq!(iter.len(), old.len());
                    assert_eq!(iter.collect::<Vec<_>>(), old);
                    assert_eq!(path.primitives(), old);
                }
            }
        }
        // The cases cover paths of zero, one, two (where a word degenerates) and three pieces.
        assert!(seen.iter().all(|&n| n > 0), "{seen:?}");
    }

    #[test]
    fn pose_at_clamps_and_handles_nan() {
        let a = Pose2::new(0.0, 0.0, FRAC_PI_2);
        let b = Pose2::new(500.0, 500.0, FRAC_PI_4);
        let p = DubinsPath::shortest(a, b, 400.0).unwrap();
        assert_eq!(p.pose_at(-5.0), p.pose_at(0.0));
        assert_eq!(p.pose_at(f64::NAN), p.pose_at(0.0));
        assert_eq!(p.pose_at(1e9), p.end_pose());
        assert!(p.pose_at(0.0).position.distance(a.position) < 1e-12);
    }

    #[test]
    fn sample_ends_at_end_pose() {
        let a = Pose2::new(0.0, 0.0, 0.0);
        let b = Pose2::new(-30.0, 5.0, PI);
        let p = DubinsPath::shortest(a, b, 7.0).unwrap();
        let s = p.sample(1.0).unwrap();
        assert_eq!(s.last().copied(), Some(p.end_pose()));
        assert_eq!(s.len(), p.length_m().ceil() as usize + 1);
        assert!(matches!(p.sample(0.0), Err(DubinsError::BadStep { .. })));
    }
}
