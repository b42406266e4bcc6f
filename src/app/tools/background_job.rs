//! A tool's work on a background thread: Tools > Gain map's cells and Tools >
//! Auto-tune's search. The thread runs the work on a pool that leaves a core to the
//! window ([`on_background_pool`]), counts what it has done, can be
//! cancelled, and says when it has ended; dropping the job cancels it.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

/// Where a job is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JobState {
    /// The work is running.
    Running,
    /// All of it ran.
    Done,
    /// Cancel stopped it: some of it did not run.
    Cancelled,
}

/// What the thread and the window share: the stop flag, the count of what is done,
/// whether the thread has ended, and the job's own results.
pub struct Shared<T> {
    stop: AtomicBool,
    done: AtomicUsize,
    finished: AtomicBool,
    /// The job's results, filled by the thread as it goes.
    pub results: T,
}

impl<T> Shared<T> {
    /// Set when the job is cancelled: the work stops as soon as it sees it.
    pub fn stop(&self) -> &AtomicBool {
        &self.stop
    }

    /// One more piece (a cell, an evaluation) done.
    pub fn count_one(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
    }
}

/// Work running (or run) on a background thread. Dropping it cancels it.
pub struct BackgroundJob<T> {
    shared: Arc<Shared<T>>,
    handle: Mutex<Option<JoinHandle<()>>>,
}

impl<T: Send + Sync + 'static> BackgroundJob<T> {
    /// Starts `work` on a thread named `name`, with `results` as the shared state it
    /// fills; `notify` is called when the work has ended (the work calls it too, as
    /// it goes, e.g. to repaint). The error says why the thread could not start.
    pub fn start(
        name: &str,
        results: T,
        work: impl FnOnce(&Shared<T>) + Send + 'static,
        notify: impl Fn() + Send + 'static,
    ) -> crate::app::error::AppResult<Self> {
        let shared = Arc::new(Shared {
            stop: AtomicBool::new(false),
            done: AtomicUsize::new(0),
            finished: AtomicBool::new(false),
            results,
        });
        let sh = shared.clone();
        let handle = std::thread::Builder::new()
            .name(name.into())
            .spawn(move || {
                on_background_pool(|| work(&sh));
                sh.finished.store(true, Ordering::Release);
                notify();
            })
            .map_err(|source| crate::app::error::AppError::Thread {
                what: name.to_string(),
                source,
            })?;
        Ok(Self {
            shared,
            handle: Mutex::new(Some(handle)),
        })
    }
}

impl<T> BackgroundJob<T> {
    /// The shared results.
    pub fn results(&self) -> &T {
        &self.shared.results
    }

    /// Asks the work to stop: what is running is abandoned, the rest not started.
    pub fn cancel(&self) {
        self.shared.stop.store(true, Ordering::Relaxed);
    }

    /// How many pieces are done.
    pub fn done(&self) -> usize {
        self.shared.done.load(Ordering::Relaxed)
    }

    /// Whether the thread has ended (all done, or cancelled).
    pub fn finished(&self) -> bool {
        self.shared.finished.load(Ordering::Acquire)
    }

    /// Running; or, once ended, done when `complete` says all of it ran, else
    /// cancelled.
    pub fn state(&self, complete: impl FnOnce() -> bool) -> JobState {
        if !self.finished() {
            JobState::Running
        } else if complete() {
            JobState::Done
        } else {
            JobState::Cancelled
        }
    }

    /// Blocks until the thread has ended (for tests and scripts).
    pub fn wait(&self) {
        let handle = self.handle.lock().ok().and_then(|mut h| h.take());
        if let Some(h) = handle {
            let _ = h.join();
        }
    }
}

impl<T> Drop for BackgroundJob<T> {
    fn drop(&mut self) {
        self.cancel();
    }
}

/// Runs `work` on a rayon pool that leaves one core to the window and the simulation
/// thread (all cores on a one-core machine), its threads at the lowest priority
/// ([`lower_this_threads_priority`]), so that a gain map or a tune in the background
/// does not stall the frames; rayon's global pool if the pool cannot be built.
pub fn on_background_pool<R: Send>(work: impl FnOnce() -> R + Send) -> R {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    match rayon::ThreadPoolBuilder::new()
        .num_threads(cores.saturating_sub(1).max(1))
        .thread_name(|i| format!("tool-{i}"))
        .start_handler(|_| lower_this_threads_priority())
        .build()
    {
        Ok(pool) => pool.install(work),
        Err(_) => work(),
    }
}

/// The nice value of the tools' threads: the lowest priority. Under a software
/// rasterizer the window's frames are CPU work too, and on two cores a gain map at
/// normal priority took a core from them: the median frame was 1.8 times the idle one
/// (`gaitlab app --bench-frames 100 --bench-while gain-map`, issue 23). At nice 19 the
/// tools run in the time the window leaves.
pub const TOOL_NICE: i32 = 19;

/// Sets the calling thread's nice value to [`TOOL_NICE`] (Linux, where each thread has
/// its own; elsewhere nothing). A refusal leaves the priority as it was.
pub fn lower_this_threads_priority() {
    #[cfg(target_os = "linux")]
    {
        // SAFETY: gettid takes no argument; setpriority takes plain integers.
        unsafe {
            let tid = libc::syscall(libc::SYS_gettid) as libc::id_t;
            let _ = libc::setpriority(libc::PRIO_PROCESS, tid, TOOL_NICE);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pool's threads run at the lowest priority; the caller's thread keeps its own.
    #[cfg(target_os = "linux")]
    #[test]
    fn the_tools_threads_run_at_the_lowest_priority() {
        // SAFETY: as in lower_this_threads_priority; getpriority reads an integer.
        let nice = || unsafe {
            let tid = libc::syscall(libc::SYS_gettid) as libc::id_t;
            libc::getpriority(libc::PRIO_PROCESS, tid)
        };
        let before = nice();
        let in_pool = on_background_pool(|| {
            use rayon::prelude::*;
            (0..4).into_par_iter().map(|_| nice()).collect::<Vec<i32>>()
        });
        assert!(in_pool.iter().all(|&n| n == TOOL_NICE), "{in_pool:?}");
        assert_eq!(nice(), before);
    }

    /// The work counts, sees the stop flag, and the job ends as done or cancelled.
    #[test]
    fn a_job_counts_its_work_and_stops_when_cancelled() {
        let job = BackgroundJob::start(
            "test",
            Mutex::new(Vec::new()),
            |sh: &Shared<Mutex<Vec<usize>>>| {
                for i in 0..5 {
                    sh.results.lock().unwrap().push(i);
                    sh.count_one();
                }
            },
            || {},
        )
        .unwrap();
        job.wait();
        assert!(job.finished());
        assert_eq!(job.done(), 5);
        assert_eq!(*job.results().lock().unwrap(), vec![0, 1, 2, 3, 4]);
        assert_eq!(job.state(|| job.done() == 5), JobState::Done);
        assert_eq!(job.state(|| false), JobState::Cancelled);

        // a job that waits for its stop flag ends only once cancelled
        let (tx, rx) = std::sync::mpsc::channel();
        let job = BackgroundJob::start(
            "test",
            (),
            move |sh: &Shared<()>| {
                tx.send(()).unwrap();
                while !sh.stop().load(Ordering::Relaxed) {
                    std::thread::sleep(std::time::Duration::from_millis(1));
                }
            },
            || {},
        )
        .unwrap();
        rx.recv().unwrap();
        assert_eq!(job.state(|| true), JobState::Running);
        job.cancel();
        job.wait();
        assert_eq!(job.state(|| job.done() > 0), JobState::Cancelled);
    }
}
