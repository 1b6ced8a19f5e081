"""Periodic solutions and their averaged linearisation, for a model whose rotor is a set of
individual blades at their own azimuths (numerical methods only, no physics).

A model here is ``rhs(x, u) -> x_dot`` over a state layout with the rotor azimuth psi_R among
its states (``RotorStates``: blade k's flap angle and rate, the azimuth of blade 1). Three pieces:

- ``revolution``: one revolution of the states ``integrated`` with the others frozen, by
  fixed-step classical Runge-Kutta (RK4) in azimuth (d x / d psi = f / psi_dot, so the
  revolution ends at psi = 2 pi exactly even if the rotor speed is a state), with the time mean
  of every derivative, (1/T) int f dt = int f / psi_dot dpsi / int 1 / psi_dot dpsi, by the
  same RK4 weights. For an integrated state that mean is (x(T) - x(0)) / T, so "the mean
  derivative vanishes" is both the periodicity of the rotor states and, for frozen states (the
  body), the averaged equilibrium.
- ``periodic_solve``: Newton's method (heliflight.newton: forward differences, backtracking) on
  the scaled mean derivatives, with unknowns z = (p, s): p the parameters a builder turns into
  the frozen states and the demand (attitudes, controls), s the integrated states at psi = 0.
  The Jacobian's s columns are (monodromy - I) / T: Newton shooting with the monodromy matrix
  by forward differences. A few free revolutions first (warm start) let the blades settle.
- ``averaged_linearization``: A(psi), B(psi) by central differences at M azimuths of the orbit,
  the blade states changed to multiblade coordinates (heliflight.mbc: z_dot = T^-1 (A T - T_dot)
  z + T^-1 B u, psi = Omega t with Omega the orbit's mean rotor speed) and averaged over the
  revolution: the constant-coefficient approximation (Johnson, Rotorcraft Aeromechanics,
  Sec. 15.4.3), which drops the periodic part of the MBC coefficients (N_b/rev and higher for
  a symmetric rotor). The azimuth's own perturbation (a phase along the orbit) is dropped.
"""

import re
from dataclasses import dataclass

import numpy as np

from heliflight import mbc
from heliflight.newton import newton

STEPS_PER_REVOLUTION = 72  # RK4 steps (5 deg); the trim's default
LINEARIZATION_AZIMUTHS = 36  # M, azimuths at which A(psi), B(psi) are averaged
_FLAP = re.compile(r"blade_flap_(\d+)$")
_RATE = re.compile(r"blade_flap_rate_(\d+)$")


@dataclass(frozen=True)
class RotorStates:
    """Where a periodic rotor's states are in a layout: blade_flap_k, blade_flap_rate_k
    (k = 1..N_b) and rotor_azimuth."""

    n_blades: int
    flap: tuple
    flap_rate: tuple
    azimuth: int

    @classmethod
    def from_names(cls, names):
        names = list(names)
        flap = {int(m[1]): i for i, n in enumerate(names) if (m := _FLAP.match(n))}
        rate = {int(m[1]): i for i, n in enumerate(names) if (m := _RATE.match(n))}
        n_blades = len(flap)
        expected = set(range(1, n_blades + 1))
        if n_blades < 2 or set(flap) != expected or set(rate) != expected:
            raise ValueError(
                f"states: got blade flap {sorted(flap)} and rates {sorted(rate)}, expected "
                "blade_flap_k and blade_flap_rate_k for k = 1..N_b, N_b >= 2"
            )
        if "rotor_azimuth" not in names:
            raise ValueError("states: no 'rotor_azimuth', expected the azimuth of blade 1")
        return cls(
            n_blades,
            tuple(flap[k] for k in sorted(flap)),
            tuple(rate[k] for k in sorted(rate)),
            names.index("rotor_azimuth"),
        )

    @property
    def blades(self) -> list:
        """The blade states (flap angles, then flap rates): the block heliflight.mbc changes."""
        return list(self.flap) + list(self.flap_rate)


@dataclass(frozen=True)
class Revolution:
    """One revolution from psi = 0: ``states`` (steps + 1, n) at psi_j = 2 pi j / steps,
    ``mean_derivative`` (n,) the time mean of x_dot, ``period`` [s]."""

    states: np.ndarray
    mean_derivative: np.ndarray
    period: float


def revolution(rhs, x0, u, integrated, azimuth, steps=STEPS_PER_REVOLUTION) -> Revolution:
    """Integrate the states ``integrated`` (indices, not the azimuth) over one revolution from
    ``x0`` (its azimuth taken as 0), the others frozen; RK4 with ``steps`` azimuth steps."""
    x = np.array(x0, dtype=float)
    x[azimuth] = 0.0
    integrated = np.asarray(integrated, dtype=int)
    h = 2 * np.pi / steps
    states = np.empty((steps + 1, x.size))
    states[0] = x
    total, time = np.zeros(x.size), 0.0

    def stage(psi, s):
        y = x.copy()
        y[integrated], y[azimuth] = s, psi
        f = np.asarray(rhs(y, u), dtype=float)
        rate = f[azimuth]
        if not (np.isfinite(rate) and rate > 0):
            raise ArithmeticError(f"rotor azimuth rate {rate!r} at psi = {psi:.4g} rad")
        return f[integrated] / rate, f / rate, 1.0 / rate

    s = x[integrated].copy()
    for j in range(steps):
        psi = j * h
        k1 = stage(psi, s)
        k2 = stage(psi + h / 2, s + h / 2 * k1[0])
        k3 = stage(psi + h / 2, s + h / 2 * k2[0])
        k4 = stage(psi + h, s + h * k3[0])
        for part in range(3):
            increment = h / 6 * (k1[part] + 2 * k2[part] + 2 * k3[part] + k4[part])
            if part == 0:
                s = s + increment
            elif part == 1:
                total += increment
            else:
                time += increment
        states[j + 1] = x
        states[j + 1, integrated], states[j + 1, azimuth] = s, psi + h
    if not np.all(np.isfinite(states)):
        raise ArithmeticError("non-finite state over the revolution")
    return Revolution(states, total / time, time)


@dataclass(frozen=True)
class PeriodicSolution:
    """A converged (or not) periodic solution: z = (p, s), the state and demand at psi = 0,
    the revolution from it, the scaled residual and Newton's iterations."""

    z: np.ndarray
    state: np.ndarray
    demand: np.ndarray
    orbit: Revolution
    residual: np.ndarray
    residual_norm: float
    converged: bool
    iterations: int


def periodic_solve(
    rhs,
    build,
    p0,
    s0,
    integrated,
    azimuth,
    equations,
    scales,
    steps=STEPS_PER_REVOLUTION,
    tolerance=1e-9,
    max_iterations=30,
    warm_revolutions=5,
) -> PeriodicSolution:
    """The periodic solution: ``build(p) -> (x, u)`` gives the frozen states and the demand
    from the parameters p; s (the ``integrated`` states at psi = 0, start ``s0``) completes x.
    Solves mean_derivative[equations] / scales = 0 for z = (p, s) (len(equations) must be
    len(p) + len(s)); ``warm_revolutions`` free revolutions at p0 first."""
    p0, s = np.asarray(p0, dtype=float), np.asarray(s0, dtype=float).copy()
    integrated, equations = np.asarray(integrated), np.asarray(equations)
    if len(equations) != len(p0) + len(s):
        raise ValueError(
            f"equations: got {len(equations)}, expected {len(p0) + len(s)} (one per unknown)"
        )
    n_p = len(p0)

    def assemble(z):
        x, u = build(z[:n_p])
        x = np.array(x, dtype=float)
        x[integrated] = z[n_p:]
        return x, np.asarray(u, dtype=float)

    x, u = assemble(np.concatenate([p0, s]))
    for _ in range(warm_revolutions):  # warm start: let the rotor settle at p0
        s = revolution(rhs, x, u, integrated, azimuth, steps).states[-1, integrated]
        x[integrated] = s
    steps_taken = []

    def residual(z):
        x, u = assemble(z)
        try:
            orbit = revolution(rhs, x, u, integrated, azimuth, steps)
        except ArithmeticError:
            return np.full(len(equations), np.nan)
        return orbit.mean_derivative[equations] / scales

    z, r, norm = newton(residual, np.concatenate([p0, s]), tolerance, max_iterations,
                        on_step=lambda z, norm: steps_taken.append(norm))  # fmt: skip
    x, u = assemble(z)
    orbit = revolution(rhs, x, u, integrated, azimuth, steps)
    iterations = len(steps_taken)
    converged = bool(np.isfinite(norm) and norm < tolerance)
    return PeriodicSolution(z, x, u, orbit, r, float(norm), converged, iterations)


def blade_harmonics(orbit: Revolution, rotor: RotorStates, orders=2) -> dict:
    """Fourier coefficients of each blade's flap angle over its own azimuth psi_k:
    beta_k = a_0 + sum_n a_n cos(n psi_k) + b_n sin(n psi_k), n <= ``orders``; by blade
    number, {"0": a_0, "1c": a_1, "1s": b_1, ...} [rad] (the samples are uniform in psi)."""
    samples = orbit.states[:-1]  # psi_j = 2 pi j / steps, j < steps: one period
    steps = samples.shape[0]
    psi = 2 * np.pi * np.arange(steps) / steps
    result = {}
    for k, column in enumerate(rotor.flap):
        psi_k = psi + 2 * np.pi * k / rotor.n_blades
        beta = samples[:, column]
        coefficients = {"0": float(np.mean(beta))}
        for n in range(1, orders + 1):
            coefficients[f"{n}c"] = float(2 * np.mean(beta * np.cos(n * psi_k)))
            coefficients[f"{n}s"] = float(2 * np.mean(beta * np.sin(n * psi_k)))
        result[k + 1] = coefficients
    return result


def multiblade_mean(orbit: Revolution, rotor: RotorStates) -> dict:
    """The multiblade coordinates (heliflight.mbc.coordinate_names) averaged over the
    revolution [rad]: for a symmetric rotor in steady flight they are constant up to N_b/rev."""
    samples = orbit.states[:-1]
    steps = samples.shape[0]
    q = [
        mbc.to_multiblade(samples[j, list(rotor.flap)], 2 * np.pi * j / steps) for j in range(steps)
    ]
    mean = np.mean(q, axis=0)
    return dict(zip(mbc.coordinate_names(rotor.n_blades), map(float, mean), strict=True))


def central_jacobians(rhs, x, u, relative_step=1e-6):
    """A = df/dx, B = df/du by central differences (steps relative_step * max(1, |x|))."""

    def column(vector, k, of_state):
        step = relative_step * max(1.0, abs(vector[k]))
        up, down = vector.copy(), vector.copy()
        up[k] += step
        down[k] -= step
        if of_state:
            plus, minus = rhs(up, u), rhs(down, u)
        else:
            plus, minus = rhs(x, up), rhs(x, down)
        return (np.asarray(plus) - np.asarray(minus)) / (2 * step)

    a = np.column_stack([column(x, k, True) for k in range(len(x))])
    b = np.column_stack([column(u, k, False) for k in range(len(u))])
    return a, b


@dataclass(frozen=True)
class AveragedSystem:
    """The constant-coefficient linear system over ``names`` (the layout's, less the azimuth,
    the blade states replaced by multiblade coordinates and their rates)."""

    names: tuple
    A: np.ndarray
    B: np.ndarray
    rotor_speed: float  # Omega of the transform [rad/s]


def multiblade_names(names, rotor: RotorStates) -> tuple:
    """``names`` less the azimuth, with the blade flap angles and rates replaced (in place of
    the first blade state) by the multiblade coordinates and then their rates (<name>_rate)."""
    coordinates = mbc.coordinate_names(rotor.n_blades)
    blades, first = set(rotor.blades), min(rotor.blades)
    out = []
    for i, name in enumerate(names):
        if i == first:
            out += list(coordinates) + [c + "_rate" for c in coordinates]
        elif i not in blades and i != rotor.azimuth:
            out.append(name)
    return tuple(out)


def averaged_linearization(
    rhs, orbit: Revolution, demand, rotor: RotorStates, names, azimuths=LINEARIZATION_AZIMUTHS
) -> AveragedSystem:
    """A and B at ``azimuths`` equally spaced points of the orbit (which must have a multiple
    of that many steps), in multiblade coordinates, averaged (module docstring)."""
    steps = orbit.states.shape[0] - 1
    if steps % azimuths:
        raise ValueError(
            f"azimuths: got {azimuths}, expected a divisor of the orbit's {steps} steps"
        )
    n = orbit.states.shape[1]
    blades = rotor.blades
    others = [i for i in range(n) if i not in set(blades) and i != rotor.azimuth]
    first = min(blades)
    # New order: the others before the first blade state, the blade block, the rest.
    order_before = [i for i in others if i < first]
    order_after = [i for i in others if i > first]
    omega = 2 * np.pi / orbit.period
    n_new = n - 1
    a_sum, b_sum = np.zeros((n_new, n_new)), np.zeros((n_new, len(demand)))
    for j in range(0, steps, steps // azimuths):
        psi = 2 * np.pi * j / steps
        a, b = central_jacobians(rhs, orbit.states[j], np.asarray(demand, dtype=float))
        t_blade, t_dot_blade = mbc.state_transform(rotor.n_blades, psi, omega)
        # x (original order, less azimuth) = T z; build T over the new order.
        rows = order_before + blades + order_after  # original index of each new slot's "x"
        size = len(rows)
        t, t_dot = np.eye(size), np.zeros((size, size))
        block = slice(len(order_before), len(order_before) + len(blades))
        t[block, block] = t_blade
        t_dot[block, block] = t_dot_blade
        a_x, b_x = a[np.ix_(rows, rows)], b[rows]
        t_inv = np.linalg.inv(t)
        a_sum += t_inv @ (a_x @ t - t_dot)
        b_sum += t_inv @ b_x
    return AveragedSystem(
        multiblade_names(names, rotor), a_sum / azimuths, b_sum / azimuths, float(omega)
    )
