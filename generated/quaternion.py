# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module quaternion)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Attitude as a quaternion: kinematics, direction cosines, conversion to and from Euler angles."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'quaternion_from_euler': 26,
    'euler_from_quaternion': 45,
    'body_R_earth_from_quaternion': 47,
    'quaternion_rates': 41,
}


@njit(cache=True, fastmath=True)
def quaternion_from_euler(Phi, Theta, Psi, out):
    """The attitude quaternion of Euler angles (yaw, pitch, roll sequence).

    Reference: Stevens, Lewis & Johnson (2016) Sec. 1.8; Padfield Sec. 3A.2

    Args:
        Phi [rad]: Euler roll angle (third rotation, about body x)
        Theta [rad]: Euler pitch angle (second rotation)
        Psi [rad]: Euler yaw angle (first rotation, about Earth z)
        out: (4,) float64, written: (q_0, q_1, q_2, q_3), unit norm

    Operations after cse: 26
    """
    tmp0 = (1.0/2.0)*Phi
    tmp1 = math.cos(tmp0)
    tmp2 = (1.0/2.0)*Psi
    tmp3 = math.cos(tmp2)
    tmp4 = (1.0/2.0)*Theta
    tmp5 = math.cos(tmp4)
    tmp6 = tmp3*tmp5
    tmp7 = math.sin(tmp0)
    tmp8 = math.sin(tmp2)
    tmp9 = math.sin(tmp4)
    tmp10 = tmp8*tmp9
    tmp11 = tmp3*tmp9
    out[0] = tmp1*tmp6 + tmp10*tmp7
    out[1] = -tmp1*tmp10 + tmp6*tmp7
    out[2] = tmp1*tmp11 + tmp5*tmp7*tmp8
    out[3] = tmp1*tmp5*tmp8 - tmp11*tmp7


@njit(cache=True, fastmath=True)
def euler_from_quaternion(quaternion, out):
    """Euler angles of an attitude quaternion (outputs; singular only in Phi and Psi separately at Theta = +-90 deg).

    Reference: Stevens, Lewis & Johnson (2016) Sec. 1.8; Padfield Sec. 3A.2

    Args:
        quaternion: (4,) float64; attitude quaternion (layouts.QUATERNION). Elements read:
            [0] q_0 [1]: attitude quaternion, scalar part cos(angle / 2)
            [1] q_1 [1]: attitude quaternion, x (north) vector part
            [2] q_2 [1]: attitude quaternion, y (east) vector part
            [3] q_3 [1]: attitude quaternion, z (down) vector part
        out: (3,) float64, written: (Phi, Theta, Psi) [rad], layouts.EULER_ANGLES

    Operations after cse: 45
    """
    q_0 = quaternion[0]  # attitude_quaternion_0 [1]
    q_1 = quaternion[1]  # attitude_quaternion_1 [1]
    q_2 = quaternion[2]  # attitude_quaternion_2 [1]
    q_3 = quaternion[3]  # attitude_quaternion_3 [1]
    tmp0 = (q_1*q_1)
    tmp1 = (q_2*q_2)
    tmp2 = (q_0*q_0)
    tmp3 = (q_3*q_3)
    tmp4 = tmp2 + tmp3
    tmp5 = tmp0 + tmp1 + tmp4
    tmp6 = 1.0/(tmp5)
    tmp7 = 2.0*q_0
    tmp8 = q_1*tmp7 + 2.0*q_2*q_3
    tmp9 = -tmp1
    tmp10 = -tmp0 + tmp4 + tmp9
    tmp11 = 1.0/(tmp5*tmp5)
    out[0] = math.atan2(tmp6*tmp8, tmp10*tmp6)
    out[1] = math.atan2(-tmp6*(2.0*q_1*q_3 - q_2*tmp7), math.sqrt((tmp10*tmp10)*tmp11 + tmp11*(tmp8*tmp8)))
    out[2] = math.atan2(tmp6*(2.0*q_1*q_2 + q_3*tmp7), tmp6*(tmp0 + tmp2 - tmp3 + tmp9))


@njit(cache=True, fastmath=True)
def body_R_earth_from_quaternion(quaternion, out):
    """Rotation from Earth to body axes of a quaternion (normalised by |q|^2): v_body = out @ v_earth.

    Reference: Stevens, Lewis & Johnson (2016) Sec. 1.8; Padfield Sec. 3A.2

    Args:
        quaternion: (4,) float64; attitude quaternion (layouts.QUATERNION). Elements read:
            [0] q_0 [1]: attitude quaternion, scalar part cos(angle / 2)
            [1] q_1 [1]: attitude quaternion, x (north) vector part
            [2] q_2 [1]: attitude quaternion, y (east) vector part
            [3] q_3 [1]: attitude quaternion, z (down) vector part
        out: (3, 3) float64, written: body_R_earth

    Operations after cse: 47
    """
    q_0 = quaternion[0]  # attitude_quaternion_0 [1]
    q_1 = quaternion[1]  # attitude_quaternion_1 [1]
    q_2 = quaternion[2]  # attitude_quaternion_2 [1]
    q_3 = quaternion[3]  # attitude_quaternion_3 [1]
    tmp0 = (q_2*q_2)
    tmp1 = (q_3*q_3)
    tmp2 = (q_0*q_0)
    tmp3 = (q_1*q_1)
    tmp4 = tmp2 + tmp3
    tmp5 = 1.0/((tmp0 + tmp1 + tmp4))
    tmp6 = -tmp0
    tmp7 = -tmp1
    tmp8 = 2.0*q_0
    tmp9 = q_3*tmp8
    tmp10 = 2.0*q_1
    tmp11 = q_2*tmp8
    tmp12 = tmp2 - tmp3
    tmp13 = q_1*tmp8
    out[0, 0] = tmp5*(tmp4 + tmp6 + tmp7)
    out[0, 1] = tmp5*(q_2*tmp10 + tmp9)
    out[0, 2] = tmp5*(2.0*q_1*q_3 - tmp11)
    out[1, 0] = tmp5*(2.0*q_1*q_2 - tmp9)
    out[1, 1] = tmp5*(tmp0 + tmp12 + tmp7)
    out[1, 2] = tmp5*(2.0*q_2*q_3 + tmp13)
    out[2, 0] = tmp5*(q_3*tmp10 + tmp11)
    out[2, 1] = tmp5*(2.0*q_2*q_3 - tmp13)
    out[2, 2] = tmp5*(tmp1 + tmp12 + tmp6)


@njit(cache=True, fastmath=True)
def quaternion_rates(quaternion, p, q, r, out):
    """dq/dt = Omega(p, q, r) q / 2 + K (1 - |q|^2) q, with the constraint-stabilising gain K = NORM_GAIN.

    Reference: Stevens, Lewis & Johnson (2016) Sec. 1.8; Padfield Sec. 3A.2

    Args:
        quaternion: (4,) float64; attitude quaternion (layouts.QUATERNION). Elements read:
            [0] q_0 [1]: attitude quaternion, scalar part cos(angle / 2)
            [1] q_1 [1]: attitude quaternion, x (north) vector part
            [2] q_2 [1]: attitude quaternion, y (east) vector part
            [3] q_3 [1]: attitude quaternion, z (down) vector part
        p [rad/s]: body angular velocity about x
        q [rad/s]: body angular velocity about y
        r [rad/s]: body angular velocity about z
        out: (4,) float64, written: d (q_0, q_1, q_2, q_3) / dt [1/s]

    Operations after cse: 41
    """
    q_0 = quaternion[0]  # attitude_quaternion_0 [1]
    q_1 = quaternion[1]  # attitude_quaternion_1 [1]
    q_2 = quaternion[2]  # attitude_quaternion_2 [1]
    q_3 = quaternion[3]  # attitude_quaternion_3 [1]
    tmp0 = (1.0/2.0)*p
    tmp1 = (1.0/2.0)*q_2
    tmp2 = (1.0/2.0)*q_3
    tmp3 = -(q_0*q_0) - (q_1*q_1) - (q_2*q_2) - (q_3*q_3) + 1.0
    tmp4 = (1.0/2.0)*q
    tmp5 = (1.0/2.0)*r
    out[0] = -q*tmp1 + q_0*tmp3 - q_1*tmp0 - r*tmp2
    out[1] = -q*tmp2 + q_0*tmp0 + q_1*tmp3 + r*tmp1
    out[2] = q_0*tmp4 - q_1*tmp5 + q_2*tmp3 + q_3*tmp0
    out[3] = q_0*tmp5 + q_1*tmp4 - q_2*tmp0 + q_3*tmp3
