"""The ``[blade_element]`` table of an aircraft file: what the blade-element (Level 2) rotor needs
beyond the parameter vector (issue 14).

    [blade_element]
    aerofoil = "naca23012.c81"          # a file in heliflight/aircraft/aerofoils/ or beside the
    aerofoil_source = "..."             # aircraft file; a full-range (-180..180 deg) C81 table
    root_cutout = { value = 0.98, unit = "m", source = "..." }   # from the shaft, 0 <= . < R
    span_stations = 16                  # optional: Gauss-Legendre stations along the span, 1-64

The table is optional (the Level 1 model does not read it); when present every key but
span_stations (default SPAN_STATIONS_DEFAULT, 16: derivation.layouts, emitted to
generated/layouts.py with its maximum) is required; all are validated on load, the aerofoil file
included (heliflight.aerofoil.load_aerofoil), with one-line AircraftFileError messages naming the
file, the key, the value and what was expected.
"""

import math
import reprlib
from dataclasses import dataclass
from pathlib import Path

from heliflight.errors import AircraftFileError, InputError
from heliflight.generated.layouts import SPAN_STATIONS_DEFAULT, SPAN_STATIONS_MAX

KEYS = ("aerofoil", "aerofoil_source", "root_cutout", "span_stations")
OPTIONAL = {"span_stations": SPAN_STATIONS_DEFAULT}
_SHORT = reprlib.Repr()
_SHORT.maxstring, _SHORT.maxother, _SHORT.maxdict, _SHORT.maxlevel = 60, 60, 4, 2


@dataclass(frozen=True)
class BladeElementData:
    aerofoil: Path  # the C81 file
    aerofoil_source: str
    root_cutout: float  # [m] from the shaft axis
    root_cutout_source: str
    span_stations: int
    tip_loss: bool = True  # Prandtl's tip loss on the lift; not a file key (studies, checks)

    def aerofoil_table(self):
        """The main rotor's aerofoil table (heliflight.aerofoil.AerofoilTable)."""
        from heliflight.aerofoil import load_aerofoil

        return load_aerofoil(self.aerofoil, full_range=True)


def _fail(path, key, message):
    raise AircraftFileError(f"{path}: blade_element.{key}: {message}")


def read_blade_element(path: Path, table, rotor_radius: float) -> BladeElementData:
    """The validated [blade_element] table of the aircraft file at path."""
    from heliflight.aerofoil import AEROFOIL_DIR, load_aerofoil

    if not isinstance(table, dict):
        raise AircraftFileError(
            f"{path}: [blade_element]: got {_SHORT.repr(table)}, expected a table"
        )
    for key in sorted(set(table) - set(KEYS)):
        _fail(path, _SHORT.repr(key)[1:-1], f"unknown key; expected {', '.join(KEYS)}")
    for key in KEYS:
        if key not in table and key not in OPTIONAL:
            _fail(path, key, "missing")
    name, source = table["aerofoil"], table["aerofoil_source"]
    if (
        not isinstance(name, str)
        or not name.endswith(".c81")
        or len(name) > 100
        or not name.isprintable()
        or any(c in name for c in "/\\")
    ):
        _fail(
            path,
            "aerofoil",
            f"got {_SHORT.repr(name)}, expected a file name ending in .c81 (no folder)",
        )
    if not isinstance(source, str) or not source.strip():
        _fail(path, "aerofoil_source", f"got {_SHORT.repr(source)}, expected a non-empty string")
    candidates = [Path(path).parent / name, AEROFOIL_DIR / name]
    found = next((p for p in candidates if p.is_file()), None)
    if found is None:
        _fail(path, "aerofoil", f"got {name!r}, expected a file in {AEROFOIL_DIR} or beside {path}")
    try:
        load_aerofoil(found, full_range=True)
    except InputError as error:
        _fail(path, "aerofoil", f"{name!r} is not a usable table: {error}")
    cutout = table["root_cutout"]
    if not isinstance(cutout, dict) or set(cutout) != {"value", "unit", "source"}:
        _fail(
            path,
            "root_cutout",
            f'got {_SHORT.repr(cutout)}, expected {{ value, unit = "m", source }}',
        )
    value, unit, cut_source = cutout["value"], cutout["unit"], cutout["source"]
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        _fail(path, "root_cutout.value", f"got {_SHORT.repr(value)}, expected a finite number")
    if not isinstance(unit, str) or not unit.strip():
        _fail(path, "root_cutout.unit", f"got {_SHORT.repr(unit)}, expected 'm'")
    if unit != "m":
        from heliflight.aircraft import _to_si

        value = _to_si(path, "blade_element.root_cutout", float(value), unit, "m")
    if not 0.0 <= value < rotor_radius:
        _fail(path, "root_cutout.value", f"got {value!r} m, expected 0 <= value < R = "
              f"{rotor_radius} m")  # fmt: skip
    if not isinstance(cut_source, str) or not cut_source.strip():
        _fail(
            path,
            "root_cutout.source",
            f"got {_SHORT.repr(cut_source)}, expected a non-empty string",
        )
    stations = table.get("span_stations", OPTIONAL["span_stations"])
    if isinstance(stations, bool) or not isinstance(stations, int):
        _fail(path, "span_stations", f"got {_SHORT.repr(stations)}, expected an integer")
    if not 1 <= stations <= SPAN_STATIONS_MAX:
        _fail(path, "span_stations", f"got {stations}, expected 1-{SPAN_STATIONS_MAX}")
    return BladeElementData(found, source, float(value), cut_source, stations)
