"""A variant's substitutions as alias stages and overridden entries
(derivation.aircraft._split_substitutions) evaluate to the same values as substituting them into
every stage and row (what a Variant's substitutions mean), on toy stages at random points; where
that would not hold (a key inside a value, an expression key) everything is substituted."""

import numpy as np
import sympy as sp

from derivation import aircraft as ac
from derivation.layouts import AIRCRAFT_STATE, PARAMETER
from derivation.submodel import stage_order

_S = {v.symbol: v.sym for v in AIRCRAFT_STATE}
_P = {v.symbol: v.sym for v in PARAMETER}
Omega, Q_e, u, w = _S["Omega"], _S["Q_e"], _S["u"], _S["w"]  # Omega, Q_e: not fixed-speed states
Omega_0, R = _P["Omega_0"], _P["R"]
a, b, c, d, e = sp.symbols("a b c d e", real=True)  # stage entries
STAGES = {
    "first": ((a, Omega * R + u), (b, u * Q_e), (e, w * Omega)),
    "second": ((c, b + w * Omega), (d, c * a * b)),
}
ROW = d + b * Omega + Q_e


def _split(substitutions):
    spec = ac.Variant("AIRCRAFT_STATE_FIXED_SPEED", "toy", substitutions=substitutions)
    return ac._split_substitutions(spec, STAGES)


def _values(stages, row, inputs):
    """The row evaluated through the stages, in the order of their dependencies."""
    known = dict(inputs)
    for name in stage_order(stages):
        for symbol, expr in stages[name]:
            known[symbol] = float(sp.sympify(expr).xreplace(known))
    return float(sp.sympify(row).xreplace(known))


def _check(substitutions):
    """The split form's row against substituting everywhere, at random inputs."""
    aliases, overrides, left = _split(substitutions)
    split = {**aliases, **{n: ac._overridden(e, overrides) for n, e in STAGES.items()}}
    split = {n: ac._substituted(e, left) for n, e in split.items()}
    substituted = {n: ac._substituted(e, substitutions) for n, e in STAGES.items()}
    rng = np.random.default_rng(12)
    for _ in range(5):
        # Omega and Q_e, dropped states, are inputs only where they are not substituted.
        held = [s for s in (Omega_0, R, u, w, Omega, Q_e) if s not in substitutions]
        inputs = {s: rng.uniform(0.5, 2.0) for s in held}
        exact = _values(substituted, ROW.xreplace(substitutions), inputs)
        assert abs(_values(split, ROW.xreplace(left), inputs) - exact) <= 1e-14 * abs(exact)
    return aliases, overrides, left


def test_dropped_states_become_alias_stages():
    aliases, overrides, left = _check({Omega: Omega_0, Q_e: 3 * u})
    assert aliases == {"variant_Omega": ((Omega, Omega_0),), "variant_Q_e": ((Q_e, 3 * u),)}
    assert overrides == {} and left == {}
    # A constant too (written inline, not as a kernel: derivation.emit.shared_kernels).
    aliases, overrides, left = _check({Omega: Omega_0, Q_e: 0})
    assert list(aliases) == ["variant_Omega", "variant_Q_e"] and overrides == {} and left == {}


def test_a_stage_entry_is_overridden_where_its_stage_can_evaluate_it():
    # b's value reads a, before b in its stage; a's reads e, after a in its stage: substituted.
    aliases, overrides, left = _check({Omega: Omega_0, b: a + u})
    assert list(aliases) == ["variant_Omega"] and overrides == {b: a + u} and left == {}
    aliases, overrides, left = _check({Omega: Omega_0, a: e + 1})
    assert list(aliases) == ["variant_Omega"] and overrides == {} and left == {a: e + 1}


def test_inputs_are_substituted_not_aliased():
    # u is a state of the variant, R a parameter: shared kernels read both from their arrays.
    aliases, overrides, left = _check({u: 2 * w, R: Omega_0 + 1, Q_e: w})
    assert list(aliases) == ["variant_Q_e"] and overrides == {}
    assert left == {u: 2 * w, R: Omega_0 + 1}


def test_a_key_inside_a_value_or_an_expression_key_substitutes_everything():
    # Substituting is simultaneous: b's uses read a + u with a's own entry, not a = w (as an
    # override of a would make them); an expression key is matched where it stands.
    for substitutions in ({a: w, b: a + u}, {Q_e: w, Omega * R: u}):
        assert _check(substitutions) == ({}, {}, substitutions)
