//! Particle swarm optimisation: the standard global-best PSO and the improved PSO.
//!
//! Both share one update (Kennedy & Eberhart 1995; inertia weight of Shi & Eberhart 1998):
//!
//! ```text
//! v_id <- w v_id + c1 r1 (p_id - x_id) + c2 r2 (g_d - x_id),   r1, r2 ~ U(0, 1)
//! v_id <- clamp(v_id, -vmax_d, vmax_d),  vmax_d = max_velocity_fraction * (high_d - low_d)
//! x_id <- x_id + v_id, then the boundary rule
//! ```
//!
//! with `p_i` the particle's best point and `g` the swarm's best point. The swarm moves
//! synchronously: all particles move (random draws in particle order, one thread), the
//! whole swarm is evaluated in parallel, then personal and global bests are updated.

use rand::Rng;

use crate::error::{in_range, non_negative};
use crate::rng::{standard_normal, uniform};
use crate::runner::{Evaluator, Method, Progress};
use crate::{Problem, SwarmError, SwarmRng};

/// What happens to a particle that leaves the box.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Boundary {
    /// Put it on the boundary and zero that velocity component ("absorbing walls").
    #[default]
    Absorb,
    /// Mirror it back into the box and reverse that velocity component.
    Reflect,
    /// Redraw that coordinate uniformly in the box and zero that velocity component.
    Random,
}

/// Default population of both PSO variants.
pub const DEFAULT_PSO_POPULATION: usize = 40;

/// Default `zeta` (paper Sec. 4.3.1(ii)): the paper says only `zeta` is in (0, 1).
pub const DEFAULT_FEASIBLE_FRACTION: f64 = 0.5;

/// Unchecked parameters of the standard global-best PSO.
///
/// Defaults: `w = 0.7298`, `c1 = c2 = 1.49618`, the constriction-equivalent setting of
/// Clerc & Kennedy (2002, IEEE TEC 6(1)) recommended by Eberhart & Shi (2000, CEC);
/// velocity clamp at half the box width; absorbing walls; 40 particles.
///
/// ```
/// let pso = sead_swarm::PsoParams { population: 30, ..Default::default() }.check()?;
/// # Ok::<(), sead_swarm::SwarmError>(())
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PsoParams {
    /// Number of particles (N_P), at least 1.
    pub population: usize,
    /// Inertia weight (w), `>= 0`.
    pub inertia: f64,
    /// Cognitive coefficient (c1, pull towards the particle's own best), `>= 0`.
    pub cognitive: f64,
    /// Social coefficient (c2, pull towards the swarm's best), `>= 0`.
    pub social: f64,
    /// Velocity clamp as a fraction of the box width per dimension, in `(0, 1]`.
    pub max_velocity_fraction: f64,
    /// Boundary handling.
    pub boundary: Boundary,
    /// Fraction `zeta` of the initial population taken from
    /// [`Problem::feasible_individual`] (paper Sec. 4.3.1(ii)), in `[0, 1]`.
    pub feasible_fraction: f64,
}

impl Default for PsoParams {
    fn default() -> Self {
        Self {
            population: DEFAULT_PSO_POPULATION,
            inertia: 0.7298,
            cognitive: 1.49618,
            social: 1.49618,
            max_velocity_fraction: 0.5,
            boundary: Boundary::Absorb,
            feasible_fraction: DEFAULT_FEASIBLE_FRACTION,
        }
    }
}

impl PsoParams {
    /// Validates the parameters.
    ///
    /// # Errors
    /// [`SwarmError::PopulationTooSmall`] for zero particles,
    /// [`SwarmError::NegativeCoefficient`] for a negative coefficient,
    /// [`SwarmError::NonFiniteParameter`] for NaN or infinity,
    /// [`SwarmError::OutOfRange`] for a fraction outside its interval.
    pub fn check(&self) -> Result<Pso, SwarmError> {
        let core = PsoCore {
            population: check_population(self.population)?,
            inertia: [non_negative("inertia", self.inertia)?; 2],
            cognitive: [non_negative("cognitive", self.cognitive)?; 2],
            social: [non_negative("social", self.social)?; 2],
            max_velocity_fraction: check_velocity_fraction(self.max_velocity_fraction)?,
            boundary: self.boundary,
            feasible_fraction: in_range("feasible_fraction", self.feasible_fraction, 0.0, 1.0)?,
            mutation: None,
        };
        Ok(Pso { core })
    }
}

/// The validated standard PSO ([`PsoParams::check`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Pso {
    core: PsoCore,
}

/// Unchecked parameters of the improved PSO (IPSO) the paper's SI-PPG runs (paper
/// Sec. 4.3; the paper does not say what it improved).
///
/// Three well-established improvements over [`PsoParams`]:
///
/// 1. **Linearly decreasing inertia weight**, `w` from 0.9 to 0.4 over the run
///    (Shi & Eberhart 1998, "A modified particle swarm optimizer", IEEE ICEC;
///    Shi & Eberhart 1999, CEC): large steps explore early, small steps refine late.
/// 2. **Time-varying acceleration coefficients (TVAC)**, `c1` from 2.5 to 0.5 and `c2`
///    from 0.5 to 2.5 (Ratnaweera, Halgamuge & Watson 2004, "Self-organizing
///    hierarchical particle swarm optimizer with time-varying acceleration
///    coefficients", IEEE TEC 8(3), 240-255): particles first trust their own memory,
///    later the swarm.
/// 3. **Gaussian mutation of the global best on stagnation** (Higashi & Iba 2003,
///    "Particle swarm optimization with Gaussian mutation", IEEE SIS; the mutation
///    operator of Ratnaweera et al.'s MPSO-TVAC serves the same purpose): when the best
///    cost has not improved for `stagnation_iterations` iterations, `mutation_trials`
///    copies of the best point are mutated, each coordinate with probability `1/n`
///    (at least one), by `N(0, sigma^2)` with `sigma` = `mutation_scale` (interpolated
///    from start to end over the run) times the box width; the mutants are evaluated
///    and the best of them becomes the global best if it is better (and replaces the
///    worst personal best if it beats it, so the swarm's memory keeps it).
///
/// The "fraction of the run" is [`crate::Progress::fraction`] (iterations or evaluations).
///
/// ```
/// let ipso = sead_swarm::ImprovedPsoParams { population: 200, ..Default::default() }.check()?;
/// # Ok::<(), sead_swarm::SwarmError>(())
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ImprovedPsoParams {
    /// Number of particles (N_P), at least 1.
    pub population: usize,
    /// Inertia weight at the start of the run (0.9), `>= 0`.
    pub inertia_start: f64,
    /// Inertia weight at the end of the run (0.4), `>= 0`.
    pub inertia_end: f64,
    /// Cognitive coefficient c1 at the start (2.5), `>= 0`.
    pub cognitive_start: f64,
    /// Cognitive coefficient c1 at the end (0.5), `>= 0`.
    pub cognitive_end: f64,
    /// Social coefficient c2 at the start (0.5), `>= 0`.
    pub social_start: f64,
    /// Social coefficient c2 at the end (2.5), `>= 0`.
    pub social_end: f64,
    /// Velocity clamp as a fraction of the box width per dimension, in `(0, 1]` (0.5).
    pub max_velocity_fraction: f64,
    /// Boundary handling (absorbing).
    pub boundary: Boundary,
    /// Iterations without improvement that trigger the mutation (3), at least 1.
    pub stagnation_iterations: usize,
    /// Mutants per trigger (`0` disables the mutation) (4).
    pub mutation_trials: usize,
    /// Mutation standard deviation at the start, as a fraction of the box width (0.1).
    pub mutation_scale_start: f64,
    /// Mutation standard deviation at the end, as a fraction of the box width (0.001).
    pub mutation_scale_end: f64,
    /// Fraction `zeta` of the initial population taken from
    /// [`Problem::feasible_individual`] (paper Sec. 4.3.1(ii)), in `[0, 1]` (0.5).
    pub feasible_fraction: f64,
}

impl Default for ImprovedPsoParams {
    fn default() -> Self {
        Self {
            population: DEFAULT_PSO_POPULATION,
            inertia_start: 0.9,
            inertia_end: 0.4,
            cognitive_start: 2.5,
            cognitive_end: 0.5,
            social_start: 0.5,
            social_end: 2.5,
            max_velocity_fraction: 0.5,
            boundary: Boundary::Absorb,
            stagnation_iterations: 3,
            mutation_trials: 4,
            mutation_scale_start: 0.1,
            mutation_scale_end: 0.001,
            feasible_fraction: DEFAULT_FEASIBLE_FRACTION,
        }
    }
}

impl ImprovedPsoParams {
    /// Validates the parameters.
    ///
    /// # Errors
    /// As [`PsoParams::check`]; also [`SwarmError::InvalidParameter`] for
    /// `stagnation_iterations == 0`.
    pub fn check(&self) -> Result<ImprovedPso, SwarmError> {
        if self.stagnation_iterations == 0 {
            return Err(SwarmError::InvalidParameter {
                name: "stagnation_iterations",
                reason: "must be at least 1".into(),
            });
        }
        let core = PsoCore {
            population: check_population(self.population)?,
            inertia: [
                non_negative("inertia_start", self.inertia_start)?,
                non_negative("inertia_end", self.inertia_end)?,
            ],
            cognitive: [
                non_negative("cognitive_start", self.cognitive_start)?,
                non_negative("cognitive_end", self.cognitive_end)?,
            ],
            social: [
                non_negative("social_start", self.social_start)?,
                non_negative("social_end", self.social_end)?,
            ],
            max_velocity_fraction: check_velocity_fraction(self.max_velocity_fraction)?,
            boundary: self.boundary,
            feasible_fraction: in_range("feasible_fraction", self.feasible_fraction, 0.0, 1.0)?,
            mutation: (self.mutation_trials > 0)
                .then(|| -> Result<GbestMutation, SwarmError> {
                    Ok(GbestMutation {
                        stagnation_iterations: self.stagnation_iterations,
                        trials: self.mutation_trials,
                        scale: [
                            non_negative("mutation_scale_start", self.mutation_scale_start)?,
                            non_negative("mutation_scale_end", self.mutation_scale_end)?,
                        ],
                    })
                })
                .transpose()?,
        };
        Ok(ImprovedPso { core })
    }
}

/// The validated improved PSO ([`ImprovedPsoParams::check`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ImprovedPso {
    core: PsoCore,
}

pub(crate) fn check_population(population: usize) -> Result<usize, SwarmError> {
    if population == 0 {
        return Err(SwarmError::PopulationTooSmall {
            min: 1,
            got: population,
        });
    }
    Ok(population)
}

fn check_velocity_fraction(value: f64) -> Result<f64, SwarmError> {
    in_range("max_velocity_fraction", value, 0.0, 1.0)?;
    if value == 0.0 {
        return Err(SwarmError::OutOfRange {
            name: "max_velocity_fraction",
            value,
            low: f64::MIN_POSITIVE,
            high: 1.0,
        });
    }
    Ok(value)
}

#[derive(Clone, Debug, PartialEq)]
struct GbestMutation {
    stagnation_iterations: usize,
    trials: usize,
    /// Standard deviation as a fraction of the box width, `[start, end]`.
    scale: [f64; 2],
}

/// Everything both variants share; coefficients are `[start, end]` pairs.
#[derive(Clone, Debug, PartialEq)]
struct PsoCore {
    population: usize,
    inertia: [f64; 2],
    cognitive: [f64; 2],
    social: [f64; 2],
    max_velocity_fraction: f64,
    boundary: Boundary,
    feasible_fraction: f64,
    mutation: Option<GbestMutation>,
}

/// The swarm between iterations (positions, velocities, personal bests), stored row by
/// row in preallocated buffers.
#[derive(Clone, Debug)]
pub struct PsoState {
    x: Vec<f64>,
    v: Vec<f64>,
    cost: Vec<f64>,
    pbest: Vec<f64>,
    pbest_cost: Vec<f64>,
    gbest: Vec<f64>,
    vmax: Vec<f64>,
    stagnant: usize,
    mutants: Vec<f64>,
    mutant_cost: Vec<f64>,
    /// How many initial individuals came from [`Problem::feasible_individual`].
    feasible_supplied: usize,
}

impl PsoState {
    /// How many initial individuals came from [`Problem::feasible_individual`].
    pub fn feasible_supplied(&self) -> usize {
        self.feasible_supplied
    }
}

impl PsoCore {
    fn init<P: Problem + ?Sized>(
        &self,
        eval: &mut Evaluator<'_, P>,
        rng: &mut SwarmRng,
    ) -> Result<PsoState, SwarmError> {
        let n = self.population;
        let dim = eval.dim();
        let bounds = eval.bounds();
        let vmax: Vec<f64> = bounds
            .iter()
            .map(|&[lo, hi]| self.max_velocity_fraction * (hi - lo))
            .collect();
        let mut x = vec![0.0; n * dim];
        let feasible_supplied = eval.sample_population(self.feasible_fraction, &mut x, rng);
        let mut v = vec![0.0; n * dim];
        for row in v.chunks_exact_mut(dim) {
            for (vi, &m) in row.iter_mut().zip(&vmax) {
                *vi = uniform(rng, -m, m);
            }
        }
        let mut cost = vec![0.0; n];
        eval.evaluate_batch(&x, &mut cost)?;
        let trials = self.mutation.as_ref().map_or(0, |m| m.trials);
        Ok(PsoState {
            pbest: x.clone(),
            pbest_cost: cost.clone(),
            x,
            v,
            cost,
            gbest: eval.best_x().to_vec(),
            vmax,
            stagnant: 0,
            mutants: vec![0.0; trials * dim],
            mutant_cost: vec![0.0; trials],
            feasible_supplied,
        })
    }

    fn step<P: Problem + ?Sized>(
        &self,
        s: &mut PsoState,
        eval: &mut Evaluator<'_, P>,
        progress: Progress,
        rng: &mut SwarmRng,
    ) -> Result<(), SwarmError> {
        let dim = eval.dim();
        let bounds = eval.bounds();
        let w = progress.lerp(self.inertia[0], self.inertia[1]);
        let c1 = progress.lerp(self.cognitive[0], self.cognitive[1]);
        let c2 = progress.lerp(self.social[0], self.social[1]);
        s.gbest.clear();
        s.gbest.extend_from_slice(eval.best_x());
        let before = eval.best_cost();
        for ((x, v), p) in
            s.x.chunks_exact_mut(dim)
                .zip(s.v.chunks_exact_mut(dim))
                .zip(s.pbest.chunks_exact(dim))
        {
            for d in 0..dim {
                let r1: f64 = rng.random();
                let r2: f64 = rng.random();
                let vmax = s.vmax[d];
                let vel = (w * v[d] + c1 * r1 * (p[d] - x[d]) + c2 * r2 * (s.gbest[d] - x[d]))
                    .clamp(-vmax, vmax);
                let [lo, hi] = bounds[d];
                let mut pos = x[d] + vel;
                let mut vel = vel;
                if pos < lo || pos > hi {
                    match self.boundary {
                        Boundary::Absorb => {
                            pos = pos.clamp(lo, hi);
                            vel = 0.0;
                        }
                        Boundary::Reflect => {
                            pos = if pos < lo {
                                2.0 * lo - pos
                            } else {
                                2.0 * hi - pos
                            };
                            pos = pos.clamp(lo, hi);
                            vel = -vel;
                        }
                        Boundary::Random => {
                            pos = uniform(rng, lo, hi);
                            vel = 0.0;
                        }
                    }
                }
                x[d] = pos;
                v[d] = vel;
            }
        }
        eval.evaluate_batch(&s.x, &mut s.cost)?;
        for (i, &c) in s.cost.iter().enumerate() {
            if c < s.pbest_cost[i] {
                s.pbest_cost[i] = c;
                s.pbest[i * dim..(i + 1) * dim].copy_from_slice(&s.x[i * dim..(i + 1) * dim]);
            }
        }
        if let Some(m) = &self.mutation {
            if eval.best_cost() < before {
                s.stagnant = 0;
            } else {
                s.stagnant += 1;
            }
            if s.stagnant >= m.stagnation_iterations {
                s.stagnant = 0;
                self.mutate_best(m, s, eval, progress, rng)?;
            }
        }
        Ok(())
    }

    /// Gaussian mutation of the global best (see [`ImprovedPsoParams`]).
    fn mutate_best<P: Problem + ?Sized>(
        &self,
        m: &GbestMutation,
        s: &mut PsoState,
        eval: &mut Evaluator<'_, P>,
        progress: Progress,
        rng: &mut SwarmRng,
    ) -> Result<(), SwarmError> {
        let dim = eval.dim();
        let bounds = eval.bounds();
        let scale = progress.lerp(m.scale[0], m.scale[1]);
        let p_mutate = 1.0 / dim as f64;
        let best = eval.best_x();
        for row in s.mutants.chunks_exact_mut(dim) {
            row.copy_from_slice(best);
            let forced = rng.random_range(0..dim);
            for d in 0..dim {
                let hit: f64 = rng.random();
                if d == forced || hit < p_mutate {
                    let [lo, hi] = bounds[d];
                    row[d] = (row[d] + standard_normal(rng) * scale * (hi - lo)).clamp(lo, hi);
                }
            }
        }
        eval.evaluate_batch(&s.mutants, &mut s.mutant_cost)?;
        // A successful mutant also replaces the worst personal best, so that the swarm's
        // memory keeps it.
        let mut best_mutant = None;
        for (k, &c) in s.mutant_cost.iter().enumerate() {
            if best_mutant.is_none_or(|(_, bc)| c < bc) {
                best_mutant = Some((k, c));
            }
        }
        if let Some((k, c)) = best_mutant {
            let mut worst = 0;
            for (i, &pc) in s.pbest_cost.iter().enumerate() {
                if pc > s.pbest_cost[worst] {
                    worst = i;
                }
            }
            if c < s.pbest_cost[worst] {
                s.pbest_cost[worst] = c;
                s.pbest[worst * dim..(worst + 1) * dim]
                    .copy_from_slice(&s.mutants[k * dim..(k + 1) * dim]);
            }
        }
        Ok(())
    }
}

delegate_method!(Pso, PsoState, "PSO");

delegate_method!(ImprovedPso, PsoState, "IPSO");

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // index-based replays read like the equations
mod tests {
    use super::*;
    use crate::functions::TestFunction;
    use crate::rng_from_seed;
    use crate::runner::Parallelism;

    /// Replays one iteration's draws and checks the velocity and position update.
    #[test]
    fn pso_step_follows_the_inertia_weight_update() {
        let problem = TestFunction::Rastrigin.problem(3).unwrap();
        let pso = PsoParams {
            population: 5,
            max_velocity_fraction: 1.0,
            ..Default::default()
        }
        .check()
        .unwrap();
        let mut eval = Evaluator::new(&problem, None, Parallelism::Sequential).unwrap();
        let mut rng = rng_from_seed(1);
        let mut s = pso.core.init(&mut eval, &mut rng).unwrap();
        for iteration in 1..=3 {
            let g = eval.best_x().to_vec();
            let (x0, v0, p0) = (s.x.clone(), s.v.clone(), s.pbest.clone());
            let mut replay = rng.clone();
            let progress = Progress {
                iteration,
                fraction: 0.0,
            };
            pso.core
                .step(&mut s, &mut eval, progress, &mut rng)
                .unwrap();
            for k in 0..15 {
                let d = k % 3;
                let r1: f64 = replay.random();
                let r2: f64 = replay.random();
                let v =
                    0.7298 * v0[k] + 1.49618 * r1 * (p0[k] - x0[k]) + 1.49618 * r2 * (g[d] - x0[k]);
                let v = v.clamp(-10.24, 10.24);
                let x = x0[k] + v;
                if (-5.12..=5.12).contains(&x) {
                    assert_eq!((s.x[k], s.v[k]), (x, v));
                } else {
                    // Absorbing walls.
                    assert_eq!((s.x[k], s.v[k]), (x.clamp(-5.12, 5.12), 0.0));
                }
            }
            // Personal bests never get worse.
            for i in 0..5 {
                assert!(s.pbest_cost[i] <= s.cost[i]);
            }
        }
    }

    #[test]
    fn improved_pso_coefficients_follow_their_schedules() {
        let ipso = ImprovedPsoParams::default().check().unwrap();
        let at = |fraction| Progress {
            iteration: 1,
            fraction,
        };
        let c = &ipso.core;
        assert_eq!(at(0.0).lerp(c.inertia[0], c.inertia[1]), 0.9);
        assert!((at(1.0).lerp(c.inertia[0], c.inertia[1]) - 0.4).abs() < 1e-15);
        assert_eq!(at(0.5).lerp(c.cognitive[0], c.cognitive[1]), 1.5);
        assert_eq!(at(1.0).lerp(c.social[0], c.social[1]), 2.5);
    }

    #[test]
    fn mutation_fires_after_stagnation_and_is_counted() {
        // A flat cost never improves: every `stagnation_iterations` iterations,
        // `mutation_trials` extra evaluations.
        struct Flat([[f64; 2]; 3]);
        impl Problem for Flat {
            fn bounds(&self) -> &[[f64; 2]] {
                &self.0
            }
            fn cost(&self, _x: &[f64]) -> f64 {
                1.0
            }
        }
        let ipso = ImprovedPsoParams {
            population: 6,
            stagnation_iterations: 2,
            mutation_trials: 3,
            ..Default::default()
        }
        .check()
        .unwrap();
        let r = crate::minimize(
            &Flat([[0.0, 1.0]; 3]),
            &ipso,
            &crate::StopRules::iterations(10),
            &mut rng_from_seed(0),
        )
        .unwrap();
        assert_eq!(r.evaluations, 6 * 11 + 5 * 3);
    }
}
