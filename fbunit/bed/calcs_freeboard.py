"""Design recipes: freeboard (TDH, vessel height, elutriation by size class) and the
distributor (pressure drop, orifices), for gas beds.

The elutriation rate of class i is E_i = K*_i A_t x_i (Kunii & Levenspiel 1991,
ch. 14), with the bed composition x_i taken equal to the solids' size
distribution: that is the batch (fresh-bed) rate.  The design has no solids feed,
so the steady state of a continuously fed bed (feed, overflow, elutriation) is
computed where there is one, by the flowsheet's ``FluidisedBed`` through the one
balance, :func:`fbunit.models.solids_balance.steady_state_split`.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from ..correlations import distributor as dist
from ..correlations import freeboard as fb
from ..correlations.elutriation_constants import elutriation_rate
from ..errors import NotApplicable
from .calcs_bubbles import has_orifices
from .calcs_core import GAS, _per_class, u_t_method
from .calcs_surfaces import tuyere_geometry, tuyeres_given
from .design import Design, calc, derived, partly
from .design import float_or_array as _f

_KL = "Kunii & Levenspiel (1991) Fluidization Engineering, 2nd ed."


def _has_plate(d: Design) -> bool:
    return not d.unit.is_liquid and d.unit.distributor != "none"


# --- freeboard ---------------------------------------------------------------------------------


@calc("tdh", "m", "TDH", "transport disengaging height", applies=GAS)
def _tdh(d: Design) -> Any:
    return d.evaluate("tdh", d_b=d.lazy("d_b_surface"), u0=d.value("u0"), D_t=d.value("D_t"))


@calc("H_vessel", "m", "H_vessel", "vessel height above the distributor: H_f + TDH", applies=GAS)
def _H_vessel(d: Design) -> Any:
    return (fb.vessel_height(d.value("H_f"), d.value("tdh")), "H_f + TDH", _KL + " ch. 7")


@calc("K_star", "kg/(m^2 s)", "K*_i", "elutriation rate constant of each size class",
      applies=GAS, per_class=True)
def _K_star(d: Design) -> Any:
    return d.evaluate(
        "elutriation",
        d_p=_per_class(d, d.solids.d_classes),
        u_t=d.value("u_t_classes"),
        u0=d.value("u0"),
        rho_p=d.solids.rho_p,
        rho_g=d.value("rho_g"),
        mu_g=d.value("mu_g"),
        u_mf=d.value("u_mf"),
    )


@calc("elutriation_classes", "kg/s", "E_i", "elutriation rate of each size class "
      "(bed composition = feed PSD)", applies=GAS, per_class=True)
def _elutriation_classes(d: Design) -> Any:
    x = _per_class(d, d.solids.mass_fractions)
    return (elutriation_rate(d.value("K_star"), d.value("A_t"), x), "K*_i A_t x_i",
            _KL + " ch. 14")


@calc("elutriation_rate", "kg/s", "E", "total elutriation rate (fresh bed)", applies=GAS)
def _elutriation_rate(d: Design) -> Any:
    e = np.sum(np.asarray(d.value("elutriation_classes")), axis=0)
    return (float(e) if np.ndim(e) == 0 else e, "sum of E_i", _KL + " ch. 14")


#: Share of the inventory carried out (U_t,i < u0) above which the design warns [-].
CARRYOVER_WARN_SHARE = 0.10


@calc("t_empty", "s", "t_empty", "time to elutriate the share of the inventory whose U_t is "
      "below u0, at the fresh-bed rate (no feed, no return)", applies=GAS)
def _t_empty(d: Design) -> Any:
    share = np.asarray(d.value("carryover_fraction"))
    if not np.any(share > 0.0):
        raise NotApplicable("nothing is carried out: every size class has its terminal "
                            "velocity above u0 (only the fines the elutriation constants give "
                            "leave)")
    u_t = np.asarray(d.value("u_t_classes"))
    E = np.asarray(d.value("elutriation_classes"))
    out_rate = np.sum(np.where(u_t < np.asarray(d.value("u0")), E, 0.0), axis=0)
    t = np.asarray(d.value("W")) * share / np.where(out_rate > 0.0, out_rate, np.nan)
    big = share >= CARRYOVER_WARN_SHARE
    if np.any(big):
        if np.ndim(t) == 0:
            d.warnings.append(
                f"carryover: u0 = {d.value('u0'):.3g} m/s is above the terminal velocity of "
                f"{float(share):.0%} of the inventory; at the fresh-bed elutriation rate "
                f"({float(out_rate):.3g} kg/s) that share leaves in {_duration(float(t))}: the "
                "bed runs only with as much solids returned (cyclones) or fed"
            )
        else:
            d.warnings.append(
                f"carryover: u0 is above the terminal velocity of {np.max(share):.0%} of the "
                f"inventory at {int(big.sum())} of {big.size} points; the shortest time to "
                f"elutriate that share is {_duration(float(np.nanmin(t)))}"
            )
    q = derived(float(t) if t.ndim == 0 else t, "W x_out / sum(E_i, U_t,i < u0)",
                _KL + " ch. 14 (fresh-bed elutriation rate)", kind="balance")
    return partly(q, share > 0.0, "nothing is carried out: every size class has its terminal "
                  "velocity above u0")


def _duration(t: float) -> str:
    if not np.isfinite(t):
        return "an unbounded time"
    for unit, sec in (("h", 3600.0), ("min", 60.0)):
        if t >= 2 * sec:
            return f"{t / sec:.3g} {unit}"
    return f"{t:.3g} s"


@calc("D_freeboard", "m", "D_fb", "diameter of an expanded freeboard returning d_return",
      applies=lambda d: GAS(d) and d.unit.d_return is not None)
def _D_freeboard(d: Design) -> Any:
    u_t = d.evaluate(
        "u_t",
        u_t_method(d),
        d_p=d.unit.d_return,
        rho_p=d.solids.rho_p,
        rho_g=d.value("rho_g"),
        mu_g=d.value("mu_g"),
        phi_s=d.solids.phi_s,
    )
    D_fb = fb.freeboard_diameter(d.value("Q_g"), u_t.value)
    narrow = np.asarray(D_fb) < np.asarray(d.value("D_t"))
    if np.any(narrow):
        d.warnings.append(
            f"D_freeboard: a freeboard returning {d.unit.d_return:.3g} m particles would be "
            "narrower than the bed (their U_t is above u0): a freeboard section narrower than "
            "the bed speeds the gas up and carries more out; keep it at least D_t (the bed "
            "section already returns these particles)"
        )
    return (D_fb, "u(D_fb) = U_t(d_return)", u_t.reference, u_t.valid)


# --- distributor ------------------------------------------------------------------------------


@calc("dp_dist", "Pa", "dP_dist", "distributor pressure drop", applies=_has_plate)
def _dp_dist(d: Design) -> Any:
    if tuyeres_given(d):  # the holes' pressure drop at their velocity (K&L Example 4.2)
        dp = 0.5 * d.value("rho_g") * (d.value("u_hole") / d.value("C_d")) ** 2
        rule = d.evaluate("dp_distributor", dp_bed=d.value("dp_bed"), D_t=d.value("D_t"),
                          H_mf=d.value("H_mf"))
        if np.any(np.asarray(dp) < np.asarray(rule.value)):
            d.warnings.append(
                f"dp_dist: the tuyere holes drop {np.min(dp):.4g} Pa, less than the "
                f"{np.max(rule.value):.4g} Pa the distributor rule ({rule.method}) asks for an "
                "even gas distribution: fewer or smaller holes, or an inlet orifice in each "
                "tuyere (K&L 1991 Example 4.2)"
            )
        return (dp, "rho_g/2 (u_hole/C_d)^2", _KL + " ch. 4, Example 4.2")
    return d.evaluate("dp_distributor", dp_bed=d.value("dp_bed"), D_t=d.value("D_t"),
                      H_mf=d.value("H_mf"))


@calc("C_d", "-", "C_d", "orifice discharge coefficient", applies=has_orifices)
def _C_d(d: Design) -> Any:
    return d.evaluate("cd_orifice", D_t=d.value("D_t"), u0=d.value("u0"),
                      rho_g=d.value("rho_g"), mu_g=d.value("mu_g"), d_or=d.unit.d_or)


#: Orifice (grid-jet) velocity above which the design warns of attrition and erosion [m/s]:
#: the usual limit of about 100 m/s, and 50 m/s for fragile catalyst powders (Geldart A):
#: Karri & Werther (2003) Handbook of Fluidization, ch. 6; the jet attrition rate rises with
#: u_or^3 (Werther & Xi 1993, :mod:`fbunit.correlations.particle_attrition`).
U_OR_ATTRITION = {"A": 50.0, "other": 100.0}


@calc("u_or", "m/s", "u_or", "gas velocity through the orifices (the tuyere holes)",
      applies=has_orifices)
def _u_or(d: Design) -> Any:
    if tuyeres_given(d):
        u_or = d.value("u_hole")
        out = (u_or, "u_hole", "Q_g over the tuyere holes")
    else:
        u_or = dist.orifice_velocity(d.value("dp_dist"), d.value("rho_g"), d.value("C_d"))
        out = (u_or, "C_d (2 dP_dist/rho_g)^0.5", _KL + " ch. 4")
    group = np.asarray(d.value("geldart_group"))
    limit = np.where(group == "A", U_OR_ATTRITION["A"], U_OR_ATTRITION["other"])
    fast = np.asarray(u_or) > limit
    if np.any(fast):
        lim = float(np.min(limit[fast] if np.ndim(limit) else limit))
        d.warnings.append(
            f"u_or: the orifice (grid-jet) velocity {float(np.max(u_or)):.3g} m/s exceeds the "
            f"usual limit of about {lim:g} m/s{' for a group A catalyst' if lim < 100 else ''}"
            " (Karri & Werther 2003; jet attrition grows as u_or^3, Werther & Xi 1993): expect "
            "attrition of the bed solids and erosion at the grid; more or larger holes lower it"
        )
    return out


_NO_PLATE = ("the orifice velocity from the distributor pressure drop is not above u0: no "
             "plate with holes gives that pressure drop (the open area would exceed 1); a "
             "larger dP_dist, or a bed below transport, is needed")


def _plate_velocities(d: Design) -> tuple[Any, Any, Any]:
    """``(ok, u0, u_or)``: ``ok`` where the orifice velocity is above u0, so holes covering
    less than the plate carry the gas (True, or a bool array), and the velocities, u_or with a
    harmless stand-in (2 u0) elsewhere; "does not apply" where nowhere."""
    u0, u_or = d.value("u0"), d.value("u_or")
    ok = np.asarray(u_or) > np.asarray(u0)
    if not ok.any():
        raise NotApplicable(f"{_NO_PLATE} (u_or = {float(np.max(u_or)):.3g} m/s, "
                            f"u0 = {float(np.min(u0)):.3g} m/s)")
    if ok.all():
        return True, u0, u_or
    return ok, u0, _f(np.where(ok, u_or, 2.0 * np.asarray(u0)))


@calc("open_area", "-", "f_open", "fraction of the plate open", applies=has_orifices)
def _open_area(d: Design) -> Any:
    ok, u0, u_or = _plate_velocities(d)
    q = derived(dist.open_area_fraction(u0, u_or), "u0/u_or", _KL + " ch. 4")
    return q if ok is True else partly(q, ok, _NO_PLATE)


@calc("N_or", "1/m^2", "N_or", "orifices (tuyere holes) per m^2 of plate", applies=has_orifices)
def _N_or(d: Design) -> Any:
    if tuyeres_given(d):
        n, per, _ = tuyere_geometry(d)
        return (n * per / d.value("A_t"), "n_tuyeres holes_per_tuyere / A_t", "")
    ok, u0, u_or = _plate_velocities(d)
    q = derived(dist.orifice_density(u0, u_or, d.unit.d_or), "4 u0/(pi d_or^2 u_or)",
                _KL + " ch. 4")
    return q if ok is True else partly(q, ok, _NO_PLATE)


@calc("n_orifices", "-", "n_or", "orifices on the whole plate", applies=has_orifices)
def _n_orifices(d: Design) -> Any:
    if tuyeres_given(d):
        n_t, per, _ = tuyere_geometry(d)
        return float(n_t * per)
    n = np.ceil(np.asarray(d.value("N_or")) * d.value("A_t"))
    return float(n) if n.ndim == 0 else n


@calc("pitch", "m", "l_or", "orifice pitch, triangular layout (tuyere spacing, square "
      "layout)", applies=has_orifices)
def _pitch(d: Design) -> Any:
    if tuyeres_given(d):
        return (np.sqrt(d.value("A_t") / tuyere_geometry(d)[0]), "tuyere spacing, square layout",
                _KL + " ch. 4, Example 4.2")
    return (dist.orifice_pitch(d.value("N_or"), "triangular"), "triangular layout",
            _KL + " ch. 4")


@calc("dp_total", "Pa", "dP_total", "bed plus distributor pressure drop (blower duty)",
      applies=GAS)
def _dp_total(d: Design) -> Any:
    dp = d.value("dp_bed")
    if _has_plate(d):
        dp = dp + d.value("dp_dist")
    return dp


def _fluid_at(d: Design, T: float, P: float) -> Any:
    """The design's gas at another state, from its backend (a property surface covers the
    bed's states only, not the blower's intake)."""
    surface = getattr(d.fluid, "surface", None)
    if surface is not None:
        from ..properties import Fluid

        return Fluid(surface.spec, T=T, P=P, backend=surface.backend, **surface.options)
    return d.fluid.at(T, P)


@calc("P_plenum", "Pa", "P_plenum", "pressure in the plenum below the distributor, P + "
      "dP_total", applies=GAS)
def _P_plenum(d: Design) -> Any:
    return derived(d.value("P") + np.asarray(d.value("dp_total")), "P + dP_total",
                   kind="balance")


#: Spacing of the temperatures at which the blower's cp(T) is evaluated and interpolated
#: (linearly: error below 1e-4 of cp for air and flue gases) [K].  The nodes are fixed
#: (T_intake + j dT), so a point's power does not depend on the other points of a table.
_CP_NODE_STEP = 20.0


def _ideal_cp(intake: Any, T: Any, known: dict[int, float] | None = None) -> Any:
    """cp of the intake gas at temperatures ``T`` [K] and the intake pressure, interpolated
    between fixed nodes (a few property calls, whatever the number of points); ``known``
    keeps the nodes' cp between calls (node index -> cp)."""
    T0 = float(intake.T)
    n = int(np.ceil((float(np.max(T)) - T0) / _CP_NODE_STEP)) + 2
    nodes = T0 + _CP_NODE_STEP * np.arange(n)
    P0 = float(intake.P)
    known = {} if known is None else known
    missing = [j for j in range(n) if j not in known]
    if missing:  # a few states of the intake (not the bed's), each once, in one array call
        cp_new = np.atleast_1d(np.asarray(intake.at(nodes[missing], P0).cp, dtype=float))
        known.update(zip(missing, cp_new.tolist()))
    cp_nodes = np.array([known[j] for j in range(n)])
    return np.interp(T, nodes, cp_nodes)


@calc("blower_power", "W", "P_blower", "shaft power to take the gas from the intake state "
      "(T_intake, P_intake) to the plenum, isentropic efficiency eta_blower", applies=GAS)
def _blower(d: Design) -> Any:
    u = d.unit
    P2 = np.asarray(d.value("P_plenum"))
    ratio = P2 / u.P_intake
    intake = _fluid_at(d, u.T_intake, u.P_intake)
    R = 8.314462618 / intake.MW  # [J/(kg K)]
    cp1 = float(intake.cp)
    cp = cp1
    T2 = u.T_intake
    known: dict[int, float] = {}
    for _ in range(2):  # cp at the mean of intake and outlet temperatures (ideal gas)
        k = cp / (cp - R)
        T2 = u.T_intake * np.maximum(ratio, 1.0) ** ((k - 1.0) / k)
        cp = 0.5 * (cp1 + _ideal_cp(intake, T2, known))
    work = cp * (T2 - u.T_intake) / u.eta_blower  # [J/kg]; 0 when the intake is above P2
    P = np.asarray(d.value("m_g")) * work
    valid, messages = intake.validity("cp") if hasattr(intake, "validity") else (True, ())
    for m in messages:  # e.g. steam in a gas taken in cold would condense
        d.warnings.append(f"blower_power: at the intake ({u.T_intake:g} K, {u.P_intake:g} Pa) {m}")
    q = derived(float(P) if P.ndim == 0 else P, "isentropic/eta_blower",
                f"ideal-gas isentropic compression from {u.T_intake:g} K, {u.P_intake:g} Pa "
                f"to the plenum, cp of the {getattr(d.fluid, 'backend', '')} backend at the "
                "mean temperature, divided by the isentropic efficiency", valid, kind="balance")
    return replace(q, messages=tuple(messages)) if messages else q


