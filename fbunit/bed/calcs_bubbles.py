"""Design recipes: bubbles and the two-phase bed (gas beds only).

The bubble diameter ``d_b`` is evaluated at mid-height of the settled bed
(z = H_mf/2), the usual representative size for a bed-average two-phase model
(Kunii & Levenspiel 1991, ch. 6); ``d_b_surface`` at z = H_mf feeds the freeboard.
The initial size follows the distributor kind unless a ``d_b0`` method is chosen; above a
perforated plate or tuyeres it switches to the porous-plate form where the bubbles it
gives are wider than the orifice pitch (K&L 1991, ch. 5: neighbouring bubbles merge).

Domains.  The bubbling-bed model holds in the "bubbling" and "slugging" regimes only
(:mod:`.calcs_regime`).  Below U_mb (a fixed bed, a Geldart A bed expanding homogeneously,
a group B bed at exactly U_mf) there are no bubbles: the bubble sizes and velocities do not
apply, the bubble fraction and the bypass are 0 and the bed height is that of the dense
phase.  In the turbulent, fast and transport regimes bubbles lose their identity and the
whole bubbling-bed model does not apply.

Bubble size.  A growth law (Mori-Wen, Darton, Werther) gives the size a bubble would reach;
the design holds it at

* the maximum stable size d_b,max = 2 u_t(2.7 d_p)^2/g (Davidson & Harrison 1963; the
  criterion K&L 1991 ch. 6 and Geldart 1992 use for group A powders, where it is a few cm:
  bubbles larger than that split), and
* the wall: 0.6 D_t in a freely bubbling bed (K&L 1991 ch. 5, after Stewart & Davidson 1967:
  a bubble wider than that is a slug), D_t in a slugging bed.

u_b, delta, H_f, the bypass, TDH and the conversion all use the held size.

The gas in excess of minimum *bubbling* forms the bubbles: u0 - U_mb, which is the usual
u0 - U_mf for group B and D powders (U_mb = U_mf) and, for group A, makes the bubble phase
vanish continuously at U_mb, where the homogeneously expanded dense phase begins to bubble
(Abrahamsen & Geldart 1980).  Exchange, clouds and the reaction keep U_mf (the gas that
percolates the emulsion).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._types import FloatOrArray
from .._validate import POINTS, checked
from ..correlations import davidson, kl_conversion
from ..correlations.bubble_velocity import u_br_davidson_harrison, u_slug
from ..correlations.classification import REGIMES, SLUG_FRACTION
from ..errors import ConvergenceError, FbunitError, InputError, NotApplicable
from ..registry import Quantity
from .calcs_core import GAS, u_t_method
from .design import Design, calc, derived, kept, partly
from .design import float_or_array as _f

#: Default initial-bubble method by distributor kind (K&L 1991 eqs. 5.19, 5.15).
_D_B0_DEFAULT = {
    "perforated": "kunii_levenspiel_perforated",
    "tuyere": "kunii_levenspiel_perforated",
    "porous": "kunii_levenspiel_porous",
    "none": "kunii_levenspiel_porous",
}
#: The porous-plate form a perforated-plate method switches to (same authors' constants).
_POROUS_FORM = {
    "kunii_levenspiel_perforated": "kunii_levenspiel_porous",
    "mori_wen_perforated": "mori_wen_porous",
}

#: Regimes in which the bubbling-bed model holds.
BUBBLING = ("bubbling", "slugging")
#: Regimes without bubbles, where the bubble fraction and the bypass are 0.
NO_BUBBLES = ("fixed", "particulate")

#: Every regime name :func:`fbunit.correlations.classification.regime` gives, sorted: a
#: design's regimes as indices into it (:func:`regime_codes`) compare as integers, ten to
#: twenty times faster than numpy strings.
REGIME_NAMES: tuple[str, ...] = tuple(sorted(REGIMES))


@kept
def regime_codes(d: Design) -> Any:
    """The design's regime at each point as an index into :data:`REGIME_NAMES`."""
    reg = np.asarray(d.value("regime"))
    names = np.asarray(REGIME_NAMES)
    codes = np.searchsorted(names, reg)
    if not np.all(names[np.minimum(codes, len(names) - 1)] == reg):
        raise FbunitError(f"regime: a name outside {REGIME_NAMES}: {set(np.ravel(reg))}")
    return codes


def in_regimes(d: Design, names: tuple[str, ...]) -> Any:
    """Where the design's regime is one of ``names`` (a bool array, or a bool)."""
    codes = regime_codes(d)
    out = np.zeros(np.shape(codes), dtype=bool)
    for n in names:
        out |= codes == REGIME_NAMES.index(n)
    return _mask(out)

_STABLE_REF = ("maximum stable bubble 2 u_t(2.7 d_p)^2/g: Davidson & Harrison (1963); "
               "Geldart (1992) Gas Fluidization Technology; K&L (1991) ch. 6")
_WALL_REF = ("wall: 0.6 D_t, beyond which a bubble is a slug (K&L 1991 ch. 5; Stewart & "
             "Davidson 1967); D_t in a slugging bed")


def has_orifices(d: Design) -> bool:
    """A gas bed over a plate with orifices (perforated plate or tuyeres)."""
    return not d.unit.is_liquid and d.unit.distributor in ("perforated", "tuyere")


# --- where the bubbling-bed model holds ---------------------------------------------------------



def _mask(x: Any) -> Any:
    a = np.asarray(x, dtype=bool)
    return bool(a) if a.ndim == 0 else a


#: Why the bubbling-bed model does not apply, per regime.
_REGIME_PHRASES = {
    "fixed": "fixed bed (u0 < U_mf): the gas percolates the packed solids, no bubbles form",
    "particulate": ("no gas in excess of minimum bubbling (u0 <= U_mb): the bed is "
                    "fluidised without bubbles"),
    "turbulent": ("turbulent regime (u0 >= U_c): bubbles break up and lose their "
                  "identity, the bubbling-bed model does not apply"),
    "fast": ("fast fluidisation (u0 >= U_se): the solids are entrained and must be "
             "returned, the bubbling-bed model does not apply"),
    "transport": ("u0 exceeds the terminal velocity of every size class and U_se: the "
                  "whole inventory is carried out (transport), there is no bed"),
}


def regime_reason(d: Design, regimes: Any) -> str:
    """Why the bubbling-bed model does not apply, for the regimes named (one phrase each)."""
    names = [r for r in _REGIME_PHRASES if np.any(np.asarray(regimes) == r)]
    if d.unit.shape == () and names:
        u0 = d.value("u0")
        extra = {
            "fixed": f" (u0 = {u0:.4g} m/s, U_mf = {d.value('u_mf'):.4g} m/s)",
            "particulate": f" (u0 = {u0:.4g} m/s, U_mb = {d.value('u_mb'):.4g} m/s)",
            "turbulent": f" (u0 = {u0:.4g} m/s, U_c = {d.value('u_c'):.4g} m/s)",
            "fast": f" (u0 = {u0:.4g} m/s, U_se = {d.value('u_se'):.4g} m/s)",
            "transport": f" (u0 = {u0:.4g} m/s, largest U_t,i = {_u_t_max(d):.4g} m/s)"
            + ("" if d.unit.is_liquid else f", U_se = {d.value('u_se'):.4g} m/s"),
        }
        return "; ".join(_REGIME_PHRASES[n] + extra[n] for n in names)
    return "; ".join(_REGIME_PHRASES[n] for n in names)


def regime_reason_at(regimes: Any) -> Any:
    """Per point of an array design, the phrase of :func:`regime_reason` for that point's
    own regime ("" where it bubbles); None for a single state."""
    reg = np.asarray(regimes)
    if reg.ndim == 0:
        return None
    flat = reg.ravel()
    out = np.full(flat.size, "", dtype=object)
    for r, phrase in _REGIME_PHRASES.items():  # one comparison per regime, not a loop
        out[flat == r] = phrase
    return out


@kept
def _u_t_max(d: Design) -> FloatOrArray:
    """Terminal velocity of the coarsest size class [m/s]."""
    return _f(np.max(np.asarray(d.value("u_t_classes")), axis=0))


@kept
def transport_velocity(d: Design) -> FloatOrArray:
    """Where the regime turns to transport [m/s]: above U_t of every size class and, for a
    gas bed, above U_se.  Infinite where U_t cannot be computed (a sphere whose terminal
    Reynolds number falls in the drag crisis): the regime says so in its messages."""
    if not d.unit.is_liquid:
        u_se = d.value("u_se")
        if not np.any(np.asarray(d.value("u0")) > np.asarray(u_se)):
            return u_se  # below U_se nothing is transported, whatever U_t (not computed)
    try:
        u_t = _u_t_max(d)
    except ConvergenceError:
        return np.inf
    return u_t if d.unit.is_liquid else _f(np.maximum(u_t, u_se))


@kept
def bubbles_where(d: Design) -> Any:
    """Where the bed bubbles (bool, or bool array over the states); raises
    :class:`~fbunit.errors.NotApplicable` with the reason where it bubbles nowhere."""
    ok = np.asarray(in_regimes(d, BUBBLING))
    if not ok.any():
        reg = np.asarray(d.value("regime"))
        raise NotApplicable(regime_reason(d, reg), reason_at=regime_reason_at(reg))
    return _mask(ok)


def _bubble_gas(d: Design, ok: Any) -> tuple[FloatOrArray, FloatOrArray]:
    """``(u0, U_mb)`` for the bubble laws: u0 where ``ok``, a stand-in 2 U_mb elsewhere (so
    the values the design hides stay finite)."""
    u0, u_e = d.value("u0"), d.value("u_mb")
    if ok is True:
        return u0, u_e
    return _f(np.where(ok, u0, 2.0 * np.asarray(u_e))), u_e


@kept
def _bubbles_form(d: Design) -> Any:
    """Where bubbles leave the distributor: gas in excess of U_mb, below transport (a bool
    or bool array; the regime is not read, it depends on this)."""
    u0 = np.asarray(d.value("u0"))
    return _mask((u0 > np.asarray(d.value("u_mb"))) & (u0 <= np.asarray(transport_velocity(d))))


@kept
def _form_regimes(d: Design) -> Any:
    """Per point, why no bubbles form there: "fixed", "particulate", "transport", or
    "bubbling" where they do (:func:`_bubbles_form`)."""
    ok = _bubbles_form(d)
    u0 = np.asarray(d.value("u0"))
    why = np.full(np.shape(u0), "bubbling", dtype="<U11")
    for n, m in (("transport", u0 > np.asarray(transport_velocity(d))),
                 ("particulate", (u0 <= np.asarray(d.value("u_mb")))
                  & (u0 >= np.asarray(d.value("u_mf")))),
                 ("fixed", u0 < np.asarray(d.value("u_mf")))):
        why = np.where(~np.asarray(ok) & m, n, why)
    return why


def _not_forming(d: Design) -> NotApplicable:
    reg = _form_regimes(d)
    return NotApplicable(regime_reason(d, reg), reason_at=regime_reason_at(reg))


# --- bubble sizes -----------------------------------------------------------------------------


@calc("d_b0", "m", "d_b0", "initial bubble diameter at the distributor", applies=GAS)
def _d_b0(d: Design) -> Any:
    ok = _bubbles_form(d)
    if not np.any(ok):
        raise _not_forming(d)
    u0, u_e = _bubble_gas(d, ok)
    method = d.methods.get("d_b0", _D_B0_DEFAULT[d.unit.distributor])
    q = d.evaluate("d_b0", method, _where=ok, u0=u0, u_mf=u_e,
                   N_or=d.lazy("N_or") if has_orifices(d) else None)
    porous = _POROUS_FORM.get(q.method)
    if porous is not None:  # K&L: bubbles wider than the pitch merge into the porous form
        wide = np.asarray(q.value) > np.asarray(d.value("pitch"))
        if np.any(wide & np.asarray(ok)):
            p = d.evaluate("d_b0", porous, _where=ok, u0=u0, u_mf=u_e)
            if np.all(wide):
                q = Quantity(p.value, p.valid, p.correlation, p.messages,
                             range_known=p.range_known,
                             method=f"{porous} (d_b0 > pitch)", kind="correlation",
                             reference=p.reference + "; K&L (1991) ch. 5: porous form where "
                             "the perforated-plate bubbles are wider than the pitch")
            else:
                q = Quantity(_f(np.where(wide, p.value, q.value)),
                             np.where(wide, p.valid, q.valid), q.correlation, q.messages,
                             method=f"{q.method}, {porous} where d_b0 > pitch",
                             kind="correlation", range_known=q.range_known,
                             reference=q.reference + "; " + p.reference)
    reg = _form_regimes(d)
    if np.all(ok):  # bubbles form everywhere: no reasons to compose
        return q
    return partly(q, ok, regime_reason(d, reg), regime_reason_at(reg))


def _growth(d: Design, z: Any, ok: Any) -> Quantity:
    """The growth law's bubble size at height ``z``, where ``ok`` (stand-ins elsewhere)."""
    u0, u_e = _bubble_gas(d, ok)
    A_0 = (lambda: 1.0 / d.value("N_or")) if has_orifices(d) else 0.0
    return d.evaluate("d_b", _where=ok, z=z, u0=u0, u_mf=u_e, D_t=d.value("D_t"),
                      d_b0=d.lazy("d_b0"), A_0=A_0)


_NO_STABLE = ("the stable bubble size could not be computed (U_t of 2.7 d_p in the drag "
              "crisis): the bubbles are held at the wall only")


@kept
def _stable_size(d: Design) -> tuple[Any, tuple[str, ...]]:
    """d_b,max [m] and, when it cannot be computed (drag crisis), inf and the message."""
    try:
        return np.asarray(d.value("d_b_max")), ()
    except ConvergenceError:
        return np.asarray(np.inf), (_NO_STABLE,)


def stable_surface_size(d: Design) -> Any:
    """Bubble size reached at the bed surface, held at the stable size but not at the wall
    (what decides whether the bed can slug) [m]; 0 where no bubbles form."""
    ok = _bubbles_form(d)
    if not np.any(ok):
        return 0.0
    g = _growth(d, d.value("H_mf"), ok)
    size = np.minimum(np.asarray(g.value), _stable_size(d)[0])
    return _f(np.where(ok, size, 0.0))


def _d_b_at(d: Design, z: Any) -> Quantity:
    """Bubble diameter at height z: the growth law held at the stable size and the wall."""
    ok = bubbles_where(d)
    g = _growth(d, z, ok)
    d_max, no_stable = _stable_size(d)
    if no_stable:
        g = Quantity(g.value, False, g.correlation, g.messages + no_stable, method=g.method,
                     kind="correlation", reference=g.reference, range_known=g.range_known)
    D_t = np.asarray(d.value("D_t"))
    slug = np.asarray(in_regimes(d, ("slugging",)))
    wall = np.where(slug, 1.0, SLUG_FRACTION) * D_t
    cap = np.minimum(d_max, wall)
    grown = np.asarray(g.value)
    held = grown > cap
    if np.any(held & np.asarray(ok)):
        by_stable = d_max <= wall
        where = np.broadcast_to(np.asarray(ok), np.shape(held))
        what = set()
        if np.any(held & by_stable & where):
            what.add("d_b,max (stable size)")
        if np.any(held & ~by_stable & where):
            what.add("D_t (slug)" if np.any(slug) else f"{SLUG_FRACTION:g} D_t (wall)")
        label = f"{g.method}, held at " + " and ".join(sorted(what))
        refs = [_STABLE_REF] if any("stable" in w for w in what) else []
        refs += [_WALL_REF] if any("D_t" in w for w in what) else []
        g = Quantity(_f(np.minimum(grown, cap)), g.valid, g.correlation, g.messages,
                     method=label, kind="correlation", range_known=g.range_known,
                     reference="; ".join([g.reference, *refs]))
    reg = d.value("regime")
    if np.all(ok):
        return g
    return partly(g, ok, regime_reason(d, reg), regime_reason_at(reg))


@calc("d_b", "m", "d_b", "bubble diameter at mid-height (z = H_mf/2), held at the stable "
      "size and the wall", applies=GAS)
def _d_b(d: Design) -> Any:
    return _d_b_at(d, d.value("H_mf") / 2.0)


@calc("d_b_surface", "m", "d_b,s", "bubble diameter at the bed surface (z = H_mf)", applies=GAS)
def _d_b_surface(d: Design) -> Any:
    return _d_b_at(d, d.value("H_mf"))


@calc("d_b_max", "m", "d_b,max", "maximum stable bubble size", applies=GAS)
def _d_b_max(d: Design) -> Any:
    def u_t_27() -> Any:  # terminal velocity of particles 2.7 times the mean size
        return d.evaluate(
            "u_t",
            u_t_method(d),
            d_p=2.7 * d.value("d_sv"),
            rho_p=d.solids.rho_p,
            rho_g=d.value("rho_g"),
            mu_g=d.value("mu_g"),
            phi_s=d.solids.phi_s,
        ).value

    def u0() -> Any:  # only the coalesced-bubble method reads the gas flow
        ok = _bubbles_form(d)
        if not np.any(ok):
            raise _not_forming(d)
        return _bubble_gas(d, ok)[0]

    return d.evaluate(
        "d_b_max", u_t=u_t_27, u0=u0, u_mf=d.lazy("u_mb"), D_t=d.value("D_t")
    )


# --- bubble velocities ------------------------------------------------------------------------


@calc("u_br", "m/s", "u_br", "rise velocity of a single bubble, 0.711 (g d_b)^0.5", applies=GAS)
def _u_br(d: Design) -> Any:
    return d.evaluate("u_br", d_b=d.value("d_b"), D_t=d.value("D_t"))


@calc("u_b", "m/s", "u_b", "bubble velocity in the bubbling bed (slug velocity in a slugging "
      "bed)", applies=GAS)
def _u_b(d: Design) -> Any:
    ok = bubbles_where(d)
    u0, u_e = _bubble_gas(d, ok)
    D_t = d.value("D_t")
    q = d.evaluate("u_b", _where=ok, u0=u0, u_mf=u_e, d_b=d.value("d_b"), D_t=D_t)
    q = _u_b_geldart_a(d, q, ok, u0, u_e, D_t)
    slug = np.asarray(in_regimes(d, ("slugging",)))
    if np.any(slug):  # Stewart & Davidson (1967), K&L eq. (5.22): u0 - u_mf + 0.35 (g D_t)^0.5
        u_s = np.asarray(u0) - np.asarray(u_e) + np.asarray(u_slug(D_t))
        ref = ("Stewart & Davidson (1967); K&L (1991) eq. (5.22): slugs rise at "
               "u0-U_mf+0.35(gD_t)^0.5")
        if np.all(slug):
            q = derived(_f(u_s), "slug_velocity", ref, kind="correlation")
        else:
            q = Quantity(_f(np.where(slug, u_s, q.value)), q.valid, q.correlation, q.messages,
                         method=f"{q.method}; slug_velocity where slugging", kind="correlation",
                         reference=q.reference + "; " + ref, range_known=q.range_known)
    return q


def _u_b_geldart_a(d: Design, q: Quantity, ok: Any, u0: Any, u_e: Any, D_t: Any) -> Quantity:
    """Where the user chose no u_b law and the powder is Geldart A: K&L eq. (6.11).

    Davidson's u_br + u0 - U_mf is far too slow for the small, fast-splitting bubbles of a
    group A bed (K&L 1991, sec. 6.2, Fig. 6.6: measured bubble velocities in A beds lie well
    above it and rise with D_t); with it, delta and H_f of an FCC bed come out two or three
    times too large.  D_t above 1 m is taken as 1 m, as K&L prescribe for eq. (6.11).
    """
    if "u_b" in d.methods:
        return q
    a = np.asarray(d.value("geldart_group")) == "A"
    if not np.any(a):
        return q
    D_e = np.minimum(np.asarray(D_t, dtype=float), 1.0)
    where = a if ok is True else (np.asarray(ok) & a)
    qa = d.evaluate("u_b", "kunii_levenspiel_a", _where=where, u0=u0, u_mf=u_e,
                    d_b=d.value("d_b"), D_t=_f(D_e))
    label = "kunii_levenspiel_a (Geldart A; D_t taken as min(D_t, 1 m))"
    if np.all(a):
        return Quantity(qa.value, qa.valid, qa.correlation, qa.messages, method=label,
                        kind="correlation", reference=qa.reference, range_known=qa.range_known)
    return Quantity(_f(np.where(a, qa.value, q.value)), np.where(a, qa.valid, q.valid),
                    q.correlation, q.messages + qa.messages,
                    method=f"{label} where Geldart A, else {q.method}", kind="correlation",
                    reference=qa.reference + "; " + q.reference, range_known=q.range_known)


@calc("bubble_type", "-", "type", "fast (clouded) or slow bubble (Davidson-Harrison)",
      applies=GAS)
def _bubble_type(d: Design) -> Any:
    t = davidson.bubble_type(d.value("u_b"), d.value("u_mf"), d.value("eps_mf"))
    return (t, "davidson_harrison", "Holdich (2002) section 7.5, crossover U_b = U_mf/eps_mf")


@calc("cloud_ratio", "-", "R_c/R_b", "cloud-to-bubble radius ratio, eq. (7.10); 1 for slow "
      "bubbles (no cloud)", applies=GAS)
def _cloud_ratio(d: Design) -> Any:
    U_b = d.value("u_b")
    U = davidson.interstitial_velocity(d.value("u_mf"), d.value("eps_mf"))
    fast = np.asarray(U_b) > np.asarray(U)
    R_b = 0.5 * np.asarray(d.value("d_b"))
    A = davidson.cloud_radius(R_b, np.where(fast, U_b, 2.0 * U + 1.0), U)
    ratio = np.where(fast, np.asarray(A) / R_b, 1.0)
    return (_f(ratio), "davidson_harrison", "Holdich (2002) eq. (7.10)")


# --- the two-phase bed --------------------------------------------------------------------------


def _own(d: Design, value_where_bubbling: Any, fill: float, label: str, ok: Any) -> Any:
    """A quantity with its own answer ``fill`` where the bed has no bubbles."""
    reg = np.asarray(d.value("regime"))
    quiet = np.asarray(in_regimes(d, NO_BUBBLES))
    applies = np.asarray(ok) | quiet
    if not applies.any():
        raise NotApplicable(regime_reason(d, reg), reason_at=regime_reason_at(reg))
    if np.all(quiet):
        return derived(fill, label, "no bubbles below U_mb: all the gas passes the dense phase")
    q = value_where_bubbling()
    q = Quantity(_f(np.where(quiet, fill, q.value)), np.where(quiet, True, q.valid),
                 q.correlation, q.messages, q.unit, q.method, q.reference, q.kind,
                 range_known=q.range_known)
    if applies.all():
        return q
    shown = np.where(applies, "bubbling", reg)
    return partly(q, applies, regime_reason(d, shown), regime_reason_at(shown))


def _ok_or_none(d: Design) -> Any:
    try:
        return bubbles_where(d)
    except NotApplicable:
        return False


@calc("delta", "-", "delta", "bubble fraction of the bed (0 where there are no bubbles)",
      applies=GAS, own_domain=True)
def _delta(d: Design) -> Any:
    ok = _ok_or_none(d)

    def bubbling() -> Quantity:
        u0, u_e = _bubble_gas(d, ok)
        return d.evaluate("delta", _where=ok, u0=u0, u_mf=u_e, u_b=d.value("u_b"),
                          eps_mf=d.lazy("eps_mf"))

    return _own(d, bubbling, 0.0, "no bubbles", ok)


@calc("eps_e", "-", "eps_e", "voidage of the dense (emulsion) phase: eps_mf, above it for a "
      "Geldart A bed expanding between U_mf and U_mb", applies=GAS)
def _eps_e(d: Design) -> Any:
    from .calcs_regime import dense_phase_voidage

    return dense_phase_voidage(d)


@calc("H_f", "m", "H_f", "expanded bed height: dense phase H_mf (1-eps_mf)/(1-eps_e), over "
      "1 - delta where the bed bubbles", applies=GAS)
def _H_f(d: Design) -> Any:
    eps_mf, eps_e = d.value("eps_mf"), d.value("eps_e")
    H_e = d.value("H_mf") * (1.0 - eps_mf) / (1.0 - np.asarray(eps_e))
    return derived(_f(H_e / (1.0 - np.asarray(d.value("delta")))), "two_phase_volume_balance",
                   "Holdich (2002) section 7.5; Toomey & Johnstone (1952)", kind="balance")


@calc("eps_f", "-", "eps_f", "mean voidage of the expanded bed", applies=GAS)
def _eps_f(d: Design) -> Any:
    delta = d.value("delta")
    return 1.0 - (1.0 - np.asarray(d.value("eps_e"))) * (1.0 - np.asarray(delta))


@calc("bypass_fraction", "-", "f_bypass", "fraction of the gas passing the bed as bubbles "
      "(0 where there are no bubbles)", applies=GAS, own_domain=True)
def _bypass(d: Design) -> Any:
    ok = _ok_or_none(d)

    def bubbling() -> Quantity:
        u0, u_e = _bubble_gas(d, ok)
        return d.evaluate("bypass_fraction", _where=ok, u0=u0, u_mf=u_e, u_b=d.lazy("u_b"),
                          delta=d.lazy("delta"))

    return _own(d, bubbling, 0.0, "no bubbles", ok)


def _reacts(d: Design) -> bool:
    return GAS(d) and d.unit.k_r is not None


_KL_CONV = "Kunii & Levenspiel (1991) ch. 12, first-order reaction in a bubbling bed"


def _k_r(d: Design) -> FloatOrArray:
    k_r = d.unit.k_r
    if k_r is None:  # pragma: no cover - every recipe that calls this applies only with k_r
        raise InputError("the conversion needs k_r [1/s], the first-order rate constant")
    return k_r


def _kl_conversion(d: Design, where: Any = True) -> Any:
    """K&L's conversion where ``where`` (the model holds); stand-in inputs elsewhere (a bed
    whose bubbles rise at 10 u_f, delta 0.1), whose numbers the design hides."""
    u_f = np.asarray(d.value("u_mf")) / np.asarray(d.value("eps_mf"))
    d_b = np.where(where, d.value("d_b"), (10.0 * u_f / u_br_davidson_harrison(1.0)) ** 2)
    u_b = np.where(where, d.value("u_b"), 10.0 * u_f)
    delta = np.where(where, d.value("delta"), 0.1)
    return kl_conversion.conversion_first_order(
        _k_r(d),
        u0=d.value("u0"),
        u_mf=d.value("u_mf"),
        d_b=_f(d_b),
        D_g=d.unit.D_g,
        eps_mf=d.value("eps_mf"),
        H_m=d.value("H_mf"),
        eps_m=d.value("eps_mf"),
        u_b=_f(u_b),
        delta=_f(delta),
    )


@calc("K_bc", "1/s", "K_bc", "bubble-cloud gas interchange coefficient", applies=_reacts)
def _K_bc(d: Design) -> Any:
    return d.evaluate("K_bc", u_mf=d.value("u_mf"), d_b=d.value("d_b"), D_g=d.unit.D_g)


@calc("K_ce", "1/s", "K_ce", "cloud-emulsion gas interchange coefficient", applies=_reacts)
def _K_ce(d: Design) -> Any:
    return d.evaluate("K_ce", d_b=d.value("d_b"), D_g=d.unit.D_g, eps_mf=d.value("eps_mf"),
                      u_br=d.value("u_br"))


@calc("conversion", "-", "X_A", "first-order conversion of the gas reactant (plug flow where "
      "there are no bubbles)", applies=_reacts, own_domain=True)
def _conversion(d: Design) -> Any:
    ok = np.asarray(_ok_or_none(d))
    reg = np.asarray(d.value("regime"))
    quiet = np.asarray(in_regimes(d, NO_BUBBLES))
    if not (ok | quiet).any():
        raise NotApplicable(regime_reason(d, reg))
    plug = d.value("conversion_plug_flow")
    if np.all(quiet):
        return derived(plug, "plug_flow (no bubbles)", _KL_CONV, kind="balance")
    kl, why = kl_conversion.kl_model_applies(d.value("u_br"), d.value("u_mf"), d.value("eps_mf"),
                                        d.value("delta"))
    model = ok & np.asarray(kl)
    applies = model | quiet
    reasons = [regime_reason(d, np.where(ok | quiet, "bubbling", reg))]
    if np.any(ok & ~np.asarray(kl)):
        reasons.append(why)
    reason = "; ".join(r for r in reasons if r)
    if not applies.any():
        raise NotApplicable(reason)
    X = _kl_conversion(d, model).X
    q = derived(_f(np.where(quiet, plug, X)), "kunii_levenspiel_bubbling_bed", _KL_CONV)
    return partly(q, applies, reason)


@calc("conversion_plug_flow", "-", "X_plug", "conversion of the same solids in plug flow, "
      "the bound the bubbling bed falls short of", applies=_reacts)
def _conversion_plug(d: Design) -> Any:
    k_tau = _k_r(d) * d.value("H_mf") * (1.0 - d.value("eps_mf")) / d.value("u0")
    return (1.0 - np.exp(-k_tau), "plug_flow", _KL_CONV)


@checked(overrides={"n": POINTS})
def bubble_profile(design: Design, n: int = 50) -> Any:
    """Bubble diameter, rise and bubble velocity against height (single-state designs).

    The diameter is held at the stable size and the wall as the design's ``d_b`` is.

    Parameters
    ----------
    design : Design
        A design of a gas bed.
    n : int
        Number of heights from the distributor to the settled bed surface [-]

    Returns
    -------
    DataFrame
        Columns ``z [m]``, ``d_b [m]``, ``u_br [m/s]``, ``u_b [m/s]``.

    Raises
    ------
    NotApplicable
        Where the bed does not bubble (fixed, particulate, turbulent, transport).
    """
    import pandas as pd

    z = np.linspace(0.0, design.value("H_mf"), n)
    d_b = np.asarray(_d_b_at(design, z).value) * np.ones_like(z)
    u_br = design.evaluate("u_br", d_b=d_b, D_t=design.value("D_t")).value
    u_b = design.evaluate(
        "u_b", u0=design.value("u0"), u_mf=design.value("u_mb"), d_b=d_b,
        D_t=design.value("D_t"),
    ).value
    if design.value("regime") == "slugging":
        u_b = np.full_like(z, design.value("u_b"))
    return pd.DataFrame({"z [m]": z, "d_b [m]": d_b, "u_br [m/s]": u_br, "u_b [m/s]": u_b})
