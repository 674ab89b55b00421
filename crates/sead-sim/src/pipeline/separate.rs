//! The separation stage: every pair of UAVs kept its separation apart while both fly (the
//! scenario's `separation_m`, or the `separation_layers` value of the pair's altitudes), by
//! speed profiles that keep every arrival time and, where no speed change separates a pair
//! (head-on, or one corridor), by a holding loop on the original path of the UAV with more
//! time to spare ([`sead_rendezvous::separate_with_holding`]); and every pair's certified
//! closest approach.

use sead_geom::Point2;
use sead_rendezvous::{
    Approach, Conflict, HoldingSpace, Leg, PathChange, Schedule, SeparationParams,
    separate_with_holding,
};

use super::PipelineError;
use super::UavPath;
use crate::scenario::ValidScenario;

/// The closest approach of two planned UAVs while both fly.
#[derive(Clone, Debug, PartialEq)]
pub struct PairApproach {
    /// The first UAV (earlier in scenario order).
    pub uav_a: String,
    /// The second UAV.
    pub uav_b: String,
    /// Their certified closest approach.
    pub approach: Approach,
    /// The separation this pair must keep, metres (`separation_m`, or the
    /// `separation_layers` value of their altitudes).
    pub separation_m: f64,
}

/// A conflict the separation stage resolved, and how.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedConflict {
    /// The pair as it was found (closest approach before the change).
    pub conflict: PairApproach,
    /// The UAV whose speed profile changed.
    pub changed_uav: String,
    /// Arc length of its path where its speed changes, metres.
    pub split_m: f64,
    /// Its speed before the split, m/s.
    pub first_mps: f64,
    /// Its speed after the split, m/s.
    pub second_mps: f64,
    /// The holding loop flown on its original path instead of its rendezvous maneuver
    /// ([`PathChange::Loops`]), or [`PathChange::None`] for a speed change alone.
    pub path_change: PathChange,
    /// The pair's certified closest approach afterwards, metres.
    pub after_m: f64,
}

impl ResolvedConflict {
    /// What was done, in words (the same text in stdout, `summary.md` and `report.json`).
    pub fn action(&self) -> String {
        let speeds = if (self.first_mps - self.second_mps).abs() <= 1e-9 * self.first_mps {
            format!("{:.2} m/s", self.first_mps)
        } else {
            format!(
                "{:.2} m/s for {:.0} m, then {:.2} m/s",
                self.first_mps, self.split_m, self.second_mps
            )
        };
        match self.path_change {
            PathChange::Loops {
                loops,
                at_m,
                radius_m,
                counter_clockwise,
            } => format!(
                "{} holds: {loops} {} loop{} of radius {radius_m:.0} m at {at_m:.0} m of its \
                 original path (instead of its rendezvous maneuver), flying {speeds} (same \
                 arrival)",
                self.changed_uav,
                if counter_clockwise { "left" } else { "right" },
                if loops == 1 { "" } else { "s" },
            ),
            _ => format!("{} flies {speeds} (same arrival)", self.changed_uav),
        }
    }
}

/// The common arrival moved past the earliest feasible time (the ETA of Eq. 19) because
/// some pair could not be separated there (see [`super::ARRIVAL_DELAYS_S`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ArrivalDelay {
    /// How much later the UAVs arrive than the earliest common time, seconds.
    pub delay_s: f64,
    /// The earliest common (reference) time, seconds.
    pub earliest_s: f64,
    /// The pairs that were not separated at the earliest time, in pair order.
    pub pairs: Vec<(String, String)>,
}

impl ArrivalDelay {
    /// What was done, in words (the same text in stdout, `summary.md` and `report.json`).
    pub fn action(&self) -> String {
        let pairs: Vec<String> = self.pairs.iter().map(|(a, b)| format!("{a}/{b}")).collect();
        format!(
            "arrival delayed by {:.0} s (reference {:.1} s instead of the earliest {:.1} s) to \
             separate {}",
            self.delay_s,
            self.earliest_s + self.delay_s,
            self.earliest_s,
            pairs.join(", ")
        )
    }
}

/// What the separation stage did.
#[derive(Clone, Debug)]
pub struct SeparationStage {
    /// The separation required, metres.
    pub separation_m: f64,
    /// Every pair of planned UAVs airborne together, in pair order (U1-U2, U1-U3, ...).
    pub approaches: Vec<PairApproach>,
    /// The conflicts resolved, in the order resolved.
    pub resolved: Vec<ResolvedConflict>,
    /// The pairs still closer than the separation: each a
    /// [`PipelineError::NotSeparated`].
    pub unresolved: Vec<PipelineError>,
    /// The common arrival was delayed to separate every pair, or `None` (the earliest).
    pub arrival_delay: Option<ArrivalDelay>,
}

impl SeparationStage {
    /// Every pair keeps the separation (certified).
    pub fn held(&self) -> bool {
        self.unresolved.is_empty()
    }

    /// The pair that comes closest, if any two UAVs fly together.
    pub fn closest(&self) -> Option<&PairApproach> {
        self.approaches
            .iter()
            .min_by(|a, b| a.approach.distance_m.total_cmp(&b.approach.distance_m))
    }
}

fn pair(
    schedule: &Schedule,
    params: &SeparationParams,
    a: usize,
    b: usize,
    approach: Approach,
) -> PairApproach {
    PairApproach {
        uav_a: schedule.uavs[a].uav_id.clone(),
        uav_b: schedule.uavs[b].uav_id.clone(),
        approach,
        separation_m: params.required_m(a, b),
    }
}

fn not_separated(schedule: &Schedule, c: &Conflict) -> PipelineError {
    let at = |p: Point2| [p.x, p.y];
    PipelineError::NotSeparated {
        uav_a: schedule.uavs[c.a].uav_id.clone(),
        uav_b: schedule.uavs[c.b].uav_id.clone(),
        distance_m: c.approach.lower_bound_m,
        separation_m: c.separation_m,
        shortfall_m: c.shortfall_m(),
        time_s: c.approach.time_s,
        a_at_m: at(c.approach.a_at),
        b_at_m: at(c.approach.b_at),
    }
}

/// Resolves the conflicts of `schedule` (the planned UAVs of `scenario`, in order; `paths`
/// their flyable paths, in the same order, for the holding loops).
pub(super) fn separate_uavs(
    scenario: &ValidScenario,
    paths: &[UavPath],
    schedule: &mut Schedule,
) -> Result<SeparationStage, PipelineError> {
    let uavs: Vec<_> = schedule
        .uavs
        .iter()
        .map(|u| {
            scenario
                .uav(&u.uav_id)
                .ok_or_else(|| PipelineError::InvalidOption {
                    name: "schedule",
                    reason: format!("UAV {} is not in the scenario", u.uav_id),
                })
        })
        .collect::<Result<_, _>>()?;
    let airframes: Vec<_> = uavs.iter().map(|u| u.airframe).collect();
    let separation_m = scenario.separation_m();
    let mut params = SeparationParams::new(separation_m);
    for a in 0..uavs.len() {
        for b in a + 1..uavs.len() {
            let d = scenario.separation_between_m(uavs[a], uavs[b]);
            if d != separation_m {
                params.pair_separation_m.insert((a, b), d);
            }
        }
    }
    // The original path of each UAV, before its rendezvous maneuver: its flyable chain.
    let originals: Vec<_> = paths
        .iter()
        .zip(&uavs)
        .map(|(p, u)| Leg::from_chain(u.uav_id.clone(), &p.chain, u.airframe))
        .collect::<Result<_, _>>()?;
    let area = sead_geom::Aabb::from_points(scenario.area().min, scenario.area().max);
    let holding: Vec<HoldingSpace<'_>> = if originals.len() == uavs.len() {
        originals
            .iter()
            .zip(&uavs)
            .map(|(leg, u)| HoldingSpace {
                original: leg.path(),
                field: u.threat_field(),
                area: Some(area),
            })
            .collect()
    } else {
        Vec::new()
    };
    let out = separate_with_holding(schedule, &airframes, &holding, &params)?;
    let approaches = out
        .approaches
        .iter()
        .filter_map(|&(a, b, c)| c.map(|c| pair(schedule, &params, a, b, c)))
        .collect();
    let resolved = out
        .resolutions
        .iter()
        .map(|r| ResolvedConflict {
            conflict: pair(
                schedule,
                &params,
                r.conflict.a,
                r.conflict.b,
                r.conflict.approach,
            ),
            changed_uav: schedule.uavs[r.changed].uav_id.clone(),
            split_m: r.split_m,
            first_mps: r.first_mps,
            second_mps: r.second_mps,
            path_change: r.path_change,
            after_m: r.after_m,
        })
        .collect();
    let unresolved = out
        .unresolved
        .iter()
        .map(|c| not_separated(schedule, c))
        .collect();
    Ok(SeparationStage {
        separation_m,
        approaches,
        resolved,
        unresolved,
        arrival_delay: None,
    })
}
