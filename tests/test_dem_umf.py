"""The DEM U_mf entry point of ladder Levels 2 and 3 (fbunit.dem.u_mf), its levels, and
the measured rows a DEM can represent."""

from __future__ import annotations

import inspect

import pytest

pytest.importorskip("numba")

from fbunit import ladder  # noqa: E402
from fbunit.cases import DEFAULT  # noqa: E402
from fbunit.errors import InputError  # noqa: E402


def test_entry_point_exists_and_ladder_sees_it():
    import fbunit.dem as dem

    sig = inspect.signature(dem.u_mf)
    assert list(sig.parameters)[:4] == ["d_p", "rho_p", "rho_g", "mu_g"]
    assert sig.parameters["coupling"].kind is inspect.Parameter.KEYWORD_ONLY
    with pytest.raises(InputError, match="coupling"):
        dem.u_mf(1e-3, 2500.0, 1.2, 1.8e-5, coupling="3d")


def test_levels_agree_with_the_docs():
    # Level 2: plug-flow coupling; Level 3: the 2-D gas field (fbunit.dem.umf docstring,
    # README, ladder LEVELS)
    from fbunit.dem import LEVELS, level_of

    assert LEVELS == {"plug": "2", "2d": "3"}
    assert level_of("2d") == "3" and "2-D gas field" in ladder.LEVELS["3"]
    assert "plug-flow" in ladder.LEVELS["2"]
    with pytest.raises(InputError, match="coupling"):
        level_of("3d")


def test_dem_rows_keep_geldart_b_and_name_the_a_rows():
    from fbunit.dem import dem_rows

    data = ladder.load_umf_data()
    r = dem_rows(data)
    # Geldart (1973) groups of the 25 measured rows: silica sand 237 um (4 rows) and
    # diakon 220-318 um (3 rows) are B; diakon below 200 um and the catalysts are A
    assert r.use == [0, 1, 2, 3, 9, 10, 11]
    assert sorted(r.left_out) == [i for i in range(25) if i not in r.use]
    assert {r.groups[i] for i in r.left_out} == {"A"}
    assert "Geldart A rows 4, 5" in r.note()


def test_scene_runs_the_dem_only_when_a_dem_output_is_asked():
    s = ladder.scene(DEFAULT, ["u_mf", "tdh"])
    assert s.level == "0" and not any(r.startswith("dem:") for r in s.ran)
    assert ladder._level_of("u_mf_dem") == "2"


@pytest.mark.slow
def test_u_mf_2d_field_within_15_percent_of_ergun_at_its_eps_mf():
    # issue 5 criterion, applied to the Level-3 (2-D field) sweep: Ergun (1952, fluids)
    # at the DEM's own eps_mf within 15 %
    from fbunit.correlations.umf import u_mf_ergun
    from fbunit.dem import u_mf

    r = u_mf(1e-3, 2500.0, 1.2, 1.8e-5, coupling="2d", full=True)
    assert r.level == "3" and r.coupling == "2d"
    assert r.u_mf == pytest.approx(u_mf_ergun(1e-3, 2500.0, 1.2, 1.8e-5, r.eps_mf), rel=0.15)


@pytest.mark.slow
def test_u_mf_plug_on_a_measured_geldart_b_row():
    # a Geldart B powder of the ladder's measured set: diakon 263 um, 1180 kg/m^3 (Geldart
    # 1973, row 10, measured U_mf 0.0311 m/s).  The bed packs as random sphere packings do
    # (between random close packing, eps = 0.36, Scott & Kilgour 1969, and random loose
    # packing, 0.44, Onoda & Liniger 1990), and the DEM's U_mf is Ergun's (1952) at that
    # eps_mf within 15 % (the issue-5 criterion); the comparison with the measured U_mf
    # is benchmarks/bench_ladder_dem.py
    from fbunit.correlations.umf import u_mf_ergun
    from fbunit.dem import u_mf

    d = ladder.load_umf_data().loc[10]
    r = u_mf(d.d_p, d.rho_p, d.rho_g, d.mu_g, full=True)
    assert r.level == "2"
    assert 0.36 <= r.eps_mf <= 0.44
    assert r.u_mf == pytest.approx(u_mf_ergun(d.d_p, d.rho_p, d.rho_g, d.mu_g, r.eps_mf),
                                   rel=0.15)  # fmt: skip


def test_packing_knobs_are_checked_and_a_size_spread_keeps_the_sauter_mean():
    # consistency check (no published number): the log-normal sample of a size spread
    # has the requested Sauter mean d_32 = sum d^3 / sum d^2 to rounding
    import numpy as np

    from fbunit.dem.scene import sample_sizes
    from fbunit.dem.umf import column_scene, sauter_median

    with pytest.raises(InputError, match="mu"):
        column_scene(237e-6, 2650.0, 1.2, 1.8e-5, mu=-0.1)
    with pytest.raises(InputError, match="sigma_g"):
        column_scene(237e-6, 2650.0, 1.2, 1.8e-5, sigma_g=2.5)
    sc, _ = column_scene(237e-6, 2650.0, 1.2, 1.8e-5, sigma_g=1.3, mu=0.6)
    d = sample_sizes(sc.n_particles, sc.d_p, sc.sigma_g, sc.seed)
    assert float((d**3).sum() / (d**2).sum()) == pytest.approx(237e-6, rel=1e-12)
    assert sc.dt is None and sc.contact.mu == 0.6 and sc.contact.mu_wall == 0.0
    assert sauter_median(1e-3, 1.0, 10, 0) == pytest.approx(1e-3, rel=1e-15)
    assert np.all(d > 0)


def test_packing_protocol_and_branch_are_checked():
    from fbunit.dem.umf import PACKINGS, column_scene, u_mf

    assert set(PACKINGS) == {"defluidised", "poured"}
    with pytest.raises(InputError, match="packing"):
        u_mf(263e-6, 1180.0, 1.2, 1.8e-5, packing="tapped")
    sc, _ = column_scene(263e-6, 1180.0, 1.2, 1.8e-5)
    with pytest.raises(InputError, match="branch"):
        sc.run(u_values=[0.01, 0.02], branch="sideways")


@pytest.mark.slow
def test_poured_bed_packs_as_poured_spheres_do():
    # a bed settled with friction (mu = 0.3) is a loose random packing: Scott (1960,
    # Nature 188, 908) measured eps = 0.40 for spheres poured into a container, and
    # random loose packing ends at eps = 0.445 (Onoda & Liniger 1990); the DEM's U_mf
    # on the increasing branch is then Ergun's (1952) at that eps within 15 % (the
    # issue-5 criterion).  Diakon 263 um (Geldart 1973, row 10).
    from fbunit.correlations.umf import u_mf_ergun
    from fbunit.dem import u_mf

    d = ladder.load_umf_data().loc[10]
    r = u_mf(d.d_p, d.rho_p, d.rho_g, d.mu_g, packing="poured", full=True)
    assert r.packing == "poured"
    assert 0.39 <= r.eps_mf <= 0.445
    assert r.u_mf == pytest.approx(u_mf_ergun(d.d_p, d.rho_p, d.rho_g, d.mu_g, r.eps_mf),
                                   rel=0.15)  # fmt: skip


def test_a_sweep_that_never_fluidises_says_so_and_gives_no_calibration():
    # the velocities stay below U_mf: dP never reaches the bed weight, so the U_mf read
    # off the packed line is an extrapolation, flagged and refused as a calibration
    import math

    import numpy as np

    from fbunit.dem.calibration import calibration_from_sweep
    from fbunit.dem.umf import column_scene
    from fbunit.errors import OutOfRangeWarning

    sc, guess = column_scene(1e-3, 2500.0, 1.2, 1.8e-5, n_particles=100)
    tau = math.sqrt(1e-3 / 9.81)
    with pytest.warns(OutOfRangeWarning, match="never fluidised"):
        r = sc.run(u_values=guess * np.array([0.2, 0.4, 0.6]), t_settle=10 * tau,
                   t_relax=2 * tau, t_avg=2 * tau)  # fmt: skip
    assert not r.fluidised and "extrapolated" in r.note
    with pytest.raises(InputError, match="never fluidised"):
        calibration_from_sweep(r)


def test_ladder_dem_rung_leaves_out_a_sweep_that_never_fluidised(monkeypatch):
    # a never-fluidised sweep has no U_mf: the rung names the row and why, and keeps
    # neither its number nor (through the sweeps it returns) a calibration from it
    import numpy as np

    import fbunit.dem
    from fbunit.dem.result import SweepResult
    from fbunit.ladder.dem import dem_rung

    def fake(d_p, rho_p, rho_g, mu_g, *, coupling, full):
        z = np.zeros(2)
        return SweepResult(u_up=z, dp_up=z, eps_up=z, h_up=z, u_down=z, dp_down=z,
                           eps_down=z, h_down=z, weight=1.0, u_mf=0.05, eps_mf=0.4,
                           inputs={}, fluidised=d_p > 250e-6,
                           note="the bed never fluidised on the down branch")  # fmt: skip

    monkeypatch.setattr(fbunit.dem, "u_mf", fake)
    data = ladder.load_umf_data()
    inputs = [dict(d_p=r.d_p, rho_p=r.rho_p, rho_g=r.rho_g, mu_g=r.mu_g,
                   eps_mf=None) for r in data.itertuples()]  # fmt: skip
    row, sweeps = dem_rung("plug", data, inputs, data["u_mf"].to_numpy())
    assert sorted(sweeps) == [10, 11]  # Diakon 263 and 318 um; the 220 um and sand are out
    assert row["n"] == 2
    assert "5 row(s) failed" in row["note"] and "does not apply" in row["note"]
