"""The generator's cache of emitted text (derivation.generate): one file per generated module,
keyed by what its text can depend on, so that `make generate` and `make check-generated` derive
only the modules whose sources changed.

The key of a generated file is a sha256 over: the exact bytes (comments and docstrings
included: a docstring may reach the emitted text) of every derivation file its writers import,
followed transitively through `import derivation.x` / `from derivation import x` statements
anywhere in a file (function-level imports too); the generator's own file; the Python and sympy
versions. An entry is its text with PLACEHOLDER where the source hash goes (the hash covers every
derivation file, so it changes when any does; the text otherwise need not). Nothing else is
read by a derivation (no data files): tests/test_generated_sync.py checks that a cached run and
a run from scratch give the same bytes.
"""

import ast
import hashlib
import os
import platform
from pathlib import Path

import sympy

KEEP = 3  # entries kept per generated file (most recent first)


def imported_modules(source: str, package: str = "derivation") -> set[str]:
    """Names of the package's modules that a source imports (at any depth of the file)."""
    found = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            for alias in node.names:
                parts = alias.name.split(".")
                if parts[0] == package and len(parts) > 1:
                    found.add(parts[1])
        elif isinstance(node, ast.ImportFrom):
            parts = (node.module or "").split(".")
            if node.level == 1 or parts[0] == package:
                inner = parts[1:] if node.level == 0 else [p for p in parts if p]
                if inner:
                    found.add(inner[0])
                else:  # from derivation import a, b: modules (or names of __init__)
                    found.update(alias.name for alias in node.names)
    return found


class TextCache:
    """Emitted text by generated file name, in a folder (created when first written)."""

    PLACEHOLDER = "<derivation-sources-sha256>"

    def __init__(self, folder: Path, derivation_dir: Path, generator: str):
        self.folder = Path(folder)
        self.root = Path(derivation_dir)
        self.generator = self.root.parent / generator
        self._bytes = {}

    def _source(self, name: str) -> bytes | None:
        if name not in self._bytes:
            path = self.root / f"{name}.py"
            self._bytes[name] = path.read_bytes() if path.is_file() else None
        return self._bytes[name]

    def sources(self, writers) -> list[str]:
        """The derivation modules the writers import, transitively, themselves included."""
        seen, todo = set(), list(writers) + ["__init__"]
        while todo:
            name = todo.pop()
            if name in seen or self._source(name) is None:
                continue
            seen.add(name)
            todo += imported_modules(self._source(name).decode("utf-8"))
        return sorted(seen)

    def key(self, writers) -> str:
        digest = hashlib.sha256()
        versions = f"python {platform.python_version()} sympy {sympy.__version__}"
        digest.update(versions.encode() + b"\0" + self.generator.read_bytes() + b"\0")
        for name in self.sources(writers):
            digest.update(name.encode() + b"\0" + self._source(name) + b"\0")
        return digest.hexdigest()[:32]

    def _path(self, file_name: str, writers) -> Path:
        return self.folder / f"{file_name[:-3]}-{self.key(writers)}.py"

    def get(self, file_name: str, writers, digest: str) -> str | None:
        """The cached text with the source hash filled in, or None."""
        try:
            text = self._path(file_name, writers).read_text()
        except OSError:
            return None
        return text.replace(self.PLACEHOLDER, digest)

    def put(self, file_name: str, writers, text: str, digest: str) -> str:
        """Store text (with PLACEHOLDER for the hash); return it with the hash filled in."""
        path = self._path(file_name, writers)
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
            tmp.write_text(text)
            tmp.replace(path)
            older = sorted(
                (p for p in self.folder.glob(f"{file_name[:-3]}-*.py") if p != path),
                key=lambda p: p.stat().st_mtime,
                reverse=True,
            )
            for old in older[KEEP - 1 :]:
                old.unlink(missing_ok=True)
        except OSError:
            pass  # an unwritable folder: derived again next time
        return text.replace(self.PLACEHOLDER, digest)
