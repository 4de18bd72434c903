"""Running a DEM pressure-drop sweep through U_mf (Holdich ch. 7, Fig. 7.3).

:func:`run_sweep` settles a :class:`~fbunit.dem.scene.Scene`, raises the superficial
velocity step by step and lowers it again, and reads ``U_mf`` and ``eps_mf`` from the
decreasing branch (:func:`fbunit.dem.result.u_mf_from_curve`), or from the increasing one.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError, OutOfRangeWarning
from .result import FLUIDISED_SHARE, SweepResult, bed_state, u_mf_from_curve, voidage_picture

if TYPE_CHECKING:
    from .scene import Scene

__all__ = ["run_sweep"]


def _measure(sim, t_relax, t_avg):
    sim.run(t_relax)
    every = max(1, int(round(t_avg / sim.dt / 50)))
    s = sim.run(t_avg, sample_every=every)
    e, h = bed_state(sim)
    return float(np.mean(s)), e, h


def run_sweep(
    scene: Scene,
    *,
    u_values=None,
    t_settle: float = 0.3,
    t_relax: float = 0.1,
    t_avg: float = 0.1,
    settle_frictionless: bool = True,
    branch: str = "down",
    snapshot_dir: str | Path | None = None,
    picture: str | Path | None = None,
    progress=None,
) -> SweepResult:
    """Settle the scene, sweep ``U`` up then down, and read ``U_mf`` and ``eps_mf``.

    Parameters
    ----------
    scene : Scene
        With a gas model
    u_values : array or None
        Increasing velocities [m/s]; None: 12 points from 0.2 to 2.0 of the design ``u_mf``
    t_settle, t_relax, t_avg : float
        Settling time, relaxation and averaging time per velocity [s]
    settle_frictionless : bool
        Settle with friction off, which packs the bed densely like a tapped bed; the
        looser bed left after defluidisation then shows the hysteresis of Fig. 7.3
    branch : str
        Where ``U_mf`` and ``eps_mf`` are read: ``down``, the decreasing branch (the
        chapter's recommendation), or ``up``, the increasing branch (the bed as it was
        settled: with ``settle_frictionless=False`` a bed poured with friction)
    snapshot_dir : path or None
        Where to write ``snap_<k>.npz`` (positions, velocities, U) after each velocity
    picture : path or None
        A PNG of the voidage field at the highest velocity (needs matplotlib)
    progress : callable or None
        ``progress(k, n, u, dp)`` after each velocity
    """
    if scene.gas is None:
        raise InputError("scene has no gas model; give gas=GasModel(...)")
    if branch not in ("up", "down"):
        raise InputError(f"branch must be 'up' or 'down' [-]; got {branch!r}")
    t0 = time.perf_counter()
    sim = scene.build()
    u_des = scene.notes.get("design", {}).get("u_mf")
    if u_values is None:
        if u_des is None:
            raise InputError("give u_values [m/s]: the scene carries no design u_mf")
        u_values = u_des * np.linspace(0.2, 2.0, 12)
    u_values = np.asarray(u_values, float)
    sim.set_u0(0.0)
    contact = sim.contact
    if settle_frictionless:
        sim.contact = replace(contact, mu=0.0, mu_wall=0.0)
    sim.run(t_settle)
    sim.contact = contact
    snaps: list = []
    rows = {"up": [], "down": []}
    seq = [("up", u) for u in u_values] + [("down", u) for u in u_values[::-1]]
    pic = None
    for k, (way, u) in enumerate(seq):
        sim.set_u0(u)
        dp, e, h = _measure(sim, t_relax, t_avg)
        rows[way].append((u, dp, e, h))
        if snapshot_dir is not None:
            p = Path(snapshot_dir) / f"snap_{k:03d}.npz"
            p.parent.mkdir(parents=True, exist_ok=True)
            np.savez_compressed(p, pos=sim.pos, vel=sim.vel, d_p=sim.d_p, u0=u, t=sim.t)
            snaps.append(str(p))
        if picture is not None and way == "up" and u == u_values.max():
            pic = voidage_picture(sim, picture, title=f"U = {u:.3g} m/s")
        if progress is not None:
            progress(k, len(seq), u, dp)
    up = np.array(rows["up"])
    down = np.array(rows["down"])
    w = sim.bed_weight()
    read = down if branch == "down" else up
    u_mf = u_mf_from_curve(read[:, 0], read[:, 1], w)
    below = read[(read[:, 0] <= u_mf) & (read[:, 1] < 0.85 * w)]
    eps_mf = (float(below[np.argmax(below[:, 0]), 2]) if below.size
              else float(read[np.argmin(read[:, 0]), 2]))  # fmt: skip
    top = float(read[:, 1].max() / w)
    fluidised = top >= FLUIDISED_SHARE
    note = ""
    if not fluidised:
        note = (f"the bed never fluidised on the {branch} branch: dP reached {top:.2f} of "
                f"the bed weight at most (U up to {float(u_values.max()):.3g} m/s), so U_mf "
                "is the packed line extrapolated to the weight; raise the velocities")  # fmt: skip
        warnings.warn(note, OutOfRangeWarning, stacklevel=2)
    return SweepResult(
        u_up=up[:, 0], dp_up=up[:, 1], eps_up=up[:, 2], h_up=up[:, 3],
        u_down=down[:, 0], dp_down=down[:, 1], eps_down=down[:, 2], h_down=down[:, 3],
        weight=w, u_mf=u_mf, eps_mf=eps_mf, inputs=dict(scene.notes.get("design", {})),
        snapshots=snaps, picture=pic, wall_time=time.perf_counter() - t0, steps=sim.steps,
        max_overlap=sim.max_overlap, n_particles=sim.n, fluidised=fluidised, note=note,
    )  # fmt: skip
