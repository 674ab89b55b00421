//! Each method reaches a documented threshold on sphere, Rosenbrock and Rastrigin at
//! dimension 8 and 30 within a fixed budget (40 individuals, 500 iterations, i.e. about
//! 20 000 evaluations) in at least 9 of 10 seeds.
//!
//! The thresholds are chosen per method, honestly: the basic Bat algorithm (Yang 2010,
//! taken literally) is far weaker than PSO, and its thresholds say so. For scale, a
//! uniform random point costs about 3.3e3 n (sphere on [-100, 100]^n), 1e7 n (Rosenbrock
//! on [-30, 30]^n) and 28 n (Rastrigin on [-5.12, 5.12]^n).

use crate::common::AnyMethod;
use sead_swarm::functions::TestFunction;
use sead_swarm::{StopRules, rng_from_seed};

const POPULATION: usize = 40;
const ITERATIONS: usize = 500;
const SEEDS: u64 = 10;
const REQUIRED: usize = 9;

/// `(function, dimension, threshold)` per method: success is `best_cost <= threshold`.
type Table = [(TestFunction, usize, f64); 6];

const PSO: Table = [
    (TestFunction::Sphere, 8, 1e-20),
    (TestFunction::Sphere, 30, 1e-3),
    (TestFunction::Rosenbrock, 8, 10.0),
    (TestFunction::Rosenbrock, 30, 500.0),
    (TestFunction::Rastrigin, 8, 8.0),
    (TestFunction::Rastrigin, 30, 150.0),
];

const IPSO: Table = [
    (TestFunction::Sphere, 8, 1e-20),
    (TestFunction::Sphere, 30, 1e-2),
    (TestFunction::Rosenbrock, 8, 10.0),
    (TestFunction::Rosenbrock, 30, 500.0),
    (TestFunction::Rastrigin, 8, 8.0),
    (TestFunction::Rastrigin, 30, 150.0),
];

const BAT: Table = [
    (TestFunction::Sphere, 8, 50.0),
    (TestFunction::Sphere, 30, 100.0),
    (TestFunction::Rosenbrock, 8, 500.0),
    (TestFunction::Rosenbrock, 30, 5000.0),
    (TestFunction::Rastrigin, 8, 80.0),
    (TestFunction::Rastrigin, 30, 450.0),
];

const IBAT: Table = [
    (TestFunction::Sphere, 8, 1e-5),
    (TestFunction::Sphere, 30, 2.0),
    (TestFunction::Rosenbrock, 8, 30.0),
    (TestFunction::Rosenbrock, 30, 1000.0),
    (TestFunction::Rastrigin, 8, 20.0),
    (TestFunction::Rastrigin, 30, 120.0),
];

fn check(method_index: usize, table: &Table) {
    let method = &AnyMethod::all(POPULATION)[method_index];
    let stop = StopRules::iterations(ITERATIONS);
    for &(function, dim, threshold) in table {
        let problem = function.problem(dim).unwrap();
        let costs: Vec<f64> = (0..SEEDS)
            .map(|seed| {
                method
                    .run(&problem, &stop, &mut rng_from_seed(seed))
                    .unwrap()
                    .best_cost
            })
            .collect();
        let successes = costs.iter().filter(|&&c| c <= threshold).count();
        assert!(
            successes >= REQUIRED,
            "{} on {} d{dim}: {successes}/{SEEDS} reach {threshold:e}: {costs:?}",
            method.name(),
            function.name(),
        );
    }
}

#[test]
fn pso_reaches_its_thresholds_in_9_of_10_seeds() {
    check(0, &PSO);
}

#[test]
fn improved_pso_reaches_its_thresholds_in_9_of_10_seeds() {
    check(1, &IPSO);
}

#[test]
fn bat_reaches_its_thresholds_in_9_of_10_seeds() {
    check(2, &BAT);
}

#[test]
fn improved_bat_reaches_its_thresholds_in_9_of_10_seeds() {
    check(3, &IBAT);
}
