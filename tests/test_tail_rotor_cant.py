"""Tail-rotor cant (derivation/tail_rotor.py): the hub axes turned about body x by Gamma_T. Cant 0
is the uncanted tail rotor; at a cant the thrust has the closed-form components
T (0, cos Gamma_T, -sin Gamma_T) and moments r_T x F about the cg, and the tail rotor sees the
body velocity in its turned axes."""

import numpy as np
import pytest

from heliflight import load_aircraft
from heliflight.model import evaluate, state_vector

COLLECTIVE = 0.2


def _tail(aircraft, **velocity):
    state = dict(
        rotor_speed=aircraft.parameter("nominal_rotor_speed"),
        tail_rotor_inflow=0.05,
        tail_rotor_collective=COLLECTIVE,
        uniform_inflow=0.05,
        **velocity,
    )
    result = evaluate(aircraft, state_vector(state), dict(tail_rotor_collective=COLLECTIVE))
    return result.outputs["tail_rotor_thrust"], result.loads["tail_rotor"]


@pytest.mark.parametrize("name", ["bo105", "uh60a"])
@pytest.mark.parametrize("cant_deg", [0.0, 20.0, -15.0])
def test_thrust_components_and_moments_follow_the_cant(name, cant_deg):
    aircraft = load_aircraft(name).with_parameters(tail_rotor_cant=np.radians(cant_deg))
    thrust, load = _tail(aircraft)
    cant = np.radians(cant_deg)
    force = thrust * np.array([0.0, np.cos(cant), -np.sin(cant)])
    arm = np.array(
        [-aircraft.parameter("tail_rotor_arm"), 0, -aircraft.parameter("tail_rotor_height")]
    )
    moment = np.cross(arm, force)
    got = [load[k] for k in ("X", "Y", "Z", "L", "M", "N")]
    assert got == pytest.approx([*force, *moment], rel=1e-12, abs=1e-9 * abs(thrust))
    assert thrust > 0


@pytest.mark.parametrize("cant_deg", [20.0, -15.0])
def test_hover_thrust_does_not_depend_on_the_cant(cant_deg):
    """With no body motion the tail rotor sees still air in any axes: the same thrust."""
    uncanted = load_aircraft("uh60a").with_parameters(tail_rotor_cant=0.0)
    canted = uncanted.with_parameters(tail_rotor_cant=np.radians(cant_deg))
    assert _tail(canted)[0] == pytest.approx(_tail(uncanted)[0], rel=1e-13)


def test_the_tail_rotor_sees_the_velocity_in_its_canted_axes():
    """The thrust depends on the velocity along the thrust direction n_T = (0, cos Gamma,
    -sin Gamma) and on the in-plane speed only: a vertical velocity w at a cant of 20 deg gives
    the thrust of the uncanted rotor in v = w . n_T = -w sin Gamma and u = |w| cos Gamma."""
    cant = np.radians(20.0)
    canted = load_aircraft("uh60a").with_parameters(tail_rotor_cant=cant)
    uncanted = canted.with_parameters(tail_rotor_cant=0.0)
    w = -6.0  # body z velocity (up)
    axial = w * -np.sin(cant)  # along the thrust direction n_T
    in_plane = abs(w) * np.cos(cant)  # the rest, in the rotor plane
    thrust_canted = _tail(canted, vertical_velocity=w)[0]
    # Uncanted: n_T = +y_body, the plane is x-z: v along n_T, u in the plane.
    thrust_uncanted = _tail(uncanted, lateral_velocity=axial, forward_velocity=in_plane)[0]
    assert thrust_canted == pytest.approx(thrust_uncanted, rel=1e-12)
    assert thrust_canted != pytest.approx(_tail(canted)[0], rel=1e-3)


def test_shipped_aircraft_cant():
    assert load_aircraft("uh60a").parameter("tail_rotor_cant") == pytest.approx(np.radians(20.0))
    for name in ("bo105", "lynx", "puma"):
        assert load_aircraft(name).parameter("tail_rotor_cant") == 0.0
