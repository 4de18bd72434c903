"""Loaders of the measured data sets in :mod:`fbunit.data` (package data, sources in its README).

Each loader returns a pandas DataFrame with SI columns and fills fluid properties the
source does not give from CoolProp at the row's temperature and pressure (the column
``props_from`` says which rows were filled). A user's own CSV with the same columns can be
passed as ``path``.
"""

from __future__ import annotations

import importlib.resources
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import InputError

if TYPE_CHECKING:  # pragma: no cover
    from importlib.resources.abc import Traversable

__all__ = [
    "DATA_DIR",
    "DATA_FILE",
    "RZ_DATA_FILE",
    "BED_EXPANSION_FILE",
    "load_umf_data",
    "eps_mf_reported",
    "U_MB_AT_UMF",
    "load_rz_data",
    "load_bed_expansion_data",
]

#: The measured data sets: package data, shipped in the wheel (sources in its README.md).
DATA_DIR: Traversable = importlib.resources.files("fbunit.data")
#: Measured minimum fluidisation velocities.
DATA_FILE: Traversable = DATA_DIR / "umf_experimental.csv"
#: Measured Richardson-Zaki exponents (Richardson & Zaki 1954, Tables III-IV).
RZ_DATA_FILE: Traversable = DATA_DIR / "rz_expansion.csv"
#: Measured bubbling-bed heights.
BED_EXPANSION_FILE: Traversable = DATA_DIR / "bed_expansion.csv"
#: U_mb / U_mf up to which the bed at minimum bubbling is the bed at U_mf [-]: the
#: powder bubbles as soon as it fluidises (Geldart B behaviour), so a voidage reported at
#: U_mb is the voidage at U_mf (Geldart 1973, Table 1: H_mb/H_0 = 1.000-1.001 there).
U_MB_AT_UMF = 1.05


def _read_csv(path: str | os.PathLike[str] | Traversable | None, default: Traversable,
              what: str) -> Any:
    """Read a data CSV: a user's file, or the package's own (``importlib.resources``)."""
    import pandas as pd

    if path is not None and not isinstance(path, (str, os.PathLike)) and not (
            hasattr(path, "is_file") and hasattr(path, "open")):
        raise InputError(f"path must be a file name, a Path or a Traversable; got {path!r}")
    src: Path | Traversable = default if path is None else (
        Path(path) if isinstance(path, (str, os.PathLike)) else path)
    if not src.is_file():
        raise InputError(f"path: no {what} data file at {src}")
    try:
        with src.open("r", encoding="utf-8") as f:
            df = pd.read_csv(f)
    except (UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as e:
        raise InputError(f"path: {src} is not a readable {what} CSV file: {e}") from None
    return df


def _fill_props(df: Any, fluid_col: str, rho_col: str, mu_col: str) -> list[str]:
    """Fill blank density/viscosity from CoolProp at the row's T (and P if present)."""
    from ..properties import Fluid

    props = []
    for i, row in df.iterrows():
        if math.isnan(row[rho_col]) or math.isnan(row[mu_col]):
            P = float(row["P"]) if "P" in row and not math.isnan(row["P"]) else 101325.0
            f = Fluid(row[fluid_col], T=float(row["T"]), P=P, backend="coolprop")
            if math.isnan(row[rho_col]):
                df.loc[i, rho_col] = float(f.rho)
            if math.isnan(row[mu_col]):
                df.loc[i, mu_col] = float(f.mu)
            props.append("coolprop")
        else:
            props.append("source")
    return props


def load_umf_data(path: str | os.PathLike[str] | Traversable | None = None) -> Any:
    """Load the measured U_mf table, filling blank fluid properties from CoolProp.

    Parameters
    ----------
    path : str or Path, optional
        CSV file [-]; :data:`DATA_FILE` by default

    Returns
    -------
    data : pandas.DataFrame
        One row per measurement, SI columns ``d_p, rho_p, phi_s, eps_mf, T, P, rho_g, mu_g,
        u_mf``, ``u_mb`` (minimum bubbling velocity) and ``eps_mb`` (voidage at U_mb, as
        the source reports it), blank (NaN) where the source gives none, plus
        ``source``, ``material``, ``fluid``, ``props_from`` [SI]

    Examples
    --------
    >>> d = load_umf_data()
    >>> bool((d["u_mf"] > 0).all() and (d["mu_g"] > 0).all())
    True
    """
    import pandas as pd

    raw = _read_csv(path, DATA_FILE, "U_mf")
    df = pd.DataFrame({
        "source": raw["source"], "material": raw["material"], "fluid": raw["fluid"],
        "d_p": raw["d_p_m"].astype(float), "rho_p": raw["rho_p_kg_m3"].astype(float),
        "phi_s": raw["phi_s"].astype(float), "eps_mf": raw["eps_mf"].astype(float),
        "T": raw["T_K"].astype(float), "P": raw["P_Pa"].astype(float),
        "rho_g": raw["rho_g_kg_m3"].astype(float), "mu_g": raw["mu_g_Pa_s"].astype(float),
        "u_mf": raw["u_mf_m_s"].astype(float),
        "u_mb": raw["u_mb_m_s"].astype(float) if "u_mb_m_s" in raw else math.nan,
        "eps_mb": raw["eps_mb_reported"].astype(float) if "eps_mb_reported" in raw else math.nan,
    })
    df["props_from"] = _fill_props(df, "fluid", "rho_g", "mu_g")
    return df


def eps_mf_reported(data: Any) -> Any:
    """The voidage at U_mf each row's source gives, measured or reported [-].

    ``eps_mf`` where the source gives it; else ``eps_mb`` where the powder bubbles at
    U_mf (``u_mb <= U_MB_AT_UMF * u_mf``), since the bed at U_mb is then the bed at U_mf;
    else NaN (the source gives no voidage at U_mf).

    Parameters
    ----------
    data : pandas.DataFrame
        From :func:`load_umf_data` (``eps_mf``, ``u_mf`` [m/s], ``u_mb`` [m/s], ``eps_mb``) [-]

    Returns
    -------
    pandas.Series
        Voidage at U_mf per row, NaN where none is given [-]

    Examples
    --------
    Geldart (1973), Table 1: Diakon 250-300 um bubbles at U_mf (U_MB = U_0 = 3.11 cm/s)
    with eps_MB = 0.444; the 150-180 um cut does not (U_MB / U_0 = 1.12):

    >>> d = load_umf_data()
    >>> e = eps_mf_reported(d)
    >>> diakon = d.material == "diakon"
    >>> float(e[diakon & (d.d_p == 263e-6)].iloc[0]), bool(e[diakon & (d.d_p == 155e-6)].isna().all())
    (0.444, True)
    """  # noqa: E501
    out = data["eps_mf"].astype(float).copy()
    if "eps_mb" in data and "u_mb" in data:
        at_umf = (data["u_mb"] <= U_MB_AT_UMF * data["u_mf"]) & out.isna()
        out[at_umf] = data.loc[at_umf, "eps_mb"]
    return out


def load_rz_data(path: str | os.PathLike[str] | Traversable | None = None) -> Any:
    """Load the measured Richardson-Zaki exponents, filling blank liquid properties.

    Parameters
    ----------
    path : str or Path, optional
        CSV file [-]; :data:`RZ_DATA_FILE` by default

    Returns
    -------
    data : pandas.DataFrame
        One row per (particle, liquid, column) run: SI columns ``d_p, rho_p, rho_l, mu_l, T,
        D_t, u_t`` (measured terminal velocity), ``u_i`` (fitted intercept velocity at
        eps = 1), ``n`` (measured exponent), plus ``source, particle, liquid, is_oil,
        props_from`` [SI]

    Examples
    --------
    >>> d = load_rz_data()
    >>> len(d), bool((d["n"] > 2.0).all() and (d["mu_l"] > 0).all())
    (29, True)
    """
    import pandas as pd

    raw = _read_csv(path, RZ_DATA_FILE, "Richardson-Zaki expansion")
    df = pd.DataFrame({
        "source": raw["source"], "particle": raw["particle"], "liquid": raw["liquid"],
        "d_p": raw["d_p_m"].astype(float), "rho_p": raw["rho_p_kg_m3"].astype(float),
        "rho_l": raw["rho_l_kg_m3"].astype(float), "mu_l": raw["mu_l_Pa_s"].astype(float),
        "T": raw["T_K"].astype(float), "D_t": raw["D_t_m"].astype(float),
        "u_t": raw["u_t_m_s"].astype(float),
        "u_i": 10.0 ** raw["log10_u_i_cm_s"].astype(float) / 100.0,
        "n": raw["n_measured"].astype(float), "is_oil": raw["is_oil"].astype(int) == 1,
    })
    df["props_from"] = _fill_props(df, "liquid", "rho_l", "mu_l")
    return df


def load_bed_expansion_data(path: str | os.PathLike[str] | Traversable | None = None) -> Any:
    """Load the measured bubbling-bed heights (blank gas properties from CoolProp).

    Parameters
    ----------
    path : str or Path, optional
        CSV file [-]; :data:`BED_EXPANSION_FILE` by default

    Returns
    -------
    data : pandas.DataFrame
        SI columns ``d_p, rho_p, T, P, rho_g, mu_g, width, depth, H_0, u0, H`` plus
        ``source, material, fluid, props_from`` [SI]

    Examples
    --------
    >>> d = load_bed_expansion_data()
    >>> bool((d["H"] > d["H_0"]).all())
    True
    """
    import pandas as pd

    raw = _read_csv(path, BED_EXPANSION_FILE, "bed-expansion")
    df = pd.DataFrame({
        "source": raw["source"], "material": raw["material"], "fluid": raw["fluid"],
        "d_p": raw["d_p_m"].astype(float), "rho_p": raw["rho_p_kg_m3"].astype(float),
        "T": raw["T_K"].astype(float), "P": raw["P_Pa"].astype(float),
        "rho_g": raw["rho_g_kg_m3"].astype(float), "mu_g": raw["mu_g_Pa_s"].astype(float),
        "width": raw["bed_width_m"].astype(float), "depth": raw["bed_depth_m"].astype(float),
        "H_0": raw["H_0_m"].astype(float), "u0": raw["u0_m_s"].astype(float),
        "H": raw["H_m"].astype(float),
    })
    df["props_from"] = _fill_props(df, "fluid", "rho_g", "mu_g")
    return df
