"""Exact Jacobians of staged expressions by the forward-mode chain rule, symbolically.

A staged function evaluates named intermediate quantities s_i = e_i(z, s_1 .. s_{i-1}) and then
outputs y = g(z, s). Substituting the stages to differentiate would undo the staging (the trees
grow several times larger). Instead each stage gets, right after it, the named derivatives
d s_i / d z_k = de_i/dz_k + sum_j de_i/ds_j d s_j / d z_k, kept only where they are not
identically zero, and the outputs' Jacobian is built the same way from them.
"""

from collections import defaultdict

import sympy as sp


def _total_derivative(expr, index, derivatives):
    """{k: d expr / d z_k} through the stages already differentiated."""
    row = defaultdict(lambda: sp.S.Zero)
    for symbol in sorted(expr.free_symbols, key=str):
        if symbol in index:
            row[index[symbol]] += sp.diff(expr, symbol)
        elif symbol in derivatives:
            partial = sp.diff(expr, symbol)
            for k, through in derivatives[symbol].items():
                row[k] += partial * through
    return {k: v for k, v in sorted(row.items()) if v != 0}


def _split(group, prefix):
    """A stage group preceded by its common subexpressions as named stages: differentiating the
    small pieces is much faster than differentiating the large trees they build."""
    names = [name for name, _ in group]
    symbols = sp.numbered_symbols(prefix, real=True)
    replacements, reduced = sp.cse([e for _, e in group], symbols=symbols, order="none")
    pieces = tuple(replacements)
    return ((pieces,) if pieces else ()) + (tuple(zip(names, reduced, strict=True)),)


def staged_jacobian(stages, outputs, variables):
    """(stages with their derivatives interleaved, Jacobian matrix of the outputs with respect to
    the variables, in terms of those derivative stages)."""
    index = {v: k for k, v in enumerate(variables)}
    derivatives = {}
    staged = []
    split = [g for k, group in enumerate(stages) for g in _split(group, f"c{k}_")]
    for group in split:
        staged.append(group)
        derivative_group = []
        for name, expr in group:
            entries = {}
            if isinstance(expr, sp.logic.boolalg.Boolean) and not expr.is_Symbol:
                # A condition (cse may name one): piecewise constant. A bare symbol is Boolean
                # to sympy too, but as a stage it is an alias, differentiated like any other.
                derivatives[name] = entries
                continue
            for k, value in _total_derivative(expr, index, derivatives).items():
                symbol = sp.Symbol(f"d_{name.name}__{variables[k].name}", real=True)
                derivative_group.append((symbol, value))
                entries[k] = symbol
            derivatives[name] = entries
        if derivative_group:
            staged.append(tuple(derivative_group))
    jacobian = sp.zeros(len(outputs), len(variables))
    for r, expr in enumerate(outputs):
        for k, value in _total_derivative(expr, index, derivatives).items():
            jacobian[r, k] = value
    return tuple(staged), jacobian
