"""The Level 1 rotor with a flap-hinge offset e > 0 (Padfield Sec. 3.2.1): the e = 0 limit against
the centre-spring closed forms, the offset's flap frequency and hub moment against the published
offset-hinge forms, the new span integrals against quadrature, and the centrifugal stiffening
against a finite difference of the physical moment."""

import functools

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad

from derivation import rotor as derived
from heliflight import load_aircraft
from heliflight.generated.rotor import flap_equations, rotor_groups, rotor_loads
from heliflight.layout import PARAMETER
from heliflight.rotor import ROTOR_INPUT, solve_rotor
from tests.conftest import disc_mean, polynomial_degrees
from tests.test_rotor import _numeric_substitution, _random_rotor_input

UH60A = load_aircraft("uh60a")
_E_ZERO = {derived.e_bar: 0, derived.e_beta: 0, derived.e: 0}
_GEN = (derived.r_bar, derived.cos_psi, derived.sin_psi)


@functools.cache
def _integrands():
    """The loads' integrands (C_T, C_H, C_Y, C_Q) and the two hub moments' aerodynamic and
    inertial densities at unit bookkeeping, derived once for every case."""
    d, unit = derived, {derived.eps: 1}
    loads = (
        d.truncate(-d.force_hub[2], 1).subs(unit),
        -d.force_hub[0].subs(unit),
        d.force_hub[1].subs(unit),
        -d.x_bar * d.chordwise.subs(unit),
    )
    aero = tuple(d._aero_density[k].subs(unit) for k in range(2))
    inertial = tuple(d._inertial[k].subs(unit) for k in range(2))
    return loads, aero, inertial


def _numbers(values):
    return {k: sp.Float(v) for k, v in values.items()}


def _blade_quadrature(integrand, values, span):
    """Mean over azimuth of the integral over the blade, 0 <= r_bar <= span, by a Gauss-Legendre
    and periodic trapezoid rule exact for this polynomial integrand (r_bar = span t)."""
    numeric = integrand.xreplace(_numbers(values))
    f = sp.lambdify(_GEN, numeric, "math")
    degrees = polynomial_degrees(numeric, *_GEN)
    return span * disc_mean(lambda t, c, s: f(span * t, c, s), *degrees)


def _uh60a_input(rng, **fixed):
    return _rotor_input(UH60A, rng, **fixed)


def _rotor_input(aircraft, rng, **fixed):
    fixed.setdefault("rotor_speed", aircraft.parameter("nominal_rotor_speed"))
    return _random_rotor_input(rng, **fixed)


# The span checks below run on a hingeless rotor with e = 0 (the Bo105's centre spring: the
# blade from the hinge is the whole radius) and on an articulated one with e > 0 (the UH-60A's).
ROTORS = pytest.mark.parametrize("name", ["bo105", "uh60a"])


def test_the_e_zero_limit_is_the_centre_spring_closed_forms():
    """Padfield Sec. 3.2.1 for e = 0 (hub-wind axes, anticlockwise, steady flapping, uniform
    inflow):
    C_T = a0 s/2 [theta_0 (1/3 + mu^2/2) + mu/2 (theta_1s + p/2) + (mu_z - lambda_0)/2
    + theta_tw (1 + mu^2)/4], the spring hub moment M_h = -N_b K_beta beta_1c / 2 and the in-vacuo
    coning stiffness lambda_beta^2 = 1 + K_beta / (I_beta Omega^2)."""
    d = derived
    mu = sp.Symbol("mu", real=True)
    hub_wind = {d.mu_y: 0, d.mu_x: mu, d.lambda_1c: 0, d.lambda_1s: 0, d.q_bar_h: 0, d.s_Omega: 1}
    hub_wind |= {x: 0 for x in d.FLAP_RATES}
    book = (
        d.a_0
        * d.s
        / 2
        * (
            d.theta_0 * (sp.Rational(1, 3) + mu**2 / 2)
            + mu / 2 * (d.theta_1s + d.p_bar_h / 2)
            + (d.mu_z - d.lambda_0) / 2
            + d.theta_tw * (1 + mu**2) / 4
        )
    )
    assert sp.expand(d.C_T.xreplace(_E_ZERO).subs(hub_wind) - book) == 0
    still = {x: 0 for x in (*d.FLAP_RATES, d.beta_0, d.beta_1s, d.p_bar_h, d.q_bar_h, d.r_bar_h)}
    moment = d.hub_moment[1].xreplace(_E_ZERO).subs(still)
    assert sp.expand(moment + d.N_b * d.K_beta * d.beta_1c / 2) == 0
    groups = {g: v.xreplace({d.e: 0}) for g, v in d.GROUPS.items()}
    assert sp.simplify(groups[d.lambda_beta_sq] - 1 - d.K_beta / (d.I_beta * d.Omega**2)) == 0


def test_flap_frequency_has_the_published_offset_form():
    """Padfield Sec. 3.2.1: lambda_beta^2 = 1 + K_beta / (I_beta Omega^2) + e M_beta / I_beta, and
    in vacuo in hover the derived coning and cyclic stiffnesses are lambda_beta^2 and
    lambda_beta^2 - 1 (the rotating-frame natural frequency lambda_beta)."""
    d = derived
    e, m_beta, i_beta, k_beta, omega = d.e, d.M_beta, d.I_beta, d.K_beta, d.Omega
    published = 1 + k_beta / (i_beta * omega**2) + e * m_beta / i_beta
    assert sp.simplify(d.GROUPS[d.lambda_beta_sq] - published) == 0
    vacuum = {d.gamma: 0, d.mu_x: 0, d.mu_y: 0}
    stiffness = d.flap_stiffness.subs(vacuum).xreplace(d.GROUPS)
    for k, offset in enumerate((0, 1, 1)):
        assert sp.simplify(stiffness[k, k] - (published - offset)) == 0
    # A uniform blade from the hinge: M_beta = (3/2) I_beta / (R - e), lambda_beta^2 - 1 =
    # 3 e / (2 (R - e)) (Padfield's 1 + 3 e_bar / (2 (1 - e_bar)) without the spring).
    groups = np.empty(4)
    rotor_groups(_uh60a_input(np.random.default_rng(0)), UH60A.params, groups)
    e_bar = UH60A.parameter("hinge_offset") / UH60A.parameter("rotor_radius")
    assert groups[2] == pytest.approx(1 + 1.5 * e_bar / (1 - e_bar), rel=1e-4)


def test_centrifugal_stiffening_equals_a_finite_difference_of_the_physical_moment():
    """The moment about the hinge of the centrifugal forces on a uniform blade flapped by beta,
    integral of m Omega^2 (e + r cos beta) r sin beta dr over 0 <= r <= R - e (by quadrature),
    differentiated at beta = 0 by central differences, equals (lambda_beta^2 - 1 - K_beta /
    (I_beta Omega^2) + 1) I_beta Omega^2 from the emitted groups."""
    aircraft = UH60A
    omega = aircraft.parameter("nominal_rotor_speed")
    radius, e = aircraft.parameter("rotor_radius"), aircraft.parameter("hinge_offset")
    i_beta = aircraft.parameter("blade_flap_inertia")
    length = radius - e
    mass_per_length = 3 * i_beta / length**3  # a uniform blade with this I_beta

    def moment(beta):
        def density(r):
            return mass_per_length * omega**2 * (e + r * np.cos(beta)) * r * np.sin(beta)

        return quad(density, 0, length, epsabs=0, epsrel=1e-13)[0]

    h = 1e-4
    stiffness = (moment(h) - moment(-h)) / (2 * h)
    groups = np.empty(4)
    rotor_in = _uh60a_input(np.random.default_rng(1))
    rotor_groups(rotor_in, aircraft.params, groups)
    spring = aircraft.parameter("hub_stiffness") / (i_beta * omega**2)
    assert stiffness == pytest.approx((groups[2] - spring) * i_beta * omega**2, rel=1e-6)


def test_hub_moment_has_the_published_offset_form():
    """Padfield Sec. 3.2.1: without air and in steady flapping (no flap accelerations, rates or
    hub motion) the hub moments are (L_h, M_h) = -N_b/2 (K_beta + e M_beta Omega^2)
    (s_Omega beta_1s, beta_1c): the springs and the centrifugal part of the hinge shear."""
    d = derived
    stiffness = d.N_b / 2 * (d.K_beta + d.e * d.M_beta * d.Omega**2)
    still = {x: 0 for x in (*d.FLAP_RATES, d.p_bar_h, d.q_bar_h, d.r_bar_h, d.beta_0)}
    still |= {d.beta_0_pp: 0, d.beta_1c_pp: 0, d.beta_1s_pp: 0, d.rho: 0}
    for k, (flap, sign) in enumerate(((d.beta_1s, d.s_Omega), (d.beta_1c, 1))):
        total = (d._spring_moment[k] + d.hub_moment_shear[k]).xreplace(d.GROUPS).subs(still)
        other = d.beta_1c if k == 0 else d.beta_1s
        assert sp.simplify(d.reduce_sign(total + sign * stiffness * flap).subs(other, 0)) == 0
        assert sp.simplify(total.subs(flap, 0)) == 0


@ROTORS
@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_loads_equal_quadrature_over_the_blade(rng, name, sense):
    """Forces and torque over the blade from its hinge (0 <= r_bar <= 1 - e_bar) and the hub
    moments (springs, and the hinge shear's moment e e_r x (aerodynamic force - M_beta a_1), with
    the flap accelerations of the emitted flap equations) against quadrature. Thrust is kept to
    first order in the small quantities: it is compared with the first-order lift."""
    aircraft = load_aircraft(name)
    params = aircraft.params.copy()
    params[PARAMETER.index["rotation_sense"]] = sense
    span = 1 - aircraft.parameter("hinge_offset") / aircraft.parameter("rotor_radius")
    d = derived
    for _ in range(2):
        fixed = {"roll_acceleration_ratio": 0.0, "pitch_acceleration_ratio": 0.0}
        rotor_in = _rotor_input(aircraft, rng, **fixed)
        loads = np.empty(6)
        rotor_loads(rotor_in, params, loads)
        values = _numeric_substitution(rotor_in, params)
        values[d.delta] = values[d.delta_0] + values[d.delta_2] * loads[0] ** 2
        per_disc = float((d.a_0 * d.s / 2).subs(values))
        integrands, aero_densities, inertial_densities = _integrands()
        numbers = _numbers(values)
        for k, integrand in enumerate(integrands):
            expected = per_disc * _blade_quadrature(integrand.xreplace(numbers), values, span)
            assert loads[k] == pytest.approx(expected, rel=1e-9, abs=1e-15)
        damping, stiffness, forcing = np.empty((3, 3)), np.empty((3, 3)), np.empty(3)
        flap_equations(rotor_in, params, damping, stiffness, forcing)
        x = np.array([values[s] for s in d.FLAP_STATES])
        xp = np.array([values[s] for s in d.FLAP_RATES])
        pp = dict(
            zip(
                (d.beta_0_pp, d.beta_1c_pp, d.beta_1s_pp),
                forcing - damping @ xp - stiffness @ x,
                strict=True,
            )
        )
        n_b = values[d.N_b]
        accelerations = _numbers(pp)
        for k in range(2):
            aero = _blade_quadrature(aero_densities[k].xreplace(numbers), values, span)
            inertial = inertial_densities[k].xreplace(accelerations).xreplace(numbers)
            spring = d._spring_moment[k].xreplace(numbers)
            expected = spring + n_b * (aero + _blade_quadrature(inertial, values, 1.0))
            assert loads[4 + k] == pytest.approx(float(expected), rel=1e-9)


@ROTORS
def test_flap_equations_equal_quadrature_of_the_blade_equation(rng, name):
    """The multiblade flap equations: the inertia and spring terms averaged over azimuth, the
    aerodynamic moment about the hinge integrated over the blade from the hinge."""
    d = derived
    aircraft = load_aircraft(name)
    span = 1 - aircraft.parameter("hinge_offset") / aircraft.parameter("rotor_radius")
    params = aircraft.params
    for _ in range(2):
        rotor_in = _rotor_input(aircraft, rng)
        damping, stiffness, forcing = np.empty((3, 3)), np.empty((3, 3)), np.empty(3)
        flap_equations(rotor_in, params, damping, stiffness, forcing)
        values = _numeric_substitution(rotor_in, params)
        x = np.array([values[s] for s in d.FLAP_STATES])
        xp = np.array([values[s] for s in d.FLAP_RATES])
        pp = {d.beta_0_pp: 0, d.beta_1c_pp: 0, d.beta_1s_pp: 0, d.eps: 1}
        numbers = _numbers(values)
        inertia = d.flap_inertia_spring_blade.xreplace(pp).xreplace(numbers)
        aero = d.flap_moment_density.xreplace(pp).xreplace(numbers)
        for k, weight in enumerate((1, 2 * d.cos_psi, 2 * d.sin_psi)):
            quadrature = _blade_quadrature(inertia * weight, values, 1.0) - _blade_quadrature(
                aero * weight, values, span
            )
            assert damping[k] @ xp + stiffness[k] @ x - forcing[k] == pytest.approx(
                quadrature, abs=1e-12
            )


def test_hover_cyclic_flapping_follows_the_offset_hinge_closed_form():
    """Hover, uniform inflow, no hub motion, pitch theta_1s sin psi: the blade at r from the hinge
    sees U_T = e_bar + r, U_P = -lambda - r beta', so with L = 1 - e_bar the moment about the
    hinge gives (lambda_beta^2 - 1) beta_1c + B beta_1s = 0 and (lambda_beta^2 - 1) beta_1s -
    B beta_1c = A theta_1s, A = gamma/2 (e_bar^2 L^2/2 + 2 e_bar L^3/3 + L^4/4),
    B = gamma/2 (e_bar L^3/3 + L^4/4) (Padfield Sec. 3.2.1's hover cyclic response, S_beta =
    8 (lambda_beta^2 - 1) / gamma, for e_bar = 0)."""
    theta_1s = -0.05
    for aircraft in (UH60A, UH60A.with_parameters(hinge_offset=0.0)):
        sol = solve_rotor(aircraft, 0.0, 0.0, np.radians(12), theta_1s, 0.0)
        assert sol.converged
        e_bar = aircraft.parameter("hinge_offset") / aircraft.parameter("rotor_radius")
        span, gamma = 1 - e_bar, sol.lock_number
        a = gamma / 2 * (e_bar**2 * span**2 / 2 + 2 * e_bar * span**3 / 3 + span**4 / 4)
        b = gamma / 2 * (e_bar * span**3 / 3 + span**4 / 4)
        k = sol.flap_frequency_ratio_squared - 1
        beta_1c, beta_1s = np.linalg.solve([[k, b], [-b, k]], [0.0, a * theta_1s])
        assert sol.longitudinal_flapping == pytest.approx(beta_1c, rel=1e-10)
        assert sol.lateral_flapping == pytest.approx(beta_1s, rel=1e-10, abs=1e-15)
    assert abs(sol.lateral_flapping) < 1e-15  # articulated without offset: no cross-coupling


def test_rotor_inputs_layout_is_unchanged():
    assert ROTOR_INPUT.names[0] == "forward_velocity_ratio"
