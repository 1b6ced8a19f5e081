# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module integrators)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Fixed-step RK4 loops, one per emitted right-hand side of derivation.aircraft.VARIANTS, written
into generated/integrators.py.

numba caches a compiled loop only when the right-hand side it calls is a module-level global (a
jitted function passed as an argument is compiled again in every process; docs/design.md), so each
variant gets its own loop, emitted from one template. The loop is the classical fourth-order
Runge-Kutta method (a numerical method, not physics): demands and the wind (layouts.WIND, held
in the parameter vector) are sampled three times per step,
at its start, its middle and just before its end (the left limit, so that an input switching at
a step boundary acts from that step on and RK4 keeps its order), and after every step the state
is checked (non-finite values, flap angles beyond a limit, rotor speed outside a range); the
loop stops at the first offending variable and returns its index."""

import numpy as np
from numba import njit

from .aircraft import (
    aircraft_rhs,
    aircraft_rhs_fixed_speed,
    aircraft_rhs_quasi_steady_flap,
    aircraft_rhs_padfield,
    aircraft_rhs_lag,
    aircraft_rhs_static_inflow,
    aircraft_rhs_blade_element,
    aircraft_rhs_blade_element_small_angle,
    aircraft_rhs_quaternion,
)

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"

# Right-hand side -> its state layout (derivation.layouts).
LAYOUTS = {
    'aircraft_rhs': 'AIRCRAFT_STATE',
    'aircraft_rhs_fixed_speed': 'AIRCRAFT_STATE_FIXED_SPEED',
    'aircraft_rhs_quasi_steady_flap': 'AIRCRAFT_STATE_QUASI_STEADY_FLAP',
    'aircraft_rhs_padfield': 'AIRCRAFT_STATE_QUASI_STEADY_FLAP',
    'aircraft_rhs_lag': 'AIRCRAFT_STATE_LAG',
    'aircraft_rhs_static_inflow': 'AIRCRAFT_STATE_STATIC_INFLOW',
    'aircraft_rhs_blade_element': 'AIRCRAFT_STATE_BLADE_ELEMENT',
    'aircraft_rhs_blade_element_small_angle': 'AIRCRAFT_STATE_BLADE_ELEMENT',
    'aircraft_rhs_quaternion': 'AIRCRAFT_STATE_QUATERNION',
}

# Quaternion right-hand side -> the Euler-angle one it replaces (derivation.quaternion).
QUATERNION_FORMS = {
    'aircraft_rhs_quaternion': 'aircraft_rhs',
}


@njit(cache=True)
def check_state(x, flap, omega_index, omega_low, omega_high, flap_limit):
    """-1 if the state is acceptable, else the index of the first offending variable (flap: the
    indices of the flap angles, possibly none; omega_index: the rotor speed's, -1 if none)."""
    for k in range(x.shape[0]):
        if not np.isfinite(x[k]):
            return k
    for k in flap:
        if abs(x[k]) > flap_limit:
            return k
    if omega_index >= 0 and not (omega_low < x[omega_index] < omega_high):
        return omega_index
    return -1


@njit(cache=True)
def rk4_aircraft_rhs(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs (dynamic flap, governed rotor speed), layouts.AIRCRAFT_STATE; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


@njit(cache=True)
def rk4_aircraft_rhs_fixed_speed(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs_fixed_speed (dynamic flap, rotor speed held at Omega_0 (the transmission supplies the rotors' torque)), layouts.AIRCRAFT_STATE_FIXED_SPEED; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs_fixed_speed(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs_fixed_speed(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs_fixed_speed(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs_fixed_speed(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


@njit(cache=True)
def rk4_aircraft_rhs_quasi_steady_flap(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs_quasi_steady_flap (quasi-steady flap, governed rotor speed), layouts.AIRCRAFT_STATE_QUASI_STEADY_FLAP; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs_quasi_steady_flap(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs_quasi_steady_flap(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs_quasi_steady_flap(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs_quasi_steady_flap(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


@njit(cache=True)
def rk4_aircraft_rhs_padfield(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs_padfield (Padfield's 8-state reduction: quasi-steady flap without the hub's angular acceleration, inflow forced by the thrust alone (uniform momentum inflow and the wake-skew harmonic, Coleman's gradient), governed rotor speed), layouts.AIRCRAFT_STATE_QUASI_STEADY_FLAP; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs_padfield(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs_padfield(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs_padfield(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs_padfield(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


@njit(cache=True)
def rk4_aircraft_rhs_lag(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs_lag (dynamic flap and lag, governed rotor speed (the shaft driven through the lag restraints)), layouts.AIRCRAFT_STATE_LAG; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs_lag(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs_lag(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs_lag(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs_lag(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


@njit(cache=True)
def rk4_aircraft_rhs_static_inflow(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs_static_inflow (dynamic flap, static inflow (steady Pitt-Peters and tail-rotor momentum inflow, 8 Newton-Raphson steps), governed rotor speed), layouts.AIRCRAFT_STATE_STATIC_INFLOW; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs_static_inflow(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs_static_inflow(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs_static_inflow(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs_static_inflow(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


@njit(cache=True)
def rk4_aircraft_rhs_blade_element(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs_blade_element (Level 2 blade-element rotor: individual blades flapping about their hinges, section loads from the aerofoil table with root cut-out and tip loss, integrated over Gauss span stations and summed over the blades at their azimuths (derivation.blade_element), governed rotor speed), layouts.AIRCRAFT_STATE_BLADE_ELEMENT; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs_blade_element(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs_blade_element(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs_blade_element(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs_blade_element(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


@njit(cache=True)
def rk4_aircraft_rhs_blade_element_small_angle(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs_blade_element_small_angle (Level 1 limit of the blade-element rotor: small-angle sections and flap angles (derivation.blade_element.blade_loop(aerodynamics='small_angle')), governed rotor speed), layouts.AIRCRAFT_STATE_BLADE_ELEMENT; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs_blade_element_small_angle(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs_blade_element_small_angle(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs_blade_element_small_angle(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs_blade_element_small_angle(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


@njit(cache=True)
def rk4_aircraft_rhs_quaternion(
    x0, demands, params, winds, wind_first, dt, states, flap, omega_index, omega_low,
    omega_high, flap_limit
):
    """Classical RK4 on aircraft_rhs_quaternion (dynamic flap, governed rotor speed, attitude as a quaternion (Stevens et al. Sec. 1.8)), layouts.AIRCRAFT_STATE_QUATERNION; demands has 3 n + 1 rows for n
    steps (step i: rows 3 i, 3 i + 1, 3 i + 2 at its start, middle and end; row 3 n the end),
    winds the same rows of the wind (layouts.WIND), written into the parameters from index
    wind_first at each stage; writes states (n + 1 rows). Returns (steps done, offending index
    or -1)."""
    n = states.shape[0] - 1
    size = x0.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    stage = np.empty(size)
    p = params.copy()
    m = winds.shape[1]
    states[0] = x0
    for i in range(n):
        x = states[i]
        p[wind_first : wind_first + m] = winds[3 * i]
        aircraft_rhs_quaternion(x, demands[3 * i], p, k1)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k1[j]
        p[wind_first : wind_first + m] = winds[3 * i + 1]
        aircraft_rhs_quaternion(stage, demands[3 * i + 1], p, k2)
        for j in range(size):
            stage[j] = x[j] + 0.5 * dt * k2[j]
        aircraft_rhs_quaternion(stage, demands[3 * i + 1], p, k3)
        for j in range(size):
            stage[j] = x[j] + dt * k3[j]
        p[wind_first : wind_first + m] = winds[3 * i + 2]
        aircraft_rhs_quaternion(stage, demands[3 * i + 2], p, k4)
        for j in range(size):
            states[i + 1, j] = x[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        bad = check_state(states[i + 1], flap, omega_index, omega_low, omega_high, flap_limit)
        if bad >= 0:
            return i + 1, bad
    return n, -1


RK4 = {
    'aircraft_rhs': rk4_aircraft_rhs,
    'aircraft_rhs_fixed_speed': rk4_aircraft_rhs_fixed_speed,
    'aircraft_rhs_quasi_steady_flap': rk4_aircraft_rhs_quasi_steady_flap,
    'aircraft_rhs_padfield': rk4_aircraft_rhs_padfield,
    'aircraft_rhs_lag': rk4_aircraft_rhs_lag,
    'aircraft_rhs_static_inflow': rk4_aircraft_rhs_static_inflow,
    'aircraft_rhs_blade_element': rk4_aircraft_rhs_blade_element,
    'aircraft_rhs_blade_element_small_angle': rk4_aircraft_rhs_blade_element_small_angle,
    'aircraft_rhs_quaternion': rk4_aircraft_rhs_quaternion,
}
