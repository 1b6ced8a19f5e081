"""Padfield Sec. 3.4 (Table 3.1, Level 2): the blade-element main rotor. N_b individual rigid
blades flapping about their own hinges, section loads integrated numerically along the span
(Gauss-Legendre stations) and summed over the blades at their own azimuths: no disc averaging.

Derivation (kinematics from derivation.blade_kinematics, inflow from derivation.inflow):
1. Element velocity: blade_kinematics.element_velocity_blade with the hub as the reference point
   (h_R = x_cg = gamma_s = 0) and the hinge offset e kept; the hub moves relative to the air at
   (mu_x, mu_y, mu_z) Omega R and turns at Omega (p_bar_h, q_bar_h, r_bar_h), hub axes, as the
   Level 1 rotor sees it (the wind included, derivation.sub_models.main_rotor's kinematics).
   Blade k is at psi_k = psi_R + 2 pi (k - 1) / N_b and flaps by beta_k.
2. Air: the Pitt-Peters inflow Omega R (lambda_0 + r/R (lambda_1c cos psi + lambda_1s sin psi))
   down the shaft (the Level 1 states and convention), r = e + r_b the span station from the
   shaft. U_T = airspeed toward the leading edge (-y_b), U_P = airspeed up through the blade
   (+z_b), U_R along the blade. Yawed flow: only the normal (chordwise) component
   U = sqrt(U_T^2 + U_P^2) enters the section aerodynamics; U_R and its drag are neglected.
3. Angles, exact: phi = atan2(U_P, U_T), theta = theta_0 + theta_tw r/R + theta_1c cos psi +
   theta_1s sin psi, alpha = theta + phi. No main-rotor pitch-flap coupling parameter exists in
   layouts.PARAMETER (only the tail rotor's delta_3T): none is applied. Mach number
   M = U / a, a the ISA troposphere's speed of sound at the temperature where its density is the
   rotor's rho (derivation.atmosphere inverted: the rotor inputs carry rho, not the altitude).
4. Section forces per unit span: lift L = rho c U^2 c_l / 2 normal to the (U_T, U_P) flow, drag
   D = rho c U^2 c_d / 2 along it; in blade axes F_y = rho c U (c_l U_P - c_d U_T) / 2,
   F_z = rho c U (c_l U_T + c_d U_P) / 2. Three section models (element_entries):
   - "table" (the Level 2 rotor, aircraft_rhs_blade_element): c_l = F c_l,table(alpha, M),
     c_d = c_d,table(alpha, M), bilinear in the aircraft file's C81 table over 360 deg of alpha
     (stall and reversed flow are the table's; generated/aerofoil.py packed_section, the table
     packed after the parameter vector: layouts.BLADE_ELEMENT_DATA, BLADE_ELEMENT_TABLE_START).
     F is Prandtl's tip-loss factor (derivation.aerofoil.tip_loss_expression, Glauert's form at
     r/R and the element's phi), applied to the lift only (the drag has no tip loss), switched
     by s_F (1 in flight; 0 for the checks); its |sin phi| is kept above 1e-9 (F = 1 to machine
     precision there). The section pitching moment c_m is in the table but enters no load: the
     blades are rigid in pitch with prescribed controls, so it would only load the pitch links,
     which the model does not report (stated departure).
   - "linear" (blade_element_rotor_linear, for the checks): c_l = a_0 alpha continued over
     360 deg as a_0 sin(alpha) cos(alpha) (1 + 2/3 sin^2 alpha) (a_0 alpha to fifth order;
     pi-periodic, continuous through +-90 deg: the project's continuation, not a measured
     aerofoil), c_d = delta_0, no tip loss, span from the hinge.
   - "small_angle" (the Level 1 limit, aircraft_rhs_blade_element_small_angle): phi = U_P / U_T,
     U = U_T, c_l = a_0 alpha, c_d = delta_0, small flap angles (sin beta = beta, cos beta = 1),
     no tip loss, span from the hinge: issue 14's check against Level 1's trim.
   Level 1's delta_2 C_T^2 is left out: the drag would depend on the thrust being summed.
5. Loads: element force blade_R_hub^T (0, F_y, F_z) in hub axes, its moment about the hub
   centre (e e_r + r_b x_b) x force; the aerodynamic flap moment about the hinge r_b F_z.
   Summed over N_r Gauss-Legendre stations on the aerodynamic span and the N_b blades: a
   derivation.emit.Loop of N_b passes (tables: the azimuth offset and blade selectors), each an
   inner loop over the stations whose count N_r and nodes/weights on [0, 1] are read at run
   time from params (a RunTimeCount at layouts.BLADE_ELEMENT_STATIONS_START: the aircraft file's
   span_stations, 1..SPAN_STATIONS_MAX, default 16); the element kernel emitted once. The
   symbolic (unrolled) form, which the sympy checks sample, is at the default 16. The aerodynamic
   span runs from the root cut-out r_cut (from the shaft; layouts.BLADE_ELEMENT_DATA, the
   file's root_cutout, at least e) to the tip with the table, from the hinge otherwise. C_T,
   C_H, C_Y, C_Q and the aerodynamic hub moments C_L_aero, C_M_aero (over
   rho (Omega R)^2 pi R^2 (R)) as the Level 1 rotor defines them; they drive the same
   Pitt-Peters equations.
6. Flap equation of blade k about its hinge, from first principles: the inertial acceleration
   of the element along z_b (element_acceleration_blade: hub motion, body rates and
   accelerations, Omega_dot, beta_ddot) is linear in r_b, a_z = A_0 + A_1 r_b, so the inertial
   moment integral of r_b a_z dm is exactly M_beta A_0 + I_beta A_1 (M_beta, I_beta: first and
   second mass moments about the hinge; no uniform-blade assumption needed):
   M_beta A_0 + I_beta A_1 + K_beta beta_k = aerodynamic flap moment. Blade weight is neglected
   (as in Level 1).
7. Hub loads on the airframe: the aerodynamic force of the blades (their inertial reactions
   neglected: the blade mass is in the aircraft's, as in Level 1), and per blade the moment
   (K_beta + e M_beta Omega^2) beta_k about its axis of positive flap, -s_Omega e_t (the centre
   spring, and for e > 0 the normal component of the centrifugal tension Omega^2 M_beta acting at
   the offset; Padfield's offset-hinge hub stiffness). The aerodynamic torque goes to the rotor
   speed (drivetrain), as in Level 1.
Departure: the blade count is fixed when the code is emitted (BLADES = 4); the span stations are
chosen at run time (step 5).
"""

import functools

import numpy as np
import sympy as sp

from derivation import blade_kinematics as bk
from derivation import rotor
from derivation.layouts import (
    BLADE_ELEMENT_BLADES,
    BLADE_ELEMENT_DATA,
    BLADE_ELEMENT_NODES_START,
    BLADE_ELEMENT_STATIONS_START,
    BLADE_ELEMENT_WEIGHTS_START,
    BLADE_STATE,
    PARAMETER,
    ROTOR_AZIMUTH,
    SPAN_STATIONS_DEFAULT,
    SPAN_STATIONS_MAX,
    sym,
)

BLADES = BLADE_ELEMENT_BLADES
STATIONS = SPAN_STATIONS_DEFAULT  # the unrolled (symbolic) count; the emitted code reads N_r

R, c, a_0, delta_0, theta_tw = (sym(PARAMETER, n) for n in ("R", "c", "a_0", "delta_0", "theta_tw"))
e, I_beta, M_beta, K_beta = (sym(PARAMETER, n) for n in ("e", "I_beta", "M_beta", "K_beta"))
N_b = sym(PARAMETER, "N_b")
r_cut, s_F = (sym(BLADE_ELEMENT_DATA, n) for n in ("r_cut", "s_F"))
s_Omega = bk.s_Omega
Omega, rho = rotor.Omega, rotor.rho
psi_R = ROTOR_AZIMUTH[0].sym
FLAP = tuple(v.sym for v in BLADE_STATE[0::2])  # beta_1 .. beta_N
FLAP_RATE = tuple(v.sym for v in BLADE_STATE[1::2])  # beta_dot_1 .. beta_dot_N
psi, beta, beta_dot, r_b = bk.psi_, bk.beta_, bk.beta_dot_, bk.r_b.sym

# --- Step 1-2: element velocity relative to the air, blade axes.
_hub_frame = {bk.h_R: 0, bk.x_cg: 0, bk.gamma_s: 0}
_hub_motion = {k: v for k, v in rotor._hub_motion.items() if k != bk.r_b.sym}
velocity_blade = bk.element_velocity_blade.subs(_hub_frame).subs(_hub_motion)
r_station = e + r_b  # span station from the shaft
inflow = rotor.lambda_0 + r_station / R * (
    rotor.lambda_1c * sp.cos(psi) + rotor.lambda_1s * sp.sin(psi)
)
air_blade = bk.blade_R_hub * sp.Matrix([0, 0, Omega * R * inflow])
relative_air_blade = air_blade - velocity_blade
U_T, U_P, U_R = sp.symbols("U_T U_P U_R", real=True)
speeds = (
    (U_T, -relative_air_blade[1]),
    (U_P, relative_air_blade[2]),
)

# --- Step 3: angles.
phi, theta, alpha, U = sp.symbols("phi theta alpha U", real=True)
pitch = (
    rotor.theta_0
    + theta_tw * r_station / R
    + rotor.theta_1c * sp.cos(psi)
    + rotor.theta_1s * sp.sin(psi)
)
inflow_angle = sp.atan2(U_P, U_T)
speed = sp.sqrt(U_T**2 + U_P**2)


def mach_number(altitude_temperature):
    """M = U / a, a = sqrt(1.4 R_air T) (derivation.atmosphere's speed of sound)."""
    from derivation import atmosphere

    return speed / atmosphere.speed_of_sound.subs(atmosphere.temperature, altitude_temperature)


def _speed_of_sound_at_density():
    """a(rho): the ISA troposphere's speed of sound at the temperature where its density is rho,
    T = T_0 (rho / rho_0)^(1 / n), n = g_0 / (R_air L) - 1 (derivation.atmosphere inverted)."""
    from derivation import atmosphere as isa

    n = isa.g_0 / (isa.R_AIR * isa.LAPSE_RATE) - 1
    temperature = isa.T_0 * (rho / isa.rho_0) ** (1 / n)
    check = {isa.z_E: -3000.0}  # the inversion, at one altitude
    assert abs(temperature.subs(rho, isa.density.subs(check)) - isa.temperature.subs(check)) < 1e-9
    speed_of_sound = sp.sqrt(sp.Float("1.4") * isa.R_AIR * temperature)
    at_rho = speed_of_sound.subs(rho, isa.density.subs(check))
    assert abs(at_rho - isa.speed_of_sound.subs(check)) < 1e-9
    return speed_of_sound


# Mach number of the element's normal flow: the rotor sees the density, not the altitude.
M_e = sp.Symbol("M_e", real=True)
mach_at_density = speed / _speed_of_sound_at_density()


# --- Step 4: section forces per unit span, blade axes.
c_l, c_d = sp.symbols("c_l c_d", real=True)
F_y, F_z = sp.symbols("F_y F_z", real=True)
section_force = {
    F_y: rho * c * U * (c_l * U_P - c_d * U_T) / 2,
    F_z: rho * c * U * (c_l * U_T + c_d * U_P) / 2,
}
# Linear lift, continued over 360 deg: pi-periodic (thin-aerofoil symmetry: the flat plate's
# lift repeats when the flow comes from the trailing edge) and continuous (zero at +-90 deg, so
# that the reversed-flow boundary, where alpha passes +-90 deg, has no jump):
# a_0 sin(alpha) cos(alpha) (1 + 2/3 sin^2(alpha)) = a_0 (alpha + O(alpha^5)).
LIFT_360 = sp.sin(alpha) * sp.cos(alpha) * (1 + sp.Rational(2, 3) * sp.sin(alpha) ** 2)
assert sp.series(LIFT_360, alpha, 0, 5).removeO() == alpha
LINEAR = {c_l: a_0 * LIFT_360, c_d: delta_0}
# The Level 1 small-angle limit (phi = U_P / U_T, U = U_T), written without the division.
SMALL_ANGLE_FORCE = {
    F_y: rho * c * (a_0 * (theta * U_T * U_P + U_P**2) - delta_0 * U_T**2) / 2,
    F_z: rho * c * (a_0 * (theta * U_T**2 + U_T * U_P) + delta_0 * U_T * U_P) / 2,
}

# --- Step 5: element loads in hub axes; moment about the hub centre; flap moment.
force_hub = bk.blade_R_hub.T * sp.Matrix([0, F_y, F_z])
position_hub = e * bk.e_r + r_b * bk.x_b
moment_hub = position_hub.cross(force_hub)
flap_moment = r_b * F_z


# Table-driven sections: c_l, c_d of the aircraft file's aerofoil table at (alpha, M_e)
# (generated/aerofoil.py packed_section), the lift times Prandtl's tip-loss factor F (switched by
# s_F; its |sin phi| kept above 1e-9, where F = 1 to machine precision: the lookup at phi = 0).
F_tip = sp.Symbol("F_tip", real=True)


def _tip_loss():
    from derivation import aerofoil
    from derivation.layouts import TIP_LOSS_INPUT

    r_e, phi_e = (v.sym for v in TIP_LOSS_INPUT)
    prandtl = aerofoil.tip_loss_expression()
    prandtl = prandtl.xreplace({sp.Abs(sp.sin(phi_e)): sp.Max(sp.Abs(sp.sin(phi_e)), 1e-9)})
    assert prandtl.has(sp.Max), "the tip-loss factor's |sin phi| is regularised"
    return 1 + s_F * (prandtl.xreplace({r_e: r_station / R, phi_e: phi}) - 1)


def _table_coefficients():
    from derivation.aerofoil import section_drag, section_lift

    return {c_l: F_tip * section_lift(alpha, M_e), c_d: section_drag(alpha, M_e)}


AERODYNAMICS = ("table", "linear", "small_angle")


def element_entries(aerodynamics="table"):
    """The entries of one element: speeds, angles, section force, hub-axis loads; with the
    aircraft's aerofoil table and tip loss ("table"), the linear lift continued over 360 deg
    and constant drag ("linear", exact angles) or the Level 1 small-angle forces."""
    angles = ((theta, pitch),)
    if aerodynamics == "small_angle":
        return (*speeds, *angles, *SMALL_ANGLE_FORCE.items())
    angles += ((phi, inflow_angle), (alpha, theta + phi), (U, speed))
    if aerodynamics == "linear":
        forces = tuple((s, f.xreplace(LINEAR)) for s, f in section_force.items())
        return (*speeds, *angles, *forces)
    sections = ((M_e, mach_at_density), (F_tip, _tip_loss()))
    sections += tuple(_table_coefficients().items())
    return (*speeds, *angles, *sections, *section_force.items())


# --- The loop over the blades, each over the span stations read at run time (step 5).
_x, _w = np.polynomial.legendre.leggauss(STATIONS)
NODES, WEIGHTS = tuple((1 + x) / 2 for x in _x), tuple(w / 2 for w in _w)  # on [0, 1]
xi_g, w_g, dpsi_g = sp.symbols("xi_g w_g dpsi_g", real=True)
SELECT = sp.symbols(" ".join(f"sel_{k}" for k in range(1, BLADES + 1)), real=True)
F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h = sp.symbols(
    "F_x_h F_y_h F_z_h M_x_h M_y_h M_z_h", real=True
)
HUB_SUMS = (F_x_h, F_y_h, F_z_h, M_x_h, M_y_h, M_z_h)
FLAP_MOMENT = sp.symbols(" ".join(f"M_aero_{k}" for k in range(1, BLADES + 1)), real=True)


def blade_loop(name="blade_element", aerodynamics="table"):
    """Loop over N_b blades, each over N_r Gauss stations (count, nodes and weights read from
    params at run time; unrolled at STATIONS), accumulating the hub-axis aerodynamic force,
    moment about the hub centre and each blade's aerodynamic flap moment. The aerodynamic span
    runs from the root cut-out r_cut (>= e, from the shaft) to the tip with the aerofoil table
    ("table"), from the hinge to the tip otherwise (element_entries)."""
    if aerodynamics not in AERODYNAMICS:
        raise ValueError(f"aerodynamics: got {aerodynamics!r}, expected one of {AERODYNAMICS}")
    small_angle = aerodynamics == "small_angle"
    inboard = r_cut - e if aerodynamics == "table" else 0  # hinge to the span's start
    span = R - e - inboard
    f_h, m_h = sp.symbols("f_x f_y f_z", real=True), sp.symbols("m_x m_y m_z", real=True)
    body = (
        (psi, psi_R + dpsi_g),
        (beta, sum(s * b for s, b in zip(SELECT, FLAP, strict=True))),
        (beta_dot, sum(s * b for s, b in zip(SELECT, FLAP_RATE, strict=True))),
        (r_b, inboard + span * xi_g),
        *element_entries(aerodynamics),
        *zip(f_h, force_hub, strict=True),
        *zip(m_h, moment_hub, strict=True),
    )
    if small_angle:  # the Level 1 limit: small flap angles too
        flap = {sp.sin(beta): beta, sp.cos(beta): 1}
        body = tuple((s, sp.sympify(e).xreplace(flap)) for s, e in body)
    dr = span * w_g
    update = {s: s + dr * f for s, f in zip(HUB_SUMS, (*f_h, *m_h), strict=True)}
    update |= {m: m + dr * sel * flap_moment for m, sel in zip(FLAP_MOMENT, SELECT, strict=True)}
    tables = (
        (dpsi_g, tuple(2 * np.pi * k / BLADES for k in range(BLADES))),
        *((sel, tuple(float(k == b) for k in range(BLADES))) for b, sel in enumerate(SELECT)),
    )
    from derivation.emit import Loop, RunTimeCount

    stations = RunTimeCount(
        "params",
        BLADE_ELEMENT_STATIONS_START,
        SPAN_STATIONS_MAX,
        tables=((xi_g, BLADE_ELEMENT_NODES_START), (w_g, BLADE_ELEMENT_WEIGHTS_START)),
        unrolled=((xi_g, NODES), (w_g, WEIGHTS)),
    )
    return Loop(
        name,
        BLADES,
        carried=tuple((s, sp.S.Zero) for s in (*HUB_SUMS, *FLAP_MOMENT)),
        body=body,
        update=update,
        tables=tables,
        inner=stations,
    )


# --- Coefficients (Level 1 definitions) and hub moments of the springs / offset hinges.
_disc = rho * (Omega * R) ** 2 * sp.pi * R**2
COEFFICIENTS = {
    "C_T": -F_z_h / _disc,
    "C_H": -F_x_h / _disc,
    "C_Y": F_y_h / _disc,
    "C_Q": s_Omega * M_z_h / (_disc * R),
    "C_L_aero": M_x_h / (_disc * R),
    "C_M_aero": M_y_h / (_disc * R),
}


def blade_azimuth(k):
    """Azimuth of blade k (0-based)."""
    return psi_R + 2 * sp.pi * k / BLADES


_hub_stiffness = K_beta + e * M_beta * Omega**2
hub_moment = sum(
    (
        _hub_stiffness * FLAP[k] * (-s_Omega * bk.e_t.subs(psi, blade_azimuth(k)))
        for k in range(BLADES)
    ),
    sp.zeros(3, 1),
)  # hub axes: (rolling, pitching, 0)


# --- Step 6: the flap equation of one blade about its hinge.
def _flap_acceleration():
    a_z = sp.expand(bk.element_acceleration_blade[2])
    A_1 = sp.diff(a_z, r_b)
    assert sp.diff(A_1, r_b) == 0, "the element acceleration is linear in r_b"
    A_0 = a_z.subs(r_b, 0)
    M_aero = sp.Symbol("M_aero", real=True)
    lhs = M_beta * A_0 + I_beta * A_1 + K_beta * beta - M_aero
    mass = sp.diff(lhs, bk.beta_ddot_).subs(s_Omega**2, 1)  # s_Omega = +-1
    rest = lhs.subs(bk.beta_ddot_, 0)
    assert sp.diff(rest, bk.beta_ddot_) == 0
    return M_aero, sp.simplify(mass), -rest / sp.simplify(mass), (A_0, A_1)


M_aero, FLAP_MASS, FLAP_ACCELERATION, FLAP_INERTIA_TERMS = _flap_acceleration()
assert FLAP_MASS == I_beta, "the flap acceleration appears only in I_beta A_1"


def blade_flap_acceleration(k):
    """beta_ddot of blade k (0-based): the flap equation at its azimuth, flap and rate."""
    return FLAP_ACCELERATION.xreplace(
        {M_aero: FLAP_MOMENT[k], psi: blade_azimuth(k), beta: FLAP[k], beta_dot: FLAP_RATE[k]}
    )


def multiblade_start():
    """Blade states on Level 1 flapping: beta_k = beta_0 + beta_1c cos psi_k + beta_1s sin psi_k
    and its time derivative (psi' = Omega)."""
    b0, b1c, b1s = rotor.FLAP_STATES
    d0, d1c, d1s = sp.symbols("beta_0_dot beta_1c_dot beta_1s_dot", real=True)
    rows = []
    for k in range(BLADES):
        p = blade_azimuth(k)
        rows.append(b0 + b1c * sp.cos(p) + b1s * sp.sin(p))
        rows.append(d0 + (d1c + Omega * b1s) * sp.cos(p) + (d1s - Omega * b1c) * sp.sin(p))
    return rows


@functools.cache
def variant_parts(small_angle=False):
    """(stages, rows, substitutions) of the aircraft_rhs_blade_element variant
    (derivation.aircraft.VARIANTS), built on the base model's stages; with ``small_angle`` those
    of its Level 1 limit, aircraft_rhs_blade_element_small_angle (the sections' small-angle
    forces and small flap angles of blade_loop(small_angle=True)), for issue 14's trim check."""
    from derivation import aircraft as ac
    from derivation import sub_models as sm
    from derivation.layouts import FLAP_STATE

    base = ac.aircraft().stages
    names = {"C_T": sm.C_T, "C_H": sm.C_H, "C_Y": sm.C_Y, "C_Q": sm.C_Q}
    names |= {"C_L_aero": sm.C_L_aero, "C_M_aero": sm.C_M_aero}
    replaced = {names[n]: e for n, e in COEFFICIENTS.items()}
    replaced |= {sm.L_h: hub_moment[0], sm.M_h: hub_moment[1]}

    def swap(stage):
        return tuple((s, replaced.get(s, e)) for s, e in base[stage])

    Omega_dot = bk.Omega_dot_
    omega_row = ac.aircraft().rows[Omega]
    stages = {
        "blade_loads": (
            blade_loop("blade_element_small_angle", "small_angle")
            if small_angle
            else blade_loop("blade_element", "table")
        ),
        "thrust": swap("thrust"),
        "coefficients": swap("coefficients"),
        "blade_flap": (
            (Omega_dot, omega_row),
            *(
                (sp.Symbol(f"beta_ddot_{k + 1}", real=True), blade_flap_acceleration(k))
                for k in range(BLADES)
            ),
        ),  # fmt: skip
    }
    rows = {psi_R: Omega}
    for k in range(BLADES):
        rows[FLAP[k]] = FLAP_RATE[k]
        rows[FLAP_RATE[k]] = sp.Symbol(f"beta_ddot_{k + 1}", real=True)
    substitutions = dict.fromkeys((v.sym for v in FLAP_STATE), 0)
    return stages, rows, substitutions


def parameters_with_table(arg_class):
    """The params argument of the blade-element loads: PARAMETER, then BLADE_ELEMENT_DATA (the
    span stations follow, derivation.layouts.BLADE_ELEMENT_STATIONS_START, then the packed
    aerofoil table, BLADE_ELEMENT_TABLE_START)."""
    from dataclasses import replace

    base = arg_class.array("params", PARAMETER, "parameter vector (layouts.PARAMETER)")
    extended = arg_class.array(
        "params",
        PARAMETER + BLADE_ELEMENT_DATA,
        "parameter vector (layouts.PARAMETER), then layouts.BLADE_ELEMENT_DATA, the span "
        "stations and the packed aerofoil table (heliflight.blade_element.model_params)",
    )
    return replace(extended, base=base)


def functions():
    """What generated/blade_element.py contains: the blade-element rotor loads (exact and Level 1
    small-angle) and the flap equation of one blade, for the checks."""
    from derivation.emit import Arg, Function, Out
    from derivation.layouts import ROTOR_INPUT, STATE, Var, var
    from derivation.quantities import STATE_DERIVATIVE
    from derivation.quantities import Omega_dot as Omega_dot_var
    from derivation.quantities import beta as beta_var
    from derivation.quantities import beta_dot as beta_dot_var
    from derivation.quantities import psi as psi_var

    rotor_in = Arg.array("rotor_in", ROTOR_INPUT, "rotor inputs in hub axes")
    params = Arg.array("params", PARAMETER, "parameter vector (layouts.PARAMETER)")
    params_table = parameters_with_table(Arg)
    blades = tuple(Arg.scalar(v) for v in (*ROTOR_AZIMUTH, *BLADE_STATE))
    labels = (*COEFFICIENTS, "L_h", "M_h", *(s.name for s in FLAP_MOMENT))
    out = sp.Matrix([*COEFFICIENTS.values(), hub_moment[0], hub_moment[1], *FLAP_MOMENT])
    ref = "Padfield Sec. 3.4 (Level 2), blade kinematics of Sec. 3A.4"
    loads = []
    kinds = {
        "blade_element_rotor": ("table", " (aerofoil table, root cut-out, tip loss)."),
        "blade_element_rotor_linear": ("linear", " (linear lift over 360 deg, full span)."),
        "blade_element_rotor_small_angle": ("small_angle", " (Level 1 small-angle sections)."),
    }
    for name, (kind, what) in kinds.items():
        loads.append(
            Function(
                name,
                "Blade-element rotor: coefficients, hub moments, flap moments of each blade" + what,
                ref,
                (rotor_in, *blades, params_table),
                (
                    Out(
                        "out",
                        out,
                        "(C_T, C_H, C_Y, C_Q, C_L_aero, C_M_aero, L_h [N m], "
                        "M_h [N m], M_aero_k [N m])",
                        labels=labels,
                    ),
                ),
                stages=(blade_loop(name, kind),),
            )  # fmt: skip
        )
    state = Arg.array("state", STATE, "state vector (layouts.STATE)")
    state_dot = Arg.array("state_dot", STATE_DERIVATIVE, "time derivative of the state vector")
    scalar = Arg.scalar
    flap_in = (scalar(psi_var), scalar(var(ROTOR_INPUT, "Omega")), scalar(Omega_dot_var))
    flap_in += (scalar(beta_var), scalar(beta_dot_var))
    aero = Arg.scalar(
        Var("M_aero", "aerodynamic_flap_moment", "N*m", "aerodynamic flap moment about the hinge")
    )
    from derivation.layouts import AIRCRAFT_STATE, AIRCRAFT_STATE_BLADE_ELEMENT

    rows = [row.subs(psi_R, 0) for row in multiblade_start()]
    blade_rows = dict(zip((v.sym for v in BLADE_STATE), rows, strict=True))
    start = sp.Matrix(
        [
            blade_rows.get(v.sym, 0 if v.sym == psi_R else v.sym)
            for v in AIRCRAFT_STATE_BLADE_ELEMENT
        ]
    )
    return (
        *loads,
        Function(
            "blade_element_start",
            "Level 2 state from a Level 1 state: blades on its multiblade flapping, psi_R = 0.",
            "Padfield Sec. 3.2.1 (multiblade coordinates)",
            (Arg.array("state", AIRCRAFT_STATE, "Level 1 aircraft state"), params),
            (
                Out(
                    "out",
                    start,
                    "layouts.AIRCRAFT_STATE_BLADE_ELEMENT",
                    labels=tuple(v.name for v in AIRCRAFT_STATE_BLADE_ELEMENT),
                ),
            ),
        ),
        Function(
            "blade_flap_acceleration",
            "Flap acceleration of one blade about its hinge (inertia exact in M_beta, I_beta).",
            ref,
            (state, state_dot, *flap_in, aero, params),
            (Out("out", sp.Matrix([FLAP_ACCELERATION]), "(beta_ddot,) [rad/s^2]"),),
        ),
    )
