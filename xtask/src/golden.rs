//! `cargo xtask golden [--bless]`: holds refactors to the outputs users and the paper see.
//!
//! Runs the default `sead plan` and every paper reproduction, removes what depends on the
//! clock (wall times), and compares the rest byte for byte with `fixtures/golden/`. A change
//! that is meant to alter an output updates the files with `--bless` in the same commit and
//! says why; any other difference fails.
//!
//! The outputs are produced by the real commands (the `sead` binary and this xtask as
//! subprocesses), so what is held is exactly what a user runs.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, bail};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Rewrite the golden files from the current outputs instead of comparing.
    #[arg(long)]
    pub bless: bool,
}

/// One held output: its file name under `fixtures/golden/` and its normalised text.
struct Output {
    name: &'static str,
    text: String,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Runs `program args` in the workspace root and returns its stdout; fails on a non-zero exit.
fn stdout_of(program: &Path, args: &[&str]) -> anyhow::Result<String> {
    stdout_in(&workspace_root(), program, args)
}

/// [`stdout_of`] with `dir` as the working directory.
fn stdout_in(dir: &Path, program: &Path, args: &[&str]) -> anyhow::Result<String> {
    let out = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .with_context(|| format!("could not start {}", program.display()))?;
    if !out.status.success() {
        bail!(
            "`{} {}` failed ({}):\n{}",
            program.display(),
            args.join(" "),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
    }
    String::from_utf8(out.stdout).context("output is not UTF-8")
}

/// Builds the `sead` binary in the profile this xtask runs in and returns its path.
pub(crate) fn sead_binary() -> anyhow::Result<PathBuf> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let mut args = vec!["build", "--quiet", "-p", "sead-sim", "--bin", "sead"];
    if !cfg!(debug_assertions) {
        args.push("--release");
    }
    let status = Command::new(&cargo)
        .args(&args)
        .current_dir(workspace_root())
        .status()
        .with_context(|| format!("could not start {cargo}"))?;
    if !status.success() {
        bail!("building sead failed ({status})");
    }
    // The sead binary lands next to this xtask binary (same target dir and profile).
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("the xtask binary has no directory")?;
    Ok(dir.join(format!("sead{}", std::env::consts::EXE_SUFFIX)))
}

/// Drops the lines that report wall time.
fn without_timing_lines(text: &str, prefixes: &[&str]) -> String {
    text.lines()
        .filter(|l| !prefixes.iter().any(|p| l.starts_with(p)))
        .map(|l| format!("{l}\n"))
        .collect()
}

/// Removes the `time_ms` field (the only clock-dependent one) from every JSON line, as text:
/// a parse and re-print would not keep every float's digits (serde_json's default parser is
/// not round-trip exact), and the rest must stay byte for byte what the task wrote.
fn runs_without_times(jsonl: &str) -> anyhow::Result<String> {
    const KEY: &str = ",\"time_ms\":";
    let mut out = String::with_capacity(jsonl.len());
    for line in jsonl.lines() {
        let start = line
            .find(KEY)
            .with_context(|| format!("a run record without time_ms: {line}"))?;
        let rest = &line[start + KEY.len()..];
        let end = rest
            .find([',', '}'])
            .context("a time_ms field that never ends")?;
        out.push_str(&line[..start]);
        out.push_str(&rest[end..]);
        out.push('\n');
    }
    Ok(out)
}

fn read(path: &Path) -> anyhow::Result<String> {
    std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))
}

/// Produces every held output.
fn outputs() -> anyhow::Result<Vec<Output>> {
    let sead = sead_binary()?;
    let xtask = std::env::current_exe()?;
    let scratch = workspace_root().join("target/golden");
    std::fs::create_dir_all(&scratch)?;
    let dir = |name: &str| -> anyhow::Result<String> {
        let d = scratch.join(name);
        std::fs::create_dir_all(&d)?;
        Ok(d.to_string_lossy().into_owned())
    };

    let mut held = Vec::new();
    // The default `sead plan` writes into ./sead-out/<name>: run it in a scratch directory,
    // so that the printed output directory is the same everywhere.
    let plan_dir = scratch.join("plan");
    let _ = std::fs::remove_dir_all(&plan_dir);
    std::fs::create_dir_all(&plan_dir)?;
    let plan = stdout_in(&plan_dir, &sead, &["plan"])?;
    held.push(Output {
        name: "plan.txt",
        text: without_timing_lines(&plan, &["Planned in"]),
    });
    held.push(Output {
        name: "table2.txt",
        text: stdout_of(&xtask, &["reproduce-table2", "--no-write"])?,
    });
    held.push(Output {
        name: "table8.txt",
        text: stdout_of(&xtask, &["reproduce-table8"])?,
    });

    let maneuvers = dir("maneuvers")?;
    let text = stdout_of(&xtask, &["reproduce-maneuvers", "--out", &maneuvers])?;
    held.push(Output {
        name: "maneuvers.txt",
        text: without_timing_lines(&text, &["wrote "]),
    });
    for fig in ["fig10.svg", "fig11.svg"] {
        held.push(Output {
            name: fig,
            text: read(&Path::new(&maneuvers).join(fig))?,
        });
    }

    let table3 = dir("table3")?;
    stdout_of(&xtask, &["reproduce-table3", "--out", &table3])?;
    held.push(Output {
        name: "table3-runs.jsonl",
        text: runs_without_times(&read(&Path::new(&table3).join("runs.jsonl"))?)?,
    });
    held.push(Output {
        name: "fig12.svg",
        text: read(&Path::new(&table3).join("fig12.svg"))?,
    });
    Ok(held)
}

/// The first line where two texts differ, 1-based, with both lines.
fn first_difference(expected: &str, actual: &str) -> String {
    let mut e = expected.lines();
    let mut a = actual.lines();
    let mut n = 0;
    loop {
        n += 1;
        match (e.next(), a.next()) {
            (Some(x), Some(y)) if x == y => {}
            (None, None) => return "only line endings differ".to_owned(),
            (x, y) => {
                return format!(
                    "line {n}:\n  golden: {}\n  now:    {}",
                    x.unwrap_or("<end of file>"),
                    y.unwrap_or("<end of file>")
                );
            }
        }
    }
}

/// Runs the task.
pub fn run(args: Args) -> anyhow::Result<()> {
    let golden_dir = workspace_root().join("fixtures/golden");
    let held = outputs()?;
    if args.bless {
        std::fs::create_dir_all(&golden_dir)?;
        for o in &held {
            std::fs::write(golden_dir.join(o.name), &o.text)?;
            println!("blessed fixtures/golden/{}", o.name);
        }
        return Ok(());
    }
    let mut failed = Vec::new();
    for o in &held {
        let path = golden_dir.join(o.name);
        let expected = read(&path)?;
        if expected == o.text {
            println!("golden: {} matches", o.name);
        } else {
            println!(
                "golden: {} DIFFERS at {}",
                o.name,
                first_difference(&expected, &o.text)
            );
            failed.push(o.name);
        }
    }
    if !failed.is_empty() {
        bail!(
            "{} golden output(s) changed: {}. If the change is intended, run \
             `cargo xtask golden --bless` and say why in the commit.",
            failed.len(),
            failed.join(", ")
        );
    }
    println!("golden: all {} outputs match", held.len());
    Ok(())
}
