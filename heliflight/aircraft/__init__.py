"""Aircraft as data: one TOML file per aircraft, validated on load.

A file has an ``[aircraft]`` table (name, description, source) and a ``[parameters]`` table whose
keys are the parameter names of the emitted layout (heliflight.layout.PARAMETER), each an inline
table ``{ value = ..., unit = "...", source = "..." }``. The unit is the layout's SI unit, or any
unit of the same dimension as a source prints it ("ft", "in", "lb", "slug*ft^2", "rpm", "deg",
"hp", "kt", "lbf*ft/rad", ...), converted to SI on load with pint (imported only when a non-SI
unit other than "deg" appears). Parameters with a default (gravity) may be left out. An optional
``[blade_element]`` table names the main rotor's aerofoil file, root cut-out and span stations for
the blade-element rotor (heliflight.aircraft.blade_element_file).

Validation (heliflight.aircraft.ranges): finite numbers, integer blade counts of at least 2, a
positive-definite inertia, every value within its possible range (else AircraftFileError) and
its usual range (else an AircraftWarning, so that new designs can still be studied), and the
same for the derived groups (Lock number, solidity, flap-frequency ratio, disc loading, tip Mach
numbers, power loading). Every message is one line naming the file, the field, the value and the
range expected.
"""

import difflib
import math
import re
import reprlib
import tomllib
import warnings
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

import numpy as np

from heliflight.aircraft.blade_element_file import BladeElementData, read_blade_element
from heliflight.aircraft.ranges import DERIVED, GENERIC, INTEGER, RANGES
from heliflight.errors import AircraftFileError, AircraftWarning
from heliflight.layout import PARAMETER

AIRCRAFT_DIR = Path(__file__).resolve().parent
MAX_FILE_BYTES = 1_000_000
_CONVERSIONS = {("rad", "deg"): math.pi / 180.0}
_SHORT = reprlib.Repr()
_SHORT.maxlevel, _SHORT.maxstring, _SHORT.maxother, _SHORT.maxdict = 2, 60, 60, 4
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
    "blade_mass_moment",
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
    # The [blade_element] table (heliflight.aircraft.blade_element_file), None when absent.
    blade_element: BladeElementData | None = field(default=None, repr=False)

    @property
    def params(self) -> np.ndarray:
        """The parameter vector in layout order (SI): a copy of one built once (building it
        from the entries took 70% of a study's time, 4,000 calls a line)."""
        return self._params.copy()

    @cached_property
    def _params(self) -> np.ndarray:
        return PARAMETER.vector({name: entry.value for name, entry in self.entries.items()})

    def with_parameters(self, **values) -> "Aircraft":
        """A copy with some parameters changed (by word name, SI), for studies and tests."""
        unknown = sorted(set(values) - set(PARAMETER.names))
        if unknown:
            near = _nearest(unknown[0], PARAMETER.names)
            raise AircraftFileError(
                f"with_parameters: unknown parameter {unknown[0]!r}"
                + (f"; did you mean {', '.join(near)}?" if near else "")
            )
        entries = dict(self.entries)
        for name, value in values.items():
            if isinstance(value, bool) or not math.isfinite(float(value)):
                raise AircraftFileError(
                    f"with_parameters: {name}: got {value!r}, expected a finite number"
                )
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


def _nearest(word, choices, n=3) -> list[str]:
    return difflib.get_close_matches(str(word), list(choices), n=n, cutoff=0.4)


def load_aircraft(name_or_path) -> Aircraft:
    """Load and validate an aircraft by shipped name (e.g. "bo105") or by path to a TOML file.
    Raises AircraftFileError (one line: file, field, value, what was expected); warns with
    AircraftWarning for values outside their usual range."""
    path = Path(name_or_path)
    if not path.suffix:
        path = AIRCRAFT_DIR / (str(name_or_path).lower() + ".toml")
        if not path.is_file():
            shipped = available()
            near = _nearest(str(name_or_path).lower(), shipped) or shipped
            raise AircraftFileError(
                f"no aircraft named {str(name_or_path)!r}; nearest: {', '.join(near)} "
                f"(or give the path of a .toml file)"
            )
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            _fail(path, "file", f"{size} bytes, expected at most {MAX_FILE_BYTES}")
        raw = path.read_bytes()
    except OSError as error:
        raise AircraftFileError(f"{path}: cannot read: {error.strerror or error}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise AircraftFileError(
            f"{path}: not UTF-8 text (byte {error.start}: {raw[error.start : error.start + 1]!r}"
            "); expected a UTF-8 TOML file"
        ) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise AircraftFileError(f"{path}: not valid TOML: {error}") from None
    except RecursionError:
        raise AircraftFileError(f"{path}: not valid TOML: nested too deeply") from None
    return _validate(path, data)


def _fail(path, where, message):
    raise AircraftFileError(f"{path}: {where}: {message}")


def _warn(path, where, message):
    warnings.warn(f"{path}: {where}: {message}", AircraftWarning, stacklevel=4)


def _validate(path: Path, data: dict) -> Aircraft:
    for table in ("aircraft", "parameters"):
        if not isinstance(data.get(table), dict):
            _fail(path, f"[{table}]", "missing table")
    unknown_tables = sorted(set(data) - {"aircraft", "parameters", "blade_element"})
    if unknown_tables:
        _fail(
            path,
            "top level",
            f"unknown table {_SHORT.repr(unknown_tables[0])}; expected [aircraft], [parameters]"
            ", [blade_element]",
        )
    header = data["aircraft"]
    for key in sorted(set(header) - {"name", "description", "source"}):
        near = _nearest(key, ("name", "description", "source"))
        hint = f"; did you mean {near[0]!r}?" if near else "; expected name, description, source"
        _fail(path, f"aircraft.{_SHORT.repr(key)[1:-1]}", "unknown key" + hint)
    for key in ("name", "description", "source"):
        value = header.get(key)
        if not isinstance(value, str) or not value.strip():
            _fail(path, f"aircraft.{key}", f"got {_SHORT.repr(value)}, expected a non-empty string")
    name = header["name"]
    if not name.isprintable() or len(name) > 100:
        _fail(
            path,
            "aircraft.name",
            f"got {_SHORT.repr(name)}, expected at most 100 printable characters on one line",
        )
    entries = {}
    given = data["parameters"]
    for key in sorted(set(given) - set(PARAMETER.names)):
        near = _nearest(key, PARAMETER.names)
        hint = f"did you mean {', '.join(near)}?" if near else "see heliflight.layout.PARAMETER"
        _fail(path, f"parameters.{_SHORT.repr(key)[1:-1]}", f"unknown parameter; {hint}")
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
    _check_ranges(path, entries)
    _check_inertia(path, entries)
    _check_derived(path, entries)
    blade_element = None
    if "blade_element" in data:
        blade_element = read_blade_element(
            path, data["blade_element"], entries["rotor_radius"].value
        )
    return Aircraft(
        header["name"], header["description"], header["source"], path, entries, blade_element
    )


_UNITS = None
_UNIT_TEXT = re.compile(r"[A-Za-z][A-Za-z0-9_*/^ .()-]{0,39}")


def _unit_registry():
    """pint's registry, created on first use (pint is imported only for non-SI units)."""
    global _UNITS
    if _UNITS is None:
        import pint

        _UNITS = pint.UnitRegistry()
    return _UNITS


def _to_si(path, where, value, unit_in_file, unit) -> float:
    """``value`` in ``unit_in_file`` converted to the layout's SI ``unit`` (pint)."""
    if not _UNIT_TEXT.fullmatch(unit_in_file):
        _fail(
            path,
            where + ".unit",
            f"got {_SHORT.repr(unit_in_file)}, expected {unit!r} or a unit such as ft, in, lb, "
            "slug*ft^2, rpm, deg, hp, kt (letters, digits, * / ^ and parentheses)",
        )
    import pint

    units = _unit_registry()
    try:
        quantity = units.Quantity(value, unit_in_file)
        converted = float(quantity.to(unit.replace("^", "**")).magnitude)
    except pint.DimensionalityError:
        _fail(
            path,
            where + ".unit",
            f"got {unit_in_file!r}, expected a unit of the same dimension as {unit!r}",
        )
    except Exception:  # pint's parser raises many types (even AssertionError) for bad text
        _fail(
            path,
            where + ".unit",
            f"got {_SHORT.repr(unit_in_file)}, expected {unit!r} or a unit pint knows "
            "(e.g. ft, in, lb, slug*ft^2, rpm, deg, hp, kt)",
        )
    if not math.isfinite(converted):
        _fail(path, where + ".value", f"got {value!r} {unit_in_file}, which overflows in {unit}")
    return converted


def _entry(path, name, unit, raw) -> Entry:
    where = f"parameters.{name}"
    if not isinstance(raw, dict) or set(raw) != {"value", "unit", "source"}:
        _fail(
            path,
            where,
            f"got {_SHORT.repr(raw)}, expected "
            f'{{ value = <number>, unit = {unit!r}, source = "..." }}',
        )
    value, unit_in_file, source = raw["value"], raw["unit"], raw["source"]
    if isinstance(value, bool) or not isinstance(value, int | float):
        _fail(path, where + ".value", f"got {_SHORT.repr(value)}, expected a finite number")
    if isinstance(value, int) and abs(value) > 10**15:
        _fail(path, where + ".value", f"got {_SHORT.repr(value)}, expected a finite number")
    if not math.isfinite(value):
        _fail(path, where + ".value", f"got {value!r}, expected a finite number")
    if not isinstance(unit_in_file, str) or not unit_in_file.strip():
        _fail(path, where + ".unit", f"got {_SHORT.repr(unit_in_file)}, expected {unit!r}")
    if not isinstance(source, str) or not source.strip():
        _fail(
            path,
            where + ".source",
            f"got {_SHORT.repr(source)}, expected a non-empty string naming the source",
        )
    if unit_in_file == unit:
        si = float(value)
    elif (unit, unit_in_file) in _CONVERSIONS:
        si = float(value) * _CONVERSIONS[(unit, unit_in_file)]
    else:
        si = _to_si(path, where, float(value), unit_in_file, unit)
    return Entry(si, unit_in_file, source)


def _shown(name, value) -> str:
    """A value for a message, in SI with degrees beside radians."""
    unit = PARAMETER.units[PARAMETER.index[name]]
    text = f"{value:.6g} {unit}"
    if unit == "rad":
        text += f" ({math.degrees(value):.6g} deg)"
    return text


def _bounds(name, low, high) -> str:
    unit = PARAMETER.units[PARAMETER.index[name]]
    low = "-inf" if low is None else f"{low:.6g}"
    high = "inf" if high is None else f"{high:.6g}"
    text = f"[{low}, {high}] {unit}"
    if unit == "rad" and "inf" not in (low, high):
        text += f" ([{math.degrees(float(low)):.4g}, {math.degrees(float(high)):.4g}] deg)"
    return text


def _outside(value, low, high) -> bool:
    return (low is not None and value < low) or (high is not None and value > high)


def _check_ranges(path, entries) -> None:
    for name, entry in entries.items():
        value = entry.value
        low, high, usual_low, usual_high = RANGES.get(name, GENERIC)
        where = f"parameters.{name}"
        if name in INTEGER and value != round(value):
            _fail(path, where, f"got {value!r}, expected a whole number of blades (at least 2)")
        if _outside(value, low, high):
            _fail(path, where, f"got {_shown(name, value)}, expected {_bounds(name, low, high)}")
        if _outside(value, usual_low, usual_high):
            _warn(
                path,
                where,
                f"{_shown(name, value)} is unusual (usual {_bounds(name, usual_low, usual_high)}"
                "); loaded anyway",
            )


def _derived_groups(value) -> dict:
    """The derived groups of DERIVED at sea level ISA (emitted rotor_groups and isa)."""
    from heliflight.generated.atmosphere import isa
    from heliflight.generated.rotor import rotor_groups
    from heliflight.layout import Layout

    rotor_input = Layout("ROTOR_INPUT")
    air = np.empty(4)
    getattr(isa, "py_func", isa)(0.0, air)  # density, pressure, temperature, speed of sound
    density, speed_of_sound = air[0], air[3]
    omega, radius = value("nominal_rotor_speed"), value("rotor_radius")
    inputs = np.zeros(len(rotor_input))
    inputs[rotor_input.index["rotor_speed"]] = omega
    inputs[rotor_input.index["air_density"]] = density
    params, groups = PARAMETER.vector({n: value(n) for n in PARAMETER.names}), np.empty(4)
    getattr(rotor_groups, "py_func", rotor_groups)(inputs, params, groups)
    weight = value("mass") * value("gravity")
    tail_tip = omega * value("tail_rotor_gear_ratio") * value("tail_rotor_radius")
    return {
        "Lock number": groups[0],
        "solidity": groups[1],
        "flap-frequency ratio": math.sqrt(groups[2]),
        "disc loading": weight / (math.pi * radius**2),
        "tip Mach number": omega * radius / speed_of_sound,
        "tail-rotor tip Mach number": tail_tip / speed_of_sound,
        "tail-rotor radius / rotor radius": value("tail_rotor_radius") / radius,
        "power loading": value("engine_power_available") / weight,
    }


def _check_derived(path, entries) -> None:
    def value(name):
        if name in entries:
            return entries[name].value
        return PARAMETER.defaults[PARAMETER.index[name]]

    for group, number in _derived_groups(value).items():
        unit, (low, high), (usual_low, usual_high) = DERIVED[group]
        where = f"derived {group}"
        if not math.isfinite(number) or not low <= number <= high:
            _fail(
                path,
                where,
                f"{number:.4g} {unit} from the file's values, expected [{low:g}, {high:g}] {unit}",
            )
        if not usual_low <= number <= usual_high:
            _warn(
                path,
                where,
                f"{number:.4g} {unit} is unusual (usual [{usual_low:g}, {usual_high:g}] {unit}); "
                "loaded anyway",
            )


def _check_inertia(path, entries) -> None:
    def value(name):
        return entries[name].value

    # I_xz^2 < I_xx I_zz, compared as square roots so that nothing overflows
    product = abs(value("roll_yaw_product_of_inertia"))
    if not product < math.sqrt(value("roll_inertia")) * math.sqrt(value("yaw_inertia")):
        _fail(
            path,
            "parameters.roll_yaw_product_of_inertia",
            f"got {value('roll_yaw_product_of_inertia')!r}, expected I_xz^2 < I_xx I_zz "
            "(a positive-definite inertia tensor)",
        )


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
    if not value("hinge_offset") < 0.3 * value("rotor_radius"):
        _fail(
            path,
            "parameters.hinge_offset",
            f"got {value('hinge_offset')!r} m, expected an offset below 0.3 rotor_radius "
            f"({0.3 * value('rotor_radius'):.6g} m)",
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
