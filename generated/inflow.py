# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module inflow)
# Derivation sources sha256: b4d341583cefc732657ffa72db8a91dc2d3165f1e7152c2cfc373b4ac31e9d32
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.1: rotor inflow. The aerodynamic hub moments of the lift and the three-state
dynamic inflow of Pitt and Peters (Padfield's formulation) in hub axes; its quasi-steady solution
is the first-harmonic (static) inflow of the quasi-steady rotor."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "b4d341583cefc732657ffa72db8a91dc2d3165f1e7152c2cfc373b4ac31e9d32"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'aerodynamic_moments': 180,
    'inflow_rates': 798,
    'uniform_inflow_rate': 186,
    'quasi_steady_residual': 912,
}


@njit(cache=True, fastmath=True)
def aerodynamic_moments(rotor_in, params, out):
    """Hub roll and pitch moment coefficients of the lift (first order).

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
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (2,) float64, written: (C_L_aero about hub x, starboard down; C_M_aero about hub y, nose up), over rho (Omega R)^2 pi R^3

    Operations after cse: 180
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
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = 1.0/(math.pi)
    tmp1 = 1.0/(R)
    tmp2 = N_b*a_0*c*tmp0*tmp1
    tmp3 = (1.0/16.0)*tmp2
    tmp4 = s_Omega*tmp3
    tmp5 = theta_1s*tmp4
    tmp6 = (mu_x*mu_x)
    tmp7 = mu_x*s_Omega*tmp2
    tmp8 = (1.0/6.0)*theta_0
    tmp9 = (1.0/8.0)*tmp7
    tmp10 = mu_x*mu_y
    tmp11 = theta_1c*tmp3
    tmp12 = (mu_y*mu_y)*tmp2
    tmp13 = (1.0/32.0)*tmp12
    tmp14 = s_Omega*theta_1s
    tmp15 = tmp2*tmp6
    tmp16 = mu_y*s_Omega*tmp2
    tmp17 = (1.0/8.0)*tmp16
    out[0] = (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_x*s_Omega*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1c*c*s_Omega*tmp0*tmp1*tmp6 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*s_Omega*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_x*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*lambda_1s*s_Omega*tmp0*tmp1 - 1.0/12.0*beta_0*mu_y*tmp2 - beta_1c*s_Omega*tmp13 - beta_1c*tmp4 - beta_1s*tmp10*tmp3 - mu_z*tmp9 - p_bar_h*tmp3 - theta_tw*tmp9 - tmp10*tmp11 - tmp13*tmp14 - 3.0/32.0*tmp14*tmp15 - tmp5 - tmp7*tmp8
    out[1] = (1.0/12.0)*N_b*a_0*beta_0*c*mu_x*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_y*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c*c*mu_x*mu_y*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1s*c*tmp0*tmp1*tmp6 + (1.0/16.0)*N_b*a_0*beta_1s*c*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_y*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*lambda_1c*tmp0*tmp1 - 1.0/32.0*beta_1s*tmp12 - mu_z*tmp17 - q_bar_h*tmp3 - 3.0/32.0*theta_1c*tmp12 - 1.0/32.0*theta_1c*tmp15 - theta_tw*tmp17 - tmp10*tmp5 - tmp11 - tmp16*tmp8


@njit(cache=True, fastmath=True)
def inflow_rates(rotor_in, params, out, jacobian):
    """Three-state dynamic inflow, d/dpsi of (lambda_0, lambda_1s, lambda_1c), and its Jacobian.

    Reference: Padfield Sec. 3.2.1; Pitt & Peters (1981); Peters & HaQuang (1988); in hub axes, with ground effect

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
            [22] R_over_h [1]: rotor radius over hub height above ground; 0: none
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3,) float64, written: d/dpsi (lambda_0, lambda_1s, lambda_1c)
        jacobian: (3, 3) float64, written: d out / d (lambda_0, lambda_1s, lambda_1c)

    Operations after cse: 798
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
    R_over_h = rotor_in[22]  # radius_over_height [1]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = (mu_x*mu_x)
    tmp1 = (lambda_0*lambda_0)
    tmp2 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp3 = (mu_y*mu_y)
    tmp4 = tmp0 + tmp3
    tmp5 = tmp4/tmp2
    tmp6 = 1.0 - ((0.0) if (tmp5 <= 0.0) else (1.0) if (tmp5 >= 9.0/16.0) else ((256.0/27.0)*(tmp4*tmp4)/(tmp2*tmp2) - 8192.0/729.0*(tmp4*tmp4*tmp4)/(tmp2*tmp2*tmp2)))
    tmp7 = (tmp6*tmp6)
    tmp8 = tmp1 + 1.0/1000000000000000000000000.0
    tmp9 = 1.0/(tmp8)
    tmp10 = lambda_0*mu_z*tmp9
    tmp11 = (tmp10 <= 3.0/2.0)
    tmp12 = (tmp10 >= 2.0)
    tmp13 = 2.0*tmp10 - 3.0
    tmp14 = (tmp13*tmp13)
    tmp15 = 1.0 - ((0.0) if tmp11 else (1.0) if tmp12 else (-2.0*(tmp13*tmp13*tmp13) + 3.0*tmp14))
    tmp16 = (tmp15*tmp15)
    tmp17 = (tmp10 <= 3.0/20.0)
    tmp18 = (tmp10 >= 7.0/20.0)
    tmp19 = 5.0*tmp10 - 3.0/4.0
    tmp20 = (tmp19*tmp19)
    tmp21 = -2.0*(tmp19*tmp19*tmp19) + 3.0*tmp20
    tmp22 = ((0.0) if tmp17 else (1.0) if tmp18 else ((tmp21*tmp21)))
    tmp23 = tmp16*tmp22*tmp7
    tmp24 = lambda_0 - mu_z
    tmp25 = (tmp24*tmp24) + 1.0/1000000000000000000000000.0
    tmp26 = tmp1*tmp23 + tmp25
    tmp27 = math.sqrt(tmp26)
    tmp28 = tmp26 + tmp4
    tmp29 = math.sqrt(tmp28)
    tmp30 = tmp27 + tmp29
    tmp31 = 1.0/(tmp30*tmp30)
    tmp32 = tmp0*tmp31
    tmp33 = tmp3*tmp31
    tmp34 = tmp32 + tmp33
    tmp35 = tmp34 - 1.0
    tmp36 = 4096.0*tmp32
    tmp37 = (math.pi*math.pi)
    tmp38 = 225.0*tmp37
    tmp39 = tmp32*tmp38 - tmp36 + 4096.0
    tmp40 = 4096.0*tmp33
    tmp41 = tmp33*tmp38 - tmp40
    tmp42 = tmp39 + tmp41
    tmp43 = 1.0/(tmp42)
    tmp44 = math.sqrt(tmp25 + tmp4)
    tmp45 = (tmp10 <= 2.0)
    tmp46 = (tmp10 >= 3.0)
    tmp47 = tmp10 - 2.0
    tmp48 = (tmp47*tmp47)
    tmp49 = 1.0 - ((0.0) if tmp45 else (1.0) if tmp46 else (-2.0*(tmp47*tmp47*tmp47) + 3.0*tmp48))
    tmp50 = ((0.0) if tmp17 else (1.0) if tmp18 else (tmp21))
    tmp51 = tmp50*tmp6
    tmp52 = tmp49*tmp51
    tmp53 = 1.0 - tmp52
    tmp54 = tmp10 - 1.0
    tmp55 = (tmp10 < 1.0)
    tmp56 = ((2.0*(tmp54*tmp54)) if tmp55 else (0.0))
    tmp57 = 3.0*tmp10 + 1.0
    tmp58 = (tmp57*tmp57)
    tmp59 = tmp56 - 2.0/49.0*tmp58
    tmp60 = math.sqrt((tmp59*tmp59) + 1.0/2500.0)
    tmp61 = (1.0/2.0)*tmp56 + (1.0/49.0)*tmp58 + (1.0/2.0)*tmp60
    tmp62 = abs(lambda_0)
    tmp63 = (1.0/2.0)*tmp61*tmp62
    tmp64 = tmp44*tmp53 + tmp52*tmp63
    tmp65 = tmp43*tmp64
    tmp66 = 8192.0*tmp65
    tmp67 = tmp35*tmp66
    tmp68 = 1.0/(tmp30)
    tmp69 = 960.0*math.pi
    tmp70 = tmp68*tmp69
    tmp71 = mu_x*tmp70
    tmp72 = tmp65*tmp71
    tmp73 = 1.0/(math.pi)
    tmp74 = 1.0/(R)
    tmp75 = N_b*a_0*c*tmp73*tmp74
    tmp76 = (1.0/4.0)*tmp75
    tmp77 = (1.0/6.0)*tmp75
    tmp78 = theta_0*tmp77
    tmp79 = (1.0/8.0)*tmp75
    tmp80 = theta_tw*tmp79
    tmp81 = mu_y*s_Omega
    tmp82 = tmp70*tmp81
    tmp83 = tmp65*tmp82
    tmp84 = mu_x*tmp79
    tmp85 = mu_x*theta_1s
    tmp86 = theta_0*tmp76
    tmp87 = (lambda_0*lambda_0*lambda_0)
    tmp88 = 64.0*tmp0 + 64.0*tmp1 + 64.0*tmp3 + 1.0/15625000000000000000000.0
    tmp89 = (R_over_h*R_over_h)
    tmp90 = tmp75*tmp89
    tmp91 = tmp90/tmp88
    tmp92 = tmp79*tmp81
    tmp93 = theta_1c*tmp81
    tmp94 = p_bar_h*s_Omega
    tmp95 = 96.0*tmp0 + 96.0*tmp1 + 96.0*tmp3 + 3.0/31250000000000000000000.0
    tmp96 = 1.0/(tmp95)
    tmp97 = tmp1*tmp90
    tmp98 = tmp96*tmp97
    tmp99 = mu_z*tmp1
    tmp100 = 128.0*tmp0
    tmp101 = 128.0*tmp3
    tmp102 = 128.0*tmp1 + tmp100 + tmp101 + 1.0/7812500000000000000000.0
    tmp103 = 1.0/(tmp102)
    tmp104 = tmp103*tmp97
    tmp105 = theta_tw*tmp104
    tmp106 = mu_x*tmp104
    tmp107 = tmp1*tmp91
    tmp108 = theta_0*tmp107
    tmp109 = tmp104*tmp81
    tmp110 = (3.0/8.0)*math.pi
    tmp111 = tmp34 + 1.0
    tmp112 = 1.0/(tmp111)
    tmp113 = 1.0/(tmp29)
    tmp114 = tmp113*tmp27
    tmp115 = lambda_0*tmp114 + tmp29
    tmp116 = tmp39 + tmp40
    tmp117 = (1.0/16.0)*tmp75
    tmp118 = beta_1c*tmp117
    tmp119 = theta_1s*tmp117
    tmp120 = (1.0/32.0)*tmp3
    tmp121 = theta_1s*tmp75
    tmp122 = (1.0/12.0)*tmp75
    tmp123 = tmp122*tmp81
    tmp124 = 225.0*tmp37 - 8192.0
    tmp125 = beta_1s*tmp117
    tmp126 = mu_x*tmp81
    tmp127 = theta_1c*tmp117
    tmp128 = (45.0/16.0)*math.pi
    tmp129 = tmp36 + tmp41 + 4096.0
    tmp130 = tmp115*tmp43
    tmp131 = (1.0/2.0)*tmp112
    tmp132 = tmp130*tmp131
    tmp133 = tmp129*tmp132
    tmp134 = lambda_0*tmp43
    tmp135 = tmp134*tmp71
    tmp136 = theta_1c*tmp75
    tmp137 = beta_1s*tmp75
    tmp138 = (1.0/32.0)*tmp0
    tmp139 = lambda_1s*tmp132
    tmp140 = mu_x*tmp31
    tmp141 = tmp124*tmp81
    tmp142 = tmp140*tmp141
    tmp143 = tmp17 or tmp18
    tmp144 = tmp99/(tmp8*tmp8)
    tmp145 = 10.0*mu_z*tmp9 - 20.0*tmp144
    tmp146 = tmp20*(15.0*mu_z*tmp9 - 30.0*tmp144)
    tmp147 = tmp1*tmp7
    tmp148 = 6.0*mu_z*tmp9 - 12.0*tmp144
    tmp149 = lambda_0*tmp23 - tmp147*tmp15*tmp22*((0.0) if tmp11 or tmp12 else (3.0*tmp13*(4.0*mu_z*tmp9 - 8.0*tmp144) - 2.0*tmp14*tmp148)) + (1.0/2.0)*tmp147*tmp16*((0.0) if tmp143 else (tmp21*(6.0*tmp145*tmp19 - 4.0*tmp146))) + tmp24
    tmp150 = tmp149/tmp27
    tmp151 = tmp113*tmp149
    tmp152 = (-2.0*tmp150 - 2.0*tmp151)/(tmp30*tmp30*tmp30)
    tmp153 = tmp0*tmp152
    tmp154 = tmp152*tmp3
    tmp155 = tmp153 + tmp154
    tmp156 = tmp49*tmp6*((0.0) if tmp143 else (3.0*tmp145*tmp19 - 2.0*tmp146))
    tmp157 = 2.0*mu_z*tmp9 - 4.0*tmp144
    tmp158 = ((0.0) if tmp45 or tmp46 else (3.0*tmp157*tmp47 - 2.0*tmp48*(3.0*mu_z*tmp9 - 6.0*tmp144)))
    tmp159 = (1.0/2.0)*tmp52
    tmp160 = ((2.0*tmp157*tmp54) if tmp55 else (0.0))
    tmp161 = tmp148*tmp57
    tmp162 = tmp156*tmp63 - tmp158*tmp51*tmp63 + tmp159*tmp61*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp159*tmp62*((1.0/2.0)*tmp160 + (1.0/49.0)*tmp161 + (1.0/4.0)*tmp59*(2.0*tmp160 - 4.0/49.0*tmp161)/tmp60) + tmp24*tmp53/tmp44 + tmp44*(-tmp156 + tmp158*tmp50*tmp6)
    tmp163 = 8192.0*tmp35
    tmp164 = 4096.0*tmp153
    tmp165 = 4096.0*tmp154
    tmp166 = tmp153*tmp38
    tmp167 = tmp154*tmp38
    tmp168 = (tmp164 + tmp165 - tmp166 - tmp167)/(tmp42*tmp42)
    tmp169 = tmp168*tmp64
    tmp170 = lambda_1c*tmp71
    tmp171 = tmp162*tmp43
    tmp172 = lambda_1c*tmp140
    tmp173 = tmp69*(-tmp150 - tmp151)
    tmp174 = tmp173*tmp65
    tmp175 = lambda_1s*tmp82
    tmp176 = tmp90/(tmp88*tmp88)
    tmp177 = 128.0*tmp176
    tmp178 = tmp31*tmp81
    tmp179 = beta_0_p*tmp90
    tmp180 = 192.0*tmp87/(tmp95*tmp95)
    tmp181 = 2.0*lambda_0
    tmp182 = tmp181*tmp91
    tmp183 = tmp181*tmp90
    tmp184 = tmp103*tmp183
    tmp185 = theta_tw*tmp184
    tmp186 = tmp177*tmp87
    tmp187 = 256.0*tmp87*tmp90/(tmp102*tmp102)
    tmp188 = theta_tw*tmp187
    tmp189 = mu_x*tmp187
    tmp190 = theta_0*tmp182
    tmp191 = mu_x*tmp184
    tmp192 = theta_0*tmp176*tmp87
    tmp193 = tmp187*tmp81
    tmp194 = tmp184*tmp81
    tmp195 = lambda_1s*tmp116
    tmp196 = lambda_0*tmp113*tmp150 - lambda_0*tmp149*tmp27/tmp28**(3.0/2.0) + tmp114 + tmp151
    tmp197 = tmp131*tmp196*tmp43
    tmp198 = tmp115*tmp168
    tmp199 = tmp131*tmp198
    tmp200 = -1.0/2.0*tmp130*tmp155/(tmp111*tmp111)
    tmp201 = lambda_0*tmp198
    tmp202 = tmp115*tmp134*tmp173
    tmp203 = tmp141*tmp172
    tmp204 = lambda_1c*tmp132
    tmp205 = mu_x*tmp141*tmp152
    tmp206 = -45.0/32.0*math.pi*tmp112*tmp130*tmp142
    tmp207 = lambda_1c*tmp129
    tmp208 = lambda_1s*tmp142
    out[0] = tmp110*(-beta_0_p*tmp77 + beta_0_p*tmp98 + beta_1c_p*tmp109 - beta_1c_p*tmp92 + beta_1s_p*tmp106 - beta_1s_p*tmp84 + lambda_0*tmp67 - lambda_0*tmp76 + lambda_1c*tmp109 - lambda_1c*tmp72 - lambda_1c*tmp92 + lambda_1s*tmp106 + lambda_1s*tmp83 - lambda_1s*tmp84 + mu_z*tmp76 - q_bar_h*tmp109 + q_bar_h*tmp92 - theta_0*tmp98 - tmp0*tmp105 - tmp0*tmp108 + tmp0*tmp80 + tmp0*tmp86 - tmp105*tmp3 - tmp105 - tmp106*tmp94 - tmp107*tmp85 - tmp107*tmp93 - tmp108*tmp3 + tmp3*tmp80 + tmp3*tmp86 + tmp76*tmp85 + tmp76*tmp93 + tmp78 + tmp80 + tmp84*tmp94 + tmp87*tmp91 - tmp91*tmp99)
    out[1] = -tmp128*((1.0/12.0)*N_b*a_0*beta_0_p*c*mu_x*tmp73*tmp74 + (1.0/32.0)*N_b*a_0*beta_1c*c*tmp0*tmp73*tmp74 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*tmp73*tmp74 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_x*tmp73*tmp74 + (1.0/16.0)*N_b*a_0*c*lambda_1s*tmp73*tmp74 - beta_0*tmp123 - beta_1c*tmp120*tmp75 + 960.0*math.pi*lambda_0*mu_y*s_Omega*tmp115*tmp43*tmp68 + (1.0/2.0)*lambda_1c*mu_x*mu_y*s_Omega*tmp112*tmp115*tmp124*tmp31*tmp43 + (1.0/2.0)*lambda_1s*tmp112*tmp115*tmp116*tmp43 - mu_x*tmp78 - mu_x*tmp80 - mu_z*tmp84 - 3.0/32.0*tmp0*tmp121 - tmp117*tmp94 - tmp118 - tmp119 - tmp120*tmp121 - tmp125*tmp126 - tmp126*tmp127)
    out[2] = -tmp128*(beta_0*mu_x*tmp122 + beta_0_p*tmp123 + beta_1c_p*tmp117 + lambda_0*tmp92 + lambda_1c*tmp117 + lambda_1c*tmp133 - mu_z*tmp92 - q_bar_h*tmp117 - tmp115*tmp135 + tmp118*tmp126 - tmp119*tmp126 - tmp120*tmp137 + tmp125 - tmp127 - tmp136*tmp138 - 3.0/32.0*tmp136*tmp3 + tmp137*tmp138 + tmp139*tmp142 - tmp78*tmp81 - tmp80*tmp81)
    jacobian[0, 0] = tmp110*(-beta_1c_p*tmp193 + beta_1c_p*tmp194 - beta_1s_p*tmp189 + beta_1s_p*tmp191 - (lambda_0*lambda_0*lambda_0*lambda_0)*tmp177 + lambda_0*tmp155*tmp66 + lambda_0*tmp163*tmp169 - lambda_1c*tmp193 + lambda_1c*tmp194 + lambda_1s*tmp174*tmp178 - lambda_1s*tmp189 + lambda_1s*tmp191 - mu_z*tmp182 + mu_z*tmp186 + q_bar_h*tmp193 - q_bar_h*tmp194 + theta_0*tmp180*tmp90 - theta_0*tmp183*tmp96 - tmp0*tmp185 + tmp0*tmp188 - tmp0*tmp190 + tmp100*tmp192 + tmp101*tmp192 + 3.0*tmp107 + tmp134*tmp162*tmp163 - tmp169*tmp170 + tmp169*tmp175 - tmp170*tmp171 + tmp171*tmp175 - tmp172*tmp174 - tmp179*tmp180 + tmp179*tmp181*tmp96 - tmp182*tmp85 - tmp182*tmp93 - tmp185*tmp3 - tmp185 + tmp186*tmp85 + tmp186*tmp93 + tmp188*tmp3 + tmp188 + tmp189*tmp94 - tmp190*tmp3 - tmp191*tmp94 + tmp67 - tmp76)
    jacobian[0, 1] = tmp110*(tmp106 + tmp83 - tmp84)
    jacobian[0, 2] = tmp110*(N_b*a_0*c*mu_y*s_Omega*tmp1*tmp103*tmp73*tmp74*tmp89 - tmp72 - tmp92)
    jacobian[1, 0] = -tmp128*(tmp130*tmp82 + tmp134*tmp196*tmp82 + tmp139*(-tmp164 + tmp165 + tmp166) + tmp178*tmp202 + tmp195*tmp197 + tmp195*tmp199 + tmp195*tmp200 + tmp197*tmp203 + tmp199*tmp203 + tmp200*tmp203 + tmp201*tmp82 + tmp204*tmp205 + tmp84)
    jacobian[1, 1] = -tmp128*(tmp116*tmp132 + tmp117)
    jacobian[1, 2] = tmp206
    jacobian[2, 0] = -tmp128*(-tmp130*tmp71 - tmp135*tmp196 + tmp139*tmp205 - tmp140*tmp202 + tmp197*tmp207 + tmp197*tmp208 + tmp199*tmp207 + tmp199*tmp208 + tmp200*tmp207 + tmp200*tmp208 - tmp201*tmp71 + tmp204*(tmp164 - tmp165 + tmp167) + tmp92)
    jacobian[2, 1] = tmp206
    jacobian[2, 2] = -tmp128*(tmp117 + tmp133)


@njit(cache=True, fastmath=True)
def uniform_inflow_rate(rotor_in, C_T, out):
    """Uniform dynamic inflow alone, d lambda_0 / d psi at a given thrust coefficient.

    Reference: Padfield Sec. 3.2.1; Pitt & Peters (1981); Peters & HaQuang (1988); uniform row, momentum theory in steady state

    Args:
        rotor_in: (31,) float64; rotor inputs in hub axes. Elements read:
            [0] mu_x [1]: hub velocity along hub x over Omega R
            [1] mu_y [1]: hub velocity along hub y over Omega R
            [2] mu_z [1]: hub velocity down the shaft over Omega R
            [3] lambda_0 [1]: uniform induced inflow down the shaft over Omega R
            [22] R_over_h [1]: rotor radius over hub height above ground; 0: none
        C_T [1]: thrust up the shaft over rho (Omega R)^2 pi R^2
        out: (2,) float64, written: (d lambda_0 / d psi, its derivative by lambda_0 at fixed C_T)

    Operations after cse: 186
    """
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    R_over_h = rotor_in[22]  # radius_over_height [1]
    tmp0 = (lambda_0*lambda_0)
    tmp1 = (R_over_h*R_over_h)
    tmp2 = (mu_x*mu_x) + (mu_y*mu_y)
    tmp3 = tmp0 + 1.0/1000000000000000000000000.0
    tmp4 = tmp2 + tmp3
    tmp5 = tmp1/tmp4
    tmp6 = 1.0/(tmp3)
    tmp7 = lambda_0*mu_z*tmp6
    tmp8 = (tmp7 <= 2.0)
    tmp9 = (tmp7 >= 3.0)
    tmp10 = tmp7 - 2.0
    tmp11 = (tmp10*tmp10)
    tmp12 = 1.0 - ((0.0) if tmp8 else (1.0) if tmp9 else (-2.0*(tmp10*tmp10*tmp10) + 3.0*tmp11))
    tmp13 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp14 = tmp2/tmp13
    tmp15 = 1.0 - ((0.0) if (tmp14 <= 0.0) else (1.0) if (tmp14 >= 9.0/16.0) else ((256.0/27.0)*(tmp2*tmp2)/(tmp13*tmp13) - 8192.0/729.0*(tmp2*tmp2*tmp2)/(tmp13*tmp13*tmp13)))
    tmp16 = (tmp7 <= 3.0/20.0)
    tmp17 = (tmp7 >= 7.0/20.0)
    tmp18 = 5.0*tmp7 - 3.0/4.0
    tmp19 = (tmp18*tmp18)
    tmp20 = ((0.0) if tmp16 else (1.0) if tmp17 else (-2.0*(tmp18*tmp18*tmp18) + 3.0*tmp19))
    tmp21 = tmp15*tmp20
    tmp22 = tmp12*tmp21
    tmp23 = 1.0 - tmp22
    tmp24 = lambda_0 - mu_z
    tmp25 = math.sqrt(tmp2 + (tmp24*tmp24) + 1.0/1000000000000000000000000.0)
    tmp26 = 2.0*tmp25
    tmp27 = tmp7 - 1.0
    tmp28 = (tmp7 < 1.0)
    tmp29 = ((2.0*(tmp27*tmp27)) if tmp28 else (0.0))
    tmp30 = 3.0*tmp7 + 1.0
    tmp31 = (tmp30*tmp30)
    tmp32 = tmp29 - 2.0/49.0*tmp31
    tmp33 = math.sqrt((tmp32*tmp32) + 1.0/2500.0)
    tmp34 = (1.0/2.0)*tmp29 + (1.0/49.0)*tmp31 + (1.0/2.0)*tmp33
    tmp35 = abs(lambda_0)
    tmp36 = tmp34*tmp35
    tmp37 = tmp22*tmp36 + tmp23*tmp26
    tmp38 = (3.0/8.0)*math.pi
    tmp39 = mu_z*tmp0/(tmp3*tmp3)
    tmp40 = tmp12*tmp15*((0.0) if tmp16 or tmp17 else (3.0*tmp18*(10.0*mu_z*tmp6 - 20.0*tmp39) - 2.0*tmp19*(15.0*mu_z*tmp6 - 30.0*tmp39)))
    tmp41 = 2.0*mu_z*tmp6 - 4.0*tmp39
    tmp42 = ((0.0) if tmp8 or tmp9 else (3.0*tmp10*tmp41 - 2.0*tmp11*(3.0*mu_z*tmp6 - 6.0*tmp39)))
    tmp43 = ((2.0*tmp27*tmp41) if tmp28 else (0.0))
    tmp44 = tmp30*(6.0*mu_z*tmp6 - 12.0*tmp39)
    out[0] = tmp38*(C_T*(-1.0/16.0*tmp0*tmp5 + 1.0) - lambda_0*tmp37)
    out[1] = tmp38*(C_T*((1.0/8.0)*(lambda_0*lambda_0*lambda_0)*tmp1/(tmp4*tmp4) - 1.0/8.0*lambda_0*tmp5) - lambda_0*(-tmp21*tmp36*tmp42 + tmp22*tmp34*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp22*tmp35*((1.0/4.0)*tmp32*(2.0*tmp43 - 4.0/49.0*tmp44)/tmp33 + (1.0/2.0)*tmp43 + (1.0/49.0)*tmp44) + 2.0*tmp23*tmp24/tmp25 + tmp26*(tmp15*tmp20*tmp42 - tmp40) + tmp36*tmp40) - tmp37)


@njit(cache=True, fastmath=True)
def quasi_steady_residual(rotor_in, params, residual, jacobian):
    """Residual and Jacobian of quasi-steady flapping and quasi-steady three-state inflow.

    Reference: Padfield Sec. 3.2.1; Pitt & Peters (1981); Peters & HaQuang (1988); static first-harmonic inflow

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
        residual: (6,) float64, written: (flap equations x 3, L^-1 lambda - forcing x 3)
        jacobian: (6, 6) float64, written: d residual / d (beta_0, beta_1c, beta_1s, lambda_0, lambda_1s, lambda_1c)

    Operations after cse: 912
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
    tmp20 = (1.0/12.0)*tmp19
    tmp21 = tmp16*tmp6
    tmp22 = (1.0/12.0)*tmp21
    tmp23 = mu_x*mu_y
    tmp24 = s_Omega*tmp23
    tmp25 = tmp24*tmp9
    tmp26 = tmp1 + tmp25
    tmp27 = (1.0/16.0)*tmp6
    tmp28 = tmp14*tmp27
    tmp29 = tmp13*tmp27
    tmp30 = -tmp28 + tmp29 + tmp9
    tmp31 = theta_1c*tmp9
    tmp32 = (3.0/16.0)*tmp6
    tmp33 = theta_1c*tmp14
    tmp34 = (1.0/3.0)*theta_0
    tmp35 = (1.0/4.0)*tmp21
    tmp36 = (1.0/4.0)*tmp11
    tmp37 = theta_1s*tmp9
    tmp38 = (1.0/16.0)*a_0*c*rho*tmp0*tmp13*tmp3 - tmp28 - tmp9
    tmp39 = tmp1 - tmp25
    tmp40 = (1.0/4.0)*tmp19
    tmp41 = theta_1s*tmp13
    tmp42 = (lambda_0*lambda_0)
    tmp43 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp44 = tmp13 + tmp14
    tmp45 = tmp44/tmp43
    tmp46 = 1.0 - ((0.0) if (tmp45 <= 0.0) else (1.0) if (tmp45 >= 9.0/16.0) else ((256.0/27.0)*(tmp44*tmp44)/(tmp43*tmp43) - 8192.0/729.0*(tmp44*tmp44*tmp44)/(tmp43*tmp43*tmp43)))
    tmp47 = (tmp46*tmp46)
    tmp48 = tmp42 + 1.0/1000000000000000000000000.0
    tmp49 = 1.0/(tmp48)
    tmp50 = lambda_0*mu_z*tmp49
    tmp51 = (tmp50 <= 3.0/2.0)
    tmp52 = (tmp50 >= 2.0)
    tmp53 = 2.0*tmp50 - 3.0
    tmp54 = (tmp53*tmp53)
    tmp55 = 1.0 - ((0.0) if tmp51 else (1.0) if tmp52 else (-2.0*(tmp53*tmp53*tmp53) + 3.0*tmp54))
    tmp56 = (tmp55*tmp55)
    tmp57 = (tmp50 <= 3.0/20.0)
    tmp58 = (tmp50 >= 7.0/20.0)
    tmp59 = 5.0*tmp50 - 3.0/4.0
    tmp60 = (tmp59*tmp59)
    tmp61 = -2.0*(tmp59*tmp59*tmp59) + 3.0*tmp60
    tmp62 = ((0.0) if tmp57 else (1.0) if tmp58 else ((tmp61*tmp61)))
    tmp63 = tmp47*tmp56*tmp62
    tmp64 = lambda_0 - mu_z
    tmp65 = (tmp64*tmp64) + 1.0/1000000000000000000000000.0
    tmp66 = tmp42*tmp63 + tmp65
    tmp67 = math.sqrt(tmp66)
    tmp68 = tmp44 + tmp66
    tmp69 = math.sqrt(tmp68)
    tmp70 = tmp67 + tmp69
    tmp71 = 1.0/(tmp70*tmp70)
    tmp72 = 4096.0*tmp71
    tmp73 = tmp13*tmp72
    tmp74 = tmp14*tmp72
    tmp75 = (math.pi*math.pi)
    tmp76 = tmp71*tmp75
    tmp77 = 225.0*tmp76
    tmp78 = tmp13*tmp77
    tmp79 = tmp14*tmp77
    tmp80 = -tmp73 - tmp74 + tmp78 + tmp79 + 4096.0
    tmp81 = 1.0/(tmp80)
    tmp82 = math.sqrt(tmp44 + tmp65)
    tmp83 = (tmp50 <= 2.0)
    tmp84 = (tmp50 >= 3.0)
    tmp85 = tmp50 - 2.0
    tmp86 = (tmp85*tmp85)
    tmp87 = 1.0 - ((0.0) if tmp83 else (1.0) if tmp84 else (-2.0*(tmp85*tmp85*tmp85) + 3.0*tmp86))
    tmp88 = ((0.0) if tmp57 else (1.0) if tmp58 else (tmp61))
    tmp89 = tmp46*tmp88
    tmp90 = tmp87*tmp89
    tmp91 = 1.0 - tmp90
    tmp92 = tmp50 - 1.0
    tmp93 = (tmp50 < 1.0)
    tmp94 = ((2.0*(tmp92*tmp92)) if tmp93 else (0.0))
    tmp95 = 3.0*tmp50 + 1.0
    tmp96 = (tmp95*tmp95)
    tmp97 = tmp94 - 2.0/49.0*tmp96
    tmp98 = math.sqrt((tmp97*tmp97) + 1.0/2500.0)
    tmp99 = (1.0/2.0)*tmp94 + (1.0/49.0)*tmp96 + (1.0/2.0)*tmp98
    tmp100 = abs(lambda_0)
    tmp101 = (1.0/2.0)*tmp100*tmp99
    tmp102 = tmp101*tmp90 + tmp82*tmp91
    tmp103 = 8192.0*tmp81
    tmp104 = tmp102*tmp103
    tmp105 = tmp104*tmp71
    tmp106 = tmp105*tmp13
    tmp107 = tmp105*tmp14
    tmp108 = (R_over_h*R_over_h)
    tmp109 = tmp44 + tmp48
    tmp110 = tmp108/tmp109
    tmp111 = -1.0/16.0*tmp110*tmp42 + 1.0
    tmp112 = 1.0/(math.pi)
    tmp113 = 1.0/(R)
    tmp114 = N_b*tmp112*tmp113
    tmp115 = tmp114*tmp4
    tmp116 = (1.0/4.0)*tmp115
    tmp117 = (1.0/6.0)*theta_0*tmp115
    tmp118 = tmp114*tmp8
    tmp119 = theta_tw*tmp118
    tmp120 = mu_x*tmp118
    tmp121 = theta_0*tmp116
    tmp122 = tmp118*tmp16
    tmp123 = -lambda_0*tmp116 - lambda_1c*tmp122 - lambda_1s*tmp120 + mu_x*theta_1s*tmp116 + mu_z*tmp116 + q_bar_h*tmp122 + theta_1c*tmp116*tmp16 + tmp117 + tmp119*tmp13 + tmp119*tmp14 + tmp119 + tmp120*tmp18 + tmp121*tmp13 + tmp121*tmp14
    tmp124 = 960.0*math.pi/tmp70
    tmp125 = tmp124*tmp81
    tmp126 = mu_x*tmp125
    tmp127 = tmp102*tmp126
    tmp128 = mu_y*tmp125
    tmp129 = s_Omega*tmp128
    tmp130 = tmp102*tmp129
    tmp131 = (mu_x*mu_x*mu_x*mu_x)
    tmp132 = 1.0/(tmp70*tmp70*tmp70*tmp70)
    tmp133 = 8192.0*tmp132
    tmp134 = (mu_y*mu_y*mu_y*mu_y)
    tmp135 = tmp13*tmp14
    tmp136 = tmp132*tmp135
    tmp137 = 450.0*tmp76
    tmp138 = 450.0*tmp75
    tmp139 = tmp132*tmp138
    tmp140 = 900.0*tmp75
    tmp141 = tmp13*tmp137 - tmp131*tmp133 + tmp131*tmp139 - tmp133*tmp134 + tmp134*tmp139 + tmp136*tmp140 - 16384.0*tmp136 + tmp137*tmp14 + 8192.0
    tmp142 = 1.0/(tmp141)
    tmp143 = 1.0/(tmp69)
    tmp144 = tmp143*tmp67
    tmp145 = lambda_0*tmp144 + tmp69
    tmp146 = tmp142*tmp145
    tmp147 = tmp146*tmp23
    tmp148 = 8192.0*tmp71
    tmp149 = tmp147*tmp148
    tmp150 = tmp147*tmp77
    tmp151 = tmp149 - tmp150
    tmp152 = 4096.0*tmp142
    tmp153 = tmp145*tmp152
    tmp154 = s_Omega*tmp153
    tmp155 = s_Omega*tmp78
    tmp156 = -4096.0*s_Omega*tmp13*tmp142*tmp145*tmp71 + s_Omega*tmp146*tmp74 + tmp146*tmp155 + tmp154
    tmp157 = tmp128*tmp145
    tmp158 = (1.0/16.0)*tmp115
    tmp159 = s_Omega*tmp158
    tmp160 = (1.0/12.0)*tmp115
    tmp161 = mu_y*tmp160
    tmp162 = beta_1c*tmp159
    tmp163 = theta_1s*tmp159
    tmp164 = mu_x*s_Omega
    tmp165 = (1.0/8.0)*lambda_0
    tmp166 = tmp115*tmp165
    tmp167 = (1.0/32.0)*tmp115
    tmp168 = tmp13*tmp167
    tmp169 = s_Omega*tmp168
    tmp170 = s_Omega*tmp120
    tmp171 = beta_1s*tmp158
    tmp172 = theta_1c*tmp158
    tmp173 = tmp14*tmp167
    tmp174 = s_Omega*tmp173
    tmp175 = (3.0/32.0)*tmp115
    tmp176 = -4096.0*tmp14*tmp142*tmp145*tmp71 + tmp146*tmp73 + tmp146*tmp79 + tmp153
    tmp177 = s_Omega*tmp149 - s_Omega*tmp150
    tmp178 = tmp126*tmp145
    tmp179 = mu_x*tmp160
    tmp180 = tmp57 or tmp58
    tmp181 = mu_z*tmp42/(tmp48*tmp48)
    tmp182 = 10.0*mu_z*tmp49 - 20.0*tmp181
    tmp183 = tmp60*(15.0*mu_z*tmp49 - 30.0*tmp181)
    tmp184 = tmp46*tmp87*((0.0) if tmp180 else (3.0*tmp182*tmp59 - 2.0*tmp183))
    tmp185 = 2.0*mu_z*tmp49 - 4.0*tmp181
    tmp186 = ((0.0) if tmp83 or tmp84 else (3.0*tmp185*tmp85 - 2.0*tmp86*(3.0*mu_z*tmp49 - 6.0*tmp181)))
    tmp187 = (1.0/2.0)*tmp90
    tmp188 = ((2.0*tmp185*tmp92) if tmp93 else (0.0))
    tmp189 = 6.0*mu_z*tmp49 - 12.0*tmp181
    tmp190 = tmp189*tmp95
    tmp191 = tmp100*tmp187*((1.0/2.0)*tmp188 + (1.0/49.0)*tmp190 + (1.0/4.0)*tmp97*(2.0*tmp188 - 4.0/49.0*tmp190)/tmp98) + tmp101*tmp184 - tmp101*tmp186*tmp89 + tmp187*tmp99*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp64*tmp91/tmp82 + tmp82*(-tmp184 + tmp186*tmp46*tmp88)
    tmp192 = 1.0/(tmp80*tmp80)
    tmp193 = 1.0/(tmp70*tmp70*tmp70)
    tmp194 = tmp42*tmp47
    tmp195 = lambda_0*tmp63 - tmp194*tmp55*tmp62*((0.0) if tmp51 or tmp52 else (-2.0*tmp189*tmp54 + 3.0*tmp53*(4.0*mu_z*tmp49 - 8.0*tmp181))) + (1.0/2.0)*tmp194*tmp56*((0.0) if tmp180 else (tmp61*(6.0*tmp182*tmp59 - 4.0*tmp183))) + tmp64
    tmp196 = tmp195/tmp67
    tmp197 = tmp143*tmp195
    tmp198 = -2.0*tmp196 - 2.0*tmp197
    tmp199 = tmp193*tmp198
    tmp200 = 4096.0*tmp199
    tmp201 = tmp13*tmp199
    tmp202 = 225.0*tmp75
    tmp203 = tmp201*tmp202
    tmp204 = tmp14*tmp199
    tmp205 = tmp202*tmp204
    tmp206 = tmp13*tmp200 + tmp14*tmp200 - tmp203 - tmp205
    tmp207 = tmp103*tmp191*tmp71
    tmp208 = tmp192*tmp206
    tmp209 = tmp102*tmp208
    tmp210 = 8192.0*tmp209*tmp71
    tmp211 = lambda_1c*mu_x
    tmp212 = tmp124*tmp209
    tmp213 = 960.0*math.pi*tmp71*tmp81*(-tmp196 - tmp197)
    tmp214 = tmp102*tmp213
    tmp215 = lambda_1s*tmp16
    tmp216 = lambda_0*tmp143*tmp196 - lambda_0*tmp195*tmp67/tmp68**(3.0/2.0) + tmp144 + tmp197
    tmp217 = tmp142*tmp216
    tmp218 = tmp217*tmp23
    tmp219 = tmp148*tmp218
    tmp220 = tmp218*tmp77
    tmp221 = tmp147*tmp199
    tmp222 = 8192.0*tmp221
    tmp223 = 1.0/(tmp141*tmp141)
    tmp224 = tmp70**(-5.0)
    tmp225 = -4.0*tmp196 - 4.0*tmp197
    tmp226 = tmp224*tmp225
    tmp227 = tmp138*tmp226
    tmp228 = 16384.0*tmp13*tmp14*tmp224*tmp225 + 8192.0*tmp131*tmp224*tmp225 - tmp131*tmp227 + 8192.0*tmp134*tmp224*tmp225 - tmp134*tmp227 - tmp135*tmp140*tmp226 - tmp138*tmp201 - tmp138*tmp204
    tmp229 = tmp145*tmp223*tmp228
    tmp230 = tmp229*tmp23
    tmp231 = tmp148*tmp230
    tmp232 = tmp202*tmp221
    tmp233 = tmp230*tmp77
    tmp234 = tmp152*tmp216
    tmp235 = 4096.0*tmp229
    tmp236 = lambda_0*tmp216
    tmp237 = lambda_0*tmp145
    tmp238 = mu_y*tmp237
    tmp239 = tmp124*tmp208
    tmp240 = mu_x*tmp237
    residual[0] = (1.0/6.0)*a_0*c*lambda_0*rho*tmp0*tmp3 + (1.0/12.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp3 + (1.0/12.0)*a_0*c*lambda_1s*mu_x*rho*tmp0*tmp3 + beta_0*tmp2 - mu_z*tmp7 - q_bar_h*tmp22 - theta_1c*tmp17 - theta_1s*tmp12 - tmp10*tmp13 - tmp10*tmp14 - tmp10 - 1.0/10.0*tmp11 - tmp13*tmp15 - tmp14*tmp15 - tmp18*tmp20
    residual[1] = (1.0/6.0)*a_0*beta_0*c*mu_x*rho*tmp0*tmp3 + (1.0/4.0)*a_0*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp3 + (1.0/8.0)*a_0*c*lambda_1c*rho*tmp0*tmp3 + beta_1c*tmp26 + beta_1s*tmp30 - mu_z*tmp35 - q_bar_h*tmp9 - q_bar_h_p - theta_1c*tmp29 - tmp16*tmp36 - 2.0*tmp18 - tmp21*tmp34 - tmp24*tmp37 - tmp31 - tmp32*tmp33
    residual[2] = (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*tmp0*tmp3 + (1.0/8.0)*a_0*c*lambda_1s*rho*tmp0*tmp3 - beta_0*tmp17 + beta_1c*tmp38 + beta_1s*tmp39 - mu_x*tmp36 - mu_z*tmp40 - p_bar_h_p*s_Omega + 2.0*q_bar_h - theta_1s*tmp28 - tmp18*tmp9 - tmp19*tmp34 - tmp24*tmp31 - tmp32*tmp41 - tmp37
    residual[3] = lambda_0*(8192.0*tmp102*tmp81 - tmp106 - tmp107) + lambda_1c*tmp127 - lambda_1s*tmp130 - tmp111*tmp123
    residual[4] = beta_0*tmp161 - beta_1c*tmp169 + beta_1c*tmp174 - lambda_0*tmp157 + lambda_1c*tmp151 - lambda_1s*tmp156 - lambda_1s*tmp159 + mu_z*tmp170 + p_bar_h*tmp158 + s_Omega*tmp175*tmp41 + theta_1s*tmp174 + tmp117*tmp164 + tmp119*tmp164 + tmp162 + tmp163 - tmp164*tmp166 + tmp171*tmp23 + tmp172*tmp23
    residual[5] = -beta_0*tmp179 - beta_1s*tmp168 + beta_1s*tmp173 + lambda_0*tmp178 - lambda_1c*tmp158 - lambda_1c*tmp176 + lambda_1s*tmp177 + mu_z*tmp122 + q_bar_h*tmp158 + theta_1c*tmp168 + tmp117*tmp16 + tmp119*tmp16 - tmp16*tmp166 - tmp162*tmp23 + tmp163*tmp23 - tmp171 + tmp172 + tmp175*tmp33
    jacobian[0, 0] = tmp2
    jacobian[0, 1] = 0.0
    jacobian[0, 2] = 0.0
    jacobian[0, 3] = tmp7
    jacobian[0, 4] = tmp20
    jacobian[0, 5] = tmp22
    jacobian[1, 0] = tmp12
    jacobian[1, 1] = tmp26
    jacobian[1, 2] = tmp30
    jacobian[1, 3] = tmp35
    jacobian[1, 4] = 0.0
    jacobian[1, 5] = tmp9
    jacobian[2, 0] = -tmp17
    jacobian[2, 1] = tmp38
    jacobian[2, 2] = tmp39
    jacobian[2, 3] = tmp40
    jacobian[2, 4] = tmp9
    jacobian[2, 5] = 0.0
    jacobian[3, 0] = 0.0
    jacobian[3, 1] = 0.0
    jacobian[3, 2] = 0.0
    jacobian[3, 3] = lambda_0*(8192.0*tmp102*tmp192*tmp206 - tmp104*tmp201 - tmp104*tmp204 - tmp13*tmp207 - tmp13*tmp210 - tmp14*tmp207 - tmp14*tmp210 + 8192.0*tmp191*tmp81) + lambda_1c*tmp126*tmp191 - lambda_1s*tmp129*tmp191 + tmp104 - tmp106 - tmp107 + tmp111*tmp116 - tmp123*((1.0/8.0)*(lambda_0*lambda_0*lambda_0)*tmp108/(tmp109*tmp109) - tmp110*tmp165) + tmp211*tmp212 + tmp211*tmp214 - tmp212*tmp215 - tmp214*tmp215
    jacobian[3, 4] = tmp111*tmp120 - tmp130
    jacobian[3, 5] = tmp111*tmp122 + tmp127
    jacobian[4, 0] = tmp161
    jacobian[4, 1] = tmp159 - tmp169 + tmp174
    jacobian[4, 2] = tmp158*tmp23
    jacobian[4, 3] = lambda_1c*(tmp219 - tmp220 + tmp222 + tmp231 - tmp232 - tmp233) + lambda_1s*(4096.0*s_Omega*tmp13*tmp142*tmp145*tmp193*tmp198 + 4096.0*s_Omega*tmp13*tmp142*tmp216*tmp71 + 4096.0*s_Omega*tmp13*tmp145*tmp223*tmp228*tmp71 - s_Omega*tmp146*tmp203 - s_Omega*tmp217*tmp74 - s_Omega*tmp229*tmp74 - s_Omega*tmp234 - s_Omega*tmp235 - tmp154*tmp204 - tmp155*tmp217 - tmp155*tmp229) - tmp128*tmp236 - tmp157 - tmp170 - tmp213*tmp238 - tmp238*tmp239
    jacobian[4, 4] = -tmp156 - tmp159
    jacobian[4, 5] = tmp151
    jacobian[5, 0] = -tmp179
    jacobian[5, 1] = -tmp159*tmp23
    jacobian[5, 2] = (1.0/32.0)*N_b*a_0*c*tmp112*tmp113*tmp14 - tmp158 - tmp168
    jacobian[5, 3] = lambda_1c*(4096.0*tmp14*tmp142*tmp145*tmp193*tmp198 + 4096.0*tmp14*tmp142*tmp216*tmp71 + 4096.0*tmp14*tmp145*tmp223*tmp228*tmp71 - tmp146*tmp205 - tmp153*tmp201 - tmp217*tmp73 - tmp217*tmp79 - tmp229*tmp73 - tmp229*tmp79 - tmp234 - tmp235) + lambda_1s*(s_Omega*tmp219 - s_Omega*tmp220 + s_Omega*tmp222 + s_Omega*tmp231 - s_Omega*tmp232 - s_Omega*tmp233) - tmp122 + tmp126*tmp236 + tmp178 + tmp213*tmp240 + tmp239*tmp240
    jacobian[5, 4] = tmp177
    jacobian[5, 5] = -tmp158 - tmp176
