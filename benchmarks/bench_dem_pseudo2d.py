"""fbunit.dem.pseudo2d_bed against a published pseudo-2D bubbling bed (issue 16).

The case: van Wachem, B.G.M., van der Schaaf, J., Schouten, J.C., Krishna, R. & van den
Bleek, C.M. (2001) "Experimental validation of Lagrangian-Eulerian simulations of
fluidized beds", Powder Technol. 116, 155-165.  A pseudo-2D column 0.09 m wide and
0.008 m deep; 39 g of 1.545 mm particles of 1150 kg/m^3 (17,562 particles); air
(rho_g = 1.28 kg/m^3, nu = 1.33e-5 m^2/s, so mu_g = 1.70e-5 Pa s) at u0 = 0.9 m/s;
pressure measured at 45 mm above the distributor; the bed height recorded on video.

Paper numbers: the measured curves of the paper as digitised by the Lethe project for
its reproduction of this case (github.com/chaos-polymtl/lethe,
examples/unresolved-cfd-dem/pseudo-2d-gas-solid-fluidized-bed/reference/
relative_pressure.csv and height.csv; the paper itself was not available here).
From those curves (this script's ``PAPER``):

* pressure at 45 mm, 3.0-6.0 s: six peaks 0.45 s apart, 2.2 Hz (the Hann-windowed
  spectrum of the 3-s record, 0.33 Hz resolution, peaks at 2.0 Hz); RMS 82 Pa;
* bed height, 2.0-4.0 s: mean 0.125 m (between 0.094 and 0.149 m).

Contact parameters: restitution 0.9 and friction 0.3 (those of the Lethe reproduction,
which says it takes its particle properties from the paper); the spring is the
numerical softening of :func:`fbunit.dem.pseudo2d_bed` (overlap 3 % at u0), not tuned.

    nice -n 10 python benchmarks/bench_dem_pseudo2d.py                 # the full case
    nice -n 10 python benchmarks/bench_dem_pseudo2d.py --t-end 1.0     # a shorter record
    python benchmarks/bench_dem_pseudo2d.py --n 3000 --width 0.03      # a small variant

Targets (issue 16): dominant frequency within 20 %, mean bed height within 10 %.
"""

from __future__ import annotations

import argparse
import json
import time

from fbunit.dem import pseudo2d_bed

#: The case (van Wachem et al. 2001).
CASE = dict(width=0.09, depth=0.008, height=0.54, d_p=1.545e-3, rho_p=1150.0,
            n_particles=17562, u0=0.9, rho_g=1.28, mu_g=1.28 * 1.33e-5)  # fmt: skip
#: The paper's measured numbers (see the module docstring for how they were read).
PAPER = {"dominant_frequency": 2.2, "mean_bed_height": 0.125, "pressure_rms": 82.0,
         "z_probe": 0.045}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=CASE["n_particles"])
    ap.add_argument("--width", type=float, default=CASE["width"])
    ap.add_argument("--t-end", type=float, default=3.0, help="recorded time [s]")
    ap.add_argument("--t-skip", type=float, default=0.7, help="start-up discarded [s]")
    ap.add_argument("--t-settle", type=float, default=0.3)
    ap.add_argument("--threads", type=int, default=None,
                    help="1 on a shared, loaded machine (two threads then wait on each other)")
    ap.add_argument("--json", default=None, help="write the numbers to this file")
    ap.add_argument("--progress", action="store_true",
                    help="report the simulated time as it goes (the full case takes ~30-60 min)")
    a = ap.parse_args()
    case = {**CASE, "n_particles": a.n, "width": a.width}
    t0 = time.perf_counter()
    r = pseudo2d_bed(**case, e=0.9, mu=0.3, z_probe=PAPER["z_probe"], t_end=a.t_end,
                     t_skip=a.t_skip, t_settle=a.t_settle, threads=a.threads,
                     progress=a.progress)  # fmt: skip
    wall = time.perf_counter() - t0
    rows = [("dominant frequency [Hz]", PAPER["dominant_frequency"], r.dominant_frequency, 0.20),
            ("mean bed height [m]", PAPER["mean_bed_height"], r.mean_bed_height, 0.10),
            ("pressure RMS at 45 mm [Pa]", PAPER["pressure_rms"], r.pressure_rms, None)]
    print(f"van Wachem et al. (2001): {a.n} particles, {a.t_end} s recorded "
          f"(after {a.t_settle} s settling and {a.t_skip} s start-up)")
    print(f"{'quantity':30s} {'paper':>9s} {'fbunit':>9s} {'error':>8s} target")
    for name, paper, ours, tol in rows:
        err = (ours - paper) / paper
        verdict = "" if tol is None else ("pass" if abs(err) <= tol else "FAIL")
        tgt = "" if tol is None else f"{tol:.0%}"
        print(f"{name:30s} {paper:9.4g} {ours:9.4g} {err:+8.1%} {tgt} {verdict}")
    print(f"settled height {r.settled_height:.4f} m; mean highest particle top "
          f"{r.mean_max_height:.4f} m; mean dP {r.dp_mean:.0f} Pa vs weight {r.weight:.0f} Pa")
    print(f"Lacey mixing index of the lower half: {r.mixing[0]:.2f} -> {r.mixing[-1]:.2f}")
    print(f"largest overlap {r.max_overlap:.3g} of a diameter (ok: {r.overlap_ok}); "
          f"kn {r.notes['kn']:.4g} N/m, dt {r.notes['dt']:.3g} s, "
          f"gas cells {r.notes['gas_cells']}")
    print(f"cost: {wall:.0f} s wall in all, {r.steps} steps, "
          f"{r.particle_steps_per_s:.3e} particle-steps/s while recording")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"paper": PAPER, "case": case, "dominant_frequency": r.dominant_frequency,
                       "mean_bed_height": r.mean_bed_height, "pressure_rms": r.pressure_rms,
                       "mean_max_height": r.mean_max_height, "max_overlap": r.max_overlap,
                       "wall_s": wall, "steps": r.steps,
                       "particle_steps_per_s": r.particle_steps_per_s}, f, indent=2)


if __name__ == "__main__":
    main()
