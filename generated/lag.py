# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module lag)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.1: lead-lag in multiblade coordinates (the Level 1 option of flap plus lag),
centre-spring model."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'lag_groups': 6,
    'lag_equations': 1902,
    'lag_hub_torque': 6,
}


@njit(cache=True, fastmath=True)
def lag_groups(rotor_in, params, out):
    """Lag frequency ratio squared and lag damping over I_beta Omega.

    Reference: Padfield Sec. 3.2.1 (flap plus lag option; centre-spring lag, Sec. 3A.4 kinematics)

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [20] Omega [rad/s]: rotor angular speed
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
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
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
            [111] K_zeta [N*m/rad]: centre-spring lag stiffness per blade
            [112] C_zeta [N*m*s/rad]: viscous lag damper per blade, about the shaft
        damping: (3, 3) float64, written: C
        stiffness: (3, 3) float64, written: K
        forcing: (3,) float64, written: f

    Operations after cse: 1902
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
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    K_zeta = params[111]  # lag_stiffness [N*m/rad]
    C_zeta = params[112]  # lag_damping [N*m*s/rad]
    tmp0 = 1.0/(I_beta)
    tmp1 = C_zeta*tmp0/Omega + Omega_p
    tmp2 = 1.0/(Omega*Omega)
    tmp3 = K_zeta*tmp0*tmp2 - 1.0
    tmp4 = beta_1c*q_bar_h
    tmp5 = beta_1c*beta_1c_p
    tmp6 = beta_1s*beta_1s_p
    tmp7 = 2.0*beta_0
    tmp8 = p_bar_h*s_Omega
    tmp9 = beta_1s*tmp8
    tmp10 = p_bar_h_p*s_Omega
    tmp11 = 1.0/(math.pi)
    tmp12 = 1.0/(R)
    tmp13 = N_b*tmp11
    tmp14 = tmp12*tmp13
    tmp15 = a_0*c
    tmp16 = (1.0/4.0)*tmp15
    tmp17 = lambda_0*tmp16
    tmp18 = (1.0/6.0)*tmp15
    tmp19 = (R*R)
    tmp20 = 1.0/(tmp19)
    tmp21 = (R*R*R)
    tmp22 = 1.0/(tmp21)
    tmp23 = (e*e)
    tmp24 = (mu_x*mu_x)
    tmp25 = (mu_y*mu_y)
    tmp26 = mu_z*tmp16
    tmp27 = tmp13*tmp22*tmp23
    tmp28 = theta_0*tmp18
    tmp29 = (R*R*R*R)
    tmp30 = (e*e*e)
    tmp31 = tmp13*tmp30/tmp29
    tmp32 = (1.0/8.0)*c
    tmp33 = a_0*tmp14*tmp32
    tmp34 = beta_1s_p*mu_x
    tmp35 = lambda_1s*mu_x
    tmp36 = a_0*theta_tw
    tmp37 = tmp32*tmp36
    tmp38 = (1.0/12.0)*tmp15
    tmp39 = e*tmp13*tmp16*tmp20
    tmp40 = beta_1c*mu_x
    tmp41 = theta_0*tmp39
    tmp42 = mu_x*theta_1s
    tmp43 = tmp16*tmp27
    tmp44 = mu_y*s_Omega
    tmp45 = tmp33*tmp44
    tmp46 = a_0*tmp32
    tmp47 = tmp27*tmp46
    tmp48 = tmp27*tmp37
    tmp49 = beta_1s*tmp44
    tmp50 = theta_1c*tmp44
    tmp51 = tmp44*tmp47
    tmp52 = mu_x*tmp8
    tmp53 = delta_0 + delta_2*(((1.0/4.0)*N_b*a_0*beta_0_p*c*e*tmp11*tmp20 + (1.0/4.0)*N_b*a_0*beta_1c*c*mu_x*tmp11*tmp22*tmp23 + (1.0/4.0)*N_b*a_0*beta_1c_p*c*e*mu_y*s_Omega*tmp11*tmp20 + (1.0/4.0)*N_b*a_0*beta_1s*c*e*mu_y*s_Omega*tmp11*tmp20 + (1.0/4.0)*N_b*a_0*beta_1s_p*c*e*mu_x*tmp11*tmp20 + (1.0/4.0)*N_b*a_0*c*lambda_0*tmp11*tmp22*tmp23 + (1.0/8.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*tmp11*tmp22*tmp23 + (1.0/8.0)*N_b*a_0*c*lambda_1s*mu_x*tmp11*tmp22*tmp23 + (1.0/8.0)*N_b*a_0*c*mu_x*p_bar_h*s_Omega*tmp11*tmp12 + (1.0/4.0)*N_b*a_0*c*mu_x*theta_1s*tmp11*tmp12 + (1.0/8.0)*N_b*a_0*c*mu_y*q_bar_h*s_Omega*tmp11*tmp12 + (1.0/4.0)*N_b*a_0*c*mu_y*s_Omega*theta_1c*tmp11*tmp12 + (1.0/4.0)*N_b*a_0*c*mu_z*tmp11*tmp12 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp11*tmp12*tmp24 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp11*tmp12*tmp25 + (1.0/6.0)*N_b*a_0*c*theta_0*tmp11*tmp12 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp11*tmp12*tmp24 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp11*tmp12*tmp25 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp11*tmp12 - beta_0_p*tmp14*tmp18 - beta_0_p*tmp31*tmp38 - beta_1c_p*tmp45 - beta_1c_p*tmp51 - lambda_1c*tmp45 - q_bar_h*tmp51 - tmp14*tmp17 - tmp24*tmp41 - tmp24*tmp48 - tmp25*tmp41 - tmp25*tmp48 - tmp26*tmp27 - tmp28*tmp31 - tmp33*tmp34 - tmp33*tmp35 - tmp34*tmp47 - tmp39*tmp40 - tmp42*tmp43 - tmp43*tmp49 - tmp43*tmp50 - tmp47*tmp52 - (e*e*e*e)*tmp13*tmp37/R**5.0)*((1.0/4.0)*N_b*a_0*beta_0_p*c*e*tmp11*tmp20 + (1.0/4.0)*N_b*a_0*beta_1c*c*mu_x*tmp11*tmp22*tmp23 + (1.0/4.0)*N_b*a_0*beta_1c_p*c*e*mu_y*s_Omega*tmp11*tmp20 + (1.0/4.0)*N_b*a_0*beta_1s*c*e*mu_y*s_Omega*tmp11*tmp20 + (1.0/4.0)*N_b*a_0*beta_1s_p*c*e*mu_x*tmp11*tmp20 + (1.0/4.0)*N_b*a_0*c*lambda_0*tmp11*tmp22*tmp23 + (1.0/8.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*tmp11*tmp22*tmp23 + (1.0/8.0)*N_b*a_0*c*lambda_1s*mu_x*tmp11*tmp22*tmp23 + (1.0/8.0)*N_b*a_0*c*mu_x*p_bar_h*s_Omega*tmp11*tmp12 + (1.0/4.0)*N_b*a_0*c*mu_x*theta_1s*tmp11*tmp12 + (1.0/8.0)*N_b*a_0*c*mu_y*q_bar_h*s_Omega*tmp11*tmp12 + (1.0/4.0)*N_b*a_0*c*mu_y*s_Omega*theta_1c*tmp11*tmp12 + (1.0/4.0)*N_b*a_0*c*mu_z*tmp11*tmp12 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp11*tmp12*tmp24 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp11*tmp12*tmp25 + (1.0/6.0)*N_b*a_0*c*theta_0*tmp11*tmp12 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp11*tmp12*tmp24 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp11*tmp12*tmp25 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp11*tmp12 - beta_0_p*tmp14*tmp18 - beta_0_p*tmp31*tmp38 - beta_1c_p*tmp45 - beta_1c_p*tmp51 - lambda_1c*tmp45 - q_bar_h*tmp51 - tmp14*tmp17 - tmp24*tmp41 - tmp24*tmp48 - tmp25*tmp41 - tmp25*tmp48 - tmp26*tmp27 - tmp28*tmp31 - tmp33*tmp34 - tmp33*tmp35 - tmp34*tmp47 - tmp39*tmp40 - tmp42*tmp43 - tmp43*tmp49 - tmp43*tmp50 - tmp47*tmp52 - (e*e*e*e)*tmp13*tmp37/R**5.0))
    tmp54 = rho*tmp0
    tmp55 = tmp29*tmp54
    tmp56 = tmp32*tmp55
    tmp57 = tmp53*tmp56
    tmp58 = tmp16*tmp55
    tmp59 = a_0*tmp56
    tmp60 = (beta_1c*beta_1c)
    tmp61 = tmp15*tmp55
    tmp62 = (1.0/16.0)*tmp61
    tmp63 = (beta_1s*beta_1s)
    tmp64 = (lambda_1c*lambda_1c)
    tmp65 = (lambda_1s*lambda_1s)
    tmp66 = (p_bar_h*p_bar_h)
    tmp67 = (q_bar_h*q_bar_h)
    tmp68 = c*tmp53*tmp54
    tmp69 = e*tmp21
    tmp70 = (1.0/3.0)*tmp69
    tmp71 = tmp19*tmp23
    tmp72 = lambda_0*tmp61
    tmp73 = (1.0/2.0)*mu_z
    tmp74 = (3.0/32.0)*tmp61
    tmp75 = (1.0/3.0)*beta_0_p
    tmp76 = tmp54*tmp64
    tmp77 = tmp18*tmp69
    tmp78 = tmp54*tmp77
    tmp79 = tmp28*tmp55
    tmp80 = beta_1c_p*tmp59
    tmp81 = beta_1s*tmp59
    tmp82 = beta_1s_p*tmp59
    tmp83 = tmp36*tmp56
    tmp84 = tmp46*tmp71
    tmp85 = tmp54*tmp84
    tmp86 = (beta_0*beta_0)*tmp59
    tmp87 = theta_1s*tmp62
    tmp88 = theta_1c*tmp62
    tmp89 = (1.0/32.0)*tmp61
    tmp90 = tmp25*tmp89
    tmp91 = tmp24*tmp89
    tmp92 = mu_z*tmp61
    tmp93 = theta_0*tmp59
    tmp94 = beta_1c*tmp59
    tmp95 = lambda_1c*q_bar_h
    tmp96 = beta_0_p*theta_tw
    tmp97 = (1.0/10.0)*tmp61
    tmp98 = theta_tw*tmp54
    tmp99 = tmp15*tmp70
    tmp100 = tmp98*tmp99
    tmp101 = mu_x*tmp55
    tmp102 = beta_1c*tmp101
    tmp103 = tmp54*tmp69
    tmp104 = theta_0*tmp26
    tmp105 = tmp71*tmp98
    tmp106 = beta_0*tmp101
    tmp107 = beta_1c_p*tmp18
    tmp108 = tmp106*tmp18
    tmp109 = mu_y*p_bar_h
    tmp110 = tmp18*tmp55
    tmp111 = beta_0*tmp110
    tmp112 = tmp102*tmp18
    tmp113 = lambda_1c*tmp78
    tmp114 = lambda_1s*tmp78
    tmp115 = q_bar_h*theta_1c
    tmp116 = tmp42*tmp59
    tmp117 = beta_1c*theta_1s
    tmp118 = tmp103*tmp38
    tmp119 = beta_1s*theta_1c
    tmp120 = tmp54*tmp95
    tmp121 = tmp69*tmp98
    tmp122 = tmp103*tmp17
    tmp123 = tmp16*tmp71
    tmp124 = tmp103*tmp28
    tmp125 = tmp54*tmp71
    tmp126 = q_bar_h*tmp78
    tmp127 = lambda_1s*tmp8
    tmp128 = theta_1s*tmp85
    tmp129 = (1.0/12.0)*tmp61
    tmp130 = mu_x*tmp129
    tmp131 = theta_1c*tmp130
    tmp132 = tmp129*tmp42
    tmp133 = beta_1s_p*theta_1s
    tmp134 = theta_0*tmp129
    tmp135 = theta_tw*tmp62
    tmp136 = beta_0*mu_x
    tmp137 = tmp103*tmp16
    tmp138 = tmp136*tmp137
    tmp139 = beta_0*tmp137
    tmp140 = tmp44*tmp55
    tmp141 = beta_1s*tmp140
    tmp142 = tmp111*tmp44
    tmp143 = tmp78*tmp8
    tmp144 = mu_z*theta_1c
    tmp145 = tmp129*tmp44
    tmp146 = theta_1s*tmp145
    tmp147 = theta_0*tmp8
    tmp148 = q_bar_h*tmp44
    tmp149 = tmp54*tmp99
    tmp150 = q_bar_h*tmp16
    tmp151 = tmp103*tmp136
    tmp152 = tmp123*tmp54
    tmp153 = tmp110*tmp49
    tmp154 = theta_tw*tmp78
    tmp155 = tmp103*tmp40
    tmp156 = theta_0*tmp46
    tmp157 = tmp125*tmp37
    tmp158 = tmp103*tmp35
    tmp159 = tmp50*tmp59
    tmp160 = tmp129*tmp50
    tmp161 = tmp121*tmp38
    tmp162 = beta_1c_p*tmp44
    tmp163 = lambda_1c*tmp44
    tmp164 = theta_tw*tmp44
    tmp165 = tmp103*tmp46
    tmp166 = beta_0*tmp44
    tmp167 = tmp103*tmp156
    tmp168 = q_bar_h*theta_0
    tmp169 = tmp165*tmp44
    tmp170 = lambda_1s*tmp44
    tmp171 = tmp40*tmp44
    tmp172 = lambda_1c*theta_0
    tmp173 = 2.0*beta_0_p
    tmp174 = (1.0/3.0)*tmp72
    tmp175 = (1.0/3.0)*tmp92
    tmp176 = beta_0_p*tmp58
    tmp177 = theta_tw*tmp97
    tmp178 = lambda_0*tmp110
    tmp179 = theta_0*tmp81
    tmp180 = beta_0*tmp61
    tmp181 = mu_x*tmp180
    tmp182 = q_bar_h*tmp15
    tmp183 = (1.0/2.0)*tmp69
    tmp184 = lambda_0*tmp183*tmp54
    tmp185 = lambda_1c*tmp15
    tmp186 = tmp103*tmp73
    tmp187 = (1.0/2.0)*tmp105
    tmp188 = (3.0/8.0)*tmp180
    tmp189 = (3.0/8.0)*tmp121
    tmp190 = beta_0_p*tmp149
    tmp191 = R*tmp30*tmp98
    tmp192 = mu_x*tmp58
    tmp193 = tmp103*tmp26
    tmp194 = beta_0*tmp25
    tmp195 = beta_1c*tmp129
    tmp196 = beta_1s*tmp35
    tmp197 = beta_1s*tmp25
    tmp198 = theta_0*tmp62
    tmp199 = (1.0/24.0)*tmp61
    tmp200 = theta_tw*tmp199
    tmp201 = tmp199*tmp42
    tmp202 = tmp109*tmp199
    tmp203 = tmp16*tmp191
    tmp204 = tmp121*tmp16
    tmp205 = tmp105*tmp18
    tmp206 = beta_0*tmp24
    tmp207 = beta_1s*tmp24
    tmp208 = theta_1c*tmp199
    tmp209 = mu_z*tmp110
    tmp210 = beta_1c*tmp165
    tmp211 = beta_1s*tmp145
    tmp212 = (1.0/16.0)*tmp15
    tmp213 = tmp121*tmp212
    tmp214 = tmp103*tmp42
    tmp215 = (1.0/16.0)*tmp214
    tmp216 = tmp103*tmp212
    tmp217 = tmp109*tmp216
    tmp218 = tmp105*tmp16
    tmp219 = tmp44*tmp79
    tmp220 = tmp195*tmp44
    tmp221 = tmp199*tmp44
    tmp222 = tmp103*tmp15
    tmp223 = (3.0/8.0)*tmp222
    tmp224 = (3.0/16.0)*tmp15
    tmp225 = tmp103*tmp182
    tmp226 = (3.0/16.0)*tmp50
    tmp227 = tmp121*tmp44
    tmp228 = tmp216*tmp50
    tmp229 = beta_1c*tmp93
    tmp230 = mu_x*tmp44
    tmp231 = lambda_1c*tmp165
    tmp232 = lambda_1s*tmp15
    tmp233 = (1.0/16.0)*theta_1s*tmp44
    tmp234 = beta_1s*tmp109
    tmp235 = beta_1s*tmp130
    tmp236 = beta_1c*tmp25
    tmp237 = tmp15*tmp8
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
    forcing[0] = Omega_p + beta_0*tmp131 - beta_0*tmp146 - (beta_0_p*beta_0_p)*tmp59 - beta_0_p*tmp112 + beta_0_p*tmp121*tmp16 + beta_0_p*tmp124 + beta_0_p*tmp132 + beta_0_p*tmp153 + beta_0_p*tmp160 - beta_0_p*tmp7 + beta_0_p*tmp93 + (1.0/2.0)*beta_1c*tmp10 + beta_1c*tmp114 - beta_1c*tmp142 - beta_1c*tmp143 + beta_1c*tmp82 - beta_1c*tmp87 - (beta_1c_p*beta_1c_p)*tmp62 + beta_1c_p*theta_1c*tmp118 - beta_1c_p*tmp113 + beta_1c_p*tmp126 + beta_1c_p*tmp8 + beta_1c_p*tmp88 - 1.0/2.0*beta_1s*q_bar_h_p - beta_1s*tmp108 - beta_1s*tmp113 + beta_1s*tmp126 - beta_1s*tmp80 + beta_1s*tmp88 - (beta_1s_p*beta_1s_p)*tmp62 - beta_1s_p*q_bar_h - beta_1s_p*tmp114 + beta_1s_p*tmp142 + beta_1s_p*tmp143 + beta_1s_p*tmp87 - (lambda_0*lambda_0)*tmp58 + lambda_0*tmp100 + lambda_0*tmp116 + lambda_0*tmp159 + lambda_0*tmp79 + lambda_0*tmp83 + lambda_1c*theta_1c*tmp85 - lambda_1c*tmp108 - lambda_1c*tmp138 - lambda_1c*tmp80 - lambda_1c*tmp81 + lambda_1c*tmp88 + lambda_1s*tmp128 + lambda_1s*tmp142 - lambda_1s*tmp82 + lambda_1s*tmp87 + lambda_1s*tmp94 - (mu_z*mu_z)*tmp58 - mu_z*tmp100 - mu_z*tmp116 - mu_z*tmp79 - mu_z*tmp83 + q_bar_h*tmp108 + q_bar_h*tmp80 + q_bar_h*tmp81 - q_bar_h*tmp88 - r_bar_h_p*s_Omega + theta_0*tmp122 + theta_1c*tmp113 + theta_1c*tmp151*tmp46 + theta_1s*tmp114 - theta_1s*tmp143 - theta_1s*tmp165*tmp166 - tmp102*tmp17 + tmp102*tmp26 - tmp103*tmp104 + tmp105*tmp17 - tmp105*tmp26 - tmp106*tmp107 - tmp109*tmp111 - tmp109*tmp139 + tmp113*tmp164 - tmp115*tmp78 - tmp115*tmp85 - tmp117*tmp118 - tmp117*tmp90 + tmp117*tmp91 + tmp118*tmp119 + tmp118*tmp133 - tmp119*tmp90 + tmp119*tmp91 + tmp120*tmp123 + tmp120*tmp99 + tmp125*tmp18*tmp96 - tmp126*tmp164 + tmp127*tmp149 + tmp127*tmp152 + tmp127*tmp59 - tmp128*tmp8 - tmp130*tmp147 - tmp134*tmp148 + tmp134*tmp162 + tmp134*tmp163 + tmp134*tmp34 + tmp134*tmp35 - tmp135*tmp148 + tmp135*tmp162 + tmp135*tmp163 + tmp135*tmp34 + tmp135*tmp35 - tmp135*tmp52 + tmp139*tmp170 + tmp141*tmp17 - tmp141*tmp26 - tmp144*tmp44*tmp59 - tmp148*tmp157 + tmp150*tmp151 + tmp154*tmp35 - tmp154*tmp52 + tmp155*tmp156 + tmp156*tmp158 + tmp157*tmp163 + tmp157*tmp35 + tmp157*tmp40 - tmp157*tmp49 - tmp157*tmp52 + tmp161*tmp162 + tmp161*tmp34 + tmp161*tmp40 - tmp161*tmp49 - tmp167*tmp49 - tmp167*tmp52 - tmp168*tmp169 + tmp169*tmp172 + tmp171*tmp81 + tmp171*tmp88 + tmp24*tmp57 - tmp24*tmp60*tmp74 - tmp24*tmp86 + tmp25*tmp57 - tmp25*tmp63*tmp74 - tmp25*tmp86 + tmp4 - tmp42*tmp49*tmp62 - tmp5 + tmp57 + tmp59*tmp95 - tmp6 - tmp60*tmp62 - tmp60*tmp90 - tmp62*tmp63 - tmp62*tmp64 - tmp62*tmp65 - tmp62*tmp66 - tmp62*tmp67 - tmp63*tmp91 - tmp65*tmp78 - tmp65*tmp85 - tmp66*tmp78 - tmp66*tmp85 - tmp67*tmp78 - tmp67*tmp85 + tmp68*tmp70 + (1.0/4.0)*tmp68*tmp71 + tmp72*tmp73 - tmp72*tmp75 + tmp75*tmp92 - tmp76*tmp77 - tmp76*tmp84 + tmp8*tmp82 - tmp8*tmp87 - tmp8*tmp94 + tmp9 + tmp96*tmp97
    forcing[1] = beta_0*tmp10 + beta_0_p*theta_1c*tmp59 + beta_0_p*theta_1c*tmp78 + beta_0_p*tmp219 + beta_0_p*tmp44*tmp83 + beta_1c*tmp130*tmp164 + beta_1c*tmp131 - beta_1c*tmp173 - beta_1c*tmp188*tmp24 + beta_1c_p*tmp124 - beta_1c_p*tmp174 + beta_1c_p*tmp175 - beta_1c_p*tmp176 + beta_1c_p*tmp177 + beta_1c_p*tmp201 + beta_1c_p*tmp204 + beta_1c_p*tmp211 - beta_1c_p*tmp7 - beta_1s*tmp112 + beta_1s*tmp124 + beta_1s*tmp132 + beta_1s*tmp160 - beta_1s*tmp174 + beta_1s*tmp175 - beta_1s*tmp176 + beta_1s*tmp177 + beta_1s*tmp204 + beta_1s*tmp205 + beta_1s*tmp212*tmp214 - beta_1s*tmp228 - beta_1s*tmp7 + beta_1s_p*tmp220 + (1.0/3.0)*c*tmp140*tmp53 + lambda_1c*tmp159 - lambda_1c*tmp174 + lambda_1c*tmp175 - lambda_1c*tmp176 + lambda_1c*tmp177 - lambda_1c*tmp190 + lambda_1c*tmp201 + lambda_1c*tmp203 + lambda_1c*tmp211 - lambda_1c*tmp40*tmp58 + lambda_1c*tmp93 + lambda_1s*theta_1s*tmp221 + lambda_1s*tmp220 + mu_x*tmp165*tmp9 + mu_x*tmp223*tmp4 - q_bar_h*tmp159 - q_bar_h*tmp165*tmp49 + q_bar_h*tmp174 - q_bar_h*tmp175 + q_bar_h*tmp176 - q_bar_h*tmp177 + q_bar_h*tmp190 - q_bar_h*tmp201 - q_bar_h*tmp211 - q_bar_h*tmp93 + theta_0*tmp138 + theta_0*tmp140*tmp17 + theta_0*tmp80 + theta_1c*tmp122 + theta_1c*tmp155*tmp224 + theta_1c*tmp158*tmp212 + theta_1c*tmp178 - theta_1c*tmp193 - theta_1c*tmp216*tmp52 - theta_1s*tmp202 - theta_1s*tmp217 + tmp100*tmp136 + tmp103*tmp185*tmp226 + tmp103*tmp232*tmp233 - tmp104*tmp140 + tmp105*tmp107 + tmp106*tmp28 - tmp109*tmp195 - tmp109*tmp210 - tmp110*tmp144 - tmp117*tmp145 - tmp117*tmp216*tmp44 - tmp129*tmp196 - tmp130*tmp6 + tmp130*tmp9 + tmp133*tmp221 + tmp136*tmp159 + tmp136*tmp218 + tmp136*tmp49*tmp58 - 1.0/2.0*tmp136*tmp72 + tmp136*tmp83 - tmp145*tmp60 + tmp145*tmp63 - tmp149*tmp168 + tmp149*tmp172 - tmp150*tmp191 - tmp152*tmp168 + tmp152*tmp172 - 3.0/8.0*tmp155*tmp185 + tmp155*tmp37*tmp44 + tmp164*tmp178 - tmp164*tmp209 - tmp165*tmp196 + tmp17*tmp227 + tmp170*tmp210 + tmp173*tmp8 + tmp179 + tmp181*tmp73 - tmp181*tmp75 + tmp182*tmp184 - tmp182*tmp186 - tmp182*tmp187 - tmp182*tmp189 - tmp182*tmp215 + tmp183*tmp44*tmp68 - tmp184*tmp185 + tmp185*tmp186 + tmp185*tmp187 + tmp185*tmp189 + tmp185*tmp215 + tmp192*tmp4 - tmp192*tmp5 - tmp194*tmp87 - tmp194*tmp94 - tmp197*tmp198 - tmp197*tmp200 - tmp197*tmp213 + tmp198*tmp207 + tmp200*tmp207 + tmp206*tmp87 + tmp207*tmp213 + tmp208*tmp34 + tmp208*tmp35 - tmp208*tmp52 - tmp225*tmp226 - tmp227*tmp26 + tmp229*tmp230 + tmp231*tmp49 + tmp44*tmp78*tmp96 + tmp50*tmp80
    forcing[2] = (1.0/4.0)*R*a_0*c*lambda_1s*rho*theta_tw*tmp0*tmp30 + (1.0/3.0)*a_0*beta_0*beta_0_p*c*mu_y*rho*s_Omega*tmp0*tmp29 + (1.0/4.0)*a_0*beta_0*beta_1c*c*mu_x*mu_y*rho*s_Omega*tmp0*tmp29 + (1.0/2.0)*a_0*beta_0*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp29 + (1.0/16.0)*a_0*beta_0*c*rho*theta_1c*tmp0*tmp24*tmp29 + (1.0/4.0)*a_0*beta_0_p*beta_1c*c*rho*tmp0*tmp29 + (1.0/6.0)*a_0*beta_0_p*c*e*mu_x*rho*theta_tw*tmp0*tmp21 + (1.0/3.0)*a_0*beta_0_p*c*e*p_bar_h*rho*s_Omega*tmp0*tmp21 + (1.0/6.0)*a_0*beta_0_p*c*e*rho*theta_1s*tmp0*tmp21 + (1.0/6.0)*a_0*beta_0_p*c*mu_x*rho*theta_0*tmp0*tmp29 + (1.0/8.0)*a_0*beta_0_p*c*mu_x*rho*theta_tw*tmp0*tmp29 + (1.0/4.0)*a_0*beta_0_p*c*p_bar_h*rho*s_Omega*tmp0*tmp29 + (1.0/8.0)*a_0*beta_0_p*c*rho*theta_1s*tmp0*tmp29 + (1.0/12.0)*a_0*beta_1c*beta_1c_p*c*mu_y*rho*s_Omega*tmp0*tmp29 + (1.0/8.0)*a_0*beta_1c*c*e*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp21 + (1.0/8.0)*a_0*beta_1c*c*e*mu_x*p_bar_h*rho*s_Omega*tmp0*tmp21 + (1.0/16.0)*a_0*beta_1c*c*e*mu_x*rho*theta_1s*tmp0*tmp21 + (1.0/16.0)*a_0*beta_1c*c*e*rho*theta_tw*tmp0*tmp21*tmp24 + (1.0/3.0)*a_0*beta_1c*c*lambda_0*rho*tmp0*tmp29 + (1.0/12.0)*a_0*beta_1c*c*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp29 + (1.0/12.0)*a_0*beta_1c*c*mu_x*p_bar_h*rho*s_Omega*tmp0*tmp29 + (1.0/16.0)*a_0*beta_1c*c*rho*theta_0*tmp0*tmp24*tmp29 + (1.0/24.0)*a_0*beta_1c*c*rho*theta_tw*tmp0*tmp24*tmp29 + (1.0/24.0)*a_0*beta_1c_p*c*mu_x*rho*theta_1c*tmp0*tmp29 + (1.0/24.0)*a_0*beta_1c_p*c*mu_y*rho*s_Omega*theta_1s*tmp0*tmp29 + (1.0/4.0)*a_0*beta_1s*beta_1s_p*c*mu_y*rho*s_Omega*tmp0*tmp29 + (3.0/8.0)*a_0*beta_1s*c*e*lambda_1s*mu_y*rho*s_Omega*tmp0*tmp21 + (1.0/8.0)*a_0*beta_1s*c*e*mu_x*q_bar_h*rho*tmp0*tmp21 + (1.0/16.0)*a_0*beta_1s*c*e*mu_x*rho*theta_1c*tmp0*tmp21 + (1.0/4.0)*a_0*beta_1s*c*lambda_1s*mu_y*rho*s_Omega*tmp0*tmp29 + (1.0/12.0)*a_0*beta_1s*c*mu_x*q_bar_h*rho*tmp0*tmp29 + (1.0/12.0)*a_0*beta_1s*c*mu_x*rho*theta_1c*tmp0*tmp29 + (1.0/6.0)*a_0*beta_1s_p*c*e*rho*theta_0*tmp0*tmp21 + (1.0/4.0)*a_0*beta_1s_p*c*e*rho*theta_tw*tmp0*tmp21 + (1.0/8.0)*a_0*beta_1s_p*c*mu_x*rho*theta_1s*tmp0*tmp29 + (1.0/24.0)*a_0*beta_1s_p*c*mu_y*rho*s_Omega*theta_1c*tmp0*tmp29 + (1.0/3.0)*a_0*beta_1s_p*c*mu_z*rho*tmp0*tmp29 + (1.0/8.0)*a_0*beta_1s_p*c*rho*theta_0*tmp0*tmp29 + (1.0/6.0)*a_0*beta_1s_p*c*rho*theta_tw*tmp0*tmp19*tmp23 + (1.0/10.0)*a_0*beta_1s_p*c*rho*theta_tw*tmp0*tmp29 + (1.0/4.0)*a_0*c*e*lambda_0*mu_x*rho*theta_tw*tmp0*tmp21 + (1.0/2.0)*a_0*c*e*lambda_0*p_bar_h*rho*s_Omega*tmp0*tmp21 + (1.0/4.0)*a_0*c*e*lambda_0*rho*theta_1s*tmp0*tmp21 + (1.0/16.0)*a_0*c*e*lambda_1c*mu_x*rho*theta_1c*tmp0*tmp21 + (1.0/16.0)*a_0*c*e*lambda_1c*mu_y*rho*s_Omega*theta_1s*tmp0*tmp21 + (3.0/16.0)*a_0*c*e*lambda_1s*mu_x*rho*theta_1s*tmp0*tmp21 + (1.0/16.0)*a_0*c*e*lambda_1s*mu_y*rho*s_Omega*theta_1c*tmp0*tmp21 + (1.0/2.0)*a_0*c*e*lambda_1s*mu_z*rho*tmp0*tmp21 + (1.0/3.0)*a_0*c*e*lambda_1s*rho*theta_0*tmp0*tmp21 + (3.0/8.0)*a_0*c*e*lambda_1s*rho*theta_tw*tmp0*tmp21 + (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*theta_0*tmp0*tmp29 + (1.0/6.0)*a_0*c*lambda_0*mu_x*rho*theta_tw*tmp0*tmp29 + (1.0/3.0)*a_0*c*lambda_0*p_bar_h*rho*s_Omega*tmp0*tmp29 + (1.0/6.0)*a_0*c*lambda_0*rho*theta_1s*tmp0*tmp29 + (1.0/24.0)*a_0*c*lambda_1c*mu_x*rho*theta_1c*tmp0*tmp29 + (1.0/24.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*theta_1s*tmp0*tmp29 + (1.0/8.0)*a_0*c*lambda_1s*mu_x*rho*theta_1s*tmp0*tmp29 + (1.0/24.0)*a_0*c*lambda_1s*mu_y*rho*s_Omega*theta_1c*tmp0*tmp29 + (1.0/3.0)*a_0*c*lambda_1s*mu_z*rho*tmp0*tmp29 + (1.0/4.0)*a_0*c*lambda_1s*rho*theta_0*tmp0*tmp19*tmp23 + (1.0/8.0)*a_0*c*lambda_1s*rho*theta_0*tmp0*tmp29 + (1.0/2.0)*a_0*c*lambda_1s*rho*theta_tw*tmp0*tmp19*tmp23 + (1.0/10.0)*a_0*c*lambda_1s*rho*theta_tw*tmp0*tmp29 + (1.0/12.0)*a_0*c*mu_x*rho*tmp0*tmp29*tmp60 + 2.0*beta_0*beta_1c - beta_0*q_bar_h_p - beta_0*tmp219 - beta_1c*tmp124 - beta_1c*tmp132 - beta_1c*tmp153 - beta_1c*tmp158*tmp46 - beta_1c*tmp175 - beta_1c*tmp177 - beta_1c*tmp204 - beta_1c*tmp205 - beta_1c*tmp228 - beta_1c_p*tmp235 - beta_1s*mu_x*tmp231 - beta_1s*tmp146 - beta_1s*tmp173 - beta_1s_p*tmp174 - beta_1s_p*tmp176 - beta_1s_p*tmp7 + (1.0/2.0)*c*e*mu_x*rho*tmp0*tmp21*tmp53 + (1.0/3.0)*c*mu_x*rho*tmp0*tmp29*tmp53 - lambda_1c*tmp235 - lambda_1s*tmp174 - lambda_1s*tmp176 - lambda_1s*tmp190 - mu_x*tmp103*tmp37*tmp49 - mu_x*tmp115*tmp199 - mu_x*tmp115*tmp216 - mu_x*tmp121*tmp26 - mu_z*theta_tw*tmp101*tmp18 - q_bar_h*tmp173 - theta_0*tmp139*tmp44 - theta_1c*tmp202 - theta_1c*tmp217 - theta_1s*tmp148*tmp199 - theta_1s*tmp193 - theta_1s*tmp209 - 3.0/16.0*theta_1s*tmp222*tmp49 - tmp100*tmp166 - tmp101*tmp104 - tmp116*tmp166 - tmp116*tmp8 - tmp130*tmp63 - tmp145*tmp4 - tmp147*tmp149 - tmp147*tmp152 - tmp164*tmp235 - tmp166*tmp218 - tmp166*tmp83 - tmp169*tmp4 - tmp175*tmp8 - tmp177*tmp8 - tmp179*tmp230 - tmp180*tmp44*tmp73 - tmp184*tmp232 - tmp186*tmp237 - tmp187*tmp237 - tmp188*tmp197 - tmp189*tmp237 - tmp194*tmp88 - tmp195*tmp34 - tmp195*tmp35 - tmp195*tmp50 - tmp198*tmp236 - tmp200*tmp236 - tmp203*tmp8 - tmp206*tmp81 - tmp213*tmp236 - tmp214*tmp224*tmp8 - tmp223*tmp234 - tmp225*tmp233 - tmp229 - tmp234*tmp58 - tmp8*tmp93


@njit(cache=True, fastmath=True)
def lag_hub_torque(rotor_in, params, out):
    """Torque the lag springs and dampers transmit to the blades (drive torque).

    Reference: Padfield Sec. 3.2.1 (flap plus lag option; centre-spring lag, Sec. 3A.4 kinematics)

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [20] Omega [rad/s]: rotor angular speed
            [23] zeta_0 [rad]: multiblade collective lag
            [26] zeta_0_p [1]: d zeta_0 / d psi
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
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
