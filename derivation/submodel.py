"""The sub-model contract and the wiring check (docs/design.md, "The sub-model contract").

In the spirit of OpenFAST's modules (inputs u, parameters p, states x, outputs y) and of JSBSim's
`struct Inputs` filled by one `FGFDMExec::LoadInputs`: a sub-model declares by name what it reads
from the others and what it offers them, and one wiring table (derivation.aircraft.WIRING) says
who feeds whom. A SubModel is built lazily by a cached function of its derivation module, so that
importing a module derives nothing.

A sub-model holds:
- inputs: {name: sympy symbol} it reads from other sub-models (or the rigid body, or the
  demands); the wiring feeds each exactly once, substituting the producer's output expression
  where it is not that very symbol;
- parameters: names from layouts.PARAMETER; states: {state symbol: its d/dt row} (the state
  derivatives, layouts' symbols);
- stages: {stage name: ((symbol, expression), ...)}: named intermediate quantities. Sub-models
  may contribute to a stage of the same name (e.g. every rotor's "kinematics"); the stages are
  evaluated in the topological order of their dependencies (stage_order), never by position;
- outputs: {name: expression} offered to other sub-models (a stage's symbol, a state, or a named
  expression);
- loads: {name: (force, moment)}, 3-vectors in the frame and about the point that `frame` names.

check_wiring raises WiringError (one line naming the sub-model, the name and what was expected)
on: an input fed twice or not at all, a source that is not a declared output, an output nobody
reads, a symbol a sub-model uses but does not declare (or an input it declares but does not
use), an unknown parameter or sub-model; stage_order raises it on an algebraic loop (a cycle of
stages).
"""

from dataclasses import dataclass, field

import sympy as sp

from derivation.dag import free_symbols


class WiringError(ValueError):
    """A wiring table that does not fit the sub-models' declarations; the message names them."""


@dataclass(frozen=True)
class SubModel:
    """One sub-model's declaration (module docstring)."""

    name: str
    summary: str
    reference: str  # book section or source
    inputs: dict = field(default_factory=dict)  # name -> symbol read from another sub-model
    parameters: tuple = ()  # names in layouts.PARAMETER
    states: dict = field(default_factory=dict)  # state symbol -> d/dt expression
    stages: dict = field(default_factory=dict)  # stage name -> ((symbol, expr), ...)
    outputs: dict = field(default_factory=dict)  # name -> expression offered to the others
    loads: dict = field(default_factory=dict)  # name -> (force 3x1, moment 3x1)
    frame: str = ""  # frame and point of the loads, e.g. "body axes, about the cg"

    def defined(self) -> set:
        """The symbols this sub-model defines itself: its states and its stage entries."""
        return set(self.states) | {s for entries in self.stages.values() for s, _ in entries}

    def expressions(self) -> list:
        """Every expression it evaluates: stage entries, state rows, outputs and loads."""
        exprs = [e for entries in self.stages.values() for _, e in entries]
        exprs += list(self.states.values()) + list(self.outputs.values())
        for force, moment in self.loads.values():
            exprs += [*force, *moment]
        return [sp.sympify(e) for e in exprs]


@dataclass(frozen=True)
class Wire:
    """consumer.input <- producer.output."""

    consumer: str
    input: str
    producer: str
    output: str

    def __str__(self):
        return f"{self.consumer}.{self.input} <- {self.producer}.{self.output}"


def wires(table) -> tuple:
    """The wires of a table of rows (consumer, {producer: "input input=output ..."}): one row per
    consuming sub-model; an input takes the producer's output of the same name unless renamed."""
    out = []
    for consumer, sources in table:
        for producer, names in sources.items():
            for item in names.split():
                name, _, source = item.partition("=")
                out.append(Wire(consumer, name, producer, source or name))
    return tuple(out)


def _fed(feeds, models, consumer, input_name):
    """The producer's output that the wiring table feeds to ``consumer.input_name``."""
    wire = feeds.get((consumer, input_name))
    if wire is None:
        raise WiringError(f"{consumer}.{input_name}: input fed by no row of the wiring table")
    return models[wire.producer].outputs[wire.output]


def check_wiring(models: dict, table, parameters, sinks=(), built=("demand", "loads")) -> dict:
    """Check a wiring table against the sub-models (module docstring) and return, per consumer,
    {input symbol: the producer's output expression}. ``models``: {name: SubModel}; ``sinks``:
    consumers that are not sub-models (e.g. the aircraft's outputs), {name: input names};
    ``built``: producers that the assembly makes of the others (their symbols not checked)."""
    sinks = dict(sinks)
    known_parameters = {v.symbol for v in parameters}
    parameter_symbols = {v.sym for v in parameters}
    feeds, used_outputs = {}, set()
    for wire in wires(table):
        if wire.consumer not in models and wire.consumer not in sinks:
            raise WiringError(f"{wire}: consumer {wire.consumer!r} is not a sub-model")
        if wire.producer not in models:
            raise WiringError(f"{wire}: producer {wire.producer!r} is not a sub-model")
        producer = models[wire.producer]
        if wire.output not in producer.outputs:
            raise WiringError(
                f"{wire}: {wire.producer} has no output {wire.output!r}, expected one of "
                f"{sorted(producer.outputs)}"
            )
        declared = models[wire.consumer].inputs if wire.consumer in models else sinks[wire.consumer]
        if wire.input not in declared:
            raise WiringError(
                f"{wire}: {wire.consumer} declares no input {wire.input!r}, expected one of "
                f"{sorted(declared)}"
            )
        key = (wire.consumer, wire.input)
        if key in feeds:
            raise WiringError(f"{wire}: input fed twice (also by {feeds[key]})")
        feeds[key] = wire
        used_outputs.add((wire.producer, wire.output))
    connections = {name: {} for name in (*models, *sinks)}
    for name, model in models.items():
        for parameter in model.parameters:
            if parameter not in known_parameters:
                raise WiringError(
                    f"{name}: parameter {parameter!r} is not in layouts.PARAMETER, expected one "
                    "of its symbols"
                )
        for input_name, symbol in model.inputs.items():
            connections[name][symbol] = _fed(feeds, models, name, input_name)
    for sink, names in sinks.items():
        for input_name in names:
            connections[sink][input_name] = _fed(feeds, models, sink, input_name)
    for name, model in models.items():
        if name in built:
            continue
        allowed = set(model.inputs.values()) | model.defined()
        allowed |= {s for s in parameter_symbols if s.name in model.parameters}
        used = free_symbols(*model.expressions())
        undeclared = sorted(s.name for s in used - allowed)
        if undeclared:
            raise WiringError(
                f"{name}: uses {', '.join(undeclared)}, expected each among its inputs, "
                "parameters, states or stages"
            )
        idle = sorted(n for n, symbol in model.inputs.items() if symbol not in used)
        if idle:
            raise WiringError(f"{name}: declares inputs {', '.join(idle)} that it does not use")
        for output in model.outputs:
            if (name, output) not in used_outputs:
                raise WiringError(f"{name}.{output}: output read by no row of the wiring table")
    return connections


def stage_order(stages: dict) -> tuple:
    """Stage names in an evaluation order: each stage after every stage that defines a symbol it
    uses (Kahn's algorithm; among the stages ready, the first in ``stages``' order). Raises
    WiringError on a cycle (an algebraic loop) or a symbol defined by two stages."""
    defined_by = {}
    for name, entries in stages.items():
        for symbol, _ in entries:
            if symbol in defined_by:
                raise WiringError(
                    f"stage {name}: {symbol} is also defined by stage {defined_by[symbol]}, "
                    "expected one definition"
                )
            defined_by[symbol] = name
    needs = {
        name: {
            defined_by[s]
            for s in free_symbols(*(e for _, e in entries))
            if s in defined_by and defined_by[s] != name
        }
        for name, entries in stages.items()
    }
    order, done = [], set()
    while len(order) < len(stages):
        ready = [n for n in stages if n not in done and needs[n] <= done]
        if not ready:
            stuck = sorted(n for n in stages if n not in done)
            raise WiringError(f"stages {stuck}: algebraic loop, expected an order without cycles")
        order.append(ready[0])
        done.add(ready[0])
    return tuple(order)


def needed_stages(stages: dict, order, exprs) -> tuple:
    """The names, in ``order``, of the stages that the expressions need (directly or through
    other stages)."""
    defined_by = {s: name for name, entries in stages.items() for s, _ in entries}
    wanted = set()
    pending = free_symbols(*exprs)
    while pending:
        symbol = pending.pop()
        name = defined_by.get(symbol)
        if name is None or name in wanted:
            continue
        wanted.add(name)
        pending |= free_symbols(*(e for _, e in stages[name]))
    return tuple(n for n in order if n in wanted)


def wiring_markdown(table) -> str:
    """The wiring table as a markdown table: one line per consumer, its inputs by producer."""
    lines = ["| sub-model | reads (input <- producer.output) |", "| --- | --- |"]
    for consumer, sources in table:
        reads = []
        for producer, names in sources.items():
            items = [n.partition("=") for n in names.split()]
            shown = ", ".join(f"{a}={b}" if b else a for a, _, b in items)
            reads.append(f"{producer}: {shown}")
        lines.append(f"| {consumer} | {'; '.join(reads)} |")
    return "\n".join(lines) + "\n"
