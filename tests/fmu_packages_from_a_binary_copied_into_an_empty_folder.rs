//! `isoswarm fmu` works from a binary copied anywhere, with no source tree: it finds the FMU
//! library installed beside itself, never runs cargo, and writes nothing but `--out`. Copied
//! alone, it says in one line where it looked for the library.

use std::path::{Path, PathBuf};
use std::process::Command;

mod cli_support;
use cli_support::without_progress;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-installed-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The copied binary, run in `cwd` with no cargo on PATH and no variable pointing back at the
/// build.
fn run_copy(bin: &Path, cwd: &Path, out: &Path) -> std::process::Output {
    Command::new(bin)
        .current_dir(cwd)
        .env_clear()
        .env("PATH", "/nonexistent")
        .args([
            "fmu", "--model", "swarm", "--robots", "4", "--fmi", "2", "--out",
        ])
        .arg(out)
        .output()
        .unwrap()
}

fn names(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn a_copied_binary_with_the_library_beside_it_packages_an_fmu() {
    let built = Path::new(env!("CARGO_BIN_EXE_isoswarm"));
    let lib = built.with_file_name(isoswarm_fmu::package::CDYLIB_NAME);
    assert!(
        lib.is_file(),
        "{} is built with the binaries",
        lib.display()
    );
    let d = tmp("with-lib");
    let bin_dir = d.join("bin");
    std::fs::create_dir_all(&bin_dir).unwrap();
    std::fs::copy(built, bin_dir.join("isoswarm")).unwrap();
    std::fs::copy(&lib, bin_dir.join(isoswarm_fmu::package::CDYLIB_NAME)).unwrap();
    let work = d.join("work");
    std::fs::create_dir_all(&work).unwrap();
    let out = run_copy(&bin_dir.join("isoswarm"), &work, Path::new("s.fmu"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(names(&work), ["s.fmu"]);
    assert_eq!(
        names(&bin_dir),
        ["isoswarm", isoswarm_fmu::package::CDYLIB_NAME]
    );
    let zip = std::fs::read(work.join("s.fmu")).unwrap();
    let packaged = std::fs::read(&lib).unwrap();
    assert!(zip.starts_with(b"PK"), "a zip archive");
    let entry = b"binaries/linux64/isoswarm_swarm.so";
    assert!(
        zip.windows(entry.len()).any(|w| w == entry),
        "the library is in the FMU"
    );
    assert!(zip.len() > packaged.len() / 10);
}

#[test]
fn a_copied_binary_without_the_library_says_where_it_looked() {
    let d = tmp("alone");
    std::fs::copy(env!("CARGO_BIN_EXE_isoswarm"), d.join("isoswarm")).unwrap();
    let out = run_copy(&d.join("isoswarm"), &d, Path::new("s.fmu"));
    let err = without_progress(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("libisoswarm_fmu.so is not in") && err.contains("beside the isoswarm binary"),
        "{err}"
    );
    assert_eq!(names(&d), ["isoswarm"]);
}
