//! `cargo xtask ci`: exactly what CI runs.

use std::path::Path;
use std::process::Command;

use anyhow::{Context, bail};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {}

fn cargo(args: &[&str]) -> anyhow::Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    println!("\n==> cargo {}", args.join(" "));
    let status = Command::new(&cargo)
        .args(args)
        .status()
        .with_context(|| format!("could not start {cargo}"))?;
    if !status.success() {
        bail!("`cargo {}` failed ({status})", args.join(" "));
    }
    Ok(())
}

/// Runs the CI steps in order; stops at the first failure.
pub fn run(_args: Args) -> anyhow::Result<()> {
    cargo(&["fmt", "--all", "--check"])?;
    cargo(&[
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ])?;
    cargo(&["test", "--workspace", "--all-targets"])?;
    cargo(&["test", "--workspace", "--doc"])?;
    // Examples are smoke tests: build them all, run each.
    cargo(&["build", "--workspace", "--examples"])?;
    for (package, example) in examples()? {
        cargo(&["run", "--quiet", "-p", &package, "--example", &example])?;
    }
    // Refactors keep behaviour: the user-visible outputs are held byte for byte.
    println!("\n==> golden outputs");
    crate::golden::run(crate::golden::Args { bless: false })?;
    crate::slurm::run(crate::slurm::Args::default())?;
    crate::loaders::run_task(crate::loaders::Args {})?;
    println!("\nci: all steps passed");
    Ok(())
}

/// Every `crates/<package>/examples/<name>.rs`, sorted.
fn examples() -> anyhow::Result<Vec<(String, String)>> {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("../crates");
    let mut found = Vec::new();
    for entry in
        std::fs::read_dir(&crates).with_context(|| format!("reading {}", crates.display()))?
    {
        let dir = entry?.path();
        let Some(package) = dir.file_name().and_then(|n| n.to_str()).map(str::to_owned) else {
            continue;
        };
        let Ok(files) = std::fs::read_dir(dir.join("examples")) else {
            continue;
        };
        for file in files {
            let path = file?.path();
            if path.extension().is_some_and(|e| e == "rs")
                && let Some(stem) = path.file_stem().and_then(|s| s.to_str())
            {
                found.push((package.clone(), stem.to_owned()));
            }
        }
    }
    found.sort();
    Ok(found)
}
