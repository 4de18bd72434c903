"""The DEM rungs of the U_mf ladder, and the Level-0 row on DEM-calibrated U_mf.

:func:`dem_rung` runs the DEM (:func:`fbunit.dem.u_mf`, ``full=True``) on the measured rows
a cohesionless soft-sphere DEM can represent (Geldart B and D,
:func:`fbunit.dem.levels.dem_rows`) and names the A and C rows it leaves out, with the
reason; its level is :func:`fbunit.dem.levels.level_of` of the coupling (``plug``: Level 2,
``2d``: Level 3).  Beside U_mf it reports the eps_mf the DEM's bed reached, against the
measured eps_mf where the data give one.

:func:`calibrated_rung` is the Level-0 row "U_mf by ``dem_calibrated``": a calibration
made by the DEM on a B powder at one gas state (air at 20 degC in the shipped data) and
carried by Ergun's equation at eps_mf,DEM to the other measured states of the same powder
(:func:`fbunit.dem.calibration.u_mf_dem_calibrated`).  In the shipped data only Huang et
al. (2023) measured one powder (silica sand, 237 um) at several states (20, 200, 400 and
600 degC): the row is the transfer from 20 degC to the three hot states, against those
measured U_mf, with Wen & Yu on the same rows beside it.  The rows of the calibration's
own state are left out of it (they are the DEM rung's own comparison).
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Iterable
from typing import Any

import numpy as np

from ..correlations import umf as umf_mod
from ..dem.levels import DemRows, dem_rows, level_of
from ..errors import FbunitError, InputError, OutOfRangeWarning

__all__ = ["dem_rung", "calibrated_rung", "reference_rows", "left_out_note", "calibrations_of"]

#: Relative difference of rho_g and mu_g within which a measured row is at the
#: calibration's own gas state [-].
SAME_GAS_RTOL = 1e-3


def _errors(pred: np.ndarray, meas: np.ndarray) -> tuple[float, float, float]:
    rel = (pred - meas) / meas * 100.0
    return float(np.mean(np.abs(rel))), float(np.max(np.abs(rel))), float(np.mean(rel))


def _label(row: Any) -> str:
    name = row["material"] if "material" in row else "row"
    return f"{name} {float(row['d_p']) * 1e6:.0f} um"


def left_out_note(data: Any, rows: DemRows) -> str:
    """The A/C rows a DEM rung leaves out, by material and size, with the reason.

    Parameters
    ----------
    data : pandas.DataFrame
        The measured table (``material``, ``d_p`` [m]) [-]
    rows : DemRows
        From :func:`fbunit.dem.levels.dem_rows` [-]

    Returns
    -------
    str
        One sentence for the ladder's note [-]

    Examples
    --------
    >>> import pandas as pd
    >>> df = pd.DataFrame(dict(material=["fcc", "sand"], d_p=[60e-6, 1e-3],
    ...                        rho_p=[1500.0, 2500.0], rho_g=[1.2, 1.2]))
    >>> left_out_note(df, dem_rows(df))
    'left out: Geldart A fcc 60 um (cohesive or homogeneously expanding, which a cohesionless soft-sphere DEM does not represent)'
    """  # noqa: E501
    if not rows.left_out:
        return "no row left out (all Geldart B/D)"
    by_group: dict[str, list[str]] = {}
    for i in rows.left_out:
        by_group.setdefault(rows.groups.get(i, "?"), []).append(_label(data.loc[i]))
    parts = [f"Geldart {g} {', '.join(names)}" for g, names in sorted(by_group.items())]
    reason = next(iter(rows.left_out.values())).split(": ", 1)[-1]
    return f"left out: {'; '.join(parts)} ({reason})"


def dem_rung(coupling: str, data: Any, inputs: list[dict[str, Any]],
             meas: np.ndarray) -> tuple[dict[str, Any], dict[int, Any]]:
    """One DEM rung of the ladder on the Geldart B/D rows: the table row and the sweeps.

    Parameters
    ----------
    coupling : str
        ``plug`` (Level 2) or ``2d`` (Level 3) [-]
    data : pandas.DataFrame
        The measured table [-]
    inputs : list of dict
        Per row of ``data`` (in order): ``d_p`` [m], ``rho_p`` [kg/m^3], ``rho_g``
        [kg/m^3], ``mu_g`` [Pa*s], ``eps_mf`` [-] or None [-]
    meas : array
        Measured U_mf per row [m/s]

    Returns
    -------
    row, sweeps : dict, dict
        The ladder row (``level`` from :func:`level_of`) and, by row label, the
        :class:`~fbunit.dem.result.SweepResult` of each row the DEM ran [-]
    """
    from ..dem import u_mf as dem_u_mf

    level = level_of(coupling)
    rows = dem_rows(data)
    pos = {lab: k for k, lab in enumerate(data.index)}
    t0 = time.perf_counter()
    sweeps: dict[int, Any] = {}
    failed = []
    for i in rows.use:
        kw = inputs[pos[i]]
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", OutOfRangeWarning)  # said in the note
                r = dem_u_mf(kw["d_p"], kw["rho_p"], kw["rho_g"], kw["mu_g"],
                             coupling=coupling, full=True)  # fmt: skip
        except FbunitError as exc:
            failed.append(f"{_label(data.loc[i])} (row {i}): {exc}")
            continue
        if r.fluidised:
            sweeps[i] = r
        else:  # its U_mf would be an extrapolation: no number, and no calibration
            failed.append(f"{_label(data.loc[i])} (row {i}): does not apply, {r.note}")
    n_run = max(len(rows.use), 1)
    row: dict[str, Any] = {"level": level, "method": f"dem_{coupling}",
                           "time_per_eval_s": (time.perf_counter() - t0) / n_run,
                           "mape_pct": None, "worst_pct": None, "bias_pct": None, "n": 0}
    note = [f"fbunit.dem.u_mf on the {len(rows.use)} Geldart B/D rows of {len(data)}",
            left_out_note(data, rows)]  # fmt: skip
    if failed:
        note.append(f"{len(failed)} row(s) failed, left out: " + "; ".join(failed))
    if sweeps:
        idx = list(sweeps)
        p = np.array([float(sweeps[i].u_mf) for i in idx])
        m = np.array([meas[pos[i]] for i in idx])
        row["mape_pct"], row["worst_pct"], row["bias_pct"] = _errors(p, m)
        row["n"] = len(idx)
        within = int(np.sum(np.abs(p / m - 1.0) <= 0.15))
        eps = np.array([float(sweeps[i].eps_mf) for i in idx])
        rep = _reported_eps(data)
        eps_meas = [rep.get(i) for i in idx]
        have = [k for k, e in enumerate(eps_meas) if e is not None]
        eps_note = (f"eps_mf,DEM {eps.min():.3f}-{eps.max():.3f} (mean {eps.mean():.3f})")
        if have:
            diff = np.array([eps[k] - float(eps_meas[k]) for k in have])  # type: ignore[arg-type]
            eps_note += (f", DEM - source's eps_mf {diff.mean():+.3f} on {len(have)} rows "
                         f"(the source gives eps_mf for {len(have)} of {len(idx)})")
        else:
            eps_note += "; measured eps_mf not given by these sources"
        note.insert(1, f"{within} of {len(idx)} within 15 % of measured; {eps_note}")
    row["note"] = "; ".join(note)
    return row, sweeps


def _reported_eps(data: Any) -> dict[Any, float]:
    """Row label -> the voidage at U_mf its source gives (:func:`eps_mf_reported`: the
    measured eps_mf, else eps_mb where the powder bubbles at U_mf)."""
    from .data import eps_mf_reported

    e = eps_mf_reported(data)
    return {i: float(x) for i, x in e.items() if not math.isnan(x)}


def reference_rows(data: Any, use: Iterable[Any]) -> dict[Any, list[Any]]:
    """Per powder measured at several gas states: its reference row -> the other rows.

    The reference is the row at the lowest temperature (air at 20 degC in the shipped
    data); a powder measured at one state only has nothing to transfer to and is not
    listed.  Rows are those of ``use`` (labels of ``data``), grouped by ``d_p`` and
    ``rho_p``.

    Parameters
    ----------
    data : pandas.DataFrame
        The measured table (``d_p``, ``rho_p``, ``T``, ``rho_g``, ``mu_g``) [-]
    use : iterable
        Row labels to consider (the Geldart B/D rows) [-]

    Returns
    -------
    dict
        Reference row label -> labels of the same powder's rows at other states [-]
    """
    groups: dict[tuple[float, float], list[Any]] = {}
    for i in use:
        r = data.loc[i]
        groups.setdefault((round(float(r["d_p"]), 12), float(r["rho_p"])), []).append(i)
    out: dict[Any, list[Any]] = {}
    for members in groups.values():
        if len(members) < 2:
            continue
        ref = min(members, key=lambda i: float(data.loc[i]["T"]))
        others = [i for i in members if not _same_gas(data.loc[i], data.loc[ref])]
        if others:
            out[ref] = others
    return out


def _same_gas(a: Any, b: Any) -> bool:
    return (math.isclose(float(a["rho_g"]), float(b["rho_g"]), rel_tol=SAME_GAS_RTOL)
            and math.isclose(float(a["mu_g"]), float(b["mu_g"]), rel_tol=SAME_GAS_RTOL))


def calibrations_of(calibration: Any) -> list[Any]:
    """Every :class:`~fbunit.dem.calibration.Calibration` in a record, a mapping of
    entries, a file, or a list of these [-]."""
    from ..dem.calibration import Calibration, read_calibration

    if calibration is None:
        return []
    if isinstance(calibration, list | tuple):
        return [c for x in calibration for c in calibrations_of(x)]
    if isinstance(calibration, Calibration):
        return [calibration]
    import json
    from collections.abc import Mapping
    from pathlib import Path

    data = calibration
    if isinstance(calibration, str | Path):
        p = Path(calibration)
        if not p.is_file():
            raise InputError(f"calibration: no calibration file at {str(p)!r}")
        data = json.loads(p.read_text())
    if not isinstance(data, Mapping):
        raise InputError("calibration must be a Calibration, a stored entry, a mapping of "
                         f"entries, a file or a list of these; got {type(data).__name__}")
    if "u_mf_dem" in data or "u_mf" in data:
        return [read_calibration(data)]
    return [read_calibration(e) for e in data.values()]


def calibrated_rung(data: Any, inputs: list[dict[str, Any]], meas: np.ndarray,
                    calibration: Any, *, timing: bool = True) -> dict[str, Any]:
    """The Level-0 row of U_mf by ``dem_calibrated``: each calibration carried to the other
    measured gas states of its powder, against the measured U_mf, Wen & Yu beside it.

    Parameters
    ----------
    data : pandas.DataFrame
        The measured table [-]
    inputs : list of dict
        Per row of ``data``: ``d_p`` [m], ``rho_p`` [kg/m^3], ``rho_g`` [kg/m^3],
        ``mu_g`` [Pa*s], ``eps_mf`` [-] or None, ``phi_s`` [-]
    meas : array
        Measured U_mf per row [m/s]
    calibration : Calibration, mapping, str, Path or list
        The DEM calibration(s) (:func:`calibrations_of`) [-]
    timing : bool
        Measure the time per evaluation [-]

    Returns
    -------
    dict
        The ladder row; ``n`` = 0 and a note saying why where no measured row is a
        calibrated powder at another gas state [-]
    """
    from ..dem.calibration import POWDER_RTOL, u_mf_dem_calibrated
    from .measure import time_per_eval

    cals = calibrations_of(calibration)
    pred, wy, m, used, labels = [], [], [], [], []
    for k, lab in enumerate(data.index):
        kw = inputs[k]
        for c in cals:
            same_powder = (math.isclose(kw["d_p"], c.d_p, rel_tol=POWDER_RTOL)
                           and math.isclose(kw["rho_p"], c.rho_p, rel_tol=POWDER_RTOL))
            if not same_powder or _same_gas(kw, {"rho_g": c.rho_g, "mu_g": c.mu_g}):
                continue
            pred.append(float(u_mf_dem_calibrated(kw["d_p"], kw["rho_p"], kw["rho_g"],
                                                   kw["mu_g"], c)))  # fmt: skip
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", OutOfRangeWarning)
                wy.append(float(umf_mod.u_mf(kw["d_p"], kw["rho_p"], kw["rho_g"], kw["mu_g"],
                                             eps_mf=kw["eps_mf"], phi_s=kw["phi_s"],
                                             method="wen_yu")))  # fmt: skip
            m.append(meas[k])
            used.append(c)
            labels.append(lab)
            break
    row: dict[str, Any] = {"level": "0", "method": "dem_calibrated", "time_per_eval_s": None,
                           "mape_pct": None, "worst_pct": None, "bias_pct": None, "n": 0}
    if not pred:
        row["note"] = (f"{len(cals)} calibration(s), but no measured row of a calibrated "
                       "powder at another gas state: nothing to check the transfer on")
        return row
    p, w, mm = np.array(pred), np.array(wy), np.array(m)
    row["mape_pct"], row["worst_pct"], row["bias_pct"] = _errors(p, mm)
    row["n"] = len(p)
    wm, ww, _ = _errors(w, mm)
    powders = sorted({f"{_label(data.loc[i])} from rho_g {c.rho_g:.4g} kg/m^3"
                      for i, c in zip(labels, used, strict=True)})  # fmt: skip
    temps = sorted({float(data.loc[i]["T"]) - 273.15 for i in labels if "T" in data.columns})
    at = f" at {', '.join(f'{t:.0f}' for t in temps)} degC" if temps else ""
    row["note"] = (f"DEM calibration ({'; '.join(powders)}) carried by Ergun (1952) at "
                   f"eps_mf,DEM to {len(p)} other measured state(s){at} (rows "
                   f"{', '.join(map(str, labels))}); wen_yu on the same rows: MAPE {wm:.1f}%, "
                   f"worst {ww:.1f}%")  # fmt: skip
    if timing:
        kw0, c0 = inputs[list(data.index).index(labels[0])], used[0]
        row["time_per_eval_s"] = time_per_eval(
            lambda: u_mf_dem_calibrated(kw0["d_p"], kw0["rho_p"], kw0["rho_g"], kw0["mu_g"], c0))
    return row
