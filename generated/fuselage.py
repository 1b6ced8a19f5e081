# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module fuselage)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.2: fuselage forces and moments from each aircraft's data, at the cg."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'fuselage_loads': 214,
    'fuselage_loads_tabulated': 385,
    'fuselage_flow': 117,
}

# Row labels of the labelled outputs, by 'function.output': the runtime reads
# positions from here (never retyped).
OUTPUT_LABELS = {
    'fuselage_loads.out': ('X', 'Y', 'Z', 'L', 'M', 'N'),
    'fuselage_loads_tabulated.out': ('X', 'Y', 'Z', 'L', 'M', 'N'),
    'fuselage_flow.out': ('u_f', 'v_f', 'w_f', 'alpha_f', 'beta_f', 'downwash', 'immersion', 'window'),
}


@njit(cache=True, fastmath=True)
def fuselage_loads(state, rotor_in, params, out):
    """Fuselage forces and moments, from the polynomial data.

    Reference: Padfield Sec. 3.2.2 (fuselage data at small angles, cross-flow beyond)

    Args:
        state: (12,) float64; rigid-body state (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
        rotor_in: (31,) float64; main-rotor inputs in hub axes. Elements read:
            [0] mu_x [1]: hub velocity along hub x over Omega R
            [1] mu_y [1]: hub velocity along hub y over Omega R
            [2] mu_z [1]: hub velocity down the shaft over Omega R
            [3] lambda_0 [1]: uniform induced inflow down the shaft over Omega R
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [23] V_ref_f [m/s]: airspeed of the fuselage data
            [24] rho_ref_f [kg/m^3]: density of the fuselage data
            [25] X_f0 [N]: c_0 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [26] X_f1 [N/rad]: c_1 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [27] X_f2 [N/rad^2]: c_2 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [28] X_f3 [N/rad^3]: c_3 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [29] Z_f0 [N]: c_0 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [30] Z_f1 [N/rad]: c_1 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [31] Z_f2 [N/rad^2]: c_2 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [32] Z_f3 [N/rad^3]: c_3 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [33] M_f0 [N*m]: c_0 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [34] M_f1 [N*m/rad]: c_1 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [35] M_f2 [N*m/rad^2]: c_2 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [36] M_f3 [N*m/rad^3]: c_3 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
            [37] Y_f0 [N]: c_0 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
            [38] Y_f1 [N/rad]: c_1 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
            [39] Y_f2 [N/rad^2]: c_2 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
            [40] Y_f3 [N/rad^3]: c_3 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
            [41] N_f0 [N*m]: c_0 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
            [42] N_f1 [N*m/rad]: c_1 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
            [43] N_f2 [N*m/rad^2]: c_2 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
            [44] N_f3 [N*m/rad^3]: c_3 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
            [45] Z_f90 [N]: plan-area cross-flow drag at 90 deg, V_ref
            [46] Y_f90 [N]: side-area cross-flow drag at 90 deg, V_ref
            [47] x_fp [m]: plan-area cross-flow force, x from cg
            [48] x_fs [m]: side-area cross-flow force, x from cg
            [49] k_f [1]: downwash at the fuselage / lambda_0 Omega R
            [180] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [181] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [182] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
        out: (6,) float64, written: (X, Y, Z [N], L, M, N [N m]) in body axes about the cg

    Operations after cse: 214
    """
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    Phi = state[6]  # roll_attitude [rad]
    Theta = state[7]  # pitch_attitude [rad]
    Psi = state[8]  # heading [rad]
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    V_ref_f = params[23]  # fuselage_reference_speed [m/s]
    rho_ref_f = params[24]  # fuselage_reference_density [kg/m^3]
    X_f0 = params[25]  # fuselage_x_force_c0 [N]
    X_f1 = params[26]  # fuselage_x_force_c1 [N/rad]
    X_f2 = params[27]  # fuselage_x_force_c2 [N/rad^2]
    X_f3 = params[28]  # fuselage_x_force_c3 [N/rad^3]
    Z_f0 = params[29]  # fuselage_z_force_c0 [N]
    Z_f1 = params[30]  # fuselage_z_force_c1 [N/rad]
    Z_f2 = params[31]  # fuselage_z_force_c2 [N/rad^2]
    Z_f3 = params[32]  # fuselage_z_force_c3 [N/rad^3]
    M_f0 = params[33]  # fuselage_pitching_moment_c0 [N*m]
    M_f1 = params[34]  # fuselage_pitching_moment_c1 [N*m/rad]
    M_f2 = params[35]  # fuselage_pitching_moment_c2 [N*m/rad^2]
    M_f3 = params[36]  # fuselage_pitching_moment_c3 [N*m/rad^3]
    Y_f0 = params[37]  # fuselage_y_force_c0 [N]
    Y_f1 = params[38]  # fuselage_y_force_c1 [N/rad]
    Y_f2 = params[39]  # fuselage_y_force_c2 [N/rad^2]
    Y_f3 = params[40]  # fuselage_y_force_c3 [N/rad^3]
    N_f0 = params[41]  # fuselage_yawing_moment_c0 [N*m]
    N_f1 = params[42]  # fuselage_yawing_moment_c1 [N*m/rad]
    N_f2 = params[43]  # fuselage_yawing_moment_c2 [N*m/rad^2]
    N_f3 = params[44]  # fuselage_yawing_moment_c3 [N*m/rad^3]
    Z_f90 = params[45]  # fuselage_vertical_drag [N]
    Y_f90 = params[46]  # fuselage_side_drag [N]
    x_fp = params[47]  # fuselage_plan_centre_forward [m]
    x_fs = params[48]  # fuselage_side_centre_forward [m]
    k_f = params[49]  # fuselage_downwash_factor [1]
    u_wF = params[180]  # wind_north_at_fuselage [m/s]
    v_wF = params[181]  # wind_east_at_fuselage [m/s]
    w_wF = params[182]  # wind_down_at_fuselage [m/s]
    tmp0 = math.sin(Theta)
    tmp1 = math.cos(Psi)
    tmp2 = math.cos(Theta)
    tmp3 = math.sin(Psi)
    tmp4 = math.sin(gamma_s)
    tmp5 = lambda_0 - mu_z
    tmp6 = tmp5**8.0
    tmp7 = 1.0/(R)
    tmp8 = math.cos(gamma_s)
    tmp9 = h_R*tmp8 - tmp4*x_cg
    tmp10 = Omega*R*k_f*lambda_0*tmp6/(tmp6 + ((((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))) + 1.0e-40)
    tmp11 = tmp0*w_wF - tmp1*tmp2*u_wF + tmp10*tmp4 - tmp2*tmp3*v_wF + u
    tmp12 = tmp11*abs(tmp11)
    tmp13 = X_f0*tmp12
    tmp14 = math.cos(Phi)
    tmp15 = math.sin(Phi)
    tmp16 = tmp1*tmp15
    tmp17 = tmp1*tmp14
    tmp18 = tmp15*tmp3
    tmp19 = tmp2*w_wF
    tmp20 = tmp15*tmp19 + u_wF*(tmp0*tmp16 - tmp14*tmp3) - v + v_wF*(tmp0*tmp18 + tmp17)
    tmp21 = -tmp20
    tmp22 = (tmp21*tmp21)
    tmp23 = tmp10*tmp8 + tmp14*tmp19 + u_wF*(tmp0*tmp17 + tmp18) + v_wF*(tmp0*tmp14*tmp3 - tmp16) - w
    tmp24 = -tmp23
    tmp25 = (tmp11*tmp11) + (tmp24*tmp24)
    tmp26 = tmp22 + tmp25
    tmp27 = math.sqrt(tmp25 + math.exp(-tmp25))
    tmp28 = 0.76604444311897801*tmp27
    tmp29 = math.atan2(tmp24, ((tmp11) if (tmp11 > tmp28) else (tmp28)))
    tmp30 = (tmp29*tmp29)
    tmp31 = (tmp29*tmp29*tmp29)
    tmp32 = 1.0/(tmp27)
    tmp33 = tmp11*tmp32
    tmp34 = 5.7587704831436314*tmp11*tmp32 - 4.411474127809771
    tmp35 = tmp26 + math.exp(-tmp26)
    tmp36 = tmp22/tmp35
    tmp37 = 1.3949308436346985 - 3.3761185149839424*tmp36
    tmp38 = ((1.0) if (tmp33 >= 0.93969262078590843) else (0.0) if (tmp33 <= 0.76604444311897801) else ((tmp34*tmp34*tmp34)*(-86.38155724715447*tmp33 + 6.0*(tmp34*tmp34) + 76.172111917146566)))*((1.0) if (tmp36 <= 0.11697777844051097) else (0.0) if (tmp36 >= 0.41317591116653473) else ((tmp37*tmp37*tmp37)*(50.641777724759135*tmp36 + 6.0*(tmp37*tmp37) - 10.923962654520478)))
    tmp39 = rho/((V_ref_f*V_ref_f)*rho_ref_f)
    tmp40 = tmp21/math.sqrt(tmp35)
    tmp41 = math.asin(((-0.64278760968653925) if (tmp40 < -0.64278760968653925) else (0.64278760968653925) if (tmp40 > 0.64278760968653925) else (tmp40)))
    tmp42 = (tmp41*tmp41)
    tmp43 = (tmp41*tmp41*tmp41)
    tmp44 = tmp11*tmp21
    tmp45 = Y_f90*tmp21*abs(tmp20)
    tmp46 = Y_f0*tmp12 + Y_f1*tmp44 - tmp45
    tmp47 = tmp11*tmp24
    tmp48 = Z_f90*tmp24*abs(tmp23)
    tmp49 = Z_f0*tmp12 + Z_f1*tmp47 - tmp48
    tmp50 = M_f0*tmp12 + M_f1*tmp47 + tmp48*x_fp
    tmp51 = N_f0*tmp12 + N_f1*tmp44 - tmp45*x_fs
    out[0] = tmp39*(tmp13 + tmp38*(-tmp13 + tmp26*(X_f0 + X_f1*tmp29 + X_f2*tmp30 + X_f3*tmp31)))  # X
    out[1] = tmp39*(tmp38*(tmp26*(Y_f0 + Y_f1*tmp41 + Y_f2*tmp42 + Y_f3*tmp43) - tmp46) + tmp46)  # Y
    out[2] = tmp39*(tmp38*(tmp26*(Z_f0 + Z_f1*tmp29 + Z_f2*tmp30 + Z_f3*tmp31) - tmp49) + tmp49)  # Z
    out[3] = 0.0  # L
    out[4] = tmp39*(tmp38*(tmp26*(M_f0 + M_f1*tmp29 + M_f2*tmp30 + M_f3*tmp31) - tmp50) + tmp50)  # M
    out[5] = tmp39*(tmp38*(tmp26*(N_f0 + N_f1*tmp41 + N_f2*tmp42 + N_f3*tmp43) - tmp51) + tmp51)  # N


@njit(cache=True, fastmath=True)
def fuselage_loads_tabulated(state, rotor_in, params, out):
    """Fuselage forces and moments, from the tabulated data.

    Reference: Padfield Sec. 3.2.2 (fuselage data at small angles, cross-flow beyond)

    Args:
        state: (12,) float64; rigid-body state (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
        rotor_in: (31,) float64; main-rotor inputs in hub axes. Elements read:
            [0] mu_x [1]: hub velocity along hub x over Omega R
            [1] mu_y [1]: hub velocity along hub y over Omega R
            [2] mu_z [1]: hub velocity down the shaft over Omega R
            [3] lambda_0 [1]: uniform induced inflow down the shaft over Omega R
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [23] V_ref_f [m/s]: airspeed of the fuselage data
            [24] rho_ref_f [kg/m^3]: density of the fuselage data
            [45] Z_f90 [N]: plan-area cross-flow drag at 90 deg, V_ref
            [46] Y_f90 [N]: side-area cross-flow drag at 90 deg, V_ref
            [47] x_fp [m]: plan-area cross-flow force, x from cg
            [48] x_fs [m]: side-area cross-flow force, x from cg
            [49] k_f [1]: downwash at the fuselage / lambda_0 Omega R
            [51] X_ftm20 [N]: X_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)
            [52] X_ftm15 [N]: X_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)
            [53] X_ftm10 [N]: X_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)
            [54] X_ftm05 [N]: X_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)
            [55] X_ftp00 [N]: X_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)
            [56] X_ftp05 [N]: X_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)
            [57] X_ftp10 [N]: X_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)
            [58] X_ftp15 [N]: X_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)
            [59] X_ftp20 [N]: X_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)
            [60] Z_ftm20 [N]: Z_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)
            [61] Z_ftm15 [N]: Z_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)
            [62] Z_ftm10 [N]: Z_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)
            [63] Z_ftm05 [N]: Z_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)
            [64] Z_ftp00 [N]: Z_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)
            [65] Z_ftp05 [N]: Z_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)
            [66] Z_ftp10 [N]: Z_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)
            [67] Z_ftp15 [N]: Z_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)
            [68] Z_ftp20 [N]: Z_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)
            [69] M_ftm20 [N*m]: M_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)
            [70] M_ftm15 [N*m]: M_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)
            [71] M_ftm10 [N*m]: M_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)
            [72] M_ftm05 [N*m]: M_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)
            [73] M_ftp00 [N*m]: M_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)
            [74] M_ftp05 [N*m]: M_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)
            [75] M_ftp10 [N*m]: M_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)
            [76] M_ftp15 [N*m]: M_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)
            [77] M_ftp20 [N*m]: M_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)
            [78] Y_ftm20 [N]: Y_f at beta_f = -20 deg, V_ref, rho_ref (tabulated form)
            [79] Y_ftm15 [N]: Y_f at beta_f = -15 deg, V_ref, rho_ref (tabulated form)
            [80] Y_ftm10 [N]: Y_f at beta_f = -10 deg, V_ref, rho_ref (tabulated form)
            [81] Y_ftm05 [N]: Y_f at beta_f = -5 deg, V_ref, rho_ref (tabulated form)
            [82] Y_ftp00 [N]: Y_f at beta_f = 0 deg, V_ref, rho_ref (tabulated form)
            [83] Y_ftp05 [N]: Y_f at beta_f = 5 deg, V_ref, rho_ref (tabulated form)
            [84] Y_ftp10 [N]: Y_f at beta_f = 10 deg, V_ref, rho_ref (tabulated form)
            [85] Y_ftp15 [N]: Y_f at beta_f = 15 deg, V_ref, rho_ref (tabulated form)
            [86] Y_ftp20 [N]: Y_f at beta_f = 20 deg, V_ref, rho_ref (tabulated form)
            [87] N_ftm20 [N*m]: N_f at beta_f = -20 deg, V_ref, rho_ref (tabulated form)
            [88] N_ftm15 [N*m]: N_f at beta_f = -15 deg, V_ref, rho_ref (tabulated form)
            [89] N_ftm10 [N*m]: N_f at beta_f = -10 deg, V_ref, rho_ref (tabulated form)
            [90] N_ftm05 [N*m]: N_f at beta_f = -5 deg, V_ref, rho_ref (tabulated form)
            [91] N_ftp00 [N*m]: N_f at beta_f = 0 deg, V_ref, rho_ref (tabulated form)
            [92] N_ftp05 [N*m]: N_f at beta_f = 5 deg, V_ref, rho_ref (tabulated form)
            [93] N_ftp10 [N*m]: N_f at beta_f = 10 deg, V_ref, rho_ref (tabulated form)
            [94] N_ftp15 [N*m]: N_f at beta_f = 15 deg, V_ref, rho_ref (tabulated form)
            [95] N_ftp20 [N*m]: N_f at beta_f = 20 deg, V_ref, rho_ref (tabulated form)
            [180] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [181] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [182] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
        out: (6,) float64, written: (X, Y, Z [N], L, M, N [N m]) in body axes about the cg

    Operations after cse: 385
    """
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    Phi = state[6]  # roll_attitude [rad]
    Theta = state[7]  # pitch_attitude [rad]
    Psi = state[8]  # heading [rad]
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    V_ref_f = params[23]  # fuselage_reference_speed [m/s]
    rho_ref_f = params[24]  # fuselage_reference_density [kg/m^3]
    Z_f90 = params[45]  # fuselage_vertical_drag [N]
    Y_f90 = params[46]  # fuselage_side_drag [N]
    x_fp = params[47]  # fuselage_plan_centre_forward [m]
    x_fs = params[48]  # fuselage_side_centre_forward [m]
    k_f = params[49]  # fuselage_downwash_factor [1]
    X_ftm20 = params[51]  # fuselage_x_force_table_at_minus_20_deg [N]
    X_ftm15 = params[52]  # fuselage_x_force_table_at_minus_15_deg [N]
    X_ftm10 = params[53]  # fuselage_x_force_table_at_minus_10_deg [N]
    X_ftm05 = params[54]  # fuselage_x_force_table_at_minus_5_deg [N]
    X_ftp00 = params[55]  # fuselage_x_force_table_at_0_deg [N]
    X_ftp05 = params[56]  # fuselage_x_force_table_at_plus_5_deg [N]
    X_ftp10 = params[57]  # fuselage_x_force_table_at_plus_10_deg [N]
    X_ftp15 = params[58]  # fuselage_x_force_table_at_plus_15_deg [N]
    X_ftp20 = params[59]  # fuselage_x_force_table_at_plus_20_deg [N]
    Z_ftm20 = params[60]  # fuselage_z_force_table_at_minus_20_deg [N]
    Z_ftm15 = params[61]  # fuselage_z_force_table_at_minus_15_deg [N]
    Z_ftm10 = params[62]  # fuselage_z_force_table_at_minus_10_deg [N]
    Z_ftm05 = params[63]  # fuselage_z_force_table_at_minus_5_deg [N]
    Z_ftp00 = params[64]  # fuselage_z_force_table_at_0_deg [N]
    Z_ftp05 = params[65]  # fuselage_z_force_table_at_plus_5_deg [N]
    Z_ftp10 = params[66]  # fuselage_z_force_table_at_plus_10_deg [N]
    Z_ftp15 = params[67]  # fuselage_z_force_table_at_plus_15_deg [N]
    Z_ftp20 = params[68]  # fuselage_z_force_table_at_plus_20_deg [N]
    M_ftm20 = params[69]  # fuselage_pitching_moment_table_at_minus_20_deg [N*m]
    M_ftm15 = params[70]  # fuselage_pitching_moment_table_at_minus_15_deg [N*m]
    M_ftm10 = params[71]  # fuselage_pitching_moment_table_at_minus_10_deg [N*m]
    M_ftm05 = params[72]  # fuselage_pitching_moment_table_at_minus_5_deg [N*m]
    M_ftp00 = params[73]  # fuselage_pitching_moment_table_at_0_deg [N*m]
    M_ftp05 = params[74]  # fuselage_pitching_moment_table_at_plus_5_deg [N*m]
    M_ftp10 = params[75]  # fuselage_pitching_moment_table_at_plus_10_deg [N*m]
    M_ftp15 = params[76]  # fuselage_pitching_moment_table_at_plus_15_deg [N*m]
    M_ftp20 = params[77]  # fuselage_pitching_moment_table_at_plus_20_deg [N*m]
    Y_ftm20 = params[78]  # fuselage_y_force_table_at_minus_20_deg [N]
    Y_ftm15 = params[79]  # fuselage_y_force_table_at_minus_15_deg [N]
    Y_ftm10 = params[80]  # fuselage_y_force_table_at_minus_10_deg [N]
    Y_ftm05 = params[81]  # fuselage_y_force_table_at_minus_5_deg [N]
    Y_ftp00 = params[82]  # fuselage_y_force_table_at_0_deg [N]
    Y_ftp05 = params[83]  # fuselage_y_force_table_at_plus_5_deg [N]
    Y_ftp10 = params[84]  # fuselage_y_force_table_at_plus_10_deg [N]
    Y_ftp15 = params[85]  # fuselage_y_force_table_at_plus_15_deg [N]
    Y_ftp20 = params[86]  # fuselage_y_force_table_at_plus_20_deg [N]
    N_ftm20 = params[87]  # fuselage_yawing_moment_table_at_minus_20_deg [N*m]
    N_ftm15 = params[88]  # fuselage_yawing_moment_table_at_minus_15_deg [N*m]
    N_ftm10 = params[89]  # fuselage_yawing_moment_table_at_minus_10_deg [N*m]
    N_ftm05 = params[90]  # fuselage_yawing_moment_table_at_minus_5_deg [N*m]
    N_ftp00 = params[91]  # fuselage_yawing_moment_table_at_0_deg [N*m]
    N_ftp05 = params[92]  # fuselage_yawing_moment_table_at_plus_5_deg [N*m]
    N_ftp10 = params[93]  # fuselage_yawing_moment_table_at_plus_10_deg [N*m]
    N_ftp15 = params[94]  # fuselage_yawing_moment_table_at_plus_15_deg [N*m]
    N_ftp20 = params[95]  # fuselage_yawing_moment_table_at_plus_20_deg [N*m]
    u_wF = params[180]  # wind_north_at_fuselage [m/s]
    v_wF = params[181]  # wind_east_at_fuselage [m/s]
    w_wF = params[182]  # wind_down_at_fuselage [m/s]
    tmp0 = math.sin(Theta)
    tmp1 = math.cos(Psi)
    tmp2 = math.cos(Theta)
    tmp3 = math.sin(Psi)
    tmp4 = math.sin(gamma_s)
    tmp5 = lambda_0 - mu_z
    tmp6 = tmp5**8.0
    tmp7 = 1.0/(R)
    tmp8 = math.cos(gamma_s)
    tmp9 = h_R*tmp8 - tmp4*x_cg
    tmp10 = Omega*R*k_f*lambda_0*tmp6/(tmp6 + ((((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))) + 1.0e-40)
    tmp11 = tmp0*w_wF - tmp1*tmp2*u_wF + tmp10*tmp4 - tmp2*tmp3*v_wF + u
    tmp12 = tmp11*abs(tmp11)
    tmp13 = X_ftp00*tmp12
    tmp14 = math.cos(Phi)
    tmp15 = math.sin(Phi)
    tmp16 = tmp1*tmp15
    tmp17 = tmp1*tmp14
    tmp18 = tmp15*tmp3
    tmp19 = tmp2*w_wF
    tmp20 = tmp15*tmp19 + u_wF*(tmp0*tmp16 - tmp14*tmp3) - v + v_wF*(tmp0*tmp18 + tmp17)
    tmp21 = -tmp20
    tmp22 = (tmp21*tmp21)
    tmp23 = tmp10*tmp8 + tmp14*tmp19 + u_wF*(tmp0*tmp17 + tmp18) + v_wF*(tmp0*tmp14*tmp3 - tmp16) - w
    tmp24 = -tmp23
    tmp25 = (tmp11*tmp11) + (tmp24*tmp24)
    tmp26 = tmp22 + tmp25
    tmp27 = (1.0/9.0)*math.pi
    tmp28 = math.sqrt(tmp25 + math.exp(-tmp25))
    tmp29 = 0.76604444311897801*tmp28
    tmp30 = math.atan2(tmp24, ((tmp11) if (tmp11 > tmp29) else (tmp29)))
    tmp31 = 1.0/(math.pi)
    tmp32 = 36.0*tmp31
    tmp33 = tmp32*(tmp27 + tmp30)
    tmp34 = 1.0/(tmp28)
    tmp35 = tmp11*tmp34
    tmp36 = 0.2679491924311227*tmp35
    tmp37 = tmp24*tmp34
    tmp38 = -tmp37
    tmp39 = (tmp36 < tmp38)
    tmp40 = (1.0/12.0)*math.pi
    tmp41 = tmp32*(tmp30 + tmp40)
    tmp42 = 0.17632698070846498*tmp35
    tmp43 = (tmp42 < tmp38)
    tmp44 = (1.0/18.0)*math.pi
    tmp45 = tmp32*(tmp30 + tmp44)
    tmp46 = 0.087488663525924007*tmp35
    tmp47 = (tmp46 < tmp38)
    tmp48 = (1.0/36.0)*math.pi
    tmp49 = tmp32*(tmp30 + tmp48)
    tmp50 = (tmp37 < 0.0)
    tmp51 = tmp30*tmp32
    tmp52 = (tmp46 > tmp37)
    tmp53 = -tmp48
    tmp54 = tmp32*(tmp30 + tmp53)
    tmp55 = (tmp42 > tmp37)
    tmp56 = -tmp44
    tmp57 = tmp32*(tmp30 + tmp56)
    tmp58 = (tmp36 > tmp37)
    tmp59 = -tmp40
    tmp60 = tmp32*(tmp30 + tmp59)
    tmp61 = 5.7587704831436314*tmp11*tmp34 - 4.411474127809771
    tmp62 = tmp26 + math.exp(-tmp26)
    tmp63 = tmp22/tmp62
    tmp64 = 1.3949308436346985 - 3.3761185149839424*tmp63
    tmp65 = ((1.0) if (tmp35 >= 0.93969262078590843) else (0.0) if (tmp35 <= 0.76604444311897801) else ((tmp61*tmp61*tmp61)*(-86.38155724715447*tmp35 + 6.0*(tmp61*tmp61) + 76.172111917146566)))*((1.0) if (tmp63 <= 0.11697777844051097) else (0.0) if (tmp63 >= 0.41317591116653473) else ((tmp64*tmp64*tmp64)*(50.641777724759135*tmp63 + 6.0*(tmp64*tmp64) - 10.923962654520478)))
    tmp66 = rho/((V_ref_f*V_ref_f)*rho_ref_f)
    tmp67 = Y_ftp00*tmp12
    tmp68 = tmp21/math.sqrt(tmp62)
    tmp69 = math.asin(((-0.64278760968653925) if (tmp68 < -0.64278760968653925) else (0.64278760968653925) if (tmp68 > 0.64278760968653925) else (tmp68)))
    tmp70 = tmp32*(tmp27 + tmp69)
    tmp71 = (tmp68 < -0.25881904510252074)
    tmp72 = tmp32*(tmp40 + tmp69)
    tmp73 = (tmp68 < -0.17364817766693033)
    tmp74 = tmp32*(tmp44 + tmp69)
    tmp75 = (tmp68 < -0.087155742747658166)
    tmp76 = tmp32*(tmp48 + tmp69)
    tmp77 = (tmp68 < 0.0)
    tmp78 = -Y_ftp05
    tmp79 = tmp32*tmp69
    tmp80 = (tmp68 < 0.087155742747658166)
    tmp81 = tmp32*(tmp53 + tmp69)
    tmp82 = (tmp68 < 0.17364817766693033)
    tmp83 = tmp32*(tmp56 + tmp69)
    tmp84 = (tmp68 < 0.25881904510252074)
    tmp85 = tmp32*(tmp59 + tmp69)
    tmp86 = Y_f90*tmp21*abs(tmp20)
    tmp87 = 18.0*tmp11*tmp31
    tmp88 = tmp21*tmp87
    tmp89 = tmp88*(-Y_ftm05 - tmp78)
    tmp90 = Z_ftp00*tmp12
    tmp91 = -Z_ftp05
    tmp92 = Z_f90*tmp24*abs(tmp23)
    tmp93 = tmp24*tmp87
    tmp94 = tmp93*(-Z_ftm05 - tmp91)
    tmp95 = -M_ftp05
    tmp96 = M_ftp00*tmp12 + tmp92*x_fp + tmp93*(-M_ftm05 - tmp95)
    tmp97 = -N_ftp05
    tmp98 = N_ftp00*tmp12 - tmp86*x_fs + tmp88*(-N_ftm05 - tmp97)
    out[0] = tmp66*(tmp13 + tmp65*(-tmp13 + tmp26*((X_ftm20 + tmp33*(X_ftm15 - X_ftm20)) if tmp39 else (X_ftm15 + tmp41*(X_ftm10 - X_ftm15)) if tmp43 else (X_ftm10 + tmp45*(X_ftm05 - X_ftm10)) if tmp47 else (X_ftm05 + tmp49*(-X_ftm05 + X_ftp00)) if tmp50 else (X_ftp00 + tmp51*(-X_ftp00 + X_ftp05)) if tmp52 else (X_ftp05 + tmp54*(-X_ftp05 + X_ftp10)) if tmp55 else (X_ftp10 + tmp57*(-X_ftp10 + X_ftp15)) if tmp58 else (X_ftp15 + tmp60*(-X_ftp15 + X_ftp20)))))  # X
    out[1] = tmp66*(tmp65*(tmp26*((Y_ftm20 + tmp70*(Y_ftm15 - Y_ftm20)) if tmp71 else (Y_ftm15 + tmp72*(Y_ftm10 - Y_ftm15)) if tmp73 else (Y_ftm10 + tmp74*(Y_ftm05 - Y_ftm10)) if tmp75 else (Y_ftm05 + tmp76*(-Y_ftm05 + Y_ftp00)) if tmp77 else (Y_ftp00 + tmp79*(-Y_ftp00 - tmp78)) if tmp80 else (Y_ftp05 + tmp81*(-Y_ftp05 + Y_ftp10)) if tmp82 else (Y_ftp10 + tmp83*(-Y_ftp10 + Y_ftp15)) if tmp84 else (Y_ftp15 + tmp85*(-Y_ftp15 + Y_ftp20))) - tmp67 + tmp86 - tmp89) + tmp67 - tmp86 + tmp89)  # Y
    out[2] = tmp66*(tmp65*(tmp26*((Z_ftm20 + tmp33*(Z_ftm15 - Z_ftm20)) if tmp39 else (Z_ftm15 + tmp41*(Z_ftm10 - Z_ftm15)) if tmp43 else (Z_ftm10 + tmp45*(Z_ftm05 - Z_ftm10)) if tmp47 else (Z_ftm05 + tmp49*(-Z_ftm05 + Z_ftp00)) if tmp50 else (Z_ftp00 + tmp51*(-Z_ftp00 - tmp91)) if tmp52 else (Z_ftp05 + tmp54*(-Z_ftp05 + Z_ftp10)) if tmp55 else (Z_ftp10 + tmp57*(-Z_ftp10 + Z_ftp15)) if tmp58 else (Z_ftp15 + tmp60*(-Z_ftp15 + Z_ftp20))) - tmp90 + tmp92 - tmp94) + tmp90 - tmp92 + tmp94)  # Z
    out[3] = 0.0  # L
    out[4] = tmp66*(tmp65*(tmp26*((M_ftm20 + tmp33*(M_ftm15 - M_ftm20)) if tmp39 else (M_ftm15 + tmp41*(M_ftm10 - M_ftm15)) if tmp43 else (M_ftm10 + tmp45*(M_ftm05 - M_ftm10)) if tmp47 else (M_ftm05 + tmp49*(-M_ftm05 + M_ftp00)) if tmp50 else (M_ftp00 + tmp51*(-M_ftp00 - tmp95)) if tmp52 else (M_ftp05 + tmp54*(-M_ftp05 + M_ftp10)) if tmp55 else (M_ftp10 + tmp57*(-M_ftp10 + M_ftp15)) if tmp58 else (M_ftp15 + tmp60*(-M_ftp15 + M_ftp20))) - tmp96) + tmp96)  # M
    out[5] = tmp66*(tmp65*(tmp26*((N_ftm20 + tmp70*(N_ftm15 - N_ftm20)) if tmp71 else (N_ftm15 + tmp72*(N_ftm10 - N_ftm15)) if tmp73 else (N_ftm10 + tmp74*(N_ftm05 - N_ftm10)) if tmp75 else (N_ftm05 + tmp76*(-N_ftm05 + N_ftp00)) if tmp77 else (N_ftp00 + tmp79*(-N_ftp00 - tmp97)) if tmp80 else (N_ftp05 + tmp81*(-N_ftp05 + N_ftp10)) if tmp82 else (N_ftp10 + tmp83*(-N_ftp10 + N_ftp15)) if tmp84 else (N_ftp15 + tmp85*(-N_ftp15 + N_ftp20))) - tmp98) + tmp98)  # N


@njit(cache=True, fastmath=True)
def fuselage_flow(state, rotor_in, params, out):
    """Local flow at the fuselage.

    Reference: Padfield Sec. 3.2.2 (fuselage data at small angles, cross-flow beyond); main-rotor wake after Sec. 3.2.3

    Args:
        state: (12,) float64; rigid-body state (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
        rotor_in: (31,) float64; main-rotor inputs in hub axes. Elements read:
            [0] mu_x [1]: hub velocity along hub x over Omega R
            [1] mu_y [1]: hub velocity along hub y over Omega R
            [2] mu_z [1]: hub velocity down the shaft over Omega R
            [3] lambda_0 [1]: uniform induced inflow down the shaft over Omega R
            [20] Omega [rad/s]: rotor angular speed
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [49] k_f [1]: downwash at the fuselage / lambda_0 Omega R
            [180] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [181] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [182] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
        out: (8,) float64, written: (u_f, v_f, w_f [m/s], alpha_f, beta_f [rad], downwash [m/s], wake immersion, small-angle weight)

    Operations after cse: 117
    """
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    Phi = state[6]  # roll_attitude [rad]
    Theta = state[7]  # pitch_attitude [rad]
    Psi = state[8]  # heading [rad]
    mu_x = rotor_in[0]  # forward_velocity_ratio [1]
    mu_y = rotor_in[1]  # lateral_velocity_ratio [1]
    mu_z = rotor_in[2]  # normal_velocity_ratio [1]
    lambda_0 = rotor_in[3]  # uniform_inflow [1]
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    R = params[7]  # rotor_radius [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    k_f = params[49]  # fuselage_downwash_factor [1]
    u_wF = params[180]  # wind_north_at_fuselage [m/s]
    v_wF = params[181]  # wind_east_at_fuselage [m/s]
    w_wF = params[182]  # wind_down_at_fuselage [m/s]
    tmp0 = math.sin(Theta)
    tmp1 = math.cos(Psi)
    tmp2 = math.cos(Theta)
    tmp3 = math.sin(Psi)
    tmp4 = math.sin(gamma_s)
    tmp5 = lambda_0 - mu_z
    tmp6 = tmp5**8.0
    tmp7 = 1.0/(R)
    tmp8 = math.cos(gamma_s)
    tmp9 = h_R*tmp8 - tmp4*x_cg
    tmp10 = tmp6/(tmp6 + ((((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))*(((mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))*(mu_x*tmp7*tmp9 + tmp5*tmp7*(h_R*tmp4 + tmp8*x_cg))) + (mu_y*mu_y)*(tmp9*tmp9)/(R*R))) + 1.0e-40)
    tmp11 = Omega*R*k_f*lambda_0*tmp10
    tmp12 = tmp0*w_wF - tmp1*tmp2*u_wF + tmp11*tmp4 - tmp2*tmp3*v_wF + u
    tmp13 = math.cos(Phi)
    tmp14 = math.sin(Phi)
    tmp15 = tmp1*tmp14
    tmp16 = tmp1*tmp13
    tmp17 = tmp14*tmp3
    tmp18 = tmp2*w_wF
    tmp19 = -tmp14*tmp18 - u_wF*(tmp0*tmp15 - tmp13*tmp3) + v - v_wF*(tmp0*tmp17 + tmp16)
    tmp20 = -tmp11*tmp8 - tmp13*tmp18 - u_wF*(tmp0*tmp16 + tmp17) - v_wF*(tmp0*tmp13*tmp3 - tmp15) + w
    tmp21 = (tmp12*tmp12) + (tmp20*tmp20)
    tmp22 = 1.0/math.sqrt(tmp21 + math.exp(-tmp21))
    tmp23 = tmp12*tmp22
    tmp24 = 5.7587704831436314*tmp12*tmp22 - 4.411474127809771
    tmp25 = (tmp19*tmp19)
    tmp26 = tmp21 + tmp25
    tmp27 = tmp25/(tmp26 + math.exp(-tmp26))
    tmp28 = 1.3949308436346985 - 3.3761185149839424*tmp27
    out[0] = tmp12  # u_f
    out[1] = tmp19  # v_f
    out[2] = tmp20  # w_f
    out[3] = math.atan2(tmp20, tmp12)  # alpha_f
    out[4] = math.atan2(tmp19, math.sqrt(tmp21))  # beta_f
    out[5] = tmp11  # downwash
    out[6] = tmp10  # immersion
    out[7] = ((1.0) if (tmp23 >= 0.93969262078590843) else (0.0) if (tmp23 <= 0.76604444311897801) else ((tmp24*tmp24*tmp24)*(-86.38155724715447*tmp23 + 6.0*(tmp24*tmp24) + 76.172111917146566)))*((1.0) if (tmp27 <= 0.11697777844051097) else (0.0) if (tmp27 >= 0.41317591116653473) else ((tmp28*tmp28*tmp28)*(50.641777724759135*tmp27 + 6.0*(tmp28*tmp28) - 10.923962654520478)))  # window
