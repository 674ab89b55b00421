//! A wall-clock deadline: the one stop rule that makes a run depend on the machine.

use std::time::{Duration, Instant};

/// A point in wall-clock time after which a run stops and returns the best so far.
///
/// A deadline is the **only** source of non-determinism in sead's planners: a run stopped by
/// its iteration or evaluation budget is bit-identical for a seed whatever the machine load
/// or thread count, while a run stopped by a deadline ends after however many iterations the
/// machine managed (the iterations it did run are the same as in an unbounded run; only
/// their number varies). Use iteration or evaluation budgets for reproducible results, a
/// deadline for an answer in bounded time.
///
/// It is checked between iterations (swarm methods) or samples (the RRT family), so a run
/// overshoots it by at most one iteration's work.
///
/// ```
/// use std::time::Duration;
/// use sead_swarm::Deadline;
/// let far = Deadline::after(Duration::from_secs(3600));
/// assert!(!far.reached());
/// assert!(Deadline::after(Duration::ZERO).reached());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Deadline {
    at: Instant,
}

impl Deadline {
    /// The deadline `budget` from now.
    pub fn after(budget: Duration) -> Self {
        let now = Instant::now();
        Self {
            at: now
                .checked_add(budget)
                .unwrap_or(now + Duration::from_secs(86_400 * 365)),
        }
    }

    /// The deadline at the instant `at`.
    pub fn at(at: Instant) -> Self {
        Self { at }
    }

    /// The instant.
    pub fn instant(&self) -> Instant {
        self.at
    }

    /// The deadline has passed.
    pub fn reached(&self) -> bool {
        Instant::now() >= self.at
    }

    /// Time left (zero once passed).
    pub fn remaining(&self) -> Duration {
        self.at.saturating_duration_since(Instant::now())
    }

    /// The earlier of two optional deadlines.
    pub fn earliest(a: Option<Deadline>, b: Option<Deadline>) -> Option<Deadline> {
        match (a, b) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, None) => a,
            (None, b) => b,
        }
    }
}
