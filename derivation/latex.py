"""Write the derived equations as one LaTeX document: ``python -m derivation.latex --out FILE``.

The equations are printed from the sympy objects in derivation/ (only the vector definitions the
derivation starts from are typed) and each is tagged with its section of Padfield, Helicopter
Flight Dynamics (2nd ed.), Appendix 3A. A line "@3A.n name" in TEMPLATE becomes the display
``equations()[name]`` tagged "Padfield Sec. 3A.n". Same input, same bytes.
"""

import argparse
import re
import sys
from pathlib import Path

import sympy as sp
from sympy.printing.latex import LatexPrinter

from derivation import axes as ax
from derivation import blade_kinematics as bk
from derivation.quantities import beta_1c, beta_1s, theta_1c, theta_1s

SPECIAL = {bk.e: 0, bk.x_cg: 0, bk.h_R: 0, bk.gamma_s: 0}
MOTION = (*ax.V_body, *ax.omega_body, bk.Omega_, bk.beta_dot_, *bk.V_dot, *bk.omega_dot)
MOTION += (bk.Omega_dot_, bk.beta_ddot_)
NFP = sp.symbols("beta_1cNFP beta_1sNFP", real=True)
NAMES = dict(zip(NFP, (r"\beta_{1c,\mathrm{NFP}}", r"\beta_{1s,\mathrm{NFP}}"), strict=True))
NAMES |= {
    sp.Symbol(name, real=True): latex
    for name, latex in (
        ("I_betaT", r"I_{\beta T}"),
        ("delta_3T", r"\delta_3"),
        ("R_over_h", "(R/h)"),
    )
}


class _Printer(LatexPrinter):
    def _needs_function_brackets(self, expr):  # fold sin(beta) to \sin\beta, never sin(a b)
        return not expr.is_Atom


def tex(expr) -> str:
    """LaTeX in the book's notation (u_dot -> \\dot{u}); sums with their positive terms first."""
    if isinstance(expr, str):
        return expr
    if isinstance(expr, sp.Add):
        return join(sorted((tex(t) for t in expr.as_ordered_terms()), key=lambda t: t[0] == "-"))
    names = dict(NAMES)
    for s in sp.sympify(expr).free_symbols:
        base, dots = re.subn(r"_(d?dot)$", "", s.name)
        if dots:
            head, sep, sub = sp.latex(sp.Symbol(base)).partition("_")  # x_E -> \dot{x}_{E}
            names[s] = rf"\{s.name.rsplit('_', 1)[1]}{{{head}}}{sep}{sub}"
    out = _Printer({"symbol_names": names, "fold_func_brackets": True}).doprint(expr)
    return out.replace(r"\left[\begin{matrix}", r"\begin{bmatrix}").replace(
        r"\end{matrix}\right]", r"\end{bmatrix}"
    )


def join(parts) -> str:
    """Join LaTeX terms with their signs: ["a", "- b", "c"] -> "a - b + c"."""
    out = ""
    for part in parts:
        neg = part.startswith("-")
        body = part[1:].lstrip() if neg else part
        out += (" - " if neg else " + ") + body if out else ("- " if neg else "") + body
    return out


def display(rows, tag, width=110) -> str:
    """A tagged display of rows (lhs, rhs); a long sum continues on indented lines."""
    body = []
    for lhs, rhs in rows:
        terms = rhs.as_ordered_terms() if isinstance(rhs, sp.Add) else [rhs]
        groups = [[]]
        for term in sorted((tex(t) for t in terms), key=lambda t: t[0] == "-"):
            if groups[-1] and len(join(groups[-1] + [term])) > width:
                groups.append([])
            groups[-1].append(term)
        first, *rest = (join(g) for g in groups)
        body.append(f"{tex(lhs)} &= {first}")
        body += [r"&\quad " + (r if r.startswith("-") else "+ " + r) for r in rest]
    inner = " \\\\\n".join(body)
    end = f"\\end{{aligned}}\\tag{{{tag}}}\\end{{equation*}}"
    return f"\\begin{{equation*}}\\begin{{aligned}}\n{inner}\n{end}"


def col(*entries) -> str:
    return r"\begin{bmatrix}" + r" \\ ".join(tex(e) for e in entries) + r"\end{bmatrix}"


def reduce_sign(expr):
    """Expand and use s_Omega**2 = 1."""
    s = bk.s_Omega
    return sp.expand(expr).replace(
        lambda x: x.is_Pow and x.base == s and x.exp.is_Integer, lambda x: s ** (x.exp % 2)
    )


def sign_out(expr):
    """sin(s_Omega a) = s_Omega sin(a) and cos(s_Omega a) = cos(a), as s_Omega = +-1."""
    s = bk.s_Omega

    def out(f, odd):
        return lambda x: s**odd * f(sp.expand(x / s)) if not sp.expand(x / s).has(s) else f(x)

    return expr.replace(sp.sin, out(sp.sin, 1)).replace(sp.cos, out(sp.cos, 0))


def tidy(expr):
    """Collect in the motion variables and simplify each coefficient."""
    parts = sp.collect(reduce_sign(expr), MOTION, evaluate=False)
    return sp.Add(*(k * sp.factor(sp.trigsimp(c)) for k, c in parts.items()))


def linear(expr, small):
    """First-order Taylor expansion in the small quantities ``small``."""
    eps = sp.Dummy("epsilon")
    scaled = expr.subs({x: eps * x for x in small})
    first = scaled.subs(eps, 0) + sp.diff(scaled, eps).subs(eps, 0)
    return first.applyfunc(reduce_sign) if isinstance(first, sp.MatrixBase) else first


def conventions(*modules) -> str:
    """The "Conventions" bullets of the module docstrings as a LaTeX list."""
    esc = {c: "\\" + c for c in "_&%#${}"} | {"^": r"\^{}", "~": r"\~{}"}
    items = []
    for module in modules:
        text = module.__doc__.split("Conventions", 1)[1].split(":", 1)[1]
        items += [" ".join(b.split()) for b in re.split(r"\n- ", "\n" + text.strip()) if b.strip()]
    items = ["".join(esc.get(c, c) for c in i.removeprefix("- ")) for i in items]
    items = [re.sub(r"``(.+?)``", r"\\texttt{\1}", i) for i in items]
    return "\\begin{itemize}\n" + "".join(f"\\item {i}\n" for i in items) + "\\end{itemize}"


def equations() -> dict:
    """Name -> rows (lhs, rhs) of every display."""
    eq, p, q, r = {}, *ax.omega_body
    vd, force, grav = ax.V_dot_body, ax.force / ax.M_a, ax.gravity_body
    eq["inertia"] = [(r"\mathbf{I}", ax.inertia)]
    eq["translational"] = []
    for i, name in enumerate("uvw"):  # split u' = -(omega x V) + F/M_a + g_body
        kin = sp.expand(vd[i] - force[i] - grav[i])
        assert sp.expand(kin + ax.omega_body.cross(ax.V_body)[i]) == 0
        rhs = join([rf"-\left({tex(-kin)}\right)", tex(force[i]), tex(grav[i])])
        eq["translational"].append((rf"\dot{{{name}}}", rhs))
    lhs, rhs = sp.expand(ax.inertia * bk.omega_dot), sp.simplify(ax.inertia * ax.omega_dot_body)
    keys = [q * r, p * r, p * q, ax.I_xz]
    eq["rotational"] = [(lhs[i], sp.collect(sp.expand(rhs[i]), keys)) for i in range(3)]
    factors = "".join(
        tex(ax.frame_rotation(i, a)) for i, a in enumerate((ax.Phi, ax.Theta, ax.Psi))
    )
    eq["body_R_earth"] = [(r"\R{body}{earth}", factors), ("", ax.body_R_earth)]
    euler = col(*(sp.Symbol(n + "_dot") for n in ("Phi", "Theta", "Psi")))
    eq["body_rates"] = [(col(p, q, r), tex(ax.body_rates_R_euler_rates) + euler)]
    eq["euler_rates"] = [(euler, tex(ax.euler_rates_R_body_rates) + col(p, q, r))]
    xyz = col(*(sp.Symbol(n + "_dot") for n in ("x_E", "y_E", "z_E")))
    eq["position"] = [(xyz, r"\R{body}{earth}^{\mathsf{T}}" + col(*ax.V_body))]
    gx = col(*(sp.Symbol("g_" + c) for c in "xyz"))
    eq["gravity"] = [(gx, r"\R{body}{earth}" + col(0, 0, ax.g) + " = " + tex(ax.gravity_body))]
    e_tn = "".join(rf",\quad \mathbf{{e}}_{n} = {tex(getattr(bk, 'e_' + n))}" for n in "tn")
    eq["directions"] = [(r"\mathbf{e}_r", tex(bk.e_r) + e_tn)]
    eq["blade_R_hub"] = [(r"\R{blade}{hub}", bk.blade_R_hub)]
    eq["hub_position"] = [(r"\mathbf{r}_H", bk.hub_position_body)]
    comps = [f"v_{{{c}_b}}" for c in "xyz"]
    v_blade = bk.element_velocity_blade
    eq["velocity"] = [(c, tidy(v)) for c, v in zip(comps, v_blade, strict=True)]
    eq["velocity_special"] = [
        (c, tidy(v.subs(SPECIAL))) for c, v in zip(comps, v_blade, strict=True)
    ]
    a_z = bk.element_acceleration_blade[2].subs(SPECIAL)
    eq["a_z_special"] = [("a_{z_b}", tidy(linear(a_z, [bk.beta_])))]
    eq["hub_R_body"] = [(r"\R{hub}{body}", bk.hub_R_body)]
    planes = (("hub-wind", "hubwind"), ("TPP", "tpp"), ("NFP", "nfp"))
    eq["planes"] = [(rf"\R{{{n}}}{{hub}}", sign_out(getattr(bk, c + "_R_hub"))) for n, c in planes]
    small = (beta_1c.sym, beta_1s.sym, theta_1c.sym, theta_1s.sym)
    eq["planes_linear"] = [
        (rf"\R{{{n}}}{{hub}}", linear(getattr(bk, c + "_R_hub"), small)) for n, c in planes[1:]
    ]
    tpp_nfp = linear(bk.tpp_R_hub * bk.nfp_R_hub.T, small).applyfunc(sp.factor)
    eq["planes_linear"].append((r"\R{TPP}{NFP} = \R{TPP}{hub}\R{NFP}{hub}^{\mathsf{T}}", tpp_nfp))
    ansatz = linear(bk.tilted_plane_R_hub(NFP[0], -bk.s_Omega * NFP[1]), NFP)
    (sol,) = sp.solve(list(ansatz - tpp_nfp), NFP, dict=True)
    eq["equivalence"] = [(s, sol[s]) for s in NFP]
    eq.update(rotor_equations())
    eq.update(airframe_equations())
    eq.update(blade_and_lag_equations())
    eq.update(aircraft_equations())
    eq.update(blade_element_equations())
    return eq


def blade_element_equations() -> dict:
    """Padfield Sec. 3.4 (Level 2): the blade-element rotor (derivation.blade_element), printed
    from its expressions: element airspeeds, angles, section loads, flap equation."""
    from derivation import blade_element as be

    speeds = dict(be.speeds)
    loads = be.section_force
    A_0, A_1 = be.FLAP_INERTIA_TERMS
    rates = (be.rotor.mu_y, be.rotor.p_bar_h, be.rotor.q_bar_h, be.rotor.r_bar_h)

    def _readable(expr):
        return sp.collect(sp.trigsimp(reduce_sign(expr)), [bk.Omega_, bk.beta_dot_])

    special = {s: 0 for s in (*ax.V_body, *ax.omega_body, bk.u_dot, bk.v_dot, bk.w_dot)}
    special |= {bk.p_dot: 0, bk.q_dot: 0, bk.r_dot: 0, bk.Omega_dot_: 0}
    return {
        "be_speeds_special": [
            (s, _readable(e.subs({k: 0 for k in rates}))) for s, e in speeds.items()
        ],
        "be_angles": [
            (be.theta, be.pitch),
            (be.phi, be.inflow_angle),
            (be.alpha, be.theta + be.phi),
            (be.U, be.speed),
            (be.M_e, be.mach_at_density),
        ],
        "be_loads": [(s, e) for s, e in loads.items()] + [(s, e) for s, e in be.LINEAR.items()],
        "be_table": [
            *be._table_coefficients().items(),
            (be.F_tip, be._tip_loss()),
            (r"r_b", r"r_{cut} - e \ldots R - e"),
        ],
        "be_flap": [
            (r"M_\beta A_0 + I_\beta A_1 + K_\beta \beta", r"\int_0^{R-e} r_b F_z\,dr_b"),
            ("A_1", tidy(linear(sp.expand(A_1.subs(special)), [bk.beta_, bk.beta_dot_]))),
        ],
        "be_hub": [
            (r"\mathbf{F}_{hub}", be.force_hub),
            (
                r"\mathbf{M}_{hub}",
                "(e\\,\\mathbf{e}_r + r_b \\mathbf{x}_b) \\times \\mathbf{F}_{hub}",
            ),
        ],
    }


def rotor_equations() -> dict:
    """Padfield Sec. 3.2.1: the derived Level 1 rotor (derivation.rotor)."""
    from derivation import rotor as ro

    eq = {"rotor_groups": [(g, e) for g, e in ro.GROUPS.items()] + [(r"S_\beta", ro.S_beta)]}
    per = ro.a_0 * ro.s / 2
    # Displayed in hub-wind axes (mu_y = 0, mu_x = mu), as the book prints them.
    hub_wind = {ro.mu_y: 0, ro.mu_x: sp.Symbol("mu", real=True)}
    eq["thrust"] = [
        (
            "C_T",
            sp.Mul(
                per,
                sp.collect(sp.expand(ro.C_T.subs(hub_wind) / per), ro.theta_0, evaluate=True),
                evaluate=False,
            ),
        )
    ]
    hover = {
        x: 0
        for x in (
            ro.mu_x,
            ro.mu_y,
            *ro.FLAP_RATES,
            ro.p_bar_h,
            ro.q_bar_h,
            ro.lambda_1c,
            ro.lambda_1s,
            ro.beta_1c,
            ro.beta_1s,
        )
    }
    eq["torque"] = [("C_Q", sp.collect(sp.expand(ro.C_Q.subs(hover)), ro.a_0))]
    eq["flap"] = [
        (r"\mathbf{C}", ro.flap_damping.subs(hub_wind)),
        (r"\mathbf{K}", ro.flap_stiffness.subs(hub_wind)),
    ]
    eq["flap_forcing"] = [
        (f"f_{{{i}}}", sp.collect(e.subs(hub_wind), ro.gamma))
        for i, e in zip(("0", "1c", "1s"), ro.flap_forcing, strict=True)
    ]
    eq["hub_moments"] = [(r"(L_h, M_h)", sp.Matrix(ro.hub_moment[:2]).T)]
    eq["inflow"] = [
        (r"2 \lambda_0 \sqrt{\mu^2 + (\lambda_0 - \mu_z)^2}", ro.ground_effect * sp.Symbol("C_T"))
    ]
    eq.update(dynamic_inflow_equations(hub_wind))
    return eq


def dynamic_inflow_equations(hub_wind) -> dict:
    """Padfield Sec. 3.2.1: Pitt-Peters dynamic inflow (derivation.inflow), in hub-wind axes."""
    from derivation import inflow as inf
    from derivation import rotor as ro

    per = ro.a_0 * ro.s / 2
    rates = (*ro.FLAP_RATES, ro.p_bar_h, ro.q_bar_h)  # print as beta_0', p-bar_h, ...
    names = sp.symbols("betaprime_0 betaprime_1c betaprime_1s pbar_h qbar_h")
    pretty = dict(zip(rates, names, strict=True))
    eq = {
        "aero_moments": [
            (rf"\frac{{2 {name}}}{{a_0 s}}", sp.expand(c.subs(hub_wind) / per).subs(pretty))
            for name, c in (("C_L", inf.C_L_aero), ("C_M", inf.C_M_aero))
        ]
    }
    eq["inflow_mass"] = [(r"\mathbf{M}", inf.APPARENT_MASS)]
    # Hub-wind axes: psi_w = 0, the hub-axis rotation is the identity.
    gain = inf.PP_GAIN * inf._roll_row
    eq["inflow_gain"] = [(r"\mathbf{L}", gain.applyfunc(sp.factor))]
    exact = {inf.FLOOR_SQ: 0}
    by_symbol = {inf.V_T.xreplace(exact): inf.V_T_sym}
    wake = {inf.X_x: r"\tan\frac{\chi}{2}", inf.V_T_sym: "V_T", inf.V_sym: "V"}
    eq["inflow_wake"] = [
        (wake[inf.V_T_sym], inf.V_T.xreplace(exact).subs(hub_wind)),
        (wake[inf.X_x], inf.WAKE_SKEW[inf.X_x].xreplace(exact).subs(by_symbol).subs(hub_wind)),
        (wake[inf.V_sym], inf.V.xreplace(exact).subs(by_symbol).subs(hub_wind)),
    ]
    eq["inflow_time_constant"] = [(r"\tau_{\lambda_0}", inf.hover_time_constant)]
    return eq


def _primes(expr):
    """beta_1c_p -> {beta_1c}' for display: the rates per azimuth as primes."""
    names = {sp.Symbol("r_bar_h_p", real=True): sp.Symbol(r"{\bar r_h'}")}
    for x in sp.sympify(expr).free_symbols:
        if x.name.endswith("_p") and x.name.startswith(("beta", "zeta")):
            names[x] = sp.Symbol("{" + sp.latex(sp.Symbol(x.name[:-2])) + "'}")
    return expr.xreplace(names)


def blade_and_lag_equations() -> dict:
    """Padfield Sec. 3.2.1: one blade in the rotating frame, differential coning
    (derivation.blades) and lead-lag in multiblade coordinates (derivation.lag)."""
    from derivation import blades as bl
    from derivation import lag as lg
    from derivation import rotor as ro

    hub_wind = {ro.mu_y: 0, ro.mu_x: sp.Symbol("mu", real=True)}
    trig = {ro.cos_psi: sp.cos(bk.psi_), ro.sin_psi: sp.sin(bk.psi_)}

    def periodic(expr):
        return sp.collect(sp.expand(expr.subs(hub_wind)), ro.gamma).subs(trig)

    steady_hover = {
        x: 0
        for x in (
            *hub_wind,
            ro.p_bar_h,
            ro.q_bar_h,
            ro.r_bar_h,
            ro.p_bar_h_p,
            ro.q_bar_h_p,
            ro.lambda_1c,
            ro.lambda_1s,
        )
    }
    blade_forcing = -bl.flap_equation.subs({bl.beta: 0, bl.beta_p: 0, bl.beta_pp: 0})
    eq = {
        "blade_flap": [
            (r"C(\psi)", periodic(bl.flap_damping_blade)),
            (r"K(\psi)", periodic(bl.flap_stiffness_blade)),
            (r"f(\psi)", periodic(sp.factor(blade_forcing.subs(steady_hover)))),
        ],
        "differential_coning": [
            ("C_d", bl.differential_coning_damping),
            ("K_d", bl.differential_coning_stiffness),
            ("f_d", bl.differential_coning_forcing),
        ],
        "lag_groups": list(lg.GROUPS.items()),
        "lag": [(r"\mathbf{C}_\zeta", lg.lag_damping), (r"\mathbf{K}_\zeta", lg.lag_stiffness)],
        "lag_forcing": [],
        "lag_torque": [("Q_\\zeta", _primes(lg.lag_hub_torque))],
    }
    for i, forcing in zip(("0", "1c", "1s"), lg.lag_forcing, strict=True):
        # Inertial and rotor-speed forcing, and the aerodynamic part gamma A (split for width).
        expanded = _primes(sp.expand(forcing.subs(steady_hover)))
        aerodynamic = sp.expand(sp.diff(expanded, ro.gamma))
        a_i = sp.Symbol(f"A_{{\\zeta,{i}}}")
        eq["lag_forcing"] += [
            (f"f_{{\\zeta,{i}}}", sp.expand(expanded - ro.gamma * aerodynamic) + ro.gamma * a_i),
            (a_i, aerodynamic),
        ]
    return eq


def airframe_equations() -> dict:
    """Padfield Secs. 3.2.2-3.2.3: fuselage and empennage (derivation.fuselage, .empennage)."""
    from derivation import airframe_flow as fl
    from derivation import empennage as em
    from derivation import fuselage as fu
    from derivation import wind

    names = "u_f v_f w_f V_f alpha_f beta_f v_d v_dtp x y z"
    u_f, v_f, w_f, V_f, alpha, beta, v_d, v_dtp, x, y, z = sp.symbols(names, real=True)
    eq = {}
    velocity = fl.relative_velocity((0, 0, 0), v_d, wind.BODY["F"])
    eq["fuselage_velocity"] = [
        (col(u_f, v_f, w_f), velocity),
        (v_d, fu.k_f * fl.lambda_0 * fl.Omega * fl.R * sp.Symbol("I_f")),
    ]
    eq["fuselage_angles"] = [(alpha, sp.atan2(w_f, u_f)), (beta, sp.asin(v_f / V_f))]
    scale = fl.rho / (fu.rho_ref * fu.V_ref**2) * V_f**2
    eq["fuselage_small"] = [
        (sp.Symbol(load + "_P"), scale * fu.polynomial(load, (angle, None)))
        for load, angle in (("X", alpha), ("Z", alpha), ("M", alpha), ("Y", beta), ("N", beta))
    ]
    large = fu.large_angle_loads(fu._zero_and_slope_polynomial, u_f, v_f, w_f)
    eq["fuselage_large"] = [
        (sp.Symbol(load + "_L"), fl.rho / (fu.rho_ref * fu.V_ref**2) * large[i])
        for i, load in enumerate("XYZLMN")
        if large[i] != 0
    ]
    eq["fuselage_blend"] = [
        ("F", r"F_L + W\,(F_P - F_L),\quad W = S(\alpha_f)\,S(\beta_f)"),
        (
            "S",
            r"t^3 (10 - 15 t + 6 t^2),\quad t = \frac{\cos\alpha - \cos 40^\circ}"
            r"{\cos 20^\circ - \cos 40^\circ} \in [0, 1]",
        ),
    ]
    offset, inside = fl.wake_offset(x, y, z)
    eq["wake_immersion"] = [("I", r"1 / (1 + \xi^4)"), (sp.Symbol("xi"), offset / inside)]
    tp_velocity = fl.relative_velocity(em.tailplane_position, v_dtp, wind.BODY["E"])
    u_tp, w_tp, Z_tp = sp.symbols("u_tp w_tp Z_tp", real=True)
    eq["tailplane"] = [
        (col(u_tp, w_tp), sp.Matrix([tp_velocity[0], tp_velocity[2]])),
        (v_dtp, em._p["k_tp"] * fl.lambda_0 * fl.Omega * fl.R * sp.Symbol("I_tp")),
        (sp.Symbol("alpha_tp"), em._p["alpha_0tp"] + sp.atan2(w_tp, u_tp)),
        (Z_tp, tex(-fl.rho / 2 * (u_tp**2 + w_tp**2) * em._p["S_tp"]) + r"\, C_N(\alpha_{tp})"),
        (sp.Symbol("M_tp"), fl.moments_about_cg(em.tailplane_position, (0, 0, Z_tp))[4]),
    ]
    fn_velocity = fl.relative_velocity(em.fin_position, 0, wind.BODY["E"])
    u_fn, v_fn, Y_fn = sp.symbols("u_fn v_fn Y_fn", real=True)
    fin = fl.moments_about_cg(em.fin_position, (0, Y_fn, 0))
    eq["fin"] = [
        (col(u_fn, v_fn), sp.Matrix(fn_velocity[:2])),
        (sp.Symbol("beta_fn"), em._p["beta_0fn"] + sp.atan2(v_fn, u_fn)),
        (Y_fn, tex(-fl.rho / 2 * (u_fn**2 + v_fn**2) * em._p["S_fn"]) + r"\, C_N(\beta_{fn})"),
        (r"(L_{fn}, N_{fn})", sp.Matrix([fin[3], fin[5]]).T),
    ]
    eq["normal_force"] = [
        (
            r"C_N(\alpha)",
            r"a\,(\alpha + c_3 \alpha^3) \;\; (|\alpha| \le 20^\circ),\quad "
            r"C_{N90} \sin\alpha \;\; (|\alpha| \ge 40^\circ),\quad "
            r"\text{blended by } S(\alpha) \text{ between}",
        )
    ]
    return eq


def aircraft_equations() -> dict:
    """Padfield Secs. 3.2.2 (tail rotor), 3.2.4, 3.2.5 and 3.3 (derivation.tail_rotor,
    .powerplant, .controls, .aircraft)."""
    from derivation import aircraft as ac
    from derivation import controls as fcs
    from derivation import powerplant as pp
    from derivation import tail_rotor as tr

    hover = {tr.mu_xT: 0, tr.mu_yT: 0, tr.mu_zT: 0}
    eq = {}
    eq["tail_kinematics"] = [
        (col(tr.mu_xT, tr.mu_yT, tr.mu_zT), sp.Matrix([e for _, e in tr.kinematics]))
    ]
    eq["tail_pitch"] = [(lhs, rhs) for lhs, rhs in tr.pitch]
    eq["tail_flap"] = [
        (r"\mathbf{K}_T", tr.flap_matrix.xreplace(hover).applyfunc(sp.factor)),
        (r"\mathbf{f}_T", tr.flap_forcing.xreplace(hover).applyfunc(sp.factor)),
    ]
    eq["tail_thrust"] = [
        (tr.C_TT, sp.factor(tr.thrust_coefficient.xreplace(hover))),
        (sp.Symbol("T_T"), tr.thrust),
    ]
    eq["drivetrain"] = [
        (col(*(sp.Symbol(n + "_dot") for n in ("Omega", "Q_e", "x_gov"))), pp.drivetrain_rates),
        (sp.Symbol("K_P"), pp.K_P),
        (sp.Symbol("K_I"), pp.K_I),
        (sp.Symbol("P_req"), pp.power_required),
    ]
    eq["gearing"] = [(col(*fcs.demand), fcs.blade_pitch_from_pilot)]
    eq["actuators"] = [(col(*(sp.Symbol(v.name + "_dot") for v in fcs.pitch)), fcs.actuator_rates)]
    main_rotor_force, main_rotor_moment = ac.aircraft().loads["main_rotor"]
    eq["main_rotor_loads"] = [
        (r"\mathbf{F}_{mr}", main_rotor_force),
        (r"\mathbf{M}_{mr}", main_rotor_moment),
    ]
    from derivation import ground_contact as gc

    eq["ground_contact"] = [
        (sp.Symbol("d_1"), gc.depth(1)),
        (gc.F_n[0], gc.normal_force(1)),
        (r"\mathbf{F}_1", gc.point_force_body(1)),
    ]
    R_over_h = sp.Symbol("R_over_h", real=True)
    eq["ground_effect"] = [(R_over_h, dict(ac.stage("kinematics"))[R_over_h])]
    _words = [n.replace("_", " ") for n in ac.load_sources()]
    eq["summed_loads"] = [
        (r"(X, Y, Z)", " + ".join(rf"\mathbf{{F}}_{{\text{{{n}}}}}" for n in _words)),
        (r"(L, M, N)", " + ".join(rf"\mathbf{{M}}_{{\text{{{n}}}}}" for n in _words)),
    ]
    return eq


TEMPLATE = r"""\documentclass[10pt]{article}
\usepackage[a4paper,margin=18mm]{geometry}
\usepackage{lmodern}
\usepackage[T1]{fontenc}
\usepackage{amsmath,amssymb}
\allowdisplaybreaks
\newcommand{\R}[2]{\mathbf{R}_{\text{#1}\leftarrow\text{#2}}}
\newcommand{\bw}{\boldsymbol{\omega}}
\newcommand{\brho}{\boldsymbol{\rho}}
\title{heliflight: the derived equations}
\author{after Padfield, \emph{Helicopter Flight Dynamics}, 2nd ed.\ (2007), Appendix 3A}
\date{}
\begin{document}
\maketitle
\section*{Conventions}
Printed by \texttt{derivation/latex.py} from the sympy objects that \texttt{derivation/generate.py}
emits as code. $\R{a}{b}$ maps components in frame b to components in frame a.
From the docstrings of \texttt{derivation/axes.py} and \texttt{derivation/blade\_kinematics.py}:
@conventions
\section{3A.1 Inertial motion of the aircraft}
Newton and Euler about the cg in body axes,
$M_a(\dot{\mathbf{V}} + \bw\times\mathbf{V}) = \mathbf{F} + M_a\mathbf{g}$ and
$\mathbf{I}\dot{\bw} + \bw\times(\mathbf{I}\bw) = \mathbf{M}$, with the inertia tensor
@3A.1 inertia
Translational equations (\texttt{axes.V\_dot\_body}, split into its terms):
@3A.1 translational
Rotational equations (\texttt{axes.inertia} times \texttt{axes.omega\_dot\_body}, simplified;
the code solves them for $\dot p, \dot q, \dot r$):
@3A.1 rotational
\section{3A.2 Orientation: Euler angles}
Earth to body axes: yaw $\Psi$ about $z$, pitch $\Theta$ about the new $y$, roll $\Phi$ about the
new $x$; $\mathbf{v}_\mathrm{body} = \R{body}{earth}\,\mathbf{v}_\mathrm{earth}$.
@3A.2 body_R_earth
Body rates from Euler-angle rates and back:
@3A.2 body_rates
@3A.2 euler_rates
Position in Earth axes:
@3A.2 position
\section{3A.3 Gravity components}
@3A.3 gravity
\section{3A.4 Blade element velocity and acceleration}
Rotating blade directions in hub components, and the flapped blade axes:
@3A.4 directions
\begin{equation*}
\mathbf{x}_b = \cos\beta\,\mathbf{e}_r + \sin\beta\,\mathbf{e}_n, \quad
\mathbf{y}_b = \mathbf{e}_t, \quad
\mathbf{z}_b = -\sin\beta\,\mathbf{e}_r + \cos\beta\,\mathbf{e}_n \tag{Padfield Sec. 3A.4}
\end{equation*}
@3A.4 blade_R_hub
Element position from the cg in body axes, with the hub at $\mathbf{r}_H$:
@3A.4 hub_position
\begin{equation*}
\brho = \mathbf{r}_H + \R{hub}{body}^{\mathsf{T}}\left(e\,\mathbf{e}_r + r_b\,\mathbf{x}_b\right)
\tag{Padfield Sec. 3A.4}
\end{equation*}
Inertial velocity and acceleration by the transport theorem in the body frame (dots on $\brho$:
rates seen from the body, through $\dot\psi = \Omega$, $\dot\beta$, $\dot\Omega$, $\ddot\beta$),
resolved in blade axes by $\R{blade}{hub}\R{hub}{body}$:
\begin{equation*}
\begin{aligned}
\mathbf{v} &= \mathbf{V} + \bw\times\brho + \dot{\brho} \\
\mathbf{a} &= \dot{\mathbf{V}} + \bw\times\mathbf{V} + \dot{\bw}\times\brho
  + \bw\times(\bw\times\brho) + 2\bw\times\dot{\brho} + \ddot{\brho}
\end{aligned}
\tag{Padfield Sec. 3A.4}
\end{equation*}
Velocity components in blade axes, general case (as in the code):
@3A.4 velocity
\paragraph{Special case, for readability only:} $e = 0$ and $x_{cg} = h_R = \gamma_s = 0$
(centre hinge, hub at the cg, no shaft tilt):
@3A.4 velocity_special
\paragraph{Special case, for readability only:} the normal ($z_b$) acceleration for the same
$e = 0$, $x_{cg} = h_R = \gamma_s = 0$, linearised in the small flap angle $\beta$ (first order
in $\beta$; $\dot\beta$ and $\ddot\beta$ kept as they appear):
@3A.4 a_z_special
\section{3A.5 Hub, hub-wind, no-feathering and tip-path planes}
@3A.5 hub_R_body
Hub-wind axes ($\psi_w = \operatorname{atan2}(v_h, u_h)$), tip-path plane (TPP) and
no-feathering plane (NFP), using $s_\Omega = \pm 1$:
@3A.5 planes
To first order in $\beta_{1c}, \beta_{1s}, \theta_{1c}, \theta_{1s}$:
@3A.5 planes_linear
Writing $\R{TPP}{NFP}$ as the TPP tilt with the NFP flapping
$\beta_{1c,\mathrm{NFP}}, \beta_{1s,\mathrm{NFP}}$ in place of $\beta_{1c}, \beta_{1s}$
(linearised) and solving gives the flapping/feathering equivalence:
@3A.5 equivalence
\section{3.2.1 Main rotor, Level 1}
Derived from the Sec. 3A.4 kinematics in hub axes (conventions.md; displayed here in
hub-wind axes, $\mu_y = 0$, as the book prints them): quasi-steady strip
theory, small flap angles, pitch, inflow and hub rates; $\mu$ of order one; lift, thrust and
flapping to first order, in-plane forces and torque to second order; exact integration over
$0 \le \bar r \le 1$ and the azimuth mean. Derived groups:
@3.2.1 rotor_groups
Thrust (over $\rho(\Omega R)^2\pi R^2$):
@3.2.1 thrust
Torque, with $\delta = \delta_0 + \delta_2 C_T^2$ (over $\rho(\Omega R)^2\pi R^3$);
\textbf{special case for readability only:} axial flight ($\mu = 0$), steady flapping, no hub
rates, uniform inflow (the code uses the general form):
@3.2.1 torque
Multiblade flapping $\mathbf{x} = (\beta_0, \beta_{1c}, \beta_{1s})$ in hub-wind axes,
$\mathbf{x}'' + \mathbf{C}\mathbf{x}' + \mathbf{K}\mathbf{x} = \mathbf{f}$,
$' = d/d\psi$:
@3.2.1 flap
@3.2.1 flap_forcing
Hub moments of the centre springs:
@3.2.1 hub_moments
Uniform inflow by momentum theory (Glauert) with the ground-effect factor
(Padfield Eq.~3.218):
@3.2.1 inflow
\section{3.2.2 Fuselage}
Forces and moments at the cg from each aircraft's data (Padfield Tables 4B.1, 4B.3: cubic
polynomials at $V_{ref}$, $\rho_{ref}$; or tables at $-20, -15, \dots, 20^\circ$, interpolated
linearly). Local air velocity, with the main-rotor downwash $v_d$ down the shaft and the
immersion $I_f$ of the cg in the skewed wake (Sec.~3.2.3 below):
@3.2.2 fuselage_velocity
@3.2.2 fuselage_angles
Small angles ($|\alpha_f|, |\beta_f| \le 20^\circ$, where the data hold):
@3.2.2 fuselage_small
Large angles (hover, sideways and rearward flight; beyond $40^\circ$): each component of the
relative wind on its own projected area (viscous cross-flow), keeping the data's value and slope
at zero angle:
@3.2.2 fuselage_large
The two are blended by a $C^2$ smoothstep of the angles (the rolling moment is zero):
@3.2.2 fuselage_blend
\section{3.2.3 Empennage}
The main-rotor wake: a straight cylinder of radius $R$ leaving the disc with the air's
velocity $(-\mu_x, -\mu_y, \lambda_0 - \mu_z)\Omega R$ in hub axes (wake skew
$\tan\chi = \mu / (\lambda_0 - \mu_z)$). The immersion of a point at $(x, y, z) R$ in hub
axes from the hub, $1 / (1 + \xi^4)$ with $\xi$ its squared distance from the wake's centre
over $R^2$, is
@3.2.3 wake_immersion
Horizontal tailplane at $(-l_{tp}, 0, -h_{tp})$ from the cg, in the downwash $v_{dtp}$:
@3.2.3 tailplane
Vertical fin at $(-l_{fn}, 0, -h_{fn})$, sidewash neglected:
@3.2.3 fin
Normal-force coefficient of either surface:
@3.2.3 normal_force
\section{3.2.2 Tail rotor}
The rotor of Sec.~3.2.1 with the tail rotor's data, no applied cyclic and no twist
(\texttt{derivation/tail\_rotor.py}); hub at $(-l_T, 0, -h_T)$, thrust along $s_\Omega y$,
speed $\Omega_T = g_T\Omega$, hub rates neglected. Hub velocity over $\Omega_T R_T$:
@3.2.2 tail_kinematics
Blades hinged at the centre ($\lambda_\beta^2 = 1$, Lock number
$\gamma_T = \rho c_T a_{0T} R_T^4 / I_{\beta T}$), flapping quasi-steady; the $\delta_3$ hinge
feeds the flapping back into the pitch, $k_3 = \tan\delta_3$:
@3.2.2 tail_pitch
$\mathbf{K}_T \boldsymbol{\beta}_T = \mathbf{f}_T$, solved by Cramer's rule;
\textbf{special case for readability only}: hover (the code keeps $\mu_{xT}, \mu_{yT}, \mu_{zT}$):
@3.2.2 tail_flap
Thrust (hover, as above) and its part on the airframe after fin blockage:
@3.2.2 tail_thrust
\section{3.2.4 Rotor speed, engine and governor}
Drivetrain inertia $I_R$ on the main-rotor shaft, engine lag $\tau_e$, proportional-plus-integral
governor (a stated departure from Padfield's droop governor), gains from the design bandwidth and
damping:
@3.2.4 drivetrain
\section{3.2.5 Flight control system}
Gearing and mixing from the pilot's controls (fractions of travel) to blade-pitch demands, then
first-order actuators with optional rate feedback:
@3.2.5 gearing
@3.2.5 actuators
\section{3.3 The assembled equations of motion}
\texttt{derivation/aircraft.py}: every sub-model delivers its forces and moments at the cg in
body axes; they are summed in this one place and drive the rigid-body equations of Sec.~3A.1.
The main rotor's hub-axis loads, transferred through the shaft tilt and the hub offset:
@3.3 main_rotor_loads
Ground effect (Cheeseman--Bennett factor on the thrust driving $\lambda_0$) from the hub height
above a ground elevation $h_G$:
@3.3 ground_effect
Ground contact (\texttt{derivation/ground\_contact.py}, the project's, not the book's): each
gear point's depth below the ground plane, its spring-damper normal force that pushes only, and
its force in body axes with regularised Coulomb friction ($C_{jk}$ the direction cosines
$\R{body}{Earth}$), shown for point 1:
@3.3 ground_contact
@3.3 summed_loads
\subsection*{One blade in the rotating frame; differential coning}
The flap equation of one blade at azimuth $\psi$ with its own $\beta$
(\texttt{derivation/blades.py}), $\beta'' + C(\psi)\beta' + K(\psi)\beta = f(\psi)$, in hub-wind
axes; the forcing as a \textbf{special case for readability only} (hover, no hub rates,
uniform inflow):
@3.2.1 blade_flap
Differential coning of four blades, $\beta_d = \frac{1}{4}\sum_k (-1)^k \beta_k$: the
$(-1)^k$-weighted sum of the blade equations averaged over azimuth (exact in hover),
$\beta_d'' + C_d\beta_d' + K_d\beta_d = f_d$:
@3.2.1 differential_coning
\subsection*{Lead-lag in multiblade coordinates}
Centre-spring lag (\texttt{derivation/lag.py}): $\zeta$ positive lagging (against the rotation),
lag inertia $I_\beta$, lag spring $K_\zeta$ and damper $C_\zeta$ about the shaft,
$\Omega_p = \Omega'/\Omega$, $\bar r_h'$ the hub yaw acceleration over $\Omega^2$; second order
in the small quantities (chordwise force, Coriolis coupling with the flapping). Groups:
@3.2.1 lag_groups
$\boldsymbol{\zeta} = (\zeta_0, \zeta_{1c}, \zeta_{1s})$,
$\boldsymbol{\zeta}'' + \mathbf{C}_\zeta\boldsymbol{\zeta}' + \mathbf{K}_\zeta\boldsymbol{\zeta}
= \mathbf{f}_\zeta$:
@3.2.1 lag
Forcing, \textbf{special case for readability only}: hover, no hub rates, uniform inflow (the
code uses the general form):
@3.2.1 lag_forcing
Torque the lag restraints transmit (the sense of $C_Q$):
@3.2.1 lag_torque
\subsection*{Dynamic inflow}
Three-state dynamic inflow of Pitt and Peters in Padfield's formulation (mass flow of Peters and
HaQuang), $\mathbf{M}\boldsymbol{\lambda}' + \mathbf{L}^{-1}\boldsymbol{\lambda} =
(k_G C_T, C_L, C_M)$, $\boldsymbol{\lambda} = (\lambda_0, \lambda_{1s}, \lambda_{1c})$, driven by
the aerodynamic hub moments of the lift (over $\rho(\Omega R)^2\pi R^3$; $C_L$ about hub $x$,
starboard side down, $C_M$ about hub $y$, nose up):
@3.2.1 aero_moments
Apparent mass and gain matrix, \textbf{special case for readability only:} hub-wind axes
($\mu_y = 0$); the code rotates $\mathbf{L}$ into hub axes, where
$\tan\frac{\chi}{2}\cos\psi_w = \mu_x/(V_T + |\lambda_0 - \mu_z|)$ and
$\tan\frac{\chi}{2}\sin\psi_w = \mu_y/(V_T + |\lambda_0 - \mu_z|)$ keep it smooth through hover:
@3.2.1 inflow_mass
@3.2.1 inflow_gain
Mass-flow parameters and wake skew ($|\lambda_0 - \mu_z|$: the windmill-brake continuation; the
code adds $10^{-24}$ to $V_T^2$ and to the ground-effect denominator, which matters only where
$V_T = 0$):
@3.2.1 inflow_wake
Time constant of the uniform inflow in hover, thrust held fixed:
@3.2.1 inflow_time_constant
\section{3.4 Level 2: the blade-element rotor}
\texttt{derivation/blade\_element.py}: $N_b$ rigid blades, blade $k$ at
$\psi_k = \psi_R + 2\pi(k-1)/N_b$ with its own flap $\beta_k$ about a hinge at offset $e$;
loads at Gauss--Legendre span stations summed over the blades (no disc averaging). Airspeeds at
the element in blade axes ($U_T$ toward the leading edge, $U_P$ up through the blade; the hub's
motion relative to the air and the Pitt--Peters inflow as the Level 1 rotor sees them),
\textbf{special case for readability only}: $\mu_y = 0$, no hub rates (the code keeps them):
@3.4 be_speeds_special
Pitch, the exact inflow angle, angle of attack and the chordwise section speed (yawed flow: the
radial component is left out):
@3.4 be_angles
Section forces per unit span in blade axes (lift normal to the section flow, drag along it) and
the linear aerodynamics of the Level 1 limit (and of the linear check kernel):
@3.4 be_loads
The Level 2 rotor's sections: lift and drag coefficients from the aircraft file's aerofoil table
(bilinear in $\alpha$ over $360^\circ$ and in the Mach number $M_e$, the speed of sound that of
the ISA temperature at the rotor's density), Prandtl's tip-loss factor on the lift (Glauert's
form, switched by $s_F$, $|\sin\phi|$ kept above $10^{-9}$), and the aerodynamic span from the
root cut-out $r_{cut}$ (from the shaft) to the tip; the section pitching moment enters no load
(blades rigid in pitch):
@3.4 be_table
Element loads in hub axes and their moment about the hub centre:
@3.4 be_hub
Flap equation of each blade about its hinge: the element acceleration along $z_b$ is
$A_0 + A_1 r_b$ (exactly linear in $r_b$), so the inertial moment is exactly
$M_\beta A_0 + I_\beta A_1$; $A_1$ shown to first order in the flap, hub at rest:
@3.4 be_flap
\end{document}
"""


def document() -> str:
    eq = equations()
    eq["conventions"] = conventions(ax, bk)

    def fill(m):
        sec, name = m.group(1), m.group(2)
        return display(eq[name], "Padfield Sec. " + sec.strip()) if sec else eq[name]

    return re.sub(r"^@(3A\.\d |3\.2\.\d |3\.3 |3\.4 )?(\w+)$", fill, TEMPLATE, flags=re.M)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, required=True, help="the .tex file to write")
    args = parser.parse_args(argv)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(document())
    print("wrote", args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
