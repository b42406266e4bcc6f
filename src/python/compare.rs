//! `compare`: two or more configurations in lock step on one clock, as `gaitlab
//! compare` runs them; each run's columns and summary.

use std::io;

use gaitlab::export::{ColumnSink, Columns, Summary};
use gaitlab_sim::{RunStats, SampleSink, ValidConfig};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::errors::{config_error, internal};
use crate::interrupt::detached;

/// One run's columns, its summary (`compare --summary`'s, per run) and its stop.
type CompareRun<'py> = (
    Vec<String>,
    Vec<Bound<'py, PyArray1<f64>>>,
    String,
    Option<String>,
);

/// A run's sink in lock step, stopped by Ctrl+C.
struct LockStepSink<'a> {
    columns: ColumnSink,
    stats: RunStats,
    stop: &'a std::sync::atomic::AtomicBool,
}

impl SampleSink for LockStepSink<'_> {
    fn on_sample(&mut self, s: &gaitlab_sim::Sample) -> io::Result<()> {
        if self.stop.load(std::sync::atomic::Ordering::Relaxed) {
            return Err(io::Error::new(io::ErrorKind::Interrupted, "interrupted"));
        }
        self.columns.on_sample(s)?;
        self.stats.on_sample(s)
    }
    fn on_step_end(&mut self, end: &gaitlab_sim::StepEnd) -> io::Result<()> {
        self.stats.on_step_end(end)
    }
    fn on_impact(&mut self, impact: &gaitlab_sim::impact::HeelStrikeImpact) -> io::Result<()> {
        self.stats.on_impact(impact)
    }
}

/// Runs `configs` (each TOML text or a dict; or a preset's name in `presets`) in lock
/// step for `steps` and returns each run's `(names, columns, summary_json, error)`.
#[pyfunction]
#[pyo3(signature = (configs, *, steps=None, every=1, effort=false))]
pub fn compare<'py>(
    py: Python<'py>,
    configs: &Bound<'py, PyList>,
    steps: Option<usize>,
    every: usize,
    effort: bool,
) -> PyResult<Vec<CompareRun<'py>>> {
    if configs.len() < 2 {
        return Err(config_error(
            "give at least two configurations to compare".into(),
            None,
            None,
        ));
    }
    let mut valid: Vec<ValidConfig> = Vec::new();
    for item in configs.iter() {
        // a (kind, value) pair from the Python half: ("preset", name) or ("config", x)
        let (kind, value): (String, Bound<'py, PyAny>) = item.extract()?;
        valid.push(match kind.as_str() {
            "preset" => crate::input::build(None, Some(&value.extract::<String>()?), None, steps)?,
            _ => crate::input::build(Some(&value), None, None, steps)?,
        });
    }
    let out = detached(py, |stop| {
        let mut sinks: Vec<LockStepSink> = valid
            .iter()
            .map(|v| LockStepSink {
                columns: ColumnSink::new(
                    Columns {
                        foot: false,
                        ..Columns::for_run(v.config(), effort, false)
                    },
                    every.max(1),
                ),
                stats: RunStats::for_config(v.config()),
                stop,
            })
            .collect();
        let ends = match gaitlab_sim::run_in_lock_step_streaming(&valid, &mut sinks) {
            Ok(ends) => ends,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => return Ok(Vec::new()),
            Err(e) => return Err(internal(&e.to_string())),
        };
        Ok(sinks
            .into_iter()
            .zip(&valid)
            .zip(ends)
            .map(|((sink, v), end)| {
                let summary =
                    Summary::from_stats(v.config(), &sink.stats, end.error.as_ref(), end.dt_s);
                let (names, values) = sink.columns.into_columns();
                (
                    names,
                    values,
                    summary.to_json(),
                    end.error.map(|e| e.to_string()),
                )
            })
            .collect::<Vec<_>>())
    })?;
    Ok(out
        .into_iter()
        .map(|(names, values, summary, error)| {
            let arrays = values.into_iter().map(|v| v.into_pyarray(py)).collect();
            (names, arrays, summary, error)
        })
        .collect())
}
