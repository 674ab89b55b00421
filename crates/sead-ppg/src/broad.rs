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
//! Larger fields bucket each circle's box into square cells of about the median circle
//! diameter: a point looks at its one cell; a segment is cut into pieces no longer than a
//! cell and looks at the (at most 3 x 3) cells each piece's box covers, collects the
//! threats whose circle meets the whole segment, and removes repeats before the exact
//! tests. Either way the answer is the exact count (a circle contains its threat's region,
//! and every box is grown by a rounding slack, so skipping a threat whose circle misses
//! never changes a count), so the order of the candidates cannot change a result.

use sead_geom::{BoundingCircle, Point2, Segment, Threat};

/// Fields of at most this many threats get band masks (one bit per threat in a `u64`);
/// larger ones a grid.
pub(crate) const MASK_MAX_THREATS: usize = 64;

/// Bands per axis of the band masks.
const BANDS: usize = 128;

/// At most this many grid cells per side.
const MAX_CELLS_PER_SIDE: usize = 256;

/// Candidates one segment query collects on the stack; a query with more falls back to the
/// plain scan (same count).
const CANDIDATE_CAPACITY: usize = 2048;

/// Bounding circles of a field's threats, with a grid for large fields.
#[derive(Clone, Debug)]
pub(crate) struct CircleIndex {
    circles: Vec<BoundingCircle>,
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

/// Square cells over the circles' boxes, each listing the circles whose box meets it
/// (grown by a rounding slack), in compressed rows.
#[derive(Clone, Debug)]
struct Grid {
    origin: Point2,
    inv_cell: f64,
    nx: usize,
    ny: usize,
    /// Slack added to every box, metres: covers the rounding of cell indices.
    slack_m: f64,
    /// `items[starts[c]..starts[c + 1]]` are the circles of cell `c = iy * nx + ix`.
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl Grid {
    fn build(circles: &[BoundingCircle]) -> Option<Self> {
        let finite = circles
            .iter()
            .all(|c| c.center.is_finite() && c.radius_m.is_finite());
        if !finite || circles.is_empty() || circles.len() > u32::MAX as usize {
            return None;
        }
        let (lo, hi) = circle_bounds(circles);
        let mut diameters: Vec<f64> = circles.iter().map(|c| 2.0 * c.radius_m).collect();
        diameters.sort_by(f64::total_cmp);
        let (w, h) = (hi.x - lo.x, hi.y - lo.y);
        let cell_m = diameters[diameters.len() / 2]
            .max(w.max(h) / MAX_CELLS_PER_SIDE as f64)
            .max(1e-3);
        let slack_m = rounding_slack(lo, hi, cell_m);
        // Indices round to the nearest cell, so the far edge may need one more.
        let nx = ((w / cell_m).floor() as usize + 2).min(MAX_CELLS_PER_SIDE + 2);
        let ny = ((h / cell_m).floor() as usize + 2).min(MAX_CELLS_PER_SIDE + 2);
        let mut grid = Self {
            origin: lo,
            inv_cell: 1.0 / cell_m,
            nx,
            ny,
            slack_m,
            starts: vec![0; nx * ny + 1],
            items: Vec::new(),
        };
        // Two passes: count per cell, then fill.
        let mut counts = vec![0u32; nx * ny];
        for c in circles {
            let (x0, x1, y0, y1) = grid.cell_range(c.center, c.radius_m, c.radius_m);
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    counts[iy * nx + ix] += 1;
                }
            }
        }
        let mut total = 0u32;
        for (cell, n) in counts.iter().enumerate() {
            grid.starts[cell] = total;
            total += n;
        }
        grid.starts[nx * ny] = total;
        grid.items = vec![0; total as usize];
        let mut fill = grid.starts.clone();
        for (i, c) in circles.iter().enumerate() {
            let (x0, x1, y0, y1) = grid.cell_range(c.center, c.radius_m, c.radius_m);
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    let slot = &mut fill[iy * nx + ix];
                    grid.items[*slot as usize] = i as u32;
                    *slot += 1;
                }
            }
        }
        Some(grid)
    }

    /// Clamped cell index of coordinate `v` along an axis starting at `origin`: cell `k`
    /// holds the coordinates that [`clamped_index`] rounds to `k`. Only its monotony
    /// matters (the cells of a box are those between the cells of its corners).
    #[inline]
    fn index(&self, v: f64, origin: f64, n: usize) -> usize {
        clamped_index((v - origin) * self.inv_cell, (n - 1) as f64)
    }

    /// Cells `(x0, x1, y0, y1)` (inclusive) that the box of half extents `hx`, `hy` around
    /// `center`, grown by the slack, meets.
    #[inline]
    fn cell_range(&self, center: Point2, hx: f64, hy: f64) -> (usize, usize, usize, usize) {
        let (sx, sy) = (hx + self.slack_m, hy + self.slack_m);
        (
            self.index(center.x - sx, self.origin.x, self.nx),
            self.index(center.x + sx, self.origin.x, self.nx),
            self.index(center.y - sy, self.origin.y, self.ny),
            self.index(center.y + sy, self.origin.y, self.ny),
        )
    }

    #[inline]
    fn cell(&self, ix: usize, iy: usize) -> &[u32] {
        let c = iy * self.nx + ix;
        &self.items[self.starts[c] as usize..self.starts[c + 1] as usize]
    }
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
        Self {
            circles,
            grid,
            masks,
        }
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
                if self.circles[i].contains(p) {
                    n += usize::from(threats[i].contains(p));
                }
            }
            return n;
        }
        let Some(grid) = &self.grid else {
            return self.count_containing_scan(threats, p);
        };
        let ix = grid.index(p.x, grid.origin.x, grid.nx);
        let iy = grid.index(p.y, grid.origin.y, grid.ny);
        let mut n = 0;
        for &i in grid.cell(ix, iy) {
            let i = i as usize;
            if self.circles[i].contains(p) {
                n += usize::from(threats[i].contains(p));
            }
        }
        n
    }

    /// The scan of every circle in field order: fields without masks or grid (an empty
    /// field, or circles with non-finite numbers).
    fn count_containing_scan(&self, threats: &[Threat], p: Point2) -> usize {
        let mut n = 0;
        for (threat, circle) in threats.iter().zip(&self.circles) {
            if circle.contains(p) {
                n += usize::from(threat.contains(p));
            }
        }
        n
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
                if self.circles[i].meets_segment(&seg) {
                    n += usize::from(threats[i].segment_intersects(&seg));
                }
            }
            return n;
        }
        match &self.grid {
            Some(grid) => self
                .count_segment_grid(grid, threats, &seg)
                .unwrap_or_else(|| self.count_segment_scan(threats, &seg)),
            None => self.count_segment_scan(threats, &seg),
        }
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
                    if self.circles[i].contains(p) && threats[i].contains(p) {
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
                    if self.circles[i].meets_segment(&seg) && threats[i].segment_intersects(&seg) {
                        return true;
                    }
                }
                false
            }
            _ => self.count_segment(threats, a, b) > 0,
        }
    }

    /// The scan of every circle in field order, for a valid segment: fields without masks
    /// or grid, and grid queries whose candidates overflow.
    fn count_segment_scan(&self, threats: &[Threat], seg: &Segment) -> usize {
        let mut n = 0;
        for (threat, circle) in threats.iter().zip(&self.circles) {
            if circle.meets_segment(seg) {
                n += usize::from(threat.segment_intersects(seg));
            }
        }
        n
    }

    /// The grid query; `None` when the candidates overflow the stack buffer.
    fn count_segment_grid(&self, grid: &Grid, threats: &[Threat], seg: &Segment) -> Option<usize> {
        let mut found = [0u32; CANDIDATE_CAPACITY];
        let mut len = 0usize;
        let (a, b) = (seg.start, seg.end);
        let pieces = (a.distance(b) * grid.inv_cell).ceil().clamp(1.0, 4096.0) as usize;
        let mut from = a;
        // An empty range: no cell is skipped for the first piece.
        let (mut px0, mut px1, mut py0, mut py1) = (1usize, 0usize, 1usize, 0usize);
        for k in 1..=pieces {
            let to = if k == pieces {
                b
            } else {
                a.lerp(b, k as f64 / pieces as f64)
            };
            let center = Point2::new(0.5 * (from.x + to.x), 0.5 * (from.y + to.y));
            let (hx, hy) = (0.5 * (to.x - from.x).abs(), 0.5 * (to.y - from.y).abs());
            let (x0, x1, y0, y1) = grid.cell_range(center, hx, hy);
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    // The previous piece's cells were scanned already (a repeat would
                    // only be removed below).
                    if (px0..=px1).contains(&ix) && (py0..=py1).contains(&iy) {
                        continue;
                    }
                    for &i in grid.cell(ix, iy) {
                        if self.circles[i as usize].meets_segment(seg) {
                            if len == CANDIDATE_CAPACITY {
                                return None;
                            }
                            found[len] = i;
                            len += 1;
                        }
                    }
                }
            }
            (px0, px1, py0, py1) = (x0, x1, y0, y1);
            from = to;
        }
        let found = &mut found[..len];
        found.sort_unstable();
        let mut n = 0;
        let mut last = None;
        for &i in found.iter() {
            if last != Some(i) {
                n += usize::from(threats[i as usize].segment_intersects(seg));
                last = Some(i);
            }
        }
        Some(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;
    use sead_geom::{Primitive, ThreatField, ThreatSpec};

    /// `count` random threats of the four shapes in a 20 km square, margin 30 m.
    fn field(count: usize, seed: u64) -> ThreatField {
        let mut rng = sead_swarm::rng_from_seed(seed);
        let scale = (20.0 / count as f64).sqrt();
        let specs: Vec<ThreatSpec> = (0..count)
            .map(|k| {
                let c = [
                    rng.random_range(0.0..20_000.0),
                    rng.random_range(0.0..20_000.0),
                ];
                let size = scale * rng.random_range(800.0..2_000.0);
                let az = rng.random_range(0.0..std::f64::consts::TAU);
                match k % 4 {
                    0 => ThreatSpec::Circle {
                        center_m: c,
                        radius_m: size,
                    },
                    1 => ThreatSpec::Triangle {
                        center_m: c,
                        side_m: 1.7 * size,
                        azimuth_rad: az,
                    },
                    2 => ThreatSpec::Ellipse {
                        center_m: c,
                        semi_minor_m: 0.6 * size,
                        axis_ratio: 1.8,
                        azimuth_rad: az,
                    },
                    _ => ThreatSpec::Polygon {
                        vertices_m: (0..5)
                            .map(|i| {
                                let a = az + i as f64 * std::f64::consts::TAU / 5.0;
                                [c[0] + size * a.cos(), c[1] + size * a.sin()]
                            })
                            .collect(),
                    },
                }
            })
            .collect();
        ThreatField::from_specs(&specs, 30.0).unwrap()
    }

    #[test]
    fn counts_equal_the_fields_counts_with_and_without_grid() {
        for (count, seed) in [
            (1, 5),
            (20, 1),
            (47, 2),
            (64, 6),
            (65, 7),
            (300, 3),
            (2_000, 4),
        ] {
            let field = field(count, seed);
            let index = CircleIndex::new(field.threats());
            assert_eq!(index.grid.is_some(), count > MASK_MAX_THREATS);
            assert_eq!(index.masks.is_some(), count <= MASK_MAX_THREATS);
            let mut rng = sead_swarm::rng_from_seed(seed + 100);
            let mut point = || {
                Point2::new(
                    rng.random_range(-2_000.0..22_000.0),
                    rng.random_range(-2_000.0..22_000.0),
                )
            };
            for k in 0..3_000 {
                let a = point();
                // Long, short and zero-length segments.
                let b = match k % 3 {
                    0 => point(),
                    1 => a.lerp(point(), 0.05),
                    _ => a,
                };
                assert_eq!(
                    index.count_containing(field.threats(), a),
                    field.count_containing(a),
                    "{count} threats, point {a:?}"
                );
                assert_eq!(
                    index.count_segment(field.threats(), a, b),
                    field.count_intersecting(&Primitive::Segment(Segment::new(a, b))),
                    "{count} threats, segment {a:?} {b:?}"
                );
            }
            let nan = Point2::new(f64::NAN, 1.0);
            assert_eq!(index.count_containing(field.threats(), nan), 0);
            assert_eq!(index.count_segment(field.threats(), nan, Point2::ORIGIN), 0);
        }
    }

    /// Brute force: every threat's exact test.
    fn brute(threats: &[Threat], a: Point2, b: Point2) -> (usize, usize) {
        let seg = Segment::new(a, b);
        (
            threats.iter().filter(|t| t.contains(a)).count(),
            threats
                .iter()
                .filter(|t| t.segment_intersects(&seg))
                .count(),
        )
    }

    /// A field of whole-metre circles and polygons (margin 0), so that boundary points,
    /// tangents and edges are exact.
    fn exact_field(seeds: &[(i32, i32, u16, u8)]) -> ThreatField {
        let specs: Vec<ThreatSpec> = seeds
            .iter()
            .map(|&(x, y, size, kind)| {
                let (x, y, r) = (f64::from(x), f64::from(y), f64::from(size) + 1.0);
                if kind % 2 == 0 {
                    ThreatSpec::Circle {
                        center_m: [x, y],
                        radius_m: r,
                    }
                } else {
                    ThreatSpec::Polygon {
                        vertices_m: vec![[x - r, y], [x, y - r], [x + r, y], [x, y + r]],
                    }
                }
            })
            .collect();
        ThreatField::from_specs(&specs, 0.0).unwrap()
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

        /// The band masks and the grid give the brute-force counts, also for points on a
        /// boundary and segments that touch one (tangents, vertices, edges).
        #[test]
        fn index_counts_equal_brute_force_at_boundaries(
            seeds in proptest::collection::vec(
                (-20_000i32..20_000, -20_000i32..20_000, 10u16..3_000, 0u8..2),
                1..130,
            ),
            picks in proptest::collection::vec((0usize..1_000, 0u8..8, -5_000i32..5_000), 64),
        ) {
            let field = exact_field(&seeds);
            let threats = field.threats();
            let index = CircleIndex::new(threats);
            for &(pick, how, off) in &picks {
                let (x, y, size, _) = seeds[pick % seeds.len()];
                let (x, y, r) = (f64::from(x), f64::from(y), f64::from(size) + 1.0);
                let off = f64::from(off);
                let (a, b) = match how {
                    // The rightmost boundary point (a vertex for the squares), as a point
                    // and as the end of a segment from outside.
                    0 => (Point2::new(x + r, y), Point2::new(x + r + 1.0 + off.abs(), y + off)),
                    // The vertical tangent at the right (through a square's vertex).
                    1 => (Point2::new(x + r, y - r - off.abs()), Point2::new(x + r, y + r + 1.0)),
                    // Along a square's edge, and a chord of a circle.
                    2 => (Point2::new(x - r, y), Point2::new(x, y - r)),
                    // Through the centre, long.
                    3 => (Point2::new(x - 3.0 * r - off, y + off), Point2::new(x + 3.0 * r, y - off)),
                    // A zero-length segment on the top boundary point.
                    4 => (Point2::new(x, y + r), Point2::new(x, y + r)),
                    // Just inside the rightmost point, and a segment ending there.
                    5 => (Point2::new(x + r * (1.0 - 1e-9), y), Point2::new(x + 2.0 * r, y + off)),
                    // A segment whose closest approach is just inside the top point.
                    6 => (
                        Point2::new(x - r - off.abs(), y + r * (1.0 - 1e-9)),
                        Point2::new(x + r + 1.0, y + r * (1.0 - 1e-9)),
                    ),
                    // A long diagonal.
                    _ => (Point2::new(x + off, y - off), Point2::new(x - 4.0 * off, y + 4.0 * off)),
                };
                let (points, segments) = brute(threats, a, b);
                proptest::prop_assert_eq!(index.count_containing(threats, a), points);
                proptest::prop_assert_eq!(index.count_segment(threats, a, b), segments);
                proptest::prop_assert_eq!(index.any_containing(threats, a), points > 0);
                proptest::prop_assert_eq!(index.any_segment(threats, a, b), segments > 0);
            }
        }
    }
}
