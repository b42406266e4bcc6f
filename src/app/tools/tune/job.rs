//! A tuning running on a background thread ([`TuneJob`]).

use std::sync::{Arc, Mutex};

use crate::app::tools::background_job::{BackgroundJob, JobState, Shared};
use crate::app::tools::job_controls::ToolJob;
use crate::sim::Config;
use crate::tune::{Evaluation, Outcome, Tuning};

/// What the search has found so far.
#[derive(Default)]
struct Found {
    /// The best feasible evaluation so far (lowest objective, earliest of equals).
    best: Mutex<Option<Evaluation>>,
    outcome: Mutex<Option<Outcome>>,
}

/// A tuning running (or run) on a background thread. Dropping it cancels it.
pub struct TuneJob {
    tuning: Arc<Tuning>,
    job: BackgroundJob<Found>,
}

impl TuneJob {
    /// Starts the search on a background thread; `notify` is called after each
    /// evaluation and at the end (from the worker threads).
    pub fn start(
        tuning: Tuning,
        notify: impl Fn() + Send + Sync + 'static,
    ) -> crate::app::error::AppResult<Self> {
        let tuning = Arc::new(tuning);
        let notify = Arc::new(notify);
        let (t, n) = (tuning.clone(), notify.clone());
        let job = BackgroundJob::start(
            "tune",
            Found::default(),
            move |sh: &Shared<Found>| {
                let found = &sh.results;
                let outcome = t.run(sh.stop(), &|e: &Evaluation| {
                    sh.count_one();
                    if e.feasible()
                        && let Ok(mut b) = found.best.lock()
                    {
                        let better = match &*b {
                            None => true,
                            Some(b) => {
                                e.objective < b.objective
                                    || (e.objective == b.objective && e.index < b.index)
                            }
                        };
                        if better {
                            *b = Some(e.clone());
                        }
                    }
                    n();
                });
                if let Ok(mut b) = found.best.lock() {
                    *b = outcome.best().cloned();
                }
                if let Ok(mut o) = found.outcome.lock() {
                    *o = Some(outcome);
                }
            },
            move || notify(),
        )?;
        Ok(Self { tuning, job })
    }

    /// The problem.
    pub fn tuning(&self) -> &Tuning {
        &self.tuning
    }

    /// Asks it to stop (the runs in flight are abandoned).
    pub fn cancel(&self) {
        self.job.cancel();
    }

    /// (evaluations done, evaluations the budget runs).
    pub fn progress(&self) -> (usize, usize) {
        (self.job.done(), self.tuning.budget().evaluations())
    }

    /// Running, done or cancelled.
    pub fn state(&self) -> JobState {
        self.job.state(|| {
            self.job
                .results()
                .outcome
                .lock()
                .is_ok_and(|o| o.as_ref().is_some_and(|o| !o.interrupted))
        })
    }

    /// Blocks until the thread has ended (for tests and scripts).
    pub fn wait(&self) {
        self.job.wait();
    }

    /// The best feasible evaluation so far.
    pub fn best(&self) -> Option<Evaluation> {
        self.job.results().best.lock().ok().and_then(|b| b.clone())
    }

    /// The whole search, once it has ended.
    pub fn outcome(&self) -> Option<Outcome> {
        self.job
            .results()
            .outcome
            .lock()
            .ok()
            .and_then(|o| o.clone())
    }

    /// The best configuration so far (its steps those of the search) and its
    /// evaluation.
    pub fn best_config(&self) -> Option<(Config, Evaluation)> {
        let best = self.best()?;
        let config = self.tuning.config(&best.values).ok()?;
        Some((config, best))
    }
}

impl ToolJob for TuneJob {
    fn state(&self) -> JobState {
        TuneJob::state(self)
    }

    fn progress(&self) -> (usize, usize) {
        TuneJob::progress(self)
    }

    fn cancel(&self) {
        TuneJob::cancel(self)
    }

    fn note(state: JobState, done: usize, total: usize) -> String {
        match state {
            JobState::Running => format!("{done} / {total} evaluations"),
            JobState::Done => format!("{done} / {total} evaluations, done"),
            JobState::Cancelled => format!("cancelled after {done} of {total} evaluations"),
        }
    }
}
