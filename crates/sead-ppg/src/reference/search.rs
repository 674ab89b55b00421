//! Lazy A* over the tangent visibility graph of a [`Surrogate`], bounded by a length.
//!
//! Nodes are tangent points with a **turning direction**: a taut path arriving at a disc
//! along a tangent keeps turning the way it arrived (counter-clockwise or clockwise) and
//! leaves along a tangent that departs the same way, so each disc keeps two node lists,
//! one per direction, and an arrival walks only its own direction's list. A disc's lists
//! (the ends on it of every common tangent to the other obstacles and to the goal,
//! filtered by both normal cones) are generated the first time the search reaches the
//! disc, sorted by angle; a node's edges are the arc to its next neighbour in its
//! direction and its tangent segment. Edges are checked exactly (area box and the
//! surrogate field's segment and arc queries, with its broad phase) only when they are
//! taken out of the queue ("lazy" A*): with the Euclidean heuristic, which is consistent,
//! the first valid entry popped for a node carries its shortest distance.
//!
//! **The bound.** A search runs below a length `U`: no entry with `f = g + h >= U` is
//! queued, and when a disc is entered at `f0` (the smallest `f` any of its nodes will
//! have), an obstacle whose bounding circle (centre `c`, radius `r`) gives
//! `f0 + |a - c| + |c - goal| - |a - goal| - 2 (r_a + r) >= U` is skipped: every tangent
//! end on it would be queued at that `f` or more. Every path shorter than `U` keeps all
//! its entries below `U`, so a search that finds the goal has found the optimum; one that
//! does not proves the optimum is at least `U`, and the caller retries with a larger
//! bound (the last try unbounded).

use core::cmp::Ordering;
use core::f64::consts::TAU;
use std::collections::BinaryHeap;

use sead_geom::{Aabb, Arc, Point2, Primitive, Segment, ThreatField, Vec2};

use super::cull::{self, Coverage, Seen};
use super::surrogate::{Disc, Surrogate};
use super::tangent::{
    CCW, CW, EITHER, common_tangents, occluder_radius_m, outside_cone_turns, turn_of,
};

const NONE: u32 = u32::MAX;

/// Longest piece of a segment given to the field's broad phase at once, metres.
const SEGMENT_PIECE_M: f64 = 1_000.0;

/// Relative tolerance of the bound's tests (the rounding of `f` along a path).
const BOUND_TOLERANCE: f64 = 1e-9;

/// A tangent point. List nodes (generated when their disc is entered) carry the other end
/// of their tangent segment; that end becomes a node of its own only when the segment is
/// taken.
#[derive(Clone, Copy, Debug)]
struct Node {
    disc: u32,
    /// Angle of the outward normal from the disc's cone start ([`Disc::relative_angle`]).
    rel: f64,
    point: Point2,
    /// A list node: the direction it departs in (one bit). An arrival: the direction(s) it
    /// arrives in.
    turn: u8,
    partner_disc: u32,
    partner_rel: f64,
    partner_point: Point2,
    /// The direction(s) the tangent arrives at its partner in.
    partner_turn: u8,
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

/// Work counters of one search.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct SearchCounters {
    pub discs_entered: usize,
    pub nodes: usize,
    pub edges_checked: usize,
}

impl SearchCounters {
    /// Both counters added.
    pub fn add(&mut self, other: Self) {
        self.discs_entered += other.discs_entered;
        self.nodes += other.nodes;
        self.edges_checked += other.edges_checked;
    }
}

/// The result of [`shortest`]: the path's primitives (zero-length pieces dropped), `None`
/// when no path exists, and the counters of every try.
pub(crate) struct Found {
    pub primitives: Option<Vec<Primitive>>,
    pub counters: SearchCounters,
}

/// An obstacle's circles: bounding (node radii included; also
/// `|centre - goal| - 2 radius` for the bound) and inscribed in its threat (the
/// occluder of [`cull`]), about one centre, the mean of its disc centres.
#[derive(Clone, Copy, Debug)]
struct ObstacleBound {
    center: Point2,
    radius_m: f64,
    occluder_radius_m: f64,
    to_goal_less_2r_m: f64,
}

/// Fewer candidate obstacles than this are not culled (the culling costs more).
const CULL_MIN_CANDIDATES: usize = 12;

/// The search state over one surrogate.
pub(crate) struct Search<'s> {
    sur: &'s Surrogate,
    field: &'s ThreatField,
    area: Aabb,
    /// The surrogate's discs, then start and goal.
    discs: Vec<Disc>,
    bounds: Vec<ObstacleBound>,
    /// The bounds' centres and `|centre - goal| - 2 radius`, as arrays for the scan.
    bound_x: Vec<f64>,
    bound_y: Vec<f64>,
    bound_goal: Vec<f64>,
    excess: Vec<f64>,
    start_disc: u32,
    goal_disc: u32,
    goal: Point2,
    /// No entry with `f >= bound_m` is queued (infinite: no bound).
    bound_m: f64,
    nodes: Vec<Node>,
    /// Per disc, once entered: its counter-clockwise and its clockwise list, ranges of
    /// `nodes`.
    lists: Vec<Option<[(u32, u32); 2]>>,
    closed: Vec<bool>,
    parent: Vec<(u32, Edge)>,
    heap: BinaryHeap<Entry>,
    seq: u64,
    scratch: Vec<Node>,
    seen: Vec<Seen>,
    reach: Vec<f64>,
    coverage: [Coverage; 2],
    hidden: Vec<u8>,
    counters: SearchCounters,
}

impl<'s> Search<'s> {
    /// A search below `bound_m` (`f64::INFINITY`: unbounded).
    pub fn new(
        sur: &'s Surrogate,
        field: &'s ThreatField,
        area: Aabb,
        start: Point2,
        goal: Point2,
        bound_m: f64,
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
        let bounds: Vec<ObstacleBound> = sur
            .obstacles
            .iter()
            .map(|o| {
                let own = &discs[o.discs.clone()];
                let n = own.len().max(1) as f64;
                let (sx, sy) = own
                    .iter()
                    .fold((0.0, 0.0), |(x, y), d| (x + d.center.x, y + d.center.y));
                let center = Point2::new(sx / n, sy / n);
                let radius_m = own
                    .iter()
                    .map(|d| d.center.distance(center) + d.radius_m)
                    .fold(0.0, f64::max);
                ObstacleBound {
                    center,
                    radius_m,
                    occluder_radius_m: occluder_radius_m(own, o.polygon, center, sur.slack_m),
                    to_goal_less_2r_m: center.distance(goal) - 2.0 * radius_m,
                }
            })
            .collect();
        let start_disc = discs.len() as u32;
        discs.push(point_disc(start));
        discs.push(point_disc(goal));
        let lists = vec![None; discs.len()];
        Self {
            sur,
            field,
            area,
            discs,
            bound_x: bounds.iter().map(|b: &ObstacleBound| b.center.x).collect(),
            bound_y: bounds.iter().map(|b| b.center.y).collect(),
            bound_goal: bounds.iter().map(|b| b.to_goal_less_2r_m).collect(),
            excess: Vec::new(),
            bounds,
            start_disc,
            goal_disc: start_disc + 1,
            goal,
            bound_m,
            nodes: Vec::new(),
            lists,
            closed: Vec::new(),
            parent: Vec::new(),
            heap: BinaryHeap::new(),
            seq: 0,
            scratch: Vec::new(),
            seen: Vec::new(),
            reach: Vec::new(),
            coverage: Default::default(),
            hidden: Vec::new(),
            counters: SearchCounters::default(),
        }
    }

    fn add_node(&mut self, node: Node) -> u32 {
        self.nodes.push(node);
        self.closed.push(false);
        self.parent.push((NONE, Edge::Zero));
        (self.nodes.len() - 1) as u32
    }

    fn push(&mut self, g: f64, at: Point2, from: u32, target: u32, edge: Edge) {
        let f = g + at.distance(self.goal);
        if f >= self.bound_m {
            return;
        }
        self.seq += 1;
        self.heap.push(Entry {
            f,
            g,
            seq: self.seq,
            from,
            target,
            edge,
        });
    }

    /// The tangent ends on disc `a` towards disc `b`, both normal cones respected, into
    /// `self.scratch`.
    fn tangents_to(&mut self, a: u32, b: u32) {
        let (da, db) = (self.discs[a as usize], self.discs[b as usize]);
        let out = &mut self.scratch;
        common_tangents(&da, &db, |n, s_b| {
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
            let point = da.center + na * da.radius_m;
            let partner_point = db.center + nb * db.radius_m;
            let t = partner_point - point;
            out.push(Node {
                disc: a,
                rel: angle(&da, na),
                point,
                turn: turn_of(na, t, da.radius_m),
                partner_disc: b,
                partner_rel: angle(&db, nb),
                partner_point,
                partner_turn: turn_of(nb, t, db.radius_m),
            });
        });
    }

    /// Fills `self.excess` for disc `a`: per obstacle `|a - c| + |c - goal| - 2 r` (a
    /// structure-of-arrays loop the compiler vectorises; a square root, not `hypot`:
    /// the bound's test has a tolerance).
    fn fill_excess(&mut self, a: Point2) {
        let (xs, ys, gs) = (&self.bound_x, &self.bound_y, &self.bound_goal);
        self.excess.clear();
        self.excess.extend(
            xs.iter()
                .zip(ys)
                .zip(gs)
                .map(|((&x, &y), &g)| ((x - a.x) * (x - a.x) + (y - a.y) * (y - a.y)).sqrt() + g),
        );
    }

    /// Generates and sorts the list nodes of disc `a` (once), entered at `f0_m`.
    fn enter(&mut self, a: u32, f0_m: f64) -> [(u32, u32); 2] {
        if let Some(lists) = self.lists[a as usize] {
            return lists;
        }
        self.counters.discs_entered += 1;
        self.scratch.clear();
        let disc = self.discs[a as usize];
        let own = disc.obstacle;
        let a_to_goal = disc.center.distance(self.goal);
        // Obstacle k is skipped when f0 + excess_k - |a - goal| - 2 ra >= bound.
        let limit = if self.bound_m.is_finite() {
            self.fill_excess(disc.center);
            self.bound_m * (1.0 + BOUND_TOLERANCE) - f0_m + a_to_goal + 2.0 * disc.radius_m
        } else {
            f64::INFINITY
        };
        self.seen.clear();
        for k in 0..self.sur.obstacles.len() {
            if k == own {
                // A polygon's own corners: only its edges (to the two neighbours).
                if self.sur.obstacles[k].polygon {
                    let range = self.sur.obstacles[k].discs.clone();
                    let (lo, n) = (range.start, range.len());
                    let j = a as usize - lo;
                    for nb in [(j + 1) % n, (j + n - 1) % n] {
                        self.tangents_to(a, (lo + nb) as u32);
                    }
                }
                continue;
            }
            if limit.is_finite() && self.excess[k] >= limit {
                continue;
            }
            let o = &self.bounds[k];
            let offset = o.center - disc.center;
            let hidden = outside_cone_turns(&disc, offset, o.radius_m);
            if hidden == EITHER {
                continue;
            }
            self.seen.push(Seen {
                hidden,
                obstacle: k as u32,
                offset,
                distance_m: offset.length_squared().sqrt(),
                bearing_rad: f64::NAN,
                bound_radius_m: o.radius_m,
                occluder_radius_m: o.occluder_radius_m,
            });
        }
        let culling = self.seen.len() >= CULL_MIN_CANDIDATES;
        if culling {
            self.seen.sort_unstable_by_key(|s| s.distance_m.to_bits());
            cull::cull(
                &mut self.seen,
                disc.radius_m,
                &mut self.reach,
                &mut self.coverage,
                &mut self.hidden,
            );
        }
        for i in 0..self.seen.len() {
            let hidden = self.seen[i].hidden | if culling { self.hidden[i] } else { 0 };
            if hidden == EITHER {
                continue;
            }
            let k = self.seen[i].obstacle as usize;
            let from = self.scratch.len();
            for b in self.sur.obstacles[k].discs.clone() {
                self.tangents_to(a, b as u32);
            }
            if hidden != 0 {
                for x in &mut self.scratch[from..] {
                    x.turn &= !hidden;
                }
                let mut w = from;
                for r in from..self.scratch.len() {
                    if self.scratch[r].turn != 0 {
                        self.scratch[w] = self.scratch[r];
                        w += 1;
                    }
                }
                self.scratch.truncate(w);
            }
        }
        self.tangents_to(a, self.goal_disc);
        let mut lists = [(0, 0); 2];
        let mut out = core::mem::take(&mut self.scratch);
        for (slot, turn) in [(0, CCW), (1, CW)] {
            let first = self.nodes.len() as u32;
            // A point disc (the start) departs every way: one list.
            if disc.radius_m > 0.0 || turn == CCW {
                let mut kept: Vec<Node> = out
                    .iter()
                    .filter(|x| disc.radius_m <= 0.0 || x.turn & turn != 0)
                    .map(|x| Node { turn, ..*x })
                    .collect();
                kept.sort_by(|x, y| x.rel.total_cmp(&y.rel));
                for node in kept {
                    self.add_node(node);
                }
            }
            lists[slot] = (first, self.nodes.len() as u32);
        }
        out.clear();
        self.scratch = out;
        self.lists[a as usize] = Some(lists);
        lists
    }

    fn edge_free(&mut self, prim: Primitive) -> bool {
        self.counters.edges_checked += 1;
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

    /// The next node after `u` in the list `(lo, hi)` of its disc, turning `turn`: the
    /// following node counter-clockwise, the preceding one clockwise (an arrival at the
    /// angle of a list node continues from that node, a zero sweep), wrapping round a full
    /// circle.
    fn next_in_list(&self, u: u32, (lo, hi): (u32, u32), turn: u8, full: bool) -> Option<u32> {
        let len = hi - lo;
        if len == 0 {
            return None;
        }
        let rel = self.nodes[u as usize].rel;
        let ccw = turn == CCW;
        let next = if (lo..hi).contains(&u) {
            let pos = u - lo;
            if ccw {
                (pos + 1 < len).then_some(pos + 1)
            } else {
                pos.checked_sub(1)
            }
        } else {
            let slice = &self.nodes[lo as usize..hi as usize];
            if ccw {
                let i = slice.partition_point(|x| x.rel < rel) as u32;
                (i < len).then_some(i)
            } else {
                let i = slice.partition_point(|x| x.rel <= rel) as u32;
                i.checked_sub(1)
            }
        };
        let next = next.or_else(|| full.then(|| if ccw { 0 } else { len - 1 }))?;
        let v = lo + next;
        (v != u).then_some(v)
    }

    /// Pushes the edges out of the closed node `u`, reached at distance `g`.
    fn expand(&mut self, u: u32, g: f64) {
        let node = self.nodes[u as usize];
        let a = node.disc;
        let disc = self.discs[a as usize];
        let lists = self.enter(a, g + node.point.distance(self.goal));
        if disc.radius_m == 0.0 {
            // The start: every tangent end on its disc is the start itself.
            let (lo, hi) = lists[0];
            for x in lo..hi {
                self.closed[x as usize] = true;
                self.parent[x as usize] = (u, Edge::Zero);
                let to = self.nodes[x as usize].partner_point;
                self.push(g + node.point.distance(to), to, x, x, Edge::Segment);
            }
            return;
        }
        let mut is_list = false;
        for (slot, turn) in [(0, CCW), (1, CW)] {
            if node.turn & turn == 0 {
                continue;
            }
            let list = lists[slot];
            is_list |= (list.0..list.1).contains(&u);
            let Some(v) = self.next_in_list(u, list, turn, disc.is_full()) else {
                continue;
            };
            if self.closed[v as usize] {
                continue;
            }
            let target = self.nodes[v as usize];
            let mut sweep = target.rel - node.rel;
            if turn == CCW && sweep < 0.0 {
                sweep += TAU;
            } else if turn == CW && sweep > 0.0 {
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

    /// Runs the search from the start; `None` when no path shorter than the bound reaches
    /// the goal.
    pub fn run(mut self) -> (Option<Vec<Primitive>>, SearchCounters) {
        let start_point = self.discs[self.start_disc as usize].center;
        let start = self.add_node(Node {
            disc: self.start_disc,
            rel: 0.0,
            point: start_point,
            turn: EITHER,
            partner_disc: NONE,
            partner_rel: 0.0,
            partner_point: start_point,
            partner_turn: EITHER,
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
                        turn: from.partner_turn,
                        partner_disc: NONE,
                        partner_rel: 0.0,
                        partner_point: from.partner_point,
                        partner_turn: EITHER,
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
                let path = self.trace(reached);
                return (Some(path), self.counters());
            }
            self.expand(reached, entry.g);
        }
        let counters = self.counters();
        (None, counters)
    }

    fn counters(&self) -> SearchCounters {
        SearchCounters {
            nodes: self.nodes.len(),
            ..self.counters
        }
    }

    fn trace(&self, goal: u32) -> Vec<Primitive> {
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
        out
    }
}

/// Bounded tries before the unbounded one (the bound's excess over the straight line grows
/// 4x per try: 2 % of the straight line at first, 80 % at the last bounded try).
const MAX_BOUNDED_TRIES: usize = 4;

/// The shortest path around `sur` (checked against `field`) inside `area`: bounded
/// searches from `first_bound_m`, the bound's excess over the straight line quadrupled
/// after each failed try, the last try unbounded. No primitives: no path.
pub(crate) fn shortest(
    sur: &Surrogate,
    field: &ThreatField,
    area: Aabb,
    start: Point2,
    goal: Point2,
    first_bound_m: f64,
) -> Found {
    let straight = start.distance(goal);
    let mut bound = first_bound_m;
    let mut counters = SearchCounters::default();
    let mut tries = 0;
    loop {
        let (path, c) = Search::new(sur, field, area, start, goal, bound).run();
        counters.add(c);
        if path.is_some() || bound.is_infinite() {
            return Found {
                primitives: path,
                counters,
            };
        }
        tries += 1;
        bound = if tries < MAX_BOUNDED_TRIES {
            straight + 4.0 * (bound - straight).max(1.0)
        } else {
            f64::INFINITY
        };
    }
}
