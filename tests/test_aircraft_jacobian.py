"""The compiled aircraft_jacobian against fourth-order central differences of the compiled
aircraft_rhs (checked against sympy in tests/test_emitted_vs_sympy.py), for the three aircraft
away from trim: the JIT pass's check of the Jacobian (its sympy check runs in the nojit pass)."""

import numpy as np
import pytest

from heliflight import load_aircraft
from heliflight.generated.aircraft import aircraft_jacobian, aircraft_rhs
from heliflight.layout import CONTROL
from heliflight.model import AIRCRAFT_STATE
from heliflight.trim import trim
from tests.conftest import central_difference


def _rhs(params, state, demand):
    out = np.empty(len(state))
    aircraft_rhs(state, demand, params, out)
    return out


def _differences(params, x, u):
    def column(vector, j, evaluate):
        h = 1e-6 * max(1.0, abs(vector[j]))  # small: the cross-flow drag v |v| has a kink at 0
        unit = np.zeros_like(vector)
        unit[j] = 1.0
        return central_difference(lambda t: evaluate(vector + t * unit), 0.0, h)

    a = np.column_stack([column(x, j, lambda s: _rhs(params, s, u)) for j in range(len(x))])
    b = np.column_stack([column(u, j, lambda v: _rhs(params, x, v)) for j in range(len(u))])
    return a, b


@pytest.mark.parametrize(("name", "speed_kt"), [("bo105", 120.0), ("lynx", 30.0), ("puma", 90.0)])
def test_the_compiled_jacobian_is_the_derivative_of_the_compiled_rhs(name, speed_kt, rng):
    """At a trim moved off it in every state and control (sideslip and yaw rate clear of the
    cross-flow kink at v = 0): every entry within 1e-6 of its column's largest entry, 1e-6 of
    itself and the differences' roundoff."""
    aircraft = load_aircraft(name)
    base = trim(aircraft, speed_kt)
    x = base.state + rng.normal(scale=0.02, size=base.state.shape) * (np.abs(base.state) + 0.1)
    x[AIRCRAFT_STATE.index["lateral_velocity"]] = 3.0
    x[AIRCRAFT_STATE.index["yaw_rate"]] = 0.2
    u = base.demand + rng.normal(scale=0.02, size=len(CONTROL))
    n = len(x)
    x_dot, a, b = np.empty(n), np.empty((n, n)), np.empty((n, len(u)))
    aircraft_jacobian(x, u, aircraft.params, x_dot, a, b)
    assert x_dot == pytest.approx(_rhs(aircraft.params, x, u), rel=1e-12, abs=1e-12)
    a_fd, b_fd = _differences(aircraft.params, x, u)
    row = np.abs(x_dot)[:, None] + 1.0
    for label, got, expected, at in (("A", a, a_fd, x), ("B", b, b_fd, u)):
        # the differences' roundoff: ~eps |x_dot_i| / h_j, h_j = 1e-6 max(1, |x_j|)
        roundoff = 1e4 * np.finfo(float).eps * row / (1e-6 * np.maximum(1.0, np.abs(at)))
        scale = np.max(np.abs(expected), axis=0)  # per column: one unit of that input
        excess = np.abs(got - expected) - (1e-6 * scale + 1e-6 * np.abs(expected) + roundoff)
        assert np.all(excess <= 0), (name, label, np.argwhere(excess > 0))
