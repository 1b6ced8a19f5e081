"""Padfield Sec. 3.2.2: the tail rotor, as the Level 1 rotor of derivation.rotor with the tail
rotor's data, no applied cyclic pitch, no twist, and quasi-steady flapping with delta_3
pitch-flap coupling.

Geometry and conventions:
- The hub is at (-l_T, 0, -h_T) from the cg in body axes. Positive collective pitch theta_0T
  gives thrust along +y_body (to starboard) whatever the main rotor's sense of rotation: the
  convention of Padfield's tables, where Y_th0T > 0 and N_th0T < 0 for all three aircraft, the
  clockwise Puma included (so the Puma trims with theta_0T < 0). Tail-rotor hub axes:
  x_T = x_body, z_T = -y_body (thrust along -z_T, "up the shaft"), y_T = z_body, when the shaft
  is not canted. A cant Gamma_T (UH-60A: 20 deg) turns those axes about body x so that the thrust
  direction -z_T = (0, cos Gamma_T, -sin Gamma_T) leans from +y_body up by Gamma_T: the thrust
  also lifts. The hub velocity seen by the tail rotor and its loads follow from the rotated axes.
- Inputs to the rotor expressions: the hub velocity relative to the air (the wind at the tail
  rotor, derivation.wind) in those axes over Omega_T R_T, with
  Omega_T = g_T Omega; the hub rates and accelerations over Omega_T are neglected (they are of
  the order of the body rates over 230 rad/s).
- Flapping (Padfield Sec. 3.2.2: the tail rotor's delta_3 reduces its flapping and its thrust
  sensitivity): blades hinged at the centre with no spring (lambda_beta^2 = 1), Lock number
  gamma_T = rho c_T a_0T R_T^4 / I_betaT, flapping quasi-steady (the tail rotor's flap modes are
  some 230 rad/s fast). The delta_3 hinge gives the blade pitch -tan(delta_3) beta when it flaps
  up by beta, so in multiblade coordinates theta_0 = theta_0T - k_3 beta_0T,
  theta_1c = -k_3 beta_1cT, theta_1s = -k_3 beta_1sT, k_3 = tan(delta_3). The flap equations of
  derivation.rotor with those pitches are linear in the flapping: K_T beta_T = f_T, solved by
  Cramer's rule; thrust and torque are the rotor's, at that flapping and those pitches.
  Departure: the multiblade form assumes three or more blades; a two-bladed teetering tail rotor
  (Bo105) has no free coning, and is modelled as if its coning were free.
- The thrust of an axisymmetric rotor with no applied cyclic depends on the in-plane velocity
  only through mu^2, so the tail rotor's sense of rotation does not enter (tests check this).
- Profile drag delta_T = delta_0T + delta_2T C_T^2. Fin blockage removes the fraction k_fin of the
  thrust (Padfield Sec. 3.2.2: the fin in the tail-rotor wake carries a force opposing the thrust).
- Thrust and torque only: the tail rotor's in-plane H and Y forces (second order) and the reaction
  of its torque on the airframe (a pitching moment of about 2% of the thrust's yawing moment) are
  neglected; its torque loads the drivetrain (derivation.powerplant).
"""

import sympy as sp

from derivation import axes, rotor, wind
from derivation.layouts import INFLOW_STATE, PARAMETER, STATE, sym

_P = {v.symbol: v.sym for v in PARAMETER}
R_T, g_T, N_bT, c_T, a_0T = (_P[n] for n in ("R_T", "g_T", "N_bT", "c_T", "a_0T"))
delta_0T, delta_2T, l_T, h_T, k_fin = (
    _P[n] for n in ("delta_0T", "delta_2T", "l_T", "h_T", "k_fin")
)
I_betaT, delta_3T, Gamma_T = _P["I_betaT"], _P["delta_3T"], _P["Gamma_T"]
u, v, w, p, q, r = (sym(STATE, n) for n in ("u", "v", "w", "p", "q", "r"))
lambda_0T = sym(INFLOW_STATE, "lambda_0T")
Omega, rho = rotor.Omega, rotor.rho
theta_0T = sp.Symbol("theta_0T", real=True)  # the actuator state (layouts.ACTUATOR_STATE)

hub_position_body = sp.Matrix([-l_T, 0, -h_T])
# Rows x_T, y_T, z_T: the uncanted axes turned about body x by the cant.
tail_R_body = sp.Matrix([[1, 0, 0], [0, 0, 1], [0, -1, 0]]) * axes.frame_rotation(0, -Gamma_T)
thrust_direction_body = -tail_R_body.row(2).T  # along -z_T
Omega_T = g_T * Omega
# Relative to the air at the tail-rotor hub (derivation.wind).
_hub_velocity = tail_R_body * (
    sp.Matrix([u, v, w]) + sp.Matrix([p, q, r]).cross(hub_position_body) - wind.BODY["T"]
)
mu_xT, mu_yT, mu_zT = sp.symbols("mu_xT mu_yT mu_zT", real=True)
C_TT, delta_T = sp.symbols("C_TT delta_T", real=True)
kinematics = (
    (mu_xT, _hub_velocity[0] / (Omega_T * R_T)),
    (mu_yT, _hub_velocity[1] / (Omega_T * R_T)),
    (mu_zT, _hub_velocity[2] / (Omega_T * R_T)),
)

beta_0T, beta_1cT, beta_1sT = sp.symbols("beta_0T beta_1cT beta_1sT", real=True)
FLAP_STATES = (beta_0T, beta_1cT, beta_1sT)
k_3 = sp.tan(delta_3T)
pitch = (  # blade pitch in multiblade coordinates with the delta_3 feedback
    (rotor.theta_0, theta_0T - k_3 * beta_0T),
    (rotor.theta_1c, -k_3 * beta_1cT),
    (rotor.theta_1s, -k_3 * beta_1sT),
)
_as_tail = {
    rotor.mu_x: mu_xT,
    rotor.mu_y: mu_yT,
    rotor.mu_z: mu_zT,
    rotor.lambda_0: lambda_0T,
    rotor.a_0: a_0T,
    rotor.s: N_bT * c_T / (sp.pi * R_T),
    rotor.gamma: rho * c_T * a_0T * R_T**4 / I_betaT,
    rotor.lambda_beta_sq: 1,
    rotor.e_bar: 0,  # hinged at the centre
    rotor.e_beta: 0,
    rotor.delta: delta_T,
    **dict(zip(rotor.FLAP_STATES, FLAP_STATES, strict=True)),
    **dict(pitch),
}
_quasi_steady_untwisted = {
    x: 0
    for x in (
        rotor.lambda_1c, rotor.lambda_1s, rotor.p_bar_h, rotor.q_bar_h, rotor.r_bar_h,
        rotor.p_bar_h_p, rotor.q_bar_h_p, rotor.theta_tw, *rotor.FLAP_RATES,
    )
}  # fmt: skip


def _tail(expr):
    return sp.expand(expr.subs(_quasi_steady_untwisted).xreplace(_as_tail))


# Quasi-steady flapping K_T beta_T = f_T (derivation.rotor's flap equations, no rates).
_flap_residual = _tail(rotor.flap_stiffness * sp.Matrix(rotor.FLAP_STATES) - rotor.flap_forcing)
flap_matrix = _flap_residual.jacobian(FLAP_STATES)
flap_forcing = -_flap_residual.subs(dict.fromkeys(FLAP_STATES, 0))
assert not any(e.has(*FLAP_STATES) for e in flap_matrix), "linear in the tail-rotor flapping"
K_T = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"K_T{i}{j}", real=True))
f_T = sp.Matrix(3, 1, lambda i, _: sp.Symbol(f"f_T{i}", real=True))
# Stages: K_T does not depend on the inflow, f_T does (linearly).
flap_matrix_stage = tuple((K_T[i, j], flap_matrix[i, j]) for i in range(3) for j in range(3))
flap_forcing_stage = tuple((f_T[i], flap_forcing[i]) for i in range(3))
flap_solution = tuple(zip(FLAP_STATES, rotor.cramer(K_T, f_T), strict=True))
# The flapping as an expression in K_T (named) and the inflow, for solving the inflow itself.
flapping_given_matrix = dict(zip(FLAP_STATES, rotor.cramer(K_T, flap_forcing), strict=True))
thrust_coefficient = _tail(rotor.C_T)
torque_coefficient = _tail(rotor.C_Q)
profile_drag = delta_0T + delta_2T * C_TT**2
thrust = (1 - k_fin) * rho * (Omega_T * R_T) ** 2 * sp.pi * R_T**2 * C_TT  # N, on the airframe
torque_scale = rho * (Omega_T * R_T) ** 2 * sp.pi * R_T**3  # N m per unit C_Q
force_body = thrust * thrust_direction_body
moment_body = hub_position_body.cross(force_body)
mu_sq_T = mu_xT**2 + mu_yT**2
