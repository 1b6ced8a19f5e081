"""Multiblade coordinates (heliflight.mbc) against their definitions: round trips, a known
blade motion, and the rates' Omega terms by differentiating a known motion."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from heliflight import mbc

angles = st.floats(-np.pi, np.pi)
blades = st.integers(2, 7)
small = st.floats(-0.3, 0.3)


@settings(max_examples=60, deadline=None)
@given(blades, angles, st.lists(small, min_size=7, max_size=7))
def test_round_trip(n_blades, psi, values):
    beta = np.array(values[:n_blades])
    q = mbc.to_multiblade(beta, psi)
    np.testing.assert_allclose(mbc.to_blades(q, psi), beta, atol=1e-14)
    np.testing.assert_allclose(mbc.forward_matrix(n_blades, psi) @ mbc.inverse_matrix(
        n_blades, psi), np.eye(n_blades), atol=1e-14)  # fmt: skip


@settings(max_examples=60, deadline=None)
@given(blades, angles, small, small, small, small)
def test_known_motion(n_blades, psi, b0, b1c, b1s, bd):
    """beta_k = b0 + b1c cos psi_k + b1s sin psi_k + bd (-1)^(k-1), written out by blade, gives
    back those coordinates (the 1c, 1s terms only where N_b >= 3, bd only for even N_b)."""
    psi_k = psi + 2 * np.pi * np.arange(n_blades) / n_blades
    cyclic = n_blades >= 3
    even = n_blades % 2 == 0
    beta = b0 + cyclic * (b1c * np.cos(psi_k) + b1s * np.sin(psi_k))
    beta = beta + even * bd * (-1.0) ** np.arange(n_blades)
    q = dict(zip(mbc.coordinate_names(n_blades), mbc.to_multiblade(beta, psi), strict=True))
    assert q["coning"] == pytest.approx(b0, abs=1e-14)
    if cyclic:
        assert q["longitudinal_flapping"] == pytest.approx(b1c, abs=1e-14)
        assert q["lateral_flapping"] == pytest.approx(b1s, abs=1e-14)
    if even:
        assert q["differential_coning"] == pytest.approx(bd, abs=1e-14)
    assert all(abs(v) < 1e-14 for k, v in q.items() if k.startswith("flapping_"))


@settings(max_examples=40, deadline=None)
@given(st.integers(3, 7), angles, st.floats(10.0, 60.0))
def test_rates_carry_omega_terms(n_blades, psi0, omega):
    """For q(t) = q0 + q1 t, beta(t) = L(Omega t) q(t): beta_dot by central differences
    of the blade motion equals to_blades' rate, and to_multiblade recovers q1 from it."""
    rng = np.random.default_rng(n_blades)
    q0, q1 = rng.normal(size=n_blades) * 0.1, rng.normal(size=n_blades)
    t0, h = psi0 / omega, 1e-6

    def beta(t):
        return mbc.to_blades(q0 + q1 * t, omega * t)

    numerical = (beta(t0 + h) - beta(t0 - h)) / (2 * h)
    q = q0 + q1 * t0
    _, beta_dot = mbc.to_blades(q, psi0, q1, omega)
    np.testing.assert_allclose(beta_dot, numerical, atol=1e-6 * omega)
    _, q_dot = mbc.to_multiblade(mbc.to_blades(q, psi0), psi0, beta_dot, omega)
    np.testing.assert_allclose(q_dot, q1, atol=1e-12 * omega)
    assert not np.allclose(mbc.to_multiblade(beta_dot, psi0), q1)  # MBC of beta_dot is not q_dot


@settings(max_examples=30, deadline=None)
@given(st.integers(2, 7), angles, st.floats(10.0, 60.0))
def test_state_transform_derivative(n_blades, psi, omega):
    """dT/dt from state_transform equals the central difference of T(Omega t)."""
    h = 1e-6
    t_plus, _ = mbc.state_transform(n_blades, psi + omega * h, omega)
    t_minus, _ = mbc.state_transform(n_blades, psi - omega * h, omega)
    _, t_dot = mbc.state_transform(n_blades, psi, omega)
    np.testing.assert_allclose(t_dot, (t_plus - t_minus) / (2 * h), atol=1e-6 * omega**2)


def test_names_and_bad_input():
    assert mbc.coordinate_names(4) == (
        "coning", "longitudinal_flapping", "lateral_flapping", "differential_coning"
    )  # fmt: skip
    assert mbc.coordinate_names(5)[3:] == ("flapping_2c", "flapping_2s")
    with pytest.raises(ValueError, match="n_blades: got 1"):
        mbc.coordinate_names(1)
