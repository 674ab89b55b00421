//! Benchmarks: `coordinate` for the 8 Table 8 UAVs, and one detour solve (Sec. 5.4).
#![allow(clippy::expect_used)] // bench inputs are built-in data

use criterion::{Criterion, criterion_group, criterion_main};
use sead_dubins::DubinsPath;
use sead_geom::ThreatField;
use sead_rendezvous::paper::{SEC54_DETOUR_M, SEC54_GOAL, SEC54_RADIUS_M, SEC54_START};
use sead_rendezvous::{
    ArrivalMode, DetourParams, FlightPath, coordinate, insert_detour, paper, rng_from_seed,
};

fn benches(c: &mut Criterion) {
    let legs = paper::table8_legs().expect("table 8 legs");
    let field = ThreatField::new(vec![]);
    c.bench_function("coordinate_table8_8_uavs", |b| {
        let mut seed = 0;
        b.iter(|| {
            seed += 1;
            coordinate(
                &legs,
                &ArrivalMode::Simultaneous,
                &field,
                &mut rng_from_seed(seed),
            )
            .expect("schedule")
        })
    });
    let dubins = DubinsPath::shortest(SEC54_START, SEC54_GOAL, SEC54_RADIUS_M).expect("dubins");
    let path = FlightPath::new(dubins.primitives()).expect("path");
    let params = DetourParams::default();
    c.bench_function("detour_sec54_0_8_km", |b| {
        let mut seed = 0;
        b.iter(|| {
            seed += 1;
            insert_detour(
                &path,
                SEC54_DETOUR_M,
                SEC54_RADIUS_M,
                &field,
                &params,
                &mut rng_from_seed(seed),
            )
            .expect("detour")
        })
    });
}

criterion_group!(rendezvous, benches);
criterion_main!(rendezvous);
