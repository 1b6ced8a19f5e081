"""The Level 2 rotor's span stations, chosen in the aircraft file (issue 14: loads integrated
along the span by Gauss-Legendre stations, their count in the aircraft file; convergence with
the count). The emitted loop reads the count, nodes and weights from params at run time
(derivation.emit.RunTimeCount; tests/test_emit_loops.py checks the mechanism against numpy's
Gauss rules); here: the table-driven rotor's hub loads approach their many-station value as the
count rises, the count changes them, and the file's count reaches the aircraft right-hand side."""

import numpy as np
import pytest

from heliflight import load_aircraft
from heliflight.aircraft import AIRCRAFT_DIR
from heliflight.blade_element import derivatives, model_params, start_state, station_block
from heliflight.errors import InputError
from heliflight.generated.blade_element import blade_element_rotor
from heliflight.generated.layouts import SPAN_STATIONS_DEFAULT, SPAN_STATIONS_MAX
from heliflight.rotor import ROTOR_INPUT

BO105 = load_aircraft("bo105")
OMEGA = 44.4


def _rotor_input(mu):
    return ROTOR_INPUT.vector(
        dict(
            forward_velocity_ratio=mu, normal_velocity_ratio=0.01, uniform_inflow=0.05,
            longitudinal_inflow=0.02 * mu, lateral_inflow=-0.01 * mu, collective_pitch=0.2,
            longitudinal_cyclic=-0.3 * mu, lateral_cyclic=0.1 * mu, rotor_speed=OMEGA,
            air_density=1.225,
        )
    )  # fmt: skip


def _loads(mu, stations, n=24):
    """(C_T, C_Q) of the table-driven rotor averaged over a quarter revolution (4 blades),
    blades coned and flapping, with ``stations`` Gauss-Legendre span stations."""
    params = model_params(BO105, span_stations=stations)
    rotor_in, total, out = _rotor_input(mu), np.zeros(2), np.empty(12)
    for psi_r in np.linspace(0.0, np.pi / 2, n, endpoint=False):
        blades = []
        for k in range(4):
            psi = psi_r + k * np.pi / 2
            blades += [0.05 + 0.03 * mu * np.cos(psi) - 0.01 * mu * np.sin(psi), 0.0]
        blade_element_rotor(rotor_in, psi_r, *blades, params, out)
        total += out[[0, 3]]
    return total / n


@pytest.mark.parametrize("mu", [0.0, 0.2])
def test_hub_loads_converge_with_the_span_stations(mu):
    """C_T and C_Q against a SPAN_STATIONS_MAX-station rule: the difference falls as the count
    doubles from 2 to 32, and is small at the default count; a 2-station rule is visibly off
    (the count changes the result)."""
    reference = _loads(mu, SPAN_STATIONS_MAX)
    counts = (2, 4, 8, SPAN_STATIONS_DEFAULT, 32)
    errors = [np.max(np.abs(_loads(mu, n) / reference - 1)) for n in counts]
    assert all(b < a for a, b in zip(errors, errors[1:], strict=False)), errors
    assert errors[0] > 1e-2, errors
    assert errors[counts.index(SPAN_STATIONS_DEFAULT)] < 1e-3, errors


def test_the_default_count_is_the_files_and_bad_counts_fail_in_one_line():
    assert BO105.blade_element.span_stations == SPAN_STATIONS_DEFAULT
    default = model_params(BO105)
    assert np.array_equal(default, model_params(BO105, span_stations=SPAN_STATIONS_DEFAULT))
    for bad, message in ((0, "got 0, expected 1-64"), (2.5, "got 2.5, expected an integer")):
        with pytest.raises(InputError, match=f"^span_stations: {message}$"):
            station_block(bad)


def test_the_files_count_reaches_the_aircraft_right_hand_side(tmp_path):
    """An aircraft file with span_stations = 3: its Level 2 right-hand side equals the one of
    the shipped file with 3 stations passed, and differs from the default count's."""
    text = (AIRCRAFT_DIR / "bo105.toml").read_text()
    assert text.count("span_stations = 16") == 1
    path = tmp_path / "bo105.toml"
    path.write_text(text.replace("span_stations = 16", "span_stations = 3"))
    three = load_aircraft(path)
    assert three.blade_element.span_stations == 3
    np.testing.assert_array_equal(model_params(three), model_params(BO105, span_stations=3))
    from heliflight.trim import trim

    found = trim(BO105, 60.0)
    x = start_state(BO105, found.state)
    default, fewer = derivatives(BO105, x, found.demand), derivatives(three, x, found.demand)
    assert np.all(np.isfinite(fewer))
    assert np.max(np.abs(fewer - default)) > 1e-3 * np.max(np.abs(default))
