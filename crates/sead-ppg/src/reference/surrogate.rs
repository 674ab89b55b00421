//! The obstacles the search runs on: every threat as a circle or a convex polygon with a
//! margin (ellipses replaced by circumscribed or inscribed polygons), and the discs the
//! shortest path can bend around.

use core::f64::consts::{PI, TAU};

use sead_geom::{Point2, Threat, ThreatKind, ThreatSpec, Vec2};

use super::ReferenceError;

/// Which side of the true obstacles a surrogate lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Side {
    /// Every surrogate region, grown by the slack, contains the true region: a path free
    /// of the surrogates is free of the field (upper bound on the optimum's length).
    Outer,
    /// Every surrogate region, grown by the slack, lies inside the true region: the
    /// surrogate problem's optimum is at most the true one (lower bound).
    Inner,
}

/// A disc the path may wrap around: a circle threat (full circle) or a rounded corner of a
/// polygon (only its normal cone, the arc that lies on the region's boundary).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Disc {
    pub center: Point2,
    /// Node radius: the obstacle's radius plus the slack (0 for start and goal).
    pub radius_m: f64,
    /// Obstacle this disc belongs to (`usize::MAX` for start and goal).
    pub obstacle: usize,
    /// Normal cone: polar angle of its first edge normal and its width, radians; a full
    /// circle has width `TAU`.
    pub cone_start_rad: f64,
    pub cone_width_rad: f64,
    /// Unit normals at the cone's two ends (unused for a full circle).
    pub cone_first: Vec2,
    pub cone_last: Vec2,
}

impl Disc {
    /// The whole circle.
    pub fn is_full(&self) -> bool {
        self.cone_width_rad >= TAU
    }

    /// Polar angle of `normal` measured from the cone's start: in `[0, TAU)` for a full
    /// circle, in `(-PI, PI]` otherwise (the cone is `[0, width]`).
    pub fn relative_angle(&self, normal_angle_rad: f64) -> f64 {
        let rel = normal_angle_rad - self.cone_start_rad;
        if self.is_full() {
            sead_geom::angle::wrap_to_2pi(rel)
        } else {
            sead_geom::angle::wrap_to_pi(rel)
        }
    }

    /// The unit outward normal `u` lies in the closed normal cone (width below pi), with a
    /// tolerance of `1e-12` so that a line along an edge is kept at both its corners; no
    /// trigonometry.
    #[inline]
    pub fn normal_in_cone(&self, u: Vec2) -> bool {
        self.is_full() || (self.cone_first.cross(u) >= -1e-12 && u.cross(self.cone_last) >= -1e-12)
    }
}

/// An obstacle of the search: its checked threat and the range of its discs.
#[derive(Clone, Debug)]
pub(crate) struct Obstacle {
    pub discs: core::ops::Range<usize>,
    /// A polygon (consecutive discs are joined by an edge, cyclically).
    pub polygon: bool,
}

/// The surrogate threats, the discs and the obstacles they form.
#[derive(Clone, Debug)]
pub(crate) struct Surrogate {
    pub threats: Vec<Threat>,
    /// How far outside the regions the nodes lie, metres.
    pub slack_m: f64,
    pub discs: Vec<Disc>,
    pub obstacles: Vec<Obstacle>,
}

/// The vertices of the N-gon inscribed in (`scale = 1`) or circumscribed about
/// (`scale = 1 / cos(PI / N)`, vertices at the half angles) an ellipse, counter-clockwise.
fn ellipse_polygon(spec: &ThreatSpec, sides: usize, side: Side) -> Vec<[f64; 2]> {
    let ThreatSpec::Ellipse {
        center_m,
        semi_minor_m,
        axis_ratio,
        azimuth_rad,
    } = spec
    else {
        return Vec::new();
    };
    let (b, a) = (*semi_minor_m, semi_minor_m * axis_ratio);
    let step = TAU / sides as f64;
    let (offset, scale) = match side {
        Side::Inner => (0.0, 1.0),
        // The tangents at t_k and t_k+1 meet at the half angle, 1 / cos(step / 2) out
        // (the affine image of a regular polygon about the unit circle); the relative
        // 1e-12 covers the rounding of the vertices.
        Side::Outer => (0.5 * step, (1.0 + 1e-12) / (0.5 * step).cos()),
    };
    let frame = Vec2::from_angle(*azimuth_rad);
    let c = Point2::new(center_m[0], center_m[1]);
    (0..sides)
        .map(|k| {
            let t = offset + step * k as f64;
            let local = Vec2::new(a * t.cos() * scale, b * t.sin() * scale);
            let p = c + frame * local.x + frame.perp() * local.y;
            [p.x, p.y]
        })
        .collect()
}

/// `vertices` (convex, counter-clockwise) shrunk so that growing the result by `delta_m`
/// stays inside the original: scaled about the vertex mean by `1 - delta / apothem`, the
/// smallest distance from the mean to an edge line. `None` when nothing is left.
fn shrink_polygon(vertices: &[[f64; 2]], delta_m: f64) -> Option<Vec<[f64; 2]>> {
    let n = vertices.len() as f64;
    let (sx, sy) = vertices
        .iter()
        .fold((0.0, 0.0), |(x, y), v| (x + v[0], y + v[1]));
    let c = Point2::new(sx / n, sy / n);
    let mut apothem = f64::INFINITY;
    for (i, v) in vertices.iter().enumerate() {
        let a = Point2::new(v[0], v[1]);
        let w = vertices[(i + 1) % vertices.len()];
        let e = Point2::new(w[0], w[1]) - a;
        let len = e.length();
        if len > 0.0 {
            apothem = apothem.min(e.cross(c - a).abs() / len);
        }
    }
    // A little more than delta, for the rounding of the scaled vertices.
    let s = 1.0 - delta_m * (1.0 + 1e-9) / apothem;
    (s > 1e-3).then(|| {
        vertices
            .iter()
            .map(|v| [c.x + s * (v[0] - c.x), c.y + s * (v[1] - c.y)])
            .collect()
    })
}

fn polygon_threat(vertices: Vec<[f64; 2]>, margin_m: f64) -> Result<Threat, ReferenceError> {
    Ok(Threat::from_spec_with_margin(
        &ThreatSpec::Polygon {
            vertices_m: vertices,
        },
        margin_m,
    )?)
}

/// A polygon threat of the inner surrogate: `vertices` with `margin_m`, shrunk by `slack_m`
/// (from the margin first).
fn inner_polygon(
    vertices: Vec<[f64; 2]>,
    margin_m: f64,
    slack_m: f64,
) -> Result<Option<Threat>, ReferenceError> {
    if margin_m >= slack_m {
        return polygon_threat(vertices, margin_m - slack_m).map(Some);
    }
    match shrink_polygon(&vertices, slack_m - margin_m) {
        Some(v) => polygon_threat(v, 0.0).map(Some),
        None => Ok(None),
    }
}

/// The surrogate of one threat on `side`, or `None` when an inner surrogate is empty.
fn surrogate_threat(
    threat: &Threat,
    side: Side,
    ellipse_sides: usize,
    slack_m: f64,
) -> Result<Option<Threat>, ReferenceError> {
    let m = threat.margin_m();
    let spec = threat.spec();
    let vertices = || -> Vec<[f64; 2]> {
        threat
            .vertices()
            .map(|v| v.iter().map(|p| [p.x, p.y]).collect())
            .unwrap_or_default()
    };
    match (threat.kind(), side) {
        (ThreatKind::Circle | ThreatKind::Triangle | ThreatKind::Polygon, Side::Outer) => {
            Ok(Some(threat.clone()))
        }
        (ThreatKind::Ellipse, Side::Outer) => {
            polygon_threat(ellipse_polygon(spec, ellipse_sides, side), m).map(Some)
        }
        (ThreatKind::Circle, Side::Inner) => {
            let ThreatSpec::Circle { center_m, radius_m } = spec else {
                return Ok(None);
            };
            let r = radius_m + m - slack_m * (1.0 + 1e-9);
            if r <= 0.0 {
                return Ok(None);
            }
            Ok(Some(Threat::from_spec(&ThreatSpec::Circle {
                center_m: *center_m,
                radius_m: r,
            })?))
        }
        (ThreatKind::Triangle | ThreatKind::Polygon, Side::Inner) => {
            inner_polygon(vertices(), m, slack_m)
        }
        (ThreatKind::Ellipse, Side::Inner) => {
            inner_polygon(ellipse_polygon(spec, ellipse_sides, side), m, slack_m)
        }
    }
}

/// The discs of one surrogate threat (node radius = region radius + `slack_m`).
fn push_discs(threat: &Threat, obstacle: usize, slack_m: f64, discs: &mut Vec<Disc>) -> bool {
    let m = threat.margin_m();
    match (threat.spec(), threat.vertices()) {
        (ThreatSpec::Circle { center_m, radius_m }, _) => {
            discs.push(Disc {
                center: Point2::new(center_m[0], center_m[1]),
                radius_m: radius_m + m + slack_m,
                obstacle,
                cone_start_rad: 0.0,
                cone_width_rad: TAU,
                cone_first: Vec2::new(1.0, 0.0),
                cone_last: Vec2::new(1.0, 0.0),
            });
            false
        }
        (_, Some(v)) => {
            let n = v.len();
            for j in 0..n {
                let prev = v[j] - v[(j + n - 1) % n];
                let next = v[(j + 1) % n] - v[j];
                // Outward normals of a counter-clockwise polygon's edges: (e.y, -e.x).
                let first = Vec2::new(prev.y, -prev.x)
                    .normalized()
                    .unwrap_or(Vec2::ZERO);
                let last = Vec2::new(next.y, -next.x)
                    .normalized()
                    .unwrap_or(Vec2::ZERO);
                let (start, end) = (first.angle(), last.angle());
                let width = sead_geom::angle::wrap_to_2pi(end - start).min(PI);
                discs.push(Disc {
                    center: v[j],
                    radius_m: m + slack_m,
                    obstacle,
                    cone_start_rad: start,
                    cone_width_rad: width,
                    cone_first: first,
                    cone_last: last,
                });
            }
            true
        }
        _ => false,
    }
}

impl Surrogate {
    /// The surrogate of `threats` on `side`, nodes `slack_m` outside the regions.
    pub fn build(
        threats: &[Threat],
        side: Side,
        ellipse_sides: usize,
        slack_m: f64,
    ) -> Result<Self, ReferenceError> {
        let mut out = Self {
            threats: Vec::with_capacity(threats.len()),
            slack_m,
            discs: Vec::new(),
            obstacles: Vec::new(),
        };
        for t in threats {
            let Some(s) = surrogate_threat(t, side, ellipse_sides, slack_m)? else {
                continue;
            };
            let first = out.discs.len();
            let polygon = push_discs(&s, out.obstacles.len(), slack_m, &mut out.discs);
            out.obstacles.push(Obstacle {
                discs: first..out.discs.len(),
                polygon,
            });
            out.threats.push(s);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ellipse_polygons_bracket_the_ellipse() {
        let spec = ThreatSpec::Ellipse {
            center_m: [100.0, -50.0],
            semi_minor_m: 300.0,
            axis_ratio: 2.5,
            azimuth_rad: 0.7,
        };
        let ellipse = Threat::from_spec(&spec).unwrap();
        for sides in [4, 7, 16, 64] {
            let outer = polygon_threat(ellipse_polygon(&spec, sides, Side::Outer), 0.0).unwrap();
            let inner = polygon_threat(ellipse_polygon(&spec, sides, Side::Inner), 0.0).unwrap();
            for i in 0..400 {
                for j in 0..400 {
                    let p = Point2::new(-800.0 + 4.5 * i as f64, -800.0 + 4.0 * j as f64);
                    if ellipse.contains(p) {
                        assert!(outer.contains(p), "{sides} {p:?}");
                    }
                    if inner.contains(p) {
                        assert!(ellipse.contains(p), "{sides} {p:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn shrunk_polygon_grown_back_stays_inside() {
        let v = vec![[0.0, 0.0], [100.0, 0.0], [120.0, 50.0], [10.0, 80.0]];
        let shrunk = shrink_polygon(&v, 5.0).unwrap();
        let outer = polygon_threat(v, 0.0).unwrap();
        let grown = polygon_threat(shrunk, 5.0).unwrap();
        for i in 0..300 {
            for j in 0..300 {
                let p = Point2::new(-20.0 + 0.55 * i as f64, -20.0 + 0.45 * j as f64);
                if grown.contains(p) {
                    assert!(outer.contains(p), "{p:?}");
                }
            }
        }
    }
}
