"""free_symbols and xreplace that visit each shared subexpression once.

sympy's own ``free_symbols`` and ``xreplace`` walk an expression as a tree: a subexpression
shared by several parents is walked once per path to it. The derivation's staged expressions
share heavily (the static-inflow loop's body is 696 distinct nodes but 375,540 as a tree), so
those walks dominated the regeneration. These walk the expression as the DAG it is, remembering
each node by identity; the results are the same as sympy's (tests/test_dag.py).
"""

import sympy as sp

_OWNER = {}  # class -> the class in its MRO that defines free_symbols


def _own_free_symbols(node) -> bool:
    """Whether the node's class computes free_symbols its own way (bound variables:
    Derivative, Integral, Lambda, Subs, ...) rather than as the union over its args."""
    cls = type(node)
    owner = _OWNER.get(cls)
    if owner is None:
        owner = next(k for k in cls.__mro__ if "free_symbols" in k.__dict__)
        _OWNER[cls] = owner
    return owner is not sp.Basic


def free_symbols(*exprs) -> set:
    """The union of the free symbols of exprs (sympy expressions, Matrices or numbers)."""
    found, seen = set(), set()
    stack = [sp.sympify(e) for e in exprs]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, sp.MatrixBase):
            stack.extend(node)
        elif node.is_Symbol:
            found.add(node)
        elif _own_free_symbols(node):
            found |= node.free_symbols
        else:
            stack.extend(a for a in node.args if isinstance(a, sp.Basic))
    return found


def xreplace(expr, rule: dict, memo: dict | None = None):
    """sympy's ``expr.xreplace(rule)`` (a Matrix elementwise), each shared node rebuilt once.
    ``memo`` (id -> (node, result, replaced)) may be shared between calls with the same rule."""
    expr = sp.sympify(expr)
    memo = {} if memo is None else memo
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda e: _replaced(e, rule, memo)[0])
    return _replaced(expr, rule, memo)[0] if rule else expr


def _replaced(node, rule, memo):
    """(result, whether a replacement happened below): Basic._xreplace, remembered."""
    key = id(node)
    if key in memo:
        return memo[key][1:]
    if node in rule:
        result, replaced = rule[node], True
    else:
        args = [
            _replaced(a, rule, memo) if isinstance(a, sp.Basic) else (a, False) for a in node.args
        ]
        replaced = any(r for _, r in args)
        result = node.func(*(a for a, _ in args)) if replaced else node
    memo[key] = (node, result, replaced)  # the node kept alive so that its id is not reused
    return result, replaced
