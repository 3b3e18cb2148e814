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
section "cargo clippy"
cargo clippy --workspace --all-targets --locked -- -D warnings

# Every optimised build here, the Rust tests', the binaries and FMU the Python tests run, and
# maturin's Python package, uses the `ci` profile (Cargo.toml: release code generation with
# debug assertions and overflow checks, no LTO, parallel codegen). Built with the same
# features (workspace_hack/), they compile each dependency once; on two cores that halves the
# run against separate test, release and Python builds.
section "optimised build (ci profile): libraries, FMU cdylib, binaries, examples, tests"
ci=(--profile ci --locked --workspace --exclude isoswarm-py)
cargo build "${ci[@]}" --lib --bins --examples --tests
export ISOSWARM_RELEASE_DIR="${CARGO_TARGET_DIR:-$root/target}/ci"
section "cargo test (ci profile)"
cargo test "${ci[@]}" --no-fail-fast
section "docs build"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet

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
