//! The mission charts render and show what they claim.

use sead_sim::chart::{
    ConvergenceChart, ConvergenceSeries, DplBar, EtaErrorBar, SpeedBar, TimeWindow,
    convergence_svg, dpl_svg, eta_error_svg, speeds_svg, time_windows_svg,
};

use crate::raster::assert_renders;

fn uav(i: usize) -> String {
    format!("U{}", i + 1)
}

#[test]
fn every_chart_rasterises() {
    let windows: Vec<TimeWindow> = (0..8)
        .map(|i| TimeWindow {
            uav_id: uav(i),
            t_min_s: 180.0 + 9.0 * i as f64,
            t_max_s: 300.0 + 11.0 * i as f64,
            arrival_s: 256.934,
        })
        .collect();
    assert_renders("chart-time-windows", &time_windows_svg(&windows, 256.934));
    let speeds: Vec<SpeedBar> = (0..8)
        .map(|i| SpeedBar {
            uav_id: uav(i),
            v_min_mps: 40.0 + i as f64,
            v_max_mps: 80.0,
            speed_mps: 55.0 + 3.0 * i as f64,
        })
        .collect();
    assert_renders("chart-speeds", &speeds_svg(&speeds));
    let dpl: Vec<DplBar> = (0..8)
        .map(|i| DplBar {
            uav_id: uav(i),
            before_m: 14_000.0 + 700.0 * i as f64,
            after_m: 14_000.0 + 800.0 * i as f64,
        })
        .collect();
    assert_renders("chart-dpl", &dpl_svg(&dpl));
    let eta: Vec<EtaErrorBar> = (0..8)
        .map(|i| EtaErrorBar {
            uav_id: uav(i),
            error_s: 1e-12 * i as f64,
        })
        .collect();
    assert_renders("chart-eta-error", &eta_error_svg(&eta));
    let chart = ConvergenceChart {
        title: "Best fitness per iteration".into(),
        y_label: "best fitness (m)".into(),
        series: (0..8)
            .map(|i| ConvergenceSeries {
                label: uav(i),
                best_fitness: (0..=100)
                    .map(|k| 15_000.0 + 1000.0 * i as f64 + 5000.0 / (1.0 + k as f64))
                    .collect(),
            })
            .collect(),
    };
    assert_renders("chart-convergence", &convergence_svg(&chart));
}
