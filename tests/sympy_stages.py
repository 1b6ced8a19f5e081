"""The sympy side of the emitted-code checks: a derivation.emit.Function's stages evaluated in
mpmath (sympy.lambdify, modules "mpmath"), stage by stage, in the precision of mpmath.mp.dps.

A plain stage group is evaluated run by run (derivation.emit._independent_runs: the entries of a
run do not read each other), each run one lambdified function of the symbols it reads. A Loop is
evaluated as what its unrolled entries mean (derivation.emit.Loop): the carried symbols start at
their start expressions, then each of the ``count`` passes evaluates the sympy body and update
with the pass's table values and the carried values of the pass before, and after the last pass
only the carried symbols are visible. One pass is lambdified once and called ``count`` times,
instead of lambdifying (with cse) every unrolled pass: the same arithmetic on the same sympy
expressions, without the numba code (which it is compared with).
"""

import mpmath
import sympy as sp

from derivation.emit import Loop, _independent_runs, _next


def _reads(exprs) -> set:
    return set().union(*(sp.sympify(e).free_symbols for e in exprs))


class _Runs:
    """Named entries evaluated run by run: each run lambdified as a function of what it reads
    (inputs given or entries of earlier runs)."""

    def __init__(self, entries, defined, modules):
        defined = set(defined)
        self.steps = []
        for run in _independent_runs((tuple(entries),)):
            names = tuple(name for name, _ in run)
            exprs = [e for _, e in run]
            reads = sorted(_reads(exprs), key=str)
            undefined = set(reads) - defined
            assert not undefined, f"{names[:3]}...: reads undefined {sorted(map(str, undefined))}"
            fn = sp.lambdify(reads, exprs, modules=modules, cse=True)
            self.steps.append((names, reads, fn))
            defined |= set(names)

    def evaluate(self, known: dict) -> None:
        """Adds every entry's value to known (which must hold what the entries read)."""
        for names, reads, fn in self.steps:
            known.update(zip(names, fn(*[known[s] for s in reads]), strict=True))


class _LoopPasses:
    """A Loop: its start expressions, then ``count`` passes of its body and update (each of
    them the inner passes of a run-time count, at the count its tuple is unrolled at)."""

    def __init__(self, loop: Loop, defined, modules):
        self.loop = loop
        self.start = _Runs(loop.carried, defined, modules)
        inner = loop.inner  # the inner passes of a run-time count: at its unrolled count
        inner_tables = inner.unrolled if inner is not None else ()
        self.inner_count = inner.unrolled_count if inner is not None else 1
        tables = (*loop.tables, *inner_tables)
        inside = set(defined) | set(loop.symbols) | {t for t, _ in tables}
        self.one_pass = _Runs(loop.pass_entries(), inside, modules)
        self.tables = [(t, [mpmath.mpf(float(v)) for v in values]) for t, values in loop.tables]
        self.inner_tables = [(t, [mpmath.mpf(float(v)) for v in vs]) for t, vs in inner_tables]

    def evaluate(self, known: dict) -> None:
        carried = self.loop.symbols
        start = dict(known)
        self.start.evaluate(start)
        state = {c: start[c] for c in carried}
        for k in range(self.loop.count * self.inner_count):
            outer, station = divmod(k, self.inner_count)
            local = dict(known)
            local.update(state)
            local.update((t, values[outer]) for t, values in self.tables)
            local.update((t, values[station]) for t, values in self.inner_tables)
            self.one_pass.evaluate(local)
            state = {c: local[_next(c)] for c in carried}
        known.update(state)  # only the carried symbols are visible after the loop


class StageEvaluator:
    """Every stage of a Function, then its outputs, evaluated from values of its inputs."""

    def __init__(self, function, modules="mpmath"):
        defined = set(function.input_symbols())
        self.groups = []
        for group in function.stages:
            if isinstance(group, Loop):
                self.groups.append(_LoopPasses(group, defined, modules))
                defined |= set(group.symbols)
            else:
                self.groups.append(_Runs(group, defined, modules))
                defined |= {name for name, _ in group}
        self.outs = []
        for out in function.outs:
            reads = sorted(_reads(out.expr), key=str)
            assert set(reads) <= defined, f"{function.name}.{out.name} reads undefined symbols"
            self.outs.append((reads, sp.lambdify(reads, out.expr, modules=modules, cse=True)))

    def stages(self, values: dict) -> dict:
        """{symbol: value} of the inputs and of every stage entry visible after its group."""
        known = dict(values)
        for group in self.groups:
            group.evaluate(known)
        return known

    def outputs(self, values: dict) -> list:
        """Each output's value (an mpmath matrix) at these input values."""
        known = self.stages(values)
        return [fn(*[known[s] for s in reads]) for reads, fn in self.outs]
