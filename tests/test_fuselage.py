"""Fuselage forces and moments (Padfield Sec. 3.2.2; derivation/fuselage.py, generated/fuselage.py).

Independent references: Padfield's fuselage polynomials typed below from
shared/reference/padfield_aircraft.yaml; the scaling (rho / 1.225)(V / V_ref)^2 of its README;
the documented cross-flow model at large angles; sympy derivatives; linear-interpolation error
bounds for the tabulated form.
"""

import math

import numpy as np
import pytest

from derivation import fuselage as fus
from heliflight.aircraft import load_aircraft
from heliflight.generated.fuselage import fuselage_flow, fuselage_loads, fuselage_loads_tabulated
from heliflight.layout import PARAMETER
from tests.airframe_support import (
    ISA_SEA_LEVEL,
    assert_continuous_at,
    central_jacobian,
    evaluate,
    rotor_in,
    state,
    sympy_jacobian,
)

# Padfield, Helicopter Flight Dynamics 2nd ed., Appendix 4B, Tables 4B.1 (Bo105) and 4B.3 (Puma),
# as transcribed in shared/reference/padfield_aircraft.yaml (padfield_*.fuselage): c0..c3 of
# F(angle) = sum c_k angle^k, angle in rad, F in N or N m at V_ref = 30.48 m/s and 1.225 kg/m^3.
PADFIELD_FUSELAGE = {
    "bo105": {
        "X": (-580.6, -454.0, 6.2, 4648.9),
        "Z": (-51.1, -1202.0, 1515.7, -604.2),
        "M": (-1191.8, 12752.0, 8201.3, -5796.7),
        "Y": (-6.9, -2399.0, -1.7, 12.7),
        "N": (0.0, -10028.0, 0.0, 0.0),
    },
    "puma": {
        "X": (-822.9, 44.5, 911.9, 1663.6),
        "Z": (-458.2, -5693.7, 2077.3, -3958.9),
        "M": (-1065.7, 8745.0, 12473.5, -10033.0),
        "Y": (0.0, -11672.0, 0.0, 0.0),
        "N": (0.0, -24269.2, 0.0, 97619.0),
    },
}
# The Bo105's moment polynomials are read as N ft (docs/validation.md, fuselage moments): the
# file holds them times 0.3048 N m per N ft; the Puma's are read as N m.
MOMENT_UNIT = {"bo105": 0.3048, "puma": 1.0}
V_REF = 30.48  # m/s (100 ft/s)
AIRCRAFT = ("bo105", "lynx", "puma")
ROWS = {"X": 0, "Y": 1, "Z": 2, "L": 3, "M": 4, "N": 5}


def _poly(coefficients, angle):
    return sum(c * angle**k for k, c in enumerate(coefficients))


def _padfield(name, u, v, w, rho=ISA_SEA_LEVEL):
    """Padfield's loads at alpha_f = atan(w/u), beta_f = asin(v/V), times (rho/1.225)(V/V_ref)^2."""
    data = PADFIELD_FUSELAGE[name]
    speed = math.sqrt(u * u + v * v + w * w)
    alpha, beta = math.atan2(w, u), math.asin(v / speed)
    scale = rho / 1.225 * (speed / V_REF) ** 2
    out = np.zeros(6)
    for load in "XZM":
        out[ROWS[load]] = scale * _poly(data[load], alpha)
    for load in "YN":
        out[ROWS[load]] = scale * _poly(data[load], beta)
    out[[ROWS["M"], ROWS["N"]]] *= MOMENT_UNIT[name]
    return out


def _loads(params, x_state, x_rotor, function=fuselage_loads):
    return evaluate(function, 1, x_state, x_rotor, params)


@pytest.fixture(scope="module")
def params():
    return {name: load_aircraft(name).params for name in AIRCRAFT}


@pytest.mark.parametrize("name", ["bo105", "puma"])
def test_small_angles_give_padfields_polynomials(name, params):
    """|alpha_f|, |beta_f| <= 20 deg, alone and together, at several speeds and densities."""
    angles = np.radians(np.linspace(-19.5, 19.5, 27))
    cases = [(a, 0.0) for a in angles] + [(0.0, b) for b in angles]
    cases += [(math.radians(a), math.radians(b)) for a in (-14, 3, 17) for b in (-18, -6, 11)]
    for speed, rho in ((V_REF, 1.225), (20.0, 1.0), (61.0, 0.9)):
        for alpha, beta in cases:
            u = speed * math.cos(beta) * math.cos(alpha)
            v, w = speed * math.sin(beta), speed * math.cos(beta) * math.sin(alpha)
            got = _loads(params[name], state(u, v, w), rotor_in(rho=rho))
            expected = _padfield(name, u, v, w, rho)
            np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_loads_scale_with_density_and_speed_squared_at_all_angles(name, params):
    rng = np.random.default_rng(3)
    for direction in rng.normal(size=(40, 3)):
        direction /= np.linalg.norm(direction)
        base = _loads(params[name], state(*(10.0 * direction)), rotor_in(rho=1.225))
        scaled = _loads(params[name], state(*(35.0 * direction)), rotor_in(rho=0.8))
        np.testing.assert_allclose(scaled, base * (0.8 / 1.225) * 3.5**2, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_finite_on_a_dense_grid_with_and_without_downwash(name, params):
    grid = np.linspace(-40.0, 80.0, 25)  # contains 0
    for x_rotor in (rotor_in(), rotor_in(0.05), rotor_in(0.03, mu_x=0.1, mu_z=-0.01)):
        for u in grid:
            for v in grid:
                for w in grid:
                    assert np.all(np.isfinite(_loads(params[name], state(u, v, w), x_rotor)))


@pytest.mark.parametrize("name", AIRCRAFT)
def test_continuous_through_hover_zero_speed_and_u_zero(name, params):
    directions = [np.eye(3)[i] for i in range(3)] + [np.array([1.0, 1.0, 1.0]) / math.sqrt(3)]
    for inflow in (0.0, 0.05):

        def f(velocity, inflow=inflow):
            return _loads(params[name], state(*velocity), rotor_in(inflow))

        points = [np.zeros(3), np.array([0.0, 0.0, 5.0]), np.array([0.0, 0.0, -5.0])]
        points += [np.array([0.0, 7.0, 0.0]), np.array([-20.0, 0.0, 0.0])]
        for x in points:
            assert_continuous_at(f, x, directions, scale=1e4)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_through_the_blend_and_round_the_circle_no_jumps(name, params):
    """Incidence and sideslip swept through 360 deg at 30 m/s: neighbouring samples 0.05 deg
    apart differ by under 1% of the largest force (moment); a jump between the data, the blend
    and the cross-flow model would show as a step of the size of the loads."""
    angles = np.radians(np.arange(-180.0, 180.0, 0.05))
    for plane in ("incidence", "sideslip"):
        loads = []
        for a in angles:
            c, s = 30.0 * math.cos(a), 30.0 * math.sin(a)
            velocity = (c, 0.0, s) if plane == "incidence" else (c, s, 0.0)
            loads.append(_loads(params[name], state(*velocity), rotor_in()))
        loads = np.array(loads)
        steps = np.max(np.abs(np.diff(loads, axis=0)), axis=0)
        forces, moments = np.max(np.abs(loads[:, :3])), np.max(np.abs(loads[:, 3:]))
        assert np.all(steps[:3] <= 1e-2 * forces) and np.all(steps[3:] <= 1e-2 * moments)


def test_large_angle_model_in_hover_downwash(params):
    """Hover, u = v = w = 0: the fuselage sits in the downwash k_f lambda_0 Omega R, down the
    shaft, and carries the documented cross-flow loads (the plan-area drag Z_90 a download)."""
    bo105 = load_aircraft("bo105")
    # the shipped files have no downwash (Padfield's data define none): the documented option
    estimate = bo105.with_parameters(fuselage_downwash_factor=1.289)
    p, value = estimate.params, estimate.parameter
    inflow, omega = 0.05, 44.4
    x_rotor = rotor_in(inflow, omega=omega)
    flow = evaluate(fuselage_flow, 1, state(), x_rotor, p, size=8)
    downwash = value("fuselage_downwash_factor") * inflow * omega * value("rotor_radius")
    # the cg lies 0.16 m off the shaft axis in hub axes: immersion 1 - 1e-12
    assert flow[5] == pytest.approx(downwash, rel=1e-9) and flow[6] == pytest.approx(1.0)
    tilt, downwash = value("shaft_tilt"), flow[5]
    u, w = downwash * math.sin(tilt), -downwash * math.cos(tilt)
    scale = 1.0 / V_REF**2  # rho = rho_ref
    z0, z1 = value("fuselage_z_force_c0"), value("fuselage_z_force_c1")
    z_90, x_p = value("fuselage_vertical_drag"), value("fuselage_plan_centre_forward")
    m0, m1 = value("fuselage_pitching_moment_c0"), value("fuselage_pitching_moment_c1")
    expected_z = scale * (z0 * u * abs(u) + z1 * u * w - z_90 * w * abs(w))
    expected_m = scale * (m0 * u * abs(u) + m1 * u * w + x_p * z_90 * w * abs(w))
    got = _loads(p, state(), x_rotor)
    assert got[2] == pytest.approx(expected_z, rel=1e-12) and got[2] > 0.0  # a download
    assert got[4] == pytest.approx(expected_m, rel=1e-12)
    assert got[0] == pytest.approx(value("fuselage_x_force_c0") * u * abs(u) * scale, rel=1e-12)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_downwash_leaves_the_fuselage_as_the_wake_skew_tends_to_90_deg(name, params):
    p = params[name]
    inflow, previous = 0.04, np.inf
    for tan_chi in (0.0, 1.0, 2.0, 4.0, 8.0, 16.0, 64.0, 256.0):
        x_rotor = rotor_in(inflow, mu_x=tan_chi * inflow)
        downwash = evaluate(fuselage_flow, 1, state(20.0), x_rotor, p, size=8)[5]
        assert downwash <= previous
        previous = downwash
    assert previous < 1e-6  # m/s; 1 / (1 + xi^4) falls as tan(chi)^-8
    at_high_speed = _loads(p, state(60.0, 2.0, 3.0), rotor_in(inflow, mu_x=256 * inflow))
    without = _loads(p, state(60.0, 2.0, 3.0), rotor_in(0.0))
    np.testing.assert_allclose(at_high_speed, without, rtol=1e-9)


@pytest.mark.parametrize("inflow", [0.05, 0.0])
def test_derivatives_exist_at_hover_and_match_finite_differences(inflow, params):
    """sympy's derivatives of fuselage.loads at u = v = w = 0 (with and without downwash) are
    finite and equal central differences of the emitted function."""
    p, x_state, x_rotor = params["bo105"], state(), rotor_in(inflow)
    variables = ("u", "v", "w", "lambda_0", "mu_x", "mu_z")
    exact = sympy_jacobian(fus.loads, x_state, x_rotor, p, variables)
    assert np.all(np.isfinite(exact))
    numeric = central_jacobian(
        lambda xs, xr: _loads(p, xs, xr), x_state, x_rotor, variables, (1e-4,) * 3 + (1e-6,) * 3
    )
    # atol: the differences' truncation error at zero airspeed, where the loads are quadratic
    np.testing.assert_allclose(numeric, exact, rtol=1e-6, atol=1e-3)


def _tabulated_params(base):
    """Tables sampled from the Bo105 polynomials at -20, -15, ..., 20 deg."""
    p = base.copy()
    words = {"X": "x_force", "Z": "z_force", "M": "pitching_moment"}
    words |= {"Y": "y_force", "N": "yawing_moment"}
    for load, word in words.items():
        for deg in range(-20, 21, 5):
            where = "minus_" if deg < 0 else "plus_" if deg else ""
            name = f"fuselage_{word}_table_at_{where}{abs(deg)}_deg"
            unit = MOMENT_UNIT["bo105"] if load in "MN" else 1.0
            value = unit * _poly(PADFIELD_FUSELAGE["bo105"][load], math.radians(deg))
            p[PARAMETER.index[name]] = value
    return p


def test_tabulated_form_reproduces_the_polynomial_it_was_sampled_from(params):
    """At the nodes exactly; between them within the linear-interpolation bound
    (h^2 / 8) max|F''| (h = 5 deg), here at V_ref and sea level."""
    p = _tabulated_params(params["bo105"])
    h = math.radians(5.0)
    for deg in np.arange(-20.0, 20.01, 0.5):
        a = math.radians(deg)
        for plane in ("incidence", "sideslip"):
            c, s = V_REF * math.cos(a), V_REF * math.sin(a)
            x_state = state(c, 0.0, s) if plane == "incidence" else state(c, s, 0.0)
            table = _loads(p, x_state, rotor_in(), fuselage_loads_tabulated)
            poly = _loads(p, x_state, rotor_in())
            for load in "XZM" if plane == "incidence" else "YN":
                c2, c3 = PADFIELD_FUSELAGE["bo105"][load][2:]
                if load in "MN":
                    c2, c3 = c2 * MOMENT_UNIT["bo105"], c3 * MOMENT_UNIT["bo105"]
                bound = h**2 / 8 * (2 * abs(c2) + 6 * abs(c3) * math.radians(20)) + 1e-9
                if deg % 5 == 0:
                    bound = 1e-9 * max(1.0, abs(poly[ROWS[load]]))
                assert abs(table[ROWS[load]] - poly[ROWS[load]]) <= bound, (plane, deg, load)
