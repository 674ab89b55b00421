//! Best cost never increases, every evaluated point is in bounds, every evaluation is
//! counted, the feasible-individual hook is used, stop rules fire.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use crate::common::AnyMethod;
use proptest::prelude::*;
use sead_swarm::functions::{TestFunction, rastrigin};
use sead_swarm::{
    ImprovedPsoParams, Problem, Runner, StopReason, StopRules, SwarmRng, minimize, rng_from_seed,
    within_bounds,
};

/// Rastrigin on an asymmetric box that records every call.
struct Recording {
    bounds: Vec<[f64; 2]>,
    calls: AtomicU64,
    out_of_bounds: AtomicBool,
    feasible_calls: AtomicU64,
    feasible: Option<Vec<f64>>,
}

impl Recording {
    fn new(dim: usize, feasible: Option<Vec<f64>>) -> Self {
        Self {
            bounds: (0..dim)
                .map(|d| [-1.0 - d as f64, 0.5 + 0.25 * d as f64])
                .collect(),
            calls: AtomicU64::new(0),
            out_of_bounds: AtomicBool::new(false),
            feasible_calls: AtomicU64::new(0),
            feasible,
        }
    }
}

impl Problem for Recording {
    fn bounds(&self) -> &[[f64; 2]] {
        &self.bounds
    }
    fn cost(&self, x: &[f64]) -> f64 {
        self.calls.fetch_add(1, Ordering::Relaxed);
        if !within_bounds(&self.bounds, x) {
            self.out_of_bounds.store(true, Ordering::Relaxed);
        }
        rastrigin(&x.iter().map(|v| v - 0.3).collect::<Vec<_>>())
    }
    fn feasible_individual(&self, _rng: &mut SwarmRng, out: &mut [f64]) -> bool {
        self.feasible_calls.fetch_add(1, Ordering::Relaxed);
        match &self.feasible {
            Some(f) => {
                out.copy_from_slice(f);
                true
            }
            None => false,
        }
    }
}

#[test]
fn history_never_increases_and_points_stay_in_bounds_for_every_method() {
    for method in AnyMethod::all(17) {
        for seed in 0..3 {
            let problem = Recording::new(5, None);
            let r = method
                .run(
                    &problem,
                    &StopRules::iterations(60),
                    &mut rng_from_seed(seed),
                )
                .unwrap();
            assert!(
                r.history.windows(2).all(|w| w[1] <= w[0]),
                "{}",
                method.name()
            );
            assert_eq!(r.history.len(), r.iterations + 1);
            assert_eq!(*r.history.last().unwrap(), r.best_cost);
            assert!(
                !problem.out_of_bounds.load(Ordering::Relaxed),
                "{}",
                method.name()
            );
            assert!(within_bounds(&problem.bounds, &r.best_x));
            assert_eq!(
                problem.calls.load(Ordering::Relaxed),
                r.evaluations,
                "{}",
                method.name()
            );
            assert_eq!(problem.cost(&r.best_x), r.best_cost);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn in_bounds_and_monotone_on_random_boxes(
        seed in 0u64..1_000,
        lows in proptest::collection::vec(-50.0f64..50.0, 1..6),
        widths in proptest::collection::vec(0.0f64..20.0, 6),
        pop in 1usize..12,
        method_index in 0usize..4,
    ) {
        let bounds: Vec<[f64; 2]> = lows.iter().zip(&widths).map(|(&l, &w)| [l, l + w]).collect();
        let problem = Recording { bounds, ..Recording::new(0, None) };
        let method = &AnyMethod::all(pop)[method_index];
        let r = method.run(&problem, &StopRules::iterations(15), &mut rng_from_seed(seed)).unwrap();
        prop_assert!(!problem.out_of_bounds.load(Ordering::Relaxed));
        prop_assert!(r.history.windows(2).all(|w| w[1] <= w[0]));
        prop_assert_eq!(problem.calls.load(Ordering::Relaxed), r.evaluations);
    }
}

#[test]
fn evaluation_budget_is_exact() {
    for method in AnyMethod::all(13) {
        let problem = Recording::new(4, None);
        let stop = StopRules::evaluations(100);
        let r = method.run(&problem, &stop, &mut rng_from_seed(5)).unwrap();
        assert_eq!(r.evaluations, 100, "{}", method.name());
        assert_eq!(r.stop_reason, StopReason::MaxEvaluations);
        assert_eq!(problem.calls.load(Ordering::Relaxed), 100);
    }
}

#[test]
fn evaluations_count_population_times_iterations_for_plain_methods() {
    let problem = TestFunction::Sphere.problem(3).unwrap();
    let pso = sead_swarm::PsoParams {
        population: 9,
        ..Default::default()
    }
    .check()
    .unwrap();
    let r = minimize(
        &problem,
        &pso,
        &StopRules::iterations(20),
        &mut rng_from_seed(0),
    )
    .unwrap();
    assert_eq!(r.evaluations, 9 * 21);
    assert_eq!(r.iterations, 20);
    assert_eq!(r.stop_reason, StopReason::MaxIterations);
}

#[test]
fn feasible_hook_supplies_floor_zeta_np_individuals() {
    // zeta = 0.35, N_P = 20: floor(7.0) = 7 individuals come from the hook.
    let feasible = vec![0.3, 0.3, 0.3];
    let problem = Recording::new(3, Some(feasible.clone()));
    let ipso = ImprovedPsoParams {
        population: 20,
        feasible_fraction: 0.35,
        ..Default::default()
    }
    .check()
    .unwrap();
    let mut first = None;
    let r = Runner::new(&problem, &ipso)
        .stop(StopRules::iterations(0))
        .observe(|o| first = Some((o.iteration, o.best_cost, o.best_x.to_vec())))
        .run(&mut rng_from_seed(2))
        .unwrap();
    assert_eq!(problem.feasible_calls.load(Ordering::Relaxed), 7);
    // The supplied individual is the optimum of the shifted Rastrigin: it is the best.
    assert_eq!(r.best_x, feasible);
    assert_eq!(first, Some((0, r.best_cost, feasible)));
    for method in AnyMethod::all(10) {
        let problem = Recording::new(3, Some(vec![0.3, 0.3, 0.3]));
        method
            .run(&problem, &StopRules::iterations(1), &mut rng_from_seed(1))
            .unwrap();
        // Default zeta = 0.5.
        assert_eq!(
            problem.feasible_calls.load(Ordering::Relaxed),
            5,
            "{}",
            method.name()
        );
    }
}

#[test]
fn feasible_individual_outside_the_box_is_clamped() {
    let problem = Recording::new(2, Some(vec![100.0, -100.0]));
    let ipso = ImprovedPsoParams {
        population: 4,
        feasible_fraction: 1.0,
        ..Default::default()
    }
    .check()
    .unwrap();
    minimize(
        &problem,
        &ipso,
        &StopRules::iterations(3),
        &mut rng_from_seed(2),
    )
    .unwrap();
    assert!(!problem.out_of_bounds.load(Ordering::Relaxed));
}

#[test]
fn target_and_stall_rules_fire() {
    let problem = TestFunction::Sphere.problem(2).unwrap();
    let ipso = ImprovedPsoParams {
        population: 10,
        ..Default::default()
    }
    .check()
    .unwrap();
    let stop = StopRules {
        max_iterations: Some(10_000),
        target_cost: Some(1e-3),
        ..Default::default()
    };
    let r = minimize(&problem, &ipso, &stop, &mut rng_from_seed(3)).unwrap();
    assert_eq!(r.stop_reason, StopReason::TargetCost);
    assert!(r.best_cost <= 1e-3 && r.iterations < 10_000);

    // A constant cost never improves: the stall rule fires after exactly 4 iterations.
    struct Flat([[f64; 2]; 2]);
    impl Problem for Flat {
        fn bounds(&self) -> &[[f64; 2]] {
            &self.0
        }
        fn cost(&self, _x: &[f64]) -> f64 {
            1.0
        }
    }
    let stop = StopRules {
        max_iterations: Some(100),
        stall_iterations: Some(4),
        ..Default::default()
    };
    for method in AnyMethod::all(5) {
        let r = method
            .run(&Flat([[0.0, 1.0]; 2]), &stop, &mut rng_from_seed(0))
            .unwrap();
        assert_eq!(r.stop_reason, StopReason::Stalled, "{}", method.name());
        assert_eq!(r.iterations, 4);
    }
}

#[test]
fn observer_sees_every_iteration_in_order() {
    let problem = TestFunction::Ackley.problem(3).unwrap();
    let ipso = ImprovedPsoParams {
        population: 8,
        ..Default::default()
    }
    .check()
    .unwrap();
    let seen = Mutex::new(Vec::new());
    let r = Runner::new(&problem, &ipso)
        .stop(StopRules::iterations(12))
        .observe(|o| {
            seen.lock()
                .unwrap()
                .push((o.iteration, o.best_cost, o.fraction))
        })
        .run(&mut rng_from_seed(4))
        .unwrap();
    let seen = seen.into_inner().unwrap();
    assert_eq!(seen.len(), 13);
    for (k, &(it, best, frac)) in seen.iter().enumerate() {
        assert_eq!(it, k);
        assert_eq!(best, r.history[k]);
        assert_eq!(frac, k as f64 / 12.0);
    }
    assert_eq!(seen.last().unwrap().2, 1.0);
}

#[test]
fn infinite_costs_are_allowed() {
    struct Wall([[f64; 2]; 2]);
    impl Problem for Wall {
        fn bounds(&self) -> &[[f64; 2]] {
            &self.0
        }
        fn cost(&self, x: &[f64]) -> f64 {
            if x[0] < 0.0 {
                f64::INFINITY
            } else {
                x[0] * x[0] + x[1] * x[1]
            }
        }
    }
    for method in AnyMethod::all(10) {
        let r = method
            .run(
                &Wall([[-1.0, 1.0]; 2]),
                &StopRules::iterations(50),
                &mut rng_from_seed(9),
            )
            .unwrap();
        assert!(
            r.best_cost.is_finite() && r.best_x[0] >= 0.0,
            "{}",
            method.name()
        );
    }
}

/// A passed deadline stops a run after the initialisation with the best so far; a far one
/// changes nothing (the deadline never feeds the method's coefficients); a deadline alone
/// bounds a run; the earliest of two deadlines wins.
#[test]
fn deadline_stops_with_the_best_so_far_and_never_changes_a_result() {
    use sead_swarm::Deadline;
    use std::time::Duration;
    let problem = TestFunction::Rastrigin.problem(3).unwrap();
    let ipso = ImprovedPsoParams {
        population: 12,
        ..Default::default()
    }
    .check()
    .unwrap();
    let passed = StopRules::iterations(1_000).with_deadline(Some(Deadline::after(Duration::ZERO)));
    let r = minimize(&problem, &ipso, &passed, &mut rng_from_seed(9)).unwrap();
    assert_eq!(r.stop_reason, StopReason::Deadline);
    assert_eq!(r.iterations, 0);
    assert_eq!(r.evaluations, 12);
    assert!(r.best_cost.is_finite());

    let plain = StopRules::iterations(50);
    let far = plain
        .clone()
        .with_deadline(Some(Deadline::after(Duration::from_secs(3_600))));
    let a = minimize(&problem, &ipso, &plain, &mut rng_from_seed(9)).unwrap();
    let b = minimize(&problem, &ipso, &far, &mut rng_from_seed(9)).unwrap();
    assert_eq!(a, b);

    let alone =
        StopRules::default().with_deadline(Some(Deadline::after(Duration::from_millis(20))));
    assert!(alone.is_bounded());
    let r = minimize(&problem, &ipso, &alone, &mut rng_from_seed(9)).unwrap();
    assert_eq!(r.stop_reason, StopReason::Deadline);

    let near = Deadline::after(Duration::from_millis(1));
    let later = Deadline::after(Duration::from_secs(60));
    assert_eq!(Deadline::earliest(Some(later), Some(near)), Some(near));
    assert_eq!(Deadline::earliest(None, Some(later)), Some(later));
}

/// A problem whose [`Problem::cost_below`] answers every cost that is not below the bound
/// with an adversarial value at or above it (the bound itself, the next float, or `+inf`),
/// and counts how often it did.
struct Bounded {
    inner: sead_swarm::functions::TestProblem,
    not_exact: AtomicU64,
}

impl Problem for Bounded {
    fn bounds(&self) -> &[[f64; 2]] {
        self.inner.bounds()
    }
    fn cost(&self, x: &[f64]) -> f64 {
        self.inner.cost(x)
    }
    fn cost_below(&self, x: &[f64], bound: f64) -> f64 {
        let c = self.inner.cost(x);
        if c < bound {
            return c;
        }
        self.not_exact.fetch_add(1, Ordering::Relaxed);
        match x[0].to_bits() % 3 {
            0 => bound,
            1 if bound.is_finite() => f64::from_bits(bound.to_bits() + 1).max(bound),
            _ => f64::INFINITY,
        }
    }
}

#[test]
fn bounded_evaluations_change_no_result_of_any_method() {
    let stop = StopRules::iterations(40);
    for method in AnyMethod::all(20) {
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let exact = TestFunction::Rastrigin.problem(4).unwrap();
            let bounded = Bounded {
                inner: TestFunction::Rastrigin.problem(4).unwrap(),
                not_exact: AtomicU64::new(0),
            };
            let a = pool.install(|| method.run(&exact, &stop, &mut rng_from_seed(7)));
            let b = pool.install(|| method.run(&bounded, &stop, &mut rng_from_seed(7)));
            assert_eq!(a.unwrap(), b.unwrap(), "{} on {threads}", method.name());
            let not_exact = bounded.not_exact.load(Ordering::Relaxed);
            // The Bat variants ask for bounded costs, and most of them are not needed.
            if method.name().contains("Bat") {
                assert!(not_exact > 100, "{}: {not_exact}", method.name());
            }
        }
    }
}
