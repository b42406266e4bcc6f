//! One cell of a sweep: its run, cut short on Ctrl+C, and what it gives (its metric
//! columns and status, [`super::columns`]).

use std::cell::Cell;
use std::sync::atomic::{AtomicBool, Ordering};

use super::columns::{METRICS, Status, cell_metrics};
use super::grid::Sweep;
use gaitlab_sim::metrics::{Metrics, MetricsAccumulator};
use gaitlab_sim::{Sample, SampleSink, ValidConfig};

/// The metrics of a run, stopping early (and saying so) once `stop` is set.
struct StoppableSink<'a> {
    metrics: MetricsAccumulator,
    stop: &'a AtomicBool,
    cut: Cell<bool>,
}

impl SampleSink for StoppableSink<'_> {
    fn on_sample(&mut self, s: &Sample) -> std::io::Result<()> {
        self.metrics.add(s);
        Ok(())
    }
    fn done(&self) -> bool {
        // asked only while the run has steps left: a true here cuts it short
        let stop = self.stop.load(Ordering::Relaxed);
        if stop {
            self.cut.set(true);
        }
        stop
    }
}

/// Runs a configuration to its end (or its failure): the metrics of
/// `gaitlab run --summary`, from the same accumulator, and how it ended. None when
/// `stop` was set (Ctrl+C) before it ended.
pub fn run_until_stopped(valid: &ValidConfig, stop: &AtomicBool) -> Option<(Metrics, Status)> {
    let mut sink = StoppableSink {
        metrics: MetricsAccumulator::default(),
        stop,
        cut: Cell::new(false),
    };
    #[expect(
        clippy::expect_used,
        reason = "StoppableSink's on_sample never returns an error"
    )]
    let end = gaitlab_sim::run_streaming(valid, &mut sink).expect("the sink never fails");
    if sink.cut.get() {
        return None;
    }
    Some((sink.metrics.metrics(), Status::of(end.error.as_ref())))
}

/// How one cell of a sweep ended: its status and, unless its configuration did not
/// validate, its metrics ([`METRICS`] order).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellResult {
    /// How the run ended.
    pub status: Status,
    /// The metrics; None for an `invalid` cell.
    pub metrics: Option<[f64; METRICS.len()]>,
}

/// Runs one cell of `sweep`; None when `stop` was set before it ended (a cell not yet
/// started when `stop` is set is not run).
pub fn run_cell(sweep: &Sweep, cell: usize, stop: &AtomicBool) -> Option<CellResult> {
    if stop.load(Ordering::Relaxed) {
        return None;
    }
    let valid = match sweep.validated(cell) {
        Ok(v) => v,
        _ => {
            return Some(CellResult {
                status: Status::Invalid,
                metrics: None,
            });
        }
    };
    let (metrics, status) = run_until_stopped(&valid, stop)?;
    Some(CellResult {
        status,
        metrics: Some(cell_metrics(&metrics)),
    })
}
