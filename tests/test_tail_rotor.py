"""The tail rotor in the assembled aircraft (Padfield Sec. 3.2.2): quasi-steady flapping with
delta_3 pitch-flap coupling, against the hover closed forms and against the main-rotor module's
own flap equations solved numerically with the tail rotor's data."""

import numpy as np
import pytest
from scipy.optimize import fsolve

from heliflight import load_aircraft
from heliflight.generated.rotor import quasi_steady_residual, rotor_loads
from heliflight.layout import PARAMETER
from heliflight.model import evaluate, state_vector
from heliflight.rotor import ROTOR_INPUT

SEA_LEVEL_DENSITY = 101325.0 / (287.05287 * 288.15)  # ISA: p_0 / (R T_0), kg/m^3
INFLOW, COLLECTIVE = 0.05, 0.2  # tail-rotor lambda_0T and theta_0T [rad]


def _tail_rotor(aircraft, **velocity):
    """Tail-rotor thrust [N] and coning [rad] at the given body velocities (no rates)."""
    state = dict(
        rotor_speed=aircraft.parameter("nominal_rotor_speed"),
        tail_rotor_inflow=INFLOW,
        tail_rotor_collective=COLLECTIVE,
        uniform_inflow=0.05,
        **velocity,
    )
    result = evaluate(aircraft, state_vector(state), dict(tail_rotor_collective=COLLECTIVE))
    return result.outputs["tail_rotor_thrust"], result.outputs["tail_rotor_coning"]


def _tail_data(aircraft):
    p = {name: aircraft.parameter(name) for name in PARAMETER.names}
    speed = p["tail_rotor_gear_ratio"] * p["nominal_rotor_speed"]
    radius = p["tail_rotor_radius"]
    solidity = p["tail_rotor_blade_count"] * p["tail_rotor_chord"] / (np.pi * radius)
    lock = (
        SEA_LEVEL_DENSITY
        * p["tail_rotor_chord"]
        * p["tail_rotor_lift_curve_slope"]
        * radius**4
        / p["tail_rotor_flap_inertia"]
    )
    scale = (1 - p["fin_blockage"]) * SEA_LEVEL_DENSITY * (speed * radius) ** 2 * np.pi * radius**2
    return p, speed, radius, solidity, lock, scale


@pytest.mark.parametrize("name", ["bo105", "lynx", "puma", "uh60a"])
@pytest.mark.parametrize("delta_3_deg", [0.0, 30.0, 45.0, -20.0])
def test_hover_thrust_and_coning_match_the_closed_forms(name, delta_3_deg):
    """Hover, hinged untwisted blades, uniform inflow lambda (textbook closed forms, e.g. Padfield
    Sec. 3.2.1 / Johnson, Helicopter Theory, Ch. 5): beta_0 = gamma/8 (theta - 4/3 lambda),
    C_T = a s / 2 (theta / 3 - lambda / 2), with theta = theta_0T - tan(delta_3) beta_0."""
    aircraft = load_aircraft(name).with_parameters(tail_rotor_delta_3=np.radians(delta_3_deg))
    p, _, _, solidity, lock, scale = _tail_data(aircraft)
    k_3 = np.tan(np.radians(delta_3_deg))
    coning = lock / 8 * (COLLECTIVE - 4 / 3 * INFLOW) / (1 + k_3 * lock / 8)
    pitch = COLLECTIVE - k_3 * coning
    thrust_coefficient = p["tail_rotor_lift_curve_slope"] * solidity / 2 * (pitch / 3 - INFLOW / 2)
    thrust, model_coning = _tail_rotor(aircraft)
    assert model_coning == pytest.approx(coning, rel=1e-9)
    assert thrust == pytest.approx(scale * thrust_coefficient, rel=1e-9)


def test_delta_3_reduces_the_thrust_sensitivity_to_pitch():
    aircraft = load_aircraft("bo105")
    with_coupling = aircraft.with_parameters(tail_rotor_delta_3=np.radians(45.0))
    without = aircraft.with_parameters(tail_rotor_delta_3=0.0)
    assert _tail_rotor(with_coupling)[0] < _tail_rotor(without)[0]
    assert _tail_rotor(with_coupling)[1] < _tail_rotor(without)[1]


def _tail_in_hub_axes(u, v, w, speed, radius):
    """Tail-rotor hub axes (derivation.tail_rotor): x_T = x_b, y_T = z_b, z_T = -y_b for every
    aircraft (positive pitch gives thrust along +y_b, Padfield's convention)."""
    return np.array([u, w, -v]) / (speed * radius)


@pytest.mark.parametrize("name", ["bo105", "puma"])
@pytest.mark.parametrize(("u", "v", "w"), [(40.0, 0.0, 0.0), (60.0, -3.0, 4.0), (-15.0, 5.0, 8.0)])
def test_forward_flight_matches_the_rotor_module_solved_numerically(name, u, v, w):
    """The aircraft's tail rotor against derivation.rotor's emitted quasi-steady flap rows and
    loads, with the tail rotor's data in a main-rotor parameter vector, and the delta_3 feedback
    found by a numerical root solve (fsolve) instead of the derived linear solve."""
    aircraft = load_aircraft(name)
    p, speed, radius, _, _, scale = _tail_data(aircraft)
    as_main_rotor = aircraft.with_parameters(
        rotor_radius=radius,
        blade_chord=p["tail_rotor_chord"],
        blade_count=p["tail_rotor_blade_count"],
        lift_curve_slope=p["tail_rotor_lift_curve_slope"],
        blade_flap_inertia=p["tail_rotor_flap_inertia"],
        hub_stiffness=0.0,
        blade_twist=0.0,
        profile_drag=p["tail_rotor_profile_drag"],
        profile_drag_thrust_factor=p["tail_rotor_profile_drag_thrust_factor"],
    ).params
    k_3 = np.tan(p["tail_rotor_delta_3"])
    mu = _tail_in_hub_axes(u, v, w, speed, radius)
    rotor_in = np.zeros(len(ROTOR_INPUT))
    values = dict(
        forward_velocity_ratio=mu[0],
        lateral_velocity_ratio=mu[1],
        normal_velocity_ratio=mu[2],
        uniform_inflow=INFLOW,
        rotor_speed=speed,
        air_density=SEA_LEVEL_DENSITY,
    )
    for key, value in values.items():
        rotor_in[ROTOR_INPUT.index[key]] = value

    def with_flapping(beta):
        x = rotor_in.copy()
        for key, value in zip(
            ("coning", "longitudinal_flapping", "lateral_flapping"), beta, strict=True
        ):
            x[ROTOR_INPUT.index[key]] = value
        x[ROTOR_INPUT.index["collective_pitch"]] = COLLECTIVE - k_3 * beta[0]
        x[ROTOR_INPUT.index["lateral_cyclic"]] = -k_3 * beta[1]
        x[ROTOR_INPUT.index["longitudinal_cyclic"]] = -k_3 * beta[2]
        return x

    def flap_rows(beta):
        residual, jacobian = np.empty(4), np.empty((4, 4))
        quasi_steady_residual(with_flapping(beta), as_main_rotor, residual, jacobian)
        return residual[:3]

    beta = fsolve(flap_rows, np.zeros(3), xtol=1e-12)
    loads = np.empty(6)
    rotor_loads(with_flapping(beta), as_main_rotor, loads)
    thrust, coning = _tail_rotor(
        aircraft, forward_velocity=u, lateral_velocity=v, vertical_velocity=w
    )
    assert coning == pytest.approx(beta[0], rel=1e-8)
    assert thrust == pytest.approx(scale * loads[0], rel=1e-8)


def test_thrust_depends_only_on_the_in_plane_speed():
    """An axisymmetric rotor with no applied cyclic: turning the in-plane velocity about the shaft
    leaves the thrust unchanged (here u and w are in the tail rotor's disc plane)."""
    aircraft = load_aircraft("lynx")
    thrusts = [
        _tail_rotor(aircraft, forward_velocity=50 * np.cos(a), vertical_velocity=50 * np.sin(a))[0]
        for a in np.linspace(0.0, 2 * np.pi, 7)
    ]
    assert np.ptp(thrusts) < 1e-9 * abs(thrusts[0])
    assert abs(thrusts[0] - _tail_rotor(aircraft)[0]) > 1e-3 * abs(thrusts[0])  # speed matters
