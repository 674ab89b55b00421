//! `sead merge`: the shards of a study directory checked and put together.
//!
//! Every shard `0..N` must have its records file and manifest, all of one run list; every
//! records file must hold exactly its manifest's count of complete records; every run of the
//! list must be there exactly once, in the shard that owns it; and the run list recomputed
//! from the records must hash to the manifests' hash. Otherwise [`merge_dir`] names every
//! missing, truncated or foreign file and every missing or duplicated run.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::batch::{Manifest, ShardFiles, write_atomically};
use super::runs::{RunRecord, run_list_sha256};
use super::tables::{StudyTables, TimingTable, markdown, timing_markdown};
use super::{Shard, StudyError, boxplot};

/// A complete study.
#[derive(Clone, Debug)]
pub struct MergedStudy {
    /// Every shard's manifest, shard order.
    pub manifests: Vec<Manifest>,
    /// Every run's record, run order.
    pub records: Vec<RunRecord>,
}

/// The shard count and its name of every `shard-I-of-N.*` file in `dir`.
fn shard_files(dir: &Path) -> Result<Vec<(usize, usize, String)>, StudyError> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(StudyError::io(dir))? {
        let name = entry
            .map_err(StudyError::io(dir))?
            .file_name()
            .to_string_lossy()
            .into_owned();
        let Some(rest) = name.strip_prefix("shard-") else {
            continue;
        };
        let Some((i, rest)) = rest.split_once("-of-") else {
            continue;
        };
        let Some((n, _)) = rest.split_once('.') else {
            continue;
        };
        if let (Ok(i), Ok(n)) = (i.parse::<usize>(), n.parse::<usize>()) {
            found.push((i, n, name));
        }
    }
    found.sort();
    Ok(found)
}

/// The shard count: `expect`, else the one every shard file agrees on.
fn shard_count(
    dir: &Path,
    expect: Option<usize>,
    problems: &mut Vec<String>,
) -> Result<Option<usize>, StudyError> {
    let files = shard_files(dir)?;
    let counts: std::collections::BTreeSet<usize> = files.iter().map(|f| f.1).collect();
    if let Some(n) = expect {
        for (_, count, name) in files.iter().filter(|f| f.1 != n) {
            problems.push(format!(
                "{name} belongs to a study of {count} shards, not {n}"
            ));
        }
        return Ok(Some(n));
    }
    match counts.len() {
        0 => {
            problems.push(format!(
                "{} holds no shard file (shard-I-of-N.jsonl)",
                dir.display()
            ));
            Ok(None)
        }
        1 => Ok(counts.first().copied()),
        _ => {
            problems.push(format!(
                "{} holds shards of several shard counts ({:?}); give --expect N",
                dir.display(),
                counts
            ));
            Ok(None)
        }
    }
}

fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Reads shard `shard`'s manifest and records, adding every problem found.
fn read_shard(
    dir: &Path,
    shard: Shard,
    problems: &mut Vec<String>,
) -> Option<(Manifest, Vec<RunRecord>)> {
    let files = ShardFiles::new(dir, shard);
    let records_name = file_name(&files.records);
    let Ok(text) = std::fs::read_to_string(&files.records) else {
        let partial = std::fs::read_to_string(&files.partial).ok();
        problems.push(match partial {
            Some(p) => format!(
                "{records_name} is missing: shard {shard} is unfinished ({} holds {} runs; rerun the shard to resume)",
                file_name(&files.partial),
                p.lines().count()
            ),
            None => format!("{records_name} is missing: shard {shard} never finished"),
        });
        return None;
    };
    let manifest: Manifest = match std::fs::read_to_string(&files.manifest) {
        Err(_) => {
            problems.push(format!("{} is missing", file_name(&files.manifest)));
            return None;
        }
        Ok(m) => match serde_json::from_str(&m) {
            Ok(m) => m,
            Err(e) => {
                problems.push(format!("{} is unreadable: {e}", file_name(&files.manifest)));
                return None;
            }
        },
    };
    let mut records = Vec::new();
    for (k, line) in text.split_inclusive('\n').enumerate() {
        let parsed = line
            .ends_with('\n')
            .then(|| serde_json::from_str::<RunRecord>(line.trim_end()).ok())
            .flatten();
        match parsed {
            Some(r) => records.push(r),
            None => {
                problems.push(format!(
                    "{records_name} is truncated: line {} is not a complete record",
                    k + 1
                ));
                return None;
            }
        }
    }
    if records.len() != manifest.shard_runs {
        problems.push(format!(
            "{records_name} is truncated: it holds {} records, its manifest says {}",
            records.len(),
            manifest.shard_runs
        ));
        return None;
    }
    Some((manifest, records))
}

/// Checks the study in `dir` (of `expect` shards, or as many as its files say).
///
/// # Errors
/// [`StudyError::Incomplete`] naming every problem; [`StudyError::Io`] when `dir` cannot be
/// listed.
pub fn merge_dir(dir: &Path, expect: Option<usize>) -> Result<MergedStudy, StudyError> {
    let mut problems = Vec::new();
    let Some(count) = shard_count(dir, expect, &mut problems)? else {
        return Err(StudyError::Incomplete(problems));
    };
    if count == 0 {
        return Err(StudyError::InvalidOption {
            name: "--expect",
            reason: "must be at least 1".to_owned(),
        });
    }
    let mut manifests = Vec::new();
    let mut by_run: BTreeMap<usize, (RunRecord, usize)> = BTreeMap::new();
    for index in 0..count {
        let shard = Shard { index, count };
        let Some((manifest, records)) = read_shard(dir, shard, &mut problems) else {
            continue;
        };
        for record in records {
            if !shard.owns(record.run) {
                problems.push(format!(
                    "run {} is in {}.jsonl but belongs to shard {}",
                    record.run,
                    shard.stem(),
                    record.run % count
                ));
            }
            if let Some((_, other)) = by_run.get(&record.run) {
                problems.push(format!(
                    "run {} appears twice (shards {other} and {index})",
                    record.run
                ));
                continue;
            }
            by_run.insert(record.run, (record, index));
        }
        manifests.push(manifest);
    }
    if let Some(first) = manifests.first() {
        for m in &manifests[1..] {
            if m.run_list_sha256 != first.run_list_sha256 {
                problems.push(format!(
                    "shard-{}-of-{count} is from another study (run list {}, shard {}'s is {})",
                    m.shard_index, m.run_list_sha256, first.shard_index, first.run_list_sha256
                ));
            }
        }
        if problems.is_empty() {
            check_runs(first, &by_run, &mut problems);
        }
    }
    if !problems.is_empty() {
        return Err(StudyError::Incomplete(problems));
    }
    Ok(MergedStudy {
        manifests,
        records: by_run.into_values().map(|(r, _)| r).collect(),
    })
}

/// Every run `0..study_runs` present and the run list's hash recomputed from the records.
fn check_runs(
    manifest: &Manifest,
    by_run: &BTreeMap<usize, (RunRecord, usize)>,
    problems: &mut Vec<String>,
) {
    let missing: Vec<usize> = (0..manifest.study_runs)
        .filter(|k| !by_run.contains_key(k))
        .collect();
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(10).map(usize::to_string).collect();
        problems.push(format!(
            "{} runs are missing: {}{}",
            missing.len(),
            shown.join(", "),
            if missing.len() > 10 { ", ..." } else { "" }
        ));
        return;
    }
    if let Some(extra) = by_run.keys().find(|&&k| k >= manifest.study_runs) {
        problems.push(format!(
            "run {extra} is beyond the study's {} runs",
            manifest.study_runs
        ));
        return;
    }
    let sha = run_list_sha256(
        &manifest.settings,
        by_run.values().map(|(r, _)| {
            (
                r.run,
                r.scenario_id.as_str(),
                r.scenario_sha256.as_str(),
                r.seed,
                r.planner.as_str(),
            )
        }),
    );
    if sha != manifest.run_list_sha256 {
        problems.push(format!(
            "the records' runs hash to {sha}, not the manifests' run list {}: a record was altered",
            manifest.run_list_sha256
        ));
    }
}

/// The files [`write_study`] writes.
pub const STUDY_FILES: [&str; 7] = [
    "runs.jsonl",
    "study.json",
    "study.md",
    "timing.json",
    "timing.md",
    "length-boxplot.svg",
    "spread-boxplot.svg",
];

/// Writes the merged study into `out`: `runs.jsonl` (every record, run order), the tables
/// (`study.json`, `study.md`: the same whatever the sharding, threads or machine), the time
/// per run (`timing.json`, `timing.md`) and a box plot per planner of the total length and
/// of the arrival spread of the planned runs. Returns the paths written.
///
/// # Errors
/// [`StudyError::Io`] when a file cannot be written.
pub fn write_study(study: &MergedStudy, out: &Path) -> Result<Vec<PathBuf>, StudyError> {
    std::fs::create_dir_all(out).map_err(StudyError::io(out))?;
    let run_list = study
        .manifests
        .first()
        .map(|m| m.run_list_sha256.clone())
        .unwrap_or_default();
    let tables = StudyTables::new(&run_list, &study.records);
    let timing = TimingTable::new(&study.records, &study.manifests);
    let json = |v: &dyn erased::Json| v.pretty();
    let mut runs = String::new();
    for r in &study.records {
        runs.push_str(&serde_json::to_string(r).map_err(|e| StudyError::Serialize(e.to_string()))?);
        runs.push('\n');
    }
    let contents = [
        runs,
        json(&tables)?,
        markdown(&tables),
        json(&timing)?,
        timing_markdown(&timing),
        boxplot::length_svg(&tables),
        boxplot::spread_svg(&tables),
    ];
    let mut written = Vec::new();
    for (name, text) in STUDY_FILES.iter().zip(contents) {
        let path = out.join(name);
        write_atomically(&path, &text)?;
        written.push(path);
    }
    Ok(written)
}

mod erased {
    use super::StudyError;

    /// Pretty JSON of a serialisable value behind a reference.
    pub(super) trait Json {
        fn pretty(&self) -> Result<String, StudyError>;
    }

    impl<T: serde::Serialize> Json for T {
        fn pretty(&self) -> Result<String, StudyError> {
            serde_json::to_string_pretty(self)
                .map(|s| s + "\n")
                .map_err(|e| StudyError::Serialize(e.to_string()))
        }
    }
}
