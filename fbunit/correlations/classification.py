"""Powder classification and fluidisation regime.

What kind of fluidisation a powder gives: Geldart group, particulate versus bubbling
(Holdich section 7.2), whether a bed can slug, and the regime at a superficial velocity
from the regime boundaries.  The boundaries themselves (U_mb, U_ms, U_c, U_se) are in
:mod:`.regime_velocities` and importable from here too.  Pure SI functions over floats and
numpy arrays; the regime strings come back as ``str`` for scalars and as numpy arrays of
``str`` for arrays.

Assumptions: monodisperse powder described by its surface-volume mean diameter
``d_p``; gas at the bed's mean temperature and pressure; a vertical cylindrical
bed of diameter ``D_t``.

References
----------
Geldart, D. (1973) Types of gas fluidization. Powder Technol. 7, 285-292.
Holdich, R.G. (2002) *Fundamentals of Particle Technology*, ch. 7, sec. 7.2, eq. (7.5).
Romero, J.B. & Johanson, L.N. (1962) Chem. Eng. Prog. Symp. Ser. 58(38), 28-37.
Baeyens, J. & Geldart, D. (1974) Chem. Eng. Sci. 29, 255-265.
Kunii, D. & Levenspiel, O. (1991) *Fluidization Engineering*, 2nd ed., ch. 3, 5, 6.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal, TypeAlias, overload

import numpy as np
from numpy.typing import NDArray

from .. import _validate as v
from .._types import FloatOrArray
from ..constants import G
from ..registry import REGISTRY, Quantity, correlation
from .regime_velocities import u_c, u_mb, u_ms, u_se

#: A verdict (a Geldart group, a regime) for one state, or an array of them.
StrOrArray: TypeAlias = str | NDArray[np.str_]

__all__ = [
    "REGIMES",
    "geldart_group",
    "geldart_group_geldart_1973",
    "FluidisationType",
    "fluidisation_type",
    "slug_transition_height",
    "slugging_possible",
    "SLUG_FRACTION",
    "regime",
    # the regime boundaries live in .regime_velocities; importable from here as before
    "u_mb",
    "u_ms",
    "u_c",
    "u_se",
]

#: Method keys of ``REGISTRY.methods("geldart_group")``.
GeldartGroupMethod = Literal["geldart_1973"]

# C/A boundary of Geldart's chart: (rho_p - rho_g) [g/cm^3] -> d_p [um], the middle of the
# C/A band of Geldart (1973) Fig. 1 as digitised by Khawaja (2015) Int. J. Multiphys. 9, 397,
# Fig. 2.  A graph reading: trust it to about +-20 % in d_p.  Geldart gave no equation for it.
_CA_DRHO = (0.25, 0.3, 0.5, 1.0, 2.0, 4.0, 6.6)
_CA_D_UM = (78.0, 62.0, 37.0, 24.0, 20.0, 19.3, 19.3)
_CA_LOG_DRHO = np.log(_CA_DRHO)
_CA_LOG_D = np.log(_CA_D_UM)


def _is_scalar(*xs: FloatOrArray) -> bool:
    return all(isinstance(x, float) for x in xs)


def _str_out(x: StrOrArray, scalar: bool) -> StrOrArray:
    return str(np.asarray(x).reshape(-1)[0]) if scalar else np.asarray(x)


def _ca_boundary_um(drho_gcc: FloatOrArray) -> FloatOrArray:
    """Diameter [um] of Geldart's C/A boundary at density difference ``drho_gcc`` [g/cm^3]."""
    return np.exp(np.interp(np.log(drho_gcc), _CA_LOG_DRHO, _CA_LOG_D))


@correlation(
    "geldart_group",
    "geldart_1973",
    symbol="Geldart group",
    unit="-",
    reference="Geldart, D. (1973) Powder Technol. 7, 285-292 (A/B eq. 6, B/D eq. 8; C/A "
    "band read off Fig. 1)",
    validity={"delta_rho": (100.0, 10000.0), "d_p": (1e-5, 3e-3)},
    groups=lambda result, rho_p, rho_g, **_: {"delta_rho": rho_p - rho_g},
    default=True,
    note="range: the axes of Geldart's chart",
)
def geldart_group_geldart_1973(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray,
) -> NDArray[np.str_]:
    """Geldart (1973) group as a numpy array of "A", "B", "C" or "D" (the registered method).

    Boundaries as in :func:`geldart_group`, which checks the inputs and returns a ``str``
    for scalars.

    Parameters
    ----------
    d_p : float or array
        Surface-volume mean particle diameter [m]
    rho_p : float or array
        Particle density [kg/m^3]
    rho_g : float or array
        Gas density [kg/m^3]

    Returns
    -------
    group : array of str
        "A", "B", "C" or "D" (0-d for scalar input) [-]

    Examples
    --------
    >>> str(geldart_group_geldart_1973(40e-6, 2400.0, 1.2))
    'A'
    """
    drho = (np.asarray(rho_p) - np.asarray(rho_g)) / 1000.0  # g/cm^3
    d_um = np.asarray(d_p) * 1e6
    return np.select(
        [drho * d_um**2 >= 1e6, drho * d_um >= 225.0, d_um >= _ca_boundary_um(drho)],
        ["D", "B", "A"],
        default="C",
    )


@overload
def geldart_group(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, *,
    method: GeldartGroupMethod | None = ..., full: Literal[False] = ...,
) -> StrOrArray: ...


@overload
def geldart_group(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, *,
    method: GeldartGroupMethod | None = ..., full: Literal[True],
) -> Quantity: ...


def geldart_group(
    d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray, *,
    method: GeldartGroupMethod | None = None, full: bool = False,
) -> StrOrArray | Quantity:
    r"""Geldart (1973) powder group "A", "B", "C" or "D".

    Boundaries, with :math:`\Delta\rho = \rho_p-\rho_g` in g/cm^3 and :math:`d_p` in um:

    * B/D: :math:`\Delta\rho\, d_p^2 \ge 10^6` is group D (Geldart 1973, eq. 8);
    * A/B: :math:`\Delta\rho\, d_p \ge 225` is group B (Geldart 1973, eq. 6);
    * C/A: Geldart gave no equation; the middle of the C/A band of his Fig. 1 is used
      (about 78 um at 0.25 g/cm^3, 24 um at 1 g/cm^3, 19 um above 4 g/cm^3; a graph reading,
      good to about +-20 % in d_p).  Below it the powder is cohesive (C).

    Parameters
    ----------
    d_p : float or array
        Surface-volume mean particle diameter [m]
    rho_p : float or array
        Particle density [kg/m^3]
    rho_g : float or array
        Gas density [kg/m^3]
    method : str, optional
        ``geldart_1973`` (the only one, the default) [-]
    full : bool
        Return the :class:`~fbunit.registry.Quantity` (value, valid, method, reference) [-]

    Returns
    -------
    group : str or array of str
        "A", "B", "C" or "D" [-]

    Notes
    -----
    Validity: the axes of Geldart's chart, 0.1 <= rho_p - rho_g <= 10 g/cm^3 and
    10 um <= d_p <= 3 mm; outside them an ``OutOfRangeWarning`` is emitted.  Geldart's chart is
    for air at ambient conditions.

    Examples
    --------
    Holdich (sec. 7.3): FGD gypsum, 40 um and 2.4 g/cm^3, is "well into Geldart's Group A".

    >>> geldart_group(40e-6, 2400.0, 1.2)
    'A'
    >>> geldart_group(300e-6, 2600.0, 1.2)
    'B'
    """
    scalar = _is_scalar(v.as_array_or_float(d_p), v.as_array_or_float(rho_p),
                        v.as_array_or_float(rho_g))
    d_p = v.positive("d_p", d_p, "m")
    rho_p = v.positive("rho_p", rho_p, "kg/m^3")
    rho_g = v.positive("rho_g", rho_g, "kg/m^3")
    v.denser("rho_p", rho_p, "rho_g", rho_g)
    ev = REGISTRY.evaluate("geldart_group", method, d_p=d_p, rho_p=rho_p, rho_g=rho_g)
    value = _str_out(ev.value, scalar)
    return replace(ev, value=value) if full else value


@dataclass(frozen=True)
class FluidisationType:
    """Result of :func:`fluidisation_type`: the verdict and the numbers behind it."""

    kind: StrOrArray
    """"particulate" or "bubbling" by the Romero-Johanson product (str or array of str)."""
    froude_bubbling: bool | NDArray[np.bool_]
    """True where Fr > 1 (bubbling likely by the Froude criterion alone)."""
    Fr: FloatOrArray
    """Froude number at minimum fluidisation U_mf^2/(d_p g) [-], eq. (7.5)."""
    Re_mf: FloatOrArray
    """Reynolds number d_p U_mf rho_g / mu_g [-]."""
    criterion: FloatOrArray
    """Fr Re_mf ((rho_p-rho_g)/rho_g) (L_mf/D_t) [-]; < 100 particulate, > 100 bubbling."""


def fluidisation_type(
    u_mf: FloatOrArray, d_p: FloatOrArray, rho_p: FloatOrArray, rho_g: FloatOrArray,
    mu_g: FloatOrArray, L_mf: FloatOrArray, D_t: FloatOrArray, g: float = G,
) -> FluidisationType:
    r"""Particulate or bubbling fluidisation, by the criteria of Holdich section 7.2.

    :math:`Fr = U_{mf}^2/(d_p g)` above 1 makes bubbling likely (eq. 7.5), and the
    product :math:`Fr\,Re'\,(\rho_p-\rho_g)/\rho_g\,(L_{mf}/D_t)` below 100 means particulate,
    above 100 bubbling fluidisation (Romero & Johanson 1962, quoted by Holdich).  Exactly 100
    is reported as "bubbling".

    Parameters
    ----------
    u_mf : float or array
        Minimum fluidisation velocity [m/s]
    d_p : float or array
        Particle diameter [m]
    rho_p : float or array
        Particle density [kg/m^3]
    rho_g : float or array
        Fluid density [kg/m^3]
    mu_g : float or array
        Fluid viscosity [Pa*s]
    L_mf : float or array
        Bed height at minimum fluidisation [m]
    D_t : float or array
        Bed diameter [m]
    g : float
        Acceleration of gravity [m/s^2]

    Returns
    -------
    FluidisationType
        ``kind`` ("particulate"/"bubbling"), ``froude_bubbling`` (bool), ``Fr``, ``Re_mf`` and
        ``criterion`` [-]

    Examples
    --------
    Holdich problem 2: 500 um solids of 2800 kg/m3 in water, U_mf = 0.0094 m/s, bed 0.2 m high
    and 0.1 m across.

    >>> r = fluidisation_type(0.0094, 500e-6, 2800.0, 1000.0, 1e-3, 0.2, 0.1)
    >>> r.kind, round(r.criterion, 3)
    ('particulate', 0.305)
    """
    scalar = _is_scalar(*(v.as_array_or_float(x) for x in (u_mf, d_p, rho_p, rho_g, mu_g,
                                                            L_mf, D_t)))
    u_mf = v.positive("u_mf", u_mf, "m/s")
    d_p, rho_p, rho_g, mu_g = v.particle_and_fluid(d_p, rho_p, rho_g, mu_g)
    L_mf = v.positive("L_mf", L_mf, "m")
    D_t = v.positive("D_t", D_t, "m")
    Fr = u_mf**2 / (d_p * g)
    Re = d_p * u_mf * rho_g / mu_g
    crit = Fr * Re * (rho_p - rho_g) / rho_g * (L_mf / D_t)
    kind = _str_out(np.where(np.asarray(crit) < 100.0, "particulate", "bubbling"), scalar)
    fb = bool(Fr > 1.0) if scalar else np.asarray(Fr) > 1.0
    return FluidisationType(kind, fb, v.out(Fr), v.out(Re), v.out(crit))


def slug_transition_height(D_t: FloatOrArray) -> FloatOrArray:
    r"""Height above the distributor where bubbles become slugs, :math:`1.34\,D_t^{0.175}`.

    Baeyens & Geldart (1974); K&L (1991) eq. (5.24) writes it :math:`60\,d_t^{0.175}` in cm.

    Parameters
    ----------
    D_t : float or array
        Bed diameter [m]

    Returns
    -------
    z_s : float or array
        Height at which bubbles turn into slugs [m]

    Examples
    --------
    >>> round(slug_transition_height(0.2), 4)
    1.0135
    """
    D_t = v.positive("D_t", D_t, "m")
    return v.out(0.6 * (100.0 * D_t) ** 0.175)


#: A bubble wider than this fraction of the bed diameter is a slug (K&L 1991, ch. 5, after
#: Stewart & Davidson 1967): the wall limit of a freely bubbling bed.
SLUG_FRACTION = 0.6


def slugging_possible(
    H_mf: FloatOrArray, D_t: FloatOrArray, d_b_max: FloatOrArray | None = None, *,
    d_b: FloatOrArray | None = None,
) -> bool | NDArray[np.bool_]:
    """Whether a bed can slug: deeper than :func:`slug_transition_height` (Baeyens & Geldart
    1974) *and*, when a bubble size is given, with bubbles of at least 0.6 D_t (K&L 1991,
    ch. 5; Stewart & Davidson 1967).  Both together: a deep bed of a Geldart A powder, whose
    bubbles are held at a stable size of a few cm, does not slug in a wide vessel.

    Parameters
    ----------
    H_mf : float or array
        Bed height at minimum fluidisation [m]
    D_t : float or array
        Bed diameter [m]
    d_b_max : float or array, optional
        Maximum stable (or maximum coalesced) bubble diameter [m]
    d_b : float or array, optional
        Bubble diameter reached at the bed surface (grown and held at the stable size) [m];
        used in place of ``d_b_max`` when given

    Returns
    -------
    possible : bool or array of bool
        True where slugs can form [-]

    Examples
    --------
    >>> slugging_possible(2.0, 0.1), slugging_possible(0.3, 1.0)
    (True, False)
    >>> slugging_possible(3.0, 8.0, d_b=0.06)  # FCC: 6 cm bubbles in an 8 m vessel
    False
    """
    H_mf = v.positive("H_mf", H_mf, "m")
    D_t = v.positive("D_t", D_t, "m")
    ok = np.asarray(H_mf) > slug_transition_height(D_t)
    size = d_b if d_b is not None else d_b_max
    if size is not None:
        size = v.positive("d_b" if d_b is not None else "d_b_max", size, "m")
        ok = ok & (np.asarray(size) >= SLUG_FRACTION * np.asarray(D_t))
    return bool(ok) if np.ndim(ok) == 0 else ok


#: The regimes :func:`regime` gives, in the order of its integer codes.
REGIMES: tuple[str, ...] = ("transport", "fixed", "particulate", "bubbling", "slugging",
                            "turbulent", "fast")
_REGIME_NAMES = np.array(REGIMES)


def regime(
    u0: FloatOrArray, u_mf: FloatOrArray, *, u_mb: FloatOrArray | None = None,
    u_ms: FloatOrArray | None = None, u_c: FloatOrArray | None = None,
    u_se: FloatOrArray | None = None, u_t: FloatOrArray | None = None,
) -> StrOrArray:
    """Fluidisation regime at superficial velocity ``u0``, from the regime boundaries.

    "fixed" below U_mf; "particulate" from U_mf up to and including U_mb (no gas in excess of
    minimum bubbling: at exactly U_mf a group B bed is fluidised without bubbles);
    "bubbling" above U_mb; "slugging" from U_ms; "turbulent" from U_c; "fast" (fast
    fluidisation, significant entrainment) from U_se; "transport" above ``u_t``, the terminal
    velocity of the coarsest particles, where the whole inventory is carried out.  A boundary
    not given is taken as never reached (U_mb defaults to U_mf: the bed bubbles as soon as it
    is fluidised, as group B and D powders do).  If U_ms >= U_c the slugging regime is
    skipped.

    Parameters
    ----------
    u0 : float or array
        Superficial gas velocity [m/s]
    u_mf : float or array
        Minimum fluidisation velocity [m/s]
    u_mb : float or array, optional
        Minimum bubbling velocity [m/s]
    u_ms : float or array, optional
        Minimum slugging velocity [m/s]
    u_c : float or array, optional
        Onset of turbulent fluidisation [m/s]
    u_se : float or array, optional
        Onset of significant entrainment (fast fluidisation) [m/s]
    u_t : float or array, optional
        Terminal velocity of the coarsest particles of the inventory [m/s]

    Returns
    -------
    regime : str or array of str
        "fixed", "particulate", "bubbling", "slugging", "turbulent", "fast" or "transport"
        [-]

    Examples
    --------
    >>> regime(0.3, 0.01, u_mb=0.012, u_ms=0.1, u_c=1.4, u_se=2.2)
    'slugging'
    >>> regime(0.3, 0.01)
    'bubbling'
    >>> regime(5.0, 0.01, u_c=1.4, u_se=2.2, u_t=3.0)
    'transport'
    """
    scalar = _is_scalar(*(v.as_array_or_float(x) for x in (u0, u_mf, u_mb, u_ms, u_c, u_se, u_t)
                          if x is not None))
    u0 = v.positive("u0", u0, "m/s", allow_zero=True)
    u_mf = v.positive("u_mf", u_mf, "m/s")
    inf = math.inf
    u_mb = u_mf if u_mb is None else v.positive("u_mb", u_mb, "m/s")
    u_ms = inf if u_ms is None else v.positive("u_ms", u_ms, "m/s")
    u_c = inf if u_c is None else v.positive("u_c", u_c, "m/s")
    u_se = inf if u_se is None else v.positive("u_se", u_se, "m/s")
    u_t = inf if u_t is None else v.positive("u_t", u_t, "m/s")
    u = np.asarray(u0)
    u_mb = np.maximum(u_mb, u_mf)
    code = np.select(  # integer codes, then one gather: np.select on strings is slow
        [u > u_t, u < u_mf, u <= u_mb, (u < u_ms) & (u < u_c), u < u_c, u < u_se],
        [0, 1, 2, 3, 4, 5], default=6,
    )
    return _str_out(_REGIME_NAMES[code], scalar)
