//! Size limits on library and tool code, run by `cargo test -p xtask`.
//!
//! Code that has grown too big hides knowledge in the wrong place, so the workspace holds
//! itself to two limits outside tests:
//!
//! - no function over [`MAX_FUNCTION_LINES`] lines (from its `fn` line to its closing brace);
//! - no source file over [`MAX_FILE_LINES`] lines, counting up to the file's
//!   `#[cfg(test)]` module (unit tests beside the code do not count).
//!
//! Files under a `tests/` directory are tests and are not checked. The function measure
//! relies on rustfmt's layout (CI checks it first): a function's closing brace is the
//! first later line that is `}` at the indentation of its `fn` line.

use std::path::{Path, PathBuf};

/// Longest allowed function, lines.
const MAX_FUNCTION_LINES: usize = 150;
/// Longest allowed source file outside its unit tests, lines.
const MAX_FILE_LINES: usize = 800;

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every `.rs` file under `dir`, skipping `target` and `tests` directories.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if path.is_dir() {
            if name != "target" && name != "tests" && name != ".git" {
                rust_files(&path, out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The lines of `text` before its unit-test module.
fn code_lines(text: &str) -> Vec<&str> {
    text.lines()
        .take_while(|l| l.trim() != "#[cfg(test)]")
        .collect()
}

/// Whether `line` starts a function item (`fn`, with any visibility and qualifiers).
fn starts_function(line: &str) -> bool {
    let mut rest = line.trim_start();
    for prefix in [
        "pub(crate) ",
        "pub(super) ",
        "pub ",
        "const ",
        "async ",
        "unsafe ",
    ] {
        rest = rest.strip_prefix(prefix).unwrap_or(rest);
    }
    rest.starts_with("fn ")
}

/// `(name line, length in lines)` of every function in `lines` longer than the limit.
fn long_functions(lines: &[&str]) -> Vec<(usize, usize)> {
    let mut found = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        if !starts_function(line) || line.trim_end().ends_with(';') {
            continue;
        }
        let indent = line.len() - line.trim_start().len();
        let close = format!("{}}}", " ".repeat(indent));
        // A one-line body (`fn f() {}`) or a signature ending in `{ .. }` on one line.
        if line.trim_end().ends_with('}') {
            continue;
        }
        if let Some(end) = lines[i + 1..].iter().position(|l| l.trim_end() == close) {
            let length = end + 2;
            if length > MAX_FUNCTION_LINES {
                found.push((i + 1, length));
            }
        }
    }
    found
}

#[test]
fn no_function_or_file_outside_tests_is_too_long() {
    let root = workspace_root();
    let mut files = Vec::new();
    rust_files(&root.join("crates"), &mut files);
    rust_files(&root.join("xtask"), &mut files);
    files.sort();
    assert!(files.len() > 20, "found only {} source files", files.len());
    let mut problems = Vec::new();
    for file in &files {
        let Ok(text) = std::fs::read_to_string(file) else {
            continue;
        };
        let rel = file
            .strip_prefix(&root)
            .unwrap_or(file)
            .display()
            .to_string();
        let lines = code_lines(&text);
        if lines.len() > MAX_FILE_LINES {
            problems.push(format!(
                "{rel}: {} lines before its tests (limit {MAX_FILE_LINES})",
                lines.len()
            ));
        }
        for (line, length) in long_functions(&lines) {
            problems.push(format!(
                "{rel}:{line}: function of {length} lines (limit {MAX_FUNCTION_LINES})"
            ));
        }
    }
    assert!(problems.is_empty(), "too long:\n{}", problems.join("\n"));
}

#[test]
fn the_function_measure_counts_from_fn_to_its_closing_brace() {
    let mut text = String::from("impl X {\n    pub fn long(&self) {\n");
    for _ in 0..MAX_FUNCTION_LINES {
        text.push_str("        step();\n");
    }
    text.push_str("    }\n\n    fn short() {\n        one();\n    }\n}\n");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(long_functions(&lines), vec![(2, MAX_FUNCTION_LINES + 2)]);
    let trimmed: Vec<&str> = lines[..2].iter().chain(&lines[4..]).copied().collect();
    assert!(long_functions(&trimmed).is_empty());
    assert!(starts_function("    pub(crate) const fn f() {"));
    assert!(!starts_function("    let f = fn_pointer;"));
}
