//! `cargo xtask reproduce-maneuvers`: the paper's Sec. 5.4 maneuver example (Figs. 10-11).
//!
//! r = 0.3 km, start (1, 1, pi/2) km, goal (3, 3, -pi/4) km: the shortest Dubins path (RSR,
//! 3.03 km), one circling loop (+1.89 km = 2 pi r, 4.92 km) and a 0.8 km detour (3.83 km),
//! without a threat (Fig. 10) and with an ellipse of azimuth pi/6 (Fig. 11) placed on the
//! first detour candidate so that the seeded search must retry. Writes
//! `target/reproduce/maneuvers/fig10.svg` and `fig11.svg` (drawn with `sead_sim::draw`: the
//! paths as exact arcs and segments, heading arrows at S, E and the detour pose B).

use std::path::PathBuf;

use anyhow::Context;
use sead_dubins::DubinsPath;
use sead_geom::{Point2, ThreatField, ThreatSpec};
use sead_rendezvous::paper::{SEC54_DETOUR_M, SEC54_GOAL, SEC54_RADIUS_M, SEC54_START};
use sead_rendezvous::{
    DetourParams, FlightPath, Lengthened, PathChange, insert_detour, insert_loops, paper,
    rng_from_seed,
};
use sead_sim::draw::{Drawing, Frame, LineStyle, ShapeStyle};
use svg::Document;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Seed of the loop-point and detour searches.
    #[arg(long, default_value_t = 3)]
    pub seed: u64,
    /// Output directory (default: target/reproduce/maneuvers under the workspace root).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

struct Case {
    name: &'static str,
    field: ThreatField,
    circling: Lengthened,
    detour: Lengthened,
}

/// Runs the task.
pub fn run(args: Args) -> anyhow::Result<()> {
    let dubins = DubinsPath::shortest(SEC54_START, SEC54_GOAL, SEC54_RADIUS_M)?;
    let original = FlightPath::new(dubins.primitives())?;
    let params = DetourParams::default();
    let empty = ThreatField::new(vec![]);

    let solve = |field: &ThreatField| -> anyhow::Result<(Lengthened, Lengthened)> {
        let circling = insert_loops(
            &original,
            1,
            SEC54_RADIUS_M,
            field,
            256,
            &mut rng_from_seed(args.seed),
        )?;
        let detour = insert_detour(
            &original,
            SEC54_DETOUR_M,
            SEC54_RADIUS_M,
            field,
            &params,
            &mut rng_from_seed(args.seed),
        )?;
        Ok((circling, detour))
    };
    let (c10, d10) = solve(&empty)?;
    let spec = paper::sec54_blocking_ellipse(&original, &d10)?;
    let field = ThreatField::from_specs(std::slice::from_ref(&spec), 0.0)?;
    let original_clear = original.primitives().iter().all(|p| !field.intersects(p));
    let first_blocked = d10.path.primitives().iter().any(|p| field.intersects(p));
    let (c11, d11) = solve(&field)?;
    let cases = [
        Case {
            name: "Fig. 10 (no threat)",
            field: empty,
            circling: c10,
            detour: d10,
        },
        Case {
            name: "Fig. 11 (ellipse, azimuth pi/6)",
            field,
            circling: c11,
            detour: d11,
        },
    ];

    println!(
        "Sec. 5.4 maneuver example: r = 0.3 km, (1, 1, pi/2) -> (3, 3, -pi/4) km, seed {}",
        args.seed
    );
    println!(
        "original Dubins path: {:?} {:.4} km (paper: 3.03 km)",
        dubins.word(),
        dubins.length_m() / 1000.0
    );
    if let ThreatSpec::Ellipse {
        center_m,
        semi_minor_m,
        axis_ratio,
        azimuth_rad,
    } = &spec
    {
        println!(
            "Fig. 11 ellipse: centre ({:.3}, {:.3}) km, semi-minor {:.3} km, axis ratio {axis_ratio}, azimuth {:.4} rad (pi/6); \
             original path clear: {original_clear}; first detour candidate blocked: {first_blocked}",
            center_m[0] / 1000.0,
            center_m[1] / 1000.0,
            semi_minor_m / 1000.0,
            azimuth_rad
        );
    }
    println!();
    println!(
        "| case | maneuver | added km | paper added km | DPL km | paper DPL km | tries | blocked | exposure m | where |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for case in &cases {
        for (what, l, paper_added, paper_dpl) in [
            ("circling", &case.circling, "1.89", "4.92"),
            ("detour", &case.detour, "0.80", "3.83"),
        ] {
            let place = match l.change {
                PathChange::Loops {
                    at_m,
                    counter_clockwise,
                    ..
                } => {
                    format!(
                        "loop at s = {:.3} km, {}",
                        at_m / 1000.0,
                        if counter_clockwise { "left" } else { "right" }
                    )
                }
                PathChange::Detour {
                    b1_m, b2_m, pose_b, ..
                } => format!(
                    "B1 s = {:.3} km, B2 s = {:.3} km, B = ({:.3}, {:.3}) km, {:.3} rad",
                    b1_m / 1000.0,
                    b2_m / 1000.0,
                    pose_b.position.x / 1000.0,
                    pose_b.position.y / 1000.0,
                    pose_b.heading_rad
                ),
                PathChange::None => String::new(),
            };
            println!(
                "| {} | {what} | {:.4} | {paper_added} | {:.4} | {paper_dpl} | {} | {} | {:.1} | {place} |",
                case.name,
                l.added_m(&original) / 1000.0,
                l.path.length_m() / 1000.0,
                l.tries,
                l.blocked,
                l.path.exposure_m(&case.field),
            );
        }
    }
    let detour_err = cases
        .iter()
        .map(|c| (c.detour.added_m(&original) - SEC54_DETOUR_M).abs())
        .fold(0.0, f64::max);
    println!("\nlargest |detour added length - 0.8 km|: {detour_err:.3e} m");

    let out = args.out.unwrap_or_else(|| {
        PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/..")).join("target/reproduce/maneuvers")
    });
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    for (file, case) in [("fig10.svg", &cases[0]), ("fig11.svg", &cases[1])] {
        let doc = draw(&original, case);
        let path = out.join(file);
        svg::save(&path, &doc).with_context(|| format!("writing {}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// The figures show the world square [0, 4.5] km at 1 px = 5 m.
const SIZE_M: f64 = 4500.0;
const PX_PER_M: f64 = 0.2;
/// Length of the heading arrows, pixels.
const ARROW_PX: f64 = 30.0;

fn draw(original: &FlightPath, case: &Case) -> Document {
    let frame = Frame::new(Point2::new(0.0, 0.0), Point2::new(SIZE_M, SIZE_M), PX_PER_M);
    let start = original.start_pose();
    let end = original.end_pose();
    let mut drawing = Drawing::new(frame)
        .background("white", None)
        .threats(case.field.threats(), &ShapeStyle::THREAT)
        .path(original.primitives(), &LineStyle::solid("#222222", 2.0))
        .path(
            case.circling.path.primitives(),
            &LineStyle::dashed("#1f77b4", 1.5, "6 3"),
        )
        .path(
            case.detour.path.primitives(),
            &LineStyle::dashed("#2ca02c", 1.5, "2 2"),
        )
        .arrow(start, ARROW_PX, "black")
        .arrow(end, ARROW_PX, "black")
        .point(start.position, "black", "S (1, 1)")
        .point(end.position, "black", "E (3, 3)");
    if let PathChange::Loops { at_m, .. } = case.circling.change {
        drawing = drawing.point(original.pose_at(at_m).position, "#1f77b4", "A_C");
    }
    if let PathChange::Detour {
        b1_m, b2_m, pose_b, ..
    } = case.detour.change
    {
        drawing = drawing
            .point(original.pose_at(b1_m).position, "#2ca02c", "B1")
            .point(original.pose_at(b2_m).position, "#2ca02c", "B2")
            .arrow(pose_b, ARROW_PX, "#2ca02c")
            .point(pose_b.position, "#2ca02c", "B");
    }
    let legend = format!(
        "{}: original {:.2} km (black), circling {:.2} km (blue), detour {:.2} km (green, {} tries)",
        case.name,
        original.length_m() / 1000.0,
        case.circling.path.length_m() / 1000.0,
        case.detour.path.length_m() / 1000.0,
        case.detour.tries
    );
    drawing.text(10.0, 20.0, &legend, 13.0).into_document()
}
