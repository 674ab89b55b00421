//! Box plots of a study, one box per planner, drawn with the mission charts' code
//! ([`crate::chart`]): the box spans the quartiles, the bar inside is the median, the
//! whiskers reach the smallest and largest values, the cross is the mean.

use crate::chart::text::{Anchor, Label};
use crate::chart::{LinearScale, Style, Svg, nice_range, tick_text, ticks, uav_colour};

use super::tables::{Stats, StudyTables};

/// One box.
struct BoxData<'a> {
    label: &'a str,
    stats: Option<&'a Stats>,
}

const WIDTH_PX: f64 = 720.0;
const HEIGHT_PX: f64 = 420.0;
const LEFT_PX: f64 = 80.0;
const RIGHT_PX: f64 = 20.0;
const TOP_PX: f64 = 50.0;
const BOTTOM_PX: f64 = 60.0;

/// Total flown length of the planned runs, per planner.
pub(super) fn length_svg(tables: &StudyTables) -> String {
    let boxes: Vec<BoxData<'_>> = tables
        .by_planner
        .iter()
        .map(|r| BoxData {
            label: &r.planner,
            stats: r.total_length_km.as_ref(),
        })
        .collect();
    box_plot(
        "Total flown length of the planned runs, per planner",
        "total length (km)",
        &boxes,
    )
}

/// Arrival spread of the planned runs, per planner.
pub(super) fn spread_svg(tables: &StudyTables) -> String {
    let boxes: Vec<BoxData<'_>> = tables
        .by_planner
        .iter()
        .map(|r| BoxData {
            label: &r.planner,
            stats: r.arrival_spread_s.as_ref(),
        })
        .collect();
    box_plot(
        "Arrival spread of the planned runs, per planner",
        "latest - earliest arrival (s)",
        &boxes,
    )
}

fn box_plot(title: &str, y_label: &str, boxes: &[BoxData<'_>]) -> String {
    let mut svg = Svg::new(WIDTH_PX, HEIGHT_PX, title);
    svg.heading(WIDTH_PX, title);
    let lo = boxes
        .iter()
        .filter_map(|b| b.stats)
        .map(|s| s.min)
        .fold(f64::INFINITY, f64::min);
    let hi = boxes
        .iter()
        .filter_map(|b| b.stats)
        .map(|s| s.max)
        .fold(f64::NEG_INFINITY, f64::max);
    let (first, last, step) = nice_range(lo, hi, 6);
    let y = LinearScale {
        min: first,
        max: last,
        from_px: HEIGHT_PX - BOTTOM_PX,
        to_px: TOP_PX,
    };
    let plot_w = WIDTH_PX - LEFT_PX - RIGHT_PX;
    svg.group("axes");
    svg.line((LEFT_PX, y.px(first)), (LEFT_PX, y.px(last)), "#222", 1.0);
    svg.line(
        (LEFT_PX, y.px(first)),
        (WIDTH_PX - RIGHT_PX, y.px(first)),
        "#222",
        1.0,
    );
    for t in ticks(first, last, step) {
        let py = y.px(t);
        svg.line_dashed(
            (LEFT_PX, py),
            (WIDTH_PX - RIGHT_PX, py),
            "#ddd",
            0.5,
            None,
            "grid",
        );
        let text = tick_text(t, step);
        svg.label(&Label::new(&text, LEFT_PX - 6.0, py + 4.0, 10.0).anchor(Anchor::End));
    }
    svg.label(
        &Label::new(y_label, 22.0, (TOP_PX + HEIGHT_PX - BOTTOM_PX) / 2.0, 11.0)
            .anchor(Anchor::Middle)
            .rotate(-90.0),
    );
    svg.end_group();
    let slot = plot_w / boxes.len().max(1) as f64;
    for (k, b) in boxes.iter().enumerate() {
        let cx = LEFT_PX + slot * (k as f64 + 0.5);
        let colour = uav_colour(k);
        svg.group("box");
        svg.label(
            &Label::new(b.label, cx, HEIGHT_PX - BOTTOM_PX + 20.0, 11.0).anchor(Anchor::Middle),
        );
        match b.stats {
            None => {
                svg.label(
                    &Label::new("no planned run", cx, y.px((first + last) / 2.0), 10.0)
                        .anchor(Anchor::Middle),
                );
            }
            Some(s) => draw_box(&mut svg, &y, cx, (slot * 0.4).min(60.0), colour, s),
        }
        svg.end_group();
    }
    svg.finish()
}

fn draw_box(svg: &mut Svg, y: &LinearScale, cx: f64, width: f64, colour: &str, s: &Stats) {
    let half = width / 2.0;
    svg.line((cx, y.px(s.min)), (cx, y.px(s.q1)), colour, 1.2);
    svg.line((cx, y.px(s.q3)), (cx, y.px(s.max)), colour, 1.2);
    for v in [s.min, s.max] {
        svg.line(
            (cx - half / 2.0, y.px(v)),
            (cx + half / 2.0, y.px(v)),
            colour,
            1.2,
        );
    }
    let top = y.px(s.q3);
    let height = (y.px(s.q1) - top).max(1.0);
    svg.rect(
        (cx - half, top),
        (width, height),
        &Style::fill(colour)
            .opacity(0.3)
            .outlined(colour, 1.2)
            .class("quartiles"),
        "",
    );
    svg.line(
        (cx - half, y.px(s.median)),
        (cx + half, y.px(s.median)),
        colour,
        2.5,
    );
    let (mx, my) = (cx, y.px(s.mean));
    svg.line((mx - 4.0, my - 4.0), (mx + 4.0, my + 4.0), "#222", 1.0);
    svg.line((mx - 4.0, my + 4.0), (mx + 4.0, my - 4.0), "#222", 1.0);
    let n = format!("n = {}", s.n);
    svg.label(&Label::new(&n, cx, y.px(s.max) - 8.0, 9.0).anchor(Anchor::Middle));
}
