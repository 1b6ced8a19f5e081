"""The shipped aerofoil tables (heliflight/aircraft/aerofoils/*.c81): rebuilt by their derivation
(derivation/aerofoil.py) byte for byte, and checked against closed forms typed here: the
Prandtl-Glauert lift slope, Viterna-Corrigan's C_D,max at 90 deg, Korn's drag rise, the NACA
0012's symmetry, continuity over the whole circle and smoothness across +-180 deg."""

import math

import numpy as np
import pytest

from derivation.aerofoil import AEROFOILS, section_table
from heliflight.aerofoil import AEROFOIL_DIR, AerofoilTable, c81_text, load_aerofoil

# The table's print precision (F7.4): a value read back is within this of the unrounded one.
HALF_ULP = 0.5e-4


def _file(name):
    return AEROFOIL_DIR / AEROFOILS[name].file


@pytest.mark.parametrize("name", sorted(AEROFOILS))
def test_shipped_table_is_its_derivation(name):
    """`python -m derivation.aerofoil --write` rebuilds the shipped file exactly."""
    section = AEROFOILS[name]
    table = AerofoilTable(section.title, "rebuilt", *section_table(section))
    assert c81_text(table) == _file(name).read_text(), (
        f"{_file(name)} differs from its derivation: run `python -m derivation.aerofoil --write`"
    )


def _slope(table, j, degrees=3.0):
    """Central difference of c_l over +-degrees at Mach column j (table points)."""
    alpha = np.rad2deg(table.alpha_grid)
    up, down = (int(np.flatnonzero(np.isclose(alpha, s * degrees))[0]) for s in (1, -1))
    return (table.c_l[up, j] - table.c_l[down, j]) / math.radians(2 * degrees)


@pytest.mark.parametrize(
    ("name", "a_0"),
    [
        ("naca0012", 2 * math.pi),  # thin-aerofoil theory
        ("naca23012", 6.113),  # the Bo105 file's lift_curve_slope (checked below)
    ],
)
def test_attached_lift_slope_is_prandtl_glauert(name, a_0):
    table = load_aerofoil(_file(name), full_range=True)
    tolerance = 2 * HALF_ULP / math.radians(6.0)  # two rounded values over 6 deg
    for j, mach in enumerate(table.mach_grid):
        if mach <= 0.7:  # below the drag-divergence Mach number at c_l = 0 (0.75)
            assert _slope(table, j) == pytest.approx(a_0 / math.sqrt(1 - mach**2), abs=tolerance)


def test_naca23012_slope_is_the_bo105_files():
    from heliflight.aircraft import load_aircraft

    bo105 = load_aircraft("bo105")
    assert AEROFOILS["naca23012"].a_0[0] == bo105.parameter("lift_curve_slope")
    assert bo105.blade_element.aerofoil.name == AEROFOILS["naca23012"].file


def test_viterna_corrigan_flat_plate_drag_at_90_deg():
    table = load_aerofoil(_file("naca0012"), full_range=True)
    i = int(np.flatnonzero(np.isclose(np.rad2deg(table.alpha_grid), 90.0))[0])
    c_d_max = 1.11 + 0.018 * 15.0  # Viterna & Corrigan (1982), AR = 15
    assert table.c_d[i, 0] == pytest.approx(c_d_max, abs=HALF_ULP)
    assert table.c_d[i, 0] == pytest.approx(table.c_d[:, 0].max(), abs=HALF_ULP)
    # at 90 deg the lift of the flat plate is zero (A_1 sin 180 + A_2 cos^2 90 / sin 90)
    assert table.c_l[i, 0] == pytest.approx(0.0, abs=HALF_ULP)


def test_korn_drag_rise_at_zero_lift():
    table = load_aerofoil(_file("naca0012"), full_range=True)
    i = int(np.flatnonzero(np.isclose(np.rad2deg(table.alpha_grid), 0.0))[0])
    m_crit = 0.87 - 0.12 - (0.1 / 80) ** (1 / 3)  # Korn (kappa_A = 0.87, t/c = 0.12), Lock
    for j, mach in enumerate(table.mach_grid):
        rise = 20 * max(mach - m_crit, 0.0) ** 4
        assert table.c_d[i, j] == pytest.approx(0.0060 + rise, abs=HALF_ULP)


def test_naca0012_is_symmetric():
    table = load_aerofoil(_file("naca0012"), full_range=True)
    np.testing.assert_array_equal(table.alpha_grid, -table.alpha_grid[::-1])
    np.testing.assert_array_equal(table.c_l, -table.c_l[::-1])
    np.testing.assert_array_equal(table.c_d, table.c_d[::-1])
    np.testing.assert_array_equal(table.c_m, -table.c_m[::-1])
    attached = np.abs(table.alpha_grid) <= math.radians(8)
    assert np.all(table.c_m[attached] == 0.0)  # thin aerofoil: c_m,c/4 = 0 attached


@pytest.mark.parametrize("name", sorted(AEROFOILS))
def test_continuous_over_the_circle_and_smooth_across_180_deg(name):
    """On a 0.01-deg grid the unrounded coefficients change by at most a bounded slope times the
    step (no jump anywhere, across +-180 deg included); and the lift slope and the drag are the
    same on either side of +-180 deg."""
    section = AEROFOILS[name]
    step = 0.01
    alpha_deg = np.linspace(-180.0, 180.0, 36001)
    _, mach, c_l, c_d, c_m = section_table(section, alpha_deg)
    for c in (c_l, c_d, c_m):
        jumps = np.abs(np.diff(np.vstack([c, c[:1]]), axis=0))  # the last step wraps to -180
        assert jumps.max() < 25.0 * math.radians(step)  # |dc/dalpha| < 25 per rad
        np.testing.assert_allclose(c[0], c[-1], atol=1e-12)  # -180 and 180 deg agree
    # C1 across the wrap: one-sided slopes at 180 deg and -180 deg agree (a corner would differ
    # by O(0.1-1) per rad; a smooth curve by its curvature times the step). Below Korn's critical
    # Mach number at c_l = 0 (0.64): above it |c_l| gives c_d a stated corner at c_l = 0.
    below = mach < 0.6
    h = math.radians(step)
    for c in (c_l, c_d, c_m):
        left, right = (c[-1] - c[-2]) / h, (c[1] - c[0]) / h
        np.testing.assert_allclose(left[below], right[below], atol=0.05)


def test_naca23012_camber():
    table = load_aerofoil(_file("naca23012"), full_range=True)
    alpha = np.rad2deg(table.alpha_grid)
    zero = int(np.flatnonzero(alpha == 0.0)[0])
    # c_l(0) = a_0 (0 - alpha_0L) at M = 0, alpha_0L = -1.2 deg; c_m = c_m0 attached
    assert table.c_l[zero, 0] == pytest.approx(6.113 * math.radians(1.2), abs=HALF_ULP)
    assert table.c_m[zero, 3] == pytest.approx(-0.010, abs=HALF_ULP)
    assert table.c_l[:, 0].max() == pytest.approx(1.7, abs=0.01)  # c_l,max, at a table point
