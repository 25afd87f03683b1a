//! Work run without the GIL on a thread of its own while the calling thread watches for
//! signals: Ctrl-C raises the work's cancel flag, which the search polls inside its queries
//! (`subgoal::stop`), so that `KeyboardInterrupt` comes within milliseconds, also in the middle
//! of an iteration.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

use pyo3::prelude::*;

/// How often pending signals are checked while the work runs.
pub const WATCH: Duration = Duration::from_millis(10);

/// Runs `work` to its end, checking for signals every [`WATCH`]; on the first, raises `cancel`
/// (which `work` must poll to end early) and returns that signal's error beside the result.
pub fn watched<T: Send>(
    py: Python<'_>,
    cancel: &AtomicBool,
    work: impl FnOnce() -> T + Send,
) -> (T, Option<PyErr>) {
    std::thread::scope(|s| {
        let (tx, rx) = mpsc::channel::<()>();
        let handle = s.spawn(move || {
            let out = work();
            let _ = tx.send(());
            out
        });
        let mut interrupted = None;
        let mut rx = rx;
        loop {
            // The receiver is not Sync: it goes into the GIL-free wait and comes back.
            let (got, back) = py.detach(move || (rx.recv_timeout(WATCH), rx));
            rx = back;
            match got {
                Ok(()) | Err(RecvTimeoutError::Disconnected) => break,
                Err(RecvTimeoutError::Timeout) => {
                    if interrupted.is_none()
                        && let Err(e) = py.check_signals()
                    {
                        cancel.store(true, Ordering::Relaxed);
                        interrupted = Some(e);
                    }
                }
            }
        }
        let out = match handle.join() {
            Ok(out) => out,
            Err(panic) => std::panic::resume_unwind(panic),
        };
        (out, interrupted)
    })
}
