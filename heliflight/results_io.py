"""Saving and loading simulation results (NetCDF, classic format, via scipy.io), written
atomically so that an interrupted save leaves no partial file; conversion to pandas or xarray
when those are installed."""

import numpy as np

from heliflight.files import atomic_write
from heliflight.simulate import SimulationResult

_GROUPS = (("state", "states", "state_names"), ("demand", "demands", "control_names"),
           ("output", "outputs", "output_names"))  # fmt: skip


def save(result: SimulationResult, path, attributes=None):
    """Write a NetCDF file: variables time, state, demand, output (SI) and their names."""
    from scipy.io import netcdf_file

    def write(tmp):
        with netcdf_file(tmp, "w", version=2) as nc:
            nc.title = "heliflight simulation"
            nc.model = result.model
            for key, value in (attributes or {}).items():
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

    return atomic_write(path, write)


def load(path) -> SimulationResult:
    from scipy.io import netcdf_file

    with netcdf_file(path, "r", mmap=False) as nc:
        data = {"time": nc.variables["time"][:].copy()}
        model = getattr(nc, "model", b"full")
        data["model"] = model.decode() if isinstance(model, bytes) else str(model)
        for prefix, field, names in _GROUPS:
            data[field] = nc.variables[prefix][:].copy()
            raw = nc.variables[prefix + "_name"][:]
            data[names] = tuple(b"".join(row).decode().rstrip() for row in raw)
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
    return pd.concat(frames, axis=1).set_index(pd.Index(result.time, name="time"))


def to_xarray(result: SimulationResult):
    """An xarray Dataset with one variable per state, demand and output."""
    import xarray as xr

    variables = {
        f"{prefix}.{n}": ("time", getattr(result, field)[:, k])
        for prefix, field, names in _GROUPS
        for k, n in enumerate(getattr(result, names))
    }
    return xr.Dataset(variables, coords={"time": result.time})
