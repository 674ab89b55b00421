//! Feasibility before planning (`sead check`, and the first step of `sead plan`): cheap,
//! exact tests that reject a mission no planner can solve, each naming the UAV, the threats
//! and the numbers, so an infeasible mission fails in milliseconds instead of after a swarm
//! run.
//!
//! For every UAV, against its threats inflated by its safety radius, inside the area:
//!
//! 1. **Reachability** ([`reach`]): the rendezvous point lies in the same connected part of
//!    the free space as the start. Decided exactly by the tangent-visibility reference planner
//!    of sead-ppg ([`sead_ppg::shortest_path`]): it finds a path iff one exists (circles,
//!    triangles, polygons exact up to its 1 µm slack; ellipses certified between the
//!    circumscribed and the inscribed polygons, and a pass only through the inscribed ones
//!    is a warning). Its edges lie in the closed area box, so the area boundary walls too.
//!    The length it returns (its lower bound) also bounds every path from below.
//! 2. **Pose clearance** ([`pose`]): a start, or an arrival at the attack heading, that is
//!    boxed in by a threat closer than the turn circle (the criterion is in [`pose`]).
//! 3. **Timing** ([`timing`]): the earliest arrival of each UAV, `L / v_max` with `L` the
//!    lower bound of reachability, against the requested time on target
//!    ([`ArrivalMode::TimeOnTarget`](crate::scenario::ArrivalMode)); with a free common time
//!    the windows always meet (see [`timing`]).

pub mod pose;
pub mod reach;
pub mod timing;

use std::fmt;

use crate::scenario::ValidScenario;

/// How bad a finding is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// The mission cannot be planned.
    Error,
    /// The mission may be planned, but close to a limit.
    Warning,
}

/// Which pose of a UAV a clearance finding is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseRole {
    /// The start pose.
    Start,
    /// The rendezvous point with its attack heading (checked flown backwards).
    Rendezvous,
}

impl PoseRole {
    fn name(self) -> &'static str {
        match self {
            PoseRole::Start => "start",
            PoseRole::Rendezvous => "arrival at the rendezvous point",
        }
    }
}

/// One UAV that cannot make a requested time on target.
#[derive(Clone, Debug, PartialEq)]
pub struct LateUav {
    /// The UAV.
    pub uav_id: String,
    /// The time it must arrive at, seconds.
    pub required_s: f64,
    /// Its earliest possible arrival, seconds (a lower bound before planning).
    pub earliest_s: f64,
}

/// What a finding says.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum FindingKind {
    /// No threat-free path joins the start and the rendezvous point inside the area.
    Unreachable {
        /// The UAV.
        uav_id: String,
        /// Threats (indices into the scenario's `threats`) met first by rays from the
        /// rendezvous point in every direction: the wall around it.
        wall_threats: Vec<usize>,
        /// Some ray reaches the area boundary: the boundary is part of the wall.
        area_boundary: bool,
    },
    /// A path exists only between the inscribed ellipse polygons: not certified.
    Uncertified {
        /// The UAV.
        uav_id: String,
        /// Lower bound on the shortest path, metres.
        lower_bound_m: f64,
    },
    /// The reference planner could not be run (a degenerate surrogate).
    ReachUnknown {
        /// The UAV.
        uav_id: String,
        /// Why.
        reason: String,
    },
    /// A pose is boxed in by one threat closer than the turn circle.
    Trapped {
        /// The UAV.
        uav_id: String,
        /// Start or rendezvous.
        role: PoseRole,
        /// The threat (index into `threats`).
        threat_index: usize,
        /// Turn radius r_max, metres.
        radius_m: f64,
        /// Distance straight ahead (behind, for the rendezvous) to the threat, metres.
        ahead_m: f64,
    },
    /// A pose's turn circles both meet threats within a full turn (a warning).
    TightTurns {
        /// The UAV.
        uav_id: String,
        /// Start or rendezvous.
        role: PoseRole,
        /// Threats met by the left full turn circle.
        left_threats: Vec<usize>,
        /// Threats met by the right full turn circle.
        right_threats: Vec<usize>,
        /// Turn radius r_max, metres.
        radius_m: f64,
    },
    /// The requested time on target is earlier than some UAVs can arrive.
    TooEarly {
        /// The requested common time, seconds.
        requested_s: f64,
        /// The earliest common time every UAV can make (a lower bound before planning).
        earliest_s: f64,
        /// Every UAV that cannot make it.
        late: Vec<LateUav>,
    },
    /// A fixed-speed UAV (v_min = v_max) that must wait less than one loop can only detour.
    FixedSpeedWait {
        /// The UAV.
        uav_id: String,
        /// Extra length it must fly at the earliest common time (lower bound), metres.
        extra_m: f64,
        /// Length of one loop at r_max, metres.
        loop_m: f64,
    },
}

/// One result of [`check_feasibility`].
#[derive(Clone, Debug, PartialEq)]
pub struct Finding {
    /// Error or warning.
    pub severity: Severity,
    /// What was found.
    pub kind: FindingKind,
}

fn threat_list(scenario: &ValidScenario, indices: &[usize]) -> String {
    let names: Vec<String> = indices
        .iter()
        .map(|&i| {
            let kind = scenario
                .threat_specs()
                .get(i)
                .map_or("threat", |s| s.kind_name());
            format!("threats[{i}] ({kind})")
        })
        .collect();
    if names.is_empty() {
        "no threat".to_owned()
    } else {
        names.join(", ")
    }
}

impl Finding {
    /// The one UAV this finding is about, or `None` for a finding about the whole fleet
    /// (a requested time on target).
    pub fn uav_id(&self) -> Option<&str> {
        match &self.kind {
            FindingKind::Unreachable { uav_id, .. }
            | FindingKind::Uncertified { uav_id, .. }
            | FindingKind::ReachUnknown { uav_id, .. }
            | FindingKind::Trapped { uav_id, .. }
            | FindingKind::TightTurns { uav_id, .. }
            | FindingKind::FixedSpeedWait { uav_id, .. } => Some(uav_id),
            FindingKind::TooEarly { .. } => None,
        }
    }

    /// The finding in words, naming threats as `threats[i] (kind)` of `scenario`.
    pub fn text(&self, scenario: &ValidScenario) -> String {
        let level = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        let body = match &self.kind {
            FindingKind::Unreachable {
                uav_id,
                wall_threats,
                area_boundary,
            } => format!(
                "{uav_id}: the rendezvous point cannot be reached from the start inside the area \
                 (no threat-free path exists with its safety radius); it is walled in by {}{}",
                threat_list(scenario, wall_threats),
                if *area_boundary {
                    " and the area boundary"
                } else {
                    ""
                }
            ),
            FindingKind::Uncertified {
                uav_id,
                lower_bound_m,
            } => format!(
                "{uav_id}: a path to the rendezvous point exists only through the inscribed \
                 polygons of the ellipses (at least {lower_bound_m:.1} m long): too narrow to certify"
            ),
            FindingKind::ReachUnknown { uav_id, reason } => {
                format!("{uav_id}: reachability could not be decided: {reason}")
            }
            FindingKind::Trapped {
                uav_id,
                role,
                threat_index,
                radius_m,
                ahead_m,
            } => format!(
                "{uav_id}: the {} is boxed in: {} lies {ahead_m:.1} m {} and meets both the left \
                 and the right quarter turn of radius r_max = {radius_m:.1} m, so every path \
                 with turns no tighter than r_max enters it",
                role.name(),
                threat_list(scenario, &[*threat_index]),
                match role {
                    PoseRole::Start => "ahead",
                    PoseRole::Rendezvous => "behind the attack heading",
                },
            ),
            FindingKind::TightTurns {
                uav_id,
                role,
                left_threats,
                right_threats,
                radius_m,
            } => format!(
                "{uav_id}: near the {} both full turns of radius {radius_m:.1} m meet threats \
                 (left: {}; right: {}): little room to manoeuvre",
                role.name(),
                threat_list(scenario, left_threats),
                threat_list(scenario, right_threats),
            ),
            FindingKind::TooEarly {
                requested_s,
                earliest_s,
                late,
            } => {
                let names: Vec<String> = late
                    .iter()
                    .map(|l| {
                        format!(
                            "{} (must arrive at {:.3} s, earliest {:.3} s)",
                            l.uav_id, l.required_s, l.earliest_s
                        )
                    })
                    .collect();
                format!(
                    "the requested time on target {requested_s:.3} s is too early for {}; the \
                     earliest that can work is {earliest_s:.3} s (before planning, a lower bound)",
                    names.join(", ")
                )
            }
            FindingKind::FixedSpeedWait {
                uav_id,
                extra_m,
                loop_m,
            } => format!(
                "{uav_id}: flies one speed and must lose at most {extra_m:.1} m at the earliest \
                 common time, less than one loop ({loop_m:.1} m): only a detour can absorb it"
            ),
        };
        format!("{level}: {body}")
    }
}

/// Everything [`check_feasibility`] found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Feasibility {
    /// Errors first, then warnings; each group in UAV order.
    pub findings: Vec<Finding>,
    /// Per UAV (scenario order), a lower bound on its path length, metres (the reference
    /// planner's; the straight distance when it could not run).
    pub lower_bound_m: Vec<f64>,
}

impl Feasibility {
    /// No finding is an error.
    pub fn is_feasible(&self) -> bool {
        self.findings.iter().all(|f| f.severity != Severity::Error)
    }

    /// The errors.
    pub fn errors(&self) -> impl Iterator<Item = &Finding> {
        self.findings
            .iter()
            .filter(|f| f.severity == Severity::Error)
    }

    /// The warnings.
    pub fn warnings(&self) -> impl Iterator<Item = &Finding> {
        self.findings
            .iter()
            .filter(|f| f.severity == Severity::Warning)
    }

    /// Every finding in words, one per line.
    pub fn display<'a>(&'a self, scenario: &'a ValidScenario) -> impl fmt::Display + 'a {
        Lines(self, scenario)
    }
}

struct Lines<'a>(&'a Feasibility, &'a ValidScenario);

impl fmt::Display for Lines<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for finding in &self.0.findings {
            writeln!(f, "{}", finding.text(self.1))?;
        }
        Ok(())
    }
}

/// Runs every feasibility check on `scenario` (see the [module docs](self)).
pub fn check_feasibility(scenario: &ValidScenario) -> Feasibility {
    let mut findings = Vec::new();
    let mut lower_bound_m = Vec::with_capacity(scenario.uavs().len());
    for uav in scenario.uavs() {
        let (bound, reach_finding) = reach::check_reach(scenario, uav);
        lower_bound_m.push(bound);
        findings.extend(reach_finding);
        findings.extend(pose::check_poses(uav));
    }
    findings.extend(timing::check_timing(scenario, &lower_bound_m));
    findings.sort_by_key(|f| f.severity);
    Feasibility {
        findings,
        lower_bound_m,
    }
}
