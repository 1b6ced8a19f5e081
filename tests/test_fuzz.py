"""The fuzz corpus of issue 13 (tests/fuzz/): mutated aircraft files and hostile command lines,
each answered by one line naming the field or option, or loaded / run honestly."""

import warnings
from pathlib import Path

import pytest

from heliflight import AircraftFileError, load_aircraft
from heliflight.cli import main
from heliflight.errors import AircraftWarning
from tests.test_aircraft_validation import _with_value
from tests.test_cli_errors import short_travel

CORPUS = Path(__file__).parent / "fuzz"


def _rows(name):
    lines = (CORPUS / name).read_text().splitlines()
    return [line.split("\t") for line in lines if line.strip() and not line.startswith("#")]


@pytest.mark.parametrize(("name", "value", "unit", "expected"), _rows("aircraft_mutations.tsv"))
def test_mutated_aircraft_files(tmp_path, name, value, unit, expected):
    path = tmp_path / "mutated.toml"
    path.write_text(_with_value(name, value, None if unit == "-" else unit))
    if expected == "LOADS" or expected.startswith("WARNS:"):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            aircraft = load_aircraft(path)
        messages = [str(w.message) for w in caught if issubclass(w.category, AircraftWarning)]
        if expected == "LOADS":
            assert not messages, messages
        else:
            assert any(expected.removeprefix("WARNS:") in m for m in messages), messages
        assert aircraft.parameter(name) > 0 or name not in ("mass", "rotor_radius")
        return
    with pytest.raises(AircraftFileError) as error:
        load_aircraft(path)
    message = str(error.value)
    assert str(path) in message and expected in message and "\n" not in message, message


@pytest.mark.parametrize(("file", "expected"), _rows("aircraft/expected.tsv"))
def test_malformed_aircraft_files(file, expected):
    path = CORPUS / "aircraft" / file
    with pytest.raises(AircraftFileError) as error:
        load_aircraft(path)
    message = str(error.value)
    assert file in message and expected in message and "\n" not in message, message


def test_every_corpus_file_is_listed():
    listed = {row[0] for row in _rows("aircraft/expected.tsv")}
    assert listed == {p.name for p in (CORPUS / "aircraft").glob("*.toml")}


@pytest.mark.parametrize(
    ("status", "expected", "arguments"), _rows("command_lines.tsv"), ids=lambda x: str(x)[:60]
)
def test_hostile_command_lines(tmp_path, capsys, status, expected, arguments):
    out = tmp_path / "out"
    out.mkdir()
    (out / "a_file").write_text("not a folder")
    short = short_travel(tmp_path)
    before = sorted(tmp_path.rglob("*"))
    argv = arguments.replace("{out}", str(out)).replace("{short}", str(short)).split(" ")
    try:
        code = main(argv)
    except SystemExit as exit:  # argparse
        code = exit.code
    err = capsys.readouterr().err
    assert code == int(status), err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0], err
    assert "Traceback" not in err
    assert sorted(tmp_path.rglob("*")) == before  # nothing written, not even a .part file
