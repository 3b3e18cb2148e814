//! Helpers shared by the command-line tests.

/// stderr without the set-up progress lines (a stage over a second on a loaded machine).
pub fn without_progress(stderr: &[u8]) -> String {
    String::from_utf8_lossy(stderr)
        .lines()
        .filter(|l| !l.starts_with("set-up: "))
        .map(|l| format!("{l}\n"))
        .collect()
}
