//! The problem trait and bounds checks.

use crate::{SwarmError, SwarmRng};

/// A box-bounded minimisation problem: find `x` in the box minimising `cost(x)`.
///
/// The problem knows nothing of the method that solves it. `cost` must be pure (the
/// same `x` gives the same cost) because a population is evaluated in parallel.
///
/// ```
/// use sead_swarm::Problem;
/// struct Parabola([[f64; 2]; 1]);
/// impl Problem for Parabola {
///     fn bounds(&self) -> &[[f64; 2]] { &self.0 }
///     fn cost(&self, x: &[f64]) -> f64 { (x[0] - 1.0).powi(2) }
/// }
/// let p = Parabola([[-2.0, 2.0]]);
/// assert_eq!(p.cost(&[1.0]), 0.0);
/// ```
pub trait Problem: Sync {
    /// `[low, high]` per dimension (inclusive, `low <= high`, finite).
    fn bounds(&self) -> &[[f64; 2]];
    /// The cost of `x` (`x.len() == bounds().len()`, `x` inside the bounds).
    ///
    /// Finite for every `x` in bounds (penalties, not NaN); `+inf` is allowed and never
    /// becomes a best point unless nothing else was seen. NaN aborts the run with
    /// [`SwarmError::NanCost`].
    fn cost(&self, x: &[f64]) -> f64;
    /// The cost of `x` for a caller that only needs it when it is below `bound`: exactly
    /// `cost(x)` (bit for bit) when `cost(x) < bound`, and otherwise any value `>= bound`
    /// (for instance a lower bound of the cost that already reaches `bound`), so that a
    /// problem can stop computing as soon as it knows the cost is not below `bound`.
    ///
    /// The default computes `cost(x)`. An implementation must keep both promises for
    /// every `bound` (`-inf`, `+inf` and ties included); where `cost(x)` would be NaN it
    /// may return a value `>= bound` instead (an early stop may never reach the NaN).
    /// [`Evaluator::evaluate_batch_below`](crate::Evaluator::evaluate_batch_below) is its
    /// caller.
    ///
    /// ```
    /// use sead_swarm::Problem;
    /// struct SumOfSquares([[f64; 2]; 3]);
    /// impl Problem for SumOfSquares {
    ///     fn bounds(&self) -> &[[f64; 2]] { &self.0 }
    ///     fn cost(&self, x: &[f64]) -> f64 { x.iter().map(|v| v * v).sum() }
    ///     fn cost_below(&self, x: &[f64], bound: f64) -> f64 {
    ///         // The partial sums only grow: stop once one reaches the bound.
    ///         let mut sum = 0.0;
    ///         for v in x {
    ///             sum += v * v;
    ///             if sum >= bound {
    ///                 return sum;
    ///             }
    ///         }
    ///         sum
    ///     }
    /// }
    /// let p = SumOfSquares([[-2.0, 2.0]; 3]);
    /// assert_eq!(p.cost_below(&[1.0, 1.0, 1.0], 5.0), 3.0);
    /// assert!(p.cost_below(&[2.0, 2.0, 2.0], 5.0) >= 5.0);
    /// ```
    fn cost_below(&self, x: &[f64], bound: f64) -> f64 {
        let _ = bound;
        self.cost(x)
    }
    /// Population initialisation hook (paper Sec. 4.3.1(ii)): write a feasible individual
    /// into `out` and return `true`, or return `false` when none can be supplied.
    ///
    /// The population methods call it for the first `floor(zeta * N_P)` individuals,
    /// `zeta` being their `feasible_fraction` parameter; an individual for which it
    /// returns `false` is drawn uniformly in the box instead. A supplied individual is
    /// clamped into the bounds.
    fn feasible_individual(&self, rng: &mut SwarmRng, out: &mut [f64]) -> bool {
        let _ = (rng, out);
        false
    }
}

/// Checks that `bounds` is non-empty and every interval is finite with `low <= high`.
///
/// # Errors
/// [`SwarmError::EmptyBounds`] for zero dimensions, [`SwarmError::InvalidBounds`] for an
/// inverted or non-finite interval.
///
/// ```
/// use sead_swarm::{check_bounds, SwarmError};
/// assert!(check_bounds(&[[0.0, 1.0]]).is_ok());
/// assert_eq!(check_bounds(&[]), Err(SwarmError::EmptyBounds));
/// assert!(matches!(check_bounds(&[[1.0, 0.0]]), Err(SwarmError::InvalidBounds { dim: 0, .. })));
/// ```
pub fn check_bounds(bounds: &[[f64; 2]]) -> Result<(), SwarmError> {
    if bounds.is_empty() {
        return Err(SwarmError::EmptyBounds);
    }
    for (dim, &[low, high]) in bounds.iter().enumerate() {
        if !(low.is_finite() && high.is_finite() && low <= high) {
            return Err(SwarmError::InvalidBounds { dim, low, high });
        }
    }
    Ok(())
}

/// Whether `x` lies inside `bounds` (inclusive).
pub fn within_bounds(bounds: &[[f64; 2]], x: &[f64]) -> bool {
    x.len() == bounds.len()
        && x.iter()
            .zip(bounds)
            .all(|(&v, &[low, high])| v >= low && v <= high)
}
