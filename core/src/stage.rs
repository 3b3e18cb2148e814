//! What a long set-up is doing, for a face to show: the set-up code names each stage as it
//! starts ("fitting 5 shapes", "placing 100000 robots"), and a watcher started by a face (the
//! command line) prints a stage that lasts more than a second, so that a long set-up is not
//! mistaken for a hang. With no watcher, naming a stage costs one atomic load.
//!
//! ```
//! use std::sync::{Arc, Mutex};
//! use std::time::Duration;
//! use isoswarm_core::stage;
//!
//! let seen = Arc::new(Mutex::new(Vec::new()));
//! let log = seen.clone();
//! let watch = stage::watch(Duration::from_millis(50), move |s| log.lock().unwrap().push(s.to_string()));
//! stage::enter(|| "placing 4 robots".into());
//! std::thread::sleep(Duration::from_millis(300));
//! stage::done();
//! drop(watch);
//! assert_eq!(*seen.lock().unwrap(), ["placing 4 robots"]);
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
    WATCHERS.fetch_add(1, Ordering::Relaxed);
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
            if let Some((name, since, seq)) = current
                && reported != Some(seq)
                && since.elapsed() >= after
            {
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

impl Drop for Watch {
    fn drop(&mut self) {
        *self.stop.0.lock().unwrap_or_else(|e| e.into_inner()) = true;
        self.stop.1.notify_all();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        WATCHERS.fetch_sub(1, Ordering::Relaxed);
    }
}
