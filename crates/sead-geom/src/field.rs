//! Many threats with a broad phase.
//!
//! SKELETON: the public API below is the contract other crates code against. Bodies
//! marked `todo!()` are being implemented (issue 3).

use crate::{Aabb, GeomError, Point2, Primitive, Threat, ThreatSpec};

/// One threat's answer to a primitive query.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThreatHit {
    /// Index of the threat in the field.
    pub threat_index: usize,
    /// Length of the primitive inside this threat, metres.
    pub exposure_m: f64,
    /// Minimum signed clearance of the primitive to this threat, metres (negative: depth).
    pub clearance_m: f64,
}

/// A set of threats with a broad phase, answering the same queries for the whole field.
#[derive(Clone, Debug)]
pub struct ThreatField {
    _private: (),
}

impl ThreatField {
    /// A field over `threats` (each keeps its own margin).
    pub fn new(threats: Vec<Threat>) -> Self {
        let _ = threats;
        todo!()
    }

    /// Checks every spec and builds a field whose threats are all inflated by `margin_m`.
    ///
    /// # Errors
    /// The first spec that fails [`Threat::from_spec`], or a bad margin.
    pub fn from_specs(specs: &[ThreatSpec], margin_m: f64) -> Result<Self, GeomError> {
        let _ = (specs, margin_m);
        todo!()
    }

    /// The same field with every threat's margin set to `margin_m`.
    ///
    /// # Errors
    /// A negative or non-finite margin.
    pub fn with_margin(&self, margin_m: f64) -> Result<Self, GeomError> {
        let _ = margin_m;
        todo!()
    }

    /// The threats, in the order given.
    pub fn threats(&self) -> &[Threat] {
        todo!()
    }

    /// Number of threats.
    pub fn len(&self) -> usize {
        todo!()
    }

    /// No threats.
    pub fn is_empty(&self) -> bool {
        todo!()
    }

    /// Bounding box of all inflated threats, `None` when empty.
    pub fn aabb(&self) -> Option<Aabb> {
        todo!()
    }

    /// `p` lies inside some threat.
    pub fn contains(&self, p: Point2) -> bool {
        let _ = p;
        todo!()
    }

    /// Number of threats containing `p` (the inner sum of the paper's Eq. 16).
    pub fn count_containing(&self, p: Point2) -> usize {
        let _ = p;
        todo!()
    }

    /// Minimum signed clearance of `p` over all threats (`f64::INFINITY` when empty).
    pub fn clearance_m(&self, p: Point2) -> f64 {
        let _ = p;
        todo!()
    }

    /// `prim` enters some threat.
    pub fn intersects(&self, prim: &Primitive) -> bool {
        let _ = prim;
        todo!()
    }

    /// Number of threats `prim` enters (the inner sum of the paper's Eq. 17).
    pub fn count_intersecting(&self, prim: &Primitive) -> usize {
        let _ = prim;
        todo!()
    }

    /// Sum over threats of the length of `prim` inside each, metres (overlapping threats
    /// count once each).
    pub fn exposure_m(&self, prim: &Primitive) -> f64 {
        let _ = prim;
        todo!()
    }

    /// Minimum signed clearance of `prim` over all threats, metres.
    pub fn primitive_clearance_m(&self, prim: &Primitive) -> f64 {
        let _ = prim;
        todo!()
    }

    /// Per-threat detail for every threat `prim` enters, in threat order.
    pub fn hits(&self, prim: &Primitive) -> Vec<ThreatHit> {
        let _ = prim;
        todo!()
    }
}
