"""Packing protocols of the DEM U_mf sweep against the measured rows: what eps_mf buys.

    nice -n 10 python benchmarks/bench_dem_packing.py --json packing.json   # ~15 min, 2 cores

The DEM's U_mf follows Ergun's equation at the voidage its bed reaches (its drag is
Ergun's at the local voidage), so the protocol that sets eps_mf sets U_mf.  This runs
:func:`fbunit.dem.u_mf` (Level 2, plug coupling) on two measured B rows with protocols
that loosen the bed (higher friction) or densify it (a log-normal size spread of the same
Sauter mean), and prints for each: eps_mf,DEM, U_mf,DEM against the measured U_mf,
Ergun at eps_mf,DEM (how closely the DEM follows it), and, where the source reports the
voidage at U_mf, that voidage and Ergun at it.

Rows: Huang et al. (2023) silica sand, 237 um, air at 20 degC (no eps_mf, size
distribution or sphericity in the text found); Geldart (1973) Table 1 Diakon 250-300 um
(spherical, a narrow sieve cut; U_MB = U_0, so the reported eps_MB = 0.444 is the
voidage at U_mf).  The protocols are not fitted to these rows: mu = 0.3 is the default,
0.6 and 1.0 bracket the friction of rough particles, sigma_g = 1.3 a natural sand's spread.
"""

from __future__ import annotations

import argparse
import json
import time
import warnings

from fbunit.correlations.umf import u_mf_ergun
from fbunit.dem import u_mf
from fbunit.errors import OutOfRangeWarning
from fbunit.ladder import load_umf_data
from fbunit.ladder.data import eps_mf_reported

#: (label, keyword arguments of fbunit.dem.u_mf)
PROTOCOLS = (
    ("mu 0.3 (default)", {}),
    ("mu 0.6", {"mu": 0.6}),
    ("mu 1.0", {"mu": 1.0}),
    ("sigma_g 1.3, mu 0.3", {"sigma_g": 1.3}),
)


def _rows(data):
    """Labels of the two rows: Huang's sand at 20 degC and Geldart's Diakon 263 um."""
    sand = data[(data.source == "huang2023") & ((data["T"] - 293.15).abs() < 1.0)].index[0]
    diakon = data[(data.material == "diakon") & ((data.d_p - 263e-6).abs() < 1e-7)].index[0]
    return [sand, diakon]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", default=None)
    ap.add_argument("--quick", action="store_true", help="the default protocol only")
    a = ap.parse_args()
    warnings.simplefilter("ignore", OutOfRangeWarning)
    data = load_umf_data()
    eps_rep = eps_mf_reported(data)
    protocols = PROTOCOLS[:1] if a.quick else PROTOCOLS
    out: dict = {}
    print(f"{'row':>3s} {'material':12s} {'protocol':20s} {'eps_DEM':>7s} {'U_DEM':>7s} "
          f"{'meas':>7s} {'err':>7s} {'Ergun@eps_DEM':>13s} {'DEM/Ergun':>9s} {'s':>6s}")
    for i in _rows(data):
        r = data.loc[i]
        for name, kw in protocols:
            t0 = time.perf_counter()
            s = u_mf(r.d_p, r.rho_p, r.rho_g, r.mu_g, full=True, **kw)
            dt = time.perf_counter() - t0
            erg = float(u_mf_ergun(r.d_p, r.rho_p, r.rho_g, r.mu_g, s.eps_mf))
            err = s.u_mf / r.u_mf - 1.0
            print(f"{i:3d} {r.material:12s} {name:20s} {s.eps_mf:7.3f} {s.u_mf:7.4f} "
                  f"{r.u_mf:7.4f} {err:+7.1%} {erg:13.4f} {s.u_mf / erg:9.3f} {dt:6.1f}")
            out[f"{i}:{name}"] = {"row": int(i), "material": r.material, "protocol": kw,
                                  "eps_mf_dem": s.eps_mf, "u_mf_dem": s.u_mf,
                                  "u_mf_measured": r.u_mf, "ergun_at_eps_dem": erg,
                                  "max_overlap": s.max_overlap, "s": dt}  # fmt: skip
        e = eps_rep.loc[i]
        if e == e:  # reported
            erg = float(u_mf_ergun(r.d_p, r.rho_p, r.rho_g, r.mu_g, e))
            print(f"    reported eps_mf {e:.3f}: Ergun there {erg:.4f} m/s "
                  f"({erg / r.u_mf - 1:+.1%} of the measured U_mf)")
            out[f"{i}:reported"] = {"eps_mf_reported": e, "ergun_at_reported": erg}
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=2, default=float)


if __name__ == "__main__":
    main()
