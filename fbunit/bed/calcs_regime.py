"""Design recipes: classification and regime of the bed (Geldart group is in calcs_core).

Regime boundaries come from the registry (U_mb, U_ms, U_c, U_se); the regime at ``u0`` from
:func:`fbunit.correlations.classification.regime`, one verdict per state that every other
recipe follows:

* gas beds: "fixed", "particulate" (u0 <= U_mb: a Geldart A bed expanding homogeneously, a
  group B bed at exactly U_mf), "bubbling", "slugging" (deep enough *and* bubbles reaching
  0.6 D_t *and* u0 >= U_ms), "turbulent", "fast" and "transport" (u0 above the terminal
  velocity of every size class and above U_se: the inventory is carried out);
* liquid beds: "fixed", "particulate" (Richardson-Zaki expansion) and "transport".

The chapter's Romero-Johanson product (Holdich section 7.2) is reported as what it is, an
indicator (``rj_criterion``); ``fluidisation_type`` follows the regime, so the two verdicts
cannot contradict each other.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..correlations import classification as cls
from ..correlations import expansion, groups
from ..registry import Quantity
from .calcs_core import GAS, _bed_args
from .design import Design, calc, derived
from .design import float_or_array as _f

_HOLDICH_72 = "Holdich (2002) section 7.2, eq. (7.5); Romero & Johanson (1962)"
_REGIME_REF = ("Kunii & Levenspiel (1991) ch. 3 and 5; Bi & Grace (1995); Stewart & Davidson "
               "(1967) and Baeyens & Geldart (1974) for slugs; transport above U_t of every "
               "size class")

#: The fluidisation type each regime shows: homogeneous or aggregative.
_TYPE_OF_REGIME = {
    "fixed": "fixed", "particulate": "particulate", "bubbling": "bubbling",
    "slugging": "bubbling", "turbulent": "aggregative", "fast": "aggregative",
    "transport": "transport",
}


def _ftype(d: Design) -> cls.FluidisationType:
    return cls.fluidisation_type(
        d.value("u_mf"),
        d.value("d_sv"),
        d.solids.rho_p,
        d.value("rho_g"),
        d.value("mu_g"),
        d.value("H_mf"),
        d.value("D_t"),
    )


@calc("Fr_mf", "-", "Fr_mf", "Froude number at U_mf, eq. (7.5): > 1 bubbling likely")
def _Fr_mf(d: Design) -> Quantity:
    return derived(groups.froude(d.value("u_mf"), d.value("d_sv")), "definition",
                   "Holdich (2002) eq. (7.5)")


@calc("rj_criterion", "-", "RJ", "Romero-Johanson indicator Fr Re' (drho/rho)(L_mf/D_t): "
      "< 100 suggests particulate, > 100 bubbling fluidisation (an indicator only: the "
      "regime, from the Geldart group and U_mb, decides)")
def _rj(d: Design) -> Quantity:
    return derived(_ftype(d).criterion, "romero_johanson (indicator)", _HOLDICH_72)


@calc("fluidisation_type", "-", "type", "particulate or bubbling (aggregative) at u0: follows "
      "the regime, never contradicts it (rj_criterion is the chapter's indicator)")
def _fluidisation_type(d: Design) -> Quantity:
    from .calcs_bubbles import REGIME_NAMES, in_regimes, regime_codes

    # by the regimes' integer codes: one gather, no string comparisons
    kind = np.asarray([_TYPE_OF_REGIME[r] for r in REGIME_NAMES])[regime_codes(d)]
    value = str(kind) if kind.ndim == 0 else kind
    rj = np.asarray(d.value("rj_criterion"))
    says_particulate = rj < 100.0
    particulate = np.asarray(in_regimes(d, ("particulate",)))
    bubbling = np.asarray(in_regimes(d, ("bubbling", "slugging")))
    disagree = (particulate & ~says_particulate) | (bubbling & says_particulate)
    if np.any(disagree) and d.unit.is_liquid:
        d.warnings.append(
            "fluidisation_type: the Romero-Johanson indicator (> 100) suggests aggregative "
            f"fluidisation{_where(disagree)}; the Richardson-Zaki expansion of this liquid bed "
            "may not hold (heavy particles in a light liquid can bubble)"
        )
    return derived(value, "regime", "Holdich (2002) section 7.2; Geldart (1973); regime of "
                   "this design")


def _where(mask: np.ndarray) -> str:
    return "" if mask.ndim == 0 else f" at {int(mask.sum())} of {mask.size} points"


@calc("u_mb", "m/s", "U_mb", "minimum bubbling velocity (= U_mf for Geldart B and D)",
      applies=GAS)
def _u_mb(d: Design) -> Quantity:
    u_mf = d.value("u_mf")
    group = np.asarray(d.value("geldart_group"))
    fine = (group == "A") | (group == "C")
    if not np.any(fine):  # Geldart (1973): group B and D powders bubble at U_mf
        return derived(u_mf, "equal_to_u_mf", "Geldart (1973) Powder Technol. 7, 285")
    ev = d.evaluate(
        "u_mb",
        d_p=d.value("d_sv"),
        rho_g=d.value("rho_g"),
        mu_g=d.value("mu_g"),
        fines_fraction=d.solids.fines_45um,
    )
    value = np.where(fine, np.maximum(ev.value, u_mf), u_mf)
    return Quantity(_f(value), np.where(fine, ev.valid, True), ev.correlation, ev.messages)



def dense_phase_voidage(d: Design) -> Quantity:
    """Voidage of the dense phase of a gas bed [-].

    eps_mf for group B and D powders (U_mb = U_mf).  A group A powder expands homogeneously
    between U_mf and U_mb (Abrahamsen & Geldart 1980); the expansion is written as
    Richardson-Zaki's law through the point (U_mf, eps_mf), eps_e = eps_mf (u/U_mf)^(1/n),
    with n at the particles' Re_t, and the dense phase is held at its U_mb voidage above
    U_mb, where the gas in excess of U_mb forms bubbles.
    """
    u_mf, u_mb, eps_mf = d.value("u_mf"), d.value("u_mb"), d.value("eps_mf")
    if np.all(np.asarray(u_mb) <= np.asarray(u_mf)):
        return derived(eps_mf, "eps_mf (U_mb = U_mf)", "two-phase theory: the emulsion stays "
                       "at minimum fluidisation (Toomey & Johnstone 1952)")
    u = np.clip(np.asarray(d.value("u0")), np.asarray(u_mf), np.asarray(u_mb))
    Re_t = groups.reynolds_p(d.value("d_sv"), d.value("u_t"), d.value("rho_g"), d.value("mu_g"))
    n = d.evaluate("rz_n", Re_t=Re_t, Ar=d.lazy("Ar"), d_p=d.value("d_sv"), D_t=d.value("D_t"))
    u_i = np.asarray(u_mf) / np.asarray(eps_mf) ** np.asarray(n.value)  # R-Z intercept
    over = u > u_i  # U_mb/U_mf beyond what the law can expand to (voidage 1)
    valid = np.logical_and(n.valid, ~over)
    messages = n.messages
    if np.any(over):
        messages += (f"U_mb/U_mf beyond the Richardson-Zaki expansion to voidage 1"
                     f"{_where(over)}: the dense phase is reported at voidage 1 there",)
        d.warnings.append("eps_e: " + messages[-1])
    eps = expansion.voidage_particulate(_f(np.minimum(u, u_i)), _f(u_i), n.value)
    return Quantity(_f(eps), valid if np.ndim(valid) else bool(valid), n.correlation,
                    messages,
                    method=f"richardson_zaki through (U_mf, eps_mf), n by {n.method}",
                    kind="correlation", range_known=n.range_known,
                    reference="Abrahamsen & Geldart (1980) Powder Technol. 26, 47 (homogeneous "
                    "expansion of group A powders up to U_mb); Richardson & Zaki (1954)")


@calc("u_ms", "m/s", "U_ms", "minimum slugging velocity (applies where slugging_possible)",
      applies=GAS)
def _u_ms(d: Design) -> Quantity:
    return d.evaluate("u_ms", u_mf=d.value("u_mf"), D_t=d.value("D_t"), H_mf=d.value("H_mf"))


@calc("slugging_possible", "-", "slugs?", "whether slugs can form: a bed deeper than the "
      "slug height whose bubbles reach 0.6 D_t at the surface", applies=GAS)
def _slugging_possible(d: Design) -> Quantity:
    from .calcs_bubbles import stable_surface_size

    size = stable_surface_size(d)
    deep = cls.slugging_possible(d.value("H_mf"), d.value("D_t"))
    big = np.asarray(size) >= cls.SLUG_FRACTION * np.asarray(d.value("D_t"))
    p = np.logical_and(deep, big)
    return derived(bool(p) if p.ndim == 0 else p, "bed_depth_and_bubble_size",
                   "Baeyens & Geldart (1974) slug height 1.34 D_t^0.175; Stewart & Davidson "
                   "(1967), K&L (1991) ch. 5: slugs where bubbles reach 0.6 D_t")


@calc("u_c", "m/s", "U_c", "onset of turbulent fluidisation", applies=GAS)
def _u_c(d: Design) -> Quantity:
    return d.evaluate("u_c", **_bed_args(d))


@calc("u_se", "m/s", "U_se", "onset of significant entrainment (transport)", applies=GAS)
def _u_se(d: Design) -> Quantity:
    return d.evaluate("u_se", **_bed_args(d))


@calc("regime", "-", "regime", "fluidisation regime at u0 (the one verdict every recipe "
      "follows)")
def _regime(d: Design) -> Quantity:
    from .calcs_bubbles import transport_velocity

    u0, u_mf = d.value("u0"), d.value("u_mf")
    u_t_max = transport_velocity(d)  # U_t of the coarsest class
    unknown = () if np.all(np.isfinite(u_t_max)) else (
        "U_t of the coarsest class could not be computed (drag crisis): transport not checked",)
    if d.unit.is_liquid:
        r = cls.regime(u0, u_mf, u_mb=None if unknown else u_t_max,
                       u_t=None if unknown else u_t_max)
        return derived(r, "regime_boundaries", "Holdich (2002) ch. 7: liquid beds fluidise "
                       "particulately up to the terminal velocity", valid=not unknown)
    u_mb, u_ms, u_c = d.value("u_mb"), d.value("u_ms"), d.value("u_c")
    big = np.finfo(float).max
    # slugs need a deep bed and big bubbles: asked only where u0 could slug
    window = ((np.asarray(u0) >= np.asarray(u_ms)) & (np.asarray(u0) < np.asarray(u_c))
              & (np.asarray(u0) > np.asarray(u_mb)))
    if np.any(window):
        possible = np.asarray(d.value("slugging_possible"))
        u_ms_eff = _f(np.where(possible, u_ms, big))
    else:
        u_ms_eff = big
    # transport: above U_t of every class *and* above the transport velocity U_tr (a fine
    # powder's dense bed holds together well above the terminal velocity of single
    # particles, Bi & Grace 1995; u_tr/bi_grace is U_se)
    r = cls.regime(u0, u_mf, u_mb=u_mb, u_ms=u_ms_eff, u_c=u_c, u_se=d.value("u_tr"),
                   u_t=None if unknown else u_t_max)
    q = derived(r, "regime_boundaries", _REGIME_REF, valid=not unknown)
    if unknown:
        d.warnings.append("regime: " + unknown[0])
        q = replace(q, messages=unknown)
    return q
