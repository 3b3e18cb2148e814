//! Cargo only resolves a crate's build-dependencies when it has a build script; this one
//! exists for that (see Cargo.toml) and does nothing.
fn main() {}
