"""Level 2 blade-element rotor (derivation/blade_element.py) against independent references:
the Level 1 closed forms (generated/rotor.py) in the Level 1 limit, Gauss quadrature of the
derivation's own integrand at other station counts, the multiblade flap equations, RK4's order,
and a simulation from a Level 1 trim."""

import numpy as np
import pytest
import sympy as sp

from heliflight import load_aircraft
from heliflight.blade_element import derivatives, model_params, start_state
from heliflight.errors import InputError
from heliflight.generated.blade_element import (
    blade_element_rotor_linear,
    blade_element_rotor_small_angle,
    blade_flap_acceleration,
)
from heliflight.generated.rotor import flap_equations, rotor_loads
from heliflight.layout import PARAMETER
from heliflight.rotor import ROTOR_INPUT

BO105 = load_aircraft("bo105")
OMEGA = 44.4
LABELS = ("C_T", "C_H", "C_Y", "C_Q", "L_h", "M_h")


def _level1_limit_params():
    """Bo105 in the Level 1 limit: centre spring (e = 0), constant profile drag."""
    p = BO105.params.copy()
    p[PARAMETER.index["hinge_offset"]] = 0.0
    p[PARAMETER.index["profile_drag_thrust_factor"]] = 0.0
    return p


def _rotor_input(mu, **extra):
    values = dict(
        forward_velocity_ratio=mu,
        lateral_velocity_ratio=0.3 * mu,
        normal_velocity_ratio=0.01,
        uniform_inflow=0.05,
        longitudinal_inflow=0.01,
        lateral_inflow=-0.005,
        roll_rate_ratio=0.004,
        pitch_rate_ratio=-0.003,
        yaw_rate_ratio=0.002,
        collective_pitch=0.2,
        longitudinal_cyclic=-0.06,
        lateral_cyclic=0.02,
        coning=0.05,
        longitudinal_flapping=0.03,
        lateral_flapping=-0.01,
        coning_rate=0.002,
        longitudinal_flapping_rate=-0.003,
        lateral_flapping_rate=0.001,
        rotor_speed=OMEGA,
        air_density=1.225,
    )
    values.update(extra)
    return values, ROTOR_INPUT.vector(values)


def _blades_on(values, psi_r, omega=OMEGA):
    """Blade (beta_k, beta_dot_k) on multiblade flapping (an independent statement of
    beta_k = beta_0 + beta_1c cos psi_k + beta_1s sin psi_k, differentiated by hand)."""
    b0, b1c, b1s = (values[n] for n in ("coning", "longitudinal_flapping", "lateral_flapping"))
    rates = ("coning_rate", "longitudinal_flapping_rate", "lateral_flapping_rate")
    d0, d1c, d1s = (omega * values[n] for n in rates)  # d/dt = Omega d/dpsi
    blades = []
    for k in range(4):
        psi = psi_r + k * np.pi / 2
        c, s = np.cos(psi), np.sin(psi)
        blades += [b0 + b1c * c + b1s * s, d0 + (d1c + omega * b1s) * c + (d1s - omega * b1c) * s]
    return blades


def _revolution_mean(function, values, rotor_in, params, n=60, omega=OMEGA):
    """Hub loads averaged over azimuth (blades at their own azimuths); 4 blades repeat every
    quarter revolution. ``params``: layouts.PARAMETER, passed on with the section data and the
    file's span stations after them (model_params)."""
    total, out = np.zeros(12), np.empty(12)
    params = model_params(BO105, params)
    for psi_r in np.linspace(0.0, np.pi / 2, n, endpoint=False):
        function(rotor_in, psi_r, *_blades_on(values, psi_r, omega), params, out)
        total += out
    mean = total / n
    return mean[[0, 1, 2, 3, 6, 7]]


STEADY = dict(  # steady flight: no body rates, steady (periodic) flapping
    roll_rate_ratio=0.0,
    pitch_rate_ratio=0.0,
    yaw_rate_ratio=0.0,
    coning_rate=0.0,
    longitudinal_flapping_rate=0.0,
    lateral_flapping_rate=0.0,
)


@pytest.mark.parametrize("sideslip", [0.0, 0.3])
@pytest.mark.parametrize("mu", [0.0, 0.1, 0.2, 0.35])
def test_level1_limit_matches_the_closed_forms(mu, sideslip):
    """Linear aerodynamics in small-angle sections, e = 0, centre spring, same inflow, blades on
    the Level 1 flapping, steady flight, arbitrary rotor inputs: the rotor-averaged thrust,
    torque and hub moments equal Level 1's within 1%. What remains is Level 1's truncation
    (third-order terms) and its neglect of the profile drag's share of the thrust. (The in-plane
    force is checked at the trims below: at these inputs it passes near zero at mu = 0.2, where
    the same truncation, 1e-4 of C_T, is 1% of it.)"""
    params = _level1_limit_params()
    values, rotor_in = _rotor_input(mu, lateral_velocity_ratio=sideslip * mu, **STEADY)
    level1 = np.empty(6)
    rotor_loads(rotor_in, params, level1)
    level2 = _revolution_mean(blade_element_rotor_small_angle, values, rotor_in, params)
    for k in (0, 3, 4, 5):
        one, two = level1[k], level2[k]
        assert abs(two - one) <= 0.01 * abs(one), f"mu {mu}: {LABELS[k]} {two:.6g} vs {one:.6g}"


@pytest.fixture(scope="module")
def bo105_trims():
    from heliflight.trim import trim

    return {speed: trim(BO105, speed) for speed in (0.0, 45.0, 90.0, 140.0)}


@pytest.mark.parametrize("speed", [0.0, 45.0, 90.0, 140.0])
def test_level1_limit_at_the_bo105_trims(bo105_trims, speed):
    """The Level 1 limit at the rotor inputs of Bo105 Level 1 trims, hover to mu ~ 0.33 (the
    loads recomputed with delta_2 = 0 on both sides): thrust, torque and hub moments within 1%,
    and the in-plane force (C_H, C_Y) within 1% of its magnitude."""
    from heliflight.model import AIRCRAFT_STATE

    found = bo105_trims[speed]
    state, outputs = AIRCRAFT_STATE.as_dict(found.state), found.outputs
    values = {n: outputs[n] for n in ("forward_velocity_ratio", "lateral_velocity_ratio")}
    values |= {n: outputs[n] for n in ("normal_velocity_ratio", "air_density")}
    names = ("uniform_inflow", "longitudinal_inflow", "lateral_inflow", "collective_pitch")
    names += ("longitudinal_cyclic", "lateral_cyclic", "coning", "longitudinal_flapping")
    names += ("lateral_flapping", "rotor_speed")
    values |= {n: state[n] for n in names}
    values |= dict.fromkeys(("coning_rate", "longitudinal_flapping_rate"), 0.0)
    values |= dict.fromkeys(("lateral_flapping_rate", "roll_rate_ratio"), 0.0)
    values |= dict.fromkeys(("pitch_rate_ratio", "yaw_rate_ratio"), 0.0)
    rotor_in = ROTOR_INPUT.vector(values)
    assert np.all(np.abs(found.state[3:6]) < 1e-9)  # straight flight: no body rates
    mu = np.hypot(values["forward_velocity_ratio"], values["lateral_velocity_ratio"])
    assert mu < 0.36
    params = _level1_limit_params()
    level1 = np.empty(6)
    rotor_loads(rotor_in, params, level1)
    level2 = _revolution_mean(
        blade_element_rotor_small_angle, values, rotor_in, params, omega=values["rotor_speed"]
    )
    for k in (0, 3, 4, 5):
        one, two = level1[k], level2[k]
        assert abs(two - one) <= 0.01 * abs(one), f"mu {mu}: {LABELS[k]} {two:.6g} vs {one:.6g}"
    in_plane = np.hypot(level1[1], level1[2])
    assert np.hypot(*(level2[1:3] - level1[1:3])) <= 0.01 * in_plane, (level1, level2)


@pytest.mark.parametrize("mu", [0.0, 0.1])
def test_exact_sections_stay_near_the_level1_limit(mu):
    """Exact inflow angle, section speed and flap angle (atan2, U = sqrt(U_T^2 + U_P^2)): with
    little reversed flow the thrust and torque differ from the small-angle limit by the
    neglected higher-order terms only (a few %). (At mu = 0.35 the reversed-flow region, where
    the exact sections lift downwards for positive pitch and Level 1 lifts upwards, makes
    tens of %.)"""
    params = _level1_limit_params()
    values, rotor_in = _rotor_input(mu, **STEADY)
    small = _revolution_mean(blade_element_rotor_small_angle, values, rotor_in, params)
    exact = _revolution_mean(blade_element_rotor_linear, values, rotor_in, params)
    assert abs(exact[0] - small[0]) < 0.03 * abs(small[0])
    assert abs(exact[3] - small[3]) < 0.05 * abs(small[3])


def _element_integrand(small_angle):
    """The derivation's element flap moment and thrust density of one blade, as numpy
    functions of r_b (other inputs substituted)."""
    from derivation import blade_element as be
    from derivation.layouts import PARAMETER as P
    from derivation.layouts import ROTOR_INPUT as RI

    values, rotor_in = _rotor_input(0.3)
    subs = {v.sym: x for v, x in zip(RI, rotor_in, strict=True)}
    subs |= {v.sym: x for v, x in zip(P, _level1_limit_params(), strict=True)}
    subs |= {be.psi: 2.0, be.beta: 0.04, be.beta_dot: 0.3}
    entries = dict(be.element_entries("small_angle" if small_angle else "linear"))
    expr = [be.flap_moment, -be.force_hub[2]]
    for symbol in reversed(list(entries)):  # substitute the stage entries back
        expr = [sp.sympify(e).xreplace({symbol: sp.sympify(entries[symbol])}) for e in expr]
    expr = [e.xreplace({k: sp.Float(v) for k, v in subs.items()}) for e in expr]
    span = subs[be.R] - subs[be.e]
    return sp.lambdify(be.r_b, expr, "numpy"), float(span)


def _gauss(f, span, n):
    x, w = np.polynomial.legendre.leggauss(n)
    r = span * (1 + x) / 2
    return span / 2 * np.array([w @ np.asarray(v, dtype=float) for v in f(r)])


def test_span_quadrature_converges():
    """Small-angle sections: the integrand is a polynomial in r_b, so Gauss rules from 3
    stations on agree to rounding; exact sections (atan2, sqrt): the error falls with the
    station count (against a 64-station rule)."""
    f, radius = _element_integrand(small_angle=True)
    reference = _gauss(f, radius, 64)
    for n in (3, 4, 8, 16):
        assert np.allclose(_gauss(f, radius, n), reference, rtol=1e-12, atol=0)
    assert not np.allclose(_gauss(f, radius, 1), reference, rtol=1e-3)
    f, radius = _element_integrand(small_angle=False)
    reference = _gauss(f, radius, 64)
    errors = [np.max(np.abs(_gauss(f, radius, n) / reference - 1)) for n in (2, 4, 8, 16)]
    assert all(b < a for a, b in zip(errors, errors[1:], strict=False)), errors
    assert errors[-1] < 1e-6, errors


def test_blade_flap_equations_match_the_multiblade_equations_in_hover():
    """Hover, hub at rest: each blade's flap acceleration (first principles, at its azimuth)
    equals the blade acceleration that Level 1's multiblade equations give, within the
    truncation of the small amplitudes (1% of Omega^2 times the largest flap angle)."""
    params = _level1_limit_params()
    values, rotor_in = _rotor_input(
        0.0, lateral_velocity_ratio=0.0, normal_velocity_ratio=0.0, roll_rate_ratio=0.0,
        pitch_rate_ratio=0.0, yaw_rate_ratio=0.0, coning=0.02, longitudinal_flapping=0.01,
        lateral_flapping=-0.008, coning_rate=0.003, longitudinal_flapping_rate=-0.002,
        lateral_flapping_rate=0.001, longitudinal_inflow=0.0, lateral_inflow=0.0,
    )  # fmt: skip
    C, K, f = np.empty((3, 3)), np.empty((3, 3)), np.empty(3)
    flap_equations(rotor_in, params, C, K, f)
    names = ("coning", "longitudinal_flapping", "lateral_flapping")
    x = np.array([values[n] for n in names])
    xp = np.array([values[n + "_rate"] for n in names])
    xpp = f - C @ xp - K @ x  # d^2/dpsi^2 of the multiblade coordinates
    psi_r, out = 0.3, np.empty(12)
    blades = _blades_on(values, psi_r)
    blade_element_rotor_small_angle(rotor_in, psi_r, *blades, model_params(BO105, params), out)
    zero, got = np.zeros(12), np.empty(1)
    scale = 0.01 * OMEGA**2 * np.max(np.abs(x))  # 1% of the flap angles times Omega^2
    for k in range(4):
        psi = psi_r + k * np.pi / 2
        c, s = np.cos(psi), np.sin(psi)
        expected = xpp[0] + (xpp[1] + 2 * xp[2] - x[1]) * c + (xpp[2] - 2 * xp[1] - x[2]) * s
        blade_flap_acceleration(
            zero, zero, psi, OMEGA, 0.0, blades[2 * k], blades[2 * k + 1], out[8 + k], params, got
        )
        assert abs(got[0] - OMEGA**2 * expected) < scale, (k, got[0], OMEGA**2 * expected)


@pytest.fixture(scope="module")
def trim80():
    from heliflight.trim import trim

    return trim(BO105, 80.0)


def test_start_state_puts_the_blades_on_the_trim_flapping(trim80):
    x = start_state(BO105, trim80.state)
    from heliflight.variants import model_layout

    layout = model_layout("blade_element")
    assert layout.names[12] == "blade_flap_1" and layout.names[13] == "blade_flap_rate_1"
    assert x[layout.index["rotor_azimuth"]] == 0.0
    x_dot = derivatives(BO105, x, trim80.demand)
    assert np.all(np.isfinite(x_dot))
    assert x_dot[layout.index["rotor_azimuth"]] == pytest.approx(x[layout.index["rotor_speed"]])


def test_other_blade_counts_are_refused():
    three = BO105.with_parameters(blade_count=3.0)
    with pytest.raises(InputError, match="blade_count: got 3, expected 4"):
        start_state(three, np.zeros(len(BO105.params)))


def test_simulate_bo105_one_second_from_a_level1_trim(trim80):
    """1 s (about 7 revolutions) from the Level 1 trim at 80 kt: finite, bounded, and the
    revolution-averaged body accelerations small (the Level 2 rotor trims near Level 1)."""
    from heliflight.simulate import simulate

    dt = 1 / 360  # 7 deg of azimuth
    result = simulate(BO105, trim80, duration=1.0, dt=dt, model="blade_element")
    states, layout_names = result.states, list(result.state_names)
    assert np.all(np.isfinite(states))
    u, q = layout_names.index("forward_velocity"), layout_names.index("pitch_rate")
    assert np.max(np.abs(states[:, u] - states[0, u])) < 1.0  # m/s in 1 s
    assert np.max(np.abs(states[:, q])) < np.radians(10)
    for k in range(1, 5):
        assert np.max(np.abs(states[:, layout_names.index(f"blade_flap_{k}")])) < np.radians(15)


@pytest.mark.parametrize("model", ["blade_element_small_angle", "blade_element"])
def test_rk4_converges_with_the_time_step(trim80, model):
    """Halving the step shrinks the change of the final state about 16 times (RK4's order), in
    the asymptotic range (measured with the linear sections: 93, 8.5, 17.6 for the step pairs
    from 1/200 s to 1/3200 s; the coarser ones are not yet asymptotic). With the aerofoil table
    the right-hand side is piecewise bilinear in alpha and M (its derivative jumps at the grid
    lines), so RK4's fourth order is not expected: only convergence (measured 45 here)."""
    from heliflight.simulate import simulate

    def final(dt):
        run = simulate(BO105, trim80, duration=0.2, dt=dt, model=model)
        return run.states[-1]

    a, b, c = (final(1 / n) for n in (800, 1600, 3200))  # 3.2, 1.6, 0.8 deg of azimuth
    ratio = np.linalg.norm(a - b) / np.linalg.norm(b - c)
    if model == "blade_element":
        assert ratio > 4, ratio
    else:
        assert 10 < ratio < 24, ratio


def test_cli_simulates_the_blade_element_model(tmp_path):
    from heliflight.cli import main

    out = tmp_path / "run.csv"
    args = ["simulate", "bo105", "--speed", "80", "--model", "blade_element", "--dt", "0.002"]
    assert main([*args, "--duration", "0.2", "--out", str(out)]) == 0
    assert out.exists()
