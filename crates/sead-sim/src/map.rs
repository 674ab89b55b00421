//! `map.svg`: the mission area with the threats as their true shapes, the targets, the
//! rendezvous points with their attack headings, the start poses, every UAV's flown path in
//! its own colour (loops and detours labelled), a km grid, a scale bar and a legend (the
//! paper's Figs. 13, 17, 18 and 22).
//!
//! Drawn from a [`Report`] alone with [`crate::draw`]; the labels are vector strokes
//! ([`crate::chart::text`]), so no font is needed to show it.

use sead_geom::{Point2, Pose2, Primitive};

use crate::chart::placement::{LabelPlacer, PixelBox};
use crate::chart::text::{Anchor, Label, text_width_px};
use crate::chart::{fmt_num, nice_range, tick_text, ticks, uav_colour};
use crate::draw::{Drawing, Frame, LineStyle, ShapeStyle};
use crate::report::{ManeuverReport, PointReport, PoseReport, Report};
use crate::scenario::ValidScenario;

/// Size of the map's longer side, pixels.
const MAP_SIZE_PX: f64 = 760.0;
/// Blank margins around the area, pixels: left and bottom hold the grid labels.
const MARGIN_LEFT_PX: f64 = 70.0;
const MARGIN_BOTTOM_PX: f64 = 60.0;
const MARGIN_TOP_PX: f64 = 50.0;
const MARGIN_RIGHT_PX: f64 = 20.0;
/// Smallest width of the legend panel, pixels; a longer label widens it.
const LEGEND_MIN_WIDTH_PX: f64 = 250.0;
/// Legend text height, pixels.
const LEGEND_TEXT_PX: f64 = 9.0;
/// From the panel's left edge to a legend label's start, pixels (the symbol column).
const LEGEND_LABEL_X_PX: f64 = 14.0 + 32.0;
/// The fixed legend rows, after one row per UAV.
const LEGEND_SYMBOL_ROWS: [&str; 5] = [
    "threat region",
    "target, attack radius (dashed)",
    "rendezvous and attack heading",
    "start and heading",
    "loop or detour",
];
/// Width of a flown path, pixels.
pub const PATH_WIDTH_PX: f64 = 2.2;
const TARGET_COLOUR: &str = "#111";

fn point(p: PointReport) -> Point2 {
    Point2::new(p.x_m, p.y_m)
}

fn pose(p: PoseReport) -> Pose2 {
    Pose2::new(p.x_m, p.y_m, p.heading_rad)
}

/// Draws `map.svg` of `report`; `scenario` is the report's scenario, validated (its threats
/// and targets).
pub fn map_svg(report: &Report, scenario: &ValidScenario) -> String {
    let area = scenario.area();
    let px_per_m = MAP_SIZE_PX / area.width_m().max(area.height_m());
    let pad = |px: f64| px / px_per_m;
    let frame = Frame::new(
        Point2::new(
            area.min.x - pad(MARGIN_LEFT_PX),
            area.min.y - pad(MARGIN_BOTTOM_PX),
        ),
        Point2::new(
            area.max.x + pad(MARGIN_RIGHT_PX),
            area.max.y + pad(MARGIN_TOP_PX),
        ),
        px_per_m,
    );
    let mut labels = Vec::new();
    let title = format!(
        "{}: paths flown ({}, seed {})",
        report.scenario.scenario.name, report.settings.planner_name, report.settings.planner.seed
    );
    let uav_rows: Vec<String> = report
        .uavs
        .iter()
        .map(|u| {
            format!(
                "{} to {} ({})",
                u.uav_id,
                u.target_id,
                maneuver_name(&u.maneuver)
            )
        })
        .collect();
    let legend_width_px = legend_width_px(&uav_rows);
    let width_px = frame.width_px() + legend_width_px;
    labels.push(
        Label::new(&title, width_px / 2.0, 30.0, 15.0)
            .anchor(Anchor::Middle)
            .to_svg(),
    );

    let (x0, y0) = frame.px(area.min);
    let (x1, y1) = frame.px(area.max);
    let mut d = Drawing::with_side_panel(frame, legend_width_px)
        .raw(&format!(
            "<rect width=\"{}\" height=\"{}\" fill=\"#fff\"/>",
            fmt_num(width_px),
            fmt_num(frame.height_px())
        ))
        .raw(&format!(
            "<rect class=\"area\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#fbfbf7\" stroke=\"#444\"/>",
            fmt_num(x0),
            fmt_num(y1),
            fmt_num(x1 - x0),
            fmt_num(y0 - y1)
        ));
    d = grid(d, scenario, &mut labels);
    d = d.threats(scenario.threats(), &ShapeStyle::THREAT);
    let mut placer = marker_placer(report, scenario, &frame);
    for t in scenario.targets() {
        let (x, y) = frame.px(t.position);
        let r = frame.length_px(t.attack_radius_m);
        d = d.raw(&format!(
            "<circle class=\"attack-radius\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"#555\" stroke-width=\"0.8\" stroke-dasharray=\"4 3\"/>",
            fmt_num(x),
            fmt_num(y),
            fmt_num(r)
        ));
        d = d.raw(&target_marker(x, y));
        let (lx, ly) = placer.place(&t.target_id, 9.0, (x, y), (x + 8.0, y + 16.0));
        labels.push(Label::new(&t.target_id, lx, ly, 9.0).to_svg());
    }
    for (i, u) in report.uavs.iter().enumerate() {
        let colour = uav_colour(i);
        let prims: Vec<Primitive> = u.path.iter().map(|p| p.primitive()).collect();
        d = d.path(&prims, &LineStyle::solid(colour, PATH_WIDTH_PX));
        d = d.arrow(pose(u.start), 22.0, colour);
        let (sx, sy) = frame.px(point_of(u.start));
        d = d.raw(&format!(
            "<rect class=\"start\" x=\"{}\" y=\"{}\" width=\"8\" height=\"8\" fill=\"{colour}\" stroke=\"#000\" stroke-width=\"0.8\"/>",
            fmt_num(sx - 4.0),
            fmt_num(sy - 4.0)
        ));
        let (lx, ly) = placer.place(&u.uav_id, 9.0, (sx, sy), (sx + 7.0, sy + 15.0));
        labels.push(Label::new(&u.uav_id, lx, ly, 9.0).colour(colour).to_svg());
        let (rx, ry) = frame.px(point_of(u.rendezvous));
        d = d.raw(&format!(
            "<circle class=\"rendezvous\" cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"#fff\" stroke=\"{colour}\" stroke-width=\"1.5\"/>",
            fmt_num(rx),
            fmt_num(ry)
        ));
        d = d.arrow(pose(u.rendezvous), 26.0, "#000");
        if let Some((at, text)) = maneuver_label(&u.uav_id, &u.maneuver) {
            let (mx, my) = frame.px(at);
            d = d.raw(&format!(
                "<circle class=\"maneuver\" cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{colour}\" stroke=\"#000\" stroke-width=\"0.8\"/>",
                fmt_num(mx),
                fmt_num(my)
            ));
            let (lx, ly) = placer.place(&text, 9.0, (mx, my), (mx + 8.0, my - 6.0));
            labels.push(Label::new(&text, lx, ly, 9.0).colour(colour).to_svg());
        }
    }
    d = scale_bar(d, &frame, area.width_m(), (x0, y0), &mut labels);
    d = legend(d, &uav_rows, frame.width_px(), &mut labels);
    for l in &labels {
        d = d.raw(l);
    }
    let mut svg = d.into_document().to_string();
    svg.push('\n');
    svg
}

/// A placer for the map's point labels with every marker already blocked: the targets'
/// circles, the start squares, the rendezvous circles and the loop or detour dots (their
/// drawn extents, pixels), so that no label covers a marker. Labels stay left of the legend.
fn marker_placer(report: &Report, scenario: &ValidScenario, frame: &Frame) -> LabelPlacer {
    let mut placer = LabelPlacer::new(PixelBox {
        x0: 0.0,
        y0: 0.0,
        x1: frame.width_px(),
        y1: frame.height_px(),
    });
    for t in scenario.targets() {
        let (x, y) = frame.px(t.position);
        placer.block(PixelBox::around(x, y, 6.0));
    }
    for u in &report.uavs {
        let (sx, sy) = frame.px(point_of(u.start));
        placer.block(PixelBox::around(sx, sy, 4.0));
        let (rx, ry) = frame.px(point_of(u.rendezvous));
        placer.block(PixelBox::around(rx, ry, 3.5));
        if let Some((at, _)) = maneuver_label(&u.uav_id, &u.maneuver) {
            let (mx, my) = frame.px(at);
            placer.block(PixelBox::around(mx, my, 4.0));
        }
    }
    placer
}

fn point_of(p: PoseReport) -> Point2 {
    Point2::new(p.x_m, p.y_m)
}

/// A target: a circle with a cross.
fn target_marker(x: f64, y: f64) -> String {
    let (a, b) = (fmt_num(x), fmt_num(y));
    format!(
        "<g class=\"target\" stroke=\"{TARGET_COLOUR}\" stroke-width=\"1.5\" fill=\"none\">\
         <circle cx=\"{a}\" cy=\"{b}\" r=\"6\"/>\
         <path d=\"M{} {b}H{}M{a} {}V{}\"/></g>",
        fmt_num(x - 9.0),
        fmt_num(x + 9.0),
        fmt_num(y - 9.0),
        fmt_num(y + 9.0)
    )
}

/// Where a loop or detour is and its label, for the maneuvers that change the path.
fn maneuver_label(uav_id: &str, m: &ManeuverReport) -> Option<(Point2, String)> {
    match m {
        ManeuverReport::SpeedControl { .. } => None,
        ManeuverReport::Circling {
            loops,
            at,
            extra_length_m,
            ..
        } => Some((
            point(*at),
            format!(
                "{uav_id}: {loops} loop{} (+{:.2} km)",
                if *loops == 1 { "" } else { "s" },
                extra_length_m / 1000.0
            ),
        )),
        ManeuverReport::Detour {
            pose_b,
            extra_length_m,
            ..
        } => Some((
            point_of(*pose_b),
            format!("{uav_id}: detour (+{:.2} km)", extra_length_m / 1000.0),
        )),
    }
}

/// Grid lines every round number of km over the area, labelled in km on the left and the
/// bottom, with the axis titles.
fn grid(mut d: Drawing, scenario: &ValidScenario, labels: &mut Vec<String>) -> Drawing {
    let frame = *d.frame();
    let area = scenario.area();
    let span_km = area.width_m().max(area.height_m()) / 1000.0;
    let (_, _, step_km) = nice_range(0.0, span_km, 8);
    let (x_first, x_last, _) = nice_range(area.min.x / 1000.0, area.max.x / 1000.0, 8);
    let (y_first, y_last, _) = nice_range(area.min.y / 1000.0, area.max.y / 1000.0, 8);
    let style = LineStyle::solid("#ddd", 0.7);
    let (left, bottom) = frame.px(area.min);
    for x_km in ticks(x_first, x_last, step_km) {
        let x_m = x_km * 1000.0;
        if x_m < area.min.x - 1e-6 || x_m > area.max.x + 1e-6 {
            continue;
        }
        d = d.polyline(
            &[Point2::new(x_m, area.min.y), Point2::new(x_m, area.max.y)],
            &style,
        );
        let (x, _) = frame.px(Point2::new(x_m, area.min.y));
        labels.push(
            Label::new(&tick_text(x_km, step_km), x, bottom + 16.0, 9.0)
                .anchor(Anchor::Middle)
                .to_svg(),
        );
    }
    for y_km in ticks(y_first, y_last, step_km) {
        let y_m = y_km * 1000.0;
        if y_m < area.min.y - 1e-6 || y_m > area.max.y + 1e-6 {
            continue;
        }
        d = d.polyline(
            &[Point2::new(area.min.x, y_m), Point2::new(area.max.x, y_m)],
            &style,
        );
        let (_, y) = frame.px(Point2::new(area.min.x, y_m));
        labels.push(
            Label::new(&tick_text(y_km, step_km), left - 6.0, y + 4.5, 9.0)
                .anchor(Anchor::End)
                .to_svg(),
        );
    }
    let (right, top) = frame.px(area.max);
    labels.push(
        Label::new("x (km, east)", (left + right) / 2.0, bottom + 40.0, 11.0)
            .anchor(Anchor::Middle)
            .to_svg(),
    );
    labels.push(
        Label::new("y (km, north)", left - 42.0, (top + bottom) / 2.0, 11.0)
            .anchor(Anchor::Middle)
            .rotate(-90.0)
            .to_svg(),
    );
    d
}

/// A scale bar of a round length, at the lower left inside the area.
fn scale_bar(
    d: Drawing,
    frame: &Frame,
    area_width_m: f64,
    (left, bottom): (f64, f64),
    labels: &mut Vec<String>,
) -> Drawing {
    let (_, _, step_km) = nice_range(0.0, area_width_m / 1000.0 / 4.0, 1);
    let length_px = frame.length_px(step_km * 1000.0);
    let (x, y) = (left + 16.0, bottom - 18.0);
    labels.push(
        Label::new(
            &format!("{} km", tick_text(step_km, step_km)),
            x + length_px / 2.0,
            y - 7.0,
            9.0,
        )
        .anchor(Anchor::Middle)
        .to_svg(),
    );
    d.raw(&format!(
        "<g class=\"scale-bar\" stroke=\"#000\" stroke-width=\"2\" fill=\"none\">\
         <path d=\"M{a} {top}V{y}H{b}V{top}\"/></g>",
        a = fmt_num(x),
        b = fmt_num(x + length_px),
        y = fmt_num(y),
        top = fmt_num(y - 5.0)
    ))
}

/// Width of the legend panel: wide enough for its longest label (a long UAV id must not be
/// cut off at the picture's edge), and never narrower than [`LEGEND_MIN_WIDTH_PX`].
fn legend_width_px(uav_rows: &[String]) -> f64 {
    let longest = uav_rows
        .iter()
        .map(String::as_str)
        .chain(LEGEND_SYMBOL_ROWS)
        .map(|text| text_width_px(text, LEGEND_TEXT_PX))
        .fold(0.0, f64::max);
    (LEGEND_LABEL_X_PX + longest + 16.0).max(LEGEND_MIN_WIDTH_PX)
}

/// The legend in the side panel: one row per UAV (`uav_rows`), then the symbols.
fn legend(mut d: Drawing, uav_rows: &[String], panel_x: f64, labels: &mut Vec<String>) -> Drawing {
    let x = panel_x + 14.0;
    let label_x = panel_x + LEGEND_LABEL_X_PX;
    let mut y = MARGIN_TOP_PX + 14.0;
    d = d.raw("<g class=\"legend\">");
    labels.push(Label::new("Legend", x, y, 11.0).to_svg());
    y += 22.0;
    for (i, row) in uav_rows.iter().enumerate() {
        let colour = uav_colour(i);
        d = d.raw(&format!(
            "<path d=\"M{} {}h24\" stroke=\"{colour}\" stroke-width=\"{PATH_WIDTH_PX}\"/>",
            fmt_num(x),
            fmt_num(y - 4.0)
        ));
        labels.push(Label::new(row, label_x, y, LEGEND_TEXT_PX).to_svg());
        y += 18.0;
    }
    y += 8.0;
    let symbols = [
        format!(
            "<rect x=\"{}\" y=\"{}\" width=\"24\" height=\"12\" fill=\"{}\" stroke=\"{}\"/>",
            fmt_num(x),
            fmt_num(y - 10.0),
            ShapeStyle::THREAT.fill,
            ShapeStyle::THREAT.stroke
        ),
        target_marker(x + 12.0, y + 20.0 - 4.0),
        format!(
            "<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"#fff\" stroke=\"#000\" stroke-width=\"1.5\"/>\
             <path d=\"M{} {}h16\" stroke=\"#000\" stroke-width=\"1.5\"/>",
            fmt_num(x + 4.0),
            fmt_num(y + 40.0 - 4.0),
            fmt_num(x + 4.0),
            fmt_num(y + 40.0 - 4.0)
        ),
        format!(
            "<rect x=\"{}\" y=\"{}\" width=\"8\" height=\"8\" fill=\"#888\" stroke=\"#000\" stroke-width=\"0.8\"/>",
            fmt_num(x + 8.0),
            fmt_num(y + 60.0 - 8.0)
        ),
        format!(
            "<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"#888\" stroke=\"#000\" stroke-width=\"0.8\"/>",
            fmt_num(x + 12.0),
            fmt_num(y + 80.0 - 4.0)
        ),
    ];
    for (symbol, text) in symbols.iter().zip(LEGEND_SYMBOL_ROWS) {
        d = d.raw(symbol);
        labels.push(Label::new(text, label_x, y, LEGEND_TEXT_PX).to_svg());
        y += 20.0;
    }
    d.raw("</g>")
}

fn maneuver_name(m: &ManeuverReport) -> &'static str {
    match m {
        ManeuverReport::SpeedControl { .. } => "speed",
        ManeuverReport::Circling { .. } => "circling",
        ManeuverReport::Detour { .. } => "detour",
    }
}
