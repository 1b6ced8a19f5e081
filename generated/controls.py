# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module controls)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.5: the flight control system. Pilot controls (fractions of travel) through
mixing and gearing to blade-pitch demands; first-order actuators; optional rate and attitude
feedback (SAS)."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'blade_pitch_from_pilot': 12,
    'pilot_from_blade_pitch': 22,
}


@njit(cache=True, fastmath=True)
def blade_pitch_from_pilot(pilot, params, out):
    """Blade-pitch demands from the pilot's controls (gearing and mixing).

    Reference: Padfield Sec. 3.2.5 (flight control system; gearing conventions in the module)

    Args:
        pilot: (4,) float64; pilot controls (layouts.PILOT_CONTROL). Elements read:
            [0] eta_c [1]: 0: fully down, 1: fully up
            [1] eta_1s [1]: -1: fully aft, +1: fully forward
            [2] eta_1c [1]: -1: fully left, +1: fully right
            [3] eta_p [1]: -1: full left pedal, +1: full right pedal
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
            [139] theta_0_min [rad]: theta_0 with the lever fully down
            [140] theta_0_range [rad]: theta_0 travel, lever down to up
            [141] theta_1s_range [rad]: |theta_1s| at full stick travel
            [142] theta_1c_range [rad]: |theta_1c| at full stick travel
            [143] theta_0T_mid [rad]: theta_0T, pedals centred
            [144] theta_0T_range [rad]: |theta_0T - mid| at full pedal
            [145] k_c1s [rad]: theta_1s per unit collective lever
            [146] k_cT [rad]: theta_0T per unit collective lever
        out: (4,) float64, written: blade-pitch demands, layouts.CONTROL [rad]

    Operations after cse: 12
    """
    eta_c = pilot[0]  # collective_lever [1]
    eta_1s = pilot[1]  # longitudinal_stick [1]
    eta_1c = pilot[2]  # lateral_stick [1]
    eta_p = pilot[3]  # pedals [1]
    s_Omega = params[22]  # rotation_sense [1]
    theta_0_min = params[139]  # collective_pitch_lever_down [rad]
    theta_0_range = params[140]  # collective_pitch_range [rad]
    theta_1s_range = params[141]  # longitudinal_cyclic_range [rad]
    theta_1c_range = params[142]  # lateral_cyclic_range [rad]
    theta_0T_mid = params[143]  # tail_rotor_collective_pedals_centred [rad]
    theta_0T_range = params[144]  # pedal_range [rad]
    k_c1s = params[145]  # collective_to_longitudinal_mixing [rad]
    k_cT = params[146]  # collective_to_tail_rotor_mixing [rad]
    out[0] = eta_c*theta_0_range + theta_0_min
    out[1] = -eta_1s*theta_1s_range + eta_c*k_c1s
    out[2] = -eta_1c*s_Omega*theta_1c_range
    out[3] = eta_c*k_cT - eta_p*theta_0T_range + theta_0T_mid


@njit(cache=True, fastmath=True)
def pilot_from_blade_pitch(demand, params, out):
    """The pilot's controls that demand the given blade pitch (inverse gearing).

    Reference: Padfield Sec. 3.2.5 (flight control system; gearing conventions in the module)

    Args:
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
            [139] theta_0_min [rad]: theta_0 with the lever fully down
            [140] theta_0_range [rad]: theta_0 travel, lever down to up
            [141] theta_1s_range [rad]: |theta_1s| at full stick travel
            [142] theta_1c_range [rad]: |theta_1c| at full stick travel
            [143] theta_0T_mid [rad]: theta_0T, pedals centred
            [144] theta_0T_range [rad]: |theta_0T - mid| at full pedal
            [145] k_c1s [rad]: theta_1s per unit collective lever
            [146] k_cT [rad]: theta_0T per unit collective lever
        out: (4,) float64, written: pilot controls, layouts.PILOT_CONTROL

    Operations after cse: 22
    """
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    s_Omega = params[22]  # rotation_sense [1]
    theta_0_min = params[139]  # collective_pitch_lever_down [rad]
    theta_0_range = params[140]  # collective_pitch_range [rad]
    theta_1s_range = params[141]  # longitudinal_cyclic_range [rad]
    theta_1c_range = params[142]  # lateral_cyclic_range [rad]
    theta_0T_mid = params[143]  # tail_rotor_collective_pedals_centred [rad]
    theta_0T_range = params[144]  # pedal_range [rad]
    k_c1s = params[145]  # collective_to_longitudinal_mixing [rad]
    k_cT = params[146]  # collective_to_tail_rotor_mixing [rad]
    tmp0 = 1.0/(theta_0_range)
    out[0] = tmp0*(theta_0_d - theta_0_min)
    out[1] = tmp0*(k_c1s*theta_0_d - k_c1s*theta_0_min - theta_0_range*theta_1s_d)/theta_1s_range
    out[2] = -theta_1c_d/(s_Omega*theta_1c_range)
    out[3] = tmp0*(k_cT*theta_0_d - k_cT*theta_0_min - theta_0T_d*theta_0_range + theta_0T_mid*theta_0_range)/theta_0T_range
