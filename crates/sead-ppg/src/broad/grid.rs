//! The grid of large fields: square cells listing the circles whose (slack-grown) box meets
//! them, and the walks of a segment's and a box's cells that report each circle once.

use sead_geom::{BoundingCircle, Point2};

use super::{circle_bounds, clamped_index, rounding_slack};

/// At most this many grid cells per side.
const MAX_CELLS_PER_SIDE: usize = 256;

/// Cell side over the median circle diameter. A segment's walk costs per line and per
/// cell (the span, the cell's range) more than per listed circle (a branch-free box and
/// rectangle check), so cells larger than the circles pay: on the 2 000-threat field of
/// the scaling bench (median diameter about 400 m, paths of 20 to 50 km) the fitness took
/// 5.7 ms at 1.5 diameters, 3.8-4.0 at 2, 3.0 at 3, 2.8-3.7 at 4, 2.6-3.4 at 6, 3.4 at 8
/// and 3.7 at 12 (loaded runs, load 8 on 2 cores); at 200 threats 6 is also the best.
const CELL_OVER_DIAMETER: f64 = 6.0;

/// Square cells over the circles' boxes, each listing the circles whose box meets it
/// (grown by a rounding slack), in compressed rows.
#[derive(Clone, Debug)]
pub(super) struct Grid {
    /// Lower-left corner, metres, as `[x, y]`.
    origin: [f64; 2],
    cell_m: f64,
    inv_cell: f64,
    /// Cells along x and y.
    n: [usize; 2],
    /// Slack added to every box, metres: covers the rounding of cell indices.
    slack_m: f64,
    /// `items[starts[c]..starts[c + 1]]` are the circles of cell `c = iy * nx + ix`.
    starts: Vec<u32>,
    items: Vec<Item>,
}

/// A circle as a cell lists it: a copy of what a walk tests, so that a cell's circles
/// are read in one sweep of memory.
#[derive(Clone, Copy, Debug)]
struct Item {
    /// Centre, metres.
    x: f64,
    y: f64,
    /// Bounding radius, metres.
    r: f64,
    /// The circle's cells, `[x0, x1, y0, y1]` (inclusive): where a walk tells whether it
    /// has met the circle before without any per-query memory.
    rect: [u16; 4],
    /// Index of the circle.
    id: u32,
}

/// A cell range `lo..=hi` along one axis (empty when `lo > hi`).
#[derive(Clone, Copy, Debug)]
struct Span {
    lo: usize,
    hi: usize,
}

impl Span {
    const EMPTY: Self = Self { lo: 1, hi: 0 };

    #[inline(always)]
    fn meets(self, lo: usize, hi: usize) -> bool {
        self.lo.max(lo) <= self.hi.min(hi)
    }
}

/// The segment as the walk needs it: `u` is the axis of its larger extent (the walk steps
/// along it line by line), `v` the other; every line's cells along `v` are a span.
struct Walk {
    u: usize,
    /// Start point, `[x, y]`.
    a: [f64; 2],
    /// `d[v] / d[u]`, at most 1 in magnitude (0 for a point): the span of a line is
    /// computed with an error of a few ulps of the coordinates.
    slope: f64,
    /// The segment's extent along `u` and `v`, `(min, max)`.
    range_u: (f64, f64),
    range_v: (f64, f64),
    slack_m: f64,
    /// Unit direction `(b - a) / |b - a|` (`(1, 0)` for a point) and the length, metres.
    dir: [f64; 2],
    len_m: f64,
}

impl Walk {
    /// The circle of `it` meets the rectangle around the segment out to its radius
    /// (grown by the slack): along the segment within `[-r, len + r]`, across it within
    /// `r`. That contains the disc's every meeting with the segment, and costs a few
    /// operations and no branch. The rounding of the unit direction and of the products,
    /// a few ulps of the coordinates, is far below the slack.
    #[inline(always)]
    fn near(&self, it: &Item) -> bool {
        let (cx, cy) = (it.x - self.a[0], it.y - self.a[1]);
        let r = it.r + self.slack_m;
        let along = cx * self.dir[0] + cy * self.dir[1];
        let across = cx * self.dir[1] - cy * self.dir[0];
        (across.abs() <= r) & (along >= -r) & (along <= self.len_m + r)
    }
}

impl Grid {
    /// The grid of `circles` (finite, not empty, fewer than 2^32); `None` otherwise.
    pub(super) fn build(circles: &[BoundingCircle]) -> Option<Self> {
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
        let cell_m = (CELL_OVER_DIAMETER * diameters[diameters.len() / 2])
            .max(w.max(h) / MAX_CELLS_PER_SIDE as f64)
            .max(1e-3);
        let slack_m = rounding_slack(lo, hi, cell_m);
        // Indices round to the nearest cell, so the far edge may need one more.
        let nx = ((w / cell_m).floor() as usize + 2).min(MAX_CELLS_PER_SIDE + 2);
        let ny = ((h / cell_m).floor() as usize + 2).min(MAX_CELLS_PER_SIDE + 2);
        let mut grid = Self {
            origin: [lo.x, lo.y],
            cell_m,
            inv_cell: 1.0 / cell_m,
            n: [nx, ny],
            slack_m,
            starts: vec![0; nx * ny + 1],
            items: Vec::new(),
        };
        // Every circle's cells, `[x0, x1, y0, y1]` (inclusive).
        let mut rects = Vec::with_capacity(circles.len());
        for c in circles {
            let s = c.radius_m + slack_m;
            let (p, q) = (
                [c.center.x - s, c.center.y - s],
                [c.center.x + s, c.center.y + s],
            );
            // Fewer than 2^16 cells per side.
            rects.push([
                grid.index(p[0], 0) as u16,
                grid.index(q[0], 0) as u16,
                grid.index(p[1], 1) as u16,
                grid.index(q[1], 1) as u16,
            ]);
        }
        // Two passes: count per cell, then fill.
        let mut counts = vec![0u32; nx * ny];
        for r in &rects {
            for iy in r[2]..=r[3] {
                for ix in r[0]..=r[1] {
                    counts[usize::from(iy) * nx + usize::from(ix)] += 1;
                }
            }
        }
        let mut total = 0u32;
        for (cell, n) in counts.iter().enumerate() {
            grid.starts[cell] = total;
            total += n;
        }
        grid.starts[nx * ny] = total;
        let blank = Item {
            x: 0.0,
            y: 0.0,
            r: 0.0,
            rect: [0; 4],
            id: 0,
        };
        grid.items = vec![blank; total as usize];
        let mut fill = grid.starts.clone();
        for (i, (r, c)) in rects.iter().zip(circles).enumerate() {
            for iy in r[2]..=r[3] {
                for ix in r[0]..=r[1] {
                    let slot = &mut fill[usize::from(iy) * nx + usize::from(ix)];
                    grid.items[*slot as usize] = Item {
                        x: c.center.x,
                        y: c.center.y,
                        r: c.radius_m,
                        rect: *r,
                        id: i as u32,
                    };
                    *slot += 1;
                }
            }
        }
        Some(grid)
    }

    /// Clamped cell index of coordinate `v` along `axis` (0: x, 1: y): cell `k` holds the
    /// coordinates that [`clamped_index`] rounds to `k`. Only its monotony matters (the
    /// cells of a box are those between the cells of its corners).
    #[inline(always)]
    fn index(&self, v: f64, axis: usize) -> usize {
        clamped_index(
            (v - self.origin[axis]) * self.inv_cell,
            (self.n[axis] - 1) as f64,
        )
    }

    /// The circles of cell `(ix, iy)`.
    #[inline(always)]
    fn cell(&self, ix: usize, iy: usize) -> &[Item] {
        let c = iy * self.n[0] + ix;
        &self.items[self.starts[c] as usize..self.starts[c + 1] as usize]
    }

    /// The circles listed in the cell of the finite point `p`.
    #[inline]
    pub(super) fn at_point(&self, p: Point2) -> impl Iterator<Item = usize> + '_ {
        self.cell(self.index(p.x, 0), self.index(p.y, 1))
            .iter()
            .map(|it| it.id as usize)
    }

    /// Calls `f(i)` once for every circle listed in a cell that the finite segment `a`-`b`
    /// touches, i.e. for every circle whose box the segment meets, and maybe a few more;
    /// returns the sum of `f`.
    ///
    /// The walk steps through the lines of cells across the segment's longer axis `u`, and
    /// in each through the span of cells along `v` that the segment's part within the
    /// line (grown by a slack) covers. A circle is reported at the first cell of its box
    /// that the walk visits: a candidate listed in cell `(k, m)` is skipped when an
    /// earlier cell of the same line, or an earlier line's span, lies in its box. So no
    /// candidate list, sort or visited set is needed, and the walk allocates nothing.
    #[inline]
    pub(super) fn sum_along(
        &self,
        a: Point2,
        b: Point2,
        mut f: impl FnMut(usize) -> usize,
    ) -> usize {
        let walk = self.walk(a, b);
        let (u, v) = (walk.u, 1 - walk.u);
        let first = self.index(walk.range_u.0 - walk.slack_m, u);
        let last = self.index(walk.range_u.1 + walk.slack_m, u);
        let mut n = 0;
        let mut prev = Span::EMPTY;
        for k in first..=last {
            let span = self.span(&walk, k);
            let back = k > first;
            for m in span.lo..=span.hi {
                let (ix, iy) = if u == 0 { (k, m) } else { (m, k) };
                for chunk in self.cell(ix, iy).chunks(64) {
                    // Which of the cell's circles are met here first and near the
                    // segment: computed without a branch, then visited bit by bit.
                    let mut bits = 0u64;
                    for (j, it) in chunk.iter().enumerate() {
                        let (u0, v0, v1) = (
                            usize::from(it.rect[2 * u]),
                            usize::from(it.rect[2 * v]),
                            usize::from(it.rect[2 * v + 1]),
                        );
                        // No earlier cell of this line, nor the line before, lies in
                        // the circle's box.
                        let fresh =
                            (m <= v0.max(span.lo)) & !(back & (k > u0) & prev.meets(v0, v1));
                        bits |= u64::from(fresh & walk.near(it)) << j;
                    }
                    while bits != 0 {
                        let it = &chunk[bits.trailing_zeros() as usize];
                        bits &= bits - 1;
                        // The lines before the line before (a circle taller than a cell):
                        // computed again, exactly as they were.
                        let (u0, v0, v1) = (
                            usize::from(it.rect[2 * u]).max(first),
                            usize::from(it.rect[2 * v]),
                            usize::from(it.rect[2 * v + 1]),
                        );
                        if u0 + 1 < k && (u0..k - 1).any(|j| self.span(&walk, j).meets(v0, v1)) {
                            continue;
                        }
                        n += f(it.id as usize);
                    }
                }
            }
            prev = span;
        }
        n
    }

    /// Calls `f(i)` once for every circle listed in a cell that the finite box `lo`-`hi`
    /// meets (each at the first such cell in row order); returns the sum of `f`.
    #[inline]
    pub(super) fn sum_in_box(
        &self,
        lo: Point2,
        hi: Point2,
        mut f: impl FnMut(usize) -> usize,
    ) -> usize {
        let s = self.slack_m + rounding_slack(lo, hi, 0.0);
        let (x0, x1) = (self.index(lo.x - s, 0), self.index(hi.x + s, 0));
        let (y0, y1) = (self.index(lo.y - s, 1), self.index(hi.y + s, 1));
        let mut n = 0;
        for iy in y0..=y1 {
            for ix in x0..=x1 {
                for it in self.cell(ix, iy) {
                    let first_x = usize::from(it.rect[0]).max(x0);
                    let first_y = usize::from(it.rect[2]).max(y0);
                    if ix == first_x && iy == first_y {
                        n += f(it.id as usize);
                    }
                }
            }
        }
        n
    }

    /// Cells along x and y, the lower-left corner and the cell side, metres: where the
    /// tests put segments along cell boundaries and through cell corners.
    #[cfg(test)]
    pub(super) fn layout(&self) -> ([usize; 2], Point2, f64) {
        (
            self.n,
            Point2::new(self.origin[0], self.origin[1]),
            self.cell_m,
        )
    }

    /// The walk of the finite segment `a`-`b`.
    #[inline(always)]
    fn walk(&self, a: Point2, b: Point2) -> Walk {
        let ordered = |p: f64, q: f64| if p <= q { (p, q) } else { (q, p) };
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let u = usize::from(dy.abs() > dx.abs());
        let (du, dv) = if u == 0 { (dx, dy) } else { (dy, dx) };
        let (rx, ry) = (ordered(a.x, b.x), ordered(a.y, b.y));
        let len_m = (dx * dx + dy * dy).sqrt();
        let dir = if len_m > 0.0 {
            [dx / len_m, dy / len_m]
        } else {
            [1.0, 0.0]
        };
        Walk {
            dir,
            len_m,
            u,
            a: [a.x, a.y],
            slope: if du != 0.0 { dv / du } else { 0.0 },
            range_u: if u == 0 { rx } else { ry },
            range_v: if u == 0 { ry } else { rx },
            // The segment's own coordinates may be far larger than the field's.
            slack_m: self.slack_m + rounding_slack(a, b, 0.0),
        }
    }

    /// The cells along `v` of line `k` (along `u`) that the segment's part within the
    /// line, grown by the slack, covers.
    ///
    /// Line `k` holds the coordinates `t` with `(t - origin) / cell` rounded to `k`,
    /// `[origin + (k - 1/2) cell, origin + (k + 1/2) cell]` up to rounding (unbounded
    /// beyond the first and the last line); the slack covers that rounding, the one of
    /// the segment's coordinate along `v` at `t` (`|slope| <= 1`) and the index's.
    #[inline(always)]
    fn span(&self, walk: &Walk, k: usize) -> Span {
        let (u, v) = (walk.u, 1 - walk.u);
        let s = walk.slack_m;
        let mid = self.origin[u] + k as f64 * self.cell_m;
        let lo = if k == 0 {
            f64::NEG_INFINITY
        } else {
            mid - 0.5 * self.cell_m
        };
        let hi = if k + 1 == self.n[u] {
            f64::INFINITY
        } else {
            mid + 0.5 * self.cell_m
        };
        let t0 = (lo - s).max(walk.range_u.0);
        let t1 = (hi + s).min(walk.range_u.1);
        if t0 > t1 {
            return Span::EMPTY;
        }
        let at = |t: f64| walk.a[v] + (t - walk.a[u]) * walk.slope;
        let (p, q) = (at(t0), at(t1));
        let (p, q) = if p <= q { (p, q) } else { (q, p) };
        let p = p.max(walk.range_v.0);
        let q = q.min(walk.range_v.1);
        Span {
            lo: self.index(p - s, v),
            hi: self.index(q + s, v),
        }
    }
}
