"""The Level 2 blade-element rotor at run time (derivation/blade_element.py): its start from a
Level 1 state, the parameter vector it reads (the aircraft's, then its section data) and a
Python-callable right-hand side for trim and linearisation of the periodic model. No physics
here: the functions are emitted.

Parameters of the blade-element rotors (``model_params``): layouts.PARAMETER, then
layouts.BLADE_ELEMENT_DATA (root cut-out [m], tip-loss switch), then the span stations
(``station_block``: their count, SPAN_STATIONS_MAX Gauss-Legendre nodes on [0, 1] and as many
weights, from derivation.layouts.BLADE_ELEMENT_STATIONS_START), then the aircraft file's aerofoil
table packed as generated/aerofoil.py ``packed_section`` reads it (``pack_table``: n_alpha,
n_mach, the grids, c_l, c_d, c_m row-major), from derivation.layouts.BLADE_ELEMENT_TABLE_START.
"""

import functools

import numpy as np

from heliflight.errors import InputError
from heliflight.generated import aircraft as _aircraft
from heliflight.generated import blade_element as _emitted
from heliflight.generated.layouts import (
    BLADE_ELEMENT_DATA_ROOT_CUTOUT,
    BLADE_ELEMENT_DATA_TIP_LOSS_SWITCH,
    BLADE_ELEMENT_NODES_START,
    BLADE_ELEMENT_STATIONS_START,
    BLADE_ELEMENT_TABLE_START,
    BLADE_ELEMENT_WEIGHTS_START,
    N_AIRCRAFT_STATE_BLADE_ELEMENT,
    N_BLADE_ELEMENT_DATA,
    N_PARAMETER,
    SPAN_STATIONS_DEFAULT,
    SPAN_STATIONS_MAX,
)
from heliflight.layout import PARAMETER

TABLE_START = BLADE_ELEMENT_TABLE_START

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
        np.asarray(state, dtype=float),
        np.asarray(demand, dtype=float),
        model_params(aircraft),
        x_dot,
    )
    return x_dot


def pack_table(table) -> np.ndarray:
    """An AerofoilTable (heliflight.aerofoil) as packed_section reads it: n_alpha, n_mach, the
    alpha [rad] and Mach grids, then c_l, c_d, c_m row-major (n_alpha, n_mach)."""
    n_alpha, n_mach = len(table.alpha_grid), len(table.mach_grid)
    for name in ("c_l", "c_d", "c_m"):
        shape = np.shape(getattr(table, name))
        if shape != (n_alpha, n_mach):
            raise InputError(f"{name}: got shape {shape}, expected ({n_alpha}, {n_mach})")
    parts = [[n_alpha, n_mach], table.alpha_grid, table.mach_grid]
    parts += [np.ravel(table.c_l), np.ravel(table.c_d), np.ravel(table.c_m)]
    return np.concatenate([np.asarray(p, dtype=float) for p in parts])


@functools.lru_cache(maxsize=16)
def _packed_file_table(data) -> np.ndarray:
    return pack_table(data.aerofoil_table())


def station_block(count) -> np.ndarray:
    """The span stations as the emitted loop reads them (derivation.layouts
    BLADE_ELEMENT_STATIONS_START on): the count, then the Gauss-Legendre nodes on [0, 1] and the
    weights of a ``count``-point rule (numpy leggauss mapped from [-1, 1]), each padded with
    zeros to SPAN_STATIONS_MAX."""
    if isinstance(count, bool) or not isinstance(count, int | np.integer):
        raise InputError(f"span_stations: got {count!r}, expected an integer")
    if not 1 <= count <= SPAN_STATIONS_MAX:
        raise InputError(f"span_stations: got {count}, expected 1-{SPAN_STATIONS_MAX}")
    x, w = np.polynomial.legendre.leggauss(int(count))
    block = np.zeros(BLADE_ELEMENT_TABLE_START - BLADE_ELEMENT_STATIONS_START)
    block[0] = count
    nodes = BLADE_ELEMENT_NODES_START - BLADE_ELEMENT_STATIONS_START
    weights = BLADE_ELEMENT_WEIGHTS_START - BLADE_ELEMENT_STATIONS_START
    block[nodes : nodes + count] = (1 + x) / 2
    block[weights : weights + count] = w / 2
    return block


def section_data(
    aircraft, tip_loss=None, table=None, root_cutout=None, span_stations=None
) -> np.ndarray:
    """BLADE_ELEMENT_DATA, the span stations and the packed table: from the aircraft's
    [blade_element] data, or ``table`` (an AerofoilTable), ``root_cutout`` [m] and
    ``span_stations`` where given (for studies and checks; the stations default to the data's,
    else SPAN_STATIONS_DEFAULT); ``tip_loss`` (default the data's, True from a file) switches
    Prandtl's factor."""
    data = aircraft.blade_element
    if data is None and (table is None or root_cutout is None):
        raise InputError(
            f"blade_element: aircraft {aircraft.name!r} has none, expected a [blade_element] "
            "table (aerofoil, root cut-out) for the blade_element model"
        )
    cutout = data.root_cutout if root_cutout is None else float(root_cutout)
    hinge = aircraft.parameter("hinge_offset")
    radius = aircraft.parameter("rotor_radius")
    if not hinge <= cutout < radius:
        raise InputError(
            f"blade_element.root_cutout: got {cutout!r} m, expected hinge_offset = {hinge} m "
            f"<= root_cutout < rotor_radius = {radius} m (the span from the cut-out flaps)"
        )
    block = np.empty(N_BLADE_ELEMENT_DATA)
    block[BLADE_ELEMENT_DATA_ROOT_CUTOUT] = cutout
    if tip_loss is None:
        tip_loss = True if data is None else data.tip_loss
    block[BLADE_ELEMENT_DATA_TIP_LOSS_SWITCH] = 1.0 if tip_loss else 0.0
    if span_stations is None:
        span_stations = SPAN_STATIONS_DEFAULT if data is None else data.span_stations
    packed = _packed_file_table(data) if table is None else pack_table(table)
    return np.concatenate([block, station_block(span_stations), packed])


def model_params(aircraft, params=None, **options) -> np.ndarray:
    """The params argument of the blade-element rotors: ``params`` (default aircraft.params,
    layouts.PARAMETER) followed by section_data(aircraft, **options)."""
    params = aircraft.params if params is None else np.asarray(params, dtype=float)
    if params.shape != (N_PARAMETER,):
        raise InputError(f"params: got shape {params.shape}, expected ({N_PARAMETER},)")
    return np.concatenate([params, section_data(aircraft, **options)])
