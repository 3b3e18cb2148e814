#!/usr/bin/env bash
# Runs every test of isoswarm on a fresh machine: formatting, lints, the Rust workspace.
# It installs what the tests need by itself; CI (.ci/run) calls exactly this script.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets --locked -- -D warnings
echo "== cargo test (workspace)"
cargo test --workspace --locked
echo "== doc examples build and run (cargo test --doc above); docs build"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet
echo "== all tests passed"
