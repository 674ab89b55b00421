//! `sead generate`: random valid scenarios for Monte-Carlo studies.
//!
//! Scenario `k` of a generation is drawn from its own stream `derive_rng(seed, k)`, so it
//! does not depend on how many scenarios are generated. The steps, in metres in a square
//! area of side `area_side_m`:
//!
//! 1. Fleet: `uavs` UAVs, each of one of four airframe classes (speed ranges and turn rates
//!    of the paper's UAVs, turn radii 800-850 m), some with a safety radius.
//! 2. Targets: one per two UAVs (at most four) in the middle of the area, 1.5 km attack
//!    radius; each UAV gets a rendezvous point 1 km from its target, spread around it, with
//!    the attack heading pointing at the target.
//! 3. Starts on a ring near the edge of the area, heading roughly at the rendezvous point.
//! 4. Threats: circles, triangles and ellipses in turn, of total area `density` x the area
//!    (the crowding), each placed away from every start and rendezvous point (two turn
//!    radii plus the safety radius, so the terminal turn is flyable) and from the other
//!    threats (a 300 m corridor at least).
//!
//! A draw that fails validation is redrawn (from the same stream); the result always
//! validates.

use std::f64::consts::{PI, TAU};

use rand::Rng;
use sead_geom::ThreatSpec;
use sead_swarm::{SwarmRng, derive_rng};

use super::StudyError;
use crate::scenario::{
    Area, PlannerSettings, RendezvousSpec, Scenario, SourceInfo, StartSpec, TargetSpec, UavSpec,
};

/// How [`generate_scenario`] draws scenarios.
#[derive(Clone, Debug, PartialEq)]
pub struct GenerateOptions {
    /// Master seed of the generation.
    pub seed: u64,
    /// Fewest and most UAVs per scenario (inclusive, at least 1).
    pub uavs: (usize, usize),
    /// Fewest and most threats per scenario (inclusive).
    pub threats: (usize, usize),
    /// The crowding: total threat area as a fraction of the mission area, in `[0, 0.4]`.
    pub density: f64,
    /// Side of the square mission area, metres (at least 10 km).
    pub area_side_m: f64,
    /// The planner settings written into every scenario.
    pub planner: PlannerSettings,
}

impl Default for GenerateOptions {
    fn default() -> Self {
        Self {
            seed: 1,
            uavs: (2, 4),
            threats: (6, 12),
            density: 0.1,
            area_side_m: 30_000.0,
            planner: PlannerSettings::default(),
        }
    }
}

impl GenerateOptions {
    /// Checks the ranges and the density.
    ///
    /// # Errors
    /// [`StudyError::InvalidOption`] naming the option.
    pub fn check(&self) -> Result<(), StudyError> {
        let bad =
            |name: &'static str, reason: String| Err(StudyError::InvalidOption { name, reason });
        if self.uavs.0 == 0 || self.uavs.0 > self.uavs.1 || self.uavs.1 > 16 {
            return bad(
                "--uavs",
                format!(
                    "need 1 <= A <= B <= 16, got {}..{}",
                    self.uavs.0, self.uavs.1
                ),
            );
        }
        if self.threats.0 > self.threats.1 || self.threats.1 > 64 {
            return bad(
                "--threats",
                format!(
                    "need A <= B <= 64, got {}..{}",
                    self.threats.0, self.threats.1
                ),
            );
        }
        if !(0.0..=0.4).contains(&self.density) {
            return bad(
                "--density",
                format!("must be in [0, 0.4], got {}", self.density),
            );
        }
        if !(self.area_side_m.is_finite() && self.area_side_m >= 10_000.0) {
            return bad(
                "area_side_m",
                format!("must be at least 10000 m, got {}", self.area_side_m),
            );
        }
        Ok(())
    }
}

/// Airframe classes: speed range (m/s) and turn rate (rad/s), as the paper's UAVs.
const AIRFRAMES: [([f64; 2], f64); 4] = [
    ([50.0, 70.0], 0.0875),
    ([45.0, 75.0], 0.09375),
    ([65.0, 85.0], 0.1),
    ([60.0, 80.0], 0.1),
];

/// Distance of each rendezvous point from its target, metres.
const RENDEZVOUS_DISTANCE_M: f64 = 1000.0;
/// Attack radius of every target, metres.
const ATTACK_RADIUS_M: f64 = 1500.0;
/// Smallest gap between two threats' bounding circles, metres.
const CORRIDOR_M: f64 = 300.0;
/// Draws before [`generate_scenario`] gives up on a scenario.
const MAX_DRAWS: usize = 50;

/// The name of scenario `index`: `gen-d<density>-u<uavs>-<index>`; its family (the name
/// without the index, see [`super::family_of`]) is the density and the fleet size.
fn scenario_name(density: f64, uavs: usize, index: usize) -> String {
    format!("gen-d{density:.2}-u{uavs}-{index:05}")
}

/// Scenario `index` of the generation `options`: random, valid.
///
/// # Errors
/// [`StudyError::InvalidOption`] for bad options; [`StudyError::Generate`] when no valid
/// scenario was drawn in 50 draws (threats too crowded for the area).
pub fn generate_scenario(options: &GenerateOptions, index: usize) -> Result<Scenario, StudyError> {
    options.check()?;
    let mut rng = derive_rng(options.seed, index as u64);
    let mut last = String::new();
    for _ in 0..MAX_DRAWS {
        match draw(options, index, &mut rng) {
            Ok(scenario) => match scenario.validate() {
                Ok(_) => return Ok(scenario),
                Err(e) => last = e.to_string(),
            },
            Err(reason) => last = reason,
        }
    }
    Err(StudyError::Generate {
        index,
        reason: last,
    })
}

/// A scenario as RON text, the way scenario files are written (`implicit_some`).
///
/// # Errors
/// [`StudyError::Serialize`] (not in practice: every field serialises).
pub fn scenario_ron(scenario: &Scenario) -> Result<String, StudyError> {
    let config = ron::ser::PrettyConfig::new()
        .struct_names(false)
        .extensions(ron::extensions::Extensions::IMPLICIT_SOME);
    let mut text = ron::ser::to_string_pretty(scenario, config)
        .map_err(|e| StudyError::Serialize(e.to_string()))?;
    text.push('\n');
    Ok(text)
}

fn round_m(v: f64) -> f64 {
    v.round()
}

fn uniform(rng: &mut SwarmRng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

/// A keep-out disc: no threat may come within `radius_m` of `centre`.
struct KeepOut {
    centre: [f64; 2],
    radius_m: f64,
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// One draw; `Err` says why it was rejected.
fn draw(options: &GenerateOptions, index: usize, rng: &mut SwarmRng) -> Result<Scenario, String> {
    let side = options.area_side_m;
    let n_uavs = rng.random_range(options.uavs.0..=options.uavs.1);
    let n_threats = rng.random_range(options.threats.0..=options.threats.1);
    let n_targets = n_uavs.div_ceil(2).clamp(1, 4);
    let centre = [side / 2.0, side / 2.0];

    // Targets in the middle of the area, 4 km apart at least.
    let mut target_positions: Vec<[f64; 2]> = Vec::with_capacity(n_targets);
    for _ in 0..200 {
        if target_positions.len() == n_targets {
            break;
        }
        let p = [
            round_m(uniform(rng, 0.3 * side, 0.7 * side)),
            round_m(uniform(rng, 0.3 * side, 0.7 * side)),
        ];
        if target_positions.iter().all(|&q| distance(p, q) >= 4000.0) {
            target_positions.push(p);
        }
    }
    if target_positions.len() < n_targets {
        return Err("targets too close together".to_owned());
    }

    let mut uavs = Vec::with_capacity(n_uavs);
    let mut keep_out = Vec::with_capacity(2 * n_uavs);
    let mut rendezvous: Vec<Vec<RendezvousSpec>> = vec![Vec::new(); n_targets];
    let members = |t: usize| (0..n_uavs).filter(|i| i % n_targets == t).count();
    let bases: Vec<f64> = (0..n_targets).map(|_| uniform(rng, 0.0, TAU)).collect();
    let mut starts: Vec<[f64; 2]> = Vec::with_capacity(n_uavs);
    for i in 0..n_uavs {
        let uav_id = format!("U{}", i + 1);
        let (speed_range_mps, turn_rate_radps) = AIRFRAMES[rng.random_range(0..AIRFRAMES.len())];
        let r_max_m = speed_range_mps[1] / turn_rate_radps;
        let safety_radius_m =
            (rng.random::<f64>() < 0.3).then(|| round_m(uniform(rng, 100.0, 300.0)));
        let margin = safety_radius_m.unwrap_or(0.0);

        let t = i % n_targets;
        let slot = i / n_targets;
        let angle = bases[t] + TAU * slot as f64 / members(t) as f64;
        let target = target_positions[t];
        let goal = [
            round_m(target[0] + RENDEZVOUS_DISTANCE_M * angle.cos()),
            round_m(target[1] + RENDEZVOUS_DISTANCE_M * angle.sin()),
        ];
        let attack_heading_deg = ((angle + PI).to_degrees() * 10.0).round() / 10.0;
        rendezvous[t].push(RendezvousSpec {
            uav_id: uav_id.clone(),
            position_m: goal,
            attack_heading_deg: Some(wrap_deg(attack_heading_deg)),
            attack_heading_rad: None,
            attack_heading_compass_deg: None,
        });
        keep_out.push(KeepOut {
            centre: goal,
            radius_m: 2.0 * r_max_m + margin,
        });

        // Start on a ring near the edge, 3 km from the other starts.
        let mut start = None;
        for _ in 0..200 {
            let phi = uniform(rng, 0.0, TAU);
            let ring = uniform(rng, 0.38 * side, 0.45 * side);
            let p = [
                round_m(centre[0] + ring * phi.cos()),
                round_m(centre[1] + ring * phi.sin()),
            ];
            if starts.iter().all(|&q| distance(p, q) >= 3000.0) {
                start = Some(p);
                break;
            }
        }
        let start = start.ok_or_else(|| "starts too close together".to_owned())?;
        starts.push(start);
        let bearing = (goal[1] - start[1]).atan2(goal[0] - start[0]);
        let heading_deg =
            ((bearing.to_degrees() + uniform(rng, -30.0, 30.0)) * 10.0).round() / 10.0;
        keep_out.push(KeepOut {
            centre: start,
            radius_m: 1.5 * r_max_m + margin,
        });
        uavs.push(UavSpec {
            uav_id,
            start: StartSpec {
                position_m: start,
                heading_deg: Some(wrap_deg(heading_deg)),
                heading_rad: None,
                heading_compass_deg: None,
                time_s: None,
            },
            speed_range_mps,
            turn_rate_radps,
            safety_radius_m,
            altitude_m: None,
        });
    }
    let targets = target_positions
        .iter()
        .zip(rendezvous)
        .enumerate()
        .map(|(t, (&position_m, rendezvous))| TargetSpec {
            target_id: format!("Tar{}", t + 1),
            position_m,
            attack_radius_m: ATTACK_RADIUS_M,
            rendezvous,
        })
        .collect();
    let threats = place_threats(options, n_threats, &keep_out, rng)?;
    let mut planner = options.planner.clone();
    planner.seed = options.seed;
    Ok(Scenario {
        name: scenario_name(options.density, n_uavs, index),
        description: Some(format!(
            "generated: seed {}, scenario {index}, {n_uavs} UAVs, {n_targets} targets, {} threats, density {:.2}",
            options.seed,
            threats.len(),
            options.density
        )),
        area: Area {
            min_m: [0.0, 0.0],
            max_m: [side, side],
        },
        origin: None,
        default_altitude_m: None,
        separation_m: None,
        separation_layers: Vec::new(),
        earliest_arrival: false,
        safety_radius_m: None,
        uavs,
        targets,
        threats,
        planner,
        arrival: Default::default(),
        source: SourceInfo::default(),
    })
}

/// `deg` in (-180, 180].
fn wrap_deg(deg: f64) -> f64 {
    let mut d = deg % 360.0;
    if d > 180.0 {
        d -= 360.0;
    } else if d <= -180.0 {
        d += 360.0;
    }
    d
}

/// `n` threats of mixed shapes covering about `density` of the area.
fn place_threats(
    options: &GenerateOptions,
    n: usize,
    keep_out: &[KeepOut],
    rng: &mut SwarmRng,
) -> Result<Vec<ThreatSpec>, String> {
    let side = options.area_side_m;
    let mean_area = if n == 0 {
        0.0
    } else {
        options.density * side * side / n as f64
    };
    let mut placed: Vec<([f64; 2], f64)> = Vec::with_capacity(n);
    let mut threats = Vec::with_capacity(n);
    for k in 0..n {
        let mut area_m2 = mean_area * uniform(rng, 0.5, 1.5);
        let mut done = false;
        for _shrink in 0..12 {
            let shape = k % 3;
            let (ratio, azimuth) = (uniform(rng, 1.3, 2.5), uniform(rng, -PI, PI));
            // Bounding radius of the shape of area `area_m2`.
            let (size, bound) = match shape {
                0 => {
                    let r = (area_m2 / PI).sqrt();
                    (r, r)
                }
                1 => {
                    let s = (4.0 * area_m2 / 3f64.sqrt()).sqrt();
                    (s, s / 3f64.sqrt())
                }
                _ => {
                    let r = (area_m2 / (PI * ratio)).sqrt();
                    (r, ratio * r)
                }
            };
            let size = size.max(100.0).round();
            let bound = bound.max(100.0);
            for _try in 0..60 {
                let c = [
                    round_m(uniform(rng, bound, side - bound)),
                    round_m(uniform(rng, bound, side - bound)),
                ];
                let clear = keep_out
                    .iter()
                    .all(|k| distance(c, k.centre) > bound + k.radius_m)
                    && placed
                        .iter()
                        .all(|&(q, b)| distance(c, q) > bound + b + CORRIDOR_M);
                if clear {
                    placed.push((c, bound));
                    let azimuth_rad = (azimuth * 1e4).round() / 1e4;
                    threats.push(match shape {
                        0 => ThreatSpec::Circle {
                            center_m: c,
                            radius_m: size,
                        },
                        1 => ThreatSpec::Triangle {
                            center_m: c,
                            side_m: size,
                            azimuth_rad,
                        },
                        _ => ThreatSpec::Ellipse {
                            center_m: c,
                            semi_minor_m: size,
                            axis_ratio: (ratio * 100.0).round() / 100.0,
                            azimuth_rad,
                        },
                    });
                    done = true;
                    break;
                }
            }
            if done {
                break;
            }
            area_m2 *= 0.7;
        }
        if !done {
            return Err(format!(
                "no room for threat {} of {n} at density {}",
                k + 1,
                options.density
            ));
        }
    }
    Ok(threats)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::parse_str;

    #[test]
    fn every_generated_scenario_validates_and_reads_back_as_written() {
        let options = GenerateOptions {
            seed: 7,
            uavs: (1, 6),
            threats: (0, 15),
            density: 0.15,
            ..GenerateOptions::default()
        };
        for index in 0..40 {
            let scenario = generate_scenario(&options, index).unwrap();
            let n = scenario.uavs.len();
            assert!((1..=6).contains(&n));
            assert!(scenario.threats.len() <= 15);
            let text = scenario_ron(&scenario).unwrap();
            let back = parse_str(&text, "gen.ron").unwrap();
            assert_eq!(back, scenario, "{text}");
            back.validate().unwrap();
        }
    }

    #[test]
    fn a_scenario_does_not_depend_on_the_others_and_shapes_are_mixed() {
        let options = GenerateOptions {
            threats: (6, 6),
            ..GenerateOptions::default()
        };
        let a = generate_scenario(&options, 3).unwrap();
        let b = generate_scenario(&options, 3).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, generate_scenario(&options, 4).unwrap());
        let kinds: std::collections::BTreeSet<&str> =
            a.threats.iter().map(ThreatSpec::kind_name).collect();
        assert_eq!(kinds.len(), 3);
    }

    #[test]
    fn density_controls_the_threat_area() {
        let area = |density: f64| -> f64 {
            let options = GenerateOptions {
                density,
                threats: (8, 8),
                ..GenerateOptions::default()
            };
            let s = generate_scenario(&options, 0).unwrap();
            s.threats
                .iter()
                .map(|t| match t {
                    ThreatSpec::Circle { radius_m, .. } => PI * radius_m * radius_m,
                    ThreatSpec::Triangle { side_m, .. } => 3f64.sqrt() / 4.0 * side_m * side_m,
                    ThreatSpec::Ellipse {
                        semi_minor_m,
                        axis_ratio,
                        ..
                    } => PI * semi_minor_m * semi_minor_m * axis_ratio,
                    ThreatSpec::Polygon { .. } => 0.0,
                })
                .sum()
        };
        assert!(area(0.2) > 2.0 * area(0.05));
    }

    #[test]
    fn bad_options_are_typed_errors() {
        let options = GenerateOptions {
            uavs: (3, 2),
            ..GenerateOptions::default()
        };
        assert!(matches!(
            generate_scenario(&options, 0),
            Err(StudyError::InvalidOption { name: "--uavs", .. })
        ));
        let options = GenerateOptions {
            density: 0.9,
            ..GenerateOptions::default()
        };
        assert!(matches!(
            options.check(),
            Err(StudyError::InvalidOption {
                name: "--density",
                ..
            })
        ));
    }
}
