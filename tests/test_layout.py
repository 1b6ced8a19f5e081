"""The emitted layouts agree with the one definition in derivation/layouts.py."""

import numpy as np
import pytest

from derivation import layouts as source
from heliflight.generated import layouts as emitted
from heliflight.layout import CONTROL, PARAMETER, STATE


@pytest.mark.parametrize("kind", ["STATE", "CONTROL", "PARAMETER"])
def test_emitted_layout_matches_its_definition(kind):
    definition = source.LAYOUTS[kind]
    assert getattr(emitted, f"N_{kind}") == len(definition)
    assert getattr(emitted, f"{kind}_SYMBOLS") == tuple(v.symbol for v in definition)
    assert getattr(emitted, f"{kind}_UNITS") == tuple(v.unit for v in definition)
    for i, var in enumerate(definition):
        assert getattr(emitted, f"{kind}_{var.name.upper()}") == i


def test_emitted_constants_match_their_definition():
    """derivation.layouts.CONSTANTS (the span-station block of the blade-element params)."""
    for name, value in source.CONSTANTS.items():
        assert getattr(emitted, name) == value, name
    assert (
        emitted.BLADE_ELEMENT_STATIONS_START == emitted.N_PARAMETER + emitted.N_BLADE_ELEMENT_DATA
    )
    span = emitted.SPAN_STATIONS_MAX
    assert emitted.BLADE_ELEMENT_TABLE_START == emitted.BLADE_ELEMENT_STATIONS_START + 1 + 2 * span


def test_vectors_by_name_round_trip():
    state = STATE.vector(roll_rate=0.3, heading=1.0)
    assert state[emitted.STATE_ROLL_RATE] == 0.3 and state[emitted.STATE_HEADING] == 1.0
    assert STATE.as_dict(state)["roll_rate"] == 0.3
    assert PARAMETER.vector()[emitted.PARAMETER_GRAVITY] == pytest.approx(9.80665)
    assert len(CONTROL) == 4
    with pytest.raises(KeyError, match="unknown state names"):
        STATE.vector(roll_rat=1.0)
    with pytest.raises(ValueError, match="expected 12"):
        STATE.as_dict(np.zeros(3))
