"""The aircraft files' [blade_element] table (heliflight.aircraft.blade_element_file): the shipped
values, and bad tables rejected on load in one line."""

import pytest

from heliflight.aircraft import AIRCRAFT_DIR, available, load_aircraft
from heliflight.errors import AircraftFileError

EXPECTED = {
    "bo105": "naca23012.c81",
    "lynx": "naca0012.c81",
    "puma": "naca0012.c81",
    "uh60a": "naca0012.c81",
}


@pytest.mark.parametrize("name", available())
def test_shipped_aircraft_name_their_aerofoil(name):
    aircraft = load_aircraft(name)
    data = aircraft.blade_element
    assert data.aerofoil.name == EXPECTED[name]
    assert data.span_stations == 16
    assert 0 < data.root_cutout < aircraft.parameter("rotor_radius")
    table = data.aerofoil_table()
    assert table.alpha_grid[0] == pytest.approx(-3.141592653589793)
    assert table.c_l.shape == (table.alpha_grid.size, table.mach_grid.size)


def _bo105_with(tmp_path, old, new):
    text = (AIRCRAFT_DIR / "bo105.toml").read_text()
    assert old in text
    path = tmp_path / "bo105.toml"
    path.write_text(text.replace(old, new))
    return path


BAD = {
    "missing key": ("root_cutout = {", "# root_cutout = {", r"blade_element.root_cutout: missing$"),
    "unknown key": (
        "span_stations = 16",
        "stations = 3\nspan_stations = 16",
        r"blade_element.stations: unknown key; expected aerofoil, aerofoil_source",
    ),
    "bad file name": (
        'aerofoil = "naca23012.c81"',
        'aerofoil = "../naca23012.txt"',
        r"blade_element.aerofoil: got '../naca23012.txt', expected a file name ending in .c81 \(no",
    ),
    "absent file": (
        'aerofoil = "naca23012.c81"',
        'aerofoil = "naca9999.c81"',
        r"blade_element.aerofoil: got 'naca9999.c81', expected a file in ",
    ),
    "cut-out beyond the tip": (
        "root_cutout = { value = 0.98,",
        "root_cutout = { value = 5.0,",
        r"blade_element.root_cutout.value: got 5.0 m, expected 0 <= value < R = 4.91 m",
    ),
    "cut-out unit": (
        'root_cutout = { value = 0.98, unit = "m"',
        'root_cutout = { value = 0.98, unit = "kg"',
        r"blade_element.root_cutout.unit: got 'kg', expected a unit of the same dimension as 'm'",
    ),
    "stations": (
        "span_stations = 16",
        "span_stations = 0",
        r"blade_element.span_stations: got 0, expected 1-64",
    ),
    "stations above the maximum": (
        "span_stations = 16",
        "span_stations = 65",
        r"blade_element.span_stations: got 65, expected 1-64",
    ),
    "stations type": (
        "span_stations = 16",
        "span_stations = 16.5",
        r"blade_element.span_stations: got 16.5, expected an integer",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_blade_element_table_rejected_in_one_line(tmp_path, case):
    old, new, message = BAD[case]
    with pytest.raises(AircraftFileError, match=message) as error:
        load_aircraft(_bo105_with(tmp_path, old, new))
    assert "\n" not in str(error.value)


def test_span_stations_are_optional_and_read(tmp_path):
    """Without the key the default count (16, generated/layouts.py SPAN_STATIONS_DEFAULT); with
    it, the file's count."""
    path = _bo105_with(tmp_path, "span_stations = 16", "# span_stations = 16")
    assert load_aircraft(path).blade_element.span_stations == 16
    path = _bo105_with(tmp_path, "span_stations = 16", "span_stations = 5")
    assert load_aircraft(path).blade_element.span_stations == 5


def test_feet_are_converted(tmp_path):
    path = _bo105_with(
        tmp_path,
        'root_cutout = { value = 0.98, unit = "m"',
        'root_cutout = { value = 2.0, unit = "ft"',
    )
    assert load_aircraft(path).blade_element.root_cutout == pytest.approx(0.6096)


def test_an_unusable_aerofoil_file_is_named(tmp_path):
    (tmp_path / "broken.c81").write_text("TOO SHORT\n")
    path = _bo105_with(tmp_path, 'aerofoil = "naca23012.c81"', 'aerofoil = "broken.c81"')
    with pytest.raises(AircraftFileError, match=r"blade_element.aerofoil: 'broken.c81' is not a "):
        load_aircraft(path)
