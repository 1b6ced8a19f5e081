"""Names of the 8-state model's modes from their eigenvectors (Padfield Secs. 4.4-4.5).

Each eigenvector's content is the share of each state in it, velocities divided by
VELOCITY_SCALE so that they compare with rates and angles. A mode is longitudinal when u, w, q
and theta hold at least half of it, lateral otherwise. Within each class the names follow from
the eigenvalue's type and speed and, where two candidates compete, from the content:
- Hover (airspeed below HOVER_SPEED): an oscillation more than half in w and r is the heave
  and yaw subsidences coalesced, the heave-yaw oscillation (the Bo105's, -0.32 +- 0.003j 1/s, as
  in Helisim's table); of the others the longitudinal (or lateral) hover oscillation is the
  slowest oscillation of its class; a further oscillation is two subsidences coupled, the
  roll-pitch oscillation (richer in p, q, phi, theta) or the heave-yaw oscillation (in w, r).
  Real roots are the heave, pitch, roll and yaw subsidences, given greedily by content (w; q and
  theta; p and phi; r), each once.
- Forward flight, longitudinal: the slowest oscillation is the phugoid, a faster one the
  short-period oscillation; the two fastest real roots are the pitch subsidence (the faster) and
  the heave subsidence; slower real roots are an aperiodic phugoid.
- Forward flight, lateral: of two oscillations the Dutch roll is the one richer in sideslip and
  yaw rate, the other the roll-spiral oscillation (roll subsidence and spiral coupled); the
  fastest real root is the roll subsidence unless a roll-spiral oscillation replaces it, the
  slowest the spiral.
An unstable real root is a divergence, not a subsidence ("pitch divergence"); repeated names are
numbered.
"""

from dataclasses import dataclass, replace

import numpy as np

HOVER_SPEED = 5.0  # m/s
VELOCITY_SCALE = 10.0  # m/s
STATES = ("forward_velocity", "vertical_velocity", "pitch_rate", "pitch_attitude",
          "lateral_velocity", "roll_rate", "roll_attitude", "yaw_rate")  # fmt: skip
LONGITUDINAL = STATES[:4]


@dataclass(frozen=True)
class Mode:
    name: str
    eigenvalue: complex  # 1/s
    damping: float  # damping ratio (1 for a stable real root, -1 for an unstable one)
    frequency: float  # natural frequency [rad/s]
    time_to_half_or_double: float  # [s]; half for stable roots, double for unstable ones
    dominant_state: str
    longitudinal_share: float  # share of the scaled eigenvector in u, w, q, theta
    content: dict = None  # share of each state in the scaled eigenvector (velocities / 10 m/s)


def format_eigenvalue(value, digits=3, width=0, spaced=False) -> str:
    """An eigenvalue [1/s] as text, the one form every listing uses: "-0.400+1.596j" (compact),
    with ``width`` padding each part ("  -0.4000   +1.5960j"), or ``spaced`` ("-0.400 + 1.596j",
    a real root as its real part alone)."""
    value = complex(value)
    if spaced:
        if abs(value.imag) < 1e-9:
            return f"{value.real:.{digits}f}"
        sign = "+" if value.imag >= 0 else "-"
        return f"{value.real:.{digits}f} {sign} {abs(value.imag):.{digits}f}j"
    gap = " " if width else ""
    return f"{value.real:{width}.{digits}f}{gap}{value.imag:+{width}.{digits}f}j"


def mode(eigenvalue, vector) -> Mode:
    """A Mode (unnamed: "") from an eigenvalue and its eigenvector over STATES."""
    scale = np.array([1 / VELOCITY_SCALE if "velocity" in n else 1.0 for n in STATES])
    weights = np.abs(vector) * scale
    content = dict(zip(STATES, map(float, weights / weights.sum()), strict=True))
    magnitude = abs(eigenvalue)
    damping = -eigenvalue.real / magnitude if magnitude > 0 else 0.0
    time = np.log(2) / abs(eigenvalue.real) if eigenvalue.real != 0 else np.inf
    return Mode(
        "",
        complex(eigenvalue),
        float(damping),
        float(magnitude),
        float(time),
        STATES[int(np.argmax(weights))],
        sum(content[n] for n in LONGITUDINAL),
        content,
    )


_HOVER_REAL = {
    "heave": ("vertical_velocity",),
    "pitch": ("pitch_rate", "pitch_attitude"),
    "roll": ("roll_rate", "roll_attitude"),
    "yaw": ("yaw_rate",),
}


def _share(mode, states):
    return sum(mode.content[n] for n in states)


def _named(kind, eigenvalue):
    if abs(eigenvalue.imag) > 1e-9 or kind in ("spiral", "aperiodic phugoid"):
        return kind
    return f"{kind} {'divergence' if eigenvalue.real > 0 else 'subsidence'}"


def _classes(modes):
    """(longitudinal, lateral) mode indices: by share, then balanced to four eigenvalues each
    (a conjugate pair counts two) by moving the mode of the crowded class that is most like the
    other."""
    longitudinal = {k for k in range(len(modes)) if modes[k].longitudinal_share >= 0.5}
    lateral = set(range(len(modes))) - longitudinal

    def count(ks):
        return sum(2 if _oscillatory(modes[k]) else 1 for k in ks)

    for _ in range(len(modes)):
        crowded, other, sign = (
            (longitudinal, lateral, 1) if count(longitudinal) > 4 else (lateral, longitudinal, -1)
        )
        excess = count(crowded) - 4
        movable = [k for k in crowded if (2 if _oscillatory(modes[k]) else 1) <= excess]
        if excess <= 0 or not movable:
            break
        k = min(movable, key=lambda k: sign * modes[k].longitudinal_share)
        crowded.remove(k)
        other.add(k)
    return sorted(longitudinal), sorted(lateral)


def _hover(modes, names):
    for k, m in enumerate(modes):  # the heave and yaw subsidences coalesced (w and r rich)
        if _oscillatory(m) and _share(m, ("vertical_velocity", "yaw_rate")) > 0.5:
            names[k] = "heave-yaw oscillation"
    for longitudinal, group in zip((True, False), _classes(modes), strict=True):
        oscillations = sorted((k for k in group if _oscillatory(modes[k]) and k not in names),
                              key=lambda k: modes[k].frequency)  # fmt: skip
        for i, k in enumerate(oscillations):
            if i == 0:
                names[k] = f"{'longitudinal' if longitudinal else 'lateral'} hover oscillation"
                continue
            # A further oscillation is two subsidences coupled: roll and pitch, or heave and yaw.
            rates = _share(modes[k], ("roll_rate", "pitch_rate", "roll_attitude", "pitch_attitude"))
            other = _share(modes[k], ("vertical_velocity", "yaw_rate"))
            names[k] = "roll-pitch oscillation" if rates >= other else "heave-yaw oscillation"
    real = [k for k in range(len(modes)) if not _oscillatory(modes[k])]
    pairs = sorted(((_share(modes[k], states), k, kind) for k in real
                    for kind, states in _HOVER_REAL.items()), reverse=True)  # fmt: skip
    for _, k, kind in pairs:
        if k not in names and kind not in names.values():
            names[k] = kind


def _oscillatory(mode):
    return abs(mode.eigenvalue.imag) > 1e-9


def _forward(modes, names):
    longitudinal, lateral = _classes(modes)
    fastest = lambda ks: sorted(ks, key=lambda k: -modes[k].frequency)  # noqa: E731
    long_osc = fastest(k for k in longitudinal if _oscillatory(modes[k]))[::-1]
    for i, k in enumerate(long_osc):
        names[k] = "phugoid" if i == 0 else "short-period oscillation"
    long_real = fastest(k for k in longitudinal if not _oscillatory(modes[k]))
    for i, k in enumerate(long_real):
        names[k] = ("pitch", "heave")[i] if i < 2 else "aperiodic phugoid"
    lat_osc = sorted((k for k in lateral if _oscillatory(modes[k])),
                     key=lambda k: -_share(modes[k], ("lateral_velocity", "yaw_rate")))  # fmt: skip
    for i, k in enumerate(lat_osc):
        names[k] = "Dutch roll" if i == 0 else "roll-spiral oscillation"
    lat_real = fastest(k for k in lateral if not _oscillatory(modes[k]))
    roll = [] if len(lat_osc) > 1 else lat_real[:1]
    for k in lat_real:
        names[k] = "roll" if k in roll else "spiral"


def name_modes(modes, airspeed) -> tuple:
    """The modes with Padfield's names (module docstring), in the given order."""
    names = {}
    (_hover if airspeed < HOVER_SPEED else _forward)(modes, names)
    named = [
        replace(m, name=_named(names.get(k, "mode"), m.eigenvalue)) for k, m in enumerate(modes)
    ]
    counts, seen, result = {}, {}, []
    for m in named:
        counts[m.name] = counts.get(m.name, 0) + 1
    for m in named:
        if counts[m.name] > 1:
            seen[m.name] = seen.get(m.name, 0) + 1
            m = replace(m, name=f"{m.name} {seen[m.name]}")
        result.append(m)
    return tuple(result)
