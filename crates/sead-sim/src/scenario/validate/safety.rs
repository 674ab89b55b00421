//! Safety step: the scenario's separation and default safety radius, and rendezvous points
//! reached at the same time kept at least the separation apart.

use super::checker::Checker;
use super::uavs::UavDraft;
use crate::error::ProblemKind;
use crate::scenario::{DEFAULT_SAFETY_RADIUS_M, DEFAULT_SEPARATION_M, Scenario};

/// The scenario's default safety radius, metres (its `safety_radius_m` when that is valid;
/// an invalid one is reported by [`check_margins`]).
pub(super) fn default_safety_radius_m(s: &Scenario) -> f64 {
    s.safety_radius_m
        .filter(|r| r.is_finite() && *r >= 0.0)
        .unwrap_or(DEFAULT_SAFETY_RADIUS_M)
}

/// Checks `separation_m` and `safety_radius_m` (finite, >= 0); the separation, or `None`
/// when it has a problem.
pub(super) fn check_margins(s: &Scenario, cx: &mut Checker<'_>) -> Option<f64> {
    let limit = &super::limits::SAFETY_RADIUS_M;
    if let Some(r) = s.safety_radius_m
        && cx
            .non_negative("safety_radius_m".to_owned(), r, "m")
            .is_some()
    {
        cx.within("safety_radius_m".to_owned(), r, limit);
    }
    match s.separation_m {
        Some(d) => cx
            .non_negative("separation_m".to_owned(), d, "m")
            .filter(|&d| cx.within("separation_m".to_owned(), d, limit)),
        None => Some(DEFAULT_SEPARATION_M),
    }
}

/// Two UAVs that arrive at the same time (the same arrival offset, so every pair under
/// `Simultaneous`) must have rendezvous points at least the separation apart: each such
/// pair is a problem at the later point's `position_m`.
pub(super) fn check_rendezvous_spacing(
    s: &Scenario,
    cx: &mut Checker<'_>,
    drafts: &[UavDraft],
    arrival_offsets_s: &[f64],
    separation_m: Option<f64>,
) {
    let Some(separation_m) = separation_m else {
        return;
    };
    let goal = |i: usize| {
        drafts.get(i).and_then(|d| {
            let a = d.assignment.as_ref()?;
            Some((a.goal?.position, a.field_path.as_str()))
        })
    };
    let offset = |i: usize| arrival_offsets_s.get(i).copied().unwrap_or(0.0);
    for b in 0..s.uavs.len() {
        let Some((pb, path_b)) = goal(b) else {
            continue;
        };
        for a in 0..b {
            let Some((pa, _)) = goal(a) else { continue };
            let distance_m = pa.distance(pb);
            let separation_m = super::valid::layer_separation_m(
                &s.separation_layers,
                s.altitude_m(&s.uavs[a]),
                s.altitude_m(&s.uavs[b]),
            )
            .unwrap_or(separation_m);
            if offset(a) == offset(b) && distance_m < separation_m {
                let position_path = path_b
                    .strip_suffix(".uav_id")
                    .map_or_else(|| path_b.to_owned(), |p| format!("{p}.position_m"));
                cx.push(
                    position_path,
                    ProblemKind::RendezvousTooClose {
                        uav_a: s.uavs[b].uav_id.clone(),
                        uav_b: s.uavs[a].uav_id.clone(),
                        distance_m,
                        separation_m,
                    },
                );
            }
        }
    }
}

/// Checks `separation_layers`: at most [`SEPARATION_LAYERS`](super::limits::SEPARATION_LAYERS)
/// rules; every altitude some UAV's altitude (a rule for a layer nobody flies is a typo);
/// every separation finite, >= 0 and within the limit of `separation_m`; no pair of layers
/// given twice.
pub(super) fn check_layers(s: &Scenario, cx: &mut Checker<'_>) {
    let count = &super::limits::SEPARATION_LAYERS;
    if !count.contains(s.separation_layers.len() as u64) {
        cx.push(
            "separation_layers".to_owned(),
            count.problem(s.separation_layers.len() as u64),
        );
        return;
    }
    let flown: Vec<f64> = s.uavs.iter().map(|u| s.altitude_m(u)).collect();
    let limit = &super::limits::SAFETY_RADIUS_M;
    for (i, layer) in s.separation_layers.iter().enumerate() {
        let path = format!("separation_layers[{i}]");
        for (k, &altitude_m) in layer.altitudes_m.iter().enumerate() {
            if !flown.contains(&altitude_m) {
                let mut known: Vec<String> = flown.iter().map(|a| format!("{a}")).collect();
                known.dedup();
                cx.push(
                    format!("{path}.altitudes_m[{k}]"),
                    ProblemKind::UnknownLayer {
                        altitude_m,
                        known: known.join(", "),
                    },
                );
            }
        }
        let separation_path = format!("{path}.separation_m");
        if cx
            .non_negative(separation_path.clone(), layer.separation_m, "m")
            .is_some()
        {
            cx.within(separation_path, layer.separation_m, limit);
        }
        let same = |o: &crate::scenario::SeparationLayer| {
            let ([a, b], [x, y]) = (layer.altitudes_m, o.altitudes_m);
            (a == x && b == y) || (a == y && b == x)
        };
        if let Some(first) = s.separation_layers[..i].iter().position(same) {
            cx.push(
                format!("{path}.altitudes_m"),
                ProblemKind::LayersTwice {
                    first_path: format!("separation_layers[{first}]"),
                },
            );
        }
    }
}
