"""The flight-mechanics commands: ``trim``, ``linearize`` and ``derivatives`` (Padfield Ch. 4).

Degrees, knots and kW appear only here, at the edge; everything below is SI.
"""

import csv
import io
import json
import sys

import numpy as np

from heliflight import load_aircraft
from heliflight.aircraft import AircraftFileError
from heliflight.files import atomic_write, atomic_write_text
from heliflight.linearize import COLUMN_NAMES, CONTROL_NAMES, ROW_NAMES, linearize
from heliflight.trim import TrimError, trim, trim_sweep


def trim_summary(result) -> dict:
    """The documented JSON keys of a trim."""
    s, c = result.states, result.controls
    deg = np.degrees
    return {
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
    }


def _condition(args) -> dict:
    return dict(
        climb_rate=args.climb_rate,
        turn_rate_deg_s=args.turn_rate,
        sideslip_deg=args.sideslip,
        altitude=args.altitude,
    )


def _fail(command, error) -> int:
    print(f"heliflight {command}: {error}", file=sys.stderr)
    return 1 if isinstance(error, TrimError) else 2


def _print_table(title, values: dict):
    print(title)
    for key, value in values.items():
        text = f"{value:.6g}" if isinstance(value, float) else str(value)
        print(f"  {key:20s} {text}")


def trim_command(args) -> int:
    try:
        aircraft = load_aircraft(args.aircraft)
        result = trim(
            aircraft, args.speed, verbose=args.verbose, model=args.model, **_condition(args)
        )
    except (AircraftFileError, TrimError, ValueError) as error:
        return _fail("trim", error)
    summary = trim_summary(result)
    if args.json:
        print(json.dumps(summary))
    else:
        _print_table(f"{aircraft.name} trim at {args.speed:g} kt", summary)
    return 0


def linearize_command(args) -> int:
    try:
        aircraft = load_aircraft(args.aircraft)
        # The trim of the model the reduction linearises (the padfield variant's or the full).
        trimmed = "padfield" if args.reduction == "padfield" else "full"
        result = trim(aircraft, args.speed, verbose=args.verbose, model=trimmed, **_condition(args))
        model = linearize(aircraft, result, reduction=args.reduction)
    except (AircraftFileError, TrimError, ValueError) as error:
        return _fail("linearize", error)
    output = model.as_dict() | {"trim": trim_summary(result)}
    if args.json:
        print(json.dumps(output))
        return 0
    print(f"{aircraft.name} at {args.speed:g} kt: 8-state model, x = {list(model.states)}")
    np.set_printoptions(precision=4, suppress=True, linewidth=120)
    print("A =\n", model.A, "\nB =\n", model.B)
    for mode in model.modes:
        print(
            f"  {mode.name:24s} {mode.eigenvalue.real:9.4f} {mode.eigenvalue.imag:+9.4f}j"
            f"  damping {mode.damping:7.3f}  frequency {mode.frequency:7.3f} rad/s"
        )
    return 0


def simulate_command(args) -> int:
    from heliflight.inputs import parse
    from heliflight.results_io import save
    from heliflight.simulate import SimulationDiverged, simulate

    try:
        aircraft = load_aircraft(args.aircraft)
        inputs = [parse(spec) for spec in args.input]
        start = trim(aircraft, args.speed, **_condition(args))
        run = simulate(
            aircraft, start, inputs, args.duration, args.dt, not args.quiet, model=args.model
        )
    except (AircraftFileError, TrimError, SimulationDiverged, ValueError) as error:
        return _fail("simulate", error)
    written = [save(run, args.out, {"aircraft": aircraft.name, "speed_kt": args.speed})]
    if args.plot:
        written.append(plot_response(run, args.plot, f"{aircraft.name} at {args.speed:g} kt"))
    if not args.quiet:
        for path in written:
            print(f"wrote {path}")
    return 0


def plot_response(run, path, title):
    """Time histories like Padfield's Chapter 5 figures: controls, rates, attitudes, speeds."""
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
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 10), sharex=True)
    for ax, (kind, names, unit) in zip(axes, panels, strict=True):
        for name in names:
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


def parse_speeds(text: str) -> list[float]:
    """ "0:140:20" -> [0, 20, ..., 140]; "0,40,80" -> [0, 40, 80]."""
    try:
        if ":" in text:
            start, stop, step = (float(x) for x in text.split(":"))
            if step <= 0 or stop < start:
                raise ValueError
            return list(np.arange(start, stop + step / 2, step))
        return [float(x) for x in text.split(",")]
    except ValueError:
        raise ValueError(
            f"--speeds: got {text!r}, expected START:STOP:STEP (STEP > 0) or a comma list"
        ) from None


def derivatives_command(args) -> int:
    try:
        aircraft = load_aircraft(args.aircraft)
        speeds = parse_speeds(args.speeds)
        results = trim_sweep(aircraft, speeds, progress=not args.quiet, **_condition(args))
    except (AircraftFileError, TrimError, ValueError) as error:
        return _fail("derivatives", error)
    models = [linearize(aircraft, r, reduction=args.reduction) for r in results]
    paths = write_derivative_files(args.out, aircraft.name, speeds, models)
    if not args.quiet:
        for path in paths:
            print(f"wrote {path}")
    return 0


def write_derivative_files(out_dir, name, speeds, models, reference=None):
    """A CSV of the 8-state elements vs speed, plots of the main derivatives and the eigenvalue
    map (Padfield Appendix 4B style), with ``reference`` ({speed_kt: (A, B)}, e.g. Helisim's
    tables) overlaid as black points. Written atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["airspeed_kt", "matrix", "element", "value"])
    for speed, model in zip(speeds, models, strict=True):
        for i, row in enumerate(ROW_NAMES):
            for j, column in enumerate(COLUMN_NAMES):
                writer.writerow([f"{speed:g}", "A", f"{row}_{column}", f"{model.A[i, j]:.6g}"])
            for j, column in enumerate(CONTROL_NAMES):
                writer.writerow([f"{speed:g}", "B", f"{row}_{column}", f"{model.B[i, j]:.6g}"])
    table = atomic_write_text(out_dir / f"{name.lower()}_derivatives.csv", buffer.getvalue())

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
        out_dir / f"{name.lower()}_derivatives.png",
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
        out_dir / f"{name.lower()}_eigenvalues.png",
        lambda tmp: fig.savefig(tmp, format="png", dpi=100),
    )
    plt.close(fig)
    return [table, plot, roots]


__all__ = [
    "derivatives_command",
    "linearize_command",
    "simulate_command",
    "trim_command",
    "trim_summary",
]
