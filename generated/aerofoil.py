# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module aerofoil)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Aerofoil section data for the blade-element rotor (issue 14): the table lookup kernel, Prandtl's
tip-loss function, and the construction of the shipped C81 tables."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'tip_loss': 12,
}


@njit(cache=True, fastmath=True)
def tip_loss(r_e, N_b, phi_e, out):
    """Prandtl's tip-loss factor F = (2/pi) acos(exp(-f)), f = N_b (1 - r) / (2 r |sin phi|).

    Reference: Glauert (1935), Durand's Aerodynamic Theory IV, div. L; Leishman (2006) eq. 3.121

    Args:
        r_e [1]: blade-element radial station over the rotor radius, r/R
        N_b [1]: number of main-rotor blades
        phi_e [rad]: element inflow angle: atan of the velocity normal to the disc over the in-plane one
        out: (1,) float64, written: (F [-],)

    Operations after cse: 12
    """
    out[0] = 2.0*math.acos(math.exp(-1.0/2.0*N_b*(1.0 - r_e)/(r_e*abs(math.sin(phi_e)))))/math.pi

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
