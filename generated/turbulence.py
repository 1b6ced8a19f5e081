# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module turbulence)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Continuous atmospheric turbulence: the Dryden and von Karman forms of MIL-F-8785C
(Military Specification, Flying Qualities of Piloted Airplanes, 1980), Sec. 3.7.2, which
MIL-HDBK-1797 (1997) repeats with its lateral scale lengths halved (its 2 L_v is 8785C's L_v)."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'dryden_psd': 17,
    'von_karman_psd': 23,
    'dryden_longitudinal_filter': 10,
    'dryden_transverse_filter': 16,
    'low_altitude_turbulence': 7,
}

# Row labels of the labelled outputs, by 'function.output': the runtime reads
# positions from here (never retyped).
OUTPUT_LABELS = {
    'low_altitude_turbulence.out': ('sigma_u', 'sigma_v', 'sigma_w', 'L_u', 'L_v', 'L_w'),
}


@njit(cache=True, fastmath=True)
def dryden_psd(sigma_g, L_g, V_g, omega_g, out):
    """Dryden one-sided temporal PSDs of the longitudinal and transverse components.

    Reference: MIL-F-8785C Sec. 3.7.2.2

    Args:
        sigma_g [m/s]: rms turbulence velocity of one component
        L_g [m]: scale length of one component
        V_g [m/s]: speed of the frozen field past the aircraft
        omega_g [rad/s]: temporal frequency omega = V Omega
        out: (2,) float64, written: (longitudinal, transverse) one-sided PSD [m^2/s^2 per rad/s]

    Operations after cse: 17
    """
    tmp0 = (L_g*L_g)*(omega_g*omega_g)/(V_g*V_g)
    tmp1 = tmp0 + 1.0
    tmp2 = L_g*(sigma_g*sigma_g)/(math.pi*V_g)
    out[0] = 2.0*tmp2/tmp1
    out[1] = tmp2*(3.0*tmp0 + 1.0)/(tmp1*tmp1)


@njit(cache=True, fastmath=True)
def von_karman_psd(sigma_g, L_g, V_g, omega_g, out):
    """von Karman one-sided temporal PSDs of the longitudinal and transverse components.

    Reference: MIL-F-8785C Sec. 3.7.2.1

    Args:
        sigma_g [m/s]: rms turbulence velocity of one component
        L_g [m]: scale length of one component
        V_g [m/s]: speed of the frozen field past the aircraft
        omega_g [rad/s]: temporal frequency omega = V Omega
        out: (2,) float64, written: (longitudinal, transverse) one-sided PSD [m^2/s^2 per rad/s]

    Operations after cse: 23
    """
    tmp0 = (L_g*L_g)*(omega_g*omega_g)/(V_g*V_g)
    tmp1 = (1792921.0/1000000.0)*tmp0 + 1.0
    tmp2 = L_g*(sigma_g*sigma_g)/(math.pi*V_g)
    out[0] = 2.0*tmp2/tmp1**(5.0/6.0)
    out[1] = tmp2*((1792921.0/375000.0)*tmp0 + 1.0)/tmp1**(11.0/6.0)


@njit(cache=True, fastmath=True)
def dryden_longitudinal_filter(sigma_g, L_g, V_g, a, b, c):
    """Dryden longitudinal shaping filter (A, B, C) for unit white noise.

    Reference: MIL-F-8785C Sec. 3.7.2.2

    Args:
        sigma_g [m/s]: rms turbulence velocity of one component
        L_g [m]: scale length of one component
        V_g [m/s]: speed of the frozen field past the aircraft
        a: (1,) float64, written: A [1/s]
        b: (1,) float64, written: B
        c: (1,) float64, written: C [m/s^(1/2)]

    Operations after cse: 10
    """
    tmp0 = V_g/L_g
    a[0] = -tmp0
    b[0] = 1.0
    c[0] = math.sqrt(2.0)*sigma_g*tmp0*math.sqrt(L_g/V_g)


@njit(cache=True, fastmath=True)
def dryden_transverse_filter(sigma_g, L_g, V_g, a, b, c):
    """Dryden lateral / vertical shaping filter (A, B, C) for unit white noise.

    Reference: MIL-F-8785C Sec. 3.7.2.2

    Args:
        sigma_g [m/s]: rms turbulence velocity of one component
        L_g [m]: scale length of one component
        V_g [m/s]: speed of the frozen field past the aircraft
        a: (2, 2) float64, written: A
        b: (2,) float64, written: B
        c: (1, 2) float64, written: C

    Operations after cse: 16
    """
    tmp0 = (V_g*V_g)/(L_g*L_g)
    tmp1 = V_g/L_g
    tmp2 = sigma_g*math.sqrt(L_g/V_g)
    a[0, 0] = 0.0
    a[0, 1] = 1.0
    a[1, 0] = -tmp0
    a[1, 1] = -2.0*tmp1
    b[0] = 0.0
    b[1] = 1.0
    c[0, 0] = tmp0*tmp2
    c[0, 1] = math.sqrt(3.0)*tmp1*tmp2


@njit(cache=True, fastmath=True)
def low_altitude_turbulence(h_g, W_20, out):
    """Low-altitude intensities and scale lengths (h below 1000 ft).

    Reference: MIL-F-8785C Sec. 3.7.2.3

    Args:
        h_g [m]: height of the aircraft above the ground
        W_20 [m/s]: mean wind speed 20 ft above the ground
        out: (6,) float64, written: (sigma_u, sigma_v, sigma_w [m/s], L_u, L_v, L_w [m])

    Operations after cse: 7
    """
    tmp0 = 0.0027001312335958*h_g + 0.177
    tmp1 = (1.0/10.0)*W_20
    tmp2 = tmp0**(-0.4)*tmp1
    tmp3 = h_g*tmp0**(-1.2)
    out[0] = tmp2  # sigma_u
    out[1] = tmp2  # sigma_v
    out[2] = tmp1  # sigma_w
    out[3] = tmp3  # L_u
    out[4] = tmp3  # L_v
    out[5] = h_g  # L_w
