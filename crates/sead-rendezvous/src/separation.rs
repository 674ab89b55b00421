//! Separation between UAVs: the certified closest approach of two timed flights, and the
//! conflict resolution that changes speed profiles without changing any arrival time.
//!
//! **Closest approach.** A flight is a [`FlightPath`] (segments and arcs) flown with a
//! piecewise-constant [`SpeedProfile`] from a start time. The common time axis of two
//! flights is split at every primitive and speed breakpoint of both; on each interval both
//! UAVs fly one primitive at one speed. The relative position `r(t)` is then linear plus a
//! curvature term bounded by `A = v_a^2 / R_a + v_b^2 / R_b` (0 on a segment), so on an
//! interval of half-width `h` around `m`
//! `|r(t)| >= min_{|tau| <= h} |r(m) + r'(m) tau| - A h^2 / 2`, the first term in closed
//! form. Intervals are bisected until that lower bound is within
//! [`CLOSEST_APPROACH_TOLERANCE_M`] of the best distance found (segment against segment:
//! `A = 0`, exact at once). The answer is an attained distance (`distance_m`, at a time and
//! two points) and a certified lower bound (`lower_bound_m >= distance_m - tolerance`; lower
//! still if the refinement budget [`MAX_REFINEMENTS`] ran out, never higher than the truth).
//!
//! **Resolution** ([`separate`]). While some pair's lower bound is below the separation, the
//! closest such pair is taken and one of its UAVs (the later in order first) is given a
//! two-speed profile: the first fraction `j / split_steps` of its path at `v1`, the rest at
//! the speed that keeps its arrival time, both within `[v_min, v_max]` and slow enough for
//! every arc of its path (`r >= v / omega`). Candidates are tried in a fixed order (smallest
//! `|v1 - v|` first, then the split), and the first one that keeps this UAV separated from
//! every other is taken. Each accepted change fixes at least one conflict and breaks none, so
//! the search ends; a pair no candidate separates is reported as a [`Conflict`].
//!
//! **Holding loops** ([`separate_with_holding`]). A speed change only moves *where* two UAVs
//! meet along their paths; two UAVs flying one corridor head-on (or crossing close to their
//! rendezvous points) meet whatever their speeds. When no two-speed profile separates a pair,
//! the UAV of the pair with more slack (the larger `T v_max - D`) is given a holding loop
//! instead of its rendezvous maneuver: its original path with a full circle (radius `>=
//! r_max`) inserted at one of a grid of points, clear of its threats, flown at one speed or
//! at two, always arriving at its target time (see [`crate::holding`]). The candidate is
//! accepted under the same rule: it keeps this UAV separated from every other UAV, checked
//! exactly with [`closest_approach`].
//!
//! The separation of a pair is [`SeparationParams::required_m`]: the default, or a per-pair
//! value (e.g. UAVs flying different altitude layers).

use std::collections::{BTreeMap, BTreeSet};

use sead_dubins::Airframe;
use sead_geom::{Point2, Primitive, Vec2};

use crate::holding::{self, HoldingSpace};
use crate::{FlightPath, PathChange, RendezvousError, Schedule, SpeedProfile};

/// Certified tolerance of [`closest_approach`], metres: the true closest distance lies in
/// `[distance_m - tolerance, distance_m]` (unless the budget ran out, see
/// [`Approach::lower_bound_m`]).
pub const CLOSEST_APPROACH_TOLERANCE_M: f64 = 1e-3;

/// Largest number of interval bisections of one [`closest_approach`] call; when it is
/// reached the remaining intervals contribute their (conservative) lower bounds.
pub const MAX_REFINEMENTS: usize = 1 << 20;

/// A UAV's flight in time: its path, its speed profile, and when it starts flying.
#[derive(Clone, Copy, Debug)]
pub struct TimedFlight<'a> {
    /// The path flown.
    pub path: &'a FlightPath,
    /// How fast, along the path.
    pub profile: &'a SpeedProfile,
    /// Take-off time, seconds.
    pub start_s: f64,
}

impl TimedFlight<'_> {
    /// Arrival time: take-off plus the profile's duration, seconds.
    pub fn arrival_s(&self) -> f64 {
        self.start_s + self.profile.duration_s()
    }

    /// Where the UAV is at time `t_s` (clamped to `[start, arrival]`).
    pub fn position_at(&self, t_s: f64) -> Point2 {
        let t = (t_s - self.start_s).max(0.0);
        self.path.pose_at(self.profile.distance_at_m(t)).position
    }
}

/// The closest approach of two flights while both fly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Approach {
    /// The smallest distance found, attained at `time_s`, metres.
    pub distance_m: f64,
    /// A certified lower bound of the true closest distance, metres (see the module docs).
    pub lower_bound_m: f64,
    /// When, seconds.
    pub time_s: f64,
    /// Where the first UAV is then.
    pub a_at: Point2,
    /// Where the second UAV is then.
    pub b_at: Point2,
}

/// One primitive flown at one speed over `[t0_s, t1_s]`.
#[derive(Clone, Copy, Debug)]
struct TimedPiece {
    t0_s: f64,
    t1_s: f64,
    prim: Primitive,
    /// Arc length within `prim` at `t0_s`, metres.
    s0_m: f64,
    speed_mps: f64,
    /// Bound of the acceleration: `v^2 / R` on an arc, 0 on a segment, m/s^2.
    accel_mps2: f64,
}

impl TimedPiece {
    fn arc_length_at(&self, t_s: f64) -> f64 {
        self.s0_m + self.speed_mps * (t_s - self.t0_s)
    }

    fn position(&self, t_s: f64) -> Point2 {
        self.prim.point_at(self.arc_length_at(t_s))
    }

    fn velocity(&self, t_s: f64) -> Vec2 {
        self.prim.pose_at(self.arc_length_at(t_s)).direction() * self.speed_mps
    }
}

/// The flight cut at every primitive and speed breakpoint.
fn timed_pieces(f: &TimedFlight<'_>) -> Vec<TimedPiece> {
    let prims = f.path.primitives();
    let sections = f.profile.sections();
    let mut out = Vec::with_capacity(prims.len() + sections.len());
    let (mut i, mut j) = (0, 0);
    let mut s_m = 0.0;
    let mut t_s = f.start_s;
    let mut prim_start_m = 0.0;
    let mut prim_end_m = prims.first().map_or(0.0, Primitive::length_m);
    let mut sec_end_m = sections.first().map_or(0.0, |s| s.length_m);
    while i < prims.len() && j < sections.len() {
        let end_m = prim_end_m.min(sec_end_m);
        let speed_mps = sections[j].speed_mps;
        if end_m > s_m && speed_mps > 0.0 {
            let t1_s = t_s + (end_m - s_m) / speed_mps;
            let accel_mps2 = match prims[i] {
                Primitive::Arc(a) => speed_mps * speed_mps / a.radius_m,
                Primitive::Segment(_) => 0.0,
            };
            out.push(TimedPiece {
                t0_s: t_s,
                t1_s,
                prim: prims[i],
                s0_m: s_m - prim_start_m,
                speed_mps,
                accel_mps2,
            });
            t_s = t1_s;
            s_m = end_m;
        }
        if prim_end_m <= end_m {
            i += 1;
            prim_start_m = prim_end_m;
            prim_end_m += prims.get(i).map_or(0.0, Primitive::length_m);
        }
        if sec_end_m <= end_m {
            j += 1;
            sec_end_m += sections.get(j).map_or(0.0, |s| s.length_m);
        }
    }
    out
}

/// The best distance found so far and the certified lower bound of what was pruned.
struct Search {
    best: Option<Approach>,
    pruned_lower_m: f64,
    budget: usize,
}

impl Search {
    fn best_m(&self) -> f64 {
        self.best.map_or(f64::INFINITY, |b| b.distance_m)
    }

    fn offer(&mut self, t_s: f64, a: Point2, b: Point2) {
        let d = a.distance(b);
        if d < self.best_m() {
            self.best = Some(Approach {
                distance_m: d,
                lower_bound_m: d,
                time_s: t_s,
                a_at: a,
                b_at: b,
            });
        }
    }

    /// Branch and bound over `[lo_s, hi_s]`, where `a` and `b` each fly one piece.
    fn interval(&mut self, a: &TimedPiece, b: &TimedPiece, lo_s: f64, hi_s: f64) {
        let accel = a.accel_mps2 + b.accel_mps2;
        let mut stack = vec![(lo_s, hi_s)];
        while let Some((lo, hi)) = stack.pop() {
            let m = 0.5 * (lo + hi);
            let h = 0.5 * (hi - lo);
            let r = a.position(m) - b.position(m);
            let w = a.velocity(m) - b.velocity(m);
            let ww = w.dot(w);
            let tau = if ww > 0.0 {
                (-r.dot(w) / ww).clamp(-h, h)
            } else {
                0.0
            };
            let linear_m = (r + w * tau).length();
            let t = (m + tau).clamp(lo, hi);
            self.offer(t, a.position(t), b.position(t));
            let lower_m = linear_m - 0.5 * accel * h * h;
            let settled = lower_m >= self.best_m() - CLOSEST_APPROACH_TOLERANCE_M;
            if settled || self.budget == 0 || h <= 0.0 {
                self.pruned_lower_m = self.pruned_lower_m.min(lower_m);
                continue;
            }
            self.budget -= 1;
            stack.push((lo, m));
            stack.push((m, hi));
        }
    }
}

/// The certified closest approach of two flights over the time both fly
/// (`[max(start), min(arrival)]`), or `None` when they are never airborne together.
///
/// ```
/// use sead_geom::{Point2, Primitive, Segment};
/// use sead_rendezvous::{FlightPath, SpeedProfile, TimedFlight, closest_approach};
/// let path = |a: (f64, f64), b: (f64, f64)| {
///     let seg = Segment::new(Point2::new(a.0, a.1), Point2::new(b.0, b.1));
///     FlightPath::new(vec![Primitive::Segment(seg)]).unwrap()
/// };
/// let (pa, pb) = (path((0.0, 0.0), (1000.0, 0.0)), path((500.0, -500.0), (500.0, 500.0)));
/// let v = SpeedProfile::constant(1000.0, 10.0);
/// let c = closest_approach(
///     &TimedFlight { path: &pa, profile: &v, start_s: 0.0 },
///     &TimedFlight { path: &pb, profile: &v, start_s: 0.0 },
/// )
/// .unwrap();
/// assert!(c.distance_m < 1e-9 && (c.time_s - 50.0).abs() < 1e-9);
/// ```
pub fn closest_approach(a: &TimedFlight<'_>, b: &TimedFlight<'_>) -> Option<Approach> {
    let pa = timed_pieces(a);
    let pb = timed_pieces(b);
    let mut search = Search {
        best: None,
        pruned_lower_m: f64::INFINITY,
        budget: MAX_REFINEMENTS,
    };
    let (mut i, mut j) = (0, 0);
    while i < pa.len() && j < pb.len() {
        let lo = pa[i].t0_s.max(pb[j].t0_s);
        let hi = pa[i].t1_s.min(pb[j].t1_s);
        if hi >= lo {
            search.interval(&pa[i], &pb[j], lo, hi);
        }
        if pa[i].t1_s <= pb[j].t1_s {
            i += 1;
        } else {
            j += 1;
        }
    }
    let mut best = search.best?;
    best.lower_bound_m = search.pruned_lower_m.min(best.distance_m);
    Some(best)
}

/// Settings of [`separate`].
#[derive(Clone, Debug, PartialEq)]
pub struct SeparationParams {
    /// The distance every pair must keep while both fly, metres (finite, >= 0), unless
    /// `pair_separation_m` gives the pair its own.
    pub separation_m: f64,
    /// Per-pair separations, metres (finite, >= 0), keyed by schedule indices `(a, b)`,
    /// `a < b` (default: none).
    pub pair_separation_m: BTreeMap<(usize, usize), f64>,
    /// Split points tried: fractions `1 / split_steps .. (split_steps - 1) / split_steps` of
    /// the path (default 8, >= 2).
    pub split_steps: u32,
    /// First-part speeds tried: `v_min + k (v_max - v_min) / speed_steps`, `k = 0..=steps`
    /// (default 16, >= 1).
    pub speed_steps: u32,
}

impl SeparationParams {
    /// The default search with separation `separation_m`.
    pub fn new(separation_m: f64) -> Self {
        Self {
            separation_m,
            pair_separation_m: BTreeMap::new(),
            split_steps: 8,
            speed_steps: 16,
        }
    }

    /// The separation pair `(a, b)` must keep (either order), metres.
    pub fn required_m(&self, a: usize, b: usize) -> f64 {
        let key = (a.min(b), a.max(b));
        self.pair_separation_m
            .get(&key)
            .copied()
            .unwrap_or(self.separation_m)
    }

    fn check(&self) -> Result<(), RendezvousError> {
        let bad = |name, reason: &str| {
            Err(RendezvousError::InvalidParameter {
                name,
                reason: reason.to_owned(),
            })
        };
        if !(self.separation_m.is_finite() && self.separation_m >= 0.0) {
            return bad("separation_m", "must be finite and >= 0");
        }
        if self
            .pair_separation_m
            .iter()
            .any(|(&(a, b), &d)| a >= b || !(d.is_finite() && d >= 0.0))
        {
            return bad(
                "pair_separation_m",
                "every pair must be (a, b) with a < b and a finite separation >= 0",
            );
        }
        if self.split_steps < 2 {
            return bad("split_steps", "must be at least 2");
        }
        if self.speed_steps < 1 {
            return bad("speed_steps", "must be at least 1");
        }
        Ok(())
    }
}

/// Two UAVs closer than the separation.
#[derive(Clone, Debug, PartialEq)]
pub struct Conflict {
    /// Index of the first UAV in the schedule.
    pub a: usize,
    /// Index of the second UAV (`a < b`).
    pub b: usize,
    /// Their closest approach.
    pub approach: Approach,
    /// The separation required, metres.
    pub separation_m: f64,
}

impl Conflict {
    /// By how much the certified distance falls short of the separation, metres.
    pub fn shortfall_m(&self) -> f64 {
        self.separation_m - self.approach.lower_bound_m
    }
}

/// What [`separate`] changed to resolve one conflict.
#[derive(Clone, Debug, PartialEq)]
pub struct Resolution {
    /// The conflict, as it was found.
    pub conflict: Conflict,
    /// Index of the UAV whose speed profile was changed.
    pub changed: usize,
    /// Arc length where its speed changes, metres.
    pub split_m: f64,
    /// Speed before the split, m/s.
    pub first_mps: f64,
    /// Speed after the split, m/s.
    pub second_mps: f64,
    /// The path change made with the profile: [`PathChange::None`] for a speed change alone,
    /// [`PathChange::Loops`] for a holding loop on the UAV's original path (which then
    /// replaces its rendezvous maneuver; see [`separate_with_holding`]).
    pub path_change: PathChange,
    /// The closest approach of the two UAVs afterwards, metres (certified lower bound).
    pub after_m: f64,
}

/// The result of [`separate`]: the changes made, and the conflicts left.
#[derive(Clone, Debug, PartialEq)]
pub struct SeparationOutcome {
    /// One entry per conflict resolved, in the order resolved.
    pub resolutions: Vec<Resolution>,
    /// The pairs still closer than the separation (none when every conflict was resolved).
    pub unresolved: Vec<Conflict>,
    /// The closest approach of every pair `(a, b)`, `a < b`, in order (U1-U2, U1-U3, ...,
    /// U2-U3, ...), after the changes; `None` for a pair never airborne together.
    pub approaches: Vec<(usize, usize, Option<Approach>)>,
}

/// The closest approach of every pair of `schedule`, in pair order.
pub fn pair_approaches(schedule: &Schedule) -> Vec<(usize, usize, Option<Approach>)> {
    let flights: Vec<TimedFlight<'_>> = schedule.uavs.iter().map(|u| u.timed_flight()).collect();
    let mut out = Vec::new();
    for a in 0..flights.len() {
        for b in a + 1..flights.len() {
            out.push((a, b, closest_approach(&flights[a], &flights[b])));
        }
    }
    out
}

/// Resolves separation conflicts in `schedule` by changing speed profiles (see the module
/// docs); every arrival time stays within rounding of its target. `airframes` are the UAVs'
/// in schedule order.
///
/// # Errors
/// [`RendezvousError::InvalidParameter`] for bad `params` or an airframe count that is not
/// the schedule's.
pub fn separate(
    schedule: &mut Schedule,
    airframes: &[Airframe],
    params: &SeparationParams,
) -> Result<SeparationOutcome, RendezvousError> {
    separate_with_holding(schedule, airframes, &[], params)
}

/// [`separate`], and where no speed profile separates a pair, a holding loop on the original
/// path of one of its UAVs (see the module docs). `holding` gives every UAV's original path
/// and threats in schedule order, or is empty (no loops: [`separate`]).
///
/// # Errors
/// [`RendezvousError::InvalidParameter`] for bad `params`, or an airframe or holding count
/// that is not the schedule's.
pub fn separate_with_holding(
    schedule: &mut Schedule,
    airframes: &[Airframe],
    holding: &[HoldingSpace<'_>],
    params: &SeparationParams,
) -> Result<SeparationOutcome, RendezvousError> {
    params.check()?;
    let n = schedule.uavs.len();
    if airframes.len() != n || !(holding.is_empty() || holding.len() == n) {
        return Err(RendezvousError::InvalidParameter {
            name: "airframes",
            reason: format!(
                "{} airframes and {} holding spaces for {n} UAVs",
                airframes.len(),
                holding.len()
            ),
        });
    }
    let mut approaches = pair_approaches(schedule);
    let mut given_up: BTreeSet<(usize, usize)> = BTreeSet::new();
    let mut resolutions = Vec::new();
    loop {
        let worst = approaches
            .iter()
            .filter_map(|&(a, b, c)| c.map(|c| (a, b, c)))
            .filter(|&(a, b, c)| {
                c.lower_bound_m < params.required_m(a, b) && !given_up.contains(&(a, b))
            })
            .min_by(|x, y| x.2.lower_bound_m.total_cmp(&y.2.lower_bound_m));
        let Some((a, b, approach)) = worst else { break };
        let conflict = Conflict {
            a,
            b,
            approach,
            separation_m: params.required_m(a, b),
        };
        let change = resolve(schedule, airframes, params, a, b)
            .or_else(|| holding::resolve(schedule, airframes, holding, params, a, b));
        match change {
            Some(change) => {
                let Change {
                    uav: changed,
                    split_m,
                    first_mps,
                    second_mps,
                    path_change,
                    ..
                } = change;
                change.apply(&mut schedule.uavs[changed]);
                approaches = pair_approaches(schedule);
                let after_m = approaches
                    .iter()
                    .find(|&&(x, y, _)| (x, y) == (a, b))
                    .and_then(|&(_, _, c)| c)
                    .map_or(f64::INFINITY, |c| c.lower_bound_m);
                resolutions.push(Resolution {
                    conflict,
                    changed,
                    split_m,
                    first_mps,
                    second_mps,
                    path_change,
                    after_m,
                });
            }
            None => {
                given_up.insert((a, b));
            }
        }
    }
    let unresolved = approaches
        .iter()
        .filter_map(|&(a, b, c)| c.map(|c| (a, b, c)))
        .filter(|&(a, b, c)| c.lower_bound_m < params.required_m(a, b))
        .map(|(a, b, approach)| Conflict {
            a,
            b,
            approach,
            separation_m: params.required_m(a, b),
        })
        .collect();
    Ok(SeparationOutcome {
        resolutions,
        unresolved,
        approaches,
    })
}

/// A two-speed profile: (split, first speed, second speed, profile).
pub(crate) type Candidate = (f64, f64, f64, SpeedProfile);

/// One accepted change of one UAV: its new profile, and its new path when a holding loop
/// replaced its maneuver.
pub(crate) struct Change {
    pub(crate) uav: usize,
    pub(crate) split_m: f64,
    pub(crate) first_mps: f64,
    pub(crate) second_mps: f64,
    pub(crate) profile: SpeedProfile,
    pub(crate) path_change: PathChange,
    /// The new path and maneuver, with a holding loop.
    pub(crate) path: Option<(FlightPath, crate::Maneuver)>,
}

impl Change {
    fn apply(self, u: &mut crate::UavSchedule) {
        if let Some((path, maneuver)) = self.path {
            u.speed_mps = maneuver.speed_mps();
            u.maneuver = maneuver;
            u.path = path;
        }
        u.profile = self.profile;
        u.arrival_s = u.launch_s + u.profile.duration_s();
        u.eta_error_s = (u.arrival_s - u.target_arrival_s).abs();
    }
}

/// The two-speed profiles along `path` that fly it in `flight_s`, in the order tried:
/// smallest `|v1 - v0|` first (`v0` the constant speed), then the split.
pub(crate) fn candidates(
    path: &FlightPath,
    flight_s: f64,
    airframe: &Airframe,
    params: &SeparationParams,
) -> Vec<Candidate> {
    let length_m = path.length_m();
    let v0 = length_m / flight_s;
    let (vmin, vmax) = (airframe.min_speed_mps(), airframe.max_speed_mps());
    let min_radius_m = path.min_arc_radius_m();
    let flyable =
        |v: f64| airframe.allows_speed(v) && airframe.radius_at(v) <= min_radius_m * (1.0 + 1e-12);
    let mut out: Vec<(f64, u32, Candidate)> = Vec::new();
    for step in 0..=params.speed_steps {
        let v1 = vmin + (vmax - vmin) * f64::from(step) / f64::from(params.speed_steps);
        if (v1 - v0).abs() <= 1e-9 * v0 || !flyable(v1) {
            continue;
        }
        for j in 1..params.split_steps {
            let split_m = length_m * f64::from(j) / f64::from(params.split_steps);
            let rest_s = flight_s - split_m / v1;
            if rest_s <= 0.0 {
                continue;
            }
            let v2 = (length_m - split_m) / rest_s;
            if !flyable(v2) {
                continue;
            }
            let profile = SpeedProfile::two_speeds(length_m, split_m, v1, v2);
            out.push(((v1 - v0).abs(), j, (split_m, v1, v2, profile)));
        }
    }
    out.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    out.into_iter().map(|(_, _, c)| c).collect()
}

/// UAV `k` flown as `mine` keeps its separation from every other UAV of `schedule`
/// (`partner` checked first: most candidates fail there).
pub(crate) fn clear_of_others(
    schedule: &Schedule,
    params: &SeparationParams,
    k: usize,
    partner: usize,
    mine: &TimedFlight<'_>,
) -> bool {
    std::iter::once(partner)
        .chain((0..schedule.uavs.len()).filter(|&o| o != k && o != partner))
        .all(|o| {
            closest_approach(mine, &schedule.uavs[o].timed_flight())
                .is_none_or(|c| c.lower_bound_m >= params.required_m(k, o))
        })
}

/// The first candidate of UAV `b`, then of UAV `a`, that keeps it separated from every
/// other UAV.
fn resolve(
    schedule: &Schedule,
    airframes: &[Airframe],
    params: &SeparationParams,
    a: usize,
    b: usize,
) -> Option<Change> {
    for (k, partner) in [(b, a), (a, b)] {
        let u = &schedule.uavs[k];
        let flight_s = u.target_arrival_s - u.launch_s;
        for (split_m, v1, v2, profile) in candidates(&u.path, flight_s, &airframes[k], params) {
            let mine = TimedFlight {
                profile: &profile,
                ..u.timed_flight()
            };
            if clear_of_others(schedule, params, k, partner, &mine) {
                return Some(Change {
                    uav: k,
                    split_m,
                    first_mps: v1,
                    second_mps: v2,
                    profile,
                    path_change: PathChange::None,
                    path: None,
                });
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use sead_geom::{Arc, Pose2, Segment};

    use super::*;

    fn straight(a: (f64, f64), b: (f64, f64)) -> FlightPath {
        let seg = Segment::new(Point2::new(a.0, a.1), Point2::new(b.0, b.1));
        FlightPath::new(vec![Primitive::Segment(seg)]).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn crossing_segments_meet_exactly() {
        let pa = straight((0.0, 0.0), (1000.0, 0.0));
        let pb = straight((500.0, -300.0), (500.0, 700.0));
        let v = SpeedProfile::constant(1000.0, 10.0);
        let fa = TimedFlight {
            path: &pa,
            profile: &v,
            start_s: 0.0,
        };
        let fb = TimedFlight { path: &pb, ..fa };
        let c = closest_approach(&fa, &fb).unwrap_or_else(|| panic!("no overlap"));
        // r(t) = (10t - 500, 300 - 10t): |r| is smallest at t = 40, |(−100, −100)|.
        assert!((c.distance_m - 100.0 * 2f64.sqrt()).abs() < 1e-9, "{c:?}");
        assert!((c.time_s - 40.0).abs() < 1e-9);
        assert!(c.lower_bound_m <= c.distance_m);
    }

    #[test]
    fn concentric_circles_keep_their_gap() {
        let big = Arc::from_pose(Pose2::new(0.0, -1000.0, 0.0), 1000.0, true, 6000.0);
        let small = Arc::from_pose(Pose2::new(0.0, -900.0, 0.0), 900.0, true, 5400.0);
        let pa = FlightPath::new(vec![big.into()]).unwrap_or_else(|e| panic!("{e}"));
        let pb = FlightPath::new(vec![small.into()]).unwrap_or_else(|e| panic!("{e}"));
        let (va, vb) = (
            SpeedProfile::constant(6000.0, 50.0),
            SpeedProfile::constant(5400.0, 45.0),
        );
        let c = closest_approach(
            &TimedFlight {
                path: &pa,
                profile: &va,
                start_s: 0.0,
            },
            &TimedFlight {
                path: &pb,
                profile: &vb,
                start_s: 0.0,
            },
        )
        .unwrap_or_else(|| panic!("no overlap"));
        assert!((c.distance_m - 100.0).abs() < 1e-6, "{c:?}");
        assert!(c.lower_bound_m >= 100.0 - 2.0 * CLOSEST_APPROACH_TOLERANCE_M);
    }

    #[test]
    fn flights_apart_in_time_have_no_approach() {
        let pa = straight((0.0, 0.0), (100.0, 0.0));
        let v = SpeedProfile::constant(100.0, 10.0);
        let fa = TimedFlight {
            path: &pa,
            profile: &v,
            start_s: 0.0,
        };
        let fb = TimedFlight {
            start_s: 20.0,
            ..fa
        };
        assert!(closest_approach(&fa, &fb).is_none());
    }
}
