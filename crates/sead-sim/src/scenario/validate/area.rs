//! Area step: the mission rectangle and the optional geodetic origin.

use super::ValidArea;
use super::checker::Checker;
use crate::error::ProblemKind;
use crate::scenario::Scenario;

/// The checked mission area, or `None` when a corner is not finite or the area is empty.
pub(super) fn check_area(s: &Scenario, cx: &mut Checker<'_>) -> Option<ValidArea> {
    let min = cx.point("area.min_m", s.area.min_m);
    let max = cx.point("area.max_m", s.area.max_m);
    match (min, max) {
        (Some(min), Some(max)) if max.x > min.x && max.y > min.y => Some(ValidArea { min, max }),
        (Some(_), Some(_)) => {
            cx.push(
                "area.max_m".into(),
                ProblemKind::EmptyArea {
                    min_m: s.area.min_m,
                    max_m: s.area.max_m,
                },
            );
            None
        }
        _ => None,
    }
}

/// Checks the geodetic origin, when given: latitude and longitude in range, altitude finite.
pub(super) fn check_origin(s: &Scenario, cx: &mut Checker<'_>) {
    let Some(o) = &s.origin else { return };
    for (path, value, min, max) in [
        ("origin.lat_deg", o.lat_deg, -90.0, 90.0),
        ("origin.lon_deg", o.lon_deg, -180.0, 180.0),
    ] {
        if let Some(v) = cx.finite(path.into(), value)
            && !(min..=max).contains(&v)
        {
            cx.push(
                path.into(),
                ProblemKind::OutOfRange {
                    value: v,
                    min,
                    max,
                    unit: "deg",
                },
            );
        }
    }
    cx.finite("origin.alt_m".into(), o.alt_m);
}

/// Checks the scenario's default cruise altitude, when given: positive.
pub(super) fn check_default_altitude(s: &Scenario, cx: &mut Checker<'_>) {
    if let Some(altitude_m) = s.default_altitude_m {
        cx.positive("default_altitude_m".into(), altitude_m, "m");
    }
}
