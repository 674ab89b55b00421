//! A seeded mutation fuzzer over scenario files: every file, however mangled, is planned or
//! rejected with a message, within bounded time and memory, and never panics.
//!
//! [`mutate`] derives a case from a seed file (a fixture): numbers replaced by extreme
//! values (0, negatives, 4294967295, 1e300, `NaN` text, ...), fields and list elements
//! deleted or duplicated, lists blown up beyond their limits, enum variants swapped, the
//! text truncated, lines deleted, repeated or pushed beyond column 65 535. Text mutations
//! work on the RON or JSON text itself; tree mutations on the scenario as a JSON tree.
//! Every choice comes from the caller's seeded generator, so a run is reproducible.
//!
//! [`run_case`] sends one case through the library's whole path in-process: parse,
//! validate, format the problems, and for a valid scenario plan it with a small planning
//! budget ([`PLAN_BUDGET`]), build the report and every output file. A panic is caught and
//! reported as [`Outcome::Panicked`]; the caller checks the time each case took.
//! `cargo xtask fuzz --minutes N` runs it for longer; the crate's tests run a fixed number
//! of cases and replay every crash ever found (`fixtures/fuzz/`).

use std::fmt::Write as _;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;
use std::time::{Duration, Instant};

use rand::Rng;
use rand::seq::IndexedRandom;
use serde_json::Value;

use crate::run::{RunOptions, plan_run};
use crate::scenario::{PlannerSettings, parse_named};
use crate::trajectory::MAX_SAMPLES_TEAM;
use crate::{ScenarioError, ValidationErrors};

/// A scenario file the fuzzer starts from.
#[derive(Clone, Debug)]
pub struct SeedFile {
    /// Its file name (its extension picks RON or JSON).
    pub name: String,
    /// Its text.
    pub text: String,
}

/// One fuzz case: a mutated file and the mutations that made it.
#[derive(Clone, Debug)]
pub struct Case {
    /// A file name: the seed's name with the case number, same extension.
    pub name: String,
    /// The mutated text.
    pub text: String,
    /// What was done, in order (for the log of a finding).
    pub mutations: Vec<String>,
}

/// How a case ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Rejected by the parser with a message.
    ParseError,
    /// Rejected by validation with every problem.
    Invalid,
    /// Planned; `verified` says whether the plan passed its own verification.
    Planned {
        /// The plan passed every check.
        verified: bool,
    },
    /// Valid, but no plan was found (a typed pipeline error).
    NoPlan,
    /// A panic: a bug. Holds the panic message.
    Panicked(String),
    /// A bound was broken (e.g. more samples than the cap): a bug. Holds what.
    Unbounded(String),
}

impl Outcome {
    /// A panic or a broken bound.
    pub fn is_bug(&self) -> bool {
        matches!(self, Outcome::Panicked(_) | Outcome::Unbounded(_))
    }
}

/// The planning budget of a fuzz case: each count of the planner settings is cut to at
/// most this (after the scenario validated with its own values), so every case is fast.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlanBudget {
    /// Most swarm waypoints.
    pub waypoints: u32,
    /// Most swarm individuals.
    pub population: u32,
    /// Most swarm iterations.
    pub iterations: u32,
    /// Most RRT iterations.
    pub rrt_iterations: u32,
}

/// The budget [`run_case`] plans with.
pub const PLAN_BUDGET: PlanBudget = PlanBudget {
    waypoints: 4,
    population: 8,
    iterations: 6,
    rrt_iterations: 300,
};

/// The seed files of `fixtures`: `scenarios/*.ron`, `scenarios/*.json` and
/// `invalid/*.ron`, sorted by path.
///
/// # Errors
/// A directory or file cannot be read.
pub fn load_seeds(fixtures: &Path) -> std::io::Result<Vec<SeedFile>> {
    let mut paths = Vec::new();
    for (dir, extensions) in [
        ("scenarios", &["ron", "json"][..]),
        ("invalid", &["ron"][..]),
    ] {
        for entry in std::fs::read_dir(fixtures.join(dir))? {
            let path = entry?.path();
            if path
                .extension()
                .is_some_and(|e| extensions.iter().any(|x| e == *x))
            {
                paths.push(path);
            }
        }
    }
    paths.sort();
    paths
        .into_iter()
        .map(|path| {
            Ok(SeedFile {
                name: path
                    .file_name()
                    .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
                text: std::fs::read_to_string(&path)?,
            })
        })
        .collect()
}

/// Numbers a mutation writes in place of another: extremes first (the tree mutations take
/// the first 14), then values at or near the edges of the limits, which validate and
/// reach the planner.
const EXTREME_NUMBERS: [&str; 44] = [
    "0",
    "0.0",
    "-0.0",
    "-1",
    "-1.0",
    "1",
    "2",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "-9223372036854775808",
    "1e300",
    "-1e300",
    "1e-300",
    "NaN",
    "inf",
    "-inf",
    "1e8",
    "1e9",
    "1e12",
    "1e16",
    "1e-9",
    "0.001",
    "65535",
    "86401",
    "720.5",
    "1000000",
    "3.14159",
    "10",
    "1000",
    "86400",
    "720",
    "-720",
    "12.566",
    "-12.566",
    "100000",
    "999999",
    "9999999",
    "-9999999",
    "1.0001",
    "256",
    "64",
    "10000",
    "0.0011",
];

/// Names swapped for one another (enum variants and planner names).
const VARIANTS: [&str; 12] = [
    "Circle",
    "Triangle",
    "Ellipse",
    "Polygon",
    "Simultaneous",
    "Offsets",
    "IbatsPpg",
    "IpsoPpg",
    "Rrt",
    "Berrt",
    "SasRrt",
    "RrtStar",
];

/// One case from `seed`: one to three mutations, text or tree, chosen by `rng`.
pub fn mutate<R: Rng + ?Sized>(seed: &SeedFile, number: u64, rng: &mut R) -> Case {
    let mut text = seed.text.clone();
    let mut mutations = Vec::new();
    let mut json = seed.name.to_ascii_lowercase().ends_with(".json");
    let count = rng.random_range(1..=3);
    for _ in 0..count {
        let what = if rng.random_bool(0.4) {
            tree_mutation(&mut json, &mut text, rng)
        } else {
            None
        };
        let what = what.unwrap_or_else(|| text_mutation(&mut text, rng));
        mutations.push(what);
    }
    let stem = seed
        .name
        .rsplit_once('.')
        .map_or(seed.name.as_str(), |(s, _)| s);
    let extension = if json { "json" } else { "ron" };
    Case {
        name: format!("{stem}-case{number}.{extension}"),
        text,
        mutations,
    }
}

/// A mutation of the text as written.
fn text_mutation<R: Rng + ?Sized>(text: &mut String, rng: &mut R) -> String {
    match rng.random_range(0..9) {
        0..=2 => replace_number(text, rng),
        3 => {
            let at = char_boundary(text, rng.random_range(0..=text.len()));
            text.truncate(at);
            format!("truncated at byte {at}")
        }
        4 => edit_line(text, rng, LineEdit::Delete),
        5 => {
            let times = rng.random_range(2..=1200);
            edit_line(text, rng, LineEdit::Repeat(times))
        }
        6 => {
            let spaces = rng.random_range(65_530..70_000);
            edit_line(text, rng, LineEdit::Pad(spaces))
        }
        7 => swap_variant(text, rng),
        _ => {
            let at = char_boundary(text, rng.random_range(0..=text.len()));
            let c = *[',', ':', '(', ')', '[', ']', '{', '}', '"', '#', 'é']
                .choose(rng)
                .unwrap_or(&',');
            text.insert(at, c);
            format!("inserted {c:?} at byte {at}")
        }
    }
}

/// The largest char boundary of `text` at or before `at`.
fn char_boundary(text: &str, at: usize) -> usize {
    let mut i = at.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// Byte ranges of the number literals of `text`.
fn number_tokens(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts_number = bytes[i].is_ascii_digit()
            || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_word = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts_number && !after_word {
            let start = i;
            i += 1;
            while i < bytes.len()
                && (bytes[i].is_ascii_digit()
                    || matches!(bytes[i], b'.' | b'e' | b'E')
                    || (matches!(bytes[i], b'+' | b'-') && matches!(bytes[i - 1], b'e' | b'E')))
            {
                i += 1;
            }
            tokens.push((start, i));
        } else {
            i += 1;
        }
    }
    tokens
}

fn replace_number<R: Rng + ?Sized>(text: &mut String, rng: &mut R) -> String {
    let tokens = number_tokens(text);
    let Some(&(start, end)) = tokens.choose(rng) else {
        return "no number to replace".to_owned();
    };
    let old = text[start..end].to_owned();
    let new = if rng.random_bool(0.2) {
        // A scaled value: near the original, often just past a limit.
        let v: f64 = old.parse().unwrap_or(1.0);
        let factor = *[0.5, 2.0, 10.0, 1000.0, -1.0, 1e6]
            .choose(rng)
            .unwrap_or(&2.0);
        format!("{:?}", v * factor)
    } else {
        (*EXTREME_NUMBERS.choose(rng).unwrap_or(&"0")).to_owned()
    };
    text.replace_range(start..end, &new);
    format!("number {old} at byte {start} -> {new}")
}

enum LineEdit {
    Delete,
    Repeat(usize),
    Pad(usize),
}

fn edit_line<R: Rng + ?Sized>(text: &mut String, rng: &mut R, edit: LineEdit) -> String {
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    if lines.is_empty() {
        return "no line to edit".to_owned();
    }
    let k = rng.random_range(0..lines.len());
    let mut out = String::with_capacity(text.len());
    let what = match edit {
        LineEdit::Delete => format!("deleted line {}", k + 1),
        LineEdit::Repeat(n) => format!("repeated line {} {n} times", k + 1),
        LineEdit::Pad(n) => format!("padded line {} with {n} spaces", k + 1),
    };
    for (i, line) in lines.iter().enumerate() {
        if i != k {
            out.push_str(line);
            continue;
        }
        match edit {
            LineEdit::Delete => {}
            LineEdit::Repeat(n) => {
                // Repeated on the same line when it has no newline of its own: long lines.
                // Up to a little past the size limit, which is then what is tested.
                let most = (2 * crate::scenario::MAX_SCENARIO_BYTES) / line.len().max(1);
                for _ in 0..n.min(most.max(1)) {
                    out.push_str(line);
                }
            }
            LineEdit::Pad(n) => {
                out.extend(std::iter::repeat_n(' ', n));
                out.push_str(line);
            }
        }
    }
    *text = out;
    what
}

fn swap_variant<R: Rng + ?Sized>(text: &mut String, rng: &mut R) -> String {
    let present: Vec<(usize, &str)> = VARIANTS
        .iter()
        .flat_map(|v| text.match_indices(v).map(|(i, _)| (i, *v)))
        .collect();
    let Some(&(at, old)) = present.choose(rng) else {
        return "no variant to swap".to_owned();
    };
    let new = *VARIANTS.choose(rng).unwrap_or(&"Circle");
    text.replace_range(at..at + old.len(), new);
    format!("variant {old} at byte {at} -> {new}")
}

/// A mutation of the scenario as a JSON tree, written back as JSON (`json` becomes true: a
/// RON text is read as a scenario first); `None` when the text does not parse.
fn tree_mutation<R: Rng + ?Sized>(
    json: &mut bool,
    text: &mut String,
    rng: &mut R,
) -> Option<String> {
    let mut tree: Value = if *json {
        serde_json::from_str(text).ok()?
    } else {
        let scenario = crate::scenario::parse_str(text, "seed.ron").ok()?;
        serde_json::to_value(&scenario).ok()?
    };
    let mut paths = Vec::new();
    collect_paths(&tree, &mut Vec::new(), &mut paths);
    let path = paths.choose(rng)?.clone();
    let node = node_at(&mut tree, &path)?;
    let what = mutate_node(node, rng);
    *text = if rng.random_bool(0.5) {
        serde_json::to_string_pretty(&tree).ok()?
    } else {
        // Everything on one line: long lines, many problems on one line.
        serde_json::to_string(&tree).ok()?
    };
    *json = true;
    Some(format!("tree {}: {what}", path_text(&path)))
}

/// A step into a JSON tree.
#[derive(Clone, Debug)]
enum Step {
    Key(String),
    Index(usize),
}

fn collect_paths(v: &Value, here: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    out.push(here.clone());
    match v {
        Value::Object(map) => {
            for (k, child) in map {
                here.push(Step::Key(k.clone()));
                collect_paths(child, here, out);
                here.pop();
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                here.push(Step::Index(i));
                collect_paths(child, here, out);
                here.pop();
            }
        }
        _ => {}
    }
}

fn node_at<'v>(v: &'v mut Value, path: &[Step]) -> Option<&'v mut Value> {
    let mut node = v;
    for step in path {
        node = match step {
            Step::Key(k) => node.get_mut(k.as_str())?,
            Step::Index(i) => node.get_mut(*i)?,
        };
    }
    Some(node)
}

fn path_text(path: &[Step]) -> String {
    let mut out = String::new();
    for step in path {
        match step {
            Step::Key(k) => {
                let _ = write!(out, ".{k}");
            }
            Step::Index(i) => {
                let _ = write!(out, "[{i}]");
            }
        }
    }
    out
}

fn mutate_node<R: Rng + ?Sized>(node: &mut Value, rng: &mut R) -> String {
    match node {
        Value::Number(_) => {
            let pool = if rng.random_bool(0.5) {
                &EXTREME_NUMBERS[..14]
            } else {
                &EXTREME_NUMBERS[28..]
            };
            let new = *pool.choose(rng).unwrap_or(&"0");
            // NaN and inf are no JSON numbers: they become strings (a type error).
            *node = serde_json::from_str(new).unwrap_or_else(|_| Value::String(new.to_owned()));
            format!("number -> {new}")
        }
        Value::String(s) => {
            let new = *["U1", "", "Tar1", "é", "Circle", "Offsets", "Rrt"]
                .choose(rng)
                .unwrap_or(&"");
            let old = std::mem::replace(s, new.to_owned());
            format!("string {old:?} -> {new:?}")
        }
        Value::Array(items) if !items.is_empty() => {
            let k = rng.random_range(0..items.len());
            match rng.random_range(0..4) {
                0 => {
                    items.remove(k);
                    format!("deleted element {k}")
                }
                1 => {
                    let copy = items[k].clone();
                    items.insert(k, copy);
                    format!("duplicated element {k}")
                }
                2 => {
                    let n = *[300usize, 1100, 3000].choose(rng).unwrap_or(&300);
                    let copy = items[k].clone();
                    items.resize(n, copy);
                    format!("grown to {n} elements")
                }
                _ => {
                    items.clear();
                    "emptied".to_owned()
                }
            }
        }
        Value::Object(map) if !map.is_empty() => {
            let keys: Vec<String> = map.keys().cloned().collect();
            let key = keys[rng.random_range(0..keys.len())].clone();
            if VARIANTS.contains(&key.as_str()) {
                let new = *VARIANTS.choose(rng).unwrap_or(&"Circle");
                if let Some(inner) = map.remove(&key) {
                    map.insert(new.to_owned(), inner);
                }
                format!("variant {key} -> {new}")
            } else if rng.random_bool(0.7) {
                map.remove(&key);
                format!("deleted field {key}")
            } else {
                let copy = map.get(&key).cloned().unwrap_or(Value::Null);
                map.insert(format!("{key}_extra"), copy);
                format!("added field {key}_extra")
            }
        }
        other => {
            *other = Value::Null;
            "replaced by null".to_owned()
        }
    }
}

/// The planner settings of `settings` cut to [`PLAN_BUDGET`].
fn within_budget(settings: &mut PlannerSettings) {
    settings.waypoints = settings.waypoints.min(PLAN_BUDGET.waypoints);
    settings.population = settings.population.min(PLAN_BUDGET.population);
    settings.iterations = settings.iterations.min(PLAN_BUDGET.iterations);
    settings.rrt.iterations = settings.rrt.iterations.min(PLAN_BUDGET.rrt_iterations);
}

/// Runs one case through parse, validate and (when valid, within [`PLAN_BUDGET`]) plan,
/// report and outputs; a panic is caught.
pub fn run_case(name: &str, text: &str) -> Outcome {
    match catch_unwind(AssertUnwindSafe(|| run_case_inner(name, text))) {
        Ok(outcome) => outcome,
        Err(payload) => {
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| (*s).to_owned())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "panic without a message".to_owned());
            Outcome::Panicked(message)
        }
    }
}

fn run_case_inner(name: &str, text: &str) -> Outcome {
    let scenario = match parse_named(text, name) {
        Ok(s) => s,
        Err(ScenarioError::Parse(problem)) => {
            // Formatting is part of the path a user sees.
            let _ = problem.to_string();
            return Outcome::ParseError;
        }
        Err(e) => return Outcome::Unbounded(format!("unexpected read error: {e}")),
    };
    if let Err(errors) = scenario.validate() {
        return rejected(&errors);
    }
    let mut budgeted = scenario;
    within_budget(&mut budgeted.planner);
    match plan_run(&budgeted, name, &RunOptions::default()) {
        Ok(run) => {
            let samples: usize = run.flights.iter().map(Vec::len).sum();
            if samples > MAX_SAMPLES_TEAM {
                return Outcome::Unbounded(format!(
                    "{samples} trajectory samples, cap {MAX_SAMPLES_TEAM}"
                ));
            }
            let _ = run.plan.to_string();
            if let Err(e) = run.output_files() {
                return Outcome::Unbounded(format!("a planned scenario cannot be drawn: {e}"));
            }
            Outcome::Planned {
                verified: run.report.outcome.verified,
            }
        }
        Err(crate::run::RunError::Invalid(errors)) => rejected(&errors),
        Err(e) => {
            let _ = e.to_string();
            Outcome::NoPlan
        }
    }
}

fn rejected(errors: &ValidationErrors) -> Outcome {
    let message = errors.to_string();
    // The message is capped: a bounded number of bounded lines.
    if message.len() > 1 << 20 {
        return Outcome::Unbounded(format!("problem message of {} bytes", message.len()));
    }
    Outcome::Invalid
}

/// How many cases ended how, and the findings.
#[derive(Clone, Debug, Default)]
pub struct FuzzSummary {
    /// Cases run.
    pub cases: u64,
    /// Rejected by the parser.
    pub parse_errors: u64,
    /// Rejected by validation.
    pub invalid: u64,
    /// Planned and verified.
    pub verified: u64,
    /// Planned, verification failed.
    pub unverified: u64,
    /// Valid, no plan found.
    pub no_plan: u64,
    /// The slowest case, seconds, and its name.
    pub slowest: (f64, String),
    /// Cases that panicked, broke a bound or took longer than the time limit.
    pub findings: Vec<(Case, Outcome, Duration)>,
}

impl FuzzSummary {
    fn record(&mut self, case: Case, outcome: Outcome, took: Duration, time_limit: Duration) {
        self.cases += 1;
        match &outcome {
            Outcome::ParseError => self.parse_errors += 1,
            Outcome::Invalid => self.invalid += 1,
            Outcome::Planned { verified: true } => self.verified += 1,
            Outcome::Planned { verified: false } => self.unverified += 1,
            Outcome::NoPlan => self.no_plan += 1,
            Outcome::Panicked(_) | Outcome::Unbounded(_) => {}
        }
        if took.as_secs_f64() > self.slowest.0 {
            self.slowest = (took.as_secs_f64(), case.name.clone());
        }
        if outcome.is_bug() || took > time_limit {
            self.findings.push((case, outcome, took));
        }
    }
}

impl std::fmt::Display for FuzzSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} cases: {} parse errors, {} invalid, {} planned and verified, {} planned but \
             unverified, {} without a plan; {} findings; slowest {:.2} s ({})",
            self.cases,
            self.parse_errors,
            self.invalid,
            self.verified,
            self.unverified,
            self.no_plan,
            self.findings.len(),
            self.slowest.0,
            self.slowest.1
        )
    }
}

/// When a fuzz run stops and what counts as too slow.
#[derive(Clone, Copy, Debug)]
pub struct FuzzLimits {
    /// Stop after this many cases.
    pub max_cases: u64,
    /// Stop once this much time has passed (checked between cases).
    pub max_duration: Duration,
    /// A case that takes longer is a finding.
    pub case_time_limit: Duration,
}

/// What [`fuzz`] tells its observer.
#[derive(Debug)]
pub enum FuzzEvent<'a> {
    /// A case starts (a watchdog can save it if it never ends).
    Started(&'a Case),
    /// A case ended, with its outcome and the time it took.
    Finished(&'a Case, &'a Outcome, Duration),
}

/// Runs cases from `seeds` in turn (case `k` mutates seed `k mod seeds`), every choice from
/// `rng`, until a limit is reached; `observer` sees each case start and end.
pub fn fuzz<R: Rng + ?Sized>(
    seeds: &[SeedFile],
    rng: &mut R,
    limits: FuzzLimits,
    observer: &mut dyn FnMut(FuzzEvent<'_>),
) -> FuzzSummary {
    let mut summary = FuzzSummary::default();
    let started = Instant::now();
    if seeds.is_empty() {
        return summary;
    }
    let mut k = 0u64;
    while k < limits.max_cases && started.elapsed() < limits.max_duration {
        let seed = &seeds[(k % seeds.len() as u64) as usize];
        let case = mutate(seed, k, rng);
        observer(FuzzEvent::Started(&case));
        let case_started = Instant::now();
        let outcome = run_case(&case.name, &case.text);
        let took = case_started.elapsed();
        observer(FuzzEvent::Finished(&case, &outcome, took));
        summary.record(case, outcome, took, limits.case_time_limit);
        k += 1;
    }
    summary
}
