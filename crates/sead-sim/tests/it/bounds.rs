//! The threat-free bounds printed by `sead bounds`.

use sead_sim::bounds::dubins_bounds;
use sead_sim::scenario::paper_sead;

#[test]
fn threat_free_bounds_use_eq19_windows_over_the_dubins_length() {
    let v = paper_sead().unwrap().validate().unwrap();
    let p = dubins_bounds(&v).unwrap();
    assert_eq!(p.legs.len(), 8);
    for (leg, u) in p.legs.iter().zip(v.uavs()) {
        let d =
            (u.goal.position.x - u.start.position.x).hypot(u.goal.position.y - u.start.position.y);
        assert!((leg.distance_m - d).abs() < 1e-9);
        // A Dubins path is never shorter than the straight line, and is no longer than the
        // straight line plus two full turns at r_max.
        let r = u.r_max_m();
        assert!(leg.dubins_m >= d - 1e-9, "{}", leg.uav_id);
        assert!(
            leg.dubins_m <= d + 4.0 * std::f64::consts::PI * r,
            "{}",
            leg.uav_id
        );
        assert!((leg.min_time_s - u.airframe.min_time_s(leg.dubins_m)).abs() < 1e-9);
        assert!((leg.max_time_s - u.airframe.max_time_s(leg.dubins_m)).abs() < 1e-9);
    }
    let eta = p.legs.iter().map(|l| l.min_time_s).fold(0.0, f64::max);
    assert_eq!(p.eta_s, eta);
    // U4 is the slowest even without threats, as in the paper's Table 8.
    let u4 = p.legs.iter().find(|l| l.uav_id == "U4").unwrap();
    assert_eq!(u4.min_time_s, eta);
    // And, as in Table 8, U1 and U3 cannot wait long enough by slowing down.
    let slow: Vec<&str> = p
        .legs
        .iter()
        .filter(|l| !p.speed_controllable().any(|s| s.uav_id == l.uav_id))
        .map(|l| l.uav_id.as_str())
        .collect();
    assert_eq!(slow, ["U1", "U3"]);
}

#[test]
fn bounds_text_lists_every_uav_with_its_times() {
    let v = paper_sead().unwrap().validate().unwrap();
    let text = dubins_bounds(&v).unwrap().to_string();
    for id in ["U1", "U2", "U3", "U4", "U5", "U6", "U7", "U8"] {
        assert!(text.contains(&format!("  {id} ")), "{text}");
    }
    assert!(text.contains("T_min s"));
    assert!(text.contains("common arrival time"));
}
