"""Array kernels of the sphere terminal velocity (:mod:`fbunit.correlations.terminal`):
fluids' default drag curve (Barati's, with its Stokes blend and Barati_high branch) on numpy
arrays, the Hermite table's evaluation and the series of the Newton step.  The same numbers
as fluids' scalar functions to a unit in the last place (``tests/test_terminal.py``).

References
----------
Barati, R. et al. (2014) Powder Technol. 257, 11-19 (the drag curve).
Bell, C. et al., fluids: fluid dynamics component of ChEDL, ``fluids.drag.drag_sphere``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from fluids.drag import drag_sphere
from scipy.interpolate import CubicHermiteSpline


def _tanh_pos(x: np.ndarray) -> np.ndarray:
    """``tanh(x)`` for ``x >= 0`` as ``1 - 2/(exp(2x) + 1)``: numpy's exp is about three times
    faster than its tanh, and the absolute error is a few units of 1e-16 (Barati's terms are
    weighted sums of tanh added to C_D >= 0.4, so the relative error in C_D stays at a few
    ulp).  ``x`` is capped at 20, where tanh is 1.0 in double precision."""
    if x.min(initial=np.inf) >= 20.0:
        return np.ones_like(x)  # the usual case for Barati's sharper terms in a bed
    e = np.exp(2.0 * np.minimum(x, 20.0))
    return 1.0 - 2.0 / (e + 1.0)


#: Barati's curve (fluids.drag.Barati): ``a tanh(b / Re)`` terms, then
#: ``c1 tanh(c2 / (Re + c3)) + c4``.
_BARATI_TERMS = ((5.4856e9, 4.3774e-9), (0.0709, 700.6574), (0.3894, 74.1539),
                 (-0.1198, 7429.0843))
_BARATI_LAST = (1.7174, 9.9851, 2.3384, 0.4744)


def _barati_array(Re: np.ndarray) -> np.ndarray:
    """:func:`fluids.drag.Barati` on an array (the same expression, the tanh of
    :func:`_tanh_pos`; to a unit in the last place)."""
    Re_inv = 1.0 / Re
    (a0, b0), *rest = _BARATI_TERMS
    x = b0 * Re_inv
    # tanh(x) = x - x^3/3 + 2x^5/15 - ...: exact in double precision for x < 1e-5
    cd = a0 * (x * (1.0 - x * x / 3.0) if x.max(initial=0.0) < 1e-5 else np.tanh(x))
    for a, b in rest:
        cd = cd + a * _tanh_pos(b * Re_inv)
    c1, c2, c3, c4 = _BARATI_LAST
    return cd + c1 * _tanh_pos(c2 / (Re + c3)) + c4


#: Where :func:`fluids.drag.drag_sphere` (Method None) switches from Barati to Barati_high.
_RE_BARATI_HIGH = 212963.26847812787


def _drag_sphere_array(Re: np.ndarray, Method: str | None) -> np.ndarray:
    """:func:`fluids.drag.drag_sphere` element by element, vectorised where the curve is
    Barati's (the default curve below Re = 2.1e5, and Method ``"Barati"``); fluids' own
    scalar function elsewhere (the Barati_high branch, other methods)."""
    if Method == "Barati":
        return _barati_array(Re)
    if Method is not None:
        return np.array([drag_sphere(r, Method=Method) for r in Re.tolist()])
    cd = _barati_array(Re)
    blend = Re <= 0.1
    if np.any(blend):  # 0.01 <= Re <= 0.1: linearly into Stokes; below 0.01 Stokes alone
        ratio = np.clip((Re[blend] - 0.01) / (0.1 - 0.01), 0.0, None)
        stokes = 24.0 / Re[blend]
        cd[blend] = np.where(Re[blend] >= 0.01, ratio * cd[blend] + (1 - ratio) * stokes,
                             stokes)
    high = Re > _RE_BARATI_HIGH
    if np.any(high):
        cd[high] = [drag_sphere(r) for r in Re[high].tolist()]
    return cd


def _log1p_small(x: np.ndarray) -> np.ndarray:
    """``log(1 + x)``; by its series where ``|x| < 1e-4`` everywhere (the Newton step's
    misfit, ~1e-7: exact to double precision), else by numpy."""
    if np.abs(x).max(initial=0.0) < 1e-4:
        return x * (1.0 - x * (0.5 - x / 3.0))
    return np.log1p(x)


def _exp_small(x: np.ndarray) -> np.ndarray:
    """``exp(x)``; by its series where ``|x| < 1e-4`` everywhere, else by numpy."""
    if np.abs(x).max(initial=0.0) < 1e-4:
        return 1.0 + x * (1.0 + x * (0.5 + x / 6.0))
    return np.exp(x)


class ReTable:
    """The piecewise interpolant of ``ln Re_t(ln Ar)`` built by
    :func:`fbunit.correlations._terminal_sphere._re_table`, flattened for evaluation: the pieces'
    break points in one sorted array and their cubics' coefficients as rows (one gather per
    point).  A point on a piece's end belongs to that piece."""

    __slots__ = ("brk", "coef")

    brk: np.ndarray
    coef: tuple[np.ndarray, ...]

    def __init__(self, pieces: list[tuple[float, Any]]) -> None:
        self.brk = np.concatenate([pieces[0][1].x[:1]] + [sp.x[1:] for _, sp in pieces])
        c = np.concatenate([sp.c for _, sp in pieces], axis=1)
        self.coef = tuple(np.ascontiguousarray(row) for row in c)

    def __call__(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``ln Re_t`` and its slope ``d ln Re_t / d ln Ar`` at ``x = ln Ar`` (Horner's rule
        on the interval's coefficients)."""
        i = np.searchsorted(self.brk, x, side="left")
        i -= 1
        np.clip(i, 0, self.coef[0].size - 1, out=i)
        h = x - np.take(self.brk, i)
        c0, c1, c2, c3 = (np.take(row, i) for row in self.coef)
        return ((c0 * h + c1) * h + c2) * h + c3, (3.0 * c0 * h + 2.0 * c1) * h + c2


def _barati_dlncd_dlnre(Re: np.ndarray) -> np.ndarray:
    """``d ln C_D / d ln Re`` of Barati's curve, analytically (d tanh(u) = 1 - tanh(u)^2)."""
    cd = _barati_array(Re)
    dcd = np.zeros_like(Re)
    for a, b in _BARATI_TERMS:
        t = np.tanh(b / Re)
        dcd -= a * (1.0 - t * t) * b / (Re * Re)
    c1, c2, c3, _ = _BARATI_LAST
    s = Re + c3
    t = np.tanh(c2 / s)
    dcd -= c1 * (1.0 - t * t) * c2 / (s * s)
    return Re * dcd / cd


class UniformTable:
    """``Re_t(ln Ar)`` on Barati's part of a drag curve, as cubic Hermite pieces on nodes
    evenly spaced in ``ln Ar`` (step ``h``): a point's piece is found by arithmetic, not by
    a search, and the nodes are close enough that no Newton step is needed.

    The nodes' ``ln Re`` are solved from ``ln(3/4 C_D Re^2) = ln Ar`` by Newton's method
    with the analytic slope ``2 + d ln C_D / d ln Re`` (to the last bit), their slopes
    ``d ln Re / d ln Ar`` are its inverse; so the only error is the cubic's,
    ``h^4/384 max|y''''|``: with ``h = 1/512`` (about 11,000 nodes from Re = 0.1 to 2e5) it
    is below 1e-13 relative in Re_t, under the secant tolerance of
    :func:`fluids.drag.v_terminal` (``tests/test_terminal.py`` compares them).
    """

    __slots__ = ("x0", "x1", "h", "coef")

    def __init__(self, Re_a: float, Re_b: float, start: Any, h: float = 1.0 / 512.0) -> None:
        def lnar(lnre: np.ndarray) -> np.ndarray:
            Re = np.exp(lnre)
            return np.log(0.75 * _barati_array(Re) * Re * Re)

        x0 = float(lnar(np.array([np.log(Re_a)]))[0])
        x1 = float(lnar(np.array([np.log(Re_b)]))[0])
        n = int(np.ceil((x1 - x0) / h)) + 1
        x = x0 + h * np.arange(n)
        y = start(np.clip(x, x0, x1))  # ln Re within ~1e-7 (the array path's Hermite table)
        for _ in range(3):  # Newton: quadratic, 1e-7 -> 1e-14 -> the last bit
            Re = np.exp(y)
            y = y - (lnar(y) - x) / (2.0 + _barati_dlncd_dlnre(Re))
        Re = np.exp(y)
        # Re itself (not ln Re) is interpolated, so no exp per point: slopes dRe/dln Ar;
        # scipy's Hermite cubics, evaluated here by arithmetic on the uniform nodes
        c = CubicHermiteSpline(x, Re, Re / (2.0 + _barati_dlncd_dlnre(Re))).c
        self.x0, self.x1, self.h = x0, x1, h  # nodes run past x1; points beyond it do not
        self.coef = tuple(np.ascontiguousarray(c[k]) for k in (3, 2, 1, 0))

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """``Re_t`` at ``x = ln Ar`` (``x0 <= x <= x1``)."""
        u = (x - self.x0) * (1.0 / self.h)
        i = u.astype(np.intp)
        np.clip(i, 0, self.coef[0].size - 1, out=i)
        t = (u - i) * self.h
        c0, c1, c2, c3 = (np.take(row, i) for row in self.coef)
        return ((c3 * t + c2) * t + c1) * t + c0
