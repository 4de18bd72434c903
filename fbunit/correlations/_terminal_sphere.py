"""Terminal velocity of spheres on arrays: the tables behind the sphere methods of
:mod:`fbunit.correlations.terminal` (see its docstring, "Arrays and the fluids methods").

Scalars go to :func:`fluids.drag.v_terminal` (:func:`_v_scalar`); arrays to
:func:`sphere_array`: on Barati's part of a drag curve the uniform ``ln Ar`` table of
:class:`._drag_array.UniformTable`, elsewhere a Hermite table over the array's span and one
Newton step per point.  Tables are pure functions of their arguments, kept (``lru_cache``).

References
----------
Bell, C. et al., fluids: fluid dynamics component of ChEDL, ``fluids.drag``.
Barati, R. et al. (2014) Powder Technol. 257, 11-19.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from fluids.drag import drag_sphere, v_terminal
from scipy.interpolate import CubicHermiteSpline

from ..constants import G
from ..errors import ConvergenceError
from ._drag_array import (
    ReTable,
    UniformTable,
    _drag_sphere_array,
    _exp_small,
    _log1p_small,
)
from .groups import archimedes

__all__: list[str] = []

_AR_STOKES = 0.18  # fluids returns Stokes' law when Re_Stokes = Ar/18 < 0.01


def _v_scalar(d_p: float, rho_p: float, rho_g: float, mu_g: float, Method: str | None) -> float:
    try:
        return v_terminal(d_p, rho_p, rho_g, mu_g, Method=Method)
    except (ValueError, RuntimeError, ZeroDivisionError) as exc:
        raise ConvergenceError(_crisis_message(d_p, rho_p, rho_g, mu_g, exc)) from exc


def _crisis_message(d_p: float, rho_p: float, rho_g: float, mu_g: float, exc: Exception) -> str:
    Ar = archimedes(d_p, rho_p, rho_g, mu_g)
    msg = f"fluids.drag.v_terminal failed ({exc}) at Ar = {Ar:.4g}"
    if Ar > 1e9:
        msg += (
            "; the terminal Reynolds number lies in the drag crisis (Re_t ~ 2e5-3e5), where the "
            "sphere drag curve gives no unique terminal velocity: d_p or rho_p is too large "
            "for this fluid, or choose method='haider_levenspiel'"
        )
    return msg


def _ar_of_re(Re: float, Method: str | None) -> float:
    return 0.75 * drag_sphere(Re, Method=Method) * Re * Re


def _re_table(
    Re_lo: float, Re_hi: float, Method: str | None, kinks: tuple[float, ...], per_decade: int,
):
    """Piecewise Hermite interpolants of ln Re(ln Ar) on [Re_lo, Re_hi]."""
    edges = [Re_lo] + [k for k in kinks if Re_lo < k < Re_hi] + [Re_hi]
    pieces = []
    h = 1e-7
    for a, b in zip(edges[:-1], edges[1:]):
        n = max(4, int(np.ceil(per_decade * np.log10(b / a))) + 1)
        Re_n = np.geomspace(a, b, n)
        lnAr = np.array([np.log(_ar_of_re(r, Method)) for r in Re_n])
        slope = np.empty(n)
        for i, r in enumerate(Re_n):  # one-sided at the segment ends: the curve has kinks there
            r1 = r if i == 0 else r * (1 - h)
            r2 = r if i == n - 1 else r * (1 + h)
            slope[i] = np.log(r2 / r1) / np.log(_ar_of_re(r2, Method) / _ar_of_re(r1, Method))
        pieces.append((lnAr[-1], CubicHermiteSpline(lnAr, np.log(Re_n), slope)))
    return pieces


@lru_cache(maxsize=64)
def _decade_table(
    Method: str | None, kinks: tuple[float, ...], per_decade: int, lo: int, hi: int,
) -> ReTable:
    """The table of :func:`_re_table` over whole decades of Re, ``10**lo`` to ``10**hi``:
    a pure function of its arguments, kept (up to 64 tables) so that the designs of a
    sweep or of several size classes build it once.  The nodes are those of the exact span
    (log-spaced at ``per_decade`` from the segment ends), so the accuracy is the same."""
    return ReTable(_re_table(10.0**lo, 10.0**hi, Method, kinks, per_decade))


def _table_for(
    Re_lo: float, Re_hi: float, Method: str | None, kinks: tuple[float, ...], per_decade: int,
) -> ReTable:
    """A table covering ``[Re_lo, Re_hi]``: the kept one of the whole decades around it, or
    -- where those decades reach into a part of the drag curve on which Ar(Re) is not
    monotone (the drag crisis) -- one over the exact span (which raises if the span itself
    holds the crisis)."""
    lo = math.floor(math.log10(Re_lo * (1 - 1e-9)))
    hi = math.ceil(math.log10(Re_hi * (1 + 1e-9)))
    try:
        return _decade_table(Method, kinks, per_decade, lo, hi)
    except ValueError:
        return ReTable(_re_table(Re_lo * (1 - 1e-9), Re_hi * (1 + 1e-9), Method, kinks,
                                 per_decade))


#: Where each fluids drag Method is Barati's curve alone, in Re (the default switches to
#: Barati_high above 212963; below Re = 0.1 it blends into Stokes' law).
_BARATI_SPAN: dict[str | None, tuple[float, float]] = {
    None: (0.1, 212963.26847812787),
    "Barati": (0.01, 2e5),
}


@lru_cache(maxsize=4)
def _uniform_table(
    Method: str | None, kinks: tuple[float, ...], per_decade: int,
) -> UniformTable:
    """The :class:`UniformTable` of a Method whose curve is Barati's over
    :data:`_BARATI_SPAN` (built once per process: about 11,700 nodes, about 25 ms)."""
    Re_a, Re_b = _BARATI_SPAN[Method]
    coarse = _table_for(Re_a, Re_b, Method, kinks, per_decade)
    return UniformTable(Re_a, Re_b, lambda x: coarse(x)[0])


def _sphere_array(d_p, rho_p, rho_g, mu_g, Method, kinks, per_decade):
    """Re_t on arrays: on Barati's part of the curve from the uniform table; elsewhere from
    the Hermite table of the array's span and one Newton step (:func:`_sphere_newton`)."""
    if Method not in _BARATI_SPAN:
        return _sphere_newton(d_p, rho_p, rho_g, mu_g, Method, kinks, per_decade)
    ut = _uniform_table(Method, kinks, per_decade)
    given = [np.asarray(x, dtype=float) for x in (d_p, rho_p, rho_g, mu_g)]
    d_, rp_, rg_, mu_ = given
    d, rp, rg, mu = np.broadcast_arrays(*given)
    # ln Ar = 3 ln d_p + ln(rho_g (rho_p - rho_g) g / mu_g^2): the logarithms on the inputs
    # as given (a few sizes; the states), one sum on the full shape
    lnA = np.broadcast_to(3.0 * np.log(d_) + np.log(rg_ * (rp_ - rg_) * G / mu_**2), d.shape)
    inside = (lnA >= max(ut.x0, math.log(_AR_STOKES))) & (lnA <= ut.x1)
    if inside.all():
        return ut(lnA) * (mu_ / rg_) / d_
    u = _sphere_newton(d, rp, rg, mu, Method, kinks, per_decade, skip=inside)
    u[inside] = ut(lnA[inside]) * mu[inside] / (rg[inside] * d[inside])
    return u


def _sphere_newton(d_p, rho_p, rho_g, mu_g, Method, kinks, per_decade, skip=None):
    """Re_t on arrays from a Hermite table over the array's span and one Newton step;
    ``skip`` (bool array) marks points another path computes (left as Stokes' value)."""
    given = [np.asarray(x, dtype=float) for x in (d_p, rho_p, rho_g, mu_g)]
    b = np.broadcast_arrays(*given)
    d, rp, rg, mu = b
    Ar = archimedes(*given)  # the powers on the inputs as given (a few sizes), then broadcast
    Ar = np.broadcast_to(Ar, d.shape)
    hi = Ar >= _AR_STOKES
    if skip is not None:
        hi = hi & ~skip
    every = bool(hi.all())
    if not every and not hi.any():
        return Ar / 18.0 * mu / (rg * d)  # Stokes, exactly what fluids returns below Ar = 0.18
    Ar_hi = Ar.reshape(-1) if every else Ar[hi]
    j_lo, j_hi = int(np.argmin(Ar_hi)), int(np.argmax(Ar_hi))
    if not every:
        j_lo, j_hi = (int(np.flatnonzero(hi.reshape(-1))[j]) for j in (j_lo, j_hi))
    i_lo, i_hi = np.unravel_index(j_lo, Ar.shape), np.unravel_index(j_hi, Ar.shape)
    Re_lo = _v_scalar(*(float(x[i_lo]) for x in b), Method) * rg[i_lo] * d[i_lo] / mu[i_lo]
    Re_hi = _v_scalar(*(float(x[i_hi]) for x in b), Method) * rg[i_hi] * d[i_hi] / mu[i_hi]
    if Re_hi / Re_lo < 1.0 + 1e-9:
        Re_t = np.full(Ar_hi.shape, Re_lo)
    else:
        try:
            table = _table_for(Re_lo, Re_hi, Method, kinks, per_decade)
        except ValueError as exc:  # Ar(Re) not monotone: the drag crisis
            raise ConvergenceError(
                _crisis_message(float(d[i_hi]), float(rp[i_hi]), float(rg[i_hi]),
                                float(mu[i_hi]), exc)
            ) from exc
        out, slope = table(np.log(Ar_hi))
        # one Newton step on the exact force balance: the table's ~2e-7 becomes ~1e-13,
        # so an array gives the numbers of the scalar path (fluids' secant, xtol 1e-12)
        Re_at = np.exp(out)
        miss = 0.75 * _drag_sphere_array(Re_at, Method) * Re_at * Re_at / Ar_hi - 1.0
        Re_t = Re_at * _exp_small(-_log1p_small(miss) * slope)
    if every:
        Re = Re_t.reshape(Ar.shape)
    else:
        Re = Ar / 18.0  # Stokes, exactly what fluids returns below Ar = 0.18
        Re[hi] = Re_t
    return Re * mu / (rg * d)
