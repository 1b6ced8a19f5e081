"""Trim and linearisation of an aircraft whose main rotor is individual blades (Level 2,
issue 14): the aircraft-level use of heliflight.periodic (numerical methods only).

**Trim** (``trim_periodic``; ``heliflight.trim(..., model="blade_element")`` calls it): the
condition and unknowns of Level 1's trim (heliflight.trim: roll and pitch attitudes and the
four blade-pitch demands, the body velocities and rates from the condition by the emitted
trim_kinematics) plus the rotor's periodic motion: every non-rigid-body state (blade flap
angles and rates, inflow, tail-rotor inflow, drivetrain, actuators) at psi_R = 0 is an unknown,
integrated over one revolution with the body frozen (RK4 in azimuth). The equations: the time
means over the revolution of the six body accelerations and of every integrated state's
derivative (the latter is periodicity: (x(T) - x(0)) / T) vanish, scaled as Level 1's
(heliflight.trim.residual_scale; flap rates by Omega_0^2). Newton's method with forward
differences (shooting with the monodromy), from the Level 1 trim of the condition, after a few
free revolutions (warm start). The result is a heliflight.trim.TrimResult whose
``model_state`` is on the periodic orbit at psi_R = 0, with the blade motion's harmonics.

**Linearisation** (``linearize_periodic``; heliflight.linearize calls it for such a trim):
A(psi), B(psi) by central differences at M azimuths of the trimmed orbit, the blade states in
multiblade coordinates (heliflight.mbc) and the MBC system averaged over the revolution (the
constant-coefficient approximation), then the rotor, inflow, drivetrain and actuator states
eliminated quasi-statically (heliflight.linearize.reduce_quasi_statically, as Level 1's "full"
reduction), giving the 8-state derivatives of Padfield's tables. Departure: the MBC transform
uses the trim's mean rotor speed Omega_0, so the MBC rates of a rotor-speed perturbation differ
from d/dt of the MBC angles by the constant term L^-1 L' q_0 delta Omega; it is a constant change
of the fast coordinates and leaves the 8-state model and the eigenvalues unchanged.
"""

from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np

from heliflight import mbc
from heliflight.generated.trim import trim_kinematics
from heliflight.layout import CONTROL
from heliflight.model import AIRCRAFT_STATE
from heliflight.model import outputs as model_outputs
from heliflight.periodic import (
    LINEARIZATION_AZIMUTHS,
    STEPS_PER_REVOLUTION,
    Revolution,
    RotorStates,
    averaged_linearization,
    blade_harmonics,
    multiblade_mean,
    periodic_solve,
)
from heliflight.trim import _BODY, TRIM_CONDITION, TrimError, TrimResult, residual_scale
from heliflight.variants import RIGID_BODY_STATES

PERIODIC_TOLERANCE = 1e-9  # on the scaled mean derivatives (Level 1's is 1e-10, exact rows)
WARM_REVOLUTIONS = 5


def is_periodic(model) -> bool:
    """Whether ``model`` (a name of heliflight.variants.MODELS, or a PeriodicModel) has
    individual blades (a rotor_azimuth state: heliflight.variants.PERIODIC)."""
    if isinstance(model, PeriodicModel):
        return True
    from heliflight.variants import PERIODIC

    return model in PERIODIC


@dataclass(frozen=True)
class PeriodicModel:
    """A model with individual blades: its state names and ``bind(aircraft) -> rhs(x, u)``."""

    name: str
    names: tuple
    bind: object


def periodic_model(model) -> PeriodicModel:
    """The PeriodicModel of a registered model name (heliflight.variants: its emitted
    right-hand side and layout), or ``model`` itself if it is one."""
    if isinstance(model, PeriodicModel):
        return model
    from heliflight.variants import model_layout, model_params, model_rhs

    layout, emitted = model_layout(model), model_rhs(model)

    def bind(aircraft):
        from heliflight import blade_element

        if model.startswith(blade_element.MODEL):  # and its Level 1 limit
            blade_element.check_blades(aircraft)  # emitted for a fixed blade count
        params, n = model_params(model, aircraft), len(layout)

        def rhs(x, u):
            out = np.empty(n)
            emitted(x, u, params, out)
            return out

        return rhs

    return PeriodicModel(model, tuple(layout.names), bind)


@dataclass(frozen=True)
class PeriodicTrimResult(TrimResult):
    """A TrimResult of a periodic rotor. ``state`` is the AIRCRAFT_STATE with the flapping
    set to the revolution's mean multiblade coordinates; ``outputs`` are the Level 1 model's
    at that state (the Level 2 model emits no outputs). ``harmonics``: each blade's Fourier
    coefficients over its own azimuth ({blade: {"0", "1c", "1s", "2c", "2s"}} [rad]);
    ``multiblade``: the mean multiblade coordinates [rad]; ``level1``: the Level 1 trim it
    started from."""

    harmonics: dict = field(default_factory=dict)
    multiblade: dict = field(default_factory=dict)
    orbit: Revolution = field(default=None, repr=False)
    steps_per_revolution: int = STEPS_PER_REVOLUTION
    level1: TrimResult = field(default=None, repr=False)

    def summary_line(self) -> str:
        q = {k: np.degrees(v) for k, v in self.multiblade.items()}
        one = {k: np.degrees(v) for k, v in self.harmonics[1].items()}
        return (
            f"periodic trim converged in {self.iterations} Newton iterations (largest scaled "
            f"mean derivative {self.residual_norm:.1e}, {self.steps_per_revolution} RK4 steps "
            f"a revolution); blade 1: beta = {one['0']:.3f} + {one['1c']:.3f} cos psi + "
            f"{one['1s']:.3f} sin psi + {one['2c']:.3f} cos 2psi + {one['2s']:.3f} sin 2psi "
            f"deg; multiblade: " + ", ".join(f"{k} {v:.3f}" for k, v in q.items()) + " deg"
        )


def _scales(aircraft, names):
    omega = aircraft.parameter("nominal_rotor_speed")
    return np.array(
        [
            omega**2
            if n.startswith("blade_flap_rate_")
            else omega
            if n.startswith("blade_flap_")
            else residual_scale(aircraft, n)
            for n in names
        ]
    )


def _start(names, rotor, level1_states, omega):
    """The state at psi_R = 0 from a Level 1 trim: common names copied, each blade's flap
    angle and rate from the Level 1 multiblade coordinates (heliflight.mbc.to_blades)."""
    x = np.array([level1_states.get(n, 0.0) for n in names])
    coordinates = mbc.coordinate_names(rotor.n_blades)
    q = np.array([level1_states.get(c, 0.0) for c in coordinates])
    q_dot = np.array([level1_states.get(c + "_rate", 0.0) for c in coordinates])
    beta, beta_dot = mbc.to_blades(q, 0.0, q_dot, omega)
    x[list(rotor.flap)], x[list(rotor.flap_rate)], x[rotor.azimuth] = beta, beta_dot, 0.0
    return x


def state_at_attitudes(template, where, condition, attitudes):
    """``template`` with the roll and pitch attitudes at its indices ``where`` and the body
    velocities and rates they give at the trim ``condition`` (the emitted trim_kinematics; the
    rigid-body states lead every layout, heliflight.variants)."""
    x = template.copy()
    x[list(where)] = attitudes
    body, jacobian = np.empty(6), np.empty((6, 2))
    trim_kinematics(attitudes[0], attitudes[1], condition, body, jacobian)
    x[_BODY] = body
    return x


def trim_periodic(
    aircraft,
    speed_kt=0.0,
    climb_rate=0.0,
    turn_rate_deg_s=0.0,
    sideslip_deg=0.0,
    altitude=0.0,
    model="blade_element",
    initial=None,
    max_iterations=30,
    verbose=False,
    allow_beyond_travel=False,
    wind=None,
    steps=STEPS_PER_REVOLUTION,
) -> PeriodicTrimResult:
    """The periodic trim (module docstring) of ``model`` (a name or a PeriodicModel) at the
    condition heliflight.trim.trim takes; ``initial``: a previous PeriodicTrimResult of that
    model to start from. Raises TrimError (one line: why) if Newton's method does not
    converge."""
    from heliflight.limits import check_trim
    from heliflight.trim import trim

    periodic = periodic_model(model)  # a bad model name fails before the Level 1 trim
    start = getattr(initial, "level1", None) or initial  # continuation of the Level 1 trim
    level1 = trim(aircraft, speed_kt, climb_rate, turn_rate_deg_s, sideslip_deg, altitude,
                  initial=start, allow_beyond_travel=True, wind=wind)  # fmt: skip
    if level1.wind_parameters:
        aircraft = aircraft.with_parameters(**level1.wind_parameters)
    names, rhs = periodic.names, periodic.bind(aircraft)
    rotor = RotorStates.from_names(names)
    index = {n: i for i, n in enumerate(names)}
    condition = TRIM_CONDITION.vector(level1.condition)
    if initial is not None and getattr(initial, "model", None) == periodic.name:
        template, demand0 = initial.model_state.copy(), initial.demand.copy()
        template[index["down_position"]] = -altitude
    else:
        omega = level1.states["rotor_speed"]
        template, demand0 = _start(names, rotor, level1.states, omega), level1.demand.copy()
    roll, pitch = index["roll_attitude"], index["pitch_attitude"]

    def build(p):
        return state_at_attitudes(template, (roll, pitch), condition, p[:2]), p[2:]

    integrated = [i for i in range(RIGID_BODY_STATES, len(names)) if i != rotor.azimuth]
    equations = list(range(6)) + integrated
    scales = _scales(aircraft, [names[i] for i in equations])
    p0 = np.concatenate([[template[roll], template[pitch]], demand0])
    solution = periodic_solve(
        rhs, build, p0, template[integrated], integrated, rotor.azimuth, equations, scales,
        steps=steps, tolerance=PERIODIC_TOLERANCE, max_iterations=max_iterations,
        warm_revolutions=0 if initial is not None else WARM_REVOLUTIONS,
    )  # fmt: skip
    if verbose:
        print(f"periodic trim: {solution.iterations} iterations, "
              f"residual {solution.residual_norm:.3e}")  # fmt: skip
    if not solution.converged:
        worst = names[equations[int(np.nanargmax(np.abs(solution.residual)))]]
        raise TrimError(
            f"{aircraft.name} periodic trim ({periodic.name}) at {speed_kt} kt did not converge "
            f"after {solution.iterations} iterations: largest scaled mean derivative "
            f"{solution.residual_norm:.3e} (d/dt {worst}), tolerance {PERIODIC_TOLERANCE:g}",
            dict(zip([names[i] for i in equations], map(float, solution.residual), strict=True)),
            dict(zip(names, map(float, solution.state), strict=True)),
        )
    x, demand = solution.state, solution.demand
    multiblade = multiblade_mean(solution.orbit, rotor)
    by_name = dict(zip(names, map(float, x), strict=True))
    full = AIRCRAFT_STATE.vector(
        {n: by_name.get(n, level1.states[n]) for n in AIRCRAFT_STATE.names}
        | {n: v for n, v in multiblade.items() if n in AIRCRAFT_STATE.index}
        | {n + "_rate": 0.0 for n in ("coning", "longitudinal_flapping", "lateral_flapping")}
    )
    result = PeriodicTrimResult(
        condition=level1.condition,
        state=full,
        demand=demand,
        states=by_name | {n: v for n, v in multiblade.items() if n not in by_name},
        controls=CONTROL.as_dict(demand),
        outputs=model_outputs(aircraft, full, demand),
        converged=True,
        iterations=solution.iterations,
        residual_norm=solution.residual_norm,
        model=periodic.name,
        model_state=x,
        wind=level1.wind,
        wind_parameters=level1.wind_parameters,
        ground_velocity=level1.ground_velocity,
        harmonics=blade_harmonics(solution.orbit, rotor),
        multiblade=multiblade,
        orbit=solution.orbit,
        steps_per_revolution=steps,
        level1=level1,
    )
    return check_trim(aircraft, result, allow_beyond_travel)


def linearize_periodic(aircraft, trim_result, model=None, azimuths=LINEARIZATION_AZIMUTHS):
    """The averaged linear model (module docstring) at a PeriodicTrimResult, as a
    heliflight.linearize.Linearization (reduction = the model's name); ``model``: the
    PeriodicModel if it is not a registered name."""
    from heliflight.linearize import linearization_from

    if trim_result.wind_parameters:
        aircraft = aircraft.with_parameters(**trim_result.wind_parameters)
    periodic = periodic_model(model if model is not None else trim_result.model)
    rhs = periodic.bind(aircraft)
    rotor = RotorStates.from_names(periodic.names)
    system = averaged_linearization(
        rhs, trim_result.orbit, trim_result.demand, rotor, periodic.names, azimuths
    )
    if not (np.all(np.isfinite(system.A)) and np.all(np.isfinite(system.B))):
        raise ArithmeticError(f"non-finite averaged Jacobian at the {periodic.name} trim")
    layout = SimpleNamespace(names=system.names, index={n: i for i, n in enumerate(system.names)})
    attitudes = {n: float(trim_result.states[n]) for n in ("pitch_attitude", "roll_attitude")}
    return linearization_from(
        system.A, system.B, layout, attitudes, trim_result.condition, periodic.name
    )
