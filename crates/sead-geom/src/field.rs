//! Many threats with a broad phase.
//!
//! Each threat's inflated bounding box is kept in a flat array; fields larger than
//! [`BVH_MIN_THREATS`] also get a bounding-volume hierarchy (parry2d-f64's `Bvh`, private
//! to this crate). A query tests the primitive's (or point's) box against the boxes first
//! and runs the exact test only on the candidates. Queries other than [`ThreatField::hits`]
//! allocate nothing.

use core::ops::ControlFlow;

use parry2d_f64::bounding_volume::Aabb as ParryAabb;
use parry2d_f64::math::Vector as ParryVector;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};

use crate::{Aabb, GeomError, Point2, Primitive, Threat, ThreatSpec};

/// Fields with more threats than this use a BVH; smaller ones scan the box array.
pub const BVH_MIN_THREATS: usize = 32;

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
///
/// ```
/// use sead_geom::{Point2, Primitive, Segment, ThreatField, ThreatSpec};
/// let specs = [
///     ThreatSpec::Circle { center_m: [0.0, 0.0], radius_m: 100.0 },
///     ThreatSpec::Circle { center_m: [500.0, 0.0], radius_m: 100.0 },
/// ];
/// let field = ThreatField::from_specs(&specs, 10.0)?;
/// let seg: Primitive = Segment::new(Point2::new(-200.0, 0.0), Point2::new(700.0, 0.0)).into();
/// assert_eq!(field.count_intersecting(&seg), 2);
/// assert!((field.exposure_m(&seg) - 440.0).abs() < 1e-9);
/// assert_eq!(field.hits(&seg)[1].threat_index, 1);
/// # Ok::<(), sead_geom::GeomError>(())
/// ```
#[derive(Clone, Debug)]
pub struct ThreatField {
    threats: Vec<Threat>,
    boxes: Vec<Aabb>,
    bounds: Option<Aabb>,
    bvh: Option<Bvh>,
}

fn to_parry(bb: &Aabb) -> ParryAabb {
    ParryAabb::new(
        ParryVector::new(bb.min.x, bb.min.y),
        ParryVector::new(bb.max.x, bb.max.y),
    )
}

/// Euclidean distance between two boxes (0 when they overlap), metres.
#[inline]
fn box_distance(a: &Aabb, b: &Aabb) -> f64 {
    let dx = (a.min.x - b.max.x).max(b.min.x - a.max.x).max(0.0);
    let dy = (a.min.y - b.max.y).max(b.min.y - a.max.y).max(0.0);
    dx.hypot(dy)
}

impl ThreatField {
    /// A field over `threats` (each keeps its own margin).
    pub fn new(threats: Vec<Threat>) -> Self {
        let boxes: Vec<Aabb> = threats.iter().map(Threat::aabb).collect();
        let bounds = boxes.iter().copied().reduce(Aabb::union);
        let bvh = (boxes.len() > BVH_MIN_THREATS).then(|| {
            let leaves: Vec<ParryAabb> = boxes.iter().map(to_parry).collect();
            Bvh::from_leaves(BvhBuildStrategy::Binned, &leaves)
        });
        Self {
            threats,
            boxes,
            bounds,
            bvh,
        }
    }

    /// Checks every spec and builds a field whose threats are all inflated by `margin_m`.
    ///
    /// # Errors
    /// The first spec that fails [`Threat::from_spec`], or a bad margin
    /// ([`GeomError::Negative`], [`GeomError::NotFinite`]).
    pub fn from_specs(specs: &[ThreatSpec], margin_m: f64) -> Result<Self, GeomError> {
        let threats = specs
            .iter()
            .map(|s| Threat::from_spec_with_margin(s, margin_m))
            .collect::<Result<Vec<_>, _>>()?;
        // An empty field still rejects a bad margin.
        if threats.is_empty() {
            Threat::from_spec_with_margin(
                &ThreatSpec::Circle {
                    center_m: [0.0, 0.0],
                    radius_m: 1.0,
                },
                margin_m,
            )?;
        }
        Ok(Self::new(threats))
    }

    /// The same field with every threat's margin set to `margin_m`.
    ///
    /// # Errors
    /// [`GeomError::Negative`] or [`GeomError::NotFinite`].
    pub fn with_margin(&self, margin_m: f64) -> Result<Self, GeomError> {
        let specs: Vec<ThreatSpec> = self.threats.iter().map(|t| t.spec().clone()).collect();
        Self::from_specs(&specs, margin_m)
    }

    /// The threats, in the order given.
    pub fn threats(&self) -> &[Threat] {
        &self.threats
    }

    /// Number of threats.
    pub fn len(&self) -> usize {
        self.threats.len()
    }

    /// No threats.
    pub fn is_empty(&self) -> bool {
        self.threats.is_empty()
    }

    /// Bounding box of all inflated threats, `None` when empty.
    pub fn aabb(&self) -> Option<Aabb> {
        self.bounds
    }

    /// Calls `f` with the index of every threat whose box meets `query` (closed boxes),
    /// stopping early when `f` breaks. Allocation-free.
    #[inline]
    fn for_each_candidate(&self, query: &Aabb, mut f: impl FnMut(usize) -> ControlFlow<()>) {
        match &self.bvh {
            Some(bvh) => {
                let q = to_parry(query);
                for leaf in bvh.intersect_aabb(&q) {
                    if f(leaf as usize).is_break() {
                        return;
                    }
                }
            }
            None => {
                for (i, bb) in self.boxes.iter().enumerate() {
                    if bb.intersects(query) && f(i).is_break() {
                        return;
                    }
                }
            }
        }
    }

    /// `p` lies inside some threat.
    pub fn contains(&self, p: Point2) -> bool {
        let q = Aabb::from_points(p, p);
        let mut found = false;
        self.for_each_candidate(&q, |i| {
            if self.threats[i].contains(p) {
                found = true;
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        found
    }

    /// Number of threats containing `p` (the inner sum of the paper's Eq. 16).
    pub fn count_containing(&self, p: Point2) -> usize {
        let q = Aabb::from_points(p, p);
        let mut n = 0;
        self.for_each_candidate(&q, |i| {
            n += usize::from(self.threats[i].contains(p));
            ControlFlow::Continue(())
        });
        n
    }

    /// Minimum signed clearance of `p` over all threats (`f64::INFINITY` when empty).
    ///
    /// Exact minimum: a threat is evaluated unless the distance from `p` to its box already
    /// exceeds the best clearance found (boxes bound the regions, so that never prunes the
    /// answer).
    pub fn clearance_m(&self, p: Point2) -> f64 {
        self.min_clearance(&Aabb::from_points(p, p), |t| t.clearance_m(p))
    }

    /// The minimum of `clearance(threat)` over all threats, skipping threats whose box is
    /// farther from `query` than the best value so far (a valid lower bound).
    fn min_clearance(&self, query: &Aabb, clearance: impl Fn(&Threat) -> f64) -> f64 {
        let mut best = f64::INFINITY;
        // Overlapping boxes first: they hold every negative answer.
        self.for_each_candidate(query, |i| {
            best = best.min(clearance(&self.threats[i]));
            ControlFlow::Continue(())
        });
        if best < 0.0 {
            return best;
        }
        for (t, bb) in self.threats.iter().zip(&self.boxes) {
            if box_distance(query, bb) < best {
                best = best.min(clearance(t));
            }
        }
        best
    }
    /// `prim` enters some threat.
    pub fn intersects(&self, prim: &Primitive) -> bool {
        let q = prim.aabb();
        let mut found = false;
        self.for_each_candidate(&q, |i| {
            if self.threats[i].intersects(prim) {
                found = true;
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        found
    }

    /// Number of threats `prim` enters (the inner sum of the paper's Eq. 17).
    pub fn count_intersecting(&self, prim: &Primitive) -> usize {
        let q = prim.aabb();
        let mut n = 0;
        self.for_each_candidate(&q, |i| {
            n += usize::from(self.threats[i].intersects(prim));
            ControlFlow::Continue(())
        });
        n
    }

    /// Sum over threats of the length of `prim` inside each, metres (overlapping threats
    /// count once each).
    pub fn exposure_m(&self, prim: &Primitive) -> f64 {
        let q = prim.aabb();
        let mut sum = 0.0;
        self.for_each_candidate(&q, |i| {
            sum += self.threats[i].exposure_m(prim);
            ControlFlow::Continue(())
        });
        sum
    }

    /// Minimum signed clearance of `prim` over all threats, metres (`f64::INFINITY` when
    /// empty).
    ///
    /// Exact minimum, pruned by box distances as in [`ThreatField::clearance_m`].
    pub fn primitive_clearance_m(&self, prim: &Primitive) -> f64 {
        self.min_clearance(&prim.aabb(), |t| t.primitive_clearance_m(prim))
    }

    /// Per-threat detail for every threat `prim` enters, in threat order.
    pub fn hits(&self, prim: &Primitive) -> Vec<ThreatHit> {
        let q = prim.aabb();
        let mut out = Vec::new();
        self.for_each_candidate(&q, |i| {
            let t = &self.threats[i];
            if t.intersects(prim) {
                out.push(ThreatHit {
                    threat_index: i,
                    exposure_m: t.exposure_m(prim),
                    clearance_m: t.primitive_clearance_m(prim),
                });
            }
            ControlFlow::Continue(())
        });
        out.sort_by_key(|h| h.threat_index);
        out
    }
}
