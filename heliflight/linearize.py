"""Linearisation, stability and control derivatives and modes (Padfield Secs. 4.3-4.4).

The full-order A and B come from the emitted exact Jacobian (heliflight.generated.aircraft:
aircraft_jacobian). The 8-state rigid-body model of Padfield's Appendix 4B tables,
x = [u, w, q, theta, v, p, phi, r], u = [theta0, theta1s, theta1c, theta0T] (rad), eliminates
the rotor, inflow, drivetrain and actuator states quasi-statically (a Schur complement, not a
truncation): with s the rigid-body and f the fast states,
    A_8 = A_ss - A_sf A_ff^-1 A_fs,  B_8 = B_s - A_sf A_ff^-1 B_f.
Heading and Earth position do not enter (the density's change with height is dropped). The rows
are the state derivatives, so force rows are per unit mass, the Ixz coupling is solved, and
gravity and kinematic terms are included, as in the book's tables.
"""

from dataclasses import dataclass, field

import numpy as np

from heliflight.equilibrium import trim_variant
from heliflight.generated.aircraft import aircraft_jacobian
from heliflight.layout import CONTROL
from heliflight.model import AIRCRAFT_STATE
from heliflight.modes import HOVER_SPEED, Mode, mode, name_modes  # noqa: F401 (re-exported)
from heliflight.reductions import DEFAULT_REDUCTION, REDUCTIONS
from heliflight.variants import MODELS, RIGID_BODY_STATES, jacobians, model_layout

RIGID_BODY = (
    "forward_velocity",
    "vertical_velocity",
    "pitch_rate",
    "pitch_attitude",
    "lateral_velocity",
    "roll_rate",
    "roll_attitude",
    "yaw_rate",
)
DROPPED = ("heading", "north_position", "east_position", "down_position")
# Padfield's names for the rows (state derivatives) and columns of the 8-state model.
ROW_NAMES = ("X", "Z", "M", "thdot", "Y", "L", "phidot", "N")
COLUMN_NAMES = ("u", "w", "q", "theta", "v", "p", "phi", "r")
CONTROL_NAMES = ("th0", "th1s", "th1c", "th0T")


@dataclass(frozen=True)
class Linearization:
    """Linear model at a trim. A and B are the 8-state model (SI, rad); full_A and full_B the
    model with every AIRCRAFT_STATE except heading and position."""

    states: tuple
    controls: tuple
    A: np.ndarray
    B: np.ndarray
    full_states: tuple
    full_A: np.ndarray = field(repr=False)
    full_B: np.ndarray = field(repr=False)
    eigenvalues: np.ndarray = field(repr=False)
    modes: tuple = ()
    derivatives: dict = field(default_factory=dict, repr=False)  # "X_u", "M_th1s", ...
    reduction: str = "padfield"  # REDUCTIONS
    trim_attitudes: dict = field(default_factory=dict)  # of the linearised model's trim [rad]
    # Outputs that are not states (heliflight.linear_systems.OUTPUTS): name -> (C row, D row),
    # for the 8-state model and the full order.
    output_rows: dict = field(default_factory=dict, repr=False)
    full_output_rows: dict = field(default_factory=dict, repr=False)

    def to_statespace(self, order="8"):
        """python-control StateSpace, named (heliflight.linear_systems.to_statespace)."""
        from heliflight.linear_systems import to_statespace

        return to_statespace(self, order)

    def as_dict(self) -> dict:
        return {
            "states": list(self.states),
            "controls": list(self.controls),
            "reduction": self.reduction,
            "A": self.A.tolist(),
            "B": self.B.tolist(),
            "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
            "modes": [
                {
                    "name": m.name,
                    "eigenvalue": [m.eigenvalue.real, m.eigenvalue.imag],
                    "damping": m.damping,
                    "frequency": m.frequency,
                }
                for m in self.modes
            ],
        }


def full_jacobians(aircraft, state, demand):
    """Exact A = df/dx and B = df/du of the whole aircraft at a state and demand."""
    n = len(AIRCRAFT_STATE)
    x_dot, a, b = np.empty(n), np.empty((n, n)), np.empty((n, len(CONTROL)))
    aircraft_jacobian(state, demand, aircraft.params, x_dot, a, b)
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        raise ArithmeticError(f"non-finite Jacobian at state {AIRCRAFT_STATE.as_dict(state)}")
    return a, b


def reduce_quasi_statically(a, b, slow, fast):
    """Eliminate the fast states with their derivatives set to zero (Schur complement)."""
    a_ff = a[np.ix_(fast, fast)]
    coupling = a[np.ix_(slow, fast)] @ np.linalg.solve(
        a_ff, np.hstack([a[np.ix_(fast, slow)], b[fast]])
    )
    n = len(slow)
    return a[np.ix_(slow, slow)] - coupling[:, :n], b[slow] - coupling[:, n:]


def reduce_output(a, b, c, d, slow, fast):
    """An output y = c x + d u with the fast states eliminated as in reduce_quasi_statically:
    (c_s - c_f A_ff^-1 A_fs, d - c_f A_ff^-1 B_f)."""
    gain = np.linalg.solve(a[np.ix_(fast, fast)].T, c[fast]).T  # c_f A_ff^-1
    return c[slow] - gain @ a[np.ix_(fast, slow)], d - gain @ b[fast]


def _output_rows(a, b, layout, slow, fast, kept):
    """{name: (C row, D row)} of heliflight.linear_systems.OUTPUTS, reduced and at full order:
    the rows of the state derivative of the heading and of the Earth position."""
    from heliflight.linear_systems import OUTPUTS

    reduced, full = {}, {}
    for name, (state, sign, _unit) in OUTPUTS.items():
        c, d = sign * a[layout.index[state]], sign * b[layout.index[state]]
        reduced[name] = reduce_output(a, b, c, d, slow, fast)
        full[name] = (c[kept], d)
    return reduced, full


def linearize(aircraft, trim_result, reduction=DEFAULT_REDUCTION) -> Linearization:
    """The linear model about a trim (heliflight.trim.TrimResult).

    ``reduction`` (REDUCTIONS) chooses what the 8-state model assumes of the rotor and inflow:
    "padfield" (the default: the assumptions behind Padfield's 8-state derivatives, so that the
    derivatives compare with the book's tables and figures) or "full" (the full model's
    quasi-steady elimination: flap dynamics with the hub's angular acceleration, Pitt-Peters
    harmonics forced by the hub moments). Any other model name (heliflight.variants.MODELS,
    e.g. "lag") linearises that variant with its own states eliminated. A variant is trimmed
    first from the given trim unless that is already its own; its Jacobian is by central
    differences (heliflight.variants.jacobians), the full model's exact. ``full_A`` and
    ``full_B`` are the chosen model's, over its states less heading and position.
    docs/validation.md compares both reductions with Padfield's tables. A trim in a steady
    wind is linearised in that wind (``trim_result.wind_parameters``). A model with individual
    blades (heliflight.periodic_trim.is_periodic, e.g. "blade_element") needs its own periodic
    trim (heliflight.trim(..., model=)) and is linearised averaged over a revolution in
    multiblade coordinates (heliflight.periodic_trim.linearize_periodic)."""
    from heliflight.periodic_trim import is_periodic

    if is_periodic(reduction):
        if getattr(trim_result, "model", None) != reduction:
            raise ValueError(
                f"reduction {reduction!r} needs a periodic trim of that model "
                f"(heliflight.trim(..., model={reduction!r})), got one of {trim_result.model!r}"
            )
        from heliflight.periodic_trim import linearize_periodic

        return linearize_periodic(aircraft, trim_result)
    if getattr(trim_result, "wind_parameters", None):
        aircraft = aircraft.with_parameters(**trim_result.wind_parameters)
    if reduction not in REDUCTIONS and reduction not in MODELS:
        raise ValueError(
            f"reduction: got {reduction!r}, expected one of {sorted(REDUCTIONS)} or a model "
            f"name {sorted(MODELS)}"
        )
    model = reduction  # the reductions are named after the models they linearise
    if model == "full":
        if trim_result.model != "full":
            raise ValueError(
                f"reduction 'full' needs a trim of the full model, got one of {trim_result.model!r}"
            )
        layout, state = AIRCRAFT_STATE, trim_result.state
        a, b = full_jacobians(aircraft, state, trim_result.demand)
    else:
        if trim_result.model == model:
            state, demand = trim_result.model_state, trim_result.demand
        else:
            settled = trim_variant(aircraft, model, trim_result)
            state, demand = settled.state, settled.demand
        layout = model_layout(model)
        a, b = jacobians(aircraft, model, state, demand)
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            raise ArithmeticError(f"non-finite Jacobian at state {layout.as_dict(state)}")
    attitudes = {n: float(state[layout.index[n]]) for n in ("pitch_attitude", "roll_attitude")}
    return linearization_from(a, b, layout, attitudes, trim_result.condition, reduction)


def linearization_from(a, b, layout, attitudes, condition, reduction) -> Linearization:
    """The Linearization of a model's A and B over ``layout`` (its names and index, the rigid
    body first) at a trim with ``attitudes`` (pitch_attitude, roll_attitude [rad]) and
    ``condition`` (TrimResult.condition): the 8-state model by reduce_quasi_statically, its
    modes and derivatives."""
    index = layout.index
    slow = [index[n] for n in RIGID_BODY]
    fast = list(range(RIGID_BODY_STATES, len(layout.names)))
    a8, b8 = reduce_quasi_statically(a, b, slow, fast)
    kept = [i for i, n in enumerate(layout.names) if n not in DROPPED]
    output_rows, full_output_rows = _output_rows(a, b, layout, slow, fast, kept)
    eigenvalues, vectors = np.linalg.eig(a8)
    order = np.argsort(-np.abs(eigenvalues))
    modes = [mode(eigenvalues[k], vectors[:, k]) for k in order if eigenvalues[k].imag >= 0]
    modes = name_modes(modes, condition["airspeed"])
    derivatives = {
        f"{row}_{column}": float(a8[i, j])
        for i, row in enumerate(ROW_NAMES)
        for j, column in enumerate(COLUMN_NAMES)
    } | {
        f"{row}_{column}": float(b8[i, j])
        for i, row in enumerate(ROW_NAMES)
        for j, column in enumerate(CONTROL_NAMES)
    }
    return Linearization(
        states=RIGID_BODY,
        controls=CONTROL.names,
        A=a8,
        B=b8,
        full_states=tuple(layout.names[i] for i in kept),
        full_A=a[np.ix_(kept, kept)],
        full_B=b[kept],
        eigenvalues=eigenvalues[order],
        modes=modes,
        derivatives=derivatives,
        reduction=reduction,
        trim_attitudes=attitudes,
        output_rows=output_rows,
        full_output_rows=full_output_rows,
    )
