# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module rotor)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.1: the Level 1 main rotor. Flapping about an offset hinge with a spring (the
centre spring as e = 0) in multiblade coordinates and hub loads integrated analytically over span
and azimuth, in hub axes."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'rotor_groups': 24,
    'flap_equations': 373,
    'rotor_loads': 3298,
    'quasi_steady_residual': 1068,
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
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
        out: (4,) float64, written: (gamma, s, lambda_beta^2, S_beta)

    Operations after cse: 24
    """
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    tmp0 = 1.0/(I_beta)
    tmp1 = (R*R*R*R)
    tmp2 = K_beta*tmp0/(Omega*Omega)
    tmp3 = M_beta*e*tmp0
    out[0] = a_0*c*rho*tmp0*tmp1  # gamma
    out[1] = N_b*c/(math.pi*R)  # s
    out[2] = tmp2 + tmp3 + 1.0  # lambda_beta_sq
    out[3] = I_beta*(8.0*tmp2 + 8.0*tmp3)/(a_0*c*rho*tmp1)  # S_beta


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
        damping: (3, 3) float64, written: C
        stiffness: (3, 3) float64, written: K
        forcing: (3,) float64, written: f

    Operations after cse: 373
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
    tmp0 = 1.0/(I_beta)
    tmp1 = a_0*c*rho
    tmp2 = tmp0*tmp1
    tmp3 = (e*e*e*e)*tmp2
    tmp4 = (1.0/24.0)*tmp3
    tmp5 = (R*R*R*R)*tmp2
    tmp6 = (1.0/8.0)*tmp5
    tmp7 = e*tmp0
    tmp8 = (R*R*R)*tmp1*tmp7
    tmp9 = (1.0/3.0)*tmp8
    tmp10 = (R*R)
    tmp11 = (e*e)
    tmp12 = tmp10*tmp11*tmp2
    tmp13 = (1.0/4.0)*tmp12
    tmp14 = tmp13 - tmp4 + tmp6 - tmp9
    tmp15 = mu_y*s_Omega
    tmp16 = (1.0/12.0)*tmp15
    tmp17 = tmp16*tmp5
    tmp18 = (1.0/4.0)*tmp8
    tmp19 = tmp15*tmp18
    tmp20 = -tmp19
    tmp21 = R*(e*e*e)*tmp2
    tmp22 = tmp16*tmp21
    tmp23 = tmp13*tmp15
    tmp24 = mu_x*tmp5
    tmp25 = (1.0/12.0)*tmp24
    tmp26 = mu_x*tmp8
    tmp27 = (1.0/4.0)*tmp26
    tmp28 = -tmp27
    tmp29 = (1.0/12.0)*mu_x
    tmp30 = tmp21*tmp29
    tmp31 = mu_x*tmp13
    tmp32 = (1.0/6.0)*tmp5
    tmp33 = tmp15*tmp32
    tmp34 = (1.0/2.0)*tmp12
    tmp35 = (1.0/2.0)*tmp15*tmp8
    tmp36 = tmp15*tmp21
    tmp37 = (1.0/6.0)*tmp36
    tmp38 = (1.0/6.0)*tmp24
    tmp39 = (1.0/2.0)*tmp26
    tmp40 = mu_x*tmp21
    tmp41 = (1.0/6.0)*tmp40
    tmp42 = M_beta*tmp7
    tmp43 = K_beta*tmp0/(Omega*Omega) + tmp42
    tmp44 = (1.0/8.0)*tmp26
    tmp45 = (1.0/8.0)*tmp8
    tmp46 = tmp15*tmp45
    tmp47 = mu_x*tmp15
    tmp48 = tmp47*tmp6
    tmp49 = tmp15*tmp27
    tmp50 = (1.0/8.0)*tmp12
    tmp51 = tmp47*tmp50
    tmp52 = (mu_y*mu_y)
    tmp53 = (1.0/16.0)*tmp5
    tmp54 = tmp52*tmp53
    tmp55 = (mu_x*mu_x)
    tmp56 = tmp53*tmp55
    tmp57 = tmp45*tmp55
    tmp58 = (1.0/16.0)*tmp12
    tmp59 = tmp52*tmp58
    tmp60 = tmp45*tmp52
    tmp61 = tmp55*tmp58
    tmp62 = -tmp54 + tmp56 - tmp57 - tmp59 + tmp60 + tmp61
    tmp63 = theta_0*tmp6
    tmp64 = theta_tw*tmp5
    tmp65 = (1.0/6.0)*tmp8
    tmp66 = (1.0/12.0)*tmp21
    tmp67 = (1.0/12.0)*tmp64
    tmp68 = theta_1s*tmp27
    tmp69 = theta_0*tmp18
    tmp70 = (1.0/24.0)*tmp40
    tmp71 = theta_0*tmp50
    tmp72 = p_bar_h*s_Omega
    tmp73 = (1.0/24.0)*theta_tw*tmp21
    tmp74 = (1.0/24.0)*tmp36
    tmp75 = 2.0*tmp72
    tmp76 = theta_1c*tmp6
    tmp77 = (3.0/16.0)*tmp5
    tmp78 = theta_1c*tmp52
    tmp79 = (3.0/8.0)*tmp8
    tmp80 = tmp15*tmp5
    tmp81 = (1.0/4.0)*tmp80
    tmp82 = (1.0/3.0)*theta_0
    tmp83 = theta_tw*tmp3
    tmp84 = (3.0/16.0)*tmp12
    tmp85 = theta_tw*tmp9
    tmp86 = theta_1s*tmp6
    tmp87 = 2.0*q_bar_h
    tmp88 = p_bar_h_p*s_Omega
    tmp89 = (1.0/4.0)*tmp24
    tmp90 = theta_1s*tmp55
    damping[0, 0] = tmp14
    damping[0, 1] = tmp17 + tmp20 - tmp22 + tmp23
    damping[0, 2] = tmp25 + tmp28 - tmp30 + tmp31
    damping[1, 0] = tmp15*tmp34 + tmp33 - tmp35 - tmp37
    damping[1, 1] = tmp14
    damping[1, 2] = 2.0
    damping[2, 0] = mu_x*tmp34 + tmp38 - tmp39 - tmp41
    damping[2, 1] = -2.0
    damping[2, 2] = tmp14
    stiffness[0, 0] = tmp43 + 1.0
    stiffness[0, 1] = -tmp31 + (1.0/8.0)*tmp40 + tmp44
    stiffness[0, 2] = (1.0/4.0)*a_0*c*mu_y*rho*s_Omega*tmp0*tmp10*tmp11 - 1.0/8.0*tmp36 - tmp46
    stiffness[1, 0] = tmp28 + tmp30 + tmp38
    stiffness[1, 1] = tmp43 + tmp48 - tmp49 + tmp51
    stiffness[1, 2] = tmp14 + tmp62
    stiffness[2, 0] = -tmp20 - tmp22 - tmp33
    stiffness[2, 1] = -tmp13 + tmp4 - tmp6 + tmp62 + tmp9
    stiffness[2, 2] = tmp43 - tmp48 + tmp49 - tmp51
    forcing[0] = lambda_0*tmp18 - lambda_0*tmp32 - lambda_0*tmp66 - lambda_1c*tmp17 + lambda_1c*tmp46 - lambda_1c*tmp74 - lambda_1s*tmp25 + lambda_1s*tmp44 - lambda_1s*tmp70 - mu_z*tmp18 + mu_z*tmp32 + mu_z*tmp66 + q_bar_h*tmp17 - q_bar_h*tmp46 + q_bar_h*tmp74 + theta_0*tmp4 - theta_0*tmp65 - theta_1c*tmp19 + theta_1c*tmp22 + theta_1c*tmp33 + theta_1s*tmp30 + theta_1s*tmp38 - theta_tw*tmp45 - theta_tw*tmp57 - theta_tw*tmp60 + tmp25*tmp72 - tmp44*tmp72 + tmp52*tmp63 + tmp52*tmp67 - tmp52*tmp69 + tmp52*tmp71 + tmp52*tmp73 + tmp55*tmp63 + tmp55*tmp67 - tmp55*tmp69 + tmp55*tmp71 + tmp55*tmp73 + tmp63 + (1.0/10.0)*tmp64 - tmp68 + tmp70*tmp72 + (1.0/40.0)*e**5.0*theta_tw*tmp2/R
    forcing[1] = -lambda_0*tmp23 + lambda_0*tmp35 - lambda_0*tmp81 - lambda_1c*tmp4 - lambda_1c*tmp6 + lambda_1c*tmp65 + mu_z*tmp23 - mu_z*tmp35 + mu_z*tmp81 + q_bar_h*tmp4 + q_bar_h*tmp6 - q_bar_h*tmp65 + q_bar_h_p*tmp42 + q_bar_h_p - theta_0*tmp35 + theta_0*tmp37 + theta_1c*tmp4 + theta_1c*tmp56 - theta_1c*tmp57 + theta_1c*tmp61 - theta_1c*tmp65 + theta_1s*tmp51 + (1.0/4.0)*tmp15*tmp64 - tmp15*tmp68 - tmp15*tmp85 + tmp16*tmp83 + tmp42*tmp75 + tmp47*tmp86 + tmp75 + tmp76 + tmp77*tmp78 - tmp78*tmp79 + tmp78*tmp84 + tmp80*tmp82
    forcing[2] = -lambda_0*tmp31 + lambda_0*tmp39 - lambda_0*tmp89 - lambda_1s*tmp4 - lambda_1s*tmp6 + lambda_1s*tmp65 - mu_x*tmp85 + mu_z*tmp31 - mu_z*tmp39 + mu_z*tmp89 - theta_0*tmp39 + theta_0*tmp41 - theta_1c*tmp49 + theta_1c*tmp51 + theta_1s*tmp4 + theta_1s*tmp54 + theta_1s*tmp59 - theta_1s*tmp60 - theta_1s*tmp65 + theta_tw*tmp89 + tmp24*tmp82 + tmp29*tmp83 + tmp4*tmp72 - tmp42*tmp87 + tmp42*tmp88 + tmp47*tmp76 + tmp6*tmp72 - tmp65*tmp72 + tmp77*tmp90 - tmp79*tmp90 + tmp84*tmp90 + tmp86 - tmp87 + tmp88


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
            [20] Omega [rad/s]: rotor angular speed
            [21] rho [kg/m^3]: air density
        params: (186,) float64; parameter vector (layouts.PARAMETER). Elements read:
            [7] R [m]: main-rotor radius
            [9] N_b [1]: number of main-rotor blades
            [10] c [m]: main-rotor blade chord
            [11] a_0 [1/rad]: main-rotor blade lift-curve slope
            [12] theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
            [13] delta_0 [1]: blade profile-drag coefficient at zero thrust
            [14] delta_2 [1]: delta = delta_0 + delta_2 C_T^2
            [15] I_beta [kg*m^2]: blade flap moment of inertia about the hinge
            [16] M_beta [kg*m]: first mass moment of a blade about the hinge
            [17] K_beta [N*m/rad]: centre-spring flap stiffness per blade
            [18] e [m]: flap-hinge offset from the shaft axis (0: centre spring)
            [22] s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
        out: (6,) float64, written: (C_T, C_H, C_Y, C_Q, L_h [N m], M_h [N m])

    Operations after cse: 3298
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
    Omega = rotor_in[20]  # rotor_speed [rad/s]
    rho = rotor_in[21]  # air_density [kg/m^3]
    R = params[7]  # rotor_radius [m]
    N_b = params[9]  # blade_count [1]
    c = params[10]  # blade_chord [m]
    a_0 = params[11]  # lift_curve_slope [1/rad]
    theta_tw = params[12]  # blade_twist [rad]
    delta_0 = params[13]  # profile_drag [1]
    delta_2 = params[14]  # profile_drag_thrust_factor [1]
    I_beta = params[15]  # blade_flap_inertia [kg*m^2]
    M_beta = params[16]  # blade_mass_moment [kg*m]
    K_beta = params[17]  # hub_stiffness [N*m/rad]
    e = params[18]  # hinge_offset [m]
    s_Omega = params[22]  # rotation_sense [1]
    tmp0 = 1.0/(math.pi)
    tmp1 = 1.0/(R)
    tmp2 = N_b*c
    tmp3 = tmp0*tmp2
    tmp4 = tmp1*tmp3
    tmp5 = a_0*tmp4
    tmp6 = (1.0/4.0)*tmp5
    tmp7 = lambda_0*tmp6
    tmp8 = (1.0/6.0)*tmp5
    tmp9 = beta_0_p*tmp8
    tmp10 = (R*R)
    tmp11 = 1.0/(tmp10)
    tmp12 = (R*R*R)
    tmp13 = 1.0/(tmp12)
    tmp14 = (e*e)
    tmp15 = (mu_x*mu_x)
    tmp16 = (mu_y*mu_y)
    tmp17 = a_0*tmp3
    tmp18 = (1.0/4.0)*tmp17
    tmp19 = tmp13*tmp14
    tmp20 = mu_z*tmp19
    tmp21 = tmp18*tmp20
    tmp22 = (1.0/6.0)*theta_0
    tmp23 = (R*R*R*R)
    tmp24 = 1.0/(tmp23)
    tmp25 = (e*e*e)
    tmp26 = tmp24*tmp25
    tmp27 = tmp17*tmp26
    tmp28 = tmp22*tmp27
    tmp29 = (1.0/8.0)*tmp4
    tmp30 = a_0*tmp29
    tmp31 = mu_x*tmp30
    tmp32 = R**(-5.0)
    tmp33 = (e*e*e*e)
    tmp34 = tmp32*tmp33
    tmp35 = (1.0/8.0)*tmp3
    tmp36 = a_0*theta_tw
    tmp37 = tmp35*tmp36
    tmp38 = tmp34*tmp37
    tmp39 = (1.0/12.0)*beta_0_p
    tmp40 = tmp27*tmp39
    tmp41 = a_0*c
    tmp42 = tmp0*tmp41
    tmp43 = (1.0/4.0)*tmp42
    tmp44 = N_b*beta_1c
    tmp45 = e*tmp11
    tmp46 = tmp44*tmp45
    tmp47 = mu_x*tmp46
    tmp48 = tmp43*tmp47
    tmp49 = tmp18*tmp45
    tmp50 = theta_0*tmp49
    tmp51 = tmp18*tmp19
    tmp52 = mu_x*theta_1s
    tmp53 = beta_1c_p*mu_y
    tmp54 = N_b*s_Omega
    tmp55 = tmp1*tmp54
    tmp56 = (1.0/8.0)*tmp42
    tmp57 = tmp55*tmp56
    tmp58 = mu_x*tmp19
    tmp59 = a_0*tmp35
    tmp60 = tmp58*tmp59
    tmp61 = tmp19*tmp37
    tmp62 = mu_y*tmp19
    tmp63 = beta_1s*tmp54
    tmp64 = tmp43*tmp63
    tmp65 = mu_y*theta_1c
    tmp66 = tmp14*tmp54
    tmp67 = tmp13*tmp66
    tmp68 = tmp65*tmp67
    tmp69 = tmp56*tmp67
    tmp70 = mu_x*p_bar_h
    tmp71 = (1.0/4.0)*N_b*a_0*beta_0_p*c*e*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*beta_1c*c*mu_x*tmp0*tmp13*tmp14 + (1.0/4.0)*N_b*a_0*beta_1c_p*c*e*mu_y*s_Omega*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*beta_1s*c*e*mu_y*s_Omega*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*beta_1s_p*c*e*mu_x*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*c*lambda_0*tmp0*tmp13*tmp14 + (1.0/8.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*tmp0*tmp13*tmp14 + (1.0/8.0)*N_b*a_0*c*lambda_1s*mu_x*tmp0*tmp13*tmp14 + (1.0/8.0)*N_b*a_0*c*mu_x*p_bar_h*s_Omega*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*c*mu_x*theta_1s*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*mu_y*q_bar_h*s_Omega*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*c*mu_y*s_Omega*theta_1c*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*c*mu_z*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp0*tmp1*tmp15 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp0*tmp1*tmp16 + (1.0/6.0)*N_b*a_0*c*theta_0*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp0*tmp1*tmp15 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp0*tmp1*tmp16 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp0*tmp1 - beta_1s_p*tmp31 - beta_1s_p*tmp60 - lambda_1c*mu_y*tmp57 - lambda_1s*tmp31 - mu_y*q_bar_h*tmp69 - tmp15*tmp50 - tmp15*tmp61 - tmp16*tmp50 - tmp16*tmp61 - tmp21 - tmp28 - tmp38 - tmp40 - tmp43*tmp68 - tmp48 - tmp51*tmp52 - tmp53*tmp57 - tmp53*tmp69 - tmp62*tmp64 - tmp69*tmp70 - tmp7 - tmp9
    tmp72 = delta_0 + delta_2*(tmp71*tmp71)
    tmp73 = (1.0/4.0)*tmp72
    tmp74 = tmp4*tmp73
    tmp75 = mu_z*tmp42
    tmp76 = tmp1*tmp44
    tmp77 = (3.0/8.0)*tmp76
    tmp78 = tmp42*tmp76
    tmp79 = c*tmp36
    tmp80 = tmp0*tmp79
    tmp81 = (1.0/8.0)*tmp80
    tmp82 = tmp76*tmp81
    tmp83 = theta_1s*tmp30
    tmp84 = (1.0/12.0)*tmp5
    tmp85 = beta_0*q_bar_h
    tmp86 = beta_0*tmp84
    tmp87 = theta_1c*tmp86
    tmp88 = (1.0/4.0)*tmp78
    tmp89 = mu_z*tmp6
    tmp90 = (beta_0*beta_0)
    tmp91 = (beta_1c*beta_1c)
    tmp92 = tmp39*tmp5
    tmp93 = theta_0*tmp84
    tmp94 = beta_1s_p*tmp93
    tmp95 = lambda_1s*tmp93
    tmp96 = (1.0/16.0)*tmp5
    tmp97 = theta_tw*tmp96
    tmp98 = beta_1s_p*tmp97
    tmp99 = lambda_1s*tmp97
    tmp100 = lambda_0*tmp42
    tmp101 = (1.0/2.0)*tmp44
    tmp102 = beta_0_p*tmp42
    tmp103 = tmp17*tmp45
    tmp104 = beta_1s_p*tmp103
    tmp105 = (1.0/2.0)*tmp104
    tmp106 = tmp101*tmp45
    tmp107 = beta_1s*tmp5
    tmp108 = mu_y*p_bar_h
    tmp109 = (5.0/8.0)*tmp102
    tmp110 = beta_0*tmp16
    tmp111 = (1.0/2.0)*tmp110
    tmp112 = beta_0_p*beta_1s_p
    tmp113 = (1.0/2.0)*tmp17
    tmp114 = (1.0/2.0)*mu_z
    tmp115 = theta_1c*tmp110
    tmp116 = theta_0*tmp16
    tmp117 = lambda_0*tmp51
    tmp118 = mu_x*theta_0
    tmp119 = p_bar_h*tmp55
    tmp120 = (1.0/4.0)*tmp75
    tmp121 = tmp45*tmp59
    tmp122 = beta_0*beta_1c_p
    tmp123 = beta_0*beta_1s
    tmp124 = tmp44*tmp56
    tmp125 = beta_0_p*tmp26
    tmp126 = beta_0_p*theta_1s
    tmp127 = (1.0/8.0)*tmp78
    tmp128 = beta_1s_p*theta_0
    tmp129 = tmp19*tmp59
    tmp130 = lambda_0*theta_1s
    tmp131 = theta_tw*tmp30
    tmp132 = mu_z*tmp131
    tmp133 = (1.0/12.0)*tmp27
    tmp134 = beta_0*lambda_1c
    tmp135 = (1.0/12.0)*tmp104
    tmp136 = lambda_1s*tmp133
    tmp137 = theta_0*tmp42
    tmp138 = (1.0/12.0)*tmp137
    tmp139 = (1.0/16.0)*tmp91
    tmp140 = mu_x*tmp103
    tmp141 = tmp17*tmp34
    tmp142 = (1.0/16.0)*tmp141
    tmp143 = lambda_1s*theta_tw*tmp142
    tmp144 = tmp17*tmp58
    tmp145 = (beta_1s*beta_1s)
    tmp146 = (1.0/16.0)*tmp145
    tmp147 = (1.0/16.0)*tmp80
    tmp148 = beta_1s_p*mu_x
    tmp149 = (1.0/32.0)*tmp78
    tmp150 = lambda_1s*tmp149
    tmp151 = (1.0/32.0)*tmp5
    tmp152 = mu_x*tmp151
    tmp153 = beta_1c_p*beta_1s
    tmp154 = beta_1s*tmp152
    tmp155 = theta_1c*tmp152
    tmp156 = beta_0_p*tmp49
    tmp157 = (1.0/4.0)*tmp100
    tmp158 = (1.0/6.0)*tmp27
    tmp159 = (1.0/6.0)*tmp102
    tmp160 = beta_0_p*theta_0
    tmp161 = tmp46*tmp56
    tmp162 = (1.0/8.0)*tmp100
    tmp163 = tmp19*tmp44
    tmp164 = lambda_0*tmp131
    tmp165 = tmp20*tmp59
    tmp166 = beta_0*theta_1c*tmp133
    tmp167 = theta_tw*tmp92
    tmp168 = (1.0/12.0)*tmp46
    tmp169 = (1.0/24.0)*beta_1c_p
    tmp170 = beta_0*tmp27
    tmp171 = (1.0/24.0)*beta_1s
    tmp172 = (1.0/24.0)*tmp27
    tmp173 = (1.0/24.0)*tmp44
    tmp174 = tmp137*tmp26
    tmp175 = tmp173*tmp34
    tmp176 = (1.0/48.0)*tmp141
    tmp177 = beta_1s_p*tmp176
    tmp178 = (3.0/32.0)*tmp5
    tmp179 = tmp178*tmp52
    tmp180 = s_Omega*tmp78
    tmp181 = (5.0/32.0)*tmp180
    tmp182 = mu_y*q_bar_h
    tmp183 = mu_y*tmp55
    tmp184 = (3.0/4.0)*beta_0
    tmp185 = tmp184*tmp75
    tmp186 = beta_0*tmp183
    tmp187 = (3.0/8.0)*tmp186
    tmp188 = (3.0/16.0)*tmp52
    tmp189 = (3.0/32.0)*tmp17
    tmp190 = tmp189*tmp19
    tmp191 = tmp119*tmp42
    tmp192 = (3.0/32.0)*tmp52
    tmp193 = (1.0/4.0)*tmp80
    tmp194 = beta_0_p*tmp43
    tmp195 = tmp45*tmp54
    tmp196 = tmp194*tmp195
    tmp197 = s_Omega*tmp65
    tmp198 = lambda_0*mu_x
    tmp199 = p_bar_h*tmp67
    tmp200 = beta_0_p*mu_x
    tmp201 = tmp37*tmp45
    tmp202 = s_Omega*tmp127
    tmp203 = beta_1s*mu_y*tmp202
    tmp204 = tmp1*tmp63
    tmp205 = mu_y*tmp204
    tmp206 = (1.0/16.0)*tmp42
    tmp207 = tmp206*tmp52
    tmp208 = beta_1c_p*theta_1c
    tmp209 = (1.0/16.0)*tmp140
    tmp210 = beta_1s*theta_1c
    tmp211 = tmp44*tmp58
    tmp212 = (1.0/32.0)*tmp42
    tmp213 = beta_1s_p*tmp212
    tmp214 = (1.0/32.0)*tmp144
    tmp215 = beta_1s*tmp214
    tmp216 = theta_1c*tmp214
    tmp217 = q_bar_h*tmp55
    tmp218 = theta_1s*tmp42
    tmp219 = (1.0/32.0)*tmp218
    tmp220 = mu_y*tmp219
    tmp221 = tmp43*tmp46
    tmp222 = mu_z*tmp50
    tmp223 = tmp16*tmp163
    tmp224 = tmp20*tmp37
    tmp225 = p_bar_h*tmp54
    tmp226 = tmp39*tmp42
    tmp227 = tmp226*tmp26
    tmp228 = tmp138*tmp26
    tmp229 = tmp206*tmp47
    tmp230 = (1.0/16.0)*tmp210
    tmp231 = tmp147*tmp34
    tmp232 = beta_0_p*theta_tw
    tmp233 = tmp172*tmp232
    tmp234 = lambda_1s*tmp212
    tmp235 = tmp55*tmp65
    tmp236 = tmp17*tmp62
    tmp237 = p_bar_h*tmp236
    tmp238 = (1.0/32.0)*theta_1c
    tmp239 = tmp100*tmp184
    tmp240 = tmp42*tmp46
    tmp241 = beta_1s_p*tmp19
    tmp242 = lambda_1c*mu_y
    tmp243 = beta_1s_p*mu_y
    tmp244 = tmp204*tmp42
    tmp245 = (7.0/32.0)*tmp244
    tmp246 = lambda_1s*mu_y
    tmp247 = beta_0*tmp42
    tmp248 = mu_x*mu_y
    tmp249 = s_Omega*tmp247*tmp248
    tmp250 = tmp45*tmp63
    tmp251 = (7.0/16.0)*tmp42
    tmp252 = tmp62*tmp63
    tmp253 = (7.0/32.0)*tmp42
    tmp254 = tmp252*tmp253
    tmp255 = lambda_1c*s_Omega
    tmp256 = tmp44*tmp62
    tmp257 = (5.0/32.0)*tmp42
    tmp258 = tmp256*tmp257
    tmp259 = mu_y*tmp195
    tmp260 = tmp102*tmp184
    tmp261 = beta_0*tmp43*tmp55
    tmp262 = mu_y*tmp52
    tmp263 = tmp204*tmp81
    tmp264 = tmp195*tmp53
    tmp265 = (1.0/16.0)*theta_1s
    tmp266 = tmp265*tmp42
    tmp267 = mu_y*tmp45
    tmp268 = tmp267*tmp63
    tmp269 = beta_1s_p*tmp54
    tmp270 = tmp269*tmp45
    tmp271 = p_bar_h*s_Omega
    tmp272 = tmp212*tmp271
    tmp273 = beta_0*mu_y
    tmp274 = tmp26*tmp54
    tmp275 = beta_1s*mu_y
    tmp276 = tmp219*tmp67
    tmp277 = (3.0/8.0)*tmp273
    tmp278 = s_Omega*theta_1c
    tmp279 = s_Omega*tmp258
    tmp280 = tmp58*tmp63
    tmp281 = mu_y*tmp30
    tmp282 = tmp120*tmp55
    tmp283 = mu_y*theta_0
    tmp284 = theta_1c*tmp55
    tmp285 = (1.0/12.0)*beta_0
    tmp286 = tmp218*tmp285*tmp55
    tmp287 = tmp138*tmp55
    tmp288 = lambda_1c*tmp287
    tmp289 = tmp147*tmp55
    tmp290 = lambda_1c*tmp289
    tmp291 = beta_1s*tmp151
    tmp292 = theta_1s*tmp151
    tmp293 = beta_0*mu_x
    tmp294 = (1.0/2.0)*beta_1c_p*tmp195
    tmp295 = (1.0/2.0)*tmp63
    tmp296 = mu_x*tmp55
    tmp297 = theta_1s*tmp15
    tmp298 = tmp120*tmp67
    tmp299 = tmp204*tmp43
    tmp300 = tmp56*tmp63
    tmp301 = (1.0/8.0)*tmp75
    tmp302 = theta_1c*tmp67
    tmp303 = lambda_1s*tmp54
    tmp304 = tmp285*tmp42
    tmp305 = tmp26*tmp304
    tmp306 = q_bar_h*tmp54
    tmp307 = s_Omega*tmp173
    tmp308 = (1.0/24.0)*tmp102*tmp274
    tmp309 = tmp169*tmp174*tmp54
    tmp310 = (1.0/32.0)*tmp236
    tmp311 = tmp212*tmp52
    tmp312 = tmp311*tmp55
    tmp313 = tmp148*tmp212
    tmp314 = (1.0/48.0)*tmp34
    tmp315 = tmp314*tmp54
    tmp316 = tmp247*tmp55
    tmp317 = (3.0/32.0)*tmp236
    tmp318 = mu_x*tmp180
    tmp319 = s_Omega*tmp15
    tmp320 = s_Omega*tmp47
    tmp321 = tmp311*tmp67
    tmp322 = mu_x*tmp195
    tmp323 = tmp29*tmp72
    tmp324 = (lambda_0*lambda_0)
    tmp325 = (mu_z*mu_z)
    tmp326 = (beta_0_p*beta_0_p)
    tmp327 = tmp35*tmp72
    tmp328 = (beta_1c_p*beta_1c_p)
    tmp329 = (beta_1s_p*beta_1s_p)
    tmp330 = (lambda_1c*lambda_1c)
    tmp331 = (lambda_1s*lambda_1s)
    tmp332 = (p_bar_h*p_bar_h)
    tmp333 = (q_bar_h*q_bar_h)
    tmp334 = lambda_0*tmp5
    tmp335 = tmp15*tmp91
    tmp336 = tmp145*tmp16
    tmp337 = (1.0/3.0)*beta_0_p
    tmp338 = theta_0*tmp8
    tmp339 = beta_1c_p*tmp30
    tmp340 = beta_1s*tmp30
    tmp341 = beta_1s_p*lambda_1s
    tmp342 = tmp30*tmp90
    tmp343 = tmp19*tmp91
    tmp344 = tmp19*tmp327
    tmp345 = theta_1c*tmp96
    tmp346 = tmp151*tmp16
    tmp347 = tmp15*tmp151
    tmp348 = (1.0/3.0)*tmp103
    tmp349 = (1.0/6.0)*tmp103
    tmp350 = lambda_1c*q_bar_h
    tmp351 = theta_1s*tmp96
    tmp352 = (1.0/24.0)*tmp141
    tmp353 = beta_0_p*tmp103
    tmp354 = mu_x*tmp8
    tmp355 = beta_0*tmp108
    tmp356 = beta_0_p*tmp158
    tmp357 = (1.0/6.0)*tmp240
    tmp358 = q_bar_h*tmp349
    tmp359 = (1.0/12.0)*tmp103
    tmp360 = theta_1c*tmp142
    tmp361 = tmp175*tmp42
    tmp362 = lambda_1c*tmp352
    tmp363 = theta_1s*tmp149
    tmp364 = tmp43*tmp44
    tmp365 = lambda_1c*tmp349
    tmp366 = p_bar_h*tmp57
    tmp367 = tmp129*tmp90
    tmp368 = q_bar_h*tmp352
    tmp369 = (1.0/32.0)*tmp17
    tmp370 = tmp16*tmp369
    tmp371 = tmp15*tmp19*tmp369
    tmp372 = e**5.0
    tmp373 = mu_x*tmp158
    tmp374 = p_bar_h*tmp42
    tmp375 = beta_0_p*tmp52
    tmp376 = theta_0*tmp148
    tmp377 = mu_x*tmp133
    tmp378 = mu_x*tmp44
    tmp379 = (1.0/12.0)*tmp80
    tmp380 = tmp34*tmp379
    tmp381 = theta_tw*tmp148
    tmp382 = mu_x*tmp49
    tmp383 = (1.0/6.0)*tmp316
    tmp384 = theta_0*tmp56
    tmp385 = (1.0/24.0)*tmp269
    tmp386 = s_Omega*tmp44
    tmp387 = tmp242*tmp54
    tmp388 = mu_y*tmp63
    tmp389 = tmp228*tmp54
    tmp390 = (1.0/16.0)*tmp65
    tmp391 = tmp231*tmp54
    tmp392 = (1.0/2.0)*K_beta
    tmp393 = 1.0/(I_beta)
    tmp394 = (Omega*Omega)
    tmp395 = q_bar_h*tmp394
    tmp396 = tmp393*tmp395
    tmp397 = (M_beta*M_beta)*tmp66
    tmp398 = M_beta*e
    tmp399 = tmp393*tmp398
    tmp400 = tmp394*tmp398*(K_beta*tmp393/tmp394 + tmp399 + 1.0)
    tmp401 = rho*tmp33
    tmp402 = (1.0/12.0)*tmp401
    tmp403 = p_bar_h*tmp394
    tmp404 = a_0*tmp2
    tmp405 = tmp403*tmp404
    tmp406 = rho*tmp12
    tmp407 = e*tmp406
    tmp408 = (1.0/12.0)*tmp407
    tmp409 = tmp394*tmp41
    tmp410 = tmp402*tmp409
    tmp411 = tmp401*tmp409
    tmp412 = theta_1s*tmp54
    tmp413 = tmp394*tmp404
    tmp414 = tmp407*tmp413
    tmp415 = (1.0/8.0)*tmp273
    tmp416 = rho*tmp10
    tmp417 = tmp409*tmp416
    tmp418 = tmp417*tmp66
    tmp419 = (1.0/8.0)*tmp418
    tmp420 = tmp408*tmp409
    tmp421 = mu_x*tmp54
    tmp422 = tmp394*tmp79
    tmp423 = (1.0/6.0)*tmp422
    tmp424 = tmp401*tmp423
    tmp425 = rho*tmp413
    tmp426 = R*tmp25
    tmp427 = tmp425*tmp426
    tmp428 = (1.0/8.0)*tmp14
    tmp429 = tmp416*tmp428
    tmp430 = tmp386*tmp409
    tmp431 = tmp429*tmp430
    tmp432 = tmp15*tmp412
    tmp433 = tmp407*tmp409
    tmp434 = (1.0/4.0)*tmp418
    tmp435 = (1.0/4.0)*tmp433
    tmp436 = mu_z*tmp421
    tmp437 = tmp118*tmp54
    tmp438 = tmp407*tmp423
    tmp439 = beta_1s*tmp413
    tmp440 = (1.0/8.0)*tmp439
    tmp441 = tmp248*tmp407
    tmp442 = mu_x*tmp65
    tmp443 = tmp16*tmp407
    tmp444 = (1.0/16.0)*tmp430
    tmp445 = tmp319*tmp44
    tmp446 = (1.0/16.0)*tmp417
    tmp447 = tmp14*tmp446
    tmp448 = tmp409*tmp54
    tmp449 = tmp265*tmp448
    tmp450 = M_beta*tmp393
    tmp451 = (1.0/48.0)*tmp372
    tmp452 = tmp450*tmp451
    tmp453 = rho*tmp452
    tmp454 = tmp409*tmp453
    tmp455 = rho*tmp426
    tmp456 = (1.0/4.0)*tmp409
    tmp457 = tmp435*tmp54
    tmp458 = mu_z*tmp434
    tmp459 = (1.0/8.0)*tmp200
    tmp460 = tmp448*tmp455
    tmp461 = tmp429*tmp439
    tmp462 = tmp413*tmp442
    tmp463 = (1.0/16.0)*tmp445
    tmp464 = tmp16*tmp386
    tmp465 = tmp16*tmp265
    tmp466 = rho*tmp451
    tmp467 = (s_Omega*s_Omega)
    tmp468 = tmp393*tmp403
    tmp469 = M_beta*tmp404
    tmp470 = tmp467*tmp468*tmp469
    tmp471 = (3.0/16.0)*tmp297
    tmp472 = tmp14*tmp406
    tmp473 = (1.0/6.0)*tmp472
    tmp474 = tmp450*tmp473
    tmp475 = (1.0/8.0)*tmp450
    tmp476 = tmp25*tmp417
    tmp477 = tmp475*tmp476
    tmp478 = (1.0/12.0)*tmp472
    tmp479 = tmp406*tmp450
    tmp480 = tmp479*tmp66
    tmp481 = tmp409*tmp480
    tmp482 = (1.0/12.0)*tmp481
    tmp483 = tmp23*tmp399
    tmp484 = rho*tmp483
    tmp485 = (1.0/16.0)*tmp484
    tmp486 = tmp409*tmp485
    tmp487 = tmp444*tmp484
    tmp488 = tmp421*tmp422
    tmp489 = (1.0/24.0)*tmp450
    tmp490 = rho*tmp372*tmp489
    tmp491 = tmp450*tmp476
    tmp492 = (1.0/4.0)*tmp491
    tmp493 = tmp456*tmp480
    tmp494 = mu_z*tmp493
    tmp495 = tmp423*tmp480
    tmp496 = tmp428*tmp479
    tmp497 = tmp413*tmp496
    tmp498 = tmp273*tmp467
    tmp499 = (1.0/8.0)*tmp484
    tmp500 = tmp448*tmp499
    tmp501 = tmp477*tmp54
    tmp502 = tmp409*tmp484
    tmp503 = tmp39*tmp421
    tmp504 = tmp450*tmp472
    tmp505 = (1.0/32.0)*tmp445
    tmp506 = tmp22*tmp502
    tmp507 = tmp409*tmp499
    tmp508 = R*tmp450
    tmp509 = tmp411*tmp508
    tmp510 = tmp410*tmp508
    tmp511 = tmp425*tmp483
    tmp512 = tmp285*tmp511
    tmp513 = tmp401*tmp413
    tmp514 = R*tmp489*tmp513
    tmp515 = (1.0/32.0)*tmp16
    tmp516 = tmp412*tmp515
    tmp517 = (3.0/32.0)*tmp432
    tmp518 = tmp467*tmp496
    tmp519 = (1.0/16.0)*tmp439
    tmp520 = tmp484*tmp519
    tmp521 = tmp248*tmp467
    tmp522 = tmp25*tmp416
    tmp523 = tmp450*tmp522
    tmp524 = mu_x*tmp390*tmp467
    tmp525 = tmp413*tmp523
    tmp526 = tmp402*tmp404
    tmp527 = tmp394*tmp526
    tmp528 = beta_1c_p*tmp413
    tmp529 = tmp395*tmp404
    tmp530 = tmp408*tmp413
    tmp531 = theta_1c*tmp414
    tmp532 = (3.0/16.0)*tmp16
    tmp533 = (1.0/8.0)*tmp293
    tmp534 = tmp15*tmp519
    tmp535 = tmp14*tmp416
    tmp536 = (1.0/16.0)*tmp15
    tmp537 = lambda_1c*tmp425
    tmp538 = mu_y*tmp54
    tmp539 = tmp16*tmp519
    tmp540 = theta_1c*tmp413
    tmp541 = tmp535*tmp540
    tmp542 = tmp396*tmp469
    tmp543 = theta_1c*tmp425
    tmp544 = beta_0_p*mu_y
    tmp545 = mu_z*tmp538
    tmp546 = lambda_0*mu_y
    tmp547 = tmp450*tmp528
    tmp548 = tmp450*tmp478
    tmp549 = (1.0/16.0)*tmp483
    tmp550 = (1.0/8.0)*tmp538
    tmp551 = beta_0_p*tmp550
    tmp552 = tmp504*tmp540
    tmp553 = (1.0/32.0)*tmp439
    tmp554 = tmp15*tmp553
    tmp555 = tmp16*tmp553
    tmp556 = tmp15*tmp238
    tmp557 = (3.0/32.0)*tmp16
    tmp558 = tmp39*tmp538
    tmp559 = tmp25*tmp446*tmp450
    tmp560 = tmp52*tmp538
    out[0] = tmp71  # C_T
    out[1] = beta_0_p*tmp105 + beta_0_p*tmp88 + beta_1c_p*tmp155 + beta_1c_p*tmp279 + beta_1c_p*tmp86 + beta_1s*tmp103*tmp111 + (7.0/32.0)*beta_1s*tmp237 + beta_1s*tmp86 - beta_1s_p*tmp117 + beta_1s_p*tmp179 + beta_1s_p*tmp21 + beta_1s_p*tmp229 + beta_1s_p*tmp254 - beta_1s_p*tmp7 + beta_1s_p*tmp89 - beta_1s_p*tmp9 + lambda_0*tmp105 - lambda_0*tmp37*tmp58 + lambda_0*tmp83 - lambda_1c*tmp154 + lambda_1c*tmp155 + lambda_1c*tmp183*tmp219 + lambda_1c*tmp215 - lambda_1c*tmp216 - lambda_1c*tmp220*tmp67 + lambda_1c*tmp86 + lambda_1s*tmp117 + lambda_1s*tmp156 + lambda_1s*tmp179 - lambda_1s*tmp190*tmp52 - lambda_1s*tmp21 - lambda_1s*tmp254 - lambda_1s*tmp40 - lambda_1s*tmp7 + lambda_1s*tmp89 - lambda_1s*tmp9 - mu_x*tmp132 - mu_x*tmp150 + mu_x*tmp164 + mu_x*tmp167 + mu_x*tmp222 + mu_x*tmp224 + mu_x*tmp233 + mu_x*tmp74 + mu_y*tmp280*tmp81 - mu_z*tmp83 - p_bar_h*tmp151*tmp65 - p_bar_h*tmp196 + q_bar_h*tmp154 - q_bar_h*tmp155 - q_bar_h*tmp215 + q_bar_h*tmp216 + q_bar_h*tmp279 + s_Omega*tmp149*tmp70 + s_Omega*tmp161*tmp275 - 5.0/16.0*s_Omega*tmp240*tmp53 - theta_0*tmp136 + theta_0*tmp161 + theta_1s*tmp165 - theta_1s*tmp205*tmp56 + theta_1s*tmp92 - theta_tw*tmp135 + theta_tw*tmp177 + tmp1*tmp101*tmp249 - tmp100*tmp106 + tmp100*tmp77 + tmp101*tmp102*tmp19 + tmp102*tmp187 + tmp102*tmp277*tmp67 - tmp104*tmp114 - tmp104*tmp188 - tmp106*tmp249 + tmp106*tmp75 - 7.0/32.0*tmp107*tmp108 - tmp107*tmp111 - tmp109*tmp46 - tmp112*tmp113*tmp19 + tmp112*tmp158 + tmp115*tmp49 - tmp115*tmp6 + tmp116*tmp221 - tmp116*tmp88 - tmp118*tmp156 - tmp118*tmp205*tmp43 + tmp118*tmp267*tmp64 + tmp118*tmp7 - tmp118*tmp89 - tmp119*tmp120 - tmp119*tmp138 - tmp119*tmp147 + tmp119*tmp157 + tmp119*tmp159 + tmp120*tmp199 - tmp121*tmp122 - tmp121*tmp123 - tmp121*tmp126 - tmp121*tmp128 - tmp124*tmp125 - tmp124*tmp20 + tmp126*tmp172 - tmp127*tmp52 + tmp128*tmp172 - tmp129*tmp130 - tmp133*tmp134 + tmp133*tmp85 - tmp137*tmp187 + tmp137*tmp277*tmp67 - tmp139*tmp140 - tmp139*tmp144 + tmp140*tmp146 - tmp143 - tmp144*tmp146 + tmp144*tmp230 - tmp148*tmp149 - tmp152*tmp153 + tmp153*tmp209 - tmp153*tmp214 - tmp157*tmp199 - tmp16*tmp82 + tmp160*tmp31 + tmp160*tmp60 + tmp162*tmp163 - tmp163*tmp207 + tmp166 + tmp168*tmp80 + tmp169*tmp170 + tmp170*tmp171 + tmp173*tmp174 + tmp175*tmp80 - tmp181*tmp182 + tmp181*tmp242 + tmp181*tmp53 + tmp182*tmp276 - tmp183*tmp185 + tmp183*tmp239 + tmp185*tmp259 - tmp186*tmp193 + tmp188*tmp240 + tmp189*tmp241*tmp52 - tmp191*tmp192 + tmp192*tmp199*tmp42 + tmp193*tmp273*tmp274 + tmp195*tmp273*tmp43*tmp52 + (1.0/16.0)*tmp197*tmp240 - tmp197*tmp88 - tmp198*tmp50 - tmp200*tmp201 - tmp203 - tmp206*tmp270*tmp65 - tmp208*tmp209 + tmp208*tmp214 - tmp209*tmp210 - tmp211*tmp213 + tmp211*tmp234 - tmp211*tmp272 + tmp213*tmp235 + tmp213*tmp68 - tmp217*tmp220 + (3.0/16.0)*tmp218*tmp252 + tmp219*tmp53*tmp55 - tmp22*tmp78 + tmp223*tmp81 + tmp225*tmp227 + tmp225*tmp228 + tmp225*tmp231 + tmp234*tmp235 - tmp234*tmp68 + tmp237*tmp238 - tmp239*tmp259 + tmp243*tmp245 - tmp243*tmp250*tmp251 + tmp245*tmp246 - tmp248*tmp263 - tmp255*tmp258 + (3.0/16.0)*tmp256*tmp278*tmp42 - tmp259*tmp260 - tmp261*tmp262 - tmp264*tmp266 - tmp266*tmp268 + tmp276*tmp53 - tmp3*tmp58*tmp73 + tmp31*tmp90 + tmp31*tmp91 - tmp60*tmp90 - tmp75*tmp77 - tmp82 - tmp84*tmp85 - tmp87 + tmp94 + tmp95 + tmp98 + tmp99  # C_H
    out[2] = (3.0/8.0)*N_b*a_0*beta_0*beta_0_p*c*mu_x*s_Omega*tmp0*tmp1 + (3.0/8.0)*N_b*a_0*beta_0*beta_0_p*c*mu_x*s_Omega*tmp0*tmp13*tmp14 + (1.0/8.0)*N_b*a_0*beta_0*beta_1c*c*e*s_Omega*tmp0*tmp11 + (1.0/2.0)*N_b*a_0*beta_0*beta_1c*c*s_Omega*tmp0*tmp1*tmp15 + (1.0/2.0)*N_b*a_0*beta_0*beta_1s*c*e*mu_x*mu_y*tmp0*tmp11 + (1.0/12.0)*N_b*a_0*beta_0*beta_1s_p*c*s_Omega*tmp0*tmp1 + (1.0/24.0)*N_b*a_0*beta_0*beta_1s_p*c*s_Omega*tmp0*tmp24*tmp25 + (1.0/4.0)*N_b*a_0*beta_0*c*e*mu_x*mu_y*theta_1c*tmp0*tmp11 + (3.0/4.0)*N_b*a_0*beta_0*c*e*mu_x*mu_z*s_Omega*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*beta_0*c*e*s_Omega*theta_1s*tmp0*tmp11*tmp15 + (3.0/4.0)*N_b*a_0*beta_0*c*lambda_0*mu_x*s_Omega*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_0*c*lambda_1s*s_Omega*tmp0*tmp1 + (3.0/8.0)*N_b*a_0*beta_0*c*mu_x*s_Omega*theta_0*tmp0*tmp13*tmp14 + (1.0/4.0)*N_b*a_0*beta_0*c*mu_x*s_Omega*theta_tw*tmp0*tmp24*tmp25 + (1.0/12.0)*N_b*a_0*beta_0*c*p_bar_h*tmp0*tmp24*tmp25 + (1.0/12.0)*N_b*a_0*beta_0*c*s_Omega*theta_1s*tmp0*tmp24*tmp25 + (1.0/6.0)*N_b*a_0*beta_0_p*beta_1c_p*c*s_Omega*tmp0*tmp1 + (1.0/2.0)*N_b*a_0*beta_0_p*beta_1c_p*c*s_Omega*tmp0*tmp13*tmp14 + (1.0/4.0)*N_b*a_0*beta_0_p*beta_1s*c*s_Omega*tmp0*tmp1 + (1.0/2.0)*N_b*a_0*beta_0_p*beta_1s*c*s_Omega*tmp0*tmp13*tmp14 + (1.0/4.0)*N_b*a_0*beta_0_p*c*e*mu_y*theta_0*tmp0*tmp11 + (1.0/8.0)*N_b*a_0*beta_0_p*c*e*mu_y*theta_tw*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*beta_0_p*c*e*q_bar_h*s_Omega*tmp0*tmp11 + (1.0/8.0)*N_b*a_0*beta_0_p*c*e*s_Omega*theta_1c*tmp0*tmp11 + (1.0/6.0)*N_b*a_0*beta_0_p*c*lambda_1c*s_Omega*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*beta_0_p*c*lambda_1c*s_Omega*tmp0*tmp24*tmp25 + (7.0/32.0)*N_b*a_0*beta_1c*beta_1c_p*c*mu_x*s_Omega*tmp0*tmp1 + (7.0/32.0)*N_b*a_0*beta_1c*beta_1c_p*c*mu_x*s_Omega*tmp0*tmp13*tmp14 + (1.0/8.0)*N_b*a_0*beta_1c*beta_1s*c*mu_x*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c*beta_1s_p*c*e*mu_y*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*beta_1c*c*e*mu_x*mu_y*theta_0*tmp0*tmp11 + (7.0/32.0)*N_b*a_0*beta_1c*c*lambda_1c*mu_x*s_Omega*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*beta_1c*c*lambda_1s*mu_y*tmp0*tmp13*tmp14 + (1.0/8.0)*N_b*a_0*beta_1c*c*mu_x*mu_y*theta_tw*tmp0*tmp13*tmp14 + (7.0/32.0)*N_b*a_0*beta_1c*c*mu_x*q_bar_h*s_Omega*tmp0*tmp13*tmp14 + (3.0/16.0)*N_b*a_0*beta_1c*c*mu_x*s_Omega*theta_1c*tmp0*tmp13*tmp14 + (1.0/32.0)*N_b*a_0*beta_1c*c*mu_y*p_bar_h*s_Omega*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*beta_1c*c*mu_y*theta_1s*tmp0*tmp13*tmp14 + (1.0/16.0)*N_b*a_0*beta_1c_p*beta_1s*c*e*mu_y*tmp0*tmp11 + (1.0/16.0)*N_b*a_0*beta_1c_p*c*e*mu_x*s_Omega*theta_1s*tmp0*tmp11 + (3.0/16.0)*N_b*a_0*beta_1c_p*c*e*mu_y*theta_1c*tmp0*tmp11 + (1.0/2.0)*N_b*a_0*beta_1c_p*c*e*mu_z*s_Omega*tmp0*tmp11 + (1.0/8.0)*N_b*a_0*beta_1c_p*c*e*s_Omega*theta_0*tmp0*tmp11 + (1.0/12.0)*N_b*a_0*beta_1c_p*c*e*s_Omega*theta_tw*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*beta_1c_p*c*lambda_0*s_Omega*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*beta_1c_p*c*lambda_0*s_Omega*tmp0*tmp13*tmp14 + (5.0/32.0)*N_b*a_0*beta_1s*beta_1s_p*c*mu_x*s_Omega*tmp0*tmp1 + (5.0/32.0)*N_b*a_0*beta_1s*beta_1s_p*c*mu_x*s_Omega*tmp0*tmp13*tmp14 + (1.0/16.0)*N_b*a_0*beta_1s*c*e*mu_x*s_Omega*theta_1s*tmp0*tmp11 + (3.0/16.0)*N_b*a_0*beta_1s*c*e*mu_y*theta_1c*tmp0*tmp11 + (1.0/2.0)*N_b*a_0*beta_1s*c*e*mu_z*s_Omega*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*beta_1s*c*e*s_Omega*theta_0*tmp0*tmp11*tmp15 + (1.0/8.0)*N_b*a_0*beta_1s*c*e*s_Omega*theta_0*tmp0*tmp11 + (1.0/12.0)*N_b*a_0*beta_1s*c*e*s_Omega*theta_tw*tmp0*tmp11 + (3.0/8.0)*N_b*a_0*beta_1s*c*lambda_0*s_Omega*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*beta_1s*c*lambda_0*s_Omega*tmp0*tmp13*tmp14 + (1.0/32.0)*N_b*a_0*beta_1s*c*lambda_1c*mu_y*tmp0*tmp13*tmp14 + (5.0/32.0)*N_b*a_0*beta_1s*c*lambda_1s*mu_x*s_Omega*tmp0*tmp1 + (5.0/32.0)*N_b*a_0*beta_1s*c*mu_x*p_bar_h*tmp0*tmp13*tmp14 + (3.0/16.0)*N_b*a_0*beta_1s*c*mu_x*s_Omega*theta_1s*tmp0*tmp13*tmp14 + (1.0/32.0)*N_b*a_0*beta_1s*c*mu_y*q_bar_h*tmp0*tmp1 + (1.0/24.0)*N_b*a_0*beta_1s*c*s_Omega*theta_0*tmp0*tmp24*tmp25 + (1.0/8.0)*N_b*a_0*beta_1s*c*s_Omega*theta_tw*tmp0*tmp13*tmp14*tmp15 + (1.0/24.0)*N_b*a_0*beta_1s*c*s_Omega*theta_tw*tmp0*tmp32*tmp33 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*e*mu_x*s_Omega*theta_1c*tmp0*tmp11 + (1.0/16.0)*N_b*a_0*beta_1s_p*c*e*mu_y*theta_1s*tmp0*tmp11 + (1.0/4.0)*N_b*a_0*c*e*lambda_0*mu_y*theta_0*tmp0*tmp11 + (1.0/16.0)*N_b*a_0*c*e*mu_y*tmp0*tmp11*tmp145 + (1.0/4.0)*N_b*a_0*c*lambda_0*lambda_1c*s_Omega*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*lambda_0*mu_y*theta_tw*tmp0*tmp13*tmp14 + (1.0/4.0)*N_b*a_0*c*lambda_0*q_bar_h*s_Omega*tmp0*tmp13*tmp14 + (1.0/8.0)*N_b*a_0*c*lambda_0*s_Omega*theta_1c*tmp0*tmp13*tmp14 + (1.0/32.0)*N_b*a_0*c*lambda_1c*mu_x*s_Omega*theta_1s*tmp0*tmp13*tmp14 + (3.0/32.0)*N_b*a_0*c*lambda_1c*mu_y*theta_1c*tmp0*tmp13*tmp14 + (1.0/4.0)*N_b*a_0*c*lambda_1c*mu_z*s_Omega*tmp0*tmp13*tmp14 + (1.0/12.0)*N_b*a_0*c*lambda_1c*s_Omega*theta_0*tmp0*tmp24*tmp25 + (1.0/16.0)*N_b*a_0*c*lambda_1c*s_Omega*theta_tw*tmp0*tmp32*tmp33 + (1.0/32.0)*N_b*a_0*c*lambda_1s*mu_x*s_Omega*theta_1c*tmp0*tmp13*tmp14 + (1.0/32.0)*N_b*a_0*c*lambda_1s*mu_y*theta_1s*tmp0*tmp13*tmp14 + (1.0/32.0)*N_b*a_0*c*mu_x*p_bar_h*theta_1c*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*c*mu_x*q_bar_h*s_Omega*theta_1s*tmp0*tmp1 + (1.0/4.0)*N_b*a_0*c*mu_y*mu_z*theta_0*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*mu_y*mu_z*theta_tw*tmp0*tmp1 + (1.0/32.0)*N_b*a_0*c*mu_y*p_bar_h*s_Omega*theta_1s*tmp0*tmp1 + (3.0/32.0)*N_b*a_0*c*mu_y*q_bar_h*theta_1c*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*mu_y*tmp0*tmp13*tmp14*tmp145 + (1.0/8.0)*N_b*a_0*c*mu_y*tmp0*tmp13*tmp14*tmp90 + (1.0/16.0)*N_b*a_0*c*mu_y*tmp0*tmp13*tmp14*tmp91 + (1.0/4.0)*N_b*a_0*c*mu_z*q_bar_h*s_Omega*tmp0*tmp1 + (1.0/8.0)*N_b*a_0*c*mu_z*s_Omega*theta_1c*tmp0*tmp1 + (1.0/12.0)*N_b*a_0*c*q_bar_h*s_Omega*theta_0*tmp0*tmp1 + (1.0/16.0)*N_b*a_0*c*q_bar_h*s_Omega*theta_tw*tmp0*tmp1 + (1.0/4.0)*N_b*c*mu_y*tmp0*tmp13*tmp14*tmp72 - beta_0*tmp193*tmp296 - beta_0*tmp270*tmp56 - beta_1c_p*tmp159*tmp274 - beta_1c_p*tmp251*tmp320 - beta_1c_p*tmp282 - beta_1c_p*tmp287 - beta_1c_p*tmp289 - beta_1c_p*tmp298 - beta_1c_p*tmp312 - beta_1c_p*tmp315*tmp80 - beta_1c_p*tmp321 - beta_1s*q_bar_h*tmp310 - beta_1s*tmp320*tmp56 - beta_1s_p*theta_1s*tmp310 - lambda_1c*mu_y*tmp291 - lambda_1c*tmp157*tmp67 - lambda_1c*tmp178*tmp65 - lambda_1c*tmp196 - lambda_1c*tmp282 - lambda_1c*tmp312 - lambda_1s*tmp257*tmp280 - mu_x*theta_1c*tmp202 - mu_x*tmp234*tmp284 - mu_y*tmp103*tmp139 - 1.0/2.0*mu_y*tmp107*tmp293 - mu_y*tmp118*tmp88 - mu_y*tmp150 - mu_y*tmp164 - mu_y*tmp167 - mu_y*tmp222 - mu_y*tmp224 - mu_y*tmp233 - mu_y*tmp240*tmp265 - mu_y*tmp74 - p_bar_h*tmp216 - p_bar_h*tmp86 - q_bar_h*theta_1c*tmp317 - q_bar_h*tmp298 - 7.0/32.0*q_bar_h*tmp318 - q_bar_h*tmp321 - theta_0*tmp15*tmp299 - theta_1c*tmp178*tmp53 - theta_1c*tmp308 - tmp100*tmp294 - tmp100*tmp295*tmp45 - tmp102*tmp294 - tmp106*tmp247*tmp319 - 5.0/32.0*tmp107*tmp70 - tmp108*tmp276 - tmp109*tmp250 - 3.0/8.0*tmp118*tmp316 - tmp125*tmp300 - tmp145*tmp281 - 5.0/16.0*tmp148*tmp250*tmp42 - tmp149*tmp243 - tmp15*tmp263 - tmp153*tmp310 - tmp157*tmp217 - tmp159*tmp217 - tmp160*tmp281 - tmp160*tmp59*tmp62 - tmp162*tmp284 - tmp180*tmp285 - tmp185*tmp296 - tmp20*tmp300 - 3.0/8.0*tmp204*tmp75 - tmp208*tmp317 - tmp210*tmp281 - tmp211*tmp253*tmp255 - tmp213*tmp256 - tmp22*tmp244 - tmp226*tmp284 - tmp227*tmp306 - tmp228*tmp306 - tmp229*tmp278 - tmp230*tmp236 - tmp231*tmp306 - tmp239*tmp322 - tmp243*tmp292 - tmp246*tmp292 - tmp247*tmp26*tmp307 - tmp248*tmp82 - tmp256*tmp272 - tmp260*tmp322 - tmp261*tmp297 - tmp263 - tmp281*tmp90 - tmp283*tmp7 - tmp284*tmp313 - tmp286 - tmp288 - tmp290 - tmp291*tmp53 - tmp293*tmp6*tmp65 - tmp299*tmp52 - tmp301*tmp302 - tmp302*tmp313 - tmp303*tmp305 - tmp309  # C_Y
    out[3] = -beta_0*tmp195*tmp243*tmp43 - beta_0_p*tmp195*tmp56*tmp65 - beta_0_p*tmp201 + beta_0_p*tmp48 + beta_1c_p*tmp345 - beta_1c_p*tmp358 - beta_1c_p*tmp362 + beta_1c_p*tmp365 + beta_1c_p*tmp368 - beta_1s*tmp339 + beta_1s*tmp345 - beta_1s*tmp358 - beta_1s*tmp362 + beta_1s*tmp365 + beta_1s*tmp368 + beta_1s_p*tmp127 - 1.0/3.0*beta_1s_p*tmp240 + beta_1s_p*tmp351 - beta_1s_p*tmp361 + beta_1s_p*tmp366 - lambda_0*tmp113*tmp20 - lambda_0*tmp129*tmp52 - lambda_0*tmp28 + lambda_0*tmp338 + (1.0/2.0)*lambda_0*tmp353 - lambda_0*tmp356 - lambda_0*tmp38 - lambda_1c*tmp339 - lambda_1c*tmp340 + lambda_1c*tmp345 - lambda_1c*tmp360 + lambda_1s*tmp127 - lambda_1s*tmp141*tmp265 + lambda_1s*tmp351 - lambda_1s*tmp357 + lambda_1s*tmp361 + lambda_1s*tmp366 + mu_x*tmp120*tmp76 - mu_x*tmp143 - mu_x*tmp166 - mu_x*tmp20*tmp364 + mu_x*tmp203 + mu_x*tmp87 + mu_x*tmp94 + mu_x*tmp95 + mu_x*tmp98 + mu_x*tmp99 - mu_y*tmp138*tmp217 - mu_y*tmp147*tmp217 + mu_y*tmp20*tmp64 + mu_y*tmp218*tmp274*tmp285 - mu_y*tmp286 + mu_y*tmp288 + mu_y*tmp290 - mu_y*tmp305*tmp386 + mu_y*tmp309 - mu_z*theta_1s*tmp31 + mu_z*tmp28 + mu_z*tmp337*tmp5 - mu_z*tmp338 + mu_z*tmp356 + mu_z*tmp38 - p_bar_h*tmp202 - p_bar_h*tmp303*tmp34*tmp56 + q_bar_h*tmp339 + q_bar_h*tmp340 - q_bar_h*tmp345 + q_bar_h*tmp360 - s_Omega*tmp124*tmp275*tmp58 + s_Omega*tmp221*tmp273 - theta_1s*tmp135 + theta_1s*tmp177 + tmp114*tmp334 - tmp114*tmp353 - tmp118*tmp124*tmp26 - tmp118*tmp136 - tmp120*tmp205 - tmp121*tmp375 - tmp121*tmp376 - tmp122*tmp354 - tmp122*tmp377 + tmp122*tmp382 - tmp123*tmp354 - tmp123*tmp377 + tmp123*tmp382 - tmp129*tmp145 - tmp129*tmp328 - tmp129*tmp329 + tmp130*tmp31 - tmp132 - tmp134*tmp354 + tmp134*tmp373 + tmp142*tmp330 + tmp142*tmp331 + tmp142*tmp332 + tmp142*tmp333 + tmp145*tmp176 - tmp145*tmp347 + tmp145*tmp349 + tmp145*tmp371 - tmp145*tmp96 - tmp15*tmp163*tmp219 + tmp15*tmp323 - tmp15*tmp342 - tmp15*tmp344 + tmp15*tmp363 + tmp15*tmp367 + tmp153*tmp348 + tmp153*tmp352 - tmp153*tmp51 + tmp157*tmp205 + tmp157*tmp211 - tmp157*tmp252 + tmp158*tmp355 + tmp159*tmp205 + tmp16*tmp323 - tmp16*tmp342 - tmp16*tmp344 - tmp16*tmp363 + tmp16*tmp367 + tmp160*tmp30 + tmp160*tmp352 + tmp162*tmp235 - tmp162*tmp68 + tmp164 + tmp165*tmp52 + tmp168*tmp218 + tmp172*tmp375 + tmp172*tmp376 + tmp176*tmp208 + tmp176*tmp210 + tmp176*tmp328 + tmp176*tmp329 + tmp176*tmp381 + tmp176*tmp91 - tmp178*tmp335 - tmp178*tmp336 - 1.0/6.0*tmp180*tmp273 + tmp182*tmp389 + tmp182*tmp391 + tmp19*tmp210*tmp370 + tmp190*tmp335 + tmp190*tmp336 - tmp191*tmp265 - tmp194*tmp268 - tmp197*tmp206*tmp211 - tmp198*tmp88 - 1.0/6.0*tmp200*tmp78 + tmp207*tmp252 - tmp208*tmp359 - tmp210*tmp346 + tmp210*tmp347 - tmp210*tmp359 - tmp210*tmp371 - tmp218*tmp314*tmp44 + tmp219*tmp223 - tmp22*tmp353 + tmp225*tmp266*tmp34 + tmp226*tmp235 - tmp227*tmp378 + tmp227*tmp388 - tmp228*tmp387 - tmp231*tmp387 + (1.0/10.0)*tmp232*tmp5 - tmp235*tmp301 + tmp241*tmp364 + tmp243*tmp274*tmp304 + tmp243*tmp383 - 1.0/16.0*tmp244*tmp262 - 1.0/6.0*tmp246*tmp247*tmp274 + tmp246*tmp383 - tmp250*tmp283*tmp56 + tmp26*tmp283*tmp300 - tmp264*tmp379 - tmp264*tmp384 - tmp265*tmp78 - tmp268*tmp379 - 1.0/6.0*tmp270*tmp374 + tmp271*tmp357 - tmp271*tmp361 + tmp287*tmp53 - tmp287*tmp70 + tmp289*tmp53 - tmp289*tmp70 - tmp30*tmp326 - tmp30*tmp341 + tmp30*tmp350 + tmp301*tmp68 + tmp308*tmp65 + tmp315*tmp53*tmp80 + tmp318*tmp390 + tmp323 + tmp324*tmp51 - tmp324*tmp6 + tmp325*tmp51 - tmp325*tmp6 + tmp326*tmp348 + tmp326*tmp352 - tmp326*tmp51 - tmp327*tmp34 + tmp328*tmp349 - tmp328*tmp96 + tmp329*tmp349 - tmp329*tmp96 - tmp330*tmp96 - tmp331*tmp96 - tmp332*tmp96 - tmp333*tmp96 - tmp334*tmp337 - tmp34*tmp350*tmp59 + tmp34*tmp374*tmp385 + tmp341*tmp349 - tmp341*tmp352 + tmp343*tmp370 - tmp343*tmp59 - tmp346*tmp91 + tmp349*tmp91 + tmp354*tmp85 - tmp355*tmp8 - tmp359*tmp381 - tmp373*tmp85 - tmp378*tmp380 + tmp379*tmp47 + tmp380*tmp388 + tmp384*tmp47 + tmp389*tmp70 + tmp391*tmp70 + tmp52*tmp92 - tmp91*tmp96 + (1.0/40.0)*tmp17*tmp232*tmp372/R**6.0  # C_Q
    out[4] = -beta_1s_p*tmp419 + (1.0/6.0)*beta_1s_p*tmp481 + lambda_1s*tmp482 + mu_x*tmp458 - mu_x*tmp494 - mu_x*tmp495 + mu_y*tmp467*tmp512 - theta_1s*tmp482 - tmp118*tmp493 - tmp16*tmp444*tmp504 - tmp198*tmp434 + tmp198*tmp457 + tmp198*tmp493 - tmp198*tmp500 - tmp198*tmp501 - tmp200*tmp434 - tmp200*tmp492*tmp54 + tmp200*tmp493 - tmp248*tmp439*tmp518 + tmp248*tmp461 + tmp269*tmp420 + tmp269*tmp454 - tmp269*tmp477 - tmp269*tmp486 - tmp295*tmp400 - tmp303*tmp410 + tmp303*tmp420 - tmp303*tmp454 - tmp303*tmp486 - tmp307*tmp411 + tmp385*tmp411 - tmp386*tmp420 + tmp386*tmp477 - tmp392*tmp63 - tmp396*tmp397 + tmp402*tmp405 - tmp405*tmp408 + tmp405*tmp467*tmp485 + tmp409*tmp463*tmp504 + tmp410*tmp412 - tmp412*tmp420 + tmp412*tmp454 - tmp414*tmp415 - 1.0/8.0*tmp414*tmp442 + tmp415*tmp427 + tmp418*tmp465 + tmp418*tmp471 + tmp421*tmp424 - tmp421*tmp438 + tmp421*tmp506 + tmp429*tmp462 - tmp430*tmp453 - tmp430*tmp474 + tmp430*tmp484*tmp515 + tmp431 - 3.0/16.0*tmp432*tmp433 + tmp433*tmp459*tmp54 + tmp433*tmp463 - tmp435*tmp436 - tmp435*tmp437 + tmp436*tmp477 + tmp436*tmp507 + tmp437*tmp455*tmp456 + tmp437*tmp510 - tmp440*tmp441 - tmp443*tmp444 - tmp443*tmp449 - tmp445*tmp447 + tmp447*tmp464 + tmp449*tmp484 + tmp459*tmp460 - tmp462*tmp518 + (1.0/32.0)*tmp464*tmp491 - tmp465*tmp481 + tmp466*tmp470 - tmp470*tmp478 - tmp471*tmp481 + tmp487 + tmp488*tmp490 + tmp488*tmp499 - tmp491*tmp505 + tmp491*tmp516 + tmp491*tmp517 - tmp497*tmp498 + tmp498*tmp514 - tmp502*tmp503 - tmp502*tmp505 + tmp502*tmp516 + tmp502*tmp517 + tmp503*tmp509 + tmp511*tmp524 + tmp519*tmp521*tmp523 + tmp520*tmp521 + tmp524*tmp525  # L_h
    out[5] = -beta_0_p*tmp492*tmp538 + lambda_1c*tmp413*tmp548 - lambda_1c*tmp527 + lambda_1c*tmp530 - mu_x*tmp512 + mu_y*tmp458 - mu_y*tmp494 - mu_y*tmp495 + theta_1c*tmp527 - theta_1c*tmp530 - tmp101*tmp400 + tmp169*tmp513 + tmp171*tmp513 - tmp248*tmp386*tmp559 + tmp248*tmp430*tmp496 - tmp248*tmp431 - tmp248*tmp487 - tmp262*tmp406*tmp409*tmp475*tmp66 + tmp262*tmp419 - tmp283*tmp457 + (1.0/4.0)*tmp283*tmp460 - tmp283*tmp493 + tmp283*tmp510*tmp54 + tmp293*tmp497 - tmp293*tmp514 - tmp392*tmp44 + tmp395*tmp526 + tmp397*tmp468 + tmp407*tmp534 + tmp408*tmp439 + tmp408*tmp528 - tmp408*tmp529 + tmp409*tmp455*tmp551 + tmp414*tmp533 + tmp422*tmp484*tmp550 + tmp422*tmp490*tmp538 + tmp424*tmp538 - tmp427*tmp533 - tmp429*tmp528 + (1.0/8.0)*tmp430*tmp441 - tmp433*tmp52*tmp550 + tmp433*tmp551 - tmp434*tmp544 - tmp434*tmp546 - tmp435*tmp545 - tmp438*tmp538 + tmp439*tmp453 + tmp439*tmp474 - tmp440*tmp523 - tmp443*tmp519 - tmp452*tmp537 + tmp452*tmp543 + tmp453*tmp528 + tmp457*tmp546 - tmp461 + tmp466*tmp542 + tmp473*tmp547 + tmp477*tmp545 - tmp478*tmp542 + tmp483*tmp543*tmp557 - tmp484*tmp554 + tmp484*tmp555 - tmp485*tmp528 + tmp485*tmp529 + tmp486*tmp560 + tmp493*tmp544 + tmp493*tmp546 - tmp500*tmp546 - tmp501*tmp546 - tmp502*tmp558 + tmp504*tmp534 - tmp504*tmp539 + tmp506*tmp538 + tmp507*tmp545 + tmp509*tmp558 + tmp511*tmp556 - tmp520 - 1.0/8.0*tmp522*tmp547 + tmp523*tmp540*tmp557 - tmp523*tmp554 + tmp523*tmp555 + tmp525*tmp556 - tmp531*tmp532 - tmp531*tmp536 + tmp532*tmp541 - tmp532*tmp552 - tmp534*tmp535 + tmp535*tmp539 + tmp536*tmp541 - tmp536*tmp552 - tmp537*tmp549 - tmp540*tmp548 + tmp543*tmp549 + tmp559*tmp560  # M_h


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
        residual: (4,) float64, written: (flap equations x 3, inflow equation)
        jacobian: (4, 4) float64, written: d residual / d (beta_0, beta_1c, beta_1s, lambda_0)

    Operations after cse: 1068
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
    tmp14 = (e*e*e)
    tmp15 = R*tmp10*tmp14
    tmp16 = (1.0/8.0)*mu_x
    tmp17 = (R*R*R)
    tmp18 = tmp1*tmp17*tmp9
    tmp19 = tmp16*tmp18
    tmp20 = -tmp13 + tmp15*tmp16 + tmp19
    tmp21 = mu_y*s_Omega
    tmp22 = (1.0/8.0)*tmp21
    tmp23 = (1.0/8.0)*tmp18
    tmp24 = tmp21*tmp23
    tmp25 = (1.0/4.0)*a_0*c*mu_y*rho*s_Omega*tmp0*tmp5*tmp7 - tmp15*tmp22 - tmp24
    tmp26 = (R*R*R*R)
    tmp27 = tmp10*tmp26
    tmp28 = (1.0/6.0)*tmp27
    tmp29 = (1.0/8.0)*tmp27
    tmp30 = theta_0*tmp29
    tmp31 = theta_tw*tmp27
    tmp32 = (e*e*e*e)
    tmp33 = tmp10*tmp32
    tmp34 = (1.0/24.0)*tmp33
    tmp35 = (1.0/4.0)*tmp18
    tmp36 = mu_x*tmp28
    tmp37 = (mu_x*mu_x)
    tmp38 = (mu_y*mu_y)
    tmp39 = (1.0/12.0)*tmp15
    tmp40 = (1.0/12.0)*tmp31
    tmp41 = 1.0/(R)
    tmp42 = tmp21*tmp28
    tmp43 = theta_0*tmp37
    tmp44 = tmp11*tmp5
    tmp45 = (1.0/8.0)*tmp44
    tmp46 = theta_0*tmp38
    tmp47 = mu_x*tmp39
    tmp48 = p_bar_h*s_Omega
    tmp49 = mu_x*tmp27
    tmp50 = tmp21*tmp27
    tmp51 = (1.0/24.0)*tmp15
    tmp52 = theta_tw*tmp51
    tmp53 = tmp21*tmp39
    tmp54 = mu_x*tmp35
    tmp55 = tmp36 + tmp47 - tmp54
    tmp56 = mu_x*tmp21
    tmp57 = tmp29*tmp56
    tmp58 = tmp21*tmp54
    tmp59 = tmp16*tmp44
    tmp60 = tmp21*tmp59
    tmp61 = tmp3 + tmp57 - tmp58 + tmp60
    tmp62 = (1.0/3.0)*tmp18
    tmp63 = (1.0/16.0)*tmp27
    tmp64 = tmp38*tmp63
    tmp65 = tmp37*tmp63
    tmp66 = (1.0/16.0)*tmp44
    tmp67 = tmp38*tmp66
    tmp68 = tmp37*tmp66
    tmp69 = -tmp23*tmp37 + tmp23*tmp38 - tmp64 + tmp65 - tmp67 + tmp68
    tmp70 = tmp12 + tmp29 - tmp34 - tmp62 + tmp69
    tmp71 = 2.0*tmp48
    tmp72 = theta_1c*tmp29
    tmp73 = (1.0/6.0)*tmp18
    tmp74 = (3.0/16.0)*tmp27
    tmp75 = theta_1c*tmp38
    tmp76 = (1.0/3.0)*theta_0
    tmp77 = (1.0/4.0)*tmp50
    tmp78 = (1.0/4.0)*tmp21
    tmp79 = (1.0/12.0)*tmp33
    tmp80 = (3.0/16.0)*tmp44
    tmp81 = (1.0/2.0)*tmp18
    tmp82 = tmp21*tmp81
    tmp83 = tmp12*tmp21
    tmp84 = (1.0/6.0)*theta_0
    tmp85 = tmp15*tmp84
    tmp86 = theta_1s*tmp29
    tmp87 = p_bar_h_p*s_Omega
    tmp88 = (1.0/4.0)*a_0*c*e*mu_y*rho*s_Omega*tmp0*tmp17 - tmp42 - tmp53
    tmp89 = -tmp12 - tmp29 + tmp34 + tmp62 + tmp69
    tmp90 = tmp3 - tmp57 + tmp58 - tmp60
    tmp91 = (1.0/4.0)*tmp49
    tmp92 = (1.0/4.0)*mu_x
    tmp93 = theta_1s*tmp37
    tmp94 = mu_x*tmp81
    tmp95 = theta_1c*tmp21
    tmp96 = (lambda_0*lambda_0)
    tmp97 = (R_over_h*R_over_h)
    tmp98 = tmp37 + tmp38
    tmp99 = tmp96 + tmp98
    tmp100 = tmp97/tmp99
    tmp101 = -1.0/16.0*tmp100*tmp96 + 1.0
    tmp102 = 1.0/(math.pi)
    tmp103 = N_b*tmp102*tmp8
    tmp104 = tmp103*tmp41
    tmp105 = (1.0/4.0)*tmp104
    tmp106 = 1.0/(tmp17)
    tmp107 = tmp103*tmp106
    tmp108 = tmp107*tmp6
    tmp109 = (1.0/8.0)*theta_tw
    tmp110 = 1.0/(tmp7)
    tmp111 = e*tmp103*tmp110
    tmp112 = tmp111*tmp92
    tmp113 = (1.0/4.0)*tmp111
    tmp114 = tmp107*tmp5
    tmp115 = tmp109*tmp114
    tmp116 = tmp108*tmp21
    tmp117 = (1.0/4.0)*N_b*a_0*beta_1c*c*mu_x*tmp102*tmp106*tmp5 + (1.0/4.0)*N_b*a_0*beta_1s*c*e*mu_y*s_Omega*tmp102*tmp110 + (1.0/4.0)*N_b*a_0*c*lambda_0*tmp102*tmp106*tmp5 + (1.0/8.0)*N_b*a_0*c*lambda_1c*mu_y*s_Omega*tmp102*tmp106*tmp5 + (1.0/8.0)*N_b*a_0*c*lambda_1s*mu_x*tmp102*tmp106*tmp5 + (1.0/8.0)*N_b*a_0*c*mu_x*p_bar_h*s_Omega*tmp102*tmp41 + (1.0/4.0)*N_b*a_0*c*mu_x*theta_1s*tmp102*tmp41 + (1.0/8.0)*N_b*a_0*c*mu_y*q_bar_h*s_Omega*tmp102*tmp41 + (1.0/4.0)*N_b*a_0*c*mu_y*s_Omega*theta_1c*tmp102*tmp41 + (1.0/4.0)*N_b*a_0*c*mu_z*tmp102*tmp41 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp102*tmp37*tmp41 + (1.0/4.0)*N_b*a_0*c*theta_0*tmp102*tmp38*tmp41 + (1.0/6.0)*N_b*a_0*c*theta_0*tmp102*tmp41 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp102*tmp37*tmp41 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp102*tmp38*tmp41 + (1.0/8.0)*N_b*a_0*c*theta_tw*tmp102*tmp41 - beta_1c*tmp112 - beta_1s*tmp116 - lambda_0*tmp105 - lambda_1c*tmp104*tmp22 - lambda_1s*tmp104*tmp16 - mu_x*theta_1s*tmp108 - mu_z*tmp108 - q_bar_h*tmp114*tmp22 - tmp103*tmp14*tmp84/tmp26 - tmp108*tmp95 - tmp113*tmp43 - tmp113*tmp46 - tmp114*tmp16*tmp48 - tmp115*tmp37 - tmp115*tmp38 - tmp103*tmp109*tmp32/R**5.0
    tmp118 = lambda_0 - mu_z
    tmp119 = math.sqrt((tmp118*tmp118) + tmp98)
    tmp120 = tmp96 + 1.0/1000000000000000000000000.0
    tmp121 = 1.0/(tmp120)
    tmp122 = lambda_0*mu_z*tmp121
    tmp123 = (tmp122 <= 2.0)
    tmp124 = (tmp122 >= 3.0)
    tmp125 = tmp122 - 2.0
    tmp126 = (tmp125*tmp125)
    tmp127 = 1.0 - ((0.0) if tmp123 else (1.0) if tmp124 else (-2.0*(tmp125*tmp125*tmp125) + 3.0*tmp126))
    tmp128 = (mu_z*mu_z) + 1.0/1000000000000000000000000.0
    tmp129 = tmp98/tmp128
    tmp130 = 1.0 - ((0.0) if (tmp129 <= 0.0) else (1.0) if (tmp129 >= 9.0/16.0) else ((256.0/27.0)*(tmp98*tmp98)/(tmp128*tmp128) - 8192.0/729.0*(tmp98*tmp98*tmp98)/(tmp128*tmp128*tmp128)))
    tmp131 = (tmp122 <= 3.0/20.0)
    tmp132 = (tmp122 >= 7.0/20.0)
    tmp133 = 5.0*tmp122 - 3.0/4.0
    tmp134 = (tmp133*tmp133)
    tmp135 = ((0.0) if tmp131 else (1.0) if tmp132 else (-2.0*(tmp133*tmp133*tmp133) + 3.0*tmp134))
    tmp136 = tmp130*tmp135
    tmp137 = tmp127*tmp136
    tmp138 = 1.0 - tmp137
    tmp139 = tmp119*tmp138
    tmp140 = tmp122 - 1.0
    tmp141 = (tmp122 < 1.0)
    tmp142 = ((2.0*(tmp140*tmp140)) if tmp141 else (0.0))
    tmp143 = 3.0*tmp122 + 1.0
    tmp144 = (tmp143*tmp143)
    tmp145 = tmp142 - 2.0/49.0*tmp144
    tmp146 = math.sqrt((tmp145*tmp145) + 1.0/2500.0)
    tmp147 = (1.0/2.0)*tmp142 + (1.0/49.0)*tmp144 + (1.0/2.0)*tmp146
    tmp148 = abs(lambda_0)
    tmp149 = tmp147*tmp148
    tmp150 = tmp137*tmp149
    tmp151 = 2.0*lambda_0
    tmp152 = mu_z*tmp96/(tmp120*tmp120)
    tmp153 = tmp127*tmp130*((0.0) if tmp131 or tmp132 else (3.0*tmp133*(10.0*mu_z*tmp121 - 20.0*tmp152) - 2.0*tmp134*(15.0*mu_z*tmp121 - 30.0*tmp152)))
    tmp154 = 2.0*mu_z*tmp121 - 4.0*tmp152
    tmp155 = ((0.0) if tmp123 or tmp124 else (3.0*tmp125*tmp154 - 2.0*tmp126*(3.0*mu_z*tmp121 - 6.0*tmp152)))
    tmp156 = (1.0/2.0)*tmp149
    tmp157 = (1.0/2.0)*tmp137
    tmp158 = ((2.0*tmp140*tmp154) if tmp141 else (0.0))
    tmp159 = tmp143*(6.0*mu_z*tmp121 - 12.0*tmp152)
    residual[0] = (1.0/12.0)*R*a_0*c*lambda_0*rho*tmp0*tmp14 + (1.0/24.0)*R*a_0*c*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp14 + (1.0/24.0)*R*a_0*c*lambda_1s*mu_x*rho*tmp0*tmp14 + (1.0/8.0)*a_0*c*e*mu_x*p_bar_h*rho*s_Omega*tmp0*tmp17 + (1.0/4.0)*a_0*c*e*mu_x*rho*theta_1s*tmp0*tmp17 + (1.0/8.0)*a_0*c*e*mu_y*q_bar_h*rho*s_Omega*tmp0*tmp17 + (1.0/4.0)*a_0*c*e*mu_y*rho*s_Omega*theta_1c*tmp0*tmp17 + (1.0/4.0)*a_0*c*e*mu_z*rho*tmp0*tmp17 + (1.0/4.0)*a_0*c*e*rho*theta_0*tmp0*tmp17*tmp37 + (1.0/4.0)*a_0*c*e*rho*theta_0*tmp0*tmp17*tmp38 + (1.0/6.0)*a_0*c*e*rho*theta_0*tmp0*tmp17 + (1.0/8.0)*a_0*c*e*rho*theta_tw*tmp0*tmp17*tmp37 + (1.0/8.0)*a_0*c*e*rho*theta_tw*tmp0*tmp17*tmp38 + (1.0/8.0)*a_0*c*e*rho*theta_tw*tmp0*tmp17 + (1.0/6.0)*a_0*c*lambda_0*rho*tmp0*tmp26 + (1.0/12.0)*a_0*c*lambda_1c*mu_y*rho*s_Omega*tmp0*tmp26 + (1.0/12.0)*a_0*c*lambda_1s*mu_x*rho*tmp0*tmp26 + beta_0*tmp4 + beta_1c*tmp20 + beta_1s*tmp25 - 1.0/40.0*e**5.0*theta_tw*tmp10*tmp41 - lambda_0*tmp35 - lambda_1c*tmp24 - lambda_1s*tmp19 - mu_x*tmp48*tmp51 - mu_z*tmp28 - mu_z*tmp39 - q_bar_h*tmp21*tmp51 - 1.0/12.0*q_bar_h*tmp50 - theta_0*tmp34 - theta_1c*tmp42 - theta_1c*tmp53 - theta_1s*tmp36 - theta_1s*tmp47 - tmp30*tmp37 - tmp30*tmp38 - tmp30 - 1.0/10.0*tmp31 - tmp37*tmp40 - tmp37*tmp52 - tmp38*tmp40 - tmp38*tmp52 - tmp43*tmp45 - tmp45*tmp46 - 1.0/12.0*tmp48*tmp49
    residual[1] = (1.0/4.0)*a_0*c*e*mu_x*mu_y*rho*s_Omega*theta_1s*tmp0*tmp17 + (1.0/2.0)*a_0*c*e*mu_y*mu_z*rho*s_Omega*tmp0*tmp17 + (1.0/2.0)*a_0*c*e*mu_y*rho*s_Omega*theta_0*tmp0*tmp17 + (1.0/3.0)*a_0*c*e*mu_y*rho*s_Omega*theta_tw*tmp0*tmp17 + (1.0/6.0)*a_0*c*e*q_bar_h*rho*tmp0*tmp17 + (1.0/8.0)*a_0*c*e*rho*theta_1c*tmp0*tmp17*tmp37 + (3.0/8.0)*a_0*c*e*rho*theta_1c*tmp0*tmp17*tmp38 + (1.0/6.0)*a_0*c*e*rho*theta_1c*tmp0*tmp17 + (1.0/4.0)*a_0*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp26 + (1.0/4.0)*a_0*c*lambda_0*mu_y*rho*s_Omega*tmp0*tmp5*tmp7 + (1.0/8.0)*a_0*c*lambda_1c*rho*tmp0*tmp26 + (1.0/24.0)*a_0*c*lambda_1c*rho*tmp0*tmp32 + beta_0*tmp55 + beta_1c*tmp61 + beta_1s*tmp70 - lambda_0*tmp82 - lambda_1c*tmp73 - mu_z*tmp77 - mu_z*tmp83 - q_bar_h*tmp29 - q_bar_h*tmp34 - q_bar_h_p*tmp2 - q_bar_h_p - theta_1c*tmp34 - theta_1c*tmp65 - theta_1c*tmp68 - theta_1s*tmp60 - theta_tw*tmp21*tmp79 - tmp2*tmp71 - tmp21*tmp85 - tmp31*tmp78 - tmp50*tmp76 - tmp56*tmp86 - tmp71 - tmp72 - tmp74*tmp75 - tmp75*tmp80
    residual[2] = 2.0*M_beta*e*q_bar_h*tmp0 + (1.0/4.0)*a_0*c*e*mu_x*mu_y*rho*s_Omega*theta_1c*tmp0*tmp17 + (1.0/2.0)*a_0*c*e*mu_x*mu_z*rho*tmp0*tmp17 + (1.0/2.0)*a_0*c*e*mu_x*rho*theta_0*tmp0*tmp17 + (1.0/3.0)*a_0*c*e*mu_x*rho*theta_tw*tmp0*tmp17 + (1.0/6.0)*a_0*c*e*p_bar_h*rho*s_Omega*tmp0*tmp17 + (3.0/8.0)*a_0*c*e*rho*theta_1s*tmp0*tmp17*tmp37 + (1.0/8.0)*a_0*c*e*rho*theta_1s*tmp0*tmp17*tmp38 + (1.0/6.0)*a_0*c*e*rho*theta_1s*tmp0*tmp17 + (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*tmp0*tmp26 + (1.0/4.0)*a_0*c*lambda_0*mu_x*rho*tmp0*tmp5*tmp7 + (1.0/8.0)*a_0*c*lambda_1s*rho*tmp0*tmp26 + (1.0/24.0)*a_0*c*lambda_1s*rho*tmp0*tmp32 + beta_0*tmp88 + beta_1c*tmp89 + beta_1s*tmp90 - lambda_0*tmp94 - lambda_1s*tmp73 - mu_x*theta_tw*tmp79 - mu_x*tmp85 - mu_z*tmp13 - mu_z*tmp91 + 2.0*q_bar_h - theta_1s*tmp34 - theta_1s*tmp64 - theta_1s*tmp67 - tmp2*tmp87 - tmp29*tmp48 - tmp31*tmp92 - tmp34*tmp48 - tmp49*tmp76 - tmp56*tmp72 - tmp59*tmp95 - tmp74*tmp93 - tmp80*tmp93 - tmp86 - tmp87
    residual[3] = -tmp101*tmp117 + tmp151*(tmp139 + (1.0/2.0)*tmp150)
    jacobian[0, 0] = tmp4
    jacobian[0, 1] = tmp20
    jacobian[0, 2] = tmp25
    jacobian[0, 3] = tmp28 - tmp35 + tmp39
    jacobian[1, 0] = tmp55
    jacobian[1, 1] = tmp61
    jacobian[1, 2] = tmp70
    jacobian[1, 3] = tmp77 - tmp82 + tmp83
    jacobian[2, 0] = tmp88
    jacobian[2, 1] = tmp89
    jacobian[2, 2] = tmp90
    jacobian[2, 3] = tmp13 + tmp91 - tmp94
    jacobian[3, 0] = 0.0
    jacobian[3, 1] = -tmp101*((1.0/4.0)*N_b*a_0*c*mu_x*tmp102*tmp106*tmp5 - tmp112)
    jacobian[3, 2] = -tmp101*(tmp111*tmp78 - tmp116)
    jacobian[3, 3] = -tmp101*((1.0/4.0)*N_b*a_0*c*tmp102*tmp106*tmp5 - tmp105) - tmp117*((1.0/8.0)*(lambda_0*lambda_0*lambda_0)*tmp97/(tmp99*tmp99) - 1.0/8.0*lambda_0*tmp100) + 2.0*tmp139 + tmp150 + tmp151*(tmp118*tmp138/tmp119 + tmp119*(tmp130*tmp135*tmp155 - tmp153) - tmp136*tmp155*tmp156 + tmp147*tmp157*(0.0 if lambda_0 == 0 else math.copysign(1, lambda_0)) + tmp148*tmp157*((1.0/4.0)*tmp145*(2.0*tmp158 - 4.0/49.0*tmp159)/tmp146 + (1.0/2.0)*tmp158 + (1.0/49.0)*tmp159) + tmp153*tmp156)
