"""docs/validation.md's section on issue 14's Level 1-limit check (heliflight.validation calls
it): the Bo105's Level 2 rotor in the Level 1 limit trimmed three ways against Level 1."""

import numpy as np

ADVANCE_RATIOS = (0.0, 0.1, 0.2, 0.3, 0.35)
LIMIT_MODEL = "blade_element_small_angle"

NOTES = """\
### The Level 1 limit (issue 14's check)

`model="blade_element_small_angle"`: the blade-element rotor with Level 1's sections (small
angles, lift a_0 alpha, drag delta_0, no tip loss or cut-out), the centre spring, the same
inflow, tail rotor, airframe and drivetrain; Level 1 with delta_2 = 0 (constant profile drag on
both sides). Each column is the largest difference over the four blade-pitch demands and the
pitch and roll attitudes [deg]:
- free blades: the periodic trim (every blade's motion as it comes) against Level 1;
- first harmonic: the same model trimmed by harmonic balance with the blades' flapping held to
  its first harmonic (heliflight.harmonic_balance, one harmonic: Level 1's own method) against
  Level 1. This isolates the rotor's loads: the blades' numerically integrated, untruncated
  loads against Level 1's closed, truncated forms;
- three harmonics: the periodic trim against the harmonic balance with three flap harmonics.
The truncation of Level 1's closed forms is worth hundredths of a degree at every speed; the
difference of the free blades grows with the blades' 2/rev flapping (the 4-bladed rotor's
differential coning, which Level 1's multiblade coordinates leave out) and is what exceeds the
issue's 0.1 deg at mu = 0.35. With the higher harmonics the harmonic balance reproduces the
periodic trim, so nothing else is left unexplained.
"""


def _largest_difference(demand, attitudes, other_demand, other_attitudes) -> float:
    names = ("pitch_attitude", "roll_attitude")
    attitude = [attitudes[n] - other_attitudes[n] for n in names]
    angles = np.concatenate([demand - other_demand, attitude])
    return float(np.degrees(np.max(np.abs(angles))))


def level1_limit_lines(aircraft) -> list:
    """The section's Markdown lines for ``aircraft`` (a loaded Bo105)."""
    from heliflight.harmonic_balance import trim_harmonic_balance
    from heliflight.trim import trim
    from heliflight.units import KNOT

    aircraft = aircraft.with_parameters(profile_drag_thrust_factor=0.0)
    tip_speed = aircraft.parameter("nominal_rotor_speed") * aircraft.parameter("rotor_radius")
    lines = [NOTES, "| mu | 2/rev flap [deg] | free blades | first harmonic | three harmonics |",
             "|---|---|---|---|---|"]  # fmt: skip
    for mu in ADVANCE_RATIOS:
        speed = mu * tip_speed / KNOT
        free = trim(aircraft, speed, model=LIMIT_MODEL)
        one = trim_harmonic_balance(aircraft, speed, model=LIMIT_MODEL, harmonics=1)
        three = trim_harmonic_balance(aircraft, speed, model=LIMIT_MODEL, harmonics=3)
        level1 = free.level1
        cells = [
            np.degrees(np.hypot(free.harmonics[1]["2c"], free.harmonics[1]["2s"])),
            _largest_difference(free.demand, free.states, level1.demand, level1.states),
            _largest_difference(one.demand, one.attitudes, level1.demand, level1.states),
            _largest_difference(free.demand, free.states, three.demand, three.attitudes),
        ]
        lines.append(f"| {mu:.2f} | " + " | ".join(f"{c:.3f}" for c in cells) + " |")
    return lines + [""]
