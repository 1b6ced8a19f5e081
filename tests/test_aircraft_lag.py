"""The lag variant of the assembled aircraft, aircraft_rhs_lag (Padfield Sec. 3.2.1's flap plus lag
option in the Sec. 3.3 model; derivation.aircraft): the base rows against aircraft_rhs and the
predicted restraint-torque term, the collective lag row against the blades' torque balance, the
hover lag modes of a finite-difference Jacobian against closed forms and a hand-built
blade-and-shaft model, and a short simulation from a hover trim."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from heliflight import load_aircraft
from heliflight.generated.aircraft import aircraft_outputs, aircraft_rhs, aircraft_rhs_lag
from heliflight.layout import PARAMETER, Layout
from heliflight.model import AIRCRAFT_OUTPUT, AIRCRAFT_STATE, demand_vector
from heliflight.trim import trim

LAG_AIRCRAFT = Layout("AIRCRAFT_STATE_LAG")
N_BASE = len(AIRCRAFT_STATE)
LAG = ("collective_lag", "longitudinal_lag", "lateral_lag")
LAG_RATES = tuple(name + "_rate" for name in LAG)
CYCLIC_INDEX = [LAG_AIRCRAFT.index[n] for n in (*LAG[1:], *LAG_RATES[1:])]
SPEED = LAG_AIRCRAFT.index["rotor_speed"]
AIRCRAFT = {name: load_aircraft(name) for name in ("bo105", "lynx", "puma")}


def _value(params, name):
    return params[PARAMETER.index[name]]


def _params(aircraft, **changes):
    return aircraft.with_parameters(**changes).params


def _rhs_lag(x, demand, params):
    out = np.full(len(LAG_AIRCRAFT), np.nan)
    aircraft_rhs_lag(x, demand, params, out)
    return out


def _rhs(x, demand, params):
    out = np.full(N_BASE, np.nan)
    aircraft_rhs(x, demand, params, out)
    return out


def _main_rotor_torque(x_base, params):
    """Q_R [N m] of the base model's outputs (aircraft_outputs)."""
    out = np.empty(len(AIRCRAFT_OUTPUT))
    aircraft_outputs(x_base, demand_vector(), params, out)
    return out[AIRCRAFT_OUTPUT.index["main_rotor_torque"]]


def _shaft_inertia(params):
    """The shaft without the blades (derivation.powerplant): I_R - N_b I_beta."""
    return _value(params, "drivetrain_inertia") - _value(params, "blade_count") * _value(
        params, "blade_flap_inertia"
    )


def _sample(rng, aircraft, speed):
    return dict(
        forward_velocity=speed,
        lateral_velocity=rng.uniform(-3, 3),
        vertical_velocity=rng.uniform(-3, 3),
        roll_rate=rng.uniform(-0.2, 0.2),
        pitch_rate=rng.uniform(-0.2, 0.2),
        yaw_rate=rng.uniform(-0.2, 0.2),
        pitch_attitude=rng.uniform(-0.1, 0.1),
        coning=rng.uniform(0.0, 0.05),
        longitudinal_flapping=rng.uniform(-0.03, 0.03),
        lateral_flapping=rng.uniform(-0.03, 0.03),
        coning_rate=rng.uniform(-0.3, 0.3),
        rotor_speed=aircraft.parameter("nominal_rotor_speed") * rng.uniform(0.95, 1.05),
        engine_torque=rng.uniform(0, 2e4),
        uniform_inflow=rng.uniform(0.02, 0.05),
        tail_rotor_inflow=rng.uniform(0.02, 0.05),
        collective_pitch=rng.uniform(0.15, 0.25),
        longitudinal_cyclic=rng.uniform(-0.05, 0.05),
        tail_rotor_collective=rng.uniform(0.05, 0.15),
    )


def test_the_lag_layout_appends_the_lag_states_to_the_base_layout():
    assert LAG_AIRCRAFT.names[:N_BASE] == AIRCRAFT_STATE.names
    assert LAG_AIRCRAFT.names[N_BASE:] == (*LAG, *LAG_RATES)


@pytest.mark.parametrize("name", ["bo105", "lynx", "puma"])
def test_the_aircraft_files_leave_inertia_on_the_shaft(name):
    """The restraint-torque coupling needs I_R > N_b I_beta (derivation.powerplant)."""
    params = AIRCRAFT[name].params
    assert _shaft_inertia(params) > 0.1 * _value(params, "drivetrain_inertia")


@pytest.mark.parametrize("name", ["bo105", "puma"])
@pytest.mark.parametrize("speed", [0.0, 50.0])
def test_base_rows_equal_aircraft_rhs_but_the_shaft_is_driven_through_the_lag_restraints(
    rng, name, speed
):
    """Every base row except d Omega / dt is aircraft_rhs's, whatever the lag (the lag loads
    nothing but the shaft). d Omega / dt is (Q_e - Q_zeta - g_T Q_T) / (I_R - N_b I_beta) with
    Q_zeta = N_b (K_zeta zeta_0 + C_zeta zeta_0_dot), against the base model's
    (Q_e - Q_R - g_T Q_T) / I_R: it differs by exactly the torque term (Q_R - Q_zeta)."""
    aircraft = AIRCRAFT[name]
    params = aircraft.params
    for lagged in (False, True):
        s = _sample(rng, aircraft, speed)
        x_base = AIRCRAFT_STATE.vector(s)
        lag = dict.fromkeys((*LAG, *LAG_RATES), 0.0)
        if lagged:
            lag = {n: rng.uniform(-0.02, 0.02) for n in LAG} | {
                n: rng.uniform(-0.5, 0.5) for n in LAG_RATES
            }
        got = _rhs_lag(LAG_AIRCRAFT.vector(s | lag), demand_vector(), params)
        base = _rhs(x_base, demand_vector(), params)
        others = [i for i in range(N_BASE) if i != SPEED]
        np.testing.assert_allclose(got[others], base[others], rtol=1e-13, atol=1e-13)
        q_r = _main_rotor_torque(x_base, params)
        n_b = _value(params, "blade_count")
        q_zeta = n_b * (
            _value(params, "lag_stiffness") * lag["collective_lag"]
            + _value(params, "lag_damping") * lag["collective_lag_rate"]
        )
        expected = (base[SPEED] * _value(params, "drivetrain_inertia") + q_r - q_zeta) / (
            _shaft_inertia(params)
        )
        assert got[SPEED] == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("speed", [0.0, 40.0])
def test_collective_lag_row_is_the_torque_balance_of_the_blades(rng, speed):
    """N_b I_beta (zeta_0_ddot - Omega_dot + s_Omega r_dot_hub) = Q_R - Q_zeta: the blades, as
    one body about the shaft, are driven by the restraints and braked by the aerodynamic torque
    (aircraft_outputs' Q_R); the hub's yaw acceleration (shaft tilt 0: the body yaw
    acceleration) turns the blades' reference. With no flap tilt or rates and no hub roll and
    pitch rates, nothing else acts on the collective lag."""
    aircraft = AIRCRAFT["bo105"]
    params = _params(aircraft, shaft_tilt=0.0)
    s = _sample(rng, aircraft, speed) | dict(
        roll_rate=0.0,
        pitch_rate=0.0,
        longitudinal_flapping=0.0,
        lateral_flapping=0.0,
        coning_rate=0.0,
    )
    lag = {n: rng.uniform(-0.02, 0.02) for n in LAG} | {
        n: rng.uniform(-0.5, 0.5) for n in LAG_RATES
    }
    x = LAG_AIRCRAFT.vector(s | lag)
    x_dot = _rhs_lag(x, demand_vector(), params)
    q_r = _main_rotor_torque(AIRCRAFT_STATE.vector(s), params)
    n_b, inertia = _value(params, "blade_count"), _value(params, "blade_flap_inertia")
    q_zeta = n_b * (
        _value(params, "lag_stiffness") * lag["collective_lag"]
        + _value(params, "lag_damping") * lag["collective_lag_rate"]
    )
    sense = _value(params, "rotation_sense")
    r_dot = x_dot[LAG_AIRCRAFT.index["yaw_rate"]]
    blades = (
        n_b
        * inertia
        * (x_dot[LAG_AIRCRAFT.index["collective_lag_rate"]] - x_dot[SPEED] + sense * r_dot)
    )
    assert blades == pytest.approx(q_r - q_zeta, rel=1e-9, abs=1e-9 * abs(q_r))


def _jacobian(f, x):
    """Central-difference Jacobian of f at x."""
    columns = []
    for j in range(len(x)):
        h = 1e-6 * max(1.0, abs(x[j]))
        xp, xm = x.copy(), x.copy()
        xp[j] += h
        xm[j] -= h
        columns.append((f(xp) - f(xm)) / (2 * h))
    return np.array(columns).T


def _with_steady_lag(x, demand, params):
    """x with its lag angles at the steady lag of the state (zero lag rates): the lag
    accelerations, linear in the lag angles, solved for zero."""
    x = x.copy()
    rows = [LAG_AIRCRAFT.index[n] for n in LAG_RATES]
    angles = [LAG_AIRCRAFT.index[n] for n in LAG]
    x[[LAG_AIRCRAFT.index[n] for n in LAG_RATES]] = 0.0
    for _ in range(3):
        f0 = _rhs_lag(x, demand, params)
        jac = _jacobian(lambda a: _rhs_lag(_set(x, angles, a), demand, params)[rows], x[angles])
        x[angles] -= np.linalg.solve(jac, f0[rows])
    return x


def _set(x, index, values):
    x = x.copy()
    x[index] = values
    return x


def _hover(aircraft):
    """The base model's hover trim, with the lag variant's steady lag added."""
    result = trim(aircraft, 0.0)
    x = np.concatenate([result.state, np.zeros(len(LAG_AIRCRAFT) - N_BASE)])
    return _with_steady_lag(x, result.demand, aircraft.params), result.demand


def _lag_groups(params, omega):
    """nu_zeta^2 = K_zeta / (I_beta Omega^2) and c_zeta = C_zeta / (I_beta Omega)."""
    inertia = _value(params, "blade_flap_inertia")
    nu_sq = _value(params, "lag_stiffness") / (inertia * omega**2)
    return nu_sq, _value(params, "lag_damping") / (inertia * omega)


@pytest.mark.parametrize("name", ["bo105", "lynx", "puma"])
def test_hover_cyclic_lag_modes_are_the_closed_form_non_rotating_modes(name):
    """Cyclic lag in the non-rotating frame: Omega (-c_zeta/2 +- i (1 +- sqrt(nu_zeta^2 -
    c_zeta^2/4))), the rotating-frame lag mode shifted by +- 1/rev. The cyclic lag acts on
    nothing else (no in-plane hub force, no net restraint torque), so the Jacobian is block
    triangular and these are eigenvalues of the whole aircraft's Jacobian, not only of its lag
    block; the tolerance is that of the finite differences."""
    aircraft = AIRCRAFT[name]
    x, demand = _hover(aircraft)
    params = aircraft.params
    x_dot = _rhs_lag(x, demand, params)
    assert np.max(np.abs(x_dot)) < 1e-6  # the trim, with the lag settled
    omega = x[SPEED]
    jac = _jacobian(lambda y: _rhs_lag(y, demand, params), x)
    others = [i for i in range(len(x)) if i not in CYCLIC_INDEX]
    assert np.all(jac[np.ix_(others, CYCLIC_INDEX)] == 0.0)
    nu_sq, c = _lag_groups(params, omega)
    rotating = np.sqrt(nu_sq - c**2 / 4)
    expected = [
        omega * (-c / 2 + 1j * k * (1 + sign * rotating)) for k in (1, -1) for sign in (1, -1)
    ]
    block = np.linalg.eigvals(jac[np.ix_(CYCLIC_INDEX, CYCLIC_INDEX)])
    whole = np.linalg.eigvals(jac)
    for e in expected:
        assert np.min(np.abs(block - e)) < 1e-6 * abs(e)
        assert np.min(np.abs(whole - e)) < 1e-6 * abs(e)


def _blade_and_shaft(params, omega, torque_slope=0.0, tail_slope=0.0):
    """Eigenvalues of a hand-built collective-lag and drivetrain model (Padfield Sec. 3.2.4),
    states (zeta_0, zeta_0_dot, Omega, Q_e, x_gov), perturbations about a steady state:
      N_b I_beta (zeta_ddot - Omega_dot) + N_b (C zeta_dot + K zeta) = dQ_R/dOmega dOmega,
      (I_R - N_b I_beta) Omega_dot = Q_e - N_b (C zeta_dot + K zeta) - g_T dQ_T/dOmega dOmega,
      tau_e Q_e_dot = -K_P dOmega + K_I x_gov - Q_e,   x_gov_dot = -dOmega,
    with K_P = 2 zeta_gov omega_gov I_R and K_I = omega_gov^2 I_R."""
    n_b, inertia = _value(params, "blade_count"), _value(params, "blade_flap_inertia")
    k, c = _value(params, "lag_stiffness"), _value(params, "lag_damping")
    i_r, shaft = _value(params, "drivetrain_inertia"), _shaft_inertia(params)
    tau, w, z = (
        _value(params, n)
        for n in ("engine_time_constant", "governor_bandwidth", "governor_damping_ratio")
    )
    k_p, k_i = 2 * z * w * i_r, w**2 * i_r
    g_t = _value(params, "tail_rotor_gear_ratio")
    shaft_row = np.array([-n_b * k, -n_b * c, -g_t * tail_slope, 1.0, 0.0]) / shaft
    lag_row = shaft_row + np.array([-k, -c, torque_slope / n_b, 0.0, 0.0]) / inertia
    a = np.array(
        [
            [0.0, 1.0, 0.0, 0.0, 0.0],
            lag_row,
            shaft_row,
            [0.0, 0.0, -k_p / tau, -1 / tau, k_i / tau],
            [0.0, 0.0, -1.0, 0.0, 0.0],
        ]
    )
    return np.linalg.eigvals(a)


@pytest.mark.parametrize("name", ["bo105", "lynx", "puma"])
def test_collective_lag_and_drivetrain_match_a_blade_and_shaft_model_without_aerodynamics(name):
    """No aerodynamics and (near-)infinite airframe inertia: the collective lag, the rotor speed,
    the engine and the governor form a closed system, which the hand-built model gives exactly.
    Without the governor it is the blade-and-shaft pair alone, of natural frequency
    sqrt(K_zeta (1/I_beta + N_b/(I_R - N_b I_beta))) (about 2.8 times the shaft-fixed
    nu_zeta Omega for I_R = 1.15 N_b I_beta)."""
    aircraft = AIRCRAFT[name]
    off = (
        "lift_curve_slope",
        "profile_drag",
        "profile_drag_thrust_factor",
        "tail_rotor_blade_count",  # not its lift slope: its hinged flapping needs aerodynamics
        "tail_rotor_profile_drag",
        "tail_rotor_profile_drag_thrust_factor",
    )
    params = _params(
        aircraft,
        **dict.fromkeys(off, 0.0),
        roll_inertia=1e15,
        pitch_inertia=1e15,
        yaw_inertia=1e15,
        roll_yaw_product_of_inertia=0.0,
    )
    omega = aircraft.parameter("nominal_rotor_speed")
    x = LAG_AIRCRAFT.vector(rotor_speed=omega)
    jac = _jacobian(lambda y: _rhs_lag(y, demand_vector(), params), x)
    whole = np.linalg.eigvals(jac)
    hand = _blade_and_shaft(params, omega)
    for e in hand:
        assert np.min(np.abs(whole - e)) < 1e-6 * max(abs(e), 1.0)
    # Without the governor the engine torque is constant: the blade-and-shaft pair alone,
    # s^2 + C_zeta a s + K_zeta a = 0 with a = 1/I_beta + N_b/(I_R - N_b I_beta).
    params[PARAMETER.index["governor_bandwidth"]] = 0.0
    whole = np.linalg.eigvals(_jacobian(lambda y: _rhs_lag(y, demand_vector(), params), x))
    n_b, inertia = aircraft.parameter("blade_count"), aircraft.parameter("blade_flap_inertia")
    a = 1 / inertia + n_b / _shaft_inertia(params)
    sigma = aircraft.parameter("lag_damping") * a / 2
    frequency = np.sqrt(aircraft.parameter("lag_stiffness") * a - sigma**2)
    for e in (-sigma + 1j * frequency, -sigma - 1j * frequency):
        assert np.min(np.abs(whole - e)) < 1e-6 * abs(e)


@pytest.mark.parametrize("name", ["bo105", "lynx", "puma"])
def test_hover_collective_lag_mode_is_the_blade_and_shaft_mode(name):
    """At the hover trim the drivetrain-coupled collective lag mode of the whole aircraft is the
    hand-built model's, with the aerodynamic torque's speed derivatives dQ_R/dOmega and
    dQ_T/dOmega (finite differences of aircraft_outputs, the base model) as the only
    aerodynamic coupling. The couplings left out (dynamic inflow and coning, which respond to
    the rotor speed through the thrust and change the torque's speed derivative, and the
    airframe's yaw) are bounded here by twice the shift that the included speed derivatives
    make (0.1 % to 0.4 % of the mode's frequency): they modify a torque derivative of that size
    and do not reverse it. The Puma, whose collective lag (0.76/rev) lies near its coning and
    inflow modes, comes closest (about 1.5 times the shift); the Bo105 and Lynx are within
    half of it."""
    aircraft = AIRCRAFT[name]
    params = aircraft.params
    x, demand = _hover(aircraft)
    omega = x[SPEED]
    jac = _jacobian(lambda y: _rhs_lag(y, demand, params), x)
    whole = np.linalg.eigvals(jac)
    out_index = AIRCRAFT_OUTPUT.index

    def torques(speed):
        out = np.empty(len(AIRCRAFT_OUTPUT))
        aircraft_outputs(_set(x[:N_BASE], [SPEED], [speed]), demand, params, out)
        return out[[out_index["main_rotor_torque"], out_index["tail_rotor_torque"]]]

    h = 1e-4 * omega
    slope, tail_slope = (torques(omega + h) - torques(omega - h)) / (2 * h)
    hand = _blade_and_shaft(params, omega, slope, tail_slope)
    fast = hand[np.argmax(hand.imag)]
    without = _blade_and_shaft(params, omega)
    shift = np.min(np.abs(without - fast))
    got = whole[np.argmin(np.abs(whole - fast))]
    assert abs(got - fast) < 2 * shift
    assert got.real < 0


def test_bo105_hover_simulation_stays_bounded_and_the_lag_decays():
    """From the base model's hover trim with zero lag (the collective lag starts unloaded, so the
    shaft first accelerates) and zeta_1c = 0.01 rad: the rotor speed stays near Omega_0, the
    cyclic lag decays at about C_zeta / (2 I_beta) (lag damping positive, Bo105: 2 % of
    critical), and the collective lag settles where the restraints carry the aerodynamic torque,
    zeta_0 = Q_R / (N_b K_zeta)."""
    aircraft = AIRCRAFT["bo105"]
    params = aircraft.params
    result = trim(aircraft, 0.0)
    x0 = np.concatenate([result.state, np.zeros(len(LAG_AIRCRAFT) - N_BASE)])
    x0[LAG_AIRCRAFT.index["longitudinal_lag"]] = 0.01
    t_end = 4.0
    sol = solve_ivp(
        lambda _t, y: _rhs_lag(y, result.demand, params),
        (0.0, t_end),
        x0,
        method="DOP853",
        rtol=1e-8,
        atol=1e-10,
        dense_output=True,
    )
    assert sol.success
    t = np.linspace(0.0, t_end, 4001)
    y = sol.sol(t)
    omega_0 = aircraft.parameter("nominal_rotor_speed")
    assert np.max(np.abs(y[SPEED] - omega_0)) < 0.05 * omega_0
    for rate in ("roll_rate", "pitch_rate", "yaw_rate"):
        assert np.max(np.abs(y[LAG_AIRCRAFT.index[rate]])) < 0.1
    # The cyclic lag about its steady value (forced by the flap): its envelope over windows of
    # 0.5 s, several beats of the 1 +- nu_zeta whirl pair (beat period 2 pi / (2 nu_zeta Omega)
    # = 0.11 s, over which the envelope decays by ~6 %: the tolerance).
    steady_lag, _ = _hover(aircraft)
    cyclic = np.hypot(*(y[i] - steady_lag[i] for i in CYCLIC_INDEX[:2]))
    early, late = np.max(cyclic[t < 0.5]), np.max(cyclic[t > t_end - 0.5])
    sigma = aircraft.parameter("lag_damping") / (2 * aircraft.parameter("blade_flap_inertia"))
    predicted = np.exp(-sigma * (t_end - 0.5))
    assert late / early < 0.5
    assert late / early == pytest.approx(predicted, rel=0.1)
    steady = result.outputs["main_rotor_torque"] / (
        aircraft.parameter("blade_count") * aircraft.parameter("lag_stiffness")
    )
    zeta_0 = y[LAG_AIRCRAFT.index["collective_lag"]]
    assert zeta_0[-1] == pytest.approx(steady, rel=0.02)
    assert np.ptp(zeta_0[t > t_end - 0.5]) < 0.01 * steady
