"""Aerofoil section data for the blade-element rotor (issue 14): the table lookup kernel, Prandtl's
tip-loss function, and the construction of the shipped C81 tables.

Emitted into generated/aerofoil.py:

- ``section_coefficients(alpha, mach, alpha_grid, mach_grid, c_l, c_d, c_m)``: bilinear
  interpolation of a table in (alpha, M). A table lookup is numerics, not an equation, so it is
  not a sympy expression: the kernel is the text NUMERICS below, which the generator prints
  verbatim after the emitted functions (docs/design.md, "Numerics emitted verbatim"). alpha
  [rad] is wrapped into [-pi, pi) and then clamped to the grid's range; M is clamped to the
  grid (no extrapolation). Binary search in both grids, no allocation; inlined by numba into
  its callers (measured A/B in one process on the loaded 2-core machine: 125-140 ns a call
  inlined against 145-156 ns called; a direct index on a uniform 1-deg grid was no faster).
- ``packed_section(alpha, mach, data, start)`` (and its c_l, c_d: ``packed_lift``,
  ``packed_drag``): section_coefficients of a table packed into a flat array after the
  parameter vector (derivation.layouts.BLADE_ELEMENT_TABLE_START); the blade-element rotor's
  emitted code calls these where derivation.blade_element writes ``section_lift(alpha, M)``,
  ``section_drag(alpha, M)`` (sympy functions below, printed by derivation.emit as the calls).
- ``tip_loss(r_e, N_b, phi_e)``: Prandtl's tip-loss factor in Glauert's form (Glauert, "Airplane
  propellers", in Durand, Aerodynamic Theory IV, 1935, div. L, ch. VII; Leishman, Principles of
  Helicopter Aerodynamics, 2nd ed., 2006, eq. 3.121 with sin phi ~ phi there):
  F = (2/pi) acos(exp(-f)), f = N_b (1 - r) / (2 r |sin phi|), r = r/R. Departure: |sin phi|
  (Glauert writes sin phi for a propeller's positive inflow), so that climb and descent through
  the disc give the same factor; the caller keeps phi away from 0 (f -> infinity, F -> 1).

The tables (``python -m derivation.aerofoil --write`` writes heliflight/aircraft/aerofoils/*.c81
through heliflight.aerofoil.write_c81; tests/test_aerofoil_tables.py rebuilds them and compares
the bytes) are built by the method of section_table below; every number is in AEROFOILS with its
source, estimates marked.
"""

import argparse
import functools
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sympy as sp

from derivation.layouts import BLADE_ELEMENT_TABLE_START, PARAMETER, TIP_LOSS_INPUT, var

NUMERICS = '''
@njit(cache=True, inline="always")
def _cell(data, first, n, x):
    """Index i of the cell [g[i], g[i + 1]] of the grid g = data[first : first + n] holding x
    (clamped to the grid), and the fraction of the cell: binary search, for ascending grids of
    at least one point, read in place (no array view: a view per call costs more than the
    search in the blade-element loop)."""
    if n == 1:
        return 0, 0.0
    if x <= data[first]:
        return 0, 0.0
    if x >= data[first + n - 1]:
        return n - 2, 1.0
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if data[first + mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo, (x - data[first + lo]) / (data[first + lo + 1] - data[first + lo])


@njit(cache=True, inline="always")
def section_coefficients(alpha, mach, alpha_grid, mach_grid, c_l, c_d, c_m):
    """Section lift, drag and quarter-chord pitching moment coefficients (c_l, c_d, c_m) at the
    angle of attack alpha [rad] and Mach number mach [-], by bilinear interpolation of a table.

    alpha is wrapped into [-pi, pi) and then clamped to [alpha_grid[0], alpha_grid[-1]]; mach is
    clamped to [mach_grid[0], mach_grid[-1]] (no extrapolation). alpha_grid (n_alpha,) [rad] and
    mach_grid (n_mach,) ascending float64; c_l, c_d, c_m (n_alpha, n_mach) float64
    (heliflight.aerofoil.AerofoilTable). A non-finite alpha or mach gives NaN coefficients.
    """
    if not (math.isfinite(alpha) and math.isfinite(mach)):
        return math.nan, math.nan, math.nan
    n_a, n_m = alpha_grid.shape[0], mach_grid.shape[0]
    two_pi = 2.0 * math.pi
    wrapped = alpha - two_pi * math.floor((alpha + math.pi) / two_pi)
    i, s = _cell(alpha_grid, 0, n_a, wrapped)
    j, u = _cell(mach_grid, 0, n_m, mach)
    i1 = min(i + 1, n_a - 1)
    j1 = min(j + 1, n_m - 1)
    w00 = (1.0 - s) * (1.0 - u)
    w01 = (1.0 - s) * u
    w10 = s * (1.0 - u)
    w11 = s * u
    lift = w00 * c_l[i, j] + w01 * c_l[i, j1] + w10 * c_l[i1, j] + w11 * c_l[i1, j1]
    drag = w00 * c_d[i, j] + w01 * c_d[i, j1] + w10 * c_d[i1, j] + w11 * c_d[i1, j1]
    moment = w00 * c_m[i, j] + w01 * c_m[i, j1] + w10 * c_m[i1, j] + w11 * c_m[i1, j1]
    return lift, drag, moment


@njit(cache=True, inline="always")
def packed_section(alpha, mach, data, start):
    """section_coefficients of the table packed into data[start:]: n_alpha, n_mach, alpha_grid
    [rad], mach_grid, then c_l, c_d, c_m row-major (n_alpha, n_mach) (the layout of
    derivation.layouts.BLADE_ELEMENT_TABLE_START; heliflight.blade_element.pack_table), read in
    place with the same cells and weights."""
    if not (math.isfinite(alpha) and math.isfinite(mach)):
        return math.nan, math.nan, math.nan
    n_a = int(data[start])
    n_m = int(data[start + 1])
    a = start + 2
    m = a + n_a
    # the cells and weights of section_coefficients, written out: through a helper returning
    # them as a tuple the lookup took 35 ns instead of 27 (measured)
    two_pi = 2.0 * math.pi
    wrapped = alpha - two_pi * math.floor((alpha + math.pi) / two_pi)
    i, s = _cell(data, a, n_a, wrapped)
    j, u = _cell(data, m, n_m, mach)
    i1 = min(i + 1, n_a - 1)
    j1 = min(j + 1, n_m - 1)
    w00 = (1.0 - s) * (1.0 - u)
    w01 = (1.0 - s) * u
    w10 = s * (1.0 - u)
    w11 = s * u
    t = m + n_m  # c_l, then c_d and c_m each n_a * n_m entries further on
    k00, k01 = t + i * n_m + j, t + i * n_m + j1
    k10, k11 = t + i1 * n_m + j, t + i1 * n_m + j1
    lift = w00 * data[k00] + w01 * data[k01] + w10 * data[k10] + w11 * data[k11]
    k00, k01, k10, k11 = k00 + n_a * n_m, k01 + n_a * n_m, k10 + n_a * n_m, k11 + n_a * n_m
    drag = w00 * data[k00] + w01 * data[k01] + w10 * data[k10] + w11 * data[k11]
    k00, k01, k10, k11 = k00 + n_a * n_m, k01 + n_a * n_m, k10 + n_a * n_m, k11 + n_a * n_m
    moment = w00 * data[k00] + w01 * data[k01] + w10 * data[k10] + w11 * data[k11]
    return lift, drag, moment


@njit(cache=True, inline="always")
def packed_lift(alpha, mach, data, start):
    """c_l of packed_section."""
    return packed_section(alpha, mach, data, start)[0]


@njit(cache=True, inline="always")
def packed_drag(alpha, mach, data, start):
    """c_d of packed_section."""
    return packed_section(alpha, mach, data, start)[1]
'''


class _PackedLookup(sp.Function):
    """A section coefficient of the rotor's packed table at (alpha, M): printed by
    derivation.emit as a call of the numba lookup ``numba_call(alpha, M, params, start)`` of
    NUMERICS (imported from generated/aerofoil.py), evaluated in the sympy checks by a numeric
    table lookup (tests/test_emitted_vs_sympy.py). Not differentiable symbolically."""

    nargs = 2
    is_real = True
    numba_module = "aerofoil"
    array = "params"
    offset = BLADE_ELEMENT_TABLE_START


class section_lift(_PackedLookup):  # noqa: N801 (printed as the function it stands for)
    """c_l(alpha, M) of the main rotor's aerofoil table."""

    numba_call = "packed_lift"


class section_drag(_PackedLookup):  # noqa: N801
    """c_d(alpha, M) of the main rotor's aerofoil table."""

    numba_call = "packed_drag"


def numerics() -> str:
    """Numerical kernels printed verbatim after the emitted functions (derivation/generate.py)."""
    return NUMERICS


def tip_loss_expression():
    """Prandtl's tip-loss factor F(r_e, N_b, phi_e) in Glauert's form (module docstring)."""
    r, phi = (v.sym for v in TIP_LOSS_INPUT)
    n_b = var(PARAMETER, "N_b").sym
    f = n_b * (1 - r) / (2 * r * sp.Abs(sp.sin(phi)))
    return 2 / sp.pi * sp.acos(sp.exp(-f))


@functools.cache
def functions():
    from derivation.emit import Arg, Function, Out

    args = (
        Arg.scalar(TIP_LOSS_INPUT[0]),
        Arg.scalar(var(PARAMETER, "N_b")),
        Arg.scalar(TIP_LOSS_INPUT[1]),
    )
    return [
        Function(
            name="tip_loss",
            summary="Prandtl's tip-loss factor F = (2/pi) acos(exp(-f)), "
            "f = N_b (1 - r) / (2 r |sin phi|).",
            reference="Glauert (1935), Durand's Aerodynamic Theory IV, div. L; Leishman (2006) "
            "eq. 3.121",
            args=args,
            outs=(Out("out", sp.Matrix([tip_loss_expression()]), "(F [-],)"),),
        )
    ]


# --- The shipped tables ------------------------------------------------------------------------
#
# Method (per Mach number M of MACH_GRID, alpha' = alpha - alpha_0L wrapped into [-pi, pi]; the
# lift is odd and the drag even in alpha', so the construction is given for 0 <= alpha' <= pi):
#
# 1. Attached flow, Prandtl-Glauert: a(M) = a_0 / beta, beta = sqrt(1 - min(M, M_dd0)^2), with
#    M_dd0 Korn's drag-divergence Mach number at c_l = 0 (departure: the Prandtl-Glauert rise is
#    held at M_dd0 above it, where the linear theory no longer holds). c_l = a alpha' up to
#    alpha_1, then a parabola reaching c_l,max with zero slope at the stall angle alpha_s
#    (continuous slope): c_l = a alpha' - a (alpha' - alpha_1)^2 / (2 (alpha_s - alpha_1)), which
#    places alpha_1 = 2 c_l,max / a - alpha_s. c_l,max and alpha_s at low Mach are cited
#    (AEROFOILS); with Mach, c_l,max is held (departure: its fall with Mach above M ~ 0.3 is not
#    modelled, an overestimate there) and alpha_s scales with beta, so that alpha_1 / alpha_s is
#    kept.
#    Profile drag c_d = c_d0 + d_2 alpha'^2 (cited minimum drag, quadratic rise).
# 2. Post-stall, alpha_s < alpha' <= 90 deg: Viterna & Corrigan (1982), flat plate with
#    C_D,max = 1.11 + 0.018 AR (AR <= 50):
#        c_d = B_1 sin^2 a + B_2 cos a,  B_1 = C_D,max, B_2 = (c_d,s - C_D,max sin^2 a_s) / cos a_s,
#        c_l = A_1 sin 2a + A_2 cos^2 a / sin a,  A_1 = B_1 / 2,
#        A_2 = (c_l,s - C_D,max sin a_s cos a_s) sin a_s / cos^2 a_s,
#    continuous with the attached values (c_l,s, c_d,s) at alpha_s.
# 3. Reversed flow, 90 deg < alpha' <= 180 deg: the trailing edge leads. c_l = -k VC_l(180 - a')
#    down to 180 deg - alpha_s, then linear to 0 at 180 deg (slope k c_l,max / alpha_s); c_d =
#    VC_d(180 - a') then c_d0 + d_2 (180 deg - a')^2; k = 0.7 (estimate: the reduced lift of the
#    sharp-edged reversed section, as in AirfoilPrep's 360-degree extrapolation, NREL). So c_l is
#    linear and c_d quadratic through +-180 deg: smooth across the wrap.
# 4. Compressibility drag (Korn's relation with Lock's fourth-power law; Mason, Configuration
#    Aerodynamics, Virginia Tech, ch. 7): M_dd = kappa_A - t/c - |c_l| / 10 (unswept),
#    M_crit = M_dd - (0.1 / 80)^(1/3), Delta c_d = 20 (M - M_crit)^4 above M_crit (dc_d/dM = 0.1
#    at M_dd), added at every angle with the c_l of steps 1-3 (continuous; where M > M_crit the
#    |c_l| gives c_d a corner at c_l = 0).
# 5. Pitching moment about the quarter chord: c_m = c_m0 - c_n (x_cp - 1/4), c_n = c_l cos alpha
#    + c_d sin alpha, with the centre of pressure x_cp (chords from the leading edge) at 1/4
#    attached, moving linearly aft to 1/2 at 90 deg, on to 3/4 at 180 deg - alpha_s (the quarter
#    chord of the reversed section) and held there to 180 deg (estimates: thin-aerofoil
#    c_m,c/4 = c_m0 attached, flat plate at mid-chord at 90 deg).

MACH_GRID = tuple(k / 10 for k in range(10))  # 0 .. 0.9
_HALF = (
    tuple(range(1, 21))
    + (22, 24, 26, 28, 30, 35, 40)
    + tuple(range(50, 151, 10))
    + (160, 165, 170, 175, 180)
)
ALPHA_GRID_DEG = tuple(-a for a in reversed(_HALF)) + (0,) + _HALF  # 87 angles


@dataclass(frozen=True)
class Section:
    """The data a table is built from; every value with its source (estimates marked)."""

    file: str
    title: str
    a_0: tuple  # (value [1/rad], source)
    alpha_0L: tuple  # [rad]
    c_l_max: tuple
    alpha_s: tuple  # stall angle [rad] (geometric)
    c_d0: tuple
    d_2: tuple  # [1/rad^2]
    thickness: tuple  # t/c
    kappa_A: tuple
    aspect_ratio: tuple
    c_m0: tuple
    reversed_lift: tuple  # k


_DEG = math.pi / 180
_AV = "Abbott & von Doenhoff, Theory of Wing Sections (1959), Appendix IV, Re = 6e6, smooth"
_BAILEY = (
    "estimate: the quadratic term of Bailey's NACA 0012 blade-section drag c_d = 0.0087 - 0.0216 "
    "alpha + 0.4 alpha^2 (NACA Report 716, 1941, as quoted in Leishman, Principles of Helicopter "
    "Aerodynamics, 2006, ch. 7); the linear term is left out (even drag of a symmetric section)"
)
_KORN = "Korn's airfoil technology factor for conventional sections (Mason, ch. 7)"
_VC = "Viterna & Corrigan (1982): C_D,max = 1.11 + 0.018 AR"
_K = "estimate: AirfoilPrep's reversed-flow lift factor (NREL), no rotor data"

AEROFOILS = {
    "naca0012": Section(
        file="naca0012.c81",
        title="NACA 0012 (heliflight est.)",
        a_0=(2 * math.pi, "thin-aerofoil theory, 2 pi per radian"),
        alpha_0L=(0.0, "symmetric section"),
        c_l_max=(1.6, f"estimate read from {_AV} (about 1.6 at 16 deg)"),
        alpha_s=(16 * _DEG, f"estimate read from {_AV}"),
        c_d0=(0.0060, f"minimum drag, estimate read from {_AV}"),
        d_2=(0.4, _BAILEY),
        thickness=(0.12, "NACA 0012: 12% thick"),
        kappa_A=(0.87, _KORN),
        aspect_ratio=(
            15.0,
            "estimate: a rotor blade's R/c, between the Puma's 14.0 and the Lynx's 16.4 (the "
            "shipped files' radius over chord)",
        ),
        c_m0=(0.0, "thin-aerofoil theory: c_m,c/4 = 0 for a symmetric section"),
        reversed_lift=(0.7, _K),
    ),
    "naca23012": Section(
        file="naca23012.c81",
        title="NACA 23012 (heliflight est.)",
        a_0=(6.113, "the Bo105 file's lift_curve_slope (Padfield Table 4B.1)"),
        alpha_0L=(-1.2 * _DEG, f"estimate read from {_AV}"),
        c_l_max=(
            1.7,
            f"estimate read from {_AV}; the negative stall taken as its mirror image "
            "about alpha_0L (estimate)",
        ),
        alpha_s=(16 * _DEG, f"estimate read from {_AV}"),
        c_d0=(0.0060, f"minimum drag, estimate read from {_AV}"),
        d_2=(0.4, _BAILEY + "; used for the 23012 too (estimate)"),
        thickness=(0.12, "NACA 23012: 12% thick"),
        kappa_A=(0.87, _KORN),
        aspect_ratio=(4.91 / 0.27, "the Bo105's R/c (Padfield Table 4B.1: 4.91 m / 0.27 m)"),
        c_m0=(-0.010, f"estimate read from {_AV}"),
        reversed_lift=(0.7, _K),
    ),
}


def c_d_max(section: Section) -> float:
    """Viterna & Corrigan's flat-plate maximum drag for the section's aspect ratio."""
    return 1.11 + 0.018 * min(section.aspect_ratio[0], 50.0)


def drag_divergence(section: Section, c_l):
    """Korn's relation, unswept: M_dd = kappa_A - t/c - |c_l| / 10."""
    return section.kappa_A[0] - section.thickness[0] - np.abs(c_l) / 10


def _viterna(section: Section, alpha, alpha_s, c_ls, c_ds):
    b_1 = c_d_max(section)
    b_2 = (c_ds - b_1 * math.sin(alpha_s) ** 2) / math.cos(alpha_s)
    a_2 = (c_ls - b_1 * math.sin(alpha_s) * math.cos(alpha_s)) * math.sin(alpha_s)
    a_2 /= math.cos(alpha_s) ** 2
    lift = b_1 / 2 * np.sin(2 * alpha) + a_2 * np.cos(alpha) ** 2 / np.sin(alpha)
    return lift, b_1 * np.sin(alpha) ** 2 + b_2 * np.cos(alpha)


def _half_circle(section: Section, mach: float, x):
    """(c_l, c_d, x_cp) at 0 <= x = alpha' <= pi (steps 1-3 and the centre of pressure)."""
    beta = math.sqrt(1 - min(mach, drag_divergence(section, 0.0)) ** 2)
    a = section.a_0[0] / beta
    alpha_s = (section.alpha_s[0] - section.alpha_0L[0]) * beta
    c_ls = section.c_l_max[0]
    alpha_1 = 2 * c_ls / a - alpha_s
    c_d0, d_2, k = section.c_d0[0], section.d_2[0], section.reversed_lift[0]
    c_ds = c_d0 + d_2 * alpha_s**2
    mirror = math.pi - x
    vc_l, vc_d = _viterna(section, np.clip(x, alpha_s, math.pi - alpha_s), alpha_s, c_ls, c_ds)
    vr_l, vr_d = _viterna(section, np.clip(mirror, alpha_s, math.pi / 2), alpha_s, c_ls, c_ds)
    attached = np.where(
        x <= alpha_1, a * x, a * x - a * (x - alpha_1) ** 2 / (2 * (alpha_s - alpha_1))
    )
    pieces = [x <= alpha_s, x <= math.pi / 2, x <= math.pi - alpha_s]
    c_l = np.select(pieces, [attached, vc_l, -k * vr_l], -k * c_ls * mirror / alpha_s)
    c_d = np.select(pieces, [c_d0 + d_2 * x**2, vc_d, vr_d], c_d0 + d_2 * mirror**2)
    x_cp = np.select(
        pieces,
        [
            0.25,
            0.25 + 0.25 * (x - alpha_s) / (math.pi / 2 - alpha_s),
            0.5 + 0.25 * (x - math.pi / 2) / (math.pi / 2 - alpha_s),
        ],
        0.75,
    )
    return c_l, c_d, x_cp


def section_table(section: Section, alpha_deg=ALPHA_GRID_DEG, mach_grid=MACH_GRID):
    """(alpha [rad], Mach, c_l, c_d, c_m) by the method above, unrounded."""
    alpha = np.deg2rad(np.asarray(alpha_deg, dtype=float))
    shifted = alpha - section.alpha_0L[0]
    wrapped = shifted - 2 * math.pi * np.floor((shifted + math.pi) / (2 * math.pi))
    sign, x = np.sign(wrapped), np.abs(wrapped)
    columns = []
    for mach in mach_grid:
        c_l, c_d, x_cp = _half_circle(section, mach, x)
        c_l = sign * c_l
        m_crit = drag_divergence(section, c_l) - (0.1 / 80) ** (1 / 3)
        c_d = c_d + 20 * np.maximum(mach - m_crit, 0.0) ** 4
        c_n = c_l * np.cos(alpha) + c_d * np.sin(alpha)
        c_m = section.c_m0[0] - c_n * (x_cp - 0.25)
        columns.append((c_l, c_d, c_m))
    c_l, c_d, c_m = (np.array([col[k] for col in columns]).T for k in range(3))
    return alpha, np.asarray(mach_grid, dtype=float), c_l, c_d, c_m


def tables() -> dict:
    """{file name: heliflight.aerofoil.AerofoilTable} of every shipped table, built afresh."""
    from heliflight.aerofoil import AerofoilTable

    return {
        section.file: AerofoilTable(section.title, _source(section), *section_table(section))
        for section in AEROFOILS.values()
    }


def _source(section: Section) -> str:
    return f"derivation/aerofoil.py, AEROFOILS[{Path(section.file).stem!r}]"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="Build the shipped aerofoil tables (C81).")
    parser.add_argument("--write", action="store_true", help="write them (else compare)")
    args = parser.parse_args(argv)
    from heliflight.aerofoil import AEROFOIL_DIR, c81_text, write_c81

    stale = []
    for name, table in tables().items():
        path = AEROFOIL_DIR / name
        if args.write:
            write_c81(table, path)
            print(f"wrote {path}")
        elif not path.is_file() or path.read_text() != c81_text(table):
            stale.append(name)
    if stale:
        print(f"{', '.join(stale)} differ from derivation/aerofoil.py: run with --write")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
