"""derivation.dag's free_symbols and xreplace against sympy's own, on expressions that share
subexpressions (random DAGs) and on the forms with bound variables."""

import numpy as np
import pytest
import sympy as sp

from derivation.dag import free_symbols, xreplace

x, y, z, t = sp.symbols("x y z t", real=True)


def _random_dag(seed: int, size: int = 40) -> sp.Expr:
    """An expression built by combining earlier ones at random: its parts are shared."""
    rng = np.random.default_rng(seed)
    pool = [x, y, z, sp.Integer(2), sp.Rational(1, 3)]
    makers = (
        lambda a, b: a + b,
        lambda a, b: a * b,
        lambda a, b: a - 2 * b,
        lambda a, b: sp.sin(a) * b,
        lambda a, b: sp.Piecewise((a, b > 0), (b, True)),
        lambda a, b: sp.Max(a, b),
        lambda a, b: a**2 + b,
    )
    for _ in range(size):
        a, b = (pool[int(k)] for k in rng.integers(0, len(pool), 2))
        pool.append(makers[int(rng.integers(0, len(makers)))](a, b))
    return pool[-1] + pool[-2] * pool[-3]


RULES = (
    {x: y + 1},
    {x: t, z: 3 * t},
    {x + y: t},  # a key that is not a symbol
    {x: x},  # replaced by itself: sympy rebuilds the parents, so must this
    {},
)


@pytest.mark.parametrize("seed", range(8))
def test_free_symbols_and_xreplace_equal_sympy_s_on_shared_expressions(seed):
    expr = _random_dag(seed)
    assert free_symbols(expr) == expr.free_symbols
    for rule in RULES:
        assert xreplace(expr, rule) == expr.xreplace(rule)


def test_a_shared_memo_serves_several_expressions_under_one_rule():
    exprs = [_random_dag(seed) for seed in range(4)]
    rule, memo = {y: sp.cos(t)}, {}
    assert [xreplace(e, rule, memo) for e in exprs] == [e.xreplace(rule) for e in exprs]
    assert free_symbols(*exprs) == set().union(*(e.free_symbols for e in exprs))


def test_bound_variables_are_not_free():
    f = sp.Function("f")
    exprs = (
        sp.Derivative(f(x, y), x) + z,
        sp.Lambda(x, x + y)(z) + sp.Lambda(t, t * y),
        sp.Integral(x * y, (x, 0, z)),
        sp.Subs(f(x) * y, x, z),
    )
    for expr in exprs:
        assert free_symbols(expr) == expr.free_symbols


def test_matrices_and_numbers():
    m = sp.Matrix([[x + y, 2], [sp.sin(z), 0]])
    assert free_symbols(m, 3, x * t) == {x, y, z, t}
    assert xreplace(m, {x: t}) == m.xreplace({x: t})
    assert xreplace(sp.Integer(2), {x: t}) == 2
