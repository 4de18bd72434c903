"""Entrainment: the upward solids flux at the bed surface and its decay in the freeboard.

Assumptions: a bubbling bed whose bursting bubbles throw solids into the freeboard at the
surface flux ``E0``; above the surface the upward flux decays exponentially towards the
elutriation flux ``E_inf`` reached at the TDH, ``E(h) = E_inf + (E0 - E_inf) exp(-a h)``
(Wen & Chen 1982; K&L 1991 ch. 7).  The decay form is
:func:`fbunit.correlations.freeboard.entrained_flux` and the decay constant ``a`` comes from
the registered quantity ``decay_constant`` (K&L Fig. 7.12) unless given: both are called,
not copied.  ``E_inf`` is the sum of the size classes' elutriation fluxes
``K*_i x_i`` (quantity ``elutriation``); it is an input here.  SI units throughout.

Wen & Chen's surface flux is a dimensional fit whose constant 3.07e-9 carries the unit
m^2 (or cm^2): read with cgs inputs it is 1e4 times smaller than with SI inputs.  The paper
could not be retrieved to say which; the SI reading is taken because the cgs one
contradicts a published bound.  The flux thrown up at the bed surface can be no smaller
than the flux that still flows above the TDH; in Kunii & Levenspiel's Example 7.6 (60 um
solids of 1500 kg/m^3 in a gas of 1.3 kg/m^3 at u0 = 0.503 m/s) that is
G_s* = 0.654 kg/(m^2 s), and the cgs reading gives E0 < 0.2 kg/(m^2 s) for any surface
bubble up to 0.6 m, while the SI reading gives 30-300 kg/(m^2 s) for bubbles of 1-10 cm.
The same example reads E0 = 5.0 kg/(m^2 s) off K&L's Fig. 7.11, so the SI reading is high
there, by a factor of 6 to 60: take E0, and the freeboard loading below the TDH built on
it, as an upper estimate (``tests/test_particle_attrition_entrainment.py``).

References
----------
Wen, C.Y. & Chen, L.H. (1982) Fluidized bed freeboard phenomena: entrainment and
elutriation. AIChE J. 28, 117-128.
Kunii, D. & Levenspiel, O. (1991) *Fluidization Engineering*, 2nd ed., ch. 7.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np

from .. import _validate as v
from .._types import FloatOrArray
from ..constants import G
from ..errors import InputError
from ..registry import REGISTRY, Evaluated, correlation
from .freeboard import entrained_flux

__all__ = [
    "entrainment_flux",
    "entrainment_flux_wen_chen",
    "surface_flux_wen_chen",
    "freeboard_loading",
]


#: Method keys of the registry quantities this module's dispatchers choose from.
EntrainmentFluxMethod = Literal["wen_chen"]



def surface_flux_wen_chen(
    u0: FloatOrArray, u_mf: FloatOrArray, d_b: FloatOrArray, rho_g: FloatOrArray,
    mu_g: FloatOrArray, g: float = G,
) -> FloatOrArray:
    r"""Upward solids flux at the bed surface of Wen & Chen (1982), SI reading.

    :math:`E_0 = 3.07\times10^{-9}\,\rho_g^{3.5} g^{0.5} d_b (u_0-u_{mf})^{2.5}/\mu_g^{2.5}`.

    Parameters
    ----------
    u0 : float or array
        Superficial gas velocity [m/s]
    u_mf : float or array
        Minimum fluidisation velocity [m/s]
    d_b : float or array
        Bubble diameter at the bed surface [m]
    rho_g : float or array
        Gas density [kg/m^3]
    mu_g : float or array
        Gas viscosity [Pa*s]
    g : float
        Acceleration of gravity [m/s^2]

    Returns
    -------
    E0 : float or array
        Solids flux at the bed surface [kg/(m^2*s)]

    Examples
    --------
    >>> round(surface_flux_wen_chen(0.25, 0.05, 0.05, 1.2, 1.8e-5), 2)
    11.84
    """
    # rho_g^3.5 (u0 - u_mf)^2.5 / mu_g^2.5 = rho_g s^2.5 with s = rho_g (u0 - u_mf) / mu_g;
    # s^2.5 = s^2 sqrt(s): one square root instead of three fractional powers
    s = rho_g * (u0 - u_mf) / mu_g
    return v.out(3.07e-9 * g**0.5 * d_b * rho_g * (s * s * np.sqrt(s)))


@correlation(
    "entrainment_flux",
    "wen_chen",
    symbol="E",
    unit="kg/(m^2*s)",
    reference="Wen, C.Y. & Chen, L.H. (1982) AIChE J. 28, 117-128 (E0 and the exponential "
    "decay); decay constant from the registered quantity decay_constant",
    default=True,
    note="E0 = 3.07e-9 rho_g^3.5 g^0.5 d_b (u0-u_mf)^2.5 / mu_g^2.5 read with SI inputs "
    "(the cgs reading falls below the flux above the TDH of K&L Example 7.6); 6-60 times "
    "K&L's Fig. 7.11 there: an upper estimate; range unknown",
)
def entrainment_flux_wen_chen(
    h: FloatOrArray, u0: FloatOrArray, u_mf: FloatOrArray, d_b: FloatOrArray,
    rho_g: FloatOrArray, mu_g: FloatOrArray, a: FloatOrArray, E_inf: FloatOrArray = 0.0,
    g: float = G,
) -> FloatOrArray:
    r"""Upward solids flux at height ``h`` above the bed surface, Wen & Chen (1982).

    :math:`E(h) = E_\infty + (E_0-E_\infty)e^{-a h}` with :math:`E_0` from
    :func:`surface_flux_wen_chen`; the decay itself is
    :func:`~fbunit.correlations.freeboard.entrained_flux`.

    Parameters
    ----------
    h : float or array
        Height above the bed surface [m]
    u0 : float or array
        Superficial gas velocity [m/s]
    u_mf : float or array
        Minimum fluidisation velocity [m/s]
    d_b : float or array
        Bubble diameter at the bed surface [m]
    rho_g : float or array
        Gas density [kg/m^3]
    mu_g : float or array
        Gas viscosity [Pa*s]
    a : float or array
        Decay constant of the flux with height [1/m]
    E_inf : float or array
        Flux above the TDH, sum of K*_i x_i [kg/(m^2*s)]
    g : float
        Acceleration of gravity [m/s^2]

    Returns
    -------
    E : float or array
        Upward solids flux at height h [kg/(m^2*s)]

    Examples
    --------
    >>> round(entrainment_flux_wen_chen(1.0, 0.25, 0.05, 0.05, 1.2, 1.8e-5, 2.0, 0.1), 3)
    1.689
    """
    E0 = surface_flux_wen_chen(u0, u_mf, d_b, rho_g, mu_g, g)
    return entrained_flux(h, E0, E_inf, a)


def entrainment_flux(
    h: FloatOrArray,
    u0: FloatOrArray,
    u_mf: FloatOrArray,
    d_b: FloatOrArray,
    rho_g: FloatOrArray,
    mu_g: FloatOrArray,
    *,
    E_inf: FloatOrArray = 0.0,
    a: FloatOrArray | None = None,
    d_p: FloatOrArray | None = None,
    method: EntrainmentFluxMethod | None = None,
    decay_method: str | None = None,
    g: float = G,
    full: bool = False,
) -> Any:
    """Upward solids flux in the freeboard below the TDH, by any registered method.

    Parameters
    ----------
    h : float or array
        Height above the bed surface, >= 0 [m]
    u0 : float or array
        Superficial gas velocity [m/s]
    u_mf : float or array
        Minimum fluidisation velocity, < u0 [m/s]
    d_b : float or array
        Bubble diameter at the bed surface [m]
    rho_g : float or array
        Gas density [kg/m^3]
    mu_g : float or array
        Gas viscosity [Pa*s]
    E_inf : float or array
        Flux above the TDH, sum of K*_i x_i [kg/(m^2*s)]
    a : float or array, optional
        Decay constant [1/m]; by default the registered ``decay_constant`` at ``d_p``, ``u0``
    d_p : float or array, optional
        Mean particle diameter of the bed [m]; needed when ``a`` is not given
    method : str, optional
        ``wen_chen`` (the only one, the default) [-]
    decay_method : str, optional
        Method of the ``decay_constant`` quantity when ``a`` is not given [-]
    g : float
        Acceleration of gravity [m/s^2]
    full : bool
        Return the registry's ``Evaluated`` (value, valid, reference) [-]

    Returns
    -------
    E : float or array
        Upward solids flux at height h [kg/(m^2*s)]

    Examples
    --------
    >>> round(entrainment_flux(0.0, 0.25, 0.05, 0.05, 1.2, 1.8e-5, a=2.0), 2)
    11.84
    """
    h = v.positive("h", h, "m", allow_zero=True)
    u0 = v.positive("u0", u0, "m/s")
    u_mf = v.positive("u_mf", u_mf, "m/s")
    ex = v.as_array_or_float(u0 - u_mf)
    if (isinstance(ex, float) and ex <= 0.0) or (not isinstance(ex, float)
                                                 and bool((ex <= 0.0).any())):
        raise InputError(
            f"u0 must be greater than u_mf for a bubbling bed [m/s]; got u0={v._fmt(u0)}, "
            f"u_mf={v._fmt(u_mf)}"
        )
    d_b = v.positive("d_b", d_b, "m")
    rho_g = v.positive("rho_g", rho_g, "kg/m^3")
    mu_g = v.positive("mu_g", mu_g, "Pa*s")
    E_inf = v.positive("E_inf", E_inf, "kg/(m^2*s)", allow_zero=True)
    decay = None
    if a is None:
        if d_p is None:
            raise InputError("entrainment_flux needs the decay constant a [1/m] or d_p [m] "
                             "to estimate it; neither was given")
        d_p = v.positive("d_p", d_p, "m")
        decay = REGISTRY.evaluate("decay_constant", decay_method, d_p=d_p, u0=u0)
        a = v.out(decay.value)
    a = v.positive("a", a, "1/m")
    ev = REGISTRY.evaluate("entrainment_flux", method, h=h, u0=u0, u_mf=u_mf, d_b=d_b,
                           rho_g=rho_g, mu_g=mu_g, a=a, E_inf=E_inf, g=g)
    if decay is not None:  # the estimated decay constant's range belongs to the result too
        valid = np.logical_and(ev.valid, decay.valid)
        ev = Evaluated(ev.value, bool(valid) if np.ndim(valid) == 0 else valid, ev.correlation,
                       ev.messages + tuple(f"decay_constant: {m}" for m in decay.messages))
    return ev if full else v.out(ev.value)


def freeboard_loading(E: FloatOrArray, rho_g: FloatOrArray, u0: FloatOrArray) -> FloatOrArray:
    r"""Solids loading of the freeboard gas, :math:`E/(\rho_g u_0)` [kg solids per kg gas].

    Parameters
    ----------
    E : float or array
        Upward solids flux [kg/(m^2*s)]
    rho_g : float or array
        Gas density [kg/m^3]
    u0 : float or array
        Superficial gas velocity [m/s]

    Returns
    -------
    loading : float or array
        Mass of solids carried per mass of gas [-]

    Examples
    --------
    >>> round(freeboard_loading(1.2, 1.2, 0.5), 3)
    2.0
    """
    E = v.positive("E", E, "kg/(m^2*s)", allow_zero=True)
    rho_g = v.positive("rho_g", rho_g, "kg/m^3")
    u0 = v.positive("u0", u0, "m/s")
    return v.out(E / (rho_g * u0))
