"""The periodic trim and averaged linearisation of a whole aircraft (heliflight.periodic_trim)
on the Level 1 model rewritten in individual blade coordinates (tests/periodic_support.py): its
periodic solution is Level 1's trim (blades in exact first-harmonic motion), so the periodic
trim must reproduce Level 1's attitudes, controls and flapping to the RK4 error of one
revolution, and the averaged multiblade linearisation Level 1's 8-state model, here taken from
central differences of the emitted Level 1 right-hand side (heliflight.variants.jacobians)."""

import numpy as np
import pytest
from periodic_support import level1_in_blades

from heliflight.aircraft import load_aircraft
from heliflight.linearize import RIGID_BODY, reduce_quasi_statically
from heliflight.periodic_trim import linearize_periodic, trim_periodic
from heliflight.trim import TrimError
from heliflight.variants import jacobians


@pytest.fixture(scope="module")
def bo105():
    return load_aircraft("bo105")


@pytest.fixture(scope="module")
def trims(bo105):
    model = level1_in_blades(4)
    return {speed: trim_periodic(bo105, speed, model=model) for speed in (0.0, 80.0)}


@pytest.mark.parametrize("speed", [0.0, 80.0])
def test_periodic_trim_is_level1_trim(trims, speed):
    result = trims[speed]
    level1 = result.level1
    assert result.converged and result.residual_norm < 1e-9
    # RK4 at 5 deg: the blade motion's global error is of order (5 deg in rad)^4 ~ 6e-5 of
    # the flapping (a few deg), so 1e-5 deg on the trim.
    tolerance = np.radians(1e-5)
    for name in ("roll_attitude", "pitch_attitude"):
        assert result.states[name] == pytest.approx(level1.states[name], abs=tolerance)
    np.testing.assert_allclose(result.demand, level1.demand, rtol=0, atol=tolerance)
    for name in ("coning", "longitudinal_flapping", "lateral_flapping"):
        assert result.multiblade[name] == pytest.approx(level1.states[name], abs=tolerance)
        for blade in result.harmonics.values():  # each blade flaps as Level 1's harmonics
            key = {"coning": "0", "longitudinal_flapping": "1c", "lateral_flapping": "1s"}[name]
            assert blade[key] == pytest.approx(level1.states[name], abs=tolerance)
    assert abs(result.multiblade["differential_coning"]) < 1e-12
    assert result.model_state[12 + 2 * 4] == 0.0  # rotor_azimuth: the orbit at psi_R = 0
    assert "converged" in result.summary_line()


def test_error_falls_with_the_azimuth_step(bo105, trims):
    """Halving the RK4 step divides the trim's error (against Level 1) by about 2^4."""
    coarse = trim_periodic(bo105, 80.0, model=level1_in_blades(4), steps=18)
    fine = trims[80.0]
    error = {
        steps: np.max(np.abs(r.demand - r.level1.demand)) for steps, r in ((18, coarse), (72, fine))
    }
    assert error[72] < error[18] / 100  # 4^4 = 256 in the asymptotic limit


@pytest.mark.parametrize("speed", [0.0, 80.0])
def test_averaged_linearization_is_level1(bo105, trims, speed):
    result = trims[speed]
    lin = linearize_periodic(bo105, result, model=level1_in_blades(4))
    level1 = result.level1
    a, b = jacobians(bo105, "full", level1.state, level1.demand)
    names = level1.states.keys()
    index = {n: i for i, n in enumerate(names)}
    slow = [index[n] for n in RIGID_BODY]
    fast = list(range(12, len(index)))
    a8, b8 = reduce_quasi_statically(a, b, slow, fast)
    np.testing.assert_allclose(lin.A, a8, rtol=0, atol=1e-6 * np.abs(a8).max())
    np.testing.assert_allclose(lin.B, b8, rtol=0, atol=1e-6 * np.abs(b8).max())
    assert lin.reduction == "level1_in_4_blades"
    assert lin.full_states[8:16] == (
        "coning", "longitudinal_flapping", "lateral_flapping", "differential_coning",
        "coning_rate", "longitudinal_flapping_rate", "lateral_flapping_rate",
        "differential_coning_rate",
    )  # fmt: skip
    assert {m.name for m in lin.modes}  # modes are named as Level 1's


def test_not_converged_is_one_line(bo105):
    with pytest.raises(TrimError, match=r"did not converge after \d+ iterations: largest") as err:
        trim_periodic(bo105, 80.0, model=level1_in_blades(4), steps=18, max_iterations=0)
    assert "\n" not in str(err.value)


def test_trim_routes_a_periodic_model(bo105, trims):
    """heliflight.trim(..., model=) with a model that has individual blades is the periodic
    trim; a Level 1 variant is not (is_periodic)."""
    from heliflight.periodic_trim import is_periodic
    from heliflight.trim import trim

    result = trim(bo105, 80.0, model=level1_in_blades(4))
    np.testing.assert_array_equal(result.demand, trims[80.0].demand)
    assert not is_periodic("padfield") and not is_periodic("no_such_model")


def test_periodic_trim_in_a_turn_and_a_wind(bo105):
    """The condition reaches the periodic trim as Level 1's: a climbing turn, and a steady
    wind (the speed relative to the air), each equal to Level 1's trim of it."""
    from heliflight.wind import Wind, parse_steady

    model = level1_in_blades(4)
    for condition in (
        dict(climb_rate=2.0, turn_rate_deg_s=3.0),
        dict(wind=Wind(steady=parse_steady("20/45"))),
    ):
        result = trim_periodic(bo105, 60.0, model=model, **condition)
        np.testing.assert_allclose(result.demand, result.level1.demand, atol=np.radians(1e-5))
        assert result.states["roll_attitude"] == pytest.approx(
            result.level1.states["roll_attitude"], abs=np.radians(1e-5)
        )


def test_sweep_continues_the_periodic_trim(bo105, trims):
    """heliflight.trim.trim_sweep with a periodic model: each point starts from the previous
    periodic trim (and its Level 1 trim) and reaches the same solution as a fresh trim."""
    from heliflight.trim import trim_sweep

    model = level1_in_blades(4)
    points = trim_sweep(bo105, [40.0, 80.0], model=model, branches=False)
    np.testing.assert_allclose(points[-1].demand, trims[80.0].demand, atol=1e-9)
