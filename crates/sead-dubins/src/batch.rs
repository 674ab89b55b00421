//! Batch evaluation of many pose pairs with rayon.
//!
//! Every query is independent and pure, so the results are bit-identical for any number of
//! threads. Run inside a `rayon::ThreadPool::install` to choose the pool.

use rayon::prelude::*;
use sead_geom::Pose2;

use crate::solve::{Query, check_radius};
use crate::{DubinsError, DubinsPath, Word};

/// Queries per rayon task: small enough to balance, large enough to amortise scheduling.
const MIN_CHUNK: usize = 256;

/// Checks the radius and every pose of `pairs`.
fn check_all(pairs: &[(Pose2, Pose2)], radius_m: f64) -> Result<(), DubinsError> {
    check_radius(radius_m)?;
    for (index, (start, goal)) in pairs.iter().enumerate() {
        if !start.is_finite() {
            return Err(DubinsError::NotFiniteQuery {
                index,
                what: "start",
            });
        }
        if !goal.is_finite() {
            return Err(DubinsError::NotFiniteQuery {
                index,
                what: "goal",
            });
        }
    }
    Ok(())
}

/// One query that already passed [`check_all`].
#[inline]
fn shortest_checked(start: Pose2, goal: Pose2, radius_m: f64) -> Result<(Word, f64), DubinsError> {
    let q = Query::new_unchecked_finite(start, goal, radius_m)?;
    Ok(q.shortest_fast())
}

/// Shortest lengths (metres) of all `(start, goal)` pairs at `radius_m`, in parallel, in
/// input order.
///
/// # Errors
/// [`DubinsError::BadRadius`]; [`DubinsError::NotFiniteQuery`] for the first non-finite
/// pose (by index); [`DubinsError::OutOfRange`].
///
/// ```
/// use sead_dubins::batch::shortest_lengths_m;
/// use sead_geom::Pose2;
/// let pairs = vec![(Pose2::new(0.0, 0.0, 0.0), Pose2::new(10.0, 0.0, 0.0)); 3];
/// assert_eq!(shortest_lengths_m(&pairs, 1.0)?, vec![10.0; 3]);
/// # Ok::<(), sead_dubins::DubinsError>(())
/// ```
pub fn shortest_lengths_m(
    pairs: &[(Pose2, Pose2)],
    radius_m: f64,
) -> Result<Vec<f64>, DubinsError> {
    let mut out = vec![0.0; pairs.len()];
    shortest_lengths_into(pairs, radius_m, &mut out)?;
    Ok(out)
}

/// As [`shortest_lengths_m`], writing into `out` (which must have one slot per pair).
///
/// # Errors
/// As [`shortest_lengths_m`], and [`DubinsError::OutputLength`].
pub fn shortest_lengths_into(
    pairs: &[(Pose2, Pose2)],
    radius_m: f64,
    out: &mut [f64],
) -> Result<(), DubinsError> {
    if out.len() != pairs.len() {
        return Err(DubinsError::OutputLength {
            expected: pairs.len(),
            got: out.len(),
        });
    }
    check_all(pairs, radius_m)?;
    out.par_iter_mut()
        .zip(pairs.par_iter())
        .with_min_len(MIN_CHUNK)
        .try_for_each(|(slot, &(start, goal))| {
            *slot = shortest_checked(start, goal, radius_m)?.1;
            Ok(())
        })
}

/// Shortest words and lengths (metres) of all pairs, in parallel, in input order.
///
/// # Errors
/// As [`shortest_lengths_m`].
pub fn shortest_words(
    pairs: &[(Pose2, Pose2)],
    radius_m: f64,
) -> Result<Vec<(Word, f64)>, DubinsError> {
    check_all(pairs, radius_m)?;
    pairs
        .par_iter()
        .with_min_len(MIN_CHUNK)
        .map(|&(start, goal)| shortest_checked(start, goal, radius_m))
        .collect()
}

/// Shortest paths of all pairs, in parallel, in input order.
///
/// # Errors
/// As [`shortest_lengths_m`].
pub fn shortest_paths(
    pairs: &[(Pose2, Pose2)],
    radius_m: f64,
) -> Result<Vec<DubinsPath>, DubinsError> {
    check_all(pairs, radius_m)?;
    pairs
        .par_iter()
        .with_min_len(MIN_CHUNK / 4)
        .map(|&(start, goal)| DubinsPath::shortest(start, goal, radius_m))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_bad_pose_is_reported_by_index() {
        let good = (Pose2::new(0.0, 0.0, 0.0), Pose2::new(1.0, 0.0, 0.0));
        let bad = (Pose2::new(0.0, 0.0, 0.0), Pose2::new(f64::NAN, 0.0, 0.0));
        let pairs = vec![good, good, bad, bad];
        assert_eq!(
            shortest_lengths_m(&pairs, 1.0),
            Err(DubinsError::NotFiniteQuery {
                index: 2,
                what: "goal"
            })
        );
        let mut out = vec![0.0; 3];
        assert!(matches!(
            shortest_lengths_into(&pairs, 1.0, &mut out),
            Err(DubinsError::OutputLength {
                expected: 4,
                got: 3
            })
        ));
    }
}
