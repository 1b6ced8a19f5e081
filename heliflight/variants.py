"""The emitted right-hand sides by model name, and what the runtime needs to know of each.

``MODELS`` maps a model name ("full", "padfield", "quasi_steady_flap", ...) to its emitted
right-hand side in heliflight.generated.aircraft; the state layout of each comes from the
generator's table (generated/integrators.py LAYOUTS), never from the runtime.

A right-hand side that integrates the attitude as a quaternion (generated/integrators.py
QUATERNION_FORMS, derivation/quaternion.py) is not a model of its own: it is the attitude form
in which a model is simulated (``quaternion_form``), with the same physics and trim.
"""

import numpy as np

from heliflight.generated import aircraft as _emitted
from heliflight.generated.integrators import LAYOUTS, QUATERNION_FORMS
from heliflight.layout import Layout

MODELS = {name.removeprefix("aircraft_rhs_") if name != "aircraft_rhs" else "full": name
          for name in LAYOUTS if name not in QUATERNION_FORMS}  # fmt: skip
_QUATERNION_OF = {euler: name for name, euler in QUATERNION_FORMS.items()}
# Models with individual blades at their azimuths (blade_element): periodic, never at rest.
PERIODIC = frozenset(
    m for m, rhs in MODELS.items() if "rotor_azimuth" in Layout(LAYOUTS[rhs]).index
)
RIGID_BODY_STATES = 12  # u v w p q r phi theta psi x_E y_E z_E lead every layout


def model_layout(model: str) -> Layout:
    """The state layout of a model (MODELS)."""
    if model not in MODELS:
        raise ValueError(f"model: got {model!r}, expected one of {sorted(MODELS)}")
    return Layout(LAYOUTS[MODELS[model]])


def model_params(model: str, aircraft, params=None) -> np.ndarray:
    """The params argument of a model's right-hand side: ``params`` (default aircraft.params),
    and for the blade-element rotors their section data and span stations after them
    (heliflight.blade_element.model_params)."""
    model_layout(model)  # a known model
    params = aircraft.params if params is None else params
    if MODELS[model].startswith("aircraft_rhs_blade_element"):
        from heliflight.blade_element import model_params as with_sections

        return with_sections(aircraft, params)
    return params


def quaternion_form(model: str) -> str | None:
    """The emitted right-hand side that integrates ``model`` with a quaternion attitude, or
    None if the model has none (it is then simulated in Euler angles)."""
    model_layout(model)
    return _QUATERNION_OF.get(MODELS[model])


def rhs_layout(rhs_name: str) -> Layout:
    """The state layout of an emitted right-hand side, by its name (e.g. a quaternion form)."""
    return Layout(LAYOUTS[rhs_name])


def model_rhs(model: str):
    """The emitted right-hand side rhs(state, demand, params, x_dot) of a model."""
    model_layout(model)
    return getattr(_emitted, MODELS[model])


def jacobians(aircraft, model, state, demand, columns=None, relative_step=1e-6):
    """A = df/dx[:, columns] and B = df/du of a model by central differences (for the variants,
    which have no emitted Jacobian; the full model's exact one is linearize.full_jacobians).
    Steps are relative_step * max(1, |x|): truncation error of order step^2."""
    layout = model_layout(model)
    rhs, n = model_rhs(model), len(layout)
    columns = range(n) if columns is None else columns
    plus, minus = np.empty(n), np.empty(n)
    params = model_params(model, aircraft)  # one copy, not two a column

    def column(vector, k, other):
        step = relative_step * max(1.0, abs(vector[k]))
        up, down = vector.copy(), vector.copy()
        up[k] += step
        down[k] -= step
        if other is None:
            rhs(up, demand, params, plus)
            rhs(down, demand, params, minus)
        else:
            rhs(state, up, params, plus)
            rhs(state, down, params, minus)
        return (plus - minus) / (2 * step)

    a = np.column_stack([column(state, k, None) for k in columns])
    b = np.column_stack([column(demand, k, True) for k in range(len(demand))])
    return a, b
