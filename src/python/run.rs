//! `run`: one configuration walked, its columns (the CSV's values) and its summary
//! (`--summary`'s JSON), streamed: memory grows with the samples kept, one in `every`.

use std::io;
use std::sync::atomic::{AtomicBool, Ordering};

use gaitlab::export::{ColumnSink, Columns, Summary};
use gaitlab_sim::impact::HeelStrikeImpact;
use gaitlab_sim::{RunStats, Sample, SampleSink, StepEnd};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{config_error, internal};
use crate::interrupt::detached;

/// A sink that stops the run when `stop` is raised (Ctrl+C).
struct Stoppable<'a, S> {
    inner: S,
    stop: &'a AtomicBool,
}

impl<S: SampleSink> SampleSink for Stoppable<'_, S> {
    fn on_sample(&mut self, sample: &Sample) -> io::Result<()> {
        if self.stop.load(Ordering::Relaxed) {
            return Err(io::Error::new(io::ErrorKind::Interrupted, "interrupted"));
        }
        self.inner.on_sample(sample)
    }
    fn on_step_end(&mut self, end: &StepEnd) -> io::Result<()> {
        self.inner.on_step_end(end)
    }
    fn on_impact(&mut self, impact: &HeelStrikeImpact) -> io::Result<()> {
        self.inner.on_impact(impact)
    }
    fn done(&self) -> bool {
        self.inner.done()
    }
}

/// What a run gives Python: the column names, their values, the summary's JSON and,
/// when the run stopped early, why.
type RunResult<'py> = (
    Vec<String>,
    Vec<Bound<'py, PyArray1<f64>>>,
    String,
    Option<String>,
);

/// Walks a configuration (as `gaitlab run` does) and returns `(names, columns,
/// summary_json, error)`: the CSV's columns as float64 arrays (one sample in `every`),
/// the summary `--summary` writes, and the reason a run that diverged stopped (None
/// when it completed, or when the ground ended it: a result, in the summary).
#[pyfunction]
#[pyo3(signature = (config=None, *, preset=None, overrides=None, steps=None, every=1, effort=false, feasibility=false))]
#[expect(
    clippy::too_many_arguments,
    reason = "Python's keyword arguments, one each"
)]
pub fn run<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    preset: Option<&str>,
    overrides: Option<&Bound<'py, PyDict>>,
    steps: Option<usize>,
    every: usize,
    effort: bool,
    feasibility: bool,
) -> PyResult<RunResult<'py>> {
    if every == 0 {
        return Err(config_error(
            "every: must be a whole number of 1 or more (1 keeps every sample)".into(),
            None,
            None,
        ));
    }
    let valid = crate::input::build(config, preset, overrides, steps)?;
    let (names, values, summary, error) = detached(py, |stop| {
        let mut stats = RunStats::for_config(valid.config());
        let columns = Columns::for_run(valid.config(), effort, feasibility);
        let mut sink = Stoppable {
            inner: (ColumnSink::new(columns, every), &mut stats),
            stop,
        };
        let end = gaitlab_sim::run_streaming(&valid, &mut sink);
        let (column_sink, _) = sink.inner;
        match end {
            Ok(end) => {
                let summary = Summary::of_run(valid.config(), &stats, &end, feasibility);
                let (names, values) = column_sink.into_columns();
                Ok((
                    names,
                    values,
                    summary.to_json(),
                    end.error.map(|e| e.to_string()),
                ))
            }
            // only the stop ends a run with an error: the interrupt follows
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {
                Ok((Vec::new(), Vec::new(), String::new(), None))
            }
            Err(e) => Err(internal(&e.to_string())),
        }
    })?;
    let arrays = values.into_iter().map(|v| v.into_pyarray(py)).collect();
    Ok((names, arrays, summary, error))
}
