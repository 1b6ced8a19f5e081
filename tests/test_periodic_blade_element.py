"""The Bo105 with the Level 2 blade-element rotor (model "blade_element", issue 14): periodic
trims at hover, 40 and 80 kt, their blade motion, their start for a simulation, the averaged
linearisation against Level 1's, and the command line. The checks are independent of the
trim's own equations: every blade of a symmetric rotor must make the same motion shifted by
2 pi / N_b (blade_harmonics of each blade), the mean multiblade coordinates must equal those
harmonics, a free run of the model from the trim must stay periodic, and Level 1's trim and
derivatives (a different model) bound the differences."""

import json

import numpy as np
import pytest

from heliflight.aircraft import load_aircraft
from heliflight.cli import main
from heliflight.linearize import RIGID_BODY, linearize, reduce_quasi_statically
from heliflight.periodic import revolution
from heliflight.periodic_trim import is_periodic, periodic_model
from heliflight.trim import trim
from heliflight.variants import jacobians

pytestmark = pytest.mark.skipif(
    not is_periodic("blade_element"), reason="the blade_element model is not emitted here"
)
SPEEDS = (0.0, 40.0, 80.0)


@pytest.fixture(scope="module")
def bo105():
    return load_aircraft("bo105")


@pytest.fixture(scope="module")
def trims(bo105):
    return {speed: trim(bo105, speed, model="blade_element") for speed in SPEEDS}


@pytest.fixture(scope="module")
def linear_bo105(bo105, tmp_path_factory):
    """The Bo105 with Level 1's section assumptions in the Level 2 rotor: a table of the
    linear lift continued over 360 deg, a_0 sin a cos a (1 + 2/3 sin^2 a), c_d = delta_0, no
    tip loss, the span from the hinge (e = 0): the exact-angle linear rotor that the 1-deg and
    eigenvalue bounds below were stated for (a C81 file: 1 deg steps to +-29 deg, 10 deg
    beyond)."""
    from dataclasses import replace

    from heliflight.aerofoil import AerofoilTable, write_c81

    degrees = np.concatenate([np.arange(-180, -29, 10), np.arange(-29, 30), np.arange(30, 181, 10)])
    alpha = np.radians(degrees.astype(float))
    s = np.sin(alpha)
    a_0, delta_0 = bo105.parameter("lift_curve_slope"), bo105.parameter("profile_drag")
    c_l = (a_0 * s * np.cos(alpha) * (1 + 2 / 3 * s**2))[:, None]
    table = AerofoilTable("linear", "test", alpha, np.zeros(1), c_l, 0 * c_l + delta_0, 0 * c_l)
    path = write_c81(table, tmp_path_factory.mktemp("linear") / "linear.c81")
    assert bo105.parameter("hinge_offset") == 0.0
    data = replace(bo105.blade_element, aerofoil=path, root_cutout=0.0, tip_loss=False)
    return replace(bo105, blade_element=data)


@pytest.fixture(scope="module")
def linear_trims(linear_bo105):
    return {speed: trim(linear_bo105, speed, model="blade_element") for speed in SPEEDS}


@pytest.mark.parametrize("speed", SPEEDS)
def test_trims_and_every_blade_makes_the_same_motion(trims, speed):
    result = trims[speed]
    assert result.converged and result.residual_norm < 1e-9
    first = result.harmonics[1]
    for blade, coefficients in result.harmonics.items():
        for key, value in coefficients.items():  # RK4 error only
            assert value == pytest.approx(first[key], abs=1e-7), (blade, key)
    for name, key in (("coning", "0"), ("longitudinal_flapping", "1c"), ("lateral_flapping", "1s")):
        assert result.multiblade[name] == pytest.approx(first[key], abs=1e-7)


@pytest.mark.parametrize("speed", SPEEDS)
def test_linear_sections_trim_near_level1(linear_trims, speed):
    """With Level 1's section assumptions (linear_bo105) the Level 2 trim is near Level 1's (a
    different rotor model: exact inflow angles, blade-element loads): within 1 deg here; the
    Level 1 limit is the 0.1 deg check. (With the aerofoil table, tip loss and cut-out the
    trims differ by the physics added: docs/validation.md.)"""
    result = linear_trims[speed]
    assert result.converged and result.residual_norm < 1e-9
    level1 = result.level1
    np.testing.assert_allclose(result.demand, level1.demand, atol=np.radians(1.0))
    for name in ("roll_attitude", "pitch_attitude"):
        assert result.states[name] == pytest.approx(level1.states[name], abs=np.radians(1.0))


def test_the_trim_state_is_on_the_periodic_orbit(bo105, trims):
    """One more revolution of the whole model, body included (RK4 by heliflight.periodic,
    nothing frozen), from the trim's model_state returns to it: the body's velocities and
    rates change by no more than the N_b/rev ripple's mean (zero) over a revolution allows."""
    result = trims[80.0]
    periodic = periodic_model("blade_element")
    rhs = periodic.bind(bo105)
    n = len(periodic.names)
    azimuth = periodic.names.index("rotor_azimuth")
    everything = [i for i in range(n) if i != azimuth]
    orbit = revolution(rhs, result.model_state, result.demand, everything, azimuth, steps=72)
    end, start = orbit.states[-1], result.model_state
    body = slice(0, 6)
    assert np.max(np.abs(end[body] - start[body])) < 1e-3  # m/s, rad/s after 0.14 s
    blades = [periodic.names.index(f"blade_flap_{k}") for k in range(1, 5)]
    assert np.max(np.abs(end[blades] - start[blades])) < 1e-4  # rad


@pytest.mark.parametrize("speed", [0.0, 80.0])
def test_averaged_linearization_near_level1(linear_bo105, linear_trims, speed):
    """The averaged 8-state model's eigenvalues near Level 1's (its 'full' reduction, here by
    central differences): a sanity bound, not an agreement target (the rotor models differ,
    e.g. Level 2's thrust changes with yaw rate, Level 1's does not): each within 10% of its
    size plus 0.05 rad/s. Measured (Bo105, 80 kt): roll subsidence -5.68 vs -5.84 1/s, pitch
    subsidence -0.69 vs -0.61, Dutch roll -0.58 +- 2.63j vs -0.56 +- 2.63j."""
    bo105, trims = linear_bo105, linear_trims  # Level 1's section assumptions
    lin = linearize(bo105, trims[speed], reduction="blade_element")
    level1 = trims[speed].level1
    a, b = jacobians(bo105, "full", level1.state, level1.demand)  # central differences
    index = {n: i for i, n in enumerate(level1.states)}
    a8, _ = reduce_quasi_statically(a, b, [index[n] for n in RIGID_BODY], list(range(12, len(a))))
    assert lin.A.shape == (8, 8) and lin.B.shape == (8, 4) and lin.reduction == "blade_element"
    from scipy.optimize import linear_sum_assignment

    theirs = np.linalg.eigvals(a8)
    rows, columns = linear_sum_assignment(np.abs(lin.eigenvalues[:, None] - theirs[None, :]))
    ours, theirs = lin.eigenvalues[rows], theirs[columns]  # each paired with its nearest
    assert np.all(np.abs(ours - theirs) < 0.1 * np.abs(theirs) + 0.05)
    assert "differential_coning" in lin.full_states
    with pytest.raises(ValueError, match="needs a periodic trim"):
        linearize(bo105, trims[speed].level1, reduction="blade_element")


def test_command_lines(capsys):
    assert main(["trim", "bo105", "--speed", "80", "--model", "blade_element", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["model"] == "blade_element" and summary["converged"]
    assert set(summary["blade_harmonics_deg"]) == {"1", "2", "3", "4"}
    assert main(["trim", "bo105", "--speed", "80", "--model", "blade_element"]) == 0
    assert "periodic trim converged" in capsys.readouterr().out
    assert main(["linearize", "bo105", "--speed", "80", "--model", "blade_element", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["reduction"] == "blade_element" and np.array(result["A"]).shape == (8, 8)


def test_a_run_from_the_periodic_trim_stays_trimmed(bo105, trims):
    """heliflight.simulate from the periodic trim (its model_state) holds the trim far better
    than from the Level 1 trim mapped to blades (heliflight.blade_element.start_state): after
    1 s without inputs the body velocities and rates drift less, the start is on the orbit."""
    from heliflight.simulate import simulate

    result = trims[80.0]
    drift = {}
    for name, start in (("periodic", result), ("level1", result.level1)):
        run = simulate(bo105, start, [], 1.0, 0.002, False, model="blade_element")
        drift[name] = np.max(np.abs(run.states[-1, :6] - run.states[0, :6]))
        if name == "periodic":
            np.testing.assert_array_equal(run.states[0], result.model_state)
    assert drift["periodic"] < drift["level1"] / 3


# Issue 14's check: in the Level 1 limit (small-angle sections, linear lift, constant profile
# drag) the Level 2 trim agrees with Level 1's within 0.1 deg, at hover and mu = 0.1-0.35. The
# limit is an emitted aircraft model (derivation.aircraft: aircraft_rhs_blade_element_small_angle).
LEVEL1_LIMIT = "blade_element_small_angle"

# At mu = 0.35 the free blades' pitch attitude differs from Level 1's by 0.125 deg (measured).
# The cause, shown below by harmonic balance: the blades' 2/rev flapping (0.31 deg there), which
# Level 1's first-harmonic multiblade flapping leaves out; the truncation of Level 1's closed
# forms is worth 0.012 deg. Stated, not tolerated: the free-blade case stays a strict xfail.
BEYOND_THE_FIRST_HARMONIC = pytest.mark.xfail(
    strict=True, reason="the blades' 2/rev flapping at mu = 0.35: 0.125 deg in pitch attitude"
)


def _limit_aircraft(bo105):
    """The Level 1 limit's Bo105: constant profile drag on Level 1's side too (delta_2 = 0)."""
    return bo105.with_parameters(profile_drag_thrust_factor=0.0)


def _speed(aircraft, advance_ratio):
    from heliflight.units import KNOT

    tip_speed = aircraft.parameter("nominal_rotor_speed") * aircraft.parameter("rotor_radius")
    return advance_ratio * tip_speed / KNOT


def _assert_within(demand, attitudes, other_demand, other_attitudes, degrees):
    tolerance = np.radians(degrees)
    np.testing.assert_allclose(demand, other_demand, rtol=0, atol=tolerance)
    for name in ("roll_attitude", "pitch_attitude"):
        assert attitudes[name] == pytest.approx(other_attitudes[name], abs=tolerance), name


@pytest.mark.parametrize(
    "advance_ratio", [0.0, 0.1, 0.2, 0.3, pytest.param(0.35, marks=BEYOND_THE_FIRST_HARMONIC)]
)
def test_level1_limit_trims_within_a_tenth_of_a_degree(bo105, advance_ratio):
    """The free blades' periodic trim. The limit's profile drag is constant (issue 14), so
    Level 1's is made so too: delta_2 = 0 (its delta_0 + delta_2 C_T^2 would add ~13% to the
    Bo105's hover profile drag and move the tail-rotor collective by ~0.14 deg, a difference of
    the drag models)."""
    bo105 = _limit_aircraft(bo105)
    result = trim(bo105, _speed(bo105, advance_ratio), model=LEVEL1_LIMIT)
    level1 = result.level1
    _assert_within(result.demand, result.states, level1.demand, level1.states, 0.1)


@pytest.mark.parametrize("advance_ratio", [0.0, 0.1, 0.2, 0.3, 0.35])
def test_level1_limit_on_level1_flapping_trims_within_a_tenth_of_a_degree(bo105, advance_ratio):
    """Issue 14's check with Level 1's flap representation too: the Level 1 limit trimmed by
    harmonic balance with first-harmonic flapping (Level 1's method) agrees with Level 1's trim
    within 0.1 deg at hover and mu = 0.1-0.35. What is compared is the rotor's loads: the
    blades' numerically integrated, untruncated loads at their azimuths against Level 1's closed
    forms (which differ by Level 1's truncation: 0.012 deg at most, measured)."""
    from heliflight.harmonic_balance import trim_harmonic_balance

    bo105 = _limit_aircraft(bo105)
    found = trim_harmonic_balance(bo105, _speed(bo105, advance_ratio), model=LEVEL1_LIMIT)
    level1 = found.level1
    assert found.residual_norm < 1e-10 and set(found.harmonics) == {"0", "1c", "1s"}
    _assert_within(found.demand, found.attitudes, level1.demand, level1.states, 0.1)
    for name, key in (("coning", "0"), ("longitudinal_flapping", "1c"), ("lateral_flapping", "1s")):
        assert found.harmonics[key] == pytest.approx(level1.states[name], abs=np.radians(0.1))


@pytest.mark.parametrize("advance_ratio", [0.2, 0.35])
def test_the_higher_flap_harmonics_make_the_rest_of_the_difference(bo105, advance_ratio):
    """Two methods on the same model: the periodic trim (shooting, RK4 over a revolution) and
    the harmonic balance with three flap harmonics (Galerkin's, its other states constant)
    agree within 0.01 deg and in the blades' first two harmonics within 0.005 deg, while the
    free blades differ from Level 1 by up to 0.125 deg (mu = 0.35): the higher harmonics, not
    the loads' truncation, are the rest of the difference."""
    from heliflight.harmonic_balance import trim_harmonic_balance

    bo105 = _limit_aircraft(bo105)
    speed = _speed(bo105, advance_ratio)
    free = trim(bo105, speed, model=LEVEL1_LIMIT)
    found = trim_harmonic_balance(bo105, speed, model=LEVEL1_LIMIT, harmonics=3)
    _assert_within(free.demand, free.states, found.demand, found.attitudes, 0.01)
    for key in ("0", "1c", "1s", "2c", "2s"):
        assert free.harmonics[1][key] == pytest.approx(found.harmonics[key], abs=np.radians(5e-3))
    assert abs(found.harmonics["2c"]) > np.radians(0.05)  # the 2/rev flapping is there


def test_harmonic_balance_refuses_bad_arguments(bo105):
    from heliflight.harmonic_balance import trim_harmonic_balance

    with pytest.raises(ValueError, match="harmonics: got 0, expected an integer >= 1"):
        trim_harmonic_balance(bo105, 80.0, model=LEVEL1_LIMIT, harmonics=0)
    with pytest.raises(ValueError, match="azimuths: got 8, expected an integer > 4 x harmonics"):
        trim_harmonic_balance(bo105, 80.0, model=LEVEL1_LIMIT, harmonics=2, azimuths=8)


def test_the_uh60a_trims_linearises_and_simulates_with_the_level2_rotor(capsys):
    """Issue 14's second aircraft: the articulated UH-60A (hinge offset 0.0466 R) with the
    blade-element rotor, from the API and the command line. Independent checks: its four blades
    make the same motion, its trim is near its own Level 1 trim (a different rotor model: within
    1 deg), the averaged 8-state model is that of a helicopter (finite, with a roll subsidence
    faster than 1/s), and a 0.5 s run from the trim stays near it."""
    from heliflight.simulate import simulate

    uh60a = load_aircraft("uh60a")
    result = trim(uh60a, 60.0, model="blade_element")
    assert result.converged and result.residual_norm < 1e-9
    first = result.harmonics[1]
    for coefficients in result.harmonics.values():
        for key, value in coefficients.items():
            assert value == pytest.approx(first[key], abs=1e-7)
    np.testing.assert_allclose(result.demand, result.level1.demand, atol=np.radians(1.0))
    lin = linearize(uh60a, result, reduction="blade_element")
    assert np.all(np.isfinite(lin.A)) and np.min(lin.eigenvalues.real) < -1.0
    run = simulate(uh60a, result, [], 0.5, 0.002, False, model="blade_element")
    assert np.max(np.abs(run.states[-1, :6] - run.states[0, :6])) < 0.5
    assert main(["trim", "uh60a", "--speed", "60", "--model", "blade_element", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["converged"]
