//! The separation stage: every pair of UAVs kept `separation_m` apart while both fly, by
//! speed profiles that keep every arrival time ([`sead_rendezvous::separate`]), and every
//! pair's certified closest approach.

use sead_geom::Point2;
use sead_rendezvous::{Approach, Conflict, Schedule, SeparationParams, separate};

use super::PipelineError;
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
    /// The pair's certified closest approach afterwards, metres.
    pub after_m: f64,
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

fn pair(schedule: &Schedule, a: usize, b: usize, approach: Approach) -> PairApproach {
    PairApproach {
        uav_a: schedule.uavs[a].uav_id.clone(),
        uav_b: schedule.uavs[b].uav_id.clone(),
        approach,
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

/// Resolves the conflicts of `schedule` (the planned UAVs of `scenario`, in order).
pub(super) fn separate_uavs(
    scenario: &ValidScenario,
    schedule: &mut Schedule,
) -> Result<SeparationStage, PipelineError> {
    let airframes: Vec<_> = schedule
        .uavs
        .iter()
        .map(|u| {
            scenario.uav(&u.uav_id).map(|v| v.airframe).ok_or_else(|| {
                PipelineError::InvalidOption {
                    name: "schedule",
                    reason: format!("UAV {} is not in the scenario", u.uav_id),
                }
            })
        })
        .collect::<Result<_, _>>()?;
    let separation_m = scenario.separation_m();
    let out = separate(schedule, &airframes, &SeparationParams::new(separation_m))?;
    let approaches = out
        .approaches
        .iter()
        .filter_map(|&(a, b, c)| c.map(|c| pair(schedule, a, b, c)))
        .collect();
    let resolved = out
        .resolutions
        .iter()
        .map(|r| ResolvedConflict {
            conflict: pair(schedule, r.conflict.a, r.conflict.b, r.conflict.approach),
            changed_uav: schedule.uavs[r.changed].uav_id.clone(),
            split_m: r.split_m,
            first_mps: r.first_mps,
            second_mps: r.second_mps,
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
    })
}
