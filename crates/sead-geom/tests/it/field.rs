//! The field's broad phase gives the same answers as testing every threat.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use sead_geom::{
    Arc, BVH_MIN_THREATS, Point2, Primitive, Segment, Threat, ThreatField, ThreatSpec,
};

fn random_specs(rng: &mut Pcg64, n: usize, extent: f64) -> Vec<ThreatSpec> {
    (0..n)
        .map(|i| {
            let c = [
                rng.random_range(-extent..extent),
                rng.random_range(-extent..extent),
            ];
            match i % 4 {
                0 => ThreatSpec::Circle {
                    center_m: c,
                    radius_m: rng.random_range(50.0..800.0),
                },
                1 => ThreatSpec::Triangle {
                    center_m: c,
                    side_m: rng.random_range(100.0..1500.0),
                    azimuth_rad: rng.random_range(-3.0..3.0),
                },
                2 => ThreatSpec::Ellipse {
                    center_m: c,
                    semi_minor_m: rng.random_range(50.0..500.0),
                    axis_ratio: rng.random_range(1.1..4.0),
                    azimuth_rad: rng.random_range(-3.0..3.0),
                },
                _ => {
                    let r = rng.random_range(100.0..700.0);
                    ThreatSpec::Polygon {
                        vertices_m: (0..5)
                            .map(|k| {
                                let a = k as f64 * core::f64::consts::TAU / 5.0;
                                [c[0] + r * a.cos(), c[1] + r * 0.7 * a.sin()]
                            })
                            .collect(),
                    }
                }
            }
        })
        .collect()
}

fn random_prim(rng: &mut Pcg64, extent: f64) -> Primitive {
    let p = Point2::new(
        rng.random_range(-extent..extent),
        rng.random_range(-extent..extent),
    );
    if rng.random::<f64>() < 0.5 {
        let q = Point2::new(
            p.x + rng.random_range(-3000.0..3000.0),
            p.y + rng.random_range(-3000.0..3000.0),
        );
        Segment::new(p, q).into()
    } else {
        Arc::new(
            p,
            rng.random_range(200.0..1500.0),
            rng.random_range(-3.0..3.0),
            rng.random_range(-4.0..4.0),
        )
        .into()
    }
}

fn agrees_with_brute_force(n: usize, margin: f64, seed: u64) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let extent = 20_000.0;
    let specs = random_specs(&mut rng, n, extent);
    let field = ThreatField::from_specs(&specs, margin).unwrap();
    let threats: Vec<Threat> = specs
        .iter()
        .map(|s| Threat::from_spec_with_margin(s, margin).unwrap())
        .collect();
    assert_eq!(field.threats(), &threats[..]);
    for _ in 0..60 {
        let p = Point2::new(
            rng.random_range(-extent..extent),
            rng.random_range(-extent..extent),
        );
        let brute = threats.iter().filter(|t| t.contains(p)).count();
        assert_eq!(field.count_containing(p), brute);
        assert_eq!(field.contains(p), brute > 0);
        let cl = threats
            .iter()
            .map(|t| t.clearance_m(p))
            .fold(f64::INFINITY, f64::min);
        assert_eq!(field.clearance_m(p), cl);
        let prim = random_prim(&mut rng, extent);
        let hit: Vec<usize> = (0..n).filter(|&i| threats[i].intersects(&prim)).collect();
        assert_eq!(field.count_intersecting(&prim), hit.len());
        assert_eq!(field.intersects(&prim), !hit.is_empty());
        let hits = field.hits(&prim);
        assert_eq!(hits.iter().map(|h| h.threat_index).collect::<Vec<_>>(), hit);
        for h in &hits {
            let t = &threats[h.threat_index];
            assert_eq!(h.exposure_m, t.exposure_m(&prim));
            assert_eq!(h.clearance_m, t.primitive_clearance_m(&prim));
            assert!(h.clearance_m < 0.0);
        }
        let exposure: f64 = threats.iter().map(|t| t.exposure_m(&prim)).sum();
        assert!((field.exposure_m(&prim) - exposure).abs() <= 1e-9 * (1.0 + exposure));
        let pc = threats
            .iter()
            .map(|t| t.primitive_clearance_m(&prim))
            .fold(f64::INFINITY, f64::min);
        assert_eq!(field.primitive_clearance_m(&prim), pc);
    }
}

#[test]
fn small_field_scan_matches_brute_force() {
    agrees_with_brute_force(BVH_MIN_THREATS / 2, 0.0, 1);
    agrees_with_brute_force(BVH_MIN_THREATS, 25.0, 2);
}

#[test]
fn large_field_bvh_matches_brute_force() {
    agrees_with_brute_force(300, 0.0, 3);
    agrees_with_brute_force(200, 40.0, 4);
}

#[test]
fn empty_field_answers_nothing() {
    let f = ThreatField::new(Vec::new());
    assert!(f.is_empty());
    assert_eq!(f.len(), 0);
    assert_eq!(f.aabb(), None);
    let p = Point2::new(1.0, 2.0);
    assert!(!f.contains(p));
    assert_eq!(f.clearance_m(p), f64::INFINITY);
    let s: Primitive = Segment::new(p, Point2::new(3.0, 4.0)).into();
    assert!(!f.intersects(&s));
    assert_eq!(f.exposure_m(&s), 0.0);
    assert!(f.hits(&s).is_empty());
}

#[test]
fn with_margin_rebuilds_every_threat() {
    let specs = [ThreatSpec::Circle {
        center_m: [0.0, 0.0],
        radius_m: 10.0,
    }];
    let f = ThreatField::from_specs(&specs, 0.0)
        .unwrap()
        .with_margin(5.0)
        .unwrap();
    assert_eq!(f.threats()[0].margin_m(), 5.0);
    assert!(f.contains(Point2::new(14.0, 0.0)));
    let bb = f.aabb().unwrap();
    assert_eq!(bb.max, Point2::new(15.0, 15.0));
}
