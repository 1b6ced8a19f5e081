"""``python -m tests.generate_saving DIR [derivation.generate's options]``: `python -m
derivation.generate` unchanged, except that every module it derives also leaves its functions()
pickled in DIR/<module>.pickle (the test run's one regeneration, tests/conftest.py, so that the
sympy checks of tests/test_emitted_vs_sympy.py read its derivation instead of deriving again).

derivation.emit.emit_module is wrapped at import of this module; the generator's worker
processes (multiprocessing's spawn) import the parent's main module first, so they are wrapped
too. DIR travels to them in the environment (SAVE_FUNCTIONS). Only modules derived in this run
are saved (a cached module is not derived), each file written atomically.
"""

import os
import pickle
import sys
from pathlib import Path

import derivation.emit

SAVE_FUNCTIONS = "HELIFLIGHT_SAVE_FUNCTIONS"
_emit_module = derivation.emit.emit_module


def _emit_module_saving(name, doc, functions, *args, **kwargs):
    folder = Path(os.environ[SAVE_FUNCTIONS])
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.pickle"
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    tmp.write_bytes(pickle.dumps(tuple(functions), protocol=pickle.HIGHEST_PROTOCOL))
    tmp.replace(path)
    return _emit_module(name, doc, functions, *args, **kwargs)


if os.environ.get(SAVE_FUNCTIONS):
    derivation.emit.emit_module = _emit_module_saving

if __name__ == "__main__":
    from derivation.generate import main

    os.environ[SAVE_FUNCTIONS] = str(Path(sys.argv[1]).resolve())
    derivation.emit.emit_module = _emit_module_saving
    sys.exit(main(sys.argv[2:]))
