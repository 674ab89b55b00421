//! SVG drawings of a mission area: threats as their true shapes, flown paths as their
//! primitives (exact arcs and segments), waypoint polylines, labelled points, heading
//! arrows, a frame and text, with an optional side panel for a legend.
//!
//! One [`Frame`] maps world metres to picture pixels (x right, y up in the world, y down in
//! the picture), so every element of a drawing lines up. Every length and coordinate is
//! written rounded to 1/100 px (as the shortest decimal: `160`, `64.8`, `213.88`), angles of
//! rotation with three decimals.
//!
//! ```
//! use sead_geom::{Point2, Pose2, Primitive, Segment, Threat, ThreatSpec};
//! use sead_sim::draw::{Drawing, Frame, LineStyle, ShapeStyle};
//!
//! let frame = Frame::fitting(Point2::new(0.0, 0.0), Point2::new(4000.0, 2000.0), 800.0);
//! let threat = Threat::from_spec(&ThreatSpec::Circle { center_m: [2000.0, 1000.0], radius_m: 500.0 })?;
//! let path = [Primitive::Segment(Segment::new(Point2::new(0.0, 0.0), Point2::new(4000.0, 0.0)))];
//! let svg = Drawing::new(frame)
//!     .background("white", None)
//!     .threat(&threat, &ShapeStyle::THREAT)
//!     .path(&path, &LineStyle::solid("#1f77b4", 2.0))
//!     .arrow(Pose2::new(0.0, 0.0, 0.0), 30.0, "black")
//!     .point(Point2::new(4000.0, 0.0), "black", "goal")
//!     .into_document()
//!     .to_string();
//! assert!(svg.contains(r##"<circle cx="400" cy="200" fill="#f4a6a6" r="100" stroke="#b22222"/>"##));
//! assert!(svg.contains(r#"d="M0.00,400.00 L800.00,400.00""#));
//! # Ok::<(), sead_geom::GeomError>(())
//! ```

use core::f64::consts::FRAC_PI_2;

use sead_geom::{Point2, Pose2, Primitive, Threat, ThreatSpec};
use svg::Document;
use svg::node::element::{Circle, Ellipse, Path, Polygon, Polyline, Rectangle, Text};

/// Two picture points closer than this are the same point, pixels: a path is continued
/// there rather than moved to.
const JOIN_TOLERANCE_PX: f64 = 0.01;

/// How world metres map to picture pixels: the world rectangle `[min, max]` fills the
/// picture's `[0, width] x [0, height]`, x to the right, world y up (picture y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    min: Point2,
    max: Point2,
    px_per_m: f64,
}

impl Frame {
    /// The rectangle `[min, max]` (metres) at `px_per_m` pixels per metre.
    pub fn new(min: Point2, max: Point2, px_per_m: f64) -> Self {
        Self { min, max, px_per_m }
    }

    /// The rectangle `[min, max]` scaled so that its longer side is `size_px` pixels.
    pub fn fitting(min: Point2, max: Point2, size_px: f64) -> Self {
        let px_per_m = size_px / (max.x - min.x).max(max.y - min.y);
        Self::new(min, max, px_per_m)
    }

    /// Pixels per metre.
    pub fn px_per_m(&self) -> f64 {
        self.px_per_m
    }

    /// Width of the world rectangle in the picture, pixels.
    pub fn width_px(&self) -> f64 {
        (self.max.x - self.min.x) * self.px_per_m
    }

    /// Height of the world rectangle in the picture, pixels.
    pub fn height_px(&self) -> f64 {
        (self.max.y - self.min.y) * self.px_per_m
    }

    /// The picture position `(x, y)` of the world point `p`, pixels.
    pub fn px(&self, p: Point2) -> (f64, f64) {
        (
            (p.x - self.min.x) * self.px_per_m,
            (self.max.y - p.y) * self.px_per_m,
        )
    }

    /// `length_m` metres in pixels.
    pub fn length_px(&self, length_m: f64) -> f64 {
        length_m * self.px_per_m
    }
}

/// Fill and outline colours of a closed shape (any SVG colour).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ShapeStyle<'a> {
    /// Fill colour.
    pub fill: &'a str,
    /// Outline colour.
    pub stroke: &'a str,
}

impl ShapeStyle<'static> {
    /// Threat regions: light red, outlined in dark red.
    pub const THREAT: ShapeStyle<'static> = ShapeStyle {
        fill: "#f4a6a6",
        stroke: "#b22222",
    };
}

/// How a path or polyline is stroked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStyle<'a> {
    /// Stroke colour.
    pub colour: &'a str,
    /// Stroke width, pixels.
    pub width_px: f64,
    /// SVG `stroke-dasharray` (e.g. `"6 3"`), or `None` for no attribute (solid).
    pub dash: Option<&'a str>,
}

impl<'a> LineStyle<'a> {
    /// A solid line.
    pub fn solid(colour: &'a str, width_px: f64) -> Self {
        Self {
            colour,
            width_px,
            dash: None,
        }
    }

    /// A dashed line with SVG dash pattern `dash` (pixels, e.g. `"6 3"`).
    pub fn dashed(colour: &'a str, width_px: f64, dash: &'a str) -> Self {
        Self {
            colour,
            width_px,
            dash: Some(dash),
        }
    }
}

/// An SVG picture of (part of) the world, built element by element; later elements are
/// drawn over earlier ones.
#[derive(Clone, Debug)]
pub struct Drawing {
    frame: Frame,
    doc: Document,
}

impl Drawing {
    /// An empty picture of `frame`'s rectangle.
    pub fn new(frame: Frame) -> Self {
        Self::with_side_panel(frame, 0.0)
    }

    /// An empty picture of `frame`'s rectangle with a blank panel `panel_width_px` wide on
    /// its right, for [`Drawing::legend_entry`].
    pub fn with_side_panel(frame: Frame, panel_width_px: f64) -> Self {
        let (w, h) = (frame.width_px() + panel_width_px, frame.height_px());
        let (w, h) = (hundredths(w), hundredths(h));
        let doc = Document::new()
            .set("viewBox", (0.0, 0.0, w, h))
            .set("width", w)
            .set("height", h);
        Self { frame, doc }
    }

    /// The frame mapping metres to pixels.
    pub fn frame(&self) -> &Frame {
        &self.frame
    }

    fn add(mut self, node: impl svg::Node) -> Self {
        self.doc = self.doc.add(node);
        self
    }

    /// Fills the world rectangle with `fill`, outlined with `stroke` when given.
    pub fn background(self, fill: &str, stroke: Option<&str>) -> Self {
        let mut rect = Rectangle::new()
            .set("width", hundredths(self.frame.width_px()))
            .set("height", hundredths(self.frame.height_px()))
            .set("fill", fill);
        if let Some(stroke) = stroke {
            rect = rect.set("stroke", stroke);
        }
        self.add(rect)
    }

    /// Draws `threat`'s region without its safety margin, as its true shape: a circle, an
    /// ellipse at its azimuth, or the triangle's or polygon's vertices.
    pub fn threat(self, threat: &Threat, style: &ShapeStyle<'_>) -> Self {
        let f = self.frame;
        match (threat.spec(), threat.vertices()) {
            (ThreatSpec::Circle { center_m, radius_m }, _) => {
                let (cx, cy) = f.px(Point2::from(*center_m));
                self.add(
                    Circle::new()
                        .set("cx", hundredths(cx))
                        .set("cy", hundredths(cy))
                        .set("r", hundredths(f.length_px(*radius_m)))
                        .set("fill", style.fill)
                        .set("stroke", style.stroke),
                )
            }
            (
                ThreatSpec::Ellipse {
                    center_m,
                    semi_minor_m,
                    axis_ratio,
                    azimuth_rad,
                },
                _,
            ) => {
                let (cx, cy) = f.px(Point2::from(*center_m));
                // The picture's y axis points down: a counter-clockwise azimuth is a
                // negative SVG rotation.
                let rotate = format!("rotate({:.3} {cx:.2} {cy:.2})", -azimuth_rad.to_degrees());
                self.add(
                    Ellipse::new()
                        .set("cx", hundredths(cx))
                        .set("cy", hundredths(cy))
                        .set("rx", hundredths(f.length_px(semi_minor_m * axis_ratio)))
                        .set("ry", hundredths(f.length_px(*semi_minor_m)))
                        .set("transform", rotate)
                        .set("fill", style.fill)
                        .set("stroke", style.stroke),
                )
            }
            (ThreatSpec::Triangle { .. } | ThreatSpec::Polygon { .. }, Some(vertices)) => self.add(
                Polygon::new()
                    .set("points", points_attr(&f, vertices.iter().copied()))
                    .set("fill", style.fill)
                    .set("stroke", style.stroke),
            ),
            // sead-geom gives the vertices of every triangle and polygon.
            (ThreatSpec::Triangle { .. } | ThreatSpec::Polygon { .. }, None) => self,
        }
    }

    /// Draws every threat of `threats` (see [`Drawing::threat`]).
    pub fn threats<'t>(
        self,
        threats: impl IntoIterator<Item = &'t Threat>,
        style: &ShapeStyle<'_>,
    ) -> Self {
        threats.into_iter().fold(self, |d, t| d.threat(t, style))
    }

    /// Draws a flown path exactly from its primitives: segments as lines, arcs as SVG arcs
    /// (split into quarter turns at most, so loops of a full turn or more are drawn too).
    pub fn path(self, primitives: &[Primitive], style: &LineStyle<'_>) -> Self {
        let d = path_data(&self.frame, primitives);
        if d.is_empty() {
            return self;
        }
        let path = stroked(Path::new().set("d", d), style);
        self.add(path)
    }

    /// Draws the polyline through `points` (e.g. a planner's waypoints).
    pub fn polyline(self, points: &[Point2], style: &LineStyle<'_>) -> Self {
        let f = self.frame;
        let line = Polyline::new().set("points", points_attr(&f, points.iter().copied()));
        self.add(stroked(line, style))
    }

    /// Marks `p` with a dot of `colour` and writes `label` above its right.
    pub fn point(self, p: Point2, colour: &str, label: &str) -> Self {
        let (x, y) = self.frame.px(p);
        self.add(
            Circle::new()
                .set("cx", hundredths(x))
                .set("cy", hundredths(y))
                .set("r", 5)
                .set("fill", colour),
        )
        .text(x + 8.0, y - 8.0, label, 13.0)
    }

    /// An arrow `length_px` long from `pose`'s position along its heading (radians
    /// counter-clockwise from +x).
    pub fn arrow(self, pose: Pose2, length_px: f64, colour: &str) -> Self {
        let (x0, y0) = self.frame.px(pose.position);
        // Picture y points down: a heading h is the picture direction (cos h, -sin h).
        let (dx, dy) = (pose.heading_rad.cos(), -pose.heading_rad.sin());
        let (x1, y1) = (x0 + dx * length_px, y0 + dy * length_px);
        let head_px = (0.3 * length_px).min(10.0);
        let (nx, ny) = (-dy, dx);
        let base = (x1 - dx * head_px, y1 - dy * head_px);
        let head = format!(
            "{:.2},{:.2} {:.2},{:.2} {:.2},{:.2}",
            x1,
            y1,
            base.0 + nx * head_px * 0.5,
            base.1 + ny * head_px * 0.5,
            base.0 - nx * head_px * 0.5,
            base.1 - ny * head_px * 0.5
        );
        let shaft = format!("M{x0:.2},{y0:.2} L{:.2},{:.2}", base.0, base.1);
        self.add(
            Path::new()
                .set("d", shaft)
                .set("fill", "none")
                .set("stroke", colour)
                .set("stroke-width", 1.5),
        )
        .add(Polygon::new().set("points", head).set("fill", colour))
    }

    /// Writes `text` with its baseline starting at picture position `(x_px, y_px)`.
    pub fn text(self, x_px: f64, y_px: f64, text: &str, font_size_px: f64) -> Self {
        self.add(
            Text::new(text)
                .set("x", hundredths(x_px))
                .set("y", hundredths(y_px))
                .set("font-size", font_size_px)
                .set("font-family", "sans-serif"),
        )
    }

    /// Row `row` (from 0) of the legend in the side panel: a short bar of `colour` and
    /// `label`.
    pub fn legend_entry(self, row: usize, colour: &str, label: &str) -> Self {
        let x = self.frame.width_px();
        let y = 30.0 + 22.0 * row as f64;
        self.add(
            Rectangle::new()
                .set("x", hundredths(x + 12.0))
                .set("y", hundredths(y - 10.0))
                .set("width", 22)
                .set("height", 4)
                .set("fill", colour),
        )
        .text(x + 40.0, y, label, 14.0)
    }

    /// The finished SVG document (write it with `svg::save` or `to_string`).
    pub fn into_document(self) -> Document {
        self.doc
    }
}

/// `v` rounded to 1/100: written as the shortest decimal, at most two places.
fn hundredths(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

/// `element` with no fill and the stroke of `style`.
fn stroked<T: svg::Node>(element: T, style: &LineStyle<'_>) -> T {
    let mut element = element;
    element.assign("fill", "none");
    element.assign("stroke", style.colour);
    element.assign("stroke-width", style.width_px);
    if let Some(dash) = style.dash {
        element.assign("stroke-dasharray", dash);
    }
    element
}

/// SVG `points`: `x,y` pairs in pixels, separated by spaces.
fn points_attr(frame: &Frame, points: impl Iterator<Item = Point2>) -> String {
    points
        .map(|p| {
            let (x, y) = frame.px(p);
            format!("{x:.2},{y:.2}")
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// SVG path data of `primitives`: `M` at the start and wherever a piece does not start
/// where the previous one ended, `L` for segments, `A` for arcs (at most a quarter turn
/// each, so that every arc command is unambiguous).
fn path_data(frame: &Frame, primitives: &[Primitive]) -> String {
    let mut d: Vec<String> = Vec::new();
    let mut at: Option<(f64, f64)> = None;
    for prim in primitives.iter().filter(|p| p.length_m() > 0.0) {
        let start = frame.px(prim.start_point());
        let joined = at.is_some_and(|a| {
            (a.0 - start.0).abs() <= JOIN_TOLERANCE_PX && (a.1 - start.1).abs() <= JOIN_TOLERANCE_PX
        });
        if !joined {
            d.push(format!("M{:.2},{:.2}", start.0, start.1));
        }
        match prim {
            Primitive::Segment(s) => {
                let (x, y) = frame.px(s.end);
                d.push(format!("L{x:.2},{y:.2}"));
            }
            Primitive::Arc(a) => {
                let pieces = (a.sweep_rad.abs() / FRAC_PI_2).ceil().max(1.0);
                let r = frame.length_px(a.radius_m);
                // SVG's sweep flag 1 turns towards increasing picture angles, which run
                // clockwise in the world (the picture's y points down): a world
                // counter-clockwise arc has flag 0.
                let sweep_flag = u8::from(a.sweep_rad < 0.0);
                let n = pieces as u32;
                for k in 1..=n {
                    let angle = a.start_angle_rad + a.sweep_rad * f64::from(k) / pieces;
                    let (x, y) = frame.px(a.point_at_angle(angle));
                    d.push(format!("A{r:.2},{r:.2} 0 0 {sweep_flag} {x:.2},{y:.2}"));
                }
            }
        }
        at = Some(frame.px(prim.end_point()));
    }
    d.join(" ")
}

#[cfg(test)]
mod tests {
    use sead_geom::{Arc, Segment};

    use super::*;

    fn frame() -> Frame {
        Frame::new(Point2::new(0.0, 0.0), Point2::new(1000.0, 500.0), 0.5)
    }

    #[test]
    fn frame_maps_world_y_up_to_picture_y_down() {
        let f = frame();
        assert_eq!((f.width_px(), f.height_px()), (500.0, 250.0));
        assert_eq!(f.px(Point2::new(0.0, 0.0)), (0.0, 250.0));
        assert_eq!(f.px(Point2::new(1000.0, 500.0)), (500.0, 0.0));
        let fit = Frame::fitting(Point2::new(0.0, 0.0), Point2::new(1000.0, 500.0), 800.0);
        assert_eq!(fit.px_per_m(), 0.8);
    }

    #[test]
    fn a_full_loop_is_drawn_as_four_quarter_arcs_ending_where_it_started() {
        let f = frame();
        let start = Pose2::new(200.0, 200.0, 0.0);
        let lp = Arc::from_pose(start, 100.0, true, core::f64::consts::TAU * 100.0);
        let d = path_data(&f, &[Primitive::Arc(lp)]);
        let arcs: Vec<&str> = d.split(" A").skip(1).collect();
        assert_eq!(arcs.len(), 4, "{d}");
        assert!(d.starts_with("M100.00,150.00"), "{d}");
        assert!(d.ends_with("100.00,150.00"), "{d}");
        // Counter-clockwise in the world: sweep flag 0 in the picture.
        assert!(
            arcs.iter().all(|a| a.starts_with("50.00,50.00 0 0 0 ")),
            "{d}"
        );
    }

    #[test]
    fn every_arc_piece_ends_on_the_arc() {
        // Dense check: each A command's end point is the arc's point at that angle.
        let f = frame();
        let a = Arc::from_pose(Pose2::new(300.0, 100.0, 1.0), 150.0, false, 700.0);
        let d = path_data(&f, &[Primitive::Arc(a)]);
        let ends: Vec<(f64, f64)> = d
            .split(" A")
            .skip(1)
            .map(|c| {
                let xy = c.rsplit(' ').next().unwrap();
                let (x, y) = xy.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        assert!(d.contains(" 0 0 1 "), "clockwise in the world: {d}");
        let n = ends.len();
        for (k, (x, y)) in ends.into_iter().enumerate() {
            let s = a.length_m() * (k + 1) as f64 / n as f64;
            let (ex, ey) = f.px(a.point_at(s));
            assert!((x - ex).abs() < 0.006 && (y - ey).abs() < 0.006, "{k}: {d}");
        }
    }

    /// The centre an SVG renderer puts an `A r,r 0 0 sweep x,y` arc from `from` on (SVG 1.1
    /// F.6.5, circular case, short arc).
    fn svg_arc_center(from: (f64, f64), to: (f64, f64), r: f64, sweep: bool) -> (f64, f64) {
        let (mx, my) = ((from.0 + to.0) / 2.0, (from.1 + to.1) / 2.0);
        let (hx, hy) = ((from.0 - to.0) / 2.0, (from.1 - to.1) / 2.0);
        let half2 = hx * hx + hy * hy;
        let k = ((r * r - half2).max(0.0) / half2).sqrt();
        // The sign is + when large-arc (0 here) differs from sweep.
        let sign = if sweep { 1.0 } else { -1.0 };
        (mx + sign * k * hy, my - sign * k * hx)
    }

    #[test]
    fn svg_renders_each_arc_piece_around_the_arcs_centre() {
        let f = frame();
        for (left, heading) in [(true, 0.3), (false, 2.0), (true, -2.5), (false, -0.7)] {
            let a = Arc::from_pose(Pose2::new(400.0, 250.0, heading), 120.0, left, 900.0);
            let d = path_data(&f, &[Primitive::Arc(a)]);
            let nums: Vec<Vec<f64>> = d
                .split(['M', 'A'])
                .filter(|c| !c.trim().is_empty())
                .map(|c| {
                    c.split([' ', ','])
                        .filter(|t| !t.is_empty())
                        .map(|t| t.parse().unwrap())
                        .collect()
                })
                .collect();
            let center = f.px(a.center);
            let mut from = (nums[0][0], nums[0][1]);
            for c in &nums[1..] {
                let (r, sweep, to) = (c[0], c[4] == 1.0, (c[5], c[6]));
                let got = svg_arc_center(from, to, r, sweep);
                assert!(
                    (got.0 - center.0).abs() < 0.05 && (got.1 - center.1).abs() < 0.05,
                    "left {left}: centre {got:?}, want {center:?}: {d}"
                );
                from = to;
            }
        }
    }

    #[test]
    fn a_gap_between_pieces_moves_the_pen_and_a_join_does_not() {
        let f = frame();
        let s1 = Segment::new(Point2::new(0.0, 0.0), Point2::new(100.0, 0.0));
        let s2 = Segment::new(Point2::new(100.0, 0.0), Point2::new(200.0, 0.0));
        let s3 = Segment::new(Point2::new(400.0, 0.0), Point2::new(500.0, 0.0));
        let d = path_data(&f, &[s1.into(), s2.into(), s3.into()]);
        assert_eq!(
            d,
            "M0.00,250.00 L50.00,250.00 L100.00,250.00 M200.00,250.00 L250.00,250.00"
        );
        assert_eq!(path_data(&f, &[]), "");
    }

    #[test]
    fn threats_are_drawn_as_their_shapes() {
        let specs = [
            ThreatSpec::Circle {
                center_m: [500.0, 250.0],
                radius_m: 100.0,
            },
            ThreatSpec::Ellipse {
                center_m: [200.0, 100.0],
                semi_minor_m: 40.0,
                axis_ratio: 2.0,
                azimuth_rad: core::f64::consts::FRAC_PI_6,
            },
            ThreatSpec::Polygon {
                vertices_m: vec![[0.0, 0.0], [100.0, 0.0], [0.0, 100.0]],
            },
        ];
        let threats: Vec<Threat> = specs
            .iter()
            .map(|s| Threat::from_spec(s).unwrap().with_margin(50.0).unwrap())
            .collect();
        let svg = Drawing::new(frame())
            .threats(&threats, &ShapeStyle::THREAT)
            .into_document()
            .to_string();
        // Without the margin: radius 100 m is 50 px.
        assert!(
            svg.contains(r##"<circle cx="250" cy="125" fill="#f4a6a6" r="50""##),
            "{svg}"
        );
        assert!(svg.contains(r#"rx="40" ry="20""#), "{svg}");
        assert!(svg.contains("rotate(-30.000 100.00 200.00)"), "{svg}");
        assert!(
            svg.contains(r#"points="0.00,250.00 50.00,250.00 0.00,200.00""#),
            "{svg}"
        );
    }

    #[test]
    fn numbers_are_written_to_hundredths() {
        assert_eq!(hundredths(300.000_000_000_000_1).to_string(), "300");
        assert_eq!(hundredths(352.746_749_560_666).to_string(), "352.75");
        assert_eq!(hundredths(64.8).to_string(), "64.8");
        let svg = Drawing::new(frame())
            .point(Point2::new(1.0 / 3.0, 0.0), "black", "p")
            .into_document()
            .to_string();
        assert!(svg.contains(r#"cx="0.17" cy="250""#), "{svg}");
        assert!(svg.contains(r#"x="8.17" y="242""#), "{svg}");
    }

    #[test]
    fn side_panel_widens_the_picture_for_the_legend() {
        let svg = Drawing::with_side_panel(frame(), 100.0)
            .legend_entry(1, "#d62728", "RRT")
            .into_document()
            .to_string();
        assert!(svg.contains(r#"viewBox="0 0 600 250""#), "{svg}");
        assert!(svg.contains(r#"x="512" y="42""#), "{svg}");
        assert!(svg.contains(r#"x="540" y="52""#), "{svg}");
    }

    #[test]
    fn arrows_point_along_the_heading() {
        let svg = Drawing::new(frame())
            .arrow(
                Pose2::new(0.0, 0.0, core::f64::consts::FRAC_PI_2),
                20.0,
                "black",
            )
            .into_document()
            .to_string();
        // Heading +y in the world is up in the picture: the tip is 20 px above the start.
        assert!(svg.contains(r#"points="0.00,230.00 "#), "{svg}");
        assert!(svg.contains(r#"d="M0.00,250.00 L0.00,236.00""#), "{svg}");
    }
}
