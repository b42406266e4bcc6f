//! Long computations without the GIL, stopped by Ctrl+C.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

use pyo3::prelude::*;

/// How often the waiting thread looks for a signal (Ctrl+C).
const POLL: Duration = Duration::from_millis(50);

/// Runs `work` on a thread of its own with the GIL released, while this thread looks
/// for signals: on Ctrl+C it raises `stop` (which `work` must read: the run's sink, a
/// sweep's cells) and, once `work` has returned, gives Python the `KeyboardInterrupt`.
/// A panic in `work` comes back as a `RuntimeError`.
pub fn detached<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&AtomicBool) -> PyResult<T> + Send,
) -> PyResult<T> {
    let stop = AtomicBool::new(false);
    py.detach(|| {
        std::thread::scope(|scope| {
            let (tx, rx) = mpsc::channel();
            let stop = &stop;
            scope.spawn(move || {
                let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(stop)));
                let _ = tx.send(result);
            });
            let mut interrupted: Option<PyErr> = None;
            loop {
                match rx.recv_timeout(POLL) {
                    Ok(Ok(result)) => return interrupted.map_or(result, Err),
                    Ok(Err(_)) | Err(RecvTimeoutError::Disconnected) => {
                        return Err(super::errors::internal("the computation panicked"));
                    }
                    Err(RecvTimeoutError::Timeout) if interrupted.is_none() => {
                        if let Err(e) = Python::attach(|py| py.check_signals()) {
                            stop.store(true, Ordering::Relaxed);
                            interrupted = Some(e);
                        }
                    }
                    Err(RecvTimeoutError::Timeout) => {}
                }
            }
        })
    })
}
