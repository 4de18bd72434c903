"""Terminal settling velocity u_t of a single particle in an unbounded fluid.

Spheres: :func:`fluids.drag.v_terminal` with its default drag curve (``fluids``)
or a named smooth drag correlation (``fluids_barati``, ``fluids_morrison``).
Non-spheres: the explicit correlation of Haider & Levenspiel (1989) in the
dimensionless ``d*``, ``u*`` of Kunii & Levenspiel (``haider_levenspiel``), or -- the
default for ``phi_s < 1`` -- fluids' sphere curve times Haider & Levenspiel's shape factor
``u_HL(phi_s)/u_HL(1)`` (``fluids_shape_hl``), which is the sphere curve itself at
``phi_s = 1``: the default terminal velocity is continuous in the sphericity (switching from
the sphere curve to Haider-Levenspiel itself made it jump by up to 18 % between
``phi_s = 1`` and 0.999, the error of H&L's explicit form for spheres).
``d_p`` is the volume-equivalent sphere diameter.  No wall effect.

Arrays and the fluids methods
-----------------------------
``fluids.drag.v_terminal`` is scalar-only (a secant solve per call).  For a sphere
``Re_t`` is a function of ``Ar`` alone, so array input is served by tables of that curve:

* on Barati's part of the curve (Re 0.1 to 2.1e5 for the default ``fluids``, 0.01 to 2e5 for
  ``fluids_barati``) a table uniform in ``ln Ar`` (:class:`._drag_array.UniformTable`, built
  once per process, about 25 ms): ~11,700 nodes whose ``Re_t`` is solved by Newton's method
  with the analytic slope of Barati's curve, cubic Hermite pieces found by arithmetic; it
  agrees with per-point ``v_terminal`` to about 5e-15 relative, with no per-point solve;
* elsewhere (the Stokes blend below Re = 0.1, Barati_high, Morrison's curve) nodes log-spaced
  in ``Re_t`` (20 per decade, 80 for Morrison; plus the break points of the curve) over whole
  decades around the array's span (kept, up to 64 tables), their
  ``Ar = (3/4) C_D(Re) Re^2`` evaluated exactly from the same fluids drag function, a
  piecewise-cubic Hermite interpolant of ``ln Re_t(ln Ar)``
  (:class:`scipy.interpolate.CubicHermiteSpline`) with the exact slopes
  ``1/(2 + dln C_D/dln Re)``, one piece per smooth segment, and one Newton step on the exact
  force balance per point, which brings the table's ~2e-7 to about 1e-13.

Either way an array design gives the numbers of the scalar path (test
``test_array_matches_per_point``).  Below ``Ar = 0.18`` (``Re = 0.01`` in Stokes flow) fluids
returns Stokes' law, and so does this path, exactly.

References
----------
Haider, A. & Levenspiel, O. (1989) Powder Technol. 58, 63-70.
Kunii, D. & Levenspiel, O. (1991) *Fluidization Engineering*, 2nd ed., ch. 3, eq. (3.33).
Bell, C. et al., fluids: fluid dynamics component of ChEDL, ``fluids.drag``.
Holdich, R.G. (2002) *Fundamentals of Particle Technology*, ch. 5 and problem 7.3.
Ganser, G.H. (1993) A rational approach to drag prediction of spherical and nonspherical
particles. Powder Technol. 77, 143-152, eq. (18).
Chhabra, R.P., Agarwal, L. & Sinha, N.K. (1999) Drag on non-spherical particles: an
evaluation of available methods. Powder Technol. 101, 288-295 (Ganser's form for
0.09 <= phi_s <= 1, their eq. 6).

Drag coefficient and Ganser's u_t
---------------------------------
Quantity ``drag_coefficient``: Ganser's (1993) drag of isometric non-spherical particles
(``ganser``, the default) and the sphere curve of :func:`fluids.drag.drag_sphere`
(``fluids_sphere``).  The ``u_t`` method ``ganser`` solves the force balance
``Ar = (3/4) C_D Re_t^2`` on Ganser's curve; :func:`terminal_velocity_from_cd` is that
force balance for a given C_D (K&L eq. 3.28).

Ganser's constants (0.1118, 0.6567, 0.4305, 3305) are those of his eq. (18) as Chhabra et
al. (1999, eq. 6) print them and as independent implementations use them.  For a sphere
(K1 = K2 = 1) they lie below the standard drag curve in the intermediate range: by 12 % at
Re = 10, 25 % at Re = 100 and 18 % at Re = 1000 against the sphere data of Morsi &
Alexander (1972) (``tests/test_drag.py``), while they meet it in the Stokes and
Newton limits.  Ganser's curve is a fit to non-spherical and spherical data together, and
Chhabra et al. found it the best of the methods they evaluated for non-spheres (mean error
16 %); for spheres the sphere curves (``fluids``) are the better choice and stay the
default.  So the ``u_t`` of a near-sphere by ``ganser`` is up to about 15 % high in the
intermediate range (C_D low by 25 % gives u_t high by about 12 %).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Literal, overload

import numpy as np
from fluids.drag import drag_sphere

from .. import _validate as v
from .._types import FloatOrArray
from ..constants import G
from ..errors import InputError
from ..registry import REGISTRY, Quantity, correlation
from ._solve import root_increasing
from ._terminal_sphere import _sphere_array, _v_scalar
from .groups import archimedes

# + u_t_<key> for SPHERE_DRAG
__all__ = [
    "u_t", "u_t_haider_levenspiel", "u_t_fluids_shape_hl", "u_t_ganser", "SPHERE_DRAG",
    "default_method",
    "drag_coefficient", "drag_coefficient_ganser", "drag_coefficient_fluids_sphere",
    "ganser_shape_factors", "terminal_velocity_from_cd",
]

#: Method keys of ``REGISTRY.methods("u_t")``.
UtMethod = Literal["fluids", "fluids_barati", "fluids_morrison", "haider_levenspiel",
                   "fluids_shape_hl", "ganser"]
#: Method keys of ``REGISTRY.methods("drag_coefficient")``.
DragCoefficientMethod = Literal["ganser", "fluids_sphere"]

#: ``method key: (fluids drag Method, break points of the curve in Re, Re range,
#: table nodes per decade of Re)``.  Morrison's curve has a sharp drag-crisis
#: dip near Re = 2e5, hence its denser table.
SPHERE_DRAG: dict[str, tuple[str | None, tuple[float, ...], tuple[float, float], int]] = {
    "fluids": (None, (0.01, 0.1, 212963.26847812787), (0.0, 1e6), 20),
    "fluids_barati": ("Barati", (), (0.0, 2e5), 20),
    "fluids_morrison": ("Morrison", (), (0.0, 1e6), 80),
}

def _groups_t(
    result: FloatOrArray, d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray,
    mu_g: FloatOrArray, **_: Any,
):
    return {"Re_t": result * d_p * rho_g / mu_g}


def _make_sphere(
    key: str, Method: str | None, kinks: tuple[float, ...], per_decade: int,
) -> Callable[..., FloatOrArray]:
    def func(
        d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, mu_g: FloatOrArray,
    ) -> FloatOrArray:
        if (isinstance(d_p, float) and isinstance(rho_p, float) and isinstance(rho_g, float)
                and isinstance(mu_g, float)):
            return _v_scalar(d_p, rho_p, rho_g, mu_g, Method)
        return v.out(_sphere_array(d_p, rho_p, rho_g, mu_g, Method, kinks, per_decade))

    func.__name__ = func.__qualname__ = f"u_t_{key}"
    func.__doc__ = f"""Terminal velocity of a sphere by fluids.drag.v_terminal (Method={Method!r}).

    Scalars call fluids directly; arrays use the tabulated Re_t(Ar) curve described
    in the module docstring.

    Parameters
    ----------
    d_p : float or array
        Sphere diameter [m]
    rho_p : float or array
        Particle density [kg/m^3]
    rho_g : float or array
        Fluid density [kg/m^3]
    mu_g : float or array
        Fluid viscosity [Pa*s]

    Returns
    -------
    u_t : float or array
        Terminal velocity [m/s]
    """
    return func


for _key, (_M, _kinks, _rng, _per) in SPHERE_DRAG.items():
    _f = correlation(
        "u_t", _key, symbol="U_t", unit="m/s",
        reference="fluids.drag.v_terminal"
        + ("" if _M is None else f", drag_sphere Method={_M!r}")
        + " (Bell et al., ChEDL fluids)",
        validity={"Re_t": _rng}, groups=_groups_t, default=(_key == "fluids"),
        note="spheres only (phi_s = 1)",
    )(_make_sphere(_key, _M, _kinks, _per))
    globals()[_f.__name__] = _f
    __all__.append(_f.__name__)

del _key, _M, _kinks, _rng, _per, _f


@correlation(
    "u_t",
    "haider_levenspiel",
    symbol="U_t",
    unit="m/s",
    reference="Haider, A. & Levenspiel, O. (1989) Powder Technol. 58, 63-70; "
    "Kunii & Levenspiel (1991) eq. (3.33)",
    validity={"phi_s": (0.5, 1.0)},
)
def u_t_haider_levenspiel(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, mu_g: FloatOrArray,
    phi_s: FloatOrArray = 1.0, g: float = G,
) -> FloatOrArray:
    r"""Terminal velocity of a non-spherical particle, Haider & Levenspiel (1989).

    :math:`u^* = [18/d^{*2} + (2.3348 - 1.7439\phi_s)/d^{*0.5}]^{-1}`, with
    :math:`d^* = d_p[\rho_g(\rho_p-\rho_g)g/\mu^2]^{1/3}` and
    :math:`u_t = u^*[\mu(\rho_p-\rho_g)g/\rho_g^2]^{1/3}`; for
    :math:`0.5 \le \phi_s \le 1`.

    Parameters
    ----------
    d_p : float or array
        Particle diameter, volume-equivalent sphere [m]
    rho_p : float or array
        Particle density [kg/m^3]
    rho_g : float or array
        Fluid density [kg/m^3]
    mu_g : float or array
        Fluid viscosity [Pa*s]
    phi_s : float or array
        Sphericity [-]
    g : float
        Acceleration of gravity [m/s^2]

    Returns
    -------
    u_t : float or array
        Terminal velocity [m/s]

    Examples
    --------
    >>> round(u_t_haider_levenspiel(160e-6, 2600.0, 1.2, 1.8e-5, 0.67), 3)
    0.885
    """
    drho_g = (rho_p - rho_g) * g
    d_star = d_p * (rho_g * drho_g / mu_g**2) ** (1.0 / 3.0)
    u_star = 1.0 / (18.0 / d_star**2 + (2.3348 - 1.7439 * phi_s) / np.sqrt(d_star))
    return v.out(u_star * (mu_g * drho_g / rho_g**2) ** (1.0 / 3.0))


# ------------------------------------------------------------------ drag coefficient (Ganser)
def ganser_shape_factors(phi_s: FloatOrArray) -> tuple[FloatOrArray, FloatOrArray]:
    r"""Ganser's Stokes and Newton shape factors of an isometric particle.

    :math:`K_1 = (1/3 + (2/3)\phi_s^{-1/2})^{-1}` (no wall term) and
    :math:`K_2 = 10^{1.8148\,(-\log_{10}\phi_s)^{0.5743}}`; both are 1 for a sphere.

    Parameters
    ----------
    phi_s : float or array
        Sphericity, 0 < phi_s <= 1 [-]

    Returns
    -------
    K1, K2 : float or array
        Stokes and Newton shape factors [-]

    Examples
    --------
    >>> [round(k, 4) for k in ganser_shape_factors(0.806)]
    [0.9294, 2.9228]
    """
    K1 = 1.0 / (1.0 / 3.0 + 2.0 / 3.0 / np.sqrt(phi_s))
    K2 = 10.0 ** (1.8148 * (-np.log10(phi_s)) ** 0.5743)
    return v.out(K1), v.out(K2)


def _cd_ganser(Re: Any, phi_s: Any) -> Any:
    K1, K2 = ganser_shape_factors(phi_s)
    x = Re * K1 * K2
    return K2 * (24.0 / x * (1.0 + 0.1118 * x**0.6567) + 0.4305 / (1.0 + 3305.0 / x))


def _groups_cd(result: Any, Re: Any, phi_s: Any = 1.0, **_: Any) -> dict[str, Any]:
    K1, K2 = ganser_shape_factors(phi_s)
    return {"Re_K1K2": Re * K1 * K2}


_GANSER_NOTE = (
    "isometric shapes; Re K1 K2 <= 1e5 (Ganser); 0.09 <= phi_s <= 1 (Chhabra et al. 1999); "
    "no wall term in K1; constants of eq. (18) as Chhabra et al. print them: for spheres "
    "the curve lies 12-25 % below the standard drag at 10 <= Re <= 1000 (see the module "
    "docstring)"
)


@correlation(
    "drag_coefficient",
    "ganser",
    symbol="C_D",
    unit="-",
    reference="Ganser, G.H. (1993) Powder Technol. 77, 143-152, eq. (18); Chhabra, Agarwal & "
    "Sinha (1999) Powder Technol. 101, 288-295, eq. (6)",
    validity={"Re_K1K2": (0.0, 1e5), "phi_s": (0.09, 1.0)},
    groups=_groups_cd,
    default=True,
    note=_GANSER_NOTE,
)
def drag_coefficient_ganser(Re: FloatOrArray, phi_s: FloatOrArray = 1.0) -> FloatOrArray:
    r"""Drag coefficient of an isometric particle, Ganser (1993) eq. (18).

    :math:`C_D/K_2 = \frac{24}{Re K_1 K_2}[1 + 0.1118 (Re K_1 K_2)^{0.6567}]
    + \frac{0.4305}{1 + 3305/(Re K_1 K_2)}` with the shape factors of
    :func:`ganser_shape_factors`.  For spheres see the caveat of the module docstring.

    Parameters
    ----------
    Re : float or array
        Particle Reynolds number on the volume-equivalent diameter [-]
    phi_s : float or array
        Sphericity [-]

    Returns
    -------
    C_D : float or array
        Drag coefficient on the projected area of the volume-equivalent sphere [-]

    Examples
    --------
    >>> round(drag_coefficient_ganser(1e-3), 1)
    24028.7
    """
    return v.out(_cd_ganser(Re, phi_s))


@correlation(
    "drag_coefficient",
    "fluids_sphere",
    symbol="C_D",
    unit="-",
    reference="fluids.drag.drag_sphere, default method (Bell et al., ChEDL fluids)",
    validity={"Re": (0.0, 1e6)},
    note="spheres only (phi_s = 1)",
)
def drag_coefficient_fluids_sphere(Re: FloatOrArray) -> FloatOrArray:
    """Drag coefficient of a sphere from :func:`fluids.drag.drag_sphere` (scalar calls).

    Parameters
    ----------
    Re : float or array
        Particle Reynolds number [-]

    Returns
    -------
    C_D : float or array
        Drag coefficient [-]

    Examples
    --------
    >>> round(drag_coefficient_fluids_sphere(100.0), 3)
    1.078
    """
    if isinstance(Re, float):
        return float(drag_sphere(Re))
    a = np.asarray(Re, dtype=float)
    return np.vectorize(lambda r: drag_sphere(float(r)), otypes=[float])(a)


@overload
def drag_coefficient(
    Re: FloatOrArray, phi_s: FloatOrArray = ..., *, method: DragCoefficientMethod | None = ...,
    full: Literal[False] = ...,
) -> FloatOrArray: ...


@overload
def drag_coefficient(
    Re: FloatOrArray, phi_s: FloatOrArray = ..., *, method: DragCoefficientMethod | None = ...,
    full: Literal[True],
) -> Quantity: ...


def drag_coefficient(
    Re: FloatOrArray, phi_s: FloatOrArray = 1.0, *, method: DragCoefficientMethod | None = None,
    full: bool = False,
) -> FloatOrArray | Quantity:
    """Drag coefficient of a single particle by any registered method.

    Parameters
    ----------
    Re : float or array
        Particle Reynolds number, > 0 [-]
    phi_s : float or array
        Sphericity, 0 < phi_s <= 1 [-]
    method : str, optional
        ``ganser`` (default) or ``fluids_sphere`` (spheres only) [-]
    full : bool
        Return the registry's :class:`~fbunit.registry.Quantity` (value, valid, reference) [-]

    Returns
    -------
    C_D : float or array
        Drag coefficient [-]

    Examples
    --------
    >>> round(drag_coefficient(10.0, 0.8), 3)
    5.162
    """
    Re = v.positive("Re", Re, "-")
    phi_s = v.in_range("phi_s", phi_s, 0.0, 1.0, "-", lo_inclusive=False)
    if REGISTRY.get("drag_coefficient", method).method == "fluids_sphere":
        _spheres_only("drag_coefficient", "fluids_sphere", phi_s)
    ev = REGISTRY.evaluate("drag_coefficient", method, Re=Re, phi_s=phi_s)
    return ev if full else v.out(ev.value)


def _spheres_only(quantity: str, method: str, phi_s: Any) -> None:
    if not bool(np.all(np.asarray(phi_s) == 1.0)):
        raise InputError(
            f"method {method!r} for {quantity} is for spheres only: phi_s must be 1 [-]; "
            f"got {v._fmt(phi_s)}"
        )


def _groups_ut_ganser(result: Any, d_p: Any, rho_g: Any, mu_g: Any, phi_s: Any = 1.0,
                      **_: Any) -> dict[str, Any]:
    K1, K2 = ganser_shape_factors(phi_s)
    return {"Re_K1K2": result * d_p * rho_g / mu_g * K1 * K2}


@correlation(
    "u_t",
    "ganser",
    symbol="U_t",
    unit="m/s",
    reference="Ganser, G.H. (1993) Powder Technol. 77, 143-152, eq. (18); force balance "
    "Ar = (3/4) C_D Re_t^2",
    validity={"Re_K1K2": (0.0, 1e5), "phi_s": (0.09, 1.0)},
    groups=_groups_ut_ganser,
    note="root of the force balance on Ganser's curve (brentq; vectorised bisection for "
    "arrays); isometric shapes, no wall effect; " + _GANSER_NOTE,
)
def u_t_ganser(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, mu_g: FloatOrArray,
    phi_s: FloatOrArray = 1.0, g: float = G,
) -> FloatOrArray:
    r"""Terminal velocity on Ganser's drag curve.

    Solves :math:`Ar = \tfrac34 C_D(Re_t, \phi_s) Re_t^2` for :math:`Re_t`; the left side
    rises monotonically with :math:`Re_t`, so the root is unique.

    Parameters
    ----------
    d_p : float or array
        Particle diameter, volume-equivalent sphere [m]
    rho_p : float or array
        Particle density [kg/m^3]
    rho_g : float or array
        Fluid density [kg/m^3]
    mu_g : float or array
        Fluid viscosity [Pa*s]
    phi_s : float or array
        Sphericity [-]
    g : float
        Acceleration of gravity [m/s^2]

    Returns
    -------
    u_t : float or array
        Terminal velocity [m/s]

    Examples
    --------
    >>> round(u_t_ganser(500e-6, 2500.0, 1.2, 1.8e-5, 0.8), 3)
    2.991
    """
    Ar = archimedes(d_p, rho_p, rho_g, mu_g, g)
    scalar = all(isinstance(x, float) for x in (d_p, rho_p, rho_g, mu_g, phi_s))
    if scalar:
        lnAr = math.log(Ar)

        def f(lnRe: float) -> float:
            Re = math.exp(lnRe)
            return math.log(0.75 * _cd_ganser(Re, phi_s) * Re * Re) - lnAr

        Re = math.exp(root_increasing(f, -60.0, 30.0, what="Re_t (Ganser)", scalar=True))
        return Re * mu_g / (rho_g * d_p)
    b = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (Ar, phi_s, d_p, rho_g,
                                                                      mu_g)))
    Ar_a, phi_a, d_a, rg_a, mu_a = b
    lnAr_a = np.log(Ar_a)

    def fa(lnRe: Any) -> Any:
        Re = np.exp(lnRe)
        return np.log(0.75 * _cd_ganser(Re, phi_a) * Re * Re) - lnAr_a

    Re_a = np.exp(root_increasing(fa, -60.0, 30.0, what="Re_t (Ganser)", scalar=False,
                                  shape=Ar_a.shape, atol=1e-13))
    return v.out(Re_a * mu_a / (rg_a * d_a))


def terminal_velocity_from_cd(
    C_D: FloatOrArray, d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray,
    g: float = G,
) -> FloatOrArray:
    r"""Terminal velocity for a known drag coefficient, the force balance of K&L eq. (3.28).

    :math:`u_t = [4 d_p (\rho_p-\rho_g) g / (3 \rho_g C_D)]^{1/2}`.  This is a definition
    (no validity range): C_D must belong to the Re_t that results, which the caller checks.

    Parameters
    ----------
    C_D : float or array
        Drag coefficient at the terminal state, > 0 [-]
    d_p : float or array
        Particle diameter, volume-equivalent sphere [m]
    rho_p : float or array
        Particle density, > rho_g [kg/m^3]
    rho_g : float or array
        Fluid density [kg/m^3]
    g : float
        Acceleration of gravity [m/s^2]

    Returns
    -------
    u_t : float or array
        Terminal velocity [m/s]

    Examples
    --------
    >>> round(terminal_velocity_from_cd(0.44, 1e-3, 2500.0, 1.2), 3)
    7.866
    """
    C_D = v.positive("C_D", C_D, "-")
    d_p = v.positive("d_p", d_p, "m")
    rho_p = v.positive("rho_p", rho_p, "kg/m^3")
    rho_g = v.positive("rho_g", rho_g, "kg/m^3")
    v.denser("rho_p", rho_p, "rho_g", rho_g)
    return v.out(np.sqrt(4.0 * d_p * (rho_p - rho_g) * g / (3.0 * rho_g * C_D)))


@correlation(
    "u_t",
    "fluids_shape_hl",
    symbol="U_t",
    unit="m/s",
    reference="fluids.drag.v_terminal (sphere drag curve, Bell et al., ChEDL fluids) times "
    "the shape factor u_HL(phi_s)/u_HL(1) of Haider, A. & Levenspiel, O. (1989) Powder "
    "Technol. 58, 63-70",
    validity={"Re_t": (0.0, 1e6), "phi_s": (0.5, 1.0)},
    groups=_groups_t,
    note="the sphere curve at phi_s = 1, continuous in phi_s (the default for phi_s < 1)",
)
def u_t_fluids_shape_hl(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, mu_g: FloatOrArray,
    phi_s: FloatOrArray = 1.0, g: float = G,
) -> FloatOrArray:
    r"""Terminal velocity of a non-spherical particle: fluids' sphere curve scaled by
    Haider & Levenspiel's shape effect,
    :math:`u_t = u_{t,sphere}\,u_{HL}(\phi_s)/u_{HL}(1)`.

    Haider & Levenspiel's explicit form carries the shape through the coefficient
    :math:`2.3348 - 1.7439\phi_s`, but for spheres it is off the sphere curve by up to about
    18 %; taking only its *ratio* keeps the accurate sphere curve at :math:`\phi_s = 1` and
    the published shape trend below it (the ratio is 1 in Stokes flow and
    :math:`0.5909/(2.3348-1.7439\phi_s)` at large d*).

    Parameters
    ----------
    d_p : float or array
        Particle diameter, volume-equivalent sphere [m]
    rho_p : float or array
        Particle density [kg/m^3]
    rho_g : float or array
        Fluid density [kg/m^3]
    mu_g : float or array
        Fluid viscosity [Pa*s]
    phi_s : float or array
        Sphericity [-]
    g : float
        Acceleration of gravity [m/s^2]

    Returns
    -------
    u_t : float or array
        Terminal velocity [m/s]

    Examples
    --------
    >>> sphere = u_t_fluids(300e-6, 2650.0, 0.372, 4.67e-5)
    >>> u_t_fluids_shape_hl(300e-6, 2650.0, 0.372, 4.67e-5, 1.0) == sphere
    True
    >>> round(u_t_fluids_shape_hl(300e-6, 2650.0, 0.372, 4.67e-5, 0.86) / sphere, 4)
    0.9016
    """
    sphere = u_t_fluids(d_p, rho_p, rho_g, mu_g)  # type: ignore[name-defined]  # noqa: F821
    if isinstance(phi_s, float) and phi_s == 1.0:
        return sphere
    return v.out(sphere * _hl_shape_ratio(d_p, rho_p, rho_g, mu_g, phi_s, g))


def _hl_shape_ratio(d_p: Any, rho_p: Any, rho_g: Any, mu_g: Any, phi_s: Any, g: float) -> Any:
    """Haider & Levenspiel's ``u_t(phi_s) / u_t(1)`` at the same ``d*``: the ratio of the
    ``u*`` of :func:`u_t_haider_levenspiel` (its velocity scale cancels)."""
    drho_g = (rho_p - rho_g) * g
    # (18/d*^2 + a/d*^0.5) / (18/d*^2 + b/d*^0.5) = (18 + a w) / (18 + b w) with
    # w = d*^1.5 = d_p^1.5 (rho_g drho g / mu^2)^0.5: square roots, no fractional power
    w = d_p * np.sqrt(d_p) * (np.sqrt(rho_g * drho_g) / mu_g)
    return (18.0 + (2.3348 - 1.7439 * 1.0) * w) / (18.0 + (2.3348 - 1.7439 * phi_s) * w)


#: Default method by shape: ``_DEFAULT_BY_SPHERE[phi_s == 1]``: the sphere curve, and for
#: other shapes the same curve with Haider-Levenspiel's shape factor (equal at phi_s = 1).
_DEFAULT_BY_SPHERE: dict[bool, UtMethod] = {True: "fluids", False: "fluids_shape_hl"}


def default_method(phi_s: FloatOrArray) -> str:
    """The default terminal-velocity method for particles of sphericity ``phi_s``.

    Parameters
    ----------
    phi_s : float or array
        Sphericity, 0 < phi_s <= 1 [-]

    Returns
    -------
    str
        ``"fluids"`` (fluids' drag curve for spheres) when every ``phi_s`` is 1, else
        ``"fluids_shape_hl"`` (the same curve times Haider & Levenspiel's shape factor,
        equal to it at phi_s = 1, so the default is continuous in phi_s).

    Examples
    --------
    >>> default_method(1.0), default_method(0.86)
    ('fluids', 'fluids_shape_hl')
    """
    return _DEFAULT_BY_SPHERE[bool(np.all(np.asarray(phi_s) == 1.0))]


@overload
def u_t(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, mu_g: FloatOrArray, *,
    phi_s: FloatOrArray = ..., method: UtMethod | None = ..., full: Literal[False] = ...,
) -> FloatOrArray: ...


@overload
def u_t(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, mu_g: FloatOrArray, *,
    phi_s: FloatOrArray = ..., method: UtMethod | None = ..., full: Literal[True],
) -> Quantity: ...


def u_t(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, mu_g: FloatOrArray, *,
    phi_s: FloatOrArray = 1.0, method: UtMethod | None = None, full: bool = False,
) -> FloatOrArray | Quantity:
    """Terminal settling velocity by any registered method.

    Parameters
    ----------
    d_p : float or array
        Particle diameter, volume-equivalent sphere [m]
    rho_p : float or array
        Particle density, > rho_g [kg/m^3]
    rho_g : float or array
        Fluid density [kg/m^3]
    mu_g : float or array
        Fluid viscosity [Pa*s]
    phi_s : float or array
        Sphericity, 0 < phi_s <= 1 [-]
    method : str, optional
        A key of ``REGISTRY.methods("u_t")``; by default ``fluids`` for spheres
        (all phi_s == 1) and ``fluids_shape_hl`` otherwise (continuous at phi_s = 1) [-]
    full : bool
        Return the :class:`~fbunit.registry.Evaluated` (value, valid, reference) [-]

    Returns
    -------
    u_t : float or array
        Terminal velocity [m/s]

    Examples
    --------
    Holdich problem 7.3(ii) quotes 0.783 m/s from Heywood's tables:

    >>> round(u_t(200e-6, 1300.0, 1.29, 2e-5), 3)
    0.777
    """
    d_p, rho_p, rho_g, mu_g = v.particle_and_fluid(d_p, rho_p, rho_g, mu_g)
    phi_s = v.in_range("phi_s", phi_s, 0.0, 1.0, "-", lo_inclusive=False)
    sphere = bool(np.all(np.asarray(phi_s) == 1.0))
    if method is None:
        method = _DEFAULT_BY_SPHERE[sphere]
    entry = REGISTRY.get("u_t", method)
    if not sphere and "phi_s" not in entry.params:
        raise InputError(
            f"method {method!r} for u_t is for spheres only (phi_s = 1); got phi_s "
            f"{v._fmt(phi_s)}; use method='fluids_shape_hl' or 'haider_levenspiel' for "
            "0.5 <= phi_s < 1"
        )
    res = REGISTRY.evaluate("u_t", method, d_p=d_p, rho_p=rho_p, rho_g=rho_g, mu_g=mu_g,
                            phi_s=phi_s)
    return res if full else res.value
