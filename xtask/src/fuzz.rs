//! `cargo xtask fuzz --minutes N`: the seeded mutation fuzzer of `sead_sim::fuzz` over the
//! fixtures, for as long as asked.
//!
//! Every finding (a panic, a broken bound, a case slower than `--case-limit-s`) is written
//! to `target/fuzz-findings/` with its mutations; copy it to `fixtures/fuzz/` once fixed,
//! where the crate's tests replay it. A case that runs past `--hang-s` is written there too
//! by a watchdog, which then stops the run (a hang cannot be interrupted in-process).

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use anyhow::Context;
use sead_sim::fuzz::{Case, FuzzEvent, FuzzLimits, fuzz, load_seeds};
use sead_swarm::rng_from_seed;

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// How long to run, minutes.
    #[arg(long, default_value_t = 1.0)]
    pub minutes: f64,
    /// Seed of the mutation generator (same seed, same cases).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Stop after this many cases (default: no limit but the time).
    #[arg(long)]
    pub cases: Option<u64>,
    /// A case slower than this is a finding, seconds.
    #[arg(long, default_value_t = 20.0)]
    pub case_limit_s: f64,
    /// A case running longer than this is a hang: it is saved and the run stops, seconds.
    #[arg(long, default_value_t = 300.0)]
    pub hang_s: f64,
    /// Print each case's name as it starts and save it as target/fuzz-findings/current.*
    /// (to find a case that exhausts memory and aborts the process).
    #[arg(long)]
    pub verbose: bool,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Writes `case` (and its mutations and outcome, as a sibling `.txt`) into `dir`.
fn save(dir: &Path, case: &Case, what: &str) -> anyhow::Result<PathBuf> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let path = dir.join(&case.name);
    std::fs::write(&path, &case.text)?;
    let mut log = format!("{what}\n");
    for m in &case.mutations {
        log.push_str(&format!("- {m}\n"));
    }
    std::fs::write(path.with_extension("txt"), log)?;
    Ok(path)
}

/// Runs the fuzzer.
///
/// # Errors
/// The fixtures cannot be read, a finding cannot be saved, or there were findings.
pub fn run(args: Args) -> anyhow::Result<()> {
    let root = workspace_root();
    let seeds = load_seeds(&root.join("fixtures")).context("cannot read the fixtures")?;
    let findings_dir = root.join("target/fuzz-findings");
    let current: Arc<Mutex<Option<(Instant, Case)>>> = Arc::new(Mutex::new(None));
    let hang = Duration::from_secs_f64(args.hang_s);
    {
        let current = Arc::clone(&current);
        let dir = findings_dir.clone();
        std::thread::spawn(move || {
            loop {
                std::thread::sleep(Duration::from_secs(1));
                let Ok(guard) = current.lock() else { return };
                if let Some((started, case)) = guard.as_ref()
                    && started.elapsed() > hang
                {
                    let saved = save(&dir, case, "hang");
                    eprintln!("fuzz: {} hangs (> {hang:?}); saved: {saved:?}", case.name);
                    std::process::exit(2);
                }
            }
        });
    }
    let limits = FuzzLimits {
        max_cases: args.cases.unwrap_or(u64::MAX),
        max_duration: Duration::from_secs_f64(args.minutes * 60.0),
        case_time_limit: Duration::from_secs_f64(args.case_limit_s),
    };
    let mut rng = rng_from_seed(args.seed);
    let started = Instant::now();
    let mut last_report = Instant::now();
    let summary = fuzz(&seeds, &mut rng, limits, &mut |event| {
        let (case, outcome, took) = match event {
            FuzzEvent::Started(case) => {
                if args.verbose {
                    eprintln!("fuzz: case {}", case.name);
                    let extension = case.name.rsplit('.').next().unwrap_or("ron");
                    let current = Case {
                        name: format!("current.{extension}"),
                        ..case.clone()
                    };
                    if let Err(e) = save(&findings_dir, &current, "running") {
                        eprintln!("fuzz: cannot save the current case: {e}");
                    }
                }
                if let Ok(mut guard) = current.lock() {
                    *guard = Some((Instant::now(), case.clone()));
                }
                return;
            }
            FuzzEvent::Finished(case, outcome, took) => (case, outcome, took),
        };
        if let Ok(mut guard) = current.lock() {
            *guard = None;
        }
        if outcome.is_bug() || took > limits.case_time_limit {
            let what = format!("{outcome:?} after {:.2} s", took.as_secs_f64());
            match save(&findings_dir, case, &what) {
                Ok(path) => eprintln!("fuzz: finding {what}: {}", path.display()),
                Err(e) => eprintln!("fuzz: finding {what} not saved: {e}"),
            }
        }
        if last_report.elapsed() > Duration::from_secs(30) {
            eprintln!(
                "fuzz: {:.1} min, case {}",
                started.elapsed().as_secs_f64() / 60.0,
                case.name
            );
            last_report = Instant::now();
        }
    });
    println!(
        "fuzz: seed {}, {:.1} min: {summary}",
        args.seed,
        started.elapsed().as_secs_f64() / 60.0
    );
    if summary.findings.is_empty() {
        Ok(())
    } else {
        anyhow::bail!(
            "{} findings, saved in {}",
            summary.findings.len(),
            findings_dir.display()
        )
    }
}
