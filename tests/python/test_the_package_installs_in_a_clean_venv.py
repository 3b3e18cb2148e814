"""The Python package installs as users install it, into venvs that hold nothing but pip:
from the wheel `maturin build` makes, and from the source tree with `pip install
./python_bindings` (PEP 517, maturin as the build backend). Each venv then imports isoswarm,
evaluates a shipped shape, runs a short scenario and the command line."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# What a user does first: a shape from the package's own data, a short ER1 run, the CLI.
SMOKE = r"""
import numpy as np, isoswarm
g = isoswarm.Shape.builtin("G")
c = g.constraints
on = c[c[:, 2] == 0.0][:, :2]
assert len(on) > 40 and np.abs(g.function.values(on)).max() < 1e-6, "G's fit misses its curve"
sim = isoswarm.Simulation.from_scenario("er1_split", seed=1, duration=2.0)
sim.run()
assert abs(sim.time - 2.0) < 1e-9 and sim.poses.shape == (6, 3)
print("ok", isoswarm.__version__)
"""


def run(*cmd, env=None, timeout=1800):
    done = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, env=env, timeout=timeout)
    assert done.returncode == 0, f"{' '.join(map(str, cmd))} failed:\n{done.stdout}\n{done.stderr}"
    return done.stdout


def clean_venv(path):
    """A venv with only pip in it, made by the interpreter the tests run on."""
    base = getattr(sys, "_base_executable", sys.executable)
    run(base, "-m", "venv", "--clear", path)
    python = Path(path) / "bin" / "python"
    listed = run(python, "-m", "pip", "list", "--format=freeze", "--disable-pip-version-check")
    assert [line.split("==")[0] for line in listed.split()] in (["pip"], ["pip", "setuptools"])
    return python


def check_installed(python, workdir):
    # Run from an empty folder, so only the installed package can be imported.
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    out = subprocess.run([str(python), "-c", SMOKE], capture_output=True, text=True, cwd=workdir,
                         env=env, timeout=600)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("ok ")
    cli = subprocess.run([str(python), "-m", "isoswarm", "--help"], capture_output=True, text=True,
                         cwd=workdir, env=env, timeout=120)
    assert cli.returncode == 0 and "run" in cli.stdout, cli.stderr


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """The wheel scripts/test-all.sh built (ISOSWARM_WHEEL_DIR), or one built here."""
    where = os.environ.get("ISOSWARM_WHEEL_DIR")
    if not where:
        where = tmp_path_factory.mktemp("wheels")
        run(sys.executable, "-m", "maturin", "build", "--release", "--out", where,
            "-m", ROOT / "python_bindings" / "Cargo.toml")
    wheels = sorted(Path(where).glob("isoswarm-*.whl"))
    assert len(wheels) == 1, f"expected one isoswarm wheel in {where}, found {wheels}"
    return wheels[0]


def test_the_wheel_installs_into_a_venv_holding_only_pip(tmp_path, wheel):
    python = clean_venv(tmp_path / "venv")
    run(python, "-m", "pip", "install", "-q", "--disable-pip-version-check", wheel)
    check_installed(python, tmp_path)


def test_pip_install_of_the_source_tree_builds_and_installs_the_package(tmp_path):
    python = clean_venv(tmp_path / "venv")
    env = dict(os.environ)
    # The same build as a user's `pip install ./python_bindings`, in the test suite's cargo
    # profile so that it reuses the suite's compiled crates instead of building them again.
    if os.environ.get("ISOSWARM_WHEEL_DIR"):
        env["MATURIN_PEP517_ARGS"] = "--profile ci --locked"
    run(python, "-m", "pip", "install", "-q", "--disable-pip-version-check", ROOT / "python_bindings",
        env=env)
    check_installed(python, tmp_path)
