"""Multiblade coordinates (Coleman's transform; Johnson, Rotorcraft Aeromechanics, Sec. 15.4;
Padfield Sec. 3.2.1 uses its first harmonics). A coordinate change, no physics.

Blade k = 1..N_b sits at psi_k = psi + 2 pi (k - 1) / N_b (psi: the azimuth of blade 1). With
beta_k its flap angle the multiblade coordinates are
    beta_0  = 1/N   sum_k beta_k,
    beta_nc = 2/N   sum_k beta_k cos(n psi_k),  beta_ns = 2/N sum_k beta_k sin(n psi_k),
                                                n = 1 .. (N_b - 1) // 2,
    beta_d  = 1/N   sum_k beta_k (-1)^(k-1)     (even N_b only: the differential coning),
and the inverse beta_k = beta_0 + sum_n (beta_nc cos n psi_k + beta_ns sin n psi_k)
+ beta_d (-1)^(k-1), i.e. beta = L(psi) q. Johnson writes (-1)^k; the sign of beta_d is the
only difference. The rates carry Omega terms: with psi = Omega t,
    beta_dot = L q_dot + Omega dL/dpsi q,
so d/dt of the MBC of beta is not the MBC of beta_dot. For the blade states
x = (beta_1..beta_N, beta_dot_1..beta_dot_N) = T(psi) z, z = (q, q_dot),
    T = [[L, 0], [Omega L', L]],  dT/dt = Omega [[L', 0], [Omega L'', L']].
"""

import numpy as np


def coordinate_names(n_blades: int) -> tuple:
    """The multiblade coordinates of an N_b-bladed rotor, in the order of ``inverse_matrix``'s
    columns, with Level 1's names for the first three (layouts.AIRCRAFT_STATE): coning
    (beta_0), longitudinal_flapping (beta_1c), lateral_flapping (beta_1s), then
    flapping_<n>c, flapping_<n>s for n = 2 .. (N_b - 1) // 2, then differential_coning
    (even N_b)."""
    if int(n_blades) != n_blades or n_blades < 2:
        raise ValueError(f"n_blades: got {n_blades!r}, expected an integer >= 2")
    names = ["coning"]
    for n in range(1, (n_blades - 1) // 2 + 1):
        names += (
            ["longitudinal_flapping", "lateral_flapping"]
            if n == 1
            else [f"flapping_{n}c", f"flapping_{n}s"]
        )
    if n_blades % 2 == 0:
        names.append("differential_coning")
    return tuple(names)


def blade_azimuths(n_blades: int, psi) -> np.ndarray:
    """psi_k = psi + 2 pi (k - 1) / N_b of each blade [rad]."""
    return psi + 2 * np.pi * np.arange(n_blades) / n_blades


def _columns(n_blades, psi, derivative):
    """Columns of d^derivative L / dpsi^derivative at psi (L: beta = L q)."""
    psi_k = blade_azimuths(n_blades, psi)
    columns = [np.ones(n_blades) if derivative == 0 else np.zeros(n_blades)]
    for n in range(1, (n_blades - 1) // 2 + 1):
        # d^m/dpsi^m of cos(n psi_k) = n^m cos(n psi_k + m pi / 2), likewise sin.
        phase = derivative * np.pi / 2
        columns.append(n**derivative * np.cos(n * psi_k + phase))
        columns.append(n**derivative * np.sin(n * psi_k + phase))
    if n_blades % 2 == 0:
        sign = (-1.0) ** np.arange(n_blades)
        columns.append(sign if derivative == 0 else np.zeros(n_blades))
    return np.column_stack(columns)


def inverse_matrix(n_blades: int, psi, derivative: int = 0) -> np.ndarray:
    """L(psi) with beta = L q (blade coordinates from multiblade ones), or its ``derivative``-th
    derivative with respect to psi; N_b x N_b."""
    coordinate_names(n_blades)
    return _columns(n_blades, psi, derivative)


def forward_matrix(n_blades: int, psi) -> np.ndarray:
    """L(psi)^-1 with q = L^-1 beta: the rows of the definitions in the module docstring."""
    psi_k = blade_azimuths(n_blades, psi)
    rows = [np.full(n_blades, 1.0 / n_blades)]
    for n in range(1, (n_blades - 1) // 2 + 1):
        rows.append(2.0 / n_blades * np.cos(n * psi_k))
        rows.append(2.0 / n_blades * np.sin(n * psi_k))
    if n_blades % 2 == 0:
        rows.append((-1.0) ** np.arange(n_blades) / n_blades)
    return np.vstack(rows)


def to_multiblade(beta, psi, beta_dot=None, rotor_speed=None):
    """q = L^-1 beta, and with ``beta_dot`` and ``rotor_speed`` also
    q_dot = L^-1 (beta_dot - Omega L' q); beta over the blades (last axis)."""
    beta = np.asarray(beta, dtype=float)
    n = beta.shape[-1]
    forward = forward_matrix(n, psi)
    q = forward @ beta
    if beta_dot is None:
        return q
    q_dot = forward @ (
        np.asarray(beta_dot, dtype=float) - rotor_speed * inverse_matrix(n, psi, 1) @ q
    )
    return q, q_dot


def to_blades(q, psi, q_dot=None, rotor_speed=None):
    """beta = L q, and with ``q_dot`` and ``rotor_speed`` also beta_dot = L q_dot + Omega L' q."""
    q = np.asarray(q, dtype=float)
    n = q.shape[-1]
    beta = inverse_matrix(n, psi) @ q
    if q_dot is None:
        return beta
    return beta, inverse_matrix(n, psi) @ np.asarray(q_dot) + rotor_speed * inverse_matrix(
        n, psi, 1
    ) @ q


def state_transform(n_blades: int, psi, rotor_speed):
    """(T, dT/dt) of the blade states (beta_1..N, beta_dot_1..N) = T (q, q_dot), psi = Omega t."""
    l0, l1, l2 = (inverse_matrix(n_blades, psi, m) for m in range(3))
    zero = np.zeros((n_blades, n_blades))
    t = np.block([[l0, zero], [rotor_speed * l1, l0]])
    t_dot = rotor_speed * np.block([[l1, zero], [rotor_speed * l2, l1]])
    return t, t_dot
