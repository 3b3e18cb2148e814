#!/usr/bin/env bash
# Builds the isoswarm Python package into a venv and runs its tests (python_bindings/tests).
# Usage: scripts/test-python.sh [VENV]   (default .venv-py; needs python3 >= 3.11)
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${1:-.venv-py}"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install -q -r python_bindings/requirements-dev.txt
(cd python_bindings && VIRTUAL_ENV="$PWD/../$venv" PATH="$PWD/../$venv/bin:$PATH" maturin develop --release -q)
cd python_bindings && "../$venv/bin/python" -m pytest -q tests
