"""Lead-lag in multiblade coordinates (Padfield Sec. 3.2.1, flap plus lag): the emitted equations
against quadrature of the blade integrand and against the exact in-plane integrand of the
emitted spine (Sec. 3A.4); the hover lag modes against their closed forms; the torque balance."""

import numpy as np
import pytest
import sympy as sp

from heliflight import load_aircraft
from heliflight.generated import blade_kinematics as spine
from heliflight.generated.lag import lag_equations, lag_groups, lag_hub_torque
from heliflight.generated.rotor import rotor_groups, rotor_loads
from heliflight.layout import PARAMETER, STATE
from heliflight.rotor import ROTOR_INPUT, solve_rotor
from tests.conftest import disc_mean as exact_disc_mean
from tests.conftest import polynomial_degrees
from tests.test_flap_dynamics import FLAP, FLAP_RATES, SMALL, disc_mean, hub_frame_params

BO105 = load_aircraft("bo105")
LAG = ("collective_lag", "longitudinal_lag", "lateral_lag")
LAG_RATES = tuple(name + "_rate" for name in LAG)
LAG_SMALL = (*SMALL, *LAG, *LAG_RATES, "rotor_acceleration_ratio", "yaw_acceleration_ratio")


def _matrices(rotor_in, params):
    damping, stiffness, forcing = np.empty((3, 3)), np.empty((3, 3)), np.empty(3)
    lag_equations(rotor_in, params, damping, stiffness, forcing)
    return damping, stiffness, forcing


def _residual(rotor_in, params, accelerations):
    """zeta'' + C zeta' + K zeta - f of the emitted multiblade lag equations."""
    damping, stiffness, forcing = _matrices(rotor_in, params)
    s = ROTOR_INPUT.as_dict(rotor_in)
    zeta, zeta_p = (np.array([s[n] for n in names]) for names in (LAG, LAG_RATES))
    return accelerations + damping @ zeta_p + stiffness @ zeta - forcing


def _random_rotor_input(rng):
    values = {name: rng.uniform(-0.05, 0.05) for name in LAG_SMALL}
    values |= {
        "forward_velocity_ratio": rng.uniform(-0.3, 0.4),
        "lateral_velocity_ratio": rng.uniform(-0.3, 0.3),
        "collective_pitch": rng.uniform(0.05, 0.3),
        "uniform_inflow": rng.uniform(0, 0.08),
        "rotor_speed": 44.4,
        "air_density": 1.225,
    }
    return ROTOR_INPUT.vector(values)


def test_lag_equations_equal_quadrature_of_the_blade_equation(rng):
    from derivation import lag, rotor
    from derivation.layouts import PARAMETER as P
    from derivation.layouts import ROTOR_INPUT as RI

    params = BO105.params
    for _ in range(2):
        rotor_in = _random_rotor_input(rng)
        accelerations = rng.uniform(-0.05, 0.05, 3)
        loads = np.empty(6)
        rotor_loads(rotor_in, params, loads)
        values = {v.sym: x for v, x in zip(RI, rotor_in, strict=True)}
        values |= {v.sym: x for v, x in zip(P, params, strict=True)}
        values |= dict(zip(lag.LAG_ACCELERATIONS, accelerations, strict=True))
        values |= {g: float(e.subs(values)) for g, e in (rotor.GROUPS | lag.GROUPS).items()}
        values[rotor.delta] = values[rotor.delta_0] + values[rotor.delta_2] * loads[0] ** 2
        values |= {x: 0.0 for x in (rotor.beta_0_pp, rotor.beta_1c_pp, rotor.beta_1s_pp)}
        numbers = {k: sp.Float(float(v), 30) for k, v in values.items()}
        blade = lag.lag_equation_blade.subs(rotor.eps, 1).xreplace(numbers)
        for k, weight in enumerate((1, 2 * rotor.cos_psi, 2 * rotor.sin_psi)):
            gens = (rotor.r_bar, rotor.cos_psi, rotor.sin_psi)
            f = sp.lambdify(gens, blade * weight, "math")
            mean = exact_disc_mean(f, *polynomial_degrees(blade * weight, *gens))
            expected = _residual(rotor_in, params, accelerations)[k]
            assert expected == pytest.approx(mean, abs=1e-12)


def test_lag_drops_out_of_the_in_plane_aerodynamic_force_to_second_order():
    """Symbolic, with the lagged blade's kinematics: the chordwise force to second order does
    not depend on the lag angle or rate, so lag.py may use rotor.chordwise."""
    from derivation import lag

    lagged = lag.lagged_chordwise()
    assert lagged.has(lag.beta, lag.beta_p)
    assert sp.expand(lagged - lagged.subs({lag.zeta: 0, lag.zeta_p: 0})) == 0


class ExactLaggedBlade:
    """The untruncated in-plane integrand of one lagged blade: the spine at the lagged azimuth
    psi - zeta, azimuth rate Omega (1 - zeta') and acceleration Omega^2 (Omega_p - zeta'' -
    Omega_p zeta'), exact cos(beta); pitch and inflow at the lagged azimuth; chordwise force
    (theta U_T U_P + U_P^2 - delta/a_0 U_T^2) over rho c a_0 (Omega R)^2 / 2."""

    def __init__(self, rotor_in, params, flap_accelerations, lag_accelerations):
        self.params, self.s = params, ROTOR_INPUT.as_dict(rotor_in)
        s = self.s
        self.Omega, self.R = s["rotor_speed"], params[PARAMETER.index["rotor_radius"]]
        self.sense = params[PARAMETER.index["rotation_sense"]]
        Om, R = self.Omega, self.R
        self.state = STATE.vector(
            forward_velocity=s["forward_velocity_ratio"] * Om * R,
            lateral_velocity=s["lateral_velocity_ratio"] * Om * R,
            vertical_velocity=s["normal_velocity_ratio"] * Om * R,
            roll_rate=s["roll_rate_ratio"] * Om,
            pitch_rate=s["pitch_rate_ratio"] * Om,
            yaw_rate=s["yaw_rate_ratio"] * Om,
        )
        self.state_dot = np.zeros(len(STATE))
        for name, key in (
            ("roll_rate", "roll_acceleration_ratio"),
            ("pitch_rate", "pitch_acceleration_ratio"),
            ("yaw_rate", "yaw_acceleration_ratio"),
        ):
            self.state_dot[STATE.index[name]] = s[key] * Om**2
        self.flap_acc, self.lag_acc = flap_accelerations, lag_accelerations
        self._out, self._rot = np.empty(3), np.empty((3, 3))

    def _harmonic(self, names, rate_names, accelerations, psi):
        x0, x1c, x1s = (self.s[n] for n in names)
        x0p, x1cp, x1sp = (self.s[n] for n in rate_names)
        x0pp, x1cpp, x1spp = accelerations
        c, n = np.cos(psi), np.sin(psi)
        return (
            x0 + x1c * c + x1s * n,
            x0p + (x1cp + x1s) * c + (x1sp - x1c) * n,
            x0pp + (x1cpp + 2 * x1sp - x1c) * c + (x1spp - 2 * x1cp - x1s) * n,
        )

    def equation(self, psi, r_bar, delta, groups):
        """Lag equation of the blade at reference azimuth psi, station r_bar (over I_beta
        Omega^2)."""
        s, p, Om, R, out = self.s, self.params, self.Omega, self.R, self._out
        gamma, nu_sq, c_zeta = groups
        beta, beta_p, beta_pp = self._harmonic(FLAP, FLAP_RATES, self.flap_acc, psi)
        zeta, zeta_p, zeta_pp = self._harmonic(LAG, LAG_RATES, self.lag_acc, psi)
        omega_p = s["rotor_acceleration_ratio"]
        azimuth, rate = psi - zeta, Om * (1 - zeta_p)
        azimuth_acceleration = Om**2 * (omega_p - zeta_pp - omega_p * zeta_p)
        beta_dot, beta_ddot = Om * beta_p, Om**2 * (beta_pp + omega_p * beta_p)
        a_y = []
        for r in (0.0, r_bar * R):
            spine.blade_element_acceleration(
                self.state, self.state_dot, azimuth, rate, azimuth_acceleration,
                beta, beta_dot, beta_ddot, r, p, out,
            )  # fmt: skip
            a_y.append(out[1])
        per_radius = (a_y[1] - a_y[0]) / (r_bar * R) / Om**2
        spine.blade_element_velocity(self.state, azimuth, rate, beta, beta_dot, r_bar * R, p, out)
        v = out / (Om * R)
        spine.blade_R_hub(azimuth, beta, self.sense, self._rot)
        inflow = s["uniform_inflow"] + r_bar * (
            s["longitudinal_inflow"] * np.cos(azimuth) + s["lateral_inflow"] * np.sin(azimuth)
        )
        u_t, u_p = v[1], inflow * self._rot[2, 2] - v[2]
        theta = (
            s["collective_pitch"]
            + p[PARAMETER.index["blade_twist"]] * r_bar
            + s["longitudinal_cyclic"] * np.sin(azimuth)
            + s["lateral_cyclic"] * np.cos(azimuth)
        )
        a0 = p[PARAMETER.index["lift_curve_slope"]]
        chordwise = theta * u_t * u_p + u_p**2 - delta / a0 * u_t**2
        cos_beta = np.cos(beta)
        return (
            -cos_beta * per_radius
            + nu_sq * zeta
            + c_zeta * zeta_p
            + gamma / 2 * r_bar * cos_beta * chordwise
        )


def _exact_minus_closed_form(params, base, flap_acc, lag_acc, scale):
    params = hub_frame_params(params, scale)
    values = dict(base) | {name: base[name] * scale for name in LAG_SMALL}
    rotor_in = ROTOR_INPUT.vector(values)
    loads, groups, lag = np.empty(6), np.empty(4), np.empty(2)
    rotor_loads(rotor_in, params, loads)
    rotor_groups(rotor_in, params, groups)
    lag_groups(rotor_in, params, lag)
    delta = params[PARAMETER.index["profile_drag"]]
    delta += params[PARAMETER.index["profile_drag_thrust_factor"]] * loads[0] ** 2
    blade = ExactLaggedBlade(rotor_in, params, flap_acc * scale, lag_acc * scale)
    weights = (lambda psi: 1.0, lambda psi: 2 * np.cos(psi), lambda psi: 2 * np.sin(psi))

    def integrand(psi, r):
        e = blade.equation(psi, r, delta, (groups[0], *lag))
        return np.array([e * w(psi) for w in weights])

    return np.abs(disc_mean(integrand) - _residual(rotor_in, params, lag_acc * scale))


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_lag_equations_agree_with_the_exact_integrand_to_second_order(rng, sense):
    """All small quantities (flap, lag, pitch, inflow, hub rates, rotor and yaw accelerations)
    scaled by eps, delta by eps^2: the error of the second-order lag equations is ~ eps^3."""
    base = {name: rng.uniform(-1, 1) for name in LAG_SMALL}
    base |= {
        "forward_velocity_ratio": 0.3,
        "lateral_velocity_ratio": -0.1,
        "collective_pitch": 2.0,
        "uniform_inflow": 0.8,
        "rotor_speed": 44.4,
        "air_density": 1.225,
    }
    flap_acc, lag_acc = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
    params = BO105.params.copy()
    params[PARAMETER.index["rotation_sense"]] = sense
    errors = [
        _exact_minus_closed_form(params, base, flap_acc, lag_acc, eps) for eps in (0.02, 0.01)
    ]
    np.testing.assert_allclose(np.log2(errors[0] / errors[1]), 3.0, atol=0.15)


@pytest.mark.parametrize(("name", "nu_stated"), [("bo105", 0.65), ("lynx", 0.65), ("puma", 0.25)])
def test_hover_lag_modes_have_the_closed_form_frequencies_and_damping(name, nu_stated):
    """Rotating frame: zeta'' + c zeta' + nu^2 zeta = 0, nu^2 = K_zeta / (I_beta Omega^2),
    c = C_zeta / (I_beta Omega): s = -c/2 +- i sqrt(nu^2 - c^2/4). The multiblade (non-rotating)
    modes: collective s, cyclic s +- i, i.e. frequencies 1 +- nu (lightly damped)."""
    aircraft = load_aircraft(name)
    Omega = aircraft.parameter("nominal_rotor_speed")
    inertia = aircraft.parameter("blade_flap_inertia")
    nu_sq = aircraft.parameter("lag_stiffness") / (inertia * Omega**2)
    c = aircraft.parameter("lag_damping") / (inertia * Omega)
    assert np.sqrt(nu_sq) == pytest.approx(nu_stated, rel=2e-3)  # the files' stated basis
    rotating = -c / 2 + 1j * np.sqrt(nu_sq - c**2 / 4)
    rotor_in = ROTOR_INPUT.vector(rotor_speed=Omega, air_density=1.225, collective_pitch=0.15)
    damping, stiffness, _ = _matrices(rotor_in, aircraft.params)
    system = np.block([[np.zeros((3, 3)), np.eye(3)], [-stiffness, -damping]])
    eigenvalues = np.linalg.eigvals(system)
    expected = [rotating, rotating + 1j, rotating - 1j]
    expected += [np.conj(e) for e in expected]
    by_frequency = sorted(eigenvalues, key=lambda e: e.imag)
    np.testing.assert_allclose(by_frequency, sorted(expected, key=lambda e: e.imag), atol=1e-12)
    nonrotating = np.abs(eigenvalues.imag)
    for frequency in (rotating.imag, 1 - rotating.imag, 1 + rotating.imag):
        assert np.sum(np.isclose(nonrotating, frequency, rtol=1e-12)) == 2


@pytest.mark.parametrize("mu", [0.0, 0.2])
def test_steady_lag_restraint_torque_balances_aerodynamic_and_inertial_torque(mu):
    """In steady lag, the torque the N_b lag restraints transmit equals the aerodynamic torque
    (C_Q) plus N_b I_beta times the blades' angular acceleration about the shaft,
    Omega_dot - s_Omega r_dot (rotor speed relative to the hub plus the hub's yaw, which turns
    about the shaft's z axis, down, against an anticlockwise rotor)."""
    params = BO105.params
    sol = solve_rotor(BO105, mu, 0.0, np.radians(10), -0.03, 0.01)
    Omega = BO105.parameter("nominal_rotor_speed")
    omega_p, yaw_p = 0.004, -0.002
    rotor_in = ROTOR_INPUT.vector(
        forward_velocity_ratio=mu,
        collective_pitch=np.radians(10),
        longitudinal_cyclic=-0.03,
        lateral_cyclic=0.01,
        uniform_inflow=sol.uniform_inflow,
        coning=sol.coning,
        longitudinal_flapping=sol.longitudinal_flapping,
        lateral_flapping=sol.lateral_flapping,
        rotor_speed=Omega,
        air_density=1.225,
        rotor_acceleration_ratio=omega_p,
        yaw_acceleration_ratio=yaw_p,
    )
    _, stiffness, forcing = _matrices(rotor_in, params)
    steady = np.linalg.solve(stiffness, forcing)
    for name, value in zip(LAG, steady, strict=True):
        rotor_in[ROTOR_INPUT.index[name]] = value
    torque = np.empty(1)
    lag_hub_torque(rotor_in, params, torque)
    radius, inertia = BO105.parameter("rotor_radius"), BO105.parameter("blade_flap_inertia")
    aerodynamic = sol.torque_coefficient * 1.225 * (Omega * radius) ** 2 * np.pi * radius**3
    sense = BO105.parameter("rotation_sense")
    inertial = 4 * inertia * Omega**2 * (omega_p - sense * yaw_p)
    assert torque[0] == pytest.approx(aerodynamic + inertial, rel=1e-10)
    assert steady[0] > 0  # drag lags the blades


def test_lag_frequency_does_not_depend_on_flight_condition_in_the_averaged_equations(rng):
    """Centre-spring lag: no centrifugal stiffening and, at the order kept, no aerodynamic lag
    stiffness or damping; the flap state only forces the lag (Coriolis and aerodynamics)."""
    params = BO105.params
    hover = ROTOR_INPUT.vector(rotor_speed=44.4, air_density=1.225)
    reference = _matrices(hover, params)[:2]
    for _ in range(3):
        rotor_in = _random_rotor_input(rng)
        rotor_in[ROTOR_INPUT.index["rotor_acceleration_ratio"]] = 0.0
        for got, expected in zip(_matrices(rotor_in, params)[:2], reference, strict=True):
            np.testing.assert_allclose(got, expected, rtol=1e-14)
