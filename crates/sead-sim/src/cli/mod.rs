//! The commands of the `sead` binary: reading scenarios with readable errors, the exit
//! codes, logging, and each subcommand.

pub mod export;
mod plan;
mod snippet;
pub mod study;

use snippet::Excerpt;

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use miette::{LabeledSpan, Report};
use sead_sim::bounds::dubins_bounds;
use sead_sim::error::MAX_REPORTED_PROBLEMS;
use sead_sim::feasibility::{Severity, check_feasibility};
use sead_sim::report::{self, Report as MissionReport};
use sead_sim::run::pictures;
use sead_sim::scenario::{self, PAPER_SEAD_NAME, PAPER_SEAD_RON, Scenario, ValidScenario};
use sead_sim::summary::Summary;
use sead_sim::{Problem, ScenarioError, ValidationErrors, outputs};

use crate::Command;

/// Why a command stopped; each has its exit code (listed in `--help`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The scenario is invalid (1).
    Invalid,
    /// A file could not be read or written (2).
    Io,
    /// No feasible plan (3).
    Infeasible,
    /// Planned, but a verification check failed (4).
    Verification,
}

impl Failure {
    fn exit_code(self) -> ExitCode {
        ExitCode::from(match self {
            Failure::Invalid => 1,
            Failure::Io => 2,
            Failure::Infeasible => 3,
            Failure::Verification => 4,
        })
    }
}

/// The progress bar on screen, if any: log lines are written while it is hidden, so that a
/// `-v` line never lands in the middle of the bar.
static ACTIVE_BAR: std::sync::Mutex<Option<indicatif::ProgressBar>> = std::sync::Mutex::new(None);

/// Makes `bar` the bar that log lines suspend (`None` when it is gone).
pub(crate) fn set_active_bar(bar: Option<indicatif::ProgressBar>) {
    if let Ok(mut active) = ACTIVE_BAR.lock() {
        *active = bar;
    }
}

/// One formatted log event, collected and written to stderr in one piece when dropped
/// (with the progress bar hidden meanwhile).
struct LogLine(Vec<u8>);

impl std::io::Write for LogLine {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.extend_from_slice(buf);
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl Drop for LogLine {
    fn drop(&mut self) {
        use std::io::Write as _;
        // Clone the bar out of the lock so that writing does not hold it.
        let bar = ACTIVE_BAR.lock().ok().and_then(|active| active.clone());
        let write = || {
            let _ = std::io::stderr().write_all(&self.0);
        };
        match bar {
            Some(bar) => bar.suspend(write),
            None => write(),
        }
    }
}

/// Sets up `tracing` on stderr: errors only with `-q`, warnings by default, then stages and
/// UAVs (`-v`) and debugging detail (`-vv`).
pub fn init_logging(quiet: bool, verbose: u8) {
    let level = match (quiet, verbose) {
        (true, _) => tracing::Level::ERROR,
        (false, 0) => tracing::Level::WARN,
        (false, 1) => tracing::Level::INFO,
        (false, _) => tracing::Level::DEBUG,
    };
    let _ = tracing_subscriber::fmt()
        .with_max_level(level)
        .with_writer(|| LogLine(Vec::new()))
        .with_target(false)
        .without_time()
        .try_init();
}

/// Runs `command`; `quiet` silences everything but errors.
pub fn run(command: Command, quiet: bool) -> ExitCode {
    let result = match command {
        Command::Check { file } => check(&file, quiet),
        Command::Schema { report } => {
            if report {
                print!("{}", report::json_schema());
            } else {
                println!("{}", scenario::json_schema());
            }
            Ok(())
        }
        Command::Plan(args) => plan::plan(&args, quiet),
        Command::Render { report, out } => render(&report, out.as_deref(), quiet),
        Command::Bounds { file } => bounds(file.as_deref()),
        Command::Generate(args) => study::generate(&args, quiet),
        Command::Batch(args) => study::batch(&args, quiet),
        Command::Merge(args) => study::merge(&args, quiet),
        Command::Export {
            report,
            format,
            out,
        } => export::export(&report, &format, out.as_deref(), quiet),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.exit_code(),
    }
}

fn check(file: &Path, quiet: bool) -> Result<(), Failure> {
    let source = read_source(Some(file))?;
    let valid = source.parse().and_then(|s| source.validate(&s))?;
    let started = std::time::Instant::now();
    let feasibility = check_feasibility(&valid);
    let elapsed_ms = started.elapsed().as_secs_f64() * 1e3;
    for finding in &feasibility.findings {
        if !quiet || finding.severity == Severity::Error {
            eprintln!("{}", finding.text(&valid));
        }
    }
    if !feasibility.is_feasible() {
        eprintln!(
            "error: {} is valid but infeasible: {} error{} found in {elapsed_ms:.2} ms",
            valid.origin_name(),
            feasibility.errors().count(),
            if feasibility.errors().count() == 1 {
                ""
            } else {
                "s"
            }
        );
        return Err(Failure::Infeasible);
    }
    if !quiet {
        print!("{}", Summary(&valid));
        println!(
            "ok: {} is valid; feasibility checked (reachability, turn clearance, timing): {} warning{}",
            valid.origin_name(),
            feasibility.warnings().count(),
            if feasibility.warnings().count() == 1 {
                ""
            } else {
                "s"
            }
        );
    }
    Ok(())
}

fn bounds(file: Option<&Path>) -> Result<(), Failure> {
    let source = read_source(file)?;
    let valid = source.parse().and_then(|s| source.validate(&s))?;
    match dubins_bounds(&valid) {
        Ok(p) => {
            print!("{p}");
            Ok(())
        }
        Err(e) => {
            error(&format!("no Dubins bound: {e}"));
            Err(Failure::Infeasible)
        }
    }
}

/// Reads the report at `report_path` (exit 2 when unreadable, 1 when it is not a report),
/// with the name it is called by in messages.
pub(crate) fn read_report(report_path: &Path) -> Result<(String, MissionReport), Failure> {
    let name = report_path.display().to_string();
    let text = std::fs::read_to_string(report_path).map_err(|e| {
        error(&format!("cannot read the report {name}: {e}"));
        Failure::Io
    })?;
    let report = MissionReport::from_json(&text).map_err(|e| {
        error(&format!("{name}: {e}"));
        Failure::Invalid
    })?;
    Ok((name, report))
}

fn render(report_path: &Path, out: Option<&Path>, quiet: bool) -> Result<(), Failure> {
    let (name, report) = read_report(report_path)?;
    let files = pictures(&report).map_err(|e| {
        error(&format!(
            "{name}: the scenario in the report is invalid: {e}"
        ));
        Failure::Invalid
    })?;
    let dir = out.map_or_else(
        || {
            report_path
                .parent()
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
        },
        Path::to_path_buf,
    );
    write_outputs(&dir, &files)?;
    if !quiet {
        println!("{}", wrote_line(&dir, &files));
    }
    Ok(())
}

/// Writes `files` into `dir`, or says why not.
pub fn write_outputs(dir: &Path, files: &[outputs::OutputFile]) -> Result<(), Failure> {
    outputs::write_files(dir, files).map_err(|e| {
        error(&format!("cannot write into {}: {e}", dir.display()));
        Failure::Io
    })
}

/// `Wrote 3 files to DIR: a, b, c`.
pub fn wrote_line(dir: &Path, files: &[outputs::OutputFile]) -> String {
    let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
    format!(
        "Wrote {} file{} to {}: {}",
        files.len(),
        if files.len() == 1 { "" } else { "s" },
        dir.display(),
        names.join(", ")
    )
}

/// Prints `message` as an error on stderr.
pub fn error(message: &str) {
    eprintln!("{:?}", Report::msg(message.to_owned()));
}

/// The text of a scenario and the name it goes by in messages.
pub struct Source {
    /// The text.
    pub text: String,
    /// The file name (or `<embedded>/paper-sead.ron`).
    pub name: String,
    /// The file name without its directory (recorded in the report).
    pub file_name: String,
}

/// Reads the scenario `file`, or the embedded paper scenario without one.
pub fn read_source(file: Option<&Path>) -> Result<Source, Failure> {
    let Some(file) = file else {
        return Ok(Source {
            text: PAPER_SEAD_RON.to_owned(),
            name: PAPER_SEAD_NAME.to_owned(),
            file_name: PAPER_SEAD_NAME.to_owned(),
        });
    };
    let name = file.display().to_string();
    // A file larger than the parser accepts is not read (it could be any size).
    if let Ok(meta) = std::fs::metadata(file)
        && meta.len() > scenario::MAX_SCENARIO_BYTES as u64
    {
        error(&format!(
            "{name}: the scenario is {} bytes long, more than the {} bytes (8 MiB) allowed",
            meta.len(),
            scenario::MAX_SCENARIO_BYTES
        ));
        return Err(Failure::Invalid);
    }
    match std::fs::read_to_string(file) {
        Ok(text) => Ok(Source {
            text,
            file_name: file
                .file_name()
                .map_or_else(|| name.clone(), |n| n.to_string_lossy().into_owned()),
            name,
        }),
        Err(e) => {
            error(&format!("cannot read scenario file {name}: {e}"));
            Err(Failure::Io)
        }
    }
}

impl Source {
    /// Parses the text, printing the problem when it does not parse.
    pub fn parse(&self) -> Result<Scenario, Failure> {
        match scenario::parse_named(&self.text, &self.name) {
            Ok(s) => Ok(s),
            Err(ScenarioError::Parse(problem)) => {
                self.show(&[&problem]);
                Err(Failure::Invalid)
            }
            Err(e) => {
                error(&e.to_string());
                Err(Failure::Invalid)
            }
        }
    }

    /// Validates `scenario`, printing every problem when it is invalid.
    pub fn validate(&self, scenario: &Scenario) -> Result<ValidScenario, Failure> {
        scenario.validate().map_err(|errors| self.invalid(&errors))
    }

    /// Prints every problem of `errors`.
    pub fn invalid(&self, errors: &ValidationErrors) -> Failure {
        let n = errors.problems.len();
        eprintln!(
            "error: {n} problem{} in {}",
            if n == 1 { "" } else { "s" },
            self.name
        );
        self.show(&errors.problems.iter().collect::<Vec<_>>());
        Failure::Invalid
    }

    /// Prints each problem once, the first [`MAX_REPORTED_PROBLEMS`] only (then how many
    /// more): a plain `file:line:col: path: message` line (easy to grep) and a miette
    /// snippet of its line around it ([`snippet::Excerpt`]: the cost of each is bounded).
    fn show(&self, problems: &[&Problem]) {
        for &p in problems.iter().take(MAX_REPORTED_PROBLEMS) {
            eprintln!("{p}");
            let Some(loc) = p.location else { continue };
            let label = if p.field_path.is_empty() {
                "here".to_owned()
            } else {
                p.field_path.clone()
            };
            let (excerpt, span) = Excerpt::around(
                &self.name,
                &self.text,
                (loc.offset, loc.len),
                (loc.line, loc.col),
            );
            let report = miette::miette!(labels = vec![LabeledSpan::at(span, label)], "{}", p.kind)
                .with_source_code(excerpt);
            eprintln!("{report:?}");
        }
        if let Some(more) = problems.len().checked_sub(MAX_REPORTED_PROBLEMS)
            && more > 0
        {
            eprintln!(
                "... and {more} more problem{} in {} (not shown)",
                if more == 1 { "" } else { "s" },
                self.name
            );
        }
    }
}

/// stderr is a terminal (a progress bar is drawn only then).
pub fn stderr_is_terminal() -> bool {
    std::io::stderr().is_terminal()
}
