//! Charts of a mission as SVG text: the paper's Figs. 19-21 and 23 and a convergence plot.
//!
//! Every chart is a pure function from a small data struct to an SVG document, titled with
//! what it shows, with units on every axis and a legend. Text is drawn as vector strokes
//! ([`text`]), so the pictures need no system font and rasterise identically everywhere;
//! every number is written with at most two decimals, so the same data give the same bytes.
//!
//! Elements carry `class` (and `data-uav` / `data-text`) attributes naming what they show,
//! so tests and scripts can count them.

mod figures;
pub mod placement;
pub mod text;

use std::fmt::Write as _;

pub use figures::{
    ConvergenceChart, ConvergenceSeries, DplBar, EtaErrorBar, SpeedBar, TimeWindow,
    convergence_svg, dpl_svg, eta_error_svg, speeds_svg, time_windows_svg,
};
use text::{Anchor, Label};

/// Colour of the `index`-th UAV (scenario order), shared by every picture of a mission.
pub fn uav_colour(index: usize) -> &'static str {
    const PALETTE: [&str; 10] = [
        "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
        "#bcbd22", "#17becf",
    ];
    PALETTE[index % PALETTE.len()]
}

/// The colours of the first `n` UAVs.
pub fn uav_colour_list(n: usize) -> Vec<&'static str> {
    (0..n).map(uav_colour).collect()
}

/// `value` with at most two decimals and no trailing zeros (`-0` is written `0`): the one
/// number format of the pictures.
pub fn fmt_num(value: f64) -> String {
    if !value.is_finite() {
        return "0".to_owned();
    }
    let mut s = format!("{value:.2}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" { "0".to_owned() } else { s }
}

/// An SVG document being written.
#[derive(Debug)]
pub struct Svg {
    out: String,
}

impl Svg {
    /// A `width_px` x `height_px` document on a white background; `title` becomes its
    /// `<title>` (the drawn title is [`Svg::heading`]).
    pub fn new(width_px: f64, height_px: f64, title: &str) -> Self {
        let (w, h) = (fmt_num(width_px), fmt_num(height_px));
        let mut out = String::new();
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
             viewBox=\"0 0 {w} {h}\">"
        );
        let _ = writeln!(out, "<title>{}</title>", text::escape_attr(title));
        let _ = writeln!(out, "<rect width=\"{w}\" height=\"{h}\" fill=\"#fff\"/>");
        Self { out }
    }

    /// Appends raw SVG text (one or more complete elements).
    pub fn raw(&mut self, element: &str) {
        self.out.push_str(element);
        if !element.ends_with('\n') {
            self.out.push('\n');
        }
    }

    /// Opens a group `<g class="...">`; close it with [`Svg::end_group`].
    pub fn group(&mut self, class: &str) {
        let _ = writeln!(self.out, "<g class=\"{}\">", text::escape_attr(class));
    }

    /// Closes the innermost group.
    pub fn end_group(&mut self) {
        self.out.push_str("</g>\n");
    }

    /// A line; `dash` is an SVG dash array such as `"6 4"`.
    pub fn line(&mut self, from: (f64, f64), to: (f64, f64), stroke: &str, width: f64) {
        self.line_dashed(from, to, stroke, width, None, "");
    }

    /// A line with an optional dash array and class.
    pub fn line_dashed(
        &mut self,
        from: (f64, f64),
        to: (f64, f64),
        stroke: &str,
        width: f64,
        dash: Option<&str>,
        class: &str,
    ) {
        let dash = dash.map_or(String::new(), |d| format!(" stroke-dasharray=\"{d}\""));
        let class = class_attr(class);
        let _ = writeln!(
            self.out,
            "<line{class} x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{stroke}\" \
             stroke-width=\"{}\"{dash}/>",
            fmt_num(from.0),
            fmt_num(from.1),
            fmt_num(to.0),
            fmt_num(to.1),
            fmt_num(width)
        );
    }

    /// A rectangle from its top-left corner; `extra` is added to the element verbatim
    /// (e.g. ` data-uav="U1"`).
    pub fn rect(&mut self, corner: (f64, f64), size: (f64, f64), style: &Style<'_>, extra: &str) {
        let _ = writeln!(
            self.out,
            "<rect{} x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"{}{extra}/>",
            class_attr(style.class),
            fmt_num(corner.0),
            fmt_num(corner.1),
            fmt_num(size.0.max(0.0)),
            fmt_num(size.1.max(0.0)),
            style.attrs()
        );
    }

    /// A polyline through `points`.
    pub fn polyline(&mut self, points: &[(f64, f64)], style: &Style<'_>, extra: &str) {
        let pts = points_attr(points);
        let _ = writeln!(
            self.out,
            "<polyline{} points=\"{pts}\"{}{extra}/>",
            class_attr(style.class),
            style.attrs()
        );
    }

    /// A closed polygon through `points`.
    pub fn polygon(&mut self, points: &[(f64, f64)], style: &Style<'_>, extra: &str) {
        let pts = points_attr(points);
        let _ = writeln!(
            self.out,
            "<polygon{} points=\"{pts}\"{}{extra}/>",
            class_attr(style.class),
            style.attrs()
        );
    }

    /// A circle.
    pub fn circle(&mut self, centre: (f64, f64), radius: f64, style: &Style<'_>, extra: &str) {
        let _ = writeln!(
            self.out,
            "<circle{} cx=\"{}\" cy=\"{}\" r=\"{}\"{}{extra}/>",
            class_attr(style.class),
            fmt_num(centre.0),
            fmt_num(centre.1),
            fmt_num(radius),
            style.attrs()
        );
    }

    /// A line of text, drawn as strokes.
    pub fn label(&mut self, label: &Label<'_>) {
        self.out.push_str(&label.to_svg());
    }

    /// The picture's title, centred at the top of a `width_px` wide picture.
    pub fn heading(&mut self, width_px: f64, title: &str) {
        self.group("title");
        self.label(&Label::new(title, width_px / 2.0, 28.0, 15.0).anchor(Anchor::Middle));
        self.end_group();
    }

    /// The finished document.
    pub fn finish(mut self) -> String {
        self.out.push_str("</svg>\n");
        self.out
    }
}

fn class_attr(class: &str) -> String {
    if class.is_empty() {
        String::new()
    } else {
        format!(" class=\"{}\"", text::escape_attr(class))
    }
}

/// Fill, stroke and class of a shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style<'a> {
    /// Fill colour, or `"none"`.
    pub fill: &'a str,
    /// Fill opacity in `[0, 1]`.
    pub fill_opacity: f64,
    /// Stroke colour, or `"none"`.
    pub stroke: &'a str,
    /// Stroke width, pixels.
    pub stroke_width: f64,
    /// Dash array, or `""` for a solid stroke.
    pub dash: &'a str,
    /// The element's class, or `""`.
    pub class: &'a str,
}

impl<'a> Style<'a> {
    /// A filled shape without an outline.
    pub fn fill(colour: &'a str) -> Self {
        Self {
            fill: colour,
            fill_opacity: 1.0,
            stroke: "none",
            stroke_width: 0.0,
            dash: "",
            class: "",
        }
    }

    /// An outline without a fill.
    pub fn stroke(colour: &'a str, width: f64) -> Self {
        Self {
            fill: "none",
            fill_opacity: 1.0,
            stroke: colour,
            stroke_width: width,
            dash: "",
            class: "",
        }
    }

    /// The same style with an outline.
    pub fn outlined(mut self, colour: &'a str, width: f64) -> Self {
        self.stroke = colour;
        self.stroke_width = width;
        self
    }

    /// The same style with a fill opacity.
    pub fn opacity(mut self, fill_opacity: f64) -> Self {
        self.fill_opacity = fill_opacity;
        self
    }

    /// The same style dashed.
    pub fn dashed(mut self, dash: &'a str) -> Self {
        self.dash = dash;
        self
    }

    /// The same style with a class.
    pub fn class(mut self, class: &'a str) -> Self {
        self.class = class;
        self
    }

    fn attrs(&self) -> String {
        let mut s = format!(" fill=\"{}\"", self.fill);
        if self.fill != "none" && self.fill_opacity < 1.0 {
            let _ = write!(s, " fill-opacity=\"{}\"", fmt_num(self.fill_opacity));
        }
        if self.stroke != "none" {
            let _ = write!(
                s,
                " stroke=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\"",
                self.stroke,
                fmt_num(self.stroke_width)
            );
            if !self.dash.is_empty() {
                let _ = write!(s, " stroke-dasharray=\"{}\"", self.dash);
            }
        }
        s
    }
}

/// A linear axis: data values in `[min, max]` mapped onto pixels `[from_px, to_px]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearScale {
    /// Smallest data value shown.
    pub min: f64,
    /// Largest data value shown (> `min`).
    pub max: f64,
    /// Pixel of `min`.
    pub from_px: f64,
    /// Pixel of `max`.
    pub to_px: f64,
}

impl LinearScale {
    /// The pixel of `value`.
    pub fn px(&self, value: f64) -> f64 {
        let span = self.max - self.min;
        let t = if span > 0.0 {
            (value - self.min) / span
        } else {
            0.0
        };
        self.from_px + t * (self.to_px - self.from_px)
    }
}

/// Round tick values covering `[lo, hi]`, about `target` of them, with a step of 1, 2 or 5
/// times a power of ten: `(first, last, step)`, `first <= lo` and `last >= hi`.
pub fn nice_range(lo: f64, hi: f64, target: usize) -> (f64, f64, f64) {
    let (lo, hi) = if lo.is_finite() && hi.is_finite() {
        (lo.min(hi), lo.max(hi))
    } else {
        (0.0, 1.0)
    };
    let span = if hi - lo > 0.0 {
        hi - lo
    } else {
        lo.abs().max(1.0)
    };
    let raw = span / target.max(1) as f64;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * magnitude);
    let first = (lo / step).floor() * step;
    let mut last = (hi / step).ceil() * step;
    if last <= first {
        last = first + step;
    }
    (first, last, step)
}

/// The tick values of `nice_range`'s output.
pub fn ticks(first: f64, last: f64, step: f64) -> Vec<f64> {
    let n = ((last - first) / step).round().max(0.0) as usize;
    (0..=n).map(|k| first + k as f64 * step).collect()
}

/// A tick value written with as many decimals as the step needs.
pub fn tick_text(value: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let s = format!("{value:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        format!("{:.decimals$}", 0.0)
    } else {
        s
    }
}

/// `points` as an SVG `points` attribute value: `x,y` pairs separated by spaces.
fn points_attr(points: &[(f64, f64)]) -> String {
    let mut pts = String::new();
    for (k, &(x, y)) in points.iter().enumerate() {
        if k > 0 {
            pts.push(' ');
        }
        let _ = write!(pts, "{},{}", fmt_num(x), fmt_num(y));
    }
    pts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_at_most_two_decimals() {
        assert_eq!(fmt_num(1.0), "1");
        assert_eq!(fmt_num(1.5), "1.5");
        assert_eq!(fmt_num(1.23456), "1.23");
        assert_eq!(fmt_num(-0.001), "0");
        assert_eq!(fmt_num(f64::NAN), "0");
    }

    #[test]
    fn nice_ranges_cover_the_data_with_round_steps() {
        assert_eq!(nice_range(0.0, 80.0, 5), (0.0, 80.0, 20.0));
        let (first, last, step) = nice_range(197.0, 352.0, 6);
        assert!(first <= 197.0 && last >= 352.0);
        assert_eq!(step, 50.0);
        let (first, last, step) = nice_range(0.0, 0.0, 5);
        assert!(first <= 0.0 && last > 0.0 && step > 0.0);
        assert_eq!(ticks(0.0, 80.0, 20.0), vec![0.0, 20.0, 40.0, 60.0, 80.0]);
        assert_eq!(tick_text(0.30000000000000004, 0.1), "0.3");
        assert_eq!(tick_text(-0.0, 0.5), "0.0");
    }

    #[test]
    fn a_document_is_well_formed() {
        let mut svg = Svg::new(100.0, 50.0, "t & t");
        svg.group("g");
        svg.rect((1.0, 2.0), (3.0, 4.0), &Style::fill("#000"), "");
        svg.end_group();
        let s = svg.finish();
        assert!(s.starts_with("<svg xmlns"));
        assert!(s.contains("<title>t &amp; t</title>"));
        assert!(s.ends_with("</svg>\n"));
    }
}
