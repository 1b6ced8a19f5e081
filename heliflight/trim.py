"""Trim of the whole Level 1 aircraft (Padfield Sec. 4.2): Newton iteration on the emitted
equations, with a Jacobian by forward differences of the emitted right-hand side (the default:
a first trim on a fresh machine then compiles the right-hand side alone, about 15 s, instead of
the exact Jacobian too, more than a minute) or the emitted exact one (``jacobian="exact"``).

The unknowns (layout TRIM_UNKNOWN) are the roll and pitch attitudes, the rotor, inflow,
drivetrain and actuator states and the blade-pitch demands; the equations (layout TRIM_EQUATION)
set the derivatives of the body velocities and rates and of those states to zero. The body
velocities and rates follow from the condition and the attitudes (emitted trim_kinematics); the
equations are rows of the emitted right-hand side, and their exact Jacobian is the emitted A
and B combined by the chain rule with the kinematics' Jacobian. Each equation is divided by a
characteristic rate (below) so that one tolerance serves them all.
"""

from dataclasses import dataclass, field

import numpy as np
from numba import njit

from heliflight.errors import InputError
from heliflight.generated.aircraft import aircraft_jacobian, aircraft_rhs
from heliflight.generated.atmosphere import isa
from heliflight.generated.trim import OUTPUT_LABELS, trim_kinematics
from heliflight.layout import CONTROL, Layout
from heliflight.limits import ATTITUDE_LIMIT, check_condition, check_trim
from heliflight.linalg import solve_in_place
from heliflight.model import AIRCRAFT_STATE
from heliflight.model import outputs as model_outputs
from heliflight.units import KNOT
from heliflight.wind import POINTS, WIND, Wind, as_parameters

TRIM_CONDITION = Layout("TRIM_CONDITION")
TRIM_UNKNOWN = Layout("TRIM_UNKNOWN")
TRIM_EQUATION = Layout("TRIM_EQUATION")
TOLERANCE = 1e-10  # on the scaled residuals
_N_STATES = len(TRIM_UNKNOWN) - len(CONTROL)
_STATE_INDEX = np.array([AIRCRAFT_STATE.index[n] for n in TRIM_UNKNOWN.names[:_N_STATES]])
# The states trim_kinematics writes, by the symbols of its emitted output labels.
_BODY = np.array([AIRCRAFT_STATE.symbols.index(s) for s in OUTPUT_LABELS["trim_kinematics.out"]])
_EQUATION_INDEX = np.array([AIRCRAFT_STATE.index[n] for n in TRIM_EQUATION.names])
_ROLL, _PITCH = AIRCRAFT_STATE.index["roll_attitude"], AIRCRAFT_STATE.index["pitch_attitude"]
assert tuple(TRIM_UNKNOWN.names[:2]) == ("roll_attitude", "pitch_attitude")


class TrimError(RuntimeError):
    """A trim that did not converge; the message lists every equation's residual."""

    def __init__(self, message, residuals: dict, iterate: dict):
        super().__init__(message)
        self.residuals = residuals
        self.iterate = iterate


@dataclass(frozen=True)
class TrimResult:
    """A trimmed flight condition. SI units; dicts by word name."""

    condition: dict  # layouts.TRIM_CONDITION
    state: np.ndarray = field(repr=False)  # AIRCRAFT_STATE vector
    demand: np.ndarray = field(repr=False)  # CONTROL vector [rad]
    states: dict
    controls: dict
    outputs: dict  # layouts.AIRCRAFT_OUTPUT at the trim
    converged: bool
    iterations: int
    residual_norm: float  # largest scaled residual
    model: str = "full"  # the model trimmed (heliflight.variants.MODELS)
    model_state: np.ndarray = field(default=None, repr=False)  # in that model's layout
    flags: dict = field(default_factory=dict)  # heliflight.limits.check_trim: travel, power
    # The steady wind of the trim (heliflight.wind.Wind, None: still air), its layouts.WIND
    # values by name (Aircraft.with_parameters), and the ground velocity (north, east, down)
    # [m/s]: the airspeed of ``condition`` is relative to the air, the ground velocity is it
    # plus the wind.
    wind: object = None
    wind_parameters: dict = field(default_factory=dict)
    ground_velocity: dict = field(default_factory=dict)

    @classmethod
    def converged_at(cls, condition, state, demand, outputs, iterations, residual_norm, **extra):
        """A converged trim of the full model: ``condition`` (TRIM_CONDITION vector), ``state``
        (AIRCRAFT_STATE) and ``demand`` (CONTROL) with their named dicts; ``extra`` fields."""
        return cls(
            condition=TRIM_CONDITION.as_dict(condition),
            state=state,
            demand=demand,
            states=AIRCRAFT_STATE.as_dict(state),
            controls=CONTROL.as_dict(demand),
            outputs=outputs,
            converged=True,
            iterations=iterations,
            residual_norm=float(residual_norm),
            model_state=state,
            **extra,
        )


def residual_scale(aircraft, name) -> float:
    """The characteristic rate that makes the trim equation d/dt ``name`` dimensionless: g for
    the translational accelerations, g/R for the angular ones, Omega_0 per rad for flap angles
    and inflow, Omega_0^2 for flap rates, Omega_0 for the rotor speed and governor, hover torque
    over the engine lag for the engine torque, 1/tau_act for the actuators."""
    g, radius = aircraft.parameter("gravity"), aircraft.parameter("rotor_radius")
    omega = aircraft.parameter("nominal_rotor_speed")
    torque = aircraft.parameter("mass") * g * radius / 10.0
    by_group = {
        "forward_velocity": g, "lateral_velocity": g, "vertical_velocity": g,
        "roll_rate": g / radius, "pitch_rate": g / radius, "yaw_rate": g / radius,
        "coning_rate": omega**2, "longitudinal_flapping_rate": omega**2,
        "lateral_flapping_rate": omega**2,
        "engine_torque": torque / aircraft.parameter("engine_time_constant"),
    }  # fmt: skip
    if name in CONTROL.index:  # the actuators carry the names of the blade pitches
        return 1.0 / aircraft.parameter("actuator_time_constant")
    return by_group.get(name, omega)


def residual_scales(aircraft) -> np.ndarray:
    """residual_scale of each TRIM_EQUATION, in order."""
    return np.array([residual_scale(aircraft, n) for n in TRIM_EQUATION.names])


@njit(cache=True)
def _set_body(state, condition):
    """Set the body velocities and rates from the condition and the state's attitudes; returns
    their Jacobian with respect to (roll, pitch) (emitted trim_kinematics)."""
    body, body_jacobian = np.empty(6), np.empty((6, 2))
    trim_kinematics(state[_ROLL], state[_PITCH], condition, body, body_jacobian)
    for k in range(6):
        state[_BODY[k]] = body[k]
    return body_jacobian


@njit(cache=True)
def _scaled_residual(state, demand, condition, params, scales, residual, jacobian):
    """Set the body velocities and rates from the condition, then the scaled trim residual and
    its Jacobian d residual / d TRIM_UNKNOWN (chain rule through the kinematics)."""
    body_jacobian = _set_body(state, condition)
    n = state.shape[0]
    x_dot, a, b = np.empty(n), np.empty((n, n)), np.empty((n, demand.shape[0]))
    aircraft_jacobian(state, demand, params, x_dot, a, b)
    n_states = _STATE_INDEX.shape[0]
    for i in range(residual.shape[0]):
        row = _EQUATION_INDEX[i]
        residual[i] = x_dot[row] / scales[i]
        for j in range(n_states):
            column = _STATE_INDEX[j]
            value = a[row, column]
            if j < 2:  # roll and pitch attitude: also through the body velocities and rates
                for k in range(6):
                    value += a[row, _BODY[k]] * body_jacobian[k, j]
            jacobian[i, j] = value / scales[i]
        for j in range(demand.shape[0]):
            jacobian[i, n_states + j] = b[row, j] / scales[i]
    return np.max(np.abs(residual))


@njit(cache=True)
def _residual_only(state, demand, condition, params, scales, residual, x_dot):
    """Set the body velocities and rates from the condition, then the scaled trim residual."""
    _set_body(state, condition)
    aircraft_rhs(state, demand, params, x_dot)
    for i in range(residual.shape[0]):
        residual[i] = x_dot[_EQUATION_INDEX[i]] / scales[i]
    return np.max(np.abs(residual))


@njit(cache=True)
def _scaled_residual_by_differences(state, demand, condition, params, scales, residual, jacobian):
    """As _scaled_residual, with the Jacobian by forward differences of the right-hand side
    (steps DIFFERENCE_STEP * max(1, |unknown|)): only aircraft_rhs is compiled, not the exact
    Jacobian (a minute of compiling on a fresh machine). Newton's method then converges to the
    same root (the residual is exact), in about as many iterations."""
    x_dot = np.empty(state.shape[0])
    norm = _residual_only(state, demand, condition, params, scales, residual, x_dot)
    n_states = _STATE_INDEX.shape[0]
    moved = np.empty(residual.shape[0])
    for j in range(n_states + demand.shape[0]):
        trial_state, trial_demand = state.copy(), demand.copy()
        if j < n_states:
            value = trial_state[_STATE_INDEX[j]]
            step = DIFFERENCE_STEP * max(1.0, abs(value))
            trial_state[_STATE_INDEX[j]] = value + step
        else:
            value = trial_demand[j - n_states]
            step = DIFFERENCE_STEP * max(1.0, abs(value))
            trial_demand[j - n_states] = value + step
        _residual_only(trial_state, trial_demand, condition, params, scales, moved, x_dot)
        for i in range(residual.shape[0]):
            jacobian[i, j] = (moved[i] - residual[i]) / step
    return norm


DIFFERENCE_STEP = 1e-7  # relative; the Jacobian's error is then about 1e-7 of its size
JACOBIANS = ("differences", "exact")  # of trim(..., jacobian=)


@njit(cache=True)
def _apply(state, demand, state_index, step, fraction):
    n = state_index.shape[0]
    for k in range(n):
        state[state_index[k]] -= fraction * step[k]
    for k in range(demand.shape[0]):
        demand[k] -= fraction * step[n + k]


def _initial_guess(aircraft, condition, altitude, collective=0.2):
    """A hover-like start: momentum-theory inflow for the weight, mid-range blade pitch."""
    omega = aircraft.parameter("nominal_rotor_speed")
    radius = aircraft.parameter("rotor_radius")
    weight = aircraft.parameter("mass") * aircraft.parameter("gravity")
    atmosphere = np.empty(4)
    isa(-altitude, atmosphere)  # (rho, p, T, a) at the condition's altitude
    thrust_coefficient = weight / (atmosphere[0] * (omega * radius) ** 2 * np.pi * radius**2)
    state = AIRCRAFT_STATE.vector(
        down_position=-altitude,
        rotor_speed=omega,
        uniform_inflow=np.sqrt(thrust_coefficient / 2),
        tail_rotor_inflow=0.05,
        coning=0.03,
        collective_pitch=collective,
        tail_rotor_collective=0.1,
    )
    demand = CONTROL.vector(collective_pitch=collective, tail_rotor_collective=0.1)
    return state, demand


def _lever_mid_travel(aircraft) -> float:
    """Blade pitch at the collective lever's mid-travel [rad] (aircraft data): the second start,
    for blades whose pitch reference (the root, r = 0) is far from the first start's 0.2 rad, as
    the UH-60A's -18 deg twist puts it."""
    low = aircraft.parameter("collective_pitch_lever_down")
    return low + aircraft.parameter("collective_pitch_range") / 2


def _plausible(state, converged) -> bool:
    attitude = (state[AIRCRAFT_STATE.index[n]] for n in ("pitch_attitude", "roll_attitude"))
    return converged and all(abs(a) <= ATTITUDE_LIMIT for a in attitude)


def _solve(aircraft, condition, state, demand, max_iterations, verbose, jacobian_kind):
    params, scales = aircraft.params, residual_scales(aircraft)
    n = len(TRIM_EQUATION)
    residual, jacobian = np.empty(n), np.empty((n, n))
    evaluate = _scaled_residual if jacobian_kind == "exact" else _scaled_residual_by_differences
    norm = evaluate(state, demand, condition, params, scales, residual, jacobian)
    for iteration in range(max_iterations):
        if verbose:
            worst = TRIM_EQUATION.names[int(np.argmax(np.abs(residual)))]
            print(f"trim iteration {iteration}: largest scaled residual {norm:.3e} ({worst})")
        if norm < TOLERANCE:
            return iteration, True, norm, residual
        step = residual.copy()
        if not solve_in_place(jacobian.copy(), step):
            return iteration, False, norm, residual
        fraction = 1.0
        for _ in range(12):  # backtracking: accept the first step that reduces the residual
            trial_state, trial_demand = state.copy(), demand.copy()
            _apply(trial_state, trial_demand, _STATE_INDEX, step, fraction)
            trial = evaluate(
                trial_state, trial_demand, condition, params, scales, residual, jacobian
            )
            if np.isfinite(trial) and trial < norm:
                break
            fraction /= 2
        else:
            return iteration, False, norm, residual
        state[:], demand[:], norm = trial_state, trial_demand, trial
    return max_iterations, norm < TOLERANCE, norm, residual


def _in_wind(aircraft, wind, altitude, turn_rate_deg_s):
    """(the aircraft with the steady wind at the trim's altitude in its parameters, that
    layouts.WIND vector); a one-line InputError for what a steady trim cannot hold."""
    if wind is None:
        return aircraft, np.zeros(len(WIND))
    if not isinstance(wind, Wind):
        raise InputError(f"wind: got {wind!r}, expected a heliflight.wind.Wind")
    if not wind.is_steady:
        raise InputError(
            "wind: a trim takes a steady wind only, expected no gusts or turbulence "
            "(simulate takes those)"
        )
    values = wind.steady_at(aircraft, altitude)
    if turn_rate_deg_s != 0.0 and np.any(values != 0.0):
        raise InputError(
            f"turn_rate_deg_s: got {turn_rate_deg_s!r} in a wind, expected 0 (a steady turn in "
            "a wind is not a steady state: the wind turns in body axes)"
        )
    return aircraft.with_parameters(**as_parameters(values)), values


def _ground_velocity(aircraft, state, demand) -> dict:
    """(north, east, down) [m/s]: the trim's position rates (the emitted right-hand side)."""
    x_dot = np.empty(state.shape[0])
    aircraft_rhs(state, demand, aircraft.params, x_dot)
    names = ("north_position", "east_position", "down_position")
    return {n[: -len("_position")]: float(x_dot[AIRCRAFT_STATE.index[n]]) for n in names}


def trim(
    aircraft,
    speed_kt=0.0,
    climb_rate=0.0,
    turn_rate_deg_s=0.0,
    sideslip_deg=0.0,
    altitude=0.0,
    initial=None,
    max_iterations=50,
    verbose=False,
    allow_beyond_travel=False,
    model="full",
    jacobian="differences",
    wind=None,
) -> TrimResult:
    """Trim the aircraft at an airspeed [kt], rate of climb [m/s], turn rate [deg/s], sideslip
    [deg] and altitude [m] (ISA, no wind). ``initial`` is a previous TrimResult to start from
    (sweeps); raises TrimError if the iteration does not converge, or if the trim is beyond the
    control travel (unless ``allow_beyond_travel``: then flagged; heliflight.limits). ``model``
    (default "full") trims a variant instead (heliflight.variants.MODELS, e.g. "padfield", whose
    trim is that of Padfield's tables), from the full model's trim (heliflight.equilibrium); its
    state is then ``model_state``, and ``state`` the AIRCRAFT_STATE with the states it drops
    solved (the flapping) or taken from the full trim. ``jacobian`` (JACOBIANS) is Newton's:
    "differences" (the default: forward differences of the emitted right-hand side, so that a
    first trim on a fresh machine compiles the right-hand side only) or "exact" (the emitted
    Jacobian); both converge to the same root within the tolerance. ``wind`` (a steady
    heliflight.wind.Wind) makes the speed, climb rate and sideslip relative to the air, the
    heading north; the result reports its ground velocity. A model with individual blades
    (heliflight.periodic_trim.is_periodic, e.g. "blade_element") is trimmed to its periodic
    solution from the full model's trim (heliflight.periodic_trim.trim_periodic)."""
    from heliflight.periodic_trim import is_periodic, trim_periodic

    if is_periodic(model):
        return trim_periodic(
            aircraft, speed_kt, climb_rate, turn_rate_deg_s, sideslip_deg, altitude, model=model,
            initial=initial, verbose=verbose, allow_beyond_travel=allow_beyond_travel, wind=wind,
        )  # fmt: skip
    if jacobian not in JACOBIANS:
        raise ValueError(f"jacobian: got {jacobian!r}, expected one of {JACOBIANS}")
    check_condition(speed_kt, climb_rate, turn_rate_deg_s, sideslip_deg, altitude)
    aircraft, wind_values = _in_wind(aircraft, wind, altitude, turn_rate_deg_s)
    speed = speed_kt * KNOT
    if not np.isfinite(speed) or speed < 0:
        raise ValueError(f"speed_kt: got {speed_kt!r}, expected a finite value >= 0")
    if speed == 0.0 and climb_rate != 0.0:  # vertical flight: the airspeed is the climb rate
        speed, path_angle = abs(climb_rate), np.copysign(np.pi / 2, climb_rate)
    elif abs(climb_rate) > speed:
        raise ValueError(
            f"climb_rate: got {climb_rate!r} m/s, expected |climb rate| <= the airspeed "
            f"({speed:.3g} m/s): the flight path is along the airspeed (or speed 0 for "
            "vertical flight)"
        )
    else:
        path_angle = np.arcsin(climb_rate / speed) if speed > 0 else 0.0
    at_cg = wind_values[3 * POINTS.index("fuselage") :][:3]  # the fuselage point is the cg
    condition = TRIM_CONDITION.vector(
        airspeed=speed,
        flight_path_angle=path_angle,
        sideslip=np.radians(sideslip_deg),
        turn_rate=np.radians(turn_rate_deg_s),
        wind_north=at_cg[0],
        wind_east=at_cg[1],
        wind_down=at_cg[2],
    )
    if initial is not None:
        state, demand = initial.state.copy(), initial.demand.copy()
        state[AIRCRAFT_STATE.index["down_position"]] = -altitude
    else:
        state, demand = _initial_guess(aircraft, condition, altitude)
    iterations, converged, norm, residual = _solve(
        aircraft, condition, state, demand, max_iterations, verbose, jacobian
    )
    if initial is None and not _plausible(state, converged):
        # A second start, kept only if it converges to a flyable trim (so the first start's
        # trims are unchanged): the blade pitch at the collective lever's mid-travel.
        second = _initial_guess(aircraft, condition, altitude, _lever_mid_travel(aircraft))
        found = _solve(aircraft, condition, *second, max_iterations, verbose, jacobian)
        if _plausible(second[0], found[1]):
            (state, demand), (iterations, converged, norm, residual) = second, found
    _set_body(state, condition)
    if not converged:
        residuals = dict(zip(TRIM_EQUATION.names, map(float, residual), strict=True))
        iterate = AIRCRAFT_STATE.as_dict(state) | {
            name + "_demand": value for name, value in CONTROL.as_dict(demand).items()
        }
        lines = "\n".join(f"  d/dt {k}: {v:.3e}" for k, v in residuals.items())
        shown = ("pitch_attitude", "roll_attitude", "collective_pitch_demand", "rotor_speed")
        last = ", ".join(f"{k} = {iterate[k]:.4g}" for k in shown)
        from heliflight.limits import vortex_ring_hint

        raise TrimError(
            f"{aircraft.name} trim at {speed_kt} kt did not converge after {iterations} "
            f"iterations (largest scaled residual {norm:.3e}, tolerance {TOLERANCE:g})"
            f"{vortex_ring_hint(aircraft, speed, path_angle, altitude)}; "
            f"last iterate: {last}; scaled residuals:\n{lines}",
            residuals,
            iterate,
        )
    outputs = model_outputs(aircraft, state, demand)
    if outputs["power_required"] > outputs["power_available"]:
        raise TrimError(
            f"{aircraft.name} trim at {speed_kt} kt and {altitude:.0f} m needs "
            f"{outputs['power_required'] / 1e3:.0f} kW, more than the "
            f"{outputs['power_available'] / 1e3:.0f} kW available there (engine_power_available "
            "lapsed with altitude, derivation.powerplant): the condition cannot be flown",
            {},
            AIRCRAFT_STATE.as_dict(state),
        )
    result = TrimResult.converged_at(
        condition,
        state,
        demand,
        outputs,
        iterations,
        norm,
        wind=wind,
        wind_parameters=as_parameters(wind_values) if wind is not None else {},
        ground_velocity=_ground_velocity(aircraft, state, demand),
    )
    if model != "full":
        from heliflight.equilibrium import as_trim_result, trim_variant

        result = as_trim_result(aircraft, result, trim_variant(aircraft, model, result))
    return check_trim(aircraft, result, allow_beyond_travel)


# Two converged trims are on different solution branches when a blade-pitch demand or the roll or
# pitch attitude differs by more than this [rad]: the same root reached from two starts agrees to
# the Newton tolerance (about 1e-8 rad), while the second roots met in the envelope differ by
# degrees (Puma, 190 kt, 9 m/s descent: 10 deg of collective).
BRANCH_TOLERANCE = np.radians(0.1)
_BRANCH_COMPARED = ("roll_attitude", "pitch_attitude")


def second_branch(followed, other) -> dict | None:
    """None if the trims ``followed`` and ``other`` (of one condition) are the same solution
    (BRANCH_TOLERANCE), else a summary of ``other``: the quantity that differs most, by how
    much, and its blade-pitch demands and attitudes [deg]."""
    values = {
        **{name: (followed.controls[name], other.controls[name]) for name in CONTROL.names},
        **{name: (followed.states[name], other.states[name]) for name in _BRANCH_COMPARED},
    }
    name, (a, b) = max(values.items(), key=lambda item: abs(item[1][1] - item[1][0]))
    if not abs(b - a) > BRANCH_TOLERANCE:
        return None
    return {
        "largest_difference": name,
        "difference_deg": float(np.degrees(b - a)),
        "followed_deg": float(np.degrees(a)),
        "other_deg": {key: float(np.degrees(pair[1])) for key, pair in values.items()},
    }


def _check_second_branch(aircraft, speed, point, condition):
    """``point`` (continued from its neighbour) with flags["second_branch"]: the trim from the
    default initial guess when it converges to another solution (second_branch; a solution
    beyond the control travel counts, and its controls beyond travel are listed), else None."""
    from dataclasses import replace

    try:
        other = trim(aircraft, speed, initial=None, **{**condition, "allow_beyond_travel": True})
    except (TrimError, ValueError):
        other = None  # no second solution from that start
    found = None if other is None else second_branch(point, other)
    if found is not None:
        found["beyond_travel_percent"] = dict(other.flags["beyond_travel"])
    return replace(point, flags={**point.flags, "second_branch": found})


def trim_sweep(
    aircraft, speeds_kt, progress=False, failures=None, branches=True, **condition
) -> list[TrimResult]:
    """Trims at increasing speeds, each starting from the previous one's converged solution
    (continuation along one solution branch), with a progress bar on stderr when ``progress``.
    With ``branches`` every point after the first is also trimmed from the default initial
    guess; if that converges to a materially different solution (second_branch,
    BRANCH_TOLERANCE) the continued trim is kept and the other summarised in its
    flags["second_branch"] (else None). With a list ``failures``, a point that fails is
    appended to it as (speed_kt, error) and skipped (the next starts from the last good one);
    else it raises."""
    results, previous = [], None
    if progress:
        from tqdm import tqdm

        speeds_kt = tqdm(list(speeds_kt), desc=f"{aircraft.name} trim", unit="point")
    for speed in speeds_kt:
        try:
            point = trim(aircraft, speed, initial=previous, **condition)
        except (TrimError, ValueError) as error:
            if failures is None:
                raise
            failures.append((speed, error))
            continue
        if branches and previous is not None:
            point = _check_second_branch(aircraft, speed, point, condition)
        previous = point
        results.append(previous)
    return results
