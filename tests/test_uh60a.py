"""The UH-60A aircraft file (NASA TM-85890 GenHel public configuration, uh60a.yaml in
shared/reference): its values against the source's, the cg-relative distances from the stations
and waterlines, and trims of the articulated rotor with hinge offset that converge to plausible
flapping."""

import math

import numpy as np
import pytest

from heliflight import load_aircraft
from heliflight.generated.rotor import rotor_groups
from heliflight.rotor import ROTOR_INPUT
from heliflight.trim import trim

UH60A = load_aircraft("uh60a")
INCH = 0.0254
SEA_LEVEL_DENSITY = 1.225  # kg/m^3, the density of the Lock numbers (estimate, stated in the file)
# NASA TM-85890 Tables 1-2 as transcribed in shared/reference/uh60a.yaml (SI where converted).
SOURCE = {
    "mass": {"value": 7439.0},
    "cg": {"station_in": 360.4, "waterline_in": 247.2},
    "main_rotor": {
        "radius": {"value": 8.178},
        "lock_number": 8.1936,
        "hinge_offset_over_R": 0.04659,
        "twist": {"value": -0.3142},
        "solidity": 0.0821,
        "shaft_tilt_forward": {"value": 0.05236},
        "hub": {"station_in": 341.2, "waterline_in": 315.0},
    },
    "tail_rotor": {
        "omega": {"value": 124.62},
        "lock_number": 3.3783,
        "solidity": 0.1875,
        "hub": {"station_in": 732.0, "waterline_in": 324.7},
        "cant": {"value": 20.0},
    },
    "derived_geometry": {
        "tail_rotor_arm": {"value": 9.44},
        "main_hub_above_cg": {"value": 1.722},
        "tail_hub_above_cg": {"value": 1.969},
    },
}


@pytest.fixture(scope="module")
def source():
    return SOURCE


def test_values_are_the_sources(source):
    rotor, tail = source["main_rotor"], source["tail_rotor"]
    p = UH60A.parameter
    assert p("mass") == source["mass"]["value"]
    assert p("rotor_radius") == rotor["radius"]["value"]
    assert p("hinge_offset") == pytest.approx(
        rotor["hinge_offset_over_R"] * p("rotor_radius"), 1e-4
    )
    assert p("hub_stiffness") == 0.0  # articulated
    assert p("blade_twist") == pytest.approx(rotor["twist"]["value"], abs=1e-4)
    assert p("shaft_tilt") == pytest.approx(rotor["shaft_tilt_forward"]["value"], abs=1e-5)
    assert p("tail_rotor_cant") == pytest.approx(math.radians(tail["cant"]["value"]))
    assert p("tail_rotor_gear_ratio") * p("nominal_rotor_speed") == pytest.approx(
        tail["omega"]["value"], rel=1e-4
    )
    solidity = p("blade_count") * p("blade_chord") / (math.pi * p("rotor_radius"))
    assert solidity == pytest.approx(rotor["solidity"], rel=1e-3)
    tail_solidity = (
        p("tail_rotor_blade_count") * p("tail_rotor_chord") / (math.pi * p("tail_rotor_radius"))
    )
    assert tail_solidity == pytest.approx(tail["solidity"], rel=1e-3)


def test_lock_numbers_and_flap_frequency(source):
    """I_beta comes from the Lock number: the emitted gamma at sea level is the source's; the
    uniform-blade M_beta gives lambda_beta^2 = 1 + 3 e / (2 (R - e)) with no spring."""
    groups = np.empty(4)
    rotor_in = ROTOR_INPUT.vector(
        {"rotor_speed": UH60A.parameter("nominal_rotor_speed"), "air_density": SEA_LEVEL_DENSITY}
    )
    rotor_groups(rotor_in, UH60A.params, groups)
    assert groups[0] == pytest.approx(source["main_rotor"]["lock_number"], rel=1e-4)
    e, radius = UH60A.parameter("hinge_offset"), UH60A.parameter("rotor_radius")
    assert groups[2] == pytest.approx(1 + 1.5 * e / (radius - e), rel=1e-4)
    p = UH60A.parameter
    lock_tail = (
        SEA_LEVEL_DENSITY
        * p("tail_rotor_chord")
        * p("tail_rotor_lift_curve_slope")
        * p("tail_rotor_radius") ** 4
        / p("tail_rotor_flap_inertia")
    )
    assert lock_tail == pytest.approx(source["tail_rotor"]["lock_number"], rel=1e-3)


def test_distances_from_the_cg_follow_the_stations_and_waterlines(source):
    """Stations grow aft and waterlines up: x_cg = (STA_hub - STA_cg), h_R = WL_hub - WL_cg,
    l_T = STA_tail - STA_cg, h_T = WL_tail - WL_cg, in inches times 0.0254; the source's own
    derived distances agree."""
    cg, hub, tail = source["cg"], source["main_rotor"]["hub"], source["tail_rotor"]["hub"]
    p = UH60A.parameter
    assert p("cg_forward_of_hub") == pytest.approx(
        (hub["station_in"] - cg["station_in"]) * INCH, abs=1e-4
    )
    assert p("hub_height") == pytest.approx(
        (hub["waterline_in"] - cg["waterline_in"]) * INCH, abs=1e-4
    )
    assert p("tail_rotor_arm") == pytest.approx(
        (tail["station_in"] - cg["station_in"]) * INCH, abs=1e-4
    )
    assert p("tail_rotor_height") == pytest.approx(
        (tail["waterline_in"] - cg["waterline_in"]) * INCH, abs=1e-4
    )
    derived = source["derived_geometry"]
    assert p("tail_rotor_arm") == pytest.approx(derived["tail_rotor_arm"]["value"], abs=1e-2)
    assert p("hub_height") == pytest.approx(derived["main_hub_above_cg"]["value"], abs=1e-3)
    assert p("tail_rotor_height") == pytest.approx(derived["tail_hub_above_cg"]["value"], abs=1e-3)


def test_every_estimate_is_labelled():
    for name, entry in UH60A.entries.items():
        assert entry.source, name
    estimates = [n for n, e in UH60A.entries.items() if e.source.startswith("estimate:")]
    for name in ("blade_mass_moment", "profile_drag", "tailplane_area", "engine_power_available"):
        assert name in estimates


@pytest.mark.parametrize("speed_kt", [0.0, 60.0, 120.0])
def test_trim_converges_with_plausible_attitudes_and_flapping(speed_kt):
    """Plausible for a 7.4 t articulated helicopter: pitch within -6..+8 deg, roll within 4 deg,
    coning 1-6 deg (gamma / 8 of the 3/4-radius pitch minus the inflow's, over lambda_beta^2),
    cyclic flapping within 5 deg relative to the shaft, the tail rotor pushing to starboard, the
    controls inside their travel and the power below the engines'."""
    result = trim(UH60A, speed_kt)
    s, c, out = result.states, result.controls, result.outputs
    assert result.converged and not result.flags["beyond_travel"]
    assert -6 < math.degrees(s["pitch_attitude"]) < 8
    assert abs(math.degrees(s["roll_attitude"])) < 4
    assert 1 < math.degrees(s["coning"]) < 6
    for name in ("longitudinal_flapping", "lateral_flapping"):
        assert abs(math.degrees(s[name])) < 5
    assert c["tail_rotor_collective"] > 0
    assert 0 < out["power_required"] < out["power_available"]
    if speed_kt == 120.0:  # forward cyclic grows with speed
        assert c["longitudinal_cyclic"] < trim(UH60A, 0.0).controls["longitudinal_cyclic"]
