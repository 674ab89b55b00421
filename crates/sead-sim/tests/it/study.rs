//! Studies: sharding does not change a record, a killed shard resumes cleanly, and merge
//! names what is missing or truncated.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use sead_sim::scenario::PlannerSettings;
use sead_sim::study::runs::load_scenarios;
use sead_sim::study::{
    GenerateOptions, RunList, RunRecord, RunSettings, Shard, StudyError, generate_scenario,
    merge_dir, run_shard, scenario_ron, write_study,
};

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("sead-it/study")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `count` small generated scenarios (cheap planner budgets) in `dir/scenarios`.
fn scenarios(dir: &Path, count: usize, population: u32) -> PathBuf {
    let out = dir.join("scenarios");
    std::fs::create_dir_all(&out).unwrap();
    let options = GenerateOptions {
        seed: 11,
        uavs: (1, 3),
        threats: (3, 8),
        planner: PlannerSettings {
            population,
            iterations: 15,
            ..PlannerSettings::default()
        },
        ..GenerateOptions::default()
    };
    for k in 0..count {
        let s = generate_scenario(&options, k).unwrap();
        std::fs::write(
            out.join(format!("{}.ron", s.name)),
            scenario_ron(&s).unwrap(),
        )
        .unwrap();
    }
    out
}

fn list(scenario_dir: &Path, seeds: (u64, u64), planners: &[&str]) -> RunList {
    let settings = RunSettings {
        seeds,
        planners: planners.iter().map(|p| (*p).to_owned()).collect(),
        ..RunSettings::default()
    };
    RunList::new(
        load_scenarios(&[scenario_dir.to_path_buf()]).unwrap(),
        settings,
    )
    .unwrap()
}

fn untimed(records: &[RunRecord]) -> Vec<RunRecord> {
    records.iter().map(RunRecord::without_time).collect()
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn three_shards_merged_equal_the_unsharded_study_record_for_record() {
    let dir = scratch("shards");
    let list = list(&scenarios(&dir, 4, 20), (0, 1), &["IbatsPpg", "Rrt"]);
    let whole = dir.join("whole");
    in_pool(2, || run_shard(&list, Shard::WHOLE, &whole, &|_| {})).unwrap();
    let sharded = dir.join("sharded");
    for index in 0..3 {
        let shard = Shard::new(index, 3).unwrap();
        // One thread here, two above: the thread count changes nothing either.
        in_pool(1, || run_shard(&list, shard, &sharded, &|_| {})).unwrap();
    }
    let a = merge_dir(&whole, None).unwrap();
    let b = merge_dir(&sharded, Some(3)).unwrap();
    assert_eq!(a.records.len(), list.runs.len());
    assert_eq!(untimed(&a.records), untimed(&b.records));
    write_study(&a, &whole).unwrap();
    write_study(&b, &sharded).unwrap();
    for name in [
        "study.md",
        "study.json",
        "length-boxplot.svg",
        "spread-boxplot.svg",
    ] {
        let x = std::fs::read_to_string(whole.join(name)).unwrap();
        let y = std::fs::read_to_string(sharded.join(name)).unwrap();
        assert_eq!(x, y, "{name}");
    }
    let md = std::fs::read_to_string(sharded.join("study.md")).unwrap();
    assert!(md.contains("| * | IbatsPpg | 8 |"), "{md}");
    // A finished shard is not run again.
    let again = run_shard(&list, Shard::new(1, 3).unwrap(), &sharded, &|_| {}).unwrap();
    assert!(again.already_complete && again.executed_runs == 0);
}

fn problems(result: Result<sead_sim::study::MergedStudy, StudyError>) -> Vec<String> {
    match result {
        Err(StudyError::Incomplete(problems)) => problems,
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("merge accepted an incomplete study"),
    }
}

#[test]
fn merge_names_a_missing_shard_and_a_truncated_file() {
    let dir = scratch("merge-problems");
    let list = list(&scenarios(&dir, 3, 10), (0, 1), &["Rrt"]);
    let out = dir.join("out");
    for index in 0..3 {
        run_shard(&list, Shard::new(index, 3).unwrap(), &out, &|_| {}).unwrap();
    }
    merge_dir(&out, Some(3)).unwrap();
    std::fs::remove_file(out.join("shard-1-of-3.jsonl")).unwrap();
    let truncated = out.join("shard-2-of-3.jsonl");
    let text = std::fs::read_to_string(&truncated).unwrap();
    std::fs::write(&truncated, &text[..text.len() - 10]).unwrap();
    let found = problems(merge_dir(&out, Some(3))).join("\n");
    assert!(found.contains("shard-1-of-3.jsonl is missing"), "{found}");
    assert!(found.contains("shard-2-of-3.jsonl is truncated"), "{found}");
    // A whole line gone (cut at a line end) is caught by the manifest's count.
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    std::fs::write(&truncated, lines[..lines.len() - 1].concat()).unwrap();
    let found = problems(merge_dir(&out, Some(3))).join("\n");
    assert!(
        found.contains("shard-2-of-3.jsonl is truncated: it holds"),
        "{found}"
    );
    // Four expected, three ran.
    std::fs::write(&truncated, &text).unwrap();
    run_shard(&list, Shard::new(1, 3).unwrap(), &out, &|_| {}).unwrap();
    let found = problems(merge_dir(&out, Some(4))).join("\n");
    assert!(
        found.contains("shard-0-of-3.jsonl belongs to a study of 3 shards, not 4"),
        "{found}"
    );
    assert!(found.contains("shard-3-of-4.jsonl is missing"), "{found}");
}

#[cfg(feature = "cli")]
#[test]
fn a_shard_killed_mid_run_resumes_without_duplicates_and_merges_cleanly() {
    let dir = scratch("sigkill");
    let scenario_dir = scenarios(&dir, 6, 60);
    let out = dir.join("out");
    let args = |out: &Path| -> Vec<String> {
        let mut a: Vec<String> = [
            "batch",
            "--seeds",
            "0..8",
            "--planner",
            "IbatsPpg",
            "--shard",
            "1/2",
            "--threads",
            "1",
            "-q",
            "--out",
        ]
        .iter()
        .map(|s| (*s).to_owned())
        .collect();
        a.push(out.display().to_string());
        a.push(scenario_dir.display().to_string());
        a
    };
    let mut child = Command::new(env!("CARGO_BIN_EXE_sead"))
        .args(args(&out))
        .spawn()
        .unwrap();
    let partial = out.join("shard-1-of-2.jsonl.partial");
    let started = Instant::now();
    loop {
        let lines = std::fs::read_to_string(&partial).map_or(0, |t| t.lines().count());
        if lines >= 3 {
            break;
        }
        assert!(
            child.try_wait().unwrap().is_none(),
            "the shard finished before it could be killed"
        );
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "no run finished"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    assert!(
        !out.join("shard-1-of-2.jsonl").exists(),
        "a killed shard looks finished"
    );
    // As if the kill had cut a line short.
    let mut text = std::fs::read_to_string(&partial).unwrap();
    let kept = text.lines().count();
    text.push_str("{\"run\":9,\"scenario_id\":\"gen");
    std::fs::write(&partial, text).unwrap();
    let found = problems(merge_dir(&out, Some(2))).join("\n");
    assert!(
        found.contains("shard-0-of-2.jsonl is missing: shard 0/2 never finished"),
        "{found}"
    );
    assert!(
        found.contains("shard-1-of-2.jsonl is missing: shard 1/2 is unfinished"),
        "{found}"
    );

    let rerun = Command::new(env!("CARGO_BIN_EXE_sead"))
        .args(args(&out))
        .output()
        .unwrap();
    assert!(
        rerun.status.success(),
        "{}",
        String::from_utf8_lossy(&rerun.stderr)
    );
    let manifest = std::fs::read_to_string(out.join("shard-1-of-2.manifest.json")).unwrap();
    assert!(
        manifest.contains(&format!("\"resumed_runs\": {kept}")),
        "{manifest}"
    );
    assert!(!partial.exists());
    let mut other = args(&out);
    other[6] = "0/2".to_owned();
    let shard0 = Command::new(env!("CARGO_BIN_EXE_sead"))
        .args(other)
        .output()
        .unwrap();
    assert!(shard0.status.success());
    let merged = merge_dir(&out, Some(2)).unwrap();

    let settings = RunSettings {
        seeds: (0, 7),
        planners: vec!["IbatsPpg".to_owned()],
        ..RunSettings::default()
    };
    let list = RunList::new(load_scenarios(&[scenario_dir]).unwrap(), settings).unwrap();
    assert_eq!(merged.manifests[0].run_list_sha256, list.sha256);
    let reference = dir.join("reference");
    run_shard(&list, Shard::WHOLE, &reference, &|_| {}).unwrap();
    let reference = merge_dir(&reference, None).unwrap();
    assert_eq!(untimed(&merged.records), untimed(&reference.records));
}

/// Every scenario of `fixtures/study/` (generated study scenarios that once failed, with the
/// failing run's seed as `planner.seed`) plans and verifies, every UAV: each fixture's
/// description says what used to fail.
#[test]
fn study_fixtures_that_once_failed_plan_and_verify() {
    use sead_sim::pipeline::{PipelineOptions, plan_mission};
    let dir = crate::fixtures_dir().join("study");
    let scenarios = load_scenarios(&[dir]).unwrap();
    assert!(!scenarios.is_empty());
    for s in &scenarios {
        let valid = s.scenario.validate().unwrap();
        let plan = plan_mission(&valid, &PipelineOptions::default()).unwrap();
        let failed: Vec<String> = plan
            .failures
            .iter()
            .map(|f| format!("{}: {}", f.uav_id, f.error))
            .collect();
        assert!(failed.is_empty(), "{}: {failed:?}", s.id);
        assert!(plan.verified(), "{} is not verified", s.id);
    }
}

/// `fixtures/study/separation-arrival-delay.ron` (a study run once not separated): U5 and U7
/// meet almost head-on, U7 sets the ETA and U5 has less time to spare than a holding circle,
/// so the pair is separated only by a later common arrival (40 s, U5 then holds); with
/// `earliest_arrival` the plan keeps the ETA and reports the pair.
#[test]
fn a_pair_inseparable_at_the_eta_is_separated_by_a_later_arrival_unless_forbidden() {
    use sead_sim::pipeline::{PipelineError, PipelineOptions, plan_mission};
    let file = crate::fixtures_dir().join("study/separation-arrival-delay.ron");
    let mut s = sead_sim::scenario::load_file(file).unwrap();
    let plan = plan_mission(&s.validate().unwrap(), &PipelineOptions::default()).unwrap();
    assert!(plan.verified());
    let delay = plan.separation.arrival_delay.clone().unwrap();
    assert_eq!(delay.delay_s, 40.0);
    assert_eq!(delay.pairs, [("U5".to_owned(), "U7".to_owned())]);
    let reference_s = plan.schedule.reference_s;
    assert!((reference_s - delay.earliest_s - 40.0).abs() < 1e-9);
    for u in &plan.schedule.uavs {
        assert!((u.arrival_s - reference_s).abs() < 1e-6, "{}", u.uav_id);
    }
    assert!(
        plan.separation
            .resolved
            .iter()
            .any(|r| r.changed_uav == "U5" && r.action().contains("holds")),
        "{:?}",
        plan.separation.resolved
    );
    s.earliest_arrival = true;
    let plan = plan_mission(&s.validate().unwrap(), &PipelineOptions::default()).unwrap();
    assert!(!plan.verified() && plan.paths_verified());
    assert!(plan.separation.arrival_delay.is_none());
    assert!((plan.schedule.reference_s - delay.earliest_s).abs() < 1e-12);
    assert!(
        matches!(
            &plan.separation.unresolved[..],
            [PipelineError::NotSeparated { uav_a, uav_b, .. }] if uav_a == "U5" && uav_b == "U7"
        ),
        "{:?}",
        plan.separation.unresolved
    );
}
