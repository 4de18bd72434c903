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


def _tanh_pos(x: np.ndarray) -> np.ndarray:
    """``tanh(x)`` for ``x >= 0`` as ``1 - 2/(exp(2x) + 1)``: numpy's exp is about three times
    faster than its tanh, and the absolute error is a few units of 1e-16 (Barati's terms are
    weighted sums of tanh added to C_D >= 0.4, so the relative error in C_D stays at a few
    ulp).  ``x`` is capped at 20, where tanh is 1.0 in double precision."""
    if x.min(initial=np.inf) >= 20.0:
        return np.ones_like(x)  # the usual case for Barati's sharper terms in a bed
    e = np.exp(2.0 * np.minimum(x, 20.0))
    return 1.0 - 2.0 / (e + 1.0)


def _barati_array(Re: np.ndarray) -> np.ndarray:
    """:func:`fluids.drag.Barati` on an array (the same expression, numpy's tanh; to a unit
    in the last place)."""
    Re_inv = 1.0 / Re
    x = 4.3774e-9 * Re_inv
    # tanh(x) = x - x^3/3 + 2x^5/15 - ...: exact in double precision for x < 1e-5
    t0 = x * (1.0 - x * x / 3.0) if x.max(initial=0.0) < 1e-5 else np.tanh(x)
    return (5.4856e9 * t0 + 0.0709 * _tanh_pos(700.6574 * Re_inv)
            + 0.3894 * _tanh_pos(74.1539 * Re_inv) - 0.1198 * _tanh_pos(7429.0843 * Re_inv)
            + 1.7174 * _tanh_pos(9.9851 / (Re + 2.3384)) + 0.4744)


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
    :func:`fbunit.correlations.terminal._re_table`, flattened for evaluation: the pieces'
    break points in one sorted array and their cubics' coefficients as rows (one gather per
    point).  A point on a piece's end belongs to that piece."""

    __slots__ = ("brk", "coef", "lnA_max")

    brk: np.ndarray
    coef: tuple[np.ndarray, ...]

    def __init__(self, pieces: list[tuple[float, Any]]) -> None:
        self.brk = np.concatenate([pieces[0][1].x[:1]] + [sp.x[1:] for _, sp in pieces])
        c = np.concatenate([sp.c for _, sp in pieces], axis=1)
        self.coef = tuple(np.ascontiguousarray(row) for row in c)
        self.lnA_max = pieces[-1][0]

    def __call__(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``ln Re_t`` and its slope ``d ln Re_t / d ln Ar`` at ``x = ln Ar`` (Horner's rule
        on the interval's coefficients)."""
        i = np.searchsorted(self.brk, x, side="left")
        i -= 1
        np.clip(i, 0, self.coef[0].size - 1, out=i)
        h = x - np.take(self.brk, i)
        c0, c1, c2, c3 = (np.take(row, i) for row in self.coef)
        return ((c0 * h + c1) * h + c2) * h + c3, (3.0 * c0 * h + 2.0 * c1) * h + c2
