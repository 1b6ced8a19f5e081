"""Saving and loading simulation results (NetCDF, classic format, via scipy.io), written
atomically so that an interrupted save (an exception, SIGINT or SIGTERM) leaves no partial
file; conversion to pandas or xarray when those are installed.

Each file carries ``schema_version`` (SCHEMA_VERSION) and ``checksum``, the SHA-256 of the model
name, the names and the values (float64, little-endian) of time, state, demand and output, and,
when the run had them, of the wind (layouts.WIND at each step, variable ``wind``) and of the
failure events (attribute ``events``, JSON). Files of schema 1 (no wind, no events) still load.
``load`` checks the schema, every variable's presence, type and dimensions, the names against the
model's layout, the time axis (finite, increasing) and the checksum, and raises ResultFileError
naming the file for anything wrong: a corrupted file never loads with changed data.
"""

import hashlib
import json
from dataclasses import asdict

import numpy as np

from heliflight.errors import ResultFileError
from heliflight.files import atomic_write
from heliflight.simulate import SimulationResult

SCHEMA_VERSION = 2
_READABLE_SCHEMAS = (1, 2)  # 1: before the wind and the events were stored
_RESERVED = {"title", "model", "schema_version", "checksum", "events"}

_GROUPS = (("state", "states", "state_names"), ("demand", "demands", "control_names"),
           ("output", "outputs", "output_names"))  # fmt: skip


def save(result: SimulationResult, path, attributes=None):
    """Write a NetCDF file: variables time, state, demand, output (SI) and their names."""
    from scipy.io import netcdf_file

    attributes = dict(attributes or {})
    for key in attributes:
        if key in _RESERVED or not str(key).isidentifier():
            raise ValueError(f"attribute {key!r}: reserved or not a name ({sorted(_RESERVED)})")
    # A result-like object without the wind or events (schema 1's fields) saves without them.
    wind, events = getattr(result, "wind", None), _events_text(getattr(result, "events", ()))
    checksum = _checksum(
        result.model,
        [result.state_names, result.control_names, result.output_names],
        [result.time, result.states, result.demands, result.outputs],
        wind,
        events,
    )

    def write(tmp):
        with netcdf_file(tmp, "w", version=2) as nc:
            nc.title = "heliflight simulation"
            nc.model = result.model
            nc.schema_version = SCHEMA_VERSION
            nc.checksum = checksum
            if events:
                nc.events = events
            for key, value in attributes.items():
                setattr(nc, key, str(value))
            nc.createDimension("time", len(result.time))
            time = nc.createVariable("time", "d", ("time",))
            time[:] = result.time
            time.units = "s"
            for prefix, field, names in _GROUPS:
                labels = getattr(result, names)
                nc.createDimension(prefix, len(labels))
                width = max(len(n) for n in labels)
                nc.createDimension(prefix + "_chars", width)
                name_var = nc.createVariable(prefix + "_name", "c", (prefix, prefix + "_chars"))
                name_var[:] = np.array([list(n.ljust(width)) for n in labels], dtype="S1")
                values = nc.createVariable(prefix, "d", ("time", prefix))
                values[:] = getattr(result, field)
            if wind is not None:
                nc.createDimension("wind", wind.shape[1])
                variable = nc.createVariable("wind", "d", ("time", "wind"))
                variable[:] = wind
                variable.units = "m/s"
                variable.layout = "layouts.WIND: " + " ".join(_wind_names())

    return atomic_write(path, write)


def _wind_names() -> tuple:
    from heliflight.wind import WIND

    return WIND.names


def _events_text(events) -> str:
    """The events as JSON (a list of their fields), "" if none."""
    return json.dumps([asdict(e) for e in events], sort_keys=True) if events else ""


def _events_of(text, fail) -> tuple:
    from heliflight.errors import InputError
    from heliflight.events import Event

    try:
        return tuple(Event(**fields) for fields in json.loads(text))
    except (ValueError, TypeError, InputError) as error:
        fail(f"events: {str(error)[:120]}, expected a JSON list of heliflight.events.Event fields")


def _checksum(model, names, arrays, wind=None, events="") -> str:
    """SHA-256 of the model, the names and the values; the wind and the events only when present
    (so that a schema-1 file's checksum reads the same)."""
    digest = hashlib.sha256(str(model).encode())
    for group in names:
        digest.update(("\x1f".join(group) + "\x1e").encode())
    for values in arrays if wind is None else [*arrays, wind]:
        values = np.ascontiguousarray(values, dtype="<f8")
        digest.update(str(values.shape).encode())
        digest.update(values.tobytes())
    if events:
        digest.update(("\x1d" + events).encode())
    return digest.hexdigest()


def _text(value) -> str:
    return value.decode("ascii") if isinstance(value, bytes) else str(value)


def _read(nc, path):
    """The checked contents of an open NetCDF file (ResultFileError naming ``path``)."""
    from heliflight.layout import CONTROL
    from heliflight.model import AIRCRAFT_OUTPUT
    from heliflight.simulate import MODELS, model_layout

    def fail(message):
        raise ResultFileError(f"{path}: {message}")

    attributes = nc._attributes
    if _text(attributes.get("title", b"")) != "heliflight simulation":
        fail("not a heliflight simulation result (no title 'heliflight simulation')")
    version = attributes.get("schema_version")
    try:
        version = int(np.asarray(version).ravel()[0])
    except (TypeError, ValueError, IndexError):
        fail(f"schema_version {version!r}, expected {SCHEMA_VERSION}")
    if version not in _READABLE_SCHEMAS:
        fail(f"schema_version {version}, expected one of {_READABLE_SCHEMAS}")
    model = _text(attributes.get("model", b""))
    if model not in MODELS:
        fail(f"model {model[:40]!r}, expected one of {sorted(MODELS)}")
    expected_names = {
        "state": tuple(model_layout(model).names),
        "demand": tuple(CONTROL.names),
        "output": tuple(AIRCRAFT_OUTPUT.names),
    }
    variables = nc.variables
    for name in ["time"] + [f"{p}{s}" for p, _, _ in _GROUPS for s in ("", "_name")]:
        if name not in variables:
            fail(f"variable {name!r} missing")
    time = variables["time"]
    if time.dimensions != ("time",) or time.typecode() != "d":
        fail(f"time: dimensions {time.dimensions} type {time.typecode()!r}, expected (time,) 'd'")
    data = {"time": np.array(time[:], dtype=float), "model": model}
    n = data["time"].shape[0]
    if n < 1 or not np.all(np.isfinite(data["time"])) or np.any(np.diff(data["time"]) <= 0):
        fail(f"time: {n} values, expected at least one, finite and increasing")
    for prefix, field, names in _GROUPS:
        values, labels = variables[prefix], variables[prefix + "_name"]
        if values.dimensions != ("time", prefix) or values.typecode() != "d":
            fail(
                f"{prefix}: dimensions {values.dimensions} type {values.typecode()!r}, "
                f"expected ('time', {prefix!r}) 'd'"
            )
        if labels.dimensions != (prefix, prefix + "_chars") or labels.typecode() != "c":
            fail(f"{prefix}_name: dimensions {labels.dimensions}, expected ({prefix!r}, chars)")
        array = np.array(values[:], dtype=float)
        try:
            text = tuple(b"".join(row).decode("ascii").rstrip() for row in labels[:])
        except UnicodeDecodeError:
            fail(f"{prefix}_name: not ASCII names")
        if text != expected_names[prefix]:
            fail(
                f"{prefix}_name: {len(text)} names, expected the {len(expected_names[prefix])} "
                f"names of the {model!r} model's layout"
            )
        if array.shape != (n, len(text)):
            fail(f"{prefix}: shape {array.shape}, expected ({n}, {len(text)}) for {n} times")
        if not np.all(np.isfinite(array)):
            fail(f"{prefix}: non-finite values")
        data[field], data[names] = array, text
    data["wind"] = _read_wind(variables, n, fail) if version >= 2 else None
    events = _text(attributes.get("events", b"")) if version >= 2 else ""
    data["events"] = _events_of(events, fail) if events else ()
    checksum = _text(attributes.get("checksum", b""))
    actual = _checksum(
        model,
        [data["state_names"], data["control_names"], data["output_names"]],
        [data["time"], data["states"], data["demands"], data["outputs"]],
        data["wind"],
        events,
    )
    if checksum != actual:
        fail("checksum mismatch: the file was changed or corrupted after it was written")
    return data


def _read_wind(variables, n, fail):
    """The (n, 12) wind of a run in a wind, None if the file has none."""
    if "wind" not in variables:
        return None
    wind = variables["wind"]
    shape = (n, len(_wind_names()))
    if wind.dimensions != ("time", "wind") or wind.typecode() != "d" or wind.shape != shape:
        fail(
            f"wind: dimensions {wind.dimensions} shape {wind.shape}, "
            f"expected ('time', 'wind') {shape}"
        )
    values = np.array(wind[:], dtype=float)
    if not np.all(np.isfinite(values)):
        fail("wind: non-finite values")
    return values


def load(path) -> SimulationResult:
    """Read a result written by ``save``; raises ResultFileError naming the file for anything
    missing, malformed, inconsistent or corrupted."""
    from scipy.io import netcdf_file

    try:
        with netcdf_file(path, "r", mmap=False) as nc:
            data = _read(nc, path)
    except ResultFileError:
        raise
    except OSError as error:
        raise ResultFileError(f"{path}: cannot read: {error.strerror or error}") from None
    except Exception as error:  # scipy's reader raises many types for a corrupted file
        raise ResultFileError(
            f"{path}: not a readable NetCDF result ({type(error).__name__}: "
            f"{str(error).splitlines()[0][:120] if str(error) else ''})"
        ) from None
    return SimulationResult(**data)


def to_pandas(result: SimulationResult):
    """One DataFrame indexed by time [s], columns the state, demand and output names."""
    import pandas as pd

    frames = [
        pd.DataFrame(
            getattr(result, field), columns=[f"{prefix}.{n}" for n in getattr(result, names)]
        )
        for prefix, field, names in _GROUPS
    ]
    if result.wind is not None:
        frames.append(pd.DataFrame(result.wind, columns=[f"wind.{n}" for n in _wind_names()]))
    return pd.concat(frames, axis=1).set_index(pd.Index(result.time, name="time"))


def to_xarray(result: SimulationResult):
    """An xarray Dataset with one variable per state, demand and output."""
    import xarray as xr

    variables = {
        f"{prefix}.{n}": ("time", getattr(result, field)[:, k])
        for prefix, field, names in _GROUPS
        for k, n in enumerate(getattr(result, names))
    }
    if result.wind is not None:
        variables.update(
            {f"wind.{n}": ("time", result.wind[:, k]) for k, n in enumerate(_wind_names())}
        )
    return xr.Dataset(variables, coords={"time": result.time})
