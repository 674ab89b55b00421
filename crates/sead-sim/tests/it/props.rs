//! Property tests: the span index and the parser never panic, and problem locations point
//! at the offending value in any layout ron writes.

use proptest::prelude::*;
use sead_sim::scenario::{Scenario, SpanIndex, parse_str};

const BASE: &str = r#"(
    name: "prop",
    area: (min_m: (0.0, 0.0), max_m: (10000.0, 10000.0)),
    uavs: [
        (uav_id: "A0", start: (position_m: (100.0, 100.0), heading_deg: 0.0),
         speed_range_mps: (20.0, 30.0), turn_rate_radps: 0.2),
    ],
    targets: [
        (target_id: "T", position_m: (9000.0, 9000.0), attack_radius_m: 5000.0, rendezvous: [
            (uav_id: "A0", position_m: (9000.0, 8000.0), attack_heading_deg: 90.0),
        ]),
    ],
)"#;

/// A valid scenario with `n` UAVs at the given starts and speeds.
fn scenario(starts: &[(f64, f64)], speeds: &[(f64, f64)]) -> Scenario {
    let mut s = parse_str(BASE, "base.ron").unwrap();
    // Every UAV shares one rendezvous point: no separation between them is asked for.
    s.separation_m = Some(0.0);
    let uav = s.uavs[0].clone();
    let rv = s.targets[0].rendezvous[0].clone();
    s.uavs.clear();
    s.targets[0].rendezvous.clear();
    for (i, (&(x, y), &(lo, hi))) in starts.iter().zip(speeds).enumerate() {
        let mut u = uav.clone();
        u.uav_id = format!("A{i}");
        u.start.position_m = [x, y];
        u.speed_range_mps = [lo, hi];
        s.uavs.push(u);
        let mut r = rv.clone();
        r.uav_id = format!("A{i}");
        s.targets[0].rendezvous.push(r);
    }
    s
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn span_index_and_parser_never_panic(text in "[ -~\n]{0,200}") {
        let index = SpanIndex::new(&text);
        let _ = index.nearest("uavs[0].start.position_m");
        if let Ok(s) = parse_str(&text, "fuzz.ron") {
            let _ = s.validate();
        }
    }

    #[test]
    fn mutated_valid_text_never_panics(cut in 0usize..600, insert in "[(),:\\[\\]{}a-z0-9. \n]{0,8}") {
        let mut text = BASE.to_owned();
        let cut = cut.min(text.len());
        text.insert_str(cut, &insert);
        if let Ok(s) = parse_str(&text, "mutated.ron") {
            let _ = s.validate();
        }
    }

    #[test]
    fn a_reversed_speed_range_is_located_at_its_value(
        uavs in prop::collection::vec(((100.0..9900.0f64, 100.0..9900.0f64), (10.0..50.0f64, 1.0..40.0f64)), 1..6),
        pick in any::<prop::sample::Index>(),
        pretty in any::<bool>(),
    ) {
        let starts: Vec<(f64, f64)> = uavs.iter().map(|u| u.0).collect();
        let speeds: Vec<(f64, f64)> = uavs.iter().map(|u| (u.1.0, u.1.0 + u.1.1)).collect();
        let mut s = scenario(&starts, &speeds);
        let k = pick.index(s.uavs.len());
        let [lo, hi] = s.uavs[k].speed_range_mps;
        s.uavs[k].speed_range_mps = [hi, lo];
        let text = if pretty {
            ron::ser::to_string_pretty(&s, ron::ser::PrettyConfig::default()).unwrap()
        } else {
            ron::ser::to_string(&s).unwrap()
        };
        let err = parse_str(&text, "p.ron").unwrap().validate().unwrap_err();
        prop_assert_eq!(err.problems.len(), 1);
        let p = &err.problems[0];
        prop_assert_eq!(&p.field_path, &format!("uavs[{k}].speed_range_mps"));
        let loc = p.location.unwrap();
        let slice = &text[loc.offset..loc.offset + loc.len];
        let value: (f64, f64) = ron::from_str(slice).unwrap();
        prop_assert_eq!(value, (hi, lo));
        // Line and column agree with the byte offset.
        let line_start = text[..loc.offset].rfind('\n').map_or(0, |i| i + 1);
        prop_assert_eq!(loc.line, text[..loc.offset].matches('\n').count() + 1);
        prop_assert_eq!(loc.col, text[line_start..loc.offset].chars().count() + 1);
    }
}
