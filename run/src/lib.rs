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
//! - [`robot_glyph`]: how robots are drawn in the trace, from the ER1 model's own footprint;
//! - [`live`] and [`steer`]: a run served to viewers and the changes they ask for, and
//!   [`draw`]: the shapes they draw, fitted, kept in the run folder and switched to.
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
pub mod draw;
mod folder;
pub mod live;
pub mod steer;
mod summary;

use std::path::{Path, PathBuf};

pub use coupled::{Coupled, robot_glyph};
pub use folder::{FolderRun, PhaseEnd, Progress, run_in_folder, run_in_folder_live};
pub use summary::{RunSummary, WallTime, density_note, fmt_opt, percent, phase_label};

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

/// The folder a run writes to when none is given: `out/` and the scenario's name, made safe
/// (any character but letters, digits, `-`, `_` and inner dots becomes `_`), so that no name
/// can lead outside `out/`.
pub fn default_out_dir(name: &str) -> PathBuf {
    Path::new("out").join(safe_name(name, "run"))
}

/// `name` made into one safe file name: any character but letters, digits, `-`, `_` and inner
/// dots becomes `_` (so a shape given as `sub/sq.toml` names `sub_sq.toml`, never a folder),
/// leading dots go, and an empty result is `fallback`.
pub fn safe_name(name: &str, fallback: &str) -> String {
    let safe: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    let safe = safe.trim_start_matches('.');
    if safe.is_empty() {
        fallback.to_string()
    } else {
        safe.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_folders_never_leave_out() {
        for (name, want) in [
            ("grasp", "out/grasp"),
            ("../../../x", "out/_.._.._x"),
            ("/etc/passwd", "out/_etc_passwd"),
            ("..", "out/run"),
            ("", "out/run"),
            ("a b/c", "out/a_b_c"),
            ("v1.2", "out/v1.2"),
        ] {
            let d = default_out_dir(name);
            assert_eq!(d, Path::new(want), "{name:?}");
            assert_eq!(d.components().count(), 2, "{name:?}");
        }
    }
}
