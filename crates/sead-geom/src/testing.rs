//! A reusable contract test suite for threat queries (OMPL `StateSpaceTest` style).
//!
//! Every check takes a [`Threat`] (any shape, any margin) and a [`Primitive`] and returns
//! `Err(ContractViolation)` naming the broken rule, so that any crate can run the same
//! contract on its own data (for example on the threats and paths of a scenario):
//!
//! - [`check_point`]: `contains(p) == (clearance_m(p) < 0)`;
//! - [`check_primitive`]: exposure is `>= 0` and `<= length`; `intersects` agrees with the
//!   sign of `primitive_clearance_m`; positive exposure implies `intersects`; exposure is
//!   additive when the primitive is split; exposure, intersection and clearance agree with
//!   a dense sampling of the primitive (within what the sampling step can resolve);
//! - [`check_rigid_motion`]: the answers do not change when the threat and the primitive
//!   are moved and rotated together.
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
    if !clearance.is_finite() || intersects != (clearance < 0.0) {
        return fail(
            "intersects_vs_clearance",
            format!("intersects = {intersects}, clearance = {clearance} m"),
        );
    }
    if exposure > tol && !intersects {
        return fail(
            "exposure_implies_intersects",
            format!("exposure {exposure} m but intersects = false"),
        );
    }

    // Additivity under splitting.
    for frac in cfg.split_fractions {
        let (a, b) = prim.split_at(frac * len);
        let sum = threat.exposure_m(&a) + threat.exposure_m(&b);
        if (sum - exposure).abs() > tol.max(1e-12 * len) {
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
        any_inside |= inside;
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
