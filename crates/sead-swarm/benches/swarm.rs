//! Benchmarks of sead-swarm (criterion, seeded).
//!
//! - `pso_200x100/cheap`: a 200-particle, 100-iteration PSO run on the 8-dimensional
//!   Rastrigin function, against argmin 0.11's `ParticleSwarm` with the same budget
//!   (target: >= 1.5x argmin's evaluations per second);
//! - `pso_200x100/costly_10us`: the same run on a cost of about 10 us per evaluation
//!   (a fixed spin loop, calibrated at start-up), on rayon pools of 1 and 2 threads
//!   (target: >= 1.7x speed-up on 2 threads);
//! - `runner_overhead`: a cost that does nothing, so the time per evaluation is the
//!   runner's and the method's own overhead.
//!
//! Throughput is reported in cost evaluations per second (20 200 per run).

use std::hint::black_box;
use std::time::{Duration, Instant};

use argmin::core::{CostFunction, Executor};
use argmin::solver::particleswarm::ParticleSwarm;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use sead_swarm::functions::{TestFunction, TestProblem, rastrigin};
use sead_swarm::{Parallelism, Problem, PsoParams, Runner, StopRules, rng_from_seed};

const POPULATION: usize = 200;
const ITERATIONS: usize = 100;
const DIM: usize = 8;
/// Evaluations per run: initialisation plus one per particle and iteration.
const EVALUATIONS: u64 = (POPULATION * (ITERATIONS + 1)) as u64;

/// Rastrigin plus a fixed amount of integer work (xorshift steps).
struct Costly {
    inner: TestProblem,
    spins: u64,
}

fn spin(spins: u64, seed: f64) -> u64 {
    let mut s = seed.to_bits() | 1;
    for _ in 0..spins {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
    }
    s
}

impl Problem for Costly {
    fn bounds(&self) -> &[[f64; 2]] {
        self.inner.bounds()
    }
    fn cost(&self, x: &[f64]) -> f64 {
        black_box(spin(self.spins, x[0]));
        self.inner.cost(x)
    }
}

/// A cost that costs nothing.
struct Free(Vec<[f64; 2]>);

impl Problem for Free {
    fn bounds(&self) -> &[[f64; 2]] {
        &self.0
    }
    fn cost(&self, x: &[f64]) -> f64 {
        x[0]
    }
}

/// The number of spins that take about `target` on this machine (fastest of 20 trials,
/// so that a loaded machine does not shorten the work).
fn calibrate(target: Duration) -> u64 {
    let trial = 200_000;
    let per_spin = (0..20)
        .map(|_| {
            let t0 = Instant::now();
            black_box(spin(trial, 0.5));
            t0.elapsed().as_secs_f64() / trial as f64
        })
        .fold(f64::INFINITY, f64::min);
    let spins = (target.as_secs_f64() / per_spin).round().max(1.0) as u64;
    eprintln!("calibration: {spins} spins ~ {target:?} per evaluation");
    spins
}

struct ArgminRastrigin;

impl CostFunction for ArgminRastrigin {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, p: &Self::Param) -> Result<f64, argmin::core::Error> {
        Ok(rastrigin(p))
    }
}

fn pool(threads: usize) -> rayon::ThreadPool {
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(p) => p,
        Err(e) => panic!("cannot build a rayon pool: {e}"),
    }
}

fn benches(c: &mut Criterion) {
    let pso = match (PsoParams {
        population: POPULATION,
        ..Default::default()
    })
    .check()
    {
        Ok(p) => p,
        Err(e) => panic!("{e}"),
    };
    let stop = StopRules::iterations(ITERATIONS);
    let cheap = match TestFunction::Rastrigin.problem(DIM) {
        Ok(p) => p,
        Err(e) => panic!("{e}"),
    };

    let mut g = c.benchmark_group("pso_200x100");
    g.throughput(Throughput::Elements(EVALUATIONS));
    g.sample_size(20);
    g.bench_function("cheap/sead", |b| {
        let mut seed = 0;
        b.iter(|| {
            seed += 1;
            let r = Runner::new(&cheap, &pso)
                .stop(stop.clone())
                .run(&mut rng_from_seed(seed));
            black_box(r.map(|r| r.best_cost).unwrap_or(f64::NAN))
        })
    });
    g.bench_function("cheap/argmin", |b| {
        let mut seed = 0;
        b.iter(|| {
            seed += 1;
            let solver = ParticleSwarm::new((vec![-5.12; DIM], vec![5.12; DIM]), POPULATION)
                .with_rng_generator(rng_from_seed(seed));
            let r = Executor::new(ArgminRastrigin, solver)
                .configure(|s| s.max_iters(ITERATIONS as u64))
                .timer(false)
                .run();
            black_box(r.map(|r| r.state.best_cost).unwrap_or(f64::NAN))
        })
    });
    let costly = Costly {
        inner: cheap.clone(),
        spins: calibrate(Duration::from_micros(10)),
    };
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(8));
    for threads in [1, 2] {
        let p = pool(threads);
        g.bench_function(format!("costly_10us/sead_{threads}_threads"), |b| {
            let mut seed = 0;
            b.iter(|| {
                seed += 1;
                p.install(|| {
                    let r = Runner::new(&costly, &pso)
                        .stop(stop.clone())
                        .parallelism(Parallelism::Auto)
                        .run(&mut rng_from_seed(seed));
                    black_box(r.map(|r| r.best_cost).unwrap_or(f64::NAN))
                })
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("runner_overhead");
    g.throughput(Throughput::Elements(EVALUATIONS));
    g.sample_size(20);
    let free = Free(vec![[-1.0, 1.0]; DIM]);
    g.bench_function("pso_200x100_free_cost", |b| {
        let mut seed = 0;
        b.iter(|| {
            seed += 1;
            let r = Runner::new(&free, &pso)
                .stop(stop.clone())
                .run(&mut rng_from_seed(seed));
            black_box(r.map(|r| r.best_cost).unwrap_or(f64::NAN))
        })
    });
    g.finish();
}

criterion_group!(swarm, benches);
criterion_main!(swarm);
