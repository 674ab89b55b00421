//! # sead-swarm
//!
//! Generic, seeded, parallel metaheuristics for box-bounded minimisation of `f(x)`,
//! `x` in R^n: the standard and improved particle swarm ([`Pso`], [`ImprovedPso`]), the
//! Bat algorithm and an improved Bat algorithm ([`Bat`], [`ImprovedBat`]), and the
//! Nelder-Mead simplex search ([`NelderMead`]). It is what SI-PPG (paper Sec. 4.3,
//! Fig. 9) and the detour maneuver (paper Sec. 5.2.3, Eqs. 27-32) run on.
//!
//! This crate knows nothing of UAVs, geometry or the paper's penalty function: it must not
//! depend on any other sead crate. A [`Problem`] gives bounds and a cost; a [`Method`]
//! moves a population; the [`Runner`] owns the loop, counts every cost evaluation,
//! applies the [`StopRules`], calls observers and returns a [`RunResult`].
//!
//! Invariants:
//! - every random draw comes, sequentially, from the [`SwarmRng`] the caller passes;
//!   only cost evaluations of a population run on rayon, so a run is bit-identical for
//!   any number of threads;
//! - the best cost never increases (`RunResult::history`);
//! - every point a population method evaluates lies inside the bounds;
//! - parameters are validated once (`*Params::check()`), errors are typed
//!   ([`SwarmError`]), nothing panics on user input.
//!
//! | Item | Paper | Source of the method |
//! |---|---|---|
//! | [`ImprovedPso`] | Sec. 4.3, Fig. 9 (IPSO in SI-PPG) | Shi & Eberhart 1998; Ratnaweera et al. 2004; Higashi & Iba 2003 |
//! | [`ImprovedBat`] | Sec. 4.3, Fig. 9 (IBats in SI-PPG) | Yang 2010; Yilmaz & Kucuksille 2013/2015; Xie et al. 2013 |
//! | [`Problem::feasible_individual`] | Sec. 4.3.1(ii), `floor(zeta N_P)` feasible individuals | - |
//! | [`NelderMead`] | Sec. 5.2.3, Eqs. (27)-(32), `epsilon = 0.001` | Nelder & Mead 1965 |
//! | [`Pso`], [`Bat`] | baselines | Kennedy & Eberhart 1995, Clerc & Kennedy 2002; Yang 2010 |
//!
//! ```
//! use sead_swarm::{functions::TestFunction, minimize, ImprovedPsoParams, StopRules, rng_from_seed};
//!
//! let problem = TestFunction::Rastrigin.problem(8)?;
//! let ipso = ImprovedPsoParams { population: 40, ..Default::default() }.check()?;
//! let stop = StopRules { max_iterations: Some(300), ..Default::default() };
//! let result = minimize(&problem, &ipso, &stop, &mut rng_from_seed(42))?;
//! assert_eq!(result.iterations, 300);
//! assert!(result.evaluations >= 301 * 40); // + the evaluations of the best's mutations
//! assert!(result.history.windows(2).all(|w| w[1] <= w[0]));
//! assert!(result.best_cost < 5.0);
//! # Ok::<(), sead_swarm::SwarmError>(())
//! ```

/// `impl Method` for a population method whose work is done by a `core` field with
/// `population`, `init` and `step` (the basic and improved variants share their core and
/// differ only in its parameters).
macro_rules! delegate_method {
    ($method:ty, $state:ty, $name:literal) => {
        impl Method for $method {
            type State = $state;

            fn name(&self) -> &'static str {
                $name
            }

            fn population(&self) -> usize {
                self.core.population
            }

            fn init<P: Problem + ?Sized>(
                &self,
                eval: &mut Evaluator<'_, P>,
                rng: &mut SwarmRng,
            ) -> Result<$state, SwarmError> {
                self.core.init(eval, rng)
            }

            fn step<P: Problem + ?Sized>(
                &self,
                state: &mut $state,
                eval: &mut Evaluator<'_, P>,
                progress: Progress,
                rng: &mut SwarmRng,
            ) -> Result<(), SwarmError> {
                self.core.step(state, eval, progress, rng)
            }
        }
    };
}

mod bat;
mod deadline;
mod error;
pub mod functions;
mod nelder_mead;
mod problem;
mod pso;
mod rng;
mod runner;

pub use bat::{Bat, BatParams, BatState, DEFAULT_BAT_POPULATION, ImprovedBat, ImprovedBatParams};
pub use deadline::Deadline;
pub use error::SwarmError;
pub use nelder_mead::{
    ConvergenceTest, DEFAULT_ITERATIONS_PER_DIMENSION, NelderMead, NelderMeadParams,
};
pub use problem::{Problem, check_bounds, within_bounds};
pub use pso::{
    Boundary, DEFAULT_FEASIBLE_FRACTION, DEFAULT_PSO_POPULATION, ImprovedPso, ImprovedPsoParams,
    Pso, PsoParams, PsoState,
};
pub use rng::{SwarmRng, derive_rng, fork_rng, rng_from_seed};
pub use runner::{
    Evaluator, Method, Observation, Parallelism, Progress, RunResult, Runner, StopReason,
    StopRules, minimize,
};
