"""Time simulation of the whole aircraft (Padfield Ch. 5): fixed-step RK4 inside numba, one
emitted loop per emitted right-hand side (generated/integrators.py), so that each compiled loop
is cached. ``model`` chooses the right-hand side (MODELS): the full model or one of its variants
(fixed rotor speed, quasi-steady flap, static inflow, lead-lag).

A run starts from a trim and superposes pilot inputs (heliflight.inputs) on the trim's
blade-pitch demands. It stops, and reports where in one line, if the state becomes non-finite or
leaves the model's physical range: flap angles beyond FLAP_LIMIT, rotor speed outside
ROTOR_SPEED_RANGE of nominal, the altitude outside ALTITUDE_FLOOR to ALTITUDE_CEILING, body rates
beyond RATE_LIMIT or velocities beyond VELOCITY_LIMIT; nothing returns silent NaNs. A run has at
most heliflight.limits.MAX_SAMPLES steps (its memory bound).

Attitude: a model with a quaternion form (heliflight.variants.quaternion_form; the full model)
is integrated with its attitude as a quaternion by default (``attitude="quaternion"``,
derivation/quaternion.py), so that every attitude is representable; the run starts from the
quaternion of the trim's Euler angles and reports Euler angles as states (heliflight.attitude)
and the quaternion in SimulationResult.quaternion. With ``attitude="euler"`` (and for the
variants, which have no quaternion form) the Euler angles are integrated, and the run also stops
when |pitch| or |roll| exceeds heliflight.limits.ATTITUDE_LIMIT (85 deg: Euler angles are
singular at 90 deg).
"""

from dataclasses import dataclass, field

import numpy as np
from numba import njit

from heliflight import attitude as _attitude
from heliflight import limits
from heliflight.errors import InputError
from heliflight.generated.aircraft import (
    aircraft_outputs,
    aircraft_quasi_steady_flap,
    aircraft_rhs,
    aircraft_static_inflow,
)
from heliflight.generated.integrators import RK4, check_state
from heliflight.inputs import PILOT
from heliflight.layout import CONTROL
from heliflight.model import (
    AIRCRAFT_OUTPUT,
    AIRCRAFT_STATE,
    STATIC_INFLOW_OUTPUT,
    STATIC_INFLOW_RESIDUALS,
    STATIC_INFLOW_TOLERANCE,
    static_inflow_unconverged,
)
from heliflight.variants import (
    MODELS,
    PERIODIC,
    model_layout,
    model_params,
    model_rhs,
    quaternion_form,
    rhs_layout,
)
from heliflight.wind import WIND, WIND_FIRST, Wind, as_parameters

FLAP_LIMIT = np.radians(30.0)  # beyond this the small-angle rotor model is meaningless
ROTOR_SPEED_RANGE = (0.5, 1.3)  # fraction of nominal
_FLAP_NAMES = ("coning", "longitudinal_flapping", "lateral_flapping")
_FLAP = np.array([AIRCRAFT_STATE.index[n] for n in _FLAP_NAMES])
_OMEGA = AIRCRAFT_STATE.index["rotor_speed"]


class SimulationDiverged(ArithmeticError):
    """The state left the model's range; the message (one line) names the time, the first
    variable, its value and the bound; ``state`` holds the whole state there (a dict)."""

    def __init__(self, message, state=None):
        super().__init__(message)
        self.state = state or {}


def _bounds(layout) -> list:
    """(index, low, high, text) of the bounds checked after each chunk of steps (limits)."""
    attitude = limits.ATTITUDE_LIMIT
    table = [
        ("pitch_attitude", -attitude, attitude, "+/-85 deg (Euler angles, singular at 90 deg)"),
        ("roll_attitude", -attitude, attitude, "+/-85 deg (Euler angles, singular at 90 deg)"),
        ("down_position", -limits.ALTITUDE_CEILING, -limits.ALTITUDE_FLOOR,
         f"an altitude of {limits.ALTITUDE_FLOOR:g} to {limits.ALTITUDE_CEILING:g} m"),
    ]  # fmt: skip
    for name in ("roll_rate", "pitch_rate", "yaw_rate"):
        rate = limits.RATE_LIMIT
        table.append((name, -rate, rate, f"+/-{rate:g} rad/s"))
    for name in ("forward_velocity", "lateral_velocity", "vertical_velocity"):
        speed = limits.VELOCITY_LIMIT
        table.append((name, -speed, speed, f"+/-{speed:g} m/s"))
    return [(layout.index[n], lo, hi, text) for n, lo, hi, text in table if n in layout.index]


def _first_out_of_bounds(block, bounds):
    """(row, bound) of the first row of ``block`` beyond one of ``bounds``, else (None, None)."""
    first, which = None, None
    for bound in bounds:
        column = block[:, bound[0]]
        bad = np.flatnonzero((column < bound[1]) | (column > bound[2]))
        if bad.size and (first is None or bad[0] < first):
            first, which = int(bad[0]), bound
    return first, which


@dataclass(frozen=True)
class SimulationResult:
    """Time histories, SI. ``states`` is (n_times, n_states) in the order of ``state_names`` (the
    model's layout; AIRCRAFT_STATE for the full model), ``demands`` (n_times, 4) in CONTROL
    order, ``outputs`` (n_times, n_outputs) in AIRCRAFT_OUTPUT order."""

    time: np.ndarray
    states: np.ndarray = field(repr=False)
    demands: np.ndarray = field(repr=False)
    outputs: np.ndarray = field(repr=False)
    state_names: tuple = AIRCRAFT_STATE.names
    control_names: tuple = CONTROL.names
    output_names: tuple = AIRCRAFT_OUTPUT.names

    model: str = "full"
    events: tuple = ()  # heliflight.events.Event objects of the run
    # (n_times, 4) attitude quaternion (layouts.QUATERNION) of a run integrated with it, else None
    quaternion: np.ndarray | None = field(default=None, repr=False)
    # (n_times, 12) the wind (layouts.WIND, heliflight.wind.WIND names) of a run in a wind, at
    # each step's start, else None
    wind: np.ndarray | None = field(default=None, repr=False)

    @property
    def vortex_ring(self) -> np.ndarray:
        """(n_times,) True where the main rotor is in the vortex-ring region
        (heliflight.limits.vortex_ring_of_rotor, from the outputs)."""
        return limits.vortex_ring_of_rotor(
            self.output("thrust_coefficient"),
            self.output("forward_velocity_ratio"),
            self.output("lateral_velocity_ratio"),
            self.output("normal_velocity_ratio"),
        )

    def vortex_ring_note(self) -> str:
        """One line about the time spent in the vortex-ring region, or "" if none."""
        inside = self.vortex_ring
        if not inside.any():
            return ""
        first = self.time[int(np.argmax(inside))]
        spent = float(np.count_nonzero(inside)) * (self.time[1] - self.time[0])
        return (
            f"vortex-ring state: the main rotor was in the vortex-ring region for {spent:.3g} s "
            f"(from t = {first:.3g} s); the inflow there is an empirical fit of measured data "
            "(derivation.vortex_ring), and the real flow is unsteady"
        )

    def state(self, name: str) -> np.ndarray:
        if name not in self.state_names:
            raise KeyError(f"{name!r} is not a state of the {self.model!r} model")
        return self.states[:, self.state_names.index(name)]

    def output(self, name: str) -> np.ndarray:
        return self.outputs[:, AIRCRAFT_OUTPUT.index[name]]

    def demand(self, name: str) -> np.ndarray:
        return self.demands[:, CONTROL.index[name]]


@njit(cache=True)
def _outputs(states, demands, params, winds, wind_first, out):
    p, m = params.copy(), winds.shape[1]
    for i in range(states.shape[0]):
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_outputs(states[i], demands[3 * i], p, out[i])


def _gearing(aircraft) -> np.ndarray:
    """d(blade-pitch demand) / d(pilot control), from the emitted gearing (which is linear)."""
    from heliflight.generated.controls import blade_pitch_from_pilot

    n = len(PILOT)
    zero, moved = np.empty(len(CONTROL)), np.empty(len(CONTROL))
    blade_pitch_from_pilot(np.zeros(n), aircraft.params, zero)
    columns = []
    for k in range(n):
        blade_pitch_from_pilot(np.eye(n)[k], aircraft.params, moved)
        columns.append(moved - zero)
    return np.array(columns).T


def _run_in_chunks(
    rhs_name, x0, demands, params, winds, dt, states, checks, progress, bounds=(), t0=0.0
):
    """RK4 on the emitted right-hand side ``rhs_name`` from ``t0`` s over ``states``, in chunks of
    CHUNK_STEPS so that a progress bar can advance; after each chunk its states are checked
    against ``bounds`` (_bounds). Returns (steps done, offending index or -1, the bound or
    None)."""
    loop = RK4[rhs_name]
    n = states.shape[0] - 1
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=round(n * dt, 6), desc="simulate", unit="s")
    start, x = 0, x0
    try:
        while start < n:
            stop = min(n, start + CHUNK_STEPS)
            chunk = states[start : stop + 1]
            try:
                rows = slice(3 * start, 3 * stop + 1)
                done, bad = loop(
                    x, demands[rows], params, winds[rows], WIND_FIRST, dt, chunk, *checks
                )
            except ZeroDivisionError:  # a denominator of the model reached zero mid-step
                written = np.flatnonzero(np.any(chunk != 0.0, axis=1))
                last = start + (int(written[-1]) if written.size else 0)
                raise SimulationDiverged(
                    f"simulation stopped at t = {t0 + last * dt:.4g} s: the model divided by zero "
                    "in the next step (the state left the model's range; try a smaller dt)"
                ) from None
            row, bound = _first_out_of_bounds(states[start : start + done + 1], bounds)
            if row is not None:
                return start + row, bound[0], bound
            if bad >= 0:
                return start + done, bad, None
            if bar is not None:
                bar.update(round((stop - start) * dt, 6))
            x, start = states[stop].copy(), stop
    finally:
        if bar is not None:
            bar.close()
    return n, -1, None


CHUNK_STEPS = 2000


def initial_state(aircraft, model, trim_result, tolerance=1e-10, iterations=20) -> np.ndarray:
    """The model's state at a trim of the full model: the common entries copied, and the
    model's own entries (the lag) found by Newton's method (finite-difference Jacobian) so that
    their derivatives vanish with everything else held."""
    layout = model_layout(model)
    if model in PERIODIC and getattr(trim_result, "model", None) == model:
        return trim_result.model_state.copy()  # its periodic trim: on the orbit at psi_R = 0
    if model in PERIODIC:  # individual blades: on the trim's multiblade flapping
        from heliflight.blade_element import start_state

        return start_state(aircraft, trim_result.state)
    base = AIRCRAFT_STATE.as_dict(trim_result.state)
    x = np.array([base.get(n, 0.0) for n in layout.names])
    own = [layout.index[n] for n in layout.names if n not in base]
    if not own:
        return x
    from heliflight.newton import newton

    rhs, x_dot = model_rhs(model), np.empty(len(layout))

    def rows(z):
        y = x.copy()
        y[own] = z
        rhs(y, trim_result.demand, aircraft.params, x_dot)
        return x_dot[own].copy()

    z, residual, norm = newton(rows, x[own], tolerance, iterations)
    x[own] = z
    if norm < tolerance:
        return x
    names = [layout.names[k] for k in own]
    raise SimulationDiverged(
        f"initial state of the {model!r} model: {names} did not settle at the trim "
        f"(derivatives {dict(zip(names, residual, strict=True))})"
    )


def starting_point(aircraft, model, trim_result, tolerance=1e-9):
    """(state, blade-pitch demand) at which a run of ``model`` starts: the given state
    (initial_state), unless it is a trim of the full model at which ``model`` is not at rest;
    then the model's own trim found from it (heliflight.equilibrium.trim_variant; e.g. the
    padfield variant, whose inflow harmonics and flapping differ)."""
    from heliflight.equilibrium import at_rest, trim_variant

    x0, demand = initial_state(aircraft, model, trim_result), trim_result.demand
    if model in PERIODIC:
        return x0, demand  # a periodic model is never at rest: run from the Level 1 trim
    if model == "full" or at_rest(aircraft, model, x0, demand, tolerance):
        return x0, demand
    if not at_rest(aircraft, "full", trim_result.state, demand, tolerance):
        return x0, demand  # a perturbed start: run from it as given
    settled = trim_variant(aircraft, model, trim_result)
    return settled.state, settled.demand


def _held_rotor_speed(aircraft, layout, states, demands, winds, dt, full):
    """A model without the rotor speed runs at Omega_0 (the fixed-speed variant)."""
    full[:, _OMEGA] = aircraft.parameter("nominal_rotor_speed")


def _solved_static_inflow(aircraft, layout, states, demands, winds, dt, full):
    """A model without the inflow states solves it (aircraft_static_inflow); raises
    SimulationDiverged where the solution did not converge."""
    solved = np.empty((states.shape[0], len(STATIC_INFLOW_OUTPUT)))
    _static_inflow_run(states, demands, aircraft.params, winds, WIND_FIRST, solved)
    bad = static_inflow_unconverged(solved)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise SimulationDiverged(
            f"at t = {i * dt:.4g} s the static inflow did not converge (residuals "
            f"{solved[i, STATIC_INFLOW_RESIDUALS]}, tolerance {STATIC_INFLOW_TOLERANCE:g}); "
            f"state {layout.as_dict(states[i])}"
        )
    for name in STATIC_INFLOW_OUTPUT.names:
        if name in AIRCRAFT_STATE.index:  # the inflow, not its residuals
            full[:, AIRCRAFT_STATE.index[name]] = solved[:, STATIC_INFLOW_OUTPUT.index[name]]


def _solved_quasi_steady_flap(aircraft, layout, states, demands, winds, dt, full):
    """A model without the flap states has quasi-steady flapping (aircraft_quasi_steady_flap:
    the same flap stages in the quasi_steady_flap and padfield variants), flap rates zero."""
    flap = np.empty((states.shape[0], 3))
    _quasi_steady_flap_run(states, demands, aircraft.params, winds, WIND_FIRST, flap)
    full[:, _FLAP] = flap
    for name in ("coning_rate", "longitudinal_flapping_rate", "lateral_flapping_rate"):
        full[:, AIRCRAFT_STATE.index[name]] = 0.0


# What the outputs need of the states a model drops, by the states dropped (declared once, not
# by model name): (states whose absence calls for it, the recovery).
_INFLOW_NAMES = tuple(n for n in STATIC_INFLOW_OUTPUT.names if n in AIRCRAFT_STATE.index)
_RECOVERIES = (
    (("rotor_speed",), _held_rotor_speed),
    (_INFLOW_NAMES, _solved_static_inflow),
    (_FLAP_NAMES, _solved_quasi_steady_flap),
)
assert all(name in AIRCRAFT_STATE.index for names, _ in _RECOVERIES for name in names)


def _full_states(aircraft, model, states, demands, winds, dt, trim_result) -> np.ndarray:
    """AIRCRAFT_STATE rows for the outputs: the model's states, with what it does not carry
    solved or held (_RECOVERIES; the engine and governor, which no output depends on, at the
    trim)."""
    layout = model_layout(model)
    if tuple(layout.names) == tuple(AIRCRAFT_STATE.names):
        return states
    full = np.tile(trim_result.state, (states.shape[0], 1))
    for name in layout.names:
        if name in AIRCRAFT_STATE.index:
            full[:, AIRCRAFT_STATE.index[name]] = states[:, layout.index[name]]
    for names, recover in _RECOVERIES:
        if not any(name in layout.index for name in names):
            recover(aircraft, layout, states, demands, winds, dt, full)
    return full


@njit(cache=True)
def _static_inflow_run(states, demands, params, winds, wind_first, out):
    p, m = params.copy(), winds.shape[1]
    for i in range(states.shape[0]):
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_static_inflow(states[i], demands[3 * i], p, out[i])


@njit(cache=True)
def _quasi_steady_flap_run(states, demands, params, winds, wind_first, out):
    p, m = params.copy(), winds.shape[1]
    for i in range(states.shape[0]):
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_quasi_steady_flap(states[i], demands[3 * i], p, out[i])


def input_column(gearing, source) -> np.ndarray:
    """The blade-pitch demands [rad] per unit of an input: its channel's column of the
    gearing for a pilot control (the gearing is linear: d theta = G d eta), else a unit vector
    on its blade-pitch channel."""
    if source.on_pilot_control:
        return gearing[:, PILOT.index[source.channel]]
    return np.eye(len(CONTROL))[:, CONTROL.index[source.channel]]


def stage_times(n, dt) -> np.ndarray:
    """The times of the RK4 stages of n steps: 3 n + 1 values, each step's start, middle and
    end, then the end of the run. The start is taken just after the step's first instant and the
    end just before its last (by SWITCH_GUARD steps), so that an input switching at a step
    boundary, up to rounding of the times, acts from that step on and no step straddles the
    switch (RK4 keeps its order; tests/test_simulate.py)."""
    starts, guard = np.arange(n + 1) * dt, SWITCH_GUARD * dt
    times = np.empty(3 * n + 1)
    times[0::3] = starts + guard
    times[1::3] = starts[:-1] + dt / 2
    times[2::3] = starts[1:] - guard
    return times


def _stage_samples(source, n, dt) -> np.ndarray:
    """An input at the RK4 stages of n steps (stage_times)."""
    return source.at(stage_times(n, dt))


SWITCH_GUARD = 1e-6  # fraction of a step: far above the rounding of n dt, far below a step


def check_steps(duration, dt) -> int:
    """The number of RK4 steps of a run, or InputError: duration and dt finite and positive, the
    duration a whole number of steps (at least one), at most limits.MAX_SAMPLES steps."""
    for name, value in (("duration", duration), ("dt", dt)):
        if isinstance(value, bool) or not isinstance(value, int | float | np.floating):
            raise InputError(f"{name}: got {value!r}, expected a finite number > 0 [s]")
        if not (np.isfinite(value) and value > 0):
            raise InputError(f"{name}: got {value!r}, expected a finite number > 0 [s]")
    steps = duration / dt
    if steps > limits.MAX_SAMPLES:
        raise InputError(
            f"duration {duration:g} s with dt {dt:g} s is {steps:.4g} steps, more than the "
            f"limit of {limits.MAX_SAMPLES} (memory); use a larger dt or a shorter run"
        )
    n = int(round(steps))
    if n < 1 or abs(steps - n) > 1e-6 * max(1.0, steps):
        raise InputError(
            f"duration {duration:g} s is not a whole number of steps of dt {dt:g} s "
            f"({steps:.6g}); expected a duration of at least one step that dt divides"
        )
    return n


def _wind_samples(aircraft, initial, wind, n, dt) -> np.ndarray:
    """(3 n + 1, 12) layouts.WIND at the RK4 stages: ``wind`` (or the trim's) along the start's
    flight path (its airspeed, the track of its air-relative velocity, its altitude)."""
    wind = getattr(initial, "wind", None) if wind is None else wind
    if wind is None:
        return np.zeros((3 * n + 1, len(WIND)))
    if not isinstance(wind, Wind):
        raise InputError(f"wind: got {wind!r}, expected a heliflight.wind.Wind")
    condition = initial.condition
    heading = initial.states["heading"]
    track = heading - condition.get("sideslip", 0.0)  # beta: heading minus track
    airspeed = condition.get("airspeed", 0.0)
    altitude = -initial.states["down_position"]
    times = stage_times(n, dt)
    return wind.samples(aircraft, times, airspeed, track, altitude, step=dt / 2)


def integrated(model, attitude):
    """(name of the emitted right-hand side a run integrates, its layout, whether it is a
    quaternion form) for ``model`` and ``attitude`` (None: the quaternion where there is one)."""
    form = quaternion_form(model)
    if attitude not in (None, "quaternion", "euler"):
        raise ValueError(f"attitude: got {attitude!r}, expected 'quaternion' or 'euler'")
    if attitude == "quaternion" and form is None:
        raise ValueError(
            f"attitude: got 'quaternion', but the {model!r} model has no quaternion form "
            "(heliflight.variants.quaternion_form); expected 'euler'"
        )
    if form is None or attitude == "euler":
        return MODELS[model], model_layout(model), False
    return form, rhs_layout(form), True


def simulate(
    aircraft,
    initial,
    inputs=(),
    duration=10.0,
    dt=0.005,
    progress=False,
    model="full",
    attitude=None,
    wind=None,
    events=(),
) -> SimulationResult:
    """Simulate from a trim (heliflight.trim.TrimResult, of the full model) for ``duration`` s
    with step ``dt`` s; ``inputs`` are heliflight.inputs.Input objects added to the trim's
    blade-pitch demands; ``progress`` shows a progress bar on stderr; ``model`` is one of MODELS
    (its state starts from the trim, heliflight.simulate.initial_state); ``attitude``
    "quaternion" or "euler" (default: the quaternion where the model has a quaternion form,
    module docstring); ``wind`` a heliflight.wind.Wind (default: the trim's, ``initial.wind``,
    still air if none), sampled at the RK4 stages along the start's flight path; ``events``
    are heliflight.events.Event objects (failures, jams, runaways) applied during the run.
    States are reported in the model's layout (Euler angles)."""
    from heliflight.events import apply_demand_events, parameter_segments

    layout = model_layout(model)
    rhs_name, run_layout, by_quaternion = integrated(model, attitude)
    n = check_steps(duration, dt)
    for source in inputs:
        source.check_run(duration, dt)
    for event in events:
        event.check_run(duration)
    winds = _wind_samples(aircraft, initial, wind, n, dt)
    aircraft = aircraft.with_parameters(**as_parameters(winds[0]))  # the start's wind
    x0, start_demand = starting_point(aircraft, model, initial)
    demands = np.tile(start_demand, (3 * n + 1, 1))  # RK4 stages (generated/integrators.py)
    gearing = _gearing(aircraft)
    for source in inputs:
        demands += np.outer(_stage_samples(source, n, dt), input_column(gearing, source))
    apply_demand_events(events, demands, stage_times(n, dt))
    start = x0
    if by_quaternion:
        x0 = _attitude.quaternion_state(layout, run_layout, x0)
    states = np.zeros((n + 1, len(run_layout)))
    omega = aircraft.parameter("nominal_rotor_speed")
    flap = [run_layout.index[n] for n in _FLAP_NAMES if n in run_layout.index]
    if model in PERIODIC:  # and each blade's own flap angle (the layout's rotor states)
        from heliflight.periodic import RotorStates

        flap += RotorStates.from_names(run_layout.names).flap
    checks = (np.array(flap, dtype=np.int64), run_layout.index.get("rotor_speed", -1))
    checks += (ROTOR_SPEED_RANGE[0] * omega, ROTOR_SPEED_RANGE[1] * omega, FLAP_LIMIT)
    segments = parameter_segments(aircraft, events, n, dt)
    x = x0
    for first, last, params in segments:  # split at the parameter events (failures)
        done, bad, bound = _run_in_chunks(
            rhs_name, x, demands[3 * first : 3 * last + 1], model_params(model, aircraft, params),
            winds[3 * first : 3 * last + 1], dt, states[first : last + 1], checks, progress,
            _bounds(run_layout), first * dt,
        )  # fmt: skip
        done += first
        if bad >= 0:
            break
        x = states[last].copy()
    quaternions = None
    if by_quaternion:
        reached = states[: done + 1]
        euler, quaternions = _attitude.euler_states(run_layout, layout, reached, start)
    if bad >= 0:
        stopped = run_layout.as_dict(states[done])
        if by_quaternion:
            stopped |= layout.as_dict(euler[done])
        name = run_layout.names[bad]
        value = states[done, bad]
        if bound is not None:
            shown = f"{np.degrees(value):.4g} deg" if name.endswith("attitude") else f"{value:.4g}"
            if name == "down_position":
                name, shown = "altitude", f"{-value:.4g} m"
            expected = f"beyond the bound {bound[3]}"
        else:
            shown, expected = repr(float(value)), "outside the model's range"
        raise SimulationDiverged(
            f"simulation stopped at t = {done * dt:.4g} s: {name} = {shown} is {expected}",
            stopped,
        )
    if by_quaternion:
        states = euler
    outputs = np.empty((n + 1, len(AIRCRAFT_OUTPUT)))
    full = _full_states(aircraft, model, states, demands, winds, dt, initial)
    for first, last, params in segments:  # each sample's outputs with its parameters
        stop = last + 1 if last == n else last
        _outputs(
            full[first:stop], demands[3 * first : 3 * stop + 1], params,
            winds[3 * first : 3 * stop + 1], WIND_FIRST, outputs[first:stop],
        )  # fmt: skip
    return SimulationResult(
        np.arange(n + 1) * dt,
        states,
        demands[::3].copy(),
        outputs,
        layout.names,
        model=model,
        events=tuple(events),
        quaternion=quaternions,
        wind=winds[::3].copy() if np.any(winds) else None,
    )


# Dormand-Prince 5(4) coefficients (Dormand and Prince 1980; Hairer, Norsett and Wanner, Solving
# Ordinary Differential Equations I, Table 5.2): the numerical method, not physics.
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.array(
    [
        [0, 0, 0, 0, 0, 0],
        [1 / 5, 0, 0, 0, 0, 0],
        [3 / 40, 9 / 40, 0, 0, 0, 0],
        [44 / 45, -56 / 15, 32 / 9, 0, 0, 0],
        [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0],
        [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0],
        [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
    ]
)
_B5 = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0])
_B4 = np.array([5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])


@njit(cache=True)
def dopri54(x0, demand, params, t_end, rtol, atol, h0, max_steps, flap, omega_index, limits):
    """Adaptive Dormand-Prince 5(4) with a constant demand, from t = 0 to t_end: returns
    (x at t_end, steps taken, offending index or -1, time reached). limits = (omega low,
    omega high, flap limit)."""
    n = x0.shape[0]
    k = np.empty((7, n))
    x, stage, x5 = x0.copy(), np.empty(n), np.empty(n)
    t, h = 0.0, h0
    steps = 0
    aircraft_rhs(x, demand, params, k[0])
    while t < t_end and steps < max_steps:
        h = min(h, t_end - t)
        for s in range(1, 7):
            for j in range(n):
                total = 0.0
                for m in range(s):
                    total += _A[s, m] * k[m, j]
                stage[j] = x[j] + h * total
            aircraft_rhs(stage, demand, params, k[s])
        error = 0.0
        for j in range(n):
            high, low = 0.0, 0.0
            for m in range(7):
                high += _B5[m] * k[m, j]
                low += _B4[m] * k[m, j]
            x5[j] = x[j] + h * high
            scale = atol + rtol * max(abs(x[j]), abs(x5[j]))
            error = max(error, abs(h * (high - low)) / scale)
        if not np.isfinite(error):
            return x, steps, 0, t
        if error <= 1.0:
            t += h
            x[:] = x5
            k[0] = k[6]  # first same as last
            steps += 1
            bad = check_state(x, flap, omega_index, limits[0], limits[1], limits[2])
            if bad >= 0:
                return x, steps, bad, t
        h *= min(5.0, max(0.2, 0.9 * (1.0 / max(error, 1e-10)) ** 0.2))
    return x, steps, -1, t


def simulate_adaptive(aircraft, initial, duration, rtol=1e-8, atol=1e-10, max_steps=10_000_000):
    """The state at ``duration`` s from a trim with its demands held, by adaptive
    Dormand-Prince 5(4) inside numba (for accuracy studies; simulate() is the fixed-step RK4)."""
    omega = aircraft.parameter("nominal_rotor_speed")
    limits = np.array([ROTOR_SPEED_RANGE[0] * omega, ROTOR_SPEED_RANGE[1] * omega, FLAP_LIMIT])
    x, steps, bad, reached = dopri54(
        initial.state.astype(float), initial.demand.astype(float), aircraft.params,
        float(duration), rtol, atol, 1e-3, max_steps, _FLAP, _OMEGA, limits,
    )  # fmt: skip
    if bad >= 0:
        name = AIRCRAFT_STATE.names[bad]
        raise SimulationDiverged(
            f"simulation stopped at t = {reached:.4g} s: {name} = {x[bad]!r} is outside the "
            f"model's range; state {AIRCRAFT_STATE.as_dict(x)}"
        )
    if reached < duration:
        raise SimulationDiverged(
            f"adaptive integration reached only t = {reached:.4g} s in {steps} steps"
        )
    return x, steps
