//! The crate's one error type.

/// Everything that can go wrong when configuring or running a method.
///
/// Parameters are checked once, by the `check()` of each `*Params` type; a run checks the
/// problem's bounds and the stop rules before it draws anything.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SwarmError {
    /// A parameter breaks a rule that has no dedicated variant.
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// The parameter's field name.
        name: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// The population is smaller than the method needs.
    #[error("population must be at least {min} individuals, got {got}")]
    PopulationTooSmall {
        /// Smallest population the method accepts.
        min: usize,
        /// The population that was asked for.
        got: usize,
    },
    /// A coefficient that must be non-negative is negative.
    #[error("parameter {name} must be non-negative, got {value}")]
    NegativeCoefficient {
        /// The parameter's field name.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A parameter is NaN or infinite.
    #[error("parameter {name} must be finite, got {value}")]
    NonFiniteParameter {
        /// The parameter's field name.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A parameter lies outside its allowed interval.
    #[error("parameter {name} must lie in [{low}, {high}], got {value}")]
    OutOfRange {
        /// The parameter's field name.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// Smallest allowed value.
        low: f64,
        /// Largest allowed value.
        high: f64,
    },
    /// The problem has zero dimensions.
    #[error("the problem has no dimensions (empty bounds)")]
    EmptyBounds,
    /// The bounds of one dimension are inverted (`low > high`) or not finite.
    #[error("bounds of dimension {dim} are inverted or not finite: [{low}, {high}]")]
    InvalidBounds {
        /// Index of the dimension.
        dim: usize,
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Two inputs that must have the same length do not.
    #[error("{what} has {got} entries, expected {expected}")]
    DimensionMismatch {
        /// Which input.
        what: &'static str,
        /// Length it must have.
        expected: usize,
        /// Length it has.
        got: usize,
    },
    /// The cost function returned NaN (a problem must return a finite cost or +inf).
    #[error("the cost is NaN at evaluation {evaluation}")]
    NanCost {
        /// 1-based index of the evaluation that returned NaN.
        evaluation: u64,
    },
    /// A starting point or step is NaN or infinite.
    #[error("{what} must be finite, got {value} at index {index}")]
    NonFiniteInput {
        /// Which input.
        what: &'static str,
        /// Index of the offending entry.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// The stop rules bound neither the iterations nor the evaluations.
    #[error(
        "the stop rules set neither max_iterations nor max_evaluations, so the run may not end"
    )]
    UnboundedRun,
    /// A stop rule is invalid (zero evaluations, NaN target, zero stall window).
    #[error("stop rule {name} is invalid: {reason}")]
    InvalidStopRule {
        /// The rule's field name.
        name: &'static str,
        /// What is wrong with it.
        reason: String,
    },
}

/// Checks that `value` is finite and `>= 0`.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, SwarmError> {
    finite(name, value)?;
    if value < 0.0 {
        return Err(SwarmError::NegativeCoefficient { name, value });
    }
    Ok(value)
}

/// Checks that `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, SwarmError> {
    if !value.is_finite() {
        return Err(SwarmError::NonFiniteParameter { name, value });
    }
    Ok(value)
}

/// Checks that `value` is finite and in `[low, high]`.
pub(crate) fn in_range(
    name: &'static str,
    value: f64,
    low: f64,
    high: f64,
) -> Result<f64, SwarmError> {
    finite(name, value)?;
    if value < low || value > high {
        return Err(SwarmError::OutOfRange {
            name,
            value,
            low,
            high,
        });
    }
    Ok(value)
}

/// Checks that `value` is finite and `> 0`.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, SwarmError> {
    non_negative(name, value)?;
    if value == 0.0 {
        return Err(SwarmError::InvalidParameter {
            name,
            reason: format!("must be positive, got {value}"),
        });
    }
    Ok(value)
}
