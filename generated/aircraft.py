# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module aircraft)
# Derivation sources sha256: b4d341583cefc732657ffa72db8a91dc2d3165f1e7152c2cfc373b4ac31e9d32
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.3: the whole Level 1 helicopter, assembled."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "b4d341583cefc732657ffa72db8a91dc2d3165f1e7152c2cfc373b4ac31e9d32"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'aircraft_rhs': 3697,
    'aircraft_rhs_fixed_speed': 3679,
    'aircraft_rhs_quasi_steady_flap': 3715,
    'aircraft_rhs_padfield': 3764,
    'aircraft_rhs_lag': 4959,
    'aircraft_rhs_static_inflow': 9890,
    'aircraft_rhs_quaternion': 3847,
    'aircraft_jacobian': 20252,
    'aircraft_static_inflow': 6982,
    'aircraft_quasi_steady_flap': 349,
    'aircraft_outputs': 3110,
    'aircraft_loads': 3389,
}

# Row labels of the labelled outputs, by 'function.output': the runtime reads
# positions from here (never retyped).
OUTPUT_LABELS = {
    'aircraft_rhs.x_dot': ('u_dot', 'v_dot', 'w_dot', 'p_dot', 'q_dot', 'r_dot', 'Phi_dot', 'Theta_dot', 'Psi_dot', 'x_E_dot', 'y_E_dot', 'z_E_dot', 'beta_0_dot', 'beta_1c_dot', 'beta_1s_dot', 'beta_0_dot_dot', 'beta_1c_dot_dot', 'beta_1s_dot_dot', 'lambda_0_dot', 'lambda_1s_dot', 'lambda_1c_dot', 'lambda_0T_dot', 'Omega_dot', 'Q_e_dot', 'x_gov_dot', 'theta_0_dot', 'theta_1s_dot', 'theta_1c_dot', 'theta_0T_dot'),
    'aircraft_rhs_fixed_speed.x_dot': ('u_dot', 'v_dot', 'w_dot', 'p_dot', 'q_dot', 'r_dot', 'Phi_dot', 'Theta_dot', 'Psi_dot', 'x_E_dot', 'y_E_dot', 'z_E_dot', 'beta_0_dot', 'beta_1c_dot', 'beta_1s_dot', 'beta_0_dot_dot', 'beta_1c_dot_dot', 'beta_1s_dot_dot', 'lambda_0_dot', 'lambda_1s_dot', 'lambda_1c_dot', 'lambda_0T_dot', 'theta_0_dot', 'theta_1s_dot', 'theta_1c_dot', 'theta_0T_dot'),
    'aircraft_rhs_quasi_steady_flap.x_dot': ('u_dot', 'v_dot', 'w_dot', 'p_dot', 'q_dot', 'r_dot', 'Phi_dot', 'Theta_dot', 'Psi_dot', 'x_E_dot', 'y_E_dot', 'z_E_dot', 'lambda_0_dot', 'lambda_1s_dot', 'lambda_1c_dot', 'lambda_0T_dot', 'Omega_dot', 'Q_e_dot', 'x_gov_dot', 'theta_0_dot', 'theta_1s_dot', 'theta_1c_dot', 'theta_0T_dot'),
    'aircraft_rhs_padfield.x_dot': ('u_dot', 'v_dot', 'w_dot', 'p_dot', 'q_dot', 'r_dot', 'Phi_dot', 'Theta_dot', 'Psi_dot', 'x_E_dot', 'y_E_dot', 'z_E_dot', 'lambda_0_dot', 'lambda_1s_dot', 'lambda_1c_dot', 'lambda_0T_dot', 'Omega_dot', 'Q_e_dot', 'x_gov_dot', 'theta_0_dot', 'theta_1s_dot', 'theta_1c_dot', 'theta_0T_dot'),
    'aircraft_rhs_lag.x_dot': ('u_dot', 'v_dot', 'w_dot', 'p_dot', 'q_dot', 'r_dot', 'Phi_dot', 'Theta_dot', 'Psi_dot', 'x_E_dot', 'y_E_dot', 'z_E_dot', 'beta_0_dot', 'beta_1c_dot', 'beta_1s_dot', 'beta_0_dot_dot', 'beta_1c_dot_dot', 'beta_1s_dot_dot', 'lambda_0_dot', 'lambda_1s_dot', 'lambda_1c_dot', 'lambda_0T_dot', 'Omega_dot', 'Q_e_dot', 'x_gov_dot', 'theta_0_dot', 'theta_1s_dot', 'theta_1c_dot', 'theta_0T_dot', 'zeta_0_dot', 'zeta_1c_dot', 'zeta_1s_dot', 'zeta_0_dot_dot', 'zeta_1c_dot_dot', 'zeta_1s_dot_dot'),
    'aircraft_rhs_static_inflow.x_dot': ('u_dot', 'v_dot', 'w_dot', 'p_dot', 'q_dot', 'r_dot', 'Phi_dot', 'Theta_dot', 'Psi_dot', 'x_E_dot', 'y_E_dot', 'z_E_dot', 'beta_0_dot', 'beta_1c_dot', 'beta_1s_dot', 'beta_0_dot_dot', 'beta_1c_dot_dot', 'beta_1s_dot_dot', 'Omega_dot', 'Q_e_dot', 'x_gov_dot', 'theta_0_dot', 'theta_1s_dot', 'theta_1c_dot', 'theta_0T_dot'),
    'aircraft_rhs_quaternion.x_dot': ('u_dot', 'v_dot', 'w_dot', 'p_dot', 'q_dot', 'r_dot', 'q_0_dot', 'q_1_dot', 'q_2_dot', 'q_3_dot', 'x_E_dot', 'y_E_dot', 'z_E_dot', 'beta_0_dot', 'beta_1c_dot', 'beta_1s_dot', 'beta_0_dot_dot', 'beta_1c_dot_dot', 'beta_1s_dot_dot', 'lambda_0_dot', 'lambda_1s_dot', 'lambda_1c_dot', 'lambda_0T_dot', 'Omega_dot', 'Q_e_dot', 'x_gov_dot', 'theta_0_dot', 'theta_1s_dot', 'theta_1c_dot', 'theta_0T_dot'),
    'aircraft_static_inflow.out': ('lambda_0', 'lambda_1s', 'lambda_1c', 'lambda_0T', 'lambda_0_residual', 'lambda_1s_residual', 'lambda_1c_residual', 'lambda_0T_residual'),
    'aircraft_quasi_steady_flap.out': ('beta_0', 'beta_1c', 'beta_1s'),
    'aircraft_outputs.out': ('rho', 'mu_x', 'mu_y', 'mu_z', 'C_T', 'C_H', 'C_Y', 'C_Q', 'T_mr', 'Q_R', 'T_tr', 'Q_T', 'beta_0T', 'beta_1cT', 'beta_1sT', 'P_req', 'P_avail', 'n_z'),
}

# Stage kernels: runs of stage entries that several functions below evaluate
# identically, emitted once (derivation.emit.shared_kernels).

@njit(cache=True, fastmath=True, inline="always")
def _stage_u_wbH(
    params, Phi, Psi, Theta,
):
    """Stage entries u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE,
    w_wbE, shared by aircraft_rhs, aircraft_rhs_fixed_speed, aircraft_rhs_quasi_steady_flap,
    aircraft_rhs_padfield, aircraft_rhs_lag, aircraft_rhs_static_inflow, aircraft_static_inflow,
    aircraft_quasi_steady_flap, aircraft_outputs, aircraft_loads.

    Operations after cse: 85"""
    u_wH = params[173]  # wind_north_at_main_rotor [m/s]
    v_wH = params[174]  # wind_east_at_main_rotor [m/s]
    w_wH = params[175]  # wind_down_at_main_rotor [m/s]
    u_wT = params[176]  # wind_north_at_tail_rotor [m/s]
    v_wT = params[177]  # wind_east_at_tail_rotor [m/s]
    w_wT = params[178]  # wind_down_at_tail_rotor [m/s]
    u_wF = params[179]  # wind_north_at_fuselage [m/s]
    v_wF = params[180]  # wind_east_at_fuselage [m/s]
    w_wF = params[181]  # wind_down_at_fuselage [m/s]
    u_wE = params[182]  # wind_north_at_empennage [m/s]
    v_wE = params[183]  # wind_east_at_empennage [m/s]
    w_wE = params[184]  # wind_down_at_empennage [m/s]
    tmp0 = math.sin(Theta)
    tmp1 = math.cos(Psi)
    tmp2 = math.cos(Theta)
    tmp3 = tmp1*tmp2
    tmp4 = math.sin(Psi)
    tmp5 = tmp2*tmp4
    tmp6 = math.cos(Phi)
    tmp7 = math.sin(Phi)
    tmp8 = tmp1*tmp7
    tmp9 = tmp0*tmp8 - tmp4*tmp6
    tmp10 = tmp1*tmp6
    tmp11 = tmp4*tmp7
    tmp12 = tmp0*tmp11 + tmp10
    tmp13 = tmp2*w_wH
    tmp14 = tmp0*tmp10 + tmp11
    tmp15 = tmp0*tmp4*tmp6 - tmp8
    tmp16 = tmp2*w_wT
    tmp17 = tmp2*w_wF
    tmp18 = tmp2*w_wE
    u_wbH = -tmp0*w_wH + tmp3*u_wH + tmp5*v_wH
    v_wbH = tmp12*v_wH + tmp13*tmp7 + tmp9*u_wH
    w_wbH = tmp13*tmp6 + tmp14*u_wH + tmp15*v_wH
    u_wbT = -tmp0*w_wT + tmp3*u_wT + tmp5*v_wT
    v_wbT = tmp12*v_wT + tmp16*tmp7 + tmp9*u_wT
    w_wbT = tmp14*u_wT + tmp15*v_wT + tmp16*tmp6
    u_wbF = -tmp0*w_wF + tmp3*u_wF + tmp5*v_wF
    v_wbF = tmp12*v_wF + tmp17*tmp7 + tmp9*u_wF
    w_wbF = tmp14*u_wF + tmp15*v_wF + tmp17*tmp6
    u_wbE = -tmp0*w_wE + tmp3*u_wE + tmp5*v_wE
    v_wbE = tmp12*v_wE + tmp18*tmp7 + tmp9*u_wE
    w_wbE = tmp14*u_wE + tmp15*v_wE + tmp18*tmp6
    return (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_rho(
    params, Omega, Phi, Theta, beta_0_dot, beta_1c_dot, beta_1s_dot, p, q, r, u, u_wbH, u_wbT, v,
    v_wbH, v_wbT, w, w_wbH, w_wbT, z_E,
):
    """Stage entries rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p,
    beta_1s_p, mu_xT, mu_yT, mu_zT, shared by aircraft_rhs, aircraft_rhs_lag,
    aircraft_rhs_static_inflow, aircraft_static_inflow, aircraft_outputs, aircraft_loads.

    Operations after cse: 85"""
    h_G = params[6]  # ground_elevation [m]
    R = params[7]  # rotor_radius [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    l_T = params[120]  # tail_rotor_arm [m]
    h_T = params[121]  # tail_rotor_height [m]
    tmp0 = x_cg*math.sin(Theta)
    tmp1 = math.cos(Phi)
    tmp2 = math.cos(Theta)
    tmp3 = math.cos(gamma_s)
    tmp4 = math.sin(gamma_s)
    tmp5 = -u
    tmp6 = -h_R*q - tmp5
    tmp7 = q*x_cg + w
    tmp8 = 1.0/(Omega)
    tmp9 = tmp8/R
    tmp10 = tmp8/(R_T*g_T)
    rho = 1.22500001812429*(2.25576956446295e-5*z_E + 1.0)**4.25587981271668
    R_over_h = ((2.0) if (R > -2.0*h_G + 2.0*h_R*tmp1*tmp2 - 2.0*tmp0 - 2.0*z_E) else (R/(-h_G + h_R*tmp1*tmp2 - tmp0 - z_E)))
    mu_x = tmp9*(tmp3*tmp6 - tmp3*u_wbH + tmp4*tmp7 - tmp4*w_wbH)
    mu_y = tmp9*(h_R*p - r*x_cg + v - v_wbH)
    mu_z = tmp9*(tmp3*tmp7 - tmp3*w_wbH - tmp4*tmp6 + tmp4*u_wbH)
    p_bar_h = tmp8*(p*tmp3 + r*tmp4)
    q_bar_h = q*tmp8
    r_bar_h = tmp8*(-p*tmp4 + r*tmp3)
    beta_0_p = beta_0_dot*tmp8
    beta_1c_p = beta_1c_dot*tmp8
    beta_1s_p = beta_1s_dot*tmp8
    mu_xT = tmp10*(-h_T*q - tmp5 - u_wbT)
    mu_yT = tmp10*(l_T*q + w - w_wbT)
    mu_zT = tmp10*(-h_T*p + l_T*r - v + v_wbT)
    return (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_K_T00(
    params, mu_xT, mu_yT, rho,
):
    """Stage entries K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, shared by
    aircraft_rhs, aircraft_rhs_fixed_speed, aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield,
    aircraft_rhs_lag, aircraft_rhs_static_inflow, aircraft_rhs_quaternion, aircraft_static_inflow,
    aircraft_outputs, aircraft_loads.

    Operations after cse: 49"""
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    c_T = params[116]  # tail_rotor_chord [m]
    a_0T = params[117]  # tail_rotor_lift_curve_slope [1/rad]
    I_betaT = params[123]  # tail_rotor_flap_inertia [kg*m^2]
    delta_3T = params[124]  # tail_rotor_delta_3 [rad]
    tmp0 = math.tan(delta_3T)
    tmp1 = (R_T*R_T*R_T*R_T)*a_0T*c_T*rho/I_betaT
    tmp2 = (1.0/8.0)*tmp1
    tmp3 = tmp0*tmp2
    tmp4 = (mu_xT*mu_xT)
    tmp5 = (mu_yT*mu_yT)
    tmp6 = (1.0/6.0)*tmp1
    tmp7 = mu_yT*s_Omega
    tmp8 = tmp6*tmp7
    tmp9 = mu_xT*tmp6
    tmp10 = tmp0*tmp1
    tmp11 = (1.0/3.0)*tmp10
    tmp12 = (1.0/16.0)*tmp1
    tmp13 = tmp12*tmp4
    tmp14 = (3.0/16.0)*tmp10
    tmp15 = mu_xT*tmp7
    tmp16 = tmp15*tmp2
    tmp17 = tmp12*tmp5
    tmp18 = tmp13 + tmp15*tmp3 - tmp17
    K_T00 = tmp3*tmp4 + tmp3*tmp5 + tmp3 + 1.0
    K_T01 = tmp0*tmp8
    K_T02 = tmp0*tmp9
    K_T10 = tmp11*tmp7 + tmp9
    K_T11 = tmp0*tmp13 + tmp14*tmp5 + tmp16 + tmp3
    K_T12 = tmp18 + tmp2
    K_T20 = mu_xT*tmp11 - tmp8
    K_T21 = tmp18 - tmp2
    K_T22 = tmp0*tmp17 + tmp14*tmp4 - tmp16 + tmp3
    return (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_f_T0(
    params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
):
    """Stage entries f_T0, f_T1, f_T2, shared by aircraft_rhs, aircraft_rhs_fixed_speed,
    aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield, aircraft_rhs_lag,
    aircraft_rhs_static_inflow, aircraft_rhs_quaternion, aircraft_outputs, aircraft_loads.

    Operations after cse: 33"""
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    c_T = params[116]  # tail_rotor_chord [m]
    a_0T = params[117]  # tail_rotor_lift_curve_slope [1/rad]
    I_betaT = params[123]  # tail_rotor_flap_inertia [kg*m^2]
    tmp0 = (R_T*R_T*R_T*R_T)*a_0T*c_T*rho/I_betaT
    tmp1 = (1.0/6.0)*tmp0
    tmp2 = theta_0T*tmp0
    tmp3 = (1.0/8.0)*tmp2
    tmp4 = (1.0/4.0)*tmp0
    tmp5 = mu_yT*s_Omega
    tmp6 = tmp4*tmp5
    tmp7 = (1.0/3.0)*tmp2
    tmp8 = mu_xT*tmp4
    f_T0 = -lambda_0T*tmp1 + (mu_xT*mu_xT)*tmp3 + (mu_yT*mu_yT)*tmp3 + mu_zT*tmp1 + tmp3
    f_T1 = -lambda_0T*tmp6 + mu_zT*tmp6 + tmp5*tmp7
    f_T2 = -lambda_0T*tmp8 + mu_xT*tmp7 + mu_zT*tmp8
    return (
        f_T0, f_T1, f_T2,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_beta_0T(
    K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
):
    """Stage entries beta_0T, beta_1cT, beta_1sT, shared by aircraft_rhs, aircraft_rhs_fixed_speed,
    aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield, aircraft_rhs_lag,
    aircraft_rhs_static_inflow, aircraft_rhs_quaternion, aircraft_outputs, aircraft_loads.

    Operations after cse: 63"""
    tmp0 = K_T11*K_T22
    tmp1 = K_T01*K_T12
    tmp2 = K_T02*K_T21
    tmp3 = K_T12*K_T21
    tmp4 = K_T01*K_T22
    tmp5 = K_T02*K_T11
    tmp6 = 1.0/((K_T00*tmp0 - K_T00*tmp3 + K_T10*tmp2 - K_T10*tmp4 + K_T20*tmp1 - K_T20*tmp5))
    tmp7 = K_T00*f_T2
    tmp8 = K_T20*f_T1
    tmp9 = K_T10*f_T0
    beta_0T = tmp6*(f_T0*tmp0 - f_T0*tmp3 + f_T1*tmp2 - f_T1*tmp4 + f_T2*tmp1 - f_T2*tmp5)
    beta_1cT = tmp6*(K_T00*K_T22*f_T1 + K_T02*K_T10*f_T2 - K_T02*tmp8 + K_T12*K_T20*f_T0 - K_T12*tmp7 - K_T22*tmp9)
    beta_1sT = tmp6*(-K_T00*K_T21*f_T1 - K_T01*K_T10*f_T2 + K_T01*tmp8 - K_T11*K_T20*f_T0 + K_T11*tmp7 + K_T21*tmp9)
    return (
        beta_0T, beta_1cT, beta_1sT,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_C_T(
    params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
    lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
    theta_0T, theta_1c, theta_1s,
):
    """Stage entries C_T, C_TT, shared by aircraft_rhs, aircraft_rhs_fixed_speed,
    aircraft_rhs_quasi_steady_flap, aircraft_rhs_lag, aircraft_rhs_static_inflow,
    aircraft_rhs_quaternion, aircraft_outputs, aircraft_loads.

    Operations after cse: 108"""
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    N_bT = params[115]  # tail_rotor_blade_count [1]
    c_T = params[116]  # tail_rotor_chord [m]
    a_0T = params[117]  # tail_rotor_lift_curve_slope [1/rad]
    delta_3T = params[124]  # tail_rotor_delta_3 [rad]
    tmp0 = 1.0/(math.pi)
    tmp1 = (1.0/4.0)*tmp0
    tmp2 = N_b*a_0*c/R
    tmp3 = tmp1*tmp2
    tmp4 = tmp0*tmp2
    tmp5 = (1.0/6.0)*tmp4
    tmp6 = (1.0/8.0)*tmp4
    tmp7 = theta_tw*tmp6
    tmp8 = mu_x*tmp6
    tmp9 = (mu_x*mu_x)
    tmp10 = theta_0*tmp3
    tmp11 = (mu_y*mu_y)
    tmp12 = mu_y*s_Omega
    tmp13 = tmp12*tmp6
    tmp14 = 1.0/(R_T)
    tmp15 = N_bT*a_0T*c_T*tmp14
    tmp16 = tmp1*tmp15
    tmp17 = (mu_xT*mu_xT)
    tmp18 = (mu_yT*mu_yT)
    tmp19 = math.tan(delta_3T)
    tmp20 = beta_0T*tmp19
    tmp21 = tmp16*tmp20
    tmp22 = tmp16*tmp19
    C_T = -beta_0_p*tmp5 - beta_1c_p*tmp13 - beta_1s_p*tmp8 - lambda_0*tmp3 - lambda_1c*tmp13 - lambda_1s*tmp8 + mu_x*theta_1s*tmp3 + mu_z*tmp3 + p_bar_h*s_Omega*tmp8 + q_bar_h*tmp13 + theta_0*tmp5 + theta_1c*tmp12*tmp3 + tmp10*tmp11 + tmp10*tmp9 + tmp11*tmp7 + tmp7*tmp9 + tmp7
    C_TT = (1.0/4.0)*N_bT*a_0T*c_T*mu_zT*tmp0*tmp14 + (1.0/4.0)*N_bT*a_0T*c_T*theta_0T*tmp0*tmp14*tmp17 + (1.0/4.0)*N_bT*a_0T*c_T*theta_0T*tmp0*tmp14*tmp18 + (1.0/6.0)*N_bT*a_0T*c_T*theta_0T*tmp0*tmp14 - beta_1cT*mu_yT*s_Omega*tmp22 - beta_1sT*mu_xT*tmp22 - lambda_0T*tmp16 - 1.0/6.0*tmp0*tmp15*tmp20 - tmp17*tmp21 - tmp18*tmp21
    return (
        C_T, C_TT,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_delta(
    params, C_T, C_TT,
):
    """Stage entries delta, delta_T, shared by aircraft_rhs, aircraft_rhs_fixed_speed,
    aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield, aircraft_rhs_lag,
    aircraft_rhs_static_inflow, aircraft_rhs_quaternion, aircraft_jacobian, aircraft_outputs,
    aircraft_loads.

    Operations after cse: 6"""
    delta_0 = params[13]  # profile_drag [1]
    delta_2 = params[14]  # profile_drag_thrust_factor [1]
    delta_0T = params[118]  # tail_rotor_profile_drag [1]
    delta_2T = params[119]  # tail_rotor_profile_drag_thrust_factor [1]
    delta = (C_T*C_T)*delta_2 + delta_0
    delta_T = (C_TT*C_TT)*delta_2T + delta_0T
    return (
        delta, delta_T,
    )


@njit(cache=True, fastmath=True)
def _stage_C_L_aero(
    params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT, beta_1s_p,
    delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z,
    mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
):
    """Stage entries C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT, shared by aircraft_rhs,
    aircraft_rhs_fixed_speed, aircraft_rhs_quasi_steady_flap, aircraft_rhs_lag,
    aircraft_rhs_static_inflow, aircraft_rhs_quaternion, aircraft_outputs, aircraft_loads.

    Operations after cse: 1573"""
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    N_bT = params[115]  # tail_rotor_blade_count [1]
    c_T = params[116]  # tail_rotor_chord [m]
    a_0T = params[117]  # tail_rotor_lift_curve_slope [1/rad]
    delta_3T = params[124]  # tail_rotor_delta_3 [rad]
    tmp0 = 1.0/(math.pi)
    tmp1 = (1.0/16.0)*tmp0
    tmp2 = 1.0/(R)
    tmp3 = c*tmp2
    tmp4 = N_b*tmp3
    tmp5 = a_0*tmp4
    tmp6 = p_bar_h*tmp5
    tmp7 = tmp1*tmp6
    tmp8 = beta_0*mu_y
    tmp9 = tmp0*tmp5
    tmp10 = (1.0/12.0)*tmp9
    tmp11 = tmp10*tmp8
    tmp12 = N_b*beta_1c
    tmp13 = a_0*tmp3
    tmp14 = tmp1*tmp13
    tmp15 = tmp12*tmp14
    tmp16 = tmp1*tmp5
    tmp17 = s_Omega*theta_1s*tmp16
    tmp18 = (mu_x*mu_x)
    tmp19 = (1.0/6.0)*theta_0
    tmp20 = tmp19*tmp9
    tmp21 = mu_x*s_Omega
    tmp22 = (1.0/8.0)*tmp0
    tmp23 = tmp22*tmp5
    tmp24 = mu_x*tmp23
    tmp25 = s_Omega*tmp24
    tmp26 = N_b*beta_1s
    tmp27 = mu_x*mu_y
    tmp28 = theta_1c*tmp16
    tmp29 = (mu_y*mu_y)
    tmp30 = (1.0/32.0)*tmp29
    tmp31 = tmp0*tmp13
    tmp32 = tmp12*tmp31
    tmp33 = s_Omega*tmp32
    tmp34 = theta_1s*tmp9
    tmp35 = s_Omega*tmp34
    tmp36 = (3.0/32.0)*tmp18
    tmp37 = q_bar_h*tmp16
    tmp38 = tmp26*tmp31
    tmp39 = tmp30*tmp38
    tmp40 = theta_1c*tmp9
    tmp41 = (1.0/32.0)*tmp18
    tmp42 = (3.0/32.0)*tmp29
    tmp43 = mu_y*s_Omega
    tmp44 = mu_y*tmp23
    tmp45 = s_Omega*tmp44
    tmp46 = mu_z*tmp45
    tmp47 = (1.0/4.0)*tmp0
    tmp48 = delta*tmp4*tmp47
    tmp49 = (3.0/8.0)*tmp32
    tmp50 = tmp47*tmp5
    tmp51 = lambda_0*tmp50
    tmp52 = beta_0_p*tmp9
    tmp53 = (1.0/6.0)*tmp52
    tmp54 = tmp12*tmp13
    tmp55 = tmp22*tmp54
    tmp56 = theta_tw*tmp55
    tmp57 = theta_1s*tmp23
    tmp58 = mu_z*tmp57
    tmp59 = beta_0*tmp10
    tmp60 = tmp47*tmp54
    tmp61 = mu_z*tmp50
    tmp62 = (beta_0*beta_0)
    tmp63 = (beta_1c*beta_1c)
    tmp64 = (1.0/12.0)*beta_0
    tmp65 = beta_0_p*tmp10
    tmp66 = theta_0*tmp10
    tmp67 = theta_tw*tmp16
    tmp68 = p_bar_h*tmp38
    tmp69 = (7.0/32.0)*mu_y
    tmp70 = beta_0*tmp29
    tmp71 = (1.0/2.0)*tmp38
    tmp72 = theta_1c*tmp50
    tmp73 = theta_0*tmp60
    tmp74 = mu_x*theta_0
    tmp75 = tmp47*tmp6
    tmp76 = mu_x*theta_1s
    tmp77 = theta_tw*tmp24
    tmp78 = tmp0*tmp6
    tmp79 = s_Omega*tmp78
    tmp80 = (1.0/12.0)*theta_0
    tmp81 = s_Omega*theta_tw
    tmp82 = (1.0/32.0)*mu_x
    tmp83 = tmp32*tmp82
    tmp84 = tmp38*tmp82
    tmp85 = tmp40*tmp82
    tmp86 = mu_y*theta_1c
    tmp87 = lambda_0*s_Omega
    tmp88 = (1.0/6.0)*beta_0_p
    tmp89 = beta_0_p*theta_0
    tmp90 = theta_tw*tmp65
    tmp91 = beta_1s_p*tmp34
    tmp92 = (3.0/32.0)*mu_x
    tmp93 = lambda_1s*tmp34
    tmp94 = (5.0/32.0)*tmp33
    tmp95 = s_Omega*tmp8
    tmp96 = mu_z*tmp9
    tmp97 = (3.0/4.0)*tmp96
    tmp98 = (3.0/8.0)*tmp95
    tmp99 = tmp21*tmp78
    tmp100 = tmp50*tmp8
    tmp101 = s_Omega*tmp26
    tmp102 = tmp13*tmp22
    tmp103 = tmp101*tmp102
    tmp104 = (1.0/32.0)*mu_y
    tmp105 = tmp21*tmp32
    tmp106 = beta_1c_p*mu_y
    tmp107 = (1.0/32.0)*tmp35
    tmp108 = (1.0/32.0)*tmp40
    tmp109 = tmp108*tmp43
    tmp110 = lambda_1c*mu_y
    tmp111 = tmp101*tmp31
    tmp112 = tmp111*tmp69
    tmp113 = tmp101*tmp13*tmp47
    tmp114 = theta_0*tmp113
    tmp115 = theta_tw*tmp103
    tmp116 = (beta_1s*beta_1s)
    tmp117 = s_Omega*tmp61
    tmp118 = q_bar_h*s_Omega
    tmp119 = tmp102*tmp26
    tmp120 = s_Omega*tmp66
    tmp121 = tmp104*tmp32
    tmp122 = (1.0/32.0)*tmp38
    tmp123 = (3.0/32.0)*tmp40
    tmp124 = mu_x*tmp8
    tmp125 = beta_0*tmp21
    tmp126 = s_Omega*theta_1s
    tmp127 = tmp35*tmp82
    tmp128 = tmp108*tmp21
    tmp129 = beta_0*tmp9
    tmp130 = tmp23*tmp62
    tmp131 = tmp63*tmp9
    tmp132 = tmp116*tmp9
    tmp133 = (1.0/6.0)*mu_x
    tmp134 = tmp129*tmp133
    tmp135 = (1.0/6.0)*tmp8
    tmp136 = (1.0/2.0)*K_beta
    tmp137 = 1.0/(R_T)
    tmp138 = (mu_xT*mu_xT)
    tmp139 = (mu_yT*mu_yT)
    tmp140 = N_bT*c_T*tmp137
    tmp141 = a_0T*tmp140
    tmp142 = tmp141*tmp47
    tmp143 = (beta_1cT*beta_1cT)
    tmp144 = tmp1*tmp141
    tmp145 = tmp143*tmp144
    tmp146 = (beta_1sT*beta_1sT)
    tmp147 = tmp0*tmp141
    tmp148 = a_0T*tmp140*tmp22
    tmp149 = (beta_0T*beta_0T)*tmp148
    tmp150 = (1.0/32.0)*tmp147
    tmp151 = (3.0/32.0)*tmp147
    tmp152 = math.tan(delta_3T)
    tmp153 = lambda_0T*mu_xT
    tmp154 = (1.0/6.0)*beta_0T
    tmp155 = tmp147*tmp154
    tmp156 = mu_yT*s_Omega
    tmp157 = beta_1cT*tmp156
    tmp158 = beta_1sT*tmp152
    tmp159 = mu_xT*tmp152
    C_L_aero = (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_x*s_Omega*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*beta_1c*c*s_Omega*tmp0*tmp18*tmp2 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*s_Omega*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_x*s_Omega*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*c*lambda_1s*s_Omega*tmp0*tmp2 - mu_z*tmp25 - s_Omega*tmp15 - theta_tw*tmp25 - tmp11 - tmp14*tmp26*tmp27 - tmp17 - tmp20*tmp21 - tmp27*tmp28 - tmp30*tmp33 - tmp30*tmp35 - tmp35*tmp36 - tmp7
    C_M_aero = (1.0/12.0)*N_b*a_0*beta_0*c*mu_x*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_y*s_Omega*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*beta_1c*c*mu_x*mu_y*s_Omega*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*beta_1s*c*tmp0*tmp18*tmp2 + (1.0/16.0)*N_b*a_0*beta_1s*c*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_y*s_Omega*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*c*lambda_1c*tmp0*tmp2 - theta_tw*tmp45 - tmp17*tmp27 - tmp20*tmp43 - tmp28 - tmp37 - tmp39 - tmp40*tmp41 - tmp40*tmp42 - tmp46
    C_H = beta_0_p*tmp60 + beta_1c_p*tmp59 - beta_1c_p*tmp84 + beta_1c_p*tmp85 - beta_1s*tmp43*tmp55 + beta_1s_p*tmp109 + beta_1s_p*tmp112 - beta_1s_p*tmp51 - beta_1s_p*tmp53 + beta_1s_p*tmp61 + beta_1s_p*tmp66 + beta_1s_p*tmp67 - beta_1s_p*tmp83 + lambda_0*tmp49 + lambda_0*tmp57 + lambda_0*tmp77 + lambda_1c*tmp59 - lambda_1c*tmp84 + lambda_1c*tmp85 + lambda_1s*tmp109 + lambda_1s*tmp112 - lambda_1s*tmp51 - lambda_1s*tmp53 + lambda_1s*tmp61 + lambda_1s*tmp66 + lambda_1s*tmp67 - lambda_1s*tmp83 + mu_x*tmp48 + mu_x*tmp90 - mu_y*q_bar_h*tmp94 - mu_y*theta_1s*tmp103 - mu_z*s_Omega*tmp75 - mu_z*tmp49 - mu_z*tmp77 + (1.0/32.0)*p_bar_h*tmp105 - q_bar_h*tmp104*tmp35 - q_bar_h*tmp59 + q_bar_h*tmp84 - q_bar_h*tmp85 - theta_0*tmp9*tmp98 - theta_1c*tmp43*tmp60 - theta_1c*tmp59 - theta_1s*tmp100*tmp21 + theta_1s*tmp65 - 3.0/32.0*theta_1s*tmp99 - tmp100*tmp81 + (1.0/2.0)*tmp105*tmp8 + tmp106*tmp107 + tmp106*tmp94 + tmp107*tmp110 + tmp110*tmp94 - tmp114*tmp27 - tmp115*tmp27 - tmp19*tmp32 + tmp24*tmp62 + tmp24*tmp63 + tmp24*tmp89 - tmp29*tmp56 - tmp29*tmp73 + tmp38*tmp64 + tmp51*tmp74 + tmp52*tmp98 - tmp55*tmp76 - tmp56 - tmp58 - tmp61*tmp74 - tmp68*tmp69 - tmp7*tmp81 - tmp70*tmp71 - tmp70*tmp72 + tmp75*tmp87 - 1.0/32.0*tmp78*tmp86 - tmp79*tmp80 + tmp79*tmp88 + (3.0/4.0)*tmp8*tmp87*tmp9 + tmp91*tmp92 + tmp92*tmp93 - tmp95*tmp97
    C_Y = (3.0/8.0)*N_b*a_0*beta_0*beta_0_p*c*mu_x*s_Omega*tmp0*tmp2 + (1.0/2.0)*N_b*a_0*beta_0*beta_1c*c*s_Omega*tmp0*tmp18*tmp2 + (1.0/12.0)*N_b*a_0*beta_0*beta_1s_p*c*s_Omega*tmp0*tmp2 + (3.0/4.0)*N_b*a_0*beta_0*c*lambda_0*mu_x*s_Omega*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*beta_0*c*lambda_1s*s_Omega*tmp0*tmp2 + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1c_p*c*s_Omega*tmp0*tmp2 + (1.0/4.0)*N_b*a_0*beta_0_p*beta_1s*c*s_Omega*tmp0*tmp2 + (1.0/6.0)*N_b*a_0*beta_0_p*c*lambda_1c*s_Omega*tmp0*tmp2 + (7.0/32.0)*N_b*a_0*beta_1c*beta_1c_p*c*mu_x*s_Omega*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*mu_x*s_Omega*tmp0*tmp2 + (7.0/32.0)*N_b*a_0*beta_1c*c*lambda_1c*mu_x*s_Omega*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*beta_1c*c*mu_y*p_bar_h*s_Omega*tmp0*tmp2 + (1.0/4.0)*N_b*a_0*beta_1c_p*c*lambda_0*s_Omega*tmp0*tmp2 + (5.0/32.0)*N_b*a_0*beta_1s*beta_1s_p*c*mu_x*s_Omega*tmp0*tmp2 + (3.0/8.0)*N_b*a_0*beta_1s*c*lambda_0*s_Omega*tmp0*tmp2 + (5.0/32.0)*N_b*a_0*beta_1s*c*lambda_1s*mu_x*s_Omega*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*beta_1s*c*mu_y*q_bar_h*tmp0*tmp2 + (1.0/4.0)*N_b*a_0*c*lambda_0*lambda_1c*s_Omega*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*c*mu_x*p_bar_h*theta_1c*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*c*mu_x*q_bar_h*s_Omega*theta_1s*tmp0*tmp2 + (1.0/4.0)*N_b*a_0*c*mu_y*mu_z*theta_0*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*mu_y*mu_z*theta_tw*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*c*mu_y*p_bar_h*s_Omega*theta_1s*tmp0*tmp2 + (3.0/32.0)*N_b*a_0*c*mu_y*q_bar_h*theta_1c*tmp0*tmp2 + (1.0/4.0)*N_b*a_0*c*mu_z*q_bar_h*s_Omega*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*mu_z*s_Omega*theta_1c*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*c*q_bar_h*s_Omega*theta_0*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*c*q_bar_h*s_Omega*theta_tw*tmp0*tmp2 - beta_0*tmp126*tmp18*tmp50 - beta_1c_p*tmp117 - beta_1c_p*tmp120 - beta_1c_p*tmp127 - beta_1c_p*tmp16*tmp81 - beta_1s_p*tmp121 - beta_1s_p*tmp128 - lambda_0*theta_tw*tmp44 - lambda_1c*tmp117 - lambda_1c*tmp120 - lambda_1c*tmp127 - lambda_1c*tmp16*tmp81 - lambda_1s*tmp121 - lambda_1s*tmp128 - 5.0/32.0*mu_x*tmp68 - mu_y*theta_0*tmp51 - mu_y*tmp48 - mu_y*tmp90 - 3.0/8.0*mu_z*tmp111 - 7.0/32.0*q_bar_h*tmp105 - s_Omega*theta_1c*tmp65 - s_Omega*theta_1s*tmp59 - 3.0/8.0*theta_0*tmp129*tmp21 - theta_1c*tmp21*tmp55 - theta_1c*tmp23*tmp87 - theta_tw*tmp125*tmp50 - tmp104*tmp91 - tmp104*tmp93 - tmp106*tmp122 - tmp106*tmp123 - tmp110*tmp122 - tmp110*tmp123 - tmp111*tmp19 - tmp113*tmp76 - tmp114*tmp18 - tmp115*tmp18 - tmp115 - tmp116*tmp44 - tmp118*tmp51 - tmp118*tmp53 - tmp119*tmp86 - tmp124*tmp71 - tmp124*tmp72 - tmp125*tmp97 - tmp27*tmp56 - tmp27*tmp73 - tmp33*tmp64 - tmp44*tmp62 - tmp44*tmp89 - tmp64*tmp78
    C_Q = (1.0/6.0)*N_b*a_0*beta_0*beta_1s_p*c*mu_y*s_Omega*tmp0*tmp2 + (1.0/6.0)*N_b*a_0*beta_0*c*lambda_1s*mu_y*s_Omega*tmp0*tmp2 + (1.0/6.0)*N_b*a_0*beta_0*c*mu_x*q_bar_h*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*beta_0*c*mu_x*theta_1c*tmp0*tmp2 + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1s*c*mu_y*s_Omega*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_x*theta_1s*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_y*s_Omega*theta_1c*tmp0*tmp2 + (1.0/3.0)*N_b*a_0*beta_0_p*c*mu_z*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*beta_0_p*c*theta_0*tmp0*tmp2 + (1.0/10.0)*N_b*a_0*beta_0_p*c*theta_tw*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*mu_x*mu_y*s_Omega*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s_p*c*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*beta_1c*c*lambda_1s*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*beta_1c*c*mu_x*mu_y*s_Omega*theta_1c*tmp0*tmp2 + (1.0/4.0)*N_b*a_0*beta_1c*c*mu_x*mu_z*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*beta_1c*c*theta_1s*tmp0*tmp18*tmp2 + (1.0/12.0)*N_b*a_0*beta_1c_p*c*mu_y*s_Omega*theta_0*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*mu_y*s_Omega*theta_tw*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*beta_1c_p*c*q_bar_h*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*theta_1c*tmp0*tmp2 + (1.0/4.0)*N_b*a_0*beta_1s*c*lambda_0*mu_y*s_Omega*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*beta_1s*c*q_bar_h*tmp0*tmp2 + (1.0/32.0)*N_b*a_0*beta_1s*c*theta_1c*tmp0*tmp18*tmp2 + (1.0/16.0)*N_b*a_0*beta_1s*c*theta_1c*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*beta_1s_p*c*mu_x*theta_0*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*mu_x*theta_tw*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*beta_1s_p*c*p_bar_h*s_Omega*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*theta_1s*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_x*theta_1s*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_y*s_Omega*theta_1c*tmp0*tmp2 + (1.0/2.0)*N_b*a_0*c*lambda_0*mu_z*tmp0*tmp2 + (1.0/6.0)*N_b*a_0*c*lambda_0*theta_0*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*lambda_0*theta_tw*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*theta_0*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*theta_tw*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*lambda_1c*q_bar_h*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*c*lambda_1c*theta_1c*tmp0*tmp2 + (1.0/12.0)*N_b*a_0*c*lambda_1s*mu_x*theta_0*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*c*lambda_1s*mu_x*theta_tw*tmp0*tmp2 + (1.0/8.0)*N_b*a_0*c*lambda_1s*p_bar_h*s_Omega*tmp0*tmp2 + (1.0/16.0)*N_b*a_0*c*lambda_1s*theta_1s*tmp0*tmp2 + (1.0/8.0)*N_b*c*delta*tmp0*tmp18*tmp2 + (1.0/8.0)*N_b*c*delta*tmp0*tmp2*tmp29 + (1.0/8.0)*N_b*c*delta*tmp0*tmp2 - beta_0*tmp133*tmp38 - (beta_0_p*beta_0_p)*tmp23 - (beta_1c_p*beta_1c_p)*tmp16 - beta_1c_p*lambda_1c*tmp23 - beta_1c_p*tmp119 - beta_1c_p*tmp134 - (beta_1s_p*beta_1s_p)*tmp16 - beta_1s_p*lambda_1s*tmp23 - (lambda_0*lambda_0)*tmp50 - lambda_0*mu_x*tmp60 - 1.0/3.0*lambda_0*tmp52 - (lambda_1c*lambda_1c)*tmp16 - lambda_1c*tmp119 - lambda_1c*tmp134 - (lambda_1s*lambda_1s)*tmp16 - mu_x*tmp32*tmp88 - mu_x*tmp58 - mu_y*mu_z*tmp113 - (mu_z*mu_z)*tmp50 - mu_z*theta_tw*tmp23 - (p_bar_h*p_bar_h)*tmp16 - p_bar_h*s_Omega*tmp55 - (q_bar_h*q_bar_h)*tmp16 - q_bar_h*tmp43*tmp66 - theta_1c*tmp37 - theta_1c*tmp39 - theta_1c*tmp46 - theta_1s*tmp101*tmp14*tmp27 - theta_1s*tmp15 - theta_1s*tmp30*tmp32 - theta_tw*tmp21*tmp7 - theta_tw*tmp37*tmp43 - tmp11*tmp126 - tmp116*tmp16 - tmp126*tmp7 - tmp130*tmp18 - tmp130*tmp29 - tmp131*tmp30 - tmp131*tmp36 - tmp132*tmp41 - tmp132*tmp42 - tmp135*tmp33 - tmp135*tmp78 - tmp16*tmp63 - tmp19*tmp96 - tmp80*tmp99
    L_h = -tmp101*tmp136
    M_h = -tmp12*tmp136
    C_QT = (1.0/12.0)*N_bT*a_0T*beta_0T*beta_1sT*c_T*mu_yT*s_Omega*tmp0*tmp137*tmp152 + (1.0/6.0)*N_bT*a_0T*beta_0T*c_T*mu_zT*tmp0*tmp137*tmp152 + (1.0/8.0)*N_bT*a_0T*beta_1cT*beta_1sT*c_T*mu_xT*mu_yT*s_Omega*tmp0*tmp137 + (1.0/16.0)*N_bT*a_0T*beta_1cT*beta_1sT*c_T*tmp0*tmp137*tmp139*tmp152 + (1.0/4.0)*N_bT*a_0T*beta_1cT*c_T*mu_xT*mu_zT*tmp0*tmp137 + (1.0/8.0)*N_bT*a_0T*beta_1cT*c_T*mu_yT*mu_zT*s_Omega*tmp0*tmp137*tmp152 + (1.0/4.0)*N_bT*a_0T*beta_1sT*c_T*lambda_0T*mu_yT*s_Omega*tmp0*tmp137 + (1.0/8.0)*N_bT*a_0T*beta_1sT*c_T*mu_xT*mu_zT*tmp0*tmp137*tmp152 + (1.0/2.0)*N_bT*a_0T*c_T*lambda_0T*mu_zT*tmp0*tmp137 + (1.0/6.0)*N_bT*a_0T*c_T*lambda_0T*theta_0T*tmp0*tmp137 + (1.0/16.0)*N_bT*a_0T*c_T*mu_xT*mu_yT*s_Omega*tmp0*tmp137*tmp146*tmp152 + (1.0/8.0)*N_bT*c_T*delta_T*tmp0*tmp137*tmp138 + (1.0/8.0)*N_bT*c_T*delta_T*tmp0*tmp137*tmp139 + (1.0/8.0)*N_bT*c_T*delta_T*tmp0*tmp137 - 1.0/12.0*beta_0T*beta_1cT*tmp147*tmp159 - beta_1cT*tmp138*tmp144*tmp158 - beta_1cT*tmp142*tmp153 - beta_1sT*mu_xT*tmp155 - beta_1sT*mu_zT*tmp142*tmp156 - (lambda_0T*lambda_0T)*tmp142 - lambda_0T*tmp147*tmp152*tmp154 - lambda_0T*tmp148*tmp152*tmp157 - (mu_zT*mu_zT)*tmp142 - 1.0/6.0*mu_zT*theta_0T*tmp147 - tmp138*tmp143*tmp151 - tmp138*tmp146*tmp150 - tmp138*tmp149 - tmp139*tmp143*tmp150 - tmp139*tmp146*tmp151 - tmp139*tmp149 - tmp144*tmp146 - tmp145*tmp156*tmp159 - tmp145 - tmp148*tmp153*tmp158 - tmp155*tmp157
    return (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_Q_R(
    params, C_Q, C_QT, L_h, M_h, Omega, rho,
):
    """Stage entries Q_R, L_hb, M_hb, N_hb, Q_T, shared by aircraft_rhs,
    aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield, aircraft_rhs_lag,
    aircraft_rhs_static_inflow, aircraft_rhs_quaternion, aircraft_outputs, aircraft_loads.

    Operations after cse: 16"""
    R = params[7]  # rotor_radius [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    eta_T = params[147]  # tail_rotor_drive_fraction [1]
    tmp0 = math.pi*(Omega*Omega)*rho
    Q_R = C_Q*R**5.0*tmp0
    L_hb = L_h*math.cos(gamma_s)
    M_hb = M_h
    N_hb = L_h*math.sin(gamma_s)
    Q_T = C_QT*R_T**5.0*eta_T*(g_T*g_T)*tmp0
    return (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    )


@njit(cache=True, fastmath=True)
def _stage_X_fuselage(
    params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF, w,
    w_wbE, w_wbF,
):
    """Stage entries X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage,
    X_tailplane, Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin,
    Z_fin, L_fin, M_fin, N_fin, shared by aircraft_rhs, aircraft_rhs_quasi_steady_flap,
    aircraft_rhs_padfield, aircraft_rhs_lag, aircraft_rhs_static_inflow, aircraft_rhs_quaternion,
    aircraft_outputs, aircraft_loads.

    Operations after cse: 591"""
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
    s_ft = params[50]  # fuselage_data_form [1]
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
    S_tp = params[96]  # tailplane_area [m^2]
    a_tp = params[97]  # tailplane_lift_curve_slope [1/rad]
    c_tp3 = params[98]  # tailplane_lift_cubic [1/rad^2]
    alpha_0tp = params[99]  # tailplane_incidence [rad]
    l_tp = params[100]  # tailplane_arm [m]
    h_tp = params[101]  # tailplane_height [m]
    C_Ntp = params[102]  # tailplane_flat_plate_coefficient [1]
    k_tp = params[103]  # tailplane_downwash_factor [1]
    S_fn = params[104]  # fin_area [m^2]
    a_fn = params[105]  # fin_lift_curve_slope [1/rad]
    c_fn3 = params[106]  # fin_lift_cubic [1/rad^2]
    beta_0fn = params[107]  # fin_incidence [rad]
    l_fn = params[108]  # fin_arm [m]
    h_fn = params[109]  # fin_height [m]
    C_Nfn = params[110]  # fin_flat_plate_coefficient [1]
    tmp0 = math.sin(gamma_s)
    tmp1 = lambda_0 - mu_z
    tmp2 = tmp1**8.0
    tmp3 = Omega*R*lambda_0*tmp2
    tmp4 = tmp0*tmp3
    tmp5 = math.cos(gamma_s)
    tmp6 = h_R*tmp5 - tmp0*x_cg
    tmp7 = 1.0/(R)
    tmp8 = mu_x*tmp7
    tmp9 = tmp1*tmp7
    tmp10 = (mu_y*mu_y)/(R*R)
    tmp11 = tmp2 + 1.0e-40
    tmp12 = k_f/(tmp11 + ((tmp10*(tmp6*tmp6) + ((tmp6*tmp8 + tmp9*(h_R*tmp0 + tmp5*x_cg))*(tmp6*tmp8 + tmp9*(h_R*tmp0 + tmp5*x_cg))))*(tmp10*(tmp6*tmp6) + ((tmp6*tmp8 + tmp9*(h_R*tmp0 + tmp5*x_cg))*(tmp6*tmp8 + tmp9*(h_R*tmp0 + tmp5*x_cg))))*(tmp10*(tmp6*tmp6) + ((tmp6*tmp8 + tmp9*(h_R*tmp0 + tmp5*x_cg))*(tmp6*tmp8 + tmp9*(h_R*tmp0 + tmp5*x_cg))))*(tmp10*(tmp6*tmp6) + ((tmp6*tmp8 + tmp9*(h_R*tmp0 + tmp5*x_cg))*(tmp6*tmp8 + tmp9*(h_R*tmp0 + tmp5*x_cg))))))
    tmp13 = tmp12*tmp4 + u - u_wbF
    tmp14 = tmp13*abs(tmp13)
    tmp15 = X_f0*tmp14
    tmp16 = v - v_wbF
    tmp17 = (tmp16*tmp16)
    tmp18 = -w
    tmp19 = tmp3*tmp5
    tmp20 = tmp12*tmp19 + tmp18 + w_wbF
    tmp21 = -tmp20
    tmp22 = (tmp13*tmp13) + (tmp21*tmp21)
    tmp23 = tmp17 + tmp22
    tmp24 = math.sqrt(tmp22 + math.exp(-tmp22))
    tmp25 = 0.76604444311897801*tmp24
    tmp26 = math.atan2(tmp21, ((tmp13) if (tmp13 > tmp25) else (tmp25)))
    tmp27 = (tmp26*tmp26)
    tmp28 = (tmp26*tmp26*tmp26)
    tmp29 = 1.0/(tmp24)
    tmp30 = tmp13*tmp29
    tmp31 = 5.7587704831436314*tmp30 - 4.411474127809771
    tmp32 = tmp23 + math.exp(-tmp23)
    tmp33 = tmp17/tmp32
    tmp34 = 1.3949308436346985 - 3.3761185149839424*tmp33
    tmp35 = ((1.0) if (tmp30 >= 0.93969262078590843) else (0.0) if (tmp30 <= 0.76604444311897801) else ((tmp31*tmp31*tmp31)*(-86.38155724715447*tmp30 + 6.0*(tmp31*tmp31) + 76.172111917146566)))*((1.0) if (tmp33 <= 0.11697777844051097) else (0.0) if (tmp33 >= 0.41317591116653473) else ((tmp34*tmp34*tmp34)*(50.641777724759135*tmp33 + 6.0*(tmp34*tmp34) - 10.923962654520478)))
    tmp36 = 1.0/(V_ref_f*V_ref_f)
    tmp37 = 1.0/(rho_ref_f)
    tmp38 = rho*tmp36*tmp37
    tmp39 = tmp38*(tmp15 + tmp35*(-tmp15 + tmp23*(X_f0 + X_f1*tmp26 + X_f2*tmp27 + X_f3*tmp28)))
    tmp40 = X_ftp00*tmp14
    tmp41 = (1.0/9.0)*math.pi
    tmp42 = 1.0/(math.pi)
    tmp43 = 36.0*tmp42
    tmp44 = tmp43*(tmp26 + tmp41)
    tmp45 = 0.2679491924311227*tmp30
    tmp46 = tmp21*tmp29
    tmp47 = -tmp46
    tmp48 = (tmp45 < tmp47)
    tmp49 = (1.0/12.0)*math.pi
    tmp50 = tmp43*(tmp26 + tmp49)
    tmp51 = 0.17632698070846498*tmp30
    tmp52 = (tmp51 < tmp47)
    tmp53 = (1.0/18.0)*math.pi
    tmp54 = tmp43*(tmp26 + tmp53)
    tmp55 = 0.087488663525924007*tmp30
    tmp56 = (tmp55 < tmp47)
    tmp57 = (1.0/36.0)*math.pi
    tmp58 = tmp43*(tmp26 + tmp57)
    tmp59 = (tmp46 < 0.0)
    tmp60 = tmp26*tmp43
    tmp61 = (tmp55 > tmp46)
    tmp62 = -tmp57
    tmp63 = tmp43*(tmp26 + tmp62)
    tmp64 = (tmp51 > tmp46)
    tmp65 = -tmp53
    tmp66 = tmp43*(tmp26 + tmp65)
    tmp67 = (tmp45 > tmp46)
    tmp68 = -tmp49
    tmp69 = tmp43*(tmp26 + tmp68)
    tmp70 = tmp16/math.sqrt(tmp32)
    tmp71 = math.asin(((-0.64278760968653925) if (tmp70 < -0.64278760968653925) else (0.64278760968653925) if (tmp70 > 0.64278760968653925) else (tmp70)))
    tmp72 = (tmp71*tmp71)
    tmp73 = (tmp71*tmp71*tmp71)
    tmp74 = Y_f90*tmp16*abs(tmp16)
    tmp75 = -tmp74
    tmp76 = tmp13*tmp16
    tmp77 = Y_f0*tmp14 + Y_f1*tmp76 + tmp75
    tmp78 = tmp38*(tmp35*(tmp23*(Y_f0 + Y_f1*tmp71 + Y_f2*tmp72 + Y_f3*tmp73) - tmp77) + tmp77)
    tmp79 = Y_ftp00*tmp14
    tmp80 = tmp43*(tmp41 + tmp71)
    tmp81 = (tmp70 < -0.25881904510252074)
    tmp82 = tmp43*(tmp49 + tmp71)
    tmp83 = (tmp70 < -0.17364817766693033)
    tmp84 = tmp43*(tmp53 + tmp71)
    tmp85 = (tmp70 < -0.087155742747658166)
    tmp86 = tmp43*(tmp57 + tmp71)
    tmp87 = (tmp70 < 0.0)
    tmp88 = -Y_ftp05
    tmp89 = tmp43*tmp71
    tmp90 = (tmp70 < 0.087155742747658166)
    tmp91 = tmp43*(tmp62 + tmp71)
    tmp92 = (tmp70 < 0.17364817766693033)
    tmp93 = tmp43*(tmp65 + tmp71)
    tmp94 = (tmp70 < 0.25881904510252074)
    tmp95 = tmp43*(tmp68 + tmp71)
    tmp96 = 18.0*tmp42
    tmp97 = tmp76*tmp96
    tmp98 = tmp97*(-Y_ftm05 - tmp88)
    tmp99 = Z_f90*tmp21*abs(tmp20)
    tmp100 = -tmp99
    tmp101 = tmp13*tmp21
    tmp102 = Z_f0*tmp14 + Z_f1*tmp101 + tmp100
    tmp103 = tmp38*(tmp102 + tmp35*(-tmp102 + tmp23*(Z_f0 + Z_f1*tmp26 + Z_f2*tmp27 + Z_f3*tmp28)))
    tmp104 = Z_ftp00*tmp14
    tmp105 = -Z_ftp05
    tmp106 = tmp101*tmp96
    tmp107 = tmp106*(-Z_ftm05 - tmp105)
    tmp108 = tmp99*x_fp
    tmp109 = M_f0*tmp14 + M_f1*tmp101 + tmp108
    tmp110 = tmp38*(tmp109 + tmp35*(-tmp109 + tmp23*(M_f0 + M_f1*tmp26 + M_f2*tmp27 + M_f3*tmp28)))
    tmp111 = -M_ftp05
    tmp112 = M_ftp00*tmp14 + tmp106*(-M_ftm05 - tmp111) + tmp108
    tmp113 = -tmp74*x_fs
    tmp114 = N_f0*tmp14 + N_f1*tmp76 + tmp113
    tmp115 = tmp38*(tmp114 + tmp35*(-tmp114 + tmp23*(N_f0 + N_f1*tmp71 + N_f2*tmp72 + N_f3*tmp73)))
    tmp116 = -N_ftp05
    tmp117 = N_ftp00*tmp14 + tmp113 + tmp97*(-N_ftm05 - tmp116)
    tmp118 = h_R - h_tp
    tmp119 = -l_tp + x_cg
    tmp120 = -tmp0*tmp119 + tmp118*tmp5
    tmp121 = k_tp/(tmp11 + ((tmp10*(tmp120*tmp120) + ((tmp120*tmp8 + tmp9*(tmp0*tmp118 + tmp119*tmp5))*(tmp120*tmp8 + tmp9*(tmp0*tmp118 + tmp119*tmp5))))*(tmp10*(tmp120*tmp120) + ((tmp120*tmp8 + tmp9*(tmp0*tmp118 + tmp119*tmp5))*(tmp120*tmp8 + tmp9*(tmp0*tmp118 + tmp119*tmp5))))*(tmp10*(tmp120*tmp120) + ((tmp120*tmp8 + tmp9*(tmp0*tmp118 + tmp119*tmp5))*(tmp120*tmp8 + tmp9*(tmp0*tmp118 + tmp119*tmp5))))*(tmp10*(tmp120*tmp120) + ((tmp120*tmp8 + tmp9*(tmp0*tmp118 + tmp119*tmp5))*(tmp120*tmp8 + tmp9*(tmp0*tmp118 + tmp119*tmp5))))))
    tmp122 = -h_tp*q + tmp121*tmp4 + u - u_wbE
    tmp123 = l_tp*q - tmp121*tmp19 - tmp18 - w_wbE
    tmp124 = math.sin(alpha_0tp)
    tmp125 = math.cos(alpha_0tp)
    tmp126 = tmp122*tmp124 + tmp123*tmp125
    tmp127 = tmp122*tmp125 - tmp123*tmp124
    tmp128 = (tmp126*tmp126) + (tmp127*tmp127)
    tmp129 = math.sqrt(tmp128 + math.exp(-tmp128))
    tmp130 = 0.76604444311897801*tmp129
    tmp131 = math.atan2(tmp126, ((tmp127) if (tmp127 > tmp130) else (tmp130)))
    tmp132 = 1.0/(tmp129)
    tmp133 = C_Ntp*tmp126*tmp132
    tmp134 = tmp127*tmp132
    tmp135 = 5.7587704831436314*tmp134 - 4.411474127809771
    tmp136 = (1.0/2.0)*rho
    tmp137 = S_tp*tmp136*((tmp122*tmp122) + (tmp123*tmp123))*(tmp133 + (a_tp*(c_tp3*(tmp131*tmp131*tmp131) + tmp131) - tmp133)*((1.0) if (tmp134 >= 0.93969262078590843) else (0.0) if (tmp134 <= 0.76604444311897801) else ((tmp135*tmp135*tmp135)*(-86.38155724715447*tmp134 + 6.0*(tmp135*tmp135) + 76.172111917146566))))
    tmp138 = -h_fn*q + u - u_wbE
    tmp139 = h_fn*p - l_fn*r + v - v_wbE
    tmp140 = math.sin(beta_0fn)
    tmp141 = math.cos(beta_0fn)
    tmp142 = tmp138*tmp140 + tmp139*tmp141
    tmp143 = tmp138*tmp141 - tmp139*tmp140
    tmp144 = (tmp142*tmp142) + (tmp143*tmp143)
    tmp145 = math.sqrt(tmp144 + math.exp(-tmp144))
    tmp146 = 0.76604444311897801*tmp145
    tmp147 = math.atan2(tmp142, ((tmp143) if (tmp143 > tmp146) else (tmp146)))
    tmp148 = 1.0/(tmp145)
    tmp149 = C_Nfn*tmp142*tmp148
    tmp150 = tmp143*tmp148
    tmp151 = 5.7587704831436314*tmp150 - 4.411474127809771
    tmp152 = S_fn*tmp136*((tmp138*tmp138) + (tmp139*tmp139))*(tmp149 + (a_fn*(c_fn3*(tmp147*tmp147*tmp147) + tmp147) - tmp149)*((1.0) if (tmp150 >= 0.93969262078590843) else (0.0) if (tmp150 <= 0.76604444311897801) else ((tmp151*tmp151*tmp151)*(-86.38155724715447*tmp150 + 6.0*(tmp151*tmp151) + 76.172111917146566))))
    X_fuselage = s_ft*(rho*tmp36*tmp37*(tmp35*(tmp23*((X_ftm20 + tmp44*(X_ftm15 - X_ftm20)) if tmp48 else (X_ftm15 + tmp50*(X_ftm10 - X_ftm15)) if tmp52 else (X_ftm10 + tmp54*(X_ftm05 - X_ftm10)) if tmp56 else (X_ftm05 + tmp58*(-X_ftm05 + X_ftp00)) if tmp59 else (X_ftp00 + tmp60*(-X_ftp00 + X_ftp05)) if tmp61 else (X_ftp05 + tmp63*(-X_ftp05 + X_ftp10)) if tmp64 else (X_ftp10 + tmp66*(-X_ftp10 + X_ftp15)) if tmp67 else (X_ftp15 + tmp69*(-X_ftp15 + X_ftp20))) - tmp40) + tmp40) - tmp39) + tmp39
    Y_fuselage = s_ft*(rho*tmp36*tmp37*(tmp35*(tmp23*((Y_ftm20 + tmp80*(Y_ftm15 - Y_ftm20)) if tmp81 else (Y_ftm15 + tmp82*(Y_ftm10 - Y_ftm15)) if tmp83 else (Y_ftm10 + tmp84*(Y_ftm05 - Y_ftm10)) if tmp85 else (Y_ftm05 + tmp86*(-Y_ftm05 + Y_ftp00)) if tmp87 else (Y_ftp00 + tmp89*(-Y_ftp00 - tmp88)) if tmp90 else (Y_ftp05 + tmp91*(-Y_ftp05 + Y_ftp10)) if tmp92 else (Y_ftp10 + tmp93*(-Y_ftp10 + Y_ftp15)) if tmp94 else (Y_ftp15 + tmp95*(-Y_ftp15 + Y_ftp20))) + tmp74 - tmp79 - tmp98) + tmp75 + tmp79 + tmp98) - tmp78) + tmp78
    Z_fuselage = s_ft*(rho*tmp36*tmp37*(tmp100 + tmp104 + tmp107 + tmp35*(-tmp104 - tmp107 + tmp23*((Z_ftm20 + tmp44*(Z_ftm15 - Z_ftm20)) if tmp48 else (Z_ftm15 + tmp50*(Z_ftm10 - Z_ftm15)) if tmp52 else (Z_ftm10 + tmp54*(Z_ftm05 - Z_ftm10)) if tmp56 else (Z_ftm05 + tmp58*(-Z_ftm05 + Z_ftp00)) if tmp59 else (Z_ftp00 + tmp60*(-Z_ftp00 - tmp105)) if tmp61 else (Z_ftp05 + tmp63*(-Z_ftp05 + Z_ftp10)) if tmp64 else (Z_ftp10 + tmp66*(-Z_ftp10 + Z_ftp15)) if tmp67 else (Z_ftp15 + tmp69*(-Z_ftp15 + Z_ftp20))) + tmp99)) - tmp103) + tmp103
    L_fuselage = 0.0
    M_fuselage = s_ft*(rho*tmp36*tmp37*(tmp112 + tmp35*(-tmp112 + tmp23*((M_ftm20 + tmp44*(M_ftm15 - M_ftm20)) if tmp48 else (M_ftm15 + tmp50*(M_ftm10 - M_ftm15)) if tmp52 else (M_ftm10 + tmp54*(M_ftm05 - M_ftm10)) if tmp56 else (M_ftm05 + tmp58*(-M_ftm05 + M_ftp00)) if tmp59 else (M_ftp00 + tmp60*(-M_ftp00 - tmp111)) if tmp61 else (M_ftp05 + tmp63*(-M_ftp05 + M_ftp10)) if tmp64 else (M_ftp10 + tmp66*(-M_ftp10 + M_ftp15)) if tmp67 else (M_ftp15 + tmp69*(-M_ftp15 + M_ftp20))))) - tmp110) + tmp110
    N_fuselage = s_ft*(rho*tmp36*tmp37*(tmp117 + tmp35*(-tmp117 + tmp23*((N_ftm20 + tmp80*(N_ftm15 - N_ftm20)) if tmp81 else (N_ftm15 + tmp82*(N_ftm10 - N_ftm15)) if tmp83 else (N_ftm10 + tmp84*(N_ftm05 - N_ftm10)) if tmp85 else (N_ftm05 + tmp86*(-N_ftm05 + N_ftp00)) if tmp87 else (N_ftp00 + tmp89*(-N_ftp00 - tmp116)) if tmp90 else (N_ftp05 + tmp91*(-N_ftp05 + N_ftp10)) if tmp92 else (N_ftp10 + tmp93*(-N_ftp10 + N_ftp15)) if tmp94 else (N_ftp15 + tmp95*(-N_ftp15 + N_ftp20))))) - tmp115) + tmp115
    X_tailplane = 0.0
    Y_tailplane = 0.0
    Z_tailplane = -tmp137
    L_tailplane = 0.0
    M_tailplane = -l_tp*tmp137
    N_tailplane = 0.0
    X_fin = 0.0
    Y_fin = -tmp152
    Z_fin = 0.0
    L_fin = -h_fn*tmp152
    M_fin = 0.0
    N_fin = l_fn*tmp152
    return (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_C_11(
    Phi, Psi, Theta,
):
    """Stage entries C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, shared by aircraft_rhs,
    aircraft_rhs_fixed_speed, aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield,
    aircraft_rhs_lag, aircraft_rhs_static_inflow, aircraft_outputs, aircraft_loads.

    Operations after cse: 24"""
    tmp0 = math.cos(Psi)
    tmp1 = math.cos(Theta)
    tmp2 = math.sin(Psi)
    tmp3 = math.sin(Theta)
    tmp4 = math.cos(Phi)
    tmp5 = math.sin(Phi)
    tmp6 = tmp0*tmp5
    tmp7 = tmp0*tmp4
    tmp8 = tmp2*tmp5
    C_11 = tmp0*tmp1
    C_12 = tmp1*tmp2
    C_13 = -tmp3
    C_21 = -tmp2*tmp4 + tmp3*tmp6
    C_22 = tmp3*tmp8 + tmp7
    C_23 = tmp1*tmp5
    C_31 = tmp3*tmp7 + tmp8
    C_32 = tmp2*tmp3*tmp4 - tmp6
    C_33 = tmp1*tmp4
    return (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_F_n1(
    params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
):
    """Stage entries F_n1, F_n2, F_n3, F_n4, shared by aircraft_rhs, aircraft_rhs_fixed_speed,
    aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield, aircraft_rhs_lag,
    aircraft_rhs_static_inflow, aircraft_rhs_quaternion, aircraft_outputs, aircraft_loads.

    Operations after cse: 113"""
    h_G = params[6]  # ground_elevation [m]
    x_c1 = params[148]  # contact_1_forward [m]
    y_c1 = params[149]  # contact_1_starboard [m]
    z_c1 = params[150]  # contact_1_below [m]
    K_c1 = params[151]  # contact_1_stiffness [N/m]
    C_c1 = params[152]  # contact_1_damping [N*s/m]
    x_c2 = params[154]  # contact_2_forward [m]
    y_c2 = params[155]  # contact_2_starboard [m]
    z_c2 = params[156]  # contact_2_below [m]
    K_c2 = params[157]  # contact_2_stiffness [N/m]
    C_c2 = params[158]  # contact_2_damping [N*s/m]
    x_c3 = params[160]  # contact_3_forward [m]
    y_c3 = params[161]  # contact_3_starboard [m]
    z_c3 = params[162]  # contact_3_below [m]
    K_c3 = params[163]  # contact_3_stiffness [N/m]
    C_c3 = params[164]  # contact_3_damping [N*s/m]
    x_c4 = params[166]  # contact_4_forward [m]
    y_c4 = params[167]  # contact_4_starboard [m]
    z_c4 = params[168]  # contact_4_below [m]
    K_c4 = params[169]  # contact_4_stiffness [N/m]
    C_c4 = params[170]  # contact_4_damping [N*s/m]
    tmp0 = h_G + z_E
    tmp1 = C_13*x_c1 + C_23*y_c1 + C_33*z_c1 + tmp0
    tmp2 = C_c1*(C_13*(q*z_c1 - r*y_c1 + u) + C_23*(-p*z_c1 + r*x_c1 + v) + C_33*(p*y_c1 - q*x_c1 + w)) + K_c1*tmp1
    tmp3 = C_13*x_c2 + C_23*y_c2 + C_33*z_c2 + tmp0
    tmp4 = C_c2*(C_13*(q*z_c2 - r*y_c2 + u) + C_23*(-p*z_c2 + r*x_c2 + v) + C_33*(p*y_c2 - q*x_c2 + w)) + K_c2*tmp3
    tmp5 = C_13*x_c3 + C_23*y_c3 + C_33*z_c3 + tmp0
    tmp6 = C_c3*(C_13*(q*z_c3 - r*y_c3 + u) + C_23*(-p*z_c3 + r*x_c3 + v) + C_33*(p*y_c3 - q*x_c3 + w)) + K_c3*tmp5
    tmp7 = C_13*x_c4 + C_23*y_c4 + C_33*z_c4 + tmp0
    tmp8 = C_c4*(C_13*(q*z_c4 - r*y_c4 + u) + C_23*(-p*z_c4 + r*x_c4 + v) + C_33*(p*y_c4 - q*x_c4 + w)) + K_c4*tmp7
    F_n1 = ((0.0) if (tmp1 <= 0.0) or (tmp2 <= 0.0) else (tmp2))
    F_n2 = ((0.0) if (tmp3 <= 0.0) or (tmp4 <= 0.0) else (tmp4))
    F_n3 = ((0.0) if (tmp5 <= 0.0) or (tmp6 <= 0.0) else (tmp6))
    F_n4 = ((0.0) if (tmp7 <= 0.0) or (tmp8 <= 0.0) else (tmp8))
    return (
        F_n1, F_n2, F_n3, F_n4,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_Phi_fb(
    Phi, Theta,
):
    """Stage entries Phi_fb, Theta_fb, shared by aircraft_rhs, aircraft_rhs_fixed_speed,
    aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield, aircraft_rhs_lag,
    aircraft_rhs_static_inflow, aircraft_jacobian.

    Operations after cse: 0"""
    Phi_fb = Phi
    Theta_fb = Theta
    return (
        Phi_fb, Theta_fb,
    )


@njit(cache=True, fastmath=True)
def _stage_X(
    params, C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, C_H, C_T, C_TT, C_Y, F_n1, F_n2,
    F_n3, F_n4, L_fin, L_fuselage, L_hb, L_tailplane, M_fin, M_fuselage, M_hb, M_tailplane, N_fin,
    N_fuselage, N_hb, N_tailplane, Omega, Q_T, Q_e, X_fin, X_fuselage, X_tailplane, Y_fin,
    Y_fuselage, Y_tailplane, Z_fin, Z_fuselage, Z_tailplane, p, q, r, rho, u, v, w,
):
    """Stage entries X, Y, Z, L, M, N, shared by aircraft_rhs, aircraft_rhs_quasi_steady_flap,
    aircraft_rhs_lag, aircraft_rhs_static_inflow, aircraft_rhs_quaternion, aircraft_outputs,
    aircraft_loads.

    Operations after cse: 338"""
    R = params[7]  # rotor_radius [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    l_T = params[120]  # tail_rotor_arm [m]
    h_T = params[121]  # tail_rotor_height [m]
    k_fin = params[122]  # fin_blockage [1]
    eta_T = params[147]  # tail_rotor_drive_fraction [1]
    x_c1 = params[148]  # contact_1_forward [m]
    y_c1 = params[149]  # contact_1_starboard [m]
    z_c1 = params[150]  # contact_1_below [m]
    mu_c1 = params[153]  # contact_1_friction [1]
    x_c2 = params[154]  # contact_2_forward [m]
    y_c2 = params[155]  # contact_2_starboard [m]
    z_c2 = params[156]  # contact_2_below [m]
    mu_c2 = params[159]  # contact_2_friction [1]
    x_c3 = params[160]  # contact_3_forward [m]
    y_c3 = params[161]  # contact_3_starboard [m]
    z_c3 = params[162]  # contact_3_below [m]
    mu_c3 = params[165]  # contact_3_friction [1]
    x_c4 = params[166]  # contact_4_forward [m]
    y_c4 = params[167]  # contact_4_starboard [m]
    z_c4 = params[168]  # contact_4_below [m]
    mu_c4 = params[171]  # contact_4_friction [1]
    V_c = params[172]  # contact_friction_speed [m/s]
    tmp0 = math.cos(gamma_s)
    tmp1 = (R*R*R*R)
    tmp2 = (Omega*Omega)
    tmp3 = math.pi*rho*tmp2
    tmp4 = tmp1*tmp3
    tmp5 = tmp0*tmp4
    tmp6 = math.sin(gamma_s)
    tmp7 = C_H*tmp5 - math.pi*C_T*rho*tmp1*tmp2*tmp6
    tmp8 = q*z_c1 - r*y_c1 + u
    tmp9 = -p*z_c1 + r*x_c1 + v
    tmp10 = p*y_c1 - q*x_c1 + w
    tmp11 = C_11*tmp8 + C_21*tmp9 + C_31*tmp10
    tmp12 = (V_c*V_c)
    tmp13 = C_12*tmp8 + C_22*tmp9 + C_32*tmp10
    tmp14 = F_n1*mu_c1/math.sqrt((tmp11*tmp11) + tmp12 + (tmp13*tmp13))
    tmp15 = tmp11*tmp14
    tmp16 = tmp13*tmp14
    tmp17 = C_11*tmp15 + C_12*tmp16 + C_13*F_n1
    tmp18 = q*z_c2 - r*y_c2 + u
    tmp19 = -p*z_c2 + r*x_c2 + v
    tmp20 = p*y_c2 - q*x_c2 + w
    tmp21 = C_11*tmp18 + C_21*tmp19 + C_31*tmp20
    tmp22 = C_12*tmp18 + C_22*tmp19 + C_32*tmp20
    tmp23 = F_n2*mu_c2/math.sqrt(tmp12 + (tmp21*tmp21) + (tmp22*tmp22))
    tmp24 = tmp21*tmp23
    tmp25 = tmp22*tmp23
    tmp26 = C_11*tmp24 + C_12*tmp25 + C_13*F_n2
    tmp27 = q*z_c3 - r*y_c3 + u
    tmp28 = -p*z_c3 + r*x_c3 + v
    tmp29 = p*y_c3 - q*x_c3 + w
    tmp30 = C_11*tmp27 + C_21*tmp28 + C_31*tmp29
    tmp31 = C_12*tmp27 + C_22*tmp28 + C_32*tmp29
    tmp32 = F_n3*mu_c3/math.sqrt(tmp12 + (tmp30*tmp30) + (tmp31*tmp31))
    tmp33 = tmp30*tmp32
    tmp34 = tmp31*tmp32
    tmp35 = C_11*tmp33 + C_12*tmp34 + C_13*F_n3
    tmp36 = q*z_c4 - r*y_c4 + u
    tmp37 = -p*z_c4 + r*x_c4 + v
    tmp38 = p*y_c4 - q*x_c4 + w
    tmp39 = C_11*tmp36 + C_21*tmp37 + C_31*tmp38
    tmp40 = C_12*tmp36 + C_22*tmp37 + C_32*tmp38
    tmp41 = F_n4*mu_c4/math.sqrt(tmp12 + (tmp39*tmp39) + (tmp40*tmp40))
    tmp42 = tmp39*tmp41
    tmp43 = tmp40*tmp41
    tmp44 = C_11*tmp42 + C_12*tmp43 + C_13*F_n4
    tmp45 = (R_T*R_T*R_T*R_T)
    tmp46 = (g_T*g_T)
    tmp47 = 1.0 - k_fin
    tmp48 = C_21*tmp15 + C_22*tmp16 + C_23*F_n1
    tmp49 = C_21*tmp24 + C_22*tmp25 + C_23*F_n2
    tmp50 = C_21*tmp33 + C_22*tmp34 + C_23*F_n3
    tmp51 = C_21*tmp42 + C_22*tmp43 + C_23*F_n4
    tmp52 = C_H*tmp4*tmp6 + C_T*tmp5
    tmp53 = C_31*tmp15 + C_32*tmp16 + C_33*F_n1
    tmp54 = C_31*tmp24 + C_32*tmp25 + C_33*F_n2
    tmp55 = C_31*tmp33 + C_32*tmp34 + C_33*F_n3
    tmp56 = C_31*tmp42 + C_32*tmp43 + C_33*F_n4
    tmp57 = -tmp53
    tmp58 = -tmp54
    tmp59 = -tmp55
    tmp60 = -tmp56
    tmp61 = -tmp48
    tmp62 = -tmp49
    tmp63 = -tmp50
    tmp64 = -tmp51
    tmp65 = s_Omega*(-Q_T*g_T + Q_e)
    tmp66 = C_Y*tmp4
    tmp67 = C_TT*eta_T*tmp3*tmp45*tmp46*tmp47
    tmp68 = -tmp17
    tmp69 = -tmp26
    tmp70 = -tmp35
    tmp71 = -tmp44
    X = X_fin + X_fuselage + X_tailplane - tmp17 - tmp26 - tmp35 - tmp44 - tmp7
    Y = math.pi*C_TT*eta_T*rho*tmp2*tmp45*tmp46*tmp47 + math.pi*C_Y*rho*tmp1*tmp2 + Y_fin + Y_fuselage + Y_tailplane - tmp48 - tmp49 - tmp50 - tmp51
    Z = Z_fin + Z_fuselage + Z_tailplane - tmp52 - tmp53 - tmp54 - tmp55 - tmp56
    L = L_fin + L_fuselage + L_hb + L_tailplane + h_R*tmp66 + h_T*tmp67 + tmp57*y_c1 + tmp58*y_c2 + tmp59*y_c3 - tmp6*tmp65 + tmp60*y_c4 - tmp61*z_c1 - tmp62*z_c2 - tmp63*z_c3 - tmp64*z_c4
    M = M_fin + M_fuselage + M_hb + M_tailplane + h_R*tmp7 - tmp52*x_cg - tmp57*x_c1 - tmp58*x_c2 - tmp59*x_c3 - tmp60*x_c4 + tmp68*z_c1 + tmp69*z_c2 + tmp70*z_c3 + tmp71*z_c4
    N = N_fin + N_fuselage + N_hb + N_tailplane - l_T*tmp67 + tmp0*tmp65 + tmp61*x_c1 + tmp62*x_c2 + tmp63*x_c3 + tmp64*x_c4 - tmp66*x_cg - tmp68*y_c1 - tmp69*y_c2 - tmp70*y_c3 - tmp71*y_c4
    return (
        X, Y, Z, L, M, N,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_u_dot(
    params, L, M, N, Phi, Theta, X, Y, Z, p, q, r, u, v, w,
):
    """Stage entries u_dot, v_dot, w_dot, p_dot, q_dot, r_dot, shared by aircraft_rhs,
    aircraft_rhs_fixed_speed, aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield,
    aircraft_rhs_lag, aircraft_rhs_static_inflow.

    Operations after cse: 85"""
    M_a = params[0]  # mass [kg]
    I_xx = params[1]  # roll_inertia [kg*m^2]
    I_yy = params[2]  # pitch_inertia [kg*m^2]
    I_zz = params[3]  # yaw_inertia [kg*m^2]
    I_xz = params[4]  # roll_yaw_product_of_inertia [kg*m^2]
    g = params[5]  # gravity [m/s^2]
    tmp0 = 1.0/(M_a)
    tmp1 = g*math.cos(Theta)
    tmp2 = (I_xz*I_xz)
    tmp3 = 1.0/((I_xx*I_zz - tmp2))
    tmp4 = q*r
    tmp5 = p*q
    tmp6 = I_xz*tmp5
    tmp7 = I_yy*tmp4
    tmp8 = I_xz*tmp4
    u_dot = X*tmp0 - g*math.sin(Theta) - q*w + r*v
    v_dot = Y*tmp0 + p*w - r*u + tmp1*math.sin(Phi)
    w_dot = Z*tmp0 - p*v + q*u + tmp1*math.cos(Phi)
    p_dot = tmp3*(I_xx*tmp6 + I_xz*N - I_yy*tmp6 - (I_zz*I_zz)*tmp4 + I_zz*L + I_zz*tmp6 + I_zz*tmp7 - tmp2*tmp4)
    q_dot = -(I_xx*p*r + I_xz*(p*p) - I_xz*(r*r) - I_zz*p*r - M)/I_yy
    r_dot = tmp3*((I_xx*I_xx)*tmp5 - I_xx*I_yy*tmp5 + I_xx*N - I_xx*tmp8 + I_xz*L + I_xz*tmp7 - I_zz*tmp8 + tmp2*tmp5)
    return (
        u_dot, v_dot, w_dot, p_dot, q_dot, r_dot,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_p_bar_h_p(
    params, Omega, p_dot, q_dot, r_dot,
):
    """Stage entries p_bar_h_p, q_bar_h_p, shared by aircraft_rhs, aircraft_rhs_static_inflow,
    aircraft_rhs_quaternion.

    Operations after cse: 9"""
    gamma_s = params[21]  # shaft_tilt [rad]
    tmp0 = 1.0/(Omega*Omega)
    p_bar_h_p = tmp0*(p_dot*math.cos(gamma_s) + r_dot*math.sin(gamma_s))
    q_bar_h_p = q_dot*tmp0
    return (
        p_bar_h_p, q_bar_h_p,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_rho_2(
    state, params, u_wbH, u_wbT, v_wbH, v_wbT, w_wbH, w_wbT,
):
    """Stage entries rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p,
    beta_1s_p, mu_xT, mu_yT, mu_zT, shared by aircraft_rhs_quasi_steady_flap, aircraft_rhs_padfield,
    aircraft_quasi_steady_flap.

    Operations after cse: 82"""
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    p = state[3]  # roll_rate [rad/s]
    q = state[4]  # pitch_rate [rad/s]
    r = state[5]  # yaw_rate [rad/s]
    Phi = state[6]  # roll_attitude [rad]
    Theta = state[7]  # pitch_attitude [rad]
    z_E = state[11]  # down_position [m]
    Omega = state[16]  # rotor_speed [rad/s]
    h_G = params[6]  # ground_elevation [m]
    R = params[7]  # rotor_radius [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    l_T = params[120]  # tail_rotor_arm [m]
    h_T = params[121]  # tail_rotor_height [m]
    tmp0 = x_cg*math.sin(Theta)
    tmp1 = math.cos(Phi)
    tmp2 = math.cos(Theta)
    tmp3 = math.cos(gamma_s)
    tmp4 = math.sin(gamma_s)
    tmp5 = -u
    tmp6 = -h_R*q - tmp5
    tmp7 = q*x_cg + w
    tmp8 = 1.0/(Omega)
    tmp9 = tmp8/R
    tmp10 = tmp8/(R_T*g_T)
    rho = 1.22500001812429*(2.25576956446295e-5*z_E + 1.0)**4.25587981271668
    R_over_h = ((2.0) if (R > -2.0*h_G + 2.0*h_R*tmp1*tmp2 - 2.0*tmp0 - 2.0*z_E) else (R/(-h_G + h_R*tmp1*tmp2 - tmp0 - z_E)))
    mu_x = tmp9*(tmp3*tmp6 - tmp3*u_wbH + tmp4*tmp7 - tmp4*w_wbH)
    mu_y = tmp9*(h_R*p - r*x_cg + v - v_wbH)
    mu_z = tmp9*(tmp3*tmp7 - tmp3*w_wbH - tmp4*tmp6 + tmp4*u_wbH)
    p_bar_h = tmp8*(p*tmp3 + r*tmp4)
    q_bar_h = q*tmp8
    r_bar_h = tmp8*(-p*tmp4 + r*tmp3)
    beta_0_p = 0.0
    beta_1c_p = 0.0
    beta_1s_p = 0.0
    mu_xT = tmp10*(-h_T*q - tmp5 - u_wbT)
    mu_yT = tmp10*(l_T*q + w - w_wbT)
    mu_zT = tmp10*(-h_T*p + l_T*r - v + v_wbT)
    return (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_K_00(
    state, params, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, rho,
):
    """Stage entries K_00, K_01, K_02, K_10, K_11, K_12, K_20, K_21, K_22, f_0, f_1, f_2, shared by
    aircraft_rhs_quasi_steady_flap, aircraft_quasi_steady_flap.

    Operations after cse: 119"""
    lambda_0 = state[12]  # uniform_inflow [1]
    lambda_1s = state[13]  # lateral_inflow [1]
    lambda_1c = state[14]  # longitudinal_inflow [1]
    Omega = state[16]  # rotor_speed [rad/s]
    theta_0 = state[19]  # collective_pitch [rad]
    theta_1s = state[20]  # longitudinal_cyclic [rad]
    theta_1c = state[21]  # lateral_cyclic [rad]
    R = params[7]  # rotor_radius [m]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = 1.0/(I_beta)
    tmp1 = K_beta*tmp0/(Omega*Omega)
    tmp2 = (R*R*R*R)
    tmp3 = a_0*c*rho*tmp0*tmp2
    tmp4 = (1.0/6.0)*tmp3
    tmp5 = mu_x*tmp4
    tmp6 = (1.0/8.0)*tmp3
    tmp7 = mu_y*s_Omega
    tmp8 = mu_x*tmp7
    tmp9 = tmp6*tmp8
    tmp10 = (mu_y*mu_y)
    tmp11 = (1.0/16.0)*tmp3
    tmp12 = tmp10*tmp11
    tmp13 = (mu_x*mu_x)
    tmp14 = tmp11*tmp13
    tmp15 = tmp4*tmp7
    tmp16 = theta_0*tmp6
    tmp17 = theta_tw*tmp3
    tmp18 = mu_x*tmp3
    tmp19 = (1.0/12.0)*tmp18
    tmp20 = (1.0/12.0)*tmp17
    tmp21 = tmp3*tmp7
    tmp22 = (1.0/12.0)*tmp21
    tmp23 = p_bar_h*s_Omega
    tmp24 = theta_1c*tmp6
    tmp25 = (3.0/16.0)*tmp3
    tmp26 = (1.0/4.0)*tmp21
    tmp27 = (1.0/3.0)*theta_0
    tmp28 = (1.0/4.0)*tmp17
    tmp29 = theta_1s*tmp6
    tmp30 = (1.0/4.0)*tmp18
    K_00 = tmp1 + 1.0
    K_01 = 0.0
    K_02 = 0.0
    K_10 = tmp5
    K_11 = tmp1 + tmp9
    K_12 = -tmp12 + tmp14 + tmp6
    K_20 = -tmp15
    K_21 = (1.0/16.0)*a_0*c*rho*tmp0*tmp13*tmp2 - tmp12 - tmp6
    K_22 = tmp1 - tmp9
    f_0 = -lambda_0*tmp4 - lambda_1c*tmp22 - lambda_1s*tmp19 + mu_z*tmp4 + q_bar_h*tmp22 + theta_1c*tmp15 + theta_1s*tmp5 + tmp10*tmp16 + tmp10*tmp20 + tmp13*tmp16 + tmp13*tmp20 + tmp16 + (1.0/10.0)*tmp17 + tmp19*tmp23
    f_1 = -lambda_0*tmp26 - lambda_1c*tmp6 + mu_z*tmp26 + q_bar_h*tmp6 + theta_1c*tmp10*tmp25 + theta_1c*tmp14 + tmp21*tmp27 + 2.0*tmp23 + tmp24 + tmp28*tmp7 + tmp29*tmp8
    f_2 = -lambda_0*tmp30 - lambda_1s*tmp6 + mu_x*tmp28 + mu_z*tmp30 - 2.0*q_bar_h + theta_1s*tmp12 + theta_1s*tmp13*tmp25 + tmp18*tmp27 + tmp23*tmp6 + tmp24*tmp8 + tmp29
    return (
        K_00, K_01, K_02, K_10, K_11, K_12, K_20, K_21, K_22, f_0, f_1, f_2,
    )


@njit(cache=True, fastmath=True, inline="always")
def _stage_beta_0(
    K_00, K_01, K_02, K_10, K_11, K_12, K_20, K_21, K_22, f_0, f_1, f_2,
):
    """Stage entries beta_0, beta_1c, beta_1s, shared by aircraft_rhs_quasi_steady_flap,
    aircraft_rhs_padfield, aircraft_quasi_steady_flap.

    Operations after cse: 63"""
    tmp0 = K_11*K_22
    tmp1 = K_01*K_12
    tmp2 = K_02*K_21
    tmp3 = K_12*K_21
    tmp4 = K_01*K_22
    tmp5 = K_02*K_11
    tmp6 = 1.0/((K_00*tmp0 - K_00*tmp3 + K_10*tmp2 - K_10*tmp4 + K_20*tmp1 - K_20*tmp5))
    tmp7 = K_00*f_2
    tmp8 = K_20*f_1
    tmp9 = K_10*f_0
    beta_0 = tmp6*(f_0*tmp0 - f_0*tmp3 + f_1*tmp2 - f_1*tmp4 + f_2*tmp1 - f_2*tmp5)
    beta_1c = tmp6*(K_00*K_22*f_1 + K_02*K_10*f_2 - K_02*tmp8 + K_12*K_20*f_0 - K_12*tmp7 - K_22*tmp9)
    beta_1s = tmp6*(-K_00*K_21*f_1 - K_01*K_10*f_2 + K_01*tmp8 - K_11*K_20*f_0 + K_11*tmp7 + K_21*tmp9)
    return (
        beta_0, beta_1c, beta_1s,
    )


@njit(cache=True, fastmath=True)
def _stage_C_T_at_0(
    state, params, K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, beta_0_p,
    beta_1c_p, beta_1s_p, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, rho,
):
    """Stage entries C_T_at_0, dC_T_dlambda_0, dC_T_dlambda_1s, dC_T_dlambda_1c, C_L_aero_at_0,
    dC_L_aero_dlambda_0, dC_L_aero_dlambda_1s, dC_L_aero_dlambda_1c, C_M_aero_at_0,
    dC_M_aero_dlambda_0, dC_M_aero_dlambda_1s, dC_M_aero_dlambda_1c, C_TT_at_0, dC_TT_dlambda_0T,
    shared by aircraft_rhs_static_inflow, aircraft_static_inflow.

    Operations after cse: 518"""
    beta_0 = state[12]  # coning [rad]
    beta_1c = state[13]  # longitudinal_flapping [rad]
    beta_1s = state[14]  # lateral_flapping [rad]
    theta_0 = state[21]  # collective_pitch [rad]
    theta_1s = state[22]  # longitudinal_cyclic [rad]
    theta_1c = state[23]  # lateral_cyclic [rad]
    theta_0T = state[24]  # tail_rotor_collective [rad]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    N_bT = params[115]  # tail_rotor_blade_count [1]
    c_T = params[116]  # tail_rotor_chord [m]
    a_0T = params[117]  # tail_rotor_lift_curve_slope [1/rad]
    I_betaT = params[123]  # tail_rotor_flap_inertia [kg*m^2]
    delta_3T = params[124]  # tail_rotor_delta_3 [rad]
    tmp0 = 1.0/(math.pi)
    tmp1 = 1.0/(R)
    tmp2 = N_b*a_0*c*tmp1
    tmp3 = tmp0*tmp2
    tmp4 = (1.0/6.0)*tmp3
    tmp5 = (1.0/4.0)*tmp0
    tmp6 = tmp2*tmp5
    tmp7 = theta_0*tmp4
    tmp8 = (1.0/8.0)*tmp3
    tmp9 = theta_tw*tmp8
    tmp10 = mu_x*tmp8
    tmp11 = mu_x*theta_1s
    tmp12 = (mu_x*mu_x)
    tmp13 = theta_0*tmp6
    tmp14 = (mu_y*mu_y)
    tmp15 = mu_y*s_Omega
    tmp16 = tmp15*tmp8
    tmp17 = s_Omega*tmp10
    tmp18 = (1.0/16.0)*tmp3
    tmp19 = s_Omega*tmp18
    tmp20 = mu_x*s_Omega
    tmp21 = mu_x*mu_y
    tmp22 = theta_1c*tmp18
    tmp23 = tmp14*tmp3
    tmp24 = (1.0/32.0)*tmp23
    tmp25 = s_Omega*theta_1s
    tmp26 = tmp12*tmp3
    tmp27 = 1.0/(R_T)
    tmp28 = (mu_xT*mu_xT)
    tmp29 = (mu_yT*mu_yT)
    tmp30 = K_T12*K_T21
    tmp31 = (R_T*R_T*R_T*R_T)
    tmp32 = a_0T*c_T
    tmp33 = rho*tmp31*tmp32
    tmp34 = 4.0*tmp33
    tmp35 = theta_0T*tmp33
    tmp36 = 3.0*tmp35
    tmp37 = tmp30*tmp36
    tmp38 = K_T11*K_T22
    tmp39 = tmp36*tmp38
    tmp40 = tmp34*tmp38
    tmp41 = 8.0*tmp35
    tmp42 = mu_xT*tmp41
    tmp43 = K_T11*tmp42
    tmp44 = 6.0*tmp33
    tmp45 = mu_xT*tmp44
    tmp46 = K_T11*tmp45
    tmp47 = K_T01*mu_xT
    tmp48 = K_T12*tmp47
    tmp49 = tmp44*tmp48
    tmp50 = mu_yT*s_Omega
    tmp51 = tmp41*tmp50
    tmp52 = K_T01*tmp51
    tmp53 = tmp44*tmp50
    tmp54 = K_T01*tmp53
    tmp55 = K_T21*tmp53
    tmp56 = K_T02*tmp55
    tmp57 = K_T21*tmp51
    tmp58 = -K_T02*mu_zT*tmp46 - K_T02*tmp43 + K_T02*tmp57 - K_T22*mu_zT*tmp54 - K_T22*tmp52 - mu_zT*tmp30*tmp34 + mu_zT*tmp40 + mu_zT*tmp49 + mu_zT*tmp56 - tmp28*tmp37 + tmp28*tmp39 - tmp29*tmp37 + tmp29*tmp39 - tmp37 + tmp39 + tmp41*tmp48
    tmp59 = K_T12*K_T20
    tmp60 = K_T10*K_T21
    tmp61 = K_T10*K_T22
    tmp62 = K_T11*K_T20
    tmp63 = N_bT*tmp27*tmp32
    tmp64 = tmp0*tmp63*math.tan(delta_3T)/(I_betaT*(-K_T00*tmp30 + K_T00*tmp38 + K_T01*tmp59 - K_T01*tmp61 + K_T02*tmp60 - K_T02*tmp62))
    tmp65 = (1.0/144.0)*tmp64
    tmp66 = tmp36*tmp62
    tmp67 = tmp36*tmp60
    tmp68 = tmp34*tmp60
    tmp69 = K_T10*tmp47
    tmp70 = K_T00*tmp46
    tmp71 = K_T20*tmp54
    tmp72 = (1.0/96.0)*tmp64
    tmp73 = mu_xT*tmp72
    tmp74 = tmp58*tmp72
    tmp75 = tmp36*tmp61
    tmp76 = tmp34*tmp61
    tmp77 = K_T00*K_T12
    tmp78 = tmp45*tmp77
    tmp79 = K_T02*K_T20
    tmp80 = tmp53*tmp79
    tmp81 = tmp50*tmp72
    tmp82 = 6.0*K_T01*K_T22*a_0T*c_T*mu_yT*rho*s_Omega*tmp31 + 6.0*K_T02*K_T11*a_0T*c_T*mu_xT*rho*tmp31 + 4.0*K_T12*K_T21*a_0T*c_T*rho*tmp31 - tmp40 - tmp49 - tmp56
    tmp83 = tmp72*tmp82
    C_T_at_0 = -beta_0_p*tmp4 - beta_1c_p*tmp16 - beta_1s_p*tmp10 + mu_z*tmp6 + p_bar_h*tmp17 + q_bar_h*tmp16 + theta_1c*tmp15*tmp6 + tmp11*tmp6 + tmp12*tmp13 + tmp12*tmp9 + tmp13*tmp14 + tmp14*tmp9 + tmp7 + tmp9
    dC_T_dlambda_0 = -tmp6
    dC_T_dlambda_1s = -tmp10
    dC_T_dlambda_1c = -tmp16
    C_L_aero_at_0 = (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_x*s_Omega*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1c*c*s_Omega*tmp0*tmp1*tmp12 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*s_Omega*tmp0*tmp1 - 1.0/12.0*beta_0*mu_y*tmp3 - beta_1c*s_Omega*tmp24 - beta_1c*tmp19 - beta_1s*tmp18*tmp21 - mu_z*tmp17 - p_bar_h*tmp18 - theta_1s*tmp19 - tmp20*tmp7 - tmp20*tmp9 - tmp21*tmp22 - tmp24*tmp25 - 3.0/32.0*tmp25*tmp26
    dC_L_aero_dlambda_0 = tmp17
    dC_L_aero_dlambda_1s = tmp19
    dC_L_aero_dlambda_1c = 0.0
    C_M_aero_at_0 = (1.0/12.0)*N_b*a_0*beta_0*c*mu_x*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_y*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c*c*mu_x*mu_y*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1s*c*tmp0*tmp1*tmp12 + (1.0/16.0)*N_b*a_0*beta_1s*c*tmp0*tmp1 - 1.0/32.0*beta_1s*tmp23 - mu_y*tmp11*tmp19 - mu_z*tmp16 - q_bar_h*tmp18 - 3.0/32.0*theta_1c*tmp23 - 1.0/32.0*theta_1c*tmp26 - tmp15*tmp7 - tmp15*tmp9 - tmp22
    dC_M_aero_dlambda_0 = tmp16
    dC_M_aero_dlambda_1s = 0.0
    dC_M_aero_dlambda_1c = tmp18
    C_TT_at_0 = (1.0/4.0)*N_bT*a_0T*c_T*mu_zT*tmp0*tmp27 + (1.0/4.0)*N_bT*a_0T*c_T*theta_0T*tmp0*tmp27*tmp28 + (1.0/4.0)*N_bT*a_0T*c_T*theta_0T*tmp0*tmp27*tmp29 + (1.0/6.0)*N_bT*a_0T*c_T*theta_0T*tmp0*tmp27 - tmp28*tmp74 - tmp29*tmp74 - tmp58*tmp65 - tmp73*(-K_T00*mu_zT*tmp55 + K_T00*tmp43 - K_T00*tmp57 + K_T20*tmp52 - mu_zT*tmp34*tmp62 - mu_zT*tmp44*tmp69 + mu_zT*tmp68 + mu_zT*tmp70 + mu_zT*tmp71 - tmp28*tmp66 + tmp28*tmp67 - tmp29*tmp66 + tmp29*tmp67 - tmp41*tmp69 - tmp66 + tmp67) - tmp81*(6.0*K_T00*K_T22*a_0T*c_T*mu_yT*mu_zT*rho*s_Omega*tmp31 + 8.0*K_T00*K_T22*a_0T*c_T*mu_yT*rho*s_Omega*theta_0T*tmp31 + 6.0*K_T02*K_T10*a_0T*c_T*mu_xT*mu_zT*rho*tmp31 + 8.0*K_T02*K_T10*a_0T*c_T*mu_xT*rho*theta_0T*tmp31 + 4.0*K_T12*K_T20*a_0T*c_T*mu_zT*rho*tmp31 + 3.0*K_T12*K_T20*a_0T*c_T*rho*theta_0T*tmp28*tmp31 + 3.0*K_T12*K_T20*a_0T*c_T*rho*theta_0T*tmp29*tmp31 + 3.0*K_T12*K_T20*a_0T*c_T*rho*theta_0T*tmp31 - mu_zT*tmp76 - mu_zT*tmp78 - mu_zT*tmp80 - tmp28*tmp75 - tmp29*tmp75 - tmp42*tmp77 - tmp51*tmp79 - tmp75)
    dC_TT_dlambda_0T = -tmp28*tmp83 - tmp29*tmp83 - tmp5*tmp63 - tmp65*tmp82 - tmp73*(6.0*K_T00*K_T21*a_0T*c_T*mu_yT*rho*s_Omega*tmp31 + 6.0*K_T01*K_T10*a_0T*c_T*mu_xT*rho*tmp31 + 4.0*K_T11*K_T20*a_0T*c_T*rho*tmp31 - tmp68 - tmp70 - tmp71) - tmp81*(-K_T00*K_T22*tmp53 - K_T02*K_T10*tmp45 - tmp34*tmp59 + tmp76 + tmp78 + tmp80)
    return (
        C_T_at_0, dC_T_dlambda_0, dC_T_dlambda_1s, dC_T_dlambda_1c, C_L_aero_at_0,
        dC_L_aero_dlambda_0, dC_L_aero_dlambda_1s, dC_L_aero_dlambda_1c, C_M_aero_at_0,
        dC_M_aero_dlambda_0, dC_M_aero_dlambda_1s, dC_M_aero_dlambda_1c, C_TT_at_0,
        dC_TT_dlambda_0T,
    )

# Loop kernels: one pass of each fixed-count loop (derivation.emit.Loop), called
# once per pass by the functions below.

@njit(cache=True, fastmath=True)
def _loop_static_inflow(
    params, lambda_0, lambda_1s, lambda_1c, lambda_0T, C_L_aero_at_0, C_M_aero_at_0, C_TT_at_0,
    C_T_at_0, R_over_h, dC_L_aero_dlambda_0, dC_L_aero_dlambda_1c, dC_L_aero_dlambda_1s,
    dC_M_aero_dlambda_0, dC_M_aero_dlambda_1c, dC_M_aero_dlambda_1s, dC_TT_dlambda_0T,
    dC_T_dlambda_0, dC_T_dlambda_1c, dC_T_dlambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT,
):
    """One pass of the loop static_inflow (8 passes, carrying lambda_0, lambda_1s, lambda_1c,
    lambda_0T), used by aircraft_rhs_static_inflow, aircraft_static_inflow: the carried values for
    the next pass.

    Operations after cse: 739 per pass"""
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = (R_over_h*R_over_h)
    tmp1 = C_T_at_0 + dC_T_dlambda_0*lambda_0 + dC_T_dlambda_1c*lambda_1c + dC_T_dlambda_1s*lambda_1s
    tmp2 = tmp0*tmp1
    tmp3 = (lambda_0*lambda_0)
    tmp4 = (mu_x*mu_x)
    tmp5 = (mu_y*mu_y)
    tmp6 = 16.0*tmp3 + 16.0*tmp4 + 16.0*tmp5 + 1.0/62500000000000000000000.0
    tmp7 = 1.0/(tmp6)
    tmp8 = tmp3*tmp7
    tmp9 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp10 = tmp4 + tmp5
    tmp11 = tmp10/tmp9
    tmp12 = 1.0 - ((0.0) if (tmp11 <= 0.0) else (1.0) if (tmp11 >= 9.0/16.0) else (-8192.0/729.0*(tmp10*tmp10*tmp10)/(tmp9*tmp9*tmp9) + (256.0/27.0)*(tmp10*tmp10)/(tmp9*tmp9)))
    tmp13 = (tmp12*tmp12)
    tmp14 = tmp3 + 1.0/1000000000000000000000000.0
    tmp15 = 1.0/(tmp14)
    tmp16 = lambda_0*mu_z*tmp15
    tmp17 = (tmp16 <= 3.0/2.0)
    tmp18 = (tmp16 >= 2.0)
    tmp19 = 2.0*tmp16 - 3.0
    tmp20 = (tmp19*tmp19)
    tmp21 = 1.0 - ((0.0) if tmp17 else (1.0) if tmp18 else (-2.0*(tmp19*tmp19*tmp19) + 3.0*tmp20))
    tmp22 = (tmp21*tmp21)
    tmp23 = (tmp16 <= 3.0/20.0)
    tmp24 = (tmp16 >= 7.0/20.0)
    tmp25 = 5.0*tmp16 - 3.0/4.0
    tmp26 = (tmp25*tmp25)
    tmp27 = -2.0*(tmp25*tmp25*tmp25) + 3.0*tmp26
    tmp28 = ((0.0) if tmp23 else (1.0) if tmp24 else ((tmp27*tmp27)))
    tmp29 = tmp13*tmp22*tmp28
    tmp30 = lambda_0 - mu_z
    tmp31 = (tmp30*tmp30) + 1.0/1000000000000000000000000.0
    tmp32 = tmp29*tmp3 + tmp31
    tmp33 = math.sqrt(tmp32)
    tmp34 = tmp10 + tmp32
    tmp35 = math.sqrt(tmp34)
    tmp36 = tmp33 + tmp35
    tmp37 = 1.0/(tmp36*tmp36)
    tmp38 = tmp37*tmp4
    tmp39 = tmp37*tmp5
    tmp40 = tmp38 + tmp39
    tmp41 = tmp40 - 1.0
    tmp42 = 4096.0*tmp38
    tmp43 = (math.pi*math.pi)
    tmp44 = 225.0*tmp43
    tmp45 = tmp38*tmp44 - tmp42 + 4096.0
    tmp46 = 4096.0*tmp39
    tmp47 = tmp39*tmp44 - tmp46
    tmp48 = tmp45 + tmp47
    tmp49 = 1.0/(tmp48)
    tmp50 = math.sqrt(tmp10 + tmp31)
    tmp51 = (tmp16 <= 2.0)
    tmp52 = (tmp16 >= 3.0)
    tmp53 = tmp16 - 2.0
    tmp54 = (tmp53*tmp53)
    tmp55 = 1.0 - ((0.0) if tmp51 else (1.0) if tmp52 else (-2.0*(tmp53*tmp53*tmp53) + 3.0*tmp54))
    tmp56 = ((0.0) if tmp23 else (1.0) if tmp24 else (tmp27))
    tmp57 = tmp12*tmp56
    tmp58 = tmp55*tmp57
    tmp59 = 1.0 - tmp58
    tmp60 = tmp16 - 1.0
    tmp61 = (tmp16 < 1.0)
    tmp62 = ((2.0*(tmp60*tmp60)) if tmp61 else (0.0))
    tmp63 = 3.0*tmp16 + 1.0
    tmp64 = (tmp63*tmp63)
    tmp65 = tmp62 - 2.0/49.0*tmp64
    tmp66 = math.sqrt((tmp65*tmp65) + 1.0/2500.0)
    tmp67 = (1.0/2.0)*tmp62 + (1.0/49.0)*tmp64 + (1.0/2.0)*tmp66
    tmp68 = abs(lambda_0)
    tmp69 = (1.0/2.0)*tmp67*tmp68
    tmp70 = tmp50*tmp59 + tmp58*tmp69
    tmp71 = tmp49*tmp70
    tmp72 = 8192.0*tmp71
    tmp73 = tmp41*tmp72
    tmp74 = 960.0*math.pi
    tmp75 = tmp74/tmp36
    tmp76 = mu_x*tmp75
    tmp77 = tmp71*tmp76
    tmp78 = mu_y*s_Omega
    tmp79 = tmp75*tmp78
    tmp80 = tmp71*tmp79
    tmp81 = (3.0/8.0)*math.pi
    tmp82 = tmp45 + tmp46
    tmp83 = 1.0/(tmp35)
    tmp84 = tmp33*tmp83
    tmp85 = lambda_0*tmp84 + tmp35
    tmp86 = tmp49*tmp85
    tmp87 = tmp40 + 1.0
    tmp88 = (1.0/2.0)/tmp87
    tmp89 = tmp86*tmp88
    tmp90 = tmp82*tmp89
    tmp91 = lambda_0*tmp49
    tmp92 = tmp79*tmp91
    tmp93 = lambda_1c*tmp89
    tmp94 = mu_x*tmp37
    tmp95 = tmp78*(225.0*tmp43 - 8192.0)
    tmp96 = tmp94*tmp95
    tmp97 = (45.0/16.0)*math.pi
    tmp98 = tmp42 + tmp47 + 4096.0
    tmp99 = tmp89*tmp98
    tmp100 = tmp76*tmp91
    tmp101 = lambda_1s*tmp89
    tmp102 = (lambda_0T*lambda_0T)
    tmp103 = tmp102 + 1.0/1000000000000000000000000.0
    tmp104 = 1.0/(tmp103)
    tmp105 = lambda_0T*mu_zT*tmp104
    tmp106 = (tmp105 <= 2.0)
    tmp107 = (tmp105 >= 3.0)
    tmp108 = tmp105 - 2.0
    tmp109 = (tmp108*tmp108)
    tmp110 = 1.0 - ((0.0) if tmp106 else (1.0) if tmp107 else (-2.0*(tmp108*tmp108*tmp108) + 3.0*tmp109))
    tmp111 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp112 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp113 = tmp112/tmp111
    tmp114 = 1.0 - ((0.0) if (tmp113 <= 0.0) else (1.0) if (tmp113 >= 9.0/16.0) else ((256.0/27.0)*(tmp112*tmp112)/(tmp111*tmp111) - 8192.0/729.0*(tmp112*tmp112*tmp112)/(tmp111*tmp111*tmp111)))
    tmp115 = (tmp105 <= 3.0/20.0)
    tmp116 = (tmp105 >= 7.0/20.0)
    tmp117 = 5.0*tmp105 - 3.0/4.0
    tmp118 = (tmp117*tmp117)
    tmp119 = ((0.0) if tmp115 else (1.0) if tmp116 else (-2.0*(tmp117*tmp117*tmp117) + 3.0*tmp118))
    tmp120 = tmp114*tmp119
    tmp121 = tmp110*tmp120
    tmp122 = 1.0 - tmp121
    tmp123 = lambda_0T - mu_zT
    tmp124 = math.sqrt(tmp112 + (tmp123*tmp123) + 1.0/1000000000000000000000000.0)
    tmp125 = 2.0*tmp124
    tmp126 = tmp105 - 1.0
    tmp127 = (tmp105 < 1.0)
    tmp128 = ((2.0*(tmp126*tmp126)) if tmp127 else (0.0))
    tmp129 = 3.0*tmp105 + 1.0
    tmp130 = (tmp129*tmp129)
    tmp131 = tmp128 - 2.0/49.0*tmp130
    tmp132 = math.sqrt((tmp131*tmp131) + 1.0/2500.0)
    tmp133 = (1.0/2.0)*tmp128 + (1.0/49.0)*tmp130 + (1.0/2.0)*tmp132
    tmp134 = abs(lambda_0T)
    tmp135 = tmp133*tmp134
    tmp136 = tmp121*tmp135 + tmp122*tmp125
    tmp137 = tmp0*tmp8
    tmp138 = tmp23 or tmp24
    tmp139 = mu_z*tmp3/(tmp14*tmp14)
    tmp140 = 10.0*mu_z*tmp15 - 20.0*tmp139
    tmp141 = tmp26*(15.0*mu_z*tmp15 - 30.0*tmp139)
    tmp142 = tmp13*tmp3
    tmp143 = 6.0*mu_z*tmp15 - 12.0*tmp139
    tmp144 = lambda_0*tmp29 - tmp142*tmp21*tmp28*((0.0) if tmp17 or tmp18 else (-2.0*tmp143*tmp20 + 3.0*tmp19*(4.0*mu_z*tmp15 - 8.0*tmp139))) + (1.0/2.0)*tmp142*tmp22*((0.0) if tmp138 else (tmp27*(6.0*tmp140*tmp25 - 4.0*tmp141))) + tmp30
    tmp145 = tmp144/tmp33
    tmp146 = tmp144*tmp83
    tmp147 = (-2.0*tmp145 - 2.0*tmp146)/(tmp36*tmp36*tmp36)
    tmp148 = tmp147*tmp4
    tmp149 = tmp147*tmp5
    tmp150 = tmp148 + tmp149
    tmp151 = tmp12*tmp55*((0.0) if tmp138 else (3.0*tmp140*tmp25 - 2.0*tmp141))
    tmp152 = 2.0*mu_z*tmp15 - 4.0*tmp139
    tmp153 = ((0.0) if tmp51 or tmp52 else (3.0*tmp152*tmp53 - 2.0*tmp54*(3.0*mu_z*tmp15 - 6.0*tmp139)))
    tmp154 = (1.0/2.0)*tmp58
    tmp155 = ((2.0*tmp152*tmp60) if tmp61 else (0.0))
    tmp156 = tmp143*tmp63
    tmp157 = tmp151*tmp69 - tmp153*tmp57*tmp69 + tmp154*tmp67*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp154*tmp68*((1.0/2.0)*tmp155 + (1.0/49.0)*tmp156 + (1.0/4.0)*tmp65*(2.0*tmp155 - 4.0/49.0*tmp156)/tmp66) + tmp30*tmp59/tmp50 + tmp50*(tmp12*tmp153*tmp56 - tmp151)
    tmp158 = 8192.0*tmp41
    tmp159 = 4096.0*tmp148
    tmp160 = 4096.0*tmp149
    tmp161 = tmp148*tmp44
    tmp162 = tmp149*tmp44
    tmp163 = (tmp159 + tmp160 - tmp161 - tmp162)/(tmp48*tmp48)
    tmp164 = tmp163*tmp70
    tmp165 = lambda_1c*tmp76
    tmp166 = tmp157*tmp49
    tmp167 = lambda_1c*tmp94
    tmp168 = tmp74*(-tmp145 - tmp146)
    tmp169 = tmp168*tmp71
    tmp170 = lambda_1s*tmp79
    tmp171 = tmp37*tmp78
    tmp172 = lambda_1s*tmp82
    tmp173 = -lambda_0*tmp144*tmp33/tmp34**(3.0/2.0) + lambda_0*tmp145*tmp83 + tmp146 + tmp84
    tmp174 = tmp173*tmp49*tmp88
    tmp175 = tmp163*tmp85
    tmp176 = tmp175*tmp88
    tmp177 = -1.0/2.0*tmp150*tmp86/(tmp87*tmp87)
    tmp178 = lambda_0*tmp175
    tmp179 = tmp168*tmp85*tmp91
    tmp180 = tmp167*tmp95
    tmp181 = mu_x*tmp147*tmp95
    tmp182 = tmp89*tmp96
    tmp183 = lambda_1c*tmp98
    tmp184 = lambda_1s*tmp96
    tmp185 = mu_zT*tmp102/(tmp103*tmp103)
    tmp186 = tmp110*tmp114*((0.0) if tmp115 or tmp116 else (3.0*tmp117*(10.0*mu_zT*tmp104 - 20.0*tmp185) - 2.0*tmp118*(15.0*mu_zT*tmp104 - 30.0*tmp185)))
    tmp187 = 2.0*mu_zT*tmp104 - 4.0*tmp185
    tmp188 = ((0.0) if tmp106 or tmp107 else (3.0*tmp108*tmp187 - 2.0*tmp109*(3.0*mu_zT*tmp104 - 6.0*tmp185)))
    tmp189 = ((2.0*tmp126*tmp187) if tmp127 else (0.0))
    tmp190 = tmp129*(6.0*mu_zT*tmp104 - 12.0*tmp185)
    r_0 = tmp81*(lambda_0*tmp73 - lambda_1c*tmp77 + lambda_1s*tmp80 + tmp1 - tmp2*tmp8)
    r_1 = -tmp97*(lambda_1s*tmp90 + s_Omega*(C_L_aero_at_0 + dC_L_aero_dlambda_0*lambda_0 + dC_L_aero_dlambda_1c*lambda_1c + dC_L_aero_dlambda_1s*lambda_1s) + tmp85*tmp92 + tmp93*tmp96)
    r_2 = -tmp97*(C_M_aero_at_0 + dC_M_aero_dlambda_0*lambda_0 + dC_M_aero_dlambda_1c*lambda_1c + dC_M_aero_dlambda_1s*lambda_1s + lambda_1c*tmp99 - tmp100*tmp85 + tmp101*tmp96)
    r_3 = tmp81*(C_TT_at_0 + dC_TT_dlambda_0T*lambda_0T - lambda_0T*tmp136)
    J_00 = tmp81*(-dC_T_dlambda_0*tmp137 + dC_T_dlambda_0 + 32.0*(lambda_0*lambda_0*lambda_0)*tmp2/(tmp6*tmp6) + lambda_0*tmp150*tmp72 + lambda_0*tmp158*tmp164 - 2.0*lambda_0*tmp2*tmp7 + lambda_1s*tmp169*tmp171 + tmp157*tmp158*tmp91 - tmp164*tmp165 + tmp164*tmp170 - tmp165*tmp166 + tmp166*tmp170 - tmp167*tmp169 + tmp73)
    J_01 = tmp81*(-dC_T_dlambda_1s*tmp137 + dC_T_dlambda_1s + tmp80)
    J_02 = tmp81*(-dC_T_dlambda_1c*tmp137 + dC_T_dlambda_1c - tmp77)
    J_10 = -tmp97*(dC_L_aero_dlambda_0*s_Omega + tmp101*(-tmp159 + tmp160 + tmp161) + tmp171*tmp179 + tmp172*tmp174 + tmp172*tmp176 + tmp172*tmp177 + tmp173*tmp92 + tmp174*tmp180 + tmp176*tmp180 + tmp177*tmp180 + tmp178*tmp79 + tmp181*tmp93 + tmp79*tmp86)
    J_11 = -tmp97*(dC_L_aero_dlambda_1s*s_Omega + tmp90)
    J_12 = -tmp97*(dC_L_aero_dlambda_1c*s_Omega + tmp182)
    J_20 = -tmp97*(dC_M_aero_dlambda_0 - tmp100*tmp173 + tmp101*tmp181 + tmp174*tmp183 + tmp174*tmp184 + tmp176*tmp183 + tmp176*tmp184 + tmp177*tmp183 + tmp177*tmp184 - tmp178*tmp76 - tmp179*tmp94 - tmp76*tmp86 + tmp93*(tmp159 - tmp160 + tmp162))
    J_21 = -tmp97*(dC_M_aero_dlambda_1s + tmp182)
    J_22 = -tmp97*(dC_M_aero_dlambda_1c + tmp99)
    J_33 = tmp81*(dC_TT_dlambda_0T - lambda_0T*(-tmp120*tmp135*tmp188 + tmp121*tmp133*(0.0 if lambda_0T == 0 else math.copysign(1, lambda_0T)) + tmp121*tmp134*((1.0/4.0)*tmp131*(2.0*tmp189 - 4.0/49.0*tmp190)/tmp132 + (1.0/2.0)*tmp189 + (1.0/49.0)*tmp190) + 2.0*tmp122*tmp123/tmp124 + tmp125*(tmp114*tmp119*tmp188 - tmp186) + tmp135*tmp186) - tmp136)
    tmp191 = J_11*J_22
    tmp192 = J_01*J_12
    tmp193 = J_02*J_21
    tmp194 = J_12*J_21
    tmp195 = J_01*J_22
    tmp196 = J_02*J_11
    tmp197 = 1.0/((J_00*tmp191 - J_00*tmp194 + J_10*tmp193 - J_10*tmp195 + J_20*tmp192 - J_20*tmp196))
    tmp198 = J_00*r_2
    tmp199 = J_20*r_1
    tmp200 = J_10*r_0
    lambda_0_next = lambda_0 - tmp197*(r_0*tmp191 - r_0*tmp194 + r_1*tmp193 - r_1*tmp195 + r_2*tmp192 - r_2*tmp196)
    lambda_1s_next = lambda_1s - tmp197*(J_00*J_22*r_1 + J_02*J_10*r_2 - J_02*tmp199 + J_12*J_20*r_0 - J_12*tmp198 - J_22*tmp200)
    lambda_1c_next = lambda_1c - tmp197*(-J_00*J_21*r_1 - J_01*J_10*r_2 + J_01*tmp199 - J_11*J_20*r_0 + J_11*tmp198 + J_21*tmp200)
    lambda_0T_next = lambda_0T - r_3/J_33
    return (
        lambda_0_next, lambda_1s_next, lambda_1c_next, lambda_0T_next,
    )


@njit(cache=True, fastmath=True)
def aircraft_rhs(state, demand, params, x_dot):
    """State derivative of the whole Level 1 aircraft: dynamic flap, governed rotor speed.

    Reference: Padfield Sec. 3.3 (assembled from Secs. 3.2.1-3.2.5 and 3A)

    Args:
        state: (29,) float64; aircraft state (layouts.AIRCRAFT_STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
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
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [8] Omega_0 [rad/s]: nominal (governed) main-rotor speed
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [125] I_R [kg*m^2]: rotors, transmission and engine about the shaft
            [126] tau_e [s]: lag of engine torque behind its demand
            [127] omega_gov [rad/s]: natural frequency of the speed loop
            [128] zeta_gov [1]: damping ratio of the speed loop
            [130] tau_act [s]: first-order blade-pitch actuator lag
            [131] K_p_sas [s]: lateral cyclic per roll rate (0: off)
            [132] K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
            [133] K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
            [134] K_theta_sas [1]: longitudinal cyclic per pitch error
            [135] K_phi_sas [1]: lateral cyclic per roll error
            [136] Theta_sas [rad]: pitch attitude the feedback holds
            [137] Phi_sas [rad]: roll attitude the feedback holds
            [146] eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        x_dot: (29,) float64, written: d x / dt, layouts.AIRCRAFT_STATE

    Operations after cse: 3697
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
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    R = params[7]  # rotor_radius [m]
    Omega_0 = params[8]  # nominal_rotor_speed [rad/s]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    s_Omega = params[22]  # rotation_sense [1]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    I_R = params[125]  # drivetrain_inertia [kg*m^2]
    tau_e = params[126]  # engine_time_constant [s]
    omega_gov = params[127]  # governor_bandwidth [rad/s]
    zeta_gov = params[128]  # governor_damping_ratio [1]
    tau_act = params[130]  # actuator_time_constant [s]
    K_p_sas = params[131]  # roll_rate_feedback [s]
    K_q_sas = params[132]  # pitch_rate_feedback [s]
    K_r_sas = params[133]  # yaw_rate_feedback [s]
    K_theta_sas = params[134]  # pitch_attitude_feedback [1]
    K_phi_sas = params[135]  # roll_attitude_feedback [1]
    Theta_sas = params[136]  # pitch_attitude_datum [rad]
    Phi_sas = params[137]  # roll_attitude_datum [rad]
    eta_e = params[146]  # engine_power_fraction [1]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho(
        params, Omega, Phi, Theta, beta_0_dot, beta_1c_dot, beta_1s_dot, p, q, r, u, u_wbH, u_wbT,
        v, v_wbH, v_wbT, w, w_wbH, w_wbT, z_E,
    )
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    (
        C_T, C_TT,
    ) = _stage_C_T(
        params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
        lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
        theta_0T, theta_1c, theta_1s,
    )
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    ) = _stage_C_L_aero(
        params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT,
        beta_1s_p, delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y,
        mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
    )
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    ) = _stage_Q_R(
        params, C_Q, C_QT, L_h, M_h, Omega, rho,
    )
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    ) = _stage_X_fuselage(
        params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF,
        w, w_wbE, w_wbF,
    )
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    ) = _stage_C_11(
        Phi, Psi, Theta,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: Phi_fb, Theta_fb
    (
        Phi_fb, Theta_fb,
    ) = _stage_Phi_fb(
        Phi, Theta,
    )
    # --- stage: X, Y, Z, L, M, N
    (
        X, Y, Z, L, M, N,
    ) = _stage_X(
        params, C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, C_H, C_T, C_TT, C_Y, F_n1,
        F_n2, F_n3, F_n4, L_fin, L_fuselage, L_hb, L_tailplane, M_fin, M_fuselage, M_hb,
        M_tailplane, N_fin, N_fuselage, N_hb, N_tailplane, Omega, Q_T, Q_e, X_fin, X_fuselage,
        X_tailplane, Y_fin, Y_fuselage, Y_tailplane, Z_fin, Z_fuselage, Z_tailplane, p, q, r, rho,
        u, v, w,
    )
    # --- stage: u_dot, v_dot, w_dot, p_dot, q_dot, r_dot
    (
        u_dot, v_dot, w_dot, p_dot, q_dot, r_dot,
    ) = _stage_u_dot(
        params, L, M, N, Phi, Theta, X, Y, Z, p, q, r, u, v, w,
    )
    # --- stage: p_bar_h_p, q_bar_h_p
    (
        p_bar_h_p, q_bar_h_p,
    ) = _stage_p_bar_h_p(
        params, Omega, p_dot, q_dot, r_dot,
    )
    # --- outputs
    tmp0 = math.tan(Theta)
    tmp1 = math.sin(Phi)
    tmp2 = q*tmp1
    tmp3 = math.cos(Phi)
    tmp4 = r*tmp3
    tmp5 = math.cos(Theta)
    tmp6 = 1.0/(tmp5)
    tmp7 = math.sin(Psi)
    tmp8 = math.sin(Theta)
    tmp9 = math.cos(Psi)
    tmp10 = tmp1*tmp9
    tmp11 = tmp1*tmp7
    tmp12 = tmp3*tmp9
    tmp13 = tmp5*u
    tmp14 = (Omega*Omega)
    tmp15 = 1.0/(I_beta)
    tmp16 = K_beta*tmp15/tmp14
    tmp17 = (R*R*R*R)
    tmp18 = a_0*c*rho*tmp15*tmp17
    tmp19 = (1.0/6.0)*tmp18
    tmp20 = (1.0/8.0)*tmp18
    tmp21 = theta_0*tmp20
    tmp22 = theta_tw*tmp18
    tmp23 = mu_x*tmp18
    tmp24 = (1.0/12.0)*tmp23
    tmp25 = mu_x*tmp19
    tmp26 = (mu_x*mu_x)
    tmp27 = (mu_y*mu_y)
    tmp28 = (1.0/12.0)*tmp22
    tmp29 = mu_y*s_Omega
    tmp30 = tmp18*tmp29
    tmp31 = (1.0/12.0)*tmp30
    tmp32 = tmp19*tmp29
    tmp33 = p_bar_h*s_Omega
    tmp34 = mu_x*tmp29
    tmp35 = tmp20*tmp34
    tmp36 = (1.0/16.0)*tmp18
    tmp37 = tmp27*tmp36
    tmp38 = tmp26*tmp36
    tmp39 = theta_1c*tmp20
    tmp40 = (3.0/16.0)*tmp18
    tmp41 = (1.0/4.0)*tmp30
    tmp42 = (1.0/3.0)*theta_0
    tmp43 = (1.0/4.0)*tmp22
    tmp44 = theta_1s*tmp20
    tmp45 = (1.0/4.0)*tmp23
    tmp46 = (lambda_0*lambda_0)
    tmp47 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp48 = tmp26 + tmp27
    tmp49 = tmp48/tmp47
    tmp50 = 1.0 - ((0.0) if (tmp49 <= 0.0) else (1.0) if (tmp49 >= 9.0/16.0) else ((256.0/27.0)*(tmp48*tmp48)/(tmp47*tmp47) - 8192.0/729.0*(tmp48*tmp48*tmp48)/(tmp47*tmp47*tmp47)))
    tmp51 = lambda_0*mu_z/(tmp46 + 1.0/1000000000000000000000000.0)
    tmp52 = 2.0*tmp51 - 3.0
    tmp53 = (tmp51 <= 3.0/20.0)
    tmp54 = (tmp51 >= 7.0/20.0)
    tmp55 = 5.0*tmp51 - 3.0/4.0
    tmp56 = -2.0*(tmp55*tmp55*tmp55) + 3.0*(tmp55*tmp55)
    tmp57 = ((lambda_0 - mu_z)*(lambda_0 - mu_z)) + 1.0/1000000000000000000000000.0
    tmp58 = tmp46*(tmp50*tmp50)*((1.0 - ((0.0) if (tmp51 <= 3.0/2.0) else (1.0) if (tmp51 >= 2.0) else (-2.0*(tmp52*tmp52*tmp52) + 3.0*(tmp52*tmp52))))*(1.0 - ((0.0) if (tmp51 <= 3.0/2.0) else (1.0) if (tmp51 >= 2.0) else (-2.0*(tmp52*tmp52*tmp52) + 3.0*(tmp52*tmp52)))))*((0.0) if tmp53 else (1.0) if tmp54 else ((tmp56*tmp56))) + tmp57
    tmp59 = math.sqrt(tmp58)
    tmp60 = math.sqrt(tmp48 + tmp58)
    tmp61 = tmp59 + tmp60
    tmp62 = 1.0/(tmp61*tmp61)
    tmp63 = tmp26*tmp62
    tmp64 = tmp27*tmp62
    tmp65 = tmp63 + tmp64
    tmp66 = 4096.0*tmp63
    tmp67 = (math.pi*math.pi)
    tmp68 = 225.0*tmp67
    tmp69 = tmp63*tmp68 - tmp66 + 4096.0
    tmp70 = 4096.0*tmp64
    tmp71 = tmp64*tmp68 - tmp70
    tmp72 = 1.0/((tmp69 + tmp71))
    tmp73 = tmp51 - 2.0
    tmp74 = tmp50*(1.0 - ((0.0) if (tmp51 <= 2.0) else (1.0) if (tmp51 >= 3.0) else (-2.0*(tmp73*tmp73*tmp73) + 3.0*(tmp73*tmp73))))*((0.0) if tmp53 else (1.0) if tmp54 else (tmp56))
    tmp75 = ((2.0*((tmp51 - 1.0)*(tmp51 - 1.0))) if (tmp51 < 1.0) else (0.0))
    tmp76 = ((3.0*tmp51 + 1.0)*(3.0*tmp51 + 1.0))
    tmp77 = tmp72*((1.0/2.0)*tmp74*((1.0/2.0)*tmp75 + (1.0/49.0)*tmp76 + (1.0/2.0)*math.sqrt(((tmp75 - 2.0/49.0*tmp76)*(tmp75 - 2.0/49.0*tmp76)) + 1.0/2500.0))*abs(lambda_0) + (1.0 - tmp74)*math.sqrt(tmp48 + tmp57))
    tmp78 = 960.0*math.pi/tmp61
    tmp79 = mu_x*tmp78
    tmp80 = tmp29*tmp78
    tmp81 = math.pi*Omega
    tmp82 = (3.0/8.0)*tmp81
    tmp83 = tmp72*(lambda_0*tmp59/tmp60 + tmp60)
    tmp84 = (1.0/2.0)*tmp83/(tmp65 + 1.0)
    tmp85 = lambda_1s*tmp84
    tmp86 = lambda_0*tmp83
    tmp87 = lambda_1c*tmp84
    tmp88 = tmp34*tmp62*(225.0*tmp67 - 8192.0)
    tmp89 = (45.0/16.0)*tmp81
    tmp90 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp91 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp92 = tmp90/tmp91
    tmp93 = lambda_0T*mu_zT/((lambda_0T*lambda_0T) + 1.0/1000000000000000000000000.0)
    tmp94 = tmp93 - 2.0
    tmp95 = 5.0*tmp93 - 3.0/4.0
    tmp96 = (1.0 - ((0.0) if (tmp92 <= 0.0) else (1.0) if (tmp92 >= 9.0/16.0) else (-8192.0/729.0*(tmp90*tmp90*tmp90)/(tmp91*tmp91*tmp91) + (256.0/27.0)*(tmp90*tmp90)/(tmp91*tmp91))))*(1.0 - ((0.0) if (tmp93 <= 2.0) else (1.0) if (tmp93 >= 3.0) else (-2.0*(tmp94*tmp94*tmp94) + 3.0*(tmp94*tmp94))))*((0.0) if (tmp93 <= 3.0/20.0) else (1.0) if (tmp93 >= 7.0/20.0) else (-2.0*(tmp95*tmp95*tmp95) + 3.0*(tmp95*tmp95)))
    tmp97 = ((2.0*((tmp93 - 1.0)*(tmp93 - 1.0))) if (tmp93 < 1.0) else (0.0))
    tmp98 = ((3.0*tmp93 + 1.0)*(3.0*tmp93 + 1.0))
    tmp99 = -Omega + Omega_0
    tmp100 = 1.0/(tau_act)
    x_dot[0] = u_dot  # u_dot
    x_dot[1] = v_dot  # v_dot
    x_dot[2] = w_dot  # w_dot
    x_dot[3] = p_dot  # p_dot
    x_dot[4] = q_dot  # q_dot
    x_dot[5] = r_dot  # r_dot
    x_dot[6] = p + tmp0*tmp2 + tmp0*tmp4  # Phi_dot
    x_dot[7] = q*tmp3 - r*tmp1  # Theta_dot
    x_dot[8] = tmp2*tmp6 + tmp4*tmp6  # Psi_dot
    x_dot[9] = tmp13*tmp9 + v*(tmp10*tmp8 - tmp3*tmp7) + w*(tmp11 + tmp12*tmp8)  # x_E_dot
    x_dot[10] = tmp13*tmp7 + v*(tmp11*tmp8 + tmp12) + w*(-tmp10 + tmp3*tmp7*tmp8)  # y_E_dot
    x_dot[11] = tmp1*tmp5*v + tmp3*tmp5*w - tmp8*u  # z_E_dot
    x_dot[12] = beta_0_dot  # beta_0_dot
    x_dot[13] = beta_1c_dot  # beta_1c_dot
    x_dot[14] = beta_1s_dot  # beta_1s_dot
    x_dot[15] = tmp14*(-beta_0*(tmp16 + 1.0) - beta_0_p*tmp20 - beta_1c_p*tmp31 - beta_1s_p*tmp24 - lambda_0*tmp19 - lambda_1c*tmp31 - lambda_1s*tmp24 + mu_z*tmp19 + q_bar_h*tmp31 + theta_1c*tmp32 + theta_1s*tmp25 + tmp21*tmp26 + tmp21*tmp27 + tmp21 + (1.0/10.0)*tmp22 + tmp24*tmp33 + tmp26*tmp28 + tmp27*tmp28)  # beta_0_dot_dot
    x_dot[16] = tmp14*(-beta_0*tmp25 - beta_0_p*tmp32 - beta_1c*(tmp16 + tmp35) - beta_1c_p*tmp20 - beta_1s*(tmp20 - tmp37 + tmp38) - 2.0*beta_1s_p - lambda_0*tmp41 - lambda_1c*tmp20 + mu_z*tmp41 + q_bar_h*tmp20 + q_bar_h_p + theta_1c*tmp27*tmp40 + theta_1c*tmp38 + tmp29*tmp43 + tmp30*tmp42 + 2.0*tmp33 + tmp34*tmp44 + tmp39)  # beta_1c_dot_dot
    x_dot[17] = tmp14*(beta_0*tmp32 - beta_0_p*tmp25 - beta_1c*((1.0/16.0)*a_0*c*rho*tmp15*tmp17*tmp26 - tmp20 - tmp37) + 2.0*beta_1c_p - beta_1s*(tmp16 - tmp35) - beta_1s_p*tmp20 - lambda_0*tmp45 - lambda_1s*tmp20 + mu_x*tmp43 + mu_z*tmp45 + p_bar_h_p*s_Omega - 2.0*q_bar_h + theta_1s*tmp26*tmp40 + theta_1s*tmp37 + tmp20*tmp33 + tmp23*tmp42 + tmp34*tmp39 + tmp44)  # beta_1s_dot_dot
    x_dot[18] = tmp82*(-C_T*(R_over_h*R_over_h)*tmp46/(16.0*tmp26 + 16.0*tmp27 + 16.0*tmp46 + 1.0/62500000000000000000000.0) + C_T + 8192.0*lambda_0*tmp77*(tmp65 - 1.0) - lambda_1c*tmp77*tmp79 + lambda_1s*tmp77*tmp80)  # lambda_0_dot
    x_dot[19] = -tmp89*(C_L_aero*s_Omega + tmp80*tmp86 + tmp85*(tmp69 + tmp70) + tmp87*tmp88)  # lambda_1s_dot
    x_dot[20] = -tmp89*(C_M_aero - tmp79*tmp86 + tmp85*tmp88 + tmp87*(tmp66 + tmp71 + 4096.0))  # lambda_1c_dot
    x_dot[21] = g_T*tmp82*(C_TT - lambda_0T*(tmp96*((1.0/2.0)*tmp97 + (1.0/49.0)*tmp98 + (1.0/2.0)*math.sqrt(((tmp97 - 2.0/49.0*tmp98)*(tmp97 - 2.0/49.0*tmp98)) + 1.0/2500.0))*abs(lambda_0T) + 2.0*(1.0 - tmp96)*math.sqrt(tmp90 + ((lambda_0T - mu_zT)*(lambda_0T - mu_zT)) + 1.0/1000000000000000000000000.0)))  # lambda_0T_dot
    x_dot[22] = (-Q_R - Q_T*g_T + Q_e)/I_R  # Omega_dot
    x_dot[23] = (-Q_e + eta_e*(I_R*(omega_gov*omega_gov)*x_gov + 2.0*I_R*omega_gov*tmp99*zeta_gov))/tau_e  # Q_e_dot
    x_dot[24] = tmp99  # x_gov_dot
    x_dot[25] = tmp100*(-theta_0 + theta_0_d)  # theta_0_dot
    x_dot[26] = tmp100*(-K_q_sas*q - K_theta_sas*(Theta_fb - Theta_sas) - theta_1s + theta_1s_d)  # theta_1s_dot
    x_dot[27] = tmp100*(s_Omega*(K_p_sas*p + K_phi_sas*(Phi_fb - Phi_sas)) - theta_1c + theta_1c_d)  # theta_1c_dot
    x_dot[28] = tmp100*(K_r_sas*r - theta_0T + theta_0T_d)  # theta_0T_dot


@njit(cache=True, fastmath=True)
def aircraft_rhs_fixed_speed(state, demand, params, x_dot):
    """State derivative of the whole Level 1 aircraft: dynamic flap, rotor speed held at Omega_0 (the transmission supplies the rotors' torque).

    Reference: Padfield Sec. 3.3 (assembled from Secs. 3.2.1-3.2.5 and 3A)

    Args:
        state: (26,) float64; aircraft state (layouts.AIRCRAFT_STATE_FIXED_SPEED). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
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
            [22] theta_0 [rad]: main-rotor collective blade pitch
            [23] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [24] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [25] theta_0T [rad]: tail-rotor collective blade pitch
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [8] Omega_0 [rad/s]: nominal (governed) main-rotor speed
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [130] tau_act [s]: first-order blade-pitch actuator lag
            [131] K_p_sas [s]: lateral cyclic per roll rate (0: off)
            [132] K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
            [133] K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
            [134] K_theta_sas [1]: longitudinal cyclic per pitch error
            [135] K_phi_sas [1]: lateral cyclic per roll error
            [136] Theta_sas [rad]: pitch attitude the feedback holds
            [137] Phi_sas [rad]: roll attitude the feedback holds
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        x_dot: (26,) float64, written: d x / dt, layouts.AIRCRAFT_STATE_FIXED_SPEED

    Operations after cse: 3679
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
    theta_0 = state[22]  # collective_pitch [rad]
    theta_1s = state[23]  # longitudinal_cyclic [rad]
    theta_1c = state[24]  # lateral_cyclic [rad]
    theta_0T = state[25]  # tail_rotor_collective [rad]
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    h_G = params[6]  # ground_elevation [m]
    R = params[7]  # rotor_radius [m]
    Omega_0 = params[8]  # nominal_rotor_speed [rad/s]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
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
    s_ft = params[50]  # fuselage_data_form [1]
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
    S_tp = params[96]  # tailplane_area [m^2]
    a_tp = params[97]  # tailplane_lift_curve_slope [1/rad]
    c_tp3 = params[98]  # tailplane_lift_cubic [1/rad^2]
    alpha_0tp = params[99]  # tailplane_incidence [rad]
    l_tp = params[100]  # tailplane_arm [m]
    h_tp = params[101]  # tailplane_height [m]
    C_Ntp = params[102]  # tailplane_flat_plate_coefficient [1]
    k_tp = params[103]  # tailplane_downwash_factor [1]
    S_fn = params[104]  # fin_area [m^2]
    a_fn = params[105]  # fin_lift_curve_slope [1/rad]
    c_fn3 = params[106]  # fin_lift_cubic [1/rad^2]
    beta_0fn = params[107]  # fin_incidence [rad]
    l_fn = params[108]  # fin_arm [m]
    h_fn = params[109]  # fin_height [m]
    C_Nfn = params[110]  # fin_flat_plate_coefficient [1]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    l_T = params[120]  # tail_rotor_arm [m]
    h_T = params[121]  # tail_rotor_height [m]
    k_fin = params[122]  # fin_blockage [1]
    tau_act = params[130]  # actuator_time_constant [s]
    K_p_sas = params[131]  # roll_rate_feedback [s]
    K_q_sas = params[132]  # pitch_rate_feedback [s]
    K_r_sas = params[133]  # yaw_rate_feedback [s]
    K_theta_sas = params[134]  # pitch_attitude_feedback [1]
    K_phi_sas = params[135]  # roll_attitude_feedback [1]
    Theta_sas = params[136]  # pitch_attitude_datum [rad]
    Phi_sas = params[137]  # roll_attitude_datum [rad]
    eta_T = params[147]  # tail_rotor_drive_fraction [1]
    x_c1 = params[148]  # contact_1_forward [m]
    y_c1 = params[149]  # contact_1_starboard [m]
    z_c1 = params[150]  # contact_1_below [m]
    mu_c1 = params[153]  # contact_1_friction [1]
    x_c2 = params[154]  # contact_2_forward [m]
    y_c2 = params[155]  # contact_2_starboard [m]
    z_c2 = params[156]  # contact_2_below [m]
    mu_c2 = params[159]  # contact_2_friction [1]
    x_c3 = params[160]  # contact_3_forward [m]
    y_c3 = params[161]  # contact_3_starboard [m]
    z_c3 = params[162]  # contact_3_below [m]
    mu_c3 = params[165]  # contact_3_friction [1]
    x_c4 = params[166]  # contact_4_forward [m]
    y_c4 = params[167]  # contact_4_starboard [m]
    z_c4 = params[168]  # contact_4_below [m]
    mu_c4 = params[171]  # contact_4_friction [1]
    V_c = params[172]  # contact_friction_speed [m/s]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    tmp0 = x_cg*math.sin(Theta)
    tmp1 = math.cos(Phi)
    tmp2 = math.cos(Theta)
    tmp3 = math.cos(gamma_s)
    tmp4 = math.sin(gamma_s)
    tmp5 = -u
    tmp6 = -h_R*q - tmp5
    tmp7 = q*x_cg + w
    tmp8 = 1.0/(Omega_0)
    tmp9 = tmp8/R
    tmp10 = tmp8/(R_T*g_T)
    rho = 1.22500001812429*(2.25576956446295e-5*z_E + 1.0)**4.25587981271668
    R_over_h = ((2.0) if (R > -2.0*h_G + 2.0*h_R*tmp1*tmp2 - 2.0*tmp0 - 2.0*z_E) else (R/(-h_G + h_R*tmp1*tmp2 - tmp0 - z_E)))
    mu_x = tmp9*(tmp3*tmp6 - tmp3*u_wbH + tmp4*tmp7 - tmp4*w_wbH)
    mu_y = tmp9*(h_R*p - r*x_cg + v - v_wbH)
    mu_z = tmp9*(tmp3*tmp7 - tmp3*w_wbH - tmp4*tmp6 + tmp4*u_wbH)
    p_bar_h = tmp8*(p*tmp3 + r*tmp4)
    q_bar_h = q*tmp8
    r_bar_h = tmp8*(-p*tmp4 + r*tmp3)
    beta_0_p = beta_0_dot*tmp8
    beta_1c_p = beta_1c_dot*tmp8
    beta_1s_p = beta_1s_dot*tmp8
    mu_xT = tmp10*(-h_T*q - tmp5 - u_wbT)
    mu_yT = tmp10*(l_T*q + w - w_wbT)
    mu_zT = tmp10*(-h_T*p + l_T*r - v + v_wbT)
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    (
        C_T, C_TT,
    ) = _stage_C_T(
        params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
        lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
        theta_0T, theta_1c, theta_1s,
    )
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    ) = _stage_C_L_aero(
        params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT,
        beta_1s_p, delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y,
        mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
    )
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    tmp11 = math.pi*(Omega_0*Omega_0)*rho
    Q_R = C_Q*R**5.0*tmp11
    L_hb = L_h*math.cos(gamma_s)
    M_hb = M_h
    N_hb = L_h*math.sin(gamma_s)
    Q_T = C_QT*R_T**5.0*eta_T*(g_T*g_T)*tmp11
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    tmp12 = math.sin(gamma_s)
    tmp13 = lambda_0 - mu_z
    tmp14 = tmp13**8.0
    tmp15 = Omega_0*R*lambda_0*tmp14
    tmp16 = tmp12*tmp15
    tmp17 = math.cos(gamma_s)
    tmp18 = h_R*tmp17 - tmp12*x_cg
    tmp19 = 1.0/(R)
    tmp20 = mu_x*tmp19
    tmp21 = tmp13*tmp19
    tmp22 = (mu_y*mu_y)/(R*R)
    tmp23 = tmp14 + 1.0e-40
    tmp24 = k_f/(tmp23 + (((tmp18*tmp18)*tmp22 + ((tmp18*tmp20 + tmp21*(h_R*tmp12 + tmp17*x_cg))*(tmp18*tmp20 + tmp21*(h_R*tmp12 + tmp17*x_cg))))*((tmp18*tmp18)*tmp22 + ((tmp18*tmp20 + tmp21*(h_R*tmp12 + tmp17*x_cg))*(tmp18*tmp20 + tmp21*(h_R*tmp12 + tmp17*x_cg))))*((tmp18*tmp18)*tmp22 + ((tmp18*tmp20 + tmp21*(h_R*tmp12 + tmp17*x_cg))*(tmp18*tmp20 + tmp21*(h_R*tmp12 + tmp17*x_cg))))*((tmp18*tmp18)*tmp22 + ((tmp18*tmp20 + tmp21*(h_R*tmp12 + tmp17*x_cg))*(tmp18*tmp20 + tmp21*(h_R*tmp12 + tmp17*x_cg))))))
    tmp25 = tmp16*tmp24 + u - u_wbF
    tmp26 = tmp25*abs(tmp25)
    tmp27 = X_f0*tmp26
    tmp28 = v - v_wbF
    tmp29 = (tmp28*tmp28)
    tmp30 = -w
    tmp31 = tmp15*tmp17
    tmp32 = tmp24*tmp31 + tmp30 + w_wbF
    tmp33 = -tmp32
    tmp34 = (tmp25*tmp25) + (tmp33*tmp33)
    tmp35 = tmp29 + tmp34
    tmp36 = math.sqrt(tmp34 + math.exp(-tmp34))
    tmp37 = 0.76604444311897801*tmp36
    tmp38 = math.atan2(tmp33, ((tmp25) if (tmp25 > tmp37) else (tmp37)))
    tmp39 = (tmp38*tmp38)
    tmp40 = (tmp38*tmp38*tmp38)
    tmp41 = 1.0/(tmp36)
    tmp42 = tmp25*tmp41
    tmp43 = 5.7587704831436314*tmp42 - 4.411474127809771
    tmp44 = tmp35 + math.exp(-tmp35)
    tmp45 = tmp29/tmp44
    tmp46 = 1.3949308436346985 - 3.3761185149839424*tmp45
    tmp47 = ((1.0) if (tmp42 >= 0.93969262078590843) else (0.0) if (tmp42 <= 0.76604444311897801) else ((tmp43*tmp43*tmp43)*(-86.38155724715447*tmp42 + 6.0*(tmp43*tmp43) + 76.172111917146566)))*((1.0) if (tmp45 <= 0.11697777844051097) else (0.0) if (tmp45 >= 0.41317591116653473) else ((tmp46*tmp46*tmp46)*(50.641777724759135*tmp45 + 6.0*(tmp46*tmp46) - 10.923962654520478)))
    tmp48 = 1.0/(V_ref_f*V_ref_f)
    tmp49 = 1.0/(rho_ref_f)
    tmp50 = rho*tmp48*tmp49
    tmp51 = tmp50*(tmp27 + tmp47*(-tmp27 + tmp35*(X_f0 + X_f1*tmp38 + X_f2*tmp39 + X_f3*tmp40)))
    tmp52 = X_ftp00*tmp26
    tmp53 = (1.0/9.0)*math.pi
    tmp54 = 1.0/(math.pi)
    tmp55 = 36.0*tmp54
    tmp56 = tmp55*(tmp38 + tmp53)
    tmp57 = 0.2679491924311227*tmp42
    tmp58 = tmp33*tmp41
    tmp59 = -tmp58
    tmp60 = (tmp57 < tmp59)
    tmp61 = (1.0/12.0)*math.pi
    tmp62 = tmp55*(tmp38 + tmp61)
    tmp63 = 0.17632698070846498*tmp42
    tmp64 = (tmp63 < tmp59)
    tmp65 = (1.0/18.0)*math.pi
    tmp66 = tmp55*(tmp38 + tmp65)
    tmp67 = 0.087488663525924007*tmp42
    tmp68 = (tmp67 < tmp59)
    tmp69 = (1.0/36.0)*math.pi
    tmp70 = tmp55*(tmp38 + tmp69)
    tmp71 = (tmp58 < 0.0)
    tmp72 = tmp38*tmp55
    tmp73 = (tmp67 > tmp58)
    tmp74 = -tmp69
    tmp75 = tmp55*(tmp38 + tmp74)
    tmp76 = (tmp63 > tmp58)
    tmp77 = -tmp65
    tmp78 = tmp55*(tmp38 + tmp77)
    tmp79 = (tmp57 > tmp58)
    tmp80 = -tmp61
    tmp81 = tmp55*(tmp38 + tmp80)
    tmp82 = tmp28/math.sqrt(tmp44)
    tmp83 = math.asin(((-0.64278760968653925) if (tmp82 < -0.64278760968653925) else (0.64278760968653925) if (tmp82 > 0.64278760968653925) else (tmp82)))
    tmp84 = (tmp83*tmp83)
    tmp85 = (tmp83*tmp83*tmp83)
    tmp86 = Y_f90*tmp28*abs(tmp28)
    tmp87 = -tmp86
    tmp88 = tmp25*tmp28
    tmp89 = Y_f0*tmp26 + Y_f1*tmp88 + tmp87
    tmp90 = tmp50*(tmp47*(tmp35*(Y_f0 + Y_f1*tmp83 + Y_f2*tmp84 + Y_f3*tmp85) - tmp89) + tmp89)
    tmp91 = Y_ftp00*tmp26
    tmp92 = tmp55*(tmp53 + tmp83)
    tmp93 = (tmp82 < -0.25881904510252074)
    tmp94 = tmp55*(tmp61 + tmp83)
    tmp95 = (tmp82 < -0.17364817766693033)
    tmp96 = tmp55*(tmp65 + tmp83)
    tmp97 = (tmp82 < -0.087155742747658166)
    tmp98 = tmp55*(tmp69 + tmp83)
    tmp99 = (tmp82 < 0.0)
    tmp100 = -Y_ftp05
    tmp101 = tmp55*tmp83
    tmp102 = (tmp82 < 0.087155742747658166)
    tmp103 = tmp55*(tmp74 + tmp83)
    tmp104 = (tmp82 < 0.17364817766693033)
    tmp105 = tmp55*(tmp77 + tmp83)
    tmp106 = (tmp82 < 0.25881904510252074)
    tmp107 = tmp55*(tmp80 + tmp83)
    tmp108 = 18.0*tmp54
    tmp109 = tmp108*tmp88
    tmp110 = tmp109*(-Y_ftm05 - tmp100)
    tmp111 = Z_f90*tmp33*abs(tmp32)
    tmp112 = -tmp111
    tmp113 = tmp25*tmp33
    tmp114 = Z_f0*tmp26 + Z_f1*tmp113 + tmp112
    tmp115 = tmp50*(tmp114 + tmp47*(-tmp114 + tmp35*(Z_f0 + Z_f1*tmp38 + Z_f2*tmp39 + Z_f3*tmp40)))
    tmp116 = Z_ftp00*tmp26
    tmp117 = -Z_ftp05
    tmp118 = tmp108*tmp113
    tmp119 = tmp118*(-Z_ftm05 - tmp117)
    tmp120 = tmp111*x_fp
    tmp121 = M_f0*tmp26 + M_f1*tmp113 + tmp120
    tmp122 = tmp50*(tmp121 + tmp47*(-tmp121 + tmp35*(M_f0 + M_f1*tmp38 + M_f2*tmp39 + M_f3*tmp40)))
    tmp123 = -M_ftp05
    tmp124 = M_ftp00*tmp26 + tmp118*(-M_ftm05 - tmp123) + tmp120
    tmp125 = -tmp86*x_fs
    tmp126 = N_f0*tmp26 + N_f1*tmp88 + tmp125
    tmp127 = tmp50*(tmp126 + tmp47*(-tmp126 + tmp35*(N_f0 + N_f1*tmp83 + N_f2*tmp84 + N_f3*tmp85)))
    tmp128 = -N_ftp05
    tmp129 = N_ftp00*tmp26 + tmp109*(-N_ftm05 - tmp128) + tmp125
    tmp130 = h_R - h_tp
    tmp131 = -l_tp + x_cg
    tmp132 = -tmp12*tmp131 + tmp130*tmp17
    tmp133 = k_tp/(tmp23 + (((tmp132*tmp132)*tmp22 + ((tmp132*tmp20 + tmp21*(tmp12*tmp130 + tmp131*tmp17))*(tmp132*tmp20 + tmp21*(tmp12*tmp130 + tmp131*tmp17))))*((tmp132*tmp132)*tmp22 + ((tmp132*tmp20 + tmp21*(tmp12*tmp130 + tmp131*tmp17))*(tmp132*tmp20 + tmp21*(tmp12*tmp130 + tmp131*tmp17))))*((tmp132*tmp132)*tmp22 + ((tmp132*tmp20 + tmp21*(tmp12*tmp130 + tmp131*tmp17))*(tmp132*tmp20 + tmp21*(tmp12*tmp130 + tmp131*tmp17))))*((tmp132*tmp132)*tmp22 + ((tmp132*tmp20 + tmp21*(tmp12*tmp130 + tmp131*tmp17))*(tmp132*tmp20 + tmp21*(tmp12*tmp130 + tmp131*tmp17))))))
    tmp134 = -h_tp*q + tmp133*tmp16 + u - u_wbE
    tmp135 = l_tp*q - tmp133*tmp31 - tmp30 - w_wbE
    tmp136 = math.sin(alpha_0tp)
    tmp137 = math.cos(alpha_0tp)
    tmp138 = tmp134*tmp136 + tmp135*tmp137
    tmp139 = tmp134*tmp137 - tmp135*tmp136
    tmp140 = (tmp138*tmp138) + (tmp139*tmp139)
    tmp141 = math.sqrt(tmp140 + math.exp(-tmp140))
    tmp142 = 0.76604444311897801*tmp141
    tmp143 = math.atan2(tmp138, ((tmp139) if (tmp139 > tmp142) else (tmp142)))
    tmp144 = 1.0/(tmp141)
    tmp145 = C_Ntp*tmp138*tmp144
    tmp146 = tmp139*tmp144
    tmp147 = 5.7587704831436314*tmp146 - 4.411474127809771
    tmp148 = (1.0/2.0)*rho
    tmp149 = S_tp*tmp148*((tmp134*tmp134) + (tmp135*tmp135))*(tmp145 + (a_tp*(c_tp3*(tmp143*tmp143*tmp143) + tmp143) - tmp145)*((1.0) if (tmp146 >= 0.93969262078590843) else (0.0) if (tmp146 <= 0.76604444311897801) else ((tmp147*tmp147*tmp147)*(-86.38155724715447*tmp146 + 6.0*(tmp147*tmp147) + 76.172111917146566))))
    tmp150 = -h_fn*q + u - u_wbE
    tmp151 = h_fn*p - l_fn*r + v - v_wbE
    tmp152 = math.sin(beta_0fn)
    tmp153 = math.cos(beta_0fn)
    tmp154 = tmp150*tmp152 + tmp151*tmp153
    tmp155 = tmp150*tmp153 - tmp151*tmp152
    tmp156 = (tmp154*tmp154) + (tmp155*tmp155)
    tmp157 = math.sqrt(tmp156 + math.exp(-tmp156))
    tmp158 = 0.76604444311897801*tmp157
    tmp159 = math.atan2(tmp154, ((tmp155) if (tmp155 > tmp158) else (tmp158)))
    tmp160 = 1.0/(tmp157)
    tmp161 = C_Nfn*tmp154*tmp160
    tmp162 = tmp155*tmp160
    tmp163 = 5.7587704831436314*tmp162 - 4.411474127809771
    tmp164 = S_fn*tmp148*((tmp150*tmp150) + (tmp151*tmp151))*(tmp161 + (a_fn*(c_fn3*(tmp159*tmp159*tmp159) + tmp159) - tmp161)*((1.0) if (tmp162 >= 0.93969262078590843) else (0.0) if (tmp162 <= 0.76604444311897801) else ((tmp163*tmp163*tmp163)*(-86.38155724715447*tmp162 + 6.0*(tmp163*tmp163) + 76.172111917146566))))
    X_fuselage = s_ft*(rho*tmp48*tmp49*(tmp47*(tmp35*((X_ftm20 + tmp56*(X_ftm15 - X_ftm20)) if tmp60 else (X_ftm15 + tmp62*(X_ftm10 - X_ftm15)) if tmp64 else (X_ftm10 + tmp66*(X_ftm05 - X_ftm10)) if tmp68 else (X_ftm05 + tmp70*(-X_ftm05 + X_ftp00)) if tmp71 else (X_ftp00 + tmp72*(-X_ftp00 + X_ftp05)) if tmp73 else (X_ftp05 + tmp75*(-X_ftp05 + X_ftp10)) if tmp76 else (X_ftp10 + tmp78*(-X_ftp10 + X_ftp15)) if tmp79 else (X_ftp15 + tmp81*(-X_ftp15 + X_ftp20))) - tmp52) + tmp52) - tmp51) + tmp51
    Y_fuselage = s_ft*(rho*tmp48*tmp49*(tmp110 + tmp47*(-tmp110 + tmp35*((Y_ftm20 + tmp92*(Y_ftm15 - Y_ftm20)) if tmp93 else (Y_ftm15 + tmp94*(Y_ftm10 - Y_ftm15)) if tmp95 else (Y_ftm10 + tmp96*(Y_ftm05 - Y_ftm10)) if tmp97 else (Y_ftm05 + tmp98*(-Y_ftm05 + Y_ftp00)) if tmp99 else (Y_ftp00 + tmp101*(-Y_ftp00 - tmp100)) if tmp102 else (Y_ftp05 + tmp103*(-Y_ftp05 + Y_ftp10)) if tmp104 else (Y_ftp10 + tmp105*(-Y_ftp10 + Y_ftp15)) if tmp106 else (Y_ftp15 + tmp107*(-Y_ftp15 + Y_ftp20))) + tmp86 - tmp91) + tmp87 + tmp91) - tmp90) + tmp90
    Z_fuselage = s_ft*(rho*tmp48*tmp49*(tmp112 + tmp116 + tmp119 + tmp47*(tmp111 - tmp116 - tmp119 + tmp35*((Z_ftm20 + tmp56*(Z_ftm15 - Z_ftm20)) if tmp60 else (Z_ftm15 + tmp62*(Z_ftm10 - Z_ftm15)) if tmp64 else (Z_ftm10 + tmp66*(Z_ftm05 - Z_ftm10)) if tmp68 else (Z_ftm05 + tmp70*(-Z_ftm05 + Z_ftp00)) if tmp71 else (Z_ftp00 + tmp72*(-Z_ftp00 - tmp117)) if tmp73 else (Z_ftp05 + tmp75*(-Z_ftp05 + Z_ftp10)) if tmp76 else (Z_ftp10 + tmp78*(-Z_ftp10 + Z_ftp15)) if tmp79 else (Z_ftp15 + tmp81*(-Z_ftp15 + Z_ftp20))))) - tmp115) + tmp115
    L_fuselage = 0.0
    M_fuselage = s_ft*(rho*tmp48*tmp49*(tmp124 + tmp47*(-tmp124 + tmp35*((M_ftm20 + tmp56*(M_ftm15 - M_ftm20)) if tmp60 else (M_ftm15 + tmp62*(M_ftm10 - M_ftm15)) if tmp64 else (M_ftm10 + tmp66*(M_ftm05 - M_ftm10)) if tmp68 else (M_ftm05 + tmp70*(-M_ftm05 + M_ftp00)) if tmp71 else (M_ftp00 + tmp72*(-M_ftp00 - tmp123)) if tmp73 else (M_ftp05 + tmp75*(-M_ftp05 + M_ftp10)) if tmp76 else (M_ftp10 + tmp78*(-M_ftp10 + M_ftp15)) if tmp79 else (M_ftp15 + tmp81*(-M_ftp15 + M_ftp20))))) - tmp122) + tmp122
    N_fuselage = s_ft*(rho*tmp48*tmp49*(tmp129 + tmp47*(-tmp129 + tmp35*((N_ftm20 + tmp92*(N_ftm15 - N_ftm20)) if tmp93 else (N_ftm15 + tmp94*(N_ftm10 - N_ftm15)) if tmp95 else (N_ftm10 + tmp96*(N_ftm05 - N_ftm10)) if tmp97 else (N_ftm05 + tmp98*(-N_ftm05 + N_ftp00)) if tmp99 else (N_ftp00 + tmp101*(-N_ftp00 - tmp128)) if tmp102 else (N_ftp05 + tmp103*(-N_ftp05 + N_ftp10)) if tmp104 else (N_ftp10 + tmp105*(-N_ftp10 + N_ftp15)) if tmp106 else (N_ftp15 + tmp107*(-N_ftp15 + N_ftp20))))) - tmp127) + tmp127
    X_tailplane = 0.0
    Y_tailplane = 0.0
    Z_tailplane = -tmp149
    L_tailplane = 0.0
    M_tailplane = -l_tp*tmp149
    N_tailplane = 0.0
    X_fin = 0.0
    Y_fin = -tmp164
    Z_fin = 0.0
    L_fin = -h_fn*tmp164
    M_fin = 0.0
    N_fin = l_fn*tmp164
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    ) = _stage_C_11(
        Phi, Psi, Theta,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: Phi_fb, Theta_fb
    (
        Phi_fb, Theta_fb,
    ) = _stage_Phi_fb(
        Phi, Theta,
    )
    # --- stage: X, Y, Z, L, M, N
    tmp165 = math.cos(gamma_s)
    tmp166 = (R*R*R*R)
    tmp167 = (Omega_0*Omega_0)
    tmp168 = math.pi*rho*tmp167
    tmp169 = tmp166*tmp168
    tmp170 = tmp165*tmp169
    tmp171 = math.sin(gamma_s)
    tmp172 = C_H*tmp170 - math.pi*C_T*rho*tmp166*tmp167*tmp171
    tmp173 = q*z_c1 - r*y_c1 + u
    tmp174 = -p*z_c1 + r*x_c1 + v
    tmp175 = p*y_c1 - q*x_c1 + w
    tmp176 = C_11*tmp173 + C_21*tmp174 + C_31*tmp175
    tmp177 = (V_c*V_c)
    tmp178 = C_12*tmp173 + C_22*tmp174 + C_32*tmp175
    tmp179 = F_n1*mu_c1/math.sqrt((tmp176*tmp176) + tmp177 + (tmp178*tmp178))
    tmp180 = tmp176*tmp179
    tmp181 = tmp178*tmp179
    tmp182 = C_11*tmp180 + C_12*tmp181 + C_13*F_n1
    tmp183 = q*z_c2 - r*y_c2 + u
    tmp184 = -p*z_c2 + r*x_c2 + v
    tmp185 = p*y_c2 - q*x_c2 + w
    tmp186 = C_11*tmp183 + C_21*tmp184 + C_31*tmp185
    tmp187 = C_12*tmp183 + C_22*tmp184 + C_32*tmp185
    tmp188 = F_n2*mu_c2/math.sqrt(tmp177 + (tmp186*tmp186) + (tmp187*tmp187))
    tmp189 = tmp186*tmp188
    tmp190 = tmp187*tmp188
    tmp191 = C_11*tmp189 + C_12*tmp190 + C_13*F_n2
    tmp192 = q*z_c3 - r*y_c3 + u
    tmp193 = -p*z_c3 + r*x_c3 + v
    tmp194 = p*y_c3 - q*x_c3 + w
    tmp195 = C_11*tmp192 + C_21*tmp193 + C_31*tmp194
    tmp196 = C_12*tmp192 + C_22*tmp193 + C_32*tmp194
    tmp197 = F_n3*mu_c3/math.sqrt(tmp177 + (tmp195*tmp195) + (tmp196*tmp196))
    tmp198 = tmp195*tmp197
    tmp199 = tmp196*tmp197
    tmp200 = C_11*tmp198 + C_12*tmp199 + C_13*F_n3
    tmp201 = q*z_c4 - r*y_c4 + u
    tmp202 = -p*z_c4 + r*x_c4 + v
    tmp203 = p*y_c4 - q*x_c4 + w
    tmp204 = C_11*tmp201 + C_21*tmp202 + C_31*tmp203
    tmp205 = C_12*tmp201 + C_22*tmp202 + C_32*tmp203
    tmp206 = F_n4*mu_c4/math.sqrt(tmp177 + (tmp204*tmp204) + (tmp205*tmp205))
    tmp207 = tmp204*tmp206
    tmp208 = tmp205*tmp206
    tmp209 = C_11*tmp207 + C_12*tmp208 + C_13*F_n4
    tmp210 = (R_T*R_T*R_T*R_T)
    tmp211 = (g_T*g_T)
    tmp212 = 1.0 - k_fin
    tmp213 = C_21*tmp180 + C_22*tmp181 + C_23*F_n1
    tmp214 = C_21*tmp189 + C_22*tmp190 + C_23*F_n2
    tmp215 = C_21*tmp198 + C_22*tmp199 + C_23*F_n3
    tmp216 = C_21*tmp207 + C_22*tmp208 + C_23*F_n4
    tmp217 = C_H*tmp169*tmp171 + C_T*tmp170
    tmp218 = C_31*tmp180 + C_32*tmp181 + C_33*F_n1
    tmp219 = C_31*tmp189 + C_32*tmp190 + C_33*F_n2
    tmp220 = C_31*tmp198 + C_32*tmp199 + C_33*F_n3
    tmp221 = C_31*tmp207 + C_32*tmp208 + C_33*F_n4
    tmp222 = -tmp218
    tmp223 = -tmp219
    tmp224 = -tmp220
    tmp225 = -tmp221
    tmp226 = -tmp213
    tmp227 = -tmp214
    tmp228 = -tmp215
    tmp229 = -tmp216
    tmp230 = Q_R*s_Omega
    tmp231 = C_Y*tmp169
    tmp232 = C_TT*eta_T*tmp168*tmp210*tmp211*tmp212
    tmp233 = -tmp182
    tmp234 = -tmp191
    tmp235 = -tmp200
    tmp236 = -tmp209
    X = X_fin + X_fuselage + X_tailplane - tmp172 - tmp182 - tmp191 - tmp200 - tmp209
    Y = math.pi*C_TT*eta_T*rho*tmp167*tmp210*tmp211*tmp212 + math.pi*C_Y*rho*tmp166*tmp167 + Y_fin + Y_fuselage + Y_tailplane - tmp213 - tmp214 - tmp215 - tmp216
    Z = Z_fin + Z_fuselage + Z_tailplane - tmp217 - tmp218 - tmp219 - tmp220 - tmp221
    L = L_fin + L_fuselage + L_hb + L_tailplane + h_R*tmp231 + h_T*tmp232 - tmp171*tmp230 + tmp222*y_c1 + tmp223*y_c2 + tmp224*y_c3 + tmp225*y_c4 - tmp226*z_c1 - tmp227*z_c2 - tmp228*z_c3 - tmp229*z_c4
    M = M_fin + M_fuselage + M_hb + M_tailplane + h_R*tmp172 - tmp217*x_cg - tmp222*x_c1 - tmp223*x_c2 - tmp224*x_c3 - tmp225*x_c4 + tmp233*z_c1 + tmp234*z_c2 + tmp235*z_c3 + tmp236*z_c4
    N = N_fin + N_fuselage + N_hb + N_tailplane - l_T*tmp232 + tmp165*tmp230 + tmp226*x_c1 + tmp227*x_c2 + tmp228*x_c3 + tmp229*x_c4 - tmp231*x_cg - tmp233*y_c1 - tmp234*y_c2 - tmp235*y_c3 - tmp236*y_c4
    # --- stage: u_dot, v_dot, w_dot, p_dot, q_dot, r_dot
    (
        u_dot, v_dot, w_dot, p_dot, q_dot, r_dot,
    ) = _stage_u_dot(
        params, L, M, N, Phi, Theta, X, Y, Z, p, q, r, u, v, w,
    )
    # --- stage: p_bar_h_p, q_bar_h_p
    tmp237 = 1.0/(Omega_0*Omega_0)
    p_bar_h_p = tmp237*(p_dot*math.cos(gamma_s) + r_dot*math.sin(gamma_s))
    q_bar_h_p = q_dot*tmp237
    # --- outputs
    tmp238 = math.tan(Theta)
    tmp239 = math.sin(Phi)
    tmp240 = q*tmp239
    tmp241 = math.cos(Phi)
    tmp242 = r*tmp241
    tmp243 = math.cos(Theta)
    tmp244 = 1.0/(tmp243)
    tmp245 = math.sin(Psi)
    tmp246 = math.sin(Theta)
    tmp247 = math.cos(Psi)
    tmp248 = tmp239*tmp247
    tmp249 = tmp239*tmp245
    tmp250 = tmp241*tmp247
    tmp251 = tmp243*u
    tmp252 = (Omega_0*Omega_0)
    tmp253 = 1.0/(I_beta)
    tmp254 = K_beta*tmp253/tmp252
    tmp255 = (R*R*R*R)
    tmp256 = a_0*c*rho*tmp253*tmp255
    tmp257 = (1.0/6.0)*tmp256
    tmp258 = (1.0/8.0)*tmp256
    tmp259 = theta_0*tmp258
    tmp260 = theta_tw*tmp256
    tmp261 = mu_x*tmp256
    tmp262 = (1.0/12.0)*tmp261
    tmp263 = mu_x*tmp257
    tmp264 = (mu_x*mu_x)
    tmp265 = (mu_y*mu_y)
    tmp266 = (1.0/12.0)*tmp260
    tmp267 = mu_y*s_Omega
    tmp268 = tmp256*tmp267
    tmp269 = (1.0/12.0)*tmp268
    tmp270 = tmp257*tmp267
    tmp271 = p_bar_h*s_Omega
    tmp272 = mu_x*tmp267
    tmp273 = tmp258*tmp272
    tmp274 = (1.0/16.0)*tmp256
    tmp275 = tmp265*tmp274
    tmp276 = tmp264*tmp274
    tmp277 = theta_1c*tmp258
    tmp278 = (3.0/16.0)*tmp256
    tmp279 = (1.0/4.0)*tmp268
    tmp280 = (1.0/3.0)*theta_0
    tmp281 = (1.0/4.0)*tmp260
    tmp282 = theta_1s*tmp258
    tmp283 = (1.0/4.0)*tmp261
    tmp284 = (lambda_0*lambda_0)
    tmp285 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp286 = tmp264 + tmp265
    tmp287 = tmp286/tmp285
    tmp288 = 1.0 - ((0.0) if (tmp287 <= 0.0) else (1.0) if (tmp287 >= 9.0/16.0) else ((256.0/27.0)*(tmp286*tmp286)/(tmp285*tmp285) - 8192.0/729.0*(tmp286*tmp286*tmp286)/(tmp285*tmp285*tmp285)))
    tmp289 = lambda_0*mu_z/(tmp284 + 1.0/1000000000000000000000000.0)
    tmp290 = 2.0*tmp289 - 3.0
    tmp291 = (tmp289 <= 3.0/20.0)
    tmp292 = (tmp289 >= 7.0/20.0)
    tmp293 = 5.0*tmp289 - 3.0/4.0
    tmp294 = -2.0*(tmp293*tmp293*tmp293) + 3.0*(tmp293*tmp293)
    tmp295 = ((lambda_0 - mu_z)*(lambda_0 - mu_z)) + 1.0/1000000000000000000000000.0
    tmp296 = tmp284*(tmp288*tmp288)*((1.0 - ((0.0) if (tmp289 <= 3.0/2.0) else (1.0) if (tmp289 >= 2.0) else (-2.0*(tmp290*tmp290*tmp290) + 3.0*(tmp290*tmp290))))*(1.0 - ((0.0) if (tmp289 <= 3.0/2.0) else (1.0) if (tmp289 >= 2.0) else (-2.0*(tmp290*tmp290*tmp290) + 3.0*(tmp290*tmp290)))))*((0.0) if tmp291 else (1.0) if tmp292 else ((tmp294*tmp294))) + tmp295
    tmp297 = math.sqrt(tmp296)
    tmp298 = math.sqrt(tmp286 + tmp296)
    tmp299 = tmp297 + tmp298
    tmp300 = 1.0/(tmp299*tmp299)
    tmp301 = tmp264*tmp300
    tmp302 = tmp265*tmp300
    tmp303 = tmp301 + tmp302
    tmp304 = 4096.0*tmp301
    tmp305 = (math.pi*math.pi)
    tmp306 = 225.0*tmp305
    tmp307 = tmp301*tmp306 - tmp304 + 4096.0
    tmp308 = 4096.0*tmp302
    tmp309 = tmp302*tmp306 - tmp308
    tmp310 = 1.0/((tmp307 + tmp309))
    tmp311 = tmp289 - 2.0
    tmp312 = tmp288*(1.0 - ((0.0) if (tmp289 <= 2.0) else (1.0) if (tmp289 >= 3.0) else (-2.0*(tmp311*tmp311*tmp311) + 3.0*(tmp311*tmp311))))*((0.0) if tmp291 else (1.0) if tmp292 else (tmp294))
    tmp313 = ((2.0*((tmp289 - 1.0)*(tmp289 - 1.0))) if (tmp289 < 1.0) else (0.0))
    tmp314 = ((3.0*tmp289 + 1.0)*(3.0*tmp289 + 1.0))
    tmp315 = tmp310*((1.0/2.0)*tmp312*((1.0/2.0)*tmp313 + (1.0/49.0)*tmp314 + (1.0/2.0)*math.sqrt(((tmp313 - 2.0/49.0*tmp314)*(tmp313 - 2.0/49.0*tmp314)) + 1.0/2500.0))*abs(lambda_0) + (1.0 - tmp312)*math.sqrt(tmp286 + tmp295))
    tmp316 = 960.0*math.pi/tmp299
    tmp317 = mu_x*tmp316
    tmp318 = tmp267*tmp316
    tmp319 = math.pi*Omega_0
    tmp320 = (3.0/8.0)*tmp319
    tmp321 = tmp310*(lambda_0*tmp297/tmp298 + tmp298)
    tmp322 = (1.0/2.0)*tmp321/(tmp303 + 1.0)
    tmp323 = lambda_1s*tmp322
    tmp324 = lambda_0*tmp321
    tmp325 = lambda_1c*tmp322
    tmp326 = tmp272*tmp300*(225.0*tmp305 - 8192.0)
    tmp327 = (45.0/16.0)*tmp319
    tmp328 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp329 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp330 = tmp328/tmp329
    tmp331 = lambda_0T*mu_zT/((lambda_0T*lambda_0T) + 1.0/1000000000000000000000000.0)
    tmp332 = tmp331 - 2.0
    tmp333 = 5.0*tmp331 - 3.0/4.0
    tmp334 = (1.0 - ((0.0) if (tmp330 <= 0.0) else (1.0) if (tmp330 >= 9.0/16.0) else (-8192.0/729.0*(tmp328*tmp328*tmp328)/(tmp329*tmp329*tmp329) + (256.0/27.0)*(tmp328*tmp328)/(tmp329*tmp329))))*(1.0 - ((0.0) if (tmp331 <= 2.0) else (1.0) if (tmp331 >= 3.0) else (-2.0*(tmp332*tmp332*tmp332) + 3.0*(tmp332*tmp332))))*((0.0) if (tmp331 <= 3.0/20.0) else (1.0) if (tmp331 >= 7.0/20.0) else (-2.0*(tmp333*tmp333*tmp333) + 3.0*(tmp333*tmp333)))
    tmp335 = ((2.0*((tmp331 - 1.0)*(tmp331 - 1.0))) if (tmp331 < 1.0) else (0.0))
    tmp336 = ((3.0*tmp331 + 1.0)*(3.0*tmp331 + 1.0))
    tmp337 = 1.0/(tau_act)
    x_dot[0] = u_dot  # u_dot
    x_dot[1] = v_dot  # v_dot
    x_dot[2] = w_dot  # w_dot
    x_dot[3] = p_dot  # p_dot
    x_dot[4] = q_dot  # q_dot
    x_dot[5] = r_dot  # r_dot
    x_dot[6] = p + tmp238*tmp240 + tmp238*tmp242  # Phi_dot
    x_dot[7] = q*tmp241 - r*tmp239  # Theta_dot
    x_dot[8] = tmp240*tmp244 + tmp242*tmp244  # Psi_dot
    x_dot[9] = tmp247*tmp251 + v*(-tmp241*tmp245 + tmp246*tmp248) + w*(tmp246*tmp250 + tmp249)  # x_E_dot
    x_dot[10] = tmp245*tmp251 + v*(tmp246*tmp249 + tmp250) + w*(tmp241*tmp245*tmp246 - tmp248)  # y_E_dot
    x_dot[11] = tmp239*tmp243*v + tmp241*tmp243*w - tmp246*u  # z_E_dot
    x_dot[12] = beta_0_dot  # beta_0_dot
    x_dot[13] = beta_1c_dot  # beta_1c_dot
    x_dot[14] = beta_1s_dot  # beta_1s_dot
    x_dot[15] = tmp252*(-beta_0*(tmp254 + 1.0) - beta_0_p*tmp258 - beta_1c_p*tmp269 - beta_1s_p*tmp262 - lambda_0*tmp257 - lambda_1c*tmp269 - lambda_1s*tmp262 + mu_z*tmp257 + q_bar_h*tmp269 + theta_1c*tmp270 + theta_1s*tmp263 + tmp259*tmp264 + tmp259*tmp265 + tmp259 + (1.0/10.0)*tmp260 + tmp262*tmp271 + tmp264*tmp266 + tmp265*tmp266)  # beta_0_dot_dot
    x_dot[16] = tmp252*(-beta_0*tmp263 - beta_0_p*tmp270 - beta_1c*(tmp254 + tmp273) - beta_1c_p*tmp258 - beta_1s*(tmp258 - tmp275 + tmp276) - 2.0*beta_1s_p - lambda_0*tmp279 - lambda_1c*tmp258 + mu_z*tmp279 + q_bar_h*tmp258 + q_bar_h_p + theta_1c*tmp265*tmp278 + theta_1c*tmp276 + tmp267*tmp281 + tmp268*tmp280 + 2.0*tmp271 + tmp272*tmp282 + tmp277)  # beta_1c_dot_dot
    x_dot[17] = tmp252*(beta_0*tmp270 - beta_0_p*tmp263 - beta_1c*((1.0/16.0)*a_0*c*rho*tmp253*tmp255*tmp264 - tmp258 - tmp275) + 2.0*beta_1c_p - beta_1s*(tmp254 - tmp273) - beta_1s_p*tmp258 - lambda_0*tmp283 - lambda_1s*tmp258 + mu_x*tmp281 + mu_z*tmp283 + p_bar_h_p*s_Omega - 2.0*q_bar_h + theta_1s*tmp264*tmp278 + theta_1s*tmp275 + tmp258*tmp271 + tmp261*tmp280 + tmp272*tmp277 + tmp282)  # beta_1s_dot_dot
    x_dot[18] = tmp320*(-C_T*(R_over_h*R_over_h)*tmp284/(16.0*tmp264 + 16.0*tmp265 + 16.0*tmp284 + 1.0/62500000000000000000000.0) + C_T + 8192.0*lambda_0*tmp315*(tmp303 - 1.0) - lambda_1c*tmp315*tmp317 + lambda_1s*tmp315*tmp318)  # lambda_0_dot
    x_dot[19] = -tmp327*(C_L_aero*s_Omega + tmp318*tmp324 + tmp323*(tmp307 + tmp308) + tmp325*tmp326)  # lambda_1s_dot
    x_dot[20] = -tmp327*(C_M_aero - tmp317*tmp324 + tmp323*tmp326 + tmp325*(tmp304 + tmp309 + 4096.0))  # lambda_1c_dot
    x_dot[21] = g_T*tmp320*(C_TT - lambda_0T*(tmp334*((1.0/2.0)*tmp335 + (1.0/49.0)*tmp336 + (1.0/2.0)*math.sqrt(((tmp335 - 2.0/49.0*tmp336)*(tmp335 - 2.0/49.0*tmp336)) + 1.0/2500.0))*abs(lambda_0T) + 2.0*(1.0 - tmp334)*math.sqrt(tmp328 + ((lambda_0T - mu_zT)*(lambda_0T - mu_zT)) + 1.0/1000000000000000000000000.0)))  # lambda_0T_dot
    x_dot[22] = tmp337*(-theta_0 + theta_0_d)  # theta_0_dot
    x_dot[23] = tmp337*(-K_q_sas*q - K_theta_sas*(Theta_fb - Theta_sas) - theta_1s + theta_1s_d)  # theta_1s_dot
    x_dot[24] = tmp337*(s_Omega*(K_p_sas*p + K_phi_sas*(Phi_fb - Phi_sas)) - theta_1c + theta_1c_d)  # theta_1c_dot
    x_dot[25] = tmp337*(K_r_sas*r - theta_0T + theta_0T_d)  # theta_0T_dot


@njit(cache=True, fastmath=True)
def aircraft_rhs_quasi_steady_flap(state, demand, params, x_dot):
    """State derivative of the whole Level 1 aircraft: quasi-steady flap, governed rotor speed.

    Reference: Padfield Sec. 3.3 (assembled from Secs. 3.2.1-3.2.5 and 3A)

    Args:
        state: (23,) float64; aircraft state (layouts.AIRCRAFT_STATE_QUASI_STEADY_FLAP). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
            [11] z_E [m]: cg position along Earth z (down)
            [12] lambda_0 [1]: main-rotor uniform induced inflow over Omega R
            [13] lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
            [14] lambda_1c [1]: main-rotor cos(psi) inflow gradient
            [15] lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
            [16] Omega [rad/s]: main-rotor angular speed
            [17] Q_e [N*m]: engine torque referred to the main-rotor shaft
            [18] x_gov [rad]: time integral of the rotor-speed error
            [19] theta_0 [rad]: main-rotor collective blade pitch
            [20] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [21] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [22] theta_0T [rad]: tail-rotor collective blade pitch
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [8] Omega_0 [rad/s]: nominal (governed) main-rotor speed
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [125] I_R [kg*m^2]: rotors, transmission and engine about the shaft
            [126] tau_e [s]: lag of engine torque behind its demand
            [127] omega_gov [rad/s]: natural frequency of the speed loop
            [128] zeta_gov [1]: damping ratio of the speed loop
            [130] tau_act [s]: first-order blade-pitch actuator lag
            [131] K_p_sas [s]: lateral cyclic per roll rate (0: off)
            [132] K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
            [133] K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
            [134] K_theta_sas [1]: longitudinal cyclic per pitch error
            [135] K_phi_sas [1]: lateral cyclic per roll error
            [136] Theta_sas [rad]: pitch attitude the feedback holds
            [137] Phi_sas [rad]: roll attitude the feedback holds
            [146] eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        x_dot: (23,) float64, written: d x / dt, layouts.AIRCRAFT_STATE_QUASI_STEADY_FLAP

    Operations after cse: 3715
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
    z_E = state[11]  # down_position [m]
    lambda_0 = state[12]  # uniform_inflow [1]
    lambda_1s = state[13]  # lateral_inflow [1]
    lambda_1c = state[14]  # longitudinal_inflow [1]
    lambda_0T = state[15]  # tail_rotor_inflow [1]
    Omega = state[16]  # rotor_speed [rad/s]
    Q_e = state[17]  # engine_torque [N*m]
    x_gov = state[18]  # governor_integral [rad]
    theta_0 = state[19]  # collective_pitch [rad]
    theta_1s = state[20]  # longitudinal_cyclic [rad]
    theta_1c = state[21]  # lateral_cyclic [rad]
    theta_0T = state[22]  # tail_rotor_collective [rad]
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    Omega_0 = params[8]  # nominal_rotor_speed [rad/s]
    s_Omega = params[22]  # rotation_sense [1]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    I_R = params[125]  # drivetrain_inertia [kg*m^2]
    tau_e = params[126]  # engine_time_constant [s]
    omega_gov = params[127]  # governor_bandwidth [rad/s]
    zeta_gov = params[128]  # governor_damping_ratio [1]
    tau_act = params[130]  # actuator_time_constant [s]
    K_p_sas = params[131]  # roll_rate_feedback [s]
    K_q_sas = params[132]  # pitch_rate_feedback [s]
    K_r_sas = params[133]  # yaw_rate_feedback [s]
    K_theta_sas = params[134]  # pitch_attitude_feedback [1]
    K_phi_sas = params[135]  # roll_attitude_feedback [1]
    Theta_sas = params[136]  # pitch_attitude_datum [rad]
    Phi_sas = params[137]  # roll_attitude_datum [rad]
    eta_e = params[146]  # engine_power_fraction [1]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho_2(
        state, params, u_wbH, u_wbT, v_wbH, v_wbT, w_wbH, w_wbT,
    )
    # --- stage: K_00, K_01, K_02, K_10, K_11, K_12, ... (12 entries)
    (
        K_00, K_01, K_02, K_10, K_11, K_12, K_20, K_21, K_22, f_0, f_1, f_2,
    ) = _stage_K_00(
        state, params, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, rho,
    )
    # --- stage: beta_0, beta_1c, beta_1s
    (
        beta_0, beta_1c, beta_1s,
    ) = _stage_beta_0(
        K_00, K_01, K_02, K_10, K_11, K_12, K_20, K_21, K_22, f_0, f_1, f_2,
    )
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    (
        C_T, C_TT,
    ) = _stage_C_T(
        params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
        lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
        theta_0T, theta_1c, theta_1s,
    )
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    ) = _stage_C_L_aero(
        params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT,
        beta_1s_p, delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y,
        mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
    )
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    ) = _stage_Q_R(
        params, C_Q, C_QT, L_h, M_h, Omega, rho,
    )
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    ) = _stage_X_fuselage(
        params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF,
        w, w_wbE, w_wbF,
    )
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    ) = _stage_C_11(
        Phi, Psi, Theta,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: Phi_fb, Theta_fb
    (
        Phi_fb, Theta_fb,
    ) = _stage_Phi_fb(
        Phi, Theta,
    )
    # --- stage: X, Y, Z, L, M, N
    (
        X, Y, Z, L, M, N,
    ) = _stage_X(
        params, C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, C_H, C_T, C_TT, C_Y, F_n1,
        F_n2, F_n3, F_n4, L_fin, L_fuselage, L_hb, L_tailplane, M_fin, M_fuselage, M_hb,
        M_tailplane, N_fin, N_fuselage, N_hb, N_tailplane, Omega, Q_T, Q_e, X_fin, X_fuselage,
        X_tailplane, Y_fin, Y_fuselage, Y_tailplane, Z_fin, Z_fuselage, Z_tailplane, p, q, r, rho,
        u, v, w,
    )
    # --- stage: u_dot, v_dot, w_dot, p_dot, q_dot, r_dot
    (
        u_dot, v_dot, w_dot, p_dot, q_dot, r_dot,
    ) = _stage_u_dot(
        params, L, M, N, Phi, Theta, X, Y, Z, p, q, r, u, v, w,
    )
    # --- outputs
    tmp0 = math.tan(Theta)
    tmp1 = math.sin(Phi)
    tmp2 = q*tmp1
    tmp3 = math.cos(Phi)
    tmp4 = r*tmp3
    tmp5 = math.cos(Theta)
    tmp6 = 1.0/(tmp5)
    tmp7 = math.sin(Psi)
    tmp8 = math.sin(Theta)
    tmp9 = math.cos(Psi)
    tmp10 = tmp1*tmp9
    tmp11 = tmp1*tmp7
    tmp12 = tmp3*tmp9
    tmp13 = tmp5*u
    tmp14 = (lambda_0*lambda_0)
    tmp15 = (mu_x*mu_x)
    tmp16 = (mu_y*mu_y)
    tmp17 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp18 = tmp15 + tmp16
    tmp19 = tmp18/tmp17
    tmp20 = 1.0 - ((0.0) if (tmp19 <= 0.0) else (1.0) if (tmp19 >= 9.0/16.0) else ((256.0/27.0)*(tmp18*tmp18)/(tmp17*tmp17) - 8192.0/729.0*(tmp18*tmp18*tmp18)/(tmp17*tmp17*tmp17)))
    tmp21 = lambda_0*mu_z/(tmp14 + 1.0/1000000000000000000000000.0)
    tmp22 = 2.0*tmp21 - 3.0
    tmp23 = (tmp21 <= 3.0/20.0)
    tmp24 = (tmp21 >= 7.0/20.0)
    tmp25 = 5.0*tmp21 - 3.0/4.0
    tmp26 = -2.0*(tmp25*tmp25*tmp25) + 3.0*(tmp25*tmp25)
    tmp27 = ((lambda_0 - mu_z)*(lambda_0 - mu_z)) + 1.0/1000000000000000000000000.0
    tmp28 = tmp14*(tmp20*tmp20)*((1.0 - ((0.0) if (tmp21 <= 3.0/2.0) else (1.0) if (tmp21 >= 2.0) else (-2.0*(tmp22*tmp22*tmp22) + 3.0*(tmp22*tmp22))))*(1.0 - ((0.0) if (tmp21 <= 3.0/2.0) else (1.0) if (tmp21 >= 2.0) else (-2.0*(tmp22*tmp22*tmp22) + 3.0*(tmp22*tmp22)))))*((0.0) if tmp23 else (1.0) if tmp24 else ((tmp26*tmp26))) + tmp27
    tmp29 = math.sqrt(tmp28)
    tmp30 = math.sqrt(tmp18 + tmp28)
    tmp31 = tmp29 + tmp30
    tmp32 = 1.0/(tmp31*tmp31)
    tmp33 = tmp15*tmp32
    tmp34 = tmp16*tmp32
    tmp35 = tmp33 + tmp34
    tmp36 = 4096.0*tmp33
    tmp37 = (math.pi*math.pi)
    tmp38 = 225.0*tmp37
    tmp39 = tmp33*tmp38 - tmp36 + 4096.0
    tmp40 = 4096.0*tmp34
    tmp41 = tmp34*tmp38 - tmp40
    tmp42 = 1.0/((tmp39 + tmp41))
    tmp43 = tmp21 - 2.0
    tmp44 = tmp20*(1.0 - ((0.0) if (tmp21 <= 2.0) else (1.0) if (tmp21 >= 3.0) else (-2.0*(tmp43*tmp43*tmp43) + 3.0*(tmp43*tmp43))))*((0.0) if tmp23 else (1.0) if tmp24 else (tmp26))
    tmp45 = ((2.0*((tmp21 - 1.0)*(tmp21 - 1.0))) if (tmp21 < 1.0) else (0.0))
    tmp46 = ((3.0*tmp21 + 1.0)*(3.0*tmp21 + 1.0))
    tmp47 = tmp42*((1.0/2.0)*tmp44*((1.0/2.0)*tmp45 + (1.0/49.0)*tmp46 + (1.0/2.0)*math.sqrt(((tmp45 - 2.0/49.0*tmp46)*(tmp45 - 2.0/49.0*tmp46)) + 1.0/2500.0))*abs(lambda_0) + (1.0 - tmp44)*math.sqrt(tmp18 + tmp27))
    tmp48 = 960.0*math.pi/tmp31
    tmp49 = mu_x*tmp48
    tmp50 = mu_y*s_Omega
    tmp51 = tmp48*tmp50
    tmp52 = math.pi*Omega
    tmp53 = (3.0/8.0)*tmp52
    tmp54 = tmp42*(lambda_0*tmp29/tmp30 + tmp30)
    tmp55 = (1.0/2.0)*tmp54/(tmp35 + 1.0)
    tmp56 = lambda_1s*tmp55
    tmp57 = lambda_0*tmp54
    tmp58 = lambda_1c*tmp55
    tmp59 = mu_x*tmp32*tmp50*(225.0*tmp37 - 8192.0)
    tmp60 = (45.0/16.0)*tmp52
    tmp61 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp62 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp63 = tmp61/tmp62
    tmp64 = lambda_0T*mu_zT/((lambda_0T*lambda_0T) + 1.0/1000000000000000000000000.0)
    tmp65 = tmp64 - 2.0
    tmp66 = 5.0*tmp64 - 3.0/4.0
    tmp67 = (1.0 - ((0.0) if (tmp63 <= 0.0) else (1.0) if (tmp63 >= 9.0/16.0) else (-8192.0/729.0*(tmp61*tmp61*tmp61)/(tmp62*tmp62*tmp62) + (256.0/27.0)*(tmp61*tmp61)/(tmp62*tmp62))))*(1.0 - ((0.0) if (tmp64 <= 2.0) else (1.0) if (tmp64 >= 3.0) else (-2.0*(tmp65*tmp65*tmp65) + 3.0*(tmp65*tmp65))))*((0.0) if (tmp64 <= 3.0/20.0) else (1.0) if (tmp64 >= 7.0/20.0) else (-2.0*(tmp66*tmp66*tmp66) + 3.0*(tmp66*tmp66)))
    tmp68 = ((2.0*((tmp64 - 1.0)*(tmp64 - 1.0))) if (tmp64 < 1.0) else (0.0))
    tmp69 = ((3.0*tmp64 + 1.0)*(3.0*tmp64 + 1.0))
    tmp70 = -Omega + Omega_0
    tmp71 = 1.0/(tau_act)
    x_dot[0] = u_dot  # u_dot
    x_dot[1] = v_dot  # v_dot
    x_dot[2] = w_dot  # w_dot
    x_dot[3] = p_dot  # p_dot
    x_dot[4] = q_dot  # q_dot
    x_dot[5] = r_dot  # r_dot
    x_dot[6] = p + tmp0*tmp2 + tmp0*tmp4  # Phi_dot
    x_dot[7] = q*tmp3 - r*tmp1  # Theta_dot
    x_dot[8] = tmp2*tmp6 + tmp4*tmp6  # Psi_dot
    x_dot[9] = tmp13*tmp9 + v*(tmp10*tmp8 - tmp3*tmp7) + w*(tmp11 + tmp12*tmp8)  # x_E_dot
    x_dot[10] = tmp13*tmp7 + v*(tmp11*tmp8 + tmp12) + w*(-tmp10 + tmp3*tmp7*tmp8)  # y_E_dot
    x_dot[11] = tmp1*tmp5*v + tmp3*tmp5*w - tmp8*u  # z_E_dot
    x_dot[12] = tmp53*(-C_T*(R_over_h*R_over_h)*tmp14/(16.0*tmp14 + 16.0*tmp15 + 16.0*tmp16 + 1.0/62500000000000000000000.0) + C_T + 8192.0*lambda_0*tmp47*(tmp35 - 1.0) - lambda_1c*tmp47*tmp49 + lambda_1s*tmp47*tmp51)  # lambda_0_dot
    x_dot[13] = -tmp60*(C_L_aero*s_Omega + tmp51*tmp57 + tmp56*(tmp39 + tmp40) + tmp58*tmp59)  # lambda_1s_dot
    x_dot[14] = -tmp60*(C_M_aero - tmp49*tmp57 + tmp56*tmp59 + tmp58*(tmp36 + tmp41 + 4096.0))  # lambda_1c_dot
    x_dot[15] = g_T*tmp53*(C_TT - lambda_0T*(tmp67*((1.0/2.0)*tmp68 + (1.0/49.0)*tmp69 + (1.0/2.0)*math.sqrt(((tmp68 - 2.0/49.0*tmp69)*(tmp68 - 2.0/49.0*tmp69)) + 1.0/2500.0))*abs(lambda_0T) + 2.0*(1.0 - tmp67)*math.sqrt(tmp61 + ((lambda_0T - mu_zT)*(lambda_0T - mu_zT)) + 1.0/1000000000000000000000000.0)))  # lambda_0T_dot
    x_dot[16] = (-Q_R - Q_T*g_T + Q_e)/I_R  # Omega_dot
    x_dot[17] = (-Q_e + eta_e*(I_R*(omega_gov*omega_gov)*x_gov + 2.0*I_R*omega_gov*tmp70*zeta_gov))/tau_e  # Q_e_dot
    x_dot[18] = tmp70  # x_gov_dot
    x_dot[19] = tmp71*(-theta_0 + theta_0_d)  # theta_0_dot
    x_dot[20] = tmp71*(-K_q_sas*q - K_theta_sas*(Theta_fb - Theta_sas) - theta_1s + theta_1s_d)  # theta_1s_dot
    x_dot[21] = tmp71*(s_Omega*(K_p_sas*p + K_phi_sas*(Phi_fb - Phi_sas)) - theta_1c + theta_1c_d)  # theta_1c_dot
    x_dot[22] = tmp71*(K_r_sas*r - theta_0T + theta_0T_d)  # theta_0T_dot


@njit(cache=True, fastmath=True)
def aircraft_rhs_padfield(state, demand, params, x_dot):
    """State derivative of the whole Level 1 aircraft: Padfield's 8-state reduction: quasi-steady flap without the hub's angular acceleration, inflow forced by the thrust alone (uniform momentum inflow and the wake-skew harmonic, Coleman's gradient), governed rotor speed.

    Reference: Padfield Sec. 3.3 (assembled from Secs. 3.2.1-3.2.5 and 3A)

    Args:
        state: (23,) float64; aircraft state (layouts.AIRCRAFT_STATE_QUASI_STEADY_FLAP). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
            [11] z_E [m]: cg position along Earth z (down)
            [12] lambda_0 [1]: main-rotor uniform induced inflow over Omega R
            [13] lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
            [14] lambda_1c [1]: main-rotor cos(psi) inflow gradient
            [15] lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
            [16] Omega [rad/s]: main-rotor angular speed
            [17] Q_e [N*m]: engine torque referred to the main-rotor shaft
            [18] x_gov [rad]: time integral of the rotor-speed error
            [19] theta_0 [rad]: main-rotor collective blade pitch
            [20] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [21] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [22] theta_0T [rad]: tail-rotor collective blade pitch
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [8] Omega_0 [rad/s]: nominal (governed) main-rotor speed
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [125] I_R [kg*m^2]: rotors, transmission and engine about the shaft
            [126] tau_e [s]: lag of engine torque behind its demand
            [127] omega_gov [rad/s]: natural frequency of the speed loop
            [128] zeta_gov [1]: damping ratio of the speed loop
            [130] tau_act [s]: first-order blade-pitch actuator lag
            [131] K_p_sas [s]: lateral cyclic per roll rate (0: off)
            [132] K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
            [133] K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
            [134] K_theta_sas [1]: longitudinal cyclic per pitch error
            [135] K_phi_sas [1]: lateral cyclic per roll error
            [136] Theta_sas [rad]: pitch attitude the feedback holds
            [137] Phi_sas [rad]: roll attitude the feedback holds
            [146] eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        x_dot: (23,) float64, written: d x / dt, layouts.AIRCRAFT_STATE_QUASI_STEADY_FLAP

    Operations after cse: 3764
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
    z_E = state[11]  # down_position [m]
    lambda_0 = state[12]  # uniform_inflow [1]
    lambda_1s = state[13]  # lateral_inflow [1]
    lambda_1c = state[14]  # longitudinal_inflow [1]
    lambda_0T = state[15]  # tail_rotor_inflow [1]
    Omega = state[16]  # rotor_speed [rad/s]
    Q_e = state[17]  # engine_torque [N*m]
    x_gov = state[18]  # governor_integral [rad]
    theta_0 = state[19]  # collective_pitch [rad]
    theta_1s = state[20]  # longitudinal_cyclic [rad]
    theta_1c = state[21]  # lateral_cyclic [rad]
    theta_0T = state[22]  # tail_rotor_collective [rad]
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    R = params[7]  # rotor_radius [m]
    Omega_0 = params[8]  # nominal_rotor_speed [rad/s]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    N_bT = params[115]  # tail_rotor_blade_count [1]
    c_T = params[116]  # tail_rotor_chord [m]
    a_0T = params[117]  # tail_rotor_lift_curve_slope [1/rad]
    l_T = params[120]  # tail_rotor_arm [m]
    h_T = params[121]  # tail_rotor_height [m]
    k_fin = params[122]  # fin_blockage [1]
    delta_3T = params[124]  # tail_rotor_delta_3 [rad]
    I_R = params[125]  # drivetrain_inertia [kg*m^2]
    tau_e = params[126]  # engine_time_constant [s]
    omega_gov = params[127]  # governor_bandwidth [rad/s]
    zeta_gov = params[128]  # governor_damping_ratio [1]
    tau_act = params[130]  # actuator_time_constant [s]
    K_p_sas = params[131]  # roll_rate_feedback [s]
    K_q_sas = params[132]  # pitch_rate_feedback [s]
    K_r_sas = params[133]  # yaw_rate_feedback [s]
    K_theta_sas = params[134]  # pitch_attitude_feedback [1]
    K_phi_sas = params[135]  # roll_attitude_feedback [1]
    Theta_sas = params[136]  # pitch_attitude_datum [rad]
    Phi_sas = params[137]  # roll_attitude_datum [rad]
    eta_e = params[146]  # engine_power_fraction [1]
    eta_T = params[147]  # tail_rotor_drive_fraction [1]
    x_c1 = params[148]  # contact_1_forward [m]
    y_c1 = params[149]  # contact_1_starboard [m]
    z_c1 = params[150]  # contact_1_below [m]
    mu_c1 = params[153]  # contact_1_friction [1]
    x_c2 = params[154]  # contact_2_forward [m]
    y_c2 = params[155]  # contact_2_starboard [m]
    z_c2 = params[156]  # contact_2_below [m]
    mu_c2 = params[159]  # contact_2_friction [1]
    x_c3 = params[160]  # contact_3_forward [m]
    y_c3 = params[161]  # contact_3_starboard [m]
    z_c3 = params[162]  # contact_3_below [m]
    mu_c3 = params[165]  # contact_3_friction [1]
    x_c4 = params[166]  # contact_4_forward [m]
    y_c4 = params[167]  # contact_4_starboard [m]
    z_c4 = params[168]  # contact_4_below [m]
    mu_c4 = params[171]  # contact_4_friction [1]
    V_c = params[172]  # contact_friction_speed [m/s]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho_2(
        state, params, u_wbH, u_wbT, v_wbH, v_wbT, w_wbH, w_wbT,
    )
    # --- stage: K_00, K_01, K_02, K_10, K_11, K_12, ... (12 entries)
    tmp0 = 1.0/(I_beta)
    tmp1 = K_beta*tmp0/(Omega*Omega)
    tmp2 = (R*R*R*R)
    tmp3 = a_0*c*rho*tmp0*tmp2
    tmp4 = (1.0/6.0)*tmp3
    tmp5 = mu_x*tmp4
    tmp6 = (1.0/8.0)*tmp3
    tmp7 = mu_y*s_Omega
    tmp8 = mu_x*tmp7
    tmp9 = tmp6*tmp8
    tmp10 = (mu_y*mu_y)
    tmp11 = (1.0/16.0)*tmp3
    tmp12 = tmp10*tmp11
    tmp13 = (mu_x*mu_x)
    tmp14 = tmp11*tmp13
    tmp15 = tmp4*tmp7
    tmp16 = theta_0*tmp6
    tmp17 = theta_tw*tmp3
    tmp18 = mu_x*tmp3
    tmp19 = (1.0/12.0)*tmp18
    tmp20 = (1.0/12.0)*tmp17
    tmp21 = tmp3*tmp7
    tmp22 = (1.0/12.0)*tmp21
    tmp23 = p*s_Omega*math.cos(gamma_s)/Omega
    tmp24 = theta_1c*tmp6
    tmp25 = (3.0/16.0)*tmp3
    tmp26 = (1.0/4.0)*tmp21
    tmp27 = (1.0/3.0)*theta_0
    tmp28 = (1.0/4.0)*tmp17
    tmp29 = theta_1s*tmp6
    tmp30 = (1.0/4.0)*tmp18
    K_00 = tmp1 + 1.0
    K_01 = 0.0
    K_02 = 0.0
    K_10 = tmp5
    K_11 = tmp1 + tmp9
    K_12 = -tmp12 + tmp14 + tmp6
    K_20 = -tmp15
    K_21 = (1.0/16.0)*a_0*c*rho*tmp0*tmp13*tmp2 - tmp12 - tmp6
    K_22 = tmp1 - tmp9
    f_0 = -lambda_0*tmp4 - lambda_1c*tmp22 - lambda_1s*tmp19 + mu_z*tmp4 + q_bar_h*tmp22 + theta_1c*tmp15 + theta_1s*tmp5 + tmp10*tmp16 + tmp10*tmp20 + tmp13*tmp16 + tmp13*tmp20 + tmp16 + (1.0/10.0)*tmp17 + tmp19*tmp23
    f_1 = -lambda_0*tmp26 - lambda_1c*tmp6 + mu_z*tmp26 + q_bar_h*tmp6 + theta_1c*tmp10*tmp25 + theta_1c*tmp14 + tmp21*tmp27 + 2.0*tmp23 + tmp24 + tmp28*tmp7 + tmp29*tmp8
    f_2 = -lambda_0*tmp30 - lambda_1s*tmp6 + mu_x*tmp28 + mu_z*tmp30 - 2.0*q_bar_h + theta_1s*tmp12 + theta_1s*tmp13*tmp25 + tmp18*tmp27 + tmp23*tmp6 + tmp24*tmp8 + tmp29
    # --- stage: beta_0, beta_1c, beta_1s
    (
        beta_0, beta_1c, beta_1s,
    ) = _stage_beta_0(
        K_00, K_01, K_02, K_10, K_11, K_12, K_20, K_21, K_22, f_0, f_1, f_2,
    )
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    tmp31 = 1.0/(math.pi)
    tmp32 = (1.0/4.0)*tmp31
    tmp33 = N_b*a_0*c/R
    tmp34 = tmp32*tmp33
    tmp35 = tmp31*tmp33
    tmp36 = (1.0/6.0)*tmp35
    tmp37 = (1.0/8.0)*tmp35
    tmp38 = theta_tw*tmp37
    tmp39 = mu_x*tmp37
    tmp40 = (mu_x*mu_x)
    tmp41 = theta_0*tmp34
    tmp42 = (mu_y*mu_y)
    tmp43 = mu_y*s_Omega
    tmp44 = tmp37*tmp43
    tmp45 = 1.0/(R_T)
    tmp46 = N_bT*a_0T*c_T*tmp45
    tmp47 = tmp32*tmp46
    tmp48 = (mu_xT*mu_xT)
    tmp49 = (mu_yT*mu_yT)
    tmp50 = math.tan(delta_3T)
    tmp51 = beta_0T*tmp50
    tmp52 = tmp47*tmp51
    tmp53 = tmp47*tmp50
    C_T = -beta_0_p*tmp36 - beta_1c_p*tmp44 - beta_1s_p*tmp39 - lambda_0*tmp34 - lambda_1c*tmp44 - lambda_1s*tmp39 + mu_x*theta_1s*tmp34 + mu_z*tmp34 + q_bar_h*tmp44 + theta_0*tmp36 + theta_1c*tmp34*tmp43 + tmp38*tmp40 + tmp38*tmp42 + tmp38 + tmp40*tmp41 + tmp41*tmp42 + p*s_Omega*tmp39*math.cos(gamma_s)/Omega
    C_TT = (1.0/4.0)*N_bT*a_0T*c_T*mu_zT*tmp31*tmp45 + (1.0/4.0)*N_bT*a_0T*c_T*theta_0T*tmp31*tmp45*tmp48 + (1.0/4.0)*N_bT*a_0T*c_T*theta_0T*tmp31*tmp45*tmp49 + (1.0/6.0)*N_bT*a_0T*c_T*theta_0T*tmp31*tmp45 - beta_1cT*mu_yT*s_Omega*tmp53 - beta_1sT*mu_xT*tmp53 - lambda_0T*tmp47 - 1.0/6.0*tmp31*tmp46*tmp51 - tmp48*tmp52 - tmp49*tmp52
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    tmp54 = 1.0/(math.pi)
    tmp55 = 1.0/(R)
    tmp56 = beta_0*mu_y
    tmp57 = c*tmp55
    tmp58 = N_b*tmp57
    tmp59 = a_0*tmp58
    tmp60 = tmp54*tmp59
    tmp61 = (1.0/12.0)*tmp60
    tmp62 = tmp56*tmp61
    tmp63 = N_b*beta_1c
    tmp64 = (1.0/16.0)*tmp54
    tmp65 = a_0*tmp57
    tmp66 = tmp64*tmp65
    tmp67 = tmp63*tmp66
    tmp68 = tmp59*tmp64
    tmp69 = s_Omega*tmp68
    tmp70 = theta_1s*tmp69
    tmp71 = (mu_x*mu_x)
    tmp72 = (1.0/6.0)*theta_0
    tmp73 = tmp60*tmp72
    tmp74 = mu_x*s_Omega
    tmp75 = (1.0/8.0)*tmp54
    tmp76 = tmp59*tmp75
    tmp77 = mu_x*tmp76
    tmp78 = s_Omega*tmp77
    tmp79 = N_b*beta_1s
    tmp80 = mu_x*mu_y
    tmp81 = theta_1c*tmp68
    tmp82 = 1.0/(Omega)
    tmp83 = math.cos(gamma_s)
    tmp84 = p*tmp82*tmp83
    tmp85 = (mu_y*mu_y)
    tmp86 = (1.0/32.0)*tmp85
    tmp87 = tmp54*tmp65
    tmp88 = tmp63*tmp87
    tmp89 = s_Omega*tmp88
    tmp90 = theta_1s*tmp60
    tmp91 = s_Omega*tmp90
    tmp92 = (3.0/32.0)*tmp71
    tmp93 = q_bar_h*tmp59
    tmp94 = tmp64*tmp93
    tmp95 = tmp79*tmp87
    tmp96 = tmp86*tmp95
    tmp97 = theta_1c*tmp60
    tmp98 = (1.0/32.0)*tmp71
    tmp99 = (3.0/32.0)*tmp85
    tmp100 = mu_y*s_Omega
    tmp101 = mu_y*tmp76
    tmp102 = s_Omega*tmp101
    tmp103 = mu_z*tmp102
    tmp104 = (1.0/4.0)*tmp54
    tmp105 = delta*tmp104*tmp58
    tmp106 = (3.0/8.0)*tmp88
    tmp107 = tmp104*tmp59
    tmp108 = lambda_0*tmp107
    tmp109 = beta_0_p*tmp60
    tmp110 = (1.0/6.0)*tmp109
    tmp111 = tmp63*tmp65
    tmp112 = tmp111*tmp75
    tmp113 = theta_tw*tmp112
    tmp114 = theta_1s*tmp76
    tmp115 = mu_z*tmp114
    tmp116 = (1.0/12.0)*beta_0
    tmp117 = tmp54*tmp93
    tmp118 = beta_0*tmp61
    tmp119 = tmp104*tmp111
    tmp120 = mu_z*tmp107
    tmp121 = (beta_0*beta_0)
    tmp122 = (beta_1c*beta_1c)
    tmp123 = beta_0_p*tmp61
    tmp124 = theta_0*tmp61
    tmp125 = theta_tw*tmp68
    tmp126 = beta_0*tmp85
    tmp127 = (1.0/2.0)*tmp95
    tmp128 = theta_1c*tmp107
    tmp129 = theta_0*tmp119
    tmp130 = mu_x*theta_0
    tmp131 = mu_x*theta_1s
    tmp132 = theta_tw*tmp77
    tmp133 = (1.0/32.0)*mu_x
    tmp134 = tmp133*tmp88
    tmp135 = tmp133*tmp95
    tmp136 = beta_0_p*theta_0
    tmp137 = theta_tw*tmp123
    tmp138 = tmp133*tmp97
    tmp139 = beta_1s_p*tmp90
    tmp140 = (3.0/32.0)*mu_x
    tmp141 = lambda_1s*tmp90
    tmp142 = (5.0/32.0)*tmp89
    tmp143 = s_Omega*tmp56
    tmp144 = mu_z*tmp60
    tmp145 = (3.0/4.0)*tmp144
    tmp146 = (3.0/8.0)*tmp143
    tmp147 = s_Omega*theta_tw
    tmp148 = tmp107*tmp56
    tmp149 = s_Omega*tmp79
    tmp150 = tmp149*tmp65
    tmp151 = tmp150*tmp75
    tmp152 = (1.0/32.0)*tmp100
    tmp153 = beta_1c_p*mu_y
    tmp154 = (1.0/32.0)*tmp91
    tmp155 = tmp152*tmp97
    tmp156 = lambda_1c*mu_y
    tmp157 = lambda_0*s_Omega
    tmp158 = tmp56*tmp60
    tmp159 = tmp149*tmp87
    tmp160 = (7.0/32.0)*mu_y
    tmp161 = tmp74*tmp88
    tmp162 = tmp84*tmp95
    tmp163 = tmp104*tmp150
    tmp164 = theta_0*tmp163
    tmp165 = s_Omega*tmp120
    tmp166 = theta_tw*tmp151
    tmp167 = s_Omega*tmp124
    tmp168 = theta_tw*tmp69*tmp84
    tmp169 = (1.0/32.0)*mu_y
    tmp170 = (beta_1s*beta_1s)
    tmp171 = (1.0/6.0)*beta_0_p
    tmp172 = tmp65*tmp79
    tmp173 = tmp172*tmp75
    tmp174 = tmp169*tmp88
    tmp175 = (1.0/32.0)*tmp95
    tmp176 = (3.0/32.0)*tmp97
    tmp177 = mu_x*tmp56
    tmp178 = beta_0*tmp74
    tmp179 = s_Omega*theta_1s
    tmp180 = tmp133*tmp91
    tmp181 = (1.0/32.0)*tmp74*tmp97
    tmp182 = beta_0*tmp60
    tmp183 = tmp121*tmp76
    tmp184 = tmp122*tmp60
    tmp185 = tmp170*tmp60
    tmp186 = (1.0/6.0)*mu_x
    tmp187 = tmp182*tmp186
    tmp188 = (1.0/2.0)*K_beta
    tmp189 = 1.0/(R_T)
    tmp190 = (mu_xT*mu_xT)
    tmp191 = (mu_yT*mu_yT)
    tmp192 = N_bT*c_T*tmp189
    tmp193 = a_0T*tmp192
    tmp194 = tmp104*tmp193
    tmp195 = (beta_1cT*beta_1cT)
    tmp196 = tmp193*tmp64
    tmp197 = tmp195*tmp196
    tmp198 = (beta_1sT*beta_1sT)
    tmp199 = tmp193*tmp54
    tmp200 = a_0T*tmp192*tmp75
    tmp201 = (beta_0T*beta_0T)*tmp200
    tmp202 = (1.0/32.0)*tmp199
    tmp203 = (3.0/32.0)*tmp199
    tmp204 = math.tan(delta_3T)
    tmp205 = lambda_0T*mu_xT
    tmp206 = (1.0/6.0)*beta_0T
    tmp207 = tmp199*tmp206
    tmp208 = mu_yT*s_Omega
    tmp209 = beta_1cT*tmp208
    tmp210 = beta_1sT*tmp204
    tmp211 = mu_xT*tmp204
    C_L_aero = (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_x*s_Omega*tmp54*tmp55 + (1.0/32.0)*N_b*a_0*beta_1c*c*s_Omega*tmp54*tmp55*tmp71 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*s_Omega*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_x*s_Omega*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*c*lambda_1s*s_Omega*tmp54*tmp55 - mu_z*tmp78 - s_Omega*tmp67 - theta_tw*tmp78 - tmp62 - tmp66*tmp79*tmp80 - tmp68*tmp84 - tmp70 - tmp73*tmp74 - tmp80*tmp81 - tmp86*tmp89 - tmp86*tmp91 - tmp91*tmp92
    C_M_aero = (1.0/12.0)*N_b*a_0*beta_0*c*mu_x*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_y*s_Omega*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*beta_1c*c*mu_x*mu_y*s_Omega*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*tmp54*tmp55 + (1.0/32.0)*N_b*a_0*beta_1s*c*tmp54*tmp55*tmp71 + (1.0/16.0)*N_b*a_0*beta_1s*c*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_y*s_Omega*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*c*lambda_1c*tmp54*tmp55 - theta_tw*tmp102 - tmp100*tmp73 - tmp103 - tmp70*tmp80 - tmp81 - tmp94 - tmp96 - tmp97*tmp98 - tmp97*tmp99
    C_H = beta_0_p*tmp119 + beta_1c_p*tmp118 - beta_1c_p*tmp135 + beta_1c_p*tmp138 - beta_1s*tmp100*tmp112 - beta_1s_p*tmp108 - beta_1s_p*tmp110 + beta_1s_p*tmp120 + beta_1s_p*tmp124 + beta_1s_p*tmp125 - beta_1s_p*tmp134 + beta_1s_p*tmp155 + beta_1s_p*tmp159*tmp160 + lambda_0*tmp106 + lambda_0*tmp114 + lambda_0*tmp132 + lambda_1c*tmp118 - lambda_1c*tmp135 + lambda_1c*tmp138 - lambda_1s*tmp108 - lambda_1s*tmp110 + lambda_1s*tmp120 + lambda_1s*tmp124 + lambda_1s*tmp125 - lambda_1s*tmp134 + lambda_1s*tmp155 + lambda_1s*tmp159*tmp160 + mu_x*tmp105 + mu_x*tmp137 - mu_y*q_bar_h*tmp142 - mu_y*theta_1s*tmp151 - mu_z*tmp106 - mu_z*tmp132 + q_bar_h*tmp135 + s_Omega*tmp108*tmp84 + s_Omega*tmp110*tmp84 - theta_0*tmp146*tmp60 - theta_1c*tmp100*tmp119 - theta_1c*tmp117*tmp133 - theta_1c*tmp118 - theta_1s*tmp117*tmp152 + theta_1s*tmp123 - theta_1s*tmp148*tmp74 + tmp108*tmp130 + tmp109*tmp146 - tmp112*tmp131 - tmp113*tmp85 - tmp113 - tmp115 - tmp116*tmp117 + tmp116*tmp95 - tmp120*tmp130 + tmp121*tmp77 + tmp122*tmp77 - tmp126*tmp127 - tmp126*tmp128 - tmp129*tmp85 + tmp136*tmp77 + tmp139*tmp140 + tmp140*tmp141 - tmp140*tmp84*tmp91 + tmp142*tmp153 + tmp142*tmp156 - tmp143*tmp145 - tmp147*tmp148 + tmp153*tmp154 + tmp154*tmp156 + (3.0/4.0)*tmp157*tmp158 - tmp160*tmp162 + (1.0/2.0)*tmp161*tmp56 + (1.0/32.0)*tmp161*tmp84 - tmp164*tmp80 - tmp165*tmp84 - tmp166*tmp80 - tmp167*tmp84 - tmp168 - tmp169*tmp84*tmp97 - tmp72*tmp88
    C_Y = (3.0/8.0)*N_b*a_0*beta_0*beta_0_p*c*mu_x*s_Omega*tmp54*tmp55 + (1.0/2.0)*N_b*a_0*beta_0*beta_1c*c*s_Omega*tmp54*tmp55*tmp71 + (1.0/12.0)*N_b*a_0*beta_0*beta_1s_p*c*s_Omega*tmp54*tmp55 + (3.0/4.0)*N_b*a_0*beta_0*c*lambda_0*mu_x*s_Omega*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*beta_0*c*lambda_1s*s_Omega*tmp54*tmp55 + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1c_p*c*s_Omega*tmp54*tmp55 + (1.0/4.0)*N_b*a_0*beta_0_p*beta_1s*c*s_Omega*tmp54*tmp55 + (1.0/6.0)*N_b*a_0*beta_0_p*c*lambda_1c*s_Omega*tmp54*tmp55 + (7.0/32.0)*N_b*a_0*beta_1c*beta_1c_p*c*mu_x*s_Omega*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*mu_x*s_Omega*tmp54*tmp55 + (7.0/32.0)*N_b*a_0*beta_1c*c*lambda_1c*mu_x*s_Omega*tmp54*tmp55 + (1.0/32.0)*N_b*a_0*beta_1c*c*mu_y*p*s_Omega*tmp54*tmp55*tmp82*tmp83 + (1.0/4.0)*N_b*a_0*beta_1c_p*c*lambda_0*s_Omega*tmp54*tmp55 + (5.0/32.0)*N_b*a_0*beta_1s*beta_1s_p*c*mu_x*s_Omega*tmp54*tmp55 + (3.0/8.0)*N_b*a_0*beta_1s*c*lambda_0*s_Omega*tmp54*tmp55 + (5.0/32.0)*N_b*a_0*beta_1s*c*lambda_1s*mu_x*s_Omega*tmp54*tmp55 + (1.0/32.0)*N_b*a_0*beta_1s*c*mu_y*q_bar_h*tmp54*tmp55 + (1.0/4.0)*N_b*a_0*c*lambda_0*lambda_1c*s_Omega*tmp54*tmp55 + (1.0/32.0)*N_b*a_0*c*mu_x*p*theta_1c*tmp54*tmp55*tmp82*tmp83 + (1.0/32.0)*N_b*a_0*c*mu_x*q_bar_h*s_Omega*theta_1s*tmp54*tmp55 + (1.0/4.0)*N_b*a_0*c*mu_y*mu_z*theta_0*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*mu_y*mu_z*theta_tw*tmp54*tmp55 + (1.0/32.0)*N_b*a_0*c*mu_y*p*s_Omega*theta_1s*tmp54*tmp55*tmp82*tmp83 + (3.0/32.0)*N_b*a_0*c*mu_y*q_bar_h*theta_1c*tmp54*tmp55 + (1.0/4.0)*N_b*a_0*c*mu_z*q_bar_h*s_Omega*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*mu_z*s_Omega*theta_1c*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*c*q_bar_h*s_Omega*theta_0*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*c*q_bar_h*s_Omega*theta_tw*tmp54*tmp55 - beta_0*tmp107*tmp179*tmp71 - beta_1c_p*tmp147*tmp68 - beta_1c_p*tmp165 - beta_1c_p*tmp167 - beta_1c_p*tmp180 - beta_1s_p*tmp174 - beta_1s_p*tmp181 - lambda_0*theta_tw*tmp101 - lambda_1c*tmp147*tmp68 - lambda_1c*tmp165 - lambda_1c*tmp167 - lambda_1c*tmp180 - lambda_1s*tmp174 - lambda_1s*tmp181 - 5.0/32.0*mu_x*tmp162 - mu_y*theta_0*tmp108 - mu_y*theta_1c*tmp173 - mu_y*tmp105 - mu_y*tmp137 - 3.0/8.0*mu_z*tmp159 - 7.0/32.0*q_bar_h*tmp161 - s_Omega*theta_1c*tmp123 - s_Omega*theta_1s*tmp118 - s_Omega*tmp117*tmp171 - 3.0/8.0*theta_0*tmp182*tmp74 - theta_1c*tmp112*tmp74 - theta_1c*tmp157*tmp76 - theta_tw*tmp107*tmp178 - tmp101*tmp121 - tmp101*tmp136 - tmp101*tmp170 - tmp104*tmp157*tmp93 - tmp113*tmp80 - tmp116*tmp89 - tmp118*tmp84 - tmp127*tmp177 - tmp128*tmp177 - tmp129*tmp80 - tmp131*tmp163 - tmp139*tmp169 - tmp141*tmp169 - tmp145*tmp178 - tmp153*tmp175 - tmp153*tmp176 - tmp156*tmp175 - tmp156*tmp176 - tmp159*tmp72 - tmp164*tmp71 - tmp166*tmp71 - tmp166
    C_Q = (1.0/6.0)*N_b*a_0*beta_0*beta_1s_p*c*mu_y*s_Omega*tmp54*tmp55 + (1.0/6.0)*N_b*a_0*beta_0*c*lambda_1s*mu_y*s_Omega*tmp54*tmp55 + (1.0/6.0)*N_b*a_0*beta_0*c*mu_x*q_bar_h*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*beta_0*c*mu_x*theta_1c*tmp54*tmp55 + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1s*c*mu_y*s_Omega*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_x*theta_1s*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*beta_0_p*c*mu_y*s_Omega*theta_1c*tmp54*tmp55 + (1.0/3.0)*N_b*a_0*beta_0_p*c*mu_z*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*beta_0_p*c*theta_0*tmp54*tmp55 + (1.0/10.0)*N_b*a_0*beta_0_p*c*theta_tw*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*mu_x*mu_y*s_Omega*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s_p*c*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*beta_1c*c*lambda_1s*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*beta_1c*c*mu_x*mu_y*s_Omega*theta_1c*tmp54*tmp55 + (1.0/4.0)*N_b*a_0*beta_1c*c*mu_x*mu_z*tmp54*tmp55 + (1.0/32.0)*N_b*a_0*beta_1c*c*theta_1s*tmp54*tmp55*tmp71 + (1.0/12.0)*N_b*a_0*beta_1c_p*c*mu_y*s_Omega*theta_0*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*mu_y*s_Omega*theta_tw*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*beta_1c_p*c*q_bar_h*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*theta_1c*tmp54*tmp55 + (1.0/4.0)*N_b*a_0*beta_1s*c*lambda_0*mu_y*s_Omega*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*beta_1s*c*q_bar_h*tmp54*tmp55 + (1.0/32.0)*N_b*a_0*beta_1s*c*theta_1c*tmp54*tmp55*tmp71 + (1.0/16.0)*N_b*a_0*beta_1s*c*theta_1c*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*beta_1s_p*c*mu_x*theta_0*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*mu_x*theta_tw*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*beta_1s_p*c*p*s_Omega*tmp54*tmp55*tmp82*tmp83 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*theta_1s*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_x*theta_1s*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_y*s_Omega*theta_1c*tmp54*tmp55 + (1.0/2.0)*N_b*a_0*c*lambda_0*mu_z*tmp54*tmp55 + (1.0/6.0)*N_b*a_0*c*lambda_0*theta_0*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*lambda_0*theta_tw*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*theta_0*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*theta_tw*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*lambda_1c*q_bar_h*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*c*lambda_1c*theta_1c*tmp54*tmp55 + (1.0/12.0)*N_b*a_0*c*lambda_1s*mu_x*theta_0*tmp54*tmp55 + (1.0/16.0)*N_b*a_0*c*lambda_1s*mu_x*theta_tw*tmp54*tmp55 + (1.0/8.0)*N_b*a_0*c*lambda_1s*p*s_Omega*tmp54*tmp55*tmp82*tmp83 + (1.0/16.0)*N_b*a_0*c*lambda_1s*theta_1s*tmp54*tmp55 + (1.0/8.0)*N_b*c*delta*tmp54*tmp55*tmp71 + (1.0/8.0)*N_b*c*delta*tmp54*tmp55*tmp85 + (1.0/8.0)*N_b*c*delta*tmp54*tmp55 - beta_0*tmp186*tmp95 - (beta_0_p*beta_0_p)*tmp76 - (beta_1c_p*beta_1c_p)*tmp68 - beta_1c_p*lambda_1c*tmp76 - beta_1c_p*tmp172*tmp75 - beta_1c_p*tmp187 - (beta_1s_p*beta_1s_p)*tmp68 - beta_1s_p*lambda_1s*tmp76 - (lambda_0*lambda_0)*tmp107 - lambda_0*mu_x*tmp119 - 1.0/3.0*lambda_0*tmp109 - (lambda_1c*lambda_1c)*tmp68 - lambda_1c*tmp173 - lambda_1c*tmp187 - (lambda_1s*lambda_1s)*tmp68 - mu_x*tmp115 - mu_x*tmp168 - mu_x*tmp171*tmp88 - mu_y*mu_z*tmp163 - (mu_z*mu_z)*tmp107 - mu_z*theta_tw*tmp76 - (q_bar_h*q_bar_h)*tmp68 - s_Omega*tmp112*tmp84 - 1.0/12.0*theta_0*tmp100*tmp117 - theta_1c*tmp103 - theta_1c*tmp94 - theta_1c*tmp96 - theta_1s*tmp149*tmp66*tmp80 - theta_1s*tmp67 - theta_1s*tmp86*tmp88 - theta_tw*tmp100*tmp94 - tmp122*tmp68 - tmp124*tmp74*tmp84 - tmp144*tmp72 - 1.0/6.0*tmp158*tmp84 - tmp170*tmp68 - tmp179*tmp62 - tmp183*tmp71 - tmp183*tmp85 - tmp184*tmp86 - tmp184*tmp92 - tmp185*tmp98 - tmp185*tmp99 - 1.0/6.0*tmp56*tmp89 - tmp70*tmp84 - (p*p)*tmp68*(tmp83*tmp83)/(Omega*Omega)
    L_h = -tmp149*tmp188
    M_h = -tmp188*tmp63
    C_QT = (1.0/12.0)*N_bT*a_0T*beta_0T*beta_1sT*c_T*mu_yT*s_Omega*tmp189*tmp204*tmp54 + (1.0/6.0)*N_bT*a_0T*beta_0T*c_T*mu_zT*tmp189*tmp204*tmp54 + (1.0/8.0)*N_bT*a_0T*beta_1cT*beta_1sT*c_T*mu_xT*mu_yT*s_Omega*tmp189*tmp54 + (1.0/16.0)*N_bT*a_0T*beta_1cT*beta_1sT*c_T*tmp189*tmp191*tmp204*tmp54 + (1.0/4.0)*N_bT*a_0T*beta_1cT*c_T*mu_xT*mu_zT*tmp189*tmp54 + (1.0/8.0)*N_bT*a_0T*beta_1cT*c_T*mu_yT*mu_zT*s_Omega*tmp189*tmp204*tmp54 + (1.0/4.0)*N_bT*a_0T*beta_1sT*c_T*lambda_0T*mu_yT*s_Omega*tmp189*tmp54 + (1.0/8.0)*N_bT*a_0T*beta_1sT*c_T*mu_xT*mu_zT*tmp189*tmp204*tmp54 + (1.0/2.0)*N_bT*a_0T*c_T*lambda_0T*mu_zT*tmp189*tmp54 + (1.0/6.0)*N_bT*a_0T*c_T*lambda_0T*theta_0T*tmp189*tmp54 + (1.0/16.0)*N_bT*a_0T*c_T*mu_xT*mu_yT*s_Omega*tmp189*tmp198*tmp204*tmp54 + (1.0/8.0)*N_bT*c_T*delta_T*tmp189*tmp190*tmp54 + (1.0/8.0)*N_bT*c_T*delta_T*tmp189*tmp191*tmp54 + (1.0/8.0)*N_bT*c_T*delta_T*tmp189*tmp54 - 1.0/12.0*beta_0T*beta_1cT*tmp199*tmp211 - beta_1cT*tmp190*tmp196*tmp210 - beta_1cT*tmp194*tmp205 - beta_1sT*mu_xT*tmp207 - beta_1sT*mu_zT*tmp194*tmp208 - (lambda_0T*lambda_0T)*tmp194 - lambda_0T*tmp199*tmp204*tmp206 - lambda_0T*tmp200*tmp204*tmp209 - (mu_zT*mu_zT)*tmp194 - 1.0/6.0*mu_zT*theta_0T*tmp199 - tmp190*tmp195*tmp203 - tmp190*tmp198*tmp202 - tmp190*tmp201 - tmp191*tmp195*tmp202 - tmp191*tmp198*tmp203 - tmp191*tmp201 - tmp196*tmp198 - tmp197*tmp208*tmp211 - tmp197 - tmp200*tmp205*tmp210 - tmp207*tmp209
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    ) = _stage_Q_R(
        params, C_Q, C_QT, L_h, M_h, Omega, rho,
    )
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    ) = _stage_X_fuselage(
        params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF,
        w, w_wbE, w_wbF,
    )
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    ) = _stage_C_11(
        Phi, Psi, Theta,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: Phi_fb, Theta_fb
    (
        Phi_fb, Theta_fb,
    ) = _stage_Phi_fb(
        Phi, Theta,
    )
    # --- stage: X, Y, Z, L, M, N
    tmp212 = math.cos(gamma_s)
    tmp213 = 1.0/(math.pi)
    tmp214 = 1.0/(R)
    tmp215 = (R*R*R*R)
    tmp216 = (Omega*Omega)
    tmp217 = math.pi*rho*tmp216
    tmp218 = tmp215*tmp217
    tmp219 = tmp218*(-C_T*beta_1c + (1.0/4.0)*N_b*c*delta*mu_x*tmp213*tmp214)
    tmp220 = tmp212*tmp219
    tmp221 = math.sin(gamma_s)
    tmp222 = q*z_c1 - r*y_c1 + u
    tmp223 = -p*z_c1 + r*x_c1 + v
    tmp224 = p*y_c1 - q*x_c1 + w
    tmp225 = C_11*tmp222 + C_21*tmp223 + C_31*tmp224
    tmp226 = (V_c*V_c)
    tmp227 = C_12*tmp222 + C_22*tmp223 + C_32*tmp224
    tmp228 = F_n1*mu_c1/math.sqrt((tmp225*tmp225) + tmp226 + (tmp227*tmp227))
    tmp229 = tmp225*tmp228
    tmp230 = tmp227*tmp228
    tmp231 = C_11*tmp229 + C_12*tmp230 + C_13*F_n1
    tmp232 = q*z_c2 - r*y_c2 + u
    tmp233 = -p*z_c2 + r*x_c2 + v
    tmp234 = p*y_c2 - q*x_c2 + w
    tmp235 = C_11*tmp232 + C_21*tmp233 + C_31*tmp234
    tmp236 = C_12*tmp232 + C_22*tmp233 + C_32*tmp234
    tmp237 = F_n2*mu_c2/math.sqrt(tmp226 + (tmp235*tmp235) + (tmp236*tmp236))
    tmp238 = tmp235*tmp237
    tmp239 = tmp236*tmp237
    tmp240 = C_11*tmp238 + C_12*tmp239 + C_13*F_n2
    tmp241 = q*z_c3 - r*y_c3 + u
    tmp242 = -p*z_c3 + r*x_c3 + v
    tmp243 = p*y_c3 - q*x_c3 + w
    tmp244 = C_11*tmp241 + C_21*tmp242 + C_31*tmp243
    tmp245 = C_12*tmp241 + C_22*tmp242 + C_32*tmp243
    tmp246 = F_n3*mu_c3/math.sqrt(tmp226 + (tmp244*tmp244) + (tmp245*tmp245))
    tmp247 = tmp244*tmp246
    tmp248 = tmp245*tmp246
    tmp249 = C_11*tmp247 + C_12*tmp248 + C_13*F_n3
    tmp250 = q*z_c4 - r*y_c4 + u
    tmp251 = -p*z_c4 + r*x_c4 + v
    tmp252 = p*y_c4 - q*x_c4 + w
    tmp253 = C_11*tmp250 + C_21*tmp251 + C_31*tmp252
    tmp254 = C_12*tmp250 + C_22*tmp251 + C_32*tmp252
    tmp255 = F_n4*mu_c4/math.sqrt(tmp226 + (tmp253*tmp253) + (tmp254*tmp254))
    tmp256 = tmp253*tmp255
    tmp257 = tmp254*tmp255
    tmp258 = C_11*tmp256 + C_12*tmp257 + C_13*F_n4
    tmp259 = -C_T*beta_1s*s_Omega - 1.0/4.0*N_b*c*delta*mu_y*tmp213*tmp214
    tmp260 = (R_T*R_T*R_T*R_T)
    tmp261 = (g_T*g_T)
    tmp262 = 1.0 - k_fin
    tmp263 = C_21*tmp229 + C_22*tmp230 + C_23*F_n1
    tmp264 = C_21*tmp238 + C_22*tmp239 + C_23*F_n2
    tmp265 = C_21*tmp247 + C_22*tmp248 + C_23*F_n3
    tmp266 = C_21*tmp256 + C_22*tmp257 + C_23*F_n4
    tmp267 = C_T*tmp218
    tmp268 = tmp212*tmp267 + tmp219*tmp221
    tmp269 = C_31*tmp229 + C_32*tmp230 + C_33*F_n1
    tmp270 = C_31*tmp238 + C_32*tmp239 + C_33*F_n2
    tmp271 = C_31*tmp247 + C_32*tmp248 + C_33*F_n3
    tmp272 = C_31*tmp256 + C_32*tmp257 + C_33*F_n4
    tmp273 = -tmp269
    tmp274 = -tmp270
    tmp275 = -tmp271
    tmp276 = -tmp272
    tmp277 = -tmp263
    tmp278 = -tmp264
    tmp279 = -tmp265
    tmp280 = -tmp266
    tmp281 = s_Omega*(-Q_T*g_T + Q_e)
    tmp282 = tmp218*tmp259
    tmp283 = C_TT*eta_T*tmp217*tmp260*tmp261*tmp262
    tmp284 = -tmp231
    tmp285 = -tmp240
    tmp286 = -tmp249
    tmp287 = -tmp258
    X = math.pi*C_T*rho*tmp215*tmp216*tmp221 + X_fin + X_fuselage + X_tailplane - tmp220 - tmp231 - tmp240 - tmp249 - tmp258
    Y = math.pi*C_TT*eta_T*rho*tmp216*tmp260*tmp261*tmp262 + Y_fin + Y_fuselage + Y_tailplane + math.pi*rho*tmp215*tmp216*tmp259 - tmp263 - tmp264 - tmp265 - tmp266
    Z = Z_fin + Z_fuselage + Z_tailplane - tmp268 - tmp269 - tmp270 - tmp271 - tmp272
    L = L_fin + L_fuselage + L_h + L_tailplane + h_R*tmp282 + h_T*tmp283 - tmp221*tmp281 + tmp273*y_c1 + tmp274*y_c2 + tmp275*y_c3 + tmp276*y_c4 - tmp277*z_c1 - tmp278*z_c2 - tmp279*z_c3 - tmp280*z_c4
    M = M_fin + M_fuselage + M_h + M_tailplane - h_R*(-tmp220 + tmp221*tmp267) - tmp268*x_cg - tmp273*x_c1 - tmp274*x_c2 - tmp275*x_c3 - tmp276*x_c4 + tmp284*z_c1 + tmp285*z_c2 + tmp286*z_c3 + tmp287*z_c4
    N = N_fin + N_fuselage + N_tailplane - l_T*tmp283 + tmp212*tmp281 + tmp277*x_c1 + tmp278*x_c2 + tmp279*x_c3 + tmp280*x_c4 - tmp282*x_cg - tmp284*y_c1 - tmp285*y_c2 - tmp286*y_c3 - tmp287*y_c4
    # --- stage: u_dot, v_dot, w_dot, p_dot, q_dot, r_dot
    (
        u_dot, v_dot, w_dot, p_dot, q_dot, r_dot,
    ) = _stage_u_dot(
        params, L, M, N, Phi, Theta, X, Y, Z, p, q, r, u, v, w,
    )
    # --- outputs
    tmp288 = math.tan(Theta)
    tmp289 = math.sin(Phi)
    tmp290 = q*tmp289
    tmp291 = math.cos(Phi)
    tmp292 = r*tmp291
    tmp293 = math.cos(Theta)
    tmp294 = 1.0/(tmp293)
    tmp295 = math.sin(Psi)
    tmp296 = math.sin(Theta)
    tmp297 = math.cos(Psi)
    tmp298 = tmp289*tmp297
    tmp299 = tmp289*tmp295
    tmp300 = tmp291*tmp297
    tmp301 = tmp293*u
    tmp302 = (lambda_0*lambda_0)
    tmp303 = (mu_x*mu_x)
    tmp304 = (mu_y*mu_y)
    tmp305 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp306 = tmp303 + tmp304
    tmp307 = tmp306/tmp305
    tmp308 = 1.0 - ((0.0) if (tmp307 <= 0.0) else (1.0) if (tmp307 >= 9.0/16.0) else ((256.0/27.0)*(tmp306*tmp306)/(tmp305*tmp305) - 8192.0/729.0*(tmp306*tmp306*tmp306)/(tmp305*tmp305*tmp305)))
    tmp309 = lambda_0*mu_z/(tmp302 + 1.0/1000000000000000000000000.0)
    tmp310 = 2.0*tmp309 - 3.0
    tmp311 = (tmp309 <= 3.0/20.0)
    tmp312 = (tmp309 >= 7.0/20.0)
    tmp313 = 5.0*tmp309 - 3.0/4.0
    tmp314 = -2.0*(tmp313*tmp313*tmp313) + 3.0*(tmp313*tmp313)
    tmp315 = ((lambda_0 - mu_z)*(lambda_0 - mu_z)) + 1.0/1000000000000000000000000.0
    tmp316 = tmp302*(tmp308*tmp308)*((1.0 - ((0.0) if (tmp309 <= 3.0/2.0) else (1.0) if (tmp309 >= 2.0) else (-2.0*(tmp310*tmp310*tmp310) + 3.0*(tmp310*tmp310))))*(1.0 - ((0.0) if (tmp309 <= 3.0/2.0) else (1.0) if (tmp309 >= 2.0) else (-2.0*(tmp310*tmp310*tmp310) + 3.0*(tmp310*tmp310)))))*((0.0) if tmp311 else (1.0) if tmp312 else ((tmp314*tmp314))) + tmp315
    tmp317 = math.sqrt(tmp316)
    tmp318 = math.sqrt(tmp306 + tmp316)
    tmp319 = tmp317 + tmp318
    tmp320 = 1.0/(tmp319*tmp319)
    tmp321 = tmp303*tmp320
    tmp322 = tmp304*tmp320
    tmp323 = tmp321 + tmp322
    tmp324 = 3.0*tmp322
    tmp325 = 1.0/((3.0*tmp321 + tmp324 - 4.0))
    tmp326 = tmp309 - 2.0
    tmp327 = tmp308*(1.0 - ((0.0) if (tmp309 <= 2.0) else (1.0) if (tmp309 >= 3.0) else (-2.0*(tmp326*tmp326*tmp326) + 3.0*(tmp326*tmp326))))*((0.0) if tmp311 else (1.0) if tmp312 else (tmp314))
    tmp328 = ((2.0*((tmp309 - 1.0)*(tmp309 - 1.0))) if (tmp309 < 1.0) else (0.0))
    tmp329 = ((3.0*tmp309 + 1.0)*(3.0*tmp309 + 1.0))
    tmp330 = (1.0/2.0)*tmp327*((1.0/2.0)*tmp328 + (1.0/49.0)*tmp329 + (1.0/2.0)*math.sqrt(((tmp328 - 2.0/49.0*tmp329)*(tmp328 - 2.0/49.0*tmp329)) + 1.0/2500.0))*abs(lambda_0) + (1.0 - tmp327)*math.sqrt(tmp306 + tmp315)
    tmp331 = tmp325*tmp330
    tmp332 = 1.0/(tmp319)
    tmp333 = 2.0*tmp332
    tmp334 = mu_y*s_Omega
    tmp335 = lambda_1s*tmp334
    tmp336 = math.pi*Omega
    tmp337 = (3.0/8.0)*tmp336
    tmp338 = tmp325*(lambda_0*tmp317/tmp318 + tmp318)
    tmp339 = tmp338/(tmp323 + 1.0)
    tmp340 = (1.0/2.0)*tmp339
    tmp341 = lambda_0*tmp333*tmp338
    tmp342 = (7.0/2.0)*tmp320*tmp339
    tmp343 = (45.0/16.0)*tmp336
    tmp344 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp345 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp346 = tmp344/tmp345
    tmp347 = lambda_0T*mu_zT/((lambda_0T*lambda_0T) + 1.0/1000000000000000000000000.0)
    tmp348 = tmp347 - 2.0
    tmp349 = 5.0*tmp347 - 3.0/4.0
    tmp350 = (1.0 - ((0.0) if (tmp346 <= 0.0) else (1.0) if (tmp346 >= 9.0/16.0) else (-8192.0/729.0*(tmp344*tmp344*tmp344)/(tmp345*tmp345*tmp345) + (256.0/27.0)*(tmp344*tmp344)/(tmp345*tmp345))))*(1.0 - ((0.0) if (tmp347 <= 2.0) else (1.0) if (tmp347 >= 3.0) else (-2.0*(tmp348*tmp348*tmp348) + 3.0*(tmp348*tmp348))))*((0.0) if (tmp347 <= 3.0/20.0) else (1.0) if (tmp347 >= 7.0/20.0) else (-2.0*(tmp349*tmp349*tmp349) + 3.0*(tmp349*tmp349)))
    tmp351 = ((2.0*((tmp347 - 1.0)*(tmp347 - 1.0))) if (tmp347 < 1.0) else (0.0))
    tmp352 = ((3.0*tmp347 + 1.0)*(3.0*tmp347 + 1.0))
    tmp353 = -Omega + Omega_0
    tmp354 = 1.0/(tau_act)
    x_dot[0] = u_dot  # u_dot
    x_dot[1] = v_dot  # v_dot
    x_dot[2] = w_dot  # w_dot
    x_dot[3] = p_dot  # p_dot
    x_dot[4] = q_dot  # q_dot
    x_dot[5] = r_dot  # r_dot
    x_dot[6] = p + tmp288*tmp290 + tmp288*tmp292  # Phi_dot
    x_dot[7] = q*tmp291 - r*tmp289  # Theta_dot
    x_dot[8] = tmp290*tmp294 + tmp292*tmp294  # Psi_dot
    x_dot[9] = tmp297*tmp301 + v*(-tmp291*tmp295 + tmp296*tmp298) + w*(tmp296*tmp300 + tmp299)  # x_E_dot
    x_dot[10] = tmp295*tmp301 + v*(tmp296*tmp299 + tmp300) + w*(tmp291*tmp295*tmp296 - tmp298)  # y_E_dot
    x_dot[11] = tmp289*tmp293*v + tmp291*tmp293*w - tmp296*u  # z_E_dot
    x_dot[12] = tmp337*(-C_T*(R_over_h*R_over_h)*tmp302/(16.0*tmp302 + 16.0*tmp303 + 16.0*tmp304 + 1.0/62500000000000000000000.0) + C_T - 8.0*lambda_0*tmp331*(tmp323 - 1.0) + 2.0*lambda_1c*mu_x*tmp325*tmp330*tmp332 - tmp331*tmp333*tmp335)  # lambda_0_dot
    x_dot[13] = -tmp343*(lambda_1c*mu_x*tmp334*tmp342 + lambda_1s*tmp340*(3.0*tmp303*tmp320 - 4.0*tmp322 - 4.0) - tmp334*tmp341)  # lambda_1s_dot
    x_dot[14] = -tmp343*(-lambda_1c*tmp340*(4.0*tmp321 - tmp324 + 4.0) + mu_x*tmp335*tmp342 + mu_x*tmp341)  # lambda_1c_dot
    x_dot[15] = g_T*tmp337*(C_TT - lambda_0T*(tmp350*((1.0/2.0)*tmp351 + (1.0/49.0)*tmp352 + (1.0/2.0)*math.sqrt(((tmp351 - 2.0/49.0*tmp352)*(tmp351 - 2.0/49.0*tmp352)) + 1.0/2500.0))*abs(lambda_0T) + 2.0*(1.0 - tmp350)*math.sqrt(tmp344 + ((lambda_0T - mu_zT)*(lambda_0T - mu_zT)) + 1.0/1000000000000000000000000.0)))  # lambda_0T_dot
    x_dot[16] = (-Q_R - Q_T*g_T + Q_e)/I_R  # Omega_dot
    x_dot[17] = (-Q_e + eta_e*(I_R*(omega_gov*omega_gov)*x_gov + 2.0*I_R*omega_gov*tmp353*zeta_gov))/tau_e  # Q_e_dot
    x_dot[18] = tmp353  # x_gov_dot
    x_dot[19] = tmp354*(-theta_0 + theta_0_d)  # theta_0_dot
    x_dot[20] = tmp354*(-K_q_sas*q - K_theta_sas*(Theta_fb - Theta_sas) - theta_1s + theta_1s_d)  # theta_1s_dot
    x_dot[21] = tmp354*(s_Omega*(K_p_sas*p + K_phi_sas*(Phi_fb - Phi_sas)) - theta_1c + theta_1c_d)  # theta_1c_dot
    x_dot[22] = tmp354*(K_r_sas*r - theta_0T + theta_0T_d)  # theta_0T_dot


@njit(cache=True, fastmath=True)
def aircraft_rhs_lag(state, demand, params, x_dot):
    """State derivative of the whole Level 1 aircraft: dynamic flap and lag, governed rotor speed (the shaft driven through the lag restraints).

    Reference: Padfield Sec. 3.3 (assembled from Secs. 3.2.1-3.2.5 and 3A)

    Args:
        state: (35,) float64; aircraft state (layouts.AIRCRAFT_STATE_LAG). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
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
            [29] zeta_0 [rad]: main-rotor multiblade collective lag
            [30] zeta_1c [rad]: cos(psi) lag, hub axes
            [31] zeta_1s [rad]: sin(psi) lag, hub axes
            [32] zeta_0_dot [rad/s]: d zeta_0 / dt
            [33] zeta_1c_dot [rad/s]: d zeta_1c / dt
            [34] zeta_1s_dot [rad/s]: d zeta_1s / dt
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [8] Omega_0 [rad/s]: nominal (governed) main-rotor speed
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [111] K_zeta [N*m/rad]: centre-spring lag stiffness per blade
            [112] C_zeta [N*m*s/rad]: viscous lag damper per blade, about the shaft
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [125] I_R [kg*m^2]: rotors, transmission and engine about the shaft
            [126] tau_e [s]: lag of engine torque behind its demand
            [127] omega_gov [rad/s]: natural frequency of the speed loop
            [128] zeta_gov [1]: damping ratio of the speed loop
            [130] tau_act [s]: first-order blade-pitch actuator lag
            [131] K_p_sas [s]: lateral cyclic per roll rate (0: off)
            [132] K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
            [133] K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
            [134] K_theta_sas [1]: longitudinal cyclic per pitch error
            [135] K_phi_sas [1]: lateral cyclic per roll error
            [136] Theta_sas [rad]: pitch attitude the feedback holds
            [137] Phi_sas [rad]: roll attitude the feedback holds
            [146] eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        x_dot: (35,) float64, written: d x / dt, layouts.AIRCRAFT_STATE_LAG

    Operations after cse: 4959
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
    zeta_0 = state[29]  # collective_lag [rad]
    zeta_1c = state[30]  # longitudinal_lag [rad]
    zeta_1s = state[31]  # lateral_lag [rad]
    zeta_0_dot = state[32]  # collective_lag_rate [rad/s]
    zeta_1c_dot = state[33]  # longitudinal_lag_rate [rad/s]
    zeta_1s_dot = state[34]  # lateral_lag_rate [rad/s]
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    R = params[7]  # rotor_radius [m]
    Omega_0 = params[8]  # nominal_rotor_speed [rad/s]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    K_zeta = params[111]  # lag_stiffness [N*m/rad]
    C_zeta = params[112]  # lag_damping [N*m*s/rad]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    I_R = params[125]  # drivetrain_inertia [kg*m^2]
    tau_e = params[126]  # engine_time_constant [s]
    omega_gov = params[127]  # governor_bandwidth [rad/s]
    zeta_gov = params[128]  # governor_damping_ratio [1]
    tau_act = params[130]  # actuator_time_constant [s]
    K_p_sas = params[131]  # roll_rate_feedback [s]
    K_q_sas = params[132]  # pitch_rate_feedback [s]
    K_r_sas = params[133]  # yaw_rate_feedback [s]
    K_theta_sas = params[134]  # pitch_attitude_feedback [1]
    K_phi_sas = params[135]  # roll_attitude_feedback [1]
    Theta_sas = params[136]  # pitch_attitude_datum [rad]
    Phi_sas = params[137]  # roll_attitude_datum [rad]
    eta_e = params[146]  # engine_power_fraction [1]
    # --- stage: zeta_0_p, zeta_1c_p, zeta_1s_p
    tmp0 = 1.0/(Omega)
    zeta_0_p = tmp0*zeta_0_dot
    zeta_1c_p = tmp0*zeta_1c_dot
    zeta_1s_p = tmp0*zeta_1s_dot
    # --- stage: Q_zeta
    Q_zeta = C_zeta*N_b*Omega*zeta_0_p + K_zeta*N_b*zeta_0
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho(
        params, Omega, Phi, Theta, beta_0_dot, beta_1c_dot, beta_1s_dot, p, q, r, u, u_wbH, u_wbT,
        v, v_wbH, v_wbT, w, w_wbH, w_wbT, z_E,
    )
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    (
        C_T, C_TT,
    ) = _stage_C_T(
        params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
        lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
        theta_0T, theta_1c, theta_1s,
    )
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    ) = _stage_C_L_aero(
        params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT,
        beta_1s_p, delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y,
        mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
    )
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    ) = _stage_Q_R(
        params, C_Q, C_QT, L_h, M_h, Omega, rho,
    )
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    ) = _stage_X_fuselage(
        params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF,
        w, w_wbE, w_wbF,
    )
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    ) = _stage_C_11(
        Phi, Psi, Theta,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: Phi_fb, Theta_fb
    (
        Phi_fb, Theta_fb,
    ) = _stage_Phi_fb(
        Phi, Theta,
    )
    # --- stage: X, Y, Z, L, M, N
    (
        X, Y, Z, L, M, N,
    ) = _stage_X(
        params, C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, C_H, C_T, C_TT, C_Y, F_n1,
        F_n2, F_n3, F_n4, L_fin, L_fuselage, L_hb, L_tailplane, M_fin, M_fuselage, M_hb,
        M_tailplane, N_fin, N_fuselage, N_hb, N_tailplane, Omega, Q_T, Q_e, X_fin, X_fuselage,
        X_tailplane, Y_fin, Y_fuselage, Y_tailplane, Z_fin, Z_fuselage, Z_tailplane, p, q, r, rho,
        u, v, w,
    )
    # --- stage: u_dot, v_dot, w_dot, p_dot, q_dot, r_dot
    (
        u_dot, v_dot, w_dot, p_dot, q_dot, r_dot,
    ) = _stage_u_dot(
        params, L, M, N, Phi, Theta, X, Y, Z, p, q, r, u, v, w,
    )
    # --- stage: p_bar_h_p, q_bar_h_p, r_bar_h_p, Omega_dot
    tmp1 = 1.0/(Omega*Omega)
    tmp2 = math.cos(gamma_s)
    tmp3 = math.sin(gamma_s)
    p_bar_h_p = tmp1*(p_dot*tmp2 + r_dot*tmp3)
    q_bar_h_p = q_dot*tmp1
    r_bar_h_p = tmp1*(-p_dot*tmp3 + r_dot*tmp2)
    Omega_dot = (-Q_T*g_T + Q_e - Q_zeta)/(I_R - I_beta*N_b)
    # --- stage: Omega_p
    Omega_p = Omega_dot/(Omega*Omega)
    # --- outputs
    tmp4 = math.tan(Theta)
    tmp5 = math.sin(Phi)
    tmp6 = q*tmp5
    tmp7 = math.cos(Phi)
    tmp8 = r*tmp7
    tmp9 = math.cos(Theta)
    tmp10 = 1.0/(tmp9)
    tmp11 = math.sin(Psi)
    tmp12 = math.sin(Theta)
    tmp13 = math.cos(Psi)
    tmp14 = tmp13*tmp5
    tmp15 = tmp11*tmp5
    tmp16 = tmp13*tmp7
    tmp17 = tmp9*u
    tmp18 = (Omega*Omega)
    tmp19 = 1.0/(I_beta)
    tmp20 = 1.0/(tmp18)
    tmp21 = tmp19*tmp20
    tmp22 = K_beta*tmp21
    tmp23 = (R*R*R*R)
    tmp24 = c*rho*tmp19*tmp23
    tmp25 = a_0*tmp24
    tmp26 = (1.0/6.0)*tmp25
    tmp27 = lambda_0*tmp26
    tmp28 = (1.0/8.0)*a_0*tmp24
    tmp29 = beta_0_p*tmp28
    tmp30 = mu_z*tmp26
    tmp31 = theta_0*tmp28
    tmp32 = theta_tw*tmp25
    tmp33 = (1.0/10.0)*tmp32
    tmp34 = beta_1s_p*tmp25
    tmp35 = (1.0/12.0)*mu_x
    tmp36 = tmp34*tmp35
    tmp37 = lambda_1s*tmp25
    tmp38 = tmp35*tmp37
    tmp39 = mu_x*tmp26
    tmp40 = (mu_x*mu_x)
    tmp41 = (mu_y*mu_y)
    tmp42 = (1.0/12.0)*tmp32
    tmp43 = (1.0/12.0)*tmp25
    tmp44 = mu_y*s_Omega
    tmp45 = beta_1c_p*tmp43*tmp44
    tmp46 = tmp43*tmp44
    tmp47 = lambda_1c*tmp46
    tmp48 = tmp26*tmp44
    tmp49 = p_bar_h*s_Omega
    tmp50 = tmp25*tmp35
    tmp51 = q_bar_h*tmp46
    tmp52 = 2.0*beta_1s_p
    tmp53 = mu_x*tmp44
    tmp54 = tmp28*tmp53
    tmp55 = (1.0/16.0)*tmp25
    tmp56 = tmp41*tmp55
    tmp57 = tmp40*tmp55
    tmp58 = 2.0*tmp49
    tmp59 = beta_1c_p*tmp28
    tmp60 = lambda_1c*tmp28
    tmp61 = q_bar_h*tmp28
    tmp62 = theta_1c*tmp28
    tmp63 = beta_0*tmp39
    tmp64 = (3.0/16.0)*tmp25
    tmp65 = theta_1c*tmp41
    tmp66 = (1.0/4.0)*tmp25
    tmp67 = lambda_0*tmp44
    tmp68 = tmp66*tmp67
    tmp69 = beta_0_p*tmp48
    tmp70 = theta_0*tmp25
    tmp71 = (1.0/3.0)*tmp44
    tmp72 = mu_z*tmp66
    tmp73 = tmp44*tmp72
    tmp74 = (1.0/4.0)*tmp32
    tmp75 = theta_1s*tmp28
    tmp76 = tmp53*tmp75
    tmp77 = 2.0*q_bar_h
    tmp78 = 2.0*beta_1c_p
    tmp79 = p_bar_h_p*s_Omega
    tmp80 = beta_1s_p*tmp28
    tmp81 = lambda_0*mu_x
    tmp82 = tmp66*tmp81
    tmp83 = beta_0_p*tmp39
    tmp84 = (1.0/3.0)*mu_x
    tmp85 = mu_x*tmp72
    tmp86 = tmp28*tmp49
    tmp87 = theta_1s*tmp56
    tmp88 = beta_0*tmp48
    tmp89 = tmp53*tmp62
    tmp90 = (lambda_0*lambda_0)
    tmp91 = (mu_z*mu_z)
    tmp92 = tmp91 + 1.0/1000000000000000000000000.0
    tmp93 = tmp40 + tmp41
    tmp94 = tmp93/tmp92
    tmp95 = 1.0 - ((0.0) if (tmp94 <= 0.0) else (1.0) if (tmp94 >= 9.0/16.0) else ((256.0/27.0)*(tmp93*tmp93)/(tmp92*tmp92) - 8192.0/729.0*(tmp93*tmp93*tmp93)/(tmp92*tmp92*tmp92)))
    tmp96 = lambda_0*mu_z/(tmp90 + 1.0/1000000000000000000000000.0)
    tmp97 = 2.0*tmp96 - 3.0
    tmp98 = (tmp96 <= 3.0/20.0)
    tmp99 = (tmp96 >= 7.0/20.0)
    tmp100 = 5.0*tmp96 - 3.0/4.0
    tmp101 = -2.0*(tmp100*tmp100*tmp100) + 3.0*(tmp100*tmp100)
    tmp102 = ((lambda_0 - mu_z)*(lambda_0 - mu_z)) + 1.0/1000000000000000000000000.0
    tmp103 = tmp102 + tmp90*(tmp95*tmp95)*((1.0 - ((0.0) if (tmp96 <= 3.0/2.0) else (1.0) if (tmp96 >= 2.0) else (-2.0*(tmp97*tmp97*tmp97) + 3.0*(tmp97*tmp97))))*(1.0 - ((0.0) if (tmp96 <= 3.0/2.0) else (1.0) if (tmp96 >= 2.0) else (-2.0*(tmp97*tmp97*tmp97) + 3.0*(tmp97*tmp97)))))*((0.0) if tmp98 else (1.0) if tmp99 else ((tmp101*tmp101)))
    tmp104 = math.sqrt(tmp103)
    tmp105 = math.sqrt(tmp103 + tmp93)
    tmp106 = tmp104 + tmp105
    tmp107 = 1.0/(tmp106*tmp106)
    tmp108 = tmp107*tmp40
    tmp109 = tmp107*tmp41
    tmp110 = tmp108 + tmp109
    tmp111 = 4096.0*tmp108
    tmp112 = (math.pi*math.pi)
    tmp113 = 225.0*tmp112
    tmp114 = tmp108*tmp113 - tmp111 + 4096.0
    tmp115 = 4096.0*tmp109
    tmp116 = tmp109*tmp113 - tmp115
    tmp117 = 1.0/((tmp114 + tmp116))
    tmp118 = tmp96 - 2.0
    tmp119 = tmp95*(1.0 - ((0.0) if (tmp96 <= 2.0) else (1.0) if (tmp96 >= 3.0) else (-2.0*(tmp118*tmp118*tmp118) + 3.0*(tmp118*tmp118))))*((0.0) if tmp98 else (1.0) if tmp99 else (tmp101))
    tmp120 = ((2.0*((tmp96 - 1.0)*(tmp96 - 1.0))) if (tmp96 < 1.0) else (0.0))
    tmp121 = ((3.0*tmp96 + 1.0)*(3.0*tmp96 + 1.0))
    tmp122 = tmp117*((1.0/2.0)*tmp119*((1.0/2.0)*tmp120 + (1.0/49.0)*tmp121 + (1.0/2.0)*math.sqrt(((tmp120 - 2.0/49.0*tmp121)*(tmp120 - 2.0/49.0*tmp121)) + 1.0/2500.0))*abs(lambda_0) + (1.0 - tmp119)*math.sqrt(tmp102 + tmp93))
    tmp123 = lambda_1c*mu_x
    tmp124 = 960.0*math.pi/tmp106
    tmp125 = tmp122*tmp124
    tmp126 = math.pi*Omega
    tmp127 = (3.0/8.0)*tmp126
    tmp128 = tmp117*(lambda_0*tmp104/tmp105 + tmp105)
    tmp129 = (1.0/2.0)*tmp128/(tmp110 + 1.0)
    tmp130 = lambda_1s*tmp129
    tmp131 = tmp124*tmp128
    tmp132 = lambda_1c*tmp129
    tmp133 = tmp107*tmp53*(225.0*tmp112 - 8192.0)
    tmp134 = (45.0/16.0)*tmp126
    tmp135 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp136 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp137 = tmp135/tmp136
    tmp138 = lambda_0T*mu_zT/((lambda_0T*lambda_0T) + 1.0/1000000000000000000000000.0)
    tmp139 = tmp138 - 2.0
    tmp140 = 5.0*tmp138 - 3.0/4.0
    tmp141 = (1.0 - ((0.0) if (tmp137 <= 0.0) else (1.0) if (tmp137 >= 9.0/16.0) else (-8192.0/729.0*(tmp135*tmp135*tmp135)/(tmp136*tmp136*tmp136) + (256.0/27.0)*(tmp135*tmp135)/(tmp136*tmp136))))*(1.0 - ((0.0) if (tmp138 <= 2.0) else (1.0) if (tmp138 >= 3.0) else (-2.0*(tmp139*tmp139*tmp139) + 3.0*(tmp139*tmp139))))*((0.0) if (tmp138 <= 3.0/20.0) else (1.0) if (tmp138 >= 7.0/20.0) else (-2.0*(tmp140*tmp140*tmp140) + 3.0*(tmp140*tmp140)))
    tmp142 = ((2.0*((tmp138 - 1.0)*(tmp138 - 1.0))) if (tmp138 < 1.0) else (0.0))
    tmp143 = ((3.0*tmp138 + 1.0)*(3.0*tmp138 + 1.0))
    tmp144 = -Omega + Omega_0
    tmp145 = 1.0/(tau_act)
    tmp146 = beta_1c*beta_1c_p
    tmp147 = beta_1s*beta_1s_p
    tmp148 = C_zeta*tmp19/Omega + Omega_p
    tmp149 = 2.0*beta_0
    tmp150 = (beta_1c*beta_1c)
    tmp151 = (beta_1s*beta_1s)
    tmp152 = (1.0/3.0)*tmp25
    tmp153 = theta_tw*tmp28
    tmp154 = (beta_0*beta_0)*tmp28
    tmp155 = theta_1s*tmp55
    tmp156 = (1.0/32.0)*tmp25
    tmp157 = tmp156*tmp41
    tmp158 = (3.0/32.0)*tmp25
    tmp159 = beta_0*tmp26
    tmp160 = mu_y*p_bar_h
    tmp161 = mu_x*mu_z
    tmp162 = beta_1c*theta_1s
    tmp163 = mu_z*tmp44
    tmp164 = beta_0*theta_1s
    tmp165 = q_bar_h*tmp44
    tmp166 = (1.0/16.0)*tmp32
    tmp167 = K_zeta*tmp19*tmp20 - 1.0
    tmp168 = 2.0*beta_0_p
    tmp169 = lambda_0*tmp152
    tmp170 = mu_z*tmp152
    tmp171 = beta_0_p*tmp66
    tmp172 = beta_1s*tmp31
    tmp173 = (1.0/2.0)*beta_0*tmp25
    tmp174 = beta_0*tmp25
    tmp175 = (3.0/8.0)*tmp174
    tmp176 = mu_x*tmp66
    tmp177 = beta_1c*beta_1s
    tmp178 = beta_0*tmp28
    tmp179 = beta_1c*tmp41
    tmp180 = beta_1s*theta_0
    tmp181 = beta_1s*tmp41
    tmp182 = (1.0/24.0)*tmp32
    tmp183 = (1.0/24.0)*mu_x
    tmp184 = theta_1s*tmp25
    tmp185 = tmp183*tmp184
    tmp186 = (1.0/24.0)*tmp184
    tmp187 = beta_1c*q_bar_h
    tmp188 = beta_0*tmp153
    tmp189 = beta_1s*tmp40
    tmp190 = theta_1c*tmp183
    tmp191 = theta_tw*tmp44
    tmp192 = theta_1c*tmp44
    tmp193 = tmp190*tmp25
    tmp194 = tmp34*tmp44
    tmp195 = (1.0/12.0)*beta_1c
    tmp196 = tmp37*tmp44
    tmp197 = (1.0/24.0)*theta_1s
    tmp198 = beta_1s*tmp66
    tmp199 = beta_1c*tmp31
    tmp200 = tmp32*tmp35*tmp44
    tmp201 = (1.0/3.0)*lambda_0
    x_dot[0] = u_dot  # u_dot
    x_dot[1] = v_dot  # v_dot
    x_dot[2] = w_dot  # w_dot
    x_dot[3] = p_dot  # p_dot
    x_dot[4] = q_dot  # q_dot
    x_dot[5] = r_dot  # r_dot
    x_dot[6] = p + tmp4*tmp6 + tmp4*tmp8  # Phi_dot
    x_dot[7] = q*tmp7 - r*tmp5  # Theta_dot
    x_dot[8] = tmp10*tmp6 + tmp10*tmp8  # Psi_dot
    x_dot[9] = tmp13*tmp17 + v*(-tmp11*tmp7 + tmp12*tmp14) + w*(tmp12*tmp16 + tmp15)  # x_E_dot
    x_dot[10] = tmp11*tmp17 + v*(tmp12*tmp15 + tmp16) + w*(tmp11*tmp12*tmp7 - tmp14)  # y_E_dot
    x_dot[11] = -tmp12*u + tmp5*tmp9*v + tmp7*tmp9*w  # z_E_dot
    x_dot[12] = beta_0_dot  # beta_0_dot
    x_dot[13] = beta_1c_dot  # beta_1c_dot
    x_dot[14] = beta_1s_dot  # beta_1s_dot
    x_dot[15] = tmp18*(-beta_0*(tmp22 + 1.0) + theta_1c*tmp48 + theta_1s*tmp39 - tmp27 - tmp29 + tmp30 + tmp31*tmp40 + tmp31*tmp41 + tmp31 + tmp33 - tmp36 - tmp38 + tmp40*tmp42 + tmp41*tmp42 - tmp45 - tmp47 + tmp49*tmp50 + tmp51)  # beta_0_dot_dot
    x_dot[16] = tmp18*(-beta_1c*(tmp22 + tmp54) - beta_1s*(tmp28 - tmp56 + tmp57) + q_bar_h_p + theta_1c*tmp57 + tmp44*tmp74 - tmp52 + tmp58 - tmp59 - tmp60 + tmp61 + tmp62 - tmp63 + tmp64*tmp65 - tmp68 - tmp69 + tmp70*tmp71 + tmp73 + tmp76)  # beta_1c_dot_dot
    x_dot[17] = tmp18*(-beta_1c*((1.0/16.0)*a_0*c*rho*tmp19*tmp23*tmp40 - tmp28 - tmp56) - beta_1s*(tmp22 - tmp54) - lambda_1s*tmp28 + mu_x*tmp74 + theta_1s*tmp40*tmp64 + tmp70*tmp84 + tmp75 - tmp77 + tmp78 + tmp79 - tmp80 - tmp82 - tmp83 + tmp85 + tmp86 + tmp87 + tmp88 + tmp89)  # beta_1s_dot_dot
    x_dot[18] = tmp127*(-C_T*(R_over_h*R_over_h)*tmp90/(16.0*tmp40 + 16.0*tmp41 + 16.0*tmp90 + 1.0/62500000000000000000000.0) + C_T + 8192.0*lambda_0*tmp122*(tmp110 - 1.0) + lambda_1s*tmp125*tmp44 - tmp123*tmp125)  # lambda_0_dot
    x_dot[19] = -tmp134*(C_L_aero*s_Omega + tmp130*(tmp114 + tmp115) + tmp131*tmp67 + tmp132*tmp133)  # lambda_1s_dot
    x_dot[20] = -tmp134*(C_M_aero + tmp130*tmp133 - tmp131*tmp81 + tmp132*(tmp111 + tmp116 + 4096.0))  # lambda_1c_dot
    x_dot[21] = g_T*tmp127*(C_TT - lambda_0T*(tmp141*((1.0/2.0)*tmp142 + (1.0/49.0)*tmp143 + (1.0/2.0)*math.sqrt(((tmp142 - 2.0/49.0*tmp143)*(tmp142 - 2.0/49.0*tmp143)) + 1.0/2500.0))*abs(lambda_0T) + 2.0*(1.0 - tmp141)*math.sqrt(tmp135 + ((lambda_0T - mu_zT)*(lambda_0T - mu_zT)) + 1.0/1000000000000000000000000.0)))  # lambda_0T_dot
    x_dot[22] = Omega_dot  # Omega_dot
    x_dot[23] = (-Q_e + eta_e*(I_R*(omega_gov*omega_gov)*x_gov + 2.0*I_R*omega_gov*tmp144*zeta_gov))/tau_e  # Q_e_dot
    x_dot[24] = tmp144  # x_gov_dot
    x_dot[25] = tmp145*(-theta_0 + theta_0_d)  # theta_0_dot
    x_dot[26] = tmp145*(-K_q_sas*q - K_theta_sas*(Theta_fb - Theta_sas) - theta_1s + theta_1s_d)  # theta_1s_dot
    x_dot[27] = tmp145*(s_Omega*(K_p_sas*p + K_phi_sas*(Phi_fb - Phi_sas)) - theta_1c + theta_1c_d)  # theta_1c_dot
    x_dot[28] = tmp145*(K_r_sas*r - theta_0T + theta_0T_d)  # theta_0T_dot
    x_dot[29] = zeta_0_dot  # zeta_0_dot
    x_dot[30] = zeta_1c_dot  # zeta_1c_dot
    x_dot[31] = zeta_1s_dot  # zeta_1s_dot
    x_dot[32] = tmp18*(-K_zeta*tmp21*zeta_0 + Omega_p*zeta_0_p + Omega_p + (1.0/6.0)*a_0*beta_0*beta_1s_p*c*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/6.0)*a_0*beta_0*c*lambda_1s*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/6.0)*a_0*beta_0*c*mu_x*q_bar_h*rho*tmp19*tmp23 + (1.0/12.0)*a_0*beta_0*c*mu_x*rho*theta_1c*tmp19*tmp23 + (1.0/6.0)*a_0*beta_0_p*beta_1s*c*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/12.0)*a_0*beta_0_p*c*mu_x*rho*theta_1s*tmp19*tmp23 + (1.0/12.0)*a_0*beta_0_p*c*mu_y*rho*s_Omega*theta_1c*tmp19*tmp23 + (1.0/3.0)*a_0*beta_0_p*c*mu_z*rho*tmp19*tmp23 + (1.0/8.0)*a_0*beta_0_p*c*rho*theta_0*tmp19*tmp23 + (1.0/10.0)*a_0*beta_0_p*c*rho*theta_tw*tmp19*tmp23 + (1.0/8.0)*a_0*beta_1c*beta_1s*c*mu_x*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/8.0)*a_0*beta_1c*beta_1s_p*c*rho*tmp19*tmp23 + (1.0/8.0)*a_0*beta_1c*c*lambda_1s*rho*tmp19*tmp23 + (1.0/16.0)*a_0*beta_1c*c*mu_x*mu_y*rho*s_Omega*theta_1c*tmp19*tmp23 + (1.0/4.0)*a_0*beta_1c*c*mu_x*mu_z*rho*tmp19*tmp23 + (1.0/32.0)*a_0*beta_1c*c*rho*theta_1s*tmp19*tmp23*tmp40 + (1.0/12.0)*a_0*beta_1c_p*c*mu_y*rho*s_Omega*theta_0*tmp19*tmp23 + (1.0/16.0)*a_0*beta_1c_p*c*mu_y*rho*s_Omega*theta_tw*tmp19*tmp23 + (1.0/8.0)*a_0*beta_1c_p*c*q_bar_h*rho*tmp19*tmp23 + (1.0/16.0)*a_0*beta_1c_p*c*rho*theta_1c*tmp19*tmp23 + (1.0/4.0)*a_0*beta_1s*c*lambda_0*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/8.0)*a_0*beta_1s*c*q_bar_h*rho*tmp19*tmp23 + (1.0/32.0)*a_0*beta_1s*c*rho*theta_1c*tmp19*tmp23*tmp40 + (1.0/16.0)*a_0*beta_1s*c*rho*theta_1c*tmp19*tmp23 + (1.0/12.0)*a_0*beta_1s_p*c*mu_x*rho*theta_0*tmp19*tmp23 + (1.0/16.0)*a_0*beta_1s_p*c*mu_x*rho*theta_tw*tmp19*tmp23 + (1.0/8.0)*a_0*beta_1s_p*c*p_bar_h*rho*s_Omega*tmp19*tmp23 + (1.0/16.0)*a_0*beta_1s_p*c*rho*theta_1s*tmp19*tmp23 + (1.0/8.0)*a_0*c*lambda_0*mu_x*rho*theta_1s*tmp19*tmp23 + (1.0/8.0)*a_0*c*lambda_0*mu_y*rho*s_Omega*theta_1c*tmp19*tmp23 + (1.0/2.0)*a_0*c*lambda_0*mu_z*rho*tmp19*tmp23 + (1.0/6.0)*a_0*c*lambda_0*rho*theta_0*tmp19*tmp23 + (1.0/8.0)*a_0*c*lambda_0*rho*theta_tw*tmp19*tmp23 + (1.0/12.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*theta_0*tmp19*tmp23 + (1.0/16.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*theta_tw*tmp19*tmp23 + (1.0/8.0)*a_0*c*lambda_1c*q_bar_h*rho*tmp19*tmp23 + (1.0/16.0)*a_0*c*lambda_1c*rho*theta_1c*tmp19*tmp23 + (1.0/12.0)*a_0*c*lambda_1s*mu_x*rho*theta_0*tmp19*tmp23 + (1.0/16.0)*a_0*c*lambda_1s*mu_x*rho*theta_tw*tmp19*tmp23 + (1.0/8.0)*a_0*c*lambda_1s*p_bar_h*rho*s_Omega*tmp19*tmp23 + (1.0/16.0)*a_0*c*lambda_1s*rho*theta_1s*tmp19*tmp23 - (beta_0_p*beta_0_p)*tmp28 - beta_0_p*lambda_0*tmp152 - beta_0_p*tmp149 + (1.0/2.0)*beta_1c*p_bar_h_p*s_Omega + beta_1c*q_bar_h - beta_1c*tmp155 - beta_1c*tmp82 - beta_1c*tmp83 - beta_1c*tmp86 - beta_1c*tmp88 - (beta_1c_p*beta_1c_p)*tmp55 + beta_1c_p*p_bar_h*s_Omega - beta_1c_p*tmp63 + beta_1s*p_bar_h*s_Omega - 1.0/2.0*beta_1s*q_bar_h_p - beta_1s*tmp155*tmp53 - beta_1s*tmp156*tmp65 - beta_1s*tmp59 - beta_1s*tmp60 - beta_1s*tmp63 - beta_1s*tmp73 - (beta_1s_p*beta_1s_p)*tmp55 - beta_1s_p*q_bar_h + (1.0/8.0)*c*delta*rho*tmp19*tmp23*tmp40 + (1.0/8.0)*c*delta*rho*tmp19*tmp23*tmp41 + (1.0/8.0)*c*delta*rho*tmp19*tmp23 - (lambda_1c*lambda_1c)*tmp55 - lambda_1c*tmp59 - (lambda_1s*lambda_1s)*tmp55 - lambda_1s*tmp80 - mu_x*tmp166*tmp49 - mu_z*tmp153 - (p_bar_h*p_bar_h)*tmp55 - (q_bar_h*q_bar_h)*tmp55 - q_bar_h*theta_1c*tmp55 - r_bar_h_p*s_Omega - theta_0*tmp30 - tmp123*tmp159 - tmp146 - tmp147 - tmp148*zeta_0_p - tmp150*tmp157 - tmp150*tmp158*tmp40 - tmp150*tmp55 - tmp151*tmp156*tmp40 - tmp151*tmp158*tmp41 - tmp151*tmp55 - tmp154*tmp40 - tmp154*tmp41 - tmp155*tmp49 - tmp157*tmp162 - tmp159*tmp160 - tmp161*tmp75 - tmp163*tmp62 - tmp164*tmp46 - tmp165*tmp166 - 1.0/12.0*tmp165*tmp70 - tmp35*tmp49*tmp70 - tmp66*tmp90 - tmp66*tmp91)  # zeta_0_dot_dot
    x_dot[33] = tmp18*(Omega_p*zeta_1c_p + beta_0*tmp198*tmp53 - beta_0*tmp78 + beta_0*tmp79 - beta_0*tmp87 + beta_0*tmp89 - beta_0_p*tmp174*tmp84 + beta_0_p*tmp58 + beta_1c*theta_1c*tmp50 - beta_1c*tmp123*tmp66 - beta_1c*tmp160*tmp43 - beta_1c*tmp168 - beta_1c*tmp175*tmp40 + beta_1c*tmp200 - beta_1c_p*tmp169 + beta_1c_p*tmp170 - beta_1c_p*tmp171 + beta_1c_p*tmp185 + beta_1c_p*tmp31 + beta_1c_p*tmp33 + beta_1s*theta_1c*tmp46 + beta_1s*theta_1s*tmp50 - beta_1s*tmp149 - beta_1s*tmp169 + beta_1s*tmp170 - beta_1s*tmp171 + beta_1s*tmp33 - beta_1s*tmp38 + beta_1s*tmp45 + beta_1s*tmp47 + beta_1s*tmp49*tmp50 - beta_1s*tmp51 + delta*tmp24*tmp71 - lambda_1c*tmp169 + lambda_1c*tmp170 - lambda_1c*tmp171 + lambda_1c*tmp31 + lambda_1c*tmp33 + mu_x*tmp188 + q_bar_h*tmp169 - q_bar_h*tmp170 + q_bar_h*tmp171 - q_bar_h*tmp185 - q_bar_h*tmp31 - q_bar_h*tmp33 + theta_0*tmp63 + theta_0*tmp68 + theta_0*tmp69 - theta_0*tmp73 + theta_1c*tmp27 + theta_1c*tmp29 - theta_1c*tmp30 + tmp123*tmp186 - tmp146*tmp176 - tmp147*tmp50 - tmp148*zeta_1c_p - tmp148*zeta_1s - tmp150*tmp46 + tmp151*tmp46 - tmp160*tmp186 + tmp161*tmp173 - tmp162*tmp46 + tmp164*tmp57 - tmp167*zeta_1c + tmp172 - tmp173*tmp81 + tmp176*tmp187 - tmp177*tmp39 - tmp178*tmp179 - tmp180*tmp56 + tmp180*tmp57 - tmp181*tmp182 + tmp182*tmp189 + tmp190*tmp34 + tmp190*tmp37 + tmp191*tmp27 + tmp191*tmp29 - tmp191*tmp30 + tmp192*tmp59 + tmp192*tmp60 - tmp192*tmp61 - tmp193*tmp49 + tmp194*tmp195 + tmp194*tmp197 + tmp195*tmp196 + tmp196*tmp197 + tmp199*tmp53 - 2.0*zeta_1s_p)  # zeta_1c_dot_dot
    x_dot[34] = tmp18*(Omega_p*zeta_1s_p + (1.0/3.0)*a_0*beta_0*beta_0_p*c*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/4.0)*a_0*beta_0*beta_1c*c*mu_x*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/2.0)*a_0*beta_0*c*lambda_0*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/16.0)*a_0*beta_0*c*rho*theta_1c*tmp19*tmp23*tmp40 + (1.0/4.0)*a_0*beta_0_p*beta_1c*c*rho*tmp19*tmp23 + (1.0/6.0)*a_0*beta_0_p*c*mu_x*rho*theta_0*tmp19*tmp23 + (1.0/8.0)*a_0*beta_0_p*c*mu_x*rho*theta_tw*tmp19*tmp23 + (1.0/4.0)*a_0*beta_0_p*c*p_bar_h*rho*s_Omega*tmp19*tmp23 + (1.0/8.0)*a_0*beta_0_p*c*rho*theta_1s*tmp19*tmp23 + (1.0/12.0)*a_0*beta_1c*beta_1c_p*c*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/3.0)*a_0*beta_1c*c*lambda_0*rho*tmp19*tmp23 + (1.0/12.0)*a_0*beta_1c*c*lambda_1c*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/12.0)*a_0*beta_1c*c*mu_x*p_bar_h*rho*s_Omega*tmp19*tmp23 + (1.0/16.0)*a_0*beta_1c*c*rho*theta_0*tmp19*tmp23*tmp40 + (1.0/24.0)*a_0*beta_1c*c*rho*theta_tw*tmp19*tmp23*tmp40 + (1.0/24.0)*a_0*beta_1c_p*c*mu_x*rho*theta_1c*tmp19*tmp23 + (1.0/24.0)*a_0*beta_1c_p*c*mu_y*rho*s_Omega*theta_1s*tmp19*tmp23 + (1.0/4.0)*a_0*beta_1s*beta_1s_p*c*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/4.0)*a_0*beta_1s*c*lambda_1s*mu_y*rho*s_Omega*tmp19*tmp23 + (1.0/12.0)*a_0*beta_1s*c*mu_x*q_bar_h*rho*tmp19*tmp23 + (1.0/12.0)*a_0*beta_1s*c*mu_x*rho*theta_1c*tmp19*tmp23 + (1.0/8.0)*a_0*beta_1s_p*c*mu_x*rho*theta_1s*tmp19*tmp23 + (1.0/24.0)*a_0*beta_1s_p*c*mu_y*rho*s_Omega*theta_1c*tmp19*tmp23 + (1.0/3.0)*a_0*beta_1s_p*c*mu_z*rho*tmp19*tmp23 + (1.0/8.0)*a_0*beta_1s_p*c*rho*theta_0*tmp19*tmp23 + (1.0/10.0)*a_0*beta_1s_p*c*rho*theta_tw*tmp19*tmp23 + (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*theta_0*tmp19*tmp23 + (1.0/6.0)*a_0*c*lambda_0*mu_x*rho*theta_tw*tmp19*tmp23 + (1.0/3.0)*a_0*c*lambda_0*p_bar_h*rho*s_Omega*tmp19*tmp23 + (1.0/6.0)*a_0*c*lambda_0*rho*theta_1s*tmp19*tmp23 + (1.0/24.0)*a_0*c*lambda_1c*mu_x*rho*theta_1c*tmp19*tmp23 + (1.0/24.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*theta_1s*tmp19*tmp23 + (1.0/8.0)*a_0*c*lambda_1s*mu_x*rho*theta_1s*tmp19*tmp23 + (1.0/24.0)*a_0*c*lambda_1s*mu_y*rho*s_Omega*theta_1c*tmp19*tmp23 + (1.0/3.0)*a_0*c*lambda_1s*mu_z*rho*tmp19*tmp23 + (1.0/8.0)*a_0*c*lambda_1s*rho*theta_0*tmp19*tmp23 + (1.0/10.0)*a_0*c*lambda_1s*rho*theta_tw*tmp19*tmp23 + (1.0/12.0)*a_0*c*mu_x*rho*tmp150*tmp19*tmp23 + 2.0*beta_0*beta_1c - beta_0*q_bar_h_p - beta_0*theta_1c*tmp56 - beta_0*tmp52 - beta_0*tmp76 - beta_0_p*tmp77 - beta_1c*theta_0*tmp56 - beta_1c*theta_1c*tmp46 - beta_1c*tmp170 - beta_1c*tmp33 - beta_1c*tmp36 - beta_1c*tmp38 - beta_1c_p*beta_1s*tmp50 - beta_1s*theta_1s*tmp46 - beta_1s*tmp123*tmp43 - beta_1s*tmp168 - beta_1s*tmp200 - beta_1s_p*tmp171 + (1.0/3.0)*c*delta*mu_x*rho*tmp19*tmp23 - lambda_1s*tmp171 - mu_x*theta_tw*tmp30 - mu_x*tmp49*tmp75 - q_bar_h*tmp193 - theta_0*tmp85 - theta_0*tmp88 - 1.0/24.0*theta_1c*tmp160*tmp25 - theta_1s*tmp30 + tmp148*zeta_1c - tmp148*zeta_1s_p - tmp151*tmp50 - tmp160*tmp198 - tmp162*tmp50 - tmp163*tmp173 - tmp165*tmp186 - tmp167*zeta_1s - tmp170*tmp49 - tmp172*tmp53 - tmp175*tmp181 - tmp177*tmp48 - tmp178*tmp189 - tmp179*tmp182 - tmp187*tmp46 - tmp188*tmp44 - tmp199 - tmp201*tmp34 - tmp201*tmp37 - tmp31*tmp49 - tmp33*tmp49 + 2.0*zeta_1c_p)  # zeta_1s_dot_dot


@njit(cache=True, fastmath=True)
def aircraft_rhs_static_inflow(state, demand, params, x_dot):
    """State derivative of the whole Level 1 aircraft: dynamic flap, static inflow (steady Pitt-Peters and tail-rotor momentum inflow, 8 Newton-Raphson steps), governed rotor speed.

    Reference: Padfield Sec. 3.3 (assembled from Secs. 3.2.1-3.2.5 and 3A)

    Args:
        state: (25,) float64; aircraft state (layouts.AIRCRAFT_STATE_STATIC_INFLOW). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
            [11] z_E [m]: cg position along Earth z (down)
            [12] beta_0 [rad]: main-rotor multiblade coning
            [13] beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
            [14] beta_1s [rad]: sin(psi) flap, hub axes
            [15] beta_0_dot [rad/s]: d beta_0 / dt
            [16] beta_1c_dot [rad/s]: d beta_1c / dt
            [17] beta_1s_dot [rad/s]: d beta_1s / dt
            [18] Omega [rad/s]: main-rotor angular speed
            [19] Q_e [N*m]: engine torque referred to the main-rotor shaft
            [20] x_gov [rad]: time integral of the rotor-speed error
            [21] theta_0 [rad]: main-rotor collective blade pitch
            [22] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [23] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [24] theta_0T [rad]: tail-rotor collective blade pitch
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [8] Omega_0 [rad/s]: nominal (governed) main-rotor speed
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [125] I_R [kg*m^2]: rotors, transmission and engine about the shaft
            [126] tau_e [s]: lag of engine torque behind its demand
            [127] omega_gov [rad/s]: natural frequency of the speed loop
            [128] zeta_gov [1]: damping ratio of the speed loop
            [130] tau_act [s]: first-order blade-pitch actuator lag
            [131] K_p_sas [s]: lateral cyclic per roll rate (0: off)
            [132] K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
            [133] K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
            [134] K_theta_sas [1]: longitudinal cyclic per pitch error
            [135] K_phi_sas [1]: lateral cyclic per roll error
            [136] Theta_sas [rad]: pitch attitude the feedback holds
            [137] Phi_sas [rad]: roll attitude the feedback holds
            [146] eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        x_dot: (25,) float64, written: d x / dt, layouts.AIRCRAFT_STATE_STATIC_INFLOW

    Operations after cse: 9890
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
    z_E = state[11]  # down_position [m]
    beta_0 = state[12]  # coning [rad]
    beta_1c = state[13]  # longitudinal_flapping [rad]
    beta_1s = state[14]  # lateral_flapping [rad]
    beta_0_dot = state[15]  # coning_rate [rad/s]
    beta_1c_dot = state[16]  # longitudinal_flapping_rate [rad/s]
    beta_1s_dot = state[17]  # lateral_flapping_rate [rad/s]
    Omega = state[18]  # rotor_speed [rad/s]
    Q_e = state[19]  # engine_torque [N*m]
    x_gov = state[20]  # governor_integral [rad]
    theta_0 = state[21]  # collective_pitch [rad]
    theta_1s = state[22]  # longitudinal_cyclic [rad]
    theta_1c = state[23]  # lateral_cyclic [rad]
    theta_0T = state[24]  # tail_rotor_collective [rad]
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    R = params[7]  # rotor_radius [m]
    Omega_0 = params[8]  # nominal_rotor_speed [rad/s]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    s_Omega = params[22]  # rotation_sense [1]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    I_R = params[125]  # drivetrain_inertia [kg*m^2]
    tau_e = params[126]  # engine_time_constant [s]
    omega_gov = params[127]  # governor_bandwidth [rad/s]
    zeta_gov = params[128]  # governor_damping_ratio [1]
    tau_act = params[130]  # actuator_time_constant [s]
    K_p_sas = params[131]  # roll_rate_feedback [s]
    K_q_sas = params[132]  # pitch_rate_feedback [s]
    K_r_sas = params[133]  # yaw_rate_feedback [s]
    K_theta_sas = params[134]  # pitch_attitude_feedback [1]
    K_phi_sas = params[135]  # roll_attitude_feedback [1]
    Theta_sas = params[136]  # pitch_attitude_datum [rad]
    Phi_sas = params[137]  # roll_attitude_datum [rad]
    eta_e = params[146]  # engine_power_fraction [1]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho(
        params, Omega, Phi, Theta, beta_0_dot, beta_1c_dot, beta_1s_dot, p, q, r, u, u_wbH, u_wbT,
        v, v_wbH, v_wbT, w, w_wbH, w_wbT, z_E,
    )
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: C_T_at_0, dC_T_dlambda_0, dC_T_dlambda_1s, dC_T_dlambda_1c, C_L_aero_at_0, dC_L_aero_dlambda_0, ... (14 entries)
    (
        C_T_at_0, dC_T_dlambda_0, dC_T_dlambda_1s, dC_T_dlambda_1c, C_L_aero_at_0,
        dC_L_aero_dlambda_0, dC_L_aero_dlambda_1s, dC_L_aero_dlambda_1c, C_M_aero_at_0,
        dC_M_aero_dlambda_0, dC_M_aero_dlambda_1s, dC_M_aero_dlambda_1c, C_TT_at_0,
        dC_TT_dlambda_0T,
    ) = _stage_C_T_at_0(
        state, params, K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, beta_0_p,
        beta_1c_p, beta_1s_p, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, rho,
    )
    # --- loop: static_inflow, 8 passes of _loop_static_inflow
    tmp0 = (0.0 if C_T_at_0 == 0 else math.copysign(1, C_T_at_0))
    tmp1 = mu_z*tmp0
    tmp2 = abs(C_T_at_0)
    tmp3 = (1.0/2.0)*math.sqrt(2.0)
    tmp4 = (0.0 if C_TT_at_0 == 0 else math.copysign(1, C_TT_at_0))
    tmp5 = mu_zT*tmp4
    tmp6 = abs(C_TT_at_0)
    lambda_0 = tmp0*max(tmp1 + math.sqrt(tmp2)*tmp3, (1.0/2.0)*tmp1 + (1.0/2.0)*math.sqrt((mu_z*mu_z) + 2.0*tmp2))
    lambda_1s = 0.0
    lambda_1c = 0.0
    lambda_0T = tmp4*max(tmp3*math.sqrt(tmp6) + tmp5, (1.0/2.0)*tmp5 + (1.0/2.0)*math.sqrt((mu_zT*mu_zT) + 2.0*tmp6))
    for _pass in range(8):
        (
            lambda_0, lambda_1s, lambda_1c, lambda_0T,
        ) = _loop_static_inflow(
            params, lambda_0, lambda_1s, lambda_1c, lambda_0T, C_L_aero_at_0, C_M_aero_at_0,
            C_TT_at_0, C_T_at_0, R_over_h, dC_L_aero_dlambda_0, dC_L_aero_dlambda_1c,
            dC_L_aero_dlambda_1s, dC_M_aero_dlambda_0, dC_M_aero_dlambda_1c, dC_M_aero_dlambda_1s,
            dC_TT_dlambda_0T, dC_T_dlambda_0, dC_T_dlambda_1c, dC_T_dlambda_1s, mu_x, mu_xT, mu_y,
            mu_yT, mu_z, mu_zT,
        )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    (
        C_T, C_TT,
    ) = _stage_C_T(
        params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
        lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
        theta_0T, theta_1c, theta_1s,
    )
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    ) = _stage_C_L_aero(
        params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT,
        beta_1s_p, delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y,
        mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
    )
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    ) = _stage_Q_R(
        params, C_Q, C_QT, L_h, M_h, Omega, rho,
    )
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    ) = _stage_X_fuselage(
        params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF,
        w, w_wbE, w_wbF,
    )
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    ) = _stage_C_11(
        Phi, Psi, Theta,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: Phi_fb, Theta_fb
    (
        Phi_fb, Theta_fb,
    ) = _stage_Phi_fb(
        Phi, Theta,
    )
    # --- stage: X, Y, Z, L, M, N
    (
        X, Y, Z, L, M, N,
    ) = _stage_X(
        params, C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, C_H, C_T, C_TT, C_Y, F_n1,
        F_n2, F_n3, F_n4, L_fin, L_fuselage, L_hb, L_tailplane, M_fin, M_fuselage, M_hb,
        M_tailplane, N_fin, N_fuselage, N_hb, N_tailplane, Omega, Q_T, Q_e, X_fin, X_fuselage,
        X_tailplane, Y_fin, Y_fuselage, Y_tailplane, Z_fin, Z_fuselage, Z_tailplane, p, q, r, rho,
        u, v, w,
    )
    # --- stage: u_dot, v_dot, w_dot, p_dot, q_dot, r_dot
    (
        u_dot, v_dot, w_dot, p_dot, q_dot, r_dot,
    ) = _stage_u_dot(
        params, L, M, N, Phi, Theta, X, Y, Z, p, q, r, u, v, w,
    )
    # --- stage: p_bar_h_p, q_bar_h_p
    (
        p_bar_h_p, q_bar_h_p,
    ) = _stage_p_bar_h_p(
        params, Omega, p_dot, q_dot, r_dot,
    )
    # --- outputs
    tmp7 = math.tan(Theta)
    tmp8 = math.sin(Phi)
    tmp9 = q*tmp8
    tmp10 = math.cos(Phi)
    tmp11 = r*tmp10
    tmp12 = math.cos(Theta)
    tmp13 = 1.0/(tmp12)
    tmp14 = math.sin(Psi)
    tmp15 = math.sin(Theta)
    tmp16 = math.cos(Psi)
    tmp17 = tmp16*tmp8
    tmp18 = tmp14*tmp8
    tmp19 = tmp10*tmp16
    tmp20 = tmp12*u
    tmp21 = (Omega*Omega)
    tmp22 = 1.0/(I_beta)
    tmp23 = K_beta*tmp22/tmp21
    tmp24 = (R*R*R*R)
    tmp25 = a_0*c*rho*tmp22*tmp24
    tmp26 = (1.0/6.0)*tmp25
    tmp27 = (1.0/8.0)*tmp25
    tmp28 = theta_0*tmp27
    tmp29 = theta_tw*tmp25
    tmp30 = mu_x*tmp25
    tmp31 = (1.0/12.0)*tmp30
    tmp32 = mu_x*tmp26
    tmp33 = (mu_x*mu_x)
    tmp34 = (mu_y*mu_y)
    tmp35 = (1.0/12.0)*tmp29
    tmp36 = mu_y*s_Omega
    tmp37 = tmp25*tmp36
    tmp38 = (1.0/12.0)*tmp37
    tmp39 = tmp26*tmp36
    tmp40 = p_bar_h*s_Omega
    tmp41 = mu_x*tmp36
    tmp42 = tmp27*tmp41
    tmp43 = (1.0/16.0)*tmp25
    tmp44 = tmp34*tmp43
    tmp45 = tmp33*tmp43
    tmp46 = theta_1c*tmp27
    tmp47 = (3.0/16.0)*tmp25
    tmp48 = (1.0/4.0)*tmp37
    tmp49 = (1.0/3.0)*theta_0
    tmp50 = (1.0/4.0)*tmp29
    tmp51 = theta_1s*tmp27
    tmp52 = (1.0/4.0)*tmp30
    tmp53 = -Omega + Omega_0
    tmp54 = 1.0/(tau_act)
    x_dot[0] = u_dot  # u_dot
    x_dot[1] = v_dot  # v_dot
    x_dot[2] = w_dot  # w_dot
    x_dot[3] = p_dot  # p_dot
    x_dot[4] = q_dot  # q_dot
    x_dot[5] = r_dot  # r_dot
    x_dot[6] = p + tmp11*tmp7 + tmp7*tmp9  # Phi_dot
    x_dot[7] = q*tmp10 - r*tmp8  # Theta_dot
    x_dot[8] = tmp11*tmp13 + tmp13*tmp9  # Psi_dot
    x_dot[9] = tmp16*tmp20 + v*(-tmp10*tmp14 + tmp15*tmp17) + w*(tmp15*tmp19 + tmp18)  # x_E_dot
    x_dot[10] = tmp14*tmp20 + v*(tmp15*tmp18 + tmp19) + w*(tmp10*tmp14*tmp15 - tmp17)  # y_E_dot
    x_dot[11] = tmp10*tmp12*w + tmp12*tmp8*v - tmp15*u  # z_E_dot
    x_dot[12] = beta_0_dot  # beta_0_dot
    x_dot[13] = beta_1c_dot  # beta_1c_dot
    x_dot[14] = beta_1s_dot  # beta_1s_dot
    x_dot[15] = tmp21*(-beta_0*(tmp23 + 1.0) - beta_0_p*tmp27 - beta_1c_p*tmp38 - beta_1s_p*tmp31 - lambda_0*tmp26 - lambda_1c*tmp38 - lambda_1s*tmp31 + mu_z*tmp26 + q_bar_h*tmp38 + theta_1c*tmp39 + theta_1s*tmp32 + tmp28*tmp33 + tmp28*tmp34 + tmp28 + (1.0/10.0)*tmp29 + tmp31*tmp40 + tmp33*tmp35 + tmp34*tmp35)  # beta_0_dot_dot
    x_dot[16] = tmp21*(-beta_0*tmp32 - beta_0_p*tmp39 - beta_1c*(tmp23 + tmp42) - beta_1c_p*tmp27 - beta_1s*(tmp27 - tmp44 + tmp45) - 2.0*beta_1s_p - lambda_0*tmp48 - lambda_1c*tmp27 + mu_z*tmp48 + q_bar_h*tmp27 + q_bar_h_p + theta_1c*tmp34*tmp47 + theta_1c*tmp45 + tmp36*tmp50 + tmp37*tmp49 + 2.0*tmp40 + tmp41*tmp51 + tmp46)  # beta_1c_dot_dot
    x_dot[17] = tmp21*(beta_0*tmp39 - beta_0_p*tmp32 - beta_1c*((1.0/16.0)*a_0*c*rho*tmp22*tmp24*tmp33 - tmp27 - tmp44) + 2.0*beta_1c_p - beta_1s*(tmp23 - tmp42) - beta_1s_p*tmp27 - lambda_0*tmp52 - lambda_1s*tmp27 + mu_x*tmp50 + mu_z*tmp52 + p_bar_h_p*s_Omega - 2.0*q_bar_h + theta_1s*tmp33*tmp47 + theta_1s*tmp44 + tmp27*tmp40 + tmp30*tmp49 + tmp41*tmp46 + tmp51)  # beta_1s_dot_dot
    x_dot[18] = (-Q_R - Q_T*g_T + Q_e)/I_R  # Omega_dot
    x_dot[19] = (-Q_e + eta_e*(I_R*(omega_gov*omega_gov)*x_gov + 2.0*I_R*omega_gov*tmp53*zeta_gov))/tau_e  # Q_e_dot
    x_dot[20] = tmp53  # x_gov_dot
    x_dot[21] = tmp54*(-theta_0 + theta_0_d)  # theta_0_dot
    x_dot[22] = tmp54*(-K_q_sas*q - K_theta_sas*(Theta_fb - Theta_sas) - theta_1s + theta_1s_d)  # theta_1s_dot
    x_dot[23] = tmp54*(s_Omega*(K_p_sas*p + K_phi_sas*(Phi_fb - Phi_sas)) - theta_1c + theta_1c_d)  # theta_1c_dot
    x_dot[24] = tmp54*(K_r_sas*r - theta_0T + theta_0T_d)  # theta_0T_dot


@njit(cache=True, fastmath=True)
def aircraft_rhs_quaternion(state, demand, params, x_dot):
    """State derivative of the whole Level 1 aircraft: dynamic flap, governed rotor speed, attitude as a quaternion (Stevens et al. Sec. 1.8).

    Reference: Padfield Sec. 3.3 (assembled from Secs. 3.2.1-3.2.5 and 3A)

    Args:
        state: (30,) float64; aircraft state (layouts.AIRCRAFT_STATE_QUATERNION). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] q_0 [1]: attitude quaternion, scalar part cos(angle / 2)
            [7] q_1 [1]: attitude quaternion, x (north) vector part
            [8] q_2 [1]: attitude quaternion, y (east) vector part
            [9] q_3 [1]: attitude quaternion, z (down) vector part
            [12] z_E [m]: cg position along Earth z (down)
            [13] beta_0 [rad]: main-rotor multiblade coning
            [14] beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
            [15] beta_1s [rad]: sin(psi) flap, hub axes
            [16] beta_0_dot [rad/s]: d beta_0 / dt
            [17] beta_1c_dot [rad/s]: d beta_1c / dt
            [18] beta_1s_dot [rad/s]: d beta_1s / dt
            [19] lambda_0 [1]: main-rotor uniform induced inflow over Omega R
            [20] lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
            [21] lambda_1c [1]: main-rotor cos(psi) inflow gradient
            [22] lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
            [23] Omega [rad/s]: main-rotor angular speed
            [24] Q_e [N*m]: engine torque referred to the main-rotor shaft
            [25] x_gov [rad]: time integral of the rotor-speed error
            [26] theta_0 [rad]: main-rotor collective blade pitch
            [27] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [28] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [29] theta_0T [rad]: tail-rotor collective blade pitch
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [8] Omega_0 [rad/s]: nominal (governed) main-rotor speed
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [125] I_R [kg*m^2]: rotors, transmission and engine about the shaft
            [126] tau_e [s]: lag of engine torque behind its demand
            [127] omega_gov [rad/s]: natural frequency of the speed loop
            [128] zeta_gov [1]: damping ratio of the speed loop
            [130] tau_act [s]: first-order blade-pitch actuator lag
            [131] K_p_sas [s]: lateral cyclic per roll rate (0: off)
            [132] K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
            [133] K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
            [134] K_theta_sas [1]: longitudinal cyclic per pitch error
            [135] K_phi_sas [1]: lateral cyclic per roll error
            [136] Theta_sas [rad]: pitch attitude the feedback holds
            [137] Phi_sas [rad]: roll attitude the feedback holds
            [146] eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        x_dot: (30,) float64, written: d x / dt, layouts.AIRCRAFT_STATE_QUATERNION

    Operations after cse: 3847
    """
    u = state[0]  # forward_velocity [m/s]
    v = state[1]  # lateral_velocity [m/s]
    w = state[2]  # vertical_velocity [m/s]
    p = state[3]  # roll_rate [rad/s]
    q = state[4]  # pitch_rate [rad/s]
    r = state[5]  # yaw_rate [rad/s]
    q_0 = state[6]  # attitude_quaternion_0 [1]
    q_1 = state[7]  # attitude_quaternion_1 [1]
    q_2 = state[8]  # attitude_quaternion_2 [1]
    q_3 = state[9]  # attitude_quaternion_3 [1]
    z_E = state[12]  # down_position [m]
    beta_0 = state[13]  # coning [rad]
    beta_1c = state[14]  # longitudinal_flapping [rad]
    beta_1s = state[15]  # lateral_flapping [rad]
    beta_0_dot = state[16]  # coning_rate [rad/s]
    beta_1c_dot = state[17]  # longitudinal_flapping_rate [rad/s]
    beta_1s_dot = state[18]  # lateral_flapping_rate [rad/s]
    lambda_0 = state[19]  # uniform_inflow [1]
    lambda_1s = state[20]  # lateral_inflow [1]
    lambda_1c = state[21]  # longitudinal_inflow [1]
    lambda_0T = state[22]  # tail_rotor_inflow [1]
    Omega = state[23]  # rotor_speed [rad/s]
    Q_e = state[24]  # engine_torque [N*m]
    x_gov = state[25]  # governor_integral [rad]
    theta_0 = state[26]  # collective_pitch [rad]
    theta_1s = state[27]  # longitudinal_cyclic [rad]
    theta_1c = state[28]  # lateral_cyclic [rad]
    theta_0T = state[29]  # tail_rotor_collective [rad]
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    M_a = params[0]  # mass [kg]
    I_xx = params[1]  # roll_inertia [kg*m^2]
    I_yy = params[2]  # pitch_inertia [kg*m^2]
    I_zz = params[3]  # yaw_inertia [kg*m^2]
    I_xz = params[4]  # roll_yaw_product_of_inertia [kg*m^2]
    g = params[5]  # gravity [m/s^2]
    h_G = params[6]  # ground_elevation [m]
    R = params[7]  # rotor_radius [m]
    Omega_0 = params[8]  # nominal_rotor_speed [rad/s]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    l_T = params[120]  # tail_rotor_arm [m]
    h_T = params[121]  # tail_rotor_height [m]
    I_R = params[125]  # drivetrain_inertia [kg*m^2]
    tau_e = params[126]  # engine_time_constant [s]
    omega_gov = params[127]  # governor_bandwidth [rad/s]
    zeta_gov = params[128]  # governor_damping_ratio [1]
    tau_act = params[130]  # actuator_time_constant [s]
    K_p_sas = params[131]  # roll_rate_feedback [s]
    K_q_sas = params[132]  # pitch_rate_feedback [s]
    K_r_sas = params[133]  # yaw_rate_feedback [s]
    K_theta_sas = params[134]  # pitch_attitude_feedback [1]
    K_phi_sas = params[135]  # roll_attitude_feedback [1]
    Theta_sas = params[136]  # pitch_attitude_datum [rad]
    Phi_sas = params[137]  # roll_attitude_datum [rad]
    eta_e = params[146]  # engine_power_fraction [1]
    u_wH = params[173]  # wind_north_at_main_rotor [m/s]
    v_wH = params[174]  # wind_east_at_main_rotor [m/s]
    w_wH = params[175]  # wind_down_at_main_rotor [m/s]
    u_wT = params[176]  # wind_north_at_tail_rotor [m/s]
    v_wT = params[177]  # wind_east_at_tail_rotor [m/s]
    w_wT = params[178]  # wind_down_at_tail_rotor [m/s]
    u_wF = params[179]  # wind_north_at_fuselage [m/s]
    v_wF = params[180]  # wind_east_at_fuselage [m/s]
    w_wF = params[181]  # wind_down_at_fuselage [m/s]
    u_wE = params[182]  # wind_north_at_empennage [m/s]
    v_wE = params[183]  # wind_east_at_empennage [m/s]
    w_wE = params[184]  # wind_down_at_empennage [m/s]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    tmp0 = (q_2*q_2)
    tmp1 = -tmp0
    tmp2 = (q_3*q_3)
    tmp3 = -tmp2
    tmp4 = (q_0*q_0)
    tmp5 = (q_1*q_1)
    tmp6 = tmp4 + tmp5
    tmp7 = tmp1 + tmp3 + tmp6
    tmp8 = 1.0/((tmp0 + tmp2 + tmp6))
    tmp9 = tmp8*u_wH
    tmp10 = 2.0*q_0
    tmp11 = q_3*tmp10
    tmp12 = 2.0*q_1
    tmp13 = q_2*tmp12 + tmp11
    tmp14 = tmp8*v_wH
    tmp15 = q_2*tmp10
    tmp16 = 2.0*q_1*q_3 - tmp15
    tmp17 = tmp8*w_wH
    tmp18 = 2.0*q_1*q_2 - tmp11
    tmp19 = tmp4 - tmp5
    tmp20 = tmp0 + tmp19 + tmp3
    tmp21 = q_1*tmp10
    tmp22 = 2.0*q_2*q_3 + tmp21
    tmp23 = q_3*tmp12 + tmp15
    tmp24 = 2.0*q_2*q_3 - tmp21
    tmp25 = tmp1 + tmp19 + tmp2
    tmp26 = tmp8*u_wT
    tmp27 = tmp8*v_wT
    tmp28 = tmp8*w_wT
    tmp29 = tmp8*u_wF
    tmp30 = tmp8*v_wF
    tmp31 = tmp8*w_wF
    tmp32 = tmp8*u_wE
    tmp33 = tmp8*v_wE
    tmp34 = tmp8*w_wE
    u_wbH = tmp13*tmp14 + tmp16*tmp17 + tmp7*tmp9
    v_wbH = tmp14*tmp20 + tmp17*tmp22 + tmp18*tmp9
    w_wbH = tmp14*tmp24 + tmp17*tmp25 + tmp23*tmp9
    u_wbT = tmp13*tmp27 + tmp16*tmp28 + tmp26*tmp7
    v_wbT = tmp18*tmp26 + tmp20*tmp27 + tmp22*tmp28
    w_wbT = tmp23*tmp26 + tmp24*tmp27 + tmp25*tmp28
    u_wbF = tmp13*tmp30 + tmp16*tmp31 + tmp29*tmp7
    v_wbF = tmp18*tmp29 + tmp20*tmp30 + tmp22*tmp31
    w_wbF = tmp23*tmp29 + tmp24*tmp30 + tmp25*tmp31
    u_wbE = tmp13*tmp33 + tmp16*tmp34 + tmp32*tmp7
    v_wbE = tmp18*tmp32 + tmp20*tmp33 + tmp22*tmp34
    w_wbE = tmp23*tmp32 + tmp24*tmp33 + tmp25*tmp34
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    tmp35 = (q_2*q_2)
    tmp36 = (q_3*q_3)
    tmp37 = (q_0*q_0)
    tmp38 = (q_1*q_1)
    tmp39 = tmp37 + tmp38
    tmp40 = 1.0/((tmp35 + tmp36 + tmp39))
    tmp41 = -tmp35
    tmp42 = -tmp36
    tmp43 = 2.0*q_0
    tmp44 = q_3*tmp43
    tmp45 = 2.0*q_1
    tmp46 = q_2*tmp43
    tmp47 = tmp37 - tmp38
    tmp48 = q_1*tmp43
    C_11 = tmp40*(tmp39 + tmp41 + tmp42)
    C_12 = tmp40*(q_2*tmp45 + tmp44)
    C_13 = tmp40*(2.0*q_1*q_3 - tmp46)
    C_21 = tmp40*(2.0*q_1*q_2 - tmp44)
    C_22 = tmp40*(tmp35 + tmp42 + tmp47)
    C_23 = tmp40*(2.0*q_2*q_3 + tmp48)
    C_31 = tmp40*(q_3*tmp45 + tmp46)
    C_32 = tmp40*(2.0*q_2*q_3 - tmp48)
    C_33 = tmp40*(tmp36 + tmp41 + tmp47)
    # --- stage: Phi_fb, Theta_fb
    tmp49 = (q_1*q_1)
    tmp50 = (q_2*q_2)
    tmp51 = (q_0*q_0) + (q_3*q_3)
    tmp52 = tmp49 + tmp50 + tmp51
    tmp53 = 1.0/(tmp52)
    tmp54 = 2.0*q_0
    tmp55 = q_1*tmp54 + 2.0*q_2*q_3
    tmp56 = -tmp49 - tmp50 + tmp51
    tmp57 = 1.0/(tmp52*tmp52)
    Phi_fb = math.atan2(tmp53*tmp55, tmp53*tmp56)
    Theta_fb = math.atan2(-tmp53*(2.0*q_1*q_3 - q_2*tmp54), math.sqrt((tmp55*tmp55)*tmp57 + (tmp56*tmp56)*tmp57))
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    tmp58 = (q_1*q_1)
    tmp59 = (q_2*q_2)
    tmp60 = (q_0*q_0) + (q_3*q_3)
    tmp61 = 1.0/((tmp58 + tmp59 + tmp60))
    tmp62 = -tmp58 - tmp59 + tmp60
    tmp63 = -2.0*q_0*q_2 + 2.0*q_1*q_3
    tmp64 = math.cos(gamma_s)
    tmp65 = math.sin(gamma_s)
    tmp66 = -u
    tmp67 = -h_R*q - tmp66
    tmp68 = q*x_cg + w
    tmp69 = 1.0/(Omega)
    tmp70 = tmp69/R
    tmp71 = tmp69/(R_T*g_T)
    rho = 1.22500001812429*(2.25576956446295e-5*z_E + 1.0)**4.25587981271668
    R_over_h = ((2.0) if (R > -2.0*h_G + 2.0*h_R*tmp61*tmp62 + 2.0*tmp61*tmp63*x_cg - 2.0*z_E) else (R/(-h_G + h_R*tmp61*tmp62 + tmp61*tmp63*x_cg - z_E)))
    mu_x = tmp70*(tmp64*tmp67 - tmp64*u_wbH + tmp65*tmp68 - tmp65*w_wbH)
    mu_y = tmp70*(h_R*p - r*x_cg + v - v_wbH)
    mu_z = tmp70*(tmp64*tmp68 - tmp64*w_wbH - tmp65*tmp67 + tmp65*u_wbH)
    p_bar_h = tmp69*(p*tmp64 + r*tmp65)
    q_bar_h = q*tmp69
    r_bar_h = tmp69*(-p*tmp65 + r*tmp64)
    beta_0_p = beta_0_dot*tmp69
    beta_1c_p = beta_1c_dot*tmp69
    beta_1s_p = beta_1s_dot*tmp69
    mu_xT = tmp71*(-h_T*q - tmp66 - u_wbT)
    mu_yT = tmp71*(l_T*q + w - w_wbT)
    mu_zT = tmp71*(-h_T*p + l_T*r - v + v_wbT)
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    (
        C_T, C_TT,
    ) = _stage_C_T(
        params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
        lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
        theta_0T, theta_1c, theta_1s,
    )
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    ) = _stage_C_L_aero(
        params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT,
        beta_1s_p, delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y,
        mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
    )
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    ) = _stage_Q_R(
        params, C_Q, C_QT, L_h, M_h, Omega, rho,
    )
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    ) = _stage_X_fuselage(
        params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF,
        w, w_wbE, w_wbF,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: X, Y, Z, L, M, N
    (
        X, Y, Z, L, M, N,
    ) = _stage_X(
        params, C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, C_H, C_T, C_TT, C_Y, F_n1,
        F_n2, F_n3, F_n4, L_fin, L_fuselage, L_hb, L_tailplane, M_fin, M_fuselage, M_hb,
        M_tailplane, N_fin, N_fuselage, N_hb, N_tailplane, Omega, Q_T, Q_e, X_fin, X_fuselage,
        X_tailplane, Y_fin, Y_fuselage, Y_tailplane, Z_fin, Z_fuselage, Z_tailplane, p, q, r, rho,
        u, v, w,
    )
    # --- stage: u_dot, v_dot, w_dot, p_dot, q_dot, r_dot
    tmp72 = 1.0/(M_a)
    tmp73 = 2.0*q_0
    tmp74 = (q_1*q_1)
    tmp75 = (q_2*q_2)
    tmp76 = (q_0*q_0) + (q_3*q_3)
    tmp77 = g/(tmp74 + tmp75 + tmp76)
    tmp78 = (I_xz*I_xz)
    tmp79 = 1.0/((I_xx*I_zz - tmp78))
    tmp80 = q*r
    tmp81 = p*q
    tmp82 = I_xz*tmp81
    tmp83 = I_yy*tmp80
    tmp84 = I_xz*tmp80
    u_dot = X*tmp72 - q*w + r*v + tmp77*(2.0*q_1*q_3 - q_2*tmp73)
    v_dot = Y*tmp72 + p*w - r*u + tmp77*(q_1*tmp73 + 2.0*q_2*q_3)
    w_dot = Z*tmp72 - p*v + q*u + tmp77*(-tmp74 - tmp75 + tmp76)
    p_dot = tmp79*(I_xx*tmp82 + I_xz*N - I_yy*tmp82 - (I_zz*I_zz)*tmp80 + I_zz*L + I_zz*tmp82 + I_zz*tmp83 - tmp78*tmp80)
    q_dot = -(I_xx*p*r + I_xz*(p*p) - I_xz*(r*r) - I_zz*p*r - M)/I_yy
    r_dot = tmp79*((I_xx*I_xx)*tmp81 - I_xx*I_yy*tmp81 + I_xx*N - I_xx*tmp84 + I_xz*L + I_xz*tmp83 - I_zz*tmp84 + tmp78*tmp81)
    # --- stage: p_bar_h_p, q_bar_h_p
    (
        p_bar_h_p, q_bar_h_p,
    ) = _stage_p_bar_h_p(
        params, Omega, p_dot, q_dot, r_dot,
    )
    # --- outputs
    tmp85 = (1.0/2.0)*p
    tmp86 = (1.0/2.0)*q_2
    tmp87 = (1.0/2.0)*q_3
    tmp88 = (q_2*q_2)
    tmp89 = (q_3*q_3)
    tmp90 = (q_0*q_0)
    tmp91 = (q_1*q_1)
    tmp92 = tmp90 + tmp91
    tmp93 = tmp88 + tmp89 + tmp92
    tmp94 = 1.0 - tmp93
    tmp95 = (1.0/2.0)*q
    tmp96 = (1.0/2.0)*r
    tmp97 = -tmp88
    tmp98 = -tmp89
    tmp99 = 1.0/(tmp93)
    tmp100 = tmp99*u
    tmp101 = 2.0*q_0
    tmp102 = q_3*tmp101
    tmp103 = tmp99*v
    tmp104 = q_2*tmp101
    tmp105 = 2.0*q_1
    tmp106 = tmp99*w
    tmp107 = tmp90 - tmp91
    tmp108 = q_1*tmp101
    tmp109 = (Omega*Omega)
    tmp110 = 1.0/(I_beta)
    tmp111 = K_beta*tmp110/tmp109
    tmp112 = (R*R*R*R)
    tmp113 = a_0*c*rho*tmp110*tmp112
    tmp114 = (1.0/6.0)*tmp113
    tmp115 = (1.0/8.0)*tmp113
    tmp116 = theta_0*tmp115
    tmp117 = theta_tw*tmp113
    tmp118 = mu_x*tmp113
    tmp119 = (1.0/12.0)*tmp118
    tmp120 = mu_x*tmp114
    tmp121 = (mu_x*mu_x)
    tmp122 = (mu_y*mu_y)
    tmp123 = (1.0/12.0)*tmp117
    tmp124 = mu_y*s_Omega
    tmp125 = tmp113*tmp124
    tmp126 = (1.0/12.0)*tmp125
    tmp127 = tmp114*tmp124
    tmp128 = p_bar_h*s_Omega
    tmp129 = mu_x*tmp124
    tmp130 = tmp115*tmp129
    tmp131 = (1.0/16.0)*tmp113
    tmp132 = tmp122*tmp131
    tmp133 = tmp121*tmp131
    tmp134 = theta_1c*tmp115
    tmp135 = (3.0/16.0)*tmp113
    tmp136 = (1.0/4.0)*tmp125
    tmp137 = (1.0/3.0)*theta_0
    tmp138 = (1.0/4.0)*tmp117
    tmp139 = theta_1s*tmp115
    tmp140 = (1.0/4.0)*tmp118
    tmp141 = (lambda_0*lambda_0)
    tmp142 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp143 = tmp121 + tmp122
    tmp144 = tmp143/tmp142
    tmp145 = 1.0 - ((0.0) if (tmp144 <= 0.0) else (1.0) if (tmp144 >= 9.0/16.0) else ((256.0/27.0)*(tmp143*tmp143)/(tmp142*tmp142) - 8192.0/729.0*(tmp143*tmp143*tmp143)/(tmp142*tmp142*tmp142)))
    tmp146 = lambda_0*mu_z/(tmp141 + 1.0/1000000000000000000000000.0)
    tmp147 = 2.0*tmp146 - 3.0
    tmp148 = (tmp146 <= 3.0/20.0)
    tmp149 = (tmp146 >= 7.0/20.0)
    tmp150 = 5.0*tmp146 - 3.0/4.0
    tmp151 = -2.0*(tmp150*tmp150*tmp150) + 3.0*(tmp150*tmp150)
    tmp152 = ((lambda_0 - mu_z)*(lambda_0 - mu_z)) + 1.0/1000000000000000000000000.0
    tmp153 = tmp141*(tmp145*tmp145)*((1.0 - ((0.0) if (tmp146 <= 3.0/2.0) else (1.0) if (tmp146 >= 2.0) else (-2.0*(tmp147*tmp147*tmp147) + 3.0*(tmp147*tmp147))))*(1.0 - ((0.0) if (tmp146 <= 3.0/2.0) else (1.0) if (tmp146 >= 2.0) else (-2.0*(tmp147*tmp147*tmp147) + 3.0*(tmp147*tmp147)))))*((0.0) if tmp148 else (1.0) if tmp149 else ((tmp151*tmp151))) + tmp152
    tmp154 = math.sqrt(tmp153)
    tmp155 = math.sqrt(tmp143 + tmp153)
    tmp156 = tmp154 + tmp155
    tmp157 = 1.0/(tmp156*tmp156)
    tmp158 = tmp121*tmp157
    tmp159 = tmp122*tmp157
    tmp160 = tmp158 + tmp159
    tmp161 = 4096.0*tmp158
    tmp162 = (math.pi*math.pi)
    tmp163 = 225.0*tmp162
    tmp164 = tmp158*tmp163 - tmp161 + 4096.0
    tmp165 = 4096.0*tmp159
    tmp166 = tmp159*tmp163 - tmp165
    tmp167 = 1.0/((tmp164 + tmp166))
    tmp168 = tmp146 - 2.0
    tmp169 = tmp145*(1.0 - ((0.0) if (tmp146 <= 2.0) else (1.0) if (tmp146 >= 3.0) else (-2.0*(tmp168*tmp168*tmp168) + 3.0*(tmp168*tmp168))))*((0.0) if tmp148 else (1.0) if tmp149 else (tmp151))
    tmp170 = ((2.0*((tmp146 - 1.0)*(tmp146 - 1.0))) if (tmp146 < 1.0) else (0.0))
    tmp171 = ((3.0*tmp146 + 1.0)*(3.0*tmp146 + 1.0))
    tmp172 = tmp167*((1.0/2.0)*tmp169*((1.0/2.0)*tmp170 + (1.0/49.0)*tmp171 + (1.0/2.0)*math.sqrt(((tmp170 - 2.0/49.0*tmp171)*(tmp170 - 2.0/49.0*tmp171)) + 1.0/2500.0))*abs(lambda_0) + (1.0 - tmp169)*math.sqrt(tmp143 + tmp152))
    tmp173 = 960.0*math.pi/tmp156
    tmp174 = mu_x*tmp173
    tmp175 = tmp124*tmp173
    tmp176 = math.pi*Omega
    tmp177 = (3.0/8.0)*tmp176
    tmp178 = tmp167*(lambda_0*tmp154/tmp155 + tmp155)
    tmp179 = (1.0/2.0)*tmp178/(tmp160 + 1.0)
    tmp180 = lambda_1s*tmp179
    tmp181 = lambda_0*tmp178
    tmp182 = lambda_1c*tmp179
    tmp183 = tmp129*tmp157*(225.0*tmp162 - 8192.0)
    tmp184 = (45.0/16.0)*tmp176
    tmp185 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp186 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp187 = tmp185/tmp186
    tmp188 = lambda_0T*mu_zT/((lambda_0T*lambda_0T) + 1.0/1000000000000000000000000.0)
    tmp189 = tmp188 - 2.0
    tmp190 = 5.0*tmp188 - 3.0/4.0
    tmp191 = (1.0 - ((0.0) if (tmp187 <= 0.0) else (1.0) if (tmp187 >= 9.0/16.0) else (-8192.0/729.0*(tmp185*tmp185*tmp185)/(tmp186*tmp186*tmp186) + (256.0/27.0)*(tmp185*tmp185)/(tmp186*tmp186))))*(1.0 - ((0.0) if (tmp188 <= 2.0) else (1.0) if (tmp188 >= 3.0) else (-2.0*(tmp189*tmp189*tmp189) + 3.0*(tmp189*tmp189))))*((0.0) if (tmp188 <= 3.0/20.0) else (1.0) if (tmp188 >= 7.0/20.0) else (-2.0*(tmp190*tmp190*tmp190) + 3.0*(tmp190*tmp190)))
    tmp192 = ((2.0*((tmp188 - 1.0)*(tmp188 - 1.0))) if (tmp188 < 1.0) else (0.0))
    tmp193 = ((3.0*tmp188 + 1.0)*(3.0*tmp188 + 1.0))
    tmp194 = -Omega + Omega_0
    tmp195 = 1.0/(tau_act)
    x_dot[0] = u_dot  # u_dot
    x_dot[1] = v_dot  # v_dot
    x_dot[2] = w_dot  # w_dot
    x_dot[3] = p_dot  # p_dot
    x_dot[4] = q_dot  # q_dot
    x_dot[5] = r_dot  # r_dot
    x_dot[6] = -q*tmp86 + q_0*tmp94 - q_1*tmp85 - r*tmp87  # q_0_dot
    x_dot[7] = -q*tmp87 + q_0*tmp85 + q_1*tmp94 + r*tmp86  # q_1_dot
    x_dot[8] = q_0*tmp95 - q_1*tmp96 + q_2*tmp94 + q_3*tmp85  # q_2_dot
    x_dot[9] = q_0*tmp96 + q_1*tmp95 - q_2*tmp85 + q_3*tmp94  # q_3_dot
    x_dot[10] = tmp100*(tmp92 + tmp97 + tmp98) + tmp103*(2.0*q_1*q_2 - tmp102) + tmp106*(q_3*tmp105 + tmp104)  # x_E_dot
    x_dot[11] = tmp100*(q_2*tmp105 + tmp102) + tmp103*(tmp107 + tmp88 + tmp98) + tmp106*(2.0*q_2*q_3 - tmp108)  # y_E_dot
    x_dot[12] = tmp100*(2.0*q_1*q_3 - tmp104) + tmp103*(2.0*q_2*q_3 + tmp108) + tmp106*(tmp107 + tmp89 + tmp97)  # z_E_dot
    x_dot[13] = beta_0_dot  # beta_0_dot
    x_dot[14] = beta_1c_dot  # beta_1c_dot
    x_dot[15] = beta_1s_dot  # beta_1s_dot
    x_dot[16] = tmp109*(-beta_0*(tmp111 + 1.0) - beta_0_p*tmp115 - beta_1c_p*tmp126 - beta_1s_p*tmp119 - lambda_0*tmp114 - lambda_1c*tmp126 - lambda_1s*tmp119 + mu_z*tmp114 + q_bar_h*tmp126 + theta_1c*tmp127 + theta_1s*tmp120 + tmp116*tmp121 + tmp116*tmp122 + tmp116 + (1.0/10.0)*tmp117 + tmp119*tmp128 + tmp121*tmp123 + tmp122*tmp123)  # beta_0_dot_dot
    x_dot[17] = tmp109*(-beta_0*tmp120 - beta_0_p*tmp127 - beta_1c*(tmp111 + tmp130) - beta_1c_p*tmp115 - beta_1s*(tmp115 - tmp132 + tmp133) - 2.0*beta_1s_p - lambda_0*tmp136 - lambda_1c*tmp115 + mu_z*tmp136 + q_bar_h*tmp115 + q_bar_h_p + theta_1c*tmp122*tmp135 + theta_1c*tmp133 + tmp124*tmp138 + tmp125*tmp137 + 2.0*tmp128 + tmp129*tmp139 + tmp134)  # beta_1c_dot_dot
    x_dot[18] = tmp109*(beta_0*tmp127 - beta_0_p*tmp120 - beta_1c*((1.0/16.0)*a_0*c*rho*tmp110*tmp112*tmp121 - tmp115 - tmp132) + 2.0*beta_1c_p - beta_1s*(tmp111 - tmp130) - beta_1s_p*tmp115 - lambda_0*tmp140 - lambda_1s*tmp115 + mu_x*tmp138 + mu_z*tmp140 + p_bar_h_p*s_Omega - 2.0*q_bar_h + theta_1s*tmp121*tmp135 + theta_1s*tmp132 + tmp115*tmp128 + tmp118*tmp137 + tmp129*tmp134 + tmp139)  # beta_1s_dot_dot
    x_dot[19] = tmp177*(-C_T*(R_over_h*R_over_h)*tmp141/(16.0*tmp121 + 16.0*tmp122 + 16.0*tmp141 + 1.0/62500000000000000000000.0) + C_T + 8192.0*lambda_0*tmp172*(tmp160 - 1.0) - lambda_1c*tmp172*tmp174 + lambda_1s*tmp172*tmp175)  # lambda_0_dot
    x_dot[20] = -tmp184*(C_L_aero*s_Omega + tmp175*tmp181 + tmp180*(tmp164 + tmp165) + tmp182*tmp183)  # lambda_1s_dot
    x_dot[21] = -tmp184*(C_M_aero - tmp174*tmp181 + tmp180*tmp183 + tmp182*(tmp161 + tmp166 + 4096.0))  # lambda_1c_dot
    x_dot[22] = g_T*tmp177*(C_TT - lambda_0T*(tmp191*((1.0/2.0)*tmp192 + (1.0/49.0)*tmp193 + (1.0/2.0)*math.sqrt(((tmp192 - 2.0/49.0*tmp193)*(tmp192 - 2.0/49.0*tmp193)) + 1.0/2500.0))*abs(lambda_0T) + 2.0*(1.0 - tmp191)*math.sqrt(tmp185 + ((lambda_0T - mu_zT)*(lambda_0T - mu_zT)) + 1.0/1000000000000000000000000.0)))  # lambda_0T_dot
    x_dot[23] = (-Q_R - Q_T*g_T + Q_e)/I_R  # Omega_dot
    x_dot[24] = (-Q_e + eta_e*(I_R*(omega_gov*omega_gov)*x_gov + 2.0*I_R*omega_gov*tmp194*zeta_gov))/tau_e  # Q_e_dot
    x_dot[25] = tmp194  # x_gov_dot
    x_dot[26] = tmp195*(-theta_0 + theta_0_d)  # theta_0_dot
    x_dot[27] = tmp195*(-K_q_sas*q - K_theta_sas*(Theta_fb - Theta_sas) - theta_1s + theta_1s_d)  # theta_1s_dot
    x_dot[28] = tmp195*(s_Omega*(K_p_sas*p + K_phi_sas*(Phi_fb - Phi_sas)) - theta_1c + theta_1c_d)  # theta_1c_dot
    x_dot[29] = tmp195*(K_r_sas*r - theta_0T + theta_0T_d)  # theta_0T_dot


@njit(cache=True, fastmath=True)
def aircraft_jacobian(state, demand, params, x_dot, A, B):
    """State derivative of the whole aircraft and its exact Jacobians A = df/dx, B = df/du.

    Reference: Padfield Sec. 4.3 (linearisation) of the Sec. 3.3 model; derivation.jacobian

    Args:
        state: (29,) float64; aircraft state (layouts.AIRCRAFT_STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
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
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
            [0] theta_0_d [rad]: main-rotor collective blade-pitch demand
            [1] theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
            [2] theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
            [3] theta_0T_d [rad]: tail-rotor collective blade-pitch demand
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [1] I_xx [kg*m^2]: moment of inertia about body x through the cg
            [2] I_yy [kg*m^2]: moment of inertia about body y through the cg
            [3] I_zz [kg*m^2]: moment of inertia about body z through the cg
            [4] I_xz [kg*m^2]: product of inertia: integral of x z dm
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [8] Omega_0 [rad/s]: nominal (governed) main-rotor speed
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [125] I_R [kg*m^2]: rotors, transmission and engine about the shaft
            [126] tau_e [s]: lag of engine torque behind its demand
            [127] omega_gov [rad/s]: natural frequency of the speed loop
            [128] zeta_gov [1]: damping ratio of the speed loop
            [130] tau_act [s]: first-order blade-pitch actuator lag
            [131] K_p_sas [s]: lateral cyclic per roll rate (0: off)
            [132] K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
            [133] K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
            [134] K_theta_sas [1]: longitudinal cyclic per pitch error
            [135] K_phi_sas [1]: lateral cyclic per roll error
            [136] Theta_sas [rad]: pitch attitude the feedback holds
            [137] Phi_sas [rad]: roll attitude the feedback holds
            [146] eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        x_dot: (29,) float64, written: d x / dt, layouts.AIRCRAFT_STATE
        A: (29, 29) float64, written: d x_dot / d x
        B: (29, 4) float64, written: d x_dot / d demand

    Operations after cse: 20252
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
    theta_0_d = demand[0]  # collective_pitch [rad]
    theta_1s_d = demand[1]  # longitudinal_cyclic [rad]
    theta_1c_d = demand[2]  # lateral_cyclic [rad]
    theta_0T_d = demand[3]  # tail_rotor_collective [rad]
    M_a = params[0]  # mass [kg]
    I_xx = params[1]  # roll_inertia [kg*m^2]
    I_yy = params[2]  # pitch_inertia [kg*m^2]
    I_zz = params[3]  # yaw_inertia [kg*m^2]
    I_xz = params[4]  # roll_yaw_product_of_inertia [kg*m^2]
    g = params[5]  # gravity [m/s^2]
    h_G = params[6]  # ground_elevation [m]
    R = params[7]  # rotor_radius [m]
    Omega_0 = params[8]  # nominal_rotor_speed [rad/s]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    delta_2 = params[14]  # profile_drag_thrust_factor [1]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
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
    s_ft = params[50]  # fuselage_data_form [1]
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
    S_tp = params[96]  # tailplane_area [m^2]
    a_tp = params[97]  # tailplane_lift_curve_slope [1/rad]
    c_tp3 = params[98]  # tailplane_lift_cubic [1/rad^2]
    alpha_0tp = params[99]  # tailplane_incidence [rad]
    l_tp = params[100]  # tailplane_arm [m]
    h_tp = params[101]  # tailplane_height [m]
    C_Ntp = params[102]  # tailplane_flat_plate_coefficient [1]
    k_tp = params[103]  # tailplane_downwash_factor [1]
    S_fn = params[104]  # fin_area [m^2]
    a_fn = params[105]  # fin_lift_curve_slope [1/rad]
    c_fn3 = params[106]  # fin_lift_cubic [1/rad^2]
    beta_0fn = params[107]  # fin_incidence [rad]
    l_fn = params[108]  # fin_arm [m]
    h_fn = params[109]  # fin_height [m]
    C_Nfn = params[110]  # fin_flat_plate_coefficient [1]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    N_bT = params[115]  # tail_rotor_blade_count [1]
    c_T = params[116]  # tail_rotor_chord [m]
    a_0T = params[117]  # tail_rotor_lift_curve_slope [1/rad]
    delta_2T = params[119]  # tail_rotor_profile_drag_thrust_factor [1]
    l_T = params[120]  # tail_rotor_arm [m]
    h_T = params[121]  # tail_rotor_height [m]
    k_fin = params[122]  # fin_blockage [1]
    I_betaT = params[123]  # tail_rotor_flap_inertia [kg*m^2]
    delta_3T = params[124]  # tail_rotor_delta_3 [rad]
    I_R = params[125]  # drivetrain_inertia [kg*m^2]
    tau_e = params[126]  # engine_time_constant [s]
    omega_gov = params[127]  # governor_bandwidth [rad/s]
    zeta_gov = params[128]  # governor_damping_ratio [1]
    tau_act = params[130]  # actuator_time_constant [s]
    K_p_sas = params[131]  # roll_rate_feedback [s]
    K_q_sas = params[132]  # pitch_rate_feedback [s]
    K_r_sas = params[133]  # yaw_rate_feedback [s]
    K_theta_sas = params[134]  # pitch_attitude_feedback [1]
    K_phi_sas = params[135]  # roll_attitude_feedback [1]
    Theta_sas = params[136]  # pitch_attitude_datum [rad]
    Phi_sas = params[137]  # roll_attitude_datum [rad]
    eta_e = params[146]  # engine_power_fraction [1]
    eta_T = params[147]  # tail_rotor_drive_fraction [1]
    x_c1 = params[148]  # contact_1_forward [m]
    y_c1 = params[149]  # contact_1_starboard [m]
    z_c1 = params[150]  # contact_1_below [m]
    K_c1 = params[151]  # contact_1_stiffness [N/m]
    C_c1 = params[152]  # contact_1_damping [N*s/m]
    mu_c1 = params[153]  # contact_1_friction [1]
    x_c2 = params[154]  # contact_2_forward [m]
    y_c2 = params[155]  # contact_2_starboard [m]
    z_c2 = params[156]  # contact_2_below [m]
    K_c2 = params[157]  # contact_2_stiffness [N/m]
    C_c2 = params[158]  # contact_2_damping [N*s/m]
    mu_c2 = params[159]  # contact_2_friction [1]
    x_c3 = params[160]  # contact_3_forward [m]
    y_c3 = params[161]  # contact_3_starboard [m]
    z_c3 = params[162]  # contact_3_below [m]
    K_c3 = params[163]  # contact_3_stiffness [N/m]
    C_c3 = params[164]  # contact_3_damping [N*s/m]
    mu_c3 = params[165]  # contact_3_friction [1]
    x_c4 = params[166]  # contact_4_forward [m]
    y_c4 = params[167]  # contact_4_starboard [m]
    z_c4 = params[168]  # contact_4_below [m]
    K_c4 = params[169]  # contact_4_stiffness [N/m]
    C_c4 = params[170]  # contact_4_damping [N*s/m]
    mu_c4 = params[171]  # contact_4_friction [1]
    V_c = params[172]  # contact_friction_speed [m/s]
    u_wH = params[173]  # wind_north_at_main_rotor [m/s]
    v_wH = params[174]  # wind_east_at_main_rotor [m/s]
    w_wH = params[175]  # wind_down_at_main_rotor [m/s]
    u_wT = params[176]  # wind_north_at_tail_rotor [m/s]
    v_wT = params[177]  # wind_east_at_tail_rotor [m/s]
    w_wT = params[178]  # wind_down_at_tail_rotor [m/s]
    u_wF = params[179]  # wind_north_at_fuselage [m/s]
    v_wF = params[180]  # wind_east_at_fuselage [m/s]
    w_wF = params[181]  # wind_down_at_fuselage [m/s]
    u_wE = params[182]  # wind_north_at_empennage [m/s]
    v_wE = params[183]  # wind_east_at_empennage [m/s]
    w_wE = params[184]  # wind_down_at_empennage [m/s]
    # --- stage: c0_0, c0_1, c0_2
    c0_0 = math.sin(Theta)
    c0_1 = math.cos(Psi)
    c0_2 = math.cos(Theta)
    # --- stage: c0_3, c0_4
    c0_3 = c0_1*c0_2
    c0_4 = math.sin(Psi)
    # --- stage: c0_5, c0_6, c0_7
    c0_5 = c0_2*c0_4
    c0_6 = math.cos(Phi)
    c0_7 = math.sin(Phi)
    # --- stage: c0_8
    c0_8 = c0_1*c0_7
    # --- stage: c0_9, c0_10, c0_11
    c0_9 = c0_0*c0_8 - c0_4*c0_6
    c0_10 = c0_1*c0_6
    c0_11 = c0_4*c0_7
    # --- stage: c0_12, c0_13, c0_14, c0_15, c0_16, c0_17, ... (7 entries)
    c0_12 = c0_0*c0_11 + c0_10
    c0_13 = c0_2*w_wH
    c0_14 = c0_0*c0_10 + c0_11
    c0_15 = c0_0*c0_4*c0_6 - c0_8
    c0_16 = c0_2*w_wT
    c0_17 = c0_2*w_wF
    c0_18 = c0_2*w_wE
    # --- stage: d_c0_0__Theta, d_c0_1__Psi, d_c0_2__Theta
    d_c0_0__Theta = math.cos(Theta)
    d_c0_1__Psi = -math.sin(Psi)
    d_c0_2__Theta = -math.sin(Theta)
    # --- stage: d_c0_3__Theta, d_c0_3__Psi, d_c0_4__Psi, d_c0_5__Theta
    d_c0_3__Theta = c0_1*d_c0_2__Theta
    d_c0_3__Psi = c0_2*d_c0_1__Psi
    d_c0_4__Psi = math.cos(Psi)
    d_c0_5__Theta = c0_4*d_c0_2__Theta
    # --- stage: d_c0_5__Psi, d_c0_6__Phi, d_c0_7__Phi
    d_c0_5__Psi = c0_2*d_c0_4__Psi
    d_c0_6__Phi = -math.sin(Phi)
    d_c0_7__Phi = math.cos(Phi)
    # --- stage: d_c0_8__Phi, d_c0_8__Psi
    d_c0_8__Phi = c0_1*d_c0_7__Phi
    d_c0_8__Psi = c0_7*d_c0_1__Psi
    # --- stage: d_c0_9__Phi, d_c0_9__Theta, d_c0_9__Psi, d_c0_10__Phi, d_c0_10__Psi, d_c0_11__Phi, ... (7 entries)
    d_c0_9__Phi = c0_0*d_c0_8__Phi - c0_4*d_c0_6__Phi
    d_c0_9__Theta = c0_8*d_c0_0__Theta
    d_c0_9__Psi = c0_0*d_c0_8__Psi - c0_6*d_c0_4__Psi
    d_c0_10__Phi = c0_1*d_c0_6__Phi
    d_c0_10__Psi = c0_6*d_c0_1__Psi
    d_c0_11__Phi = c0_4*d_c0_7__Phi
    d_c0_11__Psi = c0_7*d_c0_4__Psi
    # --- stage: d_c0_12__Phi, d_c0_12__Theta, d_c0_12__Psi, d_c0_13__Theta, d_c0_14__Phi, d_c0_14__Theta, ... (13 entries)
    d_c0_12__Phi = c0_0*d_c0_11__Phi + d_c0_10__Phi
    d_c0_12__Theta = c0_11*d_c0_0__Theta
    d_c0_12__Psi = c0_0*d_c0_11__Psi + d_c0_10__Psi
    d_c0_13__Theta = d_c0_2__Theta*w_wH
    d_c0_14__Phi = c0_0*d_c0_10__Phi + d_c0_11__Phi
    d_c0_14__Theta = c0_10*d_c0_0__Theta
    d_c0_14__Psi = c0_0*d_c0_10__Psi + d_c0_11__Psi
    d_c0_15__Phi = c0_0*c0_4*d_c0_6__Phi - d_c0_8__Phi
    d_c0_15__Theta = c0_4*c0_6*d_c0_0__Theta
    d_c0_15__Psi = c0_0*c0_6*d_c0_4__Psi - d_c0_8__Psi
    d_c0_16__Theta = d_c0_2__Theta*w_wT
    d_c0_17__Theta = d_c0_2__Theta*w_wF
    d_c0_18__Theta = d_c0_2__Theta*w_wE
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    u_wbH = -c0_0*w_wH + c0_3*u_wH + c0_5*v_wH
    v_wbH = c0_12*v_wH + c0_13*c0_7 + c0_9*u_wH
    w_wbH = c0_13*c0_6 + c0_14*u_wH + c0_15*v_wH
    u_wbT = -c0_0*w_wT + c0_3*u_wT + c0_5*v_wT
    v_wbT = c0_12*v_wT + c0_16*c0_7 + c0_9*u_wT
    w_wbT = c0_14*u_wT + c0_15*v_wT + c0_16*c0_6
    u_wbF = -c0_0*w_wF + c0_3*u_wF + c0_5*v_wF
    v_wbF = c0_12*v_wF + c0_17*c0_7 + c0_9*u_wF
    w_wbF = c0_14*u_wF + c0_15*v_wF + c0_17*c0_6
    u_wbE = -c0_0*w_wE + c0_3*u_wE + c0_5*v_wE
    v_wbE = c0_12*v_wE + c0_18*c0_7 + c0_9*u_wE
    w_wbE = c0_14*u_wE + c0_15*v_wE + c0_18*c0_6
    # --- stage: d_u_wbH__Theta, d_u_wbH__Psi, d_v_wbH__Phi, d_v_wbH__Theta, d_v_wbH__Psi, d_w_wbH__Phi, ... (32 entries)
    d_u_wbH__Theta = -d_c0_0__Theta*w_wH + d_c0_3__Theta*u_wH + d_c0_5__Theta*v_wH
    d_u_wbH__Psi = d_c0_3__Psi*u_wH + d_c0_5__Psi*v_wH
    d_v_wbH__Phi = c0_13*d_c0_7__Phi + d_c0_12__Phi*v_wH + d_c0_9__Phi*u_wH
    d_v_wbH__Theta = c0_7*d_c0_13__Theta + d_c0_12__Theta*v_wH + d_c0_9__Theta*u_wH
    d_v_wbH__Psi = d_c0_12__Psi*v_wH + d_c0_9__Psi*u_wH
    d_w_wbH__Phi = c0_13*d_c0_6__Phi + d_c0_14__Phi*u_wH + d_c0_15__Phi*v_wH
    d_w_wbH__Theta = c0_6*d_c0_13__Theta + d_c0_14__Theta*u_wH + d_c0_15__Theta*v_wH
    d_w_wbH__Psi = d_c0_14__Psi*u_wH + d_c0_15__Psi*v_wH
    d_u_wbT__Theta = -d_c0_0__Theta*w_wT + d_c0_3__Theta*u_wT + d_c0_5__Theta*v_wT
    d_u_wbT__Psi = d_c0_3__Psi*u_wT + d_c0_5__Psi*v_wT
    d_v_wbT__Phi = c0_16*d_c0_7__Phi + d_c0_12__Phi*v_wT + d_c0_9__Phi*u_wT
    d_v_wbT__Theta = c0_7*d_c0_16__Theta + d_c0_12__Theta*v_wT + d_c0_9__Theta*u_wT
    d_v_wbT__Psi = d_c0_12__Psi*v_wT + d_c0_9__Psi*u_wT
    d_w_wbT__Phi = c0_16*d_c0_6__Phi + d_c0_14__Phi*u_wT + d_c0_15__Phi*v_wT
    d_w_wbT__Theta = c0_6*d_c0_16__Theta + d_c0_14__Theta*u_wT + d_c0_15__Theta*v_wT
    d_w_wbT__Psi = d_c0_14__Psi*u_wT + d_c0_15__Psi*v_wT
    d_u_wbF__Theta = -d_c0_0__Theta*w_wF + d_c0_3__Theta*u_wF + d_c0_5__Theta*v_wF
    d_u_wbF__Psi = d_c0_3__Psi*u_wF + d_c0_5__Psi*v_wF
    d_v_wbF__Phi = c0_17*d_c0_7__Phi + d_c0_12__Phi*v_wF + d_c0_9__Phi*u_wF
    d_v_wbF__Theta = c0_7*d_c0_17__Theta + d_c0_12__Theta*v_wF + d_c0_9__Theta*u_wF
    d_v_wbF__Psi = d_c0_12__Psi*v_wF + d_c0_9__Psi*u_wF
    d_w_wbF__Phi = c0_17*d_c0_6__Phi + d_c0_14__Phi*u_wF + d_c0_15__Phi*v_wF
    d_w_wbF__Theta = c0_6*d_c0_17__Theta + d_c0_14__Theta*u_wF + d_c0_15__Theta*v_wF
    d_w_wbF__Psi = d_c0_14__Psi*u_wF + d_c0_15__Psi*v_wF
    d_u_wbE__Theta = -d_c0_0__Theta*w_wE + d_c0_3__Theta*u_wE + d_c0_5__Theta*v_wE
    d_u_wbE__Psi = d_c0_3__Psi*u_wE + d_c0_5__Psi*v_wE
    d_v_wbE__Phi = c0_18*d_c0_7__Phi + d_c0_12__Phi*v_wE + d_c0_9__Phi*u_wE
    d_v_wbE__Theta = c0_7*d_c0_18__Theta + d_c0_12__Theta*v_wE + d_c0_9__Theta*u_wE
    d_v_wbE__Psi = d_c0_12__Psi*v_wE + d_c0_9__Psi*u_wE
    d_w_wbE__Phi = c0_18*d_c0_6__Phi + d_c0_14__Phi*u_wE + d_c0_15__Phi*v_wE
    d_w_wbE__Theta = c0_6*d_c0_18__Theta + d_c0_14__Theta*u_wE + d_c0_15__Theta*v_wE
    d_w_wbE__Psi = d_c0_14__Psi*u_wE + d_c0_15__Psi*v_wE
    # --- stage: c1_0, c1_1, c1_2, c1_3, c1_4, c1_5
    c1_0 = x_cg*math.sin(Theta)
    c1_1 = math.cos(Phi)
    c1_2 = math.cos(Theta)
    c1_3 = math.cos(gamma_s)
    c1_4 = math.sin(gamma_s)
    c1_5 = -u
    # --- stage: c1_6, c1_7, c1_8
    c1_6 = -c1_5 - h_R*q
    c1_7 = q*x_cg + w
    c1_8 = 1.0/(Omega)
    # --- stage: c1_9, c1_10
    c1_9 = c1_8/R
    c1_10 = c1_8/(R_T*g_T)
    # --- stage: d_c1_0__Theta, d_c1_1__Phi, d_c1_2__Theta, d_c1_5__u
    d_c1_0__Theta = x_cg*math.cos(Theta)
    d_c1_1__Phi = -math.sin(Phi)
    d_c1_2__Theta = -math.sin(Theta)
    d_c1_5__u = -1.0
    # --- stage: d_c1_6__u, d_c1_6__q, d_c1_7__w, d_c1_7__q, d_c1_8__Omega
    d_c1_6__u = -d_c1_5__u
    d_c1_6__q = -h_R
    d_c1_7__w = 1.0
    d_c1_7__q = x_cg
    d_c1_8__Omega = -1.0/(Omega*Omega)
    # --- stage: d_c1_9__Omega, d_c1_10__Omega
    d_c1_9__Omega = d_c1_8__Omega/R
    d_c1_10__Omega = d_c1_8__Omega/(R_T*g_T)
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    rho = 1.22500001812429*(2.25576956446295e-5*z_E + 1.0)**4.25587981271668
    R_over_h = ((2.0) if (R > -2.0*c1_0 + 2.0*c1_1*c1_2*h_R - 2.0*h_G - 2.0*z_E) else (R/(-c1_0 + c1_1*c1_2*h_R - h_G - z_E)))
    mu_x = c1_9*(c1_3*c1_6 - c1_3*u_wbH + c1_4*c1_7 - c1_4*w_wbH)
    mu_y = c1_9*(h_R*p - r*x_cg + v - v_wbH)
    mu_z = c1_9*(c1_3*c1_7 - c1_3*w_wbH - c1_4*c1_6 + c1_4*u_wbH)
    p_bar_h = c1_8*(c1_3*p + c1_4*r)
    q_bar_h = c1_8*q
    r_bar_h = c1_8*(c1_3*r - c1_4*p)
    beta_0_p = beta_0_dot*c1_8
    beta_1c_p = beta_1c_dot*c1_8
    beta_1s_p = beta_1s_dot*c1_8
    mu_xT = c1_10*(-c1_5 - h_T*q - u_wbT)
    mu_yT = c1_10*(l_T*q + w - w_wbT)
    mu_zT = c1_10*(-h_T*p + l_T*r - v + v_wbT)
    # --- stage: d_rho__z_E, d_R_over_h__Phi, d_R_over_h__Theta, d_R_over_h__z_E, d_mu_x__u, d_mu_x__w, ... (57 entries)
    tmp0 = (R > -2.0*c1_0 + 2.0*c1_1*c1_2*h_R - 2.0*h_G - 2.0*z_E)
    tmp1 = R/((-c1_0 + c1_1*c1_2*h_R - h_G - z_E)*(-c1_0 + c1_1*c1_2*h_R - h_G - z_E))
    tmp2 = ((0.0) if tmp0 else (tmp1))
    tmp3 = c1_3*c1_9
    tmp4 = c1_4*c1_9
    tmp5 = c1_3*c1_8
    tmp6 = c1_4*c1_8
    tmp7 = -c1_10*h_T
    tmp8 = c1_10*l_T
    d_rho__z_E = 0.000117603482596331*(2.25576956446295e-5*z_E + 1.0)**3.25587981271668
    d_R_over_h__Phi = d_c1_1__Phi*((0.0) if tmp0 else (-c1_2*h_R*tmp1))
    d_R_over_h__Theta = d_c1_0__Theta*tmp2 + d_c1_2__Theta*((0.0) if tmp0 else (-c1_1*h_R*tmp1))
    d_R_over_h__z_E = tmp2
    d_mu_x__u = d_c1_6__u*tmp3
    d_mu_x__w = d_c1_7__w*tmp4
    d_mu_x__q = d_c1_6__q*tmp3 + d_c1_7__q*tmp4
    d_mu_x__Phi = -d_w_wbH__Phi*tmp4
    d_mu_x__Theta = -d_u_wbH__Theta*tmp3 - d_w_wbH__Theta*tmp4
    d_mu_x__Psi = -d_u_wbH__Psi*tmp3 - d_w_wbH__Psi*tmp4
    d_mu_x__Omega = d_c1_9__Omega*(c1_3*c1_6 - c1_3*u_wbH + c1_4*c1_7 - c1_4*w_wbH)
    d_mu_y__v = c1_9
    d_mu_y__p = c1_9*h_R
    d_mu_y__r = -c1_9*x_cg
    d_mu_y__Phi = -c1_9*d_v_wbH__Phi
    d_mu_y__Theta = -c1_9*d_v_wbH__Theta
    d_mu_y__Psi = -c1_9*d_v_wbH__Psi
    d_mu_y__Omega = d_c1_9__Omega*(h_R*p - r*x_cg + v - v_wbH)
    d_mu_z__u = -d_c1_6__u*tmp4
    d_mu_z__w = d_c1_7__w*tmp3
    d_mu_z__q = -d_c1_6__q*tmp4 + d_c1_7__q*tmp3
    d_mu_z__Phi = -d_w_wbH__Phi*tmp3
    d_mu_z__Theta = c1_4*c1_9*d_u_wbH__Theta - d_w_wbH__Theta*tmp3
    d_mu_z__Psi = c1_4*c1_9*d_u_wbH__Psi - d_w_wbH__Psi*tmp3
    d_mu_z__Omega = d_c1_9__Omega*(c1_3*c1_7 - c1_3*w_wbH - c1_4*c1_6 + c1_4*u_wbH)
    d_p_bar_h__p = tmp5
    d_p_bar_h__r = tmp6
    d_p_bar_h__Omega = d_c1_8__Omega*(c1_3*p + c1_4*r)
    d_q_bar_h__q = c1_8
    d_q_bar_h__Omega = d_c1_8__Omega*q
    d_r_bar_h__p = -tmp6
    d_r_bar_h__r = tmp5
    d_r_bar_h__Omega = d_c1_8__Omega*(c1_3*r - c1_4*p)
    d_beta_0_p__beta_0_dot = c1_8
    d_beta_0_p__Omega = beta_0_dot*d_c1_8__Omega
    d_beta_1c_p__beta_1c_dot = c1_8
    d_beta_1c_p__Omega = beta_1c_dot*d_c1_8__Omega
    d_beta_1s_p__beta_1s_dot = c1_8
    d_beta_1s_p__Omega = beta_1s_dot*d_c1_8__Omega
    d_mu_xT__u = -c1_10*d_c1_5__u
    d_mu_xT__q = tmp7
    d_mu_xT__Theta = -c1_10*d_u_wbT__Theta
    d_mu_xT__Psi = -c1_10*d_u_wbT__Psi
    d_mu_xT__Omega = d_c1_10__Omega*(-c1_5 - h_T*q - u_wbT)
    d_mu_yT__w = c1_10
    d_mu_yT__q = tmp8
    d_mu_yT__Phi = -c1_10*d_w_wbT__Phi
    d_mu_yT__Theta = -c1_10*d_w_wbT__Theta
    d_mu_yT__Psi = -c1_10*d_w_wbT__Psi
    d_mu_yT__Omega = d_c1_10__Omega*(l_T*q + w - w_wbT)
    d_mu_zT__v = -c1_10
    d_mu_zT__p = tmp7
    d_mu_zT__r = tmp8
    d_mu_zT__Phi = c1_10*d_v_wbT__Phi
    d_mu_zT__Theta = c1_10*d_v_wbT__Theta
    d_mu_zT__Psi = c1_10*d_v_wbT__Psi
    d_mu_zT__Omega = d_c1_10__Omega*(-h_T*p + l_T*r - v + v_wbT)
    # --- stage: c2_0, c2_1
    c2_0 = math.tan(delta_3T)
    c2_1 = (R_T*R_T*R_T*R_T)*a_0T*c_T*rho/I_betaT
    # --- stage: c2_2
    c2_2 = (1.0/8.0)*c2_1
    # --- stage: c2_3, c2_4, c2_5, c2_6, c2_7
    c2_3 = c2_0*c2_2
    c2_4 = (mu_xT*mu_xT)
    c2_5 = (mu_yT*mu_yT)
    c2_6 = (1.0/6.0)*c2_1
    c2_7 = mu_yT*s_Omega
    # --- stage: c2_8, c2_9, c2_10
    c2_8 = c2_6*c2_7
    c2_9 = c2_6*mu_xT
    c2_10 = c2_0*c2_1
    # --- stage: c2_11, c2_12
    c2_11 = (1.0/3.0)*c2_10
    c2_12 = (1.0/16.0)*c2_1
    # --- stage: c2_13, c2_14, c2_15
    c2_13 = c2_12*c2_4
    c2_14 = (3.0/16.0)*c2_10
    c2_15 = c2_7*mu_xT
    # --- stage: c2_16, c2_17
    c2_16 = c2_15*c2_2
    c2_17 = c2_12*c2_5
    # --- stage: c2_18
    c2_18 = c2_13 + c2_15*c2_3 - c2_17
    # --- stage: d_c2_1__z_E
    d_c2_1__z_E = (R_T*R_T*R_T*R_T)*a_0T*c_T*d_rho__z_E/I_betaT
    # --- stage: d_c2_2__z_E
    d_c2_2__z_E = (1.0/8.0)*d_c2_1__z_E
    # --- stage: d_c2_3__z_E, d_c2_4__u, d_c2_4__q, d_c2_4__Theta, d_c2_4__Psi, d_c2_4__Omega, ... (19 entries)
    tmp9 = 2.0*mu_xT
    tmp10 = 2.0*mu_yT
    d_c2_3__z_E = c2_0*d_c2_2__z_E
    d_c2_4__u = d_mu_xT__u*tmp9
    d_c2_4__q = d_mu_xT__q*tmp9
    d_c2_4__Theta = d_mu_xT__Theta*tmp9
    d_c2_4__Psi = d_mu_xT__Psi*tmp9
    d_c2_4__Omega = d_mu_xT__Omega*tmp9
    d_c2_5__w = d_mu_yT__w*tmp10
    d_c2_5__q = d_mu_yT__q*tmp10
    d_c2_5__Phi = d_mu_yT__Phi*tmp10
    d_c2_5__Theta = d_mu_yT__Theta*tmp10
    d_c2_5__Psi = d_mu_yT__Psi*tmp10
    d_c2_5__Omega = d_mu_yT__Omega*tmp10
    d_c2_6__z_E = (1.0/6.0)*d_c2_1__z_E
    d_c2_7__w = d_mu_yT__w*s_Omega
    d_c2_7__q = d_mu_yT__q*s_Omega
    d_c2_7__Phi = d_mu_yT__Phi*s_Omega
    d_c2_7__Theta = d_mu_yT__Theta*s_Omega
    d_c2_7__Psi = d_mu_yT__Psi*s_Omega
    d_c2_7__Omega = d_mu_yT__Omega*s_Omega
    # --- stage: d_c2_8__w, d_c2_8__q, d_c2_8__Phi, d_c2_8__Theta, d_c2_8__Psi, d_c2_8__z_E, ... (14 entries)
    d_c2_8__w = c2_6*d_c2_7__w
    d_c2_8__q = c2_6*d_c2_7__q
    d_c2_8__Phi = c2_6*d_c2_7__Phi
    d_c2_8__Theta = c2_6*d_c2_7__Theta
    d_c2_8__Psi = c2_6*d_c2_7__Psi
    d_c2_8__z_E = c2_7*d_c2_6__z_E
    d_c2_8__Omega = c2_6*d_c2_7__Omega
    d_c2_9__u = c2_6*d_mu_xT__u
    d_c2_9__q = c2_6*d_mu_xT__q
    d_c2_9__Theta = c2_6*d_mu_xT__Theta
    d_c2_9__Psi = c2_6*d_mu_xT__Psi
    d_c2_9__z_E = d_c2_6__z_E*mu_xT
    d_c2_9__Omega = c2_6*d_mu_xT__Omega
    d_c2_10__z_E = c2_0*d_c2_1__z_E
    # --- stage: d_c2_11__z_E, d_c2_12__z_E, d_c2_13__u, d_c2_13__q, d_c2_13__Theta, d_c2_13__Psi
    d_c2_11__z_E = (1.0/3.0)*d_c2_10__z_E
    d_c2_12__z_E = (1.0/16.0)*d_c2_1__z_E
    d_c2_13__u = c2_12*d_c2_4__u
    d_c2_13__q = c2_12*d_c2_4__q
    d_c2_13__Theta = c2_12*d_c2_4__Theta
    d_c2_13__Psi = c2_12*d_c2_4__Psi
    # --- stage: d_c2_13__z_E, d_c2_13__Omega, d_c2_14__z_E, d_c2_15__u, d_c2_15__w, d_c2_15__q, ... (10 entries)
    d_c2_13__z_E = c2_4*d_c2_12__z_E
    d_c2_13__Omega = c2_12*d_c2_4__Omega
    d_c2_14__z_E = (3.0/16.0)*d_c2_10__z_E
    d_c2_15__u = c2_7*d_mu_xT__u
    d_c2_15__w = d_c2_7__w*mu_xT
    d_c2_15__q = c2_7*d_mu_xT__q + d_c2_7__q*mu_xT
    d_c2_15__Phi = d_c2_7__Phi*mu_xT
    d_c2_15__Theta = c2_7*d_mu_xT__Theta + d_c2_7__Theta*mu_xT
    d_c2_15__Psi = c2_7*d_mu_xT__Psi + d_c2_7__Psi*mu_xT
    d_c2_15__Omega = c2_7*d_mu_xT__Omega + d_c2_7__Omega*mu_xT
    # --- stage: d_c2_16__u, d_c2_16__w, d_c2_16__q, d_c2_16__Phi, d_c2_16__Theta, d_c2_16__Psi, ... (16 entries)
    d_c2_16__u = c2_2*d_c2_15__u
    d_c2_16__w = c2_2*d_c2_15__w
    d_c2_16__q = c2_2*d_c2_15__q
    d_c2_16__Phi = c2_2*d_c2_15__Phi
    d_c2_16__Theta = c2_2*d_c2_15__Theta
    d_c2_16__Psi = c2_2*d_c2_15__Psi
    d_c2_16__z_E = c2_15*d_c2_2__z_E
    d_c2_16__Omega = c2_2*d_c2_15__Omega
    d_c2_17__w = c2_12*d_c2_5__w
    d_c2_17__q = c2_12*d_c2_5__q
    d_c2_17__Phi = c2_12*d_c2_5__Phi
    d_c2_17__Theta = c2_12*d_c2_5__Theta
    d_c2_17__Psi = c2_12*d_c2_5__Psi
    d_c2_17__z_E = c2_5*d_c2_12__z_E
    d_c2_17__Omega = c2_12*d_c2_5__Omega
    d_c2_18__u = c2_3*d_c2_15__u + d_c2_13__u
    # --- stage: d_c2_18__w, d_c2_18__q, d_c2_18__Phi, d_c2_18__Theta, d_c2_18__Psi, d_c2_18__z_E, ... (7 entries)
    d_c2_18__w = c2_3*d_c2_15__w - d_c2_17__w
    d_c2_18__q = c2_3*d_c2_15__q + d_c2_13__q - d_c2_17__q
    d_c2_18__Phi = c2_3*d_c2_15__Phi - d_c2_17__Phi
    d_c2_18__Theta = c2_3*d_c2_15__Theta + d_c2_13__Theta - d_c2_17__Theta
    d_c2_18__Psi = c2_3*d_c2_15__Psi + d_c2_13__Psi - d_c2_17__Psi
    d_c2_18__z_E = c2_15*d_c2_3__z_E + d_c2_13__z_E - d_c2_17__z_E
    d_c2_18__Omega = c2_3*d_c2_15__Omega + d_c2_13__Omega - d_c2_17__Omega
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    K_T00 = c2_3*c2_4 + c2_3*c2_5 + c2_3 + 1.0
    K_T01 = c2_0*c2_8
    K_T02 = c2_0*c2_9
    K_T10 = c2_11*c2_7 + c2_9
    K_T11 = c2_0*c2_13 + c2_14*c2_5 + c2_16 + c2_3
    K_T12 = c2_18 + c2_2
    K_T20 = c2_11*mu_xT - c2_8
    K_T21 = c2_18 - c2_2
    K_T22 = c2_0*c2_17 + c2_14*c2_4 - c2_16 + c2_3
    # --- stage: d_K_T00__u, d_K_T00__w, d_K_T00__q, d_K_T00__Phi, d_K_T00__Theta, d_K_T00__Psi, ... (69 entries)
    d_K_T00__u = c2_3*d_c2_4__u
    d_K_T00__w = c2_3*d_c2_5__w
    d_K_T00__q = c2_3*d_c2_4__q + c2_3*d_c2_5__q
    d_K_T00__Phi = c2_3*d_c2_5__Phi
    d_K_T00__Theta = c2_3*d_c2_4__Theta + c2_3*d_c2_5__Theta
    d_K_T00__Psi = c2_3*d_c2_4__Psi + c2_3*d_c2_5__Psi
    d_K_T00__z_E = d_c2_3__z_E*(c2_4 + c2_5 + 1.0)
    d_K_T00__Omega = c2_3*d_c2_4__Omega + c2_3*d_c2_5__Omega
    d_K_T01__w = c2_0*d_c2_8__w
    d_K_T01__q = c2_0*d_c2_8__q
    d_K_T01__Phi = c2_0*d_c2_8__Phi
    d_K_T01__Theta = c2_0*d_c2_8__Theta
    d_K_T01__Psi = c2_0*d_c2_8__Psi
    d_K_T01__z_E = c2_0*d_c2_8__z_E
    d_K_T01__Omega = c2_0*d_c2_8__Omega
    d_K_T02__u = c2_0*d_c2_9__u
    d_K_T02__q = c2_0*d_c2_9__q
    d_K_T02__Theta = c2_0*d_c2_9__Theta
    d_K_T02__Psi = c2_0*d_c2_9__Psi
    d_K_T02__z_E = c2_0*d_c2_9__z_E
    d_K_T02__Omega = c2_0*d_c2_9__Omega
    d_K_T10__u = d_c2_9__u
    d_K_T10__w = c2_11*d_c2_7__w
    d_K_T10__q = c2_11*d_c2_7__q + d_c2_9__q
    d_K_T10__Phi = c2_11*d_c2_7__Phi
    d_K_T10__Theta = c2_11*d_c2_7__Theta + d_c2_9__Theta
    d_K_T10__Psi = c2_11*d_c2_7__Psi + d_c2_9__Psi
    d_K_T10__z_E = c2_7*d_c2_11__z_E + d_c2_9__z_E
    d_K_T10__Omega = c2_11*d_c2_7__Omega + d_c2_9__Omega
    d_K_T11__u = c2_0*d_c2_13__u + d_c2_16__u
    d_K_T11__w = c2_14*d_c2_5__w + d_c2_16__w
    d_K_T11__q = c2_0*d_c2_13__q + c2_14*d_c2_5__q + d_c2_16__q
    d_K_T11__Phi = c2_14*d_c2_5__Phi + d_c2_16__Phi
    d_K_T11__Theta = c2_0*d_c2_13__Theta + c2_14*d_c2_5__Theta + d_c2_16__Theta
    d_K_T11__Psi = c2_0*d_c2_13__Psi + c2_14*d_c2_5__Psi + d_c2_16__Psi
    d_K_T11__z_E = c2_0*d_c2_13__z_E + c2_5*d_c2_14__z_E + d_c2_16__z_E + d_c2_3__z_E
    d_K_T11__Omega = c2_0*d_c2_13__Omega + c2_14*d_c2_5__Omega + d_c2_16__Omega
    d_K_T12__u = d_c2_18__u
    d_K_T12__w = d_c2_18__w
    d_K_T12__q = d_c2_18__q
    d_K_T12__Phi = d_c2_18__Phi
    d_K_T12__Theta = d_c2_18__Theta
    d_K_T12__Psi = d_c2_18__Psi
    d_K_T12__z_E = d_c2_18__z_E + d_c2_2__z_E
    d_K_T12__Omega = d_c2_18__Omega
    d_K_T20__u = c2_11*d_mu_xT__u
    d_K_T20__w = -d_c2_8__w
    d_K_T20__q = c2_11*d_mu_xT__q - d_c2_8__q
    d_K_T20__Phi = -d_c2_8__Phi
    d_K_T20__Theta = c2_11*d_mu_xT__Theta - d_c2_8__Theta
    d_K_T20__Psi = c2_11*d_mu_xT__Psi - d_c2_8__Psi
    d_K_T20__z_E = d_c2_11__z_E*mu_xT - d_c2_8__z_E
    d_K_T20__Omega = c2_11*d_mu_xT__Omega - d_c2_8__Omega
    d_K_T21__u = d_c2_18__u
    d_K_T21__w = d_c2_18__w
    d_K_T21__q = d_c2_18__q
    d_K_T21__Phi = d_c2_18__Phi
    d_K_T21__Theta = d_c2_18__Theta
    d_K_T21__Psi = d_c2_18__Psi
    d_K_T21__z_E = d_c2_18__z_E - d_c2_2__z_E
    d_K_T21__Omega = d_c2_18__Omega
    d_K_T22__u = c2_14*d_c2_4__u - d_c2_16__u
    d_K_T22__w = c2_0*d_c2_17__w - d_c2_16__w
    d_K_T22__q = c2_0*d_c2_17__q + c2_14*d_c2_4__q - d_c2_16__q
    d_K_T22__Phi = c2_0*d_c2_17__Phi - d_c2_16__Phi
    d_K_T22__Theta = c2_0*d_c2_17__Theta + c2_14*d_c2_4__Theta - d_c2_16__Theta
    d_K_T22__Psi = c2_0*d_c2_17__Psi + c2_14*d_c2_4__Psi - d_c2_16__Psi
    d_K_T22__z_E = c2_0*d_c2_17__z_E + c2_4*d_c2_14__z_E - d_c2_16__z_E + d_c2_3__z_E
    d_K_T22__Omega = c2_0*d_c2_17__Omega + c2_14*d_c2_4__Omega - d_c2_16__Omega
    # --- stage: c3_0
    c3_0 = (R_T*R_T*R_T*R_T)*a_0T*c_T*rho/I_betaT
    # --- stage: c3_1, c3_2
    c3_1 = (1.0/6.0)*c3_0
    c3_2 = c3_0*theta_0T
    # --- stage: c3_3, c3_4, c3_5
    c3_3 = (1.0/8.0)*c3_2
    c3_4 = (1.0/4.0)*c3_0
    c3_5 = mu_yT*s_Omega
    # --- stage: c3_6, c3_7, c3_8
    c3_6 = c3_4*c3_5
    c3_7 = (1.0/3.0)*c3_2
    c3_8 = c3_4*mu_xT
    # --- stage: d_c3_0__z_E
    d_c3_0__z_E = (R_T*R_T*R_T*R_T)*a_0T*c_T*d_rho__z_E/I_betaT
    # --- stage: d_c3_1__z_E, d_c3_2__z_E, d_c3_2__theta_0T
    d_c3_1__z_E = (1.0/6.0)*d_c3_0__z_E
    d_c3_2__z_E = d_c3_0__z_E*theta_0T
    d_c3_2__theta_0T = c3_0
    # --- stage: d_c3_3__z_E, d_c3_3__theta_0T, d_c3_4__z_E, d_c3_5__w, d_c3_5__q, d_c3_5__Phi, ... (9 entries)
    d_c3_3__z_E = (1.0/8.0)*d_c3_2__z_E
    d_c3_3__theta_0T = (1.0/8.0)*d_c3_2__theta_0T
    d_c3_4__z_E = (1.0/4.0)*d_c3_0__z_E
    d_c3_5__w = d_mu_yT__w*s_Omega
    d_c3_5__q = d_mu_yT__q*s_Omega
    d_c3_5__Phi = d_mu_yT__Phi*s_Omega
    d_c3_5__Theta = d_mu_yT__Theta*s_Omega
    d_c3_5__Psi = d_mu_yT__Psi*s_Omega
    d_c3_5__Omega = d_mu_yT__Omega*s_Omega
    # --- stage: d_c3_6__w, d_c3_6__q, d_c3_6__Phi, d_c3_6__Theta, d_c3_6__Psi, d_c3_6__z_E, ... (15 entries)
    d_c3_6__w = c3_4*d_c3_5__w
    d_c3_6__q = c3_4*d_c3_5__q
    d_c3_6__Phi = c3_4*d_c3_5__Phi
    d_c3_6__Theta = c3_4*d_c3_5__Theta
    d_c3_6__Psi = c3_4*d_c3_5__Psi
    d_c3_6__z_E = c3_5*d_c3_4__z_E
    d_c3_6__Omega = c3_4*d_c3_5__Omega
    d_c3_7__z_E = (1.0/3.0)*d_c3_2__z_E
    d_c3_7__theta_0T = (1.0/3.0)*d_c3_2__theta_0T
    d_c3_8__u = c3_4*d_mu_xT__u
    d_c3_8__q = c3_4*d_mu_xT__q
    d_c3_8__Theta = c3_4*d_mu_xT__Theta
    d_c3_8__Psi = c3_4*d_mu_xT__Psi
    d_c3_8__z_E = d_c3_4__z_E*mu_xT
    d_c3_8__Omega = c3_4*d_mu_xT__Omega
    # --- stage: f_T0, f_T1, f_T2
    f_T0 = -c3_1*lambda_0T + c3_1*mu_zT + c3_3*(mu_xT*mu_xT) + c3_3*(mu_yT*mu_yT) + c3_3
    f_T1 = c3_5*c3_7 - c3_6*lambda_0T + c3_6*mu_zT
    f_T2 = c3_7*mu_xT - c3_8*lambda_0T + c3_8*mu_zT
    # --- stage: d_f_T0__u, d_f_T0__v, d_f_T0__w, d_f_T0__p, d_f_T0__q, d_f_T0__r, ... (37 entries)
    tmp11 = 2.0*c3_3
    tmp12 = mu_xT*tmp11
    tmp13 = mu_yT*tmp11
    tmp14 = -lambda_0T + mu_zT
    tmp15 = (mu_xT*mu_xT) + (mu_yT*mu_yT) + 1.0
    d_f_T0__u = d_mu_xT__u*tmp12
    d_f_T0__v = c3_1*d_mu_zT__v
    d_f_T0__w = d_mu_yT__w*tmp13
    d_f_T0__p = c3_1*d_mu_zT__p
    d_f_T0__q = d_mu_xT__q*tmp12 + d_mu_yT__q*tmp13
    d_f_T0__r = c3_1*d_mu_zT__r
    d_f_T0__Phi = c3_1*d_mu_zT__Phi + d_mu_yT__Phi*tmp13
    d_f_T0__Theta = c3_1*d_mu_zT__Theta + d_mu_xT__Theta*tmp12 + d_mu_yT__Theta*tmp13
    d_f_T0__Psi = c3_1*d_mu_zT__Psi + d_mu_xT__Psi*tmp12 + d_mu_yT__Psi*tmp13
    d_f_T0__z_E = d_c3_1__z_E*tmp14 + d_c3_3__z_E*tmp15
    d_f_T0__lambda_0T = -c3_1
    d_f_T0__Omega = c3_1*d_mu_zT__Omega + d_mu_xT__Omega*tmp12 + d_mu_yT__Omega*tmp13
    d_f_T0__theta_0T = d_c3_3__theta_0T*tmp15
    d_f_T1__v = c3_6*d_mu_zT__v
    d_f_T1__w = c3_7*d_c3_5__w + d_c3_6__w*tmp14
    d_f_T1__p = c3_6*d_mu_zT__p
    d_f_T1__q = c3_7*d_c3_5__q + d_c3_6__q*tmp14
    d_f_T1__r = c3_6*d_mu_zT__r
    d_f_T1__Phi = c3_6*d_mu_zT__Phi + c3_7*d_c3_5__Phi + d_c3_6__Phi*tmp14
    d_f_T1__Theta = c3_6*d_mu_zT__Theta + c3_7*d_c3_5__Theta + d_c3_6__Theta*tmp14
    d_f_T1__Psi = c3_6*d_mu_zT__Psi + c3_7*d_c3_5__Psi + d_c3_6__Psi*tmp14
    d_f_T1__z_E = c3_5*d_c3_7__z_E + d_c3_6__z_E*tmp14
    d_f_T1__lambda_0T = -c3_6
    d_f_T1__Omega = c3_6*d_mu_zT__Omega + c3_7*d_c3_5__Omega + d_c3_6__Omega*tmp14
    d_f_T1__theta_0T = c3_5*d_c3_7__theta_0T
    d_f_T2__u = c3_7*d_mu_xT__u + d_c3_8__u*tmp14
    d_f_T2__v = c3_8*d_mu_zT__v
    d_f_T2__p = c3_8*d_mu_zT__p
    d_f_T2__q = c3_7*d_mu_xT__q + d_c3_8__q*tmp14
    d_f_T2__r = c3_8*d_mu_zT__r
    d_f_T2__Phi = c3_8*d_mu_zT__Phi
    d_f_T2__Theta = c3_7*d_mu_xT__Theta + c3_8*d_mu_zT__Theta + d_c3_8__Theta*tmp14
    d_f_T2__Psi = c3_7*d_mu_xT__Psi + c3_8*d_mu_zT__Psi + d_c3_8__Psi*tmp14
    d_f_T2__z_E = d_c3_7__z_E*mu_xT + d_c3_8__z_E*tmp14
    d_f_T2__lambda_0T = -c3_8
    d_f_T2__Omega = c3_7*d_mu_xT__Omega + c3_8*d_mu_zT__Omega + d_c3_8__Omega*tmp14
    d_f_T2__theta_0T = d_c3_7__theta_0T*mu_xT
    # --- stage: c4_0, c4_1, c4_2, c4_3, c4_4, c4_5
    c4_0 = K_T11*K_T22
    c4_1 = K_T01*K_T12
    c4_2 = K_T02*K_T21
    c4_3 = K_T12*K_T21
    c4_4 = K_T01*K_T22
    c4_5 = K_T02*K_T11
    # --- stage: c4_6, c4_7, c4_8, c4_9
    c4_6 = 1.0/((K_T00*c4_0 - K_T00*c4_3 + K_T10*c4_2 - K_T10*c4_4 + K_T20*c4_1 - K_T20*c4_5))
    c4_7 = K_T00*f_T2
    c4_8 = K_T20*f_T1
    c4_9 = K_T10*f_T0
    # --- stage: d_c4_0__u, d_c4_0__w, d_c4_0__q, d_c4_0__Phi, d_c4_0__Theta, d_c4_0__Psi, ... (48 entries)
    d_c4_0__u = K_T11*d_K_T22__u + K_T22*d_K_T11__u
    d_c4_0__w = K_T11*d_K_T22__w + K_T22*d_K_T11__w
    d_c4_0__q = K_T11*d_K_T22__q + K_T22*d_K_T11__q
    d_c4_0__Phi = K_T11*d_K_T22__Phi + K_T22*d_K_T11__Phi
    d_c4_0__Theta = K_T11*d_K_T22__Theta + K_T22*d_K_T11__Theta
    d_c4_0__Psi = K_T11*d_K_T22__Psi + K_T22*d_K_T11__Psi
    d_c4_0__z_E = K_T11*d_K_T22__z_E + K_T22*d_K_T11__z_E
    d_c4_0__Omega = K_T11*d_K_T22__Omega + K_T22*d_K_T11__Omega
    d_c4_1__u = K_T01*d_K_T12__u
    d_c4_1__w = K_T01*d_K_T12__w + K_T12*d_K_T01__w
    d_c4_1__q = K_T01*d_K_T12__q + K_T12*d_K_T01__q
    d_c4_1__Phi = K_T01*d_K_T12__Phi + K_T12*d_K_T01__Phi
    d_c4_1__Theta = K_T01*d_K_T12__Theta + K_T12*d_K_T01__Theta
    d_c4_1__Psi = K_T01*d_K_T12__Psi + K_T12*d_K_T01__Psi
    d_c4_1__z_E = K_T01*d_K_T12__z_E + K_T12*d_K_T01__z_E
    d_c4_1__Omega = K_T01*d_K_T12__Omega + K_T12*d_K_T01__Omega
    d_c4_2__u = K_T02*d_K_T21__u + K_T21*d_K_T02__u
    d_c4_2__w = K_T02*d_K_T21__w
    d_c4_2__q = K_T02*d_K_T21__q + K_T21*d_K_T02__q
    d_c4_2__Phi = K_T02*d_K_T21__Phi
    d_c4_2__Theta = K_T02*d_K_T21__Theta + K_T21*d_K_T02__Theta
    d_c4_2__Psi = K_T02*d_K_T21__Psi + K_T21*d_K_T02__Psi
    d_c4_2__z_E = K_T02*d_K_T21__z_E + K_T21*d_K_T02__z_E
    d_c4_2__Omega = K_T02*d_K_T21__Omega + K_T21*d_K_T02__Omega
    d_c4_3__u = K_T12*d_K_T21__u + K_T21*d_K_T12__u
    d_c4_3__w = K_T12*d_K_T21__w + K_T21*d_K_T12__w
    d_c4_3__q = K_T12*d_K_T21__q + K_T21*d_K_T12__q
    d_c4_3__Phi = K_T12*d_K_T21__Phi + K_T21*d_K_T12__Phi
    d_c4_3__Theta = K_T12*d_K_T21__Theta + K_T21*d_K_T12__Theta
    d_c4_3__Psi = K_T12*d_K_T21__Psi + K_T21*d_K_T12__Psi
    d_c4_3__z_E = K_T12*d_K_T21__z_E + K_T21*d_K_T12__z_E
    d_c4_3__Omega = K_T12*d_K_T21__Omega + K_T21*d_K_T12__Omega
    d_c4_4__u = K_T01*d_K_T22__u
    d_c4_4__w = K_T01*d_K_T22__w + K_T22*d_K_T01__w
    d_c4_4__q = K_T01*d_K_T22__q + K_T22*d_K_T01__q
    d_c4_4__Phi = K_T01*d_K_T22__Phi + K_T22*d_K_T01__Phi
    d_c4_4__Theta = K_T01*d_K_T22__Theta + K_T22*d_K_T01__Theta
    d_c4_4__Psi = K_T01*d_K_T22__Psi + K_T22*d_K_T01__Psi
    d_c4_4__z_E = K_T01*d_K_T22__z_E + K_T22*d_K_T01__z_E
    d_c4_4__Omega = K_T01*d_K_T22__Omega + K_T22*d_K_T01__Omega
    d_c4_5__u = K_T02*d_K_T11__u + K_T11*d_K_T02__u
    d_c4_5__w = K_T02*d_K_T11__w
    d_c4_5__q = K_T02*d_K_T11__q + K_T11*d_K_T02__q
    d_c4_5__Phi = K_T02*d_K_T11__Phi
    d_c4_5__Theta = K_T02*d_K_T11__Theta + K_T11*d_K_T02__Theta
    d_c4_5__Psi = K_T02*d_K_T11__Psi + K_T11*d_K_T02__Psi
    d_c4_5__z_E = K_T02*d_K_T11__z_E + K_T11*d_K_T02__z_E
    d_c4_5__Omega = K_T02*d_K_T11__Omega + K_T11*d_K_T02__Omega
    # --- stage: d_c4_6__u, d_c4_6__w, d_c4_6__q, d_c4_6__Phi, d_c4_6__Theta, d_c4_6__Psi, ... (47 entries)
    tmp16 = 1.0/((K_T00*c4_0 - K_T00*c4_3 + K_T10*c4_2 - K_T10*c4_4 + K_T20*c4_1 - K_T20*c4_5)*(K_T00*c4_0 - K_T00*c4_3 + K_T10*c4_2 - K_T10*c4_4 + K_T20*c4_1 - K_T20*c4_5))
    tmp17 = K_T00*tmp16
    tmp18 = K_T10*tmp16
    tmp19 = K_T20*tmp16
    tmp20 = tmp16*(-c4_0 + c4_3)
    tmp21 = tmp16*(-c4_2 + c4_4)
    tmp22 = tmp16*(-c4_1 + c4_5)
    d_c4_6__u = d_K_T00__u*tmp20 + d_K_T10__u*tmp21 + d_K_T20__u*tmp22 - d_c4_0__u*tmp17 - d_c4_1__u*tmp19 - d_c4_2__u*tmp18 + d_c4_3__u*tmp17 + d_c4_4__u*tmp18 + d_c4_5__u*tmp19
    d_c4_6__w = d_K_T00__w*tmp20 + d_K_T10__w*tmp21 + d_K_T20__w*tmp22 - d_c4_0__w*tmp17 - d_c4_1__w*tmp19 - d_c4_2__w*tmp18 + d_c4_3__w*tmp17 + d_c4_4__w*tmp18 + d_c4_5__w*tmp19
    d_c4_6__q = d_K_T00__q*tmp20 + d_K_T10__q*tmp21 + d_K_T20__q*tmp22 - d_c4_0__q*tmp17 - d_c4_1__q*tmp19 - d_c4_2__q*tmp18 + d_c4_3__q*tmp17 + d_c4_4__q*tmp18 + d_c4_5__q*tmp19
    d_c4_6__Phi = d_K_T00__Phi*tmp20 + d_K_T10__Phi*tmp21 + d_K_T20__Phi*tmp22 - d_c4_0__Phi*tmp17 - d_c4_1__Phi*tmp19 - d_c4_2__Phi*tmp18 + d_c4_3__Phi*tmp17 + d_c4_4__Phi*tmp18 + d_c4_5__Phi*tmp19
    d_c4_6__Theta = d_K_T00__Theta*tmp20 + d_K_T10__Theta*tmp21 + d_K_T20__Theta*tmp22 - d_c4_0__Theta*tmp17 - d_c4_1__Theta*tmp19 - d_c4_2__Theta*tmp18 + d_c4_3__Theta*tmp17 + d_c4_4__Theta*tmp18 + d_c4_5__Theta*tmp19
    d_c4_6__Psi = d_K_T00__Psi*tmp20 + d_K_T10__Psi*tmp21 + d_K_T20__Psi*tmp22 - d_c4_0__Psi*tmp17 - d_c4_1__Psi*tmp19 - d_c4_2__Psi*tmp18 + d_c4_3__Psi*tmp17 + d_c4_4__Psi*tmp18 + d_c4_5__Psi*tmp19
    d_c4_6__z_E = d_K_T00__z_E*tmp20 + d_K_T10__z_E*tmp21 + d_K_T20__z_E*tmp22 - d_c4_0__z_E*tmp17 - d_c4_1__z_E*tmp19 - d_c4_2__z_E*tmp18 + d_c4_3__z_E*tmp17 + d_c4_4__z_E*tmp18 + d_c4_5__z_E*tmp19
    d_c4_6__Omega = d_K_T00__Omega*tmp20 + d_K_T10__Omega*tmp21 + d_K_T20__Omega*tmp22 - d_c4_0__Omega*tmp17 - d_c4_1__Omega*tmp19 - d_c4_2__Omega*tmp18 + d_c4_3__Omega*tmp17 + d_c4_4__Omega*tmp18 + d_c4_5__Omega*tmp19
    d_c4_7__u = K_T00*d_f_T2__u + d_K_T00__u*f_T2
    d_c4_7__v = K_T00*d_f_T2__v
    d_c4_7__w = d_K_T00__w*f_T2
    d_c4_7__p = K_T00*d_f_T2__p
    d_c4_7__q = K_T00*d_f_T2__q + d_K_T00__q*f_T2
    d_c4_7__r = K_T00*d_f_T2__r
    d_c4_7__Phi = K_T00*d_f_T2__Phi + d_K_T00__Phi*f_T2
    d_c4_7__Theta = K_T00*d_f_T2__Theta + d_K_T00__Theta*f_T2
    d_c4_7__Psi = K_T00*d_f_T2__Psi + d_K_T00__Psi*f_T2
    d_c4_7__z_E = K_T00*d_f_T2__z_E + d_K_T00__z_E*f_T2
    d_c4_7__lambda_0T = K_T00*d_f_T2__lambda_0T
    d_c4_7__Omega = K_T00*d_f_T2__Omega + d_K_T00__Omega*f_T2
    d_c4_7__theta_0T = K_T00*d_f_T2__theta_0T
    d_c4_8__u = d_K_T20__u*f_T1
    d_c4_8__v = K_T20*d_f_T1__v
    d_c4_8__w = K_T20*d_f_T1__w + d_K_T20__w*f_T1
    d_c4_8__p = K_T20*d_f_T1__p
    d_c4_8__q = K_T20*d_f_T1__q + d_K_T20__q*f_T1
    d_c4_8__r = K_T20*d_f_T1__r
    d_c4_8__Phi = K_T20*d_f_T1__Phi + d_K_T20__Phi*f_T1
    d_c4_8__Theta = K_T20*d_f_T1__Theta + d_K_T20__Theta*f_T1
    d_c4_8__Psi = K_T20*d_f_T1__Psi + d_K_T20__Psi*f_T1
    d_c4_8__z_E = K_T20*d_f_T1__z_E + d_K_T20__z_E*f_T1
    d_c4_8__lambda_0T = K_T20*d_f_T1__lambda_0T
    d_c4_8__Omega = K_T20*d_f_T1__Omega + d_K_T20__Omega*f_T1
    d_c4_8__theta_0T = K_T20*d_f_T1__theta_0T
    d_c4_9__u = K_T10*d_f_T0__u + d_K_T10__u*f_T0
    d_c4_9__v = K_T10*d_f_T0__v
    d_c4_9__w = K_T10*d_f_T0__w + d_K_T10__w*f_T0
    d_c4_9__p = K_T10*d_f_T0__p
    d_c4_9__q = K_T10*d_f_T0__q + d_K_T10__q*f_T0
    d_c4_9__r = K_T10*d_f_T0__r
    d_c4_9__Phi = K_T10*d_f_T0__Phi + d_K_T10__Phi*f_T0
    d_c4_9__Theta = K_T10*d_f_T0__Theta + d_K_T10__Theta*f_T0
    d_c4_9__Psi = K_T10*d_f_T0__Psi + d_K_T10__Psi*f_T0
    d_c4_9__z_E = K_T10*d_f_T0__z_E + d_K_T10__z_E*f_T0
    d_c4_9__lambda_0T = K_T10*d_f_T0__lambda_0T
    d_c4_9__Omega = K_T10*d_f_T0__Omega + d_K_T10__Omega*f_T0
    d_c4_9__theta_0T = K_T10*d_f_T0__theta_0T
    # --- stage: beta_0T, beta_1cT, beta_1sT
    tmp23 = K_T00*f_T1
    tmp24 = K_T10*f_T2
    tmp25 = K_T20*f_T0
    beta_0T = c4_6*(c4_0*f_T0 + c4_1*f_T2 + c4_2*f_T1 - c4_3*f_T0 - c4_4*f_T1 - c4_5*f_T2)
    beta_1cT = c4_6*(-K_T02*c4_8 + K_T02*tmp24 - K_T12*c4_7 + K_T12*tmp25 - K_T22*c4_9 + K_T22*tmp23)
    beta_1sT = c4_6*(K_T01*c4_8 - K_T01*tmp24 + K_T11*c4_7 - K_T11*tmp25 + K_T21*c4_9 - K_T21*tmp23)
    # --- stage: d_beta_0T__u, d_beta_0T__v, d_beta_0T__w, d_beta_0T__p, d_beta_0T__q, d_beta_0T__r, ... (39 entries)
    tmp26 = c4_0*f_T0 + c4_1*f_T2 + c4_2*f_T1 - c4_3*f_T0 - c4_4*f_T1 - c4_5*f_T2
    tmp27 = c4_6*f_T0
    tmp28 = c4_6*f_T2
    tmp29 = c4_6*f_T1
    tmp30 = c4_6*(c4_0 - c4_3)
    tmp31 = c4_6*(c4_1 - c4_5)
    tmp32 = c4_6*(c4_2 - c4_4)
    tmp33 = K_T00*f_T1
    tmp34 = K_T10*f_T2
    tmp35 = K_T20*f_T0
    tmp36 = -K_T02*c4_8 + K_T02*tmp34 - K_T12*c4_7 + K_T12*tmp35 - K_T22*c4_9 + K_T22*tmp33
    tmp37 = -c4_8 + tmp34
    tmp38 = c4_6*tmp37
    tmp39 = -c4_7 + tmp35
    tmp40 = c4_6*tmp39
    tmp41 = -c4_9 + tmp33
    tmp42 = c4_6*tmp41
    tmp43 = K_T02*c4_6
    tmp44 = K_T12*c4_6
    tmp45 = K_T22*c4_6
    tmp46 = K_T10*tmp43
    tmp47 = K_T02*tmp28
    tmp48 = K_T20*tmp44
    tmp49 = K_T12*tmp27
    tmp50 = K_T22*tmp29
    tmp51 = K_T00*tmp45
    tmp52 = K_T01*c4_8 - K_T01*tmp34 + K_T11*c4_7 - K_T11*tmp35 + K_T21*c4_9 - K_T21*tmp33
    tmp53 = K_T01*c4_6
    tmp54 = K_T11*c4_6
    tmp55 = K_T21*c4_6
    tmp56 = -c4_6*tmp39
    tmp57 = -c4_6*tmp41
    tmp58 = K_T10*tmp53
    tmp59 = K_T01*tmp28
    tmp60 = K_T20*tmp54
    tmp61 = K_T11*tmp27
    tmp62 = K_T21*tmp29
    tmp63 = K_T00*tmp55
    tmp64 = -c4_6*tmp37
    d_beta_0T__u = d_c4_0__u*tmp27 + d_c4_1__u*tmp28 + d_c4_2__u*tmp29 - d_c4_3__u*tmp27 - d_c4_4__u*tmp29 - d_c4_5__u*tmp28 + d_c4_6__u*tmp26 + d_f_T0__u*tmp30 + d_f_T2__u*tmp31
    d_beta_0T__v = d_f_T0__v*tmp30 + d_f_T1__v*tmp32 + d_f_T2__v*tmp31
    d_beta_0T__w = d_c4_0__w*tmp27 + d_c4_1__w*tmp28 + d_c4_2__w*tmp29 - d_c4_3__w*tmp27 - d_c4_4__w*tmp29 - d_c4_5__w*tmp28 + d_c4_6__w*tmp26 + d_f_T0__w*tmp30 + d_f_T1__w*tmp32
    d_beta_0T__p = d_f_T0__p*tmp30 + d_f_T1__p*tmp32 + d_f_T2__p*tmp31
    d_beta_0T__q = d_c4_0__q*tmp27 + d_c4_1__q*tmp28 + d_c4_2__q*tmp29 - d_c4_3__q*tmp27 - d_c4_4__q*tmp29 - d_c4_5__q*tmp28 + d_c4_6__q*tmp26 + d_f_T0__q*tmp30 + d_f_T1__q*tmp32 + d_f_T2__q*tmp31
    d_beta_0T__r = d_f_T0__r*tmp30 + d_f_T1__r*tmp32 + d_f_T2__r*tmp31
    d_beta_0T__Phi = d_c4_0__Phi*tmp27 + d_c4_1__Phi*tmp28 + d_c4_2__Phi*tmp29 - d_c4_3__Phi*tmp27 - d_c4_4__Phi*tmp29 - d_c4_5__Phi*tmp28 + d_c4_6__Phi*tmp26 + d_f_T0__Phi*tmp30 + d_f_T1__Phi*tmp32 + d_f_T2__Phi*tmp31
    d_beta_0T__Theta = d_c4_0__Theta*tmp27 + d_c4_1__Theta*tmp28 + d_c4_2__Theta*tmp29 - d_c4_3__Theta*tmp27 - d_c4_4__Theta*tmp29 - d_c4_5__Theta*tmp28 + d_c4_6__Theta*tmp26 + d_f_T0__Theta*tmp30 + d_f_T1__Theta*tmp32 + d_f_T2__Theta*tmp31
    d_beta_0T__Psi = d_c4_0__Psi*tmp27 + d_c4_1__Psi*tmp28 + d_c4_2__Psi*tmp29 - d_c4_3__Psi*tmp27 - d_c4_4__Psi*tmp29 - d_c4_5__Psi*tmp28 + d_c4_6__Psi*tmp26 + d_f_T0__Psi*tmp30 + d_f_T1__Psi*tmp32 + d_f_T2__Psi*tmp31
    d_beta_0T__z_E = d_c4_0__z_E*tmp27 + d_c4_1__z_E*tmp28 + d_c4_2__z_E*tmp29 - d_c4_3__z_E*tmp27 - d_c4_4__z_E*tmp29 - d_c4_5__z_E*tmp28 + d_c4_6__z_E*tmp26 + d_f_T0__z_E*tmp30 + d_f_T1__z_E*tmp32 + d_f_T2__z_E*tmp31
    d_beta_0T__lambda_0T = d_f_T0__lambda_0T*tmp30 + d_f_T1__lambda_0T*tmp32 + d_f_T2__lambda_0T*tmp31
    d_beta_0T__Omega = d_c4_0__Omega*tmp27 + d_c4_1__Omega*tmp28 + d_c4_2__Omega*tmp29 - d_c4_3__Omega*tmp27 - d_c4_4__Omega*tmp29 - d_c4_5__Omega*tmp28 + d_c4_6__Omega*tmp26 + d_f_T0__Omega*tmp30 + d_f_T1__Omega*tmp32 + d_f_T2__Omega*tmp31
    d_beta_0T__theta_0T = d_f_T0__theta_0T*tmp30 + d_f_T1__theta_0T*tmp32 + d_f_T2__theta_0T*tmp31
    d_beta_1cT__u = d_K_T00__u*tmp50 + d_K_T02__u*tmp38 + d_K_T10__u*tmp47 + d_K_T12__u*tmp40 + d_K_T20__u*tmp49 + d_K_T22__u*tmp42 + d_c4_6__u*tmp36 - d_c4_7__u*tmp44 - d_c4_8__u*tmp43 - d_c4_9__u*tmp45 + d_f_T0__u*tmp48 + d_f_T2__u*tmp46
    d_beta_1cT__v = -d_c4_7__v*tmp44 - d_c4_8__v*tmp43 - d_c4_9__v*tmp45 + d_f_T0__v*tmp48 + d_f_T1__v*tmp51 + d_f_T2__v*tmp46
    d_beta_1cT__w = d_K_T00__w*tmp50 + d_K_T10__w*tmp47 + d_K_T12__w*tmp40 + d_K_T20__w*tmp49 + d_K_T22__w*tmp42 + d_c4_6__w*tmp36 - d_c4_7__w*tmp44 - d_c4_8__w*tmp43 - d_c4_9__w*tmp45 + d_f_T0__w*tmp48 + d_f_T1__w*tmp51
    d_beta_1cT__p = -d_c4_7__p*tmp44 - d_c4_8__p*tmp43 - d_c4_9__p*tmp45 + d_f_T0__p*tmp48 + d_f_T1__p*tmp51 + d_f_T2__p*tmp46
    d_beta_1cT__q = d_K_T00__q*tmp50 + d_K_T02__q*tmp38 + d_K_T10__q*tmp47 + d_K_T12__q*tmp40 + d_K_T20__q*tmp49 + d_K_T22__q*tmp42 + d_c4_6__q*tmp36 - d_c4_7__q*tmp44 - d_c4_8__q*tmp43 - d_c4_9__q*tmp45 + d_f_T0__q*tmp48 + d_f_T1__q*tmp51 + d_f_T2__q*tmp46
    d_beta_1cT__r = -d_c4_7__r*tmp44 - d_c4_8__r*tmp43 - d_c4_9__r*tmp45 + d_f_T0__r*tmp48 + d_f_T1__r*tmp51 + d_f_T2__r*tmp46
    d_beta_1cT__Phi = d_K_T00__Phi*tmp50 + d_K_T10__Phi*tmp47 + d_K_T12__Phi*tmp40 + d_K_T20__Phi*tmp49 + d_K_T22__Phi*tmp42 + d_c4_6__Phi*tmp36 - d_c4_7__Phi*tmp44 - d_c4_8__Phi*tmp43 - d_c4_9__Phi*tmp45 + d_f_T0__Phi*tmp48 + d_f_T1__Phi*tmp51 + d_f_T2__Phi*tmp46
    d_beta_1cT__Theta = d_K_T00__Theta*tmp50 + d_K_T02__Theta*tmp38 + d_K_T10__Theta*tmp47 + d_K_T12__Theta*tmp40 + d_K_T20__Theta*tmp49 + d_K_T22__Theta*tmp42 + d_c4_6__Theta*tmp36 - d_c4_7__Theta*tmp44 - d_c4_8__Theta*tmp43 - d_c4_9__Theta*tmp45 + d_f_T0__Theta*tmp48 + d_f_T1__Theta*tmp51 + d_f_T2__Theta*tmp46
    d_beta_1cT__Psi = d_K_T00__Psi*tmp50 + d_K_T02__Psi*tmp38 + d_K_T10__Psi*tmp47 + d_K_T12__Psi*tmp40 + d_K_T20__Psi*tmp49 + d_K_T22__Psi*tmp42 + d_c4_6__Psi*tmp36 - d_c4_7__Psi*tmp44 - d_c4_8__Psi*tmp43 - d_c4_9__Psi*tmp45 + d_f_T0__Psi*tmp48 + d_f_T1__Psi*tmp51 + d_f_T2__Psi*tmp46
    d_beta_1cT__z_E = d_K_T00__z_E*tmp50 + d_K_T02__z_E*tmp38 + d_K_T10__z_E*tmp47 + d_K_T12__z_E*tmp40 + d_K_T20__z_E*tmp49 + d_K_T22__z_E*tmp42 + d_c4_6__z_E*tmp36 - d_c4_7__z_E*tmp44 - d_c4_8__z_E*tmp43 - d_c4_9__z_E*tmp45 + d_f_T0__z_E*tmp48 + d_f_T1__z_E*tmp51 + d_f_T2__z_E*tmp46
    d_beta_1cT__lambda_0T = -d_c4_7__lambda_0T*tmp44 - d_c4_8__lambda_0T*tmp43 - d_c4_9__lambda_0T*tmp45 + d_f_T0__lambda_0T*tmp48 + d_f_T1__lambda_0T*tmp51 + d_f_T2__lambda_0T*tmp46
    d_beta_1cT__Omega = d_K_T00__Omega*tmp50 + d_K_T02__Omega*tmp38 + d_K_T10__Omega*tmp47 + d_K_T12__Omega*tmp40 + d_K_T20__Omega*tmp49 + d_K_T22__Omega*tmp42 + d_c4_6__Omega*tmp36 - d_c4_7__Omega*tmp44 - d_c4_8__Omega*tmp43 - d_c4_9__Omega*tmp45 + d_f_T0__Omega*tmp48 + d_f_T1__Omega*tmp51 + d_f_T2__Omega*tmp46
    d_beta_1cT__theta_0T = -d_c4_7__theta_0T*tmp44 - d_c4_8__theta_0T*tmp43 - d_c4_9__theta_0T*tmp45 + d_f_T0__theta_0T*tmp48 + d_f_T1__theta_0T*tmp51 + d_f_T2__theta_0T*tmp46
    d_beta_1sT__u = -d_K_T00__u*tmp62 - d_K_T10__u*tmp59 + d_K_T11__u*tmp56 - d_K_T20__u*tmp61 + d_K_T21__u*tmp57 + d_c4_6__u*tmp52 + d_c4_7__u*tmp54 + d_c4_8__u*tmp53 + d_c4_9__u*tmp55 - d_f_T0__u*tmp60 - d_f_T2__u*tmp58
    d_beta_1sT__v = K_T01*c4_6*d_c4_8__v + K_T11*c4_6*d_c4_7__v + K_T21*c4_6*d_c4_9__v - d_f_T0__v*tmp60 - d_f_T1__v*tmp63 - d_f_T2__v*tmp58
    d_beta_1sT__w = -d_K_T00__w*tmp62 + d_K_T01__w*tmp64 - d_K_T10__w*tmp59 + d_K_T11__w*tmp56 - d_K_T20__w*tmp61 + d_K_T21__w*tmp57 + d_c4_6__w*tmp52 + d_c4_7__w*tmp54 + d_c4_8__w*tmp53 + d_c4_9__w*tmp55 - d_f_T0__w*tmp60 - d_f_T1__w*tmp63
    d_beta_1sT__p = K_T01*c4_6*d_c4_8__p + K_T11*c4_6*d_c4_7__p + K_T21*c4_6*d_c4_9__p - d_f_T0__p*tmp60 - d_f_T1__p*tmp63 - d_f_T2__p*tmp58
    d_beta_1sT__q = -d_K_T00__q*tmp62 + d_K_T01__q*tmp64 - d_K_T10__q*tmp59 + d_K_T11__q*tmp56 - d_K_T20__q*tmp61 + d_K_T21__q*tmp57 + d_c4_6__q*tmp52 + d_c4_7__q*tmp54 + d_c4_8__q*tmp53 + d_c4_9__q*tmp55 - d_f_T0__q*tmp60 - d_f_T1__q*tmp63 - d_f_T2__q*tmp58
    d_beta_1sT__r = K_T01*c4_6*d_c4_8__r + K_T11*c4_6*d_c4_7__r + K_T21*c4_6*d_c4_9__r - d_f_T0__r*tmp60 - d_f_T1__r*tmp63 - d_f_T2__r*tmp58
    d_beta_1sT__Phi = -d_K_T00__Phi*tmp62 + d_K_T01__Phi*tmp64 - d_K_T10__Phi*tmp59 + d_K_T11__Phi*tmp56 - d_K_T20__Phi*tmp61 + d_K_T21__Phi*tmp57 + d_c4_6__Phi*tmp52 + d_c4_7__Phi*tmp54 + d_c4_8__Phi*tmp53 + d_c4_9__Phi*tmp55 - d_f_T0__Phi*tmp60 - d_f_T1__Phi*tmp63 - d_f_T2__Phi*tmp58
    d_beta_1sT__Theta = -d_K_T00__Theta*tmp62 + d_K_T01__Theta*tmp64 - d_K_T10__Theta*tmp59 + d_K_T11__Theta*tmp56 - d_K_T20__Theta*tmp61 + d_K_T21__Theta*tmp57 + d_c4_6__Theta*tmp52 + d_c4_7__Theta*tmp54 + d_c4_8__Theta*tmp53 + d_c4_9__Theta*tmp55 - d_f_T0__Theta*tmp60 - d_f_T1__Theta*tmp63 - d_f_T2__Theta*tmp58
    d_beta_1sT__Psi = -d_K_T00__Psi*tmp62 + d_K_T01__Psi*tmp64 - d_K_T10__Psi*tmp59 + d_K_T11__Psi*tmp56 - d_K_T20__Psi*tmp61 + d_K_T21__Psi*tmp57 + d_c4_6__Psi*tmp52 + d_c4_7__Psi*tmp54 + d_c4_8__Psi*tmp53 + d_c4_9__Psi*tmp55 - d_f_T0__Psi*tmp60 - d_f_T1__Psi*tmp63 - d_f_T2__Psi*tmp58
    d_beta_1sT__z_E = -d_K_T00__z_E*tmp62 + d_K_T01__z_E*tmp64 - d_K_T10__z_E*tmp59 + d_K_T11__z_E*tmp56 - d_K_T20__z_E*tmp61 + d_K_T21__z_E*tmp57 + d_c4_6__z_E*tmp52 + d_c4_7__z_E*tmp54 + d_c4_8__z_E*tmp53 + d_c4_9__z_E*tmp55 - d_f_T0__z_E*tmp60 - d_f_T1__z_E*tmp63 - d_f_T2__z_E*tmp58
    d_beta_1sT__lambda_0T = K_T01*c4_6*d_c4_8__lambda_0T + K_T11*c4_6*d_c4_7__lambda_0T + K_T21*c4_6*d_c4_9__lambda_0T - d_f_T0__lambda_0T*tmp60 - d_f_T1__lambda_0T*tmp63 - d_f_T2__lambda_0T*tmp58
    d_beta_1sT__Omega = -d_K_T00__Omega*tmp62 + d_K_T01__Omega*tmp64 - d_K_T10__Omega*tmp59 + d_K_T11__Omega*tmp56 - d_K_T20__Omega*tmp61 + d_K_T21__Omega*tmp57 + d_c4_6__Omega*tmp52 + d_c4_7__Omega*tmp54 + d_c4_8__Omega*tmp53 + d_c4_9__Omega*tmp55 - d_f_T0__Omega*tmp60 - d_f_T1__Omega*tmp63 - d_f_T2__Omega*tmp58
    d_beta_1sT__theta_0T = K_T01*c4_6*d_c4_8__theta_0T + K_T11*c4_6*d_c4_7__theta_0T + K_T21*c4_6*d_c4_9__theta_0T - d_f_T0__theta_0T*tmp60 - d_f_T1__theta_0T*tmp63 - d_f_T2__theta_0T*tmp58
    # --- stage: c5_0
    c5_0 = 1.0/(math.pi)
    # --- stage: c5_1, c5_2
    c5_1 = (1.0/4.0)*c5_0
    c5_2 = N_b*a_0*c/R
    # --- stage: c5_3, c5_4
    c5_3 = c5_1*c5_2
    c5_4 = c5_0*c5_2
    # --- stage: c5_5, c5_6
    c5_5 = (1.0/6.0)*c5_4
    c5_6 = (1.0/8.0)*c5_4
    # --- stage: c5_7, c5_8, c5_9, c5_10, c5_11, c5_12
    c5_7 = c5_6*theta_tw
    c5_8 = c5_6*mu_x
    c5_9 = (mu_x*mu_x)
    c5_10 = c5_3*theta_0
    c5_11 = (mu_y*mu_y)
    c5_12 = mu_y*s_Omega
    # --- stage: c5_13, c5_14
    c5_13 = c5_12*c5_6
    c5_14 = 1.0/(R_T)
    # --- stage: c5_15
    c5_15 = N_bT*a_0T*c5_14*c_T
    # --- stage: c5_16, c5_17, c5_18, c5_19
    c5_16 = c5_1*c5_15
    c5_17 = (mu_xT*mu_xT)
    c5_18 = (mu_yT*mu_yT)
    c5_19 = math.tan(delta_3T)
    # --- stage: c5_20
    c5_20 = beta_0T*c5_19
    # --- stage: c5_21, c5_22
    c5_21 = c5_16*c5_20
    c5_22 = c5_16*c5_19
    # --- stage: d_c5_8__u, d_c5_8__w, d_c5_8__q, d_c5_8__Phi, d_c5_8__Theta, d_c5_8__Psi, ... (29 entries)
    tmp65 = 2.0*mu_x
    tmp66 = 2.0*mu_y
    d_c5_8__u = c5_6*d_mu_x__u
    d_c5_8__w = c5_6*d_mu_x__w
    d_c5_8__q = c5_6*d_mu_x__q
    d_c5_8__Phi = c5_6*d_mu_x__Phi
    d_c5_8__Theta = c5_6*d_mu_x__Theta
    d_c5_8__Psi = c5_6*d_mu_x__Psi
    d_c5_8__Omega = c5_6*d_mu_x__Omega
    d_c5_9__u = d_mu_x__u*tmp65
    d_c5_9__w = d_mu_x__w*tmp65
    d_c5_9__q = d_mu_x__q*tmp65
    d_c5_9__Phi = d_mu_x__Phi*tmp65
    d_c5_9__Theta = d_mu_x__Theta*tmp65
    d_c5_9__Psi = d_mu_x__Psi*tmp65
    d_c5_9__Omega = d_mu_x__Omega*tmp65
    d_c5_10__theta_0 = c5_3
    d_c5_11__v = d_mu_y__v*tmp66
    d_c5_11__p = d_mu_y__p*tmp66
    d_c5_11__r = d_mu_y__r*tmp66
    d_c5_11__Phi = d_mu_y__Phi*tmp66
    d_c5_11__Theta = d_mu_y__Theta*tmp66
    d_c5_11__Psi = d_mu_y__Psi*tmp66
    d_c5_11__Omega = d_mu_y__Omega*tmp66
    d_c5_12__v = d_mu_y__v*s_Omega
    d_c5_12__p = d_mu_y__p*s_Omega
    d_c5_12__r = d_mu_y__r*s_Omega
    d_c5_12__Phi = d_mu_y__Phi*s_Omega
    d_c5_12__Theta = d_mu_y__Theta*s_Omega
    d_c5_12__Psi = d_mu_y__Psi*s_Omega
    d_c5_12__Omega = d_mu_y__Omega*s_Omega
    # --- stage: d_c5_13__v, d_c5_13__p, d_c5_13__r, d_c5_13__Phi, d_c5_13__Theta, d_c5_13__Psi, ... (31 entries)
    tmp67 = 2.0*mu_xT
    tmp68 = 2.0*mu_yT
    d_c5_13__v = c5_6*d_c5_12__v
    d_c5_13__p = c5_6*d_c5_12__p
    d_c5_13__r = c5_6*d_c5_12__r
    d_c5_13__Phi = c5_6*d_c5_12__Phi
    d_c5_13__Theta = c5_6*d_c5_12__Theta
    d_c5_13__Psi = c5_6*d_c5_12__Psi
    d_c5_13__Omega = c5_6*d_c5_12__Omega
    d_c5_17__u = d_mu_xT__u*tmp67
    d_c5_17__q = d_mu_xT__q*tmp67
    d_c5_17__Theta = d_mu_xT__Theta*tmp67
    d_c5_17__Psi = d_mu_xT__Psi*tmp67
    d_c5_17__Omega = d_mu_xT__Omega*tmp67
    d_c5_18__w = d_mu_yT__w*tmp68
    d_c5_18__q = d_mu_yT__q*tmp68
    d_c5_18__Phi = d_mu_yT__Phi*tmp68
    d_c5_18__Theta = d_mu_yT__Theta*tmp68
    d_c5_18__Psi = d_mu_yT__Psi*tmp68
    d_c5_18__Omega = d_mu_yT__Omega*tmp68
    d_c5_20__u = c5_19*d_beta_0T__u
    d_c5_20__v = c5_19*d_beta_0T__v
    d_c5_20__w = c5_19*d_beta_0T__w
    d_c5_20__p = c5_19*d_beta_0T__p
    d_c5_20__q = c5_19*d_beta_0T__q
    d_c5_20__r = c5_19*d_beta_0T__r
    d_c5_20__Phi = c5_19*d_beta_0T__Phi
    d_c5_20__Theta = c5_19*d_beta_0T__Theta
    d_c5_20__Psi = c5_19*d_beta_0T__Psi
    d_c5_20__z_E = c5_19*d_beta_0T__z_E
    d_c5_20__lambda_0T = c5_19*d_beta_0T__lambda_0T
    d_c5_20__Omega = c5_19*d_beta_0T__Omega
    d_c5_20__theta_0T = c5_19*d_beta_0T__theta_0T
    # --- stage: d_c5_21__u, d_c5_21__v, d_c5_21__w, d_c5_21__p, d_c5_21__q, d_c5_21__r, ... (13 entries)
    d_c5_21__u = c5_16*d_c5_20__u
    d_c5_21__v = c5_16*d_c5_20__v
    d_c5_21__w = c5_16*d_c5_20__w
    d_c5_21__p = c5_16*d_c5_20__p
    d_c5_21__q = c5_16*d_c5_20__q
    d_c5_21__r = c5_16*d_c5_20__r
    d_c5_21__Phi = c5_16*d_c5_20__Phi
    d_c5_21__Theta = c5_16*d_c5_20__Theta
    d_c5_21__Psi = c5_16*d_c5_20__Psi
    d_c5_21__z_E = c5_16*d_c5_20__z_E
    d_c5_21__lambda_0T = c5_16*d_c5_20__lambda_0T
    d_c5_21__Omega = c5_16*d_c5_20__Omega
    d_c5_21__theta_0T = c5_16*d_c5_20__theta_0T
    # --- stage: C_T, C_TT
    C_T = -beta_0_p*c5_5 - beta_1c_p*c5_13 - beta_1s_p*c5_8 + c5_10*c5_11 + c5_10*c5_9 + c5_11*c5_7 + c5_12*c5_3*theta_1c - c5_13*lambda_1c + c5_13*q_bar_h - c5_3*lambda_0 + c5_3*mu_x*theta_1s + c5_3*mu_z + c5_5*theta_0 + c5_7*c5_9 + c5_7 - c5_8*lambda_1s + c5_8*p_bar_h*s_Omega
    C_TT = (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c5_17*c_T*theta_0T + (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c5_18*c_T*theta_0T + (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c_T*mu_zT + (1.0/6.0)*N_bT*a_0T*c5_0*c5_14*c_T*theta_0T - beta_1cT*c5_22*mu_yT*s_Omega - beta_1sT*c5_22*mu_xT - 1.0/6.0*c5_0*c5_15*c5_20 - c5_16*lambda_0T - c5_17*c5_21 - c5_18*c5_21
    # --- stage: d_C_T__u, d_C_T__v, d_C_T__w, d_C_T__p, d_C_T__q, d_C_T__r, ... (32 entries)
    tmp69 = -beta_1s_p - lambda_1s + p_bar_h*s_Omega
    tmp70 = c5_10 + c5_7
    tmp71 = c5_3*theta_1s
    tmp72 = -beta_1c_p - lambda_1c + q_bar_h
    tmp73 = c5_3*theta_1c
    tmp74 = c5_8*s_Omega
    tmp75 = N_bT*a_0T*c5_14*c_T
    tmp76 = (1.0/4.0)*c5_0*tmp75
    tmp77 = -c5_21 + theta_0T*tmp76
    tmp78 = -c5_17 - c5_18
    tmp79 = beta_1sT*c5_22
    tmp80 = c5_22*mu_xT
    tmp81 = (1.0/6.0)*c5_0
    tmp82 = c5_15*tmp81
    tmp83 = c5_22*s_Omega
    tmp84 = mu_yT*tmp83
    tmp85 = beta_1cT*tmp83
    d_C_T__u = c5_3*d_mu_z__u + d_c5_8__u*tmp69 + d_c5_9__u*tmp70 + d_mu_x__u*tmp71
    d_C_T__v = d_c5_11__v*tmp70 + d_c5_12__v*tmp73 + d_c5_13__v*tmp72
    d_C_T__w = c5_3*d_mu_z__w + d_c5_8__w*tmp69 + d_c5_9__w*tmp70 + d_mu_x__w*tmp71
    d_C_T__p = d_c5_11__p*tmp70 + d_c5_12__p*tmp73 + d_c5_13__p*tmp72 + d_p_bar_h__p*tmp74
    d_C_T__q = c5_13*d_q_bar_h__q + c5_3*d_mu_z__q + d_c5_8__q*tmp69 + d_c5_9__q*tmp70 + d_mu_x__q*tmp71
    d_C_T__r = d_c5_11__r*tmp70 + d_c5_12__r*tmp73 + d_c5_13__r*tmp72 + d_p_bar_h__r*tmp74
    d_C_T__Phi = c5_3*d_mu_z__Phi + d_c5_11__Phi*tmp70 + d_c5_12__Phi*tmp73 + d_c5_13__Phi*tmp72 + d_c5_8__Phi*tmp69 + d_c5_9__Phi*tmp70 + d_mu_x__Phi*tmp71
    d_C_T__Theta = c5_3*d_mu_z__Theta + d_c5_11__Theta*tmp70 + d_c5_12__Theta*tmp73 + d_c5_13__Theta*tmp72 + d_c5_8__Theta*tmp69 + d_c5_9__Theta*tmp70 + d_mu_x__Theta*tmp71
    d_C_T__Psi = c5_3*d_mu_z__Psi + d_c5_11__Psi*tmp70 + d_c5_12__Psi*tmp73 + d_c5_13__Psi*tmp72 + d_c5_8__Psi*tmp69 + d_c5_9__Psi*tmp70 + d_mu_x__Psi*tmp71
    d_C_T__beta_0_dot = -c5_5*d_beta_0_p__beta_0_dot
    d_C_T__beta_1c_dot = -c5_13*d_beta_1c_p__beta_1c_dot
    d_C_T__beta_1s_dot = -c5_8*d_beta_1s_p__beta_1s_dot
    d_C_T__lambda_0 = -c5_3
    d_C_T__lambda_1s = -c5_8
    d_C_T__lambda_1c = -c5_13
    d_C_T__Omega = -c5_13*d_beta_1c_p__Omega + c5_13*d_q_bar_h__Omega + c5_3*d_mu_z__Omega - c5_5*d_beta_0_p__Omega - c5_8*d_beta_1s_p__Omega + d_c5_11__Omega*tmp70 + d_c5_12__Omega*tmp73 + d_c5_13__Omega*tmp72 + d_c5_8__Omega*tmp69 + d_c5_9__Omega*tmp70 + d_mu_x__Omega*tmp71 + d_p_bar_h__Omega*tmp74
    d_C_T__theta_0 = c5_5 + d_c5_10__theta_0*(c5_11 + c5_9)
    d_C_T__theta_1s = c5_3*mu_x
    d_C_T__theta_1c = c5_12*c5_3
    d_C_TT__u = -d_beta_1cT__u*tmp84 - d_beta_1sT__u*tmp80 + d_c5_17__u*tmp77 - d_c5_20__u*tmp82 + d_c5_21__u*tmp78 - d_mu_xT__u*tmp79
    d_C_TT__v = (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c_T*d_mu_zT__v - d_beta_1cT__v*tmp84 - d_beta_1sT__v*tmp80 - d_c5_20__v*tmp82 + d_c5_21__v*tmp78
    d_C_TT__w = -d_beta_1cT__w*tmp84 - d_beta_1sT__w*tmp80 + d_c5_18__w*tmp77 - d_c5_20__w*tmp82 + d_c5_21__w*tmp78 - d_mu_yT__w*tmp85
    d_C_TT__p = (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c_T*d_mu_zT__p - d_beta_1cT__p*tmp84 - d_beta_1sT__p*tmp80 - d_c5_20__p*tmp82 + d_c5_21__p*tmp78
    d_C_TT__q = -d_beta_1cT__q*tmp84 - d_beta_1sT__q*tmp80 + d_c5_17__q*tmp77 + d_c5_18__q*tmp77 - d_c5_20__q*tmp82 + d_c5_21__q*tmp78 - d_mu_xT__q*tmp79 - d_mu_yT__q*tmp85
    d_C_TT__r = (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c_T*d_mu_zT__r - d_beta_1cT__r*tmp84 - d_beta_1sT__r*tmp80 - d_c5_20__r*tmp82 + d_c5_21__r*tmp78
    d_C_TT__Phi = (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c_T*d_mu_zT__Phi - d_beta_1cT__Phi*tmp84 - d_beta_1sT__Phi*tmp80 + d_c5_18__Phi*tmp77 - d_c5_20__Phi*tmp82 + d_c5_21__Phi*tmp78 - d_mu_yT__Phi*tmp85
    d_C_TT__Theta = (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c_T*d_mu_zT__Theta - d_beta_1cT__Theta*tmp84 - d_beta_1sT__Theta*tmp80 + d_c5_17__Theta*tmp77 + d_c5_18__Theta*tmp77 - d_c5_20__Theta*tmp82 + d_c5_21__Theta*tmp78 - d_mu_xT__Theta*tmp79 - d_mu_yT__Theta*tmp85
    d_C_TT__Psi = (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c_T*d_mu_zT__Psi - d_beta_1cT__Psi*tmp84 - d_beta_1sT__Psi*tmp80 + d_c5_17__Psi*tmp77 + d_c5_18__Psi*tmp77 - d_c5_20__Psi*tmp82 + d_c5_21__Psi*tmp78 - d_mu_xT__Psi*tmp79 - d_mu_yT__Psi*tmp85
    d_C_TT__z_E = -d_beta_1cT__z_E*tmp84 - d_beta_1sT__z_E*tmp80 - d_c5_20__z_E*tmp82 + d_c5_21__z_E*tmp78
    d_C_TT__lambda_0T = -c5_16 - d_beta_1cT__lambda_0T*tmp84 - d_beta_1sT__lambda_0T*tmp80 - d_c5_20__lambda_0T*tmp82 + d_c5_21__lambda_0T*tmp78
    d_C_TT__Omega = (1.0/4.0)*N_bT*a_0T*c5_0*c5_14*c_T*d_mu_zT__Omega - d_beta_1cT__Omega*tmp84 - d_beta_1sT__Omega*tmp80 + d_c5_17__Omega*tmp77 + d_c5_18__Omega*tmp77 - d_c5_20__Omega*tmp82 + d_c5_21__Omega*tmp78 - d_mu_xT__Omega*tmp79 - d_mu_yT__Omega*tmp85
    d_C_TT__theta_0T = c5_17*tmp76 + c5_18*tmp76 - d_beta_1cT__theta_0T*tmp84 - d_beta_1sT__theta_0T*tmp80 - d_c5_20__theta_0T*tmp82 + d_c5_21__theta_0T*tmp78 + tmp75*tmp81
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: d_delta__u, d_delta__v, d_delta__w, d_delta__p, d_delta__q, d_delta__r, ... (32 entries)
    tmp86 = 2.0*C_T*delta_2
    tmp87 = 2.0*C_TT*delta_2T
    d_delta__u = d_C_T__u*tmp86
    d_delta__v = d_C_T__v*tmp86
    d_delta__w = d_C_T__w*tmp86
    d_delta__p = d_C_T__p*tmp86
    d_delta__q = d_C_T__q*tmp86
    d_delta__r = d_C_T__r*tmp86
    d_delta__Phi = d_C_T__Phi*tmp86
    d_delta__Theta = d_C_T__Theta*tmp86
    d_delta__Psi = d_C_T__Psi*tmp86
    d_delta__beta_0_dot = d_C_T__beta_0_dot*tmp86
    d_delta__beta_1c_dot = d_C_T__beta_1c_dot*tmp86
    d_delta__beta_1s_dot = d_C_T__beta_1s_dot*tmp86
    d_delta__lambda_0 = d_C_T__lambda_0*tmp86
    d_delta__lambda_1s = d_C_T__lambda_1s*tmp86
    d_delta__lambda_1c = d_C_T__lambda_1c*tmp86
    d_delta__Omega = d_C_T__Omega*tmp86
    d_delta__theta_0 = d_C_T__theta_0*tmp86
    d_delta__theta_1s = d_C_T__theta_1s*tmp86
    d_delta__theta_1c = d_C_T__theta_1c*tmp86
    d_delta_T__u = d_C_TT__u*tmp87
    d_delta_T__v = d_C_TT__v*tmp87
    d_delta_T__w = d_C_TT__w*tmp87
    d_delta_T__p = d_C_TT__p*tmp87
    d_delta_T__q = d_C_TT__q*tmp87
    d_delta_T__r = d_C_TT__r*tmp87
    d_delta_T__Phi = d_C_TT__Phi*tmp87
    d_delta_T__Theta = d_C_TT__Theta*tmp87
    d_delta_T__Psi = d_C_TT__Psi*tmp87
    d_delta_T__z_E = d_C_TT__z_E*tmp87
    d_delta_T__lambda_0T = d_C_TT__lambda_0T*tmp87
    d_delta_T__Omega = d_C_TT__Omega*tmp87
    d_delta_T__theta_0T = d_C_TT__theta_0T*tmp87
    # --- stage: c7_0
    c7_0 = 1.0/(math.pi)
    # --- stage: c7_1, c7_2
    c7_1 = (1.0/16.0)*c7_0
    c7_2 = 1.0/(R)
    # --- stage: c7_3
    c7_3 = c*c7_2
    # --- stage: c7_4
    c7_4 = N_b*c7_3
    # --- stage: c7_5
    c7_5 = a_0*c7_4
    # --- stage: c7_6
    c7_6 = c7_5*p_bar_h
    # --- stage: c7_7, c7_8, c7_9
    c7_7 = c7_1*c7_6
    c7_8 = beta_0*mu_y
    c7_9 = c7_0*c7_5
    # --- stage: c7_10
    c7_10 = (1.0/12.0)*c7_9
    # --- stage: c7_11, c7_12, c7_13
    c7_11 = c7_10*c7_8
    c7_12 = N_b*beta_1c
    c7_13 = a_0*c7_3
    # --- stage: c7_14
    c7_14 = c7_1*c7_13
    # --- stage: c7_15, c7_16
    c7_15 = c7_12*c7_14
    c7_16 = c7_1*c7_5
    # --- stage: c7_17, c7_18, c7_19
    c7_17 = c7_16*s_Omega*theta_1s
    c7_18 = (mu_x*mu_x)
    c7_19 = (1.0/6.0)*theta_0
    # --- stage: c7_20, c7_21, c7_22
    c7_20 = c7_19*c7_9
    c7_21 = mu_x*s_Omega
    c7_22 = (1.0/8.0)*c7_0
    # --- stage: c7_23
    c7_23 = c7_22*c7_5
    # --- stage: c7_24
    c7_24 = c7_23*mu_x
    # --- stage: c7_25, c7_26, c7_27, c7_28, c7_29
    c7_25 = c7_24*s_Omega
    c7_26 = N_b*beta_1s
    c7_27 = mu_x*mu_y
    c7_28 = c7_16*theta_1c
    c7_29 = (mu_y*mu_y)
    # --- stage: c7_30, c7_31
    c7_30 = (1.0/32.0)*c7_29
    c7_31 = c7_0*c7_13
    # --- stage: c7_32
    c7_32 = c7_12*c7_31
    # --- stage: c7_33, c7_34
    c7_33 = c7_32*s_Omega
    c7_34 = c7_9*theta_1s
    # --- stage: c7_35, c7_36, c7_37, c7_38
    c7_35 = c7_34*s_Omega
    c7_36 = (3.0/32.0)*c7_18
    c7_37 = c7_16*q_bar_h
    c7_38 = c7_26*c7_31
    # --- stage: c7_39, c7_40, c7_41, c7_42, c7_43, c7_44
    c7_39 = c7_30*c7_38
    c7_40 = c7_9*theta_1c
    c7_41 = (1.0/32.0)*c7_18
    c7_42 = (3.0/32.0)*c7_29
    c7_43 = mu_y*s_Omega
    c7_44 = c7_23*mu_y
    # --- stage: c7_45
    c7_45 = c7_44*s_Omega
    # --- stage: c7_46, c7_47
    c7_46 = c7_45*mu_z
    c7_47 = (1.0/4.0)*c7_0
    # --- stage: c7_48, c7_49, c7_50
    c7_48 = c7_4*c7_47*delta
    c7_49 = (3.0/8.0)*c7_32
    c7_50 = c7_47*c7_5
    # --- stage: c7_51, c7_52
    c7_51 = c7_50*lambda_0
    c7_52 = beta_0_p*c7_9
    # --- stage: c7_53, c7_54
    c7_53 = (1.0/6.0)*c7_52
    c7_54 = c7_12*c7_13
    # --- stage: c7_55
    c7_55 = c7_22*c7_54
    # --- stage: c7_56, c7_57
    c7_56 = c7_55*theta_tw
    c7_57 = c7_23*theta_1s
    # --- stage: c7_58, c7_59, c7_60, c7_61, c7_62, c7_63, ... (15 entries)
    c7_58 = c7_57*mu_z
    c7_59 = beta_0*c7_10
    c7_60 = c7_47*c7_54
    c7_61 = c7_50*mu_z
    c7_62 = (beta_0*beta_0)
    c7_63 = (beta_1c*beta_1c)
    c7_64 = (1.0/12.0)*beta_0
    c7_65 = beta_0_p*c7_10
    c7_66 = c7_10*theta_0
    c7_67 = c7_16*theta_tw
    c7_68 = c7_38*p_bar_h
    c7_69 = (7.0/32.0)*mu_y
    c7_70 = beta_0*c7_29
    c7_71 = (1.0/2.0)*c7_38
    c7_72 = c7_50*theta_1c
    # --- stage: c7_73, c7_74, c7_75, c7_76, c7_77, c7_78
    c7_73 = c7_60*theta_0
    c7_74 = mu_x*theta_0
    c7_75 = c7_47*c7_6
    c7_76 = mu_x*theta_1s
    c7_77 = c7_24*theta_tw
    c7_78 = c7_0*c7_6
    # --- stage: c7_79, c7_80, c7_81, c7_82
    c7_79 = c7_78*s_Omega
    c7_80 = (1.0/12.0)*theta_0
    c7_81 = s_Omega*theta_tw
    c7_82 = (1.0/32.0)*mu_x
    # --- stage: c7_83, c7_84, c7_85, c7_86, c7_87, c7_88, ... (14 entries)
    c7_83 = c7_32*c7_82
    c7_84 = c7_38*c7_82
    c7_85 = c7_40*c7_82
    c7_86 = mu_y*theta_1c
    c7_87 = lambda_0*s_Omega
    c7_88 = (1.0/6.0)*beta_0_p
    c7_89 = beta_0_p*theta_0
    c7_90 = c7_65*theta_tw
    c7_91 = beta_1s_p*c7_34
    c7_92 = (3.0/32.0)*mu_x
    c7_93 = c7_34*lambda_1s
    c7_94 = (5.0/32.0)*c7_33
    c7_95 = c7_8*s_Omega
    c7_96 = c7_9*mu_z
    # --- stage: c7_97, c7_98, c7_99, c7_100, c7_101, c7_102
    c7_97 = (3.0/4.0)*c7_96
    c7_98 = (3.0/8.0)*c7_95
    c7_99 = c7_21*c7_78
    c7_100 = c7_50*c7_8
    c7_101 = c7_26*s_Omega
    c7_102 = c7_13*c7_22
    # --- stage: c7_103, c7_104, c7_105, c7_106, c7_107, c7_108
    c7_103 = c7_101*c7_102
    c7_104 = (1.0/32.0)*mu_y
    c7_105 = c7_21*c7_32
    c7_106 = beta_1c_p*mu_y
    c7_107 = (1.0/32.0)*c7_35
    c7_108 = (1.0/32.0)*c7_40
    # --- stage: c7_109, c7_110, c7_111
    c7_109 = c7_108*c7_43
    c7_110 = lambda_1c*mu_y
    c7_111 = c7_101*c7_31
    # --- stage: c7_112, c7_113
    c7_112 = c7_111*c7_69
    c7_113 = c7_101*c7_13*c7_47
    # --- stage: c7_114, c7_115, c7_116, c7_117, c7_118, c7_119, ... (18 entries)
    c7_114 = c7_113*theta_0
    c7_115 = c7_103*theta_tw
    c7_116 = (beta_1s*beta_1s)
    c7_117 = c7_61*s_Omega
    c7_118 = q_bar_h*s_Omega
    c7_119 = c7_102*c7_26
    c7_120 = c7_66*s_Omega
    c7_121 = c7_104*c7_32
    c7_122 = (1.0/32.0)*c7_38
    c7_123 = (3.0/32.0)*c7_40
    c7_124 = c7_8*mu_x
    c7_125 = beta_0*c7_21
    c7_126 = s_Omega*theta_1s
    c7_127 = c7_35*c7_82
    c7_128 = c7_108*c7_21
    c7_129 = beta_0*c7_9
    c7_130 = c7_23*c7_62
    c7_131 = c7_63*c7_9
    # --- stage: c7_132, c7_133
    c7_132 = c7_116*c7_9
    c7_133 = (1.0/6.0)*mu_x
    # --- stage: c7_134, c7_135, c7_136, c7_137, c7_138, c7_139
    c7_134 = c7_129*c7_133
    c7_135 = (1.0/6.0)*c7_8
    c7_136 = (1.0/2.0)*K_beta
    c7_137 = 1.0/(R_T)
    c7_138 = (mu_xT*mu_xT)
    c7_139 = (mu_yT*mu_yT)
    # --- stage: c7_140
    c7_140 = N_bT*c7_137*c_T
    # --- stage: c7_141
    c7_141 = a_0T*c7_140
    # --- stage: c7_142, c7_143, c7_144
    c7_142 = c7_141*c7_47
    c7_143 = (beta_1cT*beta_1cT)
    c7_144 = c7_1*c7_141
    # --- stage: c7_145, c7_146, c7_147, c7_148
    c7_145 = c7_143*c7_144
    c7_146 = (beta_1sT*beta_1sT)
    c7_147 = c7_0*c7_141
    c7_148 = a_0T*c7_140*c7_22
    # --- stage: c7_149, c7_150, c7_151, c7_152, c7_153, c7_154
    c7_149 = (beta_0T*beta_0T)*c7_148
    c7_150 = (1.0/32.0)*c7_147
    c7_151 = (3.0/32.0)*c7_147
    c7_152 = math.tan(delta_3T)
    c7_153 = lambda_0T*mu_xT
    c7_154 = (1.0/6.0)*beta_0T
    # --- stage: c7_155, c7_156
    c7_155 = c7_147*c7_154
    c7_156 = mu_yT*s_Omega
    # --- stage: c7_157, c7_158, c7_159
    c7_157 = beta_1cT*c7_156
    c7_158 = beta_1sT*c7_152
    c7_159 = c7_152*mu_xT
    # --- stage: d_c7_6__p, d_c7_6__r, d_c7_6__Omega
    d_c7_6__p = c7_5*d_p_bar_h__p
    d_c7_6__r = c7_5*d_p_bar_h__r
    d_c7_6__Omega = c7_5*d_p_bar_h__Omega
    # --- stage: d_c7_7__p, d_c7_7__r, d_c7_7__Omega, d_c7_8__v, d_c7_8__p, d_c7_8__r, ... (11 entries)
    d_c7_7__p = c7_1*d_c7_6__p
    d_c7_7__r = c7_1*d_c7_6__r
    d_c7_7__Omega = c7_1*d_c7_6__Omega
    d_c7_8__v = beta_0*d_mu_y__v
    d_c7_8__p = beta_0*d_mu_y__p
    d_c7_8__r = beta_0*d_mu_y__r
    d_c7_8__Phi = beta_0*d_mu_y__Phi
    d_c7_8__Theta = beta_0*d_mu_y__Theta
    d_c7_8__Psi = beta_0*d_mu_y__Psi
    d_c7_8__beta_0 = mu_y
    d_c7_8__Omega = beta_0*d_mu_y__Omega
    # --- stage: d_c7_11__v, d_c7_11__p, d_c7_11__r, d_c7_11__Phi, d_c7_11__Theta, d_c7_11__Psi, ... (9 entries)
    d_c7_11__v = c7_10*d_c7_8__v
    d_c7_11__p = c7_10*d_c7_8__p
    d_c7_11__r = c7_10*d_c7_8__r
    d_c7_11__Phi = c7_10*d_c7_8__Phi
    d_c7_11__Theta = c7_10*d_c7_8__Theta
    d_c7_11__Psi = c7_10*d_c7_8__Psi
    d_c7_11__beta_0 = c7_10*d_c7_8__beta_0
    d_c7_11__Omega = c7_10*d_c7_8__Omega
    d_c7_12__beta_1c = N_b
    # --- stage: d_c7_15__beta_1c, d_c7_17__theta_1s, d_c7_18__u, d_c7_18__w, d_c7_18__q, d_c7_18__Phi, ... (10 entries)
    tmp88 = 2.0*mu_x
    d_c7_15__beta_1c = c7_14*d_c7_12__beta_1c
    d_c7_17__theta_1s = c7_16*s_Omega
    d_c7_18__u = d_mu_x__u*tmp88
    d_c7_18__w = d_mu_x__w*tmp88
    d_c7_18__q = d_mu_x__q*tmp88
    d_c7_18__Phi = d_mu_x__Phi*tmp88
    d_c7_18__Theta = d_mu_x__Theta*tmp88
    d_c7_18__Psi = d_mu_x__Psi*tmp88
    d_c7_18__Omega = d_mu_x__Omega*tmp88
    d_c7_19__theta_0 = 1.0/6.0
    # --- stage: d_c7_20__theta_0, d_c7_21__u, d_c7_21__w, d_c7_21__q, d_c7_21__Phi, d_c7_21__Theta, ... (15 entries)
    d_c7_20__theta_0 = c7_9*d_c7_19__theta_0
    d_c7_21__u = d_mu_x__u*s_Omega
    d_c7_21__w = d_mu_x__w*s_Omega
    d_c7_21__q = d_mu_x__q*s_Omega
    d_c7_21__Phi = d_mu_x__Phi*s_Omega
    d_c7_21__Theta = d_mu_x__Theta*s_Omega
    d_c7_21__Psi = d_mu_x__Psi*s_Omega
    d_c7_21__Omega = d_mu_x__Omega*s_Omega
    d_c7_24__u = c7_23*d_mu_x__u
    d_c7_24__w = c7_23*d_mu_x__w
    d_c7_24__q = c7_23*d_mu_x__q
    d_c7_24__Phi = c7_23*d_mu_x__Phi
    d_c7_24__Theta = c7_23*d_mu_x__Theta
    d_c7_24__Psi = c7_23*d_mu_x__Psi
    d_c7_24__Omega = c7_23*d_mu_x__Omega
    # --- stage: d_c7_25__u, d_c7_25__w, d_c7_25__q, d_c7_25__Phi, d_c7_25__Theta, d_c7_25__Psi, ... (26 entries)
    tmp89 = 2.0*mu_y
    d_c7_25__u = d_c7_24__u*s_Omega
    d_c7_25__w = d_c7_24__w*s_Omega
    d_c7_25__q = d_c7_24__q*s_Omega
    d_c7_25__Phi = d_c7_24__Phi*s_Omega
    d_c7_25__Theta = d_c7_24__Theta*s_Omega
    d_c7_25__Psi = d_c7_24__Psi*s_Omega
    d_c7_25__Omega = d_c7_24__Omega*s_Omega
    d_c7_26__beta_1s = N_b
    d_c7_27__u = d_mu_x__u*mu_y
    d_c7_27__v = d_mu_y__v*mu_x
    d_c7_27__w = d_mu_x__w*mu_y
    d_c7_27__p = d_mu_y__p*mu_x
    d_c7_27__q = d_mu_x__q*mu_y
    d_c7_27__r = d_mu_y__r*mu_x
    d_c7_27__Phi = d_mu_x__Phi*mu_y + d_mu_y__Phi*mu_x
    d_c7_27__Theta = d_mu_x__Theta*mu_y + d_mu_y__Theta*mu_x
    d_c7_27__Psi = d_mu_x__Psi*mu_y + d_mu_y__Psi*mu_x
    d_c7_27__Omega = d_mu_x__Omega*mu_y + d_mu_y__Omega*mu_x
    d_c7_28__theta_1c = c7_16
    d_c7_29__v = d_mu_y__v*tmp89
    d_c7_29__p = d_mu_y__p*tmp89
    d_c7_29__r = d_mu_y__r*tmp89
    d_c7_29__Phi = d_mu_y__Phi*tmp89
    d_c7_29__Theta = d_mu_y__Theta*tmp89
    d_c7_29__Psi = d_mu_y__Psi*tmp89
    d_c7_29__Omega = d_mu_y__Omega*tmp89
    # --- stage: d_c7_30__v, d_c7_30__p, d_c7_30__r, d_c7_30__Phi, d_c7_30__Theta, d_c7_30__Psi, ... (8 entries)
    d_c7_30__v = (1.0/32.0)*d_c7_29__v
    d_c7_30__p = (1.0/32.0)*d_c7_29__p
    d_c7_30__r = (1.0/32.0)*d_c7_29__r
    d_c7_30__Phi = (1.0/32.0)*d_c7_29__Phi
    d_c7_30__Theta = (1.0/32.0)*d_c7_29__Theta
    d_c7_30__Psi = (1.0/32.0)*d_c7_29__Psi
    d_c7_30__Omega = (1.0/32.0)*d_c7_29__Omega
    d_c7_32__beta_1c = c7_31*d_c7_12__beta_1c
    # --- stage: d_c7_33__beta_1c, d_c7_34__theta_1s
    d_c7_33__beta_1c = d_c7_32__beta_1c*s_Omega
    d_c7_34__theta_1s = c7_9
    # --- stage: d_c7_35__theta_1s, d_c7_36__u, d_c7_36__w, d_c7_36__q, d_c7_36__Phi, d_c7_36__Theta, ... (17 entries)
    d_c7_35__theta_1s = d_c7_34__theta_1s*s_Omega
    d_c7_36__u = (3.0/32.0)*d_c7_18__u
    d_c7_36__w = (3.0/32.0)*d_c7_18__w
    d_c7_36__q = (3.0/32.0)*d_c7_18__q
    d_c7_36__Phi = (3.0/32.0)*d_c7_18__Phi
    d_c7_36__Theta = (3.0/32.0)*d_c7_18__Theta
    d_c7_36__Psi = (3.0/32.0)*d_c7_18__Psi
    d_c7_36__Omega = (3.0/32.0)*d_c7_18__Omega
    d_c7_37__q = c7_16*d_q_bar_h__q
    d_c7_37__Omega = c7_16*d_q_bar_h__Omega
    d_c7_38__beta_1s = c7_31*d_c7_26__beta_1s
    d_c7_39__v = c7_38*d_c7_30__v
    d_c7_39__p = c7_38*d_c7_30__p
    d_c7_39__r = c7_38*d_c7_30__r
    d_c7_39__Phi = c7_38*d_c7_30__Phi
    d_c7_39__Theta = c7_38*d_c7_30__Theta
    d_c7_39__Psi = c7_38*d_c7_30__Psi
    # --- stage: d_c7_39__beta_1s, d_c7_39__Omega, d_c7_40__theta_1c, d_c7_41__u, d_c7_41__w, d_c7_41__q, ... (31 entries)
    d_c7_39__beta_1s = c7_30*d_c7_38__beta_1s
    d_c7_39__Omega = c7_38*d_c7_30__Omega
    d_c7_40__theta_1c = c7_9
    d_c7_41__u = (1.0/32.0)*d_c7_18__u
    d_c7_41__w = (1.0/32.0)*d_c7_18__w
    d_c7_41__q = (1.0/32.0)*d_c7_18__q
    d_c7_41__Phi = (1.0/32.0)*d_c7_18__Phi
    d_c7_41__Theta = (1.0/32.0)*d_c7_18__Theta
    d_c7_41__Psi = (1.0/32.0)*d_c7_18__Psi
    d_c7_41__Omega = (1.0/32.0)*d_c7_18__Omega
    d_c7_42__v = (3.0/32.0)*d_c7_29__v
    d_c7_42__p = (3.0/32.0)*d_c7_29__p
    d_c7_42__r = (3.0/32.0)*d_c7_29__r
    d_c7_42__Phi = (3.0/32.0)*d_c7_29__Phi
    d_c7_42__Theta = (3.0/32.0)*d_c7_29__Theta
    d_c7_42__Psi = (3.0/32.0)*d_c7_29__Psi
    d_c7_42__Omega = (3.0/32.0)*d_c7_29__Omega
    d_c7_43__v = d_mu_y__v*s_Omega
    d_c7_43__p = d_mu_y__p*s_Omega
    d_c7_43__r = d_mu_y__r*s_Omega
    d_c7_43__Phi = d_mu_y__Phi*s_Omega
    d_c7_43__Theta = d_mu_y__Theta*s_Omega
    d_c7_43__Psi = d_mu_y__Psi*s_Omega
    d_c7_43__Omega = d_mu_y__Omega*s_Omega
    d_c7_44__v = c7_23*d_mu_y__v
    d_c7_44__p = c7_23*d_mu_y__p
    d_c7_44__r = c7_23*d_mu_y__r
    d_c7_44__Phi = c7_23*d_mu_y__Phi
    d_c7_44__Theta = c7_23*d_mu_y__Theta
    d_c7_44__Psi = c7_23*d_mu_y__Psi
    d_c7_44__Omega = c7_23*d_mu_y__Omega
    # --- stage: d_c7_45__v, d_c7_45__p, d_c7_45__r, d_c7_45__Phi, d_c7_45__Theta, d_c7_45__Psi, ... (8 entries)
    d_c7_45__v = d_c7_44__v*s_Omega
    d_c7_45__p = d_c7_44__p*s_Omega
    d_c7_45__r = d_c7_44__r*s_Omega
    d_c7_45__Phi = d_c7_44__Phi*s_Omega
    d_c7_45__Theta = d_c7_44__Theta*s_Omega
    d_c7_45__Psi = d_c7_44__Psi*s_Omega
    d_c7_45__Omega = d_c7_44__Omega*s_Omega
    d_c7_46__u = c7_45*d_mu_z__u
    # --- stage: d_c7_46__v, d_c7_46__w, d_c7_46__p, d_c7_46__q, d_c7_46__r, d_c7_46__Phi, ... (32 entries)
    tmp90 = c7_4*c7_47
    d_c7_46__v = d_c7_45__v*mu_z
    d_c7_46__w = c7_45*d_mu_z__w
    d_c7_46__p = d_c7_45__p*mu_z
    d_c7_46__q = c7_45*d_mu_z__q
    d_c7_46__r = d_c7_45__r*mu_z
    d_c7_46__Phi = c7_45*d_mu_z__Phi + d_c7_45__Phi*mu_z
    d_c7_46__Theta = c7_45*d_mu_z__Theta + d_c7_45__Theta*mu_z
    d_c7_46__Psi = c7_45*d_mu_z__Psi + d_c7_45__Psi*mu_z
    d_c7_46__Omega = c7_45*d_mu_z__Omega + d_c7_45__Omega*mu_z
    d_c7_48__u = d_delta__u*tmp90
    d_c7_48__v = d_delta__v*tmp90
    d_c7_48__w = d_delta__w*tmp90
    d_c7_48__p = d_delta__p*tmp90
    d_c7_48__q = d_delta__q*tmp90
    d_c7_48__r = d_delta__r*tmp90
    d_c7_48__Phi = d_delta__Phi*tmp90
    d_c7_48__Theta = d_delta__Theta*tmp90
    d_c7_48__Psi = d_delta__Psi*tmp90
    d_c7_48__beta_0_dot = d_delta__beta_0_dot*tmp90
    d_c7_48__beta_1c_dot = d_delta__beta_1c_dot*tmp90
    d_c7_48__beta_1s_dot = d_delta__beta_1s_dot*tmp90
    d_c7_48__lambda_0 = d_delta__lambda_0*tmp90
    d_c7_48__lambda_1s = d_delta__lambda_1s*tmp90
    d_c7_48__lambda_1c = d_delta__lambda_1c*tmp90
    d_c7_48__Omega = d_delta__Omega*tmp90
    d_c7_48__theta_0 = d_delta__theta_0*tmp90
    d_c7_48__theta_1s = d_delta__theta_1s*tmp90
    d_c7_48__theta_1c = d_delta__theta_1c*tmp90
    d_c7_49__beta_1c = (3.0/8.0)*d_c7_32__beta_1c
    d_c7_51__lambda_0 = c7_50
    d_c7_52__beta_0_dot = c7_9*d_beta_0_p__beta_0_dot
    d_c7_52__Omega = c7_9*d_beta_0_p__Omega
    # --- stage: d_c7_53__beta_0_dot, d_c7_53__Omega, d_c7_54__beta_1c
    d_c7_53__beta_0_dot = (1.0/6.0)*d_c7_52__beta_0_dot
    d_c7_53__Omega = (1.0/6.0)*d_c7_52__Omega
    d_c7_54__beta_1c = c7_13*d_c7_12__beta_1c
    # --- stage: d_c7_55__beta_1c
    d_c7_55__beta_1c = c7_22*d_c7_54__beta_1c
    # --- stage: d_c7_56__beta_1c, d_c7_57__theta_1s, d_c7_58__u, d_c7_58__w, d_c7_58__q, d_c7_58__Phi, ... (9 entries)
    d_c7_56__beta_1c = d_c7_55__beta_1c*theta_tw
    d_c7_57__theta_1s = c7_23
    d_c7_58__u = c7_57*d_mu_z__u
    d_c7_58__w = c7_57*d_mu_z__w
    d_c7_58__q = c7_57*d_mu_z__q
    d_c7_58__Phi = c7_57*d_mu_z__Phi
    d_c7_58__Theta = c7_57*d_mu_z__Theta
    d_c7_58__Psi = c7_57*d_mu_z__Psi
    d_c7_58__Omega = c7_57*d_mu_z__Omega
    # --- stage: d_c7_58__theta_1s, d_c7_59__beta_0, d_c7_60__beta_1c, d_c7_61__u, d_c7_61__w, d_c7_61__q, ... (37 entries)
    d_c7_58__theta_1s = d_c7_57__theta_1s*mu_z
    d_c7_59__beta_0 = c7_10
    d_c7_60__beta_1c = c7_47*d_c7_54__beta_1c
    d_c7_61__u = c7_50*d_mu_z__u
    d_c7_61__w = c7_50*d_mu_z__w
    d_c7_61__q = c7_50*d_mu_z__q
    d_c7_61__Phi = c7_50*d_mu_z__Phi
    d_c7_61__Theta = c7_50*d_mu_z__Theta
    d_c7_61__Psi = c7_50*d_mu_z__Psi
    d_c7_61__Omega = c7_50*d_mu_z__Omega
    d_c7_62__beta_0 = 2.0*beta_0
    d_c7_63__beta_1c = 2.0*beta_1c
    d_c7_64__beta_0 = 1.0/12.0
    d_c7_65__beta_0_dot = c7_10*d_beta_0_p__beta_0_dot
    d_c7_65__Omega = c7_10*d_beta_0_p__Omega
    d_c7_66__theta_0 = c7_10
    d_c7_68__p = c7_38*d_p_bar_h__p
    d_c7_68__r = c7_38*d_p_bar_h__r
    d_c7_68__beta_1s = d_c7_38__beta_1s*p_bar_h
    d_c7_68__Omega = c7_38*d_p_bar_h__Omega
    d_c7_69__v = (7.0/32.0)*d_mu_y__v
    d_c7_69__p = (7.0/32.0)*d_mu_y__p
    d_c7_69__r = (7.0/32.0)*d_mu_y__r
    d_c7_69__Phi = (7.0/32.0)*d_mu_y__Phi
    d_c7_69__Theta = (7.0/32.0)*d_mu_y__Theta
    d_c7_69__Psi = (7.0/32.0)*d_mu_y__Psi
    d_c7_69__Omega = (7.0/32.0)*d_mu_y__Omega
    d_c7_70__v = beta_0*d_c7_29__v
    d_c7_70__p = beta_0*d_c7_29__p
    d_c7_70__r = beta_0*d_c7_29__r
    d_c7_70__Phi = beta_0*d_c7_29__Phi
    d_c7_70__Theta = beta_0*d_c7_29__Theta
    d_c7_70__Psi = beta_0*d_c7_29__Psi
    d_c7_70__beta_0 = c7_29
    d_c7_70__Omega = beta_0*d_c7_29__Omega
    d_c7_71__beta_1s = (1.0/2.0)*d_c7_38__beta_1s
    d_c7_72__theta_1c = c7_50
    # --- stage: d_c7_73__beta_1c, d_c7_73__theta_0, d_c7_74__u, d_c7_74__w, d_c7_74__q, d_c7_74__Phi, ... (31 entries)
    d_c7_73__beta_1c = d_c7_60__beta_1c*theta_0
    d_c7_73__theta_0 = c7_60
    d_c7_74__u = d_mu_x__u*theta_0
    d_c7_74__w = d_mu_x__w*theta_0
    d_c7_74__q = d_mu_x__q*theta_0
    d_c7_74__Phi = d_mu_x__Phi*theta_0
    d_c7_74__Theta = d_mu_x__Theta*theta_0
    d_c7_74__Psi = d_mu_x__Psi*theta_0
    d_c7_74__Omega = d_mu_x__Omega*theta_0
    d_c7_74__theta_0 = mu_x
    d_c7_75__p = c7_47*d_c7_6__p
    d_c7_75__r = c7_47*d_c7_6__r
    d_c7_75__Omega = c7_47*d_c7_6__Omega
    d_c7_76__u = d_mu_x__u*theta_1s
    d_c7_76__w = d_mu_x__w*theta_1s
    d_c7_76__q = d_mu_x__q*theta_1s
    d_c7_76__Phi = d_mu_x__Phi*theta_1s
    d_c7_76__Theta = d_mu_x__Theta*theta_1s
    d_c7_76__Psi = d_mu_x__Psi*theta_1s
    d_c7_76__Omega = d_mu_x__Omega*theta_1s
    d_c7_76__theta_1s = mu_x
    d_c7_77__u = d_c7_24__u*theta_tw
    d_c7_77__w = d_c7_24__w*theta_tw
    d_c7_77__q = d_c7_24__q*theta_tw
    d_c7_77__Phi = d_c7_24__Phi*theta_tw
    d_c7_77__Theta = d_c7_24__Theta*theta_tw
    d_c7_77__Psi = d_c7_24__Psi*theta_tw
    d_c7_77__Omega = d_c7_24__Omega*theta_tw
    d_c7_78__p = c7_0*d_c7_6__p
    d_c7_78__r = c7_0*d_c7_6__r
    d_c7_78__Omega = c7_0*d_c7_6__Omega
    # --- stage: d_c7_79__p, d_c7_79__r, d_c7_79__Omega, d_c7_80__theta_0, d_c7_82__u, d_c7_82__w, ... (11 entries)
    d_c7_79__p = d_c7_78__p*s_Omega
    d_c7_79__r = d_c7_78__r*s_Omega
    d_c7_79__Omega = d_c7_78__Omega*s_Omega
    d_c7_80__theta_0 = 1.0/12.0
    d_c7_82__u = (1.0/32.0)*d_mu_x__u
    d_c7_82__w = (1.0/32.0)*d_mu_x__w
    d_c7_82__q = (1.0/32.0)*d_mu_x__q
    d_c7_82__Phi = (1.0/32.0)*d_mu_x__Phi
    d_c7_82__Theta = (1.0/32.0)*d_mu_x__Theta
    d_c7_82__Psi = (1.0/32.0)*d_mu_x__Psi
    d_c7_82__Omega = (1.0/32.0)*d_mu_x__Omega
    # --- stage: d_c7_83__u, d_c7_83__w, d_c7_83__q, d_c7_83__Phi, d_c7_83__Theta, d_c7_83__Psi, ... (68 entries)
    d_c7_83__u = c7_32*d_c7_82__u
    d_c7_83__w = c7_32*d_c7_82__w
    d_c7_83__q = c7_32*d_c7_82__q
    d_c7_83__Phi = c7_32*d_c7_82__Phi
    d_c7_83__Theta = c7_32*d_c7_82__Theta
    d_c7_83__Psi = c7_32*d_c7_82__Psi
    d_c7_83__beta_1c = c7_82*d_c7_32__beta_1c
    d_c7_83__Omega = c7_32*d_c7_82__Omega
    d_c7_84__u = c7_38*d_c7_82__u
    d_c7_84__w = c7_38*d_c7_82__w
    d_c7_84__q = c7_38*d_c7_82__q
    d_c7_84__Phi = c7_38*d_c7_82__Phi
    d_c7_84__Theta = c7_38*d_c7_82__Theta
    d_c7_84__Psi = c7_38*d_c7_82__Psi
    d_c7_84__beta_1s = c7_82*d_c7_38__beta_1s
    d_c7_84__Omega = c7_38*d_c7_82__Omega
    d_c7_85__u = c7_40*d_c7_82__u
    d_c7_85__w = c7_40*d_c7_82__w
    d_c7_85__q = c7_40*d_c7_82__q
    d_c7_85__Phi = c7_40*d_c7_82__Phi
    d_c7_85__Theta = c7_40*d_c7_82__Theta
    d_c7_85__Psi = c7_40*d_c7_82__Psi
    d_c7_85__Omega = c7_40*d_c7_82__Omega
    d_c7_85__theta_1c = c7_82*d_c7_40__theta_1c
    d_c7_86__v = d_mu_y__v*theta_1c
    d_c7_86__p = d_mu_y__p*theta_1c
    d_c7_86__r = d_mu_y__r*theta_1c
    d_c7_86__Phi = d_mu_y__Phi*theta_1c
    d_c7_86__Theta = d_mu_y__Theta*theta_1c
    d_c7_86__Psi = d_mu_y__Psi*theta_1c
    d_c7_86__Omega = d_mu_y__Omega*theta_1c
    d_c7_86__theta_1c = mu_y
    d_c7_87__lambda_0 = s_Omega
    d_c7_88__beta_0_dot = (1.0/6.0)*d_beta_0_p__beta_0_dot
    d_c7_88__Omega = (1.0/6.0)*d_beta_0_p__Omega
    d_c7_89__beta_0_dot = d_beta_0_p__beta_0_dot*theta_0
    d_c7_89__Omega = d_beta_0_p__Omega*theta_0
    d_c7_89__theta_0 = beta_0_p
    d_c7_90__beta_0_dot = d_c7_65__beta_0_dot*theta_tw
    d_c7_90__Omega = d_c7_65__Omega*theta_tw
    d_c7_91__beta_1s_dot = c7_34*d_beta_1s_p__beta_1s_dot
    d_c7_91__Omega = c7_34*d_beta_1s_p__Omega
    d_c7_91__theta_1s = beta_1s_p*d_c7_34__theta_1s
    d_c7_92__u = (3.0/32.0)*d_mu_x__u
    d_c7_92__w = (3.0/32.0)*d_mu_x__w
    d_c7_92__q = (3.0/32.0)*d_mu_x__q
    d_c7_92__Phi = (3.0/32.0)*d_mu_x__Phi
    d_c7_92__Theta = (3.0/32.0)*d_mu_x__Theta
    d_c7_92__Psi = (3.0/32.0)*d_mu_x__Psi
    d_c7_92__Omega = (3.0/32.0)*d_mu_x__Omega
    d_c7_93__lambda_1s = c7_34
    d_c7_93__theta_1s = d_c7_34__theta_1s*lambda_1s
    d_c7_94__beta_1c = (5.0/32.0)*d_c7_33__beta_1c
    d_c7_95__v = d_c7_8__v*s_Omega
    d_c7_95__p = d_c7_8__p*s_Omega
    d_c7_95__r = d_c7_8__r*s_Omega
    d_c7_95__Phi = d_c7_8__Phi*s_Omega
    d_c7_95__Theta = d_c7_8__Theta*s_Omega
    d_c7_95__Psi = d_c7_8__Psi*s_Omega
    d_c7_95__beta_0 = d_c7_8__beta_0*s_Omega
    d_c7_95__Omega = d_c7_8__Omega*s_Omega
    d_c7_96__u = c7_9*d_mu_z__u
    d_c7_96__w = c7_9*d_mu_z__w
    d_c7_96__q = c7_9*d_mu_z__q
    d_c7_96__Phi = c7_9*d_mu_z__Phi
    d_c7_96__Theta = c7_9*d_mu_z__Theta
    d_c7_96__Psi = c7_9*d_mu_z__Psi
    d_c7_96__Omega = c7_9*d_mu_z__Omega
    # --- stage: d_c7_97__u, d_c7_97__w, d_c7_97__q, d_c7_97__Phi, d_c7_97__Theta, d_c7_97__Psi, ... (33 entries)
    d_c7_97__u = (3.0/4.0)*d_c7_96__u
    d_c7_97__w = (3.0/4.0)*d_c7_96__w
    d_c7_97__q = (3.0/4.0)*d_c7_96__q
    d_c7_97__Phi = (3.0/4.0)*d_c7_96__Phi
    d_c7_97__Theta = (3.0/4.0)*d_c7_96__Theta
    d_c7_97__Psi = (3.0/4.0)*d_c7_96__Psi
    d_c7_97__Omega = (3.0/4.0)*d_c7_96__Omega
    d_c7_98__v = (3.0/8.0)*d_c7_95__v
    d_c7_98__p = (3.0/8.0)*d_c7_95__p
    d_c7_98__r = (3.0/8.0)*d_c7_95__r
    d_c7_98__Phi = (3.0/8.0)*d_c7_95__Phi
    d_c7_98__Theta = (3.0/8.0)*d_c7_95__Theta
    d_c7_98__Psi = (3.0/8.0)*d_c7_95__Psi
    d_c7_98__beta_0 = (3.0/8.0)*d_c7_95__beta_0
    d_c7_98__Omega = (3.0/8.0)*d_c7_95__Omega
    d_c7_99__u = c7_78*d_c7_21__u
    d_c7_99__w = c7_78*d_c7_21__w
    d_c7_99__p = c7_21*d_c7_78__p
    d_c7_99__q = c7_78*d_c7_21__q
    d_c7_99__r = c7_21*d_c7_78__r
    d_c7_99__Phi = c7_78*d_c7_21__Phi
    d_c7_99__Theta = c7_78*d_c7_21__Theta
    d_c7_99__Psi = c7_78*d_c7_21__Psi
    d_c7_99__Omega = c7_21*d_c7_78__Omega + c7_78*d_c7_21__Omega
    d_c7_100__v = c7_50*d_c7_8__v
    d_c7_100__p = c7_50*d_c7_8__p
    d_c7_100__r = c7_50*d_c7_8__r
    d_c7_100__Phi = c7_50*d_c7_8__Phi
    d_c7_100__Theta = c7_50*d_c7_8__Theta
    d_c7_100__Psi = c7_50*d_c7_8__Psi
    d_c7_100__beta_0 = c7_50*d_c7_8__beta_0
    d_c7_100__Omega = c7_50*d_c7_8__Omega
    d_c7_101__beta_1s = d_c7_26__beta_1s*s_Omega
    # --- stage: d_c7_103__beta_1s, d_c7_104__v, d_c7_104__p, d_c7_104__r, d_c7_104__Phi, d_c7_104__Theta, ... (33 entries)
    d_c7_103__beta_1s = c7_102*d_c7_101__beta_1s
    d_c7_104__v = (1.0/32.0)*d_mu_y__v
    d_c7_104__p = (1.0/32.0)*d_mu_y__p
    d_c7_104__r = (1.0/32.0)*d_mu_y__r
    d_c7_104__Phi = (1.0/32.0)*d_mu_y__Phi
    d_c7_104__Theta = (1.0/32.0)*d_mu_y__Theta
    d_c7_104__Psi = (1.0/32.0)*d_mu_y__Psi
    d_c7_104__Omega = (1.0/32.0)*d_mu_y__Omega
    d_c7_105__u = c7_32*d_c7_21__u
    d_c7_105__w = c7_32*d_c7_21__w
    d_c7_105__q = c7_32*d_c7_21__q
    d_c7_105__Phi = c7_32*d_c7_21__Phi
    d_c7_105__Theta = c7_32*d_c7_21__Theta
    d_c7_105__Psi = c7_32*d_c7_21__Psi
    d_c7_105__beta_1c = c7_21*d_c7_32__beta_1c
    d_c7_105__Omega = c7_32*d_c7_21__Omega
    d_c7_106__v = beta_1c_p*d_mu_y__v
    d_c7_106__p = beta_1c_p*d_mu_y__p
    d_c7_106__r = beta_1c_p*d_mu_y__r
    d_c7_106__Phi = beta_1c_p*d_mu_y__Phi
    d_c7_106__Theta = beta_1c_p*d_mu_y__Theta
    d_c7_106__Psi = beta_1c_p*d_mu_y__Psi
    d_c7_106__beta_1c_dot = d_beta_1c_p__beta_1c_dot*mu_y
    d_c7_106__Omega = beta_1c_p*d_mu_y__Omega + d_beta_1c_p__Omega*mu_y
    d_c7_107__theta_1s = (1.0/32.0)*d_c7_35__theta_1s
    d_c7_108__theta_1c = (1.0/32.0)*d_c7_40__theta_1c
    d_c7_109__v = c7_108*d_c7_43__v
    d_c7_109__p = c7_108*d_c7_43__p
    d_c7_109__r = c7_108*d_c7_43__r
    d_c7_109__Phi = c7_108*d_c7_43__Phi
    d_c7_109__Theta = c7_108*d_c7_43__Theta
    d_c7_109__Psi = c7_108*d_c7_43__Psi
    d_c7_109__Omega = c7_108*d_c7_43__Omega
    # --- stage: d_c7_109__theta_1c, d_c7_110__v, d_c7_110__p, d_c7_110__r, d_c7_110__Phi, d_c7_110__Theta, ... (16 entries)
    d_c7_109__theta_1c = c7_43*d_c7_108__theta_1c
    d_c7_110__v = d_mu_y__v*lambda_1c
    d_c7_110__p = d_mu_y__p*lambda_1c
    d_c7_110__r = d_mu_y__r*lambda_1c
    d_c7_110__Phi = d_mu_y__Phi*lambda_1c
    d_c7_110__Theta = d_mu_y__Theta*lambda_1c
    d_c7_110__Psi = d_mu_y__Psi*lambda_1c
    d_c7_110__lambda_1c = mu_y
    d_c7_110__Omega = d_mu_y__Omega*lambda_1c
    d_c7_111__beta_1s = c7_31*d_c7_101__beta_1s
    d_c7_112__v = c7_111*d_c7_69__v
    d_c7_112__p = c7_111*d_c7_69__p
    d_c7_112__r = c7_111*d_c7_69__r
    d_c7_112__Phi = c7_111*d_c7_69__Phi
    d_c7_112__Theta = c7_111*d_c7_69__Theta
    d_c7_112__Psi = c7_111*d_c7_69__Psi
    # --- stage: d_c7_112__beta_1s, d_c7_112__Omega, d_c7_113__beta_1s
    d_c7_112__beta_1s = c7_69*d_c7_111__beta_1s
    d_c7_112__Omega = c7_111*d_c7_69__Omega
    d_c7_113__beta_1s = c7_13*c7_47*d_c7_101__beta_1s
    # --- stage: d_c7_114__beta_1s, d_c7_114__theta_0, d_c7_115__beta_1s, d_c7_116__beta_1s, d_c7_117__u, d_c7_117__w, ... (64 entries)
    d_c7_114__beta_1s = d_c7_113__beta_1s*theta_0
    d_c7_114__theta_0 = c7_113
    d_c7_115__beta_1s = d_c7_103__beta_1s*theta_tw
    d_c7_116__beta_1s = 2.0*beta_1s
    d_c7_117__u = d_c7_61__u*s_Omega
    d_c7_117__w = d_c7_61__w*s_Omega
    d_c7_117__q = d_c7_61__q*s_Omega
    d_c7_117__Phi = d_c7_61__Phi*s_Omega
    d_c7_117__Theta = d_c7_61__Theta*s_Omega
    d_c7_117__Psi = d_c7_61__Psi*s_Omega
    d_c7_117__Omega = d_c7_61__Omega*s_Omega
    d_c7_118__q = d_q_bar_h__q*s_Omega
    d_c7_118__Omega = d_q_bar_h__Omega*s_Omega
    d_c7_119__beta_1s = c7_102*d_c7_26__beta_1s
    d_c7_120__theta_0 = d_c7_66__theta_0*s_Omega
    d_c7_121__v = c7_32*d_c7_104__v
    d_c7_121__p = c7_32*d_c7_104__p
    d_c7_121__r = c7_32*d_c7_104__r
    d_c7_121__Phi = c7_32*d_c7_104__Phi
    d_c7_121__Theta = c7_32*d_c7_104__Theta
    d_c7_121__Psi = c7_32*d_c7_104__Psi
    d_c7_121__beta_1c = c7_104*d_c7_32__beta_1c
    d_c7_121__Omega = c7_32*d_c7_104__Omega
    d_c7_122__beta_1s = (1.0/32.0)*d_c7_38__beta_1s
    d_c7_123__theta_1c = (3.0/32.0)*d_c7_40__theta_1c
    d_c7_124__u = c7_8*d_mu_x__u
    d_c7_124__v = d_c7_8__v*mu_x
    d_c7_124__w = c7_8*d_mu_x__w
    d_c7_124__p = d_c7_8__p*mu_x
    d_c7_124__q = c7_8*d_mu_x__q
    d_c7_124__r = d_c7_8__r*mu_x
    d_c7_124__Phi = c7_8*d_mu_x__Phi + d_c7_8__Phi*mu_x
    d_c7_124__Theta = c7_8*d_mu_x__Theta + d_c7_8__Theta*mu_x
    d_c7_124__Psi = c7_8*d_mu_x__Psi + d_c7_8__Psi*mu_x
    d_c7_124__beta_0 = d_c7_8__beta_0*mu_x
    d_c7_124__Omega = c7_8*d_mu_x__Omega + d_c7_8__Omega*mu_x
    d_c7_125__u = beta_0*d_c7_21__u
    d_c7_125__w = beta_0*d_c7_21__w
    d_c7_125__q = beta_0*d_c7_21__q
    d_c7_125__Phi = beta_0*d_c7_21__Phi
    d_c7_125__Theta = beta_0*d_c7_21__Theta
    d_c7_125__Psi = beta_0*d_c7_21__Psi
    d_c7_125__beta_0 = c7_21
    d_c7_125__Omega = beta_0*d_c7_21__Omega
    d_c7_126__theta_1s = s_Omega
    d_c7_127__u = c7_35*d_c7_82__u
    d_c7_127__w = c7_35*d_c7_82__w
    d_c7_127__q = c7_35*d_c7_82__q
    d_c7_127__Phi = c7_35*d_c7_82__Phi
    d_c7_127__Theta = c7_35*d_c7_82__Theta
    d_c7_127__Psi = c7_35*d_c7_82__Psi
    d_c7_127__Omega = c7_35*d_c7_82__Omega
    d_c7_127__theta_1s = c7_82*d_c7_35__theta_1s
    d_c7_128__u = c7_108*d_c7_21__u
    d_c7_128__w = c7_108*d_c7_21__w
    d_c7_128__q = c7_108*d_c7_21__q
    d_c7_128__Phi = c7_108*d_c7_21__Phi
    d_c7_128__Theta = c7_108*d_c7_21__Theta
    d_c7_128__Psi = c7_108*d_c7_21__Psi
    d_c7_128__Omega = c7_108*d_c7_21__Omega
    d_c7_128__theta_1c = c7_21*d_c7_108__theta_1c
    d_c7_129__beta_0 = c7_9
    d_c7_130__beta_0 = c7_23*d_c7_62__beta_0
    d_c7_131__beta_1c = c7_9*d_c7_63__beta_1c
    # --- stage: d_c7_132__beta_1s, d_c7_133__u, d_c7_133__w, d_c7_133__q, d_c7_133__Phi, d_c7_133__Theta, ... (8 entries)
    d_c7_132__beta_1s = c7_9*d_c7_116__beta_1s
    d_c7_133__u = (1.0/6.0)*d_mu_x__u
    d_c7_133__w = (1.0/6.0)*d_mu_x__w
    d_c7_133__q = (1.0/6.0)*d_mu_x__q
    d_c7_133__Phi = (1.0/6.0)*d_mu_x__Phi
    d_c7_133__Theta = (1.0/6.0)*d_mu_x__Theta
    d_c7_133__Psi = (1.0/6.0)*d_mu_x__Psi
    d_c7_133__Omega = (1.0/6.0)*d_mu_x__Omega
    # --- stage: d_c7_134__u, d_c7_134__w, d_c7_134__q, d_c7_134__Phi, d_c7_134__Theta, d_c7_134__Psi, ... (40 entries)
    tmp91 = 2.0*mu_xT
    tmp92 = 2.0*mu_yT
    tmp93 = 2.0*beta_1cT
    d_c7_134__u = c7_129*d_c7_133__u
    d_c7_134__w = c7_129*d_c7_133__w
    d_c7_134__q = c7_129*d_c7_133__q
    d_c7_134__Phi = c7_129*d_c7_133__Phi
    d_c7_134__Theta = c7_129*d_c7_133__Theta
    d_c7_134__Psi = c7_129*d_c7_133__Psi
    d_c7_134__beta_0 = c7_133*d_c7_129__beta_0
    d_c7_134__Omega = c7_129*d_c7_133__Omega
    d_c7_135__v = (1.0/6.0)*d_c7_8__v
    d_c7_135__p = (1.0/6.0)*d_c7_8__p
    d_c7_135__r = (1.0/6.0)*d_c7_8__r
    d_c7_135__Phi = (1.0/6.0)*d_c7_8__Phi
    d_c7_135__Theta = (1.0/6.0)*d_c7_8__Theta
    d_c7_135__Psi = (1.0/6.0)*d_c7_8__Psi
    d_c7_135__beta_0 = (1.0/6.0)*d_c7_8__beta_0
    d_c7_135__Omega = (1.0/6.0)*d_c7_8__Omega
    d_c7_138__u = d_mu_xT__u*tmp91
    d_c7_138__q = d_mu_xT__q*tmp91
    d_c7_138__Theta = d_mu_xT__Theta*tmp91
    d_c7_138__Psi = d_mu_xT__Psi*tmp91
    d_c7_138__Omega = d_mu_xT__Omega*tmp91
    d_c7_139__w = d_mu_yT__w*tmp92
    d_c7_139__q = d_mu_yT__q*tmp92
    d_c7_139__Phi = d_mu_yT__Phi*tmp92
    d_c7_139__Theta = d_mu_yT__Theta*tmp92
    d_c7_139__Psi = d_mu_yT__Psi*tmp92
    d_c7_139__Omega = d_mu_yT__Omega*tmp92
    d_c7_143__u = d_beta_1cT__u*tmp93
    d_c7_143__v = d_beta_1cT__v*tmp93
    d_c7_143__w = d_beta_1cT__w*tmp93
    d_c7_143__p = d_beta_1cT__p*tmp93
    d_c7_143__q = d_beta_1cT__q*tmp93
    d_c7_143__r = d_beta_1cT__r*tmp93
    d_c7_143__Phi = d_beta_1cT__Phi*tmp93
    d_c7_143__Theta = d_beta_1cT__Theta*tmp93
    d_c7_143__Psi = d_beta_1cT__Psi*tmp93
    d_c7_143__z_E = d_beta_1cT__z_E*tmp93
    d_c7_143__lambda_0T = d_beta_1cT__lambda_0T*tmp93
    d_c7_143__Omega = d_beta_1cT__Omega*tmp93
    d_c7_143__theta_0T = d_beta_1cT__theta_0T*tmp93
    # --- stage: d_c7_145__u, d_c7_145__v, d_c7_145__w, d_c7_145__p, d_c7_145__q, d_c7_145__r, ... (58 entries)
    tmp94 = 2.0*beta_1sT
    tmp95 = 2.0*beta_0T*c7_148
    d_c7_145__u = c7_144*d_c7_143__u
    d_c7_145__v = c7_144*d_c7_143__v
    d_c7_145__w = c7_144*d_c7_143__w
    d_c7_145__p = c7_144*d_c7_143__p
    d_c7_145__q = c7_144*d_c7_143__q
    d_c7_145__r = c7_144*d_c7_143__r
    d_c7_145__Phi = c7_144*d_c7_143__Phi
    d_c7_145__Theta = c7_144*d_c7_143__Theta
    d_c7_145__Psi = c7_144*d_c7_143__Psi
    d_c7_145__z_E = c7_144*d_c7_143__z_E
    d_c7_145__lambda_0T = c7_144*d_c7_143__lambda_0T
    d_c7_145__Omega = c7_144*d_c7_143__Omega
    d_c7_145__theta_0T = c7_144*d_c7_143__theta_0T
    d_c7_146__u = d_beta_1sT__u*tmp94
    d_c7_146__v = d_beta_1sT__v*tmp94
    d_c7_146__w = d_beta_1sT__w*tmp94
    d_c7_146__p = d_beta_1sT__p*tmp94
    d_c7_146__q = d_beta_1sT__q*tmp94
    d_c7_146__r = d_beta_1sT__r*tmp94
    d_c7_146__Phi = d_beta_1sT__Phi*tmp94
    d_c7_146__Theta = d_beta_1sT__Theta*tmp94
    d_c7_146__Psi = d_beta_1sT__Psi*tmp94
    d_c7_146__z_E = d_beta_1sT__z_E*tmp94
    d_c7_146__lambda_0T = d_beta_1sT__lambda_0T*tmp94
    d_c7_146__Omega = d_beta_1sT__Omega*tmp94
    d_c7_146__theta_0T = d_beta_1sT__theta_0T*tmp94
    d_c7_149__u = d_beta_0T__u*tmp95
    d_c7_149__v = d_beta_0T__v*tmp95
    d_c7_149__w = d_beta_0T__w*tmp95
    d_c7_149__p = d_beta_0T__p*tmp95
    d_c7_149__q = d_beta_0T__q*tmp95
    d_c7_149__r = d_beta_0T__r*tmp95
    d_c7_149__Phi = d_beta_0T__Phi*tmp95
    d_c7_149__Theta = d_beta_0T__Theta*tmp95
    d_c7_149__Psi = d_beta_0T__Psi*tmp95
    d_c7_149__z_E = d_beta_0T__z_E*tmp95
    d_c7_149__lambda_0T = d_beta_0T__lambda_0T*tmp95
    d_c7_149__Omega = d_beta_0T__Omega*tmp95
    d_c7_149__theta_0T = d_beta_0T__theta_0T*tmp95
    d_c7_153__u = d_mu_xT__u*lambda_0T
    d_c7_153__q = d_mu_xT__q*lambda_0T
    d_c7_153__Theta = d_mu_xT__Theta*lambda_0T
    d_c7_153__Psi = d_mu_xT__Psi*lambda_0T
    d_c7_153__lambda_0T = mu_xT
    d_c7_153__Omega = d_mu_xT__Omega*lambda_0T
    d_c7_154__u = (1.0/6.0)*d_beta_0T__u
    d_c7_154__v = (1.0/6.0)*d_beta_0T__v
    d_c7_154__w = (1.0/6.0)*d_beta_0T__w
    d_c7_154__p = (1.0/6.0)*d_beta_0T__p
    d_c7_154__q = (1.0/6.0)*d_beta_0T__q
    d_c7_154__r = (1.0/6.0)*d_beta_0T__r
    d_c7_154__Phi = (1.0/6.0)*d_beta_0T__Phi
    d_c7_154__Theta = (1.0/6.0)*d_beta_0T__Theta
    d_c7_154__Psi = (1.0/6.0)*d_beta_0T__Psi
    d_c7_154__z_E = (1.0/6.0)*d_beta_0T__z_E
    d_c7_154__lambda_0T = (1.0/6.0)*d_beta_0T__lambda_0T
    d_c7_154__Omega = (1.0/6.0)*d_beta_0T__Omega
    d_c7_154__theta_0T = (1.0/6.0)*d_beta_0T__theta_0T
    # --- stage: d_c7_155__u, d_c7_155__v, d_c7_155__w, d_c7_155__p, d_c7_155__q, d_c7_155__r, ... (21 entries)
    d_c7_155__u = c7_147*d_c7_154__u
    d_c7_155__v = c7_147*d_c7_154__v
    d_c7_155__w = c7_147*d_c7_154__w
    d_c7_155__p = c7_147*d_c7_154__p
    d_c7_155__q = c7_147*d_c7_154__q
    d_c7_155__r = c7_147*d_c7_154__r
    d_c7_155__Phi = c7_147*d_c7_154__Phi
    d_c7_155__Theta = c7_147*d_c7_154__Theta
    d_c7_155__Psi = c7_147*d_c7_154__Psi
    d_c7_155__z_E = c7_147*d_c7_154__z_E
    d_c7_155__lambda_0T = c7_147*d_c7_154__lambda_0T
    d_c7_155__Omega = c7_147*d_c7_154__Omega
    d_c7_155__theta_0T = c7_147*d_c7_154__theta_0T
    d_c7_156__w = d_mu_yT__w*s_Omega
    d_c7_156__q = d_mu_yT__q*s_Omega
    d_c7_156__Phi = d_mu_yT__Phi*s_Omega
    d_c7_156__Theta = d_mu_yT__Theta*s_Omega
    d_c7_156__Psi = d_mu_yT__Psi*s_Omega
    d_c7_156__Omega = d_mu_yT__Omega*s_Omega
    d_c7_157__u = c7_156*d_beta_1cT__u
    d_c7_157__v = c7_156*d_beta_1cT__v
    # --- stage: d_c7_157__w, d_c7_157__p, d_c7_157__q, d_c7_157__r, d_c7_157__Phi, d_c7_157__Theta, ... (29 entries)
    d_c7_157__w = beta_1cT*d_c7_156__w + c7_156*d_beta_1cT__w
    d_c7_157__p = c7_156*d_beta_1cT__p
    d_c7_157__q = beta_1cT*d_c7_156__q + c7_156*d_beta_1cT__q
    d_c7_157__r = c7_156*d_beta_1cT__r
    d_c7_157__Phi = beta_1cT*d_c7_156__Phi + c7_156*d_beta_1cT__Phi
    d_c7_157__Theta = beta_1cT*d_c7_156__Theta + c7_156*d_beta_1cT__Theta
    d_c7_157__Psi = beta_1cT*d_c7_156__Psi + c7_156*d_beta_1cT__Psi
    d_c7_157__z_E = c7_156*d_beta_1cT__z_E
    d_c7_157__lambda_0T = c7_156*d_beta_1cT__lambda_0T
    d_c7_157__Omega = beta_1cT*d_c7_156__Omega + c7_156*d_beta_1cT__Omega
    d_c7_157__theta_0T = c7_156*d_beta_1cT__theta_0T
    d_c7_158__u = c7_152*d_beta_1sT__u
    d_c7_158__v = c7_152*d_beta_1sT__v
    d_c7_158__w = c7_152*d_beta_1sT__w
    d_c7_158__p = c7_152*d_beta_1sT__p
    d_c7_158__q = c7_152*d_beta_1sT__q
    d_c7_158__r = c7_152*d_beta_1sT__r
    d_c7_158__Phi = c7_152*d_beta_1sT__Phi
    d_c7_158__Theta = c7_152*d_beta_1sT__Theta
    d_c7_158__Psi = c7_152*d_beta_1sT__Psi
    d_c7_158__z_E = c7_152*d_beta_1sT__z_E
    d_c7_158__lambda_0T = c7_152*d_beta_1sT__lambda_0T
    d_c7_158__Omega = c7_152*d_beta_1sT__Omega
    d_c7_158__theta_0T = c7_152*d_beta_1sT__theta_0T
    d_c7_159__u = c7_152*d_mu_xT__u
    d_c7_159__q = c7_152*d_mu_xT__q
    d_c7_159__Theta = c7_152*d_mu_xT__Theta
    d_c7_159__Psi = c7_152*d_mu_xT__Psi
    d_c7_159__Omega = c7_152*d_mu_xT__Omega
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    tmp96 = c7_14*c7_27
    tmp97 = c7_16*c7_81
    tmp98 = c7_152*lambda_0T
    C_L_aero = (1.0/12.0)*N_b*a_0*beta_0_p*c*c7_0*c7_2*mu_x*s_Omega + (1.0/32.0)*N_b*a_0*beta_1c*c*c7_0*c7_18*c7_2*s_Omega + (1.0/16.0)*N_b*a_0*beta_1s_p*c*c7_0*c7_2*s_Omega + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*lambda_0*mu_x*s_Omega + (1.0/16.0)*N_b*a_0*c*c7_0*c7_2*lambda_1s*s_Omega - c7_11 - c7_15*s_Omega - c7_17 - c7_20*c7_21 - c7_25*mu_z - c7_25*theta_tw - c7_26*tmp96 - c7_27*c7_28 - c7_30*c7_33 - c7_30*c7_35 - c7_35*c7_36 - c7_7
    C_M_aero = (1.0/12.0)*N_b*a_0*beta_0*c*c7_0*c7_2*mu_x + (1.0/12.0)*N_b*a_0*beta_0_p*c*c7_0*c7_2*mu_y*s_Omega + (1.0/16.0)*N_b*a_0*beta_1c*c*c7_0*c7_2*mu_x*mu_y*s_Omega + (1.0/16.0)*N_b*a_0*beta_1c_p*c*c7_0*c7_2 + (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_18*c7_2 + (1.0/16.0)*N_b*a_0*beta_1s*c*c7_0*c7_2 + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*lambda_0*mu_y*s_Omega + (1.0/16.0)*N_b*a_0*c*c7_0*c7_2*lambda_1c - c7_17*c7_27 - c7_20*c7_43 - c7_28 - c7_37 - c7_39 - c7_40*c7_41 - c7_40*c7_42 - c7_45*theta_tw - c7_46
    C_H = beta_0_p*c7_60 + beta_1c_p*c7_59 - beta_1c_p*c7_84 + beta_1c_p*c7_85 - beta_1s*c7_43*c7_55 + beta_1s_p*c7_109 + beta_1s_p*c7_112 - beta_1s_p*c7_51 - beta_1s_p*c7_53 + beta_1s_p*c7_61 + beta_1s_p*c7_66 + beta_1s_p*c7_67 - beta_1s_p*c7_83 - c7_100*c7_21*theta_1s - c7_100*c7_81 - c7_103*mu_y*theta_1s - c7_104*c7_35*q_bar_h + (1.0/2.0)*c7_105*c7_8 + (1.0/32.0)*c7_105*p_bar_h + c7_106*c7_107 + c7_106*c7_94 + c7_107*c7_110 + c7_109*lambda_1s + c7_110*c7_94 + c7_112*lambda_1s - c7_114*c7_27 - c7_115*c7_27 - c7_19*c7_32 + c7_24*c7_62 + c7_24*c7_63 + c7_24*c7_89 - c7_29*c7_56 - c7_29*c7_73 + c7_38*c7_64 - c7_43*c7_60*theta_1c + c7_48*mu_x + c7_49*lambda_0 - c7_49*mu_z + c7_51*c7_74 - c7_51*lambda_1s + c7_52*c7_98 - c7_53*lambda_1s - c7_55*c7_76 - c7_56 + c7_57*lambda_0 - c7_58 + c7_59*lambda_1c - c7_59*q_bar_h - c7_59*theta_1c - c7_61*c7_74 + c7_61*lambda_1s + c7_65*theta_1s + c7_66*lambda_1s + c7_67*lambda_1s - c7_68*c7_69 - c7_7*c7_81 - c7_70*c7_71 - c7_70*c7_72 + c7_75*c7_87 - c7_75*mu_z*s_Omega + c7_77*lambda_0 - c7_77*mu_z - 1.0/32.0*c7_78*c7_86 - c7_79*c7_80 + c7_79*c7_88 + (3.0/4.0)*c7_8*c7_87*c7_9 - c7_83*lambda_1s - c7_84*lambda_1c + c7_84*q_bar_h + c7_85*lambda_1c - c7_85*q_bar_h - c7_9*c7_98*theta_0 + c7_90*mu_x + c7_91*c7_92 + c7_92*c7_93 - c7_94*mu_y*q_bar_h - c7_95*c7_97 - 3.0/32.0*c7_99*theta_1s
    C_Y = (3.0/8.0)*N_b*a_0*beta_0*beta_0_p*c*c7_0*c7_2*mu_x*s_Omega + (1.0/2.0)*N_b*a_0*beta_0*beta_1c*c*c7_0*c7_18*c7_2*s_Omega + (1.0/12.0)*N_b*a_0*beta_0*beta_1s_p*c*c7_0*c7_2*s_Omega + (3.0/4.0)*N_b*a_0*beta_0*c*c7_0*c7_2*lambda_0*mu_x*s_Omega + (1.0/12.0)*N_b*a_0*beta_0*c*c7_0*c7_2*lambda_1s*s_Omega + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1c_p*c*c7_0*c7_2*s_Omega + (1.0/4.0)*N_b*a_0*beta_0_p*beta_1s*c*c7_0*c7_2*s_Omega + (1.0/6.0)*N_b*a_0*beta_0_p*c*c7_0*c7_2*lambda_1c*s_Omega + (7.0/32.0)*N_b*a_0*beta_1c*beta_1c_p*c*c7_0*c7_2*mu_x*s_Omega + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*c7_0*c7_2*mu_x*s_Omega + (7.0/32.0)*N_b*a_0*beta_1c*c*c7_0*c7_2*lambda_1c*mu_x*s_Omega + (1.0/32.0)*N_b*a_0*beta_1c*c*c7_0*c7_2*mu_y*p_bar_h*s_Omega + (1.0/4.0)*N_b*a_0*beta_1c_p*c*c7_0*c7_2*lambda_0*s_Omega + (5.0/32.0)*N_b*a_0*beta_1s*beta_1s_p*c*c7_0*c7_2*mu_x*s_Omega + (3.0/8.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*lambda_0*s_Omega + (5.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*lambda_1s*mu_x*s_Omega + (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*mu_y*q_bar_h + (1.0/4.0)*N_b*a_0*c*c7_0*c7_2*lambda_0*lambda_1c*s_Omega + (1.0/32.0)*N_b*a_0*c*c7_0*c7_2*mu_x*p_bar_h*theta_1c + (1.0/32.0)*N_b*a_0*c*c7_0*c7_2*mu_x*q_bar_h*s_Omega*theta_1s + (1.0/4.0)*N_b*a_0*c*c7_0*c7_2*mu_y*mu_z*theta_0 + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*mu_y*mu_z*theta_tw + (1.0/32.0)*N_b*a_0*c*c7_0*c7_2*mu_y*p_bar_h*s_Omega*theta_1s + (3.0/32.0)*N_b*a_0*c*c7_0*c7_2*mu_y*q_bar_h*theta_1c + (1.0/4.0)*N_b*a_0*c*c7_0*c7_2*mu_z*q_bar_h*s_Omega + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*mu_z*s_Omega*theta_1c + (1.0/12.0)*N_b*a_0*c*c7_0*c7_2*q_bar_h*s_Omega*theta_0 + (1.0/16.0)*N_b*a_0*c*c7_0*c7_2*q_bar_h*s_Omega*theta_tw - beta_0*c7_126*c7_18*c7_50 - beta_1c_p*c7_117 - beta_1c_p*c7_120 - beta_1c_p*c7_127 - beta_1c_p*tmp97 - beta_1s_p*c7_121 - beta_1s_p*c7_128 - c7_104*c7_91 - c7_104*c7_93 - 7.0/32.0*c7_105*q_bar_h - c7_106*c7_122 - c7_106*c7_123 - c7_110*c7_122 - c7_110*c7_123 - c7_111*c7_19 - 3.0/8.0*c7_111*mu_z - c7_113*c7_76 - c7_114*c7_18 - c7_115*c7_18 - c7_115 - c7_116*c7_44 - c7_117*lambda_1c - c7_118*c7_51 - c7_118*c7_53 - c7_119*c7_86 - c7_120*lambda_1c - c7_121*lambda_1s - c7_124*c7_71 - c7_124*c7_72 - c7_125*c7_50*theta_tw - c7_125*c7_97 - c7_127*lambda_1c - c7_128*lambda_1s - 3.0/8.0*c7_129*c7_21*theta_0 - c7_21*c7_55*theta_1c - c7_23*c7_87*theta_1c - c7_27*c7_56 - c7_27*c7_73 - c7_33*c7_64 - c7_44*c7_62 - c7_44*c7_89 - c7_44*lambda_0*theta_tw - c7_48*mu_y - c7_51*mu_y*theta_0 - c7_59*s_Omega*theta_1s - c7_64*c7_78 - c7_65*s_Omega*theta_1c - 5.0/32.0*c7_68*mu_x - c7_90*mu_y - lambda_1c*tmp97
    C_Q = (1.0/6.0)*N_b*a_0*beta_0*beta_1s_p*c*c7_0*c7_2*mu_y*s_Omega + (1.0/6.0)*N_b*a_0*beta_0*c*c7_0*c7_2*lambda_1s*mu_y*s_Omega + (1.0/6.0)*N_b*a_0*beta_0*c*c7_0*c7_2*mu_x*q_bar_h + (1.0/12.0)*N_b*a_0*beta_0*c*c7_0*c7_2*mu_x*theta_1c + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1s*c*c7_0*c7_2*mu_y*s_Omega + (1.0/12.0)*N_b*a_0*beta_0_p*c*c7_0*c7_2*mu_x*theta_1s + (1.0/12.0)*N_b*a_0*beta_0_p*c*c7_0*c7_2*mu_y*s_Omega*theta_1c + (1.0/3.0)*N_b*a_0*beta_0_p*c*c7_0*c7_2*mu_z + (1.0/8.0)*N_b*a_0*beta_0_p*c*c7_0*c7_2*theta_0 + (1.0/10.0)*N_b*a_0*beta_0_p*c*c7_0*c7_2*theta_tw + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*c7_0*c7_2*mu_x*mu_y*s_Omega + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s_p*c*c7_0*c7_2 + (1.0/32.0)*N_b*a_0*beta_1c*c*c7_0*c7_18*c7_2*theta_1s + (1.0/8.0)*N_b*a_0*beta_1c*c*c7_0*c7_2*lambda_1s + (1.0/16.0)*N_b*a_0*beta_1c*c*c7_0*c7_2*mu_x*mu_y*s_Omega*theta_1c + (1.0/4.0)*N_b*a_0*beta_1c*c*c7_0*c7_2*mu_x*mu_z + (1.0/12.0)*N_b*a_0*beta_1c_p*c*c7_0*c7_2*mu_y*s_Omega*theta_0 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*c7_0*c7_2*mu_y*s_Omega*theta_tw + (1.0/8.0)*N_b*a_0*beta_1c_p*c*c7_0*c7_2*q_bar_h + (1.0/16.0)*N_b*a_0*beta_1c_p*c*c7_0*c7_2*theta_1c + (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_18*c7_2*theta_1c + (1.0/4.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*lambda_0*mu_y*s_Omega + (1.0/8.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*q_bar_h + (1.0/16.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*theta_1c + (1.0/12.0)*N_b*a_0*beta_1s_p*c*c7_0*c7_2*mu_x*theta_0 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*c7_0*c7_2*mu_x*theta_tw + (1.0/8.0)*N_b*a_0*beta_1s_p*c*c7_0*c7_2*p_bar_h*s_Omega + (1.0/16.0)*N_b*a_0*beta_1s_p*c*c7_0*c7_2*theta_1s + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*lambda_0*mu_x*theta_1s + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*lambda_0*mu_y*s_Omega*theta_1c + (1.0/2.0)*N_b*a_0*c*c7_0*c7_2*lambda_0*mu_z + (1.0/6.0)*N_b*a_0*c*c7_0*c7_2*lambda_0*theta_0 + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*lambda_0*theta_tw + (1.0/12.0)*N_b*a_0*c*c7_0*c7_2*lambda_1c*mu_y*s_Omega*theta_0 + (1.0/16.0)*N_b*a_0*c*c7_0*c7_2*lambda_1c*mu_y*s_Omega*theta_tw + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*lambda_1c*q_bar_h + (1.0/16.0)*N_b*a_0*c*c7_0*c7_2*lambda_1c*theta_1c + (1.0/12.0)*N_b*a_0*c*c7_0*c7_2*lambda_1s*mu_x*theta_0 + (1.0/16.0)*N_b*a_0*c*c7_0*c7_2*lambda_1s*mu_x*theta_tw + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*lambda_1s*p_bar_h*s_Omega + (1.0/16.0)*N_b*a_0*c*c7_0*c7_2*lambda_1s*theta_1s + (1.0/8.0)*N_b*c*c7_0*c7_18*c7_2*delta + (1.0/8.0)*N_b*c*c7_0*c7_2*c7_29*delta + (1.0/8.0)*N_b*c*c7_0*c7_2*delta - beta_0*c7_133*c7_38 - (beta_0_p*beta_0_p)*c7_23 - (beta_1c_p*beta_1c_p)*c7_16 - beta_1c_p*c7_119 - beta_1c_p*c7_134 - beta_1c_p*c7_23*lambda_1c - (beta_1s_p*beta_1s_p)*c7_16 - beta_1s_p*c7_23*lambda_1s - c7_101*theta_1s*tmp96 - c7_11*c7_126 - c7_113*mu_y*mu_z - c7_116*c7_16 - c7_119*lambda_1c - c7_126*c7_7 - c7_130*c7_18 - c7_130*c7_29 - c7_131*c7_30 - c7_131*c7_36 - c7_132*c7_41 - c7_132*c7_42 - c7_134*lambda_1c - c7_135*c7_33 - c7_135*c7_78 - c7_15*theta_1s - c7_16*c7_63 - c7_16*(lambda_1c*lambda_1c) - c7_16*(lambda_1s*lambda_1s) - c7_16*(p_bar_h*p_bar_h) - c7_16*(q_bar_h*q_bar_h) - c7_19*c7_96 - c7_21*c7_7*theta_tw - c7_23*mu_z*theta_tw - c7_30*c7_32*theta_1s - c7_32*c7_88*mu_x - c7_37*c7_43*theta_tw - c7_37*theta_1c - c7_39*theta_1c - c7_43*c7_66*q_bar_h - c7_46*theta_1c - c7_50*(lambda_0*lambda_0) - c7_50*(mu_z*mu_z) - 1.0/3.0*c7_52*lambda_0 - c7_55*p_bar_h*s_Omega - c7_58*mu_x - c7_60*lambda_0*mu_x - c7_80*c7_99
    L_h = -c7_101*c7_136
    M_h = -c7_12*c7_136
    C_QT = (1.0/12.0)*N_bT*a_0T*beta_0T*beta_1sT*c7_0*c7_137*c7_152*c_T*mu_yT*s_Omega + (1.0/6.0)*N_bT*a_0T*beta_0T*c7_0*c7_137*c7_152*c_T*mu_zT + (1.0/16.0)*N_bT*a_0T*beta_1cT*beta_1sT*c7_0*c7_137*c7_139*c7_152*c_T + (1.0/8.0)*N_bT*a_0T*beta_1cT*beta_1sT*c7_0*c7_137*c_T*mu_xT*mu_yT*s_Omega + (1.0/8.0)*N_bT*a_0T*beta_1cT*c7_0*c7_137*c7_152*c_T*mu_yT*mu_zT*s_Omega + (1.0/4.0)*N_bT*a_0T*beta_1cT*c7_0*c7_137*c_T*mu_xT*mu_zT + (1.0/8.0)*N_bT*a_0T*beta_1sT*c7_0*c7_137*c7_152*c_T*mu_xT*mu_zT + (1.0/4.0)*N_bT*a_0T*beta_1sT*c7_0*c7_137*c_T*lambda_0T*mu_yT*s_Omega + (1.0/16.0)*N_bT*a_0T*c7_0*c7_137*c7_146*c7_152*c_T*mu_xT*mu_yT*s_Omega + (1.0/2.0)*N_bT*a_0T*c7_0*c7_137*c_T*lambda_0T*mu_zT + (1.0/6.0)*N_bT*a_0T*c7_0*c7_137*c_T*lambda_0T*theta_0T + (1.0/8.0)*N_bT*c7_0*c7_137*c7_138*c_T*delta_T + (1.0/8.0)*N_bT*c7_0*c7_137*c7_139*c_T*delta_T + (1.0/8.0)*N_bT*c7_0*c7_137*c_T*delta_T - 1.0/12.0*beta_0T*beta_1cT*c7_147*c7_159 - beta_1cT*c7_138*c7_144*c7_158 - beta_1cT*c7_142*c7_153 - beta_1sT*c7_142*c7_156*mu_zT - beta_1sT*c7_155*mu_xT - c7_138*c7_143*c7_151 - c7_138*c7_146*c7_150 - c7_138*c7_149 - c7_139*c7_143*c7_150 - c7_139*c7_146*c7_151 - c7_139*c7_149 - c7_142*(lambda_0T*lambda_0T) - c7_142*(mu_zT*mu_zT) - c7_144*c7_146 - c7_145*c7_156*c7_159 - c7_145 - c7_147*c7_154*tmp98 - 1.0/6.0*c7_147*mu_zT*theta_0T - c7_148*c7_153*c7_158 - c7_148*c7_157*tmp98 - c7_155*c7_157
    # --- stage: d_C_L_aero__u, d_C_L_aero__v, d_C_L_aero__w, d_C_L_aero__p, d_C_L_aero__q, d_C_L_aero__r, ... (121 entries)
    tmp99 = -mu_z - theta_tw
    tmp100 = -c7_14*c7_26 - c7_28
    tmp101 = (1.0/8.0)*c7_0
    tmp102 = N_b*c*c7_2
    tmp103 = tmp101*tmp102
    tmp104 = a_0*tmp103
    tmp105 = s_Omega*tmp104
    tmp106 = lambda_0*tmp105
    tmp107 = a_0*tmp102
    tmp108 = c7_0*tmp107
    tmp109 = (1.0/12.0)*tmp108
    tmp110 = s_Omega*tmp109
    tmp111 = beta_0_p*tmp110
    tmp112 = tmp106 + tmp111
    tmp113 = (1.0/32.0)*tmp108
    tmp114 = beta_1c*tmp113
    tmp115 = s_Omega*tmp114
    tmp116 = -c7_33 - c7_35
    tmp117 = c7_14*c7_27
    tmp118 = mu_x*tmp109
    tmp119 = s_Omega*tmp118
    tmp120 = (1.0/16.0)*c7_0
    tmp121 = tmp107*tmp120
    tmp122 = s_Omega*tmp121
    tmp123 = -c7_30 - c7_36
    tmp124 = beta_0*tmp109
    tmp125 = mu_y*tmp122
    tmp126 = beta_1c*tmp125 + tmp124
    tmp127 = beta_1c*mu_x
    tmp128 = tmp112 + tmp122*tmp127
    tmp129 = c7_18*tmp113
    tmp130 = mu_y*tmp110
    tmp131 = -c7_41 - c7_42
    tmp132 = (1.0/32.0)*p_bar_h
    tmp133 = (1.0/2.0)*c7_8 + tmp132
    tmp134 = c7_62 + c7_89
    tmp135 = c7_63 + tmp134
    tmp136 = c7_114 + c7_115
    tmp137 = -tmp136
    tmp138 = beta_1s_p + lambda_1s
    tmp139 = -c7_74 + tmp138
    tmp140 = c7_51 - c7_61
    tmp141 = lambda_0 - mu_z
    tmp142 = -tmp138
    tmp143 = beta_1c_p + lambda_1c
    tmp144 = -q_bar_h + tmp143
    tmp145 = -tmp144
    tmp146 = c7_91 + c7_93
    tmp147 = c7_48 + c7_90
    tmp148 = c7_49 + c7_77
    tmp149 = -c7_75*s_Omega - tmp148
    tmp150 = (3.0/32.0)*theta_1s
    tmp151 = c7_100*theta_1s
    tmp152 = -c7_21*theta_1s - c7_81
    tmp153 = c7_107 + c7_94
    tmp154 = -c7_56 - c7_73
    tmp155 = -beta_1s*c7_55 - c7_60*theta_1c
    tmp156 = -c7_71 - c7_72
    tmp157 = (3.0/4.0)*c7_9
    tmp158 = (1.0/2.0)*c7_105 + c7_87*tmp157
    tmp159 = c7_52 - c7_9*theta_0
    tmp160 = -c7_103*theta_1s - c7_94*q_bar_h
    tmp161 = (1.0/32.0)*c7_78
    tmp162 = c7_35*q_bar_h
    tmp163 = mu_z*s_Omega
    tmp164 = c7_87 - tmp163
    tmp165 = -c7_80 + c7_88
    tmp166 = (1.0/32.0)*c7_86
    tmp167 = (1.0/32.0)*c7_105
    tmp168 = c7_59 - c7_84 + c7_85
    tmp169 = -c7_104*c7_35 - c7_94*mu_y - tmp168
    tmp170 = mu_y*q_bar_h
    tmp171 = c7_106 + c7_110
    tmp172 = mu_y*theta_1s
    tmp173 = c7_109 + c7_112 - c7_51 - c7_53 + c7_61 + c7_66 + c7_67 - c7_83
    tmp174 = -tmp143
    tmp175 = -c7_50*theta_tw - c7_97
    tmp176 = c7_126*c7_50
    tmp177 = (1.0/2.0)*N_b*a_0*beta_0*beta_1c*c*c7_0*c7_2*s_Omega - beta_0*tmp176 - tmp136
    tmp178 = (3.0/8.0)*c7_129
    tmp179 = -c7_55*theta_1c - theta_0*tmp178
    tmp180 = theta_1c*tmp108
    tmp181 = beta_1s*tmp104
    tmp182 = beta_1c*s_Omega
    tmp183 = tmp181*tmp182
    tmp184 = s_Omega*theta_1s
    tmp185 = s_Omega*tmp108
    tmp186 = (3.0/4.0)*tmp185
    tmp187 = beta_0*tmp186
    tmp188 = (3.0/8.0)*tmp185
    tmp189 = beta_0_p*tmp188
    tmp190 = beta_1s_p*tmp185
    tmp191 = (5.0/32.0)*beta_1s
    tmp192 = lambda_1s*tmp185
    tmp193 = beta_1c*tmp185
    tmp194 = (7.0/32.0)*tmp193
    tmp195 = beta_0*tmp189 + beta_1c_p*tmp194 - 5.0/32.0*c7_68 + lambda_0*tmp187 + lambda_1c*tmp194 + q_bar_h*tmp113*tmp184 + tmp132*tmp180 + tmp183 + tmp190*tmp191 + tmp191*tmp192
    tmp196 = mu_y*theta_0
    tmp197 = (1.0/4.0)*tmp108
    tmp198 = s_Omega*tmp197
    tmp199 = theta_tw*tmp104
    tmp200 = s_Omega*theta_1c
    tmp201 = tmp104*tmp200
    tmp202 = -3.0/8.0*c7_111 + mu_y*tmp199 + q_bar_h*tmp198 + tmp196*tmp197 + tmp201
    tmp203 = (7.0/32.0)*q_bar_h
    tmp204 = -tmp146
    tmp205 = -c7_122 - c7_123
    tmp206 = -c7_116 - lambda_0*theta_tw - tmp134
    tmp207 = mu_z*tmp197
    tmp208 = beta_1s*tmp113
    tmp209 = (3.0/32.0)*tmp180
    tmp210 = -c7_48 - c7_51*theta_0 - c7_90 + mu_z*tmp199 + q_bar_h*tmp208 + q_bar_h*tmp209 + theta_0*tmp207 + tmp108*tmp132*tmp184 + tmp132*tmp193
    tmp211 = mu_x*tmp113
    tmp212 = mu_y*tmp115 + s_Omega*tmp113*tmp172 + theta_1c*tmp211
    tmp213 = (5.0/32.0)*mu_x
    tmp214 = -c7_51 - c7_53
    tmp215 = theta_0*tmp110
    tmp216 = theta_tw*tmp122
    tmp217 = -7.0/32.0*c7_105 + mu_y*tmp208 + mu_y*tmp209 + tmp163*tmp197 + tmp184*tmp211 + tmp215 + tmp216
    tmp218 = -c7_33 - c7_78
    tmp219 = (1.0/2.0)*tmp108
    tmp220 = lambda_0*mu_x
    tmp221 = beta_0*c7_18
    tmp222 = mu_x*s_Omega
    tmp223 = tmp181*tmp222
    tmp224 = (7.0/32.0)*mu_x*tmp185
    tmp225 = -tmp171
    tmp226 = beta_1c*tmp104
    tmp227 = tmp222*tmp226
    tmp228 = beta_1s*tmp198
    tmp229 = (1.0/6.0)*tmp108
    tmp230 = s_Omega*tmp229
    tmp231 = beta_0*mu_x*tmp188 + beta_1c_p*tmp230 + lambda_1c*tmp230 + tmp228
    tmp232 = -1.0/6.0*N_b*a_0*beta_0_p*c*c7_0*c7_2*s_Omega - 7.0/32.0*N_b*a_0*beta_1c*c*c7_0*c7_2*mu_x*s_Omega - 1.0/4.0*N_b*a_0*c*c7_0*c7_2*lambda_0*s_Omega + c7_117 + c7_120 + c7_127 + c7_16*c7_81
    tmp233 = -tmp232
    tmp234 = beta_1s*tmp185*tmp213 - c7_121 - c7_128 + s_Omega*tmp124
    tmp235 = -c7_130 + delta*tmp103
    tmp236 = theta_1c*tmp208 + theta_1s*tmp114 + tmp235
    tmp237 = c7_18*tmp103 + c7_29*tmp103 + tmp103
    tmp238 = beta_0*tmp229
    tmp239 = theta_1s*tmp104
    tmp240 = beta_0_p*tmp109
    tmp241 = theta_0*tmp109
    tmp242 = beta_1s_p*tmp121
    tmp243 = lambda_1s*tmp121
    tmp244 = mu_y*tmp200
    tmp245 = beta_1c*tmp121*tmp244 + beta_1c*tmp207 + beta_1s_p*tmp241 - c7_32*c7_88 - c7_58 - c7_60*lambda_0 + lambda_0*tmp239 + lambda_1s*tmp241 + mu_y*tmp183 + q_bar_h*tmp238 + theta_1c*tmp124 + theta_1s*tmp240 + theta_tw*tmp242 + theta_tw*tmp243
    tmp246 = 2.0*c7_50
    tmp247 = (1.0/3.0)*tmp108
    tmp248 = beta_0_p*tmp247 - c7_113*mu_y - c7_23*theta_tw + lambda_0*tmp219 - mu_z*tmp246 + tmp127*tmp197
    tmp249 = beta_0*c7_38
    tmp250 = c7_7*theta_tw
    tmp251 = c7_101*c7_14*theta_1s
    tmp252 = -c7_131 - c7_32*theta_1s
    tmp253 = -c7_37*theta_tw - c7_66*q_bar_h
    tmp254 = beta_0*tmp230
    tmp255 = beta_0_p*tmp230
    tmp256 = beta_1c_p*tmp215 + beta_1c_p*tmp216 + beta_1s*tmp255 + beta_1s_p*tmp254 - c7_113*mu_z + lambda_0*tmp201 + lambda_0*tmp228 + lambda_1c*tmp215 + lambda_1c*tmp216 + lambda_1s*tmp254 + s_Omega*tmp127*tmp181 + tmp121*tmp127*tmp200 + tmp200*tmp240
    tmp257 = -c7_126 - c7_21*theta_tw
    tmp258 = 2.0*c7_16
    tmp259 = beta_1s_p*tmp104
    tmp260 = lambda_1s*tmp104
    tmp261 = -c7_55*s_Omega - p_bar_h*tmp258 + s_Omega*tmp259 + s_Omega*tmp260
    tmp262 = -c7_43*theta_tw - theta_1c
    tmp263 = beta_1c_p*tmp104 - c7_43*c7_66 + lambda_1c*tmp104 + mu_x*tmp238 - q_bar_h*tmp258 + tmp181
    tmp264 = mu_y*tmp230
    tmp265 = p_bar_h*s_Omega
    tmp266 = mu_x*tmp121
    tmp267 = q_bar_h*tmp104 + theta_1c*tmp121
    tmp268 = -2.0*beta_0_p*c7_23 + beta_1s*tmp264 + mu_z*tmp247 + theta_0*tmp104 + theta_1s*tmp118 + (1.0/10.0)*theta_tw*tmp108 + tmp109*tmp244
    tmp269 = (1.0/3.0)*lambda_0
    tmp270 = c7_32*mu_x
    tmp271 = -c7_119 - c7_134 + mu_y*tmp216 + tmp110*tmp196 + tmp267
    tmp272 = -beta_1c_p*tmp258 - c7_23*lambda_1c + tmp271
    tmp273 = mu_y*tmp254 + theta_0*tmp118 + theta_1s*tmp121 + theta_tw*tmp266 + tmp104*tmp265 + tmp226
    tmp274 = -beta_1s_p*tmp258 - c7_23*lambda_1s + tmp273
    tmp275 = (1.0/12.0)*c7_147*c7_159
    tmp276 = N_bT*c7_137*c_T
    tmp277 = a_0T*tmp276
    tmp278 = c7_0*tmp277
    tmp279 = (1.0/6.0)*tmp278
    tmp280 = c7_152*tmp279
    tmp281 = beta_1sT*c7_152
    tmp282 = mu_yT*s_Omega
    tmp283 = tmp278*tmp282
    tmp284 = -beta_1cT*tmp275 + mu_zT*tmp280 + (1.0/12.0)*tmp281*tmp283
    tmp285 = c7_144*c7_158
    tmp286 = (1.0/4.0)*tmp278
    tmp287 = mu_xT*mu_zT
    tmp288 = tmp120*tmp277
    tmp289 = c7_139*tmp288
    tmp290 = beta_1sT*mu_xT
    tmp291 = tmp101*tmp276
    tmp292 = a_0T*tmp291
    tmp293 = tmp282*tmp292
    tmp294 = c7_152*tmp292
    tmp295 = tmp282*tmp294
    tmp296 = -beta_0T*tmp275 - c7_138*tmp285 - c7_142*c7_153 + mu_zT*tmp295 + tmp281*tmp289 + tmp286*tmp287 + tmp290*tmp293
    tmp297 = c7_142*mu_zT
    tmp298 = lambda_0T*tmp286
    tmp299 = (1.0/12.0)*beta_0T
    tmp300 = beta_1cT*c7_152*tmp289 + beta_1cT*mu_xT*tmp293 + c7_152*tmp283*tmp299 - c7_155*mu_xT - c7_156*tmp297 + tmp282*tmp298 + tmp287*tmp294
    tmp301 = -1.0/8.0*N_bT*c7_0*c7_137*c_T*delta_T + c7_149
    tmp302 = -beta_1cT*tmp285 - c7_143*c7_151 - c7_146*c7_150 - tmp301
    tmp303 = -c7_138*c7_151 - c7_139*c7_150
    tmp304 = -c7_156*c7_159 - 1.0
    tmp305 = (1.0/16.0)*N_bT*a_0T*c7_0*c7_137*c7_152*c_T*mu_xT*mu_yT*s_Omega - c7_138*c7_150 - c7_139*c7_151 - c7_144
    tmp306 = -c7_138 - c7_139
    tmp307 = -beta_1cT*c7_142 - c7_148*c7_158
    tmp308 = -c7_157 - tmp290
    tmp309 = c7_148*c7_152
    tmp310 = -c7_155 - lambda_0T*tmp309
    tmp311 = -beta_1cT*c7_138*c7_144 - c7_148*c7_153
    tmp312 = -beta_1cT*c7_147*tmp299 - c7_145*c7_156
    tmp313 = c7_138*tmp291 + c7_139*tmp291 + tmp291
    tmp314 = beta_1cT*tmp286
    tmp315 = beta_1sT*tmp282
    tmp316 = beta_1cT*tmp292
    tmp317 = -beta_1sT*c7_155 + c7_146*c7_152*tmp282*tmp288 + mu_zT*tmp281*tmp292 + mu_zT*tmp314 + tmp315*tmp316
    tmp318 = c7_147*c7_152
    tmp319 = lambda_0T*tmp318
    tmp320 = (1.0/6.0)*c7_147
    tmp321 = (1.0/2.0)*tmp278
    tmp322 = beta_0T*tmp280 + beta_1cT*tmp295 - beta_1sT*c7_142*c7_156 + lambda_0T*tmp321 + mu_xT*tmp314 - theta_0T*tmp320 + tmp290*tmp294 - 2.0*tmp297
    tmp323 = (1.0/16.0)*N_bT*a_0T*beta_1cT*beta_1sT*c7_0*c7_137*c7_152*c_T - c7_143*c7_150 - c7_146*c7_151 - tmp301
    tmp324 = -beta_1sT*tmp297 - c7_145*c7_159
    tmp325 = beta_1cT*mu_zT*s_Omega*tmp294 + beta_1sT*s_Omega*tmp298 + c7_146*c7_152*mu_xT*s_Omega*tmp288 + s_Omega*tmp278*tmp281*tmp299 + s_Omega*tmp290*tmp316
    d_C_L_aero__u = -c7_20*d_c7_21__u - c7_25*d_mu_z__u - c7_35*d_c7_36__u + d_c7_18__u*tmp115 + d_c7_25__u*tmp99 + d_c7_27__u*tmp100 + d_mu_x__u*tmp112
    d_C_L_aero__v = -d_c7_11__v + d_c7_27__v*tmp100 + d_c7_30__v*tmp116
    d_C_L_aero__w = -c7_20*d_c7_21__w - c7_25*d_mu_z__w - c7_35*d_c7_36__w + d_c7_18__w*tmp115 + d_c7_25__w*tmp99 + d_c7_27__w*tmp100 + d_mu_x__w*tmp112
    d_C_L_aero__p = -d_c7_11__p + d_c7_27__p*tmp100 + d_c7_30__p*tmp116 - d_c7_7__p
    d_C_L_aero__q = -c7_20*d_c7_21__q - c7_25*d_mu_z__q - c7_35*d_c7_36__q + d_c7_18__q*tmp115 + d_c7_25__q*tmp99 + d_c7_27__q*tmp100 + d_mu_x__q*tmp112
    d_C_L_aero__r = -d_c7_11__r + d_c7_27__r*tmp100 + d_c7_30__r*tmp116 - d_c7_7__r
    d_C_L_aero__Phi = -c7_20*d_c7_21__Phi - c7_25*d_mu_z__Phi - c7_35*d_c7_36__Phi - d_c7_11__Phi + d_c7_18__Phi*tmp115 + d_c7_25__Phi*tmp99 + d_c7_27__Phi*tmp100 + d_c7_30__Phi*tmp116 + d_mu_x__Phi*tmp112
    d_C_L_aero__Theta = -c7_20*d_c7_21__Theta - c7_25*d_mu_z__Theta - c7_35*d_c7_36__Theta - d_c7_11__Theta + d_c7_18__Theta*tmp115 + d_c7_25__Theta*tmp99 + d_c7_27__Theta*tmp100 + d_c7_30__Theta*tmp116 + d_mu_x__Theta*tmp112
    d_C_L_aero__Psi = -c7_20*d_c7_21__Psi - c7_25*d_mu_z__Psi - c7_35*d_c7_36__Psi - d_c7_11__Psi + d_c7_18__Psi*tmp115 + d_c7_25__Psi*tmp99 + d_c7_27__Psi*tmp100 + d_c7_30__Psi*tmp116 + d_mu_x__Psi*tmp112
    d_C_L_aero__beta_0 = -d_c7_11__beta_0
    d_C_L_aero__beta_1c = (1.0/32.0)*N_b*a_0*c*c7_0*c7_18*c7_2*s_Omega - c7_30*d_c7_33__beta_1c - d_c7_15__beta_1c*s_Omega
    d_C_L_aero__beta_1s = -d_c7_26__beta_1s*tmp117
    d_C_L_aero__beta_0_dot = d_beta_0_p__beta_0_dot*tmp119
    d_C_L_aero__beta_1s_dot = d_beta_1s_p__beta_1s_dot*tmp122
    d_C_L_aero__lambda_0 = mu_x*tmp105
    d_C_L_aero__lambda_1s = tmp122
    d_C_L_aero__Omega = -c7_20*d_c7_21__Omega - c7_25*d_mu_z__Omega - c7_35*d_c7_36__Omega + d_beta_0_p__Omega*tmp119 + d_beta_1s_p__Omega*tmp122 - d_c7_11__Omega + d_c7_18__Omega*tmp115 + d_c7_25__Omega*tmp99 + d_c7_27__Omega*tmp100 + d_c7_30__Omega*tmp116 - d_c7_7__Omega + d_mu_x__Omega*tmp112
    d_C_L_aero__theta_0 = -c7_21*d_c7_20__theta_0
    d_C_L_aero__theta_1s = -d_c7_17__theta_1s + d_c7_35__theta_1s*tmp123
    d_C_L_aero__theta_1c = -c7_27*d_c7_28__theta_1c
    d_C_M_aero__u = (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*d_c7_18__u - c7_17*d_c7_27__u - c7_40*d_c7_41__u - d_c7_46__u + d_mu_x__u*tmp126
    d_C_M_aero__v = -c7_17*d_c7_27__v - c7_20*d_c7_43__v - c7_40*d_c7_42__v - d_c7_39__v - d_c7_45__v*theta_tw - d_c7_46__v + d_mu_y__v*tmp128
    d_C_M_aero__w = (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*d_c7_18__w - c7_17*d_c7_27__w - c7_40*d_c7_41__w - d_c7_46__w + d_mu_x__w*tmp126
    d_C_M_aero__p = -c7_17*d_c7_27__p - c7_20*d_c7_43__p - c7_40*d_c7_42__p - d_c7_39__p - d_c7_45__p*theta_tw - d_c7_46__p + d_mu_y__p*tmp128
    d_C_M_aero__q = (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*d_c7_18__q - c7_17*d_c7_27__q - c7_40*d_c7_41__q - d_c7_37__q - d_c7_46__q + d_mu_x__q*tmp126
    d_C_M_aero__r = -c7_17*d_c7_27__r - c7_20*d_c7_43__r - c7_40*d_c7_42__r - d_c7_39__r - d_c7_45__r*theta_tw - d_c7_46__r + d_mu_y__r*tmp128
    d_C_M_aero__Phi = (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*d_c7_18__Phi - c7_17*d_c7_27__Phi - c7_20*d_c7_43__Phi - c7_40*d_c7_41__Phi - c7_40*d_c7_42__Phi - d_c7_39__Phi - d_c7_45__Phi*theta_tw - d_c7_46__Phi + d_mu_x__Phi*tmp126 + d_mu_y__Phi*tmp128
    d_C_M_aero__Theta = (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*d_c7_18__Theta - c7_17*d_c7_27__Theta - c7_20*d_c7_43__Theta - c7_40*d_c7_41__Theta - c7_40*d_c7_42__Theta - d_c7_39__Theta - d_c7_45__Theta*theta_tw - d_c7_46__Theta + d_mu_x__Theta*tmp126 + d_mu_y__Theta*tmp128
    d_C_M_aero__Psi = (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*d_c7_18__Psi - c7_17*d_c7_27__Psi - c7_20*d_c7_43__Psi - c7_40*d_c7_41__Psi - c7_40*d_c7_42__Psi - d_c7_39__Psi - d_c7_45__Psi*theta_tw - d_c7_46__Psi + d_mu_x__Psi*tmp126 + d_mu_y__Psi*tmp128
    d_C_M_aero__beta_0 = tmp118
    d_C_M_aero__beta_1c = mu_x*tmp125
    d_C_M_aero__beta_1s = -d_c7_39__beta_1s + tmp121 + tmp129
    d_C_M_aero__beta_0_dot = d_beta_0_p__beta_0_dot*tmp130
    d_C_M_aero__beta_1c_dot = d_beta_1c_p__beta_1c_dot*tmp121
    d_C_M_aero__lambda_0 = mu_y*tmp105
    d_C_M_aero__lambda_1c = tmp121
    d_C_M_aero__Omega = (1.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*d_c7_18__Omega + (1.0/12.0)*N_b*a_0*c*c7_0*c7_2*d_beta_0_p__Omega*mu_y*s_Omega + (1.0/16.0)*N_b*a_0*c*c7_0*c7_2*d_beta_1c_p__Omega - c7_17*d_c7_27__Omega - c7_20*d_c7_43__Omega - c7_40*d_c7_41__Omega - c7_40*d_c7_42__Omega - d_c7_37__Omega - d_c7_39__Omega - d_c7_45__Omega*theta_tw - d_c7_46__Omega + d_mu_x__Omega*tmp126 + d_mu_y__Omega*tmp128
    d_C_M_aero__theta_0 = -c7_43*d_c7_20__theta_0
    d_C_M_aero__theta_1s = -c7_27*d_c7_17__theta_1s
    d_C_M_aero__theta_1c = -d_c7_28__theta_1c + d_c7_40__theta_1c*tmp131
    d_C_H__u = -c7_55*d_c7_76__u - c7_95*d_c7_97__u + d_c7_105__u*tmp133 - d_c7_21__u*tmp151 + d_c7_24__u*tmp135 + d_c7_27__u*tmp137 + d_c7_48__u*mu_x - d_c7_58__u + d_c7_61__u*tmp139 + d_c7_74__u*tmp140 + d_c7_77__u*tmp141 + d_c7_83__u*tmp142 + d_c7_84__u*tmp145 + d_c7_85__u*tmp144 + d_c7_92__u*tmp146 - d_c7_99__u*tmp150 + d_mu_x__u*tmp147 + d_mu_z__u*tmp149
    d_C_H__v = -c7_68*d_c7_69__v - c7_97*d_c7_95__v + d_c7_100__v*tmp152 - d_c7_104__v*tmp162 + d_c7_106__v*tmp153 + d_c7_109__v*tmp138 + d_c7_110__v*tmp153 + d_c7_112__v*tmp138 + d_c7_27__v*tmp137 + d_c7_29__v*tmp154 + d_c7_43__v*tmp155 + d_c7_48__v*mu_x + d_c7_70__v*tmp156 - d_c7_86__v*tmp161 + d_c7_8__v*tmp158 + d_c7_98__v*tmp159 + d_mu_y__v*tmp160
    d_C_H__w = -c7_55*d_c7_76__w - c7_95*d_c7_97__w + d_c7_105__w*tmp133 - d_c7_21__w*tmp151 + d_c7_24__w*tmp135 + d_c7_27__w*tmp137 + d_c7_48__w*mu_x - d_c7_58__w + d_c7_61__w*tmp139 + d_c7_74__w*tmp140 + d_c7_77__w*tmp141 + d_c7_83__w*tmp142 + d_c7_84__w*tmp145 + d_c7_85__w*tmp144 + d_c7_92__w*tmp146 - d_c7_99__w*tmp150 + d_mu_x__w*tmp147 + d_mu_z__w*tmp149
    d_C_H__p = -c7_68*d_c7_69__p - c7_69*d_c7_68__p - c7_81*d_c7_7__p - c7_97*d_c7_95__p + d_c7_100__p*tmp152 - d_c7_104__p*tmp162 + d_c7_106__p*tmp153 + d_c7_109__p*tmp138 + d_c7_110__p*tmp153 + d_c7_112__p*tmp138 + d_c7_27__p*tmp137 + d_c7_29__p*tmp154 + d_c7_43__p*tmp155 + d_c7_48__p*mu_x + d_c7_70__p*tmp156 + d_c7_75__p*tmp164 - d_c7_78__p*tmp166 + d_c7_79__p*tmp165 - d_c7_86__p*tmp161 + d_c7_8__p*tmp158 + d_c7_98__p*tmp159 - d_c7_99__p*tmp150 + d_mu_y__p*tmp160 + d_p_bar_h__p*tmp167
    d_C_H__q = -c7_55*d_c7_76__q - c7_95*d_c7_97__q + d_c7_105__q*tmp133 - d_c7_21__q*tmp151 + d_c7_24__q*tmp135 + d_c7_27__q*tmp137 + d_c7_48__q*mu_x - d_c7_58__q + d_c7_61__q*tmp139 + d_c7_74__q*tmp140 + d_c7_77__q*tmp141 + d_c7_83__q*tmp142 + d_c7_84__q*tmp145 + d_c7_85__q*tmp144 + d_c7_92__q*tmp146 - d_c7_99__q*tmp150 + d_mu_x__q*tmp147 + d_mu_z__q*tmp149 + d_q_bar_h__q*tmp169
    d_C_H__r = -c7_68*d_c7_69__r - c7_69*d_c7_68__r - c7_81*d_c7_7__r - c7_97*d_c7_95__r + d_c7_100__r*tmp152 - d_c7_104__r*tmp162 + d_c7_106__r*tmp153 + d_c7_109__r*tmp138 + d_c7_110__r*tmp153 + d_c7_112__r*tmp138 + d_c7_27__r*tmp137 + d_c7_29__r*tmp154 + d_c7_43__r*tmp155 + d_c7_48__r*mu_x + d_c7_70__r*tmp156 + d_c7_75__r*tmp164 - d_c7_78__r*tmp166 + d_c7_79__r*tmp165 - d_c7_86__r*tmp161 + d_c7_8__r*tmp158 + d_c7_98__r*tmp159 - d_c7_99__r*tmp150 + d_mu_y__r*tmp160 + d_p_bar_h__r*tmp167
    d_C_H__Phi = -c7_55*d_c7_76__Phi - c7_68*d_c7_69__Phi - c7_95*d_c7_97__Phi - c7_97*d_c7_95__Phi + d_c7_100__Phi*tmp152 - d_c7_104__Phi*tmp162 + d_c7_105__Phi*tmp133 + d_c7_106__Phi*tmp153 + d_c7_109__Phi*tmp138 + d_c7_110__Phi*tmp153 + d_c7_112__Phi*tmp138 - d_c7_21__Phi*tmp151 + d_c7_24__Phi*tmp135 + d_c7_27__Phi*tmp137 + d_c7_29__Phi*tmp154 + d_c7_43__Phi*tmp155 + d_c7_48__Phi*mu_x - d_c7_58__Phi + d_c7_61__Phi*tmp139 + d_c7_70__Phi*tmp156 + d_c7_74__Phi*tmp140 + d_c7_77__Phi*tmp141 + d_c7_83__Phi*tmp142 + d_c7_84__Phi*tmp145 + d_c7_85__Phi*tmp144 - d_c7_86__Phi*tmp161 + d_c7_8__Phi*tmp158 + d_c7_92__Phi*tmp146 + d_c7_98__Phi*tmp159 - d_c7_99__Phi*tmp150 + d_mu_x__Phi*tmp147 + d_mu_y__Phi*tmp160 + d_mu_z__Phi*tmp149
    d_C_H__Theta = -c7_55*d_c7_76__Theta - c7_68*d_c7_69__Theta - c7_95*d_c7_97__Theta - c7_97*d_c7_95__Theta + d_c7_100__Theta*tmp152 - d_c7_104__Theta*tmp162 + d_c7_105__Theta*tmp133 + d_c7_106__Theta*tmp153 + d_c7_109__Theta*tmp138 + d_c7_110__Theta*tmp153 + d_c7_112__Theta*tmp138 - d_c7_21__Theta*tmp151 + d_c7_24__Theta*tmp135 + d_c7_27__Theta*tmp137 + d_c7_29__Theta*tmp154 + d_c7_43__Theta*tmp155 + d_c7_48__Theta*mu_x - d_c7_58__Theta + d_c7_61__Theta*tmp139 + d_c7_70__Theta*tmp156 + d_c7_74__Theta*tmp140 + d_c7_77__Theta*tmp141 + d_c7_83__Theta*tmp142 + d_c7_84__Theta*tmp145 + d_c7_85__Theta*tmp144 - d_c7_86__Theta*tmp161 + d_c7_8__Theta*tmp158 + d_c7_92__Theta*tmp146 + d_c7_98__Theta*tmp159 - d_c7_99__Theta*tmp150 + d_mu_x__Theta*tmp147 + d_mu_y__Theta*tmp160 + d_mu_z__Theta*tmp149
    d_C_H__Psi = -c7_55*d_c7_76__Psi - c7_68*d_c7_69__Psi - c7_95*d_c7_97__Psi - c7_97*d_c7_95__Psi + d_c7_100__Psi*tmp152 - d_c7_104__Psi*tmp162 + d_c7_105__Psi*tmp133 + d_c7_106__Psi*tmp153 + d_c7_109__Psi*tmp138 + d_c7_110__Psi*tmp153 + d_c7_112__Psi*tmp138 - d_c7_21__Psi*tmp151 + d_c7_24__Psi*tmp135 + d_c7_27__Psi*tmp137 + d_c7_29__Psi*tmp154 + d_c7_43__Psi*tmp155 + d_c7_48__Psi*mu_x - d_c7_58__Psi + d_c7_61__Psi*tmp139 + d_c7_70__Psi*tmp156 + d_c7_74__Psi*tmp140 + d_c7_77__Psi*tmp141 + d_c7_83__Psi*tmp142 + d_c7_84__Psi*tmp145 + d_c7_85__Psi*tmp144 - d_c7_86__Psi*tmp161 + d_c7_8__Psi*tmp158 + d_c7_92__Psi*tmp146 + d_c7_98__Psi*tmp159 - d_c7_99__Psi*tmp150 + d_mu_x__Psi*tmp147 + d_mu_y__Psi*tmp160 + d_mu_z__Psi*tmp149
    d_C_H__beta_0 = c7_24*d_c7_62__beta_0 + c7_38*d_c7_64__beta_0 - c7_97*d_c7_95__beta_0 + d_c7_100__beta_0*tmp152 + d_c7_59__beta_0*(-theta_1c + tmp144) + d_c7_70__beta_0*tmp156 + d_c7_8__beta_0*tmp158 + d_c7_98__beta_0*tmp159
    d_C_H__beta_1c = -c7_19*d_c7_32__beta_1c + c7_24*d_c7_63__beta_1c - c7_29*d_c7_73__beta_1c + d_c7_105__beta_1c*tmp133 + d_c7_49__beta_1c*tmp141 + d_c7_55__beta_1c*(-beta_1s*c7_43 - c7_76) + d_c7_56__beta_1c*(-c7_29 - 1.0) + d_c7_60__beta_1c*(beta_0_p - c7_43*theta_1c) + d_c7_83__beta_1c*tmp142 + d_c7_94__beta_1c*(-tmp170 + tmp171)
    d_C_H__beta_1s = -c7_27*d_c7_114__beta_1s - c7_27*d_c7_115__beta_1s - c7_43*c7_55 + c7_64*d_c7_38__beta_1s - c7_69*d_c7_68__beta_1s - c7_70*d_c7_71__beta_1s - d_c7_103__beta_1s*tmp172 + d_c7_112__beta_1s*tmp138 + d_c7_84__beta_1s*tmp145
    d_C_H__beta_0_dot = c7_24*d_c7_89__beta_0_dot + c7_60*d_beta_0_p__beta_0_dot + c7_79*d_c7_88__beta_0_dot + c7_98*d_c7_52__beta_0_dot + d_c7_48__beta_0_dot*mu_x + d_c7_53__beta_0_dot*tmp142 + d_c7_65__beta_0_dot*theta_1s + d_c7_90__beta_0_dot*mu_x
    d_C_H__beta_1c_dot = d_beta_1c_p__beta_1c_dot*tmp168 + d_c7_106__beta_1c_dot*tmp153 + d_c7_48__beta_1c_dot*mu_x
    d_C_H__beta_1s_dot = c7_92*d_c7_91__beta_1s_dot + d_beta_1s_p__beta_1s_dot*tmp173 + d_c7_48__beta_1s_dot*mu_x
    d_C_H__lambda_0 = c7_57 + d_c7_48__lambda_0*mu_x - d_c7_51__lambda_0*tmp139 + d_c7_87__lambda_0*(c7_75 + c7_8*tmp157) + tmp148
    d_C_H__lambda_1s = c7_92*d_c7_93__lambda_1s + d_c7_48__lambda_1s*mu_x + tmp173
    d_C_H__lambda_1c = d_c7_110__lambda_1c*tmp153 + d_c7_48__lambda_1c*mu_x + tmp168
    d_C_H__Omega = c7_24*d_c7_89__Omega - c7_55*d_c7_76__Omega + c7_60*d_beta_0_p__Omega - c7_68*d_c7_69__Omega - c7_69*d_c7_68__Omega + c7_79*d_c7_88__Omega - c7_81*d_c7_7__Omega + c7_92*d_c7_91__Omega - c7_95*d_c7_97__Omega - c7_97*d_c7_95__Omega + c7_98*d_c7_52__Omega + d_beta_1c_p__Omega*tmp168 + d_beta_1s_p__Omega*tmp173 + d_c7_100__Omega*tmp152 - d_c7_104__Omega*tmp162 + d_c7_105__Omega*tmp133 + d_c7_106__Omega*tmp153 + d_c7_109__Omega*tmp138 + d_c7_110__Omega*tmp153 + d_c7_112__Omega*tmp138 - d_c7_21__Omega*tmp151 + d_c7_24__Omega*tmp135 + d_c7_27__Omega*tmp137 + d_c7_29__Omega*tmp154 + d_c7_43__Omega*tmp155 + d_c7_48__Omega*mu_x + d_c7_53__Omega*tmp142 - d_c7_58__Omega + d_c7_61__Omega*tmp139 + d_c7_65__Omega*theta_1s + d_c7_70__Omega*tmp156 + d_c7_74__Omega*tmp140 + d_c7_75__Omega*tmp164 + d_c7_77__Omega*tmp141 - d_c7_78__Omega*tmp166 + d_c7_79__Omega*tmp165 + d_c7_83__Omega*tmp142 + d_c7_84__Omega*tmp145 + d_c7_85__Omega*tmp144 - d_c7_86__Omega*tmp161 + d_c7_8__Omega*tmp158 + d_c7_90__Omega*mu_x + d_c7_92__Omega*tmp146 + d_c7_98__Omega*tmp159 - d_c7_99__Omega*tmp150 + d_mu_x__Omega*tmp147 + d_mu_y__Omega*tmp160 + d_mu_z__Omega*tmp149 + d_p_bar_h__Omega*tmp167 + d_q_bar_h__Omega*tmp169
    d_C_H__theta_0 = c7_24*d_c7_89__theta_0 - c7_27*d_c7_114__theta_0 - c7_29*d_c7_73__theta_0 - c7_32*d_c7_19__theta_0 - c7_79*d_c7_80__theta_0 - c7_9*c7_98 + d_c7_48__theta_0*mu_x + d_c7_66__theta_0*tmp138 + d_c7_74__theta_0*tmp140
    d_C_H__theta_1s = -c7_100*c7_21 - c7_103*mu_y - c7_104*d_c7_35__theta_1s*q_bar_h - c7_55*d_c7_76__theta_1s + c7_65 + c7_92*d_c7_91__theta_1s + c7_92*d_c7_93__theta_1s - 3.0/32.0*c7_99 + d_c7_107__theta_1s*tmp171 + d_c7_48__theta_1s*mu_x + d_c7_57__theta_1s*lambda_0 - d_c7_58__theta_1s
    d_C_H__theta_1c = -c7_43*c7_60 - c7_59 - c7_70*d_c7_72__theta_1c + d_c7_109__theta_1c*tmp138 + d_c7_48__theta_1c*mu_x + d_c7_85__theta_1c*tmp144 - d_c7_86__theta_1c*tmp161
    d_C_Y__u = -c7_113*d_c7_76__u - c7_125*d_c7_97__u - d_c7_105__u*tmp203 + d_c7_117__u*tmp174 + d_c7_124__u*tmp156 + d_c7_125__u*tmp175 + d_c7_127__u*tmp174 + d_c7_128__u*tmp142 + d_c7_18__u*tmp177 + d_c7_21__u*tmp179 + d_c7_27__u*tmp154 - d_c7_48__u*mu_y + d_mu_x__u*tmp195 + d_mu_z__u*tmp202
    d_C_Y__v = -c7_119*d_c7_86__v + d_c7_104__v*tmp204 + d_c7_106__v*tmp205 + d_c7_110__v*tmp205 + d_c7_121__v*tmp142 + d_c7_124__v*tmp156 + d_c7_27__v*tmp154 + d_c7_44__v*tmp206 - d_c7_48__v*mu_y + d_mu_y__v*tmp210
    d_C_Y__w = -c7_113*d_c7_76__w - c7_125*d_c7_97__w - d_c7_105__w*tmp203 + d_c7_117__w*tmp174 + d_c7_124__w*tmp156 + d_c7_125__w*tmp175 + d_c7_127__w*tmp174 + d_c7_128__w*tmp142 + d_c7_18__w*tmp177 + d_c7_21__w*tmp179 + d_c7_27__w*tmp154 - d_c7_48__w*mu_y + d_mu_x__w*tmp195 + d_mu_z__w*tmp202
    d_C_Y__p = -c7_119*d_c7_86__p - c7_64*d_c7_78__p + d_c7_104__p*tmp204 + d_c7_106__p*tmp205 + d_c7_110__p*tmp205 + d_c7_121__p*tmp142 + d_c7_124__p*tmp156 + d_c7_27__p*tmp154 + d_c7_44__p*tmp206 - d_c7_48__p*mu_y - d_c7_68__p*tmp213 + d_mu_y__p*tmp210 + d_p_bar_h__p*tmp212
    d_C_Y__q = -c7_113*d_c7_76__q - c7_125*d_c7_97__q - d_c7_105__q*tmp203 + d_c7_117__q*tmp174 + d_c7_118__q*tmp214 + d_c7_124__q*tmp156 + d_c7_125__q*tmp175 + d_c7_127__q*tmp174 + d_c7_128__q*tmp142 + d_c7_18__q*tmp177 + d_c7_21__q*tmp179 + d_c7_27__q*tmp154 - d_c7_48__q*mu_y + d_mu_x__q*tmp195 + d_mu_z__q*tmp202 + d_q_bar_h__q*tmp217
    d_C_Y__r = -c7_119*d_c7_86__r - c7_64*d_c7_78__r + d_c7_104__r*tmp204 + d_c7_106__r*tmp205 + d_c7_110__r*tmp205 + d_c7_121__r*tmp142 + d_c7_124__r*tmp156 + d_c7_27__r*tmp154 + d_c7_44__r*tmp206 - d_c7_48__r*mu_y - d_c7_68__r*tmp213 + d_mu_y__r*tmp210 + d_p_bar_h__r*tmp212
    d_C_Y__Phi = -c7_113*d_c7_76__Phi - c7_119*d_c7_86__Phi - c7_125*d_c7_97__Phi + d_c7_104__Phi*tmp204 - d_c7_105__Phi*tmp203 + d_c7_106__Phi*tmp205 + d_c7_110__Phi*tmp205 + d_c7_117__Phi*tmp174 + d_c7_121__Phi*tmp142 + d_c7_124__Phi*tmp156 + d_c7_125__Phi*tmp175 + d_c7_127__Phi*tmp174 + d_c7_128__Phi*tmp142 + d_c7_18__Phi*tmp177 + d_c7_21__Phi*tmp179 + d_c7_27__Phi*tmp154 + d_c7_44__Phi*tmp206 - d_c7_48__Phi*mu_y + d_mu_x__Phi*tmp195 + d_mu_y__Phi*tmp210 + d_mu_z__Phi*tmp202
    d_C_Y__Theta = -c7_113*d_c7_76__Theta - c7_119*d_c7_86__Theta - c7_125*d_c7_97__Theta + d_c7_104__Theta*tmp204 - d_c7_105__Theta*tmp203 + d_c7_106__Theta*tmp205 + d_c7_110__Theta*tmp205 + d_c7_117__Theta*tmp174 + d_c7_121__Theta*tmp142 + d_c7_124__Theta*tmp156 + d_c7_125__Theta*tmp175 + d_c7_127__Theta*tmp174 + d_c7_128__Theta*tmp142 + d_c7_18__Theta*tmp177 + d_c7_21__Theta*tmp179 + d_c7_27__Theta*tmp154 + d_c7_44__Theta*tmp206 - d_c7_48__Theta*mu_y + d_mu_x__Theta*tmp195 + d_mu_y__Theta*tmp210 + d_mu_z__Theta*tmp202
    d_C_Y__Psi = -c7_113*d_c7_76__Psi - c7_119*d_c7_86__Psi - c7_125*d_c7_97__Psi + d_c7_104__Psi*tmp204 - d_c7_105__Psi*tmp203 + d_c7_106__Psi*tmp205 + d_c7_110__Psi*tmp205 + d_c7_117__Psi*tmp174 + d_c7_121__Psi*tmp142 + d_c7_124__Psi*tmp156 + d_c7_125__Psi*tmp175 + d_c7_127__Psi*tmp174 + d_c7_128__Psi*tmp142 + d_c7_18__Psi*tmp177 + d_c7_21__Psi*tmp179 + d_c7_27__Psi*tmp154 + d_c7_44__Psi*tmp206 - d_c7_48__Psi*mu_y + d_mu_x__Psi*tmp195 + d_mu_y__Psi*tmp210 + d_mu_z__Psi*tmp202
    d_C_Y__beta_0 = beta_1s_p*tmp110 - c7_18*tmp176 + c7_18*tmp182*tmp219 - 3.0/8.0*c7_21*d_c7_129__beta_0*theta_0 - c7_44*d_c7_62__beta_0 + d_c7_124__beta_0*tmp156 + d_c7_125__beta_0*tmp175 - d_c7_59__beta_0*tmp184 + d_c7_64__beta_0*tmp218 + lambda_1s*tmp110 + mu_x*tmp189 + tmp186*tmp220
    d_C_Y__beta_1c = beta_1c_p*tmp224 - c7_21*d_c7_55__beta_1c*theta_1c - c7_27*d_c7_56__beta_1c - c7_27*d_c7_73__beta_1c - c7_64*d_c7_33__beta_1c - d_c7_105__beta_1c*tmp203 + d_c7_121__beta_1c*tmp142 + lambda_1c*tmp224 + mu_y*tmp132*tmp185 + s_Omega*tmp219*tmp221 + tmp223
    d_C_Y__beta_1s = beta_0_p*tmp198 - c7_124*d_c7_71__beta_1s - c7_18*d_c7_114__beta_1s - c7_44*d_c7_116__beta_1s - c7_76*d_c7_113__beta_1s - c7_86*d_c7_119__beta_1s + d_c7_111__beta_1s*(-c7_19 - 3.0/8.0*mu_z) + d_c7_115__beta_1s*(-c7_18 - 1.0) + d_c7_122__beta_1s*tmp225 - d_c7_68__beta_1s*tmp213 + lambda_0*tmp188 + tmp113*tmp170 + tmp190*tmp213 + tmp192*tmp213 + tmp227
    d_C_Y__beta_0_dot = -c7_118*d_c7_53__beta_0_dot - c7_44*d_c7_89__beta_0_dot + d_beta_0_p__beta_0_dot*tmp231 - d_c7_48__beta_0_dot*mu_y - d_c7_65__beta_0_dot*tmp200 - d_c7_90__beta_0_dot*mu_y
    d_C_Y__beta_1c_dot = d_beta_1c_p__beta_1c_dot*tmp233 + d_c7_106__beta_1c_dot*tmp205 - d_c7_48__beta_1c_dot*mu_y
    d_C_Y__beta_1s_dot = -c7_104*d_c7_91__beta_1s_dot + d_beta_1s_p__beta_1s_dot*tmp234 - d_c7_48__beta_1s_dot*mu_y
    d_C_Y__lambda_0 = beta_1c_p*tmp198 + beta_1s*tmp188 - c7_23*d_c7_87__lambda_0*theta_1c - c7_44*theta_tw - d_c7_48__lambda_0*mu_y + d_c7_51__lambda_0*(-c7_118 - tmp196) + lambda_1c*tmp198 + mu_x*tmp187
    d_C_Y__lambda_1s = (1.0/12.0)*N_b*a_0*beta_0*c*c7_0*c7_2*s_Omega + (5.0/32.0)*N_b*a_0*beta_1s*c*c7_0*c7_2*mu_x*s_Omega - c7_104*d_c7_93__lambda_1s - c7_121 - c7_128 - d_c7_48__lambda_1s*mu_y
    d_C_Y__lambda_1c = d_c7_110__lambda_1c*tmp205 - d_c7_48__lambda_1c*mu_y - tmp232
    d_C_Y__Omega = -c7_104*d_c7_91__Omega - c7_113*d_c7_76__Omega - c7_118*d_c7_53__Omega - c7_119*d_c7_86__Omega - c7_125*d_c7_97__Omega - c7_44*d_c7_89__Omega - c7_64*d_c7_78__Omega + d_beta_0_p__Omega*tmp231 + d_beta_1c_p__Omega*tmp233 + d_beta_1s_p__Omega*tmp234 + d_c7_104__Omega*tmp204 - d_c7_105__Omega*tmp203 + d_c7_106__Omega*tmp205 + d_c7_110__Omega*tmp205 + d_c7_117__Omega*tmp174 + d_c7_118__Omega*tmp214 + d_c7_121__Omega*tmp142 + d_c7_124__Omega*tmp156 + d_c7_125__Omega*tmp175 + d_c7_127__Omega*tmp174 + d_c7_128__Omega*tmp142 + d_c7_18__Omega*tmp177 + d_c7_21__Omega*tmp179 + d_c7_27__Omega*tmp154 + d_c7_44__Omega*tmp206 - d_c7_48__Omega*mu_y - d_c7_65__Omega*tmp200 - d_c7_68__Omega*tmp213 - d_c7_90__Omega*mu_y + d_mu_x__Omega*tmp195 + d_mu_y__Omega*tmp210 + d_mu_z__Omega*tmp202 + d_p_bar_h__Omega*tmp212 + d_q_bar_h__Omega*tmp217
    d_C_Y__theta_0 = (1.0/4.0)*N_b*a_0*c*c7_0*c7_2*mu_y*mu_z + (1.0/12.0)*N_b*a_0*c*c7_0*c7_2*q_bar_h*s_Omega - c7_111*d_c7_19__theta_0 - c7_18*d_c7_114__theta_0 - c7_21*tmp178 - c7_27*d_c7_73__theta_0 - c7_44*d_c7_89__theta_0 - c7_51*mu_y + d_c7_120__theta_0*tmp174 - d_c7_48__theta_0*mu_y
    d_C_Y__theta_1s = (1.0/32.0)*N_b*a_0*c*c7_0*c7_2*mu_x*q_bar_h*s_Omega + (1.0/32.0)*N_b*a_0*c*c7_0*c7_2*mu_y*p_bar_h*s_Omega - c7_104*d_c7_91__theta_1s - c7_104*d_c7_93__theta_1s - c7_113*d_c7_76__theta_1s - c7_50*d_c7_126__theta_1s*tmp221 - c7_59*s_Omega + d_c7_127__theta_1s*tmp174 - d_c7_48__theta_1s*mu_y
    d_C_Y__theta_1c = (1.0/32.0)*N_b*a_0*c*c7_0*c7_2*mu_x*p_bar_h + (3.0/32.0)*N_b*a_0*c*c7_0*c7_2*mu_y*q_bar_h + (1.0/8.0)*N_b*a_0*c*c7_0*c7_2*mu_z*s_Omega - c7_119*d_c7_86__theta_1c - c7_124*d_c7_72__theta_1c - c7_21*c7_55 - c7_23*c7_87 - c7_65*s_Omega + d_c7_123__theta_1c*tmp225 + d_c7_128__theta_1c*tmp142 - d_c7_48__theta_1c*mu_y
    d_C_Q__u = -c7_131*d_c7_36__u - c7_132*d_c7_41__u - c7_19*d_c7_96__u - c7_80*d_c7_99__u - d_c7_133__u*tmp249 + d_c7_134__u*tmp174 + d_c7_18__u*tmp236 - d_c7_21__u*tmp250 - d_c7_27__u*tmp251 - d_c7_46__u*theta_1c - d_c7_58__u*mu_x + d_delta__u*tmp237 + d_mu_x__u*tmp245 + d_mu_z__u*tmp248
    d_C_Q__v = -c7_126*d_c7_11__v - c7_132*d_c7_42__v + d_c7_135__v*tmp218 - d_c7_27__v*tmp251 + d_c7_29__v*tmp235 + d_c7_30__v*tmp252 - d_c7_39__v*theta_1c + d_c7_43__v*tmp253 - d_c7_46__v*theta_1c + d_delta__v*tmp237 + d_mu_y__v*tmp256
    d_C_Q__w = -c7_131*d_c7_36__w - c7_132*d_c7_41__w - c7_19*d_c7_96__w - c7_80*d_c7_99__w - d_c7_133__w*tmp249 + d_c7_134__w*tmp174 + d_c7_18__w*tmp236 - d_c7_21__w*tmp250 - d_c7_27__w*tmp251 - d_c7_46__w*theta_1c - d_c7_58__w*mu_x + d_delta__w*tmp237 + d_mu_x__w*tmp245 + d_mu_z__w*tmp248
    d_C_Q__p = -c7_126*d_c7_11__p - c7_132*d_c7_42__p - c7_135*d_c7_78__p - c7_80*d_c7_99__p + d_c7_135__p*tmp218 - d_c7_27__p*tmp251 + d_c7_29__p*tmp235 + d_c7_30__p*tmp252 - d_c7_39__p*theta_1c + d_c7_43__p*tmp253 - d_c7_46__p*theta_1c + d_c7_7__p*tmp257 + d_delta__p*tmp237 + d_mu_y__p*tmp256 + d_p_bar_h__p*tmp261
    d_C_Q__q = -c7_131*d_c7_36__q - c7_132*d_c7_41__q - c7_19*d_c7_96__q - c7_80*d_c7_99__q - d_c7_133__q*tmp249 + d_c7_134__q*tmp174 + d_c7_18__q*tmp236 - d_c7_21__q*tmp250 - d_c7_27__q*tmp251 + d_c7_37__q*tmp262 - d_c7_46__q*theta_1c - d_c7_58__q*mu_x + d_delta__q*tmp237 + d_mu_x__q*tmp245 + d_mu_z__q*tmp248 + d_q_bar_h__q*tmp263
    d_C_Q__r = -c7_126*d_c7_11__r - c7_132*d_c7_42__r - c7_135*d_c7_78__r - c7_80*d_c7_99__r + d_c7_135__r*tmp218 - d_c7_27__r*tmp251 + d_c7_29__r*tmp235 + d_c7_30__r*tmp252 - d_c7_39__r*theta_1c + d_c7_43__r*tmp253 - d_c7_46__r*theta_1c + d_c7_7__r*tmp257 + d_delta__r*tmp237 + d_mu_y__r*tmp256 + d_p_bar_h__r*tmp261
    d_C_Q__Phi = -c7_126*d_c7_11__Phi - c7_131*d_c7_36__Phi - c7_132*d_c7_41__Phi - c7_132*d_c7_42__Phi - c7_19*d_c7_96__Phi - c7_80*d_c7_99__Phi - d_c7_133__Phi*tmp249 + d_c7_134__Phi*tmp174 + d_c7_135__Phi*tmp218 + d_c7_18__Phi*tmp236 - d_c7_21__Phi*tmp250 - d_c7_27__Phi*tmp251 + d_c7_29__Phi*tmp235 + d_c7_30__Phi*tmp252 - d_c7_39__Phi*theta_1c + d_c7_43__Phi*tmp253 - d_c7_46__Phi*theta_1c - d_c7_58__Phi*mu_x + d_delta__Phi*tmp237 + d_mu_x__Phi*tmp245 + d_mu_y__Phi*tmp256 + d_mu_z__Phi*tmp248
    d_C_Q__Theta = -c7_126*d_c7_11__Theta - c7_131*d_c7_36__Theta - c7_132*d_c7_41__Theta - c7_132*d_c7_42__Theta - c7_19*d_c7_96__Theta - c7_80*d_c7_99__Theta - d_c7_133__Theta*tmp249 + d_c7_134__Theta*tmp174 + d_c7_135__Theta*tmp218 + d_c7_18__Theta*tmp236 - d_c7_21__Theta*tmp250 - d_c7_27__Theta*tmp251 + d_c7_29__Theta*tmp235 + d_c7_30__Theta*tmp252 - d_c7_39__Theta*theta_1c + d_c7_43__Theta*tmp253 - d_c7_46__Theta*theta_1c - d_c7_58__Theta*mu_x + d_delta__Theta*tmp237 + d_mu_x__Theta*tmp245 + d_mu_y__Theta*tmp256 + d_mu_z__Theta*tmp248
    d_C_Q__Psi = -c7_126*d_c7_11__Psi - c7_131*d_c7_36__Psi - c7_132*d_c7_41__Psi - c7_132*d_c7_42__Psi - c7_19*d_c7_96__Psi - c7_80*d_c7_99__Psi - d_c7_133__Psi*tmp249 + d_c7_134__Psi*tmp174 + d_c7_135__Psi*tmp218 + d_c7_18__Psi*tmp236 - d_c7_21__Psi*tmp250 - d_c7_27__Psi*tmp251 + d_c7_29__Psi*tmp235 + d_c7_30__Psi*tmp252 - d_c7_39__Psi*theta_1c + d_c7_43__Psi*tmp253 - d_c7_46__Psi*theta_1c - d_c7_58__Psi*mu_x + d_delta__Psi*tmp237 + d_mu_x__Psi*tmp245 + d_mu_y__Psi*tmp256 + d_mu_z__Psi*tmp248
    d_C_Q__beta_0 = beta_1s_p*tmp264 - c7_126*d_c7_11__beta_0 - c7_133*c7_38 + d_c7_130__beta_0*(-c7_18 - c7_29) + d_c7_134__beta_0*tmp174 + d_c7_135__beta_0*tmp218 + lambda_1s*tmp264 + mu_x*q_bar_h*tmp229 + theta_1c*tmp118
    d_C_Q__beta_1c = -c7_135*d_c7_33__beta_1c - c7_16*d_c7_63__beta_1c + d_c7_131__beta_1c*tmp123 - d_c7_15__beta_1c*theta_1s + d_c7_32__beta_1c*(-c7_30*theta_1s - c7_88*mu_x) - d_c7_55__beta_1c*tmp265 - d_c7_60__beta_1c*tmp220 + mu_x*tmp207 + mu_y*tmp223 + theta_1s*tmp129 + tmp244*tmp266 + tmp259 + tmp260
    d_C_Q__beta_1s = -beta_0*c7_133*d_c7_38__beta_1s - c7_16*d_c7_116__beta_1s - d_c7_101__beta_1s*theta_1s*tmp117 - d_c7_113__beta_1s*mu_y*mu_z + d_c7_119__beta_1s*tmp174 + d_c7_132__beta_1s*tmp131 - d_c7_39__beta_1s*theta_1c + lambda_0*mu_y*tmp198 + mu_y*tmp227 + mu_y*tmp255 + theta_1c*tmp129 + tmp267
    d_C_Q__beta_0_dot = d_beta_0_p__beta_0_dot*tmp268 - d_c7_52__beta_0_dot*tmp269 - d_c7_88__beta_0_dot*tmp270 + d_delta__beta_0_dot*tmp237
    d_C_Q__beta_1c_dot = d_beta_1c_p__beta_1c_dot*tmp272 + d_delta__beta_1c_dot*tmp237
    d_C_Q__beta_1s_dot = d_beta_1s_p__beta_1s_dot*tmp274 + d_delta__beta_1s_dot*tmp237
    d_C_Q__lambda_0 = -1.0/3.0*c7_52 - c7_60*mu_x + d_delta__lambda_0*tmp237 - lambda_0*tmp246 + mu_x*tmp239 + mu_y*tmp201 + mu_y*tmp228 + mu_z*tmp219 + theta_0*tmp229 + tmp199
    d_C_Q__lambda_1s = -beta_1s_p*c7_23 + d_delta__lambda_1s*tmp237 - lambda_1s*tmp258 + tmp273
    d_C_Q__lambda_1c = -beta_1c_p*c7_23 + d_delta__lambda_1c*tmp237 - lambda_1c*tmp258 + tmp271
    d_C_Q__Omega = -c7_126*d_c7_11__Omega - c7_131*d_c7_36__Omega - c7_132*d_c7_41__Omega - c7_132*d_c7_42__Omega - c7_135*d_c7_78__Omega - c7_19*d_c7_96__Omega - c7_80*d_c7_99__Omega + d_beta_0_p__Omega*tmp268 + d_beta_1c_p__Omega*tmp272 + d_beta_1s_p__Omega*tmp274 - d_c7_133__Omega*tmp249 + d_c7_134__Omega*tmp174 + d_c7_135__Omega*tmp218 + d_c7_18__Omega*tmp236 - d_c7_21__Omega*tmp250 - d_c7_27__Omega*tmp251 + d_c7_29__Omega*tmp235 + d_c7_30__Omega*tmp252 + d_c7_37__Omega*tmp262 - d_c7_39__Omega*theta_1c + d_c7_43__Omega*tmp253 - d_c7_46__Omega*theta_1c - d_c7_52__Omega*tmp269 - d_c7_58__Omega*mu_x + d_c7_7__Omega*tmp257 - d_c7_88__Omega*tmp270 + d_delta__Omega*tmp237 + d_mu_x__Omega*tmp245 + d_mu_y__Omega*tmp256 + d_mu_z__Omega*tmp248 + d_p_bar_h__Omega*tmp261 + d_q_bar_h__Omega*tmp263
    d_C_Q__theta_0 = beta_0_p*tmp104 + beta_1c_p*tmp130 + beta_1s_p*tmp118 - c7_43*d_c7_66__theta_0*q_bar_h - c7_96*d_c7_19__theta_0 - c7_99*d_c7_80__theta_0 + d_delta__theta_0*tmp237 + lambda_0*tmp229 + lambda_1c*tmp130 + lambda_1s*tmp118
    d_C_Q__theta_1s = beta_0_p*tmp118 + beta_1c*tmp129 - c7_101*tmp117 - c7_15 - c7_30*c7_32 + d_c7_126__theta_1s*(-c7_11 - c7_7) - d_c7_58__theta_1s*mu_x + d_delta__theta_1s*tmp237 + tmp104*tmp220 + tmp242 + tmp243
    d_C_Q__theta_1c = beta_1c_p*tmp121 + beta_1s*tmp121 + beta_1s*tmp129 - c7_37 - c7_39 - c7_46 + d_delta__theta_1c*tmp237 + lambda_1c*tmp121 + mu_x*tmp124 + mu_y*tmp106 + mu_y*tmp111 + tmp125*tmp127
    d_L_h__beta_1s = -c7_136*d_c7_101__beta_1s
    d_M_h__beta_1c = -c7_136*d_c7_12__beta_1c
    d_C_QT__u = d_beta_0T__u*tmp284 + d_beta_1cT__u*tmp296 + d_beta_1sT__u*tmp300 + d_c7_138__u*tmp302 + d_c7_143__u*tmp303 + d_c7_145__u*tmp304 + d_c7_146__u*tmp305 + d_c7_149__u*tmp306 + d_c7_153__u*tmp307 - d_c7_154__u*tmp319 + d_c7_155__u*tmp308 + d_c7_157__u*tmp310 + d_c7_158__u*tmp311 + d_c7_159__u*tmp312 + d_delta_T__u*tmp313 + d_mu_xT__u*tmp317
    d_C_QT__v = d_beta_0T__v*tmp284 + d_beta_1cT__v*tmp296 + d_beta_1sT__v*tmp300 + d_c7_143__v*tmp303 + d_c7_145__v*tmp304 + d_c7_146__v*tmp305 + d_c7_149__v*tmp306 - d_c7_154__v*tmp319 + d_c7_155__v*tmp308 + d_c7_157__v*tmp310 + d_c7_158__v*tmp311 + d_delta_T__v*tmp313 + d_mu_zT__v*tmp322
    d_C_QT__w = d_beta_0T__w*tmp284 + d_beta_1cT__w*tmp296 + d_beta_1sT__w*tmp300 + d_c7_139__w*tmp323 + d_c7_143__w*tmp303 + d_c7_145__w*tmp304 + d_c7_146__w*tmp305 + d_c7_149__w*tmp306 - d_c7_154__w*tmp319 + d_c7_155__w*tmp308 + d_c7_156__w*tmp324 + d_c7_157__w*tmp310 + d_c7_158__w*tmp311 + d_delta_T__w*tmp313 + d_mu_yT__w*tmp325
    d_C_QT__p = d_beta_0T__p*tmp284 + d_beta_1cT__p*tmp296 + d_beta_1sT__p*tmp300 + d_c7_143__p*tmp303 + d_c7_145__p*tmp304 + d_c7_146__p*tmp305 + d_c7_149__p*tmp306 - d_c7_154__p*tmp319 + d_c7_155__p*tmp308 + d_c7_157__p*tmp310 + d_c7_158__p*tmp311 + d_delta_T__p*tmp313 + d_mu_zT__p*tmp322
    d_C_QT__q = d_beta_0T__q*tmp284 + d_beta_1cT__q*tmp296 + d_beta_1sT__q*tmp300 + d_c7_138__q*tmp302 + d_c7_139__q*tmp323 + d_c7_143__q*tmp303 + d_c7_145__q*tmp304 + d_c7_146__q*tmp305 + d_c7_149__q*tmp306 + d_c7_153__q*tmp307 - d_c7_154__q*tmp319 + d_c7_155__q*tmp308 + d_c7_156__q*tmp324 + d_c7_157__q*tmp310 + d_c7_158__q*tmp311 + d_c7_159__q*tmp312 + d_delta_T__q*tmp313 + d_mu_xT__q*tmp317 + d_mu_yT__q*tmp325
    d_C_QT__r = d_beta_0T__r*tmp284 + d_beta_1cT__r*tmp296 + d_beta_1sT__r*tmp300 + d_c7_143__r*tmp303 + d_c7_145__r*tmp304 + d_c7_146__r*tmp305 + d_c7_149__r*tmp306 - d_c7_154__r*tmp319 + d_c7_155__r*tmp308 + d_c7_157__r*tmp310 + d_c7_158__r*tmp311 + d_delta_T__r*tmp313 + d_mu_zT__r*tmp322
    d_C_QT__Phi = d_beta_0T__Phi*tmp284 + d_beta_1cT__Phi*tmp296 + d_beta_1sT__Phi*tmp300 + d_c7_139__Phi*tmp323 + d_c7_143__Phi*tmp303 + d_c7_145__Phi*tmp304 + d_c7_146__Phi*tmp305 + d_c7_149__Phi*tmp306 - d_c7_154__Phi*tmp319 + d_c7_155__Phi*tmp308 + d_c7_156__Phi*tmp324 + d_c7_157__Phi*tmp310 + d_c7_158__Phi*tmp311 + d_delta_T__Phi*tmp313 + d_mu_yT__Phi*tmp325 + d_mu_zT__Phi*tmp322
    d_C_QT__Theta = d_beta_0T__Theta*tmp284 + d_beta_1cT__Theta*tmp296 + d_beta_1sT__Theta*tmp300 + d_c7_138__Theta*tmp302 + d_c7_139__Theta*tmp323 + d_c7_143__Theta*tmp303 + d_c7_145__Theta*tmp304 + d_c7_146__Theta*tmp305 + d_c7_149__Theta*tmp306 + d_c7_153__Theta*tmp307 - d_c7_154__Theta*tmp319 + d_c7_155__Theta*tmp308 + d_c7_156__Theta*tmp324 + d_c7_157__Theta*tmp310 + d_c7_158__Theta*tmp311 + d_c7_159__Theta*tmp312 + d_delta_T__Theta*tmp313 + d_mu_xT__Theta*tmp317 + d_mu_yT__Theta*tmp325 + d_mu_zT__Theta*tmp322
    d_C_QT__Psi = d_beta_0T__Psi*tmp284 + d_beta_1cT__Psi*tmp296 + d_beta_1sT__Psi*tmp300 + d_c7_138__Psi*tmp302 + d_c7_139__Psi*tmp323 + d_c7_143__Psi*tmp303 + d_c7_145__Psi*tmp304 + d_c7_146__Psi*tmp305 + d_c7_149__Psi*tmp306 + d_c7_153__Psi*tmp307 - d_c7_154__Psi*tmp319 + d_c7_155__Psi*tmp308 + d_c7_156__Psi*tmp324 + d_c7_157__Psi*tmp310 + d_c7_158__Psi*tmp311 + d_c7_159__Psi*tmp312 + d_delta_T__Psi*tmp313 + d_mu_xT__Psi*tmp317 + d_mu_yT__Psi*tmp325 + d_mu_zT__Psi*tmp322
    d_C_QT__z_E = d_beta_0T__z_E*tmp284 + d_beta_1cT__z_E*tmp296 + d_beta_1sT__z_E*tmp300 + d_c7_143__z_E*tmp303 + d_c7_145__z_E*tmp304 + d_c7_146__z_E*tmp305 + d_c7_149__z_E*tmp306 - d_c7_154__z_E*tmp319 + d_c7_155__z_E*tmp308 + d_c7_157__z_E*tmp310 + d_c7_158__z_E*tmp311 + d_delta_T__z_E*tmp313
    d_C_QT__lambda_0T = -2.0*c7_142*lambda_0T - c7_154*tmp318 - c7_157*tmp309 + d_beta_0T__lambda_0T*tmp284 + d_beta_1cT__lambda_0T*tmp296 + d_beta_1sT__lambda_0T*tmp300 + d_c7_143__lambda_0T*tmp303 + d_c7_145__lambda_0T*tmp304 + d_c7_146__lambda_0T*tmp305 + d_c7_149__lambda_0T*tmp306 + d_c7_153__lambda_0T*tmp307 - d_c7_154__lambda_0T*tmp319 + d_c7_155__lambda_0T*tmp308 + d_c7_157__lambda_0T*tmp310 + d_c7_158__lambda_0T*tmp311 + d_delta_T__lambda_0T*tmp313 + mu_zT*tmp321 + theta_0T*tmp279 + tmp286*tmp315
    d_C_QT__Omega = d_beta_0T__Omega*tmp284 + d_beta_1cT__Omega*tmp296 + d_beta_1sT__Omega*tmp300 + d_c7_138__Omega*tmp302 + d_c7_139__Omega*tmp323 + d_c7_143__Omega*tmp303 + d_c7_145__Omega*tmp304 + d_c7_146__Omega*tmp305 + d_c7_149__Omega*tmp306 + d_c7_153__Omega*tmp307 - d_c7_154__Omega*tmp319 + d_c7_155__Omega*tmp308 + d_c7_156__Omega*tmp324 + d_c7_157__Omega*tmp310 + d_c7_158__Omega*tmp311 + d_c7_159__Omega*tmp312 + d_delta_T__Omega*tmp313 + d_mu_xT__Omega*tmp317 + d_mu_yT__Omega*tmp325 + d_mu_zT__Omega*tmp322
    d_C_QT__theta_0T = d_beta_0T__theta_0T*tmp284 + d_beta_1cT__theta_0T*tmp296 + d_beta_1sT__theta_0T*tmp300 + d_c7_143__theta_0T*tmp303 + d_c7_145__theta_0T*tmp304 + d_c7_146__theta_0T*tmp305 + d_c7_149__theta_0T*tmp306 - d_c7_154__theta_0T*tmp319 + d_c7_155__theta_0T*tmp308 + d_c7_157__theta_0T*tmp310 + d_c7_158__theta_0T*tmp311 + d_delta_T__theta_0T*tmp313 + lambda_0T*tmp279 - mu_zT*tmp320
    # --- stage: c8_0
    c8_0 = math.pi*(Omega*Omega)*rho
    # --- stage: d_c8_0__z_E, d_c8_0__Omega
    d_c8_0__z_E = math.pi*(Omega*Omega)*d_rho__z_E
    d_c8_0__Omega = 2.0*math.pi*Omega*rho
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    Q_R = C_Q*R**5.0*c8_0
    L_hb = L_h*math.cos(gamma_s)
    M_hb = M_h
    N_hb = L_h*math.sin(gamma_s)
    Q_T = C_QT*R_T**5.0*c8_0*eta_T*(g_T*g_T)
    # --- stage: d_Q_R__u, d_Q_R__v, d_Q_R__w, d_Q_R__p, d_Q_R__q, d_Q_R__r, ... (39 entries)
    tmp326 = R**5.0
    tmp327 = c8_0*tmp326
    tmp328 = C_Q*tmp326
    tmp329 = R_T**5.0*eta_T*(g_T*g_T)
    tmp330 = c8_0*tmp329
    tmp331 = C_QT*tmp329
    d_Q_R__u = d_C_Q__u*tmp327
    d_Q_R__v = d_C_Q__v*tmp327
    d_Q_R__w = d_C_Q__w*tmp327
    d_Q_R__p = d_C_Q__p*tmp327
    d_Q_R__q = d_C_Q__q*tmp327
    d_Q_R__r = d_C_Q__r*tmp327
    d_Q_R__Phi = d_C_Q__Phi*tmp327
    d_Q_R__Theta = d_C_Q__Theta*tmp327
    d_Q_R__Psi = d_C_Q__Psi*tmp327
    d_Q_R__z_E = d_c8_0__z_E*tmp328
    d_Q_R__beta_0 = d_C_Q__beta_0*tmp327
    d_Q_R__beta_1c = d_C_Q__beta_1c*tmp327
    d_Q_R__beta_1s = d_C_Q__beta_1s*tmp327
    d_Q_R__beta_0_dot = d_C_Q__beta_0_dot*tmp327
    d_Q_R__beta_1c_dot = d_C_Q__beta_1c_dot*tmp327
    d_Q_R__beta_1s_dot = d_C_Q__beta_1s_dot*tmp327
    d_Q_R__lambda_0 = d_C_Q__lambda_0*tmp327
    d_Q_R__lambda_1s = d_C_Q__lambda_1s*tmp327
    d_Q_R__lambda_1c = d_C_Q__lambda_1c*tmp327
    d_Q_R__Omega = d_C_Q__Omega*tmp327 + d_c8_0__Omega*tmp328
    d_Q_R__theta_0 = d_C_Q__theta_0*tmp327
    d_Q_R__theta_1s = d_C_Q__theta_1s*tmp327
    d_Q_R__theta_1c = d_C_Q__theta_1c*tmp327
    d_L_hb__beta_1s = d_L_h__beta_1s*math.cos(gamma_s)
    d_M_hb__beta_1c = d_M_h__beta_1c
    d_N_hb__beta_1s = d_L_h__beta_1s*math.sin(gamma_s)
    d_Q_T__u = d_C_QT__u*tmp330
    d_Q_T__v = d_C_QT__v*tmp330
    d_Q_T__w = d_C_QT__w*tmp330
    d_Q_T__p = d_C_QT__p*tmp330
    d_Q_T__q = d_C_QT__q*tmp330
    d_Q_T__r = d_C_QT__r*tmp330
    d_Q_T__Phi = d_C_QT__Phi*tmp330
    d_Q_T__Theta = d_C_QT__Theta*tmp330
    d_Q_T__Psi = d_C_QT__Psi*tmp330
    d_Q_T__z_E = d_C_QT__z_E*tmp330 + d_c8_0__z_E*tmp331
    d_Q_T__lambda_0T = d_C_QT__lambda_0T*tmp330
    d_Q_T__Omega = d_C_QT__Omega*tmp330 + d_c8_0__Omega*tmp331
    d_Q_T__theta_0T = d_C_QT__theta_0T*tmp330
    # --- stage: c9_0, c9_1
    c9_0 = math.sin(gamma_s)
    c9_1 = lambda_0 - mu_z
    # --- stage: c9_2
    c9_2 = c9_1**8.0
    # --- stage: c9_3
    c9_3 = Omega*R*c9_2*lambda_0
    # --- stage: c9_4, c9_5
    c9_4 = c9_0*c9_3
    c9_5 = math.cos(gamma_s)
    # --- stage: c9_6, c9_7
    c9_6 = -c9_0*x_cg + c9_5*h_R
    c9_7 = 1.0/(R)
    # --- stage: c9_8, c9_9, c9_10, c9_11
    c9_8 = c9_7*mu_x
    c9_9 = c9_1*c9_7
    c9_10 = (mu_y*mu_y)/(R*R)
    c9_11 = c9_2 + 1.0e-40
    # --- stage: c9_12
    c9_12 = k_f/(c9_11 + ((c9_10*(c9_6*c9_6) + ((c9_6*c9_8 + c9_9*(c9_0*h_R + c9_5*x_cg))*(c9_6*c9_8 + c9_9*(c9_0*h_R + c9_5*x_cg))))*(c9_10*(c9_6*c9_6) + ((c9_6*c9_8 + c9_9*(c9_0*h_R + c9_5*x_cg))*(c9_6*c9_8 + c9_9*(c9_0*h_R + c9_5*x_cg))))*(c9_10*(c9_6*c9_6) + ((c9_6*c9_8 + c9_9*(c9_0*h_R + c9_5*x_cg))*(c9_6*c9_8 + c9_9*(c9_0*h_R + c9_5*x_cg))))*(c9_10*(c9_6*c9_6) + ((c9_6*c9_8 + c9_9*(c9_0*h_R + c9_5*x_cg))*(c9_6*c9_8 + c9_9*(c9_0*h_R + c9_5*x_cg))))))
    # --- stage: c9_13
    c9_13 = c9_12*c9_4 + u - u_wbF
    # --- stage: c9_14
    c9_14 = c9_13*abs(c9_13)
    # --- stage: c9_15, c9_16
    c9_15 = X_f0*c9_14
    c9_16 = v - v_wbF
    # --- stage: c9_17, c9_18, c9_19
    c9_17 = (c9_16*c9_16)
    c9_18 = -w
    c9_19 = c9_3*c9_5
    # --- stage: c9_20
    c9_20 = c9_12*c9_19 + c9_18 + w_wbF
    # --- stage: c9_21
    c9_21 = -c9_20
    # --- stage: c9_22
    c9_22 = (c9_13*c9_13) + (c9_21*c9_21)
    # --- stage: c9_23, c9_24
    c9_23 = c9_17 + c9_22
    c9_24 = math.sqrt(c9_22 + math.exp(-c9_22))
    # --- stage: c9_25
    c9_25 = 0.76604444311897801*c9_24
    # --- stage: c9_26
    c9_26 = math.atan2(c9_21, ((c9_13) if (c9_13 > c9_25) else (c9_25)))
    # --- stage: c9_27, c9_28, c9_29
    c9_27 = (c9_26*c9_26)
    c9_28 = (c9_26*c9_26*c9_26)
    c9_29 = 1.0/(c9_24)
    # --- stage: c9_30
    c9_30 = c9_13*c9_29
    # --- stage: c9_31, c9_32
    c9_31 = 5.7587704831436314*c9_30 - 4.411474127809771
    c9_32 = c9_23 + math.exp(-c9_23)
    # --- stage: c9_33
    c9_33 = c9_17/c9_32
    # --- stage: c9_34
    c9_34 = 1.3949308436346985 - 3.3761185149839424*c9_33
    # --- stage: c9_35, c9_36, c9_37
    c9_35 = ((1.0) if (c9_30 >= 0.93969262078590843) else (0.0) if (c9_30 <= 0.76604444311897801) else ((c9_31*c9_31*c9_31)*(-86.38155724715447*c9_30 + 6.0*(c9_31*c9_31) + 76.172111917146566)))*((1.0) if (c9_33 <= 0.11697777844051097) else (0.0) if (c9_33 >= 0.41317591116653473) else ((c9_34*c9_34*c9_34)*(50.641777724759135*c9_33 + 6.0*(c9_34*c9_34) - 10.923962654520478)))
    c9_36 = 1.0/(V_ref_f*V_ref_f)
    c9_37 = 1.0/(rho_ref_f)
    # --- stage: c9_38
    c9_38 = c9_36*c9_37*rho
    # --- stage: c9_39, c9_40, c9_41, c9_42
    c9_39 = c9_38*(c9_15 + c9_35*(-c9_15 + c9_23*(X_f0 + X_f1*c9_26 + X_f2*c9_27 + X_f3*c9_28)))
    c9_40 = X_ftp00*c9_14
    c9_41 = (1.0/9.0)*math.pi
    c9_42 = 1.0/(math.pi)
    # --- stage: c9_43
    c9_43 = 36.0*c9_42
    # --- stage: c9_44, c9_45, c9_46
    c9_44 = c9_43*(c9_26 + c9_41)
    c9_45 = 0.2679491924311227*c9_30
    c9_46 = c9_21*c9_29
    # --- stage: c9_47
    c9_47 = -c9_46
    # --- stage: c9_48, c9_49
    c9_48 = (c9_45 < c9_47)
    c9_49 = (1.0/12.0)*math.pi
    # --- stage: c9_50, c9_51
    c9_50 = c9_43*(c9_26 + c9_49)
    c9_51 = 0.17632698070846498*c9_30
    # --- stage: c9_52, c9_53
    c9_52 = (c9_51 < c9_47)
    c9_53 = (1.0/18.0)*math.pi
    # --- stage: c9_54, c9_55
    c9_54 = c9_43*(c9_26 + c9_53)
    c9_55 = 0.087488663525924007*c9_30
    # --- stage: c9_56, c9_57
    c9_56 = (c9_55 < c9_47)
    c9_57 = (1.0/36.0)*math.pi
    # --- stage: c9_58, c9_59, c9_60, c9_61, c9_62
    c9_58 = c9_43*(c9_26 + c9_57)
    c9_59 = (c9_46 < 0.0)
    c9_60 = c9_26*c9_43
    c9_61 = (c9_55 > c9_46)
    c9_62 = -c9_57
    # --- stage: c9_63, c9_64, c9_65
    c9_63 = c9_43*(c9_26 + c9_62)
    c9_64 = (c9_51 > c9_46)
    c9_65 = -c9_53
    # --- stage: c9_66, c9_67, c9_68
    c9_66 = c9_43*(c9_26 + c9_65)
    c9_67 = (c9_45 > c9_46)
    c9_68 = -c9_49
    # --- stage: c9_69, c9_70
    c9_69 = c9_43*(c9_26 + c9_68)
    c9_70 = c9_16/math.sqrt(c9_32)
    # --- stage: c9_71
    c9_71 = math.asin(((-0.64278760968653925) if (c9_70 < -0.64278760968653925) else (0.64278760968653925) if (c9_70 > 0.64278760968653925) else (c9_70)))
    # --- stage: c9_72, c9_73, c9_74
    c9_72 = (c9_71*c9_71)
    c9_73 = (c9_71*c9_71*c9_71)
    c9_74 = Y_f90*c9_16*abs(c9_16)
    # --- stage: c9_75, c9_76
    c9_75 = -c9_74
    c9_76 = c9_13*c9_16
    # --- stage: c9_77
    c9_77 = Y_f0*c9_14 + Y_f1*c9_76 + c9_75
    # --- stage: c9_78, c9_79, c9_80, c9_81, c9_82, c9_83, ... (19 entries)
    c9_78 = c9_38*(c9_35*(c9_23*(Y_f0 + Y_f1*c9_71 + Y_f2*c9_72 + Y_f3*c9_73) - c9_77) + c9_77)
    c9_79 = Y_ftp00*c9_14
    c9_80 = c9_43*(c9_41 + c9_71)
    c9_81 = (c9_70 < -0.25881904510252074)
    c9_82 = c9_43*(c9_49 + c9_71)
    c9_83 = (c9_70 < -0.17364817766693033)
    c9_84 = c9_43*(c9_53 + c9_71)
    c9_85 = (c9_70 < -0.087155742747658166)
    c9_86 = c9_43*(c9_57 + c9_71)
    c9_87 = (c9_70 < 0.0)
    c9_88 = -Y_ftp05
    c9_89 = c9_43*c9_71
    c9_90 = (c9_70 < 0.087155742747658166)
    c9_91 = c9_43*(c9_62 + c9_71)
    c9_92 = (c9_70 < 0.17364817766693033)
    c9_93 = c9_43*(c9_65 + c9_71)
    c9_94 = (c9_70 < 0.25881904510252074)
    c9_95 = c9_43*(c9_68 + c9_71)
    c9_96 = 18.0*c9_42
    # --- stage: c9_97
    c9_97 = c9_76*c9_96
    # --- stage: c9_98, c9_99
    c9_98 = c9_97*(-Y_ftm05 - c9_88)
    c9_99 = Z_f90*c9_21*abs(c9_20)
    # --- stage: c9_100, c9_101
    c9_100 = -c9_99
    c9_101 = c9_13*c9_21
    # --- stage: c9_102
    c9_102 = Z_f0*c9_14 + Z_f1*c9_101 + c9_100
    # --- stage: c9_103, c9_104, c9_105, c9_106
    c9_103 = c9_38*(c9_102 + c9_35*(-c9_102 + c9_23*(Z_f0 + Z_f1*c9_26 + Z_f2*c9_27 + Z_f3*c9_28)))
    c9_104 = Z_ftp00*c9_14
    c9_105 = -Z_ftp05
    c9_106 = c9_101*c9_96
    # --- stage: c9_107, c9_108
    c9_107 = c9_106*(-Z_ftm05 - c9_105)
    c9_108 = c9_99*x_fp
    # --- stage: c9_109
    c9_109 = M_f0*c9_14 + M_f1*c9_101 + c9_108
    # --- stage: c9_110, c9_111
    c9_110 = c9_38*(c9_109 + c9_35*(-c9_109 + c9_23*(M_f0 + M_f1*c9_26 + M_f2*c9_27 + M_f3*c9_28)))
    c9_111 = -M_ftp05
    # --- stage: c9_112, c9_113
    c9_112 = M_ftp00*c9_14 + c9_106*(-M_ftm05 - c9_111) + c9_108
    c9_113 = -c9_74*x_fs
    # --- stage: c9_114
    c9_114 = N_f0*c9_14 + N_f1*c9_76 + c9_113
    # --- stage: c9_115, c9_116
    c9_115 = c9_38*(c9_114 + c9_35*(-c9_114 + c9_23*(N_f0 + N_f1*c9_71 + N_f2*c9_72 + N_f3*c9_73)))
    c9_116 = -N_ftp05
    # --- stage: c9_117, c9_118, c9_119
    c9_117 = N_ftp00*c9_14 + c9_113 + c9_97*(-N_ftm05 - c9_116)
    c9_118 = h_R - h_tp
    c9_119 = -l_tp + x_cg
    # --- stage: c9_120
    c9_120 = -c9_0*c9_119 + c9_118*c9_5
    # --- stage: c9_121
    c9_121 = k_tp/(c9_11 + ((c9_10*(c9_120*c9_120) + ((c9_120*c9_8 + c9_9*(c9_0*c9_118 + c9_119*c9_5))*(c9_120*c9_8 + c9_9*(c9_0*c9_118 + c9_119*c9_5))))*(c9_10*(c9_120*c9_120) + ((c9_120*c9_8 + c9_9*(c9_0*c9_118 + c9_119*c9_5))*(c9_120*c9_8 + c9_9*(c9_0*c9_118 + c9_119*c9_5))))*(c9_10*(c9_120*c9_120) + ((c9_120*c9_8 + c9_9*(c9_0*c9_118 + c9_119*c9_5))*(c9_120*c9_8 + c9_9*(c9_0*c9_118 + c9_119*c9_5))))*(c9_10*(c9_120*c9_120) + ((c9_120*c9_8 + c9_9*(c9_0*c9_118 + c9_119*c9_5))*(c9_120*c9_8 + c9_9*(c9_0*c9_118 + c9_119*c9_5))))))
    # --- stage: c9_122, c9_123, c9_124, c9_125
    c9_122 = c9_121*c9_4 - h_tp*q + u - u_wbE
    c9_123 = -c9_121*c9_19 - c9_18 + l_tp*q - w_wbE
    c9_124 = math.sin(alpha_0tp)
    c9_125 = math.cos(alpha_0tp)
    # --- stage: c9_126, c9_127
    c9_126 = c9_122*c9_124 + c9_123*c9_125
    c9_127 = c9_122*c9_125 - c9_123*c9_124
    # --- stage: c9_128
    c9_128 = (c9_126*c9_126) + (c9_127*c9_127)
    # --- stage: c9_129
    c9_129 = math.sqrt(c9_128 + math.exp(-c9_128))
    # --- stage: c9_130
    c9_130 = 0.76604444311897801*c9_129
    # --- stage: c9_131, c9_132
    c9_131 = math.atan2(c9_126, ((c9_127) if (c9_127 > c9_130) else (c9_130)))
    c9_132 = 1.0/(c9_129)
    # --- stage: c9_133, c9_134
    c9_133 = C_Ntp*c9_126*c9_132
    c9_134 = c9_127*c9_132
    # --- stage: c9_135, c9_136
    c9_135 = 5.7587704831436314*c9_134 - 4.411474127809771
    c9_136 = (1.0/2.0)*rho
    # --- stage: c9_137, c9_138, c9_139, c9_140, c9_141
    c9_137 = S_tp*c9_136*((c9_122*c9_122) + (c9_123*c9_123))*(c9_133 + (a_tp*((c9_131*c9_131*c9_131)*c_tp3 + c9_131) - c9_133)*((1.0) if (c9_134 >= 0.93969262078590843) else (0.0) if (c9_134 <= 0.76604444311897801) else ((c9_135*c9_135*c9_135)*(-86.38155724715447*c9_134 + 6.0*(c9_135*c9_135) + 76.172111917146566))))
    c9_138 = -h_fn*q + u - u_wbE
    c9_139 = h_fn*p - l_fn*r + v - v_wbE
    c9_140 = math.sin(beta_0fn)
    c9_141 = math.cos(beta_0fn)
    # --- stage: c9_142, c9_143
    c9_142 = c9_138*c9_140 + c9_139*c9_141
    c9_143 = c9_138*c9_141 - c9_139*c9_140
    # --- stage: c9_144
    c9_144 = (c9_142*c9_142) + (c9_143*c9_143)
    # --- stage: c9_145
    c9_145 = math.sqrt(c9_144 + math.exp(-c9_144))
    # --- stage: c9_146
    c9_146 = 0.76604444311897801*c9_145
    # --- stage: c9_147, c9_148
    c9_147 = math.atan2(c9_142, ((c9_143) if (c9_143 > c9_146) else (c9_146)))
    c9_148 = 1.0/(c9_145)
    # --- stage: c9_149, c9_150
    c9_149 = C_Nfn*c9_142*c9_148
    c9_150 = c9_143*c9_148
    # --- stage: c9_151
    c9_151 = 5.7587704831436314*c9_150 - 4.411474127809771
    # --- stage: c9_152
    c9_152 = S_fn*c9_136*((c9_138*c9_138) + (c9_139*c9_139))*(c9_149 + (a_fn*((c9_147*c9_147*c9_147)*c_fn3 + c9_147) - c9_149)*((1.0) if (c9_150 >= 0.93969262078590843) else (0.0) if (c9_150 <= 0.76604444311897801) else ((c9_151*c9_151*c9_151)*(-86.38155724715447*c9_150 + 6.0*(c9_151*c9_151) + 76.172111917146566))))
    # --- stage: d_c9_1__u, d_c9_1__w, d_c9_1__q, d_c9_1__Phi, d_c9_1__Theta, d_c9_1__Psi, ... (8 entries)
    d_c9_1__u = -d_mu_z__u
    d_c9_1__w = -d_mu_z__w
    d_c9_1__q = -d_mu_z__q
    d_c9_1__Phi = -d_mu_z__Phi
    d_c9_1__Theta = -d_mu_z__Theta
    d_c9_1__Psi = -d_mu_z__Psi
    d_c9_1__lambda_0 = 1.0
    d_c9_1__Omega = -d_mu_z__Omega
    # --- stage: d_c9_2__u, d_c9_2__w, d_c9_2__q, d_c9_2__Phi, d_c9_2__Theta, d_c9_2__Psi, ... (8 entries)
    tmp332 = 8.0*c9_1**7.0
    d_c9_2__u = d_c9_1__u*tmp332
    d_c9_2__w = d_c9_1__w*tmp332
    d_c9_2__q = d_c9_1__q*tmp332
    d_c9_2__Phi = d_c9_1__Phi*tmp332
    d_c9_2__Theta = d_c9_1__Theta*tmp332
    d_c9_2__Psi = d_c9_1__Psi*tmp332
    d_c9_2__lambda_0 = d_c9_1__lambda_0*tmp332
    d_c9_2__Omega = d_c9_1__Omega*tmp332
    # --- stage: d_c9_3__u, d_c9_3__w, d_c9_3__q, d_c9_3__Phi, d_c9_3__Theta, d_c9_3__Psi, ... (8 entries)
    tmp333 = Omega*R*lambda_0
    tmp334 = R*c9_2
    d_c9_3__u = d_c9_2__u*tmp333
    d_c9_3__w = d_c9_2__w*tmp333
    d_c9_3__q = d_c9_2__q*tmp333
    d_c9_3__Phi = d_c9_2__Phi*tmp333
    d_c9_3__Theta = d_c9_2__Theta*tmp333
    d_c9_3__Psi = d_c9_2__Psi*tmp333
    d_c9_3__lambda_0 = Omega*tmp334 + d_c9_2__lambda_0*tmp333
    d_c9_3__Omega = d_c9_2__Omega*tmp333 + lambda_0*tmp334
    # --- stage: d_c9_4__u, d_c9_4__w, d_c9_4__q, d_c9_4__Phi, d_c9_4__Theta, d_c9_4__Psi, ... (38 entries)
    tmp335 = 2.0*mu_y/(R*R)
    d_c9_4__u = c9_0*d_c9_3__u
    d_c9_4__w = c9_0*d_c9_3__w
    d_c9_4__q = c9_0*d_c9_3__q
    d_c9_4__Phi = c9_0*d_c9_3__Phi
    d_c9_4__Theta = c9_0*d_c9_3__Theta
    d_c9_4__Psi = c9_0*d_c9_3__Psi
    d_c9_4__lambda_0 = c9_0*d_c9_3__lambda_0
    d_c9_4__Omega = c9_0*d_c9_3__Omega
    d_c9_8__u = c9_7*d_mu_x__u
    d_c9_8__w = c9_7*d_mu_x__w
    d_c9_8__q = c9_7*d_mu_x__q
    d_c9_8__Phi = c9_7*d_mu_x__Phi
    d_c9_8__Theta = c9_7*d_mu_x__Theta
    d_c9_8__Psi = c9_7*d_mu_x__Psi
    d_c9_8__Omega = c9_7*d_mu_x__Omega
    d_c9_9__u = c9_7*d_c9_1__u
    d_c9_9__w = c9_7*d_c9_1__w
    d_c9_9__q = c9_7*d_c9_1__q
    d_c9_9__Phi = c9_7*d_c9_1__Phi
    d_c9_9__Theta = c9_7*d_c9_1__Theta
    d_c9_9__Psi = c9_7*d_c9_1__Psi
    d_c9_9__lambda_0 = c9_7*d_c9_1__lambda_0
    d_c9_9__Omega = c9_7*d_c9_1__Omega
    d_c9_10__v = d_mu_y__v*tmp335
    d_c9_10__p = d_mu_y__p*tmp335
    d_c9_10__r = d_mu_y__r*tmp335
    d_c9_10__Phi = d_mu_y__Phi*tmp335
    d_c9_10__Theta = d_mu_y__Theta*tmp335
    d_c9_10__Psi = d_mu_y__Psi*tmp335
    d_c9_10__Omega = d_mu_y__Omega*tmp335
    d_c9_11__u = d_c9_2__u
    d_c9_11__w = d_c9_2__w
    d_c9_11__q = d_c9_2__q
    d_c9_11__Phi = d_c9_2__Phi
    d_c9_11__Theta = d_c9_2__Theta
    d_c9_11__Psi = d_c9_2__Psi
    d_c9_11__lambda_0 = d_c9_2__lambda_0
    d_c9_11__Omega = d_c9_2__Omega
    # --- stage: d_c9_12__u, d_c9_12__v, d_c9_12__w, d_c9_12__p, d_c9_12__q, d_c9_12__r, ... (11 entries)
    tmp336 = c9_0*h_R
    tmp337 = c9_5*x_cg
    tmp338 = c9_6*c9_8 + c9_9*(tmp336 + tmp337)
    tmp339 = (c9_6*c9_6)
    tmp340 = c9_10*tmp339 + (tmp338*tmp338)
    tmp341 = k_f/((c9_11 + (tmp340*tmp340*tmp340*tmp340))*(c9_11 + (tmp340*tmp340*tmp340*tmp340)))
    tmp342 = (tmp340*tmp340*tmp340)*tmp341
    tmp343 = 4.0*tmp342
    tmp344 = tmp338*tmp343*(2.0*tmp336 + 2.0*tmp337)
    tmp345 = 8.0*c9_6*tmp338*tmp342
    tmp346 = tmp339*tmp343
    d_c9_12__u = -d_c9_11__u*tmp341 - d_c9_8__u*tmp345 - d_c9_9__u*tmp344
    d_c9_12__v = -d_c9_10__v*tmp346
    d_c9_12__w = -d_c9_11__w*tmp341 - d_c9_8__w*tmp345 - d_c9_9__w*tmp344
    d_c9_12__p = -d_c9_10__p*tmp346
    d_c9_12__q = -d_c9_11__q*tmp341 - d_c9_8__q*tmp345 - d_c9_9__q*tmp344
    d_c9_12__r = -d_c9_10__r*tmp346
    d_c9_12__Phi = -d_c9_10__Phi*tmp346 - d_c9_11__Phi*tmp341 - d_c9_8__Phi*tmp345 - d_c9_9__Phi*tmp344
    d_c9_12__Theta = -d_c9_10__Theta*tmp346 - d_c9_11__Theta*tmp341 - d_c9_8__Theta*tmp345 - d_c9_9__Theta*tmp344
    d_c9_12__Psi = -d_c9_10__Psi*tmp346 - d_c9_11__Psi*tmp341 - d_c9_8__Psi*tmp345 - d_c9_9__Psi*tmp344
    d_c9_12__lambda_0 = -d_c9_11__lambda_0*tmp341 - d_c9_9__lambda_0*tmp344
    d_c9_12__Omega = -d_c9_10__Omega*tmp346 - d_c9_11__Omega*tmp341 - d_c9_8__Omega*tmp345 - d_c9_9__Omega*tmp344
    # --- stage: d_c9_13__u, d_c9_13__v, d_c9_13__w, d_c9_13__p, d_c9_13__q, d_c9_13__r, ... (11 entries)
    d_c9_13__u = c9_12*d_c9_4__u + c9_4*d_c9_12__u + 1.0
    d_c9_13__v = c9_4*d_c9_12__v
    d_c9_13__w = c9_12*d_c9_4__w + c9_4*d_c9_12__w
    d_c9_13__p = c9_4*d_c9_12__p
    d_c9_13__q = c9_12*d_c9_4__q + c9_4*d_c9_12__q
    d_c9_13__r = c9_4*d_c9_12__r
    d_c9_13__Phi = c9_12*d_c9_4__Phi + c9_4*d_c9_12__Phi
    d_c9_13__Theta = c9_12*d_c9_4__Theta + c9_4*d_c9_12__Theta - d_u_wbF__Theta
    d_c9_13__Psi = c9_12*d_c9_4__Psi + c9_4*d_c9_12__Psi - d_u_wbF__Psi
    d_c9_13__lambda_0 = c9_12*d_c9_4__lambda_0 + c9_4*d_c9_12__lambda_0
    d_c9_13__Omega = c9_12*d_c9_4__Omega + c9_4*d_c9_12__Omega
    # --- stage: d_c9_14__u, d_c9_14__v, d_c9_14__w, d_c9_14__p, d_c9_14__q, d_c9_14__r, ... (11 entries)
    tmp347 = c9_13*(0.0 if c9_13 == 0 else math.copysign(1, c9_13)) + abs(c9_13)
    d_c9_14__u = d_c9_13__u*tmp347
    d_c9_14__v = d_c9_13__v*tmp347
    d_c9_14__w = d_c9_13__w*tmp347
    d_c9_14__p = d_c9_13__p*tmp347
    d_c9_14__q = d_c9_13__q*tmp347
    d_c9_14__r = d_c9_13__r*tmp347
    d_c9_14__Phi = d_c9_13__Phi*tmp347
    d_c9_14__Theta = d_c9_13__Theta*tmp347
    d_c9_14__Psi = d_c9_13__Psi*tmp347
    d_c9_14__lambda_0 = d_c9_13__lambda_0*tmp347
    d_c9_14__Omega = d_c9_13__Omega*tmp347
    # --- stage: d_c9_15__u, d_c9_15__v, d_c9_15__w, d_c9_15__p, d_c9_15__q, d_c9_15__r, ... (15 entries)
    d_c9_15__u = X_f0*d_c9_14__u
    d_c9_15__v = X_f0*d_c9_14__v
    d_c9_15__w = X_f0*d_c9_14__w
    d_c9_15__p = X_f0*d_c9_14__p
    d_c9_15__q = X_f0*d_c9_14__q
    d_c9_15__r = X_f0*d_c9_14__r
    d_c9_15__Phi = X_f0*d_c9_14__Phi
    d_c9_15__Theta = X_f0*d_c9_14__Theta
    d_c9_15__Psi = X_f0*d_c9_14__Psi
    d_c9_15__lambda_0 = X_f0*d_c9_14__lambda_0
    d_c9_15__Omega = X_f0*d_c9_14__Omega
    d_c9_16__v = 1.0
    d_c9_16__Phi = -d_v_wbF__Phi
    d_c9_16__Theta = -d_v_wbF__Theta
    d_c9_16__Psi = -d_v_wbF__Psi
    # --- stage: d_c9_17__v, d_c9_17__Phi, d_c9_17__Theta, d_c9_17__Psi, d_c9_18__w, d_c9_19__u, ... (13 entries)
    tmp348 = 2.0*c9_16
    d_c9_17__v = d_c9_16__v*tmp348
    d_c9_17__Phi = d_c9_16__Phi*tmp348
    d_c9_17__Theta = d_c9_16__Theta*tmp348
    d_c9_17__Psi = d_c9_16__Psi*tmp348
    d_c9_18__w = -1.0
    d_c9_19__u = c9_5*d_c9_3__u
    d_c9_19__w = c9_5*d_c9_3__w
    d_c9_19__q = c9_5*d_c9_3__q
    d_c9_19__Phi = c9_5*d_c9_3__Phi
    d_c9_19__Theta = c9_5*d_c9_3__Theta
    d_c9_19__Psi = c9_5*d_c9_3__Psi
    d_c9_19__lambda_0 = c9_5*d_c9_3__lambda_0
    d_c9_19__Omega = c9_5*d_c9_3__Omega
    # --- stage: d_c9_20__u, d_c9_20__v, d_c9_20__w, d_c9_20__p, d_c9_20__q, d_c9_20__r, ... (11 entries)
    d_c9_20__u = c9_12*d_c9_19__u + c9_19*d_c9_12__u
    d_c9_20__v = c9_19*d_c9_12__v
    d_c9_20__w = c9_12*d_c9_19__w + c9_19*d_c9_12__w + d_c9_18__w
    d_c9_20__p = c9_19*d_c9_12__p
    d_c9_20__q = c9_12*d_c9_19__q + c9_19*d_c9_12__q
    d_c9_20__r = c9_19*d_c9_12__r
    d_c9_20__Phi = c9_12*d_c9_19__Phi + c9_19*d_c9_12__Phi + d_w_wbF__Phi
    d_c9_20__Theta = c9_12*d_c9_19__Theta + c9_19*d_c9_12__Theta + d_w_wbF__Theta
    d_c9_20__Psi = c9_12*d_c9_19__Psi + c9_19*d_c9_12__Psi + d_w_wbF__Psi
    d_c9_20__lambda_0 = c9_12*d_c9_19__lambda_0 + c9_19*d_c9_12__lambda_0
    d_c9_20__Omega = c9_12*d_c9_19__Omega + c9_19*d_c9_12__Omega
    # --- stage: d_c9_21__u, d_c9_21__v, d_c9_21__w, d_c9_21__p, d_c9_21__q, d_c9_21__r, ... (11 entries)
    d_c9_21__u = -d_c9_20__u
    d_c9_21__v = -d_c9_20__v
    d_c9_21__w = -d_c9_20__w
    d_c9_21__p = -d_c9_20__p
    d_c9_21__q = -d_c9_20__q
    d_c9_21__r = -d_c9_20__r
    d_c9_21__Phi = -d_c9_20__Phi
    d_c9_21__Theta = -d_c9_20__Theta
    d_c9_21__Psi = -d_c9_20__Psi
    d_c9_21__lambda_0 = -d_c9_20__lambda_0
    d_c9_21__Omega = -d_c9_20__Omega
    # --- stage: d_c9_22__u, d_c9_22__v, d_c9_22__w, d_c9_22__p, d_c9_22__q, d_c9_22__r, ... (11 entries)
    tmp349 = 2.0*c9_13
    tmp350 = 2.0*c9_21
    d_c9_22__u = d_c9_13__u*tmp349 + d_c9_21__u*tmp350
    d_c9_22__v = d_c9_13__v*tmp349 + d_c9_21__v*tmp350
    d_c9_22__w = d_c9_13__w*tmp349 + d_c9_21__w*tmp350
    d_c9_22__p = d_c9_13__p*tmp349 + d_c9_21__p*tmp350
    d_c9_22__q = d_c9_13__q*tmp349 + d_c9_21__q*tmp350
    d_c9_22__r = d_c9_13__r*tmp349 + d_c9_21__r*tmp350
    d_c9_22__Phi = d_c9_13__Phi*tmp349 + d_c9_21__Phi*tmp350
    d_c9_22__Theta = d_c9_13__Theta*tmp349 + d_c9_21__Theta*tmp350
    d_c9_22__Psi = d_c9_13__Psi*tmp349 + d_c9_21__Psi*tmp350
    d_c9_22__lambda_0 = d_c9_13__lambda_0*tmp349 + d_c9_21__lambda_0*tmp350
    d_c9_22__Omega = d_c9_13__Omega*tmp349 + d_c9_21__Omega*tmp350
    # --- stage: d_c9_23__u, d_c9_23__v, d_c9_23__w, d_c9_23__p, d_c9_23__q, d_c9_23__r, ... (22 entries)
    tmp351 = math.exp(-c9_22)
    tmp352 = (1.0/2.0 - 1.0/2.0*tmp351)/math.sqrt(c9_22 + tmp351)
    d_c9_23__u = d_c9_22__u
    d_c9_23__v = d_c9_17__v + d_c9_22__v
    d_c9_23__w = d_c9_22__w
    d_c9_23__p = d_c9_22__p
    d_c9_23__q = d_c9_22__q
    d_c9_23__r = d_c9_22__r
    d_c9_23__Phi = d_c9_17__Phi + d_c9_22__Phi
    d_c9_23__Theta = d_c9_17__Theta + d_c9_22__Theta
    d_c9_23__Psi = d_c9_17__Psi + d_c9_22__Psi
    d_c9_23__lambda_0 = d_c9_22__lambda_0
    d_c9_23__Omega = d_c9_22__Omega
    d_c9_24__u = d_c9_22__u*tmp352
    d_c9_24__v = d_c9_22__v*tmp352
    d_c9_24__w = d_c9_22__w*tmp352
    d_c9_24__p = d_c9_22__p*tmp352
    d_c9_24__q = d_c9_22__q*tmp352
    d_c9_24__r = d_c9_22__r*tmp352
    d_c9_24__Phi = d_c9_22__Phi*tmp352
    d_c9_24__Theta = d_c9_22__Theta*tmp352
    d_c9_24__Psi = d_c9_22__Psi*tmp352
    d_c9_24__lambda_0 = d_c9_22__lambda_0*tmp352
    d_c9_24__Omega = d_c9_22__Omega*tmp352
    # --- stage: d_c9_25__u, d_c9_25__v, d_c9_25__w, d_c9_25__p, d_c9_25__q, d_c9_25__r, ... (11 entries)
    d_c9_25__u = 0.76604444311897801*d_c9_24__u
    d_c9_25__v = 0.76604444311897801*d_c9_24__v
    d_c9_25__w = 0.76604444311897801*d_c9_24__w
    d_c9_25__p = 0.76604444311897801*d_c9_24__p
    d_c9_25__q = 0.76604444311897801*d_c9_24__q
    d_c9_25__r = 0.76604444311897801*d_c9_24__r
    d_c9_25__Phi = 0.76604444311897801*d_c9_24__Phi
    d_c9_25__Theta = 0.76604444311897801*d_c9_24__Theta
    d_c9_25__Psi = 0.76604444311897801*d_c9_24__Psi
    d_c9_25__lambda_0 = 0.76604444311897801*d_c9_24__lambda_0
    d_c9_25__Omega = 0.76604444311897801*d_c9_24__Omega
    # --- stage: d_c9_26__u, d_c9_26__v, d_c9_26__w, d_c9_26__p, d_c9_26__q, d_c9_26__r, ... (11 entries)
    tmp353 = (c9_13 > c9_25)
    tmp354 = 1.0/(((c9_21*c9_21) + (((c9_13*c9_13)) if tmp353 else ((c9_25*c9_25)))))
    tmp355 = ((c9_13) if tmp353 else (c9_25))
    tmp356 = c9_21*tmp354
    tmp357 = tmp356*((1.0) if tmp353 else (0.0))
    tmp358 = tmp356*((0.0) if tmp353 else (1.0))
    d_c9_26__u = -d_c9_13__u*tmp357 + d_c9_21__u*tmp354*tmp355 - d_c9_25__u*tmp358
    d_c9_26__v = -d_c9_13__v*tmp357 + d_c9_21__v*tmp354*tmp355 - d_c9_25__v*tmp358
    d_c9_26__w = -d_c9_13__w*tmp357 + d_c9_21__w*tmp354*tmp355 - d_c9_25__w*tmp358
    d_c9_26__p = -d_c9_13__p*tmp357 + d_c9_21__p*tmp354*tmp355 - d_c9_25__p*tmp358
    d_c9_26__q = -d_c9_13__q*tmp357 + d_c9_21__q*tmp354*tmp355 - d_c9_25__q*tmp358
    d_c9_26__r = -d_c9_13__r*tmp357 + d_c9_21__r*tmp354*tmp355 - d_c9_25__r*tmp358
    d_c9_26__Phi = -d_c9_13__Phi*tmp357 + d_c9_21__Phi*tmp354*tmp355 - d_c9_25__Phi*tmp358
    d_c9_26__Theta = -d_c9_13__Theta*tmp357 + d_c9_21__Theta*tmp354*tmp355 - d_c9_25__Theta*tmp358
    d_c9_26__Psi = -d_c9_13__Psi*tmp357 + d_c9_21__Psi*tmp354*tmp355 - d_c9_25__Psi*tmp358
    d_c9_26__lambda_0 = -d_c9_13__lambda_0*tmp357 + d_c9_21__lambda_0*tmp354*tmp355 - d_c9_25__lambda_0*tmp358
    d_c9_26__Omega = -d_c9_13__Omega*tmp357 + d_c9_21__Omega*tmp354*tmp355 - d_c9_25__Omega*tmp358
    # --- stage: d_c9_27__u, d_c9_27__v, d_c9_27__w, d_c9_27__p, d_c9_27__q, d_c9_27__r, ... (33 entries)
    tmp359 = 2.0*c9_26
    tmp360 = 3.0*(c9_26*c9_26)
    tmp361 = 1.0/(c9_24*c9_24)
    d_c9_27__u = d_c9_26__u*tmp359
    d_c9_27__v = d_c9_26__v*tmp359
    d_c9_27__w = d_c9_26__w*tmp359
    d_c9_27__p = d_c9_26__p*tmp359
    d_c9_27__q = d_c9_26__q*tmp359
    d_c9_27__r = d_c9_26__r*tmp359
    d_c9_27__Phi = d_c9_26__Phi*tmp359
    d_c9_27__Theta = d_c9_26__Theta*tmp359
    d_c9_27__Psi = d_c9_26__Psi*tmp359
    d_c9_27__lambda_0 = d_c9_26__lambda_0*tmp359
    d_c9_27__Omega = d_c9_26__Omega*tmp359
    d_c9_28__u = d_c9_26__u*tmp360
    d_c9_28__v = d_c9_26__v*tmp360
    d_c9_28__w = d_c9_26__w*tmp360
    d_c9_28__p = d_c9_26__p*tmp360
    d_c9_28__q = d_c9_26__q*tmp360
    d_c9_28__r = d_c9_26__r*tmp360
    d_c9_28__Phi = d_c9_26__Phi*tmp360
    d_c9_28__Theta = d_c9_26__Theta*tmp360
    d_c9_28__Psi = d_c9_26__Psi*tmp360
    d_c9_28__lambda_0 = d_c9_26__lambda_0*tmp360
    d_c9_28__Omega = d_c9_26__Omega*tmp360
    d_c9_29__u = -d_c9_24__u*tmp361
    d_c9_29__v = -d_c9_24__v*tmp361
    d_c9_29__w = -d_c9_24__w*tmp361
    d_c9_29__p = -d_c9_24__p*tmp361
    d_c9_29__q = -d_c9_24__q*tmp361
    d_c9_29__r = -d_c9_24__r*tmp361
    d_c9_29__Phi = -d_c9_24__Phi*tmp361
    d_c9_29__Theta = -d_c9_24__Theta*tmp361
    d_c9_29__Psi = -d_c9_24__Psi*tmp361
    d_c9_29__lambda_0 = -d_c9_24__lambda_0*tmp361
    d_c9_29__Omega = -d_c9_24__Omega*tmp361
    # --- stage: d_c9_30__u, d_c9_30__v, d_c9_30__w, d_c9_30__p, d_c9_30__q, d_c9_30__r, ... (11 entries)
    d_c9_30__u = c9_13*d_c9_29__u + c9_29*d_c9_13__u
    d_c9_30__v = c9_13*d_c9_29__v + c9_29*d_c9_13__v
    d_c9_30__w = c9_13*d_c9_29__w + c9_29*d_c9_13__w
    d_c9_30__p = c9_13*d_c9_29__p + c9_29*d_c9_13__p
    d_c9_30__q = c9_13*d_c9_29__q + c9_29*d_c9_13__q
    d_c9_30__r = c9_13*d_c9_29__r + c9_29*d_c9_13__r
    d_c9_30__Phi = c9_13*d_c9_29__Phi + c9_29*d_c9_13__Phi
    d_c9_30__Theta = c9_13*d_c9_29__Theta + c9_29*d_c9_13__Theta
    d_c9_30__Psi = c9_13*d_c9_29__Psi + c9_29*d_c9_13__Psi
    d_c9_30__lambda_0 = c9_13*d_c9_29__lambda_0 + c9_29*d_c9_13__lambda_0
    d_c9_30__Omega = c9_13*d_c9_29__Omega + c9_29*d_c9_13__Omega
    # --- stage: d_c9_31__u, d_c9_31__v, d_c9_31__w, d_c9_31__p, d_c9_31__q, d_c9_31__r, ... (22 entries)
    tmp362 = 1.0 - math.exp(-c9_23)
    d_c9_31__u = 5.7587704831436314*d_c9_30__u
    d_c9_31__v = 5.7587704831436314*d_c9_30__v
    d_c9_31__w = 5.7587704831436314*d_c9_30__w
    d_c9_31__p = 5.7587704831436314*d_c9_30__p
    d_c9_31__q = 5.7587704831436314*d_c9_30__q
    d_c9_31__r = 5.7587704831436314*d_c9_30__r
    d_c9_31__Phi = 5.7587704831436314*d_c9_30__Phi
    d_c9_31__Theta = 5.7587704831436314*d_c9_30__Theta
    d_c9_31__Psi = 5.7587704831436314*d_c9_30__Psi
    d_c9_31__lambda_0 = 5.7587704831436314*d_c9_30__lambda_0
    d_c9_31__Omega = 5.7587704831436314*d_c9_30__Omega
    d_c9_32__u = d_c9_23__u*tmp362
    d_c9_32__v = d_c9_23__v*tmp362
    d_c9_32__w = d_c9_23__w*tmp362
    d_c9_32__p = d_c9_23__p*tmp362
    d_c9_32__q = d_c9_23__q*tmp362
    d_c9_32__r = d_c9_23__r*tmp362
    d_c9_32__Phi = d_c9_23__Phi*tmp362
    d_c9_32__Theta = d_c9_23__Theta*tmp362
    d_c9_32__Psi = d_c9_23__Psi*tmp362
    d_c9_32__lambda_0 = d_c9_23__lambda_0*tmp362
    d_c9_32__Omega = d_c9_23__Omega*tmp362
    # --- stage: d_c9_33__u, d_c9_33__v, d_c9_33__w, d_c9_33__p, d_c9_33__q, d_c9_33__r, ... (11 entries)
    tmp363 = c9_17/(c9_32*c9_32)
    tmp364 = 1.0/(c9_32)
    d_c9_33__u = -d_c9_32__u*tmp363
    d_c9_33__v = d_c9_17__v*tmp364 - d_c9_32__v*tmp363
    d_c9_33__w = -d_c9_32__w*tmp363
    d_c9_33__p = -d_c9_32__p*tmp363
    d_c9_33__q = -d_c9_32__q*tmp363
    d_c9_33__r = -d_c9_32__r*tmp363
    d_c9_33__Phi = d_c9_17__Phi*tmp364 - d_c9_32__Phi*tmp363
    d_c9_33__Theta = d_c9_17__Theta*tmp364 - d_c9_32__Theta*tmp363
    d_c9_33__Psi = d_c9_17__Psi*tmp364 - d_c9_32__Psi*tmp363
    d_c9_33__lambda_0 = -d_c9_32__lambda_0*tmp363
    d_c9_33__Omega = -d_c9_32__Omega*tmp363
    # --- stage: d_c9_34__u, d_c9_34__v, d_c9_34__w, d_c9_34__p, d_c9_34__q, d_c9_34__r, ... (11 entries)
    d_c9_34__u = -3.3761185149839424*d_c9_33__u
    d_c9_34__v = -3.3761185149839424*d_c9_33__v
    d_c9_34__w = -3.3761185149839424*d_c9_33__w
    d_c9_34__p = -3.3761185149839424*d_c9_33__p
    d_c9_34__q = -3.3761185149839424*d_c9_33__q
    d_c9_34__r = -3.3761185149839424*d_c9_33__r
    d_c9_34__Phi = -3.3761185149839424*d_c9_33__Phi
    d_c9_34__Theta = -3.3761185149839424*d_c9_33__Theta
    d_c9_34__Psi = -3.3761185149839424*d_c9_33__Psi
    d_c9_34__lambda_0 = -3.3761185149839424*d_c9_33__lambda_0
    d_c9_34__Omega = -3.3761185149839424*d_c9_33__Omega
    # --- stage: d_c9_35__u, d_c9_35__v, d_c9_35__w, d_c9_35__p, d_c9_35__q, d_c9_35__r, ... (12 entries)
    tmp365 = (c9_30 >= 0.93969262078590843)
    tmp366 = (c9_30 <= 0.76604444311897801)
    tmp367 = tmp365 or tmp366
    tmp368 = (c9_31*c9_31*c9_31)
    tmp369 = (c9_33 <= 0.11697777844051097)
    tmp370 = (c9_33 >= 0.41317591116653473)
    tmp371 = (c9_34*c9_34*c9_34)
    tmp372 = (c9_34*c9_34)
    tmp373 = 50.641777724759135*c9_33 + 6.0*tmp372 - 10.923962654520478
    tmp374 = ((1.0) if tmp369 else (0.0) if tmp370 else (tmp371*tmp373))
    tmp375 = tmp374*((0.0) if tmp367 else (-86.38155724715447*tmp368))
    tmp376 = (c9_31*c9_31)
    tmp377 = -86.38155724715447*c9_30 + 6.0*tmp376 + 76.172111917146566
    tmp378 = tmp374*((0.0) if tmp367 else (12.0*(c9_31*c9_31*c9_31*c9_31) + 3.0*tmp376*tmp377))
    tmp379 = tmp369 or tmp370
    tmp380 = ((1.0) if tmp365 else (0.0) if tmp366 else (tmp368*tmp377))
    tmp381 = tmp380*((0.0) if tmp379 else (50.641777724759135*tmp371))
    tmp382 = tmp380*((0.0) if tmp379 else (12.0*(c9_34*c9_34*c9_34*c9_34) + 3.0*tmp372*tmp373))
    d_c9_35__u = d_c9_30__u*tmp375 + d_c9_31__u*tmp378 + d_c9_33__u*tmp381 + d_c9_34__u*tmp382
    d_c9_35__v = d_c9_30__v*tmp375 + d_c9_31__v*tmp378 + d_c9_33__v*tmp381 + d_c9_34__v*tmp382
    d_c9_35__w = d_c9_30__w*tmp375 + d_c9_31__w*tmp378 + d_c9_33__w*tmp381 + d_c9_34__w*tmp382
    d_c9_35__p = d_c9_30__p*tmp375 + d_c9_31__p*tmp378 + d_c9_33__p*tmp381 + d_c9_34__p*tmp382
    d_c9_35__q = d_c9_30__q*tmp375 + d_c9_31__q*tmp378 + d_c9_33__q*tmp381 + d_c9_34__q*tmp382
    d_c9_35__r = d_c9_30__r*tmp375 + d_c9_31__r*tmp378 + d_c9_33__r*tmp381 + d_c9_34__r*tmp382
    d_c9_35__Phi = d_c9_30__Phi*tmp375 + d_c9_31__Phi*tmp378 + d_c9_33__Phi*tmp381 + d_c9_34__Phi*tmp382
    d_c9_35__Theta = d_c9_30__Theta*tmp375 + d_c9_31__Theta*tmp378 + d_c9_33__Theta*tmp381 + d_c9_34__Theta*tmp382
    d_c9_35__Psi = d_c9_30__Psi*tmp375 + d_c9_31__Psi*tmp378 + d_c9_33__Psi*tmp381 + d_c9_34__Psi*tmp382
    d_c9_35__lambda_0 = d_c9_30__lambda_0*tmp375 + d_c9_31__lambda_0*tmp378 + d_c9_33__lambda_0*tmp381 + d_c9_34__lambda_0*tmp382
    d_c9_35__Omega = d_c9_30__Omega*tmp375 + d_c9_31__Omega*tmp378 + d_c9_33__Omega*tmp381 + d_c9_34__Omega*tmp382
    d_c9_38__z_E = c9_36*c9_37*d_rho__z_E
    # --- stage: d_c9_39__u, d_c9_39__v, d_c9_39__w, d_c9_39__p, d_c9_39__q, d_c9_39__r, ... (56 entries)
    tmp383 = c9_38*(1.0 - c9_35)
    tmp384 = X_f0 + X_f1*c9_26 + X_f2*c9_27 + X_f3*c9_28
    tmp385 = -c9_15 + c9_23*tmp384
    tmp386 = c9_38*tmp385
    tmp387 = c9_35*c9_38
    tmp388 = tmp384*tmp387
    tmp389 = c9_23*tmp387
    tmp390 = X_f1*tmp389
    tmp391 = X_f2*tmp389
    tmp392 = X_f3*tmp389
    d_c9_39__u = d_c9_15__u*tmp383 + d_c9_23__u*tmp388 + d_c9_26__u*tmp390 + d_c9_27__u*tmp391 + d_c9_28__u*tmp392 + d_c9_35__u*tmp386
    d_c9_39__v = d_c9_15__v*tmp383 + d_c9_23__v*tmp388 + d_c9_26__v*tmp390 + d_c9_27__v*tmp391 + d_c9_28__v*tmp392 + d_c9_35__v*tmp386
    d_c9_39__w = d_c9_15__w*tmp383 + d_c9_23__w*tmp388 + d_c9_26__w*tmp390 + d_c9_27__w*tmp391 + d_c9_28__w*tmp392 + d_c9_35__w*tmp386
    d_c9_39__p = d_c9_15__p*tmp383 + d_c9_23__p*tmp388 + d_c9_26__p*tmp390 + d_c9_27__p*tmp391 + d_c9_28__p*tmp392 + d_c9_35__p*tmp386
    d_c9_39__q = d_c9_15__q*tmp383 + d_c9_23__q*tmp388 + d_c9_26__q*tmp390 + d_c9_27__q*tmp391 + d_c9_28__q*tmp392 + d_c9_35__q*tmp386
    d_c9_39__r = d_c9_15__r*tmp383 + d_c9_23__r*tmp388 + d_c9_26__r*tmp390 + d_c9_27__r*tmp391 + d_c9_28__r*tmp392 + d_c9_35__r*tmp386
    d_c9_39__Phi = d_c9_15__Phi*tmp383 + d_c9_23__Phi*tmp388 + d_c9_26__Phi*tmp390 + d_c9_27__Phi*tmp391 + d_c9_28__Phi*tmp392 + d_c9_35__Phi*tmp386
    d_c9_39__Theta = d_c9_15__Theta*tmp383 + d_c9_23__Theta*tmp388 + d_c9_26__Theta*tmp390 + d_c9_27__Theta*tmp391 + d_c9_28__Theta*tmp392 + d_c9_35__Theta*tmp386
    d_c9_39__Psi = d_c9_15__Psi*tmp383 + d_c9_23__Psi*tmp388 + d_c9_26__Psi*tmp390 + d_c9_27__Psi*tmp391 + d_c9_28__Psi*tmp392 + d_c9_35__Psi*tmp386
    d_c9_39__z_E = d_c9_38__z_E*(c9_15 + c9_35*tmp385)
    d_c9_39__lambda_0 = d_c9_15__lambda_0*tmp383 + d_c9_23__lambda_0*tmp388 + d_c9_26__lambda_0*tmp390 + d_c9_27__lambda_0*tmp391 + d_c9_28__lambda_0*tmp392 + d_c9_35__lambda_0*tmp386
    d_c9_39__Omega = d_c9_15__Omega*tmp383 + d_c9_23__Omega*tmp388 + d_c9_26__Omega*tmp390 + d_c9_27__Omega*tmp391 + d_c9_28__Omega*tmp392 + d_c9_35__Omega*tmp386
    d_c9_40__u = X_ftp00*d_c9_14__u
    d_c9_40__v = X_ftp00*d_c9_14__v
    d_c9_40__w = X_ftp00*d_c9_14__w
    d_c9_40__p = X_ftp00*d_c9_14__p
    d_c9_40__q = X_ftp00*d_c9_14__q
    d_c9_40__r = X_ftp00*d_c9_14__r
    d_c9_40__Phi = X_ftp00*d_c9_14__Phi
    d_c9_40__Theta = X_ftp00*d_c9_14__Theta
    d_c9_40__Psi = X_ftp00*d_c9_14__Psi
    d_c9_40__lambda_0 = X_ftp00*d_c9_14__lambda_0
    d_c9_40__Omega = X_ftp00*d_c9_14__Omega
    d_c9_44__u = c9_43*d_c9_26__u
    d_c9_44__v = c9_43*d_c9_26__v
    d_c9_44__w = c9_43*d_c9_26__w
    d_c9_44__p = c9_43*d_c9_26__p
    d_c9_44__q = c9_43*d_c9_26__q
    d_c9_44__r = c9_43*d_c9_26__r
    d_c9_44__Phi = c9_43*d_c9_26__Phi
    d_c9_44__Theta = c9_43*d_c9_26__Theta
    d_c9_44__Psi = c9_43*d_c9_26__Psi
    d_c9_44__lambda_0 = c9_43*d_c9_26__lambda_0
    d_c9_44__Omega = c9_43*d_c9_26__Omega
    d_c9_45__u = 0.2679491924311227*d_c9_30__u
    d_c9_45__v = 0.2679491924311227*d_c9_30__v
    d_c9_45__w = 0.2679491924311227*d_c9_30__w
    d_c9_45__p = 0.2679491924311227*d_c9_30__p
    d_c9_45__q = 0.2679491924311227*d_c9_30__q
    d_c9_45__r = 0.2679491924311227*d_c9_30__r
    d_c9_45__Phi = 0.2679491924311227*d_c9_30__Phi
    d_c9_45__Theta = 0.2679491924311227*d_c9_30__Theta
    d_c9_45__Psi = 0.2679491924311227*d_c9_30__Psi
    d_c9_45__lambda_0 = 0.2679491924311227*d_c9_30__lambda_0
    d_c9_45__Omega = 0.2679491924311227*d_c9_30__Omega
    d_c9_46__u = c9_21*d_c9_29__u + c9_29*d_c9_21__u
    d_c9_46__v = c9_21*d_c9_29__v + c9_29*d_c9_21__v
    d_c9_46__w = c9_21*d_c9_29__w + c9_29*d_c9_21__w
    d_c9_46__p = c9_21*d_c9_29__p + c9_29*d_c9_21__p
    d_c9_46__q = c9_21*d_c9_29__q + c9_29*d_c9_21__q
    d_c9_46__r = c9_21*d_c9_29__r + c9_29*d_c9_21__r
    d_c9_46__Phi = c9_21*d_c9_29__Phi + c9_29*d_c9_21__Phi
    d_c9_46__Theta = c9_21*d_c9_29__Theta + c9_29*d_c9_21__Theta
    d_c9_46__Psi = c9_21*d_c9_29__Psi + c9_29*d_c9_21__Psi
    d_c9_46__lambda_0 = c9_21*d_c9_29__lambda_0 + c9_29*d_c9_21__lambda_0
    d_c9_46__Omega = c9_21*d_c9_29__Omega + c9_29*d_c9_21__Omega
    # --- stage: d_c9_47__u, d_c9_47__v, d_c9_47__w, d_c9_47__p, d_c9_47__q, d_c9_47__r, ... (121 entries)
    tmp393 = c9_43*d_c9_26__u
    tmp394 = c9_43*d_c9_26__v
    tmp395 = c9_43*d_c9_26__w
    tmp396 = c9_43*d_c9_26__p
    tmp397 = c9_43*d_c9_26__q
    tmp398 = c9_43*d_c9_26__r
    tmp399 = c9_43*d_c9_26__Phi
    tmp400 = c9_43*d_c9_26__Theta
    tmp401 = c9_43*d_c9_26__Psi
    tmp402 = c9_43*d_c9_26__lambda_0
    tmp403 = c9_43*d_c9_26__Omega
    tmp404 = (1.0/2.0)*c9_16/c9_32**(3.0/2.0)
    tmp405 = 1.0/math.sqrt(c9_32)
    d_c9_47__u = -d_c9_46__u
    d_c9_47__v = -d_c9_46__v
    d_c9_47__w = -d_c9_46__w
    d_c9_47__p = -d_c9_46__p
    d_c9_47__q = -d_c9_46__q
    d_c9_47__r = -d_c9_46__r
    d_c9_47__Phi = -d_c9_46__Phi
    d_c9_47__Theta = -d_c9_46__Theta
    d_c9_47__Psi = -d_c9_46__Psi
    d_c9_47__lambda_0 = -d_c9_46__lambda_0
    d_c9_47__Omega = -d_c9_46__Omega
    d_c9_50__u = tmp393
    d_c9_50__v = tmp394
    d_c9_50__w = tmp395
    d_c9_50__p = tmp396
    d_c9_50__q = tmp397
    d_c9_50__r = tmp398
    d_c9_50__Phi = tmp399
    d_c9_50__Theta = tmp400
    d_c9_50__Psi = tmp401
    d_c9_50__lambda_0 = tmp402
    d_c9_50__Omega = tmp403
    d_c9_51__u = 0.17632698070846498*d_c9_30__u
    d_c9_51__v = 0.17632698070846498*d_c9_30__v
    d_c9_51__w = 0.17632698070846498*d_c9_30__w
    d_c9_51__p = 0.17632698070846498*d_c9_30__p
    d_c9_51__q = 0.17632698070846498*d_c9_30__q
    d_c9_51__r = 0.17632698070846498*d_c9_30__r
    d_c9_51__Phi = 0.17632698070846498*d_c9_30__Phi
    d_c9_51__Theta = 0.17632698070846498*d_c9_30__Theta
    d_c9_51__Psi = 0.17632698070846498*d_c9_30__Psi
    d_c9_51__lambda_0 = 0.17632698070846498*d_c9_30__lambda_0
    d_c9_51__Omega = 0.17632698070846498*d_c9_30__Omega
    d_c9_54__u = tmp393
    d_c9_54__v = tmp394
    d_c9_54__w = tmp395
    d_c9_54__p = tmp396
    d_c9_54__q = tmp397
    d_c9_54__r = tmp398
    d_c9_54__Phi = tmp399
    d_c9_54__Theta = tmp400
    d_c9_54__Psi = tmp401
    d_c9_54__lambda_0 = tmp402
    d_c9_54__Omega = tmp403
    d_c9_55__u = 0.087488663525924007*d_c9_30__u
    d_c9_55__v = 0.087488663525924007*d_c9_30__v
    d_c9_55__w = 0.087488663525924007*d_c9_30__w
    d_c9_55__p = 0.087488663525924007*d_c9_30__p
    d_c9_55__q = 0.087488663525924007*d_c9_30__q
    d_c9_55__r = 0.087488663525924007*d_c9_30__r
    d_c9_55__Phi = 0.087488663525924007*d_c9_30__Phi
    d_c9_55__Theta = 0.087488663525924007*d_c9_30__Theta
    d_c9_55__Psi = 0.087488663525924007*d_c9_30__Psi
    d_c9_55__lambda_0 = 0.087488663525924007*d_c9_30__lambda_0
    d_c9_55__Omega = 0.087488663525924007*d_c9_30__Omega
    d_c9_58__u = tmp393
    d_c9_58__v = tmp394
    d_c9_58__w = tmp395
    d_c9_58__p = tmp396
    d_c9_58__q = tmp397
    d_c9_58__r = tmp398
    d_c9_58__Phi = tmp399
    d_c9_58__Theta = tmp400
    d_c9_58__Psi = tmp401
    d_c9_58__lambda_0 = tmp402
    d_c9_58__Omega = tmp403
    d_c9_60__u = tmp393
    d_c9_60__v = tmp394
    d_c9_60__w = tmp395
    d_c9_60__p = tmp396
    d_c9_60__q = tmp397
    d_c9_60__r = tmp398
    d_c9_60__Phi = tmp399
    d_c9_60__Theta = tmp400
    d_c9_60__Psi = tmp401
    d_c9_60__lambda_0 = tmp402
    d_c9_60__Omega = tmp403
    d_c9_63__u = tmp393
    d_c9_63__v = tmp394
    d_c9_63__w = tmp395
    d_c9_63__p = tmp396
    d_c9_63__q = tmp397
    d_c9_63__r = tmp398
    d_c9_63__Phi = tmp399
    d_c9_63__Theta = tmp400
    d_c9_63__Psi = tmp401
    d_c9_63__lambda_0 = tmp402
    d_c9_63__Omega = tmp403
    d_c9_66__u = tmp393
    d_c9_66__v = tmp394
    d_c9_66__w = tmp395
    d_c9_66__p = tmp396
    d_c9_66__q = tmp397
    d_c9_66__r = tmp398
    d_c9_66__Phi = tmp399
    d_c9_66__Theta = tmp400
    d_c9_66__Psi = tmp401
    d_c9_66__lambda_0 = tmp402
    d_c9_66__Omega = tmp403
    d_c9_69__u = tmp393
    d_c9_69__v = tmp394
    d_c9_69__w = tmp395
    d_c9_69__p = tmp396
    d_c9_69__q = tmp397
    d_c9_69__r = tmp398
    d_c9_69__Phi = tmp399
    d_c9_69__Theta = tmp400
    d_c9_69__Psi = tmp401
    d_c9_69__lambda_0 = tmp402
    d_c9_69__Omega = tmp403
    d_c9_70__u = -d_c9_32__u*tmp404
    d_c9_70__v = d_c9_16__v*tmp405 - d_c9_32__v*tmp404
    d_c9_70__w = -d_c9_32__w*tmp404
    d_c9_70__p = -d_c9_32__p*tmp404
    d_c9_70__q = -d_c9_32__q*tmp404
    d_c9_70__r = -d_c9_32__r*tmp404
    d_c9_70__Phi = d_c9_16__Phi*tmp405 - d_c9_32__Phi*tmp404
    d_c9_70__Theta = d_c9_16__Theta*tmp405 - d_c9_32__Theta*tmp404
    d_c9_70__Psi = d_c9_16__Psi*tmp405 - d_c9_32__Psi*tmp404
    d_c9_70__lambda_0 = -d_c9_32__lambda_0*tmp404
    d_c9_70__Omega = -d_c9_32__Omega*tmp404
    # --- stage: d_c9_71__u, d_c9_71__v, d_c9_71__w, d_c9_71__p, d_c9_71__q, d_c9_71__r, ... (11 entries)
    tmp406 = (c9_70 > 0.64278760968653925) or (c9_70 < -0.64278760968653925)
    tmp407 = ((0.0) if tmp406 else (1.0))/math.sqrt(1.0 - ((0.41317591116653473) if tmp406 else ((c9_70*c9_70))))
    d_c9_71__u = d_c9_70__u*tmp407
    d_c9_71__v = d_c9_70__v*tmp407
    d_c9_71__w = d_c9_70__w*tmp407
    d_c9_71__p = d_c9_70__p*tmp407
    d_c9_71__q = d_c9_70__q*tmp407
    d_c9_71__r = d_c9_70__r*tmp407
    d_c9_71__Phi = d_c9_70__Phi*tmp407
    d_c9_71__Theta = d_c9_70__Theta*tmp407
    d_c9_71__Psi = d_c9_70__Psi*tmp407
    d_c9_71__lambda_0 = d_c9_70__lambda_0*tmp407
    d_c9_71__Omega = d_c9_70__Omega*tmp407
    # --- stage: d_c9_72__u, d_c9_72__v, d_c9_72__w, d_c9_72__p, d_c9_72__q, d_c9_72__r, ... (26 entries)
    tmp408 = 2.0*c9_71
    tmp409 = 3.0*(c9_71*c9_71)
    tmp410 = Y_f90*c9_16*(0.0 if c9_16 == 0 else math.copysign(1, c9_16)) + Y_f90*abs(c9_16)
    d_c9_72__u = d_c9_71__u*tmp408
    d_c9_72__v = d_c9_71__v*tmp408
    d_c9_72__w = d_c9_71__w*tmp408
    d_c9_72__p = d_c9_71__p*tmp408
    d_c9_72__q = d_c9_71__q*tmp408
    d_c9_72__r = d_c9_71__r*tmp408
    d_c9_72__Phi = d_c9_71__Phi*tmp408
    d_c9_72__Theta = d_c9_71__Theta*tmp408
    d_c9_72__Psi = d_c9_71__Psi*tmp408
    d_c9_72__lambda_0 = d_c9_71__lambda_0*tmp408
    d_c9_72__Omega = d_c9_71__Omega*tmp408
    d_c9_73__u = d_c9_71__u*tmp409
    d_c9_73__v = d_c9_71__v*tmp409
    d_c9_73__w = d_c9_71__w*tmp409
    d_c9_73__p = d_c9_71__p*tmp409
    d_c9_73__q = d_c9_71__q*tmp409
    d_c9_73__r = d_c9_71__r*tmp409
    d_c9_73__Phi = d_c9_71__Phi*tmp409
    d_c9_73__Theta = d_c9_71__Theta*tmp409
    d_c9_73__Psi = d_c9_71__Psi*tmp409
    d_c9_73__lambda_0 = d_c9_71__lambda_0*tmp409
    d_c9_73__Omega = d_c9_71__Omega*tmp409
    d_c9_74__v = d_c9_16__v*tmp410
    d_c9_74__Phi = d_c9_16__Phi*tmp410
    d_c9_74__Theta = d_c9_16__Theta*tmp410
    d_c9_74__Psi = d_c9_16__Psi*tmp410
    # --- stage: d_c9_75__v, d_c9_75__Phi, d_c9_75__Theta, d_c9_75__Psi, d_c9_76__u, d_c9_76__v, ... (15 entries)
    d_c9_75__v = -d_c9_74__v
    d_c9_75__Phi = -d_c9_74__Phi
    d_c9_75__Theta = -d_c9_74__Theta
    d_c9_75__Psi = -d_c9_74__Psi
    d_c9_76__u = c9_16*d_c9_13__u
    d_c9_76__v = c9_13*d_c9_16__v + c9_16*d_c9_13__v
    d_c9_76__w = c9_16*d_c9_13__w
    d_c9_76__p = c9_16*d_c9_13__p
    d_c9_76__q = c9_16*d_c9_13__q
    d_c9_76__r = c9_16*d_c9_13__r
    d_c9_76__Phi = c9_13*d_c9_16__Phi + c9_16*d_c9_13__Phi
    d_c9_76__Theta = c9_13*d_c9_16__Theta + c9_16*d_c9_13__Theta
    d_c9_76__Psi = c9_13*d_c9_16__Psi + c9_16*d_c9_13__Psi
    d_c9_76__lambda_0 = c9_16*d_c9_13__lambda_0
    d_c9_76__Omega = c9_16*d_c9_13__Omega
    # --- stage: d_c9_77__u, d_c9_77__v, d_c9_77__w, d_c9_77__p, d_c9_77__q, d_c9_77__r, ... (11 entries)
    d_c9_77__u = Y_f0*d_c9_14__u + Y_f1*d_c9_76__u
    d_c9_77__v = Y_f0*d_c9_14__v + Y_f1*d_c9_76__v + d_c9_75__v
    d_c9_77__w = Y_f0*d_c9_14__w + Y_f1*d_c9_76__w
    d_c9_77__p = Y_f0*d_c9_14__p + Y_f1*d_c9_76__p
    d_c9_77__q = Y_f0*d_c9_14__q + Y_f1*d_c9_76__q
    d_c9_77__r = Y_f0*d_c9_14__r + Y_f1*d_c9_76__r
    d_c9_77__Phi = Y_f0*d_c9_14__Phi + Y_f1*d_c9_76__Phi + d_c9_75__Phi
    d_c9_77__Theta = Y_f0*d_c9_14__Theta + Y_f1*d_c9_76__Theta + d_c9_75__Theta
    d_c9_77__Psi = Y_f0*d_c9_14__Psi + Y_f1*d_c9_76__Psi + d_c9_75__Psi
    d_c9_77__lambda_0 = Y_f0*d_c9_14__lambda_0 + Y_f1*d_c9_76__lambda_0
    d_c9_77__Omega = Y_f0*d_c9_14__Omega + Y_f1*d_c9_76__Omega
    # --- stage: d_c9_78__u, d_c9_78__v, d_c9_78__w, d_c9_78__p, d_c9_78__q, d_c9_78__r, ... (122 entries)
    tmp411 = Y_f0 + Y_f1*c9_71 + Y_f2*c9_72 + Y_f3*c9_73
    tmp412 = c9_23*tmp411 - c9_77
    tmp413 = c9_38*tmp412
    tmp414 = c9_38*(1.0 - c9_35)
    tmp415 = c9_35*c9_38
    tmp416 = tmp411*tmp415
    tmp417 = c9_23*tmp415
    tmp418 = Y_f1*tmp417
    tmp419 = Y_f2*tmp417
    tmp420 = Y_f3*tmp417
    tmp421 = c9_43*d_c9_71__u
    tmp422 = c9_43*d_c9_71__v
    tmp423 = c9_43*d_c9_71__w
    tmp424 = c9_43*d_c9_71__p
    tmp425 = c9_43*d_c9_71__q
    tmp426 = c9_43*d_c9_71__r
    tmp427 = c9_43*d_c9_71__Phi
    tmp428 = c9_43*d_c9_71__Theta
    tmp429 = c9_43*d_c9_71__Psi
    tmp430 = c9_43*d_c9_71__lambda_0
    tmp431 = c9_43*d_c9_71__Omega
    d_c9_78__u = d_c9_23__u*tmp416 + d_c9_35__u*tmp413 + d_c9_71__u*tmp418 + d_c9_72__u*tmp419 + d_c9_73__u*tmp420 + d_c9_77__u*tmp414
    d_c9_78__v = d_c9_23__v*tmp416 + d_c9_35__v*tmp413 + d_c9_71__v*tmp418 + d_c9_72__v*tmp419 + d_c9_73__v*tmp420 + d_c9_77__v*tmp414
    d_c9_78__w = d_c9_23__w*tmp416 + d_c9_35__w*tmp413 + d_c9_71__w*tmp418 + d_c9_72__w*tmp419 + d_c9_73__w*tmp420 + d_c9_77__w*tmp414
    d_c9_78__p = d_c9_23__p*tmp416 + d_c9_35__p*tmp413 + d_c9_71__p*tmp418 + d_c9_72__p*tmp419 + d_c9_73__p*tmp420 + d_c9_77__p*tmp414
    d_c9_78__q = d_c9_23__q*tmp416 + d_c9_35__q*tmp413 + d_c9_71__q*tmp418 + d_c9_72__q*tmp419 + d_c9_73__q*tmp420 + d_c9_77__q*tmp414
    d_c9_78__r = d_c9_23__r*tmp416 + d_c9_35__r*tmp413 + d_c9_71__r*tmp418 + d_c9_72__r*tmp419 + d_c9_73__r*tmp420 + d_c9_77__r*tmp414
    d_c9_78__Phi = d_c9_23__Phi*tmp416 + d_c9_35__Phi*tmp413 + d_c9_71__Phi*tmp418 + d_c9_72__Phi*tmp419 + d_c9_73__Phi*tmp420 + d_c9_77__Phi*tmp414
    d_c9_78__Theta = d_c9_23__Theta*tmp416 + d_c9_35__Theta*tmp413 + d_c9_71__Theta*tmp418 + d_c9_72__Theta*tmp419 + d_c9_73__Theta*tmp420 + d_c9_77__Theta*tmp414
    d_c9_78__Psi = d_c9_23__Psi*tmp416 + d_c9_35__Psi*tmp413 + d_c9_71__Psi*tmp418 + d_c9_72__Psi*tmp419 + d_c9_73__Psi*tmp420 + d_c9_77__Psi*tmp414
    d_c9_78__z_E = d_c9_38__z_E*(c9_35*tmp412 + c9_77)
    d_c9_78__lambda_0 = d_c9_23__lambda_0*tmp416 + d_c9_35__lambda_0*tmp413 + d_c9_71__lambda_0*tmp418 + d_c9_72__lambda_0*tmp419 + d_c9_73__lambda_0*tmp420 + d_c9_77__lambda_0*tmp414
    d_c9_78__Omega = d_c9_23__Omega*tmp416 + d_c9_35__Omega*tmp413 + d_c9_71__Omega*tmp418 + d_c9_72__Omega*tmp419 + d_c9_73__Omega*tmp420 + d_c9_77__Omega*tmp414
    d_c9_79__u = Y_ftp00*d_c9_14__u
    d_c9_79__v = Y_ftp00*d_c9_14__v
    d_c9_79__w = Y_ftp00*d_c9_14__w
    d_c9_79__p = Y_ftp00*d_c9_14__p
    d_c9_79__q = Y_ftp00*d_c9_14__q
    d_c9_79__r = Y_ftp00*d_c9_14__r
    d_c9_79__Phi = Y_ftp00*d_c9_14__Phi
    d_c9_79__Theta = Y_ftp00*d_c9_14__Theta
    d_c9_79__Psi = Y_ftp00*d_c9_14__Psi
    d_c9_79__lambda_0 = Y_ftp00*d_c9_14__lambda_0
    d_c9_79__Omega = Y_ftp00*d_c9_14__Omega
    d_c9_80__u = tmp421
    d_c9_80__v = tmp422
    d_c9_80__w = tmp423
    d_c9_80__p = tmp424
    d_c9_80__q = tmp425
    d_c9_80__r = tmp426
    d_c9_80__Phi = tmp427
    d_c9_80__Theta = tmp428
    d_c9_80__Psi = tmp429
    d_c9_80__lambda_0 = tmp430
    d_c9_80__Omega = tmp431
    d_c9_82__u = tmp421
    d_c9_82__v = tmp422
    d_c9_82__w = tmp423
    d_c9_82__p = tmp424
    d_c9_82__q = tmp425
    d_c9_82__r = tmp426
    d_c9_82__Phi = tmp427
    d_c9_82__Theta = tmp428
    d_c9_82__Psi = tmp429
    d_c9_82__lambda_0 = tmp430
    d_c9_82__Omega = tmp431
    d_c9_84__u = tmp421
    d_c9_84__v = tmp422
    d_c9_84__w = tmp423
    d_c9_84__p = tmp424
    d_c9_84__q = tmp425
    d_c9_84__r = tmp426
    d_c9_84__Phi = tmp427
    d_c9_84__Theta = tmp428
    d_c9_84__Psi = tmp429
    d_c9_84__lambda_0 = tmp430
    d_c9_84__Omega = tmp431
    d_c9_86__u = tmp421
    d_c9_86__v = tmp422
    d_c9_86__w = tmp423
    d_c9_86__p = tmp424
    d_c9_86__q = tmp425
    d_c9_86__r = tmp426
    d_c9_86__Phi = tmp427
    d_c9_86__Theta = tmp428
    d_c9_86__Psi = tmp429
    d_c9_86__lambda_0 = tmp430
    d_c9_86__Omega = tmp431
    d_c9_89__u = tmp421
    d_c9_89__v = tmp422
    d_c9_89__w = tmp423
    d_c9_89__p = tmp424
    d_c9_89__q = tmp425
    d_c9_89__r = tmp426
    d_c9_89__Phi = tmp427
    d_c9_89__Theta = tmp428
    d_c9_89__Psi = tmp429
    d_c9_89__lambda_0 = tmp430
    d_c9_89__Omega = tmp431
    d_c9_91__u = tmp421
    d_c9_91__v = tmp422
    d_c9_91__w = tmp423
    d_c9_91__p = tmp424
    d_c9_91__q = tmp425
    d_c9_91__r = tmp426
    d_c9_91__Phi = tmp427
    d_c9_91__Theta = tmp428
    d_c9_91__Psi = tmp429
    d_c9_91__lambda_0 = tmp430
    d_c9_91__Omega = tmp431
    d_c9_93__u = tmp421
    d_c9_93__v = tmp422
    d_c9_93__w = tmp423
    d_c9_93__p = tmp424
    d_c9_93__q = tmp425
    d_c9_93__r = tmp426
    d_c9_93__Phi = tmp427
    d_c9_93__Theta = tmp428
    d_c9_93__Psi = tmp429
    d_c9_93__lambda_0 = tmp430
    d_c9_93__Omega = tmp431
    d_c9_95__u = tmp421
    d_c9_95__v = tmp422
    d_c9_95__w = tmp423
    d_c9_95__p = tmp424
    d_c9_95__q = tmp425
    d_c9_95__r = tmp426
    d_c9_95__Phi = tmp427
    d_c9_95__Theta = tmp428
    d_c9_95__Psi = tmp429
    d_c9_95__lambda_0 = tmp430
    d_c9_95__Omega = tmp431
    d_c9_97__u = c9_96*d_c9_76__u
    d_c9_97__v = c9_96*d_c9_76__v
    d_c9_97__w = c9_96*d_c9_76__w
    d_c9_97__p = c9_96*d_c9_76__p
    d_c9_97__q = c9_96*d_c9_76__q
    d_c9_97__r = c9_96*d_c9_76__r
    d_c9_97__Phi = c9_96*d_c9_76__Phi
    d_c9_97__Theta = c9_96*d_c9_76__Theta
    d_c9_97__Psi = c9_96*d_c9_76__Psi
    d_c9_97__lambda_0 = c9_96*d_c9_76__lambda_0
    d_c9_97__Omega = c9_96*d_c9_76__Omega
    # --- stage: d_c9_98__u, d_c9_98__v, d_c9_98__w, d_c9_98__p, d_c9_98__q, d_c9_98__r, ... (22 entries)
    tmp432 = -Y_ftm05 - c9_88
    tmp433 = Z_f90*abs(c9_20)
    tmp434 = Z_f90*c9_21*(0.0 if c9_20 == 0 else math.copysign(1, c9_20))
    d_c9_98__u = d_c9_97__u*tmp432
    d_c9_98__v = d_c9_97__v*tmp432
    d_c9_98__w = d_c9_97__w*tmp432
    d_c9_98__p = d_c9_97__p*tmp432
    d_c9_98__q = d_c9_97__q*tmp432
    d_c9_98__r = d_c9_97__r*tmp432
    d_c9_98__Phi = d_c9_97__Phi*tmp432
    d_c9_98__Theta = d_c9_97__Theta*tmp432
    d_c9_98__Psi = d_c9_97__Psi*tmp432
    d_c9_98__lambda_0 = d_c9_97__lambda_0*tmp432
    d_c9_98__Omega = d_c9_97__Omega*tmp432
    d_c9_99__u = d_c9_20__u*tmp434 + d_c9_21__u*tmp433
    d_c9_99__v = d_c9_20__v*tmp434 + d_c9_21__v*tmp433
    d_c9_99__w = d_c9_20__w*tmp434 + d_c9_21__w*tmp433
    d_c9_99__p = d_c9_20__p*tmp434 + d_c9_21__p*tmp433
    d_c9_99__q = d_c9_20__q*tmp434 + d_c9_21__q*tmp433
    d_c9_99__r = d_c9_20__r*tmp434 + d_c9_21__r*tmp433
    d_c9_99__Phi = d_c9_20__Phi*tmp434 + d_c9_21__Phi*tmp433
    d_c9_99__Theta = d_c9_20__Theta*tmp434 + d_c9_21__Theta*tmp433
    d_c9_99__Psi = d_c9_20__Psi*tmp434 + d_c9_21__Psi*tmp433
    d_c9_99__lambda_0 = d_c9_20__lambda_0*tmp434 + d_c9_21__lambda_0*tmp433
    d_c9_99__Omega = d_c9_20__Omega*tmp434 + d_c9_21__Omega*tmp433
    # --- stage: d_c9_100__u, d_c9_100__v, d_c9_100__w, d_c9_100__p, d_c9_100__q, d_c9_100__r, ... (22 entries)
    d_c9_100__u = -d_c9_99__u
    d_c9_100__v = -d_c9_99__v
    d_c9_100__w = -d_c9_99__w
    d_c9_100__p = -d_c9_99__p
    d_c9_100__q = -d_c9_99__q
    d_c9_100__r = -d_c9_99__r
    d_c9_100__Phi = -d_c9_99__Phi
    d_c9_100__Theta = -d_c9_99__Theta
    d_c9_100__Psi = -d_c9_99__Psi
    d_c9_100__lambda_0 = -d_c9_99__lambda_0
    d_c9_100__Omega = -d_c9_99__Omega
    d_c9_101__u = c9_13*d_c9_21__u + c9_21*d_c9_13__u
    d_c9_101__v = c9_13*d_c9_21__v + c9_21*d_c9_13__v
    d_c9_101__w = c9_13*d_c9_21__w + c9_21*d_c9_13__w
    d_c9_101__p = c9_13*d_c9_21__p + c9_21*d_c9_13__p
    d_c9_101__q = c9_13*d_c9_21__q + c9_21*d_c9_13__q
    d_c9_101__r = c9_13*d_c9_21__r + c9_21*d_c9_13__r
    d_c9_101__Phi = c9_13*d_c9_21__Phi + c9_21*d_c9_13__Phi
    d_c9_101__Theta = c9_13*d_c9_21__Theta + c9_21*d_c9_13__Theta
    d_c9_101__Psi = c9_13*d_c9_21__Psi + c9_21*d_c9_13__Psi
    d_c9_101__lambda_0 = c9_13*d_c9_21__lambda_0 + c9_21*d_c9_13__lambda_0
    d_c9_101__Omega = c9_13*d_c9_21__Omega + c9_21*d_c9_13__Omega
    # --- stage: d_c9_102__u, d_c9_102__v, d_c9_102__w, d_c9_102__p, d_c9_102__q, d_c9_102__r, ... (11 entries)
    d_c9_102__u = Z_f0*d_c9_14__u + Z_f1*d_c9_101__u + d_c9_100__u
    d_c9_102__v = Z_f0*d_c9_14__v + Z_f1*d_c9_101__v + d_c9_100__v
    d_c9_102__w = Z_f0*d_c9_14__w + Z_f1*d_c9_101__w + d_c9_100__w
    d_c9_102__p = Z_f0*d_c9_14__p + Z_f1*d_c9_101__p + d_c9_100__p
    d_c9_102__q = Z_f0*d_c9_14__q + Z_f1*d_c9_101__q + d_c9_100__q
    d_c9_102__r = Z_f0*d_c9_14__r + Z_f1*d_c9_101__r + d_c9_100__r
    d_c9_102__Phi = Z_f0*d_c9_14__Phi + Z_f1*d_c9_101__Phi + d_c9_100__Phi
    d_c9_102__Theta = Z_f0*d_c9_14__Theta + Z_f1*d_c9_101__Theta + d_c9_100__Theta
    d_c9_102__Psi = Z_f0*d_c9_14__Psi + Z_f1*d_c9_101__Psi + d_c9_100__Psi
    d_c9_102__lambda_0 = Z_f0*d_c9_14__lambda_0 + Z_f1*d_c9_101__lambda_0 + d_c9_100__lambda_0
    d_c9_102__Omega = Z_f0*d_c9_14__Omega + Z_f1*d_c9_101__Omega + d_c9_100__Omega
    # --- stage: d_c9_103__u, d_c9_103__v, d_c9_103__w, d_c9_103__p, d_c9_103__q, d_c9_103__r, ... (34 entries)
    tmp435 = c9_38*(1.0 - c9_35)
    tmp436 = Z_f0 + Z_f1*c9_26 + Z_f2*c9_27 + Z_f3*c9_28
    tmp437 = -c9_102 + c9_23*tmp436
    tmp438 = c9_38*tmp437
    tmp439 = c9_35*c9_38
    tmp440 = tmp436*tmp439
    tmp441 = c9_23*tmp439
    tmp442 = Z_f1*tmp441
    tmp443 = Z_f2*tmp441
    tmp444 = Z_f3*tmp441
    d_c9_103__u = d_c9_102__u*tmp435 + d_c9_23__u*tmp440 + d_c9_26__u*tmp442 + d_c9_27__u*tmp443 + d_c9_28__u*tmp444 + d_c9_35__u*tmp438
    d_c9_103__v = d_c9_102__v*tmp435 + d_c9_23__v*tmp440 + d_c9_26__v*tmp442 + d_c9_27__v*tmp443 + d_c9_28__v*tmp444 + d_c9_35__v*tmp438
    d_c9_103__w = d_c9_102__w*tmp435 + d_c9_23__w*tmp440 + d_c9_26__w*tmp442 + d_c9_27__w*tmp443 + d_c9_28__w*tmp444 + d_c9_35__w*tmp438
    d_c9_103__p = d_c9_102__p*tmp435 + d_c9_23__p*tmp440 + d_c9_26__p*tmp442 + d_c9_27__p*tmp443 + d_c9_28__p*tmp444 + d_c9_35__p*tmp438
    d_c9_103__q = d_c9_102__q*tmp435 + d_c9_23__q*tmp440 + d_c9_26__q*tmp442 + d_c9_27__q*tmp443 + d_c9_28__q*tmp444 + d_c9_35__q*tmp438
    d_c9_103__r = d_c9_102__r*tmp435 + d_c9_23__r*tmp440 + d_c9_26__r*tmp442 + d_c9_27__r*tmp443 + d_c9_28__r*tmp444 + d_c9_35__r*tmp438
    d_c9_103__Phi = d_c9_102__Phi*tmp435 + d_c9_23__Phi*tmp440 + d_c9_26__Phi*tmp442 + d_c9_27__Phi*tmp443 + d_c9_28__Phi*tmp444 + d_c9_35__Phi*tmp438
    d_c9_103__Theta = d_c9_102__Theta*tmp435 + d_c9_23__Theta*tmp440 + d_c9_26__Theta*tmp442 + d_c9_27__Theta*tmp443 + d_c9_28__Theta*tmp444 + d_c9_35__Theta*tmp438
    d_c9_103__Psi = d_c9_102__Psi*tmp435 + d_c9_23__Psi*tmp440 + d_c9_26__Psi*tmp442 + d_c9_27__Psi*tmp443 + d_c9_28__Psi*tmp444 + d_c9_35__Psi*tmp438
    d_c9_103__z_E = d_c9_38__z_E*(c9_102 + c9_35*tmp437)
    d_c9_103__lambda_0 = d_c9_102__lambda_0*tmp435 + d_c9_23__lambda_0*tmp440 + d_c9_26__lambda_0*tmp442 + d_c9_27__lambda_0*tmp443 + d_c9_28__lambda_0*tmp444 + d_c9_35__lambda_0*tmp438
    d_c9_103__Omega = d_c9_102__Omega*tmp435 + d_c9_23__Omega*tmp440 + d_c9_26__Omega*tmp442 + d_c9_27__Omega*tmp443 + d_c9_28__Omega*tmp444 + d_c9_35__Omega*tmp438
    d_c9_104__u = Z_ftp00*d_c9_14__u
    d_c9_104__v = Z_ftp00*d_c9_14__v
    d_c9_104__w = Z_ftp00*d_c9_14__w
    d_c9_104__p = Z_ftp00*d_c9_14__p
    d_c9_104__q = Z_ftp00*d_c9_14__q
    d_c9_104__r = Z_ftp00*d_c9_14__r
    d_c9_104__Phi = Z_ftp00*d_c9_14__Phi
    d_c9_104__Theta = Z_ftp00*d_c9_14__Theta
    d_c9_104__Psi = Z_ftp00*d_c9_14__Psi
    d_c9_104__lambda_0 = Z_ftp00*d_c9_14__lambda_0
    d_c9_104__Omega = Z_ftp00*d_c9_14__Omega
    d_c9_106__u = c9_96*d_c9_101__u
    d_c9_106__v = c9_96*d_c9_101__v
    d_c9_106__w = c9_96*d_c9_101__w
    d_c9_106__p = c9_96*d_c9_101__p
    d_c9_106__q = c9_96*d_c9_101__q
    d_c9_106__r = c9_96*d_c9_101__r
    d_c9_106__Phi = c9_96*d_c9_101__Phi
    d_c9_106__Theta = c9_96*d_c9_101__Theta
    d_c9_106__Psi = c9_96*d_c9_101__Psi
    d_c9_106__lambda_0 = c9_96*d_c9_101__lambda_0
    d_c9_106__Omega = c9_96*d_c9_101__Omega
    # --- stage: d_c9_107__u, d_c9_107__v, d_c9_107__w, d_c9_107__p, d_c9_107__q, d_c9_107__r, ... (22 entries)
    tmp445 = -Z_ftm05 - c9_105
    d_c9_107__u = d_c9_106__u*tmp445
    d_c9_107__v = d_c9_106__v*tmp445
    d_c9_107__w = d_c9_106__w*tmp445
    d_c9_107__p = d_c9_106__p*tmp445
    d_c9_107__q = d_c9_106__q*tmp445
    d_c9_107__r = d_c9_106__r*tmp445
    d_c9_107__Phi = d_c9_106__Phi*tmp445
    d_c9_107__Theta = d_c9_106__Theta*tmp445
    d_c9_107__Psi = d_c9_106__Psi*tmp445
    d_c9_107__lambda_0 = d_c9_106__lambda_0*tmp445
    d_c9_107__Omega = d_c9_106__Omega*tmp445
    d_c9_108__u = d_c9_99__u*x_fp
    d_c9_108__v = d_c9_99__v*x_fp
    d_c9_108__w = d_c9_99__w*x_fp
    d_c9_108__p = d_c9_99__p*x_fp
    d_c9_108__q = d_c9_99__q*x_fp
    d_c9_108__r = d_c9_99__r*x_fp
    d_c9_108__Phi = d_c9_99__Phi*x_fp
    d_c9_108__Theta = d_c9_99__Theta*x_fp
    d_c9_108__Psi = d_c9_99__Psi*x_fp
    d_c9_108__lambda_0 = d_c9_99__lambda_0*x_fp
    d_c9_108__Omega = d_c9_99__Omega*x_fp
    # --- stage: d_c9_109__u, d_c9_109__v, d_c9_109__w, d_c9_109__p, d_c9_109__q, d_c9_109__r, ... (11 entries)
    d_c9_109__u = M_f0*d_c9_14__u + M_f1*d_c9_101__u + d_c9_108__u
    d_c9_109__v = M_f0*d_c9_14__v + M_f1*d_c9_101__v + d_c9_108__v
    d_c9_109__w = M_f0*d_c9_14__w + M_f1*d_c9_101__w + d_c9_108__w
    d_c9_109__p = M_f0*d_c9_14__p + M_f1*d_c9_101__p + d_c9_108__p
    d_c9_109__q = M_f0*d_c9_14__q + M_f1*d_c9_101__q + d_c9_108__q
    d_c9_109__r = M_f0*d_c9_14__r + M_f1*d_c9_101__r + d_c9_108__r
    d_c9_109__Phi = M_f0*d_c9_14__Phi + M_f1*d_c9_101__Phi + d_c9_108__Phi
    d_c9_109__Theta = M_f0*d_c9_14__Theta + M_f1*d_c9_101__Theta + d_c9_108__Theta
    d_c9_109__Psi = M_f0*d_c9_14__Psi + M_f1*d_c9_101__Psi + d_c9_108__Psi
    d_c9_109__lambda_0 = M_f0*d_c9_14__lambda_0 + M_f1*d_c9_101__lambda_0 + d_c9_108__lambda_0
    d_c9_109__Omega = M_f0*d_c9_14__Omega + M_f1*d_c9_101__Omega + d_c9_108__Omega
    # --- stage: d_c9_110__u, d_c9_110__v, d_c9_110__w, d_c9_110__p, d_c9_110__q, d_c9_110__r, ... (28 entries)
    tmp446 = c9_38*(1.0 - c9_35)
    tmp447 = M_f0 + M_f1*c9_26 + M_f2*c9_27 + M_f3*c9_28
    tmp448 = -c9_109 + c9_23*tmp447
    tmp449 = c9_38*tmp448
    tmp450 = c9_35*c9_38
    tmp451 = tmp447*tmp450
    tmp452 = c9_23*tmp450
    tmp453 = M_f1*tmp452
    tmp454 = M_f2*tmp452
    tmp455 = M_f3*tmp452
    tmp456 = -M_ftm05 - c9_111
    d_c9_110__u = d_c9_109__u*tmp446 + d_c9_23__u*tmp451 + d_c9_26__u*tmp453 + d_c9_27__u*tmp454 + d_c9_28__u*tmp455 + d_c9_35__u*tmp449
    d_c9_110__v = d_c9_109__v*tmp446 + d_c9_23__v*tmp451 + d_c9_26__v*tmp453 + d_c9_27__v*tmp454 + d_c9_28__v*tmp455 + d_c9_35__v*tmp449
    d_c9_110__w = d_c9_109__w*tmp446 + d_c9_23__w*tmp451 + d_c9_26__w*tmp453 + d_c9_27__w*tmp454 + d_c9_28__w*tmp455 + d_c9_35__w*tmp449
    d_c9_110__p = d_c9_109__p*tmp446 + d_c9_23__p*tmp451 + d_c9_26__p*tmp453 + d_c9_27__p*tmp454 + d_c9_28__p*tmp455 + d_c9_35__p*tmp449
    d_c9_110__q = d_c9_109__q*tmp446 + d_c9_23__q*tmp451 + d_c9_26__q*tmp453 + d_c9_27__q*tmp454 + d_c9_28__q*tmp455 + d_c9_35__q*tmp449
    d_c9_110__r = d_c9_109__r*tmp446 + d_c9_23__r*tmp451 + d_c9_26__r*tmp453 + d_c9_27__r*tmp454 + d_c9_28__r*tmp455 + d_c9_35__r*tmp449
    d_c9_110__Phi = d_c9_109__Phi*tmp446 + d_c9_23__Phi*tmp451 + d_c9_26__Phi*tmp453 + d_c9_27__Phi*tmp454 + d_c9_28__Phi*tmp455 + d_c9_35__Phi*tmp449
    d_c9_110__Theta = d_c9_109__Theta*tmp446 + d_c9_23__Theta*tmp451 + d_c9_26__Theta*tmp453 + d_c9_27__Theta*tmp454 + d_c9_28__Theta*tmp455 + d_c9_35__Theta*tmp449
    d_c9_110__Psi = d_c9_109__Psi*tmp446 + d_c9_23__Psi*tmp451 + d_c9_26__Psi*tmp453 + d_c9_27__Psi*tmp454 + d_c9_28__Psi*tmp455 + d_c9_35__Psi*tmp449
    d_c9_110__z_E = d_c9_38__z_E*(c9_109 + c9_35*tmp448)
    d_c9_110__lambda_0 = d_c9_109__lambda_0*tmp446 + d_c9_23__lambda_0*tmp451 + d_c9_26__lambda_0*tmp453 + d_c9_27__lambda_0*tmp454 + d_c9_28__lambda_0*tmp455 + d_c9_35__lambda_0*tmp449
    d_c9_110__Omega = d_c9_109__Omega*tmp446 + d_c9_23__Omega*tmp451 + d_c9_26__Omega*tmp453 + d_c9_27__Omega*tmp454 + d_c9_28__Omega*tmp455 + d_c9_35__Omega*tmp449
    d_c9_112__u = M_ftp00*d_c9_14__u + d_c9_106__u*tmp456 + d_c9_108__u
    d_c9_112__v = M_ftp00*d_c9_14__v + d_c9_106__v*tmp456 + d_c9_108__v
    d_c9_112__w = M_ftp00*d_c9_14__w + d_c9_106__w*tmp456 + d_c9_108__w
    d_c9_112__p = M_ftp00*d_c9_14__p + d_c9_106__p*tmp456 + d_c9_108__p
    d_c9_112__q = M_ftp00*d_c9_14__q + d_c9_106__q*tmp456 + d_c9_108__q
    d_c9_112__r = M_ftp00*d_c9_14__r + d_c9_106__r*tmp456 + d_c9_108__r
    d_c9_112__Phi = M_ftp00*d_c9_14__Phi + d_c9_106__Phi*tmp456 + d_c9_108__Phi
    d_c9_112__Theta = M_ftp00*d_c9_14__Theta + d_c9_106__Theta*tmp456 + d_c9_108__Theta
    d_c9_112__Psi = M_ftp00*d_c9_14__Psi + d_c9_106__Psi*tmp456 + d_c9_108__Psi
    d_c9_112__lambda_0 = M_ftp00*d_c9_14__lambda_0 + d_c9_106__lambda_0*tmp456 + d_c9_108__lambda_0
    d_c9_112__Omega = M_ftp00*d_c9_14__Omega + d_c9_106__Omega*tmp456 + d_c9_108__Omega
    d_c9_113__v = -d_c9_74__v*x_fs
    d_c9_113__Phi = -d_c9_74__Phi*x_fs
    d_c9_113__Theta = -d_c9_74__Theta*x_fs
    d_c9_113__Psi = -d_c9_74__Psi*x_fs
    d_c9_114__u = N_f0*d_c9_14__u + N_f1*d_c9_76__u
    # --- stage: d_c9_114__v, d_c9_114__w, d_c9_114__p, d_c9_114__q, d_c9_114__r, d_c9_114__Phi, ... (11 entries)
    tmp457 = N_f0 + N_f1*c9_71 + N_f2*c9_72 + N_f3*c9_73
    tmp458 = c9_35*c9_38
    tmp459 = c9_23*tmp458
    d_c9_114__v = N_f0*d_c9_14__v + N_f1*d_c9_76__v + d_c9_113__v
    d_c9_114__w = N_f0*d_c9_14__w + N_f1*d_c9_76__w
    d_c9_114__p = N_f0*d_c9_14__p + N_f1*d_c9_76__p
    d_c9_114__q = N_f0*d_c9_14__q + N_f1*d_c9_76__q
    d_c9_114__r = N_f0*d_c9_14__r + N_f1*d_c9_76__r
    d_c9_114__Phi = N_f0*d_c9_14__Phi + N_f1*d_c9_76__Phi + d_c9_113__Phi
    d_c9_114__Theta = N_f0*d_c9_14__Theta + N_f1*d_c9_76__Theta + d_c9_113__Theta
    d_c9_114__Psi = N_f0*d_c9_14__Psi + N_f1*d_c9_76__Psi + d_c9_113__Psi
    d_c9_114__lambda_0 = N_f0*d_c9_14__lambda_0 + N_f1*d_c9_76__lambda_0
    d_c9_114__Omega = N_f0*d_c9_14__Omega + N_f1*d_c9_76__Omega
    d_c9_115__u = N_f1*d_c9_71__u*tmp459 + N_f2*d_c9_72__u*tmp459 + N_f3*d_c9_73__u*tmp459 + c9_38*d_c9_114__u*(1.0 - c9_35) + c9_38*d_c9_35__u*(-c9_114 + c9_23*tmp457) + d_c9_23__u*tmp457*tmp458
    # --- stage: d_c9_115__v, d_c9_115__w, d_c9_115__p, d_c9_115__q, d_c9_115__r, d_c9_115__Phi, ... (33 entries)
    tmp460 = c9_38*(1.0 - c9_35)
    tmp461 = N_f0 + N_f1*c9_71 + N_f2*c9_72 + N_f3*c9_73
    tmp462 = -c9_114 + c9_23*tmp461
    tmp463 = c9_38*tmp462
    tmp464 = c9_35*c9_38
    tmp465 = tmp461*tmp464
    tmp466 = c9_23*tmp464
    tmp467 = N_f1*tmp466
    tmp468 = N_f2*tmp466
    tmp469 = N_f3*tmp466
    tmp470 = -N_ftm05 - c9_116
    tmp471 = c9_0*c9_118
    tmp472 = c9_119*c9_5
    tmp473 = c9_120*c9_8 + c9_9*(tmp471 + tmp472)
    tmp474 = (c9_120*c9_120)
    tmp475 = c9_10*tmp474 + (tmp473*tmp473)
    tmp476 = k_tp/((c9_11 + (tmp475*tmp475*tmp475*tmp475))*(c9_11 + (tmp475*tmp475*tmp475*tmp475)))
    tmp477 = (tmp475*tmp475*tmp475)*tmp476
    tmp478 = 4.0*tmp477
    tmp479 = tmp473*tmp478*(2.0*tmp471 + 2.0*tmp472)
    tmp480 = 8.0*c9_120*tmp473*tmp477
    tmp481 = tmp474*tmp478
    d_c9_115__v = d_c9_114__v*tmp460 + d_c9_23__v*tmp465 + d_c9_35__v*tmp463 + d_c9_71__v*tmp467 + d_c9_72__v*tmp468 + d_c9_73__v*tmp469
    d_c9_115__w = d_c9_114__w*tmp460 + d_c9_23__w*tmp465 + d_c9_35__w*tmp463 + d_c9_71__w*tmp467 + d_c9_72__w*tmp468 + d_c9_73__w*tmp469
    d_c9_115__p = d_c9_114__p*tmp460 + d_c9_23__p*tmp465 + d_c9_35__p*tmp463 + d_c9_71__p*tmp467 + d_c9_72__p*tmp468 + d_c9_73__p*tmp469
    d_c9_115__q = d_c9_114__q*tmp460 + d_c9_23__q*tmp465 + d_c9_35__q*tmp463 + d_c9_71__q*tmp467 + d_c9_72__q*tmp468 + d_c9_73__q*tmp469
    d_c9_115__r = d_c9_114__r*tmp460 + d_c9_23__r*tmp465 + d_c9_35__r*tmp463 + d_c9_71__r*tmp467 + d_c9_72__r*tmp468 + d_c9_73__r*tmp469
    d_c9_115__Phi = d_c9_114__Phi*tmp460 + d_c9_23__Phi*tmp465 + d_c9_35__Phi*tmp463 + d_c9_71__Phi*tmp467 + d_c9_72__Phi*tmp468 + d_c9_73__Phi*tmp469
    d_c9_115__Theta = d_c9_114__Theta*tmp460 + d_c9_23__Theta*tmp465 + d_c9_35__Theta*tmp463 + d_c9_71__Theta*tmp467 + d_c9_72__Theta*tmp468 + d_c9_73__Theta*tmp469
    d_c9_115__Psi = d_c9_114__Psi*tmp460 + d_c9_23__Psi*tmp465 + d_c9_35__Psi*tmp463 + d_c9_71__Psi*tmp467 + d_c9_72__Psi*tmp468 + d_c9_73__Psi*tmp469
    d_c9_115__z_E = d_c9_38__z_E*(c9_114 + c9_35*tmp462)
    d_c9_115__lambda_0 = d_c9_114__lambda_0*tmp460 + d_c9_23__lambda_0*tmp465 + d_c9_35__lambda_0*tmp463 + d_c9_71__lambda_0*tmp467 + d_c9_72__lambda_0*tmp468 + d_c9_73__lambda_0*tmp469
    d_c9_115__Omega = d_c9_114__Omega*tmp460 + d_c9_23__Omega*tmp465 + d_c9_35__Omega*tmp463 + d_c9_71__Omega*tmp467 + d_c9_72__Omega*tmp468 + d_c9_73__Omega*tmp469
    d_c9_117__u = N_ftp00*d_c9_14__u + d_c9_97__u*tmp470
    d_c9_117__v = N_ftp00*d_c9_14__v + d_c9_113__v + d_c9_97__v*tmp470
    d_c9_117__w = N_ftp00*d_c9_14__w + d_c9_97__w*tmp470
    d_c9_117__p = N_ftp00*d_c9_14__p + d_c9_97__p*tmp470
    d_c9_117__q = N_ftp00*d_c9_14__q + d_c9_97__q*tmp470
    d_c9_117__r = N_ftp00*d_c9_14__r + d_c9_97__r*tmp470
    d_c9_117__Phi = N_ftp00*d_c9_14__Phi + d_c9_113__Phi + d_c9_97__Phi*tmp470
    d_c9_117__Theta = N_ftp00*d_c9_14__Theta + d_c9_113__Theta + d_c9_97__Theta*tmp470
    d_c9_117__Psi = N_ftp00*d_c9_14__Psi + d_c9_113__Psi + d_c9_97__Psi*tmp470
    d_c9_117__lambda_0 = N_ftp00*d_c9_14__lambda_0 + d_c9_97__lambda_0*tmp470
    d_c9_117__Omega = N_ftp00*d_c9_14__Omega + d_c9_97__Omega*tmp470
    d_c9_121__u = -d_c9_11__u*tmp476 - d_c9_8__u*tmp480 - d_c9_9__u*tmp479
    d_c9_121__v = -d_c9_10__v*tmp481
    d_c9_121__w = -d_c9_11__w*tmp476 - d_c9_8__w*tmp480 - d_c9_9__w*tmp479
    d_c9_121__p = -d_c9_10__p*tmp481
    d_c9_121__q = -d_c9_11__q*tmp476 - d_c9_8__q*tmp480 - d_c9_9__q*tmp479
    d_c9_121__r = -d_c9_10__r*tmp481
    d_c9_121__Phi = -d_c9_10__Phi*tmp481 - d_c9_11__Phi*tmp476 - d_c9_8__Phi*tmp480 - d_c9_9__Phi*tmp479
    d_c9_121__Theta = -d_c9_10__Theta*tmp481 - d_c9_11__Theta*tmp476 - d_c9_8__Theta*tmp480 - d_c9_9__Theta*tmp479
    d_c9_121__Psi = -d_c9_10__Psi*tmp481 - d_c9_11__Psi*tmp476 - d_c9_8__Psi*tmp480 - d_c9_9__Psi*tmp479
    d_c9_121__lambda_0 = -d_c9_11__lambda_0*tmp476 - d_c9_9__lambda_0*tmp479
    d_c9_121__Omega = -d_c9_10__Omega*tmp481 - d_c9_11__Omega*tmp476 - d_c9_8__Omega*tmp480 - d_c9_9__Omega*tmp479
    # --- stage: d_c9_122__u, d_c9_122__v, d_c9_122__w, d_c9_122__p, d_c9_122__q, d_c9_122__r, ... (22 entries)
    d_c9_122__u = c9_121*d_c9_4__u + c9_4*d_c9_121__u + 1.0
    d_c9_122__v = c9_4*d_c9_121__v
    d_c9_122__w = c9_121*d_c9_4__w + c9_4*d_c9_121__w
    d_c9_122__p = c9_4*d_c9_121__p
    d_c9_122__q = c9_121*d_c9_4__q + c9_4*d_c9_121__q - h_tp
    d_c9_122__r = c9_4*d_c9_121__r
    d_c9_122__Phi = c9_121*d_c9_4__Phi + c9_4*d_c9_121__Phi
    d_c9_122__Theta = c9_121*d_c9_4__Theta + c9_4*d_c9_121__Theta - d_u_wbE__Theta
    d_c9_122__Psi = c9_121*d_c9_4__Psi + c9_4*d_c9_121__Psi - d_u_wbE__Psi
    d_c9_122__lambda_0 = c9_121*d_c9_4__lambda_0 + c9_4*d_c9_121__lambda_0
    d_c9_122__Omega = c9_121*d_c9_4__Omega + c9_4*d_c9_121__Omega
    d_c9_123__u = -c9_121*d_c9_19__u - c9_19*d_c9_121__u
    d_c9_123__v = -c9_19*d_c9_121__v
    d_c9_123__w = -c9_121*d_c9_19__w - c9_19*d_c9_121__w - d_c9_18__w
    d_c9_123__p = -c9_19*d_c9_121__p
    d_c9_123__q = -c9_121*d_c9_19__q - c9_19*d_c9_121__q + l_tp
    d_c9_123__r = -c9_19*d_c9_121__r
    d_c9_123__Phi = -c9_121*d_c9_19__Phi - c9_19*d_c9_121__Phi - d_w_wbE__Phi
    d_c9_123__Theta = -c9_121*d_c9_19__Theta - c9_19*d_c9_121__Theta - d_w_wbE__Theta
    d_c9_123__Psi = -c9_121*d_c9_19__Psi - c9_19*d_c9_121__Psi - d_w_wbE__Psi
    d_c9_123__lambda_0 = -c9_121*d_c9_19__lambda_0 - c9_19*d_c9_121__lambda_0
    d_c9_123__Omega = -c9_121*d_c9_19__Omega - c9_19*d_c9_121__Omega
    # --- stage: d_c9_126__u, d_c9_126__v, d_c9_126__w, d_c9_126__p, d_c9_126__q, d_c9_126__r, ... (22 entries)
    d_c9_126__u = c9_124*d_c9_122__u + c9_125*d_c9_123__u
    d_c9_126__v = c9_124*d_c9_122__v + c9_125*d_c9_123__v
    d_c9_126__w = c9_124*d_c9_122__w + c9_125*d_c9_123__w
    d_c9_126__p = c9_124*d_c9_122__p + c9_125*d_c9_123__p
    d_c9_126__q = c9_124*d_c9_122__q + c9_125*d_c9_123__q
    d_c9_126__r = c9_124*d_c9_122__r + c9_125*d_c9_123__r
    d_c9_126__Phi = c9_124*d_c9_122__Phi + c9_125*d_c9_123__Phi
    d_c9_126__Theta = c9_124*d_c9_122__Theta + c9_125*d_c9_123__Theta
    d_c9_126__Psi = c9_124*d_c9_122__Psi + c9_125*d_c9_123__Psi
    d_c9_126__lambda_0 = c9_124*d_c9_122__lambda_0 + c9_125*d_c9_123__lambda_0
    d_c9_126__Omega = c9_124*d_c9_122__Omega + c9_125*d_c9_123__Omega
    d_c9_127__u = -c9_124*d_c9_123__u + c9_125*d_c9_122__u
    d_c9_127__v = -c9_124*d_c9_123__v + c9_125*d_c9_122__v
    d_c9_127__w = -c9_124*d_c9_123__w + c9_125*d_c9_122__w
    d_c9_127__p = -c9_124*d_c9_123__p + c9_125*d_c9_122__p
    d_c9_127__q = -c9_124*d_c9_123__q + c9_125*d_c9_122__q
    d_c9_127__r = -c9_124*d_c9_123__r + c9_125*d_c9_122__r
    d_c9_127__Phi = -c9_124*d_c9_123__Phi + c9_125*d_c9_122__Phi
    d_c9_127__Theta = -c9_124*d_c9_123__Theta + c9_125*d_c9_122__Theta
    d_c9_127__Psi = -c9_124*d_c9_123__Psi + c9_125*d_c9_122__Psi
    d_c9_127__lambda_0 = -c9_124*d_c9_123__lambda_0 + c9_125*d_c9_122__lambda_0
    d_c9_127__Omega = -c9_124*d_c9_123__Omega + c9_125*d_c9_122__Omega
    # --- stage: d_c9_128__u, d_c9_128__v, d_c9_128__w, d_c9_128__p, d_c9_128__q, d_c9_128__r, ... (11 entries)
    tmp482 = 2.0*c9_126
    tmp483 = 2.0*c9_127
    d_c9_128__u = d_c9_126__u*tmp482 + d_c9_127__u*tmp483
    d_c9_128__v = d_c9_126__v*tmp482 + d_c9_127__v*tmp483
    d_c9_128__w = d_c9_126__w*tmp482 + d_c9_127__w*tmp483
    d_c9_128__p = d_c9_126__p*tmp482 + d_c9_127__p*tmp483
    d_c9_128__q = d_c9_126__q*tmp482 + d_c9_127__q*tmp483
    d_c9_128__r = d_c9_126__r*tmp482 + d_c9_127__r*tmp483
    d_c9_128__Phi = d_c9_126__Phi*tmp482 + d_c9_127__Phi*tmp483
    d_c9_128__Theta = d_c9_126__Theta*tmp482 + d_c9_127__Theta*tmp483
    d_c9_128__Psi = d_c9_126__Psi*tmp482 + d_c9_127__Psi*tmp483
    d_c9_128__lambda_0 = d_c9_126__lambda_0*tmp482 + d_c9_127__lambda_0*tmp483
    d_c9_128__Omega = d_c9_126__Omega*tmp482 + d_c9_127__Omega*tmp483
    # --- stage: d_c9_129__u, d_c9_129__v, d_c9_129__w, d_c9_129__p, d_c9_129__q, d_c9_129__r, ... (11 entries)
    tmp484 = math.exp(-c9_128)
    tmp485 = (1.0/2.0 - 1.0/2.0*tmp484)/math.sqrt(c9_128 + tmp484)
    d_c9_129__u = d_c9_128__u*tmp485
    d_c9_129__v = d_c9_128__v*tmp485
    d_c9_129__w = d_c9_128__w*tmp485
    d_c9_129__p = d_c9_128__p*tmp485
    d_c9_129__q = d_c9_128__q*tmp485
    d_c9_129__r = d_c9_128__r*tmp485
    d_c9_129__Phi = d_c9_128__Phi*tmp485
    d_c9_129__Theta = d_c9_128__Theta*tmp485
    d_c9_129__Psi = d_c9_128__Psi*tmp485
    d_c9_129__lambda_0 = d_c9_128__lambda_0*tmp485
    d_c9_129__Omega = d_c9_128__Omega*tmp485
    # --- stage: d_c9_130__u, d_c9_130__v, d_c9_130__w, d_c9_130__p, d_c9_130__q, d_c9_130__r, ... (11 entries)
    d_c9_130__u = 0.76604444311897801*d_c9_129__u
    d_c9_130__v = 0.76604444311897801*d_c9_129__v
    d_c9_130__w = 0.76604444311897801*d_c9_129__w
    d_c9_130__p = 0.76604444311897801*d_c9_129__p
    d_c9_130__q = 0.76604444311897801*d_c9_129__q
    d_c9_130__r = 0.76604444311897801*d_c9_129__r
    d_c9_130__Phi = 0.76604444311897801*d_c9_129__Phi
    d_c9_130__Theta = 0.76604444311897801*d_c9_129__Theta
    d_c9_130__Psi = 0.76604444311897801*d_c9_129__Psi
    d_c9_130__lambda_0 = 0.76604444311897801*d_c9_129__lambda_0
    d_c9_130__Omega = 0.76604444311897801*d_c9_129__Omega
    # --- stage: d_c9_131__u, d_c9_131__v, d_c9_131__w, d_c9_131__p, d_c9_131__q, d_c9_131__r, ... (22 entries)
    tmp486 = (c9_127 > c9_130)
    tmp487 = 1.0/(((c9_126*c9_126) + (((c9_127*c9_127)) if tmp486 else ((c9_130*c9_130)))))
    tmp488 = ((c9_127) if tmp486 else (c9_130))
    tmp489 = c9_126*tmp487
    tmp490 = tmp489*((1.0) if tmp486 else (0.0))
    tmp491 = tmp489*((0.0) if tmp486 else (1.0))
    tmp492 = 1.0/(c9_129*c9_129)
    d_c9_131__u = d_c9_126__u*tmp487*tmp488 - d_c9_127__u*tmp490 - d_c9_130__u*tmp491
    d_c9_131__v = d_c9_126__v*tmp487*tmp488 - d_c9_127__v*tmp490 - d_c9_130__v*tmp491
    d_c9_131__w = d_c9_126__w*tmp487*tmp488 - d_c9_127__w*tmp490 - d_c9_130__w*tmp491
    d_c9_131__p = d_c9_126__p*tmp487*tmp488 - d_c9_127__p*tmp490 - d_c9_130__p*tmp491
    d_c9_131__q = d_c9_126__q*tmp487*tmp488 - d_c9_127__q*tmp490 - d_c9_130__q*tmp491
    d_c9_131__r = d_c9_126__r*tmp487*tmp488 - d_c9_127__r*tmp490 - d_c9_130__r*tmp491
    d_c9_131__Phi = d_c9_126__Phi*tmp487*tmp488 - d_c9_127__Phi*tmp490 - d_c9_130__Phi*tmp491
    d_c9_131__Theta = d_c9_126__Theta*tmp487*tmp488 - d_c9_127__Theta*tmp490 - d_c9_130__Theta*tmp491
    d_c9_131__Psi = d_c9_126__Psi*tmp487*tmp488 - d_c9_127__Psi*tmp490 - d_c9_130__Psi*tmp491
    d_c9_131__lambda_0 = d_c9_126__lambda_0*tmp487*tmp488 - d_c9_127__lambda_0*tmp490 - d_c9_130__lambda_0*tmp491
    d_c9_131__Omega = d_c9_126__Omega*tmp487*tmp488 - d_c9_127__Omega*tmp490 - d_c9_130__Omega*tmp491
    d_c9_132__u = -d_c9_129__u*tmp492
    d_c9_132__v = -d_c9_129__v*tmp492
    d_c9_132__w = -d_c9_129__w*tmp492
    d_c9_132__p = -d_c9_129__p*tmp492
    d_c9_132__q = -d_c9_129__q*tmp492
    d_c9_132__r = -d_c9_129__r*tmp492
    d_c9_132__Phi = -d_c9_129__Phi*tmp492
    d_c9_132__Theta = -d_c9_129__Theta*tmp492
    d_c9_132__Psi = -d_c9_129__Psi*tmp492
    d_c9_132__lambda_0 = -d_c9_129__lambda_0*tmp492
    d_c9_132__Omega = -d_c9_129__Omega*tmp492
    # --- stage: d_c9_133__u, d_c9_133__v, d_c9_133__w, d_c9_133__p, d_c9_133__q, d_c9_133__r, ... (22 entries)
    tmp493 = C_Ntp*c9_126
    tmp494 = C_Ntp*c9_132
    d_c9_133__u = d_c9_126__u*tmp494 + d_c9_132__u*tmp493
    d_c9_133__v = d_c9_126__v*tmp494 + d_c9_132__v*tmp493
    d_c9_133__w = d_c9_126__w*tmp494 + d_c9_132__w*tmp493
    d_c9_133__p = d_c9_126__p*tmp494 + d_c9_132__p*tmp493
    d_c9_133__q = d_c9_126__q*tmp494 + d_c9_132__q*tmp493
    d_c9_133__r = d_c9_126__r*tmp494 + d_c9_132__r*tmp493
    d_c9_133__Phi = d_c9_126__Phi*tmp494 + d_c9_132__Phi*tmp493
    d_c9_133__Theta = d_c9_126__Theta*tmp494 + d_c9_132__Theta*tmp493
    d_c9_133__Psi = d_c9_126__Psi*tmp494 + d_c9_132__Psi*tmp493
    d_c9_133__lambda_0 = d_c9_126__lambda_0*tmp494 + d_c9_132__lambda_0*tmp493
    d_c9_133__Omega = d_c9_126__Omega*tmp494 + d_c9_132__Omega*tmp493
    d_c9_134__u = c9_127*d_c9_132__u + c9_132*d_c9_127__u
    d_c9_134__v = c9_127*d_c9_132__v + c9_132*d_c9_127__v
    d_c9_134__w = c9_127*d_c9_132__w + c9_132*d_c9_127__w
    d_c9_134__p = c9_127*d_c9_132__p + c9_132*d_c9_127__p
    d_c9_134__q = c9_127*d_c9_132__q + c9_132*d_c9_127__q
    d_c9_134__r = c9_127*d_c9_132__r + c9_132*d_c9_127__r
    d_c9_134__Phi = c9_127*d_c9_132__Phi + c9_132*d_c9_127__Phi
    d_c9_134__Theta = c9_127*d_c9_132__Theta + c9_132*d_c9_127__Theta
    d_c9_134__Psi = c9_127*d_c9_132__Psi + c9_132*d_c9_127__Psi
    d_c9_134__lambda_0 = c9_127*d_c9_132__lambda_0 + c9_132*d_c9_127__lambda_0
    d_c9_134__Omega = c9_127*d_c9_132__Omega + c9_132*d_c9_127__Omega
    # --- stage: d_c9_135__u, d_c9_135__v, d_c9_135__w, d_c9_135__p, d_c9_135__q, d_c9_135__r, ... (12 entries)
    d_c9_135__u = 5.7587704831436314*d_c9_134__u
    d_c9_135__v = 5.7587704831436314*d_c9_134__v
    d_c9_135__w = 5.7587704831436314*d_c9_134__w
    d_c9_135__p = 5.7587704831436314*d_c9_134__p
    d_c9_135__q = 5.7587704831436314*d_c9_134__q
    d_c9_135__r = 5.7587704831436314*d_c9_134__r
    d_c9_135__Phi = 5.7587704831436314*d_c9_134__Phi
    d_c9_135__Theta = 5.7587704831436314*d_c9_134__Theta
    d_c9_135__Psi = 5.7587704831436314*d_c9_134__Psi
    d_c9_135__lambda_0 = 5.7587704831436314*d_c9_134__lambda_0
    d_c9_135__Omega = 5.7587704831436314*d_c9_134__Omega
    d_c9_136__z_E = (1.0/2.0)*d_rho__z_E
    # --- stage: d_c9_137__u, d_c9_137__v, d_c9_137__w, d_c9_137__p, d_c9_137__q, d_c9_137__r, ... (22 entries)
    tmp495 = (c9_134 >= 0.93969262078590843)
    tmp496 = (c9_134 <= 0.76604444311897801)
    tmp497 = (c9_135*c9_135*c9_135)
    tmp498 = (c9_135*c9_135)
    tmp499 = -86.38155724715447*c9_134 + 6.0*tmp498 + 76.172111917146566
    tmp500 = ((1.0) if tmp495 else (0.0) if tmp496 else (tmp497*tmp499))
    tmp501 = S_tp*((c9_122*c9_122) + (c9_123*c9_123))
    tmp502 = c9_136*tmp501
    tmp503 = tmp502*(1.0 - tmp500)
    tmp504 = a_tp*((c9_131*c9_131*c9_131)*c_tp3 + c9_131) - c9_133
    tmp505 = c9_133 + tmp500*tmp504
    tmp506 = 2.0*S_tp*c9_136*tmp505
    tmp507 = c9_122*tmp506
    tmp508 = c9_123*tmp506
    tmp509 = tmp495 or tmp496
    tmp510 = tmp502*tmp504
    tmp511 = tmp510*((0.0) if tmp509 else (-86.38155724715447*tmp497))
    tmp512 = tmp510*((0.0) if tmp509 else (12.0*(c9_135*c9_135*c9_135*c9_135) + 3.0*tmp498*tmp499))
    tmp513 = a_tp*tmp500*tmp502*(3.0*(c9_131*c9_131)*c_tp3 + 1.0)
    d_c9_137__u = d_c9_122__u*tmp507 + d_c9_123__u*tmp508 + d_c9_131__u*tmp513 + d_c9_133__u*tmp503 + d_c9_134__u*tmp511 + d_c9_135__u*tmp512
    d_c9_137__v = d_c9_122__v*tmp507 + d_c9_123__v*tmp508 + d_c9_131__v*tmp513 + d_c9_133__v*tmp503 + d_c9_134__v*tmp511 + d_c9_135__v*tmp512
    d_c9_137__w = d_c9_122__w*tmp507 + d_c9_123__w*tmp508 + d_c9_131__w*tmp513 + d_c9_133__w*tmp503 + d_c9_134__w*tmp511 + d_c9_135__w*tmp512
    d_c9_137__p = d_c9_122__p*tmp507 + d_c9_123__p*tmp508 + d_c9_131__p*tmp513 + d_c9_133__p*tmp503 + d_c9_134__p*tmp511 + d_c9_135__p*tmp512
    d_c9_137__q = d_c9_122__q*tmp507 + d_c9_123__q*tmp508 + d_c9_131__q*tmp513 + d_c9_133__q*tmp503 + d_c9_134__q*tmp511 + d_c9_135__q*tmp512
    d_c9_137__r = d_c9_122__r*tmp507 + d_c9_123__r*tmp508 + d_c9_131__r*tmp513 + d_c9_133__r*tmp503 + d_c9_134__r*tmp511 + d_c9_135__r*tmp512
    d_c9_137__Phi = d_c9_122__Phi*tmp507 + d_c9_123__Phi*tmp508 + d_c9_131__Phi*tmp513 + d_c9_133__Phi*tmp503 + d_c9_134__Phi*tmp511 + d_c9_135__Phi*tmp512
    d_c9_137__Theta = d_c9_122__Theta*tmp507 + d_c9_123__Theta*tmp508 + d_c9_131__Theta*tmp513 + d_c9_133__Theta*tmp503 + d_c9_134__Theta*tmp511 + d_c9_135__Theta*tmp512
    d_c9_137__Psi = d_c9_122__Psi*tmp507 + d_c9_123__Psi*tmp508 + d_c9_131__Psi*tmp513 + d_c9_133__Psi*tmp503 + d_c9_134__Psi*tmp511 + d_c9_135__Psi*tmp512
    d_c9_137__z_E = d_c9_136__z_E*tmp501*tmp505
    d_c9_137__lambda_0 = d_c9_122__lambda_0*tmp507 + d_c9_123__lambda_0*tmp508 + d_c9_131__lambda_0*tmp513 + d_c9_133__lambda_0*tmp503 + d_c9_134__lambda_0*tmp511 + d_c9_135__lambda_0*tmp512
    d_c9_137__Omega = d_c9_122__Omega*tmp507 + d_c9_123__Omega*tmp508 + d_c9_131__Omega*tmp513 + d_c9_133__Omega*tmp503 + d_c9_134__Omega*tmp511 + d_c9_135__Omega*tmp512
    d_c9_138__u = 1.0
    d_c9_138__q = -h_fn
    d_c9_138__Theta = -d_u_wbE__Theta
    d_c9_138__Psi = -d_u_wbE__Psi
    d_c9_139__v = 1.0
    d_c9_139__p = h_fn
    d_c9_139__r = -l_fn
    d_c9_139__Phi = -d_v_wbE__Phi
    d_c9_139__Theta = -d_v_wbE__Theta
    d_c9_139__Psi = -d_v_wbE__Psi
    # --- stage: d_c9_142__u, d_c9_142__v, d_c9_142__p, d_c9_142__q, d_c9_142__r, d_c9_142__Phi, ... (16 entries)
    d_c9_142__u = c9_140*d_c9_138__u
    d_c9_142__v = c9_141*d_c9_139__v
    d_c9_142__p = c9_141*d_c9_139__p
    d_c9_142__q = c9_140*d_c9_138__q
    d_c9_142__r = c9_141*d_c9_139__r
    d_c9_142__Phi = c9_141*d_c9_139__Phi
    d_c9_142__Theta = c9_140*d_c9_138__Theta + c9_141*d_c9_139__Theta
    d_c9_142__Psi = c9_140*d_c9_138__Psi + c9_141*d_c9_139__Psi
    d_c9_143__u = c9_141*d_c9_138__u
    d_c9_143__v = -c9_140*d_c9_139__v
    d_c9_143__p = -c9_140*d_c9_139__p
    d_c9_143__q = c9_141*d_c9_138__q
    d_c9_143__r = -c9_140*d_c9_139__r
    d_c9_143__Phi = -c9_140*d_c9_139__Phi
    d_c9_143__Theta = -c9_140*d_c9_139__Theta + c9_141*d_c9_138__Theta
    d_c9_143__Psi = -c9_140*d_c9_139__Psi + c9_141*d_c9_138__Psi
    # --- stage: d_c9_144__u, d_c9_144__v, d_c9_144__p, d_c9_144__q, d_c9_144__r, d_c9_144__Phi, ... (8 entries)
    tmp514 = 2.0*c9_142
    tmp515 = 2.0*c9_143
    d_c9_144__u = d_c9_142__u*tmp514 + d_c9_143__u*tmp515
    d_c9_144__v = d_c9_142__v*tmp514 + d_c9_143__v*tmp515
    d_c9_144__p = d_c9_142__p*tmp514 + d_c9_143__p*tmp515
    d_c9_144__q = d_c9_142__q*tmp514 + d_c9_143__q*tmp515
    d_c9_144__r = d_c9_142__r*tmp514 + d_c9_143__r*tmp515
    d_c9_144__Phi = d_c9_142__Phi*tmp514 + d_c9_143__Phi*tmp515
    d_c9_144__Theta = d_c9_142__Theta*tmp514 + d_c9_143__Theta*tmp515
    d_c9_144__Psi = d_c9_142__Psi*tmp514 + d_c9_143__Psi*tmp515
    # --- stage: d_c9_145__u, d_c9_145__v, d_c9_145__p, d_c9_145__q, d_c9_145__r, d_c9_145__Phi, ... (8 entries)
    tmp516 = math.exp(-c9_144)
    tmp517 = (1.0/2.0 - 1.0/2.0*tmp516)/math.sqrt(c9_144 + tmp516)
    d_c9_145__u = d_c9_144__u*tmp517
    d_c9_145__v = d_c9_144__v*tmp517
    d_c9_145__p = d_c9_144__p*tmp517
    d_c9_145__q = d_c9_144__q*tmp517
    d_c9_145__r = d_c9_144__r*tmp517
    d_c9_145__Phi = d_c9_144__Phi*tmp517
    d_c9_145__Theta = d_c9_144__Theta*tmp517
    d_c9_145__Psi = d_c9_144__Psi*tmp517
    # --- stage: d_c9_146__u, d_c9_146__v, d_c9_146__p, d_c9_146__q, d_c9_146__r, d_c9_146__Phi, ... (8 entries)
    d_c9_146__u = 0.76604444311897801*d_c9_145__u
    d_c9_146__v = 0.76604444311897801*d_c9_145__v
    d_c9_146__p = 0.76604444311897801*d_c9_145__p
    d_c9_146__q = 0.76604444311897801*d_c9_145__q
    d_c9_146__r = 0.76604444311897801*d_c9_145__r
    d_c9_146__Phi = 0.76604444311897801*d_c9_145__Phi
    d_c9_146__Theta = 0.76604444311897801*d_c9_145__Theta
    d_c9_146__Psi = 0.76604444311897801*d_c9_145__Psi
    # --- stage: d_c9_147__u, d_c9_147__v, d_c9_147__p, d_c9_147__q, d_c9_147__r, d_c9_147__Phi, ... (16 entries)
    tmp518 = (c9_143 > c9_146)
    tmp519 = 1.0/(((c9_142*c9_142) + (((c9_143*c9_143)) if tmp518 else ((c9_146*c9_146)))))
    tmp520 = ((c9_143) if tmp518 else (c9_146))
    tmp521 = c9_142*tmp519
    tmp522 = tmp521*((1.0) if tmp518 else (0.0))
    tmp523 = tmp521*((0.0) if tmp518 else (1.0))
    tmp524 = 1.0/(c9_145*c9_145)
    d_c9_147__u = d_c9_142__u*tmp519*tmp520 - d_c9_143__u*tmp522 - d_c9_146__u*tmp523
    d_c9_147__v = d_c9_142__v*tmp519*tmp520 - d_c9_143__v*tmp522 - d_c9_146__v*tmp523
    d_c9_147__p = d_c9_142__p*tmp519*tmp520 - d_c9_143__p*tmp522 - d_c9_146__p*tmp523
    d_c9_147__q = d_c9_142__q*tmp519*tmp520 - d_c9_143__q*tmp522 - d_c9_146__q*tmp523
    d_c9_147__r = d_c9_142__r*tmp519*tmp520 - d_c9_143__r*tmp522 - d_c9_146__r*tmp523
    d_c9_147__Phi = d_c9_142__Phi*tmp519*tmp520 - d_c9_143__Phi*tmp522 - d_c9_146__Phi*tmp523
    d_c9_147__Theta = d_c9_142__Theta*tmp519*tmp520 - d_c9_143__Theta*tmp522 - d_c9_146__Theta*tmp523
    d_c9_147__Psi = d_c9_142__Psi*tmp519*tmp520 - d_c9_143__Psi*tmp522 - d_c9_146__Psi*tmp523
    d_c9_148__u = -d_c9_145__u*tmp524
    d_c9_148__v = -d_c9_145__v*tmp524
    d_c9_148__p = -d_c9_145__p*tmp524
    d_c9_148__q = -d_c9_145__q*tmp524
    d_c9_148__r = -d_c9_145__r*tmp524
    d_c9_148__Phi = -d_c9_145__Phi*tmp524
    d_c9_148__Theta = -d_c9_145__Theta*tmp524
    d_c9_148__Psi = -d_c9_145__Psi*tmp524
    # --- stage: d_c9_149__u, d_c9_149__v, d_c9_149__p, d_c9_149__q, d_c9_149__r, d_c9_149__Phi, ... (16 entries)
    tmp525 = C_Nfn*c9_142
    tmp526 = C_Nfn*c9_148
    d_c9_149__u = d_c9_142__u*tmp526 + d_c9_148__u*tmp525
    d_c9_149__v = d_c9_142__v*tmp526 + d_c9_148__v*tmp525
    d_c9_149__p = d_c9_142__p*tmp526 + d_c9_148__p*tmp525
    d_c9_149__q = d_c9_142__q*tmp526 + d_c9_148__q*tmp525
    d_c9_149__r = d_c9_142__r*tmp526 + d_c9_148__r*tmp525
    d_c9_149__Phi = d_c9_142__Phi*tmp526 + d_c9_148__Phi*tmp525
    d_c9_149__Theta = d_c9_142__Theta*tmp526 + d_c9_148__Theta*tmp525
    d_c9_149__Psi = d_c9_142__Psi*tmp526 + d_c9_148__Psi*tmp525
    d_c9_150__u = c9_143*d_c9_148__u + c9_148*d_c9_143__u
    d_c9_150__v = c9_143*d_c9_148__v + c9_148*d_c9_143__v
    d_c9_150__p = c9_143*d_c9_148__p + c9_148*d_c9_143__p
    d_c9_150__q = c9_143*d_c9_148__q + c9_148*d_c9_143__q
    d_c9_150__r = c9_143*d_c9_148__r + c9_148*d_c9_143__r
    d_c9_150__Phi = c9_143*d_c9_148__Phi + c9_148*d_c9_143__Phi
    d_c9_150__Theta = c9_143*d_c9_148__Theta + c9_148*d_c9_143__Theta
    d_c9_150__Psi = c9_143*d_c9_148__Psi + c9_148*d_c9_143__Psi
    # --- stage: d_c9_151__u, d_c9_151__v, d_c9_151__p, d_c9_151__q, d_c9_151__r, d_c9_151__Phi, ... (8 entries)
    d_c9_151__u = 5.7587704831436314*d_c9_150__u
    d_c9_151__v = 5.7587704831436314*d_c9_150__v
    d_c9_151__p = 5.7587704831436314*d_c9_150__p
    d_c9_151__q = 5.7587704831436314*d_c9_150__q
    d_c9_151__r = 5.7587704831436314*d_c9_150__r
    d_c9_151__Phi = 5.7587704831436314*d_c9_150__Phi
    d_c9_151__Theta = 5.7587704831436314*d_c9_150__Theta
    d_c9_151__Psi = 5.7587704831436314*d_c9_150__Psi
    # --- stage: d_c9_152__u, d_c9_152__v, d_c9_152__p, d_c9_152__q, d_c9_152__r, d_c9_152__Phi, ... (9 entries)
    tmp527 = (c9_150 >= 0.93969262078590843)
    tmp528 = (c9_150 <= 0.76604444311897801)
    tmp529 = (c9_151*c9_151*c9_151)
    tmp530 = (c9_151*c9_151)
    tmp531 = -86.38155724715447*c9_150 + 6.0*tmp530 + 76.172111917146566
    tmp532 = ((1.0) if tmp527 else (0.0) if tmp528 else (tmp529*tmp531))
    tmp533 = S_fn*((c9_138*c9_138) + (c9_139*c9_139))
    tmp534 = c9_136*tmp533
    tmp535 = tmp534*(1.0 - tmp532)
    tmp536 = a_fn*((c9_147*c9_147*c9_147)*c_fn3 + c9_147) - c9_149
    tmp537 = c9_149 + tmp532*tmp536
    tmp538 = 2.0*S_fn*c9_136*tmp537
    tmp539 = c9_138*tmp538
    tmp540 = tmp527 or tmp528
    tmp541 = tmp534*tmp536
    tmp542 = tmp541*((0.0) if tmp540 else (-86.38155724715447*tmp529))
    tmp543 = tmp541*((0.0) if tmp540 else (12.0*(c9_151*c9_151*c9_151*c9_151) + 3.0*tmp530*tmp531))
    tmp544 = a_fn*tmp532*tmp534*(3.0*(c9_147*c9_147)*c_fn3 + 1.0)
    tmp545 = c9_139*tmp538
    d_c9_152__u = d_c9_138__u*tmp539 + d_c9_147__u*tmp544 + d_c9_149__u*tmp535 + d_c9_150__u*tmp542 + d_c9_151__u*tmp543
    d_c9_152__v = d_c9_139__v*tmp545 + d_c9_147__v*tmp544 + d_c9_149__v*tmp535 + d_c9_150__v*tmp542 + d_c9_151__v*tmp543
    d_c9_152__p = d_c9_139__p*tmp545 + d_c9_147__p*tmp544 + d_c9_149__p*tmp535 + d_c9_150__p*tmp542 + d_c9_151__p*tmp543
    d_c9_152__q = d_c9_138__q*tmp539 + d_c9_147__q*tmp544 + d_c9_149__q*tmp535 + d_c9_150__q*tmp542 + d_c9_151__q*tmp543
    d_c9_152__r = d_c9_139__r*tmp545 + d_c9_147__r*tmp544 + d_c9_149__r*tmp535 + d_c9_150__r*tmp542 + d_c9_151__r*tmp543
    d_c9_152__Phi = d_c9_139__Phi*tmp545 + d_c9_147__Phi*tmp544 + d_c9_149__Phi*tmp535 + d_c9_150__Phi*tmp542 + d_c9_151__Phi*tmp543
    d_c9_152__Theta = d_c9_138__Theta*tmp539 + d_c9_139__Theta*tmp545 + d_c9_147__Theta*tmp544 + d_c9_149__Theta*tmp535 + d_c9_150__Theta*tmp542 + d_c9_151__Theta*tmp543
    d_c9_152__Psi = d_c9_138__Psi*tmp539 + d_c9_139__Psi*tmp545 + d_c9_147__Psi*tmp544 + d_c9_149__Psi*tmp535 + d_c9_150__Psi*tmp542 + d_c9_151__Psi*tmp543
    d_c9_152__z_E = d_c9_136__z_E*tmp533*tmp537
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    tmp546 = c9_36*c9_37*rho
    tmp547 = c9_104 + c9_107
    X_fuselage = c9_39 + s_ft*(-c9_39 + tmp546*(c9_35*(c9_23*((X_ftm20 + c9_44*(X_ftm15 - X_ftm20)) if c9_48 else (X_ftm15 + c9_50*(X_ftm10 - X_ftm15)) if c9_52 else (X_ftm10 + c9_54*(X_ftm05 - X_ftm10)) if c9_56 else (X_ftm05 + c9_58*(-X_ftm05 + X_ftp00)) if c9_59 else (X_ftp00 + c9_60*(-X_ftp00 + X_ftp05)) if c9_61 else (X_ftp05 + c9_63*(-X_ftp05 + X_ftp10)) if c9_64 else (X_ftp10 + c9_66*(-X_ftp10 + X_ftp15)) if c9_67 else (X_ftp15 + c9_69*(-X_ftp15 + X_ftp20))) - c9_40) + c9_40))
    Y_fuselage = c9_78 + s_ft*(-c9_78 + tmp546*(c9_35*(c9_23*((Y_ftm20 + c9_80*(Y_ftm15 - Y_ftm20)) if c9_81 else (Y_ftm15 + c9_82*(Y_ftm10 - Y_ftm15)) if c9_83 else (Y_ftm10 + c9_84*(Y_ftm05 - Y_ftm10)) if c9_85 else (Y_ftm05 + c9_86*(-Y_ftm05 + Y_ftp00)) if c9_87 else (Y_ftp00 + c9_89*(-Y_ftp00 - c9_88)) if c9_90 else (Y_ftp05 + c9_91*(-Y_ftp05 + Y_ftp10)) if c9_92 else (Y_ftp10 + c9_93*(-Y_ftp10 + Y_ftp15)) if c9_94 else (Y_ftp15 + c9_95*(-Y_ftp15 + Y_ftp20))) + c9_74 - c9_79 - c9_98) + c9_75 + c9_79 + c9_98))
    Z_fuselage = c9_103 + s_ft*(-c9_103 + c9_36*c9_37*rho*(c9_100 + c9_35*(c9_23*((Z_ftm20 + c9_44*(Z_ftm15 - Z_ftm20)) if c9_48 else (Z_ftm15 + c9_50*(Z_ftm10 - Z_ftm15)) if c9_52 else (Z_ftm10 + c9_54*(Z_ftm05 - Z_ftm10)) if c9_56 else (Z_ftm05 + c9_58*(-Z_ftm05 + Z_ftp00)) if c9_59 else (Z_ftp00 + c9_60*(-Z_ftp00 - c9_105)) if c9_61 else (Z_ftp05 + c9_63*(-Z_ftp05 + Z_ftp10)) if c9_64 else (Z_ftp10 + c9_66*(-Z_ftp10 + Z_ftp15)) if c9_67 else (Z_ftp15 + c9_69*(-Z_ftp15 + Z_ftp20))) + c9_99 - tmp547) + tmp547))
    L_fuselage = 0.0
    M_fuselage = c9_110 + s_ft*(-c9_110 + c9_36*c9_37*rho*(c9_112 + c9_35*(-c9_112 + c9_23*((M_ftm20 + c9_44*(M_ftm15 - M_ftm20)) if c9_48 else (M_ftm15 + c9_50*(M_ftm10 - M_ftm15)) if c9_52 else (M_ftm10 + c9_54*(M_ftm05 - M_ftm10)) if c9_56 else (M_ftm05 + c9_58*(-M_ftm05 + M_ftp00)) if c9_59 else (M_ftp00 + c9_60*(-M_ftp00 - c9_111)) if c9_61 else (M_ftp05 + c9_63*(-M_ftp05 + M_ftp10)) if c9_64 else (M_ftp10 + c9_66*(-M_ftp10 + M_ftp15)) if c9_67 else (M_ftp15 + c9_69*(-M_ftp15 + M_ftp20))))))
    N_fuselage = c9_115 + s_ft*(-c9_115 + c9_36*c9_37*rho*(c9_117 + c9_35*(-c9_117 + c9_23*((N_ftm20 + c9_80*(N_ftm15 - N_ftm20)) if c9_81 else (N_ftm15 + c9_82*(N_ftm10 - N_ftm15)) if c9_83 else (N_ftm10 + c9_84*(N_ftm05 - N_ftm10)) if c9_85 else (N_ftm05 + c9_86*(-N_ftm05 + N_ftp00)) if c9_87 else (N_ftp00 + c9_89*(-N_ftp00 - c9_116)) if c9_90 else (N_ftp05 + c9_91*(-N_ftp05 + N_ftp10)) if c9_92 else (N_ftp10 + c9_93*(-N_ftp10 + N_ftp15)) if c9_94 else (N_ftp15 + c9_95*(-N_ftp15 + N_ftp20))))))
    X_tailplane = 0.0
    Y_tailplane = 0.0
    Z_tailplane = -c9_137
    L_tailplane = 0.0
    M_tailplane = -c9_137*l_tp
    N_tailplane = 0.0
    X_fin = 0.0
    Y_fin = -c9_152
    Z_fin = 0.0
    L_fin = -c9_152*h_fn
    M_fin = 0.0
    N_fin = c9_152*l_fn
    # --- stage: d_X_fuselage__u, d_X_fuselage__v, d_X_fuselage__w, d_X_fuselage__p, d_X_fuselage__q, d_X_fuselage__r, ... (111 entries)
    tmp548 = 1.0 - s_ft
    tmp549 = X_ftm15 - X_ftm20
    tmp550 = X_ftm10 - X_ftm15
    tmp551 = X_ftm05 - X_ftm10
    tmp552 = -X_ftm05 + X_ftp00
    tmp553 = -X_ftp00 + X_ftp05
    tmp554 = -X_ftp05 + X_ftp10
    tmp555 = -X_ftp10 + X_ftp15
    tmp556 = -X_ftp15 + X_ftp20
    tmp557 = ((X_ftm20 + c9_44*tmp549) if c9_48 else (X_ftm15 + c9_50*tmp550) if c9_52 else (X_ftm10 + c9_54*tmp551) if c9_56 else (X_ftm05 + c9_58*tmp552) if c9_59 else (X_ftp00 + c9_60*tmp553) if c9_61 else (X_ftp05 + c9_63*tmp554) if c9_64 else (X_ftp10 + c9_66*tmp555) if c9_67 else (X_ftp15 + c9_69*tmp556))
    tmp558 = c9_23*tmp557 - c9_40
    tmp559 = c9_36*c9_37*s_ft
    tmp560 = rho*tmp559
    tmp561 = tmp558*tmp560
    tmp562 = tmp560*(1.0 - c9_35)
    tmp563 = c9_35*tmp560
    tmp564 = tmp557*tmp563
    tmp565 = c9_23*tmp563
    tmp566 = tmp565*((tmp549) if c9_48 else (0.0))
    tmp567 = tmp565*((0.0) if c9_48 else (tmp550) if c9_52 else (0.0))
    tmp568 = c9_48 or c9_52
    tmp569 = tmp565*((0.0) if tmp568 else (tmp551) if c9_56 else (0.0))
    tmp570 = c9_48 or c9_52 or c9_56
    tmp571 = tmp565*((0.0) if tmp570 else (tmp552) if c9_59 else (0.0))
    tmp572 = c9_48 or c9_52 or c9_56 or c9_59
    tmp573 = tmp565*((0.0) if tmp572 else (tmp553) if c9_61 else (0.0))
    tmp574 = c9_48 or c9_52 or c9_56 or c9_59 or c9_61
    tmp575 = tmp565*((0.0) if tmp574 else (tmp554) if c9_64 else (0.0))
    tmp576 = c9_48 or c9_52 or c9_56 or c9_59 or c9_61 or c9_64
    tmp577 = tmp565*((0.0) if tmp576 else (tmp555) if c9_67 else (0.0))
    tmp578 = c9_48 or c9_52 or c9_56 or c9_59 or c9_61 or c9_64 or c9_67
    tmp579 = tmp565*((0.0) if tmp578 else (tmp556))
    tmp580 = d_rho__z_E*tmp559
    tmp581 = Y_ftm15 - Y_ftm20
    tmp582 = Y_ftm10 - Y_ftm15
    tmp583 = Y_ftm05 - Y_ftm10
    tmp584 = -Y_ftm05 + Y_ftp00
    tmp585 = -Y_ftp00 - c9_88
    tmp586 = -Y_ftp05 + Y_ftp10
    tmp587 = -Y_ftp10 + Y_ftp15
    tmp588 = -Y_ftp15 + Y_ftp20
    tmp589 = ((Y_ftm20 + c9_80*tmp581) if c9_81 else (Y_ftm15 + c9_82*tmp582) if c9_83 else (Y_ftm10 + c9_84*tmp583) if c9_85 else (Y_ftm05 + c9_86*tmp584) if c9_87 else (Y_ftp00 + c9_89*tmp585) if c9_90 else (Y_ftp05 + c9_91*tmp586) if c9_92 else (Y_ftp10 + c9_93*tmp587) if c9_94 else (Y_ftp15 + c9_95*tmp588))
    tmp590 = c9_23*tmp589 + c9_74 - c9_79 - c9_98
    tmp591 = tmp560*tmp590
    tmp592 = tmp563*tmp589
    tmp593 = tmp565*((tmp581) if c9_81 else (0.0))
    tmp594 = tmp565*((0.0) if c9_81 else (tmp582) if c9_83 else (0.0))
    tmp595 = c9_81 or c9_83
    tmp596 = tmp565*((0.0) if tmp595 else (tmp583) if c9_85 else (0.0))
    tmp597 = c9_81 or c9_83 or c9_85
    tmp598 = tmp565*((0.0) if tmp597 else (tmp584) if c9_87 else (0.0))
    tmp599 = c9_81 or c9_83 or c9_85 or c9_87
    tmp600 = tmp565*((0.0) if tmp599 else (tmp585) if c9_90 else (0.0))
    tmp601 = c9_81 or c9_83 or c9_85 or c9_87 or c9_90
    tmp602 = tmp565*((0.0) if tmp601 else (tmp586) if c9_92 else (0.0))
    tmp603 = c9_81 or c9_83 or c9_85 or c9_87 or c9_90 or c9_92
    tmp604 = tmp565*((0.0) if tmp603 else (tmp587) if c9_94 else (0.0))
    tmp605 = c9_81 or c9_83 or c9_85 or c9_87 or c9_90 or c9_92 or c9_94
    tmp606 = tmp565*((0.0) if tmp605 else (tmp588))
    tmp607 = Z_ftm15 - Z_ftm20
    tmp608 = Z_ftm10 - Z_ftm15
    tmp609 = Z_ftm05 - Z_ftm10
    tmp610 = -Z_ftm05 + Z_ftp00
    tmp611 = -Z_ftp00 - c9_105
    tmp612 = -Z_ftp05 + Z_ftp10
    tmp613 = -Z_ftp10 + Z_ftp15
    tmp614 = -Z_ftp15 + Z_ftp20
    tmp615 = ((Z_ftm20 + c9_44*tmp607) if c9_48 else (Z_ftm15 + c9_50*tmp608) if c9_52 else (Z_ftm10 + c9_54*tmp609) if c9_56 else (Z_ftm05 + c9_58*tmp610) if c9_59 else (Z_ftp00 + c9_60*tmp611) if c9_61 else (Z_ftp05 + c9_63*tmp612) if c9_64 else (Z_ftp10 + c9_66*tmp613) if c9_67 else (Z_ftp15 + c9_69*tmp614))
    tmp616 = c9_104 + c9_107
    tmp617 = c9_23*tmp615 + c9_99 - tmp616
    tmp618 = tmp560*tmp617
    tmp619 = tmp563*tmp615
    tmp620 = tmp565*((tmp607) if c9_48 else (0.0))
    tmp621 = tmp565*((0.0) if c9_48 else (tmp608) if c9_52 else (0.0))
    tmp622 = tmp565*((0.0) if tmp568 else (tmp609) if c9_56 else (0.0))
    tmp623 = tmp565*((0.0) if tmp570 else (tmp610) if c9_59 else (0.0))
    tmp624 = tmp565*((0.0) if tmp572 else (tmp611) if c9_61 else (0.0))
    tmp625 = tmp565*((0.0) if tmp574 else (tmp612) if c9_64 else (0.0))
    tmp626 = tmp565*((0.0) if tmp576 else (tmp613) if c9_67 else (0.0))
    tmp627 = tmp565*((0.0) if tmp578 else (tmp614))
    tmp628 = M_ftm15 - M_ftm20
    tmp629 = M_ftm10 - M_ftm15
    tmp630 = M_ftm05 - M_ftm10
    tmp631 = -M_ftm05 + M_ftp00
    tmp632 = -M_ftp00 - c9_111
    tmp633 = -M_ftp05 + M_ftp10
    tmp634 = -M_ftp10 + M_ftp15
    tmp635 = -M_ftp15 + M_ftp20
    tmp636 = ((M_ftm20 + c9_44*tmp628) if c9_48 else (M_ftm15 + c9_50*tmp629) if c9_52 else (M_ftm10 + c9_54*tmp630) if c9_56 else (M_ftm05 + c9_58*tmp631) if c9_59 else (M_ftp00 + c9_60*tmp632) if c9_61 else (M_ftp05 + c9_63*tmp633) if c9_64 else (M_ftp10 + c9_66*tmp634) if c9_67 else (M_ftp15 + c9_69*tmp635))
    tmp637 = -c9_112 + c9_23*tmp636
    tmp638 = tmp560*tmp637
    tmp639 = tmp563*tmp636
    tmp640 = tmp565*((tmp628) if c9_48 else (0.0))
    tmp641 = tmp565*((0.0) if c9_48 else (tmp629) if c9_52 else (0.0))
    tmp642 = tmp565*((0.0) if tmp568 else (tmp630) if c9_56 else (0.0))
    tmp643 = tmp565*((0.0) if tmp570 else (tmp631) if c9_59 else (0.0))
    tmp644 = tmp565*((0.0) if tmp572 else (tmp632) if c9_61 else (0.0))
    tmp645 = tmp565*((0.0) if tmp574 else (tmp633) if c9_64 else (0.0))
    tmp646 = tmp565*((0.0) if tmp576 else (tmp634) if c9_67 else (0.0))
    tmp647 = tmp565*((0.0) if tmp578 else (tmp635))
    tmp648 = N_ftm15 - N_ftm20
    tmp649 = N_ftm10 - N_ftm15
    tmp650 = N_ftm05 - N_ftm10
    tmp651 = -N_ftm05 + N_ftp00
    tmp652 = -N_ftp00 - c9_116
    tmp653 = -N_ftp05 + N_ftp10
    tmp654 = -N_ftp10 + N_ftp15
    tmp655 = -N_ftp15 + N_ftp20
    tmp656 = ((N_ftm20 + c9_80*tmp648) if c9_81 else (N_ftm15 + c9_82*tmp649) if c9_83 else (N_ftm10 + c9_84*tmp650) if c9_85 else (N_ftm05 + c9_86*tmp651) if c9_87 else (N_ftp00 + c9_89*tmp652) if c9_90 else (N_ftp05 + c9_91*tmp653) if c9_92 else (N_ftp10 + c9_93*tmp654) if c9_94 else (N_ftp15 + c9_95*tmp655))
    tmp657 = -c9_117 + c9_23*tmp656
    tmp658 = tmp560*tmp657
    tmp659 = tmp563*tmp656
    tmp660 = tmp565*((tmp648) if c9_81 else (0.0))
    tmp661 = tmp565*((0.0) if c9_81 else (tmp649) if c9_83 else (0.0))
    tmp662 = tmp565*((0.0) if tmp595 else (tmp650) if c9_85 else (0.0))
    tmp663 = tmp565*((0.0) if tmp597 else (tmp651) if c9_87 else (0.0))
    tmp664 = tmp565*((0.0) if tmp599 else (tmp652) if c9_90 else (0.0))
    tmp665 = tmp565*((0.0) if tmp601 else (tmp653) if c9_92 else (0.0))
    tmp666 = tmp565*((0.0) if tmp603 else (tmp654) if c9_94 else (0.0))
    tmp667 = tmp565*((0.0) if tmp605 else (tmp655))
    d_X_fuselage__u = d_c9_23__u*tmp564 + d_c9_35__u*tmp561 + d_c9_39__u*tmp548 + d_c9_40__u*tmp562 + d_c9_44__u*tmp566 + d_c9_50__u*tmp567 + d_c9_54__u*tmp569 + d_c9_58__u*tmp571 + d_c9_60__u*tmp573 + d_c9_63__u*tmp575 + d_c9_66__u*tmp577 + d_c9_69__u*tmp579
    d_X_fuselage__v = d_c9_23__v*tmp564 + d_c9_35__v*tmp561 + d_c9_39__v*tmp548 + d_c9_40__v*tmp562 + d_c9_44__v*tmp566 + d_c9_50__v*tmp567 + d_c9_54__v*tmp569 + d_c9_58__v*tmp571 + d_c9_60__v*tmp573 + d_c9_63__v*tmp575 + d_c9_66__v*tmp577 + d_c9_69__v*tmp579
    d_X_fuselage__w = d_c9_23__w*tmp564 + d_c9_35__w*tmp561 + d_c9_39__w*tmp548 + d_c9_40__w*tmp562 + d_c9_44__w*tmp566 + d_c9_50__w*tmp567 + d_c9_54__w*tmp569 + d_c9_58__w*tmp571 + d_c9_60__w*tmp573 + d_c9_63__w*tmp575 + d_c9_66__w*tmp577 + d_c9_69__w*tmp579
    d_X_fuselage__p = d_c9_23__p*tmp564 + d_c9_35__p*tmp561 + d_c9_39__p*tmp548 + d_c9_40__p*tmp562 + d_c9_44__p*tmp566 + d_c9_50__p*tmp567 + d_c9_54__p*tmp569 + d_c9_58__p*tmp571 + d_c9_60__p*tmp573 + d_c9_63__p*tmp575 + d_c9_66__p*tmp577 + d_c9_69__p*tmp579
    d_X_fuselage__q = d_c9_23__q*tmp564 + d_c9_35__q*tmp561 + d_c9_39__q*tmp548 + d_c9_40__q*tmp562 + d_c9_44__q*tmp566 + d_c9_50__q*tmp567 + d_c9_54__q*tmp569 + d_c9_58__q*tmp571 + d_c9_60__q*tmp573 + d_c9_63__q*tmp575 + d_c9_66__q*tmp577 + d_c9_69__q*tmp579
    d_X_fuselage__r = d_c9_23__r*tmp564 + d_c9_35__r*tmp561 + d_c9_39__r*tmp548 + d_c9_40__r*tmp562 + d_c9_44__r*tmp566 + d_c9_50__r*tmp567 + d_c9_54__r*tmp569 + d_c9_58__r*tmp571 + d_c9_60__r*tmp573 + d_c9_63__r*tmp575 + d_c9_66__r*tmp577 + d_c9_69__r*tmp579
    d_X_fuselage__Phi = d_c9_23__Phi*tmp564 + d_c9_35__Phi*tmp561 + d_c9_39__Phi*tmp548 + d_c9_40__Phi*tmp562 + d_c9_44__Phi*tmp566 + d_c9_50__Phi*tmp567 + d_c9_54__Phi*tmp569 + d_c9_58__Phi*tmp571 + d_c9_60__Phi*tmp573 + d_c9_63__Phi*tmp575 + d_c9_66__Phi*tmp577 + d_c9_69__Phi*tmp579
    d_X_fuselage__Theta = d_c9_23__Theta*tmp564 + d_c9_35__Theta*tmp561 + d_c9_39__Theta*tmp548 + d_c9_40__Theta*tmp562 + d_c9_44__Theta*tmp566 + d_c9_50__Theta*tmp567 + d_c9_54__Theta*tmp569 + d_c9_58__Theta*tmp571 + d_c9_60__Theta*tmp573 + d_c9_63__Theta*tmp575 + d_c9_66__Theta*tmp577 + d_c9_69__Theta*tmp579
    d_X_fuselage__Psi = d_c9_23__Psi*tmp564 + d_c9_35__Psi*tmp561 + d_c9_39__Psi*tmp548 + d_c9_40__Psi*tmp562 + d_c9_44__Psi*tmp566 + d_c9_50__Psi*tmp567 + d_c9_54__Psi*tmp569 + d_c9_58__Psi*tmp571 + d_c9_60__Psi*tmp573 + d_c9_63__Psi*tmp575 + d_c9_66__Psi*tmp577 + d_c9_69__Psi*tmp579
    d_X_fuselage__z_E = d_c9_39__z_E*tmp548 + tmp580*(c9_35*tmp558 + c9_40)
    d_X_fuselage__lambda_0 = d_c9_23__lambda_0*tmp564 + d_c9_35__lambda_0*tmp561 + d_c9_39__lambda_0*tmp548 + d_c9_40__lambda_0*tmp562 + d_c9_44__lambda_0*tmp566 + d_c9_50__lambda_0*tmp567 + d_c9_54__lambda_0*tmp569 + d_c9_58__lambda_0*tmp571 + d_c9_60__lambda_0*tmp573 + d_c9_63__lambda_0*tmp575 + d_c9_66__lambda_0*tmp577 + d_c9_69__lambda_0*tmp579
    d_X_fuselage__Omega = d_c9_23__Omega*tmp564 + d_c9_35__Omega*tmp561 + d_c9_39__Omega*tmp548 + d_c9_40__Omega*tmp562 + d_c9_44__Omega*tmp566 + d_c9_50__Omega*tmp567 + d_c9_54__Omega*tmp569 + d_c9_58__Omega*tmp571 + d_c9_60__Omega*tmp573 + d_c9_63__Omega*tmp575 + d_c9_66__Omega*tmp577 + d_c9_69__Omega*tmp579
    d_Y_fuselage__u = d_c9_23__u*tmp592 + d_c9_35__u*tmp591 + d_c9_78__u*tmp548 + d_c9_79__u*tmp562 + d_c9_80__u*tmp593 + d_c9_82__u*tmp594 + d_c9_84__u*tmp596 + d_c9_86__u*tmp598 + d_c9_89__u*tmp600 + d_c9_91__u*tmp602 + d_c9_93__u*tmp604 + d_c9_95__u*tmp606 + d_c9_98__u*tmp562
    d_Y_fuselage__v = d_c9_23__v*tmp592 + d_c9_35__v*tmp591 + d_c9_74__v*tmp563 + d_c9_75__v*tmp560 + d_c9_78__v*tmp548 + d_c9_79__v*tmp562 + d_c9_80__v*tmp593 + d_c9_82__v*tmp594 + d_c9_84__v*tmp596 + d_c9_86__v*tmp598 + d_c9_89__v*tmp600 + d_c9_91__v*tmp602 + d_c9_93__v*tmp604 + d_c9_95__v*tmp606 + d_c9_98__v*tmp562
    d_Y_fuselage__w = d_c9_23__w*tmp592 + d_c9_35__w*tmp591 + d_c9_78__w*tmp548 + d_c9_79__w*tmp562 + d_c9_80__w*tmp593 + d_c9_82__w*tmp594 + d_c9_84__w*tmp596 + d_c9_86__w*tmp598 + d_c9_89__w*tmp600 + d_c9_91__w*tmp602 + d_c9_93__w*tmp604 + d_c9_95__w*tmp606 + d_c9_98__w*tmp562
    d_Y_fuselage__p = d_c9_23__p*tmp592 + d_c9_35__p*tmp591 + d_c9_78__p*tmp548 + d_c9_79__p*tmp562 + d_c9_80__p*tmp593 + d_c9_82__p*tmp594 + d_c9_84__p*tmp596 + d_c9_86__p*tmp598 + d_c9_89__p*tmp600 + d_c9_91__p*tmp602 + d_c9_93__p*tmp604 + d_c9_95__p*tmp606 + d_c9_98__p*tmp562
    d_Y_fuselage__q = d_c9_23__q*tmp592 + d_c9_35__q*tmp591 + d_c9_78__q*tmp548 + d_c9_79__q*tmp562 + d_c9_80__q*tmp593 + d_c9_82__q*tmp594 + d_c9_84__q*tmp596 + d_c9_86__q*tmp598 + d_c9_89__q*tmp600 + d_c9_91__q*tmp602 + d_c9_93__q*tmp604 + d_c9_95__q*tmp606 + d_c9_98__q*tmp562
    d_Y_fuselage__r = d_c9_23__r*tmp592 + d_c9_35__r*tmp591 + d_c9_78__r*tmp548 + d_c9_79__r*tmp562 + d_c9_80__r*tmp593 + d_c9_82__r*tmp594 + d_c9_84__r*tmp596 + d_c9_86__r*tmp598 + d_c9_89__r*tmp600 + d_c9_91__r*tmp602 + d_c9_93__r*tmp604 + d_c9_95__r*tmp606 + d_c9_98__r*tmp562
    d_Y_fuselage__Phi = d_c9_23__Phi*tmp592 + d_c9_35__Phi*tmp591 + d_c9_74__Phi*tmp563 + d_c9_75__Phi*tmp560 + d_c9_78__Phi*tmp548 + d_c9_79__Phi*tmp562 + d_c9_80__Phi*tmp593 + d_c9_82__Phi*tmp594 + d_c9_84__Phi*tmp596 + d_c9_86__Phi*tmp598 + d_c9_89__Phi*tmp600 + d_c9_91__Phi*tmp602 + d_c9_93__Phi*tmp604 + d_c9_95__Phi*tmp606 + d_c9_98__Phi*tmp562
    d_Y_fuselage__Theta = d_c9_23__Theta*tmp592 + d_c9_35__Theta*tmp591 + d_c9_74__Theta*tmp563 + d_c9_75__Theta*tmp560 + d_c9_78__Theta*tmp548 + d_c9_79__Theta*tmp562 + d_c9_80__Theta*tmp593 + d_c9_82__Theta*tmp594 + d_c9_84__Theta*tmp596 + d_c9_86__Theta*tmp598 + d_c9_89__Theta*tmp600 + d_c9_91__Theta*tmp602 + d_c9_93__Theta*tmp604 + d_c9_95__Theta*tmp606 + d_c9_98__Theta*tmp562
    d_Y_fuselage__Psi = d_c9_23__Psi*tmp592 + d_c9_35__Psi*tmp591 + d_c9_74__Psi*tmp563 + d_c9_75__Psi*tmp560 + d_c9_78__Psi*tmp548 + d_c9_79__Psi*tmp562 + d_c9_80__Psi*tmp593 + d_c9_82__Psi*tmp594 + d_c9_84__Psi*tmp596 + d_c9_86__Psi*tmp598 + d_c9_89__Psi*tmp600 + d_c9_91__Psi*tmp602 + d_c9_93__Psi*tmp604 + d_c9_95__Psi*tmp606 + d_c9_98__Psi*tmp562
    d_Y_fuselage__z_E = d_c9_78__z_E*tmp548 + tmp580*(c9_35*tmp590 + c9_75 + c9_79 + c9_98)
    d_Y_fuselage__lambda_0 = d_c9_23__lambda_0*tmp592 + d_c9_35__lambda_0*tmp591 + d_c9_78__lambda_0*tmp548 + d_c9_79__lambda_0*tmp562 + d_c9_80__lambda_0*tmp593 + d_c9_82__lambda_0*tmp594 + d_c9_84__lambda_0*tmp596 + d_c9_86__lambda_0*tmp598 + d_c9_89__lambda_0*tmp600 + d_c9_91__lambda_0*tmp602 + d_c9_93__lambda_0*tmp604 + d_c9_95__lambda_0*tmp606 + d_c9_98__lambda_0*tmp562
    d_Y_fuselage__Omega = d_c9_23__Omega*tmp592 + d_c9_35__Omega*tmp591 + d_c9_78__Omega*tmp548 + d_c9_79__Omega*tmp562 + d_c9_80__Omega*tmp593 + d_c9_82__Omega*tmp594 + d_c9_84__Omega*tmp596 + d_c9_86__Omega*tmp598 + d_c9_89__Omega*tmp600 + d_c9_91__Omega*tmp602 + d_c9_93__Omega*tmp604 + d_c9_95__Omega*tmp606 + d_c9_98__Omega*tmp562
    d_Z_fuselage__u = d_c9_100__u*tmp560 + d_c9_103__u*tmp548 + d_c9_104__u*tmp562 + d_c9_107__u*tmp562 + d_c9_23__u*tmp619 + d_c9_35__u*tmp618 + d_c9_44__u*tmp620 + d_c9_50__u*tmp621 + d_c9_54__u*tmp622 + d_c9_58__u*tmp623 + d_c9_60__u*tmp624 + d_c9_63__u*tmp625 + d_c9_66__u*tmp626 + d_c9_69__u*tmp627 + d_c9_99__u*tmp563
    d_Z_fuselage__v = d_c9_100__v*tmp560 + d_c9_103__v*tmp548 + d_c9_104__v*tmp562 + d_c9_107__v*tmp562 + d_c9_23__v*tmp619 + d_c9_35__v*tmp618 + d_c9_44__v*tmp620 + d_c9_50__v*tmp621 + d_c9_54__v*tmp622 + d_c9_58__v*tmp623 + d_c9_60__v*tmp624 + d_c9_63__v*tmp625 + d_c9_66__v*tmp626 + d_c9_69__v*tmp627 + d_c9_99__v*tmp563
    d_Z_fuselage__w = d_c9_100__w*tmp560 + d_c9_103__w*tmp548 + d_c9_104__w*tmp562 + d_c9_107__w*tmp562 + d_c9_23__w*tmp619 + d_c9_35__w*tmp618 + d_c9_44__w*tmp620 + d_c9_50__w*tmp621 + d_c9_54__w*tmp622 + d_c9_58__w*tmp623 + d_c9_60__w*tmp624 + d_c9_63__w*tmp625 + d_c9_66__w*tmp626 + d_c9_69__w*tmp627 + d_c9_99__w*tmp563
    d_Z_fuselage__p = d_c9_100__p*tmp560 + d_c9_103__p*tmp548 + d_c9_104__p*tmp562 + d_c9_107__p*tmp562 + d_c9_23__p*tmp619 + d_c9_35__p*tmp618 + d_c9_44__p*tmp620 + d_c9_50__p*tmp621 + d_c9_54__p*tmp622 + d_c9_58__p*tmp623 + d_c9_60__p*tmp624 + d_c9_63__p*tmp625 + d_c9_66__p*tmp626 + d_c9_69__p*tmp627 + d_c9_99__p*tmp563
    d_Z_fuselage__q = d_c9_100__q*tmp560 + d_c9_103__q*tmp548 + d_c9_104__q*tmp562 + d_c9_107__q*tmp562 + d_c9_23__q*tmp619 + d_c9_35__q*tmp618 + d_c9_44__q*tmp620 + d_c9_50__q*tmp621 + d_c9_54__q*tmp622 + d_c9_58__q*tmp623 + d_c9_60__q*tmp624 + d_c9_63__q*tmp625 + d_c9_66__q*tmp626 + d_c9_69__q*tmp627 + d_c9_99__q*tmp563
    d_Z_fuselage__r = d_c9_100__r*tmp560 + d_c9_103__r*tmp548 + d_c9_104__r*tmp562 + d_c9_107__r*tmp562 + d_c9_23__r*tmp619 + d_c9_35__r*tmp618 + d_c9_44__r*tmp620 + d_c9_50__r*tmp621 + d_c9_54__r*tmp622 + d_c9_58__r*tmp623 + d_c9_60__r*tmp624 + d_c9_63__r*tmp625 + d_c9_66__r*tmp626 + d_c9_69__r*tmp627 + d_c9_99__r*tmp563
    d_Z_fuselage__Phi = d_c9_100__Phi*tmp560 + d_c9_103__Phi*tmp548 + d_c9_104__Phi*tmp562 + d_c9_107__Phi*tmp562 + d_c9_23__Phi*tmp619 + d_c9_35__Phi*tmp618 + d_c9_44__Phi*tmp620 + d_c9_50__Phi*tmp621 + d_c9_54__Phi*tmp622 + d_c9_58__Phi*tmp623 + d_c9_60__Phi*tmp624 + d_c9_63__Phi*tmp625 + d_c9_66__Phi*tmp626 + d_c9_69__Phi*tmp627 + d_c9_99__Phi*tmp563
    d_Z_fuselage__Theta = d_c9_100__Theta*tmp560 + d_c9_103__Theta*tmp548 + d_c9_104__Theta*tmp562 + d_c9_107__Theta*tmp562 + d_c9_23__Theta*tmp619 + d_c9_35__Theta*tmp618 + d_c9_44__Theta*tmp620 + d_c9_50__Theta*tmp621 + d_c9_54__Theta*tmp622 + d_c9_58__Theta*tmp623 + d_c9_60__Theta*tmp624 + d_c9_63__Theta*tmp625 + d_c9_66__Theta*tmp626 + d_c9_69__Theta*tmp627 + d_c9_99__Theta*tmp563
    d_Z_fuselage__Psi = d_c9_100__Psi*tmp560 + d_c9_103__Psi*tmp548 + d_c9_104__Psi*tmp562 + d_c9_107__Psi*tmp562 + d_c9_23__Psi*tmp619 + d_c9_35__Psi*tmp618 + d_c9_44__Psi*tmp620 + d_c9_50__Psi*tmp621 + d_c9_54__Psi*tmp622 + d_c9_58__Psi*tmp623 + d_c9_60__Psi*tmp624 + d_c9_63__Psi*tmp625 + d_c9_66__Psi*tmp626 + d_c9_69__Psi*tmp627 + d_c9_99__Psi*tmp563
    d_Z_fuselage__z_E = d_c9_103__z_E*tmp548 + tmp580*(c9_100 + c9_35*tmp617 + tmp616)
    d_Z_fuselage__lambda_0 = d_c9_100__lambda_0*tmp560 + d_c9_103__lambda_0*tmp548 + d_c9_104__lambda_0*tmp562 + d_c9_107__lambda_0*tmp562 + d_c9_23__lambda_0*tmp619 + d_c9_35__lambda_0*tmp618 + d_c9_44__lambda_0*tmp620 + d_c9_50__lambda_0*tmp621 + d_c9_54__lambda_0*tmp622 + d_c9_58__lambda_0*tmp623 + d_c9_60__lambda_0*tmp624 + d_c9_63__lambda_0*tmp625 + d_c9_66__lambda_0*tmp626 + d_c9_69__lambda_0*tmp627 + d_c9_99__lambda_0*tmp563
    d_Z_fuselage__Omega = d_c9_100__Omega*tmp560 + d_c9_103__Omega*tmp548 + d_c9_104__Omega*tmp562 + d_c9_107__Omega*tmp562 + d_c9_23__Omega*tmp619 + d_c9_35__Omega*tmp618 + d_c9_44__Omega*tmp620 + d_c9_50__Omega*tmp621 + d_c9_54__Omega*tmp622 + d_c9_58__Omega*tmp623 + d_c9_60__Omega*tmp624 + d_c9_63__Omega*tmp625 + d_c9_66__Omega*tmp626 + d_c9_69__Omega*tmp627 + d_c9_99__Omega*tmp563
    d_M_fuselage__u = d_c9_110__u*tmp548 + d_c9_112__u*tmp562 + d_c9_23__u*tmp639 + d_c9_35__u*tmp638 + d_c9_44__u*tmp640 + d_c9_50__u*tmp641 + d_c9_54__u*tmp642 + d_c9_58__u*tmp643 + d_c9_60__u*tmp644 + d_c9_63__u*tmp645 + d_c9_66__u*tmp646 + d_c9_69__u*tmp647
    d_M_fuselage__v = d_c9_110__v*tmp548 + d_c9_112__v*tmp562 + d_c9_23__v*tmp639 + d_c9_35__v*tmp638 + d_c9_44__v*tmp640 + d_c9_50__v*tmp641 + d_c9_54__v*tmp642 + d_c9_58__v*tmp643 + d_c9_60__v*tmp644 + d_c9_63__v*tmp645 + d_c9_66__v*tmp646 + d_c9_69__v*tmp647
    d_M_fuselage__w = d_c9_110__w*tmp548 + d_c9_112__w*tmp562 + d_c9_23__w*tmp639 + d_c9_35__w*tmp638 + d_c9_44__w*tmp640 + d_c9_50__w*tmp641 + d_c9_54__w*tmp642 + d_c9_58__w*tmp643 + d_c9_60__w*tmp644 + d_c9_63__w*tmp645 + d_c9_66__w*tmp646 + d_c9_69__w*tmp647
    d_M_fuselage__p = d_c9_110__p*tmp548 + d_c9_112__p*tmp562 + d_c9_23__p*tmp639 + d_c9_35__p*tmp638 + d_c9_44__p*tmp640 + d_c9_50__p*tmp641 + d_c9_54__p*tmp642 + d_c9_58__p*tmp643 + d_c9_60__p*tmp644 + d_c9_63__p*tmp645 + d_c9_66__p*tmp646 + d_c9_69__p*tmp647
    d_M_fuselage__q = d_c9_110__q*tmp548 + d_c9_112__q*tmp562 + d_c9_23__q*tmp639 + d_c9_35__q*tmp638 + d_c9_44__q*tmp640 + d_c9_50__q*tmp641 + d_c9_54__q*tmp642 + d_c9_58__q*tmp643 + d_c9_60__q*tmp644 + d_c9_63__q*tmp645 + d_c9_66__q*tmp646 + d_c9_69__q*tmp647
    d_M_fuselage__r = d_c9_110__r*tmp548 + d_c9_112__r*tmp562 + d_c9_23__r*tmp639 + d_c9_35__r*tmp638 + d_c9_44__r*tmp640 + d_c9_50__r*tmp641 + d_c9_54__r*tmp642 + d_c9_58__r*tmp643 + d_c9_60__r*tmp644 + d_c9_63__r*tmp645 + d_c9_66__r*tmp646 + d_c9_69__r*tmp647
    d_M_fuselage__Phi = d_c9_110__Phi*tmp548 + d_c9_112__Phi*tmp562 + d_c9_23__Phi*tmp639 + d_c9_35__Phi*tmp638 + d_c9_44__Phi*tmp640 + d_c9_50__Phi*tmp641 + d_c9_54__Phi*tmp642 + d_c9_58__Phi*tmp643 + d_c9_60__Phi*tmp644 + d_c9_63__Phi*tmp645 + d_c9_66__Phi*tmp646 + d_c9_69__Phi*tmp647
    d_M_fuselage__Theta = d_c9_110__Theta*tmp548 + d_c9_112__Theta*tmp562 + d_c9_23__Theta*tmp639 + d_c9_35__Theta*tmp638 + d_c9_44__Theta*tmp640 + d_c9_50__Theta*tmp641 + d_c9_54__Theta*tmp642 + d_c9_58__Theta*tmp643 + d_c9_60__Theta*tmp644 + d_c9_63__Theta*tmp645 + d_c9_66__Theta*tmp646 + d_c9_69__Theta*tmp647
    d_M_fuselage__Psi = d_c9_110__Psi*tmp548 + d_c9_112__Psi*tmp562 + d_c9_23__Psi*tmp639 + d_c9_35__Psi*tmp638 + d_c9_44__Psi*tmp640 + d_c9_50__Psi*tmp641 + d_c9_54__Psi*tmp642 + d_c9_58__Psi*tmp643 + d_c9_60__Psi*tmp644 + d_c9_63__Psi*tmp645 + d_c9_66__Psi*tmp646 + d_c9_69__Psi*tmp647
    d_M_fuselage__z_E = d_c9_110__z_E*tmp548 + tmp580*(c9_112 + c9_35*tmp637)
    d_M_fuselage__lambda_0 = d_c9_110__lambda_0*tmp548 + d_c9_112__lambda_0*tmp562 + d_c9_23__lambda_0*tmp639 + d_c9_35__lambda_0*tmp638 + d_c9_44__lambda_0*tmp640 + d_c9_50__lambda_0*tmp641 + d_c9_54__lambda_0*tmp642 + d_c9_58__lambda_0*tmp643 + d_c9_60__lambda_0*tmp644 + d_c9_63__lambda_0*tmp645 + d_c9_66__lambda_0*tmp646 + d_c9_69__lambda_0*tmp647
    d_M_fuselage__Omega = d_c9_110__Omega*tmp548 + d_c9_112__Omega*tmp562 + d_c9_23__Omega*tmp639 + d_c9_35__Omega*tmp638 + d_c9_44__Omega*tmp640 + d_c9_50__Omega*tmp641 + d_c9_54__Omega*tmp642 + d_c9_58__Omega*tmp643 + d_c9_60__Omega*tmp644 + d_c9_63__Omega*tmp645 + d_c9_66__Omega*tmp646 + d_c9_69__Omega*tmp647
    d_N_fuselage__u = d_c9_115__u*tmp548 + d_c9_117__u*tmp562 + d_c9_23__u*tmp659 + d_c9_35__u*tmp658 + d_c9_80__u*tmp660 + d_c9_82__u*tmp661 + d_c9_84__u*tmp662 + d_c9_86__u*tmp663 + d_c9_89__u*tmp664 + d_c9_91__u*tmp665 + d_c9_93__u*tmp666 + d_c9_95__u*tmp667
    d_N_fuselage__v = d_c9_115__v*tmp548 + d_c9_117__v*tmp562 + d_c9_23__v*tmp659 + d_c9_35__v*tmp658 + d_c9_80__v*tmp660 + d_c9_82__v*tmp661 + d_c9_84__v*tmp662 + d_c9_86__v*tmp663 + d_c9_89__v*tmp664 + d_c9_91__v*tmp665 + d_c9_93__v*tmp666 + d_c9_95__v*tmp667
    d_N_fuselage__w = d_c9_115__w*tmp548 + d_c9_117__w*tmp562 + d_c9_23__w*tmp659 + d_c9_35__w*tmp658 + d_c9_80__w*tmp660 + d_c9_82__w*tmp661 + d_c9_84__w*tmp662 + d_c9_86__w*tmp663 + d_c9_89__w*tmp664 + d_c9_91__w*tmp665 + d_c9_93__w*tmp666 + d_c9_95__w*tmp667
    d_N_fuselage__p = d_c9_115__p*tmp548 + d_c9_117__p*tmp562 + d_c9_23__p*tmp659 + d_c9_35__p*tmp658 + d_c9_80__p*tmp660 + d_c9_82__p*tmp661 + d_c9_84__p*tmp662 + d_c9_86__p*tmp663 + d_c9_89__p*tmp664 + d_c9_91__p*tmp665 + d_c9_93__p*tmp666 + d_c9_95__p*tmp667
    d_N_fuselage__q = d_c9_115__q*tmp548 + d_c9_117__q*tmp562 + d_c9_23__q*tmp659 + d_c9_35__q*tmp658 + d_c9_80__q*tmp660 + d_c9_82__q*tmp661 + d_c9_84__q*tmp662 + d_c9_86__q*tmp663 + d_c9_89__q*tmp664 + d_c9_91__q*tmp665 + d_c9_93__q*tmp666 + d_c9_95__q*tmp667
    d_N_fuselage__r = d_c9_115__r*tmp548 + d_c9_117__r*tmp562 + d_c9_23__r*tmp659 + d_c9_35__r*tmp658 + d_c9_80__r*tmp660 + d_c9_82__r*tmp661 + d_c9_84__r*tmp662 + d_c9_86__r*tmp663 + d_c9_89__r*tmp664 + d_c9_91__r*tmp665 + d_c9_93__r*tmp666 + d_c9_95__r*tmp667
    d_N_fuselage__Phi = d_c9_115__Phi*tmp548 + d_c9_117__Phi*tmp562 + d_c9_23__Phi*tmp659 + d_c9_35__Phi*tmp658 + d_c9_80__Phi*tmp660 + d_c9_82__Phi*tmp661 + d_c9_84__Phi*tmp662 + d_c9_86__Phi*tmp663 + d_c9_89__Phi*tmp664 + d_c9_91__Phi*tmp665 + d_c9_93__Phi*tmp666 + d_c9_95__Phi*tmp667
    d_N_fuselage__Theta = d_c9_115__Theta*tmp548 + d_c9_117__Theta*tmp562 + d_c9_23__Theta*tmp659 + d_c9_35__Theta*tmp658 + d_c9_80__Theta*tmp660 + d_c9_82__Theta*tmp661 + d_c9_84__Theta*tmp662 + d_c9_86__Theta*tmp663 + d_c9_89__Theta*tmp664 + d_c9_91__Theta*tmp665 + d_c9_93__Theta*tmp666 + d_c9_95__Theta*tmp667
    d_N_fuselage__Psi = d_c9_115__Psi*tmp548 + d_c9_117__Psi*tmp562 + d_c9_23__Psi*tmp659 + d_c9_35__Psi*tmp658 + d_c9_80__Psi*tmp660 + d_c9_82__Psi*tmp661 + d_c9_84__Psi*tmp662 + d_c9_86__Psi*tmp663 + d_c9_89__Psi*tmp664 + d_c9_91__Psi*tmp665 + d_c9_93__Psi*tmp666 + d_c9_95__Psi*tmp667
    d_N_fuselage__z_E = d_c9_115__z_E*tmp548 + tmp580*(c9_117 + c9_35*tmp657)
    d_N_fuselage__lambda_0 = d_c9_115__lambda_0*tmp548 + d_c9_117__lambda_0*tmp562 + d_c9_23__lambda_0*tmp659 + d_c9_35__lambda_0*tmp658 + d_c9_80__lambda_0*tmp660 + d_c9_82__lambda_0*tmp661 + d_c9_84__lambda_0*tmp662 + d_c9_86__lambda_0*tmp663 + d_c9_89__lambda_0*tmp664 + d_c9_91__lambda_0*tmp665 + d_c9_93__lambda_0*tmp666 + d_c9_95__lambda_0*tmp667
    d_N_fuselage__Omega = d_c9_115__Omega*tmp548 + d_c9_117__Omega*tmp562 + d_c9_23__Omega*tmp659 + d_c9_35__Omega*tmp658 + d_c9_80__Omega*tmp660 + d_c9_82__Omega*tmp661 + d_c9_84__Omega*tmp662 + d_c9_86__Omega*tmp663 + d_c9_89__Omega*tmp664 + d_c9_91__Omega*tmp665 + d_c9_93__Omega*tmp666 + d_c9_95__Omega*tmp667
    d_Z_tailplane__u = -d_c9_137__u
    d_Z_tailplane__v = -d_c9_137__v
    d_Z_tailplane__w = -d_c9_137__w
    d_Z_tailplane__p = -d_c9_137__p
    d_Z_tailplane__q = -d_c9_137__q
    d_Z_tailplane__r = -d_c9_137__r
    d_Z_tailplane__Phi = -d_c9_137__Phi
    d_Z_tailplane__Theta = -d_c9_137__Theta
    d_Z_tailplane__Psi = -d_c9_137__Psi
    d_Z_tailplane__z_E = -d_c9_137__z_E
    d_Z_tailplane__lambda_0 = -d_c9_137__lambda_0
    d_Z_tailplane__Omega = -d_c9_137__Omega
    d_M_tailplane__u = -d_c9_137__u*l_tp
    d_M_tailplane__v = -d_c9_137__v*l_tp
    d_M_tailplane__w = -d_c9_137__w*l_tp
    d_M_tailplane__p = -d_c9_137__p*l_tp
    d_M_tailplane__q = -d_c9_137__q*l_tp
    d_M_tailplane__r = -d_c9_137__r*l_tp
    d_M_tailplane__Phi = -d_c9_137__Phi*l_tp
    d_M_tailplane__Theta = -d_c9_137__Theta*l_tp
    d_M_tailplane__Psi = -d_c9_137__Psi*l_tp
    d_M_tailplane__z_E = -d_c9_137__z_E*l_tp
    d_M_tailplane__lambda_0 = -d_c9_137__lambda_0*l_tp
    d_M_tailplane__Omega = -d_c9_137__Omega*l_tp
    d_Y_fin__u = -d_c9_152__u
    d_Y_fin__v = -d_c9_152__v
    d_Y_fin__p = -d_c9_152__p
    d_Y_fin__q = -d_c9_152__q
    d_Y_fin__r = -d_c9_152__r
    d_Y_fin__Phi = -d_c9_152__Phi
    d_Y_fin__Theta = -d_c9_152__Theta
    d_Y_fin__Psi = -d_c9_152__Psi
    d_Y_fin__z_E = -d_c9_152__z_E
    d_L_fin__u = -d_c9_152__u*h_fn
    d_L_fin__v = -d_c9_152__v*h_fn
    d_L_fin__p = -d_c9_152__p*h_fn
    d_L_fin__q = -d_c9_152__q*h_fn
    d_L_fin__r = -d_c9_152__r*h_fn
    d_L_fin__Phi = -d_c9_152__Phi*h_fn
    d_L_fin__Theta = -d_c9_152__Theta*h_fn
    d_L_fin__Psi = -d_c9_152__Psi*h_fn
    d_L_fin__z_E = -d_c9_152__z_E*h_fn
    d_N_fin__u = d_c9_152__u*l_fn
    d_N_fin__v = d_c9_152__v*l_fn
    d_N_fin__p = d_c9_152__p*l_fn
    d_N_fin__q = d_c9_152__q*l_fn
    d_N_fin__r = d_c9_152__r*l_fn
    d_N_fin__Phi = d_c9_152__Phi*l_fn
    d_N_fin__Theta = d_c9_152__Theta*l_fn
    d_N_fin__Psi = d_c9_152__Psi*l_fn
    d_N_fin__z_E = d_c9_152__z_E*l_fn
    # --- stage: c10_0, c10_1, c10_2, c10_3, c10_4, c10_5
    c10_0 = math.cos(Psi)
    c10_1 = math.cos(Theta)
    c10_2 = math.sin(Psi)
    c10_3 = math.sin(Theta)
    c10_4 = math.cos(Phi)
    c10_5 = math.sin(Phi)
    # --- stage: c10_6, c10_7, c10_8
    c10_6 = c10_0*c10_5
    c10_7 = c10_0*c10_4
    c10_8 = c10_2*c10_5
    # --- stage: d_c10_0__Psi, d_c10_1__Theta, d_c10_2__Psi, d_c10_3__Theta, d_c10_4__Phi, d_c10_5__Phi
    d_c10_0__Psi = -math.sin(Psi)
    d_c10_1__Theta = -math.sin(Theta)
    d_c10_2__Psi = math.cos(Psi)
    d_c10_3__Theta = math.cos(Theta)
    d_c10_4__Phi = -math.sin(Phi)
    d_c10_5__Phi = math.cos(Phi)
    # --- stage: d_c10_6__Phi, d_c10_6__Psi, d_c10_7__Phi, d_c10_7__Psi, d_c10_8__Phi, d_c10_8__Psi
    d_c10_6__Phi = c10_0*d_c10_5__Phi
    d_c10_6__Psi = c10_5*d_c10_0__Psi
    d_c10_7__Phi = c10_0*d_c10_4__Phi
    d_c10_7__Psi = c10_4*d_c10_0__Psi
    d_c10_8__Phi = c10_2*d_c10_5__Phi
    d_c10_8__Psi = c10_5*d_c10_2__Psi
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    tmp668 = c10_2*c10_4
    C_11 = c10_0*c10_1
    C_12 = c10_1*c10_2
    C_13 = -c10_3
    C_21 = c10_3*c10_6 - tmp668
    C_22 = c10_3*c10_8 + c10_7
    C_23 = c10_1*c10_5
    C_31 = c10_3*c10_7 + c10_8
    C_32 = c10_3*tmp668 - c10_6
    C_33 = c10_1*c10_4
    # --- stage: d_C_11__Theta, d_C_11__Psi, d_C_12__Theta, d_C_12__Psi, d_C_13__Theta, d_C_21__Phi, ... (21 entries)
    tmp669 = c10_2*d_c10_4__Phi
    tmp670 = c10_4*d_c10_2__Psi
    d_C_11__Theta = c10_0*d_c10_1__Theta
    d_C_11__Psi = c10_1*d_c10_0__Psi
    d_C_12__Theta = c10_2*d_c10_1__Theta
    d_C_12__Psi = c10_1*d_c10_2__Psi
    d_C_13__Theta = -d_c10_3__Theta
    d_C_21__Phi = c10_3*d_c10_6__Phi - tmp669
    d_C_21__Theta = c10_6*d_c10_3__Theta
    d_C_21__Psi = c10_3*d_c10_6__Psi - tmp670
    d_C_22__Phi = c10_3*d_c10_8__Phi + d_c10_7__Phi
    d_C_22__Theta = c10_8*d_c10_3__Theta
    d_C_22__Psi = c10_3*d_c10_8__Psi + d_c10_7__Psi
    d_C_23__Phi = c10_1*d_c10_5__Phi
    d_C_23__Theta = c10_5*d_c10_1__Theta
    d_C_31__Phi = c10_3*d_c10_7__Phi + d_c10_8__Phi
    d_C_31__Theta = c10_7*d_c10_3__Theta
    d_C_31__Psi = c10_3*d_c10_7__Psi + d_c10_8__Psi
    d_C_32__Phi = c10_3*tmp669 - d_c10_6__Phi
    d_C_32__Theta = c10_2*c10_4*d_c10_3__Theta
    d_C_32__Psi = c10_3*tmp670 - d_c10_6__Psi
    d_C_33__Phi = c10_1*d_c10_4__Phi
    d_C_33__Theta = c10_4*d_c10_1__Theta
    # --- stage: c11_0
    c11_0 = h_G + z_E
    # --- stage: c11_1
    c11_1 = C_13*x_c1 + C_23*y_c1 + C_33*z_c1 + c11_0
    # --- stage: c11_2, c11_3
    c11_2 = C_c1*(C_13*(q*z_c1 - r*y_c1 + u) + C_23*(-p*z_c1 + r*x_c1 + v) + C_33*(p*y_c1 - q*x_c1 + w)) + K_c1*c11_1
    c11_3 = C_13*x_c2 + C_23*y_c2 + C_33*z_c2 + c11_0
    # --- stage: c11_4, c11_5
    c11_4 = C_c2*(C_13*(q*z_c2 - r*y_c2 + u) + C_23*(-p*z_c2 + r*x_c2 + v) + C_33*(p*y_c2 - q*x_c2 + w)) + K_c2*c11_3
    c11_5 = C_13*x_c3 + C_23*y_c3 + C_33*z_c3 + c11_0
    # --- stage: c11_6, c11_7
    c11_6 = C_c3*(C_13*(q*z_c3 - r*y_c3 + u) + C_23*(-p*z_c3 + r*x_c3 + v) + C_33*(p*y_c3 - q*x_c3 + w)) + K_c3*c11_5
    c11_7 = C_13*x_c4 + C_23*y_c4 + C_33*z_c4 + c11_0
    # --- stage: c11_8
    c11_8 = C_c4*(C_13*(q*z_c4 - r*y_c4 + u) + C_23*(-p*z_c4 + r*x_c4 + v) + C_33*(p*y_c4 - q*x_c4 + w)) + K_c4*c11_7
    # --- stage: d_c11_0__z_E, d_c11_1__Phi, d_c11_1__Theta
    d_c11_0__z_E = 1.0
    d_c11_1__Phi = d_C_23__Phi*y_c1 + d_C_33__Phi*z_c1
    d_c11_1__Theta = d_C_13__Theta*x_c1 + d_C_23__Theta*y_c1 + d_C_33__Theta*z_c1
    # --- stage: d_c11_1__z_E, d_c11_2__u, d_c11_2__v, d_c11_2__w, d_c11_2__p, d_c11_2__q, ... (9 entries)
    tmp671 = C_c1*(-p*z_c1 + r*x_c1 + v)
    tmp672 = C_c1*(p*y_c1 - q*x_c1 + w)
    d_c11_1__z_E = d_c11_0__z_E
    d_c11_2__u = C_13*C_c1
    d_c11_2__v = C_23*C_c1
    d_c11_2__w = C_33*C_c1
    d_c11_2__p = C_c1*(-C_23*z_c1 + C_33*y_c1)
    d_c11_2__q = C_c1*(C_13*z_c1 - C_33*x_c1)
    d_c11_2__r = C_c1*(-C_13*y_c1 + C_23*x_c1)
    d_c11_2__Phi = K_c1*d_c11_1__Phi + d_C_23__Phi*tmp671 + d_C_33__Phi*tmp672
    d_c11_2__Theta = C_c1*d_C_13__Theta*(q*z_c1 - r*y_c1 + u) + K_c1*d_c11_1__Theta + d_C_23__Theta*tmp671 + d_C_33__Theta*tmp672
    # --- stage: d_c11_2__z_E, d_c11_3__Phi, d_c11_3__Theta, d_c11_3__z_E, d_c11_4__u, d_c11_4__v, ... (10 entries)
    d_c11_2__z_E = K_c1*d_c11_1__z_E
    d_c11_3__Phi = d_C_23__Phi*y_c2 + d_C_33__Phi*z_c2
    d_c11_3__Theta = d_C_13__Theta*x_c2 + d_C_23__Theta*y_c2 + d_C_33__Theta*z_c2
    d_c11_3__z_E = d_c11_0__z_E
    d_c11_4__u = C_13*C_c2
    d_c11_4__v = C_23*C_c2
    d_c11_4__w = C_33*C_c2
    d_c11_4__p = C_c2*(-C_23*z_c2 + C_33*y_c2)
    d_c11_4__q = C_c2*(C_13*z_c2 - C_33*x_c2)
    d_c11_4__r = C_c2*(-C_13*y_c2 + C_23*x_c2)
    # --- stage: d_c11_4__Phi, d_c11_4__Theta, d_c11_4__z_E, d_c11_5__Phi, d_c11_5__Theta, d_c11_5__z_E, ... (12 entries)
    tmp673 = C_c2*(-p*z_c2 + r*x_c2 + v)
    tmp674 = C_c2*(p*y_c2 - q*x_c2 + w)
    d_c11_4__Phi = K_c2*d_c11_3__Phi + d_C_23__Phi*tmp673 + d_C_33__Phi*tmp674
    d_c11_4__Theta = C_c2*d_C_13__Theta*(q*z_c2 - r*y_c2 + u) + K_c2*d_c11_3__Theta + d_C_23__Theta*tmp673 + d_C_33__Theta*tmp674
    d_c11_4__z_E = K_c2*d_c11_3__z_E
    d_c11_5__Phi = d_C_23__Phi*y_c3 + d_C_33__Phi*z_c3
    d_c11_5__Theta = d_C_13__Theta*x_c3 + d_C_23__Theta*y_c3 + d_C_33__Theta*z_c3
    d_c11_5__z_E = d_c11_0__z_E
    d_c11_6__u = C_13*C_c3
    d_c11_6__v = C_23*C_c3
    d_c11_6__w = C_33*C_c3
    d_c11_6__p = C_c3*(-C_23*z_c3 + C_33*y_c3)
    d_c11_6__q = C_c3*(C_13*z_c3 - C_33*x_c3)
    d_c11_6__r = C_c3*(-C_13*y_c3 + C_23*x_c3)
    # --- stage: d_c11_6__Phi, d_c11_6__Theta, d_c11_6__z_E, d_c11_7__Phi, d_c11_7__Theta, d_c11_7__z_E, ... (12 entries)
    tmp675 = C_c3*(-p*z_c3 + r*x_c3 + v)
    tmp676 = C_c3*(p*y_c3 - q*x_c3 + w)
    d_c11_6__Phi = K_c3*d_c11_5__Phi + d_C_23__Phi*tmp675 + d_C_33__Phi*tmp676
    d_c11_6__Theta = C_c3*d_C_13__Theta*(q*z_c3 - r*y_c3 + u) + K_c3*d_c11_5__Theta + d_C_23__Theta*tmp675 + d_C_33__Theta*tmp676
    d_c11_6__z_E = K_c3*d_c11_5__z_E
    d_c11_7__Phi = d_C_23__Phi*y_c4 + d_C_33__Phi*z_c4
    d_c11_7__Theta = d_C_13__Theta*x_c4 + d_C_23__Theta*y_c4 + d_C_33__Theta*z_c4
    d_c11_7__z_E = d_c11_0__z_E
    d_c11_8__u = C_13*C_c4
    d_c11_8__v = C_23*C_c4
    d_c11_8__w = C_33*C_c4
    d_c11_8__p = C_c4*(-C_23*z_c4 + C_33*y_c4)
    d_c11_8__q = C_c4*(C_13*z_c4 - C_33*x_c4)
    d_c11_8__r = C_c4*(-C_13*y_c4 + C_23*x_c4)
    # --- stage: d_c11_8__Phi, d_c11_8__Theta, d_c11_8__z_E
    tmp677 = C_c4*(-p*z_c4 + r*x_c4 + v)
    tmp678 = C_c4*(p*y_c4 - q*x_c4 + w)
    d_c11_8__Phi = K_c4*d_c11_7__Phi + d_C_23__Phi*tmp677 + d_C_33__Phi*tmp678
    d_c11_8__Theta = C_c4*d_C_13__Theta*(q*z_c4 - r*y_c4 + u) + K_c4*d_c11_7__Theta + d_C_23__Theta*tmp677 + d_C_33__Theta*tmp678
    d_c11_8__z_E = K_c4*d_c11_7__z_E
    # --- stage: F_n1, F_n2, F_n3, F_n4
    F_n1 = ((0.0) if (c11_1 <= 0.0) or (c11_2 <= 0.0) else (c11_2))
    F_n2 = ((0.0) if (c11_3 <= 0.0) or (c11_4 <= 0.0) else (c11_4))
    F_n3 = ((0.0) if (c11_5 <= 0.0) or (c11_6 <= 0.0) else (c11_6))
    F_n4 = ((0.0) if (c11_7 <= 0.0) or (c11_8 <= 0.0) else (c11_8))
    # --- stage: d_F_n1__u, d_F_n1__v, d_F_n1__w, d_F_n1__p, d_F_n1__q, d_F_n1__r, ... (36 entries)
    tmp679 = ((0.0) if (c11_1 <= 0.0) or (c11_2 <= 0.0) else (1.0))
    tmp680 = ((0.0) if (c11_3 <= 0.0) or (c11_4 <= 0.0) else (1.0))
    tmp681 = ((0.0) if (c11_5 <= 0.0) or (c11_6 <= 0.0) else (1.0))
    tmp682 = ((0.0) if (c11_7 <= 0.0) or (c11_8 <= 0.0) else (1.0))
    d_F_n1__u = d_c11_2__u*tmp679
    d_F_n1__v = d_c11_2__v*tmp679
    d_F_n1__w = d_c11_2__w*tmp679
    d_F_n1__p = d_c11_2__p*tmp679
    d_F_n1__q = d_c11_2__q*tmp679
    d_F_n1__r = d_c11_2__r*tmp679
    d_F_n1__Phi = d_c11_2__Phi*tmp679
    d_F_n1__Theta = d_c11_2__Theta*tmp679
    d_F_n1__z_E = d_c11_2__z_E*tmp679
    d_F_n2__u = d_c11_4__u*tmp680
    d_F_n2__v = d_c11_4__v*tmp680
    d_F_n2__w = d_c11_4__w*tmp680
    d_F_n2__p = d_c11_4__p*tmp680
    d_F_n2__q = d_c11_4__q*tmp680
    d_F_n2__r = d_c11_4__r*tmp680
    d_F_n2__Phi = d_c11_4__Phi*tmp680
    d_F_n2__Theta = d_c11_4__Theta*tmp680
    d_F_n2__z_E = d_c11_4__z_E*tmp680
    d_F_n3__u = d_c11_6__u*tmp681
    d_F_n3__v = d_c11_6__v*tmp681
    d_F_n3__w = d_c11_6__w*tmp681
    d_F_n3__p = d_c11_6__p*tmp681
    d_F_n3__q = d_c11_6__q*tmp681
    d_F_n3__r = d_c11_6__r*tmp681
    d_F_n3__Phi = d_c11_6__Phi*tmp681
    d_F_n3__Theta = d_c11_6__Theta*tmp681
    d_F_n3__z_E = d_c11_6__z_E*tmp681
    d_F_n4__u = d_c11_8__u*tmp682
    d_F_n4__v = d_c11_8__v*tmp682
    d_F_n4__w = d_c11_8__w*tmp682
    d_F_n4__p = d_c11_8__p*tmp682
    d_F_n4__q = d_c11_8__q*tmp682
    d_F_n4__r = d_c11_8__r*tmp682
    d_F_n4__Phi = d_c11_8__Phi*tmp682
    d_F_n4__Theta = d_c11_8__Theta*tmp682
    d_F_n4__z_E = d_c11_8__z_E*tmp682
    # --- stage: Phi_fb, Theta_fb
    (
        Phi_fb, Theta_fb,
    ) = _stage_Phi_fb(
        Phi, Theta,
    )
    # --- stage: d_Phi_fb__Phi, d_Theta_fb__Theta
    d_Phi_fb__Phi = 1.0
    d_Theta_fb__Theta = 1.0
    # --- stage: c13_0, c13_1, c13_2
    c13_0 = math.cos(gamma_s)
    c13_1 = (R*R*R*R)
    c13_2 = (Omega*Omega)
    # --- stage: c13_3
    c13_3 = math.pi*c13_2*rho
    # --- stage: c13_4
    c13_4 = c13_1*c13_3
    # --- stage: c13_5, c13_6
    c13_5 = c13_0*c13_4
    c13_6 = math.sin(gamma_s)
    # --- stage: c13_7, c13_8, c13_9, c13_10
    c13_7 = C_H*c13_5 - math.pi*C_T*c13_1*c13_2*c13_6*rho
    c13_8 = q*z_c1 - r*y_c1 + u
    c13_9 = -p*z_c1 + r*x_c1 + v
    c13_10 = p*y_c1 - q*x_c1 + w
    # --- stage: c13_11, c13_12, c13_13
    c13_11 = C_11*c13_8 + C_21*c13_9 + C_31*c13_10
    c13_12 = (V_c*V_c)
    c13_13 = C_12*c13_8 + C_22*c13_9 + C_32*c13_10
    # --- stage: c13_14
    c13_14 = F_n1*mu_c1/math.sqrt((c13_11*c13_11) + c13_12 + (c13_13*c13_13))
    # --- stage: c13_15, c13_16
    c13_15 = c13_11*c13_14
    c13_16 = c13_13*c13_14
    # --- stage: c13_17, c13_18, c13_19, c13_20
    c13_17 = C_11*c13_15 + C_12*c13_16 + C_13*F_n1
    c13_18 = q*z_c2 - r*y_c2 + u
    c13_19 = -p*z_c2 + r*x_c2 + v
    c13_20 = p*y_c2 - q*x_c2 + w
    # --- stage: c13_21, c13_22
    c13_21 = C_11*c13_18 + C_21*c13_19 + C_31*c13_20
    c13_22 = C_12*c13_18 + C_22*c13_19 + C_32*c13_20
    # --- stage: c13_23
    c13_23 = F_n2*mu_c2/math.sqrt(c13_12 + (c13_21*c13_21) + (c13_22*c13_22))
    # --- stage: c13_24, c13_25
    c13_24 = c13_21*c13_23
    c13_25 = c13_22*c13_23
    # --- stage: c13_26, c13_27, c13_28, c13_29
    c13_26 = C_11*c13_24 + C_12*c13_25 + C_13*F_n2
    c13_27 = q*z_c3 - r*y_c3 + u
    c13_28 = -p*z_c3 + r*x_c3 + v
    c13_29 = p*y_c3 - q*x_c3 + w
    # --- stage: c13_30, c13_31
    c13_30 = C_11*c13_27 + C_21*c13_28 + C_31*c13_29
    c13_31 = C_12*c13_27 + C_22*c13_28 + C_32*c13_29
    # --- stage: c13_32
    c13_32 = F_n3*mu_c3/math.sqrt(c13_12 + (c13_30*c13_30) + (c13_31*c13_31))
    # --- stage: c13_33, c13_34
    c13_33 = c13_30*c13_32
    c13_34 = c13_31*c13_32
    # --- stage: c13_35, c13_36, c13_37, c13_38
    c13_35 = C_11*c13_33 + C_12*c13_34 + C_13*F_n3
    c13_36 = q*z_c4 - r*y_c4 + u
    c13_37 = -p*z_c4 + r*x_c4 + v
    c13_38 = p*y_c4 - q*x_c4 + w
    # --- stage: c13_39, c13_40
    c13_39 = C_11*c13_36 + C_21*c13_37 + C_31*c13_38
    c13_40 = C_12*c13_36 + C_22*c13_37 + C_32*c13_38
    # --- stage: c13_41
    c13_41 = F_n4*mu_c4/math.sqrt(c13_12 + (c13_39*c13_39) + (c13_40*c13_40))
    # --- stage: c13_42, c13_43
    c13_42 = c13_39*c13_41
    c13_43 = c13_40*c13_41
    # --- stage: c13_44, c13_45, c13_46, c13_47, c13_48, c13_49, ... (13 entries)
    c13_44 = C_11*c13_42 + C_12*c13_43 + C_13*F_n4
    c13_45 = (R_T*R_T*R_T*R_T)
    c13_46 = (g_T*g_T)
    c13_47 = 1.0 - k_fin
    c13_48 = C_21*c13_15 + C_22*c13_16 + C_23*F_n1
    c13_49 = C_21*c13_24 + C_22*c13_25 + C_23*F_n2
    c13_50 = C_21*c13_33 + C_22*c13_34 + C_23*F_n3
    c13_51 = C_21*c13_42 + C_22*c13_43 + C_23*F_n4
    c13_52 = C_H*c13_4*c13_6 + C_T*c13_5
    c13_53 = C_31*c13_15 + C_32*c13_16 + C_33*F_n1
    c13_54 = C_31*c13_24 + C_32*c13_25 + C_33*F_n2
    c13_55 = C_31*c13_33 + C_32*c13_34 + C_33*F_n3
    c13_56 = C_31*c13_42 + C_32*c13_43 + C_33*F_n4
    # --- stage: c13_57, c13_58, c13_59, c13_60, c13_61, c13_62, ... (15 entries)
    c13_57 = -c13_53
    c13_58 = -c13_54
    c13_59 = -c13_55
    c13_60 = -c13_56
    c13_61 = -c13_48
    c13_62 = -c13_49
    c13_63 = -c13_50
    c13_64 = -c13_51
    c13_65 = s_Omega*(-Q_T*g_T + Q_e)
    c13_66 = C_Y*c13_4
    c13_67 = C_TT*c13_3*c13_45*c13_46*c13_47*eta_T
    c13_68 = -c13_17
    c13_69 = -c13_26
    c13_70 = -c13_35
    c13_71 = -c13_44
    # --- stage: d_c13_2__Omega, d_c13_3__z_E
    d_c13_2__Omega = 2.0*Omega
    d_c13_3__z_E = math.pi*c13_2*d_rho__z_E
    # --- stage: d_c13_3__Omega, d_c13_4__z_E
    d_c13_3__Omega = math.pi*d_c13_2__Omega*rho
    d_c13_4__z_E = c13_1*d_c13_3__z_E
    # --- stage: d_c13_4__Omega, d_c13_5__z_E
    d_c13_4__Omega = c13_1*d_c13_3__Omega
    d_c13_5__z_E = c13_0*d_c13_4__z_E
    # --- stage: d_c13_5__Omega, d_c13_7__u, d_c13_7__v, d_c13_7__w, d_c13_7__p, d_c13_7__q, ... (20 entries)
    tmp683 = math.pi*c13_1*c13_2*c13_6
    tmp684 = rho*tmp683
    d_c13_5__Omega = c13_0*d_c13_4__Omega
    d_c13_7__u = c13_5*d_C_H__u - d_C_T__u*tmp684
    d_c13_7__v = c13_5*d_C_H__v - d_C_T__v*tmp684
    d_c13_7__w = c13_5*d_C_H__w - d_C_T__w*tmp684
    d_c13_7__p = c13_5*d_C_H__p - d_C_T__p*tmp684
    d_c13_7__q = c13_5*d_C_H__q - d_C_T__q*tmp684
    d_c13_7__r = c13_5*d_C_H__r - d_C_T__r*tmp684
    d_c13_7__Phi = c13_5*d_C_H__Phi - d_C_T__Phi*tmp684
    d_c13_7__Theta = c13_5*d_C_H__Theta - d_C_T__Theta*tmp684
    d_c13_7__Psi = c13_5*d_C_H__Psi - d_C_T__Psi*tmp684
    d_c13_7__z_E = C_H*d_c13_5__z_E - C_T*d_rho__z_E*tmp683
    d_c13_7__beta_0 = c13_5*d_C_H__beta_0
    d_c13_7__beta_1c = c13_5*d_C_H__beta_1c
    d_c13_7__beta_1s = c13_5*d_C_H__beta_1s
    d_c13_7__beta_0_dot = c13_5*d_C_H__beta_0_dot - d_C_T__beta_0_dot*tmp684
    d_c13_7__beta_1c_dot = c13_5*d_C_H__beta_1c_dot - d_C_T__beta_1c_dot*tmp684
    d_c13_7__beta_1s_dot = c13_5*d_C_H__beta_1s_dot - d_C_T__beta_1s_dot*tmp684
    d_c13_7__lambda_0 = c13_5*d_C_H__lambda_0 - d_C_T__lambda_0*tmp684
    d_c13_7__lambda_1s = c13_5*d_C_H__lambda_1s - d_C_T__lambda_1s*tmp684
    d_c13_7__lambda_1c = c13_5*d_C_H__lambda_1c - d_C_T__lambda_1c*tmp684
    # --- stage: d_c13_7__Omega, d_c13_7__theta_0, d_c13_7__theta_1s, d_c13_7__theta_1c, d_c13_8__u, d_c13_8__q, ... (13 entries)
    tmp685 = math.pi*c13_1*c13_6*rho
    tmp686 = c13_2*tmp685
    d_c13_7__Omega = C_H*d_c13_5__Omega - C_T*d_c13_2__Omega*tmp685 + c13_5*d_C_H__Omega - d_C_T__Omega*tmp686
    d_c13_7__theta_0 = c13_5*d_C_H__theta_0 - d_C_T__theta_0*tmp686
    d_c13_7__theta_1s = c13_5*d_C_H__theta_1s - d_C_T__theta_1s*tmp686
    d_c13_7__theta_1c = c13_5*d_C_H__theta_1c - d_C_T__theta_1c*tmp686
    d_c13_8__u = 1.0
    d_c13_8__q = z_c1
    d_c13_8__r = -y_c1
    d_c13_9__v = 1.0
    d_c13_9__p = -z_c1
    d_c13_9__r = x_c1
    d_c13_10__w = 1.0
    d_c13_10__p = y_c1
    d_c13_10__q = -x_c1
    # --- stage: d_c13_11__u, d_c13_11__v, d_c13_11__w, d_c13_11__p, d_c13_11__q, d_c13_11__r, ... (18 entries)
    d_c13_11__u = C_11*d_c13_8__u
    d_c13_11__v = C_21*d_c13_9__v
    d_c13_11__w = C_31*d_c13_10__w
    d_c13_11__p = C_21*d_c13_9__p + C_31*d_c13_10__p
    d_c13_11__q = C_11*d_c13_8__q + C_31*d_c13_10__q
    d_c13_11__r = C_11*d_c13_8__r + C_21*d_c13_9__r
    d_c13_11__Phi = c13_10*d_C_31__Phi + c13_9*d_C_21__Phi
    d_c13_11__Theta = c13_10*d_C_31__Theta + c13_8*d_C_11__Theta + c13_9*d_C_21__Theta
    d_c13_11__Psi = c13_10*d_C_31__Psi + c13_8*d_C_11__Psi + c13_9*d_C_21__Psi
    d_c13_13__u = C_12*d_c13_8__u
    d_c13_13__v = C_22*d_c13_9__v
    d_c13_13__w = C_32*d_c13_10__w
    d_c13_13__p = C_22*d_c13_9__p + C_32*d_c13_10__p
    d_c13_13__q = C_12*d_c13_8__q + C_32*d_c13_10__q
    d_c13_13__r = C_12*d_c13_8__r + C_22*d_c13_9__r
    d_c13_13__Phi = c13_10*d_C_32__Phi + c13_9*d_C_22__Phi
    d_c13_13__Theta = c13_10*d_C_32__Theta + c13_8*d_C_12__Theta + c13_9*d_C_22__Theta
    d_c13_13__Psi = c13_10*d_C_32__Psi + c13_8*d_C_12__Psi + c13_9*d_C_22__Psi
    # --- stage: d_c13_14__u, d_c13_14__v, d_c13_14__w, d_c13_14__p, d_c13_14__q, d_c13_14__r, ... (10 entries)
    tmp687 = (c13_11*c13_11) + c13_12 + (c13_13*c13_13)
    tmp688 = 1.0/math.sqrt(tmp687)
    tmp689 = F_n1*mu_c1/tmp687**(3.0/2.0)
    tmp690 = c13_11*tmp689
    tmp691 = c13_13*tmp689
    d_c13_14__u = d_F_n1__u*mu_c1*tmp688 - d_c13_11__u*tmp690 - d_c13_13__u*tmp691
    d_c13_14__v = d_F_n1__v*mu_c1*tmp688 - d_c13_11__v*tmp690 - d_c13_13__v*tmp691
    d_c13_14__w = d_F_n1__w*mu_c1*tmp688 - d_c13_11__w*tmp690 - d_c13_13__w*tmp691
    d_c13_14__p = d_F_n1__p*mu_c1*tmp688 - d_c13_11__p*tmp690 - d_c13_13__p*tmp691
    d_c13_14__q = d_F_n1__q*mu_c1*tmp688 - d_c13_11__q*tmp690 - d_c13_13__q*tmp691
    d_c13_14__r = d_F_n1__r*mu_c1*tmp688 - d_c13_11__r*tmp690 - d_c13_13__r*tmp691
    d_c13_14__Phi = d_F_n1__Phi*mu_c1*tmp688 - d_c13_11__Phi*tmp690 - d_c13_13__Phi*tmp691
    d_c13_14__Theta = d_F_n1__Theta*mu_c1*tmp688 - d_c13_11__Theta*tmp690 - d_c13_13__Theta*tmp691
    d_c13_14__Psi = -d_c13_11__Psi*tmp690 - d_c13_13__Psi*tmp691
    d_c13_14__z_E = d_F_n1__z_E*mu_c1*tmp688
    # --- stage: d_c13_15__u, d_c13_15__v, d_c13_15__w, d_c13_15__p, d_c13_15__q, d_c13_15__r, ... (20 entries)
    d_c13_15__u = c13_11*d_c13_14__u + c13_14*d_c13_11__u
    d_c13_15__v = c13_11*d_c13_14__v + c13_14*d_c13_11__v
    d_c13_15__w = c13_11*d_c13_14__w + c13_14*d_c13_11__w
    d_c13_15__p = c13_11*d_c13_14__p + c13_14*d_c13_11__p
    d_c13_15__q = c13_11*d_c13_14__q + c13_14*d_c13_11__q
    d_c13_15__r = c13_11*d_c13_14__r + c13_14*d_c13_11__r
    d_c13_15__Phi = c13_11*d_c13_14__Phi + c13_14*d_c13_11__Phi
    d_c13_15__Theta = c13_11*d_c13_14__Theta + c13_14*d_c13_11__Theta
    d_c13_15__Psi = c13_11*d_c13_14__Psi + c13_14*d_c13_11__Psi
    d_c13_15__z_E = c13_11*d_c13_14__z_E
    d_c13_16__u = c13_13*d_c13_14__u + c13_14*d_c13_13__u
    d_c13_16__v = c13_13*d_c13_14__v + c13_14*d_c13_13__v
    d_c13_16__w = c13_13*d_c13_14__w + c13_14*d_c13_13__w
    d_c13_16__p = c13_13*d_c13_14__p + c13_14*d_c13_13__p
    d_c13_16__q = c13_13*d_c13_14__q + c13_14*d_c13_13__q
    d_c13_16__r = c13_13*d_c13_14__r + c13_14*d_c13_13__r
    d_c13_16__Phi = c13_13*d_c13_14__Phi + c13_14*d_c13_13__Phi
    d_c13_16__Theta = c13_13*d_c13_14__Theta + c13_14*d_c13_13__Theta
    d_c13_16__Psi = c13_13*d_c13_14__Psi + c13_14*d_c13_13__Psi
    d_c13_16__z_E = c13_13*d_c13_14__z_E
    # --- stage: d_c13_17__u, d_c13_17__v, d_c13_17__w, d_c13_17__p, d_c13_17__q, d_c13_17__r, ... (19 entries)
    d_c13_17__u = C_11*d_c13_15__u + C_12*d_c13_16__u + C_13*d_F_n1__u
    d_c13_17__v = C_11*d_c13_15__v + C_12*d_c13_16__v + C_13*d_F_n1__v
    d_c13_17__w = C_11*d_c13_15__w + C_12*d_c13_16__w + C_13*d_F_n1__w
    d_c13_17__p = C_11*d_c13_15__p + C_12*d_c13_16__p + C_13*d_F_n1__p
    d_c13_17__q = C_11*d_c13_15__q + C_12*d_c13_16__q + C_13*d_F_n1__q
    d_c13_17__r = C_11*d_c13_15__r + C_12*d_c13_16__r + C_13*d_F_n1__r
    d_c13_17__Phi = C_11*d_c13_15__Phi + C_12*d_c13_16__Phi + C_13*d_F_n1__Phi
    d_c13_17__Theta = C_11*d_c13_15__Theta + C_12*d_c13_16__Theta + C_13*d_F_n1__Theta + F_n1*d_C_13__Theta + c13_15*d_C_11__Theta + c13_16*d_C_12__Theta
    d_c13_17__Psi = C_11*d_c13_15__Psi + C_12*d_c13_16__Psi + c13_15*d_C_11__Psi + c13_16*d_C_12__Psi
    d_c13_17__z_E = C_11*d_c13_15__z_E + C_12*d_c13_16__z_E + C_13*d_F_n1__z_E
    d_c13_18__u = 1.0
    d_c13_18__q = z_c2
    d_c13_18__r = -y_c2
    d_c13_19__v = 1.0
    d_c13_19__p = -z_c2
    d_c13_19__r = x_c2
    d_c13_20__w = 1.0
    d_c13_20__p = y_c2
    d_c13_20__q = -x_c2
    # --- stage: d_c13_21__u, d_c13_21__v, d_c13_21__w, d_c13_21__p, d_c13_21__q, d_c13_21__r, ... (18 entries)
    d_c13_21__u = C_11*d_c13_18__u
    d_c13_21__v = C_21*d_c13_19__v
    d_c13_21__w = C_31*d_c13_20__w
    d_c13_21__p = C_21*d_c13_19__p + C_31*d_c13_20__p
    d_c13_21__q = C_11*d_c13_18__q + C_31*d_c13_20__q
    d_c13_21__r = C_11*d_c13_18__r + C_21*d_c13_19__r
    d_c13_21__Phi = c13_19*d_C_21__Phi + c13_20*d_C_31__Phi
    d_c13_21__Theta = c13_18*d_C_11__Theta + c13_19*d_C_21__Theta + c13_20*d_C_31__Theta
    d_c13_21__Psi = c13_18*d_C_11__Psi + c13_19*d_C_21__Psi + c13_20*d_C_31__Psi
    d_c13_22__u = C_12*d_c13_18__u
    d_c13_22__v = C_22*d_c13_19__v
    d_c13_22__w = C_32*d_c13_20__w
    d_c13_22__p = C_22*d_c13_19__p + C_32*d_c13_20__p
    d_c13_22__q = C_12*d_c13_18__q + C_32*d_c13_20__q
    d_c13_22__r = C_12*d_c13_18__r + C_22*d_c13_19__r
    d_c13_22__Phi = c13_19*d_C_22__Phi + c13_20*d_C_32__Phi
    d_c13_22__Theta = c13_18*d_C_12__Theta + c13_19*d_C_22__Theta + c13_20*d_C_32__Theta
    d_c13_22__Psi = c13_18*d_C_12__Psi + c13_19*d_C_22__Psi + c13_20*d_C_32__Psi
    # --- stage: d_c13_23__u, d_c13_23__v, d_c13_23__w, d_c13_23__p, d_c13_23__q, d_c13_23__r, ... (10 entries)
    tmp692 = c13_12 + (c13_21*c13_21) + (c13_22*c13_22)
    tmp693 = 1.0/math.sqrt(tmp692)
    tmp694 = F_n2*mu_c2/tmp692**(3.0/2.0)
    tmp695 = c13_21*tmp694
    tmp696 = c13_22*tmp694
    d_c13_23__u = d_F_n2__u*mu_c2*tmp693 - d_c13_21__u*tmp695 - d_c13_22__u*tmp696
    d_c13_23__v = d_F_n2__v*mu_c2*tmp693 - d_c13_21__v*tmp695 - d_c13_22__v*tmp696
    d_c13_23__w = d_F_n2__w*mu_c2*tmp693 - d_c13_21__w*tmp695 - d_c13_22__w*tmp696
    d_c13_23__p = d_F_n2__p*mu_c2*tmp693 - d_c13_21__p*tmp695 - d_c13_22__p*tmp696
    d_c13_23__q = d_F_n2__q*mu_c2*tmp693 - d_c13_21__q*tmp695 - d_c13_22__q*tmp696
    d_c13_23__r = d_F_n2__r*mu_c2*tmp693 - d_c13_21__r*tmp695 - d_c13_22__r*tmp696
    d_c13_23__Phi = d_F_n2__Phi*mu_c2*tmp693 - d_c13_21__Phi*tmp695 - d_c13_22__Phi*tmp696
    d_c13_23__Theta = d_F_n2__Theta*mu_c2*tmp693 - d_c13_21__Theta*tmp695 - d_c13_22__Theta*tmp696
    d_c13_23__Psi = -d_c13_21__Psi*tmp695 - d_c13_22__Psi*tmp696
    d_c13_23__z_E = d_F_n2__z_E*mu_c2*tmp693
    # --- stage: d_c13_24__u, d_c13_24__v, d_c13_24__w, d_c13_24__p, d_c13_24__q, d_c13_24__r, ... (20 entries)
    d_c13_24__u = c13_21*d_c13_23__u + c13_23*d_c13_21__u
    d_c13_24__v = c13_21*d_c13_23__v + c13_23*d_c13_21__v
    d_c13_24__w = c13_21*d_c13_23__w + c13_23*d_c13_21__w
    d_c13_24__p = c13_21*d_c13_23__p + c13_23*d_c13_21__p
    d_c13_24__q = c13_21*d_c13_23__q + c13_23*d_c13_21__q
    d_c13_24__r = c13_21*d_c13_23__r + c13_23*d_c13_21__r
    d_c13_24__Phi = c13_21*d_c13_23__Phi + c13_23*d_c13_21__Phi
    d_c13_24__Theta = c13_21*d_c13_23__Theta + c13_23*d_c13_21__Theta
    d_c13_24__Psi = c13_21*d_c13_23__Psi + c13_23*d_c13_21__Psi
    d_c13_24__z_E = c13_21*d_c13_23__z_E
    d_c13_25__u = c13_22*d_c13_23__u + c13_23*d_c13_22__u
    d_c13_25__v = c13_22*d_c13_23__v + c13_23*d_c13_22__v
    d_c13_25__w = c13_22*d_c13_23__w + c13_23*d_c13_22__w
    d_c13_25__p = c13_22*d_c13_23__p + c13_23*d_c13_22__p
    d_c13_25__q = c13_22*d_c13_23__q + c13_23*d_c13_22__q
    d_c13_25__r = c13_22*d_c13_23__r + c13_23*d_c13_22__r
    d_c13_25__Phi = c13_22*d_c13_23__Phi + c13_23*d_c13_22__Phi
    d_c13_25__Theta = c13_22*d_c13_23__Theta + c13_23*d_c13_22__Theta
    d_c13_25__Psi = c13_22*d_c13_23__Psi + c13_23*d_c13_22__Psi
    d_c13_25__z_E = c13_22*d_c13_23__z_E
    # --- stage: d_c13_26__u, d_c13_26__v, d_c13_26__w, d_c13_26__p, d_c13_26__q, d_c13_26__r, ... (19 entries)
    d_c13_26__u = C_11*d_c13_24__u + C_12*d_c13_25__u + C_13*d_F_n2__u
    d_c13_26__v = C_11*d_c13_24__v + C_12*d_c13_25__v + C_13*d_F_n2__v
    d_c13_26__w = C_11*d_c13_24__w + C_12*d_c13_25__w + C_13*d_F_n2__w
    d_c13_26__p = C_11*d_c13_24__p + C_12*d_c13_25__p + C_13*d_F_n2__p
    d_c13_26__q = C_11*d_c13_24__q + C_12*d_c13_25__q + C_13*d_F_n2__q
    d_c13_26__r = C_11*d_c13_24__r + C_12*d_c13_25__r + C_13*d_F_n2__r
    d_c13_26__Phi = C_11*d_c13_24__Phi + C_12*d_c13_25__Phi + C_13*d_F_n2__Phi
    d_c13_26__Theta = C_11*d_c13_24__Theta + C_12*d_c13_25__Theta + C_13*d_F_n2__Theta + F_n2*d_C_13__Theta + c13_24*d_C_11__Theta + c13_25*d_C_12__Theta
    d_c13_26__Psi = C_11*d_c13_24__Psi + C_12*d_c13_25__Psi + c13_24*d_C_11__Psi + c13_25*d_C_12__Psi
    d_c13_26__z_E = C_11*d_c13_24__z_E + C_12*d_c13_25__z_E + C_13*d_F_n2__z_E
    d_c13_27__u = 1.0
    d_c13_27__q = z_c3
    d_c13_27__r = -y_c3
    d_c13_28__v = 1.0
    d_c13_28__p = -z_c3
    d_c13_28__r = x_c3
    d_c13_29__w = 1.0
    d_c13_29__p = y_c3
    d_c13_29__q = -x_c3
    # --- stage: d_c13_30__u, d_c13_30__v, d_c13_30__w, d_c13_30__p, d_c13_30__q, d_c13_30__r, ... (18 entries)
    d_c13_30__u = C_11*d_c13_27__u
    d_c13_30__v = C_21*d_c13_28__v
    d_c13_30__w = C_31*d_c13_29__w
    d_c13_30__p = C_21*d_c13_28__p + C_31*d_c13_29__p
    d_c13_30__q = C_11*d_c13_27__q + C_31*d_c13_29__q
    d_c13_30__r = C_11*d_c13_27__r + C_21*d_c13_28__r
    d_c13_30__Phi = c13_28*d_C_21__Phi + c13_29*d_C_31__Phi
    d_c13_30__Theta = c13_27*d_C_11__Theta + c13_28*d_C_21__Theta + c13_29*d_C_31__Theta
    d_c13_30__Psi = c13_27*d_C_11__Psi + c13_28*d_C_21__Psi + c13_29*d_C_31__Psi
    d_c13_31__u = C_12*d_c13_27__u
    d_c13_31__v = C_22*d_c13_28__v
    d_c13_31__w = C_32*d_c13_29__w
    d_c13_31__p = C_22*d_c13_28__p + C_32*d_c13_29__p
    d_c13_31__q = C_12*d_c13_27__q + C_32*d_c13_29__q
    d_c13_31__r = C_12*d_c13_27__r + C_22*d_c13_28__r
    d_c13_31__Phi = c13_28*d_C_22__Phi + c13_29*d_C_32__Phi
    d_c13_31__Theta = c13_27*d_C_12__Theta + c13_28*d_C_22__Theta + c13_29*d_C_32__Theta
    d_c13_31__Psi = c13_27*d_C_12__Psi + c13_28*d_C_22__Psi + c13_29*d_C_32__Psi
    # --- stage: d_c13_32__u, d_c13_32__v, d_c13_32__w, d_c13_32__p, d_c13_32__q, d_c13_32__r, ... (10 entries)
    tmp697 = c13_12 + (c13_30*c13_30) + (c13_31*c13_31)
    tmp698 = 1.0/math.sqrt(tmp697)
    tmp699 = F_n3*mu_c3/tmp697**(3.0/2.0)
    tmp700 = c13_30*tmp699
    tmp701 = c13_31*tmp699
    d_c13_32__u = d_F_n3__u*mu_c3*tmp698 - d_c13_30__u*tmp700 - d_c13_31__u*tmp701
    d_c13_32__v = d_F_n3__v*mu_c3*tmp698 - d_c13_30__v*tmp700 - d_c13_31__v*tmp701
    d_c13_32__w = d_F_n3__w*mu_c3*tmp698 - d_c13_30__w*tmp700 - d_c13_31__w*tmp701
    d_c13_32__p = d_F_n3__p*mu_c3*tmp698 - d_c13_30__p*tmp700 - d_c13_31__p*tmp701
    d_c13_32__q = d_F_n3__q*mu_c3*tmp698 - d_c13_30__q*tmp700 - d_c13_31__q*tmp701
    d_c13_32__r = d_F_n3__r*mu_c3*tmp698 - d_c13_30__r*tmp700 - d_c13_31__r*tmp701
    d_c13_32__Phi = d_F_n3__Phi*mu_c3*tmp698 - d_c13_30__Phi*tmp700 - d_c13_31__Phi*tmp701
    d_c13_32__Theta = d_F_n3__Theta*mu_c3*tmp698 - d_c13_30__Theta*tmp700 - d_c13_31__Theta*tmp701
    d_c13_32__Psi = -d_c13_30__Psi*tmp700 - d_c13_31__Psi*tmp701
    d_c13_32__z_E = d_F_n3__z_E*mu_c3*tmp698
    # --- stage: d_c13_33__u, d_c13_33__v, d_c13_33__w, d_c13_33__p, d_c13_33__q, d_c13_33__r, ... (20 entries)
    d_c13_33__u = c13_30*d_c13_32__u + c13_32*d_c13_30__u
    d_c13_33__v = c13_30*d_c13_32__v + c13_32*d_c13_30__v
    d_c13_33__w = c13_30*d_c13_32__w + c13_32*d_c13_30__w
    d_c13_33__p = c13_30*d_c13_32__p + c13_32*d_c13_30__p
    d_c13_33__q = c13_30*d_c13_32__q + c13_32*d_c13_30__q
    d_c13_33__r = c13_30*d_c13_32__r + c13_32*d_c13_30__r
    d_c13_33__Phi = c13_30*d_c13_32__Phi + c13_32*d_c13_30__Phi
    d_c13_33__Theta = c13_30*d_c13_32__Theta + c13_32*d_c13_30__Theta
    d_c13_33__Psi = c13_30*d_c13_32__Psi + c13_32*d_c13_30__Psi
    d_c13_33__z_E = c13_30*d_c13_32__z_E
    d_c13_34__u = c13_31*d_c13_32__u + c13_32*d_c13_31__u
    d_c13_34__v = c13_31*d_c13_32__v + c13_32*d_c13_31__v
    d_c13_34__w = c13_31*d_c13_32__w + c13_32*d_c13_31__w
    d_c13_34__p = c13_31*d_c13_32__p + c13_32*d_c13_31__p
    d_c13_34__q = c13_31*d_c13_32__q + c13_32*d_c13_31__q
    d_c13_34__r = c13_31*d_c13_32__r + c13_32*d_c13_31__r
    d_c13_34__Phi = c13_31*d_c13_32__Phi + c13_32*d_c13_31__Phi
    d_c13_34__Theta = c13_31*d_c13_32__Theta + c13_32*d_c13_31__Theta
    d_c13_34__Psi = c13_31*d_c13_32__Psi + c13_32*d_c13_31__Psi
    d_c13_34__z_E = c13_31*d_c13_32__z_E
    # --- stage: d_c13_35__u, d_c13_35__v, d_c13_35__w, d_c13_35__p, d_c13_35__q, d_c13_35__r, ... (19 entries)
    d_c13_35__u = C_11*d_c13_33__u + C_12*d_c13_34__u + C_13*d_F_n3__u
    d_c13_35__v = C_11*d_c13_33__v + C_12*d_c13_34__v + C_13*d_F_n3__v
    d_c13_35__w = C_11*d_c13_33__w + C_12*d_c13_34__w + C_13*d_F_n3__w
    d_c13_35__p = C_11*d_c13_33__p + C_12*d_c13_34__p + C_13*d_F_n3__p
    d_c13_35__q = C_11*d_c13_33__q + C_12*d_c13_34__q + C_13*d_F_n3__q
    d_c13_35__r = C_11*d_c13_33__r + C_12*d_c13_34__r + C_13*d_F_n3__r
    d_c13_35__Phi = C_11*d_c13_33__Phi + C_12*d_c13_34__Phi + C_13*d_F_n3__Phi
    d_c13_35__Theta = C_11*d_c13_33__Theta + C_12*d_c13_34__Theta + C_13*d_F_n3__Theta + F_n3*d_C_13__Theta + c13_33*d_C_11__Theta + c13_34*d_C_12__Theta
    d_c13_35__Psi = C_11*d_c13_33__Psi + C_12*d_c13_34__Psi + c13_33*d_C_11__Psi + c13_34*d_C_12__Psi
    d_c13_35__z_E = C_11*d_c13_33__z_E + C_12*d_c13_34__z_E + C_13*d_F_n3__z_E
    d_c13_36__u = 1.0
    d_c13_36__q = z_c4
    d_c13_36__r = -y_c4
    d_c13_37__v = 1.0
    d_c13_37__p = -z_c4
    d_c13_37__r = x_c4
    d_c13_38__w = 1.0
    d_c13_38__p = y_c4
    d_c13_38__q = -x_c4
    # --- stage: d_c13_39__u, d_c13_39__v, d_c13_39__w, d_c13_39__p, d_c13_39__q, d_c13_39__r, ... (18 entries)
    d_c13_39__u = C_11*d_c13_36__u
    d_c13_39__v = C_21*d_c13_37__v
    d_c13_39__w = C_31*d_c13_38__w
    d_c13_39__p = C_21*d_c13_37__p + C_31*d_c13_38__p
    d_c13_39__q = C_11*d_c13_36__q + C_31*d_c13_38__q
    d_c13_39__r = C_11*d_c13_36__r + C_21*d_c13_37__r
    d_c13_39__Phi = c13_37*d_C_21__Phi + c13_38*d_C_31__Phi
    d_c13_39__Theta = c13_36*d_C_11__Theta + c13_37*d_C_21__Theta + c13_38*d_C_31__Theta
    d_c13_39__Psi = c13_36*d_C_11__Psi + c13_37*d_C_21__Psi + c13_38*d_C_31__Psi
    d_c13_40__u = C_12*d_c13_36__u
    d_c13_40__v = C_22*d_c13_37__v
    d_c13_40__w = C_32*d_c13_38__w
    d_c13_40__p = C_22*d_c13_37__p + C_32*d_c13_38__p
    d_c13_40__q = C_12*d_c13_36__q + C_32*d_c13_38__q
    d_c13_40__r = C_12*d_c13_36__r + C_22*d_c13_37__r
    d_c13_40__Phi = c13_37*d_C_22__Phi + c13_38*d_C_32__Phi
    d_c13_40__Theta = c13_36*d_C_12__Theta + c13_37*d_C_22__Theta + c13_38*d_C_32__Theta
    d_c13_40__Psi = c13_36*d_C_12__Psi + c13_37*d_C_22__Psi + c13_38*d_C_32__Psi
    # --- stage: d_c13_41__u, d_c13_41__v, d_c13_41__w, d_c13_41__p, d_c13_41__q, d_c13_41__r, ... (10 entries)
    tmp702 = c13_12 + (c13_39*c13_39) + (c13_40*c13_40)
    tmp703 = 1.0/math.sqrt(tmp702)
    tmp704 = F_n4*mu_c4/tmp702**(3.0/2.0)
    tmp705 = c13_39*tmp704
    tmp706 = c13_40*tmp704
    d_c13_41__u = d_F_n4__u*mu_c4*tmp703 - d_c13_39__u*tmp705 - d_c13_40__u*tmp706
    d_c13_41__v = d_F_n4__v*mu_c4*tmp703 - d_c13_39__v*tmp705 - d_c13_40__v*tmp706
    d_c13_41__w = d_F_n4__w*mu_c4*tmp703 - d_c13_39__w*tmp705 - d_c13_40__w*tmp706
    d_c13_41__p = d_F_n4__p*mu_c4*tmp703 - d_c13_39__p*tmp705 - d_c13_40__p*tmp706
    d_c13_41__q = d_F_n4__q*mu_c4*tmp703 - d_c13_39__q*tmp705 - d_c13_40__q*tmp706
    d_c13_41__r = d_F_n4__r*mu_c4*tmp703 - d_c13_39__r*tmp705 - d_c13_40__r*tmp706
    d_c13_41__Phi = d_F_n4__Phi*mu_c4*tmp703 - d_c13_39__Phi*tmp705 - d_c13_40__Phi*tmp706
    d_c13_41__Theta = d_F_n4__Theta*mu_c4*tmp703 - d_c13_39__Theta*tmp705 - d_c13_40__Theta*tmp706
    d_c13_41__Psi = -d_c13_39__Psi*tmp705 - d_c13_40__Psi*tmp706
    d_c13_41__z_E = d_F_n4__z_E*mu_c4*tmp703
    # --- stage: d_c13_42__u, d_c13_42__v, d_c13_42__w, d_c13_42__p, d_c13_42__q, d_c13_42__r, ... (20 entries)
    d_c13_42__u = c13_39*d_c13_41__u + c13_41*d_c13_39__u
    d_c13_42__v = c13_39*d_c13_41__v + c13_41*d_c13_39__v
    d_c13_42__w = c13_39*d_c13_41__w + c13_41*d_c13_39__w
    d_c13_42__p = c13_39*d_c13_41__p + c13_41*d_c13_39__p
    d_c13_42__q = c13_39*d_c13_41__q + c13_41*d_c13_39__q
    d_c13_42__r = c13_39*d_c13_41__r + c13_41*d_c13_39__r
    d_c13_42__Phi = c13_39*d_c13_41__Phi + c13_41*d_c13_39__Phi
    d_c13_42__Theta = c13_39*d_c13_41__Theta + c13_41*d_c13_39__Theta
    d_c13_42__Psi = c13_39*d_c13_41__Psi + c13_41*d_c13_39__Psi
    d_c13_42__z_E = c13_39*d_c13_41__z_E
    d_c13_43__u = c13_40*d_c13_41__u + c13_41*d_c13_40__u
    d_c13_43__v = c13_40*d_c13_41__v + c13_41*d_c13_40__v
    d_c13_43__w = c13_40*d_c13_41__w + c13_41*d_c13_40__w
    d_c13_43__p = c13_40*d_c13_41__p + c13_41*d_c13_40__p
    d_c13_43__q = c13_40*d_c13_41__q + c13_41*d_c13_40__q
    d_c13_43__r = c13_40*d_c13_41__r + c13_41*d_c13_40__r
    d_c13_43__Phi = c13_40*d_c13_41__Phi + c13_41*d_c13_40__Phi
    d_c13_43__Theta = c13_40*d_c13_41__Theta + c13_41*d_c13_40__Theta
    d_c13_43__Psi = c13_40*d_c13_41__Psi + c13_41*d_c13_40__Psi
    d_c13_43__z_E = c13_40*d_c13_41__z_E
    # --- stage: d_c13_44__u, d_c13_44__v, d_c13_44__w, d_c13_44__p, d_c13_44__q, d_c13_44__r, ... (113 entries)
    tmp707 = c13_4*c13_6
    tmp708 = C_H*c13_6
    d_c13_44__u = C_11*d_c13_42__u + C_12*d_c13_43__u + C_13*d_F_n4__u
    d_c13_44__v = C_11*d_c13_42__v + C_12*d_c13_43__v + C_13*d_F_n4__v
    d_c13_44__w = C_11*d_c13_42__w + C_12*d_c13_43__w + C_13*d_F_n4__w
    d_c13_44__p = C_11*d_c13_42__p + C_12*d_c13_43__p + C_13*d_F_n4__p
    d_c13_44__q = C_11*d_c13_42__q + C_12*d_c13_43__q + C_13*d_F_n4__q
    d_c13_44__r = C_11*d_c13_42__r + C_12*d_c13_43__r + C_13*d_F_n4__r
    d_c13_44__Phi = C_11*d_c13_42__Phi + C_12*d_c13_43__Phi + C_13*d_F_n4__Phi
    d_c13_44__Theta = C_11*d_c13_42__Theta + C_12*d_c13_43__Theta + C_13*d_F_n4__Theta + F_n4*d_C_13__Theta + c13_42*d_C_11__Theta + c13_43*d_C_12__Theta
    d_c13_44__Psi = C_11*d_c13_42__Psi + C_12*d_c13_43__Psi + c13_42*d_C_11__Psi + c13_43*d_C_12__Psi
    d_c13_44__z_E = C_11*d_c13_42__z_E + C_12*d_c13_43__z_E + C_13*d_F_n4__z_E
    d_c13_48__u = C_21*d_c13_15__u + C_22*d_c13_16__u + C_23*d_F_n1__u
    d_c13_48__v = C_21*d_c13_15__v + C_22*d_c13_16__v + C_23*d_F_n1__v
    d_c13_48__w = C_21*d_c13_15__w + C_22*d_c13_16__w + C_23*d_F_n1__w
    d_c13_48__p = C_21*d_c13_15__p + C_22*d_c13_16__p + C_23*d_F_n1__p
    d_c13_48__q = C_21*d_c13_15__q + C_22*d_c13_16__q + C_23*d_F_n1__q
    d_c13_48__r = C_21*d_c13_15__r + C_22*d_c13_16__r + C_23*d_F_n1__r
    d_c13_48__Phi = C_21*d_c13_15__Phi + C_22*d_c13_16__Phi + C_23*d_F_n1__Phi + F_n1*d_C_23__Phi + c13_15*d_C_21__Phi + c13_16*d_C_22__Phi
    d_c13_48__Theta = C_21*d_c13_15__Theta + C_22*d_c13_16__Theta + C_23*d_F_n1__Theta + F_n1*d_C_23__Theta + c13_15*d_C_21__Theta + c13_16*d_C_22__Theta
    d_c13_48__Psi = C_21*d_c13_15__Psi + C_22*d_c13_16__Psi + c13_15*d_C_21__Psi + c13_16*d_C_22__Psi
    d_c13_48__z_E = C_21*d_c13_15__z_E + C_22*d_c13_16__z_E + C_23*d_F_n1__z_E
    d_c13_49__u = C_21*d_c13_24__u + C_22*d_c13_25__u + C_23*d_F_n2__u
    d_c13_49__v = C_21*d_c13_24__v + C_22*d_c13_25__v + C_23*d_F_n2__v
    d_c13_49__w = C_21*d_c13_24__w + C_22*d_c13_25__w + C_23*d_F_n2__w
    d_c13_49__p = C_21*d_c13_24__p + C_22*d_c13_25__p + C_23*d_F_n2__p
    d_c13_49__q = C_21*d_c13_24__q + C_22*d_c13_25__q + C_23*d_F_n2__q
    d_c13_49__r = C_21*d_c13_24__r + C_22*d_c13_25__r + C_23*d_F_n2__r
    d_c13_49__Phi = C_21*d_c13_24__Phi + C_22*d_c13_25__Phi + C_23*d_F_n2__Phi + F_n2*d_C_23__Phi + c13_24*d_C_21__Phi + c13_25*d_C_22__Phi
    d_c13_49__Theta = C_21*d_c13_24__Theta + C_22*d_c13_25__Theta + C_23*d_F_n2__Theta + F_n2*d_C_23__Theta + c13_24*d_C_21__Theta + c13_25*d_C_22__Theta
    d_c13_49__Psi = C_21*d_c13_24__Psi + C_22*d_c13_25__Psi + c13_24*d_C_21__Psi + c13_25*d_C_22__Psi
    d_c13_49__z_E = C_21*d_c13_24__z_E + C_22*d_c13_25__z_E + C_23*d_F_n2__z_E
    d_c13_50__u = C_21*d_c13_33__u + C_22*d_c13_34__u + C_23*d_F_n3__u
    d_c13_50__v = C_21*d_c13_33__v + C_22*d_c13_34__v + C_23*d_F_n3__v
    d_c13_50__w = C_21*d_c13_33__w + C_22*d_c13_34__w + C_23*d_F_n3__w
    d_c13_50__p = C_21*d_c13_33__p + C_22*d_c13_34__p + C_23*d_F_n3__p
    d_c13_50__q = C_21*d_c13_33__q + C_22*d_c13_34__q + C_23*d_F_n3__q
    d_c13_50__r = C_21*d_c13_33__r + C_22*d_c13_34__r + C_23*d_F_n3__r
    d_c13_50__Phi = C_21*d_c13_33__Phi + C_22*d_c13_34__Phi + C_23*d_F_n3__Phi + F_n3*d_C_23__Phi + c13_33*d_C_21__Phi + c13_34*d_C_22__Phi
    d_c13_50__Theta = C_21*d_c13_33__Theta + C_22*d_c13_34__Theta + C_23*d_F_n3__Theta + F_n3*d_C_23__Theta + c13_33*d_C_21__Theta + c13_34*d_C_22__Theta
    d_c13_50__Psi = C_21*d_c13_33__Psi + C_22*d_c13_34__Psi + c13_33*d_C_21__Psi + c13_34*d_C_22__Psi
    d_c13_50__z_E = C_21*d_c13_33__z_E + C_22*d_c13_34__z_E + C_23*d_F_n3__z_E
    d_c13_51__u = C_21*d_c13_42__u + C_22*d_c13_43__u + C_23*d_F_n4__u
    d_c13_51__v = C_21*d_c13_42__v + C_22*d_c13_43__v + C_23*d_F_n4__v
    d_c13_51__w = C_21*d_c13_42__w + C_22*d_c13_43__w + C_23*d_F_n4__w
    d_c13_51__p = C_21*d_c13_42__p + C_22*d_c13_43__p + C_23*d_F_n4__p
    d_c13_51__q = C_21*d_c13_42__q + C_22*d_c13_43__q + C_23*d_F_n4__q
    d_c13_51__r = C_21*d_c13_42__r + C_22*d_c13_43__r + C_23*d_F_n4__r
    d_c13_51__Phi = C_21*d_c13_42__Phi + C_22*d_c13_43__Phi + C_23*d_F_n4__Phi + F_n4*d_C_23__Phi + c13_42*d_C_21__Phi + c13_43*d_C_22__Phi
    d_c13_51__Theta = C_21*d_c13_42__Theta + C_22*d_c13_43__Theta + C_23*d_F_n4__Theta + F_n4*d_C_23__Theta + c13_42*d_C_21__Theta + c13_43*d_C_22__Theta
    d_c13_51__Psi = C_21*d_c13_42__Psi + C_22*d_c13_43__Psi + c13_42*d_C_21__Psi + c13_43*d_C_22__Psi
    d_c13_51__z_E = C_21*d_c13_42__z_E + C_22*d_c13_43__z_E + C_23*d_F_n4__z_E
    d_c13_52__u = c13_5*d_C_T__u + d_C_H__u*tmp707
    d_c13_52__v = c13_5*d_C_T__v + d_C_H__v*tmp707
    d_c13_52__w = c13_5*d_C_T__w + d_C_H__w*tmp707
    d_c13_52__p = c13_5*d_C_T__p + d_C_H__p*tmp707
    d_c13_52__q = c13_5*d_C_T__q + d_C_H__q*tmp707
    d_c13_52__r = c13_5*d_C_T__r + d_C_H__r*tmp707
    d_c13_52__Phi = c13_5*d_C_T__Phi + d_C_H__Phi*tmp707
    d_c13_52__Theta = c13_5*d_C_T__Theta + d_C_H__Theta*tmp707
    d_c13_52__Psi = c13_5*d_C_T__Psi + d_C_H__Psi*tmp707
    d_c13_52__z_E = C_T*d_c13_5__z_E + d_c13_4__z_E*tmp708
    d_c13_52__beta_0 = d_C_H__beta_0*tmp707
    d_c13_52__beta_1c = d_C_H__beta_1c*tmp707
    d_c13_52__beta_1s = d_C_H__beta_1s*tmp707
    d_c13_52__beta_0_dot = c13_5*d_C_T__beta_0_dot + d_C_H__beta_0_dot*tmp707
    d_c13_52__beta_1c_dot = c13_5*d_C_T__beta_1c_dot + d_C_H__beta_1c_dot*tmp707
    d_c13_52__beta_1s_dot = c13_5*d_C_T__beta_1s_dot + d_C_H__beta_1s_dot*tmp707
    d_c13_52__lambda_0 = c13_5*d_C_T__lambda_0 + d_C_H__lambda_0*tmp707
    d_c13_52__lambda_1s = c13_5*d_C_T__lambda_1s + d_C_H__lambda_1s*tmp707
    d_c13_52__lambda_1c = c13_5*d_C_T__lambda_1c + d_C_H__lambda_1c*tmp707
    d_c13_52__Omega = C_T*d_c13_5__Omega + c13_5*d_C_T__Omega + d_C_H__Omega*tmp707 + d_c13_4__Omega*tmp708
    d_c13_52__theta_0 = c13_5*d_C_T__theta_0 + d_C_H__theta_0*tmp707
    d_c13_52__theta_1s = c13_5*d_C_T__theta_1s + d_C_H__theta_1s*tmp707
    d_c13_52__theta_1c = c13_5*d_C_T__theta_1c + d_C_H__theta_1c*tmp707
    d_c13_53__u = C_31*d_c13_15__u + C_32*d_c13_16__u + C_33*d_F_n1__u
    d_c13_53__v = C_31*d_c13_15__v + C_32*d_c13_16__v + C_33*d_F_n1__v
    d_c13_53__w = C_31*d_c13_15__w + C_32*d_c13_16__w + C_33*d_F_n1__w
    d_c13_53__p = C_31*d_c13_15__p + C_32*d_c13_16__p + C_33*d_F_n1__p
    d_c13_53__q = C_31*d_c13_15__q + C_32*d_c13_16__q + C_33*d_F_n1__q
    d_c13_53__r = C_31*d_c13_15__r + C_32*d_c13_16__r + C_33*d_F_n1__r
    d_c13_53__Phi = C_31*d_c13_15__Phi + C_32*d_c13_16__Phi + C_33*d_F_n1__Phi + F_n1*d_C_33__Phi + c13_15*d_C_31__Phi + c13_16*d_C_32__Phi
    d_c13_53__Theta = C_31*d_c13_15__Theta + C_32*d_c13_16__Theta + C_33*d_F_n1__Theta + F_n1*d_C_33__Theta + c13_15*d_C_31__Theta + c13_16*d_C_32__Theta
    d_c13_53__Psi = C_31*d_c13_15__Psi + C_32*d_c13_16__Psi + c13_15*d_C_31__Psi + c13_16*d_C_32__Psi
    d_c13_53__z_E = C_31*d_c13_15__z_E + C_32*d_c13_16__z_E + C_33*d_F_n1__z_E
    d_c13_54__u = C_31*d_c13_24__u + C_32*d_c13_25__u + C_33*d_F_n2__u
    d_c13_54__v = C_31*d_c13_24__v + C_32*d_c13_25__v + C_33*d_F_n2__v
    d_c13_54__w = C_31*d_c13_24__w + C_32*d_c13_25__w + C_33*d_F_n2__w
    d_c13_54__p = C_31*d_c13_24__p + C_32*d_c13_25__p + C_33*d_F_n2__p
    d_c13_54__q = C_31*d_c13_24__q + C_32*d_c13_25__q + C_33*d_F_n2__q
    d_c13_54__r = C_31*d_c13_24__r + C_32*d_c13_25__r + C_33*d_F_n2__r
    d_c13_54__Phi = C_31*d_c13_24__Phi + C_32*d_c13_25__Phi + C_33*d_F_n2__Phi + F_n2*d_C_33__Phi + c13_24*d_C_31__Phi + c13_25*d_C_32__Phi
    d_c13_54__Theta = C_31*d_c13_24__Theta + C_32*d_c13_25__Theta + C_33*d_F_n2__Theta + F_n2*d_C_33__Theta + c13_24*d_C_31__Theta + c13_25*d_C_32__Theta
    d_c13_54__Psi = C_31*d_c13_24__Psi + C_32*d_c13_25__Psi + c13_24*d_C_31__Psi + c13_25*d_C_32__Psi
    d_c13_54__z_E = C_31*d_c13_24__z_E + C_32*d_c13_25__z_E + C_33*d_F_n2__z_E
    d_c13_55__u = C_31*d_c13_33__u + C_32*d_c13_34__u + C_33*d_F_n3__u
    d_c13_55__v = C_31*d_c13_33__v + C_32*d_c13_34__v + C_33*d_F_n3__v
    d_c13_55__w = C_31*d_c13_33__w + C_32*d_c13_34__w + C_33*d_F_n3__w
    d_c13_55__p = C_31*d_c13_33__p + C_32*d_c13_34__p + C_33*d_F_n3__p
    d_c13_55__q = C_31*d_c13_33__q + C_32*d_c13_34__q + C_33*d_F_n3__q
    d_c13_55__r = C_31*d_c13_33__r + C_32*d_c13_34__r + C_33*d_F_n3__r
    d_c13_55__Phi = C_31*d_c13_33__Phi + C_32*d_c13_34__Phi + C_33*d_F_n3__Phi + F_n3*d_C_33__Phi + c13_33*d_C_31__Phi + c13_34*d_C_32__Phi
    d_c13_55__Theta = C_31*d_c13_33__Theta + C_32*d_c13_34__Theta + C_33*d_F_n3__Theta + F_n3*d_C_33__Theta + c13_33*d_C_31__Theta + c13_34*d_C_32__Theta
    d_c13_55__Psi = C_31*d_c13_33__Psi + C_32*d_c13_34__Psi + c13_33*d_C_31__Psi + c13_34*d_C_32__Psi
    d_c13_55__z_E = C_31*d_c13_33__z_E + C_32*d_c13_34__z_E + C_33*d_F_n3__z_E
    d_c13_56__u = C_31*d_c13_42__u + C_32*d_c13_43__u + C_33*d_F_n4__u
    d_c13_56__v = C_31*d_c13_42__v + C_32*d_c13_43__v + C_33*d_F_n4__v
    d_c13_56__w = C_31*d_c13_42__w + C_32*d_c13_43__w + C_33*d_F_n4__w
    d_c13_56__p = C_31*d_c13_42__p + C_32*d_c13_43__p + C_33*d_F_n4__p
    d_c13_56__q = C_31*d_c13_42__q + C_32*d_c13_43__q + C_33*d_F_n4__q
    d_c13_56__r = C_31*d_c13_42__r + C_32*d_c13_43__r + C_33*d_F_n4__r
    d_c13_56__Phi = C_31*d_c13_42__Phi + C_32*d_c13_43__Phi + C_33*d_F_n4__Phi + F_n4*d_C_33__Phi + c13_42*d_C_31__Phi + c13_43*d_C_32__Phi
    d_c13_56__Theta = C_31*d_c13_42__Theta + C_32*d_c13_43__Theta + C_33*d_F_n4__Theta + F_n4*d_C_33__Theta + c13_42*d_C_31__Theta + c13_43*d_C_32__Theta
    d_c13_56__Psi = C_31*d_c13_42__Psi + C_32*d_c13_43__Psi + c13_42*d_C_31__Psi + c13_43*d_C_32__Psi
    d_c13_56__z_E = C_31*d_c13_42__z_E + C_32*d_c13_43__z_E + C_33*d_F_n4__z_E
    # --- stage: d_c13_57__u, d_c13_57__v, d_c13_57__w, d_c13_57__p, d_c13_57__q, d_c13_57__r, ... (170 entries)
    tmp709 = g_T*s_Omega
    tmp710 = c13_45*c13_46*c13_47*eta_T
    tmp711 = c13_3*tmp710
    tmp712 = C_TT*tmp710
    d_c13_57__u = -d_c13_53__u
    d_c13_57__v = -d_c13_53__v
    d_c13_57__w = -d_c13_53__w
    d_c13_57__p = -d_c13_53__p
    d_c13_57__q = -d_c13_53__q
    d_c13_57__r = -d_c13_53__r
    d_c13_57__Phi = -d_c13_53__Phi
    d_c13_57__Theta = -d_c13_53__Theta
    d_c13_57__Psi = -d_c13_53__Psi
    d_c13_57__z_E = -d_c13_53__z_E
    d_c13_58__u = -d_c13_54__u
    d_c13_58__v = -d_c13_54__v
    d_c13_58__w = -d_c13_54__w
    d_c13_58__p = -d_c13_54__p
    d_c13_58__q = -d_c13_54__q
    d_c13_58__r = -d_c13_54__r
    d_c13_58__Phi = -d_c13_54__Phi
    d_c13_58__Theta = -d_c13_54__Theta
    d_c13_58__Psi = -d_c13_54__Psi
    d_c13_58__z_E = -d_c13_54__z_E
    d_c13_59__u = -d_c13_55__u
    d_c13_59__v = -d_c13_55__v
    d_c13_59__w = -d_c13_55__w
    d_c13_59__p = -d_c13_55__p
    d_c13_59__q = -d_c13_55__q
    d_c13_59__r = -d_c13_55__r
    d_c13_59__Phi = -d_c13_55__Phi
    d_c13_59__Theta = -d_c13_55__Theta
    d_c13_59__Psi = -d_c13_55__Psi
    d_c13_59__z_E = -d_c13_55__z_E
    d_c13_60__u = -d_c13_56__u
    d_c13_60__v = -d_c13_56__v
    d_c13_60__w = -d_c13_56__w
    d_c13_60__p = -d_c13_56__p
    d_c13_60__q = -d_c13_56__q
    d_c13_60__r = -d_c13_56__r
    d_c13_60__Phi = -d_c13_56__Phi
    d_c13_60__Theta = -d_c13_56__Theta
    d_c13_60__Psi = -d_c13_56__Psi
    d_c13_60__z_E = -d_c13_56__z_E
    d_c13_61__u = -d_c13_48__u
    d_c13_61__v = -d_c13_48__v
    d_c13_61__w = -d_c13_48__w
    d_c13_61__p = -d_c13_48__p
    d_c13_61__q = -d_c13_48__q
    d_c13_61__r = -d_c13_48__r
    d_c13_61__Phi = -d_c13_48__Phi
    d_c13_61__Theta = -d_c13_48__Theta
    d_c13_61__Psi = -d_c13_48__Psi
    d_c13_61__z_E = -d_c13_48__z_E
    d_c13_62__u = -d_c13_49__u
    d_c13_62__v = -d_c13_49__v
    d_c13_62__w = -d_c13_49__w
    d_c13_62__p = -d_c13_49__p
    d_c13_62__q = -d_c13_49__q
    d_c13_62__r = -d_c13_49__r
    d_c13_62__Phi = -d_c13_49__Phi
    d_c13_62__Theta = -d_c13_49__Theta
    d_c13_62__Psi = -d_c13_49__Psi
    d_c13_62__z_E = -d_c13_49__z_E
    d_c13_63__u = -d_c13_50__u
    d_c13_63__v = -d_c13_50__v
    d_c13_63__w = -d_c13_50__w
    d_c13_63__p = -d_c13_50__p
    d_c13_63__q = -d_c13_50__q
    d_c13_63__r = -d_c13_50__r
    d_c13_63__Phi = -d_c13_50__Phi
    d_c13_63__Theta = -d_c13_50__Theta
    d_c13_63__Psi = -d_c13_50__Psi
    d_c13_63__z_E = -d_c13_50__z_E
    d_c13_64__u = -d_c13_51__u
    d_c13_64__v = -d_c13_51__v
    d_c13_64__w = -d_c13_51__w
    d_c13_64__p = -d_c13_51__p
    d_c13_64__q = -d_c13_51__q
    d_c13_64__r = -d_c13_51__r
    d_c13_64__Phi = -d_c13_51__Phi
    d_c13_64__Theta = -d_c13_51__Theta
    d_c13_64__Psi = -d_c13_51__Psi
    d_c13_64__z_E = -d_c13_51__z_E
    d_c13_65__u = -d_Q_T__u*tmp709
    d_c13_65__v = -d_Q_T__v*tmp709
    d_c13_65__w = -d_Q_T__w*tmp709
    d_c13_65__p = -d_Q_T__p*tmp709
    d_c13_65__q = -d_Q_T__q*tmp709
    d_c13_65__r = -d_Q_T__r*tmp709
    d_c13_65__Phi = -d_Q_T__Phi*tmp709
    d_c13_65__Theta = -d_Q_T__Theta*tmp709
    d_c13_65__Psi = -d_Q_T__Psi*tmp709
    d_c13_65__z_E = -d_Q_T__z_E*tmp709
    d_c13_65__lambda_0T = -d_Q_T__lambda_0T*tmp709
    d_c13_65__Omega = -d_Q_T__Omega*tmp709
    d_c13_65__Q_e = s_Omega
    d_c13_65__theta_0T = -d_Q_T__theta_0T*tmp709
    d_c13_66__u = c13_4*d_C_Y__u
    d_c13_66__v = c13_4*d_C_Y__v
    d_c13_66__w = c13_4*d_C_Y__w
    d_c13_66__p = c13_4*d_C_Y__p
    d_c13_66__q = c13_4*d_C_Y__q
    d_c13_66__r = c13_4*d_C_Y__r
    d_c13_66__Phi = c13_4*d_C_Y__Phi
    d_c13_66__Theta = c13_4*d_C_Y__Theta
    d_c13_66__Psi = c13_4*d_C_Y__Psi
    d_c13_66__z_E = C_Y*d_c13_4__z_E
    d_c13_66__beta_0 = c13_4*d_C_Y__beta_0
    d_c13_66__beta_1c = c13_4*d_C_Y__beta_1c
    d_c13_66__beta_1s = c13_4*d_C_Y__beta_1s
    d_c13_66__beta_0_dot = c13_4*d_C_Y__beta_0_dot
    d_c13_66__beta_1c_dot = c13_4*d_C_Y__beta_1c_dot
    d_c13_66__beta_1s_dot = c13_4*d_C_Y__beta_1s_dot
    d_c13_66__lambda_0 = c13_4*d_C_Y__lambda_0
    d_c13_66__lambda_1s = c13_4*d_C_Y__lambda_1s
    d_c13_66__lambda_1c = c13_4*d_C_Y__lambda_1c
    d_c13_66__Omega = C_Y*d_c13_4__Omega + c13_4*d_C_Y__Omega
    d_c13_66__theta_0 = c13_4*d_C_Y__theta_0
    d_c13_66__theta_1s = c13_4*d_C_Y__theta_1s
    d_c13_66__theta_1c = c13_4*d_C_Y__theta_1c
    d_c13_67__u = d_C_TT__u*tmp711
    d_c13_67__v = d_C_TT__v*tmp711
    d_c13_67__w = d_C_TT__w*tmp711
    d_c13_67__p = d_C_TT__p*tmp711
    d_c13_67__q = d_C_TT__q*tmp711
    d_c13_67__r = d_C_TT__r*tmp711
    d_c13_67__Phi = d_C_TT__Phi*tmp711
    d_c13_67__Theta = d_C_TT__Theta*tmp711
    d_c13_67__Psi = d_C_TT__Psi*tmp711
    d_c13_67__z_E = d_C_TT__z_E*tmp711 + d_c13_3__z_E*tmp712
    d_c13_67__lambda_0T = d_C_TT__lambda_0T*tmp711
    d_c13_67__Omega = d_C_TT__Omega*tmp711 + d_c13_3__Omega*tmp712
    d_c13_67__theta_0T = d_C_TT__theta_0T*tmp711
    d_c13_68__u = -d_c13_17__u
    d_c13_68__v = -d_c13_17__v
    d_c13_68__w = -d_c13_17__w
    d_c13_68__p = -d_c13_17__p
    d_c13_68__q = -d_c13_17__q
    d_c13_68__r = -d_c13_17__r
    d_c13_68__Phi = -d_c13_17__Phi
    d_c13_68__Theta = -d_c13_17__Theta
    d_c13_68__Psi = -d_c13_17__Psi
    d_c13_68__z_E = -d_c13_17__z_E
    d_c13_69__u = -d_c13_26__u
    d_c13_69__v = -d_c13_26__v
    d_c13_69__w = -d_c13_26__w
    d_c13_69__p = -d_c13_26__p
    d_c13_69__q = -d_c13_26__q
    d_c13_69__r = -d_c13_26__r
    d_c13_69__Phi = -d_c13_26__Phi
    d_c13_69__Theta = -d_c13_26__Theta
    d_c13_69__Psi = -d_c13_26__Psi
    d_c13_69__z_E = -d_c13_26__z_E
    d_c13_70__u = -d_c13_35__u
    d_c13_70__v = -d_c13_35__v
    d_c13_70__w = -d_c13_35__w
    d_c13_70__p = -d_c13_35__p
    d_c13_70__q = -d_c13_35__q
    d_c13_70__r = -d_c13_35__r
    d_c13_70__Phi = -d_c13_35__Phi
    d_c13_70__Theta = -d_c13_35__Theta
    d_c13_70__Psi = -d_c13_35__Psi
    d_c13_70__z_E = -d_c13_35__z_E
    d_c13_71__u = -d_c13_44__u
    d_c13_71__v = -d_c13_44__v
    d_c13_71__w = -d_c13_44__w
    d_c13_71__p = -d_c13_44__p
    d_c13_71__q = -d_c13_44__q
    d_c13_71__r = -d_c13_44__r
    d_c13_71__Phi = -d_c13_44__Phi
    d_c13_71__Theta = -d_c13_44__Theta
    d_c13_71__Psi = -d_c13_44__Psi
    d_c13_71__z_E = -d_c13_44__z_E
    # --- stage: X, Y, Z, L, M, N
    tmp713 = math.pi*c13_2*rho
    X = X_fin + X_fuselage + X_tailplane - c13_17 - c13_26 - c13_35 - c13_44 - c13_7
    Y = C_TT*c13_45*c13_46*c13_47*eta_T*tmp713 + C_Y*c13_1*tmp713 + Y_fin + Y_fuselage + Y_tailplane - c13_48 - c13_49 - c13_50 - c13_51
    Z = Z_fin + Z_fuselage + Z_tailplane - c13_52 - c13_53 - c13_54 - c13_55 - c13_56
    L = L_fin + L_fuselage + L_hb + L_tailplane + c13_57*y_c1 + c13_58*y_c2 + c13_59*y_c3 - c13_6*c13_65 + c13_60*y_c4 - c13_61*z_c1 - c13_62*z_c2 - c13_63*z_c3 - c13_64*z_c4 + c13_66*h_R + c13_67*h_T
    M = M_fin + M_fuselage + M_hb + M_tailplane - c13_52*x_cg - c13_57*x_c1 - c13_58*x_c2 - c13_59*x_c3 - c13_60*x_c4 + c13_68*z_c1 + c13_69*z_c2 + c13_7*h_R + c13_70*z_c3 + c13_71*z_c4
    N = N_fin + N_fuselage + N_hb + N_tailplane + c13_0*c13_65 + c13_61*x_c1 + c13_62*x_c2 + c13_63*x_c3 + c13_64*x_c4 - c13_66*x_cg - c13_67*l_T - c13_68*y_c1 - c13_69*y_c2 - c13_70*y_c3 - c13_71*y_c4
    # --- stage: d_X__u, d_X__v, d_X__w, d_X__p, d_X__q, d_X__r, ... (146 entries)
    tmp714 = math.pi*c13_2
    tmp715 = rho*tmp714
    tmp716 = c13_1*tmp715
    tmp717 = c13_45*c13_46*c13_47*eta_T
    tmp718 = tmp715*tmp717
    tmp719 = C_Y*c13_1
    tmp720 = C_TT*tmp717
    tmp721 = math.pi*rho
    d_X__u = d_X_fuselage__u - d_c13_17__u - d_c13_26__u - d_c13_35__u - d_c13_44__u - d_c13_7__u
    d_X__v = d_X_fuselage__v - d_c13_17__v - d_c13_26__v - d_c13_35__v - d_c13_44__v - d_c13_7__v
    d_X__w = d_X_fuselage__w - d_c13_17__w - d_c13_26__w - d_c13_35__w - d_c13_44__w - d_c13_7__w
    d_X__p = d_X_fuselage__p - d_c13_17__p - d_c13_26__p - d_c13_35__p - d_c13_44__p - d_c13_7__p
    d_X__q = d_X_fuselage__q - d_c13_17__q - d_c13_26__q - d_c13_35__q - d_c13_44__q - d_c13_7__q
    d_X__r = d_X_fuselage__r - d_c13_17__r - d_c13_26__r - d_c13_35__r - d_c13_44__r - d_c13_7__r
    d_X__Phi = d_X_fuselage__Phi - d_c13_17__Phi - d_c13_26__Phi - d_c13_35__Phi - d_c13_44__Phi - d_c13_7__Phi
    d_X__Theta = d_X_fuselage__Theta - d_c13_17__Theta - d_c13_26__Theta - d_c13_35__Theta - d_c13_44__Theta - d_c13_7__Theta
    d_X__Psi = d_X_fuselage__Psi - d_c13_17__Psi - d_c13_26__Psi - d_c13_35__Psi - d_c13_44__Psi - d_c13_7__Psi
    d_X__z_E = d_X_fuselage__z_E - d_c13_17__z_E - d_c13_26__z_E - d_c13_35__z_E - d_c13_44__z_E - d_c13_7__z_E
    d_X__beta_0 = -d_c13_7__beta_0
    d_X__beta_1c = -d_c13_7__beta_1c
    d_X__beta_1s = -d_c13_7__beta_1s
    d_X__beta_0_dot = -d_c13_7__beta_0_dot
    d_X__beta_1c_dot = -d_c13_7__beta_1c_dot
    d_X__beta_1s_dot = -d_c13_7__beta_1s_dot
    d_X__lambda_0 = d_X_fuselage__lambda_0 - d_c13_7__lambda_0
    d_X__lambda_1s = -d_c13_7__lambda_1s
    d_X__lambda_1c = -d_c13_7__lambda_1c
    d_X__Omega = d_X_fuselage__Omega - d_c13_7__Omega
    d_X__theta_0 = -d_c13_7__theta_0
    d_X__theta_1s = -d_c13_7__theta_1s
    d_X__theta_1c = -d_c13_7__theta_1c
    d_Y__u = d_C_TT__u*tmp718 + d_C_Y__u*tmp716 + d_Y_fin__u + d_Y_fuselage__u - d_c13_48__u - d_c13_49__u - d_c13_50__u - d_c13_51__u
    d_Y__v = d_C_TT__v*tmp718 + d_C_Y__v*tmp716 + d_Y_fin__v + d_Y_fuselage__v - d_c13_48__v - d_c13_49__v - d_c13_50__v - d_c13_51__v
    d_Y__w = math.pi*c13_1*c13_2*d_C_Y__w*rho + math.pi*c13_2*c13_45*c13_46*c13_47*d_C_TT__w*eta_T*rho + d_Y_fuselage__w - d_c13_48__w - d_c13_49__w - d_c13_50__w - d_c13_51__w
    d_Y__p = d_C_TT__p*tmp718 + d_C_Y__p*tmp716 + d_Y_fin__p + d_Y_fuselage__p - d_c13_48__p - d_c13_49__p - d_c13_50__p - d_c13_51__p
    d_Y__q = d_C_TT__q*tmp718 + d_C_Y__q*tmp716 + d_Y_fin__q + d_Y_fuselage__q - d_c13_48__q - d_c13_49__q - d_c13_50__q - d_c13_51__q
    d_Y__r = d_C_TT__r*tmp718 + d_C_Y__r*tmp716 + d_Y_fin__r + d_Y_fuselage__r - d_c13_48__r - d_c13_49__r - d_c13_50__r - d_c13_51__r
    d_Y__Phi = d_C_TT__Phi*tmp718 + d_C_Y__Phi*tmp716 + d_Y_fin__Phi + d_Y_fuselage__Phi - d_c13_48__Phi - d_c13_49__Phi - d_c13_50__Phi - d_c13_51__Phi
    d_Y__Theta = d_C_TT__Theta*tmp718 + d_C_Y__Theta*tmp716 + d_Y_fin__Theta + d_Y_fuselage__Theta - d_c13_48__Theta - d_c13_49__Theta - d_c13_50__Theta - d_c13_51__Theta
    d_Y__Psi = d_C_TT__Psi*tmp718 + d_C_Y__Psi*tmp716 + d_Y_fin__Psi + d_Y_fuselage__Psi - d_c13_48__Psi - d_c13_49__Psi - d_c13_50__Psi - d_c13_51__Psi
    d_Y__z_E = d_C_TT__z_E*tmp718 + d_Y_fin__z_E + d_Y_fuselage__z_E - d_c13_48__z_E - d_c13_49__z_E - d_c13_50__z_E - d_c13_51__z_E + d_rho__z_E*(tmp714*tmp719 + tmp714*tmp720)
    d_Y__beta_0 = d_C_Y__beta_0*tmp716
    d_Y__beta_1c = d_C_Y__beta_1c*tmp716
    d_Y__beta_1s = d_C_Y__beta_1s*tmp716
    d_Y__beta_0_dot = d_C_Y__beta_0_dot*tmp716
    d_Y__beta_1c_dot = d_C_Y__beta_1c_dot*tmp716
    d_Y__beta_1s_dot = d_C_Y__beta_1s_dot*tmp716
    d_Y__lambda_0 = d_C_Y__lambda_0*tmp716 + d_Y_fuselage__lambda_0
    d_Y__lambda_1s = d_C_Y__lambda_1s*tmp716
    d_Y__lambda_1c = d_C_Y__lambda_1c*tmp716
    d_Y__lambda_0T = d_C_TT__lambda_0T*tmp718
    d_Y__Omega = d_C_TT__Omega*tmp718 + d_C_Y__Omega*tmp716 + d_Y_fuselage__Omega + d_c13_2__Omega*(tmp719*tmp721 + tmp720*tmp721)
    d_Y__theta_0 = d_C_Y__theta_0*tmp716
    d_Y__theta_1s = d_C_Y__theta_1s*tmp716
    d_Y__theta_1c = d_C_Y__theta_1c*tmp716
    d_Y__theta_0T = d_C_TT__theta_0T*tmp718
    d_Z__u = d_Z_fuselage__u + d_Z_tailplane__u - d_c13_52__u - d_c13_53__u - d_c13_54__u - d_c13_55__u - d_c13_56__u
    d_Z__v = d_Z_fuselage__v + d_Z_tailplane__v - d_c13_52__v - d_c13_53__v - d_c13_54__v - d_c13_55__v - d_c13_56__v
    d_Z__w = d_Z_fuselage__w + d_Z_tailplane__w - d_c13_52__w - d_c13_53__w - d_c13_54__w - d_c13_55__w - d_c13_56__w
    d_Z__p = d_Z_fuselage__p + d_Z_tailplane__p - d_c13_52__p - d_c13_53__p - d_c13_54__p - d_c13_55__p - d_c13_56__p
    d_Z__q = d_Z_fuselage__q + d_Z_tailplane__q - d_c13_52__q - d_c13_53__q - d_c13_54__q - d_c13_55__q - d_c13_56__q
    d_Z__r = d_Z_fuselage__r + d_Z_tailplane__r - d_c13_52__r - d_c13_53__r - d_c13_54__r - d_c13_55__r - d_c13_56__r
    d_Z__Phi = d_Z_fuselage__Phi + d_Z_tailplane__Phi - d_c13_52__Phi - d_c13_53__Phi - d_c13_54__Phi - d_c13_55__Phi - d_c13_56__Phi
    d_Z__Theta = d_Z_fuselage__Theta + d_Z_tailplane__Theta - d_c13_52__Theta - d_c13_53__Theta - d_c13_54__Theta - d_c13_55__Theta - d_c13_56__Theta
    d_Z__Psi = d_Z_fuselage__Psi + d_Z_tailplane__Psi - d_c13_52__Psi - d_c13_53__Psi - d_c13_54__Psi - d_c13_55__Psi - d_c13_56__Psi
    d_Z__z_E = d_Z_fuselage__z_E + d_Z_tailplane__z_E - d_c13_52__z_E - d_c13_53__z_E - d_c13_54__z_E - d_c13_55__z_E - d_c13_56__z_E
    d_Z__beta_0 = -d_c13_52__beta_0
    d_Z__beta_1c = -d_c13_52__beta_1c
    d_Z__beta_1s = -d_c13_52__beta_1s
    d_Z__beta_0_dot = -d_c13_52__beta_0_dot
    d_Z__beta_1c_dot = -d_c13_52__beta_1c_dot
    d_Z__beta_1s_dot = -d_c13_52__beta_1s_dot
    d_Z__lambda_0 = d_Z_fuselage__lambda_0 + d_Z_tailplane__lambda_0 - d_c13_52__lambda_0
    d_Z__lambda_1s = -d_c13_52__lambda_1s
    d_Z__lambda_1c = -d_c13_52__lambda_1c
    d_Z__Omega = d_Z_fuselage__Omega + d_Z_tailplane__Omega - d_c13_52__Omega
    d_Z__theta_0 = -d_c13_52__theta_0
    d_Z__theta_1s = -d_c13_52__theta_1s
    d_Z__theta_1c = -d_c13_52__theta_1c
    d_L__u = -c13_6*d_c13_65__u + d_L_fin__u + d_c13_57__u*y_c1 + d_c13_58__u*y_c2 + d_c13_59__u*y_c3 + d_c13_60__u*y_c4 - d_c13_61__u*z_c1 - d_c13_62__u*z_c2 - d_c13_63__u*z_c3 - d_c13_64__u*z_c4 + d_c13_66__u*h_R + d_c13_67__u*h_T
    d_L__v = -c13_6*d_c13_65__v + d_L_fin__v + d_c13_57__v*y_c1 + d_c13_58__v*y_c2 + d_c13_59__v*y_c3 + d_c13_60__v*y_c4 - d_c13_61__v*z_c1 - d_c13_62__v*z_c2 - d_c13_63__v*z_c3 - d_c13_64__v*z_c4 + d_c13_66__v*h_R + d_c13_67__v*h_T
    d_L__w = -c13_6*d_c13_65__w + d_c13_57__w*y_c1 + d_c13_58__w*y_c2 + d_c13_59__w*y_c3 + d_c13_60__w*y_c4 - d_c13_61__w*z_c1 - d_c13_62__w*z_c2 - d_c13_63__w*z_c3 - d_c13_64__w*z_c4 + d_c13_66__w*h_R + d_c13_67__w*h_T
    d_L__p = -c13_6*d_c13_65__p + d_L_fin__p + d_c13_57__p*y_c1 + d_c13_58__p*y_c2 + d_c13_59__p*y_c3 + d_c13_60__p*y_c4 - d_c13_61__p*z_c1 - d_c13_62__p*z_c2 - d_c13_63__p*z_c3 - d_c13_64__p*z_c4 + d_c13_66__p*h_R + d_c13_67__p*h_T
    d_L__q = -c13_6*d_c13_65__q + d_L_fin__q + d_c13_57__q*y_c1 + d_c13_58__q*y_c2 + d_c13_59__q*y_c3 + d_c13_60__q*y_c4 - d_c13_61__q*z_c1 - d_c13_62__q*z_c2 - d_c13_63__q*z_c3 - d_c13_64__q*z_c4 + d_c13_66__q*h_R + d_c13_67__q*h_T
    d_L__r = -c13_6*d_c13_65__r + d_L_fin__r + d_c13_57__r*y_c1 + d_c13_58__r*y_c2 + d_c13_59__r*y_c3 + d_c13_60__r*y_c4 - d_c13_61__r*z_c1 - d_c13_62__r*z_c2 - d_c13_63__r*z_c3 - d_c13_64__r*z_c4 + d_c13_66__r*h_R + d_c13_67__r*h_T
    d_L__Phi = -c13_6*d_c13_65__Phi + d_L_fin__Phi + d_c13_57__Phi*y_c1 + d_c13_58__Phi*y_c2 + d_c13_59__Phi*y_c3 + d_c13_60__Phi*y_c4 - d_c13_61__Phi*z_c1 - d_c13_62__Phi*z_c2 - d_c13_63__Phi*z_c3 - d_c13_64__Phi*z_c4 + d_c13_66__Phi*h_R + d_c13_67__Phi*h_T
    d_L__Theta = -c13_6*d_c13_65__Theta + d_L_fin__Theta + d_c13_57__Theta*y_c1 + d_c13_58__Theta*y_c2 + d_c13_59__Theta*y_c3 + d_c13_60__Theta*y_c4 - d_c13_61__Theta*z_c1 - d_c13_62__Theta*z_c2 - d_c13_63__Theta*z_c3 - d_c13_64__Theta*z_c4 + d_c13_66__Theta*h_R + d_c13_67__Theta*h_T
    d_L__Psi = -c13_6*d_c13_65__Psi + d_L_fin__Psi + d_c13_57__Psi*y_c1 + d_c13_58__Psi*y_c2 + d_c13_59__Psi*y_c3 + d_c13_60__Psi*y_c4 - d_c13_61__Psi*z_c1 - d_c13_62__Psi*z_c2 - d_c13_63__Psi*z_c3 - d_c13_64__Psi*z_c4 + d_c13_66__Psi*h_R + d_c13_67__Psi*h_T
    d_L__z_E = -c13_6*d_c13_65__z_E + d_L_fin__z_E + d_c13_57__z_E*y_c1 + d_c13_58__z_E*y_c2 + d_c13_59__z_E*y_c3 + d_c13_60__z_E*y_c4 - d_c13_61__z_E*z_c1 - d_c13_62__z_E*z_c2 - d_c13_63__z_E*z_c3 - d_c13_64__z_E*z_c4 + d_c13_66__z_E*h_R + d_c13_67__z_E*h_T
    d_L__beta_0 = d_c13_66__beta_0*h_R
    d_L__beta_1c = d_c13_66__beta_1c*h_R
    d_L__beta_1s = d_L_hb__beta_1s + d_c13_66__beta_1s*h_R
    d_L__beta_0_dot = d_c13_66__beta_0_dot*h_R
    d_L__beta_1c_dot = d_c13_66__beta_1c_dot*h_R
    d_L__beta_1s_dot = d_c13_66__beta_1s_dot*h_R
    d_L__lambda_0 = d_c13_66__lambda_0*h_R
    d_L__lambda_1s = d_c13_66__lambda_1s*h_R
    d_L__lambda_1c = d_c13_66__lambda_1c*h_R
    d_L__lambda_0T = -c13_6*d_c13_65__lambda_0T + d_c13_67__lambda_0T*h_T
    d_L__Omega = -c13_6*d_c13_65__Omega + d_c13_66__Omega*h_R + d_c13_67__Omega*h_T
    d_L__Q_e = -c13_6*d_c13_65__Q_e
    d_L__theta_0 = d_c13_66__theta_0*h_R
    d_L__theta_1s = d_c13_66__theta_1s*h_R
    d_L__theta_1c = d_c13_66__theta_1c*h_R
    d_L__theta_0T = -c13_6*d_c13_65__theta_0T + d_c13_67__theta_0T*h_T
    d_M__u = d_M_fuselage__u + d_M_tailplane__u - d_c13_52__u*x_cg - d_c13_57__u*x_c1 - d_c13_58__u*x_c2 - d_c13_59__u*x_c3 - d_c13_60__u*x_c4 + d_c13_68__u*z_c1 + d_c13_69__u*z_c2 + d_c13_70__u*z_c3 + d_c13_71__u*z_c4 + d_c13_7__u*h_R
    d_M__v = d_M_fuselage__v + d_M_tailplane__v - d_c13_52__v*x_cg - d_c13_57__v*x_c1 - d_c13_58__v*x_c2 - d_c13_59__v*x_c3 - d_c13_60__v*x_c4 + d_c13_68__v*z_c1 + d_c13_69__v*z_c2 + d_c13_70__v*z_c3 + d_c13_71__v*z_c4 + d_c13_7__v*h_R
    d_M__w = d_M_fuselage__w + d_M_tailplane__w - d_c13_52__w*x_cg - d_c13_57__w*x_c1 - d_c13_58__w*x_c2 - d_c13_59__w*x_c3 - d_c13_60__w*x_c4 + d_c13_68__w*z_c1 + d_c13_69__w*z_c2 + d_c13_70__w*z_c3 + d_c13_71__w*z_c4 + d_c13_7__w*h_R
    d_M__p = d_M_fuselage__p + d_M_tailplane__p - d_c13_52__p*x_cg - d_c13_57__p*x_c1 - d_c13_58__p*x_c2 - d_c13_59__p*x_c3 - d_c13_60__p*x_c4 + d_c13_68__p*z_c1 + d_c13_69__p*z_c2 + d_c13_70__p*z_c3 + d_c13_71__p*z_c4 + d_c13_7__p*h_R
    d_M__q = d_M_fuselage__q + d_M_tailplane__q - d_c13_52__q*x_cg - d_c13_57__q*x_c1 - d_c13_58__q*x_c2 - d_c13_59__q*x_c3 - d_c13_60__q*x_c4 + d_c13_68__q*z_c1 + d_c13_69__q*z_c2 + d_c13_70__q*z_c3 + d_c13_71__q*z_c4 + d_c13_7__q*h_R
    d_M__r = d_M_fuselage__r + d_M_tailplane__r - d_c13_52__r*x_cg - d_c13_57__r*x_c1 - d_c13_58__r*x_c2 - d_c13_59__r*x_c3 - d_c13_60__r*x_c4 + d_c13_68__r*z_c1 + d_c13_69__r*z_c2 + d_c13_70__r*z_c3 + d_c13_71__r*z_c4 + d_c13_7__r*h_R
    d_M__Phi = d_M_fuselage__Phi + d_M_tailplane__Phi - d_c13_52__Phi*x_cg - d_c13_57__Phi*x_c1 - d_c13_58__Phi*x_c2 - d_c13_59__Phi*x_c3 - d_c13_60__Phi*x_c4 + d_c13_68__Phi*z_c1 + d_c13_69__Phi*z_c2 + d_c13_70__Phi*z_c3 + d_c13_71__Phi*z_c4 + d_c13_7__Phi*h_R
    d_M__Theta = d_M_fuselage__Theta + d_M_tailplane__Theta - d_c13_52__Theta*x_cg - d_c13_57__Theta*x_c1 - d_c13_58__Theta*x_c2 - d_c13_59__Theta*x_c3 - d_c13_60__Theta*x_c4 + d_c13_68__Theta*z_c1 + d_c13_69__Theta*z_c2 + d_c13_70__Theta*z_c3 + d_c13_71__Theta*z_c4 + d_c13_7__Theta*h_R
    d_M__Psi = d_M_fuselage__Psi + d_M_tailplane__Psi - d_c13_52__Psi*x_cg - d_c13_57__Psi*x_c1 - d_c13_58__Psi*x_c2 - d_c13_59__Psi*x_c3 - d_c13_60__Psi*x_c4 + d_c13_68__Psi*z_c1 + d_c13_69__Psi*z_c2 + d_c13_70__Psi*z_c3 + d_c13_71__Psi*z_c4 + d_c13_7__Psi*h_R
    d_M__z_E = d_M_fuselage__z_E + d_M_tailplane__z_E - d_c13_52__z_E*x_cg - d_c13_57__z_E*x_c1 - d_c13_58__z_E*x_c2 - d_c13_59__z_E*x_c3 - d_c13_60__z_E*x_c4 + d_c13_68__z_E*z_c1 + d_c13_69__z_E*z_c2 + d_c13_70__z_E*z_c3 + d_c13_71__z_E*z_c4 + d_c13_7__z_E*h_R
    d_M__beta_0 = -d_c13_52__beta_0*x_cg + d_c13_7__beta_0*h_R
    d_M__beta_1c = d_M_hb__beta_1c - d_c13_52__beta_1c*x_cg + d_c13_7__beta_1c*h_R
    d_M__beta_1s = -d_c13_52__beta_1s*x_cg + d_c13_7__beta_1s*h_R
    d_M__beta_0_dot = -d_c13_52__beta_0_dot*x_cg + d_c13_7__beta_0_dot*h_R
    d_M__beta_1c_dot = -d_c13_52__beta_1c_dot*x_cg + d_c13_7__beta_1c_dot*h_R
    d_M__beta_1s_dot = -d_c13_52__beta_1s_dot*x_cg + d_c13_7__beta_1s_dot*h_R
    d_M__lambda_0 = d_M_fuselage__lambda_0 + d_M_tailplane__lambda_0 - d_c13_52__lambda_0*x_cg + d_c13_7__lambda_0*h_R
    d_M__lambda_1s = -d_c13_52__lambda_1s*x_cg + d_c13_7__lambda_1s*h_R
    d_M__lambda_1c = -d_c13_52__lambda_1c*x_cg + d_c13_7__lambda_1c*h_R
    d_M__Omega = d_M_fuselage__Omega + d_M_tailplane__Omega - d_c13_52__Omega*x_cg + d_c13_7__Omega*h_R
    d_M__theta_0 = -d_c13_52__theta_0*x_cg + d_c13_7__theta_0*h_R
    d_M__theta_1s = -d_c13_52__theta_1s*x_cg + d_c13_7__theta_1s*h_R
    d_M__theta_1c = -d_c13_52__theta_1c*x_cg + d_c13_7__theta_1c*h_R
    d_N__u = c13_0*d_c13_65__u + d_N_fin__u + d_N_fuselage__u + d_c13_61__u*x_c1 + d_c13_62__u*x_c2 + d_c13_63__u*x_c3 + d_c13_64__u*x_c4 - d_c13_66__u*x_cg - d_c13_67__u*l_T - d_c13_68__u*y_c1 - d_c13_69__u*y_c2 - d_c13_70__u*y_c3 - d_c13_71__u*y_c4
    d_N__v = c13_0*d_c13_65__v + d_N_fin__v + d_N_fuselage__v + d_c13_61__v*x_c1 + d_c13_62__v*x_c2 + d_c13_63__v*x_c3 + d_c13_64__v*x_c4 - d_c13_66__v*x_cg - d_c13_67__v*l_T - d_c13_68__v*y_c1 - d_c13_69__v*y_c2 - d_c13_70__v*y_c3 - d_c13_71__v*y_c4
    d_N__w = c13_0*d_c13_65__w + d_N_fuselage__w + d_c13_61__w*x_c1 + d_c13_62__w*x_c2 + d_c13_63__w*x_c3 + d_c13_64__w*x_c4 - d_c13_66__w*x_cg - d_c13_67__w*l_T - d_c13_68__w*y_c1 - d_c13_69__w*y_c2 - d_c13_70__w*y_c3 - d_c13_71__w*y_c4
    d_N__p = c13_0*d_c13_65__p + d_N_fin__p + d_N_fuselage__p + d_c13_61__p*x_c1 + d_c13_62__p*x_c2 + d_c13_63__p*x_c3 + d_c13_64__p*x_c4 - d_c13_66__p*x_cg - d_c13_67__p*l_T - d_c13_68__p*y_c1 - d_c13_69__p*y_c2 - d_c13_70__p*y_c3 - d_c13_71__p*y_c4
    d_N__q = c13_0*d_c13_65__q + d_N_fin__q + d_N_fuselage__q + d_c13_61__q*x_c1 + d_c13_62__q*x_c2 + d_c13_63__q*x_c3 + d_c13_64__q*x_c4 - d_c13_66__q*x_cg - d_c13_67__q*l_T - d_c13_68__q*y_c1 - d_c13_69__q*y_c2 - d_c13_70__q*y_c3 - d_c13_71__q*y_c4
    d_N__r = c13_0*d_c13_65__r + d_N_fin__r + d_N_fuselage__r + d_c13_61__r*x_c1 + d_c13_62__r*x_c2 + d_c13_63__r*x_c3 + d_c13_64__r*x_c4 - d_c13_66__r*x_cg - d_c13_67__r*l_T - d_c13_68__r*y_c1 - d_c13_69__r*y_c2 - d_c13_70__r*y_c3 - d_c13_71__r*y_c4
    d_N__Phi = c13_0*d_c13_65__Phi + d_N_fin__Phi + d_N_fuselage__Phi + d_c13_61__Phi*x_c1 + d_c13_62__Phi*x_c2 + d_c13_63__Phi*x_c3 + d_c13_64__Phi*x_c4 - d_c13_66__Phi*x_cg - d_c13_67__Phi*l_T - d_c13_68__Phi*y_c1 - d_c13_69__Phi*y_c2 - d_c13_70__Phi*y_c3 - d_c13_71__Phi*y_c4
    d_N__Theta = c13_0*d_c13_65__Theta + d_N_fin__Theta + d_N_fuselage__Theta + d_c13_61__Theta*x_c1 + d_c13_62__Theta*x_c2 + d_c13_63__Theta*x_c3 + d_c13_64__Theta*x_c4 - d_c13_66__Theta*x_cg - d_c13_67__Theta*l_T - d_c13_68__Theta*y_c1 - d_c13_69__Theta*y_c2 - d_c13_70__Theta*y_c3 - d_c13_71__Theta*y_c4
    d_N__Psi = c13_0*d_c13_65__Psi + d_N_fin__Psi + d_N_fuselage__Psi + d_c13_61__Psi*x_c1 + d_c13_62__Psi*x_c2 + d_c13_63__Psi*x_c3 + d_c13_64__Psi*x_c4 - d_c13_66__Psi*x_cg - d_c13_67__Psi*l_T - d_c13_68__Psi*y_c1 - d_c13_69__Psi*y_c2 - d_c13_70__Psi*y_c3 - d_c13_71__Psi*y_c4
    d_N__z_E = c13_0*d_c13_65__z_E + d_N_fin__z_E + d_N_fuselage__z_E + d_c13_61__z_E*x_c1 + d_c13_62__z_E*x_c2 + d_c13_63__z_E*x_c3 + d_c13_64__z_E*x_c4 - d_c13_66__z_E*x_cg - d_c13_67__z_E*l_T - d_c13_68__z_E*y_c1 - d_c13_69__z_E*y_c2 - d_c13_70__z_E*y_c3 - d_c13_71__z_E*y_c4
    d_N__beta_0 = -d_c13_66__beta_0*x_cg
    d_N__beta_1c = -d_c13_66__beta_1c*x_cg
    d_N__beta_1s = d_N_hb__beta_1s - d_c13_66__beta_1s*x_cg
    d_N__beta_0_dot = -d_c13_66__beta_0_dot*x_cg
    d_N__beta_1c_dot = -d_c13_66__beta_1c_dot*x_cg
    d_N__beta_1s_dot = -d_c13_66__beta_1s_dot*x_cg
    d_N__lambda_0 = d_N_fuselage__lambda_0 - d_c13_66__lambda_0*x_cg
    d_N__lambda_1s = -d_c13_66__lambda_1s*x_cg
    d_N__lambda_1c = -d_c13_66__lambda_1c*x_cg
    d_N__lambda_0T = c13_0*d_c13_65__lambda_0T - d_c13_67__lambda_0T*l_T
    d_N__Omega = c13_0*d_c13_65__Omega + d_N_fuselage__Omega - d_c13_66__Omega*x_cg - d_c13_67__Omega*l_T
    d_N__Q_e = c13_0*d_c13_65__Q_e
    d_N__theta_0 = -d_c13_66__theta_0*x_cg
    d_N__theta_1s = -d_c13_66__theta_1s*x_cg
    d_N__theta_1c = -d_c13_66__theta_1c*x_cg
    d_N__theta_0T = c13_0*d_c13_65__theta_0T - d_c13_67__theta_0T*l_T
    # --- stage: c14_0, c14_1, c14_2
    c14_0 = 1.0/(M_a)
    c14_1 = g*math.cos(Theta)
    c14_2 = (I_xz*I_xz)
    # --- stage: c14_3, c14_4, c14_5
    c14_3 = 1.0/((I_xx*I_zz - c14_2))
    c14_4 = q*r
    c14_5 = p*q
    # --- stage: c14_6, c14_7, c14_8
    c14_6 = I_xz*c14_5
    c14_7 = I_yy*c14_4
    c14_8 = I_xz*c14_4
    # --- stage: d_c14_1__Theta, d_c14_4__q, d_c14_4__r, d_c14_5__p, d_c14_5__q
    d_c14_1__Theta = -g*math.sin(Theta)
    d_c14_4__q = r
    d_c14_4__r = q
    d_c14_5__p = q
    d_c14_5__q = p
    # --- stage: d_c14_6__p, d_c14_6__q, d_c14_7__q, d_c14_7__r, d_c14_8__q, d_c14_8__r
    d_c14_6__p = I_xz*d_c14_5__p
    d_c14_6__q = I_xz*d_c14_5__q
    d_c14_7__q = I_yy*d_c14_4__q
    d_c14_7__r = I_yy*d_c14_4__r
    d_c14_8__q = I_xz*d_c14_4__q
    d_c14_8__r = I_xz*d_c14_4__r
    # --- stage: u_dot, v_dot, w_dot, p_dot, q_dot, r_dot
    u_dot = X*c14_0 - g*math.sin(Theta) - q*w + r*v
    v_dot = Y*c14_0 + c14_1*math.sin(Phi) + p*w - r*u
    w_dot = Z*c14_0 + c14_1*math.cos(Phi) - p*v + q*u
    p_dot = c14_3*(I_xx*c14_6 + I_xz*N - I_yy*c14_6 - (I_zz*I_zz)*c14_4 + I_zz*L + I_zz*c14_6 + I_zz*c14_7 - c14_2*c14_4)
    q_dot = -(I_xx*p*r + I_xz*(p*p) - I_xz*(r*r) - I_zz*p*r - M)/I_yy
    r_dot = c14_3*((I_xx*I_xx)*c14_5 - I_xx*I_yy*c14_5 + I_xx*N - I_xx*c14_8 + I_xz*L + I_xz*c14_7 - I_zz*c14_8 + c14_2*c14_5)
    # --- stage: d_u_dot__u, d_u_dot__v, d_u_dot__w, d_u_dot__p, d_u_dot__q, d_u_dot__r, ... (146 entries)
    tmp722 = math.cos(Phi)
    tmp723 = math.sin(Phi)
    tmp724 = I_xz*c14_3
    tmp725 = I_zz*c14_3
    tmp726 = I_xx + I_zz
    tmp727 = c14_3*(-I_yy + tmp726)
    tmp728 = c14_3*(-(I_zz*I_zz) - c14_2)
    tmp729 = 1.0/(I_yy)
    tmp730 = 2.0*I_xz
    tmp731 = I_xx*c14_3
    tmp732 = c14_3*((I_xx*I_xx) - I_xx*I_yy + c14_2)
    tmp733 = -c14_3*tmp726
    d_u_dot__u = c14_0*d_X__u
    d_u_dot__v = c14_0*d_X__v + r
    d_u_dot__w = c14_0*d_X__w - q
    d_u_dot__p = c14_0*d_X__p
    d_u_dot__q = c14_0*d_X__q - w
    d_u_dot__r = c14_0*d_X__r + v
    d_u_dot__Phi = c14_0*d_X__Phi
    d_u_dot__Theta = c14_0*d_X__Theta - g*math.cos(Theta)
    d_u_dot__Psi = c14_0*d_X__Psi
    d_u_dot__z_E = c14_0*d_X__z_E
    d_u_dot__beta_0 = c14_0*d_X__beta_0
    d_u_dot__beta_1c = c14_0*d_X__beta_1c
    d_u_dot__beta_1s = c14_0*d_X__beta_1s
    d_u_dot__beta_0_dot = c14_0*d_X__beta_0_dot
    d_u_dot__beta_1c_dot = c14_0*d_X__beta_1c_dot
    d_u_dot__beta_1s_dot = c14_0*d_X__beta_1s_dot
    d_u_dot__lambda_0 = c14_0*d_X__lambda_0
    d_u_dot__lambda_1s = c14_0*d_X__lambda_1s
    d_u_dot__lambda_1c = c14_0*d_X__lambda_1c
    d_u_dot__Omega = c14_0*d_X__Omega
    d_u_dot__theta_0 = c14_0*d_X__theta_0
    d_u_dot__theta_1s = c14_0*d_X__theta_1s
    d_u_dot__theta_1c = c14_0*d_X__theta_1c
    d_v_dot__u = c14_0*d_Y__u - r
    d_v_dot__v = c14_0*d_Y__v
    d_v_dot__w = c14_0*d_Y__w + p
    d_v_dot__p = c14_0*d_Y__p + w
    d_v_dot__q = c14_0*d_Y__q
    d_v_dot__r = c14_0*d_Y__r - u
    d_v_dot__Phi = c14_0*d_Y__Phi + c14_1*tmp722
    d_v_dot__Theta = c14_0*d_Y__Theta + d_c14_1__Theta*tmp723
    d_v_dot__Psi = c14_0*d_Y__Psi
    d_v_dot__z_E = c14_0*d_Y__z_E
    d_v_dot__beta_0 = c14_0*d_Y__beta_0
    d_v_dot__beta_1c = c14_0*d_Y__beta_1c
    d_v_dot__beta_1s = c14_0*d_Y__beta_1s
    d_v_dot__beta_0_dot = c14_0*d_Y__beta_0_dot
    d_v_dot__beta_1c_dot = c14_0*d_Y__beta_1c_dot
    d_v_dot__beta_1s_dot = c14_0*d_Y__beta_1s_dot
    d_v_dot__lambda_0 = c14_0*d_Y__lambda_0
    d_v_dot__lambda_1s = c14_0*d_Y__lambda_1s
    d_v_dot__lambda_1c = c14_0*d_Y__lambda_1c
    d_v_dot__lambda_0T = c14_0*d_Y__lambda_0T
    d_v_dot__Omega = c14_0*d_Y__Omega
    d_v_dot__theta_0 = c14_0*d_Y__theta_0
    d_v_dot__theta_1s = c14_0*d_Y__theta_1s
    d_v_dot__theta_1c = c14_0*d_Y__theta_1c
    d_v_dot__theta_0T = c14_0*d_Y__theta_0T
    d_w_dot__u = c14_0*d_Z__u + q
    d_w_dot__v = c14_0*d_Z__v - p
    d_w_dot__w = c14_0*d_Z__w
    d_w_dot__p = c14_0*d_Z__p - v
    d_w_dot__q = c14_0*d_Z__q + u
    d_w_dot__r = c14_0*d_Z__r
    d_w_dot__Phi = c14_0*d_Z__Phi - c14_1*tmp723
    d_w_dot__Theta = c14_0*d_Z__Theta + d_c14_1__Theta*tmp722
    d_w_dot__Psi = c14_0*d_Z__Psi
    d_w_dot__z_E = c14_0*d_Z__z_E
    d_w_dot__beta_0 = c14_0*d_Z__beta_0
    d_w_dot__beta_1c = c14_0*d_Z__beta_1c
    d_w_dot__beta_1s = c14_0*d_Z__beta_1s
    d_w_dot__beta_0_dot = c14_0*d_Z__beta_0_dot
    d_w_dot__beta_1c_dot = c14_0*d_Z__beta_1c_dot
    d_w_dot__beta_1s_dot = c14_0*d_Z__beta_1s_dot
    d_w_dot__lambda_0 = c14_0*d_Z__lambda_0
    d_w_dot__lambda_1s = c14_0*d_Z__lambda_1s
    d_w_dot__lambda_1c = c14_0*d_Z__lambda_1c
    d_w_dot__Omega = c14_0*d_Z__Omega
    d_w_dot__theta_0 = c14_0*d_Z__theta_0
    d_w_dot__theta_1s = c14_0*d_Z__theta_1s
    d_w_dot__theta_1c = c14_0*d_Z__theta_1c
    d_p_dot__u = d_L__u*tmp725 + d_N__u*tmp724
    d_p_dot__v = d_L__v*tmp725 + d_N__v*tmp724
    d_p_dot__w = d_L__w*tmp725 + d_N__w*tmp724
    d_p_dot__p = d_L__p*tmp725 + d_N__p*tmp724 + d_c14_6__p*tmp727
    d_p_dot__q = d_L__q*tmp725 + d_N__q*tmp724 + d_c14_4__q*tmp728 + d_c14_6__q*tmp727 + d_c14_7__q*tmp725
    d_p_dot__r = d_L__r*tmp725 + d_N__r*tmp724 + d_c14_4__r*tmp728 + d_c14_7__r*tmp725
    d_p_dot__Phi = d_L__Phi*tmp725 + d_N__Phi*tmp724
    d_p_dot__Theta = d_L__Theta*tmp725 + d_N__Theta*tmp724
    d_p_dot__Psi = d_L__Psi*tmp725 + d_N__Psi*tmp724
    d_p_dot__z_E = d_L__z_E*tmp725 + d_N__z_E*tmp724
    d_p_dot__beta_0 = d_L__beta_0*tmp725 + d_N__beta_0*tmp724
    d_p_dot__beta_1c = d_L__beta_1c*tmp725 + d_N__beta_1c*tmp724
    d_p_dot__beta_1s = d_L__beta_1s*tmp725 + d_N__beta_1s*tmp724
    d_p_dot__beta_0_dot = d_L__beta_0_dot*tmp725 + d_N__beta_0_dot*tmp724
    d_p_dot__beta_1c_dot = d_L__beta_1c_dot*tmp725 + d_N__beta_1c_dot*tmp724
    d_p_dot__beta_1s_dot = d_L__beta_1s_dot*tmp725 + d_N__beta_1s_dot*tmp724
    d_p_dot__lambda_0 = d_L__lambda_0*tmp725 + d_N__lambda_0*tmp724
    d_p_dot__lambda_1s = d_L__lambda_1s*tmp725 + d_N__lambda_1s*tmp724
    d_p_dot__lambda_1c = d_L__lambda_1c*tmp725 + d_N__lambda_1c*tmp724
    d_p_dot__lambda_0T = d_L__lambda_0T*tmp725 + d_N__lambda_0T*tmp724
    d_p_dot__Omega = d_L__Omega*tmp725 + d_N__Omega*tmp724
    d_p_dot__Q_e = d_L__Q_e*tmp725 + d_N__Q_e*tmp724
    d_p_dot__theta_0 = d_L__theta_0*tmp725 + d_N__theta_0*tmp724
    d_p_dot__theta_1s = d_L__theta_1s*tmp725 + d_N__theta_1s*tmp724
    d_p_dot__theta_1c = d_L__theta_1c*tmp725 + d_N__theta_1c*tmp724
    d_p_dot__theta_0T = d_L__theta_0T*tmp725 + d_N__theta_0T*tmp724
    d_q_dot__u = d_M__u*tmp729
    d_q_dot__v = d_M__v*tmp729
    d_q_dot__w = d_M__w*tmp729
    d_q_dot__p = d_M__p*tmp729 - tmp729*(I_xx*r - I_zz*r + p*tmp730)
    d_q_dot__q = d_M__q*tmp729
    d_q_dot__r = d_M__r*tmp729 - tmp729*(I_xx*p - I_zz*p - r*tmp730)
    d_q_dot__Phi = d_M__Phi*tmp729
    d_q_dot__Theta = d_M__Theta*tmp729
    d_q_dot__Psi = d_M__Psi*tmp729
    d_q_dot__z_E = d_M__z_E*tmp729
    d_q_dot__beta_0 = d_M__beta_0*tmp729
    d_q_dot__beta_1c = d_M__beta_1c*tmp729
    d_q_dot__beta_1s = d_M__beta_1s*tmp729
    d_q_dot__beta_0_dot = d_M__beta_0_dot*tmp729
    d_q_dot__beta_1c_dot = d_M__beta_1c_dot*tmp729
    d_q_dot__beta_1s_dot = d_M__beta_1s_dot*tmp729
    d_q_dot__lambda_0 = d_M__lambda_0*tmp729
    d_q_dot__lambda_1s = d_M__lambda_1s*tmp729
    d_q_dot__lambda_1c = d_M__lambda_1c*tmp729
    d_q_dot__Omega = d_M__Omega*tmp729
    d_q_dot__theta_0 = d_M__theta_0*tmp729
    d_q_dot__theta_1s = d_M__theta_1s*tmp729
    d_q_dot__theta_1c = d_M__theta_1c*tmp729
    d_r_dot__u = d_L__u*tmp724 + d_N__u*tmp731
    d_r_dot__v = d_L__v*tmp724 + d_N__v*tmp731
    d_r_dot__w = d_L__w*tmp724 + d_N__w*tmp731
    d_r_dot__p = d_L__p*tmp724 + d_N__p*tmp731 + d_c14_5__p*tmp732
    d_r_dot__q = d_L__q*tmp724 + d_N__q*tmp731 + d_c14_5__q*tmp732 + d_c14_7__q*tmp724 + d_c14_8__q*tmp733
    d_r_dot__r = d_L__r*tmp724 + d_N__r*tmp731 + d_c14_7__r*tmp724 + d_c14_8__r*tmp733
    d_r_dot__Phi = d_L__Phi*tmp724 + d_N__Phi*tmp731
    d_r_dot__Theta = d_L__Theta*tmp724 + d_N__Theta*tmp731
    d_r_dot__Psi = d_L__Psi*tmp724 + d_N__Psi*tmp731
    d_r_dot__z_E = d_L__z_E*tmp724 + d_N__z_E*tmp731
    d_r_dot__beta_0 = d_L__beta_0*tmp724 + d_N__beta_0*tmp731
    d_r_dot__beta_1c = d_L__beta_1c*tmp724 + d_N__beta_1c*tmp731
    d_r_dot__beta_1s = d_L__beta_1s*tmp724 + d_N__beta_1s*tmp731
    d_r_dot__beta_0_dot = d_L__beta_0_dot*tmp724 + d_N__beta_0_dot*tmp731
    d_r_dot__beta_1c_dot = d_L__beta_1c_dot*tmp724 + d_N__beta_1c_dot*tmp731
    d_r_dot__beta_1s_dot = d_L__beta_1s_dot*tmp724 + d_N__beta_1s_dot*tmp731
    d_r_dot__lambda_0 = d_L__lambda_0*tmp724 + d_N__lambda_0*tmp731
    d_r_dot__lambda_1s = d_L__lambda_1s*tmp724 + d_N__lambda_1s*tmp731
    d_r_dot__lambda_1c = d_L__lambda_1c*tmp724 + d_N__lambda_1c*tmp731
    d_r_dot__lambda_0T = d_L__lambda_0T*tmp724 + d_N__lambda_0T*tmp731
    d_r_dot__Omega = d_L__Omega*tmp724 + d_N__Omega*tmp731
    d_r_dot__Q_e = d_L__Q_e*tmp724 + d_N__Q_e*tmp731
    d_r_dot__theta_0 = d_L__theta_0*tmp724 + d_N__theta_0*tmp731
    d_r_dot__theta_1s = d_L__theta_1s*tmp724 + d_N__theta_1s*tmp731
    d_r_dot__theta_1c = d_L__theta_1c*tmp724 + d_N__theta_1c*tmp731
    d_r_dot__theta_0T = d_L__theta_0T*tmp724 + d_N__theta_0T*tmp731
    # --- stage: c15_0
    c15_0 = 1.0/(Omega*Omega)
    # --- stage: d_c15_0__Omega
    d_c15_0__Omega = -2.0/(Omega*Omega*Omega)
    # --- stage: p_bar_h_p, q_bar_h_p
    p_bar_h_p = c15_0*(p_dot*math.cos(gamma_s) + r_dot*math.sin(gamma_s))
    q_bar_h_p = c15_0*q_dot
    # --- stage: d_p_bar_h_p__u, d_p_bar_h_p__v, d_p_bar_h_p__w, d_p_bar_h_p__p, d_p_bar_h_p__q, d_p_bar_h_p__r, ... (49 entries)
    tmp734 = math.cos(gamma_s)
    tmp735 = c15_0*tmp734
    tmp736 = math.sin(gamma_s)
    tmp737 = c15_0*tmp736
    d_p_bar_h_p__u = d_p_dot__u*tmp735 + d_r_dot__u*tmp737
    d_p_bar_h_p__v = d_p_dot__v*tmp735 + d_r_dot__v*tmp737
    d_p_bar_h_p__w = d_p_dot__w*tmp735 + d_r_dot__w*tmp737
    d_p_bar_h_p__p = d_p_dot__p*tmp735 + d_r_dot__p*tmp737
    d_p_bar_h_p__q = d_p_dot__q*tmp735 + d_r_dot__q*tmp737
    d_p_bar_h_p__r = d_p_dot__r*tmp735 + d_r_dot__r*tmp737
    d_p_bar_h_p__Phi = d_p_dot__Phi*tmp735 + d_r_dot__Phi*tmp737
    d_p_bar_h_p__Theta = d_p_dot__Theta*tmp735 + d_r_dot__Theta*tmp737
    d_p_bar_h_p__Psi = d_p_dot__Psi*tmp735 + d_r_dot__Psi*tmp737
    d_p_bar_h_p__z_E = d_p_dot__z_E*tmp735 + d_r_dot__z_E*tmp737
    d_p_bar_h_p__beta_0 = d_p_dot__beta_0*tmp735 + d_r_dot__beta_0*tmp737
    d_p_bar_h_p__beta_1c = d_p_dot__beta_1c*tmp735 + d_r_dot__beta_1c*tmp737
    d_p_bar_h_p__beta_1s = d_p_dot__beta_1s*tmp735 + d_r_dot__beta_1s*tmp737
    d_p_bar_h_p__beta_0_dot = d_p_dot__beta_0_dot*tmp735 + d_r_dot__beta_0_dot*tmp737
    d_p_bar_h_p__beta_1c_dot = d_p_dot__beta_1c_dot*tmp735 + d_r_dot__beta_1c_dot*tmp737
    d_p_bar_h_p__beta_1s_dot = d_p_dot__beta_1s_dot*tmp735 + d_r_dot__beta_1s_dot*tmp737
    d_p_bar_h_p__lambda_0 = d_p_dot__lambda_0*tmp735 + d_r_dot__lambda_0*tmp737
    d_p_bar_h_p__lambda_1s = d_p_dot__lambda_1s*tmp735 + d_r_dot__lambda_1s*tmp737
    d_p_bar_h_p__lambda_1c = d_p_dot__lambda_1c*tmp735 + d_r_dot__lambda_1c*tmp737
    d_p_bar_h_p__lambda_0T = d_p_dot__lambda_0T*tmp735 + d_r_dot__lambda_0T*tmp737
    d_p_bar_h_p__Omega = d_c15_0__Omega*(p_dot*tmp734 + r_dot*tmp736) + d_p_dot__Omega*tmp735 + d_r_dot__Omega*tmp737
    d_p_bar_h_p__Q_e = d_p_dot__Q_e*tmp735 + d_r_dot__Q_e*tmp737
    d_p_bar_h_p__theta_0 = d_p_dot__theta_0*tmp735 + d_r_dot__theta_0*tmp737
    d_p_bar_h_p__theta_1s = d_p_dot__theta_1s*tmp735 + d_r_dot__theta_1s*tmp737
    d_p_bar_h_p__theta_1c = d_p_dot__theta_1c*tmp735 + d_r_dot__theta_1c*tmp737
    d_p_bar_h_p__theta_0T = d_p_dot__theta_0T*tmp735 + d_r_dot__theta_0T*tmp737
    d_q_bar_h_p__u = c15_0*d_q_dot__u
    d_q_bar_h_p__v = c15_0*d_q_dot__v
    d_q_bar_h_p__w = c15_0*d_q_dot__w
    d_q_bar_h_p__p = c15_0*d_q_dot__p
    d_q_bar_h_p__q = c15_0*d_q_dot__q
    d_q_bar_h_p__r = c15_0*d_q_dot__r
    d_q_bar_h_p__Phi = c15_0*d_q_dot__Phi
    d_q_bar_h_p__Theta = c15_0*d_q_dot__Theta
    d_q_bar_h_p__Psi = c15_0*d_q_dot__Psi
    d_q_bar_h_p__z_E = c15_0*d_q_dot__z_E
    d_q_bar_h_p__beta_0 = c15_0*d_q_dot__beta_0
    d_q_bar_h_p__beta_1c = c15_0*d_q_dot__beta_1c
    d_q_bar_h_p__beta_1s = c15_0*d_q_dot__beta_1s
    d_q_bar_h_p__beta_0_dot = c15_0*d_q_dot__beta_0_dot
    d_q_bar_h_p__beta_1c_dot = c15_0*d_q_dot__beta_1c_dot
    d_q_bar_h_p__beta_1s_dot = c15_0*d_q_dot__beta_1s_dot
    d_q_bar_h_p__lambda_0 = c15_0*d_q_dot__lambda_0
    d_q_bar_h_p__lambda_1s = c15_0*d_q_dot__lambda_1s
    d_q_bar_h_p__lambda_1c = c15_0*d_q_dot__lambda_1c
    d_q_bar_h_p__Omega = c15_0*d_q_dot__Omega + d_c15_0__Omega*q_dot
    d_q_bar_h_p__theta_0 = c15_0*d_q_dot__theta_0
    d_q_bar_h_p__theta_1s = c15_0*d_q_dot__theta_1s
    d_q_bar_h_p__theta_1c = c15_0*d_q_dot__theta_1c
    # --- outputs
    tmp738 = math.sin(Phi)
    tmp739 = math.tan(Theta)
    tmp740 = tmp738*tmp739
    tmp741 = math.cos(Phi)
    tmp742 = tmp739*tmp741
    tmp743 = q*tmp741
    tmp744 = r*tmp738
    tmp745 = math.cos(Theta)
    tmp746 = 1.0/(tmp745)
    tmp747 = q*tmp738
    tmp748 = r*tmp741
    tmp749 = math.sin(Psi)
    tmp750 = tmp741*tmp749
    tmp751 = math.sin(Theta)
    tmp752 = math.cos(Psi)
    tmp753 = tmp738*tmp752
    tmp754 = -tmp750 + tmp751*tmp753
    tmp755 = tmp738*tmp749
    tmp756 = tmp741*tmp752
    tmp757 = tmp751*tmp756 + tmp755
    tmp758 = tmp745*tmp752
    tmp759 = tmp754*v + tmp757*w + tmp758*u
    tmp760 = tmp751*tmp755 + tmp756
    tmp761 = -tmp741*tmp749*tmp751 + tmp753
    tmp762 = -tmp761
    tmp763 = tmp745*tmp749
    tmp764 = tmp763*u
    tmp765 = tmp751*u
    tmp766 = tmp738*tmp745
    tmp767 = tmp741*tmp745
    tmp768 = (Omega*Omega)
    tmp769 = 1.0/(I_beta)
    tmp770 = K_beta*tmp769
    tmp771 = tmp770/tmp768
    tmp772 = tmp771 + 1.0
    tmp773 = (R*R*R*R)
    tmp774 = a_0*c*tmp769*tmp773
    tmp775 = (1.0/6.0)*tmp774
    tmp776 = lambda_0*tmp775
    tmp777 = (1.0/8.0)*tmp774
    tmp778 = rho*tmp777
    tmp779 = mu_z*tmp775
    tmp780 = theta_0*tmp778
    tmp781 = theta_tw*tmp774
    tmp782 = (1.0/10.0)*tmp781
    tmp783 = (1.0/12.0)*tmp774
    tmp784 = rho*tmp783
    tmp785 = beta_1s_p*tmp784
    tmp786 = lambda_1s*tmp784
    tmp787 = theta_1s*tmp775
    tmp788 = rho*tmp787
    tmp789 = (mu_x*mu_x)
    tmp790 = (mu_y*mu_y)
    tmp791 = (1.0/12.0)*tmp781
    tmp792 = tmp789*tmp791
    tmp793 = tmp790*tmp791
    tmp794 = mu_y*s_Omega
    tmp795 = tmp784*tmp794
    tmp796 = rho*tmp775
    tmp797 = theta_1c*tmp796
    tmp798 = p_bar_h*s_Omega
    tmp799 = tmp784*tmp798
    tmp800 = -beta_0*tmp772 - beta_0_p*tmp778 - beta_1c_p*tmp795 - lambda_1c*tmp795 - mu_x*tmp785 - mu_x*tmp786 + mu_x*tmp788 + mu_x*tmp799 + q_bar_h*tmp795 - rho*tmp776 + rho*tmp779 + rho*tmp782 + rho*tmp792 + rho*tmp793 + tmp780*tmp789 + tmp780*tmp790 + tmp780 + tmp794*tmp797
    tmp801 = mu_x*tmp794
    tmp802 = tmp778*tmp801
    tmp803 = tmp771 + tmp802
    tmp804 = (1.0/16.0)*tmp774
    tmp805 = tmp790*tmp804
    tmp806 = rho*tmp805
    tmp807 = tmp789*tmp804
    tmp808 = rho*tmp807
    tmp809 = tmp778 + tmp808
    tmp810 = -tmp806 + tmp809
    tmp811 = 2.0*s_Omega
    tmp812 = theta_1c*tmp778
    tmp813 = beta_0*tmp796
    tmp814 = (3.0/16.0)*tmp774
    tmp815 = tmp790*tmp814
    tmp816 = theta_1c*tmp815
    tmp817 = rho*tmp774
    tmp818 = (1.0/4.0)*tmp817
    tmp819 = lambda_0*tmp818
    tmp820 = beta_0_p*tmp796
    tmp821 = (1.0/3.0)*theta_0
    tmp822 = tmp817*tmp821
    tmp823 = mu_z*tmp818
    tmp824 = (1.0/4.0)*tmp781
    tmp825 = rho*tmp824
    tmp826 = theta_1s*tmp778
    tmp827 = -beta_1c*tmp803 - beta_1c_p*tmp778 - beta_1s*tmp810 - 2.0*beta_1s_p - lambda_1c*tmp778 - mu_x*tmp813 + p_bar_h*tmp811 + q_bar_h*tmp778 + q_bar_h_p + rho*tmp816 + theta_1c*tmp808 - tmp794*tmp819 - tmp794*tmp820 + tmp794*tmp822 + tmp794*tmp823 + tmp794*tmp825 + tmp801*tmp826 + tmp812
    tmp828 = tmp778 + tmp806
    tmp829 = -tmp808 + tmp828
    tmp830 = tmp771 - tmp802
    tmp831 = tmp789*tmp814
    tmp832 = theta_1s*tmp831
    tmp833 = mu_x*tmp812
    tmp834 = beta_1c*tmp829 + 2.0*beta_1c_p - beta_1s*tmp830 - beta_1s_p*tmp778 - lambda_1s*tmp778 - mu_x*tmp819 - mu_x*tmp820 + mu_x*tmp822 + mu_x*tmp823 + mu_x*tmp825 + p_bar_h_p*s_Omega - 2.0*q_bar_h + rho*tmp832 + theta_1s*tmp806 + tmp778*tmp798 + tmp794*tmp813 + tmp794*tmp833 + tmp826
    tmp835 = (lambda_0*lambda_0)
    tmp836 = (R_over_h*R_over_h)
    tmp837 = 16.0*tmp789 + 16.0*tmp790 + 16.0*tmp835 + 1.0/62500000000000000000000.0
    tmp838 = 1.0/(tmp837)
    tmp839 = tmp836*tmp838
    tmp840 = tmp835*tmp839
    tmp841 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp842 = tmp789 + tmp790
    tmp843 = tmp842/tmp841
    tmp844 = (tmp843 <= 0.0)
    tmp845 = (tmp843 >= 9.0/16.0)
    tmp846 = 1.0/(tmp841*tmp841)
    tmp847 = (tmp842*tmp842)
    tmp848 = 1.0/(tmp841*tmp841*tmp841)
    tmp849 = (tmp842*tmp842*tmp842)
    tmp850 = 1.0 - ((0.0) if tmp844 else (1.0) if tmp845 else ((256.0/27.0)*tmp846*tmp847 - 8192.0/729.0*tmp848*tmp849))
    tmp851 = (tmp850*tmp850)
    tmp852 = tmp835 + 1.0/1000000000000000000000000.0
    tmp853 = 1.0/(tmp852)
    tmp854 = lambda_0*mu_z*tmp853
    tmp855 = (tmp854 <= 3.0/2.0)
    tmp856 = (tmp854 >= 2.0)
    tmp857 = 2.0*tmp854 - 3.0
    tmp858 = (tmp857*tmp857)
    tmp859 = 1.0 - ((0.0) if tmp855 else (1.0) if tmp856 else (-2.0*(tmp857*tmp857*tmp857) + 3.0*tmp858))
    tmp860 = (tmp859*tmp859)
    tmp861 = (tmp854 <= 3.0/20.0)
    tmp862 = (tmp854 >= 7.0/20.0)
    tmp863 = 5.0*tmp854 - 3.0/4.0
    tmp864 = (tmp863*tmp863)
    tmp865 = -2.0*(tmp863*tmp863*tmp863) + 3.0*tmp864
    tmp866 = ((0.0) if tmp861 else (1.0) if tmp862 else ((tmp865*tmp865)))
    tmp867 = tmp860*tmp866
    tmp868 = tmp851*tmp867
    tmp869 = lambda_0 - mu_z
    tmp870 = (tmp869*tmp869) + 1.0/1000000000000000000000000.0
    tmp871 = tmp835*tmp868 + tmp870
    tmp872 = math.sqrt(tmp871)
    tmp873 = tmp842 + tmp871
    tmp874 = math.sqrt(tmp873)
    tmp875 = tmp872 + tmp874
    tmp876 = 1.0/(tmp875*tmp875)
    tmp877 = tmp789*tmp876
    tmp878 = tmp790*tmp876
    tmp879 = tmp877 + tmp878
    tmp880 = tmp879 - 1.0
    tmp881 = 4096.0*tmp877
    tmp882 = (math.pi*math.pi)
    tmp883 = 225.0*tmp882
    tmp884 = tmp877*tmp883 - tmp881 + 4096.0
    tmp885 = 4096.0*tmp878
    tmp886 = tmp878*tmp883 - tmp885
    tmp887 = tmp884 + tmp886
    tmp888 = 1.0/(tmp887)
    tmp889 = math.sqrt(tmp842 + tmp870)
    tmp890 = (tmp854 <= 2.0)
    tmp891 = (tmp854 >= 3.0)
    tmp892 = tmp854 - 2.0
    tmp893 = (tmp892*tmp892)
    tmp894 = 1.0 - ((0.0) if tmp890 else (1.0) if tmp891 else (-2.0*(tmp892*tmp892*tmp892) + 3.0*tmp893))
    tmp895 = ((0.0) if tmp861 else (1.0) if tmp862 else (tmp865))
    tmp896 = tmp850*tmp895
    tmp897 = tmp894*tmp896
    tmp898 = 1.0 - tmp897
    tmp899 = tmp854 - 1.0
    tmp900 = (tmp854 < 1.0)
    tmp901 = ((2.0*(tmp899*tmp899)) if tmp900 else (0.0))
    tmp902 = 3.0*tmp854 + 1.0
    tmp903 = (tmp902*tmp902)
    tmp904 = tmp901 - 2.0/49.0*tmp903
    tmp905 = math.sqrt((tmp904*tmp904) + 1.0/2500.0)
    tmp906 = (1.0/2.0)*tmp901 + (1.0/49.0)*tmp903 + (1.0/2.0)*tmp905
    tmp907 = abs(lambda_0)
    tmp908 = (1.0/2.0)*tmp906*tmp907
    tmp909 = tmp889*tmp898 + tmp897*tmp908
    tmp910 = tmp888*tmp909
    tmp911 = 8192.0*tmp910
    tmp912 = tmp880*tmp911
    tmp913 = 1.0/(tmp875)
    tmp914 = tmp910*tmp913
    tmp915 = 960.0*math.pi
    tmp916 = lambda_1c*tmp915
    tmp917 = tmp914*tmp916
    tmp918 = lambda_1s*s_Omega
    tmp919 = tmp915*tmp918
    tmp920 = tmp914*tmp919
    tmp921 = (3.0/8.0)*math.pi
    tmp922 = tmp921*(-C_T*tmp840 + C_T + lambda_0*tmp912 - mu_x*tmp917 + mu_y*tmp920)
    tmp923 = tmp884 + tmp885
    tmp924 = 1.0/(tmp874)
    tmp925 = tmp872*tmp924
    tmp926 = lambda_0*tmp925 + tmp874
    tmp927 = tmp888*tmp926
    tmp928 = tmp879 + 1.0
    tmp929 = 1.0/(tmp928)
    tmp930 = (1.0/2.0)*tmp929
    tmp931 = tmp927*tmp930
    tmp932 = lambda_1s*tmp931
    tmp933 = lambda_0*tmp888
    tmp934 = tmp913*tmp915
    tmp935 = tmp933*tmp934
    tmp936 = tmp926*tmp935
    tmp937 = s_Omega*tmp936
    tmp938 = 225.0*tmp882 - 8192.0
    tmp939 = lambda_1c*tmp931
    tmp940 = tmp938*tmp939
    tmp941 = mu_x*tmp876
    tmp942 = tmp794*tmp941
    tmp943 = (45.0/16.0)*math.pi
    tmp944 = tmp943*(C_L_aero*s_Omega + mu_y*tmp937 + tmp923*tmp932 + tmp940*tmp942)
    tmp945 = tmp881 + tmp886 + 4096.0
    tmp946 = tmp932*tmp938
    tmp947 = tmp943*(C_M_aero - mu_x*tmp936 + tmp939*tmp945 + tmp942*tmp946)
    tmp948 = Omega*tmp921
    tmp949 = (lambda_0T*lambda_0T)
    tmp950 = tmp949 + 1.0/1000000000000000000000000.0
    tmp951 = 1.0/(tmp950)
    tmp952 = lambda_0T*mu_zT*tmp951
    tmp953 = (tmp952 <= 2.0)
    tmp954 = (tmp952 >= 3.0)
    tmp955 = tmp952 - 2.0
    tmp956 = (tmp955*tmp955)
    tmp957 = 1.0 - ((0.0) if tmp953 else (1.0) if tmp954 else (-2.0*(tmp955*tmp955*tmp955) + 3.0*tmp956))
    tmp958 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp959 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp960 = tmp959/tmp958
    tmp961 = (tmp960 <= 0.0)
    tmp962 = (tmp960 >= 9.0/16.0)
    tmp963 = 1.0/(tmp958*tmp958)
    tmp964 = (tmp959*tmp959)
    tmp965 = 1.0/(tmp958*tmp958*tmp958)
    tmp966 = (tmp959*tmp959*tmp959)
    tmp967 = 1.0 - ((0.0) if tmp961 else (1.0) if tmp962 else ((256.0/27.0)*tmp963*tmp964 - 8192.0/729.0*tmp965*tmp966))
    tmp968 = (tmp952 <= 3.0/20.0)
    tmp969 = (tmp952 >= 7.0/20.0)
    tmp970 = 5.0*tmp952 - 3.0/4.0
    tmp971 = (tmp970*tmp970)
    tmp972 = ((0.0) if tmp968 else (1.0) if tmp969 else (-2.0*(tmp970*tmp970*tmp970) + 3.0*tmp971))
    tmp973 = tmp967*tmp972
    tmp974 = tmp957*tmp973
    tmp975 = 1.0 - tmp974
    tmp976 = lambda_0T - mu_zT
    tmp977 = math.sqrt(tmp959 + (tmp976*tmp976) + 1.0/1000000000000000000000000.0)
    tmp978 = 2.0*tmp977
    tmp979 = tmp952 - 1.0
    tmp980 = (tmp952 < 1.0)
    tmp981 = ((2.0*(tmp979*tmp979)) if tmp980 else (0.0))
    tmp982 = 3.0*tmp952 + 1.0
    tmp983 = (tmp982*tmp982)
    tmp984 = tmp981 - 2.0/49.0*tmp983
    tmp985 = math.sqrt((tmp984*tmp984) + 1.0/2500.0)
    tmp986 = (1.0/2.0)*tmp981 + (1.0/49.0)*tmp983 + (1.0/2.0)*tmp985
    tmp987 = abs(lambda_0T)
    tmp988 = tmp986*tmp987
    tmp989 = tmp974*tmp988 + tmp975*tmp978
    tmp990 = C_TT - lambda_0T*tmp989
    tmp991 = 1.0/(I_R)
    tmp992 = 1.0/(tau_e)
    tmp993 = I_R*(omega_gov*omega_gov)
    tmp994 = -Omega + Omega_0
    tmp995 = 2.0*I_R*omega_gov*zeta_gov
    tmp996 = 1.0/(tau_act)
    tmp997 = (tmp739*tmp739) + 1.0
    tmp998 = tmp751/(tmp745*tmp745)
    tmp999 = tmp745*v
    tmp1000 = tmp745*w
    tmp1001 = -tmp760
    tmp1002 = theta_0*tmp818
    tmp1003 = theta_tw*tmp796
    tmp1004 = tmp768*(mu_x*tmp1002 + mu_x*tmp1003 - tmp785 - tmp786 + tmp788 + tmp799)
    tmp1005 = tmp768*tmp796
    tmp1006 = s_Omega*tmp784
    tmp1007 = tmp768*(-beta_1c_p*tmp1006 - lambda_1c*tmp1006 + mu_y*tmp1002 + mu_y*tmp1003 + q_bar_h*tmp1006 + s_Omega*tmp797)
    tmp1008 = s_Omega*tmp768
    tmp1009 = mu_x*tmp1008*tmp784
    tmp1010 = mu_y*tmp1008
    tmp1011 = tmp1010*tmp784
    tmp1012 = theta_0*tmp777
    tmp1013 = mu_x*tmp783
    tmp1014 = tmp783*tmp794
    tmp1015 = tmp775*tmp794
    tmp1016 = d_rho__z_E*tmp768
    tmp1017 = tmp768*tmp778
    tmp1018 = mu_x*tmp768
    tmp1019 = tmp1018*tmp784
    tmp1020 = 2.0*Omega
    tmp1021 = 2.0*tmp770/Omega
    tmp1022 = mu_x*tmp1005
    tmp1023 = tmp1010*tmp796
    tmp1024 = beta_1s*tmp778
    tmp1025 = mu_x*tmp1024
    tmp1026 = beta_1c*tmp778
    tmp1027 = tmp768*((1.0/8.0)*a_0*c*mu_x*rho*theta_1c*tmp769*tmp773 + (1.0/8.0)*a_0*c*mu_y*rho*s_Omega*theta_1s*tmp769*tmp773 - tmp1025 - tmp1026*tmp794 - tmp813)
    tmp1028 = tmp1010*tmp818
    tmp1029 = (3.0/8.0)*tmp817
    tmp1030 = mu_x*tmp1026
    tmp1031 = tmp768*(mu_x*s_Omega*tmp826 + mu_y*theta_1c*tmp1029 + mu_y*tmp1024 - s_Omega*tmp1030 - s_Omega*tmp819 - s_Omega*tmp820 + s_Omega*tmp822 + s_Omega*tmp823 + s_Omega*tmp825)
    tmp1032 = tmp768*tmp811
    tmp1033 = theta_1c*tmp777
    tmp1034 = mu_x*tmp775
    tmp1035 = tmp774*tmp794
    tmp1036 = (1.0/4.0)*tmp1035
    tmp1037 = tmp777*tmp801
    tmp1038 = theta_1s*tmp777
    tmp1039 = 2.0*tmp768
    tmp1040 = -tmp1017
    tmp1041 = (1.0/3.0)*tmp817
    tmp1042 = mu_x*tmp1010*tmp778
    tmp1043 = tmp768*(mu_x*theta_1s*tmp1029 + tmp1024*tmp794 - tmp1030 + tmp794*tmp812 - tmp819 - tmp820 + tmp822 + tmp823 + tmp825)
    tmp1044 = tmp1018*tmp818
    tmp1045 = tmp768*(mu_y*tmp1026 + mu_y*tmp826 + s_Omega*tmp1025 + s_Omega*tmp813 + s_Omega*tmp833)
    tmp1046 = tmp1008*tmp778
    tmp1047 = mu_x*tmp774
    tmp1048 = (1.0/4.0)*tmp1047
    tmp1049 = tmp948*(1.0 - tmp840)
    tmp1050 = 1.0/(tmp875*tmp875*tmp875)
    tmp1051 = tmp844 or tmp845
    tmp1052 = tmp847*tmp848
    tmp1053 = (16384.0/243.0)*tmp1052
    tmp1054 = ((0.0) if tmp1051 else (-mu_x*tmp1053 + (1024.0/27.0)*mu_x*tmp842*tmp846))
    tmp1055 = tmp850*tmp867
    tmp1056 = tmp1055*tmp835
    tmp1057 = tmp1054*tmp1056
    tmp1058 = -mu_x + tmp1057
    tmp1059 = -tmp1058*tmp924
    tmp1060 = 1.0/(tmp872)
    tmp1061 = tmp1057*tmp1060
    tmp1062 = tmp1050*(-2.0*tmp1059 + 2.0*tmp1061)
    tmp1063 = tmp1062*tmp789
    tmp1064 = tmp1062*tmp790
    tmp1065 = tmp1063 + tmp1064 + 2.0*tmp941
    tmp1066 = lambda_0*tmp911
    tmp1067 = tmp898/tmp889
    tmp1068 = tmp894*tmp895
    tmp1069 = tmp1068*tmp889
    tmp1070 = tmp1068*tmp908
    tmp1071 = mu_x*tmp1067 + tmp1054*tmp1069 - tmp1054*tmp1070
    tmp1072 = 8192.0*tmp880
    tmp1073 = tmp1072*tmp933
    tmp1074 = 32.0*C_T*tmp836/(tmp837*tmp837)
    tmp1075 = tmp1074*tmp835
    tmp1076 = 1.0/(tmp887*tmp887)
    tmp1077 = 4096.0*tmp1064
    tmp1078 = 450.0*tmp882
    tmp1079 = tmp1078*tmp941
    tmp1080 = tmp1063*tmp883
    tmp1081 = tmp1064*tmp883
    tmp1082 = 8192.0*tmp941
    tmp1083 = 4096.0*tmp1063
    tmp1084 = tmp1082 + tmp1083
    tmp1085 = tmp1076*(tmp1077 - tmp1079 - tmp1080 - tmp1081 + tmp1084)
    tmp1086 = tmp1085*tmp909
    tmp1087 = lambda_0*tmp1072
    tmp1088 = tmp1071*tmp888
    tmp1089 = mu_x*tmp913*tmp916
    tmp1090 = -tmp1059 + tmp1061
    tmp1091 = tmp1090*tmp941
    tmp1092 = tmp910*tmp916
    tmp1093 = mu_y*tmp918
    tmp1094 = tmp1093*tmp934
    tmp1095 = mu_y*tmp876
    tmp1096 = tmp1090*tmp1095
    tmp1097 = tmp910*tmp919
    tmp1098 = tmp948*(mu_x*tmp1075 + tmp1065*tmp1066 + tmp1071*tmp1073 + tmp1086*tmp1087 - tmp1086*tmp1089 + tmp1086*tmp1094 - tmp1088*tmp1089 + tmp1088*tmp1094 - tmp1091*tmp1092 + tmp1096*tmp1097 - tmp917)
    tmp1099 = tmp861 or tmp862
    tmp1100 = lambda_0*tmp853
    tmp1101 = tmp855 or tmp856
    tmp1102 = tmp835*tmp851
    tmp1103 = tmp1102*tmp859*tmp866
    tmp1104 = ((0.0) if tmp1051 else (-1024.0/27.0*mu_z*tmp1052 + (16384.0/243.0)*mu_z*tmp849/(tmp841*tmp841*tmp841*tmp841)))
    tmp1105 = tmp1056*tmp1104 + tmp1103*((0.0) if tmp1101 else (12.0*lambda_0*tmp853*tmp857 - 12.0*tmp1100*tmp858)) - 1.0/2.0*tmp835*tmp851*tmp860*((0.0) if tmp1099 else (tmp865*(60.0*lambda_0*tmp853*tmp863 - 60.0*tmp1100*tmp864))) + tmp869
    tmp1106 = -tmp1105
    tmp1107 = tmp1060*tmp1106
    tmp1108 = tmp1106*tmp924
    tmp1109 = tmp1050*(-2.0*tmp1107 - 2.0*tmp1108)
    tmp1110 = tmp1109*tmp789
    tmp1111 = tmp1109*tmp790
    tmp1112 = tmp1110 + tmp1111
    tmp1113 = tmp890 or tmp891
    tmp1114 = tmp896*((0.0) if tmp1113 else (6.0*lambda_0*tmp853*tmp892 - 6.0*tmp1100*tmp893))
    tmp1115 = tmp1068*tmp1104
    tmp1116 = tmp850*tmp894
    tmp1117 = tmp1116*((0.0) if tmp1099 else (30.0*lambda_0*tmp853*tmp863 - 30.0*tmp1100*tmp864))
    tmp1118 = ((4.0*tmp1100*tmp899) if tmp900 else (0.0))
    tmp1119 = tmp1100*tmp902
    tmp1120 = (1.0/4.0)*tmp904/tmp905
    tmp1121 = (1.0/2.0)*tmp897
    tmp1122 = tmp1121*tmp907
    tmp1123 = -tmp1067*tmp869 - tmp1114*tmp908 - tmp1115*tmp908 + tmp1117*tmp908 + tmp1122*((1.0/2.0)*tmp1118 + (6.0/49.0)*tmp1119 + tmp1120*(2.0*tmp1118 - 24.0/49.0*tmp1119)) + tmp889*(tmp1114 + tmp1115 - tmp1117)
    tmp1124 = 4096.0*tmp1110
    tmp1125 = 4096.0*tmp1111
    tmp1126 = tmp1110*tmp883
    tmp1127 = tmp1111*tmp883
    tmp1128 = tmp1076*(tmp1124 + tmp1125 - tmp1126 - tmp1127)
    tmp1129 = tmp1087*tmp909
    tmp1130 = tmp1089*tmp888
    tmp1131 = tmp1089*tmp909
    tmp1132 = -tmp1107 - tmp1108
    tmp1133 = tmp1092*tmp941
    tmp1134 = tmp1094*tmp888
    tmp1135 = tmp1094*tmp909
    tmp1136 = tmp1095*tmp1097
    tmp1137 = tmp948*(tmp1066*tmp1112 + tmp1073*tmp1123 - tmp1123*tmp1130 + tmp1123*tmp1134 + tmp1128*tmp1129 - tmp1128*tmp1131 + tmp1128*tmp1135 - tmp1132*tmp1133 + tmp1132*tmp1136)
    tmp1138 = ((0.0) if tmp1051 else (-mu_y*tmp1053 + (1024.0/27.0)*mu_y*tmp842*tmp846))
    tmp1139 = tmp1056*tmp1138
    tmp1140 = -mu_y + tmp1139
    tmp1141 = -tmp1140*tmp924
    tmp1142 = tmp1060*tmp1139
    tmp1143 = tmp1050*(-2.0*tmp1141 + 2.0*tmp1142)
    tmp1144 = tmp1143*tmp789
    tmp1145 = tmp1143*tmp790
    tmp1146 = 2.0*tmp1095 + tmp1144 + tmp1145
    tmp1147 = mu_y*tmp1067 + tmp1069*tmp1138 - tmp1070*tmp1138
    tmp1148 = 4096.0*tmp1144
    tmp1149 = tmp1078*tmp1095
    tmp1150 = tmp1144*tmp883
    tmp1151 = tmp1145*tmp883
    tmp1152 = 8192.0*tmp1095
    tmp1153 = 4096.0*tmp1145
    tmp1154 = tmp1152 + tmp1153
    tmp1155 = tmp1148 - tmp1149 - tmp1150 - tmp1151 + tmp1154
    tmp1156 = tmp1076*tmp1129
    tmp1157 = tmp1076*tmp1131
    tmp1158 = -tmp1141 + tmp1142
    tmp1159 = tmp1076*tmp1135
    tmp1160 = tmp948*(mu_y*tmp1075 + tmp1066*tmp1146 + tmp1073*tmp1147 - tmp1130*tmp1147 - tmp1133*tmp1158 + tmp1134*tmp1147 + tmp1136*tmp1158 + tmp1155*tmp1156 - tmp1155*tmp1157 + tmp1155*tmp1159 + tmp920)
    tmp1161 = math.pi*Omega
    tmp1162 = (3.0/4.0)*C_T*R_over_h*tmp1161*tmp835*tmp838
    tmp1163 = (lambda_0*lambda_0*lambda_0)
    tmp1164 = mu_z*tmp835/(tmp852*tmp852)
    tmp1165 = 10.0*mu_z*tmp853 - 20.0*tmp1164
    tmp1166 = tmp864*(15.0*mu_z*tmp853 - 30.0*tmp1164)
    tmp1167 = 6.0*mu_z*tmp853 - 12.0*tmp1164
    tmp1168 = lambda_0*tmp868 + (1.0/2.0)*tmp1102*tmp860*((0.0) if tmp1099 else (tmp865*(6.0*tmp1165*tmp863 - 4.0*tmp1166))) - tmp1103*((0.0) if tmp1101 else (-2.0*tmp1167*tmp858 + 3.0*tmp857*(4.0*mu_z*tmp853 - 8.0*tmp1164))) + tmp869
    tmp1169 = tmp1060*tmp1168
    tmp1170 = tmp1168*tmp924
    tmp1171 = tmp1050*(-2.0*tmp1169 - 2.0*tmp1170)
    tmp1172 = tmp1171*tmp789
    tmp1173 = tmp1171*tmp790
    tmp1174 = tmp1172 + tmp1173
    tmp1175 = tmp1116*((0.0) if tmp1099 else (3.0*tmp1165*tmp863 - 2.0*tmp1166))
    tmp1176 = 2.0*mu_z*tmp853 - 4.0*tmp1164
    tmp1177 = ((0.0) if tmp1113 else (3.0*tmp1176*tmp892 - 2.0*tmp893*(3.0*mu_z*tmp853 - 6.0*tmp1164)))
    tmp1178 = ((2.0*tmp1176*tmp899) if tmp900 else (0.0))
    tmp1179 = tmp1167*tmp902
    tmp1180 = tmp1067*tmp869 + tmp1121*tmp906*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp1122*(tmp1120*(2.0*tmp1178 - 4.0/49.0*tmp1179) + (1.0/2.0)*tmp1178 + (1.0/49.0)*tmp1179) + tmp1175*tmp908 - tmp1177*tmp896*tmp908 + tmp889*(-tmp1175 + tmp1177*tmp850*tmp895)
    tmp1181 = 4096.0*tmp1172
    tmp1182 = 4096.0*tmp1173
    tmp1183 = tmp1172*tmp883
    tmp1184 = tmp1173*tmp883
    tmp1185 = tmp1181 + tmp1182 - tmp1183 - tmp1184
    tmp1186 = -tmp1169 - tmp1170
    tmp1187 = 360.0*Omega*tmp882*tmp914
    tmp1188 = Omega*tmp943
    tmp1189 = s_Omega*tmp1188
    tmp1190 = lambda_1s*tmp923
    tmp1191 = lambda_0*tmp872/tmp873**(3.0/2.0)
    tmp1192 = tmp1055*tmp1060*tmp1163*tmp924
    tmp1193 = -tmp1054*tmp1192 + tmp1058*tmp1191 + tmp1059
    tmp1194 = tmp888*tmp930
    tmp1195 = tmp1193*tmp1194
    tmp1196 = tmp926*tmp930
    tmp1197 = tmp1190*tmp1196
    tmp1198 = -tmp1065
    tmp1199 = (1.0/2.0)*tmp927/(tmp928*tmp928)
    tmp1200 = tmp1190*tmp1199
    tmp1201 = tmp794*tmp935
    tmp1202 = s_Omega*tmp1095
    tmp1203 = lambda_0*tmp926*tmp934
    tmp1204 = tmp1203*tmp794
    tmp1205 = tmp915*tmp926*tmp933
    tmp1206 = tmp1195*tmp938
    tmp1207 = lambda_1c*tmp942
    tmp1208 = tmp801*tmp940
    tmp1209 = tmp1207*tmp938
    tmp1210 = tmp1196*tmp1209
    tmp1211 = tmp1199*tmp1209
    tmp1212 = tmp1188*(s_Omega*tmp1096*tmp1205 + tmp1062*tmp1208 + tmp1085*tmp1197 + tmp1085*tmp1204 + tmp1085*tmp1210 + tmp1190*tmp1195 + tmp1193*tmp1201 + tmp1198*tmp1200 + tmp1198*tmp1211 + tmp1202*tmp940 + tmp1206*tmp1207 + tmp932*(tmp1077 + tmp1079 + tmp1080 - tmp1082 - tmp1083))
    tmp1213 = lambda_0*tmp924
    tmp1214 = tmp1105*tmp1191 + tmp1107*tmp1213 + tmp1108
    tmp1215 = tmp1190*tmp1194
    tmp1216 = -tmp1112
    tmp1217 = tmp1202*tmp1205
    tmp1218 = tmp1194*tmp938
    tmp1219 = tmp1207*tmp1218
    tmp1220 = tmp1188*(tmp1109*tmp1208 + tmp1128*tmp1197 + tmp1128*tmp1204 + tmp1128*tmp1210 + tmp1132*tmp1217 + tmp1200*tmp1216 + tmp1201*tmp1214 + tmp1211*tmp1216 + tmp1214*tmp1215 + tmp1214*tmp1219 + tmp932*(-tmp1124 + tmp1125 + tmp1126))
    tmp1221 = -tmp1138*tmp1192 + tmp1140*tmp1191 + tmp1141
    tmp1222 = tmp1076*tmp1197
    tmp1223 = -tmp1146
    tmp1224 = s_Omega*tmp941
    tmp1225 = tmp1076*tmp1204
    tmp1226 = tmp1076*tmp1210
    tmp1227 = tmp1188*(tmp1143*tmp1208 + tmp1155*tmp1222 + tmp1155*tmp1225 + tmp1155*tmp1226 + tmp1158*tmp1217 + tmp1200*tmp1223 + tmp1201*tmp1221 + tmp1211*tmp1223 + tmp1215*tmp1221 + tmp1219*tmp1221 + tmp1224*tmp940 + tmp932*(-tmp1148 + tmp1150 + tmp1154) + tmp937)
    tmp1228 = -tmp1168*tmp1191 + tmp1169*tmp1213 + tmp1170 + tmp925
    tmp1229 = -tmp1174
    tmp1230 = tmp927*tmp934
    tmp1231 = (45.0/32.0)*tmp1161*tmp927*tmp929
    tmp1232 = -tmp1231*tmp938*tmp942
    tmp1233 = lambda_1c*tmp945
    tmp1234 = tmp1196*tmp1233
    tmp1235 = tmp1199*tmp1233
    tmp1236 = mu_x*tmp935
    tmp1237 = mu_x*tmp1203
    tmp1238 = tmp1093*tmp941
    tmp1239 = tmp801*tmp946
    tmp1240 = tmp1238*tmp938
    tmp1241 = tmp1196*tmp1240
    tmp1242 = tmp1199*tmp1240
    tmp1243 = tmp1188*(tmp1062*tmp1239 + tmp1085*tmp1234 - tmp1085*tmp1237 + tmp1085*tmp1241 - tmp1091*tmp1205 - tmp1193*tmp1236 + tmp1195*tmp1233 + tmp1198*tmp1235 + tmp1198*tmp1242 + tmp1202*tmp946 + tmp1206*tmp1238 - tmp936 + tmp939*(-tmp1077 + tmp1081 + tmp1084))
    tmp1244 = tmp1194*tmp1233
    tmp1245 = tmp1205*tmp941
    tmp1246 = tmp1218*tmp1238
    tmp1247 = tmp1188*(tmp1109*tmp1239 + tmp1128*tmp1234 - tmp1128*tmp1237 + tmp1128*tmp1241 - tmp1132*tmp1245 - tmp1214*tmp1236 + tmp1214*tmp1244 + tmp1214*tmp1246 + tmp1216*tmp1235 + tmp1216*tmp1242 + tmp939*(tmp1124 - tmp1125 + tmp1127))
    tmp1248 = tmp1076*tmp1234
    tmp1249 = tmp1076*tmp1237
    tmp1250 = tmp1076*tmp1241
    tmp1251 = tmp1188*(tmp1143*tmp1239 + tmp1155*tmp1248 - tmp1155*tmp1249 + tmp1155*tmp1250 - tmp1158*tmp1245 - tmp1221*tmp1236 + tmp1221*tmp1244 + tmp1221*tmp1246 + tmp1223*tmp1235 + tmp1223*tmp1242 + tmp1224*tmp946 + tmp939*(tmp1148 + tmp1149 + tmp1151 - tmp1152 - tmp1153))
    tmp1252 = g_T*tmp948
    tmp1253 = 2.0*tmp975/tmp977
    tmp1254 = tmp961 or tmp962
    tmp1255 = tmp964*tmp965
    tmp1256 = (16384.0/243.0)*tmp1255
    tmp1257 = tmp957*tmp972
    tmp1258 = tmp1257*((0.0) if tmp1254 else (-mu_xT*tmp1256 + (1024.0/27.0)*mu_xT*tmp959*tmp963))
    tmp1259 = lambda_0T*tmp1252
    tmp1260 = tmp1259*(mu_xT*tmp1253 + tmp1258*tmp978 - tmp1258*tmp988)
    tmp1261 = tmp953 or tmp954
    tmp1262 = lambda_0T*tmp951
    tmp1263 = tmp973*((0.0) if tmp1261 else (6.0*lambda_0T*tmp951*tmp955 - 6.0*tmp1262*tmp956))
    tmp1264 = tmp1257*((0.0) if tmp1254 else (-1024.0/27.0*mu_zT*tmp1255 + (16384.0/243.0)*mu_zT*tmp966/(tmp958*tmp958*tmp958*tmp958)))
    tmp1265 = tmp968 or tmp969
    tmp1266 = tmp957*tmp967
    tmp1267 = tmp1266*((0.0) if tmp1265 else (30.0*lambda_0T*tmp951*tmp970 - 30.0*tmp1262*tmp971))
    tmp1268 = ((4.0*tmp1262*tmp979) if tmp980 else (0.0))
    tmp1269 = tmp1262*tmp982
    tmp1270 = (1.0/4.0)*tmp984/tmp985
    tmp1271 = tmp974*tmp987
    tmp1272 = tmp1259*(-tmp1253*tmp976 - tmp1263*tmp988 - tmp1264*tmp988 + tmp1267*tmp988 + tmp1271*((1.0/2.0)*tmp1268 + (6.0/49.0)*tmp1269 + tmp1270*(2.0*tmp1268 - 24.0/49.0*tmp1269)) + tmp978*(tmp1263 + tmp1264 - tmp1267))
    tmp1273 = tmp1257*((0.0) if tmp1254 else (-mu_yT*tmp1256 + (1024.0/27.0)*mu_yT*tmp959*tmp963))
    tmp1274 = tmp1259*(mu_yT*tmp1253 + tmp1273*tmp978 - tmp1273*tmp988)
    tmp1275 = mu_zT*tmp949/(tmp950*tmp950)
    tmp1276 = tmp1266*((0.0) if tmp1265 else (3.0*tmp970*(10.0*mu_zT*tmp951 - 20.0*tmp1275) - 2.0*tmp971*(15.0*mu_zT*tmp951 - 30.0*tmp1275)))
    tmp1277 = 2.0*mu_zT*tmp951 - 4.0*tmp1275
    tmp1278 = ((0.0) if tmp1261 else (3.0*tmp1277*tmp955 - 2.0*tmp956*(3.0*mu_zT*tmp951 - 6.0*tmp1275)))
    tmp1279 = ((2.0*tmp1277*tmp979) if tmp980 else (0.0))
    tmp1280 = tmp982*(6.0*mu_zT*tmp951 - 12.0*tmp1275)
    tmp1281 = g_T*tmp991
    tmp1282 = eta_e*tmp992
    tmp1283 = -tmp996
    tmp1284 = s_Omega*tmp996
    x_dot[0] = u_dot
    x_dot[1] = v_dot
    x_dot[2] = w_dot
    x_dot[3] = p_dot
    x_dot[4] = q_dot
    x_dot[5] = r_dot
    x_dot[6] = p + q*tmp740 + r*tmp742
    x_dot[7] = tmp743 - tmp744
    x_dot[8] = tmp746*tmp747 + tmp746*tmp748
    x_dot[9] = tmp759
    x_dot[10] = tmp760*v + tmp762*w + tmp764
    x_dot[11] = -tmp765 + tmp766*v + tmp767*w
    x_dot[12] = beta_0_dot
    x_dot[13] = beta_1c_dot
    x_dot[14] = beta_1s_dot
    x_dot[15] = tmp768*tmp800
    x_dot[16] = tmp768*tmp827
    x_dot[17] = tmp768*tmp834
    x_dot[18] = Omega*tmp922
    x_dot[19] = -Omega*tmp944
    x_dot[20] = -Omega*tmp947
    x_dot[21] = g_T*tmp948*tmp990
    x_dot[22] = tmp991*(-Q_R - Q_T*g_T + Q_e)
    x_dot[23] = tmp992*(-Q_e + eta_e*(tmp993*x_gov + tmp994*tmp995))
    x_dot[24] = tmp994
    x_dot[25] = tmp996*(-theta_0 + theta_0_d)
    x_dot[26] = tmp996*(-K_q_sas*q - K_theta_sas*(Theta_fb - Theta_sas) - theta_1s + theta_1s_d)
    x_dot[27] = tmp996*(s_Omega*(K_p_sas*p + K_phi_sas*(Phi_fb - Phi_sas)) - theta_1c + theta_1c_d)
    x_dot[28] = tmp996*(K_r_sas*r - theta_0T + theta_0T_d)
    A[0, 0] = d_u_dot__u
    A[0, 1] = d_u_dot__v
    A[0, 2] = d_u_dot__w
    A[0, 3] = d_u_dot__p
    A[0, 4] = d_u_dot__q
    A[0, 5] = d_u_dot__r
    A[0, 6] = d_u_dot__Phi
    A[0, 7] = d_u_dot__Theta
    A[0, 8] = d_u_dot__Psi
    A[0, 9] = 0.0
    A[0, 10] = 0.0
    A[0, 11] = d_u_dot__z_E
    A[0, 12] = d_u_dot__beta_0
    A[0, 13] = d_u_dot__beta_1c
    A[0, 14] = d_u_dot__beta_1s
    A[0, 15] = d_u_dot__beta_0_dot
    A[0, 16] = d_u_dot__beta_1c_dot
    A[0, 17] = d_u_dot__beta_1s_dot
    A[0, 18] = d_u_dot__lambda_0
    A[0, 19] = d_u_dot__lambda_1s
    A[0, 20] = d_u_dot__lambda_1c
    A[0, 21] = 0.0
    A[0, 22] = d_u_dot__Omega
    A[0, 23] = 0.0
    A[0, 24] = 0.0
    A[0, 25] = d_u_dot__theta_0
    A[0, 26] = d_u_dot__theta_1s
    A[0, 27] = d_u_dot__theta_1c
    A[0, 28] = 0.0
    A[1, 0] = d_v_dot__u
    A[1, 1] = d_v_dot__v
    A[1, 2] = d_v_dot__w
    A[1, 3] = d_v_dot__p
    A[1, 4] = d_v_dot__q
    A[1, 5] = d_v_dot__r
    A[1, 6] = d_v_dot__Phi
    A[1, 7] = d_v_dot__Theta
    A[1, 8] = d_v_dot__Psi
    A[1, 9] = 0.0
    A[1, 10] = 0.0
    A[1, 11] = d_v_dot__z_E
    A[1, 12] = d_v_dot__beta_0
    A[1, 13] = d_v_dot__beta_1c
    A[1, 14] = d_v_dot__beta_1s
    A[1, 15] = d_v_dot__beta_0_dot
    A[1, 16] = d_v_dot__beta_1c_dot
    A[1, 17] = d_v_dot__beta_1s_dot
    A[1, 18] = d_v_dot__lambda_0
    A[1, 19] = d_v_dot__lambda_1s
    A[1, 20] = d_v_dot__lambda_1c
    A[1, 21] = d_v_dot__lambda_0T
    A[1, 22] = d_v_dot__Omega
    A[1, 23] = 0.0
    A[1, 24] = 0.0
    A[1, 25] = d_v_dot__theta_0
    A[1, 26] = d_v_dot__theta_1s
    A[1, 27] = d_v_dot__theta_1c
    A[1, 28] = d_v_dot__theta_0T
    A[2, 0] = d_w_dot__u
    A[2, 1] = d_w_dot__v
    A[2, 2] = d_w_dot__w
    A[2, 3] = d_w_dot__p
    A[2, 4] = d_w_dot__q
    A[2, 5] = d_w_dot__r
    A[2, 6] = d_w_dot__Phi
    A[2, 7] = d_w_dot__Theta
    A[2, 8] = d_w_dot__Psi
    A[2, 9] = 0.0
    A[2, 10] = 0.0
    A[2, 11] = d_w_dot__z_E
    A[2, 12] = d_w_dot__beta_0
    A[2, 13] = d_w_dot__beta_1c
    A[2, 14] = d_w_dot__beta_1s
    A[2, 15] = d_w_dot__beta_0_dot
    A[2, 16] = d_w_dot__beta_1c_dot
    A[2, 17] = d_w_dot__beta_1s_dot
    A[2, 18] = d_w_dot__lambda_0
    A[2, 19] = d_w_dot__lambda_1s
    A[2, 20] = d_w_dot__lambda_1c
    A[2, 21] = 0.0
    A[2, 22] = d_w_dot__Omega
    A[2, 23] = 0.0
    A[2, 24] = 0.0
    A[2, 25] = d_w_dot__theta_0
    A[2, 26] = d_w_dot__theta_1s
    A[2, 27] = d_w_dot__theta_1c
    A[2, 28] = 0.0
    A[3, 0] = d_p_dot__u
    A[3, 1] = d_p_dot__v
    A[3, 2] = d_p_dot__w
    A[3, 3] = d_p_dot__p
    A[3, 4] = d_p_dot__q
    A[3, 5] = d_p_dot__r
    A[3, 6] = d_p_dot__Phi
    A[3, 7] = d_p_dot__Theta
    A[3, 8] = d_p_dot__Psi
    A[3, 9] = 0.0
    A[3, 10] = 0.0
    A[3, 11] = d_p_dot__z_E
    A[3, 12] = d_p_dot__beta_0
    A[3, 13] = d_p_dot__beta_1c
    A[3, 14] = d_p_dot__beta_1s
    A[3, 15] = d_p_dot__beta_0_dot
    A[3, 16] = d_p_dot__beta_1c_dot
    A[3, 17] = d_p_dot__beta_1s_dot
    A[3, 18] = d_p_dot__lambda_0
    A[3, 19] = d_p_dot__lambda_1s
    A[3, 20] = d_p_dot__lambda_1c
    A[3, 21] = d_p_dot__lambda_0T
    A[3, 22] = d_p_dot__Omega
    A[3, 23] = d_p_dot__Q_e
    A[3, 24] = 0.0
    A[3, 25] = d_p_dot__theta_0
    A[3, 26] = d_p_dot__theta_1s
    A[3, 27] = d_p_dot__theta_1c
    A[3, 28] = d_p_dot__theta_0T
    A[4, 0] = d_q_dot__u
    A[4, 1] = d_q_dot__v
    A[4, 2] = d_q_dot__w
    A[4, 3] = d_q_dot__p
    A[4, 4] = d_q_dot__q
    A[4, 5] = d_q_dot__r
    A[4, 6] = d_q_dot__Phi
    A[4, 7] = d_q_dot__Theta
    A[4, 8] = d_q_dot__Psi
    A[4, 9] = 0.0
    A[4, 10] = 0.0
    A[4, 11] = d_q_dot__z_E
    A[4, 12] = d_q_dot__beta_0
    A[4, 13] = d_q_dot__beta_1c
    A[4, 14] = d_q_dot__beta_1s
    A[4, 15] = d_q_dot__beta_0_dot
    A[4, 16] = d_q_dot__beta_1c_dot
    A[4, 17] = d_q_dot__beta_1s_dot
    A[4, 18] = d_q_dot__lambda_0
    A[4, 19] = d_q_dot__lambda_1s
    A[4, 20] = d_q_dot__lambda_1c
    A[4, 21] = 0.0
    A[4, 22] = d_q_dot__Omega
    A[4, 23] = 0.0
    A[4, 24] = 0.0
    A[4, 25] = d_q_dot__theta_0
    A[4, 26] = d_q_dot__theta_1s
    A[4, 27] = d_q_dot__theta_1c
    A[4, 28] = 0.0
    A[5, 0] = d_r_dot__u
    A[5, 1] = d_r_dot__v
    A[5, 2] = d_r_dot__w
    A[5, 3] = d_r_dot__p
    A[5, 4] = d_r_dot__q
    A[5, 5] = d_r_dot__r
    A[5, 6] = d_r_dot__Phi
    A[5, 7] = d_r_dot__Theta
    A[5, 8] = d_r_dot__Psi
    A[5, 9] = 0.0
    A[5, 10] = 0.0
    A[5, 11] = d_r_dot__z_E
    A[5, 12] = d_r_dot__beta_0
    A[5, 13] = d_r_dot__beta_1c
    A[5, 14] = d_r_dot__beta_1s
    A[5, 15] = d_r_dot__beta_0_dot
    A[5, 16] = d_r_dot__beta_1c_dot
    A[5, 17] = d_r_dot__beta_1s_dot
    A[5, 18] = d_r_dot__lambda_0
    A[5, 19] = d_r_dot__lambda_1s
    A[5, 20] = d_r_dot__lambda_1c
    A[5, 21] = d_r_dot__lambda_0T
    A[5, 22] = d_r_dot__Omega
    A[5, 23] = d_r_dot__Q_e
    A[5, 24] = 0.0
    A[5, 25] = d_r_dot__theta_0
    A[5, 26] = d_r_dot__theta_1s
    A[5, 27] = d_r_dot__theta_1c
    A[5, 28] = d_r_dot__theta_0T
    A[6, 0] = 0.0
    A[6, 1] = 0.0
    A[6, 2] = 0.0
    A[6, 3] = 1.0
    A[6, 4] = tmp740
    A[6, 5] = tmp742
    A[6, 6] = tmp739*tmp743 - tmp739*tmp744
    A[6, 7] = tmp747*tmp997 + tmp748*tmp997
    A[6, 8] = 0.0
    A[6, 9] = 0.0
    A[6, 10] = 0.0
    A[6, 11] = 0.0
    A[6, 12] = 0.0
    A[6, 13] = 0.0
    A[6, 14] = 0.0
    A[6, 15] = 0.0
    A[6, 16] = 0.0
    A[6, 17] = 0.0
    A[6, 18] = 0.0
    A[6, 19] = 0.0
    A[6, 20] = 0.0
    A[6, 21] = 0.0
    A[6, 22] = 0.0
    A[6, 23] = 0.0
    A[6, 24] = 0.0
    A[6, 25] = 0.0
    A[6, 26] = 0.0
    A[6, 27] = 0.0
    A[6, 28] = 0.0
    A[7, 0] = 0.0
    A[7, 1] = 0.0
    A[7, 2] = 0.0
    A[7, 3] = 0.0
    A[7, 4] = tmp741
    A[7, 5] = -tmp738
    A[7, 6] = -tmp747 - tmp748
    A[7, 7] = 0.0
    A[7, 8] = 0.0
    A[7, 9] = 0.0
    A[7, 10] = 0.0
    A[7, 11] = 0.0
    A[7, 12] = 0.0
    A[7, 13] = 0.0
    A[7, 14] = 0.0
    A[7, 15] = 0.0
    A[7, 16] = 0.0
    A[7, 17] = 0.0
    A[7, 18] = 0.0
    A[7, 19] = 0.0
    A[7, 20] = 0.0
    A[7, 21] = 0.0
    A[7, 22] = 0.0
    A[7, 23] = 0.0
    A[7, 24] = 0.0
    A[7, 25] = 0.0
    A[7, 26] = 0.0
    A[7, 27] = 0.0
    A[7, 28] = 0.0
    A[8, 0] = 0.0
    A[8, 1] = 0.0
    A[8, 2] = 0.0
    A[8, 3] = 0.0
    A[8, 4] = tmp738*tmp746
    A[8, 5] = tmp741*tmp746
    A[8, 6] = tmp743*tmp746 - tmp744*tmp746
    A[8, 7] = tmp747*tmp998 + tmp748*tmp998
    A[8, 8] = 0.0
    A[8, 9] = 0.0
    A[8, 10] = 0.0
    A[8, 11] = 0.0
    A[8, 12] = 0.0
    A[8, 13] = 0.0
    A[8, 14] = 0.0
    A[8, 15] = 0.0
    A[8, 16] = 0.0
    A[8, 17] = 0.0
    A[8, 18] = 0.0
    A[8, 19] = 0.0
    A[8, 20] = 0.0
    A[8, 21] = 0.0
    A[8, 22] = 0.0
    A[8, 23] = 0.0
    A[8, 24] = 0.0
    A[8, 25] = 0.0
    A[8, 26] = 0.0
    A[8, 27] = 0.0
    A[8, 28] = 0.0
    A[9, 0] = tmp758
    A[9, 1] = tmp754
    A[9, 2] = tmp757
    A[9, 3] = 0.0
    A[9, 4] = 0.0
    A[9, 5] = 0.0
    A[9, 6] = -tmp754*w + tmp757*v
    A[9, 7] = tmp1000*tmp756 - tmp752*tmp765 + tmp753*tmp999
    A[9, 8] = tmp1001*v + tmp761*w - tmp764
    A[9, 9] = 0.0
    A[9, 10] = 0.0
    A[9, 11] = 0.0
    A[9, 12] = 0.0
    A[9, 13] = 0.0
    A[9, 14] = 0.0
    A[9, 15] = 0.0
    A[9, 16] = 0.0
    A[9, 17] = 0.0
    A[9, 18] = 0.0
    A[9, 19] = 0.0
    A[9, 20] = 0.0
    A[9, 21] = 0.0
    A[9, 22] = 0.0
    A[9, 23] = 0.0
    A[9, 24] = 0.0
    A[9, 25] = 0.0
    A[9, 26] = 0.0
    A[9, 27] = 0.0
    A[9, 28] = 0.0
    A[10, 0] = tmp763
    A[10, 1] = tmp760
    A[10, 2] = tmp762
    A[10, 3] = 0.0
    A[10, 4] = 0.0
    A[10, 5] = 0.0
    A[10, 6] = tmp1001*w + tmp762*v
    A[10, 7] = tmp1000*tmp750 - tmp749*tmp765 + tmp755*tmp999
    A[10, 8] = tmp759
    A[10, 9] = 0.0
    A[10, 10] = 0.0
    A[10, 11] = 0.0
    A[10, 12] = 0.0
    A[10, 13] = 0.0
    A[10, 14] = 0.0
    A[10, 15] = 0.0
    A[10, 16] = 0.0
    A[10, 17] = 0.0
    A[10, 18] = 0.0
    A[10, 19] = 0.0
    A[10, 20] = 0.0
    A[10, 21] = 0.0
    A[10, 22] = 0.0
    A[10, 23] = 0.0
    A[10, 24] = 0.0
    A[10, 25] = 0.0
    A[10, 26] = 0.0
    A[10, 27] = 0.0
    A[10, 28] = 0.0
    A[11, 0] = -tmp751
    A[11, 1] = tmp766
    A[11, 2] = tmp767
    A[11, 3] = 0.0
    A[11, 4] = 0.0
    A[11, 5] = 0.0
    A[11, 6] = -tmp766*w + tmp767*v
    A[11, 7] = -tmp738*tmp751*v - tmp741*tmp751*w - tmp745*u
    A[11, 8] = 0.0
    A[11, 9] = 0.0
    A[11, 10] = 0.0
    A[11, 11] = 0.0
    A[11, 12] = 0.0
    A[11, 13] = 0.0
    A[11, 14] = 0.0
    A[11, 15] = 0.0
    A[11, 16] = 0.0
    A[11, 17] = 0.0
    A[11, 18] = 0.0
    A[11, 19] = 0.0
    A[11, 20] = 0.0
    A[11, 21] = 0.0
    A[11, 22] = 0.0
    A[11, 23] = 0.0
    A[11, 24] = 0.0
    A[11, 25] = 0.0
    A[11, 26] = 0.0
    A[11, 27] = 0.0
    A[11, 28] = 0.0
    A[12, 0] = 0.0
    A[12, 1] = 0.0
    A[12, 2] = 0.0
    A[12, 3] = 0.0
    A[12, 4] = 0.0
    A[12, 5] = 0.0
    A[12, 6] = 0.0
    A[12, 7] = 0.0
    A[12, 8] = 0.0
    A[12, 9] = 0.0
    A[12, 10] = 0.0
    A[12, 11] = 0.0
    A[12, 12] = 0.0
    A[12, 13] = 0.0
    A[12, 14] = 0.0
    A[12, 15] = 1.0
    A[12, 16] = 0.0
    A[12, 17] = 0.0
    A[12, 18] = 0.0
    A[12, 19] = 0.0
    A[12, 20] = 0.0
    A[12, 21] = 0.0
    A[12, 22] = 0.0
    A[12, 23] = 0.0
    A[12, 24] = 0.0
    A[12, 25] = 0.0
    A[12, 26] = 0.0
    A[12, 27] = 0.0
    A[12, 28] = 0.0
    A[13, 0] = 0.0
    A[13, 1] = 0.0
    A[13, 2] = 0.0
    A[13, 3] = 0.0
    A[13, 4] = 0.0
    A[13, 5] = 0.0
    A[13, 6] = 0.0
    A[13, 7] = 0.0
    A[13, 8] = 0.0
    A[13, 9] = 0.0
    A[13, 10] = 0.0
    A[13, 11] = 0.0
    A[13, 12] = 0.0
    A[13, 13] = 0.0
    A[13, 14] = 0.0
    A[13, 15] = 0.0
    A[13, 16] = 1.0
    A[13, 17] = 0.0
    A[13, 18] = 0.0
    A[13, 19] = 0.0
    A[13, 20] = 0.0
    A[13, 21] = 0.0
    A[13, 22] = 0.0
    A[13, 23] = 0.0
    A[13, 24] = 0.0
    A[13, 25] = 0.0
    A[13, 26] = 0.0
    A[13, 27] = 0.0
    A[13, 28] = 0.0
    A[14, 0] = 0.0
    A[14, 1] = 0.0
    A[14, 2] = 0.0
    A[14, 3] = 0.0
    A[14, 4] = 0.0
    A[14, 5] = 0.0
    A[14, 6] = 0.0
    A[14, 7] = 0.0
    A[14, 8] = 0.0
    A[14, 9] = 0.0
    A[14, 10] = 0.0
    A[14, 11] = 0.0
    A[14, 12] = 0.0
    A[14, 13] = 0.0
    A[14, 14] = 0.0
    A[14, 15] = 0.0
    A[14, 16] = 0.0
    A[14, 17] = 1.0
    A[14, 18] = 0.0
    A[14, 19] = 0.0
    A[14, 20] = 0.0
    A[14, 21] = 0.0
    A[14, 22] = 0.0
    A[14, 23] = 0.0
    A[14, 24] = 0.0
    A[14, 25] = 0.0
    A[14, 26] = 0.0
    A[14, 27] = 0.0
    A[14, 28] = 0.0
    A[15, 0] = d_mu_x__u*tmp1004 + d_mu_z__u*tmp1005
    A[15, 1] = d_mu_y__v*tmp1007
    A[15, 2] = d_mu_x__w*tmp1004 + d_mu_z__w*tmp1005
    A[15, 3] = d_mu_y__p*tmp1007 + d_p_bar_h__p*tmp1009
    A[15, 4] = d_mu_x__q*tmp1004 + d_mu_z__q*tmp1005 + d_q_bar_h__q*tmp1011
    A[15, 5] = d_mu_y__r*tmp1007 + d_p_bar_h__r*tmp1009
    A[15, 6] = d_mu_x__Phi*tmp1004 + d_mu_y__Phi*tmp1007 + d_mu_z__Phi*tmp1005
    A[15, 7] = d_mu_x__Theta*tmp1004 + d_mu_y__Theta*tmp1007 + d_mu_z__Theta*tmp1005
    A[15, 8] = d_mu_x__Psi*tmp1004 + d_mu_y__Psi*tmp1007 + d_mu_z__Psi*tmp1005
    A[15, 9] = 0.0
    A[15, 10] = 0.0
    A[15, 11] = tmp1016*(-beta_0_p*tmp777 - beta_1c_p*tmp1014 - beta_1s_p*tmp1013 - lambda_1c*tmp1014 - lambda_1s*tmp1013 + mu_x*tmp787 + q_bar_h*tmp1014 + theta_1c*tmp1015 + tmp1012*tmp789 + tmp1012*tmp790 + tmp1012 + tmp1013*tmp798 - tmp776 + tmp779 + tmp782 + tmp792 + tmp793)
    A[15, 12] = -tmp768*tmp772
    A[15, 13] = 0.0
    A[15, 14] = 0.0
    A[15, 15] = -d_beta_0_p__beta_0_dot*tmp1017
    A[15, 16] = -d_beta_1c_p__beta_1c_dot*tmp1011
    A[15, 17] = -d_beta_1s_p__beta_1s_dot*tmp1019
    A[15, 18] = -tmp1005
    A[15, 19] = -tmp1019
    A[15, 20] = -tmp1011
    A[15, 21] = 0.0
    A[15, 22] = beta_0*tmp1021 - d_beta_0_p__Omega*tmp1017 - d_beta_1c_p__Omega*tmp1011 - d_beta_1s_p__Omega*tmp1019 + d_mu_x__Omega*tmp1004 + d_mu_y__Omega*tmp1007 + d_mu_z__Omega*tmp1005 + d_p_bar_h__Omega*tmp1009 + d_q_bar_h__Omega*tmp1011 + tmp1020*tmp800
    A[15, 23] = 0.0
    A[15, 24] = 0.0
    A[15, 25] = tmp768*(tmp778*tmp789 + tmp778*tmp790 + tmp778)
    A[15, 26] = tmp1022
    A[15, 27] = tmp1023
    A[15, 28] = 0.0
    A[16, 0] = d_mu_x__u*tmp1027 + d_mu_z__u*tmp1028 + d_q_bar_h_p__u*tmp768
    A[16, 1] = d_mu_y__v*tmp1031 + d_q_bar_h_p__v*tmp768
    A[16, 2] = d_mu_x__w*tmp1027 + d_mu_z__w*tmp1028 + d_q_bar_h_p__w*tmp768
    A[16, 3] = d_mu_y__p*tmp1031 + d_p_bar_h__p*tmp1032 + d_q_bar_h_p__p*tmp768
    A[16, 4] = d_mu_x__q*tmp1027 + d_mu_z__q*tmp1028 + d_q_bar_h__q*tmp1017 + d_q_bar_h_p__q*tmp768
    A[16, 5] = d_mu_y__r*tmp1031 + d_p_bar_h__r*tmp1032 + d_q_bar_h_p__r*tmp768
    A[16, 6] = d_mu_x__Phi*tmp1027 + d_mu_y__Phi*tmp1031 + d_mu_z__Phi*tmp1028 + d_q_bar_h_p__Phi*tmp768
    A[16, 7] = d_mu_x__Theta*tmp1027 + d_mu_y__Theta*tmp1031 + d_mu_z__Theta*tmp1028 + d_q_bar_h_p__Theta*tmp768
    A[16, 8] = d_mu_x__Psi*tmp1027 + d_mu_y__Psi*tmp1031 + d_mu_z__Psi*tmp1028 + d_q_bar_h_p__Psi*tmp768
    A[16, 9] = 0.0
    A[16, 10] = 0.0
    A[16, 11] = d_q_bar_h_p__z_E*tmp768 + tmp1016*(-beta_0*tmp1034 - beta_0_p*tmp1015 - beta_1c*tmp1037 - beta_1c_p*tmp777 - beta_1s*(tmp777 - tmp805 + tmp807) - lambda_0*tmp1036 - lambda_1c*tmp777 + mu_z*tmp1036 + q_bar_h*tmp777 + theta_1c*tmp807 + tmp1033 + tmp1035*tmp821 + tmp1038*tmp801 + tmp794*tmp824 + tmp816)
    A[16, 12] = d_q_bar_h_p__beta_0*tmp768 - tmp1022
    A[16, 13] = d_q_bar_h_p__beta_1c*tmp768 - tmp768*tmp803
    A[16, 14] = d_q_bar_h_p__beta_1s*tmp768 - tmp768*tmp810
    A[16, 15] = -d_beta_0_p__beta_0_dot*tmp1023 + d_q_bar_h_p__beta_0_dot*tmp768
    A[16, 16] = -d_beta_1c_p__beta_1c_dot*tmp1017 + d_q_bar_h_p__beta_1c_dot*tmp768
    A[16, 17] = -d_beta_1s_p__beta_1s_dot*tmp1039 + d_q_bar_h_p__beta_1s_dot*tmp768
    A[16, 18] = d_q_bar_h_p__lambda_0*tmp768 - tmp1028
    A[16, 19] = d_q_bar_h_p__lambda_1s*tmp768
    A[16, 20] = d_q_bar_h_p__lambda_1c*tmp768 + tmp1040
    A[16, 21] = 0.0
    A[16, 22] = beta_1c*tmp1021 - d_beta_0_p__Omega*tmp1023 - d_beta_1c_p__Omega*tmp1017 - d_beta_1s_p__Omega*tmp1039 + d_mu_x__Omega*tmp1027 + d_mu_y__Omega*tmp1031 + d_mu_z__Omega*tmp1028 + d_p_bar_h__Omega*tmp1032 + d_q_bar_h__Omega*tmp1017 + d_q_bar_h_p__Omega*tmp768 + tmp1020*tmp827
    A[16, 23] = 0.0
    A[16, 24] = 0.0
    A[16, 25] = d_q_bar_h_p__theta_0*tmp768 + tmp1010*tmp1041
    A[16, 26] = d_q_bar_h_p__theta_1s*tmp768 + tmp1042
    A[16, 27] = d_q_bar_h_p__theta_1c*tmp768 + tmp768*(rho*tmp815 + tmp809)
    A[16, 28] = 0.0
    A[17, 0] = d_mu_x__u*tmp1043 + d_mu_z__u*tmp1044 + d_p_bar_h_p__u*tmp1008
    A[17, 1] = d_mu_y__v*tmp1045 + d_p_bar_h_p__v*tmp1008
    A[17, 2] = d_mu_x__w*tmp1043 + d_mu_z__w*tmp1044 + d_p_bar_h_p__w*tmp1008
    A[17, 3] = d_mu_y__p*tmp1045 + d_p_bar_h__p*tmp1046 + d_p_bar_h_p__p*tmp1008
    A[17, 4] = d_mu_x__q*tmp1043 + d_mu_z__q*tmp1044 + d_p_bar_h_p__q*tmp1008 - d_q_bar_h__q*tmp1039
    A[17, 5] = d_mu_y__r*tmp1045 + d_p_bar_h__r*tmp1046 + d_p_bar_h_p__r*tmp1008
    A[17, 6] = d_mu_x__Phi*tmp1043 + d_mu_y__Phi*tmp1045 + d_mu_z__Phi*tmp1044 + d_p_bar_h_p__Phi*tmp1008
    A[17, 7] = d_mu_x__Theta*tmp1043 + d_mu_y__Theta*tmp1045 + d_mu_z__Theta*tmp1044 + d_p_bar_h_p__Theta*tmp1008
    A[17, 8] = d_mu_x__Psi*tmp1043 + d_mu_y__Psi*tmp1045 + d_mu_z__Psi*tmp1044 + d_p_bar_h_p__Psi*tmp1008
    A[17, 9] = 0.0
    A[17, 10] = 0.0
    A[17, 11] = d_p_bar_h_p__z_E*tmp1008 + tmp1016*(beta_0*tmp1015 - beta_0_p*tmp1034 - beta_1c*((1.0/16.0)*a_0*c*tmp769*tmp773*tmp789 - tmp777 - tmp805) + beta_1s*tmp1037 - beta_1s_p*tmp777 - lambda_0*tmp1048 - lambda_1s*tmp777 + mu_x*tmp824 + mu_z*tmp1048 + theta_1s*tmp805 + tmp1033*tmp801 + tmp1038 + tmp1047*tmp821 + tmp777*tmp798 + tmp832)
    A[17, 12] = d_p_bar_h_p__beta_0*tmp1008 + tmp1023
    A[17, 13] = d_p_bar_h_p__beta_1c*tmp1008 + tmp768*tmp829
    A[17, 14] = d_p_bar_h_p__beta_1s*tmp1008 - tmp768*tmp830
    A[17, 15] = -d_beta_0_p__beta_0_dot*tmp1022 + d_p_bar_h_p__beta_0_dot*tmp1008
    A[17, 16] = d_beta_1c_p__beta_1c_dot*tmp1039 + d_p_bar_h_p__beta_1c_dot*tmp1008
    A[17, 17] = -d_beta_1s_p__beta_1s_dot*tmp1017 + d_p_bar_h_p__beta_1s_dot*tmp1008
    A[17, 18] = d_p_bar_h_p__lambda_0*tmp1008 - tmp1044
    A[17, 19] = d_p_bar_h_p__lambda_1s*tmp1008 + tmp1040
    A[17, 20] = d_p_bar_h_p__lambda_1c*tmp1008
    A[17, 21] = d_p_bar_h_p__lambda_0T*tmp1008
    A[17, 22] = beta_1s*tmp1021 - d_beta_0_p__Omega*tmp1022 + d_beta_1c_p__Omega*tmp1039 - d_beta_1s_p__Omega*tmp1017 + d_mu_x__Omega*tmp1043 + d_mu_y__Omega*tmp1045 + d_mu_z__Omega*tmp1044 + d_p_bar_h__Omega*tmp1046 + d_p_bar_h_p__Omega*tmp1008 - d_q_bar_h__Omega*tmp1039 + tmp1020*tmp834
    A[17, 23] = d_p_bar_h_p__Q_e*tmp1008
    A[17, 24] = 0.0
    A[17, 25] = d_p_bar_h_p__theta_0*tmp1008 + tmp1018*tmp1041
    A[17, 26] = d_p_bar_h_p__theta_1s*tmp1008 + tmp768*(rho*tmp831 + tmp828)
    A[17, 27] = d_p_bar_h_p__theta_1c*tmp1008 + tmp1042
    A[17, 28] = d_p_bar_h_p__theta_0T*tmp1008
    A[18, 0] = d_C_T__u*tmp1049 + d_mu_x__u*tmp1098 + d_mu_z__u*tmp1137
    A[18, 1] = d_C_T__v*tmp1049 + d_mu_y__v*tmp1160
    A[18, 2] = d_C_T__w*tmp1049 + d_mu_x__w*tmp1098 + d_mu_z__w*tmp1137
    A[18, 3] = d_C_T__p*tmp1049 + d_mu_y__p*tmp1160
    A[18, 4] = d_C_T__q*tmp1049 + d_mu_x__q*tmp1098 + d_mu_z__q*tmp1137
    A[18, 5] = d_C_T__r*tmp1049 + d_mu_y__r*tmp1160
    A[18, 6] = d_C_T__Phi*tmp1049 - d_R_over_h__Phi*tmp1162 + d_mu_x__Phi*tmp1098 + d_mu_y__Phi*tmp1160 + d_mu_z__Phi*tmp1137
    A[18, 7] = d_C_T__Theta*tmp1049 - d_R_over_h__Theta*tmp1162 + d_mu_x__Theta*tmp1098 + d_mu_y__Theta*tmp1160 + d_mu_z__Theta*tmp1137
    A[18, 8] = d_C_T__Psi*tmp1049 + d_mu_x__Psi*tmp1098 + d_mu_y__Psi*tmp1160 + d_mu_z__Psi*tmp1137
    A[18, 9] = 0.0
    A[18, 10] = 0.0
    A[18, 11] = -d_R_over_h__z_E*tmp1162
    A[18, 12] = 0.0
    A[18, 13] = 0.0
    A[18, 14] = 0.0
    A[18, 15] = d_C_T__beta_0_dot*tmp1049
    A[18, 16] = d_C_T__beta_1c_dot*tmp1049
    A[18, 17] = d_C_T__beta_1s_dot*tmp1049
    A[18, 18] = d_C_T__lambda_0*tmp1049 + tmp948*(-2.0*C_T*lambda_0*tmp839 + tmp1066*tmp1174 + tmp1073*tmp1180 + tmp1074*tmp1163 - tmp1130*tmp1180 - tmp1133*tmp1186 + tmp1134*tmp1180 + tmp1136*tmp1186 + tmp1156*tmp1185 - tmp1157*tmp1185 + tmp1159*tmp1185 + tmp912)
    A[18, 19] = d_C_T__lambda_1s*tmp1049 + tmp1187*tmp794
    A[18, 20] = d_C_T__lambda_1c*tmp1049 - mu_x*tmp1187
    A[18, 21] = 0.0
    A[18, 22] = d_C_T__Omega*tmp1049 + d_mu_x__Omega*tmp1098 + d_mu_y__Omega*tmp1160 + d_mu_z__Omega*tmp1137 + tmp922
    A[18, 23] = 0.0
    A[18, 24] = 0.0
    A[18, 25] = d_C_T__theta_0*tmp1049
    A[18, 26] = d_C_T__theta_1s*tmp1049
    A[18, 27] = d_C_T__theta_1c*tmp1049
    A[18, 28] = 0.0
    A[19, 0] = -d_C_L_aero__u*tmp1189 - d_mu_x__u*tmp1212 - d_mu_z__u*tmp1220
    A[19, 1] = -d_C_L_aero__v*tmp1189 - d_mu_y__v*tmp1227
    A[19, 2] = -d_C_L_aero__w*tmp1189 - d_mu_x__w*tmp1212 - d_mu_z__w*tmp1220
    A[19, 3] = -d_C_L_aero__p*tmp1189 - d_mu_y__p*tmp1227
    A[19, 4] = -d_C_L_aero__q*tmp1189 - d_mu_x__q*tmp1212 - d_mu_z__q*tmp1220
    A[19, 5] = -d_C_L_aero__r*tmp1189 - d_mu_y__r*tmp1227
    A[19, 6] = -d_C_L_aero__Phi*tmp1189 - d_mu_x__Phi*tmp1212 - d_mu_y__Phi*tmp1227 - d_mu_z__Phi*tmp1220
    A[19, 7] = -d_C_L_aero__Theta*tmp1189 - d_mu_x__Theta*tmp1212 - d_mu_y__Theta*tmp1227 - d_mu_z__Theta*tmp1220
    A[19, 8] = -d_C_L_aero__Psi*tmp1189 - d_mu_x__Psi*tmp1212 - d_mu_y__Psi*tmp1227 - d_mu_z__Psi*tmp1220
    A[19, 9] = 0.0
    A[19, 10] = 0.0
    A[19, 11] = 0.0
    A[19, 12] = -d_C_L_aero__beta_0*tmp1189
    A[19, 13] = -d_C_L_aero__beta_1c*tmp1189
    A[19, 14] = -d_C_L_aero__beta_1s*tmp1189
    A[19, 15] = -d_C_L_aero__beta_0_dot*tmp1189
    A[19, 16] = 0.0
    A[19, 17] = -d_C_L_aero__beta_1s_dot*tmp1189
    A[19, 18] = -d_C_L_aero__lambda_0*tmp1189 - tmp1188*(tmp1171*tmp1208 + tmp1185*tmp1222 + tmp1185*tmp1225 + tmp1185*tmp1226 + tmp1186*tmp1217 + tmp1200*tmp1229 + tmp1201*tmp1228 + tmp1211*tmp1229 + tmp1215*tmp1228 + tmp1219*tmp1228 + tmp1230*tmp794 + tmp932*(-tmp1181 + tmp1182 + tmp1183))
    A[19, 19] = -d_C_L_aero__lambda_1s*tmp1189 - tmp1231*tmp923
    A[19, 20] = tmp1232
    A[19, 21] = 0.0
    A[19, 22] = -d_C_L_aero__Omega*tmp1189 - d_mu_x__Omega*tmp1212 - d_mu_y__Omega*tmp1227 - d_mu_z__Omega*tmp1220 - tmp944
    A[19, 23] = 0.0
    A[19, 24] = 0.0
    A[19, 25] = -d_C_L_aero__theta_0*tmp1189
    A[19, 26] = -d_C_L_aero__theta_1s*tmp1189
    A[19, 27] = -d_C_L_aero__theta_1c*tmp1189
    A[19, 28] = 0.0
    A[20, 0] = -d_C_M_aero__u*tmp1188 - d_mu_x__u*tmp1243 - d_mu_z__u*tmp1247
    A[20, 1] = -d_C_M_aero__v*tmp1188 - d_mu_y__v*tmp1251
    A[20, 2] = -d_C_M_aero__w*tmp1188 - d_mu_x__w*tmp1243 - d_mu_z__w*tmp1247
    A[20, 3] = -d_C_M_aero__p*tmp1188 - d_mu_y__p*tmp1251
    A[20, 4] = -d_C_M_aero__q*tmp1188 - d_mu_x__q*tmp1243 - d_mu_z__q*tmp1247
    A[20, 5] = -d_C_M_aero__r*tmp1188 - d_mu_y__r*tmp1251
    A[20, 6] = -d_C_M_aero__Phi*tmp1188 - d_mu_x__Phi*tmp1243 - d_mu_y__Phi*tmp1251 - d_mu_z__Phi*tmp1247
    A[20, 7] = -d_C_M_aero__Theta*tmp1188 - d_mu_x__Theta*tmp1243 - d_mu_y__Theta*tmp1251 - d_mu_z__Theta*tmp1247
    A[20, 8] = -d_C_M_aero__Psi*tmp1188 - d_mu_x__Psi*tmp1243 - d_mu_y__Psi*tmp1251 - d_mu_z__Psi*tmp1247
    A[20, 9] = 0.0
    A[20, 10] = 0.0
    A[20, 11] = 0.0
    A[20, 12] = -d_C_M_aero__beta_0*tmp1188
    A[20, 13] = -d_C_M_aero__beta_1c*tmp1188
    A[20, 14] = -d_C_M_aero__beta_1s*tmp1188
    A[20, 15] = -d_C_M_aero__beta_0_dot*tmp1188
    A[20, 16] = -d_C_M_aero__beta_1c_dot*tmp1188
    A[20, 17] = 0.0
    A[20, 18] = -d_C_M_aero__lambda_0*tmp1188 - tmp1188*(-mu_x*tmp1230 + tmp1171*tmp1239 + tmp1185*tmp1248 - tmp1185*tmp1249 + tmp1185*tmp1250 - tmp1186*tmp1245 - tmp1228*tmp1236 + tmp1228*tmp1244 + tmp1228*tmp1246 + tmp1229*tmp1235 + tmp1229*tmp1242 + tmp939*(tmp1181 - tmp1182 + tmp1184))
    A[20, 19] = tmp1232
    A[20, 20] = -d_C_M_aero__lambda_1c*tmp1188 - tmp1231*tmp945
    A[20, 21] = 0.0
    A[20, 22] = -d_C_M_aero__Omega*tmp1188 - d_mu_x__Omega*tmp1243 - d_mu_y__Omega*tmp1251 - d_mu_z__Omega*tmp1247 - tmp947
    A[20, 23] = 0.0
    A[20, 24] = 0.0
    A[20, 25] = -d_C_M_aero__theta_0*tmp1188
    A[20, 26] = -d_C_M_aero__theta_1s*tmp1188
    A[20, 27] = -d_C_M_aero__theta_1c*tmp1188
    A[20, 28] = 0.0
    A[21, 0] = d_C_TT__u*tmp1252 - d_mu_xT__u*tmp1260
    A[21, 1] = d_C_TT__v*tmp1252 - d_mu_zT__v*tmp1272
    A[21, 2] = d_C_TT__w*tmp1252 - d_mu_yT__w*tmp1274
    A[21, 3] = d_C_TT__p*tmp1252 - d_mu_zT__p*tmp1272
    A[21, 4] = (3.0/8.0)*math.pi*Omega*d_C_TT__q*g_T - d_mu_xT__q*tmp1260 - d_mu_yT__q*tmp1274
    A[21, 5] = d_C_TT__r*tmp1252 - d_mu_zT__r*tmp1272
    A[21, 6] = (3.0/8.0)*math.pi*Omega*d_C_TT__Phi*g_T - d_mu_yT__Phi*tmp1274 - d_mu_zT__Phi*tmp1272
    A[21, 7] = (3.0/8.0)*math.pi*Omega*d_C_TT__Theta*g_T - d_mu_xT__Theta*tmp1260 - d_mu_yT__Theta*tmp1274 - d_mu_zT__Theta*tmp1272
    A[21, 8] = (3.0/8.0)*math.pi*Omega*d_C_TT__Psi*g_T - d_mu_xT__Psi*tmp1260 - d_mu_yT__Psi*tmp1274 - d_mu_zT__Psi*tmp1272
    A[21, 9] = 0.0
    A[21, 10] = 0.0
    A[21, 11] = d_C_TT__z_E*tmp1252
    A[21, 12] = 0.0
    A[21, 13] = 0.0
    A[21, 14] = 0.0
    A[21, 15] = 0.0
    A[21, 16] = 0.0
    A[21, 17] = 0.0
    A[21, 18] = 0.0
    A[21, 19] = 0.0
    A[21, 20] = 0.0
    A[21, 21] = d_C_TT__lambda_0T*tmp1252 + tmp1252*(-lambda_0T*(tmp1253*tmp976 + tmp1271*(tmp1270*(2.0*tmp1279 - 4.0/49.0*tmp1280) + (1.0/2.0)*tmp1279 + (1.0/49.0)*tmp1280) + tmp1276*tmp988 - tmp1278*tmp973*tmp988 + tmp974*tmp986*(0.0 if lambda_0T == 0 else math.copysign(1, lambda_0T)) + tmp978*(-tmp1276 + tmp1278*tmp967*tmp972)) - tmp989)
    A[21, 22] = (3.0/8.0)*math.pi*Omega*d_C_TT__Omega*g_T - d_mu_xT__Omega*tmp1260 - d_mu_yT__Omega*tmp1274 - d_mu_zT__Omega*tmp1272 + (3.0/8.0)*math.pi*g_T*tmp990
    A[21, 23] = 0.0
    A[21, 24] = 0.0
    A[21, 25] = 0.0
    A[21, 26] = 0.0
    A[21, 27] = 0.0
    A[21, 28] = d_C_TT__theta_0T*tmp1252
    A[22, 0] = -d_Q_R__u*tmp991 - d_Q_T__u*tmp1281
    A[22, 1] = -d_Q_R__v*tmp991 - d_Q_T__v*tmp1281
    A[22, 2] = -d_Q_R__w*tmp991 - d_Q_T__w*tmp1281
    A[22, 3] = -d_Q_R__p*tmp991 - d_Q_T__p*tmp1281
    A[22, 4] = -d_Q_R__q*tmp991 - d_Q_T__q*tmp1281
    A[22, 5] = -d_Q_R__r*tmp991 - d_Q_T__r*tmp1281
    A[22, 6] = -d_Q_R__Phi*tmp991 - d_Q_T__Phi*tmp1281
    A[22, 7] = -d_Q_R__Theta*tmp991 - d_Q_T__Theta*tmp1281
    A[22, 8] = -d_Q_R__Psi*tmp991 - d_Q_T__Psi*tmp1281
    A[22, 9] = 0.0
    A[22, 10] = 0.0
    A[22, 11] = -d_Q_R__z_E*tmp991 - d_Q_T__z_E*tmp1281
    A[22, 12] = -d_Q_R__beta_0*tmp991
    A[22, 13] = -d_Q_R__beta_1c*tmp991
    A[22, 14] = -d_Q_R__beta_1s*tmp991
    A[22, 15] = -d_Q_R__beta_0_dot*tmp991
    A[22, 16] = -d_Q_R__beta_1c_dot*tmp991
    A[22, 17] = -d_Q_R__beta_1s_dot*tmp991
    A[22, 18] = -d_Q_R__lambda_0*tmp991
    A[22, 19] = -d_Q_R__lambda_1s*tmp991
    A[22, 20] = -d_Q_R__lambda_1c*tmp991
    A[22, 21] = -d_Q_T__lambda_0T*tmp1281
    A[22, 22] = -d_Q_R__Omega*tmp991 - d_Q_T__Omega*tmp1281
    A[22, 23] = tmp991
    A[22, 24] = 0.0
    A[22, 25] = -d_Q_R__theta_0*tmp991
    A[22, 26] = -d_Q_R__theta_1s*tmp991
    A[22, 27] = -d_Q_R__theta_1c*tmp991
    A[22, 28] = -d_Q_T__theta_0T*tmp1281
    A[23, 0] = 0.0
    A[23, 1] = 0.0
    A[23, 2] = 0.0
    A[23, 3] = 0.0
    A[23, 4] = 0.0
    A[23, 5] = 0.0
    A[23, 6] = 0.0
    A[23, 7] = 0.0
    A[23, 8] = 0.0
    A[23, 9] = 0.0
    A[23, 10] = 0.0
    A[23, 11] = 0.0
    A[23, 12] = 0.0
    A[23, 13] = 0.0
    A[23, 14] = 0.0
    A[23, 15] = 0.0
    A[23, 16] = 0.0
    A[23, 17] = 0.0
    A[23, 18] = 0.0
    A[23, 19] = 0.0
    A[23, 20] = 0.0
    A[23, 21] = 0.0
    A[23, 22] = -tmp1282*tmp995
    A[23, 23] = -tmp992
    A[23, 24] = tmp1282*tmp993
    A[23, 25] = 0.0
    A[23, 26] = 0.0
    A[23, 27] = 0.0
    A[23, 28] = 0.0
    A[24, 0] = 0.0
    A[24, 1] = 0.0
    A[24, 2] = 0.0
    A[24, 3] = 0.0
    A[24, 4] = 0.0
    A[24, 5] = 0.0
    A[24, 6] = 0.0
    A[24, 7] = 0.0
    A[24, 8] = 0.0
    A[24, 9] = 0.0
    A[24, 10] = 0.0
    A[24, 11] = 0.0
    A[24, 12] = 0.0
    A[24, 13] = 0.0
    A[24, 14] = 0.0
    A[24, 15] = 0.0
    A[24, 16] = 0.0
    A[24, 17] = 0.0
    A[24, 18] = 0.0
    A[24, 19] = 0.0
    A[24, 20] = 0.0
    A[24, 21] = 0.0
    A[24, 22] = -1.0
    A[24, 23] = 0.0
    A[24, 24] = 0.0
    A[24, 25] = 0.0
    A[24, 26] = 0.0
    A[24, 27] = 0.0
    A[24, 28] = 0.0
    A[25, 0] = 0.0
    A[25, 1] = 0.0
    A[25, 2] = 0.0
    A[25, 3] = 0.0
    A[25, 4] = 0.0
    A[25, 5] = 0.0
    A[25, 6] = 0.0
    A[25, 7] = 0.0
    A[25, 8] = 0.0
    A[25, 9] = 0.0
    A[25, 10] = 0.0
    A[25, 11] = 0.0
    A[25, 12] = 0.0
    A[25, 13] = 0.0
    A[25, 14] = 0.0
    A[25, 15] = 0.0
    A[25, 16] = 0.0
    A[25, 17] = 0.0
    A[25, 18] = 0.0
    A[25, 19] = 0.0
    A[25, 20] = 0.0
    A[25, 21] = 0.0
    A[25, 22] = 0.0
    A[25, 23] = 0.0
    A[25, 24] = 0.0
    A[25, 25] = tmp1283
    A[25, 26] = 0.0
    A[25, 27] = 0.0
    A[25, 28] = 0.0
    A[26, 0] = 0.0
    A[26, 1] = 0.0
    A[26, 2] = 0.0
    A[26, 3] = 0.0
    A[26, 4] = -K_q_sas*tmp996
    A[26, 5] = 0.0
    A[26, 6] = 0.0
    A[26, 7] = -K_theta_sas*d_Theta_fb__Theta*tmp996
    A[26, 8] = 0.0
    A[26, 9] = 0.0
    A[26, 10] = 0.0
    A[26, 11] = 0.0
    A[26, 12] = 0.0
    A[26, 13] = 0.0
    A[26, 14] = 0.0
    A[26, 15] = 0.0
    A[26, 16] = 0.0
    A[26, 17] = 0.0
    A[26, 18] = 0.0
    A[26, 19] = 0.0
    A[26, 20] = 0.0
    A[26, 21] = 0.0
    A[26, 22] = 0.0
    A[26, 23] = 0.0
    A[26, 24] = 0.0
    A[26, 25] = 0.0
    A[26, 26] = tmp1283
    A[26, 27] = 0.0
    A[26, 28] = 0.0
    A[27, 0] = 0.0
    A[27, 1] = 0.0
    A[27, 2] = 0.0
    A[27, 3] = K_p_sas*tmp1284
    A[27, 4] = 0.0
    A[27, 5] = 0.0
    A[27, 6] = K_phi_sas*d_Phi_fb__Phi*tmp1284
    A[27, 7] = 0.0
    A[27, 8] = 0.0
    A[27, 9] = 0.0
    A[27, 10] = 0.0
    A[27, 11] = 0.0
    A[27, 12] = 0.0
    A[27, 13] = 0.0
    A[27, 14] = 0.0
    A[27, 15] = 0.0
    A[27, 16] = 0.0
    A[27, 17] = 0.0
    A[27, 18] = 0.0
    A[27, 19] = 0.0
    A[27, 20] = 0.0
    A[27, 21] = 0.0
    A[27, 22] = 0.0
    A[27, 23] = 0.0
    A[27, 24] = 0.0
    A[27, 25] = 0.0
    A[27, 26] = 0.0
    A[27, 27] = tmp1283
    A[27, 28] = 0.0
    A[28, 0] = 0.0
    A[28, 1] = 0.0
    A[28, 2] = 0.0
    A[28, 3] = 0.0
    A[28, 4] = 0.0
    A[28, 5] = K_r_sas*tmp996
    A[28, 6] = 0.0
    A[28, 7] = 0.0
    A[28, 8] = 0.0
    A[28, 9] = 0.0
    A[28, 10] = 0.0
    A[28, 11] = 0.0
    A[28, 12] = 0.0
    A[28, 13] = 0.0
    A[28, 14] = 0.0
    A[28, 15] = 0.0
    A[28, 16] = 0.0
    A[28, 17] = 0.0
    A[28, 18] = 0.0
    A[28, 19] = 0.0
    A[28, 20] = 0.0
    A[28, 21] = 0.0
    A[28, 22] = 0.0
    A[28, 23] = 0.0
    A[28, 24] = 0.0
    A[28, 25] = 0.0
    A[28, 26] = 0.0
    A[28, 27] = 0.0
    A[28, 28] = tmp1283
    B[0, 0] = 0.0
    B[0, 1] = 0.0
    B[0, 2] = 0.0
    B[0, 3] = 0.0
    B[1, 0] = 0.0
    B[1, 1] = 0.0
    B[1, 2] = 0.0
    B[1, 3] = 0.0
    B[2, 0] = 0.0
    B[2, 1] = 0.0
    B[2, 2] = 0.0
    B[2, 3] = 0.0
    B[3, 0] = 0.0
    B[3, 1] = 0.0
    B[3, 2] = 0.0
    B[3, 3] = 0.0
    B[4, 0] = 0.0
    B[4, 1] = 0.0
    B[4, 2] = 0.0
    B[4, 3] = 0.0
    B[5, 0] = 0.0
    B[5, 1] = 0.0
    B[5, 2] = 0.0
    B[5, 3] = 0.0
    B[6, 0] = 0.0
    B[6, 1] = 0.0
    B[6, 2] = 0.0
    B[6, 3] = 0.0
    B[7, 0] = 0.0
    B[7, 1] = 0.0
    B[7, 2] = 0.0
    B[7, 3] = 0.0
    B[8, 0] = 0.0
    B[8, 1] = 0.0
    B[8, 2] = 0.0
    B[8, 3] = 0.0
    B[9, 0] = 0.0
    B[9, 1] = 0.0
    B[9, 2] = 0.0
    B[9, 3] = 0.0
    B[10, 0] = 0.0
    B[10, 1] = 0.0
    B[10, 2] = 0.0
    B[10, 3] = 0.0
    B[11, 0] = 0.0
    B[11, 1] = 0.0
    B[11, 2] = 0.0
    B[11, 3] = 0.0
    B[12, 0] = 0.0
    B[12, 1] = 0.0
    B[12, 2] = 0.0
    B[12, 3] = 0.0
    B[13, 0] = 0.0
    B[13, 1] = 0.0
    B[13, 2] = 0.0
    B[13, 3] = 0.0
    B[14, 0] = 0.0
    B[14, 1] = 0.0
    B[14, 2] = 0.0
    B[14, 3] = 0.0
    B[15, 0] = 0.0
    B[15, 1] = 0.0
    B[15, 2] = 0.0
    B[15, 3] = 0.0
    B[16, 0] = 0.0
    B[16, 1] = 0.0
    B[16, 2] = 0.0
    B[16, 3] = 0.0
    B[17, 0] = 0.0
    B[17, 1] = 0.0
    B[17, 2] = 0.0
    B[17, 3] = 0.0
    B[18, 0] = 0.0
    B[18, 1] = 0.0
    B[18, 2] = 0.0
    B[18, 3] = 0.0
    B[19, 0] = 0.0
    B[19, 1] = 0.0
    B[19, 2] = 0.0
    B[19, 3] = 0.0
    B[20, 0] = 0.0
    B[20, 1] = 0.0
    B[20, 2] = 0.0
    B[20, 3] = 0.0
    B[21, 0] = 0.0
    B[21, 1] = 0.0
    B[21, 2] = 0.0
    B[21, 3] = 0.0
    B[22, 0] = 0.0
    B[22, 1] = 0.0
    B[22, 2] = 0.0
    B[22, 3] = 0.0
    B[23, 0] = 0.0
    B[23, 1] = 0.0
    B[23, 2] = 0.0
    B[23, 3] = 0.0
    B[24, 0] = 0.0
    B[24, 1] = 0.0
    B[24, 2] = 0.0
    B[24, 3] = 0.0
    B[25, 0] = tmp996
    B[25, 1] = 0.0
    B[25, 2] = 0.0
    B[25, 3] = 0.0
    B[26, 0] = 0.0
    B[26, 1] = tmp996
    B[26, 2] = 0.0
    B[26, 3] = 0.0
    B[27, 0] = 0.0
    B[27, 1] = 0.0
    B[27, 2] = tmp996
    B[27, 3] = 0.0
    B[28, 0] = 0.0
    B[28, 1] = 0.0
    B[28, 2] = 0.0
    B[28, 3] = tmp996


@njit(cache=True, fastmath=True)
def aircraft_static_inflow(state, demand, params, out):
    """Static inflow of the aircraft_rhs_static_inflow variant and the residual of its steady equations after the 8 Newton-Raphson steps.

    Reference: Padfield Sec. 3.2.1 (Newton-Raphson on the inflow); Pitt & Peters (1981) in steady state; derivation.aircraft (module docstring, static inflow variant)

    Args:
        state: (25,) float64; aircraft state (layouts.AIRCRAFT_STATE_STATIC_INFLOW). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
            [11] z_E [m]: cg position along Earth z (down)
            [12] beta_0 [rad]: main-rotor multiblade coning
            [13] beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
            [14] beta_1s [rad]: sin(psi) flap, hub axes
            [15] beta_0_dot [rad/s]: d beta_0 / dt
            [16] beta_1c_dot [rad/s]: d beta_1c / dt
            [17] beta_1s_dot [rad/s]: d beta_1s / dt
            [18] Omega [rad/s]: main-rotor angular speed
            [21] theta_0 [rad]: main-rotor collective blade pitch
            [22] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [23] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [24] theta_0T [rad]: tail-rotor collective blade pitch
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        out: (8,) float64, written: layouts.STATIC_INFLOW_OUTPUT: the inflow (lambda_0, lambda_1s, lambda_1c, lambda_0T) and the residual d/dpsi of each there (0 when converged)

    Operations after cse: 6982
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
    z_E = state[11]  # down_position [m]
    beta_0_dot = state[15]  # coning_rate [rad/s]
    beta_1c_dot = state[16]  # longitudinal_flapping_rate [rad/s]
    beta_1s_dot = state[17]  # lateral_flapping_rate [rad/s]
    Omega = state[18]  # rotor_speed [rad/s]
    s_Omega = params[22]  # rotation_sense [1]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho(
        params, Omega, Phi, Theta, beta_0_dot, beta_1c_dot, beta_1s_dot, p, q, r, u, u_wbH, u_wbT,
        v, v_wbH, v_wbT, w, w_wbH, w_wbT, z_E,
    )
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: C_T_at_0, dC_T_dlambda_0, dC_T_dlambda_1s, dC_T_dlambda_1c, C_L_aero_at_0, dC_L_aero_dlambda_0, ... (14 entries)
    (
        C_T_at_0, dC_T_dlambda_0, dC_T_dlambda_1s, dC_T_dlambda_1c, C_L_aero_at_0,
        dC_L_aero_dlambda_0, dC_L_aero_dlambda_1s, dC_L_aero_dlambda_1c, C_M_aero_at_0,
        dC_M_aero_dlambda_0, dC_M_aero_dlambda_1s, dC_M_aero_dlambda_1c, C_TT_at_0,
        dC_TT_dlambda_0T,
    ) = _stage_C_T_at_0(
        state, params, K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, beta_0_p,
        beta_1c_p, beta_1s_p, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, rho,
    )
    # --- loop: static_inflow, 8 passes of _loop_static_inflow
    tmp0 = (0.0 if C_T_at_0 == 0 else math.copysign(1, C_T_at_0))
    tmp1 = mu_z*tmp0
    tmp2 = abs(C_T_at_0)
    tmp3 = (1.0/2.0)*math.sqrt(2.0)
    tmp4 = (0.0 if C_TT_at_0 == 0 else math.copysign(1, C_TT_at_0))
    tmp5 = mu_zT*tmp4
    tmp6 = abs(C_TT_at_0)
    lambda_0 = tmp0*max(tmp1 + math.sqrt(tmp2)*tmp3, (1.0/2.0)*tmp1 + (1.0/2.0)*math.sqrt((mu_z*mu_z) + 2.0*tmp2))
    lambda_1s = 0.0
    lambda_1c = 0.0
    lambda_0T = tmp4*max(tmp3*math.sqrt(tmp6) + tmp5, (1.0/2.0)*tmp5 + (1.0/2.0)*math.sqrt((mu_zT*mu_zT) + 2.0*tmp6))
    for _pass in range(8):
        (
            lambda_0, lambda_1s, lambda_1c, lambda_0T,
        ) = _loop_static_inflow(
            params, lambda_0, lambda_1s, lambda_1c, lambda_0T, C_L_aero_at_0, C_M_aero_at_0,
            C_TT_at_0, C_T_at_0, R_over_h, dC_L_aero_dlambda_0, dC_L_aero_dlambda_1c,
            dC_L_aero_dlambda_1s, dC_M_aero_dlambda_0, dC_M_aero_dlambda_1c, dC_M_aero_dlambda_1s,
            dC_TT_dlambda_0T, dC_T_dlambda_0, dC_T_dlambda_1c, dC_T_dlambda_1s, mu_x, mu_xT, mu_y,
            mu_yT, mu_z, mu_zT,
        )
    # --- outputs
    tmp7 = (lambda_0*lambda_0)
    tmp8 = (mu_x*mu_x)
    tmp9 = (mu_y*mu_y)
    tmp10 = C_T_at_0 + dC_T_dlambda_0*lambda_0 + dC_T_dlambda_1c*lambda_1c + dC_T_dlambda_1s*lambda_1s
    tmp11 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp12 = tmp8 + tmp9
    tmp13 = tmp12/tmp11
    tmp14 = 1.0 - ((0.0) if (tmp13 <= 0.0) else (1.0) if (tmp13 >= 9.0/16.0) else ((256.0/27.0)*(tmp12*tmp12)/(tmp11*tmp11) - 8192.0/729.0*(tmp12*tmp12*tmp12)/(tmp11*tmp11*tmp11)))
    tmp15 = lambda_0*mu_z/(tmp7 + 1.0/1000000000000000000000000.0)
    tmp16 = 2.0*tmp15 - 3.0
    tmp17 = (tmp15 <= 3.0/20.0)
    tmp18 = (tmp15 >= 7.0/20.0)
    tmp19 = 5.0*tmp15 - 3.0/4.0
    tmp20 = -2.0*(tmp19*tmp19*tmp19) + 3.0*(tmp19*tmp19)
    tmp21 = ((lambda_0 - mu_z)*(lambda_0 - mu_z)) + 1.0/1000000000000000000000000.0
    tmp22 = (tmp14*tmp14)*tmp7*((1.0 - ((0.0) if (tmp15 <= 3.0/2.0) else (1.0) if (tmp15 >= 2.0) else (-2.0*(tmp16*tmp16*tmp16) + 3.0*(tmp16*tmp16))))*(1.0 - ((0.0) if (tmp15 <= 3.0/2.0) else (1.0) if (tmp15 >= 2.0) else (-2.0*(tmp16*tmp16*tmp16) + 3.0*(tmp16*tmp16)))))*((0.0) if tmp17 else (1.0) if tmp18 else ((tmp20*tmp20))) + tmp21
    tmp23 = math.sqrt(tmp22)
    tmp24 = math.sqrt(tmp12 + tmp22)
    tmp25 = tmp23 + tmp24
    tmp26 = 1.0/(tmp25*tmp25)
    tmp27 = tmp26*tmp8
    tmp28 = tmp26*tmp9
    tmp29 = tmp27 + tmp28
    tmp30 = 4096.0*tmp27
    tmp31 = (math.pi*math.pi)
    tmp32 = 225.0*tmp31
    tmp33 = tmp27*tmp32 - tmp30 + 4096.0
    tmp34 = 4096.0*tmp28
    tmp35 = tmp28*tmp32 - tmp34
    tmp36 = 1.0/((tmp33 + tmp35))
    tmp37 = tmp15 - 2.0
    tmp38 = tmp14*(1.0 - ((0.0) if (tmp15 <= 2.0) else (1.0) if (tmp15 >= 3.0) else (-2.0*(tmp37*tmp37*tmp37) + 3.0*(tmp37*tmp37))))*((0.0) if tmp17 else (1.0) if tmp18 else (tmp20))
    tmp39 = ((2.0*((tmp15 - 1.0)*(tmp15 - 1.0))) if (tmp15 < 1.0) else (0.0))
    tmp40 = ((3.0*tmp15 + 1.0)*(3.0*tmp15 + 1.0))
    tmp41 = tmp36*((1.0/2.0)*tmp38*((1.0/2.0)*tmp39 + (1.0/49.0)*tmp40 + (1.0/2.0)*math.sqrt(((tmp39 - 2.0/49.0*tmp40)*(tmp39 - 2.0/49.0*tmp40)) + 1.0/2500.0))*abs(lambda_0) + (1.0 - tmp38)*math.sqrt(tmp12 + tmp21))
    tmp42 = 960.0*math.pi/tmp25
    tmp43 = mu_x*tmp42
    tmp44 = mu_y*s_Omega
    tmp45 = tmp42*tmp44
    tmp46 = (3.0/8.0)*math.pi
    tmp47 = tmp36*(lambda_0*tmp23/tmp24 + tmp24)
    tmp48 = (1.0/2.0)*tmp47/(tmp29 + 1.0)
    tmp49 = lambda_1s*tmp48
    tmp50 = lambda_0*tmp47
    tmp51 = lambda_1c*tmp48
    tmp52 = mu_x*tmp26*tmp44*(225.0*tmp31 - 8192.0)
    tmp53 = (45.0/16.0)*math.pi
    tmp54 = (mu_xT*mu_xT) + (mu_yT*mu_yT)
    tmp55 = (mu_zT*mu_zT) + 1.0/1000000000000000000000000.0
    tmp56 = tmp54/tmp55
    tmp57 = lambda_0T*mu_zT/((lambda_0T*lambda_0T) + 1.0/1000000000000000000000000.0)
    tmp58 = tmp57 - 2.0
    tmp59 = 5.0*tmp57 - 3.0/4.0
    tmp60 = (1.0 - ((0.0) if (tmp56 <= 0.0) else (1.0) if (tmp56 >= 9.0/16.0) else (-8192.0/729.0*(tmp54*tmp54*tmp54)/(tmp55*tmp55*tmp55) + (256.0/27.0)*(tmp54*tmp54)/(tmp55*tmp55))))*(1.0 - ((0.0) if (tmp57 <= 2.0) else (1.0) if (tmp57 >= 3.0) else (-2.0*(tmp58*tmp58*tmp58) + 3.0*(tmp58*tmp58))))*((0.0) if (tmp57 <= 3.0/20.0) else (1.0) if (tmp57 >= 7.0/20.0) else (-2.0*(tmp59*tmp59*tmp59) + 3.0*(tmp59*tmp59)))
    tmp61 = ((2.0*((tmp57 - 1.0)*(tmp57 - 1.0))) if (tmp57 < 1.0) else (0.0))
    tmp62 = ((3.0*tmp57 + 1.0)*(3.0*tmp57 + 1.0))
    out[0] = lambda_0  # lambda_0
    out[1] = lambda_1s  # lambda_1s
    out[2] = lambda_1c  # lambda_1c
    out[3] = lambda_0T  # lambda_0T
    out[4] = tmp46*(-(R_over_h*R_over_h)*tmp10*tmp7/(16.0*tmp7 + 16.0*tmp8 + 16.0*tmp9 + 1.0/62500000000000000000000.0) + 8192.0*lambda_0*tmp41*(tmp29 - 1.0) - lambda_1c*tmp41*tmp43 + lambda_1s*tmp41*tmp45 + tmp10)  # lambda_0_residual
    out[5] = -tmp53*(s_Omega*(C_L_aero_at_0 + dC_L_aero_dlambda_0*lambda_0 + dC_L_aero_dlambda_1c*lambda_1c + dC_L_aero_dlambda_1s*lambda_1s) + tmp45*tmp50 + tmp49*(tmp33 + tmp34) + tmp51*tmp52)  # lambda_1s_residual
    out[6] = -tmp53*(C_M_aero_at_0 + dC_M_aero_dlambda_0*lambda_0 + dC_M_aero_dlambda_1c*lambda_1c + dC_M_aero_dlambda_1s*lambda_1s - tmp43*tmp50 + tmp49*tmp52 + tmp51*(tmp30 + tmp35 + 4096.0))  # lambda_1c_residual
    out[7] = tmp46*(C_TT_at_0 + dC_TT_dlambda_0T*lambda_0T - lambda_0T*(tmp60*((1.0/2.0)*tmp61 + (1.0/49.0)*tmp62 + (1.0/2.0)*math.sqrt(((tmp61 - 2.0/49.0*tmp62)*(tmp61 - 2.0/49.0*tmp62)) + 1.0/2500.0))*abs(lambda_0T) + 2.0*(1.0 - tmp60)*math.sqrt(tmp54 + ((lambda_0T - mu_zT)*(lambda_0T - mu_zT)) + 1.0/1000000000000000000000000.0)))  # lambda_0T_residual


@njit(cache=True, fastmath=True)
def aircraft_quasi_steady_flap(state, demand, params, out):
    """Quasi-steady flapping of the aircraft_rhs_quasi_steady_flap variant.

    Reference: Padfield Sec. 3.2.1 (quasi-steady flap); derivation.aircraft

    Args:
        state: (23,) float64; aircraft state (layouts.AIRCRAFT_STATE_QUASI_STEADY_FLAP). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
            [11] z_E [m]: cg position along Earth z (down)
            [12] lambda_0 [1]: main-rotor uniform induced inflow over Omega R
            [13] lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
            [14] lambda_1c [1]: main-rotor cos(psi) inflow gradient
            [16] Omega [rad/s]: main-rotor angular speed
            [19] theta_0 [rad]: main-rotor collective blade pitch
            [20] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [21] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        out: (3,) float64, written: (beta_0, beta_1c, beta_1s) [rad], hub axes

    Operations after cse: 349
    """
    Phi = state[6]  # roll_attitude [rad]
    Theta = state[7]  # pitch_attitude [rad]
    Psi = state[8]  # heading [rad]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho_2(
        state, params, u_wbH, u_wbT, v_wbH, v_wbT, w_wbH, w_wbT,
    )
    # --- stage: K_00, K_01, K_02, K_10, K_11, K_12, ... (12 entries)
    (
        K_00, K_01, K_02, K_10, K_11, K_12, K_20, K_21, K_22, f_0, f_1, f_2,
    ) = _stage_K_00(
        state, params, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, rho,
    )
    # --- stage: beta_0, beta_1c, beta_1s
    (
        beta_0, beta_1c, beta_1s,
    ) = _stage_beta_0(
        K_00, K_01, K_02, K_10, K_11, K_12, K_20, K_21, K_22, f_0, f_1, f_2,
    )
    # --- outputs
    out[0] = beta_0  # beta_0
    out[1] = beta_1c  # beta_1c
    out[2] = beta_1s  # beta_1s


@njit(cache=True, fastmath=True)
def aircraft_outputs(state, demand, params, out):
    """Derived outputs of the whole Level 1 aircraft.

    Reference: Padfield Sec. 3.3

    Args:
        state: (29,) float64; aircraft state (layouts.AIRCRAFT_STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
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
            [25] theta_0 [rad]: main-rotor collective blade pitch
            [26] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [27] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [28] theta_0T [rad]: tail-rotor collective blade pitch
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [0] M_a [kg]: aircraft mass
            [5] g [m/s^2]: acceleration due to gravity
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [129] P_max [W]: engine power rating, all engines, at ISA sea level (lapsed by derivation.powerplant)
            [146] eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        out: (18,) float64, written: layouts.AIRCRAFT_OUTPUT

    Operations after cse: 3110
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
    theta_0 = state[25]  # collective_pitch [rad]
    theta_1s = state[26]  # longitudinal_cyclic [rad]
    theta_1c = state[27]  # lateral_cyclic [rad]
    theta_0T = state[28]  # tail_rotor_collective [rad]
    M_a = params[0]  # mass [kg]
    g = params[5]  # gravity [m/s^2]
    R = params[7]  # rotor_radius [m]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    k_fin = params[122]  # fin_blockage [1]
    P_max = params[129]  # engine_power_available [W]
    eta_e = params[146]  # engine_power_fraction [1]
    eta_T = params[147]  # tail_rotor_drive_fraction [1]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho(
        params, Omega, Phi, Theta, beta_0_dot, beta_1c_dot, beta_1s_dot, p, q, r, u, u_wbH, u_wbT,
        v, v_wbH, v_wbT, w, w_wbH, w_wbT, z_E,
    )
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    (
        C_T, C_TT,
    ) = _stage_C_T(
        params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
        lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
        theta_0T, theta_1c, theta_1s,
    )
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    ) = _stage_C_L_aero(
        params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT,
        beta_1s_p, delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y,
        mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
    )
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    ) = _stage_Q_R(
        params, C_Q, C_QT, L_h, M_h, Omega, rho,
    )
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    ) = _stage_X_fuselage(
        params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF,
        w, w_wbE, w_wbF,
    )
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    ) = _stage_C_11(
        Phi, Psi, Theta,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: X, Y, Z, L, M, N
    (
        X, Y, Z, L, M, N,
    ) = _stage_X(
        params, C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, C_H, C_T, C_TT, C_Y, F_n1,
        F_n2, F_n3, F_n4, L_fin, L_fuselage, L_hb, L_tailplane, M_fin, M_fuselage, M_hb,
        M_tailplane, N_fin, N_fuselage, N_hb, N_tailplane, Omega, Q_T, Q_e, X_fin, X_fuselage,
        X_tailplane, Y_fin, Y_fuselage, Y_tailplane, Z_fin, Z_fuselage, Z_tailplane, p, q, r, rho,
        u, v, w,
    )
    # --- outputs
    tmp0 = math.pi*(Omega*Omega)*rho
    out[0] = rho  # rho
    out[1] = mu_x  # mu_x
    out[2] = mu_y  # mu_y
    out[3] = mu_z  # mu_z
    out[4] = C_T  # C_T
    out[5] = C_H  # C_H
    out[6] = C_Y  # C_Y
    out[7] = C_Q  # C_Q
    out[8] = C_T*(R*R*R*R)*tmp0  # T_mr
    out[9] = Q_R  # Q_R
    out[10] = C_TT*(R_T*R_T*R_T*R_T)*eta_T*(g_T*g_T)*tmp0*(1.0 - k_fin)  # T_tr
    out[11] = Q_T  # Q_T
    out[12] = beta_0T  # beta_0T
    out[13] = beta_1cT  # beta_1cT
    out[14] = beta_1sT  # beta_1sT
    out[15] = Omega*(Q_R + Q_T*g_T)  # P_req
    out[16] = 1.0*P_max*eta_e*(2.25576956446295e-5*z_E + 1.0)**5.75587981271668  # P_avail
    out[17] = -Z/(M_a*g)  # n_z


@njit(cache=True, fastmath=True)
def aircraft_loads(state, demand, params, loads, total):
    """Forces and moments of each sub-model about the cg, body axes.

    Reference: Padfield Sec. 3.3

    Args:
        state: (29,) float64; aircraft state (layouts.AIRCRAFT_STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
            [6] Phi [rad]: Euler roll angle (third rotation, about body x)
            [7] Theta [rad]: Euler pitch angle (second rotation)
            [8] Psi [rad]: Euler yaw angle (first rotation, about Earth z)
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
            [25] theta_0 [rad]: main-rotor collective blade pitch
            [26] theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
            [27] theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
            [28] theta_0T [rad]: tail-rotor collective blade pitch
        demand: (4,) float64; blade-pitch demands (layouts.CONTROL). Elements read:
        params: (185,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [6] h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [19] h_R [m]: height of the hub above the cg, along body -z
            [20] x_cg [m]: distance of the cg forward of the hub, along body x
            [21] gamma_s [rad]: forward tilt of the shaft from body -z
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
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
            [50] s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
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
            [96] S_tp [m^2]: horizontal tailplane area
            [97] a_tp [1/rad]: tailplane lift-curve slope
            [98] c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [102] C_Ntp [1]: tailplane normal force at 90 deg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [104] S_fn [m^2]: vertical fin area
            [105] a_fn [1/rad]: fin lift-curve slope
            [106] c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [110] C_Nfn [1]: fin normal force at 90 deg
            [113] R_T [m]: tail-rotor radius
            [114] g_T [1]: tail-rotor speed over main-rotor speed
            [115] N_bT [1]: number of tail-rotor blades
            [116] c_T [m]: tail-rotor blade chord
            [117] a_0T [1/rad]: tail-rotor blade lift-curve slope
            [118] delta_0T [1]: tail-rotor profile-drag coefficient
            [119] delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
            [120] l_T [m]: distance of the tail-rotor hub aft of the cg
            [121] h_T [m]: height of the tail-rotor hub above the cg
            [122] k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
            [123] I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
            [124] delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
            [147] eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
            [148] x_c1 [m]: contact point 1: position forward of the cg, body x
            [149] y_c1 [m]: contact point 1: position to starboard of the cg, body y
            [150] z_c1 [m]: contact point 1: position below the cg, body z
            [151] K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
            [152] C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
            [153] mu_c1 [1]: contact point 1: Coulomb friction coefficient
            [154] x_c2 [m]: contact point 2: position forward of the cg, body x
            [155] y_c2 [m]: contact point 2: position to starboard of the cg, body y
            [156] z_c2 [m]: contact point 2: position below the cg, body z
            [157] K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
            [158] C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
            [159] mu_c2 [1]: contact point 2: Coulomb friction coefficient
            [160] x_c3 [m]: contact point 3: position forward of the cg, body x
            [161] y_c3 [m]: contact point 3: position to starboard of the cg, body y
            [162] z_c3 [m]: contact point 3: position below the cg, body z
            [163] K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
            [164] C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
            [165] mu_c3 [1]: contact point 3: Coulomb friction coefficient
            [166] x_c4 [m]: contact point 4: position forward of the cg, body x
            [167] y_c4 [m]: contact point 4: position to starboard of the cg, body y
            [168] z_c4 [m]: contact point 4: position below the cg, body z
            [169] K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
            [170] C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
            [171] mu_c4 [1]: contact point 4: Coulomb friction coefficient
            [172] V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
            [173] u_wH [m/s]: air velocity north, main-rotor hub
            [174] v_wH [m/s]: air velocity east, main-rotor hub
            [175] w_wH [m/s]: air velocity down, main-rotor hub
            [176] u_wT [m/s]: air velocity north, tail-rotor hub
            [177] v_wT [m/s]: air velocity east, tail-rotor hub
            [178] w_wT [m/s]: air velocity down, tail-rotor hub
            [179] u_wF [m/s]: air velocity north, fuselage reference point (the cg)
            [180] v_wF [m/s]: air velocity east, fuselage reference point (the cg)
            [181] w_wF [m/s]: air velocity down, fuselage reference point (the cg)
            [182] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [183] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [184] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        loads: (6, 6) float64, written: rows: main_rotor, tail_rotor, fuselage, tailplane, fin, ground_contact; columns X, Y, Z [N], L, M, N [N m]
        total: (6,) float64, written: summed (X, Y, Z, L, M, N)

    Operations after cse: 3389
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
    theta_0 = state[25]  # collective_pitch [rad]
    theta_1s = state[26]  # longitudinal_cyclic [rad]
    theta_1c = state[27]  # lateral_cyclic [rad]
    theta_0T = state[28]  # tail_rotor_collective [rad]
    R = params[7]  # rotor_radius [m]
    h_R = params[19]  # hub_height [m]
    x_cg = params[20]  # cg_forward_of_hub [m]
    gamma_s = params[21]  # shaft_tilt [rad]
    s_Omega = params[22]  # rotation_sense [1]
    R_T = params[113]  # tail_rotor_radius [m]
    g_T = params[114]  # tail_rotor_gear_ratio [1]
    l_T = params[120]  # tail_rotor_arm [m]
    h_T = params[121]  # tail_rotor_height [m]
    k_fin = params[122]  # fin_blockage [1]
    eta_T = params[147]  # tail_rotor_drive_fraction [1]
    x_c1 = params[148]  # contact_1_forward [m]
    y_c1 = params[149]  # contact_1_starboard [m]
    z_c1 = params[150]  # contact_1_below [m]
    mu_c1 = params[153]  # contact_1_friction [1]
    x_c2 = params[154]  # contact_2_forward [m]
    y_c2 = params[155]  # contact_2_starboard [m]
    z_c2 = params[156]  # contact_2_below [m]
    mu_c2 = params[159]  # contact_2_friction [1]
    x_c3 = params[160]  # contact_3_forward [m]
    y_c3 = params[161]  # contact_3_starboard [m]
    z_c3 = params[162]  # contact_3_below [m]
    mu_c3 = params[165]  # contact_3_friction [1]
    x_c4 = params[166]  # contact_4_forward [m]
    y_c4 = params[167]  # contact_4_starboard [m]
    z_c4 = params[168]  # contact_4_below [m]
    mu_c4 = params[171]  # contact_4_friction [1]
    V_c = params[172]  # contact_friction_speed [m/s]
    # --- stage: u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, ... (12 entries)
    (
        u_wbH, v_wbH, w_wbH, u_wbT, v_wbT, w_wbT, u_wbF, v_wbF, w_wbF, u_wbE, v_wbE, w_wbE,
    ) = _stage_u_wbH(
        params, Phi, Psi, Theta,
    )
    # --- stage: rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, ... (14 entries)
    (
        rho, R_over_h, mu_x, mu_y, mu_z, p_bar_h, q_bar_h, r_bar_h, beta_0_p, beta_1c_p, beta_1s_p,
        mu_xT, mu_yT, mu_zT,
    ) = _stage_rho(
        params, Omega, Phi, Theta, beta_0_dot, beta_1c_dot, beta_1s_dot, p, q, r, u, u_wbH, u_wbT,
        v, v_wbH, v_wbT, w, w_wbH, w_wbT, z_E,
    )
    # --- stage: K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, ... (9 entries)
    (
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22,
    ) = _stage_K_T00(
        params, mu_xT, mu_yT, rho,
    )
    # --- stage: f_T0, f_T1, f_T2
    (
        f_T0, f_T1, f_T2,
    ) = _stage_f_T0(
        params, lambda_0T, mu_xT, mu_yT, mu_zT, rho, theta_0T,
    )
    # --- stage: beta_0T, beta_1cT, beta_1sT
    (
        beta_0T, beta_1cT, beta_1sT,
    ) = _stage_beta_0T(
        K_T00, K_T01, K_T02, K_T10, K_T11, K_T12, K_T20, K_T21, K_T22, f_T0, f_T1, f_T2,
    )
    # --- stage: C_T, C_TT
    (
        C_T, C_TT,
    ) = _stage_C_T(
        params, beta_0T, beta_0_p, beta_1cT, beta_1c_p, beta_1sT, beta_1s_p, lambda_0, lambda_0T,
        lambda_1c, lambda_1s, mu_x, mu_xT, mu_y, mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0,
        theta_0T, theta_1c, theta_1s,
    )
    # --- stage: delta, delta_T
    (
        delta, delta_T,
    ) = _stage_delta(
        params, C_T, C_TT,
    )
    # --- stage: C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, ... (8 entries)
    (
        C_L_aero, C_M_aero, C_H, C_Y, C_Q, L_h, M_h, C_QT,
    ) = _stage_C_L_aero(
        params, beta_0, beta_0T, beta_0_p, beta_1c, beta_1cT, beta_1c_p, beta_1s, beta_1sT,
        beta_1s_p, delta, delta_T, lambda_0, lambda_0T, lambda_1c, lambda_1s, mu_x, mu_xT, mu_y,
        mu_yT, mu_z, mu_zT, p_bar_h, q_bar_h, theta_0, theta_0T, theta_1c, theta_1s,
    )
    # --- stage: Q_R, L_hb, M_hb, N_hb, Q_T
    (
        Q_R, L_hb, M_hb, N_hb, Q_T,
    ) = _stage_Q_R(
        params, C_Q, C_QT, L_h, M_h, Omega, rho,
    )
    # --- stage: X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, ... (18 entries)
    (
        X_fuselage, Y_fuselage, Z_fuselage, L_fuselage, M_fuselage, N_fuselage, X_tailplane,
        Y_tailplane, Z_tailplane, L_tailplane, M_tailplane, N_tailplane, X_fin, Y_fin, Z_fin, L_fin,
        M_fin, N_fin,
    ) = _stage_X_fuselage(
        params, Omega, lambda_0, mu_x, mu_y, mu_z, p, q, r, rho, u, u_wbE, u_wbF, v, v_wbE, v_wbF,
        w, w_wbE, w_wbF,
    )
    # --- stage: C_11, C_12, C_13, C_21, C_22, C_23, ... (9 entries)
    (
        C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33,
    ) = _stage_C_11(
        Phi, Psi, Theta,
    )
    # --- stage: F_n1, F_n2, F_n3, F_n4
    (
        F_n1, F_n2, F_n3, F_n4,
    ) = _stage_F_n1(
        params, C_13, C_23, C_33, p, q, r, u, v, w, z_E,
    )
    # --- stage: X, Y, Z, L, M, N
    (
        X, Y, Z, L, M, N,
    ) = _stage_X(
        params, C_11, C_12, C_13, C_21, C_22, C_23, C_31, C_32, C_33, C_H, C_T, C_TT, C_Y, F_n1,
        F_n2, F_n3, F_n4, L_fin, L_fuselage, L_hb, L_tailplane, M_fin, M_fuselage, M_hb,
        M_tailplane, N_fin, N_fuselage, N_hb, N_tailplane, Omega, Q_T, Q_e, X_fin, X_fuselage,
        X_tailplane, Y_fin, Y_fuselage, Y_tailplane, Z_fin, Z_fuselage, Z_tailplane, p, q, r, rho,
        u, v, w,
    )
    # --- outputs
    tmp0 = math.cos(gamma_s)
    tmp1 = (R*R*R*R)
    tmp2 = (Omega*Omega)
    tmp3 = math.pi*rho*tmp2
    tmp4 = tmp1*tmp3
    tmp5 = tmp0*tmp4
    tmp6 = math.sin(gamma_s)
    tmp7 = -C_H*tmp5 + math.pi*C_T*rho*tmp1*tmp2*tmp6
    tmp8 = C_Y*tmp4
    tmp9 = -C_H*tmp4*tmp6 - C_T*tmp5
    tmp10 = s_Omega*(-Q_T*g_T + Q_e)
    tmp11 = C_TT*(R_T*R_T*R_T*R_T)*eta_T*(g_T*g_T)*tmp3*(1.0 - k_fin)
    tmp12 = q*z_c1 - r*y_c1 + u
    tmp13 = -p*z_c1 + r*x_c1 + v
    tmp14 = p*y_c1 - q*x_c1 + w
    tmp15 = C_11*tmp12 + C_21*tmp13 + C_31*tmp14
    tmp16 = (V_c*V_c)
    tmp17 = C_12*tmp12 + C_22*tmp13 + C_32*tmp14
    tmp18 = F_n1*mu_c1/math.sqrt((tmp15*tmp15) + tmp16 + (tmp17*tmp17))
    tmp19 = tmp15*tmp18
    tmp20 = tmp17*tmp18
    tmp21 = C_11*tmp19 + C_12*tmp20 + C_13*F_n1
    tmp22 = q*z_c2 - r*y_c2 + u
    tmp23 = -p*z_c2 + r*x_c2 + v
    tmp24 = p*y_c2 - q*x_c2 + w
    tmp25 = C_11*tmp22 + C_21*tmp23 + C_31*tmp24
    tmp26 = C_12*tmp22 + C_22*tmp23 + C_32*tmp24
    tmp27 = F_n2*mu_c2/math.sqrt(tmp16 + (tmp25*tmp25) + (tmp26*tmp26))
    tmp28 = tmp25*tmp27
    tmp29 = tmp26*tmp27
    tmp30 = C_11*tmp28 + C_12*tmp29 + C_13*F_n2
    tmp31 = q*z_c3 - r*y_c3 + u
    tmp32 = -p*z_c3 + r*x_c3 + v
    tmp33 = p*y_c3 - q*x_c3 + w
    tmp34 = C_11*tmp31 + C_21*tmp32 + C_31*tmp33
    tmp35 = C_12*tmp31 + C_22*tmp32 + C_32*tmp33
    tmp36 = F_n3*mu_c3/math.sqrt(tmp16 + (tmp34*tmp34) + (tmp35*tmp35))
    tmp37 = tmp34*tmp36
    tmp38 = tmp35*tmp36
    tmp39 = C_11*tmp37 + C_12*tmp38 + C_13*F_n3
    tmp40 = q*z_c4 - r*y_c4 + u
    tmp41 = -p*z_c4 + r*x_c4 + v
    tmp42 = p*y_c4 - q*x_c4 + w
    tmp43 = C_11*tmp40 + C_21*tmp41 + C_31*tmp42
    tmp44 = C_12*tmp40 + C_22*tmp41 + C_32*tmp42
    tmp45 = F_n4*mu_c4/math.sqrt(tmp16 + (tmp43*tmp43) + (tmp44*tmp44))
    tmp46 = tmp43*tmp45
    tmp47 = tmp44*tmp45
    tmp48 = C_11*tmp46 + C_12*tmp47 + C_13*F_n4
    tmp49 = C_21*tmp19 + C_22*tmp20 + C_23*F_n1
    tmp50 = C_21*tmp28 + C_22*tmp29 + C_23*F_n2
    tmp51 = C_21*tmp37 + C_22*tmp38 + C_23*F_n3
    tmp52 = C_21*tmp46 + C_22*tmp47 + C_23*F_n4
    tmp53 = C_31*tmp19 + C_32*tmp20 + C_33*F_n1
    tmp54 = C_31*tmp28 + C_32*tmp29 + C_33*F_n2
    tmp55 = C_31*tmp37 + C_32*tmp38 + C_33*F_n3
    tmp56 = C_31*tmp46 + C_32*tmp47 + C_33*F_n4
    tmp57 = -tmp53
    tmp58 = -tmp54
    tmp59 = -tmp55
    tmp60 = -tmp56
    tmp61 = -tmp49
    tmp62 = -tmp50
    tmp63 = -tmp51
    tmp64 = -tmp52
    tmp65 = -tmp21
    tmp66 = -tmp30
    tmp67 = -tmp39
    tmp68 = -tmp48
    loads[0, 0] = tmp7
    loads[0, 1] = tmp8
    loads[0, 2] = tmp9
    loads[0, 3] = L_hb + h_R*tmp8 - tmp10*tmp6
    loads[0, 4] = M_hb - h_R*tmp7 + tmp9*x_cg
    loads[0, 5] = N_hb + tmp0*tmp10 - tmp8*x_cg
    loads[1, 0] = 0.0
    loads[1, 1] = tmp11
    loads[1, 2] = 0.0
    loads[1, 3] = h_T*tmp11
    loads[1, 4] = 0.0
    loads[1, 5] = -l_T*tmp11
    loads[2, 0] = X_fuselage
    loads[2, 1] = Y_fuselage
    loads[2, 2] = Z_fuselage
    loads[2, 3] = L_fuselage
    loads[2, 4] = M_fuselage
    loads[2, 5] = N_fuselage
    loads[3, 0] = X_tailplane
    loads[3, 1] = Y_tailplane
    loads[3, 2] = Z_tailplane
    loads[3, 3] = L_tailplane
    loads[3, 4] = M_tailplane
    loads[3, 5] = N_tailplane
    loads[4, 0] = X_fin
    loads[4, 1] = Y_fin
    loads[4, 2] = Z_fin
    loads[4, 3] = L_fin
    loads[4, 4] = M_fin
    loads[4, 5] = N_fin
    loads[5, 0] = -tmp21 - tmp30 - tmp39 - tmp48
    loads[5, 1] = -tmp49 - tmp50 - tmp51 - tmp52
    loads[5, 2] = -tmp53 - tmp54 - tmp55 - tmp56
    loads[5, 3] = tmp57*y_c1 + tmp58*y_c2 + tmp59*y_c3 + tmp60*y_c4 - tmp61*z_c1 - tmp62*z_c2 - tmp63*z_c3 - tmp64*z_c4
    loads[5, 4] = -tmp57*x_c1 - tmp58*x_c2 - tmp59*x_c3 - tmp60*x_c4 + tmp65*z_c1 + tmp66*z_c2 + tmp67*z_c3 + tmp68*z_c4
    loads[5, 5] = tmp61*x_c1 + tmp62*x_c2 + tmp63*x_c3 + tmp64*x_c4 - tmp65*y_c1 - tmp66*y_c2 - tmp67*y_c3 - tmp68*y_c4
    total[0] = X
    total[1] = Y
    total[2] = Z
    total[3] = L
    total[4] = M
    total[5] = N
