//! ETA, the per-UAV strategy (speed control, circling, detour) and the schedule
//! (paper Sec. 5.1-5.3, Eqs. 19-24, Algorithm 3 CRSG).

use core::f64::consts::TAU;

use std::collections::BTreeMap;

use rand::Rng;
use sead_geom::{Pose2, Primitive, ThreatField};
use sead_swarm::{SwarmRng, fork_rng};
use serde::{Deserialize, Serialize};

use crate::maneuver::{DetourParams, Lengthened, PathChange, insert_detour, insert_loops};
use crate::{FlightPath, Leg, RendezvousError, SpeedProfile, TimedFlight};

/// Relative slack on the time window `[T_min, T_max]` (floating-point noise only).
const TIME_REL_TOL: f64 = 1e-12;

/// What a UAV does to arrive on time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Maneuver {
    /// Fly the original path at `speed_mps` (paper Eq. 20).
    SpeedControl {
        /// Constant speed, m/s.
        speed_mps: f64,
    },
    /// `loops` full circles of radius `radius_m` at arc length `at_m` of the original path,
    /// then the rest of the path, all at `speed_mps` (paper Eqs. 21, 24, 25).
    Circling {
        /// Number of full turns k_c.
        loops: u32,
        /// Loop point, arc length on the original path, metres.
        at_m: f64,
        /// Loop radius, metres (r_max; see the crate docs).
        radius_m: f64,
        /// Loop sense: counter-clockwise (left) when true.
        counter_clockwise: bool,
        /// Constant speed re-solved by Eq. (24), m/s.
        speed_mps: f64,
    },
    /// The section `[b1_m, b2_m]` of the original path replaced by B1 -> B -> B2
    /// (paper Eqs. 23, 26).
    Detour {
        /// B1, arc length on the original path, metres.
        b1_m: f64,
        /// B2, arc length on the original path, metres.
        b2_m: f64,
        /// The detour pose B.
        pose_b: Pose2,
        /// Length added, metres (dD within the tolerance).
        extra_length_m: f64,
        /// Constant speed, m/s (v_min up to the length residual).
        speed_mps: f64,
    },
}

impl Maneuver {
    /// The constant speed flown, m/s.
    pub fn speed_mps(&self) -> f64 {
        match *self {
            Maneuver::SpeedControl { speed_mps }
            | Maneuver::Circling { speed_mps, .. }
            | Maneuver::Detour { speed_mps, .. } => speed_mps,
        }
    }

    /// Short name: `speed`, `circling` or `detour`.
    pub fn name(&self) -> &'static str {
        match self {
            Maneuver::SpeedControl { .. } => "speed",
            Maneuver::Circling { .. } => "circling",
            Maneuver::Detour { .. } => "detour",
        }
    }
}

/// When the UAVs must reach their rendezvous points (paper Sec. 5).
///
/// This is also the `arrival` field of sead-sim's scenario files (hence the serde names,
/// and UAV ids rather than leg indices as keys). The common time is the earliest feasible
/// one unless [`RendezvousParams::reference_s`] gives it: see [`target_times_s`].
//
// The variants' and fields' doc comments are the scenario format's JSON-schema descriptions
// (`sead schema`), as is the description below: change them together with docs/scenario.md.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[cfg_attr(
    feature = "schemars",
    schemars(description = "When the UAVs must reach their rendezvous points (paper Sec. 5).")
)]
#[serde(deny_unknown_fields)]
pub enum ArrivalMode {
    /// All UAVs arrive at the same time, the ETA (the paper, Eq. (19)).
    #[default]
    Simultaneous,
    /// UAV `uav_id` arrives `offsets_s[uav_id]` seconds after the common time (missing
    /// UAVs: 0 s). Offsets are finite and >= 0.
    Offsets {
        /// Arrival offset per UAV id, seconds.
        offsets_s: BTreeMap<String, f64>,
    },
}

impl ArrivalMode {
    /// The arrival offset of each leg after the common time, seconds, in leg order (0 for
    /// simultaneous arrival and for UAVs the offsets do not name).
    ///
    /// # Errors
    /// [`RendezvousError::BadOffset`] for an offset that is negative or not finite, and
    /// [`RendezvousError::UnknownOffsetUav`] for an offset naming no leg's UAV.
    pub fn offsets_s(&self, legs: &[Leg]) -> Result<Vec<f64>, RendezvousError> {
        let ArrivalMode::Offsets { offsets_s } = self else {
            return Ok(vec![0.0; legs.len()]);
        };
        for (uav_id, &offset_s) in offsets_s {
            if !(offset_s.is_finite() && offset_s >= 0.0) {
                return Err(RendezvousError::BadOffset {
                    uav_id: uav_id.clone(),
                    offset_s,
                });
            }
            if !legs.iter().any(|l| l.uav_id() == uav_id) {
                return Err(RendezvousError::UnknownOffsetUav {
                    uav_id: uav_id.clone(),
                });
            }
        }
        Ok(legs
            .iter()
            .map(|l| offsets_s.get(l.uav_id()).copied().unwrap_or(0.0))
            .collect())
    }
}

/// Settings of [`coordinate_with`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RendezvousParams {
    /// Loop points tried per UAV before [`RendezvousError::NoLoopPoint`].
    pub loop_tries: u32,
    /// The detour search.
    pub detour: DetourParams,
    /// The common arrival time, seconds, or `None` (the default) for the earliest feasible
    /// one (see [`target_times_s`]). With a given time a UAV may be too slow
    /// ([`RendezvousError::TooSlow`]).
    #[serde(default)]
    pub reference_s: Option<f64>,
}

impl Default for RendezvousParams {
    fn default() -> Self {
        Self {
            loop_tries: 256,
            detour: DetourParams::default(),
            reference_s: None,
        }
    }
}

impl RendezvousParams {
    /// # Errors
    /// [`RendezvousError::InvalidParameter`].
    pub fn check(&self) -> Result<(), RendezvousError> {
        if self.loop_tries == 0 {
            return Err(RendezvousError::InvalidParameter {
                name: "loop_tries",
                reason: "must be at least 1".to_owned(),
            });
        }
        self.detour.check()
    }
}

/// One UAV's part of the schedule.
#[derive(Clone, Debug, PartialEq)]
pub struct UavSchedule {
    /// The UAV.
    pub uav_id: String,
    /// The strategy used.
    pub maneuver: Maneuver,
    /// The path flown, from the start to the rendezvous point.
    pub path: FlightPath,
    /// Original path length D, metres.
    pub original_length_m: f64,
    /// The maneuver's constant speed, m/s (every strategy here flies one speed).
    pub speed_mps: f64,
    /// The speed profile flown: `speed_mps` along the whole path, unless the separation
    /// stage ([`crate::separate`]) gave the UAV two speeds with the same arrival time.
    pub profile: SpeedProfile,
    /// The time it must arrive at, seconds.
    pub target_arrival_s: f64,
    /// The time it arrives at flying `path` at `speed_mps`, seconds.
    pub arrival_s: f64,
    /// |arrival - target|, seconds (the paper's absolute ETA error, Fig. 23).
    pub eta_error_s: f64,
    /// Candidates tried by the maneuver search (0 for speed control).
    pub tries: u32,
}

impl UavSchedule {
    /// Length added to the original path, metres.
    pub fn added_length_m(&self) -> f64 {
        self.path.length_m() - self.original_length_m
    }

    /// The final path's primitives.
    pub fn primitives(&self) -> &[Primitive] {
        self.path.primitives()
    }

    /// The flight in time: the path flown with `profile`, taking off at 0 s.
    pub fn timed_flight(&self) -> TimedFlight<'_> {
        TimedFlight {
            path: &self.path,
            profile: &self.profile,
            start_s: 0.0,
        }
    }
}

/// Everyone's plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    /// The common reference time: the ETA (simultaneous), or the sequential reference,
    /// seconds.
    pub reference_s: f64,
    /// One entry per leg, in leg order.
    pub uavs: Vec<UavSchedule>,
}

impl Schedule {
    /// Largest absolute ETA error over the UAVs, seconds.
    pub fn max_eta_error_s(&self) -> f64 {
        self.uavs.iter().map(|u| u.eta_error_s).fold(0.0, f64::max)
    }
}

/// The ETA of the swarm (paper Eq. 19): `max_i D_i / v_max,i`, seconds; `None` without legs.
///
/// ```
/// use sead_rendezvous::{eta_s, paper};
/// let legs = paper::table8_legs().unwrap();
/// assert!((eta_s(&legs).unwrap() - 279.1).abs() < 1e-9);
/// ```
pub fn eta_s(legs: &[Leg]) -> Option<f64> {
    legs.iter().map(Leg::min_time_s).reduce(f64::max)
}

/// The target arrival time of each leg, seconds, and the common (reference) time.
///
/// UAV `i` must arrive at `reference + offset_i` ([`ArrivalMode::offsets_s`]). With
/// `reference_s: None` the reference is the earliest feasible one: the ETA of Eq. (19),
/// `max_i T_min,i`, for simultaneous arrival, and `max_i (T_min,i - offset_i)` (Eq. 19
/// generalised) with offsets.
///
/// # Errors
/// [`RendezvousError::NoLegs`], the offset errors of [`ArrivalMode::offsets_s`], and
/// [`RendezvousError::NonFiniteTime`] for a reference that is not finite.
pub fn target_times_s(
    legs: &[Leg],
    mode: &ArrivalMode,
    reference_s: Option<f64>,
) -> Result<(f64, Vec<f64>), RendezvousError> {
    let eta = eta_s(legs).ok_or(RendezvousError::NoLegs)?;
    if let Some(r) = reference_s
        && !r.is_finite()
    {
        return Err(RendezvousError::NonFiniteTime {
            what: "reference time",
            value_s: r,
        });
    }
    match mode {
        ArrivalMode::Simultaneous => {
            let reference = reference_s.unwrap_or(eta);
            Ok((reference, vec![reference; legs.len()]))
        }
        ArrivalMode::Offsets { .. } => {
            let offsets_s = mode.offsets_s(legs)?;
            let reference = match reference_s {
                Some(r) => r,
                None => legs
                    .iter()
                    .zip(&offsets_s)
                    .map(|(l, o)| l.min_time_s() - o)
                    .fold(f64::NEG_INFINITY, f64::max),
            };
            Ok((reference, offsets_s.iter().map(|o| reference + o).collect()))
        }
    }
}

fn name_uav(err: RendezvousError, uav: &str) -> RendezvousError {
    match err {
        RendezvousError::NoLoopPoint {
            loops,
            radius_m,
            tries,
            ..
        } => RendezvousError::NoLoopPoint {
            uav_id: uav.to_owned(),
            loops,
            radius_m,
            tries,
        },
        RendezvousError::NoDetour {
            extra_m,
            tries,
            blocked,
            best_residual_m,
            ..
        } => RendezvousError::NoDetour {
            uav_id: uav.to_owned(),
            extra_m,
            tries,
            blocked,
            best_residual_m,
        },
        other => other,
    }
}

/// The schedule entry of a path flown at constant speed.
fn entry(
    leg: &Leg,
    target_s: f64,
    maneuver_of: impl FnOnce(f64) -> Maneuver,
    lengthened: Lengthened,
) -> UavSchedule {
    let len = lengthened.path.length_m();
    // Eq. (20) / (24): the speed that makes the arrival exact, kept inside the range
    // (it lies inside up to rounding by construction).
    let airframe = leg.airframe();
    let speed_mps = (len / target_s).clamp(airframe.min_speed_mps(), airframe.max_speed_mps());
    let arrival_s = len / speed_mps;
    UavSchedule {
        uav_id: leg.uav_id().to_owned(),
        maneuver: maneuver_of(speed_mps),
        path: lengthened.path,
        original_length_m: leg.length_m(),
        speed_mps,
        profile: SpeedProfile::constant(len, speed_mps),
        target_arrival_s: target_s,
        arrival_s,
        eta_error_s: (arrival_s - target_s).abs(),
        tries: lengthened.tries,
    }
}

/// Plans one UAV to arrive at `arrival_s` (beyond the paper as a reusable function; the
/// body of Algorithm 3 for one UAV).
///
/// - `T_min <= arrival_s <= T_max`: speed control, `v = D / arrival_s` (Eq. 20).
/// - `arrival_s > T_max`: path control with `dD = arrival_s * v_min - D` (Sec. 5.2.1) and
///   `sigma = 4 pi r_max / 5`. If `dD >= sigma`: `k_c = ceil(dD / (2 pi r_max))` loops at
///   radius r_max (Table 8's reading of Eqs. 21-22; see the crate docs) and speed
///   `(D + 2 pi k_c r_max) / arrival_s` (Eq. 24). Should that speed exceed v_max, no loop
///   radius works (flyability `r (omega T - 2 pi k) >= D` only gets harder below r_max), so
///   a detour is used. If `dD < sigma`: one detour of dD (Eq. 23) flown at v_min (speed
///   re-solved from the exact added length); when no detour is found, one loop at r_max if
///   its speed fits.
///
/// # Errors
/// [`RendezvousError::TooSlow`] when `arrival_s < T_min`, [`RendezvousError::NonFiniteTime`],
/// [`RendezvousError::NoLoopPoint`] / [`RendezvousError::NoDetour`] naming the UAV, and
/// parameter errors.
pub fn arrive_at<R: Rng + ?Sized>(
    leg: &Leg,
    arrival_s: f64,
    field: &ThreatField,
    params: &RendezvousParams,
    rng: &mut R,
) -> Result<UavSchedule, RendezvousError> {
    params.check()?;
    if !arrival_s.is_finite() {
        return Err(RendezvousError::NonFiniteTime {
            what: "arrival time",
            value_s: arrival_s,
        });
    }
    let d = leg.length_m();
    let t_min = leg.min_time_s();
    let t_max = leg.max_time_s();
    let unchanged = Lengthened {
        path: leg.path().clone(),
        change: PathChange::None,
        tries: 0,
        blocked: 0,
    };
    if arrival_s < t_min * (1.0 - TIME_REL_TOL) {
        return Err(RendezvousError::TooSlow {
            uav_id: leg.uav_id().to_owned(),
            min_time_s: t_min,
            required_s: arrival_s,
            length_m: d,
            max_speed_mps: leg.airframe().max_speed_mps(),
        });
    }
    if arrival_s <= t_max * (1.0 + TIME_REL_TOL) {
        return Ok(entry(
            leg,
            arrival_s,
            |speed_mps| Maneuver::SpeedControl { speed_mps },
            unchanged,
        ));
    }
    let uav = leg.uav_id();
    let extra_m = arrival_s * leg.airframe().min_speed_mps() - d;
    let r_max = leg.airframe().r_max_m();
    let detour = |rng: &mut R| -> Result<UavSchedule, RendezvousError> {
        let l = insert_detour(leg.path(), extra_m, r_max, field, &params.detour, rng)
            .map_err(|e| name_uav(e, uav))?;
        let change = l.change;
        Ok(entry(
            leg,
            arrival_s,
            |speed_mps| detour_maneuver(&change, speed_mps),
            l,
        ))
    };
    let circling = |loops: u32, rng: &mut R| -> Result<UavSchedule, RendezvousError> {
        let l = insert_loops(leg.path(), loops, r_max, field, params.loop_tries, rng)
            .map_err(|e| name_uav(e, uav))?;
        let PathChange::Loops {
            loops,
            at_m,
            radius_m,
            counter_clockwise,
        } = l.change
        else {
            return Err(RendezvousError::NoManeuver {
                uav_id: uav.to_owned(),
                extra_m,
                reason: "loop search returned no loop".to_owned(),
            });
        };
        Ok(entry(
            leg,
            arrival_s,
            |speed_mps| Maneuver::Circling {
                loops,
                at_m,
                radius_m,
                counter_clockwise,
                speed_mps,
            },
            l,
        ))
    };
    // k loops at r_max are flyable iff the speed of Eq. (24) stays within v_max (then
    // v <= omega r_max); a smaller radius never helps: r (omega T - 2 pi k) >= D is the
    // flyability condition and it is increasing in r.
    let loops_fit = |loops: u32| {
        (d + TAU * r_max * f64::from(loops)) / arrival_s
            <= leg.airframe().max_speed_mps() * (1.0 + TIME_REL_TOL)
    };
    if extra_m < leg.maneuver_threshold_m() {
        // Eq. (23): one detour; one loop as a fallback when no detour exists (a path short
        // compared with r_max leaves no room for a detour of that length).
        return match detour(rng) {
            Err(RendezvousError::NoDetour { .. }) if loops_fit(1) => circling(1, rng),
            other => other,
        };
    }
    // Eq. (21) with the loop radius r_max (Table 8), Eq. (24) for the speed.
    let k = (extra_m / (TAU * r_max)).ceil().max(1.0);
    let loops = u32::try_from(k as u64).unwrap_or(u32::MAX);
    if loops_fit(loops) {
        circling(loops, rng)
    } else {
        detour(rng)
    }
}

fn detour_maneuver(change: &PathChange, speed_mps: f64) -> Maneuver {
    match *change {
        PathChange::Detour {
            b1_m,
            b2_m,
            pose_b,
            extra_length_m,
        } => Maneuver::Detour {
            b1_m,
            b2_m,
            pose_b,
            extra_length_m,
            speed_mps,
        },
        _ => Maneuver::SpeedControl { speed_mps },
    }
}

/// The cooperative rendezvous strategy (paper Algorithm 3, CRSG) with default parameters.
///
/// # Errors
/// As [`coordinate_with`].
///
/// ```
/// use sead_geom::ThreatField;
/// use sead_rendezvous::{coordinate, paper, ArrivalMode, Maneuver};
/// let legs = paper::table8_legs().unwrap();
/// let mut rng = sead_rendezvous::rng_from_seed(1);
/// let s = coordinate(&legs, &ArrivalMode::Simultaneous, &ThreatField::new(vec![]), &mut rng).unwrap();
/// assert!((s.reference_s - 279.1).abs() < 1e-9);
/// assert!(matches!(s.uavs[2].maneuver, Maneuver::Circling { loops: 1, .. }));
/// assert!(s.max_eta_error_s() < 1e-6);
/// ```
pub fn coordinate<R: Rng + ?Sized>(
    legs: &[Leg],
    mode: &ArrivalMode,
    field: &ThreatField,
    rng: &mut R,
) -> Result<Schedule, RendezvousError> {
    coordinate_with(legs, mode, field, &RendezvousParams::default(), rng)
}

/// The cooperative rendezvous strategy (paper Algorithm 3, CRSG): target times from `mode`
/// and `params.reference_s` ([`target_times_s`]; Eq. 19 for simultaneous arrival), then
/// [`arrive_at`] for every UAV.
///
/// Randomness: one stream per UAV is forked from `rng` first, in leg order
/// ([`sead_swarm::fork_rng`]), and each UAV's search uses its own, so a UAV's result does not
/// depend on how many tries another UAV needed.
///
/// # Errors
/// [`RendezvousError::NoLegs`], the mode errors of [`target_times_s`], and the first UAV's
/// error from [`arrive_at`] (it names the UAV).
pub fn coordinate_with<R: Rng + ?Sized>(
    legs: &[Leg],
    mode: &ArrivalMode,
    field: &ThreatField,
    params: &RendezvousParams,
    rng: &mut R,
) -> Result<Schedule, RendezvousError> {
    params.check()?;
    let (reference_s, targets) = target_times_s(legs, mode, params.reference_s)?;
    let streams: Vec<SwarmRng> = legs.iter().map(|_| fork_rng(rng)).collect();
    let uavs = legs
        .iter()
        .zip(&targets)
        .zip(streams)
        .map(|((leg, &t), mut uav_rng)| arrive_at(leg, t, field, params, &mut uav_rng))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Schedule { reference_s, uavs })
}
