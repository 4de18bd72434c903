"""Tests of fbunit.correlations.terminal."""

import warnings

import numpy as np
import pytest
from fluids.drag import v_terminal

from fbunit.correlations import terminal
from fbunit.errors import InputError, OutOfRangeWarning
from fbunit.registry import REGISTRY

LB, FT = 0.45359237, 0.3048


def test_holdich_problem_3_heywood():
    # Holdich ch. 7 problem 3(ii): 200 um, 1300 kg/m3 in gas of 1.29 kg/m3, 2e-5 Pa s:
    # "U_t = 0.783 m/s (from the Heywood tables - check this)".  fluids' default drag
    # curve gives 0.7773 m/s, 0.7 % lower.  Heywood's tables are read from a printed
    # C_D Re^2 table to ~2-3 significant figures and standard drag curves scatter by a
    # few per cent at Re ~ 10: tolerance 2 %.
    u = terminal.u_t(200e-6, 1300.0, 1.29, 2e-5)
    assert u == pytest.approx(0.783, rel=2e-2)
    assert u == pytest.approx(0.7773, rel=1e-3)  # what fluids gives (stated in the report)


def test_gpsa_example_7_1():
    # GPSA Engineering Data Book, 13th ed., Example 7-1 (quoted in fluids.drag.v_terminal):
    # 150 um drop, 31.2 lb/ft3, gas 2.07 lb/ft3, 0.012 cP: published 0.46 ft/s.  We get
    # 0.449 ft/s (-2.3 %); GPSA reads C' from a chart: tolerance 3 %.
    u = terminal.u_t(150e-6, 31.2 * LB / FT**3, 2.07 * LB / FT**3, 1.2e-5) / FT
    assert u == pytest.approx(0.46, rel=3e-2)


def test_stokes_hand_calculation():
    # Stokes' law, u_t = g d^2 (rho_p - rho_g)/(18 mu), exact at Re_t = 2e-4.
    d, rp, rg, mu = 10e-6, 2500.0, 1.2, 1.8e-5
    expect = 9.80665 * d**2 * (rp - rg) / (18 * mu)
    assert terminal.u_t(d, rp, rg, mu) == pytest.approx(expect, rel=1e-12)
    arr = terminal.u_t(np.array([d, d / 2]), rp, rg, mu)
    np.testing.assert_allclose(arr, [expect, expect / 4], rtol=1e-12)


def test_haider_levenspiel_sphere_form():
    # Haider & Levenspiel (1989) / K&L (1991) eq. (3.33): for spheres the explicit form
    # is u* = [18/d*^2 + 0.591/d*^0.5]^-1 (2.3348 - 1.7439 = 0.5909).  Hand calculation
    # at d* = 10 in air.
    rp, rg, mu, g = 2500.0, 1.2, 1.8e-5, 9.80665
    scale_d = (rg * (rp - rg) * g / mu**2) ** (1 / 3)
    scale_u = (mu * (rp - rg) * g / rg**2) ** (1 / 3)
    d = 10.0 / scale_d
    expect = scale_u / (18 / 100 + 0.591 / 10**0.5)
    got = terminal.u_t(d, rp, rg, mu, method="haider_levenspiel")
    assert got == pytest.approx(expect, rel=2e-4)  # 0.591 vs 0.5909: 1.6e-4 in u*


def test_haider_levenspiel_stokes_limit_and_shape_trend():
    # As d* -> 0, u* -> d*^2/18 (Stokes) for any phi_s; at finite d*, lower sphericity
    # settles slower (H&L 1989, Fig. 6).
    d, rp, rg, mu = 1e-6, 2500.0, 1.2, 1.8e-5  # d* = 0.046: shape term is 0.1 % of 18/d*^2
    stokes = 9.80665 * d**2 * (rp - rg) / (18 * mu)
    assert terminal.u_t(d, rp, rg, mu, phi_s=0.6) == pytest.approx(stokes, rel=2e-3)
    u = terminal.u_t(np.full(3, 500e-6), rp, rg, mu, phi_s=np.array([1.0, 0.8, 0.6]),
                     method="haider_levenspiel")
    assert np.all(np.diff(u) < 0)


def test_default_depends_on_shape():
    d, rp, rg, mu = 300e-6, 2500.0, 1.2, 1.8e-5
    assert terminal.u_t(d, rp, rg, mu, full=True).method == "fluids"
    # issue 11: non-spheres default to the sphere curve times Haider-Levenspiel's shape
    # factor (it was Haider-Levenspiel itself: U_t jumped by up to 18 % at phi_s = 1)
    assert terminal.u_t(d, rp, rg, mu, phi_s=0.7, full=True).method == "fluids_shape_hl"
    assert REGISTRY.default("u_t") == "fluids"


def test_default_is_continuous_at_phi_s_1():
    # issue 11: 300 um sand in air at 850 degC gave 1.919 m/s at phi_s = 1 and 2.045 m/s
    # (+6.6 %; -10 % at 1 cm) at 0.999; the step is now the shape effect of a 0.1 % change
    # in sphericity, at most 1.7439/0.5909 x 0.001 = 0.30 % (H&L's large-d* slope)
    for d in (50e-6, 300e-6, 2e-3, 1e-2):
        a = terminal.u_t(d, 2650.0, 0.372, 4.67e-5)
        b = terminal.u_t(d, 2650.0, 0.372, 4.67e-5, phi_s=0.999)
        assert abs(b / a - 1) < 3.0e-3
    # and it keeps Haider-Levenspiel's shape trend below 1
    u = terminal.u_t(np.full(3, 500e-6), 2500.0, 1.2, 1.8e-5, phi_s=np.array([0.99, 0.8, 0.6]))
    assert np.all(np.diff(u) < 0)


@pytest.mark.parametrize("method", list(terminal.SPHERE_DRAG))
def test_array_matches_per_point(method):
    # Tabulated Re_t(Ar) + Hermite interpolation + one Newton step against one
    # fluids.v_terminal call per point, 1 um - 5 cm in air and 1 um - 2 cm in water.
    # Measured max error ~2e-7 before the Newton step (issue 11 added it, so array designs
    # match scalar ones to 1e-12); the bound stays the one of the tabulation.
    Method = terminal.SPHERE_DRAG[method][0]
    for rp, rg, mu, dmax in ((2500.0, 1.2, 1.8e-5, 0.05), (2650.0, 998.0, 1e-3, 0.02)):
        d = np.geomspace(1e-6, dmax, 2000)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", OutOfRangeWarning)
            arr = terminal.u_t(d, rp, rg, mu, method=method)
        ref = np.array([v_terminal(x, rp, rg, mu, Method=Method) for x in d])
        err = np.max(np.abs(arr / ref - 1))
        assert err < 1e-6


def test_array_monotone_and_scalar_consistent():
    d = np.geomspace(1e-5, 1e-2, 500)
    u = terminal.u_t(d, 2500.0, 1.2, 1.8e-5)
    assert np.all(np.diff(u) > 0)
    assert terminal.u_t(float(d[123]), 2500.0, 1.2, 1.8e-5) == pytest.approx(u[123], rel=1e-6)
    two_d = terminal.u_t(d.reshape(20, 25), 2500.0, 1.2, 1.8e-5)
    np.testing.assert_array_equal(two_d.ravel(), u)


def test_regression_haider_levenspiel_nonsphere():
    # code value: 160 um, phi 0.67, 2600 kg/m3 in air (Haider-Levenspiel was the default for
    # non-spheres until issue 11; named here)
    assert terminal.u_t(160e-6, 2600.0, 1.2, 1.8e-5, phi_s=0.67,
                        method="haider_levenspiel") == pytest.approx(0.88547, rel=1e-4)


@pytest.mark.parametrize(
    "kw, name",
    [(dict(d_p=0.0), "d_p"), (dict(rho_p=1.0), "rho_p"), (dict(mu_g=-1.0), "mu_g"),
     (dict(phi_s=1.5), "phi_s"), (dict(rho_g=-1.0), "rho_g")],
)
def test_bad_input(kw, name):
    a = dict(d_p=1e-4, rho_p=2500.0, rho_g=1.2, mu_g=1.8e-5)
    a.update(kw)
    with pytest.raises(InputError, match=name):
        terminal.u_t(a.pop("d_p"), a.pop("rho_p"), a.pop("rho_g"), a.pop("mu_g"), **a)


def test_sphere_method_refuses_non_sphere():
    with pytest.raises(InputError, match="phi_s"):
        terminal.u_t(1e-4, 2500.0, 1.2, 1.8e-5, phi_s=0.8, method="fluids")


def test_out_of_range_warning():
    with pytest.warns(OutOfRangeWarning, match="phi_s"):
        res = terminal.u_t(1e-4, 2500.0, 1.2, 1.8e-5, phi_s=0.3, full=True)
    assert res.valid is False


@pytest.mark.parametrize("method", ["fluids", "fluids_barati"])
def test_uniform_table_matches_v_terminal_over_random_states(method):
    # the uniform ln Ar table (no per-point solve) against fluids' own secant solve per point,
    # over 4,000 random states from Stokes flow to Re ~ 5e4: fluids' xtol is 1e-12, the table
    # is held to that
    rng = np.random.default_rng(7)
    n = 4000
    d = 10 ** rng.uniform(-5, -2.3, n)
    rp = rng.uniform(500.0, 8000.0, n)
    rg = 10 ** rng.uniform(-1, 1.3, n)
    mu = rng.uniform(1e-5, 5e-5, n)
    got = getattr(terminal, f"u_t_{method}")(d, rp, rg, mu)
    Method = terminal.SPHERE_DRAG[method][0]
    want = np.array([v_terminal(*x, Method=Method) for x in zip(d, rp, rg, mu)])
    np.testing.assert_allclose(got, want, rtol=1e-12)


def test_barati_kernels_match_fluids():
    # the numpy Barati curve, its exp-form tanh and its analytic slope against fluids' scalar
    # drag_sphere (slope by central differences of fluids' function: ~1e-8)
    from fluids.drag import drag_sphere

    from fbunit.correlations import _drag_array as da

    Re = np.geomspace(0.011, 1.9e5, 400)
    cd = np.array([drag_sphere(r, Method="Barati") for r in Re])
    np.testing.assert_allclose(da._barati_array(Re), cd, rtol=1e-14)
    h = 1e-5
    up = np.array([drag_sphere(r * (1 + h), Method="Barati") for r in Re])
    dn = np.array([drag_sphere(r * (1 - h), Method="Barati") for r in Re])
    slope = (np.log(up) - np.log(dn)) / (np.log1p(h) - np.log1p(-h))
    np.testing.assert_allclose(da._barati_dlncd_dlnre(Re), slope, rtol=1e-7, atol=1e-9)
    x = np.linspace(0.0, 40.0, 2001)
    np.testing.assert_allclose(da._tanh_pos(x), np.tanh(x), rtol=0, atol=4e-16)
