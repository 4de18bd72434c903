"""The DEM's U_mf as one number: the entry point of ladder Levels 2 and 3.

:func:`u_mf` builds a small scene, settles it, sweeps the superficial velocity up and
down through the correlation's U_mf and returns the DEM's U_mf from the decreasing
branch, or with ``packing="poured"`` the increasing one
(:func:`fbunit.dem.sweep.run_sweep`).  ``coupling`` picks the gas and with it the ladder
level (:data:`LEVELS`): ``plug``, the slice model in a 3-D square column, is
Level 2; ``2d``, the two-dimensional gas field over a monolayer of spheres, Level 3.

Column and packing.  The bed's voidage sets the DEM's U_mf (the drag is Ergun's at the
local voidage, and the DEM's U_mf is Ergun's at the DEM's eps_mf to a few per cent), so
column and gas model are chosen to behave like a lab bed hundreds of diameters wide:
periodic side boundaries (no side walls: a walled column 7-8 diameters wide is 0.015-0.04
looser near its walls, which raised U_mf by 10-40 %), 600 particles in a cell 7-8
diameters across with a settled bed 1.5 times as deep (about 11 layers) on a smooth
distributor, and gas slices one diameter high (slices of three diameters over a bed of a
few layers put a third of the particles in the half-empty top slice, whose dilute
voidage halves their drag).  The velocity steps down through U_mf by 0.15 of the
correlation's U_mf, so the bed defluidises gradually.

Packing (:data:`PACKINGS`).  The default, ``defluidised``, reads U_mf on the decreasing
branch as the chapter recommends; the bed it reads, 0.37-0.38 for 0.2-1 mm spheres
(``SweepResult.eps_mf``), is that dense whatever the friction (0.370 at mu = 0.3, 0.372
at mu = 1 for 237 um sand): the slice gas model fluidises the bed homogeneously, without
bubbles, and as the velocity steps down the drag carries the weight while the bed
contracts, so no contact carries enough load for friction to lock a loose packing.  A
lab bed collapses from bubbling to its emulsion's voidage, 0.40-0.45.  ``poured``
settles the bed under gravity with the particles' friction (0.41 at mu = 0.3, 0.42 at
mu = 1, like a bed poured into a lab column) and reads U_mf on
the increasing branch.  ``benchmarks/bench_dem_packing.py`` runs both on the measured
B rows: neither meets them all within 15 %, because Ergun's equation at one voidage
does not (the rows' own voidage, where reported, gives U_mf 30-61 % high).  The voidage
from the height of the 11-layer column is 0.01-0.02 above that of its middle half (the
looser layers at the distributor and the surface).  A sweep whose pressure drop never
reaches the bed weight is flagged, and :func:`u_mf` then gives no number: a bed with a size
spread (``sigma_g`` 1.3) segregates and stays below 0.92 of its weight at these velocities.

What a DEM can represent.  A cohesionless soft-sphere DEM has no interparticle forces,
so it cannot show the homogeneous expansion of Geldart A powders, whose U_mf it
overestimates; the ladder compares the DEM only on Geldart B and D rows
(:func:`dem_rows`) and names the A and C rows it leaves out.

Cost (2-core machine, warm numba cache): seconds per call for 0.2-1 mm particles; the
times scale with ``sqrt(d/g)`` so that smaller particles take about as many steps, but
the softened spring's contact time scales with ``d / v_impact``
(``benchmarks/bench_ladder_dem.py`` prints the measured time per evaluation).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from .. import _validate as v
from ..constants import G
from ..correlations.umf import u_mf as u_mf_corr
from ..errors import ConvergenceError, InputError
from .contact import stiffness_for_overlap
from .field import GasField2D
from .levels import COUPLINGS, GELDART_DEM, LEVELS, DemRows, dem_rows, level_of
from .result import SweepResult
from .scene import Scene, sample_sizes, scene_from_design

__all__ = [
    "u_mf",
    "u_mf_sweep",
    "column_scene",
    "COUPLINGS",
    "LEVELS",
    "level_of",
    "GELDART_DEM",
    "PACKINGS",
    "DemRows",
    "dem_rows",
]

#: Velocities of the sweep, in units of the correlation's U_mf (Wen & Yu) [-]: the
#: packed branch, then steps of 0.15 through U_mf so the bed defluidises gradually.
U_POINTS = (0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.05, 1.2, 1.35, 1.6)

#: Softening of the spring: overlap [-] of a diameter at the impact speed of settling.
OVERLAP = 0.03

#: Packing protocols of the sweep: how the bed is settled and which branch gives U_mf.
#: ``defluidised``: settled without friction, fluidised, and read on the decreasing
#: branch (the chapter's recommendation; the bed collapses to eps 0.37-0.38 whatever the
#: friction, since the drag carries the weight as it contracts and leaves friction
#: nothing to lock); ``poured``: settled under gravity with the particles' friction
#: (eps 0.41 at mu = 0.3, 0.42 at mu = 1, like a bed poured into a lab column) and read
#: on the increasing branch.
PACKINGS = {
    "defluidised": {"settle_frictionless": True, "branch": "down"},
    "poured": {"settle_frictionless": False, "branch": "up"},
}


def column_scene(
    d_p: float,
    rho_p: float,
    rho_g: float,
    mu_g: float,
    *,
    coupling: str = "plug",
    n_particles: int = 600,
    aspect: float = 1.5,
    wall_friction: bool = False,
    slice_height: float = 1.0,
    periodic: bool = True,
    seed: int = 0,
    mu: float = 0.3,
    sigma_g: float = 1.0,
) -> tuple[Scene, float]:
    """The scene of :func:`u_mf` and :func:`fbunit.dem.mixing.dem_bed`, and the
    correlation's U_mf it starts from [m/s] (parameters as for :func:`u_mf`)."""
    v.positive("d_p", d_p, "m")
    v.denser("rho_p", rho_p, "rho_g", rho_g)
    v.positive("mu_g", mu_g, "Pa*s")
    v.choice("coupling", coupling, COUPLINGS)
    v.in_range("aspect", aspect, 0.1, 10.0, "-")
    v.in_range("slice_height", slice_height, 0.5, 10.0, "-")
    v.positive("mu", mu, "-", allow_zero=True)
    v.in_range("sigma_g", sigma_g, 1.0, 2.0, "-")
    if int(n_particles) < 50:
        raise InputError(f"n_particles must be >= 50 [-]; got {n_particles!r}")
    return _scene(float(d_p), float(rho_p), float(rho_g), float(mu_g), coupling,
                  int(n_particles), seed, float(aspect), bool(wall_friction),
                  float(slice_height), bool(periodic), float(mu), float(sigma_g))  # fmt: skip


def sauter_median(d_32: float, sigma_g: float, n: int, seed: int) -> float:
    """Median diameter [m] of :func:`fbunit.dem.scene.sample_sizes` whose sample has the
    Sauter mean ``d_32`` [m] (sum d^3 / sum d^2 of the drawn sizes; ``sigma_g`` [-]).

    The drag and Ergun's equation see the surface-volume mean, so a size spread is
    compared with a monodisperse bed of the same ``d_32``.

    >>> round(sauter_median(200e-6, 1.0, 100, 0) * 1e6, 6)
    200.0
    """
    d = sample_sizes(n, 1.0, sigma_g, seed)
    return float(d_32 * (d**2).sum() / (d**3).sum())


def _scene(d_p, rho_p, rho_g, mu_g, coupling, n_particles, seed, aspect, wall_friction,
           slice_height, periodic, mu=0.3, sigma_g=1.0):  # fmt: skip
    guess = float(u_mf_corr(d_p, rho_p, rho_g, mu_g))
    design = dict(d_p=d_p, rho_p=rho_p, rho_g=rho_g, mu_g=mu_g, u_mf=guess, eps_mf=0.42,
                  u0=guess)  # fmt: skip
    dim = 3 if coupling == "plug" else 2
    v_impact = 0.3 * math.sqrt(d_p / 1e-3)
    sc = scene_from_design(design, n_particles=n_particles, overlap=OVERLAP,
                           v_impact=v_impact,
                           aspect=aspect if dim == 3 else 3.0, dim=dim, seed=seed,
                           mu=mu)  # fmt: skip
    if sigma_g > 1.0:
        # a log-normal spread with the Sauter mean d_p; the scene's d_p is then its median
        # (the time step is then set from the smallest particle when the scene is built)
        d50 = sauter_median(d_p, sigma_g, n_particles, seed)
        d_max = float(sample_sizes(n_particles, d50, sigma_g, seed).max())
        # the insertion lattice's pitch is the largest diameter: a taller box holds it,
        # and its particles fall from up to `tall` times as high; the spring then stops the
        # largest particle at that speed within OVERLAP of the median diameter
        tall = (d_max / d_p) ** 3
        kn = stiffness_for_overlap(rho_p * math.pi / 12.0 * d_max**3,
                                   v_impact * math.sqrt(tall), OVERLAP * d50)  # fmt: skip
        sc = replace(sc, sigma_g=sigma_g, d_p=d50, dt=None, height=sc.height * tall,
                     contact=replace(sc.contact, kn=kn))  # fmt: skip
    if not wall_friction:
        sc.contact = replace(sc.contact, mu_wall=0.0)
    if dim == 3:
        sc.gas = replace(sc.gas, slice_height=slice_height * d_p)
        if periodic:
            sc.periodic = (True, True)
    if dim == 2:
        # cells of 2.5 diameters; the slab voidage (sphere volume over a slab one
        # diameter deep) rather than Hoomans' 3-D-like one: U_mf then compares with Ergun
        # at the same bulk voidage as the plug-flow level
        sc.gas = GasField2D(rho_g=rho_g, mu_g=mu_g, u0=0.0, voidage="slab", eps_min=0.2)
        sc.notes["design"] = design
    return sc, guess


def u_mf_sweep(
    d_p: float,
    rho_p: float,
    rho_g: float,
    mu_g: float,
    *,
    coupling: str = "plug",
    n_particles: int = 600,
    aspect: float = 1.5,
    wall_friction: bool = False,
    slice_height: float = 1.0,
    periodic: bool = True,
    seed: int = 0,
    mu: float = 0.3,
    sigma_g: float = 1.0,
    packing: str = "defluidised",
) -> SweepResult:
    """The whole DEM sweep behind :func:`u_mf` (a :class:`SweepResult`, with its level).

    Parameters are those of :func:`u_mf`.
    """
    v.choice("packing", packing, tuple(PACKINGS))
    sc, guess = column_scene(d_p, rho_p, rho_g, mu_g, coupling=coupling,
                             n_particles=n_particles, aspect=aspect,
                             wall_friction=wall_friction, slice_height=slice_height,
                             periodic=periodic, seed=seed, mu=mu, sigma_g=sigma_g)  # fmt: skip
    tau = math.sqrt(float(d_p) / G)  # 0.01 s for 1 mm
    u = guess * np.asarray(U_POINTS)
    r = sc.run(u_values=u, t_settle=20.0 * tau, t_relax=5.0 * tau, t_avg=10.0 * tau,
               **PACKINGS[packing])  # fmt: skip
    r.packing = packing
    r.coupling = coupling
    r.level = LEVELS[coupling]
    return r


def u_mf(
    d_p: float,
    rho_p: float,
    rho_g: float,
    mu_g: float,
    *,
    coupling: str = "plug",
    n_particles: int = 600,
    aspect: float = 1.5,
    wall_friction: bool = False,
    slice_height: float = 1.0,
    periodic: bool = True,
    seed: int = 0,
    mu: float = 0.3,
    sigma_g: float = 1.0,
    packing: str = "defluidised",
    full: bool = False,
) -> float | SweepResult:
    """Minimum fluidisation velocity from a DEM pressure-drop sweep [m/s].

    Parameters
    ----------
    d_p : float
        Particle diameter [m]
    rho_p : float
        Particle density [kg/m^3]
    rho_g : float
        Gas density [kg/m^3]
    mu_g : float
        Gas viscosity [Pa*s]
    coupling : str
        ``plug`` (slice gas model, 3-D column, ladder Level 2) or ``2d`` (two-dimensional
        gas field over a monolayer, Level 3)
    n_particles : int
        Particles in the scene [-]
    aspect : float
        Settled bed height over column width, plug coupling [-]
    wall_friction : bool
        Frictional side walls (the particles' ``mu``) instead of smooth ones [-]
    slice_height : float
        Height of the slices of the plug-flow gas model, in particle diameters [-]
    periodic : bool
        Periodic side boundaries for the plug coupling (a bulk bed, no side walls) [-]
    seed : int
        Insertion seed [-]
    mu : float
        Particle-particle friction coefficient [-] (0.3 by default; higher friction packs
        a poured bed looser and hardly changes a defluidised one)
    sigma_g : float
        Geometric standard deviation of a log-normal size spread, 1 to 2 [-] (1:
        monodisperse); ``d_p`` is then the sample's Sauter mean
    packing : str
        ``defluidised`` (settled, fluidised, U_mf read on the decreasing branch) or
        ``poured`` (settled with friction, read on the increasing branch); see
        :data:`PACKINGS`
    full : bool
        Return the whole :class:`fbunit.dem.result.SweepResult` (with ``eps_mf``,
        ``coupling`` and ``level``) instead of U_mf

    Returns
    -------
    float or SweepResult
        DEM U_mf [m/s] (where the packed part of the branch read, decreasing for
        ``defluidised`` and increasing for ``poured``, meets the bed-weight plateau)

    Raises
    ------
    ConvergenceError
        Without ``full``, when the bed never fluidised on the branch read (its pressure
        drop stayed below :data:`~fbunit.dem.result.FLUIDISED_SHARE` of its weight): U_mf
        would be an extrapolation.  With ``full`` the result says so (``fluidised``,
        ``note``) and an :class:`~fbunit.errors.OutOfRangeWarning` is issued.
    """
    r = u_mf_sweep(d_p, rho_p, rho_g, mu_g, coupling=coupling, n_particles=n_particles,
                   aspect=aspect, wall_friction=wall_friction, slice_height=slice_height,
                   periodic=periodic, seed=seed, mu=mu, sigma_g=sigma_g,
                   packing=packing)  # fmt: skip
    if not full and not r.fluidised:
        raise ConvergenceError(f"no DEM U_mf: {r.note} (full=True returns the sweep)")
    return r if full else float(r.u_mf)
