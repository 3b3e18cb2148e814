//! Ctrl-C and SIGTERM: the command line's stop flag, which the run loop checks each step.

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Registers SIGINT and SIGTERM handlers that set the returned flag. While it is set, a second
/// signal exits the process at once with status 130.
pub fn stop_on_signals() -> std::io::Result<Arc<AtomicBool>> {
    let flag = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // Order matters: the conditional shutdown sees the flag before this signal sets it.
        signal_hook::flag::register_conditional_shutdown(sig, 130, Arc::clone(&flag))?;
        signal_hook::flag::register(sig, Arc::clone(&flag))?;
    }
    Ok(flag)
}
