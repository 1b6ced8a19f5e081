# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module trim)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 4.2: the trim equations of the whole aircraft, with their exact Jacobian."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'trim_kinematics': 52,
}

# Row labels of the labelled outputs, by 'function.output': the runtime reads
# positions from here (never retyped).
OUTPUT_LABELS = {
    'trim_kinematics.out': ('u', 'v', 'w', 'p', 'q', 'r'),
}


@njit(cache=True, fastmath=True)
def trim_kinematics(Phi, Theta, condition, out, jacobian):
    """Body velocities and rates of a trim condition at given attitudes, and their derivatives with respect to the roll and pitch attitudes.

    Reference: Padfield Secs. 3A.2, 4.2

    Args:
        Phi [rad]: Euler roll angle (third rotation, about body x)
        Theta [rad]: Euler pitch angle (second rotation)
        condition: (7,) float64; trim condition (layouts.TRIM_CONDITION). Elements read:
            [0] V_f [m/s]: flight speed
            [1] gamma_f [rad]: climb angle of the flight path (+: climbing)
            [2] beta_f [rad]: heading minus track in the horizontal plane
            [3] Psi_dot_f [rad/s]: rate of turn (+: to starboard)
            [4] u_wf [m/s]: steady wind at the cg, north (the air's velocity)
            [5] v_wf [m/s]: steady wind at the cg, east
            [6] w_wf [m/s]: steady wind at the cg, down
        out: (6,) float64, written: (u, v, w [m/s], p, q, r [rad/s])
        jacobian: (6, 2) float64, written: d out / d (Phi, Theta)

    Operations after cse: 52
    """
    V_f = condition[0]  # airspeed [m/s]
    gamma_f = condition[1]  # flight_path_angle [rad]
    beta_f = condition[2]  # sideslip [rad]
    Psi_dot_f = condition[3]  # turn_rate [rad/s]
    u_wf = condition[4]  # wind_north [m/s]
    v_wf = condition[5]  # wind_east [m/s]
    w_wf = condition[6]  # wind_down [m/s]
    tmp0 = -V_f*math.sin(gamma_f) + w_wf
    tmp1 = math.sin(Theta)
    tmp2 = tmp0*tmp1
    tmp3 = V_f*math.cos(gamma_f)
    tmp4 = tmp3*math.cos(beta_f) + u_wf
    tmp5 = math.cos(Theta)
    tmp6 = -tmp3*math.sin(beta_f) + v_wf
    tmp7 = math.cos(Phi)
    tmp8 = math.sin(Phi)
    tmp9 = tmp1*tmp4
    tmp10 = tmp0*tmp5
    tmp11 = tmp10*tmp8 + tmp6*tmp7 + tmp8*tmp9
    tmp12 = tmp10*tmp7 - tmp6*tmp8 + tmp7*tmp9
    tmp13 = Psi_dot_f*tmp1
    tmp14 = Psi_dot_f*tmp5
    tmp15 = tmp14*tmp8
    tmp16 = tmp14*tmp7
    out[0] = -tmp2 + tmp4*tmp5  # u
    out[1] = tmp11  # v
    out[2] = tmp12  # w
    out[3] = -tmp13  # p
    out[4] = tmp15  # q
    out[5] = tmp16  # r
    jacobian[0, 0] = 0.0
    jacobian[0, 1] = -tmp10 - tmp9
    jacobian[1, 0] = tmp12
    jacobian[1, 1] = -tmp2*tmp8 + tmp4*tmp5*tmp8
    jacobian[2, 0] = -tmp11
    jacobian[2, 1] = -tmp2*tmp7 + tmp4*tmp5*tmp7
    jacobian[3, 0] = 0.0
    jacobian[3, 1] = -tmp14
    jacobian[4, 0] = tmp16
    jacobian[4, 1] = -tmp13*tmp8
    jacobian[5, 0] = -tmp15
    jacobian[5, 1] = -tmp13*tmp7
