//! The broad phase of the penalty fitness: every threat's bounding circle, and for large
//! fields a uniform grid over them, so that a point or segment test looks at the threats
//! near it only.
//!
//! Small fields (at most [`GRID_MIN_THREATS`] threats) scan the circles in field order,
//! which is cheapest there (a branch-free structure-of-arrays scan into a bit mask was
//! measured at 5 % more instructions per evaluation on the 20-threat field, and no faster). Larger fields bucket each circle's box into square cells of
//! about the median circle diameter: a point looks at its one cell; a segment is cut into
//! pieces no longer than a cell and looks at the (at most 3 x 3) cells each piece's box
//! covers, collects the threats whose circle meets the whole segment, and removes repeats
//! before the exact tests. Either way the answer is the exact count (a circle contains its
//! threat's region, so skipping a threat whose circle misses never changes a count), so
//! the order of the candidates cannot change a result.

use sead_geom::{BoundingCircle, Point2, Segment, Threat};

/// Fields with more threats than this get a grid.
pub(crate) const GRID_MIN_THREATS: usize = 48;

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
        let mut diameters: Vec<f64> = circles.iter().map(|c| 2.0 * c.radius_m).collect();
        diameters.sort_by(f64::total_cmp);
        let (w, h) = (hi.x - lo.x, hi.y - lo.y);
        let cell_m = diameters[diameters.len() / 2]
            .max(w.max(h) / MAX_CELLS_PER_SIDE as f64)
            .max(1e-3);
        let slack_m = 1e-9 * (lo.x.abs() + lo.y.abs() + hi.x.abs() + hi.y.abs() + cell_m);
        let nx = ((w / cell_m).floor() as usize + 1).min(MAX_CELLS_PER_SIDE + 1);
        let ny = ((h / cell_m).floor() as usize + 1).min(MAX_CELLS_PER_SIDE + 1);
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

    /// Clamped cell index of coordinate `v` along an axis starting at `origin`.
    ///
    /// Truncation instead of `floor` (a library call on baseline x86-64): the same for the
    /// positive values it is applied to; zero, negative values and NaN give cell 0.
    #[inline]
    fn index(&self, v: f64, origin: f64, n: usize) -> usize {
        let k = (v - origin) * self.inv_cell;
        if k > 0.0 { (k as usize).min(n - 1) } else { 0 }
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
        let grid = if circles.len() > GRID_MIN_THREATS {
            Grid::build(&circles)
        } else {
            None
        };
        Self { circles, grid }
    }

    /// Threats of `threats` (the slice this index was built from) containing `p`.
    #[inline]
    pub(crate) fn count_containing(&self, threats: &[Threat], p: Point2) -> usize {
        if !p.is_finite() {
            // Threat::contains is false for a non-finite point.
            return 0;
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

    /// The scan of every circle in field order (the cheapest for small fields: the
    /// circle test leaves most threats after a comparison or two).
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
        match &self.grid {
            Some(grid) => self
                .count_segment_grid(grid, threats, &seg)
                .unwrap_or_else(|| self.count_segment_scan(threats, &seg)),
            None => self.count_segment_scan(threats, &seg),
        }
    }

    /// The scan of every circle in field order, for a valid segment.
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
        for (count, seed) in [(20, 1), (47, 2), (300, 3), (2_000, 4)] {
            let field = field(count, seed);
            let index = CircleIndex::new(field.threats());
            assert_eq!(index.grid.is_some(), count > GRID_MIN_THREATS);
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
}
