//! Build-sharing shim of the isoswarm workspace: it has no code. Its dependencies pin the
//! features of crates that several workspace builds share, so that `cargo test --workspace`
//! and maturin's build of the Python package compile them once (see its Cargo.toml).
