//! Fuzzing in the test suite (stable toolchain, proptest): preset files made by
//! mutating the built-in presets, and command lines made of the CLI's own words.
//!
//! The law, for a preset file (its bytes, read as the CLI and the app read one, through
//! [`Config::from_toml_bytes`]): either it validates, and then a short run of it (one
//! step, at most [`SAMPLES`] samples, dt raised to T_c/100 where the reference table
//! would be bigger, so that each case stays fast) hands its CSV no NaN and no inf; or
//! the error gives the line and names the key (a key that is not in the file, so its
//! default, is said to be so). For a command line, parsed in-process: either clap
//! refuses it naming the flag (exit code 2), or the command's own checks
//! ([`gaitlab::cli::Cli::check`], which does no work) pass or refuse it naming the
//! flag, the file, the key with its line, or the preset. Never a panic: each case runs
//! in its own thread under `catch_unwind`; never a hang: a case that takes more than
//! [`BUDGET`] fails with its input.
//!
//! Failing cases are kept in `tests/fuzz.proptest-regressions` and re-run first.
//! `cargo test --test fuzz` prints the number of cases and the time on the terminal.

mod common;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{OnceLock, mpsc};
use std::time::{Duration, Instant};

use clap::Parser;
use proptest::prelude::*;
use proptest::sample::Index;
use proptest::test_runner::{FileFailurePersistence, TestCaseError, TestRunner};
use toml::Value;

use gaitlab::cli::Cli;
use gaitlab::export::CsvSink;
use gaitlab::sim::config::PRESETS;
use gaitlab::sim::params::substeps_per_step;
use gaitlab::sim::reference_table::MAX_TABLE_SUBSTEPS;
use gaitlab::sim::{Config, ConfigError, Sample, SampleSink, ValidConfig, run_streaming};

/// Most time one case may take.
const BUDGET: Duration = Duration::from_secs(2);
/// Samples a short run hands to its sink before it stops.
const SAMPLES: usize = 25;
/// Cases per test: 12,000 in all.
const VALUE_CASES: u32 = 5000;
const STRUCTURE_CASES: u32 = 4000;
const CLI_CASES: u32 = 3000;
/// The fuzz tests of this file (for the total printed when the last one ends).
const TESTS: usize = 3;

static TOTAL_CASES: AtomicUsize = AtomicUsize::new(0);
static FINISHED: AtomicUsize = AtomicUsize::new(0);
static START: OnceLock<Instant> = OnceLock::new();

// ---- running cases ----

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".into())
}

/// What a case came to, for the tally printed at the end ("ran", "refused: …").
type Outcome = &'static str;

/// Runs one case in its own thread: a panic or an overrun of [`BUDGET`] is a failure
/// that shows `input`.
fn guarded(
    input: impl Fn() -> String,
    case: impl FnOnce() -> Result<Outcome, String> + Send + 'static,
) -> Result<Outcome, TestCaseError> {
    let (tx, rx) = mpsc::channel();
    let start = Instant::now();
    std::thread::spawn(move || {
        let r = catch_unwind(AssertUnwindSafe(case))
            .unwrap_or_else(|p| Err(format!("panicked: {}", panic_message(&*p))));
        let _ = tx.send(r);
    });
    let outcome = match rx.recv_timeout(BUDGET) {
        Ok(r) => r,
        Err(_) => Err(format!("no answer within {BUDGET:?}: a hang")),
    };
    let elapsed = start.elapsed();
    let outcome = outcome.and_then(|o| {
        if elapsed > BUDGET {
            Err(format!("took {elapsed:?}, more than {BUDGET:?}"))
        } else {
            Ok(o)
        }
    });
    outcome.map_err(|e| TestCaseError::fail(format!("{e}\n--- input ---\n{}", input())))
}

/// Runs `cases` cases of `strategy` through `law`, failures persisted beside this file,
/// and prints how many ran and how long they took.
fn fuzz<S: Strategy>(
    name: &str,
    cases: u32,
    strategy: S,
    law: impl Fn(S::Value) -> Result<Outcome, TestCaseError>,
) {
    // GAITLAB_FUZZ_SCALE=10 runs ten times as many cases (a longer hunt)
    let scale: u32 = std::env::var("GAITLAB_FUZZ_SCALE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let cases = cases.saturating_mul(scale.max(1));
    let start = *START.get_or_init(Instant::now);
    let mine = Instant::now();
    let config = ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        source_file: Some(file!()),
        max_shrink_iters: 256,
        ..ProptestConfig::default()
    };
    let mut runner = TestRunner::new(config);
    let tally = std::sync::Mutex::new(std::collections::BTreeMap::<Outcome, usize>::new());
    let result = runner.run(&strategy, |v| {
        let outcome = law(v);
        let mut t = tally.lock().unwrap();
        *t.entry(outcome.as_ref().copied().unwrap_or("failed"))
            .or_default() += 1;
        outcome.map(|_| ())
    });
    let tally = tally.into_inner().unwrap();
    let n: usize = tally.values().sum();
    let kinds: Vec<String> = tally.iter().map(|(k, v)| format!("{v} {k}")).collect();
    common::say(&format!(
        "fuzz: {name}: {n} cases in {:.1} s ({})",
        mine.elapsed().as_secs_f64(),
        kinds.join(", ")
    ));
    let total = TOTAL_CASES.fetch_add(n, Ordering::SeqCst) + n;
    if FINISHED.fetch_add(1, Ordering::SeqCst) + 1 == TESTS {
        common::say(&format!(
            "fuzz: {total} cases in all in {:.1} s",
            start.elapsed().as_secs_f64()
        ));
    }
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
    assert!(n >= cases as usize, "{name}: only {n} cases ran");
}

// ---- preset files ----

/// A place in a TOML document.
#[derive(Clone, Debug, PartialEq)]
enum Seg {
    Key(String),
    At(usize),
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Scalar,
    Array,
    Table,
}

/// Every node below `v`, with its path and kind.
fn nodes(v: &Value, path: &mut Vec<Seg>, out: &mut Vec<(Vec<Seg>, Kind)>) {
    match v {
        Value::Table(t) => {
            for (k, child) in t {
                path.push(Seg::Key(k.clone()));
                out.push((path.clone(), kind_of(child)));
                nodes(child, path, out);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, child) in a.iter().enumerate() {
                path.push(Seg::At(i));
                out.push((path.clone(), kind_of(child)));
                nodes(child, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

fn kind_of(v: &Value) -> Kind {
    match v {
        Value::Table(_) => Kind::Table,
        Value::Array(_) => Kind::Array,
        _ => Kind::Scalar,
    }
}

fn node_mut<'a>(v: &'a mut Value, path: &[Seg]) -> Option<&'a mut Value> {
    let mut v = v;
    for seg in path {
        v = match (seg, v) {
            (Seg::Key(k), Value::Table(t)) => t.get_mut(k)?,
            (Seg::At(i), Value::Array(a)) => a.get_mut(*i)?,
            _ => return None,
        };
    }
    Some(v)
}

/// One change to a preset's values.
#[derive(Clone, Debug)]
enum Edit {
    /// Replace a value (a number, an array item, a table…) by another, of any type.
    Set(Index, Value),
    /// Multiply a number by a factor (near-valid values, and huge or tiny ones).
    Scale(Index, f64),
    /// Remove a key or an array item (missing keys, arrays of the wrong length).
    Remove(Index),
    /// Add a key no table has.
    Unknown(Index, String, Value),
}

/// One change to the file's bytes.
#[derive(Clone, Debug)]
enum Damage {
    /// Cut the file short.
    Truncate(Index),
    /// Insert bytes: TOML punctuation, bytes that are not UTF-8, control bytes.
    Insert(Index, Vec<u8>),
    /// Drop a line.
    DeleteLine(Index),
    /// Say a line twice (a duplicate key or table).
    DuplicateLine(Index),
    /// Overwrite a byte.
    Overwrite(Index, u8),
    /// Replace the next number by this literal (huge integers, overflowing floats…).
    Number(Index, &'static str),
}

/// A preset file: a base (a preset as shipped, or every field of it written out), its
/// values edited, its bytes damaged.
#[derive(Clone, Debug)]
struct PresetCase {
    base: usize,
    edits: Vec<Edit>,
    damage: Vec<Damage>,
}

const SPECIAL: [f64; 22] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    -1.0,
    -1e-3,
    1e308,
    -1e308,
    1e-308,
    -1e-308,
    5e-324,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    f64::EPSILON,
    1e10,
    1e-10,
    1e6,
    1e-6,
    0.5,
    2.0,
];

fn float() -> BoxedStrategy<f64> {
    prop_oneof![
        4 => prop::sample::select(SPECIAL.to_vec()),
        1 => any::<f64>(),
        2 => -1e3f64..1e3,
    ]
    .boxed()
}

fn value() -> BoxedStrategy<Value> {
    let ints = prop_oneof![
        prop::sample::select(vec![
            0i64,
            -1,
            1,
            2,
            5,
            1_000_000,
            1_000_001,
            10_000_000,
            i64::MAX,
            i64::MIN
        ]),
        any::<i64>(),
    ];
    let strings = prop::sample::select(vec![
        "",
        "ctc",
        "smc-sign",
        "smc-boundary-layer",
        "rk4",
        "semi-implicit-euler",
        "pid",
        "1.0",
        "inf",
        "é",
        "\u{0}",
        "\u{202e}",
    ]);
    prop_oneof![
        6 => float().prop_map(Value::Float),
        2 => ints.prop_map(Value::Integer),
        1 => any::<bool>().prop_map(Value::Boolean),
        1 => strings.prop_map(|s| Value::String(s.to_string())),
        1 => prop::collection::vec(float(), 0..8)
            .prop_map(|v| Value::Array(v.into_iter().map(Value::Float).collect())),
        1 => prop::collection::vec(any::<bool>(), 0..8)
            .prop_map(|v| Value::Array(v.into_iter().map(Value::Boolean).collect())),
        1 => Just(Value::Table(Default::default())),
    ]
    .boxed()
}

fn edit() -> BoxedStrategy<Edit> {
    let factor = prop::sample::select(vec![
        0.0, -1.0, 1e-300, 1e-6, 1e-3, 0.1, 0.5, 0.9, 0.99, 1.01, 1.1, 2.0, 10.0, 1e3, 1e6, 1e300,
    ]);
    let key = prop::sample::select(vec![
        "x",
        "dt",
        "step_lenght_m",
        "kp ",
        "gravity",
        "mass_kg",
        "é",
        "a.b",
    ]);
    prop_oneof![
        4 => (any::<Index>(), value()).prop_map(|(i, v)| Edit::Set(i, v)),
        5 => (any::<Index>(), factor).prop_map(|(i, f)| Edit::Scale(i, f)),
        1 => any::<Index>().prop_map(Edit::Remove),
        1 => (any::<Index>(), key, value()).prop_map(|(i, k, v)| Edit::Unknown(i, k.into(), v)),
    ]
    .boxed()
}

fn damage() -> BoxedStrategy<Damage> {
    let bytes = prop_oneof![
        prop::sample::select(vec![
            b"\xff".to_vec(),
            b"\xc3".to_vec(),
            b"\xe2\x82".to_vec(),
            b"\xed\xa0\x80".to_vec(),
            b"\xf4\x90\x80\x80".to_vec(),
            b"\x00".to_vec(),
            b"\r".to_vec(),
            b"[".to_vec(),
            b"]".to_vec(),
            b"[[".to_vec(),
            b"=".to_vec(),
            b"\"".to_vec(),
            b"'''".to_vec(),
            b"{".to_vec(),
            b"}".to_vec(),
            b",".to_vec(),
            b"\n".to_vec(),
            b"#".to_vec(),
            b"\n[gait]\n".to_vec(),
            b"\nx = 1\n".to_vec(),
        ]),
        prop::collection::vec(any::<u8>(), 1..6),
    ];
    let number = prop::sample::select(vec![
        "99999999999999999999",
        "-99999999999999999999",
        "1e999",
        "-1e999",
        "0x7fffffffffffffffff",
        "1_000",
        "1__0",
        "nan",
        "-inf",
        "+",
        ".",
        "1e",
        "0b102",
        "1979-05-27T07:32:00Z",
    ]);
    prop_oneof![
        1 => any::<Index>().prop_map(Damage::Truncate),
        3 => (any::<Index>(), bytes).prop_map(|(i, b)| Damage::Insert(i, b)),
        1 => any::<Index>().prop_map(Damage::DeleteLine),
        1 => any::<Index>().prop_map(Damage::DuplicateLine),
        1 => (any::<Index>(), any::<u8>()).prop_map(|(i, b)| Damage::Overwrite(i, b)),
        2 => (any::<Index>(), number).prop_map(|(i, n)| Damage::Number(i, n)),
    ]
    .boxed()
}

/// The bases: each preset as shipped (comments, inline tables), then each with every
/// field written out.
fn base_text(base: usize) -> (String, bool) {
    static FULL: OnceLock<Vec<String>> = OnceLock::new();
    let full = FULL.get_or_init(|| {
        PRESETS
            .iter()
            .map(|(name, _)| Config::preset(name).unwrap().to_toml_string())
            .collect()
    });
    let k = base % PRESETS.len();
    if base < PRESETS.len() {
        (PRESETS[k].1.to_string(), true)
    } else {
        (full[k].clone(), false)
    }
}

const BASES: usize = 2 * PRESETS.len();

fn apply_edit(doc: &mut Value, e: &Edit) {
    let mut all = Vec::new();
    nodes(doc, &mut Vec::new(), &mut all);
    let pick = |i: &Index, want: &dyn Fn(Kind) -> bool| {
        let these: Vec<_> = all.iter().filter(|(_, k)| want(*k)).collect();
        (!these.is_empty()).then(|| these[i.index(these.len())].0.clone())
    };
    match e {
        Edit::Set(i, v) => {
            if let Some(p) = pick(i, &|k| k == Kind::Scalar || k == Kind::Array)
                && let Some(n) = node_mut(doc, &p)
            {
                *n = v.clone();
            }
        }
        Edit::Scale(i, f) => {
            if let Some(p) = pick(i, &|k| k == Kind::Scalar)
                && let Some(n) = node_mut(doc, &p)
            {
                match n {
                    Value::Float(x) => *x *= f,
                    Value::Integer(x) => {
                        *x = ((*x as f64) * f).clamp(i64::MIN as f64, i64::MAX as f64) as i64
                    }
                    _ => {}
                }
            }
        }
        Edit::Remove(i) => {
            if let Some(p) = pick(i, &|_| true) {
                let (last, parent) = p.split_last().unwrap();
                match (last, node_mut(doc, parent)) {
                    (Seg::Key(k), Some(Value::Table(t))) => {
                        t.remove(k);
                    }
                    (Seg::At(i), Some(Value::Array(a))) => {
                        a.remove(*i);
                    }
                    _ => {}
                }
            }
        }
        Edit::Unknown(i, key, v) => {
            let tables = pick(i, &|k| k == Kind::Table).unwrap_or_default();
            if let Some(Value::Table(t)) = node_mut(doc, &tables) {
                t.insert(key.clone(), v.clone());
            }
        }
    }
}

fn apply_damage(bytes: &mut Vec<u8>, d: &Damage) {
    let at = |i: &Index, len: usize| i.index(len + 1);
    let lines = |b: &[u8]| -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        let mut start = 0;
        for (k, &c) in b.iter().enumerate() {
            if c == b'\n' {
                out.push((start, k + 1));
                start = k + 1;
            }
        }
        if start < b.len() {
            out.push((start, b.len()));
        }
        out
    };
    match d {
        Damage::Truncate(i) => bytes.truncate(at(i, bytes.len())),
        Damage::Insert(i, b) => {
            let k = at(i, bytes.len());
            bytes.splice(k..k, b.iter().copied());
        }
        Damage::DeleteLine(i) | Damage::DuplicateLine(i) => {
            let ls = lines(bytes);
            if ls.is_empty() {
                return;
            }
            let (s, e) = ls[i.index(ls.len())];
            if matches!(d, Damage::DeleteLine(_)) {
                bytes.drain(s..e);
            } else {
                let line = bytes[s..e].to_vec();
                bytes.splice(e..e, line);
            }
        }
        Damage::Overwrite(i, b) => {
            if !bytes.is_empty() {
                let k = i.index(bytes.len());
                bytes[k] = *b;
            }
        }
        Damage::Number(i, lit) => {
            let k = at(i, bytes.len());
            let Some(s) = (k..bytes.len())
                .chain(0..k)
                .find(|&j| bytes[j].is_ascii_digit())
            else {
                return;
            };
            let mut s = s;
            while s > 0 && matches!(bytes[s - 1], b'-' | b'+' | b'.') {
                s -= 1;
            }
            let mut e = s;
            while e < bytes.len()
                && (bytes[e].is_ascii_alphanumeric()
                    || matches!(bytes[e], b'-' | b'+' | b'.' | b'_'))
            {
                e += 1;
            }
            bytes.splice(s..e, lit.bytes());
        }
    }
}

/// The file's bytes.
fn render(case: &PresetCase) -> Vec<u8> {
    let (text, raw) = base_text(case.base);
    let text = if case.edits.is_empty() && raw {
        text
    } else {
        let mut doc = Value::Table(toml::from_str(&text).unwrap());
        for e in &case.edits {
            apply_edit(&mut doc, e);
        }
        match &doc {
            Value::Table(t) => toml::to_string(t).unwrap_or(text),
            _ => text,
        }
    };
    let mut bytes = text.into_bytes();
    for d in &case.damage {
        apply_damage(&mut bytes, d);
    }
    bytes
}

/// Keeps the CSV of the first [`SAMPLES`] samples.
struct Probe {
    csv: CsvSink<Vec<u8>>,
    seen: usize,
}

impl SampleSink for Probe {
    fn on_sample(&mut self, s: &Sample) -> std::io::Result<()> {
        self.seen += 1;
        self.csv.on_sample(s)
    }
    fn done(&self) -> bool {
        self.seen >= SAMPLES
    }
}

/// A short run of a valid configuration: its CSV (with the effort columns) has no NaN
/// and no inf.
fn short_run(valid: ValidConfig) -> Result<Outcome, String> {
    let config = valid.config().clone();
    let mut short = config.simulation;
    short.steps = 1;
    let tc = config.gait.step_period_s;
    let substeps = substeps_per_step(tc, short.dt_s);
    if substeps > 100 && substeps <= MAX_TABLE_SUBSTEPS {
        short.dt_s = tc / 100.0;
    }
    let valid = valid
        .with_simulation(short)
        .map_err(|e| format!("a valid configuration refused for one step: {e}"))?;
    let mut probe = Probe {
        csv: CsvSink::new(Vec::new(), true).map_err(|e| e.to_string())?,
        seen: 0,
    };
    let end = run_streaming(&valid, &mut probe).map_err(|e| format!("the sink failed: {e}"))?;
    if let Some(e) = &end.error
        && e.to_string().is_empty()
    {
        return Err("a failure without a message".into());
    }
    let csv = String::from_utf8(probe.csv.finish().unwrap()).unwrap();
    for (k, row) in csv.lines().skip(1).enumerate() {
        if row.split(',').any(|v| v == "NaN" || v.ends_with("inf")) {
            return Err(format!("sample {k} is not finite: {row}"));
        }
    }
    Ok(if end.error.is_some() {
        "ran and stopped (diverged or fell)"
    } else {
        "ran"
    })
}

/// Where the message of a syntax error says the key is: `line N: KEY: …`.
fn line_and_key(msg: &str) -> Option<(usize, Option<&str>)> {
    let rest = msg.strip_prefix("line ")?;
    let (n, rest) = rest.split_once(": ")?;
    let key = rest
        .split_once(": ")
        .map(|(k, _)| k)
        // a quoted part of the key (`controller.kind."kp "`) may hold spaces
        .filter(|k| {
            let bare: String = k.split('"').step_by(2).collect();
            !k.is_empty() && !bare.contains(' ')
        });
    Some((n.parse().ok()?, key))
}

fn leaf(field: &str) -> &str {
    let last = field.rsplit('.').next().unwrap_or(field);
    last.split('[').next().unwrap_or(last)
}

/// The law for one file.
fn preset_law(bytes: &[u8]) -> Result<Outcome, String> {
    let text = String::from_utf8_lossy(bytes);
    let lines: Vec<&str> = text.split('\n').collect();
    // (what Config::from_toml_bytes runs, keeping what the checks built)
    match ValidConfig::from_toml_bytes(bytes) {
        Ok(valid) => short_run(valid),
        Err(ConfigError::Syntax(msg)) => {
            let Some((line, key)) = line_and_key(&msg) else {
                return Err(format!("a syntax error without its line: {msg}"));
            };
            if line == 0 || line > lines.len() {
                return Err(format!("line {line} is not in the file: {msg}"));
            }
            let about_a_value = [
                "invalid type",
                "invalid value",
                "unknown variant",
                "invalid length",
                "missing field",
            ]
            .iter()
            .any(|w| msg.contains(w));
            if about_a_value && key.is_none() {
                return Err(format!("an error about a value that names no key: {msg}"));
            }
            Ok(if msg.contains("not UTF-8") {
                "refused: not UTF-8"
            } else if about_a_value || msg.contains("unknown field") {
                "refused: key and line (type, unknown or missing key)"
            } else {
                "refused: line (syntax)"
            })
        }
        Err(ConfigError::Invalid { line, error }) => {
            let msg = ConfigError::Invalid {
                line,
                error: error.clone(),
            }
            .to_string();
            if error.field.is_empty() || error.message.is_empty() || !msg.contains(&error.field) {
                return Err(format!("an invalid value that names no field: {msg}"));
            }
            match line {
                Some(l) if l == 0 || l > lines.len() => {
                    Err(format!("line {l} is not in the file: {msg}"))
                }
                Some(l) => {
                    let at = lines[l - 1];
                    let named = error
                        .field
                        .split('.')
                        .any(|seg| at.contains(seg.split('[').next().unwrap_or(seg)));
                    // an array item spread over lines, or the table of a missing key
                    let item = error.field.ends_with(']') || at.trim_start().starts_with('[');
                    if named || item {
                        Ok("refused: key and line (value)")
                    } else {
                        Err(format!(
                            "line {l} ({at:?}) is not that of {}: {msg}",
                            error.field
                        ))
                    }
                }
                None if msg.contains("not in the file") && !text.contains(leaf(&error.field)) => {
                    Ok("refused: key not in the file")
                }
                None => Err(format!("an invalid value without its line: {msg}")),
            }
        }
        Err(e) => Err(format!("an unexpected error: {e}")),
    }
}

fn preset_case(case: PresetCase) -> Result<Outcome, TestCaseError> {
    let bytes = render(&case);
    let shown = bytes.clone();
    guarded(
        move || String::from_utf8_lossy(&shown).into_owned(),
        move || preset_law(&bytes),
    )
}

/// Extreme and near-valid values, wrong types, missing and unknown keys.
#[test]
fn preset_values() {
    fuzz("preset values", VALUE_CASES, value_cases(), preset_case);
}

/// Presets with extreme values in valid shape.
fn value_cases() -> impl Strategy<Value = PresetCase> {
    (0..BASES, prop::collection::vec(edit(), 1..5)).prop_map(|(base, edits)| PresetCase {
        base,
        edits,
        damage: Vec::new(),
    })
}

/// Presets with a few edits and broken bytes.
fn byte_cases() -> impl Strategy<Value = PresetCase> {
    (
        0..BASES,
        prop::collection::vec(edit(), 0..2),
        prop::collection::vec(damage(), 1..4),
    )
        .prop_map(|(base, edits, damage)| PresetCase {
            base,
            edits,
            damage,
        })
}

/// Broken syntax, bytes that are not UTF-8, duplicate and missing lines, huge numbers.
#[test]
fn preset_bytes() {
    fuzz("preset bytes", STRUCTURE_CASES, byte_cases(), preset_case);
}

// ---- command lines ----

/// Files a command line may name: good, broken, not UTF-8, invalid, missing, a folder.
fn fixtures() -> &'static [String] {
    static FILES: OnceLock<Vec<String>> = OnceLock::new();
    FILES.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz-fixtures");
        std::fs::create_dir_all(dir.join("folder.toml")).unwrap();
        let files: [(&str, &[u8]); 7] = [
            ("good.toml", PRESETS[2].1.as_bytes()),
            ("broken.toml", b"[gait\nstep_length_m = 1\n"),
            ("latin1.toml", b"# r\xe9glages\n[gait]\n"),
            ("invalid.toml", b"[gait]\nhip_height_m = 2.0\n"),
            ("wrong-type.toml", b"[simulation]\nsteps = \"two\"\n"),
            ("short-step.toml", b"[gait]\nstep_period_s = 0.0001\n"),
            ("empty.toml", b""),
        ];
        let mut out = Vec::new();
        for (name, bytes) in files {
            std::fs::write(dir.join(name), bytes).unwrap();
            out.push(dir.join(name).display().to_string());
        }
        out.push(dir.join("missing.toml").display().to_string());
        out.push(dir.join("folder.toml").display().to_string());
        out
    })
}

const COMMANDS: [&str; 13] = [
    "run",
    "tune",
    "lessons",
    "sweep",
    "feasible-step",
    "model",
    "compare",
    "preset",
    "app",
    "render",
    "reproduce",
    "help",
    "rnu",
];

const FLAGS: [&str; 53] = [
    "--params",
    "--bounds",
    "--objective",
    "--budget",
    "--seed",
    "--lesson",
    "--lessons",
    "--toml",
    "--x",
    "--y",
    "--metric",
    "--shard",
    "--feasibility",
    "--from",
    "--to",
    "--grid",
    "--resolution",
    "--soak-hours",
    "--preset",
    "--config",
    "--steps",
    "--dt",
    "--csv",
    "--summary",
    "--effort",
    "--theta",
    "--theta-dot",
    "--tau-theta",
    "--csv-dir",
    "--time",
    "--stick-diagram",
    "--every",
    "--png",
    "--width",
    "--height",
    "--light",
    "--compare",
    "--lanes",
    "--script-seconds",
    "--screenshot",
    "--viewport-screenshot",
    "--export-csv",
    "--bench-frames",
    "--max-speed",
    "--out",
    "--help",
    "--version",
    "-h",
    "-V",
    "--bogus",
    "-x",
    "--",
    "-",
];

const VALUES: [&str; 60] = [
    "controller.k,controller.lambda",
    "controller.k=1:100",
    "controller.k=5:5",
    "rms_e=1,chatter=0.001",
    "rms_e=-1",
    "controller.k=1:30:3",
    "controller.lamda=1:2:3",
    "controller.lambda[4]=-1:2:1000",
    "disturbance.enabled=0:1:2",
    "2/3",
    "rms_e",
    "0",
    "1",
    "2",
    "-1",
    "-0",
    "1.5",
    "1e-6",
    "9e-7",
    "0.001",
    "0.1",
    "0.11",
    "1e308",
    "-1e308",
    "1e-308",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1000000",
    "1000001",
    "18446744073709551616",
    "99999999999999999999999",
    "3600",
    "3601",
    "16",
    "8192",
    "8193",
    "10000",
    "10001",
    "0x10",
    "",
    " 1",
    "é",
    "-0.1,0.2,0.05,-0.3,0.4",
    "1,2,3",
    "nan,0,0,0,0",
    "1,2,3,4,5,6",
    ",",
    "1,,2",
    "case1",
    "case2-ctc",
    "case2-smc",
    "case2-smc-sign",
    "case3",
    "ctc",
    "smc-sign,smc-boundary-layer",
    "pid",
    "out.csv",
    "/nonexistent/dir/out.png",
];

/// Each command's own flags.
fn flags_of(command: Option<&str>) -> Vec<&'static str> {
    match command {
        Some("run") => vec![
            "--preset",
            "--config",
            "--steps",
            "--dt",
            "--csv",
            "--summary",
            "--effort",
            "--feasibility",
        ],
        Some("feasible-step") => vec![
            "--preset",
            "--config",
            "--steps",
            "--from",
            "--to",
            "--grid",
            "--resolution",
            "--out",
        ],
        Some("model") => vec!["--theta", "--theta-dot", "--tau-theta", "--config"],
        Some("compare") => vec![
            "--preset",
            "--config",
            "--steps",
            "--summary",
            "--csv-dir",
            "--effort",
        ],
        Some("app") => vec![
            "--preset",
            "--config",
            "--compare",
            "--lanes",
            "--script-seconds",
            "--screenshot",
            "--viewport-screenshot",
            "--export-csv",
            "--bench-frames",
            "--max-speed",
            "--lesson",
            "--lessons",
        ],
        Some("render") => vec![
            "--preset",
            "--config",
            "--time",
            "--stick-diagram",
            "--every",
            "--steps",
            "--png",
            "--width",
            "--height",
            "--light",
        ],
        Some("sweep") => vec![
            "--preset", "--config", "--x", "--y", "--steps", "--metric", "--csv", "--png",
            "--width", "--height", "--shard",
        ],
        Some("tune") => vec![
            "--preset",
            "--config",
            "--params",
            "--bounds",
            "--objective",
            "--budget",
            "--seed",
            "--steps",
            "--out",
            "--csv",
            "--png",
        ],
        Some("reproduce") => vec!["--out"],
        Some("lessons") => vec!["--dir", "--toml"],
        None => vec!["--bench-frames", "--max-speed"],
        _ => FLAGS.to_vec(),
    }
}

/// A few arguments for `command`: mostly one of its flags and a value, sometimes
/// `--flag=value`, any flag, a value alone, or a file.
fn words(command: Option<&'static str>) -> BoxedStrategy<Vec<String>> {
    let own = flags_of(command);
    let flag = move || {
        prop_oneof![
            5 => prop::sample::select(own.clone()),
            1 => prop::sample::select(FLAGS.to_vec()),
        ]
        .prop_map(String::from)
    };
    let value = || prop::sample::select(VALUES.to_vec()).prop_map(String::from);
    let file = || prop::sample::select(fixtures().to_vec());
    prop_oneof![
        6 => (flag(), value()).prop_map(|(f, v)| vec![f, v]),
        2 => (
            prop::sample::select(vec!["--config", "--preset"]),
            prop_oneof![file(), value()]
        )
            .prop_map(|(f, v)| vec![f.to_string(), v]),
        2 => (flag(), value()).prop_map(|(f, v)| vec![format!("{f}={v}")]),
        2 => flag().prop_map(|f| vec![f]),
        1 => value().prop_map(|v| vec![v]),
        1 => file().prop_map(|v| vec![v]),
    ]
    .boxed()
}

/// The law for one command line.
fn cli_law(args: &[String]) -> Result<Outcome, String> {
    use clap::error::{ContextKind, ErrorKind};
    match Cli::try_parse_from(args) {
        Err(e) => {
            let msg = e.to_string();
            match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => Ok("help or version"),
                _ if e.exit_code() != 2 => Err(format!("exit code {}: {msg}", e.exit_code())),
                _ => {
                    let names = [
                        ContextKind::InvalidArg,
                        ContextKind::InvalidSubcommand,
                        ContextKind::InvalidValue,
                    ]
                    .iter()
                    .any(|k| e.get(*k).is_some());
                    if names {
                        Ok("refused by clap, naming the flag")
                    } else {
                        Err(format!(
                            "a refusal that names no flag ({:?}): {msg}",
                            e.kind()
                        ))
                    }
                }
            }
        }
        Ok(cli) => match cli.check() {
            Ok(()) => Ok("accepted"),
            Err(e) => {
                let msg = format!("{e:#}");
                // the flag, or the value given to it (a file, a preset)
                let named = args.iter().skip(2).any(|a| {
                    let (flag, value) = a.split_once('=').unwrap_or((a, ""));
                    (flag.starts_with("--") && msg.contains(flag))
                        || (!a.starts_with('-') && !a.is_empty() && msg.contains(a.as_str()))
                        || (!value.is_empty() && msg.contains(value))
                });
                let key = msg.contains("line ") || msg.contains("not in the file");
                let preset = msg.contains("no preset named");
                let count = msg.contains("at least two configurations");
                if named || key || preset || count {
                    Ok("refused by the command's checks")
                } else {
                    Err(format!(
                        "a refusal that names no flag, file, key or preset: {msg}"
                    ))
                }
            }
        },
    }
}

/// Argument vectors of the CLI's words, parsed in-process (no process is spawned).
#[test]
fn command_lines() {
    let strategy = prop::option::weighted(0.9, prop::sample::select(COMMANDS.to_vec()))
        .prop_flat_map(|command| (Just(command), prop::collection::vec(words(command), 0..5)))
        .prop_map(|(command, rest)| {
            let mut args = vec!["gaitlab".to_string()];
            args.extend(command.map(String::from));
            args.extend(rest.into_iter().flatten());
            args
        });
    fuzz("command lines", CLI_CASES, strategy, |args| {
        let shown = args.clone();
        guarded(move || format!("{shown:?}"), move || cli_law(&args))
    });
}

/// Not a test: `cargo test --test fuzz -- --ignored --nocapture hunt` runs many cases
/// without stopping at the first failure and prints one input of each kind of failure
/// (`GAITLAB_FUZZ_SCALE` multiplies the count).
#[test]
#[ignore = "a search for new failures, many minutes long: run by hand as the doc comment says"]
fn hunt() {
    use proptest::strategy::ValueTree;
    use std::collections::BTreeMap;
    let scale: usize = std::env::var("GAITLAB_FUZZ_SCALE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let mut runner = TestRunner::default();
    let mut kinds: BTreeMap<String, (usize, String)> = BTreeMap::new();
    let values = value_cases();
    let bytes = byte_cases();
    for k in 0..20_000 * scale {
        let case = if k % 2 == 0 {
            values.new_tree(&mut runner).unwrap().current()
        } else {
            bytes.new_tree(&mut runner).unwrap().current()
        };
        if let Err(e) = preset_case(case) {
            let e = e.to_string();
            let sig: String = e
                .lines()
                .next()
                .unwrap_or("")
                .chars()
                .filter(|c| !c.is_ascii_digit())
                .take(70)
                .collect();
            let entry = kinds.entry(sig).or_insert((0, e));
            entry.0 += 1;
        }
    }
    for (sig, (n, example)) in &kinds {
        println!("=== {n} x {sig}\n{example}\n");
    }
}
