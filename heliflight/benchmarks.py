"""Benchmarks: ``python -m heliflight.benchmarks --out bench.json`` (``make bench``).

Measures, on this machine: ns per evaluation of emitted functions inside a numba loop (with
their operation counts and the floating-point floor those imply), a 60 s Bo105 simulation with
RK4 against scipy's solve_ivp on the same right-hand side and on a lambdify/numpy one, trim
and linearisation times, the time to regenerate generated/, cold (compiling) and cached
import-and-first-call times, and the start-up of the command line: the first
``heliflight trim bo105 --speed 80`` on a fresh machine (a subprocess with an empty
NUMBA_CACHE_DIR) and cached CLI wall times; the speed of every model at a stated accuracy and
JSBSim's AH-1S beside it (heliflight.benchmarks_peer); trim-and-linearise points per second of a
study, serial and on a local 2-worker Dask cluster. ``--only SECTION ...`` runs a part.
Reports only: no test asserts a time.
"""

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

from heliflight import benchmarks_peer as _peer
from heliflight.files import atomic_write_text
from heliflight.generated import axes as _axes
from heliflight.generated import blade_kinematics as _blade
from heliflight.generated.aircraft import aircraft_jacobian, aircraft_rhs
from heliflight.generated.axes import rigid_body_derivatives
from heliflight.generated.blade_kinematics import blade_element_acceleration, blade_element_velocity
from heliflight.layout import PARAMETER, STATE

ROOT = Path(__file__).resolve().parents[1]
_ROLL_RATE, _PITCH_RATE = STATE.index["roll_rate"], STATE.index["pitch_rate"]  # varied in loops


@njit(cache=True, fastmath=True)
def _loop_rigid_body(n, state, loads, params, out):
    total = 0.0
    for i in range(n):
        state[_ROLL_RATE] = 1e-6 * i  # vary an input so that nothing is hoisted out of the loop
        rigid_body_derivatives(state, loads, params, out)
        total += out[0]
    return total


@njit(cache=True, fastmath=True)
def _loop_velocity(n, state, params, out):
    total = 0.0
    for i in range(n):
        blade_element_velocity(state, 1e-3 * i, 44.4, 0.05, 0.1, 4.0, params, out)
        total += out[2]
    return total


@njit(cache=True, fastmath=True)
def _loop_acceleration(n, state, state_dot, params, out):
    total = 0.0
    for i in range(n):
        blade_element_acceleration(
            state, state_dot, 1e-3 * i, 44.4, 0.5, 0.05, 0.1, -2.0, 4.0, params, out
        )
        total += out[2]
    return total


@njit(cache=True, fastmath=True)
def _loop_aircraft(n, state, demand, params, out):
    total = 0.0
    for i in range(n):
        state[_PITCH_RATE] = 1e-9 * i
        aircraft_rhs(state, demand, params, out)
        total += out[0]
    return total


@njit(cache=True, fastmath=True)
def _loop_jacobian(n, state, demand, params, out, a, b):
    total = 0.0
    for i in range(n):
        state[_PITCH_RATE] = 1e-9 * i
        aircraft_jacobian(state, demand, params, out, a, b)
        total += a[0, 0]
    return total


# The floor: one floating-point operation per 0.25 ns (a core retiring about four dependent-free
# double-precision operations per ns); docs/design.md quotes 0.13-0.35 ns per operation.
FLOOR_NS_PER_OPERATION = 0.25


def _ns_per_call(loop, *args, n=200_000, repeats=5) -> float:
    loop(10, *args)  # compile / load from cache
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        loop(n, *args)
        best = min(best, time.perf_counter() - start)
    return best / n * 1e9


def evaluation_costs() -> dict:
    state = STATE.vector(
        forward_velocity=50.0,
        lateral_velocity=1.0,
        vertical_velocity=2.0,
        pitch_rate=0.1,
        yaw_rate=0.05,
        roll_attitude=0.05,
        pitch_attitude=-0.05,
    )
    state_dot = STATE.vector(forward_velocity=0.5, roll_rate=0.2)
    params = PARAMETER.vector(
        mass=2200.0,
        roll_inertia=1433.0,
        pitch_inertia=4973.0,
        yaw_inertia=4099.0,
        roll_yaw_product_of_inertia=660.0,
        rotor_radius=4.91,
        hub_height=1.48,
        cg_forward_of_hub=0.08,
        shaft_tilt=0.05,
        rotation_sense=1.0,
    )
    out = np.empty(len(STATE))
    cases = {
        "rigid_body_derivatives": (
            _axes,
            _loop_rigid_body,
            (state.copy(), np.ones(6), params, out),
        ),
        "blade_element_velocity": (_blade, _loop_velocity, (state, params, out)),
        "blade_element_acceleration": (_blade, _loop_acceleration, (state, state_dot, params, out)),
    }
    results = {}
    for name, (module, loop, args) in cases.items():
        ns = _ns_per_call(loop, *args)
        ops = module.OPERATION_COUNTS[name]
        results[name] = {
            "ns_per_call": round(ns, 2),
            "operations": ops,
            "ns_per_operation": round(ns / ops, 3),
        }
    return results


def _bo105_trim(speed_kt=80.0):
    from heliflight import load_aircraft
    from heliflight.trim import trim

    aircraft = load_aircraft("bo105")
    return aircraft, trim(aircraft, speed_kt)


def aircraft_costs() -> dict:
    from heliflight.generated import aircraft as generated

    aircraft, trimmed = _bo105_trim()
    n = len(trimmed.state)
    out, a, b = np.empty(n), np.empty((n, n)), np.empty((n, 4))
    results = {}
    for name, loop, args in (
        (
            "aircraft_rhs",
            _loop_aircraft,
            (trimmed.state.copy(), trimmed.demand, aircraft.params, out),
        ),
        (
            "aircraft_jacobian",
            _loop_jacobian,
            (trimmed.state.copy(), trimmed.demand, aircraft.params, out, a, b),
        ),
    ):
        ns = _ns_per_call(loop, *args, n=50_000 if name == "aircraft_rhs" else 5_000)
        ops = generated.OPERATION_COUNTS[name]
        floor = ops * FLOOR_NS_PER_OPERATION
        results[name] = {
            "ns_per_call": round(ns, 1),
            "operations": ops,
            "floor_ns": round(floor, 1),
            "ratio_to_floor": round(ns / floor, 2),
        }
    return results


def _lambdify_rhs():
    """The same equations as a lambdify/numpy right-hand side, stage by stage (for comparison)."""
    import sympy as sp

    from derivation import aircraft as derived
    from derivation.layouts import AIRCRAFT_STATE, CONTROL
    from derivation.layouts import PARAMETER as P

    layout, stages, x_dot = derived.variant("aircraft_rhs")
    inputs = [v.sym for v in (*layout, *CONTROL, *P)]
    known = list(inputs)
    steps = []
    for group in stages:
        names = [name for name, _ in group]
        steps.append((sp.lambdify(known, [e for _, e in group], "numpy"), len(names)))
        known += names
    final = sp.lambdify(known, list(x_dot), "numpy")
    assert len(layout) == len(AIRCRAFT_STATE)

    def rhs(_t, x, demand, params):
        values = [*x, *demand, *params]
        for function, _ in steps:
            values += function(*values)
        return np.array(final(*values), dtype=float)

    return rhs


def simulation_speeds(duration=60.0, dt=0.005) -> dict:
    from scipy.integrate import solve_ivp

    from heliflight.model import AIRCRAFT_STATE
    from heliflight.simulate import MODELS, simulate

    aircraft, trimmed = _bo105_trim()
    start = trimmed.state.copy()
    start[AIRCRAFT_STATE.index["pitch_rate"]] += 0.05  # a pitch-rate disturbance
    initial = type(trimmed)(**{**trimmed.__dict__, "state": start})
    simulate(aircraft, initial, duration=0.1, dt=dt)  # compile / load from cache
    began = time.perf_counter()
    simulate(aircraft, initial, duration=duration, dt=dt)
    rk4 = time.perf_counter() - began

    def numba_rhs(_t, x):
        out = np.empty(len(x))
        aircraft_rhs(x, trimmed.demand, aircraft.params, out)
        return out

    span = 5.0  # solve_ivp is slow: time a shorter run and scale
    began = time.perf_counter()
    solve_ivp(numba_rhs, (0, span), start, method="RK45", rtol=1e-6, atol=1e-8)
    ivp_numba = (time.perf_counter() - began) * duration / span
    lambdified = _lambdify_rhs()
    short = 0.5
    began = time.perf_counter()
    solve_ivp(
        lambdified, (0, short), start, method="RK45", rtol=1e-6, atol=1e-8,
        args=(trimmed.demand, aircraft.params),
    )  # fmt: skip
    ivp_lambdify = (time.perf_counter() - began) * duration / short
    by_model = {}  # the variants from the trim, outputs included (heliflight.simulate.MODELS)
    for model in MODELS:
        simulate(aircraft, trimmed, duration=0.1, dt=dt, model=model)  # compile / load
        began = time.perf_counter()
        simulate(aircraft, trimmed, duration=duration, dt=dt, model=model)
        by_model[model] = round(duration / (time.perf_counter() - began), 1)
    return {
        "rk4_times_real_time_by_model": by_model,
        "rk4_dt_s": dt,
        "rk4_60s_run_wall_s": round(rk4, 4),
        "rk4_times_real_time": round(duration / rk4, 1),
        "solve_ivp_rk45_numba_rhs_wall_s": round(ivp_numba, 3),
        "solve_ivp_rk45_lambdify_rhs_wall_s": round(ivp_lambdify, 2),
        "speedup_vs_solve_ivp_same_rhs": round(ivp_numba / rk4, 1),
        "speedup_vs_solve_ivp_lambdify_rhs": round(ivp_lambdify / rk4, 1),
    }


def blade_element_speed(duration=10.0, azimuth_step_deg=10.0) -> dict:
    """Real-time factor of the Level 2 rotor (4 blades x 16 Gauss stations, emitted) with RK4
    at an azimuth step of ``azimuth_step_deg``, from the Level 1 trim at 80 kt."""
    from heliflight.simulate import simulate

    aircraft, trimmed = _bo105_trim()
    omega = aircraft.parameter("nominal_rotor_speed")
    dt = np.radians(azimuth_step_deg) / omega
    simulate(aircraft, trimmed, duration=0.1, dt=dt, model="blade_element")  # compile / load
    began = time.perf_counter()
    simulate(aircraft, trimmed, duration=duration, dt=dt, model="blade_element")
    wall = time.perf_counter() - began
    return {
        "azimuth_step_deg": azimuth_step_deg,
        "dt_s": round(dt, 6),
        "times_real_time": round(duration / wall, 1),
    }


def trim_costs() -> dict:
    from heliflight.linearize import linearize
    from heliflight.trim import trim, trim_sweep

    aircraft, trimmed = _bo105_trim()
    trim_sweep(aircraft, range(0, 141, 20))  # warm-up
    began = time.perf_counter()
    for _ in range(20):
        trim(aircraft, 80.0, initial=trimmed)
    warm = (time.perf_counter() - began) / 20
    trim(aircraft, 80.0, initial=trimmed, jacobian="exact")  # compile / load
    began = time.perf_counter()
    for _ in range(20):
        trim(aircraft, 80.0, initial=trimmed, jacobian="exact")
    warm_exact = (time.perf_counter() - began) / 20
    began = time.perf_counter()
    for _ in range(3):
        trim_sweep(aircraft, range(0, 141, 20))
    sweep = (time.perf_counter() - began) / 3
    began = time.perf_counter()
    for _ in range(20):
        linearize(aircraft, trimmed)
    return {
        "trim_ms_per_point_warm_start": round(warm * 1e3, 3),
        "trim_ms_per_point_warm_start_exact_jacobian": round(warm_exact * 1e3, 3),
        "trim_sweep_0_140_kt_ms": round(sweep * 1e3, 2),
        "linearize_ms": round((time.perf_counter() - began) / 20 * 1e3, 3),
    }


def _noop(value):
    return value


def study_speeds() -> dict:
    """Trim-and-linearise points per second of a Bo105 study (speed x mass x cg x altitude,
    360 points): serial in this process and on a local 2-worker Dask cluster (workers warmed
    by a first study: they load numba's cache), with tasks of about TASK_POINTS points and of
    one line each, Dask's own cost per task (no-op tasks), and what the workers compiled."""
    from dask.distributed import Client, LocalCluster

    from heliflight import load_aircraft
    from heliflight._cache import cache_use
    from heliflight.study import TASK_POINTS, sweep

    bo105 = load_aircraft("bo105")
    grid = dict(speed=range(0, 141, 10), mass=[2000.0, 2200.0, 2400.0],
                altitude=[0.0, 1000.0, 2000.0, 3000.0], cg_forward=[-0.05, 0.05])  # fmt: skip
    points = 15 * 3 * 4 * 2

    def rate(**options):
        began = time.perf_counter()
        study = sweep(bo105, grid["speed"], altitude=grid["altitude"], mass=grid["mass"],
                      cg_forward=grid["cg_forward"], **options)  # fmt: skip
        return points / (time.perf_counter() - began), int((study["failure"] != "").sum())

    sweep(bo105, [0.0, 80.0], scheduler="serial")  # load this process's compiled code
    serial, failed = rate(scheduler="serial")
    began = time.perf_counter()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:  # fmt: skip
        started = time.perf_counter() - began
        sweep(bo105, [0.0, 80.0], mass=[2000.0, 2300.0], scheduler=cluster.scheduler_address,
              lines_per_task=1)  # fmt: skip
        batched, _ = rate(scheduler=cluster.scheduler_address)
        per_line, _ = rate(scheduler=cluster.scheduler_address, lines_per_task=1)
        began = time.perf_counter()
        client.gather(client.map(_noop, range(2000), pure=False))
        noop_ms = (time.perf_counter() - began) / 2000 * 1e3
        compiled = sum(len(w["compiled"]) for w in client.run(cache_use).values())
    return {
        "points": points,
        "failed_points": failed,
        "serial_points_per_s": round(serial, 1),
        "local_2_workers_points_per_s": round(batched, 1),
        "local_2_workers_speedup": round(batched / serial, 2),
        "local_2_workers_one_line_tasks_points_per_s": round(per_line, 1),
        "task_points": TASK_POINTS,
        "dask_ms_per_noop_task": round(noop_ms, 3),
        "local_cluster_start_s": round(started, 2),
        "functions_compiled_by_workers": compiled,
        "aim_points_per_s_per_core": 2000,
    }


def generate_seconds() -> float:
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "derivation.generate", "--out", tmp],
            cwd=ROOT,
            check=True,
            capture_output=True,
        )
        return time.perf_counter() - start


def import_seconds() -> dict:
    code = "\n".join(
        [
            "import time",
            "start = time.perf_counter()",
            "from heliflight import kinematics as k, load_aircraft",
            "from heliflight.model import evaluate",
            "from heliflight.layout import PARAMETER, STATE",
            "x = STATE.vector()",
            "p = PARAMETER.vector(mass=1, roll_inertia=1, pitch_inertia=1, yaw_inertia=1)",
            "k.blade_element_acceleration(x, x, p, 0.0, 40.0, 0.0, 0.0, 0.0, 0.0, 4.0)",
            "k.rigid_body_derivatives(x, [0.0] * 6, p)",
            "evaluate(load_aircraft('bo105'), {'rotor_speed': 44.4}, {})",
            "print(time.perf_counter() - start)",
        ]
    )
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        times = []
        for _ in range(2):
            run = subprocess.run(
                [sys.executable, "-c", code], env=env, capture_output=True, text=True
            )
            if run.returncode != 0:
                raise RuntimeError(f"import benchmark failed:\n{run.stderr}")
            times.append(float(run.stdout))
    return {"cold_import_and_compile_s": round(times[0], 3), "cached_import_s": round(times[1], 3)}


def _cli_wall_seconds(args, env) -> float:
    """Wall time of one ``python -m heliflight ARGS`` process (raises if it fails)."""
    start = time.perf_counter()
    run = subprocess.run(
        [sys.executable, "-m", "heliflight", *args], env=env, capture_output=True, text=True
    )
    wall = time.perf_counter() - start
    if run.returncode != 0:
        raise RuntimeError(f"heliflight {' '.join(args)} failed:\n{run.stderr}")
    return wall


def startup_seconds(repeats=5) -> dict:
    """The first ``heliflight trim bo105 --speed 80`` on a fresh machine (a subprocess with an
    empty NUMBA_CACHE_DIR: every function it needs is compiled), then the same command and a
    ``rotor`` command with that cache filled (median of repeats). Python's bytecode cache is
    allowed (PYTHONDONTWRITEBYTECODE removed), as on a user's machine."""
    trim_args = ["trim", "bo105", "--speed", "80", "--json"]
    rotor_args = ["rotor", "bo105", "--mu", "0.2", "--theta0", "12", "--json"]
    with tempfile.TemporaryDirectory() as cache:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["NUMBA_CACHE_DIR"] = cache
        cold = _cli_wall_seconds(trim_args, env)
        cached = sorted(_cli_wall_seconds(trim_args, env) for _ in range(repeats))
        _cli_wall_seconds(rotor_args, env)  # compiles the rotor command's functions
        rotor = sorted(_cli_wall_seconds(rotor_args, env) for _ in range(repeats))
        python = sorted(
            _wall(lambda: subprocess.run([sys.executable, "-c", "import numba"], env=env))
            for _ in range(repeats)
        )
    return {
        "cold_start_trim_s": round(cold, 2),
        "cached_cli_trim_wall_s": round(cached[repeats // 2], 3),
        "cached_cli_rotor_wall_s": round(rotor[repeats // 2], 3),
        "python_import_numba_wall_s": round(python[repeats // 2], 3),
    }


def _wall(call) -> float:
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, default=Path("bench.json"))
    parser.add_argument(
        "--only",
        nargs="+",
        choices=list(SECTIONS),
        help="run only these sections (default: all)",
    )
    args = parser.parse_args(argv)
    report = {
        "machine": {
            "python": platform.python_version(),
            "processor": platform.machine(),
            "cpus": os.cpu_count(),
        }
    }
    for name in args.only or SECTIONS:
        if name == "jsbsim" and "accuracy" in report:  # the full model's speed, measured once
            result = _peer.peer_comparison(report["accuracy"])
        else:
            result = SECTIONS[name]()
        report |= result if name in MERGED else {name: result}
    atomic_write_text(args.out, json.dumps(report, indent=2) + "\n")
    if "evaluation" in report:
        print(f"{'function':32s} {'ns/call':>9s} {'ops':>6s} {'ns/op':>7s}")
        for name, row in report["evaluation"].items():
            ns, ops, per_op = row["ns_per_call"], row["operations"], row["ns_per_operation"]
            print(f"{name:32s} {ns:9.1f} {ops:6d} {per_op:7.3f}")
    for name, row in report.get("aircraft", {}).items():
        print(
            f"{name:32s} {row['ns_per_call']:9.1f} {row['operations']:6d} "
            f"(floor {row['floor_ns']} ns, ratio {row['ratio_to_floor']})"
        )
    for model, row in report.get("accuracy", {}).get("doublet_10_s_by_model", {}).items():
        print(f"accuracy-stated RK4 {model:20s} dt {row.get('dt_s')} s: "
              f"{row.get('times_real_time')} x real time")  # fmt: skip
    if "jsbsim" in report:
        print(f"{'jsbsim':40s} {report['jsbsim']}")
    sections = ("simulation", "trim", "study")
    for key, value in {k: v for name in sections for k, v in report.get(name, {}).items()}.items():
        print(f"{key:40s} {value}")
    for key in ("generate_s", "cold_import_and_compile_s", "cached_import_s", *STARTUP_KEYS):
        if key in report:
            print(f"{key:40s} {report[key]}")
    print(f"wrote {args.out}")
    return 0


SECTIONS = {
    "evaluation": evaluation_costs,
    "aircraft": aircraft_costs,
    "simulation": simulation_speeds,
    "trim": trim_costs,
    "blade_element": blade_element_speed,
    "study": study_speeds,
    "generate": lambda: {"generate_s": round(generate_seconds(), 3)},
    "import": import_seconds,
    "startup": startup_seconds,
    "accuracy": lambda: _peer.accuracy_stated_speeds(),
    "jsbsim": lambda: _peer.peer_comparison(),
}
MERGED = {"generate", "import", "startup"}  # their keys go to the top level of the report
STARTUP_KEYS = (
    "cold_start_trim_s",
    "cached_cli_trim_wall_s",
    "cached_cli_rotor_wall_s",
    "python_import_numba_wall_s",
)


if __name__ == "__main__":
    sys.exit(main())
