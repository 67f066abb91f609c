//! Running one of the core's studies from Python: on a worker thread inside the rayon pool of
//! `threads=`, while the calling thread (GIL released between polls) forwards progress to the
//! Python callback and turns Ctrl-C, or an exception raised by the callback, into the core's
//! cancel flag ([`ftarm::Control`]), then re-raises it once the study has stopped.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use pyo3::prelude::*;

use ftarm::{AnalysisError, Control};

use crate::errors::to_py;
use crate::pools::Workers;

/// How often the calling thread wakes to report progress and look for Ctrl-C.
const POLL: Duration = Duration::from_millis(50);

/// Progress the worker publishes for the calling thread.
#[derive(Default)]
struct Shared {
    /// (done, total) of the current phase (a study may run several, each with its own total).
    progress: Mutex<(usize, usize)>,
    cancel: AtomicBool,
    /// Set by the worker once the study has returned (before it wakes the caller), so that
    /// the caller does not park for another poll while the worker thread winds down.
    finished: AtomicBool,
}

impl Shared {
    /// Records a report from a worker: reports of one phase may arrive out of order.
    fn publish(&self, done: usize, total: usize) {
        let mut p = self
            .progress
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        *p = if p.1 == total {
            (p.0.max(done), total)
        } else {
            (done, total)
        };
    }

    fn now(&self) -> (usize, usize) {
        *self
            .progress
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

/// Runs `study` with a [`Control`] wired to `progress` (called as `progress(done, total)` on
/// the calling thread) and to KeyboardInterrupt.
pub fn run_study<T: Send>(
    py: Python<'_>,
    threads: Option<usize>,
    progress: Option<&Bound<'_, PyAny>>,
    study: impl FnOnce(Control<'_>) -> Result<T, AnalysisError> + Send,
) -> PyResult<T> {
    let workers = Workers::new(threads)?;
    let shared = Shared::default();
    let caller = std::thread::current();
    let mut reported = (usize::MAX, usize::MAX);
    let mut raised: Option<PyErr> = None;
    let outcome = std::thread::scope(|scope| {
        let worker = scope.spawn(|| {
            let publish = |done: usize, total: usize| shared.publish(done, total);
            let out = workers.install(|| {
                study(Control {
                    progress: &publish,
                    cancel: &shared.cancel,
                })
            });
            shared.finished.store(true, Ordering::Release);
            caller.unpark();
            out
        });
        let mut report = || -> PyResult<()> {
            let now = shared.now();
            if let Some(cb) = progress
                && now.1 > 0
                && now != reported
            {
                reported = now;
                cb.call1(now)?;
            }
            Ok(())
        };
        // `is_finished` too: a study that panicked never sets `finished`.
        while !shared.finished.load(Ordering::Acquire) && !worker.is_finished() {
            py.detach(|| std::thread::park_timeout(POLL));
            if raised.is_none()
                && let Err(e) = py.check_signals().and_then(|()| report())
            {
                shared.cancel.store(true, Ordering::Relaxed);
                raised = Some(e);
            }
        }
        let joined = worker.join();
        if raised.is_none()
            && let Err(e) = report()
        {
            raised = Some(e);
        }
        joined
    });
    let result = match outcome {
        Ok(r) => r,
        // A panic inside the study reaches Python as ftarm.PanicException, never an abort.
        Err(payload) => std::panic::resume_unwind(payload),
    };
    if let Some(e) = raised {
        return Err(e);
    }
    result.map_err(|e| match e {
        AnalysisError::Invalid(e) => to_py(e),
        AnalysisError::Cancelled => {
            pyo3::exceptions::PyKeyboardInterrupt::new_err("the study was cancelled")
        }
    })
}
