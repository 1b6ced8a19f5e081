"""Padfield Sec. 3.2.1: the Level 1 main rotor. Flapping about an offset hinge with a spring (the
centre spring as e = 0) in multiblade coordinates and hub loads integrated analytically over span
and azimuth, in hub axes.

Derivation (every step from derivation.blade_kinematics, nothing typed from the book):
1. The blade-element velocity and acceleration of Appendix 3A.4, taken with the hub axes as the
   reference frame (hub at its origin, no shaft tilt), the element at e e_r + r_b x_b from the hub
   (flap hinge at the offset e, r_b along the blade from the hinge): the hub moves at
   (mu_x, mu_y, mu_z) Omega R and turns at Omega (p_bar_h, q_bar_h, r_bar_h); psi is the azimuth
   in hub axes. Padfield writes the rotor in hub-wind axes, where mu_y = 0 and mu_x = mu: the
   same expressions with mu_y = 0. Keeping mu_y makes the loads smooth functions of the hub
   velocity through hover (the hub-wind azimuth atan2(v, u) is not), which linearisation needs.
2. Air velocity at the element: the induced inflow Omega R (lambda_0 + x (lambda_1c cos psi
   + lambda_1s sin psi)) down the shaft, x = e_bar + r_bar the element's distance from the shaft
   over R (e_bar = e / R, r_bar = r_b / R); the blade pitch theta_0 + theta_tw x + cyclic
   (linear twist and the inflow's gradient measured from the shaft, as for e = 0). U_T is the
   airspeed toward the leading edge, U_P the airspeed up through the blade (Padfield's signs:
   alpha = theta + U_P / U_T).
3. Quasi-steady 2-D strip theory: lift l = rho c a_0 (U_T^2 theta + U_T U_P) / 2 along z_b, and
   along y_b the lift's forward tilt minus profile drag, rho c (a_0 (theta U_T U_P + U_P^2) -
   delta U_T^2) / 2. Radial forces are neglected.
4. Small quantities (flap angles and rates, blade pitch, inflow, mu_z, p_bar, q_bar, r_bar and
   their rates) are counted by a bookkeeping parameter; mu is of order one; the profile-drag
   coefficient delta is of second order. Lift, thrust and the flap equation are kept to first
   order, in-plane forces and torque to second order (Padfield's Level 1 closed forms).
5. The integrands are polynomials in r_bar, cos psi and sin psi: integrated exactly over the
   blade from its hinge, 0 <= r_bar <= 1 - e_bar, and averaged over azimuth (the disc
   approximation of multiblade coordinates). e_bar is not a small quantity: exact in it.

Flap equation about the hinge (Padfield Sec. 3.2.1, offset hinge with a spring): the element's
z_b acceleration is linear in r_b, a_z = a_z0 + r_b a_z1, so the inertial moment about the hinge is
I_beta a_z1 + M_beta a_z0 (I_beta, M_beta: second and first mass moments about the hinge), and
I_beta a_z1 + M_beta a_z0 + K_beta beta = integral of r_b l dr_b. In a_z0 the parts that exist
at e = 0 (the hub's translational acceleration) and blade weight are neglected, as in Padfield's
Level 1 model; its offset part (the hinge's own acceleration, proportional to e: centrifugal
stiffening e M_beta Omega^2 beta, the hub rates' coupling) is kept. Over I_beta Omega^2 the spring
and centrifugal stiffness add to lambda_beta^2 = 1 + K_beta / (I_beta Omega^2) + e M_beta / I_beta.

Hub moments: the springs' K_beta beta plus the moment of the hinge shear about the hub,
e e_r x (aerodynamic force on the blade - M_beta a_1), a = a_0 + r_b a_1 in hub axes. Left out:
the blade mass times the hinge's acceleration (a moment of order e^2, and zero for the hub's
translation), and the hub's angular acceleration in the shear (so that the hub moment depends on
the states only, no algebraic loop: a term N_b e M_beta p_dot / 2, next to the airframe's inertia
I_xx p_dot). The flap accelerations in the shear are the flap equations' (without the hub's
angular acceleration). For e = 0 every step reduces to the centre-spring rotor's.
"""

import sympy as sp

from derivation import axes, vortex_ring
from derivation import blade_kinematics as bk
from derivation.layouts import PARAMETER, ROTOR_INPUT, sym

_in = {var.symbol: var.sym for var in ROTOR_INPUT}
mu_x, mu_y, mu_z, lambda_0, lambda_1c, lambda_1s = (
    _in[n] for n in ("mu_x", "mu_y", "mu_z", "lambda_0", "lambda_1c", "lambda_1s")
)
p_bar_h, q_bar_h, r_bar_h = (_in[n] for n in ("p_bar_h", "q_bar_h", "r_bar_h"))
p_bar_h_p, q_bar_h_p = _in["p_bar_h_p"], _in["q_bar_h_p"]
theta_0, theta_1s, theta_1c = (_in[n] for n in ("theta_0", "theta_1s", "theta_1c"))
beta_0, beta_1c, beta_1s = (_in[n] for n in ("beta_0", "beta_1c", "beta_1s"))
beta_0_p, beta_1c_p, beta_1s_p = (_in[n] for n in ("beta_0_p", "beta_1c_p", "beta_1s_p"))
Omega, rho = _in["Omega"], _in["rho"]

a_0, c, N_b, theta_tw, delta_0, delta_2, I_beta, K_beta, R, M_beta = (
    sym(PARAMETER, n)
    for n in (
        "a_0",
        "c",
        "N_b",
        "theta_tw",
        "delta_0",
        "delta_2",
        "I_beta",
        "K_beta",
        "R",
        "M_beta",
    )
)
e = bk.e
s_Omega = bk.s_Omega

# Derived groups (Padfield Sec. 3.2.1): Lock number, solidity, flap frequency ratio, stiffness,
# the offset over the radius and the offset's centrifugal stiffness over I_beta Omega^2.
gamma, s, lambda_beta_sq, delta = sp.symbols("gamma s lambda_beta^2 delta", real=True)
e_bar, e_beta = sp.symbols("e_bar e_beta", real=True)
GROUPS = {
    gamma: rho * c * a_0 * R**4 / I_beta,
    s: N_b * c / (sp.pi * R),
    lambda_beta_sq: 1 + K_beta / (I_beta * Omega**2) + e * M_beta / I_beta,
    e_bar: e / R,
    e_beta: e * M_beta / I_beta,
}
S_beta = 8 * (lambda_beta_sq - 1) / gamma

r_bar, cos_psi, sin_psi, eps = sp.symbols("r_bar cos_psi sin_psi epsilon", real=True)
psi = bk.psi_


def reduce_sign(expr):
    """Use s_Omega^2 = 1."""
    return sp.expand(expr).replace(
        lambda e: e.is_Pow and e.base == s_Omega and e.exp.is_Integer,
        lambda e: s_Omega ** (int(e.exp) % 2),
    )


def _taylor(expr, order: int) -> list:
    """[c_0 .. c_order], the Taylor coefficients of expr in eps, by differentiating."""
    coefficients, derivative = [], expr
    for k in range(order + 1):
        coefficients.append(derivative.subs(eps, 0) / sp.factorial(k))
        derivative = sp.diff(derivative, eps)
    return coefficients


def _series(expr, order: int) -> list:
    """[c_0 .. c_order] of expr in eps by truncated power-series arithmetic on its tree (sums
    add, products convolve, positive integer powers multiply), never forming terms beyond the
    order; any other node that holds eps is Taylor-expanded by differentiating (_taylor)."""
    if not expr.has(eps):
        return [expr] + [sp.S.Zero] * order
    if expr == eps:
        return [sp.S.Zero, sp.S.One] + [sp.S.Zero] * (order - 1) if order else [sp.S.Zero]
    if expr.is_Add:
        terms = [_series(a, order) for a in expr.args]
        return [sp.Add(*column) for column in zip(*terms, strict=True)]
    if expr.is_Mul or (expr.is_Pow and expr.exp.is_Integer and expr.exp > 0):
        factors = expr.args if expr.is_Mul else (expr.base,) * int(expr.exp)
        product = _series(factors[0], order)
        for factor in factors[1:]:
            other = _series(factor, order)
            product = [
                sp.Add(
                    *(
                        product[i] * other[k - i]
                        for i in range(k + 1)
                        if product[i] is not sp.S.Zero and other[k - i] is not sp.S.Zero
                    )
                )
                for k in range(order + 1)
            ]
        return product
    return _taylor(expr, order)


def truncate(expr, order: int):
    """Taylor polynomial of ``expr`` in the bookkeeping parameter eps, to ``order`` (with
    s_Omega^2 = 1), by truncated series arithmetic (_series): the same polynomial as
    differentiating order times (_taylor), without the derivatives' large intermediate trees."""
    coefficients = _series(sp.sympify(expr), order)
    return reduce_sign(sp.Add(*(c * eps**k for k, c in enumerate(coefficients))))


def at_unit_order(expr):
    """Set the bookkeeping parameter to 1: the physical expression."""
    return sp.expand(expr.subs(eps, 1))


def _azimuth_mean(j: int, k: int):
    """Mean over psi of cos^j psi sin^k psi (zero unless both j and k are even)."""
    if j % 2 or k % 2:
        return sp.S.Zero
    return sp.factorial2(j - 1) * sp.factorial2(k - 1) / sp.factorial2(j + k)


def _monomials(expr) -> dict:
    """{(i, j, k): coefficient} of expr expanded as a polynomial in r_bar, cos psi, sin psi
    (each term split by as_independent: linear in the number of terms, unlike sympy.Poly over
    an expression domain)."""
    generators = (r_bar, cos_psi, sin_psi)
    grouped = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        if term == 0:
            continue
        coefficient, monomial = term.as_independent(*generators, as_Add=False)
        powers = monomial.as_powers_dict()
        exponents = tuple(powers.get(g, sp.S.Zero) for g in generators)
        if set(powers) - set(generators) - {sp.S.One} or not all(
            n.is_Integer and n >= 0 for n in exponents
        ):
            raise ValueError(f"not a polynomial in r_bar, cos_psi, sin_psi: {monomial}")
        exponents = tuple(int(n) for n in exponents)
        grouped.setdefault(exponents, []).append(coefficient)
    return {exponents: sp.Add(*terms) for exponents, terms in grouped.items()}


def disc_integral(expr):
    """Integral over 0 <= r_bar <= 1 and mean over azimuth of a polynomial in r_bar, cos psi,
    sin psi."""
    return sp.expand(
        sum(
            (
                coeff * _azimuth_mean(j, k) / (i + 1)
                for (i, j, k), coeff in _monomials(expr).items()
            ),
            sp.S.Zero,
        )
    )


def blade_integral(expr):
    """Integral over the blade from its hinge, 0 <= r_bar <= 1 - e_bar, and mean over azimuth of
    a polynomial in r_bar, cos psi, sin psi (disc_integral for e_bar = 0)."""
    return sp.expand(
        sum(
            (
                coeff * _azimuth_mean(j, k) * (1 - e_bar) ** (i + 1) / (i + 1)
                for (i, j, k), coeff in _monomials(expr).items()
            ),
            sp.S.Zero,
        )
    )


def _trig_to_symbols(expr):
    return expr.subs({sp.cos(psi): cos_psi, sp.sin(psi): sin_psi})


# --- Step 1: kinematics in hub axes, with bookkeeping of small quantities. ---
SMALL = (
    lambda_0, lambda_1c, lambda_1s, mu_z, p_bar_h, q_bar_h, r_bar_h, p_bar_h_p, q_bar_h_p,
    theta_0, theta_1s, theta_1c, theta_tw, beta_0, beta_1c, beta_1s,
    beta_0_p, beta_1c_p, beta_1s_p,
)  # fmt: skip
_small = {x: eps * x for x in SMALL}

# Flap of one blade in multiblade coordinates; ' is d/dpsi (d/dt = Omega d/dpsi).
beta_blade = beta_0 + beta_1c * sp.cos(psi) + beta_1s * sp.sin(psi)
beta_blade_p = beta_0_p + (beta_1c_p + beta_1s) * sp.cos(psi) + (beta_1s_p - beta_1c) * sp.sin(psi)
_flap_series = {  # sin and cos of the (small) flap angle, to third and second order
    sp.sin(bk.beta_): bk.beta_ - bk.beta_**3 / 6,
    sp.cos(bk.beta_): 1 - bk.beta_**2 / 2,
}
_hub_frame = {bk.e: 0, bk.h_R: 0, bk.x_cg: 0, bk.gamma_s: 0}  # centre spring (blades.py, lag.py)
_offset_frame = {bk.h_R: 0, bk.x_cg: 0, bk.gamma_s: 0}  # hub axes, the hinge at e = e_bar R
_hub_motion = {
    axes.u: mu_x * Omega * R,
    axes.v: mu_y * Omega * R,
    axes.w: mu_z * Omega * R,
    axes.p: p_bar_h * Omega,
    axes.q: q_bar_h * Omega,
    axes.r: r_bar_h * Omega,
    bk.p_dot: p_bar_h_p * Omega**2,
    bk.q_dot: q_bar_h_p * Omega**2,
    bk.r_b.sym: r_bar * R,
}


def _to_disc_variables(expr):
    """Substitute the hub motion and blade flap, expand small quantities."""
    expr = expr.subs(_offset_frame).subs(bk.e, e_bar * R).subs(_flap_series).subs(_hub_motion)
    expr = expr.subs({bk.beta_: beta_blade, bk.beta_dot_: Omega * beta_blade_p})
    return truncate(_trig_to_symbols(expr.subs(_small)), 2)


_velocity = [_to_disc_variables(x / (Omega * R)) for x in bk.element_velocity_blade]
_z_b_in_hub = [_to_disc_variables(x) for x in bk.blade_R_hub.row(2)]
_y_b_in_hub = [_to_disc_variables(x) for x in bk.blade_R_hub.row(1)]
# The element's distance from the shaft over R (to zeroth order in the flap angle).
x_bar = e_bar + r_bar
# The centre-spring forms (r_bar from the shaft), used by derivation.blades and derivation.lag.
_lambda = eps * (lambda_0 + r_bar * (lambda_1c * cos_psi + lambda_1s * sin_psi))
theta = eps * (theta_0 + theta_tw * r_bar + theta_1s * sin_psi + theta_1c * cos_psi)

# --- Step 2: airspeeds at the element, over Omega R. Air moves at lambda down the shaft (+z).
_lambda_offset = eps * (lambda_0 + x_bar * (lambda_1c * cos_psi + lambda_1s * sin_psi))
U_T = truncate(_velocity[1], 2)  # the element moves toward its leading edge, +y_b
U_P = truncate(_lambda_offset * _z_b_in_hub[2] - _velocity[2], 2)
# Blade pitch, cyclic in hub axes, linear twist from the shaft.
theta_offset = eps * (theta_0 + theta_tw * x_bar + theta_1s * sin_psi + theta_1c * cos_psi)

# --- Step 3: strip theory, over rho c a_0 (Omega R)^2 / 2 per unit span.
lift = truncate(U_T**2 * theta_offset + U_T * U_P, 1)
chordwise = truncate(theta_offset * U_T * U_P + U_P**2 - eps**2 * delta / a_0 * U_T**2, 2)
# Element force in hub axes (lift along z_b, chordwise force along y_b).
force_hub = [
    truncate(lift * zb + chordwise * yb, 2) for zb, yb in zip(_z_b_in_hub, _y_b_in_hub, strict=True)
]

# --- Step 4: hub loads, N_b blades, averaged over azimuth. Coefficients over
# rho (Omega R)^2 pi R^2 (forces) and rho (Omega R)^2 pi R^3 (torque): N_b c R / (pi R^2) = s.
_per_disc = a_0 * s / 2
C_T = at_unit_order(_per_disc * blade_integral(truncate(-force_hub[2], 1)))  # up the shaft
C_H = at_unit_order(_per_disc * blade_integral(-force_hub[0]))  # rearward, along -x_h
C_Y = at_unit_order(_per_disc * blade_integral(force_hub[1]))  # to starboard, along +y_h
C_Q = at_unit_order(_per_disc * blade_integral(-x_bar * chordwise))  # drive torque needed

# Profile drag grows with thrust (Padfield Sec. 3.2.1): delta = delta_0 + delta_2 C_T^2.
DELTA = delta_0 + delta_2 * C_T**2

_beta_disc = _trig_to_symbols(beta_blade)

# --- The flap equation of one blade, over I_beta Omega^2 (Padfield Sec. 3.2.1).
beta_0_pp, beta_1c_pp, beta_1s_pp = sp.symbols("beta_0_pp beta_1c_pp beta_1s_pp", real=True)
beta_blade_pp = (
    beta_0_pp
    + (beta_1c_pp + 2 * beta_1s_p - beta_1c) * sp.cos(psi)
    + (beta_1s_pp - 2 * beta_1c_p - beta_1s) * sp.sin(psi)
)


def _normal_acceleration_per_radius():
    """The part of the element's z_b acceleration that grows with r, over Omega^2."""
    a_z = bk.element_acceleration_blade[2].subs(_hub_frame)
    per_r = sp.diff(a_z, bk.r_b.sym).subs(_flap_series).subs(_hub_motion)
    # beta'' = beta_ddot / Omega^2 - (Omega_dot / Omega^2) beta': the last term is second order.
    per_r = per_r.subs({bk.beta_ddot_: Omega**2 * beta_blade_pp, bk.Omega_dot_: 0})
    per_r = per_r.subs({bk.beta_: beta_blade, bk.beta_dot_: Omega * beta_blade_p})
    small = {**_small, **{x: eps * x for x in (beta_0_pp, beta_1c_pp, beta_1s_pp)}}
    return truncate(_trig_to_symbols((per_r / Omega**2).subs(small)), 1)


def _hinge_normal_acceleration_per_offset():
    """The offset part of the hinge's z_b acceleration, d a_z0 / d e over Omega^2 (a_z0 at e = 0 is
    the hub's translational acceleration, neglected): first order."""
    a_z = bk.element_acceleration_blade[2].subs(_offset_frame).subs(bk.r_b.sym, 0)
    per_e = sp.diff(a_z, e).subs(_flap_series).subs(_hub_motion)
    per_e = per_e.subs({bk.beta_ddot_: Omega**2 * beta_blade_pp, bk.Omega_dot_: 0})
    per_e = per_e.subs({bk.beta_: beta_blade, bk.beta_dot_: Omega * beta_blade_p})
    small = {**_small, **{x: eps * x for x in (beta_0_pp, beta_1c_pp, beta_1s_pp)}}
    return truncate(_trig_to_symbols((per_e / Omega**2).subs(small)), 1)


# Inertia + spring for one blade at azimuth psi (over I_beta Omega^2): I_beta a_z1 + e M_beta
# (a_z0 / e) + K_beta beta, with K_beta / (I_beta Omega^2) = lambda_beta^2 - 1 - e_beta.
flap_inertia_spring_blade = truncate(
    _normal_acceleration_per_radius()
    + e_beta * _hinge_normal_acceleration_per_offset()
    + (lambda_beta_sq - 1 - e_beta) * eps * _beta_disc,
    1,
)
# The aerodynamic moment about the hinge per unit r_bar, over I_beta Omega^2 / R.
flap_moment_density = truncate(gamma / 2 * r_bar * lift, 1)
# Multiblade coordinates: the mean and first harmonics of the blade equation over the disc.
flap_equations_mbc = [
    at_unit_order(
        disc_integral(flap_inertia_spring_blade * weight)
        - blade_integral(flap_moment_density * weight)
    )
    for weight in (1, 2 * cos_psi, 2 * sin_psi)
]


# --- Multiblade flap equations as matrices: x'' + C x' + K x = f, x = (beta_0, beta_1c, beta_1s).
FLAP_STATES = (beta_0, beta_1c, beta_1s)
FLAP_RATES = (beta_0_p, beta_1c_p, beta_1s_p)
_mbc = sp.Matrix(flap_equations_mbc)
_zero_flap = {x: 0 for x in (*FLAP_STATES, *FLAP_RATES, beta_0_pp, beta_1c_pp, beta_1s_pp)}
flap_mass = _mbc.jacobian([beta_0_pp, beta_1c_pp, beta_1s_pp])
flap_damping = _mbc.jacobian(FLAP_RATES)
flap_stiffness = _mbc.jacobian(FLAP_STATES)
flap_forcing = -_mbc.subs(_zero_flap)
assert flap_mass == sp.eye(3), "the multiblade flap equations are normalised by I_beta Omega^2"

# --- Hub moments (hub axes, N m): springs and the hinge shear's moment about the hub.
# A blade flapped up by beta pushes on the hub with K_beta beta about its axis of positive flap
# rotation, -s_Omega e_t.
_spring_moment = [
    reduce_sign(N_b * K_beta * disc_integral(-s_Omega * _beta_disc * _trig_to_symbols(e_t)))
    for e_t in bk.e_t
]


def _shear_per_radius_hub():
    """d/dr_b of the element's acceleration in hub axes over Omega^2 (a_1 / Omega^2; gamma_s = 0
    makes body axes the hub axes), first order, without the hub's angular acceleration."""
    a = bk.acceleration_body.subs(_offset_frame)
    a_1 = sp.diff(a, bk.r_b.sym).subs(_flap_series).subs(_hub_motion)
    a_1 = a_1.subs({bk.beta_ddot_: Omega**2 * beta_blade_pp, bk.Omega_dot_: 0})
    a_1 = a_1.subs({bk.beta_: beta_blade, bk.beta_dot_: Omega * beta_blade_p})
    small = {**_small, **{x: eps * x for x in (beta_0_pp, beta_1c_pp, beta_1s_pp)}}
    a_1 = a_1.subs({p_bar_h_p: 0, q_bar_h_p: 0, bk.r_dot: 0})
    return [truncate(_trig_to_symbols((x / Omega**2).subs(small)), 1) for x in a_1]


# Moment of one blade's hinge shear about the hub (N m): the aerodynamic force over the blade
# minus the inertia M_beta a_1 (the blade-mass part m_b a_0 left out, module docstring).
_hinge_hub = sp.Matrix([_trig_to_symbols(e * x) for x in bk.e_r])
_aero_scale = rho * c * a_0 * (Omega * R) ** 2 * R / 2  # N per unit r_bar and integrand
_aero_density = _hinge_hub.cross(_aero_scale * sp.Matrix([truncate(f, 1) for f in force_hub]))
_inertial = _hinge_hub.cross(-M_beta * Omega**2 * sp.Matrix(_shear_per_radius_hub()))


def _shear_moment(k):
    """N_b times the azimuth mean of the hinge shear's moment about hub axis k, first order."""
    mean = blade_integral(truncate(_aero_density[k], 1)) + disc_integral(truncate(_inertial[k], 1))
    return reduce_sign(N_b * at_unit_order(mean))


_flap_pp = {  # the flap accelerations of the flap equations, without the hub's acceleration
    pp: rhs
    for pp, rhs in zip(
        (beta_0_pp, beta_1c_pp, beta_1s_pp),
        (
            flap_forcing
            - flap_damping * sp.Matrix(FLAP_RATES)
            - flap_stiffness * sp.Matrix(FLAP_STATES)
        ).subs({p_bar_h_p: 0, q_bar_h_p: 0}),
        strict=True,
    )
}
hub_moment_shear = [_shear_moment(k) for k in range(2)]
hub_moment = [
    sp.expand(_spring_moment[k] + hub_moment_shear[k].subs(_flap_pp)) for k in range(2)
] + [sp.S.Zero]  # (rolling, pitching, 0) about hub x and y


# --- Uniform inflow (Padfield Sec. 3.2.1): momentum theory with Glauert's forward-flight form,
# lambda_0 = k_G C_T / (2 sqrt(mu^2 + (lambda_0 - mu_z)^2)), mu^2 = mu_x^2 + mu_y^2, and ground
# effect as the Cheeseman-Bennett factor k_G = 1 - (R/4h)^2 / (1 + (mu/lambda_0)^2)
# (Padfield Sec. 3.2.1, Eq. 3.218). R_over_h = 0 is out of ground effect. In the vortex-ring and
# turbulent-wake states (axial descent between about 0.17 and 2.1 v_h, where momentum theory has
# no physical solution) the mass flow sqrt(mu^2 + (lambda_0 - mu_z)^2) is replaced by
# derivation.vortex_ring's, which follows Young's empirical fit there and is this one elsewhere.
R_over_h = _in["R_over_h"]
mu_sq = mu_x**2 + mu_y**2
_wake_speed = vortex_ring.mass_flow(lambda_0, mu_z, mu_sq)[0]
ground_effect = 1 - (R_over_h / 4) ** 2 * lambda_0**2 / (lambda_0**2 + mu_sq)
inflow_residual = 2 * lambda_0 * _wake_speed - ground_effect * C_T


def cramer(matrix, rhs):
    """Solution of a 3x3 linear system by Cramer's rule (for emission, where the entries are named
    stages: a few dozen operations, no pivoting branches)."""
    det = matrix.det()
    columns = []
    for k in range(3):
        replaced = matrix.copy()
        replaced[:, k] = rhs
        columns.append(replaced.det() / det)
    return columns


def _with_groups(expr):
    """Replace the derived groups by their definitions (for emission)."""
    expr = expr.subs(delta, DELTA)
    return expr.subs(GROUPS)


QUASI_STEADY_UNKNOWNS = ("beta_0", "beta_1c", "beta_1s", "lambda_0")
_unknowns = [_in[n] for n in QUASI_STEADY_UNKNOWNS]
quasi_steady_residual = sp.Matrix(
    [*(flap_stiffness * sp.Matrix(FLAP_STATES) - flap_forcing), inflow_residual]
).subs({x: 0 for x in FLAP_RATES})


def functions():
    """What generated/rotor.py contains."""
    from derivation.emit import Arg, Function, Out

    rotor_in = Arg.array("rotor_in", ROTOR_INPUT, "rotor inputs in hub axes")
    params = Arg.array("params", PARAMETER, "parameter vector (layouts.PARAMETER)")
    ref = "Padfield Sec. 3.2.1 (Level 1 rotor, derived from the Sec. 3A.4 kinematics)"
    groups = sp.Matrix([GROUPS[gamma], GROUPS[s], GROUPS[lambda_beta_sq], S_beta.subs(GROUPS)])
    loads = sp.Matrix([C_T, C_H, C_Y, C_Q, *hub_moment[:2]])
    jac = quasi_steady_residual.jacobian(_unknowns)
    return (
        Function(
            "rotor_groups",
            "Lock number, solidity, flap frequency ratio squared, S_beta.",
            ref,
            (rotor_in, params),
            (
                Out(
                    "out",
                    groups,
                    "(gamma, s, lambda_beta^2, S_beta)",
                    labels=("gamma", "s", "lambda_beta_sq", "S_beta"),
                ),
            ),
        ),
        Function(
            "flap_equations",
            "Multiblade flap equations x'' + C x' + K x = f, ' = d/dpsi.",
            ref,
            (rotor_in, params),
            (
                Out("damping", _with_groups(flap_damping), "C"),
                Out("stiffness", _with_groups(flap_stiffness), "K"),
                Out("forcing", _with_groups(flap_forcing), "f"),
            ),
        ),
        Function(
            "rotor_loads",
            "Rotor force and torque coefficients and hub moments.",
            ref,
            (rotor_in, params),
            (
                Out(
                    "out",
                    _with_groups(loads),
                    "(C_T, C_H, C_Y, C_Q, L_h [N m], M_h [N m])",
                    labels=("C_T", "C_H", "C_Y", "C_Q", "L_h", "M_h"),
                ),
            ),
        ),
        Function(
            "quasi_steady_residual",
            "Residual and Jacobian of quasi-steady flapping and uniform inflow.",
            ref + "; momentum inflow with ground effect",
            (rotor_in, params),
            (
                Out(
                    "residual",
                    _with_groups(quasi_steady_residual),
                    "(flap equations x 3, inflow equation)",
                ),
                Out(
                    "jacobian",
                    _with_groups(jac),
                    "d residual / d (beta_0, beta_1c, beta_1s, lambda_0)",
                ),
            ),
        ),
    )
