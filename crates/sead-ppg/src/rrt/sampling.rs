//! Sampling, steering and the exact edge check shared by the RRT family.

use rand::Rng;
use sead_geom::{Aabb, Point2, Primitive, Segment, ThreatField};
use sead_swarm::SwarmRng;

use super::tree::Tree;

#[inline]
pub(super) fn segment_free(
    field: &ThreatField,
    a: Point2,
    b: Point2,
    evaluations: &mut u64,
) -> bool {
    *evaluations += 1;
    !field.intersects(&Primitive::Segment(Segment::new(a, b)))
}

#[inline]
pub(super) fn sample(rng: &mut SwarmRng, region: Aabb, target: Point2, bias: f64) -> Point2 {
    let biased = rng.random::<f64>() < bias;
    if biased {
        target
    } else {
        Point2::new(
            region.min.x + rng.random::<f64>() * (region.max.x - region.min.x),
            region.min.y + rng.random::<f64>() * (region.max.y - region.min.y),
        )
    }
}

#[inline]
pub(super) fn steer(from: Point2, to: Point2, step_m: f64) -> Point2 {
    let d = from.distance(to);
    if d <= step_m {
        to
    } else {
        from.lerp(to, step_m / d)
    }
}

/// How far one extension goes.
#[derive(Clone, Copy, Debug)]
pub(super) enum StepRule {
    Fixed(f64),
    /// clamp(gain * clearance(nearest), min, max).
    Adaptive {
        min_m: f64,
        max_m: f64,
        gain: f64,
    },
}

impl StepRule {
    #[inline]
    pub(super) fn step_m(&self, field: &ThreatField, from: Point2) -> f64 {
        match *self {
            StepRule::Fixed(s) => s,
            StepRule::Adaptive { min_m, max_m, gain } => {
                let c = field.clearance_m(from);
                if c.is_finite() {
                    (gain * c).clamp(min_m, max_m)
                } else {
                    max_m
                }
            }
        }
    }

    pub(super) fn max_m(&self) -> f64 {
        match *self {
            StepRule::Fixed(s) => s,
            StepRule::Adaptive { max_m, .. } => max_m,
        }
    }
}

/// Extends `tree` one step towards `q`; the new node, or `None` when blocked or degenerate.
pub(super) fn extend(
    tree: &mut Tree,
    field: &ThreatField,
    q: Point2,
    rule: StepRule,
    evaluations: &mut u64,
) -> Option<u32> {
    let near = tree.nearest(q);
    let from = tree.pts[near as usize];
    let new = steer(from, q, rule.step_m(field, from));
    let d = from.distance(new);
    if d < 1e-9 || !segment_free(field, from, new, evaluations) {
        return None;
    }
    let cost = tree.cost_m[near as usize] + d;
    Some(tree.add(new, near, cost))
}
