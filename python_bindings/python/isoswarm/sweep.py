"""Parameter sweeps and Monte Carlo runs of a scenario on Dask distributed.

A sweep is a base scenario (a shipped name or a file), values to vary by the scenario's own
dotted keys (``controller.k``, ``controller.repulsion.range``, ``robots.count``,
``odometry.encoder_noise_std``, ``schedule.1.at``, …) combined as a grid (some keys optionally
zipped, moving together), and seeds. Each row of the grid, times each seed, is one run: the
scenario with those values set as if written in its file (:func:`isoswarm.run_row`, the same
run as ``isoswarm run``), seeded from the row, so a row's results do not depend on where or
with what else it ran.

The runs go to a Dask ``distributed`` cluster: a :class:`distributed.LocalCluster` sized to
the machine by default, or any scheduler by its address. With an output folder every finished
run is written there as it completes (``runs/<run id>.json``, atomically), so a sweep run again
after an interruption skips what is finished; a run that fails is a row with its error; a
worker lost mid-run has its runs rescheduled by Dask.

Sweep file (TOML)::

    description = "er1_split over 50 seeds and three odometry noise levels"
    scenario = "er1_split"              # shipped name, or a path relative to this file
    seeds = { from = 1, to = 50 }       # or a list: [1, 2, 3]; default: the scenario's seed
    zip = [["odometry.encoder_noise_std", "odometry.scale_error_std"]]

    [fixed]                             # values every run gets (not columns of the table)
    duration = 120.0

    [vary]                              # a list of values, or a range, per dotted key
    "odometry.encoder_noise_std" = [0.002, 0.01, 0.03]
    "odometry.scale_error_std" = [0.002, 0.01, 0.03]
    "controller.k" = { from = 1.0, to = 3.0, steps = 5 }   # 1.0, 1.5, … 3.0
    "robots.count" = { from = 4, to = 8, step = 2 }         # 4, 6, 8

    [keep]
    trace = false                       # true: each run's trace.mcap in traces/<run id>.mcap

Keys may be quoted (``"controller.k" = …``) or written as TOML's own dotted keys and tables
(``[vary.controller] k = …``). ``robots.count`` means what ``--robots`` means: more robots than
the scenario has grow its start region and arena to keep the density. Errors in the file name
its path, line, column and key (:class:`SweepError`); a value the scenario refuses (a negative
gain, a string for a number) is not an error of the file but of its runs: each such run is a
row whose ``error`` column says why.

Needs the ``sweep`` extra (``pip install 'isoswarm[sweep]'``: dask, distributed, pandas,
pyarrow, matplotlib, tqdm); they are imported when a sweep runs, not with ``isoswarm``.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
import re
import sys
import tempfile
import tomllib
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Iterable, Mapping, Sequence

from . import _isoswarm
from ._isoswarm import ScenarioError, __version__

if TYPE_CHECKING:  # pragma: no cover
    import pandas

__all__ = ["PHASE_FIELDS", "METRICS", "Run", "Sweep", "SweepError", "plot", "read_results"]

#: Every field of a phase summary, in the order the results table has them.
PHASE_FIELDS = (
    "shape",
    "start_s",
    "end_s",
    "convergence_time_s",
    "fraction_within_delta",
    "delta_m",
    "spacing_cv",
    "spacing_cv_along_contour",
    "largest_gap_ratio",
    "coverage",
    "mean_distance_m",
    "max_distance_m",
    "robots_per_contour",
    "energy",
)
#: The phase figures plotted against each varied key.
METRICS = (
    "convergence_time_s",
    "fraction_within_delta",
    "spacing_cv",
    "spacing_cv_along_contour",
    "largest_gap_ratio",
    "coverage",
    "mean_distance_m",
    "max_distance_m",
    "energy",
)
_TOP_KEYS = ("description", "scenario", "seeds", "zip", "fixed", "vary", "keep")
_KEEP_KEYS = ("trace",)
_RANGE_KEYS = {"from", "to", "steps", "step"}
# Columns of the table besides the varied keys; a varied key may not take one of their names.
_FIXED_COLUMNS = ("run", "seed", "run_id", "robots", "phase", *PHASE_FIELDS, "error")
_EXTRA = "pip install 'isoswarm[sweep]'"


class SweepError(ScenarioError):
    """A sweep was refused; the message names the file, line, column and key when known."""

    def __init__(self, message: str, *, origin: str, key: str | None = None,
                 line: int | None = None, column: int | None = None) -> None:
        where = origin + (f":{line}:{column}" if line is not None else "")
        super().__init__(f"{where}: {key + ': ' if key else ''}{message}")
        self.origin, self.key, self.line, self.column = origin, key, line, column


def _missing_extra(e: ImportError) -> ImportError:
    return ImportError(f"sweeps need {e.name or 'the sweep extra'}: {_EXTRA}")


@dataclass(frozen=True)
class Run:
    """One run of a sweep: a row of the grid with one seed."""

    #: Position in the sweep (grid order, seeds innermost): the table's ``run`` column.
    index: int
    #: The varied values, by dotted key, in the order the sweep names them.
    values: tuple[tuple[str, Any], ...]
    #: The seed of every random draw of the run.
    seed: int
    #: Hash of the scenario text, every value set (fixed and varied), the seed and the
    #: isoswarm version: the name of the run's files in the output folder.
    run_id: str


class _Where:
    """Where a sweep came from, to locate its errors."""

    def __init__(self, origin: str, text: str | None) -> None:
        self.origin, self.text = origin, text

    def error(self, message: str, path: Sequence[str] = (), key: str | None = None) -> SweepError:
        line = column = None
        if self.text is not None and path:
            # The deepest part of the path the file writes.
            for n in range(len(path), 0, -1):
                found = _isoswarm.toml_key_position(self.text, [str(p) for p in path[:n]])
                if found is not None:
                    line, column = found
                    break
        return SweepError(message, origin=self.origin, key=key, line=line, column=column)


# The sizes every face shares (isoswarm_core::limits), checked before a list is built.
_LIMITS = _isoswarm.limits()
_MAX_SEEDS = int(_LIMITS["max_seeds"])
_MAX_VALUES = int(_LIMITS["max_sweep_values"])
_MAX_RUNS = int(_LIMITS["max_sweep_runs"])
_MAX_INPUT_BYTES = int(_LIMITS["max_input_bytes"])


def _read_text(path: Path, origin: str) -> str:
    """A text input read whole, as every face reads one: a regular file of at most
    ``max_input_bytes``, checked before it is read (``/dev/zero`` or a FIFO is refused)."""
    import stat

    try:
        st = path.stat()
        if not stat.S_ISREG(st.st_mode):
            kind = ("a folder" if stat.S_ISDIR(st.st_mode) else "a FIFO" if stat.S_ISFIFO(st.st_mode)
                    else "a device" if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode)
                    else "a special file")
            raise SweepError(f"not a regular file ({kind}): give a file", origin=origin)
        if st.st_size > _MAX_INPUT_BYTES:
            raise SweepError(f"{st.st_size} bytes, above the limit of {_MAX_INPUT_BYTES} bytes for "
                             "a text input", origin=origin)
        with open(path, "rb") as f:
            data = f.read(_MAX_INPUT_BYTES + 1)
    except OSError as e:
        raise SweepError(f"cannot read: {e.strerror or e}", origin=origin) from None
    if len(data) > _MAX_INPUT_BYTES:
        raise SweepError(f"above the limit of {_MAX_INPUT_BYTES} bytes for a text input",
                         origin=origin)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SweepError(f"not UTF-8 text (byte {e.start} is not)", origin=origin) from None


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _canonical(v: Any) -> str:
    return json.dumps(v, sort_keys=True, separators=(",", ":"), allow_nan=False)


def _expand_range(spec: Mapping[str, Any], where: _Where, path: Sequence[str], key: str) -> list:
    unknown = sorted(set(spec) - _RANGE_KEYS)
    if unknown:
        raise where.error(f"a range has from, to and steps (or step), not {', '.join(unknown)}",
                          [*path, unknown[0]], key)
    for k in ("from", "to"):
        if k not in spec:
            raise where.error(f"a range needs `{k}`", path, key)
        if not _is_number(spec[k]) or not math.isfinite(spec[k]):
            raise where.error(f"range `{k}` must be a finite number, got {spec[k]!r}", [*path, k], key)
    a, b = spec["from"], spec["to"]
    if ("steps" in spec) == ("step" in spec):
        raise where.error("a range needs exactly one of `steps` (how many values) and `step`", path, key)
    if "steps" in spec:
        n = spec["steps"]
        if not isinstance(n, int) or isinstance(n, bool) or n < 1:
            raise where.error(f"range `steps` must be a whole number >= 1, got {n!r}", [*path, "steps"], key)
        if n > _MAX_VALUES:
            raise where.error(f"range `steps` = {n} is above the limit of {_MAX_VALUES} values "
                              "of one axis", [*path, "steps"], key)
        if n == 1:
            if a != b:
                raise where.error("a range of 1 step must have from = to", [*path, "steps"], key)
            return [a]
        if isinstance(a, int) and isinstance(b, int) and (b - a) % (n - 1) == 0:
            return [a + (b - a) // (n - 1) * i for i in range(n)]
        return [a + (b - a) * i / (n - 1) if i < n - 1 else float(b) for i in range(n)]
    step = spec["step"]
    if not _is_number(step) or not (math.isfinite(step) and step > 0):
        raise where.error(f"range `step` must be a number > 0, got {step!r}", [*path, "step"], key)
    if b < a:
        raise where.error(f"range `to` ({b}) is below `from` ({a})", [*path, "to"], key)
    count = math.floor((b - a) / step * (1 + 1e-12) + 1e-9) + 1
    if count > _MAX_VALUES:
        raise where.error(f"range from {a} to {b} by {step} makes {count} values, above the limit "
                          f"of {_MAX_VALUES} values of one axis", path, key)
    if all(isinstance(x, int) for x in (a, b, step)):
        return list(range(a, b + 1, step))
    n = int(math.floor((b - a) / step * (1 + 1e-12) + 1e-9)) + 1
    return [a + i * step for i in range(n)]


def _flatten_vary(vary: Mapping[str, Any], where: _Where, path: list[str], prefix: str,
                  out: dict[str, tuple[list, list[str]]]) -> None:
    for k, v in vary.items():
        key = f"{prefix}{k}"
        here = [*path, k]
        if isinstance(v, Mapping) and set(v) & _RANGE_KEYS:
            values = _expand_range(v, where, here, key)
        elif isinstance(v, Mapping) and v:
            _flatten_vary(v, where, here, key + ".", out)
            continue
        elif isinstance(v, list):
            if len(v) > _MAX_VALUES:
                raise where.error(f"{len(v)} values are above the limit of {_MAX_VALUES} values "
                                  "of one axis", here, key)
            values = v
        else:
            raise where.error(f"give a list of values or a range {{ from, to, steps }}, not {v!r}",
                              here, key)
        if not values:
            raise where.error("the list of values is empty", here, key)
        seen = set()
        for i, x in enumerate(values):
            try:
                c = _canonical(x)
            except (TypeError, ValueError):
                raise where.error(f"value {x!r} is not a number, string, bool, list or table",
                                  [*here, str(i)], key) from None
            if c in seen:
                raise where.error(f"value {x!r} is listed twice", [*here, str(i)], key)
            seen.add(c)
        out[key] = (values, here)


def _flatten_fixed(fixed: Mapping[str, Any], path: list[str], prefix: str,
                   out: dict[str, tuple[Any, list[str]]]) -> None:
    for k, v in fixed.items():
        if isinstance(v, Mapping) and v:
            # A table in [fixed] is a table of keys; a whole table of settings as one value
            # would be written as an inline table under its own key in [vary].
            _flatten_fixed(v, [*path, k], f"{prefix}{k}.", out)
        else:
            out[f"{prefix}{k}"] = (v, [*path, k])


def _seeds(spec: Any, where: _Where) -> list[int] | None:
    if spec is None:
        return None
    if isinstance(spec, Mapping):
        unknown = sorted(set(spec) - {"from", "to"})
        if unknown or not {"from", "to"} <= set(spec):
            raise where.error("seeds as a range is { from = A, to = B } (both included)",
                              ["seeds", *unknown[:1]], "seeds")
        a, b = spec["from"], spec["to"]
        if not all(isinstance(x, int) and not isinstance(x, bool) for x in (a, b)) or b < a:
            raise where.error(f"seeds from {a!r} to {b!r}: whole numbers, from <= to", ["seeds"], "seeds")
        if b - a + 1 > _MAX_SEEDS:
            raise where.error(f"seeds from {a} to {b} make {b - a + 1} seeds, above the limit of "
                              f"{_MAX_SEEDS} seeds of one sweep", ["seeds"], "seeds")
        seeds = list(range(a, b + 1))
    elif isinstance(spec, list):
        if len(spec) > _MAX_SEEDS:
            raise where.error(f"{len(spec)} seeds are above the limit of {_MAX_SEEDS} seeds of one "
                              "sweep", ["seeds"], "seeds")
        seeds = spec
    else:
        raise where.error(f"give a list of seeds or {{ from = A, to = B }}, not {spec!r}", ["seeds"], "seeds")
    if not seeds:
        raise where.error("the list of seeds is empty", ["seeds"], "seeds")
    for i, s in enumerate(seeds):
        if not isinstance(s, int) or isinstance(s, bool) or not 0 <= s < 2**64:
            raise where.error(f"seed {s!r} is not a whole number in [0, 2^64)", ["seeds", str(i)], "seeds")
    if len(set(seeds)) != len(seeds):
        seen: set[int] = set()
        dup = next(s for s in seeds if s in seen or seen.add(s))
        raise where.error(f"seed {dup} is listed twice", ["seeds"], "seeds")
    return seeds


class Sweep:
    """A grid of values of a scenario's keys, times seeds; :meth:`run` runs it on Dask.

    ``Sweep(scenario, vary={"controller.k": [1.0, 2.0]}, seeds=range(1, 11))``, or
    :meth:`from_file`. ``scenario`` is a shipped name or a scenario file. ``vary`` maps dotted
    keys to lists of values or ranges (``{"from": 1.0, "to": 3.0, "steps": 5}``); ``zip``
    lists groups of its keys that move together (same number of values) instead of spanning
    the grid; ``fixed`` maps keys to one value for every run; ``seeds`` defaults to the
    scenario's own seed; ``keep_trace`` keeps every run's trace (needs an output folder).
    """

    def __init__(self, scenario: str | os.PathLike[str], vary: Mapping[str, Any] | None = None,
                 seeds: Iterable[int] | Mapping[str, int] | None = None, *,
                 zip: Sequence[Sequence[str]] = (), fixed: Mapping[str, Any] | None = None,
                 keep_trace: bool = False, description: str = "") -> None:
        spec = {"scenario": os.fspath(scenario), "vary": dict(vary or {}), "zip": [list(g) for g in zip],
                "fixed": dict(fixed or {}), "keep": {"trace": keep_trace}, "description": description}
        if seeds is not None:
            n = len(seeds) if hasattr(seeds, "__len__") else None  # type: ignore[arg-type]
            if not isinstance(seeds, Mapping) and n is not None and n > _MAX_SEEDS:
                raise SweepError(f"{n} seeds are above the limit of {_MAX_SEEDS} seeds of one sweep",
                                 origin="Sweep", key="seeds")
            # One more than the limit is enough for `_seeds` to refuse an endless iterator.
            spec["seeds"] = (dict(seeds) if isinstance(seeds, Mapping)
                             else list(itertools.islice(seeds, _MAX_SEEDS + 1)))
        self._init(spec, _Where("Sweep(...)", None), base_dir=Path.cwd())

    @classmethod
    def from_file(cls, path: str | os.PathLike[str]) -> Sweep:
        """A sweep file (TOML, see the module's documentation). Raises :class:`SweepError`
        naming the file, line, column and key of what is wrong."""
        path = Path(path)
        origin = os.fspath(path)
        text = _read_text(path, origin)
        try:
            spec = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            # Python 3.11 to 3.13 give the position in the message only.
            msg = str(e)
            at = re.search(r"\s*\(at line (\d+), column (\d+)\)$", msg)
            line = col = None
            if at:
                line, col, msg = int(at[1]), int(at[2]), msg[:at.start()]
            raise SweepError(f"TOML syntax: {msg}", origin=origin, line=line, column=col) from None
        self = cls.__new__(cls)
        self._init(spec, _Where(origin, text), base_dir=path.parent)
        return self

    def _init(self, spec: dict, where: _Where, base_dir: Path) -> None:
        self.origin = where.origin
        for k in spec:
            if k not in _TOP_KEYS:
                raise where.error(f"unknown key (a sweep file has {', '.join(_TOP_KEYS)})", [k], k)
        if "scenario" not in spec:
            raise where.error("no `scenario`: name a shipped scenario or a scenario file")
        scenario = spec["scenario"]
        if not isinstance(scenario, str):
            raise where.error(f"must be a shipped name or a path, not {scenario!r}", ["scenario"], "scenario")
        self.description = spec.get("description", "")
        if not isinstance(self.description, str):
            raise where.error("must be a string", ["description"], "description")
        shipped = scenario in _isoswarm.Simulation.scenario_names()
        scenario_path = scenario if shipped else os.fspath(base_dir / scenario)
        try:
            self.scenario_text, self.scenario_origin = _isoswarm.scenario_source(scenario_path)
        except ScenarioError as e:
            raise where.error(f"the scenario is refused: {e}", ["scenario"], "scenario") from None
        self.scenario = scenario

        keep = spec.get("keep", {})
        if not isinstance(keep, Mapping):
            raise where.error("must be a table: [keep] trace = true", ["keep"], "keep")
        for k, v in keep.items():
            if k not in _KEEP_KEYS:
                raise where.error(f"unknown key (keep has {', '.join(_KEEP_KEYS)}; the per-phase "
                                  "figures are always kept)", ["keep", k], f"keep.{k}")
            if not isinstance(v, bool):
                raise where.error("must be true or false", ["keep", k], f"keep.{k}")
        self.keep_trace = bool(keep.get("trace", False))

        vary = spec.get("vary", {})
        if not isinstance(vary, Mapping):
            raise where.error("must be a table of dotted keys", ["vary"], "vary")
        flat: dict[str, tuple[list, list[str]]] = {}
        _flatten_vary(vary, where, ["vary"], "", flat)
        fixed = spec.get("fixed", {})
        if not isinstance(fixed, Mapping):
            raise where.error("must be a table of dotted keys", ["fixed"], "fixed")
        fixed_flat: dict[str, tuple[Any, list[str]]] = {}
        _flatten_fixed(fixed, ["fixed"], "", fixed_flat)
        for key, (_, path) in [*flat.items(), *fixed_flat.items()]:
            if key == "seed":
                raise where.error("the seed of each run comes from `seeds`", path, key)
            if key in _FIXED_COLUMNS:
                raise where.error(f"`{key}` is a column of the results table", path, key)
            problem = _isoswarm.scenario_key_error(self.scenario_text, self.scenario_origin, key)
            if problem is not None:
                raise where.error(f"not a key of scenario {scenario!r}: {problem}", path, key)
            if key in flat and key in fixed_flat:
                raise where.error("is both fixed and varied", path, key)
        for key, (v, path) in fixed_flat.items():
            try:
                _canonical(v)
            except (TypeError, ValueError):
                raise where.error(f"value {v!r} is not a number, string, bool, list or table", path, key) from None
        self.fixed = {k: v for k, (v, _) in fixed_flat.items()}
        self.vary = {k: list(v) for k, (v, _) in flat.items()}

        groups = spec.get("zip", [])
        if not isinstance(groups, list) or not all(isinstance(g, list) for g in groups):
            raise where.error('give groups of keys: zip = [["a.b", "c.d"]]', ["zip"], "zip")
        grouped: dict[str, int] = {}
        for gi, g in enumerate(groups):
            if len(g) < 2:
                raise where.error("a group zips two keys or more", ["zip", str(gi)], "zip")
            for key in g:
                if key not in flat:
                    raise where.error(f"{key!r} is not a key of [vary]", ["zip", str(gi)], "zip")
                if key in grouped:
                    raise where.error(f"{key!r} is in two groups", ["zip", str(gi)], "zip")
                grouped[key] = gi
            lengths = {len(flat[k][0]) for k in g}
            if len(lengths) > 1:
                sizes = ", ".join(f"{k} has {len(flat[k][0])}" for k in g)
                raise where.error(f"zipped keys need as many values each ({sizes})", ["zip", str(gi)], "zip")
        self.zip = [list(g) for g in groups]
        # Axes of the grid in the order [vary] names their first key.
        self.axes: list[tuple[str, ...]] = []
        for key in flat:
            if key in grouped:
                g = tuple(self.zip[grouped[key]])
                if g not in self.axes:
                    self.axes.append(g)
            else:
                self.axes.append((key,))
        self.seeds = _seeds(spec.get("seeds"), where)
        self._where = where
        if len(self) > _MAX_RUNS:
            sizes = " x ".join(str(len(self.vary[axis[0]])) for axis in self.axes)
            raise where.error(f"the grid ({sizes}) times {len(self.seeds or [0])} seeds makes "
                              f"{len(self)} runs, above the limit of {_MAX_RUNS} runs of one sweep")

    # The grid.

    @property
    def keys(self) -> list[str]:
        """The varied keys, in order: columns of the results table."""
        return list(self.vary)

    def default_seed(self) -> int:
        """The scenario's own seed: every run's when the sweep names no seeds."""
        return int(tomllib.loads(self.scenario_text).get("seed", 0))

    def runs(self) -> list[Run]:
        """Every run, in table order: the grid (first axis slowest), seeds innermost."""
        scenario_hash = hashlib.sha256(self.scenario_text.encode()).hexdigest()
        axis_values = []
        for axis in self.axes:
            n = len(self.vary[axis[0]])
            axis_values.append([tuple((k, self.vary[k][i]) for k in axis) for i in range(n)])
        seeds = self.seeds if self.seeds is not None else [self.default_seed()]
        out = []
        for point in itertools.product(*axis_values):
            by_key = dict(kv for part in point for kv in part)
            values = tuple((k, by_key[k]) for k in self.vary)
            for seed in seeds:
                ident = _canonical({
                    "scenario": scenario_hash,
                    "values": [[k, v] for k, v in [*self.fixed.items(), *values]],
                    "seed": seed,
                    "isoswarm": __version__,
                })
                run_id = hashlib.sha256(ident.encode()).hexdigest()[:20]
                out.append(Run(len(out), values, seed, run_id))
        return out

    def __len__(self) -> int:
        n = 1
        for axis in self.axes:
            n *= len(self.vary[axis[0]])
        return n * (len(self.seeds) if self.seeds is not None else 1)

    def __repr__(self) -> str:
        return (f"Sweep({self.scenario!r}, {len(self.axes)} axes, "
                f"{len(self.seeds) if self.seeds else 1} seeds: {len(self)} runs)")

    def resolved(self) -> dict[str, Any]:
        """The resolved grid and the versions (what ``sweep.json`` holds)."""
        versions = {"isoswarm": __version__, "python": sys.version.split()[0]}
        for name in ("dask", "distributed", "pandas", "pyarrow", "numpy", "matplotlib"):
            try:
                versions[name] = __import__(name).__version__
            except ImportError:
                pass
        return {
            "sweep": self.origin,
            "description": self.description,
            "scenario": {
                "name": self.scenario,
                "origin": self.scenario_origin,
                "sha256": hashlib.sha256(self.scenario_text.encode()).hexdigest(),
            },
            "fixed": self.fixed,
            "vary": self.vary,
            "zip": self.zip,
            "seeds": self.seeds if self.seeds is not None else [self.default_seed()],
            "keep": {"trace": self.keep_trace},
            "runs": [{"run": r.index, "run_id": r.run_id, "values": dict(r.values), "seed": r.seed}
                     for r in self.runs()],
            "versions": versions,
        }

    # Running.

    def run(self, client: Any = None, *, out: str | os.PathLike[str] | None = None,
            workers: int | None = None, progress: bool = False,
            on_result: Callable[[Run, dict], None] | None = None) -> pandas.DataFrame:
        """Runs every run not finished yet and returns the results table.

        ``client``: a :class:`distributed.Client`, or a scheduler's address
        (``"tcp://host:8786"``), or ``None`` for a :class:`distributed.LocalCluster` of
        ``workers`` processes (default: one per core) started for this sweep and closed after.
        With a scheduler, ``workers`` waits until that many workers have joined.

        ``out``: a folder. Each finished run is written there as it completes
        (``runs/<run id>.json``; with ``keep_trace`` its ``traces/<run id>.mcap``), runs
        already there are not run again, ``sweep.json`` holds the resolved grid and the
        versions, and ``results.parquet`` the table once every run has finished.

        ``progress`` shows a progress bar; ``on_result(run, record)`` is called after each
        run that finishes (and is written).

        The table has one row per run and phase: ``run``, each varied key, ``seed``,
        ``run_id``, ``robots`` (the run's robot count), ``phase`` and every field of the phase
        summary (:data:`PHASE_FIELDS`), then ``error`` (``None``, or why the run failed: its only row, with no phase).
        """
        try:
            import pandas  # noqa: F401 (checks the extra before any run starts)
            from distributed import as_completed
        except ImportError as e:
            raise _missing_extra(e) from None
        runs = self.runs()
        if self.keep_trace and out is None:
            raise ValueError("keeping each run's trace needs an output folder (out=...)")
        folder = Path(out) if out is not None else None
        records: dict[str, dict] = {}
        if folder is not None:
            (folder / "runs").mkdir(parents=True, exist_ok=True)
            if self.keep_trace:
                (folder / "traces").mkdir(exist_ok=True)
            _write_atomically(folder / "sweep.json",
                              (json.dumps(self.resolved(), indent=2) + "\n").encode())
            for r in runs:
                rec = _read_record(folder, r, self.keep_trace)
                if rec is not None:
                    records[r.run_id] = rec
        todo = [r for r in runs if r.run_id not in records]
        bar = None
        if progress:
            from tqdm.auto import tqdm

            bar = tqdm(total=len(runs), initial=len(runs) - len(todo), unit="run",
                       desc="sweep", dynamic_ncols=True, file=sys.stderr)
        try:
            if todo:
                with _Cluster(client, workers) as c:
                    payloads = [(self.scenario_text, self.scenario_origin,
                                 [*self.fixed.items(), *r.values], r.seed, self.keep_trace)
                                for r in todo]
                    # Keys unique to this call: a run cancelled by an earlier, interrupted call
                    # may still be known to the scheduler under its old key.
                    token = uuid.uuid4().hex[:12]
                    futures = c.map(_run_task, payloads, pure=False,
                                    key=[f"isoswarm-run-{r.run_id}-{token}" for r in todo])
                    by_key = {f.key: r for f, r in zip(futures, todo)}
                    payload_of = {r.run_id: p for r, p in zip(todo, payloads)}
                    completed = as_completed(futures)

                    def resubmit(r, attempt):
                        # A run whose workers died under it as often as Dask allows, again
                        # under a new key: workers lost to outside causes lose no run.
                        f = c.submit(_run_task, payload_of[r.run_id], pure=False,
                                     key=f"isoswarm-run-{r.run_id}-{token}-again{attempt}")
                        by_key[f.key] = r
                        futures.append(f)
                        completed.add(f)

                    try:
                        self._collect(completed, by_key, folder, records, bar, on_result, resubmit)
                    finally:
                        # Stopped early (Ctrl-C, a callback that raised): what is written stays.
                        c.cancel([f for f in futures if not f.done()])
        finally:
            if bar is not None:
                bar.close()
        table = self.table(records)
        if folder is not None:
            _replace_with(folder / "results.parquet", lambda tmp: table.to_parquet(tmp, index=False))
        return table

    def _collect(self, completed, by_key, folder, records, bar, on_result, resubmit) -> None:
        attempts: dict[str, int] = {}
        for fut in completed:
            r = by_key[fut.key]
            rec = _result_or_lost(fut)
            if rec is None:
                attempts[r.run_id] = attempts.get(r.run_id, 0) + 1
                if attempts[r.run_id] <= RESUBMISSIONS:
                    fut.release()
                    resubmit(r, attempts[r.run_id])
                    continue
                rec = {"summary": None, "error": f"KilledWorker: its workers died under it "
                       f"{attempts[r.run_id]} times over, as often as Dask allows each time"}
            rec.update(run_id=r.run_id, values=[[k, v] for k, v in r.values], seed=r.seed)
            trace = rec.pop("trace_bytes", None)
            if folder is not None:
                if trace is not None:
                    name = f"traces/{r.run_id}.mcap"
                    _write_atomically(folder / name, trace)
                    rec["trace"] = name
                _write_atomically(folder / "runs" / f"{r.run_id}.json",
                                  (json.dumps(rec, indent=1) + "\n").encode())
            records[r.run_id] = rec
            fut.release()
            if bar is not None:
                bar.update()
            if on_result is not None:
                on_result(r, rec)

    def table(self, records: Mapping[str, dict]) -> pandas.DataFrame:
        """The results table of finished runs (by run id), in run order."""
        import pandas as pd

        runs = self.runs()
        cols: dict[str, list] = {c: [] for c in ("run", *self.vary, "seed", "run_id", "robots",
                                                 "phase", *PHASE_FIELDS, "error")}
        for r in runs:
            rec = records.get(r.run_id)
            if rec is None:
                continue
            phases = (rec.get("summary") or {}).get("phases") or [None]
            if rec.get("error") is not None:
                phases = [None]
            for i, ph in enumerate(phases):
                cols["run"].append(r.index)
                for k, v in r.values:
                    cols[k].append(v)
                cols["seed"].append(r.seed)
                cols["run_id"].append(r.run_id)
                cols["robots"].append((rec.get("summary") or {}).get("robots"))
                cols["phase"].append(i if ph is not None else None)
                for f in PHASE_FIELDS:
                    cols[f].append(ph.get(f) if ph is not None else None)
                cols["error"].append(rec.get("error"))
        data = {
            "run": pd.array(cols["run"], dtype="int64"),
            **{k: _value_column(cols[k]) for k in self.vary},
            "seed": pd.array(cols["seed"], dtype="uint64"),
            "run_id": pd.array(cols["run_id"], dtype="str"),
            "robots": pd.array(cols["robots"], dtype="Int64"),
            "phase": pd.array(cols["phase"], dtype="Int64"),
            "shape": pd.array(cols["shape"], dtype="str"),
        }
        for f in PHASE_FIELDS:
            if f in ("shape", "robots_per_contour"):
                continue
            data[f] = pd.array([math.nan if v is None else float(v) for v in cols[f]], dtype="float64")
        data["robots_per_contour"] = pd.Series(
            [None if v is None else [int(x) for x in v] for v in cols["robots_per_contour"]], dtype=object)
        data["error"] = pd.array(cols["error"], dtype="str")
        order = ["run", *self.vary, "seed", "run_id", "robots", "phase", *PHASE_FIELDS, "error"]
        return pd.DataFrame({c: data[c] for c in order})


def read_results(path: str | os.PathLike[str]) -> pandas.DataFrame:
    """A sweep's ``results.parquet`` (or its folder) as :meth:`Sweep.run` returned it: Parquet
    gives list columns back as arrays, so ``robots_per_contour`` is turned back into lists."""
    try:
        import pandas as pd
    except ImportError as e:
        raise _missing_extra(e) from None
    path = Path(path)
    if path.is_dir():
        path = path / "results.parquet"
    table = pd.read_parquet(path)
    table["robots_per_contour"] = pd.Series(
        [None if v is None else [int(x) for x in v] for v in table["robots_per_contour"]],
        dtype=object, index=table.index)
    return table


def _value_column(values: list):
    import pandas as pd

    if all(isinstance(v, bool) for v in values):
        return pd.array(values, dtype="bool")
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return pd.array(values, dtype="int64")
    if all(_is_number(v) for v in values):
        return pd.array([float(v) for v in values], dtype="float64")
    if all(isinstance(v, str) for v in values):
        return pd.array(values, dtype="str")
    return pd.array([v if isinstance(v, str) else _canonical(v) for v in values], dtype="str")


def _replace_with(path: Path, write: Callable[[Path], None]) -> None:
    """Writes `path` through a temporary file beside it (``write(tmp)``) and a rename: a
    failed write (a full disk) leaves what was there and no temporary file, and says which
    file it could not write."""
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    try:
        write(tmp)
        os.replace(tmp, path)
    except OSError as e:
        tmp.unlink(missing_ok=True)
        raise OSError(e.errno, f"cannot write {path}: {e.strerror or e}") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def _write_atomically(path: Path, data: bytes) -> None:
    def write(tmp: Path) -> None:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())

    _replace_with(path, write)


def _read_record(folder: Path, r: Run, keep_trace: bool) -> dict | None:
    try:
        rec = json.loads((folder / "runs" / f"{r.run_id}.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if rec.get("run_id") != r.run_id:
        return None
    if keep_trace and rec.get("error") is None and not (folder / f"traces/{r.run_id}.mcap").is_file():
        return None
    return rec


# How many times a run whose workers died under it as often as Dask allows
# (`distributed.scheduler.allowed-failures`) is submitted again before it is a failed run: a
# run that kills every worker it meets is a row with its error, while workers lost to outside
# causes (killed, out of memory, a machine gone) lose no run.
RESUBMISSIONS = 5


def _result_or_lost(fut) -> dict | None:
    """A finished run's record, or None for a run that killed its workers as often as Dask
    allows."""
    from distributed import KilledWorker

    try:
        return fut.result()
    except KilledWorker:
        return None


def _run_task(payload: tuple) -> dict:
    """What a worker runs: one run, its failure as a record rather than an exception. A worker
    runs one row at a time on one thread: a sweep's parallelism is across its rows."""
    text, origin, values, seed, keep_trace = payload
    try:
        if keep_trace:
            with tempfile.TemporaryDirectory(prefix="isoswarm-run-") as d:
                summary = _isoswarm.run_row(text, origin, values, seed=seed, trace=d, threads=1)
                trace = (Path(d) / "trace.mcap").read_bytes()
            return {"summary": summary, "error": None, "trace_bytes": trace}
        return {"summary": _isoswarm.run_row(text, origin, values, seed=seed, threads=1),
                "error": None}
    except Exception as e:  # noqa: BLE001 (a failed run is a row of the table)
        return {"summary": None, "error": f"{type(e).__name__}: {e}"}


class _Cluster:
    """The client a sweep submits to: the caller's, one for an address, or a LocalCluster of
    its own; what it started it closes."""

    def __init__(self, client: Any, workers: int | None) -> None:
        self.given, self.workers = client, workers
        self.owned: list = []

    def __enter__(self):
        import logging

        from distributed import Client, LocalCluster

        if self.given is None:
            n = self.workers or (len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                                 else os.cpu_count() or 1)
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.ERROR)
            client = Client(cluster)
            self.owned = [client, cluster]
        elif isinstance(self.given, str):
            client = Client(self.given)
            self.owned = [client]
        else:
            client = self.given
        if self.given is not None and self.workers:
            client.wait_for_workers(self.workers)
        return client

    def __exit__(self, *exc) -> None:
        for thing in self.owned:
            thing.close()


# Pictures.

def _label(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def _axis_name(axis: Sequence[str]) -> str:
    return " = ".join(axis) if len(axis) > 1 else axis[0]


_FEWER = "not all within δ"


def _partition(counts, robots) -> str:
    """How the robots divided over the contours (``3+3``), when every robot ended within δ
    of one; else one category for all the rest."""
    if counts is None or not len(counts) or sum(counts) != robots:
        return _FEWER
    return "+".join(str(c) for c in sorted(counts))


def plot(table: pandas.DataFrame, sweep: Sweep, folder: str | os.PathLike[str]) -> list[Path]:
    """One PNG per metric (:data:`METRICS`, and the robots on each contour) against each axis
    of the grid (a zipped group is one axis), one panel per phase: the median over the seeds
    with the quartiles as a band and each run as a dot. Returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from . import figure_style

    # The Rust pictures' font, sizes and colours, so every plot reads as one product.
    with plt.rc_context(figure_style()):
        return _plot(table, sweep, folder, plt)


def _plot(table, sweep, folder, plt) -> list[Path]:
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    ok = table[table["error"].isna()]
    if ok.empty or not sweep.axes:
        return []
    phases = sorted(set(zip(ok["phase"].astype(int), ok["shape"])))
    written = []
    for axis in sweep.axes:
        lead = axis[0]
        xs = [tuple(sweep.vary[k][i] for k in axis) for i in range(len(sweep.vary[lead]))]
        numeric = len(axis) == 1 and all(_is_number(v[0]) for v in xs)
        pos = {x[0] if len(axis) == 1 else x: (float(x[0]) if numeric else i) for i, x in enumerate(xs)}
        ticks = [" / ".join(_label(v) for v in x) for x in xs]
        others = [a for a in sweep.axes if a != axis]
        other_keys = [a[0] for a in others]
        combos = ok[other_keys].drop_duplicates().values.tolist() if other_keys else [[]]
        pooled = len(combos) > 5
        if pooled:
            combos = [[]]
        key_of = (lambda row: row[lead]) if len(axis) == 1 else (lambda row: tuple(row[k] for k in axis))
        for metric in (*METRICS, "robots_per_contour"):
            fig, panels = plt.subplots(1, len(phases), figsize=(4.2 * len(phases) + 0.8, 3.8),
                                       squeeze=False, sharey=metric != "robots_per_contour")
            for (p, shape), ax in zip(phases, panels[0]):
                sub = ok[ok["phase"] == p]
                if metric == "robots_per_contour":
                    _bars(ax, sub, xs, key_of, ticks, len(axis) == 1)
                else:
                    for ci, combo in enumerate(combos):
                        part = sub
                        for k, v in zip(other_keys, combo):
                            part = part[part[k] == v]
                        _spread(ax, part, metric, pos, key_of, ci, combo, other_keys, pooled)
                    ax.set_xticks([pos[x[0] if len(axis) == 1 else x] for x in xs], ticks,
                                  rotation=30 if len(ticks) > 6 else 0)
                ax.set_title(f"phase {p}: {shape}")
                ax.set_xlabel(_axis_name(axis))
                ax.grid(True)
            panels[0][0].set_ylabel(_metric_label(metric))
            if metric != "robots_per_contour" and (len(combos) > 1 or pooled):
                panels[0][-1].legend(loc="best")
            seeds = len(sweep.seeds) if sweep.seeds else 1
            what = ("share of runs by how many robots ended within δ of each contour"
                    if metric == "robots_per_contour"
                    else f"median and quartiles over {seeds} seed{'s' * (seeds > 1)}"
                    + (" and the other varied keys" if pooled else ""))
            title = "robots on each contour" if metric == "robots_per_contour" else _metric_label(metric)
            fig.suptitle(f"{sweep.scenario}: {title} against {_axis_name(axis)}\n{what}")
            fig.tight_layout()
            path = folder / f"{metric}-vs-{'+'.join(axis)}.png"
            fig.savefig(path)
            plt.close(fig)
            written.append(path)
    return written


def _metric_label(metric: str) -> str:
    return {
        "convergence_time_s": "convergence time (s, converged runs)",
        "fraction_within_delta": "fraction within δ",
        "spacing_cv": "spacing CV",
        "spacing_cv_along_contour": "spacing CV along each contour",
        "largest_gap_ratio": "largest gap / mean spacing",
        "coverage": "coverage",
        "mean_distance_m": "mean distance to the curve (m)",
        "max_distance_m": "largest distance to the curve (m)",
        "energy": "E = ½ Σ f²",
        "robots_per_contour": "runs",
    }.get(metric, metric)


def _spread(ax, part, metric, pos, key_of, ci, combo, other_keys, pooled) -> None:
    import numpy as np

    colour = f"C{ci % 10}"
    groups: dict[Any, list[float]] = {}
    for _, row in part.iterrows():
        v = row[metric]
        if v is not None and not (isinstance(v, float) and math.isnan(v)):
            groups.setdefault(key_of(row), []).append(float(v))
    xs = sorted((pos[k], np.array(v)) for k, v in groups.items() if k in pos)
    if not xs:
        return
    x = np.array([p for p, _ in xs])
    q1, med, q3 = (np.array([np.percentile(v, q) for _, v in xs]) for q in (25, 50, 75))
    label = ("all runs" if pooled else ", ".join(f"{k}={_label(v)}" for k, v in zip(other_keys, combo))) or None
    for p, v in xs:
        ax.scatter(np.full(len(v), p), v, s=6, color=colour, alpha=0.25, linewidths=0)
    ax.fill_between(x, q1, q3, color=colour, alpha=0.25, linewidth=0)
    ax.plot(x, med, "-o", color=colour, markersize=4, label=label)


def _bars(ax, sub, xs, key_of, ticks, single) -> None:
    import numpy as np

    labels_at = []
    for x in xs:
        key = x[0] if single else x
        rows = sub[[key_of(r) == key for _, r in sub.iterrows()]]
        labels_at.append([_partition(v, n) for v, n in zip(rows["robots_per_contour"], rows["robots"])])
    total = {k: sum(ls.count(k) for ls in labels_at) for ls in labels_at for k in ls}
    kinds = sorted(total, key=lambda k: (k == _FEWER, -total[k], k))
    bottom = np.zeros(len(xs))
    for i, kind in enumerate(kinds):
        share = np.array([ls.count(kind) / len(ls) if ls else 0.0 for ls in labels_at])
        colour = "0.8" if kind == _FEWER else f"C{i % 10}"
        ax.bar(range(len(xs)), share, bottom=bottom, color=colour, label=kind, width=0.6,
               edgecolor="white", linewidth=0.5)
        for j, s in enumerate(share):
            if s >= 0.05:
                ax.text(j, bottom[j] + s / 2, f"{kind}\n{s:.0%}", ha="center", va="center", fontsize=7)
        bottom += share
    ax.set_xticks(range(len(xs)), ticks)
    ax.set_ylim(0, 1)
    ax.yaxis.set_major_formatter(lambda v, _: f"{v:.0%}")
