//! Ctrl-C and SIGTERM: the command line's stop flag, which the run loop checks each step.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The flag the signals set, and which signal came.
pub struct Stop {
    /// Set by SIGINT or SIGTERM.
    pub flag: Arc<AtomicBool>,
    terminated: Arc<AtomicBool>,
}

impl Stop {
    /// The signal that stopped a run, as its summary names it.
    pub fn reason(&self) -> &'static str {
        if self.terminated.load(Ordering::Relaxed) {
            "SIGTERM"
        } else {
            "SIGINT (Ctrl-C)"
        }
    }

    /// The shell's status for a run stopped by the signal: 128 + its number.
    pub fn exit_code(&self) -> i32 {
        if self.terminated.load(Ordering::Relaxed) {
            128 + signal_hook::consts::SIGTERM
        } else {
            128 + signal_hook::consts::SIGINT
        }
    }
}

/// Registers SIGINT and SIGTERM handlers that set the returned flag. While it is set, a second
/// signal exits the process at once with status 130.
pub fn stop_on_signals() -> std::io::Result<Stop> {
    let flag = Arc::new(AtomicBool::new(false));
    let terminated = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // Order matters: the conditional shutdown sees the flag before this signal sets it.
        signal_hook::flag::register_conditional_shutdown(sig, 130, Arc::clone(&flag))?;
        signal_hook::flag::register(sig, Arc::clone(&flag))?;
    }
    signal_hook::flag::register(signal_hook::consts::SIGTERM, Arc::clone(&terminated))?;
    Ok(Stop { flag, terminated })
}

/// Makes a file-size limit (`ulimit -f`, RLIMIT_FSIZE) an error of the write that crosses it
/// (EFBIG, reported in one line like a full disk) instead of SIGXFSZ killing the process
/// mid-write with a core dump.
pub fn file_size_limit_is_an_error() -> std::io::Result<()> {
    signal_hook::flag::register(
        signal_hook::consts::SIGXFSZ,
        Arc::new(AtomicBool::new(false)),
    )
    .map(|_| ())
}

/// For a command that writes its outputs through temporary files and does not stop between
/// steps (`render`, `import`, `replay --report`, `fmu`, `seeds`): Ctrl-C or SIGTERM removes the
/// temporary files in progress and exits with 130 or 143, so a stopped command leaves neither
/// a half-written output nor a hidden `.partial` file.
pub fn remove_partials_on_signals() -> std::io::Result<()> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM])?;
    std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            if let Some(sig) = signals.forever().next() {
                isoswarm_trace::output::remove_partials_and_exit(128 + sig);
            }
        })?;
    Ok(())
}
