"""The lazy design object returned by :meth:`FluidisedBedUnit.size`.

A :class:`Design` computes a quantity the first time it is asked for, and only
the quantities that one needs: ``design.u_mf`` runs the property lookup and the
U_mf correlation, never the bubble model.  Each quantity is a :class:`Quantity`
carrying value, unit, method, reference and a validity flag.  The recipes live
in a table of :class:`Calc` entries (one per quantity, filled by the ``calcs_*``
modules of this package); :attr:`Design.computed` lists what actually ran, in
order, so laziness is testable.

Warnings from correlations used outside their range are collected in
:attr:`Design.warnings` (and flagged ``valid=False``), never printed.

Two things travel along the dependency graph of a design (every quantity a recipe read is
an edge, recorded as the recipe runs, in :attr:`Quantity.inputs`):

* **validity**: a quantity is valid only where its own method was in range *and* every
  input was; :meth:`Design.why` walks the graph back to the numbers that were out of range;
* **applicability**: a recipe raises :class:`~fbunit.errors.NotApplicable` where its model
  does not apply (a fixed bed has no bubbles); the design records a :class:`Quantity` whose
  value is None and whose ``reason`` says why, and every quantity computed from it does not
  apply either, for the same reason.  In an array design a quantity may apply at some points
  only: its ``applies`` mask says where, and a reader outside the recipes sees NaN (or
  ``"n/a"`` for a verdict) at the other points, never a number of the wrong model.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._validate import checked_init
from ..errors import FbunitError, InputError, NotApplicable
from ..registry import REGISTRY, Quantity

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

    from .unit import FluidisedBedUnit

__all__ = ["Quantity", "Design", "Calc", "CALCS", "calc", "given", "derived", "partly",
           "reason_at", "float_or_array", "NOT_APPLICABLE"]

#: What a verdict (a text quantity) reads at the points of an array design where its model
#: does not apply; numbers read NaN there.
NOT_APPLICABLE = "n/a"


def given(value: Any, reference: str = "") -> Quantity:
    """A recipe's result that is an input of the unit, reported as method ``"given"``.

    >>> given(0.45).kind
    'given'
    """
    return Quantity(value, True, method="given", reference=reference, kind="given")


def derived(
    value: Any, method: str, reference: str = "", valid: Any = True, *, kind: str = "definition"
) -> Quantity:
    """A recipe's result computed without the registry: a definition, a balance or a property.

    ``method`` is a short label of how (``"u_ratio * U_mf"``, ``"solids balance"``);
    ``kind`` is ``"definition"`` (default), ``"balance"`` or ``"property"``.

    >>> q = derived(1.2, "H_mf/(1 - delta)", "Holdich (2002) sec. 7.5", kind="balance")
    >>> q.method, q.kind
    ('H_mf/(1 - delta)', 'balance')
    """
    return Quantity(value, valid, method=method, reference=reference, kind=kind)


def partly(q: Quantity, applies: Any, reason: str, reason_at: Any = None) -> Quantity:
    """``q`` where ``applies`` (a bool array over the design's states) and not elsewhere.

    For a recipe whose model holds at some points of an array design only: the values at the
    other points must still be finite (computed from harmless stand-in inputs), the design
    hides them.  Where ``applies`` is False everywhere, raise
    :class:`~fbunit.errors.NotApplicable` instead.  ``reason_at`` (an array of str over the
    states) gives each point its own reason where they differ; ``reason`` names them all.

    >>> partly(given(np.array([1.0, 2.0])), np.array([True, False]), "fixed bed").reason
    'fixed bed'
    """
    a = np.asarray(applies, dtype=bool)
    if a.all():
        return q
    if not a.any():
        raise NotApplicable(reason, reason_at=reason_at)
    at = None if reason_at is None else np.where(a, "", np.asarray(reason_at, dtype=object))
    # where the model does not apply its value is a stand-in: its range flags mean nothing
    valid = np.logical_or(q.valid, ~a)
    return q.evolve(valid=valid, applies=np.logical_and(q.applies, a), reason=reason,
                   reason_at=at)


def float_or_array(x: Any) -> Any:
    """A Python float for a 0-d value (a single-state design), else the array as it is."""
    return float(x) if np.ndim(x) == 0 else x


def reason_at(q: Quantity, j: int) -> str:
    """Why ``q`` does not apply at point ``j`` (flat index) of an array design."""
    if q.reason_at is None:
        return q.reason
    return str(np.ravel(q.reason_at)[j]) or q.reason


def _all_true(valid: Any) -> bool:
    if valid is True:
        return True
    if type(valid) is np.ndarray:
        return bool(valid.all())  # the method: no dispatch through np.all
    return bool(np.all(valid))


def _and(a: Any, b: Any) -> Any:
    out = np.logical_and(a, b)
    return bool(out) if np.ndim(out) == 0 else out


def _or(a: Any, b: Any) -> Any:
    out = np.logical_or(a, b)
    return bool(out) if np.ndim(out) == 0 else out


def _masked(q: Quantity) -> Quantity:
    """The quantity as a reader outside the recipes sees it: NaN (``"n/a"``) where it does
    not apply."""
    if q.value is None or _all_true(q.applies):
        return q
    val = np.asarray(q.value)
    mask = np.broadcast_to(np.asarray(q.applies, dtype=bool), val.shape)
    if val.dtype.kind in "US":
        out = np.where(mask, val, NOT_APPLICABLE)
    else:
        out = np.where(mask, val.astype(float), np.nan)
    return q.evolve(value=out)


def kept(func: Callable[[Design], Any]) -> Callable[[Design], Any]:
    """Decorator: a helper of one argument, the design, whose result :meth:`Design.aux`
    keeps for the design's life (it must depend on the design's quantities only)."""

    @functools.wraps(func)
    def wrapper(d: Design) -> Any:
        return d.aux(func.__qualname__, lambda: func(d))

    return wrapper


@dataclass(frozen=True)
class Calc:
    """How to compute one design quantity from others."""

    name: str
    unit: str
    symbol: str
    description: str
    func: Callable[[Design], Any]
    applies: Callable[[Design], bool]
    per_class: bool = False
    own_domain: bool = False


#: Recipes for every design quantity, by name (filled at import by the calcs_* modules).
CALCS: dict[str, Calc] = {}

def _ALWAYS(d: Design) -> bool:
    return True


def calc(
    name: str,
    unit: str,
    symbol: str,
    description: str,
    *,
    applies: Callable[[Design], bool] = _ALWAYS,
    per_class: bool = False,
    own_domain: bool = False,
) -> Callable[[Callable[[Design], Any]], Callable[[Design], Any]]:
    """Register the recipe of a design quantity.

    ``applies`` says whether the quantity exists for this kind of bed at all (gas or liquid,
    plate or not).  Where it exists but its model does not hold (a fixed bed has no bubbles)
    the recipe raises :class:`~fbunit.errors.NotApplicable`, or returns :func:`partly` for
    an array design; a quantity read from one that does not apply does not apply either,
    unless ``own_domain`` says the recipe has its own answer there (the bubble fraction of a
    fixed bed is 0, whatever its bubble size would be).

    The function takes the design and returns a :class:`~fbunit.registry.Quantity`:
    from :meth:`Design.evaluate` (a registry correlation: provenance comes with it), or
    from :func:`given` / :func:`derived`; a plain value is a definition (method
    ``"definition"``).  The older tuple form ``(value, method, reference[, valid])`` is
    still read, as a definition.
    """

    def deco(func: Callable[[Design], Any]) -> Callable[[Design], Any]:
        if name in CALCS:
            raise ValueError(f"design quantity {name!r} defined twice")
        CALCS[name] = Calc(name, unit, symbol, description, func, applies, per_class,
                           own_domain)
        return func

    return deco


@checked_init
class Design:
    """Lazy results of sizing one fluidised bed (see the module docstring).

    Access a quantity as an attribute (``design.u_mf``) or by name
    (``design["u_mf"]``); ``design.value("u_mf")`` gives the bare value.
    """

    def __init__(self, unit: FluidisedBedUnit) -> None:
        self.unit = unit
        self.fluid = unit.fluid
        self.solids = unit.solids
        self.methods: dict[str, str] = dict(unit.methods)
        self._q: dict[str, Quantity] = {}
        self._stack: list[str] = []  # the recipes running now, innermost last
        self._deps: dict[str, dict[str, None]] = {}  # quantity -> inputs read, in order
        # quantity -> (valid everywhere, applies everywhere): read once per quantity, not
        # once per edge of the graph
        self._everywhere: dict[str, tuple[bool, bool]] = {}
        # helper results several recipes read (see aux), with the quantities they read
        self._aux: dict[str, tuple[Any, tuple[str, ...]]] = {}
        self.warnings: list[str] = []

    # --- access -----------------------------------------------------------------
    def __getattr__(self, name: str) -> Quantity:
        if name.startswith("_") or name not in CALCS:
            raise AttributeError(
                f"{type(self).__name__!s} has no quantity {name!r}; see Design.names()"
            )
        return self[name]

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | set(self.applicable()))

    def __getitem__(self, name: str) -> Quantity:
        q = self._read(name)
        return q if self._stack else _masked(q)

    def value(self, name: str) -> Any:
        """The bare value of a quantity (computing it if needed).

        Raises :class:`~fbunit.errors.NotApplicable` (with the reason) for a quantity that
        does not apply to this bed; ``design[name]`` gives its record (value None) instead.
        """
        q = self._read(name)
        if self._stack:
            return q.value
        if q.value is None:
            raise NotApplicable(f"{name} does not apply: {q.reason}", name=name)
        return _masked(q).value

    def _read(self, name: str) -> Quantity:
        """The stored quantity, computed if needed; inside a recipe, the read is an edge of
        the dependency graph and an input that does not apply raises NotApplicable."""
        q = self._q.get(name)
        if q is None:
            q = self._compute(name)
        if self._stack:
            self._deps[self._stack[-1]][name] = None
            if q.value is None:
                raise NotApplicable(q.reason, name=name, reason_at=q.reason_at)
        return q

    def __contains__(self, name: str) -> bool:
        return name in CALCS and CALCS[name].applies(self)

    @property
    def computed(self) -> tuple[str, ...]:
        """Names of the quantities computed so far, in the order they were computed."""
        return tuple(self._q)

    @staticmethod
    def names() -> list[str]:
        """Every quantity a design can compute."""
        return list(CALCS)

    def applicable(self) -> list[str]:
        """Quantities that apply to this bed (gas or liquid, distributor or not, ...)."""
        return [n for n, c in CALCS.items() if c.applies(self)]

    def __iter__(self) -> Iterator[Quantity]:
        for n in self.applicable():
            yield self[n]

    # --- evaluation -----------------------------------------------------------------
    def _compute(self, name: str) -> Quantity:
        c = CALCS.get(name)
        if c is None:
            raise InputError(f"unknown design quantity {name!r}; known: {', '.join(CALCS)}")
        if not c.applies(self):
            raise NotApplicable(f"{name} does not apply to this bed ({self.describe()})",
                                name=name)
        if name in self._stack:
            raise FbunitError(f"circular dependency while computing {name}")
        self._stack.append(name)
        self._deps[name] = {}
        try:
            q = _to_quantity(c, c.func(self))
        except NotApplicable as exc:
            q = Quantity(None, True, method="does not apply", kind="definition", name=c.name,
                         unit=c.unit, symbol=c.symbol, description=c.description,
                         reason=exc.reason, applies=False, reason_at=exc.reason_at)
        finally:
            self._stack.pop()
        q = self._propagate(c, q)
        self._q[name] = q
        self._everywhere[name] = (_all_true(q.valid), _all_true(q.applies))
        return q

    def _propagate(self, c: Calc, q: Quantity) -> Quantity:
        """AND the validity and applicability of the inputs into ``q``; record the edges;
        name the record after the recipe (one copy of it)."""
        inputs = tuple(self._deps.get(c.name, ()))
        if q.value is None:
            return q.evolve(inputs=inputs, name=c.name, unit=c.unit, symbol=c.symbol,
                            description=c.description)
        valid, applies, reason, why_at = q.valid, q.applies, q.reason, q.reason_at
        bad: list[str] = []
        for n in inputs:
            iq = self._q[n]
            iv, ia = iq.valid, iq.applies
            valid_all, applies_all = self._everywhere[n]
            if valid_all and applies_all:
                continue  # the usual edge: nothing to AND in
            if CALCS[n].per_class and not c.per_class:  # a total over the size classes
                # flags with a class axis (classes x states) reduce over it; flags of the
                # states alone (inherited from u0, U_mf, ...) are already per state
                k = len(self.unit.shape) + 1
                iv = np.all(iv, axis=0) if np.ndim(iv) == k else iv
                ia = np.all(ia, axis=0) if np.ndim(ia) == k else ia
            if not _all_true(ia):
                iv = np.logical_or(iv, np.logical_not(ia))  # stand-in values are not causes
                if not c.own_domain:
                    applies = _and(applies, ia)
                    if not reason:
                        reason, why_at = iq.reason, iq.reason_at
            if not _all_true(iv):
                valid = _and(valid, iv)
                bad.append(n)
        if not _all_true(applies):  # validity means nothing where the model does not apply
            valid = _or(valid, np.logical_not(applies))
        messages = q.messages + tuple(f"input {n} is out of range" for n in bad)
        return q.evolve(valid=valid, applies=applies, reason=reason, reason_at=why_at,
                        messages=messages, inputs=inputs, name=c.name, unit=c.unit,
                        symbol=c.symbol, description=c.description)

    def out_of_range_causes(self, name: str) -> list[str]:
        """The quantities up the dependency graph of ``name`` (itself included) that are out
        of range by their own method: where the flag of ``name`` comes from."""
        return list(dict.fromkeys(
            w.split(":", 1)[0] for w in self.why(name) if ": out of range: " in w))

    def why(self, name: str) -> list[str]:
        """Why ``name`` is out of range or does not apply: the messages of every quantity up
        its dependency graph that is the cause (out of range by its own method, or where a
        model stops applying), nearest first.  Empty for a number that is sound.

        >>> from fbunit import Fluid, FluidisedBedUnit, Solids
        >>> bed = FluidisedBedUnit(Fluid("air", T=300.0, P=1e5), Solids(d_p=300e-6,
        ...                        rho_p=2600.0), D_t=0.5, H_mf=0.5, u_ratio=0.5)
        >>> bed.size().why("delta")
        []
        >>> bed.size().why("d_b")[0].startswith("d_b: does not apply: fixed bed")
        True
        """
        self._read(name)
        out: list[str] = []
        seen: set[str] = set()
        todo = [name]
        while todo:
            n = todo.pop(0)
            if n in seen:
                continue
            seen.add(n)
            q = self._q[n]
            inputs = [i for i in q.inputs if i in self._q]
            if q.value is None or not _all_true(q.applies):
                # the cause is here unless an input already does not apply
                if not any(not _all_true(self._q[i].applies) or self._q[i].value is None
                           for i in inputs):
                    out.append(f"{n}: does not apply: {q.reason}")
            own = [m for m in q.messages if not m.startswith("input ")]
            if own and not _all_true(q.valid):
                out.append(f"{n}: out of range: " + "; ".join(own))
            todo.extend(i for i in inputs
                        if not _all_true(self._q[i].valid) or not _all_true(self._q[i].applies)
                        or self._q[i].value is None)
        return out

    def evaluate(self, quantity: str, _default: str | None = None, *, _where: Any = None,
                 **kwargs: Any) -> Quantity:
        """Evaluate a registry correlation with the method chosen for this design.

        Keyword arguments the chosen method does not take are passed over (a name no
        method of the quantity takes raises :class:`InputError`); callables among them
        are called only when the method needs that argument, so an unneeded input (say
        ``eps_mf`` for Wen-Yu) is never computed.  ``_default`` replaces the registry's
        default method when the user chose none (the initial bubble size, say, whose
        default depends on the distributor).  ``_where`` (a bool array over the states)
        limits the range check to the points where the result will apply: the others carry
        stand-in inputs.  Out-of-range messages go to :attr:`warnings`, not to
        :mod:`warnings`.
        """
        REGISTRY.check_names(quantity, kwargs)
        entry = REGISTRY.get(quantity, self.methods.get(quantity, _default))
        args = {
            k: (val() if callable(val) else val) for k, val in kwargs.items() if k in entry.params
        }
        q = REGISTRY.evaluate(quantity, entry.method, warn=False, **args)
        if _where is not None and q.messages and not _all_true(_where):
            q = _recheck(entry, q, args, _where)
        if q.messages:
            msg = f"{quantity} by {entry.method}: " + "; ".join(q.messages)
            if msg not in self.warnings:
                self.warnings.append(msg)
        return q

    def aux(self, key: str, fn: Callable[[], Any]) -> Any:
        """The result of a helper several recipes call (where bubbles form, the transport
        velocity), computed once per design: ``fn()`` runs on the first call from inside a
        recipe; a later call returns the kept result and records the quantities ``fn``
        read as inputs of the calling recipe, as a new run would, so validity propagates
        the same.  Outside a recipe (where reads see masked values) ``fn`` just runs.
        Arrays kept are made read-only."""
        if not self._stack:
            return fn()
        caller = self._deps[self._stack[-1]]
        hit = self._aux.get(key)
        if hit is not None:
            caller.update(dict.fromkeys(hit[1]))
            return hit[0]
        frame = f"<{key}>"  # never a quantity's name
        self._stack.append(frame)
        self._deps[frame] = {}
        try:
            value = fn()
        finally:
            self._stack.pop()
            read = self._deps.pop(frame)
            caller.update(read)
        if isinstance(value, np.ndarray):
            value.flags.writeable = False
        elif isinstance(value, tuple):
            for x in value:
                if isinstance(x, np.ndarray):
                    x.flags.writeable = False
        self._aux[key] = (value, tuple(read))
        return value

    def lazy(self, name: str) -> Callable[[], Any]:
        """A thunk giving the value of ``name`` when (and only when) it is called."""
        return lambda: self.value(name)

    def describe(self) -> str:
        return "liquid bed" if self.unit.is_liquid else "gas bed"

    def compute_all(self) -> Design:
        """Compute every applicable quantity (what :meth:`to_frame` shows)."""
        for n in self.applicable():
            self._read(n)
        return self

    # --- reports ----------------------------------------------------------------------
    def to_frame(self) -> pd.DataFrame:
        """The design as a pandas DataFrame.

        A single state gives one row per quantity (symbol, value, unit, method,
        reference, valid).  An array state (a T-by-P grid, say) gives one row per
        point and one column per scalar quantity, with units in ``df.attrs["units"]``.
        Per-size-class quantities are in :meth:`classes_frame`.
        """
        import pandas as pd

        self.compute_all()
        qs = [_masked(self._q[n]) for n in self.applicable() if not CALCS[n].per_class]
        if self.unit.shape == ():
            rows = [
                {
                    "quantity": q.name,
                    "symbol": q.symbol,
                    "value": q.value,
                    "unit": q.unit,
                    "method": q.method,
                    "valid": _all_true(q.valid),
                    "reference": q.reference,
                    "note": self._note(q),
                }
                for q in qs
            ]
            return pd.DataFrame(rows).set_index("quantity")
        shape = self.unit.shape
        given = [q for q in qs if q.value is not None]
        cols = {q.name: np.broadcast_to(np.asarray(q.value), shape).ravel() for q in given}
        df = pd.DataFrame(cols)
        na = _not_applicable_column(qs, shape)
        if na is not None:
            df["does_not_apply"] = na
        df.attrs["units"] = {q.name: q.unit for q in given}
        df.attrs["methods"] = {q.name: q.method for q in given}
        df.attrs["not_applicable"] = {q.name: q.reason for q in qs if q.reason}
        return df

    def _note(self, q: Quantity) -> str:
        """The ``note`` column of :meth:`to_frame`: why a number is missing or flagged."""
        if q.value is None:
            return f"does not apply: {q.reason}"
        if not _all_true(q.applies):
            return f"does not apply at some points: {q.reason}"
        if not _all_true(q.valid):
            own = [m for m in q.messages if not m.startswith("input ")]
            roots = self.out_of_range_causes(q.name)
            via = [n for n in roots if n != q.name]
            return "; ".join(own + ([f"via {', '.join(via)}"] if via else []))
        if not q.range_known:
            return "range unknown (the source states no validity range)"
        return ""

    def classes_frame(self) -> pd.DataFrame:
        """Per-size-class results (single state only) as a pandas DataFrame."""
        import pandas as pd

        if self.unit.shape != ():
            raise FbunitError("classes_frame() needs a single state, not an array design")
        cols: dict[str, Any] = {
            "d_p [m]": self.solids.d_classes,
            "mass fraction [-]": self.solids.mass_fractions,
        }
        for n in self.applicable():
            if CALCS[n].per_class:
                q = self[n]
                cols[f"{n} [{q.unit}]"] = np.asarray(q.value)
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        """The bed, its fluid and solids and the key numbers with their methods (computing
        only those: :data:`fbunit.report.summary.KEY_NUMBERS`)."""
        from ..report.summary import design_text  # the report layer sits above the design

        return design_text(self)

    def _repr_html_(self) -> str:
        """The notebook display: the summary of :meth:`__repr__` as an HTML table."""
        from ..report.summary import design_html

        return design_html(self)


def _recheck(entry: Any, q: Quantity, args: dict[str, Any], where: Any) -> Quantity:
    """The range check of ``q`` over the points ``where`` only."""
    shape = np.shape(q.value)
    w = np.broadcast_to(np.asarray(where, dtype=bool), shape)
    sub = {k: (np.broadcast_to(val, shape)[w] if isinstance(val, np.ndarray) else val)
           for k, val in args.items()}
    ok, messages = entry.check(np.asarray(q.value)[w], sub)
    valid = np.ones(shape, dtype=bool)
    valid[w] = ok
    return q.evolve(valid=valid, messages=tuple(messages))


def _not_applicable_column(qs: list[Quantity], shape: tuple[int, ...]) -> Any:
    """Per point of an array design: the quantities that do not apply there and why (None
    where every quantity applies), or None when all apply everywhere."""
    missing = [q for q in qs if q.value is None or not _all_true(q.applies)]
    if not missing:
        return None
    n = int(np.prod(shape))
    out = np.full(n, None, dtype=object)
    per_point: list[list[str]] = [[] for _ in range(n)]
    reasons: list[dict[str, list[str]]] = [{} for _ in range(n)]
    for q in missing:
        a = np.zeros(n, dtype=bool) if q.value is None else \
            np.broadcast_to(np.asarray(q.applies, dtype=bool), shape).ravel()
        for j in np.flatnonzero(~a).tolist():
            per_point[j].append(q.name)
            reasons[j].setdefault(reason_at(q, j), []).append(q.name)
    for i in range(n):
        if per_point[i]:
            out[i] = "; ".join(f"{', '.join(names)}: {r}" for r, names in reasons[i].items())
    return out


def _to_quantity(c: Calc, res: Any) -> Quantity:
    """A recipe's result as a record (named after ``c`` by :meth:`Design._propagate`)."""
    if isinstance(res, Quantity):
        return res
    if isinstance(res, tuple):  # the older recipe form (value, method, reference[, valid])
        value, method, reference = res[:3]
        valid = res[3] if len(res) > 3 else True
        return derived(value, method, reference, valid)
    return derived(res, "definition")
