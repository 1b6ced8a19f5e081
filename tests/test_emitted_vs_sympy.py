"""Every emitted function agrees with direct sympy evaluation (30-digit mpmath) at random points.

Also run with NUMBA_DISABLE_JIT=1 (marker nojit) so that coverage sees the generated code.

The sympy side is each module's derived functions(): under `make test` those the run's one
regeneration derived (and pickled: tests/generate_saving.py, read by tests/conftest.py's
derived_module once it is done), so that neither pass derives every module again; run alone
(no HELIFLIGHT_REGENERATION) the test derives them itself. The checks are the same either way.
"""

import functools
import importlib

import mpmath
import numba
import numpy as np
import pytest

from tests.conftest import DERIVES, derived_module, emitted_functions, sample
from tests.sympy_stages import StageEvaluator

pytestmark = [pytest.mark.nojit, DERIVES]

CASES = emitted_functions()  # collected without deriving; each module derived when first tested

# Checked against sympy once per `make test`, in its NUMBA_DISABLE_JIT=1 pass: there the emitted
# Python source runs as written (and its lines count for coverage); each check takes seconds to
# minutes of sympy. With the JIT the compiled function is checked against that same source
# (the dispatcher's py_func) at the same points, which together make the chain
# sympy == source == compiled without running sympy twice.
WITHOUT_JIT = "checked against sympy in make test's NUMBA_DISABLE_JIT=1 pass"
WITH_JIT = "checked against its compiled form in the pass with the JIT"


@functools.cache
def _section_table():
    """The Bo105's aerofoil table: packed after the parameters of the table-driven rotor, and a
    numpy bilinear interpolation of it (scipy, independent of the emitted lookup) evaluating
    derivation.aerofoil's section_lift, section_drag (wrapped alpha, clamped Mach)."""
    from scipy.interpolate import RegularGridInterpolator

    from heliflight import load_aircraft
    from heliflight.blade_element import pack_table

    table = load_aircraft("bo105").blade_element.aerofoil_table()

    def lookup(name):
        f = RegularGridInterpolator((table.alpha_grid, table.mach_grid), getattr(table, name))

        def value(alpha, mach):
            a = float(alpha) - 2 * np.pi * np.floor((float(alpha) + np.pi) / (2 * np.pi))
            a = min(max(a, table.alpha_grid[0]), table.alpha_grid[-1])
            m = min(max(float(mach), table.mach_grid[0]), table.mach_grid[-1])
            return mpmath.mpf(float(f((a, m))[()]))

        return value

    return pack_table(table), {"section_lift": lookup("c_l"), "section_drag": lookup("c_d")}


def _has_table(function):
    return any(arg.is_array and "r_cut" in {v.symbol for v in arg.vars} for arg in function.args)


def _span_stations(function, arg):
    """The elements between the blade-element params' Vars and the packed table: the span
    stations that the loops read at run time (derivation.emit.RunTimeCount), filled with the
    count and the node and weight values at which each loop's tuple is unrolled, so that the
    emitted code and the unrolled sympy form evaluate the same rule."""
    from derivation.emit import Loop
    from derivation.layouts import BLADE_ELEMENT_TABLE_START

    n = len(arg.vars)
    block = np.full(BLADE_ELEMENT_TABLE_START - n, np.nan)  # NaN: an element read but not set
    for loop in (g for g in function.stages if isinstance(g, Loop) and g.inner is not None):
        inner = loop.inner
        assert inner.array == arg.name
        block[inner.count_at - n] = inner.unrolled_count
        for (_, offset), (_, values) in zip(inner.tables, inner.unrolled, strict=True):
            block[offset - n : offset - n + len(values)] = values
    return block


def _inputs(function, rng):
    values, arrays = {}, []
    for arg in function.args:
        entries = [sample(var.symbol, rng) for var in arg.vars]
        values.update({var.sym: x for var, x in zip(arg.vars, entries, strict=True)})
        arrays.append(np.array(entries) if arg.is_array else entries[0])
        if arg.is_array and "r_cut" in {v.symbol for v in arg.vars}:  # stations, table follow
            extra = [_span_stations(function, arg), _section_table()[0]]
            arrays[-1] = np.concatenate([arrays[-1], *extra])
    return values, arrays


def _agrees(got, exact, what):
    scale = np.max(np.abs(exact))
    error = np.max(np.abs(got - exact))
    assert np.all(np.isfinite(got)), f"{what} not written everywhere"
    assert error <= 1e-12 * scale or error == 0.0, f"{what}: error {error:.3e} vs scale {scale:.3e}"


@pytest.mark.parametrize(("module_name", "name"), CASES, ids=[f"{m}.{f}" for m, f in CASES])
def test_emitted_function_matches_sympy(module_name, name, rng):
    if not numba.config.DISABLE_JIT:
        pytest.skip(WITHOUT_JIT)
    function = derived_module(module_name)[name]
    emitted = getattr(importlib.import_module("heliflight.generated." + module_name), name)
    mpmath.mp.dps = 30
    # sympy functions built once per function (with common subexpressions), stage by stage; a
    # Loop's one pass built once and evaluated pass after pass (tests/sympy_stages.py).
    modules = [_section_table()[1], "mpmath"] if _has_table(function) else "mpmath"
    sympy_side = StageEvaluator(function, modules)
    for _ in range(5):
        values, arrays = _inputs(function, rng)
        outs = [np.full(out.array_shape, np.nan) for out in function.outs]
        emitted(*arrays, *outs)
        exacts = sympy_side.outputs({s: mpmath.mpf(x) for s, x in values.items()})
        for out, got, exact in zip(function.outs, outs, exacts, strict=True):
            exact = np.array(exact.tolist(), dtype=float)
            if out.is_vector:
                exact = exact.reshape(-1)
                got = got[list(out.indices)] if out.indices else got
            _agrees(got, exact, f"{function.name}.{out.name}")


@pytest.mark.parametrize(("module_name", "name"), CASES, ids=[f"{m}.{f}" for m, f in CASES])
def test_compiled_function_matches_its_python_source(module_name, name, rng):
    """numba's compiled function (fastmath) against the Python it was compiled from, at the
    points the sympy check samples: the sympy check itself runs on that Python source."""
    if numba.config.DISABLE_JIT:
        pytest.skip(WITH_JIT)
    function = derived_module(module_name)[name]
    emitted = getattr(importlib.import_module("heliflight.generated." + module_name), name)
    for _ in range(5):
        _, arrays = _inputs(function, rng)
        compiled = [np.full(out.array_shape, np.nan) for out in function.outs]
        source = [np.full(out.array_shape, np.nan) for out in function.outs]
        emitted(*arrays, *compiled)
        emitted.py_func(*arrays, *source)
        for out, got, exact in zip(function.outs, compiled, source, strict=True):
            if out.is_vector and out.indices:
                got, exact = got[list(out.indices)], exact[list(out.indices)]
            _agrees(got, exact, f"{function.name}.{out.name}")
