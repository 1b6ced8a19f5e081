"""to_statespace() and the handling-qualities metrics for every aircraft and every model variant
(heliflight.variants.MODELS): the state spaces are sized and finite, and the bandwidths, phase
delays and heave fit have finite values of the expected sign."""

import math

import numpy as np
import pytest

from heliflight import load_aircraft
from heliflight.handling_qualities import attitude_bandwidth
from heliflight.linearize import linearize
from heliflight.response_metrics import linear_heave_fit, pitch_roll_coupling
from heliflight.trim import trim
from heliflight.variants import MODELS, PERIODIC

AIRCRAFT = ("bo105", "lynx", "puma")
SPEED_KT = 80.0


@pytest.fixture(scope="module")
def trims():
    """(aircraft, hover trim, cruise trim) by name: the heave fit is a hover criterion."""
    found = {}
    for name in AIRCRAFT:
        aircraft = load_aircraft(name)
        found[name] = (aircraft, trim(aircraft, 0.0), trim(aircraft, SPEED_KT))
    return found


@pytest.mark.parametrize("model", sorted(set(MODELS) - PERIODIC))  # periodic: branch periodic
@pytest.mark.parametrize("name", AIRCRAFT)
def test_state_space_and_metrics_of_every_aircraft_and_variant(trims, name, model):
    aircraft, hover, cruise = trims[name]
    lin = linearize(aircraft, cruise, reduction=model)
    eight, full = lin.to_statespace("8"), lin.to_statespace("full")
    assert eight.nstates == 8 and eight.state_labels == list(lin.states)
    assert full.nstates == len(lin.full_states) >= 8
    assert "climb_rate" in full.output_labels and "heading_rate" in full.output_labels
    for system in (eight, full):
        assert all(np.all(np.isfinite(m)) for m in (system.A, system.B, system.C, system.D))
    for axis in ("pitch", "roll", "yaw"):
        result = attitude_bandwidth(lin, axis)
        # >= 0: 0 where the phase is below -135 deg throughout (the Lynx's padfield and
        # static-inflow models at 80 kt in pitch, whose unstable phugoid holds it there).
        assert math.isfinite(result.bandwidth) and result.bandwidth >= 0, (axis, result)
        if math.isfinite(result.phase_180_frequency):
            assert result.phase_180_frequency > result.phase_bandwidth
            assert math.isfinite(result.phase_delay) and result.phase_delay > 0, (axis, result)
    coupling = pitch_roll_coupling(lin)
    assert math.isfinite(coupling["pitch_due_to_roll"])
    assert math.isfinite(coupling["roll_due_to_pitch"])
    # In hover, collective up climbs with a first-order lag of seconds (-1 / Z_w ~ 3 s).
    heave = linear_heave_fit(linearize(aircraft, hover, reduction=model))
    assert heave.gain > 0 and 0.5 < heave.time_constant < 10.0 and heave.r_squared > 0.95, heave
