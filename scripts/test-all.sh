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
section "build sharing (scripts/check_build_sharing.py)"
python3 scripts/check_build_sharing.py
# Every build here, clippy's and rustdoc's checks, the Rust tests, the binaries and FMU the
# Python tests run, and maturin's Python package, uses the `ci` profile (Cargo.toml: release
# code generation with debug assertions and overflow checks, no LTO, parallel codegen). With
# the same features (workspace_hack/, checked above) they compile each dependency, build
# script and proc-macro once instead of once per profile. (The extension-module feature only
# changes how the Python extension links, which clippy does not do.)
ci=(--profile ci --locked)
section "cargo clippy (ci profile)"
cargo clippy "${ci[@]}" --workspace --all-targets -F isoswarm-py/extension-module -- -D warnings
section "optimised build (ci profile): libraries, FMU cdylib, binaries, examples, tests"
ci+=(--workspace --exclude isoswarm-py)
cargo build "${ci[@]}" --lib --bins --examples --tests
export ISOSWARM_RELEASE_DIR="${CARGO_TARGET_DIR:-$root/target}/ci"
section "cargo test (ci profile)"
cargo test "${ci[@]}" --no-fail-fast
section "docs build (ci profile)"
RUSTDOCFLAGS="-D warnings" cargo doc --profile ci --locked --workspace --no-deps --quiet \
    -F isoswarm-py/extension-module

section "Python venv (.venv) with the pinned test tools"
venv="$root/.venv"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install -q --disable-pip-version-check \
    -r python_bindings/requirements-dev.txt -r tests/python/requirements.txt \
    -r tests/python/requirements-fmu.txt
section "maturin develop --profile ci (the isoswarm package)"
(cd python_bindings && VIRTUAL_ENV="$venv" PATH="$venv/bin:$PATH" maturin develop --profile ci --locked -q)
section "pytest"
"$venv/bin/python" -m pytest -q --durations=8 python_bindings/tests tests/python
section "all tests passed"
