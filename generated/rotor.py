# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module rotor)
# Derivation sources sha256: b4d341583cefc732657ffa72db8a91dc2d3165f1e7152c2cfc373b4ac31e9d32
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.1: the Level 1 main rotor. Centre-spring flapping in multiblade coordinates
and hub loads integrated analytically over span and azimuth, in hub axes."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "b4d341583cefc732657ffa72db8a91dc2d3165f1e7152c2cfc373b4ac31e9d32"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'rotor_groups': 18,
    'flap_equations': 123,
    'rotor_loads': 1217,
    'quasi_steady_residual': 407,
}

# Row labels of the labelled outputs, by 'function.output': the runtime reads
# positions from here (never retyped).
OUTPUT_LABELS = {
    'rotor_groups.out': ('gamma', 's', 'lambda_beta_sq', 'S_beta'),
    'rotor_loads.out': ('C_T', 'C_H', 'C_Y', 'C_Q', 'L_h', 'M_h'),
}


@njit(cache=True, fastmath=True)
def rotor_groups(rotor_in, params, out):
    """Lock number, solidity, flap frequency ratio squared, S_beta.

    Reference: Padfield Sec. 3.2.1 (Level 1 rotor, derived from the Sec. 3A.4 kinematics)

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
        out: (4,) float64, written: (gamma, s, lambda_beta^2, S_beta)

    Operations after cse: 18
    """
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    tmp0 = 1.0/(I_beta)
    tmp1 = (R*R*R*R)
    tmp2 = K_beta/(Omega*Omega)
    out[0] = a_0*c*rho*tmp0*tmp1  # gamma
    out[1] = N_b*c/(math.pi*R)  # s
    out[2] = tmp0*tmp2 + 1.0  # lambda_beta_sq
    out[3] = 8.0*tmp2/(a_0*c*rho*tmp1)  # S_beta


@njit(cache=True, fastmath=True)
def flap_equations(rotor_in, params, damping, stiffness, forcing):
    """Multiblade flap equations x'' + C x' + K x = f, ' = d/dpsi.

    Reference: Padfield Sec. 3.2.1 (Level 1 rotor, derived from the Sec. 3A.4 kinematics)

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
            [9] p_bar_h_p [1]: roll acceleration over Omega^2
            [10] q_bar_h_p [1]: pitch acceleration over Omega^2
            [11] theta_0 [rad]: collective blade pitch
            [12] theta_1s [rad]: sin(psi) cyclic blade pitch
            [13] theta_1c [rad]: cos(psi) cyclic blade pitch
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        damping: (3, 3) float64, written: C
        stiffness: (3, 3) float64, written: K
        forcing: (3,) float64, written: f

    Operations after cse: 123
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
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = 1.0/(I_beta)
    tmp1 = (R*R*R*R)
    tmp2 = a_0*c*rho*tmp0*tmp1
    tmp3 = (1.0/8.0)*tmp2
    tmp4 = mu_y*s_Omega
    tmp5 = tmp2*tmp4
    tmp6 = (1.0/12.0)*tmp5
    tmp7 = mu_x*tmp2
    tmp8 = (1.0/12.0)*tmp7
    tmp9 = (1.0/6.0)*tmp2
    tmp10 = tmp4*tmp9
    tmp11 = (1.0/6.0)*tmp7
    tmp12 = K_beta*tmp0/(Omega*Omega)
    tmp13 = mu_x*tmp4
    tmp14 = tmp13*tmp3
    tmp15 = (mu_y*mu_y)
    tmp16 = (1.0/16.0)*tmp2
    tmp17 = tmp15*tmp16
    tmp18 = (mu_x*mu_x)
    tmp19 = tmp16*tmp18
    tmp20 = theta_0*tmp3
    tmp21 = theta_tw*tmp2
    tmp22 = (1.0/12.0)*tmp21
    tmp23 = p_bar_h*s_Omega
    tmp24 = theta_1c*tmp3
    tmp25 = (3.0/16.0)*tmp2
    tmp26 = (1.0/4.0)*tmp5
    tmp27 = (1.0/3.0)*theta_0
    tmp28 = theta_1s*tmp3
    tmp29 = (1.0/4.0)*tmp7
    damping[0, 0] = tmp3
    damping[0, 1] = tmp6
    damping[0, 2] = tmp8
    damping[1, 0] = tmp10
    damping[1, 1] = tmp3
    damping[1, 2] = 2.0
    damping[2, 0] = tmp11
    damping[2, 1] = -2.0
    damping[2, 2] = tmp3
    stiffness[0, 0] = tmp12 + 1.0
    stiffness[0, 1] = 0.0
    stiffness[0, 2] = 0.0
    stiffness[1, 0] = tmp11
    stiffness[1, 1] = tmp12 + tmp14
    stiffness[1, 2] = -tmp17 + tmp19 + tmp3
    stiffness[2, 0] = -tmp10
    stiffness[2, 1] = (1.0/16.0)*a_0*c*rho*tmp0*tmp1*tmp18 - tmp17 - tmp3
    stiffness[2, 2] = tmp12 - tmp14
    forcing[0] = -lambda_0*tmp9 - lambda_1c*tmp6 - lambda_1s*tmp8 + mu_z*tmp9 + q_bar_h*tmp6 + theta_1c*tmp10 + theta_1s*tmp11 + tmp15*tmp20 + tmp15*tmp22 + tmp18*tmp20 + tmp18*tmp22 + tmp20 + (1.0/10.0)*tmp21 + tmp23*tmp8
    forcing[1] = -lambda_0*tmp26 - lambda_1c*tmp3 + mu_z*tmp26 + q_bar_h*tmp3 + q_bar_h_p + theta_1c*tmp15*tmp25 + theta_1c*tmp19 + tmp13*tmp28 + (1.0/4.0)*tmp21*tmp4 + 2.0*tmp23 + tmp24 + tmp27*tmp5
    forcing[2] = -lambda_0*tmp29 - lambda_1s*tmp3 + mu_z*tmp29 + p_bar_h_p*s_Omega - 2.0*q_bar_h + theta_1s*tmp17 + theta_1s*tmp18*tmp25 + theta_tw*tmp29 + tmp13*tmp24 + tmp23*tmp3 + tmp27*tmp7 + tmp28


@njit(cache=True, fastmath=True)
def rotor_loads(rotor_in, params, out):
    """Rotor force and torque coefficients and hub moments.

    Reference: Padfield Sec. 3.2.1 (Level 1 rotor, derived from the Sec. 3A.4 kinematics)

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
            [11] theta_0 [rad]: collective blade pitch
            [12] theta_1s [rad]: sin(psi) cyclic blade pitch
            [13] theta_1c [rad]: cos(psi) cyclic blade pitch
            [14] beta_0 [rad]: multiblade coning
            [15] beta_1c [rad]: cos(psi) flap (up over the tail: disc tilted forward)
            [16] beta_1s [rad]: sin(psi) flap (up at psi = 90 deg)
            [17] beta_0_p [1]: d beta_0 / d psi
            [18] beta_1c_p [1]: d beta_1c / d psi
            [19] beta_1s_p [1]: d beta_1s / d psi
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (6,) float64, written: (C_T, C_H, C_Y, C_Q, L_h [N m], M_h [N m])

    Operations after cse: 1217
    """
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    lambda_1c = rotor_in[4]  # longitudinal_inflow [1]
    lambda_1s = rotor_in[5]  # lateral_inflow [1]
    p_bar_h = rotor_in[6]  # roll_rate_ratio [1]
    q_bar_h = rotor_in[7]  # pitch_rate_ratio [1]
    theta_0 = rotor_in[11]  # collective_pitch [rad]
    theta_1s = rotor_in[12]  # longitudinal_cyclic [rad]
    theta_1c = rotor_in[13]  # lateral_cyclic [rad]
    beta_0 = rotor_in[14]  # coning [rad]
    beta_1c = rotor_in[15]  # longitudinal_flapping [rad]
    beta_1s = rotor_in[16]  # lateral_flapping [rad]
    beta_0_p = rotor_in[17]  # coning_rate [1]
    beta_1c_p = rotor_in[18]  # longitudinal_flapping_rate [1]
    beta_1s_p = rotor_in[19]  # lateral_flapping_rate [1]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    delta_0 = params[13]  # profile_drag [1]
    delta_2 = params[14]  # profile_drag_thrust_factor [1]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = 1.0/(math.pi)
    tmp1 = 1.0/(R)
    tmp2 = c*tmp0*tmp1
    tmp3 = N_b*tmp2
    tmp4 = a_0*tmp3
    tmp5 = (1.0/4.0)*tmp4
    tmp6 = lambda_0*tmp5
    tmp7 = (1.0/6.0)*tmp4
    tmp8 = beta_0_p*tmp7
    tmp9 = mu_z*tmp5
    tmp10 = theta_0*tmp7
    tmp11 = (1.0/8.0)*a_0*tmp3
    tmp12 = theta_tw*tmp11
    tmp13 = mu_x*tmp11
    tmp14 = mu_x*theta_1s
    tmp15 = tmp14*tmp5
    tmp16 = (mu_x*mu_x)
    tmp17 = theta_0*tmp5
    tmp18 = (mu_y*mu_y)
    tmp19 = mu_y*tmp11
    tmp20 = s_Omega*tmp19
    tmp21 = theta_1c*tmp5
    tmp22 = mu_y*s_Omega
    tmp23 = p_bar_h*s_Omega
    tmp24 = -beta_1c_p*tmp20 - beta_1s_p*tmp13 - lambda_1c*tmp20 - lambda_1s*tmp13 + q_bar_h*tmp20 + tmp10 + tmp12*tmp16 + tmp12*tmp18 + tmp12 + tmp13*tmp23 + tmp15 + tmp16*tmp17 + tmp17*tmp18 + tmp21*tmp22 - tmp6 - tmp8 + tmp9
    tmp25 = (1.0/4.0)*mu_x
    tmp26 = delta_0 + delta_2*(tmp24*tmp24)
    tmp27 = tmp26*tmp3
    tmp28 = N_b*beta_1c
    tmp29 = a_0*tmp2
    tmp30 = tmp28*tmp29
    tmp31 = (3.0/8.0)*tmp30
    tmp32 = theta_0*tmp30
    tmp33 = (1.0/8.0)*tmp30
    tmp34 = theta_tw*tmp33
    tmp35 = theta_1s*tmp11
    tmp36 = (1.0/12.0)*beta_0
    tmp37 = q_bar_h*tmp4
    tmp38 = tmp36*tmp4
    tmp39 = (beta_0*beta_0)
    tmp40 = (beta_1c*beta_1c)
    tmp41 = N_b*beta_1s
    tmp42 = tmp29*tmp41
    tmp43 = (1.0/12.0)*tmp4
    tmp44 = beta_0_p*tmp43
    tmp45 = theta_0*tmp43
    tmp46 = (1.0/16.0)*tmp4
    tmp47 = theta_tw*tmp46
    tmp48 = mu_y*p_bar_h
    tmp49 = beta_0*tmp18
    tmp50 = (1.0/2.0)*tmp42
    tmp51 = mu_x*theta_0
    tmp52 = mu_z*tmp12
    tmp53 = tmp23*tmp45
    tmp54 = tmp23*tmp47
    tmp55 = (1.0/32.0)*mu_x
    tmp56 = tmp30*tmp55
    tmp57 = tmp42*tmp55
    tmp58 = (1.0/32.0)*tmp4
    tmp59 = theta_1c*tmp58
    tmp60 = beta_0_p*theta_0
    tmp61 = lambda_0*tmp12
    tmp62 = theta_tw*tmp44
    tmp63 = mu_x*tmp59
    tmp64 = (3.0/32.0)*tmp4
    tmp65 = tmp14*tmp64
    tmp66 = tmp22*tmp30
    tmp67 = (5.0/32.0)*tmp66
    tmp68 = mu_z*tmp4
    tmp69 = beta_0*tmp22
    tmp70 = (3.0/4.0)*tmp69
    tmp71 = (3.0/8.0)*tmp69
    tmp72 = theta_tw*tmp5
    tmp73 = (1.0/4.0)*mu_y
    tmp74 = s_Omega*theta_1c
    tmp75 = s_Omega*tmp41
    tmp76 = tmp29*tmp75
    tmp77 = (1.0/8.0)*tmp76
    tmp78 = mu_y*theta_1s
    tmp79 = theta_1s*tmp22
    tmp80 = tmp58*tmp79
    tmp81 = tmp22*tmp59
    tmp82 = lambda_0*tmp4
    tmp83 = (7.0/32.0)*mu_y
    tmp84 = mu_x*tmp30
    tmp85 = mu_y*theta_0
    tmp86 = tmp25*tmp76
    tmp87 = theta_tw*tmp77
    tmp88 = mu_x*mu_y
    tmp89 = (beta_1s*beta_1s)
    tmp90 = s_Omega*tmp9
    tmp91 = q_bar_h*s_Omega
    tmp92 = theta_0*tmp76
    tmp93 = (1.0/8.0)*tmp42
    tmp94 = mu_y*theta_1c
    tmp95 = s_Omega*tmp45
    tmp96 = s_Omega*tmp47
    tmp97 = (1.0/32.0)*mu_y
    tmp98 = tmp30*tmp97
    tmp99 = tmp42*tmp97
    tmp100 = tmp58*tmp78
    tmp101 = tmp64*tmp94
    tmp102 = mu_x*tmp42
    tmp103 = beta_0*tmp88
    tmp104 = beta_0*s_Omega
    tmp105 = mu_x*tmp104
    tmp106 = s_Omega*tmp14*tmp58
    tmp107 = s_Omega*tmp63
    tmp108 = tmp11*tmp39
    tmp109 = theta_1s*tmp30
    tmp110 = beta_0*tmp7
    tmp111 = (1.0/6.0)*beta_0
    tmp112 = (1.0/32.0)*tmp18
    tmp113 = (1.0/2.0)*K_beta
    out[0] = tmp24  # C_T
    out[1] = (1.0/4.0)*beta_0_p*tmp30 + beta_0_p*tmp4*tmp71 + beta_1c_p*tmp38 - beta_1c_p*tmp57 + beta_1c_p*tmp63 + beta_1c_p*tmp67 + beta_1c_p*tmp80 - beta_1s*tmp22*tmp33 + beta_1s_p*tmp45 + beta_1s_p*tmp47 - beta_1s_p*tmp56 - beta_1s_p*tmp6 + beta_1s_p*tmp65 + beta_1s_p*tmp76*tmp83 - beta_1s_p*tmp8 + beta_1s_p*tmp81 + beta_1s_p*tmp9 + lambda_0*tmp31 + lambda_0*tmp35 + lambda_1c*tmp38 - lambda_1c*tmp57 + lambda_1c*tmp63 + lambda_1c*tmp67 + lambda_1c*tmp80 + lambda_1s*tmp45 + lambda_1s*tmp47 - lambda_1s*tmp56 - lambda_1s*tmp6 + lambda_1s*tmp65 + lambda_1s*tmp76*tmp83 - lambda_1s*tmp8 + lambda_1s*tmp81 + lambda_1s*tmp9 - mu_x*tmp52 + mu_x*tmp61 + mu_x*tmp62 - mu_z*tmp31 - mu_z*tmp35 + q_bar_h*tmp57 - q_bar_h*tmp67 - theta_0*tmp4*tmp71 - theta_1c*tmp37*tmp55 - theta_1c*tmp38 + theta_1s*tmp44 + tmp13*tmp39 + tmp13*tmp40 + tmp13*tmp60 - tmp14*tmp33 - tmp15*tmp69 - 1.0/4.0*tmp18*tmp32 - tmp18*tmp34 - tmp21*tmp49 + tmp23*tmp56 + tmp23*tmp6 - tmp23*tmp65 + tmp23*tmp8 - tmp23*tmp9 + tmp25*tmp27 - tmp30*tmp73*tmp74 - 1.0/6.0*tmp32 - tmp34 - tmp36*tmp37 + tmp36*tmp42 - 1.0/32.0*tmp37*tmp79 - 7.0/32.0*tmp42*tmp48 - tmp48*tmp59 - tmp49*tmp50 + tmp51*tmp6 - tmp51*tmp9 - tmp53 - tmp54 - tmp68*tmp70 - tmp69*tmp72 + (1.0/2.0)*tmp69*tmp84 + tmp70*tmp82 - tmp77*tmp78 - tmp85*tmp86 - tmp87*tmp88  # C_H
    out[2] = (3.0/8.0)*N_b*a_0*beta_0*beta_0_p*c*mu_x*s_Omega*tmp0*tmp1 + (1.0/2.0)*N_b*a_0*beta_0*beta_1c*c*s_Omega*tmp0*tmp1*tmp16 + (1.0/12.0)*N_b*a_0*beta_0*beta_1s_p*c*s_Omega*tmp0*tmp1 + (3.0/4.0)*N_b*a_0*beta_0*c*lambda_0*mu_x*s_Omega*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_0*c*lambda_1s*s_Omega*tmp0*tmp1 + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1c_p*c*s_Omega*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*beta_0_p*beta_1s*c*s_Omega*tmp0*tmp1 + (1.0/6.0)*N_b*a_0*beta_0_p*c*lambda_1c*s_Omega*tmp0*tmp1 + (7.0/32.0)*N_b*a_0*beta_1c*beta_1c_p*c*mu_x*s_Omega*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*mu_x*s_Omega*tmp0*tmp1 + (7.0/32.0)*N_b*a_0*beta_1c*c*lambda_1c*mu_x*s_Omega*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1c*c*mu_y*p_bar_h*s_Omega*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*beta_1c_p*c*lambda_0*s_Omega*tmp0*tmp1 + (5.0/32.0)*N_b*a_0*beta_1s*beta_1s_p*c*mu_x*s_Omega*tmp0*tmp1 + (3.0/8.0)*N_b*a_0*beta_1s*c*lambda_0*s_Omega*tmp0*tmp1 + (5.0/32.0)*N_b*a_0*beta_1s*c*lambda_1s*mu_x*s_Omega*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1s*c*mu_y*q_bar_h*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*c*lambda_0*lambda_1c*s_Omega*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*c*mu_x*p_bar_h*theta_1c*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*c*mu_x*q_bar_h*s_Omega*theta_1s*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*c*mu_y*mu_z*theta_0*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*mu_y*mu_z*theta_tw*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*c*mu_y*p_bar_h*s_Omega*theta_1s*tmp0*tmp1 + (3.0/32.0)*N_b*a_0*c*mu_y*q_bar_h*theta_1c*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*c*mu_z*q_bar_h*s_Omega*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*mu_z*s_Omega*theta_1c*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*c*q_bar_h*s_Omega*theta_0*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*q_bar_h*s_Omega*theta_tw*tmp0*tmp1 - beta_0*s_Omega*theta_1s*tmp16*tmp5 - beta_1c_p*tmp101 - beta_1c_p*tmp106 - beta_1c_p*tmp90 - beta_1c_p*tmp95 - beta_1c_p*tmp96 - beta_1c_p*tmp99 - beta_1s_p*tmp100 - beta_1s_p*tmp107 - beta_1s_p*tmp98 - lambda_0*tmp11*tmp74 - lambda_1c*tmp101 - lambda_1c*tmp106 - lambda_1c*tmp90 - lambda_1c*tmp95 - lambda_1c*tmp96 - lambda_1c*tmp99 - lambda_1s*tmp100 - lambda_1s*tmp107 - lambda_1s*tmp98 - mu_x*tmp33*tmp74 - mu_y*tmp25*tmp32 - mu_y*tmp61 - mu_y*tmp62 - 3.0/8.0*mu_z*tmp76 - 5.0/32.0*p_bar_h*tmp102 - p_bar_h*tmp38 - s_Omega*theta_1s*tmp38 - s_Omega*tmp30*tmp36 - theta_1s*tmp86 - tmp103*tmp21 - tmp103*tmp50 - 3.0/8.0*tmp104*tmp4*tmp51 - 3.0/4.0*tmp105*tmp68 - tmp105*tmp72 - tmp16*tmp87 - 1.0/4.0*tmp16*tmp92 - tmp19*tmp39 - tmp19*tmp60 - tmp19*tmp89 - tmp27*tmp73 - tmp34*tmp88 - tmp44*tmp74 - tmp6*tmp85 - tmp6*tmp91 - tmp8*tmp91 - 7.0/32.0*tmp84*tmp91 - tmp87 - 1.0/6.0*tmp92 - tmp93*tmp94  # C_Y
    out[3] = (1.0/6.0)*N_b*a_0*beta_0*beta_1s_p*c*mu_y*s_Omega*tmp0*tmp1 + (1.0/6.0)*N_b*a_0*beta_0*c*lambda_1s*mu_y*s_Omega*tmp0*tmp1 + (1.0/6.0)*N_b*a_0*beta_0*c*mu_x*q_bar_h*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_0*c*mu_x*theta_1c*tmp0*tmp1 + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1s*c*mu_y*s_Omega*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_x*theta_1s*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_y*s_Omega*theta_1c*tmp0*tmp1 + (1.0/3.0)*N_b*a_0*beta_0_p*c*mu_z*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_0_p*c*theta_0*tmp0*tmp1 + (1.0/10.0)*N_b*a_0*beta_0_p*c*theta_tw*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*mu_x*mu_y*s_Omega*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s_p*c*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_1c*c*lambda_1s*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c*c*mu_x*mu_y*s_Omega*theta_1c*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*beta_1c*c*mu_x*mu_z*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1c*c*theta_1s*tmp0*tmp1*tmp16 + (1.0/12.0)*N_b*a_0*beta_1c_p*c*mu_y*s_Omega*theta_0*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*mu_y*s_Omega*theta_tw*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_1c_p*c*q_bar_h*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*theta_1c*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*beta_1s*c*lambda_0*mu_y*s_Omega*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_1s*c*q_bar_h*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1s*c*theta_1c*tmp0*tmp1*tmp16 + (1.0/16.0)*N_b*a_0*beta_1s*c*theta_1c*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_1s_p*c*mu_x*theta_0*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*mu_x*theta_tw*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_1s_p*c*p_bar_h*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*theta_1s*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_x*theta_1s*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_y*s_Omega*theta_1c*tmp0*tmp1 + (1.0/2.0)*N_b*a_0*c*lambda_0*mu_z*tmp0*tmp1 + (1.0/6.0)*N_b*a_0*c*lambda_0*theta_0*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*lambda_0*theta_tw*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*theta_0*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*theta_tw*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*lambda_1c*q_bar_h*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*lambda_1c*theta_1c*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*c*lambda_1s*mu_x*theta_0*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*lambda_1s*mu_x*theta_tw*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*lambda_1s*p_bar_h*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*lambda_1s*theta_1s*tmp0*tmp1 + (1.0/8.0)*N_b*c*tmp0*tmp1*tmp16*tmp26 + (1.0/8.0)*N_b*c*tmp0*tmp1*tmp18*tmp26 + (1.0/8.0)*N_b*c*tmp0*tmp1*tmp26 - (beta_0_p*beta_0_p)*tmp11 - 1.0/3.0*beta_0_p*tmp82 - 1.0/6.0*beta_0_p*tmp84 - (beta_1c_p*beta_1c_p)*tmp46 - beta_1c_p*lambda_1c*tmp11 - beta_1c_p*mu_x*tmp110 - beta_1c_p*tmp93 - (beta_1s_p*beta_1s_p)*tmp46 - beta_1s_p*lambda_1s*tmp11 - (lambda_0*lambda_0)*tmp5 - lambda_0*tmp25*tmp30 - (lambda_1c*lambda_1c)*tmp46 - lambda_1c*mu_x*tmp110 - lambda_1c*tmp93 - (lambda_1s*lambda_1s)*tmp46 - mu_x*tmp53 - mu_x*tmp54 - 1.0/16.0*mu_y*tmp14*tmp76 - (mu_z*mu_z)*tmp5 - mu_z*theta_1c*tmp20 - mu_z*theta_1s*tmp13 - mu_z*tmp10 - mu_z*tmp73*tmp76 - (p_bar_h*p_bar_h)*tmp46 - (q_bar_h*q_bar_h)*tmp46 - q_bar_h*theta_1c*tmp46 - q_bar_h*tmp22*tmp47 - 1.0/12.0*theta_0*tmp22*tmp37 - theta_1c*tmp112*tmp42 - theta_1s*tmp23*tmp46 - tmp102*tmp111 - tmp108*tmp16 - tmp108*tmp18 - tmp109*tmp112 - 1.0/16.0*tmp109 - tmp110*tmp48 - tmp111*tmp66 - tmp16*tmp40*tmp64 - tmp16*tmp58*tmp89 - tmp18*tmp40*tmp58 - tmp18*tmp64*tmp89 - tmp23*tmp33 - tmp38*tmp79 - tmp40*tmp46 - tmp46*tmp89 - tmp52  # C_Q
    out[4] = -tmp113*tmp75  # L_h
    out[5] = -tmp113*tmp28  # M_h


@njit(cache=True, fastmath=True)
def quasi_steady_residual(rotor_in, params, residual, jacobian):
    """Residual and Jacobian of quasi-steady flapping and uniform inflow.

    Reference: Padfield Sec. 3.2.1 (Level 1 rotor, derived from the Sec. 3A.4 kinematics); momentum inflow with ground effect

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
            [9] p_bar_h_p [1]: roll acceleration over Omega^2
            [10] q_bar_h_p [1]: pitch acceleration over Omega^2
            [11] theta_0 [rad]: collective blade pitch
            [12] theta_1s [rad]: sin(psi) cyclic blade pitch
            [13] theta_1c [rad]: cos(psi) cyclic blade pitch
            [14] beta_0 [rad]: multiblade coning
            [15] beta_1c [rad]: cos(psi) flap (up over the tail: disc tilted forward)
            [16] beta_1s [rad]: sin(psi) flap (up at psi = 90 deg)
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
            [22] R_over_h [1]: rotor radius over hub height above ground; 0: none
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        residual: (4,) float64, written: (flap equations x 3, inflow equation)
        jacobian: (4, 4) float64, written: d residual / d (beta_0, beta_1c, beta_1s, lambda_0)

    Operations after cse: 407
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
    beta_0 = rotor_in[14]  # coning [rad]
    beta_1c = rotor_in[15]  # longitudinal_flapping [rad]
    beta_1s = rotor_in[16]  # lateral_flapping [rad]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R_over_h = rotor_in[22]  # radius_over_height [1]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = 1.0/(I_beta)
    tmp1 = K_beta*tmp0/(Omega*Omega)
    tmp2 = tmp1 + 1.0
    tmp3 = (R*R*R*R)
    tmp4 = a_0*c
    tmp5 = rho*tmp0*tmp3
    tmp6 = tmp4*tmp5
    tmp7 = (1.0/6.0)*tmp6
    tmp8 = (1.0/8.0)*tmp4
    tmp9 = tmp5*tmp8
    tmp10 = theta_0*tmp9
    tmp11 = theta_tw*tmp6
    tmp12 = mu_x*tmp7
    tmp13 = (mu_x*mu_x)
    tmp14 = (mu_y*mu_y)
    tmp15 = (1.0/12.0)*tmp11
    tmp16 = mu_y*s_Omega
    tmp17 = tmp16*tmp7
    tmp18 = p_bar_h*s_Omega
    tmp19 = mu_x*tmp6
    tmp20 = tmp16*tmp6
    tmp21 = mu_x*tmp16
    tmp22 = tmp21*tmp9
    tmp23 = tmp1 + tmp22
    tmp24 = (1.0/16.0)*tmp6
    tmp25 = tmp14*tmp24
    tmp26 = tmp13*tmp24
    tmp27 = -tmp25 + tmp26 + tmp9
    tmp28 = theta_1c*tmp9
    tmp29 = (3.0/16.0)*tmp6
    tmp30 = (1.0/3.0)*theta_0
    tmp31 = (1.0/4.0)*tmp20
    tmp32 = (1.0/4.0)*tmp11
    tmp33 = theta_1s*tmp9
    tmp34 = (1.0/16.0)*a_0*c*rho*tmp0*tmp13*tmp3 - tmp25 - tmp9
    tmp35 = tmp1 - tmp22
    tmp36 = (1.0/4.0)*tmp19
    tmp37 = (lambda_0*lambda_0)
    tmp38 = (R_over_h*R_over_h)
    tmp39 = tmp13 + tmp14
    tmp40 = tmp37 + tmp39
    tmp41 = tmp38/tmp40
    tmp42 = -1.0/16.0*tmp37*tmp41 + 1.0
    tmp43 = N_b/(math.pi*R)
    tmp44 = tmp4*tmp43
    tmp45 = (1.0/4.0)*tmp44
    tmp46 = tmp43*tmp8
    tmp47 = theta_tw*tmp46
    tmp48 = mu_x*tmp46
    tmp49 = theta_0*tmp45
    tmp50 = tmp16*tmp46
    tmp51 = -1.0/4.0*lambda_0*tmp44 - lambda_1c*tmp50 - lambda_1s*tmp48 + mu_x*theta_1s*tmp45 + mu_z*tmp45 + q_bar_h*tmp50 + (1.0/6.0)*theta_0*tmp44 + theta_1c*tmp16*tmp45 + tmp13*tmp47 + tmp13*tmp49 + tmp14*tmp47 + tmp14*tmp49 + tmp18*tmp48 + tmp47
    tmp52 = lambda_0 - mu_z
    tmp53 = math.sqrt(tmp39 + (tmp52*tmp52))
    tmp54 = tmp37 + 1.0/1000000000000000000000000.0
    tmp55 = 1.0/(tmp54)
    tmp56 = lambda_0*mu_z*tmp55
    tmp57 = (tmp56 <= 2.0)
    tmp58 = (tmp56 >= 3.0)
    tmp59 = tmp56 - 2.0
    tmp60 = (tmp59*tmp59)
    tmp61 = 1.0 - ((0.0) if tmp57 else (1.0) if tmp58 else (-2.0*(tmp59*tmp59*tmp59) + 3.0*tmp60))
    tmp62 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp63 = tmp39/tmp62
    tmp64 = 1.0 - ((0.0) if (tmp63 <= 0.0) else (1.0) if (tmp63 >= 9.0/16.0) else (-8192.0/729.0*(tmp39*tmp39*tmp39)/(tmp62*tmp62*tmp62) + (256.0/27.0)*(tmp39*tmp39)/(tmp62*tmp62)))
    tmp65 = (tmp56 <= 3.0/20.0)
    tmp66 = (tmp56 >= 7.0/20.0)
    tmp67 = 5.0*tmp56 - 3.0/4.0
    tmp68 = (tmp67*tmp67)
    tmp69 = ((0.0) if tmp65 else (1.0) if tmp66 else (-2.0*(tmp67*tmp67*tmp67) + 3.0*tmp68))
    tmp70 = tmp64*tmp69
    tmp71 = tmp61*tmp70
    tmp72 = 1.0 - tmp71
    tmp73 = tmp53*tmp72
    tmp74 = tmp56 - 1.0
    tmp75 = (tmp56 < 1.0)
    tmp76 = ((2.0*(tmp74*tmp74)) if tmp75 else (0.0))
    tmp77 = 3.0*tmp56 + 1.0
    tmp78 = (tmp77*tmp77)
    tmp79 = tmp76 - 2.0/49.0*tmp78
    tmp80 = math.sqrt((tmp79*tmp79) + 1.0/2500.0)
    tmp81 = (1.0/2.0)*tmp76 + (1.0/49.0)*tmp78 + (1.0/2.0)*tmp80
    tmp82 = abs(lambda_0)
    tmp83 = tmp81*tmp82
    tmp84 = tmp71*tmp83
    tmp85 = 2.0*lambda_0
    tmp86 = mu_z*tmp37/(tmp54*tmp54)
    tmp87 = tmp61*tmp64*((0.0) if tmp65 or tmp66 else (3.0*tmp67*(10.0*mu_z*tmp55 - 20.0*tmp86) - 2.0*tmp68*(15.0*mu_z*tmp55 - 30.0*tmp86)))
    tmp88 = 2.0*mu_z*tmp55 - 4.0*tmp86
    tmp89 = ((0.0) if tmp57 or tmp58 else (3.0*tmp59*tmp88 - 2.0*tmp60*(3.0*mu_z*tmp55 - 6.0*tmp86)))
    tmp90 = (1.0/2.0)*tmp83
    tmp91 = (1.0/2.0)*tmp71
    tmp92 = ((2.0*tmp74*tmp88) if tmp75 else (0.0))
    tmp93 = tmp77*(6.0*mu_z*tmp55 - 12.0*tmp86)
    residual[0] = (1.0/6.0)*a_0*c*lambda_0*rho*tmp0*tmp3 + (1.0/12.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp3 + (1.0/12.0)*a_0*c*lambda_1s*mu_x*rho*tmp0*tmp3 + beta_0*tmp2 - mu_z*tmp7 - 1.0/12.0*q_bar_h*tmp20 - theta_1c*tmp17 - theta_1s*tmp12 - tmp10*tmp13 - tmp10*tmp14 - tmp10 - 1.0/10.0*tmp11 - tmp13*tmp15 - tmp14*tmp15 - 1.0/12.0*tmp18*tmp19
    residual[1] = (1.0/6.0)*a_0*beta_0*c*mu_x*rho*tmp0*tmp3 + (1.0/4.0)*a_0*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp3 + (1.0/8.0)*a_0*c*lambda_1c*rho*tmp0*tmp3 + beta_1c*tmp23 + beta_1s*tmp27 - mu_z*tmp31 - q_bar_h*tmp9 - q_bar_h_p - theta_1c*tmp14*tmp29 - theta_1c*tmp26 - tmp16*tmp32 - 2.0*tmp18 - tmp20*tmp30 - tmp21*tmp33 - tmp28
    residual[2] = (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*tmp0*tmp3 + (1.0/8.0)*a_0*c*lambda_1s*rho*tmp0*tmp3 - beta_0*tmp17 + beta_1c*tmp34 + beta_1s*tmp35 - mu_x*tmp32 - mu_z*tmp36 - p_bar_h_p*s_Omega + 2.0*q_bar_h - theta_1s*tmp13*tmp29 - theta_1s*tmp25 - tmp18*tmp9 - tmp19*tmp30 - tmp21*tmp28 - tmp33
    residual[3] = -tmp42*tmp51 + tmp85*(tmp73 + (1.0/2.0)*tmp84)
    jacobian[0, 0] = tmp2
    jacobian[0, 1] = 0.0
    jacobian[0, 2] = 0.0
    jacobian[0, 3] = tmp7
    jacobian[1, 0] = tmp12
    jacobian[1, 1] = tmp23
    jacobian[1, 2] = tmp27
    jacobian[1, 3] = tmp31
    jacobian[2, 0] = -tmp17
    jacobian[2, 1] = tmp34
    jacobian[2, 2] = tmp35
    jacobian[2, 3] = tmp36
    jacobian[3, 0] = 0.0
    jacobian[3, 1] = 0.0
    jacobian[3, 2] = 0.0
    jacobian[3, 3] = tmp42*tmp45 - tmp51*((1.0/8.0)*(lambda_0*lambda_0*lambda_0)*tmp38/(tmp40*tmp40) - 1.0/8.0*lambda_0*tmp41) + 2.0*tmp73 + tmp84 + tmp85*(tmp52*tmp72/tmp53 + tmp53*(tmp64*tmp69*tmp89 - tmp87) - tmp70*tmp89*tmp90 + tmp81*tmp91*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp82*tmp91*((1.0/4.0)*tmp79*(2.0*tmp92 - 4.0/49.0*tmp93)/tmp80 + (1.0/2.0)*tmp92 + (1.0/49.0)*tmp93) + tmp87*tmp90)
