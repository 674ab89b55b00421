//! `QGC WPL 110` text files (the waypoint format of QGroundControl, Mission Planner and
//! pymavlink's `mavwp`), one per UAV.
//!
//! The first line is `QGC WPL 110`; then one tab-separated row per item: sequence, current
//! (1 for the first row), frame, command, params 1 to 4, latitude, longitude, altitude,
//! autocontinue. Row 0 is home (the start, at the origin's height, frame `MAV_FRAME_GLOBAL`);
//! rows 1.. are the items of [`super::mission::uav_mission`], in the same order as in the
//! `.plan` file. Latitude and longitude have 9 decimals (0.1 mm).

use std::fmt::Write as _;

use super::Context;
use super::mission::{FRAME_GLOBAL, NAV_WAYPOINT, UavMission};

/// The `QGC WPL 110` text of `mission`.
pub(super) fn wpl_text(cx: &Context<'_>, mission: &UavMission) -> String {
    let mut out = String::from("QGC WPL 110\n");
    let home = cx.frame.to_geodetic(mission.home.x, mission.home.y);
    row(
        &mut out,
        0,
        FRAME_GLOBAL,
        NAV_WAYPOINT,
        [0.0; 4],
        (home.lat_deg, home.lon_deg, cx.frame.origin_alt_m()),
    );
    for (i, item) in mission.items.iter().enumerate() {
        let position = item.position.map_or((0.0, 0.0, 0.0), |p| {
            let g = cx.frame.to_geodetic(p.x, p.y);
            (g.lat_deg, g.lon_deg, item.altitude_m)
        });
        row(
            &mut out,
            i + 1,
            item.frame,
            item.command,
            item.params,
            position,
        );
    }
    out
}

fn row(
    out: &mut String,
    seq: usize,
    frame: u8,
    command: u16,
    params: [f64; 4],
    (lat_deg, lon_deg, alt_m): (f64, f64, f64),
) {
    let current = u8::from(seq == 0);
    let [p1, p2, p3, p4] = params;
    let _ = writeln!(
        out,
        "{seq}\t{current}\t{frame}\t{command}\t{p1}\t{p2}\t{p3}\t{p4}\t{lat_deg:.9}\t{lon_deg:.9}\t{alt_m}\t1"
    );
}
