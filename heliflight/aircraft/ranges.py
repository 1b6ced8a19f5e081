"""Plausible ranges for the aircraft parameters and their derived groups (SI).

Each entry is ``(error_low, error_high, usual_low, usual_high)``: a value outside the error
range is impossible for the model (or the machine: the overflow guard) and fails the load; a
value outside the usual range is merely unusual and loads with a warning, so that new designs
can still be studied. ``None`` leaves a side open. Parameters not listed get ``GENERIC``.

The usual ranges come from the three aircraft of Padfield's Appendix 4B (Bo105, Lynx, Puma,
Table 4B.1-4B.3) widened to cover light to heavy conventional helicopters (Padfield Ch. 2 and 3;
Johnson, Rotorcraft Aeromechanics, 2013, Ch. 1 and 17 for the typical Lock numbers, solidities,
flap-frequency ratios, disc loadings and tip Mach numbers). They are engineering judgement,
stated here so that every message can quote them.
"""

import math

DEG = math.pi / 180.0
GENERIC = (-1e12, 1e12, None, None)  # overflow guard for every other parameter

RANGES = {
    "mass": (10.0, 2e5, 500.0, 6e4),
    "roll_inertia": (1.0, 1e8, 100.0, 1e6),
    "pitch_inertia": (1.0, 1e8, 100.0, 1e6),
    "yaw_inertia": (1.0, 1e8, 100.0, 1e6),
    "roll_yaw_product_of_inertia": (-1e8, 1e8, None, None),
    "gravity": (1.0, 30.0, 9.7, 9.9),
    "ground_elevation": (-1e7, 1e4, None, None),
    "engine_power_fraction": (0.0, 1.0, None, None),
    "tail_rotor_drive_fraction": (0.0, 1.0, None, None),
    **{
        f"contact_{i}_{word}": limits
        for i in range(1, 5)
        for word, limits in (
            ("forward", (-30.0, 30.0, -10.0, 10.0)),
            ("starboard", (-30.0, 30.0, -5.0, 5.0)),
            ("below", (-10.0, 20.0, 0.3, 5.0)),
            ("stiffness", (1.0, 1e9, 1e4, 1e7)),
            ("damping", (0.0, 1e8, 1e2, 1e6)),
            ("friction", (0.0, 5.0, 0.0, 1.5)),
        )
    },
    "contact_friction_speed": (1e-5, 10.0, 1e-3, 1.0),
    "rotor_radius": (0.1, 50.0, 1.0, 20.0),
    "nominal_rotor_speed": (1.0, 1000.0, 10.0, 80.0),
    "blade_count": (2, 20, 2, 8),
    "blade_chord": (1e-3, 5.0, 0.05, 1.0),
    "lift_curve_slope": (0.1, 12.0, 4.5, 7.0),
    "blade_twist": (-45 * DEG, 45 * DEG, -20 * DEG, 5 * DEG),
    "profile_drag": (0.0, 0.2, 0.005, 0.02),
    "profile_drag_thrust_factor": (0.0, 200.0, 0.0, 60.0),
    "blade_flap_inertia": (1e-3, 1e6, None, None),
    "blade_mass_moment": (1e-3, 1e6, None, None),
    "tail_rotor_cant": (-60 * DEG, 60 * DEG, -25 * DEG, 25 * DEG),  # UH-60A: 20 deg
    "hub_stiffness": (0.0, 1e10, None, None),
    "hub_height": (0.0, 10.0, 0.5, 4.0),
    "cg_forward_of_hub": (-5.0, 5.0, -0.6, 0.6),
    "shaft_tilt": (-20 * DEG, 20 * DEG, -2 * DEG, 10 * DEG),
    "fuselage_reference_speed": (1.0, 200.0, 10.0, 100.0),
    "fuselage_reference_density": (0.1, 2.0, 1.0, 1.3),
    "fuselage_vertical_drag": (0.0, 1e9, None, None),
    "fuselage_side_drag": (0.0, 1e9, None, None),
    "fuselage_plan_centre_forward": (-50.0, 50.0, -10.0, 10.0),
    "fuselage_side_centre_forward": (-50.0, 50.0, -10.0, 10.0),
    "fuselage_downwash_factor": (0.0, 3.0, 0.0, 2.0),  # 0: no downwash (Helisim data)
    "tailplane_area": (0.0, 50.0, 0.1, 10.0),
    "tailplane_lift_curve_slope": (0.0, 12.0, 1.0, 6.5),
    "tailplane_lift_cubic": (-1000.0, 1000.0, -50.0, 50.0),
    "tailplane_incidence": (-30 * DEG, 30 * DEG, -10 * DEG, 10 * DEG),
    "tailplane_arm": (0.0, 50.0, 1.0, 20.0),
    "tailplane_height": (-20.0, 20.0, -5.0, 5.0),
    "tailplane_flat_plate_coefficient": (0.0, 3.0, 0.5, 2.0),
    "tailplane_downwash_factor": (0.0, 3.0, 0.0, 2.0),
    "fin_area": (0.0, 50.0, 0.1, 10.0),
    "fin_lift_curve_slope": (0.0, 12.0, 1.0, 6.5),
    "fin_lift_cubic": (-1000.0, 1000.0, -50.0, 50.0),
    "fin_incidence": (-30 * DEG, 30 * DEG, -10 * DEG, 10 * DEG),
    "fin_arm": (0.0, 50.0, 1.0, 20.0),
    "fin_height": (-20.0, 20.0, -5.0, 5.0),
    "fin_flat_plate_coefficient": (0.0, 3.0, 0.5, 2.0),
    "lag_stiffness": (0.0, 1e10, None, None),
    "lag_damping": (0.0, 1e8, None, None),
    "tail_rotor_radius": (0.05, 10.0, 0.3, 3.0),
    "tail_rotor_gear_ratio": (0.5, 50.0, 2.0, 10.0),
    "tail_rotor_blade_count": (2, 20, 2, 13),
    "tail_rotor_chord": (1e-3, 2.0, 0.05, 0.5),
    "tail_rotor_lift_curve_slope": (0.1, 12.0, 4.5, 7.0),
    "tail_rotor_profile_drag": (0.0, 0.2, 0.005, 0.02),
    "tail_rotor_profile_drag_thrust_factor": (0.0, 200.0, 0.0, 60.0),
    "tail_rotor_arm": (0.0, 50.0, 2.0, 20.0),
    "tail_rotor_height": (-20.0, 20.0, -2.0, 5.0),
    "fin_blockage": (0.0, 0.99, 0.0, 0.3),
    "tail_rotor_flap_inertia": (1e-6, 1e5, None, None),
    "drivetrain_inertia": (1e-3, 1e8, None, None),
    "engine_time_constant": (1e-3, 100.0, 0.05, 2.0),
    "governor_bandwidth": (1e-3, 1000.0, 0.5, 20.0),
    "governor_damping_ratio": (1e-3, 10.0, 0.3, 1.5),
    "engine_power_available": (1e3, 1e8, 5e4, 2e7),
    "actuator_time_constant": (1e-4, 1.0, 0.005, 0.2),
    "roll_rate_feedback": (0.0, 10.0, 0.0, 1.0),
    "pitch_rate_feedback": (0.0, 10.0, 0.0, 1.0),
    "yaw_rate_feedback": (0.0, 10.0, 0.0, 1.0),
    # Root pitch (r = 0, the twist's reference): a strongly twisted blade's is higher (UH-60A,
    # -18 deg twist: 13.1 deg at lever down, a 3/4-radius pitch of -0.4 deg).
    "collective_pitch_lever_down": (-20 * DEG, 20 * DEG, -5 * DEG, 15 * DEG),
    "collective_pitch_range": (1 * DEG, 40 * DEG, 5 * DEG, 30 * DEG),
    "longitudinal_cyclic_range": (1 * DEG, 40 * DEG, 3 * DEG, 25 * DEG),
    "lateral_cyclic_range": (1 * DEG, 40 * DEG, 3 * DEG, 25 * DEG),
    "tail_rotor_collective_pedals_centred": (-40 * DEG, 40 * DEG, -20 * DEG, 20 * DEG),
    "pedal_range": (1 * DEG, 40 * DEG, 5 * DEG, 35 * DEG),
    "collective_to_longitudinal_mixing": (-40 * DEG, 40 * DEG, -10 * DEG, 10 * DEG),
    "collective_to_tail_rotor_mixing": (-40 * DEG, 40 * DEG, -10 * DEG, 10 * DEG),
}

INTEGER = ("blade_count", "tail_rotor_blade_count")

# Derived groups at sea level ISA (name, unit, error range, usual range); computed by the loader
# from the emitted rotor_groups and isa (Lock number, solidity, flap-frequency ratio) and from
# their definitions (disc loading W / (pi R^2), tip Mach number Omega R / a_0).
DERIVED = {
    "Lock number": ("1", (0.5, 50.0), (3.0, 15.0)),
    "solidity": ("1", (0.005, 0.5), (0.03, 0.15)),
    "flap-frequency ratio": ("per rev", (1.0, 2.0), (1.0, 1.35)),
    "disc loading": ("N/m^2", (10.0, 5000.0), (100.0, 1000.0)),
    "tip Mach number": ("1", (0.05, 0.99), (0.4, 0.75)),
    "tail-rotor tip Mach number": ("1", (0.05, 0.99), (0.3, 0.8)),
    "tail-rotor radius / rotor radius": ("1", (0.01, 0.9), (0.08, 0.3)),
    "power loading": ("W/N", (1.0, 1e3), (10.0, 120.0)),
}
