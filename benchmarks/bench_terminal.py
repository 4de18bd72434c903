"""Terminal velocity on arrays (fbunit.correlations.terminal): speed and accuracy of the two
array paths against fluids' own per-point solve, in one run.

The array is what a design table evaluates for its size classes: 5 sizes (150-600 um sand,
2650 kg/m^3) x 10,000 air states (300-1200 K, 1-20 bar).  Timed, alternating, median of
``--repeat``:

* baseline: :func:`fluids.drag.v_terminal` called once per element (the scalar solve);
* the Hermite table of the array's span plus one Newton step per element (the path of the
  drag methods other than Barati's curve, and of the Stokes blend);
* the uniform ln Ar table (the default path on Barati's part of the curve: no per-point
  solve).

Accuracy: the largest relative difference of each path from ``v_terminal`` over the same
50,000 elements, and over 20,000 random states from Stokes flow to Re ~ 5e4.  Also numpy's
``tanh`` against the exp form the drag kernels use, on 50,000 values (ratio).

    python benchmarks/bench_terminal.py [--repeat 7]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
from fluids.drag import v_terminal

from fbunit.correlations import _drag_array, _terminal_sphere, terminal
from fbunit.properties import Fluid


def _timed(fn):
    t = time.perf_counter()
    out = fn()
    return time.perf_counter() - t, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    a = ap.parse_args()
    T = np.repeat(np.linspace(300.0, 1200.0, 100), 100)
    P = np.tile(np.linspace(1e5, 20e5, 100), 100)
    air = Fluid("air", T=T, P=P)
    rho_g, mu_g = np.asarray(air.rho), np.asarray(air.mu)
    d = np.array([150e-6, 212e-6, 300e-6, 425e-6, 600e-6])[:, None]
    rho_p = 2650.0
    Method, kinks, _, per = terminal.SPHERE_DRAG["fluids"]
    D, RG, MU = np.broadcast_arrays(d, rho_g, mu_g)
    dl, rgl, mul = D.ravel().tolist(), RG.ravel().tolist(), MU.ravel().tolist()

    def scalar():
        return np.array([v_terminal(x, rho_p, y, z) for x, y, z in zip(dl, rgl, mul)]
                        ).reshape(D.shape)

    def newton():
        return _terminal_sphere._sphere_newton(d, rho_p, rho_g, mu_g, Method, kinks, per)

    def uniform():
        return terminal.u_t_fluids(d, rho_p, rho_g, mu_g)

    uniform(), newton()  # tables built (once per process), outside the timing
    runs: dict[str, list[float]] = {"scalar": [], "newton": [], "uniform": []}
    outs = {}
    for _ in range(a.repeat):
        for name, fn in (("scalar", scalar), ("newton", newton), ("uniform", uniform)):
            t, outs[name] = _timed(fn)
            runs[name].append(t)
    ref = outs["scalar"]

    def ratio(k: str) -> float:
        return statistics.median(x / r for x, r in zip(runs[k], runs["scalar"]))

    print(f"U_t of 5 size classes x 10,000 air states ({ref.size} elements), "
          f"median of {a.repeat} alternating repeats")
    print(f"  fluids.v_terminal per element      {statistics.median(runs['scalar']) * 1e3:8.1f} ms"
          "   (baseline)")
    for k, label in (("newton", "Hermite table + Newton step"),
                     ("uniform", "uniform ln Ar table (default)")):
        err = np.max(np.abs(outs[k] / ref - 1.0))
        print(f"  {label:34s} {statistics.median(runs[k]) * 1e3:8.1f} ms   ratio "
              f"{ratio(k):.4f}   max rel. difference {err:.1e}")
    u_n = statistics.median(u / m for u, m in zip(runs["uniform"], runs["newton"]))
    print(f"  uniform / Newton path: {u_n:.2f}")

    rng = np.random.default_rng(1)
    n = 20000
    dd = 10 ** rng.uniform(-5, -2.3, n)
    rp = rng.uniform(500.0, 8000.0, n)
    rg = 10 ** rng.uniform(-1, 1.3, n)
    mu = rng.uniform(1e-5, 5e-5, n)
    for key in ("fluids", "fluids_barati"):
        M = terminal.SPHERE_DRAG[key][0]
        got = getattr(terminal, f"u_t_{key}")(dd, rp, rg, mu)
        want = np.array([v_terminal(*x, Method=M) for x in zip(dd, rp, rg, mu)])
        print(f"  {n} random states, u_t_{key}: max rel. difference from v_terminal "
              f"{np.max(np.abs(got / want - 1.0)):.1e}")

    x = np.geomspace(0.01, 1e4, 50000)
    tt, te = [], []
    for _ in range(a.repeat):
        tt.append(_timed(lambda: np.tanh(x))[0])
        te.append(_timed(lambda: _drag_array._tanh_pos(x))[0])
    print(f"  tanh on 50,000 values: exp form / numpy tanh "
          f"{statistics.median(e / t for e, t in zip(te, tt)):.2f}")


if __name__ == "__main__":
    main()
