//! SAS-RRT: RRT with a self-adaptive step.

use sead_swarm::SwarmRng;
use serde::{Deserialize, Serialize};

use super::sampling::StepRule;
use super::single::plan_single;
use super::{RrtParams, bad, positive};
use crate::{PlanOutcome, PlanRequest, Planner, PpgError};

/// Step range and rule of SAS-RRT.
///
/// The source of SAS-RRT (the paper's reference \[38\]) is not available; the rule chosen here:
/// the step from the nearest node `n` is `clamp(clearance_gain * clearance(n), min_step_m,
/// max_step_m)`, where `clearance(n)` is the distance from `n` to the nearest threat. With the
/// defaults (0.15 km, 0.3 km, gain 0.5) the tree takes 0.3 km steps when at least 0.6 km from
/// every threat and shrinks to 0.15 km near threats.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SasParams {
    /// Smallest step, metres (default 1 km; paper: 0.15 km).
    pub min_step_m: f64,
    /// Largest step, metres (default 2 km; paper: 0.3 km).
    pub max_step_m: f64,
    /// Step per metre of clearance (default 0.5).
    pub clearance_gain: f64,
}

impl Default for SasParams {
    fn default() -> Self {
        Self {
            min_step_m: 1_000.0,
            max_step_m: 2_000.0,
            clearance_gain: 0.5,
        }
    }
}

impl SasParams {
    /// The paper's Sec. 6.1 step range: 0.15 km to 0.3 km (gain 0.5, not given by it).
    pub fn paper() -> Self {
        Self {
            min_step_m: 150.0,
            max_step_m: 300.0,
            clearance_gain: 0.5,
        }
    }
}

/// SAS-RRT: RRT with the self-adaptive step of [`SasParams`]; `params.step_m` is unused.
#[derive(Clone, Debug, Default)]
pub struct SasRrt {
    params: RrtParams,
    sas: SasParams,
}

impl SasRrt {
    /// A SAS-RRT.
    ///
    /// # Errors
    /// [`PpgError::InvalidParameter`] for a bad parameter or `min_step_m > max_step_m`.
    pub fn new(params: RrtParams, sas: SasParams) -> Result<Self, PpgError> {
        params.check()?;
        positive("min_step_m", sas.min_step_m)?;
        positive("max_step_m", sas.max_step_m)?;
        positive("clearance_gain", sas.clearance_gain)?;
        if sas.min_step_m > sas.max_step_m {
            return Err(bad(
                "min_step_m",
                format!(
                    "{} m exceeds max_step_m {} m",
                    sas.min_step_m, sas.max_step_m
                ),
            ));
        }
        Ok(Self { params, sas })
    }
}

impl Planner for SasRrt {
    fn name(&self) -> &str {
        "SAS-RRT"
    }

    fn plan(&self, req: &PlanRequest<'_>, rng: &mut SwarmRng) -> Result<PlanOutcome, PpgError> {
        let rule = StepRule::Adaptive {
            min_m: self.sas.min_step_m,
            max_m: self.sas.max_step_m,
            gain: self.sas.clearance_gain,
        };
        plan_single(req, rng, &self.params, rule)
    }
}
