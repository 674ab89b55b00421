//! Monte-Carlo studies: many scenarios x seeds x planners, run in shards on one machine, a
//! Slurm job array, a Kubernetes indexed Job or GNU parallel, merged into one result table.
//!
//! - [`generate`]: random valid scenarios (`sead generate`).
//! - [`runs`]: the run list of a study (every (scenario, seed, planner) triple, in a fixed
//!   order, with its hash) and one run as a [`RunRecord`]. A run's randomness derives from
//!   the scenario's content hash, the seed and the planner alone, so a record does not depend
//!   on the sharding or the thread count.
//! - [`shard`]: which part of the run list this process runs (`--shard I/N`, Slurm's or
//!   Kubernetes' array index).
//! - [`batch`]: runs a shard in parallel, appending each finished run to a `.partial` file,
//!   renamed when the shard is complete; a killed shard resumes from its finished runs.
//! - [`merge`]: checks that every shard is present and complete and every run there once,
//!   then [`tables`] (success rate with a Wilson interval, length and arrival-spread
//!   statistics per scenario family and planner, time per run) and box plots.
//!
//! The files of a study directory are documented in `docs/scaling.md`.

pub mod batch;
mod boxplot;
pub mod generate;
pub mod merge;
pub mod runs;
pub mod shard;
pub mod tables;

use std::path::PathBuf;

pub use batch::{BatchOutcome, BatchProgress, Manifest, run_shard};
pub use generate::{GenerateOptions, generate_scenario, scenario_ron};
pub use merge::{MergedStudy, merge_dir, write_study};
pub use runs::{RunList, RunRecord, RunSettings, RunStatus, StudyScenario, execute_run};
pub use shard::Shard;

/// Why a study step failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A command-line option is unusable.
    #[error("invalid option {name}: {reason}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// No valid scenario could be drawn.
    #[error("could not generate scenario {index}: {reason}")]
    Generate {
        /// The scenario's index in the generation.
        index: usize,
        /// The last draw's problem.
        reason: String,
    },
    /// A value could not be written as text.
    #[error("cannot serialise: {0}")]
    Serialize(String),
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        #[source]
        source: std::io::Error,
    },
    /// A scenario file could not be read or is invalid.
    #[error("{}: {reason}", path.display())]
    Scenario {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The run list names one run twice (two files with the same scenario).
    #[error("run {0} is listed twice (the same scenario given twice?)")]
    DuplicateRun(String),
    /// The output directory holds files of another study.
    #[error("{}: {reason}", path.display())]
    Conflict {
        /// The file.
        path: PathBuf,
        /// Why it does not fit.
        reason: String,
    },
    /// `merge` found missing, truncated or duplicated shards or runs (each named).
    #[error("the study is incomplete:\n  {}", .0.join("\n  "))]
    Incomplete(Vec<String>),
}

impl StudyError {
    pub(crate) fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> StudyError {
        let path = path.into();
        move |source| StudyError::Io { path, source }
    }
}

/// The family of a scenario, for the study tables: its name without a trailing `-<digits>`
/// (so `gen-d0.10-u3-00017` is in `gen-d0.10-u3`, `paper-sead` in `paper-sead`).
pub fn family_of(name: &str) -> String {
    match name.rsplit_once('-') {
        Some((family, index))
            if !family.is_empty()
                && !index.is_empty()
                && index.bytes().all(|b| b.is_ascii_digit()) =>
        {
            family.to_owned()
        }
        _ => name.to_owned(),
    }
}

/// `A..B` (B excluded), `A..=B` (B included) or `A` as an inclusive pair `(A, B)`.
///
/// # Errors
/// [`StudyError::InvalidOption`] naming `option` for anything else or an empty range.
pub fn parse_range(option: &'static str, text: &str) -> Result<(u64, u64), StudyError> {
    let bad = |reason: String| StudyError::InvalidOption {
        name: option,
        reason,
    };
    let number = |s: &str| {
        s.trim()
            .parse::<u64>()
            .map_err(|e| bad(format!("{s:?} is not a whole number ({e})")))
    };
    let (lo, hi) = if let Some((a, b)) = text.split_once("..=") {
        (number(a)?, number(b)?)
    } else if let Some((a, b)) = text.split_once("..") {
        let (a, b) = (number(a)?, number(b)?);
        if b == 0 {
            return Err(bad(format!("{text} is empty")));
        }
        (a, b - 1)
    } else {
        let a = number(text)?;
        (a, a)
    };
    if lo > hi {
        return Err(bad(format!(
            "{text} is empty (write A..B, B excluded, or A..=B)"
        )));
    }
    Ok((lo, hi))
}

/// Seconds since the Unix epoch, now.
pub(crate) fn unix_now_s() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

/// Lowercase hex SHA-256 of `bytes`.
pub(crate) fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    let mut hex = String::with_capacity(64);
    for byte in Sha256::digest(bytes) {
        hex.push_str(&format!("{byte:02x}"));
    }
    hex
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn families_drop_a_numeric_index() {
        assert_eq!(family_of("gen-d0.10-u3-00017"), "gen-d0.10-u3");
        assert_eq!(family_of("paper-sead"), "paper-sead");
        assert_eq!(family_of("x-"), "x-");
        assert_eq!(family_of("-12"), "-12");
    }

    #[test]
    fn ranges_follow_rust_syntax() {
        assert_eq!(parse_range("--seeds", "0..30").unwrap(), (0, 29));
        assert_eq!(parse_range("--seeds", "2..=4").unwrap(), (2, 4));
        assert_eq!(parse_range("--seeds", "5").unwrap(), (5, 5));
        assert!(parse_range("--seeds", "3..3").is_err());
        assert!(parse_range("--seeds", "a..3").is_err());
    }
}
