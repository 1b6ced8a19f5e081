"""Aerofoil tables: the C81 format (reader and writer) and the common-grid table the blade-element
rotor interpolates (generated/aerofoil.py ``section_coefficients``).

C81 is the rotorcraft industry's fixed-column format (formats as Fortran edit descriptors):

- line 1: the title (A30), then six I2 counts: Mach numbers and angles of the lift table, of the
  drag table and of the moment table (NML, NAL, NMD, NAD, NMM, NAM);
- then for each of c_l, c_d, c_m in that order: one row of its Mach numbers (7X, 9F7.3; more
  than nine continue on the next lines, again after 7 blank columns), then one row per angle of
  attack: alpha [deg] and its coefficient at each Mach number (F7.2, 9F7.4; continuation lines
  7X, 9F7.4).

Fields are read by their columns (values may run together, "-180.00-1.2345"). Each coefficient
has its own grids; ``load_aerofoil`` resamples the three onto the union of their angle and Mach
lists, which is exact for the piecewise-bilinear interpolant the rotor uses (a bilinear function
on a cell stays bilinear on its sub-cells; outside a table's own Mach range both clamp).
Bad files raise heliflight.errors.InputError with one line naming the file, line, field, value
and what was expected. This module holds no physics: the shipped tables are built in
derivation/aerofoil.py.
"""

import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from heliflight.errors import InputError

AEROFOIL_DIR = Path(__file__).resolve().parent / "aircraft" / "aerofoils"
WIDTH = 7  # columns of every numeric field
PER_LINE = 9  # values per line after the first field
COEFFICIENTS = ("c_l", "c_d", "c_m")
_DECIMALS = {"mach": 3, "alpha": 2, "value": 4}


@dataclass(frozen=True)
class C81Table:
    """One coefficient's table as a C81 file holds it: its own Mach and angle lists."""

    mach: np.ndarray  # (n_mach,) [-]
    alpha_deg: np.ndarray  # (n_alpha,) [deg]
    values: np.ndarray  # (n_alpha, n_mach)


@dataclass(frozen=True)
class C81Data:
    """The content of a C81 file: the title and the lift, drag and moment tables."""

    name: str
    c_l: C81Table
    c_d: C81Table
    c_m: C81Table


@dataclass(frozen=True)
class AerofoilTable:
    """c_l, c_d, c_m (n_alpha, n_mach) on one common grid: alpha_grid [rad], mach_grid [-]."""

    name: str
    source: str
    alpha_grid: np.ndarray
    mach_grid: np.ndarray
    c_l: np.ndarray
    c_d: np.ndarray
    c_m: np.ndarray

    def arrays(self) -> tuple:
        """The arguments after (alpha, mach) of generated.aerofoil.section_coefficients."""
        return (self.alpha_grid, self.mach_grid, self.c_l, self.c_d, self.c_m)


def _fail(path, line, field, value, expected):
    where = f"{path}:{line}" if line else str(path)
    raise InputError(f"{where}: {field} = {value!r}, expected {expected}")


class _Lines:
    """The file's lines with their numbers, read one at a time."""

    def __init__(self, path: Path):
        self.path = path
        try:
            self.lines = path.read_text(encoding="ascii").splitlines()
        except (OSError, UnicodeDecodeError) as error:
            raise InputError(f"{path}: cannot read a C81 file ({error})") from None
        self.at = 0

    def next(self, what: str) -> tuple[int, str]:
        if self.at >= len(self.lines):
            _fail(self.path, len(self.lines), what, "end of file", "more lines")
        self.at += 1
        return self.at, self.lines[self.at - 1].rstrip()


def _fields(lines: _Lines, count: int, first: bool, what: str) -> list[float]:
    """count numbers in 7-column fields: the first line's from column 1 (first) or column 8, each
    continuation line's from column 8, nine a line after the first field."""
    values = []
    number, text = lines.next(what)
    start, room = (0, PER_LINE + 1) if first else (WIDTH, PER_LINE)
    while True:
        take = min(room, count - len(values))
        end = start + take * WIDTH
        if len(text) > end:
            _fail(
                lines.path,
                number,
                f"{what} line width",
                len(text),
                f"at most {end} columns ({take} fields of {WIDTH})",
            )
        if text[:start].strip():
            _fail(lines.path, number, f"{what} columns 1-{start}", text[:start], "blank")
        for k in range(take):
            lo = start + k * WIDTH
            field = text[lo : lo + WIDTH]
            try:
                value = float(field)
            except ValueError:
                _fail(
                    lines.path,
                    number,
                    f"{what} field {len(values) + 1}",
                    field,
                    f"a number in columns {lo + 1}-{lo + WIDTH}",
                )
            if not math.isfinite(value):
                _fail(lines.path, number, f"{what} field {len(values) + 1}", field, "finite")
            values.append(value)
        if len(values) == count:
            return values
        number, text = lines.next(what)
        start, room = WIDTH, PER_LINE


def _ascending(path, what, values) -> None:
    bad = np.flatnonzero(np.diff(values) <= 0)
    if bad.size:
        k = int(bad[0])
        _fail(
            path,
            0,
            f"{what} entry {k + 2}",
            float(values[k + 1]),
            f"strictly ascending (after {float(values[k])})",
        )


def _read_table(lines: _Lines, name: str, n_mach: int, n_alpha: int) -> C81Table:
    mach = np.array(_fields(lines, n_mach, first=False, what=f"{name} Mach numbers"))
    _ascending(lines.path, f"{name} Mach numbers", mach)
    if mach[0] < 0:
        _fail(lines.path, 0, f"{name} Mach numbers entry 1", float(mach[0]), "at least 0")
    rows = [
        _fields(lines, n_mach + 1, first=True, what=f"{name} row {k + 1}") for k in range(n_alpha)
    ]
    data = np.array(rows)
    alpha = data[:, 0]
    _ascending(lines.path, f"{name} angles of attack", alpha)
    if alpha[0] < -180.0 or alpha[-1] > 180.0:
        _fail(
            lines.path,
            0,
            f"{name} angles of attack",
            (alpha[0], alpha[-1]),
            "within [-180, 180] deg",
        )
    return C81Table(mach, alpha, data[:, 1:])


def read_c81(path) -> C81Data:
    """The title and three tables of a C81 file (module docstring); InputError if malformed."""
    path = Path(path)
    lines = _Lines(path)
    number, header = lines.next("header")
    if len(header) > 42 or len(header) < 31:
        _fail(path, number, "header width", len(header), "31-42 columns (A30, 6I2)")
    counts = []
    for k, label in enumerate(("NML", "NAL", "NMD", "NAD", "NMM", "NAM")):
        field = header[30 + 2 * k : 32 + 2 * k]
        try:
            counts.append(int(field))
        except ValueError:
            _fail(
                path,
                number,
                f"header {label} (columns {31 + 2 * k}-{32 + 2 * k})",
                field,
                "an integer (I2)",
            )
        if counts[-1] < 1:
            _fail(path, number, f"header {label}", counts[-1], "at least 1")
    tables = [
        _read_table(lines, c, counts[2 * k], counts[2 * k + 1]) for k, c in enumerate(COEFFICIENTS)
    ]
    return C81Data(header[:30].strip(), *tables)


def _union_table(data: C81Data, name: str, source: str) -> AerofoilTable:
    alpha = np.unique(np.concatenate([getattr(data, c).alpha_deg for c in COEFFICIENTS]))
    mach = np.unique(np.concatenate([getattr(data, c).mach for c in COEFFICIENTS]))
    resampled = {c: _bilinear(getattr(data, c), alpha, mach) for c in COEFFICIENTS}
    return AerofoilTable(name, source, np.deg2rad(alpha), mach, **resampled)


def _bilinear(table: C81Table, alpha_deg, mach) -> np.ndarray:
    """The table's bilinear interpolant (clamped at its edges) at every (alpha, Mach) pair."""
    by_alpha = np.array([np.interp(alpha_deg, table.alpha_deg, col) for col in table.values.T])
    return np.array([np.interp(mach, table.mach, row) for row in by_alpha.T])


def load_aerofoil(path, full_range: bool = False) -> AerofoilTable:
    """A C81 file as one AerofoilTable on the union grids (alpha in rad). full_range: require
    every table to cover -180 to 180 deg (reversed flow and stall, issue 14)."""
    path = Path(path)
    if not path.is_absolute() and not path.exists():
        path = AEROFOIL_DIR / path
    data = read_c81(path)
    if full_range:
        for c in COEFFICIENTS:
            alpha = getattr(data, c).alpha_deg
            if alpha[0] != -180.0 or alpha[-1] != 180.0:
                _fail(
                    path,
                    0,
                    f"{c} angles of attack",
                    (float(alpha[0]), float(alpha[-1])),
                    "a full-range table from -180 to 180 deg",
                )
        for c in COEFFICIENTS:
            values = getattr(data, c).values
            if not np.array_equal(values[0], values[-1]):
                _fail(path, 0, f"{c} at 180 deg", values[-1].tolist(),
                      f"its values at -180 deg, {values[0].tolist()} (one angle)")  # fmt: skip
    return _union_table(data, data.name, str(path))


def _format(value: float, kind: str, path, what: str) -> str:
    text = f"{value:{WIDTH}.{_DECIMALS[kind]}f}"
    if len(text) > WIDTH or not math.isfinite(value):
        _fail(path, 0, what, value, f"a finite value that fits F{WIDTH}.{_DECIMALS[kind]}")
    return text


def _rows(first: str, values: list[str]) -> list[str]:
    lines = [first + "".join(values[:PER_LINE])]
    for k in range(PER_LINE, len(values), PER_LINE):
        lines.append(" " * WIDTH + "".join(values[k : k + PER_LINE]))
    return lines


def c81_text(data) -> str:
    """The C81 text of a C81Data or an AerofoilTable (its three tables on the common grid)."""
    if isinstance(data, AerofoilTable):
        alpha = np.rad2deg(data.alpha_grid)
        data = C81Data(
            data.name, *(C81Table(data.mach_grid, alpha, getattr(data, c)) for c in COEFFICIENTS)
        )
    if len(data.name) > 30:
        _fail("C81", 0, "title", data.name, "at most 30 characters")
    counts = []
    for c in COEFFICIENTS:
        table = getattr(data, c)
        for what, n in (("Mach numbers", table.mach.size), ("angles", table.alpha_deg.size)):
            if not 1 <= n <= 99:
                _fail("C81", 0, f"{c} {what} count", n, "1-99 (I2)")
        counts += [table.mach.size, table.alpha_deg.size]
    lines = [f"{data.name:<30}" + "".join(f"{n:2d}" for n in counts)]
    for c in COEFFICIENTS:
        table = getattr(data, c)
        _ascending("C81", f"{c} Mach numbers", table.mach)
        _ascending("C81", f"{c} angles of attack", table.alpha_deg)
        mach = [_format(m, "mach", "C81", f"{c} Mach number") for m in table.mach]
        lines += _rows(" " * WIDTH, mach)
        for a, row in zip(table.alpha_deg, np.asarray(table.values), strict=True):
            values = [_format(v, "value", "C81", f"{c} at alpha {a} deg") for v in row]
            lines += _rows(_format(a, "alpha", "C81", f"{c} alpha"), values)
    return "\n".join(lines) + "\n"


def write_c81(data, path) -> Path:
    """Write a C81Data or an AerofoilTable as a C81 file, atomically (a temporary file in the
    same folder renamed over path: never half-written)."""
    path = Path(path)
    text = c81_text(data)
    handle, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="ascii", newline="\n") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
