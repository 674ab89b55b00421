//! Checks on the repository's own files, run by `cargo test -p xtask`.
//!
//! The project must explain itself to someone who has only a clone: no tracked file may point at
//! reading notes or paper copies kept beside the repository. A file fails when it
//!
//! - names one of [`FORBIDDEN`] (the notes file, the shared directory beside the checkout, the
//!   machine's work directory), or
//! - holds a relative path whose leading `..` steps climb above the repository root from the
//!   file's own directory (the most lenient base: a path that escapes from there escapes from
//!   every shallower base too, such as a crate's manifest directory), or
//! - is a symbolic link whose target resolves outside the repository.
//!
//! The files are those `git ls-files` lists (tracked, plus new files not ignored, so a
//! reference is caught before it is committed); binary files are skipped.

use std::path::{Component, Path, PathBuf};
use std::process::Command;

/// References that always lead outside the repository. Spelled in pieces so that this file
/// does not contain them itself.
const FORBIDDEN: [&str; 3] = [
    concat!("NOTES", ".md"),
    concat!("..", "/shared"),
    concat!("/wo", "rk/"),
];

/// Characters that may appear inside a path; a `..` run preceded by one of them continues a
/// longer path (`a/..`, `...`) rather than starting a relative one.
fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | '/' | '~')
}

/// The depth of `dir` below the repository root (`""` is 0, `"a/b"` is 2).
fn depth(dir: &Path) -> usize {
    dir.components()
        .filter(|c| matches!(c, Component::Normal(_)))
        .count()
}

/// Every problem in `text`, the content of the file at `rel_path` (relative to the root), as
/// `(line number from 1, what is wrong)`.
fn problems_in(rel_path: &Path, text: &str) -> Vec<(usize, String)> {
    let base_depth = rel_path.parent().map_or(0, depth);
    let mut found = Vec::new();
    for (index, line) in text.lines().enumerate() {
        for needle in FORBIDDEN {
            if line.contains(needle) {
                found.push((index + 1, format!("refers to `{needle}`")));
            }
        }
        for (start, _) in line.match_indices("../") {
            if line[..start].chars().next_back().is_some_and(is_path_char) {
                continue;
            }
            let ups = line.as_bytes()[start..]
                .chunks(3)
                .take_while(|step| *step == b"../")
                .count();
            if ups > base_depth {
                let path: String = line[start..]
                    .chars()
                    .take_while(|&c| is_path_char(c))
                    .collect();
                found.push((
                    index + 1,
                    format!(
                        "`{path}` leaves the repository ({ups} steps up from depth {base_depth})"
                    ),
                ));
            }
        }
    }
    found
}

/// Whether `target`, a symbolic link's target relative to the link at `rel_path`, stays inside
/// the repository.
fn link_stays_inside(rel_path: &Path, target: &Path) -> bool {
    if target.is_absolute() {
        return false;
    }
    let mut level = rel_path.parent().map_or(0, depth);
    for component in target.components() {
        match component {
            Component::ParentDir if level == 0 => return false,
            Component::ParentDir => level -= 1,
            Component::Normal(_) => level += 1,
            _ => {}
        }
    }
    true
}

fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// The repository's files, relative to `root`: tracked ones and new ones that are not ignored.
fn listed_files(root: &Path) -> Result<Vec<PathBuf>, String> {
    let out = Command::new("git")
        .args([
            "ls-files",
            "-z",
            "--cached",
            "--others",
            "--exclude-standard",
        ])
        .current_dir(root)
        .output()
        .map_err(|e| format!("cannot run git ls-files in {}: {e}", root.display()))?;
    if !out.status.success() {
        return Err(format!(
            "git ls-files failed in {}: {}",
            root.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let mut files: Vec<PathBuf> = out
        .stdout
        .split(|&b| b == 0)
        .filter(|name| !name.is_empty())
        .map(|name| PathBuf::from(String::from_utf8_lossy(name).into_owned()))
        .collect();
    files.sort();
    files.dedup();
    Ok(files)
}

#[test]
fn no_file_refers_to_anything_outside_the_repository() {
    let root = repository_root();
    let files = listed_files(&root).unwrap();
    assert!(
        files.iter().any(|f| f == Path::new("Cargo.toml")),
        "git ls-files in {} did not list Cargo.toml",
        root.display()
    );
    let mut report = Vec::new();
    for rel in &files {
        let full = root.join(rel);
        let Ok(meta) = std::fs::symlink_metadata(&full) else {
            continue; // listed but deleted in the work tree
        };
        if meta.file_type().is_symlink() {
            let target = std::fs::read_link(&full).unwrap();
            if !link_stays_inside(rel, &target) {
                report.push(format!(
                    "{}: symbolic link to {} leaves the repository",
                    rel.display(),
                    target.display()
                ));
            }
            continue; // its target is listed (and checked) itself
        }
        let bytes = std::fs::read(&full).unwrap();
        let Ok(text) = std::str::from_utf8(&bytes) else {
            continue; // binary
        };
        if text.contains('\0') {
            continue; // binary
        }
        for (line, what) in problems_in(rel, text) {
            report.push(format!("{}:{line}: {what}", rel.display()));
        }
    }
    assert!(
        report.is_empty(),
        "files refer to things outside the repository (explain them in docs/paper-notes.md \
         instead):\n{}",
        report.join("\n")
    );
}

#[test]
fn each_kind_of_outside_reference_is_found_with_its_line() {
    let notes = format!("first line\nsee {} here\n", FORBIDDEN[0]);
    assert_eq!(problems_in(Path::new("README.md"), &notes).len(), 1);
    assert_eq!(problems_in(Path::new("README.md"), &notes)[0].0, 2);
    let shared = format!("// read {}/paper/x.txt", FORBIDDEN[1]);
    assert_eq!(problems_in(Path::new("a/b/c.rs"), &shared).len(), 1);
    let absolute = format!("cd {}main", FORBIDDEN[2]);
    assert_eq!(problems_in(Path::new("docs/x.md"), &absolute)[0].0, 1);
    // Two steps up from `docs/` leave the repository; so does one from the root.
    let up2 = format!("[x]({}y.md)", "../".repeat(2));
    assert_eq!(problems_in(Path::new("docs/x.md"), &up2).len(), 1);
    let up1 = format!("include_str!(\"{}other/file\")", "../");
    assert_eq!(problems_in(Path::new("build.rs"), &up1).len(), 1);
    assert!(!link_stays_inside(
        Path::new("fixtures/scenarios/a.ron"),
        Path::new(&format!("{}elsewhere/a.ron", "../".repeat(3)))
    ));
    assert!(!link_stays_inside(
        Path::new("a.ron"),
        Path::new("/etc/a.ron")
    ));
}

#[test]
fn paths_that_stay_inside_are_accepted() {
    let up2 = format!(
        "include_str!(\"{}scenarios/paper-sead.ron\")",
        "../".repeat(2)
    );
    assert!(problems_in(Path::new("crates/sead-sim/src/scenario/mod.rs"), &up2).is_empty());
    let link = "[map](../docs/paper-map.md), a/../../b, .../c, `sead-rendezvous::...::x`";
    assert!(problems_in(Path::new("docs/x.md"), link).is_empty());
    assert!(link_stays_inside(
        Path::new("fixtures/scenarios/paper-sead.ron"),
        Path::new(&format!(
            "{}crates/sead-sim/scenarios/paper-sead.ron",
            "../".repeat(2)
        ))
    ));
}
