//! The run loop: stop rules, evaluation counting, parallel evaluation, observers.

use std::time::Instant;

use rayon::prelude::*;

use crate::{Deadline, Problem, SwarmError, SwarmRng, check_bounds, rng::uniform};

/// When a run stops. Every rule that is `Some` is active; the run stops at the first
/// one that fires (checked after the initialisation and after every iteration) and
/// returns the best point so far, with the rule in [`RunResult::stop_reason`].
///
/// A population run needs `max_iterations`, `max_evaluations` or `deadline`; see
/// [`Runner::run`]. Only `deadline` makes a result depend on the machine (see
/// [`Deadline`]); it is not serialised (an instant means nothing in a file).
///
/// ```
/// let stop = sead_swarm::StopRules { max_iterations: Some(100), ..Default::default() };
/// assert_eq!(stop.max_evaluations, None);
/// ```
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StopRules {
    /// Stop after this many iterations (the initialisation is not an iteration).
    pub max_iterations: Option<usize>,
    /// Never evaluate the cost more than this many times (the runner enforces it exactly:
    /// points of a batch beyond the budget are not evaluated and get `+inf`).
    pub max_evaluations: Option<u64>,
    /// Stop as soon as the best cost is `<=` this value.
    pub target_cost: Option<f64>,
    /// Stop when the best cost has not strictly decreased for this many iterations.
    pub stall_iterations: Option<usize>,
    /// Stop at the first check after this wall-clock instant (the one non-deterministic
    /// rule). The coefficients that vary over a run ([`Progress::fraction`]) follow the
    /// iteration and evaluation budgets only, never the clock.
    #[serde(skip)]
    pub deadline: Option<Deadline>,
}

impl StopRules {
    /// Stop after `iterations` iterations.
    pub fn iterations(iterations: usize) -> Self {
        Self {
            max_iterations: Some(iterations),
            ..Self::default()
        }
    }

    /// Stop after `evaluations` cost evaluations.
    pub fn evaluations(evaluations: u64) -> Self {
        Self {
            max_evaluations: Some(evaluations),
            ..Self::default()
        }
    }

    /// The same rules with `deadline` as well (the earlier one when a deadline is set).
    pub fn with_deadline(mut self, deadline: Option<Deadline>) -> Self {
        self.deadline = Deadline::earliest(self.deadline, deadline);
        self
    }

    /// Checks the rules themselves (not whether the run is bounded).
    ///
    /// # Errors
    /// [`SwarmError::InvalidStopRule`] for `max_evaluations == Some(0)`, a NaN target or
    /// `stall_iterations == Some(0)`.
    pub fn check(&self) -> Result<(), SwarmError> {
        if self.max_evaluations == Some(0) {
            return Err(SwarmError::InvalidStopRule {
                name: "max_evaluations",
                reason: "must be at least 1".into(),
            });
        }
        if self.target_cost.is_some_and(f64::is_nan) {
            return Err(SwarmError::InvalidStopRule {
                name: "target_cost",
                reason: "is NaN".into(),
            });
        }
        if self.stall_iterations == Some(0) {
            return Err(SwarmError::InvalidStopRule {
                name: "stall_iterations",
                reason: "must be at least 1".into(),
            });
        }
        Ok(())
    }

    /// Whether the rules bound the run's length (in work or in wall time).
    pub fn is_bounded(&self) -> bool {
        self.max_iterations.is_some() || self.max_evaluations.is_some() || self.deadline.is_some()
    }

    /// Which rule, if any, fires for the given state. `stalled_for` is the number of
    /// iterations since the best cost last strictly decreased.
    pub(crate) fn reason(
        &self,
        best_cost: f64,
        iterations: usize,
        evaluations: u64,
        stalled_for: usize,
    ) -> Option<StopReason> {
        if self.target_cost.is_some_and(|t| best_cost <= t) {
            Some(StopReason::TargetCost)
        } else if self.max_evaluations.is_some_and(|m| evaluations >= m) {
            Some(StopReason::MaxEvaluations)
        } else if self.max_iterations.is_some_and(|m| iterations >= m) {
            Some(StopReason::MaxIterations)
        } else if self.stall_iterations.is_some_and(|s| stalled_for >= s) {
            Some(StopReason::Stalled)
        } else if self.deadline.is_some_and(|d| d.reached()) {
            Some(StopReason::Deadline)
        } else {
            None
        }
    }
}

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum StopReason {
    /// [`StopRules::max_iterations`] reached.
    MaxIterations,
    /// [`StopRules::max_evaluations`] reached.
    MaxEvaluations,
    /// [`StopRules::target_cost`] reached.
    TargetCost,
    /// No strict improvement for [`StopRules::stall_iterations`] iterations.
    Stalled,
    /// The method's own convergence test passed (Nelder-Mead, paper Eq. (32)).
    Converged,
    /// [`StopRules::deadline`] passed (wall clock: the one non-deterministic stop).
    Deadline,
}

/// What a run returns.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunResult {
    /// The best point evaluated (inside the bounds for a population run).
    pub best_x: Vec<f64>,
    /// Its cost.
    pub best_cost: f64,
    /// Iterations run (the initialisation is not counted).
    pub iterations: usize,
    /// Cost evaluations, all of them (initialisation, moves, mutations, local walks).
    pub evaluations: u64,
    /// The rule that stopped the run.
    pub stop_reason: StopReason,
    /// Best cost after each iteration: `history[0]` after the initialisation,
    /// `history[k]` after iteration `k`, so `history.len() == iterations + 1`.
    /// Never increases.
    pub history: Vec<f64>,
}

/// How far a run is, for methods whose coefficients vary over time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// 1-based index of the iteration being run.
    pub iteration: usize,
    /// Fraction of the run done before this iteration, in `[0, 1]`: the larger of
    /// `(iteration - 1) / (max_iterations - 1)` and `evaluations / max_evaluations`.
    pub fraction: f64,
}

impl Progress {
    fn new(stop: &StopRules, iteration: usize, evaluations: u64) -> Self {
        let by_iterations = stop.max_iterations.map_or(0.0, |m| {
            if m <= 1 {
                0.0
            } else {
                (iteration - 1) as f64 / (m - 1) as f64
            }
        });
        let by_evaluations = stop
            .max_evaluations
            .map_or(0.0, |m| evaluations as f64 / m as f64);
        Self {
            iteration,
            fraction: by_iterations.max(by_evaluations).clamp(0.0, 1.0),
        }
    }

    /// Linear interpolation from `start` (fraction 0) to `end` (fraction 1).
    pub fn lerp(&self, start: f64, end: f64) -> f64 {
        start + (end - start) * self.fraction
    }
}

/// A population method (PSO, Bat, their improved variants).
///
/// A method keeps its population in its own [`Method::State`] and evaluates costs only
/// through the [`Evaluator`], which counts them, keeps the best point and runs batches
/// in parallel. Methods draw every random number sequentially from the `rng` they are
/// given, so a run is bit-identical for any number of rayon threads.
///
/// A new method only moves points and hands batches to the evaluator; the runner does
/// the rest. Pure random search, for example:
///
/// ```
/// use sead_swarm::{functions::TestFunction, minimize, Evaluator, Method, Problem, Progress,
///                  StopRules, SwarmError, SwarmRng, rng_from_seed};
///
/// struct RandomSearch { population: usize }
///
/// impl Method for RandomSearch {
///     type State = (Vec<f64>, Vec<f64>); // positions, costs
///     fn name(&self) -> &'static str { "random" }
///     fn population(&self) -> usize { self.population }
///     fn init<P: Problem + ?Sized>(&self, eval: &mut Evaluator<'_, P>, rng: &mut SwarmRng)
///         -> Result<Self::State, SwarmError> {
///         let mut state = (vec![0.0; self.population * eval.dim()], vec![0.0; self.population]);
///         eval.sample_population(0.0, &mut state.0, rng);
///         eval.evaluate_batch(&state.0, &mut state.1)?;
///         Ok(state)
///     }
///     fn step<P: Problem + ?Sized>(&self, state: &mut Self::State, eval: &mut Evaluator<'_, P>,
///         _progress: Progress, rng: &mut SwarmRng) -> Result<(), SwarmError> {
///         eval.sample_population(0.0, &mut state.0, rng);
///         eval.evaluate_batch(&state.0, &mut state.1)
///     }
/// }
///
/// let problem = TestFunction::Sphere.problem(2)?;
/// let r = minimize(&problem, &RandomSearch { population: 10 }, &StopRules::evaluations(1000),
///                  &mut rng_from_seed(1))?;
/// assert_eq!(r.evaluations, 1000);
/// assert!(r.best_cost < 100.0);
/// # Ok::<(), SwarmError>(())
/// ```
pub trait Method {
    /// The population and whatever else persists between iterations.
    type State: Send;
    /// A short name for reports ("PSO", "IPSO", ...).
    fn name(&self) -> &'static str;
    /// Number of individuals.
    fn population(&self) -> usize;
    /// Draws and evaluates the initial population.
    ///
    /// # Errors
    /// Whatever the evaluator returns (a NaN cost).
    fn init<P: Problem + ?Sized>(
        &self,
        eval: &mut Evaluator<'_, P>,
        rng: &mut SwarmRng,
    ) -> Result<Self::State, SwarmError>;
    /// Runs one iteration.
    ///
    /// # Errors
    /// Whatever the evaluator returns (a NaN cost).
    fn step<P: Problem + ?Sized>(
        &self,
        state: &mut Self::State,
        eval: &mut Evaluator<'_, P>,
        progress: Progress,
        rng: &mut SwarmRng,
    ) -> Result<(), SwarmError>;
}

/// How a batch of cost evaluations is spread over threads. Results never depend on it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Parallelism {
    /// Time the first batch on one thread, then give each rayon task at least ~20 us of
    /// work (cheap costs stay on one thread, costly ones spread over the pool).
    #[default]
    Auto,
    /// Always evaluate on the calling thread.
    Sequential,
    /// Always split batches into one task per individual on the current rayon pool.
    Rayon,
}

/// Work per rayon task that [`Parallelism::Auto`] aims at, seconds.
const AUTO_TASK_WORK_S: f64 = 20e-6;

/// Wraps a problem for a method: counts evaluations, enforces the evaluation budget,
/// keeps the best point and evaluates batches in parallel.
pub struct Evaluator<'a, P: Problem + ?Sized> {
    problem: &'a P,
    bounds: &'a [[f64; 2]],
    evaluations: u64,
    budget: Option<u64>,
    best_x: Vec<f64>,
    best_cost: f64,
    /// Smallest number of evaluations per rayon task; `None` until measured (Auto).
    min_task_len: Option<usize>,
}

impl<'a, P: Problem + ?Sized> Evaluator<'a, P> {
    /// A fresh evaluator (no evaluation yet). `budget` caps the evaluations.
    ///
    /// # Errors
    /// Invalid bounds ([`check_bounds`]).
    pub fn new(
        problem: &'a P,
        budget: Option<u64>,
        parallelism: Parallelism,
    ) -> Result<Self, SwarmError> {
        let bounds = problem.bounds();
        check_bounds(bounds)?;
        Ok(Self {
            problem,
            bounds,
            evaluations: 0,
            budget,
            best_x: Vec::with_capacity(bounds.len()),
            best_cost: f64::INFINITY,
            min_task_len: match parallelism {
                Parallelism::Auto => None,
                Parallelism::Sequential => Some(usize::MAX),
                Parallelism::Rayon => Some(1),
            },
        })
    }

    /// The problem's bounds.
    pub fn bounds(&self) -> &'a [[f64; 2]] {
        self.bounds
    }

    /// Number of dimensions.
    pub fn dim(&self) -> usize {
        self.bounds.len()
    }

    /// Evaluations so far.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Evaluations left in the budget (`None`: unlimited).
    pub fn remaining(&self) -> Option<u64> {
        self.budget.map(|b| b.saturating_sub(self.evaluations))
    }

    /// The best point evaluated so far (empty before the first evaluation).
    pub fn best_x(&self) -> &[f64] {
        &self.best_x
    }

    /// Its cost (`+inf` before the first evaluation).
    pub fn best_cost(&self) -> f64 {
        self.best_cost
    }

    /// Evaluates `costs.len()` points stored row by row in `positions`
    /// (`positions.len() == costs.len() * dim`), in parallel, then updates the best point
    /// scanning the batch in order. Points beyond the evaluation budget are not evaluated
    /// and get `+inf`.
    ///
    /// # Errors
    /// [`SwarmError::NanCost`] if the cost of a point is NaN;
    /// [`SwarmError::DimensionMismatch`] if the buffer sizes disagree.
    pub fn evaluate_batch(
        &mut self,
        positions: &[f64],
        costs: &mut [f64],
    ) -> Result<(), SwarmError> {
        self.evaluate_rows(positions, None, costs)
    }

    /// As [`Evaluator::evaluate_batch`] for a method that needs the cost of point `i` only
    /// when it is below `needed[i]` (`-inf`: not at all, `+inf`: always): point `i` is
    /// evaluated with [`Problem::cost_below`] at the larger of `needed[i]` and the best
    /// cost before the batch. So the best point, the evaluation count and every comparison
    /// `costs[i] < b` with `b <= needed[i]` come out exactly as with
    /// [`Evaluator::evaluate_batch`], while `costs[i]` may hold a value `>= needed[i]`
    /// instead of a cost that is not below it. A problem that does not implement
    /// [`Problem::cost_below`] gets every cost exactly.
    ///
    /// # Errors
    /// As [`Evaluator::evaluate_batch`] (a NaN cost is reported when the problem computes
    /// it; see [`Problem::cost_below`]); [`SwarmError::DimensionMismatch`] also when
    /// `needed.len() != costs.len()`.
    pub fn evaluate_batch_below(
        &mut self,
        positions: &[f64],
        needed: &[f64],
        costs: &mut [f64],
    ) -> Result<(), SwarmError> {
        if needed.len() != costs.len() {
            return Err(SwarmError::DimensionMismatch {
                what: "needed",
                expected: costs.len(),
                got: needed.len(),
            });
        }
        self.evaluate_rows(positions, Some(needed), costs)
    }

    /// The batch evaluation behind [`Evaluator::evaluate_batch`] (`needed = None`: exact
    /// costs) and [`Evaluator::evaluate_batch_below`].
    fn evaluate_rows(
        &mut self,
        positions: &[f64],
        needed: Option<&[f64]>,
        costs: &mut [f64],
    ) -> Result<(), SwarmError> {
        let dim = self.dim();
        if positions.len() != costs.len() * dim {
            return Err(SwarmError::DimensionMismatch {
                what: "positions",
                expected: costs.len() * dim,
                got: positions.len(),
            });
        }
        let n = match self.remaining() {
            Some(r) => costs.len().min(usize::try_from(r).unwrap_or(usize::MAX)),
            None => costs.len(),
        };
        let (live, dead) = costs.split_at_mut(n);
        dead.fill(f64::INFINITY);
        let points = &positions[..n * dim];
        let problem = self.problem;
        // A cost below the best before the batch may become the new best: it is needed
        // exactly whatever the method asks for.
        let best_before = self.best_cost;
        let cost_of = |i: usize, x: &[f64]| match needed {
            None => problem.cost(x),
            Some(needed) => problem.cost_below(x, needed[i].max(best_before)),
        };
        let sequential = |live: &mut [f64]| {
            for (i, (c, x)) in live.iter_mut().zip(points.chunks_exact(dim)).enumerate() {
                *c = cost_of(i, x);
            }
        };
        let min_len = match self.min_task_len {
            Some(m) => m,
            None if n >= 2 => {
                let t0 = Instant::now();
                sequential(live);
                let per_eval_s = t0.elapsed().as_secs_f64() / n as f64;
                let m = if per_eval_s > 0.0 {
                    (AUTO_TASK_WORK_S / per_eval_s).ceil().clamp(1.0, 1e9) as usize
                } else {
                    usize::MAX
                };
                self.min_task_len = Some(m);
                return self.absorb(points, live);
            }
            None => usize::MAX,
        };
        if min_len >= n || rayon::current_num_threads() <= 1 {
            sequential(live);
        } else {
            live.par_iter_mut()
                .zip(points.par_chunks_exact(dim))
                .enumerate()
                .with_min_len(min_len)
                .for_each(|(i, (c, x))| *c = cost_of(i, x));
        }
        self.absorb(points, live)
    }

    /// Counts the evaluated batch and updates the best point, in batch order.
    fn absorb(&mut self, points: &[f64], costs: &[f64]) -> Result<(), SwarmError> {
        let dim = self.dim();
        for (i, (&c, x)) in costs.iter().zip(points.chunks_exact(dim)).enumerate() {
            if c.is_nan() {
                return Err(SwarmError::NanCost {
                    evaluation: self.evaluations + i as u64 + 1,
                });
            }
            if c < self.best_cost || self.best_x.is_empty() {
                self.best_cost = c;
                self.best_x.clear();
                self.best_x.extend_from_slice(x);
            }
        }
        self.evaluations += costs.len() as u64;
        Ok(())
    }

    /// Evaluates one point; `+inf` (not counted) once the budget is spent.
    ///
    /// # Errors
    /// [`SwarmError::NanCost`], [`SwarmError::DimensionMismatch`].
    pub fn evaluate(&mut self, x: &[f64]) -> Result<f64, SwarmError> {
        let mut c = [0.0];
        self.evaluate_batch(x, &mut c)?;
        Ok(c[0])
    }

    /// Fills `positions` (`n` rows of `dim`) with an initial population: the first
    /// `floor(feasible_fraction * n)` rows from [`Problem::feasible_individual`] (paper
    /// Sec. 4.3.1(ii)), clamped into the bounds, and every other row (or a row the
    /// problem could not supply) uniformly in the box. Returns the number of rows the
    /// problem supplied. Evaluates nothing.
    pub fn sample_population(
        &self,
        feasible_fraction: f64,
        positions: &mut [f64],
        rng: &mut SwarmRng,
    ) -> usize {
        let dim = self.dim();
        let n = positions.len() / dim;
        let wanted = ((feasible_fraction * n as f64).floor() as usize).min(n);
        let mut supplied = 0;
        for (i, row) in positions.chunks_exact_mut(dim).enumerate() {
            if i < wanted && self.problem.feasible_individual(rng, row) {
                supplied += 1;
                for (v, &[low, high]) in row.iter_mut().zip(self.bounds) {
                    *v = if v.is_nan() { low } else { v.clamp(low, high) };
                }
            } else {
                for (v, &[low, high]) in row.iter_mut().zip(self.bounds) {
                    *v = uniform(rng, low, high);
                }
            }
        }
        supplied
    }
}

/// What an observer sees after the initialisation (`iteration == 0`) and after every
/// iteration.
#[derive(Clone, Copy, Debug)]
pub struct Observation<'r> {
    /// Iterations done.
    pub iteration: usize,
    /// Evaluations done.
    pub evaluations: u64,
    /// Best cost so far.
    pub best_cost: f64,
    /// Best point so far.
    pub best_x: &'r [f64],
    /// Fraction of the run done, in `[0, 1]`: the larger of `iteration / max_iterations`
    /// and `evaluations / max_evaluations` (for progress bars).
    pub fraction: f64,
}

type Observer<'o> = Box<dyn FnMut(&Observation<'_>) + 'o>;

/// Runs a [`Method`] on a [`Problem`]: owns the loop, the stop rules, the evaluation
/// count and the observers.
///
/// ```
/// use sead_swarm::{functions::TestFunction, PsoParams, Runner, StopRules, rng_from_seed};
/// let problem = TestFunction::Sphere.problem(4)?;
/// let method = PsoParams { population: 20, ..Default::default() }.check()?;
/// let mut curve = Vec::new();
/// let result = Runner::new(&problem, &method)
///     .stop(StopRules::iterations(200))
///     .observe(|o| curve.push(o.best_cost))
///     .run(&mut rng_from_seed(1))?;
/// assert_eq!(curve, result.history);
/// assert_eq!(result.evaluations, 20 * 201);
/// assert!(result.best_cost < 1e-3, "{}", result.best_cost);
/// # Ok::<(), sead_swarm::SwarmError>(())
/// ```
pub struct Runner<'a, 'o, P: Problem + ?Sized, M: Method> {
    problem: &'a P,
    method: &'a M,
    stop: StopRules,
    parallelism: Parallelism,
    observers: Vec<Observer<'o>>,
}

impl<'a, 'o, P: Problem + ?Sized, M: Method> Runner<'a, 'o, P, M> {
    /// A runner with no stop rule yet (set one with [`Runner::stop`]).
    pub fn new(problem: &'a P, method: &'a M) -> Self {
        Self {
            problem,
            method,
            stop: StopRules::default(),
            parallelism: Parallelism::Auto,
            observers: Vec::new(),
        }
    }

    /// Sets the stop rules.
    pub fn stop(mut self, stop: StopRules) -> Self {
        self.stop = stop;
        self
    }

    /// Sets how batches are spread over threads (never changes the result).
    pub fn parallelism(mut self, parallelism: Parallelism) -> Self {
        self.parallelism = parallelism;
        self
    }

    /// Adds an observer, called after the initialisation and after every iteration
    /// (convergence curves, progress bars).
    pub fn observe(mut self, observer: impl FnMut(&Observation<'_>) + 'o) -> Self {
        self.observers.push(Box::new(observer));
        self
    }

    /// Runs to the first stop rule that fires.
    ///
    /// # Errors
    /// [`SwarmError::UnboundedRun`] when none of `max_iterations`, `max_evaluations` and
    /// `deadline` is set; invalid stop rules or bounds; a NaN cost.
    pub fn run(mut self, rng: &mut SwarmRng) -> Result<RunResult, SwarmError> {
        let stop = self.stop.clone();
        stop.check()?;
        if !stop.is_bounded() {
            return Err(SwarmError::UnboundedRun);
        }
        let mut eval = Evaluator::new(self.problem, stop.max_evaluations, self.parallelism)?;
        let mut state = self.method.init(&mut eval, rng)?;
        let mut history = Vec::with_capacity(stop.max_iterations.map_or(64, |m| m + 1));
        history.push(eval.best_cost());
        self.notify(&eval, 0, &stop);
        let mut iterations = 0;
        let mut stalled_for = 0;
        let stop_reason = loop {
            if let Some(reason) = stop.reason(
                eval.best_cost(),
                iterations,
                eval.evaluations(),
                stalled_for,
            ) {
                break reason;
            }
            iterations += 1;
            let progress = Progress::new(&stop, iterations, eval.evaluations());
            let before = eval.best_cost();
            self.method.step(&mut state, &mut eval, progress, rng)?;
            if eval.best_cost() < before {
                stalled_for = 0;
            } else {
                stalled_for += 1;
            }
            history.push(eval.best_cost());
            self.notify(&eval, iterations, &stop);
        };
        Ok(RunResult {
            best_x: eval.best_x().to_vec(),
            best_cost: eval.best_cost(),
            iterations,
            evaluations: eval.evaluations(),
            stop_reason,
            history,
        })
    }

    fn notify(&mut self, eval: &Evaluator<'_, P>, iteration: usize, stop: &StopRules) {
        if self.observers.is_empty() {
            return;
        }
        // Fraction done after `iteration` iterations: iterations / max_iterations or
        // evaluations / max_evaluations, whichever is larger.
        let by_iterations = stop.max_iterations.map_or(0.0, |m| {
            if m == 0 {
                1.0
            } else {
                iteration as f64 / m as f64
            }
        });
        let by_evaluations = stop
            .max_evaluations
            .map_or(0.0, |m| eval.evaluations() as f64 / m as f64);
        let fraction = by_iterations.max(by_evaluations).clamp(0.0, 1.0);
        let obs = Observation {
            iteration,
            evaluations: eval.evaluations(),
            best_cost: eval.best_cost(),
            best_x: eval.best_x(),
            fraction,
        };
        for o in &mut self.observers {
            o(&obs);
        }
    }
}

/// Runs `method` on `problem` until `stop` (a [`Runner`] without observers).
///
/// # Errors
/// See [`Runner::run`].
///
/// ```
/// use sead_swarm::{functions::TestFunction, minimize, PsoParams, StopRules, rng_from_seed};
/// let problem = TestFunction::Sphere.problem(3)?;
/// let pso = PsoParams::default().check()?;
/// let r = minimize(&problem, &pso, &StopRules::iterations(100), &mut rng_from_seed(5))?;
/// assert!(r.best_cost < 1e-6);
/// # Ok::<(), sead_swarm::SwarmError>(())
/// ```
pub fn minimize<P: Problem + ?Sized, M: Method>(
    problem: &P,
    method: &M,
    stop: &StopRules,
    rng: &mut SwarmRng,
) -> Result<RunResult, SwarmError> {
    Runner::new(problem, method).stop(stop.clone()).run(rng)
}
