"""Simulation runtime (Padfield Ch. 5): RK4 converges at fourth order against a tight DOP853
solution, divergence stops with a report, pilot inputs have their shapes."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from heliflight import load_aircraft
from heliflight.generated.aircraft import aircraft_rhs
from heliflight.inputs import Input, parse, series
from heliflight.layout import CONTROL
from heliflight.model import AIRCRAFT_STATE
from heliflight.simulate import SimulationDiverged, simulate
from heliflight.trim import trim
from heliflight.variants import model_params

BO105 = load_aircraft("bo105")


@pytest.fixture(scope="module")
def trimmed():
    return trim(BO105, 60.0)


def test_rk4_converges_at_fourth_order_to_the_dop853_solution(trimmed):
    start = trimmed.state.copy()
    start[AIRCRAFT_STATE.index["pitch_rate"]] += 0.05
    start[AIRCRAFT_STATE.index["lateral_flapping"]] += 0.01
    initial = type(trimmed)(**{**trimmed.__dict__, "state": start})
    duration = 1.0

    def f(_t, x):
        out = np.empty(len(x))
        aircraft_rhs(x, trimmed.demand, BO105.params, out)
        return out

    oracle = solve_ivp(f, (0, duration), start, method="DOP853", rtol=1e-12, atol=1e-12).y[:, -1]
    errors = []
    for dt in (0.001, 0.0005):  # asymptotic range: |lambda| dt < 0.1 for the flap modes
        run = simulate(BO105, initial, duration=duration, dt=dt)
        scale = np.abs(oracle) + 1.0
        errors.append(np.max(np.abs(run.states[-1] - oracle) / scale))
    order = np.log2(errors[0] / errors[1])
    assert 3.5 < order < 4.6, f"observed order {order:.2f} (errors {errors})"


def test_a_divergent_run_stops_and_names_the_variable(trimmed):
    start = trimmed.state.copy()
    start[AIRCRAFT_STATE.index["engine_torque"]] = -5e5  # a wild engine torque stops the rotor
    initial = type(trimmed)(**{**trimmed.__dict__, "state": start})
    # the torque reaction spins the fuselage first: the body-rate bound (heliflight.limits) stops
    # the run before the rotor speed leaves its range
    with pytest.raises(SimulationDiverged, match=r"yaw_rate = .* beyond the bound") as failure:
        simulate(BO105, initial, duration=5.0, dt=0.005)
    assert "t = " in str(failure.value) and "\n" not in str(failure.value)
    start = trimmed.state.copy()
    start[AIRCRAFT_STATE.index["rotor_speed"]] *= 0.45  # below ROTOR_SPEED_RANGE
    initial = type(trimmed)(**{**trimmed.__dict__, "state": start})
    with pytest.raises(SimulationDiverged, match="rotor_speed") as failure:
        simulate(BO105, initial, duration=5.0, dt=0.005)
    assert failure.value.state["rotor_speed"] < 0.5 * 44.4


def test_a_doublet_returns_to_the_trim_demand(trimmed):
    doublet = parse("doublet:longitudinal:1.0:2.0:0.5")
    run = simulate(BO105, trimmed, [doublet], duration=3.0, dt=0.01)
    demand = run.demand("longitudinal_cyclic") - trimmed.controls["longitudinal_cyclic"]
    assert np.max(demand) == pytest.approx(np.radians(1.0))
    assert np.min(demand) == pytest.approx(-np.radians(1.0))
    assert demand[-1] == 0.0
    assert run.states.shape == (301, len(AIRCRAFT_STATE))
    assert np.all(np.isfinite(run.outputs))


def test_input_shapes():
    t = np.linspace(0, 10, 10001)
    assert Input("step", "collective_pitch", 0.1, 1.0, 2.0).at(t)[t >= 2].min() == 0.1
    pulse = Input("pulse", "collective_pitch", 0.1, 1.0, 2.0).at(t)
    assert np.trapezoid(pulse, t) == pytest.approx(0.1, rel=1e-3)
    doublet = Input("doublet", "lateral_cyclic", 0.1, 2.0, 1.0).at(t)
    assert np.trapezoid(doublet, t) == pytest.approx(0.0, abs=1e-4)
    pattern = Input("3211", "lateral_cyclic", 1.0, 7.0, 1.0).at(np.array([1.5, 4.5, 6.5, 7.5, 9.0]))
    assert list(pattern) == [1.0, -1.0, 1.0, -1.0, 0.0]
    sweep = Input("sweep", "tail_rotor_collective", 0.2, 8.0, 1.0).at(t)
    assert np.max(np.abs(sweep)) == pytest.approx(0.2, rel=1e-3)
    ramp = series("collective_pitch", [0, 1, 2], [0, 0.1, 0.1]).at(np.array([0.5, 5.0]))
    assert list(ramp) == [0.05, 0.1]
    with pytest.raises(ValueError, match="KIND:CHANNEL"):
        parse("doublet:lateral")
    with pytest.raises(ValueError, match="channel"):
        parse("doublet:elevator:1:1")


def test_results_save_load_round_trip_and_an_interrupted_save_keeps_the_old_file(trimmed, tmp_path):
    from heliflight import results_io

    step = parse("step:collective:0.5:1:0.2")
    lag = simulate(BO105, trimmed, [step], duration=0.5, dt=0.01, model="lag")
    back = results_io.load(results_io.save(lag, tmp_path / "lag.nc"))
    assert back.model == "lag" and back.state_names == lag.state_names
    assert np.array_equal(back.state("collective_lag"), lag.state("collective_lag"))
    run = simulate(BO105, trimmed, [step], duration=0.5, dt=0.01)
    path = results_io.save(run, tmp_path / "run.nc", {"aircraft": "Bo105"})
    back = results_io.load(path)
    assert back.model == "full"
    assert back.state_names == run.state_names and back.output_names == run.output_names
    assert np.array_equal(back.states, run.states) and np.array_equal(back.time, run.time)
    before = path.read_bytes()

    class Broken:  # a result whose outputs fail to arrive: the save is interrupted half-way
        time, states, demands, model = run.time, run.states, run.demands, run.model
        state_names, control_names, output_names = (
            run.state_names,
            run.control_names,
            run.output_names,
        )

        @property
        def outputs(self):
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        results_io.save(Broken(), path)
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lag.nc", "run.nc"]  # no leftovers


def test_simulate_command_line(tmp_path, capsys):
    from heliflight.cli import main

    out, plot = tmp_path / "run.nc", tmp_path / "run.png"
    args = ["simulate", "bo105", "--speed", "60", "--input", "doublet:lateral:0.5:1.0"]
    assert main([*args, "--duration", "2", "--out", str(out), "--plot", str(plot)]) == 0
    assert out.is_file() and plot.read_bytes()[:4] == b"\x89PNG"
    assert "wrote" in capsys.readouterr().out
    assert main(["simulate", "bo105", "--speed", "60", "--input", "doublet:rudder:1:1"]) == 2
    assert "channel" in capsys.readouterr().err


def test_the_adaptive_scheme_converges_at_fifth_order_to_the_dop853_solution(trimmed):
    """Dormand-Prince 5(4) against a tight DOP853 solution: the error falls like h^5 with the
    mean step h = duration / steps as the tolerance is tightened."""
    from heliflight.simulate import simulate_adaptive

    start = trimmed.state.copy()
    start[AIRCRAFT_STATE.index["pitch_rate"]] += 0.05
    initial = type(trimmed)(**{**trimmed.__dict__, "state": start})

    def f(_t, x):
        out = np.empty(len(x))
        aircraft_rhs(x, trimmed.demand, BO105.params, out)
        return out

    oracle = solve_ivp(f, (0, 1.0), start, method="DOP853", rtol=1e-13, atol=1e-13).y[:, -1]
    results = []
    for rtol in (1e-6, 1e-8):
        x, steps = simulate_adaptive(BO105, initial, 1.0, rtol=rtol, atol=rtol * 1e-2)
        results.append((np.max(np.abs(x - oracle) / (np.abs(oracle) + 1)), steps))
    (e1, n1), (e2, n2) = results
    assert e2 < e1
    order = np.log(e1 / e2) / np.log(n2 / n1)  # error ~ h^p, h ~ 1/steps
    assert 4.0 < order < 6.5, f"observed order {order:.2f} ({results})"


def test_a_pilot_control_input_goes_through_the_gearing(trimmed):
    """A step of 0.1 of forward stick travel lowers theta_1s by 0.1 of the cyclic range."""
    step = parse("step:longitudinal_stick:0.1:1:0.5")
    run = simulate(BO105, trimmed, [step], duration=1.0, dt=0.01)
    change = run.demand("longitudinal_cyclic")[-1] - trimmed.controls["longitudinal_cyclic"]
    assert change == pytest.approx(-0.1 * BO105.parameter("longitudinal_cyclic_range"), rel=1e-12)
    assert run.demand("collective_pitch")[-1] == pytest.approx(
        trimmed.controls["collective_pitch"], abs=1e-15
    )


def test_results_convert_to_pandas(trimmed):
    pd = pytest.importorskip("pandas")
    from heliflight.results_io import to_pandas

    run = simulate(BO105, trimmed, duration=0.1, dt=0.01)
    frame = to_pandas(run)
    assert isinstance(frame, pd.DataFrame) and frame.index.name == "time"
    assert frame["state.pitch_rate"].to_numpy() == pytest.approx(run.state("pitch_rate"))


# --- Models (heliflight.simulate.MODELS): the full model and its emitted variants.
MODEL_NAMES = (
    "full", "fixed_speed", "quasi_steady_flap", "padfield", "static_inflow", "lag", "blade_element",
    "blade_element_small_angle",
)  # fmt: skip
# The variants whose steady state is the full model's (padfield's inflow and flap differ; the
# blade_element models are periodic: tests/test_blade_element.py, test_periodic_blade_element.py).
PERIODIC_MODELS = ("blade_element", "blade_element_small_angle")
AT_FULL_TRIM = tuple(m for m in MODEL_NAMES if m not in ("padfield", *PERIODIC_MODELS))


def _emitted_rhs(model):
    from heliflight.generated import aircraft as emitted
    from heliflight.simulate import MODELS

    return getattr(emitted, MODELS[model])


def test_the_model_choices_are_the_emitted_variants():
    from heliflight.simulate import MODELS

    assert sorted(MODELS) == sorted(MODEL_NAMES)
    with pytest.raises(ValueError, match="model: got 'bogus', expected one of"):
        simulate(BO105, None, model="bogus")


@pytest.mark.parametrize("model", AT_FULL_TRIM)
def test_every_model_rests_at_the_trim_and_reports_its_outputs(trimmed, model):
    """Without inputs each model stays at the full model's trim (the variants share its steady
    state; the lag starts settled), and its outputs at t = 0 are the trim's."""
    run = simulate(BO105, trimmed, duration=1.0, dt=0.005, model=model)
    assert run.model == model and len(run.state_names) == run.states.shape[1]
    moving = [k for k, n in enumerate(run.state_names) if n.endswith("_position")]  # flying on
    drift = np.abs(run.states[-1] - run.states[0]) / (np.abs(run.states[0]) + 1.0)
    drift[moving] = 0.0
    assert np.max(drift) < 1e-6, dict(zip(run.state_names, drift, strict=True))
    expected = np.array([trimmed.outputs[n] for n in run.output_names])
    assert run.outputs[0] == pytest.approx(expected, rel=1e-8, abs=1e-9)
    if model == "lag":  # the collective lag carries the rotor torque: zeta_0 = Q / (N_b K_zeta)
        torque = trimmed.outputs["main_rotor_torque"]
        blades, stiffness = BO105.parameter("blade_count"), BO105.parameter("lag_stiffness")
        assert run.state("collective_lag")[0] == pytest.approx(torque / (blades * stiffness), 0.02)


def test_the_padfield_model_starts_at_its_own_trim_and_rests_there(trimmed):
    from heliflight.equilibrium import at_rest
    from heliflight.simulate import initial_state

    assert not at_rest(BO105, "padfield", initial_state(BO105, "padfield", trimmed), trimmed.demand)
    run = simulate(BO105, trimmed, duration=1.0, dt=0.005, model="padfield")
    moving = [k for k, n in enumerate(run.state_names) if n.endswith("_position")]
    drift = np.abs(run.states[-1] - run.states[0]) / (np.abs(run.states[0]) + 1.0)
    drift[moving] = 0.0
    assert np.max(drift) < 1e-6, dict(zip(run.state_names, drift, strict=True))
    assert at_rest(BO105, "padfield", run.states[0], run.demands[0], 1e-9)


@pytest.mark.parametrize("model", MODEL_NAMES)
def test_every_model_integrates_like_solve_ivp_on_its_own_rhs(trimmed, model):
    """A 1 deg step of longitudinal cyclic from t = 0: RK4 at dt = 1 ms against DOP853 at
    tight tolerance on the same emitted right-hand side (the oracle). The table-driven
    blade_element rotor's right-hand side is piecewise bilinear in (alpha, M) (its derivative
    jumps at the table's grid lines, where RK4 is locally of lower order): dt = 0.25 ms there
    (measured at 1 ms: 1.1e-6)."""
    from heliflight.simulate import starting_point

    step = parse("step:longitudinal:1.0:2.0:0.0")
    dt = 0.00025 if model == "blade_element" else 0.001
    run = simulate(BO105, trimmed, [step], duration=0.5, dt=dt, model=model)
    x0, start = starting_point(BO105, model, trimmed)
    demand = start + np.radians(1.0) * (np.array(CONTROL.names) == "longitudinal_cyclic")
    rhs = _emitted_rhs(model)
    params = model_params(model, BO105)  # the blade-element rotor's sections after PARAMETER

    def f(_t, x):
        out = np.empty(len(x))
        rhs(x, demand, params, out)
        return out

    oracle = solve_ivp(f, (0, 0.5), x0, method="DOP853", rtol=1e-11, atol=1e-11).y[:, -1]
    error = np.max(np.abs(run.states[-1] - oracle) / (np.abs(oracle) + 1.0))
    assert error < 1e-7, error
    assert np.max(np.abs(run.states[-1] - x0) / (np.abs(x0) + 1.0)) > 1e-3  # it did respond


def test_an_input_switching_on_a_step_boundary_keeps_fourth_order(trimmed):
    """A doublet whose switches fall on step boundaries (0.2 s, 0.3 s, 0.4 s): RK4 against
    DOP853 restarted at each switch (the input constant in between). Were the step ending at a
    switch to see the new value in its last stage, the error would fall only as dt (order 1)."""
    doublet = parse("doublet:longitudinal:1.0:0.2:0.2")
    ends = (0.2, 0.3, 0.4, 0.5)
    x, start = trimmed.state.copy(), 0.0
    for end in ends:
        demand = trimmed.demand.copy()
        demand[CONTROL.index["longitudinal_cyclic"]] += doublet.at(0.5 * (start + end))

        def f(_t, y, demand=demand):
            out = np.empty(len(y))
            aircraft_rhs(y, demand, BO105.params, out)
            return out

        x = solve_ivp(f, (start, end), x, method="DOP853", rtol=1e-12, atol=1e-12).y[:, -1]
        start = end
    errors = []
    for dt in (0.001, 0.0005):
        run = simulate(BO105, trimmed, [doublet], duration=ends[-1], dt=dt)
        errors.append(np.max(np.abs(run.states[-1] - x) / (np.abs(x) + 1.0)))
    order = np.log2(errors[0] / errors[1])
    assert 3.5 < order < 4.6, f"observed order {order:.2f} (errors {errors})"


def test_a_step_ending_at_a_switch_sees_the_input_before_it():
    from heliflight.simulate import _stage_samples

    doublet = Input("doublet", "lateral_cyclic", 0.1, 0.2, 0.2)  # switches at 0.2, 0.3, 0.4 s
    samples = _stage_samples(doublet, 50, 0.01).reshape(-1)
    ends, starts = samples[2:-1:3], samples[3::3]  # of steps 0..49, and of steps 1..50
    assert list(ends[[19, 29, 39]]) == [0.0, 0.1, -0.1]  # the steps ending at the switches
    assert list(starts[[19, 29, 39]]) == [0.1, -0.1, 0.0]  # the steps starting there


def test_a_step_too_large_for_rk4_stops_with_one_line(trimmed):
    """RK4 is unstable at dt = 0.1 s on the flap modes: the run must stop with a report, whether
    the state overflows or a denominator of the model reaches zero first."""
    with pytest.raises(SimulationDiverged) as failure:
        simulate(BO105, trimmed, duration=2.0, dt=0.1)
    assert "simulation stopped at t = " in str(failure.value)
    assert "\n" not in str(failure.value)
