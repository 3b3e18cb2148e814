//! The committed FMI bindings (`src/bindings/fmi{2,3}.rs`) are what bindgen makes of the
//! standard's headers in `fmi-headers/`, to the byte. Building the FMU then needs no libclang;
//! this test does. `ISOSWARM_BLESS_BINDINGS=1 cargo test -p isoswarm-fmu --test
//! the_fmi_bindings_are_the_standard_headers` rewrites them after a header update.

use std::path::{Path, PathBuf};

/// The one recipe both versions are generated with: the standard's types and constants only
/// (the FMU defines the functions itself and checks each one against its `…TYPE` typedef).
fn generate(version: &str, header: &str) -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fmi-headers")
        .join(version);
    let prefix = format!("{version}.*");
    bindgen::Builder::default()
        .header(dir.join(header).to_str().expect("UTF-8 path"))
        .clang_arg(format!("-I{}", dir.display()))
        .allowlist_type(&prefix)
        .allowlist_var(&prefix)
        .generate()
        .unwrap_or_else(|e| panic!("bindgen on {header}: {e}"))
        .to_string()
}

fn committed(version: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("src/bindings/{version}.rs"))
}

fn check(version: &str, header: &str) {
    let fresh = generate(version, header);
    let path = committed(version);
    if std::env::var_os("ISOSWARM_BLESS_BINDINGS").is_some() {
        std::fs::write(&path, &fresh).unwrap();
        return;
    }
    let old = std::fs::read_to_string(&path).unwrap_or_default();
    if old != fresh {
        let line = old
            .lines()
            .zip(fresh.lines())
            .position(|(a, b)| a != b)
            .map_or(old.lines().count().min(fresh.lines().count()), |i| i);
        panic!(
            "{} differs from bindgen's output for {header} from line {}; \
             regenerate with ISOSWARM_BLESS_BINDINGS=1",
            path.display(),
            line + 1
        );
    }
}

#[test]
fn fmi2_bindings_are_bindgen_of_fmi2_functions_h() {
    check("fmi2", "fmi2Functions.h");
}

#[test]
fn fmi3_bindings_are_bindgen_of_fmi3_functions_h() {
    check("fmi3", "fmi3Functions.h");
}
