//! What a long set-up is doing, for a face to show: the set-up code names each stage as it
//! starts ("fitting 5 shapes", "placing 100000 robots"), and a watcher started by a face (the
//! command line) prints a stage that lasts more than a second, so that a long set-up is not
//! mistaken for a hang. With no watcher, naming a stage costs one atomic load.
//!
//! ```
//! use std::time::Duration;
//! use isoswarm_core::stage;
//!
//! let watch = stage::watch(Duration::from_secs(1), |s| eprintln!("set-up: {s}…"));
//! stage::enter(|| "placing 4 robots".into());
//! // … the set-up's work …
//! stage::done();
//! drop(watch);
//! ```

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

/// Watchers alive: stages are only recorded while there is one.
static WATCHERS: AtomicUsize = AtomicUsize::new(0);
/// The current stage, its start and a sequence number (so each is reported once).
static CURRENT: Mutex<Option<(String, Instant, u64)>> = Mutex::new(None);

/// Names the stage the set-up starts now; `describe` runs only if someone watches.
pub fn enter(describe: impl FnOnce() -> String) {
    if WATCHERS.load(Ordering::Relaxed) == 0 {
        return;
    }
    let mut c = CURRENT.lock().unwrap_or_else(|e| e.into_inner());
    let seq = c.as_ref().map_or(0, |s| s.2 + 1);
    *c = Some((describe(), Instant::now(), seq));
}

/// Ends the set-up: no stage is current.
pub fn done() {
    if WATCHERS.load(Ordering::Relaxed) == 0 {
        return;
    }
    *CURRENT.lock().unwrap_or_else(|e| e.into_inner()) = None;
}

/// A watcher: reports each stage that lasts longer than its threshold, once; stops when dropped.
pub struct Watch {
    stop: Arc<(Mutex<bool>, Condvar)>,
    thread: Option<std::thread::JoinHandle<()>>,
}

/// Starts a watcher that calls `report` with a stage's name once it has lasted `after`.
pub fn watch(after: Duration, report: impl Fn(&str) + Send + 'static) -> Watch {
    if WATCHERS.fetch_add(1, Ordering::Relaxed) == 0 {
        // A set-up that failed before `done` while nobody watched leaves no stale stage.
        *CURRENT.lock().unwrap_or_else(|e| e.into_inner()) = None;
    }
    let stop = Arc::new((Mutex::new(false), Condvar::new()));
    let flag = stop.clone();
    let tick = (after / 4).max(Duration::from_millis(10));
    let thread = std::thread::spawn(move || {
        let mut reported: Option<u64> = None;
        let (lock, cv) = &*flag;
        let mut stopped = lock.lock().unwrap_or_else(|e| e.into_inner());
        while !*stopped {
            stopped = cv
                .wait_timeout(stopped, tick)
                .unwrap_or_else(|e| e.into_inner())
                .0;
            let current = CURRENT.lock().unwrap_or_else(|e| e.into_inner()).clone();
            if let Some((name, seq)) = due(current, reported, after, Instant::now()) {
                reported = Some(seq);
                report(&name);
            }
        }
    });
    Watch {
        stop,
        thread: Some(thread),
    }
}

/// The stage to report now, if the current one has lasted `after` and is not reported yet.
fn due(
    current: Option<(String, Instant, u64)>,
    reported: Option<u64>,
    after: Duration,
    now: Instant,
) -> Option<(String, u64)> {
    let (name, since, seq) = current?;
    (reported != Some(seq) && now.saturating_duration_since(since) >= after).then_some((name, seq))
}

impl Drop for Watch {
    fn drop(&mut self) {
        *self.stop.0.lock().unwrap_or_else(|e| e.into_inner()) = true;
        self.stop.1.notify_all();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        if WATCHERS.fetch_sub(1, Ordering::Relaxed) == 1 {
            *CURRENT.lock().unwrap_or_else(|e| e.into_inner()) = None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stage_is_reported_once_when_it_has_lasted_the_threshold() {
        let t0 = Instant::now();
        let second = Duration::from_secs(1);
        let stage = Some(("fitting".to_string(), t0, 3));
        assert_eq!(due(stage.clone(), None, second, t0 + second / 2), None);
        assert_eq!(
            due(stage.clone(), None, second, t0 + second),
            Some(("fitting".to_string(), 3))
        );
        assert_eq!(due(stage.clone(), Some(3), second, t0 + 5 * second), None);
        // The next stage is reported on its own clock.
        let next = Some(("placing".to_string(), t0 + 5 * second, 4));
        assert_eq!(due(next.clone(), Some(3), second, t0 + 5 * second), None);
        assert!(due(next, Some(3), second, t0 + 6 * second).is_some());
        assert_eq!(due(None, None, second, t0 + 9 * second), None);
    }

    #[test]
    fn stages_are_recorded_only_while_watched() {
        // Other tests in this process may watch; this one only checks the unwatched path
        // leaves nothing behind when no watcher exists at all.
        if WATCHERS.load(Ordering::Relaxed) == 0 {
            enter(|| panic!("a stage's name is built only when someone watches"));
        }
        let w = watch(Duration::from_secs(3600), |_| {});
        enter(|| "building".into());
        assert_eq!(
            CURRENT.lock().unwrap().as_ref().map(|c| c.0.as_str()),
            Some("building")
        );
        done();
        assert!(CURRENT.lock().unwrap().is_none());
        // A set-up that fails before `done` leaves nothing for the next watcher to report.
        enter(|| "failing".into());
        drop(w);
        assert!(CURRENT.lock().unwrap().is_none());
    }
}
