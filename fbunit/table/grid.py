"""Design tables: one bed sized over a grid of inputs, as a tidy pandas DataFrame.

:func:`design_table` sizes a case (a :class:`~fbunit.bed.FluidisedBedUnit`, a built-in case
name, a TOML case file or a dict of the unit's inputs) at every point of the Cartesian
product of the axes given, e.g. ``T`` x ``P`` x ``u_ratio`` x ``d_p``, and returns one row
per point: the axis values, every scalar design quantity, a ``valid`` flag (every
correlation inside its validity range at that point), ``out_of_range`` (the quantities that
were not) and ``error`` (the error message of a point that could not be sized, else None).
Units are in ``df.attrs["units"]``, methods and references in ``df.attrs["methods"]`` and
``df.attrs["references"]``, the axes in ``df.attrs["axes"]``.

How it is vectorised
--------------------
Only ``T`` and ``P`` change the fluid, so the properties of the whole T x P grid come from
one array call and the unit is sized on that grid at once (the correlations take arrays).
The other axes (velocity ratio, particle size, bed height...) are looped over, each value
a vectorised chunk over the T x P grid that reuses the same (cached) fluid properties.
A chunk that raises is re-run point by point, so only the points that really fail carry an
error.  The chunks are independent tasks, sized by a :class:`TaskRunner` here or on Dask
(:mod:`fbunit.table.dask`).

A thermo mixture is evaluated through a fitted property surface
(:mod:`fbunit.properties.surface`) unless ``surface=False``: a thermo flash costs
milliseconds per point, the surface microseconds, and its error against direct flashes is
reported in ``df.attrs["surface_error"]``.

Failed points have missing (NaN) outputs and the error text in ``error``; nothing is
silently filled in.  ``phase`` is the fluid's phase at each point; a point where it differs
from the case's own (a liquid bed's water boiled, a gas bed's vapour condensed) is refused
with a ``PhaseError`` in ``error`` and counted as failed.  Where a quantity's model does not
apply at a point (no bubbles in a fixed bed), its value is missing and ``does_not_apply``
says which quantities and why.
"""

from __future__ import annotations

import functools
import itertools
import threading
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._typed import typed
from ..bed import CALCS
from ..bed.design import NOT_APPLICABLE
from ..bed.spec import INPUTS
from ..bed.spec import axes as spec_axes
from ..errors import FbunitError, InputError
from ..properties.surface import PropertySurface, surface_for
from .case import (
    UNIT_KEYS,
    _fluid_source,
    _FluidSpec,
    _make_unit,
    _SurfaceSource,
    resolve_case,
)
from .dask import run_tasks
from .limits import check_table_memory
from .reactor_columns import reactor_columns, reactor_options

__all__ = [
    "design_table",
    "AXES",
    "UNIT_KEYS",
    "CHUNK_SIZE",
    "TaskRunner",
    "FluidCache",
]


#: Axis name -> unit.  T and P change the fluid; the solids axes change the Solids; the
#: others are inputs of FluidisedBedUnit (:func:`fbunit.bed.spec.axes`).
AXES: dict[str, str] = spec_axes()
_SPEED_KEYS = tuple(i.name for i in INPUTS if i.group == "speed")
_FLOW_KEYS = tuple(i.name for i in INPUTS if i.group == "flow")
_TEXT_AXES = tuple(i.name for i in INPUTS if i.axis and i.choices)

#: Default number of points per vectorised chunk (one task on Dask).
CHUNK_SIZE = 50_000

#: Columns of text, missing as None (numbers are missing as NaN).
_TEXT_COLUMNS = ("phase", "does_not_apply", "out_of_range", "error")


# --- axes and tasks -----------------------------------------------------------------------------


def _axis_values(name: str, values: Any) -> np.ndarray:
    if name not in AXES:
        raise InputError(f"unknown table axis {name!r}; allowed axes: {', '.join(AXES)}")
    if name in _TEXT_AXES:
        arr = np.atleast_1d(np.asarray(values, dtype=object))
    else:
        try:
            arr = np.atleast_1d(np.asarray(values, dtype=float))
        except (TypeError, ValueError):
            raise InputError(
                f"axis {name} must be numbers [{AXES[name]}]; got {values!r}"
            ) from None
        if not np.all(np.isfinite(arr)):
            raise InputError(f"axis {name} must be finite [{AXES[name]}]; got NaN or inf")
    if arr.ndim != 1 or arr.size == 0:
        raise InputError(f"axis {name} must be a scalar or a non-empty 1-D sequence")
    return arr


@dataclass
class _Task:
    """One vectorised chunk: fixed loop-axis values and a flat array of (T, P) states."""

    index: int
    case: dict[str, Any]
    overrides: dict[str, Any]
    source: Any
    T: np.ndarray
    P: np.ndarray
    axis_names: tuple[str, ...]
    phase: str | None = None  # the case's phase: points of another phase are refused
    reactor: dict[str, Any] | None = None


def _with_reactor(task: _Task, design: Any, n: int, cols: dict[str, np.ndarray],
                  meta: dict[str, tuple], errors: np.ndarray) -> None:
    """Add the reactor option's columns (:mod:`fbunit.table.reactor_columns`) in place."""
    if task.reactor is None:
        return
    rc, rm, errs = reactor_columns(design, task.reactor, n)
    cols.update(rc)
    meta.update(rm)
    for i, e in enumerate(errs):
        if e is not None and errors[i] is None:
            errors[i] = e


def _build_tasks(
    case: dict[str, Any], axes: Mapping[str, Any], chunk_size: int
) -> tuple[list[_Task], Any, list[str], int]:
    source, T0, P0 = _fluid_source(case)
    arrays = {k: _axis_values(k, v) for k, v in axes.items() if v is not None}
    T = arrays.pop("T", None)
    P = arrays.pop("P", None)
    if T is None:
        if T0 is None:
            raise InputError("give T [K]: the case has no temperature")
        T = np.array([float(T0)])
    if P is None:
        if P0 is None:
            raise InputError("give P [Pa]: the case has no pressure")
        P = np.array([float(P0)])
    if np.any(T <= 0) or np.any(P <= 0):
        raise InputError("axes T [K] and P [Pa] must be > 0")
    TT, PP = np.meshgrid(T, P, indexing="ij")
    TT, PP = TT.ravel(), PP.ravel()
    n_tp = TT.size
    chunk_size = max(1, int(chunk_size))
    bounds = [(i, min(i + chunk_size, n_tp)) for i in range(0, n_tp, chunk_size)]
    loop_names = list(arrays)
    combos = list(itertools.product(*(arrays[k] for k in loop_names))) or [()]
    # the fluid travels as the task's source; the rest of the case as plain values
    base = {
        k: v for k, v in case.items() if k not in ("T", "P", "fluid", "backend", "fluid_options")
    }
    # an axis over a speed or flow replaces the case's own one of that kind
    for k in loop_names:
        for group in (_SPEED_KEYS, _FLOW_KEYS):
            if k in group:
                for other in group:
                    base.pop(other, None)
    phase = _case_phase(source, T0, P0, TT, PP)
    tasks: list[_Task] = []
    for combo in combos:
        ov = {k: (val.item() if hasattr(val, "item") else val) for k, val in zip(loop_names, combo)}
        for lo, hi in bounds:
            tasks.append(
                _Task(len(tasks), base, ov, source, TT[lo:hi], PP[lo:hi], tuple(loop_names),
                      phase)
            )
    names = [*loop_names, "T", "P"]
    return tasks, source, names, len(combos) * n_tp


def _case_phase(source: Any, T0: Any, P0: Any, TT: np.ndarray, PP: np.ndarray) -> str | None:
    """The phase of the case at its own state (else at the first grid point): a table of a
    liquid bed refuses points where the fluid has boiled, and a gas bed's points where it
    has condensed (issue 11: a water table to 150 degC at 1 atm became steam rows)."""
    T, P = (T0, P0) if T0 is not None and P0 is not None else (TT[0], PP[0])
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return str(np.asarray(source.make(float(T), float(P)).phase).reshape(-1)[0])
    except FbunitError:
        return None


# --- running one task -----------------------------------------------------------------------

#: One task at a time per process: a task silences warnings (``warnings.catch_warnings`` edits
#: the process-wide filter list) and may share thermo backend objects with other threads.
#: CoolProp states are per thread already.  A lock, not a cache.
_LOCK = threading.RLock()


class FluidCache:
    """The fluid states of one table's T x P chunks, kept while its loop axes run over them.

    The loop axes (velocity ratio, particle size...) size the same T x P chunk once per
    value, so the chunk's fluid is evaluated once and reused.  A cache belongs to one
    :class:`TaskRunner` (one table call, or one worker process on Dask) and holds at most
    ``max_size`` states, the oldest dropped first.
    """

    def __init__(self, max_size: int = 8) -> None:
        self.max_size = int(max_size)
        self._states: dict[Any, Any] = {}

    def fluid(self, source: Any, T: np.ndarray, P: np.ndarray) -> Any:
        """The fluid of ``source`` at the states ``(T, P)``, evaluated once per chunk."""
        key = (source.key(), T.tobytes(), P.tobytes())
        fl = self._states.get(key)
        if fl is None:
            fl = source.make(T, P)
            if len(self._states) >= self.max_size:
                self._states.pop(next(iter(self._states)))
            self._states[key] = fl
        return fl

    def __len__(self) -> int:
        return len(self._states)


def _scalar_names() -> Any:
    return CALCS


def _collect(
    design: Any, n: int
) -> tuple[dict[str, np.ndarray], dict[str, tuple], np.ndarray, np.ndarray]:
    """Values of every scalar quantity (flat, length n), their (unit, method, reference), and
    the per-point valid flag and out-of-range list.  ``values`` also holds ``phase`` (the
    fluid's phase at each point) and ``does_not_apply`` (per point, the quantities whose
    model does not apply there and why; their values are missing, NaN, never a number of
    the wrong model)."""
    calcs = _scalar_names()
    shape = design.unit.shape
    values: dict[str, np.ndarray] = {
        "phase": np.broadcast_to(np.asarray(design.fluid.phase, dtype=str), shape).reshape(-1)
    }
    meta: dict[str, tuple] = {}
    valid = np.ones(n, dtype=bool)
    bad_names: list[tuple[str, np.ndarray]] = []
    na_at = np.zeros(n, dtype=bool)
    na_names: list[tuple[Any, np.ndarray]] = []
    for name in design.applicable():
        if calcs[name].per_class:
            continue
        q = design[name]
        if q.value is None:
            values[name] = np.full(n, np.nan)
            applies: Any = np.zeros(n, dtype=bool)
        else:
            values[name] = _flat(q.value, shape, n)
            applies = q.applies
            if applies is True or (isinstance(applies, bool | np.bool_) and applies):
                applies = None  # the usual case: applies everywhere
            else:
                applies = np.broadcast_to(np.asarray(applies, dtype=bool), shape).reshape(-1)
        meta[name] = (q.unit, q.method, q.reference)
        if applies is not None and not applies.all():
            na_at |= ~applies
            na_names.append((q, ~applies))
        ok = q.valid
        if ok is True or (isinstance(ok, bool | np.bool_) and ok):
            continue  # the usual case: valid everywhere, nothing to broadcast
        ok = np.broadcast_to(np.asarray(ok, dtype=bool), shape).reshape(-1)
        if not ok.all():
            valid &= ok
            bad_names.append((name, ~ok))
    if na_names:
        values["does_not_apply"] = _not_applicable(na_names, na_at, n)
    return values, meta, valid, _out_of_range(bad_names, valid, n)


def _not_applicable(na_names: list[tuple[Any, np.ndarray]], na_at: np.ndarray,
                    n: int) -> np.ndarray:
    """Per point, the quantities that do not apply there grouped by why (None where all
    apply): ``"d_b, u_b: fixed bed; ..."``.  One label per distinct pattern of (quantity,
    reason) over the points, not one per point."""
    import pandas as pd

    col = np.full(n, None, dtype=object)
    at = np.flatnonzero(na_at)
    reasons: dict[str, int] = {}
    codes = np.full((at.size, len(na_names)), -1, dtype=np.intp)
    factorized: dict[tuple[int, bytes], Any] = {}  # (reason array, points) -> codes
    for k, (q, mask) in enumerate(na_names):
        m = mask[at]
        if q.reason_at is None:
            codes[m, k] = reasons.setdefault(q.reason, len(reasons))
            continue
        # the few distinct reasons (hashed, not sorted), then one gather: no per-point loop;
        # once per reason array and set of points (quantities that inherit their reasons
        # from one model share both)
        key = (id(q.reason_at), m.tobytes())
        seen = factorized.get(key)
        if seen is None:
            seen = factorized[key] = pd.factorize(
                np.asarray(np.ravel(q.reason_at), dtype=object)[at[m]], use_na_sentinel=False)
        why, distinct = seen
        code_of = np.array([reasons.setdefault(str(r) or q.reason, len(reasons))
                            for r in distinct], dtype=np.intp)
        codes[m, k] = code_of[why]
    text = list(reasons)
    first, inverse = _row_patterns(codes, len(reasons) + 1)
    patterns = codes[first]
    labels = np.empty(len(patterns), dtype=object)
    for i, row in enumerate(patterns):
        by: dict[str, list[str]] = {}
        for (q, _), c in zip(na_names, row.tolist()):
            if c >= 0:
                by.setdefault(text[c], []).append(q.name)
        labels[i] = "; ".join(f"{', '.join(v)}: {r}" for r, v in by.items())
    col[at] = labels[np.ravel(inverse)]
    return col


def _row_patterns(codes: np.ndarray, base: int) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of ``codes`` (small ints >= -1, below ``base - 1``): the index of
    each one's first row and, per row, which distinct row it is.  The rows are folded
    into one integer key column by column (re-numbered when the key grows large), so the
    sort is of integers, not of rows."""
    key = np.zeros(codes.shape[0], dtype=np.int64)
    for k in range(codes.shape[1]):
        key = key * base + (codes[:, k] + 1)
        if k + 1 < codes.shape[1] and int(key.max(initial=0)) > 2**62 // (base * base):
            key = np.unique(key, return_inverse=True)[1].astype(np.int64).ravel()
    _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    return first, np.ravel(inverse)


def _flat(value: Any, shape: tuple[int, ...], n: int) -> np.ndarray:
    """``value`` broadcast to the chunk's ``shape``, as a flat array of its own (a column)."""
    a = np.asarray(value)
    if a.ndim == 0:
        return np.full(n, a)
    if a.size == n:
        return a.reshape(-1)
    return np.broadcast_to(a, shape).reshape(-1).copy()


def _out_of_range(bad_names: list[tuple[str, np.ndarray]], valid: np.ndarray, n: int) -> Any:
    """Per point, the names of the quantities out of their validity range, comma-joined."""
    oor = np.full(n, "", dtype=object)
    if not bad_names:
        return oor
    bad = np.flatnonzero(~valid)
    # one label per distinct pattern of failing quantities, not one join per point
    masks = np.stack([mask[bad] for _, mask in bad_names], axis=1)
    patterns, inverse = np.unique(masks, axis=0, return_inverse=True)
    labels = np.array(
        [",".join(nm for (nm, _), m in zip(bad_names, row) if m) for row in patterns],
        dtype=object,
    )
    oor[bad] = labels[np.ravel(inverse)]
    return oor


@dataclass
class _Result:
    index: int
    columns: dict[str, np.ndarray]
    meta: dict[str, tuple]
    warnings: list[str]
    n_failed: int


class TaskRunner:
    """Sizes design-table tasks: ``runner(task)`` sizes one chunk, vectorised, and re-runs
    it point by point if that raises.

    The runner owns the :class:`FluidCache` its tasks share.  Sent to other processes (Dask)
    it travels without its cache and starts an empty one there: fluid states hold library
    objects that cannot be pickled.
    """

    def __init__(self, max_fluids: int = 8) -> None:
        self.fluids = FluidCache(max_fluids)

    def __call__(self, task: _Task) -> _Result:
        return _run_task(task, self.fluids)

    def __reduce__(self) -> tuple[type, tuple[int]]:
        return (TaskRunner, (self.fluids.max_size,))


def _phase_error(task: _Task, fluid: Any) -> np.ndarray:
    """Per point: why the point is refused for its phase (None where it is the case's)."""
    n = task.T.size
    out = np.full(n, None, dtype=object)
    if task.phase is None:
        return out
    phase = np.broadcast_to(np.asarray(fluid.phase), (n,)).astype(str)
    liquid = task.phase == "liquid"
    wrong = (phase == "twophase") | ((phase == "liquid") != liquid)
    for i in np.flatnonzero(wrong).tolist():  # the text only where a point is refused
        p = str(phase[i])
        if p == "twophase" or (p == "liquid") != liquid:
            out[i] = (
                f"PhaseError: the fluid is {p} at T={task.T[i]:g} K, P={task.P[i]:g} Pa, but "
                f"the case is a {'liquid' if liquid else 'gas'} bed (its own state is "
                f"{task.phase}): not sized as a {'gas' if liquid else 'liquid'} bed"
            )
    return out


def _run_task(task: _Task, fluids: FluidCache) -> _Result:
    """Size one chunk, vectorised; if that raises, point by point."""
    n = task.T.size
    with _LOCK, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            fluid = fluids.fluid(task.source, task.T, task.P)
            if _phase_error(task, fluid).astype(bool).any():  # a text where refused, else None
                return _pointwise(task)
            design = _make_unit(task.case, task.overrides, fluid).size()
            values, meta, valid, oor = _collect(design, n)
            cols = _axis_columns(task, n)
            cols.update({k: v for k, v in values.items() if k not in cols})
            cols["valid"] = valid
            cols["out_of_range"] = oor
            cols["error"] = np.full(n, None, dtype=object)
            _with_reactor(task, design, n, cols, meta, cols["error"])
            return _Result(task.index, cols, meta, _tag(task, design.warnings), 0)
        except Exception as exc:  # noqa: BLE001  (re-run point by point to locate the failure)
            if n == 1:
                return _failed(task, exc)
            return _pointwise(task)


def _tag(task: _Task, msgs: Iterable[str]) -> list[str]:
    if not task.overrides:
        return list(msgs)
    label = ", ".join(f"{k}={v}" for k, v in task.overrides.items())
    return [f"[{label}] {m}" for m in msgs]


def _axis_columns(task: _Task, n: int) -> dict[str, np.ndarray]:
    cols: dict[str, np.ndarray] = {}
    for k in task.axis_names:
        val = task.overrides[k]
        cols[k] = np.full(n, val, dtype=object if isinstance(val, str) else float)
    cols["T"] = np.asarray(task.T, dtype=float)
    cols["P"] = np.asarray(task.P, dtype=float)
    return cols


def _error_text(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"


def _failed(task: _Task, exc: BaseException) -> _Result:
    n = task.T.size
    cols = _axis_columns(task, n)
    cols["valid"] = np.zeros(n, dtype=bool)
    cols["out_of_range"] = np.full(n, "", dtype=object)
    cols["error"] = np.full(n, _error_text(exc), dtype=object)
    return _Result(task.index, cols, {}, [], n)


def _pointwise(task: _Task) -> _Result:
    n = task.T.size
    rows: list[dict[str, Any] | None] = []
    errors = np.full(n, None, dtype=object)
    valid = np.zeros(n, dtype=bool)
    oor = np.full(n, "", dtype=object)
    meta: dict[str, tuple] = {}
    msgs: list[str] = []
    for i in range(n):
        try:
            fluid = task.source.make(float(task.T[i]), float(task.P[i]))
            wrong = _phase_error(_Task(task.index, task.case, task.overrides, task.source,
                                       task.T[i:i + 1], task.P[i:i + 1], task.axis_names,
                                       task.phase, task.reactor), fluid)[0]
            if wrong is not None:
                errors[i] = wrong
                rows.append({"phase": str(np.asarray(fluid.phase).reshape(-1)[0])})
                continue
            design = _make_unit(task.case, task.overrides, fluid).size()
            vals, m, ok, bad = _collect(design, 1)
            err = np.full(1, None, dtype=object)
            _with_reactor(task, design, 1, vals, m, err)
            errors[i] = err[0]
        except Exception as exc:  # noqa: BLE001  (the point's error goes in its row)
            errors[i] = _error_text(exc)
            rows.append(None)
            continue
        rows.append({k: v[0] for k, v in vals.items()})
        meta.update({k: val for k, val in m.items() if k not in meta})
        valid[i], oor[i] = ok[0], bad[0]
        msgs.extend(design.warnings)
    cols = _axis_columns(task, n)
    names: list[str] = []
    for r in rows:
        if r:
            names.extend(k for k in r if k not in names)
    for name in names:
        if name in cols:
            continue
        sample = next(r[name] for r in rows if r and name in r)
        if isinstance(sample, str) or name in _TEXT_COLUMNS:
            col = np.full(n, None, dtype=object)
        else:
            col = np.full(n, np.nan)
        for i, r in enumerate(rows):
            if r and name in r:
                col[i] = r[name]
        cols[name] = col
    cols["valid"] = valid
    cols["out_of_range"] = oor
    cols["error"] = errors
    return _Result(
        task.index, cols, meta, _tag(task, sorted(set(msgs))),
        int(sum(e is not None for e in errors)),
    )


# --- assembling -------------------------------------------------------------------------------


def _assemble(results: Sequence[_Result], axis_names: list[str], n_points: int) -> Any:
    import pandas as pd

    results = sorted(results, key=lambda r: r.index)
    names: list[str] = []
    for r in results:
        names.extend(k for k in r.columns if k not in names)
    tail = ["does_not_apply", "valid", "out_of_range", "error"]
    if not any("does_not_apply" in r.columns for r in results):
        tail = tail[1:]
    order = [*axis_names, *(k for k in names if k not in axis_names and k not in tail), *tail]
    data: dict[str, Any] = {}
    for name in order:
        cols = [r.columns.get(name) for r in results]
        # a chunk that failed as a whole lacks the column: missing values there, None in a
        # column of text (not the string "nan"), NaN in a numeric one
        text = name in _TEXT_COLUMNS or any(c is not None and c.dtype.kind in "UO" for c in cols)
        fill, kind = (None, object) if text else (np.nan, float)
        parts = [
            c if c is not None else np.full(r.columns["T"].size, fill, dtype=kind)
            for c, r in zip(cols, results)
        ]
        if len(parts) == 1:  # one chunk (the usual table): its columns as they are
            col = parts[0]
        else:
            if text:
                # a text quantity that does not apply anywhere in a chunk comes as NaN: it
                # reads "n/a" as in a chunk where it applies at some points only
                parts = [np.full(p.size, NOT_APPLICABLE, dtype=object) if p.dtype.kind == "f"
                         else p.astype(object) for p in parts]
            elif any(p.dtype == object for p in parts):
                parts = [p.astype(object) for p in parts]
            col = np.concatenate(parts) if parts else np.array([])
        data[name] = _text(col) if col.dtype.kind == "U" or name == "out_of_range" else col
    # the columns are this call's own arrays: no copy, and no consolidation into one block
    df = pd.DataFrame(data, copy=False)
    meta: dict[str, tuple] = {}
    msgs: list[str] = []
    for r in results:
        for k, val in r.meta.items():
            meta.setdefault(k, val)
        msgs.extend(m for m in r.warnings if m not in msgs)
    units = {k: AXES[k] for k in axis_names}
    units.update({k: m[0] for k, m in meta.items() if k not in units})
    units.update({k: "-" for k in _TEXT_COLUMNS if k in df.columns})
    units["valid"] = "-"
    df.attrs["units"] = units
    df.attrs["methods"] = {k: m[1] for k, m in meta.items()}
    df.attrs["references"] = {k: m[2] for k, m in meta.items()}
    df.attrs["axes"] = list(axis_names)
    df.attrs["warnings"] = msgs
    df.attrs["n_failed"] = int(sum(r.n_failed for r in results))
    if len(df) != n_points:  # pragma: no cover  (internal consistency)
        raise FbunitError(f"design table has {len(df)} rows for {n_points} points")
    return df


@functools.cache
def _text_dtype() -> Any:
    """The dtype pandas infers for a column of Python strings: ``str`` from pandas 3; None
    where it is plain object (pandas 2)."""
    import pandas as pd

    dtype = pd.Series(np.array(["a"], dtype=object)).dtype
    return None if dtype == np.dtype("O") else dtype


def _text(col: np.ndarray) -> Any:
    """A column of strings in the dtype pandas would infer for it, built without the
    inference (about 0.5 ms per 10,000 numpy strings)."""
    import pandas as pd

    dtype = _text_dtype()
    if col.size and (col == col[0]).all():  # one value throughout: convert one, repeat it
        idx = np.zeros(col.size, dtype=np.intp)
        one = np.array([col[0]], dtype=object)
        return one[idx] if dtype is None else pd.array(one, dtype=dtype).take(idx)
    if col.dtype.kind == "U" and col.size:
        # a few distinct values (a regime, a group, a phase): found on a sample, checked
        # against every point, then one gather instead of converting each string
        distinct = np.unique(col[:: max(1, col.size // 256)])
        idx = np.minimum(np.searchsorted(distinct, col), distinct.size - 1)
        if (distinct[idx] == col).all():
            one = distinct.astype(object)
            return one[idx] if dtype is None else pd.array(one, dtype=dtype).take(idx)
    col = col.astype(object)
    return col if dtype is None else pd.array(col, dtype=dtype)


@typed
def design_table(
    case: Any,
    *,
    T: Any = None,
    P: Any = None,
    scheduler: Any = None,
    chunk_size: int = CHUNK_SIZE,
    surface: Any = "auto",
    progress: bool = False,
    dask_options: Mapping[str, Any] | None = None,
    reactor: Any = None,
    max_memory: Any = None,
    **axes: Any,
) -> Any:
    """Size a case over the Cartesian product of the axes given; one row per point.

    Parameters
    ----------
    case : FluidisedBedUnit or dict or str or Path
        The bed: a unit, a dict of its inputs (as :data:`fbunit.cases.DEFAULT`), a built-in
        case name or a TOML case file.
    T : float or sequence, optional
        Temperatures [K] (default: the case's).
    P : float or sequence, optional
        Pressures [Pa] (default: the case's).
    scheduler : None or str or distributed.Client, optional
        None: run here, serially.  ``"local"``: a Dask ``LocalCluster``; ``"tcp://host:port"``:
        a running Dask scheduler; or a ``distributed.Client``.  See :mod:`fbunit.table.dask`.
    chunk_size : int
        Largest number of T x P points sized in one vectorised call (one Dask task).
    surface : "auto" or bool or PropertySurface
        ``"auto"``: thermo fluids go through a fitted property surface
        (:mod:`fbunit.properties.surface`), others are evaluated directly; ``True``/``False``
        forces it; a fitted :class:`~fbunit.properties.surface.PropertySurface` is used as it
        is.
    progress : bool
        Show a tqdm progress bar (when tqdm is installed) if the table takes over a second.
    dask_options : mapping, optional
        Keyword arguments of ``distributed.LocalCluster`` for ``scheduler="local"`` (e.g.
        ``{"n_workers": 2, "processes": False}``).
    reactor : None or True or dict, optional
        Add columns from the bubbling-bed reactor model, point by point (True, or a dict of
        :class:`~fbunit.models.bubbling_reactor.BubblingBedReactor` options such as
        ``{"growth": "mori_wen"}``): ``reactor_H_f``, ``reactor_dP_bed``, ``reactor_u_out``,
        ``reactor_d_b_top`` and, with ``k_r``, ``reactor_conversion``
        (:mod:`fbunit.table.reactor_columns`).
    max_memory : int or str, optional
        Memory limit [bytes, or "4GB"]; default ``FBUNIT_MAX_MEMORY`` or half the machine's
        memory.  A table whose estimate is past it is refused before any work
        (:class:`~fbunit.errors.MemoryLimitError`, :mod:`fbunit._limits`).
    **axes
        Other axes by input name, each a scalar or 1-D sequence in SI units: ``u_ratio``
        [-], ``u0`` [m/s], ``d_p`` [m] (replaces a size distribution by that one size),
        ``rho_p`` [kg/m^3], ``H_mf`` [m], ``D_t`` [m], ... (see :data:`AXES`).

    Returns
    -------
    pandas.DataFrame
        One row per point (outer axes first, then T, then P varying fastest); units in
        ``df.attrs["units"]``.

    Examples
    --------
    >>> df = design_table("default", T=[900.0, 1100.0], P=[1e5, 2e5], u_ratio=[4.0, 8.0])
    >>> len(df), list(df.columns[:3])
    (8, ['u_ratio', 'T', 'P'])
    >>> df.attrs["units"]["u_mf"]
    'm/s'
    """
    check_table_memory({"T": T, "P": P, **axes}, max_memory)
    cs = resolve_case(case)
    tasks, source, names, n_points = _build_tasks(cs, {"T": T, "P": P, **axes}, chunk_size)
    ropts = reactor_options(reactor)
    for t in tasks:
        t.reactor = ropts
    surface_report = None
    use_surface = surface
    if surface == "auto":
        use_surface = getattr(source, "backend", None) == "thermo"
    if use_surface is not False and use_surface is not None:
        surf = _surface_for(source, tasks, use_surface)
        surface_report = surf.error_report()
        src = _SurfaceSource(surf)
        for t in tasks:
            t.source = src
    runner = TaskRunner()  # its fluid cache serves the loop axes of this table only
    if scheduler is None:
        results = [runner(t) for t in _progress(tasks, progress, n_points)]
    else:
        results = run_tasks(
            runner, tasks, scheduler, progress=progress, **dict(dask_options or {})
        )
    df = _assemble(results, names, n_points)
    if surface_report is not None:
        df.attrs["surface_error"] = surface_report
    return df


def _surface_for(source: Any, tasks: Sequence[_Task], given: Any) -> Any:
    if isinstance(given, PropertySurface):
        return given
    if not isinstance(source, _FluidSpec):
        raise InputError(
            "surface=True needs the fluid by name or composition (a case dict or file), not a "
            "Fluid object"
        )
    T = np.concatenate([t.T for t in tasks])
    P = np.concatenate([t.P for t in tasks])
    return surface_for(
        source.spec,
        (float(T.min()), float(T.max())),
        (float(P.min()), float(P.max())),
        backend=source.backend,
        **source.options,
    )


def _progress(tasks: Sequence[_Task], progress: bool, n_points: int) -> Iterable[_Task]:
    if not progress:
        return tasks
    try:
        from tqdm.auto import tqdm
    except ImportError:  # tqdm is an optional extra: no bar without it
        return tasks
    return tqdm(tasks, desc=f"sizing {n_points} points", unit="chunk", delay=1.0, leave=False)
