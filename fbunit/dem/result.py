"""What a DEM pressure-drop sweep measured: :class:`SweepResult`, U_mf from the curve,
the bed state as the lab measures it, voidage pictures.

This module is a leaf: it imports no other module of :mod:`fbunit.dem`.  Running a
sweep is :mod:`fbunit.dem.sweep`; the calibration file is :mod:`fbunit.dem.calibration`.

A sweep raises the superficial velocity step by step through ``U_mf`` and then
lowers it again (Holdich ch. 7, Fig. 7.3).  At each velocity the bed relaxes for
``t_relax`` and the frictional pressure drop (the sum of the gas forces on the
particles over the cross-section) is averaged over ``t_avg``.  ``U_mf`` is read
from the decreasing branch, as the chapter recommends: the packed-bed points
(``dP < 0.85 W``) are fitted by the Ergun form ``dP = a U + b U^2`` and
intersected with the plateau, the buoyant bed weight per area ``W``.  ``eps_mf``
is the bulk voidage of the bed (from its height, :func:`bed_state`) at the
packed point closest below ``U_mf``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .. import _validate as v
from ..errors import ConvergenceError, InputError

#: Share of the bed weight [-] the frictional pressure drop must reach on the branch read
#: for the bed to count as fluidised there (the plateau fluctuates by 2-3 %).
FLUIDISED_SHARE = 0.95

__all__ = [
    "FLUIDISED_SHARE",
    "SweepResult",
    "bed_state",
    "u_mf_from_curve",
    "voidage_field",
    "voidage_picture",
]


def bed_state(sim) -> tuple[float, float]:
    """Bed voidage ``1 - V_s/(A H)`` [-] and bed height ``H`` [m], measured as in the lab.

    ``H`` is the mean height of the tops of the highest layer of particles (as many as
    fit one layer of the cross-section, ``A / d^2``), so ``eps`` is the bulk voidage a
    bed height and a mass would give.
    """
    top = sim.pos[2] + sim.rad - sim.lo[2]
    k = int(min(top.size, max(3, round(sim.area / float(np.mean(sim.d_p)) ** 2))))
    h = float(np.mean(np.sort(top)[-k:]))
    vs = float(np.sum(math.pi / 6.0 * sim.d_p**3))
    return 1.0 - vs / (sim.area * h), h


def u_mf_from_curve(u, dp, weight) -> float:
    """Intersection of the packed branch ``a U + b U^2`` with the plateau ``weight`` [m/s]."""
    try:
        u = np.asarray(u, float).reshape(-1)
        dp = np.asarray(dp, float).reshape(-1)
        weight = float(weight)
    except (TypeError, ValueError):
        raise InputError("u [m/s], dp [Pa] and weight [Pa] must be numbers") from None
    v.finite("u", u, "m/s")
    v.finite("dp", dp, "Pa")
    v.positive("weight", weight, "Pa")
    if u.size != dp.size or u.size < 2:
        raise InputError(f"u and dp must hold the same number (>= 2) of points; got {u.size}, "
                         f"{dp.size}")
    order = np.argsort(u)
    u = u[order]
    dp = dp[order]
    # the packed branch: the run of points from the lowest velocity up to the first
    # point that carries 0.85 of the bed weight
    above = np.nonzero(dp >= 0.85 * weight)[0]
    stop = int(above[0]) if above.size else u.size
    packed = np.zeros(u.size, dtype=bool)
    packed[:stop] = u[:stop] > 0
    if packed.sum() < 2:
        raise ConvergenceError("fewer than two packed-bed points below 0.85 of the bed weight")
    A = np.column_stack([u[packed], u[packed] ** 2])
    (a, b), *_ = np.linalg.lstsq(A, dp[packed], rcond=None)
    if b <= 0:  # viscous regime: a straight line through the origin
        a = float(np.sum(u[packed] * dp[packed]) / np.sum(u[packed] ** 2))
        return weight / a
    return float((-a + math.sqrt(a * a + 4.0 * b * weight)) / (2.0 * b))


@dataclass
class SweepResult:
    """The outcome of a DEM pressure-drop sweep (all SI)."""

    u_up: np.ndarray
    dp_up: np.ndarray
    eps_up: np.ndarray
    h_up: np.ndarray
    u_down: np.ndarray
    dp_down: np.ndarray
    eps_down: np.ndarray
    h_down: np.ndarray
    weight: float
    u_mf: float
    eps_mf: float
    inputs: dict
    snapshots: list = field(default_factory=list)
    picture: str | None = None
    wall_time: float = 0.0
    steps: int = 0
    max_overlap: float = 0.0
    coupling: str = ""
    level: str = ""
    n_particles: int = 0
    packing: str = ""
    #: the branch U_mf was read on reached the bed weight (its largest dP at least
    #: FLUIDISED_SHARE of it); when False, ``note`` says why U_mf is an extrapolation
    fluidised: bool = True
    note: str = ""

    @property
    def expansion(self) -> np.ndarray:
        """Bed height over the settled height on the decreasing branch [-]."""
        return self.h_down / self.h_down[-1]

    def to_frame(self):
        import pandas as pd

        return pd.DataFrame(
            {
                "branch": ["up"] * len(self.u_up) + ["down"] * len(self.u_down),
                "U [m/s]": np.r_[self.u_up, self.u_down],
                "dP [Pa]": np.r_[self.dp_up, self.dp_down],
                "eps [-]": np.r_[self.eps_up, self.eps_down],
                "H [m]": np.r_[self.h_up, self.h_down],
            }
        )


def voidage_field(sim, cell: float | None = None):
    """Voidage on an x-z grid (averaged over y), centres binned by volume [-]."""
    c = cell or 2.0 * float(sim.d_p.max())
    nx = max(1, int(round((sim.hi[0] - sim.lo[0]) / c)))
    nz = max(1, int(round((sim.hi[2] - sim.lo[2]) / c)))
    vol = math.pi / 6.0 * sim.d_p**3
    h, xe, ze = np.histogram2d(
        sim.pos[0], sim.pos[2], bins=[nx, nz],
        range=[[sim.lo[0], sim.hi[0]], [sim.lo[2], sim.hi[2]]], weights=vol,
    )  # fmt: skip
    cellvol = (xe[1] - xe[0]) * (ze[1] - ze[0]) * (sim.area / (sim.hi[0] - sim.lo[0]))
    return np.clip(1.0 - h / cellvol, 0.0, 1.0), xe, ze


def voidage_picture(sim, path, title: str = "") -> str | None:
    """Write a voidage map like Holdich Fig. 7.5 as PNG; None without matplotlib."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # pragma: no cover
        return None
    eps, xe, ze = voidage_field(sim)
    fig, ax = plt.subplots(1, 2, figsize=(6, 6), sharey=True)
    m = ax[0].pcolormesh(xe * 1e3, ze * 1e3, eps.T, vmin=0.3, vmax=1.0, cmap="viridis")
    fig.colorbar(m, ax=ax[0], label="voidage [-]")
    ax[0].set_xlabel("x [mm]")
    ax[0].set_ylabel("z [mm]")
    sel = np.abs(sim.pos[1] - 0.5 * (sim.lo[1] + sim.hi[1])) < 2 * sim.d_p.max()
    ax[1].scatter(sim.pos[0, sel] * 1e3, sim.pos[2, sel] * 1e3, s=4, c="k")
    ax[1].set_aspect("equal")
    ax[1].set_xlabel("x [mm]")
    fig.suptitle(title)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return str(path)
