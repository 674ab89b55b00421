//! The six planners of Table 3 by name, and the one place they are built from settings.

use serde::{Deserialize, Serialize};

use crate::{
    BiRrt, Planner, PpgError, Rrt, RrtParams, RrtStar, RrtStarParams, SasParams, SasRrt,
    SwarmPlannerConfig, ibats_ppg, ipso_ppg,
};

/// Which path-point generator plans a UAV's waypoints (paper Sec. 4, Sec. 6.1).
///
/// The serde names (`IbatsPpg`, `IpsoPpg`, `Rrt`, `Berrt`, `SasRrt`, `RrtStar`) are the ones
/// scenario files use; [`PlannerKind::display_name`] is the one tables print.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub enum PlannerKind {
    /// SI-PPG with the improved Bat algorithm (the paper's choice for Sec. 6.2).
    #[default]
    IbatsPpg,
    /// SI-PPG with improved particle swarm optimisation.
    IpsoPpg,
    /// Rapidly-exploring random tree.
    Rrt,
    /// Bidirectional extended RRT.
    Berrt,
    /// Self-adaptive step RRT.
    SasRrt,
    /// RRT* (asymptotically optimal RRT).
    RrtStar,
}

impl PlannerKind {
    /// Every kind, in the paper's Table 3 order.
    pub const ALL: [PlannerKind; 6] = [
        PlannerKind::IbatsPpg,
        PlannerKind::IpsoPpg,
        PlannerKind::Rrt,
        PlannerKind::Berrt,
        PlannerKind::SasRrt,
        PlannerKind::RrtStar,
    ];

    /// The kind's name as written in scenario files, e.g. `IbatsPpg`.
    pub fn name(self) -> &'static str {
        match self {
            PlannerKind::IbatsPpg => "IbatsPpg",
            PlannerKind::IpsoPpg => "IpsoPpg",
            PlannerKind::Rrt => "Rrt",
            PlannerKind::Berrt => "Berrt",
            PlannerKind::SasRrt => "SasRrt",
            PlannerKind::RrtStar => "RrtStar",
        }
    }

    /// The name tables print, the paper's: e.g. `IBats-PPG`, `BERRT`; also what
    /// [`Planner::name`] returns for the planner [`build_planner`] makes.
    pub fn display_name(self) -> &'static str {
        match self {
            PlannerKind::IbatsPpg => "IBats-PPG",
            PlannerKind::IpsoPpg => "IPSO-PPG",
            PlannerKind::Rrt => "RRT",
            PlannerKind::Berrt => "BERRT",
            PlannerKind::SasRrt => "SAS-RRT",
            PlannerKind::RrtStar => "RRT*",
        }
    }

    /// The kind is a swarm path-point generator (it uses [`PlannerConfig::population`] and
    /// [`PlannerConfig::swarm`]), not a member of the RRT family.
    pub fn is_swarm(self) -> bool {
        matches!(self, PlannerKind::IbatsPpg | PlannerKind::IpsoPpg)
    }
}

/// The settings of every planner kind; each kind reads only its own.
///
/// `Default` gives the paper's swarm budget (population 200, 100 iterations, Sec. 6.1) and
/// RRT-family settings that succeed on the paper's fields ([`RrtParams::default`]: 1 km
/// steps, 3 000 samples, RRT* rewiring up to 3 km); [`PlannerConfig::paper`] has the
/// paper's RRT values (0.15 km steps, 500 samples) for the reproduction of Table 3.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlannerConfig {
    /// Swarm population N_P of IBats-PPG and IPSO-PPG (default 200, paper Sec. 6.1).
    pub population: usize,
    /// Waypoint count, iterations, objective and search box of the swarm planners.
    pub swarm: SwarmPlannerConfig,
    /// Step, goal tolerance, sample budget and search box of the RRT family.
    pub rrt: RrtParams,
    /// SAS-RRT's step range (its `min_step_m` replaces `rrt.step_m`).
    pub sas: SasParams,
    /// RRT*'s rewiring and stop rule.
    pub rrt_star: RrtStarParams,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            population: 200,
            swarm: SwarmPlannerConfig::default(),
            rrt: RrtParams::default(),
            sas: SasParams::default(),
            rrt_star: RrtStarParams::default(),
        }
    }
}

impl PlannerConfig {
    /// The paper's Sec. 6.1 settings for every planner: population 200, 100 iterations,
    /// the RRT family at 0.15 km steps (SAS-RRT 0.15-0.3 km), 0.2 km tolerance, 500
    /// samples, RRT* rewiring up to 0.45 km.
    pub fn paper() -> Self {
        Self {
            rrt: RrtParams::paper(),
            sas: SasParams::paper(),
            rrt_star: RrtStarParams::paper(),
            ..Self::default()
        }
    }
}

/// The planner of `kind` with its settings from `config`.
///
/// Planners are `Send + Sync`: build one and share it between threads.
///
/// ```
/// use sead_ppg::{PlannerConfig, PlannerKind, build_planner};
/// for kind in PlannerKind::ALL {
///     let planner = build_planner(kind, &PlannerConfig::default()).unwrap();
///     assert_eq!(planner.name(), kind.display_name());
/// }
/// ```
///
/// # Errors
/// [`PpgError::InvalidParameter`] or [`PpgError::Swarm`] for a setting the kind rejects.
pub fn build_planner(
    kind: PlannerKind,
    config: &PlannerConfig,
) -> Result<Box<dyn Planner>, PpgError> {
    let rrt = config.rrt;
    Ok(match kind {
        PlannerKind::IbatsPpg => Box::new(ibats_ppg(config.population, config.swarm.clone())?),
        PlannerKind::IpsoPpg => Box::new(ipso_ppg(config.population, config.swarm.clone())?),
        PlannerKind::Rrt => Box::new(Rrt::new(rrt)?),
        PlannerKind::Berrt => Box::new(BiRrt::new(rrt)?),
        PlannerKind::SasRrt => Box::new(SasRrt::new(rrt, config.sas)?),
        PlannerKind::RrtStar => Box::new(RrtStar::new(rrt, config.rrt_star)?),
    })
}
