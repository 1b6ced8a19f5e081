"""The assembled Level 1 aircraft (Padfield Sec. 3.3): rigid-body limits, load bookkeeping,
mirror symmetry, control gearing and actuators, named evaluation of every aircraft."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from heliflight import kinematics, load_aircraft
from heliflight.aircraft import available
from heliflight.generated.aircraft import aircraft_rhs
from heliflight.generated.controls import blade_pitch_from_pilot, pilot_from_blade_pitch
from heliflight.generated.rotor import rotor_loads
from heliflight.layout import CONTROL, PARAMETER, Layout
from heliflight.model import (
    AIRCRAFT_STATE,
    LOAD_SOURCES,
    demand_vector,
    evaluate,
    state_vector,
)
from heliflight.rotor import ROTOR_INPUT
from tests.conftest import airframe_off

KNOT = 0.514444
BO105 = load_aircraft("bo105")
SEA_LEVEL_DENSITY = 101325.0 / (287.05287 * 288.15)  # ISA: p_0 / (R T_0), kg/m^3
PILOT = Layout("PILOT_CONTROL")
RIGID = list(AIRCRAFT_STATE.names[:12])


def _params(aircraft, **changes):
    return aircraft.with_parameters(**changes).params


def _aerodynamics_off(aircraft):
    """No lift and no drag anywhere: only gravity acts (the rotor keeps turning at Omega_0). The
    tail rotor loses its blades rather than its lift slope: its hinged blades' quasi-steady
    flapping is held by aerodynamics alone, and is undetermined without it."""
    zero = (
        "lift_curve_slope",
        "profile_drag",
        "profile_drag_thrust_factor",
        "tail_rotor_blade_count",
        "tail_rotor_profile_drag",
        "tail_rotor_profile_drag_thrust_factor",
    )
    return _params(aircraft, **dict.fromkeys(zero, 0.0), **airframe_off())


def _rhs(params, demand):
    def f(_t, x):
        out = np.empty(len(AIRCRAFT_STATE))
        aircraft_rhs(x, demand, params, out)
        return out

    return f


def _flying_state(speed_kt=0.0, **extra):
    values = dict(rotor_speed=BO105.parameter("nominal_rotor_speed"))
    values["forward_velocity"] = speed_kt * KNOT
    values.update(extra)
    return state_vector(values)


def test_free_fall_without_aerodynamics_is_ballistic():
    params = _aerodynamics_off(BO105)
    x0 = _flying_state(
        forward_velocity=30.0,
        lateral_velocity=-4.0,
        vertical_velocity=2.0,
        roll_attitude=0.2,
        pitch_attitude=-0.1,
        heading=0.7,
        down_position=-500.0,
    )
    t = 4.0
    sol = solve_ivp(
        _rhs(params, demand_vector()), (0, t), x0, method="DOP853", rtol=1e-11, atol=1e-11
    )
    x = AIRCRAFT_STATE.as_dict(sol.y[:, -1])
    start = AIRCRAFT_STATE.as_dict(x0)
    earth_velocity = kinematics.earth_R_body(0.2, -0.1, 0.7) @ np.array([30.0, -4.0, 2.0])
    g = BO105.parameter("gravity")
    expected = np.array([0.0, 0.0, -500.0]) + earth_velocity * t + np.array([0, 0, g]) * t**2 / 2
    got = [x["north_position"], x["east_position"], x["down_position"]]
    assert got == pytest.approx(expected, abs=1e-6)
    for angle in ("roll_attitude", "pitch_attitude", "heading"):
        assert x[angle] == pytest.approx(start[angle], abs=1e-9)


def test_torque_free_rotation_conserves_angular_momentum_and_energy():
    """Without aerodynamics and with the flap springs removed no moment reaches the airframe (the
    blades still flap under the body rates, but transmit nothing through a spring-free hub)."""
    params = _aerodynamics_off(BO105)
    params[PARAMETER.index["hub_stiffness"]] = 0.0
    inertia = np.array(
        [
            [BO105.parameter("roll_inertia"), 0, -BO105.parameter("roll_yaw_product_of_inertia")],
            [0, BO105.parameter("pitch_inertia"), 0],
            [-BO105.parameter("roll_yaw_product_of_inertia"), 0, BO105.parameter("yaw_inertia")],
        ]
    )
    x0 = _flying_state(roll_rate=0.8, pitch_rate=-0.5, yaw_rate=1.1, down_position=-1000.0)

    def invariants(x):
        s = AIRCRAFT_STATE.as_dict(x)
        omega = np.array([s["roll_rate"], s["pitch_rate"], s["yaw_rate"]])
        earth = kinematics.earth_R_body(s["roll_attitude"], s["pitch_attitude"], s["heading"])
        return earth @ (inertia @ omega), 0.5 * omega @ inertia @ omega

    sol = solve_ivp(
        _rhs(params, demand_vector()), (0, 3.0), x0, method="DOP853", rtol=1e-12, atol=1e-12
    )
    h0, e0 = invariants(x0)
    h1, e1 = invariants(sol.y[:, -1])
    assert np.linalg.norm(h1 - h0) <= 1e-7 * np.linalg.norm(h0)
    assert e1 == pytest.approx(e0, rel=1e-8)
    assert not np.allclose(sol.y[3:6, -1], x0[3:6], atol=1e-2)  # the rates did change


def _rotor_input_from_state(s, params):
    """The rotor's hub-axis inputs built independently: hub velocity and rates by the rigid-body
    transfer, rotated into shaft axes tilted forward by gamma_s (x_hub forward in the disc plane,
    z_hub down the shaft)."""
    p = PARAMETER.as_dict(params)
    tilt, omega_r = p["shaft_tilt"], s["rotor_speed"] * p["rotor_radius"]
    x_hub = np.array([np.cos(tilt), 0.0, np.sin(tilt)])
    z_hub = np.array([-np.sin(tilt), 0.0, np.cos(tilt)])
    hub_R_body = np.array([x_hub, [0.0, 1.0, 0.0], z_hub])
    omega = np.array([s["roll_rate"], s["pitch_rate"], s["yaw_rate"]])
    hub = np.array([-p["cg_forward_of_hub"], 0.0, -p["hub_height"]])
    velocity = hub_R_body @ (
        np.array([s["forward_velocity"], s["lateral_velocity"], s["vertical_velocity"]])
        + np.cross(omega, hub)
    )
    rates = hub_R_body @ omega / s["rotor_speed"]
    values = {
        "forward_velocity_ratio": velocity[0] / omega_r,
        "lateral_velocity_ratio": velocity[1] / omega_r,
        "normal_velocity_ratio": velocity[2] / omega_r,
        "roll_rate_ratio": rates[0],
        "pitch_rate_ratio": rates[1],
        "yaw_rate_ratio": rates[2],
        "rotor_speed": s["rotor_speed"],
        "air_density": SEA_LEVEL_DENSITY,  # the state's down_position is 0
    }
    for name in (
        "uniform_inflow",
        "longitudinal_inflow",
        "lateral_inflow",
        "coning",
        "longitudinal_flapping",
        "lateral_flapping",
        "collective_pitch",
        "longitudinal_cyclic",
        "lateral_cyclic",
    ):
        values[name] = s[name]
    for name in ("coning_rate", "longitudinal_flapping_rate", "lateral_flapping_rate"):
        values[name] = s[name] / s["rotor_speed"]
    return ROTOR_INPUT.vector(values), hub_R_body, hub


def test_summed_loads_are_the_sub_models_transferred_to_the_cg(rng):
    params = BO105.params
    for _ in range(4):
        s = AIRCRAFT_STATE.as_dict(
            _flying_state(
                forward_velocity=rng.uniform(-10, 70),
                lateral_velocity=rng.uniform(-10, 10),
                vertical_velocity=rng.uniform(-5, 5),
                roll_rate=rng.uniform(-0.5, 0.5),
                pitch_rate=rng.uniform(-0.5, 0.5),
                yaw_rate=rng.uniform(-0.5, 0.5),
                coning=rng.uniform(0, 0.05),
                longitudinal_flapping=rng.uniform(-0.05, 0.05),
                lateral_flapping=rng.uniform(-0.05, 0.05),
                coning_rate=rng.uniform(-0.5, 0.5),
                uniform_inflow=rng.uniform(0.01, 0.06),
                tail_rotor_inflow=rng.uniform(0.01, 0.06),
                collective_pitch=rng.uniform(0.1, 0.25),
                longitudinal_cyclic=rng.uniform(-0.1, 0.1),
                lateral_cyclic=rng.uniform(-0.05, 0.05),
                tail_rotor_collective=rng.uniform(0.0, 0.2),
                engine_torque=rng.uniform(0, 20000),
            )
        )
        result = evaluate(BO105, s, demand_vector())
        total = np.array(list(result.total_load.values()))
        rows = np.array([list(result.loads[name].values()) for name in LOAD_SOURCES])
        assert total == pytest.approx(rows.sum(axis=0), rel=1e-12, abs=1e-9)

        # The main rotor: the rotor's own coefficients (hub axes) transferred by hand.
        rotor_in, hub_R_body, hub = _rotor_input_from_state(s, params)
        coefficients = np.empty(6)
        rotor_loads(rotor_in, params, coefficients)
        c_t, c_h, c_y, _, rolling, pitching = coefficients
        p = PARAMETER.as_dict(params)
        scale = (
            SEA_LEVEL_DENSITY
            * (s["rotor_speed"] * p["rotor_radius"]) ** 2
            * np.pi
            * p["rotor_radius"] ** 2
        )
        force = hub_R_body.T @ (scale * np.array([-c_h, c_y, -c_t]))
        torque_on_airframe = (
            s["engine_torque"] - p["tail_rotor_gear_ratio"] * result.outputs["tail_rotor_torque"]
        )
        moment = hub_R_body.T @ np.array(
            [rolling, pitching, p["rotation_sense"] * torque_on_airframe]
        ) + np.cross(hub, force)
        main = np.array(list(result.loads["main_rotor"].values()))
        assert main == pytest.approx(np.concatenate([force, moment]), rel=1e-9, abs=1e-6)


def _mirror(x):
    """The mirror image in the aircraft's plane of symmetry: lateral quantities change sign;
    main-rotor states, measured in the rotor's own sense of rotation, do not; the tail rotor's
    pitch and inflow do (positive pitch gives starboard thrust for either sense, Padfield's
    convention)."""
    flip = (
        "tail_rotor_inflow",
        "tail_rotor_collective",
        "lateral_velocity",
        "roll_rate",
        "yaw_rate",
        "roll_attitude",
        "heading",
        "east_position",
    )
    y = x.copy()
    for name in flip:
        y[AIRCRAFT_STATE.index[name]] *= -1
    return y


def test_clockwise_rotor_is_the_mirror_image_of_the_anticlockwise_one(rng):
    anticlockwise = _params(BO105, rotation_sense=1.0)
    # The mirrored aircraft: the other sense of rotation, and the airframe's asymmetric data
    # mirrored too (fin incidence; the even terms of the side force and yawing moment in beta).
    p = BO105.parameter
    mirrored_data = {"fin_incidence": -p("fin_incidence")}
    for load in ("y_force", "yawing_moment"):
        for k in (0, 2):
            mirrored_data[f"fuselage_{load}_c{k}"] = -p(f"fuselage_{load}_c{k}")
    clockwise = _params(BO105, rotation_sense=-1.0, **mirrored_data)
    for _ in range(4):
        x = state_vector(
            {name: rng.uniform(-0.3, 0.3) for name in AIRCRAFT_STATE.names}
            | dict(
                rotor_speed=44.0,
                uniform_inflow=0.04,
                tail_rotor_inflow=0.04,
                forward_velocity=rng.uniform(0, 60),
                down_position=-100.0,
            )
        )
        u = demand_vector(
            collective_pitch=0.2,
            longitudinal_cyclic=-0.05,
            lateral_cyclic=0.02,
            tail_rotor_collective=0.1,
        )
        u_mirrored = u * np.where(np.array(CONTROL.names) == "tail_rotor_collective", -1.0, 1.0)
        direct, mirrored = np.empty(len(x)), np.empty(len(x))
        aircraft_rhs(x, u, anticlockwise, direct)
        aircraft_rhs(_mirror(x), u_mirrored, clockwise, mirrored)
        assert mirrored == pytest.approx(_mirror(direct), rel=1e-10, abs=1e-10)


def test_control_gearing_round_trips(rng):
    for aircraft in (BO105, load_aircraft("puma")):
        for _ in range(5):
            pilot = PILOT.vector(
                collective_lever=rng.uniform(0, 1),
                longitudinal_stick=rng.uniform(-1, 1),
                lateral_stick=rng.uniform(-1, 1),
                pedals=rng.uniform(-1, 1),
            )
            pitch, back = np.empty(4), np.empty(4)
            blade_pitch_from_pilot(pilot, aircraft.params, pitch)
            pilot_from_blade_pitch(pitch, aircraft.params, back)
            assert back == pytest.approx(pilot, abs=1e-12)


def test_control_gearing_directions():
    """Lever up raises collective; forward stick lowers theta_1s (disc forward); right stick and
    right pedal act to starboard for either sense of rotation (the right pedal lowers the
    tail-rotor pitch, whose positive values push the tail to starboard for every aircraft)."""
    for aircraft in (BO105, load_aircraft("puma")):
        sense = aircraft.parameter("rotation_sense")
        neutral, moved = np.empty(4), np.empty(4)
        blade_pitch_from_pilot(PILOT.vector(), aircraft.params, neutral)
        for name, control, sign in (
            ("collective_lever", "collective_pitch", 1.0),
            ("longitudinal_stick", "longitudinal_cyclic", -1.0),
            ("lateral_stick", "lateral_cyclic", -sense),
            ("pedals", "tail_rotor_collective", -1.0),
        ):
            blade_pitch_from_pilot(PILOT.vector({name: 0.5}), aircraft.params, moved)
            assert np.sign(moved - neutral)[CONTROL.index[control]] == sign


def test_actuators_follow_their_demand_with_their_time_constant():
    tau = BO105.parameter("actuator_time_constant")
    x = _flying_state(uniform_inflow=0.05, tail_rotor_inflow=0.05, collective_pitch=0.2)
    u = demand_vector(collective_pitch=0.25, longitudinal_cyclic=-0.02)
    out = np.empty(len(x))
    aircraft_rhs(x, u, BO105.params, out)
    d = AIRCRAFT_STATE.as_dict(out)
    assert d["collective_pitch"] == pytest.approx(0.05 / tau, rel=1e-12)
    assert d["longitudinal_cyclic"] == pytest.approx(-0.02 / tau, rel=1e-12)
    assert d["tail_rotor_collective"] == 0.0


@pytest.mark.parametrize("name", available())
@pytest.mark.parametrize("speed_kt", [0.0, 100.0])
def test_every_aircraft_evaluates_by_name_in_hover_and_at_100_kt(name, speed_kt):
    aircraft = load_aircraft(name)
    omega = aircraft.parameter("nominal_rotor_speed")
    # 0.2 rad at 3/4 radius: the twist's reference is the root (UH-60A: -18 deg of twist).
    pitch = 0.2 - 0.75 * aircraft.parameter("blade_twist")
    state = dict(
        forward_velocity=speed_kt * KNOT,
        rotor_speed=omega,
        uniform_inflow=0.04,
        tail_rotor_inflow=0.04,
        coning=0.03,
        collective_pitch=pitch,
        tail_rotor_collective=0.1,
        down_position=-300.0,
    )
    result = evaluate(aircraft, state, dict(collective_pitch=pitch, tail_rotor_collective=0.1))
    assert set(result.state_derivative) == set(AIRCRAFT_STATE.names)
    assert result.outputs["thrust_coefficient"] > 0
    assert result.outputs["air_density"] == pytest.approx(
        1.225 * (1 - 0.0065 * 300 / 288.15) ** 4.2559, rel=1e-4
    )
    assert result.outputs["power_required"] > 0
    assert np.sign(result.loads["tail_rotor"]["N"]) == -1.0  # positive pitch: tail to starboard


FIXED_SPEED = Layout("AIRCRAFT_STATE_FIXED_SPEED")
QUASI_STEADY_FLAP = Layout("AIRCRAFT_STATE_QUASI_STEADY_FLAP")


def _sample_state(rng, speed):
    return dict(
        forward_velocity=speed,
        lateral_velocity=rng.uniform(-3, 3),
        vertical_velocity=rng.uniform(-3, 3),
        roll_rate=rng.uniform(-0.2, 0.2),
        pitch_rate=rng.uniform(-0.2, 0.2),
        yaw_rate=rng.uniform(-0.2, 0.2),
        pitch_attitude=rng.uniform(-0.1, 0.1),
        rotor_speed=BO105.parameter("nominal_rotor_speed"),
        uniform_inflow=rng.uniform(0.02, 0.05),
        tail_rotor_inflow=rng.uniform(0.02, 0.05),
        collective_pitch=rng.uniform(0.15, 0.25),
        longitudinal_cyclic=rng.uniform(-0.05, 0.05),
        tail_rotor_collective=rng.uniform(0.05, 0.15),
    )


def test_fixed_speed_variant_is_the_full_model_with_the_torque_supplied(rng):
    from heliflight.generated.aircraft import aircraft_rhs_fixed_speed

    for speed in (0.0, 50.0):
        s = _sample_state(rng, speed) | dict(coning=0.03, lateral_flapping=0.01, coning_rate=0.2)
        outputs = evaluate(BO105, s, demand_vector()).outputs
        supplied = outputs["main_rotor_torque"]
        supplied += BO105.parameter("tail_rotor_gear_ratio") * outputs["tail_rotor_torque"]
        full = evaluate(BO105, s | dict(engine_torque=supplied), demand_vector()).state_derivative
        x = FIXED_SPEED.vector({k: v for k, v in s.items() if k in FIXED_SPEED.index})
        out = np.empty(len(FIXED_SPEED))
        aircraft_rhs_fixed_speed(x, demand_vector(), BO105.params, out)
        expected = [full[name] for name in FIXED_SPEED.names]
        assert out == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_quasi_steady_flap_variant_is_the_settled_dynamic_flap(rng):
    """With no body angular acceleration (huge roll and pitch inertia) the dynamic flap
    equations, solved for zero flap acceleration, give the quasi-steady variant's loads."""
    from heliflight.generated.aircraft import aircraft_rhs_quasi_steady_flap

    params = _params(BO105, roll_inertia=1e15, pitch_inertia=1e15, yaw_inertia=1e15)
    flap = ["coning", "longitudinal_flapping", "lateral_flapping"]
    accelerations = [AIRCRAFT_STATE.index[n + "_rate"] for n in flap]
    for speed in (0.0, 40.0, 70.0):
        s = _sample_state(rng, speed)
        x = state_vector(s)
        for _ in range(20):  # Newton on the flap accelerations (they are linear in the flap)
            f0 = np.empty(len(x))
            aircraft_rhs(x, demand_vector(), params, f0)
            jac = np.empty((3, 3))
            for j, name in enumerate(flap):
                xp = x.copy()
                xp[AIRCRAFT_STATE.index[name]] += 1e-6
                fp = np.empty(len(x))
                aircraft_rhs(xp, demand_vector(), params, fp)
                jac[:, j] = (fp[accelerations] - f0[accelerations]) / 1e-6
            step = np.linalg.solve(jac, f0[accelerations])
            for j, name in enumerate(flap):
                x[AIRCRAFT_STATE.index[name]] -= step[j]
        full = np.empty(len(x))
        aircraft_rhs(x, demand_vector(), params, full)
        assert np.max(np.abs(full[accelerations])) < 1e-9
        quasi = QUASI_STEADY_FLAP.vector(
            {k: v for k, v in s.items() if k in QUASI_STEADY_FLAP.index}
        )
        out = np.empty(len(QUASI_STEADY_FLAP))
        aircraft_rhs_quasi_steady_flap(quasi, demand_vector(), params, out)
        expected = [full[AIRCRAFT_STATE.index[name]] for name in QUASI_STEADY_FLAP.names]
        assert out == pytest.approx(expected, rel=1e-8, abs=1e-10)


@pytest.mark.parametrize("form", [0.0, 1.0])
def test_the_fuselage_data_form_chooses_the_polynomials_or_the_tables(form, rng):
    """The aircraft's fuselage row is derivation.fuselage's polynomial form (form 0) or its
    tabulated form (form 1), each emitted on its own and tested in test_fuselage."""
    from heliflight.generated.fuselage import fuselage_loads, fuselage_loads_tabulated

    tables = {n: rng.uniform(-3000, 3000) for n in PARAMETER.names if "_table_at_" in n}
    aircraft = BO105.with_parameters(fuselage_data_form=form, **tables)
    for speed, alpha in ((40.0, 0.1), (25.0, -0.25), (60.0, 0.02)):
        s = AIRCRAFT_STATE.as_dict(
            _flying_state(
                forward_velocity=speed * np.cos(alpha),
                vertical_velocity=speed * np.sin(alpha),
                lateral_velocity=rng.uniform(-5, 5),
                uniform_inflow=0.04,
                tail_rotor_inflow=0.04,
                collective_pitch=0.2,
            )
        )
        rotor_in, _, _ = _rotor_input_from_state(s, aircraft.params)
        expected = np.empty(6)
        own = fuselage_loads_tabulated if form else fuselage_loads
        rigid = Layout("STATE")
        own(rigid.vector({n: s[n] for n in rigid.names}), rotor_in, aircraft.params, expected)
        fuselage = evaluate(aircraft, s, demand_vector()).loads["fuselage"]
        assert np.array(list(fuselage.values())) == pytest.approx(expected, rel=1e-12, abs=1e-9)
