"""Write generated/ from the derivation: ``python -m derivation.generate [--out DIR] [--check]``.

Without --check it (re)writes DIR (default: generated/ beside derivation/). With --check it
generates into a temporary folder, compares with DIR, prints a unified diff of any difference and
exits 1. Output is deterministic (tests regenerate under different hash seeds and compare); sympy
is pinned exactly in pyproject.toml because its printing and cse can change between versions.

Each generated file's text is cached (build/generate-cache/, or --cache DIR) under a key made of
the exact bytes of every derivation file it depends on (derivation.cache), so a run derives only
the modules whose sources changed; --no-cache derives everything (a fresh clone has no cache and
does). The cached text carries a placeholder for the source hash, filled in at each run.
"""

import argparse
import difflib
import importlib
import os
import sys
import tempfile
from pathlib import Path

DERIVATION_DIR = Path(__file__).resolve().parent
DEFAULT_OUT = DERIVATION_DIR.parent / "generated"
DEFAULT_CACHE = DERIVATION_DIR.parent / "build" / "generate-cache"
GENERATOR = "derivation/generate.py"

# The derivation modules emitted to generated/<name>.py, in the order they are rendered.
MODULES = (
    "axes",
    "blade_kinematics",
    "rotor",
    "inflow",
    "blades",
    "lag",
    "blade_element",
    "fuselage",
    "empennage",
    "atmosphere",
    "controls",
    "quaternion",
    "aircraft",
    "trim",
    "turbulence",
    "aerofoil",
)
# What each generated file is written by, besides its own module: generated/<file> -> the
# derivation modules (with their imports) that make its text.
WRITERS = {
    **{name + ".py": (name, "emit") for name in MODULES},
    "layouts.py": ("aircraft", "layouts_emit"),
    "integrators.py": ("integrators",),
}
# The files that take longest to derive and emit, slowest first (scheduled first when several
# processes share the work).
SLOWEST = ("aircraft.py", "inflow.py", "layouts.py")


def _modules():
    return {name: importlib.import_module("derivation." + name) for name in MODULES}


def _render_one(file_name: str, digest: str) -> str:
    """The text of one generated file, derived afresh."""
    if file_name == "layouts.py":
        from derivation.layouts_emit import emit_layouts

        tables = importlib.import_module("derivation.aircraft").tables()
        return emit_layouts(GENERATOR, digest, tables)
    if file_name == "integrators.py":
        from derivation import integrators

        return integrators.render(GENERATOR, digest)
    from derivation.emit import emit_module

    name = file_name[:-3]
    module = importlib.import_module("derivation." + name)
    doc = module.__doc__.strip().split("\n\n")[0]
    text = emit_module(name, doc, module.functions(), GENERATOR, digest)
    if hasattr(module, "numerics"):  # numerical kernels printed verbatim (docs/design.md)
        text += module.numerics()
    return text


def render(cache_dir: Path | None = None, jobs: int = 1) -> dict[str, str]:
    """File name -> text of every generated file; with cache_dir, texts whose sources are
    unchanged are read from it and the others derived (in `jobs` processes) and stored."""
    from derivation.cache import TextCache
    from derivation.source_hash import derivation_sha256

    digest = derivation_sha256(DERIVATION_DIR)
    cache = TextCache(cache_dir, DERIVATION_DIR, GENERATOR) if cache_dir else None
    files = {}
    for file_name in WRITERS:
        files[file_name] = cache.get(file_name, WRITERS[file_name], digest) if cache else None
    missing = [name for name, text in files.items() if text is None]
    placeholder = cache.PLACEHOLDER if cache else digest
    for file_name, text in zip(missing, _render_all(missing, placeholder, jobs), strict=True):
        files[file_name] = cache.put(file_name, WRITERS[file_name], text, digest) if cache else text
    files["__init__.py"] = _package_init(digest, sorted(files))
    return files


def _render_all(file_names, digest: str, jobs: int) -> list[str]:
    """_render_one of each file, in `jobs` fresh processes (each derives what its files import)
    or, with jobs 1, here; the slowest files first (SLOWEST)."""
    if jobs <= 1 or len(file_names) <= 1:
        return [_render_one(name, digest) for name in file_names]
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    order = sorted(file_names, key=lambda n: SLOWEST.index(n) if n in SLOWEST else len(SLOWEST))
    context = multiprocessing.get_context("spawn")  # nothing derived inherited from here
    with ProcessPoolExecutor(jobs, mp_context=context, max_tasks_per_child=1) as pool:
        futures = {name: pool.submit(_render_one, name, digest) for name in order}
        return [futures[name].result() for name in file_names]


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
    parser.add_argument("--cache", type=Path, default=DEFAULT_CACHE, help="cache of emitted text")
    parser.add_argument("--no-cache", action="store_true", help="derive every module afresh")
    parser.add_argument(
        "--jobs", type=int, default=min(2, os.cpu_count() or 1), help="processes (default: 2)"
    )
    args = parser.parse_args(argv)
    files = render(None if args.no_cache else args.cache, args.jobs)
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
