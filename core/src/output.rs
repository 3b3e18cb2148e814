//! Outputs that appear whole or not at all: written under a temporary name in the same folder
//! and renamed into place once complete, so a failure never replaces a good file with a broken
//! one, and never leaves a half-written file under the name a reader looks for.

use std::io::Write as _;
use std::path::{Path, PathBuf};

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
    /// A partial file for `dest` (nothing is created yet: write to [`Self::path`]).
    pub fn new(dest: &Path) -> Self {
        Self {
            tmp: partial_path(dest),
            dest: dest.to_path_buf(),
            committed: false,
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
        Ok(self.dest.clone())
    }
}

impl Drop for Partial {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.tmp);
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
}
