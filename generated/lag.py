# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module lag)
# Derivation sources sha256: b4d341583cefc732657ffa72db8a91dc2d3165f1e7152c2cfc373b4ac31e9d32
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.1: lead-lag in multiblade coordinates (the Level 1 option of flap plus lag),
centre-spring model."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "b4d341583cefc732657ffa72db8a91dc2d3165f1e7152c2cfc373b4ac31e9d32"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'lag_groups': 6,
    'lag_equations': 1323,
    'lag_hub_torque': 6,
}


@njit(cache=True, fastmath=True)
def lag_groups(rotor_in, params, out):
    """Lag frequency ratio squared and lag damping over I_beta Omega.

    Reference: Padfield Sec. 3.2.1 (flap plus lag option; centre-spring lag, Sec. 3A.4 kinematics)

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [20] Omega [rad/s]: rotor angular speed
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [111] K_zeta [N*m/rad]: centre-spring lag stiffness per blade
            [112] C_zeta [N*m*s/rad]: viscous lag damper per blade, about the shaft
        out: (2,) float64, written: (nu_zeta^2, c_zeta)

    Operations after cse: 6
    """
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_zeta = params[111]  # lag_stiffness [N*m/rad]
    C_zeta = params[112]  # lag_damping [N*m*s/rad]
    tmp0 = 1.0/(I_beta)
    out[0] = K_zeta*tmp0/(Omega*Omega)
    out[1] = C_zeta*tmp0/Omega


@njit(cache=True, fastmath=True)
def lag_equations(rotor_in, params, damping, stiffness, forcing):
    """Multiblade lag equations zeta'' + C zeta' + K zeta = f, ' = d/dpsi.

    Reference: Padfield Sec. 3.2.1 (flap plus lag option; centre-spring lag, Sec. 3A.4 kinematics)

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
            [17] beta_0_p [1]: d beta_0 / d psi
            [18] beta_1c_p [1]: d beta_1c / d psi
            [19] beta_1s_p [1]: d beta_1s / d psi
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
            [29] Omega_p [1]: Omega' / Omega = (d Omega / dt) / Omega^2
            [30] r_bar_h_p [1]: hub yaw acceleration about the shaft / Omega^2
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
            [111] K_zeta [N*m/rad]: centre-spring lag stiffness per blade
            [112] C_zeta [N*m*s/rad]: viscous lag damper per blade, about the shaft
        damping: (3, 3) float64, written: C
        stiffness: (3, 3) float64, written: K
        forcing: (3,) float64, written: f

    Operations after cse: 1323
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
    beta_0_p = rotor_in[17]  # coning_rate [1]
    beta_1c_p = rotor_in[18]  # longitudinal_flapping_rate [1]
    beta_1s_p = rotor_in[19]  # lateral_flapping_rate [1]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    Omega_p = rotor_in[29]  # rotor_acceleration_ratio [1]
    r_bar_h_p = rotor_in[30]  # yaw_acceleration_ratio [1]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    delta_0 = params[13]  # profile_drag [1]
    delta_2 = params[14]  # profile_drag_thrust_factor [1]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    s_Omega = params[22]  # rotation_sense [1]
    K_zeta = params[111]  # lag_stiffness [N*m/rad]
    C_zeta = params[112]  # lag_damping [N*m*s/rad]
    tmp0 = 1.0/(I_beta)
    tmp1 = C_zeta*tmp0/Omega + Omega_p
    tmp2 = 1.0/(Omega*Omega)
    tmp3 = K_zeta*tmp0*tmp2 - 1.0
    tmp4 = beta_1c*beta_1c_p
    tmp5 = beta_1s*beta_1s_p
    tmp6 = 2.0*beta_0
    tmp7 = (R*R*R*R)
    tmp8 = N_b/(math.pi*R)
    tmp9 = a_0*c
    tmp10 = (1.0/4.0)*tmp9
    tmp11 = lambda_0*tmp10
    tmp12 = beta_0_p*tmp9
    tmp13 = (1.0/6.0)*tmp8
    tmp14 = tmp10*tmp8
    tmp15 = theta_0*tmp9
    tmp16 = a_0*theta_tw
    tmp17 = (1.0/8.0)*c
    tmp18 = tmp17*tmp8
    tmp19 = tmp16*tmp18
    tmp20 = a_0*tmp18
    tmp21 = beta_1s_p*mu_x
    tmp22 = mu_x*tmp20
    tmp23 = mu_x*theta_1s
    tmp24 = (mu_x*mu_x)
    tmp25 = theta_0*tmp14
    tmp26 = (mu_y*mu_y)
    tmp27 = mu_y*s_Omega
    tmp28 = tmp20*tmp27
    tmp29 = theta_1c*tmp27
    tmp30 = p_bar_h*s_Omega
    tmp31 = delta_0 + delta_2*((-beta_1c_p*tmp28 - lambda_1c*tmp28 - lambda_1s*tmp22 + mu_z*tmp14 + q_bar_h*tmp28 - tmp11*tmp8 - tmp12*tmp13 + tmp13*tmp15 + tmp14*tmp23 + tmp14*tmp29 + tmp19*tmp24 + tmp19*tmp26 + tmp19 - tmp20*tmp21 + tmp22*tmp30 + tmp24*tmp25 + tmp25*tmp26)*(-beta_1c_p*tmp28 - lambda_1c*tmp28 - lambda_1s*tmp22 + mu_z*tmp14 + q_bar_h*tmp28 - tmp11*tmp8 - tmp12*tmp13 + tmp13*tmp15 + tmp14*tmp23 + tmp14*tmp29 + tmp19*tmp24 + tmp19*tmp26 + tmp19 - tmp20*tmp21 + tmp22*tmp30 + tmp24*tmp25 + tmp25*tmp26))
    tmp32 = rho*tmp0*tmp7
    tmp33 = tmp10*tmp32
    tmp34 = tmp17*tmp32
    tmp35 = a_0*tmp34
    tmp36 = (beta_1c*beta_1c)
    tmp37 = tmp32*tmp9
    tmp38 = (1.0/16.0)*tmp37
    tmp39 = (beta_1s*beta_1s)
    tmp40 = (1.0/3.0)*tmp32
    tmp41 = (1.0/6.0)*mu_z
    tmp42 = tmp15*tmp32
    tmp43 = beta_1c_p*tmp35
    tmp44 = beta_1s*tmp35
    tmp45 = tmp16*tmp34
    tmp46 = (beta_0*beta_0)*tmp35
    tmp47 = theta_1s*tmp38
    tmp48 = theta_1c*tmp38
    tmp49 = (1.0/32.0)*tmp37
    tmp50 = tmp26*tmp49
    tmp51 = (3.0/32.0)*tmp37
    tmp52 = beta_1c*mu_x
    tmp53 = tmp11*tmp32
    tmp54 = (1.0/6.0)*beta_0
    tmp55 = mu_x*tmp37
    tmp56 = tmp54*tmp55
    tmp57 = mu_y*p_bar_h
    tmp58 = tmp37*tmp54
    tmp59 = (1.0/6.0)*tmp12*tmp32
    tmp60 = beta_1c*tmp35
    tmp61 = tmp23*tmp35
    tmp62 = beta_1c*theta_1s
    tmp63 = beta_1s*tmp33
    tmp64 = tmp27*tmp63
    tmp65 = tmp29*tmp35
    tmp66 = (1.0/12.0)*tmp27
    tmp67 = tmp37*tmp66
    tmp68 = theta_1s*tmp67
    tmp69 = (1.0/12.0)*tmp42
    tmp70 = mu_x*tmp30
    tmp71 = q_bar_h*tmp27
    tmp72 = theta_tw*tmp38
    tmp73 = 2.0*beta_0_p
    tmp74 = lambda_0*tmp37
    tmp75 = (1.0/3.0)*tmp74
    tmp76 = q_bar_h*tmp37
    tmp77 = (1.0/3.0)*mu_z
    tmp78 = beta_0_p*tmp33
    tmp79 = tmp37*tmp41
    tmp80 = theta_0*tmp35
    tmp81 = (1.0/10.0)*theta_tw
    tmp82 = tmp37*tmp77
    tmp83 = (1.0/6.0)*tmp74
    tmp84 = theta_0*tmp44
    tmp85 = tmp37*tmp81
    tmp86 = (1.0/2.0)*beta_0*mu_z
    tmp87 = beta_1c*tmp37
    tmp88 = beta_0*tmp24
    tmp89 = beta_0*mu_x
    tmp90 = mu_x*tmp33
    tmp91 = (1.0/6.0)*beta_1s
    tmp92 = beta_0*tmp26
    tmp93 = (1.0/12.0)*tmp87
    tmp94 = (1.0/12.0)*tmp55
    tmp95 = lambda_1s*tmp94
    tmp96 = beta_1s*tmp26
    tmp97 = (1.0/16.0)*tmp42
    tmp98 = (1.0/24.0)*tmp37
    tmp99 = theta_tw*tmp98
    tmp100 = (1.0/24.0)*tmp76
    tmp101 = tmp57*tmp98
    tmp102 = beta_1c*q_bar_h
    tmp103 = (1.0/6.0)*tmp42
    tmp104 = (1.0/12.0)*tmp23
    tmp105 = beta_1s*tmp37
    tmp106 = beta_1s*tmp24
    tmp107 = tmp23*tmp98
    tmp108 = (1.0/24.0)*theta_1c
    tmp109 = tmp108*tmp55
    tmp110 = mu_z*theta_0
    tmp111 = theta_tw*tmp27
    tmp112 = theta_0*tmp27
    tmp113 = tmp27*tmp93
    tmp114 = beta_1s*tmp67
    tmp115 = theta_1s*tmp27
    tmp116 = beta_1c*tmp80
    tmp117 = mu_x*tmp27
    tmp118 = beta_1s*tmp94
    tmp119 = beta_0*tmp27
    damping[0, 0] = tmp1
    damping[0, 1] = 0.0
    damping[0, 2] = 0.0
    damping[1, 0] = 0.0
    damping[1, 1] = tmp1
    damping[1, 2] = 2.0
    damping[2, 0] = 0.0
    damping[2, 1] = -2.0
    damping[2, 2] = tmp1
    stiffness[0, 0] = K_zeta*tmp0*tmp2
    stiffness[0, 1] = 0.0
    stiffness[0, 2] = 0.0
    stiffness[1, 0] = 0.0
    stiffness[1, 1] = tmp3
    stiffness[1, 2] = tmp1
    stiffness[2, 0] = 0.0
    stiffness[2, 1] = -tmp1
    stiffness[2, 2] = tmp3
    forcing[0] = Omega_p + (1.0/6.0)*a_0*beta_0*beta_1s_p*c*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/6.0)*a_0*beta_0*c*lambda_1s*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/6.0)*a_0*beta_0*c*mu_x*q_bar_h*rho*tmp0*tmp7 + (1.0/12.0)*a_0*beta_0*c*mu_x*rho*theta_1c*tmp0*tmp7 + (1.0/6.0)*a_0*beta_0_p*beta_1s*c*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/12.0)*a_0*beta_0_p*c*mu_x*rho*theta_1s*tmp0*tmp7 + (1.0/12.0)*a_0*beta_0_p*c*mu_y*rho*s_Omega*theta_1c*tmp0*tmp7 + (1.0/3.0)*a_0*beta_0_p*c*mu_z*rho*tmp0*tmp7 + (1.0/8.0)*a_0*beta_0_p*c*rho*theta_0*tmp0*tmp7 + (1.0/10.0)*a_0*beta_0_p*c*rho*theta_tw*tmp0*tmp7 + (1.0/8.0)*a_0*beta_1c*beta_1s*c*mu_x*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/8.0)*a_0*beta_1c*beta_1s_p*c*rho*tmp0*tmp7 + (1.0/8.0)*a_0*beta_1c*c*lambda_1s*rho*tmp0*tmp7 + (1.0/16.0)*a_0*beta_1c*c*mu_x*mu_y*rho*s_Omega*theta_1c*tmp0*tmp7 + (1.0/4.0)*a_0*beta_1c*c*mu_x*mu_z*rho*tmp0*tmp7 + (1.0/32.0)*a_0*beta_1c*c*rho*theta_1s*tmp0*tmp24*tmp7 + (1.0/12.0)*a_0*beta_1c_p*c*mu_y*rho*s_Omega*theta_0*tmp0*tmp7 + (1.0/16.0)*a_0*beta_1c_p*c*mu_y*rho*s_Omega*theta_tw*tmp0*tmp7 + (1.0/8.0)*a_0*beta_1c_p*c*q_bar_h*rho*tmp0*tmp7 + (1.0/16.0)*a_0*beta_1c_p*c*rho*theta_1c*tmp0*tmp7 + (1.0/4.0)*a_0*beta_1s*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/8.0)*a_0*beta_1s*c*q_bar_h*rho*tmp0*tmp7 + (1.0/32.0)*a_0*beta_1s*c*rho*theta_1c*tmp0*tmp24*tmp7 + (1.0/16.0)*a_0*beta_1s*c*rho*theta_1c*tmp0*tmp7 + (1.0/12.0)*a_0*beta_1s_p*c*mu_x*rho*theta_0*tmp0*tmp7 + (1.0/16.0)*a_0*beta_1s_p*c*mu_x*rho*theta_tw*tmp0*tmp7 + (1.0/8.0)*a_0*beta_1s_p*c*p_bar_h*rho*s_Omega*tmp0*tmp7 + (1.0/16.0)*a_0*beta_1s_p*c*rho*theta_1s*tmp0*tmp7 + (1.0/8.0)*a_0*c*lambda_0*mu_x*rho*theta_1s*tmp0*tmp7 + (1.0/8.0)*a_0*c*lambda_0*mu_y*rho*s_Omega*theta_1c*tmp0*tmp7 + (1.0/2.0)*a_0*c*lambda_0*mu_z*rho*tmp0*tmp7 + (1.0/6.0)*a_0*c*lambda_0*rho*theta_0*tmp0*tmp7 + (1.0/8.0)*a_0*c*lambda_0*rho*theta_tw*tmp0*tmp7 + (1.0/12.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*theta_0*tmp0*tmp7 + (1.0/16.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*theta_tw*tmp0*tmp7 + (1.0/8.0)*a_0*c*lambda_1c*q_bar_h*rho*tmp0*tmp7 + (1.0/16.0)*a_0*c*lambda_1c*rho*theta_1c*tmp0*tmp7 + (1.0/12.0)*a_0*c*lambda_1s*mu_x*rho*theta_0*tmp0*tmp7 + (1.0/16.0)*a_0*c*lambda_1s*mu_x*rho*theta_tw*tmp0*tmp7 + (1.0/8.0)*a_0*c*lambda_1s*p_bar_h*rho*s_Omega*tmp0*tmp7 + (1.0/16.0)*a_0*c*lambda_1s*rho*theta_1s*tmp0*tmp7 - beta_0*tmp68 - (beta_0_p*beta_0_p)*tmp35 - beta_0_p*tmp6 + (1.0/2.0)*beta_1c*p_bar_h_p*s_Omega + beta_1c*q_bar_h - beta_1c*tmp27*tmp58 - beta_1c*tmp47 - (beta_1c_p*beta_1c_p)*tmp38 + beta_1c_p*p_bar_h*s_Omega - beta_1c_p*tmp54*tmp55 + beta_1s*p_bar_h*s_Omega - 1.0/2.0*beta_1s*q_bar_h_p - beta_1s*theta_1c*tmp50 - beta_1s*tmp23*tmp27*tmp38 - beta_1s*tmp43 - beta_1s*tmp56 - (beta_1s_p*beta_1s_p)*tmp38 - beta_1s_p*lambda_1s*tmp35 - beta_1s_p*q_bar_h + (1.0/8.0)*c*rho*tmp0*tmp24*tmp31*tmp7 + (1.0/8.0)*c*rho*tmp0*tmp26*tmp31*tmp7 + (1.0/8.0)*c*rho*tmp0*tmp31*tmp7 - (lambda_0*lambda_0)*tmp33 - lambda_0*tmp12*tmp40 - (lambda_1c*lambda_1c)*tmp38 - lambda_1c*tmp43 - lambda_1c*tmp44 - lambda_1c*tmp56 - (lambda_1s*lambda_1s)*tmp38 - (mu_z*mu_z)*tmp33 - mu_z*tmp45 - mu_z*tmp61 - mu_z*tmp64 - mu_z*tmp65 - (p_bar_h*p_bar_h)*tmp38 - (q_bar_h*q_bar_h)*tmp38 - q_bar_h*tmp48 - r_bar_h_p*s_Omega - tmp24*tmp36*tmp51 - tmp24*tmp39*tmp49 - tmp24*tmp46 - tmp26*tmp39*tmp51 - tmp26*tmp46 - tmp30*tmp47 - tmp30*tmp60 - tmp36*tmp38 - tmp36*tmp50 - tmp38*tmp39 - tmp4 - tmp41*tmp42 - tmp5 - tmp50*tmp62 - tmp52*tmp53 - tmp52*tmp59 - tmp57*tmp58 - tmp69*tmp70 - tmp69*tmp71 - tmp70*tmp72 - tmp71*tmp72
    forcing[1] = -beta_0*mu_x*tmp12*tmp40 + beta_0*p_bar_h_p*s_Omega + beta_0_p*theta_1c*tmp35 + beta_0_p*tmp27*tmp45 + beta_1c*theta_1c*tmp94 + beta_1c*tmp111*tmp94 - beta_1c*tmp55*tmp91 - beta_1c*tmp73 + beta_1c_p*tmp107 + beta_1c_p*tmp114 - beta_1c_p*tmp6 - beta_1c_p*tmp75 - beta_1c_p*tmp78 + beta_1c_p*tmp82 + beta_1c_p*tmp85 + beta_1s*tmp30*tmp94 - beta_1s*tmp6 - beta_1s*tmp66*tmp76 - beta_1s*tmp75 - beta_1s*tmp78 + beta_1s*tmp82 + beta_1s*tmp85 - beta_1s*tmp95 + beta_1s_p*tmp113 + beta_1s_p*tmp115*tmp98 + c*tmp27*tmp31*tmp40 + lambda_1c*tmp107 + lambda_1c*tmp114 - lambda_1c*tmp33*tmp52 + lambda_1c*tmp65 - lambda_1c*tmp75 - lambda_1c*tmp78 + lambda_1c*tmp80 + lambda_1c*tmp82 + lambda_1c*tmp85 + lambda_1s*tmp109 + lambda_1s*tmp113 + lambda_1s*tmp115*tmp98 - q_bar_h*tmp29*tmp35 + q_bar_h*tmp75 + q_bar_h*tmp78 - q_bar_h*tmp80 + theta_0*tmp43 + theta_1c*tmp21*tmp98 - theta_1c*tmp79 + theta_1c*tmp83 - theta_1s*tmp101 - tmp100*tmp23 + tmp102*tmp90 + tmp103*tmp89 + tmp104*tmp105 + (1.0/12.0)*tmp105*tmp29 + tmp106*tmp97 + tmp106*tmp99 - tmp109*tmp30 - tmp110*tmp27*tmp33 - tmp111*tmp79 + tmp111*tmp83 + tmp112*tmp53 + tmp112*tmp59 + tmp116*tmp117 + tmp29*tmp43 + tmp30*tmp73 - tmp36*tmp67 + tmp39*tmp67 - tmp4*tmp90 + tmp45*tmp89 + tmp47*tmp88 - tmp47*tmp92 - tmp5*tmp94 + tmp55*tmp86 - tmp57*tmp93 - tmp60*tmp92 - tmp62*tmp67 + tmp64*tmp89 + tmp65*tmp89 - 1.0/2.0*tmp74*tmp89 - tmp76*tmp77 - tmp76*tmp81 + tmp84 - 3.0/8.0*tmp87*tmp88 - tmp96*tmp97 - tmp96*tmp99
    forcing[2] = (1.0/3.0)*a_0*beta_0*beta_0_p*c*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/4.0)*a_0*beta_0*beta_1c*c*mu_x*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/2.0)*a_0*beta_0*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/16.0)*a_0*beta_0*c*rho*theta_1c*tmp0*tmp24*tmp7 + (1.0/4.0)*a_0*beta_0_p*beta_1c*c*rho*tmp0*tmp7 + (1.0/6.0)*a_0*beta_0_p*c*mu_x*rho*theta_0*tmp0*tmp7 + (1.0/8.0)*a_0*beta_0_p*c*mu_x*rho*theta_tw*tmp0*tmp7 + (1.0/4.0)*a_0*beta_0_p*c*p_bar_h*rho*s_Omega*tmp0*tmp7 + (1.0/8.0)*a_0*beta_0_p*c*rho*theta_1s*tmp0*tmp7 + (1.0/12.0)*a_0*beta_1c*beta_1c_p*c*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/3.0)*a_0*beta_1c*c*lambda_0*rho*tmp0*tmp7 + (1.0/12.0)*a_0*beta_1c*c*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/12.0)*a_0*beta_1c*c*mu_x*p_bar_h*rho*s_Omega*tmp0*tmp7 + (1.0/16.0)*a_0*beta_1c*c*rho*theta_0*tmp0*tmp24*tmp7 + (1.0/24.0)*a_0*beta_1c*c*rho*theta_tw*tmp0*tmp24*tmp7 + (1.0/24.0)*a_0*beta_1c_p*c*mu_x*rho*theta_1c*tmp0*tmp7 + (1.0/24.0)*a_0*beta_1c_p*c*mu_y*rho*s_Omega*theta_1s*tmp0*tmp7 + (1.0/4.0)*a_0*beta_1s*beta_1s_p*c*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/4.0)*a_0*beta_1s*c*lambda_1s*mu_y*rho*s_Omega*tmp0*tmp7 + (1.0/12.0)*a_0*beta_1s*c*mu_x*q_bar_h*rho*tmp0*tmp7 + (1.0/12.0)*a_0*beta_1s*c*mu_x*rho*theta_1c*tmp0*tmp7 + (1.0/8.0)*a_0*beta_1s_p*c*mu_x*rho*theta_1s*tmp0*tmp7 + (1.0/24.0)*a_0*beta_1s_p*c*mu_y*rho*s_Omega*theta_1c*tmp0*tmp7 + (1.0/3.0)*a_0*beta_1s_p*c*mu_z*rho*tmp0*tmp7 + (1.0/8.0)*a_0*beta_1s_p*c*rho*theta_0*tmp0*tmp7 + (1.0/10.0)*a_0*beta_1s_p*c*rho*theta_tw*tmp0*tmp7 + (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*theta_0*tmp0*tmp7 + (1.0/6.0)*a_0*c*lambda_0*mu_x*rho*theta_tw*tmp0*tmp7 + (1.0/3.0)*a_0*c*lambda_0*p_bar_h*rho*s_Omega*tmp0*tmp7 + (1.0/6.0)*a_0*c*lambda_0*rho*theta_1s*tmp0*tmp7 + (1.0/24.0)*a_0*c*lambda_1c*mu_x*rho*theta_1c*tmp0*tmp7 + (1.0/24.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*theta_1s*tmp0*tmp7 + (1.0/8.0)*a_0*c*lambda_1s*mu_x*rho*theta_1s*tmp0*tmp7 + (1.0/24.0)*a_0*c*lambda_1s*mu_y*rho*s_Omega*theta_1c*tmp0*tmp7 + (1.0/3.0)*a_0*c*lambda_1s*mu_z*rho*tmp0*tmp7 + (1.0/8.0)*a_0*c*lambda_1s*rho*theta_0*tmp0*tmp7 + (1.0/10.0)*a_0*c*lambda_1s*rho*theta_tw*tmp0*tmp7 + (1.0/12.0)*a_0*c*mu_x*rho*tmp0*tmp36*tmp7 + 2.0*beta_0*beta_1c - beta_0*q_bar_h_p - beta_1c*tmp26*tmp97 - beta_1c*tmp82 - beta_1c*tmp85 - beta_1c*tmp95 - beta_1c_p*tmp118 - beta_1s*tmp68 - beta_1s*tmp73 - beta_1s_p*tmp6 - beta_1s_p*tmp75 - beta_1s_p*tmp78 + (1.0/3.0)*c*mu_x*rho*tmp0*tmp31*tmp7 - lambda_1c*tmp118 - lambda_1s*tmp75 - lambda_1s*tmp78 - mu_x*theta_tw*tmp79 - mu_x*tmp108*tmp76 - q_bar_h*tmp73 - theta_1c*tmp101 - theta_1s*tmp79 - 1.0/24.0*theta_tw*tmp26*tmp87 - tmp100*tmp115 - tmp102*tmp67 - tmp103*tmp119 - tmp104*tmp87 - 3.0/8.0*tmp105*tmp92 - tmp110*tmp90 - tmp111*tmp118 - tmp116 - tmp117*tmp84 - tmp119*tmp45 - tmp119*tmp61 - tmp21*tmp93 - tmp27*tmp37*tmp86 - tmp27*tmp87*tmp91 - tmp29*tmp93 - tmp30*tmp61 - tmp30*tmp80 - tmp30*tmp82 - tmp30*tmp85 - tmp39*tmp94 - tmp44*tmp88 - tmp48*tmp92 - tmp57*tmp63


@njit(cache=True, fastmath=True)
def lag_hub_torque(rotor_in, params, out):
    """Torque the lag springs and dampers transmit to the blades (drive torque).

    Reference: Padfield Sec. 3.2.1 (flap plus lag option; centre-spring lag, Sec. 3A.4 kinematics)

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [20] Omega [rad/s]: rotor angular speed
            [23] zeta_0 [rad]: multiblade collective lag
            [26] zeta_0_p [1]: d zeta_0 / d psi
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [9] N_b [1]: number of main-rotor blades
            [111] K_zeta [N*m/rad]: centre-spring lag stiffness per blade
            [112] C_zeta [N*m*s/rad]: viscous lag damper per blade, about the shaft
        out: (1,) float64, written: (Q_zeta,) [N m], the sense of C_Q

    Operations after cse: 6
    """
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    zeta_0 = rotor_in[23]  # collective_lag [rad]
    zeta_0_p = rotor_in[26]  # collective_lag_rate [1]
    N_b = params[9]  # blade_count [1]
    K_zeta = params[111]  # lag_stiffness [N*m/rad]
    C_zeta = params[112]  # lag_damping [N*m*s/rad]
    out[0] = C_zeta*N_b*Omega*zeta_0_p + K_zeta*N_b*zeta_0
