"""isoswarm: swarms of robots shaped by interpolated implicit functions.

A Rust implementation of *Controlling Swarms of Robots Using Interpolated Implicit Functions*
(Chaimowicz, Michael, Kumar) with a typed Python face for co-simulation orchestrators:

- :class:`Shape`, :class:`ImplicitFunction`, :class:`Similarity` -- load a shipped shape or fit
  one from NumPy arrays, evaluate value and gradient on ``(N, 2)`` arrays, transform it;
- :class:`SwarmController` -- the controller as a stepping component (variable table, ``get``/
  ``set`` by name or value reference, ``do_step``, ``reset``, ``snapshot``/``restore``);
- :class:`World` -- the ER1 world (rapier2d) as a stepping component, same contract;
- :class:`Simulation` -- a scenario's plant and controller coupled by the native run loop;
- :class:`Recorder` -- the native MCAP recorder, for loops that step the components themselves.
- :func:`run_scenario` -- a scenario run into a folder exactly as ``isoswarm run`` does it
  (trace and ``summary.json``), and :func:`summary_table`, the table it prints;
- :func:`replay` -- a recorded trace replayed against a fresh controller (:class:`ReplayReport`);
- :class:`Sweep` -- a grid of a scenario's values times seeds, run on Dask distributed
  (``isoswarm.sweep``; needs the ``sweep`` extra), each row through :func:`run_row`, the
  scenario with values set by dotted key and a seed.

Every error is an :class:`Error` (:class:`FitError`, :class:`ShapeError`,
:class:`ComponentError`, :class:`ScenarioError`, :class:`RecordError`, :class:`TraceError`,
:class:`InternalError`)
carrying the Rust error's message. Stepping and batched evaluation release the GIL.
"""

from ._isoswarm import (
    ComponentError,
    Error,
    FitError,
    FitReport,
    ImplicitFunction,
    InternalError,
    RecordError,
    Recorder,
    ReplayReport,
    ScenarioError,
    Shape,
    ShapeError,
    Similarity,
    Simulation,
    SwarmController,
    TraceError,
    Variable,
    World,
    __version__,
    figure_style,
    limits,
    replay,
    run_row,
    run_scenario,
    scenario_source,
    summary_table,
)
from .sweep import Sweep, SweepError

__all__ = [
    "ComponentError",
    "Error",
    "FitError",
    "FitReport",
    "ImplicitFunction",
    "InternalError",
    "RecordError",
    "Recorder",
    "ReplayReport",
    "ScenarioError",
    "Shape",
    "ShapeError",
    "Similarity",
    "Simulation",
    "SwarmController",
    "TraceError",
    "Variable",
    "World",
    "__version__",
    "figure_style",
    "limits",
    "replay",
    "Sweep",
    "SweepError",
    "run_row",
    "run_scenario",
    "scenario_source",
    "summary_table",
]
