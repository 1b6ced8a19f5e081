# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module axes)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Appendix 3A.1-3A.3: axes, Euler-angle kinematics, gravity, rigid-body motion."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'body_R_earth': 24,
    'euler_rates_R_body_rates': 10,
    'body_rates_R_euler_rates': 8,
    'gravity_body': 9,
    'rigid_body_derivatives': 132,
}

# Row labels of the labelled outputs, by 'function.output': the runtime reads
# positions from here (never retyped).
OUTPUT_LABELS = {
    'rigid_body_derivatives.out': ('u_dot', 'v_dot', 'w_dot', 'p_dot', 'q_dot', 'r_dot', 'Phi_dot', 'Theta_dot', 'Psi_dot', 'x_E_dot', 'y_E_dot', 'z_E_dot'),
}


@njit(cache=True, fastmath=True)
def body_R_earth(Phi, Theta, Psi, out):
    """Rotation from Earth to body axes: v_body = out @ v_earth.

    Reference: Padfield Sec. 3A.2 (rotations in the order yaw Psi, pitch Theta, roll Phi)

    Args:
        Phi [rad]: Euler roll angle (third rotation, about body x)
        Theta [rad]: Euler pitch angle (second rotation)
        Psi [rad]: Euler yaw angle (first rotation, about Earth z)
        out: (3, 3) float64, written: body_R_earth

    Operations after cse: 24
    """
    tmp0 = math.cos(Psi)
    tmp1 = math.cos(Theta)
    tmp2 = math.sin(Psi)
    tmp3 = math.sin(Theta)
    tmp4 = math.cos(Phi)
    tmp5 = math.sin(Phi)
    tmp6 = tmp0*tmp5
    tmp7 = tmp0*tmp4
    tmp8 = tmp2*tmp5
    out[0, 0] = tmp0*tmp1
    out[0, 1] = tmp1*tmp2
    out[0, 2] = -tmp3
    out[1, 0] = -tmp2*tmp4 + tmp3*tmp6
    out[1, 1] = tmp3*tmp8 + tmp7
    out[1, 2] = tmp1*tmp5
    out[2, 0] = tmp3*tmp7 + tmp8
    out[2, 1] = tmp2*tmp3*tmp4 - tmp6
    out[2, 2] = tmp1*tmp4


@njit(cache=True, fastmath=True)
def euler_rates_R_body_rates(Phi, Theta, out):
    """Euler-angle rates from body rates: (Phi', Theta', Psi') = out @ (p, q, r).

    Reference: Padfield Sec. 3A.2

    Args:
        Phi [rad]: Euler roll angle (third rotation, about body x)
        Theta [rad]: Euler pitch angle (second rotation)
        out: (3, 3) float64, written: the matrix; singular at Theta = +-90 deg

    Operations after cse: 10
    """
    tmp0 = math.sin(Phi)
    tmp1 = math.tan(Theta)
    tmp2 = math.cos(Phi)
    tmp3 = 1.0/(math.cos(Theta))
    out[0, 0] = 1.0
    out[0, 1] = tmp0*tmp1
    out[0, 2] = tmp1*tmp2
    out[1, 0] = 0.0
    out[1, 1] = tmp2
    out[1, 2] = -tmp0
    out[2, 0] = 0.0
    out[2, 1] = tmp0*tmp3
    out[2, 2] = tmp2*tmp3


@njit(cache=True, fastmath=True)
def body_rates_R_euler_rates(Phi, Theta, out):
    """Body rates from Euler-angle rates: (p, q, r) = out @ (Phi', Theta', Psi').

    Reference: Padfield Sec. 3A.2

    Args:
        Phi [rad]: Euler roll angle (third rotation, about body x)
        Theta [rad]: Euler pitch angle (second rotation)
        out: (3, 3) float64, written: the matrix

    Operations after cse: 8
    """
    tmp0 = math.cos(Phi)
    tmp1 = math.cos(Theta)
    tmp2 = math.sin(Phi)
    out[0, 0] = 1.0
    out[0, 1] = 0.0
    out[0, 2] = -math.sin(Theta)
    out[1, 0] = 0.0
    out[1, 1] = tmp0
    out[1, 2] = tmp1*tmp2
    out[2, 0] = 0.0
    out[2, 1] = -tmp2
    out[2, 2] = tmp0*tmp1


@njit(cache=True, fastmath=True)
def gravity_body(Phi, Theta, g, out):
    """Gravitational acceleration resolved in body axes.

    Reference: Padfield Sec. 3A.3

    Args:
        Phi [rad]: Euler roll angle (third rotation, about body x)
        Theta [rad]: Euler pitch angle (second rotation)
        g [m/s^2]: acceleration due to gravity
        out: (3,) float64, written: (g_x, g_y, g_z) [m/s^2]

    Operations after cse: 9
    """
    tmp0 = g*math.cos(Theta)
    out[0] = -g*math.sin(Theta)
    out[1] = tmp0*math.sin(Phi)
    out[2] = tmp0*math.cos(Phi)


@njit(cache=True, fastmath=True)
def rigid_body_derivatives(state, loads, params, out):
    """Rigid-body equations of motion about the cg: rates of the 12 rigid-body states.

    Reference: Padfield Sec. 3A.1 (Newton-Euler, full inertia tensor) and Sec. 3A.2 (kinematics)

    Args:
        state: (12,) float64; state vector (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
        loads: (6,) float64; external loads at the cg, body axes, gravity excluded. Elements read:
            [0] X [N]: external force along body x
            [1] Y [N]: external force along body y
            [2] Z [N]: external force along body z
            [3] L [N*m]: external moment about body x through the cg
            [4] M [N*m]: external moment about body y through the cg
            [5] N [N*m]: external moment about body z through the cg
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
        out: (12,) float64, written; rows [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]: state derivative, rigid-body rows

    Operations after cse: 132
    """
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    p = state[3]  # roll_rate [rad/s]
    q = state[4]  # pitch_rate [rad/s]
    r = state[5]  # yaw_rate [rad/s]
    Phi = state[6]  # roll_attitude [rad]
    Theta = state[7]  # pitch_attitude [rad]
    Psi = state[8]  # heading [rad]
    X = loads[0]  # force_x [N]
    Y = loads[1]  # force_y [N]
    Z = loads[2]  # force_z [N]
    L = loads[3]  # rolling_moment [N*m]
    M = loads[4]  # pitching_moment [N*m]
    N = loads[5]  # yawing_moment [N*m]
    M_a = params[0]  # mass [kg]
    I_xx = params[1]  # roll_inertia [kg*m^2]
    I_yy = params[2]  # pitch_inertia [kg*m^2]
    I_zz = params[3]  # yaw_inertia [kg*m^2]
    I_xz = params[4]  # roll_yaw_product_of_inertia [kg*m^2]
    g = params[5]  # gravity [m/s^2]
    tmp0 = math.sin(Theta)
    tmp1 = 1.0/(M_a)
    tmp2 = math.sin(Phi)
    tmp3 = math.cos(Theta)
    tmp4 = g*tmp3
    tmp5 = math.cos(Phi)
    tmp6 = (I_xz*I_xz)
    tmp7 = 1.0/((I_xx*I_zz - tmp6))
    tmp8 = q*r
    tmp9 = p*q
    tmp10 = I_xz*tmp9
    tmp11 = I_yy*tmp8
    tmp12 = I_xz*tmp8
    tmp13 = math.tan(Theta)
    tmp14 = q*tmp2
    tmp15 = r*tmp5
    tmp16 = 1.0/(tmp3)
    tmp17 = math.sin(Psi)
    tmp18 = math.cos(Psi)
    tmp19 = tmp18*tmp2
    tmp20 = tmp17*tmp2
    tmp21 = tmp18*tmp5
    tmp22 = tmp3*u
    out[0] = X*tmp1 - g*tmp0 - q*w + r*v  # u_dot
    out[1] = Y*tmp1 + p*w - r*u + tmp2*tmp4  # v_dot
    out[2] = Z*tmp1 - p*v + q*u + tmp4*tmp5  # w_dot
    out[3] = tmp7*(I_xx*tmp10 + I_xz*N - I_yy*tmp10 - (I_zz*I_zz)*tmp8 + I_zz*L + I_zz*tmp10 + I_zz*tmp11 - tmp6*tmp8)  # p_dot
    out[4] = -(I_xx*p*r + I_xz*(p*p) - I_xz*(r*r) - I_zz*p*r - M)/I_yy  # q_dot
    out[5] = tmp7*((I_xx*I_xx)*tmp9 - I_xx*I_yy*tmp9 + I_xx*N - I_xx*tmp12 + I_xz*L + I_xz*tmp11 - I_zz*tmp12 + tmp6*tmp9)  # r_dot
    out[6] = p + tmp13*tmp14 + tmp13*tmp15  # Phi_dot
    out[7] = q*tmp5 - r*tmp2  # Theta_dot
    out[8] = tmp14*tmp16 + tmp15*tmp16  # Psi_dot
    out[9] = tmp18*tmp22 + v*(tmp0*tmp19 - tmp17*tmp5) + w*(tmp0*tmp21 + tmp20)  # x_E_dot
    out[10] = tmp17*tmp22 + v*(tmp0*tmp20 + tmp21) + w*(tmp0*tmp17*tmp5 - tmp19)  # y_E_dot
    out[11] = -tmp0*u + tmp2*tmp3*v + tmp3*tmp5*w  # z_E_dot
