//! Paper Sec. 5.4 (Figs. 10-11): r = 0.3 km, (1, 1, pi/2) -> (3, 3, -pi/4).

use core::f64::consts::TAU;

use sead_dubins::{DubinsPath, Word};
use sead_geom::{Primitive, ThreatField};
use sead_rendezvous::paper::{SEC54_DETOUR_M, SEC54_GOAL, SEC54_RADIUS_M, SEC54_START};
use sead_rendezvous::{
    DetourParams, FlightPath, PathChange, insert_detour, insert_loops, paper, rng_from_seed,
};

fn original() -> FlightPath {
    let d = DubinsPath::shortest(SEC54_START, SEC54_GOAL, SEC54_RADIUS_M).unwrap();
    FlightPath::new(d.primitives()).unwrap()
}

#[test]
fn sec54_shortest_is_rsr_3_0328_km() {
    let d = DubinsPath::shortest(SEC54_START, SEC54_GOAL, SEC54_RADIUS_M).unwrap();
    assert_eq!(d.word(), Word::RSR);
    assert!((d.length_m() - 3032.8).abs() < 0.05, "{}", d.length_m());
}

#[test]
fn sec54_one_loop_gives_4_92_km() {
    let path = original();
    let l = insert_loops(
        &path,
        1,
        SEC54_RADIUS_M,
        &ThreatField::new(vec![]),
        10,
        &mut rng_from_seed(3),
    )
    .unwrap();
    assert!((l.added_m(&path) - TAU * 300.0).abs() < 1e-9);
    assert!((l.path.length_m() / 1000.0 - 4.92).abs() < 0.005);
    assert_eq!(l.tries, 1);
}

#[test]
fn sec54_detour_of_0_8_km_gives_3_83_km() {
    let path = original();
    let l = insert_detour(
        &path,
        SEC54_DETOUR_M,
        SEC54_RADIUS_M,
        &ThreatField::new(vec![]),
        &DetourParams::default(),
        &mut rng_from_seed(3),
    )
    .unwrap();
    assert!(
        (l.added_m(&path) - 800.0).abs() < 1e-6,
        "{}",
        l.added_m(&path)
    );
    assert!((l.path.length_m() / 1000.0 - 3.83).abs() < 0.005);
    // The end pose is unchanged (terminal angle constraint).
    let (a, b) = (l.path.end_pose(), path.end_pose());
    assert!(a.position.distance(b.position) < 1e-6);
    assert!(sead_geom::angle::angle_diff(a.heading_rad, b.heading_rad).abs() < 1e-6);
}

#[test]
fn sec54_ellipse_blocks_the_first_detour_and_the_search_retries() {
    let path = original();
    let seed = 3;
    let free = insert_detour(
        &path,
        SEC54_DETOUR_M,
        SEC54_RADIUS_M,
        &ThreatField::new(vec![]),
        &DetourParams::default(),
        &mut rng_from_seed(seed),
    )
    .unwrap();
    let spec = paper::sec54_blocking_ellipse(&path, &free).unwrap();
    let field = ThreatField::from_specs(&[spec], 0.0).unwrap();
    // The original path is clear, the first candidate is not.
    assert!(path.primitives().iter().all(|p| !field.intersects(p)));
    assert!(free.path.primitives().iter().any(|p| field.intersects(p)));
    let l = insert_detour(
        &path,
        SEC54_DETOUR_M,
        SEC54_RADIUS_M,
        &field,
        &DetourParams::default(),
        &mut rng_from_seed(seed),
    )
    .unwrap();
    assert!(
        l.tries >= 2 && l.blocked >= 1,
        "tries {} blocked {}",
        l.tries,
        l.blocked
    );
    assert!((l.added_m(&path) - 800.0).abs() < 1e-6);
    assert_eq!(l.path.exposure_m(&field), 0.0);
    assert!(matches!(l.change, PathChange::Detour { .. }));
    // Circling in the same field also clears it.
    let c = insert_loops(
        &path,
        1,
        SEC54_RADIUS_M,
        &field,
        100,
        &mut rng_from_seed(seed),
    )
    .unwrap();
    assert!(
        c.path
            .primitives()
            .iter()
            .all(|p: &Primitive| !field.intersects(p))
    );
}
