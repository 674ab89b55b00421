//! Every file in `fixtures/invalid/` is rejected, by the library and by `sead check`, with
//! the messages listed in its `.expected` sibling (file, line, column, field path, message).

use std::path::{Path, PathBuf};
#[cfg(feature = "cli")]
use std::process::Command;

use sead_sim::ScenarioError;
use sead_sim::scenario::load_file;

use crate::fixtures_dir;

fn invalid_files() -> Vec<PathBuf> {
    let dir = fixtures_dir().join("invalid");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    files.sort();
    files
}

/// The substrings the error output must contain: every non-empty line of `NAME.expected`
/// not starting with `#`.
fn expected_lines(ron: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(ron.with_extension("expected"))
        .unwrap_or_else(|e| panic!("{}: no .expected file: {e}", ron.display()));
    text.lines()
        .map(str::trim_end)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(str::to_owned)
        .collect()
}

fn has_line_and_column(line: &str) -> bool {
    // `NAME.ron:LINE:COL: ...`
    let Some(rest) = line.split(".ron:").nth(1) else {
        return false;
    };
    let mut parts = rest.splitn(3, ':');
    let l = parts.next().unwrap_or("");
    let c = parts.next().unwrap_or("");
    !l.is_empty()
        && l.chars().all(|ch| ch.is_ascii_digit())
        && !c.is_empty()
        && c.chars().all(|ch| ch.is_ascii_digit())
}

#[test]
fn there_is_one_invalid_fixture_per_kind_of_bad_input() {
    let files = invalid_files();
    assert!(files.len() >= 25, "only {} invalid fixtures", files.len());
    for f in &files {
        let lines = expected_lines(f);
        assert!(!lines.is_empty(), "{}: empty .expected", f.display());
        for l in &lines {
            assert!(
                has_line_and_column(l),
                "{}: expected line lacks file:line:col: {l}",
                f.display()
            );
        }
    }
    // And no stray .expected without its scenario.
    let dir = fixtures_dir().join("invalid");
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|e| e == "expected") {
            assert!(p.with_extension("ron").exists(), "{}: no .ron", p.display());
        }
    }
}

#[test]
fn every_invalid_fixture_is_rejected_by_the_library_with_its_expected_messages() {
    for f in invalid_files() {
        let result = load_file(&f).and_then(|s| s.validate().map_err(ScenarioError::from));
        let err = match result {
            Ok(_) => panic!("{}: accepted", f.display()),
            Err(e) => e,
        };
        let text = err.to_string();
        for l in expected_lines(&f) {
            assert!(
                text.contains(&l),
                "{}: message\n{text}\ndoes not contain\n{l}",
                f.display()
            );
        }
    }
}

#[cfg(feature = "cli")]
#[test]
fn sead_check_exits_non_zero_on_every_invalid_fixture_and_names_line_and_field() {
    for f in invalid_files() {
        let out = Command::new(env!("CARGO_BIN_EXE_sead"))
            .arg("check")
            .arg(&f)
            .env("NO_COLOR", "1")
            .output()
            .unwrap();
        assert!(
            !out.status.success(),
            "{}: sead check succeeded",
            f.display()
        );
        assert_eq!(out.status.code(), Some(1), "{}", f.display());
        let stderr = String::from_utf8_lossy(&out.stderr);
        for l in expected_lines(&f) {
            assert!(
                stderr.contains(&l),
                "{}: stderr\n{stderr}\ndoes not contain\n{l}",
                f.display()
            );
        }
    }
}

#[test]
fn many_problems_are_all_reported_in_file_order() {
    let f = fixtures_dir().join("invalid/many-problems.ron");
    let err = load_file(&f).unwrap().validate().unwrap_err();
    assert_eq!(err.problems.len(), 5, "{err}");
    let lines: Vec<usize> = err
        .problems
        .iter()
        .map(|p| p.location.unwrap().line)
        .collect();
    let mut sorted = lines.clone();
    sorted.sort_unstable();
    assert_eq!(lines, sorted);
}
