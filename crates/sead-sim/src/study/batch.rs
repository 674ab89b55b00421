//! Running one shard of a study, crash-safely.
//!
//! Files in the output directory, for shard `I` of `N`:
//!
//! - `shard-I-of-N.jsonl.partial`: while the shard runs, one [`RunRecord`] line is appended
//!   (and flushed) as each run finishes. A killed shard leaves only this file.
//! - `shard-I-of-N.manifest.json`: the [`Manifest`], written when every run is done.
//! - `shard-I-of-N.jsonl`: the shard's records in run order, renamed from a temporary file
//!   last of all, so a file of this name is always complete.
//!
//! Rerunning a shard resumes: the partial file's complete lines that belong to this study are
//! kept (a line cut short by a kill, a duplicate or a foreign record is dropped), and only the
//! other runs are run. A finished shard is not rerun.

use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::runs::{RunList, RunRecord, RunSettings, RunSpec, execute_run};
use super::{Shard, StudyError, unix_now_s};

/// The version of the manifest format.
pub const MANIFEST_VERSION: u32 = 1;

/// What a finished shard records about itself.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// [`MANIFEST_VERSION`].
    pub format_version: u32,
    /// The `sead` version that ran the shard.
    pub sead_version: String,
    /// 0-based shard index.
    pub shard_index: usize,
    /// Number of shards.
    pub shard_count: usize,
    /// SHA-256 of the study's run list.
    pub run_list_sha256: String,
    /// The study's shared settings.
    pub settings: RunSettings,
    /// Scenarios in the study.
    pub study_scenarios: usize,
    /// Runs in the study (every shard).
    pub study_runs: usize,
    /// Runs in this shard (the records of its file).
    pub shard_runs: usize,
    /// Records per status, in this shard.
    pub statuses: BTreeMap<String, usize>,
    /// Runs kept from an interrupted earlier execution.
    pub resumed_runs: usize,
    /// Rayon threads of the last execution.
    pub threads: usize,
    /// Start of the last execution, seconds since the Unix epoch.
    pub started_unix_s: f64,
    /// End of the shard, seconds since the Unix epoch.
    pub finished_unix_s: f64,
}

/// The file names of a shard.
#[derive(Clone, Debug)]
pub struct ShardFiles {
    /// `shard-I-of-N.jsonl`.
    pub records: PathBuf,
    /// `shard-I-of-N.jsonl.partial`.
    pub partial: PathBuf,
    /// `shard-I-of-N.manifest.json`.
    pub manifest: PathBuf,
}

impl ShardFiles {
    /// The files of `shard` in `dir`.
    pub fn new(dir: &Path, shard: Shard) -> Self {
        let stem = shard.stem();
        Self {
            records: dir.join(format!("{stem}.jsonl")),
            partial: dir.join(format!("{stem}.jsonl.partial")),
            manifest: dir.join(format!("{stem}.manifest.json")),
        }
    }
}

/// What [`run_shard`] did.
#[derive(Clone, Debug)]
pub struct BatchOutcome {
    /// The shard.
    pub shard: Shard,
    /// Its runs.
    pub shard_runs: usize,
    /// Runs kept from an interrupted execution.
    pub resumed_runs: usize,
    /// Runs run now.
    pub executed_runs: usize,
    /// The shard was already complete: nothing was run.
    pub already_complete: bool,
    /// Its records file.
    pub records: PathBuf,
}

/// What [`run_shard`] tells its observer.
#[derive(Clone, Copy, Debug)]
#[non_exhaustive]
pub enum BatchProgress<'a> {
    /// The shard starts: `resumed` of its `shard_runs` runs are done already.
    Started {
        /// Runs in the shard.
        shard_runs: usize,
        /// Runs kept from an interrupted execution.
        resumed: usize,
    },
    /// A run finished (in any order) and its record is on disk.
    RunDone(&'a RunRecord),
}

/// The runs of `list` in `shard`.
pub fn shard_runs(list: &RunList, shard: Shard) -> Vec<RunSpec> {
    list.runs
        .iter()
        .copied()
        .filter(|r| shard.owns(r.index))
        .collect()
}

/// Writes `text` to `path` through a temporary file, synced, then renamed.
pub(crate) fn write_atomically(path: &Path, text: &str) -> Result<(), StudyError> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    let mut file = File::create(&tmp).map_err(StudyError::io(&tmp))?;
    file.write_all(text.as_bytes())
        .map_err(StudyError::io(&tmp))?;
    file.sync_all().map_err(StudyError::io(&tmp))?;
    std::fs::rename(&tmp, path).map_err(StudyError::io(path))
}

/// The record a partial-file line holds, if it is a complete record of run `spec`.
fn kept_record(line: &str, list: &RunList, shard: Shard) -> Option<RunRecord> {
    let record: RunRecord = serde_json::from_str(line).ok()?;
    let spec = list.runs.get(record.run)?;
    let scenario = &list.scenarios[spec.scenario];
    let matches = shard.owns(record.run)
        && record.scenario_id == scenario.id
        && record.scenario_sha256 == scenario.sha256
        && record.seed == spec.seed
        && record.planner == spec.planner.name();
    matches.then_some(record)
}

/// The complete records of this study in the partial file (none without one), which is
/// rewritten to hold exactly them.
fn resume(
    files: &ShardFiles,
    list: &RunList,
    shard: Shard,
) -> Result<BTreeMap<usize, RunRecord>, StudyError> {
    let mut done = BTreeMap::new();
    let file = match File::open(&files.partial) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(done),
        Err(e) => {
            return Err(StudyError::Io {
                path: files.partial.clone(),
                source: e,
            });
        }
    };
    let mut reader = BufReader::new(file);
    let mut line = String::new();
    loop {
        line.clear();
        let n = reader
            .read_line(&mut line)
            .map_err(StudyError::io(&files.partial))?;
        // A line without its newline was cut short by a kill.
        if n == 0 || !line.ends_with('\n') {
            break;
        }
        if let Some(record) = kept_record(line.trim_end(), list, shard) {
            done.entry(record.run).or_insert(record);
        }
    }
    let mut text = String::new();
    for record in done.values() {
        text.push_str(&record_line(record)?);
    }
    write_atomically(&files.partial, &text)?;
    Ok(done)
}

fn record_line(record: &RunRecord) -> Result<String, StudyError> {
    let mut line =
        serde_json::to_string(record).map_err(|e| StudyError::Serialize(e.to_string()))?;
    line.push('\n');
    Ok(line)
}

/// The manifest of a finished shard in `files`, if it belongs to `list`.
///
/// # Errors
/// [`StudyError::Conflict`] when the directory holds this shard of another study.
fn finished(files: &ShardFiles, list: &RunList) -> Result<Option<Manifest>, StudyError> {
    if !files.records.exists() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&files.manifest).map_err(StudyError::io(&files.manifest))?;
    let manifest: Manifest = serde_json::from_str(&text).map_err(|e| StudyError::Conflict {
        path: files.manifest.clone(),
        reason: format!("unreadable manifest: {e}"),
    })?;
    if manifest.run_list_sha256 != list.sha256 {
        return Err(StudyError::Conflict {
            path: files.records.clone(),
            reason: format!(
                "holds a finished shard of another study (run list {}, this one {}); use another --out",
                manifest.run_list_sha256, list.sha256
            ),
        });
    }
    Ok(Some(manifest))
}

/// Runs every run of `shard` not yet done, in parallel (rayon's current pool), appending each
/// record to the partial file and telling `observer`; then writes the manifest and the
/// records file. See the module documentation for the files.
///
/// # Errors
/// [`StudyError::Io`] when a file cannot be written, [`StudyError::Conflict`] when the
/// directory holds this shard of another study.
pub fn run_shard(
    list: &RunList,
    shard: Shard,
    out_dir: &Path,
    observer: &(dyn Fn(BatchProgress<'_>) + Sync),
) -> Result<BatchOutcome, StudyError> {
    let started_unix_s = unix_now_s();
    std::fs::create_dir_all(out_dir).map_err(StudyError::io(out_dir))?;
    let files = ShardFiles::new(out_dir, shard);
    let specs = shard_runs(list, shard);
    if let Some(manifest) = finished(&files, list)? {
        return Ok(BatchOutcome {
            shard,
            shard_runs: manifest.shard_runs,
            resumed_runs: manifest.shard_runs,
            executed_runs: 0,
            already_complete: true,
            records: files.records,
        });
    }
    let done = resume(&files, list, shard)?;
    let resumed_runs = done.len();
    observer(BatchProgress::Started {
        shard_runs: specs.len(),
        resumed: resumed_runs,
    });
    let todo: Vec<RunSpec> = specs
        .iter()
        .copied()
        .filter(|s| !done.contains_key(&s.index))
        .collect();
    let partial = OpenOptions::new()
        .append(true)
        .create(true)
        .open(&files.partial)
        .map_err(StudyError::io(&files.partial))?;
    let sink = Mutex::new((partial, done));
    todo.par_iter().try_for_each(|&spec| {
        let record = execute_run(list, spec);
        let line = record_line(&record)?;
        let mut guard = sink
            .lock()
            .map_err(|_| StudyError::Serialize("a run panicked".to_owned()))?;
        let (file, records) = &mut *guard;
        // One write per line: a kill leaves at most the last line cut short.
        file.write_all(line.as_bytes())
            .map_err(StudyError::io(&files.partial))?;
        file.flush().map_err(StudyError::io(&files.partial))?;
        observer(BatchProgress::RunDone(&record));
        records.insert(record.run, record);
        Ok::<(), StudyError>(())
    })?;
    let (_, records) = sink
        .into_inner()
        .map_err(|_| StudyError::Serialize("a run panicked".to_owned()))?;
    finish(list, shard, &files, &records, resumed_runs, started_unix_s)?;
    Ok(BatchOutcome {
        shard,
        shard_runs: specs.len(),
        resumed_runs,
        executed_runs: todo.len(),
        already_complete: false,
        records: files.records,
    })
}

/// Writes the manifest, then the records file (renamed last), and removes the partial file.
fn finish(
    list: &RunList,
    shard: Shard,
    files: &ShardFiles,
    records: &BTreeMap<usize, RunRecord>,
    resumed_runs: usize,
    started_unix_s: f64,
) -> Result<(), StudyError> {
    let mut text = String::new();
    let mut statuses = BTreeMap::new();
    for record in records.values() {
        text.push_str(&record_line(record)?);
        *statuses.entry(record.status.name().to_owned()).or_insert(0) += 1;
    }
    let manifest = Manifest {
        format_version: MANIFEST_VERSION,
        sead_version: env!("CARGO_PKG_VERSION").to_owned(),
        shard_index: shard.index,
        shard_count: shard.count,
        run_list_sha256: list.sha256.clone(),
        settings: list.settings.clone(),
        study_scenarios: list.scenarios.len(),
        study_runs: list.runs.len(),
        shard_runs: records.len(),
        statuses,
        resumed_runs,
        threads: rayon::current_num_threads(),
        started_unix_s,
        finished_unix_s: unix_now_s(),
    };
    let json = serde_json::to_string_pretty(&manifest)
        .map_err(|e| StudyError::Serialize(e.to_string()))?;
    write_atomically(&files.manifest, &(json + "\n"))?;
    write_atomically(&files.records, &text)?;
    match std::fs::remove_file(&files.partial) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(StudyError::Io {
            path: files.partial.clone(),
            source: e,
        }),
    }
}
