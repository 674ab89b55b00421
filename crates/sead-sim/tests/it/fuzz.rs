//! The mutation fuzzer (`sead_sim::fuzz`) in the suite: a fixed number of seeded cases over
//! the fixtures, and every crash it ever found (`fixtures/fuzz/`) replayed.
//!
//! `cargo xtask fuzz --minutes N` runs it for longer. A case taking longer than
//! [`CASE_LIMIT`] is a hang, not a measurement.

use std::time::{Duration, Instant};

use sead_sim::fuzz::{FuzzLimits, fuzz, load_seeds, run_case};
use sead_swarm::rng_from_seed;

use crate::fixtures_dir;

/// Far above what any case takes (a few tens of milliseconds usually).
const CASE_LIMIT: Duration = Duration::from_secs(20);

/// Cases run in the suite.
const CASES: u64 = 1500;

#[test]
fn seeded_mutations_of_the_fixtures_never_panic_and_stay_bounded() {
    let seeds = load_seeds(&fixtures_dir()).unwrap();
    assert!(seeds.len() >= 30, "{} seeds", seeds.len());
    let mut rng = rng_from_seed(13);
    let limits = FuzzLimits {
        max_cases: CASES,
        max_duration: Duration::from_secs(3600),
        case_time_limit: CASE_LIMIT,
    };
    let summary = fuzz(&seeds, &mut rng, limits, &mut |_| {});
    assert_eq!(summary.cases, CASES);
    assert!(
        summary.findings.is_empty(),
        "{summary}\n{:#?}",
        summary.findings
    );
    // The mutations reach every stage.
    assert!(summary.parse_errors > 0 && summary.invalid > 0, "{summary}");
    assert!(summary.verified + summary.unverified > 0, "{summary}");
}

#[test]
fn every_crash_the_fuzzer_found_is_fixed() {
    let dir = fixtures_dir().join("fuzz");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron" || e == "json"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no regression file in {}", dir.display());
    for f in files {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&f).unwrap();
        let started = Instant::now();
        let outcome = run_case(&name, &text);
        assert!(!outcome.is_bug(), "{name}: {outcome:?}");
        assert!(
            started.elapsed() < CASE_LIMIT,
            "{name}: {:?}",
            started.elapsed()
        );
    }
}
