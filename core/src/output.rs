//! Outputs that appear whole or not at all: written under a temporary name in the same folder
//! and renamed into place once complete, so a failure never replaces a good file with a broken
//! one, and never leaves a half-written file under the name a reader looks for.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// The temporary files of this process's [`Partial`]s that are not yet committed or removed,
/// so that a stop by a signal can remove them ([`remove_partials_and_exit`]).
static OPEN: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn open_partials() -> MutexGuard<'static, Vec<PathBuf>> {
    OPEN.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes the temporary file of every [`Partial`] in progress, then exits the process with
/// `code`. No new partial file can appear meanwhile: the list stays locked until the exit.
/// For a signal handler's thread (Ctrl-C, SIGTERM), so that a stopped command leaves no
/// hidden `.partial` file behind.
pub fn remove_partials_and_exit(code: i32) -> ! {
    let open = open_partials();
    for p in open.iter() {
        let _ = std::fs::remove_file(p);
    }
    std::process::exit(code)
}

/// Removes the temporary files that earlier processes left for `dest` (killed before they
/// could remove them, by SIGKILL for example): those named by [`partial_path`] with the id of
/// a process that no longer runs. Where process ids cannot be checked (no `/proc`), nothing.
pub fn remove_stale_partials(dest: &Path) {
    let proc_fs = Path::new("/proc/self");
    if !proc_fs.exists() {
        return;
    }
    let Some(name) = dest.file_name() else {
        return;
    };
    let prefix = format!(".{}.", name.to_string_lossy());
    let dir = match dest.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let file = e.file_name();
        let file = file.to_string_lossy();
        let Some(pid) = file
            .strip_prefix(&prefix)
            .and_then(|rest| rest.strip_suffix(".partial"))
            .and_then(|pid| pid.parse::<u32>().ok())
        else {
            continue;
        };
        if pid != std::process::id()
            && !Path::new("/proc").join(pid.to_string()).exists()
            && e.file_type().is_ok_and(|t| t.is_file())
        {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

/// The temporary name `path` is written under: hidden, in the same folder (so the rename stays
/// on one file system), and unique to this process.
pub fn partial_path(path: &Path) -> PathBuf {
    let mut name = std::ffi::OsString::from(".");
    name.push(path.file_name().unwrap_or_default());
    name.push(format!(".{}.partial", std::process::id()));
    path.with_file_name(name)
}

/// Whether `a` and `b` name the same file (`b` need not exist yet).
pub fn same_file(a: &Path, b: &Path) -> bool {
    fn canonical(p: &Path) -> Option<PathBuf> {
        if let Ok(c) = p.canonicalize() {
            return Some(c);
        }
        // Not there yet: its folder's canonical path and its name.
        let parent = match p.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.canonicalize().ok()?,
            _ => std::env::current_dir().ok()?,
        };
        Some(parent.join(p.file_name()?))
    }
    match (canonical(a), canonical(b)) {
        (Some(x), Some(y)) => x == y,
        _ => false,
    }
}

/// A file being written under [`partial_path`]; [`Partial::commit`] renames it into place,
/// dropping it uncommitted removes it.
#[derive(Debug)]
pub struct Partial {
    tmp: PathBuf,
    dest: PathBuf,
    committed: bool,
}

/// Refuses an output path that exists and is not a regular file (a device such as
/// `/dev/full`, a FIFO, a folder, a socket): renaming over it would replace it with a file.
/// A missing path, or a regular file (or a link to one), is fine.
pub fn check_output(dest: &Path) -> std::io::Result<()> {
    match std::fs::metadata(dest) {
        Ok(m) if !m.is_file() => Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "{} is not a regular file ({}): refusing to replace it",
                dest.display(),
                crate::limits::file_kind(&m)
            ),
        )),
        _ => Ok(()),
    }
}

impl Partial {
    /// A partial file for `dest` (nothing is created yet: write to [`Self::path`]). Partial
    /// files that killed processes left for `dest` are removed first.
    pub fn new(dest: &Path) -> Self {
        remove_stale_partials(dest);
        let tmp = partial_path(dest);
        open_partials().push(tmp.clone());
        Self {
            tmp,
            dest: dest.to_path_buf(),
            committed: false,
        }
    }

    fn forget(&self) {
        let mut open = open_partials();
        if let Some(i) = open.iter().rposition(|p| *p == self.tmp) {
            open.swap_remove(i);
        }
    }

    /// [`Self::new`] for an output that [`check_output`] accepts, and its temporary file,
    /// created.
    pub fn create(dest: &Path) -> std::io::Result<(Self, std::fs::File)> {
        check_output(dest)?;
        let p = Self::new(dest);
        let f = std::fs::File::create(p.path())?;
        Ok((p, f))
    }

    /// Where to write.
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Renames the finished file into place.
    pub fn commit(mut self) -> std::io::Result<PathBuf> {
        // Checked again: the path may have become a device or a FIFO while the file was written.
        check_output(&self.dest)?;
        std::fs::rename(&self.tmp, &self.dest)?;
        self.committed = true;
        self.forget();
        Ok(self.dest.clone())
    }
}

impl Drop for Partial {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.tmp);
            self.forget();
        }
    }
}

/// Writes `bytes` to `path` through a [`Partial`] file, synced before the rename.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let (p, mut f) = Partial::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()?;
    drop(f);
    p.commit().map(|_| ())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_uncommitted_file_leaves_nothing_and_a_committed_one_replaces_the_old() {
        let dir = std::env::temp_dir().join(format!("isoswarm-partial-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let dest = dir.join("out.txt");
        std::fs::write(&dest, "old").unwrap();
        {
            let p = Partial::new(&dest);
            std::fs::write(p.path(), "half").unwrap();
        }
        assert_eq!(std::fs::read_to_string(&dest).unwrap(), "old");
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            1,
            "no partial file left"
        );
        write_atomically(&dest, b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&dest).unwrap(), "new");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        assert!(same_file(&dest, &dir.join(".").join("out.txt")));
        assert!(same_file(&dir.join("not-yet"), &dir.join("not-yet")));
        assert!(!same_file(&dest, &dir.join("other.txt")));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_partial_file_left_by_a_dead_process_is_removed_by_the_next_writer() {
        let dir = std::env::temp_dir().join(format!("isoswarm-stale-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let dest = dir.join("out.gif");
        // Above the kernel's largest process id (2^22): no process runs under it.
        let stale = dir.join(".out.gif.4194305.partial");
        let alive = dir.join(format!(".out.gif.{}.partial", std::process::id()));
        let other = dir.join(".other.gif.4194305.partial");
        for p in [&stale, &alive, &other] {
            std::fs::write(p, "half").unwrap();
        }
        write_atomically(&dest, b"new").unwrap();
        assert!(
            !stale.exists(),
            "the dead process's partial file is removed"
        );
        assert!(other.exists(), "another output's partial file stays");
        assert!(
            !alive.exists(),
            "this process's own partial file was the temporary one"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
