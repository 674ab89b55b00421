//! The mission charts: time windows (paper Fig. 19), speeds (Fig. 20), DPL before and after
//! the rendezvous (Fig. 21), ETA error (Fig. 23) and the swarm planners' convergence.

use super::text::{Anchor, Label};
use super::{LinearScale, Style, Svg, fmt_num, nice_range, tick_text, ticks, uav_colour};

/// Size of every chart, pixels (about 19 cm wide at A4 print resolution).
const WIDTH_PX: f64 = 880.0;
const HEIGHT_PX: f64 = 480.0;
/// The plot area inside the chart.
const LEFT_PX: f64 = 90.0;
const TOP_PX: f64 = 56.0;
const RIGHT_PX: f64 = 620.0;
const BOTTOM_PX: f64 = 410.0;
/// Where the legend starts.
const LEGEND_X_PX: f64 = 640.0;
const TICK_SIZE_PX: f64 = 9.0;
const AXIS_TITLE_SIZE_PX: f64 = 11.0;

/// One UAV's feasible arrival window (Fig. 19).
#[derive(Clone, Debug, PartialEq)]
pub struct TimeWindow {
    /// The UAV.
    pub uav_id: String,
    /// Earliest arrival, its DPL at `v_max`, seconds.
    pub t_min_s: f64,
    /// Latest arrival by speed alone, its DPL at `v_min`, seconds.
    pub t_max_s: f64,
    /// When it arrives, seconds.
    pub arrival_s: f64,
}

/// One UAV's speeds (Fig. 20).
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedBar {
    /// The UAV.
    pub uav_id: String,
    /// Slowest allowed speed, m/s.
    pub v_min_mps: f64,
    /// Fastest allowed speed, m/s.
    pub v_max_mps: f64,
    /// The speed flown, m/s.
    pub speed_mps: f64,
}

/// One UAV's path length before and after the rendezvous (Fig. 21).
#[derive(Clone, Debug, PartialEq)]
pub struct DplBar {
    /// The UAV.
    pub uav_id: String,
    /// The Dubins path length planned, metres.
    pub before_m: f64,
    /// The length flown after the maneuver, metres.
    pub after_m: f64,
}

/// One UAV's absolute ETA error (Fig. 23).
#[derive(Clone, Debug, PartialEq)]
pub struct EtaErrorBar {
    /// The UAV.
    pub uav_id: String,
    /// |arrival - target arrival|, seconds.
    pub error_s: f64,
}

/// One curve of a convergence chart.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvergenceSeries {
    /// Legend text (a UAV or a method).
    pub label: String,
    /// Best fitness after the initialisation (`[0]`) and after each iteration.
    pub best_fitness: Vec<f64>,
}

/// A convergence chart: best fitness per iteration.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvergenceChart {
    /// The title.
    pub title: String,
    /// The y axis title, with its unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<ConvergenceSeries>,
}

/// A legend swatch.
enum Swatch<'a> {
    Box(&'a str, f64),
    Line(&'a str, &'a str),
    Marker(&'a str),
    Whisker,
}

/// The legend at the right of the plot.
fn legend(svg: &mut Svg, entries: &[(Swatch<'_>, &str)]) {
    svg.group("legend");
    let mut y = TOP_PX + 8.0;
    for (swatch, text) in entries {
        let x = LEGEND_X_PX;
        match *swatch {
            Swatch::Box(colour, opacity) => svg.rect(
                (x, y - 9.0),
                (18.0, 10.0),
                &Style::fill(colour).opacity(opacity).outlined(colour, 1.0),
                "",
            ),
            Swatch::Line(colour, dash) => svg.line_dashed(
                (x, y - 4.0),
                (x + 18.0, y - 4.0),
                colour,
                2.0,
                Some(dash),
                "",
            ),
            Swatch::Marker(colour) => diamond(svg, (x + 9.0, y - 4.0), 5.0, colour, ""),
            Swatch::Whisker => whisker(svg, x + 9.0, y - 9.0, y + 1.0, 8.0),
        }
        svg.label(&Label::new(text, x + 26.0, y, 9.0));
        y += 20.0;
    }
    svg.end_group();
}

fn diamond(svg: &mut Svg, c: (f64, f64), r: f64, colour: &str, extra: &str) {
    svg.polygon(
        &[
            (c.0, c.1 - r),
            (c.0 + r, c.1),
            (c.0, c.1 + r),
            (c.0 - r, c.1),
        ],
        &Style::fill(colour).outlined("#000", 0.8).class("marker"),
        extra,
    );
}

/// A vertical I-beam from `y_top` to `y_bottom`.
fn whisker(svg: &mut Svg, x: f64, y_top: f64, y_bottom: f64, half_width: f64) {
    svg.line((x, y_top), (x, y_bottom), "#000", 1.2);
    svg.line(
        (x - half_width, y_top),
        (x + half_width, y_top),
        "#000",
        1.2,
    );
    svg.line(
        (x - half_width, y_bottom),
        (x + half_width, y_bottom),
        "#000",
        1.2,
    );
}

/// The frame, grid lines, ticks and title of a value axis. `vertical`: the y axis.
fn value_axis(svg: &mut Svg, scale: &LinearScale, step: f64, title: &str, vertical: bool) {
    svg.group(if vertical {
        "axis y-axis"
    } else {
        "axis x-axis"
    });
    for v in ticks(scale.min, scale.max, step) {
        let p = scale.px(v);
        let text = tick_text(v, step);
        if vertical {
            svg.line((LEFT_PX, p), (RIGHT_PX, p), "#ddd", 0.8);
            svg.line((LEFT_PX - 4.0, p), (LEFT_PX, p), "#222", 1.0);
            svg.label(&Label::new(&text, LEFT_PX - 7.0, p + 4.5, TICK_SIZE_PX).anchor(Anchor::End));
        } else {
            svg.line((p, TOP_PX), (p, BOTTOM_PX), "#ddd", 0.8);
            svg.line((p, BOTTOM_PX), (p, BOTTOM_PX + 4.0), "#222", 1.0);
            svg.label(&Label::new(&text, p, BOTTOM_PX + 17.0, TICK_SIZE_PX).anchor(Anchor::Middle));
        }
    }
    if vertical {
        let y = (TOP_PX + BOTTOM_PX) / 2.0;
        svg.label(
            &Label::new(title, 30.0, y, AXIS_TITLE_SIZE_PX)
                .anchor(Anchor::Middle)
                .rotate(-90.0),
        );
    } else {
        let x = (LEFT_PX + RIGHT_PX) / 2.0;
        svg.label(
            &Label::new(title, x, BOTTOM_PX + 44.0, AXIS_TITLE_SIZE_PX).anchor(Anchor::Middle),
        );
    }
    svg.end_group();
}

/// Category names along an axis, one band each; returns the band centres.
fn category_axis(svg: &mut Svg, names: &[&str], title: &str, vertical: bool) -> (Vec<f64>, f64) {
    let n = names.len().max(1) as f64;
    let (from, to) = if vertical {
        (TOP_PX, BOTTOM_PX)
    } else {
        (LEFT_PX, RIGHT_PX)
    };
    let band = (to - from) / n;
    let centres: Vec<f64> = (0..names.len())
        .map(|i| from + (i as f64 + 0.5) * band)
        .collect();
    svg.group(if vertical {
        "axis y-axis"
    } else {
        "axis x-axis"
    });
    for (name, &c) in names.iter().zip(&centres) {
        if vertical {
            svg.label(&Label::new(name, LEFT_PX - 8.0, c + 4.5, TICK_SIZE_PX).anchor(Anchor::End));
        } else {
            svg.label(&Label::new(name, c, BOTTOM_PX + 17.0, TICK_SIZE_PX).anchor(Anchor::Middle));
        }
    }
    if vertical {
        svg.label(
            &Label::new(title, 30.0, (TOP_PX + BOTTOM_PX) / 2.0, AXIS_TITLE_SIZE_PX)
                .anchor(Anchor::Middle)
                .rotate(-90.0),
        );
    } else {
        svg.label(
            &Label::new(
                title,
                (LEFT_PX + RIGHT_PX) / 2.0,
                BOTTOM_PX + 44.0,
                AXIS_TITLE_SIZE_PX,
            )
            .anchor(Anchor::Middle),
        );
    }
    svg.end_group();
    (centres, band)
}

fn frame(svg: &mut Svg) {
    svg.rect(
        (LEFT_PX, TOP_PX),
        (RIGHT_PX - LEFT_PX, BOTTOM_PX - TOP_PX),
        &Style::stroke("#222", 1.0).class("frame"),
        "",
    );
}

fn uav_attr(uav_id: &str) -> String {
    format!(" data-uav=\"{}\"", super::text::escape_attr(uav_id))
}

/// A y scale from 0 to a round value above `max`; `(scale, step)`.
fn zero_based_y(max: f64) -> (LinearScale, f64) {
    let (_, last, step) = nice_range(0.0, max, 5);
    (
        LinearScale {
            min: 0.0,
            max: last,
            from_px: BOTTOM_PX,
            to_px: TOP_PX,
        },
        step,
    )
}

/// Fig. 19: each UAV's arrival window `[T_min, T_max]` as a bar, its arrival time as a
/// diamond and the common ETA as a dashed line.
pub fn time_windows_svg(windows: &[TimeWindow], eta_s: f64) -> String {
    let title = "Arrival time windows [T_min, T_max] per UAV, and the ETA";
    let mut svg = Svg::new(WIDTH_PX, HEIGHT_PX, title);
    svg.heading(WIDTH_PX, title);
    let lo = windows.iter().map(|w| w.t_min_s).fold(eta_s, f64::min);
    let hi = windows
        .iter()
        .map(|w| w.t_max_s.max(w.arrival_s))
        .fold(eta_s, f64::max);
    let pad = (hi - lo).max(1.0) * 0.05;
    let (first, last, step) = nice_range((lo - pad).max(0.0), hi + pad, 6);
    let x = LinearScale {
        min: first,
        max: last,
        from_px: LEFT_PX,
        to_px: RIGHT_PX,
    };
    value_axis(&mut svg, &x, step, "time (s)", false);
    let names: Vec<&str> = windows.iter().map(|w| w.uav_id.as_str()).collect();
    let (centres, band) = category_axis(&mut svg, &names, "UAV", true);
    svg.group("windows");
    for (i, (w, &c)) in windows.iter().zip(&centres).enumerate() {
        let colour = uav_colour(i);
        let h = band * 0.5;
        let (x0, x1) = (x.px(w.t_min_s), x.px(w.t_max_s));
        svg.rect(
            (x0, c - h / 2.0),
            (x1 - x0, h),
            &Style::fill(colour)
                .opacity(0.35)
                .outlined(colour, 1.2)
                .class("window"),
            &uav_attr(&w.uav_id),
        );
        diamond(
            &mut svg,
            (x.px(w.arrival_s), c),
            5.0,
            colour,
            &uav_attr(&w.uav_id),
        );
    }
    svg.end_group();
    let ex = x.px(eta_s);
    svg.line_dashed(
        (ex, TOP_PX),
        (ex, BOTTOM_PX),
        "#c00",
        1.6,
        Some("6 4"),
        "eta",
    );
    let eta_text = format!("ETA {} s", fmt_num((eta_s * 10.0).round() / 10.0));
    svg.label(
        &Label::new(&eta_text, ex, TOP_PX - 6.0, 9.0)
            .anchor(Anchor::Middle)
            .colour("#c00"),
    );
    frame(&mut svg);
    legend(
        &mut svg,
        &[
            (Swatch::Box("#888", 0.35), "window [T_min, T_max]"),
            (Swatch::Marker("#888"), "arrival time"),
            (Swatch::Line("#c00", "6 4"), "ETA (common time)"),
        ],
    );
    svg.finish()
}

/// Fig. 20: the speed each UAV flies, within its range `[v_min, v_max]`.
pub fn speeds_svg(bars: &[SpeedBar]) -> String {
    let title = "Speed flown by each UAV within its speed range";
    let mut svg = Svg::new(WIDTH_PX, HEIGHT_PX, title);
    svg.heading(WIDTH_PX, title);
    let max = bars
        .iter()
        .map(|b| b.v_max_mps.max(b.speed_mps))
        .fold(1.0, f64::max);
    let (y, step) = zero_based_y(max * 1.05);
    value_axis(&mut svg, &y, step, "speed (m/s)", true);
    let names: Vec<&str> = bars.iter().map(|b| b.uav_id.as_str()).collect();
    let (centres, band) = category_axis(&mut svg, &names, "UAV", false);
    svg.group("bars");
    for (i, (b, &c)) in bars.iter().zip(&centres).enumerate() {
        let w = band * 0.5;
        let top = y.px(b.speed_mps);
        svg.rect(
            (c - w / 2.0, top),
            (w, BOTTOM_PX - top),
            &Style::fill(uav_colour(i)).class("bar speed"),
            &uav_attr(&b.uav_id),
        );
        whisker(&mut svg, c, y.px(b.v_max_mps), y.px(b.v_min_mps), w * 0.3);
        let value = fmt_num((b.speed_mps * 10.0).round() / 10.0);
        svg.label(&Label::new(&value, c, top - 5.0, 8.0).anchor(Anchor::Middle));
    }
    svg.end_group();
    frame(&mut svg);
    legend(
        &mut svg,
        &[
            (Swatch::Box("#888", 1.0), "speed flown"),
            (Swatch::Whisker, "range [v_min, v_max]"),
        ],
    );
    svg.finish()
}

/// Fig. 21: each UAV's Dubins path length before the rendezvous and the length flown
/// after its maneuver, kilometres.
pub fn dpl_svg(bars: &[DplBar]) -> String {
    let title = "Dubins path length (DPL) before and after the rendezvous";
    let mut svg = Svg::new(WIDTH_PX, HEIGHT_PX, title);
    svg.heading(WIDTH_PX, title);
    let max_km = bars
        .iter()
        .map(|b| b.before_m.max(b.after_m) / 1000.0)
        .fold(1.0, f64::max);
    let (y, step) = zero_based_y(max_km * 1.05);
    value_axis(&mut svg, &y, step, "path length (km)", true);
    let names: Vec<&str> = bars.iter().map(|b| b.uav_id.as_str()).collect();
    let (centres, band) = category_axis(&mut svg, &names, "UAV", false);
    const BEFORE: &str = "#9ab";
    const AFTER: &str = "#e07b39";
    svg.group("bars");
    for (b, &c) in bars.iter().zip(&centres) {
        let w = band * 0.35;
        for (k, (value_m, colour, class)) in [
            (b.before_m, BEFORE, "bar before"),
            (b.after_m, AFTER, "bar after"),
        ]
        .into_iter()
        .enumerate()
        {
            let top = y.px(value_m / 1000.0);
            let left = c - w + k as f64 * w;
            svg.rect(
                (left, top),
                (w, BOTTOM_PX - top),
                &Style::fill(colour).class(class),
                &uav_attr(&b.uav_id),
            );
        }
        let value = format!("{:.2}", b.after_m / 1000.0);
        let top = y.px(b.before_m.max(b.after_m) / 1000.0);
        svg.label(&Label::new(&value, c, top - 5.0, 7.5).anchor(Anchor::Middle));
    }
    svg.end_group();
    frame(&mut svg);
    legend(
        &mut svg,
        &[
            (Swatch::Box(BEFORE, 1.0), "before (planned DPL)"),
            (Swatch::Box(AFTER, 1.0), "after (flown)"),
        ],
    );
    svg.finish()
}

/// The unit that shows `max_s` with a leading digit: `(name, seconds per unit)`.
fn time_unit(max_s: f64) -> (&'static str, f64) {
    if max_s >= 1.0 {
        ("s", 1.0)
    } else if max_s >= 1e-3 {
        ("ms", 1e-3)
    } else if max_s >= 1e-6 {
        ("µs", 1e-6)
    } else if max_s >= 1e-9 {
        ("ns", 1e-9)
    } else {
        ("ps", 1e-12)
    }
}

/// Fig. 23: each UAV's absolute ETA error, in the unit that suits the largest one.
pub fn eta_error_svg(bars: &[EtaErrorBar]) -> String {
    let title = "Absolute ETA error per UAV |arrival - target arrival|";
    let mut svg = Svg::new(WIDTH_PX, HEIGHT_PX, title);
    svg.heading(WIDTH_PX, title);
    let max_s = bars.iter().map(|b| b.error_s.abs()).fold(0.0, f64::max);
    let (unit, per_unit) = time_unit(if max_s > 0.0 { max_s } else { 1e-9 });
    let (y, step) = zero_based_y((max_s / per_unit).max(1.0));
    value_axis(&mut svg, &y, step, &format!("ETA error ({unit})"), true);
    let names: Vec<&str> = bars.iter().map(|b| b.uav_id.as_str()).collect();
    let (centres, band) = category_axis(&mut svg, &names, "UAV", false);
    svg.group("bars");
    for (i, (b, &c)) in bars.iter().zip(&centres).enumerate() {
        let w = band * 0.5;
        let value = b.error_s.abs() / per_unit;
        let top = y.px(value);
        svg.rect(
            (c - w / 2.0, top),
            (w, BOTTOM_PX - top),
            &Style::fill(uav_colour(i)).class("bar eta-error"),
            &uav_attr(&b.uav_id),
        );
        let text = fmt_num(value);
        svg.label(&Label::new(&text, c, top - 5.0, 8.0).anchor(Anchor::Middle));
    }
    svg.end_group();
    frame(&mut svg);
    let largest = format!("largest {} {unit}", fmt_num(max_s / per_unit));
    legend(&mut svg, &[(Swatch::Box("#888", 1.0), &largest)]);
    svg.finish()
}

/// Best fitness per iteration, one curve per series.
pub fn convergence_svg(chart: &ConvergenceChart) -> String {
    let mut svg = Svg::new(WIDTH_PX, HEIGHT_PX, &chart.title);
    svg.heading(WIDTH_PX, &chart.title);
    let finite = || {
        chart
            .series
            .iter()
            .flat_map(|s| s.best_fitness.iter().copied())
            .filter(|v| v.is_finite())
    };
    let lo = finite().fold(f64::INFINITY, f64::min);
    let hi = finite().fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (0.0, 1.0) };
    let (y_first, y_last, y_step) = nice_range(lo, hi, 5);
    let y = LinearScale {
        min: y_first,
        max: y_last,
        from_px: BOTTOM_PX,
        to_px: TOP_PX,
    };
    let iterations = chart
        .series
        .iter()
        .map(|s| s.best_fitness.len().saturating_sub(1))
        .max()
        .unwrap_or(0)
        .max(1);
    let (_, x_last, x_step) = nice_range(0.0, iterations as f64, 8);
    let x = LinearScale {
        min: 0.0,
        max: x_last,
        from_px: LEFT_PX,
        to_px: RIGHT_PX,
    };
    value_axis(&mut svg, &y, y_step, &chart.y_label, true);
    value_axis(&mut svg, &x, x_step, "iteration", false);
    svg.group("curves");
    for (i, s) in chart.series.iter().enumerate() {
        let points: Vec<(f64, f64)> = s
            .best_fitness
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(k, &v)| (x.px(k as f64), y.px(v)))
            .collect();
        svg.polyline(
            &points,
            &Style::stroke(uav_colour(i), 1.6).class("curve"),
            &format!(" data-series=\"{}\"", super::text::escape_attr(&s.label)),
        );
    }
    svg.end_group();
    frame(&mut svg);
    let entries: Vec<(Swatch<'_>, &str)> = chart
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| (Swatch::Line(uav_colour(i), "none"), s.label.as_str()))
        .collect();
    legend(&mut svg, &entries);
    svg.finish()
}

/// Width of the widest of `texts` at `size_px` (used to size legends in tests).
#[cfg(test)]
fn widest_px(texts: &[&str], size_px: f64) -> f64 {
    use super::text::text_width_px;
    texts
        .iter()
        .map(|t| text_width_px(t, size_px))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count(svg: &str, needle: &str) -> usize {
        svg.matches(needle).count()
    }

    fn windows() -> Vec<TimeWindow> {
        (0..3)
            .map(|i| TimeWindow {
                uav_id: format!("U{}", i + 1),
                t_min_s: 200.0 + 10.0 * i as f64,
                t_max_s: 300.0 + 10.0 * i as f64,
                arrival_s: 256.9,
            })
            .collect()
    }

    #[test]
    fn time_windows_have_one_bar_and_one_marker_per_uav_and_the_eta() {
        let svg = time_windows_svg(&windows(), 256.9);
        assert_eq!(count(&svg, "class=\"window\""), 3);
        assert_eq!(count(&svg, "class=\"marker\" points"), 3 + 1);
        assert_eq!(count(&svg, "class=\"eta\""), 1);
        assert!(svg.contains("data-text=\"time (s)\""));
        assert!(svg.contains("data-text=\"ETA 256.9 s\""));
        assert!(svg.contains("class=\"legend\""));
        assert_eq!(svg, time_windows_svg(&windows(), 256.9));
    }

    #[test]
    fn bar_charts_label_their_axes_and_uavs() {
        let speeds = speeds_svg(&[SpeedBar {
            uav_id: "U1".into(),
            v_min_mps: 40.0,
            v_max_mps: 80.0,
            speed_mps: 61.38,
        }]);
        assert!(speeds.contains("data-text=\"speed (m/s)\""));
        assert!(speeds.contains("data-text=\"U1\""));
        assert_eq!(count(&speeds, "class=\"bar speed\""), 1);
        let dpl = dpl_svg(&[DplBar {
            uav_id: "U1".into(),
            before_m: 15_770.0,
            after_m: 16_701.0,
        }]);
        assert!(dpl.contains("data-text=\"path length (km)\""));
        assert_eq!(count(&dpl, "class=\"bar before\""), 1);
        assert_eq!(count(&dpl, "class=\"bar after\""), 1);
    }

    #[test]
    fn eta_errors_pick_a_readable_unit() {
        let svg = eta_error_svg(&[EtaErrorBar {
            uav_id: "U1".into(),
            error_s: 1.8e-12,
        }]);
        assert!(svg.contains("data-text=\"ETA error (ps)\""), "{svg}");
        let zero = eta_error_svg(&[EtaErrorBar {
            uav_id: "U1".into(),
            error_s: 0.0,
        }]);
        assert!(zero.contains("data-text=\"ETA error (ns)\""));
        assert!(zero.contains("data-text=\"largest 0 ns\""));
    }

    #[test]
    fn convergence_draws_one_curve_per_series() {
        let chart = ConvergenceChart {
            title: "Convergence".into(),
            y_label: "best fitness (m)".into(),
            series: vec![
                ConvergenceSeries {
                    label: "U1".into(),
                    best_fitness: vec![30.0, 20.0, 15.0],
                },
                ConvergenceSeries {
                    label: "U2".into(),
                    best_fitness: vec![f64::INFINITY, 25.0, 24.0],
                },
            ],
        };
        let svg = convergence_svg(&chart);
        assert_eq!(count(&svg, "class=\"curve\""), 2);
        assert!(svg.contains("data-text=\"iteration\""));
        assert!(svg.contains("data-text=\"best fitness (m)\""));
    }

    #[test]
    fn legends_fit_in_the_picture() {
        let w = widest_px(
            &[
                "window [T_min, T_max]",
                "range [v_min, v_max]",
                "before (planned DPL)",
            ],
            9.0,
        );
        assert!(LEGEND_X_PX + 26.0 + w < WIDTH_PX, "{w}");
    }
}
