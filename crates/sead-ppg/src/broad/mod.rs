//! The broad phase of the penalty fitness: every threat's bounding circle, and an index
//! over them so that a point or segment test looks at the threats near it only.
//!
//! Small fields (at most [`MASK_MAX_THREATS`] threats) get *band masks*: along each of
//! four axes (x, y, x + y, x - y) the circles' extents are cut into [`BANDS`] bands, and
//! for every band `k` two 64-bit masks say which circles' extents start at or before it
//! and which end at or after it. An interval `[v0, v1]` meets the extents of the circles
//! in `start[k(v1)] & end[k(v0)]`; a segment takes that along all four axes (the
//! octagon around it): eight loads and seven ANDs instead of a loop over every threat
//! (the band index `k` is monotone in the coordinate, so the bands of two overlapping
//! intervals overlap). A point takes its x and y bands' cover masks. Only the circles of
//! that mask run the circle test, in field order, and only those that pass it the exact
//! test.
//!
//! Larger fields bucket each circle's box into square cells of a few median circle
//! diameters (`grid.rs`): a point looks at its one cell; a segment walks the cells it
//! touches, line by line across its longer axis, and meets every circle listed there once
//! (at the first cell of the circle's box that the walk visits), with no candidate list.
//!
//! In a grid's field (and the plain scan) a circle that passes its test then meets the
//! threat's *inner disc*, a disc around the circle's centre inside the threat's region,
//! shrunk far beyond rounding: a point in it, or a segment reaching into it, is inside the
//! threat, so it counts without the exact test (on the scaling bench's 2 000-threat field
//! 30 of the 39 segment hits per evaluation). Only the rest run the exact test. Band-mask
//! fields skip the inner disc: there the extra distance test cost more than the exact
//! tests it saved (callgrind, one IPSO-PPG run on the `ppg` bench's 20-threat field: 63.5 M
//! instructions with it, 59.6 M without). Either way the answer is the exact count
//! (a circle contains its threat's region, and every box is grown by a rounding slack, so
//! skipping a threat whose circle misses never changes a count), so the order of the
//! candidates cannot change a result.

mod grid;
#[cfg(test)]
mod tests;

use sead_geom::{Arc, BoundingCircle, Point2, Primitive, Segment, Threat, ThreatSpec};

use grid::Grid;

/// Fields of at most this many threats get band masks (one bit per threat in a `u64`);
/// larger ones a grid.
pub(crate) const MASK_MAX_THREATS: usize = 64;

/// Bands per axis of the band masks.
const BANDS: usize = 128;

/// Relative shrink of the inner discs: far above the rounding of any shape's exact test,
/// so that a point or segment reaching into the shrunk disc is inside the threat for that
/// test too.
const INNER_SHRINK: f64 = 1e-6;

/// Bounding circles of a field's threats, inner discs, and band masks (small fields) or a
/// grid (large ones).
#[derive(Clone, Debug)]
pub(crate) struct CircleIndex {
    circles: Vec<BoundingCircle>,
    /// Squared radius of a disc around each circle's centre that lies inside the threat's
    /// open region, shrunk (0 when there is none): a point or segment that reaches into it
    /// is counted without the exact test (see [`inner_radius_m`]).
    inner_r2: Vec<f64>,
    /// Queries whose coordinates all lie within this many metres of the origin (maximum
    /// norm) may use the inner discs: for them the rounding of the distance test is far
    /// below the discs' shrink.
    inner_reach_m: f64,
    grid: Option<Grid>,
    masks: Option<Box<BandMasks>>,
}

/// The band masks of a small field (see the module docs): bit `i` stands for circle `i`.
///
/// Four axes: x, y and the diagonals `x + y` and `x - y`. A segment's candidates are the
/// circles whose extent overlaps the segment's along all four (its octagon); the
/// diagonals matter because the planners' paths run corner to corner, where a segment's
/// box is a large square but its extent across the diagonal is narrow.
#[derive(Clone, Debug)]
struct BandMasks {
    x: Bands,
    y: Bands,
    sum: Bands,
    diff: Bands,
}

/// One axis of the band masks.
#[derive(Clone, Debug)]
struct Bands {
    origin: f64,
    inv_band: f64,
    /// Circles whose (slack-grown) extent starts in band `k` or before.
    start: [u64; BANDS],
    /// Circles whose extent ends in band `k` or after.
    end: [u64; BANDS],
    /// `start[k] & end[k]`: the circles whose extent covers band `k`.
    cover: [u64; BANDS],
}

impl Bands {
    /// The bands over the extents `[lo, hi]` of `extents` (at most 64; finite, `lo <= hi`).
    fn build(extents: &[(f64, f64)]) -> Self {
        let lo = extents.iter().map(|e| e.0).fold(f64::INFINITY, f64::min);
        let hi = extents
            .iter()
            .map(|e| e.1)
            .fold(f64::NEG_INFINITY, f64::max);
        let mut bands = Self {
            origin: lo,
            inv_band: if hi > lo {
                BANDS as f64 / (hi - lo)
            } else {
                0.0
            },
            start: [0; BANDS],
            end: [0; BANDS],
            cover: [0; BANDS],
        };
        for (i, &(e0, e1)) in extents.iter().enumerate() {
            let bit = 1u64 << i;
            let (k0, k1) = (bands.band(e0), bands.band(e1));
            bands.start[k0..].iter_mut().for_each(|m| *m |= bit);
            bands.end[..=k1].iter_mut().for_each(|m| *m |= bit);
        }
        for k in 0..BANDS {
            bands.cover[k] = bands.start[k] & bands.end[k];
        }
        bands
    }

    #[inline(always)]
    fn band(&self, v: f64) -> usize {
        band(v, self.origin, self.inv_band)
    }

    /// Circles whose extent meets `[lo, hi]` (`lo <= hi`), and maybe a few more.
    #[inline(always)]
    fn overlapping(&self, lo: f64, hi: f64) -> u64 {
        self.start[self.band(hi)] & self.end[self.band(lo)]
    }
}

impl BandMasks {
    fn build(circles: &[BoundingCircle]) -> Option<Self> {
        let finite = circles
            .iter()
            .all(|c| c.center.is_finite() && c.radius_m.is_finite());
        if !finite || circles.is_empty() || circles.len() > MASK_MAX_THREATS {
            return None;
        }
        let (lo, hi) = circle_bounds(circles);
        // Doubled: the diagonal coordinates reach twice the magnitude.
        let slack_m = 2.0 * rounding_slack(lo, hi, 0.0);
        let extents = |center: fn(Point2) -> f64, half: f64| -> Vec<(f64, f64)> {
            circles
                .iter()
                .map(|c| {
                    let (m, h) = (center(c.center), half * c.radius_m + slack_m);
                    (m - h, m + h)
                })
                .collect()
        };
        // The extent of a disc of radius r along x + y is its centre's value +- sqrt(2) r
        // (the constant is rounded up, and the slack covers the product's rounding).
        Some(Self {
            x: Bands::build(&extents(|p| p.x, 1.0)),
            y: Bands::build(&extents(|p| p.y, 1.0)),
            sum: Bands::build(&extents(|p| p.x + p.y, core::f64::consts::SQRT_2)),
            diff: Bands::build(&extents(|p| p.x - p.y, core::f64::consts::SQRT_2)),
        })
    }

    /// Circles whose box meets the finite box `lo`-`hi`, and maybe a few more.
    #[inline(always)]
    fn in_box(&self, lo: Point2, hi: Point2) -> u64 {
        self.x.overlapping(lo.x, hi.x) & self.y.overlapping(lo.y, hi.y)
    }

    /// Circles whose box contains the finite point `p`, and maybe a few more.
    #[inline(always)]
    fn at_point(&self, p: Point2) -> u64 {
        self.x.cover[self.x.band(p.x)] & self.y.cover[self.y.band(p.y)]
    }

    /// Circles whose octagon (extents along the four axes) meets the finite segment
    /// `a`-`b`'s, and maybe a few more.
    #[inline(always)]
    fn along(&self, a: Point2, b: Point2) -> u64 {
        let ordered = |u: f64, v: f64| if u <= v { (u, v) } else { (v, u) };
        let (x0, x1) = ordered(a.x, b.x);
        let (y0, y1) = ordered(a.y, b.y);
        let (s0, s1) = ordered(a.x + a.y, b.x + b.y);
        let (d0, d1) = ordered(a.x - a.y, b.x - b.y);
        self.x.overlapping(x0, x1)
            & self.y.overlapping(y0, y1)
            & self.sum.overlapping(s0, s1)
            & self.diff.overlapping(d0, d1)
    }
}

/// Band of coordinate `v` on an axis starting at `origin`, clamped to `0..BANDS`.
///
/// Monotone in `v` (a rounded difference and product by a positive factor never reverse an
/// order, nor do the clamp and the rounding of [`clamped_index`]), which is all the masks
/// need.
#[inline(always)]
fn band(v: f64, origin: f64, inv_band: f64) -> usize {
    clamped_index((v - origin) * inv_band, (BANDS - 1) as f64)
}

/// `k` clamped to `[0, last]` (NaN gives 0) and rounded to the nearest integer, for a
/// whole `last` below 2^52: a monotone function of `k`.
///
/// Adding 2^52 rounds to an integer held in the low mantissa bits; that is a few
/// instructions where a saturating `as usize` conversion takes a dozen (and `floor` a
/// library call on baseline x86-64).
#[inline(always)]
fn clamped_index(k: f64, last: f64) -> usize {
    const TWO_52: f64 = 4_503_599_627_370_496.0;
    let k = if k > 0.0 { k } else { 0.0 };
    let k = if k < last { k } else { last };
    ((k + TWO_52).to_bits() & ((1u64 << 52) - 1)) as usize
}

/// The box of all circles, `(min, max)`; `circles` is not empty.
fn circle_bounds(circles: &[BoundingCircle]) -> (Point2, Point2) {
    let (mut lo, mut hi) = (circles[0].center, circles[0].center);
    for c in circles {
        lo = Point2::new(
            lo.x.min(c.center.x - c.radius_m),
            lo.y.min(c.center.y - c.radius_m),
        );
        hi = Point2::new(
            hi.x.max(c.center.x + c.radius_m),
            hi.y.max(c.center.y + c.radius_m),
        );
    }
    (lo, hi)
}

/// Slack added to every box, metres: far above the rounding of a coordinate difference
/// over the box `lo`-`hi` (and a cell of `cell_m`).
fn rounding_slack(lo: Point2, hi: Point2, cell_m: f64) -> f64 {
    1e-9 * (lo.x.abs() + lo.y.abs() + hi.x.abs() + hi.y.abs() + cell_m)
}

/// Radius of a disc around the bounding circle's centre inside `threat`'s open region,
/// metres, before the shrink: the disc itself (margin included) for circles, the
/// semi-minor axis plus the margin for ellipses, and for triangles and polygons (convex)
/// the centre's depth, minus its clearance (its distance to the nearest edge's line plus
/// the margin). Not positive when there is no such disc.
fn inner_radius_m(threat: &Threat, center: Point2) -> f64 {
    let margin_m = threat.margin_m();
    match threat.spec() {
        // The same sums as the threat's own radius and semi-axis.
        ThreatSpec::Circle { radius_m, .. } => radius_m + margin_m,
        ThreatSpec::Ellipse { semi_minor_m, .. } => semi_minor_m + margin_m,
        ThreatSpec::Triangle { .. } | ThreatSpec::Polygon { .. } => -threat.clearance_m(center),
    }
}

/// The closed segment `a`-`b` comes closer than `sqrt(r2)` to `c` (the division-free
/// distance test of [`BoundingCircle::meets_segment`], strict).
#[inline(always)]
fn segment_within(a: Point2, b: Point2, c: Point2, r2: f64) -> bool {
    let ab = b - a;
    let ac = c - a;
    let along = ac.dot(ab);
    if along <= 0.0 {
        return ac.length_squared() < r2;
    }
    let len2 = ab.length_squared();
    if along >= len2 {
        return (c - b).length_squared() < r2;
    }
    let cross = ab.cross(ac);
    cross * cross < r2 * len2
}

impl CircleIndex {
    /// The index of `threats` (field order).
    pub(crate) fn new(threats: &[Threat]) -> Self {
        let circles: Vec<BoundingCircle> = threats.iter().map(Threat::bounding_circle).collect();
        let (grid, masks) = if circles.len() > MASK_MAX_THREATS {
            (Grid::build(&circles), None)
        } else {
            (None, BandMasks::build(&circles).map(Box::new))
        };
        let extent_m = circles
            .iter()
            .map(|c| c.center.x.abs().max(c.center.y.abs()) + c.radius_m)
            .fold(0.0, f64::max);
        // The distance test's rounding is a few ulps of the coordinates, below 1e-13 of
        // them within `4 extent`; the discs shrink by 1e-10 of that at least.
        let inner_reach_m = if extent_m.is_finite() {
            4.0 * extent_m
        } else {
            0.0
        };
        let inner_r2 = threats
            .iter()
            .zip(&circles)
            .map(|(t, c)| {
                let r = inner_radius_m(t, c.center) * (1.0 - INNER_SHRINK) - 1e-10 * inner_reach_m;
                if r > 0.0 && r.is_finite() { r * r } else { 0.0 }
            })
            .collect();
        Self {
            circles,
            inner_r2,
            inner_reach_m,
            grid,
            masks,
        }
    }

    /// The inner discs apply to a query whose coordinates are all within reach (and
    /// finite).
    #[inline(always)]
    fn inner_applies(&self, a: Point2, b: Point2) -> bool {
        let m = a.x.abs().max(a.y.abs()).max(b.x.abs()).max(b.y.abs());
        m <= self.inner_reach_m
    }

    /// Threat `i` contains the finite point `p`: the bounding circle first, then the
    /// inner disc (when `inner`), then the exact test.
    #[inline(always)]
    fn point_hit(&self, threats: &[Threat], i: usize, p: Point2, inner: bool) -> bool {
        let c = &self.circles[i];
        if !c.contains(p) {
            return false;
        }
        if inner && (p - c.center).length_squared() < self.inner_r2[i] {
            return true;
        }
        threats[i].contains(p)
    }

    /// Threat `i` is entered by the valid segment `seg`, as [`CircleIndex::point_hit`].
    #[inline(always)]
    fn segment_hit(&self, threats: &[Threat], i: usize, seg: &Segment, inner: bool) -> bool {
        let c = &self.circles[i];
        if !c.meets_segment(seg) {
            return false;
        }
        if inner && segment_within(seg.start, seg.end, c.center, self.inner_r2[i]) {
            return true;
        }
        threats[i].segment_intersects(seg)
    }

    /// Threats of `threats` (the slice this index was built from) containing `p`.
    #[inline]
    pub(crate) fn count_containing(&self, threats: &[Threat], p: Point2) -> usize {
        if !p.is_finite() {
            // Threat::contains is false for a non-finite point.
            return 0;
        }
        if let Some(masks) = &self.masks {
            let mut n = 0;
            let mut bits = masks.at_point(p);
            while bits != 0 {
                let i = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                n += usize::from(self.point_hit(threats, i, p, false));
            }
            return n;
        }
        let inner = self.inner_applies(p, p);
        match &self.grid {
            Some(grid) => grid
                .at_point(p)
                .map(|i| usize::from(self.point_hit(threats, i, p, inner)))
                .sum(),
            None => (0..threats.len())
                .map(|i| usize::from(self.point_hit(threats, i, p, inner)))
                .sum(),
        }
    }

    /// Threats of `threats` that the segment `a`-`b` enters.
    #[inline]
    pub(crate) fn count_segment(&self, threats: &[Threat], a: Point2, b: Point2) -> usize {
        let seg = Segment::new(a, b);
        if !seg.is_valid() {
            // Threat::segment_intersects is false for an invalid segment.
            return 0;
        }
        if let Some(masks) = &self.masks {
            let mut n = 0;
            let mut bits = masks.along(a, b);
            while bits != 0 {
                let i = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                n += usize::from(self.segment_hit(threats, i, &seg, false));
            }
            return n;
        }
        self.count_segment_unmasked(threats, &seg, self.inner_applies(a, b))
    }

    /// [`CircleIndex::count_segment`] of a valid segment without band masks: the grid's
    /// walk, or the scan of every circle. Kept out of line, so that the masks' few
    /// instructions inline into the fitness.
    #[inline(never)]
    fn count_segment_unmasked(&self, threats: &[Threat], seg: &Segment, inner: bool) -> usize {
        match &self.grid {
            Some(grid) => grid.sum_along(seg.start, seg.end, |i| {
                usize::from(self.segment_hit(threats, i, seg, inner))
            }),
            None => (0..threats.len())
                .map(|i| usize::from(self.segment_hit(threats, i, seg, inner)))
                .sum(),
        }
    }

    /// Threats of `threats` that `prim` enters: [`sead_geom::ThreatField::count_intersecting`].
    pub(crate) fn count_primitive(&self, threats: &[Threat], prim: &Primitive) -> usize {
        match prim {
            Primitive::Segment(s) => self.count_segment(threats, s.start, s.end),
            Primitive::Arc(arc) => self.count_arc(threats, arc),
        }
    }

    /// Threats of `threats` that `arc` enters: the circles near its box, then the exact
    /// test (an arc lies in its box, and the region in its circle).
    fn count_arc(&self, threats: &[Threat], arc: &Arc) -> usize {
        if !arc.is_valid() {
            // Threat::arc_intersects is false for an invalid arc.
            return 0;
        }
        let bb = arc.aabb();
        if !(bb.min.is_finite() && bb.max.is_finite()) {
            return self.count_arc_scan(threats, arc);
        }
        let hit = |i: usize| usize::from(threats[i].arc_intersects(arc));
        if let Some(masks) = &self.masks {
            let mut n = 0;
            let mut bits = masks.in_box(bb.min, bb.max);
            while bits != 0 {
                let i = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                n += hit(i);
            }
            return n;
        }
        match &self.grid {
            Some(grid) => grid.sum_in_box(bb.min, bb.max, hit),
            None => self.count_arc_scan(threats, arc),
        }
    }

    /// Every threat's exact arc test.
    fn count_arc_scan(&self, threats: &[Threat], arc: &Arc) -> usize {
        threats.iter().filter(|t| t.arc_intersects(arc)).count()
    }

    /// Some threat of `threats` contains `p`: `count_containing(threats, p) > 0`,
    /// stopping at the first.
    pub(crate) fn any_containing(&self, threats: &[Threat], p: Point2) -> bool {
        match &self.masks {
            Some(masks) if p.is_finite() => {
                let mut bits = masks.at_point(p);
                while bits != 0 {
                    let i = bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    if self.point_hit(threats, i, p, false) {
                        return true;
                    }
                }
                false
            }
            _ => self.count_containing(threats, p) > 0,
        }
    }

    /// The segment `a`-`b` enters some threat of `threats`: `count_segment(threats, a, b)
    /// > 0`, stopping at the first.
    pub(crate) fn any_segment(&self, threats: &[Threat], a: Point2, b: Point2) -> bool {
        let seg = Segment::new(a, b);
        match &self.masks {
            Some(masks) if seg.is_valid() => {
                let mut bits = masks.along(a, b);
                while bits != 0 {
                    let i = bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    if self.segment_hit(threats, i, &seg, false) {
                        return true;
                    }
                }
                false
            }
            _ => self.count_segment(threats, a, b) > 0,
        }
    }
}
