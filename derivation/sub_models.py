"""The sub-models of the Level 1 aircraft (Padfield Sec. 3.3) as SubModel declarations
(derivation.submodel), wired by derivation.aircraft.WIRING.

Each function builds one sub-model from its derivation module, once (functools.cache), when the
aircraft is derived; importing this module derives nothing. A sub-model names its inputs (read
from other sub-models, the rigid body or the demands), its states with their d/dt rows, its named
stages and the outputs it offers; its loads are forces and moments in body axes about the cg.
Its parameters are the layouts.PARAMETER symbols its expressions use (listed, not typed twice).

Conventions of the coupling (derivation.aircraft's docstring gives the physics):
- the main rotor's hub velocity relative to the air (the wind sub-model's at the hub) and rates
  in hub axes come from the body state (derivation.blade_kinematics), as advance ratios over
  Omega R and rates over Omega, with the multiblade flap rates beta' = beta_dot / Omega;
  beta_ddot = Omega^2 beta'';
- ground effect: R/h from the hub's height above the ground, floored (GROUND_EFFECT_FLOOR);
- the rotors' coefficients are named stages (the thrust, the profile drag, the others), shared
  by the main and tail rotors so that they are evaluated together.
"""

import functools

import sympy as sp

from derivation.dag import free_symbols
from derivation.layouts import (
    ACTUATOR_STATE,
    CONTROL,
    DRIVETRAIN_STATE,
    FLAP_STATE,
    INFLOW_STATE,
    PARAMETER,
    ROTOR_INPUT,
    STATE,
)
from derivation.quantities import FORCE_MOMENT
from derivation.submodel import SubModel

_S = {v.symbol: v.sym for v in (*STATE, *FLAP_STATE, *INFLOW_STATE, *DRIVETRAIN_STATE)}
_P = {v.symbol: v.sym for v in PARAMETER}
_IN = {v.symbol: v.sym for v in ROTOR_INPUT}
Omega, R, s_Omega = _S["Omega"], _P["R"], _P["s_Omega"]
BODY = ("u", "v", "w", "p", "q", "r")
LOAD_NAMES = tuple(v.symbol for v in FORCE_MOMENT)  # X, Y, Z [N], L, M, N [N m]
GROUND_EFFECT_FLOOR = sp.Rational(1, 2)  # h / R below which R / h is held (Eq. 3.218 fails)

# Named quantities of the rotors (stage symbols the aircraft's outputs and variants refer to).
C_T, C_H, C_Y, C_Q = sp.symbols("C_T C_H C_Y C_Q", real=True)
L_h, M_h, C_QT = sp.symbols("L_h M_h C_QT", real=True)
C_L_aero, C_M_aero = sp.symbols("C_L_aero C_M_aero", real=True)
# The spring hub moments (L_h, M_h) in body axes, named so that a variant can replace them.
L_hb, M_hb, N_hb = sp.symbols("L_hb M_hb N_hb", real=True)
Q_R, Q_T = sp.symbols("Q_R Q_T", real=True)  # the rotors' aerodynamic torques [N m]
Q_shaft = sp.Symbol("Q_shaft", real=True)  # torque the transmission delivers to the main rotor
FLAP_RATE_STATES = tuple(_S[n] for n in ("beta_0_dot", "beta_1c_dot", "beta_1s_dot"))


def _inputs(names):
    """{name: symbol} of state, rotor-input, body-axis wind or layout names (one symbol each)."""
    from derivation import wind

    table = {**_IN, **_S, **{v.symbol: v.sym for v in (*ACTUATOR_STATE, *CONTROL)}}
    table |= {s.name: s for body in wind.BODY.values() for s in body}
    return {n: table[n] for n in names.split()}


def _parameters(*exprs):
    """The layouts.PARAMETER symbols that the expressions use, in layout order."""
    used = free_symbols(*exprs)
    return tuple(v.symbol for v in PARAMETER if v.sym in used)


def _declare(name, summary, reference, inputs, **parts):
    """A SubModel whose parameters are those its expressions use."""
    draft = SubModel(name, summary, reference, inputs=inputs, **parts)
    return SubModel(
        name,
        summary,
        reference,
        inputs=inputs,
        parameters=_parameters(*draft.expressions()),
        **parts,
    )


@functools.cache
def rotor_groups() -> dict:
    """derivation.rotor's derived groups (gamma, s, lambda_beta^2) written out in parameters."""
    from derivation import rotor

    lam = rotor.GROUPS[rotor.lambda_beta_sq]
    return {g: e.subs(rotor.lambda_beta_sq, lam) for g, e in rotor.GROUPS.items()}


def with_groups(expr):
    """A rotor expression with its derived groups written out (delta stays a named stage)."""
    return expr.xreplace(rotor_groups())


@functools.cache
def rigid_body() -> SubModel:
    """Padfield Sec. 3A.1: the rigid body's accelerations from the summed loads."""
    from derivation import axes
    from derivation import blade_kinematics as bk

    body_dots = (bk.u_dot, bk.v_dot, bk.w_dot, bk.p_dot, bk.q_dot, bk.r_dot)
    states = dict(
        zip(axes.RIGID_BODY_STATES, [*body_dots, *axes.rigid_body_rates[6:]], strict=True)
    )
    return _declare(
        "rigid_body",
        "six-degree-of-freedom rigid body: accelerations, Euler angles, position",
        "Padfield Sec. 3A.1 (Eqs. 3A.1-3A.3)",
        dict(zip(LOAD_NAMES, (axes.X, axes.Y, axes.Z, axes.L, axes.M, axes.N), strict=True)),
        states={_S[n]: row for n, row in states.items()},
        stages={"accelerations": tuple(zip(body_dots, axes.rigid_body_rates[:6], strict=True))},
        outputs={
            **{n: _S[n] for n in ("u", "v", "w", "p", "q", "r", "Phi", "Theta", "Psi", "z_E")},
            "p_dot": bk.p_dot,
            "q_dot": bk.q_dot,
            "r_dot": bk.r_dot,
            "n_z": -axes.Z / (_P["M_a"] * _P["g"]),
        },
    )


@functools.cache
def atmosphere() -> SubModel:
    """ISA density at the flight altitude (derivation.atmosphere)."""
    from derivation import atmosphere as isa

    rho = _IN["rho"]
    return _declare(
        "atmosphere",
        "ISA troposphere: density at the altitude -z_E",
        "ISO 2533; Padfield Sec. 3.3",
        _inputs("z_E"),
        stages={"kinematics": ((rho, isa.density),)},
        outputs={"rho": rho},
    )


@functools.cache
def wind() -> SubModel:
    """The wind at the four component points, resolved in body axes (derivation.wind)."""
    from derivation import wind as air

    return _declare(
        "wind",
        "disturbance air velocity (layouts.WIND, Earth axes) at the hub, tail rotor, fuselage "
        "and empennage, in body axes",
        "Padfield Sec. 5.2; derivation.wind",
        _inputs("Phi Theta Psi"),
        stages={"wind": air.STAGE},
        outputs={s.name: s for s, _ in air.STAGE},
    )


@functools.cache
def main_rotor() -> SubModel:
    """The Level 1 main rotor in the aircraft: kinematics, coefficients, flap dynamics, loads."""
    from derivation import axes, inflow, rotor
    from derivation import blade_kinematics as bk

    hub_velocity, hub_rates = bk.hub_air_velocity_hub, bk.body_rates_hub
    hub_height = -(_S["z_E"] + (axes.earth_R_body * bk.hub_position_body)[2]) - _P["h_G"]
    kinematics = (
        (
            rotor.R_over_h,
            sp.Piecewise(
                (1 / GROUND_EFFECT_FLOOR, hub_height < GROUND_EFFECT_FLOOR * R),
                (R / hub_height, True),
            ),
        ),
        (rotor.mu_x, hub_velocity[0] / (Omega * R)),
        (rotor.mu_y, hub_velocity[1] / (Omega * R)),
        (rotor.mu_z, hub_velocity[2] / (Omega * R)),
        (rotor.p_bar_h, hub_rates[0] / Omega),
        (rotor.q_bar_h, hub_rates[1] / Omega),
        (rotor.r_bar_h, hub_rates[2] / Omega),
        *zip(rotor.FLAP_RATES, (x / Omega for x in FLAP_RATE_STATES), strict=True),
    )
    disc = rotor.rho * (Omega * R) ** 2 * sp.pi * R**2
    hub_moment_body = bk.body_R_hub * sp.Matrix([L_h, M_h, 0])
    force_hub = disc * sp.Matrix([-C_H, C_Y, -C_T])
    # Reaction of the shaft torque on the airframe: along +s_Omega z_hub (derivation.powerplant).
    shaft_torque_hub = sp.Matrix([0, 0, s_Omega * Q_shaft])
    force = bk.body_R_hub * force_hub
    moment = (
        sp.Matrix([L_hb, M_hb, N_hb])
        + bk.body_R_hub * shaft_torque_hub
        + bk.hub_position_body.cross(force)
    )
    hub_angular_acceleration = bk.hub_R_body * sp.Matrix([bk.p_dot, bk.q_dot, bk.r_dot])
    x, x_p = sp.Matrix(rotor.FLAP_STATES), sp.Matrix(rotor.FLAP_RATES)
    flap_pp = with_groups(rotor.flap_forcing - rotor.flap_damping * x_p - rotor.flap_stiffness * x)
    rows = dict(zip(rotor.FLAP_STATES, FLAP_RATE_STATES, strict=True))
    rows |= dict(zip(FLAP_RATE_STATES, Omega**2 * flap_pp, strict=True))
    return _declare(
        "main_rotor",
        "Level 1 main rotor: multiblade flap, strip-theory coefficients, hub loads",
        "Padfield Sec. 3.2.1 (Eqs. 3.218 ground effect), derivation.rotor",
        _inputs(
            "u v w p q r Phi Theta z_E rho Omega lambda_0 lambda_1s lambda_1c "
            "theta_0 theta_1s theta_1c u_wbH v_wbH w_wbH"
        )
        | {"p_dot": bk.p_dot, "q_dot": bk.q_dot, "r_dot": bk.r_dot, "Q_shaft": Q_shaft},
        states=rows,
        stages={
            "kinematics": kinematics,
            "thrust": ((C_T, with_groups(rotor.C_T)),),
            "profile_drag": ((rotor.delta, rotor.delta_0 + rotor.delta_2 * C_T**2),),
            "coefficients": (
                (C_L_aero, with_groups(inflow.C_L_aero)),
                (C_M_aero, with_groups(inflow.C_M_aero)),
                (C_H, with_groups(rotor.C_H)),
                (C_Y, with_groups(rotor.C_Y)),
                (C_Q, with_groups(rotor.C_Q)),
                (L_h, with_groups(rotor.hub_moment[0])),
                (M_h, with_groups(rotor.hub_moment[1])),
            ),
            "torques": (
                (Q_R, disc * R * C_Q),
                *zip((L_hb, M_hb, N_hb), hub_moment_body, strict=True),
            ),
            "hub_accelerations": (
                (rotor.p_bar_h_p, hub_angular_acceleration[0] / Omega**2),
                (rotor.q_bar_h_p, hub_angular_acceleration[1] / Omega**2),
            ),
        },
        outputs={
            **{s.name: s for s in (rotor.mu_x, rotor.mu_y, rotor.mu_z, rotor.R_over_h)},
            **{s.name: s for s in (C_T, C_L_aero, C_M_aero, C_H, C_Y, C_Q, Q_R)},
            "T_mr": disc * C_T,
        },
        loads={"main_rotor": (force, moment)},
        frame="body axes, about the cg (hub loads through the shaft tilt)",
    )


@functools.cache
def inflow() -> SubModel:
    """Pitt-Peters dynamic inflow of the main rotor, in ground effect (derivation.inflow)."""
    from derivation import inflow as pitt_peters

    return _declare(
        "inflow",
        "Pitt-Peters dynamic inflow of the main rotor (uniform and first harmonics)",
        "Padfield Sec. 3.2.1; Pitt & Peters (1981)",
        _inputs("Omega mu_x mu_y mu_z R_over_h")
        | {"C_T": C_T, "C_L_aero": C_L_aero, "C_M_aero": C_M_aero},
        states=inflow_rows(pitt_peters.PITT_PETERS_SKEW_GAIN),
        outputs={s.name: s for s in pitt_peters.INFLOW_STATES},
    )


@functools.cache
def inflow_rows(skew_gain) -> dict:
    """{inflow state: d/dt} of the Pitt-Peters inflow with wake-skew gain ``skew_gain``
    (derivation.inflow: Pitt-Peters' own, or Coleman's for Padfield's reduction)."""
    from derivation import inflow as pitt_peters

    rates = Omega * pitt_peters.inflow_rates_given(C_T, C_L_aero, C_M_aero, skew_gain)
    return dict(zip(pitt_peters.INFLOW_STATES, rates, strict=True))


@functools.cache
def tail_rotor() -> SubModel:
    """The tail rotor: kinematics, quasi-steady flap with delta_3, uniform inflow, loads."""
    from derivation import inflow as momentum
    from derivation import tail_rotor as tr

    # Tail-rotor drive failure (a runtime event): eta_T (tail_rotor_drive_fraction, 1 driven,
    # 0 failed) scales its thrust, loads and torque on the drivetrain (the project's, not
    # Padfield's: the stopped rotor's residual drag and the fin's changed flow are neglected).
    eta_T = _P["eta_T"]
    row = tr.Omega_T * momentum.uniform_inflow_rate(tr.C_TT, tr.mu_sq_T, tr.mu_zT, tr.lambda_0T, 0)
    return _declare(
        "tail_rotor",
        "tail rotor: quasi-steady flap with delta_3, uniform momentum inflow",
        "Padfield Sec. 3.2.2, derivation.tail_rotor",
        _inputs("u v w p q r rho Omega theta_0T u_wbT v_wbT w_wbT"),
        states={tr.lambda_0T: row},
        stages={
            "kinematics": tr.kinematics,
            "tail_flap_matrix": tr.flap_matrix_stage,
            "tail_flap_forcing": tr.flap_forcing_stage,
            "tail_flap_solution": tr.flap_solution,
            "thrust": ((tr.C_TT, tr.thrust_coefficient),),
            "profile_drag": ((tr.delta_T, tr.profile_drag),),
            "coefficients": ((C_QT, tr.torque_coefficient),),
            "torques": ((Q_T, eta_T * tr.torque_scale * C_QT),),
        },
        outputs={"Q_T": Q_T, "T_tr": eta_T * tr.thrust, **{s.name: s for s in tr.FLAP_STATES}},
        loads={"tail_rotor": (eta_T * tr.force_body, eta_T * tr.moment_body)},
        frame="body axes, about the cg",
    )


def _airframe_stage(models):
    """{load name: its six symbols}, and the airframe stage entries of each model's 6-vector."""
    entries = tuple(
        (sp.Symbol(f"{load}_{name}", real=True), expr[k])
        for name, expr in models.items()
        for k, load in enumerate(LOAD_NAMES)
    )
    loads = {
        name: (
            sp.Matrix([s for s, _ in entries[6 * i : 6 * i + 3]]),
            sp.Matrix([s for s, _ in entries[6 * i + 3 : 6 * i + 6]]),
        )
        for i, name in enumerate(models)
    }
    return entries, loads


@functools.cache
def fuselage() -> SubModel:
    """The fuselage's loads in the main rotor's wake (derivation.fuselage)."""
    from derivation import fuselage as body

    entries, loads = _airframe_stage({"fuselage": body.loads_of_the_aircraft})
    return _declare(
        "fuselage",
        "fuselage aerodynamic loads in the main rotor's wake",
        "Padfield Sec. 3.2.2, derivation.fuselage",
        _inputs("u v w rho Omega lambda_0 mu_x mu_y mu_z u_wbF v_wbF w_wbF"),
        stages={"airframe": entries},
        loads=loads,
        frame="body axes, about the cg",
    )


@functools.cache
def empennage() -> SubModel:
    """Tailplane and fin as lifting surfaces in the wake (derivation.empennage)."""
    from derivation import empennage as tail

    entries, loads = _airframe_stage({"tailplane": tail.tailplane_loads, "fin": tail.fin_loads})
    return _declare(
        "empennage",
        "horizontal tailplane and vertical fin",
        "Padfield Sec. 3.2.3, derivation.empennage",
        _inputs("u v w p q r rho Omega lambda_0 mu_x mu_y mu_z u_wbE v_wbE w_wbE"),
        stages={"airframe": entries},
        loads=loads,
        frame="body axes, about the cg",
    )


@functools.cache
def ground_contact() -> SubModel:
    """Spring-damper gear points with regularised Coulomb friction (derivation.ground_contact)."""
    from derivation import ground_contact as gc

    return _declare(
        "ground_contact",
        "gear points: spring-damper normal force, regularised Coulomb friction, level ground",
        "JSBSim FGLGear contact form, derivation.ground_contact",
        _inputs("u v w p q r Phi Theta Psi z_E"),
        stages={"contact_attitude": gc.attitude_stage, "contact_normal": gc.normal_stage},
        loads={"ground_contact": (gc.force_body, gc.moment_body)},
        frame="body axes, about the cg",
    )


@functools.cache
def drivetrain() -> SubModel:
    """Rotor speed, engine and governor (derivation.powerplant)."""
    from derivation import powerplant as pp

    return _declare(
        "drivetrain",
        "rotor speed, engine torque lag and isochronous governor",
        "Padfield Sec. 3.2.4, derivation.powerplant",
        {"Q_R": pp.Q_R, "Q_T": pp.Q_T, "z_E": _S["z_E"]},  # z_E: the power's lapse
        states=dict(zip((pp.Omega, pp.Q_e, pp.x_gov), pp.drivetrain_rates, strict=True)),
        outputs={
            "Omega": pp.Omega,
            "Q_shaft": pp.shaft_torque_on_airframe,
            "P_req": pp.power_required,
            "P_avail": pp.power_available,
        },
    )


@functools.cache
def fcs() -> SubModel:
    """Actuators and rate feedback (derivation.controls)."""
    from derivation import controls

    return _declare(
        "fcs",
        "first-order blade-pitch actuators with rate and attitude feedback (SAS)",
        "Padfield Sec. 3.2.5, derivation.controls",
        _inputs("p q r Phi Theta theta_0_d theta_1s_d theta_1c_d theta_0T_d"),
        states=dict(zip(controls.pitch, controls.actuator_rates, strict=True)),
        stages={"fcs_attitude": controls.attitude_stage},
        outputs={v.symbol: v.sym for v in ACTUATOR_STATE},
    )


def demand() -> SubModel:
    """The blade-pitch demands, inputs of the emitted functions (layouts.CONTROL)."""
    return SubModel(
        "demand",
        "blade-pitch demands (function inputs)",
        "layouts.CONTROL",
        outputs={v.symbol: v.sym for v in CONTROL},
    )
