"""tests/sympy_stages.py, the sympy side of the emitted-code checks, against closed forms: a
Loop evaluated pass by pass (its one pass lambdified once) gives what its unrolled entries mean:
a Gauss rule's sum equal to the polynomial's exact integral, a Newton iteration's square root."""

import math

import mpmath
import pytest
import sympy as sp

from derivation.emit import Arg, Function, Loop, Out
from derivation.layouts import Var
from tests.sympy_stages import StageEvaluator
from tests.test_emit_loops import _quadrature_function

pytestmark = pytest.mark.nojit


def test_a_quadrature_loop_gives_the_exact_integral():
    function, coefficients = _quadrature_function(degree=7, stations=4)  # exact to degree 7
    lo, hi, x = sp.symbols("lo hi x", real=True)
    closed = sp.integrate(sum(a * x**i for i, a in enumerate(coefficients)), (x, lo, hi))
    mpmath.mp.dps = 30
    values = dict(zip(coefficients, (1, -0.5, 0.25, 2, -1, 0.3, 0.7, -0.2), strict=True))
    values |= {lo: -0.4, hi: 1.3}
    (total,) = StageEvaluator(function).outputs({s: mpmath.mpf(v) for s, v in values.items()})
    assert float(total[0]) == pytest.approx(float(closed.subs(values)), rel=1e-14)


def test_a_newton_loop_carries_its_unknown_from_pass_to_pass():
    a, x, residual, slope = sp.symbols("a x res slope", real=True)
    loop = Loop(
        "newton",
        6,
        carried=((x, a),),
        body=((residual, x**2 - a), (slope, 2 * x)),
        update={x: x - residual / slope},
    )
    args = (Arg.scalar(Var("a", "a", "1", "input a")),)
    out = Out("out", sp.Matrix([x]), "root")
    function = Function("root", "Square root.", "test", args, (out,), (loop,))
    evaluator = StageEvaluator(function)
    for value in (0.5, 2.0, 4.0):
        (root,) = evaluator.outputs({a: mpmath.mpf(value)})
        assert float(root[0]) == pytest.approx(math.sqrt(value), rel=1e-15)
    known = evaluator.stages({a: mpmath.mpf(4.0)})
    assert set(known) == {a, x}  # only the carried symbol is visible after the loop
