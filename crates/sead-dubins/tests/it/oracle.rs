//! Oracle: the `dubins_paths` crate (3.x, f64, same conventions: headings counter-clockwise
//! from +x, lengths = normalised parameters times rho) on seeded random queries.

use dubins_paths::PathType;
use dubins_paths::f64::{DubinsPath as Oracle, PosRot};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use sead_dubins::{DubinsPath, Word};
use sead_geom::Pose2;

const BOX_M: f64 = 40_000.0;
const QUERIES: usize = 100_000;
const REL_TOL: f64 = 1e-9;

fn random_query(rng: &mut Pcg64Mcg) -> (Pose2, Pose2, f64) {
    let pose = |rng: &mut Pcg64Mcg| {
        Pose2::new(
            rng.random_range(0.0..BOX_M),
            rng.random_range(0.0..BOX_M),
            rng.random_range(-core::f64::consts::PI..core::f64::consts::PI),
        )
    };
    let a = pose(rng);
    let b = pose(rng);
    (a, b, rng.random_range(300.0..600.0))
}

fn posrot(p: Pose2) -> PosRot {
    PosRot::from_floats(p.position.x, p.position.y, p.heading_rad)
}

fn path_type(w: Word) -> PathType {
    match w {
        Word::LSL => PathType::LSL,
        Word::LSR => PathType::LSR,
        Word::RSL => PathType::RSL,
        Word::RSR => PathType::RSR,
        Word::RLR => PathType::RLR,
        Word::LRL => PathType::LRL,
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= REL_TOL * a.abs().max(b.abs())
}

#[test]
fn shortest_matches_dubins_paths_on_100k_seeded_queries() {
    let mut rng = Pcg64Mcg::seed_from_u64(0x5EAD_D0B1);
    let mut word_ties = 0;
    for i in 0..QUERIES {
        let (a, b, r) = random_query(&mut rng);
        let (word, len) = DubinsPath::shortest_word_and_length(a, b, r).unwrap();
        let theirs = Oracle::shortest_from(posrot(a), posrot(b), r).unwrap();
        assert!(
            close(len, theirs.length()),
            "query {i}: {a:?} {b:?} r {r}: {len} vs {}",
            theirs.length()
        );
        if path_type(word) != theirs.path_type {
            // Accept either word of a tie.
            word_ties += 1;
            assert!(
                close(len, theirs.length()),
                "query {i}: words {word} vs {:?}",
                theirs.path_type
            );
        }
    }
    assert!(word_ties < QUERIES / 1000, "{word_ties} word disagreements");
}

#[test]
fn every_word_matches_dubins_paths_on_near_queries() {
    // Near queries (distance of a few radii) exercise CCC words and tangency boundaries.
    let mut rng = Pcg64Mcg::seed_from_u64(7);
    let mut ccc_seen = 0;
    for i in 0..20_000 {
        let r = rng.random_range(300.0..600.0);
        let a = Pose2::new(0.0, 0.0, rng.random_range(-3.2..3.2));
        let b = Pose2::new(
            rng.random_range(-4.0 * r..4.0 * r),
            rng.random_range(-4.0 * r..4.0 * r),
            rng.random_range(-3.2..3.2),
        );
        for (word, ours) in Word::ALL
            .into_iter()
            .zip(DubinsPath::all_words(a, b, r).unwrap())
        {
            let theirs = Oracle::new(posrot(a), posrot(b), r, path_type(word)).ok();
            match (ours, theirs) {
                (Some(o), Some(t)) => {
                    assert!(
                        close(o.length_m(), t.length()),
                        "query {i} {word}: {} vs {}",
                        o.length_m(),
                        t.length()
                    );
                    if word.is_ccc() {
                        ccc_seen += 1;
                    }
                }
                (None, None) => {}
                (o, t) => panic!("query {i} {word}: existence differs: ours {o:?}, theirs {t:?}"),
            }
        }
    }
    assert!(ccc_seen > 1000, "only {ccc_seen} CCC paths exercised");
}

#[test]
fn shortest_fast_path_equals_full_evaluation() {
    let mut rng = Pcg64Mcg::seed_from_u64(99);
    let check = |a: Pose2, b: Pose2, r: f64| {
        let (word, len) = DubinsPath::shortest_word_and_length(a, b, r).unwrap();
        let full = DubinsPath::shortest_among(a, b, r, &Word::ALL)
            .unwrap()
            .unwrap();
        assert!(
            (len - full.length_m()).abs() <= 1e-12 * len.max(r),
            "{a:?} {b:?} {r}: {len} vs {}",
            full.length_m()
        );
        if word != full.word() {
            let other = DubinsPath::with_word(a, b, r, word).unwrap().unwrap();
            assert!((other.length_m() - full.length_m()).abs() <= 1e-12 * len.max(r));
        }
        let built = DubinsPath::shortest(a, b, r).unwrap();
        assert_eq!(built.word(), word);
    };
    for _ in 0..20_000 {
        let (a, b, r) = random_query(&mut rng);
        check(a, b, r);
    }
    // Near queries, and headings aligned with the tangents (the sector test's boundaries).
    for i in 0..20_000 {
        let r = rng.random_range(300.0..600.0);
        let a = Pose2::new(0.0, 0.0, rng.random_range(-3.2..3.2));
        let mut b = Pose2::new(
            rng.random_range(-4.0 * r..4.0 * r),
            rng.random_range(-4.0 * r..4.0 * r),
            rng.random_range(-3.2..3.2),
        );
        match i % 4 {
            0 => b.heading_rad = a.heading_rad,
            1 => b.position = a.position + a.direction() * rng.random_range(0.0..4.0 * r),
            2 => b.heading_rad = (b.position - a.position).angle(),
            _ => {
                b = Pose2::at(
                    a.position + a.direction() * rng.random_range(0.0..4.0 * r),
                    a.heading_rad,
                )
            }
        }
        check(a, b, r);
    }
}
