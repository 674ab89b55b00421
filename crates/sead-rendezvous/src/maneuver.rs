//! Path control: circling loops (paper Sec. 5.2.2) and Nelder-Mead detours (Sec. 5.2.3),
//! on any [`FlightPath`], and fixed-length Dubins paths built from them.

use core::f64::consts::TAU;

use rand::Rng;
use sead_dubins::DubinsPath;
use sead_geom::{Arc, Pose2, Primitive, ThreatField};
use sead_swarm::{NelderMeadParams, StopRules};
use serde::{Deserialize, Serialize};

use crate::{FlightPath, RendezvousError};

/// How a path was lengthened.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum PathChange {
    /// Unchanged.
    None,
    /// `loops` full circles of radius `radius_m` inserted at arc length `at_m`, tangent to
    /// the path there (paper Sec. 5.2.2).
    Loops {
        /// Number of full turns (k_c).
        loops: u32,
        /// Arc length of the loop point on the original path, metres.
        at_m: f64,
        /// Loop radius, metres.
        radius_m: f64,
        /// Turning sense of the loop: counter-clockwise (left) when true.
        counter_clockwise: bool,
    },
    /// The section `[b1_m, b2_m]` of the original path replaced by the two Dubins paths
    /// B1 -> B -> B2 (paper Sec. 5.2.3).
    Detour {
        /// Arc length of B1 on the original path, metres.
        b1_m: f64,
        /// Arc length of B2 on the original path, metres.
        b2_m: f64,
        /// The detour pose B.
        pose_b: Pose2,
        /// Length added to the path, metres.
        extra_length_m: f64,
    },
}

/// A lengthened path and how it was found.
#[derive(Clone, Debug, PartialEq)]
pub struct Lengthened {
    /// The new path.
    pub path: FlightPath,
    /// What was changed.
    pub change: PathChange,
    /// Candidates tried (loop points, or detour sections with their simplex start); 1 when
    /// the first succeeded, 0 when nothing was needed.
    pub tries: u32,
    /// Candidates rejected because their exact geometry entered a threat.
    pub blocked: u32,
}

impl Lengthened {
    /// Length added to the original path, metres.
    pub fn added_m(&self, original: &FlightPath) -> f64 {
        self.path.length_m() - original.length_m()
    }
}

/// Settings of the detour search (paper Sec. 5.2.3, Eqs. 26-33).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DetourParams {
    /// Candidates (B1, B2, simplex start) of each kind tried before giving up: this many
    /// bumps of the paper's size, then as many low bumps and weaves (twice this in all).
    pub max_tries: u32,
    /// Nelder-Mead convergence threshold epsilon on the spread of Eq. (26) costs, square
    /// metres (paper: 0.001).
    pub nm_tolerance: f64,
    /// Cost evaluations per simplex run.
    pub nm_max_evaluations: u64,
    /// Largest accepted |added length - wanted|, metres, after the 1-D polish.
    pub length_tolerance_m: f64,
}

impl Default for DetourParams {
    fn default() -> Self {
        Self {
            max_tries: 64,
            nm_tolerance: 1e-3,
            nm_max_evaluations: 4000,
            length_tolerance_m: 1e-6,
        }
    }
}

impl DetourParams {
    /// # Errors
    /// [`RendezvousError::InvalidParameter`] for a zero budget or a tolerance that is not
    /// positive and finite.
    pub fn check(&self) -> Result<(), RendezvousError> {
        let bad = |name, reason: &str| {
            Err(RendezvousError::InvalidParameter {
                name,
                reason: reason.to_owned(),
            })
        };
        if self.max_tries == 0 {
            return bad("detour.max_tries", "must be at least 1");
        }
        if self.nm_max_evaluations < 8 {
            return bad("detour.nm_max_evaluations", "must be at least 8");
        }
        if !(self.nm_tolerance.is_finite() && self.nm_tolerance > 0.0) {
            return bad("detour.nm_tolerance", "must be positive and finite");
        }
        if !(self.length_tolerance_m.is_finite() && self.length_tolerance_m > 0.0) {
            return bad("detour.length_tolerance_m", "must be positive and finite");
        }
        Ok(())
    }
}

fn check_radius(loops: u32, radius_m: f64) -> Result<(), RendezvousError> {
    if loops == 0 || !(radius_m.is_finite() && radius_m > 0.0) {
        return Err(RendezvousError::BadLoop { loops, radius_m });
    }
    Ok(())
}

fn check_extra(extra_m: f64) -> Result<(), RendezvousError> {
    if !(extra_m.is_finite() && extra_m >= 0.0) {
        return Err(RendezvousError::BadLength {
            what: "extra length",
            value_m: extra_m,
        });
    }
    Ok(())
}

/// The path with `loops` full circles of radius `radius_m` inserted at arc length `at_m`,
/// tangent to the path there, turning counter-clockwise when `counter_clockwise`.
///
/// The loop starts and ends at the pose of the path at `at_m`, so the path stays G1 and
/// exactly `2 pi radius_m` per loop is added.
///
/// # Errors
/// [`RendezvousError::BadLoop`], [`RendezvousError::OutsidePath`].
pub fn loops_at(
    path: &FlightPath,
    at_m: f64,
    loops: u32,
    radius_m: f64,
    counter_clockwise: bool,
) -> Result<FlightPath, RendezvousError> {
    check_radius(loops, radius_m)?;
    let total = path.length_m();
    if !(0.0..=total).contains(&at_m) {
        return Err(RendezvousError::OutsidePath {
            s_m: at_m,
            length_m: total,
        });
    }
    let pose = path.pose_at(at_m);
    let arc = Arc::from_pose(
        pose,
        radius_m,
        counter_clockwise,
        TAU * radius_m * f64::from(loops),
    );
    let mut pieces = path.slice(0.0, at_m);
    pieces.push(Primitive::Arc(arc));
    pieces.extend(path.slice(at_m, total));
    FlightPath::new(pieces)
}

/// One full loop circle at `pose`, the set every k-loop circle covers.
fn loop_circle(pose: Pose2, radius_m: f64, counter_clockwise: bool) -> Primitive {
    Primitive::Arc(Arc::from_pose(
        pose,
        radius_m,
        counter_clockwise,
        TAU * radius_m,
    ))
}

/// Circling maneuver (paper Sec. 5.2.2, Eq. 25, Algorithm 3 steps 6-8): `loops` full circles
/// of radius `radius_m` at a loop point drawn uniformly on the path with `rng`, such that the
/// whole loop circle clears every threat of `field` (checked exactly on the arc, not at
/// sample points, where the paper's ATPP checks points).
///
/// The circle is tangent to the path at the loop point. Its sense is the path's turning
/// sense when the point lies on an arc, else drawn with `rng`; when that circle is blocked
/// the other sense is tried at the same point before a new point is drawn.
///
/// # Errors
/// [`RendezvousError::BadLoop`], and [`RendezvousError::NoLoopPoint`] (with an empty
/// `uav_id`) when `max_tries` points all fail.
pub fn insert_loops<R: Rng + ?Sized>(
    path: &FlightPath,
    loops: u32,
    radius_m: f64,
    field: &ThreatField,
    max_tries: u32,
    rng: &mut R,
) -> Result<Lengthened, RendezvousError> {
    check_radius(loops, radius_m)?;
    let total = path.length_m();
    let mut blocked = 0;
    for tries in 1..=max_tries {
        let at_m = rng.random::<f64>() * total;
        let pose = path.pose_at(at_m);
        let first = match path.primitive_at(at_m) {
            Primitive::Arc(a) => a.is_counter_clockwise(),
            Primitive::Segment(_) => rng.random_bool(0.5),
        };
        for counter_clockwise in [first, !first] {
            if field.intersects(&loop_circle(pose, radius_m, counter_clockwise)) {
                blocked += 1;
                continue;
            }
            let new_path = loops_at(path, at_m, loops, radius_m, counter_clockwise)?;
            return Ok(Lengthened {
                path: new_path,
                change: PathChange::Loops {
                    loops,
                    at_m,
                    radius_m,
                    counter_clockwise,
                },
                tries,
                blocked,
            });
        }
    }
    Err(RendezvousError::NoLoopPoint {
        uav_id: String::new(),
        loops,
        radius_m,
        tries: max_tries,
    })
}

/// Length of dub(B1, B) + dub(B, B2), metres, or `None` when a pose is degenerate.
fn via_length_m(b1: Pose2, b: Pose2, b2: Pose2, radius_m: f64) -> Option<f64> {
    let l1 = DubinsPath::shortest(b1, b, radius_m).ok()?.length_m();
    let l2 = DubinsPath::shortest(b, b2, radius_m).ok()?.length_m();
    Some(l1 + l2)
}

/// One detour candidate's geometry: the section, and the pose B that solves Eq. (26).
struct DetourCandidate {
    b1_m: f64,
    b2_m: f64,
    pose_b: Pose2,
    residual_m: f64,
}

/// How a detour candidate's section and simplex start are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum CandidateKind {
    /// The paper's reading: a section of 2-4 times (dD + 2 r) and B beside its middle at
    /// 0.6-1.4 times the height of the isosceles triangle of the wanted length, the path's
    /// heading kept (a bump to one side).
    Bump,
    /// Tried once the bumps have all failed, for paths that skim threats on both sides: any
    /// section from about `1.5 dD + 3 r` to the whole path, and either a low bump (0.15-0.6
    /// times the triangle's height) or B on the path itself with its heading turned by
    /// 0.3-1.2 rad (a weave that swings to both sides by less than a bump's height).
    Low,
}

/// The detour search of one candidate section: Nelder-Mead on Eq. (26), then a 1-D
/// polish. Returns the pose and the final residual (added - wanted), metres.
fn solve_section<R: Rng + ?Sized>(
    path: &FlightPath,
    extra_m: f64,
    radius_m: f64,
    params: &DetourParams,
    kind: CandidateKind,
    rng: &mut R,
) -> Result<Option<DetourCandidate>, RendezvousError> {
    let total = path.length_m();
    // Section length: long enough for the bump to fit comfortably (paper Sec. 5.3: the
    // Dubins length between B1 and B2 "far greater" than the detour distance), at most the
    // whole path.
    let (lo, hi) = match kind {
        CandidateKind::Bump => {
            let lo = total.min(2.0 * extra_m + 4.0 * radius_m);
            (lo, total.min((4.0 * extra_m + 8.0 * radius_m).max(lo)))
        }
        CandidateKind::Low => (total.min(1.5 * extra_m + 3.0 * radius_m), total),
    };
    let section_m = lo + (hi - lo) * rng.random::<f64>();
    let b1_m = (total - section_m) * rng.random::<f64>();
    let b2_m = (b1_m + section_m).min(total);
    let section_m = b2_m - b1_m;
    let b1 = path.pose_at(b1_m);
    let b2 = path.pose_at(b2_m);
    let target_m = section_m + extra_m;

    // Start of the simplex: B "randomly selected around B1 and B2": the middle of the
    // section pushed sideways by the height of the isosceles triangle of the wanted length.
    let mid = path.pose_at(0.5 * (b1_m + b2_m));
    let half = 0.5 * section_m;
    let height = ((0.5 * target_m).powi(2) - half * half).max(0.0).sqrt();
    let side = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    let (scale, turn_rad) = match kind {
        CandidateKind::Bump => (0.6 + 0.8 * rng.random::<f64>(), 0.0),
        CandidateKind::Low if rng.random_bool(0.5) => (0.15 + 0.45 * rng.random::<f64>(), 0.0),
        CandidateKind::Low => (0.0, side * (0.3 + 0.9 * rng.random::<f64>())),
    };
    let offset_m = if scale > 0.0 {
        side * scale * height.max(radius_m * 0.1)
    } else {
        0.0
    };
    let start = mid.position + mid.direction().perp() * offset_m;
    let x0 = [start.x, start.y, mid.heading_rad + turn_rad];
    let step_m = (0.25 * height).max(0.05 * section_m).max(1.0);
    let steps = [step_m, step_m, 0.4];

    let cost = |x: &[f64]| -> f64 {
        let b = Pose2::new(x[0], x[1], x[2]);
        match via_length_m(b1, b, b2, radius_m) {
            Some(len) => (len - target_m).powi(2),
            None => 1e30,
        }
    };
    let nm = NelderMeadParams {
        tolerance: params.nm_tolerance,
        ..NelderMeadParams::default()
    }
    .check()?;
    let stop = StopRules {
        max_evaluations: Some(params.nm_max_evaluations),
        ..StopRules::default()
    };
    let run = nm.minimize(cost, &x0, &steps, &stop)?;
    if run.best_x.len() != 3 || !run.best_cost.is_finite() {
        return Ok(None);
    }
    let pose_b = Pose2::new(run.best_x[0], run.best_x[1], run.best_x[2]);
    let residual = |b: Pose2| via_length_m(b1, b, b2, radius_m).map(|l| l - target_m);
    let Some(r0) = residual(pose_b) else {
        return Ok(None);
    };
    let (pose_b, residual_m) = polish(pose_b, r0, target_m, &residual);
    Ok(Some(DetourCandidate {
        b1_m,
        b2_m,
        pose_b,
        residual_m,
    }))
}

/// Polish after the simplex: a bracketed bisection along B's lateral direction (heading
/// kept) on the signed residual, down to about 1e-9 m. Nelder-Mead with the paper's epsilon
/// stops at a residual of centimetres; this 1-D root-find makes the added length exact.
fn polish(
    pose_b: Pose2,
    r0: f64,
    scale_m: f64,
    residual: &dyn Fn(Pose2) -> Option<f64>,
) -> (Pose2, f64) {
    const GOAL_M: f64 = 1e-10;
    if r0.abs() <= GOAL_M {
        return (pose_b, r0);
    }
    let normal = pose_b.direction().perp();
    let at = |t: f64| Pose2::at(pose_b.position + normal * t, pose_b.heading_rad);
    // Find t with a residual of the other sign, nearest first.
    let mut bracket = None;
    let mut d = (r0.abs() * 0.25).max(1e-6);
    while d <= scale_m.max(1.0) && bracket.is_none() {
        for t in [d, -d] {
            if let Some(r) = residual(at(t))
                && r.signum() != r0.signum()
            {
                bracket = Some((t, r));
                break;
            }
        }
        d *= 2.0;
    }
    let Some((t_other, r_other)) = bracket else {
        return (pose_b, r0);
    };
    let (mut t_a, mut r_a) = (0.0_f64, r0);
    let (mut t_b, mut r_b) = (t_other, r_other);
    for _ in 0..200 {
        let t_m = 0.5 * (t_a + t_b);
        let Some(r_m) = residual(at(t_m)) else {
            break;
        };
        if r_m.abs() <= GOAL_M || (t_b - t_a).abs() < 1e-13 {
            return (at(t_m), r_m);
        }
        if r_m.signum() == r_a.signum() {
            (t_a, r_a) = (t_m, r_m);
        } else {
            (t_b, r_b) = (t_m, r_m);
        }
    }
    if r_a.abs() <= r_b.abs() {
        (at(t_a), r_a)
    } else {
        (at(t_b), r_b)
    }
}

/// Detouring maneuver (paper Sec. 5.2.3, Eqs. 26-33, Algorithm 3 steps 9-11): replaces a
/// section `[b1, b2]` of the path, drawn with `rng`, by dub(B1, B) + dub(B, B2) at
/// `radius_m`, where the pose B minimises Eq. (26),
/// `(dub(B1, B) + dub(B, B2) - len(B1..B2) - extra_m)^2`, by Nelder-Mead (sead-swarm), then
/// a 1-D polish so the added length is `extra_m` within `params.length_tolerance_m`.
///
/// `len(B1..B2)` is the length of the original path's section (for a single Dubins path
/// this equals dub(B1, B2), its sub-paths being shortest too); using it makes the whole
/// path exactly `extra_m` longer even when the section spans several chain legs.
/// The new pieces are checked exactly against `field` (the paper's Step 8 checks points);
/// a blocked or imprecise candidate is replaced by a new section and simplex start:
/// `params.max_tries` bumps of the paper's size beside the section's middle, then (beyond
/// the paper, for paths that skim threats on both sides) as many candidates over any
/// section from about `1.5 extra_m + 3 radius_m` to the whole path whose simplex starts at a
/// low bump or on the path with B's heading turned (a weave to both sides).
///
/// # Errors
/// [`RendezvousError::BadLength`], [`RendezvousError::InvalidParameter`],
/// [`RendezvousError::NoDetour`] (with an empty `uav_id`) when all `2 params.max_tries`
/// candidates fail, and the simplex's own errors.
pub fn insert_detour<R: Rng + ?Sized>(
    path: &FlightPath,
    extra_m: f64,
    radius_m: f64,
    field: &ThreatField,
    params: &DetourParams,
    rng: &mut R,
) -> Result<Lengthened, RendezvousError> {
    check_extra(extra_m)?;
    check_radius(1, radius_m)?;
    params.check()?;
    let total = path.length_m();
    let mut blocked = 0;
    let mut best_residual_m = f64::INFINITY;
    // The paper's bumps first (so a detour they find is the same as before the low
    // candidates existed), then as many low bumps and weaves.
    let kinds = std::iter::repeat_n(CandidateKind::Bump, params.max_tries as usize).chain(
        std::iter::repeat_n(CandidateKind::Low, params.max_tries as usize),
    );
    for (tries, kind) in (1..).zip(kinds) {
        let Some(c) = solve_section(path, extra_m, radius_m, params, kind, rng)? else {
            continue;
        };
        best_residual_m = best_residual_m.min(c.residual_m.abs());
        if c.residual_m.abs() > params.length_tolerance_m {
            continue;
        }
        let b1 = path.pose_at(c.b1_m);
        let b2 = path.pose_at(c.b2_m);
        let first = DubinsPath::shortest(b1, c.pose_b, radius_m)?;
        let second = DubinsPath::shortest(c.pose_b, b2, radius_m)?;
        let new_pieces: Vec<Primitive> = first
            .primitives()
            .into_iter()
            .chain(second.primitives())
            .collect();
        if new_pieces.iter().any(|p| field.intersects(p)) {
            blocked += 1;
            continue;
        }
        let mut pieces = path.slice(0.0, c.b1_m);
        pieces.extend(new_pieces);
        pieces.extend(path.slice(c.b2_m, total));
        let Ok(new_path) = FlightPath::new(pieces) else {
            continue;
        };
        let extra_length_m = new_path.length_m() - total;
        if (extra_length_m - extra_m).abs() > params.length_tolerance_m {
            best_residual_m = best_residual_m.min((extra_length_m - extra_m).abs());
            continue;
        }
        return Ok(Lengthened {
            path: new_path,
            change: PathChange::Detour {
                b1_m: c.b1_m,
                b2_m: c.b2_m,
                pose_b: c.pose_b,
                extra_length_m,
            },
            tries,
            blocked,
        });
    }
    Err(RendezvousError::NoDetour {
        uav_id: String::new(),
        extra_m,
        tries: params.max_tries.saturating_mul(2),
        blocked,
        best_residual_m,
    })
}

/// Lengthens `path` by exactly `extra_m` with turns no tighter than `radius_m`
/// (beyond the paper): nothing for `extra_m` below `length_tolerance_m`; for
/// `extra_m >= 2 pi radius_m`, `k = floor(extra_m / (2 pi radius_m))` loops of radius
/// `extra_m / (2 pi k) >= radius_m` (exact by construction); otherwise one detour.
///
/// # Errors
/// As [`insert_loops`] and [`insert_detour`].
pub fn lengthen<R: Rng + ?Sized>(
    path: &FlightPath,
    extra_m: f64,
    radius_m: f64,
    field: &ThreatField,
    params: &DetourParams,
    loop_tries: u32,
    rng: &mut R,
) -> Result<Lengthened, RendezvousError> {
    check_extra(extra_m)?;
    check_radius(1, radius_m)?;
    if extra_m <= params.length_tolerance_m {
        return Ok(Lengthened {
            path: path.clone(),
            change: PathChange::None,
            tries: 0,
            blocked: 0,
        });
    }
    let per_loop = TAU * radius_m;
    if extra_m >= per_loop {
        let k = (extra_m / per_loop).floor();
        let loops = u32::try_from(k as u64).unwrap_or(u32::MAX);
        let r = extra_m / (TAU * f64::from(loops));
        return insert_loops(path, loops, r, field, loop_tries, rng);
    }
    insert_detour(path, extra_m, radius_m, field, params, rng)
}

/// A Dubins path from `start` to `goal` at turn radius `radius_m` whose length is exactly
/// `length_m` (beyond the paper): the shortest path, lengthened by [`lengthen`].
///
/// Lengths of at least `shortest + 2 pi radius_m` always succeed (loops). Shorter extras
/// use a detour, which needs room: for poses closer than about `4 radius_m` some lengths
/// are not reachable by B1 -> B -> B2 (the added length jumps to about `2 pi radius_m`), and
/// the answer is then [`RendezvousError::NoDetour`].
///
/// # Errors
/// [`RendezvousError::ShorterThanShortest`], the Dubins errors, and those of [`lengthen`].
///
/// ```
/// use sead_geom::{Pose2, ThreatField};
/// use sead_rendezvous::{fixed_length_dubins, DetourParams};
/// let field = ThreatField::new(vec![]);
/// let mut rng = sead_rendezvous::rng_from_seed(7);
/// let start = Pose2::new(1000.0, 1000.0, core::f64::consts::FRAC_PI_2);
/// let goal = Pose2::new(3000.0, 3000.0, -core::f64::consts::FRAC_PI_4);
/// let p = fixed_length_dubins(start, goal, 300.0, 3832.8, &field, &DetourParams::default(), &mut rng)
///     .unwrap();
/// assert!((p.path.length_m() - 3832.8).abs() < 1e-6);
/// ```
pub fn fixed_length_dubins<R: Rng + ?Sized>(
    start: Pose2,
    goal: Pose2,
    radius_m: f64,
    length_m: f64,
    field: &ThreatField,
    params: &DetourParams,
    rng: &mut R,
) -> Result<Lengthened, RendezvousError> {
    if !length_m.is_finite() {
        return Err(RendezvousError::BadLength {
            what: "path length",
            value_m: length_m,
        });
    }
    let shortest = DubinsPath::shortest(start, goal, radius_m)?;
    let shortest_m = shortest.length_m();
    if length_m < shortest_m - params.length_tolerance_m {
        return Err(RendezvousError::ShorterThanShortest {
            required_m: length_m,
            shortest_m,
        });
    }
    let path = FlightPath::new(shortest.primitives())?;
    let extra_m = (length_m - path.length_m()).max(0.0);
    lengthen(&path, extra_m, radius_m, field, params, 256, rng)
}

#[cfg(test)]
mod tests {
    use sead_geom::{Point2, Segment, ThreatSpec};

    use super::*;

    fn straight(len_m: f64) -> FlightPath {
        FlightPath::new(vec![
            Segment::new(Point2::new(0.0, 0.0), Point2::new(len_m, 0.0)).into(),
        ])
        .unwrap()
    }

    #[test]
    fn loop_on_an_arc_follows_its_turning_sense_and_adds_2_pi_r() {
        let arc = Arc::from_pose(Pose2::new(0.0, 0.0, 0.0), 500.0, false, 2000.0);
        let path = FlightPath::new(vec![arc.into()]).unwrap();
        let field = ThreatField::new(vec![]);
        let l = insert_loops(&path, 2, 500.0, &field, 5, &mut crate::rng_from_seed(4)).unwrap();
        let PathChange::Loops {
            counter_clockwise, ..
        } = l.change
        else {
            panic!("no loop");
        };
        assert!(!counter_clockwise);
        assert!((l.added_m(&path) - 2.0 * TAU * 500.0).abs() < 1e-9);
        assert!(
            l.path
                .end_pose()
                .position
                .distance(path.end_pose().position)
                < 1e-9
        );
    }

    /// Two 5 m discs touch every loop circle of radius 1 km of a 100 m path, but lie between
    /// the 36 points a sampled check at 10 degree steps would test.
    #[test]
    fn loop_check_is_exact_not_sampled() {
        let path = straight(100.0);
        let specs = [
            ThreatSpec::Circle {
                center_m: [50.0, 2000.0],
                radius_m: 5.0,
            },
            ThreatSpec::Circle {
                center_m: [50.0, -2000.0],
                radius_m: 5.0,
            },
        ];
        let field = ThreatField::from_specs(&specs, 0.0).unwrap();
        let mut rng = crate::rng_from_seed(1);
        let err = insert_loops(&path, 1, 1000.0, &field, 20, &mut rng).unwrap_err();
        assert!(matches!(
            err,
            RendezvousError::NoLoopPoint { tries: 20, .. }
        ));
        // A 36-point sample of one such circle sees nothing.
        let circle = Arc::from_pose(Pose2::new(10.0, 0.0, 0.0), 1000.0, true, TAU * 1000.0);
        assert!(
            (0..36).all(|i| !field.contains(circle.point_at(TAU * 1000.0 * f64::from(i) / 36.0)))
        );
    }

    #[test]
    fn lengthen_uses_loops_no_tighter_than_r_for_long_extras() {
        let path = straight(5000.0);
        let field = ThreatField::new(vec![]);
        let extra = 2.5 * TAU * 300.0;
        let l = lengthen(
            &path,
            extra,
            300.0,
            &field,
            &DetourParams::default(),
            10,
            &mut crate::rng_from_seed(2),
        )
        .unwrap();
        let PathChange::Loops {
            loops, radius_m, ..
        } = l.change
        else {
            panic!("expected loops");
        };
        assert_eq!(loops, 2);
        assert!(radius_m >= 300.0);
        assert!((l.added_m(&path) - extra).abs() < 1e-9);
    }

    #[test]
    fn detour_polish_hits_the_length_far_below_the_simplex_tolerance() {
        let path = straight(6000.0);
        let field = ThreatField::new(vec![]);
        let params = DetourParams {
            nm_tolerance: 10.0, // a loose simplex: the polish does the rest
            ..DetourParams::default()
        };
        let l = insert_detour(
            &path,
            350.0,
            400.0,
            &field,
            &params,
            &mut crate::rng_from_seed(5),
        )
        .unwrap();
        assert!(
            (l.added_m(&path) - 350.0).abs() < 1e-8,
            "{}",
            l.added_m(&path) - 350.0
        );
    }

    #[test]
    fn bad_requests_are_typed_errors() {
        let path = straight(100.0);
        let field = ThreatField::new(vec![]);
        let mut rng = crate::rng_from_seed(1);
        assert!(matches!(
            insert_loops(&path, 0, 10.0, &field, 5, &mut rng),
            Err(RendezvousError::BadLoop { .. })
        ));
        assert!(matches!(
            insert_detour(
                &path,
                -1.0,
                10.0,
                &field,
                &DetourParams::default(),
                &mut rng
            ),
            Err(RendezvousError::BadLength { .. })
        ));
        assert!(matches!(
            loops_at(&path, 200.0, 1, 10.0, true),
            Err(RendezvousError::OutsidePath { .. })
        ));
        let start = Pose2::new(0.0, 0.0, 0.0);
        let goal = Pose2::new(1000.0, 0.0, 0.0);
        assert!(matches!(
            fixed_length_dubins(
                start,
                goal,
                100.0,
                900.0,
                &field,
                &DetourParams::default(),
                &mut rng
            ),
            Err(RendezvousError::ShorterThanShortest { .. })
        ));
    }
}
