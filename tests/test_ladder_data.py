"""The measured data sets in fbunit/data and the ladder comparisons that use them."""

from __future__ import annotations

import csv
import math
import re
from pathlib import Path

import numpy as np
import pytest

from fbunit import ladder
from fbunit.errors import InputError
from fbunit.registry import REGISTRY


def _n_rows(path):
    with path.open("r", newline="") as f:
        return sum(1 for _ in csv.DictReader(f))


@pytest.mark.parametrize("loader, path, cols", [
    (ladder.load_umf_data, ladder.DATA_FILE,
     ["d_p", "rho_p", "T", "P", "rho_g", "mu_g", "u_mf"]),
    (ladder.load_rz_data, ladder.RZ_DATA_FILE,
     ["d_p", "rho_p", "rho_l", "mu_l", "T", "D_t", "u_t", "u_i", "n"]),
    (ladder.load_bed_expansion_data, ladder.BED_EXPANSION_FILE,
     ["d_p", "rho_p", "rho_g", "mu_g", "width", "depth", "H_0", "u0", "H"]),
])
def test_loaders_read_every_row_with_finite_positive_si_columns(loader, path, cols):
    d = loader()
    assert len(d) == _n_rows(path)
    for c in cols:
        v = d[c].to_numpy(float)
        assert np.all(np.isfinite(v)) and np.all(v > 0), c


def test_data_sizes_per_source():
    # 4 huang2023 + 21 geldart1973 U_mf rows; 16 + 13 Richardson-Zaki runs (Tables III, IV).
    u = ladder.load_umf_data()
    assert dict(u["source"].value_counts()) == {"geldart1973": 21, "huang2023": 4}
    rz = ladder.load_rz_data()
    assert len(rz) == 29 and int(rz["is_oil"].sum()) == 8


def test_every_data_source_is_cited_in_readme():
    text = (ladder.DATA_DIR / "README.md").read_text()
    for d in (ladder.load_umf_data(), ladder.load_rz_data(), ladder.load_bed_expansion_data()):
        for s in set(d["source"]):
            assert f"**{s}**" in text, s


def test_geldart_1973_rows_as_printed():
    # Geldart (1973) Powder Technol. 7, Table 1 p. 288: Diakon d_sv 78 um, U_0 0.52 cm/s;
    # spent catalyst d_sv 115 um, U_0 0.4 cm/s (the one value printed to one figure).
    g = ladder.load_umf_data()
    g = g[g["source"] == "geldart1973"]
    first, last = g.iloc[0], g.iloc[-1]
    assert (first["d_p"], first["rho_p"], first["u_mf"]) == (78e-6, 1180.0, 0.0052)
    assert (last["d_p"], last["rho_p"], last["u_mf"]) == (115e-6, 1500.0, 0.004)
    assert np.all(g["mu_g"] == 1.8e-5)
    # the same table's U_MB (measured) and eps_MB (reported): Diakon 78 um U_MB 0.85 cm/s,
    # eps_MB 0.542; spent catalyst 115 um U_MB 0.84 cm/s, eps_MB 0.610
    assert (first["u_mb"], first["eps_mb"]) == (0.0085, 0.542)
    assert (last["u_mb"], last["eps_mb"]) == (0.0084, 0.610)
    assert np.all(g["u_mb"] >= g["u_mf"])  # U_MB >= U_0 in every printed row
    assert g["u_mb"].notna().all() and ladder.load_umf_data().query(
        "source == 'huang2023'")["u_mb"].isna().all()


def test_voidage_at_umf_only_where_the_source_gives_it():
    # Geldart (1973) Table 1: the Diakon cuts 210-250, 250-300 and 300-350 um bubble at
    # U_mf (U_MB / U_0 = 2.51/2.44, 3.11/3.11, 4.11/4.11), so their eps_MB (0.442, 0.444,
    # 0.444) is the voidage at U_mf; every other row (U_MB / U_0 >= 1.05, or no U_MB)
    # gives none.
    from fbunit.ladder.data import eps_mf_reported

    d = ladder.load_umf_data()
    e = eps_mf_reported(d)
    given = d[e.notna()]
    assert list(given["material"]) == ["diakon"] * 3
    assert list(given["d_p"]) == [220e-6, 263e-6, 318e-6]
    assert list(e[e.notna()]) == [0.442, 0.444, 0.444]
    # a measured eps_mf column wins over the rule
    d2 = d.copy()
    d2.loc[d2.index[0], "eps_mf"] = 0.41
    assert eps_mf_reported(d2).iloc[0] == 0.41


def test_default_umf_method_mape_within_wen_yu_1966_stated_standard_deviation():
    # Wen & Yu (1966) AIChE J. 12, 610-612, Table 1 p. 611: standard deviation of their
    # eq. (1) over 284 literature points 34 % (average deviation +-25 %, stated in the text).
    # For errors of either sign the mean absolute error is below the RMS, so a default
    # correlation that is as good on data nobody tuned it to as Wen & Yu found on theirs
    # must have MAPE < 34 % on all measured rows (25 rows, two sources).
    m = REGISTRY.default("u_mf")
    t = ladder.umf_ladder(methods=[m], timing=False, dem=False)
    row = t[t["method"] == m].iloc[0]
    assert row["n"] == 25
    assert row["mape_pct"] < 34.0


def test_regression_default_umf_is_lowest_mape_closed_form_on_all_data():
    t = ladder.umf_ladder(timing=False, dem=False)
    m, why = ladder.recommend_default(t)
    assert m == REGISTRY.default("u_mf") == "wen_yu"
    assert "25 measured points" in why


def test_regression_umf_by_source():
    t = ladder.umf_ladder_by_source(methods=["wen_yu", "ergun", "grace"])
    wy = t[t["method"] == "wen_yu"].iloc[0]
    assert wy["mape_huang2023"] == pytest.approx(15.75, abs=0.05)
    assert wy["mape_geldart1973"] == pytest.approx(33.29, abs=0.05)
    assert wy["mape_all"] == pytest.approx(30.49, abs=0.05)
    assert list(t["method"])[0] == "wen_yu"


def test_regression_rz_expansion_ladder():
    t = ladder.rz_expansion_ladder(timing=False).set_index("method")
    assert set(t.index) == set(REGISTRY.methods("rz_n"))
    assert t.loc["richardson_zaki_1954", "mape_pct"] == pytest.approx(3.99, abs=0.02)
    assert t.loc["holdich", "mape_pct"] == pytest.approx(5.27, abs=0.02)
    assert t.loc["holdich", "eps_mape_pct"] == pytest.approx(8.13, abs=0.02)
    # Khan-Richardson's wall factor is not positive for 13 of the 29 runs (d_p/D_t > 0.0391).
    assert t.loc["khan_richardson", "n"] == 16
    assert "not evaluated" in t.loc["khan_richardson", "note"]
    # The 1954 correlation was fitted to these runs: the table must say so.
    assert "fitted to these very runs" in t.loc["richardson_zaki_1954", "note"]
    assert "fitted to these very runs" not in t.loc["khan_richardson", "note"]
    for c in ("mape_pct", "worst_pct", "eps_mape_pct", "eps_worst_pct", "ut_mape_pct"):
        assert np.all(np.isfinite(t[c].to_numpy(float)))


def test_terminal_velocity_against_richardson_zaki_1954_measured():
    # Richardson & Zaki (1954) Tables III-IV (reprint p. S91): measured terminal velocities
    # V_0 of 29 runs (spheres, 0.25-6.35 mm, water, glycerol-water, oils).  The registry
    # default u_t must be within 10 % on average: the printed V_0 carry 3-4 figures, one is
    # inconsistent with its own log by 2.6 % (transcription flag), and the runs include wall
    # ratios d/D up to 0.17, which slow the particle without any wall term in u_t.
    t = ladder.rz_expansion_ladder(timing=False)
    assert float(t["ut_mape_pct"].iloc[0]) < 10.0


def test_rz_ladder_without_oil_and_bad_input():
    t = ladder.rz_expansion_ladder(include_oil=False, timing=False)
    assert int(t.set_index("method").loc["holdich", "n"]) == 21
    with pytest.raises(InputError, match="eps_points"):
        ladder.rz_expansion_ladder(eps_points=[0.5, 1.2], timing=False)
    with pytest.raises(InputError, match="path"):
        ladder.load_rz_data("/nonexistent/rz.csv")
    with pytest.raises(InputError, match="path"):
        ladder.load_bed_expansion_data("/nonexistent/be.csv")


def test_regression_bed_expansion_data_ladder():
    t = ladder.bed_expansion_data_ladder(timing=False).set_index("level")
    # Khawaja (2015) case B: H/H_0 = 0.05/0.03 measured.
    assert t.loc["0", "mape_pct"] == pytest.approx(16.69, abs=0.05)
    assert t.loc["1", "mape_pct"] == pytest.approx(20.32, abs=0.05)
    assert all(math.isfinite(x) for x in t["mape_pct"])
    with pytest.raises(InputError, match="eps_mf"):
        ladder.bed_expansion_data_ladder(eps_mf=1.5, timing=False)
    with pytest.raises(InputError, match="A_0"):
        ladder.bed_expansion_data_ladder(A_0=0.0, timing=False)


# --- package data (issue 9): the data ship in the package, nothing reads tests/ ----------------

PACKAGE = Path(ladder.__file__).resolve().parent
while PACKAGE.name != "fbunit":
    PACKAGE = PACKAGE.parent


def test_data_files_are_package_data_not_test_files():
    for f in (ladder.DATA_FILE, ladder.RZ_DATA_FILE, ladder.BED_EXPANSION_FILE):
        assert f.is_file()
        assert Path(str(f)).resolve().parent == PACKAGE / "data", f
    assert (ladder.DATA_DIR / "README.md").is_file()


def test_no_package_module_reads_the_tests_folder():
    # an installed wheel has no tests/ folder: no module may build a path into it
    pattern = re.compile(r"""["']tests["']|tests/data""")
    offenders = [str(p.relative_to(PACKAGE)) for p in PACKAGE.rglob("*.py")
                 if pattern.search(p.read_text(encoding="utf-8"))]
    assert offenders == []


def test_loaders_accept_a_user_path(tmp_path):
    # a user's own CSV with the same columns (here a copy of the package's) reads the same
    own = tmp_path / "umf.csv"
    own.write_text(ladder.DATA_FILE.read_text(encoding="utf-8"), encoding="utf-8")
    a, b = ladder.load_umf_data(own), ladder.load_umf_data(str(own))
    assert a.equals(b) and a.equals(ladder.load_umf_data())
