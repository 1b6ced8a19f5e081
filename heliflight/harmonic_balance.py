"""Harmonic-balance trim of a rotor of individual blades (issue 14): a numerical method, no
physics. With one harmonic it is Level 1's own method (Padfield Sec. 3.2.1: first-harmonic
flapping, loads averaged over the disc) applied to any individual-blade model; with more it
approaches the periodic (shooting) trim of heliflight.periodic_trim. It separates the two
parts of a Level 1 / Level 2 difference: what the rotor's integrand does (Level 1's closed,
truncated forms against the blades' numerically integrated loads, both on first-harmonic
flapping) and what the blades' higher flap harmonics do.

Every blade makes the same motion in its own azimuth psi_k (heliflight.mbc.blade_azimuths):
    beta_k = beta_0 + sum_{n<=H} (beta_nc cos n psi_k + beta_ns sin n psi_k),
its rate Omega d/dpsi of that and its required flap acceleration Omega^2 d^2/dpsi^2 (Omega the
rotor-speed state, constant); every other state (inflow, tail-rotor inflow, drivetrain,
actuators) is a constant, the body's velocities and rates come from the condition (emitted
trim_kinematics) as in Level 1's trim. At M azimuths psi_R of one revolution the model's
right-hand side gives the state derivative; the equations are
- the revolution means of the six body accelerations and of every constant state's derivative,
- Galerkin's projection of each blade's flap-equation residual (model's beta_ddot_k minus the
  required one) on 1, 2 cos n psi_k, 2 sin n psi_k, averaged over the blades and azimuths,
scaled as the periodic trim's (heliflight.periodic_trim._scales), solved by Newton's method
(heliflight.newton) from the Level 1 trim. The ripple of the constant states over a revolution
is left out (the periodic trim keeps it).
"""

from dataclasses import dataclass

import numpy as np

from heliflight import mbc
from heliflight.layout import CONTROL
from heliflight.newton import newton
from heliflight.periodic import RotorStates
from heliflight.periodic_trim import _scales, _start, periodic_model, state_at_attitudes
from heliflight.trim import TRIM_CONDITION, TrimError
from heliflight.variants import RIGID_BODY_STATES

TOLERANCE = 1e-10  # on the scaled equations, as Level 1's trim
AZIMUTHS = 72  # samples of the revolution: exact means of trigonometric products below 72/rev


@dataclass(frozen=True)
class HarmonicBalanceTrim:
    """The solution: ``demand`` (heliflight.layout.CONTROL order) [rad], ``attitudes``
    {"roll_attitude", "pitch_attitude"} [rad], ``harmonics`` of every blade's flap angle
    {"0", "1c", "1s", ..., "Hc", "Hs"} [rad], ``states`` (the constant non-blade states by
    name, SI), the largest scaled residual and the Newton iterations, and ``level1``: the Level
    1 trim it started from."""

    model: str
    demand: np.ndarray
    attitudes: dict
    harmonics: dict
    states: dict
    residual_norm: float
    level1: object


def _harmonic_names(harmonics):
    return ["0"] + [f"{n}{part}" for n in range(1, harmonics + 1) for part in ("c", "s")]


def trim_harmonic_balance(
    aircraft, speed_kt=0.0, climb_rate=0.0, turn_rate_deg_s=0.0, sideslip_deg=0.0,
    altitude=0.0, model="blade_element", harmonics=1, azimuths=AZIMUTHS, wind=None,
) -> HarmonicBalanceTrim:  # fmt: skip
    """The harmonic-balance trim (module docstring) of an individual-blade ``model`` at the
    condition heliflight.trim.trim takes, with ``harmonics`` (H >= 1) flap harmonics. Raises
    TrimError (one line: why) if Newton's method does not converge."""
    from heliflight.trim import trim

    if int(harmonics) != harmonics or harmonics < 1:
        raise ValueError(f"harmonics: got {harmonics!r}, expected an integer >= 1")
    if int(azimuths) != azimuths or azimuths <= 4 * harmonics:
        raise ValueError(f"azimuths: got {azimuths!r}, expected an integer > 4 x harmonics")
    periodic = periodic_model(model)
    level1 = trim(aircraft, speed_kt, climb_rate, turn_rate_deg_s, sideslip_deg, altitude,
                  allow_beyond_travel=True, wind=wind)  # fmt: skip
    if level1.wind_parameters:
        aircraft = aircraft.with_parameters(**level1.wind_parameters)
    names, rhs = periodic.names, periodic.bind(aircraft)
    rotor = RotorStates.from_names(names)
    blade_states = {*rotor.flap, *rotor.flap_rate, rotor.azimuth}
    constant = [i for i in range(RIGID_BODY_STATES, len(names)) if i not in blade_states]
    index = {n: i for i, n in enumerate(names)}
    roll, pitch, speed = index["roll_attitude"], index["pitch_attitude"], index["rotor_speed"]
    condition = TRIM_CONDITION.vector(level1.condition)
    template = _start(names, rotor, level1.states, level1.states["rotor_speed"])
    order = np.arange(1, harmonics + 1)
    n_beta = 1 + 2 * harmonics
    omega_0 = aircraft.parameter("nominal_rotor_speed")
    averaged = [*range(6), *constant]  # the body accelerations, the constant states' rates
    scales = np.concatenate(
        [_scales(aircraft, [names[i] for i in averaged]), np.full(n_beta, omega_0**2)]
    )
    psi_r = 2 * np.pi * np.arange(azimuths) / azimuths

    def residual(z):
        x = state_at_attitudes(template, (roll, pitch), condition, z[:2])
        demand, beta = z[2:6], z[6 : 6 + n_beta]
        x[constant] = z[6 + n_beta :]
        omega, cosine, sine = x[speed], beta[1::2], beta[2::2]
        means, projection = np.zeros(len(averaged)), np.zeros(n_beta)
        for psi in psi_r:
            angle = np.outer(mbc.blade_azimuths(rotor.n_blades, psi), order)  # (N_b, H)
            c, s = np.cos(angle), np.sin(angle)
            x[rotor.azimuth] = psi
            x[list(rotor.flap)] = beta[0] + c @ cosine + s @ sine
            x[list(rotor.flap_rate)] = omega * (s @ (-order * cosine) + c @ (order * sine))
            derivative = rhs(x, demand)
            means += derivative[averaged]
            required = -(omega**2) * (c @ (order**2 * cosine) + s @ (order**2 * sine))
            error = derivative[list(rotor.flap_rate)] - required  # each blade's flap equation
            projection[0] += np.mean(error)
            projection[1::2] += 2 * np.mean(error[:, None] * c, axis=0)
            projection[2::2] += 2 * np.mean(error[:, None] * s, axis=0)
        return np.concatenate([means, projection]) / azimuths / scales

    flapping = [level1.states[n] for n in ("coning", "longitudinal_flapping", "lateral_flapping")]
    z0 = np.concatenate(
        [[template[roll], template[pitch]], level1.demand, flapping,
         np.zeros(n_beta - 3), template[constant]]
    )  # fmt: skip
    z, r, norm = newton(residual, z0, TOLERANCE)
    beta_names = _harmonic_names(harmonics)
    if not norm < TOLERANCE:
        equations = [f"d/dt {names[i]}" for i in averaged]
        equations += [f"flap equation {h}" for h in beta_names]
        unknowns = ["roll_attitude", "pitch_attitude", *CONTROL.names]
        unknowns += [f"beta_{h}" for h in beta_names] + [names[i] for i in constant]
        worst = equations[int(np.nanargmax(np.abs(r)))]
        raise TrimError(
            f"{aircraft.name} harmonic-balance trim ({periodic.name}, {harmonics} harmonics) at "
            f"{speed_kt} kt did not converge: largest scaled residual {norm:.3e} ({worst}), "
            f"tolerance {TOLERANCE:g}",
            dict(zip(equations, map(float, r), strict=True)),
            dict(zip(unknowns, map(float, z), strict=True)),
        )
    return HarmonicBalanceTrim(
        model=periodic.name,
        demand=z[2:6].copy(),
        attitudes={"roll_attitude": float(z[0]), "pitch_attitude": float(z[1])},
        harmonics=dict(zip(beta_names, map(float, z[6 : 6 + n_beta]), strict=True)),
        states={names[i]: float(v) for i, v in zip(constant, z[6 + n_beta :], strict=True)},
        residual_norm=float(norm),
        level1=level1,
    )
