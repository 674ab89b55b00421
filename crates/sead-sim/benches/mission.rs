//! Benchmarks of sead-sim.
//!
//! - `plan_mission/paper_sead`: the whole pipeline on the paper's Sec. 6.2 scenario (8 UAVs,
//!   20 threats, IBats-PPG with population 200 and 100 iterations): planning in parallel,
//!   flyable chains, rendezvous, verification and simulation. Target: under 5 s on 2 cores.
//! - `report/paper_sead`: the report, the data files and every picture of that mission.

#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use sead_sim::pipeline::{PipelineOptions, plan_mission};
use sead_sim::run::{RunOptions, plan_run};
use sead_sim::scenario::paper_sead;

fn mission(c: &mut Criterion) {
    let valid = paper_sead().unwrap().validate().unwrap();
    let options = PipelineOptions::default();
    let mut group = c.benchmark_group("plan_mission");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(20));
    group.bench_function("paper_sead", |b| {
        b.iter(|| plan_mission(black_box(&valid), black_box(&options)).unwrap())
    });
    group.finish();
}

fn outputs(c: &mut Criterion) {
    let source = paper_sead().unwrap();
    let run = plan_run(&source, "paper-sead.ron", &RunOptions::default()).unwrap();
    c.bench_function("report/paper_sead", |b| {
        b.iter(|| black_box(&run).output_files().unwrap())
    });
}

criterion_group!(benches, mission, outputs);
criterion_main!(benches);
