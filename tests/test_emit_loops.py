"""derivation.emit.Loop: fixed-count loops around one emitted kernel, the mechanism a Level 2
rotor needs (loops over blades and Gauss span stations around an element kernel, accumulating
sums) and the static inflow's Newton iteration uses. Emitted, compiled and compared with
closed forms integrated by sympy (independent of the quadrature) and with math.sqrt."""

import importlib.util
import itertools
import math

import numpy as np
import pytest
import sympy as sp

from derivation.emit import Arg, Function, Loop, Out, RunTimeCount, emit_module
from derivation.layouts import Var


def _scalar(name):
    return Arg.scalar(Var(name, name, "1", f"input {name}"))


def _compiled(tmp_path, functions, name="emitted_loops"):
    text = emit_module(name, "Loops emitted for a test.", functions, "tests", "0" * 64)
    path = tmp_path / f"{name}.py"
    path.write_text(text)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module, text


def _symbols(names):
    return sp.symbols(names, real=True)


def _quadrature_function(degree=7, stations=4):
    """The integral of a0 + a1 x + ... + a_degree x^degree over [lo, hi] by a Gauss-Legendre
    rule of ``stations`` points, as a loop over the stations accumulating the sum."""
    coefficients = _symbols(" ".join(f"a{i}" for i in range(degree + 1)))
    lo, hi, xi, w, x, f, total = _symbols("lo hi xi_g w_g x_g f_g S")
    nodes, weights = np.polynomial.legendre.leggauss(stations)
    loop = Loop(
        "stations",
        stations,
        carried=((total, sp.S.Zero),),
        body=(
            (x, lo + (hi - lo) * (1 + xi) / 2),
            (f, sum(a * x**i for i, a in enumerate(coefficients))),
        ),
        update={total: total + (hi - lo) / 2 * w * f},
        tables=((xi, tuple(nodes)), (w, tuple(weights))),
    )
    args = tuple(_scalar(str(s)) for s in (*coefficients, lo, hi))
    out = Out("out", sp.Matrix([total]), "the integral")
    return Function("integral", "Gauss quadrature.", "test", args, (out,), (loop,)), coefficients


def test_gauss_quadrature_loop_matches_the_closed_form(tmp_path):
    function, coefficients = _quadrature_function()
    module, text = _compiled(tmp_path, [function])
    assert text.count("for _pass in range(4):") == 1 and text.count("def _loop_stations(") == 1
    assert "x_g_it1" not in text  # one pass emitted, not four unrolled
    lo, hi, x = _symbols("lo hi x")
    closed = sp.integrate(sum(a * x**i for i, a in enumerate(coefficients)), (x, lo, hi))
    rng = np.random.default_rng(7)
    for _ in range(5):
        values = rng.uniform(-2.0, 2.0, len(coefficients) + 2)
        out = np.full(1, np.nan)
        module.integral(*values, out)
        exact = float(closed.subs(dict(zip((*coefficients, lo, hi), values, strict=True))))
        assert abs(out[0] - exact) <= 1e-13 * max(1.0, abs(exact))


def test_the_unrolled_meaning_is_the_same_sum():
    """As a tuple a loop is its unrolled entries: evaluated in order they give the same value."""
    function, coefficients = _quadrature_function(degree=3, stations=2)
    (loop,) = function.stages
    values = dict(zip(coefficients, (1.0, -0.5, 0.25, 2.0), strict=True))
    values.update(dict(zip(_symbols("lo hi"), (0.0, 1.0), strict=True)))
    for name, expr in loop:
        values[name] = float(sp.sympify(expr).subs(values))
    assert values[sp.Symbol("S", real=True)] == pytest.approx(1.0 - 0.25 + 0.25 / 3 + 0.5, 1e-14)


def test_blades_times_stations_loop_accumulates_rotor_sums(tmp_path):
    """The Level 2 shape: N_b blades at psi_b = psi + 2 pi b / N_b times Gauss span stations, one
    product table, an element kernel per (blade, station), two accumulated sums (thrust-like and
    rolling-moment-like); against the sum over blades of the closed-form span integral."""
    n_blades, stations = 4, 3
    theta, c1, psi, r, w, psi_b, element, T, L = _symbols("theta c1 psi r_g w_g psi_b dT T L")
    nodes, weights = np.polynomial.legendre.leggauss(stations)
    pairs = list(itertools.product(range(n_blades), range(stations)))
    offsets = tuple(2 * math.pi * b / n_blades for b, _ in pairs)
    loop = Loop(
        "blade_elements",
        len(pairs),
        carried=((T, sp.S.Zero), (L, sp.S.Zero)),
        body=(
            (psi_b, psi + sp.Symbol("offset", real=True)),
            (element, r**2 * (theta + c1 * sp.cos(psi_b)) ** 2),
        ),
        update={T: T + w * element / 2, L: L + w * element * r * sp.sin(psi_b) / 2},
        tables=(
            (sp.Symbol("offset", real=True), offsets),
            (r, tuple((1 + nodes[g]) / 2 for _, g in pairs)),
            (w, tuple(weights[g] for _, g in pairs)),
        ),
    )
    args = tuple(_scalar(n) for n in ("theta", "c1", "psi"))
    out = Out("out", sp.Matrix([T, L]), "thrust-like and rolling-moment-like sums")
    function = Function("rotor_sums", "Blade-element sums.", "test", args, (out,), (loop,))
    module, text = _compiled(tmp_path, [function], "emitted_rotor_sums")
    assert text.count(f"for _pass in range({n_blades * stations}):") == 1
    x = sp.Symbol("x", real=True)
    for th, c, ps in [(0.2, 0.7, 0.3), (-0.4, 1.3, 2.0)]:
        out_values = np.full(2, np.nan)
        module.rotor_sums(th, c, ps, out_values)
        angles = [ps + 2 * math.pi * b / n_blades for b in range(n_blades)]
        thrust = sum(sp.integrate(x**2 * (th + c * math.cos(a)) ** 2, (x, 0, 1)) for a in angles)
        moment = sum(
            sp.integrate(x**3 * (th + c * math.cos(a)) ** 2, (x, 0, 1)) * math.sin(a)
            for a in angles
        )
        np.testing.assert_allclose(
            out_values, [float(thrust), float(moment)], rtol=1e-13, atol=1e-15
        )


def test_newton_loop_carries_its_unknown(tmp_path):
    """A Newton iteration x <- x - (x^2 - a) / (2 x) from x = a, six passes: sqrt(a)."""
    a, x, residual, slope = _symbols("a x res slope")
    loop = Loop(
        "newton",
        6,
        carried=((x, a),),
        body=((residual, x**2 - a), (slope, 2 * x)),
        update={x: x - residual / slope},
    )
    out = Out("out", sp.Matrix([x, x**2 - a]), "root and residual")
    function = Function("root", "Square root.", "test", (_scalar("a"),), (out,), (loop,))
    module, _ = _compiled(tmp_path, [function], "emitted_newton")
    for value in (0.5, 1.0, 2.0, 4.0):
        values = np.full(2, np.nan)
        module.root(value, values)
        assert values[0] == pytest.approx(math.sqrt(value), rel=1e-15)


def test_a_loop_hides_its_passes_and_checks_its_tables():
    a, x, residual = _symbols("a x res")
    loop = Loop("newton", 2, ((x, a),), ((residual, x**2 - a),), {x: x - residual})
    leaked = Out("out", sp.Matrix([sp.Symbol("res_it0", real=True)]), "a pass's entry")
    function = Function("leak", "Leak.", "test", (_scalar("a"),), (leaked,), (loop,))
    with pytest.raises(ValueError, match="inside a loop"):
        emit_module("m", "m.", [function], "tests", "0" * 64)
    with pytest.raises(ValueError, match="3 values in every table"):
        Loop("bad", 3, ((x, a),), (), {x: x}, tables=((residual, (1.0, 2.0)),))
    with pytest.raises(ValueError, match="one update per carried symbol"):
        Loop("bad", 3, ((x, a),), (), {residual: x})
    with pytest.raises(ValueError, match="reads a carried symbol"):
        Loop("bad", 3, ((x, a), (residual, x)), (), {x: x, residual: residual})


def _run_time_function(max_count=6, outer=2):
    """sum_k s_k * integral of a0 + a1 x + ... + a5 x^5 over [lo, hi], the inner integral by a
    Gauss rule whose count, nodes and weights the emitted code reads from ``data`` after its
    Vars (a RunTimeCount): data = (a0..a5, lo, hi), count, max_count nodes, max_count weights.
    Outer passes k = 0, 1 with table s_k = (1, -2). Unrolled at 3 stations."""
    coefficients = _symbols(" ".join(f"a{i}" for i in range(6)))
    lo, hi, xi, w, s, x, f, total = _symbols("lo hi xi_g w_g s_g x_g f_g S")
    layout = tuple(Var(str(v), str(v), "1", f"input {v}") for v in (*coefficients, lo, hi))
    n = len(layout)
    nodes, weights = np.polynomial.legendre.leggauss(3)
    inner = RunTimeCount(
        "data",
        n,
        max_count,
        tables=((xi, n + 1), (w, n + 1 + max_count)),
        unrolled=((xi, tuple((1 + nodes) / 2)), (w, tuple(weights / 2))),
    )
    loop = Loop(
        "run_time_stations",
        outer,
        carried=((total, sp.S.Zero),),
        body=(
            (x, lo + (hi - lo) * xi),
            (f, sum(a * x**i for i, a in enumerate(coefficients))),
        ),
        update={total: total + s * (hi - lo) * w * f},
        tables=((s, (1.0, -2.0)),),
        inner=inner,
    )
    data = Arg.array("data", layout, "coefficients and limits, then the stations")
    out = Out("out", sp.Matrix([total]), "the weighted integrals")
    function = Function(
        "run_time_integral", "Run-time Gauss rule.", "test", (data,), (out,), (loop,)
    )
    return function, n


def _stations(values, count, max_count, rule=None):
    """The data array: values, then the count and a ``rule``-point Gauss rule on [0, 1] (default
    ``count``), padded with NaN (a read past the rule poisons the result)."""
    x, w = np.polynomial.legendre.leggauss(rule or count)
    nodes, weights = np.full(max_count, np.nan), np.full(max_count, np.nan)
    nodes[: len(x)], weights[: len(w)] = (1 + x) / 2, w / 2
    return np.concatenate([values, [count], nodes, weights, np.full(4, np.nan)])


def _numpy_sum(values, count):
    """The same quantity from numpy alone: (1 - 2) * (hi - lo) * sum_j w_j f(x_j)."""
    x, w = np.polynomial.legendre.leggauss(count)
    lo, hi = values[6], values[7]
    r = lo + (hi - lo) * (1 + x) / 2
    return (1.0 - 2.0) * (hi - lo) * np.sum(w / 2 * np.polynomial.polynomial.polyval(r, values[:6]))


def test_run_time_inner_loop_equals_the_unrolled_sum(tmp_path):
    """The inner loop's count and tables read from the array at run time: for several counts
    the emitted sum equals numpy's Gauss rule of that count (a 1- or 2-point rule does not
    integrate the quintic exactly: the count matters); a count above max_count is clamped to
    it (the NaN past the tables never read), a count of 0 gives no inner pass; at the unrolled
    count the loop's tuple (the sympy checks' meaning) gives the same value."""
    max_count = 6
    function, n = _run_time_function(max_count)
    module, text = _compiled(tmp_path, [function], "emitted_run_time")
    assert text.count("for _inner in range(_inner_count):") == 1
    assert f"min(int(data[{n}]), {max_count})" in text
    rng = np.random.default_rng(11)
    values = np.concatenate([rng.uniform(-2.0, 2.0, 6), [0.3, 1.7]])
    out = np.full(1, np.nan)
    results = {}
    for count in (1, 2, 3, 5, max_count):
        module.run_time_integral(_stations(values, count, max_count), out)
        results[count] = out[0]
        assert out[0] == pytest.approx(_numpy_sum(values, count), rel=1e-13, abs=1e-13)
    assert abs(results[1] - results[max_count]) > 1e-3 * abs(results[max_count])
    module.run_time_integral(_stations(values, max_count + 3, max_count, max_count), out)
    assert out[0] == pytest.approx(results[max_count], rel=1e-14)
    module.run_time_integral(_stations(values, 0, max_count, 1), out)
    assert out[0] == 0.0
    (loop,) = function.stages
    known = dict(zip(function.input_symbols(), values, strict=True))
    for name, expr in loop:
        known[name] = float(sp.sympify(expr).subs(known))
    assert known[sp.Symbol("S", real=True)] == pytest.approx(results[3], rel=1e-13)


def test_a_run_time_loop_reads_after_the_array_vars():
    """Its count and tables must lie after the named elements of an array argument: bad
    placements and inconsistent unrolled values are refused."""
    function, n = _run_time_function()
    (loop,) = function.stages
    xi, w = (t for t, _ in loop.inner.tables)
    inside = RunTimeCount("data", n - 1, 6, loop.inner.tables, loop.inner.unrolled)
    moved = loop.__class__(
        loop.name, loop.count, loop.carried, loop.body, loop.update, loop.tables, inside
    )
    bad = Function(function.name, "Bad.", "test", function.args, function.outs, (moved,))
    with pytest.raises(ValueError, match="after its Vars"):
        emit_module("m", "m.", [bad], "tests", "0" * 64)
    with pytest.raises(ValueError, match="unrolled values for every inner table"):
        RunTimeCount("data", n, 6, ((xi, n + 1),), loop.inner.unrolled)
    with pytest.raises(ValueError, match="1-2 unrolled values"):
        RunTimeCount("data", n, 2, loop.inner.tables, loop.inner.unrolled)
