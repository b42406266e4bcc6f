//! The law for a preset file, and the fuzz tests of preset files (values, bytes, the hunt).

use super::preset_cases::{PresetCase, byte_cases, render, value_cases};
use super::*;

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
            if error.field().is_empty()
                || error.message().is_empty()
                || !msg.contains(error.field())
            {
                return Err(format!("an invalid value that names no field: {msg}"));
            }
            match line {
                Some(l) if l == 0 || l > lines.len() => {
                    Err(format!("line {l} is not in the file: {msg}"))
                }
                Some(l) => {
                    let at = lines[l - 1];
                    let named = error
                        .field()
                        .split('.')
                        .any(|seg| at.contains(seg.split('[').next().unwrap_or(seg)));
                    // an array item spread over lines, or the table of a missing key
                    let item = error.field().ends_with(']') || at.trim_start().starts_with('[');
                    if named || item {
                        Ok("refused: key and line (value)")
                    } else {
                        Err(format!(
                            "line {l} ({at:?}) is not that of {}: {msg}",
                            error.field()
                        ))
                    }
                }
                None if msg.contains("not in the file") && !text.contains(leaf(error.field())) => {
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

/// Broken syntax, bytes that are not UTF-8, duplicate and missing lines, huge numbers.
#[test]
fn preset_bytes() {
    fuzz("preset bytes", STRUCTURE_CASES, byte_cases(), preset_case);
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
