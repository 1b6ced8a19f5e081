"""Aerofoil section data for the blade-element rotor (issue 14): the table lookup kernel, Prandtl's
tip-loss function, and the construction of the shipped C81 tables.

Emitted into generated/aerofoil.py:

- ``section_coefficients(alpha, mach, alpha_grid, mach_grid, c_l, c_d, c_m)``: bilinear
  interpolation of a table in (alpha, M). A table lookup is numerics, not an equation, so it is
  not a sympy expression: the kernel is the text NUMERICS below, which the generator prints
  verbatim after the emitted functions (docs/design.md, "Numerics emitted verbatim"). alpha
  [rad] is wrapped into [-pi, pi) and then clamped to the grid's range; M is clamped to the
  grid (no extrapolation). Binary search in both grids, no allocation.
- ``tip_loss(r_e, N_b, phi_e)``: Prandtl's tip-loss factor in Glauert's form (Glauert, "Airplane
  propellers", in Durand, Aerodynamic Theory IV, 1935, div. L, ch. VII; Leishman, Principles of
  Helicopter Aerodynamics, 2nd ed., 2006, eq. 3.121 with sin phi ~ phi there):
  F = (2/pi) acos(exp(-f)), f = N_b (1 - r) / (2 r |sin phi|), r = r/R. Departure: |sin phi|
  (Glauert writes sin phi for a propeller's positive inflow), so that climb and descent through
  the disc give the same factor; the caller keeps phi away from 0 (f -> infinity, F -> 1).

The tables (``python -m derivation.aerofoil --write`` writes heliflight/aircraft/aerofoils/*.c81
through heliflight.aerofoil.write_c81; tests/test_aerofoil_tables.py rebuilds them and compares
the bytes) are built by the method of build_table below; every number is in AEROFOILS with its
source, estimates marked.
"""

import functools

import sympy as sp

from derivation.layouts import PARAMETER, TIP_LOSS_INPUT, var

NUMERICS = '''
@njit(cache=True)
def _cell(grid, x):
    """Index i of the grid cell [grid[i], grid[i + 1]] holding x (clamped to the grid), and the
    fraction of the cell: binary search, for ascending grids of at least one point."""
    n = grid.shape[0]
    if n == 1:
        return 0, 0.0
    if x <= grid[0]:
        return 0, 0.0
    if x >= grid[n - 1]:
        return n - 2, 1.0
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if grid[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo, (x - grid[lo]) / (grid[lo + 1] - grid[lo])


@njit(cache=True)
def section_coefficients(alpha, mach, alpha_grid, mach_grid, c_l, c_d, c_m):
    """Section lift, drag and quarter-chord pitching moment coefficients (c_l, c_d, c_m) at the
    angle of attack alpha [rad] and Mach number mach [-], by bilinear interpolation of a table.

    alpha is wrapped into [-pi, pi) and then clamped to [alpha_grid[0], alpha_grid[-1]]; mach is
    clamped to [mach_grid[0], mach_grid[-1]] (no extrapolation). alpha_grid (n_alpha,) [rad] and
    mach_grid (n_mach,) ascending float64; c_l, c_d, c_m (n_alpha, n_mach) float64
    (heliflight.aerofoil.AerofoilTable). A NaN alpha or mach gives NaN coefficients.
    """
    two_pi = 2.0 * math.pi
    wrapped = alpha - two_pi * math.floor((alpha + math.pi) / two_pi)
    i, s = _cell(alpha_grid, wrapped)
    j, t = _cell(mach_grid, mach)
    if wrapped != wrapped or mach != mach:
        s = wrapped
        t = mach
    i1 = min(i + 1, alpha_grid.shape[0] - 1)
    j1 = min(j + 1, mach_grid.shape[0] - 1)
    w00 = (1.0 - s) * (1.0 - t)
    w01 = (1.0 - s) * t
    w10 = s * (1.0 - t)
    w11 = s * t
    lift = w00 * c_l[i, j] + w01 * c_l[i, j1] + w10 * c_l[i1, j] + w11 * c_l[i1, j1]
    drag = w00 * c_d[i, j] + w01 * c_d[i, j1] + w10 * c_d[i1, j] + w11 * c_d[i1, j1]
    moment = w00 * c_m[i, j] + w01 * c_m[i, j1] + w10 * c_m[i1, j] + w11 * c_m[i1, j1]
    return lift, drag, moment
'''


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
