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
//! The running of cases is here; the tests are in submodules: how a preset file case
//! is made, the preset files' law and tests, and the command lines' law and test.
//!
//! Failing cases are kept in `tests/fuzz/main.proptest-regressions` (beside the file that
//! runs the cases) and re-run first.
//! `cargo test --test fuzz` prints the number of cases and the time on the terminal.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

#[path = "../common/mod.rs"]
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

mod command_lines;
mod preset_cases;
mod presets;

/// Most time one case may take.
const BUDGET: Duration = Duration::from_secs(2);
/// Samples a short run hands to its sink before it stops.
const SAMPLES: usize = 25;
/// Cases per test: 12,000 in all.
const VALUE_CASES: u32 = 5000;
const STRUCTURE_CASES: u32 = 4000;
const CLI_CASES: u32 = 3000;
/// The fuzz tests of this binary (for the total printed when the last one ends).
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
