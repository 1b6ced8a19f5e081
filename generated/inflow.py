# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module inflow)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.1: rotor inflow. The aerodynamic hub moments of the lift and the three-state
dynamic inflow of Pitt and Peters (Padfield's formulation) in hub axes; its quasi-steady solution
is the first-harmonic (static) inflow of the quasi-steady rotor."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'aerodynamic_moments': 227,
    'inflow_rates': 1140,
    'uniform_inflow_rate': 186,
    'quasi_steady_residual': 1773,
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
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (2,) float64, written: (C_L_aero about hub x, starboard down; C_M_aero about hub y, nose up), over rho (Omega R)^2 pi R^3

    Operations after cse: 227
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
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = N_b*a_0*c/math.pi
    tmp1 = tmp0/R
    tmp2 = (1.0/16.0)*tmp1
    tmp3 = (1.0/12.0)*tmp1
    tmp4 = beta_0*tmp3
    tmp5 = s_Omega*tmp2
    tmp6 = beta_1c*tmp5
    tmp7 = theta_1s*tmp5
    tmp8 = (1.0/16.0)*tmp0
    tmp9 = (e*e*e*e)/R**5.0
    tmp10 = tmp8*tmp9
    tmp11 = (mu_x*mu_x)
    tmp12 = tmp1*tmp11
    tmp13 = s_Omega*theta_1s
    tmp14 = (3.0/32.0)*tmp13
    tmp15 = mu_x*s_Omega
    tmp16 = tmp1*tmp15
    tmp17 = (1.0/6.0)*theta_0
    tmp18 = (1.0/8.0)*tmp16
    tmp19 = e/(R*R)
    tmp20 = (1.0/12.0)*tmp19
    tmp21 = s_Omega*tmp0
    tmp22 = tmp20*tmp21
    tmp23 = beta_1s*tmp2
    tmp24 = mu_x*mu_y
    tmp25 = theta_1c*tmp2
    tmp26 = (mu_y*mu_y)
    tmp27 = tmp1*tmp26
    tmp28 = (1.0/32.0)*tmp27
    tmp29 = beta_1c*s_Omega
    tmp30 = (1.0/48.0)*tmp9
    tmp31 = tmp21*tmp30
    tmp32 = 1.0/(R*R*R*R)
    tmp33 = (e*e*e)
    tmp34 = tmp0*tmp32*tmp33
    tmp35 = (1.0/12.0)*beta_0*tmp34
    tmp36 = beta_0_p*tmp3
    tmp37 = (1.0/32.0)*tmp12
    tmp38 = (1.0/8.0)*tmp15
    tmp39 = tmp0*tmp38
    tmp40 = beta_0_p*tmp19
    tmp41 = (e*e)/(R*R*R)
    tmp42 = tmp0*tmp41
    tmp43 = tmp38*tmp42
    tmp44 = (1.0/32.0)*tmp41
    tmp45 = tmp11*tmp44
    tmp46 = beta_1c*tmp21
    tmp47 = tmp15*tmp34
    tmp48 = theta_tw*tmp9
    tmp49 = tmp41*tmp8
    tmp50 = tmp24*tmp49
    tmp51 = (1.0/24.0)*beta_0_p
    tmp52 = tmp26*tmp44
    tmp53 = (3.0/32.0)*theta_1c
    tmp54 = beta_1c_p*tmp0
    tmp55 = beta_1s*tmp0
    tmp56 = (1.0/32.0)*beta_1s
    tmp57 = mu_y*s_Omega
    tmp58 = tmp1*tmp57
    tmp59 = (1.0/8.0)*tmp58
    tmp60 = tmp44*tmp55
    tmp61 = mu_y*tmp21
    tmp62 = (1.0/8.0)*tmp61
    tmp63 = tmp41*tmp62
    tmp64 = tmp32*tmp33*tmp61
    out[0] = beta_1c*tmp22 - beta_1c*tmp31 + beta_1s*tmp50 - beta_1s_p*tmp22 + beta_1s_p*tmp31 + beta_1s_p*tmp5 + lambda_0*tmp18 - lambda_0*tmp43 - lambda_1s*s_Omega*tmp10 + lambda_1s*tmp5 + mu_y*tmp35 - mu_y*tmp4 - mu_z*tmp18 + mu_z*tmp43 + p_bar_h*tmp10 - p_bar_h*tmp2 + theta_1c*tmp50 - theta_tw*tmp18 + tmp0*tmp13*tmp52 + tmp10*tmp13 + tmp11*tmp14*tmp42 - tmp12*tmp14 - tmp13*tmp28 + tmp15*tmp36 - tmp16*tmp17 + tmp17*tmp47 - tmp23*tmp24 - tmp24*tmp25 - tmp28*tmp29 + tmp29*tmp37 - tmp39*tmp40 + tmp39*tmp48 - tmp45*tmp46 + tmp46*tmp52 + tmp47*tmp51 - tmp6 - tmp7
    out[1] = -beta_1c*mu_y*tmp15*tmp49 + beta_1c_p*tmp2 + lambda_0*tmp59 - lambda_0*tmp63 - lambda_1c*tmp10 + lambda_1c*tmp2 - mu_x*tmp35 + mu_x*tmp4 - mu_z*tmp59 + mu_z*tmp63 + q_bar_h*tmp10 - q_bar_h*tmp2 + theta_1c*tmp0*tmp45 + theta_1c*tmp10 - theta_1c*tmp37 - theta_tw*tmp59 - tmp11*tmp60 + tmp12*tmp56 + tmp13*tmp50 - tmp17*tmp58 + tmp17*tmp64 - tmp20*tmp54 - tmp20*tmp55 + tmp23 + tmp24*tmp6 - tmp24*tmp7 - tmp25 + tmp26*tmp42*tmp53 + tmp26*tmp60 - tmp27*tmp53 - tmp27*tmp56 + tmp30*tmp54 + tmp30*tmp55 + tmp36*tmp57 - tmp40*tmp62 + tmp48*tmp62 + tmp51*tmp64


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
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (3,) float64, written: d/dpsi (lambda_0, lambda_1s, lambda_1c)
        jacobian: (3, 3) float64, written: d out / d (lambda_0, lambda_1s, lambda_1c)

    Operations after cse: 1140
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
    e = params[18]  # hinge_offset [m]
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
    tmp68 = 960.0*math.pi
    tmp69 = tmp68/tmp30
    tmp70 = mu_x*tmp69
    tmp71 = tmp65*tmp70
    tmp72 = 1.0/(R)
    tmp73 = 1.0/(math.pi)
    tmp74 = N_b*a_0*c*tmp73
    tmp75 = tmp72*tmp74
    tmp76 = (1.0/4.0)*tmp75
    tmp77 = (1.0/6.0)*tmp75
    tmp78 = theta_0*tmp77
    tmp79 = (1.0/8.0)*tmp75
    tmp80 = theta_tw*tmp79
    tmp81 = mu_y*s_Omega
    tmp82 = tmp69*tmp81
    tmp83 = tmp65*tmp82
    tmp84 = (1.0/4.0)*tmp74
    tmp85 = (e*e)/(R*R*R)
    tmp86 = tmp84*tmp85
    tmp87 = theta_0*tmp74
    tmp88 = (e*e*e)/(R*R*R*R)
    tmp89 = tmp87*tmp88
    tmp90 = (1.0/6.0)*tmp89
    tmp91 = mu_x*tmp79
    tmp92 = (e*e*e*e)/R**5.0
    tmp93 = tmp74*tmp92
    tmp94 = (1.0/8.0)*theta_tw
    tmp95 = tmp93*tmp94
    tmp96 = (1.0/12.0)*tmp74
    tmp97 = beta_0_p*tmp88
    tmp98 = e/(R*R)
    tmp99 = tmp84*tmp98
    tmp100 = mu_x*theta_1s
    tmp101 = theta_0*tmp76
    tmp102 = (lambda_0*lambda_0*lambda_0)
    tmp103 = 64.0*tmp0 + 64.0*tmp1 + 64.0*tmp3 + 1.0/15625000000000000000000.0
    tmp104 = 1.0/(tmp103)
    tmp105 = (R_over_h*R_over_h)
    tmp106 = tmp105*tmp75
    tmp107 = tmp104*tmp106
    tmp108 = beta_1c*mu_x
    tmp109 = theta_0*tmp99
    tmp110 = tmp79*tmp81
    tmp111 = tmp74*tmp85
    tmp112 = (1.0/8.0)*tmp111
    tmp113 = mu_x*tmp112
    tmp114 = tmp111*tmp94
    tmp115 = beta_1s_p*mu_x
    tmp116 = theta_1c*tmp81
    tmp117 = p_bar_h*s_Omega
    tmp118 = 96.0*tmp0 + 96.0*tmp1 + 96.0*tmp3 + 3.0/31250000000000000000000.0
    tmp119 = 1.0/(tmp118)
    tmp120 = tmp1*tmp106
    tmp121 = tmp119*tmp120
    tmp122 = mu_z*tmp1
    tmp123 = 128.0*tmp0
    tmp124 = 128.0*tmp3
    tmp125 = 128.0*tmp1 + tmp123 + tmp124 + 1.0/7812500000000000000000.0
    tmp126 = 1.0/(tmp125)
    tmp127 = tmp120*tmp126
    tmp128 = theta_tw*tmp127
    tmp129 = tmp104*tmp105
    tmp130 = tmp111*tmp129
    tmp131 = beta_1s*tmp81
    tmp132 = tmp112*tmp81
    tmp133 = beta_1c_p*tmp81
    tmp134 = tmp1*tmp105
    tmp135 = 192.0*tmp0 + 192.0*tmp1 + 192.0*tmp3 + 3.0/15625000000000000000000.0
    tmp136 = tmp74*tmp97
    tmp137 = tmp136/tmp135
    tmp138 = mu_x*tmp127
    tmp139 = tmp119*tmp89
    tmp140 = theta_tw*tmp126
    tmp141 = tmp134*tmp140
    tmp142 = tmp1*tmp129
    tmp143 = tmp74*tmp98
    tmp144 = beta_0_p*tmp143
    tmp145 = tmp1*tmp107
    tmp146 = theta_0*tmp145
    tmp147 = tmp142*tmp143
    tmp148 = tmp111*tmp134
    tmp149 = tmp115*tmp126
    tmp150 = tmp87*tmp98
    tmp151 = tmp142*tmp150
    tmp152 = tmp127*tmp81
    tmp153 = tmp1*tmp130
    tmp154 = tmp111*tmp141
    tmp155 = mu_x*tmp126
    tmp156 = tmp148*tmp155
    tmp157 = tmp126*tmp148
    tmp158 = tmp157*tmp81
    tmp159 = (3.0/8.0)*math.pi
    tmp160 = tmp39 + tmp40
    tmp161 = 1.0/(tmp29)
    tmp162 = tmp161*tmp27
    tmp163 = lambda_0*tmp162 + tmp29
    tmp164 = tmp163*tmp43
    tmp165 = tmp34 + 1.0
    tmp166 = 1.0/(tmp165)
    tmp167 = (1.0/2.0)*tmp166
    tmp168 = tmp164*tmp167
    tmp169 = tmp160*tmp168
    tmp170 = (1.0/16.0)*tmp75
    tmp171 = beta_1c*tmp170
    tmp172 = theta_1s*tmp170
    tmp173 = lambda_0*tmp43
    tmp174 = tmp173*tmp82
    tmp175 = theta_1s*tmp75
    tmp176 = (3.0/32.0)*tmp0
    tmp177 = tmp96*tmp98
    tmp178 = (1.0/16.0)*tmp74
    tmp179 = tmp178*tmp92
    tmp180 = (1.0/32.0)*tmp3
    tmp181 = beta_1c*tmp75
    tmp182 = (1.0/48.0)*tmp93
    tmp183 = beta_0_p*mu_x
    tmp184 = (1.0/12.0)*tmp75
    tmp185 = (1.0/32.0)*tmp0
    tmp186 = (1.0/8.0)*tmp143
    tmp187 = beta_0*tmp184
    tmp188 = beta_1c*tmp111
    tmp189 = (1.0/24.0)*tmp136
    tmp190 = theta_1s*tmp111
    tmp191 = lambda_1c*tmp168
    tmp192 = mu_x*tmp31
    tmp193 = tmp81*(225.0*tmp37 - 8192.0)
    tmp194 = tmp192*tmp193
    tmp195 = beta_1s*tmp170
    tmp196 = mu_x*tmp81
    tmp197 = theta_1c*tmp170
    tmp198 = beta_0*tmp88*tmp96
    tmp199 = tmp178*tmp85
    tmp200 = mu_x*tmp199
    tmp201 = (45.0/16.0)*math.pi
    tmp202 = tmp36 + tmp41 + 4096.0
    tmp203 = tmp168*tmp202
    tmp204 = tmp173*tmp70
    tmp205 = theta_1c*tmp75
    tmp206 = (3.0/32.0)*tmp3
    tmp207 = beta_1s*tmp75
    tmp208 = beta_1s*tmp111
    tmp209 = beta_0_p*tmp81
    tmp210 = theta_1c*tmp111
    tmp211 = lambda_1s*tmp168
    tmp212 = tmp199*tmp81
    tmp213 = tmp17 or tmp18
    tmp214 = tmp122/(tmp8*tmp8)
    tmp215 = 10.0*mu_z*tmp9 - 20.0*tmp214
    tmp216 = tmp20*(15.0*mu_z*tmp9 - 30.0*tmp214)
    tmp217 = tmp1*tmp7
    tmp218 = 6.0*mu_z*tmp9 - 12.0*tmp214
    tmp219 = lambda_0*tmp23 - tmp15*tmp217*tmp22*((0.0) if tmp11 or tmp12 else (3.0*tmp13*(4.0*mu_z*tmp9 - 8.0*tmp214) - 2.0*tmp14*tmp218)) + (1.0/2.0)*tmp16*tmp217*((0.0) if tmp213 else (tmp21*(6.0*tmp19*tmp215 - 4.0*tmp216))) + tmp24
    tmp220 = tmp219/tmp27
    tmp221 = tmp161*tmp219
    tmp222 = (-2.0*tmp220 - 2.0*tmp221)/(tmp30*tmp30*tmp30)
    tmp223 = tmp0*tmp222
    tmp224 = tmp222*tmp3
    tmp225 = tmp223 + tmp224
    tmp226 = tmp49*tmp6*((0.0) if tmp213 else (3.0*tmp19*tmp215 - 2.0*tmp216))
    tmp227 = 2.0*mu_z*tmp9 - 4.0*tmp214
    tmp228 = ((0.0) if tmp45 or tmp46 else (3.0*tmp227*tmp47 - 2.0*tmp48*(3.0*mu_z*tmp9 - 6.0*tmp214)))
    tmp229 = (1.0/2.0)*tmp52
    tmp230 = ((2.0*tmp227*tmp54) if tmp55 else (0.0))
    tmp231 = tmp218*tmp57
    tmp232 = tmp226*tmp63 - tmp228*tmp51*tmp63 + tmp229*tmp61*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp229*tmp62*((1.0/2.0)*tmp230 + (1.0/49.0)*tmp231 + (1.0/4.0)*tmp59*(2.0*tmp230 - 4.0/49.0*tmp231)/tmp60) + tmp24*tmp53/tmp44 + tmp44*(-tmp226 + tmp228*tmp50*tmp6)
    tmp233 = 8192.0*tmp35
    tmp234 = 4096.0*tmp223
    tmp235 = 4096.0*tmp224
    tmp236 = tmp223*tmp38
    tmp237 = tmp224*tmp38
    tmp238 = (tmp234 + tmp235 - tmp236 - tmp237)/(tmp42*tmp42)
    tmp239 = tmp238*tmp64
    tmp240 = lambda_1c*tmp70
    tmp241 = tmp232*tmp43
    tmp242 = lambda_1c*tmp192
    tmp243 = tmp68*(-tmp220 - tmp221)
    tmp244 = tmp243*tmp65
    tmp245 = lambda_1s*tmp82
    tmp246 = (lambda_0*lambda_0*lambda_0*lambda_0)
    tmp247 = 1.0/(tmp103*tmp103)
    tmp248 = 128.0*tmp247
    tmp249 = tmp106*tmp248
    tmp250 = tmp31*tmp81
    tmp251 = beta_0_p*tmp106
    tmp252 = 192.0*tmp102/(tmp118*tmp118)
    tmp253 = 2.0*lambda_0
    tmp254 = tmp107*tmp253
    tmp255 = tmp106*tmp253
    tmp256 = tmp140*tmp255
    tmp257 = mu_z*tmp102
    tmp258 = tmp105*tmp248
    tmp259 = tmp111*tmp258
    tmp260 = theta_0*tmp106
    tmp261 = 256.0*tmp102/(tmp125*tmp125)
    tmp262 = tmp106*tmp261
    tmp263 = theta_tw*tmp262
    tmp264 = tmp102*tmp105
    tmp265 = lambda_1s*mu_x
    tmp266 = tmp105*tmp93
    tmp267 = theta_tw*tmp261
    tmp268 = tmp129*tmp253
    tmp269 = theta_0*tmp254
    tmp270 = tmp105*tmp253
    tmp271 = lambda_1s*tmp155
    tmp272 = tmp130*tmp253
    tmp273 = tmp102*tmp258
    tmp274 = tmp100*tmp102
    tmp275 = tmp123*tmp247
    tmp276 = tmp102*tmp260
    tmp277 = tmp124*tmp247
    tmp278 = tmp105*tmp111
    tmp279 = tmp261*tmp278
    tmp280 = lambda_1c*tmp81
    tmp281 = tmp267*tmp278
    tmp282 = tmp108*tmp143
    tmp283 = tmp150*tmp264
    tmp284 = tmp115*tmp143
    tmp285 = tmp111*tmp270
    tmp286 = tmp117*tmp155
    tmp287 = tmp126*tmp255
    tmp288 = q_bar_h*tmp81
    tmp289 = tmp150*tmp268
    tmp290 = tmp140*tmp285
    tmp291 = tmp102*tmp259
    tmp292 = mu_x*tmp117
    tmp293 = tmp143*tmp268
    tmp294 = tmp126*tmp285
    tmp295 = tmp143*tmp273
    tmp296 = tmp110 - tmp132
    tmp297 = lambda_1s*tmp160
    tmp298 = lambda_0*tmp161*tmp220 - lambda_0*tmp219*tmp27/tmp28**(3.0/2.0) + tmp162 + tmp221
    tmp299 = tmp167*tmp298*tmp43
    tmp300 = tmp163*tmp238
    tmp301 = tmp167*tmp300
    tmp302 = -1.0/2.0*tmp164*tmp225/(tmp165*tmp165)
    tmp303 = lambda_0*tmp300
    tmp304 = tmp163*tmp173*tmp243
    tmp305 = tmp193*tmp242
    tmp306 = mu_x*tmp193*tmp222
    tmp307 = tmp170 - tmp179
    tmp308 = -45.0/32.0*math.pi*tmp164*tmp166*tmp194
    tmp309 = lambda_1c*tmp202
    tmp310 = lambda_1s*tmp194
    out[0] = tmp159*(beta_0_p*tmp121 - beta_0_p*tmp77 + beta_0_p*tmp99 - beta_1c_p*tmp110 - beta_1c_p*tmp132 - beta_1s_p*tmp113 - beta_1s_p*tmp91 + lambda_0*tmp67 - lambda_0*tmp76 + lambda_0*tmp86 - lambda_1c*tmp110 + lambda_1c*tmp132 + lambda_1c*tmp152 - lambda_1c*tmp158 - lambda_1c*tmp71 + lambda_1s*tmp113 + lambda_1s*tmp138 - lambda_1s*tmp156 + lambda_1s*tmp83 - lambda_1s*tmp91 + mu_z*tmp76 - mu_z*tmp86 + q_bar_h*tmp110 - q_bar_h*tmp132 - q_bar_h*tmp152 + q_bar_h*tmp158 - theta_0*tmp121 + tmp0*tmp101 - tmp0*tmp109 - tmp0*tmp114 - tmp0*tmp128 - tmp0*tmp146 + tmp0*tmp151 + tmp0*tmp154 + tmp0*tmp80 - tmp100*tmp145 + tmp100*tmp153 + tmp100*tmp76 - tmp100*tmp86 + tmp101*tmp3 + tmp102*tmp107 - tmp102*tmp130 - tmp107*tmp122 + tmp108*tmp147 - tmp108*tmp153 + tmp108*tmp86 - tmp108*tmp99 - tmp109*tmp3 - tmp113*tmp117 - tmp114*tmp3 + tmp115*tmp127 - tmp115*tmp147 + tmp115*tmp99 - tmp116*tmp145 + tmp116*tmp153 + tmp116*tmp76 - tmp116*tmp86 - tmp117*tmp138 + tmp117*tmp156 + tmp117*tmp91 + tmp122*tmp130 + tmp127*tmp133 - tmp128*tmp3 - tmp128 - tmp131*tmp147 + tmp131*tmp153 - tmp131*tmp86 + tmp131*tmp99 - tmp133*tmp147 + tmp133*tmp157 + tmp133*tmp99 + tmp134*tmp137 + tmp134*tmp139 + tmp141*tmp93 - tmp142*tmp144 - tmp146*tmp3 + tmp148*tmp149 + tmp151*tmp3 + tmp154*tmp3 + tmp3*tmp80 + tmp78 + tmp80 - tmp90 - tmp95 - tmp96*tmp97)
    out[1] = -tmp201*(beta_1c*tmp177 - beta_1c*tmp182 + beta_1s_p*tmp170 - beta_1s_p*tmp177 + beta_1s_p*tmp182 - lambda_0*tmp113 + lambda_0*tmp91 + lambda_1s*tmp169 + lambda_1s*tmp170 - lambda_1s*tmp179 + mu_x*tmp189 - mu_x*tmp78 - mu_x*tmp80 + mu_x*tmp90 + mu_x*tmp95 + mu_z*tmp113 - mu_z*tmp91 + theta_1s*tmp179 + tmp116*tmp200 - tmp117*tmp170 + tmp117*tmp179 + tmp131*tmp200 + tmp163*tmp174 - tmp171 - tmp172 - tmp175*tmp176 - tmp175*tmp180 + tmp176*tmp190 - tmp180*tmp181 + tmp180*tmp188 + tmp180*tmp190 + tmp181*tmp185 + tmp183*tmp184 - tmp183*tmp186 - tmp185*tmp188 - tmp187*tmp81 + tmp191*tmp194 - tmp195*tmp196 - tmp196*tmp197 + tmp198*tmp81)
    out[2] = -tmp201*(beta_1c_p*tmp170 - beta_1c_p*tmp177 + beta_1c_p*tmp182 - beta_1s*tmp177 + beta_1s*tmp182 + lambda_0*tmp110 - lambda_0*tmp132 + lambda_1c*tmp170 - lambda_1c*tmp179 + lambda_1c*tmp203 + mu_x*tmp187 - mu_x*tmp198 - mu_z*tmp110 + mu_z*tmp132 - q_bar_h*tmp170 + q_bar_h*tmp179 + theta_1c*tmp179 + tmp100*tmp212 - tmp108*tmp212 - tmp163*tmp204 + tmp171*tmp196 - tmp172*tmp196 - tmp180*tmp207 + tmp180*tmp208 + tmp184*tmp209 - tmp185*tmp205 + tmp185*tmp207 - tmp185*tmp208 + tmp185*tmp210 - tmp186*tmp209 + tmp189*tmp81 + tmp194*tmp211 + tmp195 - tmp197 - tmp205*tmp206 + tmp206*tmp210 - tmp78*tmp81 - tmp80*tmp81 + tmp81*tmp90 + tmp81*tmp95)
    jacobian[0, 0] = tmp159*(lambda_0*tmp225*tmp66 + lambda_0*tmp233*tmp239 + lambda_1s*tmp244*tmp250 - mu_z*tmp254 + mu_z*tmp272 - theta_0*tmp119*tmp255 - tmp0*tmp256 + tmp0*tmp263 - tmp0*tmp269 - tmp0*tmp281 + tmp0*tmp289 + tmp0*tmp290 - tmp100*tmp254 + tmp100*tmp272 + tmp102*tmp116*tmp249 - tmp105*tmp252*tmp89 - tmp108*tmp272 + tmp108*tmp291 - tmp115*tmp262 - tmp115*tmp279 - tmp116*tmp254 + tmp116*tmp272 - tmp116*tmp291 + tmp119*tmp251*tmp253 + tmp131*tmp272 - tmp131*tmp293 + tmp131*tmp295 - tmp133*tmp262 - tmp133*tmp279 + tmp133*tmp287 - tmp133*tmp293 + tmp133*tmp294 + tmp133*tmp295 + tmp137*tmp270 + tmp139*tmp270 + tmp140*tmp253*tmp266 - tmp144*tmp268 + tmp144*tmp273 + 3.0*tmp145 + tmp149*tmp255 + tmp149*tmp285 - 3.0*tmp153 + tmp173*tmp232*tmp233 - tmp208*tmp273*tmp81 - tmp239*tmp240 + tmp239*tmp245 - tmp240*tmp241 + tmp241*tmp245 - tmp242*tmp244 - tmp246*tmp249 + tmp246*tmp259 + tmp249*tmp257 + tmp249*tmp274 - tmp251*tmp252 + tmp252*tmp260 + tmp255*tmp271 - tmp255*tmp286 - tmp256*tmp3 - tmp256 - tmp257*tmp259 - tmp259*tmp274 - tmp262*tmp265 - tmp262*tmp280 + tmp262*tmp288 + tmp262*tmp292 + tmp263*tmp3 + tmp263 + tmp265*tmp279 - tmp266*tmp267 + tmp268*tmp282 - tmp268*tmp284 - tmp269*tmp3 - tmp271*tmp285 - tmp273*tmp282 + tmp273*tmp284 + tmp275*tmp276 - tmp275*tmp283 + tmp276*tmp277 - tmp277*tmp283 + tmp279*tmp280 - tmp279*tmp288 - tmp279*tmp292 + tmp280*tmp287 - tmp280*tmp294 - tmp281*tmp3 + tmp285*tmp286 - tmp287*tmp288 + tmp288*tmp294 + tmp289*tmp3 + tmp290*tmp3 + tmp67 - tmp76 + tmp86 - 384.0*tmp136*tmp264/(tmp135*tmp135))
    jacobian[0, 1] = tmp159*(tmp113 + tmp138 - tmp156 + tmp83 - tmp91)
    jacobian[0, 2] = tmp159*(N_b*a_0*c*mu_y*s_Omega*tmp1*tmp105*tmp126*tmp72*tmp73 - tmp158 - tmp296 - tmp71)
    jacobian[1, 0] = -tmp201*(-tmp113 + tmp164*tmp82 + tmp174*tmp298 + tmp191*tmp306 + tmp211*(-tmp234 + tmp235 + tmp236) + tmp250*tmp304 + tmp297*tmp299 + tmp297*tmp301 + tmp297*tmp302 + tmp299*tmp305 + tmp301*tmp305 + tmp302*tmp305 + tmp303*tmp82 + tmp91)
    jacobian[1, 1] = -tmp201*(tmp169 + tmp307)
    jacobian[1, 2] = tmp308
    jacobian[2, 0] = -tmp201*(-tmp164*tmp70 + tmp191*(tmp234 - tmp235 + tmp237) - tmp192*tmp304 - tmp204*tmp298 + tmp211*tmp306 + tmp296 + tmp299*tmp309 + tmp299*tmp310 + tmp301*tmp309 + tmp301*tmp310 + tmp302*tmp309 + tmp302*tmp310 - tmp303*tmp70)
    jacobian[2, 1] = tmp308
    jacobian[2, 2] = -tmp201*(tmp203 + tmp307)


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
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        residual: (6,) float64, written: (flap equations x 3, L^-1 lambda - forcing x 3)
        jacobian: (6, 6) float64, written: d residual / d (beta_0, beta_1c, beta_1s, lambda_0, lambda_1s, lambda_1c)

    Operations after cse: 1773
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
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = 1.0/(I_beta)
    tmp1 = e*tmp0
    tmp2 = M_beta*tmp1
    tmp3 = K_beta*tmp0/(Omega*Omega) + tmp2
    tmp4 = tmp3 + 1.0
    tmp5 = (e*e)
    tmp6 = (1.0/4.0)*tmp5
    tmp7 = (R*R)
    tmp8 = a_0*c
    tmp9 = rho*tmp8
    tmp10 = tmp0*tmp9
    tmp11 = tmp10*tmp7
    tmp12 = tmp11*tmp6
    tmp13 = mu_x*tmp12
    tmp14 = (1.0/8.0)*mu_x
    tmp15 = (e*e*e)
    tmp16 = R*tmp10
    tmp17 = tmp15*tmp16
    tmp18 = (R*R*R)
    tmp19 = tmp1*tmp18*tmp9
    tmp20 = tmp14*tmp19
    tmp21 = -tmp13 + tmp14*tmp17 + tmp20
    tmp22 = mu_y*s_Omega
    tmp23 = (1.0/8.0)*tmp22
    tmp24 = (1.0/8.0)*tmp19
    tmp25 = tmp22*tmp24
    tmp26 = (1.0/4.0)*a_0*c*mu_y*rho*s_Omega*tmp0*tmp5*tmp7 - tmp17*tmp23 - tmp25
    tmp27 = (R*R*R*R)
    tmp28 = tmp10*tmp27
    tmp29 = (1.0/6.0)*tmp28
    tmp30 = (1.0/8.0)*tmp28
    tmp31 = theta_0*tmp30
    tmp32 = theta_tw*tmp28
    tmp33 = (e*e*e*e)
    tmp34 = tmp10*tmp33
    tmp35 = (1.0/24.0)*tmp34
    tmp36 = (1.0/4.0)*tmp19
    tmp37 = mu_x*tmp29
    tmp38 = (mu_x*mu_x)
    tmp39 = (mu_y*mu_y)
    tmp40 = (1.0/12.0)*tmp15
    tmp41 = tmp16*tmp40
    tmp42 = (1.0/12.0)*tmp32
    tmp43 = 1.0/(R)
    tmp44 = tmp22*tmp29
    tmp45 = tmp38*tmp5
    tmp46 = tmp11*tmp45
    tmp47 = (1.0/8.0)*theta_0
    tmp48 = tmp39*tmp5
    tmp49 = tmp11*tmp48
    tmp50 = mu_x*tmp41
    tmp51 = p_bar_h*s_Omega
    tmp52 = mu_x*tmp28
    tmp53 = (1.0/12.0)*tmp52
    tmp54 = tmp22*tmp28
    tmp55 = (1.0/12.0)*tmp54
    tmp56 = (1.0/24.0)*tmp17
    tmp57 = theta_tw*tmp56
    tmp58 = tmp22*tmp41
    tmp59 = mu_x*tmp56
    tmp60 = tmp22*tmp56
    tmp61 = -mu_x*tmp36 + tmp37 + tmp50
    tmp62 = mu_x*mu_y
    tmp63 = s_Omega*tmp62
    tmp64 = tmp30*tmp63
    tmp65 = tmp36*tmp63
    tmp66 = (1.0/8.0)*tmp11*tmp5*tmp63
    tmp67 = tmp3 + tmp64 - tmp65 + tmp66
    tmp68 = (1.0/3.0)*tmp19
    tmp69 = (1.0/16.0)*tmp28
    tmp70 = tmp39*tmp69
    tmp71 = tmp38*tmp69
    tmp72 = (1.0/16.0)*tmp11
    tmp73 = tmp48*tmp72
    tmp74 = tmp45*tmp72
    tmp75 = -tmp24*tmp38 + tmp24*tmp39 - tmp70 + tmp71 - tmp73 + tmp74
    tmp76 = tmp12 + tmp30 - tmp35 - tmp68 + tmp75
    tmp77 = 2.0*tmp51
    tmp78 = theta_1c*tmp30
    tmp79 = (1.0/6.0)*tmp19
    tmp80 = (3.0/16.0)*tmp28
    tmp81 = theta_1c*tmp39
    tmp82 = (1.0/3.0)*theta_0
    tmp83 = (1.0/4.0)*tmp54
    tmp84 = (1.0/4.0)*tmp22
    tmp85 = (1.0/12.0)*tmp34
    tmp86 = (1.0/2.0)*tmp19
    tmp87 = tmp22*tmp86
    tmp88 = tmp12*tmp22
    tmp89 = (1.0/6.0)*theta_0
    tmp90 = tmp17*tmp89
    tmp91 = theta_1s*tmp30
    tmp92 = p_bar_h_p*s_Omega
    tmp93 = (1.0/4.0)*a_0*c*e*mu_y*rho*s_Omega*tmp0*tmp18 - tmp44 - tmp58
    tmp94 = -tmp12 - tmp30 + tmp35 + tmp68 + tmp75
    tmp95 = tmp3 - tmp64 + tmp65 - tmp66
    tmp96 = (1.0/4.0)*tmp52
    tmp97 = (1.0/4.0)*mu_x
    tmp98 = theta_1s*tmp38
    tmp99 = mu_x*tmp86
    tmp100 = (lambda_0*lambda_0)
    tmp101 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp102 = tmp38 + tmp39
    tmp103 = tmp102/tmp101
    tmp104 = 1.0 - ((0.0) if (tmp103 <= 0.0) else (1.0) if (tmp103 >= 9.0/16.0) else ((256.0/27.0)*(tmp102*tmp102)/(tmp101*tmp101) - 8192.0/729.0*(tmp102*tmp102*tmp102)/(tmp101*tmp101*tmp101)))
    tmp105 = (tmp104*tmp104)
    tmp106 = tmp100 + 1.0/1000000000000000000000000.0
    tmp107 = 1.0/(tmp106)
    tmp108 = lambda_0*mu_z*tmp107
    tmp109 = (tmp108 <= 3.0/2.0)
    tmp110 = (tmp108 >= 2.0)
    tmp111 = 2.0*tmp108 - 3.0
    tmp112 = (tmp111*tmp111)
    tmp113 = 1.0 - ((0.0) if tmp109 else (1.0) if tmp110 else (-2.0*(tmp111*tmp111*tmp111) + 3.0*tmp112))
    tmp114 = (tmp113*tmp113)
    tmp115 = (tmp108 <= 3.0/20.0)
    tmp116 = (tmp108 >= 7.0/20.0)
    tmp117 = 5.0*tmp108 - 3.0/4.0
    tmp118 = (tmp117*tmp117)
    tmp119 = -2.0*(tmp117*tmp117*tmp117) + 3.0*tmp118
    tmp120 = ((0.0) if tmp115 else (1.0) if tmp116 else ((tmp119*tmp119)))
    tmp121 = tmp105*tmp114*tmp120
    tmp122 = lambda_0 - mu_z
    tmp123 = (tmp122*tmp122) + 1.0/1000000000000000000000000.0
    tmp124 = tmp100*tmp121 + tmp123
    tmp125 = math.sqrt(tmp124)
    tmp126 = tmp102 + tmp124
    tmp127 = math.sqrt(tmp126)
    tmp128 = tmp125 + tmp127
    tmp129 = 1.0/(tmp128*tmp128)
    tmp130 = 4096.0*tmp129
    tmp131 = tmp130*tmp38
    tmp132 = tmp130*tmp39
    tmp133 = (math.pi*math.pi)
    tmp134 = tmp129*tmp133
    tmp135 = 225.0*tmp134
    tmp136 = tmp135*tmp38
    tmp137 = tmp135*tmp39
    tmp138 = -tmp131 - tmp132 + tmp136 + tmp137 + 4096.0
    tmp139 = 1.0/(tmp138)
    tmp140 = math.sqrt(tmp102 + tmp123)
    tmp141 = (tmp108 <= 2.0)
    tmp142 = (tmp108 >= 3.0)
    tmp143 = tmp108 - 2.0
    tmp144 = (tmp143*tmp143)
    tmp145 = 1.0 - ((0.0) if tmp141 else (1.0) if tmp142 else (-2.0*(tmp143*tmp143*tmp143) + 3.0*tmp144))
    tmp146 = ((0.0) if tmp115 else (1.0) if tmp116 else (tmp119))
    tmp147 = tmp104*tmp146
    tmp148 = tmp145*tmp147
    tmp149 = 1.0 - tmp148
    tmp150 = tmp108 - 1.0
    tmp151 = (tmp108 < 1.0)
    tmp152 = ((2.0*(tmp150*tmp150)) if tmp151 else (0.0))
    tmp153 = 3.0*tmp108 + 1.0
    tmp154 = (tmp153*tmp153)
    tmp155 = tmp152 - 2.0/49.0*tmp154
    tmp156 = math.sqrt((tmp155*tmp155) + 1.0/2500.0)
    tmp157 = (1.0/2.0)*tmp152 + (1.0/49.0)*tmp154 + (1.0/2.0)*tmp156
    tmp158 = abs(lambda_0)
    tmp159 = (1.0/2.0)*tmp157*tmp158
    tmp160 = tmp140*tmp149 + tmp148*tmp159
    tmp161 = 8192.0*tmp139
    tmp162 = tmp160*tmp161
    tmp163 = tmp129*tmp162
    tmp164 = -8192.0*tmp139*tmp160 + tmp163*tmp38 + tmp163*tmp39
    tmp165 = (R_over_h*R_over_h)
    tmp166 = tmp102 + tmp106
    tmp167 = tmp165/tmp166
    tmp168 = -1.0/16.0*tmp100*tmp167 + 1.0
    tmp169 = 1.0/(math.pi)
    tmp170 = N_b*tmp169*tmp8
    tmp171 = tmp170*tmp43
    tmp172 = (1.0/4.0)*tmp171
    tmp173 = 1.0/(tmp18)
    tmp174 = tmp170*tmp173
    tmp175 = tmp174*tmp6
    tmp176 = 1.0/(tmp27)
    tmp177 = tmp170*tmp176
    tmp178 = tmp15*tmp177*tmp89
    tmp179 = (1.0/8.0)*tmp171
    tmp180 = mu_x*tmp179
    tmp181 = R**(-5.0)
    tmp182 = tmp170*tmp181*tmp33
    tmp183 = (1.0/8.0)*theta_tw
    tmp184 = tmp182*tmp183
    tmp185 = 1.0/(tmp7)
    tmp186 = e*tmp170*tmp185
    tmp187 = tmp186*tmp97
    tmp188 = (1.0/4.0)*theta_0*tmp186
    tmp189 = tmp179*tmp22
    tmp190 = tmp174*tmp183
    tmp191 = tmp175*tmp22
    tmp192 = tmp174*tmp5
    tmp193 = tmp14*tmp192
    tmp194 = tmp192*tmp23
    tmp195 = (1.0/4.0)*N_b*a_0*beta_1c*c*mu_x*tmp169*tmp173*tmp5 + (1.0/4.0)*N_b*a_0*beta_1s*c*e*mu_y*s_Omega*tmp169*tmp185 + (1.0/4.0)*N_b*a_0*c*lambda_0*tmp169*tmp173*tmp5 + (1.0/8.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*tmp169*tmp173*tmp5 + (1.0/8.0)*N_b*a_0*c*lambda_1s*mu_x*tmp169*tmp173*tmp5 + (1.0/8.0)*N_b*a_0*c*mu_x*p_bar_h*s_Omega*tmp169*tmp43 + (1.0/4.0)*N_b*a_0*c*mu_x*theta_1s*tmp169*tmp43 + (1.0/8.0)*N_b*a_0*c*mu_y*q_bar_h*s_Omega*tmp169*tmp43 + (1.0/4.0)*N_b*a_0*c*mu_y*s_Omega*theta_1c*tmp169*tmp43 + (1.0/4.0)*N_b*a_0*c*mu_z*tmp169*tmp43 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp169*tmp38*tmp43 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp169*tmp39*tmp43 + (1.0/6.0)*N_b*a_0*c*theta_0*tmp169*tmp43 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp169*tmp38*tmp43 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp169*tmp39*tmp43 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp169*tmp43 - beta_1c*tmp187 - beta_1s*tmp191 - lambda_0*tmp172 - lambda_1c*tmp189 - lambda_1s*tmp180 - mu_x*theta_1s*tmp175 - mu_z*tmp175 - q_bar_h*tmp194 - theta_1c*tmp175*tmp22 - tmp178 - tmp184 - tmp188*tmp38 - tmp188*tmp39 - tmp190*tmp45 - tmp190*tmp48 - tmp193*tmp51
    tmp196 = 1.0/(tmp128)
    tmp197 = 960.0*math.pi*tmp196
    tmp198 = tmp139*tmp197
    tmp199 = mu_x*tmp198
    tmp200 = tmp160*tmp199
    tmp201 = mu_y*tmp198
    tmp202 = s_Omega*tmp201
    tmp203 = tmp160*tmp202
    tmp204 = (mu_x*mu_x*mu_x*mu_x)
    tmp205 = 1.0/(tmp128*tmp128*tmp128*tmp128)
    tmp206 = 8192.0*tmp205
    tmp207 = (mu_y*mu_y*mu_y*mu_y)
    tmp208 = tmp38*tmp39
    tmp209 = tmp205*tmp208
    tmp210 = 450.0*tmp134
    tmp211 = 450.0*tmp133
    tmp212 = tmp205*tmp211
    tmp213 = 900.0*tmp133
    tmp214 = -tmp204*tmp206 + tmp204*tmp212 - tmp206*tmp207 + tmp207*tmp212 + tmp209*tmp213 - 16384.0*tmp209 + tmp210*tmp38 + tmp210*tmp39 + 8192.0
    tmp215 = 1.0/(tmp214)
    tmp216 = 1.0/(tmp127)
    tmp217 = tmp125*tmp216
    tmp218 = lambda_0*tmp217 + tmp127
    tmp219 = tmp215*tmp218
    tmp220 = tmp219*tmp62
    tmp221 = 8192.0*tmp129
    tmp222 = tmp220*tmp221
    tmp223 = tmp135*tmp220
    tmp224 = tmp222 - tmp223
    tmp225 = 4096.0*tmp215
    tmp226 = tmp218*tmp225
    tmp227 = s_Omega*tmp226
    tmp228 = s_Omega*tmp136
    tmp229 = -4096.0*s_Omega*tmp129*tmp215*tmp218*tmp38 + s_Omega*tmp132*tmp219 + tmp219*tmp228 + tmp227
    tmp230 = tmp201*tmp218
    tmp231 = (1.0/16.0)*tmp171
    tmp232 = s_Omega*tmp231
    tmp233 = (1.0/16.0)*tmp182
    tmp234 = (1.0/12.0)*tmp171
    tmp235 = mu_y*tmp234
    tmp236 = beta_1c*tmp232
    tmp237 = theta_1s*tmp232
    tmp238 = mu_x*s_Omega
    tmp239 = (1.0/8.0)*lambda_0
    tmp240 = tmp171*tmp239
    tmp241 = tmp177*tmp40
    tmp242 = mu_y*tmp241
    tmp243 = (1.0/12.0)*tmp186
    tmp244 = s_Omega*tmp243
    tmp245 = s_Omega*tmp233
    tmp246 = (1.0/32.0)*tmp171
    tmp247 = tmp246*tmp38
    tmp248 = s_Omega*tmp247
    tmp249 = tmp171*tmp89
    tmp250 = s_Omega*tmp180
    tmp251 = theta_tw*tmp179
    tmp252 = beta_1s*tmp231
    tmp253 = theta_1c*tmp231
    tmp254 = tmp246*tmp39
    tmp255 = s_Omega*tmp254
    tmp256 = (1.0/48.0)*tmp182
    tmp257 = s_Omega*tmp256
    tmp258 = (3.0/32.0)*tmp171
    tmp259 = (3.0/32.0)*tmp174
    tmp260 = (1.0/16.0)*tmp192
    tmp261 = tmp260*tmp62
    tmp262 = (1.0/32.0)*tmp174
    tmp263 = tmp262*tmp48
    tmp264 = s_Omega*tmp263
    tmp265 = tmp192*tmp239
    tmp266 = tmp262*tmp45
    tmp267 = s_Omega*tmp266
    tmp268 = -4096.0*tmp129*tmp215*tmp218*tmp39 + tmp131*tmp219 + tmp137*tmp219 + tmp226
    tmp269 = s_Omega*tmp222 - s_Omega*tmp223
    tmp270 = tmp199*tmp218
    tmp271 = mu_x*tmp234
    tmp272 = tmp260*tmp63
    tmp273 = tmp30 + tmp35 - tmp79
    tmp274 = tmp115 or tmp116
    tmp275 = mu_z*tmp100/(tmp106*tmp106)
    tmp276 = 10.0*mu_z*tmp107 - 20.0*tmp275
    tmp277 = tmp118*(15.0*mu_z*tmp107 - 30.0*tmp275)
    tmp278 = tmp104*tmp145*((0.0) if tmp274 else (3.0*tmp117*tmp276 - 2.0*tmp277))
    tmp279 = 2.0*mu_z*tmp107 - 4.0*tmp275
    tmp280 = ((0.0) if tmp141 or tmp142 else (3.0*tmp143*tmp279 - 2.0*tmp144*(3.0*mu_z*tmp107 - 6.0*tmp275)))
    tmp281 = (1.0/2.0)*tmp148
    tmp282 = ((2.0*tmp150*tmp279) if tmp151 else (0.0))
    tmp283 = 6.0*mu_z*tmp107 - 12.0*tmp275
    tmp284 = tmp153*tmp283
    tmp285 = tmp122*tmp149/tmp140 + tmp140*(tmp104*tmp146*tmp280 - tmp278) - tmp147*tmp159*tmp280 + tmp157*tmp281*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp158*tmp281*((1.0/4.0)*tmp155*(2.0*tmp282 - 4.0/49.0*tmp284)/tmp156 + (1.0/2.0)*tmp282 + (1.0/49.0)*tmp284) + tmp159*tmp278
    tmp286 = 1.0/(tmp138*tmp138)
    tmp287 = 1.0/(tmp128*tmp128*tmp128)
    tmp288 = tmp100*tmp105
    tmp289 = lambda_0*tmp121 - tmp113*tmp120*tmp288*((0.0) if tmp109 or tmp110 else (3.0*tmp111*(4.0*mu_z*tmp107 - 8.0*tmp275) - 2.0*tmp112*tmp283)) + (1.0/2.0)*tmp114*tmp288*((0.0) if tmp274 else (tmp119*(6.0*tmp117*tmp276 - 4.0*tmp277))) + tmp122
    tmp290 = tmp289/tmp125
    tmp291 = tmp216*tmp289
    tmp292 = -2.0*tmp290 - 2.0*tmp291
    tmp293 = tmp287*tmp292
    tmp294 = 4096.0*tmp293
    tmp295 = tmp293*tmp38
    tmp296 = 225.0*tmp133
    tmp297 = tmp295*tmp296
    tmp298 = tmp293*tmp39
    tmp299 = tmp296*tmp298
    tmp300 = tmp294*tmp38 + tmp294*tmp39 - tmp297 - tmp299
    tmp301 = tmp129*tmp161*tmp285
    tmp302 = tmp286*tmp300
    tmp303 = tmp160*tmp302
    tmp304 = 8192.0*tmp129*tmp303
    tmp305 = -tmp290 - tmp291
    tmp306 = lambda_1s*tmp22
    tmp307 = 960.0*math.pi*tmp129*tmp139*tmp305
    tmp308 = -lambda_0*tmp125*tmp289/tmp126**(3.0/2.0) + lambda_0*tmp216*tmp290 + tmp217 + tmp291
    tmp309 = tmp215*tmp308
    tmp310 = tmp309*tmp62
    tmp311 = tmp221*tmp310
    tmp312 = tmp135*tmp310
    tmp313 = tmp220*tmp293
    tmp314 = 8192.0*tmp313
    tmp315 = 1.0/(tmp214*tmp214)
    tmp316 = tmp128**(-5.0)
    tmp317 = -4.0*tmp290 - 4.0*tmp291
    tmp318 = tmp316*tmp317
    tmp319 = tmp211*tmp318
    tmp320 = 8192.0*tmp204*tmp316*tmp317 - tmp204*tmp319 + 8192.0*tmp207*tmp316*tmp317 - tmp207*tmp319 - tmp208*tmp213*tmp318 - tmp211*tmp295 - tmp211*tmp298 + 16384.0*tmp316*tmp317*tmp38*tmp39
    tmp321 = tmp218*tmp315*tmp320
    tmp322 = tmp321*tmp62
    tmp323 = tmp221*tmp322
    tmp324 = tmp296*tmp313
    tmp325 = tmp135*tmp322
    tmp326 = tmp225*tmp308
    tmp327 = 4096.0*tmp321
    tmp328 = lambda_0*tmp308
    tmp329 = lambda_0*tmp218
    tmp330 = mu_y*tmp329
    tmp331 = tmp197*tmp302
    tmp332 = mu_x*tmp329
    residual[0] = (1.0/12.0)*R*a_0*c*lambda_0*rho*tmp0*tmp15 + (1.0/24.0)*R*a_0*c*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp15 + (1.0/24.0)*R*a_0*c*lambda_1s*mu_x*rho*tmp0*tmp15 + (1.0/8.0)*a_0*c*e*mu_x*p_bar_h*rho*s_Omega*tmp0*tmp18 + (1.0/4.0)*a_0*c*e*mu_x*rho*theta_1s*tmp0*tmp18 + (1.0/8.0)*a_0*c*e*mu_y*q_bar_h*rho*s_Omega*tmp0*tmp18 + (1.0/4.0)*a_0*c*e*mu_y*rho*s_Omega*theta_1c*tmp0*tmp18 + (1.0/4.0)*a_0*c*e*mu_z*rho*tmp0*tmp18 + (1.0/4.0)*a_0*c*e*rho*theta_0*tmp0*tmp18*tmp38 + (1.0/4.0)*a_0*c*e*rho*theta_0*tmp0*tmp18*tmp39 + (1.0/6.0)*a_0*c*e*rho*theta_0*tmp0*tmp18 + (1.0/8.0)*a_0*c*e*rho*theta_tw*tmp0*tmp18*tmp38 + (1.0/8.0)*a_0*c*e*rho*theta_tw*tmp0*tmp18*tmp39 + (1.0/8.0)*a_0*c*e*rho*theta_tw*tmp0*tmp18 + (1.0/6.0)*a_0*c*lambda_0*rho*tmp0*tmp27 + (1.0/12.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp27 + (1.0/12.0)*a_0*c*lambda_1s*mu_x*rho*tmp0*tmp27 + beta_0*tmp4 + beta_1c*tmp21 + beta_1s*tmp26 - 1.0/40.0*e**5.0*theta_tw*tmp10*tmp43 - lambda_0*tmp36 - lambda_1c*tmp25 - lambda_1s*tmp20 - mu_z*tmp29 - mu_z*tmp41 - q_bar_h*tmp55 - q_bar_h*tmp60 - theta_0*tmp35 - theta_1c*tmp44 - theta_1c*tmp58 - theta_1s*tmp37 - theta_1s*tmp50 - tmp31*tmp38 - tmp31*tmp39 - tmp31 - 1.0/10.0*tmp32 - tmp38*tmp42 - tmp38*tmp57 - tmp39*tmp42 - tmp39*tmp57 - tmp46*tmp47 - tmp47*tmp49 - tmp51*tmp53 - tmp51*tmp59
    residual[1] = (1.0/4.0)*a_0*c*e*mu_x*mu_y*rho*s_Omega*theta_1s*tmp0*tmp18 + (1.0/2.0)*a_0*c*e*mu_y*mu_z*rho*s_Omega*tmp0*tmp18 + (1.0/2.0)*a_0*c*e*mu_y*rho*s_Omega*theta_0*tmp0*tmp18 + (1.0/3.0)*a_0*c*e*mu_y*rho*s_Omega*theta_tw*tmp0*tmp18 + (1.0/6.0)*a_0*c*e*q_bar_h*rho*tmp0*tmp18 + (1.0/8.0)*a_0*c*e*rho*theta_1c*tmp0*tmp18*tmp38 + (3.0/8.0)*a_0*c*e*rho*theta_1c*tmp0*tmp18*tmp39 + (1.0/6.0)*a_0*c*e*rho*theta_1c*tmp0*tmp18 + (1.0/4.0)*a_0*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp27 + (1.0/4.0)*a_0*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp5*tmp7 + (1.0/8.0)*a_0*c*lambda_1c*rho*tmp0*tmp27 + (1.0/24.0)*a_0*c*lambda_1c*rho*tmp0*tmp33 + beta_0*tmp61 + beta_1c*tmp67 + beta_1s*tmp76 - lambda_0*tmp87 - lambda_1c*tmp79 - mu_z*tmp83 - mu_z*tmp88 - q_bar_h*tmp30 - q_bar_h*tmp35 - q_bar_h_p*tmp2 - q_bar_h_p - theta_1c*tmp35 - 3.0/16.0*theta_1c*tmp49 - theta_1c*tmp71 - theta_1c*tmp74 - theta_1s*tmp66 - theta_tw*tmp22*tmp85 - tmp2*tmp77 - tmp22*tmp90 - tmp32*tmp84 - tmp54*tmp82 - tmp63*tmp91 - tmp77 - tmp78 - tmp80*tmp81
    residual[2] = 2.0*M_beta*e*q_bar_h*tmp0 + (1.0/4.0)*a_0*c*e*mu_x*mu_y*rho*s_Omega*theta_1c*tmp0*tmp18 + (1.0/2.0)*a_0*c*e*mu_x*mu_z*rho*tmp0*tmp18 + (1.0/2.0)*a_0*c*e*mu_x*rho*theta_0*tmp0*tmp18 + (1.0/3.0)*a_0*c*e*mu_x*rho*theta_tw*tmp0*tmp18 + (1.0/6.0)*a_0*c*e*p_bar_h*rho*s_Omega*tmp0*tmp18 + (3.0/8.0)*a_0*c*e*rho*theta_1s*tmp0*tmp18*tmp38 + (1.0/8.0)*a_0*c*e*rho*theta_1s*tmp0*tmp18*tmp39 + (1.0/6.0)*a_0*c*e*rho*theta_1s*tmp0*tmp18 + (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*tmp0*tmp27 + (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*tmp0*tmp5*tmp7 + (1.0/8.0)*a_0*c*lambda_1s*rho*tmp0*tmp27 + (1.0/24.0)*a_0*c*lambda_1s*rho*tmp0*tmp33 + beta_0*tmp93 + beta_1c*tmp94 + beta_1s*tmp95 - lambda_0*tmp99 - lambda_1s*tmp79 - mu_x*theta_tw*tmp85 - mu_x*tmp90 - mu_z*tmp13 - mu_z*tmp96 + 2.0*q_bar_h - theta_1c*tmp66 - theta_1s*tmp35 - 3.0/16.0*theta_1s*tmp46 - theta_1s*tmp70 - theta_1s*tmp73 - tmp2*tmp92 - tmp30*tmp51 - tmp32*tmp97 - tmp35*tmp51 - tmp52*tmp82 - tmp63*tmp78 - tmp80*tmp98 - tmp91 - tmp92
    residual[3] = -lambda_0*tmp164 + lambda_1c*tmp200 - lambda_1s*tmp203 - tmp168*tmp195
    residual[4] = beta_0*tmp235 - beta_0*tmp242 - beta_1c*tmp244 - beta_1c*tmp248 + beta_1c*tmp255 + beta_1c*tmp257 - beta_1c*tmp264 + beta_1c*tmp267 - beta_1s*tmp261 - lambda_0*tmp230 + lambda_1c*tmp224 - lambda_1s*tmp229 - lambda_1s*tmp232 + lambda_1s*tmp245 - mu_z*s_Omega*tmp193 + mu_z*tmp250 + p_bar_h*tmp231 - p_bar_h*tmp233 - s_Omega*theta_1s*tmp259*tmp45 - s_Omega*theta_tw*tmp14*tmp182 + s_Omega*tmp258*tmp98 - theta_1c*tmp261 - theta_1s*tmp245 + theta_1s*tmp255 - theta_1s*tmp264 - tmp178*tmp238 + tmp236 + tmp237 - tmp238*tmp240 + tmp238*tmp249 + tmp238*tmp251 + tmp238*tmp265 + tmp252*tmp62 + tmp253*tmp62
    residual[5] = beta_0*mu_x*tmp241 - beta_0*tmp271 + beta_1c*tmp272 + beta_1s*tmp243 - beta_1s*tmp247 + beta_1s*tmp254 - beta_1s*tmp256 - beta_1s*tmp263 + beta_1s*tmp266 + lambda_0*tmp270 - lambda_1c*tmp231 + lambda_1c*tmp233 - lambda_1c*tmp268 + lambda_1s*tmp269 + mu_z*tmp189 - mu_z*tmp194 + q_bar_h*tmp231 - q_bar_h*tmp233 - theta_1c*tmp233 + theta_1c*tmp247 - theta_1c*tmp259*tmp48 - theta_1c*tmp266 - theta_1s*tmp272 - tmp178*tmp22 - tmp184*tmp22 - tmp22*tmp240 + tmp22*tmp249 + tmp22*tmp251 + tmp22*tmp265 - tmp236*tmp62 + tmp237*tmp62 - tmp252 + tmp253 + tmp258*tmp81
    jacobian[0, 0] = tmp4
    jacobian[0, 1] = tmp21
    jacobian[0, 2] = tmp26
    jacobian[0, 3] = tmp29 - tmp36 + tmp41
    jacobian[0, 4] = -tmp20 + tmp53 + tmp59
    jacobian[0, 5] = -tmp25 + tmp55 + tmp60
    jacobian[1, 0] = tmp61
    jacobian[1, 1] = tmp67
    jacobian[1, 2] = tmp76
    jacobian[1, 3] = tmp83 - tmp87 + tmp88
    jacobian[1, 4] = 0.0
    jacobian[1, 5] = tmp273
    jacobian[2, 0] = tmp93
    jacobian[2, 1] = tmp94
    jacobian[2, 2] = tmp95
    jacobian[2, 3] = tmp13 + tmp96 - tmp99
    jacobian[2, 4] = tmp273
    jacobian[2, 5] = 0.0
    jacobian[3, 0] = 0.0
    jacobian[3, 1] = -tmp168*((1.0/4.0)*N_b*a_0*c*mu_x*tmp169*tmp173*tmp5 - tmp187)
    jacobian[3, 2] = -tmp168*(tmp186*tmp84 - tmp191)
    jacobian[3, 3] = lambda_0*(8192.0*tmp139*tmp285 + 8192.0*tmp160*tmp286*tmp300 - tmp162*tmp295 - tmp162*tmp298 - tmp301*tmp38 - tmp301*tmp39 - tmp304*tmp38 - tmp304*tmp39) + 960.0*math.pi*lambda_1c*mu_x*tmp129*tmp139*tmp160*tmp305 + 960.0*math.pi*lambda_1c*mu_x*tmp139*tmp196*tmp285 + 960.0*math.pi*lambda_1c*mu_x*tmp160*tmp196*tmp286*tmp300 - lambda_1s*tmp202*tmp285 - tmp160*tmp306*tmp307 - tmp164 - tmp168*((1.0/4.0)*N_b*a_0*c*tmp169*tmp173*tmp5 - tmp172) - tmp195*((1.0/8.0)*(lambda_0*lambda_0*lambda_0)*tmp165/(tmp166*tmp166) - tmp167*tmp239) - tmp197*tmp303*tmp306
    jacobian[3, 4] = -tmp168*((1.0/8.0)*N_b*a_0*c*mu_x*tmp169*tmp173*tmp5 - tmp180) - tmp203
    jacobian[3, 5] = -tmp168*((1.0/8.0)*N_b*a_0*c*mu_y*s_Omega*tmp169*tmp173*tmp5 - tmp189) + tmp200
    jacobian[4, 0] = tmp235 - tmp242
    jacobian[4, 1] = tmp232 - tmp244 - tmp248 + tmp255 + tmp257 - tmp264 + tmp267
    jacobian[4, 2] = tmp231*tmp62 - tmp261
    jacobian[4, 3] = (1.0/8.0)*N_b*a_0*c*mu_x*s_Omega*tmp169*tmp173*tmp5 + lambda_1c*(tmp311 - tmp312 + tmp314 + tmp323 - tmp324 - tmp325) + lambda_1s*(4096.0*s_Omega*tmp129*tmp215*tmp308*tmp38 + 4096.0*s_Omega*tmp129*tmp218*tmp315*tmp320*tmp38 - s_Omega*tmp132*tmp309 - s_Omega*tmp132*tmp321 + 4096.0*s_Omega*tmp215*tmp218*tmp287*tmp292*tmp38 - s_Omega*tmp219*tmp297 - s_Omega*tmp326 - s_Omega*tmp327 - tmp227*tmp298 - tmp228*tmp309 - tmp228*tmp321) - tmp201*tmp328 - tmp230 - tmp250 - tmp307*tmp330 - tmp330*tmp331
    jacobian[4, 4] = (1.0/16.0)*N_b*a_0*c*s_Omega*tmp169*tmp181*tmp33 - tmp229 - tmp232
    jacobian[4, 5] = tmp224
    jacobian[5, 0] = (1.0/12.0)*N_b*a_0*c*mu_x*tmp15*tmp169*tmp176 - tmp271
    jacobian[5, 1] = (1.0/16.0)*N_b*a_0*c*mu_x*mu_y*s_Omega*tmp169*tmp173*tmp5 - tmp232*tmp62
    jacobian[5, 2] = (1.0/12.0)*N_b*a_0*c*e*tmp169*tmp185 + (1.0/32.0)*N_b*a_0*c*tmp169*tmp173*tmp38*tmp5 + (1.0/32.0)*N_b*a_0*c*tmp169*tmp39*tmp43 - tmp231 - tmp247 - tmp256 - tmp263
    jacobian[5, 3] = lambda_1c*(4096.0*tmp129*tmp215*tmp308*tmp39 + 4096.0*tmp129*tmp218*tmp315*tmp320*tmp39 - tmp131*tmp309 - tmp131*tmp321 - tmp137*tmp309 - tmp137*tmp321 + 4096.0*tmp215*tmp218*tmp287*tmp292*tmp39 - tmp219*tmp299 - tmp226*tmp295 - tmp326 - tmp327) + lambda_1s*(s_Omega*tmp311 - s_Omega*tmp312 + s_Omega*tmp314 + s_Omega*tmp323 - s_Omega*tmp324 - s_Omega*tmp325) - tmp189 + tmp194 + tmp199*tmp328 + tmp270 + tmp307*tmp332 + tmp331*tmp332
    jacobian[5, 4] = tmp269
    jacobian[5, 5] = (1.0/16.0)*N_b*a_0*c*tmp169*tmp181*tmp33 - tmp231 - tmp268
