"""The hash that ties generated/ to the derivation sources it came from.

Used by the generator (written into every banner) and, when derivation/ sits beside generated/,
by the runtime's import-time check (heliflight._sync loads this file by path), so that both
compute it the same way.

What is hashed is each module's code, not its text: the abstract syntax tree with docstrings
removed (comments never reach it), written out by _canonical below in a form that does not
depend on the Python version (ast.dump's output does: 3.13 leaves out empty fields, 3.12 added
type_params). So a comment or docstring edit in derivation/ does not make generated/ out of
date; any change to code, names or string literals does. A module docstring that the generator
copies into a generated file is text only: `make check-generated` still compares every byte.
"""

import ast
import hashlib
import json
import os
from pathlib import Path

# Per file, the sha256 of its bytes -> its code digest, so that the runtime's check at every
# import parses only files that changed (parsing the derivation takes ~0.1 s). Keyed by the exact
# bytes, the memo cannot change the result (tests/test_generated_sync.py checks both ways).
MEMO = Path("__pycache__") / "heliflight_code_digests.json"


def _is_docstring(node) -> bool:
    return (
        isinstance(node, ast.Expr)
        and isinstance(node.value, ast.Constant)
        and isinstance(node.value.value, str)
    )


def _canonical(node) -> str:
    """One line per tree: node type, then its non-empty fields by name (positions left out), the
    docstring of every module, class and function dropped."""
    if isinstance(node, ast.AST):
        fields = []
        for name, value in ast.iter_fields(node):
            if name == "body" and isinstance(
                node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef
            ):
                value = value[1:] if value and _is_docstring(value[0]) else value
            if value is None or value == []:
                continue
            fields.append(f"{name}={_canonical(value)}")
        return f"{type(node).__name__}({', '.join(fields)})"
    if isinstance(node, list):
        return "[" + ", ".join(_canonical(item) for item in node) + "]"
    return repr(node)


def code_digest(source: str) -> bytes:
    """sha256 of one module's code (its canonical syntax tree without docstrings)."""
    return hashlib.sha256(_canonical(ast.parse(source)).encode()).digest()


def derivation_sha256(derivation_dir: Path, memo: bool = True) -> str:
    """sha256 over every .py file below derivation_dir, sorted by relative path: the path and
    the code_digest of the file's code (looked up by the file's bytes in MEMO when memo)."""
    digest = hashlib.sha256()
    root = Path(derivation_dir)
    known = _read_memo(root) if memo else {}
    used = {}
    for path in sorted(root.rglob("*.py"), key=lambda p: p.relative_to(root).as_posix()):
        if "__pycache__" in path.parts:
            continue
        raw = path.read_bytes()
        key = hashlib.sha256(raw).hexdigest()
        code = known.get(key) or code_digest(raw.decode("utf-8")).hex()
        used[key] = code
        digest.update(path.relative_to(root).as_posix().encode() + b"\0")
        digest.update(bytes.fromhex(code) + b"\0")
    if memo and used != known:
        _write_memo(root, used)
    return digest.hexdigest()


def _read_memo(root: Path) -> dict:
    try:
        known = json.loads((root / MEMO).read_text())
    except (OSError, ValueError):
        return {}
    return known if isinstance(known, dict) else {}


def _write_memo(root: Path, used: dict) -> None:
    path = root / MEMO
    try:
        path.parent.mkdir(exist_ok=True)
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        tmp.write_text(json.dumps(used, sort_keys=True))
        tmp.replace(path)
    except OSError:
        pass  # a read-only tree: the digest is computed again next time
