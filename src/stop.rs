//! When a run must end: a deadline, a cancel flag that another thread (a Ctrl-C handler, the
//! editor's Reset) raises, or both. One [`Stop`] is passed down from the search's step into
//! the subproblems, the keyframe solver and the motion planners, which poll it inside their
//! loops, so that a deadline or a cancel takes effect within a few milliseconds even in the
//! middle of one long query (docs/limits.md).
//!
//! A query that a stop cuts short reports failure; the caller asks [`Stop::stopped`] to tell
//! such a failure from a real one and must not record it as a result of the search.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// A stop condition; the default never stops.
#[derive(Debug, Clone, Default)]
pub struct Stop {
    deadline: Option<Instant>,
    cancel: Option<Arc<AtomicBool>>,
}

impl Stop {
    /// Never stops.
    pub fn never() -> Self {
        Self::default()
    }

    /// Stops once `deadline` has passed (never when `None`).
    pub fn at(deadline: Option<Instant>) -> Self {
        Self {
            deadline,
            cancel: None,
        }
    }

    /// This stop, and also once `flag` is raised.
    pub fn with_cancel(mut self, flag: Arc<AtomicBool>) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// The deadline, if any.
    pub fn deadline(&self) -> Option<Instant> {
        self.deadline
    }

    /// The cancel flag, if any.
    pub fn cancel_flag(&self) -> Option<&Arc<AtomicBool>> {
        self.cancel.as_ref()
    }

    /// The same cancel flag with the earlier of the two deadlines.
    pub fn sooner(&self, deadline: Option<Instant>) -> Self {
        let deadline = match (self.deadline, deadline) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        Self {
            deadline,
            cancel: self.cancel.clone(),
        }
    }

    /// This stop with its deadline replaced (the cancel flag kept).
    pub fn with_deadline(&self, deadline: Option<Instant>) -> Self {
        Self {
            deadline,
            cancel: self.cancel.clone(),
        }
    }

    /// Whether the flag is raised or the deadline has passed.
    pub fn stopped(&self) -> bool {
        self.cancel
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
            || self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// A poll for a hot loop: reads the clock once every [`POLL_EVERY`] calls.
    pub fn poll(&self) -> Poll<'_> {
        Poll {
            stop: self,
            countdown: 0,
        }
    }
}

/// Calls of [`Poll::stopped`] per real check (a lattice expansion costs about a microsecond,
/// reading the clock about 25 ns).
pub const POLL_EVERY: u32 = 64;

/// [`Stop::stopped`], checked every [`POLL_EVERY`] calls; once stopped it stays stopped.
#[derive(Debug)]
pub struct Poll<'a> {
    stop: &'a Stop,
    countdown: u32,
}

impl Poll<'_> {
    /// Whether the stop fired (checked on the first call and every [`POLL_EVERY`] calls after).
    pub fn stopped(&mut self) -> bool {
        if self.countdown == u32::MAX {
            return true;
        }
        if self.countdown > 0 {
            self.countdown -= 1;
            return false;
        }
        if self.stop.stopped() {
            self.countdown = u32::MAX;
            return true;
        }
        self.countdown = POLL_EVERY - 1;
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn never_and_deadline() {
        assert!(!Stop::never().stopped());
        let past = Instant::now() - Duration::from_millis(1);
        assert!(Stop::at(Some(past)).stopped());
        let future = Instant::now() + Duration::from_secs(3600);
        assert!(!Stop::at(Some(future)).stopped());
        assert_eq!(
            Stop::at(Some(future)).sooner(Some(past)).deadline(),
            Some(past)
        );
        assert_eq!(Stop::at(None).sooner(Some(future)).deadline(), Some(future));
    }

    #[test]
    fn cancel_flag_is_shared() {
        let flag = Arc::new(AtomicBool::new(false));
        let stop = Stop::never().with_cancel(flag.clone());
        let later = stop.sooner(None);
        assert!(!later.stopped());
        flag.store(true, Ordering::Relaxed);
        assert!(stop.stopped() && later.stopped());
    }

    #[test]
    fn poll_sees_a_cancel_within_poll_every_calls() {
        let flag = Arc::new(AtomicBool::new(false));
        let stop = Stop::never().with_cancel(flag.clone());
        let mut poll = stop.poll();
        assert!(!poll.stopped());
        flag.store(true, Ordering::Relaxed);
        let calls = (1..=POLL_EVERY).find(|_| poll.stopped());
        assert!(calls.is_some(), "not seen within {POLL_EVERY} calls");
        flag.store(false, Ordering::Relaxed);
        assert!(poll.stopped(), "a poll stays stopped");
    }
}
