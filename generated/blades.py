# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module blades)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.1: the flap equation of one blade in the rotating frame, and the differential
coning mode of a four-bladed rotor."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'blade_flap_acceleration': 209,
    'differential_coning_equation': 14,
}


@njit(cache=True, fastmath=True)
def blade_flap_acceleration(psi, beta, beta_p, rotor_in, params, out):
    """Flap acceleration beta'' = d^2 beta / d psi^2 of one blade at azimuth psi.

    Reference: Padfield Sec. 3.2.1 (centre-spring flap equation, derived from the Sec. 3A.4 kinematics); rotating frame, ' = d/dpsi

    Args:
        psi [rad]: blade azimuth, zero over the tail, increasing with rotation
        beta [rad]: blade flap angle about the hinge, positive up
        beta_p [1]: d beta / d psi of the blade
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [0] mu_x [1]: hub velocity along hub x over Omega R
            [1] mu_y [1]: hub velocity along hub y over Omega R
            [2] mu_z [1]: hub velocity down the shaft over Omega R
            [3] lambda_0 [1]: uniform induced inflow down the shaft over Omega R
            [4] lambda_1c [1]: inflow cos(psi) gradient over Omega R
            [5] lambda_1s [1]: inflow sin(psi) gradient over Omega R
            [6] p_bar_h [1]: hub roll rate over Omega
            [7] q_bar_h [1]: hub pitch rate over Omega
            [9] p_bar_h_p [1]: roll acceleration over Omega^2
            [10] q_bar_h_p [1]: pitch acceleration over Omega^2
            [11] theta_0 [rad]: collective blade pitch
            [12] theta_1s [rad]: sin(psi) cyclic blade pitch
            [13] theta_1c [rad]: cos(psi) cyclic blade pitch
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (1,) float64, written: (beta'',)

    Operations after cse: 209
    """
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    lambda_1c = rotor_in[4]  # longitudinal_inflow [1]
    lambda_1s = rotor_in[5]  # lateral_inflow [1]
    p_bar_h = rotor_in[6]  # roll_rate_ratio [1]
    q_bar_h = rotor_in[7]  # pitch_rate_ratio [1]
    p_bar_h_p = rotor_in[9]  # roll_acceleration_ratio [1]
    q_bar_h_p = rotor_in[10]  # pitch_acceleration_ratio [1]
    theta_0 = rotor_in[11]  # collective_pitch [rad]
    theta_1s = rotor_in[12]  # longitudinal_cyclic [rad]
    theta_1c = rotor_in[13]  # lateral_cyclic [rad]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = math.cos(psi)
    tmp1 = math.sin(psi)
    tmp2 = q_bar_h*tmp1
    tmp3 = s_Omega*tmp1
    tmp4 = p_bar_h*s_Omega
    tmp5 = 1.0/(I_beta)
    tmp6 = beta*tmp5
    tmp7 = (R*R*R*R)*a_0*c*rho
    tmp8 = tmp5*tmp7
    tmp9 = (1.0/6.0)*tmp8
    tmp10 = (1.0/8.0)*tmp8
    tmp11 = theta_tw*tmp8
    tmp12 = mu_x*tmp9
    tmp13 = lambda_1s*tmp12
    tmp14 = tmp0*tmp10
    tmp15 = tmp1*tmp10
    tmp16 = mu_x*tmp8
    tmp17 = (1.0/3.0)*tmp16
    tmp18 = theta_1s*tmp17
    tmp19 = (mu_x*mu_x)
    tmp20 = (1.0/4.0)*tmp8
    tmp21 = tmp19*tmp20
    tmp22 = theta_0*tmp21
    tmp23 = theta_tw*tmp9
    tmp24 = tmp19*tmp23
    tmp25 = (tmp0*tmp0)
    tmp26 = (1.0/4.0)*tmp1
    tmp27 = tmp16*tmp26
    tmp28 = (tmp0*tmp0*tmp0)
    tmp29 = theta_1c*tmp21
    tmp30 = mu_x*tmp0
    tmp31 = tmp6*tmp7
    tmp32 = (1.0/6.0)*tmp31
    tmp33 = tmp1*tmp12
    tmp34 = tmp1*tmp17
    tmp35 = (mu_y*mu_y)
    tmp36 = tmp20*tmp35
    tmp37 = tmp25*tmp36
    tmp38 = theta_1s*tmp1
    tmp39 = tmp21*tmp38
    tmp40 = tmp12*tmp4
    tmp41 = tmp0*tmp26*tmp31
    tmp42 = mu_y*s_Omega
    tmp43 = tmp0*tmp42
    tmp44 = tmp20*tmp43
    tmp45 = tmp25*tmp42
    tmp46 = tmp45*tmp9
    tmp47 = (1.0/3.0)*tmp8
    tmp48 = mu_x*tmp31
    tmp49 = mu_y*tmp3
    tmp50 = tmp0*tmp9
    tmp51 = (1.0/2.0)*tmp16
    tmp52 = theta_1s*tmp51
    tmp53 = tmp0*tmp49
    out[0] = -K_beta*tmp6/(Omega*Omega) - M_beta*e*tmp6 - beta - beta_p*tmp10 - beta_p*tmp33 - beta_p*tmp43*tmp9 - lambda_0*tmp27 - lambda_0*tmp44 - lambda_0*tmp9 - lambda_1c*tmp0*tmp33 - lambda_1c*tmp14 - lambda_1c*tmp46 - lambda_1s*tmp15 - lambda_1s*tmp49*tmp50 + mu_x*tmp11*tmp26 + mu_y*p_bar_h*tmp1*tmp50 + mu_z*tmp27 + mu_z*tmp44 + mu_z*tmp9 + p_bar_h*tmp10*tmp3 + p_bar_h_p*tmp3 + q_bar_h*tmp14 + q_bar_h*tmp46 + q_bar_h_p*tmp0 + theta_0*tmp10 + theta_0*tmp34 + theta_0*tmp37 + theta_0*tmp43*tmp47 + theta_0*tmp51*tmp53 + theta_1c*tmp0*tmp34 + theta_1c*tmp14 + theta_1c*tmp25*tmp49*tmp51 + theta_1c*tmp28*tmp36 + theta_1c*tmp45*tmp47 + theta_1s*tmp15 + theta_1s*tmp47*tmp53 + tmp0*tmp12*tmp2 + tmp0*tmp29 + 2.0*tmp0*tmp4 + (1.0/3.0)*tmp11*tmp30*tmp49 + (1.0/4.0)*tmp11*tmp43 + (1.0/10.0)*tmp11 + tmp13*tmp25 - tmp13 - tmp18*tmp25 + tmp18 - tmp19*tmp41 - 2.0*tmp2 - tmp22*tmp25 + tmp22 + tmp23*tmp25*tmp35 - tmp24*tmp25 + tmp24 - tmp25*tmp39 - tmp25*tmp40 - tmp28*tmp29 - tmp28*tmp42*tmp52 - tmp30*tmp32 + tmp32*tmp49 + tmp35*tmp41 + tmp37*tmp38 + tmp39 + tmp40 + (1.0/4.0)*tmp42*tmp48 + tmp43*tmp52 - 1.0/2.0*tmp45*tmp48


@njit(cache=True, fastmath=True)
def differential_coning_equation(rotor_in, params, out):
    """Differential coning of four blades: beta_d'' + C_d beta_d' + K_d beta_d = f_d.

    Reference: Padfield Sec. 3.2.1 (centre-spring flap equation, derived from the Sec. 3A.4 kinematics); beta_d = mean((-1)^k beta_k), azimuth-averaged

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
        out: (3,) float64, written: (C_d, K_d, f_d)

    Operations after cse: 14
    """
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    tmp0 = 1.0/(I_beta)
    out[0] = (1.0/8.0)*(R*R*R*R)*a_0*c*rho*tmp0
    out[1] = K_beta*tmp0/(Omega*Omega) + M_beta*e*tmp0 + 1.0
    out[2] = 0.0
