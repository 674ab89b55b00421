//! # sead-swarm
//!
//! SKELETON: the public API below is the contract other crates code against; bodies marked
//! `todo!()` are being implemented (issue 5).
#![allow(missing_docs)]

/// The generator every random choice comes from.
pub type SwarmRng = rand_pcg::Pcg64;

/// A generator from a seed.
pub fn rng_from_seed(seed: u64) -> SwarmRng {
    let _ = seed;
    todo!()
}

/// An independent stream `stream` derived from `master_seed` (per run, per UAV).
pub fn derive_rng(master_seed: u64, stream: u64) -> SwarmRng {
    let _ = (master_seed, stream);
    todo!()
}

/// A box-bounded minimisation problem.
pub trait Problem: Sync {
    /// `[low, high]` per dimension.
    fn bounds(&self) -> &[[f64; 2]];
    /// Finite for every `x` in bounds.
    fn cost(&self, x: &[f64]) -> f64;
    /// Population initialisation hook (paper Sec. 4.3.1(ii)): write a feasible individual
    /// into `out` and return `true`, or return `false` when none can be supplied.
    fn feasible_individual(&self, rng: &mut SwarmRng, out: &mut [f64]) -> bool {
        let _ = (rng, out);
        false
    }
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SwarmError {
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter { name: &'static str, reason: String },
}

/// When a run stops.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StopRules {
    pub max_iterations: Option<usize>,
    pub max_evaluations: Option<u64>,
    pub target_cost: Option<f64>,
    pub stall_iterations: Option<usize>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopReason {
    MaxIterations,
    MaxEvaluations,
    TargetCost,
    Stalled,
    Converged,
}

/// What a run returns.
#[derive(Clone, Debug, PartialEq)]
pub struct RunResult {
    pub best_x: Vec<f64>,
    pub best_cost: f64,
    pub iterations: usize,
    pub evaluations: u64,
    pub stop_reason: StopReason,
    /// Best cost after each iteration.
    pub history: Vec<f64>,
}

/// A population method (PSO, Bat, their improved variants). Design is up to the crate.
pub trait Method {}

/// Unchecked parameters of the improved PSO; `Default` gives the documented defaults.
/// `check()` turns them into the validated method.
#[derive(Clone, Debug, Default)]
pub struct ImprovedPsoParams {
    pub population: usize,
}
impl ImprovedPsoParams {
    pub fn check(&self) -> Result<ImprovedPso, SwarmError> {
        todo!()
    }
}
/// The validated improved PSO.
#[derive(Clone, Debug)]
pub struct ImprovedPso;
impl Method for ImprovedPso {}

/// Unchecked parameters of the improved Bat algorithm.
#[derive(Clone, Debug, Default)]
pub struct ImprovedBatParams {
    pub population: usize,
}
impl ImprovedBatParams {
    pub fn check(&self) -> Result<ImprovedBat, SwarmError> {
        todo!()
    }
}
/// The validated improved Bat algorithm.
#[derive(Clone, Debug)]
pub struct ImprovedBat;
impl Method for ImprovedBat {}

// Likewise: PsoParams -> Pso, BatParams -> Bat.

/// Unchecked Nelder-Mead parameters (paper Eqs. 27-32; epsilon = 0.001 by default).
#[derive(Clone, Debug, Default)]
pub struct NelderMeadParams {
    pub tolerance: f64,
}
impl NelderMeadParams {
    pub fn check(&self) -> Result<NelderMead, SwarmError> {
        todo!()
    }
}
/// The validated Nelder-Mead simplex search.
#[derive(Clone, Debug)]
pub struct NelderMead;
impl NelderMead {
    /// Minimises `f` (unbounded) from `x0` with an initial simplex of steps `initial_step`.
    pub fn minimize<F: Fn(&[f64]) -> f64>(
        &self,
        f: F,
        x0: &[f64],
        initial_step: &[f64],
        stop: &StopRules,
    ) -> Result<RunResult, SwarmError> {
        let _ = (f, x0, initial_step, stop);
        todo!()
    }
}

/// Runs `method` on `problem` until `stop`.
pub fn minimize<P: Problem, M: Method>(
    problem: &P,
    method: &M,
    stop: &StopRules,
    rng: &mut SwarmRng,
) -> Result<RunResult, SwarmError> {
    let _ = (problem, method, stop, rng);
    todo!()
}
