//! Errors of this crate.

use sead_dubins::DubinsError;
use sead_swarm::SwarmError;

/// A request or a planner configuration that cannot be planned with.
///
/// A request that is well formed but has no threat-free answer is *not* an error: it returns
/// [`crate::PlanStatus::Infeasible`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PpgError {
    /// A coordinate, heading or length in the request is NaN or infinite.
    #[error("request field {what} must be finite, got {value}")]
    NotFinite {
        /// Which quantity.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// The turn radius is zero or negative.
    #[error("turn radius must be positive, got {radius_m} m")]
    BadTurnRadius {
        /// The radius given, metres.
        radius_m: f64,
    },
    /// A planner parameter breaks its rule.
    #[error("invalid planner parameter {name}: {reason}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// What is wrong, with the value and its unit.
        reason: String,
    },
    /// Building a Dubins chain failed (the source says why).
    #[error("the Dubins chain through the waypoints cannot be built")]
    Dubins(#[from] DubinsError),
    /// The swarm method rejected its parameters or the problem (the source says why).
    #[error("the swarm method rejected its parameters or the problem")]
    Swarm(#[from] SwarmError),
}
