"""Write generated/ from the derivation: ``python -m derivation.generate [--out DIR] [--check]``.

Without --check it (re)writes DIR (default: generated/ beside derivation/). With --check it
generates into a temporary folder, compares with DIR, prints a unified diff of any difference and
exits 1. Output is deterministic (tests regenerate under different hash seeds and compare); sympy
is pinned exactly in pyproject.toml because its printing and cse can change between versions.
"""

import argparse
import difflib
import sys
import tempfile
from pathlib import Path

DERIVATION_DIR = Path(__file__).resolve().parent
DEFAULT_OUT = DERIVATION_DIR.parent / "generated"
GENERATOR = "derivation/generate.py"


def _modules():
    from derivation import (
        aircraft,
        atmosphere,
        axes,
        blade_element,
        blade_kinematics,
        blades,
        controls,
        empennage,
        fuselage,
        inflow,
        lag,
        quaternion,
        rotor,
        trim,
        turbulence,
    )

    return {
        "axes": axes,
        "blade_kinematics": blade_kinematics,
        "rotor": rotor,
        "inflow": inflow,
        "blades": blades,
        "lag": lag,
        "blade_element": blade_element,
        "fuselage": fuselage,
        "empennage": empennage,
        "atmosphere": atmosphere,
        "controls": controls,
        "quaternion": quaternion,
        "aircraft": aircraft,
        "trim": trim,
        "turbulence": turbulence,
    }


def render() -> dict[str, str]:
    """File name -> text of every generated file."""
    from derivation.emit import emit_module
    from derivation.layouts_emit import emit_layouts
    from derivation.source_hash import derivation_sha256

    digest = derivation_sha256(DERIVATION_DIR)
    modules = _modules()
    files = {"layouts.py": emit_layouts(GENERATOR, digest, modules["aircraft"].tables())}
    for name, module in modules.items():
        doc = module.__doc__.strip().split("\n\n")[0]
        text = emit_module(name, doc, module.functions(), GENERATOR, digest)
        files[name + ".py"] = text
    from derivation import integrators

    files["integrators.py"] = integrators.render(GENERATOR, digest)
    files["__init__.py"] = _package_init(digest, sorted(files))
    return files


def _package_init(digest: str, names) -> str:
    from derivation.emit import banner

    modules = ", ".join(repr(n[:-3]) for n in names)
    return (
        banner(GENERATOR, "(package)", digest)
        + '"""Emitted code; imported by the runtime as heliflight.generated."""\n\n'
        + f'DERIVATION_SHA256 = "{digest}"\nMODULES = ({modules},)\n'
    )


def write(out_dir: Path, files: dict[str, str]) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    for stale in out_dir.glob("*.py"):
        if stale.name not in files:
            stale.unlink()
    for name, text in files.items():
        tmp = out_dir / (name + ".tmp")
        tmp.write_text(text)
        tmp.replace(out_dir / name)


def compare(expected_dir: Path, actual_dir: Path) -> list[str]:
    """Unified diff lines between two generated folders (empty when identical)."""
    names = sorted(
        {p.name for p in expected_dir.glob("*.py")} | {p.name for p in actual_dir.glob("*.py")}
    )
    lines = []
    for name in names:
        a, b = expected_dir / name, actual_dir / name
        old = a.read_text().splitlines(keepends=True) if a.exists() else []
        new = b.read_text().splitlines(keepends=True) if b.exists() else []
        lines += difflib.unified_diff(old, new, "committed/" + name, "regenerated/" + name)
    return lines


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="generated folder")
    parser.add_argument("--check", action="store_true", help="compare instead of writing")
    args = parser.parse_args(argv)
    files = render()
    if not args.check:
        write(args.out, files)
        print(f"wrote {len(files)} files to {args.out}")
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        write(Path(tmp), files)
        diff = compare(args.out, Path(tmp))
    if diff:
        sys.stdout.writelines(diff)
        print(f"\n{args.out} differs from its derivation: run `make generate` (and commit).")
        return 1
    print(f"{args.out} is in sync with derivation/.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
