//! Paper Sec. 3.2, Table 2 (with the LSL / RSR misprint corrected: docs/paper-notes.md,
//! "Erratum 1: Table 2").

use sead_dubins::{DubinsPath, Word};

use crate::table2_query;

/// Corrected Table 2, km, in `Word::ALL` order (docs/paper-notes.md), written out here so
/// that the test does not trust the crate's own constant.
const TABLE2_KM: [(Word, f64); 6] = [
    (Word::LSL, 5.70925),
    (Word::LSR, 3.19621),
    (Word::RSL, 0.75918),
    (Word::RSR, 3.26758),
    (Word::RLR, 4.89482),
    (Word::LRL, 3.63620),
];

#[test]
fn table2_paper_module_constants_agree() {
    assert_eq!(sead_dubins::paper::TABLE2_CORRECT_KM, TABLE2_KM);
    let (start, goal) = sead_dubins::paper::table2_query();
    assert_eq!((start, goal, sead_dubins::paper::RADIUS_M), table2_query());
    // The printed table differs from the correct one exactly in the RSR and LSL rows.
    for (word, printed) in sead_dubins::paper::TABLE2_PRINTED_KM {
        let correct = TABLE2_KM.iter().find(|(w, _)| *w == word).unwrap().1;
        let misprinted = matches!(word, Word::RSR | Word::LSL);
        assert_eq!((printed - correct).abs() > 1e-3, misprinted, "{word}");
    }
}

#[test]
fn table2_all_six_words_match_corrected_values() {
    let (start, goal, r) = table2_query();
    let all = DubinsPath::all_words(start, goal, r).unwrap();
    for ((word, km), path) in TABLE2_KM.iter().zip(all) {
        let path = path.unwrap_or_else(|| panic!("{word} must exist"));
        assert_eq!(path.word(), *word);
        let got = path.length_m() / 1000.0;
        assert!((got - km).abs() < 1e-5, "{word}: {got} km vs {km} km");
    }
}

#[test]
fn table2_rsl_is_shortest() {
    let (start, goal, r) = table2_query();
    let best = DubinsPath::shortest(start, goal, r).unwrap();
    assert_eq!(best.word(), Word::RSL);
    assert!((best.length_m() / 1000.0 - 0.75918).abs() < 1e-5);
    let (word, len) = DubinsPath::shortest_word_and_length(start, goal, r).unwrap();
    assert_eq!(word, Word::RSL);
    assert!((len - best.length_m()).abs() < 1e-9);
}

#[test]
fn table2_paper_misprints_are_not_reproduced() {
    // The paper prints RSR 5.7092 (that is LSL) and LSL 5.7902 (no word has it).
    let (start, goal, r) = table2_query();
    let rsr = DubinsPath::with_word(start, goal, r, Word::RSR)
        .unwrap()
        .unwrap();
    let lsl = DubinsPath::with_word(start, goal, r, Word::LSL)
        .unwrap()
        .unwrap();
    assert!((rsr.length_m() / 1000.0 - 5.7092).abs() > 1.0);
    assert!((lsl.length_m() / 1000.0 - 5.7092).abs() < 1e-4);
    for path in DubinsPath::all_words(start, goal, r)
        .unwrap()
        .into_iter()
        .flatten()
    {
        assert!((path.length_m() / 1000.0 - 5.7902).abs() > 0.05);
    }
}

#[test]
fn table2_agrees_with_dubins_paths_crate() {
    use dubins_paths::PathType;
    use dubins_paths::f64::{DubinsPath as Oracle, PosRot};
    let (start, goal, r) = table2_query();
    let q0 = PosRot::from_floats(start.position.x, start.position.y, start.heading_rad);
    let q1 = PosRot::from_floats(goal.position.x, goal.position.y, goal.heading_rad);
    for ((word, _), pt) in TABLE2_KM.iter().zip(PathType::ALL) {
        let ours = DubinsPath::with_word(start, goal, r, *word)
            .unwrap()
            .unwrap();
        let theirs = Oracle::new(q0, q1, r, pt).unwrap();
        assert!(
            (ours.length_m() - theirs.length()).abs() < 1e-9 * theirs.length(),
            "{word}"
        );
    }
}
