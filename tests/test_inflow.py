"""Rotor inflow (Padfield Sec. 3.2.1): aerodynamic hub moments against quadrature and the spring
moments, the Pitt-Peters dynamic inflow against momentum theory, Peters' published hover
equations and time constant, its smoothness through hover and its frame invariance."""

import numpy as np
import pytest
import sympy as sp

from derivation import inflow as derived_inflow
from derivation import rotor as derived
from heliflight import load_aircraft
from heliflight.generated.inflow import (
    aerodynamic_moments,
    inflow_rates,
    quasi_steady_residual,
    uniform_inflow_rate,
)
from heliflight.generated.rotor import quasi_steady_residual as rotor_quasi_steady_residual
from heliflight.generated.rotor import rotor_loads
from heliflight.layout import PARAMETER
from heliflight.rotor import ROTOR_INPUT, solve_rotor
from tests.conftest import central_difference, disc_mean, polynomial_degrees

BO105 = load_aircraft("bo105")
OMEGA = BO105.parameter("nominal_rotor_speed")
INFLOW = [ROTOR_INPUT.index[n] for n in ("uniform_inflow", "lateral_inflow", "longitudinal_inflow")]
APPARENT_MASS_UNIFORM = 8 / (3 * np.pi)  # impermeable disc (Pitt & Peters 1981)
APPARENT_MASS_HARMONIC = 16 / (45 * np.pi)


def _params(sense=1.0, hub_stiffness=None):
    params = BO105.params.copy()
    params[PARAMETER.index["rotation_sense"]] = sense
    if hub_stiffness is not None:
        params[PARAMETER.index["hub_stiffness"]] = hub_stiffness
    return params


def _random_rotor_input(rng, **fixed):
    values = {
        "forward_velocity_ratio": rng.uniform(-0.3, 0.4),
        "lateral_velocity_ratio": rng.uniform(-0.3, 0.3),
        "normal_velocity_ratio": rng.uniform(-0.05, 0.05),
        "uniform_inflow": rng.uniform(0.01, 0.08),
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
        "rotor_speed": OMEGA,
        "air_density": 1.225,
    }
    values.update(fixed)
    return ROTOR_INPUT.vector(values)


def _rates(rotor_in, params):
    out, jacobian = np.empty(3), np.empty((3, 3))
    inflow_rates(rotor_in, params, out, jacobian)
    return out, jacobian


def _moments(rotor_in, params):
    out = np.empty(2)
    aerodynamic_moments(rotor_in, params, out)
    return out


def _thrust(rotor_in, params):
    loads = np.empty(6)
    rotor_loads(rotor_in, params, loads)
    return loads[0]


def _steady_inflow(rotor_in, params, tolerance=1e-15):
    """Newton on the emitted rates = 0 for (lambda_0, lambda_1s, lambda_1c), the rest held."""
    x = rotor_in.copy()
    for _ in range(50):
        rates, jacobian = _rates(x, params)
        if np.max(np.abs(rates)) < tolerance:
            return x
        x[INFLOW] -= np.linalg.solve(jacobian, rates)
    raise AssertionError(f"no steady inflow: rates {rates}")


def _solved_rotor_input(sol, advance_ratio, normal_velocity_ratio, controls, height=None):
    collective, theta_1s, theta_1c = controls
    return ROTOR_INPUT.vector(
        forward_velocity_ratio=advance_ratio,
        normal_velocity_ratio=normal_velocity_ratio,
        collective_pitch=collective,
        longitudinal_cyclic=theta_1s,
        lateral_cyclic=theta_1c,
        coning=sol.coning,
        longitudinal_flapping=sol.longitudinal_flapping,
        lateral_flapping=sol.lateral_flapping,
        uniform_inflow=sol.uniform_inflow,
        rotor_speed=OMEGA,
        air_density=1.225,
        radius_over_height=0.0 if height is None else 1.0 / height,
    )


# --- Aerodynamic hub moments.


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_aerodynamic_moments_equal_quadrature_of_the_lift_moment(rng, sense):
    """Moment about the hub centre of the first-order lift (up the shaft, at r_bar e_r), computed
    here with numpy's cross product in hub axes and integrated by a fixed Gauss-Legendre and
    periodic trapezoid rule that is exact for it (the lift is a polynomial in r_bar, cos psi and
    sin psi; the lever arm adds one degree to each)."""
    params = _params(sense)
    lift = derived.lift.subs(derived.eps, 1)
    gens = (derived.r_bar, derived.cos_psi, derived.sin_psi)
    for _ in range(3):
        rotor_in = _random_rotor_input(rng)
        values = {v.sym: x for v, x in zip(derived.ROTOR_INPUT, rotor_in, strict=True)}
        values |= {v.sym: x for v, x in zip(derived.PARAMETER, params, strict=True)}
        values[derived.e_bar] = float(derived.GROUPS[derived.e_bar].subs(values))
        assert values[derived.e_bar] == 0  # the lever arm r_bar e_r below is the e = 0 one
        numeric = lift.xreplace({k: sp.Float(v) for k, v in values.items()})
        f = sp.lambdify(gens, numeric)
        r_degree, trig_degree = polynomial_degrees(numeric, *gens)

        def moment(r, cos_psi, sin_psi, axis, f=f):
            position = r * np.array([-cos_psi, sense * sin_psi, 0.0])  # r_bar e_r
            force = np.array([0.0, 0.0, -f(r, cos_psi, sin_psi)])  # lift, up = -z
            return np.cross(position, force)[axis]

        per_disc = float((derived.a_0 * derived.s / 2).subs(derived.GROUPS).subs(values))
        got = _moments(rotor_in, params)
        for axis in (0, 1):
            mean = disc_mean(moment, r_degree + 1, trig_degree + 1, axis=axis)
            assert got[axis] == pytest.approx(per_disc * mean, rel=1e-9, abs=1e-15)


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_aerodynamic_moments_balance_the_spring_moments_in_steady_flapping(sense):
    """Steady flapping without hub rates: each blade's first-harmonic aerodynamic flap moment is
    carried by its centre spring, so the lift's hub moments equal rotor_loads' spring moments."""
    radius = BO105.parameter("rotor_radius")
    scale = 1.225 * (OMEGA * radius) ** 2 * np.pi * radius**3
    params = _params(sense)
    for mu, controls in ((0.0, (0.2, 0.05, -0.03)), (0.25, (0.2, -0.06, 0.02))):
        # the density of _solved_rotor_input (solve_rotor's default is the emitted ISA's,
        # 1.2249999818 kg/m^3, which moves the flapping by 1e-8)
        sol = solve_rotor(BO105, mu, 0.01, *controls, air_density=1.225)
        rotor_in = _solved_rotor_input(sol, mu, 0.01, controls)
        loads = np.empty(6)
        rotor_loads(rotor_in, params, loads)
        moments = _moments(rotor_in, params) * scale
        assert np.max(np.abs(loads[4:])) > 500.0  # a hingeless rotor: large hub moments
        assert moments == pytest.approx(loads[4:], rel=1e-10)


# --- Steady state: momentum theory and Pitt-Peters' wake-skew gains.


@pytest.mark.parametrize(
    ("normal_velocity_ratio", "height"), [(0.0, None), (-0.04, None), (0.03, None), (0.0, 0.8)]
)
def test_steady_uniform_inflow_in_axial_flight_is_solve_rotors_momentum_inflow(
    normal_velocity_ratio, height
):
    """Hover, climb, descent, ground effect; with cyclic, so that the hub moments and the
    harmonic inflow are not zero."""
    controls = (np.radians(12), 0.04, -0.03)
    sol = solve_rotor(BO105, 0.0, normal_velocity_ratio, *controls, height_over_radius=height)
    rotor_in = _solved_rotor_input(sol, 0.0, normal_velocity_ratio, controls, height)
    steady = _steady_inflow(rotor_in, BO105.params)
    assert steady[INFLOW[0]] == pytest.approx(sol.uniform_inflow, rel=1e-12)
    assert np.min(np.abs(steady[INFLOW[1:]])) > 1e-5


def test_steady_uniform_row_is_the_momentum_equation():
    """Symbolically: in axial flight the uniform row's steady state is rotor.inflow_residual, and
    the uniform-only rate is (k_G C_T - 2 V_T lambda_0) / (8 / 3 pi) at any advance ratio."""
    no_floor = {derived_inflow.FLOOR_SQ: 0}  # the floor only acts where V_T = 0
    axial = {derived.mu_x: 0, derived.mu_y: 0}
    momentum = derived.inflow_residual.xreplace(no_floor)  # with derivation.vortex_ring's V_0
    row = derived_inflow.quasi_steady_inflow_residual[0].xreplace(no_floor).subs(axial)
    assert sp.simplify(row - momentum.subs(axial)) == 0
    rate = derived_inflow.uniform_inflow_rate(
        derived.C_T, derived.mu_sq, derived.mu_z, derived.lambda_0, derived.R_over_h
    )
    assert sp.simplify(rate.xreplace(no_floor) * 8 / (3 * sp.pi) + momentum) == 0


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_forward_flight_steady_state_of_an_articulated_rotor(sense):
    """A centre-hinged rotor (K_beta = 0) in steady flapping has no aerodynamic hub moment, so
    the Pitt-Peters steady state is: lambda_0 from momentum theory (Glauert, with the rotor's own
    inflow equation), lambda_1c / lambda_0 = (15 pi / 32) tan(chi / 2) with more inflow at the
    rear (Pitt & Peters 1981), tan(chi) = mu / (lambda_0 - mu_z), and lambda_1s = 0."""
    params = _params(sense, hub_stiffness=0.0)
    unknowns = [
        ROTOR_INPUT.index[n]
        for n in (
            "coning",
            "longitudinal_flapping",
            "lateral_flapping",
            "uniform_inflow",
            "lateral_inflow",
            "longitudinal_inflow",
        )
    ]
    for mu, mu_z, height in ((0.1, 0.0, None), (0.3, -0.01, None), (0.15, 0.005, 1.0)):
        x = ROTOR_INPUT.vector(
            forward_velocity_ratio=mu,
            normal_velocity_ratio=mu_z,
            collective_pitch=np.radians(10),
            longitudinal_cyclic=-0.06,
            lateral_cyclic=0.02,
            uniform_inflow=0.05,
            rotor_speed=OMEGA,
            air_density=1.225,
            radius_over_height=0.0 if height is None else 1.0 / height,
        )
        residual, jacobian = np.empty(6), np.empty((6, 6))
        for _ in range(30):
            quasi_steady_residual(x, params, residual, jacobian)
            if np.max(np.abs(residual)) < 1e-15:
                break
            x[unknowns] -= np.linalg.solve(jacobian, residual)
        assert np.max(np.abs(residual)) < 1e-15
        assert _moments(x, params) == pytest.approx([0, 0], abs=1e-16)
        momentum, momentum_jacobian = np.empty(4), np.empty((4, 4))
        rotor_quasi_steady_residual(x, params, momentum, momentum_jacobian)
        assert momentum == pytest.approx(np.zeros(4), abs=1e-15)  # flap rows and Glauert
        lambda_0, lambda_1s, lambda_1c = x[INFLOW]
        assert lambda_0 > mu_z  # flow down through the disc: the helicopter branch
        chi = np.arctan2(mu, lambda_0 - mu_z)
        assert lambda_1c / lambda_0 == pytest.approx(15 * np.pi / 32 * np.tan(chi / 2), rel=1e-12)
        assert abs(lambda_1s) < 1e-15


# --- Dynamics: Peters' hover equations and the hover time constant.


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_hover_rates_follow_peters_hover_equations(rng, sense):
    """Peters (2009) Eqs. 4-6, anticlockwise rotor: (8/3pi) l0' + 2 V_T l0 = C_T,
    (16/45pi) l1s' + (V/2) l1s = -C_L, (16/45pi) l1c' + (V/2) l1c = -C_M, V = V_T + lambda_0
    in hover (V_T = lambda_0 - mu_z). A clockwise rotor is the mirror image: its own C_L is
    s_Omega times the hub-axis rolling moment."""
    params = _params(sense)
    for _ in range(4):
        rotor_in = _random_rotor_input(
            rng,
            forward_velocity_ratio=0.0,
            lateral_velocity_ratio=0.0,
            normal_velocity_ratio=rng.uniform(-0.05, 0.005),  # flow down through the disc
        )
        values = ROTOR_INPUT.as_dict(rotor_in)
        l0, l1s, l1c = (
            values[n] for n in ("uniform_inflow", "lateral_inflow", "longitudinal_inflow")
        )
        v_t = l0 - values["normal_velocity_ratio"]
        v = v_t + l0
        c_l, c_m = _moments(rotor_in, params)
        expected = [
            (_thrust(rotor_in, params) - 2 * v_t * l0) / APPARENT_MASS_UNIFORM,
            (-sense * c_l - v / 2 * l1s) / APPARENT_MASS_HARMONIC,
            (-c_m - v / 2 * l1c) / APPARENT_MASS_HARMONIC,
        ]
        rates, _ = _rates(rotor_in, params)
        assert rates == pytest.approx(expected, rel=1e-11, abs=1e-14)


def test_hover_time_constant_matches_padfields():
    """Padfield Sec. 3.2.1: in hover the uniform inflow follows thrust with the time constant
    tau = 0.849 / (4 lambda_0 Omega), 0.849 = 8 / (3 pi) the apparent mass of the disc. Here the
    emitted uniform-inflow rate is linearised about hover by a central difference, C_T fixed."""
    thrust = 0.0055
    lambda_hover = np.sqrt(thrust / 2)

    def rate(lambda_0):
        rotor_in = ROTOR_INPUT.vector(uniform_inflow=lambda_0, rotor_speed=OMEGA)
        out = np.empty(2)
        uniform_inflow_rate(rotor_in, thrust, out)
        return out[0]

    assert rate(lambda_hover) == pytest.approx(0.0, abs=1e-15)
    slope = central_difference(rate, lambda_hover, 1e-5)  # d(lambda_0') / d(lambda_0), per rad
    tau = -1.0 / (OMEGA * slope)
    assert tau == pytest.approx(0.849 / (4 * lambda_hover * OMEGA), rel=1e-3)
    assert tau == pytest.approx(8 / (3 * np.pi) / (4 * lambda_hover * OMEGA), rel=1e-8)
    symbolic = derived_inflow.hover_time_constant.subs(
        {derived.lambda_0: lambda_hover, derived.Omega: OMEGA}
    )
    assert float(symbolic) == pytest.approx(tau, rel=1e-8)
    assert 0.03 < tau < 0.2  # tens of milliseconds, as the book's examples


def test_uniform_inflow_rate_steady_state_is_the_rotors_inflow_equation(rng):
    """The uniform-only rate (for a tail rotor) is the rotor's momentum/Glauert residual with
    ground effect, over the apparent mass, at any flight condition."""
    steady_flapping = {n: 0.0 for n in ("coning_rate", "longitudinal_flapping_rate")}
    steady_flapping["lateral_flapping_rate"] = 0.0  # as in the rotor's quasi-steady residual
    for _ in range(10):
        rotor_in = _random_rotor_input(
            rng, radius_over_height=rng.uniform(0.0, 1.5), **steady_flapping
        )
        thrust = _thrust(rotor_in, BO105.params)
        out = np.empty(2)
        uniform_inflow_rate(rotor_in, thrust, out)
        residual, jacobian = np.empty(4), np.empty((4, 4))
        rotor_quasi_steady_residual(rotor_in, BO105.params, residual, jacobian)
        assert out[0] * APPARENT_MASS_UNIFORM == pytest.approx(-residual[3], rel=1e-12)


# --- Smoothness and robustness.


def test_rates_are_smooth_through_hover_from_every_direction(rng):
    """No atan2, no division by mu: the rates and their Jacobian tend to their hover values
    linearly from every direction, and the directional derivative at hover is linear in the
    direction (a kink such as |mu| or a wind-azimuth jump would break both)."""
    rotor_in = _random_rotor_input(rng, forward_velocity_ratio=0.0, lateral_velocity_ratio=0.0)
    hover_rates, hover_jacobian = _rates(rotor_in, BO105.params)

    def at(velocity):
        x = rotor_in.copy()
        x[[0, 1]] = velocity  # mu_x, mu_y
        return _rates(x, BO105.params)

    gradient = np.array(
        [central_difference(lambda h, u=u: at(h * u)[0], 0.0, 1e-6) for u in np.eye(2)]
    )
    for direction in np.radians([0, 37, 90, 150, 180, 233, 270, 315]):
        unit = np.array([np.cos(direction), np.sin(direction)])
        previous = None
        for t in 10.0 ** -np.arange(1, 10):
            rates, jacobian = at(t * unit)
            assert np.all(np.isfinite(rates)) and np.all(np.isfinite(jacobian))
            change = np.max(np.abs(rates - hover_rates))
            assert change < 1.0 * t
            assert np.max(np.abs(jacobian - hover_jacobian)) < 10.0 * t
            if previous is not None and t < 1e-4:  # the linear term dominates
                assert change == pytest.approx(previous / 10, rel=1e-3)
            previous = change
        slope = central_difference(lambda h, u=unit: at(h * u)[0], 0.0, 1e-6)
        assert slope == pytest.approx(unit @ gradient, rel=1e-7, abs=1e-10)


def test_no_nan_on_a_grid_through_hover_climb_and_descent():
    """Including the vortex-ring and windmill regions (lambda_0 <= mu_z), the point where the flow
    through and along the disc both vanish, and ground effect."""
    params = BO105.params
    base = ROTOR_INPUT.vector(
        collective_pitch=0.2,
        longitudinal_cyclic=0.03,
        lateral_cyclic=-0.02,
        coning=0.04,
        longitudinal_flapping=0.01,
        lateral_flapping=-0.01,
        rotor_speed=OMEGA,
        air_density=1.225,
    )
    speeds = (-0.3, -0.05, 0.0, 0.05, 0.3)
    normal = np.linspace(-0.1, 0.3, 9)
    count = 0
    for mu_x in speeds:
        for mu_y in speeds:
            for mu_z in normal:
                for lambda_0 in (0.001, 0.02, 0.05, 0.1, 0.2, mu_z + 0.0):
                    if lambda_0 <= 0:
                        continue
                    for harmonic in (-0.02, 0.02):
                        for radius_over_height in (0.0, 1.0):
                            x = base.copy()
                            x[[0, 1, 2]] = mu_x, mu_y, mu_z
                            x[INFLOW] = lambda_0, harmonic, -harmonic
                            x[ROTOR_INPUT.index["radius_over_height"]] = radius_over_height
                            rates, jacobian = _rates(x, params)
                            assert np.all(np.isfinite(rates)), x
                            assert np.all(np.isfinite(jacobian)), x
                            count += 1
    assert count > 4000


def test_steady_inflow_is_continuous_through_the_vortex_ring_region():
    previous = None
    controls = (np.radians(14), 0.0, 0.0)
    for mu_z in np.linspace(0.0, 0.2, 41):
        sol = solve_rotor(BO105, 0.0, mu_z, *controls)
        steady = _steady_inflow(_solved_rotor_input(sol, 0.0, mu_z, controls), BO105.params)
        assert np.all(np.isfinite(steady[INFLOW]))
        # rel 1e-10: the rotor's root is less well conditioned where the vortex-ring fit falls
        assert steady[INFLOW[0]] == pytest.approx(sol.uniform_inflow, rel=1e-10)
        if previous is not None:
            assert abs(steady[INFLOW[0]] - previous) < 0.01
        previous = steady[INFLOW[0]]


# --- Frame invariance: hub axes against hub-wind axes.


def _harmonics_hub_from_wind(sense, psi_w):
    """Matrix taking (sin, cos) coefficients in wind azimuth to hub azimuth, from the definition
    of azimuth: zero over the tail (-x of each frame), increasing in the sense of rotation."""
    psi = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    blade = np.array([-np.cos(psi), sense * np.sin(psi)])  # e_r in hub axes
    c, s = np.cos(psi_w), np.sin(psi_w)
    in_wind = np.array([[c, s], [-s, c]]) @ blade  # hub-wind axes: hub turned by psi_w about z
    psi_wind = np.arctan2(sense * in_wind[1], -in_wind[0])
    basis = np.array([np.sin(psi), np.cos(psi)]).T
    columns = []
    for wind_coefficients in ((1.0, 0.0), (0.0, 1.0)):
        f = wind_coefficients[0] * np.sin(psi_wind) + wind_coefficients[1] * np.cos(psi_wind)
        columns.append(np.linalg.lstsq(basis, f, rcond=None)[0])
    return np.array(columns).T


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_hub_axis_rates_are_the_wind_axis_rates_rotated(rng, sense):
    params = _params(sense)
    names = ROTOR_INPUT.index
    pairs = [  # (sin, cos) harmonic coefficients in the rotor's azimuth
        ("lateral_inflow", "longitudinal_inflow"),
        ("longitudinal_cyclic", "lateral_cyclic"),
        ("lateral_flapping", "longitudinal_flapping"),
        ("lateral_flapping_rate", "longitudinal_flapping_rate"),
    ]
    vectors = [  # hub-axis x, y components
        ("forward_velocity_ratio", "lateral_velocity_ratio"),
        ("roll_rate_ratio", "pitch_rate_ratio"),
        ("roll_acceleration_ratio", "pitch_acceleration_ratio"),
    ]
    for _ in range(4):
        wind = _random_rotor_input(rng, lateral_velocity_ratio=0.0)
        psi_w = rng.uniform(-np.pi, np.pi)
        harmonics = _harmonics_hub_from_wind(sense, psi_w)
        c, s = np.cos(psi_w), np.sin(psi_w)
        hub = wind.copy()
        for a, b in pairs:
            hub[[names[a], names[b]]] = harmonics @ wind[[names[a], names[b]]]
        for a, b in vectors:
            hub[[names[a], names[b]]] = np.array([[c, -s], [s, c]]) @ wind[[names[a], names[b]]]
        wind_rates, _ = _rates(wind, params)
        hub_rates, _ = _rates(hub, params)
        expected = np.concatenate([wind_rates[:1], harmonics @ wind_rates[1:]])
        assert hub_rates == pytest.approx(expected, rel=1e-11, abs=1e-14)
