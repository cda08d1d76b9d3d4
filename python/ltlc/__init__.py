"""ltlc: multi-robot LTL motion tasks compiled into correct-by-construction controllers.

After Loizou & Kyriakopoulos, "Automatic Synthesis of Multi-Agent Motion Tasks Based on
LTL Specifications" (CDC 2004).  The pipeline of the ``ltlc`` command as Python objects
(docs/python.md)::

    spec = ltlc.load_spec(text_or_path)    # ltlc.SpecError with located diagnostics
    task = ltlc.compile(spec)              # automaton, non-blocking part, Δ
    run = ltlc.simulate(spec)              # NumPy arrays, summary.json as a dict
    ltlc.check(run).ok                     # verdicts with witnesses
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from ._ltlc import (  # noqa: F401  (re-exported)
    Automaton,
    CheckResult,
    Controller,
    Diagnostic,
    Edge,
    Error,
    Formula,
    FormulaError,
    Predicate,
    Robot,
    Run,
    Spec,
    SpecError,
    StepResult,
    SweepResult,
    Task,
    Verdict,
    __version__,
    compile,
    load_spec,
    parse,
    simulate,
    sweep,
    translate,
)
from . import _ltlc

__all__ = [
    "Automaton", "CheckResult", "Controller", "Diagnostic", "Edge", "Error", "Formula",
    "FormulaError", "Predicate", "Robot", "Run", "Spec", "SpecError", "StepResult",
    "SweepResult", "Task", "Verdict", "check", "compile", "load_spec", "parse", "simulate",
    "sweep", "translate",
    "__version__",
]


# ---- Notebook display of automata ------------------------------------------------------

def _dot_svg(dot_text: str) -> Optional[str]:
    """The SVG Graphviz draws for `dot_text`, or None without a working `dot`."""
    dot = shutil.which("dot")
    if dot is None:
        return None
    try:
        done = subprocess.run([dot, "-Tsvg"], input=dot_text, capture_output=True, text=True,
                              timeout=60, check=True)
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout


def _automaton_repr_svg(self: Automaton) -> Optional[str]:
    return _dot_svg(self.to_dot())


def _automaton_repr_html(self: Automaton) -> Optional[str]:
    # With Graphviz the notebook shows _repr_svg_; without, the DOT text.
    if shutil.which("dot") is not None:
        return None
    import html
    return "<pre>" + html.escape(self.to_dot()) + "</pre>"


Automaton._repr_svg_ = _automaton_repr_svg  # type: ignore[attr-defined]
Automaton._repr_html_ = _automaton_repr_html  # type: ignore[attr-defined]


def _run_repr_svg(self: Run) -> Optional[str]:
    svg = self.figure_svg()
    return svg or None


Run._repr_svg_ = _run_repr_svg  # type: ignore[attr-defined]


def _write_atomic(path: str, text: str) -> None:
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".tmp.", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _save(self: Union[Run, Task], folder: Union[str, os.PathLike]) -> list:
    """Writes the artifacts (as `ltlc simulate -o` / `ltlc compile -o`) into `folder`,
    each file atomically; returns their paths."""
    folder = os.fspath(folder)
    os.makedirs(folder, exist_ok=True)
    paths = []
    for name, text in self.files().items():
        path = os.path.join(folder, name)
        _write_atomic(path, text)
        paths.append(path)
    return paths


Run.save = _save  # type: ignore[attr-defined]
Task.save = _save  # type: ignore[attr-defined]


def _run_columns(self: Run) -> dict:
    """The run as trace.csv's columns, name → NumPy array (state as names)."""
    cols: dict = {"t": self.t}
    pos = self.positions
    headings = self.headings
    for i, name in enumerate(self.robots):
        cols["x_" + name] = pos[:, i, 0]
        cols["y_" + name] = pos[:, i, 1]
    # A unicycle's heading column follows the positions, as in trace.csv.
    for i, name in enumerate(self.robots):
        if not np.isnan(headings[:, i]).all():
            cols["theta_" + name] = headings[:, i]
    timers = self.timers
    for k, name in enumerate(self.timer_names):
        cols["timer_" + name] = timers[:, k]
    names = np.array(self.state_names + ["-"], dtype=object)
    cols["state"] = names[self.state]  # -1 (no state) is the last entry
    cols.update(self.predicates)
    cols["phi"] = self.phi
    cols["beta"] = self.beta
    cols["u_norm"] = self.u_norm
    return cols


Run.columns = _run_columns  # type: ignore[attr-defined]


# ---- check -------------------------------------------------------------------------------

def _as_column(name: str, values: Any, allow_text: bool) -> np.ndarray:
    try:
        a = np.asarray(values)
    except Exception as e:  # ragged lists and the like
        raise ValueError(f"column {name!r}: not an array ({e})") from None
    if a.ndim != 1:
        raise ValueError(f"column {name!r}: expected a 1-D array (one value per sample), "
                         f"got shape {a.shape}")
    if a.dtype.kind in "biuf":
        if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
            bad = int(np.flatnonzero(~np.isfinite(a))[0])
            raise ValueError(f"column {name!r}: value {a[bad]} at row {bad} is not finite")
        return a
    if allow_text and a.dtype.kind in "USO":
        return a.astype(str)
    raise ValueError(f"column {name!r}: expected numbers or booleans, got dtype {a.dtype}"
                     + (" (only 'state' may hold names)" if a.dtype.kind in "USO" else ""))


def _format(v: Any) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "1" if v else "0"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))  # the shortest form that reads back as the same double
    return str(v)


def _columns_to_csv(columns: Mapping[str, Any], robots: Sequence[str]) -> str:
    """A trace.csv text from columns: name → 1-D array, plus optional 'positions'
    (n, m, 2) (robots in spec order) and 'predicates' (name → array)."""
    if not isinstance(columns, Mapping):
        raise TypeError("columns: expected a mapping name → array")
    cols: dict = {}
    for key, value in columns.items():
        if not isinstance(key, str):
            raise TypeError(f"column names must be str, got {key!r}")
        if key == "positions":
            p = np.asarray(value)
            if p.ndim != 3 or p.shape[2] != 2:
                raise ValueError(f"positions: expected shape (n, m, 2), got {p.shape}")
            if p.dtype.kind not in "iuf":
                raise ValueError(f"positions: expected numbers, got dtype {p.dtype}")
            if not robots:
                raise ValueError("positions: need a spec (robot names) to name the columns; "
                                 "or pass x_<robot>/y_<robot> columns")
            if p.shape[1] != len(robots):
                raise ValueError(f"positions: {p.shape[1]} robots, the spec has "
                                 f"{len(robots)} ({', '.join(robots)})")
            for i, name in enumerate(robots):
                cols["x_" + name] = _as_column("x_" + name, p[:, i, 0], False)
                cols["y_" + name] = _as_column("y_" + name, p[:, i, 1], False)
        elif key == "predicates":
            if not isinstance(value, Mapping):
                raise TypeError("predicates: expected a mapping name → array")
            for name, v in value.items():
                cols[name] = _as_column(name, v, False)
        else:
            cols[key] = _as_column(key, value, key == "state")
    if "t" not in cols:
        raise ValueError("columns: a 't' column (sample times) is required")
    n = len(cols["t"])
    for key, a in cols.items():
        if len(a) != n:
            raise ValueError(f"column {key!r} has {len(a)} rows; 't' has {n}")
    if n == 0:
        raise ValueError("columns: no samples")
    names = list(cols)
    for key in names:
        if not key or any(c in key for c in ",\n\r\""):
            raise ValueError(f"column name {key!r} cannot be a CSV header")
    lines = [",".join(names)]
    data = [cols[k].tolist() for k in names]
    for row in zip(*data):
        lines.append(",".join(_format(v) for v in row))
    return "\n".join(lines) + "\n"


TraceLike = Union[str, "os.PathLike[str]", Run, Mapping[str, Any]]


def check(trace: TraceLike, *, spec: Optional[Spec] = None, task: Optional[Task] = None,
          formula: Union[None, str, Formula, Iterable[Union[str, Formula]]] = None,
          automata: Iterable[Union[str, "os.PathLike[str]"]] = (), format: str = "auto",
          semantics: str = "rv", strict: bool = False, lookahead: bool = True,
          physical: bool = True, delta: bool = True, observers: bool = True,
          mode: str = "game", policy: str = "auto",
          stop_on_violation: bool = False) -> CheckResult:
    """Checks one trace as `ltlc check` does and returns the verdicts with witnesses.

    trace: a file (CSV, JSON Lines or lasso words, by its name or `format`), an ltlc.Run
    (its trace.csv; its spec and task are used unless given), or a mapping of columns
    name → 1-D NumPy array (like trace.csv's: 't', 'x_<robot>', 'y_<robot>', one per
    predicate, ...; 'positions' of shape (n, m, 2) and 'predicates' (name → array) are
    expanded with the spec's robot names).  Wrong shapes or dtypes raise ValueError.
    spec adds its task formula, physical invariants, Δ and observer conformance (task:
    its compiled task, else compiled here); formula: one or more LTL formulas over the
    trace's predicate columns; automata: HOA files.
    """
    if isinstance(trace, Run):
        if spec is None and task is None:
            task = trace.task
        if spec is None:
            spec = (task or trace.task).spec
        name, text = "trace.csv", trace.trace_csv()
        if not text:
            raise ValueError(f"the run has no trace (status {trace.status})")
        fmt = "csv" if format == "auto" else format
    elif isinstance(trace, (str, os.PathLike)):
        name, text, fmt = os.fspath(trace), None, format
    elif isinstance(trace, Mapping):
        if task is not None and spec is None:
            spec = task.spec
        robots = [r.name for r in spec.robots] if spec is not None else []
        name, text, fmt = "<columns>", _columns_to_csv(trace, robots), "csv"
    elif isinstance(trace, np.ndarray):
        raise ValueError("check: a bare array has no column names; pass a dict of columns "
                         "(e.g. {'t': t, 'positions': p, 'predicates': {...}})")
    else:
        raise TypeError("check: expected a path, an ltlc.Run or a mapping of columns, got "
                        + type(trace).__name__)
    if task is not None and spec is None:
        spec = task.spec
    if formula is None:
        formulas: list = []
    elif isinstance(formula, (str, Formula)):
        formulas = [str(formula)]
    else:
        formulas = [str(f) for f in formula]
    return _ltlc._check(name, text, spec, task, formulas, [os.fspath(a) for a in automata],
                        fmt, semantics, strict, lookahead, physical, delta, observers, mode,
                        policy, stop_on_violation)
