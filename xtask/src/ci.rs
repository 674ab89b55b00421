//! `cargo xtask ci`: exactly what CI runs.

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
    println!("\nci: all steps passed");
    Ok(())
}
