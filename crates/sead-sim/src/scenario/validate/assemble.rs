//! Assembly step: once every check passed, the drafts become the [`ValidScenario`], and
//! each UAV's inflated threat field is built.

use sead_geom::{Threat, ThreatField};

use super::targets::TargetDraft;
use super::uavs::UavDraft;
use super::{ValidArea, ValidScenario, ValidTarget, ValidUav};
use crate::scenario::Scenario;

/// Everything the checks produced, `None` where a part had a problem.
pub(super) struct Checked {
    /// The mission area.
    pub(super) area: Option<ValidArea>,
    /// One draft per UAV, in file order.
    pub(super) uavs: Vec<UavDraft>,
    /// One threat per spec, in file order.
    pub(super) threats: Vec<Option<Threat>>,
    /// One draft per target, in file order.
    pub(super) targets: Vec<TargetDraft>,
    /// Each UAV's arrival offset, seconds, in UAV order.
    pub(super) arrival_offsets_s: Vec<f64>,
    /// The separation every pair keeps, metres.
    pub(super) separation_m: f64,
}

/// Builds the checked scenario. Call only when no problem was found: any `None` left in
/// `checked` would be a bug in the checks, reported as no result rather than a panic.
pub(super) fn assemble(s: &Scenario, origin_name: &str, checked: Checked) -> Option<ValidScenario> {
    let area = checked.area?;
    let threats: Vec<Threat> = checked.threats.into_iter().collect::<Option<_>>()?;
    let mut uavs = Vec::with_capacity(checked.uavs.len());
    for (i, (u, d)) in s.uavs.iter().zip(checked.uavs).enumerate() {
        let assignment = d.assignment?;
        let safety_radius_m = d.safety_radius_m?;
        uavs.push(ValidUav {
            uav_id: u.uav_id.clone(),
            index: i,
            start: d.start?,
            goal: assignment.goal?,
            target_id: s.targets.get(assignment.target_index)?.target_id.clone(),
            airframe: d.airframe?,
            safety_radius_m,
            launch_s: d.launch_s?,
            arrival_offset_s: checked.arrival_offsets_s.get(i).copied().unwrap_or(0.0),
            altitude_m: s.altitude_m(u),
            threat_field: inflated_field(&threats, safety_radius_m)?,
        });
    }
    let targets = s
        .targets
        .iter()
        .zip(checked.targets)
        .map(|(t, d)| {
            Some(ValidTarget {
                target_id: t.target_id.clone(),
                position: d.position?,
                attack_radius_m: d.attack_radius_m?,
                uav_indices: d.uav_indices,
            })
        })
        .collect::<Option<Vec<_>>>()?;
    Some(ValidScenario {
        name: s.name.clone(),
        description: s.description.clone(),
        origin_name: origin_name.to_owned(),
        area,
        origin: s.origin.clone(),
        uavs,
        targets,
        threat_specs: s.threats.clone(),
        threat_field: ThreatField::new(threats),
        planner: s.planner.clone(),
        arrival: s.arrival.clone(),
        earliest_arrival: s.earliest_arrival,
        separation_m: checked.separation_m,
        separation_layers: s.separation_layers.clone(),
    })
}

/// `threats` inflated by `safety_radius_m` as one field (the threats themselves at 0).
fn inflated_field(threats: &[Threat], safety_radius_m: f64) -> Option<ThreatField> {
    let inflated = if safety_radius_m > 0.0 {
        threats
            .iter()
            .map(|t| t.with_margin(safety_radius_m).ok())
            .collect::<Option<Vec<_>>>()?
    } else {
        threats.to_vec()
    };
    Some(ThreatField::new(inflated))
}
