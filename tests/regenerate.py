"""``python -m tests.regenerate DIR``: the test run's one regeneration (tests/conftest.py,
fixture ``regenerated``) into DIR, started by `make test` beside the suite so that it overlaps
the other tests; the suite's tests of generated/ wait for DIR/rc."""

import shutil
import sys
from pathlib import Path

from tests.conftest import _regenerate

if __name__ == "__main__":
    base = Path(sys.argv[1])
    shutil.rmtree(base, ignore_errors=True)
    base.mkdir(parents=True)
    _regenerate(base)
    sys.exit(int((base / "rc").read_text()))
