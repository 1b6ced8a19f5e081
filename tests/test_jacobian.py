"""derivation.jacobian: the staged forward-mode chain rule against sympy's direct derivative of
the substituted expression."""

import sympy as sp

from derivation.jacobian import staged_jacobian


def _substituted(stages, expr):
    for group in reversed(stages):
        expr = expr.subs(dict(group))
    return expr


def test_staged_jacobian_equals_the_derivative_of_the_substituted_expression():
    """Including a stage that is a bare alias of another (sympy counts a Symbol as Boolean, which
    once made the alias look like a condition and lose its derivative)."""
    x, y, gamma = sp.symbols("x y gamma", real=True)
    a, b, c, d = sp.symbols("a b c d", real=True)
    stages = (((a, x**2 * y), (b, sp.sin(y))), ((c, a * sp.cos(gamma)), (d, b)), ((d, d + a),))
    output = c * d + x
    staged, jacobian = staged_jacobian(stages, [output], [x, y])
    values = {x: 0.7, y: -0.3, gamma: 0.2}
    for group in staged:
        for name, expr in group:
            values[name] = expr.subs(values)
    direct = [sp.diff(_substituted(stages, output), v) for v in (x, y)]
    for k in range(2):
        assert abs(float(jacobian[0, k].subs(values) - direct[k].subs(values))) < 1e-12


def test_a_condition_stage_has_no_derivative():
    x = sp.Symbol("x", real=True)
    flag, out = sp.symbols("flag out", real=True)
    stages = (((flag, x < 1),), ((out, sp.Piecewise((x**2, flag), (x, True))),))
    _, jacobian = staged_jacobian(stages, [out], [x])
    assert jacobian[0, 0] != 0
