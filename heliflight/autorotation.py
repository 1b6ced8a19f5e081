"""Trim in autorotation: the engines failed (engine_power_fraction 0, derivation/powerplant.py),
steady flight at a given airspeed with the collective given.

Unknowns: the rate of descent (the flight-path angle) and the rotor speed, with the attitudes,
flap, inflow, engine torque and actuator states and the cyclic and pedal demands; the
collective demand is given (the pilot's lever), the governor's integral is left out (with the
engines failed it multiplies zero, and its own equation, Omega = Omega_0, cannot hold). The
equations are those of heliflight.trim without the governor's, scaled the same way, solved by
Newton's method with a forward-difference Jacobian of the emitted right-hand side. The other
choice (the rotor speed given, the collective unknown) is not offered.
"""

import numpy as np

from heliflight.errors import InputError
from heliflight.generated.aircraft import aircraft_rhs
from heliflight.layout import CONTROL
from heliflight.limits import check_condition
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
    _set_body,
    residual_scales,
    trim,
)
from heliflight.units import KNOT

_LEFT_OUT = "governor_integral"
_STATES = [n for n in TRIM_UNKNOWN.names[: len(TRIM_UNKNOWN) - len(CONTROL)] if n != _LEFT_OUT]
_STATE_INDEX = np.array([AIRCRAFT_STATE.index[n] for n in _STATES])
_DEMANDS = np.array([CONTROL.index[n] for n in CONTROL.names if n != "collective_pitch"])
_EQUATIONS = [n for n in TRIM_EQUATION.names if n != _LEFT_OUT]
_ROWS = np.array([AIRCRAFT_STATE.index[n] for n in _EQUATIONS])
_PATH = TRIM_CONDITION.index["flight_path_angle"]


def failed(aircraft):
    """The aircraft with its engines failed (engine_power_fraction 0)."""
    return aircraft.with_parameters(engine_power_fraction=0.0)


def trim_autorotation(
    aircraft,
    speed_kt,
    collective,
    altitude=0.0,
    turn_rate_deg_s=0.0,
    initial=None,
    max_iterations=60,
) -> TrimResult:
    """Steady autorotation at ``speed_kt`` [kt] airspeed with the collective demand
    ``collective`` [rad]: returns a TrimResult of the failed aircraft whose condition holds the
    flight-path angle and whose outputs hold the power (about zero: the rotors' torques
    balance). ``climb_rate`` (negative: descent) is added to its outputs [m/s]. Raises
    TrimError if Newton's method does not converge."""
    check_condition(speed_kt, 0.0, turn_rate_deg_s, 0.0, altitude)
    if not (isinstance(collective, int | float) and np.isfinite(collective)):
        raise InputError(f"collective: got {collective!r}, expected a finite blade pitch [rad]")
    speed = speed_kt * KNOT
    if not speed > 0:
        raise InputError(f"speed_kt: got {speed_kt!r}, expected > 0 (forward autorotation)")
    plane = failed(aircraft)
    params, scales = (
        plane.params,
        residual_scales(aircraft)[[TRIM_EQUATION.index[n] for n in _EQUATIONS]],
    )
    start = initial or trim(aircraft, speed_kt, altitude=altitude, allow_beyond_travel=True)
    state, demand = start.state.copy(), start.demand.copy()
    demand[CONTROL.index["collective_pitch"]] = collective
    state[AIRCRAFT_STATE.index["engine_torque"]] = 0.0
    state[AIRCRAFT_STATE.index["down_position"]] = -altitude
    condition = TRIM_CONDITION.vector(
        airspeed=speed, flight_path_angle=-0.15, turn_rate=np.radians(turn_rate_deg_s)
    )
    if initial is not None:
        condition[_PATH] = initial.condition["flight_path_angle"]
    x_dot = np.empty(len(AIRCRAFT_STATE))

    def unpack(z):
        s, d, c = state.copy(), demand.copy(), condition.copy()
        s[_STATE_INDEX] = z[: len(_STATE_INDEX)]
        d[_DEMANDS] = z[len(_STATE_INDEX) : -1]
        c[_PATH] = z[-1]
        _set_body(s, c)
        return s, d, c

    def residual(z):
        s, d, c = unpack(z)
        aircraft_rhs(s, d, params, x_dot)
        return x_dot[_ROWS] / scales

    z = np.concatenate([state[_STATE_INDEX], demand[_DEMANDS], [condition[_PATH]]])
    z, r, norm = newton(residual, z, TOLERANCE, max_iterations)
    if not norm < TOLERANCE:
        residuals = dict(zip(_EQUATIONS, map(float, r), strict=True))
        raise TrimError(
            f"{aircraft.name} autorotation trim at {speed_kt} kt and collective "
            f"{np.degrees(collective):.3g} deg did not converge (largest scaled residual "
            f"{norm:.3e}, tolerance {TOLERANCE:g})",
            residuals,
            {},
        )
    s, d, c = unpack(z)
    outputs = model_outputs(plane, s, d)
    outputs["climb_rate"] = float(speed * np.sin(c[_PATH]))
    return TrimResult.converged_at(
        c,
        s,
        d,
        outputs,
        0,
        norm,
        flags={"power_state": "autorotation", "engine_power_fraction": 0.0},
    )
