//! An exact reference: the globally shortest threat-free path from a start to a goal point
//! around the (inflated) threats of a field, inside an axis-aligned area (beyond the
//! paper, which compares planners only with each other).
//!
//! # Algorithm
//!
//! Every threat becomes a convex obstacle made of discs: a circle is one disc; a triangle or
//! polygon with margin `m` is the convex hull of discs of radius `m` at its vertices (its
//! rounded Minkowski sum), each disc restricted to its *normal cone*, the arc between the
//! normals of its two edges, which is the part of the disc on the region's boundary. The
//! shortest path in the plane minus open convex obstacles is a taut string: straight
//! segments along common tangents of two obstacles (or from the start, to the goal) and
//! arcs along the obstacles' boundaries, i.e. along the discs' cone arcs and (for
//! polygons) along their offset edges, which are common tangents of neighbouring corner
//! discs.
//!
//! The tangent visibility graph has the tangent points as nodes, each with a turning
//! direction: a taut path arriving at a disc counter-clockwise keeps turning that way
//! and leaves along a tangent that departs counter-clockwise (likewise clockwise), so a
//! node's edges are the arc to the next tangent point in its direction on its disc and
//! its tangent segment. The search is a lazy A* (Euclidean heuristic, consistent) that
//! generates a disc's tangents only when it first reaches the disc, and only towards the
//! obstacles that can matter:
//!
//! - **the bound**: the search runs below a length `U` (the straight line plus 2 % first,
//!   then more, the last try unbounded; the lower-bound run starts just above the upper
//!   run's length). An obstacle whose bounding circle cannot carry a tangent end with
//!   `g + h < U` is skipped, and no entry with `g + h >= U` is queued. A search that
//!   reaches the goal below `U` has found the optimum, since every shorter path keeps all
//!   its entries below `U`;
//! - **the cone**: a polygon corner's tangents leave perpendicular to its normal cone, so
//!   obstacles off both turned cones are skipped;
//! - **visibility**: an obstacle every tangent ray to which passes through the inscribed
//!   circle of a nearer threat first is skipped for that turning direction (angular
//!   intervals of the rays from the disc, `cull`), as each of its tangents would fail
//!   the exact check.
//!
//! Of the tangents to a remaining obstacle's discs, only those whose both ends lie in
//! their normal cones are kept, i.e. at most four support lines per obstacle pair. An
//! edge is checked only when it leaves the queue: it must lie in the closed area box and
//! meet no threat of the field (the field's exact segment and arc queries behind its
//! broad phase); an arc of one obstacle blocked by another is rejected like a segment.
//! With a consistent heuristic the first valid entry popped for a node carries its
//! distance, so the search returns the shortest path of the graph, which contains the
//! taut string. Every pruning above removes only entries at or above the bound or
//! tangents that the exact check would reject, so the length is the full graph's: a
//! property test compares it with the previous, unpruned search on random fields.
//!
//! **Slack.** Nodes lie `slack_m` (default 1 µm) outside the regions, so that the exact
//! checks (regions are open, boundaries touch-free) never depend on the rounding of a
//! tangent computation: the path is the exact shortest path around the obstacles grown by
//! the slack, longer than the infimum by a few slack widths per bend, and a gap narrower
//! than twice the slack counts as closed.
//!
//! **The area.** The area is convex, so a shortest path never bends at its boundary (a
//! taut string in a convex room bends only around obstacles): requiring every edge to lie
//! in the closed box, and nothing more, gives the exact shortest path inside it. Without an
//! area ([`ReferencePlanner`] without one) the box of the start, the goal and the field is
//! used, which contains the convex hull of every shortest path: the unconstrained optimum.
//!
//! # Exactness
//!
//! - Circles, triangles and convex polygons, with or without margins: exact (up to the
//!   slack), [`ReferencePath::exact`] is true.
//! - Ellipses (and their offset curves, for a margin): a **certified bracket**. The upper
//!   run replaces each ellipse by the N-gon circumscribed about it (N =
//!   [`ReferenceOptions::ellipse_sides`]) with the same margin: a region that contains the
//!   true one, so its path is threat free for the field (checked against the surrogate,
//!   and the tests re-check it against the real field) and its length an **upper bound** on
//!   the optimum. The lower run replaces each ellipse by the inscribed N-gon and shrinks
//!   every obstacle by the slack first, so that its grown obstacles lie inside the true
//!   regions: its optimum is a **lower bound** ([`ReferencePath::lower_bound_m`]). The gap
//!   shrinks like `1 - cos(pi / N)` of the ellipses' size: O(1 / N^2).
//!
//! # Complexity
//!
//! With `n` discs in all (one per circle, one per polygon vertex, N per ellipse) and `k`
//! obstacles, entering a disc costs a scan of the `k` bounding circles (a vectorised
//! loop), an angular sort and sweep of the obstacles the bound and the cone leave, and
//! tangents to the visible ones only; the search enters the `e` discs it reaches inside
//! the optimum's A* ellipse. Edges are checked exactly when popped (segments in pieces of
//! at most 1 km, so a long diagonal's box does not pull in the whole field). Worst case
//! (an unbounded try, e.g. a disconnected field) O(e n) tangents.
//!
//! Measured (`cargo bench -p sead-ppg --bench reference`, 2-core machine under load;
//! docs/performance.md): the 20-threat field about 0.1 ms without ellipses and 0.3 ms
//! with them (two runs over 32-gons); 2 000 random threats (with ellipses, two runs)
//! about 2 000 discs entered, 34 000 nodes and 26 000 exact edge checks.
//!
//! ```
//! use sead_geom::{Aabb, Point2, ThreatField, ThreatSpec};
//! use sead_ppg::{ReferenceOptions, shortest_path};
//!
//! // One 1 km disc centred on the line from (-2 km, 0) to (2 km, 0).
//! let field = ThreatField::from_specs(
//!     &[ThreatSpec::Circle { center_m: [0.0, 0.0], radius_m: 1_000.0 }],
//!     0.0,
//! )?;
//! let area = Aabb::from_points(Point2::new(-3_000.0, -3_000.0), Point2::new(3_000.0, 3_000.0));
//! let path = shortest_path(
//!     &field,
//!     Point2::new(-2_000.0, 0.0),
//!     Point2::new(2_000.0, 0.0),
//!     area,
//!     &ReferenceOptions::default(),
//! )?;
//! // Two tangents of sqrt(3) km and a 60 degree arc of the disc.
//! let closed_form = 2.0 * 3f64.sqrt() * 1_000.0 + 1_000.0 * std::f64::consts::PI / 3.0;
//! assert!((path.length_m - closed_form).abs() < 1e-3);
//! assert!(path.exact);
//! assert!(path.primitives.iter().all(|p| !field.intersects(p)));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod cull;
mod planner;
mod search;
mod surrogate;
mod tangent;
#[cfg(test)]
mod tests;

use sead_geom::{Aabb, GeomError, Point2, Primitive, ThreatField, ThreatKind};

pub use planner::ReferencePlanner;

use search::SearchCounters;
use surrogate::{Side, Surrogate};

/// Settings of the reference planner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceOptions {
    /// Sides N of the polygons circumscribed about (upper bound) and inscribed in (lower
    /// bound) every ellipse, at least 3. Default 32 (bracket about 0.5 % of an ellipse's
    /// size per bend).
    pub ellipse_sides: usize,
    /// How far outside the regions the path runs, metres (> 0, at most 1 m). Default 1e-6.
    pub slack_m: f64,
    /// Also run the lower-bound search when the field has no ellipse (then the two differ
    /// only by the slack). Default false.
    pub certify_lower_bound: bool,
}

impl Default for ReferenceOptions {
    fn default() -> Self {
        Self {
            ellipse_sides: 32,
            slack_m: 1e-6,
            certify_lower_bound: false,
        }
    }
}

/// Why no reference path is returned.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ReferenceError {
    /// A coordinate of the start, the goal or the area is NaN or infinite.
    #[error("{what} must be finite, got {value}")]
    NotFinite {
        /// Which quantity.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// An option breaks its rule.
    #[error("invalid reference option {name}: {reason}")]
    InvalidOption {
        /// The option's name.
        name: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// The area is empty (min above max).
    #[error("the area is empty")]
    EmptyArea,
    /// The start lies outside the area.
    #[error("the start lies outside the area")]
    StartOutsideArea,
    /// The goal lies outside the area.
    #[error("the goal lies outside the area")]
    GoalOutsideArea,
    /// The start lies inside a threat.
    #[error("the start lies inside a threat")]
    StartInThreat,
    /// The goal lies inside a threat.
    #[error("the goal lies inside a threat")]
    GoalInThreat,
    /// No threat-free path joins start and goal inside the area (also when the only
    /// passages are narrower than twice the slack).
    #[error("no threat-free path joins start and goal inside the area")]
    Disconnected,
    /// Only the inscribed ellipse polygons let a path through: a finer
    /// [`ReferenceOptions::ellipse_sides`] may find a certified one.
    #[error(
        "no certified path with these ellipse polygons; the optimum is at least {lower_bound_m:.1} m"
    )]
    NoCertifiedPath {
        /// The lower bound on the optimum's length, metres.
        lower_bound_m: f64,
    },
    /// A surrogate polygon could not be built (degenerate ellipse polygon).
    #[error("a surrogate obstacle could not be built")]
    Geom(#[from] GeomError),
}

/// Work counters of one reference plan (both runs added).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ReferenceStats {
    /// Discs (circles, rounded corners, ellipse-polygon corners) in the upper run.
    pub discs: usize,
    /// Discs whose tangents were generated.
    pub discs_entered: usize,
    /// Graph nodes created.
    pub nodes: usize,
    /// Edges checked exactly against the threats.
    pub edges_checked: usize,
}

/// The reference path and its bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferencePath {
    /// Length of [`ReferencePath::primitives`], metres: an upper bound on the optimum
    /// (exact, up to the slack, when [`ReferencePath::exact`]).
    pub length_m: f64,
    /// A lower bound on the optimum, metres: the inscribed run's length when the field has
    /// ellipses (or [`ReferenceOptions::certify_lower_bound`] is set), else `length_m`.
    pub lower_bound_m: f64,
    /// The field has no ellipse: the path is the exact optimum (up to the slack).
    pub exact: bool,
    /// The path, start to goal: tangent segments and arcs, threat free for the field.
    pub primitives: Vec<Primitive>,
    /// Start position.
    pub start: Point2,
    /// Goal position.
    pub goal: Point2,
    /// Work counters.
    pub stats: ReferenceStats,
}

impl ReferencePath {
    /// `length_m - lower_bound_m`, metres.
    pub fn gap_m(&self) -> f64 {
        self.length_m - self.lower_bound_m
    }

    /// Waypoints for the Dubins stage: the start, every tangent point (segment ends), the
    /// midpoint of every arc (so that a chain through them turns the way the path does)
    /// and the goal, without consecutive repeats. The polyline through them cuts the arcs'
    /// corners: it is a route to smooth, not a certified path (see
    /// [`ReferencePath::circumscribed_polyline`]).
    pub fn waypoints(&self) -> Vec<Point2> {
        let mut out = vec![self.start];
        let add = |p: Point2, out: &mut Vec<Point2>| {
            if out.last() != Some(&p) {
                out.push(p);
            }
        };
        for prim in &self.primitives {
            match prim {
                Primitive::Segment(s) => {
                    add(s.start, &mut out);
                    add(s.end, &mut out);
                }
                Primitive::Arc(a) => {
                    add(a.start_point(), &mut out);
                    if a.sweep_rad.abs() > 1e-9 {
                        add(
                            a.point_at_angle(a.start_angle_rad + 0.5 * a.sweep_rad),
                            &mut out,
                        );
                    }
                    add(a.end_point(), &mut out);
                }
            }
        }
        add(self.goal, &mut out);
        out
    }

    /// A polyline that replaces every arc by the polygon circumscribed about it, pieces of
    /// at most `max_piece_rad` (clamped to [1e-3, pi/2]): it stays outside every arc's
    /// disc, and sticks out of it by at most `r (1 / cos(max_piece_rad / 2) - 1)`.
    pub fn circumscribed_polyline(&self, max_piece_rad: f64) -> Vec<Point2> {
        let max_piece = max_piece_rad.clamp(1e-3, core::f64::consts::FRAC_PI_2);
        let mut out = vec![self.start];
        for prim in &self.primitives {
            match prim {
                Primitive::Segment(s) => out.push(s.end),
                Primitive::Arc(a) => {
                    let pieces = (a.sweep_rad.abs() / max_piece).ceil().max(1.0);
                    let step = a.sweep_rad / pieces;
                    let reach = a.radius_m / (0.5 * step).cos();
                    for k in 0..pieces as usize {
                        let mid = a.start_angle_rad + step * (k as f64 + 0.5);
                        out.push(a.center + sead_geom::Vec2::from_angle(mid) * reach);
                    }
                    out.push(a.end_point());
                }
            }
        }
        if out.last() != Some(&self.goal) {
            out.push(self.goal);
        }
        out.dedup();
        out
    }
}

fn finite(what: &'static str, value: f64) -> Result<(), ReferenceError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ReferenceError::NotFinite { what, value })
    }
}

fn validate(
    start: Point2,
    goal: Point2,
    area: &Aabb,
    opts: &ReferenceOptions,
) -> Result<(), ReferenceError> {
    finite("start.x", start.x)?;
    finite("start.y", start.y)?;
    finite("goal.x", goal.x)?;
    finite("goal.y", goal.y)?;
    for (what, v) in [
        ("area.min.x", area.min.x),
        ("area.min.y", area.min.y),
        ("area.max.x", area.max.x),
        ("area.max.y", area.max.y),
    ] {
        finite(what, v)?;
    }
    if !(3..=1 << 16).contains(&opts.ellipse_sides) {
        return Err(ReferenceError::InvalidOption {
            name: "ellipse_sides",
            reason: format!("must be in 3..=65536, got {}", opts.ellipse_sides),
        });
    }
    if !(opts.slack_m > 0.0 && opts.slack_m <= 1.0) {
        return Err(ReferenceError::InvalidOption {
            name: "slack_m",
            reason: format!("must be in (0, 1] m, got {} m", opts.slack_m),
        });
    }
    if area.min.x > area.max.x || area.min.y > area.max.y {
        return Err(ReferenceError::EmptyArea);
    }
    if !area.contains(start) {
        return Err(ReferenceError::StartOutsideArea);
    }
    if !area.contains(goal) {
        return Err(ReferenceError::GoalOutsideArea);
    }
    Ok(())
}

/// First bound of the upper search: the straight line plus 2 % (and 1 m), which most
/// fields' optimum stays below (the paper field's by 0.4 %, 2 000 random threats' by 1.8 %).
fn first_upper_bound_m(start: Point2, goal: Point2) -> f64 {
    let straight = start.distance(goal);
    straight * 1.02 + 1.0
}

/// The searches over the surrogate of `field` on `side`, the first below `first_bound_m`:
/// the primitives (`None`: no path), the counters and the number of discs.
fn run(
    field: &ThreatField,
    side: Side,
    start: Point2,
    goal: Point2,
    area: Aabb,
    opts: &ReferenceOptions,
    first_bound_m: f64,
) -> Result<(Option<Vec<Primitive>>, SearchCounters, usize), ReferenceError> {
    let sur = Surrogate::build(field.threats(), side, opts.ellipse_sides, opts.slack_m)?;
    let checks = ThreatField::new(sur.threats.clone());
    let discs = sur.discs.len();
    let found = search::shortest(&sur, &checks, area, start, goal, first_bound_m);
    Ok((found.primitives, found.counters, discs))
}

fn length_of(prims: &[Primitive]) -> f64 {
    prims.iter().map(Primitive::length_m).sum()
}

/// The shortest threat-free path from `start` to `goal` around the threats of `field`
/// (with their margins), inside the closed box `area`: see the [module docs](self) for
/// the algorithm and what "shortest" guarantees.
///
/// # Errors
/// [`ReferenceError`]: bad input, start or goal outside the area or inside a threat, no
/// path ([`ReferenceError::Disconnected`]), or no certified path at this ellipse
/// refinement ([`ReferenceError::NoCertifiedPath`]).
pub fn shortest_path(
    field: &ThreatField,
    start: Point2,
    goal: Point2,
    area: Aabb,
    opts: &ReferenceOptions,
) -> Result<ReferencePath, ReferenceError> {
    validate(start, goal, &area, opts)?;
    if field.contains(start) {
        return Err(ReferenceError::StartInThreat);
    }
    if field.contains(goal) {
        return Err(ReferenceError::GoalInThreat);
    }
    let has_ellipse = field
        .threats()
        .iter()
        .any(|t| t.kind() == ThreatKind::Ellipse);
    let (upper, upper_counters, discs) = run(
        field,
        Side::Outer,
        start,
        goal,
        area,
        opts,
        first_upper_bound_m(start, goal),
    )?;
    let mut counters = upper_counters;
    let lower = if has_ellipse || opts.certify_lower_bound || upper.is_none() {
        // The inner obstacles lie inside the outer ones: the inner optimum is at most the
        // upper length, so a bound just above it is the first try.
        let first = match &upper {
            Some(p) => length_of(p) * (1.0 + 1e-9) + 1e-6,
            None => first_upper_bound_m(start, goal),
        };
        let (lower, lower_counters, _) = run(field, Side::Inner, start, goal, area, opts, first)?;
        counters.add(lower_counters);
        lower
    } else {
        None
    };
    let Some(upper) = upper else {
        return Err(match lower {
            Some(l) => ReferenceError::NoCertifiedPath {
                lower_bound_m: length_of(&l),
            },
            None => ReferenceError::Disconnected,
        });
    };
    let length_m = length_of(&upper);
    let stats = ReferenceStats {
        discs,
        discs_entered: counters.discs_entered,
        nodes: counters.nodes,
        edges_checked: counters.edges_checked,
    };
    let lower_bound_m = match &lower {
        Some(l) => length_of(l),
        None => length_m,
    };
    Ok(ReferencePath {
        length_m,
        lower_bound_m,
        exact: !has_ellipse,
        primitives: upper,
        start,
        goal,
        stats,
    })
}
