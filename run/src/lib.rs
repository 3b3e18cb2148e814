//! One way to run an isoswarm scenario, shared by every face: the command line
//! (`isoswarm run`), Python (`python -m isoswarm run`, `isoswarm.Simulation`) and the swarm
//! FMU's construction.
//!
//! - [`Coupled`]: the scenario's plant (point masses or ER1s in the rapier world) and its
//!   controller, coupled by the core's run loop;
//! - overrides ([`isoswarm_core::scenario::Overrides`]) applied by [`Scenario::apply`], with
//!   one meaning everywhere;
//! - [`run_in_folder`]: the recorded run into a folder (`trace.mcap`), with the state each
//!   phase ended in, and a stop flag instead of signal handling;
//! - [`RunSummary`]: `summary.json` and the per-phase table, the same fields for every face;
//! - [`robot_glyph`]: how robots are drawn in the trace, from the ER1 model's own footprint.
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use std::sync::atomic::AtomicBool;
//! use isoswarm_core::scenario::{Overrides, Scenario};
//!
//! let mut s = Scenario::builtin("er1_split")?;
//! s.apply(&Overrides { seed: Some(3), duration: Some(20.0), ..Overrides::default() })?;
//! let stop = AtomicBool::new(false); // set it from a signal handler to stop early
//! let run = isoswarm_run::run_in_folder(&s, "out/split".as_ref(), &stop, |_| {})?;
//! run.summary.write("out/split".as_ref())?;
//! print!("{}", run.summary.table());
//! # Ok(()) }
//! ```
//!
//! [`Scenario::apply`]: isoswarm_core::scenario::Scenario::apply

mod coupled;
mod folder;
mod summary;

use std::io::Write as _;
use std::path::{Path, PathBuf};

pub use coupled::{Coupled, robot_glyph};
pub use folder::{FolderRun, PhaseEnd, Progress, run_in_folder};
pub use summary::{RunSummary, WallTime, fmt_opt, percent};

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The scenario cannot be built.
    #[error(transparent)]
    Scenario(#[from] isoswarm_core::scenario::ScenarioError),
    /// The run loop stopped on an error.
    #[error(transparent)]
    Component(#[from] isoswarm_core::ComponentError),
    /// The trace cannot be written.
    #[error(transparent)]
    Record(#[from] isoswarm_trace::record::RecordError),
    /// A file or folder cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

/// Writes `bytes` to `path` through a temporary file in the same folder, renamed into place.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    let io = |source| RunError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(format!(".{}.tmp", std::process::id()));
    let tmp = path.with_file_name(name);
    let written = std::fs::File::create(&tmp).and_then(|mut f| {
        f.write_all(bytes)?;
        f.sync_all()
    });
    if let Err(e) = written.and_then(|()| std::fs::rename(&tmp, path)) {
        let _ = std::fs::remove_file(&tmp);
        return Err(io(e));
    }
    Ok(())
}
