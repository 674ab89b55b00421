//! A reusable contract test suite for threat queries (OMPL `StateSpaceTest` style).
//!
//! Every check takes a [`Threat`] (any shape, any margin) and a [`Primitive`] and returns
//! `Err(ContractViolation)` naming the broken rule, so that any crate can run the same
//! contract on its own data (for example on the threats and paths of a scenario):
//!
//! - [`check_point`]: `contains(p) == (clearance_m(p) < 0)`;
//! - [`check_consistency`]: the three answers agree exactly (`exposure_m > 0` exactly when
//!   `intersects`, for a primitive of positive length; `primitive_clearance_m < 0` exactly
//!   when `intersects`), and are invariant under reversing the primitive (bit for bit for
//!   segments; for arcs, whose reversal rounds the start angle, within the tolerance);
//!   an invalid primitive gives NaN clearance and exposure and `intersects` false;
//! - [`check_primitive`]: [`check_consistency`], exposure is `>= 0` and `<= length`,
//!   exposure is additive when the primitive is split, and exposure, intersection and
//!   clearance agree with a dense sampling of the primitive (within what the sampling step
//!   can resolve; a sample within `tolerance_m` of the boundary decides nothing);
//! - [`check_rigid_motion`]: the answers do not change when the threat and the primitive
//!   are moved and rotated together.
//!
//! The generators build the primitives that stress the boundary policy of the crate from a
//! threat's own numbers: [`edge_segment`] and [`vertex_segment`] (on and along the edges
//! and through the vertices of triangles and polygons), [`edge_tangent_arc`] (arcs tangent
//! to an edge from inside or outside) and [`ellipse_tangent_segment`] (segments nearly
//! tangent to an ellipse). Feed them random parameters (for example from proptest) and
//! check the results with [`check_consistency`] or [`check_primitive`].
//!
//! ```
//! use sead_geom::testing::{check_primitive, check_rigid_motion, ContractConfig};
//! use sead_geom::{Arc, Point2, Primitive, Threat, ThreatSpec, Vec2};
//! let spec = ThreatSpec::Triangle { center_m: [0.0, 0.0], side_m: 10.0, azimuth_rad: 0.3 };
//! let threat = Threat::from_spec_with_margin(&spec, 0.5)?;
//! let arc: Primitive = Arc::new(Point2::new(3.0, 1.0), 4.0, 0.0, 4.0).into();
//! let cfg = ContractConfig::default();
//! check_primitive(&threat, &arc, &cfg).unwrap();
//! check_rigid_motion(&spec, 0.5, &arc, Vec2::new(100.0, -50.0), 1.0, &cfg).unwrap();
//! # Ok::<(), sead_geom::GeomError>(())
//! ```

use core::fmt;

use crate::{Arc, GeomError, Point2, Primitive, Segment, Threat, ThreatSpec, Vec2};

/// Settings of the contract checks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContractConfig {
    /// Number of sampling cells along a primitive (the dense estimate uses `samples + 1`
    /// points).
    pub samples: usize,
    /// Absolute tolerance for exact quantities (exposure sums, clearances), metres.
    pub tolerance_m: f64,
    /// Where primitives are split for the additivity check, as fractions of the length.
    pub split_fractions: [f64; 3],
}

impl Default for ContractConfig {
    fn default() -> Self {
        Self {
            samples: 2000,
            tolerance_m: 1e-6,
            split_fractions: [0.137, 0.5, 0.861],
        }
    }
}

/// A broken rule of the contract.
#[derive(Clone, Debug, PartialEq)]
pub struct ContractViolation {
    /// Which rule (a short stable name such as `"exposure_additive"`).
    pub rule: &'static str,
    /// What was observed.
    pub detail: String,
}

impl fmt::Display for ContractViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "contract rule `{}` broken: {}", self.rule, self.detail)
    }
}

impl std::error::Error for ContractViolation {}

fn fail(rule: &'static str, detail: String) -> Result<(), ContractViolation> {
    Err(ContractViolation { rule, detail })
}

/// `contains(p)` agrees exactly with the sign of `clearance_m(p)`, and the clearance is
/// finite.
///
/// # Errors
/// The rule broken (`contains_vs_clearance`).
pub fn check_point(threat: &Threat, p: Point2) -> Result<(), ContractViolation> {
    let c = threat.clearance_m(p);
    let inside = threat.contains(p);
    if !c.is_finite() || inside != (c < 0.0) {
        return fail(
            "contains_vs_clearance",
            format!("at {p:?}: contains = {inside}, clearance = {c} m"),
        );
    }
    Ok(())
}

/// The full contract for one threat and one primitive (see the module docs).
///
/// # Errors
/// The first rule broken.
pub fn check_primitive(
    threat: &Threat,
    prim: &Primitive,
    cfg: &ContractConfig,
) -> Result<(), ContractViolation> {
    check_consistency(threat, prim, cfg)?;
    if !prim.is_valid() {
        return Ok(());
    }
    let len = prim.length_m();
    let tol = cfg.tolerance_m;
    let exposure = threat.exposure_m(prim);
    let intersects = threat.intersects(prim);
    let clearance = threat.primitive_clearance_m(prim);

    if !(exposure >= 0.0 && exposure <= len + tol) {
        return fail(
            "exposure_in_range",
            format!("exposure {exposure} m, length {len} m"),
        );
    }

    // Additivity under splitting.
    for frac in cfg.split_fractions {
        let (a, b) = prim.split_at(frac * len);
        let sum = threat.exposure_m(&a) + threat.exposure_m(&b);
        // Within `tol` of a tangency the chord is ill-conditioned (its length grows as the
        // square root of the depth): allow what the sampling step resolves.
        let allowed = if clearance.abs() <= tol {
            len / cfg.samples.max(1) as f64
        } else {
            tol.max(1e-12 * len)
        };
        if (sum - exposure).abs() > allowed {
            return fail(
                "exposure_additive",
                format!("split at {frac}: {sum} m != {exposure} m"),
            );
        }
        let ia = threat.intersects(&a) || threat.intersects(&b);
        let ca = threat
            .primitive_clearance_m(&a)
            .min(threat.primitive_clearance_m(&b));
        if (ca - clearance).abs() > tol {
            return fail(
                "clearance_min_under_split",
                format!("split at {frac}: min of halves {ca} m != {clearance} m"),
            );
        }
        // Near the boundary the halves may decide differently; away from it they agree.
        if ia != intersects && clearance.abs() > tol {
            return fail(
                "intersects_under_split",
                format!("split at {frac}: halves {ia}, whole {intersects}"),
            );
        }
    }

    // Dense sampling on cell boundaries s_i = i L / N, i = 0..=N.
    let n = cfg.samples.max(1);
    let step = len / n as f64;
    let mut inside_cells = 0usize;
    let mut crossings = 0usize;
    let mut min_sample = f64::INFINITY;
    let mut any_inside = false;
    let mut prev_inside = None;
    for i in 0..=n {
        let s = step * i as f64;
        let p = prim.point_at(s);
        check_point(threat, p)?;
        let c = threat.clearance_m(p);
        min_sample = min_sample.min(c);
        let inside = c < 0.0;
        // A sample rounded onto the wrong side of the boundary decides nothing.
        any_inside |= c < -tol;
        if prev_inside.is_some_and(|q| q != inside) {
            crossings += 1;
        }
        prev_inside = Some(inside);
        // Cell midpoints for the exposure estimate.
        if i < n && threat.contains(prim.point_at(s + 0.5 * step)) {
            inside_cells += 1;
        }
    }
    let estimate = inside_cells as f64 * step;
    let allowed = (crossings as f64 + 4.0) * step + tol;
    if (estimate - exposure).abs() > allowed {
        return fail(
            "exposure_vs_sampling",
            format!("exact {exposure} m, sampled {estimate} m (allowed error {allowed} m)"),
        );
    }
    if any_inside && !intersects {
        return fail(
            "intersects_vs_sampling",
            "a sampled point is inside but intersects = false".to_string(),
        );
    }
    if min_sample < clearance - tol {
        return fail(
            "clearance_is_minimum",
            format!("sampled clearance {min_sample} m below primitive clearance {clearance} m"),
        );
    }
    if min_sample > clearance + 0.5 * step + tol {
        return fail(
            "clearance_vs_sampling",
            format!("sampled minimum {min_sample} m, primitive clearance {clearance} m"),
        );
    }
    Ok(())
}

/// The three answers agree and do not change when `prim` is reversed (see the module
/// docs).
///
/// # Errors
/// The rule broken: `invalid_primitive_propagates_nan`, `exposure_vs_intersects`,
/// `clearance_vs_intersects`, `reversal_exposure`, `reversal_intersects`,
/// `reversal_clearance`.
pub fn check_consistency(
    threat: &Threat,
    prim: &Primitive,
    cfg: &ContractConfig,
) -> Result<(), ContractViolation> {
    let answers = |p: &Primitive| {
        (
            threat.exposure_m(p),
            threat.intersects(p),
            threat.primitive_clearance_m(p),
        )
    };
    let (exposure, intersects, clearance) = answers(prim);
    if !prim.is_valid() {
        if intersects || !exposure.is_nan() || !clearance.is_nan() {
            return fail(
                "invalid_primitive_propagates_nan",
                format!("{prim:?}: {exposure} m, {intersects}, {clearance} m"),
            );
        }
        return Ok(());
    }
    let len = prim.length_m();
    if len > 0.0 && (exposure > 0.0) != intersects {
        return fail(
            "exposure_vs_intersects",
            format!("exposure {exposure} m, intersects = {intersects}"),
        );
    }
    if !clearance.is_finite() || (clearance < 0.0) != intersects {
        return fail(
            "clearance_vs_intersects",
            format!("intersects = {intersects}, clearance = {clearance} m"),
        );
    }
    let (rev_exposure, rev_intersects, rev_clearance) = answers(&prim.reversed());
    let exact = matches!(prim, Primitive::Segment(_));
    let tol = if exact { 0.0 } else { cfg.tolerance_m };
    if (rev_exposure - exposure).abs() > tol {
        return fail(
            "reversal_exposure",
            format!("{exposure} m, reversed {rev_exposure} m"),
        );
    }
    if rev_intersects != intersects && (exact || clearance.abs() > tol) {
        return fail(
            "reversal_intersects",
            format!("{intersects}, reversed {rev_intersects} (clearance {clearance} m)"),
        );
    }
    if (rev_clearance - clearance).abs() > tol {
        return fail(
            "reversal_clearance",
            format!("{clearance} m, reversed {rev_clearance} m"),
        );
    }
    Ok(())
}

/// The answers for (`spec` + `margin_m`, `prim`) equal those for both moved by
/// `translation` after a rotation by `rotation_rad` about the origin (within
/// `cfg.tolerance_m`; `intersects` must agree unless the clearance is within tolerance).
///
/// # Errors
/// A spec the constructor rejects is reported as rule `valid_spec`; otherwise the first
/// answer that changes.
pub fn check_rigid_motion(
    spec: &ThreatSpec,
    margin_m: f64,
    prim: &Primitive,
    translation: Vec2,
    rotation_rad: f64,
    cfg: &ContractConfig,
) -> Result<(), ContractViolation> {
    let build = |s: &ThreatSpec| -> Result<Threat, ContractViolation> {
        Threat::from_spec_with_margin(s, margin_m).map_err(|e: GeomError| ContractViolation {
            rule: "valid_spec",
            detail: e.to_string(),
        })
    };
    let a = build(spec)?;
    let b = build(&transform_spec(spec, translation, rotation_rad))?;
    let moved = transform_primitive(prim, translation, rotation_rad);
    let scale = 1.0 + translation.length() + prim.start_point().to_vec().length();
    let tol = cfg.tolerance_m * scale;
    let (ea, eb) = (a.exposure_m(prim), b.exposure_m(&moved));
    if (ea - eb).abs() > tol {
        return fail(
            "exposure_invariant",
            format!("{ea} m vs {eb} m after motion"),
        );
    }
    let (ca, cb) = (
        a.primitive_clearance_m(prim),
        b.primitive_clearance_m(&moved),
    );
    if (ca - cb).abs() > tol {
        return fail(
            "clearance_invariant",
            format!("{ca} m vs {cb} m after motion"),
        );
    }
    if ca.abs() > tol && a.intersects(prim) != b.intersects(&moved) {
        return fail("intersects_invariant", format!("clearance {ca} m"));
    }
    let p = prim.point_at(0.3 * prim.length_m());
    let q = transform_point(p, translation, rotation_rad);
    let (pa, pb) = (a.clearance_m(p), b.clearance_m(q));
    if (pa - pb).abs() > tol {
        return fail("point_clearance_invariant", format!("{pa} m vs {pb} m"));
    }
    Ok(())
}

/// `p` rotated by `rotation_rad` about the origin, then moved by `translation`.
pub fn transform_point(p: Point2, translation: Vec2, rotation_rad: f64) -> Point2 {
    Point2::ORIGIN + p.to_vec().rotate(rotation_rad) + translation
}

/// `prim` rotated by `rotation_rad` about the origin, then moved by `translation`.
pub fn transform_primitive(prim: &Primitive, translation: Vec2, rotation_rad: f64) -> Primitive {
    match prim {
        Primitive::Segment(s) => Primitive::Segment(Segment::new(
            transform_point(s.start, translation, rotation_rad),
            transform_point(s.end, translation, rotation_rad),
        )),
        Primitive::Arc(a) => Primitive::Arc(Arc::new(
            transform_point(a.center, translation, rotation_rad),
            a.radius_m,
            a.start_angle_rad + rotation_rad,
            a.sweep_rad,
        )),
    }
}

/// `spec` rotated by `rotation_rad` about the origin, then moved by `translation`.
pub fn transform_spec(spec: &ThreatSpec, translation: Vec2, rotation_rad: f64) -> ThreatSpec {
    let tp = |c: [f64; 2]| transform_point(c.into(), translation, rotation_rad).to_array();
    match spec {
        ThreatSpec::Circle { center_m, radius_m } => ThreatSpec::Circle {
            center_m: tp(*center_m),
            radius_m: *radius_m,
        },
        ThreatSpec::Triangle {
            center_m,
            side_m,
            azimuth_rad,
        } => ThreatSpec::Triangle {
            center_m: tp(*center_m),
            side_m: *side_m,
            azimuth_rad: azimuth_rad + rotation_rad,
        },
        ThreatSpec::Ellipse {
            center_m,
            semi_minor_m,
            axis_ratio,
            azimuth_rad,
        } => ThreatSpec::Ellipse {
            center_m: tp(*center_m),
            semi_minor_m: *semi_minor_m,
            axis_ratio: *axis_ratio,
            azimuth_rad: azimuth_rad + rotation_rad,
        },
        ThreatSpec::Polygon { vertices_m } => ThreatSpec::Polygon {
            vertices_m: vertices_m.iter().map(|v| tp(*v)).collect(),
        },
    }
}

/// The segment from `a + from (b - a)` to `a + to (b - a)` along edge `edge` (from
/// vertex `edge` to the next) of a triangle or polygon threat, built from its own vertices;
/// `from` and `to` outside `[0, 1]` extend the edge. `None` for circles and ellipses.
///
/// With `from, to` in `{0, 1}` the end points are the vertices themselves. The segment
/// lies on the base shape's boundary, so against the threat without margin it never
/// enters: exposure 0, `intersects` false, clearance 0 (within rounding).
pub fn edge_segment(threat: &Threat, edge: usize, from: f64, to: f64) -> Option<Primitive> {
    let v = threat.vertices()?;
    let a = v[edge % v.len()];
    let b = v[(edge + 1) % v.len()];
    let at = |t: f64| {
        if t == 0.0 {
            a
        } else if t == 1.0 {
            b
        } else {
            a.lerp(b, t)
        }
    };
    Some(Segment::new(at(from), at(to)).into())
}

/// A segment through vertex `vertex` of a triangle or polygon threat, in direction
/// `direction_rad`, from `before_m` metres before the vertex to `after_m` metres after it
/// (either may be zero: the segment then ends at the vertex itself). `None` for circles
/// and ellipses.
pub fn vertex_segment(
    threat: &Threat,
    vertex: usize,
    direction_rad: f64,
    before_m: f64,
    after_m: f64,
) -> Option<Primitive> {
    let v = threat.vertices()?;
    let p = v[vertex % v.len()];
    let u = Vec2::from_angle(direction_rad);
    let end = |d: f64| if d == 0.0 { p } else { p + u * d };
    Some(Segment::new(end(-before_m), end(after_m)).into())
}

/// An arc of radius `radius_m` whose circle touches edge `edge` of a triangle or polygon
/// threat at the point `a + at (b - a)` of the edge, from inside the edge's half-plane
/// (`inside = true`) or from outside, starting at polar angle `start_rad` with sweep
/// `sweep_rad`. `None` for circles and ellipses.
pub fn edge_tangent_arc(
    threat: &Threat,
    edge: usize,
    at: f64,
    radius_m: f64,
    inside: bool,
    start_rad: f64,
    sweep_rad: f64,
) -> Option<Primitive> {
    let v = threat.vertices()?;
    let a = v[edge % v.len()];
    let b = v[(edge + 1) % v.len()];
    // Vertices are counter-clockwise: the outward normal is the edge direction turned
    // clockwise.
    let outward = -(b - a).perp().normalized()?;
    let touch = a.lerp(b, at);
    let side = if inside { -1.0 } else { 1.0 };
    let center = touch + outward * (side * radius_m);
    Some(Arc::new(center, radius_m, start_rad, sweep_rad).into())
}

/// A segment along the tangent of an ellipse spec at the boundary point of parameter
/// `param_rad` (`(a cos t, b sin t)` in the ellipse frame), moved by `offset_m` along the
/// outward normal (negative: into the ellipse, by that depth), from `before_m` metres
/// before the tangent point to `after_m` after it. `None` for other shapes.
pub fn ellipse_tangent_segment(
    spec: &ThreatSpec,
    param_rad: f64,
    offset_m: f64,
    before_m: f64,
    after_m: f64,
) -> Option<Primitive> {
    let ThreatSpec::Ellipse {
        center_m,
        semi_minor_m,
        axis_ratio,
        azimuth_rad,
    } = spec
    else {
        return None;
    };
    let (b, a) = (*semi_minor_m, axis_ratio * semi_minor_m);
    let (s, c) = param_rad.sin_cos();
    let axis = Vec2::from_angle(*azimuth_rad);
    let local = |x: f64, y: f64| axis * x + axis.perp() * y;
    let point = Point2::from(*center_m) + local(a * c, b * s);
    let tangent = local(-a * s, b * c).normalized()?;
    let normal = local(b * c, a * s).normalized()?;
    let base = point + normal * offset_m;
    Some(Segment::new(base - tangent * before_m, base + tangent * after_m).into())
}
