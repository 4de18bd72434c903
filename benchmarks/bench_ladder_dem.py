"""Ladder Levels 2 and 3 (fbunit.dem.u_mf) against the measured U_mf data, Geldart B/D rows.

    nice -n 10 python benchmarks/bench_ladder_dem.py            # plug coupling (Level 2)
    nice -n 10 python benchmarks/bench_ladder_dem.py --2d       # and the 2-D field (Level 3)

Prints, for every measured row a cohesionless DEM can represent (Geldart B and D,
:func:`fbunit.dem.umf.dem_rows`; the A rows are named and left out): the measured U_mf,
the DEM's U_mf and eps_mf, Level 0 (Wen & Yu) and the errors; then what calibration
buys: the DEM run once per powder at room temperature, carried to the hot rows by
:func:`fbunit.dem.calibration.u_mf_dem_calibrated`; and the 1 mm glass reference against
Ergun at the DEM's own eps_mf.  Where the source gives the voidage at U_mf
(:func:`fbunit.ladder.data.eps_mf_reported`: Geldart's eps_MB for the Diakon cuts that
bubble at U_mf) it is printed beside the DEM's, with Ergun at it: the U_mf a DEM that
reached the source's voidage would give, since the DEM follows Ergun at its own voidage.
"""

from __future__ import annotations

import argparse
import json
import time
import warnings

from fbunit.correlations.umf import u_mf as u_mf_corr
from fbunit.correlations.umf import u_mf_ergun
from fbunit.dem import dem_rows, level_of, u_mf
from fbunit.dem.calibration import calibration_from_sweep, u_mf_dem_calibrated
from fbunit.errors import OutOfRangeWarning
from fbunit.ladder.data import eps_mf_reported, load_umf_data


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--2d", dest="two_d", action="store_true", help="also Level 3")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    warnings.simplefilter("ignore", OutOfRangeWarning)
    data = load_umf_data()
    rows = dem_rows(data)
    eps_rep = eps_mf_reported(data)
    print(f"{len(rows.use)} of {len(data)} rows are Geldart B/D; {rows.note()}")
    out: dict = {"rows": {}, "left_out": {str(k): v for k, v in rows.left_out.items()}}
    couplings = ("plug", "2d") if a.two_d else ("plug",)
    hdr = (f"{'row':>3s} {'material':14s} {'T [K]':>6s} {'d_p um':>6s} {'meas':>7s} "
           f"{'DEM':>7s} {'err':>6s} {'eps_DEM':>7s} {'WenYu':>7s} {'err':>6s} {'s':>5s}")
    cal = {}
    for c in couplings:
        print(f"\nLevel {level_of(c)} ({c}):")
        print(hdr)
        errs, errs0 = [], []
        for i in rows.use:
            r = data.loc[i]
            t0 = time.perf_counter()
            s = u_mf(r.d_p, r.rho_p, r.rho_g, r.mu_g, coupling=c, full=True)
            dt = time.perf_counter() - t0
            if not s.fluidised:  # no U_mf: the number would be an extrapolation
                print(f"{i:3d} {r.material:14s} does not apply: {s.note}")
                continue
            w = float(u_mf_corr(r.d_p, r.rho_p, r.rho_g, r.mu_g))
            e, e0 = s.u_mf / r.u_mf - 1.0, w / r.u_mf - 1.0
            errs.append(abs(e))
            errs0.append(abs(e0))
            print(f"{i:3d} {r.material:14s} {r['T']:6.0f} {r.d_p * 1e6:6.0f} {r.u_mf:7.4f} "
                  f"{s.u_mf:7.4f} {e:+6.1%} {s.eps_mf:7.3f} {w:7.4f} {e0:+6.1%} {dt:5.1f}")
            out["rows"][f"{c}:{i}"] = {"measured": r.u_mf, "dem": s.u_mf, "eps_mf": s.eps_mf,
                                       "wen_yu": w, "s": dt, "level": s.level}
            er = float(eps_rep.loc[i])
            if er == er:  # the source gives the voidage at U_mf
                ue = float(u_mf_ergun(r.d_p, r.rho_p, r.rho_g, r.mu_g, er))
                print(f"    the source's eps_mf {er:.3f} (DEM {s.eps_mf - er:+.3f}); Ergun "
                      f"there {ue:.4f} m/s ({ue / r.u_mf - 1:+.1%} of the measured U_mf)")
                out["rows"][f"{c}:{i}"].update(eps_mf_source=er, ergun_at_source_eps=ue)
            if c == "plug" and abs(r["T"] - 293.15) < 1.0:
                cal[(r.material, r.d_p)] = calibration_from_sweep(s)
        n15 = sum(x <= 0.15 for x in errs)
        print(f"MAPE DEM {100 * sum(errs) / len(errs):.1f} % ({n15} of {len(errs)} rows within "
              f"15 %), Level 0 Wen & Yu {100 * sum(errs0) / len(errs0):.1f} %")
    print("\nCalibration fed back: the DEM once at room temperature, Ergun at eps_mf,DEM "
          "for the hot gas (u_mf_dem_calibrated):")
    for i in rows.use:
        r = data.loc[i]
        c = cal.get((r.material, r.d_p))
        if c is None or abs(r["T"] - 293.15) < 1.0:
            continue
        u = float(u_mf_dem_calibrated(r.d_p, r.rho_p, r.rho_g, r.mu_g, c))
        w = float(u_mf_corr(r.d_p, r.rho_p, r.rho_g, r.mu_g))
        print(f"{i:3d} {r.material:14s} T {r['T']:.0f} K: measured {r.u_mf:.4f}, calibrated "
              f"{u:.4f} ({u / r.u_mf - 1:+.1%}), Wen & Yu {w:.4f} ({w / r.u_mf - 1:+.1%}); "
              f"cost of the calibrated value: one function call")
        out["rows"][f"calibrated:{i}"] = {"measured": r.u_mf, "calibrated": u, "wen_yu": w}
    print()
    for c in couplings:
        t0 = time.perf_counter()
        r = u_mf(1e-3, 2500.0, 1.2, 1.8e-5, coupling=c, full=True)
        ref = u_mf_ergun(1e-3, 2500.0, 1.2, 1.8e-5, r.eps_mf)
        print(f"1 mm glass, {c:4s} (level {r.level}): U_mf {r.u_mf:.3f} m/s, eps_mf "
              f"{r.eps_mf:.3f}, Ergun at eps_mf {ref:.3f} m/s ({100 * (r.u_mf / ref - 1):+.1f} %), "
              f"{time.perf_counter() - t0:.1f} s")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=2, default=float)


if __name__ == "__main__":
    main()
