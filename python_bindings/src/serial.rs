//! One object, one call at a time: the state of a `SwarmController`, `World` or `Simulation`
//! sits behind a mutex, so that two Python threads calling methods on the same object take
//! turns (a call that releases the GIL, such as `do_step`, keeps the object to itself until it
//! returns) instead of one of them failing with pyo3's "Already borrowed".

use std::sync::{Mutex, MutexGuard};

use pyo3::prelude::*;
use pyo3::sync::MutexExt as _;

/// A value that Python threads use in turn.
#[derive(Debug)]
pub struct Serial<T>(Mutex<T>);

impl<T> Serial<T> {
    /// `value`, to be used in turn.
    pub fn new(value: T) -> Self {
        Self(Mutex::new(value))
    }

    /// The value, once no other thread uses it. The GIL is released while waiting, so the
    /// thread that holds the value can take the GIL back and finish (no deadlock). A call that
    /// panicked is caught before it reaches Python, so the value is still whole: a poisoned
    /// lock is taken as it is.
    pub fn lock(&self) -> MutexGuard<'_, T> {
        Python::attach(|py| self.0.lock_py_attached(py)).unwrap_or_else(|e| e.into_inner())
    }
}
