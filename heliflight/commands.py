"""The flight-mechanics commands: ``trim``, ``linearize``, ``derivatives``, ``simulate`` and
``demo`` (Padfield Ch. 4 and 5).

Degrees, knots and kW appear only here, at the edge; everything below is SI. The commands raise
the documented exceptions (heliflight.errors, TrimError, SimulationDiverged); heliflight.cli
turns each into one line. Inputs and output paths are checked before any computation.
"""

import csv
import io
import json
import shutil
import sys
from pathlib import Path

import numpy as np

from heliflight import load_aircraft
from heliflight.errors import InputError
from heliflight.files import (
    atomic_write,
    atomic_write_text,
    check_output_dir,
    check_output_file,
    inside,
    safe_name,
)
from heliflight.limits import describe_flags
from heliflight.linearize import COLUMN_NAMES, CONTROL_NAMES, ROW_NAMES, linearize
from heliflight.modes import format_eigenvalue
from heliflight.trim import trim, trim_sweep
from heliflight.units import KNOT


def trim_summary(result) -> dict:
    """The documented JSON keys of a trim."""
    s, c = result.states, result.controls
    deg = np.degrees
    return (
        {
            "theta0_deg": float(deg(c["collective_pitch"])),
            "theta1s_deg": float(deg(c["longitudinal_cyclic"])),
            "theta1c_deg": float(deg(c["lateral_cyclic"])),
            "theta0T_deg": float(deg(c["tail_rotor_collective"])),
            "pitch_deg": float(deg(s["pitch_attitude"])),
            "roll_deg": float(deg(s["roll_attitude"])),
            "beta0_deg": float(deg(s["coning"])),
            "beta1c_deg": float(deg(s["longitudinal_flapping"])),
            "beta1s_deg": float(deg(s["lateral_flapping"])),
            "lambda0": s["uniform_inflow"],
            "power_kw": result.outputs["power_required"] / 1e3,
            "rotor_speed_rad_s": s["rotor_speed"],
            "converged": result.converged,
            "power_state": result.flags.get("power_state", "powered"),
            "beyond_travel": sorted(result.flags.get("beyond_travel", {})),
        }
        | (
            {"ground_velocity_m_s": [result.ground_velocity[k] for k in ("north", "east", "down")]}
            if getattr(result, "wind", None) is not None
            else {}
        )
        | (_periodic_summary(result) if getattr(result, "harmonics", None) else {})
    )


def _periodic_summary(result) -> dict:
    """A periodic (Level 2) trim's blade motion (heliflight.periodic_trim): each blade's
    harmonics and the mean multiblade coordinates [deg], the residual and iterations."""
    deg = np.degrees
    return {
        "model": result.model,
        "blade_harmonics_deg": {
            str(k): {h: float(deg(v)) for h, v in c.items()} for k, c in result.harmonics.items()
        },
        "multiblade_deg": {k: float(deg(v)) for k, v in result.multiblade.items()},
        "residual": result.residual_norm,
        "iterations": result.iterations,
        "steps_per_revolution": result.steps_per_revolution,
    }


def _condition(args) -> dict:
    return dict(
        climb_rate=args.climb_rate,
        turn_rate_deg_s=args.turn_rate,
        sideslip_deg=args.sideslip,
        altitude=args.altitude,
        allow_beyond_travel=getattr(args, "allow_beyond_travel", False),
        wind=_steady_wind(args),
    )


def _steady_wind(args):
    """The steady heliflight.wind.Wind of --wind / --wind-profile, or None."""
    from heliflight import wind

    if getattr(args, "wind", None) is None:
        if getattr(args, "wind_profile", "uniform") != "uniform":
            raise InputError("--wind-profile: given without --wind, expected --wind too")
        return None
    return wind.Wind(wind.parse_steady(args.wind, args.wind_profile))


def _wind(args, steady):
    """The whole wind of a simulation: the trim's steady wind, --gust and --turbulence."""
    from heliflight import wind

    gusts = tuple(wind.parse_gust(text) for text in args.gust)
    turbulence = None
    if args.turbulence is not None:
        turbulence = wind.parse_turbulence(args.turbulence, args.seed)
    if steady is None and not gusts and turbulence is None:
        return None
    return wind.Wind(steady.steady if steady else None, gusts, turbulence)


def _notes(command, result):
    """One line on stderr for each flag of a trim (autorotative, beyond travel)."""
    airspeed, path = result.condition["airspeed"], result.condition["flight_path_angle"]
    where = f"at {airspeed / KNOT:.4g} kt"
    if abs(abs(path) - np.pi / 2) < 1e-12:  # vertical flight: the airspeed is the climb rate
        where = f"in vertical {'climb' if path > 0 else 'descent'} at {airspeed:.4g} m/s"
    for note in describe_flags(result.flags):
        print(f"heliflight {command}: note: {where}, {note}", file=sys.stderr)


def _print_table(title, values: dict):
    print(title)
    for key, value in values.items():
        text = f"{value:.6g}" if isinstance(value, float) else str(value)
        print(f"  {key:20s} {text}")


def trim_command(args) -> int:
    aircraft = load_aircraft(args.aircraft)
    result = trim(aircraft, args.speed, verbose=args.verbose, model=args.model, **_condition(args))
    _notes("trim", result)
    summary = trim_summary(result)
    if args.json:
        print(json.dumps(summary))
    elif getattr(result, "harmonics", None):
        flat = {k: v for k, v in summary.items() if not isinstance(v, dict)}
        _print_table(f"{aircraft.name} trim at {args.speed:g} kt ({result.model})", flat)
        print(result.summary_line())
    else:
        _print_table(f"{aircraft.name} trim at {args.speed:g} kt", summary)
    return 0


def linearize_command(args) -> int:
    aircraft = load_aircraft(args.aircraft)
    if args.bode:
        check_output_file(args.bode, "--bode")
    # The trim of the model the reduction linearises (the padfield variant's or the full one);
    # --model: that model's own trim and linearisation (blade_element: periodic, averaged).
    reduction = args.model if args.model is not None else args.reduction
    trimmed = args.model or ("padfield" if args.reduction == "padfield" else "full")
    result = trim(aircraft, args.speed, verbose=args.verbose, model=trimmed, **_condition(args))
    _notes("linearize", result)
    model = linearize(aircraft, result, reduction=reduction)
    output = model.as_dict() | {"trim": trim_summary(result)}
    if args.bode:
        from heliflight.linear_systems import plot_bode

        title = f"{aircraft.name} at {args.speed:g} kt, {reduction} 8-state model"
        written = plot_bode(model, args.bode, title)
        print(f"wrote {written}", file=sys.stderr if args.json else sys.stdout)
    if args.json:
        print(json.dumps(output))
        return 0
    print(f"{aircraft.name} at {args.speed:g} kt: 8-state model, x = {list(model.states)}")
    np.set_printoptions(precision=4, suppress=True, linewidth=120)
    print("A =\n", model.A, "\nB =\n", model.B)
    for mode in model.modes:
        print(
            f"  {mode.name:24s} {format_eigenvalue(mode.eigenvalue, 4, width=9)}"
            f"  damping {mode.damping:7.3f}  frequency {mode.frequency:7.3f} rad/s"
        )
    return 0


def simulate_command(args) -> int:
    from heliflight.inputs import parse
    from heliflight.results_io import save
    from heliflight.simulate import check_steps, integrated, simulate
    from heliflight.variants import PERIODIC

    try:
        check_steps(args.duration, args.dt)
    except InputError as error:
        raise InputError(f"--duration/--dt: {error}") from None
    inputs = []
    for spec in args.input:
        source = parse(spec)
        source.check_run(args.duration, args.dt, f"--input {spec!r}")
        inputs.append(source)
    integrated(args.model, args.attitude)  # a bad --model or --attitude fails before any work
    if args.plot and Path(args.plot).resolve() == Path(args.out).resolve():
        raise InputError(f"--plot: {args.plot} is also --out; expected two different files")
    aircraft = load_aircraft(args.aircraft)
    check_output_file(args.out, "--out")
    if args.plot:
        check_output_file(args.plot, "--plot")
    condition = _condition(args)
    field = _wind(args, condition["wind"])
    # A model with individual blades starts from its periodic trim (on the orbit at psi_R = 0).
    periodic = args.model if args.model in PERIODIC else "full"
    start = trim(aircraft, args.speed, model=periodic, **condition)
    _notes("simulate", start)
    run = simulate(
        aircraft,
        start,
        inputs,
        args.duration,
        args.dt,
        not args.quiet,
        model=args.model,
        attitude=args.attitude,
        wind=field,
    )
    note = run.vortex_ring_note()
    if note:
        print(f"heliflight simulate: note: {note}", file=sys.stderr)
    written = [save(run, args.out, {"aircraft": aircraft.name, "speed_kt": args.speed})]
    if args.plot:
        written.append(plot_response(run, args.plot, f"{aircraft.name} at {args.speed:g} kt"))
    if not args.quiet:
        for path in written:
            print(f"wrote {path}")
    return 0


def run_command(args) -> int:
    """heliflight run SCENARIO [--out DIR]: a scenario file (heliflight.scenario)."""
    from heliflight.scenario import SHIPPED, events_summary, run

    path = Path(args.scenario)
    if not path.exists() and (SHIPPED / f"{args.scenario}.toml").exists():
        path = SHIPPED / f"{args.scenario}.toml"
    result, written = run(
        path, args.out, not args.quiet, duration=args.duration, aircraft=args.aircraft
    )
    note = result.vortex_ring_note()
    if note:
        print(f"heliflight run: note: {note}", file=sys.stderr)
    if not args.quiet:
        altitude = -result.state("down_position")[-1]
        summary = events_summary(result)
        print(
            f"{path.stem}: {result.time[-1]:g} s simulated, final altitude {altitude:.1f} m"
            + (f"; events: {summary}" if summary else "")
        )
        if not written:
            print("no files written (give --out and an [outputs] table)")
        for item in written:
            print(f"wrote {item}")
    return 0


def plot_response(run, path, title, heights=False):
    """Time histories like Padfield's Chapter 5 figures: controls, rates, attitudes, speeds;
    with ``heights`` also the altitude [m] and the rotor speed [rad/s] (scenarios)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = (
        (
            "demand",
            ("collective_pitch", "longitudinal_cyclic", "lateral_cyclic", "tail_rotor_collective"),
            "deg",
        ),
        ("state", ("roll_rate", "pitch_rate", "yaw_rate"), "deg/s"),
        ("state", ("roll_attitude", "pitch_attitude", "heading"), "deg"),
        ("state", ("forward_velocity", "lateral_velocity", "vertical_velocity"), "m/s"),
    )
    if heights:
        panels += (("altitude", ("altitude",), "m"), ("state", ("rotor_speed",), "rad/s"))
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 10 + 3 * heights), sharex=True)
    for ax, (kind, names, unit) in zip(axes, panels, strict=True):
        for name in names:
            if kind == "altitude":
                ax.plot(run.time, -run.state("down_position"), label=name)
                continue
            values = run.demand(name) if kind == "demand" else run.state(name)
            ax.plot(run.time, np.degrees(values) if unit.startswith("deg") else values, label=name)
        ax.set_ylabel(unit)
        ax.grid(True)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("time [s]")
    axes[0].set_title(title)
    fig.tight_layout()
    written = atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=100))
    plt.close(fig)
    return written


def sweep_command(args) -> int:
    from heliflight.cli import MAX_SWEEP_POINTS
    from heliflight.study import OUTPUTS, save_study, sweep

    values = {}
    for name, (bounds, unit, _default) in args.ranges.items():
        text = getattr(args, name.replace("-", "_"))
        if text is None:
            continue
        noun = "speed" if name == "speed" else "value"
        values[name] = parse_speeds(text, bounds, MAX_SWEEP_POINTS, f"--{name}", unit, noun)
    points = int(np.prod([len(v) for v in values.values()]))
    if points > 100 * MAX_SWEEP_POINTS:
        raise InputError(f"the grid has {points} points, more than {100 * MAX_SWEEP_POINTS}")
    outputs = tuple(o.strip() for o in args.outputs.split(",") if o.strip())
    unknown = sorted(set(outputs) - set(OUTPUTS))
    if unknown or not outputs:
        raise InputError(f"--outputs: got {args.outputs!r}, expected a comma list of {OUTPUTS}")
    out = Path(args.out)
    if out.suffix not in (".nc", ".zarr"):
        raise InputError(f"--out: got {args.out}, expected a .nc or .zarr path")
    if out.suffix == ".zarr" and out.is_dir():  # an existing store is replaced, nothing else
        if not any((out / name).exists() for name in (".zgroup", "zarr.json")):
            raise InputError(f"--out: {out} is a folder but not a Zarr store")
        check_output_dir(out.parent, "--out")
    else:
        check_output_file(out, "--out")
    lines_per_task = args.lines_per_task
    if lines_per_task is not None and lines_per_task != int(lines_per_task):
        raise InputError(f"--lines-per-task: got {lines_per_task:g}, expected a whole number")
    plot_of = _plot_of(args.plot_of, outputs) if args.plot else None
    for name in plot_of[1:] if plot_of else ():
        if len(values.get(name.replace("_", "-"), ())) < 2:
            raise InputError(
                f"--plot-of: {name} is not swept (one value); expected two swept dimensions"
            )
    if args.plot:
        check_output_file(args.plot, "--plot")
    aircraft = load_aircraft(args.aircraft)
    checkpoint = out.with_name(f".{out.name}.partial.zarr")  # beside --out, resumed if there
    if args.fresh:
        shutil.rmtree(checkpoint, ignore_errors=True)
    elif checkpoint.exists() and not args.quiet:
        print(f"resuming the interrupted study in {checkpoint}", file=sys.stderr)
    try:
        study = sweep(
            aircraft,
            values["speed"],
            altitude=values["altitude"],
            mass=values.get("mass"),
            cg_forward=values["cg-forward"],
            climb_rate=values["climb-rate"],
            turn_rate=values["turn-rate"],
            sideslip=values["sideslip"],
            outputs=outputs,
            reduction=args.reduction,
            scheduler=args.scheduler,
            progress=not args.quiet,
            checkpoint=checkpoint,
            lines_per_task=None if lines_per_task is None else int(lines_per_task),
        )
    except KeyboardInterrupt:
        if checkpoint.exists():
            print(f"interrupted: the same command resumes from {checkpoint}", file=sys.stderr)
        raise
    written = save_study(study, args.out)
    shutil.rmtree(checkpoint, ignore_errors=True)
    failed = int((study["failure"] != "").sum())
    if not args.quiet:
        print(f"wrote {written}: {points} points, {failed} failed (see its 'failure' variable)")
    if plot_of:
        from heliflight.study_plots import plot_study

        output, x, y = plot_of
        others = {d: study[d].values[0] for d in study[output].dims if d not in (x, y)}
        select = {d: str(v) for d, v in others.items() if study.sizes[d] > 1}
        picture = plot_study(study, output, x, y, args.plot, select=select)
        if not args.quiet:
            print(f"wrote {picture}")
    return 0


def _plot_of(text, outputs):
    """ "power_required:speed:mass" -> (output, x, y), checked before the study runs: a
    variable the study will have (a trim quantity, or A, B or eigenvalue_real/imag when
    ``outputs`` ask for them) and two swept dimensions; else InputError."""
    from heliflight.study import DIMENSIONS, study_variables

    parts = text.split(":")
    if len(parts) != 3 or not all(parts):
        raise InputError(
            f"--plot-of: got {text!r}, expected OUTPUT:X:Y, e.g. power_required:speed:mass"
        )
    variables = study_variables(outputs)
    if parts[0] not in variables:
        raise InputError(f"--plot-of: got output {parts[0]!r}, expected one of {variables}")
    for name in parts[1:]:
        if name not in DIMENSIONS:
            raise InputError(
                f"--plot-of: got dimension {name!r}, expected one of {', '.join(DIMENSIONS)}"
            )
    return tuple(parts)


def plot_study_command(args) -> int:
    """heliflight plot-study: a contour or carpet plot of a saved study."""
    import xarray as xr

    from heliflight.study_plots import plot_study

    store = Path(args.store)
    if store.suffix not in (".nc", ".zarr") or not store.exists():
        raise InputError(f"STORE: got {args.store}, expected an existing .nc file or .zarr store")
    check_output_file(args.out, "--out")
    select = {}
    for text in args.select:
        name, sep, value = text.partition("=")
        if not sep or not name or not value:
            raise InputError(f"--select: got {text!r}, expected DIMENSION=VALUE")
        select[name.strip()] = value.strip()
    try:
        if store.suffix == ".zarr":
            study = xr.open_zarr(store).load()
        else:
            study = xr.open_dataset(store, engine="scipy").load()
    except (OSError, ValueError, KeyError) as error:
        raise InputError(f"STORE: cannot read {store} as a study: {error}") from None
    if "failure" not in study:
        raise InputError(f"STORE: {store} is not a heliflight study (no 'failure' variable)")
    written = plot_study(study, args.output, args.x, args.y, args.out, select, args.carpet)
    print(f"wrote {written}")
    return 0


def parse_speeds(
    text: str, bounds=(0.0, 300.0), max_points=1000, option="--speeds", unit="kt", noun="speed"
) -> list[float]:
    """ "0:140:20" -> [0, 20, ..., 140]; "0,40,80" -> [0, 40, 80]. Raises InputError (naming
    ``option``) unless every value is finite and within ``bounds`` [``unit``], the list
    non-empty, in increasing order and at most ``max_points`` long."""
    expected = (
        f"expected START:STOP:STEP (STOP >= START, STEP > 0) or an increasing comma list, "
        f"{noun}s in [{bounds[0]:g}, {bounds[1]:g}] {unit}, at most {max_points} points"
    )
    try:
        if ":" in text:
            start, stop, step = (float(x) for x in text.split(":"))
            if not all(np.isfinite((start, stop, step))) or step <= 0 or stop < start:
                raise ValueError
            if (stop - start) / step + 1 > max_points:
                raise ValueError
            count = int(np.floor((stop - start) / step + 1e-9)) + 1
            speeds = [start + k * step for k in range(count)]
        else:
            speeds = [float(x) for x in text.split(",")]
    except ValueError:
        raise InputError(f"{option}: got {text!r}, {expected}") from None
    if not speeds or len(speeds) > max_points:
        raise InputError(f"{option}: got {text!r} ({len(speeds)} points), {expected}")
    for speed in speeds:
        if not (np.isfinite(speed) and bounds[0] <= speed <= bounds[1]):
            raise InputError(f"{option}: got {text!r} ({noun} {speed:g} {unit}), {expected}")
    if any(b <= a for a, b in zip(speeds, speeds[1:], strict=False)):
        raise InputError(f"{option}: got {text!r} (not increasing), {expected}")
    return speeds


def _failure_reason(error) -> str:
    return str(error).strip().splitlines()[0].removesuffix("; scaled residuals:")


def derivatives_command(args) -> int:
    from heliflight.cli import MAX_SWEEP_POINTS, SPEED_KT

    speeds = parse_speeds(args.speeds, SPEED_KT, MAX_SWEEP_POINTS)
    aircraft = load_aircraft(args.aircraft)
    check_output_dir(args.out, "--out")
    failures = []
    results = trim_sweep(
        aircraft, speeds, progress=not args.quiet, failures=failures, **_condition(args)
    )
    failed = {speed for speed, _ in failures}
    good, models, branches = [], [], []
    for speed, result in zip([s for s in speeds if s not in failed], results, strict=True):
        try:
            models.append(linearize(aircraft, result, reduction=args.reduction))
        except (ValueError, ArithmeticError, np.linalg.LinAlgError) as error:
            failures.append((speed, error))
            continue
        good.append(speed)
        branches.append(branch_flag(result))
        _notes("derivatives", result)
    failures.sort(key=lambda item: item[0])
    paths = []
    if good:
        paths += write_derivative_files(args.out, aircraft.name, good, models, None, branches)
    if failures:
        paths.append(write_failures(args.out, aircraft.name, failures))
        for speed, error in failures:
            print(
                f"heliflight derivatives: {speed:g} kt failed: {_failure_reason(error)}",
                file=sys.stderr,
            )
            if args.verbose:
                print(str(error), file=sys.stderr)
    if not args.quiet:
        for path in paths:
            print(f"wrote {path}")
    if not good:
        print(f"heliflight derivatives: no point of {args.speeds!r} trimmed", file=sys.stderr)
        return 1
    return 1 if failures else 0


def write_failures(out_dir, name, failures):
    """A CSV of the sweep points that failed and why (airspeed_kt, error, reason)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["airspeed_kt", "error", "reason"])
    for speed, error in failures:
        writer.writerow([f"{speed:g}", type(error).__name__, _failure_reason(error)])
    return atomic_write_text(inside(out_dir, f"{safe_name(name)}_failures.csv"), buffer.getvalue())


def hq_command(args) -> int:
    """heliflight hq (heliflight.hq_report)."""
    from heliflight.hq_report import hq_command as run

    return run(args)


def identify_command(args) -> int:
    """heliflight identify (heliflight.identification)."""
    from heliflight.identification import identify_command as run

    return run(args)


def demo_command(args) -> int:
    from heliflight.demo import run_demo

    load_aircraft(args.aircraft)  # a bad name fails in one line before any work
    check_output_dir(args.out, "--out")
    for path in run_demo(args.out, args.aircraft, reduction=args.reduction):
        print(f"wrote {path}")
    return 0


def branch_flag(result) -> str:
    """The derivatives CSV's second_branch entry of a sweep's trim: "" (none found, or not
    checked), else the other solution's largest difference from the branch followed, e.g.
    "collective_pitch +9.77 deg" (heliflight.trim.second_branch)."""
    other = result.flags.get("second_branch")
    return f"{other['largest_difference']} {other['difference_deg']:+.3g} deg" if other else ""


def write_derivative_files(out_dir, name, speeds, models, reference=None, branches=None):
    """A CSV of the 8-state elements vs speed, plots of the main derivatives and the eigenvalue
    map (Padfield Appendix 4B style), with ``reference`` ({speed_kt: (A, B)}, e.g. Helisim's
    tables) overlaid as black points. ``branches``: the CSV's second_branch column per speed
    (branch_flag; default empty). Written atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["airspeed_kt", "matrix", "element", "value", "second_branch"])
    branches = [""] * len(speeds) if branches is None else branches
    for speed, model, flag in zip(speeds, models, branches, strict=True):
        for i, row in enumerate(ROW_NAMES):
            for j, column in enumerate(COLUMN_NAMES):
                value = f"{model.A[i, j]:.6g}"
                writer.writerow([f"{speed:g}", "A", f"{row}_{column}", value, flag])
            for j, column in enumerate(CONTROL_NAMES):
                value = f"{model.B[i, j]:.6g}"
                writer.writerow([f"{speed:g}", "B", f"{row}_{column}", value, flag])
    out_dir, stem = Path(out_dir), safe_name(name)
    table = atomic_write_text(inside(out_dir, f"{stem}_derivatives.csv"), buffer.getvalue())

    main = ("X_u", "Z_w", "M_u", "M_w", "M_q", "Y_v", "L_v", "L_p", "N_v", "N_r")
    fig, axes = plt.subplots(2, 5, figsize=(14, 5.5), sharex=True)
    for ax, key in zip(axes.flat, main, strict=True):
        ax.plot(speeds, [m.derivatives[key] for m in models], "o-", label="heliflight")
        if reference:
            from heliflight.validation import element

            points = sorted(reference)
            values = [element(*reference[s], key) for s in points]
            ax.plot(points, values, "ko", mfc="none", label="reference (Helisim)")
        ax.set_title(key)
        ax.grid(True)
    axes.flat[0].legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("airspeed [kt]")
    fig.suptitle(f"{name}: stability derivatives (8-state model, SI per unit mass/inertia)")
    fig.tight_layout()
    plot = atomic_write(
        inside(out_dir, f"{stem}_derivatives.png"),
        lambda tmp: fig.savefig(tmp, format="png", dpi=100),
    )
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 5))
    colours = plt.cm.viridis(np.linspace(0, 1, len(models)))
    for speed, model, colour in zip(speeds, models, colours, strict=True):
        ax.plot(
            model.eigenvalues.real, model.eigenvalues.imag, "o", color=colour, label=f"{speed:g} kt"
        )
    ax.axvline(0, color="k", lw=0.8)
    ax.set(xlabel="real [1/s]", ylabel="imaginary [rad/s]", title=f"{name}: eigenvalues vs speed")
    ax.grid(True)
    ax.legend(fontsize=7)
    fig.tight_layout()
    roots = atomic_write(
        inside(out_dir, f"{stem}_eigenvalues.png"),
        lambda tmp: fig.savefig(tmp, format="png", dpi=100),
    )
    plt.close(fig)
    return [table, plot, roots]


__all__ = [
    "demo_command",
    "derivatives_command",
    "linearize_command",
    "simulate_command",
    "plot_study_command",
    "sweep_command",
    "trim_command",
    "trim_summary",
]
