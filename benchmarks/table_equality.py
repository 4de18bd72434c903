"""Are two trees' design tables the same?  For speed work that must keep every number.

Builds the design tables of six cases (the default grid; u_ratio 0.5-200; an FCC powder; 1-3 mm
spheres; D_t and H_mf axes; a porous plate) and either saves them or compares them, column by
column (largest relative difference of each float column, NaN patterns, text, dtypes) and attrs
(units, methods, references, warnings), with a saved set:

    git worktree add /tmp/before <rev>
    (cd /tmp/before && python benchmarks/table_equality.py --save /tmp/before.pkl)
    python benchmarks/table_equality.py --against /tmp/before.pkl
"""

from __future__ import annotations

import argparse
import copy
import warnings

import numpy as np
import pandas as pd

from fbunit.cases import DEFAULT
from fbunit.table import design_table


def tables() -> dict[str, pd.DataFrame]:
    warnings.simplefilter("ignore")
    T, P = np.linspace(300, 1200, 30), np.linspace(1e5, 20e5, 20)

    def var(**kw):
        c = copy.deepcopy(DEFAULT)
        c.update(kw)
        return c

    fcc = {"name": "FCC", "rho_p": 1500.0, "phi_s": 1.0,
           "psd": ([40e-6, 60e-6, 80e-6, 100e-6], [0.2, 0.3, 0.3, 0.2])}
    coarse = {"name": "coarse", "rho_p": 2500.0, "phi_s": 1.0,
              "psd": ([1e-3, 2e-3, 3e-3], [0.3, 0.4, 0.3])}
    cases = {
        "default": (DEFAULT, {}),
        "u_ratio": (DEFAULT, {"u_ratio": [0.5, 1.0, 1.05, 3, 8, 20, 60, 200]}),
        "fcc": (var(solids=fcc, D_t=1.0, H_mf=2.0), {"u_ratio": [1.5, 5, 30, 100]}),
        "coarse": (var(solids=coarse, D_t=0.3, H_mf=1.0), {"u_ratio": [1.1, 2, 4]}),
        "D_t, H_mf": (DEFAULT, {"D_t": [0.1, 0.5, 3.0], "H_mf": [0.2, 2.0]}),
        "porous": (var(distributor="porous"), {}),
    }
    return {name: design_table(case, T=T if not axes else T[::6], P=P if not axes else P[::5],
                               **axes)
            for name, (case, axes) in cases.items()}


def _text(s: pd.Series) -> np.ndarray:
    return s.astype(object).where(s.notna(), "<NA>").astype(str).to_numpy()


def compare(a: dict[str, pd.DataFrame], b: dict[str, pd.DataFrame]) -> int:
    problems, worst = 0, (0.0, "")
    for k in a:
        x, y = a[k], b[k]
        if list(x.columns) != list(y.columns):
            print(f"{k}: columns differ: {sorted(set(x.columns) ^ set(y.columns))}")
            problems += 1
            continue
        for c in x.columns:
            u, w = x[c], y[c]
            if u.dtype != w.dtype:
                print(f"{k} {c}: dtype {u.dtype} vs {w.dtype}")
                problems += 1
            if u.dtype.kind == "f":
                uu, ww = u.to_numpy(), w.to_numpy()
                if not np.array_equal(np.isnan(uu), np.isnan(ww)):
                    print(f"{k} {c}: NaN pattern differs")
                    problems += 1
                ok = ~np.isnan(uu)
                if ok.any():
                    r = float(np.max(np.abs(uu[ok] - ww[ok]) / np.maximum(np.abs(uu[ok]), 1e-300)))
                    worst = max(worst, (r, f"{k} {c}"))
            elif not (_text(u) == _text(w)).all():
                print(f"{k} {c}: text differs")
                problems += 1
        for key in ("units", "methods", "references", "axes", "n_failed", "warnings"):
            if x.attrs.get(key) != y.attrs.get(key):
                print(f"{k}: attrs[{key!r}] differ")
                problems += 1
    print(f"{problems} differences in text, dtypes, NaN patterns and attrs; largest relative "
          f"difference of a number {worst[0]:.1e} ({worst[1] or '-'})")
    return problems


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--save", help="write this tree's tables to this pickle")
    g.add_argument("--against", help="compare this tree's tables with this pickle")
    a = ap.parse_args()
    if a.save:
        pd.to_pickle(tables(), a.save)
        return
    raise SystemExit(1 if compare(pd.read_pickle(a.against), tables()) else 0)


if __name__ == "__main__":
    main()
