"""Command line: ``heliflight demo``, ``rotor``, ``trim``, ``linearize``, ``derivatives``,
``simulate``, ``hq``.

Every bad input is answered in one line naming the option (or file, or field), the value and
what was expected; no traceback escapes (``--verbose`` shows the detail: the trim's residual
table, the traceback of an internal error). Numeric options are checked when they are parsed:
finite, and within the ranges below. Output paths are checked before any computation. Ctrl-C
exits with one line and status 130 (SIGTERM: 143), removing any half-written file.

Exit status: 0 done, 1 the computation failed honestly (a trim that does not converge or that
the aircraft cannot fly, a simulation that diverged), 2 bad input, 3 an internal error (a bug:
please report it with the ``--verbose`` output), 130/143 interrupted.
"""

import argparse
import json
import math
import signal
import sys
import warnings
from pathlib import Path

from heliflight.limits import ALTITUDE, CLIMB_RATE, SIDESLIP, SPEED_KT, TURN_RATE
from heliflight.reductions import DEFAULT_REDUCTION, REDUCTIONS, STUDY_OUTPUTS

# Ranges of the command-line options: the flight condition's from heliflight.limits (which
# trim checks too), and the RK4 step's.
DT = (1e-5, 0.05)  # s, RK4 step
MAX_SWEEP_POINTS = 1000


def _fmt(x: float) -> str:
    return f"{x:g}"


def number(low=None, high=None, *, above=None, unit=""):
    """An argparse type: a finite float within [low, high] (or > above), else a one-line
    argparse error naming the option, the value and the range."""
    if above is not None:
        expected = f"a finite number > {_fmt(above)}"
    elif low is not None and high is not None:
        expected = f"a finite number in [{_fmt(low)}, {_fmt(high)}]"
    else:
        expected = "a finite number"
    if high is not None and above is not None:
        expected += f" and <= {_fmt(high)}"
    expected += f" {unit}" if unit else ""

    def convert(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"got {text!r}, expected {expected}") from None
        bad = not math.isfinite(value)
        bad = bad or (low is not None and value < low) or (high is not None and value > high)
        bad = bad or (above is not None and not value > above)
        if bad:
            raise argparse.ArgumentTypeError(f"got {text!r}, expected {expected}")
        return value

    convert.__name__ = "number"
    return convert


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage block)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: {message} (see {self.prog} --help)\n")


def _range_help(text, bounds, unit):
    return f"{text} [{unit}], {_fmt(bounds[0])} to {_fmt(bounds[1])}"


def _verbose(cmd, text="detail of failures: residual tables, tracebacks"):
    cmd.add_argument("--verbose", action="store_true", help=text)


def _reduction(cmd):
    cmd.add_argument(
        "--reduction",
        default=DEFAULT_REDUCTION,
        help="what the 8-state model assumes of the rotor and inflow: "
        + " or ".join(sorted(REDUCTIONS))
        + f" (default {DEFAULT_REDUCTION}: Padfield's 8-state model; heliflight.linearize), or "
        "a variant's name (e.g. lag) to linearise that model at its own trim",
    )


def _flight_commands(commands):
    """heliflight trim / linearize / derivatives / simulate (Padfield Ch. 4 and 5)."""
    from heliflight.limits import MAX_SAMPLES

    helps = {
        "trim": "trim the aircraft in a steady flight condition",
        "linearize": "trim, then the 8-state linear model and its modes",
        "derivatives": "8-state derivatives and eigenvalues over a speed sweep (CSV and plots)",
        "simulate": "trim, then simulate a response to pilot inputs (NetCDF, optional plot)",
        "hq": "trim, then ADS-33 bandwidth, phase delay, Levels and mode checks (chart PNG)",
        "identify": "trim, simulate a frequency sweep, identify the response (with the linear "
        "model's; PNG, JSON)",
    }
    speed = number(*SPEED_KT, unit="kt")
    for name, text in helps.items():
        cmd = commands.add_parser(name, help=text)
        cmd.add_argument("aircraft", help="aircraft name or TOML path")
        if name in ("linearize", "derivatives"):
            _reduction(cmd)
        if name == "linearize":
            cmd.add_argument(
                "--model",
                default=None,
                help="linearise this model at its own trim instead (--reduction is then "
                "unused): blade_element, the Level 2 rotor, is trimmed to its periodic "
                "solution and linearised averaged over a revolution in multiblade coordinates "
                "(heliflight.periodic_trim), its rotor eliminated quasi-statically",
            )
            cmd.add_argument(
                "--bode",
                type=Path,
                default=None,
                help="PNG of the Bode plots of the attitude, rate and climb-rate responses to "
                "each control (heliflight.linear_systems)",
            )
        if name == "hq":
            cmd.add_argument("--out", type=Path, default=None, help="folder for the chart PNG")
            cmd.add_argument(
                "--order",
                default="full",
                help="full (default: rotor and actuator lags, which make the phase delay) or 8",
            )
        if name == "derivatives":
            cmd.add_argument(
                "--speeds",
                default="0:140:20",
                help=f"START:STOP:STEP or a comma list [kt], within {SPEED_KT}, at most "
                f"{MAX_SWEEP_POINTS} points",
            )
            cmd.add_argument("--out", type=Path, default=Path("out"), help="output folder")
            cmd.add_argument("--quiet", action="store_true", help="no progress bar or listing")
            _verbose(cmd)
        elif name == "identify":
            _identify_options(cmd, speed)
        elif name == "simulate":
            cmd.add_argument(
                "--speed", type=speed, required=True, help=_range_help("airspeed", SPEED_KT, "kt")
            )
            cmd.add_argument(
                "--input",
                action="append",
                default=[],
                help="KIND:CHANNEL:AMPLITUDE_DEG:DURATION[:START], e.g. doublet:lateral:1:1 "
                "(finite amplitude, start within the run, duration at least one step)",
            )
            cmd.add_argument(
                "--duration",
                type=number(above=0.0, unit="s"),
                default=10.0,
                help=f"length [s], a whole number of steps, at most {MAX_SAMPLES} steps",
            )
            cmd.add_argument(
                "--dt",
                type=number(*DT, unit="s"),
                default=0.005,
                help=_range_help("RK4 step", DT, "s"),
            )
            cmd.add_argument(
                "--model",
                default="full",
                help="full (default) or a variant: fixed_speed, quasi_steady_flap, padfield, "
                "static_inflow, lag, blade_element (Level 2: individual blades; use an azimuth "
                "step of 10 deg or less) (heliflight.variants.MODELS); it starts from the full "
                "model's trim (padfield from its own)",
            )
            cmd.add_argument(
                "--attitude",
                default=None,
                help="quaternion (the default where the model has a quaternion form: the full "
                "model) or euler (Euler angles integrated; stops beyond 85 deg of pitch or roll)",
            )
            cmd.add_argument(
                "--gust",
                action="append",
                default=[],
                help="1-cosine gust SPEED_KT/FROM_DEG/UP_KT:GRADIENT_M:START_S (MIL-F-8785C "
                "Sec. 3.7.4; the cg meets it at START_S), e.g. 0/0/10:30:1",
            )
            cmd.add_argument(
                "--turbulence",
                default=None,
                help="FORM:INTENSITY[:SCALE_M]: dryden or vonkarman, light|moderate|severe "
                "(MIL-F-8785C low altitude, 10-1000 ft above the ground) or an rms velocity "
                "[m/s] with an optional scale length",
            )
            cmd.add_argument(
                "--seed", type=int, default=0, help="seed of the turbulence (reproducible)"
            )
            cmd.add_argument("--out", type=Path, default=Path("run.nc"), help="NetCDF file")
            cmd.add_argument("--plot", type=Path, default=None, help="PNG of the response")
            cmd.add_argument("--quiet", action="store_true", help="no progress bar or listing")
            _verbose(cmd)
        else:
            cmd.add_argument(
                "--speed",
                type=speed,
                required=name != "hq",
                help=_range_help("airspeed", SPEED_KT, "kt"),
            )
            if name == "hq":
                cmd.add_argument(
                    "--speeds",
                    default=None,
                    help="instead of --speed: START:STOP:STEP or a comma list [kt], at most 50; "
                    "adds the time-domain metrics, a table (CSV in --out) and charts over speed",
                )
            cmd.add_argument("--json", action="store_true", help="print one JSON object")
            _verbose(cmd, "residuals per iteration; the residual table of a failed trim")
            if name == "trim":
                cmd.add_argument(
                    "--model",
                    default="full",
                    help="the model to trim: full (default) or a variant, e.g. padfield (the "
                    "model of Padfield's tables; heliflight.variants.MODELS), or blade_element "
                    "(the Level 2 rotor: a periodic trim, with the blade motion's harmonics)",
                )
        cmd.add_argument(
            "--climb-rate",
            type=number(*CLIMB_RATE, unit="m/s"),
            default=0.0,
            help=_range_help("rate of climb", CLIMB_RATE, "m/s"),
        )
        cmd.add_argument(
            "--turn-rate",
            type=number(*TURN_RATE, unit="deg/s"),
            default=0.0,
            help=_range_help("turn rate", TURN_RATE, "deg/s"),
        )
        cmd.add_argument(
            "--sideslip",
            type=number(*SIDESLIP, unit="deg"),
            default=0.0,
            help=_range_help("sideslip", SIDESLIP, "deg"),
        )
        cmd.add_argument(
            "--altitude",
            type=number(*ALTITUDE, unit="m"),
            default=0.0,
            help=_range_help("altitude, ISA troposphere", ALTITUDE, "m"),
        )
        cmd.add_argument(
            "--wind",
            default=None,
            help="steady wind SPEED_KT/FROM_DEG[/UP_KT] (the speed is then the airspeed; the "
            "trim heads north and reports its ground velocity)",
        )
        cmd.add_argument(
            "--wind-profile",
            default="uniform",
            help="shear of --wind with height above the ground: uniform (default), log "
            "(MIL-F-8785C) or power (1/7); the speed is that at 20 ft",
        )
        cmd.add_argument(
            "--allow-beyond-travel",
            action="store_true",
            help="flag, instead of refusing, a trim beyond the aircraft's control travel",
        )


def _identify_options(cmd, speed):
    """heliflight identify (heliflight.identification)."""
    from heliflight.identification import AXES, DEFAULT_AMPLITUDE
    from heliflight.inputs import DEFAULT_CHIRP_BAND

    cmd.add_argument(
        "--speed", type=speed, required=True, help=_range_help("airspeed", SPEED_KT, "kt")
    )
    cmd.add_argument("--axis", required=True, help=" | ".join(AXES) + " (control -> rate)")
    cmd.add_argument(
        "--model",
        default="full",
        help="full (default) or a variant (--model of "
        "simulate); the overlay is that model's linearisation",
    )
    cmd.add_argument(
        "--amplitude",
        type=number(above=0.0, high=5.0, unit="deg"),
        default=math.degrees(DEFAULT_AMPLITUDE),
        help="chirp amplitude [deg of blade pitch], at most 5 (default %(default).2g)",
    )
    cmd.add_argument(
        "--band",
        default=f"{DEFAULT_CHIRP_BAND[0]:g}:{DEFAULT_CHIRP_BAND[1]:g}",
        help="LOW:HIGH frequencies of the sweep [rad/s] (default %(default)s)",
    )
    cmd.add_argument(
        "--duration",
        type=number(above=0.0, unit="s"),
        default=60.0,
        help="sweep length [s] (default 60), after --lead-in and before 5 s hold",
    )
    cmd.add_argument(
        "--lead-in",
        type=number(0.0, 60.0, unit="s"),
        default=5.0,
        help="trim hold before the sweep [s] (default 5)",
    )
    cmd.add_argument(
        "--dt", type=number(*DT, unit="s"), default=0.005, help=_range_help("RK4 step", DT, "s")
    )
    cmd.add_argument(
        "--out",
        type=Path,
        action="append",
        default=[],
        help="PNG (the overlay) or JSON file; may be repeated",
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="heliflight", description="Helicopter flight dynamics after Padfield")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    demo_cmd = commands.add_parser("demo", help="run the demonstration and write a report")
    demo_cmd.add_argument("--out", type=Path, default=Path("out"), help="output folder")
    demo_cmd.add_argument("--aircraft", default="bo105", help="aircraft name or TOML path")
    _reduction(demo_cmd)
    _verbose(demo_cmd)
    run_cmd = commands.add_parser("run", help="run a scenario file (heliflight.scenario)")
    run_cmd.add_argument(
        "scenario",
        help="scenario TOML path, or the name of a shipped one (heliflight/scenarios/*.toml)",
    )
    run_cmd.add_argument(
        "--out", type=Path, default=None, help="folder for the files named in [outputs]"
    )
    run_cmd.add_argument("--aircraft", default=None, help="override the scenario's aircraft")
    run_cmd.add_argument(
        "--duration", type=number(1e-5, 1e7, unit="s"), default=None,
        help="override the scenario's duration [s] (later inputs and events dropped)",
    )  # fmt: skip
    run_cmd.add_argument("--quiet", action="store_true", help="no progress bar or listing")
    _verbose(run_cmd)
    rotor_cmd = commands.add_parser("rotor", help="the main rotor alone in steady conditions")
    rotor_cmd.add_argument("aircraft", help="aircraft name or TOML path")
    rotor_cmd.add_argument(
        "--mu", type=number(0.0, 1.0), required=True, help="advance ratio, 0 to 1"
    )
    rotor_cmd.add_argument(
        "--mu-z",
        type=number(-1.0, 1.0),
        default=0.0,
        help="velocity down the shaft / (Omega R), -1 to 1",
    )
    for name in ("theta0", "theta1s", "theta1c"):
        rotor_cmd.add_argument(
            f"--{name}",
            type=number(-90.0, 90.0, unit="deg"),
            default=0.0,
            required=name == "theta0",
            help=f"{name} [deg] (cyclics in hub-wind axes), -90 to 90",
        )
    rotor_cmd.add_argument(
        "--p-bar", type=number(-1.0, 1.0), default=0.0, help="roll rate / Omega, -1 to 1"
    )
    rotor_cmd.add_argument(
        "--q-bar", type=number(-1.0, 1.0), default=0.0, help="pitch rate / Omega, -1 to 1"
    )
    rotor_cmd.add_argument(
        "--height-over-R", type=number(above=0.0, high=1e3), default=None, help="hub height / R"
    )
    rotor_cmd.add_argument("--json", action="store_true", help="print one JSON object")
    _verbose(rotor_cmd)
    _flight_commands(commands)
    _sweep_command(commands)
    return parser


def _sweep_command(commands):
    """heliflight sweep: a study over a grid of conditions (heliflight.study)."""
    cmd = commands.add_parser("sweep", help="trims, derivatives and modes over a grid (Dask)")
    cmd.add_argument("aircraft", help="aircraft name or TOML path")
    ranges = {
        "speed": (SPEED_KT, "kt", "0:140:20"),
        "altitude": (ALTITUDE, "m", "0"),
        "mass": ((1.0, 1e6), "kg", None),
        "cg-forward": ((-1.0, 1.0), "m", "0"),  # the cg moved forward (heliflight.study)
        "climb-rate": (CLIMB_RATE, "m/s", "0"),
        "turn-rate": (TURN_RATE, "deg/s", "0"),
        "sideslip": (SIDESLIP, "deg", "0"),
    }
    for name, (bounds, unit, default) in ranges.items():
        cmd.add_argument(
            f"--{name}",
            default=default,
            help=f"START:STOP:STEP or a comma list [{unit}] within {bounds}"
            + (f" (default {default})" if default else " (default: the aircraft's)")
            + (f"; negative values as --{name}=-1:1:0.5" if bounds[0] < 0 else ""),
        )
    cmd.add_argument(
        "--outputs",
        default=",".join(STUDY_OUTPUTS),
        help=f"comma list of {', '.join(STUDY_OUTPUTS)}",
    )
    _reduction(cmd)
    cmd.add_argument(
        "--scheduler",
        default="local",
        help="serial, local (default: a local Dask cluster, one worker per core) or the address "
        "of a running Dask scheduler (dask scheduler; dask worker ADDRESS)",
    )
    cmd.add_argument("--out", type=Path, default=Path("study.nc"), help=".nc or .zarr")
    cmd.add_argument(
        "--fresh",
        action="store_true",
        help="discard the checkpoint of an interrupted run with this --out (default: resume it)",
    )
    cmd.add_argument(
        "--lines-per-task",
        type=number(1, 1e5),
        default=None,
        help="lines along speed in one Dask task (default: about 100 points a task)",
    )
    cmd.add_argument(
        "--plot",
        type=Path,
        default=None,
        help="also write a contour plot PNG of --plot-of (heliflight plot-study for more)",
    )
    cmd.add_argument(
        "--plot-of",
        default="power_required:speed:mass",
        help="OUTPUT:X:Y of --plot, the other dimensions at their first value "
        "(default power_required:speed:mass)",
    )
    cmd.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    cmd.set_defaults(ranges=ranges)
    plot = commands.add_parser("plot-study", help="contour or carpet plot of a saved study")
    plot.add_argument("store", help="a study written by heliflight sweep (.zarr or .nc)")
    plot.add_argument("--x", default="speed", help="swept dimension along x (default speed)")
    plot.add_argument("--y", required=True, help="swept dimension along y, e.g. mass")
    plot.add_argument("--output", required=True, help="a variable, e.g. power_required or A")
    plot.add_argument(
        "--select",
        action="append",
        default=[],
        help="DIMENSION=VALUE fixing another dimension (repeat), e.g. altitude=1000, row=M",
    )
    plot.add_argument("--carpet", action="store_true", help="a carpet plot instead of contours")
    plot.add_argument("--out", type=Path, required=True, help="the PNG to write")


def rotor(args) -> int:
    """The main rotor alone: quasi-steady flapping and uniform inflow (Padfield Sec. 3.2.1)."""
    import numpy as np

    from heliflight import load_aircraft
    from heliflight.rotor import solve_rotor

    aircraft = load_aircraft(args.aircraft)
    solution = solve_rotor(
        aircraft,
        args.mu,
        args.mu_z,
        np.radians(args.theta0),
        np.radians(args.theta1s),
        np.radians(args.theta1c),
        args.p_bar,
        args.q_bar,
        args.height_over_R,
    )
    result = {
        "CT": solution.thrust_coefficient,
        "CH": solution.h_force_coefficient,
        "CY": solution.side_force_coefficient,
        "CQ": solution.torque_coefficient,
        "lambda0": solution.uniform_inflow,
        "beta0_deg": float(np.degrees(solution.coning)),
        "beta1c_deg": float(np.degrees(solution.longitudinal_flapping)),
        "beta1s_deg": float(np.degrees(solution.lateral_flapping)),
        "converged": solution.converged,
    }
    from heliflight.limits import vortex_ring_of_rotor

    result["vortex_ring"] = bool(
        vortex_ring_of_rotor(solution.thrust_coefficient, args.mu, 0.0, args.mu_z)
    )
    if result["vortex_ring"] and solution.converged:
        print(
            f"heliflight rotor: note: mu_z = {args.mu_z} is a descent in the vortex-ring region "
            "(heliflight.limits); the inflow there is an empirical fit of measured data "
            "(derivation.vortex_ring)",
            file=sys.stderr,
        )
    if not solution.converged:
        print(
            f"heliflight rotor: not converged after {solution.iterations} iterations "
            f"(largest residual {solution.residual_norm:.3g})",
            file=sys.stderr,
        )
        return 1
    if args.json:
        print(json.dumps(result))
    else:
        print(f"{aircraft.name} main rotor, hub-wind axes, mu = {args.mu}, mu_z = {args.mu_z}")
        for key, value in result.items():
            print(
                f"  {key:11s} {value:.6g}"
                if not isinstance(value, bool)
                else f"  {key:11s} {value}"
            )
    return 0


def _one_line(error) -> str:
    """The first line of an error's message (the detail is for --verbose)."""
    lines = str(error).strip().splitlines() or [type(error).__name__]
    return lines[0].removesuffix("; scaled residuals:")


def _print_warning(message, category, filename, lineno, file=None, line=None):
    print(f"heliflight: warning: {_one_line(message)}", file=sys.stderr)


def _raise_interrupted(signum, frame):
    from heliflight.errors import Interrupted

    raise Interrupted(signum)


def _run(args) -> int:
    if args.command == "rotor":
        return rotor(args)
    from heliflight import commands as flight

    if args.command == "demo":
        return flight.demo_command(args)
    return getattr(flight, args.command.replace("-", "_") + "_command")(args)


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)  # bad options: one line from argparse, exit 2
    prog = f"heliflight {args.command}"
    verbose = getattr(args, "verbose", False)
    previous_term = None
    if hasattr(signal, "SIGTERM"):
        try:
            previous_term = signal.signal(signal.SIGTERM, _raise_interrupted)
        except ValueError:  # not the main thread
            previous_term = None
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _print_warning
            return _run(args)
    except KeyboardInterrupt as error:
        signum = getattr(error, "signum", signal.SIGINT)
        print(f"{prog}: interrupted; no partial output was kept", file=sys.stderr)
        return 128 + int(signum)
    except Exception as error:
        from heliflight.errors import InputError
        from heliflight.simulate import SimulationDiverged
        from heliflight.trim import TrimError

        if isinstance(error, TrimError | SimulationDiverged):
            print(f"{prog}: {_one_line(error)}", file=sys.stderr)
            if verbose:
                print(str(error), file=sys.stderr)
                for name, value in getattr(error, "state", {}).items():
                    print(f"  {name:32s} {value:.6g}", file=sys.stderr)
            return 1
        if isinstance(error, InputError | ValueError):
            print(f"{prog}: {_one_line(error)}", file=sys.stderr)
            return 2
        if isinstance(error, OSError):
            where = f"{error.filename}: " if error.filename else ""
            print(f"{prog}: {where}{error.strerror or error}", file=sys.stderr)
            return 2
        print(
            f"{prog}: internal error {type(error).__name__}: {_one_line(error)}"
            + ("" if verbose else " (rerun with --verbose for the traceback)"),
            file=sys.stderr,
        )
        if verbose:
            import traceback

            traceback.print_exc()
        return 3
    finally:
        if previous_term is not None:
            signal.signal(signal.SIGTERM, previous_term)


if __name__ == "__main__":
    sys.exit(main())
