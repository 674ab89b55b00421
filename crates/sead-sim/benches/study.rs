//! Benchmarks of studies (`sead batch`).
//!
//! A fixed small study: 8 generated scenarios (1 to 3 UAVs, 3 to 8 threats) x 2 seeds x 2
//! planners (IBats-PPG with population 30 and 20 iterations, RRT), 32 runs.
//!
//! - `study/plan_only`: the 32 missions planned one after the other with
//!   `pipeline::plan_mission` on scenarios validated beforehand: the planning alone.
//! - `study/batch/threads=1`, `study/batch/threads=2`: `run_shard` of the whole study into a
//!   fresh directory (run list, validation, records, the partial file, manifest, rename) on 1
//!   and 2 rayon threads. Targets: 2 threads give at least 1.8x the runs per second of 1;
//!   (batch on 1 thread - plan_only) / 32, the overhead per run outside planning, is under
//!   1 ms.

#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use sead_sim::pipeline::{PipelineOptions, plan_mission};
use sead_sim::run::Overrides;
use sead_sim::scenario::{PlannerSettings, ValidScenario};
use sead_sim::study::runs::run_seed;
use sead_sim::study::{
    GenerateOptions, RunList, RunSettings, Shard, StudyScenario, generate_scenario, run_shard,
};

fn study() -> RunList {
    let options = GenerateOptions {
        seed: 5,
        uavs: (1, 3),
        threats: (3, 8),
        planner: PlannerSettings {
            population: 30,
            iterations: 20,
            ..PlannerSettings::default()
        },
        ..GenerateOptions::default()
    };
    let scenarios = (0..8)
        .map(|k| StudyScenario::new(generate_scenario(&options, k).unwrap()))
        .collect();
    let settings = RunSettings {
        seeds: (0, 1),
        planners: vec!["IbatsPpg".to_owned(), "Rrt".to_owned()],
        ..RunSettings::default()
    };
    RunList::new(scenarios, settings).unwrap()
}

/// Every run's scenario with the run's settings, validated (what `execute_run` plans).
fn validated(list: &RunList) -> Vec<ValidScenario> {
    list.runs
        .iter()
        .map(|spec| {
            let study = &list.scenarios[spec.scenario];
            let mut s = study.scenario.clone();
            Overrides {
                seed: Some(run_seed(&study.sha256, spec.seed, spec.planner)),
                planner: Some(spec.planner),
                ..Overrides::default()
            }
            .apply(&mut s.planner);
            s.validate().unwrap()
        })
        .collect()
}

fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sead-bench-study-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn batch(c: &mut Criterion) {
    let list = study();
    let valid = validated(&list);
    let options = PipelineOptions::default();
    let mut group = c.benchmark_group("study");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(15));
    group.throughput(Throughput::Elements(list.runs.len() as u64));
    group.bench_function("plan_only", |b| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        b.iter(|| {
            pool.install(|| {
                for v in &valid {
                    // Failed runs (no path) cost their planning too.
                    let _ = black_box(plan_mission(black_box(v), &options));
                }
            })
        })
    });
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        group.bench_function(format!("batch/threads={threads}"), |b| {
            b.iter_batched(
                scratch,
                |dir| {
                    pool.install(|| run_shard(&list, Shard::WHOLE, &dir, &|_| {}).unwrap());
                    dir
                },
                BatchSize::PerIteration,
            )
        });
    }
    group.finish();
    let _ = std::fs::remove_dir_all(scratch());
}

criterion_group!(benches, batch);
criterion_main!(benches);
