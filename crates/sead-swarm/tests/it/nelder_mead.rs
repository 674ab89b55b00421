//! Nelder-Mead (paper Sec. 5.2.3, Eqs. 27-32).

use sead_swarm::functions::{rosenbrock, sphere};
use sead_swarm::{ConvergenceTest, NelderMeadParams, StopReason, StopRules};

#[test]
fn nelder_mead_converges_on_rosenbrock_from_the_standard_start() {
    let nm = NelderMeadParams {
        tolerance: 1e-10,
        ..Default::default()
    }
    .check()
    .unwrap();
    let r = nm
        .minimize(rosenbrock, &[-1.2, 1.0], &[0.1, 0.1], &StopRules::default())
        .unwrap();
    assert_eq!(r.stop_reason, StopReason::Converged);
    assert!(r.best_cost < 1e-8, "{}", r.best_cost);
    assert!(
        (r.best_x[0] - 1.0).abs() < 1e-3 && (r.best_x[1] - 1.0).abs() < 1e-3,
        "{:?}",
        r.best_x
    );
    assert!(r.history.windows(2).all(|w| w[1] <= w[0]));
    assert_eq!(r.history.len(), r.iterations + 1);
    assert!(r.evaluations < 1000, "{}", r.evaluations);
}

#[test]
fn paper_epsilon_stops_when_simplex_values_agree_to_1e_3() {
    // Default epsilon = 0.001 (the paper's value after Eq. 32).
    let nm = NelderMeadParams::default().check().unwrap();
    let r = nm
        .minimize(rosenbrock, &[-1.2, 1.0], &[0.1, 0.1], &StopRules::default())
        .unwrap();
    assert_eq!(r.stop_reason, StopReason::Converged);
    assert!(r.best_cost < 0.1, "{}", r.best_cost);
}

#[test]
fn centroid_deviation_test_also_converges() {
    let nm = NelderMeadParams {
        tolerance: 1e-10,
        convergence: ConvergenceTest::CentroidDeviation,
        ..Default::default()
    }
    .check()
    .unwrap();
    let r = nm
        .minimize(rosenbrock, &[-1.2, 1.0], &[0.1, 0.1], &StopRules::default())
        .unwrap();
    assert_eq!(r.stop_reason, StopReason::Converged);
    assert!(r.best_cost < 1e-7, "{}", r.best_cost);
}

#[test]
fn nelder_mead_counts_evaluations_and_respects_budgets() {
    use std::cell::Cell;
    let calls = Cell::new(0u64);
    let f = |x: &[f64]| {
        calls.set(calls.get() + 1);
        sphere(x)
    };
    let nm = NelderMeadParams {
        tolerance: 1e-30,
        ..Default::default()
    }
    .check()
    .unwrap();
    let r = nm
        .minimize(f, &[3.0, -2.0, 1.0], &[1.0; 3], &StopRules::evaluations(57))
        .unwrap();
    assert_eq!(r.stop_reason, StopReason::MaxEvaluations);
    assert_eq!(r.evaluations, 57);
    assert_eq!(calls.get(), 57);
    let r = nm
        .minimize(
            sphere,
            &[3.0, -2.0, 1.0],
            &[1.0; 3],
            &StopRules::iterations(10),
        )
        .unwrap();
    assert_eq!(r.stop_reason, StopReason::MaxIterations);
    assert_eq!(r.iterations, 10);
    // Unbounded stop rules: the default cap of 200 n iterations applies.
    let r = nm
        .minimize(sphere, &[3.0, -2.0], &[1.0; 2], &StopRules::default())
        .unwrap();
    assert!(r.iterations <= 400);
}

#[test]
fn nelder_mead_minimises_a_shifted_quadratic_in_five_dimensions() {
    let target = [1.0, -2.0, 0.5, 3.0, -1.0];
    let f = |x: &[f64]| {
        x.iter()
            .zip(&target)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
    };
    let nm = NelderMeadParams {
        tolerance: 1e-14,
        ..Default::default()
    }
    .check()
    .unwrap();
    let r = nm
        .minimize(f, &[0.0; 5], &[0.5; 5], &StopRules::default())
        .unwrap();
    for (a, b) in r.best_x.iter().zip(&target) {
        assert!((a - b).abs() < 1e-4);
    }
}
