//! Fuzzing the case reader: mutated case files and random `--set` overrides must each load
//! and build, or be refused with a `CaseError`; never panic, never hang.
//!
//! More cases on demand (the default is `DEFAULT_CASES` per test):
//!
//!     PROPTEST_CASES=100000 PROPTEST_RNG_SEED=$RANDOM cargo test --release --test fuzz
//!
//! Without `PROPTEST_RNG_SEED` every run draws the same inputs (from `SEED`).
//!
//! The inputs start from the real case files in `cases/`, mutated line by line (deleted,
//! duplicated), value by value (a number replaced by an extreme one, a value by one of
//! another type) and byte by byte (truncated, random bytes inserted). The library is called
//! in-process (`Case::load`, then `Simulation::new`), which is a hundred times faster than
//! starting the binary.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use sphfsi::{Case, Simulation};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Inputs per test when `PROPTEST_CASES` is not set: four tests, a few thousand in all.
const DEFAULT_CASES: u32 = 750;

/// The seed of the inputs when `PROPTEST_RNG_SEED` is not set.
const SEED: u64 = 0x5eed_5f51;

/// An input still loading after this long counts as a hang.
const HANG: Duration = Duration::from_secs(20);

/// Building a case that loads must not take longer than this (a limit in the library
/// should refuse what would).
const SLOW: Duration = Duration::from_secs(5);

/// The memory budget every input is built under, as a cluster job runs under its
/// allocation (`SPHFSI_MAX_MEMORY`, or the job's cgroup): the library refuses a case that
/// would not fit it, before anything is sampled. A mutation that refines the real cases'
/// spacing gives a valid case that takes time and memory in proportion to its size; under
/// this budget the largest such case holds about a million particles, which builds in
/// about half a second on an idle core, well within [`SLOW`], and four of them at once
/// (the tests run in parallel) take at most a gigabyte.
const BUDGET: u64 = 256 << 20;

fn config() -> ProptestConfig {
    sphfsi::case::set_memory_budget(BUDGET);
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(DEFAULT_CASES);
    let mut config = ProptestConfig::with_cases(cases);
    // The same inputs on every run, so that CI is not red by the draw; a search for new
    // failures gives its own seed.
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(SEED);
    }
    config
}

/// The case files of `cases/` (name, text), read once.
fn cases() -> &'static [(String, String)] {
    static CASES: OnceLock<Vec<(String, String)>> = OnceLock::new();
    CASES.get_or_init(|| {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases");
        let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        files.sort();
        files
            .into_iter()
            .map(|p| {
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                (name, std::fs::read_to_string(&p).unwrap())
            })
            .collect()
    })
}

/// Every dotted key path of a case's values (`fluid.blocks.0.max`, `time.end`).
fn key_paths(text: &str) -> Vec<String> {
    fn walk(prefix: &str, item: &toml_edit::Item, out: &mut Vec<String>) {
        let join = |k: &str| {
            if prefix.is_empty() {
                k.to_string()
            } else {
                format!("{prefix}.{k}")
            }
        };
        match item {
            toml_edit::Item::Table(t) => {
                for (k, v) in t.iter() {
                    walk(&join(k), v, out);
                }
            }
            toml_edit::Item::ArrayOfTables(a) => {
                for (i, t) in a.iter().enumerate() {
                    for (k, v) in t.iter() {
                        walk(&join(&format!("{i}.{k}")), v, out);
                    }
                }
            }
            toml_edit::Item::Value(toml_edit::Value::InlineTable(t)) => {
                out.push(prefix.to_string());
                for (k, _) in t.iter() {
                    out.push(join(k));
                }
            }
            toml_edit::Item::Value(_) => out.push(prefix.to_string()),
            toml_edit::Item::None => {}
        }
    }
    let doc: toml_edit::DocumentMut = text.parse().unwrap();
    let mut out = Vec::new();
    walk("", doc.as_item(), &mut out);
    out
}

/// The key paths of every case, by case.
fn keys() -> &'static [Vec<String>] {
    static KEYS: OnceLock<Vec<Vec<String>>> = OnceLock::new();
    KEYS.get_or_init(|| cases().iter().map(|(_, t)| key_paths(t)).collect())
}

/// Numbers that break arithmetic: zero, negative, huge, tiny, NaN, infinite, past u64.
const NUMBERS: &[&str] = &[
    "0",
    "0.0",
    "-1",
    "-1.0",
    "1",
    "1e300",
    "-1e300",
    "1e-300",
    "nan",
    "inf",
    "-inf",
    "9223372036854775807",
    "-9223372036854775808",
    "4294967296",
    "1000.0",
    "1e6",
];

/// Values of every TOML type, for a value of the wrong one.
const VALUES: &[&str] = &[
    "\"text\"",
    "\"\"",
    "\"x/0\"",
    "\"sin(\"",
    "true",
    "false",
    "42",
    "1.5",
    "[]",
    "[1.0]",
    "[1.0, 2.0, 3.0]",
    "[[0.0, 0.0]]",
    "[\"a\", \"b\"]",
    "{ a = 1 }",
    "{}",
    "1979-05-27T07:32:00Z",
];

/// One change to a case file; indices are taken modulo what they index.
#[derive(Debug, Clone)]
enum Mutation {
    DeleteLine(usize),
    DuplicateLine(usize),
    /// Replaces the n-th number of the file.
    Number(usize, &'static str),
    /// Replaces the value of the n-th `key = value` line.
    Value(usize, &'static str),
    Truncate(usize),
    Insert(usize, Vec<u8>),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<usize>().prop_map(Mutation::DeleteLine),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), prop::sample::select(NUMBERS)).prop_map(|(i, v)| Mutation::Number(i, v)),
        (any::<usize>(), prop::sample::select(NUMBERS)).prop_map(|(i, v)| Mutation::Value(i, v)),
        (any::<usize>(), prop::sample::select(VALUES)).prop_map(|(i, v)| Mutation::Value(i, v)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..16))
            .prop_map(|(i, b)| Mutation::Insert(i, b)),
    ]
}

/// Byte ranges of the number literals in `text`: a digit run (with sign, point, exponent,
/// underscores) that does not continue a word, and `nan` and `inf`.
fn numbers(text: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let word = i > 0 && (text[i - 1].is_ascii_alphanumeric() || text[i - 1] == b'_');
        let start = text[i].is_ascii_digit() || (text[i] == b'-' && i + 1 < text.len());
        if word || !start {
            i += 1;
            continue;
        }
        let mut j = i + 1;
        while j < text.len() && (text[j].is_ascii_digit() || b"._eE+-".contains(&text[j])) {
            j += 1;
        }
        if text[i..j].iter().any(u8::is_ascii_digit) {
            out.push((i, j));
        }
        i = j;
    }
    out
}

/// Byte ranges of the lines (without their newline).
fn lines(text: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, &b) in text.iter().enumerate() {
        if b == b'\n' {
            out.push((start, i));
            start = i + 1;
        }
    }
    out.push((start, text.len()));
    out
}

fn splice(text: &mut Vec<u8>, (a, b): (usize, usize), with: &[u8]) {
    text.splice(a..b, with.iter().copied());
}

fn apply(text: &mut Vec<u8>, m: &Mutation) {
    let ls = lines(text);
    match m {
        Mutation::DeleteLine(i) => {
            let (a, b) = ls[i % ls.len()];
            splice(text, (a, (b + 1).min(text.len())), b"");
        }
        Mutation::DuplicateLine(i) => {
            let (a, b) = ls[i % ls.len()];
            let line = [&text[a..b], b"\n"].concat();
            splice(text, (a, a), &line);
        }
        Mutation::Number(i, v) => {
            let ns = numbers(text);
            if !ns.is_empty() {
                splice(text, ns[i % ns.len()], v.as_bytes());
            }
        }
        Mutation::Value(i, v) => {
            let assignments: Vec<(usize, usize)> = ls
                .iter()
                .filter_map(|&(a, b)| {
                    let eq = text[a..b].iter().position(|&c| c == b'=')?;
                    (!text[a..b].starts_with(b"#")).then_some((a + eq + 1, b))
                })
                .collect();
            if !assignments.is_empty() {
                let (a, b) = assignments[i % assignments.len()];
                splice(text, (a, b), format!(" {v}").as_bytes());
            }
        }
        Mutation::Truncate(i) => text.truncate(i % (text.len() + 1)),
        Mutation::Insert(i, bytes) => {
            let at = i % (text.len() + 1);
            splice(text, (at, at), bytes);
        }
    }
}

/// A file of its own for each input (the tests run in parallel).
fn temp_file(bytes: &[u8]) -> PathBuf {
    static N: AtomicU64 = AtomicU64::new(0);
    let n = N.fetch_add(1, Ordering::Relaxed);
    let p = std::env::temp_dir().join(format!("sphfsi-fuzz-{}-{n}.toml", std::process::id()));
    std::fs::write(&p, bytes).unwrap();
    p
}

/// Loads `bytes` with `overrides` and, if it loads, builds it: any
/// outcome but a panic, a hang or a slow build is fine. Runs on a thread of its own, so
/// that a hang fails the test (naming its input) instead of stopping it.
fn load_and_build(bytes: Vec<u8>, overrides: Vec<String>) {
    let path = temp_file(&bytes);
    let (tx, rx) = std::sync::mpsc::channel();
    let p = path.clone();
    let worker = std::thread::spawn(move || {
        let outcome = build(&p, &overrides);
        let _ = tx.send(outcome);
    });
    let outcome = rx.recv_timeout(HANG);
    match outcome {
        Ok(Ok(())) => {
            let _ = std::fs::remove_file(&path);
        }
        Ok(Err(slow)) => panic!("{slow}"),
        Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
            panic!("no answer after {HANG:?} for {}: a hang", path.display())
        }
        // The worker panicked: re-raise its panic, with its message, here.
        Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
            std::panic::resume_unwind(worker.join().unwrap_err())
        }
    }
}

/// `Case::load` then `Simulation::new`; `Err` says what was too slow.
fn build(path: &Path, overrides: &[String]) -> Result<(), String> {
    let Ok(loaded) = Case::load(path, overrides) else {
        return Ok(());
    };
    let start = Instant::now();
    let _ = Simulation::new(&loaded);
    let took = start.elapsed();
    if took > SLOW / 10 {
        eprintln!(
            "slow: Simulation::new took {took:?} ({} lattice points, {} boundary estimate) for {}",
            loaded.case.lattice_count(),
            loaded.case.boundary_estimate().0,
            loaded.origin
        );
    }
    if took > SLOW {
        return Err(format!(
            "Simulation::new took {took:?} ({} lattice points)",
            loaded.case.lattice_count()
        ));
    }
    Ok(())
}

/// A `--set` assignment: a key of the case (perhaps one level too deep, or misspelt) and
/// a value of any type, or a malformed assignment.
fn assignment() -> impl Strategy<Value = (usize, u8, &'static str)> {
    (
        any::<usize>(),
        0u8..8,
        prop::sample::select([NUMBERS, VALUES].concat()),
    )
}

fn render(keys: &[String], (k, shape, v): &(usize, u8, &'static str)) -> String {
    let key = &keys[k % keys.len()];
    match shape {
        0 => format!("{key}.deeper={v}"),
        1 => format!("{key}x={v}"),
        2 => key.clone(),
        3 => format!("{key}="),
        _ => format!("{key}={v}"),
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn mutated_lines_and_values(case in any::<usize>(), ms in prop::collection::vec(mutation(), 1..4)) {
        let (_, text) = &cases()[case % cases().len()];
        let mut bytes = text.as_bytes().to_vec();
        for m in &ms {
            apply(&mut bytes, m);
        }
        load_and_build(bytes, Vec::new());
    }

    #[test]
    fn one_extreme_number(case in any::<usize>(), i in any::<usize>(), v in prop::sample::select(NUMBERS)) {
        let (_, text) = &cases()[case % cases().len()];
        let mut bytes = text.as_bytes().to_vec();
        apply(&mut bytes, &Mutation::Number(i, v));
        load_and_build(bytes, Vec::new());
    }

    #[test]
    fn random_overrides(case in any::<usize>(), sets in prop::collection::vec(assignment(), 1..4)) {
        let c = case % cases().len();
        let overrides = sets.iter().map(|s| render(&keys()[c], s)).collect();
        load_and_build(cases()[c].1.as_bytes().to_vec(), overrides);
    }

    #[test]
    fn random_bytes(case in any::<usize>(), at in any::<usize>(), junk in prop::collection::vec(any::<u8>(), 0..64), cut in any::<usize>()) {
        let (_, text) = &cases()[case % cases().len()];
        let mut bytes = text.as_bytes().to_vec();
        apply(&mut bytes, &Mutation::Insert(at, junk));
        if cut % 2 == 0 {
            apply(&mut bytes, &Mutation::Truncate(cut / 2));
        }
        load_and_build(bytes, Vec::new());
    }
}
