"""Shared fixtures: the package must be installed (`pip install ./python_bindings`, or the wheel)."""

import numpy as np
import pytest

import isoswarm


@pytest.fixture(scope="session")
def g_shape() -> isoswarm.Shape:
    return isoswarm.Shape.builtin("G")


@pytest.fixture
def circle_points() -> np.ndarray:
    a = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    return np.column_stack([2 * np.cos(a), 2 * np.sin(a)])
