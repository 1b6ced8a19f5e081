"""Padfield Sec. 3.2.1: rotor inflow. The aerodynamic hub moments of the lift and the three-state
dynamic inflow of Pitt and Peters (Padfield's formulation) in hub axes; its quasi-steady solution
is the first-harmonic (static) inflow of the quasi-steady rotor.

Derivation (on top of derivation.rotor; nothing of the rotor is retyped):
1. Aerodynamic hub moments of the lift: the element at e e_r + r_b x_b carries the lift l z_b;
   its moment about the hub centre is l (e e_r x z_b + r_b x_b x z_b) = (e cos beta + r_b) l
   (x_b x z_b), to first order (e + r_b) l (x_b x z_b), the cross product taken in the
   right-handed hub axes (so it is the physical moment for both senses of rotation). With
   rotor.lift (first order) integrated over the blade from its hinge and averaged over azimuth,
   over rho (Omega R)^2 pi R^3: C_L_aero about hub x (positive starboard side down), C_M_aero
   about hub y (positive nose up), the axes of rotor.hub_moment.
2. The Pitt-Peters model, as published (Pitt & Peters 1981; Peters & HaQuang 1988; Padfield
   Sec. 3.2.1), for an anticlockwise rotor in wind axes (azimuth from downwind):
   M lambda' + V Ltilde^-1 lambda = (C_T, C_L, C_M), lambda = (lambda_0, lambda_1s, lambda_1c),
   ' = d/dpsi. M (apparent mass of an impermeable disc) and Ltilde(chi) (wake-skew gains from the
   actuator-disc potential flow) are typed in: they do not follow from the blade kinematics.
   V = diag(V_T, V, V) holds the mass-flow parameters: V_T = sqrt(mu^2 + lambda^2) for the uniform
   row (so that its steady state is momentum theory) and Peters-HaQuang's
   V = (mu^2 + lambda (lambda + lambda_0)) / V_T for the harmonics; lambda = lambda_0 - mu_z is
   the total flow down through the disc and tan(chi) = mu / lambda the wake skew.
3. A clockwise rotor is the mirror image of an anticlockwise one: in its own azimuth the same
   equations hold with the roll forcing s_Omega C_L (C_L stays the hub-axis moment).
4. Hub axes: the wind azimuth is psi + s_Omega psi_w (derived from hubwind_R_hub), which rotates
   the harmonic coefficients of the inflow and of the forcing alike; the hub-axis gain is the
   wind-axis one rotated, with tan(chi/2) cos psi_w = mu_x / (V_T + lambda) and
   tan(chi/2) sin psi_w = mu_y / (V_T + lambda): rational in mu_x, mu_y, so smooth through hover
   (the hub-axis form also has no term in the rate of turn of the wind, psi_w').
5. Ground effect multiplies the thrust forcing by rotor.ground_effect: the uniform row in steady
   state is then exactly rotor.inflow_residual = 0 when the wake-skew coupling vanishes (axial
   flight, or no aerodynamic pitching moment about the wind axes).
6. Beyond the model's range, documented continuations: in the windmill-brake region (lambda < 0)
   the wake skew and V use |lambda| (chi <= 90 deg, V >= V_T, the harmonics stay damped; for
   lambda >= 0 this is Peters-HaQuang exactly). Where the flow through and along the disc both
   vanish (V_T = 0) the skew is undefined and the derivative of V_T is 0/0: V_T^2 and the
   ground-effect denominator carry a floor of 1e-24, below float64 resolution for V_T > 1e-4.
7. The vortex-ring and turbulent-wake states (derivation.vortex_ring): the uniform row's
   mass-flow parameter V_T is replaced by V_0, which is V_T outside the region (climb, hover,
   forward flight with mu >= 0.75 mu_z, windmill brake beyond about 2.1 v_h) and follows
   Young's empirical fit of measured induced velocity in axial descent inside it, with C1 blends;
   there the |lambda| of V_T and of the wake skew is smoothed through lambda = 0. Departure from
   Pitt-Peters (momentum theory in steady state): the empirical fit replaces momentum theory
   where momentum theory has no physical solution. The harmonics keep Peters-HaQuang's V.
"""

import functools

import sympy as sp

from derivation import blade_kinematics as bk
from derivation import rotor, vortex_ring
from derivation.layouts import ROTOR_INPUT, Var

mu_x, mu_y, mu_z = rotor.mu_x, rotor.mu_y, rotor.mu_z
lambda_0, lambda_1s, lambda_1c = rotor.lambda_0, rotor.lambda_1s, rotor.lambda_1c
s_Omega, Omega, R_over_h = rotor.s_Omega, rotor.Omega, rotor.R_over_h
INFLOW_STATES = (lambda_0, lambda_1s, lambda_1c)

# --- Step 1: aerodynamic hub moments of the lift (Padfield Sec. 3.2.1), first order.
_lift_moment_axis = (bk.x_b.cross(bk.z_b)).applyfunc(sp.trigsimp)
assert _lift_moment_axis == bk.e_r.cross(bk.e_n), "x_b x z_b = e_r x e_n at any flap angle"
for _s in (1, -1):  # the axis of positive flap, -s_Omega e_t, as for rotor.hub_moment
    assert (_lift_moment_axis + s_Omega * bk.e_t).subs(s_Omega, _s) == sp.zeros(3, 1)
_axis = [rotor._trig_to_symbols(a) for a in _lift_moment_axis]
_moment_density = [rotor.truncate(rotor.x_bar * rotor.lift * a, 1) for a in _axis[:2]]
C_L_aero, C_M_aero = (
    rotor.at_unit_order(rotor.a_0 * rotor.s / 2 * rotor.blade_integral(m)) for m in _moment_density
)

# --- Step 2: Pitt-Peters in wind axes, anticlockwise rotor, as published.
chi, tan_half_chi = sp.symbols("chi X", real=True)  # wake skew angle; X = tan(chi / 2)
V_T_sym, V_sym = sp.symbols("V_T V", positive=True)  # mass-flow parameters
PP_APPARENT_MASS = sp.diag(8 / (3 * sp.pi), -16 / (45 * sp.pi), -16 / (45 * sp.pi))
# Wake-skew gains k of Ltilde's (0, 1c) entries k tan(chi / 2). Pitt-Peters' 15 pi / 64; with
# the thrust as the only forcing the steady state is lambda_1c = 2 k tan(chi / 2) lambda_0 (wind
# axes), so k = 1/2 gives Coleman's lambda_1c = tan(chi / 2) lambda_0 (Coleman, Feingold &
# Stempin 1945), the wake-skew gradient of Padfield's reduction (derivation.aircraft).
PITT_PETERS_SKEW_GAIN = 15 * sp.pi / 64
COLEMAN_SKEW_GAIN = sp.Rational(1, 2)


def _gain_chi(k):
    """Ltilde(chi) with wake-skew gain k; the gain matrix L = Ltilde diag(V_T, V, V)^-1."""
    return sp.Matrix(
        [
            [sp.Rational(1, 2), 0, k * sp.tan(chi / 2)],
            [0, -4 / (1 + sp.cos(chi)), 0],
            [k * sp.tan(chi / 2), 0, -4 * sp.cos(chi) / (1 + sp.cos(chi))],
        ]
    )


def _in_X(gain_chi):
    """The same gains in X = tan(chi/2), using cos(chi) = (1 - X^2) / (1 + X^2)."""
    return gain_chi.subs(
        {sp.tan(chi / 2): tan_half_chi, sp.cos(chi): (1 - tan_half_chi**2) / (1 + tan_half_chi**2)}
    ).applyfunc(sp.factor)


PP_GAIN_CHI = _gain_chi(PITT_PETERS_SKEW_GAIN)
MASS_FLOW = sp.diag(V_T_sym, V_sym, V_sym)
PP_GAIN = PP_GAIN_CHI * MASS_FLOW.inv()
_gain_X = _in_X(PP_GAIN_CHI)

# --- Step 3: mirror image. The rotor's own-azimuth forcing is (C_T, s_Omega C_L, C_M); scaling the
# roll row by s_Omega makes it (C_T, C_L, C_M) with C_L, C_M the hub-axis moments.
_roll_row = sp.diag(1, s_Omega, 1)
APPARENT_MASS = (_roll_row * PP_APPARENT_MASS).applyfunc(rotor.reduce_sign)

# --- Step 4: wind axes -> hub axes.
psi_w = bk.psi_w.sym
_c_w, _s_w = sp.symbols("c_w s_w", real=True)  # cos psi_w, sin psi_w
_wind_azimuth = bk.psi_ + s_Omega * psi_w
for _s in (1, -1):  # the blade direction seen in hub-wind axes is e_r at the wind azimuth
    _seen = (bk.hubwind_R_hub * bk.e_r - bk.e_r.subs(bk.psi_, _wind_azimuth)).subs(s_Omega, _s)
    assert _seen.applyfunc(lambda x: sp.simplify(sp.expand_trig(x))) == sp.zeros(3, 1)
# a_s sin(psi_wind) + a_c cos(psi_wind) = b_s sin(psi) + b_c cos(psi): b = T a.
_a_s, _a_c = sp.symbols("a_s a_c", real=True)
_harmonic = sp.expand(
    sp.expand_trig(_a_s * sp.sin(_wind_azimuth) + _a_c * sp.cos(_wind_azimuth))
).subs({sp.cos(psi_w): _c_w, sp.sin(psi_w): _s_w})
_harmonic = sp.expand(
    _harmonic.subs({sp.sin(s_Omega * psi_w): s_Omega * _s_w, sp.cos(s_Omega * psi_w): _c_w})
)
_b = [_harmonic.coeff(f) for f in (sp.sin(bk.psi_), sp.cos(bk.psi_))]
HUB_R_WIND_HARMONICS = sp.Matrix([[sp.diff(b, a) for a in (_a_s, _a_c)] for b in _b])
_P = sp.diag(1, HUB_R_WIND_HARMONICS)  # (lambda_0, lambda_1s, lambda_1c): hub = P wind
assert (_P * PP_APPARENT_MASS * _P.T).subs(_c_w**2, 1 - _s_w**2).applyfunc(
    lambda x: rotor.reduce_sign(sp.expand(x))
) == PP_APPARENT_MASS, "the apparent mass is the same in any azimuth frame"

# Wind-axis tan(chi/2) cos psi_w and tan(chi/2) sin psi_w, and cos chi, from the hub velocity.
lam = lambda_0 - mu_z  # total flow down through the disc, over Omega R
mu_sq = rotor.mu_sq
# Where the flow through and along the disc both vanish, the skew is undefined and d V_T / d lambda
# is 0/0 (numba raises ZeroDivisionError): V_T^2 and the ground-effect denominator carry a floor,
# below float64 resolution wherever V_T > 1e-4 and lambda_0^2 + mu^2 > 1e-8.
FLOOR_SQ = sp.Rational(1, 10**24)
# The uniform row's mass flow V_0 (derivation.vortex_ring: momentum theory's V_T outside the
# vortex-ring region, Young's fit of measured inflow inside), and the momentum mass flow V_T and
# |lambda| of the wake skew, smoothed through lambda = 0 inside the region (item 7).
V_0, V_T, _abs_lam = vortex_ring.mass_flow(lambda_0, mu_z, mu_sq, FLOOR_SQ)
ground_effect = rotor.ground_effect.xreplace({lambda_0**2 + mu_sq: lambda_0**2 + mu_sq + FLOOR_SQ})
assert ground_effect != rotor.ground_effect
X_x, X_y = sp.symbols("X_x X_y", real=True)
WAKE_SKEW = {X_x: mu_x / (V_T + _abs_lam), X_y: mu_y / (V_T + _abs_lam)}
cos_chi = _abs_lam / V_T
V = V_T + lambda_0 * cos_chi  # = (mu^2 + lambda (lambda + lambda_0)) / V_T for lambda >= 0
_skew_parameters = {V_T_sym: V_0, V_sym: V}


def _in_hub_axes(wind_matrix):
    """P A P^T of a wind-axis matrix A in X, with cos psi_w = X_x / X, sin psi_w = X_y / X: a
    rational function of X_x and X_y (checked: only even powers of X remain)."""
    X = tan_half_chi
    rotated = (_P * wind_matrix * _P.T).subs({_c_w: X_x / X, _s_w: X_y / X})
    rotated = rotated.applyfunc(sp.cancel).subs(X, sp.sqrt(X_x**2 + X_y**2))
    rotated = rotated.applyfunc(lambda e: sp.factor(rotor.reduce_sign(sp.cancel(e))))
    assert not any(e.has(sp.sqrt(X_x**2 + X_y**2)) for e in rotated), "odd power of tan(chi/2)"
    return rotated


# M lambda' + L^-1 lambda = (k_G C_T, C_L_aero, C_M_aero) in hub axes, L^-1 = S P V Ltilde^-1 P^T
# (the diagonal V commutes with P) and L = P Ltilde P^T V^-1 S, S = diag(1, s_Omega, 1). The
# entries stay rational in the symbols X_x, X_y, V_T, V until the end (small expressions).
_own_gain_inverse = MASS_FLOW * _in_hub_axes(_gain_X.inv())  # rows in the rotor's own azimuth
_gain_inverse_skew = (_roll_row * _own_gain_inverse).applyfunc(rotor.reduce_sign)
_gain_skew = (_in_hub_axes(_gain_X) * MASS_FLOW.inv() * _roll_row).applyfunc(rotor.reduce_sign)
assert (_gain_skew * _gain_inverse_skew).applyfunc(
    lambda e: sp.cancel(rotor.reduce_sign(sp.expand(e)))
) == sp.eye(3)


def _wake(expr):
    """Put in the wake skew and mass-flow parameters of the hub velocity and inflow."""
    return expr.subs(WAKE_SKEW).subs(_skew_parameters)


gain_inverse = _wake(_gain_inverse_skew)
gain = _wake(_gain_skew)

# --- Step 5: forcing, with ground effect on the thrust.
forcing = sp.Matrix([ground_effect * rotor.C_T, C_L_aero, C_M_aero])
_lambda = sp.Matrix(INFLOW_STATES)
# lambda' = M^-1 (F - L^-1 lambda) = M_PP^-1 (S F - P V Ltilde^-1 P^T lambda), as S^2 = 1.
_own_forcing = (_roll_row * forcing).applyfunc(rotor.reduce_sign)
inflow_rates = _wake(PP_APPARENT_MASS.inv() * (_own_forcing - _own_gain_inverse * _lambda))

# --- Step 6: quasi-steady (static) inflow, Padfield's Level 1 first-harmonic inflow: the rates
# vanish, L^-1 lambda = forcing, i.e. lambda = L forcing (implicit: the forcing depends on lambda).
quasi_steady_inflow_residual = gain_inverse * _lambda - forcing
quasi_steady_inflow = gain * forcing
QUASI_STEADY_UNKNOWNS = (*rotor.QUASI_STEADY_UNKNOWNS[:3], "lambda_0", "lambda_1s", "lambda_1c")
quasi_steady_residual = sp.Matrix(
    [*rotor.quasi_steady_residual[:3], *quasi_steady_inflow_residual]
).subs({x: 0 for x in rotor.FLAP_RATES})


_C_T = sp.Symbol("C_T", real=True)


def uniform_inflow_rate(C_T, mu_sq, mu_z, lambda_0, R_over_h):
    """d lambda_0 / d psi of a rotor with uniform inflow only, as a sympy expression in the given
    symbols or expressions: the Pitt-Peters uniform row with the harmonics truncated. Its steady
    state lambda_0 = L_00 k_G C_T, L_00 = 1 / (2 V_0), is rotor.inflow_residual = 0 (momentum
    theory outside the vortex-ring region, derivation.vortex_ring inside).
    """
    rate = (ground_effect * _C_T - rotor.lambda_0 / gain[0, 0]) / APPARENT_MASS[0, 0]
    values = {
        _C_T: C_T,
        rotor.mu_x: sp.sqrt(mu_sq),
        rotor.mu_y: 0,
        rotor.mu_z: mu_z,
        rotor.lambda_0: lambda_0,
        rotor.R_over_h: R_over_h,
    }
    return rate.subs(values, simultaneous=True)


def _hover_time_constant():
    """Time constant [s] of the uniform inflow in hover, thrust held fixed (Padfield Sec. 3.2.1)."""
    lam0 = sp.Symbol("lambda_0_hover", positive=True)
    rate = uniform_inflow_rate(_C_T, 0, 0, lam0, 0).xreplace({FLOOR_SQ: 0})
    return sp.simplify(-1 / (Omega * sp.diff(rate, lam0))).subs(lam0, lambda_0)


hover_time_constant = _hover_time_constant()


THRUST_COEFFICIENT = Var(
    "C_T", "thrust_coefficient", "1", "thrust up the shaft over rho (Omega R)^2 pi R^2"
)


def functions():
    """What generated/inflow.py contains."""
    from derivation.emit import Arg, Function, Out
    from derivation.layouts import PARAMETER

    rotor_in = Arg.array("rotor_in", ROTOR_INPUT, "rotor inputs in hub axes")
    params = Arg.array("params", PARAMETER, "parameter vector (layouts.PARAMETER)")
    ref = "Padfield Sec. 3.2.1; Pitt & Peters (1981); Peters & HaQuang (1988)"
    states = "(lambda_0, lambda_1s, lambda_1c)"
    unknowns = [rotor._in[n] for n in QUASI_STEADY_UNKNOWNS]
    rates = rotor._with_groups(inflow_rates)
    residual = rotor._with_groups(quasi_steady_residual)
    uniform = uniform_inflow_rate(THRUST_COEFFICIENT.sym, mu_sq, mu_z, lambda_0, R_over_h)
    return (
        Function(
            "aerodynamic_moments",
            "Hub roll and pitch moment coefficients of the lift (first order).",
            "Padfield Sec. 3.2.1 (Level 1 rotor, derived from the Sec. 3A.4 kinematics)",
            (rotor_in, params),
            (
                Out(
                    "out",
                    rotor._with_groups(sp.Matrix([C_L_aero, C_M_aero])),
                    "(C_L_aero about hub x, starboard down; C_M_aero about hub y, nose up), "
                    "over rho (Omega R)^2 pi R^3",
                ),
            ),
        ),
        Function(
            "inflow_rates",
            "Three-state dynamic inflow, d/dpsi of " + states + ", and its Jacobian.",
            ref + "; in hub axes, with ground effect",
            (rotor_in, params),
            (
                Out("out", rates, "d/dpsi " + states),
                Out("jacobian", rates.jacobian(INFLOW_STATES), "d out / d " + states),
            ),
        ),
        Function(
            "uniform_inflow_rate",
            "Uniform dynamic inflow alone, d lambda_0 / d psi at a given thrust coefficient.",
            ref + "; uniform row, momentum theory in steady state",
            (rotor_in, Arg.scalar(THRUST_COEFFICIENT)),
            (
                Out(
                    "out",
                    sp.Matrix([uniform, sp.diff(uniform, lambda_0)]),
                    "(d lambda_0 / d psi, its derivative by lambda_0 at fixed C_T)",
                ),
            ),
        ),
        Function(
            "quasi_steady_residual",
            "Residual and Jacobian of quasi-steady flapping and quasi-steady three-state inflow.",
            ref + "; static first-harmonic inflow",
            (rotor_in, params),
            (
                Out("residual", residual, "(flap equations x 3, L^-1 lambda - forcing x 3)"),
                Out(
                    "jacobian",
                    residual.jacobian(unknowns),
                    "d residual / d (beta_0, beta_1c, beta_1s, lambda_0, lambda_1s, lambda_1c)",
                ),
            ),
        ),
    )


@functools.cache
def _own_gain_inverse_with(skew_gain):
    """_own_gain_inverse with wake-skew gain ``skew_gain`` (PITT_PETERS_SKEW_GAIN's is it)."""
    if skew_gain == PITT_PETERS_SKEW_GAIN:
        return _own_gain_inverse
    return MASS_FLOW * _in_hub_axes(_in_X(_gain_chi(skew_gain)).inv())


def inflow_rates_given(thrust, roll_moment, pitch_moment, skew_gain=PITT_PETERS_SKEW_GAIN):
    """``inflow_rates`` with the thrust and the aerodynamic hub moments given as symbols (for the
    assembled aircraft, where they are named stages): d/dpsi of (lambda_0, lambda_1s, lambda_1c);
    ``skew_gain`` is Ltilde's wake-skew gain (Pitt-Peters' by default, COLEMAN_SKEW_GAIN)."""
    given = sp.Matrix([ground_effect * thrust, roll_moment, pitch_moment])
    own = (_roll_row * given).applyfunc(rotor.reduce_sign)
    gain_inverse_ = _own_gain_inverse_with(skew_gain)
    return _wake(PP_APPARENT_MASS.inv() * (own - gain_inverse_ * _lambda))
