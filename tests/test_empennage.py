"""Horizontal tailplane and vertical fin (Padfield Sec. 3.2.3; derivation/empennage.py).

Independent references: the lifting-surface formulas 0.5 rho V^2 S a alpha typed from
shared/reference/padfield_aircraft.yaml (Tables 4B.1, 4B.3), rigid-body kinematics of a point
(V + omega x r), the flat-plate normal force, the wake geometry computed here with numpy, and
sympy derivatives.
"""

import math

import numpy as np
import pytest

from derivation import empennage as emp
from heliflight.aircraft import load_aircraft
from heliflight.generated.empennage import empennage_flow, empennage_loads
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

# Padfield Appendix 4B via shared/reference/padfield_aircraft.yaml: area [m^2], lift slope
# [1/rad], cubic factor [1/rad^2] of C_L = a (alpha + c alpha^3), incidence [rad], arm [m].
# Arms are Padfield's from the reference point under the hub plus x_cg (the cg's position from
# it); the fin incidence is the source's beta_fn0 with the sign of heliflight's convention,
# Y = -q S a (beta_0fn + beta) against the source's Y = q S a (beta_fn0 - beta).
X_CG = {"bo105": 0.0800, "puma": 0.0375}
TAILPLANE = {
    "bo105": (0.803, 3.262, 0.0, 0.0698, 4.56 + X_CG["bo105"]),  # Table 4B.1
    # Table 4B.3: C_L = 3.7 (alpha - 3.92 alpha^3)
    "puma": (1.34, 3.7, -3.92, -0.0262, 9.0 + X_CG["puma"]),
}
FIN = {"bo105": (0.805, 2.704, -0.08116, 5.416 + X_CG["bo105"])}  # Table 4B.1
AIRCRAFT = ("bo105", "lynx", "puma")


@pytest.fixture(scope="module")
def aircraft():
    return {name: load_aircraft(name) for name in AIRCRAFT}


def _loads(params, x_state, x_rotor):
    """(tailplane X..N, fin X..N)."""
    return evaluate(empennage_loads, 2, x_state, x_rotor, params)


@pytest.mark.parametrize("name", ["bo105", "puma"])
def test_tailplane_lift_at_small_angles_and_its_moment_arm(name, aircraft):
    area, slope, cubic, incidence, arm = TAILPLANE[name]
    p = aircraft[name].params
    for speed, rho in ((30.0, ISA_SEA_LEVEL), (55.0, 0.9)):
        for deg in np.linspace(-15.0, 15.0, 13):
            a = math.radians(deg)
            got = _loads(p, state(speed * math.cos(a), 0.0, speed * math.sin(a)), rotor_in(rho=rho))
            alpha = incidence + a
            lift = 0.5 * rho * speed**2 * area * slope * (alpha + cubic * alpha**3)
            np.testing.assert_allclose(got[:6], [0, 0, -lift, 0, -arm * lift, 0], atol=1e-9)
            # lift up (Z < 0) at the tail pitches the nose down: M = l_tp Z_tp
            assert got[4] == pytest.approx(arm * got[2], rel=1e-12)


def test_tailplane_sees_the_pitch_rate_at_its_arm_and_height(aircraft):
    area, slope, _, incidence, arm = TAILPLANE["bo105"]
    p, height = aircraft["bo105"].params, aircraft["bo105"].parameter("tailplane_height")
    u, w, q = 40.0, 1.5, 0.3
    # V + omega x r at r = (-l_tp, 0, -h_tp): u - q h_tp, w + q l_tp
    u_tp, w_tp = u - q * height, w + q * arm
    alpha = incidence + math.atan2(w_tp, u_tp)
    lift = 0.5 * ISA_SEA_LEVEL * (u_tp**2 + w_tp**2) * area * slope * alpha
    got = _loads(p, state(u, 0.0, w, q=q), rotor_in())
    assert got[2] == pytest.approx(-lift, rel=1e-12)
    assert got[4] < _loads(p, state(u, 0.0, w), rotor_in())[4]  # pitch damping, M_q < 0


@pytest.mark.parametrize("name", AIRCRAFT)
def test_fin_side_force_at_small_sideslip_and_its_moments(name, aircraft):
    value = aircraft[name].parameter
    area, slope, incidence = (
        value(n) for n in ("fin_area", "fin_lift_curve_slope", "fin_incidence")
    )
    if name in FIN:  # the file's values are Padfield's, converted as stated above
        assert (area, slope, incidence, value("fin_arm")) == pytest.approx(FIN[name], abs=1e-12)
    arm, height = value("fin_arm"), value("fin_height")
    speed = 35.0
    for deg in np.linspace(-12.0, 12.0, 9):
        b = math.radians(deg)
        got = _loads(
            aircraft[name].params, state(speed * math.cos(b), speed * math.sin(b)), rotor_in()
        )
        side = -0.5 * ISA_SEA_LEVEL * speed**2 * area * slope * (incidence + b)
        # Y at r = (-l_fn, 0, -h_fn): L = h_fn Y, N = -l_fn Y
        np.testing.assert_allclose(got[6:], [0, side, 0, height * side, 0, -arm * side], atol=1e-9)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_fin_is_restoring_in_sideslip_and_damps_yaw_rate(name, aircraft):
    p = aircraft[name].params.copy()

    def fin_yaw(v=0.0, r=0.0):
        return _loads(p, state(30.0, v, 0.0, r=r), rotor_in())[11]

    for v in (0.5, 2.0, 5.0):  # sideslip to starboard: the nose turns into it (weathercock)
        assert fin_yaw(v) > fin_yaw(0.0) > fin_yaw(-v)
    assert fin_yaw(r=0.2) < fin_yaw() < fin_yaw(r=-0.2)  # yaw damping, N_r < 0
    p[PARAMETER.index["fin_incidence"]] = 0.0  # without incidence: N > 0 for v > 0
    assert fin_yaw(2.0) > 0.0 and fin_yaw(0.0) == 0.0 and fin_yaw(-2.0) < 0.0


def test_flat_plate_normal_force_at_90_deg(aircraft):
    """Flow straight down onto the tailplane (climb, no downwash): the normal force of a flat
    plate, C_N90 q S cos(alpha_0) down; straight from the side onto the fin: C_N90 q S."""
    value = aircraft["bo105"].parameter
    p, climb, drift = aircraft["bo105"].params, -12.0, 9.0
    got = _loads(p, state(0.0, drift, climb), rotor_in())
    q_tp, q_fn = 0.5 * ISA_SEA_LEVEL * climb**2, 0.5 * ISA_SEA_LEVEL * drift**2
    plate_tp, plate_fn = (
        value("tailplane_flat_plate_coefficient"),
        value("fin_flat_plate_coefficient"),
    )
    download = q_tp * value("tailplane_area") * plate_tp * math.cos(value("tailplane_incidence"))
    side = -q_fn * value("fin_area") * plate_fn * math.cos(value("fin_incidence"))
    assert got[2] == pytest.approx(download, rel=1e-9) and got[7] == pytest.approx(side, rel=1e-9)


def _hub_coordinates(value, x, z):
    """A point at (x, 0, z) from the cg in body axes, in hub axes from the hub: the hub is at
    (-x_cg, 0, -h_R) and the shaft is tilted forward by gamma_s (a rotation about y)."""
    g, dx, dz = value("shaft_tilt"), x + value("cg_forward_of_hub"), z + value("hub_height")
    return dx * math.cos(g) + dz * math.sin(g), -dx * math.sin(g) + dz * math.cos(g)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_tailplane_downwash_follows_the_skewed_wake(name, aircraft):
    """The wake leaves the disc at the wake skew chi, tan(chi) = mu / lambda_w: its centre is
    over the tailplane when tan(chi) = -x / z (hub axes), the immersion is 1 / (1 + xi^4) with xi
    the squared distance from that centre over R^2, and it vanishes as chi tends to 90 deg."""
    value = aircraft[name].parameter
    p, radius, omega = aircraft[name].params, value("rotor_radius"), 35.0
    x, z = _hub_coordinates(value, -value("tailplane_arm"), -value("tailplane_height"))
    inflow = 0.04
    for tan_chi in (0.0, 0.5, -x / z, 3.0, 10.0, 100.0):
        flow = evaluate(
            empennage_flow, 1, state(), rotor_in(inflow, tan_chi * inflow, omega=omega), p
        )
        xi = ((x + z * tan_chi) / radius) ** 2
        immersion = 1.0 / (1.0 + xi**4)
        assert flow[3] == pytest.approx(immersion, rel=1e-9, abs=1e-15)
        downwash = value("tailplane_downwash_factor") * inflow * omega * radius * immersion
        assert flow[2] == pytest.approx(downwash, rel=1e-9, abs=1e-12)
    assert flow[3] < 1e-8  # tan(chi) = 100


@pytest.mark.parametrize("name", AIRCRAFT)
def test_finite_on_a_dense_grid_with_rates_and_downwash(name, aircraft):
    p, grid = aircraft[name].params, np.linspace(-40.0, 80.0, 25)  # contains 0
    rates = ((0.0, 0.0, 0.0), (0.4, -0.3, 0.5))
    for x_rotor in (rotor_in(), rotor_in(0.05), rotor_in(0.03, mu_x=0.1, mu_z=-0.01)):
        for u in grid:
            for v in grid:
                for w in grid:
                    for rate in rates:
                        assert np.all(np.isfinite(_loads(p, state(u, v, w, *rate), x_rotor)))


@pytest.mark.parametrize("name", AIRCRAFT)
def test_continuous_through_hover_zero_speed_and_u_zero(name, aircraft):
    p = aircraft[name].params
    directions = [np.eye(6)[i] for i in range(6)] + [np.ones(6) / math.sqrt(6)]
    for inflow in (0.0, 0.05):

        def f(motion, inflow=inflow):
            return _loads(p, state(*motion), rotor_in(inflow))

        points = [np.zeros(6), np.array([0.0, 0.0, 5.0, 0, 0, 0])]
        points += [np.array([0.0, 0.0, -5.0, 0, 0, 0]), np.array([0.0, 6.0, 0.0, 0, 0, 0])]
        points += [np.array([-20.0, 0.0, 0.0, 0, 0, 0])]
        for x in points:
            assert_continuous_at(f, x, directions, scale=1e4)


@pytest.mark.parametrize("inflow", [0.05, 0.0])
def test_derivatives_exist_at_hover_and_match_finite_differences(inflow, aircraft):
    """sympy's derivatives of the tailplane and fin loads at u = v = w = p = q = r = 0 are
    finite and equal central differences of the emitted function."""
    p, x_state, x_rotor = aircraft["bo105"].params, state(), rotor_in(inflow)
    variables = ("u", "v", "w", "p", "q", "r", "lambda_0", "mu_x")
    exact = sympy_jacobian(
        emp.tailplane_loads.col_join(emp.fin_loads), x_state, x_rotor, p, variables
    )
    assert np.all(np.isfinite(exact))
    numeric = central_jacobian(
        lambda xs, xr: _loads(p, xs, xr), x_state, x_rotor, variables, (1e-4,) * 6 + (1e-6,) * 2
    )
    # atol: the differences' truncation error at zero airspeed, where the loads are quadratic
    np.testing.assert_allclose(numeric, exact, rtol=1e-6, atol=1e-3)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_at_high_speed_the_tailplane_is_out_of_the_wake(name, aircraft):
    """mu = 0.35, lambda_0 = 0.01 (tan chi = 35): the wake passes above the tailplane, whose
    immersion is below 1e-4 (the Lynx's tailplane, only 0.27 m below the disc, leaves last), so
    that its loads are those without downwash to that fraction."""
    p, inflow = aircraft[name].params, 0.01
    motion = state(75.0, 1.0, 4.0, q=0.05)
    flow = evaluate(empennage_flow, 1, motion, rotor_in(inflow, mu_x=0.35), p)
    assert flow[3] < 1e-4
    high_speed = _loads(p, motion, rotor_in(inflow, mu_x=0.35))
    np.testing.assert_allclose(high_speed, _loads(p, motion, rotor_in()), rtol=1e-4, atol=1e-9)
