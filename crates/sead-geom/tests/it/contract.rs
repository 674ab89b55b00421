//! The contract suite (`sead_geom::testing`) on all four shapes, segments and arcs, with
//! and without margins.

use proptest::prelude::*;
use sead_geom::testing::{ContractConfig, check_point, check_primitive, check_rigid_motion};
use sead_geom::{Point2, Primitive, Threat, ThreatSpec, Vec2};

use crate::strategies;

fn cfg() -> ContractConfig {
    ContractConfig {
        samples: 1000,
        ..ContractConfig::default()
    }
}

fn run(
    spec: &ThreatSpec,
    margin: f64,
    prim: &Primitive,
    motion: (f64, f64, f64),
) -> Result<(), TestCaseError> {
    let threat = Threat::from_spec_with_margin(spec, margin)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    check_primitive(&threat, prim, &cfg())
        .map_err(|e| TestCaseError::fail(format!("{e} ({spec:?}, margin {margin}, {prim:?})")))?;
    check_rigid_motion(
        spec,
        margin,
        prim,
        Vec2::new(motion.0, motion.1),
        motion.2,
        &cfg(),
    )
    .map_err(|e| TestCaseError::fail(format!("{e} ({spec:?}, margin {margin}, {prim:?})")))?;
    Ok(())
}

fn motion() -> impl Strategy<Value = (f64, f64, f64)> {
    (-1e4..1e4, -1e4..1e4, -4.0..4.0)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn circle_contract(spec in strategies::circle(), m in strategies::margin(), prim in strategies::primitive(), mo in motion()) {
        run(&spec, m, &prim, mo)?;
    }

    #[test]
    fn triangle_contract(spec in strategies::triangle(), m in strategies::margin(), prim in strategies::primitive(), mo in motion()) {
        run(&spec, m, &prim, mo)?;
    }

    #[test]
    fn ellipse_contract(spec in strategies::ellipse(), m in strategies::margin(), prim in strategies::primitive(), mo in motion()) {
        run(&spec, m, &prim, mo)?;
    }

    #[test]
    fn polygon_contract(spec in strategies::polygon(), m in strategies::margin(), prim in strategies::primitive(), mo in motion()) {
        run(&spec, m, &prim, mo)?;
    }

    #[test]
    fn contains_agrees_with_clearance_sign_everywhere(
        spec in prop_oneof![strategies::circle(), strategies::triangle(), strategies::ellipse(), strategies::polygon()],
        m in strategies::margin(),
        pts in prop::collection::vec((-90.0..90.0, -90.0..90.0), 64),
    ) {
        let threat = Threat::from_spec_with_margin(&spec, m).unwrap();
        for (x, y) in pts {
            check_point(&threat, Point2::new(x, y)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        }
    }
}
