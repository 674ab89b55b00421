//! `cargo xtask loaders`: sead's exports loaded by the real loaders of operators' tools.
//!
//! Creates a Python virtual environment under `target/loaders-venv` (installing Debian's
//! `python3-venv` with apt-get, as root or through sudo, when `python3 -m venv` is missing),
//! installs the pinned packages of `xtask/py/requirements-loaders.txt` (pymavlink, mavsdk,
//! geojson, fastkml, pymap3d), plans `fixtures/scenarios/paper-sead-geo.ron` and
//! `paper-sead-geo-offsets.ron` into a temporary directory with `sead plan`, then runs
//! `xtask/py/check_exports.py` on both outputs. Every failure to install or start a tool is
//! an error: the task never skips.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, bail};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {}

/// The scenarios planned and checked (in `fixtures/scenarios/`).
const SCENARIOS: [&str; 2] = ["paper-sead-geo.ron", "paper-sead-geo-offsets.ron"];

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| workspace_root().join("target"), PathBuf::from)
}

/// Runs `program args`, its output shown; fails unless it exits 0.
fn run(program: &str, args: &[&str]) -> anyhow::Result<()> {
    println!("  $ {program} {}", args.join(" "));
    let status = Command::new(program)
        .args(args)
        .status()
        .with_context(|| format!("could not start {program}"))?;
    if !status.success() {
        bail!("`{program} {}` failed ({status})", args.join(" "));
    }
    Ok(())
}

/// `program args` exits 0 (quietly).
fn succeeds(program: &str, args: &[&str]) -> bool {
    Command::new(program)
        .args(args)
        .output()
        .is_ok_and(|o| o.status.success())
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
}

/// Installs Debian packages with apt-get, as root or through sudo.
fn apt_install(packages: &[&str]) -> anyhow::Result<()> {
    let mut install = vec!["install", "-y", "--no-install-recommends"];
    install.extend_from_slice(packages);
    if is_root() {
        run("apt-get", &["update"])?;
        run("apt-get", &install)
    } else if succeeds("sudo", &["-n", "true"]) {
        run("sudo", &["-n", "apt-get", "update"])?;
        let mut args = vec!["-n", "apt-get"];
        args.extend(install);
        run("sudo", &args)
    } else {
        bail!(
            "{} must be installed, and this user is neither root nor allowed `sudo -n`",
            packages.join(", ")
        )
    }
}

/// `target/loaders-venv` with the pinned packages installed; returns its python.
fn venv() -> anyhow::Result<PathBuf> {
    let dir = target_dir().join("loaders-venv");
    let python = dir.join("bin/python");
    if !succeeds(&python.to_string_lossy(), &["-c", "import sys"]) {
        if !succeeds("python3", &["-c", "import venv, ensurepip"]) {
            println!("  python3 -m venv is missing: installing python3 and python3-venv");
            apt_install(&["python3", "python3-venv"])?;
        }
        let _ = std::fs::remove_dir_all(&dir);
        run("python3", &["-m", "venv", &dir.to_string_lossy()])
            .context("could not create the virtual environment")?;
    }
    let requirements = workspace_root().join("xtask/py/requirements-loaders.txt");
    run(
        &python.to_string_lossy(),
        &[
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
            &requirements.to_string_lossy(),
        ],
    )
    .context("could not install the loaders from PyPI")?;
    Ok(python)
}

/// Plans each geodetic fixture into `dir/<stem>`; returns those directories.
fn plan_fixtures(sead: &Path, dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let mut outs = Vec::new();
    for name in SCENARIOS {
        let scenario = workspace_root().join("fixtures/scenarios").join(name);
        let out = dir.join(name.trim_end_matches(".ron"));
        let output = Command::new(sead)
            .args(["plan", "-q", "--out"])
            .arg(&out)
            .arg(&scenario)
            .output()
            .with_context(|| format!("could not start {}", sead.display()))?;
        if !output.status.success() {
            bail!(
                "`sead plan {name}` failed ({}):\n{}",
                output.status,
                String::from_utf8_lossy(&output.stderr)
            );
        }
        outs.push(out);
    }
    Ok(outs)
}

/// Runs the task.
pub fn run_task(_args: Args) -> anyhow::Result<()> {
    let started = Instant::now();
    println!("loaders: the Python virtual environment");
    let python = venv()?;
    let installed = started.elapsed().as_secs_f64();
    let sead = crate::golden::sead_binary()?;
    let dir = std::env::temp_dir().join(format!("sead-loaders-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let outs = plan_fixtures(&sead, &dir)?;
    let script = workspace_root().join("xtask/py/check_exports.py");
    let mut args = vec![script.to_string_lossy().into_owned()];
    args.extend(outs.iter().map(|o| o.to_string_lossy().into_owned()));
    let status = Command::new(&python)
        .args(&args)
        .status()
        .with_context(|| format!("could not start {}", python.display()))?;
    let _ = std::fs::remove_dir_all(&dir);
    if !status.success() {
        bail!("a loader rejected an export, or read it differently ({status})");
    }
    println!(
        "loaders: passed in {:.1} s ({installed:.1} s for the virtual environment)",
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
