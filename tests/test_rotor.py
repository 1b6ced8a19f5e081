"""Level 1 main rotor (Padfield Sec. 3.2.1): the derived closed forms against independent
quadrature, the book's printed forms and momentum theory."""

import json

import numpy as np
import pytest

from derivation import rotor as derived
from heliflight import load_aircraft
from heliflight.cli import main
from heliflight.generated.rotor import rotor_groups, rotor_loads
from heliflight.rotor import ROTOR_INPUT, RotorInputError, solve_rotor
from tests.conftest import disc_mean

BO105 = load_aircraft("bo105")


def _random_rotor_input(rng, **fixed):
    values = {
        "forward_velocity_ratio": rng.uniform(-0.3, 0.4),
        "lateral_velocity_ratio": rng.uniform(-0.3, 0.3),
        "normal_velocity_ratio": rng.uniform(-0.05, 0.05),
        "uniform_inflow": rng.uniform(0, 0.08),
        "longitudinal_inflow": rng.uniform(-0.03, 0.03),
        "lateral_inflow": rng.uniform(-0.03, 0.03),
        "roll_rate_ratio": rng.uniform(-0.02, 0.02),
        "pitch_rate_ratio": rng.uniform(-0.02, 0.02),
        "yaw_rate_ratio": rng.uniform(-0.02, 0.02),
        "roll_acceleration_ratio": rng.uniform(-0.01, 0.01),
        "pitch_acceleration_ratio": rng.uniform(-0.01, 0.01),
        "collective_pitch": rng.uniform(0.05, 0.3),
        "longitudinal_cyclic": rng.uniform(-0.1, 0.1),
        "lateral_cyclic": rng.uniform(-0.1, 0.1),
        "coning": rng.uniform(0, 0.08),
        "longitudinal_flapping": rng.uniform(-0.05, 0.05),
        "lateral_flapping": rng.uniform(-0.05, 0.05),
        "coning_rate": rng.uniform(-0.01, 0.01),
        "longitudinal_flapping_rate": rng.uniform(-0.01, 0.01),
        "lateral_flapping_rate": rng.uniform(-0.01, 0.01),
        "rotor_speed": 44.4,
        "air_density": 1.225,
    }
    values.update(fixed)
    return ROTOR_INPUT.vector(values)


def _numeric_substitution(rotor_in, params):
    from derivation.layouts import PARAMETER as P
    from derivation.layouts import ROTOR_INPUT as RI

    values = {v.sym: x for v, x in zip(RI, rotor_in, strict=True)}
    values |= {v.sym: x for v, x in zip(P, params, strict=True)}
    groups = {g: float(e.subs(values)) for g, e in derived.GROUPS.items()}
    return values | groups


def test_the_fixed_disc_rule_is_exact_to_its_degrees_and_not_beyond():
    """The rule of tests.conftest.disc_mean against closed forms: the integral of r^5 over [0, 1]
    is 1/6, the azimuth means of cos^4 and cos^2 sin^2 are 3/8 and 1/8."""
    assert disc_mean(lambda r, c, s: r**5 * c**4, 5, 4) == pytest.approx(3 / 48, rel=1e-14)
    assert disc_mean(lambda r, c, s: r**5 * c**2 * s**2, 5, 4) == pytest.approx(1 / 48, rel=1e-14)
    assert disc_mean(lambda r, c, s: r**5, 3, 0) != pytest.approx(1 / 6, rel=1e-6)
    assert disc_mean(lambda r, c, s: c**4, 0, 3) != pytest.approx(3 / 8, rel=1e-6)


# The loads and flap equations against quadrature over the blade: tests/test_rotor_offset.py,
# for this centre-spring rotor (e = 0) and an offset-hinge one.


def test_thrust_equals_the_printed_closed_form(rng):
    """Padfield Sec. 3.2.1: C_T = a0 s/2 [theta_0 (1/3 + mu^2/2) + mu/2 (theta_1sw + p_w/2)
    + (mu_z - lambda_0)/2 + (1 + mu^2) theta_tw / 4] (uniform inflow, steady flapping)."""
    params = BO105.params
    a0, chord, radius = (
        BO105.parameter(n) for n in ("lift_curve_slope", "blade_chord", "rotor_radius")
    )
    solidity = 4 * chord / (np.pi * radius)
    twist = BO105.parameter("blade_twist")
    for _ in range(10):
        rotor_in = _random_rotor_input(
            rng,
            longitudinal_inflow=0.0,
            lateral_inflow=0.0,
            coning_rate=0.0,
            longitudinal_flapping_rate=0.0,
            lateral_flapping_rate=0.0,
            yaw_rate_ratio=0.0,
            lateral_velocity_ratio=0.0,  # hub-wind axes, as the book prints it
        )
        s = ROTOR_INPUT.as_dict(rotor_in)
        mu, p_w = s["forward_velocity_ratio"], s["roll_rate_ratio"]
        book = (
            a0
            * solidity
            / 2
            * (
                s["collective_pitch"] * (1 / 3 + mu**2 / 2)
                + mu / 2 * (s["longitudinal_cyclic"] + p_w / 2)
                + (s["normal_velocity_ratio"] - s["uniform_inflow"]) / 2
                + (1 + mu**2) * twist / 4
            )
        )
        loads = np.empty(6)
        rotor_loads(rotor_in, params, loads)
        assert loads[0] == pytest.approx(book, rel=1e-12)


def test_quasi_steady_coning_equals_the_printed_closed_form():
    """Centre-spring coning, steady flapping, no hub rates (Padfield Sec. 3.2.1; Johnson,
    Helicopter Theory, Sec. 5.4 for nu = lambda_beta):
    lambda_beta^2 beta_0 = gamma/8 [theta_0 (1 + mu^2) + theta_tw (4/5 + 2/3 mu^2)
    + 4/3 (mu_z - lambda_0) + 4/3 mu theta_1sw]."""
    for mu, theta_1s in ((0.0, 0.0), (0.15, -0.03), (0.35, -0.08)):
        sol = solve_rotor(BO105, mu, 0.01, np.radians(10), theta_1s, 0.02)
        twist = BO105.parameter("blade_twist")
        book = (
            sol.lock_number
            / (8 * sol.flap_frequency_ratio_squared)
            * (
                np.radians(10) * (1 + mu**2)
                + twist * (0.8 + 2 * mu**2 / 3)
                + 4 / 3 * (0.01 - sol.uniform_inflow)
                + 4 / 3 * mu * theta_1s
            )
        )
        assert sol.converged
        assert sol.coning == pytest.approx(book, rel=1e-10)


def test_hover_cyclic_response_follows_the_stiffness_number():
    """Hover: beta_1c = (-theta_1s + S theta_1c)/(1 + S^2),
    beta_1s = (theta_1c + S theta_1s)/(1 + S^2)."""
    for theta_1s, theta_1c in ((0.05, 0.0), (0.0, 0.04), (-0.03, 0.02)):
        sol = solve_rotor(BO105, 0.0, 0.0, np.radians(12), theta_1s, theta_1c)
        s_beta = sol.stiffness_number
        assert sol.longitudinal_flapping == pytest.approx(
            (-theta_1s + s_beta * theta_1c) / (1 + s_beta**2), rel=1e-10
        )
        assert sol.lateral_flapping == pytest.approx(
            (theta_1c + s_beta * theta_1s) / (1 + s_beta**2), rel=1e-10
        )
    assert s_beta == pytest.approx(8 * (1.2481 - 1) / 5.072, rel=1e-3)  # Bo105 groups, Table 4B.1


def test_inflow_follows_momentum_theory():
    hover = solve_rotor(BO105, 0.0, 0.0, np.radians(14), 0.0, 0.0)
    assert hover.uniform_inflow == pytest.approx(np.sqrt(hover.thrust_coefficient / 2), rel=1e-12)
    for mu_z in (-0.02, -0.05):  # axial climb: the hub moves up the shaft
        climb = solve_rotor(BO105, 0.0, mu_z, np.radians(14), 0.0, 0.0)
        ct = climb.thrust_coefficient
        assert climb.uniform_inflow == pytest.approx(
            mu_z / 2 + np.sqrt(mu_z**2 / 4 + ct / 2), rel=1e-12
        )
    fast = solve_rotor(BO105, 0.45, 0.0, np.radians(10), -0.1, 0.0)
    assert fast.uniform_inflow == pytest.approx(fast.thrust_coefficient / (2 * 0.45), rel=2e-3)


def test_descent_through_the_vortex_ring_region_is_finite_and_continuous():
    previous = None
    for mu_z in np.linspace(0.0, 0.2, 81):  # up to ~3x the hover inflow
        sol = solve_rotor(BO105, 0.0, mu_z, np.radians(14), 0.0, 0.0)
        assert sol.converged and np.isfinite(sol.uniform_inflow)
        if previous is not None:
            assert abs(sol.uniform_inflow - previous) < 0.01
        previous = sol.uniform_inflow


def test_ground_effect_increases_thrust_and_vanishes_far_from_the_ground():
    free = solve_rotor(BO105, 0.0, 0.0, np.radians(14), 0.0, 0.0)
    far = solve_rotor(BO105, 0.0, 0.0, np.radians(14), 0.0, 0.0, height_over_radius=1e4)
    near = solve_rotor(BO105, 0.0, 0.0, np.radians(14), 0.0, 0.0, height_over_radius=0.8)
    assert far.thrust_coefficient == pytest.approx(free.thrust_coefficient, rel=1e-8)
    assert near.thrust_coefficient > 1.02 * free.thrust_coefficient
    with pytest.raises(RotorInputError, match="height_over_radius"):
        solve_rotor(BO105, 0.0, 0.0, 0.2, 0.0, 0.0, height_over_radius=0.2)


def test_rotor_groups_match_the_published_values():
    groups = np.empty(4)
    rotor_groups(ROTOR_INPUT.vector(rotor_speed=44.4, air_density=1.225), BO105.params, groups)
    lock, solidity, lambda_sq, _ = groups
    assert lock == pytest.approx(5.087, rel=5e-3)  # Padfield Table 4B.1 (5.072 from its own data)
    assert solidity == pytest.approx(0.070, rel=5e-3)
    assert lambda_sq == pytest.approx(1.248, rel=1e-3)


def test_rotor_command_prints_the_documented_json(capsys):
    code = main(["rotor", "bo105", "--mu", "0.2", "--theta0", "12", "--theta1s", "-4", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0
    assert set(result) == {
        "CT",
        "CH",
        "CY",
        "CQ",
        "lambda0",
        "beta0_deg",
        "beta1c_deg",
        "beta1s_deg",
        "converged",
        "vortex_ring",
    }
    assert result["converged"] is True and result["vortex_ring"] is False
    assert main(["rotor", "bo105", "--mu", "0.2", "--theta0", "12", "--height-over-R", "0.1"]) == 2
    assert "height_over_radius" in capsys.readouterr().err


def test_a_clockwise_rotor_mirrors_the_lateral_response():
    """The mirror image of a rotor: azimuth, cyclic and flapping coefficients are measured in the
    sense of rotation and stay the same; the roll rate and the side force change sign."""
    import dataclasses

    from heliflight.aircraft import Entry

    entries = dict(BO105.entries, rotation_sense=Entry(-1.0, "1", "mirrored for the test"))
    mirrored = dataclasses.replace(BO105, entries=entries)
    left = solve_rotor(
        BO105, 0.25, 0.01, 0.2, -0.05, 0.03, roll_rate_ratio=0.01, pitch_rate_ratio=0.005
    )
    right = solve_rotor(
        mirrored, 0.25, 0.01, 0.2, -0.05, 0.03, roll_rate_ratio=-0.01, pitch_rate_ratio=0.005
    )
    for name in (
        "thrust_coefficient",
        "h_force_coefficient",
        "torque_coefficient",
        "coning",
        "longitudinal_flapping",
        "lateral_flapping",
        "uniform_inflow",
    ):
        assert getattr(right, name) == pytest.approx(getattr(left, name), rel=1e-12)
    assert right.side_force_coefficient == pytest.approx(-left.side_force_coefficient, rel=1e-12)
