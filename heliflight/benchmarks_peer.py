"""Benchmarks of speed at a stated accuracy, and against a peer (``make bench`` sections
"accuracy" and "jsbsim"; issue 12).

Accuracy-stated speed: for each model (heliflight.variants.MODELS) a 10 s Bo105 response from the
80 kt trim to a 1 deg longitudinal-cyclic doublet (1 s each way from t = 1 s) is integrated by
the runtime's RK4 at steps DT_CANDIDATES and by scipy's DOP853 at rtol = atol = 1e-10 (the
reference, restarted at every switch of the input, so that it never steps across one). The error
of a run is the largest over the rigid-body velocities, rates and attitudes (RIGID_BODY_ERROR) of
max_t |x_rk4 - x_ref| / max_t |x_ref - x_trim|: relative to that state's excursion in the
response. Reported per model: the largest step whose error is at most ACCURACY, and the RK4 speed
at that step in times real time (the simulate() call, outputs included).

Peer: JSBSim's AH-1S (the ``jsbsim`` package, ``pip install -e .[bench]``), 60 s from 80 kt at
5,000 ft with its engines running, rotor-speed governor on and its own AFCS holding attitude,
heading and altitude, ``fdm.run()`` in a loop at its own step. heliflight's speed is its full
model's RK4 at the accuracy-stated step, as a ratio to JSBSim's. The two models differ (a
JSBSim rotor is a quasi-steady disc model): the ratio compares the cost of a simulated second.
"""

import math
import time

import numpy as np

ACCURACY = 1e-3
SWITCH = 0.5  # s: the doublet's switch times are multiples of it, and of every candidate step
DT_CANDIDATES = tuple(SWITCH / k for k in (5, 10, 20, 25, 40, 50, 100, 125, 200, 250, 500, 1000))
DURATION = 10.0
RIGID_BODY_ERROR = (
    "forward_velocity", "lateral_velocity", "vertical_velocity",
    "roll_rate", "pitch_rate", "yaw_rate",
    "roll_attitude", "pitch_attitude", "heading",
)  # fmt: skip


def _doublet():
    from heliflight.inputs import Input

    return Input("doublet", "longitudinal_cyclic", math.radians(1.0), 2.0, start=1.0)


def _reference(aircraft, model, x0, demand_of, duration):
    """The DOP853 solution on the RK4 grid of the finest candidate step, restarted at every
    multiple of SWITCH (demand_of(t) is constant between them)."""
    from scipy.integrate import solve_ivp

    from heliflight.variants import model_params, model_rhs

    rhs, out = model_rhs(model), np.empty(len(x0))
    params = model_params(model, aircraft)
    times, states, x = [0.0], [x0.copy()], x0.copy()
    for k in range(round(duration / SWITCH)):
        a, b = k * SWITCH, (k + 1) * SWITCH
        demand = demand_of(0.5 * (a + b))

        def f(_t, y, demand=demand):
            rhs(y, demand, params, out)
            return out.copy()

        grid = np.linspace(a, b, round(SWITCH / min(DT_CANDIDATES)) + 1)
        run = solve_ivp(f, (a, b), x, method="DOP853", rtol=1e-10, atol=1e-10, t_eval=grid)
        if not run.success:
            raise RuntimeError(f"reference for {model}: {run.message}")
        times += list(run.t[1:])
        states += list(run.y.T[1:])
        x = run.y[:, -1].copy()
    return np.array(times), np.array(states)


def _demand_of(aircraft, start_demand, source):
    from heliflight.simulate import _gearing, input_column

    column = input_column(_gearing(aircraft), source)
    return lambda t: start_demand + float(source.at(t)) * column


def _error(layout, run, reference_times, reference, trim_state) -> float:
    """Largest relative error over RIGID_BODY_ERROR (module docstring)."""
    rows = np.rint(run.time / min(DT_CANDIDATES)).astype(int)  # the reference's grid
    if run.time.shape != rows.shape or not np.allclose(reference_times[rows], run.time):
        raise RuntimeError(f"the run's times {run.time[:3]}... are not on the reference grid")
    worst = 0.0
    for name in RIGID_BODY_ERROR:
        k = layout.index[name]
        excursion = np.max(np.abs(reference[:, k] - trim_state[k]))
        worst = max(worst, np.max(np.abs(run.states[:, k] - reference[rows, k])) / excursion)
    return float(worst)


def _times_real_time(call, duration) -> float:
    call()  # compile or load from the cache
    runs, began = 0, time.perf_counter()
    while True:
        call()
        runs += 1
        wall = time.perf_counter() - began
        if wall > 0.3:
            return duration * runs / wall


def accuracy_stated_speeds() -> dict:
    from heliflight import load_aircraft
    from heliflight.simulate import SimulationDiverged, simulate, starting_point
    from heliflight.trim import trim
    from heliflight.variants import MODELS, model_layout

    aircraft = load_aircraft("bo105")
    trimmed, source = trim(aircraft, 80.0), _doublet()
    report = {}
    for model in MODELS:
        layout = model_layout(model)
        x0, start_demand = starting_point(aircraft, model, trimmed)
        times, reference = _reference(
            aircraft, model, x0, _demand_of(aircraft, start_demand, source), DURATION
        )
        errors, chosen = {}, None
        for dt in DT_CANDIDATES:  # largest first
            try:
                run = simulate(aircraft, trimmed, [source], DURATION, dt, model=model)
            except SimulationDiverged:
                errors[dt] = math.inf  # RK4 unstable at this step
                continue
            errors[dt] = _error(layout, run, times, reference, x0)
            if errors[dt] <= ACCURACY:
                chosen = dt
                break
        entry = {"errors_by_dt": {f"{dt:g}": f"{e:.2e}" for dt, e in errors.items()}}
        if chosen is not None:
            speed = _times_real_time(
                lambda dt=chosen, model=model: simulate(
                    aircraft, trimmed, [source], DURATION, dt, model=model
                ),
                DURATION,
            )
            entry |= {"dt_s": chosen, "times_real_time": round(speed, 1)}
        report[model] = entry
    return {"accuracy": ACCURACY, "doublet_10_s_by_model": report}


def jsbsim_ah1s_times_real_time(duration=60.0) -> dict:
    """JSBSim's AH-1S from 80 kt (module docstring), or why it was not run."""
    try:
        import jsbsim
    except ImportError:
        return {"skipped": "jsbsim not installed (pip install -e .[bench])"}
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model("ah1s")
    fdm["ic/vc-kts"], fdm["ic/h-sl-ft"], fdm["ic/psi-true-deg"] = 80.0, 5000.0, 180.0
    fdm["propulsion/set-running"] = -1
    fdm.run_ic()
    fdm["fcs/rpm-governor-active-norm"] = 1.0
    for channel in ("roll", "pitch", "yaw", "altitude"):
        fdm[f"ap/afcs/{channel}-channel-active-norm"] = 1.0
    fdm["ap/afcs/altitude-trim-ft"], fdm["ap/afcs/psi-trim-rad"] = 5000.0, math.pi
    dt = fdm.get_delta_t()
    steps = round(duration / dt)
    began = time.perf_counter()
    for _ in range(steps):
        fdm.run()
    wall = time.perf_counter() - began
    speed = fdm["velocities/vc-kts"]
    if not math.isfinite(speed):
        return {"failed": "the AH-1S run left the finite range"}
    return {
        "version": jsbsim.__version__,
        "dt_s": round(dt, 6),
        "times_real_time": round(duration / wall, 1),
        "airspeed_at_end_kt": round(speed, 1),
    }


def peer_comparison(accuracy: dict | None = None) -> dict:
    """JSBSim's speed and heliflight's full model (at its accuracy-stated step) as a ratio."""
    peer = jsbsim_ah1s_times_real_time()
    accuracy = accuracy or accuracy_stated_speeds()
    ours = accuracy["doublet_10_s_by_model"]["full"].get("times_real_time")
    report = {"jsbsim_ah1s": peer}
    if ours is not None and "times_real_time" in peer:
        report["heliflight_full_over_jsbsim"] = round(ours / peer["times_real_time"], 2)
    return report
