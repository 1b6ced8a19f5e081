"""How the tests' numba functions are compiled: untraced, and each by one worker at a time.

- Coverage paused while numba compiles (make test's JIT pass runs under pytest-cov). Its
  tracer sees every Python call of numba's compiler (typing and lowering are Python): the first
  trim(bo105, 80) with an empty numba cache took 52 s cpu alone, 105 s under `coverage run`,
  53 s with the pause (December 2026). The compiler's code is not measured and compiled code
  never is; what is lost is the rest of the calling frame's lines on the call that compiles
  (coverage restarts on new frames), which later calls of the same code record.
- Under pytest-xdist, a file lock per function in the workers' shared temporary folder: a
  worker that needs a function another worker is compiling waits, then loads it from the
  shared numba cache, instead of compiling it a second time beside it.
"""

import contextlib
import fcntl

import coverage
from numba.core.dispatcher import Dispatcher

_compile_for_args = Dispatcher._compile_for_args
_compiling = [False]  # numba re-enters _compile_for_args for literal arguments
_locks = [None]  # the folder of the per-function locks, or None: no locking


@contextlib.contextmanager
def _one_worker_at_a_time(function):
    if _locks[0] is None:
        yield
        return
    name = f"{function.__module__}.{function.__qualname__}.lock"
    with open(_locks[0] / name, "w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)  # released when closed
        yield


def _compile_once(self, *args, **kws):
    if _compiling[0]:
        return _compile_for_args(self, *args, **kws)
    _compiling[0] = True
    paused = []  # every measuring Coverage (a pytest-xdist worker has two), latest first
    while (current := coverage.Coverage.current()) is not None:
        current.stop()
        paused.append(current)
    try:
        with _one_worker_at_a_time(self.py_func):
            return _compile_for_args(self, *args, **kws)
    finally:
        for current in reversed(paused):
            current.start()
        _compiling[0] = False


def install(lock_folder=None):
    """Route numba's first call of each signature (Dispatcher._compile_for_args: a compile or
    a load from its cache) through _compile_once; ``lock_folder`` (shared by the processes that
    share the numba cache) holds the per-function locks, None for no locking."""
    _locks[0] = lock_folder
    Dispatcher._compile_for_args = _compile_once
