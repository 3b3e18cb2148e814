//! Helpers shared by the integration tests (included with `mod common;`).
#![allow(dead_code)]

use std::path::PathBuf;

use isoswarm_fmu::{FmiVersion, ModelKind, PackageOptions, build_fmu_with};

/// The cdylib cargo built next to this test binary (`target/<profile>/libisoswarm_fmu.so`).
pub fn test_cdylib() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary path");
    let dir = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target/<profile>");
    let lib = dir.join(isoswarm_fmu::package::CDYLIB_NAME);
    assert!(
        lib.exists(),
        "{} is missing: run `cargo build -p isoswarm-fmu` first (scripts/test-all.sh does)",
        lib.display()
    );
    lib
}

/// Packages an FMU with the test build's cdylib into `dir`.
pub fn package(
    dir: &std::path::Path,
    model: ModelKind,
    version: FmiVersion,
    robots: usize,
) -> PathBuf {
    let out = dir.join(format!("{}_{version:?}_{robots}.fmu", model.identifier()));
    build_fmu_with(
        model,
        version,
        robots,
        &out,
        &PackageOptions {
            cdylib: Some(test_cdylib()),
            ..Default::default()
        },
    )
    .expect("packaging");
    out
}
