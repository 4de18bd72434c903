"""DEM calibration fed back to the quick design: U_mf and eps_mf measured by a sweep.

A DEM sweep (:func:`fbunit.dem.sweep.run_sweep`, :func:`fbunit.dem.u_mf`) measures the
powder's U_mf and eps_mf in a packed and fluidised column.  :func:`save_calibration`
stores them in a JSON file keyed by the powder and gas (``d_p, rho_p, rho_g, mu_g``);
:func:`read_calibration` turns a file, a stored entry or a :class:`Calibration` back
into a :class:`Calibration`, and :func:`u_mf_dem_calibrated` /
:func:`eps_mf_dem_calibrated` are the pure functions a ``u_mf="dem_calibrated"``
registry method calls, so that Levels 0 and 1 run on DEM-calibrated inputs.

Transfer to other gas conditions.  The DEM measures a powder in one gas.  At another
gas density or viscosity (another temperature or pressure) the calibrated U_mf is
carried over by Ergun's equation at the DEM's own eps_mf (Ergun 1952; the same function
as ``u_mf(method="ergun")``)::

    U_mf(gas) = U_mf,DEM * Ergun(gas, eps_mf,DEM) / Ergun(gas_DEM, eps_mf,DEM)

which is the DEM's number exactly at the calibrated gas.  A different powder (``d_p`` or
``rho_p`` not those of the calibration) is refused: the packing the DEM measured belongs
to that powder.

This module imports no numba and no other module of :mod:`fbunit.dem`, so a correlation
can read a calibration without loading the DEM.  It does import
:mod:`fbunit.correlations.umf` (for Ergun), so the registry methods
``u_mf/dem_calibrated`` and ``eps_mf/dem_calibrated``
(:mod:`fbunit.correlations.umf_dem`) import it inside their bodies; a bed reads its
calibration through :mod:`fbunit.bed.calibrated` (``FluidisedBedUnit(...,
calibration=..., methods={"u_mf": "dem_calibrated", "eps_mf": "dem_calibrated"})``).

References
----------
Ergun, S. (1952) Chem. Eng. Prog. 48, 89-94.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .. import _validate as v
from .._typed import check_fields
from .._types import FloatOrArray
from ..constants import G
from ..correlations.umf import u_mf_ergun
from ..errors import InputError

__all__ = [
    "DESIGN_KEYS",
    "KEY_INPUTS",
    "Calibration",
    "calibration_key",
    "calibration_from_sweep",
    "design_inputs",
    "save_calibration",
    "load_calibration",
    "read_calibration",
    "u_mf_dem_calibrated",
    "eps_mf_dem_calibrated",
]

#: What a design must carry to be turned into a DEM scene.
DESIGN_KEYS = ("d_p", "rho_p", "rho_g", "mu_g", "u_mf", "eps_mf", "u0")
#: The inputs that identify a calibration (powder and gas).
KEY_INPUTS = ("d_p", "rho_p", "rho_g", "mu_g")
#: Relative tolerance within which a powder is "the calibrated one".
POWDER_RTOL = 1e-3


def _get(design: Any, key: str, needed: tuple[str, ...] = DESIGN_KEYS) -> float:
    if isinstance(design, Mapping):
        if key not in design:
            raise InputError(f"design lacks {key!r}; it needs {', '.join(needed)}")
        val: Any = design[key]
    else:
        if not hasattr(design, key):
            raise InputError(f"design lacks {key!r}; it needs {', '.join(needed)}")
        val = getattr(design, key)
    if hasattr(val, "value"):  # a design Quantity
        val = val.value
    try:
        x = float(val)
    except (TypeError, ValueError):
        raise InputError(f"design {key} must be a number (SI); got {val!r}") from None
    if isinstance(val, str | bool) or not math.isfinite(x):
        raise InputError(f"design {key} must be a finite number (SI); got {val!r}")
    return x


def design_inputs(design: Any) -> dict[str, float]:
    """The seven design numbers (SI floats) of a design object or mapping."""
    return {k: _get(design, k) for k in DESIGN_KEYS}


def calibration_key(inputs: Mapping[str, Any]) -> str:
    """A stable key from the powder and gas inputs (rounded to 6 significant digits)."""
    return ",".join(f"{k}={float(inputs[k]):.6g}" for k in KEY_INPUTS)


@dataclass(frozen=True)
class Calibration:
    """U_mf and eps_mf of one powder in one gas, measured by a DEM sweep.

    Parameters
    ----------
    d_p : float
        Particle diameter of the calibrated powder [m]
    rho_p : float
        Particle density [kg/m^3]
    rho_g : float
        Gas density of the sweep [kg/m^3]
    mu_g : float
        Gas viscosity of the sweep [Pa*s]
    u_mf : float
        DEM minimum fluidisation velocity [m/s]
    eps_mf : float
        DEM voidage at minimum fluidisation [-]
    u_mf_design, eps_mf_design : float or None
        The quick design's values the sweep started from [m/s], [-]
    source : str
        How the numbers were made (coupling, particles, level) [-]
    """

    d_p: float
    rho_p: float
    rho_g: float
    mu_g: float
    u_mf: float
    eps_mf: float
    u_mf_design: float | None = None
    eps_mf_design: float | None = None
    source: str = "fbunit.dem sweep"

    def __post_init__(self) -> None:
        check_fields(self)
        v.positive("d_p", self.d_p, "m")
        v.denser("rho_p", self.rho_p, "rho_g", self.rho_g)
        v.positive("mu_g", self.mu_g, "Pa*s")
        v.positive("u_mf", self.u_mf, "m/s")
        v.fraction("eps_mf", self.eps_mf)

    @property
    def key(self) -> str:
        """The file key of this calibration (:func:`calibration_key`)."""
        return calibration_key(asdict(self))

    @property
    def u_mf_ratio(self) -> float | None:
        """DEM U_mf over the design's [-], None without a design value."""
        return self.u_mf / self.u_mf_design if self.u_mf_design else None

    def entry(self) -> dict[str, Any]:
        """The JSON record :func:`save_calibration` writes."""
        return {
            "inputs": {k: getattr(self, k) for k in KEY_INPUTS},
            "u_mf_dem": self.u_mf,
            "eps_mf_dem": self.eps_mf,
            "u_mf_design": self.u_mf_design,
            "eps_mf_design": self.eps_mf_design,
            "u_mf_ratio": self.u_mf_ratio,
            "source": self.source,
        }

    @classmethod
    def from_entry(cls, entry: Mapping[str, Any]) -> Calibration:
        """A calibration from a stored JSON record (or a flat mapping of its fields)."""
        if "inputs" in entry:
            x = entry["inputs"]
            return cls(
                d_p=_get(x, "d_p", KEY_INPUTS), rho_p=_get(x, "rho_p", KEY_INPUTS),
                rho_g=_get(x, "rho_g", KEY_INPUTS), mu_g=_get(x, "mu_g", KEY_INPUTS),
                u_mf=float(entry["u_mf_dem"]), eps_mf=float(entry["eps_mf_dem"]),
                u_mf_design=entry.get("u_mf_design"), eps_mf_design=entry.get("eps_mf_design"),
                source=str(entry.get("source", "fbunit.dem sweep")),
            )  # fmt: skip
        names = (*KEY_INPUTS, "u_mf", "eps_mf")
        return cls(**{k: _get(entry, k, names) for k in names},
                   source=str(entry.get("source", "given")))  # fmt: skip


def calibration_from_sweep(result: Any) -> Calibration:
    """The :class:`Calibration` of a :class:`~fbunit.dem.result.SweepResult`."""
    x = result.inputs
    if not x:
        raise InputError("the result carries no design inputs; build the scene from a design")
    if not getattr(result, "fluidised", True):
        raise InputError(f"no calibration from this sweep: {result.note}")
    src = "fbunit.dem sweep"
    if getattr(result, "coupling", ""):
        src += f", coupling={result.coupling} (level {result.level})"
    if getattr(result, "n_particles", 0):
        src += f", {result.n_particles} particles"
    return Calibration(
        d_p=float(x["d_p"]), rho_p=float(x["rho_p"]), rho_g=float(x["rho_g"]),
        mu_g=float(x["mu_g"]), u_mf=float(result.u_mf), eps_mf=float(result.eps_mf),
        u_mf_design=x.get("u_mf"), eps_mf_design=x.get("eps_mf"), source=src,
    )  # fmt: skip


def save_calibration(result: Any, path: str | Path, extra: dict | None = None) -> dict:
    """Add the DEM ``U_mf``/``eps_mf`` beside the design's to a JSON file keyed by inputs.

    ``result`` is a :class:`~fbunit.dem.result.SweepResult` or a :class:`Calibration`;
    returns the entry written (``extra`` adds fields to it).
    """
    if isinstance(result, Calibration):
        cal = result
        inputs: dict[str, Any] = {k: getattr(cal, k) for k in KEY_INPUTS}
    else:
        cal = calibration_from_sweep(result)
        inputs = dict(result.inputs)
    p = Path(path)
    data: dict[str, Any] = json.loads(p.read_text()) if p.exists() else {}
    entry = {**cal.entry(), "inputs": inputs, **(extra or {})}
    data[cal.key] = entry
    p.write_text(json.dumps(data, indent=2, sort_keys=True))
    return entry


def load_calibration(path: str | Path, design: Any) -> dict | None:
    """The stored entry for a design's powder and gas, or None when there is none."""
    p = Path(path)
    if not p.exists():
        return None
    x = {k: _get(design, k, KEY_INPUTS) for k in KEY_INPUTS}
    return json.loads(p.read_text()).get(calibration_key(x))


def _entries(data: Mapping[str, Any]) -> list[Calibration]:
    if "u_mf_dem" in data or "u_mf" in data:
        return [Calibration.from_entry(data)]
    return [Calibration.from_entry(e) for e in data.values()]


def read_calibration(
    calibration: Calibration | Mapping[str, Any] | str | Path,
    d_p: float | None = None,
    rho_p: float | None = None,
) -> Calibration:
    """The calibration to use, from a :class:`Calibration`, a stored entry or a file.

    Parameters
    ----------
    calibration : Calibration, mapping, str or Path
        A calibration, one stored entry (or a mapping of the :class:`Calibration`
        fields), a mapping of entries as in the file, or the path of a JSON file
        written by :func:`save_calibration` [-]
    d_p : float, optional
        Particle diameter of the powder wanted [m]: picks the entry of that powder
        when there are several (needed then)
    rho_p : float, optional
        Particle density of the powder wanted [kg/m^3]

    Examples
    --------
    >>> c = read_calibration({"d_p": 1e-3, "rho_p": 2500.0, "rho_g": 1.2, "mu_g": 1.8e-5,
    ...                       "u_mf": 0.6, "eps_mf": 0.41})
    >>> c.u_mf, c.source
    (0.6, 'given')
    """
    if isinstance(calibration, Calibration):
        found = [calibration]
    elif isinstance(calibration, Mapping):
        found = _entries(calibration)
    elif isinstance(calibration, (str, Path)):
        p = Path(calibration)
        if not p.exists():
            raise InputError(f"calibration: no calibration file at {p}")
        found = _entries(json.loads(p.read_text()))
    else:
        raise InputError(
            "calibration must be a Calibration, a stored entry (mapping) or the path of a "
            f"calibration file; got {type(calibration).__name__}"
        )
    if len(found) > 1 and (d_p is not None or rho_p is not None):
        found = [c for c in found if _same_powder(c, d_p, rho_p)]
    if len(found) != 1:
        what = "no entry" if not found else f"{len(found)} entries"
        raise InputError(
            f"calibration: {what} for the powder d_p={d_p!r} m, rho_p={rho_p!r} kg/m^3; "
            "give d_p and rho_p of one calibrated powder, or a file holding one entry"
        )
    return found[0]


def _same_powder(c: Calibration, d_p: float | None, rho_p: float | None) -> bool:
    ok = d_p is None or math.isclose(float(d_p), c.d_p, rel_tol=POWDER_RTOL)
    return ok and (rho_p is None or math.isclose(float(rho_p), c.rho_p, rel_tol=POWDER_RTOL))


def _check_powder(c: Calibration, d_p: FloatOrArray, rho_p: FloatOrArray) -> None:
    for name, val, ref in (("d_p", d_p, c.d_p), ("rho_p", rho_p, c.rho_p)):
        a = np.asarray(val, float)
        if not np.all(np.abs(a - ref) <= POWDER_RTOL * ref):
            unit = "m" if name == "d_p" else "kg/m^3"
            raise InputError(
                f"{name} must be the calibrated powder's, {ref:.6g} {unit} (within "
                f"{POWDER_RTOL:.0e} relative); got {val!r}: calibrate this powder with "
                "the DEM first"
            )


def u_mf_dem_calibrated(
    d_p: FloatOrArray,
    rho_p: FloatOrArray,
    rho_g: FloatOrArray,
    mu_g: FloatOrArray,
    calibration: Calibration | Mapping[str, Any] | str | Path,
    g: float = G,
) -> FloatOrArray:
    """U_mf of a DEM-calibrated powder [m/s], carried to the gas by Ergun at eps_mf,DEM.

    ``U_mf = U_mf,DEM Ergun(rho_g, mu_g, eps_mf,DEM) / Ergun(rho_g,DEM, mu_g,DEM,
    eps_mf,DEM)``: the DEM's number at the calibrated gas, scaled by Ergun's equation
    (Ergun 1952, :func:`fbunit.correlations.umf.u_mf_ergun`) for another gas.

    Parameters
    ----------
    d_p : float or array
        Particle diameter, the calibrated powder's [m]
    rho_p : float or array
        Particle density, the calibrated powder's [kg/m^3]
    rho_g : float or array
        Gas density [kg/m^3]
    mu_g : float or array
        Gas viscosity [Pa*s]
    calibration : Calibration, mapping, str or Path
        What :func:`read_calibration` accepts [-]
    g : float
        Acceleration of gravity [m/s^2]

    Returns
    -------
    U_mf : float or array
        Minimum fluidisation velocity [m/s]

    Examples
    --------
    >>> cal = {"d_p": 1e-3, "rho_p": 2500.0, "rho_g": 1.2, "mu_g": 1.8e-5,
    ...        "u_mf": 0.6, "eps_mf": 0.41}
    >>> u_mf_dem_calibrated(1e-3, 2500.0, 1.2, 1.8e-5, cal)
    0.6
    >>> round(u_mf_dem_calibrated(1e-3, 2500.0, 0.6, 3.0e-5, cal), 4)  # a hot gas
    0.5315
    """
    first = np.ravel(np.asarray(d_p, float))[:1]
    c = read_calibration(calibration, d_p=float(first[0]) if first.size else None)
    _check_powder(c, d_p, rho_p)
    ref = u_mf_ergun(c.d_p, c.rho_p, c.rho_g, c.mu_g, c.eps_mf, 1.0, g)
    out = c.u_mf * u_mf_ergun(d_p, rho_p, rho_g, mu_g, c.eps_mf, 1.0, g) / ref
    if np.ndim(out) == 0:
        u = float(out)
        # the calibrated gas itself: the DEM's number, not Ergun's round trip of it
        same = math.isclose(float(rho_g), c.rho_g, rel_tol=1e-12) and math.isclose(
            float(mu_g), c.mu_g, rel_tol=1e-12
        )
        return c.u_mf if same else u
    return out


def eps_mf_dem_calibrated(
    d_p: FloatOrArray,
    rho_p: FloatOrArray,
    calibration: Calibration | Mapping[str, Any] | str | Path,
) -> FloatOrArray:
    """eps_mf of a DEM-calibrated powder [-] (the packing does not depend on the gas).

    Parameters
    ----------
    d_p : float or array
        Particle diameter, the calibrated powder's [m]
    rho_p : float or array
        Particle density, the calibrated powder's [kg/m^3]
    calibration : Calibration, mapping, str or Path
        What :func:`read_calibration` accepts [-]

    Returns
    -------
    eps_mf : float or array
        Voidage at minimum fluidisation [-]

    Examples
    --------
    >>> cal = {"d_p": 1e-3, "rho_p": 2500.0, "rho_g": 1.2, "mu_g": 1.8e-5,
    ...        "u_mf": 0.6, "eps_mf": 0.41}
    >>> eps_mf_dem_calibrated(1e-3, 2500.0, cal)
    0.41
    """
    first = np.ravel(np.asarray(d_p, float))[:1]
    c = read_calibration(calibration, d_p=float(first[0]) if first.size else None)
    _check_powder(c, d_p, rho_p)
    if np.ndim(d_p) == 0 and np.ndim(rho_p) == 0:
        return c.eps_mf
    return np.full(np.broadcast(np.asarray(d_p), np.asarray(rho_p)).shape, c.eps_mf)
