"""Command line: ``heliflight demo``, ``rotor``, ``trim``, ``linearize``, ``derivatives``."""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from heliflight import load_aircraft
from heliflight.reductions import DEFAULT_REDUCTION, REDUCTIONS


def rotor(args) -> int:
    """The main rotor alone: quasi-steady flapping and uniform inflow (Padfield Sec. 3.2.1)."""
    from heliflight.aircraft import AircraftFileError
    from heliflight.rotor import RotorInputError, solve_rotor

    try:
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
    except (AircraftFileError, RotorInputError) as error:
        print(f"heliflight rotor: {error}", file=sys.stderr)
        return 2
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
    if not solution.converged:
        print(
            f"heliflight rotor: not converged after {solution.iterations} iterations "
            f"(largest residual {solution.residual_norm:.3g})",
            file=sys.stderr,
        )
        return 1
    return 0


def _flight_commands(commands):
    """heliflight trim / linearize / derivatives (Padfield Ch. 4)."""
    helps = {
        "trim": "trim the aircraft in a steady flight condition",
        "linearize": "trim, then the 8-state linear model and its modes",
        "derivatives": "8-state derivatives and eigenvalues over a speed sweep (CSV and plots)",
        "simulate": "trim, then simulate a response to pilot inputs (NetCDF, optional plot)",
    }
    for name, text in helps.items():
        cmd = commands.add_parser(name, help=text)
        cmd.add_argument("aircraft", help="aircraft name or TOML path")
        if name in ("linearize", "derivatives"):
            cmd.add_argument(
                "--reduction",
                choices=sorted(REDUCTIONS),
                default=DEFAULT_REDUCTION,
                help="what the 8-state model assumes of the rotor and inflow: padfield (the "
                "default, Padfield's 8-state model) or full (heliflight.linearize.REDUCTIONS)",
            )
        if name == "derivatives":
            cmd.add_argument("--speeds", default="0:140:20", help="START:STOP:STEP [kt]")
            cmd.add_argument("--out", type=Path, default=Path("out"), help="output folder")
            cmd.add_argument("--quiet", action="store_true", help="no progress bar or listing")
        elif name == "simulate":
            cmd.add_argument("--speed", type=float, required=True, help="airspeed [kt]")
            cmd.add_argument(
                "--input",
                action="append",
                default=[],
                help="KIND:CHANNEL:AMPLITUDE_DEG:DURATION[:START], e.g. doublet:lateral:1:1",
            )
            cmd.add_argument("--duration", type=float, default=10.0, help="length [s]")
            cmd.add_argument("--dt", type=float, default=0.005, help="RK4 step [s]")
            cmd.add_argument(
                "--model",
                default="full",
                help="full (default) or a variant: fixed_speed, quasi_steady_flap, padfield, "
                "static_inflow, lag (heliflight.variants.MODELS); it starts from the full "
                "model's trim",
            )
            cmd.add_argument("--out", type=Path, default=Path("run.nc"), help="NetCDF file")
            cmd.add_argument("--plot", type=Path, default=None, help="PNG of the response")
            cmd.add_argument("--quiet", action="store_true", help="no progress bar or listing")
        else:
            cmd.add_argument("--speed", type=float, required=True, help="airspeed [kt]")
            cmd.add_argument("--json", action="store_true", help="print one JSON object")
            cmd.add_argument("--verbose", action="store_true", help="residuals per iteration")
            if name == "trim":
                cmd.add_argument(
                    "--model",
                    default="full",
                    help="the model to trim: full (default) or a variant, e.g. padfield (the "
                    "model of Padfield's tables; heliflight.variants.MODELS)",
                )
        cmd.add_argument("--climb-rate", type=float, default=0.0, help="rate of climb [m/s]")
        cmd.add_argument("--turn-rate", type=float, default=0.0, help="turn rate [deg/s]")
        cmd.add_argument("--sideslip", type=float, default=0.0, help="sideslip [deg]")
        cmd.add_argument("--altitude", type=float, default=0.0, help="altitude [m], ISA")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="heliflight", description="Helicopter flight dynamics after Padfield"
    )
    commands = parser.add_subparsers(dest="command", required=True)
    demo_cmd = commands.add_parser("demo", help="run the demonstration and write a report")
    demo_cmd.add_argument("--out", type=Path, default=Path("out"), help="output folder")
    demo_cmd.add_argument("--aircraft", default="bo105", help="aircraft name or TOML path")
    demo_cmd.add_argument(
        "--reduction",
        choices=sorted(REDUCTIONS),
        default=DEFAULT_REDUCTION,
        help="8-state reduction of the derivatives and modes (heliflight.linearize.REDUCTIONS)",
    )
    rotor_cmd = commands.add_parser("rotor", help="the main rotor alone in steady conditions")
    rotor_cmd.add_argument("aircraft", help="aircraft name or TOML path")
    rotor_cmd.add_argument("--mu", type=float, required=True, help="advance ratio")
    rotor_cmd.add_argument(
        "--mu-z", type=float, default=0.0, help="velocity down the shaft / (Omega R)"
    )
    for name in ("theta0", "theta1s", "theta1c"):
        rotor_cmd.add_argument(
            f"--{name}",
            type=float,
            default=0.0,
            required=name == "theta0",
            help=f"{name} [deg] (cyclics in hub-wind axes)",
        )
    rotor_cmd.add_argument("--p-bar", type=float, default=0.0, help="roll rate / Omega")
    rotor_cmd.add_argument("--q-bar", type=float, default=0.0, help="pitch rate / Omega")
    rotor_cmd.add_argument("--height-over-R", type=float, default=None, help="hub height / R")
    rotor_cmd.add_argument("--json", action="store_true", help="print one JSON object")
    _flight_commands(commands)
    args = parser.parse_args(argv)
    if args.command == "rotor":
        return rotor(args)
    if args.command in ("trim", "linearize", "derivatives", "simulate"):
        from heliflight import commands as flight

        return getattr(flight, args.command + "_command")(args)
    if args.command == "demo":
        from heliflight.demo import run_demo

        for path in run_demo(args.out, args.aircraft, reduction=args.reduction):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
