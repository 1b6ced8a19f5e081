# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module blade_element)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.4 (Table 3.1, Level 2): the blade-element main rotor. N_b individual rigid
blades flapping about their own hinges, section loads integrated numerically along the span
(Gauss-Legendre stations) and summed over the blades at their own azimuths: no disc averaging."""

import math  # noqa: F401

from numba import njit

from .aerofoil import packed_drag
from .aerofoil import packed_lift
DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'blade_element_rotor': 12787,
    'blade_element_rotor_linear': 11635,
    'blade_element_rotor_small_angle': 10419,
    'blade_element_start': 13,
    'blade_flap_acceleration': 476,
}

# Row labels of the labelled outputs, by 'function.output': the runtime reads
# positions from here (never retyped).
OUTPUT_LABELS = {
    'blade_element_rotor.out': ('C_T', 'C_H', 'C_Y', 'C_Q', 'C_L_aero', 'C_M_aero', 'L_h', 'M_h', 'M_aero_1', 'M_aero_2', 'M_aero_3', 'M_aero_4'),
    'blade_element_rotor_linear.out': ('C_T', 'C_H', 'C_Y', 'C_Q', 'C_L_aero', 'C_M_aero', 'L_h', 'M_h', 'M_aero_1', 'M_aero_2', 'M_aero_3', 'M_aero_4'),
    'blade_element_rotor_small_angle.out': ('C_T', 'C_H', 'C_Y', 'C_Q', 'C_L_aero', 'C_M_aero', 'L_h', 'M_h', 'M_aero_1', 'M_aero_2', 'M_aero_3', 'M_aero_4'),
    'blade_element_start.out': ('forward_velocity', 'lateral_velocity', 'vertical_velocity', 'roll_rate', 'pitch_rate', 'yaw_rate', 'roll_attitude', 'pitch_attitude', 'heading', 'north_position', 'east_position', 'down_position', 'blade_flap_1', 'blade_flap_rate_1', 'blade_flap_2', 'blade_flap_rate_2', 'blade_flap_3', 'blade_flap_rate_3', 'blade_flap_4', 'blade_flap_rate_4', 'rotor_azimuth', 'uniform_inflow', 'lateral_inflow', 'longitudinal_inflow', 'tail_rotor_inflow', 'rotor_speed', 'engine_torque', 'governor_integral', 'collective_pitch', 'longitudinal_cyclic', 'lateral_cyclic', 'tail_rotor_collective'),
}

# Loop kernels: one pass of each loop (derivation.emit.Loop), called once per pass
# by the functions below.

_BLADE_ELEMENT_ROTOR_DPSI_G = (
    0.0, 1.5707963267948966, 3.141592653589793, 4.71238898038469,
)
_BLADE_ELEMENT_ROTOR_SEL_1 = (
    1.0, 0.0, 0.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_SEL_2 = (
    0.0, 1.0, 0.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_SEL_3 = (
    0.0, 0.0, 1.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_SEL_4 = (
    0.0, 0.0, 0.0, 1.0,
)

@njit(cache=True, fastmath=True, inline="always")
def _loop_blade_element_rotor(
    rotor_in, params, F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3,
    M_aero_4, dpsi_g, sel_1, sel_2, sel_3, sel_4, xi_g, w_g, beta_1, beta_2, beta_3, beta_4,
    beta_dot_1, beta_dot_2, beta_dot_3, beta_dot_4, psi_R, r_cut, s_F,
):
    """One pass of the loop blade_element_rotor (4 x params[188] passes, carrying F_x_h, F_y_h, F_z_h,
    M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3, M_aero_4), used by blade_element_rotor: the
    carried values for the next pass.

    Operations after cse: 199 per pass"""
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    lambda_1c = rotor_in[4]  # longitudinal_inflow [1]
    lambda_1s = rotor_in[5]  # lateral_inflow [1]
    p_bar_h = rotor_in[6]  # roll_rate_ratio [1]
    q_bar_h = rotor_in[7]  # pitch_rate_ratio [1]
    r_bar_h = rotor_in[8]  # yaw_rate_ratio [1]
    theta_0 = rotor_in[11]  # collective_pitch [rad]
    theta_1s = rotor_in[12]  # longitudinal_cyclic [rad]
    theta_1c = rotor_in[13]  # lateral_cyclic [rad]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    theta_tw = params[12]  # blade_twist [rad]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    psi = dpsi_g + psi_R
    beta = beta_1*sel_1 + beta_2*sel_2 + beta_3*sel_3 + beta_4*sel_4
    beta_dot = beta_dot_1*sel_1 + beta_dot_2*sel_2 + beta_dot_3*sel_3 + beta_dot_4*sel_4
    r_b = -e + r_cut + xi_g*(R - r_cut)
    tmp0 = math.sin(psi)
    tmp1 = e*tmp0
    tmp2 = math.cos(beta)
    tmp3 = r_b*tmp2
    tmp4 = tmp0*tmp3
    tmp5 = Omega*R
    tmp6 = s_Omega*tmp1 + s_Omega*tmp4
    tmp7 = Omega*r_bar_h
    tmp8 = math.cos(psi)
    tmp9 = math.sin(beta)
    tmp10 = tmp8*tmp9
    tmp11 = beta_dot*r_b
    tmp12 = Omega*q_bar_h
    tmp13 = r_b*tmp9
    tmp14 = Omega*(tmp1 + tmp4) + mu_x*tmp5 + tmp10*tmp11 - tmp12*tmp13 - tmp6*tmp7
    tmp15 = e*tmp8
    tmp16 = tmp3*tmp8
    tmp17 = -tmp15 - tmp16
    tmp18 = Omega*p_bar_h
    tmp19 = Omega*(s_Omega*tmp15 + s_Omega*tmp16) + mu_y*tmp5 - s_Omega*tmp0*tmp11*tmp9 + tmp13*tmp18 + tmp17*tmp7
    tmp20 = (e + r_b)/R
    U_T = s_Omega*tmp19*tmp8 + tmp0*tmp14
    U_P = s_Omega*tmp0*tmp19*tmp9 - tmp10*tmp14 - tmp2*tmp5*(lambda_0 + tmp20*(lambda_1c*tmp8 + lambda_1s*tmp0)) + tmp2*(-beta_dot*tmp3 + mu_z*tmp5 - tmp12*tmp17 + tmp18*tmp6)
    theta = theta_0 + theta_1c*tmp8 + theta_1s*tmp0 + theta_tw*tmp20
    phi = math.atan2(U_P, U_T)
    tmp21 = math.sqrt((U_P*U_P) + (U_T*U_T))
    tmp22 = e + r_b
    alpha = phi + theta
    U = tmp21
    M_e = 0.00300954159711926*rho**(-0.11748452071085)*tmp21
    F_tip = s_F*(2.0*math.acos(math.exp(-1.0/2.0*N_b*R*(1.0 - tmp22/R)/(tmp22*max(1.0e-9, abs(math.sin(phi))))))/math.pi - 1.0) + 1.0
    c_l = F_tip*packed_lift(alpha, M_e, params, 317)
    c_d = packed_drag(alpha, M_e, params, 317)
    tmp23 = (1.0/2.0)*U*c*rho
    F_y = tmp23*(U_P*c_l - U_T*c_d)
    F_z = tmp23*(U_P*c_d + U_T*c_l)
    tmp24 = math.sin(psi)
    tmp25 = math.cos(psi)
    tmp26 = math.sin(beta)
    tmp27 = F_z*tmp26
    tmp28 = F_y*tmp24 + tmp25*tmp27
    tmp29 = s_Omega*tmp24
    tmp30 = F_y*s_Omega*tmp25 - tmp27*tmp29
    tmp31 = math.cos(beta)
    tmp32 = F_z*tmp31
    tmp33 = r_b*tmp31
    tmp34 = e*tmp29 + tmp29*tmp33
    tmp35 = -e*tmp25 - tmp25*tmp33
    f_x = tmp28
    f_y = tmp30
    f_z = -tmp32
    m_x = r_b*tmp26*tmp30 - tmp32*tmp34
    m_y = -r_b*tmp26*tmp28 + tmp32*tmp35
    m_z = -tmp28*tmp34 + tmp30*tmp35
    tmp36 = w_g*(R - r_cut)
    tmp37 = F_z*r_b*tmp36
    F_x_h_next = F_x_h + f_x*tmp36
    F_y_h_next = F_y_h + f_y*tmp36
    F_z_h_next = F_z_h + f_z*tmp36
    M_x_h_next = M_x_h + m_x*tmp36
    M_y_h_next = M_y_h + m_y*tmp36
    M_z_h_next = M_z_h + m_z*tmp36
    M_aero_1_next = M_aero_1 + sel_1*tmp37
    M_aero_2_next = M_aero_2 + sel_2*tmp37
    M_aero_3_next = M_aero_3 + sel_3*tmp37
    M_aero_4_next = M_aero_4 + sel_4*tmp37
    return (
        F_x_h_next, F_y_h_next, F_z_h_next, M_x_h_next, M_y_h_next, M_z_h_next, M_aero_1_next,
        M_aero_2_next, M_aero_3_next, M_aero_4_next,
    )


_BLADE_ELEMENT_ROTOR_LINEAR_DPSI_G = (
    0.0, 1.5707963267948966, 3.141592653589793, 4.71238898038469,
)
_BLADE_ELEMENT_ROTOR_LINEAR_SEL_1 = (
    1.0, 0.0, 0.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_LINEAR_SEL_2 = (
    0.0, 1.0, 0.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_LINEAR_SEL_3 = (
    0.0, 0.0, 1.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_LINEAR_SEL_4 = (
    0.0, 0.0, 0.0, 1.0,
)

@njit(cache=True, fastmath=True, inline="always")
def _loop_blade_element_rotor_linear(
    rotor_in, params, F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3,
    M_aero_4, dpsi_g, sel_1, sel_2, sel_3, sel_4, xi_g, w_g, beta_1, beta_2, beta_3, beta_4,
    beta_dot_1, beta_dot_2, beta_dot_3, beta_dot_4, psi_R,
):
    """One pass of the loop blade_element_rotor_linear (4 x params[188] passes, carrying F_x_h, F_y_h,
    F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3, M_aero_4), used by
    blade_element_rotor_linear: the carried values for the next pass.

    Operations after cse: 181 per pass"""
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    lambda_1c = rotor_in[4]  # longitudinal_inflow [1]
    lambda_1s = rotor_in[5]  # lateral_inflow [1]
    p_bar_h = rotor_in[6]  # roll_rate_ratio [1]
    q_bar_h = rotor_in[7]  # pitch_rate_ratio [1]
    r_bar_h = rotor_in[8]  # yaw_rate_ratio [1]
    theta_0 = rotor_in[11]  # collective_pitch [rad]
    theta_1s = rotor_in[12]  # longitudinal_cyclic [rad]
    theta_1c = rotor_in[13]  # lateral_cyclic [rad]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    delta_0 = params[13]  # profile_drag [1]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    psi = dpsi_g + psi_R
    beta = beta_1*sel_1 + beta_2*sel_2 + beta_3*sel_3 + beta_4*sel_4
    beta_dot = beta_dot_1*sel_1 + beta_dot_2*sel_2 + beta_dot_3*sel_3 + beta_dot_4*sel_4
    r_b = xi_g*(R - e)
    tmp0 = math.sin(psi)
    tmp1 = e*tmp0
    tmp2 = math.cos(beta)
    tmp3 = r_b*tmp2
    tmp4 = tmp0*tmp3
    tmp5 = Omega*R
    tmp6 = s_Omega*tmp1 + s_Omega*tmp4
    tmp7 = Omega*r_bar_h
    tmp8 = math.cos(psi)
    tmp9 = math.sin(beta)
    tmp10 = tmp8*tmp9
    tmp11 = beta_dot*r_b
    tmp12 = Omega*q_bar_h
    tmp13 = r_b*tmp9
    tmp14 = Omega*(tmp1 + tmp4) + mu_x*tmp5 + tmp10*tmp11 - tmp12*tmp13 - tmp6*tmp7
    tmp15 = e*tmp8
    tmp16 = tmp3*tmp8
    tmp17 = -tmp15 - tmp16
    tmp18 = Omega*p_bar_h
    tmp19 = Omega*(s_Omega*tmp15 + s_Omega*tmp16) + mu_y*tmp5 - s_Omega*tmp0*tmp11*tmp9 + tmp13*tmp18 + tmp17*tmp7
    tmp20 = (e + r_b)/R
    U_T = s_Omega*tmp19*tmp8 + tmp0*tmp14
    U_P = s_Omega*tmp0*tmp19*tmp9 - tmp10*tmp14 - tmp2*tmp5*(lambda_0 + tmp20*(lambda_1c*tmp8 + lambda_1s*tmp0)) + tmp2*(-beta_dot*tmp3 + mu_z*tmp5 - tmp12*tmp17 + tmp18*tmp6)
    theta = theta_0 + theta_1c*tmp8 + theta_1s*tmp0 + theta_tw*tmp20
    phi = math.atan2(U_P, U_T)
    alpha = phi + theta
    U = math.sqrt((U_P*U_P) + (U_T*U_T))
    tmp21 = math.sin(alpha)
    tmp22 = a_0*tmp21*((2.0/3.0)*(tmp21*tmp21) + 1.0)*math.cos(alpha)
    tmp23 = (1.0/2.0)*U*c*rho
    F_y = tmp23*(U_P*tmp22 - U_T*delta_0)
    F_z = tmp23*(U_P*delta_0 + U_T*tmp22)
    tmp24 = math.sin(psi)
    tmp25 = math.cos(psi)
    tmp26 = math.sin(beta)
    tmp27 = F_z*tmp26
    tmp28 = F_y*tmp24 + tmp25*tmp27
    tmp29 = s_Omega*tmp24
    tmp30 = F_y*s_Omega*tmp25 - tmp27*tmp29
    tmp31 = math.cos(beta)
    tmp32 = F_z*tmp31
    tmp33 = r_b*tmp31
    tmp34 = e*tmp29 + tmp29*tmp33
    tmp35 = -e*tmp25 - tmp25*tmp33
    f_x = tmp28
    f_y = tmp30
    f_z = -tmp32
    m_x = r_b*tmp26*tmp30 - tmp32*tmp34
    m_y = -r_b*tmp26*tmp28 + tmp32*tmp35
    m_z = -tmp28*tmp34 + tmp30*tmp35
    tmp36 = w_g*(R - e)
    tmp37 = F_z*r_b*tmp36
    F_x_h_next = F_x_h + f_x*tmp36
    F_y_h_next = F_y_h + f_y*tmp36
    F_z_h_next = F_z_h + f_z*tmp36
    M_x_h_next = M_x_h + m_x*tmp36
    M_y_h_next = M_y_h + m_y*tmp36
    M_z_h_next = M_z_h + m_z*tmp36
    M_aero_1_next = M_aero_1 + sel_1*tmp37
    M_aero_2_next = M_aero_2 + sel_2*tmp37
    M_aero_3_next = M_aero_3 + sel_3*tmp37
    M_aero_4_next = M_aero_4 + sel_4*tmp37
    return (
        F_x_h_next, F_y_h_next, F_z_h_next, M_x_h_next, M_y_h_next, M_z_h_next, M_aero_1_next,
        M_aero_2_next, M_aero_3_next, M_aero_4_next,
    )


_BLADE_ELEMENT_ROTOR_SMALL_ANGLE_DPSI_G = (
    0.0, 1.5707963267948966, 3.141592653589793, 4.71238898038469,
)
_BLADE_ELEMENT_ROTOR_SMALL_ANGLE_SEL_1 = (
    1.0, 0.0, 0.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_SMALL_ANGLE_SEL_2 = (
    0.0, 1.0, 0.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_SMALL_ANGLE_SEL_3 = (
    0.0, 0.0, 1.0, 0.0,
)
_BLADE_ELEMENT_ROTOR_SMALL_ANGLE_SEL_4 = (
    0.0, 0.0, 0.0, 1.0,
)

@njit(cache=True, fastmath=True, inline="always")
def _loop_blade_element_rotor_small_angle(
    rotor_in, params, F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3,
    M_aero_4, dpsi_g, sel_1, sel_2, sel_3, sel_4, xi_g, w_g, beta_1, beta_2, beta_3, beta_4,
    beta_dot_1, beta_dot_2, beta_dot_3, beta_dot_4, psi_R,
):
    """One pass of the loop blade_element_rotor_small_angle (4 x params[188] passes, carrying F_x_h,
    F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3, M_aero_4), used by
    blade_element_rotor_small_angle: the carried values for the next pass.

    Operations after cse: 162 per pass"""
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    lambda_1c = rotor_in[4]  # longitudinal_inflow [1]
    lambda_1s = rotor_in[5]  # lateral_inflow [1]
    p_bar_h = rotor_in[6]  # roll_rate_ratio [1]
    q_bar_h = rotor_in[7]  # pitch_rate_ratio [1]
    r_bar_h = rotor_in[8]  # yaw_rate_ratio [1]
    theta_0 = rotor_in[11]  # collective_pitch [rad]
    theta_1s = rotor_in[12]  # longitudinal_cyclic [rad]
    theta_1c = rotor_in[13]  # lateral_cyclic [rad]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    delta_0 = params[13]  # profile_drag [1]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    psi = dpsi_g + psi_R
    beta = beta_1*sel_1 + beta_2*sel_2 + beta_3*sel_3 + beta_4*sel_4
    beta_dot = beta_dot_1*sel_1 + beta_dot_2*sel_2 + beta_dot_3*sel_3 + beta_dot_4*sel_4
    r_b = xi_g*(R - e)
    tmp0 = math.sin(psi)
    tmp1 = e*tmp0
    tmp2 = r_b*tmp0
    tmp3 = Omega*R
    tmp4 = s_Omega*tmp2
    tmp5 = s_Omega*tmp1 + tmp4
    tmp6 = Omega*r_bar_h
    tmp7 = math.cos(psi)
    tmp8 = r_b*tmp7
    tmp9 = beta*beta_dot
    tmp10 = Omega*q_bar_h
    tmp11 = beta*r_b
    tmp12 = Omega*(tmp1 + tmp2) + mu_x*tmp3 - tmp10*tmp11 - tmp5*tmp6 + tmp8*tmp9
    tmp13 = e*tmp7
    tmp14 = -tmp13 - tmp8
    tmp15 = Omega*p_bar_h*tmp11 + Omega*(s_Omega*tmp13 + s_Omega*tmp8) + mu_y*tmp3 + tmp14*tmp6 - tmp4*tmp9
    tmp16 = (e + r_b)/R
    U_T = s_Omega*tmp15*tmp7 + tmp0*tmp12
    U_P = Omega*R*mu_z + Omega*p_bar_h*tmp5 + beta*s_Omega*tmp0*tmp15 - beta*tmp12*tmp7 - beta_dot*r_b - tmp10*tmp14 - tmp3*(lambda_0 + tmp16*(lambda_1c*tmp7 + lambda_1s*tmp0))
    theta = theta_0 + theta_1c*tmp7 + theta_1s*tmp0 + theta_tw*tmp16
    tmp17 = (U_T*U_T)
    tmp18 = U_P*U_T
    tmp19 = (1.0/2.0)*c*rho
    F_y = tmp19*(a_0*((U_P*U_P) + theta*tmp18) - delta_0*tmp17)
    F_z = tmp19*(a_0*(theta*tmp17 + tmp18) + delta_0*tmp18)
    tmp20 = math.sin(psi)
    tmp21 = math.cos(psi)
    tmp22 = F_z*beta
    tmp23 = F_y*tmp20 + tmp21*tmp22
    tmp24 = s_Omega*tmp20
    tmp25 = F_y*s_Omega*tmp21 - tmp22*tmp24
    tmp26 = e*tmp24 + r_b*tmp24
    tmp27 = -e*tmp21 - r_b*tmp21
    f_x = tmp23
    f_y = tmp25
    f_z = -F_z
    m_x = -F_z*tmp26 + beta*r_b*tmp25
    m_y = F_z*tmp27 - beta*r_b*tmp23
    m_z = -tmp23*tmp26 + tmp25*tmp27
    tmp28 = w_g*(R - e)
    tmp29 = F_z*r_b*tmp28
    F_x_h_next = F_x_h + f_x*tmp28
    F_y_h_next = F_y_h + f_y*tmp28
    F_z_h_next = F_z_h + f_z*tmp28
    M_x_h_next = M_x_h + m_x*tmp28
    M_y_h_next = M_y_h + m_y*tmp28
    M_z_h_next = M_z_h + m_z*tmp28
    M_aero_1_next = M_aero_1 + sel_1*tmp29
    M_aero_2_next = M_aero_2 + sel_2*tmp29
    M_aero_3_next = M_aero_3 + sel_3*tmp29
    M_aero_4_next = M_aero_4 + sel_4*tmp29
    return (
        F_x_h_next, F_y_h_next, F_z_h_next, M_x_h_next, M_y_h_next, M_z_h_next, M_aero_1_next,
        M_aero_2_next, M_aero_3_next, M_aero_4_next,
    )


@njit(cache=True, fastmath=True)
def blade_element_rotor(rotor_in, psi_R, beta_1, beta_dot_1, beta_2, beta_dot_2, beta_3, beta_dot_3, beta_4, beta_dot_4, params, out):
    """Blade-element rotor: coefficients, hub moments, flap moments of each blade (aerofoil table, root cut-out, tip loss).

    Reference: Padfield Sec. 3.4 (Level 2), blade kinematics of Sec. 3A.4

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [0] mu_x [1]: hub velocity along hub x over Omega R
            [1] mu_y [1]: hub velocity along hub y over Omega R
            [2] mu_z [1]: hub velocity down the shaft over Omega R
            [3] lambda_0 [1]: uniform induced inflow down the shaft over Omega R
            [4] lambda_1c [1]: inflow cos(psi) gradient over Omega R
            [5] lambda_1s [1]: inflow sin(psi) gradient over Omega R
            [6] p_bar_h [1]: hub roll rate over Omega
            [7] q_bar_h [1]: hub pitch rate over Omega
            [8] r_bar_h [1]: hub yaw rate about the shaft over Omega
            [11] theta_0 [rad]: collective blade pitch
            [12] theta_1s [rad]: sin(psi) cyclic blade pitch
            [13] theta_1c [rad]: cos(psi) cyclic blade pitch
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        psi_R [rad]: azimuth of blade 1 (zero over the tail), d/dt = Omega
        beta_1 [rad]: flap angle of blade 1 about its hinge, up
        beta_dot_1 [rad/s]: d beta_1 / dt
        beta_2 [rad]: flap angle of blade 2 about its hinge, up
        beta_dot_2 [rad/s]: d beta_2 / dt
        beta_3 [rad]: flap angle of blade 3 about its hinge, up
        beta_dot_3 [rad/s]: d beta_3 / dt
        beta_4 [rad]: flap angle of blade 4 about its hinge, up
        beta_dot_4 [rad/s]: d beta_4 / dt
        params: (188,) float64; parameter vector (layouts.PARAMETER), then layouts.BLADE_ELEMENT_DATA, the span stations and the packed aerofoil table (heliflight.blade_element.model_params). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
            [186] r_cut [m]: start of the blades' aerodynamic span, from the shaft
            [187] s_F [1]: 1: Prandtl's tip loss on the section lift, 0: none
        out: (12,) float64, written: (C_T, C_H, C_Y, C_Q, C_L_aero, C_M_aero, L_h [N m], M_h [N m], M_aero_k [N m])

    Operations after cse: 12787
    """
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    r_cut = params[186]  # root_cutout [m]
    s_F = params[187]  # tip_loss_switch [1]
    # --- loop: blade_element_rotor, 4 x params[188] passes of _loop_blade_element_rotor
    F_x_h = 0.0
    F_y_h = 0.0
    F_z_h = 0.0
    M_x_h = 0.0
    M_y_h = 0.0
    M_z_h = 0.0
    M_aero_1 = 0.0
    M_aero_2 = 0.0
    M_aero_3 = 0.0
    M_aero_4 = 0.0
    _inner_count = min(int(params[188]), 64)
    for _pass in range(4):
        for _inner in range(_inner_count):
            (
                F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3, M_aero_4,
            ) = _loop_blade_element_rotor(
                rotor_in, params, F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2,
                M_aero_3, M_aero_4, _BLADE_ELEMENT_ROTOR_DPSI_G[_pass],
                _BLADE_ELEMENT_ROTOR_SEL_1[_pass], _BLADE_ELEMENT_ROTOR_SEL_2[_pass],
                _BLADE_ELEMENT_ROTOR_SEL_3[_pass], _BLADE_ELEMENT_ROTOR_SEL_4[_pass], params[189 +
                _inner], params[253 + _inner], beta_1, beta_2, beta_3, beta_4, beta_dot_1,
                beta_dot_2, beta_dot_3, beta_dot_4, psi_R, r_cut, s_F,
            )
    # --- outputs
    tmp0 = (Omega*Omega)
    tmp1 = 1.0/(math.pi*rho*tmp0)
    tmp2 = tmp1/(R*R*R*R)
    tmp3 = tmp1/R**5.0
    tmp4 = math.sin(psi_R)
    tmp5 = K_beta + M_beta*e*tmp0
    tmp6 = s_Omega*tmp5
    tmp7 = math.cos(psi_R)
    tmp8 = (s_Omega*s_Omega)
    tmp9 = tmp5*tmp8
    out[0] = -F_z_h*tmp2  # C_T
    out[1] = -F_x_h*tmp2  # C_H
    out[2] = F_y_h*tmp2  # C_Y
    out[3] = M_z_h*s_Omega*tmp3  # C_Q
    out[4] = M_x_h*tmp3  # C_L_aero
    out[5] = M_y_h*tmp3  # C_M_aero
    out[6] = -beta_1*tmp4*tmp6 - beta_2*tmp6*tmp7 + beta_3*s_Omega*tmp4*tmp5 + beta_4*s_Omega*tmp5*tmp7  # L_h
    out[7] = -beta_1*tmp7*tmp9 + beta_2*tmp4*tmp5*tmp8 + beta_3*tmp5*tmp7*tmp8 - beta_4*tmp4*tmp9  # M_h
    out[8] = M_aero_1  # M_aero_1
    out[9] = M_aero_2  # M_aero_2
    out[10] = M_aero_3  # M_aero_3
    out[11] = M_aero_4  # M_aero_4


@njit(cache=True, fastmath=True)
def blade_element_rotor_linear(rotor_in, psi_R, beta_1, beta_dot_1, beta_2, beta_dot_2, beta_3, beta_dot_3, beta_4, beta_dot_4, params, out):
    """Blade-element rotor: coefficients, hub moments, flap moments of each blade (linear lift over 360 deg, full span).

    Reference: Padfield Sec. 3.4 (Level 2), blade kinematics of Sec. 3A.4

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [0] mu_x [1]: hub velocity along hub x over Omega R
            [1] mu_y [1]: hub velocity along hub y over Omega R
            [2] mu_z [1]: hub velocity down the shaft over Omega R
            [3] lambda_0 [1]: uniform induced inflow down the shaft over Omega R
            [4] lambda_1c [1]: inflow cos(psi) gradient over Omega R
            [5] lambda_1s [1]: inflow sin(psi) gradient over Omega R
            [6] p_bar_h [1]: hub roll rate over Omega
            [7] q_bar_h [1]: hub pitch rate over Omega
            [8] r_bar_h [1]: hub yaw rate about the shaft over Omega
            [11] theta_0 [rad]: collective blade pitch
            [12] theta_1s [rad]: sin(psi) cyclic blade pitch
            [13] theta_1c [rad]: cos(psi) cyclic blade pitch
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        psi_R [rad]: azimuth of blade 1 (zero over the tail), d/dt = Omega
        beta_1 [rad]: flap angle of blade 1 about its hinge, up
        beta_dot_1 [rad/s]: d beta_1 / dt
        beta_2 [rad]: flap angle of blade 2 about its hinge, up
        beta_dot_2 [rad/s]: d beta_2 / dt
        beta_3 [rad]: flap angle of blade 3 about its hinge, up
        beta_dot_3 [rad/s]: d beta_3 / dt
        beta_4 [rad]: flap angle of blade 4 about its hinge, up
        beta_dot_4 [rad/s]: d beta_4 / dt
        params: (188,) float64; parameter vector (layouts.PARAMETER), then layouts.BLADE_ELEMENT_DATA, the span stations and the packed aerofoil table (heliflight.blade_element.model_params). Elements read:
            [7] R [m]: main-rotor radius
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (12,) float64, written: (C_T, C_H, C_Y, C_Q, C_L_aero, C_M_aero, L_h [N m], M_h [N m], M_aero_k [N m])

    Operations after cse: 11635
    """
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    # --- loop: blade_element_rotor_linear, 4 x params[188] passes of _loop_blade_element_rotor_linear
    F_x_h = 0.0
    F_y_h = 0.0
    F_z_h = 0.0
    M_x_h = 0.0
    M_y_h = 0.0
    M_z_h = 0.0
    M_aero_1 = 0.0
    M_aero_2 = 0.0
    M_aero_3 = 0.0
    M_aero_4 = 0.0
    _inner_count = min(int(params[188]), 64)
    for _pass in range(4):
        for _inner in range(_inner_count):
            (
                F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3, M_aero_4,
            ) = _loop_blade_element_rotor_linear(
                rotor_in, params, F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2,
                M_aero_3, M_aero_4, _BLADE_ELEMENT_ROTOR_LINEAR_DPSI_G[_pass],
                _BLADE_ELEMENT_ROTOR_LINEAR_SEL_1[_pass], _BLADE_ELEMENT_ROTOR_LINEAR_SEL_2[_pass],
                _BLADE_ELEMENT_ROTOR_LINEAR_SEL_3[_pass], _BLADE_ELEMENT_ROTOR_LINEAR_SEL_4[_pass],
                params[189 + _inner], params[253 + _inner], beta_1, beta_2, beta_3, beta_4,
                beta_dot_1, beta_dot_2, beta_dot_3, beta_dot_4, psi_R,
            )
    # --- outputs
    tmp0 = (Omega*Omega)
    tmp1 = 1.0/(math.pi*rho*tmp0)
    tmp2 = tmp1/(R*R*R*R)
    tmp3 = tmp1/R**5.0
    tmp4 = math.sin(psi_R)
    tmp5 = K_beta + M_beta*e*tmp0
    tmp6 = s_Omega*tmp5
    tmp7 = math.cos(psi_R)
    tmp8 = (s_Omega*s_Omega)
    tmp9 = tmp5*tmp8
    out[0] = -F_z_h*tmp2  # C_T
    out[1] = -F_x_h*tmp2  # C_H
    out[2] = F_y_h*tmp2  # C_Y
    out[3] = M_z_h*s_Omega*tmp3  # C_Q
    out[4] = M_x_h*tmp3  # C_L_aero
    out[5] = M_y_h*tmp3  # C_M_aero
    out[6] = -beta_1*tmp4*tmp6 - beta_2*tmp6*tmp7 + beta_3*s_Omega*tmp4*tmp5 + beta_4*s_Omega*tmp5*tmp7  # L_h
    out[7] = -beta_1*tmp7*tmp9 + beta_2*tmp4*tmp5*tmp8 + beta_3*tmp5*tmp7*tmp8 - beta_4*tmp4*tmp9  # M_h
    out[8] = M_aero_1  # M_aero_1
    out[9] = M_aero_2  # M_aero_2
    out[10] = M_aero_3  # M_aero_3
    out[11] = M_aero_4  # M_aero_4


@njit(cache=True, fastmath=True)
def blade_element_rotor_small_angle(rotor_in, psi_R, beta_1, beta_dot_1, beta_2, beta_dot_2, beta_3, beta_dot_3, beta_4, beta_dot_4, params, out):
    """Blade-element rotor: coefficients, hub moments, flap moments of each blade (Level 1 small-angle sections).

    Reference: Padfield Sec. 3.4 (Level 2), blade kinematics of Sec. 3A.4

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [0] mu_x [1]: hub velocity along hub x over Omega R
            [1] mu_y [1]: hub velocity along hub y over Omega R
            [2] mu_z [1]: hub velocity down the shaft over Omega R
            [3] lambda_0 [1]: uniform induced inflow down the shaft over Omega R
            [4] lambda_1c [1]: inflow cos(psi) gradient over Omega R
            [5] lambda_1s [1]: inflow sin(psi) gradient over Omega R
            [6] p_bar_h [1]: hub roll rate over Omega
            [7] q_bar_h [1]: hub pitch rate over Omega
            [8] r_bar_h [1]: hub yaw rate about the shaft over Omega
            [11] theta_0 [rad]: collective blade pitch
            [12] theta_1s [rad]: sin(psi) cyclic blade pitch
            [13] theta_1c [rad]: cos(psi) cyclic blade pitch
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        psi_R [rad]: azimuth of blade 1 (zero over the tail), d/dt = Omega
        beta_1 [rad]: flap angle of blade 1 about its hinge, up
        beta_dot_1 [rad/s]: d beta_1 / dt
        beta_2 [rad]: flap angle of blade 2 about its hinge, up
        beta_dot_2 [rad/s]: d beta_2 / dt
        beta_3 [rad]: flap angle of blade 3 about its hinge, up
        beta_dot_3 [rad/s]: d beta_3 / dt
        beta_4 [rad]: flap angle of blade 4 about its hinge, up
        beta_dot_4 [rad/s]: d beta_4 / dt
        params: (188,) float64; parameter vector (layouts.PARAMETER), then layouts.BLADE_ELEMENT_DATA, the span stations and the packed aerofoil table (heliflight.blade_element.model_params). Elements read:
            [7] R [m]: main-rotor radius
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (12,) float64, written: (C_T, C_H, C_Y, C_Q, C_L_aero, C_M_aero, L_h [N m], M_h [N m], M_aero_k [N m])

    Operations after cse: 10419
    """
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    # --- loop: blade_element_rotor_small_angle, 4 x params[188] passes of _loop_blade_element_rotor_small_angle
    F_x_h = 0.0
    F_y_h = 0.0
    F_z_h = 0.0
    M_x_h = 0.0
    M_y_h = 0.0
    M_z_h = 0.0
    M_aero_1 = 0.0
    M_aero_2 = 0.0
    M_aero_3 = 0.0
    M_aero_4 = 0.0
    _inner_count = min(int(params[188]), 64)
    for _pass in range(4):
        for _inner in range(_inner_count):
            (
                F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2, M_aero_3, M_aero_4,
            ) = _loop_blade_element_rotor_small_angle(
                rotor_in, params, F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h, M_aero_1, M_aero_2,
                M_aero_3, M_aero_4, _BLADE_ELEMENT_ROTOR_SMALL_ANGLE_DPSI_G[_pass],
                _BLADE_ELEMENT_ROTOR_SMALL_ANGLE_SEL_1[_pass],
                _BLADE_ELEMENT_ROTOR_SMALL_ANGLE_SEL_2[_pass],
                _BLADE_ELEMENT_ROTOR_SMALL_ANGLE_SEL_3[_pass],
                _BLADE_ELEMENT_ROTOR_SMALL_ANGLE_SEL_4[_pass], params[189 + _inner], params[253 +
                _inner], beta_1, beta_2, beta_3, beta_4, beta_dot_1, beta_dot_2, beta_dot_3,
                beta_dot_4, psi_R,
            )
    # --- outputs
    tmp0 = (Omega*Omega)
    tmp1 = 1.0/(math.pi*rho*tmp0)
    tmp2 = tmp1/(R*R*R*R)
    tmp3 = tmp1/R**5.0
    tmp4 = math.sin(psi_R)
    tmp5 = K_beta + M_beta*e*tmp0
    tmp6 = s_Omega*tmp5
    tmp7 = math.cos(psi_R)
    tmp8 = (s_Omega*s_Omega)
    tmp9 = tmp5*tmp8
    out[0] = -F_z_h*tmp2  # C_T
    out[1] = -F_x_h*tmp2  # C_H
    out[2] = F_y_h*tmp2  # C_Y
    out[3] = M_z_h*s_Omega*tmp3  # C_Q
    out[4] = M_x_h*tmp3  # C_L_aero
    out[5] = M_y_h*tmp3  # C_M_aero
    out[6] = -beta_1*tmp4*tmp6 - beta_2*tmp6*tmp7 + beta_3*s_Omega*tmp4*tmp5 + beta_4*s_Omega*tmp5*tmp7  # L_h
    out[7] = -beta_1*tmp7*tmp9 + beta_2*tmp4*tmp5*tmp8 + beta_3*tmp5*tmp7*tmp8 - beta_4*tmp4*tmp9  # M_h
    out[8] = M_aero_1  # M_aero_1
    out[9] = M_aero_2  # M_aero_2
    out[10] = M_aero_3  # M_aero_3
    out[11] = M_aero_4  # M_aero_4


@njit(cache=True, fastmath=True)
def blade_element_start(state, params, out):
    """Level 2 state from a Level 1 state: blades on its multiblade flapping, psi_R = 0.

    Reference: Padfield Sec. 3.2.1 (multiblade coordinates)

    Args:
        state: (29,) float64; Level 1 aircraft state. Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
            [9] x_E [m]: cg position along Earth x (north)
            [10] y_E [m]: cg position along Earth y (east)
            [11] z_E [m]: cg position along Earth z (down)
            [12] beta_0 [rad]: main-rotor multiblade coning
            [13] beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
            [14] beta_1s [rad]: sin(psi) flap, hub axes
            [15] beta_0_dot [rad/s]: d beta_0 / dt
            [16] beta_1c_dot [rad/s]: d beta_1c / dt
            [17] beta_1s_dot [rad/s]: d beta_1s / dt
            [18] lambda_0 [1]: main-rotor uniform induced inflow over Omega R
            [19] lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
            [20] lambda_1c [1]: main-rotor cos(psi) inflow gradient
            [21] lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
            [22] Omega [rad/s]: main-rotor angular speed
            [23] Q_e [N*m]: engine torque referred to the main-rotor shaft
            [24] x_gov [rad]: time integral of the rotor-speed error
            [25] theta_0 [rad]: main-rotor collective blade pitch
            [26] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [27] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [28] theta_0T [rad]: tail-rotor collective blade pitch
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
        out: (32,) float64, written: layouts.AIRCRAFT_STATE_BLADE_ELEMENT

    Operations after cse: 13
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
    x_E = state[9]  # north_position [m]
    y_E = state[10]  # east_position [m]
    z_E = state[11]  # down_position [m]
    beta_0 = state[12]  # coning [rad]
    beta_1c = state[13]  # longitudinal_flapping [rad]
    beta_1s = state[14]  # lateral_flapping [rad]
    beta_0_dot = state[15]  # coning_rate [rad/s]
    beta_1c_dot = state[16]  # longitudinal_flapping_rate [rad/s]
    beta_1s_dot = state[17]  # lateral_flapping_rate [rad/s]
    lambda_0 = state[18]  # uniform_inflow [1]
    lambda_1s = state[19]  # lateral_inflow [1]
    lambda_1c = state[20]  # longitudinal_inflow [1]
    lambda_0T = state[21]  # tail_rotor_inflow [1]
    Omega = state[22]  # rotor_speed [rad/s]
    Q_e = state[23]  # engine_torque [N*m]
    x_gov = state[24]  # governor_integral [rad]
    theta_0 = state[25]  # collective_pitch [rad]
    theta_1s = state[26]  # longitudinal_cyclic [rad]
    theta_1c = state[27]  # lateral_cyclic [rad]
    theta_0T = state[28]  # tail_rotor_collective [rad]
    tmp0 = Omega*beta_1s + beta_1c_dot
    tmp1 = Omega*beta_1c
    out[0] = u  # forward_velocity
    out[1] = v  # lateral_velocity
    out[2] = w  # vertical_velocity
    out[3] = p  # roll_rate
    out[4] = q  # pitch_rate
    out[5] = r  # yaw_rate
    out[6] = Phi  # roll_attitude
    out[7] = Theta  # pitch_attitude
    out[8] = Psi  # heading
    out[9] = x_E  # north_position
    out[10] = y_E  # east_position
    out[11] = z_E  # down_position
    out[12] = beta_0 + beta_1c  # blade_flap_1
    out[13] = beta_0_dot + tmp0  # blade_flap_rate_1
    out[14] = beta_0 + beta_1s  # blade_flap_2
    out[15] = beta_0_dot + beta_1s_dot - tmp1  # blade_flap_rate_2
    out[16] = beta_0 - beta_1c  # blade_flap_3
    out[17] = beta_0_dot - tmp0  # blade_flap_rate_3
    out[18] = beta_0 - beta_1s  # blade_flap_4
    out[19] = beta_0_dot - beta_1s_dot + tmp1  # blade_flap_rate_4
    out[20] = 0.0  # rotor_azimuth
    out[21] = lambda_0  # uniform_inflow
    out[22] = lambda_1s  # lateral_inflow
    out[23] = lambda_1c  # longitudinal_inflow
    out[24] = lambda_0T  # tail_rotor_inflow
    out[25] = Omega  # rotor_speed
    out[26] = Q_e  # engine_torque
    out[27] = x_gov  # governor_integral
    out[28] = theta_0  # collective_pitch
    out[29] = theta_1s  # longitudinal_cyclic
    out[30] = theta_1c  # lateral_cyclic
    out[31] = theta_0T  # tail_rotor_collective


@njit(cache=True, fastmath=True)
def blade_flap_acceleration(state, state_dot, psi, Omega, Omega_dot, beta, beta_dot, M_aero, params, out):
    """Flap acceleration of one blade about its hinge (inertia exact in M_beta, I_beta).

    Reference: Padfield Sec. 3.4 (Level 2), blade kinematics of Sec. 3A.4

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
        Omega [rad/s]: rotor angular speed
        Omega_dot [rad/s^2]: rate of change of rotor speed
        beta [rad]: blade flap angle about the hinge, positive up
        beta_dot [rad/s]: blade flap rate
        M_aero [N*m]: aerodynamic flap moment about the hinge
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (1,) float64, written: (beta_ddot,) [rad/s^2]

    Operations after cse: 476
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
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = math.cos(psi)
    tmp1 = q_dot*tmp0
    tmp2 = math.cos(beta)
    tmp3 = (tmp2*tmp2)
    tmp4 = math.cos(gamma_s)
    tmp5 = (tmp4*tmp4)
    tmp6 = math.sin(gamma_s)
    tmp7 = (tmp6*tmp6)
    tmp8 = tmp1*tmp7
    tmp9 = math.sin(beta)
    tmp10 = (tmp9*tmp9)
    tmp11 = tmp10*tmp5
    tmp12 = (beta_dot*beta_dot)
    tmp13 = tmp2*tmp9
    tmp14 = tmp12*tmp13
    tmp15 = (p*p)
    tmp16 = tmp13*tmp5
    tmp17 = (q*q)
    tmp18 = tmp13*tmp7
    tmp19 = (r*r)
    tmp20 = p*r
    tmp21 = tmp0*tmp20
    tmp22 = tmp21*tmp7
    tmp23 = tmp3*tmp4
    tmp24 = math.sin(psi)
    tmp25 = s_Omega*tmp24
    tmp26 = p_dot*tmp25
    tmp27 = tmp10*tmp4
    tmp28 = tmp25*tmp6
    tmp29 = r_dot*tmp28
    tmp30 = tmp0*tmp6
    tmp31 = (Omega*Omega)
    tmp32 = (s_Omega*s_Omega)
    tmp33 = (tmp24*tmp24)
    tmp34 = (tmp0*tmp0)
    tmp35 = Omega_dot*tmp24
    tmp36 = p*q
    tmp37 = q*r
    tmp38 = tmp25*tmp37
    tmp39 = 2.0*Omega
    tmp40 = tmp24*tmp39
    tmp41 = beta_dot*tmp0*tmp40
    tmp42 = s_Omega*tmp39
    tmp43 = p*tmp42
    tmp44 = r*tmp42
    tmp45 = tmp2*tmp6
    tmp46 = 2.0*tmp20*tmp4
    tmp47 = tmp45*tmp46*tmp9
    tmp48 = tmp34*tmp44
    tmp49 = tmp2*tmp4
    tmp50 = tmp49*tmp9
    tmp51 = tmp33*tmp44
    tmp52 = q*u
    tmp53 = q*w
    tmp54 = tmp0*tmp9
    tmp55 = tmp4*tmp54
    tmp56 = tmp54*tmp6
    tmp57 = tmp45*x_cg
    tmp58 = h_R*tmp45
    tmp59 = h_R*tmp49
    tmp60 = p*tmp49
    tmp61 = r*v
    tmp62 = tmp25*tmp9
    tmp63 = e*tmp9
    tmp64 = tmp32*tmp33*tmp63
    tmp65 = tmp31*tmp34*tmp63
    tmp66 = tmp63*tmp7
    tmp67 = tmp17*tmp34
    tmp68 = tmp5*tmp63
    tmp69 = h_R*tmp56
    tmp70 = p*tmp62
    tmp71 = tmp1*tmp9
    tmp72 = tmp55*x_cg
    tmp73 = e*tmp2
    tmp74 = tmp5*tmp73
    tmp75 = h_R*tmp62
    tmp76 = e*tmp35*tmp54
    tmp77 = e*tmp45
    tmp78 = tmp0*tmp77
    tmp79 = tmp4*tmp78
    tmp80 = e*tmp49
    tmp81 = tmp25*tmp77
    tmp82 = q*tmp40
    tmp83 = tmp4*tmp63
    tmp84 = tmp6*tmp63
    tmp85 = tmp34*tmp84
    tmp86 = 2.0*e
    out[0] = (-I_beta*(2.0*Omega*beta_dot*tmp0*tmp10*tmp24*tmp32 + 2.0*Omega*p*s_Omega*tmp2*tmp33*tmp6*tmp9 + 2.0*Omega*p*s_Omega*tmp2*tmp34*tmp6*tmp9 + 2.0*Omega*q*tmp24*tmp3*tmp5 + 2.0*Omega*q*tmp24*tmp3*tmp7 + Omega_dot*tmp0*tmp2*tmp24*tmp5*tmp9 + Omega_dot*tmp0*tmp2*tmp24*tmp7*tmp9 + 2.0*p*q*s_Omega*tmp0*tmp2*tmp24*tmp4*tmp9 + p*q*s_Omega*tmp24*tmp3*tmp6 + p*r*tmp0*tmp10*tmp7 + p*r*tmp0*tmp3*tmp5 + 2.0*q*r*s_Omega*tmp0*tmp2*tmp24*tmp6*tmp9 + q*r*s_Omega*tmp10*tmp24*tmp4 + tmp0*tmp10*tmp15*tmp4*tmp6 - tmp0*tmp13*tmp32*tmp35 + tmp0*tmp19*tmp3*tmp4*tmp6 - tmp0*tmp23*tmp43 - tmp1*tmp11 - tmp1*tmp3*tmp5 - tmp10*tmp28*tmp36 - tmp10*tmp29 - tmp10*tmp41*tmp7 - tmp10*tmp8 - tmp11*tmp21 - tmp11*tmp41 + tmp12*tmp2*tmp32*tmp33*tmp9 + tmp12*tmp2*tmp34*tmp5*tmp9 + tmp12*tmp2*tmp34*tmp7*tmp9 - tmp14*tmp5 - tmp14*tmp7 - tmp15*tmp16 + tmp15*tmp2*tmp32*tmp33*tmp9 + tmp15*tmp2*tmp34*tmp7*tmp9 - tmp15*tmp23*tmp30 - tmp16*tmp17 - tmp17*tmp18 + tmp17*tmp2*tmp34*tmp5*tmp9 + tmp17*tmp2*tmp34*tmp7*tmp9 - tmp18*tmp19 + tmp19*tmp2*tmp32*tmp33*tmp9 + tmp19*tmp2*tmp34*tmp5*tmp9 - tmp19*tmp27*tmp30 + tmp2*tmp31*tmp32*tmp33*tmp9 + tmp2*tmp31*tmp34*tmp5*tmp9 + tmp2*tmp31*tmp34*tmp7*tmp9 - tmp22*tmp3 - tmp23*tmp26 - tmp23*tmp38 - tmp26*tmp27 - tmp29*tmp3 - tmp3*tmp30*tmp44 - tmp3*tmp8 - tmp34*tmp47 - tmp47 - tmp48*tmp50 - tmp50*tmp51) - K_beta*beta + M_aero - M_beta*(-e*tmp0*tmp42*tmp60 - h_R*tmp20*tmp55 - h_R*tmp4*tmp71 + p*tmp56*v - p_dot*tmp75 + q*tmp70*x_cg - q_dot*tmp49*x_cg - q_dot*tmp58 + r*tmp60*x_cg - r*tmp62*u + r_dot*tmp62*x_cg - r_dot*tmp81 - tmp1*tmp74 + tmp15*tmp34*tmp66 - tmp15*tmp59 + tmp15*tmp64 + tmp15*tmp69 - tmp15*tmp79 + tmp17*tmp57 - tmp17*tmp59 + tmp17*tmp69 + tmp17*tmp72 + tmp19*tmp34*tmp68 + tmp19*tmp57 + tmp19*tmp64 + tmp19*tmp72 + tmp19*tmp79 - tmp20*tmp56*x_cg - tmp20*tmp58 + tmp21*tmp74 - tmp22*tmp73 + tmp25*tmp36*tmp55*tmp86 - tmp26*tmp80 + tmp31*tmp64 - tmp32*tmp76 + tmp33*tmp43*tmp84 + tmp36*tmp81 + tmp37*tmp75 + tmp38*tmp56*tmp86 - tmp38*tmp80 + tmp43*tmp85 - tmp44*tmp78 + tmp45*tmp53 - tmp45*tmp61 + tmp45*u_dot - tmp46*tmp85 - tmp48*tmp83 + tmp49*tmp52 - tmp49*w_dot + tmp5*tmp65 + tmp5*tmp76 - tmp51*tmp83 - tmp52*tmp56 + tmp53*tmp55 - tmp55*tmp61 + tmp55*u_dot + tmp56*w_dot + tmp6*tmp71*x_cg - tmp60*v - tmp62*v_dot + tmp65*tmp7 + tmp66*tmp67 + tmp67*tmp68 + tmp7*tmp73*tmp82 + tmp7*tmp76 + tmp70*w - tmp73*tmp8 + tmp74*tmp82))/I_beta
