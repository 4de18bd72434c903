"""Input checks shared by every correlation and unit.

Each check returns its input unchanged (a float stays a float, an array stays an
array) or raises :class:`fbunit.errors.InputError` with a message naming the
parameter, the allowed range and the offending value.  Python floats take a fast
path: no numpy call, so scalar sizing stays in the microsecond range.
"""

from __future__ import annotations

import functools
import inspect
import math
import os
import sys
from collections.abc import Callable, Mapping
from typing import Any, TypeVar, overload

import numpy as np

from ._domains import DOMAINS, POINTS, RELATIONS, TYPES, Domain
from .errors import FbunitError, InputError

#: The package's directory as its modules' code names it (abspath, and as imported): a call
#: from code there has had its inputs checked where they entered (the bed's spec, a public
#: function's own wrapper), so :func:`checked` checks only calls from outside.
_PACKAGE_DIRS = (os.path.dirname(os.path.abspath(__file__)) + os.sep,
                 os.path.dirname(__file__) + os.sep)


def _inside(depth: int) -> bool:
    """Whether the caller ``depth`` frames above this function's caller is fbunit's code."""
    return sys._getframe(depth + 1).f_code.co_filename.startswith(_PACKAGE_DIRS)

# the tables live in fbunit._domains; they are named here so that one import gives the rule
_TABLES = (DOMAINS, POINTS, RELATIONS, TYPES)

_SCALAR = (float, int)


def _fmt(x: Any) -> str:
    if isinstance(x, _SCALAR):
        return f"{x!r}"
    a = np.asarray(x, dtype=float)
    if a.size == 1:
        return f"{float(a.reshape(-1)[0])!r}"
    return f"array with min {np.nanmin(a):.6g}, max {np.nanmax(a):.6g}"


def as_array_or_float(x: Any) -> Any:
    """Return a Python float for scalars, a float ndarray for anything array-like."""
    if isinstance(x, float):
        return x
    if isinstance(x, int) and not isinstance(x, bool):
        return float(x)
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return float(a)
    return a


def finite(name: str, x: Any, unit: str = "") -> Any:
    """Check that ``x`` has no NaN or inf."""
    x = as_array_or_float(x)
    if isinstance(x, float):
        if not math.isfinite(x):
            raise InputError(f"{name} must be a finite number{_u(unit)}; got {x!r}")
        return x
    if not np.isfinite(x).all():  # the method: np.all() adds ~5 us of dispatch per call
        raise InputError(f"{name} must be finite everywhere{_u(unit)}; got NaN or inf")
    return x


def _u(unit: str) -> str:
    return f" [{unit}]" if unit else ""


def positive(name: str, x: Any, unit: str = "", *, allow_zero: bool = False) -> Any:
    """Check ``x > 0`` (or ``x >= 0`` with ``allow_zero``) and finite."""
    x = finite(name, x, unit)
    if isinstance(x, float):
        bad = x < 0.0 if allow_zero else x <= 0.0
    else:
        bad = bool((x < 0.0).any()) if allow_zero else bool((x <= 0.0).any())
    if bad:
        rel = ">= 0" if allow_zero else "> 0"
        raise InputError(f"{name} must be {rel}{_u(unit)}; got {_fmt(x)}")
    return x


def in_range(
    name: str,
    x: Any,
    lo: float,
    hi: float,
    unit: str = "",
    *,
    lo_inclusive: bool = True,
    hi_inclusive: bool = True,
) -> Any:
    """Check ``lo <= x <= hi`` (bounds inclusive or open as asked) and finite."""
    x = finite(name, x, unit)
    if isinstance(x, float):
        bad = (x < lo if lo_inclusive else x <= lo) or (x > hi if hi_inclusive else x >= hi)
    else:
        bad_lo = (x < lo) if lo_inclusive else (x <= lo)
        bad_hi = (x > hi) if hi_inclusive else (x >= hi)
        bad = bool((bad_lo | bad_hi).any())
    if bad:
        lb = "[" if lo_inclusive else "("
        hb = "]" if hi_inclusive else ")"
        raise InputError(f"{name} must lie in {lb}{lo:g}, {hi:g}{hb}{_u(unit)}; got {_fmt(x)}")
    return x


def fraction(name: str, x: Any, *, open_lo: bool = True, open_hi: bool = True) -> Any:
    """Check a voidage or fraction: ``0 < x < 1`` by default."""
    return in_range(name, x, 0.0, 1.0, "-", lo_inclusive=not open_lo, hi_inclusive=not open_hi)


def denser(name_p: str, rho_p: Any, name_f: str, rho_f: Any) -> None:
    """Check that the particle is denser than the fluid (``rho_p > rho_f``)."""
    if isinstance(rho_p, float) and isinstance(rho_f, float):
        bad = rho_p <= rho_f
    else:
        bad = bool((np.asarray(rho_p) <= np.asarray(rho_f)).any())
    if bad:
        raise InputError(
            f"{name_p} must be greater than {name_f} (particles denser than the fluid) [kg/m^3]; "
            f"got {name_p}={_fmt(rho_p)}, {name_f}={_fmt(rho_f)}"
        )


def choice(name: str, x: str, allowed: Any) -> str:
    """Check that ``x`` is one of ``allowed``."""
    if x not in allowed:
        raise InputError(f"{name} must be one of {sorted(allowed)}; got {x!r}")
    return x


def out(x: Any) -> Any:
    """Return a Python float for a 0-d result (e.g. from ``np.where`` on floats), else ``x``."""
    if isinstance(x, np.ndarray) and x.ndim == 0:
        return float(x)
    if isinstance(x, np.floating):
        return float(x)
    return x


def particle_and_fluid(d_p: Any, rho_p: Any, rho_g: Any, mu_g: Any) -> tuple[Any, Any, Any, Any]:
    """Check the four inputs every particle-fluid correlation takes and return them.

    ``d_p`` [m], ``rho_p`` [kg/m^3], ``rho_g`` [kg/m^3] and ``mu_g`` [Pa*s] must be positive
    and finite, and the particle denser than the fluid.
    """
    d_p = positive("d_p", d_p, "m")
    rho_p = positive("rho_p", rho_p, "kg/m^3")
    rho_g = positive("rho_g", rho_g, "kg/m^3")
    mu_g = positive("mu_g", mu_g, "Pa*s")
    denser("rho_p", rho_p, "rho_g", rho_g)
    return d_p, rho_p, rho_g, mu_g


# --- the ``checked`` decorator: DOMAINS, RELATIONS and TYPES applied from a signature -------


def _type_name(x: Any) -> str:
    return type(x).__name__


def _reject(name: str, dom: Domain, what: str) -> InputError:
    return InputError(f"{name} must be a number in {dom.describe()}; got {what}")


def check_value(
    name: str, x: Any, dom: Domain | None = None, *, none_ok: bool = False, scalar: bool = False
) -> Any:
    """Check one argument against its domain (``DOMAINS[name]`` by default); return it.

    Accepts int, float, numpy scalars and numeric numpy arrays (0-d included) and lists of
    numbers (returned as a float array); an int or a 0-d array is returned as a float (a
    whole-number domain keeps it an int).  ``scalar`` refuses arrays of one dimension or
    more (a parameter typed ``float``).  Refuses, with :class:`InputError` naming the parameter, the
    value and the domain: NaN, inf, values outside the domain, strings (a number with a unit
    is a string), None (unless ``none_ok``), bool, complex, empty and object arrays.

    >>> check_value("d_p", 3e-4)
    0.0003
    >>> check_value("T", "300 K")
    Traceback (most recent call last):
    ...
    fbunit.errors.InputError: T must be a number in SI units [K]; got the string '300 K'
    >>> check_value("eps_mf", 1.2)
    Traceback (most recent call last):
    ...
    fbunit.errors.InputError: eps_mf must be a number in (0, 1) [-]; got 1.2
    """
    if dom is None:
        dom = DOMAINS[name]
    scalar = scalar or dom.scalar
    t = type(x)
    if (t is float or t is int) and not dom.integer:
        if t is int:
            try:
                x = float(x)
            except OverflowError:
                raise _reject(name, dom, f"{x!r:.40}") from None
        if dom.contains(x):
            return x
        raise _reject(name, dom, repr(x))
    if x is None:
        if none_ok:
            return x
        raise _reject(name, dom, "None")
    if isinstance(x, (str, bytes)):
        raise InputError(f"{name} must be a number in SI units [{dom.unit}]; got the string {x!r}")
    if isinstance(x, (bool, np.bool_)):
        raise _reject(name, dom, f"the bool {x!r}")
    if isinstance(x, (int, np.integer)):
        if dom.integer:
            if dom.contains(float(x)):
                return int(x)
            raise _reject(name, dom, repr(x))
        return check_value(name, float(x), dom)
    if isinstance(x, (float, np.floating)):
        fx = float(x)
        if dom.integer:
            if fx.is_integer() and dom.contains(fx):
                return int(fx)
            raise _reject(name, dom, repr(x))
        if dom.contains(fx):
            return x
        raise _reject(name, dom, repr(fx))
    if isinstance(x, (list, tuple)):
        if scalar or dom.integer:
            raise _reject(name, dom, f"a {_type_name(x)} (a scalar is due)")
        try:
            a = np.asarray(x)
        except (ValueError, TypeError):
            raise _reject(name, dom, f"a {_type_name(x)} that is not an array of numbers") from None
        if a.dtype.kind not in "iuf":
            raise _reject(name, dom, f"a {_type_name(x)} of {a.dtype} (not numbers)")
        return check_value(name, a.astype(float), dom)
    if isinstance(x, np.ndarray):
        kind = x.dtype.kind
        if kind not in "fiu":
            raise _reject(name, dom, f"an array of dtype {x.dtype} (not real numbers)")
        if x.size == 0:
            raise _reject(name, dom, "an empty array")
        if x.ndim == 0:
            return check_value(name, x.item(), dom)
        if scalar or dom.integer:
            raise _reject(name, dom, f"an array of shape {x.shape} (a scalar is due)")
        if dom.integer:
            if kind == "f" and not bool(np.all(np.mod(x, 1.0) == 0.0)):
                raise _reject(name, dom, "an array of non-whole numbers")
        elif kind != "f":
            x = x.astype(float)
        lo, hi = x.min(), x.max()
        if lo != lo or hi != hi:
            raise _reject(name, dom, "an array with NaN")
        if not (dom.contains(float(lo)) and dom.contains(float(hi))):
            raise _reject(name, dom, f"an array from {float(lo):.6g} to {float(hi):.6g}")
        return x
    if isinstance(x, (complex, np.complexfloating)):
        raise _reject(name, dom, f"the complex number {x!r}")
    raise _reject(name, dom, f"a {_type_name(x)}")


#: ValueError messages of the arithmetic (math, scipy's bracketing) that bad inputs provoke
_ARITHMETIC_VALUE_ERRORS = frozenset({
    "math domain error", "f(a) and f(b) must have different signs",
    "must be real number, not complex",
})

_SCALAR_ANNOTATIONS = frozenset({"float", "float | None", "int", "int | None", "Optional[float]"})


def _all_finite(x: Any) -> bool:
    t = type(x)
    if t is float:
        return x - x == 0.0
    if isinstance(x, np.ndarray):
        k = x.dtype.kind
        if k == "f":
            return x.size == 0 or bool(np.isfinite(x.min() + x.max()))
        return k != "c"
    if isinstance(x, (float, np.floating)):
        return math.isfinite(x)
    if isinstance(x, (complex, np.complexfloating)):
        return False
    if isinstance(x, tuple):
        return all(_all_finite(v) for v in x)
    if isinstance(x, dict):
        return all(_all_finite(v) for v in x.values())
    return True


class _Checker:
    """The checks of one function's signature: which positions and keywords to check."""

    __slots__ = ("pos", "npos", "kw", "fast", "fast_kw", "index", "relations", "name")

    def __init__(self, func: Callable[..., Any], overrides: Mapping[str, Any],
                 scalar_annotations: bool = True, ranges: bool = True) -> None:
        sig = inspect.signature(func)
        pos: list[tuple[str, Any, bool, bool] | None] = []
        kw: dict[str, tuple[str, Any, bool, bool]] = {}
        for pname, p in sig.parameters.items():
            if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
                break
            dom: Any = overrides[pname] if pname in overrides else DOMAINS.get(pname)
            if dom is None and pname not in overrides:
                dom = TYPES.get(pname)
            ann = p.annotation if isinstance(p.annotation, str) else getattr(
                p.annotation, "__name__", "")
            if not ranges and type(dom) is Domain and pname not in overrides:
                dom = (f"a number in SI units [{dom.unit}]", _is_number_like)
            spec = None if dom is None else (pname, dom, p.default is None,
                                            scalar_annotations and ann in _SCALAR_ANNOTATIONS)
            if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD):
                pos.append(spec)
            if spec is not None and p.kind is not p.POSITIONAL_ONLY:
                kw[pname] = spec
        self.pos = tuple(pos)
        self.npos = len(pos)
        self.kw = kw
        # the fast path: a float argument passes when flo < x < fhi (a strict interval that
        # equals the domain: closed bounds widened by one ulp; NaN and inf fail it)
        self.fast = tuple(_fast_interval(s) for s in pos)
        self.fast_kw = {k: _fast_interval(s) for k, s in kw.items()}
        self.index = {s[0]: i for i, s in enumerate(pos) if s is not None}
        names = set(kw) | {s[0] for s in pos if s is not None}
        if not ranges:  # the class's own checks order its inputs
            names = set()
        self.relations = tuple(r for r in RELATIONS if r[0] in names and r[1] in names)
        if {"N_or", "d_or"} <= names:
            self.relations += (("N_or", "d_or", "open area"),)
        self.name = getattr(func, "__name__", "")

    @staticmethod
    def _one(spec: tuple[str, Any, bool, bool], a: Any) -> Any:
        name, dom, none_ok, scalar = spec
        if type(dom) is Domain:
            return check_value(name, a, dom, none_ok=none_ok, scalar=scalar)
        if a is None and none_ok:
            return a
        what, test = dom
        if not test(a):
            raise InputError(f"{name} must be {what}; got {_show(a)}")
        return a

    def check_kwargs(self, kwargs: dict[str, Any], *, relate: bool = True) -> dict[str, Any]:
        """Check the keyword arguments (a registry call); return them, converted where needed."""
        out_kw = kwargs
        fast = self.fast_kw
        for k, a in kwargs.items():
            spec = self.kw.get(k)
            if spec is not None:
                if type(a) is float:
                    lo, hi = fast[k]
                    if lo < a < hi:
                        continue
                b = self._one(spec, a)
                if b is not a:
                    if out_kw is kwargs:
                        out_kw = dict(kwargs)
                    out_kw[k] = b
        if relate and self.relations:
            self._relate((), out_kw)
        return out_kw

    def __call__(self, args: tuple[Any, ...], kwargs: dict[str, Any]) -> tuple[Any, Any]:
        new: list[Any] | None = None
        pos, fast = self.pos, self.fast
        n = len(args)
        if n > self.npos:
            n = self.npos
        for i in range(n):
            spec = pos[i]
            if spec is None:
                continue
            a = args[i]
            if type(a) is float:
                lo, hi = fast[i]
                if lo < a < hi:
                    continue
            b = self._one(spec, a)
            if b is not a:
                if new is None:
                    new = list(args)
                new[i] = b
        if new is not None:
            args = tuple(new)
        if kwargs:
            kwargs = self.check_kwargs(kwargs, relate=False)
        if self.relations:
            self._relate(args, kwargs)
        return args, kwargs

    def _relate(self, args: tuple[Any, ...], kwargs: Mapping[str, Any]) -> None:
        index, n = self.index, len(args)
        for small, large, why in self.relations:
            i, j = index.get(small, n), index.get(large, n)
            s = args[i] if i < n else kwargs.get(small)
            lg = args[j] if j < n else kwargs.get(large)
            if s is None or lg is None or isinstance(s, str) or isinstance(lg, str):
                continue  # absent, or a method key where a number may be given
            if type(s) is float and type(lg) is float:
                if why == "open area":
                    if s * (0.25 * math.pi) * lg * lg < 1.0:
                        continue
                elif s < lg:
                    continue
            self._relate_slow(small, s, large, lg, why)

    def _relate_slow(self, small: str, s: Any, large: str, lg: Any, why: str) -> None:
        vals = {small: s, large: lg}
        n_or, d_or = vals.get("N_or"), vals.get("d_or")
        if n_or is not None and d_or is not None:
            open_area = np.asarray(n_or) * (0.25 * math.pi) * np.asarray(d_or) ** 2
            if bool(np.any(open_area >= 1.0)):
                raise InputError(
                    f"N_or and d_or give orifices with more area than the plate: N_or pi d_or^2/4"
                    f" must be < 1; got N_or={_fmt(n_or)} 1/m^2, d_or={_fmt(d_or)} m"
                )
        if why != "open area":
            if bool(np.any(np.asarray(s) >= np.asarray(lg))):
                raise InputError(
                    f"{small} must be less than {large} ({why}); got {small}={_fmt(s)}, "
                    f"{large}={_fmt(lg)}"
                )

    def failed(self, args: tuple[Any, ...], kwargs: Mapping[str, Any], what: str) -> InputError:
        """The InputError for inputs that overflow or give a non-finite result."""
        vals = {}
        for i, a in enumerate(args[: len(self.pos)]):
            spec = self.pos[i]
            if spec is not None and type(spec[1]) is Domain:
                vals[spec[0]] = a
        vals.update({k: a for k, a in kwargs.items()
                     if k in self.kw and type(self.kw[k][1]) is Domain})
        shown = ", ".join(f"{k}={_fmt(a)}" for k, a in vals.items() if a is not None)
        return InputError(f"{self.name}: {what} at {shown} (inputs beyond the range where it "
                          f"can be evaluated in floating point)")


def unbounded_result(func: F) -> F:
    """Mark a function whose result may be ``+inf`` by definition (e.g. the cloud radius of a
    slow bubble, which has no cloud); :func:`checked` then refuses only NaN, -inf and complex.

    >>> unbounded_result(lambda: math.inf).__fbunit_inf_ok__
    True
    """
    func.__fbunit_inf_ok__ = True  # type: ignore[attr-defined]
    return func


def _no_nan(x: Any) -> bool:
    if isinstance(x, np.ndarray) and x.dtype.kind == "f":
        return not bool(np.isnan(x).any()) and not bool((x == -math.inf).any())
    if isinstance(x, float):
        return x == x and x != -math.inf
    return _all_finite(x)


def is_number(x: Any) -> bool:
    """Whether ``x`` is a real number (not a bool): int, float or a numpy real scalar.

    >>> is_number(3), is_number(True), is_number("3")
    (True, False, False)
    """
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(
        x, (bool, np.bool_))


def _fast_interval(spec: Any) -> tuple[float, float]:
    """(flo, fhi) with ``flo < x < fhi`` exactly when the float ``x`` lies in the domain; an
    empty interval (always the slow path) for a type test, an integer or an inf domain."""
    if spec is None or type(spec[1]) is not Domain:
        return (math.inf, -math.inf)
    d = spec[1]
    if d.integer or d.allow_inf:
        return (math.inf, -math.inf)
    lo = d.lo if d.lo_open else math.nextafter(d.lo, -math.inf)
    hi = d.hi if d.hi_open else math.nextafter(d.hi, math.inf)
    return (lo, hi)


def _is_number_like(x: Any) -> bool:
    """A number, or an array or list of numbers (not empty): what a class whose own checks
    hold the ranges lets through to them."""
    if is_number(x):
        return True
    if isinstance(x, (list, tuple, np.ndarray)):
        try:
            a = np.asarray(x)
        except (TypeError, ValueError):
            return False
        return a.dtype.kind in "iuf" and a.size > 0
    return False


def _show(x: Any) -> str:
    if isinstance(x, str):
        return f"the string {x!r:.60}"
    r = repr(x)
    return r if len(r) <= 60 else f"a {_type_name(x)}"


F = TypeVar("F", bound=Callable[..., Any])
T_cls = TypeVar("T_cls")


@overload
def checked(func: F, /) -> F: ...


@overload
def checked(*, overrides: Mapping[str, Any] | None = None,
            scalar_annotations: bool = True, ranges: bool = True) -> Callable[[F], F]: ...


def checked(
    func: Any = None, /, *, overrides: Mapping[str, Any] | None = None,
    scalar_annotations: bool = True, ranges: bool = True,
) -> Any:
    """Decorator: check every argument whose name is in :data:`DOMAINS` before the call.

    From the function's signature, each positional or keyword argument named in
    :data:`DOMAINS` (or in ``overrides``, where ``None`` switches a name's check off) is
    checked by :func:`check_value`; defaults are not checked, and None passes where None
    is the default.  Pairs of :data:`RELATIONS` are checked where the function takes both.
    A parameter annotated ``float`` (or ``int``) refuses arrays, unless
    ``scalar_annotations=False`` (a class whose fields may hold the axes of a table).
    Overflow and a NaN, -inf or complex result raise :class:`InputError` naming the inputs.
    The unchecked function stays reachable as ``__wrapped__``; decorating twice checks once.

    >>> @checked
    ... def area(D_t):
    ...     return 0.25 * 3.141592653589793 * D_t**2
    >>> round(area(1), 4)
    0.7854
    >>> area(-1.0)
    Traceback (most recent call last):
    ...
    fbunit.errors.InputError: D_t must be a number in (0, inf) [m]; got -1.0
    """
    if func is None:
        return lambda f: checked(f, overrides=overrides, scalar_annotations=scalar_annotations,
                                 ranges=ranges)
    if getattr(func, "__fbunit_checked__", False):
        return func
    checker = _Checker(func, overrides or {}, scalar_annotations, ranges)
    inf_ok = getattr(func, "__fbunit_inf_ok__", False)
    if not checker.kw and not any(checker.pos):
        func.__fbunit_checked__ = True
        func.__fbunit_checker__ = checker
        return func

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        # inputs from outside the package are checked; fbunit's own calls pass checked
        # values (the result is checked either way)
        if not _inside(1):
            args, kwargs = checker(args, kwargs)
        try:
            res = func(*args, **kwargs)
        except (ArithmeticError, ValueError, TypeError) as e:
            if isinstance(e, FbunitError) or (
                    not isinstance(e, ArithmeticError) and str(e) not in _ARITHMETIC_VALUE_ERRORS):
                raise
            raise checker.failed(args, kwargs, f"the arithmetic fails ({e})") from None
        if type(res) is float:
            if res - res == 0.0 or (inf_ok and res == math.inf):
                return res
        elif _all_finite(res) or (inf_ok and _no_nan(res)):
            return res
        raise checker.failed(args, kwargs, "the result is not finite")

    wrapper.__fbunit_checked__ = True  # type: ignore[attr-defined]
    wrapper.__fbunit_checker__ = checker  # type: ignore[attr-defined]
    return wrapper


def checked_init(cls: type[T_cls]) -> type[T_cls]:
    """Class decorator: check the arguments of ``cls.__init__`` as :func:`checked` does (arrays
    allowed, a class's fields may be a table's axes)."""
    cls.__init__ = checked(cls.__init__, scalar_annotations=False)  # type: ignore[misc]
    return cls


def checked_types(cls: type[T_cls] | None = None, /, *, full: tuple[str, ...] = ()) -> Any:
    """Class decorator: refuse what is not a number (a string with a unit, None, a bool, a
    complex, an empty or object array) for the number parameters of ``cls.__init__``, naming
    the parameter; the class's own checks keep the ranges and their messages.  The names in
    ``full`` get the whole check of their domain (those the class does not range-check)."""
    def deco(c: type[T_cls]) -> type[T_cls]:
        over = {n: DOMAINS[n] for n in full}
        c.__init__ = checked(c.__init__, scalar_annotations=False,  # type: ignore[misc]
                             ranges=False, overrides=over)
        return c
    return deco if cls is None else deco(cls)


def checked_init_scalar(cls: type[T_cls]) -> type[T_cls]:
    """Class decorator: :func:`checked_init` for a class of single numbers (a float-typed
    field refuses arrays)."""
    cls.__init__ = checked(cls.__init__)  # type: ignore[misc]
    return cls


def check_kwargs(func: Callable[..., Any], kwargs: dict[str, Any]) -> dict[str, Any]:
    """Check keyword arguments as ``checked(func)`` would (for a registry call by name)."""
    checker = getattr(func, "__fbunit_checker__", None)
    if checker is None:
        checker = _Checker(func, {})
    return checker.check_kwargs(kwargs)


def check_public(module: Any, *, classes: Mapping[str, Mapping[str, Any]] | tuple[str, ...] = ()
                 ) -> None:
    """Wrap every function named in ``module.__all__`` with :func:`checked`, in place.

    One rule for a whole module (new functions included): the module attribute becomes the
    checked function.  ``module`` is a module or its ``globals()``.  Names already imported
    elsewhere inside fbunit keep the unwrapped function (an internal, already checked path).
    Classes are left as they are (result records; input classes check in ``__init__`` or
    ``__post_init__``) except those named in ``classes``, whose ``__init__`` is checked (a
    mapping gives each class its ``overrides``: a parameter's domain, a ``(what, test)``
    pair, or None for a name that means something else there).
    """
    ns = module if isinstance(module, dict) else vars(module)
    per_class = classes if isinstance(classes, Mapping) else {c: {} for c in classes}
    for name, over in per_class.items():
        cls = ns[name]
        cls.__init__ = checked(cls.__init__, overrides=over)
    for name in ns.get("__all__", ()):
        obj = ns.get(name)
        if not inspect.isfunction(obj) or getattr(obj, "__fbunit_checked__", False):
            continue
        home = sys.modules.get(obj.__module__)
        w = getattr(home, obj.__name__, None) if home is not None else None
        if w is not None and getattr(w, "__wrapped__", None) is obj:
            ns[name] = w  # a re-export: the home module's checked function
        else:
            ns[name] = checked(obj)
