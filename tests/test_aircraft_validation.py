"""Aircraft-file validation (issue 13): physical ranges, derived groups, units as published,
one-line messages for every malformed file, and a property test over mutated files."""

import math
import re
import warnings

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from heliflight import AircraftFileError, load_aircraft
from heliflight.aircraft import AIRCRAFT_DIR
from heliflight.errors import AircraftWarning
from heliflight.layout import PARAMETER

GOOD = (AIRCRAFT_DIR / "bo105.toml").read_text()
LINE = re.compile(
    r"^(?P<name>\w+) = \{ value = (?P<value>[^,]+), unit = \"(?P<unit>[^\"]+)\"", re.M
)


def _with_value(name, value, unit=None):
    """The Bo105 file with one parameter's value (and unit) replaced."""
    match = next(m for m in LINE.finditer(GOOD) if m["name"] == name)
    unit = unit or match["unit"]
    line = f'{name} = {{ value = {value}, unit = "{unit}"'
    return GOOD[: match.start()] + line + GOOD[match.end() :]


def _load_text(tmp_path, text, name="mutated.toml"):
    path = tmp_path / name
    path.write_text(text) if isinstance(text, str) else path.write_bytes(text)
    return load_aircraft(path)


def test_shipped_aircraft_load_without_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for name in ("bo105", "lynx", "puma"):
            load_aircraft(name)


# The rows: values that were accepted or raised tracebacks, each now one line naming the
# field and the range expected.
IMPOSSIBLE = [
    ("blade_chord", "1e-300", "parameters.blade_chord", "expected [0.001, 5] m"),
    ("blade_chord", "1e300", "parameters.blade_chord", "expected [0.001, 5] m"),
    ("rotor_radius", "1e-300", "parameters.rotor_radius", "expected [0.1, 50] m"),
    ("mass", "1e300", "parameters.mass", "expected [10, 200000] kg"),
    ("blade_twist", "6.0", "parameters.blade_twist", "[-45, 45] deg"),
    ("blade_count", "0.5", "parameters.blade_count", "whole number"),
    ("blade_count", "2.5", "parameters.blade_count", "whole number"),
    ("blade_count", "1", "parameters.blade_count", "expected [2, 20]"),
    ("tail_rotor_blade_count", "3.5", "parameters.tail_rotor_blade_count", "whole number"),
    ("hub_height", "-50.0", "parameters.hub_height", "expected [0, 10] m"),
    ("tail_rotor_arm", "-6.0", "parameters.tail_rotor_arm", "expected [0, 50] m"),
    ("shaft_tilt", "720.0", "parameters.shaft_tilt", "[-20, 20] deg"),
    ("fuselage_x_force_c0", "1e300", "parameters.fuselage_x_force_c0", "expected [-1e+12"),
    ("roll_yaw_product_of_inertia", "1e200", "roll_yaw_product_of_inertia", "[-1e+08, 1e+08]"),
    ("roll_yaw_product_of_inertia", "-2500", "roll_yaw_product_of_inertia", "I_xz^2 < I_xx"),
    ("nominal_rotor_speed", "80.0", "derived tip Mach number", "expected [0.05, 0.99]"),
    ("blade_flap_inertia", "1.0", "derived Lock number", "expected [0.5, 50]"),
    ("hub_stiffness", "3e6", "derived flap-frequency ratio", "expected [1, 2] per rev"),
    ("tail_rotor_radius", "6.0", "tail-rotor", "expected"),
    ("blade_chord", "2.0", "derived solidity", "expected [0.005, 0.5]"),
]


@pytest.mark.parametrize(("name", "value", "field", "expected"), IMPOSSIBLE)
def test_impossible_values_fail_in_one_line_with_the_range(tmp_path, name, value, field, expected):
    with pytest.raises(AircraftFileError) as error:
        _load_text(tmp_path, _with_value(name, value))
    message = str(error.value)
    assert "\n" not in message and "mutated.toml" in message
    assert field in message and expected in message, message


UNUSUAL = [
    ("blade_count", "9", "parameters.blade_count", "usual [2, 8]"),
    ("blade_twist", "-0.4", "parameters.blade_twist", "usual [-0.349066, 0.0872665] rad"),
    ("mass", "8000", "derived disc loading", "usual [100, 1000] N/m^2"),
    ("profile_drag", "0.03", "parameters.profile_drag", "usual [0.005, 0.02]"),
]


@pytest.mark.parametrize(("name", "value", "field", "expected"), UNUSUAL)
def test_unusual_values_load_with_a_warning(tmp_path, name, value, field, expected):
    with pytest.warns(AircraftWarning) as record:
        aircraft = _load_text(tmp_path, _with_value(name, value))
    assert aircraft.parameter(name) == pytest.approx(float(value))
    messages = [str(w.message) for w in record]
    assert any(field in m and expected in m for m in messages), messages


def test_a_misspelt_key_names_the_nearest_valid_names_not_the_whole_list(tmp_path):
    text = GOOD.replace("blade_chord =", "blade_cord =")
    with pytest.raises(AircraftFileError) as error:
        _load_text(tmp_path, text)
    message = str(error.value)
    assert "did you mean blade_chord" in message and len(message) < 300


def test_unknown_aircraft_names_the_nearest_shipped_ones():
    with pytest.raises(AircraftFileError) as error:
        load_aircraft("bo015")
    assert "nearest: bo105" in str(error.value) and "\n" not in str(error.value)


@pytest.mark.parametrize(
    ("content", "expected"),
    [
        (b'[aircraft]\nname = "\xff\xfe"\n', "not UTF-8"),
        ("x = " + "[" * 5000 + "]" * 5000 + "\n", "not valid TOML"),
        ("x = " + "{a = " * 2000 + "1" + "}" * 2000 + "\n", "not valid TOML"),
        (GOOD.replace("value = 2200.0", "value = " + "9" * 400, 1), "finite number"),
        (GOOD.replace("value = 2200.0", "value = nan", 1), "finite number"),
        (GOOD.replace("value = 2200.0", "value = inf", 1), "finite number"),
        (GOOD.replace('name = "Bo105"', 'name = "Bo105\\nsecond line"'), "aircraft.name"),
        (GOOD.replace("[parameters]", "[parameters]\nextra = { value = [[[[[[1]]]]]] }"), "extra"),
        (GOOD.replace('unit = "kg", source', "unit = 3, source", 1), "parameters.mass.unit"),
        (GOOD.replace('unit = "kg", source', 'unit = "furlong**", source', 1), "pint knows"),
    ],
)
def test_malformed_files_fail_in_one_line(tmp_path, content, expected):
    with pytest.raises(AircraftFileError) as error:
        _load_text(tmp_path, content)
    message = str(error.value)
    assert expected in message and "\n" not in message and len(message) < 400, message


# Units as published: the Bo105 typed in the units of a US source. The conversion factors are the
# exact definitions (NIST SP 811), independent of pint.
FT, LB, SLUG_FT2 = 0.3048, 0.45359237, 0.45359237 * 9.80665 / 0.3048 * 0.3048**2
PUBLISHED = {
    "mass": (2200.0 / LB, "lb"),
    "rotor_radius": (4.91 / FT, "ft"),
    "blade_chord": (0.27 / 0.0254, "in"),
    "pitch_inertia": (4973.0 / SLUG_FT2, "slug*ft^2"),
    "nominal_rotor_speed": (44.4 * 60 / (2 * math.pi), "rpm"),
    "engine_power_available": (626000.0 / 745.69987158227022, "hp"),
    "fuselage_reference_speed": (30.48 / (1852.0 / 3600.0), "kt"),
    "blade_twist": (math.degrees(-0.14), "deg"),
    "hub_stiffness": (113330.0 / (LB * 9.80665 * FT), "lbf*ft/rad"),
}


def test_values_in_published_units_convert_to_si():
    si = load_aircraft("bo105")
    text = GOOD
    for name, (value, unit) in PUBLISHED.items():
        match = next(m for m in LINE.finditer(text) if m["name"] == name)
        text = (
            text[: match.start()]
            + f'{name} = {{ value = {value!r}, unit = "{unit}"'
            + text[match.end() :]
        )
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "bo105_us.toml"
        path.write_text(text)
        us = load_aircraft(path)
    for name in PUBLISHED:
        assert us.parameter(name) == pytest.approx(si.parameter(name), rel=1e-12), name
        assert us.entries[name].unit_in_file == PUBLISHED[name][1]


def test_a_unit_of_the_wrong_dimension_is_refused(tmp_path):
    with pytest.raises(AircraftFileError, match=r"parameters\.rotor_radius\.unit: got 'lb'"):
        _load_text(tmp_path, _with_value("rotor_radius", "10", "lb"))


# Property: any single-value mutation of a valid file either loads (finite parameters) or fails
# with one AircraftFileError line naming the file; nothing else escapes.
NAMES = [m["name"] for m in LINE.finditer(GOOD)]
VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.integers(min_value=-(10**30), max_value=10**30),
    st.sampled_from([0, 1, 2, -1, 1e-300, 1e300, 0.5, 2.5, 720.0, -50.0]),
)


def _toml_number(value):
    if isinstance(value, int):
        return str(value)
    if math.isnan(value):
        return "nan"
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return repr(value)


@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(name=st.sampled_from(NAMES), value=VALUES)
def test_property_any_mutated_value_loads_or_fails_in_one_line(tmp_path, name, value):
    text = _with_value(name, _toml_number(value))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AircraftWarning)
        try:
            aircraft = _load_text(tmp_path, text)
        except AircraftFileError as error:
            message = str(error)
            assert "\n" not in message and "mutated.toml" in message and len(message) < 400
            return
    assert all(math.isfinite(x) for x in aircraft.params)
    assert aircraft.parameter("blade_count") >= 2
    # root_cutout is a [blade_element] key (heliflight.aircraft.blade_element_file), the rest
    # are parameters
    assert name in PARAMETER.index or name == "root_cutout"
