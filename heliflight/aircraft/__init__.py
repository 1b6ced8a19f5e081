"""Aircraft as data: one TOML file per aircraft, validated on load.

A file has an ``[aircraft]`` table (name, description, source) and a ``[parameters]`` table whose
keys are the parameter names of the emitted layout (heliflight.layout.PARAMETER), each an inline
table ``{ value = ..., unit = "...", source = "..." }``. The unit must be the layout's SI unit, or
"deg" where the layout has "rad" (converted on load). Parameters with a default (gravity) may be
left out.
"""

import math
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from heliflight.layout import PARAMETER

AIRCRAFT_DIR = Path(__file__).resolve().parent
_CONVERSIONS = {("rad", "deg"): math.pi / 180.0}
_POSITIVE = (
    "mass",
    "roll_inertia",
    "pitch_inertia",
    "yaw_inertia",
    "gravity",
    "rotor_radius",
    "nominal_rotor_speed",
    "blade_count",
    "blade_chord",
    "lift_curve_slope",
    "blade_flap_inertia",
    # airframe (derivation/fuselage.py, derivation/empennage.py)
    "fuselage_reference_speed",
    "fuselage_reference_density",
    "tailplane_area",
    "tailplane_lift_curve_slope",
    "fin_area",
    "fin_lift_curve_slope",
    "tail_rotor_radius",
    "tail_rotor_gear_ratio",
    "tail_rotor_blade_count",
    "tail_rotor_chord",
    "tail_rotor_lift_curve_slope",
    "tail_rotor_flap_inertia",
    "drivetrain_inertia",
    "engine_time_constant",
    "governor_bandwidth",
    "governor_damping_ratio",
    "engine_power_available",
    "actuator_time_constant",
)
_NON_NEGATIVE = (
    "hinge_offset",
    "profile_drag",
    "profile_drag_thrust_factor",
    "hub_stiffness",
    # airframe
    "fuselage_vertical_drag",
    "fuselage_side_drag",
    "fuselage_downwash_factor",
    "tailplane_flat_plate_coefficient",
    "tailplane_downwash_factor",
    "fin_flat_plate_coefficient",
    "tail_rotor_profile_drag",
    "tail_rotor_profile_drag_thrust_factor",
    "fin_blockage",
    "roll_rate_feedback",
    "pitch_rate_feedback",
    "yaw_rate_feedback",
    "lag_stiffness",
    "lag_damping",
)


class AircraftFileError(ValueError):
    """An aircraft file that cannot be used; the message names the file, field and value."""


@dataclass(frozen=True)
class Entry:
    value: float  # SI, as in the layout
    unit_in_file: str
    source: str


@dataclass(frozen=True)
class Aircraft:
    name: str
    description: str
    source: str
    path: Path
    entries: dict = field(repr=False)

    @property
    def params(self) -> np.ndarray:
        """The parameter vector in layout order (SI)."""
        return PARAMETER.vector({name: entry.value for name, entry in self.entries.items()})

    def with_parameters(self, **values) -> "Aircraft":
        """A copy with some parameters changed (by word name, SI), for studies and tests."""
        unknown = sorted(set(values) - set(PARAMETER.names))
        if unknown:
            raise AircraftFileError(f"unknown parameters {unknown}")
        entries = dict(self.entries)
        for name, value in values.items():
            entries[name] = Entry(float(value), PARAMETER.units[PARAMETER.index[name]], "changed")
        return replace(self, entries=entries)

    def parameter(self, name: str) -> float:
        """One parameter by word name, SI (the layout's default where the file has none)."""
        if name in self.entries:
            return self.entries[name].value
        return float(self.params[PARAMETER.index[name]])


def available() -> list[str]:
    """Names of the aircraft shipped with heliflight."""
    return sorted(p.stem for p in AIRCRAFT_DIR.glob("*.toml"))


def load_aircraft(name_or_path) -> Aircraft:
    """Load and validate an aircraft by shipped name (e.g. "bo105") or by path to a TOML file."""
    path = Path(name_or_path)
    if not path.suffix:
        path = AIRCRAFT_DIR / (str(name_or_path).lower() + ".toml")
        if not path.is_file():
            raise AircraftFileError(f"no aircraft named {name_or_path!r}; shipped: {available()}")
    try:
        data = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as error:
        raise AircraftFileError(f"{path}: cannot read: {error}") from error
    return _validate(path, data)


def _fail(path, where, message):
    raise AircraftFileError(f"{path}: {where}: {message}")


def _validate(path: Path, data: dict) -> Aircraft:
    for table in ("aircraft", "parameters"):
        if not isinstance(data.get(table), dict):
            _fail(path, f"[{table}]", "missing table")
    unknown_tables = sorted(set(data) - {"aircraft", "parameters"})
    if unknown_tables:
        _fail(
            path, "top level", f"unknown tables {unknown_tables}; expected [aircraft], [parameters]"
        )
    header = data["aircraft"]
    for key in ("name", "description", "source"):
        if not isinstance(header.get(key), str) or not header[key].strip():
            _fail(path, f"aircraft.{key}", f"got {header.get(key)!r}, expected a non-empty string")
    entries = {}
    given = data["parameters"]
    for key in sorted(set(given) - set(PARAMETER.names)):
        _fail(
            path, f"parameters.{key}", f"unknown parameter; expected one of {list(PARAMETER.names)}"
        )
    for name, unit, default in zip(
        PARAMETER.names, PARAMETER.units, PARAMETER.defaults, strict=True
    ):
        if name not in given:
            if default is None:
                _fail(
                    path,
                    f"parameters.{name}",
                    f"missing; expected {{ value, unit = {unit!r}, source }}",
                )
            continue
        entries[name] = _entry(path, name, unit, given[name])
    _check_physical(path, entries)
    return Aircraft(header["name"], header["description"], header["source"], path, entries)


def _entry(path, name, unit, raw) -> Entry:
    where = f"parameters.{name}"
    if not isinstance(raw, dict) or set(raw) != {"value", "unit", "source"}:
        _fail(
            path,
            where,
            f'got {raw!r}, expected {{ value = <number>, unit = {unit!r}, source = "..." }}',
        )
    value, unit_in_file, source = raw["value"], raw["unit"], raw["source"]
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        _fail(path, where + ".value", f"got {value!r}, expected a finite number")
    if unit_in_file != unit and (unit, unit_in_file) not in _CONVERSIONS:
        accepted = [unit] + [f for (si, f) in _CONVERSIONS if si == unit]
        _fail(path, where + ".unit", f"got {unit_in_file!r}, expected one of {accepted}")
    if not isinstance(source, str) or not source.strip():
        _fail(
            path,
            where + ".source",
            f"got {source!r}, expected a non-empty string naming the source",
        )
    scale = _CONVERSIONS.get((unit, unit_in_file), 1.0)
    return Entry(float(value) * scale, unit_in_file, source)


def _check_physical(path, entries) -> None:
    def value(name):
        if name in entries:
            return entries[name].value
        return PARAMETER.defaults[PARAMETER.index[name]]

    for name in _POSITIVE:
        if name in entries and not value(name) > 0:
            _fail(path, f"parameters.{name}", f"got {value(name)!r}, expected a positive value")
    for name in _NON_NEGATIVE:
        if name in entries and not value(name) >= 0:
            _fail(path, f"parameters.{name}", f"got {value(name)!r}, expected a value >= 0")
    if value("roll_inertia") * value("yaw_inertia") <= value("roll_yaw_product_of_inertia") ** 2:
        _fail(
            path,
            "parameters.roll_yaw_product_of_inertia",
            f"got {value('roll_yaw_product_of_inertia')!r}, expected I_xz^2 < I_xx I_zz "
            "(a positive-definite inertia tensor)",
        )
    if value("hinge_offset") != 0.0:
        _fail(
            path,
            "parameters.hinge_offset",
            f"got {value('hinge_offset')!r}, expected 0: the Level 1 rotor is the centre-spring "
            "equivalent (give an offset-hinge rotor its equivalent hub_stiffness)",
        )
    if not value("fin_blockage") < 1.0:
        _fail(
            path,
            "parameters.fin_blockage",
            f"got {value('fin_blockage')!r}, expected a fraction of the thrust below 1",
        )
    if not abs(value("tail_rotor_delta_3")) < math.radians(75.0):
        _fail(
            path,
            "parameters.tail_rotor_delta_3",
            f"got {math.degrees(value('tail_rotor_delta_3'))!r} deg, "
            "expected a pitch-flap angle within +/-75 deg",
        )
    if value("fuselage_data_form") not in (0.0, 1.0):
        _fail(
            path,
            "parameters.fuselage_data_form",
            f"got {value('fuselage_data_form')!r}, expected 0 (polynomials) or 1 (tables)",
        )
    tables = [n for n in PARAMETER.names if n.startswith("fuselage_") and "_table_at_" in n]
    if value("fuselage_data_form") == 1.0 and not any(n in entries for n in tables):
        _fail(
            path,
            "parameters.fuselage_data_form",
            "got 1 (tables), expected the fuselage_*_table_at_* entries in the file",
        )
    if value("rotation_sense") not in (1.0, -1.0):
        _fail(
            path,
            "parameters.rotation_sense",
            f"got {value('rotation_sense')!r}, "
            "expected 1 (anticlockwise from above) or -1 (clockwise)",
        )
