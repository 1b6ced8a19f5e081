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
and into the module's OPERATION_COUNTS (for a function that calls kernels, with theirs).

Shared stage kernels (emit_module): a run of stage entries that two or more functions of a module
evaluate identically (the variants' right-hand sides, the outputs and the loads share most of
theirs) is emitted once, as an ``@njit(cache=True, fastmath=True)`` function of its inputs that
returns its named entries, and called by each of those functions (small kernels inlined by
numba, INLINE_BELOW_OPERATIONS); numba compiles a called kernel once per process and caches it.
Every stage in the output starts with a ``# --- stage:`` comment naming its entries. The
arithmetic is that of the inlined form (the same cse of the same run).

Loops (Loop): a stage group may be a fixed number of passes of one kernel carrying its state
(the static inflow's Newton steps; the Level 2 rotor's blades, accumulating sums, with
per-pass values as tables indexed by the pass). One pass is
emitted once per module as ``_loop_<name>`` and called in ``for _pass in range(count)``; as a
tuple the Loop is its unrolled entries, so the stage order, the needed stages and the sympy
checks read it unchanged (tests/test_emit_loops.py). A loop may also have an inner loop whose
pass count and tables are read from an array argument at run time (RunTimeCount: the blade-element
rotor's Gauss span stations from the aircraft file, in params), nested in the fixed passes; its
tuple is unrolled at one chosen inner count.
"""

import textwrap
from dataclasses import dataclass

import sympy as sp
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.pycode import PythonCodePrinter

from derivation.dag import free_symbols, xreplace
from derivation.layouts import Var

BANNER_RULE = "# " + "=" * 98


@dataclass(frozen=True)
class Arg:
    """An input: one scalar Var, or an array whose elements are the given Vars. ``base``: the
    array this one extends (its Vars first, more after them, e.g. the parameter vector and the
    blade-element rotor's section data): shared kernels read it as the base array."""

    name: str
    vars: tuple[Var, ...]
    doc: str
    is_array: bool = True
    base: "Arg | None" = None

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
        return free_symbols(*self.output_exprs(), *self.stage_exprs())


def _renamed(symbol, k):
    return sp.Symbol(f"{symbol.name}_it{k}", real=True)


@dataclass(frozen=True)
class RunTimeCount:
    """The inner passes of a Loop, read at run time from the array argument ``array``: element
    ``count_at`` holds their count (a float holding an integer; the emitted code clamps it to
    at most ``max_count``, so that it never reads past the tables, and a count below 1 gives no
    inner pass), and the inner table of symbol t holds its values at elements ``offset`` +
    0, 1, ... (``tables``: (t, offset)). ``unrolled``: (t, values) at the one inner count,
    len(values), at which the loop's tuple is unrolled (the sympy checks, which must put the
    same count and values in the array)."""

    array: str
    count_at: int
    max_count: int
    tables: tuple  # ((symbol, offset), ...)
    unrolled: tuple  # ((symbol, values), ...), the values at the unrolled count

    def __post_init__(self):
        symbols = [t for t, _ in self.tables]
        if symbols != [t for t, _ in self.unrolled] or not symbols:
            raise ValueError("run-time loop: expected unrolled values for every inner table")
        counts = {len(values) for _, values in self.unrolled}
        if len(counts) != 1 or not 1 <= counts.pop() <= self.max_count:
            raise ValueError(
                f"run-time loop: expected 1-{self.max_count} unrolled values in every table"
            )

    @property
    def unrolled_count(self) -> int:
        return len(self.unrolled[0][1])

    def offset(self, symbol) -> int:
        return dict(self.tables)[symbol]


class Loop(tuple):
    """A stage group evaluated as a fixed number of passes of one emitted kernel, carrying its
    state from pass to pass: a Newton iteration (the carried unknowns updated), a quadrature
    (sums accumulated over stations whose nodes and weights are ``tables``), or loops over blades
    and span stations flattened into one product table.

    ``carried``: (symbol, start expression) of each carried quantity; ``body``: the entries of
    one pass, in terms of the carried symbols, the tables' symbols and anything defined before
    the loop; ``update``: (carried symbol, its value for the next pass), all updated at once;
    ``tables``: (symbol, one value per pass) constants indexed by the pass. ``inner``: a
    RunTimeCount or None; with one, each of the ``count`` passes is an inner loop over the
    run-time passes (the fixed tables indexed by the outer pass, the inner tables read from the
    array by the inner pass): count x n passes in all, n read at run time.

    As a tuple a Loop is its unrolled entries, the meaning every other reader of stages uses
    (stage order, needed stages, the sympy checks): c_it0 = start; pass k evaluates the tables
    and body as t_it<k>, b_it<k> (c read as c_it<k>) and the update into c_it<k+1>; after the
    last pass c = c_it<count>. Only the carried symbols are visible after the loop. emit_function
    writes the start, then ``for`` over the passes calling the kernel ``_loop_<name>``.
    """

    def __new__(cls, name, count, carried, body, update, tables=(), inner=None):
        carried, body, tables = tuple(carried), tuple(body), tuple(tables)
        update = dict(update)
        if count < 1 or [c for c, _ in carried] != list(update):
            raise ValueError(f"loop {name}: expected count >= 1 and one update per carried symbol")
        if any(len(values) != count for _, values in tables):
            raise ValueError(f"loop {name}: expected {count} values in every table")
        symbols = {c for c, _ in carried}
        early = sorted(str(c) for c, e in carried if free_symbols(e) & symbols)
        if early:
            raise ValueError(f"loop {name}: the start of {early} reads a carried symbol")
        inner_tables = inner.unrolled if inner is not None else ()
        n_inner = inner.unrolled_count if inner is not None else 1
        entries = [(_renamed(c, 0), start) for c, start in carried]
        for k in range(count * n_inner):
            outer, station = divmod(k, n_inner)
            now = {s: _renamed(s, k) for s, _ in (*carried, *body, *tables, *inner_tables)}
            entries += [(now[t], sp.Float(values[outer])) for t, values in tables]
            entries += [(now[t], sp.Float(values[station])) for t, values in inner_tables]
            memo = {}  # one per pass: its renaming
            entries += [(now[b], xreplace(e, now, memo)) for b, e in body]
            entries += [(_renamed(c, k + 1), xreplace(e, now, memo)) for c, e in update.items()]
        entries += [(c, _renamed(c, count * n_inner)) for c, _ in carried]
        self = super().__new__(cls, entries)
        self.name, self.count, self.carried, self.body = name, count, carried, body
        self.update, self.tables, self.inner = tuple(update.items()), tables, inner
        return self

    def __reduce__(self):
        return Loop, (
            self.name,
            self.count,
            self.carried,
            self.body,
            self.update,
            self.tables,
            self.inner,
        )

    def xreplace(self, substitutions) -> "Loop":
        memo = {}

        def each(entries):
            return tuple((s, xreplace(e, substitutions, memo)) for s, e in entries)

        return Loop(
            self.name,
            self.count,
            each(self.carried),
            each(self.body),
            each(self.update),
            self.tables,
            self.inner,
        )

    @property
    def symbols(self) -> list[sp.Symbol]:
        return [c for c, _ in self.carried]

    def internal(self) -> set:
        """The unrolled names that are not visible after the loop."""
        return {name for name, _ in self} - set(self.symbols)

    @property
    def inner_tables(self) -> tuple:
        """(symbol, offset) of the tables read from the array at run time (none: fixed count)."""
        return self.inner.tables if self.inner is not None else ()

    def passes_text(self) -> str:
        """The pass count as the emitted code's comments state it."""
        if self.inner is None:
            return f"{self.count} passes"
        return f"{self.count} x {self.inner.array}[{self.inner.count_at}] passes"

    def pass_entries(self) -> tuple:
        """One pass as entries: the body, then each carried symbol's next value as <c>_next."""
        return self.body + tuple((_next(c), e) for c, e in self.update)

    def outer_symbols(self) -> set:
        """What one pass reads from outside it (besides the carried and the tables' symbols)."""
        inside = {s for s, _ in (*self.body, *self.tables)} | set(self.symbols)
        inside |= {t for t, _ in self.inner_tables}
        used = free_symbols(*(e for _, e in self.pass_entries()))
        return used - inside


def _next(symbol):
    return sp.Symbol(f"{symbol.name}_next", real=True)


class _Printer(PythonCodePrinter):
    """Python for numba: math.* functions, float literals, small integer powers multiplied out."""

    def __init__(self):
        super().__init__({"standard": "python3", "fully_qualified_modules": True})
        self.calls = set()  # (generated module, function) of the numba lookups printed

    def _print_Function(self, expr):
        """A numba lookup standing for a sympy function (e.g. derivation.aerofoil.section_lift):
        ``numba_call(args..., array, offset)``, recorded in ``calls`` for the module's imports."""
        call = getattr(expr.func, "numba_call", None)
        if call is None:
            return super()._print_Function(expr)
        self.calls.add((expr.func.numba_module, call))
        args = ", ".join(self._print(a) for a in expr.args)
        return f"{call}({args}, {expr.func.array}, {expr.func.offset})"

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
            if free_symbols(expr) & names:
                runs.append(run)
                run, names = [], set()
            run.append((name, expr))
            names.add(name)
        if run:
            runs.append(run)
    return runs


def _run_cse(run, symbols):
    """(assignments, op count) of one run: its common subexpressions, then its named entries."""
    names = [name for name, _ in run]
    replacements, reduced = sp.cse([e for _, e in run], symbols=symbols, order="none")
    assignments = [*replacements, *zip(names, reduced, strict=True)]
    return assignments, int(sum(sp.count_ops(e) for _, e in assignments))


def cse(function: Function):
    """Common subexpressions, stage by stage then of the outputs: (assignments, reduced outputs,
    op count). Assignments are (name, expression) in evaluation order."""
    tmp = sp.numbered_symbols("tmp", real=True)
    assignments = []
    for run in _independent_runs(function.stages):
        assignments += _run_cse(run, tmp)[0]
    replacements, reduced = sp.cse(function.output_exprs(), symbols=tmp, order="none")
    assignments += replacements
    ops = sum(sp.count_ops(e) for _, e in assignments) + sum(sp.count_ops(e) for e in reduced)
    return assignments, reduced, int(ops)


# Kernels of fewer operations are inlined by numba (inline="always"), larger ones are called.
# Measured on the Bo105's aircraft_rhs (2 cores, numba 0.6x): every kernel called cost 18-20% of
# its speed (call overhead, no optimisation across the calls); every kernel inlined kept it but
# took 2.5 times as long to compile; inlining those below 200 operations (all but the rotor's
# coefficients and the airframe loads) was 7% slower than the fully inlined code, compiling as
# fast, and the large kernels are compiled once for all the functions that call them.
INLINE_BELOW_OPERATIONS = 200


@dataclass(frozen=True)
class Kernel:
    """A run of stage entries that several functions of a module evaluate identically, emitted
    once as a jitted function that returns its named entries; the functions call it instead of
    repeating its code. It reads its inputs from the array arguments that all its users share
    (same name, same layout: e.g. params) and takes the others as scalars."""

    name: str
    run: tuple
    users: tuple[str, ...]
    arrays: tuple[Arg, ...] = ()

    def free_symbols(self) -> set:
        return free_symbols(*(e for _, e in self.run))

    @property
    def scalars(self) -> list[sp.Symbol]:
        from_arrays = {var.sym for arg in self.arrays for var in arg.vars}
        return sorted(self.free_symbols() - from_arrays, key=str)

    @property
    def params(self) -> list[str]:
        return [arg.name for arg in self.arrays] + [str(s) for s in self.scalars]

    @property
    def outputs(self) -> list[sp.Symbol]:
        return [name for name, _ in self.run]


def _plain(stages):
    return [group for group in stages if not isinstance(group, Loop)]


def _shared(arg: Arg) -> Arg:
    """The array an argument is read as by shared kernels: its base if it extends one."""
    return arg.base or arg


def _common_arrays(those, free) -> tuple:
    """The array arguments that every one of the functions has (as themselves or as the base
    they extend) and that hold a free symbol."""
    common = set.intersection(*({_shared(a) for a in f.args if a.is_array} for f in those))
    arrays = [_shared(a) for a in those[0].args if a.is_array]
    return tuple(a for a in arrays if a in common and free & {v.sym for v in a.vars})


def shared_kernels(functions) -> dict:
    """{run: Kernel} for every run of stage entries (derivation.emit._independent_runs) that
    occurs in two or more of the functions and reads something (a run of constants, such as a
    variant's zero flap rates, is written inline: a kernel of it would take no arguments),
    named after its first entry, in order of first use."""
    users = {}
    for function in functions:
        for run in dict.fromkeys(tuple(r) for r in _independent_runs(_plain(function.stages))):
            users.setdefault(run, []).append(function)
    kernels, taken = {}, set()
    for run, those in users.items():
        free = free_symbols(*(e for _, e in run))
        if len(those) < 2 or not free:
            continue
        base = f"_stage_{run[0][0]}"
        name, k = base, 2
        while name in taken:
            name, k = f"{base}_{k}", k + 1
        taken.add(name)
        arrays = _common_arrays(those, free)
        kernels[run] = Kernel(name, run, tuple(f.name for f in those), arrays)
    return kernels


@dataclass(frozen=True)
class LoopKernel:
    """One pass of a Loop, emitted once per module as ``_loop_<name>`` for every function that
    evaluates the loop: it takes the shared arrays, the carried values, the pass's table values
    and the other inputs as scalars, and returns the carried values for the next pass."""

    loop: Loop
    users: tuple[str, ...]
    arrays: tuple[Arg, ...] = ()

    @property
    def name(self) -> str:
        return f"_loop_{self.loop.name}"

    @property
    def scalars(self) -> list[sp.Symbol]:
        from_arrays = {var.sym for arg in self.arrays for var in arg.vars}
        return sorted(self.loop.outer_symbols() - from_arrays, key=str)

    def table_name(self, symbol) -> str:
        return f"_{self.loop.name.upper()}_{symbol.name.upper()}"

    @property
    def params(self) -> list[str]:
        tables = [str(t) for t, _ in (*self.loop.tables, *self.loop.inner_tables)]
        return (
            [a.name for a in self.arrays]
            + list(map(str, self.loop.symbols))
            + tables
            + [str(s) for s in self.scalars]
        )


def loop_kernels(functions) -> dict:
    """{loop: LoopKernel} for every Loop among the functions' stages, in order of first use."""
    users = {}
    for function in functions:
        for group in function.stages:
            if isinstance(group, Loop):
                users.setdefault(group, {})[function.name] = function
    names = [loop.name for loop in users]
    if len(set(names)) < len(names):
        raise ValueError(f"loops {sorted(names)}: expected one name per distinct loop")
    return {
        loop: LoopKernel(
            loop, tuple(those), _common_arrays(list(those.values()), loop.outer_symbols())
        )
        for loop, those in users.items()
    }


def _pass_assignments(loop: Loop):
    """(assignments, op count) of one pass: each independent run of it through cse."""
    tmp, assignments, ops = sp.numbered_symbols("tmp", real=True), [], 0
    for run in _independent_runs((loop.pass_entries(),)):
        pieces, run_ops = _run_cse(run, tmp)
        assignments, ops = assignments + pieces, ops + run_ops
    return assignments, ops


def emit_loop_kernel(kernel: LoopKernel) -> tuple[str, int]:
    """Python source of one pass of a loop (and its tables), and its operation count."""
    loop = kernel.loop
    assignments, ops = _pass_assignments(loop)
    carried = ", ".join(map(str, loop.symbols))
    doc = textwrap.wrap(
        f"One pass of the loop {loop.name} ({loop.passes_text()}, carrying {carried}), "
        f"used by {', '.join(kernel.users)}: the carried values for the next pass.",
        96,
    )
    inline = ', inline="always"' if ops < INLINE_BELOW_OPERATIONS else ""
    code = [
        f"{kernel.table_name(t)} = ({_wrapped([repr(float(v)) for v in values], '    ')}\n)"
        for t, values in loop.tables
    ]
    code += [
        f"{'' if not code else chr(10)}@njit(cache=True, fastmath=True{inline})",
        f"def {kernel.name}({_wrapped(kernel.params, '    ')}\n):",
        f'    """{doc[0]}',
        *(f"    {line}" for line in doc[1:]),
        "",
        f'    Operations after cse: {ops} per pass"""',
    ]
    for arg in kernel.arrays:
        code += _unpack(arg, loop.outer_symbols())
    code += [f"    {name} = {_PRINTER.doprint(expr)}" for name, expr in assignments]
    code.append(f"    return ({_wrapped([_next(c) for c in loop.symbols])}\n    )")
    return "\n".join(code) + "\n", ops


def _unpack(arg: Arg, used) -> list[str]:
    return [
        f"    {var.symbol} = {arg.name}[{i}]  # {var.name} [{var.unit}]"
        for i, var in enumerate(arg.vars)
        if var.sym in used
    ]


def _wrapped(names, indent="        ") -> str:
    """Comma-separated names wrapped at 100 columns, each line indented (inside brackets)."""
    lines = textwrap.wrap(", ".join(map(str, names)) + ",", 100 - len(indent))
    return "".join(f"\n{indent}{line}" for line in lines)


def _stage_comment(run) -> str:
    names = [str(name) for name, _ in run]
    shown = ", ".join(names[:6]) + (f", ... ({len(names)} entries)" if len(names) > 6 else "")
    return f"    # --- stage: {shown}"


def emit_kernel(kernel: Kernel) -> tuple[str, int]:
    """Python source of one shared stage kernel, and its operation count."""
    assignments, ops = _run_cse(kernel.run, sp.numbered_symbols("tmp", real=True))
    doc = textwrap.wrap(
        f"Stage entries {', '.join(map(str, kernel.outputs))}, shared by "
        f"{', '.join(kernel.users)}.",
        96,
    )
    inline = ', inline="always"' if ops < INLINE_BELOW_OPERATIONS else ""
    code = [
        f"@njit(cache=True, fastmath=True{inline})",
        f"def {kernel.name}({_wrapped(kernel.params, '    ')}\n):",
        f'    """{doc[0]}',
        *(f"    {line}" for line in doc[1:]),
        "",
        f'    Operations after cse: {ops}"""',
    ]
    for arg in kernel.arrays:
        code += _unpack(arg, kernel.free_symbols())
    code += [f"    {name} = {_PRINTER.doprint(expr)}" for name, expr in assignments]
    code.append(f"    return ({_wrapped(kernel.outputs)}\n    )")
    return "\n".join(code) + "\n", ops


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
    """Every symbol must be an input or a named stage: emitted code can refer to nothing else
    (in particular not to the passes of a loop, only to its carried symbols after it)."""
    defined = set(function.input_symbols()) | {n for group in function.stages for n, _ in group}
    undefined = sorted(map(str, function.used_symbols() - defined))
    if undefined:
        raise ValueError(f"{function.name}: symbols neither inputs nor stages: {undefined}")
    loops = [g for g in function.stages if isinstance(g, Loop)]
    arrays = {a.name: a for a in function.args if a.is_array}
    for loop in loops:
        inner = loop.inner
        if inner is None:
            continue
        array = arrays.get(inner.array)
        last = max(inner.count_at, *(o + inner.max_count - 1 for _, o in inner.tables))
        if array is None or min(inner.count_at, *(o for _, o in inner.tables)) < len(array.vars):
            raise ValueError(
                f"{function.name}: loop {loop.name} reads its count and tables from "
                f"{inner.array!r}, expected an array argument, after its Vars (elements to {last})"
            )
    outside = [*function.output_exprs(), *(e for g in _plain(function.stages) for _, e in g)]
    outside += [e for loop in loops for _, e in (*loop.carried, *loop.pass_entries())]
    hidden = set().union(*(loop.internal() for loop in loops))
    read = sorted(map(str, free_symbols(*outside) & hidden))
    if read:
        raise ValueError(
            f"{function.name}: reads {read} inside a loop, expected its carried symbols"
        )


def _emit_loop(loop: Loop, kernel: LoopKernel, tmp) -> tuple[list[str], set, int]:
    """(lines, symbols read, op count: the start and every pass) of a loop inside a function."""
    lines = [f"    # --- loop: {loop.name}, {loop.passes_text()} of {kernel.name}"]
    read, ops = set(kernel.scalars), 0
    for run in _independent_runs((loop.carried,)):
        assignments, run_ops = _run_cse(run, tmp)
        lines += [f"    {name} = {_PRINTER.doprint(expr)}" for name, expr in assignments]
        read |= free_symbols(*(e for _, e in run))
        ops += run_ops
    tables = [f"{kernel.table_name(t)}[_pass]" for t, _ in loop.tables]
    inner, indent = loop.inner, " " * 8
    if inner is not None:
        tables += [f"{inner.array}[{offset} + _inner]" for _, offset in inner.tables]
        indent = " " * 12
    called = [a.name for a in kernel.arrays] + list(map(str, loop.symbols)) + tables
    called += list(map(str, kernel.scalars))
    lines.append(f"    for _pass in range({loop.count}):")
    if inner is not None:
        lines[-1:] = [
            f"    _inner_count = min(int({inner.array}[{inner.count_at}]), {inner.max_count})",
            *lines[-1:],
            "        for _inner in range(_inner_count):",
        ]
    lines.append(
        f"{indent}({_wrapped(loop.symbols, indent + '    ')}\n{indent}) = {kernel.name}("
        f"{_wrapped(called, indent + '    ')}\n{indent})"
    )
    passes = loop.count * (1 if inner is None else inner.unrolled_count)
    return lines, read, ops + passes * _pass_assignments(loop)[1]


def _emit_runs(group, kernels, tmp, body, read, ops):
    """A plain stage group, run by run: inline, or a call to its shared kernel."""
    for run in _independent_runs((group,)):
        body.append(_stage_comment(run))
        kernel = kernels.get(tuple(run))
        assignments, run_ops = _run_cse(run, tmp if kernel is None else sp.numbered_symbols("k"))
        ops += run_ops
        if kernel is None:
            body += [f"    {name} = {_PRINTER.doprint(expr)}" for name, expr in assignments]
            read |= free_symbols(*(e for _, e in run))
            continue
        read |= set(kernel.scalars)
        returned, called = _wrapped(kernel.outputs), _wrapped(kernel.params)
        body.append(f"    ({returned}\n    ) = {kernel.name}({called}\n    )")
    return body, read, ops


def emit_function(function: Function, kernels=None, loops=None) -> tuple[str, int]:
    """Python source of one jitted function, and its operation count (with that of the shared
    stage kernels it calls, ``kernels`` from shared_kernels, and of every pass of its loops,
    ``loops`` from loop_kernels)."""
    _check_defined(function)
    kernels = kernels or {}
    loops = loop_kernels([function]) if loops is None else loops
    tmp = sp.numbered_symbols("tmp", real=True)
    body, ops = [], 0
    read = free_symbols(*function.output_exprs())  # here, not in kernels
    for group in function.stages:
        if isinstance(group, Loop):
            lines, loop_read, loop_ops = _emit_loop(group, loops[group], tmp)
            body, read, ops = body + lines, read | loop_read, ops + loop_ops
            continue
        body, read, ops = _emit_runs(group, kernels, tmp, body, read, ops)
    replacements, reduced = sp.cse(function.output_exprs(), symbols=tmp, order="none")
    ops += sum(sp.count_ops(e) for _, e in replacements) + sum(sp.count_ops(e) for e in reduced)
    ops = int(ops)
    params = [arg.name for arg in function.args] + [out.name for out in function.outs]
    doc = "\n".join(f"    {line}" if line else "" for line in _docstring(function, ops))
    code = [
        "@njit(cache=True, fastmath=True)",
        f"def {function.name}({', '.join(params)}):",
        f'    """{doc.lstrip()}\n    """',
    ]
    for arg in function.args:
        if arg.is_array:
            code += _unpack(arg, read)
    code += body
    if function.stages:
        code.append("    # --- outputs")
    code += [f"    {name} = {_PRINTER.doprint(expr)}" for name, expr in replacements]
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
    """The whole text of one generated module: the shared stage kernels, then the functions."""
    kernels, loops = shared_kernels(functions), loop_kernels(functions)
    _PRINTER.calls = set()
    emitted = [emit_function(f, kernels, loops) for f in functions]
    kernel_code = [emit_kernel(k)[0] for k in kernels.values()]
    loop_code = [emit_loop_kernel(k)[0] for k in loops.values()]
    imports = "".join(f"\nfrom .{source} import {name}" for source, name in sorted(_PRINTER.calls))
    counts = "".join(
        f"\n    {f.name!r}: {ops}," for f, (_, ops) in zip(functions, emitted, strict=True)
    )
    parts = [
        banner(generator, module, source_sha256),
        f'"""{doc.strip()}"""\n',
        f"import math  # noqa: F401\n\nfrom numba import njit\n{imports}",
        f'DERIVATION_SHA256 = "{source_sha256}"\nSYMPY_VERSION = "{sp.__version__}"\n',
        "# Operations per function after common-subexpression elimination (with the stage",
        "# kernels each calls).",
        f"OPERATION_COUNTS = {{{counts}\n}}\n",
    ]
    labels = "".join(
        f"\n    {f'{f.name}.{out.name}'!r}: {tuple(out.labels)!r},"
        for f in functions
        for out in f.outs
        if out.labels
    )
    if labels:
        parts += [
            "# Row labels of the labelled outputs, by 'function.output': the runtime reads",
            "# positions from here (never retyped).",
            f"OUTPUT_LABELS = {{{labels}\n}}\n",
        ]
    if kernels:
        parts.append(
            "# Stage kernels: runs of stage entries that several functions below evaluate\n"
            "# identically, emitted once (derivation.emit.shared_kernels)."
        )
        parts += [f"\n{code}" for code in kernel_code]
    if loops:
        parts.append(
            "# Loop kernels: one pass of each loop (derivation.emit.Loop), called once per pass\n"
            "# by the functions below."
        )
        parts += [f"\n{code}" for code in loop_code]
    parts += [f"\n{code}" for code, _ in emitted]
    return "\n".join(parts)
