//! SI-PPG: swarm-intelligence path-point generation (paper Sec. 4.3, Fig. 9), generic over
//! any sead-swarm method.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use rayon::prelude::*;
use sead_geom::{Point2, Primitive, Segment, ThreatField};
use sead_swarm::{
    ImprovedBat, ImprovedBatParams, ImprovedPso, ImprovedPsoParams, Method, Problem, StopReason,
    StopRules, SwarmRng, fork_rng,
};
use serde::{Deserialize, Serialize};

use crate::path::{chain_exposure_m, chain_intersects, free_space_connected, smooth};
use crate::plan::{PlanStats, prepare};
use crate::problem::{PAPER_PENALTY_DELTA, PathObjective, WaypointProblem};
use crate::{
    InfeasibleReason, PlanOutcome, PlanRequest, PlanStatus, Planner, PpgError, ReferencePlanner,
    SearchBox,
};

/// How many middle waypoints L the swarm planner uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum WaypointCount {
    /// Exactly L waypoints (L >= 1).
    Fixed(usize),
    /// Beyond the paper, which leaves L open: run every L in `min..=max` (each with its own
    /// generator, derived in order from the caller's) and keep the lowest fitness, ties to
    /// the smaller L.
    Auto {
        /// Smallest L tried (>= 1).
        min: usize,
        /// Largest L tried.
        max: usize,
    },
}

/// Configuration of a [`SwarmPlanner`]; `Default` gives the documented defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SwarmPlannerConfig {
    /// L, the number of middle waypoints (default: automatic, 1 to 6).
    pub waypoints: WaypointCount,
    /// Search box, Eqs. (7)-(8) (default 5 km each way).
    pub search_box: SearchBox,
    /// Penalty factor delta of Eqs. (16)-(17), metres (default [`PAPER_PENALTY_DELTA`]: the
    /// paper's 1000 in its unit, the kilometre).
    pub penalty_delta: f64,
    /// What the length term measures (default: the paper's polyline).
    pub objective: PathObjective,
    /// Iterations of the swarm method (default 100, the paper's).
    pub max_iterations: usize,
    /// Cost evaluations of one swarm run (one L) at most (default `None`: no such bound).
    /// With `max_iterations` and the request's deadline it makes the stop rule: the first
    /// reached ends the run, which returns its best so far.
    #[serde(default)]
    pub max_evaluations: Option<u64>,
    /// Beyond the paper: seed one individual of every run with the exact reference path
    /// ([`crate::reference`]) resampled to L waypoints (default `false`; off for the paper
    /// reproductions). Costs one reference plan per request (well under a millisecond on
    /// the paper's fields) and never a worse result: the swarm keeps the best individual.
    #[serde(default)]
    pub reference_seed: bool,
    /// Work bound of one feasible-individual construction (default 32 attempts).
    pub init_attempts: usize,
    /// Grid resolution of the disconnection proof run when no feasible path was found
    /// (default 128 cells per side).
    pub proof_cells: usize,
}

impl Default for SwarmPlannerConfig {
    fn default() -> Self {
        Self {
            waypoints: WaypointCount::Auto { min: 1, max: 6 },
            search_box: SearchBox::default(),
            penalty_delta: PAPER_PENALTY_DELTA,
            objective: PathObjective::Polyline,
            max_iterations: 100,
            max_evaluations: None,
            reference_seed: false,
            init_attempts: 32,
            proof_cells: 128,
        }
    }
}

impl SwarmPlannerConfig {
    /// Checks every rule.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] naming the broken field.
    pub fn check(&self) -> Result<(), PpgError> {
        self.search_box.check()?;
        let bad =
            |name: &'static str, reason: String| Err(PpgError::InvalidParameter { name, reason });
        match self.waypoints {
            WaypointCount::Fixed(0) => return bad("waypoints", "L must be >= 1, got 0".into()),
            WaypointCount::Auto { min, max } if min == 0 || max < min => {
                return bad(
                    "waypoints",
                    format!("need 1 <= min <= max, got {min}..={max}"),
                );
            }
            _ => {}
        }
        if !(self.penalty_delta.is_finite() && self.penalty_delta > 0.0) {
            return bad(
                "penalty_delta",
                format!("must be finite and > 0, got {}", self.penalty_delta),
            );
        }
        if self.max_iterations == 0 {
            return bad("max_iterations", "must be >= 1, got 0".into());
        }
        if self.max_evaluations == Some(0) {
            return bad("max_evaluations", "must be >= 1, got 0".into());
        }
        Ok(())
    }
}

/// SI-PPG with any sead-swarm method: IPSO-PPG and IBats-PPG are two instances.
///
/// Paper Sec. 4.3, Fig. 9: encode L waypoints as a 2L vector (Sec. 4), bound it by the search
/// box (Eqs. 7-8), initialise with feasible individuals (Sec. 4.3.1 (ii)), minimise the
/// penalty fitness (Eqs. 15-18), decode the best. The outcome is [`PlanStatus::Exact`] when
/// the polyline (and in Dubins mode the chain) enters no threat, checked exactly;
/// [`PlanStatus::Approximate`] with the best penalised path otherwise, unless a grid flood
/// fill over the request's area (or, without one, every threat and a margin) proves start
/// and goal disconnected ([`InfeasibleReason::Disconnected`]).
///
/// Stop rule per run: `max_iterations`, `max_evaluations` and the request's deadline, the
/// first reached wins; the winning run's rule is in [`crate::PlanStats::stopped_by`].
#[derive(Clone, Debug)]
pub struct SwarmPlanner<M> {
    name: String,
    method: M,
    config: SwarmPlannerConfig,
}

impl<M: Method + Send + Sync> SwarmPlanner<M> {
    /// A planner named `name` running `method` with `config`.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] when `config` fails [`SwarmPlannerConfig::check`].
    pub fn new(
        name: impl Into<String>,
        method: M,
        config: SwarmPlannerConfig,
    ) -> Result<Self, PpgError> {
        config.check()?;
        Ok(Self {
            name: name.into(),
            method,
            config,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &SwarmPlannerConfig {
        &self.config
    }

    /// The method.
    pub fn method(&self) -> &M {
        &self.method
    }
}

/// IPSO-PPG: SI-PPG with sead-swarm's improved PSO of population `population` (paper Sec. 6.1:
/// 200) and the other parameters at their defaults.
///
/// # Errors
/// The swarm parameters or `config` are invalid.
pub fn ipso_ppg(
    population: usize,
    config: SwarmPlannerConfig,
) -> Result<SwarmPlanner<ImprovedPso>, PpgError> {
    let params = ImprovedPsoParams {
        population,
        ..ImprovedPsoParams::default()
    };
    SwarmPlanner::new("IPSO-PPG", params.check()?, config)
}

/// IBats-PPG: SI-PPG with sead-swarm's improved Bat algorithm of population `population`.
///
/// # Errors
/// The swarm parameters or `config` are invalid.
pub fn ibats_ppg(
    population: usize,
    config: SwarmPlannerConfig,
) -> Result<SwarmPlanner<ImprovedBat>, PpgError> {
    let params = ImprovedBatParams {
        population,
        ..ImprovedBatParams::default()
    };
    SwarmPlanner::new("IBats-PPG", params.check()?, config)
}

/// The result of one swarm run with a fixed L.
struct Run {
    fitness: f64,
    waypoints: Vec<sead_geom::Point2>,
    evaluations: u64,
    iterations: usize,
    history: Vec<f64>,
    stop_reason: StopReason,
}

impl<M: Method + Send + Sync> Planner for SwarmPlanner<M> {
    fn name(&self) -> &str {
        &self.name
    }

    fn plan(&self, req: &PlanRequest<'_>, rng: &mut SwarmRng) -> Result<PlanOutcome, PpgError> {
        let t0 = Instant::now();
        let field = match prepare(req)? {
            Ok(field) => field,
            Err(reason) => {
                let stats = PlanStats {
                    elapsed: t0.elapsed(),
                    ..PlanStats::default()
                };
                return Ok(PlanOutcome::infeasible(reason, stats));
            }
        };
        let region = req.region(&self.config.search_box);
        let seed_path = if self.config.reference_seed {
            reference_polyline(req)
        } else {
            None
        };
        let counts: Vec<usize> = match self.config.waypoints {
            WaypointCount::Fixed(l) => vec![l],
            WaypointCount::Auto { min, max } => (min..=max).collect(),
        };
        // Fork the per-L streams in order, then run in parallel: thread count independent.
        let streams: Vec<SwarmRng> = counts.iter().map(|_| fork_rng(rng)).collect();
        let stop = StopRules {
            max_iterations: Some(self.config.max_iterations),
            max_evaluations: self.config.max_evaluations,
            deadline: req.deadline,
            ..StopRules::default()
        };
        let runs: Vec<Result<Run, PpgError>> = counts
            .par_iter()
            .zip(streams.into_par_iter())
            .map(|(&l, mut run_rng)| {
                let problem = WaypointProblem::new(
                    field,
                    req.start,
                    req.goal,
                    l,
                    region,
                    self.config.penalty_delta,
                    self.config.objective,
                    req.r_max_m,
                    self.config.init_attempts,
                );
                let result = match &seed_path {
                    Some(path) => {
                        let seeded = Seeded {
                            inner: &problem,
                            seed: seed_vector(field, path, l),
                            handed_out: AtomicBool::new(false),
                        };
                        sead_swarm::minimize(&seeded, &self.method, &stop, &mut run_rng)?
                    }
                    None => sead_swarm::minimize(&problem, &self.method, &stop, &mut run_rng)?,
                };
                let fitness = problem.terms(&result.best_x).fitness;
                Ok(Run {
                    fitness,
                    waypoints: problem.decode(&result.best_x),
                    evaluations: result.evaluations,
                    iterations: result.iterations,
                    history: result.history,
                    stop_reason: result.stop_reason,
                })
            })
            .collect();
        let mut best: Option<Run> = None;
        let mut evaluations = 0u64;
        let mut iterations = 0usize;
        for run in runs {
            let run = run?;
            evaluations += run.evaluations;
            iterations += run.iterations;
            // Strictly lower fitness wins: ties keep the smaller L (earlier in order).
            if best.as_ref().is_none_or(|b| run.fitness < b.fitness) {
                best = Some(run);
            }
        }
        let mut stats = PlanStats {
            evaluations,
            iterations,
            ..PlanStats::default()
        };
        let Some(best) = best else {
            stats.elapsed = t0.elapsed();
            return Ok(PlanOutcome::infeasible(
                InfeasibleReason::Disconnected,
                stats,
            ));
        };
        stats.best_cost_history = best.history;
        stats.stopped_by = Some(best.stop_reason);
        let mut outcome = PlanOutcome::checked(field, best.waypoints, stats);
        if outcome.status.is_exact() && self.config.objective == PathObjective::DubinsChain {
            let chain = smooth(req, &outcome.waypoints)?;
            if chain_intersects(field, &chain) {
                outcome.status = PlanStatus::Approximate {
                    exposure_m: chain_exposure_m(field, &chain),
                };
            }
        }
        if !outcome.status.is_exact()
            && !free_space_connected(
                field,
                req.start.position,
                req.goal.position,
                req.proof_domain(PROOF_MARGIN_M),
                self.config.proof_cells,
            )
        {
            let stats = outcome.stats.clone();
            outcome = PlanOutcome::infeasible(InfeasibleReason::Disconnected, stats);
        }
        outcome.stats.elapsed = t0.elapsed();
        Ok(outcome)
    }
}

/// How far beyond the threats the disconnection proof looks without an area, metres.
const PROOF_MARGIN_M: f64 = 1_000.0;

/// The reference path of `req` as a threat-free polyline (start and goal included), or
/// `None` when there is none.
fn reference_polyline(req: &PlanRequest<'_>) -> Option<Vec<Point2>> {
    let planner = ReferencePlanner {
        area: req.area,
        ..ReferencePlanner::default()
    };
    let path = planner.reference(req).ok()?;
    Some(path.circumscribed_polyline(core::f64::consts::FRAC_PI_8))
}

/// The middle points of `path` (start and goal included) as a decision vector of `l`
/// waypoints: with fewer middle points than `l`, the longest segments are split in half
/// (the polyline is unchanged); with more, the point whose removal adds the least length is
/// dropped, preferring those whose shortcut clears `field` (exact), until `l` are left.
pub(crate) fn seed_vector(field: &ThreatField, path: &[Point2], l: usize) -> Vec<f64> {
    let mut pts: Vec<Point2> = path.to_vec();
    if pts.len() < 2 {
        return Vec::new();
    }
    while pts.len() < l + 2 {
        let (k, _) = pts
            .windows(2)
            .enumerate()
            .map(|(k, w)| (k, w[0].distance(w[1])))
            .fold((0, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
        let mid = pts[k].lerp(pts[k + 1], 0.5);
        pts.insert(k + 1, mid);
    }
    while pts.len() > l + 2 {
        let (k, _) = (1..pts.len() - 1)
            .map(|k| {
                let added = pts[k - 1].distance(pts[k]) + pts[k].distance(pts[k + 1])
                    - pts[k - 1].distance(pts[k + 1]);
                let shortcut = Primitive::Segment(Segment::new(pts[k - 1], pts[k + 1]));
                // A blocked shortcut ranks after every free one.
                let rank = if field.intersects(&shortcut) {
                    added + 1e12
                } else {
                    added
                };
                (k, rank)
            })
            .fold((1, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
        pts.remove(k);
    }
    pts[1..pts.len() - 1]
        .iter()
        .flat_map(|p| [p.x, p.y])
        .collect()
}

/// A waypoint problem whose first feasible individual is a given seed.
struct Seeded<'p, 'f> {
    inner: &'p WaypointProblem<'f>,
    seed: Vec<f64>,
    handed_out: AtomicBool,
}

impl Problem for Seeded<'_, '_> {
    fn bounds(&self) -> &[[f64; 2]] {
        self.inner.bounds()
    }

    fn cost(&self, x: &[f64]) -> f64 {
        self.inner.cost(x)
    }

    fn cost_below(&self, x: &[f64], bound: f64) -> f64 {
        self.inner.cost_below(x, bound)
    }

    fn feasible_individual(&self, rng: &mut SwarmRng, out: &mut [f64]) -> bool {
        if out.len() == self.seed.len() && !self.handed_out.swap(true, Ordering::Relaxed) {
            out.copy_from_slice(&self.seed);
            return true;
        }
        self.inner.feasible_individual(rng, out)
    }
}
