# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module empennage)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""Padfield Sec. 3.2.3: horizontal tailplane and vertical fin, as lifting surfaces at their
positions, forces and moments in body axes about the cg."""

import math  # noqa: F401

from numba import njit

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"
SYMPY_VERSION = "1.14.0"

# Operations per function after common-subexpression elimination (with the stage
# kernels each calls).
OPERATION_COUNTS = {
    'empennage_loads': 191,
    'empennage_flow': 104,
}

# Row labels of the labelled outputs, by 'function.output': the runtime reads
# positions from here (never retyped).
OUTPUT_LABELS = {
    'empennage_loads.tailplane_out': ('X', 'Y', 'Z', 'L', 'M', 'N'),
    'empennage_loads.fin_out': ('X', 'Y', 'Z', 'L', 'M', 'N'),
    'empennage_flow.out': ('alpha_tp', 'beta_fn', 'downwash', 'immersion', 'q_tp', 'q_fn'),
}


@njit(cache=True, fastmath=True)
def empennage_loads(state, rotor_in, params, tailplane_out, fin_out):
    """Tailplane and fin forces and moments.

    Reference: Padfield Sec. 3.2.3 (lifting surfaces; flat plate beyond 40 deg)

    Args:
        state: (12,) float64; rigid-body state (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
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
            [183] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [184] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [185] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        tailplane_out: (6,) float64, written: tailplane (X, Y, Z [N], L, M, N [N m]) in body axes about the cg
        fin_out: (6,) float64, written: fin (X, Y, Z [N], L, M, N [N m]) in body axes about the cg

    Operations after cse: 191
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
    u_wE = params[183]  # wind_north_at_empennage [m/s]
    v_wE = params[184]  # wind_east_at_empennage [m/s]
    w_wE = params[185]  # wind_down_at_empennage [m/s]
    tmp0 = math.sin(Theta)
    tmp1 = math.cos(Psi)
    tmp2 = math.cos(Theta)
    tmp3 = tmp1*tmp2*u_wE
    tmp4 = math.sin(Psi)
    tmp5 = tmp2*tmp4*v_wE
    tmp6 = math.sin(gamma_s)
    tmp7 = lambda_0 - mu_z
    tmp8 = tmp7**8.0
    tmp9 = 1.0/(R)
    tmp10 = h_R - h_tp
    tmp11 = math.cos(gamma_s)
    tmp12 = -l_tp + x_cg
    tmp13 = tmp10*tmp11 - tmp12*tmp6
    tmp14 = Omega*R*k_tp*lambda_0*tmp8/(tmp8 + ((((mu_x*tmp13*tmp9 + tmp7*tmp9*(tmp10*tmp6 + tmp11*tmp12))*(mu_x*tmp13*tmp9 + tmp7*tmp9*(tmp10*tmp6 + tmp11*tmp12))) + (mu_y*mu_y)*(tmp13*tmp13)/(R*R))*(((mu_x*tmp13*tmp9 + tmp7*tmp9*(tmp10*tmp6 + tmp11*tmp12))*(mu_x*tmp13*tmp9 + tmp7*tmp9*(tmp10*tmp6 + tmp11*tmp12))) + (mu_y*mu_y)*(tmp13*tmp13)/(R*R))*(((mu_x*tmp13*tmp9 + tmp7*tmp9*(tmp10*tmp6 + tmp11*tmp12))*(mu_x*tmp13*tmp9 + tmp7*tmp9*(tmp10*tmp6 + tmp11*tmp12))) + (mu_y*mu_y)*(tmp13*tmp13)/(R*R))*(((mu_x*tmp13*tmp9 + tmp7*tmp9*(tmp10*tmp6 + tmp11*tmp12))*(mu_x*tmp13*tmp9 + tmp7*tmp9*(tmp10*tmp6 + tmp11*tmp12))) + (mu_y*mu_y)*(tmp13*tmp13)/(R*R))) + 1.0e-40)
    tmp15 = -h_tp*q + tmp0*w_wE + tmp14*tmp6 - tmp3 - tmp5 + u
    tmp16 = math.sin(Phi)
    tmp17 = tmp16*tmp4
    tmp18 = math.cos(Phi)
    tmp19 = tmp1*tmp18
    tmp20 = tmp1*tmp16
    tmp21 = tmp2*w_wE
    tmp22 = l_tp*q - tmp11*tmp14 - tmp18*tmp21 - u_wE*(tmp0*tmp19 + tmp17) - v_wE*(tmp0*tmp18*tmp4 - tmp20) + w
    tmp23 = math.sin(alpha_0tp)
    tmp24 = math.cos(alpha_0tp)
    tmp25 = tmp15*tmp23 + tmp22*tmp24
    tmp26 = tmp15*tmp24 - tmp22*tmp23
    tmp27 = (tmp25*tmp25) + (tmp26*tmp26)
    tmp28 = math.sqrt(tmp27 + math.exp(-tmp27))
    tmp29 = 0.76604444311897801*tmp28
    tmp30 = math.atan2(tmp25, ((tmp26) if (tmp26 > tmp29) else (tmp29)))
    tmp31 = 1.0/(tmp28)
    tmp32 = C_Ntp*tmp25*tmp31
    tmp33 = tmp26*tmp31
    tmp34 = 5.7587704831436314*tmp33 - 4.411474127809771
    tmp35 = (1.0/2.0)*rho
    tmp36 = S_tp*tmp35*((tmp15*tmp15) + (tmp22*tmp22))*(tmp32 + (a_tp*(c_tp3*(tmp30*tmp30*tmp30) + tmp30) - tmp32)*((1.0) if (tmp33 >= 0.93969262078590843) else (0.0) if (tmp33 <= 0.76604444311897801) else ((tmp34*tmp34*tmp34)*(-86.38155724715447*tmp33 + 6.0*(tmp34*tmp34) + 76.172111917146566))))
    tmp37 = -h_fn*q + tmp0*w_wE - tmp3 - tmp5 + u
    tmp38 = h_fn*p - l_fn*r - tmp16*tmp21 - u_wE*(tmp0*tmp20 - tmp18*tmp4) + v - v_wE*(tmp0*tmp17 + tmp19)
    tmp39 = math.sin(beta_0fn)
    tmp40 = math.cos(beta_0fn)
    tmp41 = tmp37*tmp39 + tmp38*tmp40
    tmp42 = tmp37*tmp40 - tmp38*tmp39
    tmp43 = (tmp41*tmp41) + (tmp42*tmp42)
    tmp44 = math.sqrt(tmp43 + math.exp(-tmp43))
    tmp45 = 0.76604444311897801*tmp44
    tmp46 = math.atan2(tmp41, ((tmp42) if (tmp42 > tmp45) else (tmp45)))
    tmp47 = 1.0/(tmp44)
    tmp48 = C_Nfn*tmp41*tmp47
    tmp49 = tmp42*tmp47
    tmp50 = 5.7587704831436314*tmp49 - 4.411474127809771
    tmp51 = S_fn*tmp35*((tmp37*tmp37) + (tmp38*tmp38))*(tmp48 + (a_fn*(c_fn3*(tmp46*tmp46*tmp46) + tmp46) - tmp48)*((1.0) if (tmp49 >= 0.93969262078590843) else (0.0) if (tmp49 <= 0.76604444311897801) else ((tmp50*tmp50*tmp50)*(-86.38155724715447*tmp49 + 6.0*(tmp50*tmp50) + 76.172111917146566))))
    tailplane_out[0] = 0.0  # X
    tailplane_out[1] = 0.0  # Y
    tailplane_out[2] = -tmp36  # Z
    tailplane_out[3] = 0.0  # L
    tailplane_out[4] = -l_tp*tmp36  # M
    tailplane_out[5] = 0.0  # N
    fin_out[0] = 0.0  # X
    fin_out[1] = -tmp51  # Y
    fin_out[2] = 0.0  # Z
    fin_out[3] = -h_fn*tmp51  # L
    fin_out[4] = 0.0  # M
    fin_out[5] = l_fn*tmp51  # N


@njit(cache=True, fastmath=True)
def empennage_flow(state, rotor_in, params, out):
    """Local flow at the tailplane and fin.

    Reference: Padfield Sec. 3.2.3 (lifting surfaces; flat plate beyond 40 deg)

    Args:
        state: (12,) float64; rigid-body state (layouts.STATE). Elements read:
            [0] u [m/s]: cg velocity along body x (forward)
            [1] v [m/s]: cg velocity along body y (starboard)
            [2] w [m/s]: cg velocity along body z (down)
            [3] p [rad/s]: body angular velocity about x
            [4] q [rad/s]: body angular velocity about y
            [5] r [rad/s]: body angular velocity about z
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
            [99] alpha_0tp [rad]: tailplane incidence to body x
            [100] l_tp [m]: distance of the tailplane aft of the cg
            [101] h_tp [m]: height of the tailplane above the cg
            [103] k_tp [1]: downwash at the tailplane / lambda_0 Omega R
            [107] beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
            [108] l_fn [m]: distance of the fin aft of the cg
            [109] h_fn [m]: height of the fin's centre of pressure above the cg
            [183] u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
            [184] v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
            [185] w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
        out: (6,) float64, written: (alpha_tp, beta_fn [rad], tailplane downwash [m/s], wake immersion, q_tp, q_fn [Pa])

    Operations after cse: 104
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
    alpha_0tp = params[99]  # tailplane_incidence [rad]
    l_tp = params[100]  # tailplane_arm [m]
    h_tp = params[101]  # tailplane_height [m]
    k_tp = params[103]  # tailplane_downwash_factor [1]
    beta_0fn = params[107]  # fin_incidence [rad]
    l_fn = params[108]  # fin_arm [m]
    h_fn = params[109]  # fin_height [m]
    u_wE = params[183]  # wind_north_at_empennage [m/s]
    v_wE = params[184]  # wind_east_at_empennage [m/s]
    w_wE = params[185]  # wind_down_at_empennage [m/s]
    tmp0 = math.sin(Phi)
    tmp1 = math.sin(Psi)
    tmp2 = tmp0*tmp1
    tmp3 = math.sin(Theta)
    tmp4 = math.cos(Phi)
    tmp5 = math.cos(Psi)
    tmp6 = tmp4*tmp5
    tmp7 = tmp0*tmp5
    tmp8 = math.cos(Theta)
    tmp9 = tmp8*w_wE
    tmp10 = math.cos(gamma_s)
    tmp11 = lambda_0 - mu_z
    tmp12 = tmp11**8.0
    tmp13 = 1.0/(R)
    tmp14 = h_R - h_tp
    tmp15 = -l_tp + x_cg
    tmp16 = math.sin(gamma_s)
    tmp17 = tmp10*tmp14 - tmp15*tmp16
    tmp18 = tmp12/(tmp12 + ((((mu_x*tmp13*tmp17 + tmp11*tmp13*(tmp10*tmp15 + tmp14*tmp16))*(mu_x*tmp13*tmp17 + tmp11*tmp13*(tmp10*tmp15 + tmp14*tmp16))) + (mu_y*mu_y)*(tmp17*tmp17)/(R*R))*(((mu_x*tmp13*tmp17 + tmp11*tmp13*(tmp10*tmp15 + tmp14*tmp16))*(mu_x*tmp13*tmp17 + tmp11*tmp13*(tmp10*tmp15 + tmp14*tmp16))) + (mu_y*mu_y)*(tmp17*tmp17)/(R*R))*(((mu_x*tmp13*tmp17 + tmp11*tmp13*(tmp10*tmp15 + tmp14*tmp16))*(mu_x*tmp13*tmp17 + tmp11*tmp13*(tmp10*tmp15 + tmp14*tmp16))) + (mu_y*mu_y)*(tmp17*tmp17)/(R*R))*(((mu_x*tmp13*tmp17 + tmp11*tmp13*(tmp10*tmp15 + tmp14*tmp16))*(mu_x*tmp13*tmp17 + tmp11*tmp13*(tmp10*tmp15 + tmp14*tmp16))) + (mu_y*mu_y)*(tmp17*tmp17)/(R*R))) + 1.0e-40)
    tmp19 = Omega*R*k_tp*lambda_0*tmp18
    tmp20 = l_tp*q - tmp10*tmp19 - tmp4*tmp9 - u_wE*(tmp2 + tmp3*tmp6) - v_wE*(tmp1*tmp3*tmp4 - tmp7) + w
    tmp21 = tmp5*tmp8*u_wE
    tmp22 = tmp1*tmp8*v_wE
    tmp23 = -h_tp*q + tmp16*tmp19 - tmp21 - tmp22 + tmp3*w_wE + u
    tmp24 = h_fn*p - l_fn*r - tmp0*tmp9 - u_wE*(-tmp1*tmp4 + tmp3*tmp7) + v - v_wE*(tmp2*tmp3 + tmp6)
    tmp25 = -h_fn*q - tmp21 - tmp22 + tmp3*w_wE + u
    tmp26 = (1.0/2.0)*rho
    out[0] = alpha_0tp + math.atan2(tmp20, tmp23)  # alpha_tp
    out[1] = beta_0fn + math.atan2(tmp24, tmp25)  # beta_fn
    out[2] = tmp19  # downwash
    out[3] = tmp18  # immersion
    out[4] = tmp26*((tmp20*tmp20) + (tmp23*tmp23))  # q_tp
    out[5] = tmp26*((tmp24*tmp24) + (tmp25*tmp25))  # q_fn
