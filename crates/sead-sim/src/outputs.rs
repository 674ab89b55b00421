//! The files `sead plan` writes into its output directory, and the pictures `sead render`
//! redraws from a report alone.
//!
//! Every picture is a function of the [`Report`] only, so a report from another machine
//! gives the same pictures byte for byte.

use std::fmt::Write as _;
use std::io;
use std::path::Path;

use crate::ValidationErrors;
use crate::chart::{
    ConvergenceChart, ConvergenceSeries, DplBar, EtaErrorBar, SpeedBar, TimeWindow,
    convergence_svg, dpl_svg, eta_error_svg, speeds_svg, time_windows_svg,
};
use crate::export::{ExportError, ExportFormat, export_files};
use crate::pipeline::{HEADING_TOLERANCE_RAD, POSITION_TOLERANCE_M};
use crate::report::{ManeuverReport, Report, Timings};
use crate::summary::seconds_text;
use crate::trajectory::{FlightSample, trajectory_csv};

/// One output file: its name in the output directory and its contents.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputFile {
    /// File name, e.g. `report.json`.
    pub name: String,
    /// Contents.
    pub contents: String,
}

impl OutputFile {
    fn new(name: &str, contents: String) -> Self {
        Self {
            name: name.to_owned(),
            contents,
        }
    }
}

/// The charts of `report`: `time-windows.svg`, `speeds.svg`, `dpl.svg`, `eta-error.svg`,
/// and `convergence.svg` when a swarm planner recorded its best fitness per iteration.
pub fn charts(report: &Report) -> Vec<OutputFile> {
    let uavs = &report.uavs;
    let windows: Vec<TimeWindow> = uavs
        .iter()
        .map(|u| TimeWindow {
            uav_id: u.uav_id.clone(),
            t_min_s: u.time_window.t_min_s,
            t_max_s: u.time_window.t_max_s,
            arrival_s: u.arrival_s,
        })
        .collect();
    let speeds: Vec<SpeedBar> = uavs
        .iter()
        .map(|u| SpeedBar {
            uav_id: u.uav_id.clone(),
            v_min_mps: u.airframe.speed_min_mps,
            v_max_mps: u.airframe.speed_max_mps,
            speed_mps: u.speed_profile.first().map_or(0.0, |s| s.speed_mps),
        })
        .collect();
    let dpl: Vec<DplBar> = uavs
        .iter()
        .map(|u| DplBar {
            uav_id: u.uav_id.clone(),
            before_m: u.dpl_before_m,
            after_m: u.dpl_after_m,
        })
        .collect();
    let eta: Vec<EtaErrorBar> = uavs
        .iter()
        .map(|u| EtaErrorBar {
            uav_id: u.uav_id.clone(),
            error_s: u.eta_error_s,
        })
        .collect();
    let mut files = vec![
        OutputFile::new(
            "time-windows.svg",
            time_windows_svg(&windows, report.outcome.reference_time_s),
        ),
        OutputFile::new("speeds.svg", speeds_svg(&speeds)),
        OutputFile::new("dpl.svg", dpl_svg(&dpl)),
        OutputFile::new("eta-error.svg", eta_error_svg(&eta)),
    ];
    let series: Vec<ConvergenceSeries> = uavs
        .iter()
        .filter(|u| !u.statistics.best_fitness_per_iteration.is_empty())
        .map(|u| ConvergenceSeries {
            label: u.uav_id.clone(),
            best_fitness: u
                .statistics
                .best_fitness_per_iteration
                .iter()
                .map(|v| v.unwrap_or(f64::INFINITY))
                .collect(),
        })
        .collect();
    if !series.is_empty() {
        let chart = ConvergenceChart {
            title: format!(
                "{} convergence: best fitness per iteration, per UAV",
                report.settings.planner_name
            ),
            y_label: "best fitness = length + penalty (m)".to_owned(),
            series,
        };
        files.push(OutputFile::new("convergence.svg", convergence_svg(&chart)));
    }
    files
}

/// Every file of `sead plan`'s output directory except the pictures: `report.json`,
/// `timings.json`, `trajectory.csv` and `summary.md`.
pub fn data_files(
    report: &Report,
    timings: &Timings,
    flights: &[Vec<FlightSample>],
) -> Vec<OutputFile> {
    let csv = trajectory_csv(
        report
            .uavs
            .iter()
            .zip(flights)
            .map(|(u, f)| (u.uav_id.as_str(), f.as_slice())),
    );
    vec![
        OutputFile::new("report.json", report.to_json()),
        OutputFile::new("timings.json", timings.to_json()),
        OutputFile::new("trajectory.csv", csv),
        OutputFile::new("summary.md", summary_markdown(report)),
    ]
}

/// The exports of `report` in every format ([`crate::export`]) when its scenario has a
/// geodetic origin, none otherwise: what `sead plan` adds to its output directory.
///
/// # Errors
/// The report's scenario does not validate.
pub fn geodetic_exports(report: &Report) -> Result<Vec<OutputFile>, ValidationErrors> {
    match export_files(report, &ExportFormat::ALL) {
        Ok(files) => Ok(files),
        Err(ExportError::NoOrigin) => Ok(Vec::new()),
        Err(ExportError::Invalid(e)) => Err(e),
    }
}

/// Writes `files` into `dir`, creating it (and its parents) when missing.
///
/// # Errors
/// The first I/O error.
pub fn write_files(dir: &Path, files: &[OutputFile]) -> io::Result<()> {
    std::fs::create_dir_all(dir)?;
    for f in files {
        std::fs::write(dir.join(&f.name), &f.contents)?;
    }
    Ok(())
}

fn yes_no(ok: bool) -> &'static str {
    if ok { "yes" } else { "**no**" }
}

/// `summary.md`: the run's Table 8 (paper Sec. 6.2.4) and the checks, in Markdown.
pub fn summary_markdown(report: &Report) -> String {
    let mut out = String::new();
    let scenario = &report.scenario;
    let settings = &report.settings;
    let p = &settings.planner;
    let _ = writeln!(out, "# Mission summary: {}\n", scenario.scenario.name);
    let _ = writeln!(
        out,
        "Scenario `{}` (SHA-256 `{}`), planner {}, seed {}{}; sead {}, report format {}.\n",
        scenario.source,
        &scenario.sha256[..scenario.sha256.len().min(16)],
        settings.planner_name,
        p.seed,
        if p.method.is_swarm() {
            format!(", population {}, {} iterations", p.population, p.iterations)
        } else {
            String::new()
        },
        report.generator.version,
        report.format_version,
    );
    let o = &report.outcome;
    let _ = writeln!(
        out,
        "Common arrival time (ETA): {:.3} s. Largest ETA error: {} s. Verified: {}.\n",
        o.reference_time_s,
        seconds_text(o.max_eta_error_s),
        yes_no(o.verified)
    );
    if let Some(d) = &o.arrival_delay {
        let _ = writeln!(out, "Separation: {}.\n", d.action);
    }
    let _ = writeln!(out, "## Rendezvous (the paper's Table 8)\n");
    let _ = writeln!(
        out,
        "| UAV | DPL km | control way | maneuver distance km | strategy | final DPL km | arrival time s | speed m/s | ETA error s |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|");
    for u in &report.uavs {
        let (control, distance, strategy) = match &u.maneuver {
            ManeuverReport::SpeedControl { .. } => ("speed", "-".to_owned(), "-".to_owned()),
            ManeuverReport::Circling {
                loops,
                extra_length_m,
                ..
            } => (
                "path",
                format!("{:.3}", extra_length_m / 1000.0),
                format!("circling x{loops}"),
            ),
            ManeuverReport::Detour { extra_length_m, .. } => (
                "path",
                format!("{:.3}", extra_length_m / 1000.0),
                "detouring".to_owned(),
            ),
        };
        let speed = u.speed_profile.first().map_or(0.0, |s| s.speed_mps);
        let _ = writeln!(
            out,
            "| {} | {:.3} | {control} | {distance} | {strategy} | {:.3} | {:.3} | {:.2} | {} |",
            u.uav_id,
            u.dpl_before_m / 1000.0,
            u.dpl_after_m / 1000.0,
            u.arrival_s,
            speed,
            seconds_text(u.eta_error_s),
        );
    }
    timing_markdown(&mut out, report);
    checks_markdown(&mut out, report);
    out
}

/// Launch and arrival times against the common reference time, when some UAV launches
/// late or arrives at an offset (nothing for the paper's simultaneous arrival at launch 0).
fn timing_markdown(out: &mut String, report: &Report) {
    let plain = report
        .uavs
        .iter()
        .all(|u| u.launch_s == 0.0 && u.arrival_after_reference_s == 0.0);
    if plain {
        return;
    }
    let _ = writeln!(out, "\n## Timing\n");
    let _ = writeln!(
        out,
        "Common reference time: {:.3} s. Times are seconds after the mission's time 0.\n",
        report.outcome.reference_time_s
    );
    let _ = writeln!(
        out,
        "| UAV | launch s | own arrival s | after reference s | flight time s |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|");
    for u in &report.uavs {
        let _ = writeln!(
            out,
            "| {} | {:.3} | {:.3} | {:+.3} | {:.3} |",
            u.uav_id,
            u.launch_s,
            u.arrival_s,
            u.arrival_after_reference_s,
            u.arrival_s - u.launch_s
        );
    }
}

fn checks_markdown(out: &mut String, report: &Report) {
    let _ = writeln!(out, "\n## Checks\n");
    let _ = writeln!(
        out,
        "Each flown path, checked from its primitives alone, and its simulated flight.\n"
    );
    let _ = writeln!(
        out,
        "| UAV | continuous | ends at the rendezvous pose | threat-free (exact) | samples inside a threat | speed in range | turn radius slack m | smallest clearance m | passed |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|");
    for u in &report.uavs {
        let c = &u.check;
        let clearance = u.min_clearance.map_or("-".to_owned(), |m| {
            format!(
                "{:.1} at {:.1} s, ({:.0}, {:.0})",
                m.distance_m, m.time_s, m.at.x_m, m.at.y_m
            )
        });
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} of {} | {} | {} | {clearance} | {} |",
            u.uav_id,
            yes_no(c.max_gap_m <= POSITION_TOLERANCE_M && c.start_error_m <= POSITION_TOLERANCE_M),
            yes_no(
                c.end_error_m <= POSITION_TOLERANCE_M
                    && c.end_heading_error_rad <= HEADING_TOLERANCE_RAD,
            ),
            yes_no(c.exposure_m == 0.0),
            c.samples_in_threat,
            c.samples,
            yes_no(c.speed_in_range),
            c.turn_radius_slack_m
                .map_or("-".to_owned(), |m| format!("{m:.1}")),
            yes_no(c.passed),
        );
    }
    separation_markdown(out, report);
    if !report.failed_uavs.is_empty() {
        let _ = writeln!(out, "\n## UAVs not planned\n");
        let _ = writeln!(out, "| UAV | target | stage | cause |");
        let _ = writeln!(out, "|---|---|---|---|");
        for f in &report.failed_uavs {
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} |",
                f.uav_id,
                f.target_id,
                f.stage,
                f.cause.replace('|', "\\|")
            );
        }
    }
}

fn separation_markdown(out: &mut String, report: &Report) {
    let d = report.settings.separation_m;
    let _ = writeln!(
        out,
        "\nRequired separation between flying UAVs: {d:.1} m, {} (closest approaches exact \
         to 1e-3 m).",
        if report.outcome.separation_held {
            "kept"
        } else {
            "**not kept**"
        }
    );
    if let Some(c) = report
        .closest_approaches
        .iter()
        .min_by(|a, b| a.distance_m.total_cmp(&b.distance_m))
    {
        let _ = writeln!(
            out,
            "\nClosest approach between two UAVs: {:.1} m ({} and {}, at {:.1} s; their \
             separation {:.1} m).",
            c.distance_m, c.uav_a, c.uav_b, c.time_s, c.separation_m
        );
    }
    if report.conflicts.is_empty() {
        return;
    }
    let _ = writeln!(out, "\n## Separation conflicts\n");
    let _ = writeln!(
        out,
        "| UAVs | closest m | separation m | at s | where (a; b) | resolution | after m |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|");
    for c in &report.conflicts {
        let (resolution, after) = match &c.resolution {
            Some(r) => (r.action.clone(), format!("{:.1}", r.after_m)),
            None => (
                format!("**none found** ({:.1} m short)", c.shortfall_m),
                "-".to_owned(),
            ),
        };
        let _ = writeln!(
            out,
            "| {} and {} | {:.1} | {:.1} | {:.1} | ({:.0}, {:.0}); ({:.0}, {:.0}) | {resolution} | {after} |",
            c.uav_a,
            c.uav_b,
            c.distance_m,
            c.separation_m,
            c.time_s,
            c.a_at.x_m,
            c.a_at.y_m,
            c.b_at.x_m,
            c.b_at.y_m
        );
    }
}
