//! The search tree of the RRT family and its uniform grid for neighbour queries.

use sead_geom::{Aabb, Point2};

pub(super) const NONE: u32 = u32::MAX;
/// Below this many nodes a linear scan beats the grid.
pub(super) const LINEAR_SCAN_MAX: usize = 256;

/// A uniform grid of singly linked node lists: O(1) insertion, ring-search nearest
/// neighbour, box-scan radius queries; queries allocate nothing.
#[derive(Clone, Debug)]
pub(super) struct Grid {
    min: Point2,
    cell_m: f64,
    nx: usize,
    ny: usize,
    head: Vec<u32>,
    next: Vec<u32>,
}

impl Grid {
    pub(super) fn new(region: Aabb, min_cell_m: f64) -> Self {
        let size = region.size();
        let cell_m = (size.x.max(size.y) / 128.0).max(min_cell_m).max(1e-6);
        let nx = ((size.x / cell_m).ceil() as usize).clamp(1, 4096);
        let ny = ((size.y / cell_m).ceil() as usize).clamp(1, 4096);
        Self {
            min: region.min,
            cell_m,
            nx,
            ny,
            head: vec![NONE; nx * ny],
            next: Vec::new(),
        }
    }

    #[inline]
    pub(super) fn cell_of(&self, p: Point2) -> (usize, usize) {
        let i = ((p.x - self.min.x) / self.cell_m).floor().max(0.0) as usize;
        let j = ((p.y - self.min.y) / self.cell_m).floor().max(0.0) as usize;
        (i.min(self.nx - 1), j.min(self.ny - 1))
    }

    pub(super) fn insert(&mut self, index: u32, p: Point2) {
        let (i, j) = self.cell_of(p);
        let c = j * self.nx + i;
        self.next.push(self.head[c]);
        self.head[c] = index;
    }

    #[inline]
    pub(super) fn scan_cell(
        &self,
        pts: &[Point2],
        i: usize,
        j: usize,
        q: Point2,
        best: &mut (f64, u32),
    ) {
        let mut k = self.head[j * self.nx + i];
        while k != NONE {
            let d2 = pts[k as usize].distance_squared(q);
            if d2 < best.0 || (d2 == best.0 && k < best.1) {
                *best = (d2, k);
            }
            k = self.next[k as usize];
        }
    }

    /// Index of the node nearest to `q` (ties to the lower index); `pts` non-empty.
    pub(super) fn nearest(&self, pts: &[Point2], q: Point2) -> u32 {
        let linear = |pts: &[Point2]| {
            let mut best = (f64::INFINITY, 0u32);
            for (k, p) in pts.iter().enumerate() {
                let d2 = p.distance_squared(q);
                if d2 < best.0 {
                    best = (d2, k as u32);
                }
            }
            best.1
        };
        if pts.len() <= LINEAR_SCAN_MAX {
            return linear(pts);
        }
        let (ci, cj) = self.cell_of(q);
        let (ci, cj) = (ci as i64, cj as i64);
        let (nx, ny) = (self.nx as i64, self.ny as i64);
        let mut best = (f64::INFINITY, NONE);
        let mut scanned = 0usize;
        for r in 0i64.. {
            if r > nx.max(ny) {
                break;
            }
            let mut visit = |i: i64, j: i64, best: &mut (f64, u32)| {
                if i >= 0 && j >= 0 && i < nx && j < ny {
                    scanned += 1;
                    self.scan_cell(pts, i as usize, j as usize, q, best);
                }
            };
            if r == 0 {
                visit(ci, cj, &mut best);
            } else {
                for i in ci - r..=ci + r {
                    visit(i, cj - r, &mut best);
                    visit(i, cj + r, &mut best);
                }
                for j in cj - r + 1..=cj + r - 1 {
                    visit(ci - r, j, &mut best);
                    visit(ci + r, j, &mut best);
                }
            }
            // Nodes in rings beyond r are at least r cells away.
            let bound = r as f64 * self.cell_m;
            if best.1 != NONE && best.0 <= bound * bound {
                return best.1;
            }
            if scanned > pts.len() {
                return linear(pts);
            }
        }
        if best.1 == NONE { linear(pts) } else { best.1 }
    }

    /// Appends to `out` every node within `radius_m` of `q`.
    pub(super) fn within(&self, pts: &[Point2], q: Point2, radius_m: f64, out: &mut Vec<u32>) {
        let (i0, j0) = self.cell_of(Point2::new(q.x - radius_m, q.y - radius_m));
        let (i1, j1) = self.cell_of(Point2::new(q.x + radius_m, q.y + radius_m));
        let r2 = radius_m * radius_m;
        for j in j0..=j1 {
            for i in i0..=i1 {
                let mut k = self.head[j * self.nx + i];
                while k != NONE {
                    if pts[k as usize].distance_squared(q) <= r2 {
                        out.push(k);
                    }
                    k = self.next[k as usize];
                }
            }
        }
    }
}

/// A search tree: points, parents, path costs and child lists (for RRT* rewiring).
#[derive(Clone, Debug)]
pub(super) struct Tree {
    pub(super) pts: Vec<Point2>,
    pub(super) parent: Vec<u32>,
    pub(super) cost_m: Vec<f64>,
    pub(super) first_child: Vec<u32>,
    pub(super) next_sibling: Vec<u32>,
    pub(super) grid: Grid,
}

impl Tree {
    pub(super) fn new(root: Point2, region: Aabb, min_cell_m: f64) -> Self {
        let mut t = Self {
            pts: Vec::new(),
            parent: Vec::new(),
            cost_m: Vec::new(),
            first_child: Vec::new(),
            next_sibling: Vec::new(),
            grid: Grid::new(region, min_cell_m),
        };
        t.add(root, NONE, 0.0);
        t
    }

    pub(super) fn len(&self) -> usize {
        self.pts.len()
    }

    pub(super) fn add(&mut self, p: Point2, parent: u32, cost_m: f64) -> u32 {
        let k = self.pts.len() as u32;
        self.pts.push(p);
        self.parent.push(parent);
        self.cost_m.push(cost_m);
        self.first_child.push(NONE);
        self.next_sibling.push(NONE);
        if parent != NONE {
            self.next_sibling[k as usize] = self.first_child[parent as usize];
            self.first_child[parent as usize] = k;
        }
        self.grid.insert(k, p);
        k
    }

    pub(super) fn nearest(&self, q: Point2) -> u32 {
        self.grid.nearest(&self.pts, q)
    }

    /// Moves `node` under `new_parent` with path cost `new_cost_m`, updating its subtree.
    pub(super) fn reparent(
        &mut self,
        node: u32,
        new_parent: u32,
        new_cost_m: f64,
        stack: &mut Vec<u32>,
    ) {
        let old = self.parent[node as usize];
        if old != NONE {
            // Unlink from the old parent's child list.
            let mut k = self.first_child[old as usize];
            if k == node {
                self.first_child[old as usize] = self.next_sibling[node as usize];
            } else {
                while k != NONE {
                    let nk = self.next_sibling[k as usize];
                    if nk == node {
                        self.next_sibling[k as usize] = self.next_sibling[node as usize];
                        break;
                    }
                    k = nk;
                }
            }
        }
        self.parent[node as usize] = new_parent;
        self.next_sibling[node as usize] = self.first_child[new_parent as usize];
        self.first_child[new_parent as usize] = node;
        let delta = new_cost_m - self.cost_m[node as usize];
        stack.clear();
        stack.push(node);
        while let Some(k) = stack.pop() {
            self.cost_m[k as usize] += delta;
            let mut c = self.first_child[k as usize];
            while c != NONE {
                stack.push(c);
                c = self.next_sibling[c as usize];
            }
        }
    }

    /// Points from the root to `node`.
    pub(super) fn path_from_root(&self, node: u32) -> Vec<Point2> {
        let mut out = Vec::new();
        let mut k = node;
        while k != NONE {
            out.push(self.pts[k as usize]);
            k = self.parent[k as usize];
        }
        out.reverse();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use sead_swarm::SwarmRng;

    use crate::rrt::sampling::sample;

    #[test]
    fn grid_nearest_matches_brute_force() {
        let region = Aabb {
            min: Point2::new(-1_000.0, 0.0),
            max: Point2::new(20_000.0, 9_000.0),
        };
        let grid_cell = 300.0;
        let mut rng = SwarmRng::seed_from_u64(3);
        let mut tree = Tree::new(Point2::new(0.0, 0.0), region, grid_cell);
        for _ in 0..2_000 {
            let p = sample(&mut rng, region, Point2::ORIGIN, 0.0);
            // Clustered points too, so that some cells are crowded and most empty.
            let p = if rng.random::<f64>() < 0.5 {
                p.lerp(Point2::ORIGIN, 0.9)
            } else {
                p
            };
            tree.add(p, 0, 0.0);
        }
        for _ in 0..500 {
            let q = sample(&mut rng, region, Point2::ORIGIN, 0.0);
            let k = tree.nearest(q) as usize;
            let brute = tree
                .pts
                .iter()
                .map(|p| p.distance_squared(q))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(tree.pts[k].distance_squared(q), brute);
            let mut near = Vec::new();
            tree.grid.within(&tree.pts, q, 700.0, &mut near);
            let count = tree.pts.iter().filter(|p| p.distance(q) <= 700.0).count();
            assert_eq!(near.len(), count);
        }
    }

    #[test]
    fn reparent_updates_subtree_costs() {
        let region = Aabb {
            min: Point2::new(0.0, 0.0),
            max: Point2::new(10.0, 10.0),
        };
        let mut t = Tree::new(Point2::new(0.0, 0.0), region, 1.0);
        let a = t.add(Point2::new(5.0, 0.0), 0, 5.0);
        let b = t.add(Point2::new(5.0, 5.0), a, 10.0);
        let c = t.add(Point2::new(6.0, 5.0), b, 11.0);
        let d = t.add(Point2::new(1.0, 1.0), 0, 2f64.sqrt());
        let mut stack = Vec::new();
        let new_cost = t.cost_m[d as usize] + Point2::new(1.0, 1.0).distance(Point2::new(5.0, 5.0));
        t.reparent(b, d, new_cost, &mut stack);
        assert_eq!(t.parent[b as usize], d);
        assert!((t.cost_m[c as usize] - (new_cost + 1.0)).abs() < 1e-12);
        assert_eq!(t.first_child[a as usize], NONE);
        assert_eq!(
            t.path_from_root(c),
            vec![
                Point2::new(0.0, 0.0),
                Point2::new(1.0, 1.0),
                Point2::new(5.0, 5.0),
                Point2::new(6.0, 5.0)
            ]
        );
    }
}
