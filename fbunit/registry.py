"""The one registry of correlations, and the provenance record of every result.

Every correlation in :mod:`fbunit.correlations` is a pure SI function registered
here under ``(quantity, method)``, together with its symbol, unit, reference and
validity range.  The registry drives three things, so they cannot drift apart:

* dispatch by ``method=`` (``REGISTRY.evaluate("u_mf", "wen_yu", ...)``);
* the documentation table (:meth:`Registry.table`);
* the provenance (method, reference, in-range flag) of every result.

Validity ranges are declared as ``{name: (lo, hi)}``.  A name is either a
parameter of the function or a derived group returned by the entry's ``groups``
callable, which receives the function's keyword arguments plus ``result``.
Leaving a range emits :class:`~fbunit.errors.OutOfRangeWarning` and sets
``valid=False`` in the :class:`Quantity` result; it never changes the value.
A NaN in a checked name counts as out of range, for floats and arrays alike.
A method whose source states no range is registered with none and is marked
``range_known=False`` ("range unknown"): its results are not flagged out of range, but they
are not vouched for either, and the Level-0+ band of the ladder leaves them out.

Keyword arguments are checked against the quantity, not the method: a name that
no method of the quantity takes (a misspelling, ``phi=`` for ``phi_s=``) raises
:class:`~fbunit.errors.InputError`, while a name another method of the same
quantity takes is passed over, so a dispatcher can hand every method the same
arguments.

:class:`Quantity` is the one provenance record: a value with its unit, the method
key, the reference, the validity flag and the ``kind`` of number it is
(``"correlation"`` from this registry, ``"definition"``, ``"given"``, ``"balance"``
or ``"property"``).  The registry returns it from :meth:`Registry.evaluate`
(``Evaluated`` is its old name, kept as an alias) and the bed design reports every
quantity with it.

The registry is filled by decorators when the correlation modules are imported
and is read-only afterwards: it is a constant table, not mutable state.
"""

from __future__ import annotations

import difflib
import inspect
import sys
import warnings
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, fields
from typing import TYPE_CHECKING, Any, Literal, get_args

import numpy as np

from ._validate import _PACKAGE_DIRS, _inside, check_kwargs, checked
from .errors import InputError, OutOfRangeWarning

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

__all__ = [
    "KINDS",
    "Correlation",
    "Evaluated",
    "Kind",
    "Quantity",
    "Registry",
    "REGISTRY",
    "correlation",
]

#: What a number is: from a registered correlation, a definition (a formula that is not a
#: fitted correlation), given by the user, a balance (mass, volume, force), or a fluid property.
Kind = Literal["correlation", "definition", "given", "balance", "property"]
KINDS: tuple[str, ...] = get_args(Kind)
_KIND_SET = frozenset(KINDS)



def _external_stacklevel() -> int:
    """``stacklevel`` for a warning raised inside fbunit: the first frame outside the package.

    Counted from the caller of this function (level 1), so that a warning issued by
    :meth:`Registry.evaluate` points at the user's line whether it was reached through a
    dispatcher, the bed design or a direct call.
    """
    frame = sys._getframe(1)
    level = 1
    while frame is not None and frame.f_code.co_filename.startswith(_PACKAGE_DIRS):
        frame = frame.f_back  # type: ignore[assignment]
        level += 1
    return level


@dataclass(frozen=True)
class Correlation:
    """One registered correlation: the function and everything needed to cite it."""

    quantity: str
    method: str
    func: Callable[..., Any]
    symbol: str
    unit: str
    reference: str
    validity: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    groups: Callable[..., Mapping[str, Any]] | None = None
    note: str = ""
    range_known: bool = True
    params: frozenset[str] = frozenset()
    required: frozenset[str] = frozenset()
    registry: Registry | None = field(default=None, repr=False, compare=False)
    #: ``func`` without its input checks (``func.__wrapped__``): what :meth:`call` runs,
    #: the arguments having been checked by the caller
    unchecked: Callable[..., Any] | None = field(default=None, repr=False, compare=False)

    def call(self, **kwargs: Any) -> Any:
        """Call the function with the keyword arguments it accepts.

        Arguments another method of the same quantity takes are passed over; a name no
        method of the quantity takes raises :class:`InputError`, as does a required
        argument that is missing or None.
        """
        if self.registry is not None:
            self.registry.check_names(self.quantity, kwargs)
        missing = self.required.difference(k for k, v in kwargs.items() if v is not None)
        if missing:
            raise InputError(
                f"method {self.method!r} for {self.quantity} needs "
                f"{', '.join(sorted(missing))}; it was not given"
            )
        f = self.unchecked or self.func
        return f(**{k: v for k, v in kwargs.items() if k in self.params and v is not None})

    def check(self, result: Any, kwargs: Mapping[str, Any]) -> tuple[Any, list[str]]:
        """Return ``(valid, messages)`` for a result: ``valid`` is a bool or bool array.

        A NaN counts as outside the range, for a float as for an array.
        """
        if not self.validity:
            return True, []
        values: dict[str, Any] = {k: kwargs[k] for k in self.validity if k in kwargs}
        if self.groups is not None:
            args = {k: v for k, v in kwargs.items() if v is not None}
            values.update(self.groups(result=result, **args))
        valid: Any = True
        messages = []
        for name, (lo, hi) in self.validity.items():
            if name not in values or values[name] is None:
                continue
            v = values[name]
            if isinstance(v, (float, int)):
                if not lo <= v <= hi:  # False for NaN
                    messages.append(f"{name}={v:.4g} outside [{lo:g}, {hi:g}]")
                    valid = False
            else:
                a = np.asarray(v, dtype=float)
                if a.size and lo <= a.min() and a.max() <= hi:  # False for a NaN
                    continue  # in range everywhere: valid stays as it is (a bool)
                ok_a = (a >= lo) & (a <= hi)
                if not np.all(ok_a):
                    bad = a[~ok_a]
                    messages.append(
                        f"{name} outside [{lo:g}, {hi:g}] at {bad.size} of {a.size} points "
                        f"(from {np.min(bad):.4g} to {np.max(bad):.4g})"
                    )
                valid = np.logical_and(valid, ok_a)
        return valid, messages


@dataclass(frozen=True, slots=True)
class Quantity:
    """A value with its unit and provenance: the one record every result is reported in.

    Built from a registered correlation (``Quantity(value, valid, correlation, messages)``),
    the unit, method, reference, symbol and name are read from the correlation and ``kind``
    is ``"correlation"``.  Otherwise give them: see :func:`fbunit.bed.design.given` and
    :func:`fbunit.bed.design.derived` for the recipes' short forms.

    Attributes
    ----------
    value : float, array or str
        The number (or a verdict such as a Geldart group) [unit]
    valid : bool or array of bool
        False where an input lay outside the method's validity range [-]
    correlation : Correlation or None
        The registry entry that computed it, if any
    messages : tuple of str
        What was out of range, and by how much
    unit, method, reference, kind, name, symbol, description : str
        Provenance: ``method`` is a registry key for a correlation, else a short label
        (``"given"``, ``"u_ratio * U_mf"``); ``kind`` is one of :data:`KINDS`
    reason : str
        Why the quantity does not apply (where ``applies`` is False), e.g. "fixed bed
        (u0 < U_mf): no bubbles"; empty where it applies everywhere
    applies : bool or array of bool
        False where the quantity does not apply to the bed (its value there is None for a
        single state, NaN in an array)
    inputs : tuple of str
        The design quantities it was computed from (the edges of the design's dependency
        graph: ``valid`` is False where any of them is)
    range_known : bool
        False for a method whose source states no validity range ("range unknown")
    reason_at : array of str or None
        Per point of an array design, why the quantity does not apply there ("" where it
        applies), when that differs from point to point; ``reason`` then names them all
    """

    value: Any
    valid: Any = True
    correlation: Correlation | None = field(default=None, repr=False, compare=False)
    messages: tuple[str, ...] = ()
    unit: str = ""
    method: str = ""
    reference: str = ""
    kind: str = ""
    name: str = ""
    symbol: str = ""
    description: str = ""
    reason: str = ""
    applies: Any = True
    inputs: tuple[str, ...] = ()
    range_known: bool = True
    reason_at: Any = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.method and self.kind in _KIND_SET:  # fully given (the registry's fast path)
            return
        c = self.correlation
        if c is not None:
            for attr, val in (("unit", c.unit), ("method", c.method), ("reference", c.reference),
                              ("name", c.quantity), ("symbol", c.symbol)):
                if not getattr(self, attr):
                    object.__setattr__(self, attr, val)
        if not self.kind:
            object.__setattr__(self, "kind", "correlation" if c is not None else "definition")
        elif self.kind not in KINDS:
            raise ValueError(f"kind must be one of {list(KINDS)}; got {self.kind!r}")

    def evolve(self, **changes: Any) -> Quantity:
        """A copy with ``changes``: :func:`dataclasses.replace` without re-running
        ``__post_init__`` (this record was completed and checked when it was made; a new
        ``kind`` is checked).  Some twenty times cheaper, which counts in a design's ~70
        records: the copy is a function written out field by field (as dataclasses writes
        ``__init__``)."""
        return _evolve(self, **changes)

    def __float__(self) -> float:
        return float(self.value)

    @property
    def status(self) -> str:
        """One word on the number: ``"ok"``, ``"out of range"``, ``"range unknown"`` or
        ``"does not apply"`` (anywhere, for an array)."""
        if self.value is None or not bool(np.all(self.applies)):
            return "does not apply"
        if not bool(np.all(self.valid)):
            return "out of range"
        return "ok" if self.range_known else "range unknown"

    def __repr__(self) -> str:
        label = self.symbol or self.name or "value"
        if self.value is None:
            return f"<{label}: does not apply ({self.reason})>"
        val = self.value
        if isinstance(val, float):
            val = f"{val:.6g}"
        flag = "" if bool(np.all(self.valid)) else ", OUT OF RANGE"
        if not self.range_known:
            flag += ", range unknown"
        return f"<{label} = {val} {self.unit} ({self.method or self.kind}{flag})>"


#: The fields of :class:`Quantity`, in order (for :meth:`Quantity.evolve`).
_QUANTITY_FIELDS: tuple[str, ...] = tuple(f.name for f in fields(Quantity))


def _make_evolve() -> Callable[..., Quantity]:
    """:meth:`Quantity.evolve`'s body: keyword parameters named as the fields, each copied
    from ``self`` unless given (an unknown keyword is a TypeError, as for replace)."""
    unset = object()
    params = ", ".join(f"{f}=_UNSET" for f in _QUANTITY_FIELDS)
    body = "".join(f"    _set(new, {f!r}, self.{f} if {f} is _UNSET else {f})\n"
                   for f in _QUANTITY_FIELDS)
    src = (f"def evolve(self, *, {params}):\n    new = _new(Quantity)\n{body}"
           "    if kind is not _UNSET and kind not in KINDS:\n"
           "        raise ValueError(f'kind must be one of {list(KINDS)}; got {kind!r}')\n"
           "    return new\n")
    ns: dict[str, Any] = {"_UNSET": unset, "_set": object.__setattr__, "_new": object.__new__,
                          "Quantity": Quantity, "KINDS": KINDS}
    exec(src, ns)  # noqa: S102  (generated from the field names above, nothing else)
    return ns["evolve"]


_evolve = _make_evolve()


#: The old name of :class:`Quantity` when it came from the registry.
Evaluated = Quantity


class Registry:
    """Correlations by quantity and method; see the module docstring."""

    def __init__(self) -> None:
        self._entries: dict[str, dict[str, Correlation]] = {}
        self._defaults: dict[str, str] = {}
        self._accepted: dict[str, frozenset[str]] = {}
        self._open: set[str] = set()  # quantities with a method taking **kwargs

    def register(
        self,
        quantity: str,
        method: str,
        *,
        symbol: str,
        unit: str,
        reference: str,
        validity: Mapping[str, tuple[float, float]] | None = None,
        groups: Callable[..., Mapping[str, Any]] | None = None,
        default: bool = False,
        note: str = "",
        range_known: bool | None = None,
    ) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
        """Decorator registering ``func`` as ``method`` for ``quantity``.

        ``range_known`` defaults to whether a ``validity`` range is declared; pass True for a
        method that has no fitted range because it is a balance or a definition (say so in
        ``note``), never to hide a range nobody looked up.

        The decorator returns the function wrapped by :func:`fbunit._validate.checked` (the
        entry's ``func``): every registered method checks its inputs against
        :data:`fbunit._validate.DOMAINS` wherever it is defined.  The entry keeps the
        unwrapped function too (``unchecked``), which :meth:`evaluate` calls after checking
        (or, inside fbunit, trusting) the arguments, so nothing is checked twice.
        """
        if not method.replace("_", "").isalnum() or method.lower() != method:
            raise ValueError(f"method keys are snake_case; got {method!r}")

        def deco(func: Callable[..., Any]) -> Callable[..., Any]:
            func = getattr(func, "__wrapped__", func) if getattr(
                func, "__fbunit_checked__", False) else func
            public = checked(func)
            sig = inspect.signature(func)
            params = frozenset(
                n for n, p in sig.parameters.items()
                if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
            )
            required = frozenset(
                n
                for n, p in sig.parameters.items()
                if p.default is inspect.Parameter.empty
                and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
            )
            entry = Correlation(
                quantity=quantity,
                method=method,
                func=public,
                symbol=symbol,
                unit=unit,
                reference=reference,
                validity=dict(validity or {}),
                groups=groups,
                note=note,
                range_known=bool(validity) if range_known is None else bool(range_known),
                params=params,
                required=required,
                registry=self,
                unchecked=func,
            )
            table = self._entries.setdefault(quantity, {})
            if method in table:
                raise ValueError(f"{quantity}/{method} registered twice")
            table[method] = entry
            self._accepted[quantity] = self._accepted.get(quantity, frozenset()) | params
            if any(p.kind is p.VAR_KEYWORD for p in sig.parameters.values()):
                self._open.add(quantity)
            if default:
                if quantity in self._defaults:
                    raise ValueError(f"{quantity} has two defaults")
                self._defaults[quantity] = method
            func.correlation = entry  # type: ignore[attr-defined, union-attr]
            public.correlation = entry  # type: ignore[attr-defined, union-attr]
            return public

        return deco

    def quantities(self) -> list[str]:
        """Names of the registered quantities."""
        return sorted(self._entries)

    def methods(self, quantity: str) -> list[str]:
        """Method keys available for ``quantity``."""
        return list(self._quantity(quantity))

    def default(self, quantity: str) -> str:
        """The default method key for ``quantity``."""
        if quantity in self._defaults:
            return self._defaults[quantity]
        return next(iter(self._quantity(quantity)))

    def accepted(self, quantity: str) -> frozenset[str]:
        """Every keyword argument some method of ``quantity`` takes."""
        self._quantity(quantity)
        return self._accepted[quantity]

    def check_names(self, quantity: str, names: Iterable[str]) -> None:
        """Raise :class:`InputError` for a name that no method of ``quantity`` takes."""
        if quantity in self._open:
            return
        ok = self.accepted(quantity)
        if ok.issuperset(names):
            return
        bad = [n for n in names if n not in ok]
        if bad:
            hints = {n: difflib.get_close_matches(n, ok, n=1) for n in bad}
            hint = "".join(f" ({n!r}: did you mean {m[0]!r}?)" for n, m in hints.items() if m)
            raise InputError(
                f"{quantity} takes no argument {', '.join(map(repr, bad))}{hint}; "
                f"its methods accept {', '.join(sorted(ok))}"
            )

    def _quantity(self, quantity: str) -> dict[str, Correlation]:
        try:
            return self._entries[quantity]
        except KeyError:
            raise InputError(
                f"unknown quantity {quantity!r}; known: {', '.join(self.quantities())}"
            ) from None

    def get(self, quantity: str, method: str | None = None) -> Correlation:
        """The entry for ``quantity`` and ``method`` (the default when ``method`` is None)."""
        table = self._quantity(quantity)
        if method is None:
            method = self.default(quantity)
        try:
            return table[method]
        except KeyError:
            raise InputError(
                f"method must be one of {sorted(table)} for {quantity}; got {method!r}"
            ) from None

    def evaluate(
        self, quantity: str, method: str | None = None, /, *, warn: bool = True, **kwargs: Any
    ) -> Quantity:
        """Call a correlation, check its validity range, and return value with provenance.

        Out-of-range inputs emit :class:`OutOfRangeWarning` (when ``warn``), pointing at
        the first caller outside fbunit, and give ``valid=False``; the value itself is
        returned unchanged.  A keyword no method of ``quantity`` takes raises
        :class:`InputError`.  Called from outside fbunit, the arguments are checked against
        :data:`fbunit._validate.DOMAINS` as a direct call of the method would be; inside
        fbunit the caller has checked them (a dispatcher is
        :func:`~fbunit._validate.checked`, the bed design checks its spec), so they are not
        checked twice.
        """
        entry = self.get(quantity, method)
        if not _inside(1):
            kwargs = check_kwargs(entry.func, kwargs)
        value = entry.call(**kwargs)
        valid, messages = entry.check(value, kwargs)
        if messages and warn:
            warnings.warn(
                f"{quantity} by {entry.method}: " + "; ".join(messages),
                OutOfRangeWarning,
                stacklevel=_external_stacklevel(),
            )
        return Quantity(value, valid, entry, tuple(messages), entry.unit, entry.method,
                        entry.reference, "correlation", entry.quantity, entry.symbol,
                        range_known=entry.range_known)

    def table(self) -> pd.DataFrame:
        """All correlations as a DataFrame: quantity, method, symbol, unit, validity, reference."""
        import pandas as pd

        rows = [
            {
                "quantity": e.quantity,
                "method": e.method,
                "symbol": e.symbol,
                "unit": e.unit,
                "validity": "; ".join(
                    f"{lo:g} <= {k} <= {hi:g}" for k, (lo, hi) in e.validity.items()
                ) or ("none (a balance or definition)" if e.range_known else "range unknown"),
                "default": self.default(q) == m,
                "reference": e.reference,
            }
            for q, t in self._entries.items()
            for m, e in t.items()
        ]
        return pd.DataFrame(rows)


#: The registry every correlation module registers into.
REGISTRY = Registry()

#: Decorator form: ``@correlation("u_mf", "wen_yu", symbol=..., unit=..., reference=...)``.
correlation = REGISTRY.register
