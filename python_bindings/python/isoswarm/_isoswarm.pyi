"""Type stubs of the native extension ``isoswarm._isoswarm`` (re-exported by ``isoswarm``)."""

from os import PathLike
from typing import Any, Literal, Sequence, TypeAlias, TypedDict

import numpy as np
import numpy.typing as npt

__version__: str

FloatArray: TypeAlias = npt.NDArray[np.float64]
ArrayLike: TypeAlias = npt.ArrayLike
StrPath: TypeAlias = str | PathLike[str]
Transform: TypeAlias = "Similarity | tuple[float, float, float, float] | None"
Key: TypeAlias = str | int

class Error(Exception):
    """Base class of every error raised by isoswarm."""

class FitError(Error):
    """A thin-plate-spline fit was refused."""

class ShapeError(Error):
    """A shape name, file or specification was refused."""

class ComponentError(Error):
    """A component call was refused (unknown variable, wrong type/length, bad value, step or snapshot)."""

class ScenarioError(Error):
    """A scenario was refused; the message names file, line and column when known."""

class RecordError(Error):
    """Writing an MCAP recording failed."""

class InternalError(Error):
    """A Rust panic caught at the Python boundary (a bug)."""

class TraceError(Error):
    """A trace could not be read or replayed; the message names the file and the channel or byte offset."""

def _panic_for_test(message: str) -> None:
    """Panics in Rust on purpose; raises InternalError (for the tests)."""

def limits() -> dict[str, float]:
    """The limits every face shares that Python checks itself, by name: ``max_seeds``,
    ``max_sweep_values``, ``max_sweep_runs``, ``max_input_bytes``, ``max_steps``, ``max_rate_hz``."""

class Similarity:
    """A similarity transform ``q = scale * R(rotation) * p + (tx, ty)``."""

    def __init__(self, tx: float = 0.0, ty: float = 0.0, rotation: float = 0.0, scale: float = 1.0) -> None: ...
    @property
    def tx(self) -> float:
        """Translation x (m)."""
    @property
    def ty(self) -> float:
        """Translation y (m)."""
    @property
    def rotation(self) -> float:
        """Rotation (rad), counter-clockwise."""
    @property
    def scale(self) -> float:
        """Uniform scale."""
    def apply(self, points: ArrayLike) -> FloatArray:
        """Maps shape-frame points ``(N, 2)`` to the world."""
    def invert(self, points: ArrayLike) -> FloatArray:
        """Maps world points ``(N, 2)`` back to the shape frame."""

class FitReport:
    """What a fit measured about its linear system."""

    @property
    def constraints(self) -> int: ...
    @property
    def condition(self) -> float: ...
    @property
    def max_relative_residual(self) -> float: ...

class ImplicitFunction:
    """A thin-plate-spline implicit function: 0 on the curve, negative inside, positive outside."""

    @staticmethod
    def fit(on_curve: ArrayLike, inside: ArrayLike | None = None, outside: ArrayLike | None = None,
            *, value: float = 1.0) -> ImplicitFunction:
        """Fits through on-curve ``(M, 2)``, inside and outside ``(K, 2)`` or ``(K, 3)`` points."""
    @staticmethod
    def from_constraints(constraints: ArrayLike) -> ImplicitFunction:
        """Fits through ``(M, 3)`` rows ``(x, y, value)``."""
    @staticmethod
    def from_parts(centres: ArrayLike, weights: ArrayLike, affine: tuple[float, float, float]) -> ImplicitFunction:
        """Builds from solved parameters."""
    @staticmethod
    def affine(a0: float, a1: float, a2: float) -> ImplicitFunction:
        """The affine function ``a0 + a1 x + a2 y``."""
    def evaluate(self, points: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """``(f (N,), grad (N, 2))`` at points ``(N, 2)``; GIL released."""
    def evaluate_xy(self, x: ArrayLike, y: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(f, gx, gy)`` at coordinate arrays ``(N,)``; GIL released."""
    def values(self, points: ArrayLike) -> FloatArray:
        """Values at points ``(N, 2)``."""
    def __call__(self, points: ArrayLike) -> FloatArray: ...
    def value(self, x: float, y: float) -> float: ...
    def gradient(self, x: float, y: float) -> tuple[float, float]: ...
    def transformed(self, transform: Transform = None, *, tx: float = 0.0, ty: float = 0.0,
                    rotation: float = 0.0, scale: float = 1.0) -> ImplicitFunction:
        """``f_T(q) = s f(T^-1 q)`` without refitting."""
    def grid(self, bounds: tuple[float, float, float, float], nx: int = 200, ny: int = 200) -> FloatArray:
        """Values on a regular grid ``(ny, nx)`` over ``bounds = (min_x, min_y, max_x, max_y)``
        (the former ``grid(x0, x1, y0, y1, nx, ny)`` still works, with a ``DeprecationWarning``)."""
    def zero_contour(self, bounds: tuple[float, float, float, float], resolution: float = 0.04) -> list[FloatArray]:
        """The zero contour as ``(K, 2)`` polylines."""
    @property
    def centres(self) -> FloatArray: ...
    @property
    def weights(self) -> FloatArray: ...
    @property
    def affine_part(self) -> tuple[float, float, float]: ...
    @property
    def report(self) -> FitReport | None: ...
    def __len__(self) -> int: ...

class Shape:
    """A shape: outlines, sampled constraints and the fitted function."""

    @staticmethod
    def builtin_names() -> list[str]: ...
    @staticmethod
    def builtin(name: str) -> Shape: ...
    @staticmethod
    def load(name_or_path: StrPath) -> Shape: ...
    @staticmethod
    def from_file(path: StrPath) -> Shape: ...
    @staticmethod
    def from_toml(text: str, origin: str = "<string>") -> Shape: ...
    @staticmethod
    def from_polygons(name: str, outlines: Sequence[ArrayLike], *, on_curve: int = 60, inside: int = 0,
                      outside: int = 0, normal_offset: float = 0.5) -> Shape: ...
    @property
    def check(self) -> dict[str, Any]: ...
    @staticmethod
    def circle(cx: float, cy: float, r: float, on_curve: int = 16) -> Shape: ...
    @staticmethod
    def ellipse(cx: float, cy: float, a: float, b: float, rotation: float = 0.0, on_curve: int = 24) -> Shape: ...
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def outlines(self) -> list[FloatArray]: ...
    @property
    def constraints(self) -> FloatArray: ...
    @property
    def function(self) -> ImplicitFunction: ...
    @property
    def report(self) -> FitReport: ...
    @property
    def bounds(self) -> tuple[float, float, float, float]: ...
    @property
    def outline_length(self) -> float: ...
    def contains(self, x: float, y: float) -> bool: ...
    def signed_distance(self, x: float, y: float) -> float: ...
    def evaluate(self, points: ArrayLike) -> tuple[FloatArray, FloatArray]: ...
    def transformed(self, transform: Transform = None, *, tx: float = 0.0, ty: float = 0.0,
                    rotation: float = 0.0, scale: float = 1.0) -> ImplicitFunction: ...

class Variable:
    """One row of a component's variable table."""

    @property
    def name(self) -> str: ...
    @property
    def value_reference(self) -> int: ...
    @property
    def causality(self) -> Literal["parameter", "structuralParameter", "input", "output", "local"]: ...
    @property
    def variability(self) -> Literal["fixed", "tunable", "discrete", "continuous"]: ...
    @property
    def type(self) -> Literal["real", "integer", "boolean"]: ...
    @property
    def dtype(self) -> Literal["float64", "int64", "bool"]: ...
    @property
    def unit(self) -> str | None: ...
    @property
    def start(self) -> float: ...
    @property
    def description(self) -> str: ...
    @property
    def shape(self) -> list[int]: ...
    @property
    def dim_names(self) -> list[str]: ...
    @property
    def size(self) -> int: ...
    @property
    def is_array(self) -> bool: ...

Value: TypeAlias = float | int | bool | npt.NDArray[Any]

class _Component:
    """The component contract shared by SwarmController and World (not a runtime class)."""

    @property
    def robots(self) -> int: ...
    @property
    def max_neighbours(self) -> int: ...
    @property
    def time(self) -> float: ...
    @property
    def variables(self) -> list[Variable]: ...
    @property
    def inputs(self) -> list[Variable]: ...
    @property
    def outputs(self) -> list[Variable]: ...
    @property
    def parameters(self) -> list[Variable]: ...
    def variable(self, key: Key) -> Variable: ...
    def get(self, key: Key, start: int = 0, count: int | None = None) -> Value: ...
    def get_into(self, key: Key, out: npt.NDArray[Any], start: int = 0) -> None: ...
    def set(self, key: Key, value: Value | ArrayLike, start: int = 0) -> None: ...
    def set_many(self, values: dict[Key, Value | ArrayLike]) -> None: ...
    def do_step(self, t: float, dt: float) -> None: ...
    def reset(self) -> None: ...
    def snapshot(self) -> bytes: ...
    def restore(self, state: bytes) -> None: ...

class SwarmController(_Component):
    """The paper's decentralised controller as a stepping component."""

    def view(self, key: Key) -> np.ndarray:
        """A zero-copy NumPy view of an array variable: float64, bool (``active``, ``trapped``)
        or uint32 (``neighbour_count``); inputs writable, outputs read-only."""

    def __init__(self, robots: int, shapes: Sequence[str | Shape | ImplicitFunction | tuple[str, ImplicitFunction]] | None = None,
                 *, max_neighbours: int = 8, model: Literal["point-mass", "er1"] = "point-mass",
                 params: dict[str, Any] | None = None, seed: int = 0,
                 robot: Literal["point-mass", "unicycle", "er1"] | None = None) -> None:
        """``robot=`` is the deprecated spelling of ``model=`` (a ``DeprecationWarning``)."""
    @property
    def model(self) -> Literal["point-mass", "er1"]: ...
    def select(self, shape: int | str, transform: Transform = None) -> None: ...
    def set_function(self, function: ImplicitFunction) -> None: ...
    @property
    def library(self) -> list[str]: ...
    @property
    def shape_index(self) -> int: ...
    @property
    def transform(self) -> Similarity: ...
    @property
    def function(self) -> ImplicitFunction: ...
    @property
    def params(self) -> dict[str, Any]: ...
    def set_params(self, params: dict[str, Any]) -> None: ...
    @property
    def wheel_speeds(self) -> FloatArray: ...

class Recorder:
    """The native MCAP recorder for an orchestrator that steps a SwarmController itself."""

    def __init__(self, path: StrPath, controller: SwarmController, *, name: str = "python",
                 arena: tuple[float, float, float, float] = (-12.0, -12.0, 12.0, 12.0),
                 truth_hz: float = 10.0, scene_hz: float = 10.0,
                 model: Literal["point-mass", "er1"] | None = None, control_dt: float | None = None,
                 live: bool | str | None = None, public: bool = False,
                 robot: Literal["box", "sphere"] | None = None) -> None:
        """Create the trace; with `live` (True for 127.0.0.1:8765, or "HOST:PORT") every
        message also streams to Foxglove viewers as it is logged."""
    @property
    def live_address(self) -> str | None:
        """The ws:// address the recording streams to, or None."""
    def log_controller(self, t: float, controller: SwarmController) -> None:
        """Log the step that started at t: switch, parameters, inputs and outputs."""
    def log_truth(self, t: float, poses: ArrayLike, velocities: ArrayLike | None = None,
                  active: ArrayLike | None = None) -> bool:
        """Log ground-truth poses (N, 3) and the scene; False when the rate skipped it."""
    @property
    def finished(self) -> bool: ...
    def finish(self) -> dict[str, Any]:
        """Finish the file; returns path, bytes, messages per topic, chunks, time range."""
    def __enter__(self) -> Recorder: ...
    def __exit__(self, *exc: object) -> bool: ...

class World(_Component):
    """The ER1 world (rapier2d) as a stepping component."""

    def __init__(self, poses: ArrayLike, *, arena: float | tuple[float, float, float, float] | None = None,
                 physics_hz: float = 60.0, sensing_range: float = 2.0, max_neighbours: int = 8,
                 seed: int = 0, solver_iterations: int = 4) -> None: ...
    @staticmethod
    def from_scenario(scenario: StrPath | None = None, *, seed: int | None = None,
                      robots: int | None = None) -> World: ...
    @property
    def physics_dt(self) -> float: ...
    def snapshot(self) -> bytes:
        """The whole world state (rapier bodies and contacts, odometry, noise generators, held
        inputs, sensed outputs, time); ``restore`` of it continues bit for bit."""
    def restore(self, state: bytes) -> None:
        """Restores a ``snapshot`` of a world built with the same arguments; raises
        ``ComponentError`` (and changes nothing) for other bytes or another robot count."""

class StepMetrics(TypedDict):
    t: float
    robots: int
    energy: float
    lyapunov: float
    mean_distance: float
    max_distance: float
    fraction_within: float

class PhaseSummary(TypedDict):
    shape: str
    start_s: float
    end_s: float
    convergence_time_s: float | None
    fraction_within_delta: float
    delta_m: float
    spacing_cv: float | None
    spacing_cv_along_contour: float | None
    coverage: float
    mean_distance_m: float
    max_distance_m: float
    robots_per_contour: list[int]
    energy: float

class Simulation:
    """A scenario's plant and controller coupled by the native run loop."""

    def __init__(self, shapes: Sequence[StrPath | Shape] | StrPath | Shape | None = None, *, robots: int = 30,
                 model: Literal["point-mass", "er1"] = "point-mass", seed: int = 0, duration: float = 60.0,
                 switch_every: float = 30.0, region: float = 8.0, arena: float = 12.0,
                 controller: dict[str, Any] | None = None, controller_hz: float = 10.0,
                 physics_hz: float = 100.0, delta: float = 0.2, solver_iterations: int = 4) -> None: ...
    @staticmethod
    def from_scenario(scenario: StrPath | None = None, *, seed: int | None = None, robots: int | None = None,
                      duration: float | None = None) -> Simulation: ...
    @staticmethod
    def from_toml(text: str, origin: str = "<string>", *, seed: int | None = None, robots: int | None = None,
                  duration: float | None = None) -> Simulation: ...
    @staticmethod
    def scenario_names() -> list[str]: ...
    @property
    def name(self) -> str: ...
    @property
    def model(self) -> Literal["point-mass", "er1"]: ...
    @property
    def seed(self) -> int: ...
    @property
    def duration(self) -> float: ...
    @property
    def control_dt(self) -> float: ...
    @property
    def time(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def slots(self) -> int: ...
    @property
    def robots(self) -> int: ...
    @property
    def poses(self) -> FloatArray: ...
    @property
    def velocities(self) -> FloatArray: ...
    @property
    def active(self) -> npt.NDArray[np.bool_]: ...
    @property
    def distances(self) -> FloatArray: ...
    @property
    def metrics(self) -> StepMetrics | None: ...
    @property
    def phase(self) -> int | None: ...
    @property
    def phases(self) -> list[dict[str, Any]]: ...
    @property
    def library(self) -> list[str]: ...
    @property
    def function(self) -> ImplicitFunction: ...
    def step(self) -> StepMetrics: ...
    def run(self, until: float | None = None) -> list[PhaseSummary]: ...
    def summary(self) -> PhaseSummary: ...
    def save_figure(self, path: StrPath, *, width: int = 1200, frame: str = "swarm") -> None:
        """The current state as the phase figure ``isoswarm run`` draws: PNG at ``path``, SVG
        beside it; ``frame`` is ``"swarm"`` or ``"arena"``."""
    def switch(self, shape: int | str | Shape | ImplicitFunction, transform: Transform = None) -> None: ...
    def add_robot(self, x: float, y: float, theta: float = 0.0) -> int: ...
    def remove_robot(self, slot: int) -> None: ...
    def record(self, path: StrPath, *, truth_hz: float | None = None,
               scene_hz: float | None = None) -> None:
        """Start recording every later step to the MCAP file `path`, as `isoswarm run` does."""
    def serve(self, addr: str | None = None, *, public: bool = False,
              speed: float | Literal["max"] | None = None) -> str:
        """Serve the recording to Foxglove live (call record first): `run` is paced at `speed`
        and viewers' requests apply at the next controller period. Returns the ws:// URL."""
    def stop_serving(self) -> None:
        """Stop serving (the recording goes on)."""
    @property
    def page_address(self) -> str | None:
        """The http:// page a browser opens to watch the served run and draw shapes for it,
        or None when not serving."""
    @property
    def recording(self) -> str | None:
        """The path being recorded to, or None."""
    def finish_recording(self) -> dict[str, Any]:
        """Finish the MCAP file; returns path, bytes, messages per topic, chunks, time range."""
    def controller_snapshot(self) -> bytes: ...

class Mismatch(TypedDict):
    step: int
    t: float
    robot: int
    variable: str
    recorded: float
    replayed: float

class Truncation(TypedDict):
    offset: int
    after_t: float | None

class ReplayReport:
    """The result of :func:`replay` (a mismatch is a result, not an exception)."""
    @property
    def passed(self) -> bool: ...
    @property
    def steps_compared(self) -> int: ...
    @property
    def values_compared(self) -> int: ...
    @property
    def mismatches(self) -> int: ...
    @property
    def tolerance(self) -> float: ...
    @property
    def dt(self) -> float: ...
    @property
    def robots(self) -> int: ...
    @property
    def scenario(self) -> str: ...
    @property
    def trace(self) -> str: ...
    @property
    def first_divergence(self) -> Mismatch | None: ...
    @property
    def truncated(self) -> Truncation | None: ...
    def to_dict(self) -> dict[str, Any]: ...
    def summary(self) -> str: ...
    def __bool__(self) -> bool: ...

def replay(path: StrPath, *, tolerance: float = 0.0, max_listed: int = 20, dt: float | None = None) -> ReplayReport:
    """Replays a trace against a fresh controller: bit for bit at tolerance 0, else within it."""

def run_scenario(
    scenario: StrPath | None = None,
    *,
    out: StrPath | None = None,
    seed: int | None = None,
    robots: int | None = None,
    duration: float | None = None,
    frame: str = "swarm",
    width: int = 1200,
    live: bool | str | None = None,
    speed: float | Literal["max"] | None = None,
    public: bool = False,
) -> dict[str, Any]:
    """Runs a scenario into a folder as ``isoswarm run`` does (``trace.mcap``, ``summary.json``
    and the same phase figures, ``NN_<shape>.png`` and ``.svg``); returns ``summary``,
    ``table``, ``report`` (the lines ``isoswarm run`` prints), ``trace``, ``summary_path`` and
    ``figures``. Ctrl-C stops it, finishes both
    files and raises ``KeyboardInterrupt`` with the dict as its ``run`` attribute.

    With ``live`` (``True`` for ``127.0.0.1:8765``, or ``"HOST:PORT"``) the run is served to
    Foxglove as it goes and steered from it, paced at ``speed`` (default 1; ``"max"`` runs
    free); without a ``duration`` it goes on until Ctrl-C. ``public=True`` allows an address
    other than loopback."""

def figure_style() -> dict[str, Any]:
    """The project's plot style as matplotlib ``rcParams``: the font, sizes and colours of the
    Rust pictures."""

def summary_table(summary: dict[str, Any] | str) -> str:
    """The table ``isoswarm run`` prints for a run summary (a dict or ``summary.json`` text)."""

def scenario_source(scenario: StrPath) -> tuple[str, str]:
    """The text and origin of a shipped scenario (by name) or a scenario file, validated
    (raises ScenarioError naming file, line and column)."""

def scenario_keys(text: str, origin: str) -> list[str]:
    """Every dotted key the scenario of TOML ``text`` has a value for, defaults included
    (``controller.k``, ``odometry.encoder_noise_std``, ``schedule.1.at``, …)."""

def scenario_key_error(text: str, origin: str, key: str) -> str | None:
    """``None`` when ``key`` names a setting (or a table of settings) of the scenario of TOML
    ``text``, else why not (the unknown part and what its table has)."""

def toml_key_position(text: str, path: Sequence[str]) -> tuple[int, int] | None:
    """(line, column), 1-based, of the key at ``path`` (its parts; an array's entries by index)
    in TOML ``text``, however it is written; ``None`` when the text does not set it."""

def run_row(
    text: str,
    origin: str,
    values: Sequence[tuple[str, Any]] | None = None,
    *,
    seed: int | None = None,
    trace: StrPath | None = None,
    threads: int | None = None,
) -> dict[str, Any]:
    """Runs the scenario of TOML ``text`` with ``values`` (dotted key, value) set as if written
    in its file and ``seed`` for every random draw; with ``trace`` (a folder) records
    ``trace.mcap`` and ``summary.json`` there. Returns the run summary as ``summary.json`` holds
    it (``phases``: every phase's figures). Raises ScenarioError naming a refused key or value.
    Releases the GIL; Ctrl-C stops the run and raises KeyboardInterrupt. ``threads`` caps the
    threads of the run's own parallel steps (results do not depend on it)."""
