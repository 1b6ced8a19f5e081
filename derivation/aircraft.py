"""Padfield Sec. 3.3: the whole Level 1 helicopter, assembled.

One right-hand side dx/dt = f(x, u, params) for the layout AIRCRAFT_STATE (rigid body, main-rotor
flap in multiblade coordinates, inflow, drivetrain, actuators), with u the blade-pitch demands
(layouts.CONTROL). The sub-models each deliver forces and moments in a named frame at a named
point; they are transferred to the cg and summed here, and nowhere else:
- main rotor (derivation.rotor): hub axes at the hub, transferred through the shaft tilt;
- tail rotor (derivation.tail_rotor), powerplant (derivation.powerplant), flight control system
  (derivation.controls), atmosphere (derivation.atmosphere).
The sub-models are declared in derivation.sub_models (the contract: derivation.submodel) and
wired by name in one table, WIRING (consumer.input <- producer.output), checked when deriving.
The code is emitted in named stages (kinematics -> rotor coefficients -> forces -> body
accelerations -> hub accelerations), evaluated in the order of their dependencies. Nothing is
derived on import: aircraft(), variant(), functions() and VARIANTS derive once, when first used.

Main-rotor coupling:
- The hub velocity and rates in hub axes come from the body state (derivation.blade_kinematics);
  the rotor expressions are used as derived, with the multiblade rates beta' = beta_dot / Omega.
- The flap equations need the hub's angular acceleration: the hub moments (springs and, with a
  hinge offset, the hinge shear, derivation.rotor) depend on the states only, not on the flap or
  hub accelerations, so the body accelerations are computed first from the
  states and then fed into the flap equations (no algebraic loop). d/dt = Omega d/dpsi, and
  beta_ddot = Omega^2 beta'' (the Omega_dot beta' term is of second order, as in derivation.rotor).
- The airframe receives the main-rotor force and the spring hub moments, and the drivetrain's
  torque reaction about the shaft (derivation.powerplant).
- Ground effect on the main rotor (Padfield Sec. 3.2.1, Eq. 3.218: the Cheeseman-Bennett factor
  of derivation.rotor on the thrust driving the uniform inflow) from the hub's height above the
  ground, h = -z_E(hub) - h_G. Below h = R/2 the factor's source formula is meaningless (it
  reaches 0 at h = R/4); R/h is held at 2 there (departure: a floor, stated). The default ground
  elevation is far below (no ground effect). The tail rotor is taken out of ground effect.

Static inflow variant (aircraft_rhs_static_inflow, layouts.AIRCRAFT_STATE_STATIC_INFLOW; the
solution and its residual also from aircraft_static_inflow, layouts.STATIC_INFLOW_OUTPUT):
- Solved: the main rotor's (lambda_0, lambda_1s, lambda_1c) make the three Pitt-Peters rows of
  the dynamic model vanish (inflow.inflow_rates_given, in ground effect as _inflow_rates),
  with C_T, C_L_aero, C_M_aero the rotor's own, which depend on the inflow; the tail rotor's
  lambda_0T makes its uniform momentum row vanish. So both variants trim to the same point. The
  residual is those rows, d lambda / d psi (dimensionless, the dynamic rows over Omega, Omega_T).
- The coefficients are exactly affine in the inflow (first-order strip theory; checked when
  deriving): C = C(0) + sum_i (dC/dlambda_i) lambda_i, the constant slopes as named stages, so a
  Newton step is small and its Jacobian exact (sympy derivatives of the residual).
- Padfield's Helisim solves the momentum inflow by Newton-Raphson (Sec. 3.2.1); here the fully
  coupled Newton on the three main-rotor unknowns (a 3x3 step by Cramer's rule) and a scalar one
  on the tail rotor's, a fixed number N = STATIC_INFLOW_ITERATIONS of steps (a derivation.emit.Loop:
  one step emitted and called N times; no branch, no test for convergence in the emitted code).
- Start: harmonics zero; uniform inflow the axial momentum root
  l_s = (mu_z + sign(C_0) sqrt(mu_z^2 + 2 |C_0|)) / 2, C_0 the thrust coefficient at zero
  induced inflow (mu_zT and C_TT for the tail rotor), or, where it is larger (in descent), the
  root mu_z + sign(C_0) sqrt(|C_0| / 2) of the first line of the vortex-ring fit
  (derivation.vortex_ring), which lies above the fit's inflow in the whole region (the fit's
  second line is below its first). Why the momentum start: with no wake skew (axial flight)
  the uniform row of momentum theory is, up to the factor 3 pi / 8, F(l) = C_0 - k l - 2 l W(l)
  with W = sqrt(mu^2 + (l - mu_z)^2) and k = -dC_T/dlambda_0 > 0. For C_0 > 0, l_s > max(0,
  mu_z) and 2 l_s (l_s - mu_z) = C_0, so 2 l_s W(l_s) + k l_s >= C_0: F(l_s) <= 0, the start is
  on or beyond the root. For l > max(0, mu_z), 2 l W + k l is increasing and convex (second
  derivative 2 (l - mu_z) / W + l mu^2 / W^3 > 0): Newton then decreases monotonically onto the
  root. C_0 < 0 is the mirror image (l, mu_z, C) -> -(l, mu_z, C). With the vortex-ring mass flow
  the start is still beyond the root (the fit's inflow is below both starts), but the row is not
  convex everywhere, and with a skewed wake the uniform row couples to lambda_1c: there the
  argument is not a proof and the convergence is checked. The harmonics are linear in themselves
  given lambda_0 and are found by the first step.
- N = 8: over the envelope of tests/test_aircraft_static_inflow.py (Bo105, Lynx, Puma; hover to
  mu = 0.4, 15 m/s climb, descent through the vortex-ring region up to 1.5 v_h, negative thrust,
  sideslip and yaw rate) 3 to 6 steps bring the residual below 1e-12 (largest after 6 steps
  6e-17, after 8 steps 4e-17); 8 leave a margin of two quadratically convergent steps. Where
  momentum theory's root becomes multiple (axial descent at about 2 v_h, or a fast climb at low
  collective, its mirror image) the iteration may not converge: the residual returned by
  aircraft_static_inflow shows it (heliflight.model.static_inflow raises).
- Departure from Padfield: his Level 1 static inflow is momentum-theory uniform inflow with a
  prescribed first-harmonic wake-skew gradient; here it is the steady Pitt-Peters solution (the
  same model as the dynamic variant), whose harmonics are also forced by the aerodynamic hub
  moments.

Variants (VARIANTS) are other right-hand sides emitted from the same stages: rotor speed held at
Omega_0, quasi-steady flapping, Padfield's reduction, and lead-lag.

Padfield's reduction (aircraft_rhs_padfield, the layout of the quasi-steady flap variant): the
model behind the 8-state derivatives of Padfield's Helisim tables (Ch. 4, App. 4B), as far as
they can be inferred from them (docs/validation.md, where each assumption's evidence is given):
- flapping quasi-steady with the hub's angular acceleration left out (Padfield's quasi-steady
  rotor, Sec. 3.2.1: the flap equations' acceleration terms dropped), as in the quasi-steady flap
  variant;
- the Pitt-Peters rows forced by the thrust alone (the aerodynamic hub moments C_L_aero,
  C_M_aero set to zero in the inflow equations only), with Coleman's wake-skew gain in the L
  matrix (derivation.inflow.COLEMAN_SKEW_GAIN: 1/2 in place of Pitt-Peters' 15 pi / 64). In
  steady state they give lambda_0 = C_T / (2 V_T), uniform momentum inflow, and the first
  harmonic of the wake skew lambda_1c = tan(chi / 2) lambda_0 in wind axes (Coleman, Feingold &
  Stempin 1945), with no moment-driven harmonics. Coleman's gradient is 0.68 of Pitt-Peters';
  it is inferred from the tables: with Pitt-Peters' the excess of M_th0 over Helisim's at 40, 80
  and 120 kt is 0.32, 0.32 and 0.31 of the wake skew's share of it (docs/validation.md);
- the rotor's in-plane force is the thrust tilted with the tip-path plane plus the profile-drag
  H force, C_H = -C_T beta_1c + delta s mu_x / 4, C_Y = -s_Omega C_T beta_1s - delta s mu_y / 4:
  the induced-drag and coning terms of strip theory (derivation.rotor) are left out;
- the rotor sees the body roll and pitch rates through the shaft tilt but not the yaw rate's
  component about the tilted hub x axis (p_h from (p, q, 0)): rigid-body kinematics, kept in the
  full model, give the hub a roll rate -r sin(gamma_s) in a yaw rate.
Eliminated quasi-statically in heliflight.linearize this is the 8-state model of the tables.

The lag variant, aircraft_rhs_lag (layout
AIRCRAFT_STATE_LAG = AIRCRAFT_STATE + LAG_STATE; Padfield Sec. 3.2.1's flap plus lag option):
- The multiblade lag equations zeta'' + C zeta' + K zeta = f (' = d/dpsi) are derivation.lag's,
  with zeta' = zeta_dot / Omega, the hub's yaw acceleration about the shaft r_bar_h_p (from the
  body accelerations in hub axes, like p_bar_h_p and q_bar_h_p) and Omega_p = Omega_dot / Omega^2.
  d/dt = Omega d/dpsi gives zeta_ddot = Omega^2 (zeta'' + Omega_p zeta') for each multiblade
  coordinate, used exactly here (unlike the flap, where the Omega_dot beta' term is dropped as of
  second order): it costs nothing and keeps the lag equation's second-order terms in Omega_p.
- Coupling through the drivetrain: the blades are bodies of their own, so the shaft keeps
  I_R - N_b I_beta and is driven through the lag restraints, (I_R - N_b I_beta) Omega_dot =
  Q_e - Q_zeta - g_T Q_T with Q_zeta = lag.lag_hub_torque, instead of receiving the aerodynamic
  torque Q_R (derivation.powerplant; the aircraft files' I_R = 1.15 N_b I_beta leaves
  0.15 N_b I_beta on the shaft). The aerodynamic torque reaches the shaft through the collective
  lag; in steady lag the two formulations agree (the steady-lag torque balance of
  tests/test_lag.py) but for the blades' inertial torques about the shaft that the base model
  leaves out and derivation.lag's second-order equation keeps: the hub's yaw acceleration (below)
  and the Coriolis torques of the flapping (flap rates; a tilted disc in hub roll and pitch).
  Omega_dot depends on the states only (Q_zeta on the lag states and rates), so there is no
  algebraic loop. The airframe still receives the
  reaction of Q_e - g_T Q_T, as in the base model. As in the base model the shaft's equation
  has no term in the hub's yaw acceleration, whereas the blades' lag equations have it
  (derivation.lag: the blades turn at Omega - s_Omega r_hub): in steady lag the sum of the
  shaft's and the blades' equations is I_R Omega_dot = Q_e - Q_R - g_T Q_T + N_b I_beta s_Omega
  dr_hub/dt, the base model's plus the blades' share of the hub's yaw acceleration, a
  difference that is stated, not removed.
- Departures: the lag changes no other load. The in-plane hub forces of cyclic lag (the whirl of
  the rotor's centre of mass, which needs the blade's first mass moment, not in the data) are left
  out, as is the hub's in-plane acceleration in the lag equation (derivation.lag); at the order
  kept the lag does not change the aerodynamic loads or the flap equations (derivation.lag). The
  cyclic lag is therefore forced by the flap, the body and the rotor speed but does not act back;
  the collective lag acts back through the shaft torque only. The outputs (aircraft_outputs,
  aircraft_loads) are the base model's.
"""

import functools
from dataclasses import dataclass, field

import sympy as sp

from derivation import sub_models as sm
from derivation.dag import xreplace
from derivation.layouts import (
    AIRCRAFT_OUTPUT,
    AIRCRAFT_STATE,
    CONTROL,
    INFLOW_STATE,
    LAG_STATE,
    PARAMETER,
    STATIC_INFLOW_OUTPUT,
)
from derivation.submodel import SubModel, WiringError, check_wiring, needed_stages, stage_order

_S = {v.symbol: v.sym for v in AIRCRAFT_STATE}
_P = {v.symbol: v.sym for v in PARAMETER}
Omega, R = _S["Omega"], _P["R"]
s_Omega = _P["s_Omega"]
C_T, C_H, C_Y, C_Q = sm.C_T, sm.C_H, sm.C_Y, sm.C_Q
L_h, M_h, C_QT = sm.L_h, sm.M_h, sm.C_QT
C_L_aero, C_M_aero = sm.C_L_aero, sm.C_M_aero
L_hb, M_hb, N_hb = sm.L_hb, sm.M_hb, sm.N_hb
Q_R, Q_T = sm.Q_R, sm.Q_T
_FLAP_RATE_STATES = sm.FLAP_RATE_STATES
LOAD_NAMES = sm.LOAD_NAMES

# --- The wiring table: one row per consuming sub-model, (name, its declaration, what it reads):
# {producer: "input input=output ..."} (an input reads the producer's output of the same name
# unless renamed). "demand" (the blade-pitch demands, function inputs) and "loads" (the
# sub-models' loads summed about the cg, LOAD_NAMES) are produced by the assembly; "outputs" is
# layouts.AIRCRAFT_OUTPUT. Checked when deriving (derivation.submodel.check_wiring); the stages
# are evaluated in the order of their dependencies (derivation.submodel.stage_order), the
# sub-models' order here only breaking ties.
_BODY = "u v w p q r"
WIRING = (
    ("rigid_body", sm.rigid_body, {"loads": "X Y Z L M N"}),
    ("atmosphere", sm.atmosphere, {"rigid_body": "z_E"}),
    ("wind", sm.wind, {"rigid_body": "Phi Theta Psi"}),
    (
        "main_rotor",
        sm.main_rotor,
        {
            "rigid_body": f"{_BODY} Phi Theta z_E p_dot q_dot r_dot",
            "atmosphere": "rho",
            "drivetrain": "Omega Q_shaft",
            "inflow": "lambda_0 lambda_1s lambda_1c",
            "fcs": "theta_0 theta_1s theta_1c",
            "wind": "u_wbH v_wbH w_wbH",
        },
    ),
    (
        "inflow",
        sm.inflow,
        {"main_rotor": "C_T C_L_aero C_M_aero mu_x mu_y mu_z R_over_h", "drivetrain": "Omega"},
    ),
    (
        "tail_rotor",
        sm.tail_rotor,
        {
            "rigid_body": _BODY,
            "atmosphere": "rho",
            "drivetrain": "Omega",
            "fcs": "theta_0T",
            "wind": "u_wbT v_wbT w_wbT",
        },
    ),
    (
        "fuselage",
        sm.fuselage,
        {
            "rigid_body": "u v w",
            "atmosphere": "rho",
            "drivetrain": "Omega",
            "inflow": "lambda_0",
            "main_rotor": "mu_x mu_y mu_z",
            "wind": "u_wbF v_wbF w_wbF",
        },
    ),
    (
        "empennage",
        sm.empennage,
        {
            "rigid_body": _BODY,
            "atmosphere": "rho",
            "drivetrain": "Omega",
            "inflow": "lambda_0",
            "main_rotor": "mu_x mu_y mu_z",
            "wind": "u_wbE v_wbE w_wbE",
        },
    ),
    ("ground_contact", sm.ground_contact, {"rigid_body": f"{_BODY} Phi Theta Psi z_E"}),
    (
        "drivetrain",
        sm.drivetrain,
        {"main_rotor": "Q_R", "tail_rotor": "Q_T", "rigid_body": "z_E"},
    ),
    (
        "fcs",
        sm.fcs,
        {"demand": "theta_0_d theta_1s_d theta_1c_d theta_0T_d", "rigid_body": "p q r Phi Theta"},
    ),
    (
        "outputs",
        None,
        {
            "atmosphere": "rho",
            "main_rotor": "mu_x mu_y mu_z C_T C_H C_Y C_Q T_mr Q_R",
            "tail_rotor": "T_tr Q_T beta_0T beta_1cT beta_1sT",
            "drivetrain": "P_req P_avail",
            "rigid_body": "n_z",
        },
    ),
)
SINKS = {"outputs": tuple(v.symbol for v in AIRCRAFT_OUTPUT)}


def _loads_sum(models) -> SubModel:
    """The assembly's producer "loads": every sub-model's loads summed about the cg, body axes."""
    from derivation import axes

    force = sum((f for m in models for f, _ in m.loads.values()), sp.zeros(3, 1))
    moment = sum((mo for m in models for _, mo in m.loads.values()), sp.zeros(3, 1))
    totals = (axes.X, axes.Y, axes.Z, axes.L, axes.M, axes.N)
    return SubModel(
        "loads",
        "forces and moments of every sub-model, summed about the cg in body axes",
        "Padfield Sec. 3.3",
        stages={"loads": tuple(zip(totals, [*force, *moment], strict=True))},
        outputs=dict(zip(LOAD_NAMES, totals, strict=True)),
    )


@dataclass(frozen=True)
class Assembly:
    """The wired aircraft: its sub-models, their stages merged by name (in evaluation order),
    the state-derivative rows by state symbol, the outputs' expressions and the loads."""

    models: dict
    stages: dict  # stage name -> entries, in evaluation order
    rows: dict  # state symbol -> d/dt
    outputs: dict  # AIRCRAFT_OUTPUT symbol -> expression
    loads: dict  # load name -> (force, moment), body axes about the cg


def assemble(table=WIRING, sinks=None) -> Assembly:
    """Build and check the sub-models of a wiring table (WiringError when it does not fit)."""
    sinks = SINKS if sinks is None else sinks
    models = {name: factory() for name, factory, _ in table if factory is not None}
    models["demand"] = sm.demand()
    models["loads"] = _loads_sum([m for m in models.values() if m.loads])
    rows = [(consumer, sources) for consumer, _, sources in table]
    connections = check_wiring(models, rows, PARAMETER, sinks)
    stages, state_rows, loads = {}, {}, {}
    for name, model in models.items():
        feed = {s: e for s, e in connections[name].items() if s != e}
        memo = {}  # derivation.dag.xreplace's, for this feed
        for stage, entries in model.stages.items():
            wired = tuple((s, xreplace(e, feed, memo)) for s, e in entries)
            stages[stage] = stages.get(stage, ()) + wired
        for state, row in model.states.items():
            if state in state_rows:
                raise WiringError(f"{name}: state {state} has a row in two sub-models")
            state_rows[state] = xreplace(row, feed, memo)
        for load, (force, moment) in model.loads.items():
            loads[load] = (xreplace(force, feed, memo), xreplace(moment, feed, memo))
    missing = [v.symbol for v in AIRCRAFT_STATE if v.sym not in state_rows]
    if missing:
        raise WiringError(f"state {missing[0]!r}: no sub-model has its row, expected one")
    # The loads as delivered, the sum with the wired expressions.
    models["loads"] = _loads_sum([SubModel(n, "", "", loads={n: l}) for n, l in loads.items()])
    stages["loads"] = models["loads"].stages["loads"]
    order = stage_order(stages)
    return Assembly(
        models=models,
        stages={name: stages[name] for name in order},
        rows=state_rows,
        outputs=connections.get("outputs", {}),
        loads=loads,
    )


@functools.cache
def aircraft() -> Assembly:
    """The assembled aircraft of WIRING, derived once."""
    return assemble()


def stage(name):
    """The entries of one named stage of the base model."""
    return aircraft().stages[name]


def load_sources() -> tuple:
    """The names of the loads, in the rows of aircraft_loads (sub-models in wiring order)."""
    return tuple(aircraft().loads)


def state_derivative():
    """The base model's state derivative, in the order of layouts.AIRCRAFT_STATE."""
    rows = aircraft().rows
    return sp.Matrix([rows[v.sym] for v in AIRCRAFT_STATE])


# --- Variants: sub-models switched by emitting a different right-hand side, not by branches.
@functools.cache
def _quasi_steady_flap_stages():
    """Padfield Sec. 3.2.1's quasi-steady flapping: K x = f with no flap rates and, in this
    variant, no hub angular acceleration (it would couple the flap solution to the body
    accelerations that depend on it)."""
    from derivation import rotor

    still = {x: 0 for x in (*rotor.FLAP_RATES, rotor.p_bar_h_p, rotor.q_bar_h_p)}
    k = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"K_{i}{j}", real=True))
    f = sp.Matrix(3, 1, lambda i, _: sp.Symbol(f"f_{i}", real=True))
    stiffness = sm.with_groups(rotor.flap_stiffness).xreplace(still)
    forcing = sm.with_groups(rotor.flap_forcing).xreplace(still)
    matrices = tuple((k[i, j], stiffness[i, j]) for i in range(3) for j in range(3))
    matrices += tuple((f[i], forcing[i]) for i in range(3))
    solution = tuple(zip(rotor.FLAP_STATES, rotor.cramer(k, f), strict=True))
    return {"quasi_steady_flap_matrix": matrices, "quasi_steady_flap": solution}


# --- Static inflow (Padfield Sec. 3.2.1): the steady state of the same inflow model, solved by a
# fixed number of Newton-Raphson steps, a loop around one emitted step (module docstring,
# "Static inflow variant").
STATIC_INFLOW_ITERATIONS = 8
_INFLOW = tuple(v.sym for v in INFLOW_STATE)  # lambda_0, lambda_1s, lambda_1c, lambda_0T


def _affine_in_inflow():
    """The coefficients that drive the inflow: {symbol: (expression, the unknowns it is affine
    in)}."""
    from derivation import inflow, rotor
    from derivation import tail_rotor as tr

    return {
        C_T: (sm.with_groups(rotor.C_T), inflow.INFLOW_STATES),
        C_L_aero: (sm.with_groups(inflow.C_L_aero), inflow.INFLOW_STATES),
        C_M_aero: (sm.with_groups(inflow.C_M_aero), inflow.INFLOW_STATES),
        tr.C_TT: (  # with its flapping, which depends on the inflow, written out
            tr.thrust_coefficient.xreplace(tr.flapping_given_matrix),
            (tr.lambda_0T,),
        ),
    }


def _affine_parts():
    """(stage entries of each coefficient at zero inflow and its constant slopes, {coefficient:
    its affine expression in the inflow symbols})."""
    stages, affine = [], {}
    for coefficient, (expr, unknowns) in _affine_in_inflow().items():
        at_zero = sp.Symbol(f"{coefficient.name}_at_0", real=True)
        stages.append((at_zero, expr.xreplace(dict.fromkeys(unknowns, 0))))
        value = at_zero
        for x in unknowns:
            slope = sp.diff(expr, x)
            assert all(sp.diff(slope, y) == 0 for y in unknowns), "not affine in the inflow"
            name = sp.Symbol(f"d{coefficient.name}_d{x.name}", real=True)
            stages.append((name, slope))
            value += name * x
        affine[coefficient] = value
    return tuple(stages), affine


def _static_inflow_residual(affine):
    """The steady inflow equations, d/dpsi of (lambda_0, lambda_1s, lambda_1c, lambda_0T) (the
    dynamic rows over Omega, Omega_T), with the coefficients affine in the inflow."""
    from derivation import inflow
    from derivation import tail_rotor as tr

    main = inflow.inflow_rates_given(C_T, C_L_aero, C_M_aero)
    tail = inflow.uniform_inflow_rate(tr.C_TT, tr.mu_sq_T, tr.mu_zT, tr.lambda_0T, 0)
    return sp.Matrix([*main, tail]).xreplace(affine)


def _momentum_start(thrust_at_zero, mu_z):
    """The larger (in the sense of C_0) of the axial momentum root (mu_z + sign(C_0)
    sqrt(mu_z^2 + 2 |C_0|)) / 2 (Padfield Sec. 3.2.1 with mu = 0 and the thrust held at C_0) and
    the root mu_z + sign(C_0) sqrt(|C_0| / 2) of the first line of the vortex-ring fit
    (derivation.vortex_ring), which lies above it in descent: on or beyond the root in axial
    flight (module docstring)."""
    sign = sp.sign(thrust_at_zero)
    momentum = (sign * mu_z + sp.sqrt(mu_z**2 + 2 * sp.Abs(thrust_at_zero))) / 2
    fit = sign * mu_z + sp.sqrt(sp.Abs(thrust_at_zero) / 2)
    return sign * sp.Max(momentum, fit)


@functools.cache
def _static_inflow_stages(iterations=STATIC_INFLOW_ITERATIONS):
    """({stage name: entries} solving the steady inflow, the residual at the solution): the
    inflow symbols of the dynamic model are carried by a loop of ``iterations`` Newton-Raphson
    passes (derivation.emit.Loop: one pass emitted, called in a loop)."""
    from derivation import inflow, rotor
    from derivation import tail_rotor as tr
    from derivation.emit import Loop

    coefficient_stages, affine = _affine_parts()
    residual = _static_inflow_residual(affine)
    main, tail = list(inflow.INFLOW_STATES), [tr.lambda_0T]
    jacobian_main = residual[:3, 0].jacobian(main)
    jacobian_tail = residual[3, 0].diff(tr.lambda_0T)
    assert all(residual[i].diff(x) == 0 for i in range(3) for x in tail)
    assert all(residual[3].diff(x) == 0 for x in main)

    at_zero = {c: sp.Symbol(f"{c.name}_at_0", real=True) for c in _affine_in_inflow()}
    r = sp.Matrix(4, 1, lambda i, _: sp.Symbol(f"r_{i}", real=True))
    j = sp.Matrix(3, 3, lambda i, m: sp.Symbol(f"J_{i}{m}", real=True))
    j_tail = sp.Symbol("J_33", real=True)
    steps = rotor.cramer(j, r[:3, 0])  # Newton-Raphson: J step = r
    newton = Loop(
        "static_inflow",
        iterations,
        carried=(
            (_INFLOW[0], _momentum_start(at_zero[C_T], rotor.mu_z)),
            (_INFLOW[1], sp.S.Zero),
            (_INFLOW[2], sp.S.Zero),
            (_INFLOW[3], _momentum_start(at_zero[tr.C_TT], tr.mu_zT)),
        ),
        body=(
            tuple(zip(r, residual, strict=True))
            + tuple(zip(j, jacobian_main, strict=True))
            + ((j_tail, jacobian_tail),)
        ),
        update={
            **{_INFLOW[i]: _INFLOW[i] - steps[i] for i in range(3)},
            _INFLOW[3]: _INFLOW[3] - r[3] / j_tail,
        },
    )
    stages = {"static_inflow_coefficients": coefficient_stages, "static_inflow": newton}
    return stages, residual


# --- The lag variant (the module docstring; derivation.lag, Padfield Sec. 3.2.1 flap plus lag).
_L = {v.symbol: v.sym for v in LAG_STATE}
_LAG_RATE_STATES = tuple(_L[n] for n in ("zeta_0_dot", "zeta_1c_dot", "zeta_1s_dot"))
Omega_dot = sp.Symbol("Omega_dot", real=True)  # d Omega / dt [rad/s^2], a named stage


@functools.cache
def _lag_stages():
    """zeta' = zeta_dot / Omega (d/dt = Omega d/dpsi) and the torque the lag restraints
    transmit; the hub's accelerations with its yaw acceleration about the shaft over Omega^2 (as
    p_bar_h_p, q_bar_h_p) and the rotor speed's rate from the states through the lag restraints
    (derivation.powerplant)."""
    from derivation import blade_kinematics as bk
    from derivation import lag, powerplant

    hub_angular_acceleration = bk.hub_R_body * sp.Matrix([bk.p_dot, bk.q_dot, bk.r_dot])
    return {
        "lag_kinematics": (
            *zip(lag.LAG_RATES, (x / Omega for x in _LAG_RATE_STATES), strict=True),
            (powerplant.Q_zeta, lag.lag_hub_torque),
        ),
        "hub_accelerations": (
            *stage("hub_accelerations"),
            (lag.r_bar_h_p, hub_angular_acceleration[2] / Omega**2),
            (Omega_dot, powerplant.shaft_acceleration_with_lag),
            (lag.Omega_p, Omega_dot / Omega**2),
        ),
    }


@functools.cache
def _lag_rows():
    """State-derivative rows of the lag variant, by state symbol: the lag states and rates and
    the rotor speed's rate."""
    from derivation import lag

    zeta, zeta_p = sp.Matrix(lag.LAG_STATES), sp.Matrix(lag.LAG_RATES)
    zeta_pp = lag.lag_forcing - lag.lag_damping * zeta_p - lag.lag_stiffness * zeta
    zeta_pp = sm.with_groups(zeta_pp).xreplace(lag.GROUPS)
    # d/dt (Omega zeta') = Omega^2 zeta'' + Omega_dot zeta', per multiblade coordinate.
    zeta_ddot = Omega**2 * (zeta_pp + lag.Omega_p * zeta_p)
    return {
        **dict(zip(lag.LAG_STATES, _LAG_RATE_STATES, strict=True)),
        **dict(zip(_LAG_RATE_STATES, zeta_ddot, strict=True)),
        Omega: Omega_dot,
    }


@dataclass(frozen=True)
class Variant:
    """One emitted right-hand side: its state layout (a name in derivation.layouts), a summary,
    substitutions applied to every stage and row, named stages that it adds or that replace the
    base model's of the same name (evaluated in the order of their dependencies) and
    state-derivative rows that replace or extend the base model's, by state symbol. Stages that
    its state derivative does not need are left out (e.g. the hub's angular accelerations of a
    quasi-steady flap)."""

    layout: str
    summary: str
    substitutions: dict = field(default_factory=dict)
    stages: dict = field(default_factory=dict)
    rows: dict = field(default_factory=dict)


@functools.cache
def _variants():
    """VARIANTS, built when first used (their stages are derived)."""
    from derivation import blade_element, inflow, powerplant, quaternion, rotor, wind
    from derivation import blade_kinematics as bk

    return {
        "aircraft_rhs": Variant("AIRCRAFT_STATE", "dynamic flap, governed rotor speed"),
        "aircraft_rhs_fixed_speed": Variant(
            "AIRCRAFT_STATE_FIXED_SPEED",
            "dynamic flap, rotor speed held at Omega_0 (the transmission supplies the rotors' "
            "torque)",
            substitutions={Omega: _P["Omega_0"], powerplant.Q_e: Q_R + powerplant.g_T * Q_T},
        ),
        "aircraft_rhs_quasi_steady_flap": Variant(
            "AIRCRAFT_STATE_QUASI_STEADY_FLAP",
            "quasi-steady flap, governed rotor speed",
            substitutions=dict.fromkeys(_FLAP_RATE_STATES, 0),
            stages=_quasi_steady_flap_stages(),
        ),
        "aircraft_rhs_padfield": Variant(
            "AIRCRAFT_STATE_QUASI_STEADY_FLAP",
            "Padfield's 8-state reduction: quasi-steady flap without the hub's angular "
            "acceleration, inflow forced by the thrust alone (uniform momentum inflow and the "
            "wake-skew harmonic, Coleman's gradient), governed rotor speed",
            substitutions={
                **dict.fromkeys(_FLAP_RATE_STATES, 0),
                C_L_aero: 0,
                C_M_aero: 0,
                # The rotor sees the body roll and pitch rates, not the yaw rate's component
                # about the tilted hub x axis (Helisim's L_r, N_r; docs/validation.md).
                rotor.p_bar_h: (bk.hub_R_body * sp.Matrix([_S["p"], _S["q"], 0]))[0] / Omega,
                # and its spring hub moments act in body axes, without the shaft tilt's yaw
                # component of the rolling moment (Helisim's N_v in hover, N_p).
                L_hb: L_h,
                M_hb: M_h,
                N_hb: 0,
                C_H: sm.with_groups(
                    -C_T * rotor.FLAP_STATES[1] + rotor.delta * rotor.s * rotor.mu_x / 4
                ),
                C_Y: sm.with_groups(
                    -s_Omega * C_T * rotor.FLAP_STATES[2] - rotor.delta * rotor.s * rotor.mu_y / 4
                ),
            },
            stages=_quasi_steady_flap_stages(),
            # Coleman's wake-skew gradient, lambda_1c = tan(chi / 2) lambda_0 in steady state.
            rows=sm.inflow_rows(inflow.COLEMAN_SKEW_GAIN),
        ),
        "aircraft_rhs_lag": Variant(
            "AIRCRAFT_STATE_LAG",
            "dynamic flap and lag, governed rotor speed (the shaft driven through the lag "
            "restraints)",
            stages=_lag_stages(),
            rows=_lag_rows(),
        ),
        "aircraft_rhs_static_inflow": Variant(
            "AIRCRAFT_STATE_STATIC_INFLOW",
            "dynamic flap, static inflow (steady Pitt-Peters and tail-rotor momentum inflow, "
            f"{STATIC_INFLOW_ITERATIONS} Newton-Raphson steps), governed rotor speed",
            stages=_static_inflow_stages()[0],
        ),
        "aircraft_rhs_blade_element": Variant(
            "AIRCRAFT_STATE_BLADE_ELEMENT",
            "Level 2 blade-element rotor: individual blades flapping about their hinges, section "
            "loads from the aerofoil table with root cut-out and tip loss, integrated over Gauss "
            "span stations and summed over the blades at their azimuths "
            "(derivation.blade_element), governed rotor speed",
            substitutions=blade_element.variant_parts()[2],
            stages=blade_element.variant_parts()[0],
            rows=blade_element.variant_parts()[1],
        ),
        # Its Level 1 limit (issue 14's check against Level 1's trim): small-angle section
        # forces (phi = U_P / U_T, U = U_T, linear lift, constant profile drag) and small flap
        # angles; still individual blades, numerically integrated, with their exact kinematics.
        "aircraft_rhs_blade_element_small_angle": Variant(
            "AIRCRAFT_STATE_BLADE_ELEMENT",
            "Level 1 limit of the blade-element rotor: small-angle sections and flap angles "
            "(derivation.blade_element.blade_loop(aerodynamics='small_angle')), governed rotor "
            "speed",
            substitutions=blade_element.variant_parts(True)[2],
            stages=blade_element.variant_parts(True)[0],
            rows=blade_element.variant_parts(True)[1],
        ),
        # The full model with the attitude as a quaternion (derivation.quaternion): gravity, the
        # position rates and the hub height from its direction cosines; no Euler angle inside.
        "aircraft_rhs_quaternion": Variant(
            "AIRCRAFT_STATE_QUATERNION",
            "dynamic flap, governed rotor speed, attitude as a quaternion (Stevens et al. "
            "Sec. 1.8)",
            substitutions=quaternion.euler_free(_entry(rotor.R_over_h)),
            stages={
                "wind": wind.stage(quaternion.body_R_earth),
                "contact_attitude": quaternion.contact_attitude(),
                "fcs_attitude": quaternion.fcs_attitude(),
            },
            rows=quaternion.rows(),
        ),
    }


def _entry(symbol):
    """The expression of a stage entry of the base model."""
    return next(e for entries in aircraft().stages.values() for s, e in entries if s == symbol)


def __getattr__(name):
    """VARIANTS is derived when first read (PEP 562): importing this module derives nothing."""
    if name == "VARIANTS":
        return _variants()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _substituted(entries, substitutions, memo=None):
    """A stage's entries (or a derivation.emit.Loop, kept a loop) with the substitutions made
    (``memo``: derivation.dag.xreplace's, shared by calls with the same substitutions)."""
    if not substitutions:
        return entries
    if hasattr(entries, "xreplace"):
        return entries.xreplace(substitutions)
    memo = {} if memo is None else memo
    return tuple((s, xreplace(e, substitutions, memo)) for s, e in entries)


def _split_substitutions(spec, merged) -> tuple:
    """(alias stages, overridden entries, the substitutions left) of a variant, so that the
    stages it shares with the base model stay the base model's entries (and their code the base
    model's stage kernels, derivation.emit.shared_kernels) instead of substituted copies:
    - a symbol that no stage defines and that is no input (a dropped state: the rotor speed
      held at Omega_0, the engine torque, the quasi-steady flap's rates at 0; not a demand or a
      parameter, which the shared kernels would still read from their arrays) is set by an
      alias stage ``variant_<symbol>`` of one entry, evaluated before the stages that read it
      (a constant one written inline: derivation.emit.shared_kernels);
    - a symbol that a stage entry defines (outside a loop) has that entry's expression replaced
      (Padfield's reduction: C_H, C_Y, the hub moments, p_bar_h), where every later use reads it;
    - anything else (an input, a symbol of a loop, or an override
      that its stage could not evaluate where the entry stands) is substituted into every stage
      and row, as before.
    Equal to substituting everywhere: every key is a symbol and no value contains one (checked;
    otherwise everything is substituted, as for the quaternion's expression keys), and an
    override reads nothing defined at or after its entry in its stage."""
    from derivation import layouts
    from derivation.emit import Loop

    keys = set(spec.substitutions)
    values = [sp.sympify(value) for value in spec.substitutions.values()]
    if any(v.free_symbols & keys for v in values) or not all(k.is_Symbol for k in keys):
        # Substituting is simultaneous: a value holding a key (or an expression key inside a
        # value) is not substituted again, an alias or an override would be.
        return {}, {}, dict(spec.substitutions)
    held = {v.sym for v in (*getattr(layouts, spec.layout), *CONTROL, *PARAMETER)}
    place = {}  # symbol -> (stage, position) of its defining entry in a plain stage
    defined = set()
    for name, entries in merged.items():
        for k, (symbol, _) in enumerate(entries):
            defined.add(symbol)
            if not isinstance(entries, Loop):
                place[symbol] = (name, k)
    aliases, overrides, left = {}, {}, {}
    for key, value in spec.substitutions.items():
        value = sp.sympify(value)
        if key not in defined and key not in held:
            aliases[f"variant_{key.name}"] = ((key, value),)
        elif key in place:
            name, k = place[key]
            later = {s for s, _ in merged[name][k:]}
            if value.free_symbols & later:
                left[key] = value
            else:
                overrides[key] = value
        else:
            left[key] = value
    return aliases, overrides, left


def _variant_parts(spec) -> tuple:
    """(stages in the order of their dependencies, substitutions left for the rows): the base
    stages with the variant's added (first among equals) or replacing theirs, its substituted
    symbols as alias stages or overridden entries where that equals substituting them
    (_split_substitutions), the rest substituted."""
    base = aircraft().stages
    merged = {**spec.stages, **{n: e for n, e in base.items() if n not in spec.stages}}
    aliases, overrides, left = _split_substitutions(spec, merged)
    merged = {**aliases, **{n: _overridden(e, overrides) for n, e in merged.items()}}
    memo = {}
    merged = {name: _substituted(entries, left, memo) for name, entries in merged.items()}
    return {name: merged[name] for name in stage_order(merged)}, left


@functools.cache
def _variant_parts_named(name) -> tuple:
    """_variant_parts of the variant of that name, derived once."""
    return _variant_parts(_variants()[name])


def _overridden(entries, overrides):
    """A stage's entries with the overridden symbols' expressions replaced (a Loop unchanged)."""
    if hasattr(entries, "xreplace"):
        return entries
    return tuple((s, overrides.get(s, e)) for s, e in entries)


@functools.cache
def variant(name):
    """(state layout, stages, state derivative) of one variant: the rows of the variant's
    layout of the full state derivative, with its own stages (their outputs may be symbols that
    are states of the full model, e.g. the static inflow); only the stages it needs."""
    from derivation import layouts

    spec = _variants()[name]
    layout = getattr(layouts, spec.layout)
    rows = {**aircraft().rows, **spec.rows}
    stages, left = _variant_parts_named(name)
    memo = {}
    x_dot = sp.Matrix([xreplace(rows[v.sym], left, memo) for v in layout])
    kept = needed_stages(stages, tuple(stages), list(x_dot))
    return layout, tuple(stages[n] for n in kept), x_dot


def stages_for(exprs, variant_name="aircraft_rhs") -> tuple:
    """The stages (entries, in evaluation order) that expressions need in one variant."""
    stages = _variant_parts_named(variant_name)[0]
    return tuple(stages[n] for n in needed_stages(stages, tuple(stages), list(exprs)))


def outputs():
    """The derived outputs, in the order of layouts.AIRCRAFT_OUTPUT."""
    values = aircraft().outputs
    return sp.Matrix([values[v.symbol] for v in AIRCRAFT_OUTPUT])


def sub_model_loads():
    """Forces and moments of each sub-model's loads about the cg in body axes, (X, Y, Z, L, M,
    N) per row, in the order of load_sources()."""
    return sp.Matrix([[*force, *moment] for force, moment in aircraft().loads.values()])


def tables() -> dict:
    """Tables the runtime reads from generated/layouts.py: {name: tuple of str}."""
    return {
        "SUB_MODELS": tuple(name for name, factory, _ in WIRING if factory is not None),
        "LOAD_SOURCES": load_sources(),
        "LOAD_NAMES": LOAD_NAMES,
    }


def wiring_markdown() -> str:
    """The wiring table rendered for docs/design.md (tests/test_wiring.py checks it is current)."""
    from derivation.submodel import wiring_markdown as render

    return render([(consumer, sources) for consumer, _, sources in WIRING])


def _params_of(name, params):
    """The params argument of a variant: the blade-element rotors' carry their section data and
    span stations after PARAMETER (derivation.blade_element.parameters_with_table)."""
    from derivation import blade_element
    from derivation.emit import Arg

    if name.startswith("aircraft_rhs_blade_element"):
        return blade_element.parameters_with_table(Arg)
    return params


def functions():
    """What generated/aircraft.py contains."""
    from derivation import axes, rotor
    from derivation.emit import Arg, Function, Out
    from derivation.jacobian import staged_jacobian

    x = Arg.array("state", AIRCRAFT_STATE, "aircraft state (layouts.AIRCRAFT_STATE)")
    u = Arg.array("demand", CONTROL, "blade-pitch demands (layouts.CONTROL)")
    params = Arg.array("params", PARAMETER, "parameter vector (layouts.PARAMETER)")
    right_hand_sides = []
    for name, spec in _variants().items():
        layout_name, summary = spec.layout, spec.summary
        layout, stages, x_dot = variant(name)
        right_hand_sides.append(
            Function(
                name,
                f"State derivative of the whole Level 1 aircraft: {summary}.",
                "Padfield Sec. 3.3 (assembled from Secs. 3.2.1-3.2.5 and 3A)",
                (
                    Arg.array("state", layout, f"aircraft state (layouts.{layout_name})"),
                    u,
                    _params_of(name, params),
                ),
                (
                    Out(
                        "x_dot",
                        x_dot,
                        f"d x / dt, layouts.{layout_name}",
                        labels=tuple(v.symbol + "_dot" for v in layout),
                    ),
                ),
                stages=stages,
            )
        )
    layout, stages, x_dot = variant("aircraft_rhs")
    variables = [v.sym for v in (*layout, *CONTROL)]
    jacobian_stages, jacobian = staged_jacobian(stages, list(x_dot), variables)
    n = len(layout)
    right_hand_sides.append(
        Function(
            "aircraft_jacobian",
            "State derivative of the whole aircraft and its exact Jacobians A = df/dx, B = df/du.",
            "Padfield Sec. 4.3 (linearisation) of the Sec. 3.3 model; derivation.jacobian",
            (x, u, params),
            (
                Out("x_dot", x_dot, "d x / dt, layouts.AIRCRAFT_STATE"),
                Out("A", jacobian[:, :n], "d x_dot / d x"),
                Out("B", jacobian[:, n:], "d x_dot / d demand"),
            ),
            stages=jacobian_stages,
        )
    )
    static = "aircraft_rhs_static_inflow"
    static_layout, _, _ = variant(static)
    static_out = sp.Matrix([*_INFLOW, *_static_inflow_stages()[1]])
    right_hand_sides.append(
        Function(
            "aircraft_static_inflow",
            "Static inflow of the aircraft_rhs_static_inflow variant and the residual of its "
            f"steady equations after the {STATIC_INFLOW_ITERATIONS} Newton-Raphson steps.",
            "Padfield Sec. 3.2.1 (Newton-Raphson on the inflow); Pitt & Peters (1981) in steady "
            "state; derivation.aircraft (module docstring, static inflow variant)",
            (
                Arg.array(
                    "state", static_layout, "aircraft state (layouts.AIRCRAFT_STATE_STATIC_INFLOW)"
                ),
                u,
                params,
            ),
            (
                Out(
                    "out",
                    static_out,
                    "layouts.STATIC_INFLOW_OUTPUT: the inflow (lambda_0, lambda_1s, lambda_1c, "
                    "lambda_0T) and the residual d/dpsi of each there (0 when converged)",
                    labels=tuple(v.symbol for v in STATIC_INFLOW_OUTPUT),
                ),
            ),
            stages=stages_for(static_out, static),
        )
    )
    # The variant's own stages up to its flap solution.
    quasi = "aircraft_rhs_quasi_steady_flap"
    quasi_layout, _, _ = variant(quasi)
    right_hand_sides.append(
        Function(
            "aircraft_quasi_steady_flap",
            "Quasi-steady flapping of the aircraft_rhs_quasi_steady_flap variant.",
            "Padfield Sec. 3.2.1 (quasi-steady flap); derivation.aircraft",
            (
                Arg.array(
                    "state",
                    quasi_layout,
                    "aircraft state (layouts.AIRCRAFT_STATE_QUASI_STEADY_FLAP)",
                ),
                u,
                params,
            ),
            (
                Out(
                    "out",
                    sp.Matrix(rotor.FLAP_STATES),
                    "(beta_0, beta_1c, beta_1s) [rad], hub axes",
                    labels=tuple(s.name for s in rotor.FLAP_STATES),
                ),
            ),
            stages=stages_for(rotor.FLAP_STATES, quasi),
        )
    )
    total = sp.Matrix([axes.X, axes.Y, axes.Z, axes.L, axes.M, axes.N])
    # The outputs and the loads evaluate the same stages (shared kernels).
    load_stages = stages_for([*outputs(), *sub_model_loads(), *total])
    return (
        *right_hand_sides,
        Function(
            "aircraft_outputs",
            "Derived outputs of the whole Level 1 aircraft.",
            "Padfield Sec. 3.3",
            (x, u, params),
            (
                Out(
                    "out",
                    outputs(),
                    "layouts.AIRCRAFT_OUTPUT",
                    labels=tuple(v.symbol for v in AIRCRAFT_OUTPUT),
                ),
            ),
            stages=load_stages,
        ),
        Function(
            "aircraft_loads",
            "Forces and moments of each sub-model about the cg, body axes.",
            "Padfield Sec. 3.3",
            (x, u, params),
            (
                Out(
                    "loads",
                    sub_model_loads(),
                    "rows: " + ", ".join(load_sources()) + "; columns X, Y, Z [N], L, M, N [N m]",
                ),
                Out("total", total, "summed (X, Y, Z, L, M, N)"),
            ),
            stages=load_stages,
        ),
    )


if __name__ == "__main__":  # python -m derivation.aircraft: the wiring table for docs/design.md
    print(wiring_markdown(), end="")
