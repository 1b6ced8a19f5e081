"""The trim of a variant (a model other than the full one), found from the full model's trim.

The full model trims with its exact emitted Jacobian (heliflight.trim). A variant has the same
trim condition and unknowns, less the states it drops: the roll and pitch attitudes, its own
non-rigid-body states (inflow, drivetrain, actuators, ...) and the blade-pitch demands, with the
body velocities and rates set from the condition (emitted trim_kinematics) and the derivatives
of the body velocities and rates and of its own states set to zero. Newton's method from the
full model's trim, with a central-difference Jacobian (heliflight.variants.jacobians), and the
same scaled tolerance as the full trim.
"""

from dataclasses import dataclass, field, replace

import numpy as np

from heliflight.generated.aircraft import aircraft_quasi_steady_flap
from heliflight.generated.trim import OUTPUT_LABELS, trim_kinematics
from heliflight.layout import CONTROL
from heliflight.model import AIRCRAFT_STATE
from heliflight.model import outputs as model_outputs
from heliflight.trim import TOLERANCE, TRIM_CONDITION, TrimError, residual_scale
from heliflight.variants import (
    RIGID_BODY_STATES,
    jacobians,
    model_layout,
    model_params,
    model_rhs,
)

_ATTITUDES = ("roll_attitude", "pitch_attitude")


@dataclass(frozen=True)
class VariantTrim:
    """A variant's trim: ``state`` in the variant's layout, ``demand`` in CONTROL order [rad]."""

    model: str
    state: np.ndarray = field(repr=False)
    demand: np.ndarray = field(repr=False)
    states: dict
    residual_norm: float
    iterations: int


def _set_body(layout, state, condition):
    body, body_jacobian = np.empty(6), np.empty((6, 2))
    index = layout.index
    trim_kinematics(state[index["roll_attitude"]], state[index["pitch_attitude"]], condition,
                    body, body_jacobian)  # fmt: skip
    for k, symbol in enumerate(OUTPUT_LABELS["trim_kinematics.out"]):
        state[layout.symbols.index(symbol)] = body[k]
    return body_jacobian


def _equations(aircraft, layout):
    """The rows a trim sets to zero (body accelerations, the model's own states) and their
    scales (heliflight.trim.residual_scale)."""
    equations = list(range(6)) + list(range(RIGID_BODY_STATES, len(layout)))
    return equations, np.array([residual_scale(aircraft, layout.names[k]) for k in equations])


def at_rest(aircraft, model, state, demand, tolerance=TOLERANCE) -> bool:
    """Whether ``model``'s trim equations hold at ``state`` and ``demand`` (scaled residuals)."""
    layout = model_layout(model)
    equations, scales = _equations(aircraft, layout)
    x_dot = np.empty(len(layout))
    model_rhs(model)(state, demand, model_params(model, aircraft), x_dot)
    return bool(np.max(np.abs(x_dot[equations] / scales)) < tolerance)


def trim_variant(aircraft, model, full_trim, max_iterations=20) -> VariantTrim:
    """The variant ``model``'s trim at the condition of ``full_trim`` (heliflight.trim.TrimResult),
    starting from it. Raises TrimError if Newton's method does not converge."""
    layout = model_layout(model)
    rhs, n = model_rhs(model), len(layout)
    params = model_params(model, aircraft)
    index = layout.index
    own = list(range(RIGID_BODY_STATES, n))
    unknowns = [index[a] for a in _ATTITUDES] + own
    equations, scales = _equations(aircraft, layout)
    condition = TRIM_CONDITION.vector(full_trim.condition)
    state = np.array([full_trim.states.get(name, 0.0) for name in layout.names])
    demand = full_trim.demand.copy()
    x_dot = np.empty(n)

    def residual(state, demand):
        _set_body(layout, state, condition)
        rhs(state, demand, params, x_dot)
        return x_dot[equations] / scales

    r = residual(state, demand)
    for iteration in range(max_iterations):
        norm = float(np.max(np.abs(r)))
        if norm < TOLERANCE:
            return VariantTrim(model, state, demand, layout.as_dict(state), norm, iteration)
        body_jacobian = _set_body(layout, state, condition)
        a, b = jacobians(aircraft, model, state, demand)
        # The attitudes act directly and through the body velocities and rates.
        a_att = a[:, unknowns[:2]] + a[:, :6] @ body_jacobian
        jacobian = np.hstack([a_att, a[:, own], b])[equations] / scales[:, None]
        step = np.linalg.solve(jacobian, r)
        fraction = 1.0
        for _ in range(12):
            trial_state, trial_demand = state.copy(), demand.copy()
            trial_state[unknowns] -= fraction * step[: len(unknowns)]
            trial_demand -= fraction * step[len(unknowns) :]
            trial = residual(trial_state, trial_demand)
            if np.all(np.isfinite(trial)) and np.max(np.abs(trial)) < norm:
                break
            fraction /= 2
        else:
            break
        state, demand, r = trial_state, trial_demand, trial
    worst = layout.names[equations[int(np.argmax(np.abs(r)))]]
    raise TrimError(
        f"{aircraft.name}: the {model!r} model's trim did not converge from the full model's "
        f"(largest scaled residual {np.max(np.abs(r)):.3e} in d/dt {worst}, tolerance "
        f"{TOLERANCE:g})",
        dict(zip((layout.names[k] for k in equations), map(float, r), strict=True)),
        layout.as_dict(state),
    )


_FLAP = ("coning", "longitudinal_flapping", "lateral_flapping")
_FLAP_RATES = ("coning_rate", "longitudinal_flapping_rate", "lateral_flapping_rate")


def full_state(model, state, demand, params, base) -> np.ndarray:
    """The AIRCRAFT_STATE of a variant's ``state``: its own entries copied, the quasi-steady
    flapping solved where the variant has no flap states (aircraft_quasi_steady_flap, the same
    flap stages for the quasi_steady_flap and padfield variants), flap rates zero, the rest from
    ``base`` (the full model's trim)."""
    layout = model_layout(model)
    full = base.copy()
    for name in layout.names:
        if name in AIRCRAFT_STATE.index:
            full[AIRCRAFT_STATE.index[name]] = state[layout.index[name]]
    if "coning" not in layout.index:
        flap = np.empty(3)
        aircraft_quasi_steady_flap(state, demand, params, flap)
        for name, value in zip(_FLAP, flap, strict=True):
            full[AIRCRAFT_STATE.index[name]] = value
        for name in _FLAP_RATES:
            full[AIRCRAFT_STATE.index[name]] = 0.0
    return full


def as_trim_result(aircraft, full_trim, settled: VariantTrim):
    """A heliflight.trim.TrimResult of a variant's trim (outputs from the full model's output
    functions at its full_state, as for simulated variants)."""
    state = full_state(settled.model, settled.state, settled.demand, aircraft.params,
                       full_trim.state)  # fmt: skip
    return replace(
        full_trim,
        state=state,
        demand=settled.demand,
        states=AIRCRAFT_STATE.as_dict(state),
        controls=CONTROL.as_dict(settled.demand),
        outputs=model_outputs(aircraft, state, settled.demand),
        iterations=full_trim.iterations + settled.iterations,
        residual_norm=settled.residual_norm,
        model=settled.model,
        model_state=settled.state,
    )
