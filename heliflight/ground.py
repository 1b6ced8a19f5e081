"""An initial condition at rest on the ground: the static equilibrium of the aircraft on its gear
(derivation/ground_contact.py) at the aircraft's ground elevation.

The body velocities and rates are zero, the position (0, 0) and the heading given; the unknowns
are the height (down position), the roll and pitch attitudes and the rotor, inflow, drivetrain
and actuator states; the equations set the vertical, roll and pitch accelerations and those
states' derivatives to zero (the trim's equations and scales, heliflight.trim), with the
blade-pitch demands given (default: the lever down, stick and pedals centred, through the
aircraft's gearing). Solved by Newton's method (heliflight.newton).

The forward and lateral accelerations are left out, and the yaw acceleration unless the pedals
are balanced (the default: the tail-rotor collective is then an unknown and the yaw
acceleration an equation): at rest the regularised friction is zero
(derivation/ground_contact.py), so a horizontal force of the turning rotors (the shaft tilt,
the tail rotor's thrust) is met only once the gear creeps, at about V_c F / (mu N). Their values
are reported in ``flags["unbalanced"]``.
"""

import numpy as np

from heliflight.errors import InputError
from heliflight.generated.aircraft import aircraft_rhs
from heliflight.generated.controls import blade_pitch_from_pilot
from heliflight.inputs import PILOT
from heliflight.layout import CONTROL
from heliflight.limits import ALTITUDE_CEILING, ALTITUDE_FLOOR
from heliflight.model import AIRCRAFT_STATE
from heliflight.model import outputs as model_outputs
from heliflight.newton import newton
from heliflight.trim import (
    TOLERANCE,
    TRIM_CONDITION,
    TRIM_EQUATION,
    TRIM_UNKNOWN,
    TrimError,
    TrimResult,
    residual_scale,
)

_OWN = [n for n in TRIM_UNKNOWN.names[2 : len(TRIM_UNKNOWN) - len(CONTROL)]]
UNKNOWNS = ["down_position", "roll_attitude", "pitch_attitude", *_OWN]
EQUATIONS = ["vertical_velocity", "roll_rate", "pitch_rate", *TRIM_EQUATION.names[6:]]
UNBALANCED = ("forward_velocity", "lateral_velocity", "yaw_rate")  # yaw: without the pedals
CONTACTS = 4  # derivation/ground_contact.py N_CONTACT


def _check_ground(aircraft) -> float:
    elevation = aircraft.parameter("ground_elevation")
    if not ALTITUDE_FLOOR <= elevation <= ALTITUDE_CEILING:
        raise InputError(
            f"ground_elevation: got {elevation:g} m, expected {ALTITUDE_FLOOR:g} to "
            f"{ALTITUDE_CEILING:g} m for a start on the ground (the aircraft's default is far "
            "below: no ground; set it with Aircraft.with_parameters(ground_elevation=...))"
        )
    return elevation


def parked_demand(aircraft) -> np.ndarray:
    """The blade-pitch demands [rad] with the lever down and the stick and pedals centred."""
    demand = np.empty(len(CONTROL))
    blade_pitch_from_pilot(np.zeros(len(PILOT)), aircraft.params, demand)
    return demand


def on_ground(
    aircraft, heading_deg=0.0, demand=None, balance_pedals=True, max_iterations=60
) -> TrimResult:
    """The aircraft at rest on its gear (module docstring), as a TrimResult to start a run from
    (heliflight.simulate.simulate); ``demand`` [rad] in CONTROL order (default parked_demand).
    With ``balance_pedals`` the tail-rotor collective is an unknown too, set so that the yaw
    acceleration vanishes (a pilot holding the heading). flags: "on_ground" True and
    "unbalanced" {acceleration name: value [m/s^2 or rad/s^2]}."""
    elevation = _check_ground(aircraft)
    demand = parked_demand(aircraft) if demand is None else np.asarray(demand, float).copy()
    if demand.shape != (len(CONTROL),) or not np.all(np.isfinite(demand)):
        raise InputError(f"demand: got {demand!r}, expected {len(CONTROL)} finite blade pitches")
    below = np.mean([aircraft.parameter(f"contact_{i}_below") for i in range(1, CONTACTS + 1)])
    stiffness = sum(aircraft.parameter(f"contact_{i}_stiffness") for i in range(1, CONTACTS + 1))
    weight = aircraft.parameter("mass") * aircraft.parameter("gravity")
    radius = aircraft.parameter("rotor_radius")
    omega = aircraft.parameter("nominal_rotor_speed")
    state = AIRCRAFT_STATE.vector(
        heading=np.radians(heading_deg),
        down_position=-elevation - below + weight / stiffness,
        rotor_speed=omega,
        uniform_inflow=0.01,
        tail_rotor_inflow=0.01,
    )
    for name in CONTROL.names:  # the actuators at their demands
        state[AIRCRAFT_STATE.index[name]] = demand[CONTROL.index[name]]
    equations = [*EQUATIONS, "yaw_rate"] if balance_pedals else EQUATIONS
    index = np.array([AIRCRAFT_STATE.index[n] for n in UNKNOWNS])
    rows = np.array([AIRCRAFT_STATE.index[n] for n in equations])
    scales = np.array([residual_scale(aircraft, n) for n in equations])
    scales[0] = aircraft.parameter("gravity")
    scales[1:3] = aircraft.parameter("gravity") / radius
    params, x_dot = aircraft.params, np.empty(len(AIRCRAFT_STATE))
    pedal = CONTROL.index["tail_rotor_collective"]

    def residual(z):
        s = state.copy()
        s[index] = z[: index.size]
        if balance_pedals:
            demand[pedal] = z[-1]
        aircraft_rhs(s, demand, params, x_dot)
        return x_dot[rows] / scales

    z0 = state[index] if not balance_pedals else np.append(state[index], demand[pedal])
    z, r, norm = newton(residual, z0, TOLERANCE, max_iterations)
    residual(z)  # leaves the demand at the solution
    if not norm < TOLERANCE:
        raise TrimError(
            f"{aircraft.name} on the ground: the static equilibrium on the gear did not "
            f"converge (largest scaled residual {norm:.3e}, tolerance {TOLERANCE:g})",
            dict(zip(equations, map(float, r), strict=True)),
            {},
        )
    state[index] = z[: index.size]
    aircraft_rhs(state, demand, params, x_dot)
    unbalanced = {n: float(x_dot[AIRCRAFT_STATE.index[n]]) for n in UNBALANCED}
    return TrimResult.converged_at(
        np.zeros(len(TRIM_CONDITION)),
        state,
        demand,
        model_outputs(aircraft, state, demand),
        0,
        norm,
        flags={"on_ground": True, "unbalanced": unbalanced},
    )
