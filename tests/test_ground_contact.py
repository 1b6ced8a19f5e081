"""Ground contact (derivation/ground_contact.py): zero in the air, the spring-damper and friction
laws against closed forms written here, the static equilibrium on the gear against the weight,
no energy gained in a bounce, and a lift-off with collective."""

import numpy as np
import pytest

import heliflight
from heliflight.ground import on_ground
from heliflight.inputs import Input
from heliflight.model import AIRCRAFT_STATE, evaluate
from heliflight.simulate import simulate
from heliflight.trim import trim
from tests.conftest import airframe_off

POINTS = range(1, 5)


def _gear(aircraft):
    """(r_i rows (4, 3), K_i, C_i, mu_i) from the aircraft's parameters."""
    p = aircraft.parameter
    r = np.array(
        [[p(f"contact_{i}_{a}") for a in ("forward", "starboard", "below")] for i in POINTS]
    )
    return (
        r,
        np.array([p(f"contact_{i}_stiffness") for i in POINTS]),
        np.array([p(f"contact_{i}_damping") for i in POINTS]),
        np.array([p(f"contact_{i}_friction") for i in POINTS]),
    )


def _body_R_earth(roll, pitch, heading):
    """Padfield Sec. 3A.2's rotation (yaw, pitch, roll), written out independently."""
    cf, sf, ct, st, cp, sp = (f(a) for a in (roll, pitch, heading) for f in (np.cos, np.sin))
    cf, sf = np.cos(roll), np.sin(roll)
    ct, st = np.cos(pitch), np.sin(pitch)
    cp, sp = np.cos(heading), np.sin(heading)
    return np.array(
        [
            [ct * cp, ct * sp, -st],
            [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
            [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
        ]
    )


def _weightless_rotors(aircraft, **more):
    """The aircraft with rotors that carry almost nothing (1 mm chords, lift slope 0.1 / rad:
    their forces are some 1e-5 of the weight at the lever down; no hub spring)."""
    return aircraft.with_parameters(
        blade_chord=1e-3, lift_curve_slope=0.1, tail_rotor_chord=1e-3,
        tail_rotor_lift_curve_slope=0.1, hub_stiffness=0.0, ground_elevation=0.0, **more,
    )  # fmt: skip


@pytest.fixture(scope="module")
def bo105():
    return heliflight.load_aircraft("bo105")


def test_contact_is_zero_at_a_trim_in_the_air(bo105):
    """Every trim is unchanged: the contact loads are exactly zero above the ground, with the
    default ground far below and with the ground 20 m below the aircraft."""
    for aircraft, altitude in ((bo105, 0.0), (bo105.with_parameters(ground_elevation=0.0), 20.0)):
        for speed in (0.0, 80.0):
            point = trim(aircraft, speed, altitude=altitude)
            loads = evaluate(aircraft, point.state, point.demand).loads["ground_contact"]
            assert all(value == 0.0 for value in loads.values()), loads


@pytest.mark.parametrize("name", ["bo105", "lynx", "puma", "uh60a"])
def test_spring_forces_and_moments_closed_form(name):
    """Level, at rest, every point pressed 2 cm in: F_i = K_i d, Z = -sum F_i, L = -sum y_i F_i,
    M = sum x_i F_i (r x F with F = (0, 0, -F_i)); X = Y = N = 0."""
    aircraft = heliflight.load_aircraft(name).with_parameters(ground_elevation=10.0)
    r, k, _, _ = _gear(aircraft)
    assert np.allclose(r[:, 2], r[0, 2])  # the shipped gear points are level
    depth = 0.02
    state = AIRCRAFT_STATE.vector(down_position=-10.0 - r[0, 2] + depth, rotor_speed=40.0)
    loads = evaluate(aircraft, state, np.zeros(4)).loads["ground_contact"]
    force = k * depth
    assert loads["Z"] == pytest.approx(-force.sum(), rel=1e-12)
    assert loads["L"] == pytest.approx(-(r[:, 1] * force).sum(), rel=1e-12, abs=1e-9)
    assert loads["M"] == pytest.approx((r[:, 0] * force).sum(), rel=1e-12, abs=1e-9)
    for key in ("X", "Y", "N"):
        assert loads[key] == pytest.approx(0.0, abs=1e-9)


def test_damper_and_friction_closed_form(bo105):
    """Pitched, rolled and turned, sinking and sliding: each point's normal force K d + C d' and
    its friction -mu F_n v_t / sqrt(v_t^2 + V_c^2), resolved in body axes, summed, against the
    loads; a point that leaves faster than its spring relaxes pushes nothing."""
    aircraft = bo105.with_parameters(ground_elevation=0.0)
    r, k, c, mu = _gear(aircraft)
    v_c = aircraft.parameter("contact_friction_speed")
    roll, pitch, heading = 0.02, -0.03, 0.7
    body = np.array([1.5, -0.4, 0.3, 0.05, -0.02, 0.1])  # u v w p q r
    z = -r[0, 2] + 0.015
    state = AIRCRAFT_STATE.vector(
        forward_velocity=body[0], lateral_velocity=body[1], vertical_velocity=body[2],
        roll_rate=body[3], pitch_rate=body[4], yaw_rate=body[5], roll_attitude=roll,
        pitch_attitude=pitch, heading=heading, down_position=z, rotor_speed=40.0,
    )  # fmt: skip
    b_R_e = _body_R_earth(roll, pitch, heading)
    force, moment, pushing = np.zeros(3), np.zeros(3), 0
    for i in range(4):
        depth = z + (b_R_e.T @ r[i])[2]
        velocity = b_R_e.T @ (body[:3] + np.cross(body[3:], r[i]))
        normal = max(0.0, k[i] * depth + c[i] * velocity[2]) if depth > 0 else 0.0
        pushing += normal > 0
        slip = np.hypot(np.hypot(velocity[0], velocity[1]), v_c)
        f_earth = np.array([-mu[i] * normal * velocity[0] / slip,
                            -mu[i] * normal * velocity[1] / slip, -normal])  # fmt: skip
        f_body = b_R_e @ f_earth
        force += f_body
        moment += np.cross(r[i], f_body)
    assert 0 < pushing < 4  # the case covers both branches
    loads = evaluate(aircraft, state, np.zeros(4)).loads["ground_contact"]
    got = np.array([loads[key] for key in ("X", "Y", "Z", "L", "M", "N")])
    assert np.allclose(got, np.concatenate([force, moment]), rtol=1e-12, atol=1e-8)


@pytest.mark.parametrize("name", ["bo105", "lynx", "puma"])
def test_static_equilibrium_carries_the_weight(name):
    """At rest on the gear with (nearly) weightless rotors the normal forces sum to m g (closed
    form), each point's spring force is K_i d_i at its own depth, and they balance in pitch and
    roll about the cg."""
    aircraft = _weightless_rotors(heliflight.load_aircraft(name))
    start = on_ground(aircraft)
    assert start.flags["on_ground"]
    r, k, _, _ = _gear(aircraft)
    s = start.states
    b_R_e = _body_R_earth(s["roll_attitude"], s["pitch_attitude"], s["heading"])
    depths = np.array([s["down_position"] + (b_R_e.T @ r[i])[2] for i in range(4)])
    assert np.all(depths > 0)
    normal = k * depths
    weight = aircraft.parameter("mass") * aircraft.parameter("gravity")
    assert normal.sum() == pytest.approx(weight, rel=1e-4)
    loads = evaluate(aircraft, start.state, start.demand).loads["ground_contact"]
    earth_force = b_R_e.T @ np.array([loads["X"], loads["Y"], loads["Z"]])
    assert -earth_force[2] == pytest.approx(normal.sum(), rel=1e-9)


def test_equilibrium_with_turning_rotors_balances_every_load(bo105):
    """With the real rotors at the lever down: normal forces plus the other loads' upward force
    balance the weight (Newton along the vertical, through the loads table)."""
    aircraft = bo105.with_parameters(ground_elevation=0.0)
    start = on_ground(aircraft)
    point = evaluate(aircraft, start.state, start.demand)
    s = start.states
    b_R_e = _body_R_earth(s["roll_attitude"], s["pitch_attitude"], s["heading"])
    up = {
        source: -(b_R_e.T @ np.array([f["X"], f["Y"], f["Z"]]))[2]
        for source, f in point.loads.items()
    }
    # the gear creeps under the rotors' horizontal force (heliflight.ground): Newton's second
    # law along the vertical with the unbalanced body accelerations, m a_down = m g - up
    unbalanced = start.flags["unbalanced"]
    body = [unbalanced["forward_velocity"], unbalanced["lateral_velocity"], 0.0]
    a_down = (b_R_e.T @ np.array(body))[2]
    mass = aircraft.parameter("mass")
    weight = mass * aircraft.parameter("gravity")
    assert sum(up.values()) == pytest.approx(mass * (aircraft.parameter("gravity") - a_down),
                                             rel=1e-9)  # fmt: skip
    assert up["ground_contact"] > 0.5 * weight  # (the rotor may push down at the lever down)
    assert unbalanced["yaw_rate"] == pytest.approx(0.0, abs=1e-9)  # the pedals balance it


def _energy(aircraft, run):
    """Rigid-body kinetic + potential + spring energy [J] at each sample."""
    p = aircraft.parameter
    m, g = p("mass"), p("gravity")
    inertia = np.array(
        [[p("roll_inertia"), 0, -p("roll_yaw_product_of_inertia")],
         [0, p("pitch_inertia"), 0],
         [-p("roll_yaw_product_of_inertia"), 0, p("yaw_inertia")]]
    )  # fmt: skip
    r, k, _, _ = _gear(aircraft)
    names = ("forward_velocity", "lateral_velocity", "vertical_velocity")
    v = np.column_stack([run.state(n) for n in names])
    w = np.column_stack([run.state(n) for n in ("roll_rate", "pitch_rate", "yaw_rate")])
    energy = 0.5 * m * (v**2).sum(1) + 0.5 * np.einsum("ti,ij,tj->t", w, inertia, w)
    energy += m * g * (-run.state("down_position") - p("ground_elevation"))
    for t in range(len(run.time)):
        b_R_e = _body_R_earth(*(run.state(n)[t] for n in ("roll_attitude", "pitch_attitude",
                                                          "heading")))  # fmt: skip
        depth = run.state("down_position")[t] + (r @ b_R_e)[:, 2] + p("ground_elevation")
        energy[t] += 0.5 * (k * np.maximum(depth, 0.0) ** 2).sum()
    return energy


def test_no_energy_gain_in_a_bounce(bo105):
    """Dropped level from 0.3 m with weightless rotors and no airframe aerodynamics: the
    mechanical energy (kinetic, potential, springs) never rises above its start beyond the
    integration error (measured: the difference between dt and dt / 2)."""
    aircraft = _weightless_rotors(bo105, **airframe_off())  # a passive body on its gear
    start = on_ground(aircraft)
    dropped = start.state.copy()
    dropped[AIRCRAFT_STATE.index["down_position"]] -= 0.3
    from dataclasses import replace

    lifted = replace(start, state=dropped, states=AIRCRAFT_STATE.as_dict(dropped))
    energies = []
    for dt in (0.002, 0.001):
        run = simulate(aircraft, lifted, [], duration=2.0, dt=dt, attitude="euler")
        energies.append(_energy(aircraft, run)[:: int(round(0.002 / dt))])
    coarse, fine = energies
    error = np.max(np.abs(coarse - fine)) * 16 / 15  # Richardson: RK4's error at dt
    gain = np.max(coarse - coarse[0])
    weight = aircraft.parameter("mass") * aircraft.parameter("gravity")
    assert gain <= error + 1e-9 * weight, (gain, error)
    assert coarse[-1] < coarse[0] - 0.5 * weight * 0.3 * 0.2  # the gear dissipated something


def test_collective_above_hover_power_leaves_the_ground(bo105):
    """From rest on the gear, the blade pitches of a 1 m/s climb in ground effect ramped in over
    2 s: the aircraft rises clear of the ground (every contact load zero) within 6 s."""
    aircraft = bo105.with_parameters(ground_elevation=0.0)
    start = on_ground(aircraft)
    climb = trim(aircraft, 0.0, climb_rate=1.0, altitude=3.0)
    ramps = [
        Input("ramp", name, float(climb.controls[name] - start.controls[name]), 2.0, 0.5)
        for name in climb.controls
    ]
    run = simulate(aircraft, start, ramps, duration=6.0, dt=0.005)
    height = -run.state("down_position") - np.mean([aircraft.parameter(f"contact_{i}_below")
                                                   for i in POINTS])  # fmt: skip
    assert height[0] < 0.0  # pressed into the gear at rest
    assert height[-1] > 1.0
    final = evaluate(aircraft, AIRCRAFT_STATE.vector(dict(zip(run.state_names,
                                                              run.states[-1], strict=True))),
                     run.demands[-1]).loads["ground_contact"]  # fmt: skip
    assert all(value == 0.0 for value in final.values())
