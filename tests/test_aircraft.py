"""Aircraft files load, and broken files fail with a message naming file, field and value."""

import math

import pytest

from heliflight import AircraftFileError, load_aircraft
from heliflight.aircraft import AIRCRAFT_DIR, available
from heliflight.layout import PARAMETER

GOOD = (AIRCRAFT_DIR / "bo105.toml").read_text()


def test_every_shipped_aircraft_loads():
    assert set(available()) >= {"bo105", "lynx", "puma", "uh60a"}
    for name in available():
        aircraft = load_aircraft(name)
        assert aircraft.params.shape == (len(PARAMETER),)
        assert all(math.isfinite(x) for x in aircraft.params)


def test_units_are_converted_at_the_edge():
    bo105 = load_aircraft("bo105")
    assert bo105.parameter("shaft_tilt") == pytest.approx(math.radians(3.0))
    assert bo105.entries["shaft_tilt"].unit_in_file == "deg"
    assert load_aircraft("puma").parameter("rotation_sense") == -1.0


def _broken(tmp_path, old, new):
    assert old in GOOD
    path = tmp_path / "broken.toml"
    path.write_text(GOOD.replace(old, new))
    return path


BROKEN = [
    (
        "hinge_offset = { value = 0.0",
        "hinge_offset = { value = 1.6",  # Bo105: R = 4.91 m
        "parameters.hinge_offset",
        "1.6",
        "below 0.3 rotor_radius",
    ),
    (
        "mass = { value = 2200.0",
        "mass = { value = -2200.0",
        "parameters.mass",
        "-2200.0",
        "positive",
    ),
    (
        "rotor_radius = { value = 4.91",
        "rotor_radius = { value = 0.0",
        "parameters.rotor_radius",
        "0.0",
        "positive",
    ),
    (
        'unit = "kg", source = "Table 4B.1" }\nroll',
        'unit = "ft", source = "Table 4B.1" }\nroll',
        "parameters.mass.unit",
        "'ft'",
        "same dimension as 'kg'",
    ),
    (
        "roll_yaw_product_of_inertia = { value = 660.0",
        "roll_yaw_product_of_inertia = { value = 6600.0",
        "parameters.roll_yaw_product_of_inertia",
        "6600.0",
        "I_xz^2 < I_xx I_zz",
    ),
    (
        "hub_height",
        "hub_heigth",
        "parameters.hub_heigth",
        "unknown parameter",
        "did you mean hub_height",
    ),
    (
        "rotation_sense = { value = 1,",
        "rotation_sense = { value = 2,",
        "parameters.rotation_sense",
        "2.0",
        "expected 1",
    ),
    (
        'mass = { value = 2200.0, unit = "kg", source = "Table 4B.1" }\n',
        "",
        "parameters.mass",
        "missing",
        "unit = 'kg'",
    ),
    (
        'source = "Table 4B.1" }\nroll',
        'source = "" }\nroll',
        "parameters.mass.source",
        "''",
        "non-empty",
    ),
    (
        "mass = { value = 2200.0",
        'mass = { value = "heavy"',
        "parameters.mass.value",
        "'heavy'",
        "finite number",
    ),
    ('name = "Bo105"', "name = 3", "aircraft.name", "3", "non-empty string"),
    (
        "tail_rotor_delta_3 = { value = 0.0",
        "tail_rotor_delta_3 = { value = 80.0",
        "parameters.tail_rotor_delta_3",
        "80.0",
        "within +/-75 deg",
    ),
    (
        "[parameters]",
        '[parameters]\nfuselage_data_form = { value = 2, unit = "1", source = "test" }',
        "parameters.fuselage_data_form",
        "2.0",
        "0 (polynomials) or 1 (tables)",
    ),
    (
        "[parameters]",
        '[parameters]\nfuselage_data_form = { value = 1, unit = "1", source = "test" }',
        "parameters.fuselage_data_form",
        "got 1",
        "table_at",
    ),
    ("[parameters]", "[parameterz]", "[parameters]", "missing table", ""),
    (
        "tailplane_area = { value = 0.803",
        "tailplane_area = { value = -0.803",
        "parameters.tailplane_area",
        "-0.803",
        "positive",
    ),
]


@pytest.mark.parametrize(
    ("old", "new", "field", "value", "expected"), BROKEN, ids=[b[2] + ":" + b[3] for b in BROKEN]
)
def test_broken_file_fails_with_a_clear_message(tmp_path, old, new, field, value, expected):
    path = _broken(tmp_path, old, new)
    with pytest.raises(AircraftFileError) as error:
        load_aircraft(path)
    message = str(error.value)
    assert str(path) in message and field in message and value in message and expected in message


def test_unparseable_file_and_unknown_name(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("mass = = 3")
    with pytest.raises(AircraftFileError, match="not valid TOML"):
        load_aircraft(path)
    with pytest.raises(AircraftFileError, match="no aircraft named 'chinook'"):
        load_aircraft("chinook")
