//! The exports (`sead_sim::export`) of the geodetic paper fixtures: structure, counts, the
//! chord bound of the waypoints, and the round trip of every position through WGS-84.

use std::collections::BTreeMap;
use std::f64::consts::TAU;
use std::sync::OnceLock;

use sead_geom::{Point2, Primitive};
use sead_sim::export::geodesy::{LatLon, LocalFrame};
use sead_sim::export::mission::{
    self, ACCEPTANCE_RADIUS_M, DO_CHANGE_SPEED, MAX_CHORD_ERROR_M, NAV_LOITER_TURNS, NAV_TAKEOFF,
    NAV_WAYPOINT,
};
use sead_sim::export::{ExportError, ExportFormat, compass_deg, export_files, xml_escape};
use sead_sim::report::{ManeuverReport, Report, SpeedSection};
use sead_sim::run::{RunOptions, plan_run};
use sead_sim::scenario::load_file;
use serde_json::Value;

use crate::fixtures_dir;

/// The reports of `paper-sead-geo.ron` and `paper-sead-geo-offsets.ron`, planned once.
fn reports() -> &'static [Report; 2] {
    static REPORTS: OnceLock<[Report; 2]> = OnceLock::new();
    REPORTS.get_or_init(|| {
        let plan = |name: &str| {
            let s = load_file(fixtures_dir().join("scenarios").join(name)).unwrap();
            plan_run(&s, name, &RunOptions::default()).unwrap().report
        };
        [
            plan("paper-sead-geo.ron"),
            plan("paper-sead-geo-offsets.ron"),
        ]
    })
}

fn files(report: &Report) -> BTreeMap<String, String> {
    export_files(report, &ExportFormat::ALL)
        .unwrap()
        .into_iter()
        .map(|f| (f.name, f.contents))
        .collect()
}

fn frame(report: &Report) -> LocalFrame {
    LocalFrame::new(report.scenario.scenario.origin.as_ref().unwrap())
}

/// Distance from `p` to the flown path `prims`, by dense sampling (1 m steps).
fn distance_to_path(p: Point2, prims: &[Primitive]) -> f64 {
    let mut best = f64::INFINITY;
    for prim in prims {
        let n = (prim.length_m().ceil() as usize).max(1);
        for k in 0..=n {
            let q = prim.point_at(prim.length_m() * k as f64 / n as f64);
            best = best.min(q.distance(p));
        }
    }
    best
}

#[test]
fn every_format_is_written_for_every_uav() {
    for report in reports() {
        let names: Vec<String> = files(report).into_keys().collect();
        let n = report.uavs.len();
        assert_eq!(names.len(), 2 * n + 2, "{names:?}");
        for u in &report.uavs {
            assert!(names.contains(&format!("{}.plan", u.uav_id)));
            assert!(names.contains(&format!("{}.waypoints", u.uav_id)));
        }
        assert!(names.contains(&"mission.geojson".to_owned()));
        assert!(names.contains(&"mission.kml".to_owned()));
        let only_kml = export_files(report, &[ExportFormat::Kml]).unwrap();
        assert_eq!(only_kml.len(), 1);
    }
}

#[test]
fn plan_files_have_the_documented_structure() {
    let report = &reports()[1];
    let files = files(report);
    let f = frame(report);
    let threats = &report.scenario.scenario.threats;
    let circles = threats.iter().filter(|t| t.kind_name() == "circle").count();
    for u in &report.uavs {
        let plan: Value = serde_json::from_str(&files[&format!("{}.plan", u.uav_id)]).unwrap();
        assert_eq!(plan["fileType"], "Plan");
        assert_eq!(plan["version"], 1);
        assert_eq!(plan["groundStation"], "QGroundControl");
        let m = &plan["mission"];
        assert_eq!(m["version"], 2);
        assert_eq!(m["firmwareType"], 12);
        assert_eq!(m["vehicleType"], 1);
        assert_eq!(m["globalPlanAltitudeMode"], 1);
        let home = m["plannedHomePosition"].as_array().unwrap();
        assert_eq!(home.len(), 3);
        let back = f.to_local(LatLon {
            lat_deg: home[0].as_f64().unwrap(),
            lon_deg: home[1].as_f64().unwrap(),
        });
        assert!((back.0 - u.start.x_m).abs() < 1e-3 && (back.1 - u.start.y_m).abs() < 1e-3);
        let items = m["items"].as_array().unwrap();
        for (i, item) in items.iter().enumerate() {
            assert_eq!(item["type"], "SimpleItem");
            assert_eq!(item["doJumpId"], i + 1);
            assert_eq!(item["autoContinue"], true);
            assert_eq!(item["params"].as_array().unwrap().len(), 7);
        }
        assert_eq!(items[0]["command"], u64::from(NAV_TAKEOFF));
        assert_eq!(items[1]["command"], u64::from(DO_CHANGE_SPEED));
        assert_eq!(items[1]["params"][1], u.speed_profile[0].speed_mps);
        // The rendezvous point last, exactly.
        let last = items.last().unwrap();
        assert_eq!(last["command"], u64::from(NAV_WAYPOINT));
        let p = f.to_local(LatLon {
            lat_deg: last["params"][4].as_f64().unwrap(),
            lon_deg: last["params"][5].as_f64().unwrap(),
        });
        assert!((p.0 - u.rendezvous.x_m).abs() < 1e-3 && (p.1 - u.rendezvous.y_m).abs() < 1e-3);
        let altitude = report.scenario.scenario.altitude_m(
            report
                .scenario
                .scenario
                .uavs
                .iter()
                .find(|s| s.uav_id == u.uav_id)
                .unwrap(),
        );
        assert_eq!(last["Altitude"], altitude);
        let fence = &plan["geoFence"];
        assert_eq!(fence["version"], 2);
        assert_eq!(fence["circles"].as_array().unwrap().len(), circles);
        assert_eq!(
            fence["polygons"].as_array().unwrap().len(),
            threats.len() - circles
        );
        assert!(
            fence["polygons"]
                .as_array()
                .unwrap()
                .iter()
                .all(|p| p["inclusion"] == false && p["polygon"].as_array().unwrap().len() >= 3)
        );
        assert_eq!(plan["rallyPoints"]["version"], 2);
    }
}

#[test]
fn altitudes_follow_the_uav_then_the_scenario_default() {
    let report = &reports()[0];
    let files = files(report);
    for (uav, expected) in [("U1", 300.0), ("U2", 400.0), ("U4", 600.0), ("U8", 300.0)] {
        let plan: Value = serde_json::from_str(&files[&format!("{uav}.plan")]).unwrap();
        for item in plan["mission"]["items"].as_array().unwrap() {
            if item["frame"] == 3 {
                assert_eq!(item["params"][6], expected, "{uav}");
            }
        }
    }
}

#[test]
fn a_circling_uav_loiters_with_the_signed_radius_and_its_loop_count() {
    let report = &reports()[1];
    let circling: Vec<_> = report
        .uavs
        .iter()
        .filter_map(|u| match u.maneuver {
            ManeuverReport::Circling {
                loops,
                radius_m,
                direction,
                ..
            } => Some((u, loops, radius_m, direction)),
            _ => None,
        })
        .collect();
    assert!(
        !circling.is_empty(),
        "the offsets fixture has a circling UAV"
    );
    for (u, loops, radius_m, direction) in circling {
        let m = mission::uav_mission(report, u);
        let loiters: Vec<_> = m
            .items
            .iter()
            .filter(|i| i.command == NAV_LOITER_TURNS)
            .collect();
        assert_eq!(loiters.len(), 1);
        assert_eq!(loiters[0].params[0], f64::from(loops));
        let clockwise = direction == sead_sim::report::TurnDirection::Right;
        assert_eq!(
            loiters[0].params[2],
            if clockwise { radius_m } else { -radius_m }
        );
        // The loiter's centre is the loop arc's centre.
        let arc = u
            .path
            .iter()
            .map(|p| p.primitive())
            .find_map(|p| match p {
                Primitive::Arc(a) if a.sweep_rad.abs() >= TAU => Some(a),
                _ => None,
            })
            .unwrap();
        assert!(loiters[0].position.unwrap().distance(arc.center) < 1e-9);
    }
}

/// The bound: every point of the flown path (loops excepted: the loiter flies them) is
/// within MAX_CHORD_ERROR_M of the waypoint polyline, and every point of the polyline
/// within MAX_CHORD_ERROR_M of the path, and the bound is below the acceptance radius.
#[test]
fn waypoint_chords_stay_within_the_bound_below_the_acceptance_radius() {
    const { assert!(MAX_CHORD_ERROR_M < ACCEPTANCE_RADIUS_M) };
    for report in reports() {
        for u in &report.uavs {
            let m = mission::uav_mission(report, u);
            let line = mission::waypoint_polyline(&m);
            let prims: Vec<Primitive> = u
                .path
                .iter()
                .map(|p| p.primitive())
                .filter(|p| !matches!(p, Primitive::Arc(a) if a.sweep_rad.abs() >= TAU))
                .collect();
            let mut worst: f64 = 0.0;
            for prim in &prims {
                let n = (prim.length_m() / 2.0).ceil().max(1.0) as usize;
                for k in 0..=n {
                    let p = prim.point_at(prim.length_m() * k as f64 / n as f64);
                    let d = line
                        .windows(2)
                        .map(|w| {
                            let dir = w[1] - w[0];
                            let t = ((p - w[0]).dot(dir) / dir.length_squared().max(1e-300))
                                .clamp(0.0, 1.0);
                            (w[0] + dir * t).distance(p)
                        })
                        .fold(f64::INFINITY, f64::min);
                    worst = worst.max(d);
                }
            }
            assert!(
                worst <= MAX_CHORD_ERROR_M + 1e-6,
                "{}: path {worst} m off",
                u.uav_id
            );
            for w in line.windows(2) {
                for j in 0..=8 {
                    let q = w[0] + (w[1] - w[0]) * (f64::from(j) / 8.0);
                    let d = distance_to_path(q, &prims);
                    // Dense path sampling (1 m) adds at most 0.5 m.
                    assert!(
                        d <= MAX_CHORD_ERROR_M + 0.5,
                        "{}: chord {d} m off",
                        u.uav_id
                    );
                }
            }
        }
    }
}

#[test]
fn waypoint_files_repeat_the_plan_items_after_a_home_row() {
    for report in reports() {
        let files = files(report);
        for u in &report.uavs {
            let plan: Value = serde_json::from_str(&files[&format!("{}.plan", u.uav_id)]).unwrap();
            let items = plan["mission"]["items"].as_array().unwrap();
            let text = &files[&format!("{}.waypoints", u.uav_id)];
            let mut lines = text.lines();
            assert_eq!(lines.next(), Some("QGC WPL 110"));
            let rows: Vec<Vec<&str>> = lines.map(|l| l.split('\t').collect()).collect();
            assert_eq!(rows.len(), items.len() + 1);
            assert_eq!(&rows[0][..4], &["0", "1", "0", "16"]);
            let home = plan["mission"]["plannedHomePosition"].as_array().unwrap();
            let lat: f64 = rows[0][8].parse().unwrap();
            assert!((lat - home[0].as_f64().unwrap()).abs() < 1e-9);
            for (row, item) in rows[1..].iter().zip(items) {
                assert_eq!(row.len(), 12);
                assert_eq!(row[1], "0");
                assert_eq!(
                    row[2].parse::<u64>().unwrap(),
                    item["frame"].as_u64().unwrap()
                );
                assert_eq!(
                    row[3].parse::<u64>().unwrap(),
                    item["command"].as_u64().unwrap()
                );
                for k in 0..7 {
                    let a: f64 = row[4 + k].parse().unwrap();
                    let b = item["params"][k].as_f64().unwrap();
                    assert!(
                        (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                        "param {k}: {a} vs {b}"
                    );
                }
                assert_eq!(row[11], "1");
            }
        }
    }
}

#[test]
fn geojson_is_rfc7946_longitude_first_with_closed_counter_clockwise_rings() {
    let report = &reports()[0];
    let f = frame(report);
    let g: Value = serde_json::from_str(&files(report)["mission.geojson"]).unwrap();
    assert_eq!(g["type"], "FeatureCollection");
    assert!(
        g["heading_convention"]
            .as_str()
            .unwrap()
            .contains("clockwise from north")
    );
    let features = g["features"].as_array().unwrap();
    let count = |kind: &str| {
        features
            .iter()
            .filter(|x| x["properties"]["kind"] == kind)
            .count()
    };
    let s = &report.scenario.scenario;
    assert_eq!(count("threat"), s.threats.len());
    assert_eq!(count("path"), report.uavs.len());
    assert_eq!(count("start"), report.uavs.len());
    assert_eq!(count("rendezvous"), report.uavs.len());
    assert_eq!(count("target"), s.targets.len());
    for x in features {
        assert_eq!(x["type"], "Feature");
        let geometry = &x["geometry"];
        match geometry["type"].as_str().unwrap() {
            "Polygon" => {
                let ring = geometry["coordinates"][0].as_array().unwrap();
                assert_eq!(ring.first(), ring.last());
                let area: f64 = ring
                    .windows(2)
                    .map(|w| {
                        let (a, b) = (w[0].as_array().unwrap(), w[1].as_array().unwrap());
                        a[0].as_f64().unwrap() * b[1].as_f64().unwrap()
                            - b[0].as_f64().unwrap() * a[1].as_f64().unwrap()
                    })
                    .sum();
                assert!(area > 0.0, "exterior rings are counter-clockwise");
            }
            "LineString" => {
                let props = &x["properties"];
                let u = report
                    .uavs
                    .iter()
                    .find(|u| u.uav_id == props["uav"])
                    .unwrap();
                assert_eq!(props["arrival_s"], u.arrival_s);
                assert_eq!(props["speed_mps"], u.speed_profile[0].speed_mps);
                assert!(geometry["coordinates"].as_array().unwrap().len() >= 2);
            }
            "Point" => {}
            other => panic!("unexpected geometry {other}"),
        }
    }
    // Longitude first: the first target's Point is [lon, lat].
    let target = features
        .iter()
        .find(|x| x["properties"]["kind"] == "target")
        .unwrap();
    let c = target["geometry"]["coordinates"].as_array().unwrap();
    let (lon, lat) = (c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
    assert!(lon > 136.0 && lat < -30.0, "{lon}, {lat}");
    let back = f.to_local(LatLon {
        lat_deg: lat,
        lon_deg: lon,
    });
    assert!((back.0 - s.targets[0].position_m[0]).abs() < 1e-3);
    assert!((back.1 - s.targets[0].position_m[1]).abs() < 1e-3);
}

#[test]
fn kml_is_well_formed_xml_with_styles_and_the_same_content() {
    let report = &reports()[0];
    let text = &files(report)["mission.kml"];
    let doc = roxmltree::Document::parse(text).unwrap();
    let kml_ns = "http://www.opengis.net/kml/2.2";
    assert_eq!(doc.root_element().tag_name().namespace(), Some(kml_ns));
    let count = |name: &str| doc.descendants().filter(|n| n.has_tag_name(name)).count();
    let s = &report.scenario.scenario;
    let n = report.uavs.len();
    assert_eq!(
        count("Placemark"),
        s.threats.len() + 3 * n + s.targets.len()
    );
    assert_eq!(count("Polygon"), s.threats.len());
    assert_eq!(count("LineString"), n);
    assert_eq!(count("Style"), n + 2);
    // Threats translucent red: PolyStyle colour aabbggrr with alpha below ff, red ff.
    let threat_style = doc
        .descendants()
        .find(|n| n.has_tag_name("Style") && n.attribute("id") == Some("threat"))
        .unwrap();
    let fill = threat_style
        .descendants()
        .find(|n| n.has_tag_name("PolyStyle"))
        .and_then(|p| p.descendants().find(|n| n.has_tag_name("color")))
        .and_then(|c| c.text())
        .unwrap();
    assert!(fill.ends_with("0000ff") && &fill[..2] != "ff", "{fill}");
    // One colour per UAV.
    let mut colours: Vec<&str> = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("Style") && n.attribute("id").is_some_and(|i| i.starts_with("uav-"))
        })
        .filter_map(|s| {
            s.descendants()
                .find(|n| n.has_tag_name("color"))
                .and_then(|c| c.text())
        })
        .collect();
    colours.sort_unstable();
    colours.dedup();
    assert_eq!(colours.len(), n);
}

#[test]
fn xml_text_is_escaped() {
    assert_eq!(
        xml_escape("a<b & \"c\" 'd'>"),
        "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;"
    );
    let mut report = reports()[0].clone();
    report.scenario.scenario.name = "<Alpha & Omega>".to_owned();
    let kml = export_files(&report, &[ExportFormat::Kml])
        .unwrap()
        .remove(0)
        .contents;
    let doc = roxmltree::Document::parse(&kml).unwrap();
    let name = doc.descendants().find(|n| n.has_tag_name("name")).unwrap();
    assert_eq!(name.text(), Some("<Alpha & Omega>"));
}

#[test]
fn a_report_without_an_origin_says_so() {
    let mut report = reports()[0].clone();
    report.scenario.scenario.origin = None;
    assert!(matches!(
        export_files(&report, &ExportFormat::ALL),
        Err(ExportError::NoOrigin)
    ));
}

#[test]
fn a_speed_change_is_a_waypoint_then_do_change_speed() {
    let mut report = reports()[0].clone();
    let u = &mut report.uavs[0];
    let (v, t) = (u.speed_profile[0].speed_mps, u.arrival_s);
    // Half the flight at v, then at 0.8 v (a hand-made profile; the pipeline flies one speed).
    u.speed_profile = vec![
        SpeedSection {
            from_s: 0.0,
            to_s: t / 2.0,
            speed_mps: v,
        },
        SpeedSection {
            from_s: t / 2.0,
            to_s: t,
            speed_mps: 0.8 * v,
        },
    ];
    let m = mission::uav_mission(&report, &report.uavs[0]);
    let changes: Vec<usize> = (0..m.items.len())
        .filter(|&i| m.items[i].command == DO_CHANGE_SPEED)
        .collect();
    assert_eq!(changes.len(), 2);
    assert_eq!(m.items[changes[1]].params[1], 0.8 * v);
    let before = m.items[changes[1] - 1].position.unwrap();
    let prims: Vec<Primitive> = report.uavs[0].path.iter().map(|p| p.primitive()).collect();
    let total: f64 = prims.iter().map(Primitive::length_m).sum();
    // The change is where the UAV is at t / 2: arc length v t / 2.
    let mut s = v * t / 2.0;
    let at = prims
        .iter()
        .find_map(|p| {
            if s <= p.length_m() {
                Some(p.point_at(s))
            } else {
                s -= p.length_m();
                None
            }
        })
        .unwrap();
    assert!(v * t / 2.0 < total);
    assert!(before.distance(at) < 1e-6, "{before:?} vs {at:?}");
}

#[test]
fn compass_degrees_are_clockwise_from_north() {
    assert_eq!(compass_deg(0.0), 90.0);
    assert!((compass_deg(std::f64::consts::FRAC_PI_2)).abs() < 1e-12);
    assert!((compass_deg(std::f64::consts::PI) - 270.0).abs() < 1e-12);
    assert!((compass_deg(-std::f64::consts::FRAC_PI_2) - 180.0).abs() < 1e-12);
}

#[test]
fn a_compass_heading_in_a_scenario_is_counter_clockwise_from_east_inside() {
    let text = std::fs::read_to_string(fixtures_dir().join("scenarios/paper-sead.ron")).unwrap();
    let compass = text
        .replacen("heading_deg: 105.0", "heading_compass_deg: -15.0", 1)
        .replacen(
            "attack_heading_deg: 15.0",
            "attack_heading_compass_deg: 75.0",
            1,
        );
    let a = sead_sim::scenario::parse_str(&text, "a.ron")
        .unwrap()
        .validate()
        .unwrap();
    let b = sead_sim::scenario::parse_str(&compass, "b.ron")
        .unwrap()
        .validate()
        .unwrap();
    let (ua, ub) = (a.uav("U1").unwrap(), b.uav("U1").unwrap());
    assert!((ua.start.heading_rad - ub.start.heading_rad).abs() < 1e-12);
    assert!((ua.goal.heading_rad - ub.goal.heading_rad).abs() < 1e-12);
}
