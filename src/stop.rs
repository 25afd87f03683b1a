//! When a run must end: a deadline, a cancel flag that another thread (a Ctrl-C handler, the
//! editor's Reset) raises, or both. One [`Stop`] is passed down from the search's step into
//! the subproblems, the keyframe solver and the motion planners, which poll it inside their
//! loops, so that a deadline or a cancel takes effect within a few milliseconds even in the
//! middle of one long query (docs/limits.md).
//!
//! A query that a stop cuts short reports failure; the caller asks [`Stop::stopped`] to tell
//! such a failure from a real one and must not record it as a result of the search.
//!
//! A stop may also carry a [`PauseGate`]: while it is paused, the poll does not return, so the
//! search holds still in the middle of its query and, once resumed, goes on exactly as if it
//! had never paused (the editor's Pause; a run stays reproducible from its seed).

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};

/// A stop condition; the default never stops.
#[derive(Debug, Clone, Default)]
pub struct Stop {
    deadline: Option<Instant>,
    cancel: Option<Arc<AtomicBool>>,
    gate: Option<Arc<PauseGate>>,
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
            ..Self::default()
        }
    }

    /// This stop, and also once `flag` is raised.
    pub fn with_cancel(mut self, flag: Arc<AtomicBool>) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// This stop, holding at `gate` while it is paused.
    pub fn with_gate(mut self, gate: Arc<PauseGate>) -> Self {
        self.gate = Some(gate);
        self
    }

    /// The deadline, if any.
    pub fn deadline(&self) -> Option<Instant> {
        self.deadline
    }

    /// This stop with its deadline replaced (the cancel flag and the gate kept).
    pub fn with_deadline(&self, deadline: Option<Instant>) -> Self {
        Self {
            deadline,
            ..self.clone()
        }
    }

    /// Whether the flag is raised or the deadline has passed. While the gate is paused this
    /// waits (until resumed or cancelled) before it answers.
    pub fn stopped(&self) -> bool {
        if let Some(g) = &self.gate {
            g.hold(self.cancel.as_deref());
        }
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

/// A pause that one thread engages and another, polling a [`Stop`], holds at.
#[derive(Debug, Default)]
pub struct PauseGate {
    state: Mutex<GateState>,
    wake: Condvar,
}

#[derive(Debug, Default)]
struct GateState {
    paused: bool,
    /// Whether a poll is holding at the gate now.
    holding: bool,
    /// Time polls have held in all.
    held: Duration,
}

/// How often a held poll looks at its cancel flag even when nobody wakes it.
const HOLD_RECHECK: Duration = Duration::from_millis(20);

impl PauseGate {
    fn lock(&self) -> MutexGuard<'_, GateState> {
        // The state is plain data, valid whatever a panicking holder left.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Polls from now on hold until [`PauseGate::resume`].
    pub fn pause(&self) {
        self.lock().paused = true;
    }

    /// Lets held polls go on.
    pub fn resume(&self) {
        self.lock().paused = false;
        self.wake.notify_all();
    }

    /// Wakes held polls so that they see a cancel flag raised since.
    pub fn wake(&self) {
        self.wake.notify_all();
    }

    pub fn is_paused(&self) -> bool {
        self.lock().paused
    }

    /// Whether a poll is holding at the gate now (the search is paused inside a step).
    pub fn is_holding(&self) -> bool {
        self.lock().holding
    }

    /// The time polls have held at the gate in all (to leave out of a run's search time).
    pub fn held(&self) -> Duration {
        self.lock().held
    }

    /// Holds while paused and `cancel` is not raised.
    fn hold(&self, cancel: Option<&AtomicBool>) {
        let cancelled = || cancel.is_some_and(|f| f.load(Ordering::Relaxed));
        let mut st = self.lock();
        if !st.paused || cancelled() {
            return;
        }
        let t0 = Instant::now();
        st.holding = true;
        while st.paused && !cancelled() {
            st = match self.wake.wait_timeout(st, HOLD_RECHECK) {
                Ok((g, _)) => g,
                Err(e) => e.into_inner().0,
            };
        }
        st.holding = false;
        st.held += t0.elapsed();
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
            Stop::at(Some(future)).with_deadline(Some(past)).deadline(),
            Some(past)
        );
    }

    #[test]
    fn cancel_flag_is_shared() {
        let flag = Arc::new(AtomicBool::new(false));
        let stop = Stop::never().with_cancel(flag.clone());
        let later = stop.with_deadline(None);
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

    /// Pauses `gate` and polls `stop` on another thread; returns once that poll holds.
    fn held_poll(gate: &PauseGate, stop: &Stop) -> std::thread::JoinHandle<bool> {
        gate.pause();
        let held = {
            let stop = stop.clone();
            std::thread::spawn(move || stop.stopped())
        };
        while !gate.is_holding() {
            std::thread::yield_now();
        }
        held
    }

    #[test]
    fn a_paused_gate_holds_the_poll_until_resumed_or_cancelled() {
        let gate = Arc::new(PauseGate::default());
        let flag = Arc::new(AtomicBool::new(false));
        let stop = Stop::never()
            .with_cancel(flag.clone())
            .with_gate(gate.clone());
        assert!(!stop.stopped(), "an open gate does not hold");
        let held = held_poll(&gate, &stop);
        gate.resume();
        assert!(!held.join().expect("joins"), "resumed, not stopped");
        assert!(!gate.is_holding() && gate.held() > Duration::ZERO);

        let held = held_poll(&gate, &stop);
        flag.store(true, Ordering::Relaxed);
        gate.wake();
        assert!(
            held.join().expect("joins"),
            "a cancel ends the hold and stops"
        );
    }
}
