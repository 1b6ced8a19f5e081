# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module layouts)
# Derivation sources sha256: 9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90
# sympy 1.14.0
# ==================================================================================================

"""State, control and parameter layouts: index constants, symbols, names, units."""

DERIVATION_SHA256 = "9a4890787998e208b5af5207b1378620b570f4f8a5e7afc0f457b7030c75de90"

# state layout
N_STATE = 12
STATE_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
STATE_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
STATE_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
STATE_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
STATE_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
STATE_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
STATE_ROLL_ATTITUDE = 6  # Phi [rad]: Euler roll angle (third rotation, about body x)
STATE_PITCH_ATTITUDE = 7  # Theta [rad]: Euler pitch angle (second rotation)
STATE_HEADING = 8  # Psi [rad]: Euler yaw angle (first rotation, about Earth z)
STATE_NORTH_POSITION = 9  # x_E [m]: cg position along Earth x (north)
STATE_EAST_POSITION = 10  # y_E [m]: cg position along Earth y (east)
STATE_DOWN_POSITION = 11  # z_E [m]: cg position along Earth z (down)
STATE_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'Phi',
    'Theta',
    'Psi',
    'x_E',
    'y_E',
    'z_E',
)
STATE_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'roll_attitude',
    'pitch_attitude',
    'heading',
    'north_position',
    'east_position',
    'down_position',
)
STATE_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad',
    'rad',
    'rad',
    'm',
    'm',
    'm',
)
STATE_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'Euler yaw angle (first rotation, about Earth z)',
    'cg position along Earth x (north)',
    'cg position along Earth y (east)',
    'cg position along Earth z (down)',
)
STATE_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# control layout
N_CONTROL = 4
CONTROL_COLLECTIVE_PITCH = 0  # theta_0_d [rad]: main-rotor collective blade-pitch demand
CONTROL_LONGITUDINAL_CYCLIC = 1  # theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
CONTROL_LATERAL_CYCLIC = 2  # theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
CONTROL_TAIL_ROTOR_COLLECTIVE = 3  # theta_0T_d [rad]: tail-rotor collective blade-pitch demand
CONTROL_SYMBOLS = (
    'theta_0_d',
    'theta_1s_d',
    'theta_1c_d',
    'theta_0T_d',
)
CONTROL_NAMES = (
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
)
CONTROL_UNITS = (
    'rad',
    'rad',
    'rad',
    'rad',
)
CONTROL_MEANINGS = (
    'main-rotor collective blade-pitch demand',
    'main-rotor sin(psi) cyclic-pitch demand',
    'main-rotor cos(psi) cyclic-pitch demand',
    'tail-rotor collective blade-pitch demand',
)
CONTROL_DEFAULTS = (
    None,
    None,
    None,
    None,
)

# parameter layout
N_PARAMETER = 186
PARAMETER_MASS = 0  # M_a [kg]: aircraft mass
PARAMETER_ROLL_INERTIA = 1  # I_xx [kg*m^2]: moment of inertia about body x through the cg
PARAMETER_PITCH_INERTIA = 2  # I_yy [kg*m^2]: moment of inertia about body y through the cg
PARAMETER_YAW_INERTIA = 3  # I_zz [kg*m^2]: moment of inertia about body z through the cg
PARAMETER_ROLL_YAW_PRODUCT_OF_INERTIA = 4  # I_xz [kg*m^2]: product of inertia: integral of x z dm
PARAMETER_GRAVITY = 5  # g [m/s^2]: acceleration due to gravity
PARAMETER_GROUND_ELEVATION = 6  # h_G [m]: height of the ground above the datum, for ground effect (default: far below, none)
PARAMETER_ROTOR_RADIUS = 7  # R [m]: main-rotor radius
PARAMETER_NOMINAL_ROTOR_SPEED = 8  # Omega_0 [rad/s]: nominal (governed) main-rotor speed
PARAMETER_BLADE_COUNT = 9  # N_b [1]: number of main-rotor blades
PARAMETER_BLADE_CHORD = 10  # c [m]: main-rotor blade chord
PARAMETER_LIFT_CURVE_SLOPE = 11  # a_0 [1/rad]: main-rotor blade lift-curve slope
PARAMETER_BLADE_TWIST = 12  # theta_tw [rad]: linear twist, tip minus root pitch (root at r = 0)
PARAMETER_PROFILE_DRAG = 13  # delta_0 [1]: blade profile-drag coefficient at zero thrust
PARAMETER_PROFILE_DRAG_THRUST_FACTOR = 14  # delta_2 [1]: delta = delta_0 + delta_2 C_T^2
PARAMETER_BLADE_FLAP_INERTIA = 15  # I_beta [kg*m^2]: blade flap moment of inertia about the hinge
PARAMETER_BLADE_MASS_MOMENT = 16  # M_beta [kg*m]: first mass moment of a blade about the hinge
PARAMETER_HUB_STIFFNESS = 17  # K_beta [N*m/rad]: centre-spring flap stiffness per blade
PARAMETER_HINGE_OFFSET = 18  # e [m]: flap-hinge offset from the shaft axis (0: centre spring)
PARAMETER_HUB_HEIGHT = 19  # h_R [m]: height of the hub above the cg, along body -z
PARAMETER_CG_FORWARD_OF_HUB = 20  # x_cg [m]: distance of the cg forward of the hub, along body x
PARAMETER_SHAFT_TILT = 21  # gamma_s [rad]: forward tilt of the shaft from body -z
PARAMETER_ROTATION_SENSE = 22  # s_Omega [1]: +1: rotor turns anticlockwise seen from above; -1: clockwise
PARAMETER_FUSELAGE_REFERENCE_SPEED = 23  # V_ref_f [m/s]: airspeed of the fuselage data
PARAMETER_FUSELAGE_REFERENCE_DENSITY = 24  # rho_ref_f [kg/m^3]: density of the fuselage data
PARAMETER_FUSELAGE_X_FORCE_C0 = 25  # X_f0 [N]: c_0 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_X_FORCE_C1 = 26  # X_f1 [N/rad]: c_1 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_X_FORCE_C2 = 27  # X_f2 [N/rad^2]: c_2 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_X_FORCE_C3 = 28  # X_f3 [N/rad^3]: c_3 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_Z_FORCE_C0 = 29  # Z_f0 [N]: c_0 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_Z_FORCE_C1 = 30  # Z_f1 [N/rad]: c_1 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_Z_FORCE_C2 = 31  # Z_f2 [N/rad^2]: c_2 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_Z_FORCE_C3 = 32  # Z_f3 [N/rad^3]: c_3 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_PITCHING_MOMENT_C0 = 33  # M_f0 [N*m]: c_0 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_PITCHING_MOMENT_C1 = 34  # M_f1 [N*m/rad]: c_1 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_PITCHING_MOMENT_C2 = 35  # M_f2 [N*m/rad^2]: c_2 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_PITCHING_MOMENT_C3 = 36  # M_f3 [N*m/rad^3]: c_3 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)
PARAMETER_FUSELAGE_Y_FORCE_C0 = 37  # Y_f0 [N]: c_0 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
PARAMETER_FUSELAGE_Y_FORCE_C1 = 38  # Y_f1 [N/rad]: c_1 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
PARAMETER_FUSELAGE_Y_FORCE_C2 = 39  # Y_f2 [N/rad^2]: c_2 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
PARAMETER_FUSELAGE_Y_FORCE_C3 = 40  # Y_f3 [N/rad^3]: c_3 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
PARAMETER_FUSELAGE_YAWING_MOMENT_C0 = 41  # N_f0 [N*m]: c_0 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
PARAMETER_FUSELAGE_YAWING_MOMENT_C1 = 42  # N_f1 [N*m/rad]: c_1 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
PARAMETER_FUSELAGE_YAWING_MOMENT_C2 = 43  # N_f2 [N*m/rad^2]: c_2 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
PARAMETER_FUSELAGE_YAWING_MOMENT_C3 = 44  # N_f3 [N*m/rad^3]: c_3 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)
PARAMETER_FUSELAGE_VERTICAL_DRAG = 45  # Z_f90 [N]: plan-area cross-flow drag at 90 deg, V_ref
PARAMETER_FUSELAGE_SIDE_DRAG = 46  # Y_f90 [N]: side-area cross-flow drag at 90 deg, V_ref
PARAMETER_FUSELAGE_PLAN_CENTRE_FORWARD = 47  # x_fp [m]: plan-area cross-flow force, x from cg
PARAMETER_FUSELAGE_SIDE_CENTRE_FORWARD = 48  # x_fs [m]: side-area cross-flow force, x from cg
PARAMETER_FUSELAGE_DOWNWASH_FACTOR = 49  # k_f [1]: downwash at the fuselage / lambda_0 Omega R
PARAMETER_FUSELAGE_DATA_FORM = 50  # s_ft [1]: 0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_MINUS_20_DEG = 51  # X_ftm20 [N]: X_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_MINUS_15_DEG = 52  # X_ftm15 [N]: X_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_MINUS_10_DEG = 53  # X_ftm10 [N]: X_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_MINUS_5_DEG = 54  # X_ftm05 [N]: X_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_0_DEG = 55  # X_ftp00 [N]: X_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_PLUS_5_DEG = 56  # X_ftp05 [N]: X_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_PLUS_10_DEG = 57  # X_ftp10 [N]: X_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_PLUS_15_DEG = 58  # X_ftp15 [N]: X_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_X_FORCE_TABLE_AT_PLUS_20_DEG = 59  # X_ftp20 [N]: X_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_MINUS_20_DEG = 60  # Z_ftm20 [N]: Z_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_MINUS_15_DEG = 61  # Z_ftm15 [N]: Z_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_MINUS_10_DEG = 62  # Z_ftm10 [N]: Z_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_MINUS_5_DEG = 63  # Z_ftm05 [N]: Z_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_0_DEG = 64  # Z_ftp00 [N]: Z_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_PLUS_5_DEG = 65  # Z_ftp05 [N]: Z_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_PLUS_10_DEG = 66  # Z_ftp10 [N]: Z_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_PLUS_15_DEG = 67  # Z_ftp15 [N]: Z_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Z_FORCE_TABLE_AT_PLUS_20_DEG = 68  # Z_ftp20 [N]: Z_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_MINUS_20_DEG = 69  # M_ftm20 [N*m]: M_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_MINUS_15_DEG = 70  # M_ftm15 [N*m]: M_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_MINUS_10_DEG = 71  # M_ftm10 [N*m]: M_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_MINUS_5_DEG = 72  # M_ftm05 [N*m]: M_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_0_DEG = 73  # M_ftp00 [N*m]: M_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_PLUS_5_DEG = 74  # M_ftp05 [N*m]: M_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_PLUS_10_DEG = 75  # M_ftp10 [N*m]: M_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_PLUS_15_DEG = 76  # M_ftp15 [N*m]: M_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_PITCHING_MOMENT_TABLE_AT_PLUS_20_DEG = 77  # M_ftp20 [N*m]: M_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_MINUS_20_DEG = 78  # Y_ftm20 [N]: Y_f at beta_f = -20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_MINUS_15_DEG = 79  # Y_ftm15 [N]: Y_f at beta_f = -15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_MINUS_10_DEG = 80  # Y_ftm10 [N]: Y_f at beta_f = -10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_MINUS_5_DEG = 81  # Y_ftm05 [N]: Y_f at beta_f = -5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_0_DEG = 82  # Y_ftp00 [N]: Y_f at beta_f = 0 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_PLUS_5_DEG = 83  # Y_ftp05 [N]: Y_f at beta_f = 5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_PLUS_10_DEG = 84  # Y_ftp10 [N]: Y_f at beta_f = 10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_PLUS_15_DEG = 85  # Y_ftp15 [N]: Y_f at beta_f = 15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_Y_FORCE_TABLE_AT_PLUS_20_DEG = 86  # Y_ftp20 [N]: Y_f at beta_f = 20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_MINUS_20_DEG = 87  # N_ftm20 [N*m]: N_f at beta_f = -20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_MINUS_15_DEG = 88  # N_ftm15 [N*m]: N_f at beta_f = -15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_MINUS_10_DEG = 89  # N_ftm10 [N*m]: N_f at beta_f = -10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_MINUS_5_DEG = 90  # N_ftm05 [N*m]: N_f at beta_f = -5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_0_DEG = 91  # N_ftp00 [N*m]: N_f at beta_f = 0 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_PLUS_5_DEG = 92  # N_ftp05 [N*m]: N_f at beta_f = 5 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_PLUS_10_DEG = 93  # N_ftp10 [N*m]: N_f at beta_f = 10 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_PLUS_15_DEG = 94  # N_ftp15 [N*m]: N_f at beta_f = 15 deg, V_ref, rho_ref (tabulated form)
PARAMETER_FUSELAGE_YAWING_MOMENT_TABLE_AT_PLUS_20_DEG = 95  # N_ftp20 [N*m]: N_f at beta_f = 20 deg, V_ref, rho_ref (tabulated form)
PARAMETER_TAILPLANE_AREA = 96  # S_tp [m^2]: horizontal tailplane area
PARAMETER_TAILPLANE_LIFT_CURVE_SLOPE = 97  # a_tp [1/rad]: tailplane lift-curve slope
PARAMETER_TAILPLANE_LIFT_CUBIC = 98  # c_tp3 [1/rad^2]: C_L = a_tp (alpha + c_tp3 alpha^3)
PARAMETER_TAILPLANE_INCIDENCE = 99  # alpha_0tp [rad]: tailplane incidence to body x
PARAMETER_TAILPLANE_ARM = 100  # l_tp [m]: distance of the tailplane aft of the cg
PARAMETER_TAILPLANE_HEIGHT = 101  # h_tp [m]: height of the tailplane above the cg
PARAMETER_TAILPLANE_FLAT_PLATE_COEFFICIENT = 102  # C_Ntp [1]: tailplane normal force at 90 deg
PARAMETER_TAILPLANE_DOWNWASH_FACTOR = 103  # k_tp [1]: downwash at the tailplane / lambda_0 Omega R
PARAMETER_FIN_AREA = 104  # S_fn [m^2]: vertical fin area
PARAMETER_FIN_LIFT_CURVE_SLOPE = 105  # a_fn [1/rad]: fin lift-curve slope
PARAMETER_FIN_LIFT_CUBIC = 106  # c_fn3 [1/rad^2]: C_L = a_fn (beta + c_fn3 beta^3)
PARAMETER_FIN_INCIDENCE = 107  # beta_0fn [rad]: fin incidence: the fin's sideslip at v = 0
PARAMETER_FIN_ARM = 108  # l_fn [m]: distance of the fin aft of the cg
PARAMETER_FIN_HEIGHT = 109  # h_fn [m]: height of the fin's centre of pressure above the cg
PARAMETER_FIN_FLAT_PLATE_COEFFICIENT = 110  # C_Nfn [1]: fin normal force at 90 deg
PARAMETER_LAG_STIFFNESS = 111  # K_zeta [N*m/rad]: centre-spring lag stiffness per blade
PARAMETER_LAG_DAMPING = 112  # C_zeta [N*m*s/rad]: viscous lag damper per blade, about the shaft
PARAMETER_TAIL_ROTOR_RADIUS = 113  # R_T [m]: tail-rotor radius
PARAMETER_TAIL_ROTOR_GEAR_RATIO = 114  # g_T [1]: tail-rotor speed over main-rotor speed
PARAMETER_TAIL_ROTOR_BLADE_COUNT = 115  # N_bT [1]: number of tail-rotor blades
PARAMETER_TAIL_ROTOR_CHORD = 116  # c_T [m]: tail-rotor blade chord
PARAMETER_TAIL_ROTOR_LIFT_CURVE_SLOPE = 117  # a_0T [1/rad]: tail-rotor blade lift-curve slope
PARAMETER_TAIL_ROTOR_PROFILE_DRAG = 118  # delta_0T [1]: tail-rotor profile-drag coefficient
PARAMETER_TAIL_ROTOR_PROFILE_DRAG_THRUST_FACTOR = 119  # delta_2T [1]: delta_T = delta_0T + delta_2T C_T^2
PARAMETER_TAIL_ROTOR_ARM = 120  # l_T [m]: distance of the tail-rotor hub aft of the cg
PARAMETER_TAIL_ROTOR_HEIGHT = 121  # h_T [m]: height of the tail-rotor hub above the cg
PARAMETER_FIN_BLOCKAGE = 122  # k_fin [1]: fraction of tail-rotor thrust lost to fin blockage
PARAMETER_TAIL_ROTOR_FLAP_INERTIA = 123  # I_betaT [kg*m^2]: tail-rotor blade flap moment of inertia
PARAMETER_TAIL_ROTOR_DELTA_3 = 124  # delta_3T [rad]: pitch-flap coupling angle, -tan(delta_3) per flap
PARAMETER_TAIL_ROTOR_CANT = 125  # Gamma_T [rad]: tail-rotor shaft cant about body x: positive tilts the thrust from +y_body up
PARAMETER_DRIVETRAIN_INERTIA = 126  # I_R [kg*m^2]: rotors, transmission and engine about the shaft
PARAMETER_ENGINE_TIME_CONSTANT = 127  # tau_e [s]: lag of engine torque behind its demand
PARAMETER_GOVERNOR_BANDWIDTH = 128  # omega_gov [rad/s]: natural frequency of the speed loop
PARAMETER_GOVERNOR_DAMPING_RATIO = 129  # zeta_gov [1]: damping ratio of the speed loop
PARAMETER_ENGINE_POWER_AVAILABLE = 130  # P_max [W]: engine power rating, all engines, at ISA sea level (lapsed by derivation.powerplant)
PARAMETER_ACTUATOR_TIME_CONSTANT = 131  # tau_act [s]: first-order blade-pitch actuator lag
PARAMETER_ROLL_RATE_FEEDBACK = 132  # K_p_sas [s]: lateral cyclic per roll rate (0: off)
PARAMETER_PITCH_RATE_FEEDBACK = 133  # K_q_sas [s]: longitudinal cyclic per pitch rate (0: off)
PARAMETER_YAW_RATE_FEEDBACK = 134  # K_r_sas [s]: tail-rotor collective per yaw rate (0: off)
PARAMETER_PITCH_ATTITUDE_FEEDBACK = 135  # K_theta_sas [1]: longitudinal cyclic per pitch error
PARAMETER_ROLL_ATTITUDE_FEEDBACK = 136  # K_phi_sas [1]: lateral cyclic per roll error
PARAMETER_PITCH_ATTITUDE_DATUM = 137  # Theta_sas [rad]: pitch attitude the feedback holds
PARAMETER_ROLL_ATTITUDE_DATUM = 138  # Phi_sas [rad]: roll attitude the feedback holds
PARAMETER_COLLECTIVE_PITCH_LEVER_DOWN = 139  # theta_0_min [rad]: theta_0 with the lever fully down
PARAMETER_COLLECTIVE_PITCH_RANGE = 140  # theta_0_range [rad]: theta_0 travel, lever down to up
PARAMETER_LONGITUDINAL_CYCLIC_RANGE = 141  # theta_1s_range [rad]: |theta_1s| at full stick travel
PARAMETER_LATERAL_CYCLIC_RANGE = 142  # theta_1c_range [rad]: |theta_1c| at full stick travel
PARAMETER_TAIL_ROTOR_COLLECTIVE_PEDALS_CENTRED = 143  # theta_0T_mid [rad]: theta_0T, pedals centred
PARAMETER_PEDAL_RANGE = 144  # theta_0T_range [rad]: |theta_0T - mid| at full pedal
PARAMETER_COLLECTIVE_TO_LONGITUDINAL_MIXING = 145  # k_c1s [rad]: theta_1s per unit collective lever
PARAMETER_COLLECTIVE_TO_TAIL_ROTOR_MIXING = 146  # k_cT [rad]: theta_0T per unit collective lever
PARAMETER_ENGINE_POWER_FRACTION = 147  # eta_e [1]: fraction of the engines' torque demand delivered (1: running, 0: failed)
PARAMETER_TAIL_ROTOR_DRIVE_FRACTION = 148  # eta_T [1]: fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)
PARAMETER_CONTACT_1_FORWARD = 149  # x_c1 [m]: contact point 1: position forward of the cg, body x
PARAMETER_CONTACT_1_STARBOARD = 150  # y_c1 [m]: contact point 1: position to starboard of the cg, body y
PARAMETER_CONTACT_1_BELOW = 151  # z_c1 [m]: contact point 1: position below the cg, body z
PARAMETER_CONTACT_1_STIFFNESS = 152  # K_c1 [N/m]: contact point 1: spring coefficient along the ground normal
PARAMETER_CONTACT_1_DAMPING = 153  # C_c1 [N*s/m]: contact point 1: damping coefficient along the ground normal
PARAMETER_CONTACT_1_FRICTION = 154  # mu_c1 [1]: contact point 1: Coulomb friction coefficient
PARAMETER_CONTACT_2_FORWARD = 155  # x_c2 [m]: contact point 2: position forward of the cg, body x
PARAMETER_CONTACT_2_STARBOARD = 156  # y_c2 [m]: contact point 2: position to starboard of the cg, body y
PARAMETER_CONTACT_2_BELOW = 157  # z_c2 [m]: contact point 2: position below the cg, body z
PARAMETER_CONTACT_2_STIFFNESS = 158  # K_c2 [N/m]: contact point 2: spring coefficient along the ground normal
PARAMETER_CONTACT_2_DAMPING = 159  # C_c2 [N*s/m]: contact point 2: damping coefficient along the ground normal
PARAMETER_CONTACT_2_FRICTION = 160  # mu_c2 [1]: contact point 2: Coulomb friction coefficient
PARAMETER_CONTACT_3_FORWARD = 161  # x_c3 [m]: contact point 3: position forward of the cg, body x
PARAMETER_CONTACT_3_STARBOARD = 162  # y_c3 [m]: contact point 3: position to starboard of the cg, body y
PARAMETER_CONTACT_3_BELOW = 163  # z_c3 [m]: contact point 3: position below the cg, body z
PARAMETER_CONTACT_3_STIFFNESS = 164  # K_c3 [N/m]: contact point 3: spring coefficient along the ground normal
PARAMETER_CONTACT_3_DAMPING = 165  # C_c3 [N*s/m]: contact point 3: damping coefficient along the ground normal
PARAMETER_CONTACT_3_FRICTION = 166  # mu_c3 [1]: contact point 3: Coulomb friction coefficient
PARAMETER_CONTACT_4_FORWARD = 167  # x_c4 [m]: contact point 4: position forward of the cg, body x
PARAMETER_CONTACT_4_STARBOARD = 168  # y_c4 [m]: contact point 4: position to starboard of the cg, body y
PARAMETER_CONTACT_4_BELOW = 169  # z_c4 [m]: contact point 4: position below the cg, body z
PARAMETER_CONTACT_4_STIFFNESS = 170  # K_c4 [N/m]: contact point 4: spring coefficient along the ground normal
PARAMETER_CONTACT_4_DAMPING = 171  # C_c4 [N*s/m]: contact point 4: damping coefficient along the ground normal
PARAMETER_CONTACT_4_FRICTION = 172  # mu_c4 [1]: contact point 4: Coulomb friction coefficient
PARAMETER_CONTACT_FRICTION_SPEED = 173  # V_c [m/s]: sliding speed below which the regularised Coulomb friction is linear
PARAMETER_WIND_NORTH_AT_MAIN_ROTOR = 174  # u_wH [m/s]: air velocity north, main-rotor hub
PARAMETER_WIND_EAST_AT_MAIN_ROTOR = 175  # v_wH [m/s]: air velocity east, main-rotor hub
PARAMETER_WIND_DOWN_AT_MAIN_ROTOR = 176  # w_wH [m/s]: air velocity down, main-rotor hub
PARAMETER_WIND_NORTH_AT_TAIL_ROTOR = 177  # u_wT [m/s]: air velocity north, tail-rotor hub
PARAMETER_WIND_EAST_AT_TAIL_ROTOR = 178  # v_wT [m/s]: air velocity east, tail-rotor hub
PARAMETER_WIND_DOWN_AT_TAIL_ROTOR = 179  # w_wT [m/s]: air velocity down, tail-rotor hub
PARAMETER_WIND_NORTH_AT_FUSELAGE = 180  # u_wF [m/s]: air velocity north, fuselage reference point (the cg)
PARAMETER_WIND_EAST_AT_FUSELAGE = 181  # v_wF [m/s]: air velocity east, fuselage reference point (the cg)
PARAMETER_WIND_DOWN_AT_FUSELAGE = 182  # w_wF [m/s]: air velocity down, fuselage reference point (the cg)
PARAMETER_WIND_NORTH_AT_EMPENNAGE = 183  # u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
PARAMETER_WIND_EAST_AT_EMPENNAGE = 184  # v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
PARAMETER_WIND_DOWN_AT_EMPENNAGE = 185  # w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
PARAMETER_SYMBOLS = (
    'M_a',
    'I_xx',
    'I_yy',
    'I_zz',
    'I_xz',
    'g',
    'h_G',
    'R',
    'Omega_0',
    'N_b',
    'c',
    'a_0',
    'theta_tw',
    'delta_0',
    'delta_2',
    'I_beta',
    'M_beta',
    'K_beta',
    'e',
    'h_R',
    'x_cg',
    'gamma_s',
    's_Omega',
    'V_ref_f',
    'rho_ref_f',
    'X_f0',
    'X_f1',
    'X_f2',
    'X_f3',
    'Z_f0',
    'Z_f1',
    'Z_f2',
    'Z_f3',
    'M_f0',
    'M_f1',
    'M_f2',
    'M_f3',
    'Y_f0',
    'Y_f1',
    'Y_f2',
    'Y_f3',
    'N_f0',
    'N_f1',
    'N_f2',
    'N_f3',
    'Z_f90',
    'Y_f90',
    'x_fp',
    'x_fs',
    'k_f',
    's_ft',
    'X_ftm20',
    'X_ftm15',
    'X_ftm10',
    'X_ftm05',
    'X_ftp00',
    'X_ftp05',
    'X_ftp10',
    'X_ftp15',
    'X_ftp20',
    'Z_ftm20',
    'Z_ftm15',
    'Z_ftm10',
    'Z_ftm05',
    'Z_ftp00',
    'Z_ftp05',
    'Z_ftp10',
    'Z_ftp15',
    'Z_ftp20',
    'M_ftm20',
    'M_ftm15',
    'M_ftm10',
    'M_ftm05',
    'M_ftp00',
    'M_ftp05',
    'M_ftp10',
    'M_ftp15',
    'M_ftp20',
    'Y_ftm20',
    'Y_ftm15',
    'Y_ftm10',
    'Y_ftm05',
    'Y_ftp00',
    'Y_ftp05',
    'Y_ftp10',
    'Y_ftp15',
    'Y_ftp20',
    'N_ftm20',
    'N_ftm15',
    'N_ftm10',
    'N_ftm05',
    'N_ftp00',
    'N_ftp05',
    'N_ftp10',
    'N_ftp15',
    'N_ftp20',
    'S_tp',
    'a_tp',
    'c_tp3',
    'alpha_0tp',
    'l_tp',
    'h_tp',
    'C_Ntp',
    'k_tp',
    'S_fn',
    'a_fn',
    'c_fn3',
    'beta_0fn',
    'l_fn',
    'h_fn',
    'C_Nfn',
    'K_zeta',
    'C_zeta',
    'R_T',
    'g_T',
    'N_bT',
    'c_T',
    'a_0T',
    'delta_0T',
    'delta_2T',
    'l_T',
    'h_T',
    'k_fin',
    'I_betaT',
    'delta_3T',
    'Gamma_T',
    'I_R',
    'tau_e',
    'omega_gov',
    'zeta_gov',
    'P_max',
    'tau_act',
    'K_p_sas',
    'K_q_sas',
    'K_r_sas',
    'K_theta_sas',
    'K_phi_sas',
    'Theta_sas',
    'Phi_sas',
    'theta_0_min',
    'theta_0_range',
    'theta_1s_range',
    'theta_1c_range',
    'theta_0T_mid',
    'theta_0T_range',
    'k_c1s',
    'k_cT',
    'eta_e',
    'eta_T',
    'x_c1',
    'y_c1',
    'z_c1',
    'K_c1',
    'C_c1',
    'mu_c1',
    'x_c2',
    'y_c2',
    'z_c2',
    'K_c2',
    'C_c2',
    'mu_c2',
    'x_c3',
    'y_c3',
    'z_c3',
    'K_c3',
    'C_c3',
    'mu_c3',
    'x_c4',
    'y_c4',
    'z_c4',
    'K_c4',
    'C_c4',
    'mu_c4',
    'V_c',
    'u_wH',
    'v_wH',
    'w_wH',
    'u_wT',
    'v_wT',
    'w_wT',
    'u_wF',
    'v_wF',
    'w_wF',
    'u_wE',
    'v_wE',
    'w_wE',
)
PARAMETER_NAMES = (
    'mass',
    'roll_inertia',
    'pitch_inertia',
    'yaw_inertia',
    'roll_yaw_product_of_inertia',
    'gravity',
    'ground_elevation',
    'rotor_radius',
    'nominal_rotor_speed',
    'blade_count',
    'blade_chord',
    'lift_curve_slope',
    'blade_twist',
    'profile_drag',
    'profile_drag_thrust_factor',
    'blade_flap_inertia',
    'blade_mass_moment',
    'hub_stiffness',
    'hinge_offset',
    'hub_height',
    'cg_forward_of_hub',
    'shaft_tilt',
    'rotation_sense',
    'fuselage_reference_speed',
    'fuselage_reference_density',
    'fuselage_x_force_c0',
    'fuselage_x_force_c1',
    'fuselage_x_force_c2',
    'fuselage_x_force_c3',
    'fuselage_z_force_c0',
    'fuselage_z_force_c1',
    'fuselage_z_force_c2',
    'fuselage_z_force_c3',
    'fuselage_pitching_moment_c0',
    'fuselage_pitching_moment_c1',
    'fuselage_pitching_moment_c2',
    'fuselage_pitching_moment_c3',
    'fuselage_y_force_c0',
    'fuselage_y_force_c1',
    'fuselage_y_force_c2',
    'fuselage_y_force_c3',
    'fuselage_yawing_moment_c0',
    'fuselage_yawing_moment_c1',
    'fuselage_yawing_moment_c2',
    'fuselage_yawing_moment_c3',
    'fuselage_vertical_drag',
    'fuselage_side_drag',
    'fuselage_plan_centre_forward',
    'fuselage_side_centre_forward',
    'fuselage_downwash_factor',
    'fuselage_data_form',
    'fuselage_x_force_table_at_minus_20_deg',
    'fuselage_x_force_table_at_minus_15_deg',
    'fuselage_x_force_table_at_minus_10_deg',
    'fuselage_x_force_table_at_minus_5_deg',
    'fuselage_x_force_table_at_0_deg',
    'fuselage_x_force_table_at_plus_5_deg',
    'fuselage_x_force_table_at_plus_10_deg',
    'fuselage_x_force_table_at_plus_15_deg',
    'fuselage_x_force_table_at_plus_20_deg',
    'fuselage_z_force_table_at_minus_20_deg',
    'fuselage_z_force_table_at_minus_15_deg',
    'fuselage_z_force_table_at_minus_10_deg',
    'fuselage_z_force_table_at_minus_5_deg',
    'fuselage_z_force_table_at_0_deg',
    'fuselage_z_force_table_at_plus_5_deg',
    'fuselage_z_force_table_at_plus_10_deg',
    'fuselage_z_force_table_at_plus_15_deg',
    'fuselage_z_force_table_at_plus_20_deg',
    'fuselage_pitching_moment_table_at_minus_20_deg',
    'fuselage_pitching_moment_table_at_minus_15_deg',
    'fuselage_pitching_moment_table_at_minus_10_deg',
    'fuselage_pitching_moment_table_at_minus_5_deg',
    'fuselage_pitching_moment_table_at_0_deg',
    'fuselage_pitching_moment_table_at_plus_5_deg',
    'fuselage_pitching_moment_table_at_plus_10_deg',
    'fuselage_pitching_moment_table_at_plus_15_deg',
    'fuselage_pitching_moment_table_at_plus_20_deg',
    'fuselage_y_force_table_at_minus_20_deg',
    'fuselage_y_force_table_at_minus_15_deg',
    'fuselage_y_force_table_at_minus_10_deg',
    'fuselage_y_force_table_at_minus_5_deg',
    'fuselage_y_force_table_at_0_deg',
    'fuselage_y_force_table_at_plus_5_deg',
    'fuselage_y_force_table_at_plus_10_deg',
    'fuselage_y_force_table_at_plus_15_deg',
    'fuselage_y_force_table_at_plus_20_deg',
    'fuselage_yawing_moment_table_at_minus_20_deg',
    'fuselage_yawing_moment_table_at_minus_15_deg',
    'fuselage_yawing_moment_table_at_minus_10_deg',
    'fuselage_yawing_moment_table_at_minus_5_deg',
    'fuselage_yawing_moment_table_at_0_deg',
    'fuselage_yawing_moment_table_at_plus_5_deg',
    'fuselage_yawing_moment_table_at_plus_10_deg',
    'fuselage_yawing_moment_table_at_plus_15_deg',
    'fuselage_yawing_moment_table_at_plus_20_deg',
    'tailplane_area',
    'tailplane_lift_curve_slope',
    'tailplane_lift_cubic',
    'tailplane_incidence',
    'tailplane_arm',
    'tailplane_height',
    'tailplane_flat_plate_coefficient',
    'tailplane_downwash_factor',
    'fin_area',
    'fin_lift_curve_slope',
    'fin_lift_cubic',
    'fin_incidence',
    'fin_arm',
    'fin_height',
    'fin_flat_plate_coefficient',
    'lag_stiffness',
    'lag_damping',
    'tail_rotor_radius',
    'tail_rotor_gear_ratio',
    'tail_rotor_blade_count',
    'tail_rotor_chord',
    'tail_rotor_lift_curve_slope',
    'tail_rotor_profile_drag',
    'tail_rotor_profile_drag_thrust_factor',
    'tail_rotor_arm',
    'tail_rotor_height',
    'fin_blockage',
    'tail_rotor_flap_inertia',
    'tail_rotor_delta_3',
    'tail_rotor_cant',
    'drivetrain_inertia',
    'engine_time_constant',
    'governor_bandwidth',
    'governor_damping_ratio',
    'engine_power_available',
    'actuator_time_constant',
    'roll_rate_feedback',
    'pitch_rate_feedback',
    'yaw_rate_feedback',
    'pitch_attitude_feedback',
    'roll_attitude_feedback',
    'pitch_attitude_datum',
    'roll_attitude_datum',
    'collective_pitch_lever_down',
    'collective_pitch_range',
    'longitudinal_cyclic_range',
    'lateral_cyclic_range',
    'tail_rotor_collective_pedals_centred',
    'pedal_range',
    'collective_to_longitudinal_mixing',
    'collective_to_tail_rotor_mixing',
    'engine_power_fraction',
    'tail_rotor_drive_fraction',
    'contact_1_forward',
    'contact_1_starboard',
    'contact_1_below',
    'contact_1_stiffness',
    'contact_1_damping',
    'contact_1_friction',
    'contact_2_forward',
    'contact_2_starboard',
    'contact_2_below',
    'contact_2_stiffness',
    'contact_2_damping',
    'contact_2_friction',
    'contact_3_forward',
    'contact_3_starboard',
    'contact_3_below',
    'contact_3_stiffness',
    'contact_3_damping',
    'contact_3_friction',
    'contact_4_forward',
    'contact_4_starboard',
    'contact_4_below',
    'contact_4_stiffness',
    'contact_4_damping',
    'contact_4_friction',
    'contact_friction_speed',
    'wind_north_at_main_rotor',
    'wind_east_at_main_rotor',
    'wind_down_at_main_rotor',
    'wind_north_at_tail_rotor',
    'wind_east_at_tail_rotor',
    'wind_down_at_tail_rotor',
    'wind_north_at_fuselage',
    'wind_east_at_fuselage',
    'wind_down_at_fuselage',
    'wind_north_at_empennage',
    'wind_east_at_empennage',
    'wind_down_at_empennage',
)
PARAMETER_UNITS = (
    'kg',
    'kg*m^2',
    'kg*m^2',
    'kg*m^2',
    'kg*m^2',
    'm/s^2',
    'm',
    'm',
    'rad/s',
    '1',
    'm',
    '1/rad',
    'rad',
    '1',
    '1',
    'kg*m^2',
    'kg*m',
    'N*m/rad',
    'm',
    'm',
    'm',
    'rad',
    '1',
    'm/s',
    'kg/m^3',
    'N',
    'N/rad',
    'N/rad^2',
    'N/rad^3',
    'N',
    'N/rad',
    'N/rad^2',
    'N/rad^3',
    'N*m',
    'N*m/rad',
    'N*m/rad^2',
    'N*m/rad^3',
    'N',
    'N/rad',
    'N/rad^2',
    'N/rad^3',
    'N*m',
    'N*m/rad',
    'N*m/rad^2',
    'N*m/rad^3',
    'N',
    'N',
    'm',
    'm',
    '1',
    '1',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'N*m',
    'm^2',
    '1/rad',
    '1/rad^2',
    'rad',
    'm',
    'm',
    '1',
    '1',
    'm^2',
    '1/rad',
    '1/rad^2',
    'rad',
    'm',
    'm',
    '1',
    'N*m/rad',
    'N*m*s/rad',
    'm',
    '1',
    '1',
    'm',
    '1/rad',
    '1',
    '1',
    'm',
    'm',
    '1',
    'kg*m^2',
    'rad',
    'rad',
    'kg*m^2',
    's',
    'rad/s',
    '1',
    'W',
    's',
    's',
    's',
    's',
    '1',
    '1',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    '1',
    '1',
    'm',
    'm',
    'm',
    'N/m',
    'N*s/m',
    '1',
    'm',
    'm',
    'm',
    'N/m',
    'N*s/m',
    '1',
    'm',
    'm',
    'm',
    'N/m',
    'N*s/m',
    '1',
    'm',
    'm',
    'm',
    'N/m',
    'N*s/m',
    '1',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
)
PARAMETER_MEANINGS = (
    'aircraft mass',
    'moment of inertia about body x through the cg',
    'moment of inertia about body y through the cg',
    'moment of inertia about body z through the cg',
    'product of inertia: integral of x z dm',
    'acceleration due to gravity',
    'height of the ground above the datum, for ground effect (default: far below, none)',
    'main-rotor radius',
    'nominal (governed) main-rotor speed',
    'number of main-rotor blades',
    'main-rotor blade chord',
    'main-rotor blade lift-curve slope',
    'linear twist, tip minus root pitch (root at r = 0)',
    'blade profile-drag coefficient at zero thrust',
    'delta = delta_0 + delta_2 C_T^2',
    'blade flap moment of inertia about the hinge',
    'first mass moment of a blade about the hinge',
    'centre-spring flap stiffness per blade',
    'flap-hinge offset from the shaft axis (0: centre spring)',
    'height of the hub above the cg, along body -z',
    'distance of the cg forward of the hub, along body x',
    'forward tilt of the shaft from body -z',
    '+1: rotor turns anticlockwise seen from above; -1: clockwise',
    'airspeed of the fuselage data',
    'density of the fuselage data',
    'c_0 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_1 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_2 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_3 of X_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_0 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_1 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_2 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_3 of Z_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_0 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_1 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_2 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_3 of M_f(alpha_f) = sum_k c_k alpha_f^k at V_ref, rho_ref (alpha_f in rad)',
    'c_0 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)',
    'c_1 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)',
    'c_2 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)',
    'c_3 of Y_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)',
    'c_0 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)',
    'c_1 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)',
    'c_2 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)',
    'c_3 of N_f(beta_f) = sum_k c_k beta_f^k at V_ref, rho_ref (beta_f in rad)',
    'plan-area cross-flow drag at 90 deg, V_ref',
    'side-area cross-flow drag at 90 deg, V_ref',
    'plan-area cross-flow force, x from cg',
    'side-area cross-flow force, x from cg',
    'downwash at the fuselage / lambda_0 Omega R',
    "0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)",
    'X_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)',
    'X_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)',
    'X_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)',
    'X_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)',
    'X_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)',
    'X_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)',
    'X_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)',
    'X_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)',
    'X_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)',
    'Z_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = -20 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = -15 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = -10 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = -5 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = 0 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = 5 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = 10 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = 15 deg, V_ref, rho_ref (tabulated form)',
    'M_f at alpha_f = 20 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = -20 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = -15 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = -10 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = -5 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = 0 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = 5 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = 10 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = 15 deg, V_ref, rho_ref (tabulated form)',
    'Y_f at beta_f = 20 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = -20 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = -15 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = -10 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = -5 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = 0 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = 5 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = 10 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = 15 deg, V_ref, rho_ref (tabulated form)',
    'N_f at beta_f = 20 deg, V_ref, rho_ref (tabulated form)',
    'horizontal tailplane area',
    'tailplane lift-curve slope',
    'C_L = a_tp (alpha + c_tp3 alpha^3)',
    'tailplane incidence to body x',
    'distance of the tailplane aft of the cg',
    'height of the tailplane above the cg',
    'tailplane normal force at 90 deg',
    'downwash at the tailplane / lambda_0 Omega R',
    'vertical fin area',
    'fin lift-curve slope',
    'C_L = a_fn (beta + c_fn3 beta^3)',
    "fin incidence: the fin's sideslip at v = 0",
    'distance of the fin aft of the cg',
    "height of the fin's centre of pressure above the cg",
    'fin normal force at 90 deg',
    'centre-spring lag stiffness per blade',
    'viscous lag damper per blade, about the shaft',
    'tail-rotor radius',
    'tail-rotor speed over main-rotor speed',
    'number of tail-rotor blades',
    'tail-rotor blade chord',
    'tail-rotor blade lift-curve slope',
    'tail-rotor profile-drag coefficient',
    'delta_T = delta_0T + delta_2T C_T^2',
    'distance of the tail-rotor hub aft of the cg',
    'height of the tail-rotor hub above the cg',
    'fraction of tail-rotor thrust lost to fin blockage',
    'tail-rotor blade flap moment of inertia',
    'pitch-flap coupling angle, -tan(delta_3) per flap',
    'tail-rotor shaft cant about body x: positive tilts the thrust from +y_body up',
    'rotors, transmission and engine about the shaft',
    'lag of engine torque behind its demand',
    'natural frequency of the speed loop',
    'damping ratio of the speed loop',
    'engine power rating, all engines, at ISA sea level (lapsed by derivation.powerplant)',
    'first-order blade-pitch actuator lag',
    'lateral cyclic per roll rate (0: off)',
    'longitudinal cyclic per pitch rate (0: off)',
    'tail-rotor collective per yaw rate (0: off)',
    'longitudinal cyclic per pitch error',
    'lateral cyclic per roll error',
    'pitch attitude the feedback holds',
    'roll attitude the feedback holds',
    'theta_0 with the lever fully down',
    'theta_0 travel, lever down to up',
    '|theta_1s| at full stick travel',
    '|theta_1c| at full stick travel',
    'theta_0T, pedals centred',
    '|theta_0T - mid| at full pedal',
    'theta_1s per unit collective lever',
    'theta_0T per unit collective lever',
    "fraction of the engines' torque demand delivered (1: running, 0: failed)",
    "fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)",
    'contact point 1: position forward of the cg, body x',
    'contact point 1: position to starboard of the cg, body y',
    'contact point 1: position below the cg, body z',
    'contact point 1: spring coefficient along the ground normal',
    'contact point 1: damping coefficient along the ground normal',
    'contact point 1: Coulomb friction coefficient',
    'contact point 2: position forward of the cg, body x',
    'contact point 2: position to starboard of the cg, body y',
    'contact point 2: position below the cg, body z',
    'contact point 2: spring coefficient along the ground normal',
    'contact point 2: damping coefficient along the ground normal',
    'contact point 2: Coulomb friction coefficient',
    'contact point 3: position forward of the cg, body x',
    'contact point 3: position to starboard of the cg, body y',
    'contact point 3: position below the cg, body z',
    'contact point 3: spring coefficient along the ground normal',
    'contact point 3: damping coefficient along the ground normal',
    'contact point 3: Coulomb friction coefficient',
    'contact point 4: position forward of the cg, body x',
    'contact point 4: position to starboard of the cg, body y',
    'contact point 4: position below the cg, body z',
    'contact point 4: spring coefficient along the ground normal',
    'contact point 4: damping coefficient along the ground normal',
    'contact point 4: Coulomb friction coefficient',
    'sliding speed below which the regularised Coulomb friction is linear',
    'air velocity north, main-rotor hub',
    'air velocity east, main-rotor hub',
    'air velocity down, main-rotor hub',
    'air velocity north, tail-rotor hub',
    'air velocity east, tail-rotor hub',
    'air velocity down, tail-rotor hub',
    'air velocity north, fuselage reference point (the cg)',
    'air velocity east, fuselage reference point (the cg)',
    'air velocity down, fuselage reference point (the cg)',
    'air velocity north, empennage (tailplane position; the fin sees the same air)',
    'air velocity east, empennage (tailplane position; the fin sees the same air)',
    'air velocity down, empennage (tailplane position; the fin sees the same air)',
)
PARAMETER_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    9.80665,
    -1000000.0,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    30.48,
    1.225,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    0.0,
    0.0,
    0.0,
    0.0,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    1.0,
    1.0,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    0.05,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
)

# wind layout
N_WIND = 12
WIND_WIND_NORTH_AT_MAIN_ROTOR = 0  # u_wH [m/s]: air velocity north, main-rotor hub
WIND_WIND_EAST_AT_MAIN_ROTOR = 1  # v_wH [m/s]: air velocity east, main-rotor hub
WIND_WIND_DOWN_AT_MAIN_ROTOR = 2  # w_wH [m/s]: air velocity down, main-rotor hub
WIND_WIND_NORTH_AT_TAIL_ROTOR = 3  # u_wT [m/s]: air velocity north, tail-rotor hub
WIND_WIND_EAST_AT_TAIL_ROTOR = 4  # v_wT [m/s]: air velocity east, tail-rotor hub
WIND_WIND_DOWN_AT_TAIL_ROTOR = 5  # w_wT [m/s]: air velocity down, tail-rotor hub
WIND_WIND_NORTH_AT_FUSELAGE = 6  # u_wF [m/s]: air velocity north, fuselage reference point (the cg)
WIND_WIND_EAST_AT_FUSELAGE = 7  # v_wF [m/s]: air velocity east, fuselage reference point (the cg)
WIND_WIND_DOWN_AT_FUSELAGE = 8  # w_wF [m/s]: air velocity down, fuselage reference point (the cg)
WIND_WIND_NORTH_AT_EMPENNAGE = 9  # u_wE [m/s]: air velocity north, empennage (tailplane position; the fin sees the same air)
WIND_WIND_EAST_AT_EMPENNAGE = 10  # v_wE [m/s]: air velocity east, empennage (tailplane position; the fin sees the same air)
WIND_WIND_DOWN_AT_EMPENNAGE = 11  # w_wE [m/s]: air velocity down, empennage (tailplane position; the fin sees the same air)
WIND_SYMBOLS = (
    'u_wH',
    'v_wH',
    'w_wH',
    'u_wT',
    'v_wT',
    'w_wT',
    'u_wF',
    'v_wF',
    'w_wF',
    'u_wE',
    'v_wE',
    'w_wE',
)
WIND_NAMES = (
    'wind_north_at_main_rotor',
    'wind_east_at_main_rotor',
    'wind_down_at_main_rotor',
    'wind_north_at_tail_rotor',
    'wind_east_at_tail_rotor',
    'wind_down_at_tail_rotor',
    'wind_north_at_fuselage',
    'wind_east_at_fuselage',
    'wind_down_at_fuselage',
    'wind_north_at_empennage',
    'wind_east_at_empennage',
    'wind_down_at_empennage',
)
WIND_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
    'm/s',
)
WIND_MEANINGS = (
    'air velocity north, main-rotor hub',
    'air velocity east, main-rotor hub',
    'air velocity down, main-rotor hub',
    'air velocity north, tail-rotor hub',
    'air velocity east, tail-rotor hub',
    'air velocity down, tail-rotor hub',
    'air velocity north, fuselage reference point (the cg)',
    'air velocity east, fuselage reference point (the cg)',
    'air velocity down, fuselage reference point (the cg)',
    'air velocity north, empennage (tailplane position; the fin sees the same air)',
    'air velocity east, empennage (tailplane position; the fin sees the same air)',
    'air velocity down, empennage (tailplane position; the fin sees the same air)',
)
WIND_DEFAULTS = (
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
)

# turbulence_input layout
N_TURBULENCE_INPUT = 6
TURBULENCE_INPUT_TURBULENCE_INTENSITY = 0  # sigma_g [m/s]: rms turbulence velocity of one component
TURBULENCE_INPUT_TURBULENCE_SCALE_LENGTH = 1  # L_g [m]: scale length of one component
TURBULENCE_INPUT_AIRSPEED_THROUGH_TURBULENCE = 2  # V_g [m/s]: speed of the frozen field past the aircraft
TURBULENCE_INPUT_TURBULENCE_FREQUENCY = 3  # omega_g [rad/s]: temporal frequency omega = V Omega
TURBULENCE_INPUT_HEIGHT_ABOVE_GROUND = 4  # h_g [m]: height of the aircraft above the ground
TURBULENCE_INPUT_WIND_SPEED_AT_20_FT = 5  # W_20 [m/s]: mean wind speed 20 ft above the ground
TURBULENCE_INPUT_SYMBOLS = (
    'sigma_g',
    'L_g',
    'V_g',
    'omega_g',
    'h_g',
    'W_20',
)
TURBULENCE_INPUT_NAMES = (
    'turbulence_intensity',
    'turbulence_scale_length',
    'airspeed_through_turbulence',
    'turbulence_frequency',
    'height_above_ground',
    'wind_speed_at_20_ft',
)
TURBULENCE_INPUT_UNITS = (
    'm/s',
    'm',
    'm/s',
    'rad/s',
    'm',
    'm/s',
)
TURBULENCE_INPUT_MEANINGS = (
    'rms turbulence velocity of one component',
    'scale length of one component',
    'speed of the frozen field past the aircraft',
    'temporal frequency omega = V Omega',
    'height of the aircraft above the ground',
    'mean wind speed 20 ft above the ground',
)
TURBULENCE_INPUT_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
)

# rotor_input layout
N_ROTOR_INPUT = 31
ROTOR_INPUT_FORWARD_VELOCITY_RATIO = 0  # mu_x [1]: hub velocity along hub x over Omega R
ROTOR_INPUT_LATERAL_VELOCITY_RATIO = 1  # mu_y [1]: hub velocity along hub y over Omega R
ROTOR_INPUT_NORMAL_VELOCITY_RATIO = 2  # mu_z [1]: hub velocity down the shaft over Omega R
ROTOR_INPUT_UNIFORM_INFLOW = 3  # lambda_0 [1]: uniform induced inflow down the shaft over Omega R
ROTOR_INPUT_LONGITUDINAL_INFLOW = 4  # lambda_1c [1]: inflow cos(psi) gradient over Omega R
ROTOR_INPUT_LATERAL_INFLOW = 5  # lambda_1s [1]: inflow sin(psi) gradient over Omega R
ROTOR_INPUT_ROLL_RATE_RATIO = 6  # p_bar_h [1]: hub roll rate over Omega
ROTOR_INPUT_PITCH_RATE_RATIO = 7  # q_bar_h [1]: hub pitch rate over Omega
ROTOR_INPUT_YAW_RATE_RATIO = 8  # r_bar_h [1]: hub yaw rate about the shaft over Omega
ROTOR_INPUT_ROLL_ACCELERATION_RATIO = 9  # p_bar_h_p [1]: roll acceleration over Omega^2
ROTOR_INPUT_PITCH_ACCELERATION_RATIO = 10  # q_bar_h_p [1]: pitch acceleration over Omega^2
ROTOR_INPUT_COLLECTIVE_PITCH = 11  # theta_0 [rad]: collective blade pitch
ROTOR_INPUT_LONGITUDINAL_CYCLIC = 12  # theta_1s [rad]: sin(psi) cyclic blade pitch
ROTOR_INPUT_LATERAL_CYCLIC = 13  # theta_1c [rad]: cos(psi) cyclic blade pitch
ROTOR_INPUT_CONING = 14  # beta_0 [rad]: multiblade coning
ROTOR_INPUT_LONGITUDINAL_FLAPPING = 15  # beta_1c [rad]: cos(psi) flap (up over the tail: disc tilted forward)
ROTOR_INPUT_LATERAL_FLAPPING = 16  # beta_1s [rad]: sin(psi) flap (up at psi = 90 deg)
ROTOR_INPUT_CONING_RATE = 17  # beta_0_p [1]: d beta_0 / d psi
ROTOR_INPUT_LONGITUDINAL_FLAPPING_RATE = 18  # beta_1c_p [1]: d beta_1c / d psi
ROTOR_INPUT_LATERAL_FLAPPING_RATE = 19  # beta_1s_p [1]: d beta_1s / d psi
ROTOR_INPUT_ROTOR_SPEED = 20  # Omega [rad/s]: rotor angular speed
ROTOR_INPUT_AIR_DENSITY = 21  # rho [kg/m^3]: air density
ROTOR_INPUT_RADIUS_OVER_HEIGHT = 22  # R_over_h [1]: rotor radius over hub height above ground; 0: none
ROTOR_INPUT_COLLECTIVE_LAG = 23  # zeta_0 [rad]: multiblade collective lag
ROTOR_INPUT_LONGITUDINAL_LAG = 24  # zeta_1c [rad]: cos(psi) lag
ROTOR_INPUT_LATERAL_LAG = 25  # zeta_1s [rad]: sin(psi) lag
ROTOR_INPUT_COLLECTIVE_LAG_RATE = 26  # zeta_0_p [1]: d zeta_0 / d psi
ROTOR_INPUT_LONGITUDINAL_LAG_RATE = 27  # zeta_1c_p [1]: d zeta_1c / d psi
ROTOR_INPUT_LATERAL_LAG_RATE = 28  # zeta_1s_p [1]: d zeta_1s / d psi
ROTOR_INPUT_ROTOR_ACCELERATION_RATIO = 29  # Omega_p [1]: Omega' / Omega = (d Omega / dt) / Omega^2
ROTOR_INPUT_YAW_ACCELERATION_RATIO = 30  # r_bar_h_p [1]: hub yaw acceleration about the shaft / Omega^2
ROTOR_INPUT_SYMBOLS = (
    'mu_x',
    'mu_y',
    'mu_z',
    'lambda_0',
    'lambda_1c',
    'lambda_1s',
    'p_bar_h',
    'q_bar_h',
    'r_bar_h',
    'p_bar_h_p',
    'q_bar_h_p',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'beta_0',
    'beta_1c',
    'beta_1s',
    'beta_0_p',
    'beta_1c_p',
    'beta_1s_p',
    'Omega',
    'rho',
    'R_over_h',
    'zeta_0',
    'zeta_1c',
    'zeta_1s',
    'zeta_0_p',
    'zeta_1c_p',
    'zeta_1s_p',
    'Omega_p',
    'r_bar_h_p',
)
ROTOR_INPUT_NAMES = (
    'forward_velocity_ratio',
    'lateral_velocity_ratio',
    'normal_velocity_ratio',
    'uniform_inflow',
    'longitudinal_inflow',
    'lateral_inflow',
    'roll_rate_ratio',
    'pitch_rate_ratio',
    'yaw_rate_ratio',
    'roll_acceleration_ratio',
    'pitch_acceleration_ratio',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'coning',
    'longitudinal_flapping',
    'lateral_flapping',
    'coning_rate',
    'longitudinal_flapping_rate',
    'lateral_flapping_rate',
    'rotor_speed',
    'air_density',
    'radius_over_height',
    'collective_lag',
    'longitudinal_lag',
    'lateral_lag',
    'collective_lag_rate',
    'longitudinal_lag_rate',
    'lateral_lag_rate',
    'rotor_acceleration_ratio',
    'yaw_acceleration_ratio',
)
ROTOR_INPUT_UNITS = (
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    '1',
    '1',
    '1',
    'rad/s',
    'kg/m^3',
    '1',
    'rad',
    'rad',
    'rad',
    '1',
    '1',
    '1',
    '1',
    '1',
)
ROTOR_INPUT_MEANINGS = (
    'hub velocity along hub x over Omega R',
    'hub velocity along hub y over Omega R',
    'hub velocity down the shaft over Omega R',
    'uniform induced inflow down the shaft over Omega R',
    'inflow cos(psi) gradient over Omega R',
    'inflow sin(psi) gradient over Omega R',
    'hub roll rate over Omega',
    'hub pitch rate over Omega',
    'hub yaw rate about the shaft over Omega',
    'roll acceleration over Omega^2',
    'pitch acceleration over Omega^2',
    'collective blade pitch',
    'sin(psi) cyclic blade pitch',
    'cos(psi) cyclic blade pitch',
    'multiblade coning',
    'cos(psi) flap (up over the tail: disc tilted forward)',
    'sin(psi) flap (up at psi = 90 deg)',
    'd beta_0 / d psi',
    'd beta_1c / d psi',
    'd beta_1s / d psi',
    'rotor angular speed',
    'air density',
    'rotor radius over hub height above ground; 0: none',
    'multiblade collective lag',
    'cos(psi) lag',
    'sin(psi) lag',
    'd zeta_0 / d psi',
    'd zeta_1c / d psi',
    'd zeta_1s / d psi',
    "Omega' / Omega = (d Omega / dt) / Omega^2",
    'hub yaw acceleration about the shaft / Omega^2',
)
ROTOR_INPUT_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# blade_element_data layout
N_BLADE_ELEMENT_DATA = 2
BLADE_ELEMENT_DATA_ROOT_CUTOUT = 0  # r_cut [m]: start of the blades' aerodynamic span, from the shaft
BLADE_ELEMENT_DATA_TIP_LOSS_SWITCH = 1  # s_F [1]: 1: Prandtl's tip loss on the section lift, 0: none
BLADE_ELEMENT_DATA_SYMBOLS = (
    'r_cut',
    's_F',
)
BLADE_ELEMENT_DATA_NAMES = (
    'root_cutout',
    'tip_loss_switch',
)
BLADE_ELEMENT_DATA_UNITS = (
    'm',
    '1',
)
BLADE_ELEMENT_DATA_MEANINGS = (
    "start of the blades' aerodynamic span, from the shaft",
    "1: Prandtl's tip loss on the section lift, 0: none",
)
BLADE_ELEMENT_DATA_DEFAULTS = (
    None,
    None,
)

# aircraft_state layout
N_AIRCRAFT_STATE = 29
AIRCRAFT_STATE_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
AIRCRAFT_STATE_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
AIRCRAFT_STATE_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
AIRCRAFT_STATE_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
AIRCRAFT_STATE_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
AIRCRAFT_STATE_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
AIRCRAFT_STATE_ROLL_ATTITUDE = 6  # Phi [rad]: Euler roll angle (third rotation, about body x)
AIRCRAFT_STATE_PITCH_ATTITUDE = 7  # Theta [rad]: Euler pitch angle (second rotation)
AIRCRAFT_STATE_HEADING = 8  # Psi [rad]: Euler yaw angle (first rotation, about Earth z)
AIRCRAFT_STATE_NORTH_POSITION = 9  # x_E [m]: cg position along Earth x (north)
AIRCRAFT_STATE_EAST_POSITION = 10  # y_E [m]: cg position along Earth y (east)
AIRCRAFT_STATE_DOWN_POSITION = 11  # z_E [m]: cg position along Earth z (down)
AIRCRAFT_STATE_CONING = 12  # beta_0 [rad]: main-rotor multiblade coning
AIRCRAFT_STATE_LONGITUDINAL_FLAPPING = 13  # beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
AIRCRAFT_STATE_LATERAL_FLAPPING = 14  # beta_1s [rad]: sin(psi) flap, hub axes
AIRCRAFT_STATE_CONING_RATE = 15  # beta_0_dot [rad/s]: d beta_0 / dt
AIRCRAFT_STATE_LONGITUDINAL_FLAPPING_RATE = 16  # beta_1c_dot [rad/s]: d beta_1c / dt
AIRCRAFT_STATE_LATERAL_FLAPPING_RATE = 17  # beta_1s_dot [rad/s]: d beta_1s / dt
AIRCRAFT_STATE_UNIFORM_INFLOW = 18  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
AIRCRAFT_STATE_LATERAL_INFLOW = 19  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
AIRCRAFT_STATE_LONGITUDINAL_INFLOW = 20  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
AIRCRAFT_STATE_TAIL_ROTOR_INFLOW = 21  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
AIRCRAFT_STATE_ROTOR_SPEED = 22  # Omega [rad/s]: main-rotor angular speed
AIRCRAFT_STATE_ENGINE_TORQUE = 23  # Q_e [N*m]: engine torque referred to the main-rotor shaft
AIRCRAFT_STATE_GOVERNOR_INTEGRAL = 24  # x_gov [rad]: time integral of the rotor-speed error
AIRCRAFT_STATE_COLLECTIVE_PITCH = 25  # theta_0 [rad]: main-rotor collective blade pitch
AIRCRAFT_STATE_LONGITUDINAL_CYCLIC = 26  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_LATERAL_CYCLIC = 27  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_TAIL_ROTOR_COLLECTIVE = 28  # theta_0T [rad]: tail-rotor collective blade pitch
AIRCRAFT_STATE_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'Phi',
    'Theta',
    'Psi',
    'x_E',
    'y_E',
    'z_E',
    'beta_0',
    'beta_1c',
    'beta_1s',
    'beta_0_dot',
    'beta_1c_dot',
    'beta_1s_dot',
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'Omega',
    'Q_e',
    'x_gov',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
)
AIRCRAFT_STATE_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'roll_attitude',
    'pitch_attitude',
    'heading',
    'north_position',
    'east_position',
    'down_position',
    'coning',
    'longitudinal_flapping',
    'lateral_flapping',
    'coning_rate',
    'longitudinal_flapping_rate',
    'lateral_flapping_rate',
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'rotor_speed',
    'engine_torque',
    'governor_integral',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
)
AIRCRAFT_STATE_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad',
    'rad',
    'rad',
    'm',
    'm',
    'm',
    'rad',
    'rad',
    'rad',
    'rad/s',
    'rad/s',
    'rad/s',
    '1',
    '1',
    '1',
    '1',
    'rad/s',
    'N*m',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
)
AIRCRAFT_STATE_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'Euler yaw angle (first rotation, about Earth z)',
    'cg position along Earth x (north)',
    'cg position along Earth y (east)',
    'cg position along Earth z (down)',
    'main-rotor multiblade coning',
    'cos(psi) flap, hub axes (+: disc forward)',
    'sin(psi) flap, hub axes',
    'd beta_0 / dt',
    'd beta_1c / dt',
    'd beta_1s / dt',
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'main-rotor angular speed',
    'engine torque referred to the main-rotor shaft',
    'time integral of the rotor-speed error',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
)
AIRCRAFT_STATE_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# aircraft_state_fixed_speed layout
N_AIRCRAFT_STATE_FIXED_SPEED = 26
AIRCRAFT_STATE_FIXED_SPEED_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
AIRCRAFT_STATE_FIXED_SPEED_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
AIRCRAFT_STATE_FIXED_SPEED_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
AIRCRAFT_STATE_FIXED_SPEED_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
AIRCRAFT_STATE_FIXED_SPEED_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
AIRCRAFT_STATE_FIXED_SPEED_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
AIRCRAFT_STATE_FIXED_SPEED_ROLL_ATTITUDE = 6  # Phi [rad]: Euler roll angle (third rotation, about body x)
AIRCRAFT_STATE_FIXED_SPEED_PITCH_ATTITUDE = 7  # Theta [rad]: Euler pitch angle (second rotation)
AIRCRAFT_STATE_FIXED_SPEED_HEADING = 8  # Psi [rad]: Euler yaw angle (first rotation, about Earth z)
AIRCRAFT_STATE_FIXED_SPEED_NORTH_POSITION = 9  # x_E [m]: cg position along Earth x (north)
AIRCRAFT_STATE_FIXED_SPEED_EAST_POSITION = 10  # y_E [m]: cg position along Earth y (east)
AIRCRAFT_STATE_FIXED_SPEED_DOWN_POSITION = 11  # z_E [m]: cg position along Earth z (down)
AIRCRAFT_STATE_FIXED_SPEED_CONING = 12  # beta_0 [rad]: main-rotor multiblade coning
AIRCRAFT_STATE_FIXED_SPEED_LONGITUDINAL_FLAPPING = 13  # beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
AIRCRAFT_STATE_FIXED_SPEED_LATERAL_FLAPPING = 14  # beta_1s [rad]: sin(psi) flap, hub axes
AIRCRAFT_STATE_FIXED_SPEED_CONING_RATE = 15  # beta_0_dot [rad/s]: d beta_0 / dt
AIRCRAFT_STATE_FIXED_SPEED_LONGITUDINAL_FLAPPING_RATE = 16  # beta_1c_dot [rad/s]: d beta_1c / dt
AIRCRAFT_STATE_FIXED_SPEED_LATERAL_FLAPPING_RATE = 17  # beta_1s_dot [rad/s]: d beta_1s / dt
AIRCRAFT_STATE_FIXED_SPEED_UNIFORM_INFLOW = 18  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
AIRCRAFT_STATE_FIXED_SPEED_LATERAL_INFLOW = 19  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
AIRCRAFT_STATE_FIXED_SPEED_LONGITUDINAL_INFLOW = 20  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
AIRCRAFT_STATE_FIXED_SPEED_TAIL_ROTOR_INFLOW = 21  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
AIRCRAFT_STATE_FIXED_SPEED_COLLECTIVE_PITCH = 22  # theta_0 [rad]: main-rotor collective blade pitch
AIRCRAFT_STATE_FIXED_SPEED_LONGITUDINAL_CYCLIC = 23  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_FIXED_SPEED_LATERAL_CYCLIC = 24  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_FIXED_SPEED_TAIL_ROTOR_COLLECTIVE = 25  # theta_0T [rad]: tail-rotor collective blade pitch
AIRCRAFT_STATE_FIXED_SPEED_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'Phi',
    'Theta',
    'Psi',
    'x_E',
    'y_E',
    'z_E',
    'beta_0',
    'beta_1c',
    'beta_1s',
    'beta_0_dot',
    'beta_1c_dot',
    'beta_1s_dot',
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
)
AIRCRAFT_STATE_FIXED_SPEED_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'roll_attitude',
    'pitch_attitude',
    'heading',
    'north_position',
    'east_position',
    'down_position',
    'coning',
    'longitudinal_flapping',
    'lateral_flapping',
    'coning_rate',
    'longitudinal_flapping_rate',
    'lateral_flapping_rate',
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
)
AIRCRAFT_STATE_FIXED_SPEED_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad',
    'rad',
    'rad',
    'm',
    'm',
    'm',
    'rad',
    'rad',
    'rad',
    'rad/s',
    'rad/s',
    'rad/s',
    '1',
    '1',
    '1',
    '1',
    'rad',
    'rad',
    'rad',
    'rad',
)
AIRCRAFT_STATE_FIXED_SPEED_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'Euler yaw angle (first rotation, about Earth z)',
    'cg position along Earth x (north)',
    'cg position along Earth y (east)',
    'cg position along Earth z (down)',
    'main-rotor multiblade coning',
    'cos(psi) flap, hub axes (+: disc forward)',
    'sin(psi) flap, hub axes',
    'd beta_0 / dt',
    'd beta_1c / dt',
    'd beta_1s / dt',
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
)
AIRCRAFT_STATE_FIXED_SPEED_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# aircraft_state_quasi_steady_flap layout
N_AIRCRAFT_STATE_QUASI_STEADY_FLAP = 23
AIRCRAFT_STATE_QUASI_STEADY_FLAP_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
AIRCRAFT_STATE_QUASI_STEADY_FLAP_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
AIRCRAFT_STATE_QUASI_STEADY_FLAP_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
AIRCRAFT_STATE_QUASI_STEADY_FLAP_ROLL_ATTITUDE = 6  # Phi [rad]: Euler roll angle (third rotation, about body x)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_PITCH_ATTITUDE = 7  # Theta [rad]: Euler pitch angle (second rotation)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_HEADING = 8  # Psi [rad]: Euler yaw angle (first rotation, about Earth z)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_NORTH_POSITION = 9  # x_E [m]: cg position along Earth x (north)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_EAST_POSITION = 10  # y_E [m]: cg position along Earth y (east)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_DOWN_POSITION = 11  # z_E [m]: cg position along Earth z (down)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_UNIFORM_INFLOW = 12  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
AIRCRAFT_STATE_QUASI_STEADY_FLAP_LATERAL_INFLOW = 13  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
AIRCRAFT_STATE_QUASI_STEADY_FLAP_LONGITUDINAL_INFLOW = 14  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
AIRCRAFT_STATE_QUASI_STEADY_FLAP_TAIL_ROTOR_INFLOW = 15  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
AIRCRAFT_STATE_QUASI_STEADY_FLAP_ROTOR_SPEED = 16  # Omega [rad/s]: main-rotor angular speed
AIRCRAFT_STATE_QUASI_STEADY_FLAP_ENGINE_TORQUE = 17  # Q_e [N*m]: engine torque referred to the main-rotor shaft
AIRCRAFT_STATE_QUASI_STEADY_FLAP_GOVERNOR_INTEGRAL = 18  # x_gov [rad]: time integral of the rotor-speed error
AIRCRAFT_STATE_QUASI_STEADY_FLAP_COLLECTIVE_PITCH = 19  # theta_0 [rad]: main-rotor collective blade pitch
AIRCRAFT_STATE_QUASI_STEADY_FLAP_LONGITUDINAL_CYCLIC = 20  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_QUASI_STEADY_FLAP_LATERAL_CYCLIC = 21  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_QUASI_STEADY_FLAP_TAIL_ROTOR_COLLECTIVE = 22  # theta_0T [rad]: tail-rotor collective blade pitch
AIRCRAFT_STATE_QUASI_STEADY_FLAP_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'Phi',
    'Theta',
    'Psi',
    'x_E',
    'y_E',
    'z_E',
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'Omega',
    'Q_e',
    'x_gov',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'roll_attitude',
    'pitch_attitude',
    'heading',
    'north_position',
    'east_position',
    'down_position',
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'rotor_speed',
    'engine_torque',
    'governor_integral',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad',
    'rad',
    'rad',
    'm',
    'm',
    'm',
    '1',
    '1',
    '1',
    '1',
    'rad/s',
    'N*m',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'Euler yaw angle (first rotation, about Earth z)',
    'cg position along Earth x (north)',
    'cg position along Earth y (east)',
    'cg position along Earth z (down)',
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'main-rotor angular speed',
    'engine torque referred to the main-rotor shaft',
    'time integral of the rotor-speed error',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
)
AIRCRAFT_STATE_QUASI_STEADY_FLAP_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# aircraft_state_static_inflow layout
N_AIRCRAFT_STATE_STATIC_INFLOW = 25
AIRCRAFT_STATE_STATIC_INFLOW_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
AIRCRAFT_STATE_STATIC_INFLOW_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
AIRCRAFT_STATE_STATIC_INFLOW_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
AIRCRAFT_STATE_STATIC_INFLOW_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
AIRCRAFT_STATE_STATIC_INFLOW_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
AIRCRAFT_STATE_STATIC_INFLOW_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
AIRCRAFT_STATE_STATIC_INFLOW_ROLL_ATTITUDE = 6  # Phi [rad]: Euler roll angle (third rotation, about body x)
AIRCRAFT_STATE_STATIC_INFLOW_PITCH_ATTITUDE = 7  # Theta [rad]: Euler pitch angle (second rotation)
AIRCRAFT_STATE_STATIC_INFLOW_HEADING = 8  # Psi [rad]: Euler yaw angle (first rotation, about Earth z)
AIRCRAFT_STATE_STATIC_INFLOW_NORTH_POSITION = 9  # x_E [m]: cg position along Earth x (north)
AIRCRAFT_STATE_STATIC_INFLOW_EAST_POSITION = 10  # y_E [m]: cg position along Earth y (east)
AIRCRAFT_STATE_STATIC_INFLOW_DOWN_POSITION = 11  # z_E [m]: cg position along Earth z (down)
AIRCRAFT_STATE_STATIC_INFLOW_CONING = 12  # beta_0 [rad]: main-rotor multiblade coning
AIRCRAFT_STATE_STATIC_INFLOW_LONGITUDINAL_FLAPPING = 13  # beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
AIRCRAFT_STATE_STATIC_INFLOW_LATERAL_FLAPPING = 14  # beta_1s [rad]: sin(psi) flap, hub axes
AIRCRAFT_STATE_STATIC_INFLOW_CONING_RATE = 15  # beta_0_dot [rad/s]: d beta_0 / dt
AIRCRAFT_STATE_STATIC_INFLOW_LONGITUDINAL_FLAPPING_RATE = 16  # beta_1c_dot [rad/s]: d beta_1c / dt
AIRCRAFT_STATE_STATIC_INFLOW_LATERAL_FLAPPING_RATE = 17  # beta_1s_dot [rad/s]: d beta_1s / dt
AIRCRAFT_STATE_STATIC_INFLOW_ROTOR_SPEED = 18  # Omega [rad/s]: main-rotor angular speed
AIRCRAFT_STATE_STATIC_INFLOW_ENGINE_TORQUE = 19  # Q_e [N*m]: engine torque referred to the main-rotor shaft
AIRCRAFT_STATE_STATIC_INFLOW_GOVERNOR_INTEGRAL = 20  # x_gov [rad]: time integral of the rotor-speed error
AIRCRAFT_STATE_STATIC_INFLOW_COLLECTIVE_PITCH = 21  # theta_0 [rad]: main-rotor collective blade pitch
AIRCRAFT_STATE_STATIC_INFLOW_LONGITUDINAL_CYCLIC = 22  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_STATIC_INFLOW_LATERAL_CYCLIC = 23  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_STATIC_INFLOW_TAIL_ROTOR_COLLECTIVE = 24  # theta_0T [rad]: tail-rotor collective blade pitch
AIRCRAFT_STATE_STATIC_INFLOW_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'Phi',
    'Theta',
    'Psi',
    'x_E',
    'y_E',
    'z_E',
    'beta_0',
    'beta_1c',
    'beta_1s',
    'beta_0_dot',
    'beta_1c_dot',
    'beta_1s_dot',
    'Omega',
    'Q_e',
    'x_gov',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
)
AIRCRAFT_STATE_STATIC_INFLOW_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'roll_attitude',
    'pitch_attitude',
    'heading',
    'north_position',
    'east_position',
    'down_position',
    'coning',
    'longitudinal_flapping',
    'lateral_flapping',
    'coning_rate',
    'longitudinal_flapping_rate',
    'lateral_flapping_rate',
    'rotor_speed',
    'engine_torque',
    'governor_integral',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
)
AIRCRAFT_STATE_STATIC_INFLOW_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad',
    'rad',
    'rad',
    'm',
    'm',
    'm',
    'rad',
    'rad',
    'rad',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'N*m',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
)
AIRCRAFT_STATE_STATIC_INFLOW_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'Euler yaw angle (first rotation, about Earth z)',
    'cg position along Earth x (north)',
    'cg position along Earth y (east)',
    'cg position along Earth z (down)',
    'main-rotor multiblade coning',
    'cos(psi) flap, hub axes (+: disc forward)',
    'sin(psi) flap, hub axes',
    'd beta_0 / dt',
    'd beta_1c / dt',
    'd beta_1s / dt',
    'main-rotor angular speed',
    'engine torque referred to the main-rotor shaft',
    'time integral of the rotor-speed error',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
)
AIRCRAFT_STATE_STATIC_INFLOW_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# aircraft_state_lag layout
N_AIRCRAFT_STATE_LAG = 35
AIRCRAFT_STATE_LAG_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
AIRCRAFT_STATE_LAG_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
AIRCRAFT_STATE_LAG_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
AIRCRAFT_STATE_LAG_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
AIRCRAFT_STATE_LAG_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
AIRCRAFT_STATE_LAG_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
AIRCRAFT_STATE_LAG_ROLL_ATTITUDE = 6  # Phi [rad]: Euler roll angle (third rotation, about body x)
AIRCRAFT_STATE_LAG_PITCH_ATTITUDE = 7  # Theta [rad]: Euler pitch angle (second rotation)
AIRCRAFT_STATE_LAG_HEADING = 8  # Psi [rad]: Euler yaw angle (first rotation, about Earth z)
AIRCRAFT_STATE_LAG_NORTH_POSITION = 9  # x_E [m]: cg position along Earth x (north)
AIRCRAFT_STATE_LAG_EAST_POSITION = 10  # y_E [m]: cg position along Earth y (east)
AIRCRAFT_STATE_LAG_DOWN_POSITION = 11  # z_E [m]: cg position along Earth z (down)
AIRCRAFT_STATE_LAG_CONING = 12  # beta_0 [rad]: main-rotor multiblade coning
AIRCRAFT_STATE_LAG_LONGITUDINAL_FLAPPING = 13  # beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
AIRCRAFT_STATE_LAG_LATERAL_FLAPPING = 14  # beta_1s [rad]: sin(psi) flap, hub axes
AIRCRAFT_STATE_LAG_CONING_RATE = 15  # beta_0_dot [rad/s]: d beta_0 / dt
AIRCRAFT_STATE_LAG_LONGITUDINAL_FLAPPING_RATE = 16  # beta_1c_dot [rad/s]: d beta_1c / dt
AIRCRAFT_STATE_LAG_LATERAL_FLAPPING_RATE = 17  # beta_1s_dot [rad/s]: d beta_1s / dt
AIRCRAFT_STATE_LAG_UNIFORM_INFLOW = 18  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
AIRCRAFT_STATE_LAG_LATERAL_INFLOW = 19  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
AIRCRAFT_STATE_LAG_LONGITUDINAL_INFLOW = 20  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
AIRCRAFT_STATE_LAG_TAIL_ROTOR_INFLOW = 21  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
AIRCRAFT_STATE_LAG_ROTOR_SPEED = 22  # Omega [rad/s]: main-rotor angular speed
AIRCRAFT_STATE_LAG_ENGINE_TORQUE = 23  # Q_e [N*m]: engine torque referred to the main-rotor shaft
AIRCRAFT_STATE_LAG_GOVERNOR_INTEGRAL = 24  # x_gov [rad]: time integral of the rotor-speed error
AIRCRAFT_STATE_LAG_COLLECTIVE_PITCH = 25  # theta_0 [rad]: main-rotor collective blade pitch
AIRCRAFT_STATE_LAG_LONGITUDINAL_CYCLIC = 26  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_LAG_LATERAL_CYCLIC = 27  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_LAG_TAIL_ROTOR_COLLECTIVE = 28  # theta_0T [rad]: tail-rotor collective blade pitch
AIRCRAFT_STATE_LAG_COLLECTIVE_LAG = 29  # zeta_0 [rad]: main-rotor multiblade collective lag
AIRCRAFT_STATE_LAG_LONGITUDINAL_LAG = 30  # zeta_1c [rad]: cos(psi) lag, hub axes
AIRCRAFT_STATE_LAG_LATERAL_LAG = 31  # zeta_1s [rad]: sin(psi) lag, hub axes
AIRCRAFT_STATE_LAG_COLLECTIVE_LAG_RATE = 32  # zeta_0_dot [rad/s]: d zeta_0 / dt
AIRCRAFT_STATE_LAG_LONGITUDINAL_LAG_RATE = 33  # zeta_1c_dot [rad/s]: d zeta_1c / dt
AIRCRAFT_STATE_LAG_LATERAL_LAG_RATE = 34  # zeta_1s_dot [rad/s]: d zeta_1s / dt
AIRCRAFT_STATE_LAG_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'Phi',
    'Theta',
    'Psi',
    'x_E',
    'y_E',
    'z_E',
    'beta_0',
    'beta_1c',
    'beta_1s',
    'beta_0_dot',
    'beta_1c_dot',
    'beta_1s_dot',
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'Omega',
    'Q_e',
    'x_gov',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
    'zeta_0',
    'zeta_1c',
    'zeta_1s',
    'zeta_0_dot',
    'zeta_1c_dot',
    'zeta_1s_dot',
)
AIRCRAFT_STATE_LAG_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'roll_attitude',
    'pitch_attitude',
    'heading',
    'north_position',
    'east_position',
    'down_position',
    'coning',
    'longitudinal_flapping',
    'lateral_flapping',
    'coning_rate',
    'longitudinal_flapping_rate',
    'lateral_flapping_rate',
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'rotor_speed',
    'engine_torque',
    'governor_integral',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
    'collective_lag',
    'longitudinal_lag',
    'lateral_lag',
    'collective_lag_rate',
    'longitudinal_lag_rate',
    'lateral_lag_rate',
)
AIRCRAFT_STATE_LAG_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad',
    'rad',
    'rad',
    'm',
    'm',
    'm',
    'rad',
    'rad',
    'rad',
    'rad/s',
    'rad/s',
    'rad/s',
    '1',
    '1',
    '1',
    '1',
    'rad/s',
    'N*m',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad/s',
    'rad/s',
    'rad/s',
)
AIRCRAFT_STATE_LAG_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'Euler yaw angle (first rotation, about Earth z)',
    'cg position along Earth x (north)',
    'cg position along Earth y (east)',
    'cg position along Earth z (down)',
    'main-rotor multiblade coning',
    'cos(psi) flap, hub axes (+: disc forward)',
    'sin(psi) flap, hub axes',
    'd beta_0 / dt',
    'd beta_1c / dt',
    'd beta_1s / dt',
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'main-rotor angular speed',
    'engine torque referred to the main-rotor shaft',
    'time integral of the rotor-speed error',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
    'main-rotor multiblade collective lag',
    'cos(psi) lag, hub axes',
    'sin(psi) lag, hub axes',
    'd zeta_0 / dt',
    'd zeta_1c / dt',
    'd zeta_1s / dt',
)
AIRCRAFT_STATE_LAG_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# aircraft_state_blade_element layout
N_AIRCRAFT_STATE_BLADE_ELEMENT = 32
AIRCRAFT_STATE_BLADE_ELEMENT_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
AIRCRAFT_STATE_BLADE_ELEMENT_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
AIRCRAFT_STATE_BLADE_ELEMENT_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
AIRCRAFT_STATE_BLADE_ELEMENT_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
AIRCRAFT_STATE_BLADE_ELEMENT_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
AIRCRAFT_STATE_BLADE_ELEMENT_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
AIRCRAFT_STATE_BLADE_ELEMENT_ROLL_ATTITUDE = 6  # Phi [rad]: Euler roll angle (third rotation, about body x)
AIRCRAFT_STATE_BLADE_ELEMENT_PITCH_ATTITUDE = 7  # Theta [rad]: Euler pitch angle (second rotation)
AIRCRAFT_STATE_BLADE_ELEMENT_HEADING = 8  # Psi [rad]: Euler yaw angle (first rotation, about Earth z)
AIRCRAFT_STATE_BLADE_ELEMENT_NORTH_POSITION = 9  # x_E [m]: cg position along Earth x (north)
AIRCRAFT_STATE_BLADE_ELEMENT_EAST_POSITION = 10  # y_E [m]: cg position along Earth y (east)
AIRCRAFT_STATE_BLADE_ELEMENT_DOWN_POSITION = 11  # z_E [m]: cg position along Earth z (down)
AIRCRAFT_STATE_BLADE_ELEMENT_BLADE_FLAP_1 = 12  # beta_1 [rad]: flap angle of blade 1 about its hinge, up
AIRCRAFT_STATE_BLADE_ELEMENT_BLADE_FLAP_RATE_1 = 13  # beta_dot_1 [rad/s]: d beta_1 / dt
AIRCRAFT_STATE_BLADE_ELEMENT_BLADE_FLAP_2 = 14  # beta_2 [rad]: flap angle of blade 2 about its hinge, up
AIRCRAFT_STATE_BLADE_ELEMENT_BLADE_FLAP_RATE_2 = 15  # beta_dot_2 [rad/s]: d beta_2 / dt
AIRCRAFT_STATE_BLADE_ELEMENT_BLADE_FLAP_3 = 16  # beta_3 [rad]: flap angle of blade 3 about its hinge, up
AIRCRAFT_STATE_BLADE_ELEMENT_BLADE_FLAP_RATE_3 = 17  # beta_dot_3 [rad/s]: d beta_3 / dt
AIRCRAFT_STATE_BLADE_ELEMENT_BLADE_FLAP_4 = 18  # beta_4 [rad]: flap angle of blade 4 about its hinge, up
AIRCRAFT_STATE_BLADE_ELEMENT_BLADE_FLAP_RATE_4 = 19  # beta_dot_4 [rad/s]: d beta_4 / dt
AIRCRAFT_STATE_BLADE_ELEMENT_ROTOR_AZIMUTH = 20  # psi_R [rad]: azimuth of blade 1 (zero over the tail), d/dt = Omega
AIRCRAFT_STATE_BLADE_ELEMENT_UNIFORM_INFLOW = 21  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
AIRCRAFT_STATE_BLADE_ELEMENT_LATERAL_INFLOW = 22  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
AIRCRAFT_STATE_BLADE_ELEMENT_LONGITUDINAL_INFLOW = 23  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
AIRCRAFT_STATE_BLADE_ELEMENT_TAIL_ROTOR_INFLOW = 24  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
AIRCRAFT_STATE_BLADE_ELEMENT_ROTOR_SPEED = 25  # Omega [rad/s]: main-rotor angular speed
AIRCRAFT_STATE_BLADE_ELEMENT_ENGINE_TORQUE = 26  # Q_e [N*m]: engine torque referred to the main-rotor shaft
AIRCRAFT_STATE_BLADE_ELEMENT_GOVERNOR_INTEGRAL = 27  # x_gov [rad]: time integral of the rotor-speed error
AIRCRAFT_STATE_BLADE_ELEMENT_COLLECTIVE_PITCH = 28  # theta_0 [rad]: main-rotor collective blade pitch
AIRCRAFT_STATE_BLADE_ELEMENT_LONGITUDINAL_CYCLIC = 29  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_BLADE_ELEMENT_LATERAL_CYCLIC = 30  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_BLADE_ELEMENT_TAIL_ROTOR_COLLECTIVE = 31  # theta_0T [rad]: tail-rotor collective blade pitch
AIRCRAFT_STATE_BLADE_ELEMENT_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'Phi',
    'Theta',
    'Psi',
    'x_E',
    'y_E',
    'z_E',
    'beta_1',
    'beta_dot_1',
    'beta_2',
    'beta_dot_2',
    'beta_3',
    'beta_dot_3',
    'beta_4',
    'beta_dot_4',
    'psi_R',
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'Omega',
    'Q_e',
    'x_gov',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
)
AIRCRAFT_STATE_BLADE_ELEMENT_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'roll_attitude',
    'pitch_attitude',
    'heading',
    'north_position',
    'east_position',
    'down_position',
    'blade_flap_1',
    'blade_flap_rate_1',
    'blade_flap_2',
    'blade_flap_rate_2',
    'blade_flap_3',
    'blade_flap_rate_3',
    'blade_flap_4',
    'blade_flap_rate_4',
    'rotor_azimuth',
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'rotor_speed',
    'engine_torque',
    'governor_integral',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
)
AIRCRAFT_STATE_BLADE_ELEMENT_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad',
    'rad',
    'rad',
    'm',
    'm',
    'm',
    'rad',
    'rad/s',
    'rad',
    'rad/s',
    'rad',
    'rad/s',
    'rad',
    'rad/s',
    'rad',
    '1',
    '1',
    '1',
    '1',
    'rad/s',
    'N*m',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
)
AIRCRAFT_STATE_BLADE_ELEMENT_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'Euler yaw angle (first rotation, about Earth z)',
    'cg position along Earth x (north)',
    'cg position along Earth y (east)',
    'cg position along Earth z (down)',
    'flap angle of blade 1 about its hinge, up',
    'd beta_1 / dt',
    'flap angle of blade 2 about its hinge, up',
    'd beta_2 / dt',
    'flap angle of blade 3 about its hinge, up',
    'd beta_3 / dt',
    'flap angle of blade 4 about its hinge, up',
    'd beta_4 / dt',
    'azimuth of blade 1 (zero over the tail), d/dt = Omega',
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'main-rotor angular speed',
    'engine torque referred to the main-rotor shaft',
    'time integral of the rotor-speed error',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
)
AIRCRAFT_STATE_BLADE_ELEMENT_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# aircraft_state_quaternion layout
N_AIRCRAFT_STATE_QUATERNION = 30
AIRCRAFT_STATE_QUATERNION_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
AIRCRAFT_STATE_QUATERNION_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
AIRCRAFT_STATE_QUATERNION_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
AIRCRAFT_STATE_QUATERNION_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
AIRCRAFT_STATE_QUATERNION_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
AIRCRAFT_STATE_QUATERNION_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
AIRCRAFT_STATE_QUATERNION_ATTITUDE_QUATERNION_0 = 6  # q_0 [1]: attitude quaternion, scalar part cos(angle / 2)
AIRCRAFT_STATE_QUATERNION_ATTITUDE_QUATERNION_1 = 7  # q_1 [1]: attitude quaternion, x (north) vector part
AIRCRAFT_STATE_QUATERNION_ATTITUDE_QUATERNION_2 = 8  # q_2 [1]: attitude quaternion, y (east) vector part
AIRCRAFT_STATE_QUATERNION_ATTITUDE_QUATERNION_3 = 9  # q_3 [1]: attitude quaternion, z (down) vector part
AIRCRAFT_STATE_QUATERNION_NORTH_POSITION = 10  # x_E [m]: cg position along Earth x (north)
AIRCRAFT_STATE_QUATERNION_EAST_POSITION = 11  # y_E [m]: cg position along Earth y (east)
AIRCRAFT_STATE_QUATERNION_DOWN_POSITION = 12  # z_E [m]: cg position along Earth z (down)
AIRCRAFT_STATE_QUATERNION_CONING = 13  # beta_0 [rad]: main-rotor multiblade coning
AIRCRAFT_STATE_QUATERNION_LONGITUDINAL_FLAPPING = 14  # beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
AIRCRAFT_STATE_QUATERNION_LATERAL_FLAPPING = 15  # beta_1s [rad]: sin(psi) flap, hub axes
AIRCRAFT_STATE_QUATERNION_CONING_RATE = 16  # beta_0_dot [rad/s]: d beta_0 / dt
AIRCRAFT_STATE_QUATERNION_LONGITUDINAL_FLAPPING_RATE = 17  # beta_1c_dot [rad/s]: d beta_1c / dt
AIRCRAFT_STATE_QUATERNION_LATERAL_FLAPPING_RATE = 18  # beta_1s_dot [rad/s]: d beta_1s / dt
AIRCRAFT_STATE_QUATERNION_UNIFORM_INFLOW = 19  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
AIRCRAFT_STATE_QUATERNION_LATERAL_INFLOW = 20  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
AIRCRAFT_STATE_QUATERNION_LONGITUDINAL_INFLOW = 21  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
AIRCRAFT_STATE_QUATERNION_TAIL_ROTOR_INFLOW = 22  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
AIRCRAFT_STATE_QUATERNION_ROTOR_SPEED = 23  # Omega [rad/s]: main-rotor angular speed
AIRCRAFT_STATE_QUATERNION_ENGINE_TORQUE = 24  # Q_e [N*m]: engine torque referred to the main-rotor shaft
AIRCRAFT_STATE_QUATERNION_GOVERNOR_INTEGRAL = 25  # x_gov [rad]: time integral of the rotor-speed error
AIRCRAFT_STATE_QUATERNION_COLLECTIVE_PITCH = 26  # theta_0 [rad]: main-rotor collective blade pitch
AIRCRAFT_STATE_QUATERNION_LONGITUDINAL_CYCLIC = 27  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_QUATERNION_LATERAL_CYCLIC = 28  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
AIRCRAFT_STATE_QUATERNION_TAIL_ROTOR_COLLECTIVE = 29  # theta_0T [rad]: tail-rotor collective blade pitch
AIRCRAFT_STATE_QUATERNION_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'q_0',
    'q_1',
    'q_2',
    'q_3',
    'x_E',
    'y_E',
    'z_E',
    'beta_0',
    'beta_1c',
    'beta_1s',
    'beta_0_dot',
    'beta_1c_dot',
    'beta_1s_dot',
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'Omega',
    'Q_e',
    'x_gov',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
)
AIRCRAFT_STATE_QUATERNION_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'attitude_quaternion_0',
    'attitude_quaternion_1',
    'attitude_quaternion_2',
    'attitude_quaternion_3',
    'north_position',
    'east_position',
    'down_position',
    'coning',
    'longitudinal_flapping',
    'lateral_flapping',
    'coning_rate',
    'longitudinal_flapping_rate',
    'lateral_flapping_rate',
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'rotor_speed',
    'engine_torque',
    'governor_integral',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
)
AIRCRAFT_STATE_QUATERNION_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    '1',
    '1',
    '1',
    '1',
    'm',
    'm',
    'm',
    'rad',
    'rad',
    'rad',
    'rad/s',
    'rad/s',
    'rad/s',
    '1',
    '1',
    '1',
    '1',
    'rad/s',
    'N*m',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
)
AIRCRAFT_STATE_QUATERNION_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'attitude quaternion, scalar part cos(angle / 2)',
    'attitude quaternion, x (north) vector part',
    'attitude quaternion, y (east) vector part',
    'attitude quaternion, z (down) vector part',
    'cg position along Earth x (north)',
    'cg position along Earth y (east)',
    'cg position along Earth z (down)',
    'main-rotor multiblade coning',
    'cos(psi) flap, hub axes (+: disc forward)',
    'sin(psi) flap, hub axes',
    'd beta_0 / dt',
    'd beta_1c / dt',
    'd beta_1s / dt',
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'main-rotor angular speed',
    'engine torque referred to the main-rotor shaft',
    'time integral of the rotor-speed error',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
)
AIRCRAFT_STATE_QUATERNION_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# quaternion layout
N_QUATERNION = 4
QUATERNION_ATTITUDE_QUATERNION_0 = 0  # q_0 [1]: attitude quaternion, scalar part cos(angle / 2)
QUATERNION_ATTITUDE_QUATERNION_1 = 1  # q_1 [1]: attitude quaternion, x (north) vector part
QUATERNION_ATTITUDE_QUATERNION_2 = 2  # q_2 [1]: attitude quaternion, y (east) vector part
QUATERNION_ATTITUDE_QUATERNION_3 = 3  # q_3 [1]: attitude quaternion, z (down) vector part
QUATERNION_SYMBOLS = (
    'q_0',
    'q_1',
    'q_2',
    'q_3',
)
QUATERNION_NAMES = (
    'attitude_quaternion_0',
    'attitude_quaternion_1',
    'attitude_quaternion_2',
    'attitude_quaternion_3',
)
QUATERNION_UNITS = (
    '1',
    '1',
    '1',
    '1',
)
QUATERNION_MEANINGS = (
    'attitude quaternion, scalar part cos(angle / 2)',
    'attitude quaternion, x (north) vector part',
    'attitude quaternion, y (east) vector part',
    'attitude quaternion, z (down) vector part',
)
QUATERNION_DEFAULTS = (
    None,
    None,
    None,
    None,
)

# euler_angles layout
N_EULER_ANGLES = 3
EULER_ANGLES_ROLL_ATTITUDE = 0  # Phi [rad]: Euler roll angle (third rotation, about body x)
EULER_ANGLES_PITCH_ATTITUDE = 1  # Theta [rad]: Euler pitch angle (second rotation)
EULER_ANGLES_HEADING = 2  # Psi [rad]: Euler yaw angle (first rotation, about Earth z)
EULER_ANGLES_SYMBOLS = (
    'Phi',
    'Theta',
    'Psi',
)
EULER_ANGLES_NAMES = (
    'roll_attitude',
    'pitch_attitude',
    'heading',
)
EULER_ANGLES_UNITS = (
    'rad',
    'rad',
    'rad',
)
EULER_ANGLES_MEANINGS = (
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'Euler yaw angle (first rotation, about Earth z)',
)
EULER_ANGLES_DEFAULTS = (
    None,
    None,
    None,
)

# pilot_control layout
N_PILOT_CONTROL = 4
PILOT_CONTROL_COLLECTIVE_LEVER = 0  # eta_c [1]: 0: fully down, 1: fully up
PILOT_CONTROL_LONGITUDINAL_STICK = 1  # eta_1s [1]: -1: fully aft, +1: fully forward
PILOT_CONTROL_LATERAL_STICK = 2  # eta_1c [1]: -1: fully left, +1: fully right
PILOT_CONTROL_PEDALS = 3  # eta_p [1]: -1: full left pedal, +1: full right pedal
PILOT_CONTROL_SYMBOLS = (
    'eta_c',
    'eta_1s',
    'eta_1c',
    'eta_p',
)
PILOT_CONTROL_NAMES = (
    'collective_lever',
    'longitudinal_stick',
    'lateral_stick',
    'pedals',
)
PILOT_CONTROL_UNITS = (
    '1',
    '1',
    '1',
    '1',
)
PILOT_CONTROL_MEANINGS = (
    '0: fully down, 1: fully up',
    '-1: fully aft, +1: fully forward',
    '-1: fully left, +1: fully right',
    '-1: full left pedal, +1: full right pedal',
)
PILOT_CONTROL_DEFAULTS = (
    None,
    None,
    None,
    None,
)

# aircraft_output layout
N_AIRCRAFT_OUTPUT = 18
AIRCRAFT_OUTPUT_AIR_DENSITY = 0  # rho [kg/m^3]: ISA density at the flight altitude
AIRCRAFT_OUTPUT_FORWARD_VELOCITY_RATIO = 1  # mu_x [1]: hub velocity along hub x over Omega R
AIRCRAFT_OUTPUT_LATERAL_VELOCITY_RATIO = 2  # mu_y [1]: hub velocity along hub y over Omega R
AIRCRAFT_OUTPUT_NORMAL_VELOCITY_RATIO = 3  # mu_z [1]: hub velocity down the shaft over Omega R
AIRCRAFT_OUTPUT_THRUST_COEFFICIENT = 4  # C_T [1]: main-rotor thrust over rho (Omega R)^2 pi R^2
AIRCRAFT_OUTPUT_H_FORCE_COEFFICIENT = 5  # C_H [1]: main-rotor rearward in-plane force coefficient
AIRCRAFT_OUTPUT_SIDE_FORCE_COEFFICIENT = 6  # C_Y [1]: main-rotor side-force coefficient (+y_hub)
AIRCRAFT_OUTPUT_TORQUE_COEFFICIENT = 7  # C_Q [1]: main-rotor torque over rho (Omega R)^2 pi R^3
AIRCRAFT_OUTPUT_MAIN_ROTOR_THRUST = 8  # T_mr [N]: main-rotor thrust, up the shaft
AIRCRAFT_OUTPUT_MAIN_ROTOR_TORQUE = 9  # Q_R [N*m]: main-rotor aerodynamic torque
AIRCRAFT_OUTPUT_TAIL_ROTOR_THRUST = 10  # T_tr [N]: tail-rotor thrust on the airframe (after blockage)
AIRCRAFT_OUTPUT_TAIL_ROTOR_TORQUE = 11  # Q_T [N*m]: tail-rotor aerodynamic torque
AIRCRAFT_OUTPUT_TAIL_ROTOR_CONING = 12  # beta_0T [rad]: tail-rotor quasi-steady coning
AIRCRAFT_OUTPUT_TAIL_ROTOR_COSINE_FLAPPING = 13  # beta_1cT [rad]: tail-rotor cos(psi_T) flapping
AIRCRAFT_OUTPUT_TAIL_ROTOR_SINE_FLAPPING = 14  # beta_1sT [rad]: tail-rotor sin(psi_T) flapping
AIRCRAFT_OUTPUT_POWER_REQUIRED = 15  # P_req [W]: shaft power of both rotors
AIRCRAFT_OUTPUT_POWER_AVAILABLE = 16  # P_avail [W]: engine power available at the altitude: P_max delta sqrt(theta) (derivation.powerplant)
AIRCRAFT_OUTPUT_LOAD_FACTOR = 17  # n_z [1]: normal load factor, -Z / (M_a g)
AIRCRAFT_OUTPUT_SYMBOLS = (
    'rho',
    'mu_x',
    'mu_y',
    'mu_z',
    'C_T',
    'C_H',
    'C_Y',
    'C_Q',
    'T_mr',
    'Q_R',
    'T_tr',
    'Q_T',
    'beta_0T',
    'beta_1cT',
    'beta_1sT',
    'P_req',
    'P_avail',
    'n_z',
)
AIRCRAFT_OUTPUT_NAMES = (
    'air_density',
    'forward_velocity_ratio',
    'lateral_velocity_ratio',
    'normal_velocity_ratio',
    'thrust_coefficient',
    'h_force_coefficient',
    'side_force_coefficient',
    'torque_coefficient',
    'main_rotor_thrust',
    'main_rotor_torque',
    'tail_rotor_thrust',
    'tail_rotor_torque',
    'tail_rotor_coning',
    'tail_rotor_cosine_flapping',
    'tail_rotor_sine_flapping',
    'power_required',
    'power_available',
    'load_factor',
)
AIRCRAFT_OUTPUT_UNITS = (
    'kg/m^3',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    'N',
    'N*m',
    'N',
    'N*m',
    'rad',
    'rad',
    'rad',
    'W',
    'W',
    '1',
)
AIRCRAFT_OUTPUT_MEANINGS = (
    'ISA density at the flight altitude',
    'hub velocity along hub x over Omega R',
    'hub velocity along hub y over Omega R',
    'hub velocity down the shaft over Omega R',
    'main-rotor thrust over rho (Omega R)^2 pi R^2',
    'main-rotor rearward in-plane force coefficient',
    'main-rotor side-force coefficient (+y_hub)',
    'main-rotor torque over rho (Omega R)^2 pi R^3',
    'main-rotor thrust, up the shaft',
    'main-rotor aerodynamic torque',
    'tail-rotor thrust on the airframe (after blockage)',
    'tail-rotor aerodynamic torque',
    'tail-rotor quasi-steady coning',
    'tail-rotor cos(psi_T) flapping',
    'tail-rotor sin(psi_T) flapping',
    'shaft power of both rotors',
    'engine power available at the altitude: P_max delta sqrt(theta) (derivation.powerplant)',
    'normal load factor, -Z / (M_a g)',
)
AIRCRAFT_OUTPUT_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# static_inflow_output layout
N_STATIC_INFLOW_OUTPUT = 8
STATIC_INFLOW_OUTPUT_UNIFORM_INFLOW = 0  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
STATIC_INFLOW_OUTPUT_LATERAL_INFLOW = 1  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
STATIC_INFLOW_OUTPUT_LONGITUDINAL_INFLOW = 2  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
STATIC_INFLOW_OUTPUT_TAIL_ROTOR_INFLOW = 3  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
STATIC_INFLOW_OUTPUT_UNIFORM_INFLOW_RESIDUAL = 4  # lambda_0_residual [1]: d lambda_0 / d psi of the dynamic inflow at the solution (0 when converged)
STATIC_INFLOW_OUTPUT_LATERAL_INFLOW_RESIDUAL = 5  # lambda_1s_residual [1]: d lambda_1s / d psi of the dynamic inflow at the solution (0 when converged)
STATIC_INFLOW_OUTPUT_LONGITUDINAL_INFLOW_RESIDUAL = 6  # lambda_1c_residual [1]: d lambda_1c / d psi of the dynamic inflow at the solution (0 when converged)
STATIC_INFLOW_OUTPUT_TAIL_ROTOR_INFLOW_RESIDUAL = 7  # lambda_0T_residual [1]: d lambda_0T / d psi of the dynamic inflow at the solution (0 when converged)
STATIC_INFLOW_OUTPUT_SYMBOLS = (
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'lambda_0_residual',
    'lambda_1s_residual',
    'lambda_1c_residual',
    'lambda_0T_residual',
)
STATIC_INFLOW_OUTPUT_NAMES = (
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'uniform_inflow_residual',
    'lateral_inflow_residual',
    'longitudinal_inflow_residual',
    'tail_rotor_inflow_residual',
)
STATIC_INFLOW_OUTPUT_UNITS = (
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
    '1',
)
STATIC_INFLOW_OUTPUT_MEANINGS = (
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'd lambda_0 / d psi of the dynamic inflow at the solution (0 when converged)',
    'd lambda_1s / d psi of the dynamic inflow at the solution (0 when converged)',
    'd lambda_1c / d psi of the dynamic inflow at the solution (0 when converged)',
    'd lambda_0T / d psi of the dynamic inflow at the solution (0 when converged)',
)
STATIC_INFLOW_OUTPUT_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# trim_condition layout
N_TRIM_CONDITION = 7
TRIM_CONDITION_AIRSPEED = 0  # V_f [m/s]: flight speed
TRIM_CONDITION_FLIGHT_PATH_ANGLE = 1  # gamma_f [rad]: climb angle of the flight path (+: climbing)
TRIM_CONDITION_SIDESLIP = 2  # beta_f [rad]: heading minus track in the horizontal plane
TRIM_CONDITION_TURN_RATE = 3  # Psi_dot_f [rad/s]: rate of turn (+: to starboard)
TRIM_CONDITION_WIND_NORTH = 4  # u_wf [m/s]: steady wind at the cg, north (the air's velocity)
TRIM_CONDITION_WIND_EAST = 5  # v_wf [m/s]: steady wind at the cg, east
TRIM_CONDITION_WIND_DOWN = 6  # w_wf [m/s]: steady wind at the cg, down
TRIM_CONDITION_SYMBOLS = (
    'V_f',
    'gamma_f',
    'beta_f',
    'Psi_dot_f',
    'u_wf',
    'v_wf',
    'w_wf',
)
TRIM_CONDITION_NAMES = (
    'airspeed',
    'flight_path_angle',
    'sideslip',
    'turn_rate',
    'wind_north',
    'wind_east',
    'wind_down',
)
TRIM_CONDITION_UNITS = (
    'm/s',
    'rad',
    'rad',
    'rad/s',
    'm/s',
    'm/s',
    'm/s',
)
TRIM_CONDITION_MEANINGS = (
    'flight speed',
    'climb angle of the flight path (+: climbing)',
    'heading minus track in the horizontal plane',
    'rate of turn (+: to starboard)',
    "steady wind at the cg, north (the air's velocity)",
    'steady wind at the cg, east',
    'steady wind at the cg, down',
)
TRIM_CONDITION_DEFAULTS = (
    None,
    None,
    None,
    None,
    0.0,
    0.0,
    0.0,
)

# trim_unknown layout
N_TRIM_UNKNOWN = 23
TRIM_UNKNOWN_ROLL_ATTITUDE = 0  # Phi [rad]: Euler roll angle (third rotation, about body x)
TRIM_UNKNOWN_PITCH_ATTITUDE = 1  # Theta [rad]: Euler pitch angle (second rotation)
TRIM_UNKNOWN_CONING = 2  # beta_0 [rad]: main-rotor multiblade coning
TRIM_UNKNOWN_LONGITUDINAL_FLAPPING = 3  # beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
TRIM_UNKNOWN_LATERAL_FLAPPING = 4  # beta_1s [rad]: sin(psi) flap, hub axes
TRIM_UNKNOWN_CONING_RATE = 5  # beta_0_dot [rad/s]: d beta_0 / dt
TRIM_UNKNOWN_LONGITUDINAL_FLAPPING_RATE = 6  # beta_1c_dot [rad/s]: d beta_1c / dt
TRIM_UNKNOWN_LATERAL_FLAPPING_RATE = 7  # beta_1s_dot [rad/s]: d beta_1s / dt
TRIM_UNKNOWN_UNIFORM_INFLOW = 8  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
TRIM_UNKNOWN_LATERAL_INFLOW = 9  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
TRIM_UNKNOWN_LONGITUDINAL_INFLOW = 10  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
TRIM_UNKNOWN_TAIL_ROTOR_INFLOW = 11  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
TRIM_UNKNOWN_ROTOR_SPEED = 12  # Omega [rad/s]: main-rotor angular speed
TRIM_UNKNOWN_ENGINE_TORQUE = 13  # Q_e [N*m]: engine torque referred to the main-rotor shaft
TRIM_UNKNOWN_GOVERNOR_INTEGRAL = 14  # x_gov [rad]: time integral of the rotor-speed error
TRIM_UNKNOWN_COLLECTIVE_PITCH = 15  # theta_0 [rad]: main-rotor collective blade pitch
TRIM_UNKNOWN_LONGITUDINAL_CYCLIC = 16  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
TRIM_UNKNOWN_LATERAL_CYCLIC = 17  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
TRIM_UNKNOWN_TAIL_ROTOR_COLLECTIVE = 18  # theta_0T [rad]: tail-rotor collective blade pitch
TRIM_UNKNOWN_COLLECTIVE_PITCH_DEMAND = 19  # theta_0_d [rad]: main-rotor collective blade-pitch demand
TRIM_UNKNOWN_LONGITUDINAL_CYCLIC_DEMAND = 20  # theta_1s_d [rad]: main-rotor sin(psi) cyclic-pitch demand
TRIM_UNKNOWN_LATERAL_CYCLIC_DEMAND = 21  # theta_1c_d [rad]: main-rotor cos(psi) cyclic-pitch demand
TRIM_UNKNOWN_TAIL_ROTOR_COLLECTIVE_DEMAND = 22  # theta_0T_d [rad]: tail-rotor collective blade-pitch demand
TRIM_UNKNOWN_SYMBOLS = (
    'Phi',
    'Theta',
    'beta_0',
    'beta_1c',
    'beta_1s',
    'beta_0_dot',
    'beta_1c_dot',
    'beta_1s_dot',
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'Omega',
    'Q_e',
    'x_gov',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
    'theta_0_d',
    'theta_1s_d',
    'theta_1c_d',
    'theta_0T_d',
)
TRIM_UNKNOWN_NAMES = (
    'roll_attitude',
    'pitch_attitude',
    'coning',
    'longitudinal_flapping',
    'lateral_flapping',
    'coning_rate',
    'longitudinal_flapping_rate',
    'lateral_flapping_rate',
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'rotor_speed',
    'engine_torque',
    'governor_integral',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
    'collective_pitch_demand',
    'longitudinal_cyclic_demand',
    'lateral_cyclic_demand',
    'tail_rotor_collective_demand',
)
TRIM_UNKNOWN_UNITS = (
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad/s',
    'rad/s',
    'rad/s',
    '1',
    '1',
    '1',
    '1',
    'rad/s',
    'N*m',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
)
TRIM_UNKNOWN_MEANINGS = (
    'Euler roll angle (third rotation, about body x)',
    'Euler pitch angle (second rotation)',
    'main-rotor multiblade coning',
    'cos(psi) flap, hub axes (+: disc forward)',
    'sin(psi) flap, hub axes',
    'd beta_0 / dt',
    'd beta_1c / dt',
    'd beta_1s / dt',
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'main-rotor angular speed',
    'engine torque referred to the main-rotor shaft',
    'time integral of the rotor-speed error',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
    'main-rotor collective blade-pitch demand',
    'main-rotor sin(psi) cyclic-pitch demand',
    'main-rotor cos(psi) cyclic-pitch demand',
    'tail-rotor collective blade-pitch demand',
)
TRIM_UNKNOWN_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# trim_equation layout
N_TRIM_EQUATION = 23
TRIM_EQUATION_FORWARD_VELOCITY = 0  # u [m/s]: cg velocity along body x (forward)
TRIM_EQUATION_LATERAL_VELOCITY = 1  # v [m/s]: cg velocity along body y (starboard)
TRIM_EQUATION_VERTICAL_VELOCITY = 2  # w [m/s]: cg velocity along body z (down)
TRIM_EQUATION_ROLL_RATE = 3  # p [rad/s]: body angular velocity about x
TRIM_EQUATION_PITCH_RATE = 4  # q [rad/s]: body angular velocity about y
TRIM_EQUATION_YAW_RATE = 5  # r [rad/s]: body angular velocity about z
TRIM_EQUATION_CONING = 6  # beta_0 [rad]: main-rotor multiblade coning
TRIM_EQUATION_LONGITUDINAL_FLAPPING = 7  # beta_1c [rad]: cos(psi) flap, hub axes (+: disc forward)
TRIM_EQUATION_LATERAL_FLAPPING = 8  # beta_1s [rad]: sin(psi) flap, hub axes
TRIM_EQUATION_CONING_RATE = 9  # beta_0_dot [rad/s]: d beta_0 / dt
TRIM_EQUATION_LONGITUDINAL_FLAPPING_RATE = 10  # beta_1c_dot [rad/s]: d beta_1c / dt
TRIM_EQUATION_LATERAL_FLAPPING_RATE = 11  # beta_1s_dot [rad/s]: d beta_1s / dt
TRIM_EQUATION_UNIFORM_INFLOW = 12  # lambda_0 [1]: main-rotor uniform induced inflow over Omega R
TRIM_EQUATION_LATERAL_INFLOW = 13  # lambda_1s [1]: main-rotor sin(psi) inflow gradient over Omega R
TRIM_EQUATION_LONGITUDINAL_INFLOW = 14  # lambda_1c [1]: main-rotor cos(psi) inflow gradient
TRIM_EQUATION_TAIL_ROTOR_INFLOW = 15  # lambda_0T [1]: tail-rotor uniform inflow over Omega_T R_T
TRIM_EQUATION_ROTOR_SPEED = 16  # Omega [rad/s]: main-rotor angular speed
TRIM_EQUATION_ENGINE_TORQUE = 17  # Q_e [N*m]: engine torque referred to the main-rotor shaft
TRIM_EQUATION_GOVERNOR_INTEGRAL = 18  # x_gov [rad]: time integral of the rotor-speed error
TRIM_EQUATION_COLLECTIVE_PITCH = 19  # theta_0 [rad]: main-rotor collective blade pitch
TRIM_EQUATION_LONGITUDINAL_CYCLIC = 20  # theta_1s [rad]: main-rotor sin(psi) cyclic pitch, hub axes
TRIM_EQUATION_LATERAL_CYCLIC = 21  # theta_1c [rad]: main-rotor cos(psi) cyclic pitch, hub axes
TRIM_EQUATION_TAIL_ROTOR_COLLECTIVE = 22  # theta_0T [rad]: tail-rotor collective blade pitch
TRIM_EQUATION_SYMBOLS = (
    'u',
    'v',
    'w',
    'p',
    'q',
    'r',
    'beta_0',
    'beta_1c',
    'beta_1s',
    'beta_0_dot',
    'beta_1c_dot',
    'beta_1s_dot',
    'lambda_0',
    'lambda_1s',
    'lambda_1c',
    'lambda_0T',
    'Omega',
    'Q_e',
    'x_gov',
    'theta_0',
    'theta_1s',
    'theta_1c',
    'theta_0T',
)
TRIM_EQUATION_NAMES = (
    'forward_velocity',
    'lateral_velocity',
    'vertical_velocity',
    'roll_rate',
    'pitch_rate',
    'yaw_rate',
    'coning',
    'longitudinal_flapping',
    'lateral_flapping',
    'coning_rate',
    'longitudinal_flapping_rate',
    'lateral_flapping_rate',
    'uniform_inflow',
    'lateral_inflow',
    'longitudinal_inflow',
    'tail_rotor_inflow',
    'rotor_speed',
    'engine_torque',
    'governor_integral',
    'collective_pitch',
    'longitudinal_cyclic',
    'lateral_cyclic',
    'tail_rotor_collective',
)
TRIM_EQUATION_UNITS = (
    'm/s',
    'm/s',
    'm/s',
    'rad/s',
    'rad/s',
    'rad/s',
    'rad',
    'rad',
    'rad',
    'rad/s',
    'rad/s',
    'rad/s',
    '1',
    '1',
    '1',
    '1',
    'rad/s',
    'N*m',
    'rad',
    'rad',
    'rad',
    'rad',
    'rad',
)
TRIM_EQUATION_MEANINGS = (
    'cg velocity along body x (forward)',
    'cg velocity along body y (starboard)',
    'cg velocity along body z (down)',
    'body angular velocity about x',
    'body angular velocity about y',
    'body angular velocity about z',
    'main-rotor multiblade coning',
    'cos(psi) flap, hub axes (+: disc forward)',
    'sin(psi) flap, hub axes',
    'd beta_0 / dt',
    'd beta_1c / dt',
    'd beta_1s / dt',
    'main-rotor uniform induced inflow over Omega R',
    'main-rotor sin(psi) inflow gradient over Omega R',
    'main-rotor cos(psi) inflow gradient',
    'tail-rotor uniform inflow over Omega_T R_T',
    'main-rotor angular speed',
    'engine torque referred to the main-rotor shaft',
    'time integral of the rotor-speed error',
    'main-rotor collective blade pitch',
    'main-rotor sin(psi) cyclic pitch, hub axes',
    'main-rotor cos(psi) cyclic pitch, hub axes',
    'tail-rotor collective blade pitch',
)
TRIM_EQUATION_DEFAULTS = (
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
    None,
)

# constants (derivation.layouts.CONSTANTS)
SPAN_STATIONS_DEFAULT = 16
SPAN_STATIONS_MAX = 64
BLADE_ELEMENT_STATIONS_START = 188
BLADE_ELEMENT_NODES_START = 189
BLADE_ELEMENT_WEIGHTS_START = 253
BLADE_ELEMENT_TABLE_START = 317

# tables of the assembled aircraft (derivation.aircraft.tables)
SUB_MODELS = (
    'rigid_body',
    'atmosphere',
    'wind',
    'main_rotor',
    'inflow',
    'tail_rotor',
    'fuselage',
    'empennage',
    'ground_contact',
    'drivetrain',
    'fcs',
)
LOAD_SOURCES = (
    'main_rotor',
    'tail_rotor',
    'fuselage',
    'tailplane',
    'fin',
    'ground_contact',
)
LOAD_NAMES = (
    'X',
    'Y',
    'Z',
    'L',
    'M',
    'N',
)
