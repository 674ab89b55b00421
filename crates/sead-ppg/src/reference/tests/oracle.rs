//! The previous reference search, kept as the test oracle of the bounded, turn-aware one:
//! lazy A* over the full tangent visibility graph (every disc's tangents to every other
//! obstacle, arcs both ways round every disc, no bound).

use core::cmp::Ordering;
use core::f64::consts::TAU;
use std::collections::BinaryHeap;

use sead_geom::{Aabb, Arc, Point2, Primitive, Segment, ThreatField, Vec2};

use crate::reference::surrogate::{Disc, Surrogate};

const NONE: u32 = u32::MAX;

/// Longest piece of a segment given to the field's broad phase at once, metres.
const SEGMENT_PIECE_M: f64 = 1_000.0;

/// A tangent point. List nodes (generated when their disc is entered) carry the other end
/// of their tangent segment; that end becomes a node of its own only when the segment is
/// taken.
#[derive(Clone, Copy, Debug)]
struct Node {
    disc: u32,
    /// Angle of the outward normal from the disc's cone start ([`Disc::relative_angle`]).
    rel: f64,
    point: Point2,
    partner_disc: u32,
    partner_rel: f64,
    partner_point: Point2,
}

#[derive(Clone, Copy, Debug)]
enum Edge {
    /// Start node to the start disc's tangent ends (the same point).
    Zero,
    /// Along the disc of the target node.
    Arc { sweep_rad: f64 },
    /// The tangent segment of the source list node to its partner.
    Segment,
}

#[derive(Clone, Copy, Debug)]
struct Entry {
    f: f64,
    g: f64,
    seq: u64,
    from: u32,
    /// Target node, or for [`Edge::Segment`] the list node whose partner is the target.
    target: u32,
    edge: Edge,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    /// Reversed: the max-heap pops the smallest `f`, ties by insertion order.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .f
            .total_cmp(&self.f)
            .then_with(|| other.seq.cmp(&self.seq))
    }
}

/// A found path: its primitives (zero-length pieces dropped).
pub(super) struct Found {
    pub primitives: Vec<Primitive>,
}

/// The common tangents of discs `a` and `b`: calls `f(n, s_b)` for the unit normal `n` of
/// each line with `a` on its positive side (tangent point `ca - ra n`) and `b` on side
/// `s_b` (tangent point `cb - s_b rb n`). Lines are not repeated when a radius is zero.
#[inline]
fn common_tangents(a: &Disc, b: &Disc, mut f: impl FnMut(Vec2, f64)) {
    let d = b.center - a.center;
    let len = d.length();
    if len.is_nan() || len <= 0.0 {
        return;
    }
    let e = d * (1.0 / len);
    let sides: &[f64] = if b.radius_m > 0.0 && a.radius_m > 0.0 {
        &[1.0, -1.0]
    } else {
        &[1.0]
    };
    let branches: &[f64] = if a.radius_m == 0.0 && b.radius_m == 0.0 {
        &[1.0]
    } else {
        &[1.0, -1.0]
    };
    for &s_b in sides {
        let c1 = (s_b * b.radius_m - a.radius_m) / len;
        if c1.is_nan() || c1.abs() > 1.0 {
            continue;
        }
        let s1 = (1.0 - c1 * c1).max(0.0).sqrt();
        for &branch in branches {
            f(e * c1 + e.perp() * (branch * s1), s_b);
        }
    }
}

/// The search state over one surrogate.
pub(super) struct Search<'s> {
    sur: &'s Surrogate,
    field: &'s ThreatField,
    area: Aabb,
    /// The surrogate's discs, then start and goal.
    discs: Vec<Disc>,
    start_disc: u32,
    goal_disc: u32,
    goal: Point2,
    nodes: Vec<Node>,
    /// Per disc: its list nodes, a range of `nodes`, once entered.
    lists: Vec<Option<(u32, u32)>>,
    closed: Vec<bool>,
    parent: Vec<(u32, Edge)>,
    heap: BinaryHeap<Entry>,
    seq: u64,
}

impl<'s> Search<'s> {
    pub fn new(
        sur: &'s Surrogate,
        field: &'s ThreatField,
        area: Aabb,
        start: Point2,
        goal: Point2,
    ) -> Self {
        let mut discs = sur.discs.clone();
        let point_disc = |c| Disc {
            center: c,
            radius_m: 0.0,
            obstacle: usize::MAX,
            cone_start_rad: 0.0,
            cone_width_rad: TAU,
            cone_first: Vec2::new(1.0, 0.0),
            cone_last: Vec2::new(1.0, 0.0),
        };
        let start_disc = discs.len() as u32;
        discs.push(point_disc(start));
        discs.push(point_disc(goal));
        let lists = vec![None; discs.len()];
        Self {
            sur,
            field,
            area,
            discs,
            start_disc,
            goal_disc: start_disc + 1,
            goal,
            nodes: Vec::new(),
            lists,
            closed: Vec::new(),
            parent: Vec::new(),
            heap: BinaryHeap::new(),
            seq: 0,
        }
    }

    fn add_node(&mut self, node: Node) -> u32 {
        self.nodes.push(node);
        self.closed.push(false);
        self.parent.push((NONE, Edge::Zero));
        (self.nodes.len() - 1) as u32
    }

    fn push(&mut self, g: f64, at: Point2, from: u32, target: u32, edge: Edge) {
        self.seq += 1;
        self.heap.push(Entry {
            f: g + at.distance(self.goal),
            g,
            seq: self.seq,
            from,
            target,
            edge,
        });
    }

    /// The tangent ends on disc `a` towards disc `b`, both normal cones respected.
    fn tangents_to(&self, a: u32, b: u32, out: &mut Vec<Node>) {
        let (da, db) = (&self.discs[a as usize], &self.discs[b as usize]);
        common_tangents(da, db, |n, s_b| {
            let na = -n;
            let nb = n * -s_b;
            // Cone tests by cross products first: most tangents to a polygon's corners
            // fail them, and only the kept ones need an angle.
            if !(db.normal_in_cone(nb) && da.normal_in_cone(na)) {
                return;
            }
            let angle = |d: &Disc, u: Vec2| {
                if d.radius_m > 0.0 {
                    d.relative_angle(u.angle())
                } else {
                    0.0
                }
            };
            out.push(Node {
                disc: a,
                rel: angle(da, na),
                point: da.center + na * da.radius_m,
                partner_disc: b,
                partner_rel: angle(db, nb),
                partner_point: db.center + nb * db.radius_m,
            });
        });
    }

    /// Generates and sorts the list nodes of disc `a` (once).
    fn enter(&mut self, a: u32) -> (u32, u32) {
        if let Some(range) = self.lists[a as usize] {
            return range;
        }
        let mut out = Vec::new();
        let own = self.discs[a as usize].obstacle;
        for (k, obstacle) in self.sur.obstacles.iter().enumerate() {
            if k == own {
                // A polygon's own corners: only its edges (to the two neighbours).
                if obstacle.polygon {
                    let (lo, n) = (obstacle.discs.start, obstacle.discs.len());
                    let j = a as usize - lo;
                    for nb in [(j + 1) % n, (j + n - 1) % n] {
                        self.tangents_to(a, (lo + nb) as u32, &mut out);
                    }
                }
                continue;
            }
            for b in obstacle.discs.clone() {
                self.tangents_to(a, b as u32, &mut out);
            }
        }
        self.tangents_to(a, self.goal_disc, &mut out);
        out.sort_by(|x, y| x.rel.total_cmp(&y.rel));
        let first = self.nodes.len() as u32;
        for node in out {
            self.add_node(node);
        }
        let range = (first, self.nodes.len() as u32);
        self.lists[a as usize] = Some(range);
        range
    }

    fn edge_free(&mut self, prim: Primitive) -> bool {
        let bb = prim.aabb();
        let inside = bb.min.x >= self.area.min.x
            && bb.min.y >= self.area.min.y
            && bb.max.x <= self.area.max.x
            && bb.max.y <= self.area.max.y;
        if !inside {
            return false;
        }
        match prim {
            // The broad phase tests boxes: a long diagonal segment's box holds most of the
            // field, so it is queried in pieces (the union is the segment, so it is free
            // exactly when every piece is).
            Primitive::Segment(seg) if seg.length_m() > SEGMENT_PIECE_M => {
                let pieces = (seg.length_m() / SEGMENT_PIECE_M).ceil();
                let mut from = seg.start;
                for k in 1..=pieces as usize {
                    let to = if k == pieces as usize {
                        seg.end
                    } else {
                        seg.start.lerp(seg.end, k as f64 / pieces)
                    };
                    if self.field.intersects(&Segment::new(from, to).into()) {
                        return false;
                    }
                    from = to;
                }
                true
            }
            _ => !self.field.intersects(&prim),
        }
    }

    fn arc_of(&self, from: u32, sweep_rad: f64) -> Arc {
        let node = &self.nodes[from as usize];
        let disc = &self.discs[node.disc as usize];
        Arc::new(
            disc.center,
            disc.radius_m,
            disc.cone_start_rad + node.rel,
            sweep_rad,
        )
    }

    /// Pushes the edges out of the closed node `u`.
    fn expand(&mut self, u: u32, g: f64) {
        let node = self.nodes[u as usize];
        let a = node.disc;
        let disc = self.discs[a as usize];
        let (lo, hi) = self.enter(a);
        if disc.radius_m == 0.0 {
            // The start: every tangent end on its disc is the start itself.
            for x in lo..hi {
                self.closed[x as usize] = true;
                self.parent[x as usize] = (u, Edge::Zero);
                let to = self.nodes[x as usize].partner_point;
                self.push(g + node.point.distance(to), to, x, x, Edge::Segment);
            }
            return;
        }
        let len = hi - lo;
        let is_list = (lo..hi).contains(&u);
        let (pred, succ): (Option<u32>, Option<u32>) = if is_list {
            let pos = u - lo;
            (pos.checked_sub(1), (pos + 1 < len).then_some(pos + 1))
        } else {
            let slice = &self.nodes[lo as usize..hi as usize];
            let i = slice.partition_point(|x| x.rel < node.rel) as u32;
            (i.checked_sub(1), (i < len).then_some(i))
        };
        let wrap = disc.is_full() && len > 0;
        let pred = pred.or_else(|| (wrap && (len > 1 || !is_list)).then(|| len - 1));
        let succ = succ.or_else(|| (wrap && (len > 1 || !is_list)).then_some(0));
        for (v, forward) in [(succ, true), (pred, false)] {
            let Some(v) = v else { continue };
            let v = lo + v;
            if v == u || self.closed[v as usize] {
                continue;
            }
            let target = self.nodes[v as usize];
            let mut sweep = target.rel - node.rel;
            if forward && sweep < 0.0 {
                sweep += TAU;
            } else if !forward && sweep > 0.0 {
                sweep -= TAU;
            }
            let cost = disc.radius_m * sweep.abs();
            self.push(g + cost, target.point, u, v, Edge::Arc { sweep_rad: sweep });
        }
        if is_list {
            let to = node.partner_point;
            self.push(g + node.point.distance(to), to, u, u, Edge::Segment);
        }
    }

    /// Runs the search from the start; `None` when the goal cannot be reached.
    pub fn run(mut self) -> Option<Found> {
        let start_point = self.discs[self.start_disc as usize].center;
        let start = self.add_node(Node {
            disc: self.start_disc,
            rel: 0.0,
            point: start_point,
            partner_disc: NONE,
            partner_rel: 0.0,
            partner_point: start_point,
        });
        self.closed[start as usize] = true;
        self.expand(start, 0.0);
        while let Some(entry) = self.heap.pop() {
            let reached = match entry.edge {
                Edge::Segment => {
                    let from = self.nodes[entry.from as usize];
                    let seg = Segment::new(from.point, from.partner_point);
                    if !self.edge_free(seg.into()) {
                        continue;
                    }
                    self.add_node(Node {
                        disc: from.partner_disc,
                        rel: from.partner_rel,
                        point: from.partner_point,
                        partner_disc: NONE,
                        partner_rel: 0.0,
                        partner_point: from.partner_point,
                    })
                }
                Edge::Arc { sweep_rad } => {
                    if self.closed[entry.target as usize] {
                        continue;
                    }
                    let arc = self.arc_of(entry.from, sweep_rad);
                    if sweep_rad.abs() > 1e-15 && !self.edge_free(arc.into()) {
                        continue;
                    }
                    entry.target
                }
                Edge::Zero => continue,
            };
            self.closed[reached as usize] = true;
            self.parent[reached as usize] = (entry.from, entry.edge);
            if self.nodes[reached as usize].disc == self.goal_disc {
                return Some(self.trace(reached));
            }
            self.expand(reached, entry.g);
        }
        None
    }

    fn trace(&self, goal: u32) -> Found {
        let mut out = Vec::new();
        let mut v = goal;
        while self.parent[v as usize].0 != NONE {
            let (from, edge) = self.parent[v as usize];
            match edge {
                Edge::Zero => {}
                Edge::Segment => {
                    let seg = Segment::new(
                        self.nodes[from as usize].point,
                        self.nodes[v as usize].point,
                    );
                    if seg.length_m() > 0.0 {
                        out.push(seg.into());
                    }
                }
                Edge::Arc { sweep_rad } => {
                    if sweep_rad != 0.0 {
                        out.push(self.arc_of(from, sweep_rad).into());
                    }
                }
            }
            v = from;
        }
        out.reverse();
        Found { primitives: out }
    }
}
