//! The Bat algorithm (Yang 2010) and the improved Bat algorithm.
//!
//! Bat algorithm, X.-S. Yang, "A New Metaheuristic Bat-Inspired Algorithm", in Nature
//! Inspired Cooperative Strategies for Optimization (NICSO 2010), Studies in
//! Computational Intelligence 284, Springer, pp. 65-74. Its Eqs. (2)-(6):
//!
//! ```text
//! f_i = f_min + (f_max - f_min) beta,          beta ~ U(0, 1)          (2)
//! v_i^t = v_i^{t-1} + (x_i^t - x_*) f_i                                 (3)
//! x_i^t = x_i^{t-1} + v_i^t          (the NEW velocity)                 (4)
//! if rand > r_i:  x_new = x_* + eps A^t,  eps ~ U(-1, 1)^n, A^t = mean loudness  (5)
//! if rand < A_i and f(x_new) < f(x_i): accept, A_i <- alpha A_i,
//!                                      r_i <- r_i^0 (1 - exp(-gamma t))         (6)
//! ```
//!
//! Notes on the reading: Eq. (3) with `f >= 0` pushes a bat away from `x_*` (Yang's
//! reference MATLAB code draws `Q = Qmin + (Qmin - Qmax) rand`, a negative frequency,
//! which turns it into an attraction; a negative `frequency_min`/`frequency_max` gives
//! that behaviour here). "Improves" in the acceptance is read as in Yang's reference code:
//! better than the bat's own current solution. `eps` is scaled by `walk_scale` times the
//! box width so that the parameter is unit-free. The population moves synchronously: all
//! moves are drawn (one thread, bat order), the batch is evaluated in parallel, then the
//! acceptances are applied in bat order; `x_*` is the best point at the start of the
//! iteration.
//!
//! The acceptance draw of Eq. (6) is made with the move, before the evaluation: a candidate
//! whose draw is not below its bat's loudness is never accepted, and its cost matters only
//! if it beats the best point, so the batch is evaluated with
//! [`Evaluator::evaluate_batch_below`] (a problem may stop early on such a candidate, see
//! [`Problem::cost_below`]). Every decision and every result is the same as with exact
//! costs.

use rand::Rng;

use crate::error::{finite, in_range, non_negative, positive};
use crate::pso::{DEFAULT_FEASIBLE_FRACTION, check_population};
use crate::rng::{levy_step, uniform};
use crate::runner::{Evaluator, Method, Progress};
use crate::{Problem, SwarmError, SwarmRng};

/// Default population of both Bat variants.
pub const DEFAULT_BAT_POPULATION: usize = 40;

/// Unchecked parameters of the Bat algorithm (Yang 2010).
///
/// Defaults from Yang (2010), Sec. 3-4: `f_min = 0`, `f_max = 2`, `A_0 = 1`, `r_0 = 0.5`,
/// `alpha = gamma = 0.9`; local walk width 0.1 of the box (Yang's `eps` is in problem
/// units); 40 bats.
///
/// ```
/// let bat = sead_swarm::BatParams::default().check()?;
/// # Ok::<(), sead_swarm::SwarmError>(())
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BatParams {
    /// Number of bats (N_P), at least 1.
    pub population: usize,
    /// Lowest frequency (f_min).
    pub frequency_min: f64,
    /// Highest frequency (f_max), `>= frequency_min`.
    pub frequency_max: f64,
    /// Initial loudness of every bat (A_0), `>= 0`.
    pub loudness_initial: f64,
    /// Initial (and asymptotic) pulse rate of every bat (r_0), in `[0, 1]`.
    pub pulse_rate_initial: f64,
    /// Loudness decay on acceptance (alpha), in `(0, 1]`.
    pub loudness_decay: f64,
    /// Pulse-rate growth constant (gamma), `> 0`.
    pub pulse_rate_growth: f64,
    /// Width of the local walk as a fraction of the box width, `> 0`.
    pub walk_scale: f64,
    /// Fraction `zeta` of the initial population taken from
    /// [`Problem::feasible_individual`] (paper Sec. 4.3.1(ii)), in `[0, 1]`.
    pub feasible_fraction: f64,
}

impl Default for BatParams {
    fn default() -> Self {
        Self {
            population: DEFAULT_BAT_POPULATION,
            frequency_min: 0.0,
            frequency_max: 2.0,
            loudness_initial: 1.0,
            pulse_rate_initial: 0.5,
            loudness_decay: 0.9,
            pulse_rate_growth: 0.9,
            walk_scale: 0.1,
            feasible_fraction: DEFAULT_FEASIBLE_FRACTION,
        }
    }
}

impl BatParams {
    /// Validates the parameters.
    ///
    /// # Errors
    /// [`SwarmError::PopulationTooSmall`], [`SwarmError::NegativeCoefficient`],
    /// [`SwarmError::NonFiniteParameter`], [`SwarmError::OutOfRange`],
    /// [`SwarmError::InvalidParameter`] (`frequency_min > frequency_max`, a zero
    /// walk width or growth constant).
    pub fn check(&self) -> Result<Bat, SwarmError> {
        let core = BatCore {
            population: check_population(self.population)?,
            frequency: check_frequencies(self.frequency_min, self.frequency_max)?,
            loudness_initial: non_negative("loudness_initial", self.loudness_initial)?,
            pulse_rate_initial: in_range("pulse_rate_initial", self.pulse_rate_initial, 0.0, 1.0)?,
            loudness_decay: check_decay(self.loudness_decay)?,
            pulse_rate_growth: positive("pulse_rate_growth", self.pulse_rate_growth)?,
            walk_scale: positive("walk_scale", self.walk_scale)?,
            feasible_fraction: in_range("feasible_fraction", self.feasible_fraction, 0.0, 1.0)?,
            improved: None,
        };
        Ok(Bat { core })
    }
}

/// The validated Bat algorithm ([`BatParams::check`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Bat {
    core: BatCore,
}

/// Unchecked parameters of the improved Bat algorithm (IBat) the paper's SI-PPG runs
/// (paper Sec. 4.3; the paper does not say what it improved).
///
/// Changes to [`BatParams`], each from the literature:
///
/// 1. **Inertia-weighted velocity with attraction to the best**:
///    `v_i <- w v_i + (x_* - x_i) f_i`, `w` decreasing linearly from 0.9 to 0.4
///    (inertia weight added to the Bat velocity by Yilmaz & Kucuksille 2013, "Improved
///    Bat Algorithm (IBA) on Continuous Optimization Problems", Lecture Notes on Software
///    Engineering 1(3), 279-283, and 2015, Applied Soft Computing 28, 259-275; the
///    schedule of Shi & Eberhart 1998), with the velocity clamped to
///    `max_velocity_fraction` of the box width as in PSO.
/// 2. **Levy-flight local walk**: `x_new = x_* + walk_scale A^t L (high - low)` with
///    `L` a per-coordinate Levy step of index 1.5 (Mantegna 1994), the heavy tail giving
///    occasional long jumps out of a local basin (Levy-flight bat algorithm of Xie, Zhou
///    & Chen 2013, "A Novel Bat Algorithm Based on Differential Operator and Levy Flights
///    Trajectory", Computational Intelligence and Neuroscience 2013, 453812).
/// 3. **Loudness floor**: `A_i` never drops below `loudness_min`, so improving moves are
///    still accepted late in the run (otherwise `A -> 0` freezes the population).
///
/// ```
/// let ibat = sead_swarm::ImprovedBatParams { population: 200, ..Default::default() }.check()?;
/// # Ok::<(), sead_swarm::SwarmError>(())
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ImprovedBatParams {
    /// Number of bats (N_P), at least 1.
    pub population: usize,
    /// Lowest frequency (f_min) (0).
    pub frequency_min: f64,
    /// Highest frequency (f_max), `>= frequency_min` (2).
    pub frequency_max: f64,
    /// Initial loudness (A_0), `>= 0` (1).
    pub loudness_initial: f64,
    /// Smallest loudness, in `[0, loudness_initial]` (0.1).
    pub loudness_min: f64,
    /// Initial and asymptotic pulse rate (r_0), in `[0, 1]` (0.5).
    pub pulse_rate_initial: f64,
    /// Loudness decay on acceptance (alpha), in `(0, 1]` (0.9).
    pub loudness_decay: f64,
    /// Pulse-rate growth constant (gamma), `> 0` (0.9).
    pub pulse_rate_growth: f64,
    /// Inertia weight at the start of the run, `>= 0` (0.9).
    pub inertia_start: f64,
    /// Inertia weight at the end of the run, `>= 0` (0.4).
    pub inertia_end: f64,
    /// Velocity clamp as a fraction of the box width, in `(0, 1]` (0.5).
    pub max_velocity_fraction: f64,
    /// Scale of the Levy walk as a fraction of the box width, `> 0` (0.01).
    pub walk_scale: f64,
    /// Fraction `zeta` of the initial population taken from
    /// [`Problem::feasible_individual`] (paper Sec. 4.3.1(ii)), in `[0, 1]` (0.5).
    pub feasible_fraction: f64,
}

impl Default for ImprovedBatParams {
    fn default() -> Self {
        Self {
            population: DEFAULT_BAT_POPULATION,
            frequency_min: 0.0,
            frequency_max: 2.0,
            loudness_initial: 1.0,
            loudness_min: 0.1,
            pulse_rate_initial: 0.5,
            loudness_decay: 0.9,
            pulse_rate_growth: 0.9,
            inertia_start: 0.9,
            inertia_end: 0.4,
            max_velocity_fraction: 0.5,
            walk_scale: 0.01,
            feasible_fraction: DEFAULT_FEASIBLE_FRACTION,
        }
    }
}

impl ImprovedBatParams {
    /// Validates the parameters.
    ///
    /// # Errors
    /// As [`BatParams::check`]; [`SwarmError::OutOfRange`] for a loudness floor above
    /// the initial loudness or a velocity fraction outside `(0, 1]`.
    pub fn check(&self) -> Result<ImprovedBat, SwarmError> {
        let loudness_initial = non_negative("loudness_initial", self.loudness_initial)?;
        let loudness_min = in_range("loudness_min", self.loudness_min, 0.0, loudness_initial)?;
        let vfrac = in_range(
            "max_velocity_fraction",
            self.max_velocity_fraction,
            0.0,
            1.0,
        )?;
        if vfrac == 0.0 {
            return Err(SwarmError::OutOfRange {
                name: "max_velocity_fraction",
                value: vfrac,
                low: f64::MIN_POSITIVE,
                high: 1.0,
            });
        }
        let core = BatCore {
            population: check_population(self.population)?,
            frequency: check_frequencies(self.frequency_min, self.frequency_max)?,
            loudness_initial,
            pulse_rate_initial: in_range("pulse_rate_initial", self.pulse_rate_initial, 0.0, 1.0)?,
            loudness_decay: check_decay(self.loudness_decay)?,
            pulse_rate_growth: positive("pulse_rate_growth", self.pulse_rate_growth)?,
            walk_scale: positive("walk_scale", self.walk_scale)?,
            feasible_fraction: in_range("feasible_fraction", self.feasible_fraction, 0.0, 1.0)?,
            improved: Some(Improvements {
                inertia: [
                    non_negative("inertia_start", self.inertia_start)?,
                    non_negative("inertia_end", self.inertia_end)?,
                ],
                max_velocity_fraction: vfrac,
                loudness_min,
            }),
        };
        Ok(ImprovedBat { core })
    }
}

/// The validated improved Bat algorithm ([`ImprovedBatParams::check`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ImprovedBat {
    core: BatCore,
}

fn check_frequencies(min: f64, max: f64) -> Result<[f64; 2], SwarmError> {
    finite("frequency_min", min)?;
    finite("frequency_max", max)?;
    if min > max {
        return Err(SwarmError::InvalidParameter {
            name: "frequency_max",
            reason: format!("must be >= frequency_min = {min}, got {max}"),
        });
    }
    Ok([min, max])
}

fn check_decay(value: f64) -> Result<f64, SwarmError> {
    non_negative("loudness_decay", value)?;
    in_range("loudness_decay", value, f64::MIN_POSITIVE, 1.0)
}

#[derive(Clone, Debug, PartialEq)]
struct Improvements {
    inertia: [f64; 2],
    max_velocity_fraction: f64,
    loudness_min: f64,
}

#[derive(Clone, Debug, PartialEq)]
struct BatCore {
    population: usize,
    frequency: [f64; 2],
    loudness_initial: f64,
    pulse_rate_initial: f64,
    loudness_decay: f64,
    pulse_rate_growth: f64,
    walk_scale: f64,
    feasible_fraction: f64,
    improved: Option<Improvements>,
}

/// The colony between iterations, in preallocated row-by-row buffers.
#[derive(Clone, Debug)]
pub struct BatState {
    x: Vec<f64>,
    v: Vec<f64>,
    cost: Vec<f64>,
    candidate: Vec<f64>,
    candidate_cost: Vec<f64>,
    accept_draw: Vec<f64>,
    /// Per candidate, the cost below which its exact value matters (see `step`).
    needed: Vec<f64>,
    loudness: Vec<f64>,
    pulse_rate: Vec<f64>,
    best: Vec<f64>,
    width: Vec<f64>,
    feasible_supplied: usize,
}

impl BatState {
    /// How many initial individuals came from [`Problem::feasible_individual`].
    pub fn feasible_supplied(&self) -> usize {
        self.feasible_supplied
    }
}

impl BatCore {
    fn init<P: Problem + ?Sized>(
        &self,
        eval: &mut Evaluator<'_, P>,
        rng: &mut SwarmRng,
    ) -> Result<BatState, SwarmError> {
        let n = self.population;
        let dim = eval.dim();
        let mut x = vec![0.0; n * dim];
        let feasible_supplied = eval.sample_population(self.feasible_fraction, &mut x, rng);
        let mut cost = vec![0.0; n];
        eval.evaluate_batch(&x, &mut cost)?;
        Ok(BatState {
            candidate: x.clone(),
            x,
            v: vec![0.0; n * dim],
            cost,
            candidate_cost: vec![0.0; n],
            accept_draw: vec![0.0; n],
            needed: vec![0.0; n],
            loudness: vec![self.loudness_initial; n],
            pulse_rate: vec![self.pulse_rate_initial; n],
            best: eval.best_x().to_vec(),
            width: eval.bounds().iter().map(|&[lo, hi]| hi - lo).collect(),
            feasible_supplied,
        })
    }

    fn step<P: Problem + ?Sized>(
        &self,
        s: &mut BatState,
        eval: &mut Evaluator<'_, P>,
        progress: Progress,
        rng: &mut SwarmRng,
    ) -> Result<(), SwarmError> {
        let dim = eval.dim();
        let bounds = eval.bounds();
        let n = self.population;
        s.best.clear();
        s.best.extend_from_slice(eval.best_x());
        let mean_loudness = s.loudness.iter().sum::<f64>() / n as f64;
        let inertia = self
            .improved
            .as_ref()
            .map(|imp| progress.lerp(imp.inertia[0], imp.inertia[1]));
        for i in 0..n {
            let x = &s.x[i * dim..(i + 1) * dim];
            let v = &mut s.v[i * dim..(i + 1) * dim];
            let cand = &mut s.candidate[i * dim..(i + 1) * dim];
            let beta: f64 = rng.random();
            let f = self.frequency[0] + (self.frequency[1] - self.frequency[0]) * beta;
            match (&self.improved, inertia) {
                (Some(imp), Some(w)) => {
                    for d in 0..dim {
                        let vmax = imp.max_velocity_fraction * s.width[d];
                        v[d] = (w * v[d] + (s.best[d] - x[d]) * f).clamp(-vmax, vmax);
                        let [lo, hi] = bounds[d];
                        cand[d] = (x[d] + v[d]).clamp(lo, hi);
                    }
                }
                _ => {
                    for d in 0..dim {
                        // Yang (2010) Eqs. (3)-(4): the position moves by the NEW velocity.
                        v[d] += (x[d] - s.best[d]) * f;
                        let [lo, hi] = bounds[d];
                        cand[d] = (x[d] + v[d]).clamp(lo, hi);
                    }
                }
            }
            let pulse: f64 = rng.random();
            if pulse > s.pulse_rate[i] {
                // Local walk around the best (Eq. (5)).
                let step = self.walk_scale * mean_loudness;
                for d in 0..dim {
                    let eps = if self.improved.is_some() {
                        levy_step(rng)
                    } else {
                        uniform(rng, -1.0, 1.0)
                    };
                    let [lo, hi] = bounds[d];
                    cand[d] = (s.best[d] + eps * step * s.width[d]).clamp(lo, hi);
                }
            }
            s.accept_draw[i] = rng.random();
            // A candidate is accepted only when its draw is below the bat's loudness and
            // it beats the bat's cost; one whose draw is not needs its cost only to see
            // whether it becomes the best point, which the evaluator takes care of.
            s.needed[i] = if s.accept_draw[i] < s.loudness[i] {
                s.cost[i]
            } else {
                f64::NEG_INFINITY
            };
        }
        eval.evaluate_batch_below(&s.candidate, &s.needed, &mut s.candidate_cost)?;
        let t = progress.iteration as f64;
        let floor = self.improved.as_ref().map_or(0.0, |imp| imp.loudness_min);
        for i in 0..n {
            let c = s.candidate_cost[i];
            if s.accept_draw[i] < s.loudness[i] && c < s.cost[i] {
                s.cost[i] = c;
                s.x[i * dim..(i + 1) * dim].copy_from_slice(&s.candidate[i * dim..(i + 1) * dim]);
                s.loudness[i] = (s.loudness[i] * self.loudness_decay).max(floor);
                s.pulse_rate[i] =
                    self.pulse_rate_initial * (1.0 - (-self.pulse_rate_growth * t).exp());
            }
        }
        Ok(())
    }
}

delegate_method!(Bat, BatState, "Bat");

delegate_method!(ImprovedBat, BatState, "IBat");

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // index-based replays read like the equations
mod tests {
    use super::*;
    use crate::functions::TestFunction;
    use crate::rng_from_seed;
    use crate::runner::Parallelism;

    /// Replays one iteration's draws and checks Yang (2010) Eqs. (2)-(4): the velocity
    /// gains `(x_i - x_*) f_i` and the position moves by the NEW velocity.
    #[test]
    fn bat_step_follows_yang_2010_equations() {
        let problem = TestFunction::Sphere.problem(3).unwrap();
        // r_0 = 1: never a local walk, so only Eqs. (2)-(4) act.
        let bat = BatParams {
            population: 4,
            pulse_rate_initial: 1.0,
            ..Default::default()
        }
        .check()
        .unwrap();
        let mut eval = Evaluator::new(&problem, None, Parallelism::Sequential).unwrap();
        let mut rng = rng_from_seed(3);
        let mut s = bat.core.init(&mut eval, &mut rng).unwrap();
        for iteration in 1..=3 {
            let x_star = eval.best_x().to_vec();
            let (x0, v0) = (s.x.clone(), s.v.clone());
            let mut replay = rng.clone();
            let progress = Progress {
                iteration,
                fraction: 0.0,
            };
            bat.core
                .step(&mut s, &mut eval, progress, &mut rng)
                .unwrap();
            for i in 0..4 {
                let beta: f64 = replay.random();
                let f = 0.0 + 2.0 * beta;
                let _pulse: f64 = replay.random();
                let _accept: f64 = replay.random();
                for d in 0..3 {
                    let v = v0[i * 3 + d] + (x0[i * 3 + d] - x_star[d]) * f;
                    assert_eq!(s.v[i * 3 + d], v);
                    let x = (x0[i * 3 + d] + v).clamp(-100.0, 100.0);
                    assert_eq!(s.candidate[i * 3 + d], x);
                }
            }
        }
    }

    #[test]
    fn improved_bat_velocity_is_inertia_weighted_attraction() {
        let problem = TestFunction::Sphere.problem(2).unwrap();
        let ibat = ImprovedBatParams {
            population: 3,
            pulse_rate_initial: 1.0,
            max_velocity_fraction: 1.0,
            ..Default::default()
        }
        .check()
        .unwrap();
        let mut eval = Evaluator::new(&problem, None, Parallelism::Sequential).unwrap();
        let mut rng = rng_from_seed(5);
        let mut s = ibat.core.init(&mut eval, &mut rng).unwrap();
        let x_star = eval.best_x().to_vec();
        let (x0, v0) = (s.x.clone(), s.v.clone());
        let mut replay = rng.clone();
        let progress = Progress {
            iteration: 1,
            fraction: 0.5,
        };
        ibat.core
            .step(&mut s, &mut eval, progress, &mut rng)
            .unwrap();
        let w = 0.9 + (0.4 - 0.9) * 0.5;
        for i in 0..3 {
            let beta: f64 = replay.random();
            let f = 2.0 * beta;
            let _pulse: f64 = replay.random();
            let _accept: f64 = replay.random();
            for d in 0..2 {
                let v = (w * v0[i * 2 + d] + (x_star[d] - x0[i * 2 + d]) * f).clamp(-200.0, 200.0);
                assert_eq!(s.v[i * 2 + d], v);
                assert_eq!(
                    s.candidate[i * 2 + d],
                    (x0[i * 2 + d] + v).clamp(-100.0, 100.0)
                );
            }
        }
    }

    #[test]
    fn local_walk_stays_near_the_best_and_loudness_decays_on_acceptance() {
        let problem = TestFunction::Sphere.problem(2).unwrap();
        // r_0 = 0: always a local walk; A_0 = 1 > every draw: every improvement is accepted.
        let bat = BatParams {
            population: 8,
            pulse_rate_initial: 0.0,
            walk_scale: 0.01,
            ..Default::default()
        }
        .check()
        .unwrap();
        let mut eval = Evaluator::new(&problem, None, Parallelism::Sequential).unwrap();
        let mut rng = rng_from_seed(8);
        let mut s = bat.core.init(&mut eval, &mut rng).unwrap();
        let x_star = eval.best_x().to_vec();
        let before = s.cost.clone();
        bat.core
            .step(
                &mut s,
                &mut eval,
                Progress {
                    iteration: 1,
                    fraction: 0.0,
                },
                &mut rng,
            )
            .unwrap();
        for i in 0..8 {
            for d in 0..2 {
                // |eps| <= 1, mean loudness 1, width 200: within 2 of x_*.
                assert!((s.candidate[i * 2 + d] - x_star[d]).abs() <= 2.0 + 1e-12);
            }
            if s.candidate_cost[i] < before[i] {
                assert_eq!(s.loudness[i], 0.9);
                assert_eq!(s.pulse_rate[i], 0.0);
                assert_eq!(s.cost[i], s.candidate_cost[i]);
            } else {
                assert_eq!(s.loudness[i], 1.0);
                assert_eq!(s.cost[i], before[i]);
            }
        }
    }
}
