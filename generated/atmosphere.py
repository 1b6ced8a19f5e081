# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module atmosphere)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""The International Standard Atmosphere's troposphere (ISO 2533; ICAO Doc 7488), part of the
aircraft model (Padfield Sec. 3.3 takes the air density at the flight altitude)."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'isa': 12,
}


@njit(cache=True, fastmath=True)
def isa(z_E, out):
    """ISA troposphere at altitude -z_E: density, pressure, temperature, speed of sound.

    Reference: ISO 2533 (International Standard Atmosphere), troposphere

    Args:
        z_E [m]: cg position along Earth z (down)
        out: (4,) float64, written: (rho [kg/m^3], p [Pa], T [K], a [m/s])

    Operations after cse: 12
    """
    tmp0 = 2.25576956446295e-5*z_E + 1.0
    out[0] = 1.22500001812429*tmp0**4.25587981271668
    out[1] = 101325.0*tmp0**5.25587981271668
    out[2] = 0.0065*z_E + 288.15
    out[3] = math.sqrt(2.612181117*z_E + 115799.9982867)
