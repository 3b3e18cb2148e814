#!/usr/bin/env bash
# Runs every test of isoswarm on a fresh machine: formatting, lints, the Rust workspace, then
# the Python side (the isoswarm package built by maturin into a venv, and the independent
# readers: the Python `mcap` package). It installs what the tests need itself (a venv with the
# pinned tools from PyPI); CI (.ci/run) calls exactly this script.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
# Each section's start, in minutes and seconds since the script began: where CI time goes.
section() { printf '== [%dm%02ds] %s\n' $((SECONDS / 60)) $((SECONDS % 60)) "$*"; }

# bindgen (fmi-sys, the FMI C types) needs libclang.
if ! ldconfig -p 2>/dev/null | grep -q libclang; then
    section "apt-get install libclang-dev"
    if [ "$(id -u)" = 0 ]; then
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev >/dev/null
    else
        sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev >/dev/null
    fi
fi

section "cargo fmt --check"
cargo fmt --all -- --check
section "cargo clippy"
cargo clippy --workspace --all-targets --locked -- -D warnings
section "cargo test (workspace)"
# The FMU tests package the cdylib itself, which `cargo test` does not build.
cargo build -p isoswarm-fmu --locked
cargo test --workspace --locked --no-fail-fast
section "docs build"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet

section "Python venv (.venv) with the pinned test tools"
venv="$root/.venv"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install -q --disable-pip-version-check \
    -r python_bindings/requirements-dev.txt -r tests/python/requirements.txt \
    -r tests/python/requirements-fmu.txt
# The optimised builds the Python tests use come from the `ci` profile (Cargo.toml: release
# code generation, no LTO, parallel codegen), which compiles several times faster than
# `--release` on two cores and computes the same bits.
section "maturin develop --profile ci (the isoswarm package)"
(cd python_bindings && VIRTUAL_ENV="$venv" PATH="$venv/bin:$PATH" maturin develop --profile ci --locked -q)
section "optimised binaries the Python tests run (one cargo invocation)"
# One build for all of them: cargo unifies features once and keeps both cores busy, where
# each test building its own binary would resolve, compile and link separately.
cargo build --profile ci --locked -q -p isoswarm -p isoswarm-core -p isoswarm-fmu \
    --lib --bin isoswarm --example record_sample \
    --example build_fmu --example reference_run --example swarm_reference
export ISOSWARM_RELEASE_DIR="${CARGO_TARGET_DIR:-$root/target}/ci"
section "pytest"
"$venv/bin/python" -m pytest -q --durations=8 python_bindings/tests tests/python
section "all tests passed"
