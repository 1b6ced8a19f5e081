"""Emit derivation.layouts as generated/layouts.py: index constants and name tuples, and the
tables of the assembled aircraft that the runtime reads (derivation.aircraft.tables: the
sub-models, the rows and columns of aircraft_loads)."""

from derivation.emit import banner
from derivation.layouts import CONSTANTS, LAYOUTS


def emit_layouts(generator: str, digest: str, tables: dict | None = None) -> str:
    lines = [
        banner(generator, "layouts", digest),
        '"""State, control and parameter layouts: index constants, symbols, names, units."""',
        "",
        f'DERIVATION_SHA256 = "{digest}"',
    ]
    for kind, layout in LAYOUTS.items():
        if len({v.name for v in layout}) != len(layout) or len({v.symbol for v in layout}) != len(
            layout
        ):
            raise ValueError(f"duplicate entry in layout {kind}")
        lines += ["", f"# {kind.lower()} layout", f"N_{kind} = {len(layout)}"]
        for i, var in enumerate(layout):
            lines.append(
                f"{kind}_{var.name.upper()} = {i}  # {var.symbol} [{var.unit}]: {var.meaning}"
            )
        for field in ("symbol", "name", "unit", "meaning", "default"):
            values = "".join(f"\n    {getattr(var, field)!r}," for var in layout)
            lines.append(f"{kind}_{field.upper()}S = ({values}\n)")
    lines += ["", "# constants (derivation.layouts.CONSTANTS)"]
    lines += [f"{name} = {value!r}" for name, value in CONSTANTS.items()]
    if tables:
        lines += ["", "# tables of the assembled aircraft (derivation.aircraft.tables)"]
        for name, values in tables.items():
            entries = "".join(f"\n    {value!r}," for value in values)
            lines.append(f"{name} = ({entries}\n)")
    return "\n".join(lines) + "\n"
