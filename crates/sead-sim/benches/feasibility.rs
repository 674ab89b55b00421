//! Benchmarks of the feasibility checks (`sead check`, and the start of `sead plan`).
//!
//! - `feasibility/walled_in`: `fixtures/feasibility/walled-in.ron` (2 UAVs, 5 threats, one
//!   rendezvous point walled in): reachability of both UAVs, the wall's rays, the pose and
//!   timing checks. Target: under 50 ms (issue 13); measured about 1 ms
//!   (`cargo bench --profile dev`, a shared 2-core machine; `sead check` reports 0.4 ms).
//! - `feasibility/paper_sead`: the paper's Sec. 6.2 scenario (8 UAVs, 20 threats, with
//!   ellipses: certified runs over 32-gons), feasible: about 8 ms measured the same way.

#![allow(clippy::unwrap_used, missing_docs)]

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use sead_sim::feasibility::check_feasibility;
use sead_sim::scenario::{load_file, paper_sead};

fn feasibility(c: &mut Criterion) {
    let walled =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/feasibility/walled-in.ron");
    let walled = load_file(walled).unwrap().validate().unwrap();
    assert!(!check_feasibility(&walled).is_feasible());
    let paper = paper_sead().unwrap().validate().unwrap();
    let mut group = c.benchmark_group("feasibility");
    group.bench_function("walled_in", |b| {
        b.iter(|| check_feasibility(black_box(&walled)))
    });
    group.bench_function("paper_sead", |b| {
        b.iter(|| check_feasibility(black_box(&paper)))
    });
    group.finish();
}

criterion_group!(benches, feasibility);
criterion_main!(benches);
