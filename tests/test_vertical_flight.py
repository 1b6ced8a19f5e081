"""Vertical flight at zero airspeed (speed 0 with a climb rate) and the vortex-ring flag
(heliflight.limits.vortex_ring), against momentum theory's closed form in axial climb."""

import math

import pytest

from heliflight import load_aircraft
from heliflight.trim import TrimError, trim

BO105 = load_aircraft("bo105")


def _v_h(result):
    thrust, rho = result.outputs["main_rotor_thrust"], result.outputs["air_density"]
    return math.sqrt(thrust / (2 * rho * math.pi * BO105.parameter("rotor_radius") ** 2))


@pytest.mark.parametrize("climb", [2.0, 5.0, 10.0, 15.0])
def test_vertical_climb_has_momentum_theorys_induced_velocity(climb):
    """v_i = -V_c / 2 + sqrt((V_c / 2)^2 + v_h^2), v_h at the trim's thrust (Padfield Sec.
    3.2.1); the climb is along the shaft to within the shaft tilt and attitude (cos 5 deg)."""
    result = trim(BO105, 0.0, climb_rate=climb)
    assert result.condition["flight_path_angle"] == pytest.approx(math.pi / 2)
    omega_r = BO105.parameter("nominal_rotor_speed") * BO105.parameter("rotor_radius")
    induced = result.states["uniform_inflow"] * omega_r
    v_h = _v_h(result)
    closed = -climb / 2 + math.sqrt((climb / 2) ** 2 + v_h**2)
    assert induced == pytest.approx(closed, rel=0.01)
    assert not result.flags["vortex_ring"]


def test_climb_needs_more_power_and_descent_less():
    power = [trim(BO105, 0.0, climb_rate=c).outputs["power_required"] for c in (-4, 0, 4, 8)]
    assert power == sorted(power)


def test_descent_in_the_vortex_ring_region_is_flagged():
    shallow = trim(BO105, 0.0, climb_rate=-1.0)
    assert not shallow.flags["vortex_ring"]  # 0.09 v_h: below the region
    deep = trim(BO105, 0.0, climb_rate=-8.0)
    assert deep.flags["vortex_ring"]
    assert deep.flags["descent_over_hover_induced"] == pytest.approx(8.0 / _v_h(deep))
    forward = trim(BO105, 40.0, climb_rate=-5.0)  # swept clear at 40 kt
    assert not forward.flags["vortex_ring"]


def test_a_deep_descent_that_does_not_trim_says_it_is_in_the_vortex_ring():
    with pytest.raises(TrimError, match="vortex-ring"):
        trim(BO105, 0.0, climb_rate=-15.0)


def test_a_climb_faster_than_the_airspeed_is_refused():
    with pytest.raises(ValueError, match="climb_rate"):
        trim(BO105, 2.0, climb_rate=5.0)
