"""The C81 reader and writer (heliflight.aerofoil) and the emitted table lookup
(generated/aerofoil.py section_coefficients), against independent interpolation (scipy) and a
hand-made file."""

import math

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from heliflight.aerofoil import (
    AerofoilTable,
    load_aerofoil,
    read_c81,
    write_c81,
)
from heliflight.errors import InputError
from heliflight.generated.aerofoil import section_coefficients, tip_loss

pytestmark = pytest.mark.nojit

# Written by hand from the format (heliflight.aerofoil's docstring): 11 Mach numbers for c_l (a
# continuation line of two), 2 for c_d, 1 for c_m; values running together in full columns.
HAND_MADE = """\
HAND MADE TEST SECTION        11 3 2 2 1 3
         0.000  0.100  0.200  0.300  0.400  0.500  0.600  0.700  0.800
         0.850  0.900
-180.00 0.0000 0.0100 0.0200 0.0300 0.0400 0.0500 0.0600 0.0700 0.0800
        0.0850 0.0900
   0.00 0.1000 0.1100 0.1200 0.1300 0.1400 0.1500 0.1600 0.1700 0.1800
        0.1850 0.1900
 180.00-1.2345-1.2345-1.2345-1.2345-1.2345-1.2345-1.2345-1.2345-1.2345
       -1.2345-1.2345
         0.000  0.500
 -10.00 0.0100 0.0200
  10.00 0.0300 0.0400
         0.300
-180.00 0.0010
   5.00-0.0020
 180.00 0.0030
"""


def _hand_made(tmp_path):
    path = tmp_path / "hand.c81"
    path.write_text(HAND_MADE)
    return path


def test_hand_made_file_reads_by_columns(tmp_path):
    data = read_c81(_hand_made(tmp_path))
    assert data.name == "HAND MADE TEST SECTION"
    assert data.c_l.mach.tolist() == [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9]
    assert data.c_l.alpha_deg.tolist() == [-180.0, 0.0, 180.0]
    assert data.c_l.values[0].tolist() == [
        0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.085, 0.09
    ]  # fmt: skip
    assert np.all(data.c_l.values[2] == -1.2345)
    assert data.c_d.mach.tolist() == [0.0, 0.5]
    assert data.c_d.values.tolist() == [[0.01, 0.02], [0.03, 0.04]]
    assert data.c_m.mach.tolist() == [0.3]
    assert data.c_m.alpha_deg.tolist() == [-180.0, 5.0, 180.0]
    assert data.c_m.values[:, 0].tolist() == [0.001, -0.002, 0.003]


def test_union_grid_resampling_is_exact_for_bilinear_data(tmp_path):
    """load_aerofoil's common grid reproduces each table's own bilinear interpolant (clamped in
    Mach) at random points, through the emitted lookup."""
    path = _hand_made(tmp_path)
    data, table = read_c81(path), load_aerofoil(path, full_range=False)
    assert table.mach_grid.tolist() == sorted({*data.c_l.mach, *data.c_d.mach, *data.c_m.mach})
    assert np.rad2deg(table.alpha_grid).tolist() == pytest.approx([-180, -10, 0, 5, 10, 180])
    rng = np.random.default_rng(3)
    for name in ("c_l", "c_d", "c_m"):
        own = getattr(data, name)
        a, m = np.deg2rad(own.alpha_deg), own.mach
        for _ in range(200):
            alpha, mach = rng.uniform(-math.pi, math.pi), rng.uniform(-0.2, 1.1)
            ac, mc = np.clip(alpha, a[0], a[-1]), np.clip(mach, m[0], m[-1])
            if m.size == 1:
                expected = np.interp(ac, a, own.values[:, 0])
            else:
                expected = RegularGridInterpolator((a, m), own.values)((ac, mc)).item()
            got = section_coefficients(alpha, mach, *table.arrays())
            assert got[("c_l", "c_d", "c_m").index(name)] == pytest.approx(expected, abs=1e-12)


def _random_table(rng, n_alpha=40, n_mach=7):
    inner = np.sort(rng.choice(np.arange(-179.0, 180.0), n_alpha - 2, replace=False))
    alpha = np.deg2rad(np.r_[-180.0, inner, 180.0])
    mach = np.r_[0.0, np.sort(rng.choice(np.arange(1, 90) / 100, n_mach - 2, replace=False)), 0.9]
    coefficients = [np.round(rng.uniform(-2, 2, (n_alpha, n_mach)), 4) for _ in range(3)]
    for c in coefficients:
        c[-1] = c[0]  # periodic: 180 deg is -180 deg
    return AerofoilTable("RANDOM", "test", alpha, mach, *coefficients)


def test_lookup_matches_scipy_with_wrapped_angles_and_clamped_mach():
    rng = np.random.default_rng(14)
    table = _random_table(rng)
    interpolators = [
        RegularGridInterpolator((table.alpha_grid, table.mach_grid), c)
        for c in (table.c_l, table.c_d, table.c_m)
    ]
    for _ in range(500):
        alpha = rng.uniform(-5, 5) * 2 * math.pi  # several turns either way
        mach = rng.uniform(-0.3, 1.3)
        wrapped = (alpha + math.pi) % (2 * math.pi) - math.pi
        point = (wrapped, min(max(mach, 0.0), 0.9))
        expected = [f(point).item() for f in interpolators]
        got = section_coefficients(alpha, mach, *table.arrays())
        assert got == pytest.approx(expected, abs=1e-12)
    # the grid's own points (180 deg wraps to -180 deg, the same row)
    for i in range(table.alpha_grid.size):
        for j in range(table.mach_grid.size):
            got = section_coefficients(table.alpha_grid[i], table.mach_grid[j], *table.arrays())
            assert got[0] == pytest.approx(table.c_l[i, j], abs=1e-13)


def test_nan_input_gives_nan_not_a_number():
    table = _random_table(np.random.default_rng(1))
    assert all(math.isnan(c) for c in section_coefficients(math.nan, 0.3, *table.arrays()))
    assert all(math.isnan(c) for c in section_coefficients(0.1, math.nan, *table.arrays()))


def test_round_trip_write_then_read(tmp_path):
    table = _random_table(np.random.default_rng(7), n_alpha=25, n_mach=12)  # continuation lines
    path = write_c81(table, tmp_path / "random.c81")
    back = load_aerofoil(path, full_range=True)
    assert back.name == "RANDOM"
    np.testing.assert_allclose(back.alpha_grid, table.alpha_grid, atol=1e-12)
    np.testing.assert_array_equal(back.mach_grid, table.mach_grid)
    for name in ("c_l", "c_d", "c_m"):
        np.testing.assert_array_equal(getattr(back, name), getattr(table, name))
    # and the C81Data form, with its own grids per coefficient, byte for byte
    data = read_c81(_hand_made(tmp_path))
    again = tmp_path / "again.c81"
    write_c81(data, again)
    assert again.read_text() == HAND_MADE
    assert not list(tmp_path.glob(".*.tmp"))


def test_failed_write_leaves_no_file(tmp_path):
    table = _random_table(np.random.default_rng(2))
    bad = AerofoilTable("X", "t", table.alpha_grid, table.mach_grid, table.c_l * 100, table.c_d,
                        table.c_m)  # fmt: skip
    target = tmp_path / "bad.c81"
    with pytest.raises(InputError, match=r"c_l at alpha .* fits F7\.4$"):
        write_c81(bad, target)
    assert not target.exists() and not list(tmp_path.iterdir())


def _edit(text, line, new):
    lines = text.splitlines()
    lines[line] = new
    return "\n".join(lines) + "\n"


BAD = {
    "header count": (_edit(HAND_MADE, 0, HAND_MADE.splitlines()[0][:30] + " x 3 2 2 1 3"),
                     r"header NML \(columns 31-32\) = ' x', expected an integer"),
    "not ascending": (_edit(HAND_MADE, 5, HAND_MADE.splitlines()[5].replace("   0.00", "-190.00")),
                      r"c_l angles of attack entry 2 = -190.0, expected strictly ascending"),
    "NaN": (_edit(HAND_MADE, 11, "  10.00    nan 0.0400"),
            r"hand.c81:12: c_d row 2 field 2 = '    nan', expected finite"),
    "width": (_edit(HAND_MADE, 9, HAND_MADE.splitlines()[9] + "  0.700"),
              r"c_d Mach numbers line width = 28, expected at most 21 columns"),
    "text": (_edit(HAND_MADE, 10, " -10.00 0.01o0 0.0200"),
             r"c_d row 1 field 2 = ' 0.01o0', expected a number in columns 8-14"),
    "short": ("\n".join(HAND_MADE.splitlines()[:-1]) + "\n",
              r"c_m row 3 = 'end of file', expected more lines"),
    "mach ascending": (_edit(HAND_MADE, 9, "         0.500  0.000"),
                       r"c_d Mach numbers entry 2 = 0.0, expected strictly ascending"),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_files_are_rejected_in_one_line(tmp_path, case):
    text, message = BAD[case]
    path = tmp_path / "hand.c81"
    path.write_text(text)
    with pytest.raises(InputError, match=message) as error:
        read_c81(path)
    assert "\n" not in str(error.value)


def test_full_range_table_must_be_periodic(tmp_path):
    table = _random_table(np.random.default_rng(5), n_alpha=6, n_mach=2)
    c_m = table.c_m.copy()
    c_m[-1, 1] = c_m[0, 1] + 0.001
    path = write_c81(AerofoilTable("P", "t", *table.arrays()[:4], c_m), tmp_path / "p.c81")
    with pytest.raises(InputError, match=r"c_m at 180 deg = .*, expected its values at -180 deg"):
        load_aerofoil(path, full_range=True)


def test_full_range_is_required_when_asked(tmp_path):
    text = HAND_MADE.replace("  10.00 0.0300 0.0400", " 170.00 0.0300 0.0400")
    path = tmp_path / "partial.c81"
    path.write_text(text)
    load_aerofoil(path)  # a partial table is fine unless asked
    with pytest.raises(InputError, match=r"c_d angles of attack = \(-10.0, 170.0\), expected a "):
        load_aerofoil(path, full_range=True)


def test_tip_loss_closed_form():
    """Prandtl's F at a few points against the formula typed here, and its limits."""
    out = np.empty(1)
    for r, n_b, phi in ((0.5, 4, 0.1), (0.9, 2, 0.05), (0.99, 5, -0.2)):
        tip_loss(r, float(n_b), phi, out)
        f = n_b * (1 - r) / (2 * r * abs(math.sin(phi)))
        assert out[0] == pytest.approx(2 / math.pi * math.acos(math.exp(-f)), rel=1e-14)
    tip_loss(1.0, 4.0, 0.1, out)
    assert out[0] == 0.0
    tip_loss(0.3, 4.0, 0.05, out)
    assert out[0] == pytest.approx(1.0, abs=1e-12)


def test_packed_lookup_matches_scipy_in_place():
    """packed_section (the blade-element loop's lookup, reading the packed table in place at an
    offset) against scipy's interpolation, with wrapped angles and clamped Mach numbers; NaN
    in, NaN out; a one-point Mach grid."""
    from heliflight.blade_element import pack_table
    from heliflight.generated.aerofoil import packed_section

    rng = np.random.default_rng(15)
    for n_mach in (7, 1):
        table = _random_table(rng, n_mach=max(n_mach, 2))
        if n_mach == 1:
            table = AerofoilTable(
                "ONE", "test", table.alpha_grid, table.mach_grid[:1],
                table.c_l[:, :1], table.c_d[:, :1], table.c_m[:, :1],
            )  # fmt: skip
        start = 5
        data = np.r_[np.full(start, 99.0), pack_table(table), np.full(3, 99.0)]
        for _ in range(300):
            alpha, mach = rng.uniform(-5, 5) * 2 * math.pi, rng.uniform(-0.3, 1.3)
            wrapped = (alpha + math.pi) % (2 * math.pi) - math.pi
            mach_clamped = min(max(mach, table.mach_grid[0]), table.mach_grid[-1])
            expected = []
            for c in (table.c_l, table.c_d, table.c_m):
                if n_mach == 1:
                    expected.append(np.interp(wrapped, table.alpha_grid, c[:, 0]))
                else:
                    grid = (table.alpha_grid, table.mach_grid)
                    expected.append(
                        RegularGridInterpolator(grid, c)((wrapped, mach_clamped)).item()
                    )
            assert packed_section(alpha, mach, data, start) == pytest.approx(expected, abs=1e-12)
        assert all(math.isnan(c) for c in packed_section(math.nan, 0.3, data, start))
