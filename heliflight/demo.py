"""``make demo``: the main job on a reference aircraft (Bo105 by default). A trim sweep from
hover to 140 kt, the 8-state derivatives and modes against speed, the comparison with
Padfield's Helisim tables (shipped in heliflight/reference), and a 10 s response to a
longitudinal doublet with the full model and each of its variants; plots and a Markdown report
in the output folder, written atomically."""

from pathlib import Path

import numpy as np

from heliflight import load_aircraft
from heliflight.commands import branch_flag, trim_summary, write_derivative_files
from heliflight.files import atomic_write, atomic_write_text
from heliflight.inputs import parse
from heliflight.linearize import linearize
from heliflight.modes import format_eigenvalue
from heliflight.reductions import DEFAULT_REDUCTION
from heliflight.simulate import simulate
from heliflight.trim import trim_sweep
from heliflight.units import KNOT
from heliflight.validation import agreement, load_helisim, tables_markdown
from heliflight.variants import MODELS

SPEEDS = tuple(range(0, 141, 20))


def _plot_trim(out_dir, name, speeds, trims):
    import matplotlib.pyplot as plt

    rows = [trim_summary(t) for t in trims]
    keys = (
        "theta0_deg",
        "theta1s_deg",
        "theta1c_deg",
        "theta0T_deg",
        "pitch_deg",
        "roll_deg",
        "power_kw",
    )
    fig, axes = plt.subplots(2, 4, figsize=(14, 6), sharex=True)
    for ax, key in zip(axes.flat, keys, strict=False):
        ax.plot(speeds, [r[key] for r in rows], "o-")
        ax.set_title(key)
        ax.grid(True)
    axes.flat[-1].axis("off")
    for ax in axes[1]:
        ax.set_xlabel("airspeed [kt]")
    fig.suptitle(f"{name}: trim, straight and level flight, sea level ISA")
    fig.tight_layout()
    path = atomic_write(out_dir / "trim.png", lambda tmp: fig.savefig(tmp, format="png", dpi=100))
    plt.close(fig)
    return path


def _plot_response(out_dir, name, runs, speed):
    """The doublet response of every model (heliflight.variants.MODELS), overlaid."""
    import matplotlib.pyplot as plt

    shown = (
        ("longitudinal_cyclic", "demand", "deg"),
        ("pitch_rate", "state", "deg/s"),
        ("pitch_attitude", "state", "deg"),
        ("forward_velocity", "state", "m/s"),
        ("roll_rate", "state", "deg/s"),
        ("vertical_velocity", "state", "m/s"),
    )
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for ax, (key, kind, unit) in zip(axes.flat, shown, strict=True):
        for model, run in runs.items():
            values = run.demand(key) if kind == "demand" else run.state(key)
            values = np.degrees(values) if unit.startswith("deg") else values
            ax.plot(run.time, values, label=model, linewidth=1.0)
        ax.set_title(f"{key} [{unit}]")
        ax.grid(True)
    axes.flat[1].legend(fontsize="small")
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(f"{name}: response to a 1 deg longitudinal-cyclic doublet at {speed} kt")
    fig.tight_layout()
    path = atomic_write(
        out_dir / "doublet.png", lambda tmp: fig.savefig(tmp, format="png", dpi=100)
    )
    plt.close(fig)
    return path


def run_demo(
    out_dir=Path("out"),
    aircraft_name="bo105",
    speeds=SPEEDS,
    response_speed=80,
    reduction=DEFAULT_REDUCTION,
):
    """Write the demo's plots and report (8-state models by ``reduction``, heliflight.reductions);
    returns the paths written."""
    import matplotlib

    matplotlib.use("Agg")
    out_dir = Path(out_dir)
    aircraft = load_aircraft(aircraft_name)
    speeds = list(speeds)
    trims = trim_sweep(aircraft, speeds)
    models = [linearize(aircraft, t, reduction=reduction) for t in trims]
    helisim = load_helisim() if aircraft_name.lower() == "bo105" else None
    paths = [_plot_trim(out_dir, aircraft.name, speeds, trims)]
    branches = [branch_flag(t) for t in trims]
    paths += write_derivative_files(out_dir, aircraft.name, speeds, models, helisim, branches)
    start = trims[speeds.index(response_speed)] if response_speed in speeds else trims[-1]
    doublet = [parse("doublet:longitudinal:1.0:1.0:1.0")]
    runs = {m: simulate(aircraft, start, doublet, 10.0, 0.002, model=m) for m in MODELS}
    response_kt = start.condition["airspeed"] / KNOT
    paths.append(_plot_response(out_dir, aircraft.name, runs, f"{response_kt:.0f}"))
    lines = [
        f"# heliflight demo: {aircraft.name}",
        "",
        f"Aircraft data: {aircraft.source}.",
        "",
        "## Trim (straight and level, sea level ISA)",
        "",
        "| speed [kt] | theta0 | theta1s | theta1c | theta0T | pitch | roll | power [kW] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for speed, t in zip(speeds, trims, strict=True):
        s = trim_summary(t)
        angles = (
            "theta0_deg",
            "theta1s_deg",
            "theta1c_deg",
            "theta0T_deg",
            "pitch_deg",
            "roll_deg",
        )
        cells = " | ".join(f"{s[k]:.2f}" for k in angles)
        lines.append(f"| {speed:g} | {cells} | {s['power_kw']:.0f} |")
    lines += ["", "![trim](trim.png)", "", f"## Modes (8-state model, {reduction} reduction)", ""]
    for speed, model in zip(speeds, models, strict=True):
        modes = "; ".join(f"{m.name} {format_eigenvalue(m.eigenvalue)}" for m in model.modes)
        lines.append(f"- {speed:g} kt: {modes}")
    lines += [
        "",
        "![derivatives](" + paths[2].name + ")",
        "",
        "![eigenvalues](" + paths[3].name + ")",
    ]
    shared = {s: helisim[s] for s in helisim if s in speeds} if helisim else {}
    if shared:  # Helisim's speeds among the demo's (all four by default)
        measure = agreement({s: models[speeds.index(s)] for s in shared}, shared)
        lines += [
            "",
            "## Against Padfield's Helisim (Appendix 4B.3; docs/validation.md)",
            "",
            f"Key elements within 10%: {measure.element_share:.0%}; eigenvalues within 10%: "
            f"{measure.eigenvalue_share:.0%}; worst trim attitude error "
            f"{np.degrees(measure.worst_attitude_error):.2f} deg. Helisim's points are the "
            f"black dots in the derivative plot (at {', '.join(f'{s} kt' for s in shared)}).",
            "",
        ]
        lines += tables_markdown(measure, f"{reduction} reduction")
    lines += [
        "",
        "## Response",
        "",
        f"A 1 deg longitudinal-cyclic doublet (1 s) from trim at {response_kt:.0f} kt, RK4, "
        "dt = 2 ms, with each model: " + ", ".join(MODELS) + " (the full model and its "
        "emitted variants; heliflight.variants.MODELS). Angles in the trim table are in degrees.",
        "",
        "![doublet](doublet.png)",
    ]
    paths.append(atomic_write_text(out_dir / "report.md", "\n".join(lines) + "\n"))
    return paths
