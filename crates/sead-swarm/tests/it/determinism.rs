//! Same seed, same result, for any number of rayon threads.

use crate::common::AnyMethod;
use sead_swarm::functions::TestFunction;
use sead_swarm::{Parallelism, Problem, Runner, StopRules, rng_from_seed};

/// A cost that takes long enough for the auto policy to go parallel.
struct Slow(sead_swarm::functions::TestProblem);

impl Problem for Slow {
    fn bounds(&self) -> &[[f64; 2]] {
        self.0.bounds()
    }
    fn cost(&self, x: &[f64]) -> f64 {
        let mut acc = 0.0;
        for k in 0..400 {
            acc += (x[0] * k as f64).sin() * 1e-300;
        }
        std::hint::black_box(acc);
        self.0.cost(x)
    }
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

#[test]
fn same_seed_is_bit_identical_on_one_and_two_threads() {
    let problem = TestFunction::Rastrigin.problem(6).unwrap();
    let slow = Slow(TestFunction::Ackley.problem(5).unwrap());
    let stop = StopRules::iterations(30);
    for method in AnyMethod::all(24) {
        for parallelism in [Parallelism::Auto, Parallelism::Rayon] {
            let one = pool(1).install(|| method.run(&problem, &stop, &mut rng_from_seed(11)));
            let two = pool(2).install(|| method.run(&problem, &stop, &mut rng_from_seed(11)));
            assert_eq!(one, two, "{} {parallelism:?}", method.name());
        }
        let one = pool(1).install(|| method.run(&slow, &stop, &mut rng_from_seed(3)));
        let two = pool(2).install(|| method.run(&slow, &stop, &mut rng_from_seed(3)));
        assert_eq!(one, two, "{} slow", method.name());
    }
}

#[test]
fn forced_rayon_equals_sequential() {
    let problem = TestFunction::Griewank.problem(7).unwrap();
    let ipso = sead_swarm::ImprovedPsoParams {
        population: 31,
        ..Default::default()
    }
    .check()
    .unwrap();
    let run = |p: Parallelism| {
        pool(2).install(|| {
            Runner::new(&problem, &ipso)
                .stop(StopRules::iterations(40))
                .parallelism(p)
                .run(&mut rng_from_seed(8))
                .unwrap()
        })
    };
    let seq = run(Parallelism::Sequential);
    assert_eq!(seq, run(Parallelism::Rayon));
    assert_eq!(seq, run(Parallelism::Auto));
}

#[test]
fn different_seeds_differ() {
    let problem = TestFunction::Sphere.problem(4).unwrap();
    let stop = StopRules::iterations(5);
    for method in AnyMethod::all(10) {
        let a = method.run(&problem, &stop, &mut rng_from_seed(1)).unwrap();
        let b = method.run(&problem, &stop, &mut rng_from_seed(2)).unwrap();
        assert_ne!(a.best_x, b.best_x, "{}", method.name());
    }
}

/// A cost of about 50 us that records which rayon worker evaluated it.
struct Recording {
    inner: sead_swarm::functions::TestProblem,
    workers: std::sync::Mutex<std::collections::BTreeSet<Option<usize>>>,
}

impl Problem for Recording {
    fn bounds(&self) -> &[[f64; 2]] {
        self.inner.bounds()
    }
    fn cost(&self, x: &[f64]) -> f64 {
        let t0 = std::time::Instant::now();
        while t0.elapsed() < std::time::Duration::from_micros(50) {
            std::hint::spin_loop();
        }
        self.workers
            .lock()
            .unwrap()
            .insert(rayon::current_thread_index());
        self.inner.cost(x)
    }
}

#[test]
fn costly_batches_are_spread_over_the_pool() {
    let problem = Recording {
        inner: TestFunction::Sphere.problem(3).unwrap(),
        workers: Default::default(),
    };
    let pso = sead_swarm::PsoParams {
        population: 40,
        ..Default::default()
    }
    .check()
    .unwrap();
    let r = pool(2).install(|| {
        Runner::new(&problem, &pso)
            .stop(StopRules::iterations(100))
            .run(&mut rng_from_seed(1))
            .unwrap()
    });
    assert_eq!(r.evaluations, 40 * 101);
    let workers = problem.workers.into_inner().unwrap();
    assert_eq!(workers.len(), 2, "{workers:?}");
}
