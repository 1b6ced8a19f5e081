"""Result files (issue 13): schema version and checksum stored, every corruption refused with the
file's name, SIGTERM during a save leaves neither a .part file nor a changed old file."""

import os
import signal

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from heliflight import results_io
from heliflight.errors import Interrupted, ResultFileError
from heliflight.files import atomic_write
from heliflight.layout import CONTROL
from heliflight.model import AIRCRAFT_OUTPUT, AIRCRAFT_STATE
from heliflight.simulate import SimulationResult


def _result(n=41, seed=1):
    rng = np.random.default_rng(seed)
    return SimulationResult(
        np.arange(n) * 0.01,
        rng.normal(size=(n, len(AIRCRAFT_STATE))),
        rng.normal(size=(n, len(CONTROL))),
        rng.normal(size=(n, len(AIRCRAFT_OUTPUT))),
    )


def _same(a, b):
    return (
        a.model == b.model
        and a.state_names == b.state_names
        and a.output_names == b.output_names
        and all(
            np.array_equal(getattr(a, f), getattr(b, f))
            for f in ("time", "states", "demands", "outputs")
        )
        and (a.wind is None) == (b.wind is None)
        and (a.wind is None or np.array_equal(a.wind, b.wind))
        and a.events == b.events
    )


def _windy(n=41):
    """A result with a wind history and two events (a jam and an engine failure)."""
    from dataclasses import replace

    from heliflight.events import Event
    from heliflight.wind import WIND

    wind = np.random.default_rng(7).normal(size=(n, len(WIND)))
    events = (Event("jam", 0.1, channel=CONTROL.names[1]), Event("engine_failure", 0.2))
    return replace(_result(n), wind=wind, events=events)


def test_round_trip_keeps_the_wind_and_the_events(tmp_path):
    run = _windy()
    back = results_io.load(results_io.save(run, tmp_path / "windy.nc"))
    assert _same(back, run) and back.events[1].kind == "engine_failure"
    frame = results_io.to_pandas(back)
    assert np.array_equal(frame[f"wind.{results_io._wind_names()[4]}"].to_numpy(), run.wind[:, 4])


def test_a_changed_wind_or_event_fails_the_checksum(tmp_path):
    good = results_io.save(_windy(), tmp_path / "good.nc")
    bad = _rewrite(good, tmp_path / "bad.nc", _edit("wind", lambda a: a * 1.01))
    with pytest.raises(ResultFileError, match="checksum"):
        results_io.load(bad)
    from scipy.io import netcdf_file

    with netcdf_file(good, "r", mmap=False) as nc:
        events = nc.events.decode()
    assert '"engine_failure"' in events

    def other_event(arrays, dims):
        return arrays, dims

    moved = _rewrite(good, tmp_path / "moved.nc", other_event)
    with netcdf_file(moved, "a", mmap=False) as nc:
        nc.events = events.replace("0.2", "0.3")
    with pytest.raises(ResultFileError, match="checksum"):
        results_io.load(moved)
    with netcdf_file(moved, "a", mmap=False) as nc:
        nc.events = '[{"kind": "meteor", "start": 1.0}]'
    with pytest.raises(ResultFileError, match="events: event kind"):
        results_io.load(moved)


def test_schema_1_files_still_load(tmp_path):
    """A file written before the wind and events were stored: schema 1, the old checksum."""
    from scipy.io import netcdf_file

    run = _result()
    path = results_io.save(run, tmp_path / "new.nc")
    with netcdf_file(path, "a", mmap=False) as nc:
        nc.schema_version = 1
    back = results_io.load(path)
    assert _same(back, run) and back.wind is None and back.events == ()


def test_round_trip_stores_schema_and_checksum(tmp_path):
    from scipy.io import netcdf_file

    run = _result()
    path = results_io.save(run, tmp_path / "run.nc", {"aircraft": "Bo105"})
    assert _same(results_io.load(path), run)
    with netcdf_file(path, "r", mmap=False) as nc:
        assert int(nc.schema_version) == results_io.SCHEMA_VERSION
        assert len(nc.checksum) == 64


def _rewrite(path, out, change):
    """Copy a result file with ``change(name, array)`` applied to the variables (raw NetCDF,
    bypassing save, so that the checksum is the old one unless ``change`` is None)."""
    from scipy.io import netcdf_file

    with netcdf_file(path, "r", mmap=False) as src, netcdf_file(out, "w", version=2) as dst:
        for key, value in src._attributes.items():
            setattr(dst, key, value)
        arrays = {k: v[:].copy() for k, v in src.variables.items()}
        dims = {k: v.dimensions for k, v in src.variables.items()}
        arrays, dims = change(arrays, dims)
        sizes = {}
        for k, a in arrays.items():
            for d, size in zip(dims[k], a.shape, strict=True):
                sizes[d] = size
        for d, size in sizes.items():
            dst.createDimension(d, size)
        for k, a in arrays.items():
            dst.createVariable(k, a.dtype.char if a.dtype.char != "S" else "c", dims[k])[:] = a
    return out


def _edit(name, function):
    def change(arrays, dims):
        arrays[name] = function(arrays[name])
        return arrays, dims

    return change


CORRUPTIONS = {
    "one state value changed": (_edit("state", lambda a: a + np.eye(*a.shape)), "checksum"),
    "a state of 5 rows against 41 times": (
        lambda arrays, dims: (
            {**arrays, "state": arrays["state"][:5]},
            {**dims, "state": ("short", "state")},
        ),
        "state: dimensions",
    ),
    "a state name changed": (
        _edit("state_name", lambda a: np.where(a == b"u", b"x", a)),
        "state_name",
    ),
    "time not increasing": (_edit("time", lambda a: a[::-1].copy()), "time"),
    "a demand missing": (
        lambda arrays, dims: ({k: v for k, v in arrays.items() if k != "demand"}, dims),
        "'demand' missing",
    ),
}


@pytest.mark.parametrize("case", sorted(CORRUPTIONS))
def test_corrupted_files_fail_naming_the_file(tmp_path, case):
    change, expected = CORRUPTIONS[case]
    good = results_io.save(_result(), tmp_path / "good.nc")
    bad = _rewrite(good, tmp_path / "bad.nc", change)
    with pytest.raises(ResultFileError) as error:
        results_io.load(bad)
    message = str(error.value)
    assert str(bad) in message and expected in message and "\n" not in message, message


def test_not_a_result_file(tmp_path):
    for content in (b"", b"CDF\x01garbage", b"hello world" * 100):
        path = tmp_path / "x.nc"
        path.write_bytes(content)
        with pytest.raises(ResultFileError, match="x.nc"):
            results_io.load(path)
    with pytest.raises(ResultFileError, match="missing.nc: cannot read"):
        results_io.load(tmp_path / "missing.nc")


GOOD_BYTES = {}


@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(position=st.floats(0.0, 1.0, exclude_max=True), byte=st.integers(0, 255))
def test_property_a_flipped_byte_never_loads_changed_data(tmp_path, position, byte):
    run = _result(n=11)
    if not GOOD_BYTES:
        GOOD_BYTES["data"] = results_io.save(run, tmp_path / "good.nc").read_bytes()
    data = bytearray(GOOD_BYTES["data"])
    index = int(position * len(data))
    data[index] = byte
    path = tmp_path / "flipped.nc"
    path.write_bytes(bytes(data))
    try:
        back = results_io.load(path)
    except ResultFileError as error:
        assert "flipped.nc" in str(error) and "\n" not in str(error)
        return
    assert _same(back, run)  # loading is allowed only when nothing that matters changed


def test_sigterm_during_a_save_removes_the_part_file_and_keeps_the_old_one(tmp_path):
    path = atomic_write(tmp_path / "result.txt", lambda tmp: tmp.write_text("old"))

    def killed(tmp):
        tmp.write_text("half-writ")
        os.kill(os.getpid(), signal.SIGTERM)

    with pytest.raises(Interrupted) as error:
        atomic_write(path, killed)
    assert error.value.signum == signal.SIGTERM
    assert path.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["result.txt"]
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # the handler is restored


def test_a_part_file_left_by_a_killed_writer_is_removed_by_the_next_write(tmp_path):
    import subprocess
    import sys

    from heliflight.files import atomic_write_text

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)  # fmt: skip
    stale = tmp_path / f".result.txt.{dead.stdout.strip()}.abc123.part"
    stale.write_text("half")
    alive = tmp_path / f".result.txt.{os.getppid()}.def456.part"  # a running writer: kept
    alive.write_text("in progress")
    atomic_write_text(tmp_path / "result.txt", "new")
    assert sorted(p.name for p in tmp_path.iterdir()) == [alive.name, "result.txt"]


def test_saved_files_get_the_users_permissions_not_mkstemps(tmp_path):
    """mkstemp makes 0600 files: a result must be readable as any file the user creates is."""
    previous = os.umask(0o022)
    try:
        path = results_io.save(_result(n=3), tmp_path / "shared.nc")
        assert path.stat().st_mode & 0o777 == 0o644
        os.umask(0o077)
        path = results_io.save(_result(n=3), tmp_path / "private.nc")
        assert path.stat().st_mode & 0o777 == 0o600
    finally:
        os.umask(previous)
