//! Invalid parameters, bounds, stop rules and costs give typed errors.

use sead_swarm::functions::{TestFunction, TestProblem};
use sead_swarm::{
    BatParams, ImprovedBatParams, ImprovedPsoParams, NelderMeadParams, Problem, PsoParams,
    StopRules, SwarmError, minimize, rng_from_seed,
};

#[test]
fn zero_population_is_rejected_by_every_method() {
    let e = SwarmError::PopulationTooSmall { min: 1, got: 0 };
    assert_eq!(
        PsoParams {
            population: 0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        e
    );
    assert_eq!(
        ImprovedPsoParams {
            population: 0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        e
    );
    assert_eq!(
        BatParams {
            population: 0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        e
    );
    assert_eq!(
        ImprovedBatParams {
            population: 0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        e
    );
}

#[test]
fn negative_coefficients_are_rejected() {
    let neg = |name| SwarmError::NegativeCoefficient { name, value: -1.0 };
    assert_eq!(
        PsoParams {
            inertia: -1.0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        neg("inertia")
    );
    assert_eq!(
        PsoParams {
            social: -1.0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        neg("social")
    );
    assert_eq!(
        ImprovedPsoParams {
            cognitive_end: -1.0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        neg("cognitive_end")
    );
    assert_eq!(
        ImprovedPsoParams {
            mutation_scale_start: -1.0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        neg("mutation_scale_start")
    );
    assert_eq!(
        BatParams {
            loudness_initial: -1.0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        neg("loudness_initial")
    );
    assert_eq!(
        ImprovedBatParams {
            inertia_start: -1.0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        neg("inertia_start")
    );
    assert_eq!(
        NelderMeadParams {
            tolerance: -1.0,
            ..Default::default()
        }
        .check()
        .unwrap_err(),
        neg("tolerance")
    );
}

#[test]
fn nan_parameters_are_rejected() {
    assert!(matches!(
        PsoParams {
            cognitive: f64::NAN,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::NonFiniteParameter {
            name: "cognitive",
            ..
        })
    ));
    assert!(matches!(
        BatParams {
            frequency_max: f64::NAN,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::NonFiniteParameter {
            name: "frequency_max",
            ..
        })
    ));
    assert!(matches!(
        ImprovedBatParams {
            walk_scale: f64::INFINITY,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::NonFiniteParameter {
            name: "walk_scale",
            ..
        })
    ));
    assert!(matches!(
        NelderMeadParams {
            reflection: f64::NAN,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::NonFiniteParameter {
            name: "reflection",
            ..
        })
    ));
}

#[test]
fn out_of_range_fractions_are_rejected() {
    assert!(matches!(
        PsoParams {
            feasible_fraction: 1.5,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::OutOfRange {
            name: "feasible_fraction",
            ..
        })
    ));
    assert!(matches!(
        PsoParams {
            max_velocity_fraction: 0.0,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::OutOfRange {
            name: "max_velocity_fraction",
            ..
        })
    ));
    assert!(matches!(
        BatParams {
            pulse_rate_initial: 1.1,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::OutOfRange {
            name: "pulse_rate_initial",
            ..
        })
    ));
    assert!(matches!(
        BatParams {
            frequency_min: 3.0,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::InvalidParameter {
            name: "frequency_max",
            ..
        })
    ));
    assert!(matches!(
        ImprovedBatParams {
            loudness_min: 2.0,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::OutOfRange {
            name: "loudness_min",
            ..
        })
    ));
    assert!(matches!(
        ImprovedPsoParams {
            stagnation_iterations: 0,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::InvalidParameter {
            name: "stagnation_iterations",
            ..
        })
    ));
    assert!(matches!(
        NelderMeadParams {
            contraction: 1.0,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::OutOfRange {
            name: "contraction",
            ..
        })
    ));
    assert!(matches!(
        NelderMeadParams {
            expansion: 0.5,
            ..Default::default()
        }
        .check(),
        Err(SwarmError::InvalidParameter {
            name: "expansion",
            ..
        })
    ));
}

struct Boxed(Vec<[f64; 2]>);
impl Problem for Boxed {
    fn bounds(&self) -> &[[f64; 2]] {
        &self.0
    }
    fn cost(&self, x: &[f64]) -> f64 {
        x.iter().sum()
    }
}

#[test]
fn empty_inverted_and_nan_bounds_are_rejected() {
    let pso = PsoParams::default().check().unwrap();
    let stop = StopRules::iterations(3);
    let run = |b: Vec<[f64; 2]>| minimize(&Boxed(b), &pso, &stop, &mut rng_from_seed(0));
    assert_eq!(run(vec![]).unwrap_err(), SwarmError::EmptyBounds);
    assert_eq!(
        run(vec![[0.0, 1.0], [2.0, 1.0]]).unwrap_err(),
        SwarmError::InvalidBounds {
            dim: 1,
            low: 2.0,
            high: 1.0
        }
    );
    assert!(matches!(
        run(vec![[f64::NAN, 1.0]]),
        Err(SwarmError::InvalidBounds { dim: 0, .. })
    ));
    assert!(matches!(
        run(vec![[0.0, f64::INFINITY]]),
        Err(SwarmError::InvalidBounds { dim: 0, .. })
    ));
    // A degenerate interval is a fixed coordinate, not an error.
    let r = run(vec![[0.0, 1.0], [2.0, 2.0]]).unwrap();
    assert_eq!(r.best_x[1], 2.0);
    assert_eq!(
        TestFunction::Sphere.problem(0).unwrap_err(),
        SwarmError::EmptyBounds
    );
    assert!(TestProblem::with_bounds(TestFunction::Sphere, vec![[1.0, -1.0]]).is_err());
}

#[test]
fn unbounded_and_invalid_stop_rules_are_rejected() {
    let p = TestFunction::Sphere.problem(2).unwrap();
    let pso = PsoParams::default().check().unwrap();
    let mut rng = rng_from_seed(0);
    assert_eq!(
        minimize(&p, &pso, &StopRules::default(), &mut rng).unwrap_err(),
        SwarmError::UnboundedRun
    );
    let target_only = StopRules {
        target_cost: Some(0.0),
        ..Default::default()
    };
    assert_eq!(
        minimize(&p, &pso, &target_only, &mut rng).unwrap_err(),
        SwarmError::UnboundedRun
    );
    assert!(matches!(
        minimize(&p, &pso, &StopRules::evaluations(0), &mut rng),
        Err(SwarmError::InvalidStopRule {
            name: "max_evaluations",
            ..
        })
    ));
    let nan_target = StopRules {
        target_cost: Some(f64::NAN),
        ..StopRules::iterations(3)
    };
    assert!(matches!(
        minimize(&p, &pso, &nan_target, &mut rng),
        Err(SwarmError::InvalidStopRule {
            name: "target_cost",
            ..
        })
    ));
    let zero_stall = StopRules {
        stall_iterations: Some(0),
        ..StopRules::iterations(3)
    };
    assert!(matches!(
        minimize(&p, &pso, &zero_stall, &mut rng),
        Err(SwarmError::InvalidStopRule {
            name: "stall_iterations",
            ..
        })
    ));
}

#[test]
fn nan_cost_is_an_error() {
    struct NanAt(Vec<[f64; 2]>);
    impl Problem for NanAt {
        fn bounds(&self) -> &[[f64; 2]] {
            &self.0
        }
        fn cost(&self, x: &[f64]) -> f64 {
            if x[0] > 0.5 { f64::NAN } else { x[0] }
        }
    }
    let pso = PsoParams {
        population: 50,
        ..Default::default()
    }
    .check()
    .unwrap();
    let e = minimize(
        &NanAt(vec![[0.0, 1.0]]),
        &pso,
        &StopRules::iterations(5),
        &mut rng_from_seed(1),
    );
    assert!(matches!(e, Err(SwarmError::NanCost { .. })));
    let nm = NelderMeadParams::default().check().unwrap();
    let e = nm.minimize(|_| f64::NAN, &[0.0], &[1.0], &StopRules::default());
    assert_eq!(e.unwrap_err(), SwarmError::NanCost { evaluation: 1 });
}

#[test]
fn nelder_mead_input_errors() {
    let nm = NelderMeadParams::default().check().unwrap();
    let f = |x: &[f64]| x[0] * x[0];
    let stop = StopRules::default();
    assert_eq!(
        nm.minimize(f, &[], &[], &stop).unwrap_err(),
        SwarmError::EmptyBounds
    );
    assert!(matches!(
        nm.minimize(f, &[0.0, 1.0], &[1.0], &stop),
        Err(SwarmError::DimensionMismatch {
            what: "initial_step",
            expected: 2,
            got: 1
        })
    ));
    assert!(matches!(
        nm.minimize(f, &[f64::NAN], &[1.0], &stop),
        Err(SwarmError::NonFiniteInput {
            what: "x0",
            index: 0,
            ..
        })
    ));
    assert!(matches!(
        nm.minimize(f, &[1.0], &[0.0], &stop),
        Err(SwarmError::InvalidParameter {
            name: "initial_step",
            ..
        })
    ));
}

#[test]
fn params_and_results_round_trip_through_json_with_defaults() {
    let partial: ImprovedPsoParams = serde_json::from_str(r#"{"population": 200}"#).unwrap();
    assert_eq!(
        partial,
        ImprovedPsoParams {
            population: 200,
            ..Default::default()
        }
    );
    let bat: ImprovedBatParams = serde_json::from_str(r#"{"walk_scale": 0.02}"#).unwrap();
    assert_eq!(bat.walk_scale, 0.02);
    assert!(serde_json::from_str::<PsoParams>(r#"{"populaton": 3}"#).is_err());
    let nm: NelderMeadParams = serde_json::from_str("{}").unwrap();
    assert_eq!(nm.tolerance, 0.001);
    let p = TestFunction::Sphere.problem(2).unwrap();
    let r = minimize(
        &p,
        &PsoParams::default().check().unwrap(),
        &StopRules::iterations(3),
        &mut rng_from_seed(1),
    )
    .unwrap();
    let back: sead_swarm::RunResult =
        serde_json::from_str(&serde_json::to_string(&r).unwrap()).unwrap();
    assert_eq!(back, r);
}
