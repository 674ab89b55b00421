//! The checked scenario: what [`Scenario::validate`](crate::scenario::Scenario::validate)
//! builds and the pipeline reads.

use sead_dubins::Airframe;
use sead_geom::{Point2, Pose2, Threat, ThreatField, ThreatSpec};

use crate::scenario::{ArrivalMode, GeoOrigin, PlannerSettings};

/// The checked mission area, metres.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct ValidArea {
    /// Lower-left corner, metres.
    pub min: Point2,
    /// Upper-right corner, metres.
    pub max: Point2,
}

impl ValidArea {
    /// Width (x extent), metres.
    pub fn width_m(&self) -> f64 {
        self.max.x - self.min.x
    }

    /// Height (y extent), metres.
    pub fn height_m(&self) -> f64 {
        self.max.y - self.min.y
    }

    /// `p` lies inside the area or on its boundary.
    pub fn contains(&self, p: Point2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }
}

/// A checked UAV with its assignment: start and goal poses in radians, speed window and
/// turn radii (paper Sec. 2.4), and the threats inflated by its safety radius.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct ValidUav {
    /// The UAV's id.
    pub uav_id: String,
    /// Position in [`ValidScenario::uavs`] (and in the file's `uavs` list).
    pub index: usize,
    /// Start pose: metres, heading radians counter-clockwise from +x.
    pub start: Pose2,
    /// Goal pose: the assigned rendezvous point and terminal attack heading (radians).
    pub goal: Pose2,
    /// The target this UAV attacks.
    pub target_id: String,
    /// Speed range `[v_min, v_max]` and maximum turn rate omega, and so the turn radii
    /// `v / omega` (the file's `speed_range_mps` and `turn_rate_radps`).
    pub airframe: Airframe,
    /// Clearance kept from every threat, metres (0 when the file gives none).
    pub safety_radius_m: f64,
    /// Launch time, seconds after the mission's time 0 (the file's `start.time_s`, 0 when
    /// not given): the UAV leaves its start then.
    pub launch_s: f64,
    /// Arrival offset after the common arrival time, seconds (0 for simultaneous arrival).
    pub arrival_offset_s: f64,
    /// Cruise altitude, metres above home (the file's `altitude_m`, else the scenario's
    /// default): its layer for `separation_layers`.
    pub altitude_m: f64,
    /// The scenario's threats inflated by `safety_radius_m` (the threats themselves when
    /// it is 0), built once during validation.
    pub(super) threat_field: ThreatField,
}

impl PartialEq for ValidUav {
    /// Two UAVs are equal when every field is, the threat fields compared threat by threat
    /// (a field's broad phase is derived from its threats).
    fn eq(&self, other: &Self) -> bool {
        self.uav_id == other.uav_id
            && self.index == other.index
            && self.start == other.start
            && self.goal == other.goal
            && self.target_id == other.target_id
            && self.airframe == other.airframe
            && self.safety_radius_m == other.safety_radius_m
            && self.launch_s == other.launch_s
            && self.arrival_offset_s == other.arrival_offset_s
            && self.altitude_m == other.altitude_m
            && self.threat_field.threats() == other.threat_field.threats()
    }
}

impl ValidUav {
    /// The threats this UAV must avoid: the scenario's threats inflated by its safety radius
    /// (the threats themselves when it has none), in file order. Built once, during
    /// validation; planning, verification and simulation all test against this field.
    pub fn threat_field(&self) -> &ThreatField {
        &self.threat_field
    }

    /// Turn radius at v_max, metres: the radius Dubins paths are planned with (paper
    /// Sec. 6.2.4, "DPL is computed at the maximal flight speed"); the airframe's
    /// [`Airframe::r_max_m`].
    pub fn r_max_m(&self) -> f64 {
        self.airframe.r_max_m()
    }

    /// Straight-line distance from start to goal, metres (a lower bound of any path).
    pub fn straight_distance_m(&self) -> f64 {
        self.start.position.distance(self.goal.position)
    }
}

/// A checked target.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ValidTarget {
    /// The target's id.
    pub target_id: String,
    /// Position, metres.
    pub position: Point2,
    /// Attack radius, metres (> 0).
    pub attack_radius_m: f64,
    /// Indices into [`ValidScenario::uavs`] of the UAVs attacking it, in file order.
    pub uav_indices: Vec<usize>,
}

/// A scenario that passed every check: the runtime data the planning pipeline needs.
///
/// Only [`Scenario::validate`](crate::scenario::Scenario::validate) builds one, so downstream code may rely on: at least one UAV
/// and one target; ids unique; every UAV assigned to exactly one rendezvous point; all
/// numbers finite; sizes, speeds and turn rates positive; `v_min <= v_max`; every threat a
/// valid [`Threat`]; no start or goal inside any threat (inflated by the UAV's safety
/// radius); every start, goal and target inside the area; a separation >= 0, and no two
/// rendezvous points reached at the same time closer than it.
#[derive(Clone, Debug)]
pub struct ValidScenario {
    pub(super) name: String,
    pub(super) description: Option<String>,
    pub(super) origin_name: String,
    pub(super) area: ValidArea,
    pub(super) origin: Option<GeoOrigin>,
    pub(super) uavs: Vec<ValidUav>,
    pub(super) targets: Vec<ValidTarget>,
    pub(super) threat_specs: Vec<ThreatSpec>,
    /// The threats without margin.
    pub(super) threat_field: ThreatField,
    pub(super) planner: PlannerSettings,
    pub(super) arrival: ArrivalMode,
    pub(super) earliest_arrival: bool,
    pub(super) separation_m: f64,
    pub(super) separation_layers: Vec<crate::scenario::SeparationLayer>,
}

impl ValidScenario {
    /// The scenario's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The scenario's description, if any.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// Where the scenario came from (file name, or `<memory>`).
    pub fn origin_name(&self) -> &str {
        &self.origin_name
    }

    /// The mission area.
    pub fn area(&self) -> ValidArea {
        self.area
    }

    /// The geodetic origin, if given.
    pub fn origin(&self) -> Option<&GeoOrigin> {
        self.origin.as_ref()
    }

    /// The UAVs, in file order.
    pub fn uavs(&self) -> &[ValidUav] {
        &self.uavs
    }

    /// The UAV with id `uav_id`.
    pub fn uav(&self, uav_id: &str) -> Option<&ValidUav> {
        self.uavs.iter().find(|u| u.uav_id == uav_id)
    }

    /// The targets, in file order.
    pub fn targets(&self) -> &[ValidTarget] {
        &self.targets
    }

    /// The threats as written (in file order).
    pub fn threat_specs(&self) -> &[ThreatSpec] {
        &self.threat_specs
    }

    /// The threats as runtime shapes, without margin (same order as the specs).
    pub fn threats(&self) -> &[Threat] {
        self.threat_field.threats()
    }

    /// The threats without margin as one field (each UAV's inflated field is
    /// [`ValidUav::threat_field`]).
    pub fn threat_field(&self) -> &ThreatField {
        &self.threat_field
    }

    /// The threats inflated by UAV `uav_index`'s safety radius (the base threats when it
    /// has none), or `None` for an index out of range: the threats of
    /// [`ValidUav::threat_field`].
    pub fn threats_for(&self, uav_index: usize) -> Option<&[Threat]> {
        self.uavs.get(uav_index).map(|u| u.threat_field.threats())
    }

    /// The planner settings (checked: counts and steps positive).
    pub fn planner(&self) -> &PlannerSettings {
        &self.planner
    }

    /// Warnings about values that are valid but look wrong: today, coordinates that look
    /// like kilometres in metre fields (an area under 100 m on both sides while a UAV's
    /// turn radius `v_max / omega` is at least a tenth of it or its speed is metre-sized,
    /// at least 1 m/s). Empty for a plausible scenario.
    ///
    /// ```
    /// let s = sead_sim::scenario::paper_sead()?.validate()?;
    /// assert!(s.unit_warnings().is_empty());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn unit_warnings(&self) -> Vec<String> {
        let (w, h) = (self.area.width_m(), self.area.height_m());
        if w.max(h) >= 100.0 {
            return Vec::new();
        }
        self.uavs
            .iter()
            .filter(|u| u.r_max_m() >= 0.1 * w.max(h) || u.airframe.max_speed_mps() >= 1.0)
            .take(1)
            .map(|u| {
                format!(
                    "the area is {w} m x {h} m but UAV {} flies at up to {} m/s with a turn \
                     radius of {:.0} m: are the coordinates in kilometres? Every `_m` field is \
                     in metres",
                    u.uav_id,
                    u.airframe.max_speed_mps(),
                    u.r_max_m()
                )
            })
            .collect()
    }

    /// The arrival mode (checked: offsets name known UAVs, finite and >= 0).
    pub fn arrival(&self) -> &ArrivalMode {
        &self.arrival
    }

    /// The distance every pair of UAVs keeps while both fly, metres (the file's
    /// `separation_m`, or [`DEFAULT_SEPARATION_M`](crate::scenario::DEFAULT_SEPARATION_M)).
    pub fn separation_m(&self) -> f64 {
        self.separation_m
    }

    /// The separation layer rules (checked: altitudes some UAV flies, separations >= 0, no
    /// pair of layers twice).
    pub fn separation_layers(&self) -> &[crate::scenario::SeparationLayer] {
        &self.separation_layers
    }

    /// The common arrival must be the earliest feasible one (the scenario's
    /// `earliest_arrival`): the separation stage may not delay it.
    pub fn earliest_arrival(&self) -> bool {
        self.earliest_arrival
    }

    /// The separation UAVs `a` and `b` keep while both fly, metres: the `separation_layers`
    /// value of their altitudes' pair, else [`ValidScenario::separation_m`].
    pub fn separation_between_m(&self, a: &ValidUav, b: &ValidUav) -> f64 {
        layer_separation_m(&self.separation_layers, a.altitude_m, b.altitude_m)
            .unwrap_or(self.separation_m)
    }
}

/// The separation of the first rule of `layers` for altitudes `a` and `b` (either order).
pub(crate) fn layer_separation_m(
    layers: &[crate::scenario::SeparationLayer],
    a: f64,
    b: f64,
) -> Option<f64> {
    layers
        .iter()
        .find(|l| {
            let [x, y] = l.altitudes_m;
            (x == a && y == b) || (x == b && y == a)
        })
        .map(|l| l.separation_m)
}
