"""Packing protocols of the DEM U_mf sweep against the measured B rows: what eps_mf buys.

    nice -n 10 python benchmarks/bench_dem_packing.py --json packing.json   # ~25 min, 2 cores
    python benchmarks/bench_dem_packing.py --settled     # beds settled without gas, ~1 min
    python benchmarks/bench_dem_packing.py --segregation # the size spread's sweep, ~3 min

The DEM's U_mf follows Ergun's equation at the voidage its bed reaches (its drag is
Ergun's at the local voidage), so the protocol that sets eps_mf sets U_mf.  This runs
:func:`fbunit.dem.u_mf` (Level 2, plug coupling) on every measured row a DEM can
represent (Geldart B and D, :func:`fbunit.dem.levels.dem_rows`) with the packing
protocols of :data:`fbunit.dem.umf.PACKINGS` (``defluidised``: the decreasing branch of
a bed fluidised without bubbles; ``poured``: the increasing branch of a bed settled
with friction), two frictions and a size spread, and prints for each row: eps_mf,DEM,
U_mf,DEM against the measured U_mf, Ergun at eps_mf,DEM (how closely the DEM follows
it; a sweep that never fluidised says so), the voidage at which Ergun's equation gives
the measured U_mf, and where the source reports the voidage at U_mf, that voidage and
Ergun at it.  A summary per
protocol gives the mean and largest error and the rows within 15 %.

Rows: Huang et al. (2023) silica sand, 237 um, air at 20-600 degC (no eps_mf, size
distribution or sphericity in the text found); Geldart (1973) Table 1 Diakon 220, 263
and 318 um (spherical; U_MB within 5 % of U_0, so the reported eps_MB is the voidage at
U_mf).  The protocols are not fitted to these rows: mu = 0.3 is the default, 1.0 the
friction of rough particles, sigma_g = 1.3 a natural sand's spread.
"""

from __future__ import annotations

import argparse
import json
import time
import warnings

import numpy as np
from scipy.optimize import brentq

from fbunit.correlations.umf import u_mf_ergun
from fbunit.dem import dem_rows, u_mf
from fbunit.errors import OutOfRangeWarning
from fbunit.ladder import load_umf_data
from fbunit.ladder.data import eps_mf_reported

#: (label, keyword arguments of fbunit.dem.u_mf, the materials it runs on or None: all)
#: The size spread runs on the sand only (the Diakon rows are narrow sieve cuts).
PROTOCOLS = (
    ("defluidised mu 0.3", {}, None),
    ("defluidised mu 1.0", {"mu": 1.0}, None),
    ("defluidised sg 1.3", {"sigma_g": 1.3}, ("silica sand",)),
    ("poured mu 0.3", {"packing": "poured"}, None),
    ("poured mu 1.0", {"packing": "poured", "mu": 1.0}, None),
)


def _middle_voidage(sim, h: float) -> float:
    """Voidage of the middle half of a settled bed of height ``h`` [-] (the gas model's
    exact sphere-slab volumes, one slice), away from the looser layers at the distributor
    and the surface."""
    from fbunit.dem.gas import slice_voidage

    z0 = float(sim.lo[2]) + 0.25 * h
    eps = slice_voidage(sim.pos, sim.rad, z0, 0.5 * h, 1, sim.area, 0.0, 1.0, sim.nchunk)
    return float(eps[0])


def settled() -> None:
    """The settled bed without gas flow (the 20 degC sand's scene): voidage from the bed
    height and of its middle half, monodisperse and with the size spread."""
    import math

    from fbunit.dem.result import bed_state
    from fbunit.dem.umf import column_scene

    print(f"{'settled, no gas':24s} {'eps from height':>15s} {'eps middle half':>15s}")
    for sg in (1.0, 1.3):
        for mu in (0.0, 0.3):
            sc, _ = column_scene(237e-6, 2650.0, 1.2, 1.8e-5, mu=mu, sigma_g=sg)
            sim = sc.build()
            sim.set_u0(0.0)
            sim.run(40.0 * math.sqrt(237e-6 / 9.81))
            e, h = bed_state(sim)
            print(f"sigma_g {sg:.1f}, mu {mu:.1f}       {e:15.3f} {_middle_voidage(sim, h):15.3f}")


def segregation() -> None:
    """The size spread's sweep on the 20 degC sand (``u_mf``'s scene and velocities):
    the Sauter mean of the bottom, middle and top thirds of the bed after each of a few
    velocities, from the sweep's snapshots."""
    import glob
    import math
    import tempfile

    from fbunit.dem.umf import PACKINGS, U_POINTS, column_scene

    sc, guess = column_scene(237e-6, 2650.0, 1.2, 1.8e-5, sigma_g=1.3)
    tau = math.sqrt(237e-6 / 9.81)
    with tempfile.TemporaryDirectory() as tmp:
        r = sc.run(u_values=guess * np.asarray(U_POINTS), t_settle=20.0 * tau,
                   t_relax=5.0 * tau, t_avg=10.0 * tau, snapshot_dir=tmp,
                   **PACKINGS["defluidised"])  # fmt: skip
        print(f"largest dP / bed weight {max(r.dp_up.max(), r.dp_down.max()) / r.weight:.2f}")
        print(f"{'snapshot':12s} {'U [m/s]':>8s}  d_32 of the bottom, middle, top third [um]")
        snaps = sorted(glob.glob(f"{tmp}/snap_*.npz"))
        for f in (snaps[0], snaps[len(snaps) // 2 - 1], snaps[-1]):
            z = np.load(f)
            d = z["d_p"]
            order = np.argsort(z["pos"][2])
            thirds = np.array_split(order, 3)
            d32 = [float((d[t] ** 3).sum() / (d[t] ** 2).sum()) * 1e6 for t in thirds]
            print(f"{f.rsplit('/', 1)[-1]:12s} {float(z['u0']):8.4f}  "
                  + ", ".join(f"{x:.0f}" for x in d32))


def _eps_for(r) -> float:
    """The voidage at which Ergun's equation (phi_s = 1) gives the measured U_mf [-]."""
    def f(e):
        return float(u_mf_ergun(r.d_p, r.rho_p, r.rho_g, r.mu_g, e)) - r.u_mf
    return float(brentq(f, 0.2, 0.7))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", default=None)
    ap.add_argument("--quick", action="store_true", help="the default protocol only")
    ap.add_argument("--settled", action="store_true",
                    help="only the voidage of beds settled without gas (a minute)")
    ap.add_argument("--segregation", action="store_true",
                    help="only the size spread's segregation in its sweep (3 minutes)")
    a = ap.parse_args()
    if a.settled:
        settled()
        return
    if a.segregation:
        segregation()
        return
    warnings.simplefilter("ignore", OutOfRangeWarning)
    data = load_umf_data()
    eps_rep = eps_mf_reported(data)
    protocols = PROTOCOLS[:1] if a.quick else PROTOCOLS
    out: dict = {}
    print(f"{'row':>3s} {'material':12s} {'protocol':20s} {'eps_DEM':>7s} {'U_DEM':>7s} "
          f"{'meas':>7s} {'err':>7s} {'Ergun@eps_DEM':>13s} {'DEM/Ergun':>9s} "
          f"{'overlap':>7s} {'s':>6s}")
    errs: dict = {name: [] for name, _, _ in protocols}
    for i in dem_rows(data).use:
        r = data.loc[i]
        need = _eps_for(r)
        print(f"{i:3d} {r.material:12s} {r.d_p * 1e6:.0f} um, {r['T'] - 273.15:.0f} degC: "
              f"Ergun meets the measured U_mf at eps {need:.3f}")
        out[f"{i}:ergun_eps"] = need
        for name, kw, only in protocols:
            if only is not None and r.material not in only:
                continue
            t0 = time.perf_counter()
            s = u_mf(r.d_p, r.rho_p, r.rho_g, r.mu_g, full=True, **kw)
            dt = time.perf_counter() - t0
            erg = float(u_mf_ergun(r.d_p, r.rho_p, r.rho_g, r.mu_g, s.eps_mf))
            err = s.u_mf / r.u_mf - 1.0
            # a sweep that never fluidised has no U_mf (its number is an extrapolation)
            errs[name].append(err if s.fluidised else None)
            print(f"{i:3d} {r.material:12s} {name:20s} {s.eps_mf:7.3f} {s.u_mf:7.4f} "
                  f"{r.u_mf:7.4f} {err:+7.1%} {erg:13.4f} {s.u_mf / erg:9.3f} "
                  f"{s.max_overlap:7.1%} {dt:6.1f}")
            if not s.fluidised:
                print(f"    {s.note}")
            out[f"{i}:{name}"] = {"row": int(i), "material": r.material, "protocol": kw,
                                  "eps_mf_dem": s.eps_mf, "u_mf_dem": s.u_mf,
                                  "u_mf_measured": r.u_mf, "ergun_at_eps_dem": erg,
                                  "max_overlap": s.max_overlap, "fluidised": s.fluidised,
                                  "note": s.note, "s": dt}  # fmt: skip
        e = eps_rep.loc[i]
        if e == e:  # reported
            erg = float(u_mf_ergun(r.d_p, r.rho_p, r.rho_g, r.mu_g, e))
            print(f"    reported eps_mf {e:.3f}: Ergun there {erg:.4f} m/s "
                  f"({erg / r.u_mf - 1:+.1%} of the measured U_mf)")
            out[f"{i}:reported"] = {"eps_mf_reported": e, "ergun_at_reported": erg}
    print(f"\n{'protocol':20s} {'mean|err|':>9s} {'max|err|':>9s} {'within 15 %':>11s}")
    for name, got in errs.items():
        e = np.abs(np.array([x for x in got if x is not None]))
        n_none = len(got) - e.size
        within = int((e <= 0.15).sum())
        if e.size:
            line = f"{name:20s} {e.mean():9.1%} {e.max():9.1%} {within:5d} of {len(got)}"
        else:
            line = f"{name:20s} {'-':>9s} {'-':>9s} {0:5d} of {len(got)}"
        if n_none:
            line += f" ({n_none} never fluidised: no U_mf)"
        print(line)
        out[f"summary:{name}"] = {"mean_abs": float(e.mean()) if e.size else None,
                                  "max_abs": float(e.max()) if e.size else None,
                                  "within_15": within, "n": len(got),
                                  "never_fluidised": n_none}  # fmt: skip
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=2, default=float)


if __name__ == "__main__":
    main()
