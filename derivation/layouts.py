"""The one definition of the state, control and parameter layouts.

Each entry is (book symbol, word name, unit, meaning). The generator emits index constants and
name tuples into generated/layouts.py; derivation modules take their sympy symbols from here.
Adding a state is adding one line to STATE (the index constants follow).
"""

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Var:
    symbol: str  # the book's symbol, as used in derivation/ and generated/ (e.g. "beta_1c")
    name: str  # the word used by the runtime (e.g. "roll_rate")
    unit: str  # SI unit
    meaning: str
    default: float | None = None  # a value the runtime supplies when the aircraft file has none

    @property
    def sym(self) -> sp.Symbol:
        return sp.Symbol(self.symbol, real=True)


# Padfield Sec. 3A.1-3A.2: the rigid-body states. Body-axis velocities and rates at the cg, Euler
# angles, Earth position.
STATE = (
    Var("u", "forward_velocity", "m/s", "cg velocity along body x (forward)"),
    Var("v", "lateral_velocity", "m/s", "cg velocity along body y (starboard)"),
    Var("w", "vertical_velocity", "m/s", "cg velocity along body z (down)"),
    Var("p", "roll_rate", "rad/s", "body angular velocity about x"),
    Var("q", "pitch_rate", "rad/s", "body angular velocity about y"),
    Var("r", "yaw_rate", "rad/s", "body angular velocity about z"),
    Var("Phi", "roll_attitude", "rad", "Euler roll angle (third rotation, about body x)"),
    Var("Theta", "pitch_attitude", "rad", "Euler pitch angle (second rotation)"),
    Var("Psi", "heading", "rad", "Euler yaw angle (first rotation, about Earth z)"),
    Var("x_E", "north_position", "m", "cg position along Earth x (north)"),
    Var("y_E", "east_position", "m", "cg position along Earth y (east)"),
    Var("z_E", "down_position", "m", "cg position along Earth z (down)"),
)

# Stevens, Lewis & Johnson, Aircraft Control and Simulation (3rd ed., 2016), Sec. 1.8: the
# attitude as a quaternion (derivation/quaternion.py), the state of the quaternion variant in
# place of the Euler angles, which are singular at a pitch of 90 deg. Unit norm at the exact
# solution; the rotation is Earth -> body, the same as (Psi, Theta, Phi) in Padfield Sec. 3A.2.
QUATERNION = (
    Var("q_0", "attitude_quaternion_0", "1", "attitude quaternion, scalar part cos(angle / 2)"),
    Var("q_1", "attitude_quaternion_1", "1", "attitude quaternion, x (north) vector part"),
    Var("q_2", "attitude_quaternion_2", "1", "attitude quaternion, y (east) vector part"),
    Var("q_3", "attitude_quaternion_3", "1", "attitude quaternion, z (down) vector part"),
)
EULER_ANGLES = STATE[6:9]  # (Phi, Theta, Psi): the attitude reported from a quaternion
# The rigid-body states with the quaternion in place of the Euler angles.
STATE_QUATERNION = STATE[:6] + QUATERNION + STATE[9:]

# Padfield Sec. 3.2.5: the controls are blade-pitch demands (rad) into the actuators; the pilot's
# controls (fractions of travel) map to them through the gearing of derivation/controls.py.
CONTROL = (
    Var("theta_0_d", "collective_pitch", "rad", "main-rotor collective blade-pitch demand"),
    Var("theta_1s_d", "longitudinal_cyclic", "rad", "main-rotor sin(psi) cyclic-pitch demand"),
    Var("theta_1c_d", "lateral_cyclic", "rad", "main-rotor cos(psi) cyclic-pitch demand"),
    Var("theta_0T_d", "tail_rotor_collective", "rad", "tail-rotor collective blade-pitch demand"),
)

# Padfield Sec. 3.3: the states of the whole Level 1 aircraft beyond the rigid body. Rotor states
# are in hub axes (the same symbols as the rotor inputs of ROTOR_INPUT); rates are d/dt.
FLAP_STATE = (
    Var("beta_0", "coning", "rad", "main-rotor multiblade coning"),
    Var("beta_1c", "longitudinal_flapping", "rad", "cos(psi) flap, hub axes (+: disc forward)"),
    Var("beta_1s", "lateral_flapping", "rad", "sin(psi) flap, hub axes"),
    Var("beta_0_dot", "coning_rate", "rad/s", "d beta_0 / dt"),
    Var("beta_1c_dot", "longitudinal_flapping_rate", "rad/s", "d beta_1c / dt"),
    Var("beta_1s_dot", "lateral_flapping_rate", "rad/s", "d beta_1s / dt"),
)
INFLOW_STATE = (
    Var("lambda_0", "uniform_inflow", "1", "main-rotor uniform induced inflow over Omega R"),
    Var("lambda_1s", "lateral_inflow", "1", "main-rotor sin(psi) inflow gradient over Omega R"),
    Var("lambda_1c", "longitudinal_inflow", "1", "main-rotor cos(psi) inflow gradient"),
    Var("lambda_0T", "tail_rotor_inflow", "1", "tail-rotor uniform inflow over Omega_T R_T"),
)
DRIVETRAIN_STATE = (
    Var("Omega", "rotor_speed", "rad/s", "main-rotor angular speed"),
    Var("Q_e", "engine_torque", "N*m", "engine torque referred to the main-rotor shaft"),
    Var("x_gov", "governor_integral", "rad", "time integral of the rotor-speed error"),
)
# Padfield Sec. 3.2.1 (flap plus lag option): main-rotor lead-lag in multiblade coordinates, hub
# axes, zeta positive lagging (against the rotation; derivation/lag.py); rates are d/dt.
LAG_STATE = (
    Var("zeta_0", "collective_lag", "rad", "main-rotor multiblade collective lag"),
    Var("zeta_1c", "longitudinal_lag", "rad", "cos(psi) lag, hub axes"),
    Var("zeta_1s", "lateral_lag", "rad", "sin(psi) lag, hub axes"),
    Var("zeta_0_dot", "collective_lag_rate", "rad/s", "d zeta_0 / dt"),
    Var("zeta_1c_dot", "longitudinal_lag_rate", "rad/s", "d zeta_1c / dt"),
    Var("zeta_1s_dot", "lateral_lag_rate", "rad/s", "d zeta_1s / dt"),
)
ACTUATOR_STATE = (
    Var("theta_0", "collective_pitch", "rad", "main-rotor collective blade pitch"),
    Var("theta_1s", "longitudinal_cyclic", "rad", "main-rotor sin(psi) cyclic pitch, hub axes"),
    Var("theta_1c", "lateral_cyclic", "rad", "main-rotor cos(psi) cyclic pitch, hub axes"),
    Var("theta_0T", "tail_rotor_collective", "rad", "tail-rotor collective blade pitch"),
)

# The disturbance (wind) velocity of the air in Earth axes (north, east, down) at each component's
# point: main-rotor hub, tail-rotor hub, fuselage reference (the cg), empennage (the tailplane).
# Held in the parameter vector (default still air) so that every emitted function reads it; the
# runtime sets it per RK4 stage (heliflight.wind, derivation.wind). Symbols u_w, v_w, w_w with
# the component's letter: H hub, T tail rotor, F fuselage, E empennage.
WIND_POINTS = (
    ("H", "main_rotor", "main-rotor hub"),
    ("T", "tail_rotor", "tail-rotor hub"),
    ("F", "fuselage", "fuselage reference point (the cg)"),
    ("E", "empennage", "empennage (tailplane position; the fin sees the same air)"),
)
WIND = tuple(
    Var(f"{c}_w{letter}", f"wind_{axis}_at_{name}", "m/s", f"air velocity {axis}, {where}", 0.0)
    for letter, name, where in WIND_POINTS
    for c, axis in (("u", "north"), ("v", "east"), ("w", "down"))
)

PARAMETER = (
    Var("M_a", "mass", "kg", "aircraft mass"),
    Var("I_xx", "roll_inertia", "kg*m^2", "moment of inertia about body x through the cg"),
    Var("I_yy", "pitch_inertia", "kg*m^2", "moment of inertia about body y through the cg"),
    Var("I_zz", "yaw_inertia", "kg*m^2", "moment of inertia about body z through the cg"),
    Var("I_xz", "roll_yaw_product_of_inertia", "kg*m^2", "product of inertia: integral of x z dm"),
    Var("g", "gravity", "m/s^2", "acceleration due to gravity", default=9.80665),
    Var(
        "h_G",
        "ground_elevation",
        "m",
        "height of the ground above the datum, for ground effect (default: far below, none)",
        default=-1.0e6,
    ),
    Var("R", "rotor_radius", "m", "main-rotor radius"),
    Var("Omega_0", "nominal_rotor_speed", "rad/s", "nominal (governed) main-rotor speed"),
    Var("N_b", "blade_count", "1", "number of main-rotor blades"),
    Var("c", "blade_chord", "m", "main-rotor blade chord"),
    Var("a_0", "lift_curve_slope", "1/rad", "main-rotor blade lift-curve slope"),
    Var("theta_tw", "blade_twist", "rad", "linear twist, tip minus root pitch (root at r = 0)"),
    Var("delta_0", "profile_drag", "1", "blade profile-drag coefficient at zero thrust"),
    Var("delta_2", "profile_drag_thrust_factor", "1", "delta = delta_0 + delta_2 C_T^2"),
    Var("I_beta", "blade_flap_inertia", "kg*m^2", "blade flap moment of inertia about the hinge"),
    Var("M_beta", "blade_mass_moment", "kg*m", "first mass moment of a blade about the hinge"),
    Var("K_beta", "hub_stiffness", "N*m/rad", "centre-spring flap stiffness per blade"),
    Var("e", "hinge_offset", "m", "flap-hinge offset from the shaft axis (0: centre spring)"),
    Var("h_R", "hub_height", "m", "height of the hub above the cg, along body -z"),
    Var("x_cg", "cg_forward_of_hub", "m", "distance of the cg forward of the hub, along body x"),
    Var("gamma_s", "shaft_tilt", "rad", "forward tilt of the shaft from body -z"),
    Var(
        "s_Omega",
        "rotation_sense",
        "1",
        "+1: rotor turns anticlockwise seen from above; -1: clockwise",
    ),
    # --- Airframe: fuselage (Padfield Sec. 3.2.2) and empennage (Sec. 3.2.3). Fuselage loads
    # data hold at V_ref and rho_ref; X, Z, M are functions of the incidence alpha_f, Y, N of the
    # sideslip beta_f (derivation/fuselage.py; conventions in docs/conventions.md).
    Var("V_ref_f", "fuselage_reference_speed", "m/s", "airspeed of the fuselage data", 30.48),
    Var("rho_ref_f", "fuselage_reference_density", "kg/m^3", "density of the fuselage data", 1.225),
    *(
        Var(
            f"{load}_f{k}",
            f"fuselage_{word}_c{k}",
            unit + ("", "/rad", "/rad^2", "/rad^3")[k],
            f"c_{k} of {load}_f({angle}) = sum_k c_k {angle}^k at V_ref, rho_ref ({angle} in rad)",
        )
        for load, word, unit, angle in (
            ("X", "x_force", "N", "alpha_f"),
            ("Z", "z_force", "N", "alpha_f"),
            ("M", "pitching_moment", "N*m", "alpha_f"),
            ("Y", "y_force", "N", "beta_f"),
            ("N", "yawing_moment", "N*m", "beta_f"),
        )
        for k in range(4)
    ),
    Var("Z_f90", "fuselage_vertical_drag", "N", "plan-area cross-flow drag at 90 deg, V_ref"),
    Var("Y_f90", "fuselage_side_drag", "N", "side-area cross-flow drag at 90 deg, V_ref"),
    Var("x_fp", "fuselage_plan_centre_forward", "m", "plan-area cross-flow force, x from cg"),
    Var("x_fs", "fuselage_side_centre_forward", "m", "side-area cross-flow force, x from cg"),
    Var("k_f", "fuselage_downwash_factor", "1", "downwash at the fuselage / lambda_0 Omega R"),
    Var(
        "s_ft",
        "fuselage_data_form",
        "1",
        "0: Padfield's polynomials; 1: the tables (the assembly blends (1 - s) poly + s table)",
        0.0,
    ),
    *(  # the tabulated form (fuselage_loads_tabulated); zero unless the aircraft file has them
        Var(
            f"{load}_ft{'m' if deg < 0 else 'p'}{abs(deg):02d}",
            f"fuselage_{word}_table_at_{'minus_' if deg < 0 else 'plus_' if deg else ''}"
            f"{abs(deg)}_deg",
            unit,
            f"{load}_f at {angle} = {deg} deg, V_ref, rho_ref (tabulated form)",
            0.0,
        )
        for load, word, unit, angle in (
            ("X", "x_force", "N", "alpha_f"),
            ("Z", "z_force", "N", "alpha_f"),
            ("M", "pitching_moment", "N*m", "alpha_f"),
            ("Y", "y_force", "N", "beta_f"),
            ("N", "yawing_moment", "N*m", "beta_f"),
        )
        for deg in range(-20, 21, 5)
    ),
    Var("S_tp", "tailplane_area", "m^2", "horizontal tailplane area"),
    Var("a_tp", "tailplane_lift_curve_slope", "1/rad", "tailplane lift-curve slope"),
    Var("c_tp3", "tailplane_lift_cubic", "1/rad^2", "C_L = a_tp (alpha + c_tp3 alpha^3)"),
    Var("alpha_0tp", "tailplane_incidence", "rad", "tailplane incidence to body x"),
    Var("l_tp", "tailplane_arm", "m", "distance of the tailplane aft of the cg"),
    Var("h_tp", "tailplane_height", "m", "height of the tailplane above the cg"),
    Var("C_Ntp", "tailplane_flat_plate_coefficient", "1", "tailplane normal force at 90 deg"),
    Var("k_tp", "tailplane_downwash_factor", "1", "downwash at the tailplane / lambda_0 Omega R"),
    Var("S_fn", "fin_area", "m^2", "vertical fin area"),
    Var("a_fn", "fin_lift_curve_slope", "1/rad", "fin lift-curve slope"),
    Var("c_fn3", "fin_lift_cubic", "1/rad^2", "C_L = a_fn (beta + c_fn3 beta^3)"),
    Var("beta_0fn", "fin_incidence", "rad", "fin incidence: the fin's sideslip at v = 0"),
    Var("l_fn", "fin_arm", "m", "distance of the fin aft of the cg"),
    Var("h_fn", "fin_height", "m", "height of the fin's centre of pressure above the cg"),
    Var("C_Nfn", "fin_flat_plate_coefficient", "1", "fin normal force at 90 deg"),
    # Lead-lag, centre-spring model (Padfield Sec. 3.2.1; derivation/lag.py).
    Var("K_zeta", "lag_stiffness", "N*m/rad", "centre-spring lag stiffness per blade"),
    Var("C_zeta", "lag_damping", "N*m*s/rad", "viscous lag damper per blade, about the shaft"),
    # Padfield Sec. 3.2.2: tail rotor (hub aft of and above the cg, shaft along body y).
    Var("R_T", "tail_rotor_radius", "m", "tail-rotor radius"),
    Var("g_T", "tail_rotor_gear_ratio", "1", "tail-rotor speed over main-rotor speed"),
    Var("N_bT", "tail_rotor_blade_count", "1", "number of tail-rotor blades"),
    Var("c_T", "tail_rotor_chord", "m", "tail-rotor blade chord"),
    Var("a_0T", "tail_rotor_lift_curve_slope", "1/rad", "tail-rotor blade lift-curve slope"),
    Var("delta_0T", "tail_rotor_profile_drag", "1", "tail-rotor profile-drag coefficient"),
    Var(
        "delta_2T",
        "tail_rotor_profile_drag_thrust_factor",
        "1",
        "delta_T = delta_0T + delta_2T C_T^2",
    ),
    Var("l_T", "tail_rotor_arm", "m", "distance of the tail-rotor hub aft of the cg"),
    Var("h_T", "tail_rotor_height", "m", "height of the tail-rotor hub above the cg"),
    Var("k_fin", "fin_blockage", "1", "fraction of tail-rotor thrust lost to fin blockage"),
    Var("I_betaT", "tail_rotor_flap_inertia", "kg*m^2", "tail-rotor blade flap moment of inertia"),
    Var(
        "delta_3T", "tail_rotor_delta_3", "rad", "pitch-flap coupling angle, -tan(delta_3) per flap"
    ),
    Var(
        "Gamma_T",
        "tail_rotor_cant",
        "rad",
        "tail-rotor shaft cant about body x: positive tilts the thrust from +y_body up",
    ),
    # Padfield Sec. 3.2.4: drivetrain, engine and governor.
    Var("I_R", "drivetrain_inertia", "kg*m^2", "rotors, transmission and engine about the shaft"),
    Var("tau_e", "engine_time_constant", "s", "lag of engine torque behind its demand"),
    Var("omega_gov", "governor_bandwidth", "rad/s", "natural frequency of the speed loop"),
    Var("zeta_gov", "governor_damping_ratio", "1", "damping ratio of the speed loop"),
    Var(
        "P_max",
        "engine_power_available",
        "W",
        "engine power rating, all engines, at ISA sea level (lapsed by derivation.powerplant)",
    ),
    # Padfield Sec. 3.2.5: flight control system (gearing, actuators, rate feedback).
    Var("tau_act", "actuator_time_constant", "s", "first-order blade-pitch actuator lag"),
    Var("K_p_sas", "roll_rate_feedback", "s", "lateral cyclic per roll rate (0: off)"),
    Var("K_q_sas", "pitch_rate_feedback", "s", "longitudinal cyclic per pitch rate (0: off)"),
    Var("K_r_sas", "yaw_rate_feedback", "s", "tail-rotor collective per yaw rate (0: off)"),
    # Attitude feedback (an attitude-hold SAS about a datum; 0: off), for long runs of an
    # unstable bare airframe (e.g. a settled autorotation; derivation/controls.py).
    Var("K_theta_sas", "pitch_attitude_feedback", "1", "longitudinal cyclic per pitch error", 0.0),
    Var("K_phi_sas", "roll_attitude_feedback", "1", "lateral cyclic per roll error", 0.0),
    Var("Theta_sas", "pitch_attitude_datum", "rad", "pitch attitude the feedback holds", 0.0),
    Var("Phi_sas", "roll_attitude_datum", "rad", "roll attitude the feedback holds", 0.0),
    Var("theta_0_min", "collective_pitch_lever_down", "rad", "theta_0 with the lever fully down"),
    Var("theta_0_range", "collective_pitch_range", "rad", "theta_0 travel, lever down to up"),
    Var("theta_1s_range", "longitudinal_cyclic_range", "rad", "|theta_1s| at full stick travel"),
    Var("theta_1c_range", "lateral_cyclic_range", "rad", "|theta_1c| at full stick travel"),
    Var("theta_0T_mid", "tail_rotor_collective_pedals_centred", "rad", "theta_0T, pedals centred"),
    Var("theta_0T_range", "pedal_range", "rad", "|theta_0T - mid| at full pedal"),
    Var("k_c1s", "collective_to_longitudinal_mixing", "rad", "theta_1s per unit collective lever"),
    Var("k_cT", "collective_to_tail_rotor_mixing", "rad", "theta_0T per unit collective lever"),
    # Failures (runtime events set these; derivation/powerplant.py, derivation/sub_models.py).
    Var(
        "eta_e",
        "engine_power_fraction",
        "1",
        "fraction of the engines' torque demand delivered (1: running, 0: failed)",
        1.0,
    ),
    Var(
        "eta_T",
        "tail_rotor_drive_fraction",
        "1",
        "fraction of the tail rotor's thrust and torque (1: driven, 0: drive failed)",
        1.0,
    ),
    # Ground contact (derivation/ground_contact.py): gear points in body axes from the cg.
    *(
        Var(f"{sym}_c{i}", f"contact_{i}_{word}", unit, f"contact point {i}: {meaning}")
        for i in range(1, 5)
        for sym, word, unit, meaning in (
            ("x", "forward", "m", "position forward of the cg, body x"),
            ("y", "starboard", "m", "position to starboard of the cg, body y"),
            ("z", "below", "m", "position below the cg, body z"),
            ("K", "stiffness", "N/m", "spring coefficient along the ground normal"),
            ("C", "damping", "N*s/m", "damping coefficient along the ground normal"),
            ("mu", "friction", "1", "Coulomb friction coefficient"),
        )
    ),
    Var(
        "V_c",
        "contact_friction_speed",
        "m/s",
        "sliding speed below which the regularised Coulomb friction is linear",
        0.05,
    ),
) + WIND

# Padfield Sec. 3.2.5: the pilot's controls, as fractions of their travel.
PILOT_CONTROL = (
    Var("eta_c", "collective_lever", "1", "0: fully down, 1: fully up"),
    Var("eta_1s", "longitudinal_stick", "1", "-1: fully aft, +1: fully forward"),
    Var("eta_1c", "lateral_stick", "1", "-1: fully left, +1: fully right"),
    Var("eta_p", "pedals", "1", "-1: full left pedal, +1: full right pedal"),
)

# Inputs of a rotor in its hub axes (non-rotating, z down the shaft, x toward azimuth 180 deg;
# Padfield Sec. 3.2.1 writes them in hub-wind axes, the special case mu_y = 0): velocities over
# Omega R, rates over Omega, rates of rates over Omega^2, and ' = d/dpsi.
ROTOR_INPUT = (
    Var("mu_x", "forward_velocity_ratio", "1", "hub velocity along hub x over Omega R"),
    Var("mu_y", "lateral_velocity_ratio", "1", "hub velocity along hub y over Omega R"),
    Var("mu_z", "normal_velocity_ratio", "1", "hub velocity down the shaft over Omega R"),
    Var("lambda_0", "uniform_inflow", "1", "uniform induced inflow down the shaft over Omega R"),
    Var("lambda_1c", "longitudinal_inflow", "1", "inflow cos(psi) gradient over Omega R"),
    Var("lambda_1s", "lateral_inflow", "1", "inflow sin(psi) gradient over Omega R"),
    Var("p_bar_h", "roll_rate_ratio", "1", "hub roll rate over Omega"),
    Var("q_bar_h", "pitch_rate_ratio", "1", "hub pitch rate over Omega"),
    Var("r_bar_h", "yaw_rate_ratio", "1", "hub yaw rate about the shaft over Omega"),
    Var("p_bar_h_p", "roll_acceleration_ratio", "1", "roll acceleration over Omega^2"),
    Var("q_bar_h_p", "pitch_acceleration_ratio", "1", "pitch acceleration over Omega^2"),
    Var("theta_0", "collective_pitch", "rad", "collective blade pitch"),
    Var("theta_1s", "longitudinal_cyclic", "rad", "sin(psi) cyclic blade pitch"),
    Var("theta_1c", "lateral_cyclic", "rad", "cos(psi) cyclic blade pitch"),
    Var("beta_0", "coning", "rad", "multiblade coning"),
    Var(
        "beta_1c",
        "longitudinal_flapping",
        "rad",
        "cos(psi) flap (up over the tail: disc tilted forward)",
    ),
    Var("beta_1s", "lateral_flapping", "rad", "sin(psi) flap (up at psi = 90 deg)"),
    Var("beta_0_p", "coning_rate", "1", "d beta_0 / d psi"),
    Var("beta_1c_p", "longitudinal_flapping_rate", "1", "d beta_1c / d psi"),
    Var("beta_1s_p", "lateral_flapping_rate", "1", "d beta_1s / d psi"),
    Var("Omega", "rotor_speed", "rad/s", "rotor angular speed"),
    Var("rho", "air_density", "kg/m^3", "air density"),
    Var(
        "R_over_h", "radius_over_height", "1", "rotor radius over hub height above ground; 0: none"
    ),
    # Lead-lag in multiblade coordinates (derivation/lag.py): zeta positive lagging (against the
    # rotation); rotor-speed and hub yaw accelerations, which force it.
    Var("zeta_0", "collective_lag", "rad", "multiblade collective lag"),
    Var("zeta_1c", "longitudinal_lag", "rad", "cos(psi) lag"),
    Var("zeta_1s", "lateral_lag", "rad", "sin(psi) lag"),
    Var("zeta_0_p", "collective_lag_rate", "1", "d zeta_0 / d psi"),
    Var("zeta_1c_p", "longitudinal_lag_rate", "1", "d zeta_1c / d psi"),
    Var("zeta_1s_p", "lateral_lag_rate", "1", "d zeta_1s / d psi"),
    Var("Omega_p", "rotor_acceleration_ratio", "1", "Omega' / Omega = (d Omega / dt) / Omega^2"),
    Var(
        "r_bar_h_p", "yaw_acceleration_ratio", "1", "hub yaw acceleration about the shaft / Omega^2"
    ),
)


# Derived outputs of the whole aircraft (derivation.aircraft).
AIRCRAFT_OUTPUT = (
    Var("rho", "air_density", "kg/m^3", "ISA density at the flight altitude"),
    Var("mu_x", "forward_velocity_ratio", "1", "hub velocity along hub x over Omega R"),
    Var("mu_y", "lateral_velocity_ratio", "1", "hub velocity along hub y over Omega R"),
    Var("mu_z", "normal_velocity_ratio", "1", "hub velocity down the shaft over Omega R"),
    Var("C_T", "thrust_coefficient", "1", "main-rotor thrust over rho (Omega R)^2 pi R^2"),
    Var("C_H", "h_force_coefficient", "1", "main-rotor rearward in-plane force coefficient"),
    Var("C_Y", "side_force_coefficient", "1", "main-rotor side-force coefficient (+y_hub)"),
    Var("C_Q", "torque_coefficient", "1", "main-rotor torque over rho (Omega R)^2 pi R^3"),
    Var("T_mr", "main_rotor_thrust", "N", "main-rotor thrust, up the shaft"),
    Var("Q_R", "main_rotor_torque", "N*m", "main-rotor aerodynamic torque"),
    Var("T_tr", "tail_rotor_thrust", "N", "tail-rotor thrust on the airframe (after blockage)"),
    Var("Q_T", "tail_rotor_torque", "N*m", "tail-rotor aerodynamic torque"),
    Var("beta_0T", "tail_rotor_coning", "rad", "tail-rotor quasi-steady coning"),
    Var("beta_1cT", "tail_rotor_cosine_flapping", "rad", "tail-rotor cos(psi_T) flapping"),
    Var("beta_1sT", "tail_rotor_sine_flapping", "rad", "tail-rotor sin(psi_T) flapping"),
    Var("P_req", "power_required", "W", "shaft power of both rotors"),
    Var(
        "P_avail",
        "power_available",
        "W",
        "engine power available at the altitude: P_max delta sqrt(theta) (derivation.powerplant)",
    ),
    Var("n_z", "load_factor", "1", "normal load factor, -Z / (M_a g)"),
)

# The static inflow of the aircraft_rhs_static_inflow variant and the residual of its steady
# equations at that inflow (derivation.aircraft: aircraft_static_inflow).
STATIC_INFLOW_OUTPUT = INFLOW_STATE + tuple(
    Var(
        v.symbol + "_residual",
        v.name + "_residual",
        "1",
        f"d {v.symbol} / d psi of the dynamic inflow at the solution (0 when converged)",
    )
    for v in INFLOW_STATE
)

# Padfield Sec. 4.2: a trim condition (airspeed with no wind).
TRIM_CONDITION = (
    Var("V_f", "airspeed", "m/s", "flight speed"),
    Var("gamma_f", "flight_path_angle", "rad", "climb angle of the flight path (+: climbing)"),
    Var("beta_f", "sideslip", "rad", "heading minus track in the horizontal plane"),
    Var("Psi_dot_f", "turn_rate", "rad/s", "rate of turn (+: to starboard)"),
    Var("u_wf", "wind_north", "m/s", "steady wind at the cg, north (the air's velocity)", 0.0),
    Var("v_wf", "wind_east", "m/s", "steady wind at the cg, east", 0.0),
    Var("w_wf", "wind_down", "m/s", "steady wind at the cg, down", 0.0),
)

# Level 2 rotor (derivation/blade_element.py): individual blades, each flapping about its own
# hinge (blade k at azimuth psi_R + 2 pi (k - 1) / N_b), emitted for BLADE_ELEMENT_BLADES blades.
BLADE_ELEMENT_BLADES = 4
BLADE_STATE = tuple(
    entry
    for k in range(1, BLADE_ELEMENT_BLADES + 1)
    for entry in (
        Var(f"beta_{k}", f"blade_flap_{k}", "rad", f"flap angle of blade {k} about its hinge, up"),
        Var(f"beta_dot_{k}", f"blade_flap_rate_{k}", "rad/s", f"d beta_{k} / dt"),
    )
)
# The Level 2 rotor's data appended to the parameter vector (derivation/blade_element.py): the
# blade-element functions read params = PARAMETER, then BLADE_ELEMENT_DATA, then the span stations
# (BLADE_ELEMENT_STATIONS_START, below), then the packed aerofoil table from
# BLADE_ELEMENT_TABLE_START (n_alpha, n_mach, the alpha [rad] and Mach grids,
# c_l, c_d, c_m row-major (n_alpha, n_mach): generated/aerofoil.py packed_section), written by
# heliflight.blade_element.model_params from the aircraft file's [blade_element] table.
BLADE_ELEMENT_DATA = (
    Var("r_cut", "root_cutout", "m", "start of the blades' aerodynamic span, from the shaft"),
    Var("s_F", "tip_loss_switch", "1", "1: Prandtl's tip loss on the section lift, 0: none"),
)
ROTOR_AZIMUTH = (
    Var("psi_R", "rotor_azimuth", "rad", "azimuth of blade 1 (zero over the tail), d/dt = Omega"),
)

# The whole aircraft (Padfield Sec. 3.3): rigid body, flap, inflow, drivetrain, actuators.
AIRCRAFT_STATE = STATE + FLAP_STATE + INFLOW_STATE + DRIVETRAIN_STATE + ACTUATOR_STATE
# Variants (derivation.aircraft.VARIANTS): rotor speed held at Omega_0; quasi-steady flapping;
# static inflow (the inflow solved, not integrated); dynamic lag (appended, so that the first
# entries are AIRCRAFT_STATE's).
AIRCRAFT_STATE_FIXED_SPEED = STATE + FLAP_STATE + INFLOW_STATE + ACTUATOR_STATE
AIRCRAFT_STATE_QUASI_STEADY_FLAP = STATE + INFLOW_STATE + DRIVETRAIN_STATE + ACTUATOR_STATE
AIRCRAFT_STATE_STATIC_INFLOW = STATE + FLAP_STATE + DRIVETRAIN_STATE + ACTUATOR_STATE
AIRCRAFT_STATE_LAG = AIRCRAFT_STATE + LAG_STATE
# The Level 2 rotor: blade flap states and the rotor azimuth in place of the multiblade flap.
AIRCRAFT_STATE_BLADE_ELEMENT = (
    STATE + BLADE_STATE + ROTOR_AZIMUTH + INFLOW_STATE + DRIVETRAIN_STATE + ACTUATOR_STATE
)
# The full model with its attitude as a quaternion (derivation.quaternion).
AIRCRAFT_STATE_QUATERNION = (
    STATE_QUATERNION + FLAP_STATE + INFLOW_STATE + DRIVETRAIN_STATE + ACTUATOR_STATE
)

# MIL-F-8785C Sec. 3.7.2 / MIL-HDBK-1797: the scalars of the turbulence forms
# (derivation.turbulence).
TURBULENCE_INPUT = (
    Var("sigma_g", "turbulence_intensity", "m/s", "rms turbulence velocity of one component"),
    Var("L_g", "turbulence_scale_length", "m", "scale length of one component"),
    Var("V_g", "airspeed_through_turbulence", "m/s", "speed of the frozen field past the aircraft"),
    Var("omega_g", "turbulence_frequency", "rad/s", "temporal frequency omega = V Omega"),
    Var("h_g", "height_above_ground", "m", "height of the aircraft above the ground"),
    Var("W_20", "wind_speed_at_20_ft", "m/s", "mean wind speed 20 ft above the ground"),
)

# Padfield Sec. 4.2: the trim unknowns, and the states whose derivatives the trim sets to zero.
_DEMAND = tuple(Var(v.symbol, v.name + "_demand", v.unit, v.meaning) for v in CONTROL)
TRIM_UNKNOWN = STATE[6:8] + FLAP_STATE + INFLOW_STATE + DRIVETRAIN_STATE + ACTUATOR_STATE + _DEMAND
TRIM_EQUATION = STATE[:6] + FLAP_STATE + INFLOW_STATE + DRIVETRAIN_STATE + ACTUATOR_STATE

LAYOUTS = {
    "STATE": STATE,
    "CONTROL": CONTROL,
    "PARAMETER": PARAMETER,
    "WIND": WIND,
    "TURBULENCE_INPUT": TURBULENCE_INPUT,
    "ROTOR_INPUT": ROTOR_INPUT,
    "BLADE_ELEMENT_DATA": BLADE_ELEMENT_DATA,
    "AIRCRAFT_STATE": AIRCRAFT_STATE,
    "AIRCRAFT_STATE_FIXED_SPEED": AIRCRAFT_STATE_FIXED_SPEED,
    "AIRCRAFT_STATE_QUASI_STEADY_FLAP": AIRCRAFT_STATE_QUASI_STEADY_FLAP,
    "AIRCRAFT_STATE_STATIC_INFLOW": AIRCRAFT_STATE_STATIC_INFLOW,
    "AIRCRAFT_STATE_LAG": AIRCRAFT_STATE_LAG,
    "AIRCRAFT_STATE_BLADE_ELEMENT": AIRCRAFT_STATE_BLADE_ELEMENT,
    "AIRCRAFT_STATE_QUATERNION": AIRCRAFT_STATE_QUATERNION,
    "QUATERNION": QUATERNION,
    "EULER_ANGLES": EULER_ANGLES,
    "PILOT_CONTROL": PILOT_CONTROL,
    "AIRCRAFT_OUTPUT": AIRCRAFT_OUTPUT,
    "STATIC_INFLOW_OUTPUT": STATIC_INFLOW_OUTPUT,
    "TRIM_CONDITION": TRIM_CONDITION,
    "TRIM_UNKNOWN": TRIM_UNKNOWN,
    "TRIM_EQUATION": TRIM_EQUATION,
}


def symbols(layout) -> tuple:
    """The sympy symbols of a layout, in order."""
    return tuple(var.sym for var in layout)


def var(layout, symbol: str) -> Var:
    """One entry of a layout, looked up by its book symbol."""
    for entry in layout:
        if entry.symbol == symbol:
            return entry
    raise KeyError(f"{symbol!r} is not in the layout")


def index(layout, symbol: str) -> int:
    """Position of an entry in its layout."""
    return [entry.symbol for entry in layout].index(var(layout, symbol).symbol)


def sym(layout, symbol: str) -> sp.Symbol:
    """The sympy symbol of one entry, looked up by its book symbol."""
    return var(layout, symbol).sym


# Blade-element inputs of Prandtl's tip-loss function (derivation/aerofoil.py; with N_b from
# PARAMETER). Not part of any state or parameter vector.
TIP_LOSS_INPUT = (
    Var("r_e", "radial_station", "1", "blade-element radial station over the rotor radius, r/R"),
    Var(
        "phi_e",
        "inflow_angle",
        "rad",
        "element inflow angle: atan of the velocity normal to the disc over the in-plane one",
    ),
)


# The Level 2 rotor's Gauss-Legendre span stations, read at run time (derivation/blade_element.py
# step 5, a derivation.emit.RunTimeCount): at BLADE_ELEMENT_STATIONS_START their count N_r (the
# aircraft file's blade_element.span_stations, 1..SPAN_STATIONS_MAX, default
# SPAN_STATIONS_DEFAULT), then SPAN_STATIONS_MAX nodes on [0, 1] of the aerodynamic span and as
# many weights, the first N_r of each used (heliflight.blade_element.section_data fills them).
SPAN_STATIONS_DEFAULT = 16
SPAN_STATIONS_MAX = 64
BLADE_ELEMENT_STATIONS_START = len(PARAMETER) + len(BLADE_ELEMENT_DATA)
BLADE_ELEMENT_NODES_START = BLADE_ELEMENT_STATIONS_START + 1
BLADE_ELEMENT_WEIGHTS_START = BLADE_ELEMENT_NODES_START + SPAN_STATIONS_MAX
BLADE_ELEMENT_TABLE_START = BLADE_ELEMENT_WEIGHTS_START + SPAN_STATIONS_MAX
# Integer constants emitted into generated/layouts.py (the runtime reads them from there).
CONSTANTS = {
    "SPAN_STATIONS_DEFAULT": SPAN_STATIONS_DEFAULT,
    "SPAN_STATIONS_MAX": SPAN_STATIONS_MAX,
    "BLADE_ELEMENT_STATIONS_START": BLADE_ELEMENT_STATIONS_START,
    "BLADE_ELEMENT_NODES_START": BLADE_ELEMENT_NODES_START,
    "BLADE_ELEMENT_WEIGHTS_START": BLADE_ELEMENT_WEIGHTS_START,
    "BLADE_ELEMENT_TABLE_START": BLADE_ELEMENT_TABLE_START,
}
