"""Periodic solutions and the averaged linearisation (heliflight.periodic) on toy systems with
closed forms: a hover rotor of N_b individual blades whose multiblade equations are
time-invariant (Johnson, Rotorcraft Aeromechanics, Sec. 15.4, written out below by hand), and a
forced flap equation with periodic coefficients (Mathieu type) whose periodic solution is found
independently by scipy's solve_ivp over many revolutions."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from heliflight import mbc
from heliflight.periodic import (
    RotorStates,
    averaged_linearization,
    blade_harmonics,
    multiblade_mean,
    periodic_solve,
    revolution,
)

OMEGA = 40.0  # rad/s
DAMPING, STIFFNESS = 0.5 * OMEGA, 1.1**2 * OMEGA**2  # blade: beta'' + D beta' + K beta = ...
BODY_POLE, COUPLING, BODY_GAIN, RIPPLE, FEED = -0.7, 3.0, 2.0, 0.4, 5.0


def names(n_blades):
    return (
        ("w",)
        + tuple(f"blade_flap_{k}" for k in range(1, n_blades + 1))
        + tuple(f"blade_flap_rate_{k}" for k in range(1, n_blades + 1))
        + ("rotor_azimuth",)
    )


def hover_rotor(n_blades):
    """x = (w, beta_1..N, beta_dot_1..N, psi), u = (u0, u1, u2, u3):
    w' = a w + RIPPLE cos(N_b psi) w + (COUPLING / N_b) sum beta_k cos psi_k + BODY_GAIN u0
         + RIPPLE cos(psi) u0,
    beta_k'' = -D beta_k' - K beta_k + FEED w + u1 cos psi_k + u2 sin psi_k + u3."""

    def rhs(x, u):
        w, beta, rate, psi = x[0], x[1 : 1 + n_blades], x[1 + n_blades : -1], x[-1]
        psi_k = mbc.blade_azimuths(n_blades, psi)
        w_dot = (
            BODY_POLE * w + RIPPLE * np.cos(n_blades * psi) * w
            + COUPLING / n_blades * np.sum(beta * np.cos(psi_k))
            + BODY_GAIN * u[0] + RIPPLE * np.cos(psi) * u[0]
        )  # fmt: skip
        accel = (
            -DAMPING * rate - STIFFNESS * beta + FEED * w
            + u[1] * np.cos(psi_k) + u[2] * np.sin(psi_k) + u[3]
        )  # fmt: skip
        return np.concatenate([[w_dot], rate, accel, [OMEGA]])

    return rhs


def analytic_mbc(n_blades):
    """The time-invariant MBC system z = (w, q, q_dot): for harmonic n (cos, sin pair)
    q_nc'' = -2 n Om q_ns' - D q_nc' - n D Om q_ns - (K - n^2 Om^2) q_nc, and
    q_ns'' = 2 n Om q_nc' - D q_ns' + n D Om q_nc - (K - n^2 Om^2) q_ns; coning and
    differential coning as a single blade; w' = a w + (COUPLING / 2) q_1c + BODY_GAIN u0."""
    coords = mbc.coordinate_names(n_blades)
    m = len(coords)
    a = np.zeros((1 + 2 * m, 1 + 2 * m))
    b = np.zeros((1 + 2 * m, 4))
    a[0, 0], b[0, 0] = BODY_POLE, BODY_GAIN
    for i in range(m):
        a[1 + i, 1 + m + i] = 1.0
        a[1 + m + i, 1 + i], a[1 + m + i, 1 + m + i] = -STIFFNESS, -DAMPING
    a[1 + m, 0] = FEED  # coning
    b[1 + m, 3] = 1.0
    for n in range(1, (n_blades - 1) // 2 + 1):
        c, s = 2 * n - 1, 2 * n  # indices in coords
        for p, q, sign in ((c, s, 1.0), (s, c, -1.0)):
            a[1 + m + p, 1 + m + q] = -sign * 2 * n * OMEGA
            a[1 + m + p, 1 + q] = -sign * n * DAMPING * OMEGA
            a[1 + m + p, 1 + p] = -(STIFFNESS - n**2 * OMEGA**2)
    a[0, 1 + 1] = COUPLING / 2
    b[1 + m + 1, 1], b[1 + m + 2, 2] = 1.0, 1.0
    return a, b


@pytest.mark.parametrize("n_blades", [3, 4, 5, 6])
def test_hover_rotor_averaged_mbc_is_the_analytic_constant_system(n_blades):
    rhs, layout = hover_rotor(n_blades), names(n_blades)
    rotor = RotorStates.from_names(layout)
    x0, u = np.zeros(len(layout)), np.zeros(4)
    orbit = revolution(rhs, x0, u, list(range(len(layout) - 1)), rotor.azimuth, steps=72)
    system = averaged_linearization(rhs, orbit, u, rotor, layout, azimuths=36)
    a, b = analytic_mbc(n_blades)
    coords = mbc.coordinate_names(n_blades)
    assert system.names == ("w",) + coords + tuple(c + "_rate" for c in coords)
    np.testing.assert_allclose(system.A, a, rtol=0, atol=1e-8 * np.abs(a).max())
    np.testing.assert_allclose(system.B, b, rtol=0, atol=1e-8)


def test_averaging_needs_a_divisor():
    rhs, layout = hover_rotor(4), names(4)
    rotor = RotorStates.from_names(layout)
    orbit = revolution(rhs, np.zeros(10), np.zeros(4), list(range(9)), rotor.azimuth, steps=72)
    with pytest.raises(ValueError, match="azimuths: got 7"):
        averaged_linearization(rhs, orbit, np.zeros(4), rotor, layout, azimuths=7)


def test_bad_layout_one_line():
    with pytest.raises(ValueError, match="blade_flap_k"):
        RotorStates.from_names(("w", "blade_flap_1", "blade_flap_rate_1", "rotor_azimuth"))


# A forced flap equation with periodic coefficients (Padfield eq. 3.67's form in forward flight,
# with made-up numbers): beta'' + G (1 + (4/3) mu sin psi) Om beta'
#   + Om^2 (nu^2 + G (4/3) mu cos psi + G mu^2 sin 2 psi) beta = G Om^2 (theta (1 + mu sin psi)
#   + mu cos psi / 3), G = gamma / 8; a frozen state c with c' = beta - TARGET, whose mean
# derivative vanishes when theta gives the mean flap angle TARGET.
GAMMA_8, MU, NU2, TARGET = 1.0, 0.3, 1.05, 0.05


def mathieu(x, u):
    beta, rate, psi = x[1], x[2], x[3]
    theta = u[0]
    damping = GAMMA_8 * (1 + 4 / 3 * MU * np.sin(psi)) * OMEGA
    stiffness = OMEGA**2 * (NU2 + GAMMA_8 * (4 / 3 * MU * np.cos(psi) + MU**2 * np.sin(2 * psi)))
    forcing = GAMMA_8 * OMEGA**2 * (theta * (1 + MU * np.sin(psi)) + MU * np.cos(psi) / 3)
    return np.array([beta - TARGET, rate, -damping * rate - stiffness * beta + forcing, OMEGA])


def _reference_orbit(theta, revolutions=40, start=(0.0, 0.0)):
    """The state at psi = 0 by solve_ivp (DOP853, rtol 1e-12) after ``revolutions`` from
    ``start`` (from rest the transient decays as exp(-G psi / 2): 1e-50 after 40)."""

    def f(t, y):
        return mathieu(np.array([0.0, y[0], y[1], OMEGA * t]), [theta])[1:3]

    period = 2 * np.pi / OMEGA
    sol = solve_ivp(f, (0, revolutions * period), list(start), method="DOP853", rtol=1e-12,
                    atol=1e-14)  # fmt: skip
    return sol.y[:, -1]


def test_shooting_trim_matches_solve_ivp():
    def build(p):
        return np.zeros(4), p  # frozen c = 0, demand theta = p

    scales = np.array([1.0, OMEGA, OMEGA**2])
    solution = periodic_solve(
        mathieu, build, [0.05], [0.0, 0.0], integrated=[1, 2], azimuth=3, equations=[0, 1, 2],
        scales=scales, steps=360,
    )  # fmt: skip
    assert solution.converged, solution.residual_norm
    theta = solution.demand[0]
    reference = _reference_orbit(theta)
    # RK4 at 1 deg: a global error of order (2 pi / 360)^4 ~ 1e-7 of the motion.
    np.testing.assert_allclose(solution.state[1:3], reference, rtol=0, atol=1e-7 * OMEGA)
    assert np.mean(solution.orbit.states[:-1, 1]) == pytest.approx(TARGET, abs=1e-7)
    # One revolution of solve_ivp from the shooting state returns to it (to RK4's error).
    again = _reference_orbit(theta, revolutions=1, start=solution.state[1:3])
    np.testing.assert_allclose(again, solution.state[1:3], rtol=0, atol=1e-7 * OMEGA)


def test_harmonics_of_a_known_orbit():
    """blade_harmonics and multiblade_mean of an orbit written out by hand."""
    n_blades, steps = 4, 72
    layout = names(n_blades)
    rotor = RotorStates.from_names(layout)
    psi = 2 * np.pi * np.arange(steps + 1) / steps
    states = np.zeros((steps + 1, len(layout)))
    for k in range(n_blades):
        psi_k = psi + 2 * np.pi * k / n_blades
        states[:, 1 + k] = 0.04 + 0.01 * np.cos(psi_k) - 0.02 * np.sin(psi_k) + 0.003 * np.cos(
            2 * psi_k)  # fmt: skip
    states[:, -1] = psi
    from heliflight.periodic import Revolution

    orbit = Revolution(states, np.zeros(len(layout)), 2 * np.pi / OMEGA)
    for coefficients in blade_harmonics(orbit, rotor).values():
        assert coefficients["0"] == pytest.approx(0.04, abs=1e-15)
        assert coefficients["1c"] == pytest.approx(0.01, abs=1e-15)
        assert coefficients["1s"] == pytest.approx(-0.02, abs=1e-15)
        assert coefficients["2c"] == pytest.approx(0.003, abs=1e-15)
    mean = multiblade_mean(orbit, rotor)
    assert mean["coning"] == pytest.approx(0.04, abs=1e-15)
    assert mean["longitudinal_flapping"] == pytest.approx(0.01, abs=1e-15)
    assert mean["lateral_flapping"] == pytest.approx(-0.02, abs=1e-15)
