"""The Level 2 rotor's table-driven sections (issue 14): aerofoil table in (alpha, M), root
cut-out and Prandtl's tip loss (derivation/blade_element.py, "table"), against independent
references: the linear kernel (blade_element_rotor_linear) with a tabulated linear lift, a
numpy/scipy quadrature of the section integrand written out here, and momentum theory in hover.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.interpolate import RegularGridInterpolator

from heliflight import load_aircraft
from heliflight.aerofoil import AerofoilTable
from heliflight.blade_element import TABLE_START, model_params, pack_table
from heliflight.errors import InputError
from heliflight.generated.blade_element import blade_element_rotor, blade_element_rotor_linear
from heliflight.layout import PARAMETER
from heliflight.rotor import ROTOR_INPUT

BO105 = load_aircraft("bo105")
OMEGA = 44.4
RHO_0 = 101325.0 / (287.05287 * 288.15)  # ISA sea level (ISO 2533): T_0 = 288.15 K
A_0 = math.sqrt(1.4 * 287.05287 * 288.15)  # its speed of sound [m/s]


def _p(name):
    return BO105.parameter(name)


def _linear_table(step_deg, a_0, delta_0):
    """c_l = a_0 sin a cos a (1 + 2/3 sin^2 a) (the linear kernel's continued lift), c_d =
    delta_0, c_m = 0, tabulated every step_deg over 360 deg at one Mach number."""
    alpha = np.radians(np.arange(-180.0, 180.0 + step_deg / 2, step_deg))
    s = np.sin(alpha)
    c_l = (a_0 * s * np.cos(alpha) * (1 + 2 / 3 * s**2))[:, None]
    return AerofoilTable(
        "linear", "test", alpha, np.array([0.0]), c_l, np.full_like(c_l, delta_0), 0 * c_l
    )


def _rotor_input(mu, **extra):
    values = dict(
        forward_velocity_ratio=mu, lateral_velocity_ratio=0.3 * mu, normal_velocity_ratio=0.01,
        uniform_inflow=0.05, longitudinal_inflow=0.01, lateral_inflow=-0.005,
        collective_pitch=0.2, longitudinal_cyclic=-0.06, lateral_cyclic=0.02,
        rotor_speed=OMEGA, air_density=RHO_0,
    )  # fmt: skip
    values.update(extra)
    return ROTOR_INPUT.vector(values)


def _blades(psi_r, coning=0.05, b1c=0.03, b1s=-0.01):
    out = []
    for k in range(4):
        psi = psi_r + k * np.pi / 2
        out += [coning + b1c * np.cos(psi) + b1s * np.sin(psi), 0.0]
    return out


def _mean(function, rotor_in, params, n=24):
    total, out = np.zeros(12), np.empty(12)
    for psi_r in np.linspace(0.0, np.pi / 2, n, endpoint=False):
        function(rotor_in, psi_r, *_blades(psi_r), params, out)
        total += out
    return total / n


def test_packed_table_starts_where_the_derivation_reads_it():
    from derivation.layouts import BLADE_ELEMENT_TABLE_START

    assert TABLE_START == BLADE_ELEMENT_TABLE_START
    table = BO105.blade_element.aerofoil_table()
    packed = pack_table(table)
    n_a, n_m = len(table.alpha_grid), len(table.mach_grid)
    assert packed[:2].tolist() == [n_a, n_m]
    assert packed.size == 2 + n_a + n_m + 3 * n_a * n_m
    assert model_params(BO105).size == TABLE_START + packed.size


@pytest.mark.parametrize("mu", [0.0, 0.3])
def test_linear_table_gives_the_linear_kernel_to_interpolation_error(mu):
    """A table of the linear kernel's own lift (and c_d = delta_0, c_m = 0), no tip loss, no
    cut-out (the span from the hinge, e = 0 here): the loads equal blade_element_rotor_linear's
    within the bilinear interpolation error, which is second order in the grid step (halving
    the step divides it by 4 +- 1)."""
    a_0, delta_0 = _p("lift_curve_slope"), _p("profile_drag")
    assert _p("hinge_offset") == 0.0
    rotor_in = _rotor_input(mu)
    params = BO105.params
    linear = _mean(blade_element_rotor_linear, rotor_in, model_params(BO105, params))
    errors = []
    for step in (1.0, 0.5, 0.25):
        table_params = model_params(
            BO105, params, tip_loss=False, table=_linear_table(step, a_0, delta_0), root_cutout=0.0
        )
        table = _mean(blade_element_rotor, rotor_in, table_params)
        errors.append(np.max(np.abs(table - linear)[[0, 3]] / np.abs(linear[[0, 3]])))
    assert errors[-1] < 1e-4, errors
    for coarse, fine in zip(errors, errors[1:], strict=False):
        assert 3.0 < coarse / fine < 5.0, errors


def _section_thrust_integrand(table, theta_0, lam, cutout, tip_loss):
    """Hover, blades flat, uniform inflow lam (down), no motion: thrust per unit span of one
    blade [N/m] at r (from the shaft, e = 0): L cos(phi) + D sin(phi) with phi = atan2(U_P, U_T)
    the flow's angle (U_T = Omega r, U_P = -lam Omega R), alpha = theta + phi, lift times
    Prandtl's F = (2/pi) acos(exp(-N_b (1 - r/R) / (2 (r/R) |sin phi|))) (Glauert)."""
    R, c = _p("rotor_radius"), _p("blade_chord")
    tw, n_b = _p("blade_twist"), _p("blade_count")
    look = {
        name: RegularGridInterpolator(
            (table.alpha_grid, table.mach_grid),
            getattr(table, name),
            method="linear",
            bounds_error=False,
            fill_value=None,
        )
        for name in ("c_l", "c_d")
    }

    def thrust(r):
        u_t, u_p = OMEGA * r, -lam * OMEGA * R
        phi = math.atan2(u_p, u_t)
        speed = math.hypot(u_t, u_p)
        mach = min(max(speed / A_0, table.mach_grid[0]), table.mach_grid[-1])
        alpha = theta_0 + tw * r / R + phi
        c_l = look["c_l"]((alpha, mach))[()]
        c_d = look["c_d"]((alpha, mach))[()]
        if tip_loss:
            f = n_b * (1 - r / R) / (2 * (r / R) * abs(math.sin(phi)))
            c_l *= 2 / math.pi * math.acos(math.exp(-f))
        q = 0.5 * RHO_0 * speed**2 * c
        return q * (c_l * math.cos(phi) + c_d * math.sin(phi))

    return thrust


@pytest.mark.parametrize(("cutout", "tip_loss"), [(0.98, True), (0.98, False), (0.0, True)])
def test_thrust_with_cutout_equals_an_independent_quadrature(cutout, tip_loss):
    """Bo105 table, hover, flat blades: C_T of the emitted 16-station rule against scipy's
    adaptive quadrature of the section integrand over [cut-out, R] (the table's kinks as break
    points of the quadrature are not needed at 1e-9). The 16 Gauss stations of a piecewise
    bilinear table's integrand: within 1e-3 of C_T (the quadrature error measured here), while
    the cut-out and the tip loss each change C_T by more than 1%."""
    R = _p("rotor_radius")
    table = BO105.blade_element.aerofoil_table()
    theta_0, lam = 0.25, 0.06
    rotor_in = ROTOR_INPUT.vector(
        dict(uniform_inflow=lam, collective_pitch=theta_0, rotor_speed=OMEGA, air_density=RHO_0)
    )
    params = model_params(BO105, tip_loss=tip_loss, root_cutout=cutout)
    out = np.empty(12)
    blade_element_rotor(rotor_in, 0.0, *([0.0] * 8), params, out)
    f = _section_thrust_integrand(table, theta_0, lam, cutout, tip_loss)
    thrust, _ = quad(f, cutout, R, limit=400, epsabs=0, epsrel=1e-9)
    expected = 4 * thrust / (RHO_0 * (OMEGA * R) ** 2 * math.pi * R**2)
    assert expected > 0.004
    assert abs(out[0] - expected) < 1e-3 * expected, (out[0], expected)
    other = model_params(BO105, tip_loss=not tip_loss, root_cutout=0.5 if cutout else 0.98)
    changed = np.empty(12)
    blade_element_rotor(rotor_in, 0.0, *([0.0] * 8), other, changed)
    assert abs(changed[0] - out[0]) > 0.01 * out[0]


def _hover(params, theta_0):
    """Hover: C_T, C_Q at the uniform inflow of momentum theory, C_T = 2 lambda^2 (the steady
    Pitt-Peters uniform inflow in hover), by fixed-point iteration; blades flat."""
    lam, out = 0.05, np.empty(12)
    for _ in range(200):
        rotor_in = ROTOR_INPUT.vector(
            dict(uniform_inflow=lam, collective_pitch=theta_0, rotor_speed=OMEGA,
                 air_density=RHO_0)
        )  # fmt: skip
        blade_element_rotor(rotor_in, 0.0, *([0.0] * 8), params, out)
        new = math.sqrt(max(out[0], 1e-12) / 2)
        if abs(new - lam) < 1e-13:
            break
        lam = 0.5 * (lam + new)
    return out[0], out[3]


def _collectives():
    """Root collectives giving 0-22 deg at 0.75 R (the Bo105's twist is negative)."""
    return -0.75 * _p("blade_twist") + np.radians(np.arange(0.0, 23.0, 2.0))


def test_ideal_hover_power_without_drag():
    """No drag (c_d = 0), no tip loss, no cut-out, uniform inflow: the torque is the thrust
    times the inflow exactly (each element's lift tilted by phi: L sin(phi) U_T = L cos(phi)
    U_P), so C_Q = C_T^1.5 / sqrt(2) and FM = 1 (momentum theory's ideal power)."""
    params = model_params(
        BO105, tip_loss=False, table=_linear_table(0.5, _p("lift_curve_slope"), 0.0),
        root_cutout=0.0,
    )  # fmt: skip
    for theta_0 in _collectives()[1:]:
        c_t, c_q = _hover(params, theta_0)
        assert c_t > 0 and abs(c_t**1.5 / (math.sqrt(2) * c_q) - 1) < 1e-9, (theta_0, c_t, c_q)


def test_hover_figure_of_merit_with_the_bo105_table():
    """Bo105 table (NACA 23012 estimate), root cut-out 0.2 R, tip loss, uniform momentum
    inflow (C_T = 2 lambda^2): FM = C_T^1.5 / (sqrt(2) C_Q) against collective.

    Closed forms: with uniform inflow the induced torque is exactly lambda C_T (test above), so
    C_Q - C_T^1.5 / sqrt(2) is the profile torque, at least sigma c_d,min (1 - (r_cut/R)^4) / 8
    (the table's minimum drag 0.006 over the span from the cut-out). Published behaviour of real
    rotors (from memory: Leishman, Principles of Helicopter Aerodynamics, 2006, ch. 2, FM of
    full-scale and model rotors): FM rises with C_T/sigma to a peak of 0.7-0.8 and falls past
    stall; real rotors' induced power is kappa ~ 1.15 times the ideal (modified momentum
    theory, same source), which this uniform inflow does not have (the tip loss acts on the
    lift only): with that kappa applied to the induced part the peak lies in 0.7-0.8; without
    it (as modelled) it is higher (measured 0.85 at C_T/sigma = 0.17; not asserted: a value of
    this model, not an independent one)."""
    sigma = 4 * _p("blade_chord") / (math.pi * _p("rotor_radius"))
    cut = BO105.blade_element.root_cutout / _p("rotor_radius")
    params = model_params(BO105)
    results = [_hover(params, t) for t in _collectives()]
    c_t = np.array([r[0] for r in results])
    c_q = np.array([r[1] for r in results])
    ideal = c_t**1.5 / math.sqrt(2)
    profile = c_q - ideal
    assert np.all(profile >= sigma * 0.006 * (1 - cut**4) / 8), profile
    fm = ideal / c_q
    best = int(np.argmax(fm))
    loading = c_t / sigma
    assert np.all(np.diff(fm[: best + 1]) > 0), fm  # rising to the peak
    assert 0.1 <= loading[best] <= 0.2, loading
    assert fm[-1] < fm[best] - 0.05, fm  # past stall: the drag rises, FM falls
    assert loading[-1] < np.max(loading), loading  # and the thrust with it
    with_kappa = ideal / (1.15 * ideal + profile)
    assert 0.7 <= np.max(with_kappa) <= 0.8, with_kappa


def test_bad_section_data_fail_in_one_line():
    with pytest.raises(InputError, match="root_cutout: got 5.0 m, expected"):
        model_params(BO105, root_cutout=5.0)
    with pytest.raises(InputError, match=r"params: got shape \(3,\)"):
        model_params(BO105, np.zeros(3))
    index = PARAMETER.index["hinge_offset"]
    assert BO105.params[index] == 0.0
