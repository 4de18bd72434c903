"""Speed work (issue 17): the faster paths give the same numbers as the plain ones.

No test here asserts a wall-clock time; the timings are in benchmarks/ (benchmarks/README.md).
"""

import numpy as np
import pytest

from fbunit.properties import Fluid
from fbunit.properties.base import CORE_PROPERTIES, PROPERTIES

T_GRID, P_GRID = np.meshgrid(np.linspace(280.0, 900.0, 7), np.linspace(1e5, 30e5, 5))


def _all(fluid, order):
    return {p: np.asarray(getattr(fluid, p)) for p in order}


@pytest.mark.parametrize("name", ["air", "Water", "CO2"])
@pytest.mark.parametrize("state", [(T_GRID, P_GRID), (500.0, 2e5)])
def test_core_properties_first_then_the_rest_same_numbers(name, state):
    # reading rho first evaluates rho, mu and phase only; reading cp later evaluates the
    # rest; the numbers are those of one evaluation of every property
    T, P = state
    f = Fluid(name, T=T, P=P)
    assert np.all(f.rho > 0)
    assert set(f._values) == set(CORE_PROPERTIES)
    lazy = _all(f, ("cp", "k", "h", "rho", "mu", "phase"))
    assert set(f._values) == set(PROPERTIES)
    impl = Fluid(name, T=T, P=P)._impl
    if np.ndim(T):
        full = impl.evaluate(np.ravel(T), np.ravel(P))  # the old path: all six at once
    else:
        full = impl.evaluate(T, P)
    for p in PROPERTIES:
        np.testing.assert_array_equal(np.ravel(lazy[p]), np.ravel(full[p]))
        assert np.shape(lazy[p]) == np.shape(T)


def test_first_read_outside_the_core_evaluates_everything_once():
    f = Fluid("air", T=T_GRID, P=P_GRID)
    assert np.all(f.cp > 0)
    assert set(f._values) == set(PROPERTIES)
    assert f.phase.dtype == np.array(["supercritical"]).dtype  # as before: '<U12'


def test_mixed_phases_named_per_point():
    # water at 1 bar: liquid at 300 K, gas at 500 K, in one array
    f = Fluid("Water", T=np.array([300.0, 500.0, 300.0]), P=1e5)
    assert f.phase.tolist() == ["liquid", "gas", "liquid"]
    assert f.is_liquid.tolist() == [True, False, True]


# --- design tables: the assembly shortcuts give the frame the plain path gave -------------


def test_table_same_frame_in_one_chunk_and_in_many():
    import pandas as pd

    from fbunit.table import design_table

    T, P = np.linspace(300.0, 1200.0, 6), np.linspace(1e5, 20e5, 5)
    one = design_table("default", T=T, P=P, d_p=[60e-6, 2e-3])
    many = design_table("default", T=T, P=P, d_p=[60e-6, 2e-3], chunk_size=7)
    # equal to the precision of the array u_t solve: its table spans each chunk's own range of
    # Ar and one Newton step brings it to ~1e-13 of the exact root (correlations.terminal), so
    # the chunking shows in the last digits of u_t and what follows from it; the elutriation
    # constants are steep exponentials of u_t/u0, which amplify that to a few 1e-12
    pd.testing.assert_frame_equal(one, many, check_exact=False, rtol=1e-10, atol=0.0)
    drop = ("warnings",)  # warnings are per chunk ("at 3 of 30 points")
    assert {k: v for k, v in one.attrs.items() if k not in drop} == {
        k: v for k, v in many.attrs.items() if k not in drop
    }
    assert one["regime"].dtype == pd.Series(np.array(["a"], dtype=object)).dtype
    # out-of-range labels per point, whatever the chunking (several distinct patterns here)
    assert one["out_of_range"].nunique() > 1


def test_failed_chunk_leaves_text_columns_missing_not_the_string_nan():
    from fbunit.table import design_table

    # 7000 K is above CoolProp's range for air: its one-point chunk fails as a whole
    df = design_table("default", T=[300.0, 7000.0, 900.0], P=[1e5], chunk_size=1)
    assert df["error"].notna().tolist() == [False, True, False]
    assert df["regime"].isna().tolist() == [False, True, False]
    assert df["regime"].iloc[0] == "bubbling"


def test_design_table_reads_only_the_core_properties(monkeypatch):
    # the table's property loop is one update and rho, mu, phase per point: the six-property
    # loop (cp, k, h as well) must not run for a bed design
    from fbunit.properties.coolprop_backend import CoolPropBackend
    from fbunit.table import design_table

    T_table, P_table = np.linspace(400.0, 900.0, 4), [1e5, 3e5]
    full = CoolPropBackend._array
    others = []

    def refuse(self, T, P):
        # the blower's cp nodes at the intake state are the one six-property call a design
        # makes (a few states, not the table's)
        if np.isin(T, T_table).any() or np.isin(P, P_table).any():
            raise AssertionError("the design table evaluated cp, k and h at its states")
        others.append(np.size(T))
        return full(self, T, P)

    monkeypatch.setattr(CoolPropBackend, "_array", refuse)
    df = design_table("default", T=T_table, P=P_table)
    assert df["error"].isna().all() and len(df) == 8
    assert sum(others) < 50  # the intake's cp nodes, 20 K apart


# --- the command line: no CoolProp or thermo where a command needs neither ----------------


@pytest.mark.parametrize("argv", [["--help"], ["methods"], ["methods", "u_mf"], ["size", "--help"]])
def test_cli_commands_that_need_no_fluid_import_neither_coolprop_nor_thermo(argv):
    import subprocess
    import sys

    code = (
        "import contextlib, io, sys\n"
        "from fbunit.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    try:\n"
        f"        main({argv!r})\n"
        "    except SystemExit:\n"
        "        pass\n"
        "print(sorted(m for m in ('CoolProp', 'thermo') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "[]"
