//! A gain map running on a background thread ([`MapJob`]) and its cells as the map
//! draws them ([`CellView`]).

use std::sync::{Arc, Mutex};

use rayon::prelude::*;

use crate::app::tools::background_job::{BackgroundJob, JobState, Shared};
use crate::app::tools::job_controls::ToolJob;
use crate::sweep::{self, CellResult, METRICS, Status, Sweep};

/// A cell as the map draws it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CellView {
    /// Not run (yet, or the map was cancelled).
    Pending,
    /// The run failed (or its metric is not finite).
    Failed(Status),
    /// The metric.
    Value(f64),
}

/// One slot per cell, filled as the cells finish (at most [`super::MAX_MAP_CELLS`]).
type Cells = Mutex<Vec<Option<CellResult>>>;

/// A gain map running (or run) on a background thread. Dropping it cancels it.
pub struct MapJob {
    sweep: Arc<Sweep>,
    job: BackgroundJob<Cells>,
}

impl MapJob {
    /// Starts every cell of `sweep` on a background thread (the cells in parallel on
    /// rayon's pool); `notify` is called after each cell and at the end (from that
    /// thread), e.g. to repaint.
    pub fn start(
        sweep: Sweep,
        notify: impl Fn() + Send + Sync + 'static,
    ) -> crate::app::error::AppResult<Self> {
        let cells = sweep.cells();
        let sweep = Arc::new(sweep);
        let notify = Arc::new(notify);
        let (s, n) = (sweep.clone(), notify.clone());
        let job = BackgroundJob::start(
            "gain-map",
            Mutex::new(vec![None; cells]),
            move |sh: &Shared<Cells>| {
                (0..cells).into_par_iter().for_each(|cell| {
                    if let Some(r) = sweep::run_cell(&s, cell, sh.stop()) {
                        if let Ok(mut c) = sh.results.lock() {
                            c[cell] = Some(r);
                        }
                        sh.count_one();
                        n();
                    }
                })
            },
            move || notify(),
        )?;
        Ok(Self { sweep, job })
    }

    /// The grid.
    pub fn sweep(&self) -> &Sweep {
        &self.sweep
    }

    /// Asks the cells to stop: the running ones are abandoned, the others not started.
    pub fn cancel(&self) {
        self.job.cancel();
    }

    /// (cells done, cells in all).
    pub fn progress(&self) -> (usize, usize) {
        (self.job.done(), self.sweep.cells())
    }

    /// Running, done or cancelled.
    pub fn state(&self) -> JobState {
        self.job.state(|| self.job.done() == self.sweep.cells())
    }

    /// Blocks until the thread has ended (for tests and scripts).
    pub fn wait(&self) {
        self.job.wait();
    }

    /// Each cell's result so far, in cell order (None: not run).
    pub fn results(&self) -> Vec<Option<CellResult>> {
        self.job
            .results()
            .lock()
            .map(|c| c.clone())
            .unwrap_or_default()
    }

    /// Each cell as the map draws it for `metric`.
    pub fn views(&self, metric: &str) -> Vec<CellView> {
        let col = METRICS.iter().position(|m| m.0 == metric);
        let Ok(cells) = self.job.results().lock() else {
            return Vec::new();
        };
        cells
            .iter()
            .map(|c| match c {
                None => CellView::Pending,
                Some(r) if r.status != Status::Ok => CellView::Failed(r.status),
                Some(r) => match (r.metrics, col) {
                    (Some(m), Some(i)) if m[i].is_finite() => CellView::Value(m[i]),
                    _ => CellView::Failed(r.status),
                },
            })
            .collect()
    }
}

impl ToolJob for MapJob {
    fn state(&self) -> JobState {
        MapJob::state(self)
    }

    fn progress(&self) -> (usize, usize) {
        MapJob::progress(self)
    }

    fn cancel(&self) {
        MapJob::cancel(self)
    }

    fn note(state: JobState, done: usize, total: usize) -> String {
        match state {
            JobState::Running => format!("{done} / {total} cells"),
            JobState::Done => format!("{done} / {total} cells, done"),
            JobState::Cancelled => format!("cancelled: {done} of {total} cells ran"),
        }
    }
}
