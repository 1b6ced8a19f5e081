"""Flap dynamics in time (Padfield Sec. 3.2.1): four blades integrated one by one in the rotating
frame against the multiblade equations and the differential coning equation; the multiblade
equations settling on the quasi-steady solution; and the truncation order of the closed forms
against the exact blade-element integrand built from the emitted spine (Sec. 3A.4)."""

import numpy as np
import pytest
from scipy import integrate
from scipy.special import roots_legendre

from heliflight import load_aircraft
from heliflight.generated import blade_kinematics as spine
from heliflight.generated.blades import blade_flap_acceleration, differential_coning_equation
from heliflight.generated.rotor import flap_equations, rotor_groups, rotor_loads
from heliflight.layout import PARAMETER, STATE
from heliflight.rotor import ROTOR_INPUT, solve_rotor

BO105 = load_aircraft("bo105")
N_BLADES = 4
AZIMUTHS = 2 * np.pi * np.arange(N_BLADES) / N_BLADES
SIGNS = (-1.0) ** np.arange(N_BLADES)
ODE = {"method": "DOP853", "rtol": 1e-11, "atol": 1e-13}
FLAP = ("coning", "longitudinal_flapping", "lateral_flapping")
FLAP_RATES = tuple(name + "_rate" for name in FLAP)
REVOLUTION = 2 * np.pi


class Inputs:
    """Rotor inputs with a time-varying cyclic: theta_1s and theta_1c as functions of psi."""

    def __init__(self, cyclic=None, **fixed):
        base = {"rotor_speed": BO105.parameter("nominal_rotor_speed"), "air_density": 1.225}
        self.rotor_in = ROTOR_INPUT.vector(base | fixed)
        self.cyclic = cyclic
        self._indices = [ROTOR_INPUT.index[n] for n in ("longitudinal_cyclic", "lateral_cyclic")]

    def at(self, psi):
        if self.cyclic is not None:
            self.rotor_in[self._indices] = self.cyclic(psi)
        return self.rotor_in


def _slow_cyclic(psi):
    return -0.01 + 0.03 * np.sin(0.3 * psi), 0.005 + 0.02 * np.cos(0.2 * psi)


def _blades_rhs(inputs, params):
    """State (beta_k, beta_k'), k = 0..3: each blade by its own rotating-frame equation."""
    out = np.empty(1)

    def rhs(psi, y):
        rotor_in = inputs.at(psi)
        dy = np.empty_like(y)
        dy[:N_BLADES] = y[N_BLADES:]
        for k in range(N_BLADES):
            blade_flap_acceleration(psi + AZIMUTHS[k], y[k], y[N_BLADES + k], rotor_in, params, out)
            dy[N_BLADES + k] = out[0]
        return dy

    return rhs


def _multiblade_rhs(inputs, params):
    """State (beta_0, beta_1c, beta_1s, beta_d) and their ' rates: the emitted equations."""
    damping, stiffness, forcing = np.empty((3, 3)), np.empty((3, 3)), np.empty(3)
    coning = np.empty(3)

    def rhs(psi, y):
        rotor_in = inputs.at(psi)
        flap_equations(rotor_in, params, damping, stiffness, forcing)
        differential_coning_equation(rotor_in, params, coning)
        c_d, k_d, f_d = coning
        x, xp = y[:3], y[4:7]
        acceleration = forcing - damping @ xp - stiffness @ x
        return np.concatenate([y[4:], acceleration, [f_d - c_d * y[7] - k_d * y[3]]])

    return rhs


def to_blades(m, psi):
    """Blade flap angles and ' rates from (beta_0, beta_1c, beta_1s, beta_d, rates)."""
    b0, b1c, b1s, bd, b0p, b1cp, b1sp, bdp = m
    cos, sin = np.cos(psi + AZIMUTHS), np.sin(psi + AZIMUTHS)
    beta = b0 + b1c * cos + b1s * sin + SIGNS * bd
    beta_p = b0p + (b1cp + b1s) * cos + (b1sp - b1c) * sin + SIGNS * bdp
    return np.concatenate([beta, beta_p])


def to_multiblade(y, psi):
    """Multiblade coordinates of the blades: beta_0 = mean, beta_1c = 2 mean(beta_k cos psi_k),
    beta_1s = 2 mean(beta_k sin psi_k), beta_d = mean((-1)^k beta_k), and their ' rates.
    ``y`` is (2 N_b,) or (2 N_b, n) with psi of shape (n,)."""
    psi_k = np.add.outer(AZIMUTHS, np.atleast_1d(psi))
    beta, beta_p = y[:N_BLADES].reshape(psi_k.shape), y[N_BLADES:].reshape(psi_k.shape)
    cos, sin, sign = np.cos(psi_k), np.sin(psi_k), SIGNS[:, None]
    return np.array(
        [
            beta.mean(0),
            2 * (beta * cos).mean(0),
            2 * (beta * sin).mean(0),
            (sign * beta).mean(0),
            beta_p.mean(0),
            2 * (beta_p * cos - beta * sin).mean(0),
            2 * (beta_p * sin + beta * cos).mean(0),
            (sign * beta_p).mean(0),
        ]
    )


def _simulate_both(inputs, initial, revolutions, t_eval):
    params = BO105.params
    span = (0.0, revolutions * REVOLUTION)
    mbc = integrate.solve_ivp(
        _multiblade_rhs(inputs, params), span, initial, t_eval=t_eval, dense_output=True, **ODE
    )
    blades = integrate.solve_ivp(
        _blades_rhs(inputs, params), span, to_blades(initial, 0.0), t_eval=t_eval, **ODE
    )
    assert mbc.success and blades.success
    return mbc, blades


def test_transformations_are_inverse(rng):
    m = rng.normal(size=8)
    for psi in (0.0, 0.7, 4.0):
        np.testing.assert_allclose(to_multiblade(to_blades(m, psi), psi)[:, 0], m, atol=1e-15)


def test_in_hover_four_blades_reproduce_the_multiblade_and_differential_coning_equations(rng):
    """mu = 0: the blade coefficients are constant, so the multiblade transform is exact and the
    two simulations agree to integration tolerance (time-varying cyclic, hub rates)."""
    inputs = Inputs(
        _slow_cyclic,
        normal_velocity_ratio=0.01,
        uniform_inflow=0.06,
        longitudinal_inflow=0.01,
        lateral_inflow=-0.005,
        roll_rate_ratio=0.01,
        pitch_rate_ratio=-0.008,
        roll_acceleration_ratio=0.002,
        pitch_acceleration_ratio=-0.001,
        collective_pitch=0.16,
    )
    initial = np.concatenate([rng.uniform(-0.05, 0.05, 4), rng.uniform(-0.02, 0.02, 4)])
    t_eval = np.linspace(0, 8 * REVOLUTION, 321)
    mbc, blades = _simulate_both(inputs, initial, 8, t_eval)
    from_blades = to_multiblade(blades.y, blades.t)
    scale = np.max(np.abs(mbc.y))
    assert np.max(np.abs(mbc.y[3])) > 0.1 * scale  # the differential coning mode is excited
    np.testing.assert_allclose(from_blades, mbc.y, rtol=0, atol=1e-10 * scale)


def _revolution_means(t_grid, values):
    """Mean of each complete revolution, from samples at n equal steps per revolution."""
    per = int(round(REVOLUTION / (t_grid[1] - t_grid[0])))
    whole = (values.shape[-1] - 1) // per
    return values[..., : whole * per].reshape(values.shape[0], whole, per).mean(-1)


def _forward_flight_difference(mu, initial):
    """Largest difference of the revolution-averaged (beta_0, beta_1c, beta_1s) between the four
    blades (periodic coefficients) and the constant-coefficient multiblade equations."""
    inputs = Inputs(
        _slow_cyclic,
        forward_velocity_ratio=mu,
        normal_velocity_ratio=0.01,
        uniform_inflow=0.04,
        collective_pitch=0.15,
    )
    revolutions, per = 10, 128
    t_eval = np.linspace(0, revolutions * REVOLUTION, revolutions * per + 1)
    mbc, blades = _simulate_both(inputs, initial, revolutions, t_eval)
    from_blades = _revolution_means(t_eval, to_multiblade(blades.y, blades.t)[:3])
    multiblade = _revolution_means(t_eval, mbc.y[:3])
    return np.max(np.abs(from_blades - multiblade)), np.max(np.abs(multiblade))


def test_in_forward_flight_the_averaged_multiblade_equations_err_like_mu_squared(rng):
    """The constant-coefficient multiblade equations drop the periodic (order mu) terms of the
    transformed blade equations; their effect on the once-per-revolution mean is of order mu^2."""
    flap, rates = rng.uniform(-0.03, 0.03, 3), rng.uniform(-0.01, 0.01, 3)
    initial = np.concatenate([flap, [0.0], rates, [0.0]])
    mus = (0.05, 0.1, 0.2)
    results = [_forward_flight_difference(mu, initial) for mu in mus]
    errors = np.array([e for e, _ in results])
    slopes = np.diff(np.log(errors)) / np.diff(np.log(mus))
    assert np.all((slopes > 1.7) & (slopes < 2.3)), slopes
    for error, response in results:
        assert error < 0.1 * response  # small against the flapping itself


@pytest.mark.parametrize("mu", [0.0, 0.15, 0.3])
def test_multiblade_equations_settle_on_the_quasi_steady_flapping(mu, rng):
    sol = solve_rotor(BO105, mu, 0.01, np.radians(10), -0.04, 0.02)
    assert sol.converged
    inputs = Inputs(
        forward_velocity_ratio=mu,
        normal_velocity_ratio=0.01,
        collective_pitch=np.radians(10),
        longitudinal_cyclic=-0.04,
        lateral_cyclic=0.02,
        uniform_inflow=sol.uniform_inflow,
    )
    rhs = _multiblade_rhs(inputs, BO105.params)
    initial = np.concatenate([rng.uniform(-0.1, 0.1, 4), rng.uniform(-0.05, 0.05, 4)])
    run = integrate.solve_ivp(rhs, (0, 30 * REVOLUTION), initial, **ODE)
    final = run.y[:, -1]
    expected = [sol.coning, sol.longitudinal_flapping, sol.lateral_flapping]
    np.testing.assert_allclose(final[:3], expected, rtol=0, atol=1e-9)
    np.testing.assert_allclose(final[3:], 0.0, atol=1e-9)  # rates and differential coning


def test_blade_equation_has_the_printed_periodic_coefficients(rng):
    """The classic rotating-frame flap equation (Padfield Sec. 3.2.1; Johnson, Helicopter Theory,
    Ch. 5, for the uniform blade with a centre hinge and spring): in hub-wind axes, with no
    hub rates, beta'' + gamma/8 (1 + 4/3 mu sin psi) beta' + [lambda_beta^2 + gamma/8 (4/3 mu
    cos psi + mu^2 sin 2 psi)] beta = gamma/8 [theta_0 + 4/5 theta_tw + theta_1s sin psi +
    theta_1c cos psi - 4/3 (lambda_0 - mu_z)] in hover."""
    params = BO105.params
    groups, out = np.empty(4), np.empty(1)
    for mu in (0.0, 0.2, 0.4):
        rotor_in = ROTOR_INPUT.vector(
            forward_velocity_ratio=mu,
            normal_velocity_ratio=0.02,
            uniform_inflow=0.05,
            collective_pitch=0.2,
            longitudinal_cyclic=-0.05,
            lateral_cyclic=0.03,
            rotor_speed=44.4,
            air_density=1.225,
        )
        rotor_groups(rotor_in, params, groups)
        gamma, _, lambda_sq, _ = groups

        def acceleration(psi, beta, beta_p, rotor_in=rotor_in):
            blade_flap_acceleration(psi, beta, beta_p, rotor_in, params, out)
            return out[0]

        for psi in rng.uniform(0, 2 * np.pi, 4):
            forced = acceleration(psi, 0.0, 0.0)
            damping = forced - acceleration(psi, 0.0, 1.0)  # exact: linear in beta, beta'
            stiffness = forced - acceleration(psi, 1.0, 0.0)
            assert damping == pytest.approx(gamma / 8 * (1 + 4 / 3 * mu * np.sin(psi)), rel=1e-12)
            assert stiffness == pytest.approx(
                lambda_sq + gamma / 8 * (4 / 3 * mu * np.cos(psi) + mu**2 * np.sin(2 * psi)),
                rel=1e-12,
            )
            if mu == 0.0:
                theta = 0.2 + 0.8 * BO105.parameter("blade_twist")
                theta += -0.05 * np.sin(psi) + 0.03 * np.cos(psi)
                book = gamma / 8 * (theta - 4 / 3 * (0.05 - 0.02))
                assert forced == pytest.approx(book, rel=1e-12)


def test_differential_coning_is_the_collective_mode_in_the_average():
    """Averaged, beta_d has the damping and stiffness of beta_0 (C_00, K_00) and no forcing."""
    params = BO105.params
    damping, stiffness, forcing, coning = (
        np.empty((3, 3)),
        np.empty((3, 3)),
        np.empty(3),
        np.empty(3),
    )
    rotor_in = ROTOR_INPUT.vector(
        forward_velocity_ratio=0.3, rotor_speed=44.4, air_density=1.1, collective_pitch=0.2
    )
    flap_equations(rotor_in, params, damping, stiffness, forcing)
    differential_coning_equation(rotor_in, params, coning)
    assert coning == pytest.approx([damping[0, 0], stiffness[0, 0], 0.0], rel=1e-14, abs=0)


def test_multiblade_equations_are_the_azimuth_mean_of_the_exact_four_blade_transform():
    """Symbolic: (2/N) sum_k w(psi_k) (blade equation k), averaged over psi, is rotor.py's disc
    mean of the blade equation, for w = 1, cos, sin. derivation/blades.py writes the individual
    blades of the centre-spring rotor (its hinge at the shaft), so rotor.py's equations are
    compared at e = 0 (their offset terms are checked in tests/test_rotor_offset.py)."""
    import sympy as sp

    from derivation import blades, rotor

    centre_spring = {rotor.e_bar: 0, rotor.e_beta: 0}  # e = 0: no offset, no e M_beta / I_beta
    weights = (lambda k, c, s: 1, lambda k, c, s: 2 * c, lambda k, c, s: 2 * s)
    for weight, expected in zip(weights, rotor.flap_equations_mbc, strict=True):
        averaged = blades.azimuth_mean(blades.multiblade_sum(weight)).xreplace(centre_spring)
        assert sp.expand(averaged - expected.xreplace(centre_spring)) == 0


# --- Truncation order: the exact blade-element integrand from the emitted spine. --------------

SMALL = (
    "normal_velocity_ratio",
    "uniform_inflow",
    "longitudinal_inflow",
    "lateral_inflow",
    "roll_rate_ratio",
    "pitch_rate_ratio",
    "yaw_rate_ratio",
    "roll_acceleration_ratio",
    "pitch_acceleration_ratio",
    "collective_pitch",
    "longitudinal_cyclic",
    "lateral_cyclic",
    *FLAP,
    *FLAP_RATES,
)
R_NODES, R_WEIGHTS = roots_legendre(8)  # exact for the polynomial span dependence
R_NODES, R_WEIGHTS = (R_NODES + 1) / 2, R_WEIGHTS / 2
PSI_NODES = np.arange(64) * REVOLUTION / 64  # periodic trapezoid: spectral in psi


def disc_mean(integrand):
    """Integral over r_bar in [0, 1] and mean over psi of integrand(psi, r_bar)."""
    return sum(
        w * np.mean([integrand(psi, r) for psi in PSI_NODES], axis=0)
        for r, w in zip(R_NODES, R_WEIGHTS, strict=True)
    )


def hub_frame_params(params, scale):
    """The spine with the hub as the reference frame (as rotor.py): e = h_R = x_cg = gamma_s = 0;
    twist and profile drag scaled as first- and second-order small quantities."""
    p = params.copy()
    for name in ("hinge_offset", "hub_height", "cg_forward_of_hub", "shaft_tilt"):
        p[PARAMETER.index[name]] = 0.0
    p[PARAMETER.index["blade_twist"]] *= scale
    p[PARAMETER.index["profile_drag"]] *= scale**2
    return p


class ExactBlade:
    """The untruncated blade-element integrand: the spine's velocity and acceleration with exact
    sin/cos of the flap angle, the strip-theory forces of rotor.py (lift
    (U_T^2 theta + U_T U_P), chordwise (theta U_T U_P + U_P^2 - delta/a_0 U_T^2), over
    rho c a_0 (Omega R)^2 / 2) resolved in hub axes through the exact blade_R_hub."""

    def __init__(self, rotor_in, params, accelerations=(0.0, 0.0, 0.0)):
        self.params = params
        self.inputs = s = ROTOR_INPUT.as_dict(rotor_in)
        self.Omega, self.R = s["rotor_speed"], params[PARAMETER.index["rotor_radius"]]
        self.sense = params[PARAMETER.index["rotation_sense"]]
        self.state = STATE.vector(
            forward_velocity=s["forward_velocity_ratio"] * self.Omega * self.R,
            lateral_velocity=s["lateral_velocity_ratio"] * self.Omega * self.R,
            vertical_velocity=s["normal_velocity_ratio"] * self.Omega * self.R,
            roll_rate=s["roll_rate_ratio"] * self.Omega,
            pitch_rate=s["pitch_rate_ratio"] * self.Omega,
            yaw_rate=s["yaw_rate_ratio"] * self.Omega,
        )
        self.state_dot = np.zeros(len(STATE))
        for name in ("roll", "pitch"):
            self.state_dot[STATE.index[name + "_rate"]] = (
                s[name + "_acceleration_ratio"] * self.Omega**2
            )
        self.accelerations = accelerations  # beta_0'', beta_1c'', beta_1s''
        self._out, self._rot = np.empty(3), np.empty((3, 3))

    def flap(self, psi):
        """beta, beta', beta'' of the blade at psi from the multiblade coordinates."""
        s = self.inputs
        b0, b1c, b1s = (s[n] for n in FLAP)
        b0p, b1cp, b1sp = (s[n] for n in FLAP_RATES)
        b0pp, b1cpp, b1spp = self.accelerations
        c, n = np.cos(psi), np.sin(psi)
        beta = b0 + b1c * c + b1s * n
        beta_p = b0p + (b1cp + b1s) * c + (b1sp - b1c) * n
        beta_pp = b0pp + (b1cpp + 2 * b1sp - b1c) * c + (b1spp - 2 * b1cp - b1s) * n
        return beta, beta_p, beta_pp

    def element(self, psi, r_bar, delta):
        """(lift, chordwise, force in hub axes, normal acceleration per radius / Omega^2)."""
        s, p, Om, R = self.inputs, self.params, self.Omega, self.R
        beta, beta_p, beta_pp = self.flap(psi)
        out = self._out
        spine.blade_element_velocity(self.state, psi, Om, beta, Om * beta_p, r_bar * R, p, out)
        v = out / (Om * R)
        spine.blade_R_hub(psi, beta, self.sense, self._rot)
        y_b, z_b = self._rot[1].copy(), self._rot[2].copy()
        inflow = s["uniform_inflow"] + r_bar * (
            s["longitudinal_inflow"] * np.cos(psi) + s["lateral_inflow"] * np.sin(psi)
        )
        u_t, u_p = v[1], inflow * z_b[2] - v[2]
        theta = (
            s["collective_pitch"]
            + p[PARAMETER.index["blade_twist"]] * r_bar
            + s["longitudinal_cyclic"] * np.sin(psi)
            + s["lateral_cyclic"] * np.cos(psi)
        )
        a0 = p[PARAMETER.index["lift_curve_slope"]]
        lift = u_t**2 * theta + u_t * u_p
        chordwise = theta * u_t * u_p + u_p**2 - delta / a0 * u_t**2
        a_z = []
        for r in (0.0, r_bar * R):
            spine.blade_element_acceleration(
                self.state, self.state_dot, psi, Om, 0.0, beta, Om * beta_p, Om**2 * beta_pp,
                r, p, out,
            )  # fmt: skip
            a_z.append(out[2])
        per_radius = (a_z[1] - a_z[0]) / (r_bar * R) / Om**2
        return lift, chordwise, lift * z_b + chordwise * y_b, per_radius


def _scaled_rotor_input(base, scale):
    values = dict(base)
    for name in SMALL:
        values[name] = base[name] * scale
    return ROTOR_INPUT.vector(values)


def _exact_minus_closed_forms(params, base, accelerations, scale):
    params = hub_frame_params(params, scale)
    rotor_in = _scaled_rotor_input(base, scale)
    loads, groups = np.empty(6), np.empty(4)
    rotor_loads(rotor_in, params, loads)
    rotor_groups(rotor_in, params, groups)
    gamma, solidity, lambda_sq, _ = groups
    a0 = params[PARAMETER.index["lift_curve_slope"]]
    delta = params[PARAMETER.index["profile_drag"]]
    delta += params[PARAMETER.index["profile_drag_thrust_factor"]] * loads[0] ** 2
    acc = np.array(accelerations) * scale
    blade = ExactBlade(rotor_in, params, acc)

    def load_integrand(psi, r):
        _, chordwise, force, _ = blade.element(psi, r, delta)
        return np.array([-force[2], -force[0], force[1], -r * chordwise])

    exact_loads = a0 * solidity / 2 * disc_mean(load_integrand)

    def flap_integrand(psi, r):
        lift, _, _, per_radius = blade.element(psi, r, delta)
        beta = blade.flap(psi)[0]
        equation = per_radius + (lambda_sq - 1) * beta - gamma / 2 * r * lift
        return equation * np.array([1, 2 * np.cos(psi), 2 * np.sin(psi)])

    exact_flap = disc_mean(flap_integrand)
    damping, stiffness, forcing = np.empty((3, 3)), np.empty((3, 3)), np.empty(3)
    flap_equations(rotor_in, params, damping, stiffness, forcing)
    x = np.array([ROTOR_INPUT.as_dict(rotor_in)[n] for n in FLAP])
    xp = np.array([ROTOR_INPUT.as_dict(rotor_in)[n] for n in FLAP_RATES])
    closed_flap = acc + damping @ xp + stiffness @ x - forcing
    return np.abs(exact_loads - loads[:4]), np.abs(exact_flap - closed_flap)


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_closed_forms_agree_with_the_exact_integrand_to_the_order_they_keep(rng, sense):
    """All small quantities scaled by eps (delta by eps^2): halving eps divides the error of a
    closed form kept to order n by 2^(n + 1). In-plane forces and torque are kept to second order
    (error ~ eps^3); thrust and the flap equations to first order (error ~ eps^2)."""
    base = {name: rng.uniform(-1, 1) for name in SMALL}
    base |= {
        "forward_velocity_ratio": 0.3,
        "lateral_velocity_ratio": -0.1,
        "collective_pitch": 2.0,
        "uniform_inflow": 0.8,
        "rotor_speed": 44.4,
        "air_density": 1.225,
    }
    accelerations = rng.uniform(-1, 1, 3)
    params = BO105.params.copy()
    params[PARAMETER.index["rotation_sense"]] = sense
    errors = [_exact_minus_closed_forms(params, base, accelerations, eps) for eps in (0.02, 0.01)]
    load_ratio = errors[0][0] / errors[1][0]
    flap_ratio = errors[0][1] / errors[1][1]
    orders = np.log2(np.concatenate([load_ratio, flap_ratio])) - 1
    np.testing.assert_allclose(orders, [1, 2, 2, 2, 1, 1, 1], atol=0.15)
