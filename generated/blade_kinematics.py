# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module blade_kinematics)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Appendix 3A.4-3A.5: blade-element kinematics and the rotor's planes of reference."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'hub_R_body': 3,
    'blade_R_hub': 14,
    'blade_R_body': 26,
    'hubwind_R_hub': 3,
    'hub_wind_azimuth': 1,
    'tpp_R_hub': 11,
    'nfp_R_hub': 12,
    'hub_motion': 22,
    'blade_element_position_earth': 64,
    'blade_element_velocity': 94,
    'blade_element_acceleration': 197,
}


@njit(cache=True, fastmath=True)
def hub_R_body(gamma_s, out):
    """Rotation from body to hub (shaft) axes.

    Reference: Padfield Sec. 3A.5

    Args:
        gamma_s [rad]: forward tilt of the shaft from body -z
        out: (3, 3) float64, written: hub_R_body

    Operations after cse: 3
    """
    tmp0 = math.cos(gamma_s)
    tmp1 = math.sin(gamma_s)
    out[0, 0] = tmp0
    out[0, 1] = 0.0
    out[0, 2] = tmp1
    out[1, 0] = 0.0
    out[1, 1] = 1.0
    out[1, 2] = 0.0
    out[2, 0] = -tmp1
    out[2, 1] = 0.0
    out[2, 2] = tmp0


@njit(cache=True, fastmath=True)
def blade_R_hub(psi, beta, s_Omega, out):
    """Rotation from hub axes to the rotating, flapping blade axes.

    Reference: Padfield Sec. 3A.4

    Args:
        psi [rad]: blade azimuth, zero over the tail, increasing with rotation
        beta [rad]: blade flap angle about the hinge, positive up
        s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3, 3) float64, written: blade_R_hub

    Operations after cse: 14
    """
    tmp0 = math.cos(beta)
    tmp1 = math.cos(psi)
    tmp2 = math.sin(psi)
    tmp3 = s_Omega*tmp2
    tmp4 = math.sin(beta)
    out[0, 0] = -tmp0*tmp1
    out[0, 1] = tmp0*tmp3
    out[0, 2] = -tmp4
    out[1, 0] = tmp2
    out[1, 1] = s_Omega*tmp1
    out[1, 2] = 0.0
    out[2, 0] = tmp1*tmp4
    out[2, 1] = -tmp3*tmp4
    out[2, 2] = -tmp0


@njit(cache=True, fastmath=True)
def blade_R_body(psi, beta, gamma_s, s_Omega, out):
    """Rotation from body axes to blade axes.

    Reference: Padfield Sec. 3A.4-3A.5

    Args:
        psi [rad]: blade azimuth, zero over the tail, increasing with rotation
        beta [rad]: blade flap angle about the hinge, positive up
        gamma_s [rad]: forward tilt of the shaft from body -z
        s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3, 3) float64, written: blade_R_body

    Operations after cse: 26
    """
    tmp0 = math.sin(beta)
    tmp1 = math.sin(gamma_s)
    tmp2 = tmp0*tmp1
    tmp3 = math.cos(psi)
    tmp4 = math.cos(beta)
    tmp5 = math.cos(gamma_s)
    tmp6 = tmp4*tmp5
    tmp7 = math.sin(psi)
    tmp8 = s_Omega*tmp7
    tmp9 = tmp0*tmp5
    tmp10 = tmp1*tmp4
    out[0, 0] = tmp2 - tmp3*tmp6
    out[0, 1] = tmp4*tmp8
    out[0, 2] = -tmp10*tmp3 - tmp9
    out[1, 0] = tmp5*tmp7
    out[1, 1] = s_Omega*tmp3
    out[1, 2] = tmp1*tmp7
    out[2, 0] = tmp10 + tmp3*tmp9
    out[2, 1] = -tmp0*tmp8
    out[2, 2] = tmp2*tmp3 - tmp6


@njit(cache=True, fastmath=True)
def hubwind_R_hub(psi_w, out):
    """Rotation from hub axes to hub-wind axes.

    Reference: Padfield Sec. 3A.5

    Args:
        psi_w [rad]: azimuth of the hub-wind x axis from hub x, about hub z
        out: (3, 3) float64, written: hubwind_R_hub

    Operations after cse: 3
    """
    tmp0 = math.cos(psi_w)
    tmp1 = math.sin(psi_w)
    out[0, 0] = tmp0
    out[0, 1] = tmp1
    out[0, 2] = 0.0
    out[1, 0] = -tmp1
    out[1, 1] = tmp0
    out[1, 2] = 0.0
    out[2, 0] = 0.0
    out[2, 1] = 0.0
    out[2, 2] = 1.0


@njit(cache=True, fastmath=True)
def hub_wind_azimuth(u_h, v_h, out):
    """Azimuth of the hub-wind x axis: atan2(v_h, u_h).

    Reference: Padfield Sec. 3A.5

    Args:
        u_h [m/s]: hub velocity along hub x
        v_h [m/s]: hub velocity along hub y
        out: (1,) float64, written: (psi_w,) [rad]

    Operations after cse: 1
    """
    out[0] = math.atan2(v_h, u_h)


@njit(cache=True, fastmath=True)
def tpp_R_hub(beta_1c, beta_1s, s_Omega, out):
    """Rotation from hub axes to tip-path-plane axes.

    Reference: Padfield Sec. 3A.5

    Args:
        beta_1c [rad]: flap cos(psi) component
        beta_1s [rad]: flap sin(psi) component
        s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3, 3) float64, written: tpp_R_hub

    Operations after cse: 11
    """
    tmp0 = math.cos(beta_1c)
    tmp1 = math.sin(beta_1c)
    tmp2 = beta_1s*s_Omega
    tmp3 = math.sin(tmp2)
    tmp4 = math.cos(tmp2)
    out[0, 0] = tmp0
    out[0, 1] = 0.0
    out[0, 2] = tmp1
    out[1, 0] = tmp1*tmp3
    out[1, 1] = tmp4
    out[1, 2] = -tmp0*tmp3
    out[2, 0] = -tmp1*tmp4
    out[2, 1] = tmp3
    out[2, 2] = tmp0*tmp4


@njit(cache=True, fastmath=True)
def nfp_R_hub(theta_1s, theta_1c, s_Omega, out):
    """Rotation from hub axes to no-feathering-plane axes.

    Reference: Padfield Sec. 3A.5

    Args:
        theta_1s [rad]: cyclic pitch, sin(psi) component
        theta_1c [rad]: cyclic pitch, cos(psi) component
        s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3, 3) float64, written: nfp_R_hub

    Operations after cse: 12
    """
    tmp0 = math.cos(theta_1s)
    tmp1 = math.sin(theta_1s)
    tmp2 = s_Omega*theta_1c
    tmp3 = math.sin(tmp2)
    tmp4 = math.cos(tmp2)
    out[0, 0] = tmp0
    out[0, 1] = 0.0
    out[0, 2] = -tmp1
    out[1, 0] = -tmp1*tmp3
    out[1, 1] = tmp4
    out[1, 2] = -tmp0*tmp3
    out[2, 0] = tmp1*tmp4
    out[2, 1] = tmp3
    out[2, 2] = tmp0*tmp4


@njit(cache=True, fastmath=True)
def hub_motion(state, params, out):
    """Hub velocity and body angular velocity in hub axes.

    Reference: Padfield Sec. 3A.4-3A.5

    Args:
        state: (12,) float64; state vector (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
        out: (6,) float64, written: (u_h, v_h, w_h) [m/s], (p_h, q_h, r_h) [rad/s]

    Operations after cse: 22
    """
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    p = state[3]  # roll_rate [rad/s]
    q = state[4]  # pitch_rate [rad/s]
    r = state[5]  # yaw_rate [rad/s]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    tmp0 = -h_R*q + u
    tmp1 = math.cos(gamma_s)
    tmp2 = q*x_cg + w
    tmp3 = math.sin(gamma_s)
    out[0] = tmp0*tmp1 + tmp2*tmp3
    out[1] = h_R*p - r*x_cg + v
    out[2] = -tmp0*tmp3 + tmp1*tmp2
    out[3] = p*tmp1 + r*tmp3
    out[4] = q
    out[5] = -p*tmp3 + r*tmp1


@njit(cache=True, fastmath=True)
def blade_element_position_earth(state, psi, beta, r_b, params, out):
    """Position of a blade element in Earth axes.

    Reference: Padfield Sec. 3A.4

    Args:
        state: (12,) float64; state vector (layouts.STATE). Elements read:
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
            [9] x_E [m]: cg position along Earth x (north)
            [10] y_E [m]: cg position along Earth y (east)
            [11] z_E [m]: cg position along Earth z (down)
        psi [rad]: blade azimuth, zero over the tail, increasing with rotation
        beta [rad]: blade flap angle about the hinge, positive up
        r_b [m]: distance of the blade element from the flap hinge
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3,) float64, written: (x, y, z) [m], Earth axes

    Operations after cse: 64
    """
    Phi = state[6]  # roll_attitude [rad]
    Theta = state[7]  # pitch_attitude [rad]
    Psi = state[8]  # heading [rad]
    x_E = state[9]  # north_position [m]
    y_E = state[10]  # east_position [m]
    z_E = state[11]  # down_position [m]
    e = params[18]  # hinge_offset [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = math.sin(Phi)
    tmp1 = math.sin(Psi)
    tmp2 = tmp0*tmp1
    tmp3 = math.sin(Theta)
    tmp4 = math.cos(Phi)
    tmp5 = math.cos(Psi)
    tmp6 = tmp4*tmp5
    tmp7 = math.cos(psi)
    tmp8 = r_b*math.cos(beta)
    tmp9 = -e*tmp7 - tmp7*tmp8
    tmp10 = math.sin(gamma_s)
    tmp11 = math.cos(gamma_s)
    tmp12 = r_b*math.sin(beta)
    tmp13 = -h_R + tmp10*tmp9 - tmp11*tmp12
    tmp14 = tmp0*tmp5
    tmp15 = s_Omega*math.sin(psi)
    tmp16 = e*tmp15 + tmp15*tmp8
    tmp17 = tmp10*tmp12 + tmp11*tmp9 - x_cg
    tmp18 = math.cos(Theta)
    tmp19 = tmp17*tmp18
    out[0] = tmp13*(tmp2 + tmp3*tmp6) + tmp16*(-tmp1*tmp4 + tmp14*tmp3) + tmp19*tmp5 + x_E
    out[1] = tmp1*tmp19 + tmp13*(tmp1*tmp3*tmp4 - tmp14) + tmp16*(tmp2*tmp3 + tmp6) + y_E
    out[2] = tmp0*tmp16*tmp18 + tmp13*tmp18*tmp4 - tmp17*tmp3 + z_E


@njit(cache=True, fastmath=True)
def blade_element_velocity(state, psi, Omega, beta, beta_dot, r_b, params, out):
    """Inertial velocity of a blade element, blade axes.

    Reference: Padfield Sec. 3A.4 (transport theorem in body axes, resolved in blade axes)

    Args:
        state: (12,) float64; state vector (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
        psi [rad]: blade azimuth, zero over the tail, increasing with rotation
        Omega [rad/s]: rotor angular speed, positive
        beta [rad]: blade flap angle about the hinge, positive up
        beta_dot [rad/s]: blade flap rate
        r_b [m]: distance of the blade element from the flap hinge
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3,) float64, written: (along x_b, y_b, z_b) [m/s]

    Operations after cse: 94
    """
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    p = state[3]  # roll_rate [rad/s]
    q = state[4]  # pitch_rate [rad/s]
    r = state[5]  # yaw_rate [rad/s]
    e = params[18]  # hinge_offset [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = math.sin(beta)
    tmp1 = math.sin(gamma_s)
    tmp2 = tmp0*tmp1
    tmp3 = math.cos(psi)
    tmp4 = math.cos(beta)
    tmp5 = math.cos(gamma_s)
    tmp6 = tmp4*tmp5
    tmp7 = tmp1*tmp4
    tmp8 = tmp0*tmp5
    tmp9 = r_b*tmp8
    tmp10 = e*tmp3
    tmp11 = r_b*tmp4
    tmp12 = tmp11*tmp3
    tmp13 = -tmp10 - tmp12
    tmp14 = -h_R + tmp1*tmp13 - tmp9
    tmp15 = math.sin(psi)
    tmp16 = e*tmp15
    tmp17 = tmp11*tmp15
    tmp18 = s_Omega*tmp16 + s_Omega*tmp17
    tmp19 = Omega*(tmp16 + tmp17)
    tmp20 = beta_dot*(r_b*tmp7 + tmp3*tmp9) + q*tmp14 - r*tmp18 + tmp19*tmp5 + u
    tmp21 = r_b*tmp2
    tmp22 = tmp13*tmp5 + tmp21 - x_cg
    tmp23 = beta_dot*(-r_b*tmp6 + tmp21*tmp3) + p*tmp18 - q*tmp22 + tmp1*tmp19 + w
    tmp24 = s_Omega*(Omega*(s_Omega*tmp10 + s_Omega*tmp12) - beta_dot*r_b*s_Omega*tmp0*tmp15 - p*tmp14 + r*tmp22 + v)
    tmp25 = tmp15*tmp24
    out[0] = tmp20*(tmp2 - tmp3*tmp6) + tmp23*(-tmp3*tmp7 - tmp8) + tmp25*tmp4
    out[1] = tmp1*tmp15*tmp23 + tmp15*tmp20*tmp5 + tmp24*tmp3
    out[2] = -tmp0*tmp25 + tmp20*(tmp3*tmp8 + tmp7) + tmp23*(tmp2*tmp3 - tmp6)


@njit(cache=True, fastmath=True)
def blade_element_acceleration(state, state_dot, psi, Omega, Omega_dot, beta, beta_dot, beta_ddot, r_b, params, out):
    """Inertial acceleration of a blade element, blade axes.

    Reference: Padfield Sec. 3A.4 (transport theorem in body axes, resolved in blade axes)

    Args:
        state: (12,) float64; state vector (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
        state_dot: (12,) float64; time derivative of the state vector. Elements read:
            [0] u_dot [m/s/s]: d/dt of cg velocity along body x (forward)
            [1] v_dot [m/s/s]: d/dt of cg velocity along body y (starboard)
            [2] w_dot [m/s/s]: d/dt of cg velocity along body z (down)
            [3] p_dot [rad/s/s]: d/dt of body angular velocity about x
            [4] q_dot [rad/s/s]: d/dt of body angular velocity about y
            [5] r_dot [rad/s/s]: d/dt of body angular velocity about z
        psi [rad]: blade azimuth, zero over the tail, increasing with rotation
        Omega [rad/s]: rotor angular speed, positive
        Omega_dot [rad/s^2]: rate of change of rotor speed
        beta [rad]: blade flap angle about the hinge, positive up
        beta_dot [rad/s]: blade flap rate
        beta_ddot [rad/s^2]: blade flap acceleration
        r_b [m]: distance of the blade element from the flap hinge
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3,) float64, written: (along x_b, y_b, z_b) [m/s^2]

    Operations after cse: 197
    """
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    p = state[3]  # roll_rate [rad/s]
    q = state[4]  # pitch_rate [rad/s]
    r = state[5]  # yaw_rate [rad/s]
    u_dot = state_dot[0]  # forward_velocity_derivative [m/s/s]
    v_dot = state_dot[1]  # lateral_velocity_derivative [m/s/s]
    w_dot = state_dot[2]  # vertical_velocity_derivative [m/s/s]
    p_dot = state_dot[3]  # roll_rate_derivative [rad/s/s]
    q_dot = state_dot[4]  # pitch_rate_derivative [rad/s/s]
    r_dot = state_dot[5]  # yaw_rate_derivative [rad/s/s]
    e = params[18]  # hinge_offset [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = math.sin(beta)
    tmp1 = math.sin(gamma_s)
    tmp2 = tmp0*tmp1
    tmp3 = math.cos(psi)
    tmp4 = math.cos(beta)
    tmp5 = math.cos(gamma_s)
    tmp6 = tmp4*tmp5
    tmp7 = e*tmp3
    tmp8 = r_b*tmp4
    tmp9 = tmp3*tmp8
    tmp10 = tmp7 + tmp9
    tmp11 = Omega*tmp10
    tmp12 = math.sin(psi)
    tmp13 = tmp0*tmp5
    tmp14 = r_b*tmp13
    tmp15 = tmp12*tmp14
    tmp16 = tmp1*tmp4
    tmp17 = r_b*tmp16
    tmp18 = tmp14*tmp3 + tmp17
    tmp19 = r_b*tmp2
    tmp20 = e*tmp12
    tmp21 = tmp12*tmp8
    tmp22 = s_Omega*tmp21
    tmp23 = s_Omega*tmp20 + tmp22
    tmp24 = -tmp10
    tmp25 = tmp19 + tmp24*tmp5 - x_cg
    tmp26 = p*tmp23 - q*tmp25
    tmp27 = -h_R + tmp1*tmp24 - tmp14
    tmp28 = -p*tmp27 + r*tmp25
    tmp29 = s_Omega*tmp7 + s_Omega*tmp9
    tmp30 = beta_dot*tmp12
    tmp31 = r_b*s_Omega*tmp0
    tmp32 = 2.0*Omega*tmp29 - 2.0*tmp30*tmp31
    tmp33 = -r_b*tmp6 + tmp19*tmp3
    tmp34 = tmp20 + tmp21
    tmp35 = Omega*tmp34
    tmp36 = beta_dot*tmp33 + tmp1*tmp35
    tmp37 = 2.0*q
    tmp38 = Omega_dot*tmp34
    tmp39 = Omega*(-beta_dot*tmp15 + tmp11*tmp5) + beta_ddot*tmp18 + beta_dot*(-Omega*tmp15 + beta_dot*(r_b*tmp3*tmp4*tmp5 - tmp19)) + q*tmp26 + q*w + q_dot*tmp27 - r*tmp28 - r*tmp32 - r*v - r_dot*tmp23 + tmp36*tmp37 + tmp38*tmp5 + u_dot
    tmp40 = q*tmp27 - r*tmp23
    tmp41 = beta_dot*tmp18 + tmp35*tmp5
    tmp42 = Omega*(tmp1*tmp11 - tmp19*tmp30) + beta_ddot*tmp33 + beta_dot*(-Omega*tmp12*tmp19 + beta_dot*(tmp14 + tmp17*tmp3)) + p*tmp28 + p*tmp32 + p*v + p_dot*tmp23 - q*tmp40 - q*u - q_dot*tmp25 + tmp1*tmp38 - tmp37*tmp41 + w_dot
    tmp43 = tmp3*tmp31
    tmp44 = s_Omega*(Omega*(-Omega*tmp23 - beta_dot*tmp43) + Omega_dot*tmp29 - beta_ddot*tmp12*tmp31 + beta_dot*(-Omega*tmp43 - beta_dot*tmp22) - p*tmp26 - 2.0*p*tmp36 - p*w - p_dot*tmp27 + r*tmp40 + 2.0*r*tmp41 + r*u + r_dot*tmp25 + v_dot)
    tmp45 = tmp12*tmp44
    out[0] = tmp39*(tmp2 - tmp3*tmp6) + tmp4*tmp45 + tmp42*(-tmp13 - tmp16*tmp3)
    out[1] = tmp1*tmp12*tmp42 + tmp12*tmp39*tmp5 + tmp3*tmp44
    out[2] = -tmp0*tmp45 + tmp39*(tmp13*tmp3 + tmp16) + tmp42*(tmp2*tmp3 - tmp6)
