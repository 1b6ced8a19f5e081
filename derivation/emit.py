"""sympy expressions -> numba source code.

A Function is a specification: named inputs (scalars, or arrays laid out by derivation.layouts),
named outputs (sympy matrices), a summary and the book reference. ``emit_function`` writes it as
an ``@njit(cache=True, fastmath=True)`` function that unpacks its inputs into named locals,
evaluates the common subexpressions once (one ``sympy.cse`` pass per function, or per stage) and
writes the results into preallocated output arrays.

Large models are emitted in stages (docs/design.md: substituting everything into one expression
makes the trees and the code several times larger): a stage is a group of named intermediate
quantities (symbol, expression), evaluated in order, each stage's symbols being inputs of the
later stages and of the outputs. The operation count after cse goes into the docstring
and into the module's OPERATION_COUNTS.
"""

from dataclasses import dataclass

import sympy as sp
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.pycode import PythonCodePrinter

from derivation.layouts import Var

BANNER_RULE = "# " + "=" * 98


@dataclass(frozen=True)
class Arg:
    """An input: one scalar Var, or an array whose elements are the given Vars."""

    name: str
    vars: tuple[Var, ...]
    doc: str
    is_array: bool = True

    @classmethod
    def scalar(cls, var: Var) -> "Arg":
        return cls(var.symbol, (var,), var.meaning, is_array=False)

    @classmethod
    def array(cls, name: str, layout, doc: str) -> "Arg":
        return cls(name, tuple(layout), doc, is_array=True)


@dataclass(frozen=True)
class Out:
    """An output array written in place. ``expr`` is a sympy Matrix; a column vector is emitted as
    a 1-D array. ``indices`` place a column vector's rows at these positions of a larger array
    (e.g. a full state-derivative vector); ``labels`` name the rows in the code."""

    name: str
    expr: sp.Matrix
    doc: str
    indices: tuple[int, ...] | None = None
    labels: tuple[str, ...] | None = None

    @property
    def is_vector(self) -> bool:
        return self.expr.shape[1] == 1

    @property
    def array_shape(self) -> tuple[int, ...]:
        if self.indices is not None:
            return (max(self.indices) + 1,)
        return (self.expr.shape[0],) if self.is_vector else self.expr.shape

    def positions(self) -> list[str]:
        """The subscript of every entry, in the order of ``self.expr``."""
        rows, cols = self.expr.shape
        if not self.is_vector:
            return [f"{i}, {j}" for i in range(rows) for j in range(cols)]
        return [str(self.indices[i] if self.indices else i) for i in range(rows)]


@dataclass(frozen=True)
class Function:
    name: str
    summary: str
    reference: str  # Padfield section the expressions implement
    args: tuple[Arg, ...]
    outs: tuple[Out, ...]
    stages: tuple[tuple[tuple[sp.Symbol, sp.Expr], ...], ...] = ()  # groups of (name, expr)

    def input_symbols(self) -> list[sp.Symbol]:
        return [var.sym for arg in self.args for var in arg.vars]

    def output_exprs(self) -> list[sp.Expr]:
        return [e for out in self.outs for e in out.expr]

    def stage_exprs(self) -> list[sp.Expr]:
        return [e for group in self.stages for _, e in group]

    def used_symbols(self) -> set:
        return set().union(*(e.free_symbols for e in self.output_exprs() + self.stage_exprs()))


class _Printer(PythonCodePrinter):
    """Python for numba: math.* functions, float literals, small integer powers multiplied out."""

    def __init__(self):
        super().__init__({"standard": "python3", "fully_qualified_modules": True})

    def _print_Rational(self, expr):
        return f"{expr.p}.0/{expr.q}.0" if expr.q != 1 else f"{expr.p}.0"

    def _print_Integer(self, expr):
        return f"{int(expr)}.0"

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.as_base_exp()
        b = self.parenthesize(base, PRECEDENCE["Pow"])
        if exp.is_Integer and 2 <= int(exp) <= 4:  # parenthesised: it may stand in a denominator
            return f"({'*'.join([b] * int(exp))})"
        if exp.is_Integer and -4 <= int(exp) <= -1:
            return f"1.0/({'*'.join([b] * -int(exp))})"
        if exp == sp.Rational(1, 2):
            return f"math.sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"1.0/math.sqrt({self._print(base)})"
        return super()._print_Pow(expr, rational=rational)


_PRINTER = _Printer()


def _independent_runs(stages):
    """The stages cut into runs whose entries do not use each other: cse hoists common
    subexpressions to the start of a run, which is only safe when no entry of the run refers to
    a name assigned within it."""
    runs = []
    for group in stages:
        run, names = [], set()
        for name, expr in group:
            if expr.free_symbols & names:
                runs.append(run)
                run, names = [], set()
            run.append((name, expr))
            names.add(name)
        if run:
            runs.append(run)
    return runs


def cse(function: Function):
    """Common subexpressions, stage by stage then of the outputs: (assignments, reduced outputs,
    op count). Assignments are (name, expression) in evaluation order."""
    tmp = sp.numbered_symbols("tmp", real=True)
    assignments = []
    for run in _independent_runs(function.stages):
        names = [name for name, _ in run]
        replacements, reduced = sp.cse([e for _, e in run], symbols=tmp, order="none")
        assignments += [*replacements, *zip(names, reduced, strict=True)]
    replacements, reduced = sp.cse(function.output_exprs(), symbols=tmp, order="none")
    assignments += replacements
    ops = sum(sp.count_ops(e) for _, e in assignments) + sum(sp.count_ops(e) for e in reduced)
    return assignments, reduced, int(ops)


def _docstring(function: Function, ops: int) -> list[str]:
    used = function.used_symbols()
    lines = [function.summary, "", f"Reference: {function.reference}", "", "Args:"]
    for arg in function.args:
        if not arg.is_array:
            var = arg.vars[0]
            lines.append(f"    {var.symbol} [{var.unit}]: {var.meaning}")
            continue
        lines.append(f"    {arg.name}: ({len(arg.vars)},) float64; {arg.doc}. Elements read:")
        for i, var in enumerate(arg.vars):
            if var.sym in used:
                lines.append(f"        [{i}] {var.symbol} [{var.unit}]: {var.meaning}")
    for out in function.outs:
        where = f"; rows {list(out.indices)}" if out.indices else ""
        lines.append(f"    {out.name}: {out.array_shape} float64, written{where}: {out.doc}")
    return [*lines, "", f"Operations after cse: {ops}"]


def _check_defined(function: Function) -> None:
    """Every symbol must be an input or a named stage: emitted code can refer to nothing else."""
    defined = set(function.input_symbols()) | {n for group in function.stages for n, _ in group}
    undefined = sorted(map(str, function.used_symbols() - defined))
    if undefined:
        raise ValueError(f"{function.name}: symbols neither inputs nor stages: {undefined}")


def emit_function(function: Function) -> tuple[str, int]:
    """Python source of one jitted function, and its operation count."""
    _check_defined(function)
    replacements, reduced, ops = cse(function)
    params = [arg.name for arg in function.args] + [out.name for out in function.outs]
    doc = "\n".join(f"    {line}" if line else "" for line in _docstring(function, ops))
    code = [
        "@njit(cache=True, fastmath=True)",
        f"def {function.name}({', '.join(params)}):",
        f'    """{doc.lstrip()}\n    """',
    ]
    used = function.used_symbols()
    for arg in function.args:
        for i, var in enumerate(arg.vars):
            if arg.is_array and var.sym in used:
                code.append(f"    {var.symbol} = {arg.name}[{i}]  # {var.name} [{var.unit}]")
    code += [f"    {tmp} = {_PRINTER.doprint(expr)}" for tmp, expr in replacements]
    results = iter(reduced)
    for out in function.outs:
        labels = out.labels or [""] * len(out.positions())
        for position, label in zip(out.positions(), labels, strict=True):
            comment = f"  # {label}" if label else ""
            code.append(f"    {out.name}[{position}] = {_PRINTER.doprint(next(results))}{comment}")
    return "\n".join(code) + "\n", ops


def banner(generator: str, module: str, source_sha256: str) -> str:
    lines = [
        BANNER_RULE,
        "# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;",
        "# `make check-generated` fails when this file and its derivation differ.",
        f"# Generator: {generator} (derivation module {module})",
        f"# Derivation sources sha256: {source_sha256}",
        f"# sympy {sp.__version__}",
        BANNER_RULE,
    ]
    return "\n".join(lines) + "\n"


def emit_module(module: str, doc: str, functions, generator: str, source_sha256: str) -> str:
    """The whole text of one generated module."""
    emitted = [emit_function(f) for f in functions]
    counts = "".join(
        f"\n    {f.name!r}: {ops}," for f, (_, ops) in zip(functions, emitted, strict=True)
    )
    parts = [
        banner(generator, module, source_sha256),
        f'"""{doc.strip()}"""\n',
        "import math  # noqa: F401\n\nfrom numba import njit\n",
        f'DERIVATION_SHA256 = "{source_sha256}"\nSYMPY_VERSION = "{sp.__version__}"\n',
        "# Operations per function after common-subexpression elimination.",
        f"OPERATION_COUNTS = {{{counts}\n}}\n",
    ]
    parts += [f"\n{code}" for code, _ in emitted]
    return "\n".join(parts)
