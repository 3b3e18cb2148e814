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

# Two tests need libclang: the FMI importer test (the `fmi` crate runs bindgen when it builds)
# and the check that the committed FMI bindings are bindgen's output of the standard headers.
# Nothing else does. Detect what bindgen loads (libclang.so or libclang-N.so, not
# libclang-cpp) and clang's own headers (stddef.h), and install them when either is missing.
have_libclang() {
    ldconfig -p 2>/dev/null | grep -qE '[[:space:]]libclang(-[0-9.]+)?\.so' &&
        compgen -G '/usr/lib/llvm-*/lib/clang/*/include/stddef.h' >/dev/null
}
# The page tests drive a real browser: Debian's Chromium, through Playwright (pinned in
# tests/python/requirements.txt), which is pointed at it and never downloads one.
export ISOSWARM_CHROMIUM="${ISOSWARM_CHROMIUM:-/usr/bin/chromium}"
missing=()
have_libclang || missing+=(libclang-dev)
[ -x "$ISOSWARM_CHROMIUM" ] || missing+=(chromium)
if [ ${#missing[@]} -gt 0 ]; then
    section "apt-get install ${missing[*]} (bindgen's libclang for two tests; the browser for the page tests)"
    sudo=()
    [ "$(id -u)" = 0 ] || sudo=(sudo)
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
    have_libclang || { echo "libclang-dev installed, but bindgen's libclang is still missing" >&2; exit 1; }
    [ -x "$ISOSWARM_CHROMIUM" ] || { echo "chromium installed, but $ISOSWARM_CHROMIUM is missing" >&2; exit 1; }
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
section "maturin build --profile ci (the isoswarm wheel)"
# The tests install the package as users do: from the wheel (and, in
# tests/python/test_the_package_installs_in_a_clean_venv.py, into clean venvs).
export ISOSWARM_WHEEL_DIR="${CARGO_TARGET_DIR:-$root/target}/wheels-ci"
rm -rf "$ISOSWARM_WHEEL_DIR"
(cd python_bindings && "$venv/bin/maturin" build --profile ci --locked -q --out "$ISOSWARM_WHEEL_DIR")
"$venv/bin/pip" install -q --disable-pip-version-check --force-reinstall --no-deps \
    "$ISOSWARM_WHEEL_DIR"/isoswarm-*.whl
section "pytest"
"$venv/bin/python" -m pytest -q --durations=8 python_bindings/tests tests/python
section "all tests passed"
