//! Helpers shared by the integration tests.

use sead_swarm::{
    Bat, BatParams, ImprovedBat, ImprovedBatParams, ImprovedPso, ImprovedPsoParams, Method,
    Problem, Pso, PsoParams, RunResult, StopRules, SwarmError, SwarmRng, minimize,
};

/// The four population methods, boxed by enum so that tests can loop over them.
#[derive(Clone, Debug)]
pub enum AnyMethod {
    Pso(Pso),
    Ipso(ImprovedPso),
    Bat(Bat),
    Ibat(ImprovedBat),
}

impl AnyMethod {
    pub fn all(population: usize) -> Vec<AnyMethod> {
        vec![
            AnyMethod::Pso(
                PsoParams {
                    population,
                    ..Default::default()
                }
                .check()
                .unwrap(),
            ),
            AnyMethod::Ipso(
                ImprovedPsoParams {
                    population,
                    ..Default::default()
                }
                .check()
                .unwrap(),
            ),
            AnyMethod::Bat(
                BatParams {
                    population,
                    ..Default::default()
                }
                .check()
                .unwrap(),
            ),
            AnyMethod::Ibat(
                ImprovedBatParams {
                    population,
                    ..Default::default()
                }
                .check()
                .unwrap(),
            ),
        ]
    }

    pub fn name(&self) -> &'static str {
        match self {
            AnyMethod::Pso(m) => m.name(),
            AnyMethod::Ipso(m) => m.name(),
            AnyMethod::Bat(m) => m.name(),
            AnyMethod::Ibat(m) => m.name(),
        }
    }

    pub fn run<P: Problem>(
        &self,
        problem: &P,
        stop: &StopRules,
        rng: &mut SwarmRng,
    ) -> Result<RunResult, SwarmError> {
        match self {
            AnyMethod::Pso(m) => minimize(problem, m, stop, rng),
            AnyMethod::Ipso(m) => minimize(problem, m, stop, rng),
            AnyMethod::Bat(m) => minimize(problem, m, stop, rng),
            AnyMethod::Ibat(m) => minimize(problem, m, stop, rng),
        }
    }
}
