"""The Level 2 blade-element rotor at run time (derivation/blade_element.py): its start from a
Level 1 state and a Python-callable right-hand side for trim and linearisation of the periodic
model. No physics here: both are emitted functions."""

import numpy as np

from heliflight.errors import InputError
from heliflight.generated import aircraft as _aircraft
from heliflight.generated import blade_element as _emitted
from heliflight.generated.layouts import N_AIRCRAFT_STATE_BLADE_ELEMENT
from heliflight.layout import PARAMETER

MODEL = "blade_element"
BLADES = 4  # derivation.layouts.BLADE_ELEMENT_BLADES: the blade count emitted


def check_blades(aircraft) -> None:
    """The emitted Level 2 rotor has BLADES blades: refuse other aircraft in one line."""
    count = aircraft.params[PARAMETER.index["blade_count"]]
    if count != BLADES:
        raise InputError(
            f"blade_count: got {count:g}, expected {BLADES} (the blade_element model is "
            f"emitted for {BLADES} blades)"
        )


def start_state(aircraft, full_state) -> np.ndarray:
    """Level 2 state from a Level 1 (full-model) state: blade k on the multiblade flapping at
    psi_k = 2 pi (k - 1) / N_b, rotor azimuth 0 (generated blade_element_start)."""
    check_blades(aircraft)
    out = np.empty(N_AIRCRAFT_STATE_BLADE_ELEMENT)
    _emitted.blade_element_start(np.asarray(full_state, dtype=float), aircraft.params, out)
    return out


def derivatives(aircraft, state, demand) -> np.ndarray:
    """x_dot of the Level 2 aircraft (layouts.AIRCRAFT_STATE_BLADE_ELEMENT) at (state, demand)."""
    check_blades(aircraft)
    x_dot = np.empty(N_AIRCRAFT_STATE_BLADE_ELEMENT)
    _aircraft.aircraft_rhs_blade_element(
        np.asarray(state, dtype=float), np.asarray(demand, dtype=float), aircraft.params, x_dot
    )
    return x_dot
